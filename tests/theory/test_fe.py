"""Finite-element belts: assembly routes, solvers and the paper's section-4 findings."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import fe
from tyremjc.theory import modeid
from tyremjc.theory import ring as reference

P = TyreParams()
BELTS = ("truss", "beam", "beamstring")
MASSES = ("consistent", "lumped")

# Two assembly routes differ only in the order of floating-point operations.
_ASSEMBLY_RTOL = 1e-12
# Dense generalized eigh vs the exact Bloch reduction: eigh's error is ~ eps * lambda_max /
# lambda, lambda_max / lambda_min ~ 1e6 at m = 32 beams, so ~1e-10 in frequency; the issue
# asks for agreement to 1e-8.
_EIG_RTOL = 1e-8


def _rel_max(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.abs(a - b).max() / np.abs(b).max())


@pytest.mark.parametrize("belt", BELTS)
@pytest.mark.parametrize("mass", MASSES)
@pytest.mark.parametrize("m", [8, 16, 30])
def test_polar_and_cartesian_assembly_agree(belt, mass, m):
    k, mm = fe.assemble(P, belt, m, mass=mass)
    k_c, m_c = fe.assemble_cartesian(P, belt, m, mass=mass)
    assert _rel_max(k, k_c) < _ASSEMBLY_RTOL
    assert _rel_max(mm, m_c) < _ASSEMBLY_RTOL


@pytest.mark.parametrize("belt", BELTS)
@pytest.mark.parametrize("mass", MASSES)
def test_matrices_symmetric_definite_and_shift_invariant(belt, mass):
    m = 16
    k, mm = fe.assemble(P, belt, m, mass=mass)
    ks, ms = fe.assemble(P, belt, m, mass=mass, sparse=True)
    np.testing.assert_array_equal(ks.toarray(), k)
    np.testing.assert_array_equal(ms.toarray(), mm)
    np.testing.assert_array_equal(k, k.T)
    np.testing.assert_array_equal(mm, mm.T)
    assert np.linalg.eigvalsh(mm).min() > 0
    assert np.linalg.eigvalsh(k).min() > 0  # the sidewall springs remove rigid motion
    s = modeid.node_shift_matrix(m, elements.Belt.parse(belt).dofs_per_node).toarray()
    assert _rel_max(s @ k @ s.T, k) < 1e-15
    assert _rel_max(s @ mm @ s.T, mm) < 1e-15


def test_closing_element_couples_last_and_first_node():
    k = fe.stiffness_matrix(P, "beam", 8)
    assert np.abs(k[21:24, 0:3]).max() > 0  # node 7 <-> node 0
    assert np.abs(k[12:15, 0:3]).max() == 0  # node 4 is no neighbour of node 0


@pytest.mark.parametrize("belt", BELTS)
@pytest.mark.parametrize("mass", MASSES)
@pytest.mark.parametrize("m", [16, 32])
def test_dense_eigh_equals_bloch(belt, mass, m):
    k, mm = fe.assemble(P, belt, m, mass=mass)
    dense_hz = np.sqrt(scipy.linalg.eigh(k, mm, eigvals_only=True)) / (2 * np.pi)
    bloch_hz, _, _ = fe.bloch_spectrum(P, belt, m, mass=mass).sorted_modes()
    np.testing.assert_allclose(dense_hz, bloch_hz, rtol=_EIG_RTOL)


@pytest.mark.parametrize(
    ("belt", "mass", "solver"),
    [
        ("truss", "consistent", "sparse"),
        ("beamstring", "consistent", "sparse"),
        ("beam", "lumped", "sparse"),
        ("truss", "lumped", "banded"),
        ("beamstring", "lumped", "banded"),
        ("beam", "consistent", "bloch"),
        ("beamstring", "lumped", "bloch"),
    ],
)
def test_solvers_agree_with_dense(belt, mass, solver):
    m = 32
    ref = fe.solve_modes(P, belt, m, mass=mass, solver="dense")
    n_modes = 40 if solver == "sparse" else None
    res = fe.solve_modes(P, belt, m, mass=mass, solver=solver, n_modes=n_modes)
    count = len(res.freq_hz)
    assert count == (40 if n_modes else 3 * m if belt != "truss" else 2 * m)
    np.testing.assert_allclose(res.freq_hz, ref.freq_hz[:count], rtol=_EIG_RTOL)
    k, mm = fe.assemble(P, belt, m, mass=mass)
    phi = res.shapes
    # Mass-normalised eigenvectors: Phi M Phi^T = I and Phi K Phi^T = diag(omega^2).
    np.testing.assert_allclose(phi @ mm @ phi.T, np.eye(count), atol=1e-8)
    np.testing.assert_allclose(
        np.diag(phi @ k @ phi.T) / res.omega**2, np.ones(count), rtol=_EIG_RTOL
    )


@pytest.mark.parametrize("solver", ["dense", "sparse", "banded", "bloch"])
def test_frequencies_only_equal_solve_modes(solver):
    m, n_modes = 24, (30 if solver == "sparse" else None)
    args = {"mass": "lumped", "solver": solver, "n_modes": n_modes}
    ref = fe.solve_modes(P, "beamstring", m, **args).freq_hz
    freq = fe.frequencies_hz(P, "beamstring", m, **args)
    np.testing.assert_allclose(freq, ref, rtol=_EIG_RTOL)
    assert freq.shape == ((30,) if n_modes else (3 * m,))


def test_banded_ordering_makes_the_ring_banded():
    m, a = 16, 3
    order = fe.interleaved_node_order(m)
    np.testing.assert_array_equal(order[:5], [0, 15, 1, 14, 2])
    assert sorted(order.tolist()) == list(range(m))
    perm = (order[:, None] * a + np.arange(a)).ravel()
    k = fe.stiffness_matrix(P, "beam", m)[np.ix_(perm, perm)]
    rows, cols = np.nonzero(k)
    assert np.max(np.abs(rows - cols)) == 3 * a - 1


def test_bloch_matrices_real_at_zero_and_half_wave():
    k_n, m_n = fe.bloch_matrices(P, "beamstring", 16)
    assert k_n.shape == (9, 3, 3)
    for i in (0, 8):
        assert np.abs(k_n[i].imag).max() < 1e-12 * np.abs(k_n[i]).max()
        assert np.abs(m_n[i].imag).max() < 1e-12 * np.abs(m_n[i]).max()
    np.testing.assert_allclose(k_n, np.conj(np.swapaxes(k_n, 1, 2)))


@pytest.mark.parametrize("m", [8, 16, 64])
def test_lumped_truss_zero_modes_have_closed_form(m):
    # n = 0 decouples into pure u_theta (rigid rotation: no truss strain) and pure u_r
    # (breathing: each chord stretches by 2 u_r sin(pi/m)). With lumped mass rho A ds:
    #   w_torsion^2 = k_theta / (rho A)   (the ring's eq. 7 exactly)
    #   w_breathing^2 = (2 EA sin(pi/m) / R + k_r ds) / (rho A ds).
    # The same breathing holds for beams (no bending or string at uniform u_r).
    ds = elements.node_spacing(P, m)
    rho_a = P.density * P.area
    torsion = np.sqrt(P.tangential_stiffness / rho_a) / (2 * np.pi)
    breathing = np.sqrt(
        (2 * P.membrane_stiffness * np.sin(np.pi / m) / P.radius + P.radial_stiffness * ds)
        / (rho_a * ds)
    ) / (2 * np.pi)
    spec = fe.bloch_spectrum(P, "truss", m, mass="lumped")
    np.testing.assert_allclose(spec.freq_hz[0], [torsion, breathing], rtol=1e-12)
    np.testing.assert_allclose(torsion, reference.zero_mode_frequencies_hz(P)[0], rtol=1e-14)
    for belt in ("beam", "beamstring"):
        t = fe.solve_modes(P, belt, m, mass="lumped", solver="bloch").table
        sel = (t.n == 0) & (t.group == "tangential")
        np.testing.assert_allclose(t.freq_hz[sel], breathing, rtol=1e-12)


def test_lumped_beamstring_m64_quick_check_values():
    # The quick check: n = 0 radial group 71.03 Hz (ring 65.61), n = 2 +3.1 %.
    t = fe.solve_modes(P, "beamstring", 64, mass="lumped", solver="bloch").table
    n, f = t.by_group("radial")
    ring = reference.ring_modes(P, 2).freq_hz[:, 0]
    np.testing.assert_allclose(f[0], 71.03, atol=0.01)
    np.testing.assert_allclose(ring[0], 65.61, atol=0.01)
    np.testing.assert_allclose(f[2] / ring[2] - 1, 0.031, atol=0.001)


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"m": 7}, ValueError, r"m \(number of belt elements\) must be an even integer >= 8"),
        ({"m": 10 + 1}, ValueError, r"must be even"),
        ({"m": 4}, ValueError, r">= 8, got 4"),
        ({"belt": "plate"}, ValueError, r"belt must be one of \['truss', 'beam', 'beamstring'\]"),
        ({"mass": "heavy"}, ValueError, r"mass must be one of \['consistent', 'lumped'\]"),
        ({"solver": "lapack"}, ValueError, r"solver must be one of \['dense', 'sparse'"),
        ({"solver": "banded"}, ValueError, r"solver 'banded' needs mass='lumped'"),
        ({"solver": "sparse"}, ValueError, r"pass n_modes in \[1, 47\]"),
        ({"solver": "sparse", "n_modes": 48}, ValueError, r"n_modes must be in \[1, 47\]"),
        ({"n_modes": 0}, ValueError, r"n_modes must be in \[1, 48\]"),
        ({"n_modes": 2.5}, TypeError, r"n_modes must be an integer"),
        ({"grouping": "magic"}, ValueError, r"grouping must be one of"),
    ],
)
def test_solve_modes_errors(kwargs, exc, match):
    args = {"belt": "beam", "m": 16} | kwargs
    with pytest.raises(exc, match=match):
        fe.solve_modes(P, args.pop("belt"), args.pop("m"), **args)


def test_params_type_checked():
    with pytest.raises(TypeError, match="params must be a TyreParams"):
        fe.stiffness_matrix({"radius": 0.3}, "beam", 16)


# --- The paper's section-4 findings (docs/fe_study.md), consistent mass, m = 200. -------


@pytest.fixture(scope="module")
def m200():
    ring = reference.ring_modes(P, 100).freq_hz
    out = {}
    for belt in BELTS:
        t = fe.solve_modes(P, belt, 200, solver="bloch").table
        out[belt] = {g: t.by_group(g)[1] / ring[:, i] for i, g in enumerate(GROUPS)}
    return out


GROUPS = ("radial", "tangential")


def test_truss_radial_far_below_ring_from_n3(m200):
    # Fig. 6b: no bending, no pretension. Measured 0.861 at n = 3, 0.561 at n = 6,
    # 0.335 at n = 10, 0.198 at n = 15; below the ring for every n >= 2.
    ratio = m200["truss"]["radial"]
    np.testing.assert_allclose(ratio[[3, 6, 10, 15]], [0.861, 0.561, 0.335, 0.198], atol=0.002)
    assert np.all(ratio[2:] < 0.98)
    assert np.all(np.diff(ratio[2:40]) < 0)
    # ...while the tangential group stays within 1 % of the ring up to n = 15 (fig. 6b).
    assert np.all(np.abs(m200["truss"]["tangential"][:16] - 1) < 0.01)


def test_beam_radial_dips_at_low_to_medium_n_for_lack_of_pretension(m200):
    # Fig. 8: minimum 0.602 at n = 8; recovers towards 1 at high n.
    ratio = m200["beam"]["radial"]
    assert int(np.argmin(ratio[:50])) == 8
    np.testing.assert_allclose(ratio[8], 0.602, atol=0.002)
    assert ratio[50] > 0.95
    # The dip is the missing pretension: against the ring with P0 = 0 the beam agrees to
    # 2e-4 for n <= 15.
    ring0 = reference.ring_modes(P.replace(pressure=0.0), 15).freq_hz[:, 0]
    beam = fe.solve_modes(P, "beam", 200, solver="bloch").table.by_group("radial")[1][:16]
    np.testing.assert_allclose(beam, ring0, rtol=2e-4)


def test_beamstring_radial_close_to_ring(m200):
    # Fig. 10: +3.1 % at n = 2 shrinking below 1 % from n = 6 (measured +0.83 %) and
    # staying within 1 % up to n = 15 (-0.32 %).
    ratio = m200["beamstring"]["radial"]
    np.testing.assert_allclose(ratio[2], 1.0311, atol=0.0005)
    np.testing.assert_allclose(ratio[6], 1.0083, atol=0.0005)
    assert np.all(np.abs(ratio[6:16] - 1) < 0.01)
    # Better than the plain beam from n = 3 on (at n = 2 the beam's -2.5 % beats +3.1 %).
    assert np.all(np.abs(ratio[3:16] - 1) < np.abs(m200["beam"]["radial"][3:16] - 1))


def test_beamstring_zero_mode_stiffened_by_string_as_N_over_R(m200):
    # The string resists rigid rotation (tests/test_elements.py), adding
    # m * 2 T R sin(pi/m) / (2 pi R^2) ~ T / R^2 = N / R to k_theta: the n = 0 radial
    # group sits at sqrt((k_theta + N/R) / mu), +8.3 %, where the ring (and the paper's
    # eq. 7) has sqrt(k_theta / mu). Rotary inertia and chord effects: measured 1.0e-4.
    ratio = m200["beamstring"]["radial"][0]
    expected = np.sqrt(1 + P.inflation_tension / P.radius / P.tangential_stiffness)
    np.testing.assert_allclose(ratio, expected, rtol=2e-4)
    np.testing.assert_allclose(m200["beam"]["radial"][0], 1.0, atol=2e-4)


@pytest.mark.parametrize("belt", ["truss", "beam"])
def test_discretisation_stiffens_as_n_approaches_half_m(belt):
    # Figs. 7b and 9b: against a reference (truss: m = 512; beam: ring without
    # pretension) coarser belts are stiffer, and more so towards n = m/2.
    p = P if belt == "truss" else P.replace(pressure=0.0)
    if belt == "truss":
        ref = fe.solve_modes(p, "truss", 512, solver="bloch").table
        ref_hz = {g: ref.by_group(g)[1][:17] for g in GROUPS}
    else:
        ring = reference.ring_modes(p, 16).freq_hz
        ref_hz = {g: ring[:, i] for i, g in enumerate(GROUPS)}
    worst = {}
    for m in (32, 64, 128):
        t = fe.solve_modes(p, belt, m, solver="bloch").table
        for g in GROUPS:
            r = t.by_group(g)[1][:17] / ref_hz[g]
            assert np.all(r > 0.985), (m, g)
            worst[m, g] = r.max()
    for g in GROUPS:
        assert worst[32, g] > worst[64, g] > worst[128, g] > 1.0
    if belt == "truss":  # radial more affected (fig. 7b): 1.714 vs 1.193 at m = 32
        assert worst[32, "radial"] > worst[32, "tangential"] > 1.15
    else:  # tangential more affected (fig. 9b): 1.200 vs 1.047 at m = 32
        assert worst[32, "tangential"] > 1.15
        assert worst[32, "radial"] < 1.06


def test_n1_translation_is_above_the_ring_by_its_pretension_term(m200):
    # n = 1 radial is (nearly) the rigid translation of the belt on the sidewall springs,
    # w^2 = (k_r + k_theta) / (2 mu) in every FE belt. The ring's eq. 3 with A = -B gives
    # w^2 = (k_r + k_theta - 2 N / R) / (2 mu): its pretension terms soften a rigid
    # motion. Expected ratio sqrt((k_r + k_t) / (k_r + k_t - 2N/R)) = 1.0463; measured
    # 1.0464 for all three belts (the string does not resist translation).
    k_sum = P.radial_stiffness + P.tangential_stiffness
    expected = np.sqrt(k_sum / (k_sum - 2 * P.inflation_tension / P.radius))
    for belt in BELTS:
        np.testing.assert_allclose(m200[belt]["radial"][1], expected, rtol=5e-4)


def test_lumped_mass_matches_consistent_for_radial_modes():
    # The MuJoCo model's lumped mass vs the paper's consistent mass (beam+string, m = 64):
    # radial group within 0.1 % for n <= 10 (measured <= 0.10 %); the tangential group
    # comes out lower (the consistent mass gives upper bounds, the lumped one need not):
    # -7.5 % at n = 10, growing with n.
    cons = fe.solve_modes(P, "beamstring", 64, solver="bloch").table
    lump = fe.solve_modes(P, "beamstring", 64, mass="lumped", solver="bloch").table
    rad = lump.by_group("radial")[1][:11] / cons.by_group("radial")[1][:11]
    tan = lump.by_group("tangential")[1][:11] / cons.by_group("tangential")[1][:11]
    assert np.all(np.abs(rad - 1) < 1.1e-3)
    np.testing.assert_allclose(tan[10], 0.925, atol=0.002)
    assert np.all(np.diff(tan) < 0)
