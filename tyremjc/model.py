"""MuJoCo tyre generator: a rim and m belt-node bodies with tendon-emulated belt elements.

The model (DESIGN.md, "The MuJoCo model"):

* a rim body, welded to the world (``fixed``, modal work), on a free joint (``free``, drops)
  or on a vertical slide plus a spin hinge about the axle (``rig``);
* m belt-node bodies, children of the rim, at angle 2 pi k / m in the x-z plane (the wheel
  axle is the y axis, z is up). Each has a radial slide, a tangential slide and, for beam
  belts, a hinge about the axle. Their joint coordinates are the polar node coordinates of
  :mod:`tyremjc.elements`. Mass is lumped: rho A ds per translation, rho I ds rotary;
* the element stiffness of each belt element as fixed tendons, one per positive eigenpair
  (lambda_j, v_j) of the element stiffness in joint coordinates: coefficients v_j,
  stiffness lambda_j, spring length 0. Fixed tendons are linear in the joint coordinates, so
  ``sum_j lambda_j v_j v_j^T`` is exactly the element matrix, and MuJoCo's stiffness equals
  the lumped finite-element stiffness of :mod:`tyremjc.fe`;
* the string element of the beam+string belt (eq. B3) as one more tendon per element;
* the sidewall foundation as joint springs k_r ds (radial slide) and k_theta ds (tangential
  slide);
* optional stiffness-proportional damping beta K, as joint and tendon damping;
* tread capsules along the belt (one per node, tangent to the belt, half a chord to each
  side, so that neighbours meet at the element midpoints), floor, light and camera.

Writing MJCF files (with full precision) is :mod:`tyremjc.mjcf_io`'s job.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc import elements
from tyremjc._enums import ChoiceEnum
from tyremjc.elements import Belt
from tyremjc.params import TyreParams

__all__ = [
    "Integrator",
    "RimMount",
    "RimParams",
    "TreadParams",
    "TyreModelConfig",
    "belt_dof_indices",
    "belt_qpos_indices",
    "build_model",
    "add_scene",
    "build_spec",
    "element_stiffness_total",
    "element_tendons",
    "pretension_tendons",
    "Pretension",
    "max_angular_frequency_bound",
]


class RimMount(ChoiceEnum):
    """How the rim is held (the ``--rim`` choice)."""

    FIXED = "fixed"
    FREE = "free"
    RIG = "rig"

    @classmethod
    def label(cls) -> str:
        """The parameter name in error messages."""
        return "rim"


class Pretension(ChoiceEnum):
    """How the belt carries the inflation pretension (the ``--pretension`` choice).

    ``string``: the paper's string element (eq. B3), stiffness T/l on the normal
    displacements, T = P R b; not rotation-invariant (section 3.3): it stiffens the rigid
    rotation. ``inflated``: chords under the tension that balances a follower pressure
    load, both linearised about the inflated state
    (:func:`tyremjc.elements.polar_inflated_pretension_stiffness`); rotation-invariant.
    ``none``: no pretension.
    """

    STRING = "string"
    INFLATED = "inflated"
    NONE = "none"


class Integrator(ChoiceEnum):
    """MuJoCo integrators that the generator may select."""

    EULER = "euler"
    IMPLICIT = "implicit"
    IMPLICITFAST = "implicitfast"
    DISCRETE = "discrete"

    @property
    def mjt(self) -> mujoco.mjtIntegrator:
        """The MuJoCo enum value."""
        return getattr(mujoco.mjtIntegrator, f"mjINT_{self.name}")


def _check_positive(obj: object, *fields_: str) -> None:
    for name in fields_:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise TypeError(f"{name} must be a real number, got {value!r}.")
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be in (0, inf), got {value!r}.")


@dataclasses.dataclass(frozen=True, kw_only=True)
class TreadParams:
    """Tread contact geometry and contact law (MuJoCo solref/solimp).

    The defaults make a stiff (0.5 ms time constant), critically damped contact with a
    smooth onset: impedance 0.01 at zero penetration rising to 0.95 at 0.3 mm (about 0.2 mm
    of penetration at rest under 2 kN). With MuJoCo's default onset of 0.9 the capsule ends
    of the nodes beside the contact patch made and broke contact every few steps and fed a
    3-10 kHz limit cycle of the node rotations (whose rotary inertia rho I ds is tiny) that
    never came to rest. The tread geoms have ``priority = 1``, so this law is used as given
    rather than mixed with the floor's defaults (mixing made a 2 ms time constant act as
    11 ms).

    Attributes:
        radius: Tread capsule radius, from the belt centreline to the ground contact [m].
        timeconst: Contact time constant, solref[0] [s]; MuJoCo needs >= 2 timesteps.
        dampratio: Contact damping ratio, solref[1] [-].
        impedance_min: solimp[0], impedance at zero penetration, in (0, 1) [-].
        impedance_max: solimp[1], impedance at ``impedance_width`` penetration [-].
        impedance_width: solimp[2], penetration over which impedance rises [m].
        friction: Sliding friction coefficient [-].
    """

    radius: float = 0.01
    timeconst: float = 5e-4
    dampratio: float = 1.0
    impedance_min: float = 0.01
    impedance_max: float = 0.95
    impedance_width: float = 3e-4
    friction: float = 1.0

    def __post_init__(self) -> None:
        """Validates the contact parameters."""
        _check_positive(self, "radius", "timeconst", "dampratio", "impedance_width", "friction")
        for name in ("impedance_min", "impedance_max"):
            value = getattr(self, name)
            if not 0 < value < 1:
                raise ValueError(f"{name} must be in (0, 1), got {value!r}.")
        if self.impedance_min > self.impedance_max:
            raise ValueError(
                f"impedance_min ({self.impedance_min}) must be <= impedance_max "
                f"({self.impedance_max})."
            )

    @property
    def solref(self) -> tuple[float, float]:
        """MuJoCo solref (timeconst, dampratio)."""
        return (self.timeconst, self.dampratio)

    @property
    def solimp(self) -> tuple[float, float, float]:
        """MuJoCo solimp (dmin, dmax, width)."""
        return (self.impedance_min, self.impedance_max, self.impedance_width)


@dataclasses.dataclass(frozen=True, kw_only=True)
class RimParams:
    """The rigid wheel (rim and hub).

    Attributes:
        mass: Rim mass [kg].
        inertia: Rim moment of inertia about the axle [kg m^2].
        radius: Rim radius, for visuals (the 15 in wheel of section 5) [m].
    """

    mass: float = 10.0
    inertia: float = 0.25
    radius: float = 0.1905

    def __post_init__(self) -> None:
        """Validates the rim parameters."""
        _check_positive(self, "mass", "inertia", "radius")


@dataclasses.dataclass(frozen=True, kw_only=True)
class TyreModelConfig:
    """What the generator builds, besides the tyre parameters.

    Attributes:
        belt: Belt discretisation.
        m: Number of belt elements, even, >= 8 [-].
        rim: Rim mounting.
        contact: Whether the tread collides with the floor [-].
        foundation: Whether the sidewall springs are present [-] (False for rigid-mode
            checks).
        damping: Stiffness-proportional damping coefficient beta, C = beta K [s], as joint
            and tendon damping. Tendon damping is explicit in MuJoCo, so beta shortens the
            automatic timestep; it damps the high modes, hardly the low ones.
        sidewall_damping: Sidewall damping per circumferential length c [N s/m^2], as
            joint damping c ds on the radial and tangential slides (implicit in MuJoCo);
            this is what damps the low modes of a drop.
        timestep: Simulation timestep [s]; None picks half the explicit stability limit
            1 / omega_max (from a Gershgorin bound).
        integrator: MuJoCo integrator.
        tread: Tread contact parameters.
        rim_params: Rim mass, inertia and radius.
        height: Axle height above the floor at the reference pose [m]; None puts the tread
            just clear of the floor (1 mm).
        gravity: Gravitational acceleration (downward, along -z) [m/s^2].
        scene: Whether to add floor, light, camera and rendering settings.
        pretension: How the belt carries the inflation pretension; None is ``string``
            for the beam+string belt and ``none`` for the others.
        formulation: ``exact`` (the lumped FE twin, stiffness explicit) or a faster
            formulation of :mod:`tyremjc.formulations`, which rewrites the built spec and
            sets its own automatic timestep.
    """

    belt: Belt = Belt.BEAMSTRING
    m: int = 64
    rim: RimMount = RimMount.FIXED
    contact: bool = False
    foundation: bool = True
    damping: float = 0.0
    sidewall_damping: float = 0.0
    timestep: float | None = None
    integrator: Integrator = Integrator.IMPLICITFAST
    tread: TreadParams = dataclasses.field(default_factory=TreadParams)
    rim_params: RimParams = dataclasses.field(default_factory=RimParams)
    height: float | None = None
    gravity: float = 9.81
    scene: bool = True
    pretension: Pretension | None = None
    formulation: str = "exact"

    def __post_init__(self) -> None:
        """Normalises enum fields given as strings and validates the rest."""
        object.__setattr__(self, "belt", Belt.parse(self.belt))
        object.__setattr__(self, "rim", RimMount.parse(self.rim))
        object.__setattr__(self, "integrator", Integrator.parse(self.integrator))
        if self.pretension is None:
            default = Pretension.STRING if self.belt is Belt.BEAMSTRING else Pretension.NONE
            object.__setattr__(self, "pretension", default)
        object.__setattr__(self, "pretension", Pretension.parse(self.pretension))
        if self.formulation != "exact":
            from tyremjc import formulations

            object.__setattr__(self, "formulation", formulations.parse(self.formulation))
        elements.validate_m(self.m)
        for name in ("damping", "sidewall_damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be in [0, inf), got {value!r}.")
        if self.timestep is not None:
            _check_positive(self, "timestep")
        if self.height is not None and not math.isfinite(self.height):
            raise ValueError(f"height must be finite, got {self.height!r}.")
        if not (math.isfinite(self.gravity) and self.gravity >= 0):
            raise ValueError(f"gravity must be in [0, inf), got {self.gravity!r}.")

    def replace(self, **changes: object) -> TyreModelConfig:
        """Returns a copy with some fields changed."""
        return dataclasses.replace(self, **changes)


def element_tendons(
    params: TyreParams, belt: Belt | str, m: int, *, rtol: float = 1e-12
) -> list[tuple[np.ndarray, float]]:
    """Decomposes the element stiffness (without string) into fixed tendons.

    Args:
        params: Tyre parameters.
        belt: Belt discretisation.
        m: Number of elements [-].
        rtol: Eigenvalues below ``rtol * max`` are the element's rigid modes and are dropped.

    Returns:
        One (coefficients over the element's 2a polar DOFs, stiffness) pair per positive
        eigenpair; sum of k v v^T equals the element stiffness.
    """
    k_e = elements.polar_element_stiffness(params, belt, m, include_string=False)
    lam, vec = np.linalg.eigh(k_e)
    keep = lam > rtol * lam.max()
    out = []
    for value, v in zip(lam[keep], vec[:, keep].T, strict=True):
        # Fix the sign so the output is deterministic: largest |coef| positive.
        v = v * np.sign(v[np.argmax(np.abs(v))])
        out.append((v, float(value)))
    return out


def pretension_tendons(
    params: TyreParams, config: TyreModelConfig, *, rtol: float = 1e-12
) -> list[tuple[np.ndarray, float]]:
    """Tendons of one element's pretension (the same for every element).

    Returns:
        (coefficients over the element's 2a polar DOFs, stiffness) pairs: one string
        tendon (stiffness T/l) for ``string``, the non-zero eigenpairs of
        :func:`tyremjc.elements.polar_inflated_pretension_stiffness` (stiffness may be
        negative: geometric terms) for ``inflated``, none for ``none`` or zero pressure.
    """
    a = config.belt.dofs_per_node
    if config.pretension is Pretension.NONE or params.pressure == 0:
        return []
    if config.pretension is Pretension.STRING:
        coef, k = elements.polar_string_stiffness(params, config.m, a)
        return [(coef, k)]
    h = elements.polar_inflated_pretension_stiffness(params, config.m, a)
    lam, vec = np.linalg.eigh(h)
    keep = np.abs(lam) > rtol * np.abs(lam).max()
    out = []
    for value, v in zip(lam[keep], vec[:, keep].T, strict=True):
        v = v * np.sign(v[np.argmax(np.abs(v))])
        out.append((v, float(value)))
    return out


def element_stiffness_total(params: TyreParams, config: TyreModelConfig) -> np.ndarray:
    """Element stiffness incl. pretension, polar DOFs of its two nodes, (2a, 2a) [SI]."""
    k_e = elements.polar_element_stiffness(params, config.belt, config.m, include_string=False)
    for coef, k in pretension_tendons(params, config):
        k_e = k_e + k * np.outer(coef, coef)
    return k_e


def max_angular_frequency_bound(params: TyreParams, config: TyreModelConfig) -> float:
    """Upper bound on the highest belt natural frequency (Gershgorin) [rad/s].

    Bounds the eigenvalues of M^-1/2 K M^-1/2 of the lumped belt on a fixed rim by the
    largest absolute row sum; the block-circulant structure makes every node's row alike.
    """
    belt, m = config.belt, config.m
    a = belt.dofs_per_node
    k_e = element_stiffness_total(params, config)
    mass = elements.lumped_node_mass(params, belt, m)
    found = elements.foundation_node_stiffness(params, belt, m) if config.foundation else 0
    # Row of node k: its block as second node of element k-1, first node of element k.
    k_self = k_e[:a, :a] + k_e[a:, a:] + np.diag(np.zeros(a) + found)
    k_next = k_e[:a, a:]
    k_prev = k_e[a:, :a]
    scale = 1.0 / np.sqrt(mass)
    rows = (
        np.abs(k_self * np.outer(scale, scale)).sum(1)
        + np.abs(k_next * np.outer(scale, scale)).sum(1)
        + np.abs(k_prev * np.outer(scale, scale)).sum(1)
    )
    return float(np.sqrt(rows.max()))


def _timestep(params: TyreParams, config: TyreModelConfig) -> float:
    if config.timestep is not None:
        return config.timestep
    if config.formulation != "exact":
        from tyremjc import formulations

        return formulations.timestep(params, config)
    # Semi-implicit Euler with explicit modal damping zeta = beta omega / 2 is stable for
    # h < (2 / omega) (sqrt(1 + zeta^2) - zeta); take half of that at omega_max.
    omega = max_angular_frequency_bound(params, config)
    zeta = 0.5 * config.damping * omega
    return 0.5 * (2.0 / omega) * (math.sqrt(1.0 + zeta * zeta) - zeta)


def _ref_height(params: TyreParams, config: TyreModelConfig) -> float:
    if config.height is not None:
        return config.height
    return params.radius + config.tread.radius + 0.001


_RGBA_TREAD = (0.12, 0.12, 0.12, 1.0)
_RGBA_RIM = (0.7, 0.7, 0.75, 1.0)
_RGBA_SPOKE = (0.45, 0.45, 0.5, 1.0)
_OFFSCREEN = (1920, 1088)


def build_spec(
    params: TyreParams | None = None, config: TyreModelConfig | None = None
) -> mujoco.MjSpec:
    """Builds the MjSpec of a tyre.

    Args:
        params: Tyre parameters (Table 1 if None).
        config: What to build (a fixed-rim beam+string m = 64 tyre if None).

    Returns:
        The spec; compile it with ``spec.compile()`` or use :func:`build_model`.
    """
    params = params or TyreParams()
    config = config or TyreModelConfig()
    belt, m = config.belt, config.m
    a = belt.dofs_per_node
    ds = elements.node_spacing(params, m)
    chord = elements.chord_length(params, m)

    spec = mujoco.MjSpec()
    spec.modelname = f"tyre_{belt.value}_m{m}_{config.rim.value}"
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    spec.compiler.autolimits = True
    opt = spec.option
    opt.timestep = _timestep(params, config)
    opt.integrator = config.integrator.mjt
    opt.gravity = [0.0, 0.0, -config.gravity]
    if config.contact:
        opt.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
        if config.tread.timeconst < 2.0 * opt.timestep:
            raise ValueError(
                f"tread.timeconst ({config.tread.timeconst:g} s) must be >= 2 timesteps "
                f"(timestep {opt.timestep:g} s): MuJoCo would stiffen the contact silently."
            )
    else:
        opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT

    # Rim.
    rim_params = config.rim_params
    rim = spec.worldbody.add_body(name=names.RIM, pos=[0.0, 0.0, _ref_height(params, config)])
    rim.mass = rim_params.mass
    rim.ipos = [0.0, 0.0, 0.0]
    # Thin disc: I_axle about y, half of it about the in-plane axes.
    rim.inertia = [0.5 * rim_params.inertia, rim_params.inertia, 0.5 * rim_params.inertia]
    if config.rim is RimMount.FREE:
        rim.add_freejoint(name=names.RIM_FREE_JOINT)
    elif config.rim is RimMount.RIG:
        rim.add_joint(
            name=names.RIM_VERTICAL_JOINT, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1]
        )
        rim.add_joint(name=names.RIM_SPIN_JOINT, type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, -1, 0])
    rim.add_geom(
        name=names.RIM_GEOM,
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[rim_params.radius, 0.5 * params.width, 0],
        quat=[math.sqrt(0.5), math.sqrt(0.5), 0.0, 0.0],
        rgba=_RGBA_RIM,
        contype=0,
        conaffinity=0,
        group=1,
    )
    # Two spokes show the rim's spin in renders.
    for k in range(2):
        ang = k * math.pi / 2
        rim.add_geom(
            name=f"rim_spoke_{k}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.9 * rim_params.radius, 0.52 * params.width, 0.012],
            quat=[math.cos(ang / 2), 0.0, -math.sin(ang / 2), 0.0],
            rgba=_RGBA_SPOKE,
            contype=0,
            conaffinity=0,
            group=1,
        )

    # Belt nodes.
    mass = elements.lumped_node_mass(params, belt, m)
    found = elements.foundation_node_stiffness(params, belt, m)
    rotary = params.density * params.second_moment * ds
    beta = config.damping
    for i in range(m):
        th = 2.0 * math.pi * i / m
        e_r = [math.cos(th), 0.0, math.sin(th)]
        e_t = [-math.sin(th), 0.0, math.cos(th)]
        body = rim.add_body(name=names.node_body_name(i), pos=[params.radius * c for c in e_r])
        body.mass = float(mass[0])
        body.ipos = [0.0, 0.0, 0.0]
        body.inertia = [rotary, rotary, rotary]
        for kind, axis, k in (("radial", e_r, found[0]), ("tangential", e_t, found[1])):
            jnt = body.add_joint(
                name=names.node_joint_name(i, kind), type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis
            )
            if config.foundation:
                jnt.stiffness[0] = float(k)
            jnt.damping[0] = beta * float(k) * config.foundation + config.sidewall_damping * ds
        if belt.has_rotation:
            body.add_joint(
                name=names.node_joint_name(i, "rotation"),
                type=mujoco.mjtJoint.mjJNT_HINGE,
                axis=[0.0, -1.0, 0.0],
            )
        # Tread capsule tangent to the belt: local axis along e_theta, half a chord long.
        half = 0.5 * chord
        body.add_geom(
            name=names.tread_geom_name(i),
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            fromto=[-half * e_t[0], 0.0, -half * e_t[2], half * e_t[0], 0.0, half * e_t[2]],
            size=[config.tread.radius, 0, 0],
            rgba=_RGBA_TREAD,
            contype=2 if config.contact else 0,
            conaffinity=0,
            condim=3,
            friction=[config.tread.friction, 0.005, 0.0001],
            solref=list(config.tread.solref),
            solimp=[*config.tread.solimp, 0.5, 2.0],
            priority=1,
            group=2,
        )

    # Element tendons: element i joins node i and node i + 1 (mod m).
    kinds = ("radial", "tangential", "rotation")[:a]
    tendons = element_tendons(params, belt, m)
    pretension = pretension_tendons(params, config)
    for i in range(m):
        joints = [names.node_joint_name(i, k) for k in kinds]
        joints += [names.node_joint_name((i + 1) % m, k) for k in kinds]
        pieces = [(names.element_tendon_name(i, j), v, k) for j, (v, k) in enumerate(tendons)]
        if config.pretension is Pretension.STRING:
            pieces += [(names.string_tendon_name(i), v, k) for v, k in pretension]
        else:
            pieces += [
                (names.pretension_tendon_name(i, j), v, k) for j, (v, k) in enumerate(pretension)
            ]
        for name, coef, k in pieces:
            tendon = spec.add_tendon(name=name)
            tendon.stiffness[0] = k
            # Damping only on stiffness that is positive (the geometric terms of the
            # inflated pretension can be negative).
            tendon.damping[0] = beta * max(k, 0.0)
            tendon.springlength[:] = [0.0, 0.0]
            for jname, c in zip(joints, coef, strict=True):
                if c != 0.0:
                    tendon.wrap_joint(jname, float(c))

    if config.formulation != "exact":
        from tyremjc import formulations

        formulations.apply(spec, params, config)
    if config.scene:
        add_scene(spec, params, config)
    return spec


def add_scene(spec: mujoco.MjSpec, params: TyreParams, config: TyreModelConfig) -> None:
    """Floor, light, camera and offscreen buffer (the same as models/*/scene.xml)."""
    spec.visual.global_.offwidth = _OFFSCREEN[0]
    spec.visual.global_.offheight = _OFFSCREEN[1]
    spec.visual.quality.shadowsize = 0
    spec.visual.headlight.ambient = [0.4, 0.4, 0.4]
    spec.visual.headlight.diffuse = [0.6, 0.6, 0.6]
    tex = spec.add_texture(
        name="grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.82, 0.85, 0.88],
        rgb2=[0.72, 0.75, 0.78],
        width=300,
        height=300,
    )
    spec.add_material(name="grid", texrepeat=[8, 8], reflectance=0.0).textures[
        mujoco.mjtTextureRole.mjTEXROLE_RGB
    ] = tex.name
    spec.worldbody.add_geom(
        name=names.FLOOR,
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[0, 0, 0.05],
        material="grid",
        contype=0,
        conaffinity=2 if config.contact else 0,
    )
    spec.worldbody.add_light(
        name="key", pos=[0.5, -2.0, 2.0], dir=[-0.25, 1.0, -1.0], castshadow=False
    )
    height = _ref_height(params, config)
    distance = 3.6 * (params.radius + config.tread.radius)
    spec.worldbody.add_camera(
        name=names.CAMERA,
        pos=[0.0, -distance, height],
        xyaxes=[1.0, 0.0, 0.0, 0.0, 0.0, 1.0],
        fovy=45.0,
    )


def build_model(
    params: TyreParams | None = None, config: TyreModelConfig | None = None
) -> mujoco.MjModel:
    """Builds and compiles a tyre model (see :func:`build_spec`)."""
    return build_spec(params, config).compile()


def belt_dof_indices(model: mujoco.MjModel, m: int, dofs_per_node: int) -> np.ndarray:
    """DOF addresses of the belt joints, shape (m * a,), node-major (u_r, u_theta, phi).

    Looked up by name, so it holds for every rim mount.
    """
    kinds = ("radial", "tangential", "rotation")[:dofs_per_node]
    return np.array(
        [
            model.jnt_dofadr[model.joint(names.node_joint_name(i, k)).id]
            for i in range(m)
            for k in kinds
        ]
    )


def belt_qpos_indices(model: mujoco.MjModel, m: int, dofs_per_node: int) -> np.ndarray:
    """Returns the qpos addresses of the belt joints, shape (m * a,), node-major."""
    kinds = ("radial", "tangential", "rotation")[:dofs_per_node]
    return np.array(
        [
            model.jnt_qposadr[model.joint(names.node_joint_name(i, k)).id]
            for i in range(m)
            for k in kinds
        ]
    )
