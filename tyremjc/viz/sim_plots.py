"""Plots of simulations: the drop and the inflation against time, and a video force strip.

``tyremjc drop --out`` and ``tyremjc inflate --out`` write :func:`plot_drop` and
:func:`plot_inflation` as PNG next to their CSV/NPZ files; :class:`ForceStrip` draws the
ground force trace beside the drop video's frames (:func:`tyremjc.viz.sim_videos.drop_frames`).
matplotlib is imported inside the functions (Agg canvas, no pyplot).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from tyremjc.viz.plotting import new_figure
from tyremjc.viz.renderer import _draw_text

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from tyremjc.sim.drop import DropResult
    from tyremjc.sim.inflation import InflationResult

__all__ = ["ForceStrip", "plot_drop", "plot_inflation"]


def plot_drop(result: DropResult) -> Figure:
    """Ground force, deflection and energies of a drop test against time (three panels).

    Args:
        result: A :class:`tyremjc.sim.drop.DropResult`.

    Returns:
        The figure (save it with :func:`tyremjc.viz.plotting.save_figure`).
    """
    fig = new_figure(7.0, 7.0)
    ax_f, ax_d, ax_e = fig.subplots(3, 1, sharex=True)
    t = result.time
    ax_f.plot(t, result.ground_force / 1e3, color="tab:red", lw=1.2)
    ax_f.axhline(result.static_load / 1e3, color="0.5", ls="--", lw=0.8, label="rim weight + load")
    ax_f.set_ylabel("ground force [kN]")
    ax_f.legend(loc="upper right", fontsize=8)
    ax_f.set_title(
        f"drop: {result.options.tyre.belt.value}, m = {result.options.tyre.m}, "
        f"{result.options.height * 1e3:g} mm, +{result.options.axle_load:g} N; peak "
        f"{result.peak_force / 1e3:.2f} kN",
        fontsize=10,
    )
    ax_d.plot(t, result.deflection * 1e3, color="tab:blue", lw=1.2)
    ax_d.axhline(0.0, color="0.6", lw=0.6)
    ax_d.axhline(
        result.static_deflection * 1e3,
        color="0.5",
        ls="--",
        lw=0.8,
        label=f"final {result.static_deflection * 1e3:.2f} mm"
        + (" (settled)" if result.settled else ""),
    )
    ax_d.set_ylabel("deflection [mm]\n(< 0: airborne)")
    ax_d.legend(loc="lower right", fontsize=8)
    for name, values, color in (
        ("kinetic", result.kinetic_energy, "tab:orange"),
        ("elastic", result.elastic_energy, "tab:green"),
        ("potential", result.potential_energy - result.potential_energy[-1], "tab:purple"),
        ("total", result.total_energy - result.potential_energy[-1], "k"),
    ):
        ax_e.plot(t, values, color=color, lw=1.0, label=name)
    ax_e.set_ylabel("energy [J]\n(potential: above the end)")
    ax_e.set_xlabel("time [s]")
    ax_e.legend(loc="upper right", fontsize=8, ncols=4)
    for ax in (ax_f, ax_d, ax_e):
        ax.grid(alpha=0.3)
    return fig


def plot_inflation(result: InflationResult, sidewall_force: npt.ArrayLike) -> Figure:
    """Deflection, sidewall force and kinetic energy of a dynamic inflation against time.

    Args:
        result: A :class:`tyremjc.sim.inflation.InflationResult`.
        sidewall_force: Inward sidewall force per length n_s F(L) at each recorded time,
            shape (n,) [N/m] (:func:`tyremjc.sim.inflation.sidewall_force_history`).

    Returns:
        The figure.
    """
    fig = new_figure(7.0, 7.0)
    ax_d, ax_f, ax_e = fig.subplots(3, 1, sharex=True)
    t_ms = np.asarray(result.time) * 1e3
    ax_d.plot(t_ms, np.asarray(result.mean_deflection) * 1e3, color="tab:blue", lw=1.2)
    ax_d.axhline(result.radial_deflection_m * 1e3, color="0.5", ls="--", lw=0.8)
    ax_d.axvline(result.settle_time_s * 1e3, color="0.7", ls=":", lw=0.8)
    ax_d.set_ylabel("radial deflection [mm]")
    ax_d.set_title(
        f"inflation to {result.pressure_pa / 1e3:g} kPa: L - L0 = "
        f"{result.radial_deflection_m * 1e3:.4f} mm, k_r = {result.radial_stiffness:.4g} N/m^2",
        fontsize=10,
    )
    ax_f.plot(t_ms, np.asarray(sidewall_force) / 1e3, color="tab:red", lw=1.2, label="sidewall")
    ax_f.axhline(
        result.sidewall_force_per_length / 1e3, color="0.5", ls="--", lw=0.8, label="equilibrium"
    )
    ax_f.set_ylabel("sidewall force n_s F\n[kN/m]")
    ax_f.legend(loc="lower right", fontsize=8)
    energy = result.kinetic_energy
    if energy is not None and np.any(np.asarray(energy) > 0):
        values, label = np.asarray(energy, dtype=float), "kinetic energy [J]"
    else:
        values, label = np.asarray(result.max_speed, dtype=float), "max belt speed [m/s]"
    positive = values > 0
    ax_e.semilogy(t_ms[positive], values[positive], color="tab:orange", lw=1.0)
    if np.any(positive):  # twelve decades below the peak: the settling, not round-off
        ax_e.set_ylim(values.max() * 1e-12, values.max() * 3)
    ax_e.set_ylabel(label)
    ax_e.set_xlabel("time [ms]")
    for ax in (ax_d, ax_f, ax_e):
        ax.grid(alpha=0.3)
    return fig


class ForceStrip:
    """A small plot of the ground force against time, with a cursor at each frame's time.

    The axes are drawn once (matplotlib Agg) into an RGB array; each frame copies it and
    draws the cursor and the current value, so a video of hundreds of frames costs one
    figure.

    Args:
        time: Recorded times, shape (n,) [s].
        force: Ground force at those times, shape (n,) [N].
        width: Strip width [px].
        height: Strip height [px].
    """

    def __init__(self, time: npt.ArrayLike, force: npt.ArrayLike, width: int, height: int):
        """Draws the static part of the strip."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.time = np.asarray(time, dtype=float)
        self.force = np.asarray(force, dtype=float)
        self.width, self.height = int(width), int(height)
        dpi = 100
        fig = Figure(figsize=(self.width / dpi, self.height / dpi), dpi=dpi)
        canvas = FigureCanvasAgg(fig)
        font = max(6.0, min(10.0, self.height / 40))
        ax = fig.add_axes((0.2, 0.12, 0.74, 0.78))
        ax.plot(self.time, self.force / 1e3, color="tab:red", lw=1.0)
        ax.set_xlim(self.time[0], self.time[-1])
        top = max(float(self.force.max(initial=0.0)) / 1e3, 1e-3)
        ax.set_ylim(-0.04 * top, 1.08 * top)
        ax.set_title("ground force [kN]", fontsize=font)
        ax.set_xlabel("time [s]", fontsize=font, labelpad=1)
        ax.tick_params(labelsize=font * 0.85, pad=1, length=2)
        ax.grid(alpha=0.3)
        canvas.draw()
        drawn = np.asarray(canvas.buffer_rgba())[..., :3]
        self.background = np.full((self.height, self.width, 3), 255, np.uint8)
        h, w = min(self.height, drawn.shape[0]), min(self.width, drawn.shape[1])
        self.background[:h, :w] = drawn[:h, :w]
        # Pixel rows and columns of the data coordinates (Agg's origin is the top left).
        self._to_px = ax.transData
        self._px_height = drawn.shape[0]
        self._font = max(8, int(round(font * 1.2)))
        # The value is written in the axes' top right corner.
        x1, y1 = ax.transAxes.transform((1.0, 1.0))
        self._corner = (int(x1) - 2, int(self._px_height - y1) + 2)

    def _pixel(self, t: float, f: float) -> tuple[int, int]:
        x, y = self._to_px.transform((t, f / 1e3))
        return int(round(x)), int(round(self._px_height - y))

    def frame(self, t: float) -> np.ndarray:
        """The strip at simulated time t: cursor, dot and value, shape (height, width, 3)."""
        out = self.background.copy()
        f = float(np.interp(t, self.time, self.force))
        x, y = self._pixel(t, f)
        _, y_top = self._pixel(t, float(self.force.max(initial=0.0)) * 1.08)
        _, y_bottom = self._pixel(t, -0.04 * max(float(self.force.max(initial=0.0)), 1.0))
        if 0 <= x < out.shape[1]:
            out[max(y_top, 0) : min(y_bottom, out.shape[0]), x] = (60, 60, 200)
        r = max(2, self.height // 80)
        y0, y1 = max(y - r, 0), min(y + r + 1, out.shape[0])
        x0, x1 = max(x - r, 0), min(x + r + 1, out.shape[1])
        out[y0:y1, x0:x1] = (200, 30, 30)
        text = f"{f / 1e3:.2f} kN" if math.isfinite(f) else "-"
        _draw_text(out, text, self._corner[0], self._corner[1], self._font, anchor="ne")
        return out
