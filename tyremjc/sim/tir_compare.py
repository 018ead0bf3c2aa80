"""The flexible tyre's predictions against a ``.tir`` file: the quantities calibration left out.

:func:`compare_with_tir` puts a tyre file (:mod:`tyremjc.sim.tyre_file`, e.g. written by
``tyremjc calibrate``) on the rigs at the file's FNOMIN (and LONGVL; the tyre file's pressure,
NOMPRES after a calibration), on the 3-D belt, and sets each result beside the file's:

==================================== ======================================================
quantity                             model (rig or theory)          / file (MF, [STRUCTURAL])
==================================== ======================================================
``freq_long_hz``                     in-plane ring n = 1, lower root (rim fixed: the
                                     belt's translation, MF-Swift's FREQ_LONG), in the
                                     tyre's pretension state        / FREQ_LONG
``longitudinal_stiffness_n_per_m``   plate moved along x at FNOMIN  / LONGITUDINAL_STIFFNESS
``cornering_stiffness_n_per_rad``    cornering rig, -dFy/dalpha      / |Kya| (4.E25)
``camber_stiffness_n_per_rad``       cornering rig, -dFy/dgamma      / |Kyg0| (4.E30)
``pneumatic_trail_m``                C_Ma / C_Fa at alpha = 0        / t at alpha = 0 (4.E33)
``relaxation_length_longitudinal_m`` Kxk / c_x (both the model's)   / Kxk / c_x (MF 6.x)
``relaxation_length_lateral_m``      C_Fa / C_Fy (both the model's) / Kya / c_y (MF 6.x)
``peak_fy_ratio``                    max |Fy| / Fz over the sweep   / over |alpha| <= 0.5 rad
``lateral_stiffness_n_per_m``        plate moved sideways at FNOMIN / LATERAL_STIFFNESS
``yaw_stiffness_nm_per_rad``         plate turned about z at FNOMIN / YAW_STIFFNESS
==================================== ======================================================

The two plate stiffnesses are predictions where the calibration did not use them: ``calibrate
--rig`` fits LATERAL_STIFFNESS (by the belt's EI_y where the file has FREQ_LAT or FREQ_YAW,
unless ``--keep-bending``; by k_w where it has neither), YAW_STIFFNESS never; the lateral
one is the C_Fy of the lateral relaxation length.

The relaxation lengths are MF 6.x's definition on both sides (Besselink et al. 2010, eqs.
17-19): slip stiffness over the carcass stiffness at the contact, the model's from its own
rigs (the slip stiffness of the cornering rig at alpha = 0, the plate stiffnesses), not from
a transient. A file without [STRUCTURAL] stiffnesses gives its relaxation lengths from its
PTX1-3, PTY1-2 coefficients instead (the MF 5.2 forms, which MF 6.x files keep:
:meth:`tyremjc.theory.magic_formula.MagicFormula.relaxation_lengths`; the quantity's
``note`` says which); the model's lateral one is checked against its step steer in
docs/cornering.md. Magnitudes are compared (the file's Kya is negative in ISO W); ``signs_agree``
says whether dFy/dalpha, dFy/dgamma and the trail have the file's signs (ISO 8855 and
TYDEX/ISO W agree for these). A quantity the file lacks has ``tir`` None and the reader's
reason. The curves Fx(kappa), Fy(alpha), Mz(alpha) of the rigs come with the MF's at the same
points (:mod:`tyremjc.viz.compare_charts` draws them).
"""

from __future__ import annotations

import dataclasses
import math
import time
from typing import Any

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.sim import cornering
from tyremjc.sim import cornering_sweep
from tyremjc.sim import stiffness
from tyremjc.sim.roll_options import RollOptions
from tyremjc.sim.tyre_file import TyreFile
from tyremjc.theory import inflated_state
from tyremjc.theory import ring
from tyremjc.theory.magic_formula import MagicFormula
from tyremjc.theory.magic_formula import steady_state
from tyremjc.theory.tir import TirFile
from tyremjc.theory.tir import TirKeyError

__all__ = [
    "ALPHAS_DEG",
    "CAMBERS_DEG",
    "QUANTITIES",
    "SLIPS",
    "Comparison",
    "check_file_side",
    "compare_with_tir",
    "file_values",
    "freq_long_hz",
    "mujoco_freq_long_hz",
    "rig_options",
    "rig_runs",
    "slip_stiffness",
]

#: The quantities, in order: (name, unit).
QUANTITIES = (
    ("freq_long_hz", "Hz"),
    ("longitudinal_stiffness_n_per_m", "N/m"),
    ("cornering_stiffness_n_per_rad", "N/rad"),
    ("camber_stiffness_n_per_rad", "N/rad"),
    ("pneumatic_trail_m", "m"),
    ("relaxation_length_longitudinal_m", "m"),
    ("relaxation_length_lateral_m", "m"),
    ("peak_fy_ratio", "-"),
    ("lateral_stiffness_n_per_m", "N/m"),
    ("yaw_stiffness_nm_per_rad", "N m/rad"),
)
#: Slip angles of the Fy(alpha), Mz(alpha) curve [deg] (plus -+0.1 deg for C_Fa, C_Ma).
ALPHAS_DEG = (1.0, 2.0, 4.0, 6.0, 8.0, 11.0, 15.0)
#: Camber of the camber sweep [deg] (plus -+0.5 deg for the camber stiffness).
CAMBERS_DEG = (2.0,)
#: Slip ratios of the Fx(kappa) curve at alpha = 0 [-]; -+0.005 give the slip stiffness.
SLIPS = (-0.15, -0.08, -0.04, -0.015, -0.005, 0.005, 0.015, 0.04, 0.08, 0.15)
SLIP_STEP = 0.005
#: Simulated time of each plate test [s]: stiffness.plate_longitudinal's settle, ramp and
#: hold; cornering.plate_lateral_stiffness's settle and push (2e-4 m at 1 mm/s).
PLATE_LONGITUDINAL_S = 0.25 + 0.15 + 0.1
PLATE_LATERAL_S = 0.25 + 0.2
#: cornering.plate_yaw_stiffness's settle and turn (2.5e-4 rad at 1.25e-3 rad/s) [s].
PLATE_YAW_S = 0.25 + 0.2


def rig_options(
    tyre: TyreFile, tir: TirFile, *, m: int, duration: float = 0.4, window: float = 0.2
) -> RollOptions:
    """The rig at FNOMIN and LONGVL (60 km/h without one): the tyre file's, 3-D, m elements."""
    try:
        speed = tir.longvl_mps
    except TirKeyError:
        speed = 60 / 3.6
    options = tyre.roll_options(speed=speed, load=_fnomin(tir), duration=duration, window=window)
    return options.with_tyre(m=m, dims=3)


def check_file_side(tir: TirFile, *, what: str = "compare") -> None:
    """The file's MF and its steady state evaluate (a ValueError naming what is missing)."""
    try:
        steady_state(MagicFormula.from_tir(tir))
    except TirKeyError as e:
        raise ValueError(f"{e} ({what} evaluates the file's Magic Formula)") from None
    _fnomin(tir)


def _fnomin(tir: TirFile) -> float:
    try:
        return tir.fnomin_n
    except TirKeyError as e:
        raise ValueError(f"{e} (compare runs the rigs at FNOMIN)") from None


def rig_runs(options: RollOptions) -> float:
    """The rig runs of :func:`compare_with_tir`, in units of ``options.duration`` [-]."""
    sweeps = len(ALPHAS_DEG) + 2 + len(CAMBERS_DEG) + 2 + 1 + len(SLIPS)
    return sweeps + (PLATE_LONGITUDINAL_S + PLATE_LATERAL_S + PLATE_YAW_S) / options.duration


def freq_long_hz(tyre: TyreFile) -> float:
    """The in-plane ring's n = 1 lower root in the tyre's pretension state [Hz].

    On the fixed rim this is the belt's translation (A = -B: the rigid ring's fore/aft and
    vertical mode, MF-Swift's FREQ_LONG); ``equilibrium`` takes the inflated state of the
    tyre's own sidewall, ``none`` no pretension, the others N = P b.
    """
    params, state = tyre.model_params(), tyre.pretension.value
    if state == "equilibrium":
        params = inflated_state.equilibrium_ring_params(params, tyre.sidewall_geometry())
    elif state == "none":
        params = params.replace(pressure=0.0)
    return float(ring.ring_modes(params, 1).freq_hz[1, 0])


def mujoco_freq_long_hz(tyre: TyreFile, m: int) -> float:
    """The MuJoCo belt's n = 1 translation on the fixed rim (in plane, ``exact``) [Hz].

    The same pretension and sidewall as :func:`freq_long_hz`; ``equilibrium`` adds the
    sidewall preload's central-force stiffness on the tangential slides, which the ring of
    eq. 3 does not have (docs/calibration.md).
    """
    from tyremjc.analysis import modal
    from tyremjc.model.tyre import build_model

    config = tyre.model_config(m=m, rim="fixed", scene=False, formulation="exact")
    params = tyre.model_params()
    model = build_model(params, config)
    table = modal.modal_analysis(model, params, config, method="inverse").table
    rows = [r for r in table.to_records() if r["n"] == 1 and r["group"] == "radial"]
    return float(rows[0]["freq_hz"])


@dataclasses.dataclass(frozen=True)
class Comparison:
    """The comparison's record (:meth:`to_dict` is ``tyremjc compare --json``).

    Attributes:
        quantities: One dict per :data:`QUANTITIES`: ``name``, ``unit``, ``model``, ``tir``,
            ``ratio`` (model / tir, None without both), ``note`` [SI].
        curves: The rig's and the MF's Fx(kappa), Fy(alpha), Mz(alpha) [SI, ISO 8855].
        conditions: Load, speed, pressure, m, pretension, duration of the rig runs [SI].
        wall_time_s: Wall-clock time of the whole comparison [s].
    """

    quantities: list[dict[str, Any]]
    curves: dict[str, Any]
    conditions: dict[str, Any]
    wall_time_s: float

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready values."""
        return {
            "quantities": self.quantities,
            "curves": self.curves,
            "conditions": self.conditions,
            "wall_time_s": self.wall_time_s,
        }


def file_values(tir: TirFile, mf: MagicFormula) -> dict[str, tuple[float | None, str]]:
    """(value, note) of each quantity from the file; None with the reason where it lacks it.

    Keys starting with ``_`` are the signed Kya, Kyg0 and Kxk (for the signs and the record).
    """
    ss = steady_state(mf)
    out: dict[str, tuple[float | None, str]] = {}
    for name, attr in (
        ("freq_long_hz", "freq_long_hz"),
        ("longitudinal_stiffness_n_per_m", "longitudinal_stiffness_n_per_m"),
        ("lateral_stiffness_n_per_m", "lateral_stiffness_n_per_m"),
        ("yaw_stiffness_nm_per_rad", "yaw_stiffness_nm_per_rad"),
    ):
        try:
            out[name] = (float(getattr(tir, attr)), "[STRUCTURAL]")
        except TirKeyError as e:
            out[name] = (None, str(e))
    out["cornering_stiffness_n_per_rad"] = (abs(ss.kya_n_per_rad), "|Kya| (4.E25)")
    out["camber_stiffness_n_per_rad"] = (abs(ss.kyg0_n_per_rad), "|Kyg0| (4.E30)")
    out["pneumatic_trail_m"] = (ss.trail_m, "t at alpha = 0 (4.E33)")
    for name, value in (
        ("relaxation_length_longitudinal_m", ss.sigma_kappa_m),
        ("relaxation_length_lateral_m", ss.sigma_alpha_m),
    ):
        out[name] = (value, ss.relaxation_method)
    out["peak_fy_ratio"] = (ss.peak_fy_ratio, "max |Fy0| / Fz, |alpha| <= 0.5 rad")
    out["_kya"], out["_kyg0"] = (ss.kya_n_per_rad, ""), (ss.kyg0_n_per_rad, "")
    out["_kxk"] = (ss.kxk_n, "")
    return out


def _run_rigs(params: TyreParams, options: RollOptions, workers: int | None) -> dict[str, Any]:
    """The rig runs: slip-angle and camber sweeps, Fx(kappa) at alpha = 0, the three plates."""
    alpha = cornering_sweep.cornering_curve(
        params, options, slip_angles_deg=np.array(ALPHAS_DEG), workers=workers
    ).summary()
    camber = cornering_sweep.cornering_curve(
        params, options, cambers_deg=np.array(CAMBERS_DEG), workers=workers
    ).summary()
    slip = cornering_sweep.combined_slip(
        params, options, np.array([0.0]), np.array(SLIPS), workers=workers
    )
    longitudinal = stiffness.plate_longitudinal(params, load=options.load, tyre=options.tyre)
    lateral = cornering.plate_lateral_stiffness(params, options)
    yaw = cornering.plate_yaw_stiffness(params, options)
    return {
        "alpha": alpha, "camber": camber, "slip": slip, "cx": longitudinal, "cy": lateral,
        "cmz": yaw,
    }  # fmt: skip


def slip_stiffness(slip: dict[str, Any]) -> float:
    """Kxk = dFx/dkappa at alpha = 0 by central difference at -+:data:`SLIP_STEP` [N].

    ``slip`` is a :func:`~tyremjc.sim.cornering_sweep.combined_slip` grid whose first row
    is alpha = 0 and whose slips hold -+:data:`SLIP_STEP`.
    """
    fx = dict(zip(slip["slip_ratio"], slip["fx_n"][0], strict=True))
    if -SLIP_STEP not in fx or SLIP_STEP not in fx:
        raise ValueError(f"the slips must hold -+{SLIP_STEP} (the slip stiffness), got {list(fx)}.")
    return float((fx[SLIP_STEP] - fx[-SLIP_STEP]) / (2 * SLIP_STEP))


def _model_values(tyre: TyreFile, rigs: dict[str, Any]) -> dict[str, tuple[float, str]]:
    """(value, how) of each quantity on the model side."""
    alpha, slip = rigs["alpha"], rigs["slip"]
    c_fa = alpha["cornering_stiffness_n_per_rad"]
    kxk = slip_stiffness(slip)
    c_x = rigs["cx"].stiffness
    c_y = rigs["cy"]["lateral_stiffness_n_per_m"]
    fy, fz = np.abs(alpha["fy_n"]), np.array(alpha["fz_n"])
    peak = int(np.argmax(fy))
    angles = alpha["slip_angle_deg"]
    return {
        "freq_long_hz": (freq_long_hz(tyre), "in-plane ring n = 1 lower root, rim fixed"),
        "longitudinal_stiffness_n_per_m": (c_x, "plate moved along x at FNOMIN"),
        "cornering_stiffness_n_per_rad": (abs(c_fa), "-dFy/dalpha, -+0.1 deg"),
        "camber_stiffness_n_per_rad": (
            abs(rigs["camber"]["camber_stiffness_n_per_rad"]),
            "-dFy/dgamma, -+0.5 deg",
        ),
        "pneumatic_trail_m": (alpha["aligning_stiffness_nm_per_rad"] / c_fa, "C_Ma / C_Fa"),
        "relaxation_length_longitudinal_m": (
            abs(kxk) / c_x,
            f"Kxk / c_x = {kxk:.6g} N / {c_x:.6g} N/m (MF 6.x definition)",
        ),
        "relaxation_length_lateral_m": (
            abs(c_fa) / c_y,
            f"C_Fa / C_Fy = {c_fa:.6g} N/rad / {c_y:.6g} N/m (MF 6.x definition)",
        ),
        "peak_fy_ratio": (
            float(fy[peak] / fz[peak]),
            f"max over alpha = {angles} deg (at {angles[peak]:g} deg)",
        ),
        "lateral_stiffness_n_per_m": (c_y, "plate moved sideways at FNOMIN"),
        "yaw_stiffness_nm_per_rad": (
            rigs["cmz"]["yaw_stiffness_nm_per_rad"],
            "plate turned about z through the contact centre at FNOMIN",
        ),
        "_kxk": (kxk, ""),
    }


def _signs(rigs: dict[str, Any], files: dict[str, Any]) -> dict[str, bool]:
    """Whether the model's dFy/dalpha, dFy/dgamma and trail have the file's signs."""
    alpha = rigs["alpha"]
    return {
        "cornering_stiffness_n_per_rad": (-alpha["cornering_stiffness_n_per_rad"] < 0)
        == (files["_kya"][0] < 0),
        "camber_stiffness_n_per_rad": (-rigs["camber"]["camber_stiffness_n_per_rad"] < 0)
        == (files["_kyg0"][0] < 0),
        "pneumatic_trail_m": (alpha["aligning_stiffness_nm_per_rad"] > 0)
        == (files["pneumatic_trail_m"][0] > 0),
    }


def _curves(mf: MagicFormula, rigs: dict[str, Any]) -> dict[str, Any]:
    """The rig's curves and the MF's at the same points (ISO 8855 signs)."""
    alpha, slip = rigs["alpha"], rigs["slip"]
    a = np.radians(alpha["slip_angle_deg"])
    kappa = np.array(slip["slip_ratio"])
    mz = mf.mz0(a)[0]
    return {
        "slip_angle_deg": alpha["slip_angle_deg"],
        "fy_n": alpha["fy_n"],
        "mz_nm": alpha["mz_nm"],
        "fz_n": alpha["fz_n"],
        "mf_fy_n": np.asarray(mf.fy0(a), dtype=float).tolist(),
        "mf_mz_nm": np.asarray(mz, dtype=float).tolist(),
        "slip_ratio": slip["slip_ratio"],
        "fx_n": slip["fx_n"][0],
        "mf_fx_n": np.asarray(mf.fx0(kappa), dtype=float).tolist(),
        "steady": [*alpha["steady"], *slip["steady"][0]],
    }


def compare_with_tir(
    tyre: TyreFile,
    tir: TirFile,
    *,
    m: int = 64,
    duration: float = 0.4,
    window: float = 0.2,
    workers: int | None = None,
) -> Comparison:
    """The model's predictions beside the file's (the module docstring).

    Args:
        tyre: The tyre file (its tread, pretension, sidewall, rubber).
        tir: The property file.
        m: Belt elements [-], >= 64 (the rig's).
        duration: Simulated time of each sweep point [s].
        window: Averaging window of each sweep point [s].
        workers: Processes of the sweeps (default the local cores).
    """
    start = time.perf_counter()
    mf = MagicFormula.from_tir(tir)
    files = file_values(tir, mf)
    options = rig_options(tyre, tir, m=m, duration=duration, window=window)
    params = tyre.model_params()
    rigs = _run_rigs(params, options, workers)
    model = _model_values(tyre, rigs)
    signs = _signs(rigs, files)
    quantities = []
    for name, unit in QUANTITIES:
        value, how = model[name]
        ref, where = files[name]
        item = {"name": name, "unit": unit, "model": float(value), "tir": ref}
        item["ratio"] = None if ref is None or ref == 0 else float(value / ref)
        item["note"] = f"model: {how}; tir: {where}"
        if name in signs:
            item["signs_agree"] = signs[name]
        quantities.append(item)
    conditions = {
        "fz_n": options.load,
        "speed_mps": options.speed,
        "pressure_pa": params.pressure,
        "tir_nompres_pa": mf.p0,
        "m": m,
        "dims": 3,
        "pretension": tyre.pretension.value,
        "formulation": str(options.tyre.formulation),
        "duration_s": duration,
        "window_s": window,
        "slip_stiffness_n": model["_kxk"][0],
        "tir_slip_stiffness_n": files["_kxk"][0],
        "freq_long_mujoco_hz": mujoco_freq_long_hz(tyre, m),
        "convention": cornering.CONVENTION,
    }
    return Comparison(
        quantities=quantities,
        curves=_curves(mf, rigs),
        conditions=conditions,
        wall_time_s=time.perf_counter() - start,
    )


def mismatch_notes(tyre: TyreFile, tir: TirFile) -> list[str]:
    """Notes where the tyre is not the file's: outer radius (1 %), pressure (NOMPRES)."""
    notes = []
    outer = tyre.params.radius + tyre.tread.radius
    r0 = tir.optional("unloaded_radius_m")
    if r0 is not None and not math.isclose(outer, r0, rel_tol=1e-2):
        notes.append(
            f"the tyre's outer radius {outer:.4g} m is not the file's UNLOADED_RADIUS "
            f"{r0:.4g} m: is it calibrated to this file (tyremjc calibrate --tir FILE)?"
        )
    p0 = tir.optional("nompres_pa")
    if p0 is not None and not math.isclose(tyre.params.pressure, p0, rel_tol=1e-6):
        notes.append(
            f"the tyre's pressure {tyre.params.pressure:g} Pa is not the file's NOMPRES "
            f"{p0:g} Pa: the rigs run at the tyre's, the MF at NOMPRES."
        )
    return notes
