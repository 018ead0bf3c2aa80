"""ISO 8608 road synthesis and the (1 - cos) bump (tyremjc.theory.roads)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from tyremjc.theory import roads


@pytest.fixture(scope="module")
def long_road():
    # 4 km at 20 mm: Welch segments of 164 m resolve n = 0.05 cycles/m.
    return roads.iso8608_profile("B", length=4000.0, spacing=0.02, seed=1)


@pytest.mark.parametrize(("lo", "hi"), [(0.05, 0.5), (0.5, 2.0), (2.0, 8.0)])
def test_welch_psd_matches_the_standard(long_road, lo, hi):
    # Welch PSD of the synthesised class B road over Gd(n) of ISO 8608, band means:
    # measured within 1.0 % (seeds 0-3, these bands); 3 % allowed.
    _, z = long_road
    f, p = signal.welch(z, fs=1 / 0.02, nperseg=8192)
    band = (f >= lo) & (f < hi)
    ratio = np.mean(p[band] / roads.iso8608_psd(f[band], "B"))
    assert ratio == pytest.approx(1.0, abs=0.03)


def test_variance_is_the_sum_of_the_components(long_road):
    # sum of cosines: var = sum Gd(n_k) dn over the grid's frequencies in the band
    # (measured 3.5e-6 relative: the grid is cut by one sample).
    x, z = long_road
    n_grid = x.size + 1
    dn = 1.0 / (n_grid * 0.02)
    n = dn * np.arange(1, n_grid // 2 + 1)
    n = n[(n >= 0.01 * (1 - 1e-12)) & (n <= 10.0)]
    assert np.var(z) == pytest.approx(np.sum(roads.iso8608_psd(n, "B")) * dn, rel=1e-5)


def test_classes_scale_by_four_in_psd():
    _, zb = roads.iso8608_profile("B", length=50.0, spacing=0.01, seed=3)
    _, zc = roads.iso8608_profile("c", length=50.0, spacing=0.01, seed=3)
    np.testing.assert_allclose(zc, 2.0 * zb, rtol=1e-12, atol=1e-15)
    assert roads.ISO8608_GD0["B"] == 64e-6 and roads.ISO8608_GD0["C"] == 256e-6


def test_seed_makes_the_road():
    a = roads.iso8608_profile("B", length=20.0, spacing=0.01, seed=5)[1]
    b = roads.iso8608_profile("B", length=20.0, spacing=0.01, seed=5)[1]
    c = roads.iso8608_profile("B", length=20.0, spacing=0.01, seed=6)[1]
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)


def test_cosine_bump_shape():
    x = np.linspace(0.0, 1.0, 10001)
    z = roads.cosine_bump(x, height=0.01, length=0.05, x0=0.4)
    assert z.max() == pytest.approx(0.01, rel=1e-6)
    assert x[np.argmax(z)] == pytest.approx(0.425, abs=1e-4)
    assert np.all(z[(x < 0.4) | (x > 0.45)] == 0.0)
    # area of a (1 - cos) bump: h L / 2
    assert np.trapezoid(z, x) == pytest.approx(0.01 * 0.05 / 2, rel=1e-4)


@pytest.mark.parametrize(
    ("kwargs", "error", "pattern"),
    [
        ({"road_class": "Z"}, ValueError, r"road_class must be one of \['A', 'B'"),
        ({"seed": -1}, ValueError, r"seed must be an integer in \[0, inf\)"),
        ({"seed": 1.5}, ValueError, r"seed must be an integer in \[0, inf\)"),
        ({"band": (2.0, 1.0)}, ValueError, r"band must be \(n_min, n_max\)"),
        ({"spacing": 0.1}, ValueError, r"band\[1\] \(10 cycles/m\) must be at most"),
        ({"length": 0.0}, ValueError, r"length must be in \(0, inf\)"),
    ],
)
def test_bad_inputs_name_the_parameter(kwargs, error, pattern):
    args = {"road_class": "B", "length": 10.0, "spacing": 0.01, "seed": 0} | kwargs
    with pytest.raises(error, match=pattern):
        roads.iso8608_profile(args.pop("road_class"), **args)
