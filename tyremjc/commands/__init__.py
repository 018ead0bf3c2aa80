"""Subcommands of the ``tyremjc`` command line, one module each."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any

from tyremjc.params import TyreParams
from tyremjc.params import load_params


def add_params_argument(parser: argparse.ArgumentParser) -> None:
    """Adds ``--params FILE`` (JSON or TOML, SI units, missing keys take Table 1)."""
    parser.add_argument(
        "--params",
        metavar="FILE",
        default=None,
        help="tyre parameter file (.json or .toml, SI units); missing keys take Table 1",
    )


def params_from_args(args: argparse.Namespace) -> TyreParams:
    """Returns the parameters named by ``--params``, or Table 1."""
    return load_params(args.params) if args.params else TyreParams()


def add_belt_arguments(parser: argparse.ArgumentParser, *, belt: str = "beamstring", m: int = 64):
    """Adds ``--belt {truss,beam,beamstring}`` and ``-m M``."""
    parser.add_argument(
        "--belt",
        choices=("truss", "beam", "beamstring"),
        default=belt,
        help=f"belt discretisation (default {belt})",
    )
    parser.add_argument(
        "-m",
        dest="m",
        type=int,
        default=m,
        help=f"number of belt elements, even, >= 8 (default {m})",
    )


def print_json(obj: Any) -> None:
    """Writes obj as indented JSON to stdout."""
    json.dump(obj, sys.stdout, indent=2)
    sys.stdout.write("\n")
