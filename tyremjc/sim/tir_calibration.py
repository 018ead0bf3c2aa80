"""Calibration of the tyre file to a ``.tir`` file's targets that the theory fits quickly.

:func:`calibrate_from_tir` starts from the recommended :class:`~tyremjc.sim.tyre_file.TyreFile`
(inflated equilibrium, k_r the string sidewall's) and sets or fits, in this order
(docs/parameters.md, "Calibration from a .tir file"):

1. geometry ([DIMENSION]): R = UNLOADED_RADIUS - tread radius, b = 0.7415 WIDTH, the
   sidewall's rim radius = RIM_RADIUS (set);
2. pressure = NOMPRES (set);
3. belt density rho = BELT_MASS / (2 pi R b d) (set);
4. k_theta from FREQ_WINDUP: the in-plane ring's n = 0 rotational mode on the fixed rim,
   sqrt(k_theta / mu) in the (rotation-invariant) inflated state (closed form, eq. 7);
5. the sidewall string length ls from VERTICAL_STIFFNESS, by a proxy: the ring's radial
   point-load stiffness at zero load in the inflated state (chords' pretension at the
   equilibrium's T, k_r the sidewall's at NOMPRES),
   :func:`tyremjc.theory.ring.static_point_response`; ls moves k_r and T together, so
   that k_r keeps following the pressure (bracketed root);
6. k_w and k_phi from FREQ_LAT and FREQ_YAW: the out-of-plane ring's n = 0 lateral mode
   and n = 1 (yaw / camber: the tilt, not exactly rigid in the flexible ring) at the
   equilibrium's T with the follower
   (:func:`tyremjc.theory.out_of_plane_ring.out_of_plane_modes`; bracketed roots, swept
   until both hold).

The targets that need the rig (LATERAL/LONGITUDINAL/YAW_STIFFNESS on the plate, slip
stiffness, rolling resistance at LONGVL) are refused with the reason. Each target reports
its residual (model / file - 1) and whether its parameter sits on a bound.
"""

from __future__ import annotations

import dataclasses
import math
import time
from collections.abc import Callable
from typing import Any

import scipy.optimize

from tyremjc.sim.tyre_file import STRING_LENGTH_RATIO
from tyremjc.sim.tyre_file import TyreFile
from tyremjc.theory import out_of_plane_ring
from tyremjc.theory import ring
from tyremjc.theory import sidewall
from tyremjc.theory.tir import TirFile
from tyremjc.theory.tir import TirKeyError
from tyremjc.theory.tyre_size import BELT_WIDTH_FRACTION

__all__ = [
    "OUT_OF_PLANE_BOUNDS",
    "TWIST_SATURATION",
    "Calibration",
    "Check",
    "Refused",
    "Target",
    "bound_reason",
    "calibrate_from_tir",
    "fit_out_of_plane_modes",
    "model_values",
    "saturated_twist",
]

#: The targets refused (they need the rig), with the reason.
RIG_TARGETS = {
    "lateral_stiffness_n_per_m": "needs the loaded plate contact at FNOMIN (the rig: tyremjc "
    "stiffness --contact plate); not in the quick calibration",
    "longitudinal_stiffness_n_per_m": "needs the loaded plate contact at FNOMIN (the rig)",
    "yaw_stiffness_nm_per_rad": "needs the loaded plate contact at FNOMIN (the rig)",
    "longitudinal_slip_stiffness_n": "needs the rolling rig with the brush tread (tyremjc "
    "slip-curve); not in the quick calibration",
    "rolling_resistance_n": "needs the rolling rig at LONGVL (tyremjc roll); not in the quick "
    "calibration",
}
_TOL = 1e-10
#: The bounds of the out-of-plane sidewall's fit: k_w [N/m^2] and k_phi [N m/rad per m].
OUT_OF_PLANE_BOUNDS = {
    "lateral_sidewall_stiffness": (1e2, 1e9),
    "twist_sidewall_stiffness": (1e0, 1e8),
}
#: How far below the locked twist's n = 1 mode a saturated k_phi leaves it [-].
TWIST_SATURATION = 1e-3


@dataclasses.dataclass(frozen=True, kw_only=True)
class Target:
    """One calibration target.

    Attributes:
        name: The file's quantity, e.g. ``freq_lat_hz`` [-].
        unit: Its unit [-].
        tir: The file's value [unit].
        model: The calibrated model's value [unit].
        residual: model / tir - 1 [-].
        parameter: The tyre-file parameter set or fitted, ``section.key`` [-].
        value: Its calibrated value [SI].
        on_bound: Whether the parameter sits on its bound (the target then is not met) [-].
        method: How the model's value is computed [-].
        bound_reason: Why the target is not met where ``on_bound``, "" otherwise [-].
    """

    name: str
    unit: str
    tir: float
    model: float
    residual: float
    parameter: str
    value: float
    on_bound: bool
    method: str
    bound_reason: str = ""


@dataclasses.dataclass(frozen=True, kw_only=True)
class Refused:
    """A target not calibrated, and why.

    Attributes:
        name: The file's quantity [-].
        tir: The file's value, None if the file does not have it [SI].
        reason: Why it is not calibrated [-].
    """

    name: str
    tir: float | None
    reason: str


@dataclasses.dataclass(frozen=True, kw_only=True)
class Check:
    """A file quantity measured on the calibrated tyre but not fitted (``calibrate --rig``).

    Attributes:
        name: The file's quantity [-].
        unit: Its unit [-].
        tir: The file's value [unit].
        model: The calibrated tyre's value on the rig [unit].
        ratio: model / tir [-].
        note: What the rig measures, and how it relates to what was fitted [-].
    """

    name: str
    unit: str
    tir: float
    model: float
    ratio: float
    note: str


@dataclasses.dataclass(frozen=True, kw_only=True)
class Calibration:
    """The calibrated tyre and the report.

    Attributes:
        tyre: The calibrated tyre file.
        targets: The targets met (or on a bound), in order.
        refused: The targets refused or missing from the file.
        wall_time_s: Wall time of the calibration [s].
        m: The belt elements recorded for the model (the targets are the continuous ring's,
            independent of m; the rig's with ``--rig``) [-].
        rig: The rig runs' settings with ``--rig`` (:mod:`tyremjc.sim.tir_rig_calibration`),
            None without [SI].
        checks: File quantities measured on the calibrated tyre's rig, not fitted (with
            ``--rig``: the loaded vertical plate beside the fitted proxy) [-].
    """

    tyre: TyreFile
    targets: tuple[Target, ...]
    refused: tuple[Refused, ...]
    wall_time_s: float
    m: int
    rig: dict[str, Any] | None = None
    checks: tuple[Check, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready: ``targets``, ``refused``, ``on_bound``, ``wall_time_s``, ``m``.

        With ``--rig`` also ``rig`` (the runs' settings) and ``checks``.
        """
        out = {
            "targets": [dataclasses.asdict(t) for t in self.targets],
            "refused": [dataclasses.asdict(r) for r in self.refused],
            "on_bound": [t.parameter for t in self.targets if t.on_bound],
            "max_abs_residual": max((abs(t.residual) for t in self.targets), default=0.0),
            "wall_time_s": self.wall_time_s,
            "m": self.m,
        }
        if self.rig is not None:
            out["rig"] = self.rig
            out["checks"] = [dataclasses.asdict(c) for c in self.checks]
        return out


def model_values(tyre: TyreFile) -> dict[str, float]:
    """The theory's values of the quick targets for a tyre file (SI, Hz)."""
    params = tyre.model_params()
    state = tyre.inflated_state()
    g = ring.static_point_response(
        params, 0.0, direction="radial", pretension="chords", tension=state.tension
    )
    oop = out_of_plane_ring.out_of_plane_modes(params, 1, tension=state.tension, follower=True)
    freq = oop.freq_hz
    return {
        "unloaded_radius_m": params.radius + tyre.tread.radius,
        "rim_radius_m": tyre.sidewall.rim_radius,
        "width_m": params.width / BELT_WIDTH_FRACTION,
        "nompres_pa": params.pressure,
        "belt_mass_kg": params.mass_per_length * params.circumference,
        "freq_windup_hz": math.sqrt(params.tangential_stiffness / params.mass_per_length)
        / (2 * math.pi),
        "vertical_stiffness_n_per_m": 1.0 / g.point_compliance,
        "freq_lat_hz": float(freq[0, 0]),
        "freq_yaw_hz": float(freq[1, 0]),
    }


_UNITS = {
    "unloaded_radius_m": "m",
    "rim_radius_m": "m",
    "width_m": "m",
    "nompres_pa": "Pa",
    "belt_mass_kg": "kg",
    "freq_windup_hz": "Hz",
    "vertical_stiffness_n_per_m": "N/m",
    "freq_lat_hz": "Hz",
    "freq_yaw_hz": "Hz",
}
_METHODS = {
    "unloaded_radius_m": "set: R = UNLOADED_RADIUS - tread radius",
    "rim_radius_m": "set: the sidewall's rim radius",
    "width_m": "set: b = 0.7415 WIDTH",
    "nompres_pa": "set: pressure = NOMPRES",
    "belt_mass_kg": "set: rho = BELT_MASS / (2 pi R b d)",
    "freq_windup_hz": "in-plane ring n = 0 rotation on the fixed rim, sqrt(k_theta / mu)",
    "vertical_stiffness_n_per_m": "ring radial point-load stiffness at zero load, inflated "
    "state (chords at the equilibrium's T, k_r the sidewall's), fitted by the string length: "
    "a proxy for the file's loaded plate stiffness (docs/parameters.md: the rig's plate "
    "stiffness at 4 kN was 1.49 times it for Table 1)",
    "freq_lat_hz": "out-of-plane ring n = 0 lateral mode (equilibrium T, follower)",
    "freq_yaw_hz": "out-of-plane ring n = 1 (rigid tilt / yaw) mode (equilibrium T, follower)",
}


def _get(tir: TirFile, name: str, refused: list[Refused]) -> float | None:
    try:
        return float(getattr(tir, name))
    except TirKeyError as e:
        refused.append(Refused(name=name, tir=None, reason=f"not in the file: {e}"))
        return None


def _root(
    fn: Callable[[float], float], low: float, high: float, *, log: bool = True
) -> tuple[float, bool]:
    """The root of fn in [low, high] (bracketed), or the better bound and True."""
    a, b = (math.log(low), math.log(high)) if log else (low, high)
    wrap = (lambda x: fn(math.exp(x))) if log else fn
    fa, fb = wrap(a), wrap(b)
    if fa * fb > 0:
        return (low if abs(fa) < abs(fb) else high), True
    x = scipy.optimize.brentq(wrap, a, b, xtol=1e-14, rtol=1e-14)
    return (math.exp(x) if log else x), False


def _with(tyre: TyreFile, section: str, **changes: float) -> TyreFile:
    if section == "params":
        return dataclasses.replace(tyre, params=tyre.params.replace(**changes))
    return dataclasses.replace(tyre, sidewall=dataclasses.replace(tyre.sidewall, **changes))


def _fit_string_length(tyre: TyreFile, target: float) -> tuple[TyreFile, bool]:
    distance = tyre.sidewall_geometry().deflated_distance
    high = distance * math.pi / 2 * (1 - 1e-6)
    # Shorter strings pull harder: below the length whose pull at L0 is the whole pressure
    # load P b there is no inflated equilibrium (the belt would not stretch).
    load = tyre.params.pressure * tyre.params.width

    def excess(ls: float) -> float:
        geometry = _with(tyre, "sidewall", string_length=ls).sidewall_geometry()
        return float(sidewall.sidewall_force(geometry, distance, tyre.params.pressure)) - load

    shortest = scipy.optimize.brentq(excess, distance * (1 + 1e-9), high, xtol=1e-15)
    low = shortest * (1 + 1e-6)

    def residual(ls: float) -> float:
        k = model_values(_with(tyre, "sidewall", string_length=ls))["vertical_stiffness_n_per_m"]
        return math.log(k / target)

    ls, on_bound = _root(residual, low, high)
    return _with(tyre, "sidewall", string_length=ls), on_bound


def fit_out_of_plane_modes(
    tyre: TyreFile, f_lat: float | None, f_yaw: float | None
) -> tuple[TyreFile, dict[str, bool]]:
    """k_w and k_phi fitted to FREQ_LAT and FREQ_YAW (step 6 of the module docstring).

    Args:
        tyre: The tyre file (its EI_y, GJ and inflated state are kept).
        f_lat: The n = 0 lateral mode [Hz], or None to keep k_w.
        f_yaw: The n = 1 tilt / yaw mode [Hz], or None to keep k_phi.

    Returns:
        The tyre with the two stiffnesses, and for each fitted one whether it sits on its
        bound (k_w in [1e2, 1e9] N/m^2, k_phi in [1, 1e8] N m/rad per m). Where FREQ_YAW is
        above what the belt reaches with the twist locked, k_phi is left saturated
        (:func:`saturated_twist`), not at 1e8, and flagged on its bound.
    """
    bounds = OUT_OF_PLANE_BOUNDS
    goals = {"lateral_sidewall_stiffness": ("freq_lat_hz", f_lat)}
    goals["twist_sidewall_stiffness"] = ("freq_yaw_hz", f_yaw)
    flags = {}
    for _ in range(50):
        before = tyre.params.out_of_plane
        for field, (name, goal) in goals.items():
            if goal is None:
                continue

            def residual(
                k: float, field: str = field, name: str = name, goal: float = goal, base=tyre
            ) -> float:
                return math.log(model_values(_with(base, "params", **{field: k}))[name] / goal)

            value, flags[field] = _root(residual, *bounds[field])
            tyre = _with(tyre, "params", **{field: value})
        after = tyre.params.out_of_plane
        if all(math.isclose(getattr(before, f), getattr(after, f), rel_tol=_TOL) for f in bounds):
            break
    high = bounds["twist_sidewall_stiffness"][1]
    k_phi = tyre.params.out_of_plane.twist_sidewall_stiffness
    if flags.get("twist_sidewall_stiffness") and k_phi >= high * (1 - 1e-12):
        tyre = saturated_twist(tyre)
    return tyre, flags


def saturated_twist(tyre: TyreFile) -> TyreFile:
    """k_phi lowered from its bound to where the n = 1 mode is TWIST_SATURATION below it.

    For a tyre whose k_phi sits on its upper bound (the twist locked, FREQ_YAW out of
    reach): the smallest k_phi whose n = 1 out-of-plane mode (the ring of
    :func:`model_values`) is (1 - TWIST_SATURATION) times the locked twist's. A stiffer
    twist moves the mode by less than that and only shortens the simulations' step (the
    twist hinge's own frequency; docs/calibration.md, section 3).
    """
    low, high = OUT_OF_PLANE_BOUNDS["twist_sidewall_stiffness"]
    locked = model_values(_with(tyre, "params", twist_sidewall_stiffness=high))["freq_yaw_hz"]
    goal = (1.0 - TWIST_SATURATION) * locked

    def residual(k: float) -> float:
        return math.log(model_values(_with(tyre, "params", twist_sidewall_stiffness=k))[
            "freq_yaw_hz"] / goal)  # fmt: skip

    if residual(low) >= 0:  # the mode does not need the twist at all
        return _with(tyre, "params", twist_sidewall_stiffness=low)
    value, _ = _root(residual, low, high)
    return _with(tyre, "params", twist_sidewall_stiffness=value)


def calibrate_from_tir(tir: TirFile, *, base: TyreFile | None = None, m: int = 64) -> Calibration:
    """Fits the tyre file to the ``.tir`` file's quick targets (see the module docstring).

    Args:
        tir: The property file.
        base: The tyre to start from (default :class:`TyreFile`: the inflated equilibrium);
            its pretension must be ``equilibrium`` (the targets are of that state).
        m: Belt elements recorded for the model [-].

    Returns:
        The calibrated tyre file and the report.

    Raises:
        ValueError: If the file lacks the geometry or the pressure, or ``base`` is not in
            the inflated equilibrium.
    """
    start = time.perf_counter()
    tyre = base or TyreFile()
    if not tyre.sidewall.radial_stiffness_follows_pressure:
        raise ValueError("calibrate needs the inflated equilibrium (k_r following pressure).")
    refused: list[Refused] = []
    try:
        r0, width, rim = tir.unloaded_radius_m, tir.width_m, tir.rim_radius_m
        pressure = tir.nompres_pa
    except TirKeyError as e:
        raise ValueError(f"calibrate needs the geometry and the pressure: {e}") from None
    radius = r0 - tyre.tread.radius
    tyre = dataclasses.replace(
        tyre,
        size=None,
        params=tyre.params.replace(
            radius=radius, width=BELT_WIDTH_FRACTION * width, pressure=pressure
        ),
        sidewall=dataclasses.replace(
            tyre.sidewall, rim_radius=rim, string_length=(radius - rim) * STRING_LENGTH_RATIO
        ),
    )
    goals = {"unloaded_radius_m": r0, "rim_radius_m": rim, "width_m": width}
    goals["nompres_pa"] = pressure
    parameters = {
        "unloaded_radius_m": "ring.radius",
        "rim_radius_m": "sidewall.rim_radius",
        "width_m": "ring.width",
        "nompres_pa": "ring.pressure",
    }
    bound: dict[str, bool] = {}
    mass = _get(tir, "belt_mass_kg", refused)
    if mass is not None:
        p = tyre.params
        tyre = _with(tyre, "params", density=mass / (p.circumference * p.area))
        goals["belt_mass_kg"], parameters["belt_mass_kg"] = mass, "ring.density"
    f_windup = _get(tir, "freq_windup_hz", refused)
    if f_windup is not None:
        k_theta = tyre.params.mass_per_length * (2 * math.pi * f_windup) ** 2
        tyre = _with(tyre, "params", tangential_stiffness=k_theta)
        goals["freq_windup_hz"], parameters["freq_windup_hz"] = (
            f_windup,
            "ring.tangential_stiffness",
        )
    k_z = _get(tir, "vertical_stiffness_n_per_m", refused)
    if k_z is not None:
        tyre, bound["sidewall.string_length"] = _fit_string_length(tyre, k_z)
        goals["vertical_stiffness_n_per_m"] = k_z
        parameters["vertical_stiffness_n_per_m"] = "sidewall.string_length"
    f_lat = _get(tir, "freq_lat_hz", refused)
    f_yaw = _get(tir, "freq_yaw_hz", refused)
    tyre, flags = fit_out_of_plane_modes(tyre, f_lat, f_yaw)
    for name, goal, field in (
        ("freq_lat_hz", f_lat, "lateral_sidewall_stiffness"),
        ("freq_yaw_hz", f_yaw, "twist_sidewall_stiffness"),
    ):
        if goal is not None:
            goals[name], parameters[name] = goal, f"out_of_plane.{field}"
            bound[parameters[name]] = flags[field]
    for name, reason in RIG_TARGETS.items():
        refused.append(Refused(name=name, tir=_rig_value(tir, name), reason=reason))
    return Calibration(
        tyre=tyre,
        targets=_targets(tyre, goals, parameters, bound),
        refused=tuple(refused),
        wall_time_s=time.perf_counter() - start,
        m=m,
    )


def _rig_value(tir: TirFile, name: str) -> float | None:
    return tir.optional(name) if hasattr(type(tir), name) else None


def bound_reason(tyre: TyreFile, parameter: str) -> str:
    """Why a quick target whose ``parameter`` sits on its bound is not met (one line)."""
    if parameter == "sidewall.string_length":
        distance = tyre.sidewall_geometry().deflated_distance
        if tyre.sidewall.string_length > 0.99 * distance * math.pi / 2:
            return (
                "the softest string sidewall (the semicircle, pi L0 / 2): the file's vertical "
                "stiffness is below what the string sidewall gives at this pressure"
            )
        return "the stiffest string sidewall with an inflated equilibrium (the belt stretched)"
    if parameter == "out_of_plane.twist_sidewall_stiffness":
        low, high = OUT_OF_PLANE_BOUNDS["twist_sidewall_stiffness"]
        if tyre.params.out_of_plane.twist_sidewall_stiffness <= low:
            return "the n = 1 mode is above FREQ_YAW with no twist stiffness at all"
        locked = model_values(_with(tyre, "params", twist_sidewall_stiffness=high))
        ei_y = tyre.model_params().out_of_plane.lateral_bending_stiffness
        return (
            f"FREQ_YAW out of reach: with the twist locked the belt's n = 1 mode is "
            f"{locked['freq_yaw_hz']:.4g} Hz at EI_y = {ei_y:.4g} N m^2 (one EI_y for the "
            f"patch and the tilt); k_phi left {TWIST_SATURATION:g} below it"
        )
    low, high = OUT_OF_PLANE_BOUNDS["lateral_sidewall_stiffness"]
    return f"k_w on its bound ({low:g} or {high:g} N/m^2)"


def _targets(
    tyre: TyreFile, goals: dict[str, float], parameters: dict[str, str], bound: dict[str, bool]
) -> tuple[Target, ...]:
    model = model_values(tyre)
    values = {"ring": tyre.params, "sidewall": tyre.sidewall}
    out = []
    for name, goal in goals.items():
        section, key = parameters[name].split(".")
        obj = tyre.params.out_of_plane if section == "out_of_plane" else values[section]
        on_bound = bound.get(parameters[name], False)
        out.append(
            Target(
                name=name,
                unit=_UNITS[name],
                tir=goal,
                model=model[name],
                residual=model[name] / goal - 1.0,
                parameter=parameters[name],
                value=float(getattr(obj, key)),
                on_bound=on_bound,
                method=_METHODS[name],
                bound_reason=bound_reason(tyre, parameters[name]) if on_bound else "",
            )
        )
    return tuple(out)
