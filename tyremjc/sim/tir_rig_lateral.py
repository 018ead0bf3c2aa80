r"""LATERAL_STIFFNESS of a ``.tir`` calibration, on the lateral plate (``calibrate --rig``).

The file's LATERAL_STIFFNESS ([STRUCTURAL], MF-Swift) is the loaded tyre's lateral stiffness
at FNOMIN; the model's is compare's lateral plate
(:func:`tyremjc.sim.cornering.plate_lateral_stiffness`: the plate moved sideways under
FNOMIN, the tread's bristles in series). Which parameter fits it depends on what else the
file fixes (:func:`lateral_lever`):

* **The belt's lateral bending stiffness EI_y** (``[out_of_plane]
  lateral_bending_stiffness``) where the file has FREQ_LAT or FREQ_YAW (``--keep-bending``
  refuses it there instead, naming the flag). Those modes set the
  sidewall's k_w and k_phi (the quick calibration), and EI_y is the out-of-plane parameter
  they leave: the n = 0 lateral translation does not depend on it, the n = 1 tilt only
  through EI_y + GJ (DESIGN.md's K matrix, whose bending and torsion terms vanish on the
  rigid tilt), while the loaded plate's stiffness is mostly the belt bending sideways under
  the patch. At each trial EI_y, k_w and k_phi are fitted to the modes again
  (:func:`tyremjc.sim.tir_calibration.fit_out_of_plane_modes`). The plate responds weakly
  (d log C_Fy / d log EI_y about 0.08 between 1 and 0.03 of the default on TNO's MF-Swift
  205/60R15, docs/calibration.md), so the root find's first step takes that slope
  (:data:`EI_FIRST_SLOPE`). A belt soft enough in lateral bending no longer carries the
  rigid tilt: its n = 1 mode falls below FREQ_YAW even with the twist locked (k_phi on its
  bound), and FREQ_YAW is then reported with its residual and on its bound. The twist is
  then left as stiff as the mode needs rather than at the bound's 1e8 N m/rad per m: the
  smallest k_phi whose n = 1 mode is within :data:`TWIST_SATURATION` of the locked twist's
  (:func:`saturated_twist`). A stiffer twist changes little but the step (measured on TNO's
  tyre at 0.03 of the default EI_y: the lateral plate 159 952 N/m at k_phi = 3e5 against
  160 425 N/m at 1e8, C_Fa 61 471 against 61 394 N/rad, 1.3 s against 10.1 s of wall time
  for the plate).
* **The lateral sidewall stiffness k_w** where the file has neither mode (an MF 6.x file
  without MF-Swift's): the same root find, slope 1.

The slip-rig targets fitted before the plate (Kxk, the rolling resistance, with
``--fit-cornering`` the cornering stiffness) are measured again on the tyre an EI_y fit
leaves (:mod:`tyremjc.sim.tir_rig_calibration`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable

from tyremjc.errors import ImplausibleResultError
from tyremjc.sim import cornering
from tyremjc.sim import tir_compare
from tyremjc.sim.tir_calibration import OUT_OF_PLANE_BOUNDS
from tyremjc.sim.tir_calibration import TWIST_SATURATION
from tyremjc.sim.tir_calibration import Target
from tyremjc.sim.tir_calibration import bound_reason
from tyremjc.sim.tir_calibration import fit_out_of_plane_modes
from tyremjc.sim.tir_calibration import model_values
from tyremjc.sim.tir_calibration import saturated_twist
from tyremjc.sim.tir_rig_root import RigTarget
from tyremjc.sim.tir_rig_root import log_root
from tyremjc.sim.tir_rig_root import rig_target
from tyremjc.sim.tyre_file import TyreFile
from tyremjc.theory.tir import TirFile

__all__ = [
    "EI_BOUNDS",
    "EI_FIRST_SLOPE",
    "EI_PARAMETER",
    "KW_BOUNDS",
    "KW_PARAMETER",
    "TWIST_SATURATION",
    "default_bending",
    "fit_lateral_bending",
    "fit_lateral_stiffness",
    "lateral_lever",
    "lateral_plan",
    "measure_lateral_plate",
    "modes_at_bending",
    "refitted_modes",
    "saturated_twist",
]

KW_PARAMETER = "out_of_plane.lateral_sidewall_stiffness"
#: k_w's bounds, the quick calibration's [N/m^2].
KW_BOUNDS = OUT_OF_PLANE_BOUNDS["lateral_sidewall_stiffness"]
EI_PARAMETER = "out_of_plane.lateral_bending_stiffness"
#: EI_y's bounds as fractions of the tyre's default E d b^3 / 12 [-].
EI_BOUNDS = (1e-3, 10.0)
#: d log C_Fy / d log EI_y assumed for the first step (measured 0.076, the module docstring).
EI_FIRST_SLOPE = 0.08
#: The quick calibration's mode targets and the sidewall stiffness each fits.
_MODES = {"freq_lat_hz": "lateral_sidewall_stiffness", "freq_yaw_hz": "twist_sidewall_stiffness"}


def _modes(tir: TirFile) -> tuple[float | None, float | None]:
    """(FREQ_LAT, FREQ_YAW) of the file [Hz], None where missing."""
    return tir.optional("freq_lat_hz"), tir.optional("freq_yaw_hz")


def lateral_lever(tir: TirFile, *, bending: bool = True) -> str:
    """The parameter that fits LATERAL_STIFFNESS: ``"EI_y"``, ``"k_w"``, or ``""`` (none).

    Args:
        tir: The property file.
        bending: Whether EI_y may be fitted (``--keep-bending``: False).
    """
    if tir.optional("lateral_stiffness_n_per_m") is None:
        return ""
    if any(f is not None for f in _modes(tir)):
        return "EI_y" if bending else ""
    return "k_w"


def lateral_plan(tir: TirFile, *, bending: bool = True) -> str:
    """Why LATERAL_STIFFNESS is not fitted on the plate, or "" when it is."""
    if tir.optional("lateral_stiffness_n_per_m") is None:
        return "not in the file (needs [STRUCTURAL] LATERAL_STIFFNESS)"
    if lateral_lever(tir, bending=bending):
        return ""
    taken = [k for k, f in zip(("FREQ_LAT", "FREQ_YAW"), _modes(tir), strict=True) if f]
    return (
        f"k_w, the sidewall's, is the quick calibration's for {' and '.join(taken)} (the "
        "out-of-plane modes), and --keep-bending keeps the belt's lateral bending stiffness "
        "EI_y, the parameter that fits it otherwise"
    )


def measure_lateral_plate(tyre: TyreFile, tir: TirFile, *, m: int) -> float:
    """The tyre's lateral stiffness on compare's plate at FNOMIN [N/m]."""
    options = tir_compare.rig_options(tyre, tir, m=m)
    value = cornering.plate_lateral_stiffness(tyre.model_params(), options)
    value = value["lateral_stiffness_n_per_m"]
    if not (math.isfinite(value) and value > 0):
        raise ImplausibleResultError(
            f"calibrate --rig: the lateral plate stiffness is {value!r} N/m (not positive)."
        )
    return value


def _with_params(tyre: TyreFile, **changes: float) -> TyreFile:
    return dataclasses.replace(tyre, params=tyre.params.replace(**changes))


def _plate_method(m: int, tolerance: float) -> str:
    return (
        "plate moved sideways under FNOMIN, the tread's bristles in series "
        f"(tyremjc.sim.cornering.plate_lateral_stiffness, compare's), 3-D belt, m = {m}; "
        f"tolerance {tolerance:g}"
    )


def fit_lateral_stiffness(
    tyre: TyreFile, tir: TirFile, goal: float, *, m: int, tolerance: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> tuple[TyreFile, RigTarget]:  # fmt: skip
    """Fits k_w to the file's LATERAL_STIFFNESS on compare's lateral plate at FNOMIN."""

    def measure(k_w: float) -> float:
        return measure_lateral_plate(_with_params(tyre, lateral_sidewall_stiffness=k_w), tir, m=m)

    label = f"LATERAL_STIFFNESS [N/m] by {KW_PARAMETER} [N/m^2]"
    start = tyre.params.out_of_plane.lateral_sidewall_stiffness
    root = log_root(
        measure, start, goal, KW_BOUNDS, tolerance=tolerance, label=label, progress=progress
    )
    method = _plate_method(m, tolerance)
    target = rig_target("lateral_stiffness_n_per_m", "N/m", goal, root, KW_PARAMETER, method)
    return _with_params(tyre, lateral_sidewall_stiffness=root.value), target


def modes_at_bending(
    tyre: TyreFile, ei_y: float, f_lat: float | None, f_yaw: float | None
) -> tuple[TyreFile, dict[str, bool]]:
    """The tyre at EI_y with k_w and k_phi fitted to the modes again (k_phi saturated).

    Returns:
        The tyre, and for each fitted sidewall stiffness whether it sits on its bound (a
        saturated k_phi counts as on its bound: the mode is short of FREQ_YAW).
    """
    return fit_out_of_plane_modes(_with_params(tyre, lateral_bending_stiffness=ei_y), f_lat, f_yaw)


def default_bending(tyre: TyreFile) -> float:
    """The belt's default lateral bending stiffness E d b^3 / 12, whatever EI_y ``tyre`` holds."""
    derived = _with_params(tyre, lateral_bending_stiffness=None)
    return derived.model_params().out_of_plane.lateral_bending_stiffness


def fit_lateral_bending(
    tyre: TyreFile, tir: TirFile, goal: float, *, m: int, tolerance: float = 0.01,
    progress: Callable[[str], None] | None = None,
) -> tuple[TyreFile, RigTarget, dict[str, bool]]:  # fmt: skip
    """Fits EI_y to the file's LATERAL_STIFFNESS, the modes fitted again at each EI_y.

    Returns:
        The tyre (EI_y, k_w, k_phi), the target, and the sidewall fit's on-bound flags at
        the fitted EI_y (for :func:`refitted_modes`).
    """
    f_lat, f_yaw = _modes(tir)
    default = default_bending(tyre)
    bounds = (EI_BOUNDS[0] * default, EI_BOUNDS[1] * default)

    def measure(ei_y: float) -> float:
        trial, _ = modes_at_bending(tyre, ei_y, f_lat, f_yaw)
        return measure_lateral_plate(trial, tir, m=m)

    label = f"LATERAL_STIFFNESS [N/m] by {EI_PARAMETER} [N m^2]"
    root = log_root(
        measure, default, goal, bounds, tolerance=tolerance, label=label, progress=progress,
        first_slope=EI_FIRST_SLOPE,
    )  # fmt: skip
    fitted, flags = modes_at_bending(tyre, root.value, f_lat, f_yaw)
    method = (
        f"{_plate_method(m, tolerance)}; k_w and k_phi fitted again to FREQ_LAT and "
        "FREQ_YAW at each EI_y (the default E d b^3 / 12 "
        f"{default:.6g} N m^2, bounds x{EI_BOUNDS[0]:g} to x{EI_BOUNDS[1]:g})"
    )
    target = rig_target("lateral_stiffness_n_per_m", "N/m", goal, root, EI_PARAMETER, method)
    return fitted, target, flags


def refitted_modes(
    targets: tuple[Target, ...], tyre: TyreFile, flags: dict[str, bool]
) -> tuple[Target, ...]:
    """The quick calibration's targets with FREQ_LAT and FREQ_YAW as ``tyre`` has them."""
    model = model_values(tyre)
    out = []
    for t in targets:
        if t.name in _MODES:
            field = _MODES[t.name]
            on_bound = flags.get(field, False)
            value = float(getattr(tyre.params.out_of_plane, field))
            low = OUT_OF_PLANE_BOUNDS["twist_sidewall_stiffness"][0]
            saturated = on_bound and field == "twist_sidewall_stiffness" and value > low
            t = dataclasses.replace(
                t,
                model=model[t.name],
                residual=model[t.name] / t.tir - 1.0,
                value=value,
                on_bound=on_bound,
                bound_reason=bound_reason(tyre, t.parameter) if on_bound else "",
                method=t.method
                + "; fitted again at the rig's EI_y (LATERAL_STIFFNESS)"
                + (
                    f"; the twist saturated: k_phi within {TWIST_SATURATION:g} of the "
                    "locked twist's mode (tyremjc.sim.tir_calibration.saturated_twist)"
                    if saturated
                    else ""
                ),
            )
        out.append(t)
    return tuple(out)
