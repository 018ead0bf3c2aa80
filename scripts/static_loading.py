"""Static loading: load-deflection curve with contact, and the point-load check.

Writes, under --out:
  static_load_deflection.png    vertical load vs deflection (quasi-static, rig mount,
                                contact), tangent stiffness and contact length, per m
  static_point_load_check.png   radial point load on a fixed rim: MuJoCo (K from
                                mjd_inverseFD, and damped settling) vs the ring's Green's
                                function, shapes and convergence in m
  static_patch_vs_point.png     the same vertical force through the contact patch and as a
                                point load on the bottom node
  static_loading.json           every plotted number and the parameters (SI)

Usage:
  python scripts/static_loading.py [--ms M ...] [--loads START STOP STEP]
      [--point-ms M ...] [--settle-max-m M] [--patch-m M] [--patch-load N]
      [--params FILE] [--out DIR] [--dpi DPI]

Example:
  python scripts/static_loading.py --out renders/figures
"""

from __future__ import annotations

import argparse
import json
import pathlib
from collections.abc import Sequence

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.params import load_params
from tyremjc.sim import statics
from tyremjc.theory import ring as reference


def _figure(width: float, height: float):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def plot_load_deflection(curves: dict[int, statics.LoadDeflection]):
    """Load vs deflection, tangent stiffness and contact length for each m."""
    fig = _figure(11.0, 4.2)
    ax = fig.subplots(1, 3)
    for m, c in curves.items():
        ax[0].plot(c.deflection * 1e3, c.load / 1e3, "o-", ms=3, label=f"m = {m}")
        ax[1].plot(c.load / 1e3, c.tangent_stiffness / 1e3, "o-", ms=3, label=f"m = {m}")
        ax[2].plot(c.load / 1e3, c.contact_length * 1e3, "o-", ms=3, label=f"m = {m}, nodes")
        ax[2].plot(
            c.load / 1e3,
            c.contact_point_length * 1e3,
            "x--",
            ms=4,
            label=f"m = {m}, contact points",
        )
    ax[0].set_xlabel("deflection R + r - z_rim [mm]")
    ax[0].set_ylabel("axle load [kN]")
    ax[0].set_title("load-deflection (rim weight in the load)")
    ax[1].set_xlabel("axle load [kN]")
    ax[1].set_ylabel("tangent stiffness [kN/m]")
    ax[1].set_title(
        "vertical stiffness: "
        + ", ".join(f"m={m}: {c.stiffness / 1e3:.0f} kN/m" for m, c in curves.items()),
        fontsize=9,
    )
    ax[2].set_xlabel("axle load [kN]")
    ax[2].set_ylabel("contact length [mm]")
    ax[2].set_title("contact length")
    for a in ax:
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    fig.suptitle("beam+string tyre (Table 1) pressed on the floor, quasi-static")
    return fig


def plot_point_load(
    shapes: dict[str, statics.PointLoadResult],
    table: list[dict],
    params: TyreParams,
):
    """Displacement shapes at one m and the convergence of the error in m."""
    fig = _figure(12.0, 4.4)
    ax = fig.subplots(1, 3)
    theta = np.linspace(-np.pi, np.pi, 721)
    beam = shapes["beam"]
    order = np.argsort(beam.theta)
    ax[0].plot(
        np.degrees(theta),
        1e3 * beam.force * reference.static_radial_compliance(params.replace(pressure=0), theta),
        "k-",
        lw=1,
        label="ring, no pretension",
    )
    ax[0].plot(
        np.degrees(beam.theta[order]), beam.u_linear[order] * 1e3, "o", ms=3, label="MuJoCo K u = f"
    )
    if beam.u_settled is not None:
        ax[0].plot(
            np.degrees(beam.theta[order]),
            beam.u_settled[order] * 1e3,
            "+",
            ms=6,
            label="MuJoCo settled",
        )
    ax[0].set_title(f"plain beam, m = {beam.m}, F = {beam.force:g} N outward", fontsize=10)
    bs = shapes["beamstring"]
    order = np.argsort(bs.theta)
    ax[1].plot(
        np.degrees(theta),
        1e3 * bs.force * reference.static_radial_compliance(params, theta),
        "k-",
        lw=1,
        label="ring eq. 3, pretension",
    )
    ax[1].plot(
        np.degrees(theta),
        1e3 * bs.force * statics.string_ring_compliance(params, theta),
        "--",
        color="tab:purple",
        lw=1,
        label="ring, pretension as string",
    )
    ax[1].plot(
        np.degrees(bs.theta[order]), bs.u_linear[order] * 1e3, "o", ms=3, label="MuJoCo K u = f"
    )
    ax[1].set_title(f"beam+string, m = {bs.m}", fontsize=10)
    for a in ax[:2]:
        a.set_xlabel("angle from the load [deg]")
        a.set_ylabel("radial displacement u_r [mm]")
        a.set_xlim(-90, 90)
        a.grid(alpha=0.3)
        a.legend(fontsize=8)
    rows = {}
    for r in table:
        rows.setdefault(r["curve"], []).append((r["m"], abs(r["error"])))
    for name, pts in rows.items():
        pts = np.array(sorted(pts))
        ax[2].loglog(pts[:, 0], pts[:, 1], "o-", ms=4, label=name)
    ms = np.array(sorted({r["m"] for r in table}), dtype=float)
    ax[2].loglog(ms, 1e-3 * (ms / 64) ** -2, "k:", lw=1, label="slope -2")
    ax[2].loglog(ms, 1e-3 * (ms / 64) ** -4, "k--", lw=1, label="slope -4")
    ax[2].axhline(1e-3, color="tab:red", lw=0.8, alpha=0.6)
    from matplotlib.ticker import NullFormatter

    ax[2].set_xticks(ms, [str(int(v)) for v in ms])
    ax[2].xaxis.set_minor_formatter(NullFormatter())
    ax[2].set_xlabel("m (belt elements)")
    ax[2].set_ylabel("|u_r / u_ring - 1| under the load")
    ax[2].set_title("convergence (red: 0.1 %)", fontsize=10)
    ax[2].grid(alpha=0.3, which="both")
    ax[2].legend(fontsize=7)
    fig.suptitle("radial point load on a fixed rim: MuJoCo vs the ring's static Green's function")
    return fig


def plot_patch_vs_point(c: statics.PatchComparison, m: int, radius: float):
    """Belt displacement and bottom profile under the patch and the point load; footprint."""
    fig = _figure(13.0, 4.2)
    ax = fig.subplots(1, 3)
    order = np.argsort(c.theta)
    deg = np.degrees(c.theta[order])
    ax[0].plot(deg, -c.u_point[order] * 1e3, "o-", ms=3, label="point load on the bottom node")
    ax[0].plot(deg, -c.u_contact[order] * 1e3, "s-", ms=3, label="contact with the floor")
    ax[0].set_xlim(-60, 60)
    ax[0].set_xlabel("angle from the bottom [deg]")
    ax[0].set_ylabel("inward radial displacement [mm]")
    ax[0].set_title(
        f"F = {c.load:g} N: {c.contact_stiffness / 1e3:.0f} kN/m (contact, penetration "
        f"incl.) vs {c.point_stiffness / 1e3:.0f} kN/m (point)",
        fontsize=9,
    )
    ax[0].legend(fontsize=8)
    # Bottom profile of the belt centreline (tangential displacement neglected): height
    # above the undeformed lowest point, against x.
    near = np.abs(c.theta) < np.radians(40)
    th = c.theta[near]
    k = np.argsort(th)
    lowest = np.inf
    for u, style, label in ((c.u_point, "o-", "point load"), (c.u_contact, "s-", "contact")):
        r = radius + u[near]
        lowest = min(lowest, float(np.min(radius - r * np.cos(th))) * 1e3)
        ax[1].plot(
            r[k] * np.sin(th[k]) * 1e3,
            (radius - r[k] * np.cos(th[k])) * 1e3,
            style,
            ms=3,
            label=label,
        )
    t = np.linspace(-np.radians(40), np.radians(40), 200)
    ax[1].plot(
        radius * np.sin(t) * 1e3, radius * (1 - np.cos(t)) * 1e3, "k:", lw=1, label="undeformed"
    )
    ax[1].set_xlim(-80, 80)
    ax[1].set_ylim(lowest - 0.5, lowest + 5.0)
    ax[1].set_xlabel("x [mm]")
    ax[1].set_ylabel("belt height above undeformed bottom [mm]")
    ax[1].set_title("bottom profile: flat over the patch, kinked under a point load", fontsize=9)
    ax[1].legend(fontsize=8)
    x = c.node_x[near] * 1e3
    ds = 2e3 * np.pi * radius / m
    ax[2].bar(x, c.footprint[near], width=0.6 * ds, color="tab:green", label="contact")
    ax[2].bar([0.0], [c.load], width=0.25 * ds, color="tab:blue", alpha=0.35, label="point load")
    ax[2].set_xlim(-80, 80)
    ax[2].set_xlabel("node x relative to the axle [mm]")
    ax[2].set_ylabel("vertical force on the node [N]")
    ax[2].set_title(
        f"footprint: {np.count_nonzero(c.footprint)} nodes, {c.contact_length * 1e3:.1f} mm; "
        f"penetration {c.penetration * 1e3:.3f} mm",
        fontsize=9,
    )
    ax[2].legend(fontsize=8)
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle(f"contact patch vs point load, beam+string, m = {m}, gravity off")
    return fig


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--ms", type=int, nargs="+", default=[32, 64], help="m of the curves")
    parser.add_argument(
        "--loads",
        type=float,
        nargs=3,
        default=[500.0, 6000.0, 250.0],
        metavar=("START", "STOP", "STEP"),
        help="axle loads [N] (default 500 6000 250)",
    )
    parser.add_argument(
        "--point-ms", type=int, nargs="+", default=[32, 64, 128, 256, 512], help="m of the check"
    )
    parser.add_argument(
        "--settle-max-m", type=int, default=128, help="largest m checked by settling too"
    )
    parser.add_argument("--shape-m", type=int, default=128, help="m of the plotted shapes")
    parser.add_argument("--patch-m", type=int, default=128, help="m of patch vs point")
    parser.add_argument("--patch-load", type=float, default=3000.0, help="patch vs point [N]")
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    start, stop, step = args.loads
    loads = np.arange(start, stop + 0.5 * step, step)

    curves = {
        m: statics.load_deflection(
            params, loads, statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=m))
        )
        for m in args.ms
    }
    plot_load_deflection(curves).savefig(out / "static_load_deflection.png", dpi=args.dpi)

    table = []
    shapes = {}
    for m in args.point_ms:
        beam = statics.point_load_check(params, "beam", m, settle=m <= args.settle_max_m)
        bs = statics.point_load_check(params, "beamstring", m)
        g = bs.force * statics.string_ring_compliance(params, 0.0)
        table.append({"curve": "beam vs ring (P0 = 0)", "m": m, "error": beam.relative_error})
        table.append({"curve": "beam+string vs ring eq. 3", "m": m, "error": bs.relative_error})
        table.append(
            {
                "curve": "beam+string vs string ring",
                "m": m,
                "error": float(bs.u_linear[0] / g - 1.0),
            }
        )
        table[-3]["settled_error"] = beam.settled_error
        table[-3]["twin_error"] = float(np.max(np.abs(beam.u_linear - beam.u_fe)) / beam.u_fe[0])
        if m == args.shape_m:
            shapes = {"beam": beam, "beamstring": bs}
    if not shapes:
        shapes = {
            "beam": statics.point_load_check(params, "beam", args.shape_m, settle=True),
            "beamstring": statics.point_load_check(params, "beamstring", args.shape_m),
        }
    plot_point_load(shapes, table, params).savefig(
        out / "static_point_load_check.png", dpi=args.dpi
    )

    patch = statics.patch_vs_point(
        params,
        args.patch_load,
        statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=args.patch_m)),
    )
    plot_patch_vs_point(patch, args.patch_m, params.radius).savefig(
        out / "static_patch_vs_point.png", dpi=args.dpi
    )

    doc = {
        "params": params.to_dict(),
        "load_deflection": {
            str(m): {
                "stiffness_n_per_m": c.stiffness,
                "wall_time_s": c.wall_time,
                "rows": c.to_records(),
            }
            for m, c in curves.items()
        },
        "point_load": table,
        "patch_vs_point": {
            "m": args.patch_m,
            "load_n": patch.load,
            "deflection_m": patch.deflection,
            "penetration_m": patch.penetration,
            "contact_length_m": patch.contact_length,
            "contact_stiffness_n_per_m": patch.contact_stiffness,
            "point_stiffness_n_per_m": patch.point_stiffness,
            "u_contact_bottom_m": float(patch.u_contact[patch.bottom]),
            "u_point_bottom_m": float(patch.u_point[patch.bottom]),
            "footprint_n": [float(f) for f in patch.footprint if f > 0],
        },
    }
    (out / "static_loading.json").write_text(json.dumps(doc, indent=2) + "\n")
    for m, c in curves.items():
        print(f"m = {m}: vertical stiffness {c.stiffness / 1e3:.1f} kN/m ({c.wall_time:.1f} s)")
        for row in c.to_records():
            print(
                f"  {row['load_n']:7.0f} N  {row['deflection_m'] * 1e3:7.3f} mm  "
                f"k_t {row['tangent_stiffness_n_per_m'] / 1e3:6.1f} kN/m  "
                f"patch {row['contact_length_m'] * 1e3:5.1f} mm"
            )
    for row in table:
        print(f"  {row['curve']:<28} m = {row['m']:4d}  {row['error']:+.3e}")
    print(f"wrote {out}/static_{{load_deflection,point_load_check,patch_vs_point}}.png")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
