"""The car on four flexible 3-D tyres (tyremjc.sim.vehicle_tyres) against the single-track model.

The linear single-track (bicycle) model's steady yaw-rate gain, with each axle's cornering
stiffness measured on the cornering rig at its static load (an independent computation:
it knows nothing of the car's MuJoCo model, the co-simulation or the load transfer), must
hold for the car at low lateral acceleration (the issue: within 10 % at 0.1-0.2 g).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tyremjc.sim.point_tyre import PointTyreParams
from tyremjc.sim.vehicle import CarOptions
from tyremjc.sim.vehicle import simulate
from tyremjc.sim.vehicle_tyres import cornering_stiffness

SPEED = 60.0 / 3.6
STEER = math.radians(1.0)


@pytest.fixture(scope="module")
def step_steer():
    base = CarOptions()
    front, rear = base.vehicle.static_wheel_loads
    options = dataclasses.replace(
        base,
        tyres="flexible",
        front_tyre=PointTyreParams(
            cornering_stiffness=cornering_stiffness(None, None, front, SPEED)
        ),
        rear_tyre=PointTyreParams(cornering_stiffness=cornering_stiffness(None, None, rear, SPEED)),
    )

    def steer(t: float) -> float:
        return STEER * min(max((t - 0.3) / 0.05, 0.0), 1.0)

    return options, simulate(options, SPEED, 1.5, steer)


def test_yaw_rate_gain_against_the_single_track_model(step_steer):
    options, series = step_steer
    window = series["t"] >= 1.2
    a_y = float(np.mean(series["lateral_acceleration"][window]))
    assert 0.1 * 9.81 < a_y < 0.2 * 9.81
    gain = float(np.mean(series["yaw_rate"][window])) / STEER
    reference = float(options.single_track().yaw_rate_gain(SPEED))
    # Measured: -2.5 % at 0.178 g in this 1.5 s run (6.021 against 6.178 1/s; -2.3 % in
    # the 4 s run of `tyremjc vehicle --tyres flexible --manoeuvre step-steer`).
    assert gain == pytest.approx(reference, rel=0.075), (gain, reference)


def test_the_tyres_carry_the_car(step_steer):
    options, series = step_steer
    weight = options.vehicle.mass * options.vehicle.gravity
    loads = series["loads"][series["t"] >= 1.2].mean(axis=0)
    # The four road forces carry the car's weight (vertical momentum): measured +7.6e-4
    # over the last 0.3 s (the roll still settling), -2.4e-4 over 1.6-2.0 s.
    assert loads.sum() == pytest.approx(weight, rel=2.3e-3)
    # The outer (right) wheels carry more in a left turn.
    assert loads[1] > loads[0] and loads[3] > loads[2]


def test_the_car_starts_standing_on_its_settled_tyres(step_steer):
    """The car is built on the settled tyres' heights: no start transient (the steer comes
    at 0.3 s). Measured: the four loads' sum over the first 0.1 s, -5.3e-5 of the weight
    (moving the suspension slides instead, as first written, left the springs' preloads
    about 5 % of a wheel load off)."""
    options, series = step_steer
    weight = options.vehicle.mass * options.vehicle.gravity
    total = series["loads"][series["t"] < 0.1].sum(axis=1)
    assert total.mean() == pytest.approx(weight, rel=2e-4), total.mean() / weight - 1
