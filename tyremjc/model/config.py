"""What the generator builds: rim mount, tread, rim and the tyre model configuration.

Plain frozen dataclasses with units in their field docs, validated once on construction
(:class:`TyreModelConfig` parses its formulation into a
:class:`~tyremjc.model.formulation.Formulation` and its scene into a
:class:`~tyremjc.model.scene.Scene`). The builder is :mod:`tyremjc.model.tyre`.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from tyremjc import dofs
from tyremjc._enums import ChoiceEnum
from tyremjc.model.formulation import Formulation
from tyremjc.model.formulation import parse_formulation
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory.elements import Belt
from tyremjc.theory.sidewall import SidewallGeometry

__all__ = [
    "Integrator",
    "Pretension",
    "RimMount",
    "RimParams",
    "TreadParams",
    "TyreModelConfig",
]


class RimMount(ChoiceEnum):
    """How the rim is held (the ``--rim`` choice).

    ``fixed``: welded to the world (modal work). ``free``: a 6-DOF free joint (drops).
    ``rig``: a vertical slide plus a spin hinge about the axle (test rigs). ``spin``: a
    spin hinge about a world-fixed axle (the spinning tyre: its speed is set in the state
    and held by the analysis, :mod:`tyremjc.analysis.spinning`). ``roll``: a slide along
    the road (x), a vertical slide and the spin hinge, in that order (the rolling rig of
    :mod:`tyremjc.sim.rolling`).
    """

    FIXED = "fixed"
    FREE = "free"
    RIG = "rig"
    SPIN = "spin"
    ROLL = "roll"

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
    (:func:`tyremjc.theory.elements.polar_inflated_pretension_stiffness`); rotation-invariant.
    ``equilibrium``: the same chords under the tension of the inflated equilibrium with the
    string sidewall (:mod:`tyremjc.theory.inflated_state`: the sidewalls carry about 71 % of
    P b, T about 2.9 kN with Table 1); give the model the matching sidewall stiffness with
    :func:`tyremjc.theory.inflated_state.equilibrium_params` (the commands'
    ``--pretension equilibrium`` does). ``none``: no pretension.
    """

    STRING = "string"
    INFLATED = "inflated"
    EQUILIBRIUM = "equilibrium"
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


def _check_positive(obj: object, *fields_: str, prefix: str = "") -> None:
    for name in fields_:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise TypeError(f"{prefix}{name} must be a real number, got {value!r}.")
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{prefix}{name} must be in (0, inf), got {value!r}.")


#: TreadParams fields of the two-direction tread (issue 31); left out of written files and
#: outputs while at their defaults, so that every earlier file is as it was.
TWO_DIRECTION_FIELDS = (
    "brush_lateral_stiffness",
    "brush_lateral_damping",
    "kinetic_friction",
    "stribeck_speed",
    "brush_rows",
    "tread_width",
)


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
        friction: Sliding friction coefficient of tread on road [-] (MuJoCo contact and
            the brush tread alike).
        brush_radial_stiffness: Brush tread (rolling, :mod:`tyremjc.sim.tread`): radial
            stiffness of the tread rubber per belt length, force per penetration per
            length [N/m^2].
        brush_radial_damping: Brush tread radial damping per belt length [N s/m^2].
        brush_tangential_stiffness: Brush tread bristle stiffness along the road per belt
            length [N/m^2] (sets the slip stiffness with the contact length).
        brush_tangential_damping: Brush tread bristle damping along the road per belt
            length [N s/m^2].
        brush_samples: Brush tread sample points per belt element [-], >= 1.
        brush_lateral_stiffness: Bristle stiffness across the road per belt length
            [N/m^2] (the two-direction tread, :mod:`tyremjc.sim.tread3d`); None: the
            tangential one.
        brush_lateral_damping: Bristle damping across the road per belt length
            [N s/m^2]; None: the tangential one.
        kinetic_friction: Sliding (kinetic) friction coefficient mu_k of the
            two-direction tread [-]; ``friction`` is then the static mu_s and
            mu(v) = mu_k + (mu_s - mu_k) exp(-v / stribeck_speed) at the sliding speed v.
            None: mu_k = mu_s = ``friction`` (the constant coefficient). The default 0.8
            with mu_s = 1.0 and v_S = 2 m/s makes the cornering curve peak (0.84 Fz at
            7 deg, 3 kN) and fall (0.82 Fz at 15 deg). The in-plane tread
            (:mod:`tyremjc.sim.tread`) has the constant ``friction`` only.
        stribeck_speed: Sliding speed of the static-to-kinetic transition v_S [m/s].
        brush_rows: Rows of samples across the tread width (two-direction tread) [-].
        tread_width: Width of the tread the rows span [m]; None: the belt width b.
    """

    radius: float = 0.01
    timeconst: float = 5e-4
    dampratio: float = 1.0
    impedance_min: float = 0.01
    impedance_max: float = 0.95
    impedance_width: float = 3e-4
    friction: float = 1.0
    brush_radial_stiffness: float = 5e7
    brush_radial_damping: float = 1.0e4
    brush_tangential_stiffness: float = 2e7
    brush_tangential_damping: float = 2.0e3
    brush_samples: int = 8
    brush_lateral_stiffness: float | None = None
    brush_lateral_damping: float | None = None
    kinetic_friction: float | None = 0.8
    stribeck_speed: float = 2.0
    brush_rows: int = 3
    tread_width: float | None = None

    def __post_init__(self) -> None:
        """Validates the contact parameters."""
        self._check_two_direction()
        _check_positive(self, "radius", "timeconst", "dampratio", "impedance_width", "friction")
        _check_positive(self, "brush_radial_stiffness", "brush_tangential_stiffness")
        for name in ("brush_radial_damping", "brush_tangential_damping"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TypeError(f"{name} must be a real number, got {value!r}.")
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be in [0, inf), got {value!r}.")
        if (
            isinstance(self.brush_samples, bool)
            or not isinstance(self.brush_samples, int)
            or not 1 <= self.brush_samples <= 64
        ):
            raise ValueError(
                f"brush_samples must be an integer in [1, 64], got {self.brush_samples!r}."
            )
        for name in ("impedance_min", "impedance_max"):
            value = getattr(self, name)
            if not 0 < value < 1:
                raise ValueError(f"{name} must be in (0, 1), got {value!r}.")
        if self.impedance_min > self.impedance_max:
            raise ValueError(
                f"impedance_min ({self.impedance_min}) must be <= impedance_max "
                f"({self.impedance_max})."
            )

    def _check_two_direction(self) -> None:
        """Validates the two-direction tread's fields (each error names its field)."""
        for name in ("brush_lateral_stiffness", "kinetic_friction", "tread_width"):
            if getattr(self, name) is not None:
                _check_positive(self, name)
        _check_positive(self, "stribeck_speed")
        value = self.brush_lateral_damping
        if value is not None and (
            isinstance(value, bool)
            or not isinstance(value, int | float)
            or not (math.isfinite(value) and value >= 0)
        ):
            raise ValueError(f"brush_lateral_damping must be in [0, inf) or None, got {value!r}.")
        rows = self.brush_rows
        if isinstance(rows, bool) or not isinstance(rows, int) or not 1 <= rows <= 32:
            raise ValueError(f"brush_rows must be an integer in [1, 32], got {rows!r}.")

    @property
    def lateral_stiffness(self) -> float:
        """Bristle stiffness across the road per belt length [N/m^2] (default: tangential)."""
        k = self.brush_lateral_stiffness
        return self.brush_tangential_stiffness if k is None else k

    def row_offsets(self, belt_width: float) -> np.ndarray:
        """Lateral offsets eta_r of the rows across the tread width, (rows,) [m].

        Row r at b_t ((r + 1/2) / rows - 1/2), b_t the ``tread_width`` (None: ``belt_width``).
        """
        width = belt_width if self.tread_width is None else self.tread_width
        rows = self.brush_rows
        return width * ((np.arange(rows) + 0.5) / rows - 0.5)

    def explicit_stiffness(self, belt_width: float) -> dict[str, float]:
        """The brush tread's stiffness on a node in the patch, per belt length, by freedom.

        Keyed by the sidewall foundation it acts beside (:attr:`tyremjc.dofs.Freedom.
        foundation`): ``radial`` k_r [N/m^2], ``lateral`` the bristles across k_y [N/m^2],
        ``twist`` the rows' radial springs about the centreline, k_r mean(eta_r^2) [N m/rad
        per m] (each row carries a belt length ds / rows). The tread's forces are computed
        before each step, so the automatic step's bounds add this to the sidewall's.
        """
        eta = self.row_offsets(belt_width)
        return {
            "radial": float(self.brush_radial_stiffness),
            "lateral": float(self.lateral_stiffness),
            "twist": float(self.brush_radial_stiffness * np.mean(eta * eta)),
        }

    def node_stiffness(
        self, params: TyreParams, m: int, freedoms: list[dofs.Freedom] | tuple[dofs.Freedom, ...]
    ) -> np.ndarray:
        """:meth:`explicit_stiffness` times the node spacing on each freedom, 0 where none [SI]."""
        per_length = self.explicit_stiffness(params.width)
        ds = elements.node_spacing(params, m)
        return np.array([per_length.get(f.foundation or "", 0.0) * ds for f in freedoms])

    @property
    def lateral_damping(self) -> float:
        """Bristle damping across the road per belt length [N s/m^2] (default: tangential)."""
        c = self.brush_lateral_damping
        return self.brush_tangential_damping if c is None else c

    @property
    def sliding_friction(self) -> float:
        """The kinetic friction coefficient mu_k [-] (``friction`` when not set)."""
        return self.friction if self.kinetic_friction is None else self.kinetic_friction

    def derived_defaults(self, belt_width: float) -> dict[str, float]:
        """The value each optional field takes when None (its derived default) [SI].

        Args:
            belt_width: The belt width b [m] (``tread_width``'s default).
        """
        return {
            "brush_lateral_stiffness": self.lateral_stiffness,
            "brush_lateral_damping": self.lateral_damping,
            "kinetic_friction": self.sliding_friction,
            "tread_width": belt_width if self.tread_width is None else self.tread_width,
        }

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
        _check_positive(self, "mass", "inertia", "radius", prefix="rim_")


def _sidewall_or_none(geometry: object) -> SidewallGeometry | None:
    """None for the paper's sidewall geometry (within 1e-12) or None; else the geometry."""
    if geometry is None:
        return None
    if not isinstance(geometry, SidewallGeometry):
        raise TypeError(f"sidewall must be a SidewallGeometry or None, got {geometry!r}.")
    paper = SidewallGeometry()
    if geometry.n_sidewalls == paper.n_sidewalls and all(
        math.isclose(getattr(geometry, k), getattr(paper, k), rel_tol=1e-12)
        for k in ("rim_radius", "deflated_distance", "string_length")
    ):
        return None
    return geometry


#: Largest stiffness-proportional damping beta [s] (the simulations use 2e-6 s).
MAX_DAMPING = 10.0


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
        scene: The ground and what lies on it (floor, drum, cleats, road profile), with
            light, camera and rendering settings; True is the default :class:`Scene` (a
            floor), False or None none (a bare tyre).
        pretension: How the belt carries the inflation pretension; None is ``string``
            for the beam+string belt and ``none`` for the others.
        formulation: ``exact`` (the lumped FE twin, stiffness explicit) or a faster
            formulation (:mod:`tyremjc.model.formulation`), which rewrites the built spec
            and sets its own automatic timestep; a string is parsed once, here.
        dims: 2 (the in-plane belt) or 3 (each node also slides laterally and twists:
            :mod:`tyremjc.model.out_of_plane`) [-]. 3 takes the ``exact`` and ``sms``
            formulations (not yet the other levers).
        sidewall: The string sidewall of the ``equilibrium`` pretension (the inflated
            state's chord tension and sidewall preload,
            :func:`tyremjc.theory.inflated_state.inflated_equilibrium`); its belt radius
            ``rim_radius + deflated_distance`` must be the model's ``params.radius``. None:
            the paper's 15 in case study (:class:`~tyremjc.theory.sidewall.SidewallGeometry`
            defaults, R = 0.3 m); the paper's geometry given (within 1e-12) is stored as
            None, so a model of it is as before the field existed [-].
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
    scene: Scene | None = dataclasses.field(default_factory=Scene)
    pretension: Pretension | None = None
    formulation: Formulation = dataclasses.field(default_factory=Formulation)
    dims: int = 2
    sidewall: SidewallGeometry | None = None

    def __post_init__(self) -> None:
        """Normalises enum fields given as strings and validates the rest."""
        object.__setattr__(self, "sidewall", _sidewall_or_none(self.sidewall))
        object.__setattr__(self, "belt", Belt.parse(self.belt))
        object.__setattr__(self, "rim", RimMount.parse(self.rim))
        object.__setattr__(self, "integrator", Integrator.parse(self.integrator))
        if self.pretension is None:
            default = Pretension.STRING if self.belt is Belt.BEAMSTRING else Pretension.NONE
            object.__setattr__(self, "pretension", default)
        object.__setattr__(self, "pretension", Pretension.parse(self.pretension))
        object.__setattr__(self, "formulation", parse_formulation(self.formulation))
        if self.scene is True:
            object.__setattr__(self, "scene", Scene())
        elif self.scene is False:
            object.__setattr__(self, "scene", None)
        elif self.scene is not None and not isinstance(self.scene, Scene):
            raise TypeError(f"scene must be a Scene, True, False or None, got {self.scene!r}.")
        elements.validate_m(self.m)
        dofs.validate_dims(self.dims)
        f = self.formulation
        if self.dims == 3 and (f.inextensible or f.relative_rotation or f.joint_damping):
            raise ValueError(
                "dims=3 needs formulation 'exact' or 'sms' (the 3-D belt has no "
                f"inextensible, relrot or jointdamp lever yet), got {f!s}."
            )
        if not isinstance(self.tread, TreadParams):
            raise TypeError(f"tread must be a TreadParams, got {self.tread!r}.")
        if not isinstance(self.rim_params, RimParams):
            raise TypeError(f"rim_params must be a RimParams, got {self.rim_params!r}.")
        for name in ("damping", "sidewall_damping"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} must be in [0, inf), got {value!r}.")
        if self.damping > MAX_DAMPING:  # the automatic timestep's search then takes minutes
            raise ValueError(
                f"damping (beta, --damping) must be in [0, {MAX_DAMPING:g}] s, got "
                f"{self.damping!r}: C = beta K with beta above a second damps every belt "
                "mode to a standstill (tyres: about 1e-6 s)."
            )
        if self.timestep is not None:
            _check_positive(self, "timestep")
            if self.contact and self.tread.timeconst < 2 * self.timestep:
                raise ValueError(
                    f"tread.timeconst ({self.tread.timeconst:g} s) must be >= 2 timesteps "
                    f"(timestep {self.timestep:g} s): MuJoCo would stiffen the contact "
                    "silently."
                )
        if self.height is not None and not math.isfinite(self.height):
            raise ValueError(f"height must be finite, got {self.height!r}.")
        if not (math.isfinite(self.gravity) and self.gravity >= 0):
            raise ValueError(f"gravity must be in [0, inf), got {self.gravity!r}.")

    @property
    def node_dofs(self) -> dofs.NodeDofs:
        """The freedoms of each belt node (:mod:`tyremjc.dofs`)."""
        return self.belt.node_dofs(self.dims)

    def replace(self, **changes: object) -> TyreModelConfig:
        """Returns a copy with some fields changed."""
        return dataclasses.replace(self, **changes)
