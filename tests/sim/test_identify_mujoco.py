"""The MuJoCo tyre as a fit's forward model (tyremjc.sim.identify): its modes against the
lumped FE twin, an unseen set recovered, the vertical stiffness against the load curve
and a fit to it, the error paths."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from tyremjc.params import TyreParams
from tyremjc.sim import statics
from tyremjc.sim.identify import MujocoModel
from tyremjc.sim.identify import vertical_stiffness
from tyremjc.theory import identify
from tyremjc.theory.targets import ModeTarget
from tyremjc.theory.targets import StaticTarget

FREE = ("elastic_modulus", "pressure", "radial_stiffness", "tangential_stiffness")
TRUTH = TyreParams().replace(
    elastic_modulus=12.5e9, pressure=180e3, radial_stiffness=1.6e6, tangential_stiffness=0.75e6
)
MODES = [ModeTarget(n=n, group="radial", freq_hz=1.0) for n in range(6)] + [
    ModeTarget(n=n, group="tangential", freq_hz=1.0) for n in range(3)
]
MODEL = MujocoModel(m=16)
# MuJoCo against its lumped FE twin: measured 1.8e-13 at m = 16; tolerance 3x.
_TWIN_RTOL = 5.4e-13
# Exact MuJoCo frequencies fitted back: measured 1.1e-12; tolerance 3x.
_EXACT_RTOL = 3.3e-12
# Secant (0.9 F, 1.1 F) against the tangent of the three-point load curve at F: measured
# 4e-6 (the curvature of the load-deflection curve); tolerance 3x.
_SECANT_RTOL = 1.2e-5


def _with(targets, values):
    out = []
    for t, v in zip(targets, values, strict=True):
        key = "freq_hz" if isinstance(t, ModeTarget) else "value"
        out.append(dataclasses.replace(t, **{key: float(v)}))
    return out


def test_modes_equal_the_lumped_fe_twin():
    twin = identify.FEModel(m=16, mass="lumped")
    np.testing.assert_allclose(
        MODEL.evaluate(TRUTH, MODES), twin.evaluate(TRUTH, MODES), rtol=_TWIN_RTOL
    )


def test_recovers_an_unseen_set():
    result = identify.fit(_with(MODES, MODEL.evaluate(TRUTH, MODES)), FREE, MODEL, starts=1)
    err = [getattr(result.params, f) / getattr(TRUTH, f) - 1 for f in FREE]
    assert result.converged
    np.testing.assert_allclose(err, 0, atol=_EXACT_RTOL)


def test_vertical_stiffness_is_the_load_curve_slope():
    options = MODEL.static_options
    k = vertical_stiffness(TRUTH, 3000.0, options)
    curve = statics.load_deflection(TRUTH, (2700.0, 3000.0, 3300.0), options)
    assert k == pytest.approx(curve.tangent_stiffness[1], rel=_SECANT_RTOL)


@pytest.mark.slow
def test_fit_to_a_vertical_stiffness():
    target = StaticTarget(quantity="vertical_stiffness", load_n=3000.0, value=1.0)
    measured = _with([target], MODEL.evaluate(TRUTH, [target]))
    start = TRUTH.replace(radial_stiffness=TyreParams().radial_stiffness)
    result = identify.fit(measured, ("radial_stiffness",), MODEL, start, starts=1, tol=1e-8)
    assert abs(result.params.radial_stiffness / TRUTH.radial_stiffness - 1) < 1e-6
    assert result.to_dict()["std_rel"] == {"radial_stiffness": None}  # N = k: no variance


@pytest.mark.parametrize(
    ("target", "match"),
    [
        (
            ModeTarget(n=2, group="radial", freq_hz=1, speed_kmh=10, direction="forward"),
            "fits the tyre at rest",
        ),
        (ModeTarget(n=9, group="radial", freq_hz=1), r"modal numbers 0\.\.8"),
        (ModeTarget(n=2, group="rotation", freq_hz=1), None),
    ],
)
def test_check(target, match):
    if match is None:
        MODEL.check([target])  # the beam+string belt has a rotation group
        with pytest.raises(ValueError, match="groups"):
            MujocoModel(belt="truss", m=16).check([target])
        return
    with pytest.raises(ValueError, match=match):
        MODEL.check([target])
    with pytest.raises(ValueError, match="method must be"):
        MujocoModel(method="rk4")
