"""``tyremjc modes --method transition|inverse``: modes of the generated MuJoCo tyre.

Imported by :mod:`tyremjc.commands.modes` only when one of these methods is asked for, so
that ``--method fe`` never imports mujoco.
"""

from __future__ import annotations

import argparse

from tyremjc import modal
from tyremjc.commands import modes
from tyremjc.elements import Belt
from tyremjc.model import TyreModelConfig
from tyremjc.model import build_model
from tyremjc.params import TyreParams

_TRANSITION_SOLVERS = ("auto", "eig", "reduced")


def _run(method: str):
    def run(args: argparse.Namespace, params: TyreParams, belt: Belt, m: int):
        solver = args.solver if args.solver in _TRANSITION_SOLVERS else "auto"
        config = TyreModelConfig(
            belt=belt, m=m, rim="fixed", scene=False, formulation=args.formulation
        )
        model = build_model(params, config)
        result = modal.modal_analysis(model, params, config, method=method, solver=solver)
        if args.n_modes is not None:
            raise ValueError("--n-modes is only supported with --method fe.")
        info = {
            "mass": "lumped",
            "timestep_s": float(model.opt.timestep),
            "formulation": config.formulation,
        }
        if method == "transition":
            info["solver"] = solver
        return modes.MethodResult(table=result.table, info=info)

    return run


modes.register_method(
    "transition",
    _run("transition"),
    help="generated MuJoCo tyre, mjd_transitionFD (centred differences)",
)
modes.register_method(
    "inverse",
    _run("inverse"),
    help="generated MuJoCo tyre, stiffness from mjd_inverseFD and mass from mj_fullM",
)
