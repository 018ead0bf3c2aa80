"""``tyremjc ring``: the analytical ring's modes (eq. 3) as a table or JSON."""

from __future__ import annotations

import argparse

from tyremjc.commands import add_params_argument
from tyremjc.commands import params_from_args
from tyremjc.commands import print_json
from tyremjc.theory import ring as reference


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "ring",
        help="analytical ring on elastic foundation: frequencies and mode shapes",
        description="Frequencies and mode shape amplitudes of the analytical ring (eq. 3), "
        "both groups for n = 0..n_max.",
    )
    add_params_argument(p)
    p.add_argument("--n-max", type=int, default=10, help="highest modal number (default 10)")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    params = params_from_args(args)
    modes = reference.ring_modes(params, args.n_max)
    if args.json:
        print_json({"params": params.to_dict(), "modes": modes.to_records()})
        return 0
    print("Analytical ring on elastic foundation (eq. 3)")
    print(
        f"{'n':>4} {'radial [Hz]':>12} {'A':>8} {'B':>8}   {'tangential [Hz]':>15} {'A':>8} "
        f"{'B':>8}"
    )
    for i, n in enumerate(modes.n):
        f = modes.freq_hz[i]
        a = modes.radial_amplitude[i]
        b = modes.tangential_amplitude[i]
        print(
            f"{n:>4} {f[0]:>12.2f} {a[0]:>8.3f} {b[0]:>8.3f}   {f[1]:>15.2f} {a[1]:>8.3f} "
            f"{b[1]:>8.3f}"
        )
    return 0
