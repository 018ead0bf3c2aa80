"""The 3-D MuJoCo belt (dims = 3) against its FE twin, the 2-D model and the rigid motions."""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np
import pytest

from tyremjc.analysis.modal3d import linear_matrices
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.tyre import build_model
from tyremjc.theory import out_of_plane_fe


def _split(config: TyreModelConfig) -> tuple[np.ndarray, np.ndarray]:
    node, m = config.node_dofs, config.m
    base = np.arange(m)[:, None] * node.size
    return (
        (base + np.array(node.indices(in_plane=True))).ravel(),
        (base + np.array(node.indices(in_plane=False))).ravel(),
    )


@pytest.mark.parametrize("belt", ["beamstring", "truss"])
@pytest.mark.parametrize("pretension", ["inflated", "string", "equilibrium", "none"])
@pytest.mark.parametrize("method", ["inverse", "transition"])
def test_mujoco_equals_its_fe_twin(params, belt, pretension, method):
    """K and M out of plane equal the twin's (measured <= 2e-16 inverse, 1e-10 transition)."""
    config = TyreModelConfig(belt=belt, m=16, dims=3, pretension=pretension, scene=None)
    k, mass = linear_matrices(build_model(params, config), config, method=method)
    ins, out = _split(config)
    k_fe, m_fe = out_of_plane_fe.assemble(params, 16, pretension=pretension)
    scale = np.abs(k_fe).max()
    assert np.abs(k[np.ix_(out, out)] - k_fe).max() < 1e-8 * scale
    assert np.abs(mass[np.ix_(out, out)] - m_fe).max() < 1e-8 * m_fe.max()
    # The planes do not couple at rest (measured 2.4e-11 relative: the follower's FD).
    assert np.abs(k[np.ix_(ins, out)]).max() < 1e-8 * np.abs(k).max()
    assert np.abs(k[np.ix_(out, ins)]).max() < 1e-8 * np.abs(k).max()


@pytest.mark.parametrize("pretension", ["inflated", "string", "equilibrium"])
def test_in_plane_block_is_the_2d_model(params, pretension):
    """Measured: K to 6e-31, M to 8e-18 relative (inverse)."""
    c3 = TyreModelConfig(m=16, dims=3, pretension=pretension, scene=None)
    c2 = c3.replace(dims=2)
    k3, m3 = linear_matrices(build_model(params, c3), c3, method="inverse")
    k2, m2 = linear_matrices(build_model(params, c2), c2, method="inverse")
    ins, _ = _split(c3)
    assert np.abs(k3[np.ix_(ins, ins)] - k2).max() < 1e-12 * np.abs(k2).max()
    assert np.abs(m3[np.ix_(ins, ins)] - m2).max() < 1e-12 * m2.max()


def _rigid_rotations(params, config: TyreModelConfig) -> dict[str, np.ndarray]:
    """Small rigid rotations of the belt about y, x and z in node coordinates."""
    node, m = config.node_dofs, config.m
    theta = 2 * np.pi * np.arange(m) / m
    out = {}
    for name in ("y", "x", "z"):
        q = np.zeros((m, node.size))
        if name == "y":  # spin: u_theta = R, the section rotation follows (phi = 1)
            q[:, node.index("tangential")] = params.radius
            q[:, node.index("rotation")] = 1.0
        else:  # about x: w = -R sin, psi = sin; about z: w = R cos, psi = -cos (scaled)
            f = np.sin(theta) if name == "x" else np.cos(theta)
            q[:, node.index("lateral")] = params.radius * f
            q[:, node.index("twist")] = -f
        out[name] = q.ravel()
    return out


@pytest.mark.parametrize("method", ["inverse", "transition"])
def test_three_rigid_rotations_are_zero_modes(params, method):
    """No foundation, inflated: K v = 0 for the three rotations (measured <= 1e-9 relative)."""
    free = dataclasses.replace(params, lateral_sidewall_stiffness=0.0, twist_sidewall_stiffness=0.0)
    config = TyreModelConfig(m=16, dims=3, pretension="inflated", foundation=False, scene=None)
    k, mass = linear_matrices(build_model(free, config), config, method=method)
    for name, v in _rigid_rotations(free, config).items():
        energy = v @ k @ v / (v @ mass @ v)  # omega^2 of the motion [rad^2/s^2]
        assert abs(energy) < 1e-6 * (2 * np.pi * 50) ** 2, name
        assert np.abs(k @ v).max() < 1e-8 * np.abs(k).max(), name
    # With the string (no follower) the tilt costs energy: about +10 % on n = 1 (DESIGN.md).
    config = config.replace(pretension="string")
    k, mass = linear_matrices(build_model(free, config), config, method=method)
    v = _rigid_rotations(free, config)["x"]
    assert v @ k @ v / (v @ mass @ v) > (2 * np.pi * 5) ** 2


def test_bodies_and_actuators(params):
    config = TyreModelConfig(m=8, dims=3, pretension="inflated", scene=None)
    model = build_model(params, config)
    assert model.nv == 8 * 5 and model.nu == 16
    assert model.body("node_003_twist").parentid == model.body("node_003").id
    assert model.body("node_003_section").parentid == model.body("node_003_twist").id
    # At rest the follower and its balance cancel: no net force on any belt joint.
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert np.abs(data.qfrc_actuator).max() < 1e-12 * 2 * config.m


def test_dims_is_validated():
    with pytest.raises(ValueError, match="dims must be 2"):
        TyreModelConfig(dims=4)
    with pytest.raises(ValueError, match="dims=3 needs formulation 'exact' or 'sms'"):
        TyreModelConfig(dims=3, formulation="sms+inextensible")


def test_sms_rows_cap_the_bending_and_step_stably(params):
    """m = 64: the bending modes (36.5 kHz exact) capped at 1.0 kHz; 0.05 s stays finite."""
    from tyremjc.model import spectrum
    from tyremjc.model.tyre import belt_qpos_indices

    config = TyreModelConfig(
        m=64,
        dims=3,
        pretension="inflated",
        scene=None,
        formulation="sms",
        gravity=0.0,
        damping=2e-6,
        sidewall_damping=2000.0,
    )
    model = build_model(params, config)
    assert model.neq == 64 * 3 + 64  # in-plane element rows + one bending row per node
    cap = spectrum.selective_cap(params, config)
    k, mass = linear_matrices(model, config)
    top = np.sqrt(np.abs(np.linalg.eigvals(np.linalg.solve(mass, k))).max()) / (2 * np.pi)
    assert top < 1.01 * cap  # measured 1001.25 Hz at the cap 1001.51 Hz
    data = mujoco.MjData(model)
    q = belt_qpos_indices(model, 64, config.node_dofs).reshape(64, 5)
    theta = 2 * np.pi * np.arange(64) / 64
    data.qpos[q[:, 3]] = 1e-3 * np.cos(2 * theta)
    for _ in range(int(0.05 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert np.isfinite(data.qpos).all() and np.abs(data.qpos[q[:, 3]]).max() < 1e-3


def _energy_run(params, pretension: str, h: float) -> tuple[float, float, float]:
    """(E0, max |E - E0 - W|, max |W|): W the follower's work, lateral n = 2 mode, 0.02 s."""
    import scipy.linalg

    from tyremjc.model.tyre import belt_qpos_indices

    m, n = 16, 2
    config = TyreModelConfig(
        m=m,
        dims=3,
        pretension=pretension,
        scene=None,
        gravity=0.0,
        integrator="euler",
        timestep=h,
    )
    model = build_model(params, config)
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    data = mujoco.MjData(model)
    # Start on the twin's lateral n = 2 mode (no high modes: the step's energy error stays
    # small), 2 mm.
    k, mm = out_of_plane_fe.assemble(params, m, pretension=pretension)
    phase = np.exp(2j * np.pi * n * np.arange(m) / m)
    k_n = np.tensordot(phase, k[:2].reshape(2, m, 2).transpose(1, 0, 2), axes=(0, 0))
    m_n = np.tensordot(phase, mm[:2].reshape(2, m, 2).transpose(1, 0, 2), axes=(0, 0))
    lam, vec = scipy.linalg.eig(k_n, m_n)
    j = np.argmin(lam.real)
    v = np.real(vec[:, j] / vec[0, j]) * 2e-3
    q = belt_qpos_indices(model, m, config.node_dofs).reshape(m, 5)
    theta = 2 * np.pi * np.arange(m) / m
    data.qpos[q[:, 3]] = v[0] * np.cos(n * theta)
    data.qpos[q[:, 4]] = v[1] * np.cos(n * theta)
    mujoco.mj_forward(model, data)
    e0, work, worst, most = float(data.energy.sum()), 0.0, 0.0, 0.0
    power = data.qfrc_actuator @ data.qvel
    for _ in range(int(0.02 / h)):
        mujoco.mj_step(model, data)
        mujoco.mj_forward(model, data)
        new = data.qfrc_actuator @ data.qvel
        work += 0.5 * h * (power + new)
        power = new
        worst = max(worst, abs(data.energy.sum() - e0 - work))
        most = max(most, abs(work))
    return e0, worst, most


def test_energy_budget_of_the_follower(params):
    """Undamped: E(t) - E(0) equals the follower's work W(t) to 0.39 % of max |W|.

    The follower is not conservative: it trades up to 12 % of the mode's energy each cycle
    (0.704 of 5.71 J); the residual halves with the step (0.78 % at 1e-6 s, 0.39 % at
    5e-7 s: the semi-implicit step's own error). Without pretension nothing works on the belt
    and E stays within 0.04 % (1e-6 s).
    """
    e0, worst, most = _energy_run(params, "inflated", 5e-7)
    assert most > 0.1 * e0
    assert worst < 1e-2 * most
    e0, worst, most = _energy_run(params, "none", 1e-6)
    assert most == 0.0 and worst < 1e-3 * e0


def test_free_rolling_in_3d_is_the_2d_rolling(params):
    """60 km/h, 3 kN, m = 64, sms: the 3-D tyre rolls as the 2-D one (measured 3e-12).

    The brush tread pushes in the plane only, the out-of-plane freedoms stay at rest, and
    the follower's balance at the same point leaves no moment on the spinning rim (a balance
    on the radial slide instead made the rolling resistance 1.6 % higher).
    """
    from tyremjc.sim.rolling import ROLL_TYRE
    from tyremjc.sim.rolling import RollOptions
    from tyremjc.sim.rolling import roll

    out = []
    for dims in (2, 3):
        tyre = ROLL_TYRE.replace(dims=dims, pretension="inflated")
        out.append(roll(params, RollOptions(tyre=tyre, duration=0.3, window=0.1)).summary())
    for key in ("fx_n", "fz_n", "loaded_radius_m", "fz_ripple_rms_n", "dissipation_w"):
        assert out[1][key] == pytest.approx(out[0][key], rel=1e-9), key


def test_point_lateral_stiffness_is_the_rings_greens_function(params):
    """A lateral point force at the bottom node of the fixed-rim tyre, m = 128 (inverse K).

    Measured: 199571 N/m against the ring's 199623 N/m (-0.026 %; -0.106 % at m = 64).
    """
    from tyremjc.theory import out_of_plane_ring

    m = 128
    config = TyreModelConfig(m=m, dims=3, pretension="inflated", scene=None)
    k, _ = linear_matrices(build_model(params, config), config, method="inverse")
    _, out = _split(config)
    force = np.zeros(2 * m)
    bottom = 3 * m // 4  # theta = 3 pi / 2
    force[2 * bottom] = 1.0
    u = np.linalg.solve(k[np.ix_(out, out)], force)
    ring = out_of_plane_ring.point_lateral_stiffness(params)
    assert 1.0 / u[2 * bottom] == pytest.approx(ring, rel=8e-4)


def test_the_automatic_step_holds_a_stiff_twist_under_the_tread():
    """A stiff twist on the loaded plate (the tests' synthetic MF-Swift file, EI_y 190 N m^2,
    k_phi 3.45e5 N m/rad per m, as calibrate --rig's saturated twist can be): with the
    brush tread's explicit twist stiffness in the out-of-plane step's bound the plate's C_Fy
    is the half step's to 1.5e-4 (measured 5.8e-5); without it (the step 2.387e-4 s) the
    plate read 142.7 against 156.4 kN/m, its F_z ringing at 17 N RMS (4 N at rest)."""
    from tests.theory.test_tir import SYNTHETIC_62
    from tyremjc.model import spectrum
    from tyremjc.sim import cornering
    from tyremjc.sim import tir_compare
    from tyremjc.sim.tir_calibration import calibrate_from_tir
    from tyremjc.theory.tir import parse_tir

    tir = parse_tir(SYNTHETIC_62)
    tyre = calibrate_from_tir(tir).tyre
    stiff = tyre.params.replace(lateral_bending_stiffness=190.0, twist_sidewall_stiffness=3.45e5)
    tyre = dataclasses.replace(tyre, params=stiff)
    options = tir_compare.rig_options(tyre, tir, m=64)
    params = tyre.model_params()
    auto = spectrum.timestep(params, options.tyre)
    # The tread's twist stiffness per length, by hand: k_r mean(eta^2), rows at -b/3, 0, b/3.
    eta = params.width / 3
    twist = options.tyre.tread.explicit_stiffness(params.width)["twist"]
    assert twist == pytest.approx(options.tyre.tread.brush_radial_stiffness * 2 * eta**2 / 3)
    assert auto < 2.3e-4
    c_y = cornering.plate_lateral_stiffness(params, options)
    halved = options.replace(tyre=options.tyre.replace(timestep=0.5 * auto))
    c_half = cornering.plate_lateral_stiffness(params, halved)
    assert c_y["lateral_stiffness_n_per_m"] == pytest.approx(
        c_half["lateral_stiffness_n_per_m"], rel=1.5e-4
    )
    assert c_y["fz_rms_n"] < 5.0 and c_half["fz_rms_n"] < 5.0
