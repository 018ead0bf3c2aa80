"""The car on four flexible 3-D tyres: its speed, in threads or not, beside the 2-D rig (issue 25).

One run times, in interleaved repeats: the car (``tyremjc.sim.vehicle.simulate``, straight
running at 60 km/h for ``--duration`` s, the tyres settled first and not timed) on four
flexible tyres (beam+string m = 64, ``sms``, the cornering rig's tyre) advanced in turn
(``workers=1``) and in two threads (``workers=2``), the same car on point-contact brush
tyres, and the 2-D rolling rig (``tyremjc roll``, m = 64, 0.6 s): the ratio of each to the
2-D rig's real-time factor of the same run is the number to carry to another machine.
With ``--write FILE`` the table replaces the section between ``<!-- bench:car:begin -->``
and ``<!-- bench:car:end -->`` (appended if missing).

Usage:
  python scripts/bench_car.py [--repeats N] [--duration S] [--write BENCHMARKS.md]
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import os
import pathlib
import platform
import re
import statistics

from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.rolling import roll
from tyremjc.sim.vehicle import CarOptions
from tyremjc.sim.vehicle import simulate

BEGIN, END = "<!-- bench:car:begin -->", "<!-- bench:car:end -->"
SPEED = 60.0 / 3.6


def _car(kind: str, workers: int, duration: float) -> float:
    options = dataclasses.replace(CarOptions(), tyres=kind, workers=workers)
    series = simulate(options, SPEED, duration, lambda t: 0.0)
    return float(series["t"][-1]) / float(series["wall_s"])


def _rig() -> float:
    return roll(None, RollOptions()).real_time_factor


def main() -> None:
    """Times the cases and prints (or writes) the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--duration", type=float, default=1.0)
    parser.add_argument("--write", metavar="FILE", default=None)
    args = parser.parse_args()
    cases = {
        "2-D rig, one tyre": _rig,
        "car, 4 flexible tyres, in turn": lambda: _car("flexible", 1, args.duration),
        "car, 4 flexible tyres, 2 threads": lambda: _car("flexible", 2, args.duration),
        "car, 4 point tyres": lambda: _car("point", 1, args.duration),
    }
    times: dict[str, list[float]] = {name: [] for name in cases}
    for _ in range(args.repeats):
        for name, case in cases.items():
            times[name].append(case())
    rig = statistics.median(times["2-D rig, one tyre"])
    date = datetime.date.today().isoformat()
    lines = [
        f"Straight running at 60 km/h, {args.duration:g} s, beam+string m = 64, `sms` "
        f"(`python scripts/bench_car.py --write BENCHMARKS.md`), {date}, "
        f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs:",
        "",
        "| case | real-time factor (median) | repeats | ratio to the 2-D rig |",
        "|---|---:|---|---:|",
    ]
    for name, values in times.items():
        median = statistics.median(values)
        runs = ", ".join(f"{v:.3f}" for v in values)
        lines.append(f"| {name} | {median:.3f}x | {runs} | {median / rig:.3f} |")
    section = "\n".join(lines)
    print(section)
    if args.write:
        path = pathlib.Path(args.write)
        text = path.read_text()
        block = f"{BEGIN}\n{section}\n{END}"
        pattern = re.compile(re.escape(BEGIN) + ".*?" + re.escape(END), re.S)
        text = pattern.sub(block, text) if pattern.search(text) else f"{text}\n{block}\n"
        path.write_text(text)


if __name__ == "__main__":
    main()
