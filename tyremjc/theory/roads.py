r"""Road profiles: ISO 8608 random roads and a (1 - cos) bump; NumPy only.

ISO 8608 (2016) classifies road roughness by the one-sided displacement power spectral
density over spatial frequency n [cycles/m]:

.. math::

    G_d(n) = G_d(n_0) \left(\frac{n}{n_0}\right)^{-w}, \qquad n_0 = 0.1\ \mathrm{cycles/m},
    \quad w = 2,

with the geometric-mean :math:`G_d(n_0)` of each class (:data:`ISO8608_GD0`: A 16e-6,
B 64e-6, C 256e-6, D 1024e-6 m^3, a factor of 4 per class up to H), so that the variance
of the profile is :math:`\int G_d(n)\,dn` over the band.

A profile is synthesised by the sum of cosines with random phases,
:math:`z(x) = \sum_k A_k \cos(2\pi n_k x + \varphi_k)`, :math:`A_k = \sqrt{2 G_d(n_k)\Delta n}`,
on the frequencies :math:`n_k = k \Delta n` of a periodic grid inside the band
(:data:`DEFAULT_BAND`, 0.01 to 10 cycles/m: wavelengths 100 m to 0.1 m), evaluated at
once by an inverse real FFT; the phases come from ``numpy.random.default_rng(seed)``.
The grid is at least one longest wavelength long (:math:`\Delta n \le n_{min}`) and is cut
to the length asked for.
"""

from __future__ import annotations

import math
import numbers

import numpy as np
import numpy.typing as npt

__all__ = [
    "DEFAULT_BAND",
    "ISO8608_GD0",
    "ISO8608_N0",
    "cosine_bump",
    "iso8608_profile",
    "iso8608_psd",
]

#: Geometric-mean displacement PSD at n0 of the ISO 8608 classes, G_d(n0) [m^3].
ISO8608_GD0 = {c: 16e-6 * 4.0**k for k, c in enumerate("ABCDEFGH")}
#: Reference spatial frequency n0 of ISO 8608 [cycles/m].
ISO8608_N0 = 0.1
#: Spatial frequency band of the synthesised profiles [cycles/m].
DEFAULT_BAND = (0.01, 10.0)


def _road_class(road_class: str) -> str:
    key = str(road_class).strip().upper()
    if key not in ISO8608_GD0:
        raise ValueError(f"road_class must be one of {list(ISO8608_GD0)}, got {road_class!r}.")
    return key


def _positive(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {value!r}.")
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be in (0, inf), got {value!r}.")
    return value


def iso8608_psd(n: npt.ArrayLike, road_class: str, *, waviness: float = 2.0) -> np.ndarray:
    """One-sided displacement PSD G_d(n) of an ISO 8608 class [m^3].

    Args:
        n: Spatial frequencies [cycles/m], > 0.
        road_class: ``A`` to ``H``.
        waviness: Exponent w [-] (2 in the standard).

    Returns:
        G_d(n0) (n / n0)^-w, the shape of ``n`` [m^3].
    """
    n = np.asarray(n, dtype=float)
    if np.any(~(n > 0)):
        raise ValueError("n must be positive spatial frequencies [cycles/m].")
    return ISO8608_GD0[_road_class(road_class)] * (n / ISO8608_N0) ** (-waviness)


def iso8608_profile(
    road_class: str,
    *,
    length: float,
    spacing: float,
    seed: int,
    band: tuple[float, float] = DEFAULT_BAND,
) -> tuple[np.ndarray, np.ndarray]:
    """A random road profile of an ISO 8608 class (module docstring: sum of cosines).

    Args:
        road_class: ``A`` to ``H`` (any case).
        length: Profile length [m], > 0.
        spacing: Sample spacing [m], > 0, at most 1 / (2 band[1]).
        seed: Seed of the random phases, an integer >= 0.
        band: (n_min, n_max) spatial frequency band [cycles/m], 0 < n_min < n_max.

    Returns:
        (x (k,) [m] from 0, z (k,) [m]): heights at uniform spacing, zero-mean over the grid.
    """
    gd0 = ISO8608_GD0[_road_class(road_class)]
    length = _positive("length", length)
    spacing = _positive("spacing", spacing)
    if isinstance(seed, bool) or not isinstance(seed, numbers.Integral) or seed < 0:
        raise ValueError(f"seed must be an integer in [0, inf), got {seed!r}.")
    lo, hi = (_positive(name, v) for name, v in zip(("band[0]", "band[1]"), band, strict=True))
    if not lo < hi:
        raise ValueError(f"band must be (n_min, n_max) with n_min < n_max, got {band!r}.")
    if hi > 0.5 / spacing:
        raise ValueError(
            f"band[1] ({hi:g} cycles/m) must be at most 1 / (2 spacing) = {0.5 / spacing:g} "
            "cycles/m: refine the spacing."
        )
    n_out = int(math.floor(length / spacing + 1e-9)) + 1
    n_grid = max(n_out, int(math.ceil(1.0 / (lo * spacing))))
    n_grid += n_grid % 2
    dn = 1.0 / (n_grid * spacing)
    freq = np.arange(n_grid // 2 + 1) * dn
    inside = (freq >= lo * (1 - 1e-12)) & (freq <= hi * (1 + 1e-12)) & (freq > 0)
    amplitude = np.zeros(freq.size)
    amplitude[inside] = np.sqrt(2.0 * gd0 * (freq[inside] / ISO8608_N0) ** -2.0 * dn)
    phase = np.random.default_rng(int(seed)).uniform(0.0, 2.0 * np.pi, freq.size)
    # irfft(X)_j = (1/N) [X_0 + 2 Re sum_k X_k exp(2 pi i k j / N)]: X_k = N A_k / 2 e^{i phi}.
    spectrum = 0.5 * n_grid * amplitude * np.exp(1j * phase)
    z = np.fft.irfft(spectrum, n_grid)[:n_out]
    return spacing * np.arange(n_out), z


def cosine_bump(x: npt.ArrayLike, *, height: float, length: float, x0: float) -> np.ndarray:
    """A (1 - cos) bump: h (1 - cos(2 pi (x - x0) / L)) / 2 on [x0, x0 + L], 0 elsewhere [m].

    Args:
        x: Positions along the road [m].
        height: Bump height h [m], > 0.
        length: Bump length L along the road [m], > 0.
        x0: Where the bump starts [m].
    """
    height = _positive("height", height)
    length = _positive("length", length)
    s = (np.asarray(x, dtype=float) - float(x0)) / length
    inside = (s >= 0) & (s <= 1)
    return np.where(inside, 0.5 * height * (1.0 - np.cos(2.0 * np.pi * s)), 0.0)
