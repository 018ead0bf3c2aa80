"""The ``tyremjc`` command line.

Each subcommand lives in its own module under :mod:`tyremjc.commands`, with
``add_parser(subparsers)`` and ``run(args) -> int``. Errors in user input are printed as one
line (``tyremjc: error: ...``) with exit status 2; no traceback reaches the user.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Sequence

from tyremjc.errors import EquilibriumNotReachedError
from tyremjc.errors import SimulationDivergedError

# Subcommand modules, in the order of `tyremjc --help`.
COMMANDS = (
    "ring",
    "modes",
    "frf",
    "generate",
    "inflate",
    "drop",
    "render_modes",
    "render",
    "demo",
)


def build_parser() -> argparse.ArgumentParser:
    """Returns the argument parser with every available subcommand."""
    from tyremjc import __version__

    parser = argparse.ArgumentParser(
        prog="tyremjc",
        description="Flexible in-plane tyre models in MuJoCo, checked against the analytical ring.",
    )
    parser.add_argument("--version", action="version", version=f"tyremjc {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name in COMMANDS:
        importlib.import_module(f"tyremjc.commands.{name}").add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Runs the command line; returns the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.run(args) or 0)
    except BrokenPipeError:
        # The reader went away (``tyremjc ring | head``): stop quietly, as Unix tools do.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    except (ValueError, TypeError, OSError) as e:
        print(f"tyremjc {args.command}: error: {e}", file=sys.stderr)
        return 2
    except MemoryError:
        print(
            f"tyremjc {args.command}: error: out of memory; use a smaller problem (-m, --n-max).",
            file=sys.stderr,
        )
        return 2
    except (SimulationDivergedError, EquilibriumNotReachedError) as e:
        print(f"tyremjc {args.command}: simulation failed: {e}", file=sys.stderr)
        return 3
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
