"""What the rolling rig simulates (:class:`RollOptions`) and its hook (:class:`RigHook`).

The rig itself is :func:`tyremjc.sim.rolling.roll`, which re-exports these names.
"""

from __future__ import annotations

import dataclasses
from typing import Protocol

import mujoco
import numpy as np

from tyremjc._checks import check_non_negative
from tyremjc._checks import check_positive
from tyremjc._checks import check_real
from tyremjc.model.config import RimMount
from tyremjc.model.config import TyreModelConfig
from tyremjc.sim import rubber

__all__ = ["MIN_M", "ROLL_TYRE", "RigHook", "RollOptions", "plate_tyre"]

#: The tyre of the rolling rig: beam+string m = 64 on a 10 kg rim, beta = 2e-6 s, sidewall
#: damping 2000 N s/m^2 (the drop's), the ``sms`` formulation, a flat road.
ROLL_TYRE = TyreModelConfig(
    rim=RimMount.ROLL,
    damping=rubber.BELT_DAMPING,
    sidewall_damping=rubber.SIDEWALL_DAMPING,
    formulation="sms",
)


def plate_tyre(tyre: TyreModelConfig) -> TyreModelConfig:
    """``tyre`` with the rolling rig's carcass dampers, for the quasi-static plate tests.

    A plate test reads a static stiffness; the carcass's dampers only decide how soon the
    loaded tyre is at rest. A tyre file's fitted low dampers (``calibrate --rig``,
    docs/calibration.md) leave the loaded vertical mode ringing for about a second, past
    the plate tests' settling time: on the shipped 205/60R15 at 4 kN the lateral plate
    read F_z 3958 +- 511 N (mean +- RMS) during its push and C_Fy 191.4 kN/m, against
    3999 +- 6 N and 195.8 kN/m with these dampers (194.3 kN/m at 4001 +- 46 N with the
    file's after a 1.2 s settle).

    Args:
        tyre: The tyre model.

    Returns:
        The same tyre with ``ROLL_TYRE``'s ``damping`` and ``sidewall_damping``.
    """
    return tyre.replace(damping=ROLL_TYRE.damping, sidewall_damping=ROLL_TYRE.sidewall_damping)


_SPIN_MODES = ("free", "torque", "slip")
#: Coarsest belt the rolling rig accepts [-] (docs/rolling.md: ripple 0.34 % at 64).
MIN_M = 64
_AXLES = ("free", "fixed")


@dataclasses.dataclass(frozen=True, kw_only=True)
class RollOptions:
    """What the rolling rig simulates (SI units).

    Attributes:
        tyre: The tyre (belt, m, damping, tread with its brush, rim, formulation) and the
            road (its scene: a floor, or a drum; cleats and road profiles on the floor).
            The rim mount is set to ``roll``. Default :data:`ROLL_TYRE`.
        speed: Forward speed V of the axle [m/s], > 0.
        load: Vertical load F the road carries [N], > 0 (``axle='free'``); with
            ``axle='fixed'`` the axle is held at the height that carries it at rest,
            ``axle_height`` if given.
        axle: ``free`` (the load on a free vertical slide) or ``fixed`` (held height).
        axle_height: Held axle height above the road [m] (``fixed``); None: found from
            ``load`` by a short free-axle settle.
        spin: ``free``, ``torque`` (``drive_torque`` on the wheel) or ``slip`` (the spin
            held at the slip ratio ``slip_ratio``).
        drive_torque: Driving torque on the wheel [N m] (positive drives forward).
        slip_ratio: Slip ratio kappa (SAE, driving positive) [-], in (-1, 1].
        effective_radius: R_e for the slip ratio [m]; None: R + tread depth minus a third of
            the static deflection estimate (then measure it with a free roll and pass it).
        duration: Simulated time [s], > ramp + window.
        ramp: Time over which the load is ramped in [s].
        window: Final averaging window of the steady values [s].
        record_interval: Time between recorded samples [s].
        steady_tol: Relative agreement of the window's halves for ``steady`` [-].
        qpos_interval: Time between recorded qpos frames (videos) [s]; None records none.
        loss: The dampers' law (:mod:`tyremjc.sim.rubber`): ``viscous`` (the tyre's
            coefficients at every speed) or ``hysteretic`` (they hold at
            ``loss_reference_speed`` and scale as its ratio to the speed: a constant loss
            factor in steady rolling; transients misrepresented).
        loss_reference_speed: Speed at which the hysteretic coefficients are the tyre's
            [m/s], > 0.
        loss_min_speed: Speed below which the hysteretic coefficients stop growing
            [m/s], > 0.
    """

    tyre: TyreModelConfig = ROLL_TYRE
    speed: float = 60.0 / 3.6
    load: float = 3000.0
    axle: str = "free"
    axle_height: float | None = None
    spin: str = "free"
    drive_torque: float = 0.0
    slip_ratio: float = 0.0
    effective_radius: float | None = None
    duration: float = 0.6
    ramp: float = 0.05
    window: float = 0.2
    record_interval: float = 2e-4
    steady_tol: float = 0.02
    qpos_interval: float | None = None
    loss: str = "viscous"
    loss_reference_speed: float = rubber.REFERENCE_SPEED
    loss_min_speed: float = rubber.MIN_SPEED

    def __post_init__(self) -> None:
        """Validates every field; each error names its field and range."""
        if not isinstance(self.tyre, TyreModelConfig):
            raise TypeError(f"tyre must be a TyreModelConfig, got {self.tyre!r}.")
        object.__setattr__(self, "tyre", self.tyre.replace(rim=RimMount.ROLL, contact=False))
        if self.tyre.m < MIN_M:
            raise ValueError(
                f"m must be >= {MIN_M} for rolling, got {self.tyre.m}: the brush tread needs "
                "the contact patch (about 80 mm at 3 kN) to span several elements; at m = 48 "
                "the ground force ripples by 19 % and coarser belts bounce off the road."
            )
        for name in ("speed", "load", "duration", "window", "record_interval", "steady_tol"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        for name in ("loss_reference_speed", "loss_min_speed"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        if self.loss not in rubber.LOSS_LAWS:
            raise ValueError(f"loss must be one of {list(rubber.LOSS_LAWS)}, got {self.loss!r}.")
        object.__setattr__(self, "ramp", check_non_negative("ramp", self.ramp))
        object.__setattr__(self, "drive_torque", check_real("drive_torque", self.drive_torque))
        kappa = check_real("slip_ratio", self.slip_ratio)
        if not -1.0 < kappa <= 1.0:
            raise ValueError(f"slip_ratio must be in (-1, 1], got {kappa!r}.")
        object.__setattr__(self, "slip_ratio", kappa)
        if self.spin not in _SPIN_MODES:
            raise ValueError(f"spin must be one of {list(_SPIN_MODES)}, got {self.spin!r}.")
        if self.axle not in _AXLES:
            raise ValueError(f"axle must be one of {list(_AXLES)}, got {self.axle!r}.")
        for name in ("axle_height", "effective_radius", "qpos_interval"):
            if getattr(self, name) is not None:
                object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        if self.duration <= 2 * self.ramp + self.window:
            raise ValueError(
                f"duration ({self.duration:g} s) must exceed 2 ramp + window "
                f"({2 * self.ramp + self.window:g} s)."
            )
        if self.qpos_interval is not None and self.qpos_interval > self.duration:
            raise ValueError(
                f"qpos_interval ({self.qpos_interval:g} s) must not exceed duration "
                f"({self.duration:g} s): the video would hold the first frame only."
            )
        if self.record_interval > self.window / 10:
            raise ValueError(
                f"record_interval ({self.record_interval:g} s) must be at most a tenth of the "
                f"window ({self.window:g} s)."
            )

    @property
    def damping_scale(self) -> float:
        """The factor of the loss law on every damper's coefficient at this speed [-]."""
        return rubber.damping_scale(
            self.loss, self.speed, self.loss_reference_speed, self.loss_min_speed
        )

    @property
    def rig_tyre(self) -> TyreModelConfig:
        """The tyre as simulated: ``tyre`` with its dampers scaled by the loss law."""
        return rubber.scaled_tyre(self.tyre, self.damping_scale)

    def replace(self, **changes: object) -> RollOptions:
        """Returns a copy with some fields changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def with_tyre(self, **changes: object) -> RollOptions:
        """Returns a copy whose tyre has some fields changed, e.g. ``with_tyre(m=128)``."""
        return dataclasses.replace(self, tyre=self.tyre.replace(**changes))


class RigHook(Protocol):
    """Extra bodies and forces on the rig (the quarter car's sprung mass, sim/quarter_car.py).

    ``edit_spec`` adds to the spec before it compiles, ``start`` sets its initial state after
    the rig's, and ``apply`` adds its generalised forces to the rig's (the tread's and the
    load's, ``qfrc`` (nv,) [N, N m], in place) before every step; ``record`` is True at the
    steps the rig records.
    """

    def edit_spec(self, spec: mujoco.MjSpec) -> None:
        """Adds bodies, joints, tendons or geoms to the rig's spec."""

    def start(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Sets the initial state of what ``edit_spec`` added."""

    def apply(
        self, model: mujoco.MjModel, data: mujoco.MjData, qfrc: np.ndarray, record: bool
    ) -> None:
        """Adds generalised forces to ``qfrc`` (and records its own series)."""
