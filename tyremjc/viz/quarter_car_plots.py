"""Figures of the quarter car: time traces, spectra and the road-to-force transfer.

Built on :func:`tyremjc.viz.plotting.new_figure` (Agg canvas, no pyplot); save them with
:func:`tyremjc.viz.plotting.save_figure`. Each function only draws what it is given.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from tyremjc.viz.plotting import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from tyremjc.sim.quarter_car import QuarterCarResult

__all__ = ["plot_quarter_car"]

_FLEX = {"color": "tab:blue", "lw": 0.9, "label": "flexible tyre"}
_POINT = {"color": "tab:red", "lw": 0.9, "ls": "--", "label": "point contact"}


def plot_quarter_car(result: QuarterCarResult) -> Figure:
    """Body acceleration and tyre force against time, their PSDs, and |road -> force|.

    The transfer panel (random roads) shows the H1 estimates of both cars and the
    point-contact closed form; for a bump it shows the tyre force against the axle position.
    """
    fig = new_figure(11.0, 7.5)
    (a, b), (c, d) = fig.subplots(2, 2)
    o = result.options
    w = result.window
    t = result.time
    for ax, flex, point, label in (
        (a, result.body_accel, result.point_body_accel, "body acceleration [m/s$^2$]"),
        (c, result.tyre_force, result.point_tyre_force, "tyre force [N]"),
    ):
        ax.plot(t[w], flex[w], **_FLEX)
        ax.plot(t[w], point[w], **_POINT)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize=8)
    if o.road == "bump":
        a.set_xlim(o.t_road, min(t[-1], o.t_road + 0.6))
        c.set_xlim(o.t_road, min(t[-1], o.t_road + 0.15))
    spec = result.spectra()
    f = spec["freq_hz"]
    keep = (f > 0) & (f <= 400)
    b.loglog(f[keep], spec["body_accel"][keep], **_FLEX)
    b.loglog(f[keep], spec["point_body_accel"][keep], **_POINT)
    b.set_xlabel("frequency [Hz]")
    b.set_ylabel("body acceleration PSD [(m/s$^2$)$^2$/Hz]")
    b.grid(True, which="both", alpha=0.3)
    b.legend(fontsize=8)
    s = result.summary()
    if o.road == "bump":
        x = (result.x - o.x_road) * 1e3
        sel = (x > -300) & (x < 600)
        d.plot(x[sel], result.tyre_force[sel], **_FLEX)
        d.plot(x[sel], result.point_tyre_force[sel], **_POINT)
        d.axvspan(0.0, o.bump_length * 1e3, color="tab:orange", alpha=0.3, label="bump")
        d.set_xlabel("axle position relative to the bump's start [mm]")
        d.set_ylabel("tyre force [N]")
        d.legend(fontsize=8)
    else:
        tr = result.transfer()
        f = tr["freq_hz"]
        band = (f > 0) & (f <= o.rig.speed * o.band[1])
        d.loglog(f[band], np.abs(tr["tyre_force"][band]), **_FLEX)
        d.loglog(f[band], np.abs(tr["point_tyre_force"][band]), **_POINT)
        d.loglog(
            f[band], np.abs(tr["closed_tyre_force"][band]), color="k", lw=0.8, label="closed form"
        )
        d.axvline(s["wheel_hop_hz"], color="0.5", lw=0.6, ls=":")
        if s["patch_frequency_hz"]:
            d.axvline(s["patch_frequency_hz"], color="tab:green", lw=0.6, ls=":", label="V / patch")
        d.set_xlabel("frequency [Hz]")
        d.set_ylabel("|road height -> tyre force| [N/m]")
        d.legend(fontsize=8)
    d.grid(True, which="both", alpha=0.3)
    fig.suptitle(
        f"quarter car, {o.road}, {o.rig.speed * 3.6:g} km/h, k_t = "
        f"{s['vertical_stiffness_n_per_m'] / 1e3:.0f} kN/m, m = {o.rig.tyre.m} "
        f"({o.rig.tyre.formulation}): body {s['body_hz']:.2f} Hz, wheel hop "
        f"{s['wheel_hop_hz']:.1f} Hz"
    )
    return fig
