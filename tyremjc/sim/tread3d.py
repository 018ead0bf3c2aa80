r"""The brush tread in two directions: bristles along and across the road, on the 3-D belt.

The in-plane tread (:mod:`tyremjc.sim.tread`) deflects its bristles along the road only.
This tread is its generalisation for cornering (issue 31), on the same ``roll`` mount and
the same belt curve:

* **Where the bristles are rooted.** In the wheel plane a sample is the 2-D tread's: the
  point of the element's cubic Hermite curve at xi = (k + 1/2)/s, with the consistent
  velocity (linear along the chord, Hermite across it with the section rates). Out of the
  plane the belt's contact line moves laterally by w (the lateral slides, linear along the
  element) and its sections twist by psi (the twist hinges about -e_theta, linear). The
  tread has ``brush_rows`` rows across its width b_t (``tread_width``, default the belt
  width) at eta_r = b_t ((r + 1/2)/rows - 1/2): row r of a sample lies at
  p + eta_r (cos psi e_y + sin psi n) (n the outward chord normal), so twist lifts one
  edge and presses the other, and camber loads the rows unequally. Each row carries a
  belt length l / (s rows).
* **The road** is a plane through the origin tilted by the camber gamma about x (the wheel
  stays upright in the model's x-z plane, the road inclines: the same relative position,
  ISO 8855: a positive gamma tilts the wheel's top to -y). Its normal g = (0, sin gamma,
  cos gamma), its axes t_x = x, t_y = (0, cos gamma, -sin gamma): ISO's X, Y, Z. It moves
  along t_y at u = -V sin(alpha) (the slip angle: the wheel's velocity relative to the
  road is V (cos alpha, sin alpha) in ISO axes; the rig carries the axle at V cos alpha
  along x, :mod:`tyremjc.sim.cornering`). It may also turn about its normal at a yaw rate
  omega (``yaw_rate``: the yaw plate test) about the vertical axis through a road point
  (x_c, 0), the contact centre when the turn starts: the road's velocity at road point
  (x, y) is (-omega y, u + omega (x - x_c)), the field of a rigid turn, so the rows across
  the width are carried along x too. Gravity stays along the model's -z (the belt's
  weight, about 1 % of the load, is the only thing this tilts).
* **Normal force** f_n = (k_r delta - c_r v_n) l/(s rows) >= 0, delta = tread depth - g.p,
  v_n = g.v: the 2-D tread's.
* **Bristles.** A row that lands is rooted at its road coordinates (p.t_x, p.t_y), moved
  back along its relative velocity to where it crossed the road within the step
  (``interpolate_landing``: depth / -v_n ago, at most dt; at 60 km/h a row travels about a
  sample spacing a step, and rooting it where the step finds it made F_y 3.4 % short and
  M_z 16 % large at the default step, docs/cornering.md); a root moves with the road (u dt
  along t_y a step; under a yaw rate, rotated by omega dt about (x_c, 0)). The deflection
  e = (p.t_x, p.t_y) - root and the relative velocity e-dot = (v.t_x, v.t_y - u) (less the
  turning road's (-omega y, omega (x - x_c))) give f = -(K e + C e-dot),
  K = diag(k_t, k_y) l/(s rows)
  (``brush_tangential_stiffness``, ``brush_lateral_stiffness``), likewise C.
  **Friction circle**: where |f| > mu f_n the force is mu f_n along -K e (the spring's
  direction) and the root follows so that the spring alone carries it (e = -K^-1 f; the
  return mapping). **Sliding-speed friction**: mu = mu_k + (mu_s - mu_k) exp(-|e-dot| /
  v_S) at the row's speed over the road (``friction`` mu_s, ``kinetic_friction`` mu_k,
  ``stribeck_speed`` v_S; defaults 1.0, 0.8, 2 m/s; mu_k = mu_s is the constant
  coefficient).
* **One point per bristle** (issue 30, commit 8ea154a): the deflection, its rate in the
  damping and the point the force is work-conjugate to are the row's point. The force
  goes to the element's nodes by the 2-D tread's consistent load vector in the wheel plane
  (with its bulge couple), by (1 - xi, xi) to the lateral slides, and by
  (1 - xi, xi) eta (-sin psi f_y + cos psi f.n) to the twist hinges: exactly the transposes
  of the velocity maps. So at every call the generalised forces' power Q.qvel equals
  -D - E-dot + W to rounding (D the reported dissipation, E-dot the springs' rate at the
  same velocities, W = sum f_y u the road's power; ``tests/sim/test_tread3d.py``).

With one row (or an untwisted belt), gamma = 0, u = 0, mu_k = mu_s and
``interpolate_landing`` off the forces are the 2-D tread's (``tests/sim/test_tread3d.py``,
on a 2-D and a 3-D model): the second method of the in-plane forces. Only the flat road is
supported (a scene of one floor); the drum, cleats and profiles are refused by name. The
per-step work is one compiled call (:mod:`tyremjc.sim.tread3d_kernel`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc.dofs import NodeDofs
from tyremjc.model.config import TreadParams
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.sim import tread3d_kernel as kernel
from tyremjc.sim.tread import BrushTread
from tyremjc.sim.tread import tread_kinds

__all__ = ["BrushTread3D", "Tread3DState", "row_offsets"]


#: Places in the kernel's parameter row: the rim's x at rest, the camber's cosine and sine.
_PAR_X0, _PAR_COS, _PAR_SIN = 1, 13, 14


def row_offsets(tread: TreadParams, params: TyreParams) -> np.ndarray:
    """Lateral offsets eta_r of the rows across the tread width, (rows,) [m]."""
    return tread.row_offsets(params.width)


@dataclasses.dataclass
class Tread3DState:
    """The two-direction brush's state (rows of the kernel's buffers; samples x rows).

    Attributes:
        in_contact: Whether each row sample touched at the last step, (m s rows,).
        sliding: Whether it slid (the friction circle), (m s rows,).
        normal_force: Its normal force [N]; tangential_force: along the road's x [N];
            lateral_force: along the road's y (ISO Y) [N], each (m s rows,).
        root_x: The bristle roots' road x [m]; root_y: their road y (ISO Y) [m], each
            (m s rows,), meaningful where ``in_contact``.
        dissipation: The tread's dissipated power at the last step, released bristle
            energy included [W].
    """

    in_contact: np.ndarray
    sliding: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    lateral_force: np.ndarray
    root_x: np.ndarray
    root_y: np.ndarray
    dissipation: float = 0.0


class BrushTread3D:
    """The two-direction brush tread on the ``roll`` mount (2-D or 3-D belt).

    Args:
        model: A compiled model on the ``roll`` mount.
        params: Tyre parameters.
        m: Belt elements [-].
        dofs_per_node: The node's freedoms (``TyreModelConfig.node_dofs``), or the in-plane
            count, 2 (truss) or 3 (beams) [-]; the lateral and twist joints are found by name.
        tread: The tread's parameters.
        scene: The road: a flat floor only (None: the floor).
        camber: Inclination gamma [rad], |gamma| < 0.5 (ISO: positive tilts the top to -y).
        lateral_speed: The road's speed along ISO Y seen from the wheel [m/s], -V sin(alpha),
            or a function of the simulation time.
        yaw_rate: The road's turn rate about its normal (ISO Z) [rad/s], or a function of
            the simulation time; 0 leaves every force as without it, bit for bit.
        yaw_centre: Road x of the turn's axis [m] (at y = 0); None: the rim centre's x
            at the first step with a nonzero yaw rate (the contact centre C then).
        interpolate_landing: Root a landing row where it crossed the road within the step
            (its depth over its approach speed ago, at most the step), deflected by its
            relative motion since; False roots it where the step finds it, undeflected
            (the in-plane tread's way).

    Attributes:
        last_fx, last_fz: Road force along ISO X and Z at the last step [N] (the rolling
            rig records them); last: the kernel's result vector (``tread3d_kernel``).
        last_drum_moment: The tread's reaction on a drum's hinge [N m]: always 0.0 (the
            3-D tread rolls on the flat road only; the rolling rig reads it as it reads
            :attr:`~tyremjc.sim.tread.BrushTread.last_drum_moment`).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        params: TyreParams,
        m: int,
        dofs_per_node: int | NodeDofs,
        tread: TreadParams,
        scene: Scene | None,
        *,
        camber: float = 0.0,
        lateral_speed: float | Callable[[float], float] = 0.0,
        yaw_rate: float | Callable[[float], float] = 0.0,
        yaw_centre: float | None = None,
        interpolate_landing: bool = True,
    ):
        """Looks up the joints (through the in-plane tread's set-up) and packs the kernel."""
        if not kernel.AVAILABLE:
            raise ValueError("the two-direction tread needs the numba package (pip install numba).")
        if scene is not None and (
            scene.drum is not None or any(not isinstance(g, Floor) for g in scene.ground)
        ):
            raise ValueError(
                "the two-direction tread supports the flat road only (a scene of one Floor); "
                "got a drum, cleats or a road profile."
            )
        if not (math.isfinite(camber) and abs(camber) < 0.5):
            raise ValueError(f"camber must be in (-0.5, 0.5) rad, got {camber!r}.")
        base = BrushTread(model, params, m, dofs_per_node, tread, scene, backend="numpy")
        dofs_per_node = len(tread_kinds(dofs_per_node))  # the in-plane freedoms it loads
        self.m, self.a, self.tread, self.camber = m, dofs_per_node, tread, camber
        self._lateral, self._yaw = lateral_speed, yaw_rate
        if yaw_centre is not None and not math.isfinite(yaw_centre):
            raise ValueError(f"yaw_centre must be a finite road x [m] or None, got {yaw_centre!r}.")
        self.yaw_centre = yaw_centre
        self.nv = model.nv
        s = tread.brush_samples
        self.eta = row_offsets(tread, params)
        n = m * s * self.eta.size
        ladr = np.full((4, m), -1, dtype=np.int64)
        if model.njnt and _has_joint(model, names.node_joint_name(0, "lateral")):
            for i in range(m):
                for row, kind in ((0, "lateral"), (1, "twist")):
                    j = model.joint(names.node_joint_name(i, kind))
                    ladr[row, i], ladr[row + 2, i] = j.qposadr[0], j.dofadr[0]
        q_all = np.zeros((3, m), dtype=np.int64)
        d_all = np.zeros((3, m), dtype=np.int64)
        q_all[: len(base._qadr)], d_all[: len(base._dadr)] = base._qadr, base._dadr
        ints = (m, s, dofs_per_node, *base._road, *base._vert, *base._spin, -1, -1, 1, self.nv)
        pars = np.array(
            [params.radius, base._x0, base._z0, tread.radius, tread.brush_radial_stiffness,
             tread.brush_radial_damping, tread.brush_tangential_stiffness,
             tread.brush_tangential_damping, tread.lateral_stiffness, tread.lateral_damping,
             tread.friction, tread.sliding_friction, tread.stribeck_speed, math.cos(camber),
             math.sin(camber), base._reach_l, float(interpolate_landing)],
        )  # fmt: skip
        self._state_f = np.zeros((6, n))
        self._state_b = np.zeros((2, n), dtype=bool)
        self._out = np.zeros(self.nv + 1)
        self.last = np.zeros(kernel.RESULT_SIZE)
        self._args = (
            np.array(ints, dtype=np.int64), pars, q_all, d_all, ladr,
            np.array(base._cis, dtype=complex), np.ascontiguousarray(base.xi[:s]),
            np.ascontiguousarray(self.eta), np.ascontiguousarray(base._gen_index),
            np.zeros((6, m + 1), dtype=complex), self._state_f, self._state_b, self._out,
            self.last,
        )  # fmt: skip
        f, b = self._state_f, self._state_b
        self.state = Tread3DState(
            in_contact=b[0], sliding=b[1], normal_force=f[1], tangential_force=f[0],
            lateral_force=f[2], root_x=f[3], root_y=f[4],
        )  # fmt: skip
        self.last_fx = self.last_fz = self.last_fy = self.last_drum_moment = 0.0
        self._views: tuple = ()
        self._data = None

    @property
    def rim_x(self) -> float:
        """The rim centre's road x with the rig's road slide at zero [m]."""
        return float(self._args[1][_PAR_X0])

    def hub_x(self, qpos: np.ndarray) -> float:
        """The rim centre's road x at the configuration ``qpos`` [m]."""
        return self.rim_x + float(qpos[self._args[0][3]])

    def set_camber(self, camber: float) -> None:
        """Tilts the road to the camber gamma [rad], |gamma| < 0.5, from the next step on."""
        if not (math.isfinite(camber) and abs(camber) < 0.5):
            raise ValueError(f"camber must be in (-0.5, 0.5) rad, got {camber!r}.")
        self.camber = camber
        pars = self._args[1]
        pars[_PAR_COS], pars[_PAR_SIN] = math.cos(camber), math.sin(camber)

    def lateral_speed(self, t: float) -> float:
        """The road's speed along ISO Y at time t [m/s]."""
        u = self._lateral
        return float(u(t)) if callable(u) else float(u)

    def yaw_rate(self, t: float) -> float:
        """The road's turn rate about ISO Z at time t [rad/s]."""
        w = self._yaw
        return float(w(t)) if callable(w) else float(w)

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData, dt: float) -> np.ndarray:
        """Generalised forces of the tread on every DOF, (nv,); updates the brush state."""
        if data is not self._data:
            self._data, self._views = data, (data.qpos, data.qvel)
        qpos, qvel = self._views
        omega = self.yaw_rate(data.time)
        if omega != 0.0 and self.yaw_centre is None:  # the contact centre C at the turn's start
            self.yaw_centre = self.hub_x(qpos)
        centre = 0.0 if self.yaw_centre is None else self.yaw_centre
        kernel.brush3d_forces(
            qpos, qvel, dt, self.lateral_speed(data.time), omega, centre, *self._args
        )
        r = self.last
        self.state.dissipation = float(r[6] + r[9])
        cg, sg = math.cos(self.camber), math.sin(self.camber)
        self.last_fx = float(r[0])
        self.last_fy = float(r[1] * cg - r[2] * sg)
        self.last_fz = float(r[1] * sg + r[2] * cg)
        self.last_drum_moment = 0.0  # the flat road only: no drum's hinge to react on
        return self._out[: self.nv].copy()

    @property
    def contact_length(self) -> float:
        """Extent along x of the touching row samples at the last step [m] (0 if none)."""
        lo, hi = self.last[10], self.last[11]
        return float(hi - lo) if hi >= lo else 0.0

    def power_terms(self) -> dict[str, float]:
        """The last call's dissipation, the springs' rate and the road's power [W]."""
        r = self.last
        return {
            "dissipation": float(r[6]),
            "elastic_rate": float(r[7]),
            "road_power": float(r[8]),
            "released": float(r[9]),
        }

    def resultant(self) -> dict[str, float]:
        """The road's force and moment on the tyre at the last step, ISO 8855 wheel axes.

        Forces along X, Y, Z (x forward, y left, Z the road normal); moments about the rim
        centre (``m*_centre``) and about the contact centre C (``m*``: the point of the road
        in the wheel plane below the rim centre, the ISO C-axis origin) [N, N m]; the
        contact point (the normal-force-weighted centre of the rows, x and y relative to C)
        and the patch's centre ``patch_x`` (the middle of the touching rows' x range, from
        C) [m].
        """
        ints = self._args[0]
        qpos = self._views[0] if self._views else np.zeros(max(ints[3], ints[5]) + 1)
        raw = self.last[:, None]
        series = self.resultant_series(raw, np.array([qpos[ints[3]]]), np.array([qpos[ints[5]]]))
        return {k: float(v[0]) for k, v in series.items()}

    def resultant_series(
        self, raw: np.ndarray, road_q: np.ndarray, vertical_q: np.ndarray
    ) -> dict[str, np.ndarray]:
        """:meth:`resultant` of recorded kernel results (RESULT_SIZE, k) and rim slides (k,)."""
        pars = self._args[1]
        cg, sg = math.cos(self.camber), math.sin(self.camber)
        f, m_hub = raw[0:3], raw[3:6]
        h = pars[2] + vertical_q  # the rim centre's height above C = (x_hub, 0, 0)
        hub_x = pars[1] + road_q
        m_c = m_hub + np.array([-h * f[1], h * f[0], np.zeros_like(h)])  # + (0, 0, h) x F
        fz = raw[2]
        safe = np.where(fz != 0, fz, 1.0)
        touching = raw[11] >= raw[10]
        lo, hi = np.where(touching, raw[10], hub_x), np.where(touching, raw[11], hub_x)
        patch = 0.5 * (lo + hi) - hub_x
        return {
            "fx": f[0], "fy": f[1] * cg - f[2] * sg, "fz": f[1] * sg + f[2] * cg,
            "mx": m_c[0], "my": m_c[1] * cg - m_c[2] * sg, "mz": m_c[1] * sg + m_c[2] * cg,
            "mx_centre": m_hub[0], "my_centre": m_hub[1] * cg - m_hub[2] * sg,
            "mz_centre": m_hub[1] * sg + m_hub[2] * cg,
            "contact_x": np.where(fz != 0, raw[13] / safe - hub_x, 0.0),
            "contact_y": np.where(fz != 0, raw[14] / safe, 0.0), "patch_x": patch,
            "road_power": raw[8],
        }  # fmt: skip


def _has_joint(model: mujoco.MjModel, name: str) -> bool:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name) >= 0
