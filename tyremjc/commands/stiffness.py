"""``tyremjc stiffness``: the tyre's static stiffness, point load or flat plate.

``--contact point`` (default): the unloaded tyre on a fixed rim, a small force (moment) at
the bottom node, solved with MuJoCo's own linearisation and checked against the
continuous ring of the same pretension. ``--contact plate``: pressed on a flat plate by
``--load-n`` (3000 N) through the brush tread, the spin held; ``vertical`` the slope of
the load against the deflection at the load (and MuJoCo's contact's beside it),
``longitudinal`` the plate moved along x. Definitions:
:mod:`tyremjc.sim.stiffness` and docs/three_d.md, "Static stiffness tests".

Every argument is checked before any model is built; a bad one is one line on stderr
(exit 2).
"""

from __future__ import annotations

import argparse
import math

from tyremjc.commands import PRETENSIONS
from tyremjc.commands import _guard
from tyremjc.commands import add_params_argument
from tyremjc.commands import choice
from tyremjc.commands import equilibrium_params_from_args
from tyremjc.commands import params_from_args
from tyremjc.commands import print_json
from tyremjc.commands import sidewall_from_args
from tyremjc.dofs import validate_dims
from tyremjc.params import TyreParams
from tyremjc.sim import stiffness
from tyremjc.sim.roll_options import MIN_M
from tyremjc.theory import elements

#: Default -m per contact: the point test's m = 128 (the issue's check), the plate's 64.
DEFAULT_M = {"point": 128, "plate": 64}
#: Largest -m per contact (the point test's dense K, the plate's simulated time).
MAX_M = {"point": 512, "plate": 128}
DEFAULT_LOAD_N = 3000.0
MAX_LOAD_N = 10000.0


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "stiffness",
        help="static stiffness: vertical, longitudinal, lateral, yaw; point load or plate",
        description="The tyre's static stiffness. --contact point: the unloaded tyre on a "
        "fixed rim under a small force at the bottom node (a couple of lateral forces on "
        "its two neighbours for yaw), from MuJoCo's linearisation, checked against the "
        "ring's Green's function. --contact plate: pressed on a flat plate by --load-n "
        "through the brush tread, then the plate moved along x (longitudinal) or the load "
        "changed by +-10 % (vertical). SI units: N/m, N m/rad for yaw.",
    )
    p.add_argument(
        "--direction",
        type=choice,
        required=True,
        choices=stiffness.DIRECTIONS,
        help="vertical, longitudinal, lateral (3-D) or yaw (3-D)",
    )
    p.add_argument(
        "--contact",
        type=choice,
        default="point",
        choices=stiffness.CONTACTS,
        help="point (unloaded, fixed rim; default) or plate (pressed by --load-n)",
    )
    p.add_argument(
        "--load-n",
        type=float,
        default=None,
        help=f"plate load [N] (default {DEFAULT_LOAD_N:g}; --contact plate only)",
    )
    p.add_argument("--dims", type=int, default=2, help="2 (in-plane belt, default) or 3")
    p.add_argument(
        "--pretension",
        type=choice,
        default="string",
        help="string (default), inflated or equilibrium (docs/inflated_state.md)",
    )
    add_params_argument(p)
    p.add_argument(
        "-m",
        dest="m",
        type=int,
        default=None,
        help="belt elements, even (default 128 for point, 64 for plate)",
    )
    p.add_argument("--json", action="store_true", help="print JSON")
    _guard.declare(p)  # writes no file, renders nothing
    p.set_defaults(run=run)


def _check(args: argparse.Namespace) -> tuple[int, float]:
    """Validates the arguments (before any work); returns (m, load)."""
    if isinstance(args.dims, bool) or args.dims not in (2, 3):
        raise ValueError(f"--dims must be 2 or 3, got {args.dims!r}.")
    dims = validate_dims(args.dims)
    stiffness.check_direction(args.direction, args.contact, dims)
    if args.pretension not in PRETENSIONS:
        raise ValueError(
            f"--pretension must be one of {list(PRETENSIONS)}, got {args.pretension!r}."
        )
    contact = args.contact
    m = DEFAULT_M[contact] if args.m is None else args.m
    elements.validate_m(m)
    low = MIN_M if contact == "plate" else 8
    if not low <= m <= MAX_M[contact]:
        raise ValueError(
            f"-m must be in [{low}, {MAX_M[contact]}] for --contact {contact}, got {m}."
        )
    if contact == "point":
        if args.load_n is not None:
            raise ValueError(
                "--load-n applies to --contact plate only: the point test is the unloaded "
                "tyre under a small force at the bottom node."
            )
        return m, 0.0
    load = DEFAULT_LOAD_N if args.load_n is None else args.load_n
    if not (math.isfinite(load) and 0 < load <= MAX_LOAD_N):
        raise ValueError(f"--load-n must be in (0, {MAX_LOAD_N:g}] N, got {load!r}.")
    return m, load


def _params(args: argparse.Namespace) -> TyreParams:
    params = params_from_args(args)
    if args.pretension == "equilibrium":
        params = equilibrium_params_from_args(args, params)
    return params


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    m, load = _check(args)
    params = _params(args)
    common = {"m": m, "dims": args.dims, "pretension": args.pretension}
    common["sidewall"] = sidewall_from_args(args)
    if args.contact == "point":
        result = stiffness.point_stiffness(params, args.direction, **common)
    else:
        from tyremjc.commands._rig import tread_from_args
        from tyremjc.sim.roll_options import ROLL_TYRE

        tread = tread_from_args(args, ROLL_TYRE.tread)
        result = stiffness.plate_stiffness(params, args.direction, load=load, tread=tread, **common)
    record = result.to_record()
    if args.json:
        print_json(record)
        return 0
    line = (
        f"{result.direction} {result.contact} stiffness {result.stiffness:.5g} {result.unit}"
        f" (m = {m}, {args.dims}-D, {result.pretension}, {result.formulation}"
    )
    line += f", load {load:g} N)" if args.contact == "plate" else ", unloaded)"
    print(line)
    if result.reference_stiffness is not None:
        print(
            f"reference {result.reference_stiffness:.5g} {result.unit} ({result.reference}): "
            f"{100 * result.relative_error:+.3f} %"
        )
    return 0
