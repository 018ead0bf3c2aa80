r"""A flexible 3-D tyre on any MuJoCo body, co-simulated: its own model advanced beside the host's.

:func:`attach` mounts a tyre on a wheel body of any compiled model (the host: a car, a
robot, a rig): the tyre is the cornering rig's 3-D belt with the two-direction brush tread
(:mod:`tyremjc.sim.tread3d`) in a MuJoCo model of its own, and each host step

1. reads the wheel body's motion from the host (after ``mj_step1``: its centre, axle,
   velocity, angular velocity),
2. moves the tyre's rim to follow it for the host step's duration, in ``substeps`` tyre
   steps (the tyre's own stable step; the host's step must be a whole number of them),
3. applies the road's force and moment on the tyre, averaged over those substeps, to the
   wheel body (``xfrc_applied``, at the wheel centre), in the host's world axes.

**The coupling** (a motion-driven co-simulation, as the vehicle codes drive FTire or
MF-Swift: the host owns the hub, the tyre returns the hub's wrench). The tyre model keeps
its wheel upright in its x-z plane; the host's wheel is described to it in the road's
ISO 8855 axes: heading h = (a x z)/|a x z| (a the axle), lateral l = z x h, normal z (a
flat road at z = 0 of the host's world). The tyre's rim slides along x at the hub's speed
v.h, along its wheel-plane vertical w to the hub's height H / cos(gamma) above the road,
and spins at the wheel's spin rate about its axle; the hub's side speed becomes the road's
speed under the wheel, u = -(v.a) / cos(gamma) (a Galilean change of frame, the cornering
rig's slip angle: ``tyremjc.sim.cornering``), the hub's camber gamma = asin(a.z) the road's
inclination, and the wheel frame's yaw rate r about z the road's turn -r about the hub
(the yaw plate's turn: turn slip). The rim's three joints carry a large armature, so that
the tyre's forces do not move it: its motion is the host's, written into ``qvel`` (and the
height into ``qpos``) before each substep. The belt's deformation dynamics is the tyre
model's; the hub's acceleration enters it as the inertial load -mu a_hub on the belt (the
tyre model's gravity is g - a_hub in the wheel frame, a_hub from the host's hub velocity
over a host step). The rotation of the wheel frame (yaw rate, camber rate) is not an
inertial load on the belt here: a 0.3 rad/s yaw's centrifugal load on the 7.2 kg belt is
0.2 N, and the spinning belt's gyroscopic moment is the host's (its wheel carries the
rigid spin inertia). Nor is a change of the spin rate: the rim's spin is the host's,
written each step, so the belt does not feel the wheel's spin acceleration (over a cleat
this leaves the Fx peaks 4-8 % off the rig's free axle; docs/vehicle.md).

**Masses.** The host's wheel body carries the whole wheel's mass and spin inertia (rim and
belt), as if the belt moved with the hub; the force it gets is the road's less the rate of
the belt's linear momentum relative to the hub (MuJoCo's subtree velocity of the tyre
model, differenced over host steps), so that the host's balance is the rim's under the
belt's force (over a 10 mm cleat at 40 km/h this rate reaches a fifth of the load; at
handling frequencies a few newtons), and the moment the road's less the rate of the
belt's angular momentum about the hub beyond its rigid spin (the host wheel carries the
rigid spin inertia).

**Start.** :meth:`FlexibleTyre.settle` rolls the tyre alone at a speed under a load (the
hub's height found by a compliant axle, its spin by a free wheel) until both settle, so
that a host started at its static tyre loads starts on loaded, rolling tyres (the car of
:mod:`tyremjc.sim.vehicle` is built to stand on the settled heights).

With the host a rig of the same wheel (``tests/sim/test_flex_tyre.py``) the road forces
match :func:`tyremjc.sim.rolling.roll` and :func:`tyremjc.sim.cornering.corner`.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc.analysis.formulation_modes import sms_inertia
from tyremjc.errors import SimulationDivergedError
from tyremjc.model.config import RimMount
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.model.tyre import build_spec
from tyremjc.params import TyreParams
from tyremjc.sim import tread3d_kernel
from tyremjc.sim import tread_kernel
from tyremjc.sim.cornering import CorneringOptions
from tyremjc.sim.tread import BrushTread
from tyremjc.sim.tread3d import BrushTread3D

__all__ = ["CAMBER_LIMIT", "FlexibleTyre", "HubMotion", "attach", "default_tyre"]

#: The rim joints' armature [kg, kg m^2]: the tread's forces move the rim by less than
#: 1e-8 of the host's motion in a step.
RIM_ARMATURE = 1e7
#: Largest camber of the hub against the road the tyre accepts [rad] (the tread's bound).
CAMBER_LIMIT = 0.45
_BAD = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADQPOS,
)
_SETTLE_DAMPING = 1.5e4  # compliant axle of the settle: N s/m per N of load error
_SETTLE_SPIN_INERTIA = 1.0  # free wheel of the settle [kg m^2]


def default_tyre() -> TyreModelConfig:
    """The tyre the cornering rig rolls: beam+string m = 64, ``sms``, 3-D, its dampers."""
    return CorneringOptions().roll.rig_tyre


@dataclasses.dataclass(frozen=True)
class HubMotion:
    """A wheel hub's motion seen from the road, ISO 8855 axes (host world units, SI).

    Attributes:
        heading: Unit vector x of the road axes (horizontal, the wheel's heading) [-].
        lateral: Unit vector y of the road axes (horizontal, to the left) [-].
        axle: The wheel's spin axis (unit, pointing to the wheel's left) [-].
        height: Wheel centre's height above the road [m].
        velocity: Wheel centre's velocity (world) [m/s].
        angular_velocity: The wheel's angular velocity (world) [rad/s].
        spin: Spin rate about the axle, relative to the wheel frame [rad/s] (positive
            rolling forward).
        yaw_rate: The wheel frame's turn rate about the road normal [rad/s].
        camber: Inclination gamma = asin(axle . z) [rad] (positive: top to -y).
    """

    heading: np.ndarray
    lateral: np.ndarray
    axle: np.ndarray
    height: float
    velocity: np.ndarray
    angular_velocity: np.ndarray
    spin: float
    yaw_rate: float
    camber: float

    @classmethod
    def of_body(cls, model: mujoco.MjModel, data: mujoco.MjData, body: int) -> HubMotion:
        """The motion of ``body`` (spin axis its y, centre its origin) in ``data``."""
        vel = np.zeros(6)
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_BODY, body, vel, 0)
        axle = data.xmat[body].reshape(3, 3)[:, 1].copy()
        heading = np.array([axle[1], -axle[0], 0.0])
        norm = float(np.linalg.norm(heading))
        if norm < 1e-6:
            raise ValueError(f"the wheel body {body}'s axle is vertical: it cannot roll on a road.")
        heading /= norm
        lateral = np.array([-heading[1], heading[0], 0.0])
        omega = vel[:3]
        sin_g = max(-1.0, min(1.0, float(axle[2])))
        # omega = spin a + yaw z + camber rate h (h is normal to a and z, a . z = sin g):
        # omega . a = spin + yaw sin g, omega . z = spin sin g + yaw.
        along = float(omega @ axle)
        yaw = (float(omega[2]) - sin_g * along) / (1.0 - sin_g * sin_g)
        return cls(
            heading=heading, lateral=lateral, axle=axle, height=float(data.xpos[body][2]),
            velocity=vel[3:].copy(), angular_velocity=omega.copy(), spin=along - yaw * sin_g,
            yaw_rate=yaw, camber=math.asin(sin_g),
        )  # fmt: skip


class FlexibleTyre:
    """One flexible tyre on a host's wheel body (see the module docstring).

    Args:
        params: Tyre parameters (Table 1 if None).
        tyre: The tyre model (default :func:`default_tyre`: the cornering rig's); made 3-D
            on a flat road, in-plane (2-D) on a road with cleats or a profile.
        host_timestep: The host's step [s]: a whole number of the tyre's steps (the tyre's
            own step is ``tyre.timestep`` or its formulation's).
        road: The road under the wheel, in the tyre's road coordinate (x = 0 where the
            host's run begins, along the heading; :meth:`settle` ends there): None, a flat
            floor (the 3-D tyre with the two-direction tread); with cleats or a profile the
            in-plane tyre with the rig's tread, for straight running (it refuses slip or
            camber past 1.1 deg).

    Attributes:
        model, data: The tyre's MuJoCo model and data (auto-reset off: a divergence is an
            error, not a silent restart).
        planar: Whether this is the in-plane tyre (a road with obstacles).
        mass, spin_inertia: The rim and belt's mass [kg] and rigid spin inertia about the
            axle [kg m^2]: what the host's wheel body should carry.
        gravity: The host's gravity (world) [m/s^2]; :func:`attach` sets the host's.
        tread: Its two-direction brush tread.
        substeps: Tyre steps per host step [-].
        wrench: What the host's wheel gets at the last host step, world axes: the road's
            mean force (3) and moment about the wheel centre (3) on the tyre, less the
            belt's momentum rates relative to the hub [N, N m].
        iso: The road's mean force and moment on the tyre in ISO 8855 road axes (the
            rig's outputs): ``fx``, ``fy``, ``fz``, ``mx``, ``my``, ``mz`` (about the wheel
            centre) [N, N m], the slip angle ``alpha`` [rad], the
            tread's mean ``dissipation`` and the carcass dampers' ``carcass_dissipation``
            [W].
    """

    def __init__(
        self,
        params: TyreParams | None = None,
        tyre: TyreModelConfig | None = None,
        *,
        host_timestep: float | None = None,
        road: Scene | None = None,
    ) -> None:
        """Builds the tyre's model and tread; checks the host's step against the tyre's."""
        self.params = params or TyreParams()
        scene = road if road is not None else Scene(ground=(Floor(),))
        if scene.drum is not None:
            raise ValueError("road: a drum is a rig, not a road under a host's wheel.")
        self.planar = any(not isinstance(g, Floor) for g in scene.ground)
        dims = 2 if self.planar else 3
        tyre = (default_tyre() if tyre is None else tyre).replace(dims=dims)
        self.unloaded = self.params.radius + tyre.tread.radius
        config = tyre.replace(rim=RimMount.ROLL, contact=False, scene=scene, height=self.unloaded)
        spec = build_spec(self.params, config)
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
        for name in (names.RIM_ROAD_JOINT, names.RIM_VERTICAL_JOINT, names.RIM_SPIN_JOINT):
            spec.joint(name).armature = RIM_ARMATURE
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.config = config
        self.lateral = 0.0  # the road's speed along ISO Y under the wheel [m/s]
        self.turn = 0.0  # the road's turn rate [rad/s]
        if self.planar:  # cleats or a profile: the in-plane tread, which rolls over them
            self.tread = BrushTread(
                self.model, self.params, config.m, config.node_dofs, config.tread, scene,
                backend="numba" if tread_kernel.AVAILABLE else "numpy",
            )  # fmt: skip
            self.tread.camber = 0.0
        else:
            self.tread = BrushTread3D(
                self.model, self.params, config.m, config.node_dofs, config.tread, scene,
                lateral_speed=lambda t: self.lateral, yaw_rate=lambda t: self.turn,
                yaw_centre=0.0,
            )  # fmt: skip
        self.dt = float(self.model.opt.timestep)
        self.substeps = 1
        if host_timestep is not None:
            self.use_host_timestep(host_timestep)
        joint = self.model.joint
        self._q = {k: int(joint(j).qposadr[0]) for k, j in self._joints()}
        self._v = {k: int(joint(j).dofadr[0]) for k, j in self._joints()}
        # The rim's spin hinge points along -y: a forward roll is a negative hinge speed.
        self._spin_sign = float(self.model.jnt_axis[joint(names.RIM_SPIN_JOINT).id][1])
        self._raw = np.zeros(tread3d_kernel.RESULT_SIZE)
        self._rim = self.model.body(names.RIM).id
        parents = self.model.body_parentid
        below = [b for b in range(self.model.nbody) if self._hangs_from(parents, b, self._rim)]
        self._subtree = np.array(below, dtype=int)  # the rim and the bodies below it
        self.gravity = np.array(self.model.opt.gravity)
        self.mass, self.spin_inertia = self._rigid_inertia()
        self._rim_velocity = np.zeros(3)  # the rim's velocity in the last substep [m/s]
        self._spin_rate = 0.0  # its spin hinge's speed there [rad/s]
        self._momentum: np.ndarray | None = None  # the belt's relative momentum [kg m/s]
        self._qvel = np.zeros(self.model.nv)
        self._sms_tendons, _ = sms_inertia(self.model)
        self._sms_k = self.model.tendon_stiffness[self._sms_tendons] * config.damping
        self._carcass = 0.0
        self._velocity: np.ndarray | None = None  # the hub's last velocity (world)
        self.wrench = np.zeros(6)
        self.iso: dict[str, float] = {}

    def _rigid_inertia(self) -> tuple[float, float]:
        """The rim and belt's mass [kg] and spin inertia about the axle [kg m^2], at rest."""
        data = mujoco.MjData(self.model)
        mujoco.mj_kinematics(self.model, data)
        r = data.xipos[self._subtree] - data.xpos[self._rim]
        m = self.model.body_mass[self._subtree]
        inertia = float(m @ (r[:, 0] ** 2 + r[:, 2] ** 2))
        inertia += float(self.model.body_inertia[self._subtree][:, 1].sum())
        return float(m.sum()), inertia

    @staticmethod
    def _hangs_from(parents: np.ndarray, body: int, root: int) -> bool:
        while body > 0 and body != root:
            body = int(parents[body])
        return body == root

    def use_host_timestep(self, host_timestep: float) -> None:
        """Sets the tyre steps per host step; the host's step must be a whole number of them."""
        host_dt = float(host_timestep)
        self.substeps = round(host_dt / self.dt)
        if self.substeps < 1 or abs(self.substeps * self.dt - host_dt) > 1e-9 * host_dt:
            raise ValueError(
                f"the host's timestep must be a whole number of the tyre's step {self.dt:.6g} s "
                f"(e.g. {max(1, self.substeps) * self.dt:.6g} s), got {host_dt!r}."
            )

    @staticmethod
    def _joints() -> tuple[tuple[str, str], ...]:
        return (
            ("road", names.RIM_ROAD_JOINT),
            ("vertical", names.RIM_VERTICAL_JOINT),
            ("spin", names.RIM_SPIN_JOINT),
        )

    def _set_camber(self, camber: float) -> None:
        if self.planar:
            return  # the in-plane tyre stays upright (checked in advance)
        if not abs(camber) < CAMBER_LIMIT:
            raise SimulationDivergedError(
                f"the wheel's camber against the road reached {math.degrees(camber):.1f} deg "
                f"(the tyre accepts {math.degrees(CAMBER_LIMIT):.0f}): the host rolled over "
                "or diverged; try a smaller steer or a smaller time step."
            )
        self.tread.set_camber(camber)

    def _substep(self, vx: float, height: float, rate: float, spin: float) -> np.ndarray:
        """One tyre step with the rim at ``height`` moving at ``rate``.

        Returns the tread's raw result (:data:`~tyremjc.sim.tread3d_kernel.RESULT_SIZE`):
        the road's force and moment about the rim centre in the tyre model's axes first.
        """
        qpos, qvel = self.data.qpos, self.data.qvel
        qvel[self._v["road"]] = vx
        qpos[self._q["vertical"]] = height / math.cos(self.tread.camber) - self.unloaded
        qvel[self._v["vertical"]] = rate
        qvel[self._v["spin"]] = self._spin_sign * spin
        self._rim_velocity[0], self._rim_velocity[2] = vx, rate
        self._spin_rate = qvel[self._v["spin"]]
        if not self.planar:
            self.tread.yaw_centre = self.tread.hub_x(qpos)
        forces = self.tread.forces(self.model, self.data, self.dt)
        self.data.qfrc_applied[:] = forces
        np.copyto(self._qvel, qvel)
        mujoco.mj_step(self.model, self.data)
        # The dampers' power at the step's start state (the rolling rig's sum, roll_loop).
        v = self.data.ten_velocity[self._sms_tendons]
        self._carcass = -float(self.data.qfrc_damper @ self._qvel) + float(self._sms_k @ (v * v))
        if not self.planar:
            return self.tread.last
        # The in-plane tread's resultant: its generalised forces on the rim's joints (the
        # belt hangs from the rim, so they sum the road's force and its moment about the
        # spin hinge through the rim centre).
        raw = self._raw
        raw[0], raw[2] = forces[self._v["road"]], forces[self._v["vertical"]]
        raw[4] = self._spin_sign * forces[self._v["spin"]]
        raw[6], raw[9] = self.tread.state.dissipation, 0.0
        return raw

    def _iso(self, raw: np.ndarray) -> np.ndarray:
        """Force and moment about the rim centre (6,) in ISO road axes, of a raw result."""
        cg, sg = math.cos(self.tread.camber), math.sin(self.tread.camber)
        f0, f1, f2, m0, m1, m2 = raw[:6]
        return np.array([f0, f1 * cg - f2 * sg, f1 * sg + f2 * cg, m0, m1 * cg - m2 * sg,
                         m1 * sg + m2 * cg])  # fmt: skip

    def advance(self, hub: HubMotion, host_dt: float | None = None) -> np.ndarray:
        """Moves the tyre with ``hub`` for a host step; returns the world wrench (6,).

        The height is carried forward at the hub's normal speed within the step (the
        position the host reaches at its end, to first order).
        """
        v = hub.velocity
        if self.planar:
            self._check_planar(hub)
        self._set_camber(hub.camber)
        cg, sg = math.cos(self.tread.camber), math.sin(self.tread.camber)
        w = np.cross(hub.heading, hub.axle)  # the wheel plane's vertical
        v_a, v_w = float(v @ hub.axle), float(v @ w)
        self.lateral = -v_a / cg
        self.turn = -hub.yaw_rate
        rate = v_w + v_a * sg / cg  # the rim's speed along w (the hub's normal speed / cos)
        step = self.substeps * self.dt if host_dt is None else host_dt
        self._inertial_load(hub, w, step)
        total = np.zeros(tread3d_kernel.RESULT_SIZE)
        vx, vz = float(v @ hub.heading), float(v[2])
        carcass = 0.0
        for k in range(self.substeps):
            total += self._substep(vx, hub.height + vz * k * self.dt, rate, hub.spin)
            carcass += self._carcass
        raw = total / self.substeps
        mean = np.append(self._iso(raw), raw[6] + raw[9])  # + the tread's dissipation
        hub_raw = raw.copy()
        hub_raw[:6] -= self._belt_momentum_rate(step)
        on_hub = self._iso(hub_raw)
        self._check_finite(on_hub, "in the host's run")
        axes = np.array([hub.heading, hub.lateral, [0.0, 0.0, 1.0]])
        self.wrench[:3] = on_hub[:3] @ axes
        self.wrench[3:] = on_hub[3:6] @ axes
        speed = max(abs(float(v @ hub.heading)), 1e-9)
        self.iso = dict(zip(("fx", "fy", "fz", "mx", "my", "mz"), mean[:6].tolist(), strict=True))
        self.iso["alpha"] = math.atan2(float(v @ hub.lateral), speed)
        self.iso["dissipation"] = float(mean[6])
        self.iso["carcass_dissipation"] = carcass / self.substeps
        return self.wrench.copy()

    def _check_finite(self, values: np.ndarray, when: str) -> None:
        """Raises if the tyre model went unstable (MuJoCo's warnings or non-finite state)."""
        bad = [w.name for w in _BAD if self.data.warning[w].number > 0]
        finite = np.all(np.isfinite(values)) and np.all(np.isfinite(self.data.qvel))
        if bad or not finite:
            raise SimulationDivergedError(
                f"the flexible tyre diverged {when} at its time {self.data.time:.4f} s "
                f"({', '.join(bad) or 'non-finite forces'}): try a smaller host step, more "
                "sidewall damping in the tyre file, or --formulation exact."
            )

    def _belt_momentum_rate(self, step: float) -> np.ndarray:
        """The belt's momentum rates relative to the hub (6,): [N], [N m] (tyre model axes).

        Linear: the subtree's momentum in the frame translating with the rim. Angular,
        about the rim centre: the subtree's in that frame less the rigid spin's
        (I(q) omega, the bodies at their deformed places). Sampled at the start of each
        host step's last substep (MuJoCo's subtree velocities of that state, after the
        step), differenced over host steps; zero at the first. The host's wheel carries
        the belt's mass and spin inertia as if rigid, so the wrench it gets is the road's
        less these rates: then its balance is the rim's under the belt's force.
        """
        model, data = self.model, self.data
        mujoco.mj_subtreeVel(model, data)
        rim = self._rim
        mass = model.body_subtreemass[rim]
        hub = data.xpos[rim]
        v_rel = data.subtree_linvel[rim] - self._rim_velocity
        arm = data.subtree_com[rim] - hub
        momentum = np.empty(6)
        momentum[:3] = mass * v_rel
        spin = self._spin_sign * self._spin_rate  # omega_y (the hinge points along -y)
        r = data.xipos[self._subtree] - hub
        m = model.body_mass[self._subtree]
        rigid = spin * (np.array([0.0, float(m @ (r * r).sum(axis=1)), 0.0]) - (m * r[:, 1]) @ r)
        rigid[1] += model.body_inertia[rim][1] * spin
        momentum[3:] = data.subtree_angmom[rim] + mass * np.cross(arm, v_rel) - rigid
        rate = np.zeros(6) if self._momentum is None else (momentum - self._momentum) / step
        self._momentum = momentum
        return rate

    def _check_planar(self, hub: HubMotion) -> None:
        """The in-plane tyre (over cleats, profiles) runs straight and upright only."""
        speed = max(abs(float(hub.velocity @ hub.heading)), 1.0)
        side = float(hub.velocity @ hub.axle) / speed
        if abs(side) > 0.02 or abs(hub.camber) > 0.02:
            raise ValueError(
                f"the in-plane tyre over the road's obstacles ran at {math.degrees(side):.2f} "
                f"deg of slip and {math.degrees(hub.camber):.2f} deg of camber (at most 1.1 "
                "deg each): it has no lateral freedom; drive straight over cleats and profiles."
            )

    def _inertial_load(self, hub: HubMotion, w: np.ndarray, step: float) -> None:
        """The tyre model's gravity: g - a_hub in the wheel frame (h, axle, w)."""
        g = self.gravity
        a = np.zeros(3) if self._velocity is None else (hub.velocity - self._velocity) / step
        self._velocity = hub.velocity.copy()
        effective = g - a
        self.model.opt.gravity[:] = (
            float(effective @ hub.heading),
            float(effective @ hub.axle),
            float(effective @ w),
        )

    def settle(self, load: float, speed: float, duration: float = 0.3) -> dict[str, float]:
        """Rolls the tyre alone at ``speed`` under ``load`` until it settles; its state.

        It rolls over the road's x in [-speed duration, 0] (the rim's road coordinate ends
        at 0, where the host's run begins: place cleats ahead of it).

        The hub's height follows a compliant axle (it sinks at (load - Fz) /
        15 kN s/m, the load ramped in over the first sixth) and its spin a free wheel of
        1 kg m^2 driven by the road's moment, upright, at zero slip angle.

        Returns:
            ``height`` (the loaded radius) [m], ``spin`` [rad/s], and the last ``fz``,
            ``fx`` [N].

        Raises:
            ValueError: If ``load``, ``speed`` or ``duration`` is not positive.
            SimulationDivergedError: If the tyre diverged, or over the last fifth of the
                settle Fz's mean is off the load by 0.5 % or more, it swings by 2 % or
                more, or the spin still drifts by 0.1 % or more.
        """
        for name, value in (("load", load), ("speed", speed), ("duration", duration)):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be a positive number, got {value!r}.")
        mujoco.mj_resetData(self.model, self.data)
        n = int(round(duration / self.dt))
        # It rolls up to the road's x = 0 (the rim at qpos 0), where the host's run begins.
        self.data.qpos[self._q["road"]] = -speed * n * self.dt
        self.turn = self.lateral = 0.0
        self._velocity = None
        self._set_camber(0.0)
        self.model.opt.gravity[:] = self.gravity
        height = self.unloaded
        spin = speed / (self.unloaded - 0.01)
        ramp = duration / 6.0
        fz = fx = 0.0
        tail = np.zeros((n - int(0.8 * n), 2))  # Fz and the spin over the last fifth
        for k in range(n):
            target = load * min(1.0, k * self.dt / ramp)
            rate = (fz - target) / _SETTLE_DAMPING
            out = self._iso(self._substep(speed, height, rate, spin))
            fx, fz = float(out[0]), float(out[2])
            height += rate * self.dt
            spin += self.dt * float(out[4]) / _SETTLE_SPIN_INERTIA
            if k >= n - len(tail):
                tail[k - n + len(tail)] = fz, spin
        self._check_finite(out, "in its settle")
        mean, swing = float(tail[:, 0].mean()), float(np.ptp(tail[:, 0]))
        drift = abs(tail[-1, 1] - tail[0, 1]) / abs(spin)
        if abs(mean - load) >= 5e-3 * load or swing >= 0.02 * load or drift >= 1e-3:
            raise SimulationDivergedError(
                f"the flexible tyre did not settle under {load:.0f} N in {duration:g} s "
                f"(road force over the last fifth {mean:.0f} N, swinging {swing:.0f} N; "
                f"spin drift {drift:.1e}): give it a longer settle."
            )
        self._velocity = self._momentum = None
        return {"height": height, "spin": spin, "fz": fz, "fx": fx}


def attach(
    model: mujoco.MjModel,
    body: str | int,
    params: TyreParams | None = None,
    *,
    tyre: TyreModelConfig | None = None,
    built: FlexibleTyre | None = None,
    road: Scene | None = None,
) -> tuple[int, FlexibleTyre]:
    """Mounts a flexible tyre on ``body`` of a compiled host model (3-D on a flat road).

    The body's frame must have its origin at the wheel centre, its centre of mass there,
    and its y along the spin axis (to the wheel's left); the road is the host's z = 0
    plane. Drive each host step with ``mj_step1``, :meth:`FlexibleTyre.advance` of
    :meth:`HubMotion.of_body`, writing the returned wrench into ``xfrc_applied[body]``,
    then ``mj_step2`` (:class:`tyremjc.sim.vehicle_tyres.FlexibleTyres` does this for
    several wheels).

    Args:
        model: The host model (its ``opt.timestep`` a whole number of the tyre's steps).
        body: The wheel body's name or id.
        params: Tyre parameters (Table 1 if None).
        tyre: The tyre model (default :func:`default_tyre`).
        built: A tyre already built (then ``params``, ``tyre`` and ``road`` are not used).
        road: The road under this wheel in the tyre's road coordinate (x = 0 where the
            host's run begins, along the wheel's heading): a flat floor if None; with
            cleats or a profile the tyre is the in-plane one (straight running only).

    Returns:
        The body's id and its tyre.
    """
    body_id = (
        body if isinstance(body, int) else mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
    )
    if not 0 <= body_id < model.nbody:
        raise ValueError(f"body: no body {body!r} in the model.")
    if np.linalg.norm(model.body_ipos[body_id]) > 1e-12:
        raise ValueError(f"body {body!r} must have its centre of mass at its origin (the hub).")
    flexible = built if built is not None else FlexibleTyre(params, tyre, road=road)
    flexible.use_host_timestep(float(model.opt.timestep))
    flexible.gravity = np.array(model.opt.gravity)
    return body_id, flexible
