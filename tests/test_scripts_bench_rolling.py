"""scripts/bench_rolling_levers.py: the loop part splits a roll's step into its parts.

No timings are checked (speed is the benchmark's job): only that the split adds up, that
the timed wrappers really saw the steps and the tread calls, and that they are undone.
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
    # mj_step and the tread were timed inside the roll: both non-zero and less than it.
    assert 0 < row["mj_step_in_roll_us"] < row["roll_in_roll_us"]
    assert 0 < row["tread_in_roll_us"] < row["roll_in_roll_us"]
    parts = row["mj_step_in_roll_us"] + row["tread_in_roll_us"] + row["roll_rest_us"]
    assert parts == pytest.approx(row["roll_in_roll_us"], rel=1e-12)
    assert row["roll_rtf"] == pytest.approx(2.387324e-4 / (1e-6 * row["roll_in_roll_us"]), 1e-6)
