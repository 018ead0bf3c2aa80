"""Drop test of the tyre: time series, plot and summary.

Drops the tyre on its rim (mass, inertia, constant axle load) onto the floor, simulates
until rest (or --duration) and writes, under --out, with names encoding the inputs:
  <stem>.npz            time series, footprint, summary (tyremjc.drop.DropResult.save_npz)
  <stem>.csv            time series, one row per sample
  <stem>_summary.json   peak force, deflections, contact length, bounces, timing, options
  <stem>.png            rim height and deflection, ground force and contacts, energies,
                        and the footprint at rest
  params.json           the tyre parameters (SI)

Usage:
  python scripts/run_drop_test.py [--height M] [--rim-mass KG] [--load-n N]
      [--mount {free,rig}] [--belt BELT] [-m M] [--duration S] [--params FILE]
      [--out DIR] [--dpi DPI] [--progress]

Example:
  python scripts/run_drop_test.py -m 64 --out renders/drop
"""

from __future__ import annotations

import argparse
import json
import pathlib
from collections.abc import Sequence

import numpy as np

from tyremjc import drop
from tyremjc.commands.drop import file_stem
from tyremjc.params import TyreParams
from tyremjc.params import load_params


def plot(result: drop.DropResult, path: pathlib.Path, *, dpi: int = 110) -> pathlib.Path:
    """Four panels: rim height, ground force, energies against time, and the footprint."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11.0, 7.5), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots(2, 2)
    t = result.time
    o = result.options
    contact = result.n_contacts > 0

    a = ax[0, 0]
    a.plot(t, result.rim_height * 1e3, color="tab:blue", label="rim-centre height")
    a.axhline(result.unloaded_radius * 1e3, color="0.5", ls=":", lw=1, label="R + tread radius")
    a.set_xlabel("time [s]")
    a.set_ylabel("rim-centre height [mm]")
    b = a.twinx()
    b.plot(t, np.where(contact, result.deflection, np.nan) * 1e3, color="tab:orange", lw=1)
    b.set_ylabel("deflection in contact [mm]", color="tab:orange")
    a.set_title(
        f"max deflection {result.max_deflection * 1e3:.2f} mm, "
        f"static {result.static_deflection * 1e3:.3f} mm"
    )
    a.legend(loc="upper right", fontsize=8)

    a = ax[0, 1]
    a.plot(t, result.ground_force / 1e3, color="tab:red")
    a.axhline(result.static_load / 1e3, color="0.5", ls=":", lw=1, label="rim weight + load")
    a.set_xlabel("time [s]")
    a.set_ylabel("vertical ground force [kN]")
    b = a.twinx()
    b.step(t, result.n_contacts, where="post", color="tab:gray", lw=0.6, alpha=0.7)
    b.set_ylabel("contacts [-]", color="tab:gray")
    a.set_title(
        f"peak {result.peak_force / 1e3:.2f} kN, {result.bounce_count} bounce(s), "
        f"{'settled' if result.settled else 'not settled'} at {result.settle_time:.3f} s"
    )
    a.legend(loc="upper right", fontsize=8)

    a = ax[1, 0]
    e0 = result.total_energy[0]
    a.plot(t, result.kinetic_energy, label="kinetic")
    a.plot(t, result.elastic_energy, label="elastic (springs, tendons)")
    a.plot(t, result.potential_energy - result.potential_energy[0], label="potential - initial")
    a.plot(t, result.total_energy - e0, color="k", lw=1.5, label="total - initial")
    a.set_xlabel("time [s]")
    a.set_ylabel("energy [J]")
    a.set_title("energies (gravity + axle-load potential)")
    a.legend(fontsize=8)

    a = ax[1, 1]
    x = result.footprint_x * 1e3
    order = np.argsort(x)
    near = np.abs(x[order]) < max(2 * result.contact_length * 1e3, 100.0)
    width = 0.6 * 2e3 * np.pi * result.params.radius / o.m
    a.bar(x[order][near], result.footprint[order][near], width=width, color="tab:green")
    a.set_xlabel("node x relative to the axle [mm]")
    a.set_ylabel("contact force at rest [N]")
    a.set_title(
        f"footprint at rest: {np.count_nonzero(result.footprint)} nodes; length "
        f"{result.contact_length * 1e3:.1f} mm (nodes),\n"
        f"{result.contact_point_length * 1e3:.1f} mm (contact points)",
        fontsize=10,
    )
    fig.suptitle(
        f"drop test: {o.belt.value}, m = {o.m}, {o.formulation}, {o.mount.value} rim "
        f"{o.rim_mass:g} kg + "
        f"{o.axle_load:g} N from {o.height * 1e3:g} mm; {result.steps} steps in "
        f"{result.wall_time:.1f} s wall ({result.real_time_factor:.3f}x real time)"
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi)
    return path


def main(argv: Sequence[str] | None = None) -> int:
    d = drop.DropOptions()
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--height", type=float, default=d.height, help="tread clearance [m]")
    parser.add_argument("--rim-mass", type=float, default=d.rim_mass, help="rim mass [kg]")
    parser.add_argument("--load-n", type=float, default=d.axle_load, help="axle load [N]")
    parser.add_argument("--mount", choices=("free", "rig"), default=d.mount.value)
    parser.add_argument(
        "--belt", choices=("truss", "beam", "beamstring"), default=d.belt.value, help="belt"
    )
    parser.add_argument("-m", type=int, default=d.m, help="number of belt elements")
    parser.add_argument("--duration", type=float, default=d.duration, help="time limit [s]")
    parser.add_argument(
        "--formulation",
        default=d.formulation,
        help=f"belt formulation (tyremjc.formulations; default {d.formulation}, or exact)",
    )
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--out", default="renders/drop", help="output folder")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    parser.add_argument("--progress", action="store_true", help="progress bar on stderr")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    options = d.replace(
        height=args.height,
        rim_mass=args.rim_mass,
        axle_load=args.load_n,
        mount=args.mount,
        belt=args.belt,
        m=args.m,
        duration=args.duration,
        formulation=args.formulation,
    )
    result = drop.drop_test(params, options, progress=args.progress)
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    stem = file_stem(options)
    result.save_npz(out / f"{stem}.npz")
    result.save_csv(out / f"{stem}.csv")
    summary = result.summary()
    (out / f"{stem}_summary.json").write_text(
        json.dumps({**summary, "options": options.to_dict()}, indent=2) + "\n"
    )
    (out / "params.json").write_text(json.dumps(params.to_dict(), indent=2) + "\n")
    png = plot(result, out / f"{stem}.png", dpi=args.dpi)
    print(json.dumps(summary, indent=2))
    print(f"wrote {out / stem}.{{npz,csv,png}} and {stem}_summary.json; {png}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
