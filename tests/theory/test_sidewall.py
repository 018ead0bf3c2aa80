"""Tests of the string sidewall (Appendix B2) against an independent 60-digit reference.

The reference solves sin(x) = (L/ls) x, x = pi/2 - omega, by bisection and Newton in
``decimal`` arithmetic (60 significant digits, Taylor series for sin and cos) for the
exact binary values of L and ls, so it shares no code or formulation with
tyremjc/sidewall.py (mpmath is not a dependency of the project).
"""

from __future__ import annotations

import dataclasses
import decimal
import importlib.util
import json
import math
import pathlib
from decimal import Decimal

import numpy as np
import pytest
from hypothesis import assume
from hypothesis import given
from hypothesis import settings
from hypothesis import strategies as st
from numpy.polynomial import Polynomial

from tyremjc.params import TyreParams
from tyremjc.theory import sidewall
from tyremjc.theory.sidewall import SidewallGeometry
from tyremjc.theory.sidewall import fit_force_polynomial
from tyremjc.theory.sidewall import node_force
from tyremjc.theory.sidewall import node_force_and_stiffness
from tyremjc.theory.sidewall import node_stiffness
from tyremjc.theory.sidewall import radial_stiffness
from tyremjc.theory.sidewall import sidewall_force
from tyremjc.theory.sidewall import sidewall_stiffness
from tyremjc.theory.sidewall import string_angle
from tyremjc.theory.sidewall import string_force
from tyremjc.theory.sidewall import string_force_and_stiffness
from tyremjc.theory.sidewall import string_radius
from tyremjc.theory.sidewall import string_stiffness

ROOT = pathlib.Path(__file__).resolve().parents[2]
LS = 0.122
P0 = 220e3

# --- 60-digit reference ---------------------------------------------------------------------

_CTX = decimal.Context(prec=60)


def _dec_pi() -> Decimal:
    with decimal.localcontext(_CTX):
        lasts, t, s, n, na, d, da = 0, Decimal(3), Decimal(3), 1, 0, 0, 24
        while s != lasts:
            lasts = s
            n, na = n + na, na + 8
            d, da = d + da, da + 32
            t = (t * n) / d
            s += t
        return +s


PI = _dec_pi()


def _dec_sin_cos(x: Decimal) -> tuple[Decimal, Decimal]:
    with decimal.localcontext(_CTX):
        s, term, i = Decimal(0), x, 1
        while term != 0 and abs(term) > Decimal(10) ** -70:
            s += term
            term = -term * x * x / ((i + 1) * (i + 2))
            i += 2
        c, term, i = Decimal(0), Decimal(1), 0
        while term != 0 and abs(term) > Decimal(10) ** -70:
            c += term
            term = -term * x * x / ((i + 1) * (i + 2))
            i += 2
        return +s, +c


def ref_half_angle(distance: float | Decimal, string_length: float) -> Decimal:
    """x = pi/2 - omega in (0, pi/2) with sin x = (L/ls) x, to about 50 digits."""
    with decimal.localcontext(_CTX):
        lam = Decimal(distance) / Decimal(string_length)
        a, b = Decimal(0), PI / 2  # sin x - lam x > 0 on (0, x*), < 0 on (x*, pi/2]
        while b - a > Decimal(10) ** -9 * b:
            m = (a + b) / 2
            if _dec_sin_cos(m)[0] - lam * m > 0:
                a = m
            else:
                b = m
        x = (a + b) / 2
        for _ in range(4):  # quadratic from 1e-9: 1e-18, 1e-36, 1e-72
            s, c = _dec_sin_cos(x)
            x = x - (s - lam * x) / (c - lam)
        return +x


def ref_angle(distance: float, string_length: float) -> Decimal:
    """omega = pi/2 - x (subtracted at 60 digits: omega may be ~1e-16)."""
    x = ref_half_angle(distance, string_length)
    with decimal.localcontext(_CTX):
        return PI / 2 - x


def ref_radius(distance: float, string_length: float) -> Decimal:
    """r = ls / (2 x)."""
    x = ref_half_angle(distance, string_length)
    with decimal.localcontext(_CTX):
        return Decimal(string_length) / (2 * x)


def ref_force(distance: float | Decimal, pressure: float, string_length: float) -> Decimal:
    """B6 in x: F = (P ls / 2) cos(x) / x."""
    x = ref_half_angle(distance, string_length)
    with decimal.localcontext(_CTX):
        return Decimal(pressure) * Decimal(string_length) / 2 * _dec_sin_cos(x)[1] / x


def ref_stiffness(distance: float, pressure: float, string_length: float) -> Decimal:
    """dF/dL by a 60-digit central difference of ref_force.

    Step h = 1e-30 L: the truncation error (h / distance to the nearest end)^2 and the
    rounding error 1e-60 / h are both negligible.
    """
    with decimal.localcontext(_CTX):
        d = Decimal(distance)
        h = d * Decimal(10) ** -30
        return (
            ref_force(d + h, pressure, string_length) - ref_force(d - h, pressure, string_length)
        ) / (2 * h)


def rel(value: float, reference: Decimal) -> float:
    with decimal.localcontext(_CTX):
        return float(abs(Decimal(float(value)) - reference) / abs(reference))


def is_valid(distance: float, string_length: float) -> bool:
    """Exact test of 2 ls/pi < L < ls for binary L and ls."""
    with decimal.localcontext(_CTX):
        return distance < string_length and PI * Decimal(distance) > 2 * Decimal(string_length)


# fl(2 ls/pi) lies above the exact end (so it is valid); the double below it does not.
SEMICIRCLE_BELOW = float(np.nextafter(2 * LS / math.pi, 0.0))


def near_end_distances(string_length: float, gaps: np.ndarray) -> np.ndarray:
    """Distances at relative gaps from the semicircle end and from the straight end."""
    lo = 2 * string_length / math.pi
    return np.concatenate([lo * (1 + gaps), string_length * (1 - gaps)])


# --- module hygiene -------------------------------------------------------------------------


# --- B5 solver ------------------------------------------------------------------------------

# Tolerances: the solver is good to a few ulp over most of the interval; at one ulp above
# the semicircle end (omega ~ 1e-19) it loses one more digit.
ANGLE_RTOL = 2e-14  # measured 1.1e-14 one ulp above the semicircle end (omega ~ 3e-19)


@settings(max_examples=40, deadline=None)
@given(
    string_length=st.floats(0.01, 1.0),
    t=st.floats(0.0, 1.0, exclude_min=True, exclude_max=True),
)
def test_angle_matches_reference_over_the_interval(string_length, t):
    lo = 2 * string_length / math.pi
    distance = lo + t * (string_length - lo)
    assume(is_valid(distance, string_length))
    w = string_angle(distance, string_length)
    assert rel(w, ref_angle(distance, string_length)) < ANGLE_RTOL
    # r = ls / (2x) checks pi - 2 omega, which the straight-string end needs.
    assert (
        rel(string_radius(distance, string_length), ref_radius(distance, string_length))
        < ANGLE_RTOL
    )


@settings(max_examples=40, deadline=None)
@given(
    log_gap=st.floats(-15.6, -0.5),
    straight_end=st.booleans(),
    string_length=st.sampled_from([LS, 0.05, 0.3]),
)
def test_angle_matches_reference_near_both_ends(log_gap, straight_end, string_length):
    gap = 10.0**log_gap
    lo = 2 * string_length / math.pi
    distance = string_length * (1 - gap) if straight_end else lo * (1 + gap)
    assume(is_valid(distance, string_length))
    assert (
        rel(string_angle(distance, string_length), ref_angle(distance, string_length)) < ANGLE_RTOL
    )
    assert (
        rel(string_radius(distance, string_length), ref_radius(distance, string_length))
        < ANGLE_RTOL
    )


@pytest.mark.parametrize("straight_end", [False, True])
@pytest.mark.parametrize("gap", [1e-12, "ulp"])
def test_angle_at_the_ends(straight_end, gap):
    lo = 2 * LS / math.pi
    if gap == "ulp":
        distance = float(np.nextafter(LS, 0.0)) if straight_end else float(np.nextafter(lo, 1.0))
        if not is_valid(distance, LS):
            distance = float(np.nextafter(distance, 1.0))
    else:
        distance = LS * (1 - gap) if straight_end else lo * (1 + gap)
    w = float(string_angle(distance, LS))
    assert abs(w - float(ref_angle(distance, LS))) < 1e-14  # the brief's absolute 1e-14 ...
    assert rel(w, ref_angle(distance, LS)) < ANGLE_RTOL  # ... and relative, at both ends
    assert rel(string_radius(distance, LS), ref_radius(distance, LS)) < ANGLE_RTOL
    assert rel(string_force(distance, P0, LS), ref_force(distance, P0, LS)) < 1e-14
    assert rel(string_stiffness(distance, P0, LS), ref_stiffness(distance, P0, LS)) < 1e-14
    if straight_end:
        assert w > 1.5 and float(string_force(distance, P0, LS)) > 1e6
    else:
        assert w < 1e-11 and float(string_force(distance, P0, LS)) < 1e-4


def test_angle_vectorised_any_shape():
    distances = np.linspace(0.079, 0.1215, 12).reshape(3, 4)
    w = string_angle(distances, LS)
    assert w.shape == (3, 4)
    for d, wi in zip(distances.ravel(), w.ravel(), strict=True):
        assert wi == string_angle(d, LS)
        assert rel(wi, ref_angle(float(d), LS)) < ANGLE_RTOL
    assert string_angle(0.1095, LS).shape == ()
    # Broadcasting against an array of string lengths.
    assert string_angle(0.1095, np.array([0.12, 0.122, 0.125])).shape == (3,)


def test_solution_satisfies_b5_as_printed():
    # Independent of the solver's reformulation: residual of L (pi - 2w) = 2 ls cos w.
    distances = np.linspace(0.078, 0.1219, 1001)
    w = string_angle(distances, LS)
    residual = distances * (np.pi - 2 * w) - 2 * LS * np.cos(w)
    assert np.max(np.abs(residual)) < 4 * np.finfo(float).eps * LS


def test_fixed_iteration_count_is_converged(monkeypatch):
    distances = np.concatenate(
        [np.linspace(0.0777, 0.12199, 20001), near_end_distances(LS, np.logspace(-15.5, -1, 200))]
    )
    w = string_angle(distances, LS)
    r = string_radius(distances, LS)
    monkeypatch.setattr(sidewall, "_N_NEWTON_STRAIGHT", 40)
    monkeypatch.setattr(sidewall, "_N_NEWTON_SEMICIRCLE", 40)
    # Newton at rounding level may wobble by an ulp or so; it does not drift.
    np.testing.assert_allclose(string_angle(distances, LS), w, rtol=2e-15, atol=0)
    np.testing.assert_allclose(string_radius(distances, LS), r, rtol=2e-15, atol=0)


def test_angle_and_force_are_monotone():
    distances = np.linspace(0.0777, 0.12199, 5001)
    assert np.all(np.diff(string_angle(distances, LS)) > 0)
    assert np.all(np.diff(string_force(distances, P0, LS)) > 0)
    assert np.all(string_stiffness(distances, P0, LS) > 0)


# --- force and stiffness --------------------------------------------------------------------


@settings(max_examples=40, deadline=None)
@given(t=st.floats(1e-6, 1 - 1e-6), pressure=st.floats(1e3, 1e6))
def test_force_and_stiffness_match_reference(t, pressure):
    lo = 2 * LS / math.pi
    distance = lo + t * (LS - lo)
    # Force: B6 from the reference angle, 60 digits.
    assert rel(string_force(distance, pressure, LS), ref_force(distance, pressure, LS)) < 1e-14
    # Stiffness: 60-digit finite difference of the reference force (an independent route).
    assert (
        rel(string_stiffness(distance, pressure, LS), ref_stiffness(distance, pressure, LS)) < 1e-13
    )


@pytest.mark.parametrize("distance", [0.0780, 0.0850, 0.1000, 0.1095, 0.1150, 0.1210, 0.1219])
def test_stiffness_matches_float_finite_differences(distance):
    k = float(string_stiffness(distance, P0, LS))
    f = lambda d: float(string_force(d, P0, LS))  # noqa: E731
    gap = min(distance - 2 * LS / math.pi, LS - distance)
    h = 1e-3 * gap
    central = (f(distance + h) - f(distance - h)) / (2 * h)
    central_half = (f(distance + h / 2) - f(distance - h / 2)) / h
    richardson = (4 * central_half - central) / 3
    # Central difference: O(h^2) error, ~1e-6 relative at h = 1e-3 of the distance to the
    # nearest end; Richardson extrapolation removes the h^2 term.
    assert central == pytest.approx(k, rel=2e-6)
    assert richardson == pytest.approx(k, rel=1e-9)


def test_force_closed_forms_and_limits():
    distances = np.linspace(0.079, 0.121, 50)
    w = string_angle(distances, LS)
    r = string_radius(distances, LS)
    f = string_force(distances, P0, LS)
    # Laplace tension P r, its radial component P r sin(omega); r from B5.
    np.testing.assert_allclose(f, P0 * r * np.sin(w), rtol=1e-14)
    np.testing.assert_allclose(r, LS / (np.pi - 2 * w), rtol=1e-14)
    np.testing.assert_allclose(distances, 2 * r * np.cos(w), rtol=1e-14)
    # Semicircle: k -> P pi / 4, F -> 0. Straight string: k ~ 3 P / (2 x^3), x = pi/2 - w.
    lo = 2 * LS / math.pi
    assert float(string_stiffness(lo * (1 + 1e-12), P0, LS)) == pytest.approx(
        P0 * math.pi / 4, rel=1e-10
    )
    d = LS * (1 - 1e-10)
    x = LS / (2 * float(string_radius(d, LS)))
    assert float(string_stiffness(d, P0, LS)) == pytest.approx(1.5 * P0 / x**3, rel=1e-8)


def test_force_is_proportional_to_pressure():
    distances = np.array([0.09, 0.1095, 0.12])
    pressures = np.array([[165e3], [220e3], [275e3]])
    f = string_force(distances, pressures, LS)
    assert f.shape == (3, 3)
    np.testing.assert_allclose(f / pressures, np.broadcast_to(f[1] / 220e3, (3, 3)), rtol=2e-15)
    assert np.all(string_force(distances, 0.0, LS) == 0)


# --- geometry, sidewalls, nodes -------------------------------------------------------------


def test_default_geometry_matches_table_1():
    g = SidewallGeometry()
    assert g.n_sidewalls == 2
    assert g.belt_radius == pytest.approx(TyreParams().radius, abs=1e-15)
    assert g.min_distance == pytest.approx(2 * 0.122 / math.pi)
    assert g.max_distance == 0.122
    with pytest.raises(dataclasses.FrozenInstanceError):
        g.string_length = 0.13  # type: ignore[misc]


@pytest.mark.parametrize(
    ("changes", "error", "match"),
    [
        ({"string_length": 0.0}, ValueError, r"string_length must be positive and finite, got 0"),
        ({"string_length": -0.1}, ValueError, r"string_length must be positive"),
        ({"rim_radius": float("nan")}, ValueError, r"rim_radius must be positive and finite"),
        (
            {"deflated_distance": 0.122},
            ValueError,
            r"must be < string_length ls = 0.122 m.*L = 0.122",
        ),
        ({"deflated_distance": 0.13}, ValueError, r"deflated_distance L must be < string_length"),
        (
            {"deflated_distance": 0.07},
            ValueError,
            r"must be > 2 ls/pi = 0.0776676.* m .*L = 0.07 m",
        ),
        ({"deflated_distance": SEMICIRCLE_BELOW}, ValueError, r"semicircular string"),
        ({"n_sidewalls": 0}, ValueError, r"n_sidewalls must be >= 1, got 0"),
        ({"n_sidewalls": 2.0}, TypeError, r"n_sidewalls must be an int"),
        ({"n_sidewalls": True}, TypeError, r"n_sidewalls must be an int"),
        ({"string_length": "0.1"}, TypeError, r"string_length must be a real number"),
    ],
)
def test_geometry_validation(changes, error, match):
    assert not is_valid(SEMICIRCLE_BELOW, LS) and is_valid(2 * LS / math.pi, LS)
    with pytest.raises(error, match=match):
        SidewallGeometry(**changes)


@pytest.mark.parametrize(
    ("distance", "string_length", "pressure", "match"),
    [
        (0.122, LS, P0, r"distance L must be < string_length ls = 0.122 m"),
        (np.array([0.1, 0.123, 0.124]), LS, P0, r"got L = 0.123 m \(2 of 3 values\)"),
        (0.05, LS, P0, r"distance L must be > 2 ls/pi = 0.07766"),
        (np.nan, LS, P0, r"distance must be finite"),
        (0.1, 0.0, P0, r"string_length must be positive and finite"),
        (0.1, LS, -1.0, r"pressure must be finite and >= 0"),
    ],
)
def test_distance_and_pressure_validation(distance, string_length, pressure, match):
    with pytest.raises(ValueError, match=match):
        string_force(distance, pressure, string_length)


def test_sidewalls_and_nodes_scale_the_string():
    distances = np.linspace(0.1, 0.115, 8)
    for n in (1, 2, 3):
        g = SidewallGeometry(n_sidewalls=n)
        np.testing.assert_allclose(
            sidewall_force(g, distances, P0), n * string_force(distances, P0, LS), rtol=1e-15
        )
        np.testing.assert_allclose(
            sidewall_stiffness(g, distances, P0),
            n * string_stiffness(distances, P0, LS),
            rtol=1e-15,
        )
    g = SidewallGeometry()
    m = 64
    ds = 2 * math.pi * 0.300 / m
    assert g.node_length(m) == pytest.approx(ds, rel=1e-15)
    np.testing.assert_allclose(
        node_force(g, distances, P0, m), 2 * ds * string_force(distances, P0, LS), rtol=1e-14
    )
    np.testing.assert_allclose(
        node_stiffness(g, distances, P0, m, belt_radius=0.31),
        2 * (2 * math.pi * 0.31 / m) * string_stiffness(distances, P0, LS),
        rtol=1e-14,
    )
    f_node, k_node = node_force_and_stiffness(g, distances, P0, m)
    np.testing.assert_array_equal(f_node, node_force(g, distances, P0, m))
    np.testing.assert_array_equal(k_node, node_stiffness(g, distances, P0, m))
    f_string, k_string = string_force_and_stiffness(distances, P0, LS)
    np.testing.assert_array_equal(f_string, string_force(distances, P0, LS))
    np.testing.assert_array_equal(k_string, string_stiffness(distances, P0, LS))
    # The whole belt: the sum over nodes is the force per length times the circumference.
    total = node_force(g, np.full(m, 0.1095), P0, m).sum()
    assert total == pytest.approx(
        float(sidewall_force(g, 0.1095, P0)) * 2 * math.pi * 0.3, rel=1e-13
    )
    with pytest.raises(ValueError, match=r"n_nodes must be >= 1, got 0"):
        g.node_length(0)


@pytest.mark.parametrize("n_sidewalls", [1, 2, 3])
@pytest.mark.parametrize("belt_radius", [None, 0.31])
def test_node_force_and_stiffness_agree_with_the_separate_functions(n_sidewalls, belt_radius):
    g = SidewallGeometry(n_sidewalls=n_sidewalls)
    distances = np.linspace(0.1, 0.115, 8)
    pressures = np.linspace(0.0, 3e5, 8)  # broadcast with the distances, zero included
    args = (g, distances, pressures, 48)
    force, stiffness = node_force_and_stiffness(*args, belt_radius=belt_radius)
    np.testing.assert_array_equal(node_force(*args, belt_radius=belt_radius), force)
    np.testing.assert_array_equal(node_stiffness(*args, belt_radius=belt_radius), stiffness)
    ds = g.node_length(48, belt_radius=belt_radius)
    np.testing.assert_allclose(force, ds * sidewall_force(g, distances, pressures), rtol=1e-15)
    np.testing.assert_allclose(
        stiffness, ds * sidewall_stiffness(g, distances, pressures), rtol=1e-15
    )
    for func in (node_force, node_stiffness, node_force_and_stiffness):
        with pytest.raises(ValueError, match=r"n_nodes must be >= 1, got 0"):
            func(g, distances, pressures, 0)


def test_radial_stiffness_pinned_numbers():
    # The numbers the project states (README / scripts/sidewall_curves.py): k_r at 220 kPa,
    # L0 = 109.5 mm, ls = 122 mm, against Table 1's 1.929e6 N/m^2.
    g = SidewallGeometry()
    k2 = float(radial_stiffness(g, 220e3))
    k1 = float(radial_stiffness(dataclasses.replace(g, n_sidewalls=1), 220e3))
    assert k2 == pytest.approx(1.765960e6, rel=1e-6)
    assert k1 == pytest.approx(k2 / 2, rel=1e-15)
    assert k2 / TyreParams().radial_stiffness == pytest.approx(0.91548, abs=1e-5)
    # At fixed L the stiffness is proportional to pressure (fig. 12(a) at L0).
    kr = radial_stiffness(g, np.array([165e3, 192.5e3, 220e3, 247.5e3, 275e3]))
    np.testing.assert_allclose(kr, k2 * np.array([0.75, 0.875, 1, 1.125, 1.25]), rtol=1e-14)
    # Preload at L0 vs the inflation load P b.
    assert float(sidewall_force(g, 0.1095, 220e3)) == pytest.approx(23555.8, rel=1e-5)


# --- polynomial fit -------------------------------------------------------------------------


def test_fit_slope_converges_to_exact_stiffness():
    g = SidewallGeometry()
    exact = float(radial_stiffness(g, P0))
    errors = {}
    for degree in range(2, 10):
        p = fit_force_polynomial(g, P0, degree=degree, displacement_range=(-0.005, 0.005))
        assert isinstance(p, Polynomial)
        errors[degree] = abs(float(p.deriv()(0.0)) - exact) / exact
    # On a symmetric range the slope at the centre improves every second degree (the odd
    # term added by degree 2k+1 is what changes it), by more than a factor 10 each time.
    for degree in range(2, 8):
        assert errors[degree + 2] < 0.1 * errors[degree]
    assert errors[9] < 1e-6


def test_default_fit():
    g = SidewallGeometry()
    p = fit_force_polynomial(g, P0)
    assert p.degree() == 4
    u = np.linspace(-0.010, 0.005, 101)
    f = sidewall_force(g, g.deflated_distance + u, P0)
    assert np.max(np.abs(p(u) - f)) < 2e-3 * np.max(f)
    assert float(p.deriv()(0.0)) == pytest.approx(float(radial_stiffness(g, P0)), rel=5e-4)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"displacement_range": (-0.01, 0.02)}, r"must be < string_length"),
        ({"displacement_range": (-0.04, 0.0)}, r"must be > 2 ls/pi"),
        ({"displacement_range": (0.01, -0.01)}, r"u_min < u_max"),
        ({"degree": 0}, r"degree must be an int >= 1"),
        ({"degree": 4, "n_samples": 4}, r"n_samples must be an int > degree = 4"),
    ],
)
def test_fit_validation(kwargs, match):
    with pytest.raises(ValueError, match=match):
        fit_force_polynomial(SidewallGeometry(), P0, **kwargs)


# --- script ---------------------------------------------------------------------------------


def test_sidewall_curves_script(tmp_path, capsys):
    spec = importlib.util.spec_from_file_location(
        "sidewall_curves", ROOT / "scripts" / "sidewall_curves.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert module.main(["--out", str(tmp_path)]) == 0
    for name in ("fig11_sidewall_force.png", "fig12a_sidewall_stiffness_static.png"):
        assert (tmp_path / name).stat().st_size > 10_000
    numbers = json.loads((tmp_path / "sidewall_curves.json").read_text())
    nominal = numbers["nominal"]
    assert nominal["kr_n2"] == pytest.approx(1.765960e6, rel=1e-6)
    assert nominal["kr_n1"] == pytest.approx(0.882980e6, rel=1e-6)
    assert nominal["kr_n2_at_L0_minus_5mm"] < nominal["kr_n2"] < nominal["kr_n2_at_L0_plus_5mm"]
    # Where the string sidewall reproduces Table 1's k_r exactly.
    g = SidewallGeometry()
    for n in (1, 2):
        d = nominal[f"distance_matching_table1_n{n}"]
        k = float(radial_stiffness(dataclasses.replace(g, n_sidewalls=n), 220e3, distance=d))
        assert k == pytest.approx(1.929e6, rel=1e-9)
    pressures = [row["pressure"] for row in numbers["per_pressure"]]
    assert pressures == pytest.approx([165e3, 192.5e3, 220e3, 247.5e3, 275e3])
    for row in numbers["per_pressure"]:
        assert abs(row["fit_slope_rel_error"]) < 5e-4
        assert row["force_over_pressure_load"] == pytest.approx(0.70442, abs=1e-4)
    assert "k_r at 220 kPa" in capsys.readouterr().out
