"""Figures of the spinning tyre: Bode plots of hub transfer functions, Campbell diagrams.

Built on :func:`tyremjc.viz.plotting.new_figure` (Agg canvas, no pyplot); save them with
:func:`tyremjc.viz.plotting.save_figure`. Each function only draws what it is given.
"""

from __future__ import annotations

from collections.abc import Mapping
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from tyremjc.viz.plotting import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_bode", "plot_campbell"]


def plot_bode(
    freq_hz: np.ndarray,
    curves: Mapping[str, np.ndarray],
    *,
    title: str,
    ylabel: str = "|H| [-]",
) -> Figure:
    """Magnitude and phase of complex transfer functions against frequency.

    Args:
        freq_hz: Frequencies [Hz].
        curves: Label -> complex response, each shape of ``freq_hz``.
        title: Figure title (say what the input and output are).
        ylabel: Magnitude axis label.
    """
    fig = new_figure(7.0, 5.0)
    ax_mag, ax_phase = fig.subplots(2, 1, sharex=True)
    styles = ("-", "--", ":", "-.")
    for k, (label, h) in enumerate(curves.items()):
        h = np.asarray(h)
        ax_mag.semilogy(freq_hz, np.abs(h), styles[k % 4], label=label)
        ax_phase.plot(freq_hz, np.degrees(np.angle(h)), styles[k % 4], label=label)
    ax_mag.set_ylabel(ylabel)
    ax_mag.grid(True, which="both", alpha=0.3)
    ax_mag.legend()
    ax_phase.set_ylabel("phase [deg]")
    ax_phase.set_xlabel("frequency [Hz]")
    ax_phase.set_yticks([-180, -90, 0, 90, 180])
    ax_phase.grid(True, alpha=0.3)
    fig.suptitle(title)
    return fig


def plot_campbell(
    speed_kmh: np.ndarray,
    lines: Mapping[str, np.ndarray],
    points: Mapping[str, tuple[np.ndarray, np.ndarray]] | None = None,
    *,
    title: str,
    critical_kmh: float | None = None,
    panels: Sequence[str] = ("rotating frame", "fixed frame"),
) -> Figure:
    """Campbell diagram: frequencies against speed, theory lines and computed points.

    Args:
        speed_kmh: Speeds of the lines [km/h].
        lines: ``"<panel>|<label>"`` -> frequencies [Hz] over ``speed_kmh``; labels that
            start with ``fwd`` are drawn solid, ``bwd`` dashed.
        points: ``"<panel>|<label>"`` -> (speeds [km/h], frequencies [Hz]) markers.
        title: Figure title.
        critical_kmh: Critical speed to mark [km/h], or None.
        panels: Panel names, left to right.
    """
    fig = new_figure(11.0, 5.0)
    axes = dict(zip(panels, fig.subplots(1, len(panels), sharey=True), strict=True))
    for key, freq in lines.items():
        panel, label = key.split("|", 1)
        style = "--" if label.startswith("bwd") else "-"
        axes[panel].plot(speed_kmh, freq, style, color="0.35", lw=0.9)
    for key, (v, f) in (points or {}).items():
        panel, label = key.split("|", 1)
        marker = "v" if label.startswith("bwd") else "^"
        axes[panel].plot(v, f, marker, ms=3.5, ls="none", label=label)
    for panel, ax in axes.items():
        ax.set_title(panel)
        ax.set_xlabel("speed V = Omega R [km/h]")
        ax.grid(True, alpha=0.3)
        ax.set_ylim(bottom=0.0)
        if critical_kmh is not None:
            ax.axvline(critical_kmh, color="tab:red", lw=0.8)
    axes[panels[0]].set_ylabel("frequency [Hz]")
    fig.suptitle(title)
    return fig
