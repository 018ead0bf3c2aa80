"""The co-simulated flexible tyre (tyremjc.sim.flex_tyre) against the cornering rig.

The host is a MuJoCo model of its own (a carrier towed along x at V, its vertical slide
free under the load's weight, the wheel yawed by the slip angle and free to spin): the
tyre attached to it must give the rig's steady forces (tyremjc.sim.cornering.corner, the
same tyre on the rig's own free axle and free spin), which share no code with the
host's dynamics, the hub's description or the coupling.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from tyremjc.model.scene import Cleat
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.sim.cleat import CleatOptions
from tyremjc.sim.cleat import cleat_test
from tyremjc.sim.cornering import CorneringOptions
from tyremjc.sim.cornering import corner
from tyremjc.sim.flex_tyre import FlexibleTyre
from tyremjc.sim.flex_tyre import attach
from tyremjc.sim.flex_tyre import default_tyre
from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.vehicle_tyres import FlexibleTyres

SPEED = 60.0 / 3.6
LOAD = 3000.0
WHEEL_MASS = 17.2


def _host(alpha: float, timestep: float, height: float, camber: float = 0.0) -> mujoco.MjModel:
    carrier = LOAD / 9.81 - WHEEL_MASS
    xml = f"""<mujoco>
      <compiler angle="radian"/>
      <option timestep="{timestep!r}" gravity="0 0 -9.81" integrator="implicitfast"/>
      <worldbody>
        <body name="carrier" pos="0 0 {height!r}">
          <joint name="x" type="slide" axis="1 0 0"/>
          <joint name="z" type="slide" axis="0 0 1"/>
          <inertial pos="0 0 0" mass="{carrier!r}" diaginertia="1 1 1"/>
          <body name="wheel" euler="{camber!r} 0 {-alpha!r}">
            <joint name="spin" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 0" mass="{WHEEL_MASS}" diaginertia="0.55 1 0.55"/>
          </body>
        </body>
      </worldbody>
      <actuator><velocity joint="x" kv="1e5"/></actuator>
    </mujoco>"""
    return mujoco.MjModel.from_xml_string(xml)


def _run_host(
    alpha: float, duration: float = 0.5, window: float = 0.2, camber: float = 0.0
) -> dict[str, float]:
    built = FlexibleTyre()
    settled = built.settle(LOAD, SPEED)
    model = _host(alpha, 2 * built.dt, settled["height"], camber)
    data = mujoco.MjData(model)
    data.qvel[0] = data.ctrl[0] = SPEED
    data.qvel[2] = settled["spin"]
    tyres = FlexibleTyres(model, ["wheel"], built=[built])
    rows = []
    while data.time < duration:
        tyres.step(model, data)
        powers = [tyres.power_in[0], tyres.power_slide[0], tyres.power_carcass[0]]
        forces = [built.iso[k] for k in ("fx", "fy", "fz", "mz", "mx")]
        rows.append([*forces, data.qpos[1], *powers, *data.xfrc_applied[tyres.ids[0]]])
    rows = np.array(rows)[-int(round(window / model.opt.timestep)) :]
    mean = rows.mean(axis=0)
    keys = ("fx", "fy", "fz", "mz", "mx", "height", "power_in", "tread", "carcass")
    out = dict(zip(keys, mean[: len(keys)], strict=True))
    out["wrench"] = mean[len(keys) :]  # what the host's wheel got: world axes, at its centre
    return out


def _rig(alpha: float, camber: float = 0.0) -> dict[str, float]:
    roll = RollOptions(tyre=default_tyre(), speed=SPEED, load=LOAD, duration=0.8, window=0.2)
    result = corner(None, CorneringOptions(roll=roll, slip_angle=alpha, camber=camber))
    out = {k: result.mean(k) for k in ("fx", "fy", "fz", "mz")}
    for k in ("mx_centre", "my_centre", "mz_centre"):  # about the wheel centre
        out[k] = result.mean(k)
    out["power_balance"] = result.power_balance  # supplied / dissipated
    return out


@pytest.fixture(scope="module")
def cornering():
    alpha = math.radians(2.0)
    return _run_host(alpha), _rig(alpha)


def test_slip_angle_forces_match_the_rig(cornering):
    host, rig = cornering
    # Measured: Fy -5.8e-5, Mz +6.8e-4, Fz +2.8e-4, Fx 0.009 N (of -40.7 N) at 2 deg.
    assert host["fy"] == pytest.approx(rig["fy"], rel=3e-4)
    assert host["mz"] == pytest.approx(rig["mz"], rel=2.5e-3)
    assert host["fz"] == pytest.approx(rig["fz"], rel=1e-3)
    assert host["fx"] == pytest.approx(rig["fx"], abs=0.05)


def test_the_host_gets_the_rig_s_wrench_in_world_axes(cornering):
    """The wrench written to xfrc_applied: the rig's ISO force and moment (at the wheel
    centre) turned into the world by the wheel's yaw, here in the test (the heading
    (cos a, -sin a, 0), the axle (sin a, cos a, 0)): the coupling's frame and signs.
    """
    host, rig = cornering
    a = math.radians(2.0)
    axes = np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0],
                     [0.0, 0.0, 1.0]])  # fmt: skip
    force = np.array([rig["fx"], rig["fy"], rig["fz"]]) @ axes
    moment = np.array([rig["mx_centre"], rig["my_centre"], rig["mz_centre"]]) @ axes
    wrench = host["wrench"]
    # Measured: force off by (0.009, -0.20, 0.94) N of (-101.5, -1739.7, 3000.0); moment by
    # (0.040, -0.011, 0.163) N m of (-489.3, 17.09, 7.00). The world Mz's sign flipped is
    # 14.2 N m off, the moment left in wheel axes 17.1 N m (My).
    np.testing.assert_allclose(wrench[:3], force, atol=3.0)
    np.testing.assert_allclose(wrench[3:], moment, atol=0.5)


def test_camber_matches_the_rig():
    """The wheel leaning 2 deg (its body turned about x): the camber path (the height over
    cos(gamma), the rim's speed along the wheel plane, the road's inclination, the ISO
    rotation) against the rig's inclined road; moments about the wheel centre."""
    gamma = math.radians(2.0)
    host, rig = _run_host(0.0, camber=gamma), _rig(0.0, camber=gamma)
    # Measured: Fy 33.58 against 33.44 N, Mx -23.808 against -23.830 N m, Mz -2.993
    # against -2.987 N m, Fz +1.3e-4, Fx -40.79 against -40.53 N.
    assert host["fy"] == pytest.approx(rig["fy"], abs=0.45)
    assert host["mx"] == pytest.approx(rig["mx_centre"], rel=3e-3)
    assert host["mz"] == pytest.approx(rig["mz_centre"], rel=6e-3)
    assert host["fz"] == pytest.approx(rig["fz"], rel=5e-4)
    assert host["fx"] == pytest.approx(rig["fx"], abs=0.8)


def test_power_in_is_dissipated(cornering):
    """The host's work on the tyre through the wrench = the tyre model's dissipation.

    At 2 deg both the host and the rig read 2.5-2.7 % more supplied than dissipated (the
    tread's first-order step error, docs/cornering.md): the coupling adds nothing to it.
    """
    host, rig = cornering
    balance = host["power_in"] / (host["tread"] + host["carcass"])
    # Measured: 1.0245 against the rig's 1.0274.
    assert balance == pytest.approx(rig["power_balance"], abs=0.009)


@pytest.fixture(scope="module")
def free_rolling():
    return _run_host(0.0), _rig(0.0)


def test_free_rolling_matches_the_rig(free_rolling):
    host, rig = free_rolling
    # Measured: supplied / dissipated 0.9939 (the rig's 1.0028); rolling resistance
    # 42.108 N against the rig's 42.148 N; Fz 2999.79 against 2999.95 N.
    assert host["power_in"] / (host["tread"] + host["carcass"]) == pytest.approx(1.0, abs=0.018)
    assert host["fx"] == pytest.approx(rig["fx"], rel=0.003)
    assert host["fz"] == pytest.approx(rig["fz"], rel=2e-4)


def test_settle_finds_the_loaded_radius():
    built = FlexibleTyre()
    settled = built.settle(LOAD, SPEED)
    rig = corner(None, CorneringOptions(roll=RollOptions(tyre=default_tyre(), duration=0.8)))
    # Measured: 4.7e-6 m above the rig's loaded radius; the last Fz -0.18 % of the load.
    assert settled["height"] == pytest.approx(rig.rolling.summary()["loaded_radius_m"], abs=1.5e-5)
    assert settled["fz"] == pytest.approx(LOAD, rel=5e-3)


def _cleat_host(road_x: float, speed: float):
    """A light carrier, the load as a force on its free vertical slide (the rig's free axle)."""
    built = FlexibleTyre(road=Scene(ground=(Floor(), Cleat(height=0.01, length=0.02, x=road_x))))
    settled = built.settle(LOAD, speed)
    spin_inertia = 0.8975  # the tyre model's rim and belt about the axle [kg m^2]
    xml = f"""<mujoco>
      <option timestep="{2 * built.dt!r}" gravity="0 0 -9.81" integrator="implicitfast"/>
      <worldbody>
        <body name="carrier" pos="0 0 {settled["height"]!r}">
          <joint name="x" type="slide" axis="1 0 0"/>
          <joint name="z" type="slide" axis="0 0 1"/>
          <inertial pos="0 0 0" mass="0.01" diaginertia="1e-3 1e-3 1e-3"/>
          <body name="wheel">
            <joint name="spin" type="hinge" axis="0 1 0"/>
            <inertial pos="0 0 0" mass="{WHEEL_MASS}" diaginertia="0.5 {spin_inertia} 0.5"/>
          </body>
        </body>
      </worldbody>
      <actuator><velocity joint="x" kv="1e5"/><motor joint="z"/></actuator>
    </mujoco>"""
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.qvel[0] = data.ctrl[0] = speed
    data.qvel[2] = settled["spin"]
    data.ctrl[1] = -(LOAD - (WHEEL_MASS + 0.01) * 9.81)
    return built, settled, model, data


def test_cleat_against_the_rig_free_axle():
    """Over a 10 x 20 mm cleat at 40 km/h the belt's momentum matters: the rig's free axle.

    The host's wheel lumps the belt's mass; the belt's momentum rate relative to the hub
    taken off the wrench is what makes the host's axle the rig's (without it the peak Fz
    was 5.2 % low).
    """
    speed = 40.0 / 3.6
    rig = cleat_test(None, CleatOptions(rig=RollOptions(speed=speed), axle="free"))
    start = 0.6  # the host's road x of the cleat; its clock runs (x_rig - start) / V behind
    offset = (rig.options.cleat.x - start) / speed
    built, settled, model, data = _cleat_host(start, speed)
    tyres = FlexibleTyres(model, ["wheel"], built=[built])
    fz, fx, z = [], [], []
    while data.time < 0.2:
        tyres.step(model, data)
        fz.append(built.iso["fz"])
        fx.append(built.iso["fx"])
        z.append(settled["height"] + data.qpos[1])
    seen = (rig.time > offset) & (rig.time < offset + 0.2)
    # Measured: peak Fz 6797 against 6903 N (-1.5 %); Fx peaks 503 / -709 against
    # 486 / -771 N; the axle's highest 0.31208 against 0.31212 m, lowest 0.29435 against
    # 0.29416 m.
    assert max(fz) == pytest.approx(rig.fz[seen].max(), rel=0.03)
    assert max(fx) == pytest.approx(rig.fx[seen].max(), rel=0.11)
    assert min(fx) == pytest.approx(rig.fx[seen].min(), rel=0.24)
    assert max(z) == pytest.approx(rig.roll.axle_height[seen].max(), abs=1.5e-4)
    assert min(z) == pytest.approx(rig.roll.axle_height[seen].min(), abs=6e-4)


def test_attach_checks_the_host():
    model = _host(0.0, 1e-3, 0.3)
    with pytest.raises(ValueError, match="whole number of the tyre's step"):
        attach(model, "wheel")
    with pytest.raises(ValueError, match="no body"):
        attach(model, "axle")


def test_a_diverging_tyre_raises_instead_of_restarting():
    """MuJoCo resets a model whose state goes bad; the tyre's is off, and the tyre says so."""
    from tyremjc.errors import SimulationDivergedError
    from tyremjc.sim.flex_tyre import HubMotion

    built = FlexibleTyre()
    settled = built.settle(LOAD, SPEED)
    hub = HubMotion(
        heading=np.array([1.0, 0.0, 0.0]), lateral=np.array([0.0, 1.0, 0.0]),
        axle=np.array([0.0, 1.0, 0.0]), height=settled["height"],
        velocity=np.array([SPEED, 0.0, 0.0]), spin=settled["spin"], yaw_rate=0.0, camber=0.0,
        angular_velocity=np.array([0.0, settled["spin"], 0.0]),
    )  # fmt: skip
    built.advance(hub)
    built.data.qvel[10] = np.nan  # a belt node's speed gone bad
    with pytest.raises(SimulationDivergedError, match="diverged in the host's run"):
        built.advance(hub)
