"""The root find of ``calibrate --rig`` (:mod:`tyremjc.sim.tir_rig_calibration`).

Each rig target is one parameter moved until one rig measurement meets the file's value:
secants on log(parameter) against log(model / file), a first step of slope 1 (as if the
measurement were proportional to the parameter) or of the caller's measured slope, kept
inside the bracket once there is one and inside the parameter's bounds; stopped at the
tolerance, after :data:`MAX_EVALUATIONS`, or pinned on a bound (reported).
:class:`RigTarget` is the report of one target.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

from tyremjc.sim.tir_calibration import Target

__all__ = ["MAX_EVALUATIONS", "RigTarget", "Root", "log_root", "next_x", "rig_target"]

#: Most evaluations of a root find (measured: 3 for Kxk on ExternData's 205/60R15) [-].
MAX_EVALUATIONS = 8


@dataclasses.dataclass(frozen=True, kw_only=True)
class RigTarget(Target):
    """A target fitted on the rig: a :class:`Target` plus its cost.

    Attributes:
        wall_time_s: Wall time of this target's fit [s].
        evaluations: Rig evaluations of the root find [-].
        history: (parameter value, model value) of each evaluation [SI].
    """

    wall_time_s: float
    evaluations: int
    history: tuple[tuple[float, float], ...]


def next_x(
    points: list[tuple[float, float]], low: float, high: float, first_slope: float = 1.0
) -> float:
    """The next log-parameter (secant; a ``first_slope`` step after the first point).

    Inside the bracket when one is known (else its middle), and inside the bounds.
    """
    x1, y1 = points[-1]
    slope = first_slope
    if len(points) > 1:
        x0, y0 = points[-2]
        if x1 != x0 and (y1 - y0) / (x1 - x0) > 0:
            slope = (y1 - y0) / (x1 - x0)
    x = x1 - y1 / slope
    below = [p for p in points if p[1] < 0]
    above = [p for p in points if p[1] > 0]
    if below and above:
        a = max(p[0] for p in below)
        b = min(p[0] for p in above)
        lo, hi = min(a, b), max(a, b)
        if not lo < x < hi:
            x = 0.5 * (lo + hi)
    return min(max(x, low), high)


@dataclasses.dataclass(frozen=True)
class Root:
    """The result of :func:`log_root`: the best point and the history."""

    value: float
    model: float
    on_bound: bool
    history: tuple[tuple[float, float], ...]
    wall_time_s: float


def log_root(
    measure: Callable[[float], float],
    start: float,
    goal: float,
    bounds: tuple[float, float],
    *,
    tolerance: float,
    label: str,
    progress: Callable[[str], None] | None,
    first_slope: float = 1.0,
) -> Root:
    """The parameter at which measure(parameter) = goal: secants on log against log.

    Stops at |measure / goal - 1| <= tolerance, after :data:`MAX_EVALUATIONS`, or pinned on a
    bound; returns the best point (``on_bound`` when it sits on a bound short of the goal).
    ``first_slope`` is d log(measure) / d log(parameter) assumed for the first step (1: a
    proportional response; a weaker one, measured, saves evaluations).
    """
    t_start = time.perf_counter()
    low, high = (math.log(b) for b in bounds)
    points: list[tuple[float, float]] = []
    history: list[tuple[float, float]] = []
    k, x = start, math.log(start)
    best = None
    for i in range(MAX_EVALUATIONS):
        t0 = time.perf_counter()
        model = measure(k)
        y = math.log(model / goal)
        points.append((x, y))
        history.append((k, model))
        if best is None or abs(y) < abs(best[1]):
            best = (x, y, k, model)
        if progress is not None:
            progress(
                f"tyremjc: calibrate --rig: {label} evaluation {i + 1}: {k:.5g} -> "
                f"{model:.6g} (file {goal:.6g}, {model / goal - 1:+.2%}), "
                f"{time.perf_counter() - t0:.1f} s"
            )
        if abs(model / goal - 1) <= tolerance:
            break
        x_new = next_x(points, low, high, first_slope)
        if x_new == x:  # pinned on a bound
            break
        x, k = x_new, math.exp(x_new)
    bx, _, bk, bmodel = best
    pinned = any(math.isclose(bx, b, rel_tol=0, abs_tol=1e-12) for b in (low, high))
    return Root(
        value=bk,
        model=bmodel,
        on_bound=pinned and abs(bmodel / goal - 1) > tolerance,
        history=tuple(history),
        wall_time_s=time.perf_counter() - t_start,
    )


def rig_target(
    name: str, unit: str, goal: float, root: Root, parameter: str, method: str
) -> RigTarget:
    """The :class:`RigTarget` of a root find: the best point, its residual and its cost."""
    return RigTarget(
        name=name,
        unit=unit,
        tir=goal,
        model=root.model,
        residual=root.model / goal - 1.0,
        parameter=parameter,
        value=root.value,
        on_bound=root.on_bound,
        bound_reason=(
            f"{parameter} reached its bound ({root.value:.6g}) short of the file's value"
            if root.on_bound
            else ""
        ),
        method=method,
        wall_time_s=root.wall_time_s,
        evaluations=len(root.history),
        history=root.history,
    )
