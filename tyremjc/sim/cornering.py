r"""The cornering rig: slip angle and camber held on the rolling rig, ISO 8855 forces and moments.

The rolling rig (:mod:`tyremjc.sim.rolling`) carries the axle along x at a speed, loads it and
holds, drives or frees its spin. Cornering adds the wheel carrier's yaw against its velocity
(the slip angle alpha) and its inclination (the camber gamma), through the two-direction
brush tread (:mod:`tyremjc.sim.tread3d`) on the 3-D belt (``dims = 3``). The carrier is held
in yaw, roll and laterally (the rim has no such freedoms), so the model is the wheel's:

* **Slip angle.** In ISO 8855 wheel axes the wheel centre moves over the road at
  V (cos alpha, sin alpha). The rig carries the axle along the wheel's heading x at
  V_x = V cos alpha (the road slide's servo) and moves the road under the wheel at
  -V sin alpha along Y (a Galilean change of frame: the road is a flat plane, so only the
  relative velocity matters, and the road's power on the tyre, f_y u, is booked as the
  work the carrier's lateral constraint does in the road's frame). The side slip is ramped
  in with the slip ratio (the rig's second ramp), or stepped (``step_time``: step steer).
* **Camber.** The road is inclined by gamma about x (:mod:`tyremjc.sim.tread3d`); the
  load acts along the wheel plane's vertical, load cos(gamma) (so that the road's normal
  force is about the load; the measured Fz is reported).
* **Spin**: free, torque, or held at a slip ratio kappa = (Omega R_e - V_x) / V_x, as on the
  rolling rig.
* **Outputs**, the road's force and moment on the tyre in ISO 8855 wheel axes (x forward,
  y left, z up): Fx, Fy, Fz; Mx, My, Mz about the contact centre C (the point of the road
  in the wheel plane below the wheel centre) and about the wheel centre (``*_centre``);
  the pneumatic trail t = -Mz / Fy (positive: Fy acts behind C). In ISO a positive alpha
  gives a negative Fy and a positive (aligning) Mz. SAE J670 = s x ISO with s = -1 for
  Fy, Fz, My, Mz and alpha, +1 for Fx, Mx, gamma (:func:`tyremjc.theory.brush.sae_from_iso`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

import mujoco
import numpy as np

from tyremjc import _naming as names
from tyremjc.params import TyreParams
from tyremjc.sim import tread3d_kernel as kernel
from tyremjc.sim.roll_options import plate_tyre
from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.rolling import RollResult
from tyremjc.sim.rolling import roll
from tyremjc.sim.tread3d import BrushTread3D

__all__ = [
    "CONVENTION",
    "CorneringOptions",
    "CorneringResult",
    "corner",
    "plate_lateral_stiffness",
    "plate_yaw_stiffness",
]

#: The sign convention every cornering output carries.
CONVENTION = (
    "ISO 8855 wheel axes at the contact centre: x forward, y left, z up; forces and moments "
    "of the road on the tyre; slip angle alpha from the heading to the velocity about z "
    "(positive alpha: negative Fy, positive aligning Mz); camber gamma about x (positive: "
    "top to -y); SAE J670: Fy, Fz, My, Mz and alpha change sign."
)


@dataclasses.dataclass(frozen=True, kw_only=True)
class CorneringOptions:
    """A cornering run: the rolling rig's options plus the slip angle and camber.

    Attributes:
        roll: The rolling rig's options; its ``speed`` is the wheel centre's speed over the
            road V [m/s] and its ``load`` the road's normal force [N]; the tyre is made 3-D.
        slip_angle: Slip angle alpha [rad], |alpha| < 1.2 (ISO 8855).
        camber: Inclination gamma [rad], |gamma| < 0.5.
        step_time: Step steer: alpha is 0 until this time, then alpha [s]; None: alpha is
            ramped in with the rig's second ramp.
    """

    roll: RollOptions = dataclasses.field(default_factory=RollOptions)
    slip_angle: float = 0.0
    camber: float = 0.0
    step_time: float | None = None

    def __post_init__(self) -> None:
        """Validates the fields (each error names its field and range)."""
        for name, bound in (("slip_angle", 1.2), ("camber", 0.5)):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int | float):
                raise TypeError(f"{name} must be a real number [rad], got {value!r}.")
            if not (math.isfinite(value) and abs(value) < bound):
                raise ValueError(f"{name} must be in (-{bound:g}, {bound:g}) rad, got {value!r}.")
        if self.step_time is not None and not (
            2 * self.roll.ramp <= self.step_time < self.roll.duration
        ):
            raise ValueError(
                f"step_time must be in [2 ramp, duration) = [{2 * self.roll.ramp:g}, "
                f"{self.roll.duration:g}) s, got {self.step_time!r}."
            )
        if self.roll.tyre.dims != 3:
            object.__setattr__(self, "roll", self.roll.with_tyre(dims=3))

    def rig_options(self) -> RollOptions:
        """The rolling rig's options: V cos(alpha) along x, the load along the wheel plane."""
        o = self.roll
        return o.replace(
            speed=o.speed * math.cos(self.slip_angle), load=o.load * math.cos(self.camber)
        )

    def lateral_speed(self, t: float) -> float:
        """The road's speed along ISO Y seen from the wheel at time t, -V sin(alpha) [m/s]."""
        o = self.roll
        full = -o.speed * math.sin(self.slip_angle)
        if self.step_time is not None:
            return full if t >= self.step_time else 0.0
        if o.ramp <= 0 or t >= 2 * o.ramp:
            return full
        second = min(1.0, max(0.0, t / o.ramp - 1.0))
        return full * 0.5 * (1.0 - math.cos(math.pi * second))


class _Recorder:
    """The rig hook that records the two-direction tread's resultant at the rig's rows."""

    def __init__(self) -> None:
        self.tread: BrushTread3D | None = None
        self.rows: list[tuple[float, ...]] = []

    def edit_spec(self, spec: mujoco.MjSpec) -> None:
        """Adds nothing."""

    def start(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Looks up the rim's road and vertical slides."""
        self.x_q = int(model.joint(names.RIM_ROAD_JOINT).qposadr[0])
        self.z_q = int(model.joint(names.RIM_VERTICAL_JOINT).qposadr[0])

    def apply(
        self, model: mujoco.MjModel, data: mujoco.MjData, qfrc: np.ndarray, record: bool
    ) -> None:
        """Records a row (the tread's forces are already in ``qfrc``)."""
        if record:  # the kernel's sums and the rim centre; the ISO values at the end
            self.rows.append((*self.tread.last.tolist(), data.qpos[self.x_q], data.qpos[self.z_q]))

    def table(self, n: int) -> dict[str, np.ndarray]:
        """The recorded ISO series (the first n rows), from the kernel's sums."""
        raw = np.array(self.rows, dtype=float).reshape(-1, kernel.RESULT_SIZE + 2)[:n].T
        return self.tread.resultant_series(raw[: kernel.RESULT_SIZE], raw[-2], raw[-1])


@dataclasses.dataclass(frozen=True)
class CorneringResult:
    """A cornering run: the rig's result and the ISO series of the tread's resultant.

    Attributes:
        options: What was simulated.
        rolling: The rolling rig's result (its ``fx``, ``fz`` are ISO X and Z).
        series: Recorded columns by name (``fx``, ``fy``, ``fz`` [N], ``mx``, ``my``, ``mz``
            about the contact centre, ``*_centre`` about the wheel centre [N m],
            ``contact_x``, ``contact_y`` [m], ``road_power`` [W]), at ``rolling.time``.
        tread: The tread at the end of the run (its state: the patch's last step).
    """

    options: CorneringOptions
    rolling: RollResult
    series: dict[str, np.ndarray]
    tread: BrushTread3D | None = dataclasses.field(default=None, compare=False, repr=False)

    def mean(self, name: str) -> float:
        """Mean of a series over the steady window."""
        return float(np.mean(self.series[name][self.rolling.window]))

    def trail(self, *, about_patch: bool = False) -> float | None:
        """Pneumatic trail -Mz / Fy over the window [m] (None where Fy vanishes).

        About the contact centre C (ISO), or about the patch's centre (the middle of its
        leading and trailing edges: the brush model's origin; the patch lies ahead of C by
        about the rolling resistance's arm).
        """
        fy, mz = self.mean("fy"), self.mean("mz")
        if abs(fy) <= 1e-6 * self.options.roll.load:
            return None
        return -mz / fy + (self.mean("patch_x") if about_patch else 0.0)

    @property
    def power_balance(self) -> float:
        """(Road servo power + the road's lateral power) / dissipation over the window [-].

        Free or held spin: the spin servo's power is not recorded; for the free spin this
        is the whole input.
        """
        r = self.rolling
        w = r.window
        speed_x = self.options.rig_options().speed
        supplied = float(np.mean(r.axle_fx[w])) * speed_x + self.mean("road_power")
        return supplied / r.mean("dissipation")

    def summary(self) -> dict[str, object]:
        """JSON-ready steady values (the rolling rig's, plus the cornering keys)."""
        out = self.rolling.summary()
        o = self.options
        fy, mz = self.mean("fy"), self.mean("mz")
        out.update(
            speed_kmh=o.roll.speed * 3.6,
            load_n=o.roll.load,
            slip_angle_deg=math.degrees(o.slip_angle),
            camber_deg=math.degrees(o.camber),
            fx_n=self.mean("fx"),
            fy_n=fy,
            fz_n=self.mean("fz"),
            mx_nm=self.mean("mx"),
            my_nm=self.mean("my"),
            mz_nm=mz,
            mx_centre_nm=self.mean("mx_centre"),
            my_centre_nm=self.mean("my_centre"),
            mz_centre_nm=self.mean("mz_centre"),
            contact_centre_x_m=self.mean("contact_x"),
            contact_centre_y_m=self.mean("contact_y"),
            patch_centre_x_m=self.mean("patch_x"),
            pneumatic_trail_m=self.trail(),
            patch_trail_m=self.trail(about_patch=True),
            power_balance=self.power_balance if o.roll.spin == "free" else None,
            dims=3,
            convention=CONVENTION,
        )
        return out


def corner(
    params: TyreParams | None = None,
    options: CorneringOptions | None = None,
    *,
    yaw_rate: Callable[[float], float] | None = None,
) -> CorneringResult:
    """Rolls the tyre at a slip angle and camber on the rig (flat road).

    Args:
        params: Tyre parameters (Table 1 if None).
        options: The run (free rolling at 60 km/h, 3 kN, alpha = gamma = 0 if None).
        yaw_rate: The road's turn rate about ISO Z against time [rad/s] (the yaw plate
            test), about the contact centre where it first is nonzero; None: no turn.

    Returns:
        The rig's result and the ISO series.
    """
    params = params or TyreParams()
    options = options or CorneringOptions()
    recorder = _Recorder()

    def factory(model, p, m, dofs_per_node, tread, scene) -> BrushTread3D:
        recorder.tread = BrushTread3D(
            model, p, m, dofs_per_node, tread, scene, camber=options.camber,
            lateral_speed=options.lateral_speed, yaw_rate=yaw_rate or 0.0,
        )  # fmt: skip
        return recorder.tread

    result = roll(params, options.rig_options(), hook=recorder, tread_factory=factory)
    series = recorder.table(result.time.size)
    return CorneringResult(options=options, rolling=result, series=series, tread=recorder.tread)


def _plate_run(
    params: TyreParams | None,
    options: RollOptions | None,
    travel: float,
    rate: float,
    *,
    turn: bool,
) -> tuple[CorneringResult, np.ndarray, np.ndarray]:
    """The standing tyre on the plate, then the plate moved (or turned) at ``rate``.

    The carcass's dampers are the rolling rig's (:func:`tyremjc.sim.roll_options.plate_tyre`,
    viscous), whatever the tyre carries: a quasi-static test, at rest after ``settle``.

    Returns:
        The run, the late half's mask over the recorded time, and the plate's travel
        (angle) at those rows [m, rad].
    """
    base = options or RollOptions()
    settle = 0.25
    push = travel / rate
    rig = base.replace(
        speed=1e-3, spin="free", duration=settle + push, window=0.5 * push,
        record_interval=min(base.record_interval, push / 40), loss="viscous",
        tyre=plate_tyre(base.tyre.replace(dims=3)),
    )  # fmt: skip
    corner_options = CorneringOptions(roll=rig, step_time=settle)

    def moving(t: float) -> float:
        return rate if t >= settle else 0.0

    def still(t: float) -> float:
        return 0.0

    object.__setattr__(corner_options, "lateral_speed", still if turn else moving)
    result = corner(params, corner_options, yaw_rate=moving if turn else None)
    t = result.rolling.time
    late = t >= settle + 0.5 * push
    return result, late, rate * (t[late] - settle)


def plate_lateral_stiffness(
    params: TyreParams | None = None,
    options: RollOptions | None = None,
    *,
    displacement: float = 2e-4,
    plate_speed: float = 1e-3,
) -> dict[str, float]:
    """The lateral stiffness at the contact, C_Fy: the tyre pressed on a plate moved sideways.

    The wheel stands (the axle carried at 1 mm/s, the spin free) under the load; after the
    rig's ramps and a settling time the plate (the road) moves along Y at ``plate_speed``
    until it has moved ``displacement``, slowly against the lateral modes (41 Hz), and
    C_Fy = -dFy / dy is the slope of a least-squares line through the second half of the
    push (the patch adhering; the tread's bristles are in series with the carcass).

    Args:
        params: Tyre parameters.
        options: Rig options (the load, tyre, m); speed and durations are set here.
        displacement: Plate travel [m], in (0, 5e-3].
        plate_speed: Plate speed [m/s], in (0, 0.05].

    Returns:
        ``lateral_stiffness_n_per_m``, ``fz_n`` (mean over the fitted half), ``fz_rms_n``
        (F_z's RMS deviation there: near 0 when the tyre is at rest), ``displacement_m``,
        ``fy_end_n``.
    """
    if not 0 < displacement <= 5e-3:
        raise ValueError(f"displacement must be in (0, 5e-3] m, got {displacement!r}.")
    if not 0 < plate_speed <= 0.05:
        raise ValueError(f"plate_speed must be in (0, 0.05] m/s, got {plate_speed!r}.")
    result, late, y = _plate_run(params, options, displacement, plate_speed, turn=False)
    fy = result.series["fy"][late]
    slope = float(np.polyfit(y, fy, 1)[0])
    return {
        "lateral_stiffness_n_per_m": slope,
        "fz_n": float(np.mean(result.series["fz"][late])),
        "fz_rms_n": float(np.std(result.series["fz"][late])),
        "displacement_m": displacement,
        "fy_end_n": float(fy[-1]),
    }


def plate_yaw_stiffness(
    params: TyreParams | None = None,
    options: RollOptions | None = None,
    *,
    angle: float = 2.5e-4,
    turn_rate: float = 1.25e-3,
) -> dict[str, float]:
    """The yaw stiffness at the contact, C_Mz: the tyre pressed on a plate turned about z.

    The rig of :func:`plate_lateral_stiffness` (the wheel standing under the load, the spin
    free); after the settling time the plate (the road) turns about the vertical axis
    through the contact centre C at ``turn_rate`` until it has turned by ``angle``
    (the road's velocity field omega (-y, x - x_c): :mod:`tyremjc.sim.tread3d`), slowly
    against the lateral and twist modes, and small: the bristles at the patch's ends, where
    the pressure falls to zero, reach the friction limit first (at 1500 N the slope at
    2 mrad is 6.6 % below the small-angle one; with mu = 10 it is not); C_Mz = dMz / dpsi
    is the slope of a least-squares line of the plate's aligning moment on the tyre about
    C (ISO 8855) against the plate's angle through the second half of the turn. The
    bristles (along the patch, and across its width by the rows) are in series with the
    carcass's yaw.

    Args:
        params: Tyre parameters.
        options: Rig options (the load, tyre, m); speed and durations are set here.
        angle: The plate's turn [rad], in (0, 0.02].
        turn_rate: Its rate [rad/s], in (0, 0.2].

    Returns:
        ``yaw_stiffness_nm_per_rad``, ``fz_n``, ``angle_rad``, ``mz_end_nm``, ``fy_end_n``,
        ``contact_length_m`` (the touching rows' x extent at the end),
        ``bristle_length_m`` (the touching samples per row times the belt length each
        stands for, l / s: the bristles' length along x) and ``patch_x_m`` (the patch's
        centre from C at the end).
    """
    if not 0 < angle <= 0.02:
        raise ValueError(f"angle must be in (0, 0.02] rad, got {angle!r}.")
    if not 0 < turn_rate <= 0.2:
        raise ValueError(f"turn_rate must be in (0, 0.2] rad/s, got {turn_rate!r}.")
    result, late, psi = _plate_run(params, options, angle, turn_rate, turn=True)
    mz = result.series["mz"][late]
    tread = result.tread
    rows = tread.eta.size
    sample = 2.0 * (params or TyreParams()).radius * math.sin(math.pi / tread.m)
    sample /= tread.tread.brush_samples  # the belt length a sample stands for
    return {
        "yaw_stiffness_nm_per_rad": float(np.polyfit(psi, mz, 1)[0]),
        "fz_n": float(np.mean(result.series["fz"][late])),
        "angle_rad": angle,
        "mz_end_nm": float(mz[-1]),
        "fy_end_n": float(result.series["fy"][late][-1]),
        "contact_length_m": tread.contact_length,
        "bristle_length_m": float(tread.state.in_contact.sum() * sample / rows),
        "patch_x_m": float(result.series["patch_x"][-1]),
    }
