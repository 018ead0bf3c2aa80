"""Standing waves: the belt's deflection around the rolling tyre, below and above v_crit.

The issue 14 check. The rolling rig at 3 kN, beam+string m = 64, ``sms``, brush tread;
the belt's radial node displacement (rim frame) against the angle from the contact centre at
the end of the run, for speeds below and above the linear belt's critical speed (229 km/h,
n = 8, tyremjc.theory.rotating_ring). The figure goes to renders/figures/standing_wave.png
and the wave number of the trailing wave train to stdout.

    python scripts/standing_wave.py [--speeds 100,200,260,300] [-m 64]
"""

from __future__ import annotations

import argparse
import concurrent.futures

import numpy as np

from tyremjc import _naming as names
from tyremjc.params import TyreParams
from tyremjc.sim import rolling
from tyremjc.theory import rotating_ring
from tyremjc.viz.plotting import new_figure
from tyremjc.viz.plotting import save_figure


def _profile(args: tuple[float, int, float]) -> tuple[float, np.ndarray, np.ndarray, bool]:
    speed, m, damping = args
    options = rolling.RollOptions(speed=speed / 3.6, duration=0.5, window=0.1).with_tyre(
        m=m, sidewall_damping=damping
    )
    result = rolling.roll(TyreParams(), options)
    model, q = result.model, result.final_qpos
    psi = q[model.joint(names.RIM_SPIN_JOINT).qposadr[0]]
    u_r = np.array(
        [q[model.joint(names.node_joint_name(i, "radial")).qposadr[0]] for i in range(m)]
    )
    angle = np.degrees(2 * np.pi * np.arange(m) / m + psi + np.pi / 2)  # 0 at the bottom
    angle = (angle + 180.0) % 360.0 - 180.0
    order = np.argsort(angle)
    return speed, angle[order], u_r[order], result.steady


def trailing_wave_number(angle: np.ndarray, u: np.ndarray) -> float:
    """Dominant wave number of the deflection on the trailing side (behind the patch)."""
    sel = (angle < -40.0) & (angle > -180.0)  # behind the contact: the rim turns clockwise
    if np.count_nonzero(sel) < 8:
        return float("nan")
    theta = np.radians(angle[sel])
    du = u[sel] - np.polyval(np.polyfit(theta, u[sel], 2), theta)
    grid = np.arange(2, 21)
    power = [abs(np.sum(du * np.exp(-1j * n * theta))) for n in grid]
    return float(grid[int(np.argmax(power))])


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--speeds", default="100,200,260,300")
    p.add_argument("-m", type=int, default=64)
    p.add_argument(
        "--sidewall-damping", type=float, default=2000.0, help="[N s/m^2] (2000, the drop's)"
    )
    p.add_argument("--out", default="renders/figures/standing_wave.png")
    args = p.parse_args(argv)
    speeds = [float(v) for v in args.speeds.split(",")]
    with concurrent.futures.ProcessPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(_profile, [(v, args.m, args.sidewall_damping) for v in speeds]))
    crit = rotating_ring.critical_speed(TyreParams())
    fig = new_figure(9.0, 4.5)
    ax = fig.subplots()
    for speed, angle, u, steady in rows:
        n = trailing_wave_number(angle, u)
        print(
            f"{speed:g} km/h: trailing wave number {n:g}, steady {steady}, "
            f"max |u_r| {np.abs(u).max() * 1e3:.2f} mm"
        )
        ax.plot(angle, u * 1e3, "o-", ms=2.5, label=f"{speed:g} km/h")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel("angle from the contact centre [deg] (negative: behind the patch)")
    ax.set_ylabel("radial belt displacement [mm]")
    ax.set_title(
        f"belt deflection, 3 kN, m = {args.m}, sidewall damping {args.sidewall_damping:g}; "
        f"critical speed "
        f"{crit.speed_kmh:.0f} km/h (n = {crit.n})"
    )
    ax.grid(True, alpha=0.3)
    ax.legend()
    save_figure(fig, args.out)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
