"""The car over a cleat across the road on four flexible tyres (tyremjc.sim.vehicle_cleat)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tyremjc.sim.vehicle import CarOptions
from tyremjc.sim.vehicle import run_manoeuvre
from tyremjc.sim.vehicle_cleat import CleatPass

SPEED = 40.0 / 3.6


@pytest.fixture(scope="module")
def cleat_run():
    options = dataclasses.replace(CarOptions(), tyres="flexible")
    result = run_manoeuvre(
        "cleat", speed=SPEED, steer=0.0, options=options, cleat_pass=CleatPass(after=0.3)
    )
    return result


def test_each_axle_meets_the_cleat_when_it_gets_there(cleat_run):
    """The peak loads come when the wheel's centre is over the cleat (distance / speed)."""
    c = cleat_run["cleat"]
    t = np.asarray(cleat_run["series"]["t"])
    loads = np.asarray(cleat_run["series"]["loads"])
    for corner, arrival in (("fl", c["front_arrival_s"]), ("rl", c["rear_arrival_s"])):
        k = ["fl", "fr", "rl", "rr"].index(corner)
        # Measured: 1.2 ms and 0.7 ms before the centre is over the cleat (0.27, 0.51 s).
        assert t[np.argmax(loads[:, k])] == pytest.approx(arrival, abs=0.004)
    assert c["peak_wheel_loads_n"]["fl"] > 1.3 * c["static_wheel_loads_n"]["fl"]
    # The car starts standing on its settled tyres: the static loads are the axles' shares
    # of the weight (the front's 4223.75 N, the rear's 3133.75 N per wheel), measured
    # +0.08 % and -0.11 %.
    assert c["static_wheel_loads_n"]["fl"] == pytest.approx(4223.75, rel=3e-3)
    assert c["static_wheel_loads_n"]["rl"] == pytest.approx(3133.75, rel=3e-3)


def test_left_and_right_are_alike(cleat_run):
    """A cleat across the road loads both wheels of an axle alike: no roll, no yaw."""
    c = cleat_run["cleat"]
    for a, b in (("fl", "fr"), ("rl", "rr")):
        assert c["peak_wheel_loads_n"][a] == pytest.approx(c["peak_wheel_loads_n"][b], rel=1e-9)
    assert abs(cleat_run["yaw_rate_rad_s"]) < 1e-9 and abs(cleat_run["roll_deg"]) < 1e-9
    assert cleat_run["tyre"] == "flexible-2d" and cleat_run["single_track"] is None
