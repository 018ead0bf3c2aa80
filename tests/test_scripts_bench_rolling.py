"""scripts/bench_rolling_levers.py: the loop part splits a roll's step into its parts.

No timings are checked (speed is the benchmark's job): only that the timed wrappers saw
every step and the tread's calls, that the parts fit inside the roll, and that the
wrappers are undone.
"""

from __future__ import annotations

import mujoco
import pytest

from tyremjc.sim import rolling
from tyremjc.sim import stepping


def test_loop_part_splits_the_roll_and_restores_the_modules(load_script):
    bench = load_script("bench_rolling_levers")
    (row,) = bench.part_loop([64], steps=20, repeats=1)
    assert stepping.mujoco is mujoco
    assert rolling.BrushTread is bench.BrushTread
    assert row["timed_steps"] == row["steps"] > 2000  # every mj_step of the 0.6 s roll
    assert 0 < row["tread_in_roll_us"] < row["mj_step_in_roll_us"] < row["roll_in_roll_us"]
    assert row["rest_in_roll_us"] > 0
    assert row["roll_rtf"] == pytest.approx(2.387324e-4 / (1e-6 * row["roll_in_roll_us"]), 1e-6)
