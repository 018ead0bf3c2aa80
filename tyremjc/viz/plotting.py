"""Matplotlib figures of the analytical ring (paper figs. 2-4), imported lazily.

matplotlib is imported inside the functions, so ``import tyremjc`` does not need it.
Figures are built as :class:`matplotlib.figure.Figure` objects on an Agg canvas, without
pyplot: no global state, no window, nothing to close. Save them with :func:`save_figure`.

Each function takes the result objects of :mod:`tyremjc.theory.ring`
(:class:`~tyremjc.theory.ring.OrderedModes`, :class:`~tyremjc.theory.ring.Sensitivity`) and
returns the figure; none of them computes physics.
"""

from __future__ import annotations

import os
import pathlib
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from tyremjc.theory.ring import GROUPS
from tyremjc.theory.ring import OrderedModes
from tyremjc.theory.ring import Sensitivity

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = [
    "FIELD_LABELS",
    "new_figure",
    "plot_frequency_order",
    "plot_participation",
    "plot_sensitivity",
    "save_figure",
]

# Axis labels of the varied parameters, in the panel order of figs. 3 and 4.
FIELD_LABELS = {
    "elastic_modulus": "elastic modulus $E$",
    "pressure": "inflation pressure $P_0$",
    "radial_stiffness": "radial sidewall stiffness $k_r$",
    "tangential_stiffness": r"tangential sidewall stiffness $k_\theta$",
}
_GROUP_STYLE = {
    "radial": {"marker": "o", "color": "tab:blue"},
    "tangential": {"marker": "s", "color": "tab:red"},
}


def new_figure(width: float, height: float) -> Figure:
    """Returns an empty figure on an Agg canvas (no pyplot, no display)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def plot_frequency_order(ordered: OrderedModes, *, title: str | None = None) -> Figure:
    """Fig. 2a: modal number of each mode against its frequency order, by group.

    Args:
        ordered: Modes in ascending frequency, e.g. ``reference.frequency_ordered(p, 30)``.
        title: Figure title; a default naming the mode count if None.

    Returns:
        The figure: markers of modal number n (left axis) per frequency order, one marker
        style per group, and the frequency itself on the right axis.
    """
    fig = new_figure(7.0, 4.2)
    ax = fig.add_subplot()
    order = np.arange(1, len(ordered.freq_hz) + 1)
    for group in GROUPS:
        mask = ordered.group == group
        ax.plot(
            order[mask],
            ordered.n[mask],
            linestyle="none",
            markersize=6,
            label=f"{group} group",
            **_GROUP_STYLE[group],
        )
    ax.set_xlabel("frequency order [-]")
    ax.set_ylabel("modal number n [-]")
    ax.set_xlim(0, len(order) + 1)
    ax.set_ylim(bottom=-0.5)
    ax.grid(True, alpha=0.3)
    freq_ax = ax.twinx()
    freq_ax.plot(order, ordered.freq_hz, color="0.5", linewidth=1.0, label="frequency")
    freq_ax.set_ylabel("natural frequency [Hz]", color="0.4")
    freq_ax.set_ylim(bottom=0)
    handles = ax.get_legend_handles_labels()
    extra = freq_ax.get_legend_handles_labels()
    ax.legend(handles[0] + extra[0], handles[1] + extra[1], loc="upper left")
    ax.set_title(title or f"Analytical ring: first {len(order)} modes in frequency order")
    return fig


def plot_participation(ordered: OrderedModes, *, title: str | None = None) -> Figure:
    """Fig. 2b: normalised radial and tangential amplitudes of each mode, frequency order.

    Args:
        ordered: Modes in ascending frequency, e.g. ``reference.frequency_ordered(p, 150)``;
            amplitudes normalised to max(|A|, |B|) = 1.
        title: Figure title; a default naming the mode count if None.

    Returns:
        The figure: |A| and |B| per mode (upper panel) and the group of each mode as a strip
        (lower panel).
    """
    fig = new_figure(8.0, 4.6)
    ax, strip = fig.subplots(2, 1, sharex=True, height_ratios=[5, 1])
    order = np.arange(1, len(ordered.freq_hz) + 1)
    ax.plot(
        order,
        np.abs(ordered.radial_amplitude),
        "o",
        markersize=3.5,
        color="tab:blue",
        label="radial amplitude |A|",
    )
    ax.plot(
        order,
        np.abs(ordered.tangential_amplitude),
        "x",
        markersize=3.5,
        color="tab:red",
        label="tangential amplitude |B|",
    )
    ax.set_ylabel("normalised amplitude [-]")
    ax.set_ylim(-0.03, 1.08)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="center right")
    ax.set_title(title or f"Analytical ring: mode shape amplitudes, first {len(order)} modes")
    for g, group in enumerate(GROUPS):
        mask = ordered.group == group
        strip.plot(
            order[mask],
            np.full(mask.sum(), g),
            "|",
            markersize=8,
            color=_GROUP_STYLE[group]["color"],
        )
    strip.set_yticks(range(len(GROUPS)), GROUPS)
    strip.set_ylim(-0.6, len(GROUPS) - 0.4)
    strip.set_xlabel("frequency order [-]")
    strip.set_xlim(0, len(order) + 1)
    return fig


def plot_sensitivity(
    results: Sequence[Sensitivity],
    group: str,
    *,
    title: str | None = None,
) -> Figure:
    """Figs. 3 and 4: relative frequency change versus n for each varied parameter.

    Args:
        results: One :class:`~tyremjc.theory.ring.Sensitivity` per panel (up to four, drawn
            row by row on a 2x2 grid), e.g. for :data:`tyremjc.theory.ring.SENSITIVITY_FIELDS`.
        group: "radial" (fig. 3) or "tangential" (fig. 4).
        title: Figure title; a default naming the group if None.

    Returns:
        The figure: bars of 100 (f_varied - f_base) / f_base [%] per modal number, one bar
        per variation factor.

    Raises:
        ValueError: For an unknown group or more than four results.
    """
    if group not in GROUPS:
        raise ValueError(f"group must be one of {GROUPS}, got {group!r}.")
    if not 1 <= len(results) <= 4:
        raise ValueError(f"results must hold 1 to 4 Sensitivity objects, got {len(results)}.")
    g = GROUPS.index(group)
    fig = new_figure(10.0, 6.6)
    axes = fig.subplots(2, 2, sharex=True).ravel()
    colors = ("tab:blue", "tab:orange", "tab:green", "tab:purple")
    for ax, result in zip(axes, results, strict=False):
        change = 100.0 * result.relative_change[:, :, g]
        width = 0.8 / len(result.factors)
        for k, factor in enumerate(result.factors):
            offset = (k - (len(result.factors) - 1) / 2) * width
            ax.bar(
                result.n + offset,
                change[k],
                width=width,
                color=colors[k % len(colors)],
                label=f"{factor - 1:+.0%}",
            )
        ax.axhline(0.0, color="k", linewidth=0.6)
        ax.set_title(f"Sensitivity to {FIELD_LABELS.get(result.field, result.field)}")
        ax.set_ylabel("frequency change [%]")
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=len(labels))
    for ax in axes[len(results) :]:
        ax.set_visible(False)
    for ax in axes[-2:]:
        ax.set_xlabel("modal number n [-]")
    fig.suptitle(title or f"Analytical ring: {group} modes, sensitivity to the ring properties")
    return fig


def save_figure(fig: Figure, path: str | os.PathLike[str], *, dpi: int = 110) -> pathlib.Path:
    """Writes a figure to ``path`` (format from the suffix), creating parent folders.

    Args:
        fig: The figure.
        path: Output file, e.g. ``renders/figures/fig2a.png``.
        dpi: Resolution of raster formats [dots per inch].

    Returns:
        The path written.
    """
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # Atomic: a temporary file in the same folder, renamed over the target.
    tmp = path.with_name(f".{path.stem}.tmp{path.suffix}")
    try:
        fig.savefig(tmp, dpi=dpi, format=path.suffix.lstrip(".") or None)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path
