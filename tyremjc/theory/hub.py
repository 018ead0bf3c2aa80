r"""Hub transfer functions: how a force at the contact point reaches the axle (theory side).

Input: a force F on the contact node (the bottom of the tyre, node angle
:math:`\theta_0 = -\pi/2`), ``radial`` (towards the wheel centre, as the road pushes) or
``tangential`` (along the belt, +x at the bottom). Output: the force the belt transmits to
a rigid rim held in place, ``hub_fz`` (vertical) or ``hub_fx`` (longitudinal), as a
fraction of F. At 0 Hz the rim carries the whole static force: H(radial -> hub_fz) =
H(tangential -> hub_fx) = 1.

Two counterparts of MuJoCo's own linearisation (:mod:`tyremjc.analysis.frf`):

* :func:`fe_hub_frf`: the lumped FE twin in polar node coordinates with the MuJoCo model's
  damping (beta K plus the sidewall dampers c ds on the slides). Every joint-space force
  on a node's slide (springs, dampers, tendons) acts on the rim with the opposite sign, so
  the force on the rim is :math:`\sum_j (K u + C\dot u)_j e_j` over the slides.
* :func:`ring_hub_frf`: the ring of eq. 3 with a damped foundation. Only the n = 1 harmonic
  of the foundation force has a resultant on a rigid rim. For a radial force the n = 1
  load is :math:`q_r = -F\cos\varphi/(\pi R)` (:math:`\varphi = \theta - \theta_0`), the
  response :math:`u_r = A\cos\varphi`, :math:`u_\theta = B\sin\varphi` from eq. 3's 2x2
  dynamic stiffness, and the resultant on the rim :math:`\pi R (k_r^* A - k_\theta^* B)`
  along :math:`e_r(\theta_0)`, :math:`k^* = k + i\omega c`; for a tangential force the
  harmonic is turned by a quarter period (:math:`u_r = A\sin\varphi`,
  :math:`u_\theta = B\cos\varphi`, C2 changes sign) and the resultant is
  :math:`\pi R(k_r^* A + k_\theta^* B)` along :math:`e_\theta(\theta_0)`. The off-axis
  outputs (radial -> hub_fx, tangential -> hub_fz) vanish by symmetry. Without pressure
  the ring's static value is 1; with it, eq. 3's n = 1 equations are not
  translation-invariant (the -2N/R coupling that also lowers the ring's n = 1 mode), so
  the ring puts more than F into the rim at 0 Hz (1.094 with Table 1), where the
  discretised belts give exactly 1.
"""

from __future__ import annotations

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import fe
from tyremjc.theory import ring
from tyremjc.theory.elements import Belt

__all__ = ["INPUTS", "OUTPUTS", "contact_node", "fe_hub_frf", "ring_hub_frf"]

INPUTS = ("radial", "tangential")
OUTPUTS = ("hub_fz", "hub_fx")


def _check(input: str, output: str, freq_hz: np.ndarray) -> np.ndarray:  # noqa: A002
    if input not in INPUTS:
        raise ValueError(f"input must be one of {list(INPUTS)}, got {input!r}.")
    if output not in OUTPUTS:
        raise ValueError(f"output must be one of {list(OUTPUTS)}, got {output!r}.")
    freq_hz = np.asarray(freq_hz, dtype=float)
    if freq_hz.ndim != 1 or not np.all(np.isfinite(freq_hz)) or np.any(freq_hz < 0):
        raise ValueError("freq_hz must be a 1-D array of finite frequencies >= 0 [Hz].")
    return freq_hz


def contact_node(m: int) -> int:
    """Index of the bottom node (angle -pi/2, i.e. 3m/4; m divisible by 4) [-]."""
    if m % 4:
        raise ValueError(f"m must be divisible by 4 for a node at the bottom, got {m}.")
    return 3 * m // 4


def input_vector(m: int, dofs_per_node: int, input: str) -> np.ndarray:  # noqa: A002
    """Generalised force of a unit input on the contact node, shape (a m,)."""
    b = np.zeros(dofs_per_node * m)
    k = contact_node(m)
    if input == "radial":
        b[dofs_per_node * k] = -1.0  # towards the centre: -e_r
    else:
        b[dofs_per_node * k + 1] = 1.0  # e_theta at the bottom node is +x
    return b


def output_vector(m: int, dofs_per_node: int, output: str) -> np.ndarray:
    """Direction component (z or x) of each node slide's axis, shape (a m,)."""
    theta = 2.0 * np.pi * np.arange(m) / m
    e_r = np.stack([np.cos(theta), np.sin(theta)], axis=1)  # (x, z)
    e_t = np.stack([-np.sin(theta), np.cos(theta)], axis=1)
    comp = 1 if output == "hub_fz" else 0
    e = np.zeros(dofs_per_node * m)
    e[::dofs_per_node] = e_r[:, comp]
    e[1::dofs_per_node] = e_t[:, comp]
    return e


def fe_hub_frf(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    freq_hz: np.ndarray,
    *,
    input: str = "radial",  # noqa: A002
    output: str = "hub_fz",
    damping: float = 0.0,
    sidewall_damping: float = 0.0,
) -> np.ndarray:
    """Hub FRF of the lumped FE twin (fixed rim), complex, per unit input force.

    Args:
        params: Tyre parameters.
        belt: Belt discretisation.
        m: Number of elements, divisible by 4 [-].
        freq_hz: Frequencies [Hz], >= 0.
        input: ``radial`` or ``tangential``.
        output: ``hub_fz`` or ``hub_fx``.
        damping: Stiffness-proportional beta [s] (as the MuJoCo model's).
        sidewall_damping: Sidewall damping c per length [N s/m^2] (c ds on each slide).

    Returns:
        H, shape (len(freq_hz),) [-].
    """
    freq_hz = _check(input, output, freq_hz)
    belt = Belt.parse(belt)
    a = belt.dofs_per_node
    k, mass = fe.assemble(params, belt, m, mass="lumped")
    mass = np.asarray(mass.toarray() if hasattr(mass, "toarray") else mass)
    c = damping * k
    slides = np.zeros(a * m)
    slides[::a] = slides[1::a] = sidewall_damping * elements.node_spacing(params, m)
    c = c + np.diag(slides)
    b = input_vector(m, a, input)
    e = output_vector(m, a, output)
    out = np.empty(freq_hz.size, dtype=complex)
    for i, f in enumerate(freq_hz):
        w = 2.0 * np.pi * f
        x = np.linalg.solve(k - w * w * mass + 1j * w * c, b)
        out[i] = e @ ((k + 1j * w * c) @ x)
    return out


def ring_hub_frf(
    params: TyreParams,
    freq_hz: np.ndarray,
    *,
    input: str = "radial",  # noqa: A002
    output: str = "hub_fz",
    sidewall_damping: float = 0.0,
) -> np.ndarray:
    """Hub FRF of the ring of eq. 3 (n = 1 harmonic, damped foundation), complex.

    Args:
        params: Tyre parameters.
        freq_hz: Frequencies [Hz], >= 0.
        input: ``radial`` or ``tangential``.
        output: ``hub_fz`` or ``hub_fx``.
        sidewall_damping: Foundation damping c per length [N s/m^2], on both k_r and
            k_theta (as the MuJoCo model's slides).

    Returns:
        H, shape (len(freq_hz),) [-]; zero for the off-axis pairs.
    """
    freq_hz = _check(input, output, freq_hz)
    if (input, output) in (("radial", "hub_fx"), ("tangential", "hub_fz")):
        return np.zeros(freq_hz.size, dtype=complex)
    c1, c2, c4 = (float(v) for v in ring.ring_coefficients(params, 1.0))
    mu, radius = params.mass_per_length, params.radius
    k_r, k_t = params.radial_stiffness, params.tangential_stiffness
    w = 2.0 * np.pi * freq_hz
    damp = 1j * w * sidewall_damping
    # eq. 3 with the foundation terms made complex: -C1 -> -C1 + i w c, -C4 likewise.
    z11 = -c1 + damp - mu * w * w
    z22 = -c4 + damp - mu * w * w
    k_r_star, k_t_star = k_r + damp, k_t + damp
    if input == "radial":
        z12 = -c2 * np.ones_like(w)
        q = 1.0 / (np.pi * radius)  # load along -e_r: q_r = -F cos / (pi R)
        det = z11 * z22 - z12 * z12
        amp_a = (z22 * (-q)) / det
        amp_b = (-z12 * (-q)) / det
        return -np.pi * radius * (k_r_star * amp_a - k_t_star * amp_b)  # along -e_r = +z
    z12 = c2 * np.ones_like(w)
    q = 1.0 / (np.pi * radius)  # q_t = F cos / (pi R) with u_t = B cos
    det = z11 * z22 - z12 * z12
    amp_a = (-z12 * q) / det
    amp_b = (z11 * q) / det
    return np.pi * radius * (k_r_star * amp_a + k_t_star * amp_b)  # along e_theta = +x
