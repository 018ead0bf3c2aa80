r"""The brush tread: a contact that follows the belt between nodes, for rolling.

Rolled on MuJoCo's own contact, the tyre meets the road through one rigid tread capsule per
node and rolls like an m-gon: the ground force ripples at the node-passing frequency (11.5 %
RMS at m = 64, 60 km/h, 3 kN; docs/rolling.md) and the polygon's impacts dissipate, so the
rolling resistance is not converged in m. The brush tread replaces it in rolling
simulations by a continuous tread layer on the belt's own smooth shape:

* **Belt curve.** Between nodes i and j the belt centreline is the beam element's cubic
  Hermite curve (the element's own shape functions): along the chord c (length l) plus a
  transverse deflection :math:`w(\xi) = l[\xi(1-\xi)^2\alpha_i - \xi^2(1-\xi)\alpha_j]` along
  the outward chord normal n, where :math:`\alpha` is the angle of the section tangent
  (reference tangent turned by the node's hinge) from the chord. The curve is C1 across
  nodes. Truss belts (no section rotation) take the tangent as the mean of the two chords
  at the node.
* **Tread samples.** ``brush_samples`` points per element at :math:`\xi = (k + 1/2)/s`, each
  standing for a belt length l/s. A sample at distance d from the ground (signed distance
  of the scene's road: floor, cleats, road profile, drum) penetrates by
  :math:`\delta = r - d` (r the tread depth, ``TreadParams.radius``), and carries the normal
  force :math:`f_n = (k_r\delta + c_r\dot\delta)\,l/s \ge 0` (``brush_radial_stiffness``,
  ``brush_radial_damping`` per belt length).
* **Brush.** A bristle is anchored on the road where a sample enters the contact; its
  deflection e (along the road tangent) gives :math:`f_t = -(k_t e + c_t \dot e)\,l/s`,
  limited to :math:`\mu f_n` (Coulomb: the anchor slides). This is the brush model of tyre
  theory: the slip stiffness of a rigid-carcass brush is :math:`k_t L^2/2` for a contact
  length L (:func:`brush_slip_stiffness`), and the force saturates at mu F_z.
* **Forces on the model.** Each sample's force acts at its contact point on the road. It
  is distributed to its element's two nodes with the element's consistent load vector
  (linear along the chord, Hermite across it, with the hinge moments), applied as
  generalised forces on every DOF it does work on, the rim's road slide, vertical slide
  and spin hinge included: an external force, whose reaction goes to the road, not to
  the rim. Its moment about the chord point those loads assume (the tread depth and the
  curve's bulge: the lever of a braking or driving force below the belt) is added as a
  couple of opposite normal forces on the element's two nodes, so that the belt and the
  wheel receive the force's full moment, and its power is that of the element's rotation
  (near zero in the flat contact patch). Put on the sections' hinges instead, it fed back
  through the curve's shape into the explicit contact and set the hinges (whose rotary
  inertia is tiny) oscillating, 14 degrees at -0.3 slip at m = 64; put on the wheel's spin,
  it did spurious work at the wheel speed (3 % of the rolling resistance).

The forces are explicit (computed from the state before each step); the defaults keep the
tread's own frequency on a node mass (about 3.7e3 rad/s at m = 64) inside the explicit
limit of the ``sms`` step. Geometry and kinematics are computed from ``qpos`` and ``qvel``
in NumPy (no MuJoCo call), for the ``roll`` rim mount (road slide, vertical slide, spin
hinge) with the wheel in the x-z plane.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc.build.config import TreadParams
from tyremjc.build.scene import Cleat
from tyremjc.build.scene import Drum
from tyremjc.build.scene import Floor
from tyremjc.build.scene import RoadProfile
from tyremjc.build.scene import Scene
from tyremjc.params import TyreParams

__all__ = ["BrushTread", "Ground", "TreadState", "brush_slip_stiffness"]


def brush_slip_stiffness(tread: TreadParams, contact_length: float) -> float:
    """Longitudinal slip stiffness of a rigid-carcass brush, k_t L^2 / 2 [N per unit slip].

    With the bristles anchored at the leading edge and deflected by kappa x over the
    contact (x from the leading edge), the force is k_t kappa L^2 / 2 (tyre theory's brush
    model, small slip, no sliding). The flexible carcass lowers it.
    """
    return 0.5 * tread.brush_tangential_stiffness * contact_length**2


class Ground:
    """Signed distance to the road of a scene, in the x-z plane (floor, cleats, profile, drum).

    Args:
        scene: The scene; its floor, cleats, road profiles and drum make the road.

    Attributes:
        drum: The scene's drum (its surface moves), or None.
    """

    def __init__(self, scene: Scene | None):
        """Reads the road elements of ``scene``."""
        ground = scene.ground if scene is not None else (Floor(),)
        self._floor = any(isinstance(e, Floor) for e in ground)
        self._cleats = [e for e in ground if isinstance(e, Cleat)]
        self._profiles = [e for e in ground if isinstance(e, RoadProfile)]
        self.drum: Drum | None = next((e for e in ground if isinstance(e, Drum)), None)
        if not (self._floor or self._cleats or self._profiles or self.drum):
            raise ValueError("the scene has no road: add a Floor, Cleat, RoadProfile or Drum.")

    def distance(self, x: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Signed distance of points to the road, and the road's outward unit normal.

        Args:
            x: Point coordinates along the road, shape (k,) [m].
            z: Point heights, shape (k,) [m].

        Returns:
            (distance (k,) [m], normal x (k,), normal z (k,)): the nearest road element's.
        """
        best = np.full(x.shape, np.inf)
        nx = np.zeros(x.shape)
        nz = np.ones(x.shape)

        def take(d: np.ndarray, gx: np.ndarray, gz: np.ndarray) -> None:
            closer = d < best
            best[closer] = d[closer]
            nx[closer] = gx[closer]
            nz[closer] = gz[closer]

        if self._floor:
            take(z.copy(), np.zeros(x.shape), np.ones(x.shape))
        for c in self._cleats:
            if c.shape == "box":
                # Rectangle [xc - L/2, xc + L/2] x [-inf, H] (a block on the floor).
                half = 0.5 * c.length
                qx = np.abs(x - c.x) - half
                qz = z - c.height
                out_x, out_z = np.maximum(qx, 0.0), np.maximum(qz, 0.0)
                outside = np.hypot(out_x, out_z)
                inside = np.minimum(np.maximum(qx, qz), 0.0)
                d = outside + inside
                sx = np.sign(x - c.x)
                # Normal: of the nearest feature (edge, corner or face).
                gx = np.where(outside > 0, sx * out_x / np.maximum(outside, 1e-300), 0.0)
                gz = np.where(outside > 0, out_z / np.maximum(outside, 1e-300), 1.0)
                face_x = (outside <= 0) & (qx > qz)
                gx = np.where(face_x, sx, gx)
                gz = np.where(face_x, 0.0, gz)
                take(d, gx, gz)
            else:
                r = c.cylinder_radius
                cz = c.height - r
                dx, dz = x - c.x, z - cz
                rho = np.maximum(np.hypot(dx, dz), 1e-300)
                take(rho - r, dx / rho, dz / rho)
        for p in self._profiles:
            zg = p.surface_height(x)
            slope = (p.surface_height(x + 1e-4) - p.surface_height(x - 1e-4)) / 2e-4
            norm = np.sqrt(1.0 + slope * slope)
            take((z - zg) / norm, -slope / norm, 1.0 / norm)
        if self.drum is not None:
            cz = -self.drum.radius
            dx, dz = x - self.drum.x, z - cz
            rho = np.maximum(np.hypot(dx, dz), 1e-300)
            take(rho - self.drum.radius, dx / rho, dz / rho)
        return best, nx, nz


@dataclasses.dataclass
class TreadState:
    """The brush's state and its last forces (for recording).

    Attributes:
        anchor: Road position of each sample's bristle root along the road tangent, shape
            (m s,) [m] (meaningful while in contact).
        in_contact: Whether each sample touched the road at the last step, shape (m s,).
        normal_force: Normal force of each sample at the last step, shape (m s,) [N].
        tangential_force: Tangential force of each sample (along the road tangent, +x on a
            flat road), shape (m s,) [N].
        sliding: Whether each sample slid (Coulomb limit) at the last step, shape (m s,).
        dissipation: Power dissipated by the tread at the last step (damping and sliding)
            [W].
    """

    anchor: np.ndarray
    in_contact: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    sliding: np.ndarray
    dissipation: float = 0.0


class BrushTread:
    """The brush tread of a model on the ``roll`` mount: computes its generalised forces.

    Args:
        model: A compiled model on the ``roll`` mount (beam or truss belt, m nodes).
        params: Tyre parameters.
        m: Number of belt elements [-].
        dofs_per_node: 2 (truss) or 3 (beams) [-].
        tread: The tread's brush parameters and friction.
        scene: The road (floor, cleats, profiles, drum).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        params: TyreParams,
        m: int,
        dofs_per_node: int,
        tread: TreadParams,
        scene: Scene | None,
    ):
        """Looks up the joint addresses and precomputes the sample weights."""
        self.m, self.a, self.tread = m, dofs_per_node, tread
        self.radius = params.radius
        self.ground = Ground(scene)
        joint = model.joint
        self._road = (
            int(joint(names.RIM_ROAD_JOINT).qposadr[0]),
            int(joint(names.RIM_ROAD_JOINT).dofadr[0]),
        )
        self._vert = (
            int(joint(names.RIM_VERTICAL_JOINT).qposadr[0]),
            int(joint(names.RIM_VERTICAL_JOINT).dofadr[0]),
        )
        self._spin = (
            int(joint(names.RIM_SPIN_JOINT).qposadr[0]),
            int(joint(names.RIM_SPIN_JOINT).dofadr[0]),
        )
        kinds = ("radial", "tangential", "rotation")[:dofs_per_node]
        self._qadr = np.array(
            [[joint(names.node_joint_name(i, k)).qposadr[0] for k in kinds] for i in range(m)]
        )
        self._dadr = np.array(
            [[joint(names.node_joint_name(i, k)).dofadr[0] for k in kinds] for i in range(m)]
        )
        self._x0 = float(model.body(names.RIM).pos[0])
        self._z0 = float(model.body(names.RIM).pos[2])
        if self.ground.drum is not None:
            self._drum = int(joint(names.DRUM_JOINT).dofadr[0])
        self.theta = 2.0 * np.pi * np.arange(m) / m
        s = tread.brush_samples
        xi = (np.arange(s) + 0.5) / s
        self.xi = np.tile(xi, m)  # (m s,)
        self.element = np.repeat(np.arange(m), s)
        self.last_x = np.zeros(m * s)  # sample positions along the road at the last step [m]
        self.last_fx = 0.0  # road force on the tyre along x at the last step [N]
        self.last_fz = 0.0  # ... and along z [N]
        self.last_points = np.zeros((0, 2))  # the sampled points at the last step [m]
        self.last_forces = np.zeros((0, 2))  # their road forces (x, z) [N]
        self.state = TreadState(
            anchor=np.zeros(m * s),
            in_contact=np.zeros(m * s, dtype=bool),
            normal_force=np.zeros(m * s),
            tangential_force=np.zeros(m * s),
            sliding=np.zeros(m * s, dtype=bool),
        )

    # ------------------------------------------------------------------ kinematics

    def nodes(self, qpos: np.ndarray, qvel: np.ndarray) -> dict[str, np.ndarray]:
        """Node positions, velocities and section tangent angles in the x-z plane."""
        cx = self._x0 + qpos[self._road[0]]
        cz = self._z0 + qpos[self._vert[0]]
        psi = qpos[self._spin[0]]
        vcx, vcz, wpsi = qvel[self._road[1]], qvel[self._vert[1]], qvel[self._spin[1]]
        q = qpos[self._qadr]
        v = qvel[self._dadr]
        ang = self.theta + psi
        er = np.stack([np.cos(ang), np.sin(ang)], axis=1)
        et = np.stack([-np.sin(ang), np.cos(ang)], axis=1)
        rel = (self.radius + q[:, :1]) * er + q[:, 1:2] * et
        pos = np.array([cx, cz]) + rel
        vel = (
            np.array([vcx, vcz])
            + wpsi * np.stack([-rel[:, 1], rel[:, 0]], axis=1)
            + v[:, :1] * er
            + v[:, 1:2] * et
        )
        if self.a == 3:
            tangent = ang + 0.5 * np.pi + q[:, 2]
            turn = wpsi + v[:, 2]  # absolute rotation rate of the sections [rad/s]
        else:
            tangent = turn = None
        return {
            "pos": pos,
            "vel": vel,
            "er": er,
            "et": et,
            "rel": rel,
            "tangent": tangent,
            "turn": turn,
            "centre": np.array([cx, cz]),
        }

    # ------------------------------------------------------------------ forces

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData, dt: float) -> np.ndarray:
        """Generalised forces of the tread on every DOF for the state in ``data``, (nv,).

        Updates the brush state (anchors, contact, forces) for a step of ``dt`` [s]. Only
        the elements with a node within a chord length of the road are sampled.
        """
        m, tread = self.m, self.tread
        node = self.nodes(data.qpos, data.qvel)
        pos, vel = node["pos"], node["vel"]
        nxt = np.roll(np.arange(m), -1)
        chord = pos[nxt] - pos  # (m, 2), element e from node e to e + 1
        length = np.hypot(chord[:, 0], chord[:, 1])
        node_d, _, _ = self.ground.distance(pos[:, 0], pos[:, 1])
        near = np.minimum(node_d, node_d[nxt]) < tread.radius + length
        st = self.state
        self.last_fx = self.last_fz = 0.0
        st.dissipation = 0.0
        q = np.zeros(model.nv)
        if not np.any(near):
            st.in_contact[:] = False
            st.normal_force[:] = 0.0
            st.tangential_force[:] = 0.0
            st.sliding[:] = False
            return q
        c = chord / length[:, None]
        n = np.stack([c[:, 1], -c[:, 0]], axis=1)  # outward for counter-clockwise nodes
        chord_angle = np.arctan2(c[:, 1], c[:, 0])
        if node["tangent"] is not None:
            t_i = node["tangent"]
        else:
            # Truss: the tangent at a node is the mean of its two chords' directions.
            t_i = chord_angle + 0.5 * _wrap(np.roll(chord_angle, 1) - chord_angle)
        t_j = t_i[nxt]
        alpha_i = _wrap(chord_angle - t_i)  # angle from chord towards n (n is c turned -90)
        alpha_j = _wrap(chord_angle - t_j)
        samples = np.flatnonzero(near[self.element])
        i = self.element[samples]
        j = nxt[i]
        xi = self.xi[samples]
        le = length[i]
        w = le * (xi * (1 - xi) ** 2 * alpha_i[i] - xi**2 * (1 - xi) * alpha_j[i])
        p = pos[i] + (xi * le)[:, None] * c[i] + w[:, None] * n[i]
        d, gx, gz = self.ground.distance(p[:, 0], p[:, 1])
        depth = tread.radius - d
        # The force acts where the tread meets the road, a distance d from the centreline
        # along the road normal. Its velocity is the one the generalised forces are
        # work-conjugate to (so damping always dissipates, and the tread's power is
        # exact): the consistent interpolation of the nodes' velocities and the sections'
        # rotation rates, plus the element's rotation times the offset from the chord point.
        contact = p - d[:, None] * np.stack([gx, gz], axis=1)
        offset = contact - (pos[i] + (xi * le)[:, None] * c[i])
        n1, n3, h1, h3 = self._weights(xi, le)
        ci, ni = c[i], n[i]
        v_c = np.sum(((1 - xi)[:, None] * vel[i] + xi[:, None] * vel[j]) * ci, axis=1)
        v_n = np.sum((n1[:, None] * vel[i] + n3[:, None] * vel[j]) * ni, axis=1)
        if node["turn"] is not None:
            v_n = v_n + h1 * node["turn"][i] + h3 * node["turn"][j]
        chord_turn = np.sum((vel[i] - vel[j]) * ni, axis=1) / le
        vp = (
            v_c[:, None] * ci
            + v_n[:, None] * ni
            + chord_turn[:, None] * np.stack([-offset[:, 1], offset[:, 0]], axis=1)
        )
        share = le / tread.brush_samples
        touch = depth > 0
        # Road velocity at the sample (a drum's surface moves).
        road_vx = road_vz = 0.0
        if self.ground.drum is not None:
            omega_d = data.qvel[self._drum]  # about -y: counter-clockwise in x-z
            road_vx = -omega_d * (contact[:, 1] + self.ground.drum.radius)
            road_vz = omega_d * (contact[:, 0] - self.ground.drum.x)
        rel_vx, rel_vz = vp[:, 0] - road_vx, vp[:, 1] - road_vz
        vn = rel_vx * gx + rel_vz * gz  # normal (outward) velocity: penetration rate is -vn
        tx, tz = gz, -gx  # road tangent (+x on a flat road)
        vt = rel_vx * tx + rel_vz * tz
        fn = np.maximum(
            (tread.brush_radial_stiffness * depth - tread.brush_radial_damping * vn) * share, 0.0
        )
        fn = np.where(touch, fn, 0.0)
        # Bristle roots: the contact point's road coordinate along the tangent.
        s_road = contact[:, 0] * tx + contact[:, 1] * tz
        anchor = st.anchor[samples]
        was = st.in_contact[samples]
        anchor = np.where(touch & ~was, s_road, anchor)
        if self.ground.drum is not None:  # the root moves with the drum's surface
            anchor = anchor + (road_vx * tx + road_vz * tz) * dt
        e = np.where(touch, s_road - anchor, 0.0)
        k_t = tread.brush_tangential_stiffness * share
        ft = -(k_t * e + tread.brush_tangential_damping * share * vt)
        limit = tread.friction * fn
        slide = touch & (np.abs(ft) > limit)
        ft = np.where(slide, -np.sign(e + 1e-30 * vt) * limit, ft)
        ft = np.where(touch, ft, 0.0)
        # A sliding bristle's root follows, so that its spring force stays at the limit.
        anchor = np.where(slide, s_road - np.sign(e) * limit / k_t, anchor)
        for array, values in (
            (st.anchor, anchor),
            (st.in_contact, touch),
            (st.normal_force, fn),
            (st.tangential_force, ft),
            (st.sliding, slide),
        ):
            array[:] = 0
            array[samples] = values
        # Radial: the work of the force's non-elastic part, (k delta - f_n) v_n: c v_n^2 while
        # the force is positive, the released spring energy where it is clipped at zero.
        elastic = tread.brush_radial_stiffness * depth * share
        st.dissipation = float(
            np.sum((elastic - fn) * vn, where=touch)
            + np.sum(tread.brush_tangential_damping * share * vt**2, where=touch & ~slide)
            + np.sum(np.abs(ft * vt), where=slide)
        )
        fx = fn * gx + ft * tx
        fz = fn * gz + ft * tz
        self.last_x[:] = np.nan
        self.last_x[samples] = p[:, 0]
        # Its moment about the chord point the nodal loads assume (added as a couple).
        moment = offset[:, 0] * fz - offset[:, 1] * fx
        self.last_points = contact
        self.last_forces = np.stack([fx, fz], axis=1)
        self.last_fx = float(fx.sum())
        self.last_fz = float(fz.sum())
        return self._generalised(q, fx, fz, moment, c, n, le, i, j, xi, node)

    def _weights(
        self, xi: np.ndarray, le: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Transverse shape functions of a sample: node weights N1, N3, section weights H1, H3.

        Beams: cubic Hermite (N1 = 1 - 3 xi^2 + 2 xi^3, H1 = -l xi (1 - xi)^2, ...; the
        section rotation turns the tangent away from the outward chord normal). Truss:
        linear, no sections.
        """
        if self.a == 3:
            n3 = 3 * xi**2 - 2 * xi**3
            return 1 - n3, n3, -le * xi * (1 - xi) ** 2, le * xi**2 * (1 - xi)
        zero = np.zeros_like(xi)
        return 1 - xi, xi, zero, zero

    def _generalised(
        self,
        q: np.ndarray,
        fx: np.ndarray,
        fz: np.ndarray,
        moment: np.ndarray,
        c: np.ndarray,
        n: np.ndarray,
        le: np.ndarray,
        i: np.ndarray,
        j: np.ndarray,
        xi: np.ndarray,
        node: dict[str, np.ndarray],
    ) -> np.ndarray:
        """Adds the consistent nodal loads of the sample forces to ``q`` (generalised)."""
        m = self.m
        f_c = fx * c[i, 0] + fz * c[i, 1]
        f_n = fx * n[i, 0] + fz * n[i, 1]
        n1, n3, h1, h3 = self._weights(xi, le)
        # The offset moment as a couple across the element: +M/l n at node i, -M/l n at j.
        couple = moment / le
        node_f = np.empty((m, 2))
        for k in range(2):
            fi = (1 - xi) * f_c * c[i, k] + (n1 * f_n + couple) * n[i, k]
            fj = xi * f_c * c[i, k] + (n3 * f_n - couple) * n[i, k]
            node_f[:, k] = np.bincount(i, fi, m) + np.bincount(j, fj, m)
        er, et, rel = node["er"], node["et"], node["rel"]
        q[self._dadr[:, 0]] += np.sum(node_f * er, axis=1)
        q[self._dadr[:, 1]] += np.sum(node_f * et, axis=1)
        total = node_f.sum(axis=0)
        q[self._road[1]] += total[0]
        q[self._vert[1]] += total[1]
        # Spin: the moment of the nodal forces about the centre, counter-clockwise positive.
        spin_moment = float(np.sum(rel[:, 0] * node_f[:, 1] - rel[:, 1] * node_f[:, 0]))
        if self.a == 3:
            mom = np.bincount(i, f_n * h1, m)
            mom += np.bincount(j, f_n * h3, m)
            q[self._dadr[:, 2]] += mom
            spin_moment += float(mom.sum())

        q[self._spin[1]] += spin_moment
        return q


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
