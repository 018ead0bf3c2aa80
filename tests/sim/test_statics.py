"""Tests of static loading (tyremjc/statics.py): the point-load check and load-deflection."""

from __future__ import annotations

import numpy as np
import pytest

from tyremjc.errors import EquilibriumNotReachedError
from tyremjc.params import TyreParams
from tyremjc.sim import statics
from tyremjc.theory import elements
from tyremjc.theory import ring as reference

# Plain beam belt vs. the ring without pretension, m = 128: the README's -1.0e-4 (bold in
# its point-load table; docs/drop.md). Measured -1.0371425e-4 (the discrete belt is
# stiffer), the same at every node (shape error 1.0371425e-4). Against the ring: tolerance
# 3.1e-4, 3x. Pinned: tolerance 1.6e-11, 3x the measured difference between MuJoCo's
# solve and the finite-element twin's (5.5e-12 of the displacement).
_BEAM_RTOL_M128 = 3.1e-4
_BEAM_ERROR_M128 = -1.0371424992e-4
_BEAM_PIN_ATOL = 1.6e-11
# MuJoCo's stiffness (mjd_inverseFD on the linear tendons) vs. the finite-element twin.
_TWIN_RTOL = 1e-8
# Damped settling vs. the linear solve, relative to the displacement under the load.
_SETTLE_RTOL = 1e-6


@pytest.fixture(scope="module")
def params() -> TyreParams:
    return TyreParams()


def test_beam_point_load_matches_ring_green_function(params):
    r = statics.point_load_check(params, "beam", 128)
    assert r.reference_pressure == 0.0
    assert abs(r.relative_error) < _BEAM_RTOL_M128
    assert r.shape_error < _BEAM_RTOL_M128
    assert r.relative_error == pytest.approx(_BEAM_ERROR_M128, rel=0, abs=_BEAM_PIN_ATOL)
    assert r.shape_error == pytest.approx(-_BEAM_ERROR_M128, rel=0, abs=_BEAM_PIN_ATOL)
    assert f"{r.relative_error:.1e}" == "-1.0e-04"  # the README's figure
    # Independent of the check's own bookkeeping: the ring's Green's function directly.
    expected = 1000.0 * reference.static_radial_compliance(params.replace(pressure=0), 0.0)
    assert r.u_linear[0] == pytest.approx(float(expected), rel=_BEAM_RTOL_M128)
    np.testing.assert_allclose(r.u_linear, r.u_fe, rtol=_TWIN_RTOL, atol=1e-12)


def test_beam_point_load_converges(params):
    errors = [abs(statics.point_load_check(params, "beam", m).relative_error) for m in (32, 64)]
    errors.append(abs(statics.point_load_check(params, "beam", 128).relative_error))
    errors.append(abs(statics.point_load_check(params, "beam", 256).relative_error))
    # The README's point-load table, plain beam column, to its digits.
    assert [f"{e:.1e}" for e in errors] == ["1.8e-02", "1.0e-03", "1.0e-04", "1.8e-05"]
    rates = np.log2(np.array(errors[:-1]) / np.array(errors[1:]))
    # Measured rates 4.1, 3.3, 2.6: an m^-4 term (straight elements on a thin curved belt)
    # dominates at small m and gives way to an m^-2 term (lumped springs, chord geometry).
    assert np.all(rates > 2.3), rates
    assert rates[0] > 3.5, rates


def test_beamstring_differs_from_pretensioned_ring_by_a_few_percent(params):
    r = statics.point_load_check(params, "beamstring", 128)
    assert r.reference_pressure == params.pressure
    # Measured -3.5915410e-2 at m = 128 (README: -3.6e-2), tending to -3.97 %: the string
    # carries the pretension differently from eq. 3 (module docstring of tyremjc.statics).
    # Pinned: tolerance 6e-12, 3x the measured MuJoCo-vs-twin difference (1.8e-12).
    assert r.relative_error == pytest.approx(-3.5915410481e-2, rel=0, abs=6e-12)
    assert f"{r.relative_error:.1e}" == "-3.6e-02"
    # The rest of the README's beam+string column (m = 32, 64; 256 below).
    coarse = [statics.point_load_check(params, "beamstring", m).relative_error for m in (32, 64)]
    assert [f"{e:.1e}" for e in coarse] == ["-2.2e-02", "-2.7e-02"]


def test_beamstring_converges_to_the_string_ring(params):
    errs = []
    for m in (128, 256):
        r = statics.point_load_check(params, "beamstring", m)
        assert f"{r.relative_error:.1e}" == {128: "-3.6e-02", 256: "-3.9e-02"}[m]  # README
        g = 1000.0 * statics.string_ring_compliance(params, r.theta)
        errs.append(abs(r.u_linear[0] / g[0] - 1.0))
    # Second order: measured 4.18e-3 then 1.10e-3 (rate 1.92).
    assert errs[1] < 2e-3
    assert 1.7 < np.log2(errs[0] / errs[1]) < 2.2


def test_string_ring_equals_ring_without_pressure(params):
    theta = np.linspace(-np.pi, np.pi, 17)
    p0 = params.replace(pressure=0.0)
    np.testing.assert_allclose(
        statics.string_ring_compliance(p0, theta),
        reference.static_radial_compliance(p0, theta),
        rtol=1e-13,
        atol=1e-20,
    )


def test_settling_simulation_agrees_with_linear_solve(params):
    r = statics.point_load_check(params, "beamstring", 32, settle=True)
    assert r.settled_error is not None and r.settled_error < _SETTLE_RTOL
    assert 0 < r.settle_time < 0.3


def test_point_load_error_paths(params):
    with pytest.raises(ValueError, match=r"belt must be 'beam' or 'beamstring'"):
        statics.point_load_check(params, "truss", 16)
    with pytest.raises(ValueError, match=r"node must be in \[0, 16\)"):
        statics.point_load_check(params, "beam", 16, node=16)
    with pytest.raises(ValueError, match=r"force must be finite and nonzero"):
        statics.point_load_check(params, "beam", 16, force=0.0)
    with pytest.raises(EquilibriumNotReachedError, match=r"raise settle_time"):
        statics.point_load_check(params, "beam", 16, settle=True, settle_time=1e-3)


@pytest.fixture(scope="module")
def curve(params) -> statics.LoadDeflection:
    return statics.load_deflection(
        params,
        [500.0, 1000.0, 2000.0],
        statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=16)),
    )


def test_load_deflection_equilibrium(curve, params):
    belt_weight = 16 * elements.lumped_node_mass(params, "beamstring", 16)[0] * 9.81
    # Vertical equilibrium: the floor carries load + belt weight. At the rest tolerance
    # (1e-4 m/s) the rim damper (6000 N s/m) can still hold up to 0.6 N.
    np.testing.assert_allclose(curve.ground_force, curve.load + belt_weight, atol=0.6)
    np.testing.assert_allclose(curve.footprint.sum(axis=1), curve.ground_force, rtol=1e-12)
    assert np.all(np.diff(curve.deflection) > 0)
    assert np.all(curve.penetration < 1e-3)


def test_vertical_stiffness_near_point_load_stiffness(curve, params):
    # m = 16: the patch is the bottom capsule (plus its neighbours' inner ends), close to a
    # point load on the bottom node; the neighbours share the load (stiffer) and the contact
    # adds its penetration (softer). Measured: 448 kN/m vs 425 kN/m (+5.4 %).
    point = statics.point_load_check(params, "beamstring", 16, node=12)
    k_point = 1000.0 / point.u_linear[12]  # linear: the same for an inward force
    assert curve.stiffness == pytest.approx(k_point, rel=0.15)
    assert curve.deflection_at(1500.0) == pytest.approx(
        0.5 * (curve.deflection[1] + curve.deflection[2])
    )
    with pytest.raises(ValueError, match=r"outside the curve's range"):
        curve.deflection_at(100.0)


def test_patch_vs_point(params):
    r = statics.patch_vs_point(
        params, 2000.0, statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=16))
    )
    # Gravity is off: the floor carries exactly the load (0.6 N rest tolerance).
    assert r.footprint.sum() == pytest.approx(2000.0, abs=0.6)
    b = r.bottom
    assert abs(r.theta[b]) < 1e-12
    # The patch spreads the load: less inward displacement under the centre than the
    # point load (measured 4.47 vs 4.70 mm), the same far away (Saint-Venant; measured
    # within 5e-4 of the peak).
    assert -r.u_contact[b] < -r.u_point[b]
    far = np.abs(r.theta) > np.pi / 2
    assert np.max(np.abs(r.u_contact[far] - r.u_point[far])) < 1e-2 * abs(r.u_point[b])
    # Geometry: rim deflection = inward belt displacement at the bottom + its penetration
    # (the bottom capsule is horizontal by symmetry and carries the deepest contact).
    assert r.deflection == pytest.approx(-r.u_contact[b] + r.penetration, abs=1e-9)


@pytest.mark.parametrize(
    ("loads", "pattern"),
    [
        ([1000.0, 500.0], r"loads must be strictly ascending"),
        ([0.0, 500.0], r"loads must be positive and finite"),
        ([], r"loads must be a non-empty 1-D sequence"),
    ],
)
def test_bad_loads(params, loads, pattern):
    with pytest.raises(ValueError, match=pattern):
        statics.load_deflection(
            params, loads, statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=16))
        )


@pytest.mark.parametrize(
    ("changes", "pattern"),
    [
        ({"rim_damping": -1.0}, r"rim_damping must be in \[0, inf\)"),
        ({"max_time": 0.0}, r"max_time must be in \(0, inf\)"),
        ({"tyre": "m=16"}, r"tyre must be a TyreModelConfig"),
    ],
)
def test_bad_static_options(changes, pattern):
    with pytest.raises((TypeError, ValueError), match=pattern):
        statics.StaticOptions(**changes)


def test_unsettled_load_step_raises(params):
    with pytest.raises(EquilibriumNotReachedError, match=r"did not settle .* raise max_time"):
        statics.load_deflection(
            params,
            [1000.0],
            statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=16), max_time=0.005),
        )


@pytest.mark.slow
def test_static_loading_script(tmp_path, capsys):
    import importlib.util
    import json
    import pathlib
    import sys

    path = pathlib.Path(__file__).resolve().parents[2] / "scripts" / "static_loading.py"
    spec = importlib.util.spec_from_file_location("_script_static_loading", path)
    script = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = script
    spec.loader.exec_module(script)
    argv = ["--ms", "16", "--loads", "500", "1500", "500", "--point-ms", "32", "64"]
    argv += ["--shape-m", "32", "--patch-m", "16", "--out", str(tmp_path)]
    assert script.main(argv) == 0
    for name in ("load_deflection", "point_load_check", "patch_vs_point"):
        png = (tmp_path / f"static_{name}.png").read_bytes()
        assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20_000
    doc = json.loads((tmp_path / "static_loading.json").read_text())
    rows = {(r["curve"], r["m"]): r["error"] for r in doc["point_load"]}
    # Pinned: the beam's discretisation error at m = 64 (docs/drop.md table).
    assert rows["beam vs ring (P0 = 0)", 64] == pytest.approx(-1.037e-3, rel=1e-3)
    assert doc["load_deflection"]["16"]["stiffness_n_per_m"] == pytest.approx(4.48e5, rel=0.02)
