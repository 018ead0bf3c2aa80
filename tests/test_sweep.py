"""Batched drop sweeps (tyremjc.sweep): grids, rollout against a serial loop, threads,
chunking, divergence. No timings (the scaling is measured by scripts/bench_sim.py)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from tyremjc import sweep
from tyremjc.errors import SimulationDivergedError
from tyremjc.model import TyreModelConfig
from tyremjc.params import TyreParams

# Small, quick: m = 16, the fast formulation, 40 ms drops from 0 and 2 mm.
CONFIG = TyreModelConfig(m=16, sidewall_damping=50.0, formulation="fast")
OPTIONS = sweep.SweepOptions(duration=0.04, sample_interval=1e-3)


@pytest.fixture(scope="module")
def cases() -> tuple[sweep.DropCase, ...]:
    return sweep.grid(pressure=(180e3, 260e3), drop_height=(0.0, 0.002))


@pytest.fixture(scope="module")
def result(cases) -> sweep.SweepResult:
    return sweep.run(cases, CONFIG, OPTIONS)


def test_grid_order_and_values():
    cases = sweep.grid(pressure=(1e5, 2e5), elastic_modulus=(5e9, 1e10), drop_height=(0.01, 0.02))
    assert len(cases) == 8
    assert [c.params.pressure for c in cases[:2]] == [1e5, 2e5]  # pressure varies fastest
    assert cases[2].params.elastic_modulus == 1e10
    assert {c.drop_height for c in cases[:4]} == {0.01}
    assert sweep.grid()[0] == sweep.DropCase()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"pressure": ()}, "pressure must hold at least one value"),
        ({"drop_height": ()}, "drop_height must hold at least one value"),
        ({"pressure": (-1.0,)}, "pressure must be in"),
    ],
)
def test_grid_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sweep.grid(**kwargs)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"duration": 0.0}, "duration must be in"),
        ({"sample_interval": -1e-3}, "sample_interval must be in"),
        ({"nthread": -1}, "nthread must be an integer >= 0"),
        ({"chunk_steps": 0}, "chunk_steps must be an integer >= 1"),
    ],
)
def test_options_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        sweep.SweepOptions(**kwargs)


def test_case_errors():
    with pytest.raises(ValueError, match="drop_height must be in"):
        sweep.DropCase(drop_height=-0.01)
    with pytest.raises(TypeError, match="params must be a TyreParams"):
        sweep.DropCase(params={"pressure": 1.0})
    with pytest.raises(ValueError, match="at least one case"):
        sweep.run((), CONFIG, OPTIONS)


def test_drop_config_forces_free_rim_contact_floor():
    config = sweep.drop_config(TyreModelConfig(m=16, rim="fixed", contact=False, scene=False))
    assert config.rim.value == "free" and config.contact and config.scene


def test_result_shapes_and_physics(result, cases):
    n = len(cases)
    assert result.rim_height.shape == (n, result.time.size) == result.rim_velocity.shape
    assert result.time[0] == 0.0
    np.testing.assert_allclose(np.diff(result.time), result.time[1], rtol=1e-9)
    # Released at rest at the drop height.
    np.testing.assert_allclose(
        result.rim_height[:, 0], result.contact_height + [c.drop_height for c in cases]
    )
    np.testing.assert_allclose(result.rim_velocity[:, 0], 0.0)
    # Every tyre hits the floor and deflects; the higher drop deflects more.
    assert np.all(result.peak_deflection > 0)
    by_height = result.peak_deflection.reshape(2, 2)  # (drop height, pressure)
    assert np.all(by_height[1] > by_height[0])
    records = result.to_records()
    assert records[0]["pressure"] == 180e3 and "peak_deflection" in records[0]
    assert result.steps_per_second > 0 and result.real_time_factor > 0


def test_rollout_equals_serial_loop(result, cases):
    models, h = sweep.build_models(cases, CONFIG)
    assert h == result.timestep
    states = sweep.initial_states(models, cases, sweep.drop_config(CONFIG))
    every = int(round(OPTIONS.sample_interval / h))
    for k in (0, 3):
        data = mujoco.MjData(models[k])
        mujoco.mj_setState(models[k], data, states[k], mujoco.mjtState.mjSTATE_FULLPHYSICS)
        z = [data.qpos[2]]
        for step in range(1, result.steps + 1):
            mujoco.mj_step(models[k], data)
            if step % every == 0:
                z.append(data.qpos[2])
        # One chunk, one thread per case: bitwise the same simulation.
        np.testing.assert_array_equal(np.array(z), result.rim_height[k])


def test_threads_and_chunks_give_the_same_drops(result, cases):
    threaded = sweep.run(cases, CONFIG, sweep.SweepOptions(duration=0.04, nthread=2))
    np.testing.assert_array_equal(threaded.rim_height, result.rim_height)
    chunked = sweep.run(cases, CONFIG, sweep.SweepOptions(duration=0.04, chunk_steps=7))
    # The solver warmstart restarts at chunk boundaries: equal to solver tolerance.
    np.testing.assert_allclose(chunked.rim_height, result.rim_height, rtol=0, atol=1e-7)


def test_common_timestep_is_the_smallest(cases):
    models, h = sweep.build_models(cases, CONFIG)
    own = [sweep.build_models([c], CONFIG)[1] for c in cases]
    assert h == min(own)
    assert all(mdl.opt.timestep == h for mdl in models)
    # Models of equal parameters are shared.
    assert models[0] is models[2]


def test_divergence_is_reported():
    config = TyreModelConfig(m=16, sidewall_damping=50.0, timestep=2e-4)  # exact: 2/w = 6e-5
    with pytest.raises(SimulationDivergedError, match=r"sweep case 0 .*diverged.*timestep"):
        sweep.run(sweep.grid(drop_height=(0.001,)), config, sweep.SweepOptions(duration=0.05))


def test_scaling_structure(cases):
    out = sweep.scaling(cases, CONFIG, sweep.SweepOptions(duration=0.005), repeat=1)
    np.testing.assert_array_equal(out.nthread, [1, 2])
    assert out.speedup[0] == 1.0 and out.wall_time.shape == (2,) and out.cpu_count >= 1
    with pytest.raises(ValueError, match="threads must be integers >= 1"):
        sweep.scaling(cases, CONFIG, threads=(0,))


def test_parameters_change_the_drop():
    cases = sweep.grid(elastic_modulus=(5e9, 20e9), drop_height=(0.003,), base=TyreParams())
    out = sweep.run(cases, CONFIG, OPTIONS)
    assert not np.array_equal(out.rim_height[0], out.rim_height[1])
