"""The car over a cleat across the road on four flexible tyres (``vehicle --manoeuvre cleat``).

The car (:func:`tyremjc.sim.vehicle.run_manoeuvre`) runs straight at a held speed over a
cleat that spans the road (both wheels of an axle meet it together), ``distance`` (3 m)
ahead of the front axle at the start; each wheel's tyre is the in-plane flexible tyre with
the cleat on its road (:class:`tyremjc.sim.flex_tyre.FlexibleTyre` with a road: the rig's
brush tread, which envelops cleats; the two-direction tread rolls on the flat road only),
co-simulated with the car. Reported: each wheel's static load, its peak and lowest road
force Fz and its Fx extremes over its axle's pass, the whole car's peak vertical
acceleration (the tyre forces' sum over the mass) and its pitch extremes, besides the
run's usual values.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from tyremjc.model.scene import Cleat
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.model.vehicle import CORNERS

__all__ = ["CleatPass", "cleat_keys", "duration", "roads_for"]


@dataclasses.dataclass(frozen=True, kw_only=True)
class CleatPass:
    """The cleat across the road and the run over it (SI units).

    Attributes:
        cleat: Its height, length and shape (its ``x`` is set from ``distance``).
        distance: From the front axle at the start to the cleat's centre [m], > 0.5.
        after: Time the run goes on after the rear wheels have left the cleat [s], > 0.
    """

    cleat: Cleat = dataclasses.field(default_factory=lambda: Cleat(height=0.01, length=0.02))
    distance: float = 3.0
    after: float = 1.0

    def __post_init__(self) -> None:
        """Validates the fields; each error names its field and range."""
        if not (math.isfinite(self.distance) and self.distance > 0.5):
            raise ValueError(f"distance must be > 0.5 m, got {self.distance!r}.")
        if not (math.isfinite(self.after) and self.after > 0.0):
            raise ValueError(f"after must be > 0 s, got {self.after!r}.")


def roads_for(geometry: dict, cleat: Cleat, x_world: float) -> dict[str, Scene]:
    """Each corner's road: the cleat at its distance ahead of that wheel at the start.

    ``geometry``: :func:`~tyremjc.model.vehicle.corner_geometry`. The tyre's road
    coordinate is 0 where the run begins (its settle ends there), so the cleat sits at
    ``x_world`` less the wheel's start x (the car's frame at the origin).
    """
    return {
        c: Scene(ground=(Floor(), dataclasses.replace(cleat, x=x_world - geometry[c]["x"])))
        for c in CORNERS
    }


def duration(geometry: dict, run: CleatPass, speed: float) -> tuple[float, float]:
    """(the cleat's world x [m], the run's length [s]: the rear patch past it, then ``after``)."""
    x_cleat = geometry["fl"]["x"] + run.distance
    leave = (x_cleat - geometry["rl"]["x"] + 0.5 * run.cleat.length + 0.1) / speed
    return x_cleat, leave + run.after


def cleat_keys(series: dict, geometry: dict, run: CleatPass, speed: float) -> dict:
    """The result's ``cleat`` keys from the run's series (``t``, ``loads``, ``fx``, ...).

    Each axle's extremes over its own pass (from 0.05 s before its wheels' centres are
    over the cleat to 0.25 s after); the static loads are the means before the front
    wheels touch it (the tread reaches about 0.1 m ahead of the wheel centre).
    """
    x_cleat, _ = duration(geometry, run, speed)
    t, loads, fx = series["t"], series["loads"], series["fx"]
    arrival = {c: (x_cleat - geometry[c]["x"]) / speed for c in CORNERS}
    peak, low, fx_hi, fx_lo = (np.zeros(4) for _ in range(4))
    for k, c in enumerate(CORNERS):
        sel = (t >= arrival[c] - 0.05) & (t <= arrival[c] + 0.25)
        peak[k], low[k] = loads[sel, k].max(), loads[sel, k].min()
        fx_hi[k], fx_lo[k] = fx[sel, k].max(), fx[sel, k].min()
    before = t < arrival["fl"] - 0.12 / speed - 0.02  # the tread reaches ~0.1 m ahead
    static = loads[before].mean(axis=0) if before.any() else loads[:1].mean(axis=0)
    return {
        "height_m": run.cleat.height,
        "length_m": run.cleat.length,
        "shape": run.cleat.shape,
        "x_m": x_cleat,
        "static_wheel_loads_n": _by_corner(static),
        "peak_wheel_loads_n": _by_corner(peak),
        "lowest_wheel_loads_n": _by_corner(low),
        "peak_fx_n": _by_corner(fx_hi),
        "lowest_fx_n": _by_corner(fx_lo),
        "peak_vertical_acceleration_m_s2": float(np.max(np.abs(series["vertical_acceleration"]))),
        "pitch_range_deg": [
            math.degrees(float(series["pitch"].min())),
            math.degrees(float(series["pitch"].max())),
        ],  # fmt: skip
        "front_arrival_s": arrival["fl"],
        "rear_arrival_s": arrival["rl"],
    }


def _by_corner(values: np.ndarray) -> dict[str, float]:
    return {c: float(v) for c, v in zip(CORNERS, values, strict=True)}
