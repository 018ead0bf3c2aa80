"""tyremjc.sim.tir_rig_root: the secant root find of ``calibrate --rig`` on closed forms."""

from __future__ import annotations

import math

import pytest

from tyremjc.sim import tir_rig_root as root


def test_a_sub_linear_response_is_met_within_the_tolerance():
    # Kxk against the bristle stiffness is sub-linear (the carcass in series): here the
    # closed form y = c k^0.9, whose root is (goal / c)^(1 / 0.9).
    calls = []

    def measure(k: float) -> float:
        calls.append(k)
        return 3.0 * k**0.9

    goal = 5e6
    found = root.log_root(measure, 2e7, goal, (1e5, 1e10), tolerance=1e-3, label="y", progress=None)
    exact = (goal / 3.0) ** (1 / 0.9)
    assert abs(found.model / goal - 1) <= 1e-3 and not found.on_bound
    assert found.value == pytest.approx(exact, rel=1.2e-3)  # |dy/y| = 0.9 |dk/k|
    assert len(found.history) == len(calls) <= 4
    assert found.history[0] == (2e7, measure(2e7))


def test_a_goal_out_of_reach_ends_on_the_bound_and_says_so():
    # y = k / (1 + k) < 1: a goal of 2 cannot be met; the search stops pinned on the upper
    # bound, reported as on_bound with the best point.
    found = root.log_root(
        lambda k: k / (1.0 + k), 1.0, 2.0, (1e-3, 1e3), tolerance=1e-3, label="y", progress=None
    )
    assert found.on_bound and math.isclose(found.value, 1e3, rel_tol=1e-12)
    assert len(found.history) <= root.MAX_EVALUATIONS
    target = root.rig_target("y", "-", 2.0, found, "tread.k", "closed form")
    assert target.on_bound and "tread.k reached its bound (1000)" in target.bound_reason
    met = root.log_root(lambda k: k, 1.0, 2.0, (1e-3, 1e3), tolerance=1e-3, label="y",
                        progress=None)  # fmt: skip
    assert root.rig_target("y", "-", 2.0, met, "tread.k", "closed form").bound_reason == ""


def test_a_measured_first_slope_saves_evaluations():
    # y = k^0.08 (C_Fy against EI_y is about that): a slope-1 first step lands far short of
    # the root and the secants need more evaluations than one taken at the measured slope.
    def measure(k: float) -> float:
        return k**0.08

    goal = 0.75  # the root k = 0.75^(1 / 0.08) = 2.75e-2
    args = {"tolerance": 1e-3, "label": "y", "progress": None}
    slope_1 = root.log_root(measure, 1.0, goal, (1e-4, 10.0), **args)
    measured = root.log_root(measure, 1.0, goal, (1e-4, 10.0), first_slope=0.08, **args)
    assert abs(measured.model / goal - 1) <= 1e-3 and len(measured.history) == 2
    assert len(slope_1.history) > len(measured.history)


def test_the_next_step_stays_inside_the_bracket_and_the_bounds():
    # Points (x, y) on each side of the root: a secant outside the bracket is replaced by
    # its middle; a step beyond the bounds is clipped to them.
    assert root.next_x([(0.0, -1.0), (1.0, 0.5)], -10.0, 10.0) == pytest.approx(2.0 / 3.0)
    # (the last secant, slope 0.1, would go to x = -4; the bracket is (0, 0.9): its middle)
    assert root.next_x([(0.0, -1.0), (1.0, 0.5), (0.9, 0.49)], -10.0, 10.0) == 0.45
    assert root.next_x([(0.0, -100.0)], -10.0, 10.0) == 10.0
