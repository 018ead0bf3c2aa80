"""The spinning FE twin (tyremjc.theory.spinning) against independent computations."""

from __future__ import annotations

import numpy as np
import pytest

from tyremjc.params import TyreParams
from tyremjc.theory import fe
from tyremjc.theory import rotating_ring
from tyremjc.theory import spinning


@pytest.fixture(scope="module")
def params():
    return TyreParams()


def test_at_rest_equals_the_lumped_fe_solver(params):
    # Omega = 0: the first-order gyroscopic solve must give the symmetric eigenproblem's
    # frequencies (scipy eigh of the same K, M); measured 3e-13 relative.
    rest = spinning.spinning_fe_modes(params, "beamstring", 32, 0.0)
    ref = fe.solve_modes(params, "beamstring", 32, mass="lumped", solver="dense")
    np.testing.assert_allclose(rest.freq_hz, np.sort(ref.freq_hz), rtol=1e-10)
    np.testing.assert_allclose(rest.freq_fixed_hz, rest.freq_hz, rtol=0)


def test_gyroscopic_matrix_is_skew_and_only_on_translations(params):
    g = spinning.gyroscopic_matrix(params, "beamstring", 16, 50.0)
    np.testing.assert_array_equal(g, -g.T)
    assert not g[2::3].any() and not g[:, 2::3].any()


def test_steady_expansion_is_the_n0_harmonic_balance(params):
    # Uniform radial expansion u: the n = 0 block of the circulant stiffness (independent:
    # a row sum of the assembled K over the radial DOFs) balances m Omega^2 (R + u).
    m, spin = 32, 150.0
    u = spinning.steady_expansion(params, "beamstring", m, spin)
    k = fe.stiffness_matrix(params, "beamstring", m)
    k00 = k[0, ::3].sum()  # force on node 0's radial DOF per unit uniform radial expansion
    mass = fe.mass_matrix(params, "beamstring", m, mass="lumped")[0, 0]
    expected = mass * spin**2 * params.radius / (k00 - mass * spin**2)
    np.testing.assert_allclose(u[::3], expected, rtol=1e-9)
    np.testing.assert_allclose(u[1::3], 0.0, atol=1e-12 * expected)


@pytest.mark.parametrize("speed_kmh", [50.0, 100.0, 200.0])
def test_split_against_the_rotating_ring(params, speed_kmh):
    # The forward/backward split (rotating frame) of the radial group, n = 2..8, at m = 128,
    # against the rotating ring (hoop share 0, as the linear belt). Measured: 0.04 % (n = 2)
    # to 1.28 % (n = 8) at every speed (the belt's discretisation and string model); the
    # issue asks 2 %.
    spin = speed_kmh / 3.6 / params.radius
    modes = spinning.spinning_fe_modes(params, "beamstring", 128, spin)
    ring = rotating_ring.rotating_ring_modes(params, spin, n_max=8)
    for n in range(2, 9):
        split = modes.find(n, "radial", "backward") - modes.find(n, "radial", "forward")
        ring_split = ring.freq_hz[n, 0, 1] - ring.freq_hz[n, 0, 0]
        assert split == pytest.approx(ring_split, rel=0.02), n


def test_fixed_frame_frequency_is_rotating_minus_n_omega(params):
    spin = 80.0
    modes = spinning.spinning_fe_modes(params, "beamstring", 32, spin)
    back = (modes.n > 0) & (modes.direction == "backward")
    fwd = (modes.n > 0) & (modes.direction == "forward")
    np.testing.assert_allclose(modes.omega_fixed[back], np.abs(modes.omega - modes.n * spin)[back])
    np.testing.assert_allclose(modes.omega_fixed[fwd], (modes.omega + modes.n * spin)[fwd])
    # Each pair n = 1..m/2-1 splits into one forward and one backward wave per group.
    for n in range(1, 16):
        assert np.sum(fwd & (modes.n == n)) == np.sum(back & (modes.n == n)) == 3


def test_backward_wave_stands_at_the_critical_speed(params):
    spin, n = spinning.fe_critical_speed(params, "beamstring", 64, n_max=20)
    assert spinning.backward_fixed_hz(params, "beamstring", 64, n, spin) == pytest.approx(
        0.0, abs=1e-6
    )
    # Independent: the full (not per-harmonic) solve at the critical spin has a backward
    # radial wave of that n whose rotating-frame frequency is n Omega.
    modes = spinning.spinning_fe_modes(params, "beamstring", 64, spin)
    f = modes.find(n, "radial", "backward")
    assert f == pytest.approx(n * spin / (2 * np.pi), rel=1e-9)
    # Below it, every backward radial wave is still seen from the axle at f > 0.
    for k in range(1, 21):
        assert spinning.backward_fixed_hz(params, "beamstring", 64, k, 0.95 * spin) > 0


def test_bad_spin_is_refused(params):
    with pytest.raises(ValueError, match="spin must be a finite angular speed"):
        spinning.spinning_fe_modes(params, "beamstring", 16, float("nan"))
