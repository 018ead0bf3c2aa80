"""Drop test: the tyre on a rim with its own mass and inertia, dropped onto the floor.

The rim (mass, inertia about the axle, an optional constant downward axle load) is released
with the tread a given height above the floor, falls under gravity, hits the floor and
bounces until damping brings it to rest. The belt is the linear MuJoCo tyre of
:mod:`tyremjc.model` (its reference shape is the inflated one; the beam+string belt carries
the inflation pretension in its string tendons).

Contact model. Every tread capsule collides with the floor with the contact law of
:class:`~tyremjc.model.TreadParams`. Two settings are made on the spec here, on top of
:func:`tyremjc.model.build_spec`:

* the tread geoms get ``priority = 1``, so that a tread-floor contact uses the tread's
  solref/solimp/friction exactly. Without it MuJoCo mixes them with the floor geom's
  defaults (solref 0.02) by ``solmix`` averaging: a tread timeconst of 2 ms became 11 ms;
* the friction cone is elliptic. With the pyramidal default and a stiff contact
  (timeconst 0.5 ms), the node rotations next to the patch (rotary inertia rho I ds, tiny)
  fell into a sustained 7 kHz limit cycle that shook the ground force by +-500 N at rest;
  the elliptic cone does not.

Damping. ``sidewall_damping`` (joint damping on the radial and tangential slides, implicit
in MuJoCo) damps the low modes and the rim's bounce; ``damping`` (stiffness-proportional
beta) damps the high belt modes. In the exact formulation it sits on the tendons
(explicit) and lowers the automatic timestep by the factor sqrt(1 + zeta^2) - zeta,
zeta = beta omega_max / 2; the default ``sms`` formulation carries it on its inertia rows
(:mod:`tyremjc.formulations`).

Energies (``mjENBL_ENERGY``): ``data.energy[1]`` is the kinetic energy; ``data.energy[0]``
is gravity plus the joint and tendon springs, so the elastic energy is ``energy[0]`` minus
the gravitational part sum_b m_b g z_b, computed here. The constant axle load F adds the
potential F z_rim. The soft-contact penetration energy is in none of them.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import math
import os
import time
from typing import Protocol

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc import elements
from tyremjc import formulations
from tyremjc import stepping
from tyremjc.elements import Belt
from tyremjc.errors import SimulationDivergedError
from tyremjc.model import RimMount
from tyremjc.model import RimParams
from tyremjc.model import TreadParams
from tyremjc.model import TyreModelConfig
from tyremjc.model import build_spec
from tyremjc.params import TyreParams

__all__ = [
    "DEFAULT_TREAD",
    "ContactState",
    "DropOptions",
    "DropResult",
    "build_contact_model",
    "contact_spec",
    "contact_state",
    "drop_model",
    "drop_test",
    "lowest_tread_offset",
]

# The drop's default contact: stiff (timeconst 0.5 ms, at least 37 timesteps at m = 128;
# MuJoCo needs >= 2), critically damped, with a smooth onset: impedance 0.01 at zero
# penetration rising to 0.95 at 0.3 mm (penetration about 0.2 mm at rest under 2 kN). With
# MuJoCo's default onset impedance of 0.9 the capsule ends of the nodes beside the patch
# made and broke contact every few steps and fed a 3-10 kHz limit cycle of the node
# rotations (rotary inertia rho I ds, tiny) that never came to rest.
DEFAULT_TREAD = TreadParams()  # the generator's defaults (see TreadParams)

_SERIES = (
    "time",
    "rim_height",
    "rim_velocity",
    "ground_force",
    "n_contacts",
    "penetration",
    "kinetic_energy",
    "elastic_energy",
    "potential_energy",
)


def _check_real(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise TypeError(f"{name} must be a real number, got {value!r}.")
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}.")
    return float(value)


def _check_positive(name: str, value: object) -> float:
    value = _check_real(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be in (0, inf), got {value!r}.")
    return value


def _check_non_negative(name: str, value: object) -> float:
    value = _check_real(name, value)
    if value < 0:
        raise ValueError(f"{name} must be in [0, inf), got {value!r}.")
    return value


@dataclasses.dataclass(frozen=True, kw_only=True)
class DropOptions:
    """What a drop test simulates (SI units).

    Attributes:
        height: Clearance of the lowest tread point above the floor at release [m], >= 0.
        rim_mass: Rim mass [kg].
        rim_inertia: Rim moment of inertia about the axle [kg m^2].
        axle_load: Extra constant downward force on the rim (a sprung mass's weight) [N],
            >= 0.
        mount: ``free`` (6-DOF free joint) or ``rig`` (vertical slide plus spin hinge).
        belt: Belt discretisation.
        m: Number of belt elements, even, >= 8 [-].
        tread: Tread contact law (stiffness via timeconst, damping via dampratio).
        sidewall_damping: Sidewall damping per circumferential length c [N s/m^2], joint
            damping c ds on the node slides (implicit).
        damping: Stiffness-proportional damping beta [s] (explicit: on the tendons, or on
            the ``sms`` rows).
        timestep: Timestep [s]; None: the formulation's automatic one
            (:func:`tyremjc.formulations.timestep`; for ``exact`` half a Gershgorin bound
            of the explicit stability limit).
        duration: Simulated time limit [s].
        velocity_tol: Rest tolerance: every rim and belt-node translational speed below it
            [m/s].
        settle_window: The speeds must stay below ``velocity_tol`` this long, in contact,
            for the drop to count as settled [s].
        record_interval: Time between recorded samples [s] (rounded to whole steps).
        qpos_interval: Time between recorded ``qpos`` frames (for videos) [s]; None records
            none.
        gravity: Gravitational acceleration [m/s^2].
        formulation: A formulation of :mod:`tyremjc.formulations`, with its own automatic
            timestep: ``sms`` (default: the exact stiffness with selective mass scaling,
            radial modes n <= 10 within 1 % of the exact model, the drop within 0.5 mm of
            it, 19x faster through the drop test at m = 64) or ``exact`` (the lumped FE
            twin, the reference), ``fast`` and others.
    """

    height: float = 0.02
    rim_mass: float = 10.0
    rim_inertia: float = 0.25
    axle_load: float = 2000.0
    mount: RimMount = RimMount.FREE
    belt: Belt = Belt.BEAMSTRING
    m: int = 64
    tread: TreadParams = DEFAULT_TREAD
    sidewall_damping: float = 2000.0
    damping: float = 2e-6
    timestep: float | None = None
    duration: float = 1.5
    velocity_tol: float = 1e-3
    settle_window: float = 0.05
    record_interval: float = 1e-4
    qpos_interval: float | None = None
    gravity: float = 9.81
    formulation: str = "sms"

    def __post_init__(self) -> None:
        """Validates every field; each error names its field."""
        object.__setattr__(self, "formulation", formulations.parse(self.formulation))
        object.__setattr__(self, "belt", Belt.parse(self.belt))
        mount = RimMount.parse(self.mount)
        if mount is RimMount.FIXED:
            raise ValueError("mount must be 'free' or 'rig' for a drop test, got 'fixed'.")
        object.__setattr__(self, "mount", mount)
        elements.validate_m(self.m)
        if not isinstance(self.tread, TreadParams):
            raise TypeError(f"tread must be a TreadParams, got {self.tread!r}.")
        for name in ("height", "axle_load", "sidewall_damping", "damping"):
            object.__setattr__(self, name, _check_non_negative(name, getattr(self, name)))
        for name in (
            "rim_mass",
            "rim_inertia",
            "duration",
            "velocity_tol",
            "settle_window",
            "record_interval",
            "gravity",
        ):
            object.__setattr__(self, name, _check_positive(name, getattr(self, name)))
        for name in ("timestep", "qpos_interval"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, _check_positive(name, getattr(self, name)))
        if self.timestep is not None and self.tread.timeconst < 2 * self.timestep:
            raise ValueError(
                f"tread.timeconst ({self.tread.timeconst:g} s) must be >= 2 timesteps "
                f"(timestep {self.timestep:g} s)."
            )

    def replace(self, **changes: object) -> DropOptions:
        """Returns a copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def to_dict(self) -> dict[str, object]:
        """JSON-ready fields (enums as their names, the tread as a dict)."""
        out = dataclasses.asdict(self)
        out["mount"] = self.mount.value
        out["belt"] = self.belt.value
        out["tread"] = dataclasses.asdict(self.tread)
        return out

    def model_config(self, params: TyreParams) -> TyreModelConfig:
        """The generator settings of this drop: contact on, rim released at ``height``."""
        return _contact_model_config(
            self, params, mount=self.mount, clearance=self.height, formulation=self.formulation
        )


class _ContactRigOptions(Protocol):
    """The fields that :class:`DropOptions` and ``statics.StaticOptions`` share."""

    belt: Belt
    m: int
    rim_mass: float
    rim_inertia: float
    tread: TreadParams
    sidewall_damping: float
    damping: float
    timestep: float | None
    gravity: float


def _contact_model_config(
    options: _ContactRigOptions,
    params: TyreParams,
    *,
    mount: RimMount,
    clearance: float,
    formulation: str = "exact",
) -> TyreModelConfig:
    """Generator settings of a tyre with tread-floor contact (drops, static loading).

    Args:
        options: Belt, rim, tread, damping, timestep and gravity settings.
        params: Tyre parameters (they fix the lowest tread point).
        mount: How the rim is mounted.
        clearance: Height of the lowest tread point above the floor [m] (0: touching).
        formulation: ``exact`` or a formulation of :mod:`tyremjc.formulations`.

    Returns:
        The settings, contact on.
    """
    return TyreModelConfig(
        belt=options.belt,
        m=options.m,
        rim=mount,
        contact=True,
        damping=options.damping,
        sidewall_damping=options.sidewall_damping,
        timestep=options.timestep,
        tread=options.tread,
        rim_params=RimParams(mass=options.rim_mass, inertia=options.rim_inertia),
        height=clearance - lowest_tread_offset(params, options.m, options.tread.radius),
        gravity=options.gravity,
        formulation=formulation,
    )


def lowest_tread_offset(params: TyreParams, m: int, tread_radius: float) -> float:
    """Height of the lowest tread point relative to the rim centre, undeformed [m] (< 0).

    The capsule of node i runs half a chord to each side of the node along the tangent, so
    its lowest point is an end (or the whole capsule, if horizontal). For m divisible by 4
    the bottom node sits at -pi/2 and this is -(R + tread radius).
    """
    theta = 2.0 * np.pi * np.arange(m) / m
    half = 0.5 * elements.chord_length(params, m)
    z_node = params.radius * np.sin(theta)
    z_ends = np.minimum(z_node - half * np.cos(theta), z_node + half * np.cos(theta))
    return float(np.min(np.minimum(z_node, z_ends)) - tread_radius)


def contact_spec(params: TyreParams, config: TyreModelConfig) -> mujoco.MjSpec:
    """The spec of a tyre with the tread-floor contact used by drops and static loading.

    On top of :func:`tyremjc.model.build_spec` (whose tread geoms already have
    ``priority = 1`` and an elliptic friction cone): the energy flag (see the module
    docstring), and MuJoCo's automatic reset on a bad acceleration disabled, so that a
    divergence stays visible (non-finite state) with its true simulation time.

    Args:
        params: Tyre parameters.
        config: Generator settings; ``contact`` must be True.

    Returns:
        The spec (compile it with ``spec.compile()``).
    """
    if not config.contact:
        raise ValueError("config.contact must be True for a contact model.")
    spec = build_spec(params, config)
    spec.option.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_AUTORESET
    return spec


def build_contact_model(params: TyreParams, config: TyreModelConfig) -> mujoco.MjModel:
    """Compiles :func:`contact_spec`."""
    return contact_spec(params, config).compile()


def drop_model(params: TyreParams, options: DropOptions) -> mujoco.MjModel:
    """The model a drop test simulates (e.g. to render its recorded ``qpos``)."""
    return build_contact_model(params, options.model_config(params))


@dataclasses.dataclass(frozen=True)
class ContactState:
    """Tread-floor contact at one instant.

    Attributes:
        total_force: Sum of the contact normal forces [N].
        n_contacts: Number of tread-floor contacts [-].
        penetration: Deepest penetration, max(-dist, 0) [m].
        node_force: Normal contact force on each belt node's tread, shape (m,) [N].
        point_extent: Extent along x of the contact points that carry force [m].
    """

    total_force: float
    n_contacts: int
    penetration: float
    node_force: np.ndarray
    point_extent: float


class _ContactLookup:
    """Geom ids of the floor and the treads, for fast contact filtering."""

    def __init__(self, model: mujoco.MjModel, m: int):
        self.m = m
        self.floor = model.geom(names.FLOOR).id
        self.node_of_geom = np.full(model.ngeom, -1)
        for i in range(m):
            self.node_of_geom[model.geom(names.tread_geom_name(i)).id] = i
        self._node_of_geom = self.node_of_geom.tolist()
        # Elliptic cone: the normal force is a contact's first constraint row.
        self._elliptic = model.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
        self._f6 = np.zeros(6)

    def state(self, model: mujoco.MjModel, data: mujoco.MjData) -> ContactState:
        """The tread-floor contacts in ``data`` (of the state its contacts belong to)."""
        node_force = np.zeros(self.m)
        count = 0
        penetration = 0.0
        x_min, x_max = math.inf, -math.inf
        if data.ncon:
            # A plain loop over the contact fields as lists: a handful of contacts, where
            # numpy's per-call overhead and the per-contact struct wrappers of
            # data.contact[j] each cost more than the loop.
            contact = data.contact
            efc_force = data.efc_force
            floor, node_of_geom = self.floor, self._node_of_geom
            for j, ((g0, g1), address, dim, dist) in enumerate(
                zip(
                    contact.geom.tolist(),
                    contact.efc_address.tolist(),
                    contact.dim.tolist(),
                    contact.dist.tolist(),
                    strict=True,
                )
            ):
                if g0 == floor:
                    node = node_of_geom[g1]
                elif g1 == floor:
                    node = node_of_geom[g0]
                else:
                    continue
                if node < 0:
                    continue
                # mj_contactForce's normal component: no constraint row, no force; the
                # first row (elliptic cone, frictionless); else decode the pyramid.
                if address < 0:
                    normal = 0.0
                elif dim == 1 or self._elliptic:
                    normal = float(efc_force[address])
                else:
                    mujoco.mj_contactForce(model, data, j, self._f6)
                    normal = float(self._f6[0])
                node_force[node] += normal
                count += 1
                penetration = max(penetration, -dist)
                if normal > 0:
                    x = float(contact.pos[j, 0])
                    x_min = min(x_min, x)
                    x_max = max(x_max, x)
        return ContactState(
            total_force=float(node_force.sum()),
            n_contacts=count,
            penetration=penetration,
            node_force=node_force,
            point_extent=x_max - x_min if x_max >= x_min else 0.0,
        )


def contact_state(model: mujoco.MjModel, data: mujoco.MjData, m: int) -> ContactState:
    """Tread-floor contact forces of the current ``mj_forward`` state.

    Args:
        model: A tyre model with contact (:func:`build_contact_model`).
        data: Its data after ``mj_forward`` (or a step).
        m: Number of belt elements [-].

    Returns:
        Total normal force, number of contacts, deepest penetration and per-node forces.
    """
    return _ContactLookup(model, m).state(model, data)


class _GravityEnergy:
    """-sum_b m_b gravity . x_b (MuJoCo's gravitational term of energy[0]) [J].

    The masses and the gravity vector are copied once: reading them from the model on
    every record cost more than the sum.
    """

    def __init__(self, model: mujoco.MjModel):
        self._mass = model.body_mass[1:].copy()
        self._gravity = model.opt.gravity.copy()

    def __call__(self, data: mujoco.MjData) -> float:
        """The gravitational energy of the state ``data.xipos`` belongs to [J]."""
        return float(-(self._mass * (data.xipos[1:] @ self._gravity)).sum())


@dataclasses.dataclass(frozen=True)
class DropResult:
    """A drop test's time series and summary numbers.

    Deflection is the unloaded rolling radius R + tread radius minus the rim-centre height,
    while in contact (contact penetration included).

    Attributes:
        options: What was simulated.
        params: The tyre parameters.
        time: Sample times, shape (n,) [s].
        rim_height: Rim-centre height above the floor, shape (n,) [m].
        rim_velocity: Rim vertical velocity, shape (n,) [m/s].
        ground_force: Sum of tread-floor contact normal forces, shape (n,) [N].
        n_contacts: Number of tread-floor contacts, shape (n,) [-].
        penetration: Deepest tread penetration into the floor, shape (n,) [m].
        kinetic_energy: Kinetic energy, shape (n,) [J] (with the ``sms`` formulation's
            added inertia).
        elastic_energy: Energy of the joint and tendon springs, shape (n,) [J].
        potential_energy: Gravitational potential (z = 0 at the floor) plus the axle load's
            potential axle_load * rim_height, shape (n,) [J].
        peak_force: Largest ground force [N].
        max_deflection: Largest deflection in contact [m] (0 if it never touched).
        static_deflection: Deflection at the end [m]; the static one if ``settled``.
        bounce_count: Times the contact was lost and regained after the first touch [-].
        contact_length: Extent along x of the belt nodes in contact at the end [m].
        contact_point_length: Extent along x of the force-carrying contact points at the
            end [m] (the capsule ends: finer than the node spacing).
        footprint: Normal contact force on each belt node's tread at the end, shape (m,) [N].
        footprint_x: x of each belt node relative to the rim centre at the end, shape (m,)
            [m].
        settled: Whether it came to rest before ``options.duration``.
        settle_time: Start of the final rest window [s] (the end time if not settled).
        sim_time: Simulated time [s].
        wall_time: Wall-clock time of the simulation loop [s].
        steps: Steps taken [-].
        timestep: Timestep [s].
        qpos_time: Times of the qpos frames, shape (k,) [s].
        qpos: qpos frames (for videos), shape (k, nq).
    """

    options: DropOptions
    params: TyreParams
    time: np.ndarray
    rim_height: np.ndarray
    rim_velocity: np.ndarray
    ground_force: np.ndarray
    n_contacts: np.ndarray
    penetration: np.ndarray
    kinetic_energy: np.ndarray
    elastic_energy: np.ndarray
    potential_energy: np.ndarray
    peak_force: float
    max_deflection: float
    static_deflection: float
    bounce_count: int
    contact_length: float
    contact_point_length: float
    footprint: np.ndarray
    footprint_x: np.ndarray
    settled: bool
    settle_time: float
    sim_time: float
    wall_time: float
    steps: int
    timestep: float
    qpos_time: np.ndarray
    qpos: np.ndarray

    @property
    def unloaded_radius(self) -> float:
        """R + tread radius [m]."""
        return self.params.radius + self.options.tread.radius

    @property
    def deflection(self) -> np.ndarray:
        """R + tread radius - rim height, shape (n,) [m] (negative when airborne)."""
        return self.unloaded_radius - self.rim_height

    @property
    def total_energy(self) -> np.ndarray:
        """Kinetic + elastic + potential energy, shape (n,) [J]."""
        return self.kinetic_energy + self.elastic_energy + self.potential_energy

    @property
    def static_load(self) -> float:
        """Rim weight plus axle load, the load on the axle at rest [N]."""
        return self.options.rim_mass * self.options.gravity + self.options.axle_load

    @property
    def real_time_factor(self) -> float:
        """Simulated time per wall-clock time [-]."""
        return self.sim_time / self.wall_time if self.wall_time > 0 else math.inf

    @property
    def steps_per_second(self) -> float:
        """Steps per wall-clock second [1/s]."""
        return self.steps / self.wall_time if self.wall_time > 0 else math.inf

    def summary(self) -> dict[str, object]:
        """JSON-ready summary numbers (SI; the unit is in each key)."""
        return {
            "peak_force_n": self.peak_force,
            "max_deflection_m": self.max_deflection,
            "static_deflection_m": self.static_deflection,
            "contact_length_m": self.contact_length,
            "contact_point_length_m": self.contact_point_length,
            "settled": self.settled,
            "sim_time_s": self.sim_time,
            "wall_time_s": self.wall_time,
            "settle_time_s": self.settle_time,
            "bounce_count": self.bounce_count,
            "static_load_n": self.static_load,
            "static_ground_force_n": float(self.footprint.sum()),
            "max_penetration_m": float(self.penetration.max(initial=0.0)),
            "steps": self.steps,
            "timestep_s": self.timestep,
            "steps_per_second": self.steps_per_second,
            "real_time_factor": self.real_time_factor,
            "belt": self.options.belt.value,
            "m": self.options.m,
            "mount": self.options.mount.value,
            "formulation": self.options.formulation,
        }

    def series(self) -> dict[str, np.ndarray]:
        """The time series by name (the columns of :meth:`save_csv`)."""
        return {name: np.asarray(getattr(self, name)) for name in _SERIES}

    def save_npz(self, path: str | os.PathLike[str]) -> None:
        """Writes the time series, footprint, qpos frames and summary to an ``.npz`` file."""
        np.savez_compressed(
            path,
            **self.series(),
            deflection=self.deflection,
            footprint=self.footprint,
            footprint_x=self.footprint_x,
            qpos_time=self.qpos_time,
            qpos=self.qpos,
            summary=json.dumps(self.summary()),
            options=json.dumps(self.options.to_dict()),
            params=json.dumps(self.params.to_dict()),
        )

    def save_csv(self, path: str | os.PathLike[str]) -> None:
        """Writes the time series as CSV, one row per sample, units in the header."""
        units = {
            "time": "s",
            "rim_height": "m",
            "rim_velocity": "m/s",
            "ground_force": "N",
            "n_contacts": "-",
            "penetration": "m",
            "kinetic_energy": "J",
            "elastic_energy": "J",
            "potential_energy": "J",
        }
        cols = self.series()
        with open(path, "w", newline="", encoding="utf-8") as f:
            writer = csv.writer(f)
            writer.writerow([f"{name}_{units[name]}".replace("/", "_per_") for name in cols])
            for row in zip(*cols.values(), strict=True):
                writer.writerow([repr(float(v)) for v in row])


def _rim_vertical_dof(model: mujoco.MjModel, mount: RimMount) -> int:
    """The DOF of the rim's vertical translation (whose velocity the drop records)."""
    if mount is RimMount.FREE:
        return int(model.jnt_dofadr[model.joint(names.RIM_FREE_JOINT).id]) + 2
    return int(model.jnt_dofadr[model.joint(names.RIM_VERTICAL_JOINT).id])


def _translational_dofs(model: mujoco.MjModel, m: int, mount: RimMount) -> np.ndarray:
    """Rim linear DOFs and the belt nodes' slides (the speeds of the rest test)."""
    slides = [
        model.jnt_dofadr[model.joint(names.node_joint_name(i, kind)).id]
        for i in range(m)
        for kind in ("radial", "tangential")
    ]
    if mount is RimMount.FREE:
        start = model.jnt_dofadr[model.joint(names.RIM_FREE_JOINT).id]
        rim = [start, start + 1, start + 2]
    else:
        rim = [model.jnt_dofadr[model.joint(names.RIM_VERTICAL_JOINT).id]]
    return np.array(rim + slides)


class _RestDetector:
    """Stop condition: at rest (speeds below tol) and in contact for a whole window."""

    def __init__(self, dofs: np.ndarray, lookup: _ContactLookup, tol: float, window: float):
        self.dofs = dofs
        self.lookup = lookup
        self.tol = tol
        self.window = window
        self.since: float | None = None

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> bool:
        # Called after a step: qvel is the new state's, ncon the state's before the step
        # (no mj_forward in between); at rest in contact both hold for the whole window.
        still = float(np.max(np.abs(data.qvel[self.dofs]))) < self.tol and data.ncon > 0
        if not still:
            self.since = None
            return False
        if self.since is None:
            self.since = float(data.time)
        return data.time - self.since >= self.window


def _bounces(in_contact: np.ndarray) -> int:
    """Contact lost and regained after the first touch [-]."""
    rises = np.flatnonzero(np.diff(in_contact.astype(int)) == 1)
    touched_at_start = bool(in_contact[0]) if in_contact.size else False
    return int(max(len(rises) - (0 if touched_at_start else 1), 0))


def drop_test(
    params: TyreParams | None = None,
    options: DropOptions | None = None,
    *,
    progress: bool | str = False,
) -> DropResult:
    """Drops the tyre and simulates until rest or ``options.duration``.

    Args:
        params: Tyre parameters (Table 1 if None).
        options: What to simulate (the default drop if None).
        progress: Show a progress bar (tqdm on stderr); a string is its label.

    Returns:
        The time series and summary numbers.

    Raises:
        SimulationDivergedError: If the simulation goes unstable; the message names the
            time and the options to change.
        ValueError: For invalid options.
    """
    params = params or TyreParams()
    options = options or DropOptions()
    model = drop_model(params, options)
    data = mujoco.MjData(model)
    m = options.m
    rim = model.body(names.RIM).id
    data.xfrc_applied[rim, 2] = -options.axle_load
    mujoco.mj_forward(model, data)

    lookup = _ContactLookup(model, m)
    dofs = _translational_dofs(model, m, options.mount)
    rest = _RestDetector(dofs, lookup, options.velocity_tol, options.settle_window)
    dt = float(model.opt.timestep)
    record_every = max(1, round(options.record_interval / dt))
    qpos_every = (
        None if options.qpos_interval is None else max(1, round(options.qpos_interval / dt))
    )
    qpos_frames: list[np.ndarray] = []
    qpos_times: list[float] = []
    counter = {"steps": 0}

    gravity_energy = _GravityEnergy(model)
    rim_velocity = np.zeros(6)
    # The sms rows' added inertia (formulations.sms_inertia) has kinetic energy too.
    sms_tendons, sms_inertia = formulations.sms_inertia(model)

    def record(model: mujoco.MjModel, data: mujoco.MjData) -> dict[str, float]:
        # Lagged (stepping.run): mj_step leaves the derived quantities (xpos, cvel,
        # contacts, efc_force, energy) at the state before the step, and run records them
        # under that time; qpos, qvel and time have advanced and are not read. The rim
        # velocity comes from cvel: its linear part at the body origin is the pre-step
        # qvel of the rim's vertical DOF (free joint and rig slide alike).
        state = lookup.state(model, data)
        gravity = gravity_energy(data)
        z_rim = float(data.xpos[rim, 2])
        mujoco.mj_objectVelocity(model, data, mujoco.mjtObj.mjOBJ_XBODY, rim, rim_velocity, 0)
        return {
            "rim_height": z_rim,
            "rim_velocity": float(rim_velocity[5]),
            "ground_force": state.total_force,
            "n_contacts": state.n_contacts,
            "penetration": state.penetration,
            "kinetic_energy": float(data.energy[1])
            + 0.5 * float(np.dot(sms_inertia, data.ten_velocity[sms_tendons] ** 2)),
            "elastic_energy": float(data.energy[0]) - gravity,
            "potential_energy": gravity + options.axle_load * z_rim,
        }

    def force(model: mujoco.MjModel, data: mujoco.MjData) -> None:
        # Only counts steps for the qpos frames; the axle load is constant in xfrc_applied.
        if qpos_every is not None and counter["steps"] % qpos_every == 0:
            qpos_frames.append(data.qpos.copy())
            qpos_times.append(float(data.time))
        counter["steps"] += 1

    label = progress if isinstance(progress, str) else "drop test"
    start = time.perf_counter()
    try:
        run = stepping.run(
            model,
            data,
            options.duration,
            force=force if qpos_every is not None else None,
            record=record,
            record_every=record_every,
            stop=rest,
            # Divergence and rest checks about every simulated millisecond.
            check_every=max(1, min(200, round(1e-3 / dt))),
            progress=label if progress else False,
            what="drop test",
            lagged=True,
        )
    except SimulationDivergedError as e:
        raise SimulationDivergedError(
            f"{e} In DropOptions: timestep (now {dt:.3g} s; None picks the formulation's "
            f"automatic one), formulation (now {options.formulation!r}; 'exact' is the "
            f"reference), damping (beta = {options.damping:g} s, explicit: it lowers the "
            f"stable timestep), sidewall_damping ({options.sidewall_damping:g} N s/m^2), "
            f"tread.timeconst ({options.tread.timeconst:g} s, >= 2 timesteps)."
        ) from e
    wall = time.perf_counter() - start

    mujoco.mj_forward(model, data)
    final = lookup.state(model, data)
    rec = run.records
    t = run.time
    ground = rec["ground_force"]
    in_contact = rec["n_contacts"] > 0
    deflection = params.radius + options.tread.radius - rec["rim_height"]
    max_deflection = float(deflection[in_contact].max()) if np.any(in_contact) else 0.0
    node_x = np.array([data.xpos[model.body(names.node_body_name(i)).id, 0] for i in range(m)])
    node_x = node_x - data.xpos[rim, 0]
    touching = final.node_force > 0
    contact_length = float(np.ptp(node_x[touching])) if np.any(touching) else 0.0
    end_time = float(data.time)
    if qpos_every is not None:
        qpos_frames.append(data.qpos.copy())
        qpos_times.append(end_time)
    return DropResult(
        options=options,
        params=params,
        time=t,
        rim_height=rec["rim_height"],
        rim_velocity=rec["rim_velocity"],
        ground_force=ground,
        n_contacts=rec["n_contacts"].astype(int),
        penetration=rec["penetration"],
        kinetic_energy=rec["kinetic_energy"],
        elastic_energy=rec["elastic_energy"],
        potential_energy=rec["potential_energy"],
        peak_force=float(ground.max()),
        max_deflection=max_deflection,
        static_deflection=float(params.radius + options.tread.radius - data.xpos[rim, 2]),
        bounce_count=_bounces(in_contact),
        contact_length=contact_length,
        contact_point_length=final.point_extent,
        footprint=final.node_force,
        footprint_x=node_x,
        settled=bool(run.stopped),
        settle_time=float(rest.since) if run.stopped and rest.since is not None else end_time,
        sim_time=end_time,
        wall_time=wall,
        steps=run.steps,
        timestep=dt,
        qpos_time=np.array(qpos_times),
        qpos=np.array(qpos_frames).reshape(len(qpos_frames), model.nq),
    )
