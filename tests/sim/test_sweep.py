"""Batched drop sweeps (tyremjc.sweep): grids, rollout against a serial loop, threads,
chunking, divergence. No timings (the scaling is measured by scripts/bench_sim.py)."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from tyremjc.errors import SimulationDivergedError
from tyremjc.params import TyreParams
from tyremjc.sim import sweep
from tyremjc.sim.drop import DROP_TYRE
from tyremjc.sim.drop import DropOptions
from tyremjc.sim.rig import lowest_tread_offset

# Small, quick: the default drop test at m = 16, the fast formulation, 40 ms drops from 0
# and 2 mm (with the 2 kN axle load the tyre hits the floor within 6 ms).
DROP = DropOptions(tyre=DROP_TYRE.replace(m=16))
FAST = {"formulation": "fast"}
OPTIONS = sweep.SweepOptions(duration=0.04, sample_interval=1e-3)


@pytest.fixture(scope="module")
def cases() -> tuple[sweep.DropCase, ...]:
    return sweep.grid(pressure=(180e3, 260e3), drop_height=(0.0, 0.002))


@pytest.fixture(scope="module")
def result(cases) -> sweep.SweepResult:
    return sweep.run(cases, DROP, OPTIONS, **FAST)


def test_grid_order_and_values():
    cases = sweep.grid(pressure=(1e5, 2e5), elastic_modulus=(5e9, 1e10), drop_height=(0.01, 0.02))
    assert len(cases) == 8
    assert [c.params.pressure for c in cases[:2]] == [1e5, 2e5]  # pressure varies fastest
    assert cases[2].params.elastic_modulus == 1e10
    assert {c.drop_height for c in cases[:4]} == {0.01}
    assert sweep.grid()[0] == sweep.DropCase()
    assert sweep.DropCase().drop_height == DropOptions().height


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
        sweep.run((), DROP, OPTIONS)


def test_model_config_carries_formulation_and_drop_settings():
    config = sweep.model_config(TyreParams(), DROP, formulation="fast", integrator="euler")
    assert str(config.formulation) == "inextensible+relrot+jointdamp"
    assert config.integrator.value == "euler"
    assert config.contact and config.rim.value == "free" and config.m == 16
    assert config.sidewall_damping == DROP.tyre.sidewall_damping


def test_result_shapes_and_physics(result, cases):
    n = len(cases)
    assert result.rim_height.shape == (n, result.time.size) == result.rim_velocity.shape
    assert result.time[0] == 0.0
    np.testing.assert_allclose(np.diff(result.time), result.time[1], rtol=1e-9)
    # Released at rest with the lowest tread point at the drop height.
    offset = lowest_tread_offset(TyreParams(), DROP.tyre.m, DROP.tyre.tread.radius)
    np.testing.assert_allclose(result.rim_height[:, 0], [c.drop_height - offset for c in cases])
    np.testing.assert_allclose(result.rim_velocity[:, 0], 0.0)
    # Every tyre hits the floor and deflects; the higher drop deflects more.
    assert np.all(result.peak_deflection > 0)
    by_height = result.peak_deflection.reshape(2, 2)  # (drop height, pressure)
    assert np.all(by_height[1] > by_height[0])
    records = result.to_records()
    assert records[0]["pressure"] == 180e3 and "peak_deflection" in records[0]
    assert result.steps_per_second > 0 and result.real_time_factor > 0


def test_rollout_equals_serial_loop(result, cases):
    models, h = sweep.build_models(cases, DROP, **FAST)
    assert h == result.timestep
    states = sweep.initial_states(models, cases, DROP)
    every = int(round(OPTIONS.sample_interval / h))
    for k in (0, 3):
        data = mujoco.MjData(models[k])
        mujoco.mj_setState(models[k], data, states[k], mujoco.mjtState.mjSTATE_FULLPHYSICS)
        data.xfrc_applied[models[k].body("rim").id, 2] = -DROP.axle_load
        z = [data.qpos[2]]
        for step in range(1, result.steps + 1):
            mujoco.mj_step(models[k], data)
            if step % every == 0:
                z.append(data.qpos[2])
        # One chunk, one thread per case: bitwise the same simulation.
        np.testing.assert_array_equal(np.array(z), result.rim_height[k])


def test_default_sms_sweep_equals_serial_drops(cases):
    # The drop's default formulation (sms: equality rows in the solver) through rollout,
    # two threads, against a serial mj_step loop of the same model.
    options = sweep.SweepOptions(duration=0.02, nthread=2)
    out = sweep.run(cases[:2], DROP, options)
    models, h = sweep.build_models(cases[:2], DROP)
    assert models[0].neq == 3 * DROP.tyre.m and h == out.timestep
    states = sweep.initial_states(models, cases[:2], DROP)
    every = int(round(options.sample_interval / h))
    data = mujoco.MjData(models[1])
    mujoco.mj_setState(models[1], data, states[1], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    data.xfrc_applied[models[1].body("rim").id, 2] = -DROP.axle_load
    z = [data.qpos[2]]
    for step in range(1, out.steps + 1):
        mujoco.mj_step(models[1], data)
        if step % every == 0:
            z.append(data.qpos[2])
    np.testing.assert_array_equal(np.array(z), out.rim_height[1])


def test_threads_and_chunks_give_the_same_drops(result, cases):
    threaded = sweep.run(cases, DROP, sweep.SweepOptions(duration=0.04, nthread=2), **FAST)
    np.testing.assert_array_equal(threaded.rim_height, result.rim_height)
    chunked = sweep.run(cases, DROP, sweep.SweepOptions(duration=0.04, chunk_steps=7), **FAST)
    # The solver warmstart restarts at chunk boundaries: equal to solver tolerance.
    np.testing.assert_allclose(chunked.rim_height, result.rim_height, rtol=0, atol=1e-7)


def test_common_timestep_is_the_smallest(cases):
    models, h = sweep.build_models(cases, DROP, **FAST)
    own = [sweep.build_models([c], DROP, **FAST)[1] for c in cases]
    assert h == min(own)
    assert all(mdl.opt.timestep == h for mdl in models)
    # Models of equal parameters are shared.
    assert models[0] is models[2]


def test_divergence_is_reported():
    # The exact model at m = 16 needs h < 2/w = 6e-5 s.
    drop = DROP.with_tyre(timestep=2e-4, formulation="exact")
    with pytest.raises(SimulationDivergedError, match=r"sweep case 0 .*diverged.*timestep"):
        sweep.run(sweep.grid(drop_height=(0.001,)), drop, sweep.SweepOptions(duration=0.05))


def test_scaling_structure(cases):
    out = sweep.scaling(cases, DROP, sweep.SweepOptions(duration=0.005), repeat=1, **FAST)
    np.testing.assert_array_equal(out.nthread, [1, 2])
    assert out.speedup[0] == 1.0 and out.wall_time.shape == (2,) and out.cpu_count >= 1
    with pytest.raises(ValueError, match="threads must be integers >= 1"):
        sweep.scaling(cases, DROP, threads=(0,))


def test_parameters_change_the_drop():
    cases = sweep.grid(elastic_modulus=(5e9, 20e9), drop_height=(0.003,), base=TyreParams())
    out = sweep.run(cases, DROP, OPTIONS, **FAST)
    assert not np.array_equal(out.rim_height[0], out.rim_height[1])
    # A stiffer belt deflects less.
    assert out.peak_deflection[1] < out.peak_deflection[0]


def test_formulation_defaults_to_the_drop_options():
    drop = DropOptions(tyre=DROP_TYRE.replace(m=16, formulation="inextensible"))
    config = sweep.model_config(TyreParams(), drop)
    assert str(config.formulation) == "inextensible"
    assert sweep.model_config(TyreParams(), drop, formulation="exact").formulation.is_exact
