r"""The ring of eq. 3 spinning at a constant speed: travelling waves and the critical speed.

The belt of :mod:`tyremjc.theory.ring` turns with the rim at :math:`\Omega \ge 0` [rad/s],
towards increasing :math:`\theta`. In the rim frame its kinetic energy per length,
:math:`\tfrac{\mu}{2}[(\dot u_r - \Omega u_\theta)^2 + (\dot u_\theta + \Omega(R + u_r))^2]`,
adds Coriolis coupling, centrifugal softening :math:`-\mu\Omega^2 I` and the steady load
:math:`\mu\Omega^2R`, of which a share :math:`\chi` (``hoop_share``) is carried as hoop
tension: :math:`N \to N + \chi\mu\Omega^2R` (N = P0 b, a tension per length). Eq. 3's N
terms are the Green-strain tension stiffness :math:`(N/R)P_n`,
:math:`P_n = [[n^2+1, 2n], [2n, n^2+1]]`, less :math:`(N/R)I`; for the hoop tension that
:math:`I` part is the centrifugal softening, counted once:

.. math::

    K_n(\Omega) = S_n(N + \chi\mu\Omega^2R) - (1-\chi)\mu\Omega^2 I
                = S_n(N) + \chi\mu\Omega^2 P_n - \mu\Omega^2 I,
    \qquad S_n = -[[C_1, C_2], [C_2, C_4]].

With :math:`u_r = A\cos(n\theta - \lambda t)`, :math:`u_\theta = B\sin(n\theta - \lambda t)`,
per n: :math:`[K_n(\Omega) + 2\mu\Omega\lambda J - \mu\lambda^2 I](A, B)^T = 0`,
:math:`J = [[0, 1], [1, 0]]`. Its four real roots, sorted, are the backward tangential,
backward radial, forward radial and forward tangential waves (**forward**: towards
:math:`+\theta`, with the rotation). Rim frame :math:`f = \pm\lambda/2\pi` (+ forward);
axle frame (:math:`\theta_{fixed} = \theta + \Omega t`) :math:`f_{fixed} = f \pm n\Omega/2\pi`
(+ forward, - backward), signed. The **critical speed** is the lowest :math:`\Omega` with a
backward radial :math:`f_{fixed} = 0`, where :math:`\det[S_n - (1-\chi)\mu\Omega^2P_n] = 0`.
``hoop_share = 0`` is the linear MuJoCo belt (tendons linear in the joint coordinates: no
stress stiffening), 1 the classical ring. Derivation and numbers:
``docs/rotating_ring.md``. Imports numpy, scipy and the ring module only (never mujoco).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np
from scipy import optimize

from tyremjc.params import TyreParams
from tyremjc.theory.ring import GROUPS
from tyremjc.theory.ring import ring_coefficients
from tyremjc.theory.ring import ring_modes

__all__ = [
    "DIRECTIONS",
    "CriticalSpeed",
    "RotatingRingModes",
    "critical_speed",
    "inextensible_critical_spin",
    "inextensible_rotating_frequency_hz",
    "membrane_hoop_share",
    "rotating_ring_modes",
]

DIRECTIONS = ("forward", "backward")
_MPS_TO_KMH = 3.6
# Grid intervals of the bracketing scan in critical_speed (7 rad/s wide for Table 1).
_SCAN_INTERVALS = 512
# Largest |imaginary part| of a scaled quartic root still taken as real before polishing.
_IMAG_TOL = 1e-6
_EPS = float(np.finfo(float).eps)


def _check_range(name: str, value: object, high: float, valid: str) -> float:
    """``value`` as a float in [0, high]; an error naming ``name`` and ``valid`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise TypeError(f"{name} must be a real number in {valid}, got {value!r}.")
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, in {valid}, got {value!r}.")
    if not 0.0 <= value <= high:
        raise ValueError(f"{name} must be in {valid}, got {value!r}.")
    return value


def _check_spin(spin: object, name: str = "spin") -> float:
    return _check_range(name, spin, math.inf, "[0, inf) rad/s")


def _check_share(hoop_share: object) -> float:
    return _check_range("hoop_share", hoop_share, 1.0, "[0, 1]")


def _check_n_max(n_max: object, minimum: int) -> int:
    if isinstance(n_max, bool) or not isinstance(n_max, int | np.integer):
        raise TypeError(f"n_max must be an integer >= {minimum}, got {n_max!r}.")
    if n_max < minimum:
        raise ValueError(f"n_max must be >= {minimum}, got {n_max}.")
    return int(n_max)


def _stiffness(
    params: TyreParams, n: np.ndarray, spin: float, hoop_share: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """K_n(spin) / mu entries (k11, k12, k22), each of the shape of n [rad^2/s^2]."""
    mu = params.mass_per_length
    # Added pretension Delta N = chi mu Omega^2 R, entered as the equivalent inflation
    # pressure Delta N / b so that eq. 3's coefficients come from ring_coefficients alone.
    added = hoop_share * mu * spin**2 * params.radius / params.width
    c1, c2, c4 = ring_coefficients(params.replace(pressure=params.pressure + added), n)
    soft = (1.0 - hoop_share) * spin**2
    return -c1 / mu - soft, -c2 / mu, -c4 / mu - soft


def _wave_roots(
    k11: np.ndarray, k12: np.ndarray, k22: np.ndarray, spin: float | np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Signed roots of det(K + 2 spin lam J - lam^2 I) = 0 (K per mu), ascending.

    ``k11``, ``k12``, ``k22`` are 1-D (or scalars) [rad^2/s^2]; ``spin`` a scalar or one
    value per row [rad/s].

    Returns:
        (roots, stable): roots of shape (len(k11), 4) [rad/s], and a boolean mask, True
        where all four are real. Rows with zero wave number (k12 = 0) come back as +-sqrt of
        the biquadratic roots.
    """
    k11, k12, k22 = (np.atleast_1d(np.asarray(a, dtype=float)) for a in (k11, k12, k22))
    spin = np.broadcast_to(np.asarray(spin, dtype=float), k11.shape)
    # Quartic lam^4 - (k11 + k22 + 4 spin^2) lam^2 - 4 spin k12 lam + det K = 0, scaled by
    # lam = sigma x with sigma^2 = k11 + k22 + 4 spin^2 so that its coefficients are O(1).
    sigma2 = k11 + k22 + 4.0 * spin**2
    sigma = np.sqrt(np.abs(sigma2))
    sigma = np.where(sigma > 0, sigma, 1.0)
    t11, t12, t22, w = k11 / sigma**2, k12 / sigma**2, k22 / sigma**2, spin / sigma
    a2 = t11 + t22 + 4.0 * w**2
    a1 = 4.0 * w * t12
    a0 = t11 * t22 - t12**2
    companion = np.zeros(k11.shape + (4, 4))
    companion[:, 0, 1], companion[:, 0, 2], companion[:, 0, 3] = a2, a1, -a0
    companion[:, 1, 0] = companion[:, 2, 1] = companion[:, 3, 2] = 1.0
    x = np.linalg.eigvals(companion)
    real = np.all(np.abs(x.imag) <= _IMAG_TOL, axis=1)
    x = x.real
    for _ in range(3):  # Newton on the determinant itself: machine-precision roots
        m12 = t12[:, None] + 2.0 * w[:, None] * x
        d11, d22 = t11[:, None] - x**2, t22[:, None] - x**2
        f = d11 * d22 - m12**2
        df = -2.0 * x * (d11 + d22) - 4.0 * w[:, None] * m12
        x = x - np.divide(f, df, out=np.zeros_like(f), where=df != 0)
    # Zero wave number: lam^2 = the two roots of y^2 - a2 y + a0 = 0, in stable form.
    biquad = k12 == 0
    if np.any(biquad):
        half = 0.5 * a2[biquad]
        disc = half**2 - a0[biquad]
        y_hi = half + np.sqrt(np.clip(disc, 0.0, None))
        y_lo = np.divide(a0[biquad], y_hi, out=np.zeros_like(y_hi), where=y_hi > 0)
        ok = (disc >= 0) & (y_lo >= 0)
        lo, hi = np.sqrt(np.clip(y_lo, 0, None)), np.sqrt(np.clip(y_hi, 0, None))
        x[biquad] = np.stack([-hi, -lo, lo, hi], axis=1)
        real[biquad] = ok
    stable = real & (sigma2 > 0)
    return np.sort(x, axis=1) * sigma[:, None], stable


def _shapes(
    k11: np.ndarray, k12: np.ndarray, k22: np.ndarray, spin: float, lam: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Null vectors (A, B) of K + 2 spin lam J - lam^2 I, max(|A|, |B|) = 1, larger > 0."""
    m12 = k12 + 2.0 * spin * lam
    row1 = np.stack([k11 - lam**2, m12], axis=-1)
    row2 = np.stack([m12, k22 - lam**2], axis=-1)
    use1 = np.linalg.norm(row1, axis=-1) >= np.linalg.norm(row2, axis=-1)
    row = np.where(use1[..., None], row1, row2)
    a, b = row[..., 1], -row[..., 0]  # the null vector of a row (p, q) is (q, -p)
    scale = np.maximum(np.abs(a), np.abs(b))
    sign = np.where(np.abs(a) >= np.abs(b), np.sign(a), np.sign(b))
    sign[sign == 0] = 1.0
    return a / scale * sign, b / scale * sign


@dataclasses.dataclass(frozen=True)
class RotatingRingModes:
    """Travelling waves of the spinning ring for n = 0..n_max, both groups and directions.

    Arrays are indexed ``[n, group, direction]``: group 0 radial (lower root), 1
    tangential; direction 0 forward (travels with the rotation in the rim frame), 1
    backward. For n = 0 both direction slots hold the same mode (direction "none").

    Attributes:
        n: Wave numbers, shape (n_max + 1,) [-].
        spin: Rim angular speed Omega [rad/s].
        hoop_share: Share of the centrifugal hoop tension carried as pretension [-].
        freq_hz: Rim-frame frequency, +lambda / 2 pi (forward), -lambda / 2 pi (backward),
            shape (n_max + 1, 2, 2) [Hz]. Positive unless the wave has reversed in the rim
            frame (n = 1 forward radial above about 2 pi f_1 rad/s).
        freq_fixed_hz: Axle-frame frequency, freq_hz + n Omega / 2 pi (forward) and
            freq_hz - n Omega / 2 pi (backward), same shape [Hz]. Signed: a negative
            backward entry is a wave swept forward past the axle (above its critical
            speed); the axle measures the absolute value.
        ring_freq_hz: The Omega = 0 ring frequency of each (n, group) from
            :func:`~tyremjc.theory.ring.ring_modes`, shape (n_max + 1, 2) [Hz].
        radial_amplitude: A of u_r = A cos(n theta -+ 2 pi f t) (- forward, + backward),
            max(|A|, |B|) = 1, shape (n_max + 1, 2, 2) [-].
        tangential_amplitude: B of u_theta = B sin(n theta -+ 2 pi f t), same shape [-].
    """

    n: np.ndarray
    spin: float
    hoop_share: float
    freq_hz: np.ndarray
    freq_fixed_hz: np.ndarray
    ring_freq_hz: np.ndarray
    radial_amplitude: np.ndarray
    tangential_amplitude: np.ndarray

    @property
    def split_hz(self) -> np.ndarray:
        """Rim-frame split f_backward - f_forward, shape (n_max + 1, 2) [Hz]."""
        return self.freq_hz[:, :, 1] - self.freq_hz[:, :, 0]

    def to_records(self) -> list[dict[str, float | int | str]]:
        """Returns JSON-ready records, one per (n, group, direction), n = 0 once per group.

        Keys: n, group, direction (the wave's label: "forward", "backward", or "none" for
        n = 0), spin_rad_s, hoop_share, freq_hz and freq_fixed_hz (signed, rim and axle
        frame), abs_freq_hz and abs_freq_fixed_hz, rim_direction and fixed_direction (the
        travel seen in that frame: "forward", "backward", "standing", or "none" for n = 0),
        ring_freq_hz, radial_amplitude, tangential_amplitude.
        """

        def travel(d: int, f: float, n: int) -> str:
            if n == 0:
                return "none"
            if f == 0:
                return "standing"
            return DIRECTIONS[d] if f > 0 else DIRECTIONS[1 - d]

        records = []
        for i, n in enumerate(self.n):
            for g, group in enumerate(GROUPS):
                for d, direction in enumerate(DIRECTIONS if n > 0 else ("none",)):
                    rim = float(self.freq_hz[i, g, d])
                    fixed = float(self.freq_fixed_hz[i, g, d])
                    records.append(
                        {
                            "n": int(n),
                            "group": group,
                            "direction": direction,
                            "spin_rad_s": float(self.spin),
                            "hoop_share": float(self.hoop_share),
                            "freq_hz": rim,
                            "freq_fixed_hz": fixed,
                            "abs_freq_hz": abs(rim),
                            "abs_freq_fixed_hz": abs(fixed),
                            "rim_direction": travel(d, rim, int(n)),
                            "fixed_direction": travel(d, fixed, int(n)),
                            "ring_freq_hz": float(self.ring_freq_hz[i, g]),
                            "radial_amplitude": float(self.radial_amplitude[i, g, d]),
                            "tangential_amplitude": float(self.tangential_amplitude[i, g, d]),
                        }
                    )
        return records


def rotating_ring_modes(
    params: TyreParams, spin: float, *, n_max: int = 30, hoop_share: float = 0.0
) -> RotatingRingModes:
    """Solves the spinning ring's quadratic eigenproblem for n = 0..n_max.

    The quartic det[K_n + 2 mu spin lam J - mu lam^2 I] = 0 is solved per n by the
    companion matrix and polished by Newton's method on the determinant; n = 0 (no
    coupling term) is solved as a biquadratic. At spin = 0 the result is
    :func:`~tyremjc.theory.ring.ring_modes` in both directions.

    Args:
        params: Tyre parameters.
        spin: Rim angular speed Omega [rad/s], finite, >= 0; the road speed is spin R.
        n_max: Highest wave number [-], >= 0.
        hoop_share: Share of the centrifugal hoop tension mu spin^2 R^2 carried as added
            pretension [-], in [0, 1]: 0 for the linear MuJoCo belt, 1 for the classical
            rotating ring (see the module docstring).

    Returns:
        The rim-frame and axle-frame frequencies and wave shapes.

    Raises:
        ValueError: For a spin, n_max or hoop_share outside its range, or if the ring is
            unstable at this spin (complex roots; e.g. n = 0 once
            (1 - hoop_share) mu spin^2 > k_theta).
        TypeError: For a non-numeric spin, hoop_share or n_max.
    """
    spin = _check_spin(spin)
    n_max = _check_n_max(n_max, 0)
    hoop_share = _check_share(hoop_share)
    n = np.arange(n_max + 1)
    ring_freq = ring_modes(params, n_max).freq_hz
    k11, k12, k22 = _stiffness(params, n, spin, hoop_share)
    roots, stable = _wave_roots(k11, k12, k22, spin)
    if not np.all(stable):
        raise ValueError(
            f"the spinning ring is unstable at spin = {spin!r} rad/s (hoop_share = "
            f"{hoop_share!r}) for n = {n[~stable].tolist()}; lower spin or raise hoop_share."
        )
    # [n, group, direction] from the sorted roots: backward tangential, backward radial,
    # forward radial, forward tangential (the order at spin = 0, kept by continuity).
    lam = np.stack(
        [np.stack([roots[:, 2], roots[:, 1]], -1), np.stack([roots[:, 3], roots[:, 0]], -1)],
        axis=1,
    )
    amp_a, amp_b = _shapes(k11[:, None, None], k12[:, None, None], k22[:, None, None], spin, lam)
    sign = np.array([1.0, -1.0])  # forward f = +lambda / 2 pi, backward f = -lambda / 2 pi
    freq = lam * sign / (2.0 * np.pi)
    shift = n[:, None, None] * spin / (2.0 * np.pi) * sign
    return RotatingRingModes(
        n=n,
        spin=spin,
        hoop_share=hoop_share,
        freq_hz=freq,
        freq_fixed_hz=freq + shift,
        ring_freq_hz=ring_freq,
        radial_amplitude=amp_a,
        tangential_amplitude=amp_b,
    )


@dataclasses.dataclass(frozen=True)
class CriticalSpeed:
    """Lowest spin at which a backward radial wave stands still in the axle frame.

    Attributes:
        spin_rad_s: Critical rim angular speed Omega_c [rad/s].
        speed_mps: Belt (road) speed Omega_c R [m/s].
        n: Wave number of the standing wave [-].
        hoop_share: Share of the centrifugal hoop tension carried as pretension [-].
        spin_by_n: Critical spin of each wave number n = 1..n_max, NaN where none was found
            below max_spin, shape (n_max,) [rad/s].
    """

    spin_rad_s: float
    speed_mps: float
    n: int
    hoop_share: float
    spin_by_n: np.ndarray

    @property
    def speed_kmh(self) -> float:
        """Critical speed in km/h [km/h]."""
        return self.speed_mps * _MPS_TO_KMH


def _backward_fixed(params: TyreParams, n: int, spin: float, hoop_share: float) -> float:
    """Axle-frame angular frequency of the backward radial wave n (signed) [rad/s]."""
    k11, k12, k22 = _stiffness(params, np.array([n]), spin, hoop_share)
    roots, stable = _wave_roots(k11, k12, k22, spin)
    return float(-roots[0, 1] - n * spin) if stable[0] else math.nan


def critical_speed(
    params: TyreParams,
    *,
    n_max: int = 60,
    hoop_share: float = 0.0,
    max_spin: float | None = None,
) -> CriticalSpeed | None:
    """Finds the critical (standing-wave) speed of the spinning ring.

    For each n = 1..n_max the axle-frame frequency of the backward radial wave,
    f - n Omega / 2 pi, is evaluated on a grid of 512 intervals over [0, max_spin]; the
    first sign change is refined by :func:`scipy.optimize.brentq` (to 4 eps relative). A
    wave number whose ring turns unstable before its sign change has no critical speed;
    a wave that dips below zero and back within one interval would be missed. Stability
    is checked per n: check other n with :func:`rotating_ring_modes` at the result.

    Args:
        params: Tyre parameters.
        n_max: Highest wave number searched [-], >= 1.
        hoop_share: Share of the centrifugal hoop tension carried as pretension [-], in
            [0, 1].
        max_spin: Upper end of the search [rad/s], > 0. Default: sqrt(K / mu) / R, the
            spin at which the belt moves at its membrane wave speed.

    Returns:
        The lowest critical speed over n, or None if no backward radial wave reaches zero
        axle-frame frequency below max_spin (e.g. hoop_share = 1 for Table 1).

    Raises:
        ValueError: For n_max, hoop_share or max_spin outside its range.
        TypeError: For a non-numeric argument.
    """
    n_max = _check_n_max(n_max, 1)
    hoop_share = _check_share(hoop_share)
    if max_spin is None:
        max_spin = math.sqrt(params.membrane_stiffness / params.mass_per_length) / params.radius
    if _check_range("max_spin", max_spin, math.inf, "(0, inf) rad/s") == 0:
        raise ValueError("max_spin must be in (0, inf) rad/s, got 0.0.")
    n = np.arange(1, n_max + 1)
    grid = np.linspace(0.0, max_spin, _SCAN_INTERVALS + 1)
    # K_n is affine in spin^2 (eq. 3 is linear in the pressure), so the scan interpolates
    # between spin 0 and max_spin (rounding ~eps |K|); brentq evaluates it exactly.
    t = (grid / max_spin)[:, None] ** 2
    k = [
        (lo + t * (hi - lo)).ravel()
        for lo, hi in zip(
            _stiffness(params, n, 0.0, hoop_share),
            _stiffness(params, n, max_spin, hoop_share),
            strict=True,
        )
    ]
    spin = np.repeat(grid, n_max)
    roots, stable = _wave_roots(*k, spin)
    fixed = np.where(stable, -roots[:, 1] - np.tile(n, grid.size) * spin, np.nan)
    fixed = fixed.reshape(grid.size, n_max)
    spins = np.full(n_max, np.nan)
    for j, nj in enumerate(n):
        # First sign change before the first unstable grid point (NaN as -inf).
        column = np.where(np.isnan(fixed[:, j]), -np.inf, fixed[:, j])
        i = int(np.argmax(column <= 0))
        if i == 0 or not np.isfinite(column[i]):
            continue

        def backward(s: float, nj: int = int(nj)) -> float:
            return _backward_fixed(params, nj, s, hoop_share)

        a, b = grid[i - 1], grid[i]
        fa, fb = backward(a), backward(b)
        if not fa > 0 > fb:  # the scan's rounding put a root on a grid point (or NaN)
            if np.isfinite(fa) and np.isfinite(fb):
                spins[j] = a if abs(fa) <= abs(fb) else b
            continue
        spins[j] = optimize.brentq(backward, a, b, xtol=_EPS * b, rtol=4 * _EPS)
    if np.all(np.isnan(spins)):
        return None
    j = int(np.nanargmin(spins))
    return CriticalSpeed(
        spin_rad_s=float(spins[j]),
        speed_mps=float(spins[j] * params.radius),
        n=int(n[j]),
        hoop_share=hoop_share,
        spin_by_n=spins,
    )


def _inextensible_q(params: TyreParams, n: np.ndarray) -> np.ndarray:
    """Q_n: the quadratic form of S_n on (A, B) = (-n, 1), eq. 3 with u_theta' = -u_r."""
    radius = params.radius
    return (
        params.bending_stiffness * n**2 * (n**2 - 1) ** 2 / radius**4
        + params.inflation_tension * n**2 * (n**2 - 3) / radius
        + params.radial_stiffness * n**2
        + params.tangential_stiffness
    )


def _check_n(n: np.ndarray | Sequence[float] | float) -> np.ndarray:
    n = np.asarray(n, dtype=float)
    if not np.all(np.isfinite(n) & (n >= 0)):
        raise ValueError(f"n must be finite and in [0, inf), got {n!r}.")
    return n


def inextensible_rotating_frequency_hz(
    params: TyreParams,
    n: np.ndarray | Sequence[float] | float,
    spin: float,
    *,
    hoop_share: float = 0.0,
) -> np.ndarray:
    r"""Rim-frame radial-group frequencies of the spinning inextensible ring [Hz].

    With :math:`u_\theta' = -u_r` a wave has :math:`A = -nB`; projecting the quadratic
    eigenproblem on :math:`(-n, 1)` gives
    :math:`\mu(n^2+1)\lambda^2 + 4\mu n\Omega\lambda - Q_n(\Omega) = 0`,
    :math:`Q_n(\Omega) = Q_n + \mu\Omega^2[\chi(n^2-1)^2 - (n^2+1)]`,
    :math:`Q_n = D n^2(n^2-1)^2/R^4 + N n^2(n^2-3)/R + k_r n^2 + k_\theta` (the numerator
    of :func:`~tyremjc.theory.ring.inextensible_frequency_hz`), so
    :math:`2\pi f_{fwd,bwd} = [\sqrt{4n^2\Omega^2 + (n^2+1)Q_n(\Omega)/\mu} \mp 2n\Omega]
    / (n^2+1)`.

    The rim-frame split is exactly :math:`4n\Omega/(n^2+1)`; the axle frame adds
    :math:`\pm n\Omega`; signs as in :class:`RotatingRingModes`. K drops out: this is the
    limit of :func:`rotating_ring_modes` as K grows without bound.

    Args:
        params: Tyre parameters.
        n: Wave numbers [-], >= 0, any shape.
        spin: Rim angular speed Omega [rad/s], >= 0.
        hoop_share: Share of the centrifugal hoop tension carried as pretension [-], in
            [0, 1].

    Returns:
        Frequencies of shape ``n.shape + (2,)`` [Hz]: [..., 0] forward, [..., 1] backward.

    Raises:
        ValueError: For arguments outside their range, or if the roots are complex for
            some n (the ring is unstable there, e.g. n = 0 once Q_0(spin) < 0).
    """
    spin = _check_spin(spin)
    hoop_share = _check_share(hoop_share)
    n = _check_n(n)
    mu = params.mass_per_length
    q = _inextensible_q(params, n) + mu * spin**2 * (hoop_share * (n**2 - 1) ** 2 - (n**2 + 1))
    disc = 4.0 * n**2 * spin**2 + (n**2 + 1) * q / mu
    if np.any(disc < 0):
        raise ValueError(
            f"the inextensible ring is unstable at spin = {spin!r} rad/s for "
            f"n = {np.atleast_1d(n)[np.atleast_1d(disc) < 0].tolist()}."
        )
    root = np.sqrt(disc)
    lam = np.stack([root - 2.0 * n * spin, root + 2.0 * n * spin], axis=-1)
    return lam / ((n**2 + 1)[..., None] * 2.0 * np.pi)


def inextensible_critical_spin(
    params: TyreParams,
    n: np.ndarray | Sequence[float] | float,
    *,
    hoop_share: float = 0.0,
) -> np.ndarray:
    r"""Critical spin of each wave number of the inextensible ring [rad/s].

    The backward wave stands in the axle frame, :math:`\lambda = -n\Omega`, when
    :math:`Q_n = (1-\chi)\,\mu\,\Omega^2 (n^2-1)^2`: every wave number's critical spin
    scales as :math:`1/\sqrt{1-\chi}`, and none exists for n = 1 or :math:`\chi = 1`.

    Args:
        params: Tyre parameters.
        n: Wave numbers [-], >= 0, any shape.
        hoop_share: Share of the centrifugal hoop tension carried as pretension [-], in
            [0, 1].

    Returns:
        Omega_c of the shape of ``n`` [rad/s]; inf where there is none.
    """
    hoop_share = _check_share(hoop_share)
    n = _check_n(n)
    denom = (1.0 - hoop_share) * params.mass_per_length * (n**2 - 1) ** 2
    q = _inextensible_q(params, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where((denom > 0) & (q >= 0), np.sqrt(np.abs(q) / denom), np.inf)


def membrane_hoop_share(params: TyreParams) -> float:
    """Share K / (K + k_r R^2) of the centrifugal load carried as hoop tension [-].

    The static load mu Omega^2 R expands the belt by w0 = mu Omega^2 R / (K / R^2 + k_r);
    the membrane carries K w0 / R, the sidewall the rest: the hoop_share of a geometrically
    non-linear belt on a linear foundation.
    """
    k = params.membrane_stiffness
    return k / (k + params.radial_stiffness * params.radius**2)
