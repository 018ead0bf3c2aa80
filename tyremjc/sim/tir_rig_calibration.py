"""The rig targets of a ``.tir`` calibration (``tyremjc calibrate --rig``).

:func:`calibrate_rig` takes the quick calibration (:func:`tyremjc.sim.tir_calibration.
calibrate_from_tir`) and fits, on the rigs of ``tyremjc compare`` (:mod:`tyremjc.sim.
tir_compare`: FNOMIN, LONGVL, the 3-D belt, the tyre file's tread, pretension, sidewall
and rubber):

* the longitudinal slip stiffness Kxk at FNOMIN (the file's: the Magic Formula's 4.E15,
  :func:`tyremjc.theory.magic_formula.steady_state`) by the tread's
  ``brush_tangential_stiffness``; ``brush_lateral_stiffness`` stays None (the lateral
  bristles follow: isotropic). The model's Kxk is the cornering rig's at alpha = 0,
  kappa = -+:data:`~tyremjc.sim.tir_compare.SLIP_STEP` (``combined_slip``, a free roll
  first), as ``compare`` measures it. The response is monotone and sub-linear (the
  carcass is in series with the bristles), so the root is found on log(stiffness) against
  log(Kxk / file): a first step as if Kxk were proportional to the stiffness (the brush on
  a rigid carcass), then secants, kept inside the bracket once there is one, until the
  residual is below ``tolerance``;
* LATERAL_STIFFNESS ([STRUCTURAL]) on compare's lateral plate at FNOMIN (the tread's
  bristles, as fitted above, in series; :mod:`tyremjc.sim.tir_rig_lateral`): by k_w where
  the file has neither FREQ_LAT nor FREQ_YAW; where it has them (k_w and k_phi are the
  modes'), by the belt's lateral bending stiffness EI_y, k_w and k_phi fitted to the modes
  again at each EI_y (``bending=False``, ``--keep-bending``: refused there). After the
  rolling resistance (the last fit: the plate is quasi-static, the dampers do not move it);
  after an EI_y fit the slip-rig targets are measured again on the tyre it leaves (the
  belt moves them a little) and reported as measured.

* the rolling resistance at LONGVL and FNOMIN (the Magic Formula's My over the unloaded
  radius, :func:`~tyremjc.theory.magic_formula.steady_state`) by the carcass's dampers,
  ``[rubber] sidewall_damping`` and ``belt_damping`` scaled by one factor (their ratio
  kept): the loss's magnitude, with its law (``loss``) and the tread's own dampers kept.
  Measured as ``tyremjc roll --dims 3`` does (free rolling on the flat road, the steady
  window's -Fx: the power the road delivers over V), on the same 3-D rig, after the slip stiffness
  (the tread fitted first; the carcass's dampers barely move Kxk). The same root find on
  log(factor): the loss is nearly proportional to the dampers' coefficients, but the
  tread's radial and tangential dampers (kept) set a floor: a file whose rolling
  resistance lies below what the tread alone loses ends on the lower bound, reported.

On request (``cornering=True``, ``--fit-cornering``), after those two and before the
lateral plate: the cornering stiffness |Kya| at FNOMIN by ``brush_lateral_stiffness`` (the
tread across; the bristles along kept) on the cornering rig at alpha = -+0.1 deg
(:func:`fit_cornering_stiffness`); the cornering stiffness is then fitted, not predicted.

A target whose file value is missing or does not evaluate is refused with the reason, and
so are, always, LONGITUDINAL_ and YAW_STIFFNESS (not fitted yet). The root find is
:mod:`tyremjc.sim.tir_rig_root`'s.

Then one check, not a fit (:func:`vertical_check`): the calibrated tyre's loaded vertical
stiffness on the plate at FNOMIN beside the file's VERTICAL_STIFFNESS, which the quick
calibration fits by the ring's zero-load point-load stiffness (a proxy): the loaded tyre
can be stiffer (1.20 times the file's for TNO's MF-Swift 205/60R15, docs/calibration.md).
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable

import numpy as np

from tyremjc.errors import ImplausibleResultError
from tyremjc.sim import cornering
from tyremjc.sim import cornering_sweep
from tyremjc.sim import stiffness
from tyremjc.sim import tir_compare
from tyremjc.sim.tir_calibration import Calibration
from tyremjc.sim.tir_calibration import Check
from tyremjc.sim.tir_calibration import Refused
from tyremjc.sim.tir_rig_lateral import fit_lateral_bending
from tyremjc.sim.tir_rig_lateral import fit_lateral_stiffness
from tyremjc.sim.tir_rig_lateral import lateral_lever
from tyremjc.sim.tir_rig_lateral import lateral_plan
from tyremjc.sim.tir_rig_lateral import refitted_modes
from tyremjc.sim.tir_rig_root import MAX_EVALUATIONS
from tyremjc.sim.tir_rig_root import RigTarget
from tyremjc.sim.tir_rig_root import log_root as _log_root
from tyremjc.sim.tir_rig_root import rig_target as _rig_target
from tyremjc.sim.tyre_file import TyreFile
from tyremjc.theory.magic_formula import MagicFormula
from tyremjc.theory.magic_formula import steady_state
from tyremjc.theory.tir import TirFile

__all__ = [
    "MAX_EVALUATIONS",
    "RUNS_PER_EVALUATION",
    "RigTarget",
    "calibrate_rig",
    "evaluation_runs",
    "fit_cornering_stiffness",
    "fit_lateral_bending",
    "fit_lateral_stiffness",
    "fit_rolling_resistance",
    "fit_slip_stiffness",
    "lateral_plan",
    "measure_cornering_stiffness",
    "measure_rolling_resistance",
    "measure_slip_stiffness",
    "measure_vertical_plate",
    "planned_targets",
    "vertical_check",
]

#: Rig runs of one Kxk evaluation: the free roll (R_e) and kappa = -+0.005 [-].
RUNS_PER_EVALUATION = 3
#: The bristle stiffness's bounds [N/m^2].
STIFFNESS_BOUNDS = (1e5, 1e10)
#: Rig runs of one Kya evaluation (``cornering=True``): alpha = -+0.1 deg [-].
KYA_RUNS_PER_EVALUATION = 2
RR_PARAMETER = "rubber.sidewall_damping"
#: Simulated time and window of a rolling-resistance run [s]: with the carcass's dampers
#: near a passenger tyre's loss (0.145 of the defaults for ExternData's 205/60R15) the
#: loaded vertical mode rings after the load ramp (Fz ripple 419, 171, 40 N RMS at 0.6,
#: 1.0, 1.6 s), and its decay adds to the loss: 34.6 N over 0.2-0.4 s, 31.7 N over
#: 1.3-1.6 s.
RR_DURATION, RR_WINDOW = 1.6, 0.3
#: The factor on the carcass's dampers: its bounds [-].
LOSS_FACTOR_BOUNDS = (1e-3, 1e2)
_PLATE_REASON = "not fitted by --rig yet (the plate rigs run in tyremjc compare)"


def measure_slip_stiffness(
    tyre: TyreFile,
    tir: TirFile,
    *,
    m: int,
    duration: float,
    window: float,
    workers: int | None = None,
) -> float:
    """The tyre's Kxk on compare's rig (FNOMIN, LONGVL, alpha = 0, kappa = -+0.005) [N]."""
    options = tir_compare.rig_options(tyre, tir, m=m, duration=duration, window=window)
    step = tir_compare.SLIP_STEP
    slip = cornering_sweep.combined_slip(
        tyre.model_params(), options, np.array([0.0]), np.array([-step, step]), workers=workers
    )
    kxk = tir_compare.slip_stiffness(slip)
    if not (math.isfinite(kxk) and kxk > 0):
        raise ImplausibleResultError(
            f"calibrate --rig: the rig's slip stiffness is {kxk!r} N (not positive): the tyre "
            "did not roll steadily; a longer --duration or a larger --m."
        )
    return kxk


def _with_tread(tyre: TyreFile, field: str, k: float) -> TyreFile:
    return dataclasses.replace(tyre, tread=dataclasses.replace(tyre.tread, **{field: k}))


@dataclasses.dataclass(frozen=True)
class _TreadFit:
    """One tread stiffness fitted to one slip-rig quantity: what varies between the fits."""

    name: str  # the target's name
    label: str  # its short name in the progress lines
    unit: str
    field: str  # the [tread] key fitted
    measure: Callable[..., float]  # (tyre, tir, *, m, duration, window, workers) -> value
    start: float
    how: str  # the rig's measurement, for the method


def _fit_tread(
    tyre: TyreFile,
    tir: TirFile,
    goal: float,
    fit: _TreadFit,
    *,
    m: int,
    duration: float,
    window: float,
    workers: int | None,
    tolerance: float,
    progress: Callable[[str], None] | None,
) -> tuple[TyreFile, RigTarget]:
    """The root find of a tread stiffness on compare's slip rig; the tyre and the target."""

    def measure(k: float) -> float:
        trial = _with_tread(tyre, fit.field, k)
        return fit.measure(trial, tir, m=m, duration=duration, window=window, workers=workers)

    parameter = f"tread.{fit.field}"
    label = f"{fit.label} [{fit.unit}] by {parameter} [N/m^2]"
    root = _log_root(
        measure, fit.start, goal, STIFFNESS_BOUNDS, tolerance=tolerance, label=label,
        progress=progress,
    )  # fmt: skip
    method = (
        f"{fit.how} (tyremjc compare's), 3-D belt, m = {m}, {duration:g} s per point "
        f"({window:g} s window); tolerance {tolerance:g}"
    )
    target = _rig_target(fit.name, fit.unit, goal, root, parameter, method)
    return _with_tread(tyre, fit.field, root.value), target


def fit_slip_stiffness(
    tyre: TyreFile, tir: TirFile, goal: float, *, m: int, duration: float, window: float,
    workers: int | None = None, tolerance: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> tuple[TyreFile, RigTarget]:  # fmt: skip
    """Fits ``brush_tangential_stiffness`` to the file's Kxk (the module docstring)."""
    step = tir_compare.SLIP_STEP
    fit = _TreadFit(
        name="longitudinal_slip_stiffness_n",
        label="Kxk",
        unit="N",
        field="brush_tangential_stiffness",
        measure=measure_slip_stiffness,
        start=tyre.tread.brush_tangential_stiffness,
        how=f"cornering rig at FNOMIN, LONGVL, alpha = 0: (Fx(+{step}) - Fx(-{step})) / "
        f"{2 * step}; the lateral bristles follow (brush_lateral_stiffness None)",
    )
    return _fit_tread(
        tyre, tir, goal, fit, m=m, duration=duration, window=window, workers=workers,
        tolerance=tolerance, progress=progress,
    )  # fmt: skip


def measure_cornering_stiffness(
    tyre: TyreFile,
    tir: TirFile,
    *,
    m: int,
    duration: float,
    window: float,
    workers: int | None = None,
) -> float:
    """The tyre's |C_Fa| on compare's rig (FNOMIN, LONGVL, alpha = -+0.1 deg) [N/rad]."""
    options = tir_compare.rig_options(tyre, tir, m=m, duration=duration, window=window)
    curve = cornering_sweep.cornering_curve(
        tyre.model_params(), options, slip_angles_deg=np.array([]), workers=workers
    )
    c_fa = curve.slopes()["cornering_stiffness_n_per_rad"]
    if not (math.isfinite(c_fa) and c_fa > 0):
        raise ImplausibleResultError(
            f"calibrate --rig: the rig's cornering stiffness is {c_fa!r} N/rad (not positive): "
            "the tyre did not roll steadily; a longer --duration or a larger --m."
        )
    return float(c_fa)


def fit_cornering_stiffness(
    tyre: TyreFile, tir: TirFile, goal: float, *, m: int, duration: float, window: float,
    workers: int | None = None, tolerance: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> tuple[TyreFile, RigTarget]:  # fmt: skip
    """Fits ``brush_lateral_stiffness`` (the tread across) to the file's |Kya|.

    The opt-in target of ``calibrate --rig --fit-cornering``: the cornering stiffness is
    then met by construction, no longer a prediction. Starts from the bristles along (the
    isotropic tread) and keeps them.
    """
    step = math.degrees(cornering_sweep.ALPHA_STEP)
    fit = _TreadFit(
        name="cornering_stiffness_n_per_rad",
        label="Kya",
        unit="N/rad",
        field="brush_lateral_stiffness",
        measure=measure_cornering_stiffness,
        start=tyre.tread.lateral_stiffness,
        how=f"cornering rig at FNOMIN, LONGVL: -(Fy(+{step:g} deg) - Fy(-{step:g} deg)) / "
        f"{2 * step:g} deg; the bristles along kept; fitted on request (--fit-cornering): the "
        "cornering stiffness is then not a prediction",
    )
    return _fit_tread(
        tyre, tir, goal, fit, m=m, duration=duration, window=window, workers=workers,
        tolerance=tolerance, progress=progress,
    )  # fmt: skip


def _with_loss(tyre: TyreFile, factor: float, base: TyreFile) -> TyreFile:
    """``tyre`` with the carcass's dampers ``factor`` times ``base``'s."""
    rubber = dataclasses.replace(
        tyre.rubber,
        belt_damping=factor * base.rubber.belt_damping,
        sidewall_damping=factor * base.rubber.sidewall_damping,
    )
    return dataclasses.replace(tyre, rubber=rubber)


def measure_rolling_resistance(
    tyre: TyreFile, tir: TirFile, *, m: int, duration: float = RR_DURATION,
    window: float = RR_WINDOW,
) -> float:  # fmt: skip
    """The tyre's free-rolling resistance on compare's rig (FNOMIN, LONGVL, flat road) [N].

    The 3-D belt on the two-direction tread at zero slip angle and camber, as ``tyremjc
    roll --dims 3`` and compare's sweeps run it (:func:`tyremjc.sim.cornering.corner`).
    """
    options = tir_compare.rig_options(tyre, tir, m=m, duration=duration, window=window)
    turned = cornering.corner(tyre.model_params(), cornering.CorneringOptions(roll=options))
    summary = turned.summary()
    value = summary["rolling_resistance_n"]
    if not (value is not None and math.isfinite(value) and value > 0 and summary["steady"]):
        raise ImplausibleResultError(
            f"calibrate --rig: the rig's rolling resistance is {value!r} N (steady: "
            f"{summary['steady']}): the tyre did not roll steadily; a longer --duration."
        )
    return value


def fit_rolling_resistance(
    tyre: TyreFile,
    tir: TirFile,
    goal: float,
    *,
    m: int,
    duration: float = RR_DURATION,
    tolerance: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> tuple[TyreFile, RigTarget]:
    """Fits the carcass's dampers (one factor) to the file's rolling resistance at LONGVL."""

    def measure(factor: float) -> float:
        trial = _with_loss(tyre, factor, tyre)
        return measure_rolling_resistance(trial, tir, m=m, duration=duration)

    label = "rolling resistance [N] by the carcass dampers' factor [-]"
    root = _log_root(
        measure, 1.0, goal, LOSS_FACTOR_BOUNDS, tolerance=tolerance, label=label,
        progress=progress,
    )  # fmt: skip
    fitted = _with_loss(tyre, root.value, tyre)
    method = (
        "free rolling at FNOMIN, LONGVL on the flat road, the steady window's -Fx (tyremjc "
        f"roll --dims 3's), 3-D belt, m = {m}, {duration:g} s ({RR_WINDOW:g} s window: "
        "the loaded vertical mode's ringing decayed); "
        f"{RR_PARAMETER} and rubber.belt_damping scaled by {root.value:.6g} together (the "
        f"belt's beta {fitted.rubber.belt_damping:.6g} s), the tread's dampers kept; "
        f"tolerance {tolerance:g}"
    )
    history = tuple((f * tyre.rubber.sidewall_damping, v) for f, v in root.history)
    root = dataclasses.replace(root, value=fitted.rubber.sidewall_damping, history=history)
    target = _rig_target("rolling_resistance_n", "N", goal, root, RR_PARAMETER, method)
    return fitted, target


def _second_pass(
    tyre: TyreFile,
    tir: TirFile,
    targets: list[RigTarget],
    *,
    m: int,
    duration: float,
    window: float,
    workers: int | None,
    tolerance: float,
    roll_duration: float,
    progress: Callable[[str], None] | None,
) -> tuple[TyreFile, list[RigTarget]]:
    """Kxk fitted again after the dampers' fit, then the rolling resistance re-measured.

    The carcass's dampers move the slip stiffness a little (-2 % for ExternData's tyre at
    0.25 s runs) and the tread's stiffness the rolling resistance: one more Kxk root find
    from where it stands, and the rolling resistance of the tyre that is written.
    """
    first, rolling = targets
    tyre, again = fit_slip_stiffness(
        tyre, tir, first.tir, m=m, duration=duration, window=window, workers=workers,
        tolerance=tolerance, progress=progress,
    )  # fmt: skip
    kxk = dataclasses.replace(
        again,
        evaluations=first.evaluations + again.evaluations,
        history=first.history + again.history,
        wall_time_s=first.wall_time_s + again.wall_time_s,
        method=again.method + "; fitted again after the dampers' fit (second pass)",
    )
    t0 = time.perf_counter()
    model = measure_rolling_resistance(tyre, tir, m=m, duration=roll_duration)
    if progress is not None:
        progress(
            f"tyremjc: calibrate --rig: rolling resistance of the final tyre: {model:.6g} N "
            f"(file {rolling.tir:.6g}, {model / rolling.tir - 1:+.2%}), "
            f"{time.perf_counter() - t0:.1f} s"
        )
    rolling = dataclasses.replace(
        rolling,
        model=model,
        residual=model / rolling.tir - 1.0,
        method=rolling.method + "; model: re-measured on the written tyre",
        wall_time_s=rolling.wall_time_s + time.perf_counter() - t0,
    )
    return tyre, [kxk, rolling]


def measure_vertical_plate(tyre: TyreFile, tir: TirFile, *, m: int) -> float:
    """The tyre's loaded vertical stiffness on compare's rig: the plate at FNOMIN -+10 % [N/m].

    :func:`tyremjc.sim.stiffness.plate_vertical_brush` on the 3-D rig tyre (the file's
    tread, sidewall, pretension) with the rig's carcass dampers (a quasi-static test,
    :func:`~tyremjc.sim.roll_options.plate_tyre`): ``tyremjc stiffness --direction vertical
    --contact plate --dims 3 --pretension equilibrium``'s value.
    """
    options = tir_compare.rig_options(tyre, tir, m=m)
    value, _ = stiffness.plate_vertical_brush(
        tyre.model_params(), load=options.load, tyre=options.tyre
    )
    if not (math.isfinite(value) and value > 0):
        raise ImplausibleResultError(
            f"calibrate --rig: the vertical plate stiffness is {value!r} N/m (not positive)."
        )
    return value


def vertical_check(
    tyre: TyreFile, tir: TirFile, *, m: int, progress: Callable[[str], None] | None = None
) -> Check | None:
    """The loaded vertical plate beside VERTICAL_STIFFNESS (None if the file lacks it)."""
    goal = tir.optional("vertical_stiffness_n_per_m")
    if goal is None:
        return None
    t0 = time.perf_counter()
    model = measure_vertical_plate(tyre, tir, m=m)
    if progress is not None:
        progress(
            f"tyremjc: calibrate --rig: check: the vertical plate at FNOMIN: {model:.6g} N/m "
            f"(VERTICAL_STIFFNESS {goal:.6g}, {model / goal - 1:+.2%}), "
            f"{time.perf_counter() - t0:.1f} s"
        )
    return Check(
        name="vertical_plate_stiffness_n_per_m",
        unit="N/m",
        tir=goal,
        model=model,
        ratio=model / goal,
        note=(
            "the calibrated tyre on the plate at FNOMIN -+10 % (stiffness.plate_vertical_brush, "
            f"3-D belt, m = {m}, the rig's dampers); not fitted: the quick calibration fits "
            "VERTICAL_STIFFNESS by the ring's zero-load point-load stiffness (a proxy)"
        ),
    )


def _file_targets(tir: TirFile) -> tuple[float | None, float | None, float | None, str]:
    """(Kxk, rolling resistance, |Kya|, the reason when the MF does not evaluate) of the file."""
    try:
        tir_compare.check_file_side(tir, what="calibrate --rig")
    except ValueError as e:
        return None, None, None, f"the file's Magic Formula does not evaluate: {e}"
    ss = steady_state(MagicFormula.from_tir(tir))
    return ss.kxk_n, ss.rolling_resistance_n, abs(ss.kya_n_per_rad), ""


def planned_targets(
    tir: TirFile, *, cornering: bool = False, bending: bool = True
) -> tuple[str, ...]:
    """The targets ``--rig`` fits for this file, in order.

    ``cornering``: --fit-cornering; ``bending``: EI_y may fit LATERAL_STIFFNESS (not
    --keep-bending).
    """
    kxk, rolling, kya, _ = _file_targets(tir)
    out = ("longitudinal_slip_stiffness_n",) if kxk is not None else ()
    out = (*out, "rolling_resistance_n") if rolling is not None else out
    out = (*out, "cornering_stiffness_n_per_rad") if cornering and kya is not None else out
    return (*out, "lateral_stiffness_n_per_m") if lateral_lever(tir, bending=bending) else out


def evaluation_runs(
    tir: TirFile,
    duration: float,
    roll_duration: float = RR_DURATION,
    *,
    cornering: bool = False,
    bending: bool = True,
) -> float:
    """Rig runs of ``duration`` that one evaluation of every planned target takes [-]."""
    planned = planned_targets(tir, cornering=cornering, bending=bending)
    runs = RUNS_PER_EVALUATION if "longitudinal_slip_stiffness_n" in planned else 0.0
    runs += KYA_RUNS_PER_EVALUATION if "cornering_stiffness_n_per_rad" in planned else 0.0
    runs += roll_duration / duration if "rolling_resistance_n" in planned else 0.0
    if "lateral_stiffness_n_per_m" in planned:
        runs += tir_compare.PLATE_LATERAL_S / duration
    return runs


def calibrate_rig(
    quick: Calibration,
    tir: TirFile,
    *,
    duration: float = 1.2,
    window: float = 0.3,
    roll_duration: float = RR_DURATION,
    workers: int | None = None,
    tolerance: float = 0.01,
    cornering: bool = False,
    bending: bool = True,
    progress: Callable[[str], None] | None = None,
) -> Calibration:
    """Adds the rig targets to the quick calibration (the module docstring).

    Args:
        quick: The quick calibration (its tyre is the start; its m is the rig's, >= 64).
        tir: The property file.
        duration: Simulated time of each slip rig run [s].
        window: Averaging window of each slip rig run [s].
        roll_duration: Simulated time of each rolling-resistance run [s] (its window
            :data:`RR_WINDOW`).
        workers: Processes of the slip points (default the local cores).
        tolerance: |model / file - 1| at which each root find stops [-].
        cornering: Also fit the tread across to the file's cornering stiffness
            (:func:`fit_cornering_stiffness`; ``--fit-cornering``), after Kxk and the
            rolling resistance and before the lateral plate (whose bristles it sets).
        bending: Fit LATERAL_STIFFNESS by the belt's lateral bending stiffness where the
            file has FREQ_LAT or FREQ_YAW (``--keep-bending``: False, refused there).
        progress: Called with a line per evaluation.

    Returns:
        The calibration with the rig's targets added and the rest refused with the reason.
    """
    start = time.perf_counter()
    tyre, targets = quick.tyre, []
    kxk, rolling, kya, why = _file_targets(tir)
    reasons = {"rolling_resistance_n": why}
    if rolling is None and not why:
        reasons["rolling_resistance_n"] = "not in the file (no rolling-resistance moment, QSY*)"
    slip_rig = {
        "m": quick.m, "duration": duration, "window": window, "workers": workers,
        "tolerance": tolerance, "progress": progress,
    }  # fmt: skip
    if kxk is None:
        reasons["longitudinal_slip_stiffness_n"] = why
    else:
        tyre, target = fit_slip_stiffness(tyre, tir, kxk, **slip_rig)
        targets.append(target)
    if rolling is not None:
        tyre, target = fit_rolling_resistance(
            tyre, tir, rolling, m=quick.m, duration=roll_duration, tolerance=tolerance,
            progress=progress,
        )  # fmt: skip
        targets.append(target)
        if kxk is not None:  # the dampers moved Kxk (2 % measured): fit it again, then RR
            tyre, targets = _second_pass(
                tyre, tir, targets, m=quick.m, duration=duration, window=window,
                workers=workers, tolerance=tolerance, roll_duration=roll_duration,
                progress=progress,
            )  # fmt: skip
    refused_kya = ()
    if cornering:
        if kya is None:
            refused_kya = (Refused(name="cornering_stiffness_n_per_rad", tir=None, reason=why),)
        else:
            tyre, target = fit_cornering_stiffness(tyre, tir, kya, **slip_rig)
            targets.append(target)
    reasons["lateral_stiffness_n_per_m"] = lateral_plan(tir, bending=bending)
    quick_targets = quick.targets
    lever = lateral_lever(tir, bending=bending)
    if lever:
        goal = tir.lateral_stiffness_n_per_m
        if lever == "k_w":
            tyre, target = fit_lateral_stiffness(
                tyre, tir, goal, m=quick.m, tolerance=tolerance, progress=progress
            )
        else:
            tyre, target, flags = fit_lateral_bending(
                tyre, tir, goal, m=quick.m, tolerance=tolerance, progress=progress
            )
            quick_targets = refitted_modes(quick_targets, tyre, flags)
            targets = _remeasured(tyre, tir, targets, slip_rig, roll_duration)
        targets.append(target)
    check = vertical_check(tyre, tir, m=quick.m, progress=progress)
    return dataclasses.replace(
        quick,
        tyre=tyre,
        targets=(*quick_targets, *targets),
        refused=(
            *_refused(quick.refused, {t.name for t in targets}, reasons, rolling),
            *refused_kya,
        ),
        wall_time_s=quick.wall_time_s + time.perf_counter() - start,
        rig={
            "duration_s": duration,
            "window_s": window,
            "roll_duration_s": roll_duration,
            "tolerance": tolerance,
        },
        checks=() if check is None else (check,),
    )


def _remeasured(
    tyre: TyreFile, tir: TirFile, targets: list[RigTarget], slip_rig: dict, roll_duration: float
) -> list[RigTarget]:
    """The slip-rig targets fitted before the plate measured again on the tyre it leaves.

    The belt's lateral bending stiffness (and the twist with it) moves Kxk, the rolling
    resistance and the cornering stiffness a little (TNO's 205/60R15: -0.07 %, -0.5 %), and
    the automatic step with them: the report is of the written tyre.
    """
    progress = slip_rig["progress"]
    rig = {k: slip_rig[k] for k in ("m", "duration", "window", "workers")}
    measures = {
        "longitudinal_slip_stiffness_n": ("Kxk", "N", lambda: measure_slip_stiffness(
            tyre, tir, **rig)),
        "rolling_resistance_n": ("rolling resistance", "N", lambda: measure_rolling_resistance(
            tyre, tir, m=rig["m"], duration=roll_duration)),
        "cornering_stiffness_n_per_rad": ("Kya", "N/rad", lambda: measure_cornering_stiffness(
            tyre, tir, **rig)),
    }  # fmt: skip
    out = []
    for t in targets:
        if t.name in measures:
            label, unit, measure = measures[t.name]
            t0 = time.perf_counter()
            model = measure()
            if progress is not None:
                progress(
                    f"tyremjc: calibrate --rig: {label} of the final tyre (after EI_y): "
                    f"{model:.6g} {unit} (file {t.tir:.6g}, {model / t.tir - 1:+.2%}), "
                    f"{time.perf_counter() - t0:.1f} s"
                )
            t = dataclasses.replace(
                t,
                model=model,
                residual=model / t.tir - 1.0,
                method=t.method + "; model: re-measured after the lateral plate's EI_y fit",
                wall_time_s=t.wall_time_s + time.perf_counter() - t0,
            )
        out.append(t)
    return out


def _refused(
    quick: tuple[Refused, ...], fitted: set[str], reasons: dict[str, str], rolling: float | None
) -> tuple[Refused, ...]:
    """The quick calibration's refusals less the fitted, with the rig's reasons."""
    out = []
    for r in quick:
        if r.name in fitted:
            continue
        if r.name == "rolling_resistance_n":
            r = Refused(name=r.name, tir=rolling, reason=reasons[r.name])
        elif r.name in reasons:
            r = dataclasses.replace(r, reason=reasons[r.name])
        elif r.name in ("longitudinal_stiffness_n_per_m", "yaw_stiffness_nm_per_rad"):
            r = dataclasses.replace(r, reason=_PLATE_REASON)
        out.append(r)
    return tuple(out)
