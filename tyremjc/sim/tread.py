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
* **Brush.** A bristle is anchored on the road where a sample enters the contact (a point on
  the road: where the road's tangent turns, at a cleat's faces, its deflection along the new
  tangent is that of the root's position, not of a coordinate that jumps; on a drum the
  root turns with the surface); the sample's deflection e from its root along the road
  tangent t gives :math:`f_t = -(k_t e + c_t \dot e)\,l/s`, limited to :math:`\mu f_n`
  (Coulomb: the anchor slides). This is the brush model of tyre theory: the slip
  stiffness of a rigid-carcass brush is :math:`k_t L^2/2` for a contact length L
  (:func:`brush_slip_stiffness`), and the force saturates at mu F_z.
* **One point per bristle.** The deflection, its rate in the damping and the point the
  force is work-conjugate to are the sample's (the belt centreline's): the tread is a
  shear layer between the belt and the road, its depth entering through the penetration
  only. So the bristle's spring does no net work and its damping is exactly the power it
  removes (the tread's power identity, ``tests/sim/test_tread.py``). Before issue 30 the
  deflection was the sample's but the force was applied at the tread's tip, a distance d
  below the sample, rotating with the chord: the chord's rotation times d did +19.8 W of
  spurious work at m = 64, 60 km/h, 3 kN (3 % of the dissipation). Making the tip the
  bristle's one point instead (tip = sample + r n, its deflection, rate and force) also
  closes the books (0.995), but the belt's turning at the patch's ends then shears the
  stuck tips by about r times the entry angle, which moves R_e from the belt (300.4 mm)
  to 305.4 mm and gives the slip curve a drive/brake asymmetry of 1.031 against brush
  theory's 0.980 (the sample's point: 0.989; docs/rolling.md).
* **Forces on the model.** Each sample's force (normal along the road normal, tangential
  along its tangent) acts at the sample. It is distributed to its element's two nodes
  with the element's consistent load vector (linear along the chord, Hermite across it,
  with the hinge moments), applied as generalised forces on every DOF it does work on,
  the rim's road slide, vertical slide and spin hinge included: an external force, whose
  reaction goes to the road (or the drum), not to the rim. Its moment about the chord
  point those loads assume (the curve's bulge w f_c) is added as a couple of opposite
  normal forces on the element's two nodes, so that the belt and the wheel receive the
  force's full moment about the sample. The tangential force's lever about the axle is
  therefore the sample's height, d (about 9.3 mm at 3 kN) less than the road's: a wheel
  torque T is carried by F_x = T / (axle height - d). On a drum the reaction reaches the
  drum's hinge (:attr:`BrushTread.last_drum_moment`), and on its cylinder (radius R) the
  tyre takes R / (R + d) of the tangential force, the rate of the deflection being that
  of the sample's projection on the surface
  (:meth:`tyremjc.sim.tread_reference.ReferenceForces._road_frame`).

The forces are explicit (computed from the state before each step), so the automatic
step's bound holds the tread's radial stiffness on every node
(:func:`tyremjc.model.spectrum.stable_timestep`; in 3-D also its lateral and twist
stiffness, :func:`tyremjc.model.out_of_plane.sms_stable_timestep`); the default tread's own
frequency on a node mass (about 3.7e3 rad/s at m = 64) does not limit it. Geometry and
kinematics are computed from ``qpos`` and ``qvel`` in NumPy (no MuJoCo call), for the
``roll`` rim mount (road slide, vertical slide, spin hinge) with the wheel in the x-z
plane.

Only the elements that can touch are sampled. A sample lies at most
:math:`|w| \le l\,\xi(1-\xi)\max|\alpha| \le \pi l/4` from its chord, so at least
:math:`\min(z_i, z_j) - \pi l/4` high; every road element lies below a height
:math:`z_\mathrm{top}`, at a distance of at least :math:`(z - z_\mathrm{top})/f` above it
(f = 1 for the floor, cleats and the drum, :math:`\sqrt{1 + s^2}` for a road profile of
largest slope s). An element whose lower node is too high to come within r plus
:math:`f \pi l/4` of the road cannot touch and is skipped (a bound, not a heuristic: the
forces equal those of sampling every element). The sample quantities come from one small
matrix product of per-element columns, the loads' per-element sums from another, their
assembly onto the DOFs from one ``bincount``.
"""

from __future__ import annotations

import dataclasses
import math

import mujoco
import numpy as np
from numpy.lib.stride_tricks import as_strided

from tyremjc import _naming as names
from tyremjc import dofs
from tyremjc.model.config import TreadParams
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.sim import tread_kernel
from tyremjc.sim.ground import Ground
from tyremjc.sim.tread_reference import _ER
from tyremjc.sim.tread_reference import _POS
from tyremjc.sim.tread_reference import _REL
from tyremjc.sim.tread_reference import _TU
from tyremjc.sim.tread_reference import _TURN
from tyremjc.sim.tread_reference import _VEL
from tyremjc.sim.tread_reference import ReferenceForces
from tyremjc.sim.tread_reference import sample_weights

__all__ = [
    "BACKENDS",
    "BrushTread",
    "Ground",
    "TreadState",
    "brush_slip_stiffness",
    "tread_kinds",
    "tread_node",
]

#: Implementations of :meth:`BrushTread.forces`: ``auto`` (compiled where Numba imports),
#: ``numba`` (:mod:`tyremjc.sim.tread_kernel`), ``numpy`` (the reference, no compiler).
BACKENDS = ("auto", "numba", "numpy")
#: Marks a last evaluation held in the compiled kernel's buffers.
_COMPILED = ("compiled",)
#: The node freedoms the tread reads and loads, in the rows of its (and the compiled
#: kernel's) address arrays: the in-plane ones (the rotation on beam belts only).
_TREAD_KINDS = (dofs.RADIAL.kind, dofs.TANGENTIAL.kind, dofs.ROTATION.kind)
_ROW_R, _ROW_T, _ROW_ROT = (_TREAD_KINDS.index(k) for k in _TREAD_KINDS)


def tread_node(node_dofs: int | dofs.NodeDofs) -> dofs.NodeDofs:
    """The belt node's freedoms (:class:`tyremjc.dofs.NodeDofs`) from the node or its size.

    Args:
        node_dofs: The node's freedoms (``TyreModelConfig.node_dofs``), or the in-plane
            count: 2 (truss: radial, tangential) or 3 (beams: and the section rotation) [-].

    Raises:
        ValueError: For another count, or a node without the radial and tangential slides.
    """
    if not isinstance(node_dofs, dofs.NodeDofs):
        if isinstance(node_dofs, bool) or node_dofs not in (2, 3):
            raise ValueError(
                f"dofs_per_node must be 2 (truss) or 3 (beams), or a NodeDofs, got {node_dofs!r}."
            )
        return dofs.node_dofs(rotation=node_dofs == 3)
    if not (node_dofs.has(dofs.RADIAL.kind) and node_dofs.has(dofs.TANGENTIAL.kind)):
        raise ValueError(
            f"the tread needs the nodes' radial and tangential slides, got {node_dofs.kinds}."
        )
    return node_dofs


def tread_kinds(node_dofs: int | dofs.NodeDofs) -> tuple[str, ...]:
    """The node freedoms the tread reads and loads: radial, tangential[, rotation].

    In the order of the rows of its address arrays (and of the compiled kernel's), which
    is not necessarily the node's (see :func:`tread_node` for the argument).
    """
    node = tread_node(node_dofs)
    return tuple(k for k in _TREAD_KINDS if node.has(k))


def brush_slip_stiffness(tread: TreadParams, contact_length: float) -> float:
    """Longitudinal slip stiffness of a rigid-carcass brush, k_t L^2 / 2 [N per unit slip].

    With the bristles anchored at the leading edge and deflected by kappa x over the
    contact (x from the leading edge), the force is k_t kappa L^2 / 2 (tyre theory's brush
    model, small slip, no sliding). The flexible carcass lowers it.
    """
    return 0.5 * tread.brush_tangential_stiffness * contact_length**2


@dataclasses.dataclass
class TreadState:
    """The brush's state and its last forces (for recording).

    Attributes:
        anchor: Position of each sample's bristle root: on the flat road its x, else its
            world x (with ``anchor_z``), shape (m s,) [m] (meaningful while in contact).
        in_contact: Whether each sample touched the road at the last step, shape (m s,).
        normal_force: Normal force of each sample at the last step, shape (m s,) [N].
        tangential_force: Tangential force of each sample (along the road tangent, +x on a
            flat road), shape (m s,) [N].
        sliding: Whether each sample slid (Coulomb limit) at the last step, shape (m s,).
        dissipation: Power dissipated by the tread at the last step (damping and sliding)
            [W].
        anchor_z: World z of each bristle root on a road that is not flat, shape (m s,) [m]:
            the root is a point on the road, so that its deflection along the road's
            tangent stays continuous where the tangent turns (a cleat's faces).
    """

    anchor: np.ndarray
    in_contact: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    sliding: np.ndarray
    dissipation: float = 0.0
    anchor_z: np.ndarray = dataclasses.field(default_factory=lambda: np.zeros(0))


class BrushTread(ReferenceForces):
    """The brush tread of a model on the ``roll`` mount: computes its generalised forces.

    Points and vectors of the x-z plane are complex numbers x + i z internally (a rotation
    is one product); the outward chord normal of a chord direction c is n = -i c.

    Args:
        model: A compiled model on the ``roll`` mount (beam or truss belt, m nodes).
        params: Tyre parameters.
        m: Number of belt elements [-].
        dofs_per_node: The nodes' freedoms (``TyreModelConfig.node_dofs``, a
            :class:`tyremjc.dofs.NodeDofs`), or 2 (truss) or 3 (beams) [-]. The tread reads
            and loads the in-plane ones (radial, tangential and, if the node has it, the
            section rotation); a 3-D node's lateral slide and twist get no force.
        tread: The tread's brush parameters and friction.
        scene: The road (floor, cleats, profiles, drum).
        backend: ``auto`` (the compiled kernel where Numba imports, else NumPy), ``numba``
            or ``numpy`` (:data:`BACKENDS`): the same forces to rounding, the compiled one
            about 15x cheaper a call (docs/performance.md).

    Attributes:
        backend: The implementation in use, ``numba`` or ``numpy``.
        node: The nodes' freedoms (:class:`tyremjc.dofs.NodeDofs`).
        beam: Whether the nodes carry the section rotation (a beam belt's Hermite curve).
        state: The brush state (:class:`TreadState`); its arrays are rows of internal
            buffers (a state assigned from outside is copied into them at the next call).
        last_fx: Road force on the tyre along x at the last step [N]; last_fz: along z [N].
        last_drum_moment: On a drum, the tread's reaction on the drum's hinge at the last
            step (its moment about the drum's axle, about -y; it is in the returned forces)
            [N m]; 0 without a drum.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        params: TyreParams,
        m: int,
        dofs_per_node: int | dofs.NodeDofs,
        tread: TreadParams,
        scene: Scene | None,
        *,
        backend: str = "auto",
    ):
        """Looks up the joint addresses and precomputes the sample weights and indices."""
        if backend not in BACKENDS:
            raise ValueError(f"backend must be one of {', '.join(BACKENDS)}, got {backend!r}.")
        if backend == "numba" and not tread_kernel.AVAILABLE:
            raise ValueError(
                "backend 'numba' needs the numba package (pip install numba); "
                "backend 'numpy' needs nothing."
            )
        if backend == "auto":
            backend = "numba" if tread_kernel.AVAILABLE else "numpy"
        self.backend = backend
        self.node = node = tread_node(dofs_per_node)
        self.beam = node.has(dofs.ROTATION.kind)
        self.m, self.tread = m, tread
        self.radius = params.radius
        self.ground = Ground(scene)
        joint = model.joint

        self._road, self._vert, self._spin = (
            (int(joint(n).qposadr[0]), int(joint(n).dofadr[0]))
            for n in (names.RIM_ROAD_JOINT, names.RIM_VERTICAL_JOINT, names.RIM_SPIN_JOINT)
        )
        kinds = tread_kinds(node)
        # (kind, node) addresses of the tread's freedoms; when every node's joints are
        # consecutive in the node's order (as built), the node coordinates are read as views
        # of qpos / qvel instead of gathered.
        self._qadr, self._dadr = _node_addresses(model, m, kinds)
        self._qblock, self._dblock = map(_block, _node_addresses(model, m, node.kinds))
        self._x0 = float(model.body(names.RIM).pos[0])
        self._z0 = float(model.body(names.RIM).pos[2])
        self._drum = None
        if self.ground.drum is not None:
            self._drum = int(joint(names.DRUM_JOINT).dofadr[0])
            self._drum_q = int(joint(names.DRUM_JOINT).qposadr[0])
        self.nv = model.nv
        self.theta = 2.0 * np.pi * np.arange(m) / m
        self._cis = np.exp(1j * self.theta)
        s = self._s = tread.brush_samples
        xi = (np.arange(s) + 0.5) / s
        self.xi = np.tile(xi, m)  # (m s,), element-major
        self.element = np.repeat(np.arange(m), s)
        nodes = np.arange(m)
        self._nxt = np.roll(nodes, -1)
        self._prv = np.roll(nodes, 1)
        # Flat sample index of (k, e) (samples of one element are contiguous).
        self._sample_index = np.arange(m * s).reshape(m, s).T.copy()  # (s, m)
        self._w_geo, self._w_sum = sample_weights(xi, beam=self.beam)
        # DOF of the (real, imaginary) parts of each generalised-force row at the ends
        # (i, j) of element e, (m, rows, 2, 2): radial + i tangential, road + i vertical,
        # (dropped) + i the nodal forces' moment about the centre, (beams) hinge + i spin.
        ends = np.stack([nodes, self._nxt], axis=1)  # (m, 2)
        index = np.empty((m, 4 if self.beam else 3, 2, 2), dtype=np.intp)
        index[:, 0, :, 0] = self._dadr[_ROW_R][ends]
        index[:, 0, :, 1] = self._dadr[_ROW_T][ends]
        index[:, 1, :, 0] = self._road[1]
        index[:, 1, :, 1] = self._vert[1]
        index[:, 2:, :, 1] = self._spin[1]
        index[:, 2, :, 0] = self.nv  # a slot past the DOFs, dropped
        if self.beam:
            index[:, 3, :, 0] = self._dadr[_ROW_ROT][ends]
        self._gen_index = index.reshape(m, -1)
        # The node height below which an element may touch (its samples lie at most
        # pi l / 4 below the lower node): max(road top + f (tread depth)), plus f_max pi l / 4.
        self._reach_z = self.ground.reach_height(tread.radius)
        self._reach_l = 0.25 * np.pi * max(f for _, f in self.ground._tops)
        # Node kinematics (rows _POS, _VEL, ...), node 0 repeated at the end; its view by
        # element ends (rows, 2, m): [:, 0, e] is node e, [:, 1, e] node e + 1.
        self._buf = np.zeros((6, m + 1), dtype=complex)
        row, col = self._buf.strides
        self._ends = as_strided(self._buf, (6, 2, m), (row, col, col), writeable=False)
        self.last_fx = self.last_fz = self.last_drum_moment = 0.0
        self._last: tuple | None = None
        # The state's arrays are rows of two buffers, written with one scatter each:
        # (tangential force, normal force, scratch, anchor x, anchor z) and (in contact,
        # sliding).
        self._state_f = np.zeros((5, m * s))
        self._state_b = np.zeros((2, m * s), dtype=bool)
        self.state = TreadState(
            anchor=np.zeros(m * s),
            in_contact=np.zeros(m * s, dtype=bool),
            normal_force=np.zeros(m * s),
            tangential_force=np.zeros(m * s),
            sliding=np.zeros(m * s, dtype=bool),
            anchor_z=np.zeros(m * s),
        )
        self._bound: TreadState | None = None
        self._bind()
        self._kernel_args: tuple | None = None
        if self.backend == "numba":
            self._kernel_args = self._pack_kernel(xi)
            tread_kernel.load(np.zeros(model.nq), np.zeros(model.nv), 0.0, 0.0, *self._kernel_args)

    def _pack_kernel(self, xi: np.ndarray) -> tuple:
        """The compiled kernel's arguments after (qpos, qvel, dt, drum angle)."""
        drum = (self._drum_q, self._drum) if self._drum is not None else (-1, -1)
        args = tread_kernel.pack(
            ints=(self.m, self._s, len(self._qadr), *self._road, *self._vert, *self._spin, *drum,
                  int(self.ground.flat), self.nv),
            geometry=(self.radius, self._x0, self._z0, self._reach_z, self._reach_l),
            tread=self.tread, ground=self.ground, qadr=self._qadr, dadr=self._dadr,
            cis=self._cis, xi=xi, gen_index=self._gen_index, state_f=self._state_f,
            state_b=self._state_b,
        )  # fmt: skip
        self._kernel_last, self._kernel_evaluated, self._out = args[-3:]
        self._data, self._views, self._contact_length = None, (), 0.0
        return args

    def _forces_compiled(self, data: mujoco.MjData, dt: float) -> np.ndarray:
        """:meth:`forces` by the compiled kernel (:mod:`tyremjc.sim.tread_kernel`)."""
        st = self.state if self.state is self._bound else self._bind()
        if data is not self._data:  # each data.<array> access builds a new view: cache them
            self._data, self._views = data, (data.qpos, data.qvel)
        qpos, qvel = self._views
        angle = float(qpos[self._drum_q]) if self._drum is not None else 0.0
        if self._drum is not None:
            self.ground.drum_angle = angle
        st.dissipation, n_el, self._contact_length = tread_kernel.brush_forces(
            qpos, qvel, dt, angle, *self._kernel_args
        )
        q = self._out
        self.last_fx = float(q[self._road[1]])
        self.last_fz = float(q[self._vert[1]])
        self.last_drum_moment = float(q[self._drum]) if self._drum is not None else 0.0
        self._last = _COMPILED if n_el else None
        return q[: self.nv].copy()

    def _last_evaluation(self) -> tuple | None:
        """(samples, x, z, road distance, road tangent, state) of the last call, or None."""
        if self._last is not _COMPILED:
            return self._last
        samples = self._kernel_evaluated.nonzero()[0]
        px, pz, d, tx, tz = self._kernel_last[:, samples]
        return samples, px, pz, d, tx + 1j * tz, self.state

    def _bind(self) -> TreadState:
        """Makes the arrays of ``self.state`` (set from outside, e.g. restored) buffer rows."""
        st = self.state
        f, b = self._state_f, self._state_b
        f[0], f[1], f[3] = st.tangential_force, st.normal_force, st.anchor
        f[4] = st.anchor_z if st.anchor_z.size else 0.0
        b[0], b[1] = st.in_contact, st.sliding
        st.tangential_force, st.normal_force, st.anchor, st.anchor_z = f[0], f[1], f[3], f[4]
        st.in_contact, st.sliding = b[0], b[1]
        self._bound = st
        return st

    def _node_coordinates(
        self, x: np.ndarray, block: tuple[int, int] | None, adr: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """Radial + i tangential coordinates (m,) and the rotations (m,) (None: truss)."""
        if block is not None:
            kind = self.node.index
            node = x[block[0] : block[1]].reshape(self.m, self.node.size)
            r, t = kind(dofs.RADIAL.kind), kind(dofs.TANGENTIAL.kind)
            if t == r + 1:  # as built: one view
                q = node[:, r : r + 2].view(complex)[:, 0]
            else:
                q = node[:, r] + 1j * node[:, t]
            return q, node[:, kind(dofs.ROTATION.kind)] if self.beam else None
        q = x[adr]
        return q[_ROW_R] + 1j * q[_ROW_T], q[_ROW_ROT] if self.beam else None

    def _kinematics(self, qpos: np.ndarray, qvel: np.ndarray) -> complex:
        """Fills the node buffer from the state; returns the rim centre x + i z [m]."""
        m = self.m
        buf = self._buf[:, :m]
        centre = complex(self._x0 + qpos[self._road[0]], self._z0 + qpos[self._vert[0]])
        psi = float(qpos[self._spin[0]])
        wpsi = float(qvel[self._spin[1]])
        q, q_rot = self._node_coordinates(qpos, self._qblock, self._qadr)
        v, v_rot = self._node_coordinates(qvel, self._dblock, self._dadr)
        er, rel, vel, tu = buf[_ER], buf[_REL], buf[_VEL], buf[_TU]
        np.multiply(self._cis, complex(math.cos(psi), math.sin(psi)), out=er)
        np.add(q, self.radius, out=rel)
        rel *= er  # (R + q_r) e_r + q_t e_t, e_t = i e_r
        np.add(rel, centre, out=buf[_POS])
        np.multiply(rel, 1j * wpsi, out=vel)
        vel += v * er
        vel += complex(qvel[self._road[1]], qvel[self._vert[1]])
        if q_rot is not None:
            np.multiply(q_rot, 1j, out=tu)
            np.exp(tu, out=tu)
            tu *= er
            np.add(v_rot, wpsi, out=buf[_TURN].real)  # absolute rotation rate of the sections
        else:
            # Truss: the tangent at a node is the mean of its two chords' directions.
            np.exp(1j * (self._truss_tangent() - 0.5 * np.pi), out=tu)
        self._buf[:, m] = self._buf[:, 0]
        return centre

    def _truss_tangent(self) -> np.ndarray:
        """Tangent angles of a truss belt's nodes: the mean of their chords' directions."""
        pos = self._buf[_POS, : self.m]
        chord_angle = np.angle(pos[self._nxt] - pos)
        return chord_angle + 0.5 * _wrap(chord_angle[self._prv] - chord_angle)

    def nodes(self, qpos: np.ndarray, qvel: np.ndarray) -> dict[str, np.ndarray]:
        """Node positions, velocities and section tangent angles in the x-z plane.

        Returns:
            ``pos``, ``vel``, ``er`` (radial unit vectors), ``et`` (tangential), ``rel``
            (positions relative to the rim centre), all (m, 2); ``tangent`` and ``turn``
            (section tangent angle [rad] and its rate [rad/s], (m,); None on a truss belt),
            ``centre`` (2,) [m].
        """
        centre = self._kinematics(qpos, qvel)
        buf = self._buf[:, : self.m]
        tangent = turn = None
        if self.beam:
            q_rot = self._node_coordinates(qpos, self._qblock, self._qadr)[1]
            tangent = self.theta + float(qpos[self._spin[0]]) + 0.5 * np.pi + q_rot
            turn = buf[_TURN].real.copy()
        return {
            "pos": _xz(buf[_POS]),
            "vel": _xz(buf[_VEL]),
            "er": _xz(buf[_ER]),
            "et": _xz(1j * buf[_ER]),
            "rel": _xz(buf[_REL]),
            "tangent": tangent,
            "turn": turn,
            "centre": np.array([centre.real, centre.imag]),
        }

    @property
    def last_x(self) -> np.ndarray:
        """Positions along the road of the samples evaluated at the last step, (m s,) [m].

        NaN for the samples not evaluated (their elements could not touch).
        """
        x = np.full(self.m * self._s, np.nan)
        last = self._last_evaluation()
        if last is not None:
            x[last[0]] = last[1]
        return x

    @property
    def contact_length(self) -> float:
        """Extent along the road of the samples touching at the last step [m] (0 if none)."""
        if self._last is _COMPILED:  # the kernel measured it
            return self._contact_length
        if self._last is None:
            return 0.0
        px = self._last[1][self._state_b[0][self._last[0]]]
        return float(np.maximum.reduce(px) - np.minimum.reduce(px)) if px.size else 0.0

    @property
    def last_points(self) -> np.ndarray:
        """Contact points (x, z) of the samples evaluated at the last step, (k, 2) [m]."""
        last = self._last_evaluation()
        if last is None:
            return np.zeros((0, 2))
        _, px, pz, d, t, _ = last
        contact = px + 1j * pz - d * 1j * t  # p - d g, the road normal g = i t
        return _xz(np.broadcast_to(contact, px.shape).T.ravel())

    @property
    def last_samples(self) -> np.ndarray:
        """Samples (x, z) evaluated at the last step, (k, 2) [m]: where their forces act."""
        last = self._last_evaluation()
        if last is None:
            return np.zeros((0, 2))
        _, px, pz, _, _, _ = last
        return _xz((px + 1j * pz).T.ravel())

    @property
    def last_forces(self) -> np.ndarray:
        """Road forces (x, z) of the samples evaluated at the last step, (k, 2) [N]."""
        last = self._last_evaluation()
        if last is None:
            return np.zeros((0, 2))
        samples, px, _, _, t, st = last
        f = t * (st.tangential_force[samples] + 1j * st.normal_force[samples])
        return _xz(np.broadcast_to(f, px.shape).T.ravel())

    def _clear(self) -> np.ndarray:
        """No element near the road: no force, every bristle released."""
        (self.state if self.state is self._bound else self._bind()).dissipation = 0.0
        self._state_f[:3] = 0.0
        self._state_b.fill(False)
        self.last_fx = self.last_fz = self.last_drum_moment = 0.0
        self._last = None
        return np.zeros(self.nv)

    def forces(self, model: mujoco.MjModel, data: mujoco.MjData, dt: float) -> np.ndarray:
        """Generalised forces of the tread on every DOF for the state in ``data``, (nv,).

        Updates the brush state (anchors, contact, forces) for a step of ``dt`` [s]. Only
        the elements that can touch the road are sampled (the bound of the module
        docstring). Arrays over samples are (s, e): sample k of the e-th sampled element.
        """
        if self._kernel_args is not None:
            return self._forces_compiled(data, dt)
        return self._forces_numpy(data, dt)


def _node_addresses(
    model: mujoco.MjModel, m: int, kinds: tuple[str, ...]
) -> tuple[np.ndarray, np.ndarray]:
    """The qpos and DOF addresses (kinds, m) of the node joints of these kinds."""
    ids = [[model.joint(names.node_joint_name(i, k)).id for i in range(m)] for k in kinds]
    return model.jnt_qposadr[ids].astype(np.intp), model.jnt_dofadr[ids].astype(np.intp)


def _block(adr: np.ndarray) -> tuple[int, int] | None:
    """(start, stop) of (kind, node) addresses that are consecutive per node, else None."""
    a, m = adr.shape
    start = int(adr[0, 0])
    if np.array_equal(adr, start + np.arange(a)[:, None] + a * np.arange(m)):
        return start, start + a * m
    return None


def _xz(z: np.ndarray) -> np.ndarray:
    """Complex points x + i z as a (k, 2) array of (x, z)."""
    return np.stack([z.real, z.imag], axis=-1)


def _wrap(angle: np.ndarray) -> np.ndarray:
    """Angles wrapped to (-pi, pi]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
