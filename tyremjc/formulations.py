r"""Faster formulations of the generated tyre: what sets the stable step, and the levers.

The exact model (:func:`tyremjc.model.build_spec`) is the lumped finite-element twin with
every belt stiffness a tendon spring. Euler, implicit and implicitfast integrate that
stiffness explicitly, so the step must satisfy :math:`h < 2/\omega_{\max}`. With Table 1
and m = 64 the three modal groups of the beam+string belt peak at 8.8e3 (radial),
7.7e4 (tangential, membrane) and 1.33e5 rad/s (rotation, the tiny rotary inertia
:math:`\rho I\,ds` of the hinges); all three grow as m, the radial one as m^2. The
formulation (``TyreModelConfig.formulation``) is a ``+``-joined list of levers, applied by
:func:`apply` to the built spec; each lever and its cost is measured in
``docs/performance.md``:

``inextensible``
    The membrane tendons are replaced by soft equality constraints holding each element's
    axial strain :math:`(u_j - u_i)\cdot t` at zero (paper eq. 5, :math:`u_\theta' = -u_r`
    in the limit), which MuJoCo's constraint solver treats implicitly. Element stiffness
    is rebuilt as one axial tendon per element (``axial_iii``, stiffness 0, the equality's
    subject) plus the eigen-tendons of the bending part alone (``bend_iii_kj``); the
    string tendons are kept. Constraint ``solref = (2 h, 1)`` (the refsafe minimum) and a
    constant impedance ``solimp = (0.999, 0.999, ...)``: the residual stretch under a force
    is :math:`(1 - d)\,t_c^2` times its unconstrained acceleration, stiffer than the real
    membrane for the low modes. Removes the tangential group; the radial modes rise by at
    most 0.15 % (n = 1). The membrane's share of ``damping`` (beta EA/l) is dropped.
``rotary=S``
    The rotary inertia of the hinge DOFs is scaled by S. Cheap but costly: the rotation
    group falls as :math:`1/\sqrt S` and the radial modes fall by about 0.04 % x S at n = 10.
``relrot`` or ``relrot=S``
    The hinge coordinate becomes the section rotation *relative to the mean chord rotation*
    of the two adjacent elements, :math:`\psi_k = \varphi_k - \tfrac12(\beta_{k-1,k} +
    \beta_{k,k+1})` with :math:`\beta = (v_j - v_i)/l`, and its inertia is scaled by S.
    The change of coordinates is exact for the stiffness (the element tendons are rewritten
    over the translations of nodes k-1..k+2 and the two hinges); only the rotary inertia is
    now attached to :math:`\psi`, which smooth (low-n) deformations barely move, so S can
    push the rotation group down to the radial band: at m = 64, S = 200 costs 0.005 % on top
    of the 0.04 % of attaching the (tiny) true rotary inertia to :math:`\psi` instead of
    :math:`\varphi`. Without a value S comes from :func:`relative_scale`. Cost: the tread
    capsules turn with :math:`\psi`, not with the section, so they do not lie flat in the
    contact patch and a contact moment no longer reaches the translations; in the default
    drop test (m = 64) the peak deflection falls by about 10 % and the static one by 17 %.
``hingedamp=B``
    Joint damping :math:`c = B \cdot 8EI/l` on every hinge (implicit under all integrators),
    which stabilises the rotation group beyond :math:`2/\omega` at the price of damping
    the radial modes (zeta about 12 % at n = 10 for B = 5e-5 s).
``jointdamp``
    The stiffness-proportional damping beta (``TyreModelConfig.damping``) moves from the
    tendons to the hinge joints: beta times each hinge's diagonal belt stiffness. Tendon
    damping is explicit (it lowers the stable step) and implicitfast assembles its
    derivatives every step (a fifth to a quarter of the step time at m = 64); joint damping
    is implicit and free. The rotation group keeps its damping; the radial modes n <= 10
    are unchanged to 0.1 % of their damping ratio, but the high radial and tangential
    modes lose theirs (the sidewall damping remains). Putting beta K_jj on the slides too
    would not be modal: it doubles the damping of the low radial modes at m = 128.

``sms`` or ``sms=F``
    Selective mass scaling (known from explicit finite elements): every element tendon t
    (stiffness k_t, coefficients c_t) gets the inertia (k_t / omega_c^2) c_t c_t^T, in
    all M + K_el / omega_c^2. A mode of element stiffness share omega_el^2 then has
    omega^2 = omega_el^2 / (1 + omega_el^2 / omega_c^2) + the rest: the low modes barely
    move while every element mode, membrane, rotation and radial zig-zag alike, is capped
    at omega_c, so the stable step no longer shrinks with m (up to m = 256 with Table 1).
    The stiffness is exactly the exact model's. The cap f_c = omega_c / 2 pi [Hz] is F,
    or automatic (:func:`selective_cap`): the lowest that lowers the radial modes n <= 10
    by at most :data:`SMS_ACCURACY` = 1 %, 1240 Hz with Table 1 for m = 64 to 256, which
    gives a stable step of 2.5e-4 s; raised at coarse m (a gap above the radial band) and
    at m >= 512 (a floor that keeps MuJoCo's solver accurate). MuJoCo's mass matrix only
    holds couplings along the kinematic tree, so the inertia comes from one equality row
    per tendon with
    ``solref = (0, -B)`` (no reference stiffness): the constraint solver adds
    J^T R^-1 J to the mass, and the impedance is set from MuJoCo's own ``invweight0`` so
    that R^-1 is exactly k_t / omega_c^2 (:func:`_add_selective_mass`). The tendons' beta
    damping moves onto the rows (B), since implicit and implicitfast would otherwise
    treat it implicitly with the bare mass matrix. Costs: one constraint row per element
    tendon (3 m, about 40 % of the step at m = 128), and the pretension string keeps no
    row (it carries much of the low modes' stiffness, and its own frequency grows only
    as m). Excludes ``relrot``, ``jointdamp`` and ``hingedamp``.

``fast`` is ``inextensible+relrot+jointdamp``. The ``discrete`` integrator (implicit in
stiffness) is chosen with ``TyreModelConfig.integrator`` and changes only the automatic
timestep here (:func:`timestep`).

Every formulation is block-circulant like the exact belt, so :func:`spectrum` solves it per
wave number exactly (Bloch): its frequencies, the stable timestep of the explicit
integrators (:func:`stable_timestep`) and the radial accuracy against the exact model
(:func:`radial_errors`) cost O(m). :func:`model_modes` checks the MuJoCo model itself:
MuJoCo's stiffness and mass (``mjd_inverseFD``), the inertia of the ``sms`` rows
(1 / R of each row, from the solver) added to the mass, projected on the null space of
the other equality constraints' Jacobian.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable

import mujoco
import numpy as np
import scipy.linalg

from tyremjc import _naming as names
from tyremjc import elements
from tyremjc import fe
from tyremjc import modeid
from tyremjc.params import TyreParams

__all__ = [
    "CONSTRAINT_IMPEDANCE",
    "DISCRETE_ACCURACY",
    "EXPLICIT_ACCURACY",
    "Formulation",
    "FormulationModes",
    "FormulationSpectrum",
    "PRESETS",
    "RELROT_GAP",
    "SMS_ACCURACY",
    "SMS_GAP",
    "SMS_MAX_RATIO",
    "SMS_MIN_RATIO",
    "STABILITY_SAFETY",
    "apply",
    "axial_tendon_name",
    "bending_tendon_name",
    "hinge_stiffness",
    "inextensible_equality_name",
    "joint_to_polar",
    "model_modes",
    "parse",
    "parse_formulation",
    "radial_damping",
    "radial_errors",
    "relative_scale",
    "selective_cap",
    "selective_cap_floor",
    "sms_equality_name",
    "sms_inertia",
    "spectrum",
    "stable_timestep",
    "timestep",
]

#: Named formulations and what they stand for.
PRESETS = {"fast": "inextensible+relrot+jointdamp"}
#: Constant impedance (solimp dmin = dmax) of the inextensibility constraints [-].
CONSTRAINT_IMPEDANCE = 0.999
#: Automatic timestep of the explicit-stiffness integrators: this share of the stable one.
STABILITY_SAFETY = 0.85
#: ... and at most this over omega of radial n = 10: semi-implicit Euler then advances that
#: mode's phase by (omega h)^2 / 24 = 0.84 % too fast [-].
EXPLICIT_ACCURACY = 0.45
#: Automatic timestep of the ``discrete`` integrator, omega(n = 10) h [-]: its map acts like
#: backward Euler on the resolved modes (frequency -0.9 %, numerical damping zeta = 10 %).
DISCRETE_ACCURACY = 0.2
#: Automatic ``relrot`` scale keeps the rotation group above this multiple of radial n = 10.
RELROT_GAP = 4.5
#: Highest radial modal number whose accuracy the formulations are held to [-].
MODAL_N_MAX = 10
#: Automatic ``sms`` cap: the radial modes n <= 10 fall by at most this share [-].
SMS_ACCURACY = 0.01
#: ... and the cap is at least this multiple of the highest radial mode held to it [-].
SMS_GAP = 3.0
#: Inertia ratios x = a_t invweight0_t of an ``sms`` row that MuJoCo's impedance range
#: [mjMINIMP, mjMAXIMP] = [1e-4, 0.9999] can express, d = x / (1 + x) [-].
SMS_MIN_RATIO = mujoco.mjMINIMP / (1.0 - mujoco.mjMINIMP)
#: Largest inertia ratio of an ``sms`` row the cap may need (impedance 0.9998). Closer to
#: MuJoCo's own limit (x = 9999) the constraint solver loses accuracy: the m = 512 drop
#: with rows clamped at 9999 diverged after 0.08 s, with x <= 5000 it ran [-].
SMS_MAX_RATIO = 5000.0

_TOKENS = (
    "inextensible",
    "rotary=S",
    "relrot",
    "relrot=S",
    "hingedamp=B",
    "jointdamp",
    "sms",
    "sms=F",
)
_KINDS = ("radial", "tangential", "rotation")


def axial_tendon_name(i: int) -> str:
    """Axial-strain tendon of element i (``inextensible``), e.g. ``axial_007``."""
    return f"axial_{i:03d}"


def bending_tendon_name(i: int, j: int) -> str:
    """Tendon j (eigenpair of the bending part) of element i (``inextensible``)."""
    return f"bend_{i:03d}_k{j}"


def inextensible_equality_name(i: int) -> str:
    """Equality constraint holding the axial strain of element i at zero."""
    return f"inext_{i:03d}"


def sms_equality_name(tendon: str) -> str:
    """Inertia-only equality row of ``sms`` on a tendon, e.g. ``sms_elem_007_k1``."""
    return f"sms_{tendon}"


@dataclasses.dataclass(frozen=True, kw_only=True)
class Formulation:
    """The levers of a formulation (see the module docstring).

    Attributes:
        inextensible: Membrane as soft equality constraints [-].
        rotary_scale: Scale of the (absolute) hinge rotary inertia, >= 1, or None [-].
        relative_rotation: Hinge coordinate relative to the mean chord rotation [-].
        relative_scale: Inertia scale of the relative hinge coordinate, >= 1; None picks
            :func:`relative_scale` [-].
        hinge_damping: B of the hinge joint damping B * 8EI/l, >= 0 [s].
        joint_damping: Stiffness-proportional damping beta (``TyreModelConfig.damping``)
            on the hinge joints (beta times each hinge's diagonal belt stiffness) instead
            of the tendons [-].
        selective_mass: Selective mass scaling: inertia K_t / omega_c^2 on each stiff belt
            tendon t, as an inertia-only equality constraint [-].
        selective_cap: The cap f_c = omega_c / (2 pi) of ``selective_mass``, > 0; None
            picks :func:`selective_cap` [Hz].
    """

    inextensible: bool = False
    rotary_scale: float | None = None
    relative_rotation: bool = False
    relative_scale: float | None = None
    hinge_damping: float = 0.0
    joint_damping: bool = False
    selective_mass: bool = False
    selective_cap: float | None = None

    def __post_init__(self) -> None:
        """Validates the levers."""
        for name in ("rotary_scale", "relative_scale"):
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and value >= 1.0):
                raise ValueError(f"{name} must be a finite number >= 1, got {value!r}.")
        if self.rotary_scale is not None and self.relative_rotation:
            raise ValueError("'rotary' and 'relrot' exclude each other; choose one.")
        if self.relative_scale is not None and not self.relative_rotation:
            raise ValueError("relative_scale needs relative_rotation=True.")
        if not (math.isfinite(self.hinge_damping) and self.hinge_damping >= 0.0):
            raise ValueError(f"hinge_damping must be in [0, inf) s, got {self.hinge_damping!r}.")
        if self.selective_cap is not None:
            if not self.selective_mass:
                raise ValueError("selective_cap needs selective_mass=True.")
            if not (math.isfinite(self.selective_cap) and self.selective_cap > 0.0):
                raise ValueError(
                    f"selective_cap must be in (0, inf) Hz, got {self.selective_cap!r}."
                )
        if self.selective_mass and self.relative_rotation:
            raise ValueError(
                "'sms' and 'relrot' exclude each other: the added inertia is built on the "
                "absolute hinge coordinates; choose one."
            )
        if self.selective_mass and (self.joint_damping or self.hinge_damping > 0.0):
            raise ValueError(
                "'sms' excludes 'jointdamp' and 'hingedamp': MuJoCo applies joint damping "
                "implicitly with the mass matrix alone, and on the hinges h c is far above "
                "their own inertia, which fights the added inertia (the drop's axle moved "
                "by 47 mm); sms carries beta on its rows instead."
            )

    @property
    def is_exact(self) -> bool:
        """Whether no lever is set (the exact model)."""
        return self == Formulation()

    @property
    def needs_rotation(self) -> bool:
        """Whether a lever acts on the hinge DOFs (beam belts only)."""
        return self.rotary_scale is not None or self.relative_rotation or self.hinge_damping > 0.0

    def canonical(self) -> str:
        """The canonical string, e.g. ``inextensible+relrot=200``; ``exact`` if none."""
        parts = []
        if self.inextensible:
            parts.append("inextensible")
        if self.rotary_scale is not None:
            parts.append(f"rotary={_text(self.rotary_scale)}")
        if self.relative_rotation:
            parts.append(
                "relrot" + ("" if self.relative_scale is None else f"={_text(self.relative_scale)}")
            )
        if self.hinge_damping > 0.0:
            parts.append(f"hingedamp={_text(self.hinge_damping)}")
        if self.joint_damping:
            parts.append("jointdamp")
        if self.selective_mass:
            parts.append(
                "sms" + ("" if self.selective_cap is None else f"={_text(self.selective_cap)}")
            )
        return "+".join(parts) or "exact"


def _text(value: float) -> str:
    """A lever's number for the canonical string: 12 digits, no '+' (the lever separator)."""
    return f"{value:.12g}".replace("e+", "e")


def _number(token: str, text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise ValueError(
            f"formulation lever {token!r} needs a number after '=', got {text!r}."
        ) from None


def parse_formulation(value: str | Formulation) -> Formulation:
    """Parses a formulation string (or passes a :class:`Formulation` through).

    Args:
        value: ``exact``, a preset (``fast``) or ``+``-joined levers: ``inextensible``,
            ``rotary=S``, ``relrot``, ``relrot=S``, ``hingedamp=B``, ``jointdamp``,
            ``sms``, ``sms=F``.

    Returns:
        The levers.

    Raises:
        TypeError: If value is not a string or Formulation.
        ValueError: For an unknown or repeated lever, or a bad number.
    """
    if isinstance(value, Formulation):
        return value
    if not isinstance(value, str):
        raise TypeError(f"formulation must be a string, got {value!r}.")
    text = value.strip().lower()
    text = PRESETS.get(text, text)
    if text == "exact":
        return Formulation()
    fields: dict[str, object] = {}
    for token in text.split("+"):
        key, sep, arg = token.strip().partition("=")
        known = {"inextensible": "inextensible", "rotary": "rotary_scale"}
        known |= {"relrot": "relative_rotation", "hingedamp": "hinge_damping"}
        known |= {"jointdamp": "joint_damping", "sms": "selective_mass"}
        if key not in known:
            raise ValueError(
                f"unknown formulation lever {token.strip()!r} in {value!r}; valid: 'exact', "
                f"the presets {sorted(PRESETS)}, or '+'-joined levers {list(_TOKENS)}."
            )
        if known[key] in fields:
            raise ValueError(f"formulation lever {key!r} given twice in {value!r}.")
        if sep and not arg:
            raise ValueError(f"formulation lever {token.strip()!r} needs a number after '='.")
        if key in ("inextensible", "jointdamp"):
            if arg:
                raise ValueError(f"{key!r} takes no value, got {token.strip()!r}.")
            fields[known[key]] = True
        elif key == "relrot":
            fields["relative_rotation"] = True
            if arg:
                fields["relative_scale"] = _number(token, arg)
        elif key == "sms":
            fields["selective_mass"] = True
            if arg:
                fields["selective_cap"] = _number(token, arg)
        elif not arg:
            raise ValueError(f"formulation lever {key!r} needs a value, e.g. '{key}=16'.")
        else:
            fields[known[key]] = _number(token, arg)
    return Formulation(**fields)


def parse(value: str) -> str:
    """Returns the canonical formulation string (see :func:`parse_formulation`)."""
    return parse_formulation(value).canonical()


def _config_formulation(config) -> Formulation:
    return parse_formulation(config.formulation)


def hinge_stiffness(params: TyreParams, m: int) -> float:
    """Diagonal hinge stiffness of the beam belt, 8EI/l (two elements, 4EI/l each) [N m/rad]."""
    return 8.0 * params.bending_stiffness / elements.chord_length(params, m)


def _axial_coef(m: int, a: int) -> np.ndarray:
    """Element axial elongation u_j - u_i over the polar DOFs of its two nodes, (2a,)."""
    t = elements.element_to_polar(m, a)
    return t[a] - t[0]


def _stiffness_pieces(
    params: TyreParams, config, inextensible: bool
) -> list[tuple[np.ndarray, float]]:
    """Element tendons (coefficients over the 2a polar DOFs, stiffness) without pretension."""
    from tyremjc.model import element_tendons

    if not inextensible:
        return element_tendons(params, config.belt, config.m)
    a, m = config.belt.dofs_per_node, config.m
    k_el = elements.polar_element_stiffness(params, config.belt, m, include_string=False)
    g = _axial_coef(m, a)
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


def _stencil(params: TyreParams, m: int, a: int) -> np.ndarray:
    return _chord_stencil(m, a) / params.radius


# Bloch model of a formulation -------------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class FormulationSpectrum:
    """Exact frequencies of a formulation on a fixed rim, by wave number (Bloch).

    Attributes:
        n: Wave numbers 0..m/2, shape (m/2 + 1,) [-].
        omega: Angular frequencies ascending per n, shape (m/2 + 1, a or a - 1) [rad/s]
            (one column fewer with ``inextensible``); column 0 is the radial group.
        rotary_scale: Inertia scale of the hinge DOFs used [-].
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


def _sms_rows(
    params: TyreParams, config, f: Formulation, omega_c: float, mass: np.ndarray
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
    for j, (v, k) in enumerate(_stiffness_pieces(params, config, f.inextensible)):
        x = k * _lumped_weight(v, mass) / omega_c**2
        if x >= SMS_MIN_RATIO:
            rows.append((named(j), v, k))
    return rows


def _bloch_parts(
    params: TyreParams, config, f: Formulation, scale: float, *, omega_c: float | None = None
):
    """(K(n), M(n), C diagonal, G(n) or None); the relrot change of coordinates applied.

    M(n) is the lumped node mass plus, with ``sms``, the added inertia of its rows at the
    cap omega_c (:func:`selective_cap` if None) [rad/s].
    """
    from tyremjc.model import pretension_tendons

    belt, m = config.belt, config.m
    a = belt.dofs_per_node
    k_el = np.zeros((2 * a, 2 * a))
    k_pos = np.zeros((2 * a, 2 * a))  # positive pieces: those that carry tendon damping
    for v, k in _stiffness_pieces(params, config, f.inextensible) + pretension_tendons(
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
        for _, v, k in _sms_rows(params, config, f, omega_c, mass):
            m_el += (k / omega_c**2) * np.outer(v, v)
        mass_n += _assemble(m_el, e, a)
    damp = np.zeros(a)
    if a == 3:
        damp[2] = f.hinge_damping * hinge_stiffness(params, m)
    ds = elements.node_spacing(params, m)
    damp[:2] += config.sidewall_damping * ds
    if config.foundation:
        damp[:2] += config.damping * elements.foundation_node_stiffness(params, belt, m)[:2]
    if f.joint_damping and config.damping > 0:
        damp[a - 1] += config.damping * _belt_bloch(k_pos, nn, e, m, a, params, f)[1][a - 1, a - 1]
    g_n = None
    if f.inextensible:
        g = _axial_coef(m, a)
        g_n = (g[:a] + g[a:] * e[:, :, 0])[:, None, :]  # (n, 1, a)
    if f.relative_rotation:
        s = _stencil(params, m, a)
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
        s = _stencil(params, m, a)
        phase = np.exp(2j * np.pi * nn[:, None] * np.array([-1, 0, 1])[None, :] / m)
        t_n = np.broadcast_to(np.eye(a, dtype=complex), (nn.size, a, a)).copy()
        t_n[:, 2, :2] = np.einsum("nd,dk->nk", phase, s)
        k_b = np.conj(np.swapaxes(t_n, 1, 2)) @ k_b @ t_n
    # Lag-0 term of the inverse DFT over all m wave numbers (n and m - n alike).
    weight = np.array([modeid.multiplicity(int(n), m) for n in nn], dtype=float)
    block = np.einsum("n,nij->ij", weight, k_b) / m
    return k_b, 0.5 * (block + np.conj(block.T)).real


def _tendon_damping(params: TyreParams, config, f: Formulation) -> tuple[np.ndarray, np.ndarray]:
    """Belt damping beta K_belt(n), and the node self-block of its passive (tendon) part.

    With ``sms`` the damping of the tendons with a row is carried by the row (explicit in
    every integrator), so only the other tendons count towards the self-block that
    implicit and implicitfast treat implicitly. Zeros without damping.
    """
    from tyremjc.model import pretension_tendons

    a, m = config.belt.dofs_per_node, config.m
    beta = 0.0 if f.joint_damping else config.damping
    k_pos = np.zeros((2 * a, 2 * a))
    for v, k in _stiffness_pieces(params, config, f.inextensible) + pretension_tendons(
        params, config
    ):
        k_pos += max(k, 0.0) * np.outer(v, v)
    k_passive = k_pos.copy()
    if f.selective_mass:
        omega_c = 2.0 * math.pi * selective_cap(params, config)
        for _, v, k in _sms_rows(params, config, f, omega_c, _node_mass(params, config, f)):
            k_passive -= k * np.outer(v, v)
    nn = np.arange(m // 2 + 1)
    e = np.exp(2j * np.pi * nn / m)[:, None, None]
    k_b = _belt_bloch(k_pos, nn, e, m, a, params, f)[0]
    block = _belt_bloch(k_passive, nn, e, m, a, params, f)[1]
    return beta * k_b, beta * block


def _node_mass(params: TyreParams, config, f: Formulation) -> np.ndarray:
    """Lumped node mass with the hinge inertia scale of the formulation, (a,) [kg, kg m^2]."""
    mass = elements.lumped_node_mass(params, config.belt, config.m).astype(float)
    if config.belt.has_rotation:
        mass[2] *= _inertia_scale(params, config, f)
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
    config,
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
    f = _config_formulation(config)
    if scale is None:
        scale = _inertia_scale(params, config, f)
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


def relative_scale(params: TyreParams, config) -> float:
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
    k_n, mass_n, _, _ = _bloch_parts(params, config, _config_formulation(config), 1.0)
    k_phi = np.max(k_n[:, 2, 2].real)
    w_rot = math.sqrt(k_phi / mass_n[0, 2, 2].real)
    band = spectrum(params, config, scale=1e12)
    w_rest = float(band.omega[:, -1].max())
    w10 = _omega_10(params, config)
    target = max(w_rest, RELROT_GAP * w10)
    return max(1.0, (w_rot / target) ** 2)


def _inertia_scale(params: TyreParams, config, f: Formulation) -> float:
    if f.rotary_scale is not None:
        return f.rotary_scale
    if f.relative_rotation:
        return f.relative_scale if f.relative_scale is not None else relative_scale(params, config)
    return 1.0


def selective_cap(params: TyreParams, config) -> float:
    """The cap f_c of ``sms``: the configured one, else automatic [Hz].

    Automatic: the lowest cap at which the added inertia lowers no radial mode
    n <= min(10, m/2) by more than :data:`SMS_ACCURACY` (the other levers of the
    formulation kept; Bloch, bisection to 1e-6), but at least :data:`SMS_GAP` times the
    highest of those radial modes, so that the capped groups stay above the radial band
    (at m = 8 a cap just above it made the drop's peak force 36 % too high). The lowering
    is about (omega_el(n) / omega_c)^2 / 2, where omega_el(n)^2 is the share of the mode's
    stiffness carried by the rows: with Table 1 the cap is 1240 Hz for m = 64 to 256
    (1218 Hz at m = 32; the gap sets it below). It is raised to
    :func:`selective_cap_floor` where that is higher (m >= 512).

    Raises:
        ValueError: If the formulation has no ``sms``, or its cap is below the floor.
    """
    f = _config_formulation(config)
    if not f.selective_mass:
        raise ValueError(f"formulation {f.canonical()!r} has no 'sms' lever.")
    floor = selective_cap_floor(params, config)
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
def _automatic_cap(params: TyreParams, config) -> float:
    """The accuracy- and gap-bound cap of :func:`selective_cap` [Hz].

    Cached: building one model asks for it four times (timestep, stable step, tendon
    damping, the rows), each a bisection of about 30 Bloch spectra.
    """
    f = _config_formulation(config)
    scale = _inertia_scale(params, config, f)
    top = min(MODAL_N_MAX, config.m // 2) + 1
    k_n, mass_n, _, g_n = _bloch_parts(
        params, config, dataclasses.replace(f, selective_mass=False), scale
    )
    plain = _omega(k_n[:top], mass_n[:top], None if g_n is None else g_n[:top])[:, 0]
    moving = plain > 0.0  # n = 0, 1 are zero modes without a foundation

    def drop(omega_c: float) -> float:
        k_n, mass_n, _, g_n = _bloch_parts(params, config, f, scale, omega_c=omega_c)
        mine = _omega(k_n[:top], mass_n[:top], None if g_n is None else g_n[:top])[:, 0]
        return float(np.max(1.0 - mine[moving] / plain[moving]))

    lo = hi = SMS_GAP * float(plain[-1])
    while drop(hi) > SMS_ACCURACY:
        lo, hi = hi, 2.0 * hi
    while hi / lo > 1.0 + 1e-6:
        mid = math.sqrt(lo * hi)
        lo, hi = (lo, mid) if drop(mid) <= SMS_ACCURACY else (mid, hi)
    return hi / (2.0 * np.pi)


def selective_cap_floor(params: TyreParams, config) -> float:
    """Lowest ``sms`` cap whose rows keep inertia ratios x <= :data:`SMS_MAX_RATIO` [Hz].

    x = (k / omega_c^2) c^T M^-1 c of the stiffest element tendon (lumped masses) grows
    as m^2 at a fixed cap; the floor is 1887 Hz at m = 512, below the automatic cap up to
    m = 256.
    """
    f = _config_formulation(config)
    mass = _node_mass(params, config, f)
    own = [
        k * _lumped_weight(v, mass)
        for v, k in _stiffness_pieces(params, config, f.inextensible)
        if k > 0.0
    ]
    if not own:
        raise ValueError(
            f"'sms' adds no inertia to the {config.belt.value} belt with 'inextensible': "
            "its element stiffness is all membrane, which the constraint holds. Drop one "
            "of the two levers."
        )
    return math.sqrt(max(own) / SMS_MAX_RATIO) / (2.0 * math.pi)


def _omega_10(params: TyreParams, config) -> float:
    """Radial n = min(10, m/2) of the exact lumped belt [rad/s]."""
    sp = fe.bloch_spectrum(params, config.belt, config.m, mass="lumped")
    return float(2.0 * np.pi * sp.freq_hz[min(MODAL_N_MAX, config.m // 2), 0])


def radial_errors(params: TyreParams, config, *, n_max: int = MODAL_N_MAX) -> np.ndarray:
    """Relative error of the formulation's radial modes against the exact lumped model.

    Returns:
        (f_formulation / f_exact - 1) for n = 0..min(n_max, m/2), shape (n_max + 1,) [-].
    """
    exact = fe.bloch_spectrum(params, config.belt, config.m, mass="lumped").freq_hz[:, 0]
    mine = spectrum(params, config).radial_omega / (2.0 * np.pi)
    top = min(n_max, config.m // 2) + 1
    return mine[:top] / exact[:top] - 1.0


def radial_damping(params: TyreParams, config, *, n_max: int = MODAL_N_MAX) -> np.ndarray:
    """Damping ratios of the radial modes from the joint damping (sidewall, hinge).

    Continuous time, constraints held, tendon damping (beta K) left out.

    Returns:
        zeta for n = 0..min(n_max, m/2), shape (n_max + 1,) [-].
    """
    f = _config_formulation(config)
    k_n, mass_n, damp, g_n = _bloch_parts(params, config, f, _inertia_scale(params, config, f))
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


def stable_timestep(params: TyreParams, config, *, rtol: float = 1e-3) -> float:
    """Largest stable step of the explicit-stiffness integrators for the linear belt [s].

    Semi-implicit Euler on a fixed rim with the constraints held exactly, as MuJoCo does
    it: joint damping (sidewall, hinge) implicit; the tendon damping beta K explicit, but
    under implicit and implicitfast its part inside the mass matrix's sparsity (each node's
    own block) implicit. Found by bisection on the spectral radius of the per-wave-number
    map. Contact and the soft constraints' own dynamics (stable for timeconst >= 2 h) are
    not part of it.

    Returns:
        The step [s], to a relative tolerance rtol.
    """
    from tyremjc.model import Integrator

    f = _config_formulation(config)
    k_n, mass_n, damp, g_n = _bloch_parts(params, config, f, _inertia_scale(params, config, f))
    z = _reduce(k_n, g_n)
    c_tendon, c_self = _tendon_damping(params, config, f)
    joint = np.diag(damp).astype(complex)
    c_total = joint + c_tendon
    c_implicit = np.broadcast_to(joint, k_n.shape)
    if config.integrator in (Integrator.IMPLICIT, Integrator.IMPLICITFAST):
        c_implicit = c_implicit + c_self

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


def timestep(params: TyreParams, config) -> float:
    """Automatic timestep of a formulation (``TyreModelConfig.timestep = None``) [s].

    Explicit-stiffness integrators: :data:`STABILITY_SAFETY` x :func:`stable_timestep`,
    at most :data:`EXPLICIT_ACCURACY` / omega(radial n = 10). ``discrete``:
    :data:`DISCRETE_ACCURACY` / omega(radial n = 10). With contact, at most half the tread
    contact time constant.
    """
    from tyremjc.model import Integrator

    w10 = _omega_10(params, config)
    if config.integrator is Integrator.DISCRETE:
        h = DISCRETE_ACCURACY / w10
    else:
        h = min(STABILITY_SAFETY * stable_timestep(params, config), EXPLICIT_ACCURACY / w10)
    if config.contact:
        h = min(h, 0.5 * config.tread.timeconst)
    return h


# The generator hook ------------------------------------------------------------------------


def _expand(
    coef: np.ndarray, i: int, m: int, a: int, stencil: np.ndarray | None
) -> dict[str, float]:
    """Joint coefficients of an element tendon over nodes i, i+1 (relrot: i-1..i+2)."""
    out: dict[str, float] = {}

    def add(node: int, kind: str, c: float) -> None:
        if c != 0.0:
            key = names.node_joint_name(node % m, kind)
            out[key] = out.get(key, 0.0) + float(c)

    for side, node in ((0, i), (1, i + 1)):
        for k in range(a):
            c = coef[side * a + k]
            add(node, _KINDS[k], c)
            if k == 2 and stencil is not None:
                for d, row in zip((-1, 0, 1), stencil, strict=True):
                    add(node + d, "radial", c * row[0])
                    add(node + d, "tangential", c * row[1])
    return out


def apply(spec: mujoco.MjSpec, params: TyreParams, config) -> None:
    """Rewrites a built exact spec into the configured formulation (the generator hook).

    Called by :func:`tyremjc.model.build_spec` before the scene is added, after the
    option timestep is set (the constraint time constant is twice it).

    Raises:
        ValueError: For hinge levers on a truss belt.
    """
    f = _config_formulation(config)
    belt, m = config.belt, config.m
    if f.needs_rotation and not belt.has_rotation:
        raise ValueError(
            f"formulation {f.canonical()!r} acts on the hinge DOFs: it needs a beam belt "
            f"('beam' or 'beamstring'), got {belt.value!r}."
        )
    scale = _inertia_scale(params, config, f)
    _rebuild(spec, params, config, f)
    if f.joint_damping and config.damping > 0:
        _move_damping_to_joints(spec, config.damping, m)
    for i in range(m):
        body = spec.body(names.node_body_name(i))
        if scale != 1.0:
            body.inertia = [scale * x for x in body.inertia]
        if f.hinge_damping > 0.0:
            joint = spec.joint(names.node_joint_name(i, "rotation"))
            joint.damping[0] = joint.damping[0] + f.hinge_damping * hinge_stiffness(params, m)
    if f.selective_mass:
        _add_selective_mass(spec, params, config, f)


def _add_selective_mass(spec: mujoco.MjSpec, params: TyreParams, config, f: Formulation) -> None:
    """Adds the equality rows of ``sms``: inertia, and the tendons' beta damping.

    MuJoCo's constraint solver adds ``J^T R^-1 J`` to the mass matrix for an equality row
    with zero reference stiffness (``solref = (0, -B)``, the direct form): its acceleration
    residual is penalised with weight ``1 / R``, ``R = (1 - d) / d * invweight0``. A row on
    tendon t with ``d = x / (1 + x)``, ``x = (k_t / omega_c^2) invweight0_t``, adds
    exactly the inertia ``a_t c_t c_t^T``, ``a_t = k_t / omega_c^2``: in all,
    ``K_rows / omega_c^2``. The reference damping B / d of the row's acceleration is a
    force (B / d) a_t on its velocity; B = beta omega_c^2 d moves the tendon's damping
    beta k_t onto the row. Implicit and implicitfast would otherwise treat the tendon
    damping implicitly with the mass matrix alone, whose hinge inertia is far below
    h beta k: with the added inertia ignored there, the drop's axle moved by 2 mm
    (m = 128) against 0.35 mm under Euler.

    Raises:
        ValueError: If a row needs an impedance beyond MuJoCo's largest (a cap given too
            low for m).
    """
    omega_c = 2.0 * math.pi * selective_cap(params, config)
    rows = _sms_rows(params, config, f, omega_c, _node_mass(params, config, f))
    if not rows:
        advice = (
            "with 'inextensible' a truss's element stiffness is all membrane, held by the "
            "constraint: drop 'sms' or 'inextensible'"
            if f.inextensible
            else "give a lower cap ('sms=F', F in Hz) or drop 'sms'"
        )
        raise ValueError(
            f"'sms' adds no inertia to the {config.belt.value} belt (m = {config.m}) at the "
            f"cap {omega_c / (2 * math.pi):.4g} Hz: no element tendon is stiff enough for a "
            f"row; {advice}."
        )
    beta = config.damping
    model = spec.compile()  # for MuJoCo's own invweight0 of each tendon
    for i in range(config.m):
        for name_of, _, k in rows:
            tendon = name_of(i)
            weight = float(model.tendon_invweight0[model.tendon(tendon).id])
            x = k / omega_c**2 * weight
            if x > mujoco.mjMAXIMP / (1.0 - mujoco.mjMAXIMP):
                raise ValueError(
                    f"sms cap {omega_c / (2 * math.pi):.4g} Hz is too low for m = {config.m}: "
                    f"tendon {tendon!r} needs the constraint impedance {x / (1 + x):.6f}, "
                    f"above MuJoCo's largest {mujoco.mjMAXIMP}. Use 'sms' (automatic) or a "
                    f"cap of at least {selective_cap_floor(params, config):.4g} Hz."
                )
            d = x / (1.0 + x)
            eq = spec.add_equality(
                name=sms_equality_name(tendon),
                type=mujoco.mjtEq.mjEQ_TENDON,
                objtype=mujoco.mjtObj.mjOBJ_TENDON,
                name1=tendon,
            )
            eq.data[:] = 0.0
            # Direct reference (solref <= 0): no stiffness; damping b = B / d on the row's
            # acceleration, i.e. the force (B / d) a_t v_t = beta k_t v_t.
            eq.solref = [0.0, -beta * omega_c**2 * d]
            eq.solimp = [d, d, 0.001, 0.5, 2.0]
            spec.tendon(tendon).damping[0] = 0.0


def _move_damping_to_joints(spec: mujoco.MjSpec, beta: float, m: int) -> None:
    """Tendon damping off; hinge damping beta sum_t k_t c_t^2 (the hinge's diagonal)."""
    hinges = {names.node_joint_name(i, "rotation") for i in range(m)}
    diag: dict[str, float] = {}
    for tendon in spec.tendons:
        k = float(tendon.stiffness[0])
        tendon.damping[0] = 0.0
        if k <= 0.0:
            continue
        for wrap in tendon.path:
            name = wrap.target.name
            if name in hinges:
                diag[name] = diag.get(name, 0.0) + k * float(wrap.coef) ** 2
    for name, value in diag.items():
        joint = spec.joint(name)
        joint.damping[0] = joint.damping[0] + beta * value


def _rebuild(spec: mujoco.MjSpec, params: TyreParams, config, f: Formulation) -> None:
    """Replaces the element tendons (inextensible, relrot); adds the constraints."""
    belt, m = config.belt, config.m
    a = belt.dofs_per_node
    if not (f.inextensible or f.relative_rotation):
        return
    from tyremjc.model import element_tendons

    n_old = len(element_tendons(params, belt, m))
    for i in range(m):
        for j in range(n_old):
            spec.delete(spec.tendon(names.element_tendon_name(i, j)))
    pieces = _stiffness_pieces(params, config, f.inextensible)
    stencil = _stencil(params, m, a) if f.relative_rotation else None
    timeconst = 2.0 * spec.option.timestep
    d = CONSTRAINT_IMPEDANCE
    for i in range(m):
        tendons = []
        if f.inextensible:
            tendons.append((axial_tendon_name(i), _axial_coef(m, a), 0.0))
            tendons += [(bending_tendon_name(i, j), v, k) for j, (v, k) in enumerate(pieces)]
        else:
            tendons += [(names.element_tendon_name(i, j), v, k) for j, (v, k) in enumerate(pieces)]
        for name, coef, k in tendons:
            tendon = spec.add_tendon(name=name)
            tendon.stiffness[0] = k
            tendon.damping[0] = config.damping * max(k, 0.0)
            tendon.springlength[:] = [0.0, 0.0]
            for joint, c in _expand(coef, i, m, a, stencil).items():
                tendon.wrap_joint(joint, c)
        if f.inextensible:
            eq = spec.add_equality(
                name=inextensible_equality_name(i),
                type=mujoco.mjtEq.mjEQ_TENDON,
                objtype=mujoco.mjtObj.mjOBJ_TENDON,
                name1=axial_tendon_name(i),
            )
            eq.data[:] = 0.0
            eq.solref = [timeconst, 1.0]
            eq.solimp = [d, d, 0.001, 0.5, 2.0]


# MuJoCo-side modal check ------------------------------------------------------------------


def joint_to_polar(params: TyreParams, config) -> np.ndarray:
    """Map from the belt joint coordinates to polar node coordinates, (a m, a m).

    The identity, except under ``relrot``: phi_k = psi_k + mean chord rotation.
    """
    m, a = config.m, config.belt.dofs_per_node
    p = np.eye(a * m)
    if _config_formulation(config).relative_rotation:
        s = _stencil(params, m, a)
        for k in range(m):
            for d, row in zip((-1, 0, 1), s, strict=True):
                node = (k + d) % m
                p[a * k + 2, a * node : a * node + 2] += row
    return p


@dataclasses.dataclass(frozen=True)
class FormulationModes:
    """Modes of a generated model with its constraints held (fixed rim).

    Attributes:
        omega: Angular frequencies, ascending, shape (n_modes,) [rad/s].
        table: Identified modes (shapes in polar node coordinates).
        n_constraints: Equality constraints projected out [-].
    """

    omega: np.ndarray
    table: modeid.ModeTable
    n_constraints: int


def model_modes(
    model: mujoco.MjModel, params: TyreParams, config, *, eps: float = 1e-6
) -> FormulationModes:
    """Modes of a built formulation from MuJoCo's own linearisation.

    K and M come from ``mjd_inverseFD`` (:func:`tyremjc.modal.linearize_inverse`). The
    inertia rows of ``sms`` add J^T R^-1 J to M (R from the constraint solver); the other
    equality constraints (rows of the tendon Jacobian) are held exactly by projecting both
    onto the null space of their Jacobian. Soft constraints are stiff springs to the
    solver; this gives their rigid limit.

    Args:
        model: A fixed-rim model built with ``config``.
        params: Its tyre parameters.
        config: Its configuration.
        eps: Finite-difference step [m, rad].

    Returns:
        The constrained modes, identified by modal number and group.
    """
    from tyremjc.modal import linearize_inverse
    from tyremjc.model import belt_dof_indices

    m, a = config.m, config.belt.dofs_per_node
    dofs = belt_dof_indices(model, m, a)
    if model.nv != a * m:
        raise ValueError(f"model_modes needs a fixed rim (nv = {a * m}), got nv = {model.nv}.")
    lin = linearize_inverse(model, eps=eps)
    k, mass = lin.stiffness[np.ix_(dofs, dofs)], lin.mass[np.ix_(dofs, dofs)]
    basis = np.eye(a * m)
    n_hard = 0
    if model.neq:
        rows, weights, hard = _equality_rows(model)
        rows = rows[:, dofs]
        # Inertia-only rows (sms) add J^T R^-1 J to the mass; the others are held.
        mass = mass + rows[~hard].T @ (weights[~hard, None] * rows[~hard])
        n_hard = int(hard.sum())
        if n_hard:
            basis = scipy.linalg.null_space(rows[hard])
    w2, y = scipy.linalg.eigh(basis.T @ k @ basis, basis.T @ mass @ basis)
    omega = np.sqrt(np.clip(w2, 0.0, None))
    shapes = (joint_to_polar(params, config) @ basis @ y).T
    table = modeid.identify_modes(omega / (2 * np.pi), shapes, m=m, dofs_per_node=a, params=params)
    return FormulationModes(omega=omega, table=table, n_constraints=n_hard)


def _is_sms_row(name: str) -> bool:
    """Whether an equality is an ``sms`` row, also under an attachment prefix (``a/sms_...``)."""
    return name.rsplit("/", 1)[-1].startswith(sms_equality_name(""))


def sms_inertia(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """The tendons that carry ``sms`` rows in a compiled model, and the rows' inertia.

    The kinetic energy of the added inertia is 1/2 sum_t a_t (dL_t/dt)^2 (MuJoCo's
    ``data.energy`` counts only the mass matrix's).

    Returns:
        (tendon ids, shape (k,); a_t = d / ((1 - d) invweight0_t) [kg, kg m^2]), empty
        without ``sms``.
    """
    rows = np.array(
        [
            model.eq_type[i] == int(mujoco.mjtEq.mjEQ_TENDON) and _is_sms_row(model.eq(i).name)
            for i in range(model.neq)
        ],
        dtype=bool,
    )
    tendons = model.eq_obj1id[rows].astype(int)
    d = model.eq_solimp[rows, 0]
    return tendons, d / ((1.0 - d) * model.tendon_invweight0[tendons])


def _equality_rows(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The tendon equality rows at qpos0 as MuJoCo's solver sees them.

    Returns:
        (Jacobian rows, shape (neq, nv); 1 / R of each row [kg or kg m^2]; True where the
        row is a constraint, False where it is an inertia-only ``sms`` row).

    Raises:
        ValueError: For an equality that is not on a tendon.
    """
    from tyremjc.modal import equality_rows

    if np.any(model.eq_type != int(mujoco.mjtEq.mjEQ_TENDON)):
        raise ValueError("model_modes handles tendon equality constraints only.")
    data = mujoco.MjData(model)
    saved = model.opt.disableflags
    model.opt.disableflags = saved | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    try:
        mujoco.mj_forward(model, data)
    finally:
        model.opt.disableflags = saved
    jac, r, eq_id = equality_rows(model, data)  # one row per tendon equality
    rows = np.zeros((model.neq, model.nv))
    weights = np.zeros(model.neq)
    rows[eq_id], weights[eq_id] = jac, 1.0 / r
    hard = np.array([not _is_sms_row(model.eq(i).name) for i in range(model.neq)])
    return rows, weights, hard
