"""Figures of parameter studies: sweep results against a swept input, fit correlations.

Built on :func:`tyremjc.viz.plotting.new_figure` (Agg canvas, no pyplot); save with
:func:`tyremjc.viz.plotting.save_figure`. The functions only draw the records they get.
"""

from __future__ import annotations

from collections.abc import Mapping
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from tyremjc.viz.plotting import new_figure

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_correlation", "plot_sweep"]


def plot_sweep(
    records: Sequence[Mapping[str, float]],
    *,
    x: str,
    ys: Mapping[str, str],
    groups: Sequence[str] = (),
    labels: Mapping[str, str] | None = None,
    scale: Mapping[str, float] | None = None,
    title: str = "",
) -> Figure:
    """One panel per result column against the swept input ``x``, a line per group.

    Args:
        records: Table rows (e.g. :meth:`tyremjc.sim.sweep.SweepResult.to_records`).
        x: Column on the horizontal axis.
        ys: Result column -> axis label, one panel each.
        groups: Columns whose combinations get their own line.
        labels: Column -> axis or legend label (the column name if missing).
        scale: Column -> factor applied before plotting (e.g. Pa -> kPa: 1e-3).
        title: Figure title.
    """
    labels = dict(labels or {})
    scale = dict(scale or {})
    fig = new_figure(6.5, 2.6 * len(ys) + 0.6)
    axes = np.atleast_1d(fig.subplots(len(ys), 1, sharex=True, squeeze=False)[:, 0])
    keys = list(dict.fromkeys(tuple(r[g] for g in groups) for r in records))
    for key in keys:
        rows = [r for r in records if tuple(r[g] for g in groups) == key]
        rows.sort(key=lambda r: r[x])
        xs = np.array([r[x] for r in rows]) * scale.get(x, 1.0)
        name = ", ".join(
            f"{labels.get(g, g)} {v * scale.get(g, 1.0):g}"
            for g, v in zip(groups, key, strict=True)
        )
        for ax, y in zip(axes, ys, strict=True):
            ax.plot(xs, np.array([r[y] for r in rows]) * scale.get(y, 1.0), marker="o", label=name)
    for ax, label in zip(axes, ys.values(), strict=True):
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel(labels.get(x, x))
    if groups and len(keys) > 1:
        axes[0].legend(fontsize="small")
    if title:
        fig.suptitle(title)
    return fig


def plot_correlation(
    panels: Mapping[str, tuple[Sequence[str], np.ndarray]], *, title: str = ""
) -> Figure:
    """Correlation matrices side by side (colour -1..1, values written in the cells).

    Args:
        panels: Panel title -> (parameter labels, correlation matrix (k, k)).
        title: Figure title.
    """
    fig = new_figure(3.3 * len(panels) + 0.8, 3.6)
    axes = np.atleast_1d(fig.subplots(1, len(panels), squeeze=False)[0])
    image = None
    for ax, (name, (names, corr)) in zip(axes, panels.items(), strict=True):
        corr = np.asarray(corr, dtype=float)
        image = ax.imshow(np.nan_to_num(corr, nan=0.0), vmin=-1, vmax=1, cmap="RdBu_r")
        k = len(names)
        for i in range(k):
            for j in range(k):
                text = "n/a" if not np.isfinite(corr[i, j]) else f"{corr[i, j]:.2f}"
                dark = np.isfinite(corr[i, j]) and abs(corr[i, j]) > 0.6
                ax.text(
                    j,
                    i,
                    text,
                    ha="center",
                    va="center",
                    fontsize=7,
                    color="white" if dark else "black",
                )
        ax.set_xticks(range(k), names, rotation=45, ha="right", fontsize=8)
        ax.set_yticks(range(k), names, fontsize=8)
        ax.set_title(name, fontsize=9)
    if image is not None:
        fig.colorbar(image, ax=list(axes), shrink=0.8, label="correlation")
    if title:
        fig.suptitle(title)
    return fig
