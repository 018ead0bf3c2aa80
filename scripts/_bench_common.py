"""Helpers shared by the benchmark scripts (scripts/bench.py, scripts/bench_sim.py).

Not a script: the benchmarks load it by path (scripts/ is not a package), so it
imports the standard library only.
"""

from __future__ import annotations

import datetime
import os
import pathlib
import platform
import re


def cpu_model() -> str:
    """The CPU model name from /proc/cpuinfo, else ``platform.processor()`` or "unknown"."""
    model = platform.processor() or "unknown"
    try:
        text = pathlib.Path("/proc/cpuinfo").read_text(encoding="utf-8")
        found = re.search(r"^model name\s*:\s*(.+)$", text, flags=re.MULTILINE)
        if found:
            model = found.group(1).strip()
    except OSError:
        pass
    return model


def machine_info(**extra: str) -> dict[str, str | int]:
    """CPU count, CPU model, date and Python version of this run, then ``extra``.

    Args:
        extra: further entries (library versions, settings), kept in the given order.

    Returns:
        ``nproc`` (the CPUs this process may use), ``cpu``, ``date``, ``python`` and
        the ``extra`` entries.
    """
    nproc = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return {
        "nproc": int(nproc or 0),
        "cpu": cpu_model(),
        "date": datetime.date.today().isoformat(),
        "python": platform.python_version(),
        **extra,
    }
