"""The quick calibration to a .tir file: closed forms, bounds, refusals, missing sections."""

from __future__ import annotations

import dataclasses
import math

import pytest

from tests.theory.test_tir import MF52
from tests.theory.test_tir import MF61
from tests.theory.test_tir import SYNTHETIC_62
from tyremjc.sim.tir_calibration import RIG_TARGETS
from tyremjc.sim.tir_calibration import calibrate_from_tir
from tyremjc.sim.tir_calibration import model_values
from tyremjc.sim.tyre_file import load_tyre_file
from tyremjc.sim.tyre_file import save_tyre_file
from tyremjc.theory.tir import parse_tir
from tyremjc.theory.tir import read_tir


@pytest.fixture(scope="module")
def synthetic():
    return calibrate_from_tir(parse_tir(SYNTHETIC_62))


def test_set_targets_and_the_closed_form_modes(synthetic):
    p = synthetic.tyre.params
    # By hand from the file: R = 313.5 - 10 mm, b = 152 / 205 x 205 mm, P = 2.2 bar.
    assert p.radius == pytest.approx(0.3035, abs=1e-15)
    assert p.width == pytest.approx(0.152, abs=1e-15)
    assert p.pressure == pytest.approx(220e3, rel=1e-15)
    mu = 7.698 / (2 * math.pi * 0.3035)  # BELT_MASS over the circumference [kg/m]
    assert p.mass_per_length == pytest.approx(mu, rel=1e-14)
    # The rim-fixed n = 0 rotation is sqrt(k_theta / mu) (eq. 7) and the n = 0 lateral
    # translation sqrt(k_w / mu): measured 0 and 9e-16 from these closed forms.
    assert p.tangential_stiffness == pytest.approx(mu * (2 * math.pi * 67.73) ** 2, rel=1e-12)
    oop = p.out_of_plane
    assert oop.lateral_sidewall_stiffness == pytest.approx(
        mu * (2 * math.pi * 41.47) ** 2, rel=1e-12
    )
    # n = 1: the rigid tilt is a trial shape of the flexible ring, so (Rayleigh) the ring's
    # n = 1 lies below the rigid ring's at the same k_phi: fitting 53.46 Hz needs a k_phi
    # above the rigid ring's (2 pi f)^2 (mu R^2 + i_t) - k_w R^2. Measured: +6.54 %.
    rigid = (2 * math.pi * 53.46) ** 2 * (mu * p.radius**2 + oop.twist_inertia)
    rigid -= oop.lateral_sidewall_stiffness * p.radius**2
    assert 1.05 < oop.twist_sidewall_stiffness / rigid < 1.08


def test_residuals_and_the_bound(synthetic):
    by_name = {t.name: t for t in synthetic.targets}
    for name in ("freq_windup_hz", "freq_lat_hz", "freq_yaw_hz", "belt_mass_kg"):
        assert abs(by_name[name].residual) < 1e-12 and not by_name[name].on_bound, name
    # 209.65 kN/m at 220 kPa is below the softest string sidewall (the semicircle): ls sits
    # on its bound pi L0 / 2 and the residual is reported (+0.61 %), not hidden.
    vertical = by_name["vertical_stiffness_n_per_m"]
    assert vertical.on_bound and 0 < vertical.residual < 0.03
    assert "the softest string sidewall" in vertical.bound_reason
    assert all(t.bound_reason == "" for t in synthetic.targets if not t.on_bound)
    distance = synthetic.tyre.sidewall_geometry().deflated_distance
    assert synthetic.tyre.sidewall.string_length == pytest.approx(math.pi * distance / 2, rel=2e-6)
    # There k_r is near the semicircle's n_s P pi / 4 (sidewall.py): measured +1.38 % (the
    # equilibrium L lies a little above L0).
    k_r = synthetic.tyre.model_params().radial_stiffness
    assert k_r / (2 * 220e3 * math.pi / 4) == pytest.approx(1.0138, abs=0.002)
    assert synthetic.to_dict()["on_bound"] == ["sidewall.string_length"]
    assert {r.name for r in synthetic.refused} == set(RIG_TARGETS)


def test_public_mf61_file_fits_its_vertical_stiffness_and_names_what_is_missing(tmp_path):
    result = calibrate_from_tir(read_tir(MF61))
    by_name = {t.name: t for t in result.targets}
    vertical = by_name["vertical_stiffness_n_per_m"]
    assert vertical.tir == 209651.0 and not vertical.on_bound
    assert abs(vertical.residual) < 1e-9
    # Written and read back, the tyre file gives the same model value.
    save_tyre_file(result.tyre, tmp_path / "t.toml")
    again = model_values(load_tyre_file(tmp_path / "t.toml"))
    assert again["vertical_stiffness_n_per_m"] == pytest.approx(209651.0, rel=1e-9)
    missing = {r.name: r.reason for r in result.refused if r.tir is None}
    assert "[STRUCTURAL] FREQ_LAT" in missing["freq_lat_hz"]
    # The string length moves with the target: a stiffer tyre needs a shorter string.
    stiffer = calibrate_from_tir(parse_tir(MF61.read_text().replace("209651", "260000")))
    assert stiffer.tyre.sidewall.string_length < result.tyre.sidewall.string_length


def test_file_without_pressure_is_a_one_line_error():
    with pytest.raises(ValueError) as e:
        calibrate_from_tir(read_tir(MF52))
    assert "NOMPRES" in str(e.value) and "\n" not in str(e.value)


def test_a_freq_yaw_out_of_reach_leaves_the_twist_saturated_not_locked():
    """FREQ_YAW above what the default belt reaches even with the twist locked: the quick
    calibration reports it on its bound with its residual, and leaves k_phi where the n = 1
    mode is 1e-3 below the locked twist's rather than at 1e8 N m/rad per m (which would only
    shorten every simulation's step)."""
    from tyremjc.sim.tir_calibration import OUT_OF_PLANE_BOUNDS
    from tyremjc.sim.tir_calibration import TWIST_SATURATION

    high = OUT_OF_PLANE_BOUNDS["twist_sidewall_stiffness"][1]
    base = calibrate_from_tir(parse_tir(SYNTHETIC_62)).tyre
    locked = model_values(
        dataclasses.replace(base, params=base.params.replace(twist_sidewall_stiffness=high))
    )["freq_yaw_hz"]
    goal = 1.2 * locked  # out of reach
    text = SYNTHETIC_62.replace("FREQ_YAW = 53.46", f"FREQ_YAW = {goal!r}")
    result = calibrate_from_tir(parse_tir(text))
    yaw = next(t for t in result.targets if t.name == "freq_yaw_hz")
    assert yaw.on_bound and yaw.residual == pytest.approx(
        (1 - TWIST_SATURATION) / 1.2 - 1, rel=1e-9
    )
    assert yaw.value < 0.5 * high  # measured 2.94e7: the default belt needs a stiff twist
    assert f"n = 1 mode is {locked:.4g} Hz" in yaw.bound_reason
    assert "out_of_plane.twist_sidewall_stiffness" in result.to_dict()["on_bound"]
