"""The longitudinal slip curve: steady Fx against slip ratio on the rolling rig.

A free roll first measures the effective rolling radius R_e = V / Omega (so that kappa = 0
is free rolling by the SAE definition kappa = (Omega R_e - V) / V); each slip point then
holds the spin at Omega = V (1 + kappa) / R_e (:mod:`tyremjc.sim.rolling`). The points are
independent runs and go to a process pool across the local cores; each worker is shipped
the parameters and options (frozen dataclasses), never a compiled model, and the results
are the same as a serial run (each point is a deterministic simulation).
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import os

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.rolling import roll

__all__ = ["STIFFNESS_STEP", "SlipCurve", "parse_slips", "slip_curve"]

#: Slip ratio of the two extra points of the slip stiffness (a central difference) [-].
STIFFNESS_STEP = 0.005


def parse_slips(text: str) -> np.ndarray:
    """Slip ratios from ``start:stop:count`` (inclusive, evenly spaced) or ``a,b,c`` [-]."""
    try:
        if ":" in text:
            start, stop, count = text.split(":")
            values = np.linspace(float(start), float(stop), int(count))
            if int(count) < 2:
                raise ValueError
        else:
            values = np.array([float(v) for v in text.split(",")])
    except ValueError:
        raise ValueError(
            f"--slips must be START:STOP:COUNT (COUNT >= 2) or a comma list, got {text!r}."
        ) from None
    if values.size > 401 or not np.all(np.isfinite(values)) or np.any(np.abs(values) >= 1):
        raise ValueError(
            f"--slips must hold at most 401 slip ratios in (-1, 1), got {values.size} "
            f"from {text!r}."
        )
    return values


@dataclasses.dataclass(frozen=True)
class SlipCurve:
    """A steady longitudinal slip curve.

    Attributes:
        slip_ratio: Slip ratios kappa (SAE), shape (k,) [-].
        fx: Steady longitudinal road force (positive forward), shape (k,) [N].
        fz: Steady vertical road force, shape (k,) [N].
        steady: Whether each point reached a steady state, shape (k,).
        effective_radius: Free-rolling radius R_e the slip is measured with [m].
        free_fx: Fx in free rolling (minus the rolling resistance) [N].
        load: Vertical load [N]; friction: tread-road friction coefficient [-].
        wall_time: Wall-clock time of the whole curve [s].
        stiffness_fx: Fx at kappa = -+STIFFNESS_STEP, the two extra points of the slip
            stiffness, shape (2,) [N].
    """

    slip_ratio: np.ndarray
    fx: np.ndarray
    fz: np.ndarray
    steady: np.ndarray
    effective_radius: float
    free_fx: float
    load: float
    friction: float
    wall_time: float
    stiffness_fx: np.ndarray

    @property
    def slip_stiffness(self) -> float:
        """dFx/dkappa at kappa = 0, central difference over -+STIFFNESS_STEP [N]."""
        return float((self.stiffness_fx[1] - self.stiffness_fx[0]) / (2 * STIFFNESS_STEP))

    @property
    def peak_fx(self) -> float:
        """Largest |Fx| of the curve, with its sign [N]."""
        return float(self.fx[np.argmax(np.abs(self.fx))])

    def summary(self) -> dict[str, object]:
        """JSON-ready values (keys of ``tyremjc slip-curve --json``)."""
        stiffness = self.slip_stiffness
        return {
            "slip_ratio": self.slip_ratio.tolist(),
            "fx_n": self.fx.tolist(),
            "fz_n": self.fz.tolist(),
            "steady": self.steady.tolist(),
            "slip_stiffness_n": stiffness,
            "peak_fx_n": self.peak_fx,
            "effective_rolling_radius_m": self.effective_radius,
            "free_rolling_fx_n": self.free_fx,
            "load_n": self.load,
            "friction": self.friction,
            "wall_time_s": self.wall_time,
        }


def _point(args: tuple[TyreParams, RollOptions]) -> tuple[float, float, bool]:
    params, options = args
    result = roll(params, options)
    return result.mean("fx"), result.mean("fz"), result.steady


def slip_curve(
    params: TyreParams,
    options: RollOptions,
    slips: np.ndarray,
    *,
    workers: int | None = None,
) -> SlipCurve:
    """Runs the free roll and one held-spin roll per slip ratio.

    Args:
        params: Tyre parameters.
        options: Rig options (speed, load, tyre, durations); ``spin`` is set per point.
        slips: Slip ratios, each in (-1, 1).
        workers: Processes (default: the local cores, at most the number of points); 1 runs
            serially in this process.

    Returns:
        The curve.
    """
    import time

    slips = np.asarray(slips, dtype=float)
    start = time.perf_counter()
    free = roll(params, options.replace(spin="free"))
    radius = options.speed / free.mean("spin_speed")
    kappas = [*slips.tolist(), -STIFFNESS_STEP, STIFFNESS_STEP]
    jobs = [
        (params, options.replace(spin="slip", slip_ratio=float(k), effective_radius=radius))
        for k in kappas
    ]
    workers = min(workers or os.cpu_count() or 1, len(jobs))
    if workers <= 1:
        out = [_point(job) for job in jobs]
    else:
        with concurrent.futures.ProcessPoolExecutor(max_workers=workers) as pool:
            out = list(pool.map(_point, jobs))
    fx, fz, steady = (np.array(v) for v in zip(*out, strict=True))
    k = slips.size
    return SlipCurve(
        slip_ratio=slips,
        fx=fx[:k],
        fz=fz[:k],
        steady=steady[:k].astype(bool),
        stiffness_fx=fx[k:],
        effective_radius=float(radius),
        free_fx=free.mean("fx"),
        load=options.load,
        friction=options.tyre.tread.friction,
        wall_time=time.perf_counter() - start,
    )
