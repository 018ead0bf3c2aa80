"""Dynamic inflation with the string sidewall, against an independent static balance."""

from __future__ import annotations

import json

import mujoco
import numpy as np
import pytest
import scipy.optimize

from tyremjc import cli
from tyremjc.analysis import modal
from tyremjc.errors import EquilibriumNotReachedError
from tyremjc.params import TyreParams
from tyremjc.sim import inflation
from tyremjc.theory import fe
from tyremjc.theory import sidewall
from tyremjc.theory.sidewall import SidewallGeometry

M = 32
OPTIONS = inflation.InflationOptions(m=M)
PRESSURES = 220e3 * np.array([0.75, 0.875, 1.0, 1.125, 1.25])


@pytest.fixture(scope="module")
def sweep():
    return inflation.pressure_sweep(TyreParams(), PRESSURES, OPTIONS)


def _static_balance(params: TyreParams, pressure: float) -> float:
    """u with P b ds = n_s F(L0 + u) ds + k_hoop u, k_hoop from the assembled FE stiffness."""
    geometry = OPTIONS.geometry
    tyre = params.replace(pressure=pressure, radial_stiffness=0.0)
    k, _ = fe.assemble(tyre, "beamstring", M, mass="lumped")
    uniform = np.zeros(3 * M)
    uniform[0::3] = 1.0
    k_hoop = (k @ uniform)[0]  # force on node 0 per unit uniform radial displacement
    ds = geometry.node_length(M)

    def net(u: float) -> float:
        f_side = sidewall.node_force(geometry, geometry.deflated_distance + u, pressure, M)
        return pressure * params.width * ds - float(f_side) - k_hoop * u

    return scipy.optimize.brentq(net, -0.005, 0.005, xtol=1e-15)


def test_equilibrium_matches_static_balance(sweep):
    params = TyreParams()
    for result in sweep:
        u = _static_balance(params, result.pressure_pa)
        # residual_tol 1e-6 of P b ds against a stiffness k_hoop + k_side: ~1e-9 m.
        np.testing.assert_allclose(result.radial_deflection_m, u, rtol=1e-4, atol=1e-9)
        assert result.residual < OPTIONS.residual_tol


def test_stiffness_exact_and_fit(sweep):
    geometry = OPTIONS.geometry
    for result in sweep:
        exact = sidewall.sidewall_stiffness(
            geometry, result.equilibrium_distance_m, result.pressure_pa
        )
        np.testing.assert_allclose(result.radial_stiffness, exact, rtol=1e-12)
        # A degree-4 fit over -10..+5 mm: slope within 0.2 % (measured 8e-4).
        np.testing.assert_allclose(result.radial_stiffness_fit, exact, rtol=2e-3)
        force = sidewall.sidewall_force(geometry, result.equilibrium_distance_m, result.pressure_pa)
        np.testing.assert_allclose(result.sidewall_force_per_length, force, rtol=1e-12)


def test_papers_findings(sweep):
    """k_r rises monotonically, nearly in proportion to P; L hardly changes."""
    kr = np.array([r.radial_stiffness for r in sweep])
    distance = np.array([r.equilibrium_distance_m for r in sweep])
    assert np.all(np.diff(kr) > 0)
    per_pa = kr / PRESSURES
    assert per_pa.max() / per_pa.min() - 1 < 0.05  # measured 2.4 %
    assert np.ptp(distance) < 1e-4  # measured 0.085 mm over 165..275 kPa
    # Two sidewalls at 220 kPa: 0.93 x Table 1 (the paper: "agree closely").
    assert 0.85 < sweep[2].radial_stiffness / 1.929e6 < 1.0


def test_inflated_model_is_at_rest_with_the_exact_stiffness(sweep):
    params = TyreParams()
    result = sweep[2]
    model, config, qpos = inflation.inflated_model(params, result, OPTIONS)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("inflated").id)
    np.testing.assert_array_equal(data.qpos, qpos)
    mujoco.mj_forward(model, data)
    ds = OPTIONS.geometry.node_length(M)
    load = result.pressure_pa * params.width * ds
    assert np.abs(data.qfrc_passive).max() < 1e-5 * load
    # Linearised there, it is the linear tyre with k_r = the exact inflated stiffness.
    lin = modal.modal_analysis(
        model, params.replace(pressure=result.pressure_pa), config, qpos=qpos, method="transition"
    )
    k, mass = fe.assemble(
        params.replace(pressure=result.pressure_pa, radial_stiffness=result.radial_stiffness),
        "beamstring",
        M,
        mass="lumped",
    )
    import scipy.linalg

    w = np.sqrt(scipy.linalg.eigh(k, mass, eigvals_only=True))
    np.testing.assert_allclose(lin.omega, w, rtol=1e-6)


def test_errors():
    params = TyreParams()
    with pytest.raises(ValueError, match="pressure must be in"):
        inflation.inflate(params, -1.0, OPTIONS)
    with pytest.raises(ValueError, match="params.radius"):
        inflation.inflate(params.replace(radius=0.31), 220e3, OPTIONS)
    with pytest.raises(EquilibriumNotReachedError, match="did not reach equilibrium"):
        inflation.inflate(params, 220e3, inflation.InflationOptions(m=M, max_time=2e-4))
    with pytest.raises(ValueError, match="deflated_distance"):
        SidewallGeometry(deflated_distance=0.13)
    with pytest.raises(ValueError, match="damping_ratio"):
        inflation.InflationOptions(damping_ratio=0.0)


def test_cli_json(capsys):
    assert cli.main(["inflate", "--pressure-kpa", "200", "-m", "16", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in (
        "pressure_pa",
        "equilibrium_distance_m",
        "radial_deflection_m",
        "sidewall_force_per_length",
        "radial_stiffness",
        "settle_time_s",
    ):
        assert key in out
    assert out["pressure_pa"] == 200e3
    assert cli.main(["inflate", "--pressure-kpa", "0"]) == 2
    assert "--pressure-kpa" in capsys.readouterr().err
