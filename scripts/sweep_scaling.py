"""One drop sweep on every executor: identical results, and the wall times.

Runs the same grid of drops (pressures x axle loads, :func:`tyremjc.sim.sweep.grid`)
through ``mujoco.rollout`` in this process with 1 and 2 threads, through the serial
executor (one case after the other, each compiled on its own), through 2 local worker
processes (:class:`tyremjc.executors.ProcessExecutor`) and through a Dask
``LocalCluster`` of 2 worker processes, 1 thread each, on the loopback interface
(:class:`tyremjc.executors.DaskExecutor`). Every result must equal the first bitwise.
Wall times are the best of --repeat runs, interleaved, with the CPU time this process and
the worker processes spent in that run (psutil): CPU / wall is the number of cores the
run got, which on a shared machine tells contention from poor scaling. The process pool
and the cluster are started once, and their start-up is reported apart.

Writes --out/sweep_scaling.json and, with --doc, the table into that Markdown file
between ``<!-- BEGIN scaling:table -->`` and ``<!-- END scaling:table -->``.

Usage:
  python scripts/sweep_scaling.py [--m M] [--duration S] [--pressures N] [--repeat R]
      [--out DIR] [--doc FILE]

Example:
  python scripts/sweep_scaling.py --m 64 --duration 0.3 --doc docs/distributed.md
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import platform
import re
import time
from collections.abc import Sequence

import numpy as np

from tyremjc import executors
from tyremjc.sim import sweep
from tyremjc.sim.drop import DROP_TYRE
from tyremjc.sim.drop import DropOptions


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--m", type=int, default=64, help="belt elements (default 64)")
    parser.add_argument("--duration", type=float, default=0.3, help="simulated s per case")
    parser.add_argument("--pressures", type=int, default=12, help="pressures 165..275 kPa")
    parser.add_argument("--repeat", type=int, default=2, help="best of R runs (default 2)")
    parser.add_argument("--out", default="renders/sweep_scaling", help="output folder")
    parser.add_argument("--doc", default=None, help="Markdown file whose table to rewrite")
    args = parser.parse_args(argv)
    from distributed import Client
    from distributed import LocalCluster

    drop = DropOptions(tyre=DROP_TYRE.replace(m=args.m))
    cases = sweep.grid(
        pressure=np.linspace(165e3, 275e3, args.pressures), axle_load=(1000.0, 3000.0)
    )
    options = sweep.SweepOptions(duration=args.duration)
    t0 = time.perf_counter()
    pool = executors.ProcessExecutor(2)
    pool.map(abs, [0, 0])  # start the workers
    pool_start = time.perf_counter() - t0
    t0 = time.perf_counter()
    cluster = LocalCluster(
        n_workers=2, processes=True, threads_per_worker=1, host="127.0.0.1", dashboard_address=None
    )
    client = Client(cluster)
    dask = executors.DaskExecutor(client)
    dask_start = time.perf_counter() - t0
    import psutil

    pids = [os.getpid(), *pool._pool._processes, *client.run(os.getpid).values()]
    procs = [psutil.Process(pid) for pid in pids]

    def cpu_seconds() -> float:
        return sum(sum(p.cpu_times()[:2]) for p in procs)

    runs = {
        "rollout, 1 thread": lambda: sweep.run(cases, drop, options),
        "rollout, 2 threads": lambda: sweep.run(
            cases, drop, sweep.SweepOptions(duration=args.duration, nthread=2)
        ),
        "serial executor": lambda: sweep.run(
            cases, drop, options, executor=executors.SerialExecutor()
        ),
        "2 local processes": lambda: sweep.run(cases, drop, options, executor=pool),
        "Dask LocalCluster, 2 workers": lambda: sweep.run(cases, drop, options, executor=dask),
    }
    best = {k: np.inf for k in runs}
    cpu = {k: np.nan for k in runs}
    reference = None
    identical = {}
    try:
        for _ in range(args.repeat):
            for name, fn in runs.items():
                t0, c0 = time.perf_counter(), cpu_seconds()
                result = fn()
                wall, used = time.perf_counter() - t0, cpu_seconds() - c0
                if wall < best[name]:
                    best[name], cpu[name] = wall, used
                if reference is None:
                    reference = result
                identical[name] = bool(
                    np.array_equal(result.rim_height, reference.rim_height)
                    and np.array_equal(result.rim_velocity, reference.rim_velocity)
                )
    finally:
        pool.close()
        client.close()
        cluster.close()
    load = os.getloadavg()[1] if hasattr(os, "getloadavg") else float("nan")
    base = best["rollout, 1 thread"]
    cpus = executors.available_cpus()
    header = (
        f"{len(cases)} drops (beam+string m = {args.m}, {drop.tyre.formulation}, "
        f"{args.duration:g} s each, {reference.steps} steps of {reference.timestep:.3g} s), "
        f"{platform.machine()} with {cpus} CPUs (5-minute load average {load:.1f} at the end, "
        f"other work included); best of {args.repeat}; process pool start "
        f"{pool_start:.2f} s and cluster start {dask_start:.2f} s not included:"
    )
    lines = [
        header,
        "",
        "| how | wall time [s] | speed-up over 1 thread | CPU time [s] | CPUs used "
        "(CPU / wall) | identical to 1 thread |",
        "|---|---:|---:|---:|---:|---|",
    ]
    for name in runs:
        lines.append(
            f"| {name} | {best[name]:.2f} | {base / best[name]:.2f} | {cpu[name]:.2f} | "
            f"{cpu[name] / best[name]:.2f} | {'bitwise' if identical[name] else 'NO'} |"
        )
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "sweep_scaling.json").write_text(
        json.dumps(
            {
                "cases": len(cases),
                "m": args.m,
                "duration_s": args.duration,
                "cpus": cpus,
                "load_average_5min": load,
                "wall_time_s": best,
                "cpu_time_s": cpu,
                "identical": identical,
                "pool_start_s": pool_start,
                "cluster_start_s": dask_start,
                "peak_deflection_m": reference.peak_deflection.tolist(),
            },
            indent=1,
        )
        + "\n"
    )
    print("\n".join(lines))
    if args.doc:
        doc = pathlib.Path(args.doc)
        text = doc.read_text(encoding="utf-8")
        pattern = re.compile(
            r"(<!-- BEGIN scaling:table -->\n).*?(<!-- END scaling:table -->)", re.S
        )
        if not pattern.search(text):
            raise ValueError(f"{doc} lacks the scaling:table markers.")
        text = pattern.sub(lambda m: m.group(1) + "\n".join(lines) + "\n" + m.group(2), text)
        doc.write_text(text, encoding="utf-8")
        print(f"rewrote the table of {doc}")
    return 0 if all(identical.values()) else 1


if __name__ == "__main__":
    raise SystemExit(main())
