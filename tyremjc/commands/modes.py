"""``tyremjc modes``: identified modes of a discretised belt, as a table or JSON.

Each mode gets its frequency, modal number n, modal group, radial fraction and the
frequency of the analytical ring mode of the same n and group (:mod:`tyremjc.modeid`).

The ``--method`` computing the modes is looked up in a registry: ``fe`` (the finite-element
belt of :mod:`tyremjc.fe`) is built in; the MuJoCo modal analyses (``transition``,
``inverse``) plug in with :func:`register_method`, e.g. from their own module::

    from tyremjc.commands import modes

    def _run_transition(args, params, belt, m):
        table = ...  # a tyremjc.modeid.ModeTable
        return modes.MethodResult(table=table, info={"eps": args.eps})

    modes.register_method("transition", _run_transition, help="MuJoCo mjd_transitionFD")

and add the module to :data:`AUTOLOAD_MODULES` so that it is imported (lazily, only when
that method is asked for).
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib
from collections.abc import Callable
from collections.abc import Mapping
from typing import Any

from tyremjc import elements
from tyremjc import fe
from tyremjc import modeid
from tyremjc.commands import add_params_argument
from tyremjc.commands import params_from_args
from tyremjc.commands import print_json
from tyremjc.elements import Belt
from tyremjc.params import TyreParams

__all__ = [
    "AUTOLOAD_MODULES",
    "MethodResult",
    "PLANNED_METHODS",
    "add_parser",
    "available_methods",
    "register_method",
    "run",
]


@dataclasses.dataclass(frozen=True)
class MethodResult:
    """What a mode-computing method hands back to the command.

    Attributes:
        table: The identified modes, ascending in frequency.
        info: Extra top-level JSON keys describing the computation (e.g. ``mass``,
            ``solver``); must not use the keys ``modes``, ``belt``, ``m``, ``method``,
            ``params``.
    """

    table: modeid.ModeTable
    info: Mapping[str, Any] = dataclasses.field(default_factory=dict)


MethodFunc = Callable[[argparse.Namespace, TyreParams, Belt, int], MethodResult]

_RESERVED_KEYS = frozenset({"modes", "belt", "m", "method", "params"})
_METHODS: dict[str, tuple[MethodFunc, str]] = {}

# Methods announced but not built yet: a clear error instead of "unknown".
PLANNED_METHODS: dict[str, str] = {}
# Modules that register methods; imported on first need, so that `fe` never pays for
# importing mujoco. Example entry: {"transition": "tyremjc.modal"}.
AUTOLOAD_MODULES: dict[str, str] = {
    "transition": "tyremjc.commands._mujoco_modes",
    "inverse": "tyremjc.commands._mujoco_modes",
}


def register_method(name: str, func: MethodFunc, *, help: str) -> None:  # noqa: A002
    """Makes ``--method NAME`` available.

    Args:
        name: The method name on the command line.
        func: ``func(args, params, belt, m) -> MethodResult``; ``belt`` and ``m`` are
            already validated, ``args`` holds every option of the command.
        help: One line for ``tyremjc modes --help``.

    Raises:
        ValueError: If the name is already registered.
    """
    if name in _METHODS:
        raise ValueError(f"method {name!r} is already registered.")
    _METHODS[name] = (func, help)


def available_methods() -> list[str]:
    """Names of the registered methods."""
    return sorted(_METHODS)


def _lookup(name: str) -> MethodFunc:
    if name not in _METHODS and name in AUTOLOAD_MODULES:
        importlib.import_module(AUTOLOAD_MODULES[name])
    if name in _METHODS:
        return _METHODS[name][0]
    if name in PLANNED_METHODS:
        raise ValueError(
            f"method {name!r} ({PLANNED_METHODS[name]}) is not available yet; "
            f"available methods: {available_methods()}."
        )
    raise ValueError(f"method must be one of {available_methods()}, got {name!r}.")


def _run_fe(args: argparse.Namespace, params: TyreParams, belt: Belt, m: int) -> MethodResult:
    if args.formulation != "exact":
        raise ValueError(
            f"--formulation {args.formulation} is a MuJoCo model option: use --method "
            "transition (the finite-element belt of --method fe is the exact one)."
        )
    result = fe.solve_modes(
        params,
        belt,
        m,
        mass=args.mass,
        solver=args.solver,
        n_modes=args.n_modes,
        grouping=args.grouping,
    )
    return MethodResult(
        table=result.table, info={"mass": result.mass.value, "solver": result.solver.value}
    )


register_method("fe", _run_fe, help="finite-element belt (tyremjc.fe), paper section 4")


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "modes",
        help="modes of a discretised belt: frequency, modal number n, group, ring pairing",
        description="Natural frequencies of a discretised belt with their modal number n "
        "(circumferential DFT), modal group and the analytical ring mode of the same n and "
        "group (eq. 3).",
    )
    add_params_argument(p)
    # Validated in run() rather than with argparse choices: a bad value then gives one
    # line `tyremjc modes: error: ...` and exit status 2.
    p.add_argument(
        "--belt",
        default="beamstring",
        metavar="{truss,beam,beamstring}",
        help="belt discretisation (default beamstring)",
    )
    p.add_argument(
        "-m",
        dest="m",
        type=int,
        default=64,
        help="number of belt elements, even, >= 8 (default 64)",
    )
    known = sorted(set(_METHODS) | set(AUTOLOAD_MODULES))
    planned = [name for name in PLANNED_METHODS if name not in known]
    p.add_argument(
        "--method",
        default="fe",
        help=f"how the modes are computed: {', '.join(known)} (default fe)"
        + (f"; planned: {', '.join(planned)}" if planned else ""),
    )
    p.add_argument(
        "--mass",
        default="consistent",
        metavar="{consistent,lumped}",
        help="fe: mass model, the paper's consistent or the MuJoCo model's lumped "
        "(default consistent)",
    )
    p.add_argument(
        "--solver",
        default="dense",
        metavar="{dense,sparse,banded,bloch}",
        help="fe: eigen-solver (default dense; banded needs --mass lumped, sparse needs "
        "--n-modes); transition: auto, eig (full A) or reduced (velocity rows of A)",
    )
    p.add_argument(
        "--n-modes",
        type=int,
        default=None,
        help="only the lowest N modes (default all a*m)",
    )
    p.add_argument(
        "--grouping",
        default="branch",
        metavar="{branch,rank}",
        help="modal groups of beams: follow the falling rotation branch (default) or pure "
        "frequency rank within each n",
    )
    p.add_argument(
        "--formulation",
        default="exact",
        help="transition, inverse: belt formulation of the generated model (tyremjc."
        "formulations, e.g. sms or fast; default exact); the inverse method refuses those "
        "with constraints",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(run=run)


def _fmt(value: float | None, spec: str, width: int) -> str:
    return f"{'-':>{width}}" if value is None else f"{value:>{width}{spec}}"


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    belt = Belt.parse(args.belt)
    m = elements.validate_m(args.m)
    modeid.Grouping.parse(args.grouping)
    func = _lookup(args.method)
    params = params_from_args(args)
    result = func(args, params, belt, m)
    table = result.table
    clash = _RESERVED_KEYS.intersection(result.info)
    if clash:
        raise ValueError(f"method {args.method!r} returned reserved info keys {sorted(clash)}.")
    records = table.to_records()
    if args.json:
        out: dict[str, Any] = {"belt": belt.value, "m": m, "method": args.method}
        out.update(result.info)
        out["grouping"] = table.grouping.value
        out["doubling_ok"] = table.doubling_ok
        out["params"] = params.to_dict()
        out["modes"] = records
        print_json(out)
        return 0
    details = " ".join(f"{k}={v}" for k, v in result.info.items())
    print(
        f"Belt modes: belt={belt.value} m={m} method={args.method} {details} "
        f"({len(records)} of {belt.dofs_per_node * m} modes)"
    )
    print(
        f"{'#':>5} {'freq [Hz]':>12} {'n':>4}  {'group':<10} {'radial':>7} {'ring [Hz]':>12} "
        f"{'ratio':>8}"
    )
    for i, rec in enumerate(records):
        ring = rec["ring_freq_hz"]
        ratio = None if ring is None else rec["freq_hz"] / ring
        print(
            f"{i + 1:>5} {rec['freq_hz']:>12.2f} {rec['n']:>4}  {rec['group']:<10} "
            f"{rec['radial_fraction']:>7.3f} {_fmt(ring, '.2f', 12)} {_fmt(ratio, '.4f', 8)}"
        )
    errors = table.doubling_errors()
    if errors:
        print(f"warning: mode doubling (eq. 8) violated: {'; '.join(errors)}")
    return 0
