r"""What a calibrated tyre would need to meet FREQ_LONG and the cornering stiffness too.

The tables of docs/calibration.md, section 3 (issue 26), for a tyre file calibrated from an
MF-Swift ``.tir`` file (one with FREQ_LONG, FREQ_LAT, FREQ_YAW and LATERAL_STIFFNESS):

* ``strings``: the sidewall string length ls, which sets k_r (the string sidewall at the
  tyre's pressure) and through it the belt's translation: for each length, k_r, the quick
  calibration's vertical proxy (the ring's zero-load point-load stiffness,
  :func:`tyremjc.sim.tir_calibration.model_values`) and FREQ_LONG on the ring
  (:func:`tyremjc.sim.tir_compare.freq_long_hz`, ``compare``'s); then the length at which
  the ring meets the file's FREQ_LONG, and the length of the section's own geometry (the
  circular arc from the rim to the belt that bulges by (WIDTH - RIM_WIDTH) / 2), with
  MuJoCo's FREQ_LONG and the loaded vertical plate at FNOMIN
  (:func:`tyremjc.sim.tir_rig_calibration.measure_vertical_plate`, ``calibrate --rig``'s
  check) at the tread's radial stiffness and at ``--soft-tread``;
* ``residual``: the string that meets FREQ_LONG on the ring (k_w and k_phi fitted to the
  modes again) with the tread's radial stiffness softened, a residual radial compliance at
  the contact in series with the belt (MF-Swift's residual vertical stiffness): for each
  ``brush_radial_stiffness``, the loaded vertical plate at FNOMIN, the axle's descent there
  (:func:`tyremjc.sim.stiffness.plate_vertical_brush`), and the cornering stiffness on
  ``compare``'s rig (alpha = -+0.1 deg); beside the file's descent at FNOMIN from its
  vertical law (:func:`file_deflection_m`);
* ``bending``: the belt's lateral bending stiffness EI_y scaled (the default E d b^3 / 12,
  whatever EI_y the tyre file holds), k_w and k_phi fitted again to FREQ_LAT and FREQ_YAW
  each time (:func:`tyremjc.sim.tir_calibration.fit_out_of_plane_modes`), then
  ``compare``'s lateral plate (C_Fy), its cornering stiffness and trail (the cornering rig
  at -+0.1 deg and 1 deg, ``--duration``, ``--window``).

Usage (from the repository root; the tyre file from ``tyremjc calibrate --tir FILE --out
tyre.toml --rig``)::

    PYTHONPATH=$PWD python scripts/tir_sensitivity.py --tir TASS_car205_60R15.tir \
        --params tno.toml [--only strings|residual|bending] [--json]

Measured for TNO's 205/60R15 (docs/calibration.md): 6 s for ``strings``, about 2 min
for ``residual``, 78 s for ``bending`` on two cores.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
import time

import numpy as np
import scipy.optimize

from tyremjc.sim import cornering
from tyremjc.sim import cornering_sweep
from tyremjc.sim import stiffness
from tyremjc.sim import tir_calibration
from tyremjc.sim import tir_compare
from tyremjc.sim import tir_rig_calibration
from tyremjc.sim import tir_rig_lateral
from tyremjc.sim.tyre_file import TyreFile
from tyremjc.sim.tyre_file import load_tyre_file
from tyremjc.theory.tir import TirFile
from tyremjc.theory.tir import read_tir

STRING_LENGTHS_M = (0.16, 0.14, 0.125)
EI_FACTORS = (1.0, 0.1, 0.06, 0.045, 0.03)
#: The tread's radial stiffness of the ``residual`` rows [N/m^2] (the default 5e7 first).
RESIDUAL_TREADS = (5e7, 1e7, 3e6, 1.3e6)


def _with_string(tyre: TyreFile, ls: float) -> TyreFile:
    return dataclasses.replace(tyre, sidewall=dataclasses.replace(tyre.sidewall, string_length=ls))


def section_string_length(tyre: TyreFile, tir: TirFile) -> float:
    """The circular arc from the rim to the belt (chord L0) bulging by (W - rim width) / 2 [m]."""
    chord = tyre.sidewall_geometry().deflated_distance
    sagitta = 0.5 * (float(tir.width_m) - tir.si("DIMENSION", "RIM_WIDTH"))
    radius = (chord * chord / 4 + sagitta * sagitta) / (2 * sagitta)
    return 2 * radius * math.asin(chord / (2 * radius))


def _string_row(tyre: TyreFile, ls: float, what: str) -> dict:
    trial = _with_string(tyre, ls)
    values = tir_calibration.model_values(trial)
    return {
        "what": what,
        "string_length_m": ls,
        "radial_stiffness_n_per_m2": trial.model_params().radial_stiffness,
        "vertical_proxy_n_per_m": values["vertical_stiffness_n_per_m"],
        "freq_long_ring_hz": tir_compare.freq_long_hz(trial),
    }


def freq_long_string_length(tyre: TyreFile, tir: TirFile) -> float:
    """The string length at which the ring's n = 1 translation is the file's FREQ_LONG [m].

    Raises:
        ValueError: No string the sidewall allows (shorter than the calibrated one) meets it.
    """
    goal = float(tir.freq_long_hz)
    low = 1.0001 * tyre.sidewall_geometry().deflated_distance
    return scipy.optimize.brentq(
        lambda x: tir_compare.freq_long_hz(_with_string(tyre, x)) - goal,
        1.1 * low, tyre.sidewall.string_length,
    )  # fmt: skip


def strings(tyre: TyreFile, tir: TirFile, *, m: int, soft_tread: float) -> list[dict]:
    """The ``strings`` table (the module docstring)."""
    rows = [_string_row(tyre, tyre.sidewall.string_length, "the calibration")]
    rows += [_string_row(tyre, ls, "") for ls in STRING_LENGTHS_M]
    try:
        ls = freq_long_string_length(tyre, tir)
        rows.append(_string_row(tyre, ls, "FREQ_LONG met on the ring"))
    except ValueError as e:  # no sign change inside the lengths the sidewall allows
        print(f"no string length meets FREQ_LONG on the ring: {e}", file=sys.stderr)
    section = section_string_length(tyre, tir)
    row = _string_row(tyre, section, "the section's arc")
    trial, _ = tir_calibration.fit_out_of_plane_modes(
        _with_string(tyre, section), tir.freq_lat_hz, tir.freq_yaw_hz
    )
    row["freq_long_mujoco_hz"] = tir_compare.mujoco_freq_long_hz(trial, m)
    for key, k in (
        ("vertical_plate_n_per_m", None),
        ("vertical_plate_soft_tread_n_per_m", soft_tread),
    ):
        loaded = trial
        if k is not None:
            tread = dataclasses.replace(trial.tread, brush_radial_stiffness=k)
            loaded = dataclasses.replace(trial, tread=tread)
        row[key] = tir_rig_calibration.measure_vertical_plate(loaded, tir, m=m)
    rows.append(row)
    return rows


def _vertical_coefficient(tir: TirFile, names: tuple[str, ...]) -> float:
    """A vertical-law coefficient wherever the file's MF version keeps it, else 0."""
    for section in ("VERTICAL", "LOADED_RADIUS_COEFFICIENTS"):
        for key in names:
            try:
                return tir.number(section, key)
            except KeyError:
                continue
    return 0.0


def file_deflection_m(tir: TirFile) -> float:
    """The file's tyre deflection at FNOMIN, zero speed and slip, NOMPRES [m].

    MF-Tyre / MF-Swift 6.x's vertical law F_z = (q_Fz1 x + q_Fz2 x^2) FNOMIN, x = rho / R0,
    with q_Fz1 = sqrt((C_z R0 / FNOMIN)^2 - 4 q_Fz2) (C_z = VERTICAL_STIFFNESS, the
    tangent stiffness at FNOMIN) unless the file gives a non-zero q_Fz1, solved for
    F_z = FNOMIN. q_Fz2 is ``[VERTICAL] Q_FZ2`` (MF 6.2) or ``[LOADED_RADIUS_COEFFICIENTS]
    QFZ2`` (MF 6.1), 0 where absent (the linear law).
    """
    q2 = _vertical_coefficient(tir, ("Q_FZ2", "QFZ2"))
    r0, c_z = tir.unloaded_radius_m, tir.vertical_stiffness_n_per_m
    q1 = _vertical_coefficient(tir, ("Q_FZ1", "QFZ1"))
    if q1 == 0:
        q1 = math.sqrt((c_z * r0 / tir.fnomin_n) ** 2 - 4.0 * q2)
    x = 1.0 / q1 if q2 == 0 else (math.sqrt(q1 * q1 + 4.0 * q2) - q1) / (2.0 * q2)
    return x * r0


def residual(tyre: TyreFile, tir: TirFile, *, m: int, duration: float, window: float) -> list[dict]:
    """The ``residual`` table (the module docstring)."""
    ls = freq_long_string_length(tyre, tir)
    base, _ = tir_calibration.fit_out_of_plane_modes(
        _with_string(tyre, ls), tir.freq_lat_hz, tir.freq_yaw_hz
    )
    rows = []
    for k in RESIDUAL_TREADS:
        trial = dataclasses.replace(
            base, tread=dataclasses.replace(base.tread, brush_radial_stiffness=k)
        )
        options = tir_compare.rig_options(trial, tir, m=m)
        k_z, descent = stiffness.plate_vertical_brush(
            trial.model_params(), load=options.load, tyre=options.tyre
        )
        c_fa = tir_rig_calibration.measure_cornering_stiffness(
            trial, tir, m=m, duration=duration, window=window
        )
        rows.append({
            "brush_radial_stiffness_n_per_m2": k,
            "string_length_m": ls,
            "vertical_plate_n_per_m": k_z,
            "descent_m": descent,
            "cornering_stiffness_n_per_rad": c_fa,
        })  # fmt: skip
        print(f"tread radial {k:g}: done", file=sys.stderr)
    return rows


def bending(tyre: TyreFile, tir: TirFile, *, m: int, duration: float, window: float) -> list[dict]:
    """The ``bending`` table (the module docstring)."""
    default = tir_rig_lateral.default_bending(tyre)
    rows = []
    for factor in EI_FACTORS:
        t0 = time.perf_counter()
        trial = dataclasses.replace(
            tyre, params=tyre.params.replace(lateral_bending_stiffness=factor * default)
        )
        trial, bound = tir_calibration.fit_out_of_plane_modes(
            trial, tir.freq_lat_hz, tir.freq_yaw_hz
        )
        oop = trial.model_params().out_of_plane
        values = tir_calibration.model_values(trial)
        options = tir_compare.rig_options(trial, tir, m=m, duration=duration, window=window)
        c_y = cornering.plate_lateral_stiffness(trial.model_params(), options)
        curve = cornering_sweep.cornering_curve(
            trial.model_params(), options, slip_angles_deg=np.array([1.0])
        ).summary()
        c_fa = curve["cornering_stiffness_n_per_rad"]
        rows.append({
            "ei_factor": factor,
            "lateral_bending_stiffness_n_m2": factor * default,
            "lateral_sidewall_stiffness_n_per_m2": oop.lateral_sidewall_stiffness,
            "twist_sidewall_stiffness": oop.twist_sidewall_stiffness,
            "twist_on_bound": bound.get("twist_sidewall_stiffness", False),
            "freq_yaw_hz": values["freq_yaw_hz"],
            "lateral_stiffness_n_per_m": c_y["lateral_stiffness_n_per_m"],
            "cornering_stiffness_n_per_rad": abs(c_fa),
            "trail_m": curve["aligning_stiffness_nm_per_rad"] / c_fa,
            "wall_time_s": time.perf_counter() - t0,
        })  # fmt: skip
        print(f"EI_y x {factor:g}: done in {rows[-1]['wall_time_s']:.1f} s", file=sys.stderr)
    return rows


def _print(name: str, rows: list[dict], tir: TirFile) -> None:
    print(f"\n{name}")
    keys = list(rows[0]) if name != "strings" else list(rows[-1])
    print(" | ".join(keys))
    for row in rows:
        print(" | ".join(_fmt(row.get(k)) for k in keys))
    if name == "bending":
        print(
            f"file: LATERAL_STIFFNESS {tir.lateral_stiffness_n_per_m:.6g} N/m, FREQ_YAW "
            f"{tir.freq_yaw_hz:g} Hz"
        )
    elif name == "residual":
        print(
            f"file: VERTICAL_STIFFNESS {tir.vertical_stiffness_n_per_m:.6g} N/m, descent at "
            f"FNOMIN {file_deflection_m(tir):.5g} m"
        )
    else:
        print(f"file: VERTICAL_STIFFNESS {tir.vertical_stiffness_n_per_m:.6g} N/m, FREQ_LONG "
              f"{tir.freq_long_hz:g} Hz")  # fmt: skip


def _fmt(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.5g}"
    return str(value)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tir", required=True, help="an MF-Swift .tir file")
    parser.add_argument("--params", required=True, help="the tyre file calibrated from it")
    parser.add_argument("--only", choices=("strings", "residual", "bending"))
    parser.add_argument("-m", "--m", type=int, default=64, help="belt elements (default 64)")
    parser.add_argument("--duration", type=float, default=1.2, help="cornering runs [s]")
    parser.add_argument("--window", type=float, default=0.3, help="their window [s]")
    soft = "a softer brush_radial_stiffness for the section's arc [N/m^2] (default 1e7)"
    parser.add_argument("--soft-tread", type=float, default=1e7, help=soft)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    tir, tyre = read_tir(args.tir), load_tyre_file(args.params)
    out = {}
    if args.only in (None, "strings"):
        out["strings"] = strings(tyre, tir, m=args.m, soft_tread=args.soft_tread)
    if args.only in (None, "residual"):
        out["residual"] = residual(tyre, tir, m=args.m, duration=args.duration, window=args.window)
    if args.only in (None, "bending"):
        out["bending"] = bending(tyre, tir, m=args.m, duration=args.duration, window=args.window)
    if args.json:
        print(json.dumps(out, indent=1))
    else:
        for name, rows in out.items():
            _print(name, rows, tir)
    return 0


if __name__ == "__main__":
    sys.exit(main())
