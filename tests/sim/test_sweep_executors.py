"""Sweeps and fits on executors: the serial executor, local processes and a real Dask
LocalCluster (two worker processes, loopback) give bitwise the in-process rollout's
drops; per-case axle loads; retries of failed tasks; what is shipped."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

from tests.test_executors import _fail_once
from tyremjc import executors
from tyremjc.errors import SimulationDivergedError
from tyremjc.params import TyreParams
from tyremjc.sim import sweep
from tyremjc.sim.drop import DROP_TYRE
from tyremjc.sim.drop import DropOptions
from tyremjc.theory import identify
from tyremjc.theory.targets import ModeTarget

# The default drop (sms formulation) at m = 16: 40 ms drops from 0 and 2 mm under two
# axle loads; every case hits the floor.
DROP = DropOptions(tyre=DROP_TYRE.replace(m=16))
OPTIONS = sweep.SweepOptions(duration=0.04)


@pytest.fixture(scope="module")
def cases() -> tuple[sweep.DropCase, ...]:
    return sweep.grid(pressure=(180e3, 260e3), drop_height=(0.0, 0.002), axle_load=(1000.0, 3000.0))


@pytest.fixture(scope="module")
def reference(cases) -> sweep.SweepResult:
    return sweep.run(cases, DROP, OPTIONS)


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    with (
        distributed.LocalCluster(
            n_workers=2,
            processes=True,
            threads_per_worker=1,
            host="127.0.0.1",
            dashboard_address=None,
        ) as cluster,
        distributed.Client(cluster) as c,
    ):
        yield c


def _same(a: sweep.SweepResult, b: sweep.SweepResult) -> None:
    np.testing.assert_array_equal(a.time, b.time)
    np.testing.assert_array_equal(a.rim_height, b.rim_height)
    np.testing.assert_array_equal(a.rim_velocity, b.rim_velocity)
    np.testing.assert_array_equal(a.contact_height, b.contact_height)
    np.testing.assert_array_equal(a.axle_load, b.axle_load)
    assert (a.timestep, a.steps) == (b.timestep, b.steps)
    assert a.to_records() == b.to_records()


def test_grid_axes_and_per_case_loads(cases):
    assert len(cases) == 8
    assert [c.axle_load for c in cases] == [1000.0] * 4 + [3000.0] * 4
    assert [c.params.pressure for c in cases[:2]] == [180e3, 260e3]
    grid = sweep.grid(radial_stiffness=(1e6, 2e6), tangential_stiffness=(5e5, 6e5))
    assert [(c.params.tangential_stiffness, c.params.radial_stiffness) for c in grid] == [
        (5e5, 1e6),
        (5e5, 2e6),
        (6e5, 1e6),
        (6e5, 2e6),
    ]
    assert sweep.DropCase().load(DROP) == DROP.axle_load
    with pytest.raises(ValueError, match="axle_load must be in"):
        sweep.DropCase(axle_load=-1.0)
    with pytest.raises(ValueError, match="axle_load must hold at least one value"):
        sweep.grid(axle_load=())


def test_per_case_load_equals_the_drop_options_load(cases, reference):
    # The independent route: the same cases without their own load, in drops whose
    # DropOptions carry it.
    for load in (1000.0, 3000.0):
        idx = [i for i, c in enumerate(cases) if c.axle_load == load]
        plain = [
            sweep.DropCase(params=cases[i].params, drop_height=cases[i].drop_height) for i in idx
        ]
        out = sweep.run(plain, DROP.replace(axle_load=load), OPTIONS)
        np.testing.assert_array_equal(out.rim_height, reference.rim_height[idx])
    assert reference.peak_deflection[4] > reference.peak_deflection[0]  # 3 kN sinks more


def test_serial_executor_equals_rollout(cases, reference):
    out = sweep.run(cases, DROP, OPTIONS, executor=executors.SerialExecutor())
    _same(out, reference)
    assert out.executor == "serial" and reference.executor == "rollout"


def test_local_processes_equal_rollout(cases, reference):
    with executors.ProcessExecutor(2) as pool:
        out = sweep.run(cases, DROP, OPTIONS, executor=pool, batch_size=3)
    _same(out, reference)
    assert out.executor == "processes(2)"


def test_dask_cluster_equals_rollout(cases, reference, client):
    ex = executors.DaskExecutor(client)
    assert ex.workers == 2 and ex.name.startswith("dask(tcp://127.0.0.1:")
    _same(sweep.run(cases, DROP, OPTIONS, executor=ex), reference)
    # A chunked sweep too: the chunk length is fixed on the client.
    chunked = sweep.SweepOptions(duration=0.04, chunk_steps=7)
    _same(sweep.run(cases, DROP, chunked, executor=ex), sweep.run(cases, DROP, chunked))


def test_dask_retries_failed_tasks(client, tmp_path):
    markers = [str(tmp_path / f"task{k}") for k in range(2)]
    assert executors.DaskExecutor(client, retries=1).map(_fail_once, markers) == [
        "task0",
        "task1",
    ]
    with pytest.raises(RuntimeError, match="transient failure"):
        executors.DaskExecutor(client, retries=0).map(_fail_once, [str(tmp_path / "x")])


def test_fit_on_dask_equals_serial(client):
    model = identify.RingModel()
    truth = TyreParams(radial_stiffness=1.6e6, tangential_stiffness=0.75e6)
    shell = [ModeTarget(n=n, group="radial", freq_hz=1.0) for n in range(5)]
    targets = [
        ModeTarget(n=t.n, group=t.group, freq_hz=float(v))
        for t, v in zip(shell, model.evaluate(truth, shell), strict=True)
    ]
    free = ("radial_stiffness", "tangential_stiffness")
    serial = identify.fit(targets, free, model, starts=3)
    ex = executors.DaskExecutor(client)
    assert identify.fit(targets, free, model, starts=3, executor=ex).to_dict() == serial.to_dict()


def test_what_is_shipped_is_small_and_model_free(cases):
    batch = sweep._Batch(0, cases[:1], DROP.with_tyre(timestep=1e-4), OPTIONS, None, "implicitfast")
    blob = pickle.dumps(batch)
    assert len(blob) < 4000 and b"MjModel" not in blob
    assert pickle.loads(blob) == batch


def test_divergence_on_a_worker_names_the_case():
    # The exact model at m = 16 needs h < 6e-5 s (tests/sim/test_sweep.py).
    drop = DROP.with_tyre(timestep=2e-4, formulation="exact")
    cases = sweep.grid(drop_height=(0.001, 0.002))
    with pytest.raises(SimulationDivergedError, match=r"diverged.*batch from sweep case 0"):
        sweep.run(
            cases,
            drop,
            sweep.SweepOptions(duration=0.05),
            executor=executors.SerialExecutor(),
            batch_size=1,
        )
    with pytest.raises(ValueError, match="batch_size must be an integer >= 1"):
        sweep.run(cases, drop, executor=executors.SerialExecutor(), batch_size=0)
