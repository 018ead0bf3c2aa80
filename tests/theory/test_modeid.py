"""Mode identification against the exact Bloch labels and synthetic mixed modes."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg

from tyremjc.params import TyreParams
from tyremjc.theory import fe
from tyremjc.theory import modeid
from tyremjc.theory import ring as reference

P = TyreParams()
BELTS = ("truss", "beam", "beamstring")
RECORD_KEYS = {"freq_hz", "n", "group", "radial_fraction", "ring_freq_hz"}
# Frequencies of the dense solve vs the Bloch reduction (see tests/test_fe.py).
_EIG_RTOL = 1e-8


def _dense(belt: str, m: int, mass: str) -> tuple[np.ndarray, np.ndarray, object]:
    k, mm = fe.assemble(P, belt, m, mass=mass)
    lam, vec = scipy.linalg.eigh(k, mm)
    return np.sqrt(lam) / (2 * np.pi), vec.T, mm


@pytest.mark.parametrize("belt", BELTS)
@pytest.mark.parametrize("mass", ["consistent", "lumped"])
@pytest.mark.parametrize("m", [16, 32, 64])
def test_every_dense_mode_gets_the_bloch_n_and_rank(belt, mass, m):
    # Ground truth: the Bloch reduction gives each frequency with its exact wave number n
    # and its rank r within n. The dense eigenvectors come out as arbitrary combinations
    # within each degenerate pair; identification must still label every mode exactly.
    spec = fe.bloch_spectrum(P, belt, m, mass=mass)
    a = spec.dofs_per_node
    freq, shapes, mm = _dense(belt, m, mass)
    table = modeid.identify_modes(
        freq, shapes, m=m, dofs_per_node=a, params=P, mass=mm, grouping="rank"
    )
    assert table.doubling_ok, table.doubling_errors()
    assert np.all(table.purity > 1 - 1e-9)
    for n in range(m // 2 + 1):
        for r in range(a):
            sel = (table.n == n) & (table.group == modeid.GROUP_NAMES[r])
            assert np.count_nonzero(sel) == modeid.multiplicity(n, m), (n, r)
            np.testing.assert_allclose(table.freq_hz[sel], spec.freq_hz[n, r], rtol=_EIG_RTOL)


@pytest.mark.parametrize("belt", ["beam", "beamstring"])
@pytest.mark.parametrize("mass", ["consistent", "lumped"])
@pytest.mark.parametrize("m", [16, 32, 64])
def test_branch_groups_same_from_dense_and_bloch_shapes(belt, mass, m):
    freq, shapes, mm = _dense(belt, m, mass)
    dense = modeid.identify_modes(freq, shapes, m=m, dofs_per_node=3, params=P, mass=mm)
    bloch = fe.solve_modes(P, belt, m, mass=mass, solver="bloch").table
    for g in modeid.GROUP_NAMES:
        n_d, f_d = dense.by_group(g)
        n_b, f_b = bloch.by_group(g)
        np.testing.assert_array_equal(n_d, np.arange(m // 2 + 1))
        np.testing.assert_array_equal(n_b, n_d)
        np.testing.assert_allclose(f_d, f_b, rtol=_EIG_RTOL)
    assert dense.doubling_ok


@pytest.mark.parametrize("belt", ["beam", "beamstring"])
@pytest.mark.parametrize("mass", ["consistent", "lumped"])
@pytest.mark.parametrize("m", [20, 32, 64, 200])
def test_branch_groups_are_monotone_and_anchored(belt, mass, m):
    # The paper's modal groups (section 3.4) are monotone in n: radial and tangential
    # rise, the rotation group falls. Anchors: the n = 0 breathing mode (pure u_r) is
    # tangential, the n = m/2 pure-u_r mode is radial.
    t = fe.solve_modes(P, belt, m, mass=mass, solver="bloch").table
    _, rad = t.by_group("radial")
    _, tan = t.by_group("tangential")
    _, rot = t.by_group("rotation")
    assert np.all(np.diff(rad) > 0)
    assert np.all(np.diff(tan) > 0)
    assert np.all(np.diff(rot) < 0)
    sel0 = (t.n == 0) & (t.group == "tangential")
    sel_half = (t.n == m // 2) & (t.group == "radial")
    assert t.radial_fraction[sel0][0] > 1 - 1e-12
    assert t.radial_fraction[sel_half][0] > 1 - 1e-12


def test_branch_grouping_follows_the_rotation_branch_through_the_crossing():
    # Consistent beam m = 32: by rank, n >= 4 would call the falling rotation branch
    # 'tangential' (it ends at 511 Hz at n = 16, while the rising tangential branch ends
    # at 10598 Hz). Values from the Bloch reduction (tests/test_fe.py checks it).
    branch = fe.solve_modes(P, "beam", 32, solver="bloch").table
    rank = fe.solve_modes(P, "beam", 32, solver="bloch", grouping="rank").table
    assert branch.grouping is modeid.Grouping.BRANCH
    np.testing.assert_allclose(branch.by_group("rotation")[1][16], 511.14, atol=0.01)
    np.testing.assert_allclose(branch.by_group("tangential")[1][16], 10598, atol=1)
    np.testing.assert_allclose(rank.by_group("tangential")[1][16], 511.14, atol=0.01)
    changed = np.unique(branch.n[branch.group != rank.group])
    np.testing.assert_array_equal(changed, np.arange(4, 17))


def _pure_pair(m: int, a: int, n: int, rng: np.random.Generator) -> np.ndarray:
    """Two orthonormal pure-harmonic vectors (cos and sin) of modal number n."""
    theta = 2 * np.pi * np.arange(m) / m
    amp = rng.normal(size=a)
    cos = (np.cos(n * theta)[:, None] * amp).ravel()
    sin = (np.sin(n * theta)[:, None] * amp).ravel()
    q, _ = np.linalg.qr(np.stack([cos, sin], axis=1))
    return q.T


def test_degenerate_pairs_mixed_at_random_keep_n_and_radial_fraction():
    m = 32
    freq, _, shapes = fe.bloch_spectrum(P, "beam", m).real_shapes()
    ref = modeid.identify_modes(freq, shapes, m=m, dofs_per_node=3, params=P)
    rng = np.random.default_rng(0)
    mixed = shapes.copy()
    for n in range(1, m // 2):
        idx = np.flatnonzero(ref.n == n)
        for pair in idx.reshape(-1, 2):
            rot, _ = np.linalg.qr(rng.normal(size=(2, 2)))
            mixed[pair] = rot @ shapes[pair]
    table = modeid.identify_modes(freq, mixed, m=m, dofs_per_node=3, params=P)
    np.testing.assert_array_equal(table.n, ref.n)
    np.testing.assert_array_equal(table.group, ref.group)
    np.testing.assert_allclose(table.radial_fraction, ref.radial_fraction, atol=1e-12)


def test_near_degenerate_modes_of_different_n_are_separated():
    # Modes n = 3 and n = 5 at frequencies 1e-9 apart, returned 45-degree mixed (as an
    # eigensolver may): without the node-shift de-mixing each vector is half n = 3, half
    # n = 5; with it both come out pure.
    m, a = 16, 2
    rng = np.random.default_rng(1)
    v3 = _pure_pair(m, a, 3, rng)[0]
    v5 = _pure_pair(m, a, 5, rng)[0]
    rot = np.array([[1.0, 1.0], [-1.0, 1.0]]) / np.sqrt(2.0)
    shapes = rot @ np.stack([v3, v5])
    freq = np.array([100.0, 100.0 * (1 + 1e-9)])
    raw = modeid.identify_modes(freq, shapes, m=m, dofs_per_node=a, cluster_rtol=0.0)
    assert np.all(raw.purity < 0.6)
    table = modeid.identify_modes(freq, shapes, m=m, dofs_per_node=a)
    assert sorted(table.n.tolist()) == [3, 5]
    assert np.all(table.purity > 1 - 1e-12)
    # The shapes are the unmixed vectors, up to sign.
    for i, v in zip(np.argsort(table.n), (v3, v5), strict=True):
        assert abs(abs(table.shapes[i] @ v) - 1) < 1e-12


def test_harmonic_power_folds_k_and_m_minus_k():
    m = 12
    theta = 2 * np.pi * np.arange(m) / m
    shapes = []
    for n in (0, 1, 5, 6):
        x = np.zeros((m, 3))
        x[:, 0] = np.cos(n * theta + 0.3)
        x[:, 2] = np.sin(n * theta)  # rotation DOF, scaled by rotation_scale
        shapes.append(x.ravel())
    power = modeid.harmonic_power(np.array(shapes), m=m, dofs_per_node=3, rotation_scale=0.5)
    assert power.shape == (4, 7)
    np.testing.assert_array_equal(np.argmax(power, axis=1), [0, 1, 5, 6])
    # Parseval: sum_k |X_k|^2 = m sum_j |x_j|^2, all in one folded bin.
    energy = m * np.array([(s.reshape(m, 3) ** 2 * [1, 1, 0.25]).sum() for s in shapes])
    np.testing.assert_allclose(power.sum(axis=1), energy, rtol=1e-12)
    np.testing.assert_allclose(power.max(axis=1), energy, rtol=1e-12)


def test_node_shift_eigenvalue_identifies_n():
    m = 16
    _, n, shapes = fe.bloch_spectrum(P, "truss", m).real_shapes()
    s = modeid.node_shift_matrix(m, 2)
    h = s + s.T
    for i in range(0, 2 * m, 5):
        mu = shapes[i] @ (h @ shapes[i]) / (shapes[i] @ shapes[i])
        np.testing.assert_allclose(mu, 2 * np.cos(2 * np.pi * n[i] / m), atol=1e-12)


def test_records_keys_order_and_ring_pairing():
    m = 16
    t = fe.solve_modes(P, "beamstring", m, mass="lumped").table
    records = t.to_records()
    assert len(records) == 3 * m
    assert all(set(r) == RECORD_KEYS for r in records)
    freqs = [r["freq_hz"] for r in records]
    assert freqs == sorted(freqs)
    ring = reference.ring_modes(P, m // 2).freq_hz
    for r in records:
        if r["group"] == "rotation":
            assert r["ring_freq_hz"] is None
        else:
            g = modeid.GROUP_NAMES.index(r["group"])
            assert r["ring_freq_hz"] == pytest.approx(ring[r["n"], g], rel=1e-14)
    assert {r["group"] for r in records} == set(modeid.GROUP_NAMES)
    no_params = modeid.identify_modes(t.freq_hz, t.shapes, m=m, dofs_per_node=3)
    assert all(r["ring_freq_hz"] is None for r in no_params.to_records())
    np.testing.assert_allclose(
        t.ring_ratio[t.group != "rotation"], (t.freq_hz / t.ring_freq_hz)[t.group != "rotation"]
    )


def test_doubling_errors_report_missing_and_truncated_modes():
    m = 16
    t = fe.solve_modes(P, "truss", m, solver="bloch").table
    assert t.complete and t.doubling_ok
    keep = np.ones(len(t), dtype=bool)
    keep[np.flatnonzero(t.n == 3)[0]] = False
    broken = modeid.identify_modes(t.freq_hz[keep], t.shapes[keep], m=m, dofs_per_node=2)
    assert not broken.complete
    # The ranks within n = 3 shift, so the shortfall shows in its upper group.
    assert broken.doubling_errors() == ["n=3 tangential: 1 modes, expected 2"]
    # The lowest 4 modes cut the n = 2 radial pair: allowed for the top mode only.
    low = modeid.identify_modes(t.freq_hz[:4], t.shapes[:4], m=m, dofs_per_node=2)
    assert low.doubling_ok
    np.testing.assert_array_equal(low.n, [0, 1, 1, 2])


@pytest.mark.parametrize(
    ("kwargs", "exc", "match"),
    [
        ({"m": 15}, ValueError, r"m \(number of belt elements\) must be an even integer"),
        ({"m": 16.0}, TypeError, r"must be an integer"),
        ({"dofs_per_node": 4}, ValueError, r"dofs_per_node must be 2 \(truss\) or 3"),
        ({"freq_hz": [1.0, np.nan]}, ValueError, r"freq_hz must be finite"),
        ({"shapes": np.zeros((2, 31))}, ValueError, r"shapes must have shape \(2, 32\)"),
        ({"cluster_rtol": -1.0}, ValueError, r"cluster_rtol must be >= 0"),
        ({"grouping": "size"}, ValueError, r"grouping must be one of \['branch', 'rank'\]"),
        ({"mass": np.eye(3)}, ValueError, r"mass must have shape \(32, 32\)"),
    ],
)
def test_identify_modes_errors(kwargs, exc, match):
    args = {"freq_hz": [1.0, 2.0], "shapes": np.eye(2, 32), "m": 16, "dofs_per_node": 2}
    args |= kwargs
    with pytest.raises(exc, match=match):
        modeid.identify_modes(args.pop("freq_hz"), args.pop("shapes"), **args)
