"""Standard rolling characteristics against load (issue 15): the rolling rig at 60 km/h.

Effective rolling radius, loaded radius, contact length, rolling resistance and the power
balance (rolling resistance x V over the power the model dissipates) for loads 1-6 kN,
beam+string m = 64, the default ``sms`` formulation and brush tread; the figure goes to
``renders/figures/rolling_characteristics.png`` and the table to stdout (markdown).

    python scripts/rolling_characteristics.py [--loads 1000,2000,...] [--speed-kmh 60] [-m 64]
"""

from __future__ import annotations

import argparse
import concurrent.futures

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.sim import rolling
from tyremjc.viz.plotting import new_figure
from tyremjc.viz.plotting import save_figure


def _one(args: tuple[float, float, int]) -> dict[str, object]:
    load, speed, m = args
    options = rolling.RollOptions(speed=speed / 3.6, load=load).with_tyre(m=m)
    return rolling.roll(TyreParams(), options).summary()


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--loads", default="1000,2000,3000,4000,5000,6000")
    p.add_argument("--speed-kmh", type=float, default=60.0)
    p.add_argument("-m", type=int, default=64)
    p.add_argument("--out", default="renders/figures/rolling_characteristics.png")
    args = p.parse_args(argv)
    loads = [float(v) for v in args.loads.split(",")]
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(_one, [(f, args.speed_kmh, args.m) for f in loads]))
    print(
        "| load [N] | R_e [mm] | loaded radius [mm] | contact length [mm] | RR [N] | "
        "RR coefficient | power balance | Fz ripple [% RMS] | steady |"
    )
    print("|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for f, s in zip(loads, rows, strict=True):
        print(
            f"| {f:.0f} | {s['effective_rolling_radius_m'] * 1e3:.2f} | "
            f"{s['loaded_radius_m'] * 1e3:.2f} | {s['contact_length_m'] * 1e3:.1f} | "
            f"{s['rolling_resistance_n']:.2f} | {s['rolling_resistance_coefficient']:.4f} | "
            f"{s['power_balance']:.3f} | {100 * s['fz_ripple_rms_n'] / f:.2f} | {s['steady']} |"
        )
    fig = new_figure(10.0, 6.5)
    ax = fig.subplots(2, 2).ravel()
    load_kn = np.array(loads) / 1e3
    ax[0].plot(load_kn, [s["effective_rolling_radius_m"] * 1e3 for s in rows], "o-", label="R_e")
    ax[0].plot(load_kn, [s["loaded_radius_m"] * 1e3 for s in rows], "s-", label="loaded")
    ax[0].axhline(
        (TyreParams().radius + rolling.ROLL_TYRE.tread.radius) * 1e3,
        color="0.5",
        ls="--",
        label="unloaded (tread)",
    )
    ax[0].set_ylabel("radius [mm]")
    ax[0].legend()
    ax[1].plot(load_kn, [s["contact_length_m"] * 1e3 for s in rows], "o-")
    ax[1].set_ylabel("contact length [mm]")
    ax[2].plot(load_kn, [s["rolling_resistance_n"] for s in rows], "o-")
    ax[2].set_ylabel("rolling resistance [N]")
    ax[3].plot(load_kn, [s["power_balance"] for s in rows], "o-")
    ax[3].axhspan(0.95, 1.05, color="0.9")
    ax[3].set_ylabel("RR V / dissipated power [-]")
    for a in ax:
        a.set_xlabel("load [kN]")
        a.grid(True, alpha=0.3)
    fig.suptitle(
        f"rolling rig, {args.speed_kmh:g} km/h, beam+string m = {args.m}, sms, brush tread"
    )
    save_figure(fig, args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
