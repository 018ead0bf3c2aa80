"""The point-contact quarter car (tyremjc.theory.quarter_car): time simulation vs FRF."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from tyremjc.theory.quarter_car import PointContactCar
from tyremjc.theory.quarter_car import QuarterCar
from tyremjc.theory.quarter_car import free_modes

# lsim (first-order hold) over 50 samples per period plus the road's rate by central
# differences, against the closed form: measured at most 0.24 % (150 Hz, body accel).
_SINE_RTOL = 6e-3


@pytest.fixture(scope="module")
def car():
    return PointContactCar(
        car=QuarterCar(), unsprung_mass=40.2, tyre_stiffness=4.56e5, tyre_damping=300.0
    )


@pytest.mark.parametrize("freq", [0.7, 1.4, 5.0, 17.0, 50.0, 150.0])
def test_time_simulation_matches_the_closed_form_frf(car, freq):
    dt = min(1e-3, 1.0 / (50 * freq))
    t = np.arange(0.0, max(10, int(4 * freq)) / freq + 3.0, dt)
    amplitude = 1e-3
    out = car.simulate(t, amplitude * np.sin(2 * np.pi * freq * t))
    last = t > t[-1] - 3.0 / freq  # steady state: three periods at the end
    phase = 2 * np.pi * freq * t[last]
    basis = np.column_stack([np.sin(phase), np.cos(phase)])
    closed = car.frf(freq)
    for key in ("tyre_force", "body_accel"):
        (s, c), *_ = np.linalg.lstsq(basis, out[key][last], rcond=None)
        measured = (s + 1j * c) / amplitude
        assert abs(measured / closed[key] - 1) < _SINE_RTOL, key


def test_frf_limits(car):
    low, high = car.frf([1e-4, 1e5])["tyre_force"]
    assert abs(low) < 1e-3 * car.tyre_stiffness  # the wheel follows a slow road
    # far above wheel hop the wheel stands still: F = (k_t + i w c_t) z_r
    assert high == pytest.approx(car.tyre_stiffness + 2j * np.pi * 1e5 * 300.0, rel=1e-3)


def test_free_response_modes_are_the_eigenvalues(car):
    a, b, c, d = car.state_space()
    t = np.arange(0.0, 1.5, 3e-3)
    _, y, _ = signal.lsim((a, b[:, :1], c, d[:, :1]), np.zeros(t.size), t, X0=[0.01, 0, 0, 0])
    freq, zeta = free_modes(t, y[:, 2] + 1e-3, 2)  # an offset, as a simulated signal has
    want_f, want_z = car.modes()
    np.testing.assert_allclose(freq, want_f, rtol=1e-6)
    np.testing.assert_allclose(zeta, want_z, rtol=1e-5)
    assert 1.0 < want_f[0] < 1.6 and 12.0 < want_f[1] < 20.0  # body and wheel hop


def test_static_tyre_force_is_the_weight(car):
    assert car.static_tyre_force == pytest.approx((280.0 + 40.2) * 9.81)


@pytest.mark.parametrize(
    ("changes", "pattern"),
    [
        ({"sprung_mass": 0.0}, r"sprung_mass must be in \(0, 5000\)"),
        ({"suspension_stiffness": -1.0}, r"suspension_stiffness must be in \(0, 1e\+07\)"),
        ({"suspension_damping": -1.0}, r"suspension_damping must be in \[0, 1e\+06\)"),
        ({"hub_mass": float("nan")}, r"hub_mass must be in \[0, 500\)"),
    ],
)
def test_bad_car_names_the_field(changes, pattern):
    with pytest.raises(ValueError, match=pattern):
        QuarterCar(**changes)


def test_bad_point_car_names_the_field():
    with pytest.raises(ValueError, match=r"tyre_stiffness must be in \(0, inf\)"):
        PointContactCar(car=QuarterCar(), unsprung_mass=40.0, tyre_stiffness=0.0)
    with pytest.raises(TypeError, match=r"car must be a QuarterCar"):
        PointContactCar(car=None, unsprung_mass=40.0, tyre_stiffness=1e5)
