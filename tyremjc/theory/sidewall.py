r"""Non-linear string sidewall (paper section 5 and Appendix B2), pure numpy.

Geometry
--------
A sidewall cross-section is an inextensible string of arc length :math:`l_s` (field
``string_length``) between the wheel (rim) and the belt. :math:`L` is the radial
belt-to-rim distance (the chord of the string). Under the inflation pressure :math:`P`
the string takes a circular arc of radius :math:`r`, bulging axially out of the tyre
cavity. :math:`\omega` is the angle between the chord and the arc's radius at an end,
so the arc subtends :math:`\beta = \pi - 2\omega` and the tangent at an end makes the
angle :math:`x = \beta/2 = \pi/2 - \omega` with the chord. Eq. B5 of the paper:

.. math::

    \frac{\pi - 2\omega}{l_s} = \frac{1}{r},\qquad \cos\omega = \frac{L}{2r}
    \quad\Longrightarrow\quad L\,(\pi - 2\omega) = 2\,l_s\cos\omega .
    \tag{B5}

In :math:`x` this reads :math:`\operatorname{sinc} x = \sin x / x = L/l_s`. As
:math:`\operatorname{sinc}` decreases strictly on :math:`(0, \pi/2)`, B5 has exactly one
root :math:`\omega \in (0, \pi/2)` for :math:`2 l_s/\pi < L < l_s`: at
:math:`L \to 2 l_s/\pi` the string is a semicircle (:math:`\omega \to 0`), at
:math:`L \to l_s` it is straight (:math:`\omega \to \pi/2`, :math:`r \to \infty`). The
extracted B5 also has the spurious root :math:`\omega = \pi/2` for every :math:`L` (both
sides vanish); the :math:`\operatorname{sinc}` form removes it.

Force (eq. B6)
--------------
The extracted B6 mixes :math:`w` and :math:`\omega`; both are the angle of B5. A string
(membrane) of unit circumferential width under the pressure :math:`P` carries the tension
:math:`T = P r` per circumferential length (Laplace). Its component along the (radial)
chord at the belt end is :math:`T\cos x = P r \sin\omega`, so the radial force per
circumferential length of one string is

.. math::

    F = P\,r\sin\omega = P\,l_s\,\frac{\sin\omega}{\pi - 2\omega}
      = \frac{P\,l_s}{2}\,\frac{\cos x}{x} . \tag{B6}

Sign: :math:`F \ge 0` is the magnitude of an **inward** pull: the string pulls the belt
radially towards the rim (the force on the belt is :math:`-n_s F\,\mathbf e_r` for
:math:`n_s` sidewalls), against the inflation load :math:`P b` that pushes the belt
outward. :math:`F \to 0` at the semicircle and :math:`F \to \infty` as the string becomes
straight. The axial components :math:`T\sin x` of the two sidewalls cancel by symmetry.

Stiffness, by implicit differentiation of B5 (:math:`\mathrm d\omega/\mathrm dL =
\beta^2 / (2 l_s (2\cos\omega - \beta\sin\omega))`):

.. math::

    k = \frac{\mathrm dF}{\mathrm dL}
      = \frac{P}{2}\,\frac{\beta\cos\omega + 2\sin\omega}{2\cos\omega - \beta\sin\omega}
      = \frac{P}{2}\,\frac{x\sin x + \cos x}{\sin x - x\cos x} > 0 ,

from :math:`P\pi/4` at the semicircle to :math:`\approx 3P/(2x^3) \to \infty` at the
straight string. An outward belt displacement (larger :math:`L`) increases the inward
pull, so :math:`k` is a restoring radial foundation stiffness per circumferential length,
the :math:`k_r` of the linear ring (``TyreParams.radial_stiffness``) once multiplied by
the number of sidewalls :math:`n_s` (``n_sidewalls``, 2 for a tyre). Unlike that linear
spring the string is preloaded: :math:`F(L_0) \ne 0`.

Numerics
--------
B5 is solved without a per-node loop, in two well-conditioned forms chosen per element
at :math:`x = \omega = \pi/4`:

* near the straight string (:math:`L/l_s \ge \operatorname{sinc}(\pi/4)`), in :math:`x`
  with the exact gap :math:`g = (l_s - L)/l_s` (``ls - L`` is exact in floating point) as
  :math:`\sqrt{6(1 - \operatorname{sinc} x)} = \sqrt{6 g}`, the left side by its Taylor
  series; this function is concave and increasing, so Newton from the lower bound
  :math:`x_0 = \sqrt{6g}` increases monotonically to the root;
* near the semicircle, in :math:`\omega` as :math:`\lambda\omega - 2\sin^2(\omega/2) = q`
  with :math:`\lambda = L/l_s` and :math:`q = (\pi L - 2 l_s)/(2 l_s)` evaluated in
  double-double arithmetic; the left side is concave and increasing below the root, so
  Newton from :math:`\omega_0 = q/\lambda` increases monotonically to it.

A fixed number of Newton steps converges to rounding level in both, so :math:`\omega`
and the central angle :math:`\pi - 2\omega` (hence :math:`r`, :math:`F` and :math:`k`)
come out with a relative error of a few ulp over the whole open interval, up to one ulp
of :math:`L` from either end (checked against a 60-digit reference in the tests).

Per node of a belt discretised into :math:`m` nodes, the force and stiffness are those per
circumferential length times :math:`\mathrm ds = 2\pi R/m`, with :math:`R` the belt radius
(``rim_radius + deflated_distance`` by default).

This module depends on numpy only; it never imports mujoco.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import numpy.typing as npt
from numpy.polynomial import Polynomial

__all__ = [
    "SidewallGeometry",
    "fit_force_polynomial",
    "node_force",
    "node_force_and_stiffness",
    "node_stiffness",
    "radial_stiffness",
    "sidewall_force",
    "sidewall_stiffness",
    "string_angle",
    "string_force",
    "string_force_and_stiffness",
    "string_radius",
    "string_stiffness",
]

# pi = _PI_HI + _PI_LO to about 1e-32 (for q near the semicircle end).
_PI_HI = math.pi
_PI_LO = 1.2246467991473532e-16
# x = omega = pi/4 separates the two formulations; sinc(pi/4) = 2 sqrt(2) / pi.
_SPLIT_RATIO = 2.0 * math.sqrt(2.0) / math.pi
# Newton steps (monotone, from a lower bound). 3 and 6 steps reach rounding level over the
# whole interval (the equations are scale free; tests/theory/test_sidewall.py checks it against a
# 60-digit reference); one spare step each.
_N_NEWTON_STRAIGHT = 4
_N_NEWTON_SEMICIRCLE = 7
# Taylor coefficients of phi(x) = 1 - sin(x)/x = sum_k c_k x^(2k), k = 1..9 (the first
# omitted term is below 2e-21 of the first for x <= pi/4), and of phi'(x) = sum_k 2k c_k
# x^(2k-1).
_PHI_COEFFS = np.array(
    [(-1.0) ** (k + 1) / math.factorial(2 * k + 1) for k in range(1, 10)], dtype=float
)
_DPHI_COEFFS = np.array([2 * k * c for k, c in enumerate(_PHI_COEFFS, start=1)])


@dataclasses.dataclass(frozen=True, kw_only=True)
class SidewallGeometry:
    """String sidewall cross-section (SI units); defaults are the paper's 15 in case study.

    ``rim_radius + deflated_distance`` = 0.300 m is the belt radius of Table 1.

    Attributes:
        rim_radius: Wheel (rim) radius where the strings are anchored [m]; 0.1905 m is a
            15 in (381 mm) wheel.
        deflated_distance: Nominal radial belt-to-rim distance L0, the initial value of the
            dynamic inflation [m].
        string_length: Arc length of the inextensible sidewall string ls [m].
        n_sidewalls: Number of sidewalls, each a string per circumferential length [-]. A
            tyre has 2.
    """

    rim_radius: float = 0.1905
    deflated_distance: float = 0.1095
    string_length: float = 0.122
    n_sidewalls: int = 2

    def __post_init__(self) -> None:
        """Validates the fields; ``deflated_distance`` must lie in (2 ls/pi, ls)."""
        for name in ("rim_radius", "deflated_distance", "string_length"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TypeError(f"{name} must be a real number, got {value!r}.")
            if not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be positive and finite, got {value!r}.")
            object.__setattr__(self, name, float(value))
        if isinstance(self.n_sidewalls, bool) or not isinstance(self.n_sidewalls, int):
            raise TypeError(f"n_sidewalls must be an int, got {self.n_sidewalls!r}.")
        if self.n_sidewalls < 1:
            raise ValueError(f"n_sidewalls must be >= 1, got {self.n_sidewalls}.")
        _check_distance(np.asarray(self.deflated_distance), self.string_length, "deflated_distance")

    @property
    def belt_radius(self) -> float:
        """Belt radius at the nominal distance, rim_radius + deflated_distance [m]."""
        return self.rim_radius + self.deflated_distance

    @property
    def min_distance(self) -> float:
        """Lower (excluded) end of the valid distances, 2 ls/pi: a semicircle [m]."""
        return 2.0 * self.string_length / math.pi

    @property
    def max_distance(self) -> float:
        """Upper (excluded) end of the valid distances, ls: a straight string [m]."""
        return self.string_length

    def node_length(self, n_nodes: int, *, belt_radius: float | None = None) -> float:
        """Circumferential length per node ds = 2 pi R / m [m].

        Args:
            n_nodes: Number of belt nodes m [-].
            belt_radius: Belt radius R [m]; defaults to :attr:`belt_radius`.

        Returns:
            ds [m].

        Raises:
            TypeError: If ``n_nodes`` is not an int.
            ValueError: If ``n_nodes`` < 1 or ``belt_radius`` is not positive.
        """
        if isinstance(n_nodes, bool) or not isinstance(n_nodes, int | np.integer):
            raise TypeError(f"n_nodes must be an int, got {n_nodes!r}.")
        if n_nodes < 1:
            raise ValueError(f"n_nodes must be >= 1, got {n_nodes}.")
        radius = self.belt_radius if belt_radius is None else float(belt_radius)
        if not (math.isfinite(radius) and radius > 0):
            raise ValueError(f"belt_radius must be positive and finite, got {radius!r}.")
        return 2.0 * math.pi * radius / n_nodes


# --- validation -----------------------------------------------------------------------------


def _semicircle_excess(distance: np.ndarray, string_length: np.ndarray) -> np.ndarray:
    """Returns q = (pi L - 2 ls) / (2 ls) with a small relative error even as q -> 0."""
    # Dekker's exact product: pi_hi * L = p + e.
    split = 134217729.0  # 2**27 + 1
    a_big = split * _PI_HI
    a_hi = a_big - (a_big - _PI_HI)
    a_lo = _PI_HI - a_hi
    b_big = split * distance
    b_hi = b_big - (b_big - distance)
    b_lo = distance - b_hi
    p = _PI_HI * distance
    e = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo
    # p - 2 ls is exact (Sterbenz) wherever q is small.
    return ((p - 2.0 * string_length) + (e + _PI_LO * distance)) / (2.0 * string_length)


def _check_distance(distance: np.ndarray, string_length: np.ndarray | float, name: str) -> None:
    """Raises ValueError unless every distance lies in the open interval (2 ls/pi, ls)."""
    ls = np.asarray(string_length, dtype=float)
    if not np.all(np.isfinite(ls) & (ls > 0)):
        raise ValueError(f"string_length must be positive and finite, got {string_length!r}.")
    if not np.all(np.isfinite(distance)):
        raise ValueError(f"{name} must be finite, got {distance!r}.")
    distance, ls = np.broadcast_arrays(distance, ls)
    too_long = distance >= ls
    if np.any(too_long):
        i = np.flatnonzero(too_long.ravel())[0]
        bad, end = float(distance.ravel()[i]), float(ls.ravel()[i])
        raise ValueError(
            f"{name} L must be < string_length ls = {end!r} m (a straight string, where the "
            f"force diverges); got L = {bad!r} m ({np.count_nonzero(too_long)} of "
            f"{distance.size} values)."
        )
    too_short = _semicircle_excess(distance, ls) <= 0
    if np.any(too_short):
        i = np.flatnonzero(too_short.ravel())[0]
        bad, end = float(distance.ravel()[i]), 2.0 * float(ls.ravel()[i]) / math.pi
        raise ValueError(
            f"{name} L must be > 2 ls/pi = {end!r} m (a semicircular string; eq. B5 has no "
            f"solution below); got L = {bad!r} m ({np.count_nonzero(too_short)} of "
            f"{distance.size} values)."
        )


def _check_pressure(pressure: npt.ArrayLike) -> np.ndarray:
    p = np.asarray(pressure, dtype=float)
    if not np.all(np.isfinite(p) & (p >= 0)):
        raise ValueError(f"pressure must be finite and >= 0 [Pa], got {pressure!r}.")
    return p


# --- the B5 solver --------------------------------------------------------------------------


def _phi(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Returns 1 - sinc(x) and its derivative by Taylor series (valid for |x| <= pi/4)."""
    y = x * x
    phi = np.zeros_like(x)
    dphi = np.zeros_like(x)
    for c, dc in zip(_PHI_COEFFS[::-1], _DPHI_COEFFS[::-1], strict=True):
        phi = phi * y + c
        dphi = dphi * y + dc
    return phi * y, dphi * x


def _solve_near_straight(gap: np.ndarray) -> np.ndarray:
    """Solves 1 - sinc(x) = gap for x in (0, pi/4]; gap = (ls - L)/ls in (0, 0.0997]."""
    t = np.sqrt(6.0 * gap)
    x = t.copy()
    for _ in range(_N_NEWTON_STRAIGHT):
        phi, dphi = _phi(x)
        psi = np.sqrt(6.0 * phi)
        # Newton on psi(x) = sqrt(6 phi(x)) = t, written without cancellation.
        x = x - 2.0 * psi * (phi - gap) / ((psi + t) * dphi)
    return x


def _solve_near_semicircle(ratio: np.ndarray, excess: np.ndarray) -> np.ndarray:
    """Solves ratio*w - 2 sin^2(w/2) = excess for w in (0, pi/4]."""
    w = excess / ratio
    for _ in range(_N_NEWTON_SEMICIRCLE):
        s = np.sin(0.5 * w)
        w = w - (ratio * w - 2.0 * s * s - excess) / (ratio - np.sin(w))
    return w


@dataclasses.dataclass(frozen=True)
class _Solution:
    """B5 at each element: omega, beta = pi - 2 omega, sin, cos and 2cos - beta sin."""

    angle: np.ndarray
    beta: np.ndarray
    sin_angle: np.ndarray
    cos_angle: np.ndarray
    denominator: np.ndarray


def _solve(distance: npt.ArrayLike, string_length: npt.ArrayLike) -> _Solution:
    distance = np.asarray(distance, dtype=float)
    string_length = np.asarray(string_length, dtype=float)
    _check_distance(distance, string_length, "distance")
    distance, ls = np.broadcast_arrays(distance, string_length)
    ratio = distance / ls
    straight = ratio >= _SPLIT_RATIO
    semi = ~straight
    angle = np.empty(distance.shape)
    beta = np.empty(distance.shape)
    sin_angle = np.empty(distance.shape)
    cos_angle = np.empty(distance.shape)
    denominator = np.empty(distance.shape)
    if np.any(straight):  # near the straight string: unknown x = pi/2 - omega
        x = _solve_near_straight((ls[straight] - distance[straight]) / ls[straight])
        _, dphi = _phi(x)
        angle[straight] = 0.5 * math.pi - x
        beta[straight] = 2.0 * x
        sin_angle[straight] = np.cos(x)
        cos_angle[straight] = np.sin(x)
        denominator[straight] = 2.0 * x * x * dphi  # 2 (sin x - x cos x), no cancellation
    if np.any(semi):  # near the semicircle: unknown omega
        w = _solve_near_semicircle(ratio[semi], _semicircle_excess(distance[semi], ls[semi]))
        b = math.pi - 2.0 * w
        sin_w, cos_w = np.sin(w), np.cos(w)
        angle[semi] = w
        beta[semi] = b
        sin_angle[semi] = sin_w
        cos_angle[semi] = cos_w
        denominator[semi] = 2.0 * cos_w - b * sin_w
    return _Solution(angle, beta, sin_angle, cos_angle, denominator)


def string_angle(distance: npt.ArrayLike, string_length: npt.ArrayLike) -> np.ndarray:
    """Solves eq. B5, L (pi - 2 omega) = 2 ls cos omega, for the angle omega.

    Vectorised (any shape, broadcast together), no per-element loop, relative error of a
    few ulp in both omega and pi/2 - omega over the whole open interval.

    Args:
        distance: Radial belt-to-rim distance L [m], any shape.
        string_length: String arc length ls [m], broadcastable with ``distance``.

    Returns:
        omega in (0, pi/2) [rad], of the broadcast shape (0-d for scalars).

    Raises:
        ValueError: If a distance is not finite or not in (2 ls/pi, ls), or ls <= 0.
    """
    return _solve(distance, string_length).angle


def string_radius(distance: npt.ArrayLike, string_length: npt.ArrayLike) -> np.ndarray:
    """Radius of the circular string arc r = ls / (pi - 2 omega) [m] (eq. B5).

    Args:
        distance: Radial belt-to-rim distance L [m], any shape.
        string_length: String arc length ls [m], broadcastable with ``distance``.

    Returns:
        r [m], from ls/pi (semicircle) to infinity (straight string).

    Raises:
        ValueError: As :func:`string_angle`.
    """
    sol = _solve(distance, string_length)
    return np.asarray(string_length, dtype=float) / sol.beta


def string_force(
    distance: npt.ArrayLike, pressure: npt.ArrayLike, string_length: npt.ArrayLike
) -> np.ndarray:
    """Radial force per circumferential length of ONE string, eq. B6 [N/m].

    F = P ls sin(omega) / (pi - 2 omega) >= 0 is the magnitude of the inward pull on the
    belt (towards the rim); it vanishes at the semicircle and diverges at L -> ls.

    Args:
        distance: Radial belt-to-rim distance L [m], any shape.
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        string_length: String arc length ls [m], broadcastable with ``distance``.

    Returns:
        F [N/m], of the broadcast shape.

    Raises:
        ValueError: As :func:`string_angle`, or for a negative or non-finite pressure.
    """
    return string_force_and_stiffness(distance, pressure, string_length)[0]


def string_stiffness(
    distance: npt.ArrayLike, pressure: npt.ArrayLike, string_length: npt.ArrayLike
) -> np.ndarray:
    """Radial stiffness per circumferential length of ONE string, dF/dL [N/m^2].

    k = (P/2) (beta cos omega + 2 sin omega) / (2 cos omega - beta sin omega), beta =
    pi - 2 omega, by implicit differentiation of eq. B5 at fixed P and ls. Positive:
    P pi/4 at the semicircle, diverging like 3 P / (2 x^3), x = pi/2 - omega, at L -> ls.

    Args:
        distance: Radial belt-to-rim distance L [m], any shape.
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        string_length: String arc length ls [m], broadcastable with ``distance``.

    Returns:
        dF/dL [N/m^2], of the broadcast shape.

    Raises:
        ValueError: As :func:`string_force`.
    """
    return string_force_and_stiffness(distance, pressure, string_length)[1]


def string_force_and_stiffness(
    distance: npt.ArrayLike, pressure: npt.ArrayLike, string_length: npt.ArrayLike
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`string_force` and :func:`string_stiffness` from one solve of B5.

    Args:
        distance: Radial belt-to-rim distance L [m], any shape.
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        string_length: String arc length ls [m], broadcastable with ``distance``.

    Returns:
        (F [N/m], dF/dL [N/m^2]), each of the broadcast shape.

    Raises:
        ValueError: As :func:`string_force`.
    """
    p = _check_pressure(pressure)
    sol = _solve(distance, string_length)
    force = p * np.asarray(string_length, dtype=float) * sol.sin_angle / sol.beta
    numerator = sol.beta * sol.cos_angle + 2.0 * sol.sin_angle
    stiffness = 0.5 * p * numerator / sol.denominator
    return force, stiffness


# --- per tyre and per node ------------------------------------------------------------------


def sidewall_force(
    geometry: SidewallGeometry, distance: npt.ArrayLike, pressure: npt.ArrayLike
) -> np.ndarray:
    """Inward radial force per circumferential length of all sidewalls, n_s F [N/m].

    Args:
        geometry: Sidewall geometry (string length, number of sidewalls).
        distance: Radial belt-to-rim distance L [m], any shape.
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.

    Returns:
        n_s F [N/m]; the force on the belt is -n_s F e_r.

    Raises:
        ValueError: As :func:`string_force`.
    """
    return geometry.n_sidewalls * string_force(distance, pressure, geometry.string_length)


def sidewall_stiffness(
    geometry: SidewallGeometry, distance: npt.ArrayLike, pressure: npt.ArrayLike
) -> np.ndarray:
    """Radial stiffness per circumferential length of all sidewalls, n_s dF/dL [N/m^2].

    Args:
        geometry: Sidewall geometry (string length, number of sidewalls).
        distance: Radial belt-to-rim distance L [m], any shape.
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.

    Returns:
        n_s dF/dL [N/m^2], the k_r of the linear ring at that L.

    Raises:
        ValueError: As :func:`string_force`.
    """
    return geometry.n_sidewalls * string_stiffness(distance, pressure, geometry.string_length)


def radial_stiffness(
    geometry: SidewallGeometry, pressure: npt.ArrayLike, *, distance: npt.ArrayLike | None = None
) -> np.ndarray:
    """Linear radial sidewall stiffness k_r per circumferential length [N/m^2].

    Args:
        geometry: Sidewall geometry.
        pressure: Inflation gauge pressure P [Pa], any shape.
        distance: Distance L [m] to linearise at; defaults to ``geometry.deflated_distance``.

    Returns:
        n_s dF/dL at L [N/m^2], to compare with ``TyreParams.radial_stiffness``.

    Raises:
        ValueError: As :func:`string_force`.
    """
    at = geometry.deflated_distance if distance is None else distance
    return sidewall_stiffness(geometry, at, pressure)


def node_force(
    geometry: SidewallGeometry,
    distance: npt.ArrayLike,
    pressure: npt.ArrayLike,
    n_nodes: int,
    *,
    belt_radius: float | None = None,
) -> np.ndarray:
    """Inward radial sidewall force on each belt node, n_s F ds [N], ds = 2 pi R / m.

    Args:
        geometry: Sidewall geometry.
        distance: Radial belt-to-rim distance of each node L [m], e.g. shape (m,).
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        n_nodes: Number of belt nodes m [-].
        belt_radius: Belt radius R for ds [m]; defaults to ``geometry.belt_radius``.

    Returns:
        Force magnitude per node [N] (directed towards the rim).

    Raises:
        ValueError: As :func:`string_force` and :meth:`SidewallGeometry.node_length`.
    """
    force, _ = node_force_and_stiffness(
        geometry, distance, pressure, n_nodes, belt_radius=belt_radius
    )
    return force


def node_stiffness(
    geometry: SidewallGeometry,
    distance: npt.ArrayLike,
    pressure: npt.ArrayLike,
    n_nodes: int,
    *,
    belt_radius: float | None = None,
) -> np.ndarray:
    """Radial sidewall spring stiffness of each belt node, n_s (dF/dL) ds [N/m].

    Args:
        geometry: Sidewall geometry.
        distance: Radial belt-to-rim distance of each node L [m], e.g. shape (m,).
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        n_nodes: Number of belt nodes m [-].
        belt_radius: Belt radius R for ds [m]; defaults to ``geometry.belt_radius``.

    Returns:
        Stiffness per node [N/m].

    Raises:
        ValueError: As :func:`string_force` and :meth:`SidewallGeometry.node_length`.
    """
    _, stiffness = node_force_and_stiffness(
        geometry, distance, pressure, n_nodes, belt_radius=belt_radius
    )
    return stiffness


def node_force_and_stiffness(
    geometry: SidewallGeometry,
    distance: npt.ArrayLike,
    pressure: npt.ArrayLike,
    n_nodes: int,
    *,
    belt_radius: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`node_force` and :func:`node_stiffness` from one solve of B5 (per time step).

    Args:
        geometry: Sidewall geometry.
        distance: Radial belt-to-rim distance of each node L [m], e.g. shape (m,).
        pressure: Inflation gauge pressure P [Pa], broadcastable with ``distance``.
        n_nodes: Number of belt nodes m [-].
        belt_radius: Belt radius R for ds [m]; defaults to ``geometry.belt_radius``.

    Returns:
        (inward force per node [N], stiffness per node [N/m]).

    Raises:
        ValueError: As :func:`string_force` and :meth:`SidewallGeometry.node_length`.
    """
    scale = geometry.n_sidewalls * geometry.node_length(n_nodes, belt_radius=belt_radius)
    force, stiffness = string_force_and_stiffness(distance, pressure, geometry.string_length)
    return scale * force, scale * stiffness


# --- polynomial fit (paper section 5.1, step 1; fig. 11) ------------------------------------


def fit_force_polynomial(
    geometry: SidewallGeometry,
    pressure: float,
    *,
    degree: int = 4,
    displacement_range: tuple[float, float] = (-0.010, 0.005),
    n_samples: int = 201,
) -> Polynomial:
    """Least-squares polynomial of the sidewall force against radial displacement.

    Samples n_s F(L0 + u) at ``n_samples`` evenly spaced displacements u over
    ``displacement_range`` and fits a polynomial of degree ``degree`` (the paper's step 1).
    Its slope at u is the linear radial stiffness there (step 4).

    Args:
        geometry: Sidewall geometry (L0 = ``deflated_distance``).
        pressure: Inflation gauge pressure P [Pa].
        degree: Polynomial degree [-], >= 1.
        displacement_range: (u_min, u_max), radial belt displacement u = L - L0 [m]; must
            keep L inside (2 ls/pi, ls). The default -10 .. +5 mm is asymmetric because the
            force diverges at u = ls - L0 (+12.5 mm with the default geometry); there a
            degree 4 fit has its slope at u = 0 within 3e-4 of the exact stiffness.
        n_samples: Number of sample points [-], > degree.

    Returns:
        p with p(u) = n_s F [N/m] for u [m]; ``p.deriv()(u)`` is the stiffness [N/m^2].

    Raises:
        ValueError: For a bad degree, sample count or range, or a range leaving the valid
            interval of L.
    """
    if isinstance(degree, bool) or not isinstance(degree, int) or degree < 1:
        raise ValueError(f"degree must be an int >= 1, got {degree!r}.")
    if isinstance(n_samples, bool) or not isinstance(n_samples, int) or n_samples <= degree:
        raise ValueError(f"n_samples must be an int > degree = {degree}, got {n_samples!r}.")
    u_min, u_max = (float(v) for v in displacement_range)
    if not u_min < u_max:
        raise ValueError(
            f"displacement_range must be (u_min, u_max) with u_min < u_max, "
            f"got {displacement_range!r}."
        )
    p = float(_check_pressure(pressure))
    u = np.linspace(u_min, u_max, n_samples)
    _check_distance(
        geometry.deflated_distance + u,
        geometry.string_length,
        "deflated_distance + displacement_range",
    )
    force = sidewall_force(geometry, geometry.deflated_distance + u, p)
    return Polynomial.fit(u, force, degree)
