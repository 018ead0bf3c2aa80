r"""Static stiffness tests of the tyre: the point load on a fixed rim, and the plate.

Axes at the contact (the bottom node, theta = -pi/2): x forward (the belt's e_theta
there), y lateral (the axle, the belt's lateral slide), z up (-e_r). Every stiffness is
the force (moment) the tyre resists with per unit displacement (angle) of what loads it,
in SI units: N/m, and N m/rad for yaw.

**Point** (:func:`point_stiffness`): the unloaded tyre on a fixed rim, no contact, no
gravity, a force on the bottom node. MuJoCo's static response comes from its own
linearisation, ``mjd_inverseFD``'s dF/dq with the actuation (the 3-D belt's follower
pressure makes it unsymmetric; :func:`tyremjc.analysis.modal3d.linear_model`), solved
K u = f. ``vertical``: a force +z (inward, -e_r) on the radial slide, F / (-u_r);
``longitudinal``: +x on the tangential slide, F / u_theta; ``lateral`` (3-D): +y on the
lateral slide, F / w; ``yaw`` (3-D): a couple of lateral forces +-F on the two
neighbouring nodes k +- 1 (at x = +-R sin(alpha), alpha = 2 pi / m), the moment
M_z = 2 F R sin(alpha) about the vertical axis through the contact, over the turn of the
chord between them, psi_z = (w_{k+1} - w_{k-1}) / (2 R sin(alpha)). Each is checked
against the continuous ring of the same pretension (:func:`reference_point_stiffness`):
the in-plane Green's functions :func:`tyremjc.theory.ring.static_point_response`
(radial, tangential) and the out-of-plane one
:func:`tyremjc.theory.out_of_plane_ring.lateral_green_function` (lateral; yaw from the
same couple, 2 (R sin alpha)^2 / (G(0) - G(2 alpha))).

**Plate** (:func:`plate_stiffness`): the standard tyre test, pressed on a flat plate by
the load F, then the plate moved. ``vertical`` (:func:`plate_vertical_brush`): the slope of
the plate's force against the axle's descent between F - 10 % and F + 10 % on the rolling
rig's brush tread (as the longitudinal test), and beside it the same slope of the
load-deflection curve on MuJoCo's capsule contact
(:func:`tyremjc.sim.statics.load_deflection`), which steps with the nodes entering the
patch (+-10 % between m = 64, 96, 128) where the brush's does not (0.2 %).
``longitudinal`` (:func:`plate_longitudinal`): on the rolling rig's brush tread, the spin
held, the rim moved slowly along x relative to the plate by a small
amplitude; the slope of the plate's force against the displacement of the rim point at
the contact (so that the spin servo's own give is not counted). Checked against the ring's
tangential Green's function in series with the bristles over the measured contact length
(:func:`series_longitudinal_stiffness`). ``lateral`` (:func:`plate_lateral_stiffness`): the
3-D tyre on the two-direction brush tread of the cornering rig, the plate moved slowly
sideways (:func:`tyremjc.sim.cornering.plate_lateral_stiffness`; its check is the
relaxation length of a step in slip angle against C_Fa / C_Fy, tests/sim/test_cornering.py).
``yaw``: the plate turned about z (:func:`tyremjc.sim.cornering.plate_yaw_stiffness`),
checked against the bristles on the ring (:func:`tyremjc.theory.brush.plate_yaw_stiffness`).
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc._checks import check_positive
from tyremjc.analysis import modal3d
from tyremjc.model.config import RimMount
from tyremjc.model.config import TreadParams
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.model.tyre import build_spec
from tyremjc.params import TyreParams
from tyremjc.sim import stepping
from tyremjc.sim.roll_options import ROLL_TYRE
from tyremjc.sim.roll_options import plate_tyre
from tyremjc.sim.statics import STATIC_TYRE
from tyremjc.sim.statics import StaticOptions
from tyremjc.sim.statics import load_deflection
from tyremjc.sim.stiffness_ring import reference_point_stiffness
from tyremjc.sim.stiffness_ring import ring_state
from tyremjc.sim.stiffness_ring import series_longitudinal_stiffness
from tyremjc.sim.tread import BrushTread
from tyremjc.theory.sidewall import SidewallGeometry

__all__ = [
    "CONTACTS",
    "DIRECTIONS",
    "LATERAL_TREAD",
    "OUT_OF_PLANE",
    "LongitudinalPlate",
    "StiffnessResult",
    "check_direction",
    "lateral_plate_message",
    "plate_lateral_stiffness",
    "plate_longitudinal",
    "plate_stiffness",
    "plate_vertical_brush",
    "point_stiffness",
    "reference_point_stiffness",
    "series_longitudinal_stiffness",
    "unit",
]

DIRECTIONS = ("vertical", "longitudinal", "lateral", "yaw")
CONTACTS = ("point", "plate")
#: Directions that move the belt out of its plane (3-D only).
OUT_OF_PLANE = ("lateral", "yaw")
_POINT_FORCE = 100.0  # [N]; the point test is linear, its value only scales u
_SERVO_GAIN = 5e6  # the plate test's rim position servo along x [N/m]
_SPIN_GAIN = 1e6  # its spin hold [N m/rad]
_SERVO_MASS = 15.0  # about the rim and belt mass: the servos' damping 2 sqrt(kp 15) [kg]


def unit(direction: str) -> str:
    """The stiffness unit of a direction: N/m, or N m/rad for yaw."""
    return "N m/rad" if direction == "yaw" else "N/m"


@dataclasses.dataclass(frozen=True, kw_only=True)
class StiffnessResult:
    """One stiffness test.

    Attributes:
        direction: ``vertical``, ``longitudinal``, ``lateral`` or ``yaw``.
        contact: ``point`` or ``plate``.
        stiffness: The measured stiffness [N/m, yaw N m/rad].
        load_n: The vertical load the tyre carries [N] (0 for the unloaded point test).
        m: Belt elements [-].
        dims: 2 or 3 [-].
        pretension: The belt's pretension state.
        formulation: The MuJoCo formulation used.
        reference_stiffness: The independent reference [N/m, N m/rad], or None.
        reference: What the reference is (a sentence), or None.
        extra: Further JSON-ready numbers of the test.
    """

    direction: str
    contact: str
    stiffness: float
    load_n: float
    m: int
    dims: int
    pretension: str
    formulation: str
    reference_stiffness: float | None = None
    reference: str | None = None
    extra: dict[str, float | int | str] = dataclasses.field(default_factory=dict)

    @property
    def unit(self) -> str:
        """N/m, or N m/rad for yaw."""
        return unit(self.direction)

    @property
    def relative_error(self) -> float | None:
        """Stiffness / reference - 1, or None without a reference [-]."""
        if self.reference_stiffness is None:
            return None
        return self.stiffness / self.reference_stiffness - 1.0

    def to_record(self) -> dict[str, object]:
        """The JSON record: ``direction``, ``stiffness``, ``unit``, ``load_n``, ``contact``..."""
        return {
            "direction": self.direction,
            "stiffness": self.stiffness,
            "unit": self.unit,
            "load_n": self.load_n,
            "contact": self.contact,
            "m": self.m,
            "dims": self.dims,
            "pretension": self.pretension,
            "formulation": self.formulation,
            "reference_stiffness": self.reference_stiffness,
            "relative_error": self.relative_error,
            "reference": self.reference,
            **self.extra,
        }


def check_direction(direction: str, contact: str, dims: int) -> None:
    """Refuses an unknown direction or contact, and lateral or yaw in 2-D (one line)."""
    if direction not in DIRECTIONS:
        raise ValueError(f"direction must be one of {list(DIRECTIONS)}, got {direction!r}.")
    if contact not in CONTACTS:
        raise ValueError(f"contact must be one of {list(CONTACTS)}, got {contact!r}.")
    if direction in OUT_OF_PLANE and dims != 3:
        raise ValueError(
            f"direction {direction!r} moves the belt out of its plane: it needs dims 3 "
            f"(--dims 3), got dims {dims}."
        )


def _point_model(
    params: TyreParams, m: int, dims: int, pretension: str, sidewall: SidewallGeometry | None
) -> tuple[mujoco.MjModel, TyreModelConfig]:
    config = TyreModelConfig(
        m=m,
        dims=dims,
        rim=RimMount.FIXED,
        contact=False,
        gravity=0.0,
        scene=False,
        pretension=pretension,
        sidewall=sidewall,
    )
    return build_spec(params, config).compile(), config


def _node_force(direction: str, m: int, kinds: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """(load vector, displacement weights) of a point test; stiffness = load / (w . u)."""
    a = len(kinds)
    bottom = (3 * m) // 4  # theta = -pi/2
    f, w = np.zeros(a * m), np.zeros(a * m)
    if direction == "vertical":  # +z is -e_r at the bottom
        f[a * bottom + kinds.index("radial")] = -_POINT_FORCE
        w[a * bottom + kinds.index("radial")] = -1.0 / _POINT_FORCE
    elif direction == "longitudinal":  # +x is +e_theta at the bottom
        f[a * bottom + kinds.index("tangential")] = _POINT_FORCE
        w[a * bottom + kinds.index("tangential")] = 1.0 / _POINT_FORCE
    elif direction == "lateral":
        f[a * bottom + kinds.index("lateral")] = _POINT_FORCE
        w[a * bottom + kinds.index("lateral")] = 1.0 / _POINT_FORCE
    else:  # yaw: +-F on the neighbours at x = +-R sin(alpha); M / psi_z = 1 / (w . u)
        lat = kinds.index("lateral")
        front, rear = (bottom + 1) % m, bottom - 1
        f[a * front + lat], f[a * rear + lat] = _POINT_FORCE, -_POINT_FORCE
        lever = math.sin(2.0 * math.pi / m)  # R sin(alpha) / R: the radius cancels below
        # psi_z / M = (w_f - w_r) / (2 R s) / (2 F R s)
        w[a * front + lat], w[a * rear + lat] = 1.0, -1.0
        w /= 4.0 * _POINT_FORCE * lever**2
    return f, w


def point_stiffness(
    params: TyreParams | None = None,
    direction: str = "lateral",
    *,
    m: int = 128,
    dims: int = 3,
    pretension: str = "string",
    sidewall: SidewallGeometry | None = None,
) -> StiffnessResult:
    """The unloaded tyre on a fixed rim under a small force at the bottom node.

    Args:
        params: Tyre parameters (Table 1 if None); for ``equilibrium`` pass
            :func:`tyremjc.theory.inflated_state.equilibrium_params` (as the command does).
        direction: One of :data:`DIRECTIONS` (``lateral`` and ``yaw`` need dims 3).
        m: Belt elements [-], even, >= 8.
        dims: 2 or 3 [-].
        pretension: ``string``, ``inflated``, ``equilibrium`` or ``none`` (beam+string belt).
        sidewall: The string sidewall of ``equilibrium`` (None: the paper's, R = 0.3 m).

    Returns:
        MuJoCo's stiffness and the ring's.
    """
    params = params or TyreParams()
    check_direction(direction, "point", dims)
    model, config = _point_model(params, m, dims, pretension, sidewall)
    k, _, _ = modal3d.linear_model(model, config, method="inverse")
    f, w = _node_force(direction, m, config.node_dofs.kinds)
    u = np.linalg.solve(k, f)
    ref, what = reference_point_stiffness(
        params, direction, m=m, pretension=pretension, sidewall=sidewall
    )
    yaw_scale = params.radius**2 if direction == "yaw" else 1.0
    return StiffnessResult(
        direction=direction,
        contact="point",
        stiffness=float(yaw_scale / (w @ u)),
        load_n=0.0,
        m=m,
        dims=dims,
        pretension=str(config.pretension.value),
        formulation="exact",
        reference_stiffness=ref,
        reference=what,
        extra={"point_force_n": _POINT_FORCE},
    )


# The plate.


#: The out-of-plane plate tests that exist (the plate moved along y, turned about z).
PLATE_OUT_OF_PLANE = ("lateral", "yaw")
#: Whether every out-of-plane plate test exists (kept for callers of 0.3's first form).
LATERAL_TREAD = set(PLATE_OUT_OF_PLANE) == set(OUT_OF_PLANE)


def lateral_plate_message(direction: str) -> str:
    """Why an out-of-plane direction without a plate test is refused (one line)."""
    return f"--direction {direction} has no plate test; those are {list(PLATE_OUT_OF_PLANE)}."


def plate_lateral_stiffness(
    params: TyreParams,
    direction: str,
    *,
    load: float,
    m: int,
    pretension: str = "string",
    sidewall: SidewallGeometry | None = None,
    tread: TreadParams | None = None,
) -> StiffnessResult:
    """The cornering rig's plate moved sideways (lateral, N/m) or turned about z (yaw, N m/rad).

    ``tread``: the brush tread (None: the rolling rig's, a tyre file's ``[tread]`` else).

    ``yaw``'s reference: the bristles over the touching length in series with the ring's
    lateral Green's function (:func:`tyremjc.theory.brush.plate_yaw_stiffness`); with
    ``brush_only_stiffness`` (a rigid carcass), ``angle_rad`` and ``bristle_length_m``.

    Raises:
        ValueError: For a direction without a plate test (:func:`lateral_plate_message`).
    """
    if direction not in PLATE_OUT_OF_PLANE:
        raise ValueError(lateral_plate_message(direction))
    from tyremjc.sim import cornering
    from tyremjc.sim.roll_options import RollOptions
    from tyremjc.sim.tread3d import row_offsets
    from tyremjc.theory import brush

    tyre = ROLL_TYRE.replace(
        m=m, dims=3, pretension=pretension, sidewall=sidewall, tread=tread or ROLL_TYRE.tread
    )
    rig = RollOptions(tyre=tyre, load=load)
    ref = what = None
    if direction == "lateral":
        out = cornering.plate_lateral_stiffness(params, rig)
        value = out["lateral_stiffness_n_per_m"]
        extra = {"fz_n": float(out["fz_n"]), "displacement_m": float(out["displacement_m"])}
    else:
        out = cornering.plate_yaw_stiffness(params, rig)
        value = out["yaw_stiffness_nm_per_rad"]
        keys = ("fz_n", "angle_rad", "bristle_length_m", "contact_length_m", "patch_x_m")
        extra = {k: float(out[k]) for k in keys}
        t, length, offset = tyre.tread, out["bristle_length_m"], out["patch_x_m"]
        bed = (length, t.lateral_stiffness, t.brush_tangential_stiffness, row_offsets(t, params),
               offset)  # fmt: skip
        extra["brush_only_stiffness"] = brush.plate_yaw_stiffness(*bed)
        _, tension, follower, ring_params = ring_state(params, str(tyre.pretension.value), sidewall)
        tension = 0.0 if ring_params.pressure == 0 else tension
        ring = {"carcass": ring_params, "tension": tension, "follower": follower}
        ref = brush.plate_yaw_stiffness(*bed, **ring)
        what = "bristles in series with the ring's lateral Green's function over the patch"
    return StiffnessResult(
        direction=direction,
        contact="plate",
        load_n=float(load),
        m=m,
        dims=3,
        stiffness=float(value),
        pretension=str(tyre.pretension.value),
        formulation=str(tyre.formulation),
        reference_stiffness=ref,
        reference=what,
        extra=extra,
    )


@dataclasses.dataclass(frozen=True, kw_only=True)
class LongitudinalPlate:
    """The longitudinal plate test's record.

    Attributes:
        stiffness: -dFx / dx of the plate's force on the tyre against the rim point at the
            contact [N/m].
        displacement: The rim contact point's move along x (hold 2 - hold 1) [m].
        force_change: The plate's Fx change between the holds [N].
        contact_length: The touching samples' extent along x at the first hold [m].
        bristle_length: The belt length the touching samples stand for (their number
            times l / s) at the first hold [m]: the bristles' total stiffness over k_t.
        normal_force: The plate's Fz at the first hold [N].
        sliding_fraction: Share of the touching samples sliding at the second hold [-].
        spin_turn: The rim's turn between the holds (the spin servo's give) [rad].
        servo_force_change: The rim's x servo's force change between the holds [N]: at
            rest it balances the plate's, -force_change (the x momentum budget).
        timestep: Simulation step [s].
    """

    stiffness: float
    displacement: float
    force_change: float
    contact_length: float
    bristle_length: float
    normal_force: float
    sliding_fraction: float
    spin_turn: float
    servo_force_change: float
    timestep: float


def _plate_model(params: TyreParams, tyre: TyreModelConfig) -> mujoco.MjModel:
    config = tyre.replace(height=params.radius + tyre.tread.radius, contact=False)
    spec = build_spec(params, config)
    for name, joint, kp in (
        ("road_hold", names.RIM_ROAD_JOINT, _SERVO_GAIN),
        ("spin_hold", names.RIM_SPIN_JOINT, _SPIN_GAIN),
    ):
        act = spec.add_actuator(name=name, target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_position(kp=kp, kv=2.0 * math.sqrt(kp * _SERVO_MASS))
    return spec.compile()


def _contact_point_x(data: mujoco.MjData, rim: int, depth: float) -> float:
    """X of the rim-fixed point at the unloaded contact (depth below the axle) [m]."""
    return float(data.xpos[rim, 0] - data.xmat[rim].reshape(3, 3)[0, 2] * depth)


def plate_longitudinal(
    params: TyreParams | None = None,
    *,
    load: float = 3000.0,
    tyre: TyreModelConfig | None = None,
    amplitude: float = 2e-4,
    settle: float = 0.25,
    ramp: float = 0.15,
    hold: float = 0.1,
) -> LongitudinalPlate:
    """The tyre pressed on the plate through the brush tread, the spin held, moved along x.

    The load ramps in over ``ramp`` (half a cosine) and settles until ``settle``; the rim
    (its x servo's target) then moves by ``amplitude`` along +x over ``ramp`` (half a
    cosine: quasi-static, well below the lowest longitudinal mode) and holds for ``hold``.
    The plate's force and the rim's contact point are averaged over the last half of each
    hold.

    Args:
        params: Tyre parameters (Table 1 if None).
        load: Vertical load the plate carries [N], > 0.
        tyre: The tyre (``ROLL_TYRE`` if None: beam+string m = 64, ``sms``); the rim mount
            is set to ``roll`` and the carcass's dampers to the rig's
            (:func:`tyremjc.sim.roll_options.plate_tyre`: a quasi-static test).
        amplitude: The rim's move [m], nonzero (small: the bristles must stick; negative
            moves it backwards).
        settle: Time at which the loaded tyre is taken to be at rest [s].
        ramp: Load and move ramp time [s].
        hold: Hold time after the move [s].

    Returns:
        The slope and what it was measured with.
    """
    params = params or TyreParams()
    tyre = plate_tyre(tyre or ROLL_TYRE).replace(rim=RimMount.ROLL, scene=Scene(ground=(Floor(),)))
    for name, value in (("load", load), ("ramp", ramp), ("hold", hold), ("settle", settle)):
        check_positive(name, value)
    if not (math.isfinite(amplitude) and amplitude != 0):
        raise ValueError(f"amplitude must be finite and nonzero [m], got {amplitude!r}.")
    model = _plate_model(params, tyre)
    data = mujoco.MjData(model)
    tread = BrushTread(model, params, tyre.m, tyre.belt.dofs_per_node, tyre.tread, tyre.scene)
    vert = int(model.joint(names.RIM_VERTICAL_JOINT).dofadr[0])
    road_act = model.actuator("road_hold").id
    rim = model.body(names.RIM).id
    depth = params.radius + tyre.tread.radius
    weight = float(mujoco.mj_getTotalmass(model)) * tyre.gravity
    dt = float(model.opt.timestep)
    move_start = settle
    rows: list[tuple[float, float, float, float, float]] = []

    def force(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        t = float(data.time)
        s = min(1.0, t / ramp)
        q = tread.forces(model, data, dt)
        q[vert] += -(load * 0.5 * (1.0 - math.cos(math.pi * s)) - weight)
        x = min(1.0, max(0.0, (t - move_start) / ramp))
        data.ctrl[road_act] = amplitude * 0.5 * (1.0 - math.cos(math.pi * x))
        data.qfrc_applied[:] = q
        servo = float(data.actuator_force[road_act])  # of the last step: steady in the holds
        rows.append((t, tread.last_fx, tread.last_fz, _contact_point_x(data, rim, depth), servo))

    snapshots = {}

    def stop(model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        t = float(data.time)
        if "first" not in snapshots and t >= move_start:
            st = tread.state
            snapshots["first"] = (tread.contact_length, int(st.in_contact.sum()))
        return False

    duration = move_start + ramp + hold
    stepping.run(model, data, duration, force=force, stop=stop, check_every=20, what="plate")
    table = np.array(rows)
    t = table[:, 0]
    first = (t >= move_start - 0.5 * hold) & (t < move_start)
    second = t >= duration - 0.5 * hold
    fx1, fz1, x1, s1 = table[first, 1:].mean(axis=0)
    fx2, _, x2, s2 = table[second, 1:].mean(axis=0)
    st = tread.state
    touching = st.in_contact
    spin = model.joint(names.RIM_SPIN_JOINT)
    chord = 2.0 * params.radius * math.sin(math.pi / tyre.m)
    return LongitudinalPlate(
        stiffness=float(-(fx2 - fx1) / (x2 - x1)),
        displacement=float(x2 - x1),
        force_change=float(fx2 - fx1),
        contact_length=float(snapshots["first"][0]),
        bristle_length=snapshots["first"][1] * chord / tyre.tread.brush_samples,
        normal_force=float(fz1),
        sliding_fraction=float(st.sliding[touching].mean()) if touching.any() else 0.0,
        spin_turn=float(data.qpos[spin.qposadr[0]]),
        servo_force_change=float(s2 - s1),
        timestep=dt,
    )


def plate_vertical_brush(
    params: TyreParams | None = None,
    *,
    load: float = 3000.0,
    tyre: TyreModelConfig | None = None,
    step: float = 0.1,
    settle: float = 0.25,
    ramp: float = 0.15,
    hold: float = 0.1,
) -> tuple[float, float]:
    """The vertical plate stiffness on the brush tread: the load (1 - step) F, then (1 + step) F.

    The same rig as :func:`plate_longitudinal` (the rim held along x and in spin, the load
    on the free vertical slide, ramps of half a cosine, the carcass's dampers the rig's:
    :func:`~tyremjc.sim.roll_options.plate_tyre`); the slope of the plate's normal
    force against the axle's descent between the two holds (their last halves averaged).
    A second contact model beside :func:`tyremjc.sim.statics.load_deflection`'s MuJoCo
    contact: the brush samples follow the belt's curve between nodes, so the patch does
    not grow in node steps.

    Returns:
        (stiffness [N/m], axle descent from the unloaded radius at F (interpolated) [m]).
    """
    params = params or TyreParams()
    tyre = plate_tyre(tyre or ROLL_TYRE).replace(rim=RimMount.ROLL, scene=Scene(ground=(Floor(),)))
    for name, value in (("load", load), ("step", step), ("ramp", ramp), ("hold", hold)):
        check_positive(name, value)
    model = _plate_model(params, tyre)
    data = mujoco.MjData(model)
    tread = BrushTread(model, params, tyre.m, tyre.belt.dofs_per_node, tyre.tread, tyre.scene)
    vert = int(model.joint(names.RIM_VERTICAL_JOINT).dofadr[0])
    rim = model.body(names.RIM).id
    weight = float(mujoco.mj_getTotalmass(model)) * tyre.gravity
    dt = float(model.opt.timestep)
    low, high = (1.0 - step) * load, (1.0 + step) * load
    rows: list[tuple[float, float, float]] = []

    def force(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        t = float(data.time)
        first = 0.5 * (1.0 - math.cos(math.pi * min(1.0, t / ramp)))
        second = 0.5 * (1.0 - math.cos(math.pi * min(1.0, max(0.0, (t - settle) / ramp))))
        q = tread.forces(model, data, dt)
        q[vert] += -(low * first + (high - low) * second - weight)
        data.qfrc_applied[:] = q
        rows.append((t, tread.last_fz, float(data.xpos[rim, 2])))

    duration = settle + ramp + hold
    stepping.run(model, data, duration, force=force, check_every=20, what="plate")
    table = np.array(rows)
    t = table[:, 0]
    fz1, z1 = table[(t >= settle - 0.5 * hold) & (t < settle), 1:].mean(axis=0)
    fz2, z2 = table[t >= duration - 0.5 * hold, 1:].mean(axis=0)
    unloaded = params.radius + tyre.tread.radius
    return float(-(fz2 - fz1) / (z2 - z1)), float(unloaded - 0.5 * (z1 + z2))


def plate_stiffness(
    params: TyreParams | None = None,
    direction: str = "vertical",
    *,
    load: float = 3000.0,
    m: int = 64,
    dims: int = 2,
    pretension: str = "string",
    sidewall: SidewallGeometry | None = None,
    tread: TreadParams | None = None,
) -> StiffnessResult:
    """The plate test of one direction (the module docstring).

    Args:
        params: Tyre parameters (Table 1 if None).
        direction: ``vertical`` or ``longitudinal`` (``lateral`` and ``yaw``:
            :func:`plate_lateral_stiffness`).
        load: Vertical load [N], > 0.
        m: Belt elements [-] (>= 64 for the brush tread).
        dims: 2 or 3 [-].
        pretension: The belt's pretension.
        sidewall: The string sidewall of ``equilibrium`` (None: the paper's).
        tread: The brush tread (None: the rolling rig's); a tyre file's ``[tread]``.

    Returns:
        The slope; ``longitudinal`` with the carcass-and-bristles series reference.
    """
    params = params or TyreParams()
    check_direction(direction, "plate", dims)
    check_positive("load", load)
    if direction in OUT_OF_PLANE:
        return plate_lateral_stiffness(
            params, direction, load=load, m=m, pretension=pretension, sidewall=sidewall,
            tread=tread,
        )  # fmt: skip
    common = {
        "direction": direction,
        "contact": "plate",
        "load_n": float(load),
        "m": m,
        "dims": dims,
    }
    tread = tread or ROLL_TYRE.tread
    if direction == "vertical":
        tyre = ROLL_TYRE.replace(
            m=m, dims=dims, pretension=pretension, sidewall=sidewall, tread=tread
        )
        brush, deflection = plate_vertical_brush(params, load=load, tyre=tyre)
        static = STATIC_TYRE.replace(m=m, dims=dims, pretension=pretension, sidewall=sidewall)
        loads = (0.9 * load, load, 1.1 * load)
        curve = load_deflection(params, loads, StaticOptions(tyre=static))
        slope = (loads[2] - loads[0]) / (curve.deflection[2] - curve.deflection[0])
        return StiffnessResult(
            **common,
            stiffness=brush,
            pretension=str(tyre.pretension.value),
            formulation=str(tyre.formulation),
            extra={
                "deflection_m": deflection,
                "mujoco_contact_stiffness": float(slope),
                "mujoco_contact_deflection_m": float(curve.deflection[1]),
                "mujoco_contact_formulation": str(static.formulation),
            },
        )
    tyre = ROLL_TYRE.replace(m=m, dims=dims, pretension=pretension, sidewall=sidewall, tread=tread)
    plate = plate_longitudinal(params, load=load, tyre=tyre)
    ref = series_longitudinal_stiffness(
        params,
        plate.bristle_length,
        bristle_stiffness=tyre.tread.brush_tangential_stiffness,
        pretension=str(tyre.pretension.value),
        sidewall=sidewall,
    )
    return StiffnessResult(
        **common,
        stiffness=plate.stiffness,
        pretension=str(tyre.pretension.value),
        formulation=str(tyre.formulation),
        reference_stiffness=ref,
        reference="ring tangential Green's function over the touching bristles' length, "
        "in series with the bristles",
        extra={
            "displacement_m": plate.displacement,
            "contact_length_m": plate.contact_length,
            "bristle_length_m": plate.bristle_length,
            "normal_force_n": plate.normal_force,
            "sliding_fraction": plate.sliding_fraction,
            "spin_turn_rad": plate.spin_turn,
        },
    )
