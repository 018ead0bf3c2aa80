r"""The 3-D belt in MuJoCo (``TyreModelConfig(dims=3)``): out-of-plane joints, tendons, follower.

The twin of :mod:`tyremjc.theory.out_of_plane_fe`, built into the spec of
:mod:`tyremjc.model.tyre`:

* **bodies and joints**: three bodies at the node's point (:func:`tyremjc.model.tyre`'s
  ``_add_node_3d``): the node body with the radial, tangential and lateral slides; its child
  ``node_007_twist`` with the twist hinge (about :math:`-e_\theta`, :mod:`tyremjc.dofs`) and
  the twist inertia :math:`(i_t - \rho I)\,ds`; for beam belts its child
  ``node_007_section`` with the in-plane rotation, the 2-D node's rotary inertia and the
  tread. The follower's site sits on the twist body (it turns with the twist only), its
  balance on the node body. The mass splits in exact binary shares and the inertia about y
  is the 2-D node's, so the in-plane matrices (and in-plane motion on any rim mount) are
  the 2-D model's;
* **sidewall**: :math:`k_w ds` and :math:`k_\phi ds` as joint stiffness of the lateral slide
  and the twist hinge (with damping beta k);
* **element stiffness** as fixed tendons, exact in joint coordinates: one 3-node bending
  tendon per node (:math:`\kappa_k`), one torsion tendon per element (:math:`\tau_e`), and
  for a pretension one lateral-slope tendon per element (:math:`T_c/l`), each
  ``springlength 0``, coefficients normalised to unit length;
* **the follower pressure**: a site-transmission actuator per node pushing
  :math:`F = 2T_c\sin(\pi/m)` along the twist body's outward normal (the site's z), which the
  twist turns, and one pulling F back along e_r on the node body at the same point. Both are
  constant-force actuators (bias only, no control): at rest they cancel, force and moment,
  and their linearisation is the follower stiffness :math:`K_{w\psi} = F` alone, part of
  ``mjd_transitionFD`` and ``mjd_inverseFD``. With it the rigid tilts are zero modes;
* **``sms``** (the default formulation of the simulations): the bending tendons (the belt's
  highest modes, 36 kHz at m = 64) get inertia-only rows as the in-plane element tendons do
  (:func:`add_selective_mass`), at the in-plane cap or at the bending rows' floor where that
  is higher; the step is the lower of the in-plane and the out-of-plane stable ones.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import scipy.linalg

from tyremjc import _naming as names
from tyremjc.model import formulation
from tyremjc.model.config import TyreModelConfig
from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import out_of_plane_fe

__all__ = [
    "add_follower",
    "add_selective_mass",
    "add_tendons",
    "max_angular_frequency_bound",
    "node_inertia",
    "selective_cap_floor",
    "sms_matrices",
    "sms_rows",
    "sms_stable_timestep",
    "tendon_pieces",
]


def node_inertia(
    params: TyreParams, config: TyreModelConfig, theta: float
) -> tuple[list[float], list[float]]:
    """(principal inertia [kg m^2], frame quaternion [-]) of the twist body at angle theta.

    Principal axes (e_theta, -y, e_r): the twist inertia i_t ds less what the section body
    (rho I ds, isotropic) adds, about the tangent and (the thin belt piece's inertia about
    its normal, nearly the same) about e_r; a token about y, so that the spin inertia is the
    2-D model's.
    """
    ds = elements.node_spacing(params, config.m)
    about_t = params.out_of_plane.twist_inertia * ds
    if config.belt.has_rotation:
        about_t -= params.density * params.second_moment * ds
    # The principal frame's axes (columns): e_theta, -y, e_r (right-handed).
    frame = np.array(
        [
            [-math.sin(theta), 0.0, math.cos(theta)],
            [0.0, -1.0, 0.0],
            [math.cos(theta), 0.0, math.sin(theta)],
        ]
    )
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, frame.ravel())
    # About y a token 1e-6 of the section's rotary inertia (MuJoCo wants every principal
    # inertia of a moving body positive): a 2e-11 share of the rim's spin inertia.
    token = 1e-6 * params.density * params.second_moment * ds
    return [about_t, token, about_t], [float(x) for x in quat]


def tendon_pieces(
    params: TyreParams, config: TyreModelConfig
) -> list[tuple[str, list[tuple[int, str]], np.ndarray, float]]:
    """(name prefix, (node offset, kind) per coefficient, unit coefficients, stiffness).

    The out-of-plane tendons around node (element) 0; node i's are the same shifted by i.
    """
    oop = params.out_of_plane
    m = config.m
    ds = elements.node_spacing(params, m)
    tension, _ = out_of_plane_fe.lateral_pretension(
        params, m, config.pretension.value, config.sidewall
    )
    raw = [
        (
            "bend",
            [(-1, "lateral"), (0, "lateral"), (1, "lateral"), (0, "twist")],
            out_of_plane_fe.bending_row(params, m),
            oop.lateral_bending_stiffness * ds,
        ),
        (
            "torsion",
            [(0, "lateral"), (0, "twist"), (1, "lateral"), (1, "twist")],
            out_of_plane_fe.torsion_row(params, m),
            oop.torsional_stiffness * ds,
        ),
    ]
    if tension:
        chord = elements.chord_length(params, m)
        raw.append(
            ("slope", [(0, "lateral"), (1, "lateral")], np.array([-1.0, 1.0]), tension / chord)
        )
    out = []
    for prefix, joints, coef, k in raw:
        norm = float(np.linalg.norm(coef))
        out.append((prefix, joints, coef / norm, k * norm * norm))
    return out


def add_tendons(spec: mujoco.MjSpec, params: TyreParams, config: TyreModelConfig) -> None:
    """The out-of-plane tendons of every node and element."""
    m, beta = config.m, config.damping
    for prefix, joints, coef, k in tendon_pieces(params, config):
        for i in range(m):
            tendon = spec.add_tendon(name=names.out_of_plane_tendon_name(prefix, i))
            tendon.stiffness[0] = k
            tendon.damping[0] = beta * k
            tendon.springlength[:] = [0.0, 0.0]
            for (offset, kind), c in zip(joints, coef, strict=True):
                tendon.wrap_joint(names.node_joint_name((i + offset) % m, kind), float(c))


def add_follower(
    spec: mujoco.MjSpec,
    body: mujoco.MjsBody,
    twist: mujoco.MjsBody,
    i: int,
    params: TyreParams,
    config: TyreModelConfig,
) -> None:
    """The follower pressure of node i: F along the twisted normal, less F along e_r.

    Two constant-force site actuators at the node's point: ``pressure_i`` on the twist
    body's site (its z, the outward normal, turns with the twist) and
    ``pressure_balance_i`` on the node body's site (its z stays e_r in the rim frame). The
    net force F (n(psi) - e_r) acts at one point, so it has no moment at rest (a joint
    force on the radial slide instead would leave the follower's moment F u_theta on a
    spinning rim).
    """
    _, force = out_of_plane_fe.lateral_pretension(
        params, config.m, config.pretension.value, config.sidewall
    )
    if not force:
        return
    theta = 2.0 * math.pi * i / config.m
    # Site frame: z along e_r. The rotation about y by beta maps z = (0, 0, 1) to
    # (sin beta, 0, cos beta) = e_r for beta = pi/2 - theta.
    beta = 0.5 * math.pi - theta
    quat = [math.cos(0.5 * beta), 0.0, math.sin(0.5 * beta), 0.0]
    for name, site_name, owner, value in (
        (names.follower_actuator_name(i), names.follower_site_name(i), twist, force),
        (names.follower_balance_name(i), names.balance_site_name(i), body, -force),
    ):
        site = owner.add_site(name=site_name, pos=[0.0, 0.0, 0.0], quat=quat, group=4)
        act = spec.add_actuator(name=name, trntype=mujoco.mjtTrn.mjTRN_SITE, target=site.name)
        act.gear = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0]
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm[0] = 0.0
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.biasprm[0] = float(value)


def max_angular_frequency_bound(params: TyreParams, config: TyreModelConfig) -> float:
    """Upper bound on the highest out-of-plane frequency [rad/s].

    Gershgorin on M^-1/2 |K| M^-1/2 of the lumped out-of-plane belt.
    """
    k, mm = out_of_plane_fe.assemble(
        params, config.m, pretension=config.pretension.value, geometry=config.sidewall
    )
    scale = 1.0 / np.sqrt(np.diag(mm))
    if not config.foundation:
        node = config.node_dofs
        out = [node.freedoms[j] for j in node.indices(in_plane=False)]
        ds = elements.node_spacing(params, config.m)
        found = np.array([elements.foundation_per_length(params, f) for f in out]) * ds
        k = k - np.diag(np.tile(found, config.m))
    rows = np.abs(k * np.outer(scale, scale)).sum(axis=1)
    return float(np.sqrt(rows.max()))


def _own_omega2(params: TyreParams, config: TyreModelConfig, joints, coef, k) -> float:
    """The k c^T M^-1 c of a tendon with the lumped node masses: its own omega^2 [rad^2/s^2]."""
    ds = elements.node_spacing(params, config.m)
    inertia = {
        "lateral": params.density * params.area * ds,
        "twist": params.out_of_plane.twist_inertia * ds,
    }
    return float(k * sum(c * c / inertia[kind] for (_, kind), c in zip(joints, coef, strict=True)))


def sms_rows(
    params: TyreParams, config: TyreModelConfig
) -> list[tuple[str, list[tuple[int, str]], np.ndarray, float]]:
    """The out-of-plane tendons that get an ``sms`` row: the bending ones.

    Their own frequency grows as m^2 (22 kHz at m = 64, 89 kHz at m = 128: the belt's
    highest modes). Torsion (221 Hz at m = 64) and the slope tendon (392 Hz) get none: they
    carry most of the lateral group's stiffness in the band, where inertia on them would
    lower those modes by up to (f / f_c)^2 / 2 (3 % at 250 Hz for a 1 kHz cap).
    """
    return [piece for piece in tendon_pieces(params, config) if piece[0] == "bend"]


def selective_cap_floor(params: TyreParams, config: TyreModelConfig, max_ratio: float) -> float:
    """Lowest cap whose bending rows keep x = omega_own^2 / omega_c^2 <= max_ratio [Hz]."""
    own = max(_own_omega2(params, config, *piece[1:]) for piece in sms_rows(params, config))
    return math.sqrt(own / max_ratio) / (2.0 * math.pi)


def add_selective_mass(
    spec: mujoco.MjSpec, params: TyreParams, config: TyreModelConfig, omega_c: float
) -> None:
    """Inertia-only equality rows on the bending tendons (as the in-plane ``sms`` rows).

    A row on tendon t with impedance d = x / (1 + x), x = (k_t / omega_c^2) invweight0_t,
    adds the inertia (k_t / omega_c^2) c_t c_t^T (:mod:`tyremjc.model.formulation_spec`);
    the tendon's beta damping moves onto the row.
    """
    model = spec.compile()  # MuJoCo's own invweight0 of each tendon
    beta = config.damping
    for prefix, _, _, k in sms_rows(params, config):
        for i in range(config.m):
            tendon = names.out_of_plane_tendon_name(prefix, i)
            weight = float(model.tendon_invweight0[model.tendon(tendon).id])
            x = k / omega_c**2 * weight
            if x > mujoco.mjMAXIMP / (1.0 - mujoco.mjMAXIMP):
                raise ValueError(
                    f"sms cap {omega_c / (2 * math.pi):.4g} Hz is too low for the 3-D belt at "
                    f"m = {config.m}: bending tendon {tendon!r} needs the impedance "
                    f"{x / (1 + x):.6f}, above MuJoCo's largest {mujoco.mjMAXIMP}."
                )
            d = x / (1.0 + x)
            eq = spec.add_equality(
                name=formulation.sms_equality_name(tendon),
                type=mujoco.mjtEq.mjEQ_TENDON,
                objtype=mujoco.mjtObj.mjOBJ_TENDON,
                name1=tendon,
            )
            eq.data[:] = 0.0
            eq.solref = [0.0, -beta * omega_c**2 * d]
            eq.solimp = [d, d, 0.001, 0.5, 2.0]
            spec.tendon(tendon).damping[0] = 0.0


def sms_matrices(
    params: TyreParams, config: TyreModelConfig, omega_c: float
) -> tuple[np.ndarray, np.ndarray]:
    """Out-of-plane (K, M + the bending rows' inertia) of the lumped twin, (2m, 2m) [SI]."""
    m = config.m
    k, mm = out_of_plane_fe.assemble(
        params, m, pretension=config.pretension.value, geometry=config.sidewall
    )
    mm = mm.copy()
    slot = {"lateral": 0, "twist": 1}
    for _, joints, coef, stiff in sms_rows(params, config):
        for i in range(m):
            j = [((i + off) % m) * 2 + slot[kind] for off, kind in joints]
            mm[np.ix_(j, j)] += stiff / omega_c**2 * np.outer(coef, coef)
    return k, mm


def sms_stable_timestep(params: TyreParams, config: TyreModelConfig, omega_c: float) -> float:
    """Explicit-Euler stable step of the out-of-plane belt with the ``sms`` rows [s].

    2 / omega_max (sqrt(1 + zeta^2) - zeta), zeta = beta omega_max / 2 (the torsion and
    slope tendons' explicit damping), omega_max of the lumped twin with the rows and, on
    every node (a bound: only the patch's carry it), the brush tread's explicit lateral and
    twist stiffness (:meth:`tyremjc.model.config.TreadParams.node_stiffness`). Without the
    tread's, a twist stiffened to 3.45e5 N m/rad per m (1.06 kHz on its own) gave a step at
    which the loaded plate's lateral stiffness came out 9 % low with its F_z ringing (17 N
    RMS against 4 N at half the step; docs/calibration.md).
    """
    k, mm = sms_matrices(params, config, omega_c)
    node = config.node_dofs
    out = [node.freedoms[j] for j in node.indices(in_plane=False)]
    if not config.foundation:
        ds = elements.node_spacing(params, config.m)
        found = np.array([elements.foundation_per_length(params, f) for f in out]) * ds
        k = k - np.diag(np.tile(found, config.m))
    k = k + np.diag(np.tile(config.tread.node_stiffness(params, config.m, out), config.m))
    lam = scipy.linalg.eigvals(k, mm)
    omega = float(np.sqrt(np.abs(lam).max()))
    zeta = 0.5 * config.damping * omega
    return (2.0 / omega) * (math.sqrt(1.0 + zeta * zeta) - zeta)
