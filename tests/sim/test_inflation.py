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
from tyremjc.theory.sidewall import SidewallGeometry

M = 32
OPTIONS = inflation.InflationOptions(m=M)
PRESSURES = 220e3 * np.array([0.75, 0.875, 1.0, 1.125, 1.25])


@pytest.fixture(scope="module")
def sweep():
    return inflation.pressure_sweep(TyreParams(), PRESSURES, OPTIONS)


# The string sidewall written out again from DESIGN.md (B5, B6), independently of
# tyremjc.theory.sidewall (a bracketing root finder on B5 as printed, not its Newton
# iterations on the sinc form), for the paper's 15 in case study with BOTH sidewalls.
_STRING_LENGTH = 0.122  # ls [m]
_DEFLATED_DISTANCE = 0.1095  # L0 [m]
_N_SIDEWALLS = 2  # "count the tyre's two sidewalls explicitly"


def _b5_angle(distance: float) -> float:
    """omega in (0, pi/2) with L (pi - 2 omega) = 2 ls cos(omega) (B5)."""

    def b5(w: float) -> float:
        return distance * (np.pi - 2.0 * w) - 2.0 * _STRING_LENGTH * np.cos(w)

    # b5 > 0 at omega = 0 (L > 2 ls / pi), < 0 just below the spurious root pi/2 (L < ls).
    return scipy.optimize.brentq(b5, 0.0, 0.5 * np.pi - 1e-9, xtol=1e-15, rtol=8.9e-16)


def _tyre_force(distance: float, pressure: float) -> float:
    """Inward radial force per circumferential length of both sidewalls (B6) [N/m]."""
    w = _b5_angle(distance)
    return _N_SIDEWALLS * pressure * _STRING_LENGTH * np.sin(w) / (np.pi - 2.0 * w)


def _tyre_stiffness(distance: float, pressure: float) -> float:
    """d(force)/dL by a five-point central difference of B6 [N/m^2].

    h = 20 um: truncation ~ (h / 12.5 mm)^4, measured 1.0e-11 relative against the
    implicit-differentiation formula of tyremjc.theory.sidewall.
    """
    h = 2e-5
    f = [_tyre_force(distance + j * h, pressure) for j in (-2, -1, 1, 2)]
    return (f[0] - 8.0 * f[1] + 8.0 * f[2] - f[3]) / (12.0 * h)


def _static_balance(params: TyreParams, pressure: float) -> float:
    """u with P b ds = 2 F(L0 + u) ds + k_hoop u, all written in this test.

    k_hoop is the closed form of the polygon's membrane under a uniform radial expansion
    u: each chord 2 R sin(pi/m) stretches by 2 u sin(pi/m), and the two chords at a node
    pull it back by 2 sin(pi/m) EA (2 u sin(pi/m)) / (2 R sin(pi/m)); the string and the
    bending elements see no deformation.
    """
    ds = 2.0 * np.pi * params.radius / M
    k_hoop = 2.0 * params.membrane_stiffness * np.sin(np.pi / M) / params.radius

    def net(u: float) -> float:
        return (
            pressure * params.width * ds
            - _tyre_force(_DEFLATED_DISTANCE + u, pressure) * ds
            - k_hoop * u
        )

    return scipy.optimize.brentq(net, -0.005, 0.005, xtol=1e-16)


def test_hoop_stiffness_closed_form_is_the_fe_one():
    # The closed form k_hoop of _static_balance against the assembled FE belt: measured
    # equal to the last digit (relative 0.0).
    params = TyreParams()
    k, _ = fe.assemble(params.replace(radial_stiffness=0.0), "beamstring", M, mass="lumped")
    uniform = np.zeros(3 * M)
    uniform[0::3] = 1.0
    expected = 2.0 * params.membrane_stiffness * np.sin(np.pi / M) / params.radius
    np.testing.assert_allclose((k @ uniform)[0], expected, rtol=1e-13)


def test_equilibrium_matches_static_balance(sweep):
    params = TyreParams()
    for result in sweep:
        u = _static_balance(params, result.pressure_pa)
        # The inflation stops at residual_tol 1e-6 of P b ds (residual measured ~4e-7):
        # measured deflection error -2.3e-7 .. -4.2e-7 relative (5e-11 m) over the five
        # pressures; tolerance 1.2e-6, 2.9x. One sidewall instead of two doubles u.
        np.testing.assert_allclose(result.radial_deflection_m, u, rtol=1.2e-6, atol=0.0)
        assert result.residual < OPTIONS.residual_tol


def test_stiffness_exact_and_fit(sweep):
    # Against the independent B5/B6 solve above (not tyremjc.theory.sidewall).
    for result in sweep:
        distance, pressure = result.equilibrium_distance_m, result.pressure_pa
        expected = _tyre_stiffness(distance, pressure)
        # The exact n_s dF/dL: measured 9.8e-12 .. 1.1e-11 (the difference formula's
        # truncation); tolerance 3e-11, 2.7x.
        np.testing.assert_allclose(result.radial_stiffness, expected, rtol=3e-11)
        # A degree-4 fit over -10..+5 mm: slope measured +5.7e-4 (165 kPa) .. +1.08e-3
        # (275 kPa) off; tolerance 2e-3, 1.9x.
        np.testing.assert_allclose(result.radial_stiffness_fit, expected, rtol=2e-3)
        # The force n_s F(L): measured within 2.0e-15 (round-off); tolerance 6e-15, 3x.
        np.testing.assert_allclose(
            result.sidewall_force_per_length, _tyre_force(distance, pressure), rtol=6e-15
        )


def test_papers_findings(sweep):
    """k_r rises monotonically, nearly in proportion to P; L hardly changes."""
    kr = np.array([r.radial_stiffness for r in sweep])
    distance = np.array([r.equilibrium_distance_m for r in sweep])
    assert np.all(np.diff(kr) > 0)
    per_pa = kr / PRESSURES
    assert per_pa.max() / per_pa.min() - 1 < 0.05  # measured 2.4 %
    assert np.ptp(distance) < 1e-4  # measured 0.085 mm over 165..275 kPa
    # Two sidewalls at 220 kPa: 0.933 x Table 1 (README, the paper: "agree closely");
    # measured 0.93255 at m = 32 (README's m = 64 table: 0.933). Pinned to its three
    # digits; one sidewall gives 0.466.
    assert sweep[2].radial_stiffness / 1.929e6 == pytest.approx(0.933, abs=5e-4)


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
