"""String sidewall force and stiffness curves (paper fig. 11 and fig. 12(a), static part).

For the pressures 0.75, 0.875, 1, 1.125 and 1.25 times Table 1's P0 (165 ... 275 kPa) this
plots the radial force per circumferential length of all sidewalls (n_s F, eq. B6)
against the radial belt displacement u = L - L0, with its polynomial fit dashed (fig. 11),
and the linear radial stiffness k_r = n_s dF/dL at L0 against pressure, with Table 1's
k_r marked (fig. 12(a) at fixed L0; the MuJoCo inflation will later move the points to
the inflated equilibria). The numbers go to a JSON file next to the figures.

Usage:
    python scripts/sidewall_curves.py [--out DIR] [--degree N] [--u-min-mm U] [--u-max-mm U]
        [--n-sidewalls N]

Example:
    python scripts/sidewall_curves.py --out renders/figures --degree 4
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
from collections.abc import Sequence

import numpy as np
from scipy.optimize import brentq

from tyremjc.params import TyreParams
from tyremjc.theory.sidewall import SidewallGeometry
from tyremjc.theory.sidewall import fit_force_polynomial
from tyremjc.theory.sidewall import radial_stiffness
from tyremjc.theory.sidewall import sidewall_force
from tyremjc.theory.sidewall import string_force

PRESSURE_FACTORS = (0.75, 0.875, 1.0, 1.125, 1.25)
FORCE_FIGURE = "fig11_sidewall_force.png"
STIFFNESS_FIGURE = "fig12a_sidewall_stiffness_static.png"
NUMBERS = "sidewall_curves.json"


def compute(
    geometry: SidewallGeometry,
    tyre: TyreParams,
    *,
    degree: int,
    displacement_range: tuple[float, float],
) -> dict:
    """Returns the numbers of the figures and the k_r comparison, SI units."""
    pressures = [f * tyre.pressure for f in PRESSURE_FACTORS]
    l0 = geometry.deflated_distance
    table_kr = tyre.radial_stiffness
    one = dataclasses.replace(geometry, n_sidewalls=1)

    def kr_at(g: SidewallGeometry, p: float, du: float = 0.0) -> float:
        return float(radial_stiffness(g, p, distance=l0 + du))

    def matching_distance(n: int) -> float:
        g = dataclasses.replace(geometry, n_sidewalls=n)
        lo = geometry.min_distance * (1 + 1e-9)
        hi = geometry.max_distance * (1 - 1e-9)
        return brentq(lambda d: kr_at(g, tyre.pressure, d - l0) - table_kr, lo, hi, xtol=1e-12)

    nominal = {
        "pressure": tyre.pressure,
        "table1_radial_stiffness": table_kr,
        "deflated_distance": l0,
    }
    for n in (1, 2):
        g = dataclasses.replace(geometry, n_sidewalls=n)
        kr = kr_at(g, tyre.pressure)
        nominal[f"kr_n{n}"] = kr
        nominal[f"kr_n{n}_over_table1"] = kr / table_kr
        nominal[f"kr_n{n}_at_L0_minus_5mm"] = kr_at(g, tyre.pressure, -0.005)
        nominal[f"kr_n{n}_at_L0_plus_5mm"] = kr_at(g, tyre.pressure, +0.005)
        nominal[f"distance_matching_table1_n{n}"] = matching_distance(n)

    per_pressure = []
    for p in pressures:
        fit = fit_force_polynomial(
            geometry, p, degree=degree, displacement_range=displacement_range
        )
        exact = kr_at(geometry, p)
        slope = float(fit.deriv()(0.0))
        f_string = float(string_force(l0, p, geometry.string_length))
        per_pressure.append(
            {
                "pressure": p,
                "kr_n1": kr_at(one, p),
                "kr": exact,
                "force_per_string": f_string,
                "force_all_sidewalls": geometry.n_sidewalls * f_string,
                "pressure_load": p * tyre.width,
                "force_over_pressure_load": geometry.n_sidewalls * f_string / (p * tyre.width),
                "fit_coefficients": fit.convert().coef.tolist(),
                "fit_slope_at_L0": slope,
                "fit_slope_rel_error": (slope - exact) / exact,
            }
        )
    return {
        "geometry": dataclasses.asdict(geometry),
        "tyre": tyre.to_dict(),
        "fit": {"degree": degree, "displacement_range": list(displacement_range)},
        "nominal": nominal,
        "per_pressure": per_pressure,
        "units": "SI: Pa, m, N/m (force per circumferential length), N/m^2 (stiffness)",
    }


def plot(geometry: SidewallGeometry, numbers: dict, out: str) -> list[str]:
    """Writes fig. 11 and fig. 12(a); returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    u_min, u_max = numbers["fit"]["displacement_range"]
    u = np.linspace(u_min, u_max, 301)
    l0 = geometry.deflated_distance
    fig, (ax, res) = plt.subplots(
        2,
        1,
        figsize=(6.4, 6.0),
        sharex=True,
        gridspec_kw={"height_ratios": (3, 1)},
        constrained_layout=True,
    )
    for i, row in enumerate(numbers["per_pressure"]):
        color = f"C{i}"
        force = sidewall_force(geometry, l0 + u, row["pressure"])
        fit = np.polynomial.Polynomial(row["fit_coefficients"])
        ax.plot(u * 1e3, force * 1e-3, color=color, label=f"{row['pressure'] * 1e-3:g} kPa")
        ax.plot(u * 1e3, fit(u) * 1e-3, "--", color="k", lw=0.8)
        ax.plot(0.0, row["force_all_sidewalls"] * 1e-3, "o", color=color, ms=4)
        res.plot(u * 1e3, fit(u) - force, "--", color=color, lw=1.2)
    ax.plot([], [], "k--", lw=0.8, label=f"polynomial fit (degree {numbers['fit']['degree']})")
    ax.plot([], [], "ko", ms=4, label="at L0")
    res.set_xlabel(f"radial belt displacement u = L - L0 [mm]  (L0 = {l0 * 1e3:g} mm)")
    ax.set_ylabel(f"radial force, {geometry.n_sidewalls} sidewalls [kN/m]")
    res.set_ylabel("fit - exact [N/m]")
    ax.set_title(
        f"String sidewall (eq. B6), ls = {geometry.string_length * 1e3:g} mm "
        f"(valid {geometry.min_distance * 1e3:.2f} < L < {geometry.max_distance * 1e3:g} mm)",
        fontsize=10,
    )
    ax.grid(alpha=0.3)
    res.grid(alpha=0.3)
    ax.legend(fontsize=8)
    force_path = os.path.join(out, FORCE_FIGURE)
    fig.savefig(force_path, dpi=120)
    plt.close(fig)

    nominal = numbers["nominal"]
    p = np.array([row["pressure"] for row in numbers["per_pressure"]])
    fig, ax = plt.subplots(figsize=(6.4, 4.6), constrained_layout=True)
    ax.plot(
        p * 1e-3,
        [r["kr"] * 1e-6 for r in numbers["per_pressure"]],
        "o-",
        label=f"string sidewall, n_s = {geometry.n_sidewalls}",
    )
    ax.plot(
        p * 1e-3,
        [r["kr_n1"] * 1e-6 for r in numbers["per_pressure"]],
        "s:",
        label="string sidewall, n_s = 1",
    )
    ax.plot(
        nominal["pressure"] * 1e-3,
        nominal["table1_radial_stiffness"] * 1e-6,
        "k*",
        ms=12,
        label="Table 1 k_r",
    )
    ax.set_xlabel("inflation pressure [kPa]")
    ax.set_ylabel("radial sidewall stiffness k_r [MN/m^2]")
    ax.set_title(
        f"k_r = n_s dF/dL at L0 = {geometry.deflated_distance * 1e3:g} mm "
        "(static; inflated equilibria to come)",
        fontsize=10,
    )
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    stiffness_path = os.path.join(out, STIFFNESS_FIGURE)
    fig.savefig(stiffness_path, dpi=120)
    plt.close(fig)
    return [force_path, stiffness_path]


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--degree", type=int, default=4, help="polynomial degree of the fit")
    parser.add_argument(
        "--u-min-mm", type=float, default=-10.0, help="lowest radial displacement of the fit [mm]"
    )
    parser.add_argument(
        "--u-max-mm", type=float, default=5.0, help="highest radial displacement of the fit [mm]"
    )
    parser.add_argument("--n-sidewalls", type=int, default=2, help="number of sidewalls")
    args = parser.parse_args(argv)

    geometry = SidewallGeometry(n_sidewalls=args.n_sidewalls)
    tyre = TyreParams()
    numbers = compute(
        geometry,
        tyre,
        degree=args.degree,
        displacement_range=(args.u_min_mm * 1e-3, args.u_max_mm * 1e-3),
    )
    os.makedirs(args.out, exist_ok=True)
    paths = plot(geometry, numbers, args.out)
    json_path = os.path.join(args.out, NUMBERS)
    with open(json_path, "w", encoding="utf-8") as f:
        json.dump(numbers, f, indent=2)
        f.write("\n")

    nominal = numbers["nominal"]
    print(
        f"k_r at {nominal['pressure'] * 1e-3:g} kPa, L0 = {nominal['deflated_distance'] * 1e3:g}"
        f" mm; Table 1: {nominal['table1_radial_stiffness']:.4g} N/m^2"
    )
    for n in (1, 2):
        print(
            f"  n_s = {n}: {nominal[f'kr_n{n}']:.4g} N/m^2 "
            f"({nominal[f'kr_n{n}_over_table1']:.3f} x Table 1); "
            f"L0 -+ 5 mm: {nominal[f'kr_n{n}_at_L0_minus_5mm']:.4g} .. "
            f"{nominal[f'kr_n{n}_at_L0_plus_5mm']:.4g}; matches Table 1 at L = "
            f"{nominal[f'distance_matching_table1_n{n}'] * 1e3:.2f} mm"
        )
    for row in numbers["per_pressure"]:
        print(
            f"  P = {row['pressure'] * 1e-3:6.1f} kPa: k_r = {row['kr']:.4g} N/m^2, "
            f"n_s F(L0) = {row['force_all_sidewalls']:.4g} N/m vs P b = "
            f"{row['pressure_load']:.4g} N/m, fit slope error {row['fit_slope_rel_error']:+.1e}"
        )
    for path in [*paths, json_path]:
        print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
