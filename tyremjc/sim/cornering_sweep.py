"""Cornering curves on the rig: Fy, Mz, Mx against slip angle or camber, and the step steer.

Each point is an independent cornering run (:func:`tyremjc.sim.cornering.corner`), sent to a
process pool across the local cores as :mod:`tyremjc.sim.slip` does (parameters and
options are frozen dataclasses; the results equal a serial run's). With a slip ratio
(``slip``) a free roll first measures R_e and every point holds the spin at
V_x (1 + kappa) / R_e. Cornering stiffness C_Fa = -dFy/dalpha and aligning stiffness
C_Ma = dMz/dalpha are central differences over -+ ``ALPHA_STEP`` (two extra points);
the camber stiffness C_Fg = -dFy/dgamma likewise over -+ ``CAMBER_STEP``.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import math
import os
import time

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.sim.cornering import CONVENTION
from tyremjc.sim.cornering import CorneringOptions
from tyremjc.sim.cornering import corner
from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.rolling import roll

__all__ = [
    "ALPHA_STEP",
    "CAMBER_STEP",
    "CorneringCurve",
    "StepSteer",
    "combined_slip",
    "cornering_curve",
    "parse_angles",
    "step_steer",
]

#: Slip angle of the stiffness points [rad] (0.1 deg: the brush's sliding share about 1 %).
ALPHA_STEP = math.radians(0.1)
#: Camber of the camber-stiffness points [rad].
CAMBER_STEP = math.radians(0.5)
_POINT_KEYS = ("fx_n", "fy_n", "fz_n", "mx_nm", "mz_nm", "pneumatic_trail_m",
               "patch_trail_m", "contact_length_m", "steady", "power_balance")  # fmt: skip


def parse_angles(text: str, flag: str, bound: float) -> np.ndarray:
    """Angles [deg] from ``start:stop:count`` (inclusive) or ``a,b,c``, each |a| < bound."""
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            if int(count) < 2:
                raise ValueError
            values = np.linspace(float(start), float(stop), int(count))
        else:
            values = np.array([float(v) for v in text.split(",")])
    except ValueError:
        raise ValueError(
            f"{flag} must be START:STOP:COUNT (COUNT >= 2) or a comma list, got {text!r}."
        ) from None
    if values.size > 201 or not np.all(np.isfinite(values)) or np.any(np.abs(values) >= bound):
        raise ValueError(
            f"{flag} must hold at most 201 angles in (-{bound:g}, {bound:g}) degrees, got "
            f"{values.size} from {text!r}."
        )
    return values


def _point(job: tuple[TyreParams, CorneringOptions]) -> dict[str, object]:
    params, options = job
    s = corner(params, options).summary()
    return {k: s[k] for k in _POINT_KEYS}


def _run(jobs: list, workers: int | None) -> list[dict[str, object]]:
    workers = min(workers or os.cpu_count() or 1, len(jobs))
    if workers <= 1:
        return [_point(job) for job in jobs]
    with concurrent.futures.ProcessPoolExecutor(max_workers=workers) as pool:
        return list(pool.map(_point, jobs))


@dataclasses.dataclass(frozen=True)
class CorneringCurve:
    """A steady cornering sweep (slip angle, or camber at zero slip angle).

    Attributes:
        slip_angle_deg: Slip angles (k,) [deg]; camber_deg: cambers (k,) [deg] (one of
            them swept).
        points: The steady values of each point (keys of ``_POINT_KEYS``).
        stiffness: The two extra points' values (at -+ the step of the swept angle).
        sweep: ``slip_angle`` or ``camber``.
        options: The rig's options (speed V, load); slip: the held slip ratio or None.
        wall_time: Wall-clock time of the sweep [s].
    """

    slip_angle_deg: np.ndarray
    camber_deg: np.ndarray
    points: list[dict[str, object]]
    stiffness: list[dict[str, object]]
    sweep: str
    options: RollOptions
    slip: float | None
    wall_time: float

    def column(self, key: str) -> list:
        """One steady value over the sweep."""
        return [p[key] for p in self.points]

    def summary(self) -> dict[str, object]:
        """JSON-ready values (keys of ``tyremjc cornering --json``)."""
        fy = np.array(self.column("fy_n"))
        low, high = self.stiffness
        out: dict[str, object] = {
            "slip_angle_deg": self.slip_angle_deg.tolist(),
            "camber_deg": self.camber_deg.tolist(),
            "fy_n": fy.tolist(),
            "mz_nm": self.column("mz_nm"),
            "mx_nm": self.column("mx_nm"),
            "fx_n": self.column("fx_n"),
            "fz_n": self.column("fz_n"),
            "pneumatic_trail_m": self.column("pneumatic_trail_m"),
            "patch_trail_m": self.column("patch_trail_m"),
            "steady": self.column("steady"),
            "peak_fy_n": float(fy[np.argmax(np.abs(fy))]),
            "contact_length_m": float(0.5 * (low["contact_length_m"] + high["contact_length_m"])),
            "speed_kmh": self.options.speed * 3.6,
            "load_n": self.options.load,
            "slip_ratio": self.slip,
            "m": self.options.tyre.m,
            "formulation": str(self.options.tyre.formulation),
            "dims": 3,
            "convention": CONVENTION,
            "wall_time_s": self.wall_time,
        }
        out.update(self.slopes())
        return out

    def slopes(self) -> dict[str, float]:
        """The central differences at the sweep's origin (the two extra runs).

        A slip-angle sweep: ``cornering_stiffness_n_per_rad`` = -dFy/dalpha and
        ``aligning_stiffness_nm_per_rad`` = dMz/dalpha at -+:data:`ALPHA_STEP`; a camber
        sweep: ``camber_stiffness_n_per_rad`` = -dFy/dgamma at -+:data:`CAMBER_STEP`.
        """
        low, high = self.stiffness
        if self.sweep == "slip_angle":
            step = 2 * ALPHA_STEP
            return {
                "cornering_stiffness_n_per_rad": -(high["fy_n"] - low["fy_n"]) / step,
                "aligning_stiffness_nm_per_rad": (high["mz_nm"] - low["mz_nm"]) / step,
            }
        return {"camber_stiffness_n_per_rad": -(high["fy_n"] - low["fy_n"]) / (2 * CAMBER_STEP)}


def cornering_curve(
    params: TyreParams,
    options: RollOptions,
    *,
    slip_angles_deg: np.ndarray | None = None,
    cambers_deg: np.ndarray | None = None,
    camber_deg: float = 0.0,
    slip: float | None = None,
    workers: int | None = None,
) -> CorneringCurve:
    """Steady Fy, Mz, Mx against slip angle (at ``camber_deg``) or camber (alpha = 0).

    Args:
        params: Tyre parameters.
        options: The rig's options (speed V, load, tyre, durations); made 3-D.
        slip_angles_deg: Slip angles [deg] (one of the two sweeps).
        cambers_deg: Cambers [deg] at zero slip angle.
        camber_deg: The camber of a slip-angle sweep [deg].
        slip: Hold this slip ratio (SAE) at every point; None: free spin.
        workers: Processes (default the local cores); 1 runs serially.
    """
    if (slip_angles_deg is None) == (cambers_deg is None):
        raise ValueError("give exactly one of slip_angles_deg and cambers_deg.")
    start = time.perf_counter()
    options = options.with_tyre(dims=3)
    if slip is not None:
        free = roll(params, options.replace(spin="free"))
        radius = options.speed / free.mean("spin_speed")
        options = options.replace(spin="slip", slip_ratio=slip, effective_radius=radius)
    if slip_angles_deg is not None:
        alphas = np.asarray(slip_angles_deg, dtype=float)
        extra = [-math.degrees(ALPHA_STEP), math.degrees(ALPHA_STEP)]
        pairs = [(a, camber_deg) for a in [*alphas.tolist(), *extra]]
        sweep, gammas = "slip_angle", np.full(alphas.size, camber_deg)
    else:
        gammas = np.asarray(cambers_deg, dtype=float)
        extra = [-math.degrees(CAMBER_STEP), math.degrees(CAMBER_STEP)]
        pairs = [(0.0, g) for g in [*gammas.tolist(), *extra]]
        sweep, alphas = "camber", np.zeros(gammas.size)
    jobs = [
        (params, CorneringOptions(roll=options, slip_angle=math.radians(a), camber=math.radians(g)))
        for a, g in pairs
    ]
    out = _run(jobs, workers)
    k = alphas.size
    return CorneringCurve(
        slip_angle_deg=alphas, camber_deg=gammas, points=out[:k], stiffness=out[k:],
        sweep=sweep, options=options, slip=slip, wall_time=time.perf_counter() - start,
    )  # fmt: skip


@dataclasses.dataclass(frozen=True)
class StepSteer:
    """A step in slip angle while rolling: Fy against the distance rolled.

    Attributes:
        distance: Distance rolled since the step, (k,) [m]; fy: Fy (ISO), (k,) [N];
            mz: Mz about the contact centre (k,) [N m].
        fy_steady: Mean Fy over the last ``window_m`` [N].
        relaxation_length: Distance to 63.2 % of the change of Fy [m].
        slip_angle_deg: The step [deg]; speed_kmh: V [km/h]; load_n [N].
    """

    distance: np.ndarray
    fy: np.ndarray
    mz: np.ndarray
    fy_steady: float
    relaxation_length: float
    slip_angle_deg: float
    speed_kmh: float
    load_n: float
    wall_time: float

    def summary(self) -> dict[str, object]:
        """JSON-ready values (keys of ``tyremjc step-steer --json``)."""
        return {
            "slip_angle_deg": self.slip_angle_deg,
            "speed_kmh": self.speed_kmh,
            "load_n": self.load_n,
            "fy_steady_n": self.fy_steady,
            "relaxation_length_m": self.relaxation_length,
            "convention": CONVENTION,
            "wall_time_s": self.wall_time,
        }

    def series(self) -> dict[str, np.ndarray]:
        """The series after the step (columns of ``--out``'s CSV)."""
        return {"distance_m": self.distance, "fy_n": self.fy, "mz_nm": self.mz}


def step_steer_rig(
    options: RollOptions, slip_angle_deg: float, travel: float, window_m: float = 0.4
) -> RollOptions:
    """The rig of :func:`step_steer`: the ramps, a settle, then ``travel``; the 3-D belt."""
    speed_x = options.speed * math.cos(math.radians(slip_angle_deg))
    duration = 2 * options.ramp + 0.1 + travel / speed_x
    return options.replace(duration=duration, window=window_m / speed_x).with_tyre(dims=3)


def step_steer(
    params: TyreParams,
    options: RollOptions,
    slip_angle_deg: float,
    *,
    travel: float = 2.5,
    window_m: float = 0.4,
) -> StepSteer:
    """Steps the slip angle from 0 to ``slip_angle_deg`` after the ramps and a settle.

    Args:
        params: Tyre parameters.
        options: The rig's options (speed, load, tyre); durations are set here.
        slip_angle_deg: The step [deg], nonzero, |alpha| < 30.
        travel: Distance rolled after the step [m], > window_m.
        window_m: Final distance over which Fy is averaged for its steady value [m].
    """
    if not (math.isfinite(slip_angle_deg) and 0 < abs(slip_angle_deg) < 30):
        raise ValueError(f"slip_angle_deg must be nonzero in (-30, 30), got {slip_angle_deg!r}.")
    if not 0 < window_m < travel <= 20:
        raise ValueError(f"need 0 < window_m < travel <= 20 m, got {window_m!r}, {travel!r}.")
    start = time.perf_counter()
    alpha = math.radians(slip_angle_deg)
    speed_x = options.speed * math.cos(alpha)
    t_step = 2 * options.ramp + 0.1
    rig = step_steer_rig(options, slip_angle_deg, travel, window_m)
    result = corner(params, CorneringOptions(roll=rig, slip_angle=alpha, step_time=t_step))
    t = result.rolling.time
    after = t >= t_step
    distance = speed_x * (t[after] - t_step)
    fy, mz = result.series["fy"][after], result.series["mz"][after]
    before = result.series["fy"][(t < t_step) & (t >= t_step - 0.05)]
    fy0 = float(np.mean(before))
    steady = result.mean("fy")
    target = fy0 + 0.632 * (steady - fy0)
    crossed = np.nonzero((fy - target) * np.sign(steady - fy0) >= 0)[0]
    length = math.nan
    if crossed.size and crossed[0] > 0:
        i = crossed[0]
        f0, f1 = fy[i - 1], fy[i]
        step = distance[i] - distance[i - 1]
        length = float(distance[i - 1] + (target - f0) / (f1 - f0) * step)
    return StepSteer(
        distance=distance, fy=fy, mz=mz, fy_steady=steady, relaxation_length=length,
        slip_angle_deg=slip_angle_deg, speed_kmh=options.speed * 3.6, load_n=options.load,
        wall_time=time.perf_counter() - start,
    )  # fmt: skip


def combined_slip(
    params: TyreParams,
    options: RollOptions,
    slip_angles_deg: np.ndarray,
    slips: np.ndarray,
    *,
    camber_deg: float = 0.0,
    workers: int | None = None,
) -> dict[str, object]:
    """The combined-slip grid: steady Fx, Fy at every (slip angle, slip ratio).

    A free roll measures R_e; each point holds the spin at V_x (1 + kappa) / R_e at its
    slip angle. Returns JSON-ready values: ``slip_angle_deg``, ``slip_ratio`` and ``fx_n``,
    ``fy_n``, ``mz_nm`` as rows per slip angle, ``steady``, ``load_n``, ``convention``.
    """
    start = time.perf_counter()
    options = options.with_tyre(dims=3)
    free = roll(params, options.replace(spin="free"))
    radius = options.speed / free.mean("spin_speed")
    jobs = [
        (
            params,
            CorneringOptions(
                roll=options.replace(spin="slip", slip_ratio=float(k), effective_radius=radius),
                slip_angle=math.radians(a),
                camber=math.radians(camber_deg),
            ),
        )
        for a in slip_angles_deg
        for k in slips
    ]
    out = _run(jobs, workers)
    n = len(slips)

    def rows(key: str) -> list[list]:
        return [[p[key] for p in out[i * n : (i + 1) * n]] for i in range(len(slip_angles_deg))]

    return {
        "slip_angle_deg": [float(a) for a in slip_angles_deg],
        "slip_ratio": [float(k) for k in slips],
        "fx_n": rows("fx_n"),
        "fy_n": rows("fy_n"),
        "mz_nm": rows("mz_nm"),
        "steady": rows("steady"),
        "camber_deg": camber_deg,
        "effective_rolling_radius_m": radius,
        "load_n": options.load,
        "sliding_friction": options.tyre.tread.sliding_friction,
        "speed_kmh": options.speed * 3.6,
        "convention": CONVENTION,
        "wall_time_s": time.perf_counter() - start,
    }
