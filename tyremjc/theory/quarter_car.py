r"""The linear quarter car on a point-contact tyre: parameters, modes, FRFs, simulation.

Two degrees of freedom from static equilibrium, the body :math:`z_s` (``sprung_mass``
:math:`m_s`) on the suspension (:math:`k_s`, :math:`c_s`: ``suspension_stiffness``,
``suspension_damping``) over the wheel :math:`z_u` (unsprung mass :math:`m_u`: rim, belt and
hub), which meets the road height :math:`z_r` at one point through the tyre's vertical
stiffness :math:`k_t` and damping :math:`c_t`:

.. math::

    m_s \ddot z_s &= -k_s (z_s - z_u) - c_s (\dot z_s - \dot z_u), \\
    m_u \ddot z_u &= k_s (z_s - z_u) + c_s (\dot z_s - \dot z_u)
                    - k_t (z_u - z_r) - c_t (\dot z_u - \dot z_r).

The dynamic tyre force (road on tyre, up) is :math:`F = k_t (z_r - z_u) + c_t (\dot z_r -
\dot z_u)`; the static one is :math:`(m_s + m_u) g`. The closed-form FRFs
(:meth:`PointContactCar.frf`) solve the 2 x 2 dynamic stiffness
:math:`(K - \omega^2 M + i\omega C) Z = (k_t + i\omega c_t) Z_r e_u`; the time simulation
(:meth:`PointContactCar.simulate`) integrates the state space
:math:`x = (z_s, z_u, \dot z_s, \dot z_u)` with ``scipy.signal.lsim``: two independent
computations of the same system.

Spectra here are Welch estimates (Hann window, half overlap, linear detrend) and the
transfer H1 = S_uy / S_uu, for the random-road runs. :func:`free_modes` fits damped modes to
a free response (the matrix pencil method: Hua and Sarkar, IEEE Trans. ASSP 38 (1990)
814-824), to read resonances off a simulation.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import numpy.typing as npt
from scipy import signal

__all__ = ["STANDARD_GRAVITY", "PointContactCar", "QuarterCar", "free_modes", "transfer_h1"]

#: Standard gravity [m/s^2] (the rig's default).
STANDARD_GRAVITY = 9.81


def _check(name: str, value: object, *, low: float, high: float, closed: bool = False) -> float:
    """``value`` as a float in (low, high) ([low, high) when ``closed``), else a ValueError."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"{name} must be a real number, got {value!r}.")
    value = float(value)
    ok = math.isfinite(value) and (value >= low if closed else value > low) and value < high
    if not ok:
        raise ValueError(
            f"{name} must be in {'[' if closed else '('}{low:g}, {high:g}), got {value!r}."
        )
    return value


@dataclasses.dataclass(frozen=True, kw_only=True)
class QuarterCar:
    """A passenger-car quarter: body, suspension and the hub mass on the wheel (SI units).

    The tyre (its rim and belt masses, its stiffness) comes from the tyre model; the hub
    mass makes the unsprung mass up to about 40 kg with the 10 kg rim and the 7.2 kg belt
    of Table 1. The defaults carry 3.14 kN on the tyre: body 1.37 Hz, 30 % damped.

    Attributes:
        sprung_mass: Body mass m_s carried by this corner [kg], in (0, 5000).
        suspension_stiffness: Suspension spring rate at the wheel k_s [N/m], in (0, 1e7).
        suspension_damping: Damper rate at the wheel c_s [N s/m], in [0, 1e6).
        hub_mass: Hub, brake and upright mass on the wheel's axle, added to the rim [kg],
            in [0, 500).
    """

    sprung_mass: float = 280.0
    suspension_stiffness: float = 22e3
    suspension_damping: float = 1500.0
    hub_mass: float = 23.0

    def __post_init__(self) -> None:
        """Validates every field; each error names its field and range."""
        for name, low, high, closed in (
            ("sprung_mass", 0.0, 5000.0, False),
            ("suspension_stiffness", 0.0, 1e7, False),
            ("suspension_damping", 0.0, 1e6, True),
            ("hub_mass", 0.0, 500.0, True),
        ):
            value = _check(name, getattr(self, name), low=low, high=high, closed=closed)
            object.__setattr__(self, name, value)


@dataclasses.dataclass(frozen=True, kw_only=True)
class PointContactCar:
    """The classic 2-DOF quarter car on a point-contact tyre (module docstring).

    Attributes:
        car: Body mass and suspension (its ``hub_mass`` is counted in ``unsprung_mass``).
        unsprung_mass: Wheel mass m_u: rim, belt and hub [kg], > 0.
        tyre_stiffness: Vertical tyre stiffness k_t [N/m], > 0.
        tyre_damping: Vertical tyre damping c_t [N s/m], >= 0.
        gravity: Gravitational acceleration [m/s^2], > 0 (the static tyre force only).
    """

    car: QuarterCar
    unsprung_mass: float
    tyre_stiffness: float
    tyre_damping: float = 0.0
    gravity: float = STANDARD_GRAVITY

    def __post_init__(self) -> None:
        """Validates every field; each error names its field and range."""
        if not isinstance(self.car, QuarterCar):
            raise TypeError(f"car must be a QuarterCar, got {self.car!r}.")
        for name, closed in (
            ("unsprung_mass", False),
            ("tyre_stiffness", False),
            ("tyre_damping", True),
            ("gravity", False),
        ):
            value = _check(name, getattr(self, name), low=0.0, high=math.inf, closed=closed)
            object.__setattr__(self, name, value)

    @property
    def static_tyre_force(self) -> float:
        """The weight the tyre carries, (m_s + m_u) g [N]."""
        return (self.car.sprung_mass + self.unsprung_mass) * self.gravity

    def matrices(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Mass, damping and stiffness matrices (M, C, K), each (2, 2), DOFs (z_s, z_u)."""
        c = self.car
        ks, cs = c.suspension_stiffness, c.suspension_damping
        kt, ct = self.tyre_stiffness, self.tyre_damping
        mass = np.diag([c.sprung_mass, self.unsprung_mass])
        damping = np.array([[cs, -cs], [-cs, cs + ct]])
        stiffness = np.array([[ks, -ks], [-ks, ks + kt]])
        return mass, damping, stiffness

    def state_space(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(A, B, C, D): states (z_s, z_u, dz_s, dz_u), inputs (z_r, dz_r) [m, m/s].

        Outputs: body acceleration [m/s^2], dynamic tyre force [N], z_s, z_u [m].
        """
        mass, damping, stiffness = self.matrices()
        minv = np.linalg.inv(mass)
        kt, ct = self.tyre_stiffness, self.tyre_damping
        a = np.block([[np.zeros((2, 2)), np.eye(2)], [-minv @ stiffness, -minv @ damping]])
        b = np.zeros((4, 2))
        b[3] = [kt / self.unsprung_mass, ct / self.unsprung_mass]
        c = np.zeros((4, 4))
        d = np.zeros((4, 2))
        c[0] = a[2]
        c[1] = [0.0, -kt, 0.0, -ct]
        d[1] = [kt, ct]
        c[2, 0] = c[3, 1] = 1.0
        return a, b, c, d

    def modes(self) -> tuple[np.ndarray, np.ndarray]:
        """Natural frequencies |s| / 2 pi [Hz] and damping ratios [-], (body, wheel hop)."""
        poles = np.linalg.eigvals(self.state_space()[0])
        poles = poles[poles.imag > 0] if np.sum(poles.imag > 0) == 2 else poles[:2]
        poles = poles[np.argsort(np.abs(poles))]
        return np.abs(poles) / (2 * np.pi), -poles.real / np.abs(poles)

    def frf(self, freq_hz: npt.ArrayLike) -> dict[str, np.ndarray]:
        """Closed-form FRFs from the road height, complex, the shape of ``freq_hz``.

        Returns:
            ``body_accel`` [m/s^2 per m], ``tyre_force`` [N/m], ``body`` and ``wheel``
            displacements [m/m].
        """
        shape = np.shape(freq_hz)
        w = 2 * np.pi * np.atleast_1d(np.asarray(freq_hz, dtype=float)).ravel()
        mass, damping, stiffness = self.matrices()
        kt = self.tyre_stiffness + 1j * w * self.tyre_damping
        dyn = stiffness[None] - w[:, None, None] ** 2 * mass[None] + 1j * w[:, None, None] * damping
        rhs = np.zeros((w.size, 2, 1), dtype=complex)
        rhs[:, 1, 0] = kt
        z = np.linalg.solve(dyn, rhs)[..., 0]
        zs, zu = z[:, 0], z[:, 1]
        out = {"body_accel": -(w**2) * zs, "tyre_force": kt * (1 - zu), "body": zs, "wheel": zu}
        return {k: v.reshape(shape) for k, v in out.items()}

    def simulate(self, time: npt.ArrayLike, road: npt.ArrayLike) -> dict[str, np.ndarray]:
        """Response from rest (static equilibrium) to the road height under the wheel.

        Args:
            time: Uniformly spaced sample times, (k,) [s].
            road: Road height z_r at the wheel at those times, (k,) [m] (its rate by
                central differences).

        Returns:
            ``body_accel`` [m/s^2], ``tyre_force`` (dynamic) [N], ``body``, ``wheel`` [m],
            each (k,).
        """
        t = np.asarray(time, dtype=float)
        zr = np.asarray(road, dtype=float)
        if t.ndim != 1 or t.shape != zr.shape or t.size < 3:
            raise ValueError("time and road must be 1-D arrays of the same length (>= 3).")
        u = np.column_stack([zr, np.gradient(zr, t)])
        _, y, _ = signal.lsim(signal.StateSpace(*self.state_space()), u, t - t[0])
        return {"body_accel": y[:, 0], "tyre_force": y[:, 1], "body": y[:, 2], "wheel": y[:, 3]}


def transfer_h1(
    u: npt.ArrayLike, y: npt.ArrayLike, fs: float, nperseg: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """H1 transfer estimate from u to y, S_uy / S_uu (Welch, Hann, half overlap, detrended).

    Args:
        u: Input series, (k,).
        y: Output series, (k,).
        fs: Sampling rate [Hz].
        nperseg: Samples per Welch segment.

    Returns:
        (frequencies [Hz], H1 (complex), coherence [-]).
    """
    kw = dict(fs=fs, nperseg=nperseg, detrend="linear")
    f, suu = signal.welch(u, **kw)
    _, suy = signal.csd(u, y, **kw)
    _, coh = signal.coherence(u, y, **kw)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where(suu > 0, suy / suu, np.nan)
    return f, h, coh


def free_modes(t: npt.ArrayLike, y: npt.ArrayLike, n_modes: int) -> tuple[np.ndarray, np.ndarray]:
    """Damped modes of a free response by the matrix pencil (module docstring).

    The response is modelled as a constant plus ``n_modes`` damped cosines; the pencil
    order is 2 n_modes + 1 and the signal's pencil parameter is a third of its length. Of
    the oscillating poles, the ``n_modes`` with the largest amplitudes (a least-squares fit
    of the poles' exponentials to y) are kept.

    Args:
        t: Uniformly spaced times, (k,) [s].
        y: The free response, (k,).
        n_modes: Number of oscillating modes to fit.

    Returns:
        (natural frequencies |s| / 2 pi [Hz], damping ratios [-]), ascending frequency; the
        oscillating poles only (fewer than n_modes if the fit finds fewer).
    """
    t = np.asarray(t, dtype=float)
    y = np.asarray(y, dtype=float)
    dt = float(np.mean(np.diff(t)))
    n = y.size
    pencil = n // 3
    hankel = np.lib.stride_tricks.sliding_window_view(y, pencil + 1)
    _, _, vh = np.linalg.svd(hankel, full_matrices=False)
    order = 2 * n_modes + 1
    v = vh[:order].conj().T
    v1, v2 = v[:-1], v[1:]
    z = np.linalg.eigvals(np.linalg.pinv(v1) @ v2)
    z = z.astype(complex)
    basis = z[None, :] ** np.arange(n)[:, None]
    amp = np.abs(np.linalg.lstsq(basis, y.astype(complex), rcond=None)[0])
    s = np.log(z) / dt
    keep = np.flatnonzero(s.imag > 1e-6)
    keep = keep[np.argsort(-amp[keep])][:n_modes]
    s = s[keep][np.argsort(np.abs(s[keep]))]
    return np.abs(s) / (2 * np.pi), -s.real / np.abs(s)
