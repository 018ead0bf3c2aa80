"""Local executors (tyremjc.executors): order, retries, the choice from the command line.
The Dask executor runs against a real LocalCluster in tests/sim/test_sweep_executors.py."""

from __future__ import annotations

import pathlib

import pytest

from tyremjc import executors


def _square(x: int) -> int:
    return x * x


def _fail_once(marker: str) -> str:
    """Raises on the first call for a marker file, succeeds afterwards (any process)."""
    path = pathlib.Path(marker)
    if not path.exists():
        path.write_text("failed once")
        raise RuntimeError(f"transient failure for {marker}")
    return path.name


def test_serial_keeps_the_order():
    with executors.SerialExecutor() as ex:
        assert ex.map(_square, [3, 1, 2]) == [9, 1, 4]
        assert ex.name == "serial" and ex.workers == 1


def test_processes_keep_the_order_and_retry(tmp_path):
    with executors.ProcessExecutor(2, retries=1) as ex:
        assert ex.name == "processes(2)" and ex.workers == 2
        assert ex.map(_square, list(range(7))) == [k * k for k in range(7)]
        markers = [str(tmp_path / f"m{k}") for k in range(3)]
        assert ex.map(_fail_once, markers) == ["m0", "m1", "m2"]
    with executors.ProcessExecutor(2) as ex, pytest.raises(RuntimeError, match="transient"):
        ex.map(_fail_once, [str(tmp_path / "once")])


def test_executor_from(monkeypatch):
    monkeypatch.delenv(executors.SCHEDULER_ENV, raising=False)
    assert isinstance(executors.executor_from(), executors.SerialExecutor)
    assert isinstance(executors.executor_from(workers=1), executors.SerialExecutor)
    pool = executors.executor_from(workers=3)
    assert isinstance(pool, executors.ProcessExecutor) and pool.workers == 3
    with pytest.raises(ValueError, match="workers must be an integer >= 1"):
        executors.executor_from(workers=0)
    monkeypatch.setenv(executors.SCHEDULER_ENV, "tcp://127.0.0.1:1")
    with pytest.raises(ValueError, match="exclude each other"):
        executors.executor_from(workers=2)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"workers": 0}, "workers must be an integer >= 1"),
        ({"workers": 2, "retries": -1}, "retries must be an integer >= 0"),
    ],
)
def test_process_executor_errors(kwargs, match):
    with pytest.raises(ValueError, match=match):
        executors.ProcessExecutor(**kwargs)


def test_dask_executor_needs_an_address():
    with pytest.raises(ValueError, match="scheduler must be an address"):
        executors.DaskExecutor("")
