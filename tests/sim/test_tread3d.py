"""The two-direction brush tread: the in-plane tread's forces, the power identity, bad input."""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
import pytest

from tyremjc import _naming as names
from tyremjc.model.config import TreadParams
from tyremjc.model.scene import Drum
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.sim import rolling
from tyremjc.sim.tread import BrushTread
from tyremjc.sim.tread3d import BrushTread3D
from tyremjc.sim.tread3d import row_offsets


def _rolled(dims: int) -> tuple[rolling.RollOptions, rolling.RollResult]:
    """A short slip-held roll (sticking and sliding bristles) to start the comparisons from."""
    o = rolling.RollOptions(duration=0.13, window=0.02, spin="slip", slip_ratio=0.05)
    o = o.with_tyre(dims=dims)
    return o, rolling.roll(TyreParams(), o)


def _steps(o, r, tread, steps, *, check=None):
    """Steps MuJoCo from the roll's end with ``tread``'s forces (and the load), ``steps`` times."""
    model = r.model
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:] = r.final_qpos, r.final_qvel
    data.ctrl[model.actuator("road_servo").id] = o.speed
    spin = model.joint("rim_spin").dofadr[0]
    data.ctrl[model.actuator("spin_servo").id] = r.final_qvel[spin]
    vert = model.joint("rim_vertical").dofadr[0]
    weight = mujoco.mj_getTotalmass(model) * o.tyre.gravity
    dt = model.opt.timestep
    for _ in range(steps):
        q = tread[0].forces(model, data, dt)
        if check is not None:
            check(model, data, dt, q)
        data.qfrc_applied[:] = q
        data.qfrc_applied[vert] -= o.load - weight
        mujoco.mj_step(model, data)


@pytest.mark.parametrize(("dims", "rows"), [(2, 1), (3, 1), (3, 3)])
def test_the_in_plane_tread_s_forces_without_lateral_slip(dims, rows):
    # A second method of the in-plane forces: at zero camber and no lateral road motion,
    # mu_k = mu_s, the two-direction tread (rows summing to the sample's belt length) gives
    # BrushTread's generalised forces on the same states. Measured: 4.5e-13 N (2-D model),
    # 2.3e-13 N (3-D, one row), 9.1e-13 N (3-D, three rows) of forces up to 3.1e3 N.
    o, r = _rolled(dims)
    tyre = o.tyre
    two = BrushTread(r.model, r.params, tyre.m, 3, tyre.tread, None)
    three = BrushTread3D(
        r.model,
        r.params,
        tyre.m,
        3,
        dataclasses.replace(tyre.tread, brush_rows=rows, kinetic_friction=None),
        None,
        interpolate_landing=False,
    )
    worst = []

    def check(model, data, dt, q):
        q3 = three.forces(model, data, dt)
        worst.append(np.abs(q3 - q).max())
        assert three.last_fx == pytest.approx(two.last_fx, abs=1e-8)
        assert three.last_fz == pytest.approx(two.last_fz, abs=1e-8)

    _steps(o, r, [two], 200, check=check)
    assert max(worst) < 1e-9
    assert two.state.in_contact.sum() > 10 and two.state.sliding.any()
    n = two.state.in_contact.size
    np.testing.assert_array_equal(
        three.state.in_contact.reshape(n, rows)[:, 0], two.state.in_contact
    )


def test_power_identity_at_a_slip_angle_and_camber():
    # Q . qvel = -D - E_rate + W at every call, to rounding: the force, its deflection and
    # its damping velocity at one point (the row's), the loads the transposes of the
    # velocity maps (no spurious couple work, issue 30). Measured: 1.3e-11 W of terms up
    # to 3.0e4 W (4e-16); a twist load of the wrong sign fails it (2.1 relative).
    o, r = _rolled(3)
    tyre = o.tyre
    tread = BrushTread3D(
        r.model, r.params, tyre.m, 3, tyre.tread, None, camber=math.radians(3.0),
        lateral_speed=-o.speed * math.sin(math.radians(4.0)),
    )  # fmt: skip
    errors, scales, road = [], [], []

    def check(model, data, dt, q):
        p = tread.power_terms()
        model_power = float(q @ data.qvel)
        balance = -(p["dissipation"] + p["elastic_rate"]) + p["road_power"]
        errors.append(abs(model_power - balance))
        scales.append(abs(p["dissipation"]) + abs(p["elastic_rate"]) + abs(p["road_power"]))
        road.append(p["road_power"])

    _steps(o, r, [tread], 150, check=check)
    assert max(errors) < 1e-9 * max(scales)
    assert min(road) > 0.0  # the road works on the tyre that side-slips
    assert tread.state.sliding.any()


def test_rows_and_bad_input():
    rows = row_offsets(TreadParams(brush_rows=4, tread_width=0.12), TyreParams())
    np.testing.assert_allclose(rows, [-0.045, -0.015, 0.015, 0.045])
    assert TreadParams().lateral_stiffness == TreadParams().brush_tangential_stiffness
    assert TreadParams(kinetic_friction=0.7).sliding_friction == 0.7
    assert TreadParams(kinetic_friction=None).sliding_friction == TreadParams().friction
    with pytest.raises(ValueError, match="brush_rows"):
        TreadParams(brush_rows=0)
    with pytest.raises(ValueError, match="kinetic_friction"):
        TreadParams(kinetic_friction=-1.0)
    with pytest.raises(ValueError, match="brush_lateral_damping"):
        TreadParams(brush_lateral_damping=-1.0)
    o = rolling.RollOptions()
    model = rolling.roll_model(TyreParams(), o)
    with pytest.raises(ValueError, match="flat road"):
        BrushTread3D(model, TyreParams(), 64, 3, TreadParams(), Scene(ground=(Drum(),)))
    with pytest.raises(ValueError, match="camber"):
        BrushTread3D(model, TyreParams(), 64, 3, TreadParams(), None, camber=0.6)


def _hub_x(r) -> float:
    """The rim centre's x at the roll's end [m]."""
    data = mujoco.MjData(r.model)
    data.qpos[:] = r.final_qpos
    mujoco.mj_kinematics(r.model, data)
    return float(data.body("rim").xpos[0])


def test_power_identity_on_a_turning_road():
    # The yaw plate's road field (-omega y, u + omega (x - x_c)): Q . qvel = -D - E_rate + W
    # with W = f . v_road at every row, on the rolled (sliding) state turning at 0.5 rad/s
    # about a point 2 cm ahead of the rim centre. Measured: 1.1e-11 W of terms up to 1.5e4 W.
    o, r = _rolled(3)
    tyre = o.tyre
    tread = BrushTread3D(
        r.model, r.params, tyre.m, 3, tyre.tread, None, camber=math.radians(2.0),
        lateral_speed=0.1, yaw_rate=0.5, yaw_centre=_hub_x(r) + 0.02,
    )  # fmt: skip
    errors, scales = [], []

    def check(model, data, dt, q):
        p = tread.power_terms()
        balance = -(p["dissipation"] + p["elastic_rate"]) + p["road_power"]
        errors.append(abs(float(q @ data.qvel) - balance))
        scales.append(abs(p["dissipation"]) + abs(p["elastic_rate"]) + abs(p["road_power"]))

    _steps(o, r, [tread], 150, check=check)
    assert max(errors) < 1e-9 * max(scales)
    assert tread.state.sliding.any() and tread.state.in_contact.sum() > 10


def test_a_slow_turn_about_a_far_axis_is_the_uniform_lateral_speed():
    # omega -> 0 with x_c = x_hub - u / omega: the field (-omega y, u + omega (x - x_hub))
    # tends to the uniform speed u, its differences omega |x - x_hub| and omega |y| (about
    # 1e-5 m/s of u = 0.05 m/s here, on the rolling, sliding patch). Measured: 1.50e-2 N of
    # forces up to 2.95e3 N at omega = 1e-4 rad/s, 1.50e-1 N at 1e-3 (first order, ratio
    # 10.0); a root turned the wrong way fails it by orders. The uniform case's forces are the
    # kernel's without the turn bit for bit (checked at commit a6c5dfa's kernel: every
    # series and the final state of a 3 deg, 0.02 rad camber run had the same SHA-256).
    o, r = _rolled(3)
    tyre = o.tyre
    u = 0.05
    hub = _hub_x(r)
    results = {}
    for omega in (0.0, 1e-4, 1e-3):
        centre = hub - (u / omega if omega else 0.0)
        tread = BrushTread3D(
            r.model, r.params, tyre.m, 3, tyre.tread, None,
            lateral_speed=0.0 if omega else u, yaw_rate=omega, yaw_centre=centre,
        )  # fmt: skip
        forces = results.setdefault(omega, [])
        _steps(o, r, [tread], 60, check=lambda m, d, dt, q, f=forces: f.append(q.copy()))
    results = {k: np.array(v) for k, v in results.items()}
    small = np.abs(results[1e-4] - results[0.0]).max()
    large = np.abs(results[1e-3] - results[0.0]).max()
    assert small < 4.5e-2
    assert 9 < large / small < 11


def test_the_rows_sit_on_mujoco_s_twisted_sections_and_the_iso_cambered_road():
    # The twist and camber signs against an independent computation (issue 26/31: the
    # camber thrust's sign). The section's width direction is MuJoCo's: the twist body's
    # frame turned by the hinge (its rest-frame y axis, mapped by xmat, averaged over the
    # element's two nodes); the road's normal in the wheel frame is ISO's: the wheel
    # rotated by +gamma about x (top to -y) sees the world's z as R_x(gamma)^T z. At rest
    # (qvel = 0) a row's normal force is k_r share depth, depth = tread depth - g . p, so
    # the rows at +-eta of a sample differ by -k_r share 2 eta (b . g). Measured: 3.8e-3
    # relative over 18 samples at twist 5 mrad, gamma -0.25 deg (the tread turns the section
    # about its deformed chord, MuJoCo about the rim's -e_theta: 7.1e-3 with the twist
    # alone, 1.7e-14 with the camber alone); a wrong sign of the twist or of the road's
    # tilt in the tread is off by about 1.
    o, r = _rolled(3)
    tyre = o.tyre
    model, m, s = r.model, tyre.m, tyre.tread.brush_samples
    data = mujoco.MjData(model)
    data.qpos[:] = r.final_qpos
    twist, gamma = 0.005, math.radians(-0.25)
    bodies = []
    for i in range(m):
        j = model.joint(names.node_joint_name(i, "twist"))
        data.qpos[model.joint(names.node_joint_name(i, "lateral")).qposadr[0]] = 0.0
        data.qpos[j.qposadr[0]] = 0.0
        bodies.append(model.jnt_bodyid[j.id])
    mujoco.mj_kinematics(model, data)
    local = [data.xmat[b].reshape(3, 3).T @ np.array([0.0, 1.0, 0.0]) for b in bodies]
    for i in range(m):
        data.qpos[model.joint(names.node_joint_name(i, "twist")).qposadr[0]] = twist
    mujoco.mj_kinematics(model, data)
    width = np.array([data.xmat[b].reshape(3, 3) @ v for b, v in zip(bodies, local, strict=True)])
    points = np.array([data.xpos[b] for b in bodies])
    c, sn = math.cos(gamma), math.sin(gamma)
    road_normal = np.array([[1, 0, 0], [0, c, -sn], [0, sn, c]]).T @ np.array([0.0, 0.0, 1.0])
    tread = BrushTread3D(model, r.params, m, 3, tyre.tread, None, camber=gamma)
    tread.forces(model, data, model.opt.timestep)
    eta = tread.eta
    assert eta.size == 3 and eta[1] == 0.0
    fn = tread.state.normal_force.reshape(m, s, 3)
    touching = tread.state.in_contact.reshape(m, s, 3).all(axis=2)
    checked = []
    for e in range(m):
        if not touching[e].any():
            continue
        k = (e + 1) % m
        b = width[e] + width[k]
        b /= np.linalg.norm(b)
        share = np.linalg.norm(points[k] - points[e]) / (s * 3)
        expected = -tyre.tread.brush_radial_stiffness * share * 2 * eta[2] * (b @ road_normal)
        for q in np.flatnonzero(touching[e]):
            checked.append((fn[e, q, 2] - fn[e, q, 0]) / expected - 1.0)
    assert len(checked) >= 10
    assert max(abs(x) for x in checked) < 1e-2


def test_set_camber_is_a_tread_built_at_that_camber():
    """The host-coupled tyre tilts its road each step (flex_tyre): set_camber then gives the
    forces of a tread built at that camber, exactly; hub_x is MuJoCo's rim centre x; a
    camber out of range is refused naming it."""
    o, r = _rolled(3)
    tyre, gamma = o.tyre, math.radians(2.5)
    built = BrushTread3D(r.model, r.params, tyre.m, 3, tyre.tread, None, camber=gamma)
    tilted = BrushTread3D(r.model, r.params, tyre.m, 3, tyre.tread, None)
    tilted.set_camber(gamma)
    data = mujoco.MjData(r.model)
    data.qpos[:], data.qvel[:] = r.final_qpos, r.final_qvel
    dt = r.model.opt.timestep
    q_built, q_tilted = built.forces(r.model, data, dt), tilted.forces(r.model, data, dt)
    assert np.abs(q_built).max() > 0.0
    np.testing.assert_array_equal(q_built, q_tilted)
    assert (built.last_fy, built.last_fz) == (tilted.last_fy, tilted.last_fz)
    assert tilted.hub_x(r.final_qpos) == pytest.approx(_hub_x(r), abs=1e-12)
    with pytest.raises(ValueError, match="camber"):
        tilted.set_camber(0.5)
