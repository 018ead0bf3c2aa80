"""``tyremjc compare``: the tyre file's predictions on the rigs against a ``.tir`` file.

The quantities calibration did not use (:mod:`tyremjc.sim.tir_compare`): FREQ_LONG, the
longitudinal plate stiffness, the cornering and camber stiffnesses, the pneumatic trail at
zero slip, the relaxation lengths (MF 6.x: slip stiffness / carcass stiffness), the
peak Fy / Fz and the lateral and yaw plate stiffnesses, at FNOMIN on the 3-D belt; a
table or JSON (``quantities``: ``name``, ``unit``, ``model``, ``tir``, ``ratio``), and
``--plot``: the rig's Fx(kappa), Fy(alpha), Mz(alpha) beside the Magic Formula's. The
work is estimated and checked before the rigs run; every number is checked finite before
it is printed.
"""

from __future__ import annotations

import argparse
import math
import sys

from tyremjc.commands import _guard
from tyremjc.commands import check_finite
from tyremjc.commands import print_json
from tyremjc.commands import tyre_file_from_args
from tyremjc.commands._guard import PLOT_SUFFIXES
from tyremjc.commands._guard import Output
from tyremjc.sim import stepping
from tyremjc.sim import tir_compare
from tyremjc.sim.roll_options import MIN_M
from tyremjc.theory.elements import validate_m
from tyremjc.theory.tir import read_tir


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "compare",
        help="the tyre file's predictions on the rigs against a .tir file's (what "
        "calibrate did not fit)",
        description="Put a tyre file (e.g. from tyremjc calibrate) on the rigs at the .tir "
        "file's FNOMIN and LONGVL, the 3-D belt, and compare with the file: FREQ_LONG (the "
        "in-plane ring's n = 1 on the fixed rim), LONGITUDINAL_STIFFNESS (plate), cornering "
        "and camber stiffness, pneumatic trail at zero slip, relaxation lengths (MF 6.x: slip "
        "stiffness / carcass stiffness, the model's from its own rigs), peak Fy / Fz, and "
        "LATERAL_ and YAW_STIFFNESS (plates). docs/calibration.md.",
    )
    p.add_argument("--tir", metavar="FILE", required=True, help="the .tir property file")
    p.add_argument(
        "--params", metavar="FILE", required=True, help="the tyre file (.toml, tyremjc params)"
    )
    p.add_argument(
        "--m",
        "-m",
        dest="m",
        type=int,
        default=64,
        help=f"belt elements, even, >= {MIN_M} (the rolling rig's; default 64)",
    )
    p.add_argument(
        "--duration",
        type=float,
        default=0.4,
        help="simulated time of each sweep point [s] (0.4, as cornering)",
    )
    p.add_argument("--window", type=float, default=0.2, help="averaging window [s] (0.2)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: all cores)")
    p.add_argument("--plot", metavar="PATH", default=None, help="write the curves (PNG, SVG)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--force", action="store_true", help="run past the work limit")
    _guard.declare(p, Output("--plot", "plot", "file", PLOT_SUFFIXES))
    p.set_defaults(run=run)


def check_rig_args(args: argparse.Namespace) -> None:
    """The numeric options, before any file is read (``calibrate --rig`` too)."""
    try:
        validate_m(args.m)
    except (TypeError, ValueError) as e:
        raise ValueError(f"--m {args.m}: {e}") from None
    if args.m < MIN_M:
        raise ValueError(f"--m must be >= {MIN_M} (the rolling rig's brush tread), got {args.m}.")
    if args.workers is not None and not 1 <= args.workers <= 256:
        raise ValueError(f"--workers must be in [1, 256], got {args.workers!r}.")
    for flag, value in (("--duration", args.duration), ("--window", args.window)):
        if not (math.isfinite(value) and 0 < value <= 10):
            raise ValueError(f"{flag} must be in (0, 10] s, got {value!r}.")


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    check_rig_args(args)
    from tyremjc.params import load_params

    load_params(args.params)  # size-limited, one-line errors (a flat file too)
    tyre = tyre_file_from_args(args)
    if tyre is None:
        raise ValueError(
            f"--params {args.params} is a flat parameter file: compare needs a tyre file "
            "(tyremjc calibrate writes one from a .tir file, tyremjc params from a size)."
        )
    tir = read_tir(args.tir)
    tir_compare.check_file_side(tir)  # the MF's coefficients, before the rigs
    options = tir_compare.rig_options(
        tyre, tir, m=args.m, duration=args.duration, window=args.window
    )
    params = tyre.model_params()
    _guard.check_rig_inputs(params, options.tyre)
    runs = tir_compare.rig_runs(options)
    advice = "a shorter --duration or a smaller --m"
    _guard.check_rig_work(params, options, args, what="compare", advice=advice, runs=runs)
    _announce(params, options, runs, args)
    for note in tir_compare.mismatch_notes(tyre, tir):
        print(f"tyremjc: note: compare: {note}", file=sys.stderr)
    result = tir_compare.compare_with_tir(
        tyre, tir, m=args.m, duration=args.duration, window=args.window, workers=args.workers
    )
    out = result.to_dict()
    check_finite(out, "compare")
    _check_result(out)
    out["tir"], out["params"] = str(args.tir), str(args.params)
    if args.plot is not None:
        from tyremjc.theory.magic_formula import MagicFormula
        from tyremjc.viz import compare_charts
        from tyremjc.viz import plotting

        fig = compare_charts.plot_compare(result.curves, MagicFormula.from_tir(tir))
        plotting.save_figure(fig, args.plot)
        out["plot"] = args.plot
    if args.json:
        print_json(out)
        return 0
    _print_table(out)
    return 0


def _check_result(out: dict) -> None:
    """The rig carried FNOMIN (within 5 %) at every sweep point; unsteady points noted."""
    from tyremjc.errors import ImplausibleResultError

    fz, load = out["curves"]["fz_n"], out["conditions"]["fz_n"]
    worst = max(abs(f / load - 1) for f in fz)
    if worst > 0.05:
        raise ImplausibleResultError(
            f"compare: the rig's Fz is {worst:.1%} off FNOMIN ({load:g} N) at a sweep point: "
            "the tyre did not carry the load steadily; a longer --duration or a larger --m."
        )
    unsteady = sum(not s for s in out["curves"]["steady"])
    if unsteady:
        print(
            f"tyremjc: note: compare: {unsteady} sweep point(s) not steady within the window "
            "(the rig's steady_tol); a longer --duration settles them.",
            file=sys.stderr,
        )


#: The 3-D rig with the two-direction tread took this many times the guard's step estimate
#: (:func:`tyremjc.sim.stepping.estimate_work`): 55.6 s of CPU against 9.8 s estimated for
#: the whole comparison at m = 64 (docs/calibration.md) [-].
MEASURED_FACTOR = 5.7


def estimate_cpu_s(params, options, runs: float) -> tuple[float, float]:
    """(steps, CPU seconds) of ``runs`` 3-D rig runs of ``options.duration``.

    The guard's step estimate at the automatic step times :data:`MEASURED_FACTOR`.
    """
    from tyremjc.model.tyre import timestep

    dt = timestep(params, options.tyre.replace(timestep=None))
    work = stepping.estimate_work(options.duration * runs, dt, options.tyre.m)
    return work.steps, MEASURED_FACTOR * work.wall_s


def _announce(params, options, runs: float, args: argparse.Namespace) -> None:
    """The wall-time estimate before the rigs run (stderr)."""
    steps, cpu_s = estimate_cpu_s(params, options, runs)
    print(
        f"tyremjc: note: compare: {runs:.3g} rig runs of {options.duration:g} s at m = "
        f"{options.tyre.m} (3-D belt, {options.load:g} N, {options.speed * 3.6:.4g} km/h), "
        f"{steps:.3g} steps: about {cpu_s:.0f} s of CPU, the "
        f"sweeps shared by --workers ({args.workers or 'all cores'}).",
        file=sys.stderr,
    )


def _print_table(out: dict) -> None:
    c = out["conditions"]
    print(
        f"compare: {out['params']} against {out['tir']} at Fz = {c['fz_n']:g} N, "
        f"{c['speed_mps'] * 3.6:.4g} km/h, {c['pressure_pa'] / 1e3:g} kPa, m = {c['m']}, "
        f"pretension {c['pretension']}"
    )
    print(f"  {'quantity':34s} {'unit':>6s} {'model':>12s} {'tir':>12s} {'ratio':>7s}")
    for q in out["quantities"]:
        tir = "-" if q["tir"] is None else f"{q['tir']:.5g}"
        ratio = "-" if q["ratio"] is None else f"{q['ratio']:.3f}"
        sign = "" if q.get("signs_agree", True) else "  (opposite sign)"
        print(f"  {q['name']:34s} {q['unit']:>6s} {q['model']:12.5g} {tir:>12s} {ratio:>7s}{sign}")
    for q in out["quantities"]:
        if q["tir"] is None:
            print(f"  no file value for {q['name']}: {q['note'].split('; tir: ', 1)[1]}")
    print(f"  wall time {out['wall_time_s']:.1f} s")
