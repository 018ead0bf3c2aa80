"""Manoeuvres of the car (:mod:`tyremjc.model.vehicle`) on point-contact or flexible tyres.

The tyres: point-contact brush tyres (:mod:`tyremjc.sim.point_tyre`), or four flexible
tyres co-simulated with the car (``CarOptions.tyres = "flexible"``,
:mod:`tyremjc.sim.vehicle_tyres`: each its own MuJoCo model, settled first under its
static load, the car built to stand on them).

Straight running, step steer, sine steer, steady circle and braking at a held speed: a PI
speed controller sets the driven axle's drive torque (split equally between its wheels,
an open differential's torque split), both front wheels take the same road-wheel steer
angle (parallel steer: the single-track model's one delta), and the brake manoeuvre
applies brake torques (front share 65 %) with the drive off; the cleat manoeuvre
(flexible tyres) runs straight over a cleat across the road (:mod:`tyremjc.sim.vehicle_cleat`).
Measured at the chassis
frame's origin (the whole car's centre of gravity at rest), in vehicle axes (ISO 8855,
the chassis's heading): yaw rate, lateral acceleration (the tyre forces' sum over the
mass: Newton, no differencing), sideslip, the four tyre loads; steady values are means
over the last ``window`` seconds.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

import mujoco
import numpy as np

from tyremjc._checks import check_positive
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.vehicle import CORNERS
from tyremjc.model.vehicle import VehicleModelConfig
from tyremjc.model.vehicle import corner_geometry
from tyremjc.model.vehicle import vehicle_model
from tyremjc.params import TyreParams
from tyremjc.sim import vehicle_cleat
from tyremjc.sim.point_tyre import PointTyreParams
from tyremjc.sim.point_tyre import PointTyres
from tyremjc.theory.single_track import SingleTrack
from tyremjc.theory.vehicle_params import VehicleParams

__all__ = [
    "MANOEUVRES",
    "TYRES",
    "car_timestep",
    "manoeuvre_duration",
    "CarFrames",
    "CarOptions",
    "run_manoeuvre",
    "simulate",
]

MANOEUVRES = ("straight", "step-steer", "sine-steer", "circle", "brake", "cleat")
TYRES = ("point", "flexible")


@dataclasses.dataclass(frozen=True, kw_only=True)
class CarOptions:
    """The car, its tyres and its controllers (SI units).

    Attributes:
        vehicle: The car.
        model: The MjSpec's choices (wheel, steering servo, time step).
        front_tyre: One front tyre.
        rear_tyre: One rear tyre.
        drive: "rear" or "front": the driven axle.
        speed_gain: Speed controller's proportional gain [1/s] (torque m R k_p e).
        speed_integral_gain: Its integral gain [1/s^2].
        brake_deceleration: The brake manoeuvre's demanded deceleration [m/s^2].
        brake_front_share: Front share of the brake torque [-], in (0, 1).
        tyres: ``point`` (the point-contact brush tyres ``front_tyre``, ``rear_tyre``) or
            ``flexible`` (four flexible 3-D tyres, :mod:`tyremjc.sim.vehicle_tyres`, of
            ``tyre_params`` and ``tyre_model``; ``front_tyre`` and ``rear_tyre`` then only
            carry the cornering stiffnesses the single-track reference uses).
        tyre_params: The flexible tyres' parameters (Table 1 if None).
        tyre_model: The flexible tyres' model (the cornering rig's if None).
        workers: Threads the flexible tyres run in (1: in turn).
    """

    vehicle: VehicleParams = dataclasses.field(default_factory=VehicleParams)
    model: VehicleModelConfig = dataclasses.field(default_factory=VehicleModelConfig)
    front_tyre: PointTyreParams = dataclasses.field(
        default_factory=lambda: PointTyreParams(cornering_stiffness=55e3)
    )
    rear_tyre: PointTyreParams = dataclasses.field(
        default_factory=lambda: PointTyreParams(cornering_stiffness=60e3)
    )
    drive: str = "rear"
    speed_gain: float = 2.0
    speed_integral_gain: float = 1.0
    brake_deceleration: float = 4.0
    brake_front_share: float = 0.65
    tyres: str = "point"
    tyre_params: TyreParams | None = None
    tyre_model: TyreModelConfig | None = None
    workers: int = 1

    def __post_init__(self) -> None:
        """Validates the controller fields; each error names its field and range."""
        if self.tyres not in TYRES:
            raise ValueError(f"tyres must be one of {TYRES}, got {self.tyres!r}.")
        if self.drive not in ("rear", "front"):
            raise ValueError(f"drive must be 'rear' or 'front', got {self.drive!r}.")
        for name in ("speed_gain", "speed_integral_gain", "brake_deceleration"):
            check_positive(name, getattr(self, name))
        if not 0.0 < self.brake_front_share < 1.0:
            raise ValueError(
                f"brake_front_share must be in (0, 1), got {self.brake_front_share!r}."
            )

    def single_track(self) -> SingleTrack:
        """The linear single-track car with these tyres' cornering stiffnesses."""
        return SingleTrack.from_vehicle(
            self.vehicle, self.front_tyre.cornering_stiffness, self.rear_tyre.cornering_stiffness
        )


def _start(model, data, options: CarOptions, speed: float) -> None:
    """The car at rest on its static tyre loads, rolling at ``speed``."""
    mujoco.mj_resetData(model, data)
    data.qvel[0] = speed
    geometry = corner_geometry(options.vehicle, options.model)
    for c in CORNERS:
        dof = model.jnt_dofadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, f"{c}_spin")]
        data.qvel[dof] = speed / geometry[c]["z"]
    mujoco.mj_forward(model, data)


def _build(options: CarOptions, speed: float, roads: dict | None = None):
    """The car's model and its tyres (flexible ones settled under the static loads).

    ``roads``: each corner's road (a :class:`~tyremjc.model.scene.Scene` in its tyre's road
    coordinate, 0 where the run begins), flexible tyres only; None: the flat road.
    """
    wheels = [f"{c}_wheel" for c in CORNERS]
    if options.tyres == "point":
        model = vehicle_model(options.vehicle, options.model)
        params = [options.front_tyre if c[0] == "f" else options.rear_tyre for c in CORNERS]
        return model, PointTyres(model, wheels, params), None
    from tyremjc.sim.flex_tyre import FlexibleTyre
    from tyremjc.sim.vehicle_tyres import FlexibleTyres

    roads = roads or {}
    built = [
        FlexibleTyre(options.tyre_params, options.tyre_model, road=roads.get(c)) for c in CORNERS
    ]
    loads = [corner_geometry(options.vehicle, options.model)[c]["tyre_load"] for c in CORNERS]
    settled = [t.settle(f, speed) for t, f in zip(built, loads, strict=True)]
    vehicle, config = _flexible_car(options, built[0], loads, settled)
    model = vehicle_model(vehicle, config)
    tyres = FlexibleTyres(model, wheels, built=built, workers=options.workers)
    return model, tyres, settled


def car_timestep(step: float, tyre_step: float) -> float:
    """The car's step on co-simulated tyres: ``step`` rounded to a whole number of them.

    Args:
        step: The car's own step [s].
        tyre_step: The tyres' step [s]; the result is at least one of them.
    """
    return max(1, round(step / tyre_step)) * tyre_step


def _flexible_car(options: CarOptions, tyre, loads: list, settled: list):
    """The car whose ``qpos0`` stands on the settled tyres: (VehicleParams, model config).

    The car places each wheel centre at R_0 - F / k_t (:func:`corner_geometry`); the two
    axles' settled heights H at their loads F fix R_0 and k_t (the secant of the tyre's
    load-deflection curve through them), so that the springs' preloads, the chassis and the
    wheels start in equilibrium. The wheel body takes the tyre model's mass and rigid spin
    inertia (the host carries the belt as if rigid: :mod:`tyremjc.sim.flex_tyre`); the car
    steps a whole number of the tyres' steps.
    """
    front = [0.5 * (loads[0] + loads[1]), 0.5 * (settled[0]["height"] + settled[1]["height"])]
    rear = [0.5 * (loads[2] + loads[3]), 0.5 * (settled[2]["height"] + settled[3]["height"])]
    k_t = options.vehicle.tyre_vertical_stiffness
    if abs(front[0] - rear[0]) > 1.0 and rear[1] > front[1]:
        k_t = (front[0] - rear[0]) / (rear[1] - front[1])
    radius = 0.5 * (front[1] + front[0] / k_t + rear[1] + rear[0] / k_t)
    dt = tyre.dt
    config = dataclasses.replace(
        options.model,
        timestep=car_timestep(options.model.timestep, dt),
        wheel_radius=radius,
        wheel_mass=tyre.mass,
        wheel_spin_inertia=tyre.spin_inertia,
    )
    return dataclasses.replace(options.vehicle, tyre_vertical_stiffness=k_t), config


def _start_on(model, data, options: CarOptions, speed: float, settled) -> None:
    """:func:`_start`, then each wheel at its settled tyre's spin and loaded height.

    :func:`_flexible_car`'s geometry already puts the wheels there (the slides move by
    rounding only); the spins are the settled ones.
    """
    _start(model, data, options, speed)
    if settled is None:
        return
    for c, state in zip(CORNERS, settled, strict=True):
        slide = model.joint(f"{c}_suspension")
        wheel = model.body(f"{c}_wheel").id
        data.qpos[slide.qposadr[0]] += state["height"] - data.xpos[wheel][2]
        data.qvel[model.joint(f"{c}_spin").dofadr[0]] = state["spin"]
    mujoco.mj_forward(model, data)


def _vehicle_frame(data) -> tuple[np.ndarray, np.ndarray, float]:
    """Heading and lateral unit vectors of the chassis (horizontal) and its yaw rate."""
    x = data.xmat[1].reshape(3, 3)[:, 0]
    heading = np.array([x[0], x[1], 0.0]) / math.hypot(x[0], x[1])
    lateral = np.array([-heading[1], heading[0], 0.0])
    yaw_rate = float(data.cvel[1][2])  # world-frame angular velocity z of the chassis
    return heading, lateral, yaw_rate


def simulate(
    options: CarOptions,
    speed: float,
    duration: float,
    steer: Callable[[float], float],
    *,
    brake_from: float | None = None,
    stop_speed: float = 0.0,
    record_every: int = 0,
    roads: dict | None = None,
) -> dict[str, np.ndarray | float]:
    """Runs the car; returns its time series and the wall time.

    Args:
        options: The car.
        speed: Initial and target speed [m/s].
        duration: Simulated time [s].
        steer: Road-wheel steer angle delta(t) [rad], positive to the left.
        brake_from: Time the brakes come on and the drive goes off [s] (None: never).
        stop_speed: With braking, stop once the speed falls below this [m/s].
        record_every: Keep the state every this many steps for a video (0: none).
        roads: Each corner's road under its flexible tyre (``{"fl": Scene, ...}``, the
            tyre's road coordinate: 0 where the run begins, along the heading), e.g. a
            cleat; None: the flat road.

    Returns:
        ``t``, ``steer``, ``speed``, ``yaw_rate``, ``lateral_acceleration``,
        ``longitudinal_acceleration``, ``sideslip`` (each (n,)), ``loads`` (n, 4),
        ``power_in``, ``power_slide``, ``power_storage`` (n,) summed over the tyres,
        ``pitch`` (ISO: nose down positive) [rad], ``vertical_acceleration`` (the whole
        car's: the road loads over the mass, less g) [m/s^2], ``fx`` (n, 4) [N],
        ``wall_s``; with ``record_every``, ``frames``: :class:`CarFrames`.
    """
    if roads is not None and options.tyres != "flexible":
        raise ValueError("roads need the flexible tyres (options.tyres = 'flexible').")
    model, tyres, settled = _build(options, speed, roads)
    try:
        return _run(
            model, tyres, settled, options, speed, duration, steer, brake_from, stop_speed,
            record_every,
        )  # fmt: skip
    finally:  # the tyres' threads, if any
        if hasattr(tyres, "close"):
            tyres.close()


def _run(
    model: mujoco.MjModel,
    tyres,
    settled: list[dict] | None,
    options: CarOptions,
    speed: float,
    duration: float,
    steer: Callable[[float], float],
    brake_from: float | None,
    stop_speed: float,
    record_every: int,
) -> dict[str, np.ndarray | float]:
    """:func:`simulate`'s loop on the built car (its arguments; the caller closes ``tyres``)."""
    data = mujoco.MjData(model)
    _start_on(model, data, options, speed, settled)
    dt = model.opt.timestep
    n = int(round(duration / dt))
    steer_act = [model.actuator(f"{c}_steer_servo").id for c in ("fl", "fr")]
    torque_act = [model.actuator(f"{c}_wheel_torque").id for c in CORNERS]
    keys = ("t", "steer", "speed", "yaw_rate", "lateral_acceleration",
            "longitudinal_acceleration", "sideslip", "power_in", "power_slide",
            "power_storage", "roll", "cg_height", "cg_shift", "spin_momentum", "pitch",
            "vertical_acceleration")  # fmt: skip
    out = {k: np.zeros(n) for k in keys}
    out["loads"] = np.zeros((n, 4))
    out["fx"] = np.zeros((n, 4))
    spin = [model.jnt_dofadr[model.joint(f"{c}_spin").id] for c in CORNERS]
    spin_inertia = float(model.body_inertia[model.body("fl_wheel").id][1])
    integral = 0.0
    frames = _Recorder(record_every)
    wall = time.perf_counter()
    for k in range(n):
        t = data.time
        heading, lateral, yaw_rate = _vehicle_frame(data)
        v = data.qvel[:3]
        u = float(v @ heading)
        delta = steer(t)
        data.ctrl[steer_act] = delta
        braking = brake_from is not None and t >= brake_from
        if not braking:
            integral += (speed - u) * dt
        torques = _torques(options, braking, speed - u, integral)
        data.ctrl[torque_act] = torques
        tyres.step(model, data)
        out["t"][k], out["steer"][k], out["speed"][k] = t, delta, u
        out["yaw_rate"][k] = yaw_rate
        out["sideslip"][k] = math.atan2(float(v @ lateral), u)
        out["spin_momentum"][k] = spin_inertia * data.qvel[spin].sum()
        _record(out, k, data, tyres, options.vehicle, (heading, lateral))
        frames.add(k, data, tyres)
        if brake_from is not None and t >= brake_from and u < stop_speed:
            out = {key: val[: k + 1] for key, val in out.items()}
            break
    out["wall_s"] = time.perf_counter() - wall
    if record_every:
        out["frames"] = frames.result()
    return out


def _record(out: dict, k: int, data, tyres, vehicle: VehicleParams, axes: tuple) -> None:
    """Row ``k`` of the tyre forces' series (after the step's tyre forces are set)."""
    heading, lateral = axes
    m = vehicle.mass
    force = data.xfrc_applied[[tyres.ids]][0, :, :3].sum(axis=0)
    out["lateral_acceleration"][k] = float(force @ lateral) / m
    out["longitudinal_acceleration"][k] = float(force @ heading) / m
    # The whole car's (the belts' motion relative to the hubs included): the road's loads
    # over the mass, not xfrc_applied (the road's wrench less the belts' momentum rates).
    out["vertical_acceleration"][k] = float(np.sum(tyres.fz)) / m - vehicle.gravity
    out["loads"][k], out["fx"][k] = tyres.fz, tyres.fx
    frame = data.xmat[1].reshape(3, 3)
    out["pitch"][k] = -math.asin(float(frame[2, 0]))
    out["roll"][k] = -math.asin(float(frame[:, 2] @ lateral))
    cg = data.subtree_com[1]  # the whole car's centre of gravity (chassis is the root)
    out["cg_height"][k] = cg[2]
    out["cg_shift"][k] = float((cg - data.xpos[tyres.ids].mean(axis=0)) @ lateral)
    out["power_in"][k] = tyres.power_in.sum()
    out["power_slide"][k] = tyres.power_slide.sum()
    out["power_storage"][k] = tyres.power_storage.sum() + tyres.power_vertical_damping.sum()


@dataclasses.dataclass(frozen=True)
class CarFrames:
    """The car's recorded states for a video (after each recorded step's tyre forces).

    Attributes:
        t: Times, shape (n,) [s].
        qpos: Positions, shape (n, nq) [m, rad].
        forces: Each tyre's road force on its wheel, world axes, shape (n, 4, 3) [N]
            (:data:`~tyremjc.model.vehicle.CORNERS` order).
        points: Where each tyre's force acts: the road point below the wheel centre,
            shape (n, 4, 3) [m].
    """

    t: np.ndarray
    qpos: np.ndarray
    forces: np.ndarray
    points: np.ndarray


class _Recorder:
    """Keeps every ``every``-th step's state and tyre forces (nothing if ``every`` is 0)."""

    def __init__(self, every: int) -> None:
        if every < 0:
            raise ValueError(f"record_every must be >= 0, got {every!r}.")
        self.every = every
        self.rows: dict[str, list] = {"t": [], "qpos": [], "forces": [], "points": []}

    def add(self, k: int, data: mujoco.MjData, tyres: PointTyres) -> None:
        if not self.every or k % self.every:
            return
        points = np.array(data.xpos[tyres.ids])
        points[:, 2] = 0.0
        self.rows["t"].append(data.time)
        self.rows["qpos"].append(np.array(data.qpos))
        self.rows["forces"].append(np.array(data.xfrc_applied[tyres.ids, :3]))
        self.rows["points"].append(points)

    def result(self) -> CarFrames:
        return CarFrames(**{k: np.asarray(v) for k, v in self.rows.items()})


def _torques(options: CarOptions, braking: bool, error: float, integral: float) -> np.ndarray:
    """The four wheel torques [N m]: brakes (65 % front), or the PI drive on one axle."""
    m, radius = options.vehicle.mass, options.model.wheel_radius
    if braking:
        front = options.brake_front_share
        total = m * options.brake_deceleration * radius
        return -0.5 * total * np.array([front, front, 1.0 - front, 1.0 - front])
    torques = np.zeros(4)
    drive = m * radius * (options.speed_gain * error + options.speed_integral_gain * integral)
    torques[[0, 1] if options.drive == "front" else [2, 3]] = 0.5 * drive
    return torques


def _steady(series: dict, window: float) -> dict[str, float]:
    """Means over the last ``window`` seconds."""
    sel = series["t"] >= series["t"][-1] - window
    return {k: series[k][sel].mean(axis=0) for k in series if k not in ("wall_s",)}


def _steer_fn(manoeuvre: str, delta: float, frequency: float) -> Callable[[float], float]:
    if manoeuvre == "step-steer":  # a 0.05 s ramp from t = 0.5 s
        return lambda t: delta * min(max((t - 0.5) / 0.05, 0.0), 1.0)
    if manoeuvre == "circle":  # a 1 s ramp from t = 0.5 s
        return lambda t: delta * min(max((t - 0.5) / 1.0, 0.0), 1.0)
    if manoeuvre == "sine-steer":
        return lambda t: delta * math.sin(2.0 * math.pi * frequency * t)
    return lambda t: 0.0


_DURATIONS = {
    "straight": 2.0,
    "step-steer": 4.0,
    "sine-steer": 5.0,
    "circle": 8.0,
    "brake": 6.0,
    "cleat": 1.6,  # the default pass at 40 km/h; a run's own: vehicle_cleat.duration
}


def manoeuvre_duration(manoeuvre: str) -> float:
    """The simulated time of a manoeuvre [s] (the brake's at most: it stops at half speed)."""
    if manoeuvre not in _DURATIONS:
        raise ValueError(f"manoeuvre must be one of {MANOEUVRES}, got {manoeuvre!r}.")
    return _DURATIONS[manoeuvre]


def run_manoeuvre(
    manoeuvre: str,
    *,
    speed: float,
    steer: float,
    options: CarOptions | None = None,
    frequency: float = 0.5,
    window: float = 0.5,
    record_every: int = 0,
    cleat_pass=None,
) -> dict:
    """One manoeuvre; the ``tyremjc vehicle`` result (see docs/vehicle.md for the keys).

    Args:
        manoeuvre: One of :data:`MANOEUVRES`.
        speed: Speed [m/s] (held by the controller, the brake manoeuvre's start).
        steer: Road-wheel steer angle [rad] (step size, sine amplitude, circle steer).
        options: The car (default :class:`CarOptions`).
        frequency: The sine steer's frequency [Hz].
        window: The averaging window of the steady values [s].
        record_every: Keep the state every this many steps (``frames``, a
            :class:`CarFrames`, for :mod:`tyremjc.viz.vehicle_video`; 0: none).
        cleat_pass: The ``cleat`` manoeuvre's cleat and run
            (:class:`tyremjc.sim.vehicle_cleat.CleatPass`; its default if None).

    Returns:
        The result dictionary (numbers; ``series`` holds the time series as lists; with
        ``record_every``, ``frames``).
    """
    if manoeuvre not in MANOEUVRES:
        raise ValueError(f"manoeuvre must be one of {MANOEUVRES}, got {manoeuvre!r}.")
    options = options or CarOptions()
    series, cleat = _series(manoeuvre, options, speed, steer, frequency, record_every, cleat_pass)
    frames = series.pop("frames", None)
    vehicle = options.vehicle
    worst = float(np.max(np.abs(series["sideslip"])))
    slowed = manoeuvre != "brake" and series["speed"].min() < 0.5 * speed
    if worst > math.radians(15.0) or slowed:
        raise ValueError(
            f"the car lost control in the {manoeuvre} (sideslip up to {math.degrees(worst):.0f} "
            f"deg, speed down to {series['speed'].min():.1f} m/s): the steer {steer!r} rad is "
            "past the tyres' grip at this speed; use a smaller steer angle."
        )
    values = _values(series, manoeuvre, frequency, window)
    result = {
        "manoeuvre": manoeuvre,
        "yaw_rate_rad_s": float(values["yaw_rate"]),
        "lateral_acceleration_m_s2": float(values["lateral_acceleration"]),
        "sideslip_deg": math.degrees(float(values["sideslip"])),
        "wheel_loads_n": {c: float(f) for c, f in zip(CORNERS, values["loads"], strict=True)},
        "speed_mps": float(values["speed"]),
        "roll_deg": math.degrees(float(values["roll"])),
        "yaw_rate_gain": None,
        "understeer_gradient_deg_per_g": None,
        "real_time_factor": float(series["t"][-1] / series["wall_s"]),
    }
    _manoeuvre_keys(result, manoeuvre, steer, values, vehicle)
    names = ["t", "steer", "speed", "yaw_rate", "lateral_acceleration", "sideslip"]
    result["vehicle"] = _vehicle_keys(options, speed)
    if cleat is None:
        result["single_track"] = _reference(options.single_track(), manoeuvre, speed, frequency)
        result["tyre"] = "point-brush" if options.tyres == "point" else "flexible-3d"
    else:  # the in-plane tyre: no cornering, no single-track reference
        result["cleat"] = cleat
        result["single_track"], result["tyre"] = None, "flexible-2d"
        for key in ("front_cornering_stiffness_n_per_rad", "rear_cornering_stiffness_n_per_rad"):
            result["vehicle"][key] = None
        names.append("loads")
    result["series"] = {k: np.asarray(series[k]).tolist() for k in names}
    if frames is not None:
        result["frames"] = frames
    return result


def _manoeuvre_keys(
    result: dict, manoeuvre: str, steer: float, values: dict, vehicle: VehicleParams
) -> None:
    """Adds the gain, the circle's understeer and load transfer, the brake's deceleration."""
    if manoeuvre in ("step-steer", "sine-steer", "circle") and steer != 0.0:
        result["yaw_rate_gain"] = result["yaw_rate_rad_s"] / abs(steer)
        if manoeuvre != "sine-steer":
            result["yaw_rate_gain"] = result["yaw_rate_rad_s"] / steer
    if manoeuvre == "circle":
        a_y = result["lateral_acceleration_m_s2"]
        r = result["yaw_rate_rad_s"]
        u = result["speed_mps"]
        k_us = (steer - vehicle.wheelbase * r / u) / a_y  # delta = L/R + K_us a_y, R = u/r
        result["understeer_gradient_deg_per_g"] = math.degrees(k_us) * vehicle.gravity
        result["load_transfer"] = _load_transfer(vehicle, values)
    if manoeuvre == "brake":
        result["deceleration_m_s2"] = -float(values["longitudinal_acceleration"])


def _series(manoeuvre, options, speed, steer, frequency, record_every, cleat_pass):
    """The manoeuvre's run: (its series, the ``cleat`` keys or None)."""
    if manoeuvre != "cleat":
        series = simulate(
            options, speed, _DURATIONS[manoeuvre], _steer_fn(manoeuvre, steer, frequency),
            brake_from=0.5 if manoeuvre == "brake" else None, stop_speed=0.5 * speed,
            record_every=record_every,
        )  # fmt: skip
        return series, None
    if options.tyres != "flexible":  # on the flexible tyres, over a cleat across the road
        raise ValueError("the cleat manoeuvre needs the flexible tyres (tyres='flexible').")
    run = cleat_pass or vehicle_cleat.CleatPass()
    geometry = corner_geometry(options.vehicle, options.model)
    x_cleat, length = vehicle_cleat.duration(geometry, run, speed)
    series = simulate(
        options, speed, length, lambda t: 0.0, record_every=record_every,
        roads=vehicle_cleat.roads_for(geometry, run.cleat, x_cleat),
    )  # fmt: skip
    return series, vehicle_cleat.cleat_keys(series, geometry, run, speed)


def _vehicle_keys(options: CarOptions, speed: float) -> dict[str, object]:
    """The result's ``vehicle``: the car and its axles' cornering stiffnesses (two tyres)."""
    vehicle = options.vehicle
    return {
        "mass_kg": vehicle.mass,
        "wheelbase_m": vehicle.wheelbase,
        "cg_to_front_axle_m": vehicle.cg_to_front_axle,
        "cg_height_m": vehicle.cg_height,
        "track_m": 0.5 * (vehicle.track_front + vehicle.track_rear),
        "speed_mps": speed,
        "drive": options.drive,
        "front_cornering_stiffness_n_per_rad": 2.0 * options.front_tyre.cornering_stiffness,
        "rear_cornering_stiffness_n_per_rad": 2.0 * options.rear_tyre.cornering_stiffness,
    }


def _values(series: dict, manoeuvre: str, frequency: float, window: float) -> dict:
    """The reported values: steady means, the sine's amplitudes, braking means."""
    if manoeuvre == "sine-steer":  # amplitudes over the last period
        sel = series["t"] >= series["t"][-1] - 1.0 / frequency
        values = {k: 0.5 * np.ptp(series[k][sel], axis=0) for k in series if k != "wall_s"}
        values["speed"] = series["speed"][sel].mean()
        values["loads"] = series["loads"][sel].mean(axis=0)
        return values
    if manoeuvre == "brake":
        sel = series["t"] >= 1.0
        return {k: series[k][sel].mean(axis=0) for k in series if k != "wall_s"}
    return _steady(series, window)


def _load_transfer(vehicle: VehicleParams, values: dict) -> dict[str, float]:
    """Lateral load transfer: measured, m a_y h / T, and with the centre of gravity's shift.

    Measured: half the outer wheels' load less the inner's, (sum F_out - sum F_in) / 2.
    The roll-axis simplification: the car rolls about the road line, so the moment
    balance about it gives Delta F T = m a_y h_cg - m g y_cg + r H, with h_cg the centre of
    gravity's height and y_cg its lateral shift from the wheels' mid line (outwards in a
    turn: the sprung mass rolls), both measured from MuJoCo's state (``subtree_com``), and
    r H the wheels' gyroscopic moment (yaw rate r times their spin momentum H).
    """
    loads = dict(zip(CORNERS, values["loads"], strict=True))
    a_y = float(values["lateral_acceleration"])
    sign = 1.0 if a_y >= 0.0 else -1.0  # left turn: the right wheels are outside
    measured = 0.5 * sign * (loads["fr"] + loads["rr"] - loads["fl"] - loads["rl"])
    track = 0.5 * (vehicle.track_front + vehicle.track_rear)
    h_cg, y_cg = float(values["cg_height"]), float(values["cg_shift"])
    gyro = float(values["yaw_rate"]) * float(values["spin_momentum"])
    moment = vehicle.mass * (a_y * h_cg - vehicle.gravity * y_cg)
    return {
        "measured_n": float(measured),
        "simple_n": abs(vehicle.lateral_load_transfer(a_y)),
        "with_cg_shift_n": sign * moment / track,
        "with_cg_shift_and_gyroscopic_n": sign * (moment + gyro) / track,
        "cg_shift_m": y_cg,
    }


def _reference(reference: SingleTrack, manoeuvre: str, speed: float, frequency: float) -> dict:
    """The single-track model's numbers for the same car and tyres."""
    out = {
        "yaw_rate_gain": float(reference.yaw_rate_gain(speed)),
        "understeer_gradient_deg_per_g": reference.understeer_gradient_deg_per_g,
        "sideslip_gain": float(reference.sideslip_gain(speed)),
    }
    if manoeuvre == "sine-steer":
        out["yaw_rate_gain"] = float(abs(reference.frequency_response(speed, frequency)[1]))
    return out
