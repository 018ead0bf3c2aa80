"""``tyremjc calibrate``: fit the tyre file to a ``.tir`` file's quick targets (theory only).

Geometry, pressure, belt mass, FREQ_WINDUP, VERTICAL_STIFFNESS, FREQ_LAT and FREQ_YAW
(:mod:`tyremjc.sim.tir_calibration`); the targets that need the rig are refused with the
reason. ``--rig`` adds the longitudinal slip stiffness Kxk at FNOMIN, fitted by the tread's
bristle stiffness on compare's cornering rig, the rolling resistance at LONGVL by the
carcass's dampers (one factor on ``[rubber]`` sidewall_damping and belt_damping), and
LATERAL_STIFFNESS on the lateral plate: by k_w where the file has no FREQ_LAT / FREQ_YAW,
and where it has them by the belt's lateral bending stiffness EI_y (k_w and k_phi refitted
to the modes at each EI_y; ``--keep-bending`` keeps EI_y and refuses the target there)
(:mod:`tyremjc.sim.tir_rig_calibration`, :mod:`tyremjc.sim.tir_rig_lateral`), after an
estimate on stderr (refused above ``--max-minutes``) and with a progress line per rig
evaluation; the other plate stiffnesses stay refused with the reason; ``--fit-cornering``
adds the cornering stiffness Kya by the tread across (then no longer a prediction). Each
target's residual, what sits on a bound and the wall time are reported; the calibrated tyre
is written as a tyre file (``--out``, atomically).
"""

from __future__ import annotations

import argparse
import math
import sys

from tyremjc.commands import _guard
from tyremjc.commands import check_output_file
from tyremjc.commands import print_json
from tyremjc.commands._guard import Output
from tyremjc.sim import tir_calibration
from tyremjc.sim import tyre_file
from tyremjc.theory.elements import validate_m
from tyremjc.theory.tir import read_tir


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "calibrate",
        help="fit the tyre file to a .tir file's geometry, pressure, belt mass, stiffness "
        "and belt modes",
        description="Fit the flexible tyre (the inflated equilibrium) to a TNO MF-Tyre / "
        "MF-Swift .tir file: geometry, NOMPRES, BELT_MASS (density), FREQ_WINDUP (k_theta), "
        "VERTICAL_STIFFNESS (the sidewall's string length), FREQ_LAT (k_w), FREQ_YAW "
        "(k_phi), with the analytical rings (well under a second). --rig adds the "
        "longitudinal slip stiffness at FNOMIN (the tread's bristle stiffness, on the "
        "cornering rig), the rolling resistance at LONGVL (the carcass's dampers) and "
        "LATERAL_STIFFNESS on the lateral plate (the belt's lateral bending stiffness EI_y "
        "where the file has FREQ_LAT / FREQ_YAW, k_w where it has neither): tens of "
        "seconds at m = 64; the other plates are refused with the reason. "
        "docs/calibration.md.",
    )
    p.add_argument("--tir", metavar="FILE", required=True, help="the .tir property file")
    p.add_argument("--out", metavar="FILE", required=True, help="the tyre file to write (.toml)")
    p.add_argument(
        "--m",
        "-m",
        dest="m",
        type=int,
        default=64,
        help="belt elements the file is meant for, recorded (the targets are the continuous "
        "ring's; default 64)",
    )
    p.add_argument(
        "--rig",
        action="store_true",
        help="also fit the rig targets: the slip stiffness Kxk at FNOMIN by the tread's "
        "brush_tangential_stiffness (the cornering rig at alpha = 0, kappa = -+0.005), "
        "the rolling resistance at LONGVL by the carcass's dampers, LATERAL_STIFFNESS on "
        "the lateral plate (by EI_y, or by k_w without FREQ_LAT / FREQ_YAW); m >= 64, tens "
        "of seconds",
    )
    p.add_argument(
        "--keep-bending",
        action="store_true",
        help="with --rig: keep the belt's default lateral bending stiffness EI_y = E d b^3 / "
        "12 and the modes' k_w, k_phi; LATERAL_STIFFNESS is then refused where the file has "
        "FREQ_LAT / FREQ_YAW (the fit of EI_y can leave FREQ_YAW short, reported: "
        "docs/calibration.md)",
    )
    p.add_argument(
        "--fit-cornering",
        action="store_true",
        help="with --rig: also fit the tread across (brush_lateral_stiffness) to the file's "
        "cornering stiffness Kya on the cornering rig (alpha = -+0.1 deg); off by default: "
        "the tread stays isotropic and the cornering stiffness is compare's prediction",
    )
    p.add_argument(
        "--max-minutes",
        type=float,
        default=10.0,
        help="with --rig: refuse rig work estimated above this many minutes (default 10)",
    )
    p.add_argument(
        "--duration",
        type=float,
        default=1.2,
        help="with --rig: simulated s per slip rig run (1.2: with the fitted dampers the "
        "loaded tyre's vertical mode rings for about a second; docs/calibration.md)",
    )
    p.add_argument("--window", type=float, default=0.3, help="with --rig: averaging window (0.3)")
    p.add_argument(
        "--roll-duration",
        type=float,
        default=1.6,
        help="with --rig: simulated s per rolling-resistance run, (0.4, 10] (1.6; its window "
        "0.3 s)",
    )
    p.add_argument("--workers", type=int, default=None, help="with --rig: processes (all cores)")
    p.add_argument("--json", action="store_true", help="print JSON")
    p.add_argument("--force", action="store_true", help="with --rig: run past the work limits")
    _guard.declare(p, Output("--out", "out", "file", (".toml",)))
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    check_output_file(args.out, "--out", (".toml",))
    validate_m(args.m)
    if args.fit_cornering and not args.rig:
        raise ValueError("--fit-cornering needs --rig (it fits on the cornering rig).")
    if args.keep_bending and not args.rig:
        raise ValueError("--keep-bending needs --rig (EI_y is fitted on the lateral plate).")
    if args.rig:
        _check_rig_args(args)
    tir = read_tir(args.tir)
    result = tir_calibration.calibrate_from_tir(tir, m=args.m)
    if args.rig:
        result = _rig(result, tir, args)
    tyre_file.save_tyre_file(result.tyre, args.out)
    out = result.to_dict()
    out["tir"] = str(args.tir)
    out["out"] = str(args.out)
    if args.json:
        print_json(out)
        return 0
    print(f"Calibration of the inflated-equilibrium tyre to {args.tir} (MF {tir.mf_version})")
    print(f"  {'target':28s} {'file':>12s} {'model':>12s} {'residual':>10s}  parameter")
    for t in result.targets:
        flag = "  ON BOUND" if t.on_bound else ""
        cost = f"  ({t.evaluations} rig evaluations, {t.wall_time_s:.1f} s)" if _is_rig(t) else ""
        print(
            f"  {t.name:28s} {t.tir:12.6g} {t.model:12.6g} {t.residual:+10.2e}  "
            f"{t.parameter} = {t.value:.6g}{flag}{cost}"
        )
        if t.on_bound and t.bound_reason:
            print(f"      why: {t.bound_reason}")
    for r in result.refused:
        value = "-" if r.tir is None else f"{r.tir:.6g}"
        print(f"  not calibrated: {r.name} ({value}): {r.reason}")
    for c in result.checks:
        print(f"  check (not fitted): {c.name} {c.model:.6g} against {c.tir:.6g} {c.unit} "
              f"(ratio {c.ratio:.3f}): {c.note}")  # fmt: skip
    bound = out["on_bound"]
    print(f"  on a bound: {', '.join(bound) if bound else 'none'}")
    print(f"  wall time {result.wall_time_s:.3f} s; wrote {args.out}")
    return 0


def _is_rig(target: object) -> bool:
    from tyremjc.sim.tir_rig_calibration import RigTarget

    return isinstance(target, RigTarget)


def _check_rig_args(args: argparse.Namespace) -> None:
    """The rig's options (compare's checks, and ``--max-minutes``), before any file is read."""
    from tyremjc.commands.compare import check_rig_args

    check_rig_args(args)
    if not (math.isfinite(args.max_minutes) and args.max_minutes > 0):
        raise ValueError(f"--max-minutes must be > 0, got {args.max_minutes!r}.")
    if not (math.isfinite(args.roll_duration) and 0.4 < args.roll_duration <= 10.0):
        raise ValueError(
            f"--roll-duration must be in (0.4, 10] s (the 0.3 s window after the load "
            f"ramps), got {args.roll_duration!r}."
        )


def _rig(quick, tir, args: argparse.Namespace):
    """The rig targets (:mod:`tyremjc.sim.tir_rig_calibration`), estimated and announced first."""
    from tyremjc.commands.compare import estimate_cpu_s
    from tyremjc.sim import tir_compare
    from tyremjc.sim import tir_rig_calibration as rig

    options = tir_compare.rig_options(  # FNOMIN, before the rigs
        quick.tyre, tir, m=args.m, duration=args.duration, window=args.window
    )
    params = quick.tyre.model_params()
    _guard.check_rig_inputs(params, options.tyre)
    cornering, bending = args.fit_cornering, not args.keep_bending
    per_evaluation = rig.evaluation_runs(
        tir, args.duration, args.roll_duration, cornering=cornering, bending=bending
    )
    most = rig.MAX_EVALUATIONS * per_evaluation
    advice = "a shorter --duration, --max-minutes"
    if most > 0:
        what = "calibrate --rig"
        _guard.check_rig_work(params, options, args, what=what, advice=advice, runs=most)
    steps, cpu_s = estimate_cpu_s(params, options, per_evaluation)
    limit_s = 60.0 * args.max_minutes
    work = (
        f"up to {rig.MAX_EVALUATIONS} evaluations per target of {per_evaluation:.3g} rig runs "
        f"of {args.duration:g} s in all ({steps:.3g} steps, about {cpu_s:.0f} s of CPU) at m = "
        f"{args.m}, at most about {rig.MAX_EVALUATIONS * cpu_s:.0f} s"
    )
    if rig.MAX_EVALUATIONS * cpu_s > limit_s and not args.force:
        raise ValueError(
            f"calibrate --rig refused: {work}, above --max-minutes {args.max_minutes:g}: "
            f"{advice}, or --force."
        )
    names = {
        "longitudinal_slip_stiffness_n": "Kxk (slip rig)",
        "rolling_resistance_n": "rolling resistance (free roll)",
        "lateral_stiffness_n_per_m": "LATERAL_STIFFNESS (plate)",
        "cornering_stiffness_n_per_rad": "Kya (the tread across, --fit-cornering)",
    }
    planned = rig.planned_targets(tir, cornering=cornering, bending=bending)
    planned = [names[t] for t in planned]
    print(
        f"tyremjc: note: calibrate --rig: {', '.join(planned) or 'nothing to fit'} at "
        f"{options.load:g} N, {options.speed * 3.6:.4g} km/h (3-D belt): {work}, typically 3 "
        f"evaluations; --max-minutes {args.max_minutes:g}.",
        file=sys.stderr,
        flush=True,
    )

    def progress(line: str) -> None:
        print(line, file=sys.stderr, flush=True)

    return rig.calibrate_rig(
        quick,
        tir,
        duration=args.duration,
        window=args.window,
        roll_duration=args.roll_duration,
        workers=args.workers,
        cornering=cornering,
        bending=bending,
        progress=progress,
    )
