"""Benchmarks of tyremjc, one subcommand per subsystem: ``fe``, ``modal``, ``sim``.

``fe`` times the eigen-solvers of tyremjc.fe on one belt for a range of m: ``dense``
(scipy.linalg.eigh, generalized, all modes), ``sparse`` (eigsh shift-invert, the lowest
--sparse-modes), ``banded`` (eig_banded after the interleaved node order, lumped mass
only, all modes) and ``bloch`` (a x a Hermitian problems per wave number, all modes).
Each time is the best of a few runs of ``fe.solve_modes`` end to end: assembly, solve
and mode identification (shapes included). The ``*-freq`` variants time
``fe.frequencies_hz`` (frequencies only, no shapes). With --write the Markdown table replaces
the ``fe`` section of BENCHMARKS.md (between its marker comments), leaving the other
sections alone. On a shared machine pin the BLAS threads (OPENBLAS_NUM_THREADS=1): busy
BLAS threads competing with other processes make LAPACK calls up to 10x slower and the
times erratic; the value used is recorded.

Usage:
  python scripts/bench.py fe [--belt B] [--mass M,M] [--m M,M,...] [--solvers S,S,...]
      [--sparse-modes K] [--min-time S] [--max-repeat N] [--write FILE] [--json FILE]

Example:
  OPENBLAS_NUM_THREADS=1 python scripts/bench.py fe --write BENCHMARKS.md
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import sys
import time
from collections.abc import Callable
from collections.abc import Sequence

import numpy as np
import scipy

from tyremjc.params import TyreParams
from tyremjc.theory import fe
from tyremjc.theory.elements import Belt

FE_SOLVERS = ("dense", "sparse", "banded", "bloch", "dense-freq", "banded-freq", "bloch-freq")
DEFAULT_M = (32, 64, 128, 256, 512, 1024)


def machine_info() -> dict[str, str | int]:
    """CPU count, CPU model, date and library versions of this run."""
    return _sibling("_bench_common").machine_info(
        numpy=np.__version__,
        scipy=scipy.__version__,
        blas_threads=os.environ.get("OPENBLAS_NUM_THREADS", "default"),
    )


def best_time(func: Callable[[], object], *, min_time: float, max_repeat: int) -> float:
    """Best wall time of ``func`` [s] over runs until ``min_time`` is spent or max_repeat."""
    best = float("inf")
    spent = 0.0
    for _ in range(max_repeat):
        start = time.perf_counter()
        func()
        elapsed = time.perf_counter() - start
        best = min(best, elapsed)
        spent += elapsed
        if spent >= min_time:
            break
    return best


def _fe_call(params: TyreParams, belt: str, m: int, mass: str, solver: str, k: int):
    n_modes = min(k, Belt.parse(belt).dofs_per_node * m - 1) if solver == "sparse" else None
    if solver.endswith("-freq"):
        base = solver.removesuffix("-freq")
        return lambda: fe.frequencies_hz(params, belt, m, mass=mass, solver=base, n_modes=n_modes)
    return lambda: fe.solve_modes(params, belt, m, mass=mass, solver=solver, n_modes=n_modes)


def bench_fe(args: argparse.Namespace) -> dict:
    """Runs the fe benchmark; returns the results and the machine description."""
    params = TyreParams()
    a = Belt.parse(args.belt).dofs_per_node
    tables = []
    for mass in args.mass:
        solvers = [s for s in args.solvers if not (s.startswith("banded") and mass != "lumped")]
        rows = []
        for m in args.m:
            row: dict[str, float | int | str] = {"m": m, "dofs": a * m}
            for solver in solvers:
                call = _fe_call(params, args.belt, m, mass, solver, args.sparse_modes)
                row[solver] = best_time(call, min_time=args.min_time, max_repeat=args.max_repeat)
            for key, group in (("fastest_shapes", _SHAPES), ("fastest_freq", _FREQ)):
                times = {s: row[s] for s in solvers if s in group}
                row[key] = min(times, key=times.get) if times else "-"
            rows.append(row)
            print(f"{mass}: " + ", ".join(_fmt_cell(k, v) for k, v in row.items()), flush=True)
        tables.append({"mass": mass, "solvers": solvers, "rows": rows})
    return {
        "machine": machine_info(),
        "belt": args.belt,
        "sparse_modes": args.sparse_modes,
        "tables": tables,
    }


_SHAPES = ("dense", "banded", "bloch")
_FREQ = ("dense-freq", "banded-freq", "bloch-freq")


def _fmt_cell(key: str, value: float | int | str) -> str:
    return f"{key}={value:.4g}" if isinstance(value, float) else f"{key}={value}"


def fe_markdown(result: dict) -> str:
    """The fe section of BENCHMARKS.md for a :func:`bench_fe` result."""
    mach = result["machine"]
    k = result["sparse_modes"]
    lines = [
        "## FE eigen-solvers (`scripts/bench.py fe`)",
        "",
        f"Belt `{result['belt']}`, Table 1 parameters. Wall time [s], best of repeated runs."
        " `dense`, `sparse`, `banded`, `bloch`: `fe.solve_modes` end to end (assembly,"
        " solve, mass-normalised shapes, mode identification); all a m modes except"
        f" `sparse` (the lowest {k}). `*-freq`: `fe.frequencies_hz`, frequencies only."
        " `banded` needs the lumped mass.",
        "",
        f"Machine: {mach['nproc']} CPUs (`nproc`), {mach['cpu']}; {mach['date']}; Python"
        f" {mach['python']}, numpy {mach['numpy']}, scipy {mach['scipy']};"
        f" OPENBLAS_NUM_THREADS={mach['blas_threads']}. Regenerate with"
        " `OPENBLAS_NUM_THREADS=1 python scripts/bench.py fe --write BENCHMARKS.md` (about"
        " a minute); on a machine shared with other jobs expect +-30 % noise on the larger"
        " cases.",
    ]
    for table in result["tables"]:
        solvers = table["solvers"]
        head = ["m", "a m", *solvers, "fastest (shapes)", "fastest (freq)"]
        lines += [
            "",
            f"### {table['mass']} mass",
            "",
            "| " + " | ".join(head) + " |",
            "|" + "---:|" * (len(solvers) + 2) + "---|---|",
        ]
        for row in table["rows"]:
            cells = [str(row["m"]), str(row["dofs"])] + [f"{row[s]:.4f}" for s in solvers]
            cells += [str(row["fastest_shapes"]), str(row["fastest_freq"])]
            lines.append("| " + " | ".join(cells) + " |")
        lines += ["", *_summary(table)]
    return "\n".join(lines) + "\n"


def _summary(table: dict) -> list[str]:
    """Which solver is faster where, in words, from one mass model's rows."""
    rows, solvers = table["rows"], table["solvers"]
    last = rows[-1]
    out = []

    def ratio(a: str, b: str) -> str:
        return f"{last[a] / last[b]:.0f}x" if a in solvers and b in solvers else "-"

    wins = sorted({str(r["fastest_shapes"]) for r in rows})
    out.append(
        f"- All modes with shapes: fastest {', '.join(wins)}; at m = {last['m']} bloch is "
        f"{ratio('dense', 'bloch')} faster than dense"
        + (f", banded {last['banded'] / last['dense']:.2f}x dense" if "banded" in solvers else "")
        + "."
    )
    out.append(
        f"- Frequencies only: bloch-freq is {ratio('dense-freq', 'bloch-freq')} faster than "
        f"dense-freq at m = {last['m']}"
        + (
            f"; banded-freq {ratio('dense-freq', 'banded-freq')} faster than dense-freq"
            if "banded-freq" in solvers
            else ""
        )
        + "."
    )
    if "sparse" in solvers and "dense" in solvers:
        first = next((r["m"] for r in rows if r["sparse"] < r["dense"]), None)
        out.append(
            f"- Lowest modes only: sparse beats a full dense solve from m = {first} on "
            f"({last['sparse']:.3f} s vs {last['dense']:.2f} s at m = {last['m']})."
        )
    return out


_BEGIN = "<!-- bench:fe:begin -->"
_END = "<!-- bench:fe:end -->"


def write_section(path: pathlib.Path, body: str, *, begin: str = _BEGIN, end: str = _END) -> None:
    """Replaces the text between the begin/end markers of ``path`` (appends if absent)."""
    block = f"{begin}\n{body}{end}\n"
    if path.exists():
        text = path.read_text(encoding="utf-8")
        if begin in text and end in text:
            pre, rest = text.split(begin, 1)
            _, post = rest.split(end, 1)
            text = pre + block + post.lstrip("\n")
        else:
            text = text.rstrip("\n") + "\n\n" + block
    else:
        text = "# Benchmarks\n\nRegenerate each section with the command in its title.\n\n" + block
    path.write_text(text, encoding="utf-8")


def _csv(kind: type) -> Callable[[str], list]:
    def parse(text: str) -> list:
        try:
            return [kind(v) for v in text.split(",") if v.strip()]
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"expected a comma-separated list, got {text!r}"
            ) from None

    return parse


def _run_fe(args: argparse.Namespace) -> int:
    result = bench_fe(args)
    text = fe_markdown(result)
    print()
    print(text)
    if args.write:
        write_section(pathlib.Path(args.write), text)
        print(f"updated {args.write}")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(result, indent=1) + "\n", encoding="utf-8")
    return 0


def _sibling(name: str):
    """Imports scripts/<name>.py, next to this file, whatever the working directory."""
    import importlib.util

    path = pathlib.Path(__file__).with_name(f"{name}.py")
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    # Registered before it runs: dataclasses look their module up in sys.modules.
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def _add_modal_arguments(p: argparse.ArgumentParser) -> None:
    _sibling("bench_modal").add_arguments(p)


def _run_modal(args: argparse.Namespace) -> int:
    bench_modal = _sibling("bench_modal")
    info = machine_info()
    info["openblas_threads"] = os.environ.get("OPENBLAS_NUM_THREADS", "unset")
    rows = bench_modal.bench_modal(args.belt, [int(v) for v in args.m.split(",")], args.repeat)
    text = bench_modal.markdown(rows, info, args.belt)
    print()
    print(text)
    if args.write:
        write_section(
            pathlib.Path(args.write),
            text,
            begin="<!-- bench:modal:begin -->",
            end="<!-- bench:modal:end -->",
        )
        print(f"updated {args.write}")
    return 0


def _run_sim(args: argparse.Namespace) -> int:
    rest = args.rest[1:] if args.rest[:1] == ["--"] else args.rest  # bench.py sim -- OPTIONS
    return _sibling("bench_sim").main(rest)


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["sim"]:
        # Everything after "sim" belongs to scripts/bench_sim.py ("--" optional), which
        # argparse's REMAINDER would refuse when it starts with an option.
        return _run_sim(argparse.Namespace(rest=argv[1:]))
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    sub = parser.add_subparsers(dest="bench", metavar="BENCH", required=True)
    p = sub.add_parser("fe", help="FE eigen-solvers: dense, sparse, banded, bloch")
    p.add_argument("--belt", default="beamstring", choices=("truss", "beam", "beamstring"))
    p.add_argument(
        "--mass",
        type=_csv(str),
        default=["lumped", "consistent"],
        help="comma-separated mass models (default lumped,consistent)",
    )
    p.add_argument("--m", type=_csv(int), default=list(DEFAULT_M), help="comma-separated m")
    p.add_argument("--solvers", type=_csv(str), default=list(FE_SOLVERS))
    p.add_argument("--sparse-modes", type=int, default=40, help="modes of the sparse solver")
    p.add_argument("--min-time", type=float, default=0.5, help="time per case to repeat for [s]")
    p.add_argument("--max-repeat", type=int, default=5, help="most runs per case")
    p.add_argument("--write", metavar="FILE", help="update the fe section of this Markdown file")
    p.add_argument("--json", metavar="FILE", help="also write the raw results as JSON")
    p.set_defaults(run=_run_fe)
    p = sub.add_parser("modal", help="MuJoCo modal pipeline vs a dense eigh of the same K, M")
    _add_modal_arguments(p)
    p.set_defaults(run=_run_modal)
    p = sub.add_parser("sim", help="forward simulation speed: formulations and integrators")
    p.add_argument("rest", nargs=argparse.REMAINDER, help="options of scripts/bench_sim.py")
    p.set_defaults(run=_run_sim)
    args = parser.parse_args(argv)
    if args.bench == "fe":
        unknown = sorted(set(args.solvers) - set(FE_SOLVERS))
        if unknown:
            p.error(f"unknown solvers {unknown}; valid: {list(FE_SOLVERS)}")
        if sorted(set(args.mass) - {"lumped", "consistent"}):
            p.error(f"mass must be lumped and/or consistent, got {args.mass}")
        if any(m < 8 or m % 2 for m in args.m):
            p.error(f"every m must be an even integer >= 8, got {args.m}")
    return args.run(args)


if __name__ == "__main__":
    raise SystemExit(main())
