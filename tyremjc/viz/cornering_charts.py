"""Plots of the cornering rig: Fy and Mz against slip angle (or camber), the step steer."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tyremjc.viz.plotting import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from tyremjc.sim.cornering import CorneringResult
    from tyremjc.sim.cornering_sweep import CorneringCurve
    from tyremjc.sim.cornering_sweep import StepSteer

__all__ = ["plot_combined", "plot_cornering", "plot_patch", "plot_step_steer"]


def plot_cornering(curve: CorneringCurve) -> Figure:
    """Fy and Mz (ISO 8855) against the swept angle, with +-mu Fz and the trail."""
    fig = new_figure(10.0, 4.5)
    a, b = fig.subplots(1, 2)
    s = curve.summary()
    x = np.array(s["slip_angle_deg"] if curve.sweep == "slip_angle" else s["camber_deg"])
    name = "slip angle alpha" if curve.sweep == "slip_angle" else "camber gamma"
    a.plot(x, s["fy_n"], "o-", ms=3.5, label="Fy")
    mu_fz = curve.options.tyre.tread.sliding_friction * curve.options.load
    for sign in (1, -1):
        a.axhline(sign * mu_fz, color="tab:red", lw=0.8, ls="--")
    a.text(x.min(), 0.9 * mu_fz, "+-mu_k Fz", color="tab:red")
    a.set_ylabel("Fy [N] (ISO: alpha > 0 gives Fy < 0)")
    b.plot(x, s["mz_nm"], "o-", ms=3.5, color="tab:green", label="Mz (aligning > 0)")
    b.set_ylabel("Mz about the contact centre [N m]")
    for ax in (a, b):
        ax.set_xlabel(f"{name} [deg] (ISO 8855)")
        ax.grid(True, alpha=0.3)
        ax.legend()
    stiffness = s.get("cornering_stiffness_n_per_rad", s.get("camber_stiffness_n_per_rad"))
    fig.suptitle(
        f"cornering, Fz = {curve.options.load:g} N, {curve.options.speed * 3.6:g} km/h, "
        f"m = {curve.options.tyre.m}: stiffness {stiffness / 1e3:.1f} kN/rad"
    )
    return fig


def plot_step_steer(steps: list[StepSteer]) -> Figure:
    """Fy against the distance rolled after a step in slip angle, 63.2 % marked."""
    fig = new_figure(7.0, 4.5)
    ax = fig.subplots()
    for s in steps:
        ax.plot(s.distance, s.fy, lw=1.0, label=f"{s.speed_kmh:g} km/h, {s.slip_angle_deg:g} deg")
        ax.axvline(s.relaxation_length, color="k", lw=0.6, ls=":")
    ax.set_xlabel("distance rolled since the step [m]")
    ax.set_ylabel("Fy [N] (ISO)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("step steer: dotted, the distance to 63.2 % of the steady Fy")
    return fig


def plot_combined(grid: dict) -> Figure:
    """The combined-slip grid: Fy against Fx, one line per slip angle (the friction ellipse)."""
    fig = new_figure(6.0, 6.0)
    ax = fig.subplots()
    for alpha, fx, fy in zip(grid["slip_angle_deg"], grid["fx_n"], grid["fy_n"], strict=True):
        ax.plot(fx, fy, "o-", ms=3.0, label=f"alpha {alpha:g} deg")
    mu_fz = grid["sliding_friction"] * grid["load_n"]
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(mu_fz * np.cos(t), mu_fz * np.sin(t), "r--", lw=0.8, label="mu_k Fz")
    ax.set_xlabel("Fx [N] (driving +)")
    ax.set_ylabel("Fy [N] (ISO)")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title(f"combined slip, Fz = {grid['load_n']:g} N")
    return fig


def plot_patch(result: CorneringResult, *, magnify: float = 10.0) -> Figure:
    """The contact patch seen from below at the run's last step: rows, sliding, forces.

    Each touching row sample is drawn at its road position: x along the road from the
    contact centre, y its row's offset plus ``magnify`` times its lateral displacement
    (the root's road coordinate plus the spring's deflection -f_y / k_y, the damping's
    share left out); filled where it adheres, open where it slides. Right: the lateral
    force per sample along x, per row.
    """
    tread = result.tread
    st = tread.state
    rows = tread.eta.size
    k_x = tread.tread.brush_tangential_stiffness
    k_y = tread.tread.lateral_stiffness
    hub_x = tread.hub_x(result.rolling.final_qpos)
    touch = st.in_contact
    n = touch.size
    eta = np.tile(tread.eta, n // rows)
    # Road positions: root + the spring's deflection; a sample's stiffness is k l / (s rows)
    # (l the chord, 2 R sin(pi / m)).
    chord = 2.0 * result.rolling.params.radius * np.sin(np.pi / tread.m)
    per = chord / (tread.tread.brush_samples * rows)
    x = st.root_x - st.tangential_force / (k_x * per) - hub_x
    y = st.root_y - st.lateral_force / (k_y * per)
    fig = new_figure(11.0, 4.5)
    a, b = fig.subplots(1, 2)
    for r in range(rows):
        sel = touch & (np.arange(n) % rows == r)
        slide = sel & st.sliding
        stick = sel & ~st.sliding
        y_plot = eta + magnify * (y - eta)
        a.plot(x[stick] * 1e3, y_plot[stick] * 1e3, "o", ms=3, color=f"C{r}")
        a.plot(x[slide] * 1e3, y_plot[slide] * 1e3, "o", ms=3, mfc="none", color=f"C{r}")
        order = np.argsort(x[sel])
        b.plot(x[sel][order] * 1e3, st.lateral_force[sel][order], "o-", ms=2.5, color=f"C{r}",
               label=f"row at {tread.eta[r] * 1e3:.0f} mm")  # fmt: skip
    a.set_xlabel("x along the road from the contact centre [mm] (forward: right)")
    a.set_ylabel(f"y [mm] (row offset + {magnify:g} x its lateral displacement)")
    a.set_title("patch from below: filled adhering, open sliding")
    a.grid(True, alpha=0.3)
    b.set_xlabel("x [mm]")
    b.set_ylabel("lateral force per sample [N] (ISO Y)")
    b.grid(True, alpha=0.3)
    b.legend(fontsize=7)
    o = result.options
    fig.suptitle(
        f"slip angle {np.degrees(o.slip_angle):g} deg, camber {np.degrees(o.camber):g} deg, "
        f"Fz = {o.roll.load:g} N, {o.roll.speed * 3.6:g} km/h"
    )
    return fig
