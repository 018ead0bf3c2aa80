"""The Bloch spectrum of a formulation, and the cap and step it selects.

Every formulation is block-circulant like the exact belt, so its frequencies are solved per
wave number exactly: :func:`spectrum`, the stable timestep of the explicit integrators
(:func:`stable_timestep`), the automatic timestep (:func:`timestep`), the ``sms`` cap
(:func:`selective_cap`) and the radial accuracy against the exact model
(:func:`radial_errors`) each cost O(m). No model is built here: the model builder
(:mod:`tyremjc.model.tyre`) asks this module for its step before it builds anything (the
one MuJoCo behaviour the step depends on is probed once by :mod:`tyremjc.model.engine`).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable

import numpy as np
import scipy.linalg

from tyremjc import _naming as names
from tyremjc.model import engine
from tyremjc.model import out_of_plane
from tyremjc.model.config import Integrator
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.formulation import DISCRETE_ACCURACY
from tyremjc.model.formulation import EXPLICIT_ACCURACY
from tyremjc.model.formulation import MODAL_N_MAX
from tyremjc.model.formulation import RELROT_GAP
from tyremjc.model.formulation import SMS_ACCURACY
from tyremjc.model.formulation import SMS_GAP
from tyremjc.model.formulation import SMS_MAX_RATIO
from tyremjc.model.formulation import SMS_MIN_RATIO
from tyremjc.model.formulation import STABILITY_SAFETY
from tyremjc.model.formulation import Formulation
from tyremjc.model.formulation import bending_tendon_name
from tyremjc.model.tendons import element_tendons
from tyremjc.model.tendons import pretension_tendons
from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import fe
from tyremjc.theory import modeid

__all__ = [
    "FormulationSpectrum",
    "inertia_scale",
    "axial_coef",
    "node_mass",
    "radial_damping",
    "radial_errors",
    "relative_scale",
    "selective_cap",
    "selective_cap_floor",
    "sms_rows",
    "spectrum",
    "stable_timestep",
    "stencil",
    "stiffness_pieces",
    "timestep",
]


def axial_coef(m: int, a: int) -> np.ndarray:
    """Element axial elongation u_j - u_i over the polar DOFs of its two nodes, (2a,)."""
    t = elements.element_to_polar(m, a)
    return t[a] - t[0]


def stiffness_pieces(
    params: TyreParams, config: TyreModelConfig, inextensible: bool
) -> list[tuple[np.ndarray, float]]:
    """Element tendons (coefficients over the 2a polar DOFs, stiffness) without pretension."""
    if not inextensible:
        return element_tendons(params, config.belt, config.m)
    a, m = config.belt.dofs_per_node, config.m
    k_el = elements.polar_element_stiffness(params, config.belt, m, include_string=False)
    g = axial_coef(m, a)
    ea_l = params.membrane_stiffness / elements.chord_length(params, m)
    bend = k_el - ea_l * np.outer(g, g)
    bend = 0.5 * (bend + bend.T)
    lam, vec = np.linalg.eigh(bend)
    scale = max(float(np.abs(lam).max()), 1e-300)
    out = []
    for value, v in zip(lam, vec.T, strict=True):
        if value > 1e-12 * scale:
            out.append((v * np.sign(v[np.argmax(np.abs(v))]), float(value)))
    return out


def _chord_stencil(m: int, a: int) -> np.ndarray:
    """Mean chord rotation at node k over (u_r, u_theta) of nodes k-1, k, k+1, (3, 2) [1/m]."""
    t = elements.element_to_polar(m, a)
    beta = t[a + 1] - t[1]  # v_j - v_i of an element, over its 2a polar DOFs
    c_i, c_j = beta[:2], beta[a : a + 2]
    length = 2.0 * math.sin(math.pi / m)  # l / R; divided by R below
    return 0.5 * np.array([c_i, c_i + c_j, c_j]) / length


def stencil(params: TyreParams, m: int, a: int) -> np.ndarray:
    """Mean chord rotation at node k over (u_r, u_theta) of nodes k-1..k+1, (3, 2) [1/m]."""
    return _chord_stencil(m, a) / params.radius


# Bloch model of a formulation -------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class FormulationSpectrum:
    """Exact frequencies of a formulation on a fixed rim, by wave number (Bloch).

    Attributes:
        n: Wave numbers 0..m/2, shape (m/2 + 1,) [-].
        omega: Angular frequencies ascending per n, shape (m/2 + 1, a or a - 1) [rad/s]
            (one column fewer with ``inextensible``); column 0 is the radial group.
        rotary_scale: Inertia scale of the hinge DOFs used (``relrot``) [-].
    """

    n: np.ndarray
    omega: np.ndarray
    rotary_scale: float

    @property
    def omega_max(self) -> float:
        """Highest angular frequency [rad/s]."""
        return float(self.omega.max())

    @property
    def radial_omega(self) -> np.ndarray:
        """Radial-group frequency per n, shape (m/2 + 1,) [rad/s]."""
        return self.omega[:, 0]


def _assemble(k_el: np.ndarray, e: np.ndarray, a: int) -> np.ndarray:
    """Per-wave-number node block of an element matrix repeated round the belt, (n, a, a)."""
    b_k = k_el[:a, a:]
    return k_el[:a, :a] + k_el[a:, a:] + b_k * e + b_k.T * np.conj(e)


def _lumped_weight(coef: np.ndarray, mass: np.ndarray) -> float:
    """c^T M^-1 c of an element tendon with the lumped node masses (fixed rim) [1/kg]."""
    return float(np.sum(coef**2 / np.concatenate([mass, mass])))


def sms_rows(
    params: TyreParams, config: TyreModelConfig, f: Formulation, omega_c: float, mass: np.ndarray
) -> list[tuple[Callable[[int], str], np.ndarray, float]]:
    """The ``sms`` rows of an element: (name of element i's tendon, coefficients, k).

    Every element eigen-tendon (with ``inextensible`` the bending ones) gets a row of
    inertia k / omega_c^2, i.e. the ratio x = (k / omega_c^2) c^T M^-1 c to the tendon's
    own inertia (lumped masses), if x is at least MuJoCo's smallest impedance allows
    (:data:`SMS_MIN_RATIO`; below it the row would add nothing). The pretension
    tendons get none: they carry a large share of the low radial modes' stiffness, so
    inertia on them costs accuracy, and their own frequency grows only as m.
    """

    def named(j: int) -> Callable[[int], str]:
        if f.inextensible:
            return lambda i: bending_tendon_name(i, j)
        return lambda i: names.element_tendon_name(i, j)

    rows = []
    for j, (v, k) in enumerate(stiffness_pieces(params, config, f.inextensible)):
        x = k * _lumped_weight(v, mass) / omega_c**2
        if x >= SMS_MIN_RATIO:
            rows.append((named(j), v, k))
    return rows


def _tread_radial(params: TyreParams, config: TyreModelConfig) -> np.ndarray:
    """The brush tread's explicit radial stiffness on a node in the patch, (a,) [N/m].

    k_r ds on the radial freedom (:meth:`~tyremjc.model.config.TreadParams.node_stiffness`
    over the in-plane freedoms): the tread's forces are computed before each step, so in
    the step's limit they add to the sidewall's; on every node, a bound (only the patch's
    carry it). With the default tread it does not limit the step (the accuracy cap does);
    at 5e8 N/m^2 (10 times the default) on Table 1's tyre the stable step falls to 0.64 of
    that cap, and a roll at the cap failed its power balance (-0.0125) where half the step
    rolled steadily.
    """
    return config.tread.node_stiffness(params, config.m, config.belt.node_dofs().freedoms)


def _bloch_parts(
    params: TyreParams,
    config: TyreModelConfig,
    f: Formulation,
    scale: float,
    *,
    omega_c: float | None = None,
):
    """(K(n), M(n), C diagonal, G(n) or None); the relrot change of coordinates applied.

    M(n) is the lumped node mass plus, with ``sms``, the added inertia of its rows at the
    cap omega_c (:func:`selective_cap` if None) [rad/s].
    """
    belt, m = config.belt, config.m
    a = belt.dofs_per_node
    k_el = np.zeros((2 * a, 2 * a))
    k_pos = np.zeros((2 * a, 2 * a))  # positive pieces: those that carry tendon damping
    for v, k in stiffness_pieces(params, config, f.inextensible) + pretension_tendons(
        params, config
    ):
        k_el += k * np.outer(v, v)
        k_pos += max(k, 0.0) * np.outer(v, v)
    found = elements.foundation_node_stiffness(params, belt, m) if config.foundation else 0.0
    nn = np.arange(m // 2 + 1)
    e = np.exp(2j * np.pi * nn / m)[:, None, None]
    k_n = _assemble(k_el, e, a) + np.diag(np.zeros(a) + found)
    mass = elements.lumped_node_mass(params, belt, m).astype(float)
    if a == 3:
        mass[2] *= scale
    mass_n = np.broadcast_to(np.diag(mass).astype(complex), k_n.shape).copy()
    if f.selective_mass:
        if omega_c is None:
            omega_c = 2.0 * np.pi * selective_cap(params, config)
        m_el = np.zeros((2 * a, 2 * a))
        for _, v, k in sms_rows(params, config, f, omega_c, mass):
            m_el += (k / omega_c**2) * np.outer(v, v)
        mass_n += _assemble(m_el, e, a)
    damp = np.zeros(a)
    ds = elements.node_spacing(params, m)
    damp[:2] += config.sidewall_damping * ds
    if config.foundation:
        damp[:2] += config.damping * elements.foundation_node_stiffness(params, belt, m)[:2]
    if f.joint_damping and config.damping > 0:
        damp[a - 1] += config.damping * _belt_bloch(k_pos, nn, e, m, a, params, f)[1][a - 1, a - 1]
    g_n = None
    if f.inextensible:
        g = axial_coef(m, a)
        g_n = (g[:a] + g[a:] * e[:, :, 0])[:, None, :]  # (n, 1, a)
    if f.relative_rotation:
        s = stencil(params, m, a)
        phase = np.exp(2j * np.pi * nn[:, None] * np.array([-1, 0, 1])[None, :] / m)  # (n, 3)
        s_n = np.einsum("nd,dk->nk", phase, s)  # (n, 2): phi = psi + s_n . u
        t_n = np.broadcast_to(np.eye(a, dtype=complex), (nn.size, a, a)).copy()
        t_n[:, 2, :2] = s_n
        k_n = np.conj(np.swapaxes(t_n, 1, 2)) @ k_n @ t_n
        if g_n is not None:
            g_n = g_n @ t_n
    return k_n, mass_n, damp, g_n


def _belt_bloch(k_el, nn, e, m, a, params, f) -> tuple[np.ndarray, np.ndarray]:
    """Belt (tendon) stiffness per wave number in joint coordinates, and its lag-0 block.

    Returns:
        (K_belt(n), shape (n, a, a); the node self-block of the assembled matrix, (a, a)).
    """
    k_b = _assemble(k_el, e, a)
    if f.relative_rotation:
        s = stencil(params, m, a)
        phase = np.exp(2j * np.pi * nn[:, None] * np.array([-1, 0, 1])[None, :] / m)
        t_n = np.broadcast_to(np.eye(a, dtype=complex), (nn.size, a, a)).copy()
        t_n[:, 2, :2] = np.einsum("nd,dk->nk", phase, s)
        k_b = np.conj(np.swapaxes(t_n, 1, 2)) @ k_b @ t_n
    # Lag-0 term of the inverse DFT over all m wave numbers (n and m - n alike).
    weight = np.array([modeid.multiplicity(int(n), m) for n in nn], dtype=float)
    block = np.einsum("n,nij->ij", weight, k_b) / m
    return k_b, 0.5 * (block + np.conj(block.T)).real


def _tendon_damping(
    params: TyreParams, config: TyreModelConfig, f: Formulation
) -> tuple[np.ndarray, np.ndarray]:
    """Belt damping beta K_belt(n), and the node self-block of its passive (tendon) part.

    With ``sms`` the damping of the tendons with a row is carried by the row (explicit in
    every integrator), so only the other tendons count towards the self-block that
    implicit and implicitfast treat implicitly. Zeros without damping.
    """
    a, m = config.belt.dofs_per_node, config.m
    beta = 0.0 if f.joint_damping else config.damping
    k_pos = np.zeros((2 * a, 2 * a))
    for v, k in stiffness_pieces(params, config, f.inextensible) + pretension_tendons(
        params, config
    ):
        k_pos += max(k, 0.0) * np.outer(v, v)
    k_passive = k_pos.copy()
    if f.selective_mass:
        omega_c = 2.0 * math.pi * selective_cap(params, config)
        for _, v, k in sms_rows(params, config, f, omega_c, node_mass(params, config, f)):
            k_passive -= k * np.outer(v, v)
    nn = np.arange(m // 2 + 1)
    e = np.exp(2j * np.pi * nn / m)[:, None, None]
    k_b = _belt_bloch(k_pos, nn, e, m, a, params, f)[0]
    block = _belt_bloch(k_passive, nn, e, m, a, params, f)[1]
    return beta * k_b, beta * block


def node_mass(params: TyreParams, config: TyreModelConfig, f: Formulation) -> np.ndarray:
    """Lumped node mass with the hinge inertia scale of the formulation, (a,) [kg, kg m^2]."""
    mass = elements.lumped_node_mass(params, config.belt, config.m).astype(float)
    if config.belt.has_rotation:
        mass[2] *= inertia_scale(params, config, f)
    return mass


def _reduce(k_n, g_n):
    """Null-space bases Z(n) of the constraint rows (identity without constraints)."""
    nb, a = k_n.shape[0], k_n.shape[1]
    if g_n is None:
        return np.broadcast_to(np.eye(a, dtype=complex), (nb, a, a))
    z = []
    for g in g_n:
        z.append(scipy.linalg.null_space(g))
    return np.array(z)


def spectrum(
    params: TyreParams,
    config: TyreModelConfig,
    *,
    scale: float | None = None,
    omega_c: float | None = None,
) -> FormulationSpectrum:
    """Frequencies of the configured formulation, per wave number, with hard constraints.

    Args:
        params: Tyre parameters.
        config: Model configuration (belt, m, foundation, pretension, formulation).
        scale: Override of the hinge inertia scale [-] (for :func:`relative_scale`).
        omega_c: Override of the ``sms`` cap [rad/s] (for :func:`selective_cap`).

    Returns:
        The spectrum (undamped).
    """
    f = config.formulation
    if scale is None:
        scale = inertia_scale(params, config, f)
    k_n, mass_n, _, g_n = _bloch_parts(params, config, f, scale, omega_c=omega_c)
    omega = _omega(k_n, mass_n, g_n)
    return FormulationSpectrum(n=np.arange(config.m // 2 + 1), omega=omega, rotary_scale=scale)


def _omega(k_n: np.ndarray, mass_n: np.ndarray, g_n: np.ndarray | None) -> np.ndarray:
    """Constrained undamped frequencies per wave number, ascending, (n, r) [rad/s]."""
    z = _reduce(k_n, g_n)
    zh = np.conj(np.swapaxes(z, 1, 2))
    kr, mr = zh @ k_n @ z, zh @ mass_n @ z
    inv = np.linalg.inv(np.linalg.cholesky(0.5 * (mr + np.conj(np.swapaxes(mr, 1, 2)))))
    reduced = inv @ kr @ np.conj(np.swapaxes(inv, 1, 2))
    w2 = np.linalg.eigvalsh(0.5 * (reduced + np.conj(np.swapaxes(reduced, 1, 2))))
    return np.sqrt(np.clip(w2, 0.0, None))


def relative_scale(params: TyreParams, config: TyreModelConfig) -> float:
    """Automatic inertia scale S of ``relrot``.

    S brings the rotation group (about sqrt(K_phiphi(n) / (S rho I ds))) down to the
    highest radial frequency or to :data:`RELROT_GAP` times radial n = 10, whichever is
    higher, so that it neither sets the step nor mixes with the modes that matter.

    Returns:
        S >= 1 [-].
    """
    belt = config.belt
    if not belt.has_rotation:
        raise ValueError("relrot acts on the hinge DOFs: it needs a beam belt.")
    # Radial band with psi frozen: a huge scale moves the rotation group to ~0 (below
    # everything), so the top of the spectrum is the radial band.
    k_n, mass_n, _, _ = _bloch_parts(params, config, config.formulation, 1.0)
    k_phi = np.max(k_n[:, 2, 2].real)
    w_rot = math.sqrt(k_phi / mass_n[0, 2, 2].real)
    band = spectrum(params, config, scale=1e12)
    w_rest = float(band.omega[:, -1].max())
    w10 = _omega_10(params, config)
    target = max(w_rest, RELROT_GAP * w10)
    return max(1.0, (w_rot / target) ** 2)


def inertia_scale(params: TyreParams, config: TyreModelConfig, f: Formulation) -> float:
    """Inertia scale of the hinge DOFs under the formulation (``relrot``; else 1) [-]."""
    if f.relative_rotation:
        return f.relative_scale if f.relative_scale is not None else relative_scale(params, config)
    return 1.0


def selective_cap(params: TyreParams, config: TyreModelConfig) -> float:
    """The cap f_c of ``sms``: the configured one, else automatic [Hz].

    Automatic, from the accuracy band (``Formulation.band``, default 300 Hz): the lowest
    cap at which no mode of the exact model below the band's top, in any group and at any
    wave number, moves by more than :data:`SMS_ACCURACY` (all levers of the formulation
    applied, so that the others' own errors count too: ``inextensible`` raises radial n = 1
    by 0.15 %; Bloch, bisection to 1e-6), but at least :data:`SMS_GAP` times the highest of
    those modes, so that the capped groups stay well above the band (at m = 8 a cap just
    above the radial band made the drop's peak force 36 % too high). The lowering is about
    (omega_el / omega_c)^2 / 2, where omega_el^2 is the share of the mode's stiffness
    carried by the rows. With Table 1 and the 300 Hz band radial n = 9 (295 Hz) sets it at
    about 1000 Hz for m = 32 to 128; the gap sets it for m <= 16 and for m >= 256 (795 Hz:
    there n = 9 lies just above 300 Hz). It is raised to :func:`selective_cap_floor` where
    that is higher (873 Hz at m = 256, 1887 Hz at m = 512).

    Raises:
        ValueError: If the formulation has no ``sms``, or its cap is below the floor.
    """
    f = config.formulation
    if not f.selective_mass:
        raise ValueError(f"formulation {f.canonical()!r} has no 'sms' lever.")
    floor = selective_cap_floor(params, config)
    if config.dims == 3:  # the out-of-plane bending rows' own floor (1264 Hz at m = 128)
        floor = max(floor, out_of_plane.selective_cap_floor(params, config, SMS_MAX_RATIO))
    if f.selective_cap is not None:
        if f.selective_cap < floor:
            raise ValueError(
                f"sms cap {f.selective_cap:g} Hz is too low for m = {config.m}: the rows "
                f"would need impedances above {SMS_MAX_RATIO / (1 + SMS_MAX_RATIO):.4f}, "
                f"where MuJoCo's solver loses accuracy. Use at least {floor:.4g} Hz, or "
                "'sms' (automatic)."
            )
        return f.selective_cap
    return max(_automatic_cap(params, config), floor)


@functools.lru_cache(maxsize=64)
def _automatic_cap(params: TyreParams, config: TyreModelConfig) -> float:
    """The accuracy- and gap-bound cap of :func:`selective_cap` [Hz].

    Cached: building one model asks for it four times (timestep, stable step, tendon
    damping, the rows), each a bisection of about 30 Bloch spectra.
    """
    f = config.formulation
    scale = inertia_scale(params, config, f)
    k_n, mass_n, _, g_n = _bloch_parts(params, config, Formulation(band=f.band), 1.0)
    exact = _omega(k_n, mass_n, g_n)
    # The modes held to the band: moving (n = 0, 1 are zero modes without a foundation)
    # and below its top, in every group; per n the lowest ones (the spectra ascend per n,
    # and the levers move no mode across the band's).
    held = (exact > 0.0) & (exact < 2.0 * np.pi * f.band)
    if not np.any(held):
        raise ValueError(
            f"the accuracy band (0-{f.band:g} Hz) holds no mode of this belt: its lowest "
            f"mode is at {exact[exact > 0].min() / (2 * np.pi):.4g} Hz. Widen the band "
            "(formulation 'band=B') or give the cap ('sms=F')."
        )
    width = exact.shape[1]

    def error(formulation: Formulation, omega_c: float | None = None) -> float:
        k_n, mass_n, _, g_n = _bloch_parts(params, config, formulation, scale, omega_c=omega_c)
        mine = _omega(k_n, mass_n, g_n)[:, :width]
        if mine.shape[1] < width:  # inextensible: the tangential group lies above the band
            mine = np.pad(mine, ((0, 0), (0, width - mine.shape[1])), constant_values=np.inf)
        return float(np.max(np.abs(mine[held] / exact[held] - 1.0)))

    others = error(dataclasses.replace(f, selective_mass=False))
    if others >= SMS_ACCURACY:
        raise ValueError(
            f"the levers of {f.canonical()!r} other than 'sms' alone move a mode below "
            f"{f.band:g} Hz by {100 * others:.3g} % (the band allows "
            f"{100 * SMS_ACCURACY:g} %): give the cap ('sms=F') or drop a lever."
        )
    lo = hi = SMS_GAP * float(exact[held].max())
    while error(f, hi) > SMS_ACCURACY:
        lo, hi = hi, 2.0 * hi
    while hi / lo > 1.0 + 1e-6:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if error(f, mid) <= SMS_ACCURACY else (mid, hi)
    return hi / (2.0 * np.pi)


def selective_cap_floor(params: TyreParams, config: TyreModelConfig) -> float:
    """Lowest ``sms`` cap whose rows keep inertia ratios x <= :data:`SMS_MAX_RATIO` [Hz].

    x = (k / omega_c^2) c^T M^-1 c of the stiffest element tendon (lumped masses) grows
    as m^2 at a fixed cap; the floor is 1887 Hz at m = 512, below the automatic cap up to
    m = 256.
    """
    f = config.formulation
    mass = node_mass(params, config, f)
    own = [
        k * _lumped_weight(v, mass)
        for v, k in stiffness_pieces(params, config, f.inextensible)
        if k > 0.0
    ]
    if not own:
        raise ValueError(
            f"'sms' adds no inertia to the {config.belt.value} belt with 'inextensible': "
            "its element stiffness is all membrane, which the constraint holds. Drop one "
            "of the two levers."
        )
    return math.sqrt(max(own) / SMS_MAX_RATIO) / (2.0 * math.pi)


def _omega_10(params: TyreParams, config: TyreModelConfig) -> float:
    """Radial n = min(10, m/2) of the exact lumped belt [rad/s]."""
    sp = fe.bloch_spectrum(params, config.belt, config.m, mass="lumped")
    return float(2.0 * np.pi * sp.freq_hz[min(MODAL_N_MAX, config.m // 2), 0])


def radial_errors(
    params: TyreParams, config: TyreModelConfig, *, n_max: int = MODAL_N_MAX
) -> np.ndarray:
    """Relative error of the formulation's radial modes against the exact lumped model.

    Returns:
        (f_formulation / f_exact - 1) for n = 0..min(n_max, m/2), shape (n_max + 1,) [-].
    """
    exact = fe.bloch_spectrum(params, config.belt, config.m, mass="lumped").freq_hz[:, 0]
    mine = spectrum(params, config).radial_omega / (2.0 * np.pi)
    top = min(n_max, config.m // 2) + 1
    return mine[:top] / exact[:top] - 1.0


def radial_damping(
    params: TyreParams, config: TyreModelConfig, *, n_max: int = MODAL_N_MAX
) -> np.ndarray:
    """Damping ratios of the radial modes from the joint damping (sidewall, hinge).

    Continuous time, constraints held, tendon damping (beta K) left out.

    Returns:
        zeta for n = 0..min(n_max, m/2), shape (n_max + 1,) [-].
    """
    f = config.formulation
    k_n, mass_n, damp, g_n = _bloch_parts(params, config, f, inertia_scale(params, config, f))
    z = _reduce(k_n, g_n)
    top = min(n_max, config.m // 2) + 1
    out = []
    for k, mm, zz in zip(k_n[:top], mass_n[:top], z[:top], strict=True):
        zh = np.conj(zz.T)
        kr, mr, cr = zh @ k @ zz, zh @ mm @ zz, zh @ (damp[:, None] * zz)
        r = kr.shape[0]
        minv = np.linalg.inv(mr)
        a = np.block([[np.zeros((r, r)), np.eye(r)], [-minv @ kr, -minv @ cr]])
        s = np.linalg.eigvals(a)
        s = s[np.abs(s) > 0]
        first = s[np.argmin(np.abs(s))]  # the radial (lowest) mode
        out.append(-first.real / abs(first))
    return np.array(out)


def _spectral_radius(k_n, mass_n, c_implicit, c_total, z, h: float) -> float:
    """Largest |eigenvalue| of the semi-implicit Euler map with partly implicit damping.

    v+ = v + h (M + h C_imp)^-1 (-K q - C v), q+ = q + h v+, per wave number.
    """
    zh = np.conj(np.swapaxes(z, 1, 2))
    kr, mr = zh @ k_n @ z, zh @ mass_n @ z
    ci, ct = zh @ c_implicit @ z, zh @ c_total @ z
    r = kr.shape[1]
    eye = np.broadcast_to(np.eye(r), kr.shape)
    minv = np.linalg.inv(mr + h * ci)
    avq, avv = -h * minv @ kr, eye - h * minv @ ct
    top = np.concatenate([eye + h * avq, h * avv], axis=2)
    bottom = np.concatenate([avq, avv], axis=2)
    a = np.concatenate([top, bottom], axis=1)
    return float(np.abs(np.linalg.eigvals(a)).max())


def stable_timestep(
    params: TyreParams,
    config: TyreModelConfig,
    *,
    rtol: float = 1e-3,
    tendon_damping: str | None = None,
) -> float:
    """Largest stable step of the explicit-stiffness integrators for the linear belt [s].

    Semi-implicit Euler on a fixed rim with the constraints held exactly, as MuJoCo does
    it: joint damping (sidewall, hinge) implicit; the tendon damping beta K explicit, but
    under implicit and implicitfast in MuJoCo 4.1 its part inside the mass matrix's
    sparsity (each node's own block) implicit (MuJoCo 4.2: all explicit). Found by
    bisection on the spectral radius of the per-wave-number map. The brush tread's radial
    stiffness is part of it (on every node, :func:`_tread_radial`); MuJoCo's contact and
    the soft constraints' own dynamics (stable for timeconst >= 2 h) are not.

    Args:
        params: The tyre.
        config: The model (formulation, integrator, damping, m).
        rtol: Relative tolerance of the bisection [-].
        tendon_damping: How the implicit integrators take the tendon damping, one of
            :data:`tyremjc.model.engine.TREATMENTS`; None: as the installed MuJoCo does
            (:func:`tyremjc.model.engine.tendon_damping`, asked only for those
            integrators).

    Returns:
        The step [s], to a relative tolerance rtol.
    """
    f = config.formulation
    k_n, mass_n, damp, g_n = _bloch_parts(params, config, f, inertia_scale(params, config, f))
    k_n = k_n + np.diag(_tread_radial(params, config))  # the bound only, not the cap's spectrum
    z = _reduce(k_n, g_n)
    c_tendon, c_self = _tendon_damping(params, config, f)
    joint = np.diag(damp).astype(complex)
    c_total = joint + c_tendon
    c_implicit = np.broadcast_to(joint, k_n.shape)
    if config.integrator in (Integrator.IMPLICIT, Integrator.IMPLICITFAST):
        treatment = engine.tendon_damping() if tendon_damping is None else tendon_damping
        if treatment not in engine.TREATMENTS:
            raise ValueError(
                f"tendon_damping must be one of {list(engine.TREATMENTS)}, got {treatment!r}."
            )
        if treatment == "blocks":
            c_implicit = c_implicit + c_self
        elif treatment == "full":
            c_implicit = np.broadcast_to(c_total, k_n.shape)

    def stable(h: float) -> bool:
        return _spectral_radius(k_n, mass_n, c_implicit, c_total, z, h) <= 1.0 + 1e-9

    w = spectrum(params, config).omega_max
    zeta = 0.5 * (0.0 if f.joint_damping else config.damping) * w
    lo = 0.5 * (2.0 / w) * (math.sqrt(1.0 + zeta * zeta) - zeta)  # stable: half the bound
    while not stable(lo):
        lo *= 0.5
    hi = 2.0 * lo
    while stable(hi) and hi < 1.0:
        lo, hi = hi, 2.0 * hi
    while hi / lo > 1.0 + rtol:
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if stable(mid) else (lo, mid)
    return lo


def timestep(params: TyreParams, config: TyreModelConfig) -> float:
    """Automatic timestep of a formulation (``TyreModelConfig.timestep = None``) [s].

    Explicit-stiffness integrators: :data:`STABILITY_SAFETY` x :func:`stable_timestep`,
    at most :data:`EXPLICIT_ACCURACY` / (2 pi B), B the accuracy band's top
    (``Formulation.band``). ``discrete``: :data:`DISCRETE_ACCURACY` / omega(radial
    n = 10). With contact, at most half the tread contact time constant.
    """
    if config.integrator is Integrator.DISCRETE:
        h = DISCRETE_ACCURACY / _omega_10(params, config)
    else:
        top = 2.0 * np.pi * config.formulation.band
        h = min(STABILITY_SAFETY * stable_timestep(params, config), EXPLICIT_ACCURACY / top)
    if config.dims == 3 and config.integrator is not Integrator.DISCRETE:
        omega_c = 2.0 * np.pi * selective_cap(params, config)
        h = min(h, STABILITY_SAFETY * out_of_plane.sms_stable_timestep(params, config, omega_c))
    if config.contact:
        h = min(h, 0.5 * config.tread.timeconst)
    return h
