"""Element matrices (paper Appendix A, B1) against closed-form and geometric checks."""

from __future__ import annotations

import numpy as np
import pytest

from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory.elements import Belt
from tyremjc.theory.elements import Mass

P = TyreParams()

# Element matrices are O(1e9) for Table 1 (EA/l); products with O(1) vectors cancel to
# round-off, so "zero" means below this fraction of the matrix norm.
_ZERO_RTOL = 1e-12


def _rigid_polar(m: int, a: int) -> dict[str, np.ndarray]:
    """Rigid motions of the element's two nodes (0 and 1) in polar node coordinates."""
    theta = np.array([0.0, 2 * np.pi / m])
    out = {}
    for name, (dx, dz) in {"x": (1.0, 0.0), "z": (0.0, 1.0)}.items():
        q = np.zeros((2, a))
        q[:, 0] = dx * np.cos(theta) + dz * np.sin(theta)  # u_r = d . e_r
        q[:, 1] = -dx * np.sin(theta) + dz * np.cos(theta)  # u_t = d . e_theta
        out[name] = q.ravel()
    q = np.zeros((2, a))
    q[:, 1] = P.radius  # rotation by 1 rad about the wheel centre
    if a == 3:
        q[:, 2] = 1.0
    out["rotation"] = q.ravel()
    return out


@pytest.mark.parametrize("m", [8, 16, 64])
def test_element_to_polar_matches_node_geometry(m):
    t = elements.element_to_polar(m, 3)
    theta = np.array([0.0, 2 * np.pi / m])
    nodes = P.radius * np.stack([np.cos(theta), np.sin(theta)], axis=1)
    chord = nodes[1] - nodes[0]
    e_u = chord / np.linalg.norm(chord)
    e_v = np.array([-e_u[1], e_u[0]])  # chord turned +90 degrees
    for k in range(2):
        e_r = np.array([np.cos(theta[k]), np.sin(theta[k])])
        e_t = np.array([-np.sin(theta[k]), np.cos(theta[k])])
        block = t[3 * k : 3 * k + 3, 3 * k : 3 * k + 3]
        expected = np.array([[e_u @ e_r, e_u @ e_t, 0], [e_v @ e_r, e_v @ e_t, 0], [0, 0, 1]])
        np.testing.assert_allclose(block, expected, atol=1e-15)
    np.testing.assert_allclose(t @ t.T, np.eye(6), atol=1e-15)
    assert e_v @ (0.5 * (nodes[0] + nodes[1])) < 0  # v points inward


@pytest.mark.parametrize("belt", ["truss", "beam"])
@pytest.mark.parametrize("m", [8, 32])
def test_polar_element_stiffness_has_rigid_body_modes(belt, m):
    k = elements.polar_element_stiffness(P, belt, m)
    a = Belt.parse(belt).dofs_per_node
    scale = np.linalg.norm(k)
    for name, q in _rigid_polar(m, a).items():
        assert np.linalg.norm(k @ q) < _ZERO_RTOL * scale * np.linalg.norm(q), name
    # Deformation modes: truss 1 (axial), beam 3 (axial + two bending).
    rank = np.linalg.matrix_rank(k, tol=1e-9 * scale)
    assert rank == {"truss": 1, "beam": 3}[belt]


@pytest.mark.parametrize("m", [8, 32, 200])
def test_string_resists_rigid_rotation_exactly_by_2TR_sin(m):
    # The paper's string (eq. B3) acts on the chord-normal displacements, and a rigid
    # rotation moves the two ends of a chord normally in opposite senses: it stores
    # 1/2 (T/l) (2 R sin(pi/m))^2 per unit rotation^2, i.e. q^T K q = 2 T R sin(pi/m).
    coef, k = elements.polar_string_stiffness(P, m)
    k_string = k * np.outer(coef, coef)
    rigid = _rigid_polar(m, 3)
    expected = 2 * P.belt_tension * P.radius * np.sin(np.pi / m)
    np.testing.assert_allclose(
        rigid["rotation"] @ k_string @ rigid["rotation"], expected, rtol=1e-12
    )
    for name in ("x", "z"):
        assert abs(rigid[name] @ k_string @ rigid[name]) < _ZERO_RTOL * np.linalg.norm(k_string)


@pytest.mark.parametrize("m", [8, 64])
def test_polar_string_stiffness_is_the_string_part(m):
    coef, k = elements.polar_string_stiffness(P, m)
    diff = elements.polar_element_stiffness(P, "beamstring", m) - (
        elements.polar_element_stiffness(P, "beam", m)
    )
    np.testing.assert_allclose(k * np.outer(coef, coef), diff, atol=1e-9 * np.abs(diff).max())
    np.testing.assert_allclose(k, P.belt_tension / elements.chord_length(P, m), rtol=1e-15)


@pytest.mark.parametrize("belt", ["truss", "beam"])
def test_consistent_mass_of_rigid_translation_is_element_mass(belt):
    m = 16
    mm = elements.polar_element_mass(P, belt, m)
    a = Belt.parse(belt).dofs_per_node
    element_mass = P.density * P.area * elements.chord_length(P, m)
    for name in ("x", "z"):
        q = _rigid_polar(m, a)[name]
        np.testing.assert_allclose(q @ mm @ q, element_mass, rtol=1e-13)
    assert np.all(np.linalg.eigvalsh(mm) > 0)


def test_beam_mass_fourth_row_has_the_errata_fix():
    length = 0.05
    mm = elements.beam_mass_consistent(420.0, length) / length  # rho A l / 420 = 1
    np.testing.assert_allclose(mm[3], [70, 0, 0, 140, 0, 0])
    np.testing.assert_allclose(mm, mm.T)


@pytest.mark.parametrize("m", [8, 50, 64])
def test_lumped_mass_and_foundation_sum_to_ring_totals(m):
    mass = elements.lumped_node_mass(P, "beam", m)
    springs = elements.foundation_node_stiffness(P, "beam", m)
    np.testing.assert_allclose(m * mass[0], P.mass_per_length * P.circumference, rtol=1e-14)
    np.testing.assert_allclose(m * mass[2], P.density * P.second_moment * P.circumference)
    np.testing.assert_allclose(
        m * springs[:2], np.array([P.radial_stiffness, P.tangential_stiffness]) * P.circumference
    )
    assert springs[2] == 0.0
    assert elements.lumped_node_mass(P, "truss", m).shape == (2,)


def test_chord_shorter_than_arc_and_converges():
    for m in (8, 64, 1024):
        chord = elements.chord_length(P, m)
        arc = elements.node_spacing(P, m)
        assert chord < arc
        np.testing.assert_allclose(chord / arc, np.sin(np.pi / m) / (np.pi / m), rtol=1e-14)


@pytest.mark.parametrize(
    ("m", "exc", "match"),
    [
        (7, ValueError, r"even integer >= 8, got 7"),
        (6, ValueError, r"even integer >= 8, got 6"),
        (9, ValueError, r"must be even .* got 9"),
        (16.0, TypeError, r"must be an integer"),
        (True, TypeError, r"must be an integer"),
    ],
)
def test_validate_m_errors(m, exc, match):
    with pytest.raises(exc, match=match):
        elements.validate_m(m)


def test_enum_parsing():
    assert Belt.parse("BEAMSTRING") is Belt.BEAMSTRING
    assert Mass.parse("lumped") is Mass.LUMPED
    assert [b.dofs_per_node for b in Belt] == [2, 3, 3]
    with pytest.raises(ValueError, match=r"belt must be one of \['truss', 'beam', 'beamstring'\]"):
        Belt.parse("shell")
    with pytest.raises(ValueError, match=r"mass must be one of"):
        Mass.parse("diagonal")
