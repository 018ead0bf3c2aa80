"""Finite-element belts against the analytical ring: the paper's figs. 5-10.

All with the paper's consistent mass (``--mass lumped`` for the MuJoCo model's twin) and
the Bloch solver of tyremjc.fe (exact modal numbers; tests/theory/test_fe.py checks it against a
dense solve). Writes, under --out:

  fig5_fe_frequency_order.png     modal number vs frequency order, truss and beam (m=32)
  fig6a_truss_participation.png   normalised radial/tangential amplitudes, truss (m=200)
  fig6b_truss_ring_ratio.png      truss/ring frequency ratio vs n, both groups (m=200)
  fig7a_truss_discretization.png  frequencies in frequency order, m = 32, 64, 128, 512
  fig7b_truss_discretization_ratio.png  f(m) / f(512), first 17 modes of each group
  fig8_beam_ring_ratio.png        beam/ring frequency ratio vs n, both groups (m=200)
  fig9a_beam_discretization.png   beam frequencies vs n against the ring without pretension
  fig9b_beam_discretization_ratio.png   beam/ring(P0 = 0), first 17 modes of each group
  fig10_beamstring_ring_ratio.png beam+string and beam radial ratios to the ring (m=200)
  fe_figures.json                 every plotted number, the parameters and the options

Usage:
  python scripts/fe_figures.py [--params FILE] [--out DIR] [--mass consistent|lumped]
      [--m-order M] [--m-large M] [--m-list M,M,...] [--m-ref M] [--n-first N] [--dpi DPI]

Example:
  python scripts/fe_figures.py --out renders/figures
"""

from __future__ import annotations

import argparse
import json
import pathlib
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.params import load_params
from tyremjc.theory import fe
from tyremjc.theory import ring as reference
from tyremjc.theory.modeid import ModeTable
from tyremjc.viz import plotting

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

GROUPS = ("radial", "tangential")
STYLE = {
    "radial": {"marker": "o", "color": "tab:blue"},
    "tangential": {"marker": "s", "color": "tab:red"},
    "rotation": {"marker": "^", "color": "tab:green"},
}
M_COLORS = ("tab:orange", "tab:green", "tab:purple", "tab:brown", "tab:gray")


def _figure(width: float, height: float, ncols: int = 1) -> tuple[Figure, list[Axes]]:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(1, ncols, squeeze=False)[0]
    return fig, list(axes)


def _modes(params: TyreParams, belt: str, m: int, mass: str) -> ModeTable:
    return fe.solve_modes(params, belt, m, mass=mass, solver="bloch").table


def _ratio_to_ring(table: ModeTable, ring_hz: np.ndarray) -> dict[str, dict[str, list]]:
    out = {}
    for g, group in enumerate(GROUPS):
        n, f = table.by_group(group)
        out[group] = {"n": n.tolist(), "freq_hz": f.tolist(), "ratio": (f / ring_hz[n, g]).tolist()}
    return out


def fig5(params: TyreParams, m: int, mass: str) -> tuple[Figure, dict]:
    fig, axes = _figure(11.0, 4.2, ncols=2)
    data = {}
    for ax, belt, label in zip(axes, ("truss", "beam"), ("(a) truss", "(b) beam"), strict=True):
        t = _modes(params, belt, m, mass)
        order = np.arange(1, len(t) + 1)
        for group in ("radial", "tangential", "rotation"):
            sel = t.group == group
            if np.any(sel):
                ax.plot(
                    order[sel], t.n[sel], ls="none", ms=4, label=f"{group} group", **STYLE[group]
                )
        ax.set_xlabel("frequency order [-]")
        ax.set_ylabel("modal number n [-]")
        ax.set_title(f"{label}, m = {m}: {len(t)} modes")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", fontsize=8)
        fax = ax.twinx()
        fax.semilogy(order, t.freq_hz, color="0.5", lw=1.0)
        fax.set_ylabel("natural frequency [Hz]", color="0.4")
        data[belt] = {
            "order": order.tolist(),
            "n": t.n.tolist(),
            "group": [str(g) for g in t.group],
            "freq_hz": t.freq_hz.tolist(),
        }
    return fig, data


def fig6(params: TyreParams, m: int, mass: str) -> tuple[Figure, Figure, dict]:
    t = _modes(params, "truss", m, mass)
    ring = reference.ring_modes(params, m // 2).freq_hz
    # Normalised amplitudes as fig. 2b: A = |u_r|, B = |u_theta| (RMS over the nodes),
    # scaled so that max(A, B) = 1.
    a_amp = np.sqrt(t.radial_fraction)
    b_amp = np.sqrt(1.0 - t.radial_fraction)
    scale = np.maximum(a_amp, b_amp)
    fig_a, axes = _figure(11.0, 4.0, ncols=2)
    part = {}
    for ax, group in zip(axes, GROUPS, strict=True):
        sel = t.group == group
        n, first = np.unique(t.n[sel], return_index=True)
        a_n, b_n = (a_amp / scale)[sel][first], (b_amp / scale)[sel][first]
        ax.plot(n, a_n, "o-", ms=3, color="tab:blue", label="radial amplitude")
        ax.plot(n, b_n, "s-", ms=3, color="tab:red", label="tangential amplitude")
        ax.set_xlabel("modal number n [-]")
        ax.set_ylabel("normalised amplitude [-]")
        ax.set_title(f"truss m = {m}: {group} group")
        ax.set_ylim(-0.02, 1.05)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        part[group] = {"n": n.tolist(), "radial": a_n.tolist(), "tangential": b_n.tolist()}
    ratio = _ratio_to_ring(t, ring)
    fig_b, _ = _ratio_figure(
        [(f"{g} group", ratio[g], STYLE[g]) for g in GROUPS],
        f"Truss (m = {m}) vs analytical ring",
        "frequency ratio truss / ring [-]",
    )
    return fig_a, fig_b, {"participation": part, "ratio": ratio}


def _first_modes(t: ModeTable, count: int) -> dict[str, np.ndarray]:
    return {g: t.by_group(g)[1][:count] for g in GROUPS}


def fig7(
    params: TyreParams, m_list: Sequence[int], m_ref: int, count: int, mass: str
) -> tuple[Figure, Figure, dict]:
    tables = {m: _modes(params, "truss", m, mass) for m in (*m_list, m_ref)}
    fig_a, (ax,) = _figure(7.0, 4.2)
    spectrum = {}
    for color, (m, t) in zip(M_COLORS, tables.items(), strict=False):
        order = np.arange(1, len(t) + 1)
        ax.loglog(order, t.freq_hz, color=color, lw=1.2, label=f"m = {m}")
        spectrum[str(m)] = t.freq_hz.tolist()
    ax.set_xlabel("frequency order [-]")
    ax.set_ylabel("natural frequency [Hz]")
    ax.set_title("Truss: all modes, by frequency order")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    ref = _first_modes(tables[m_ref], count)
    fig_b, axes = _figure(11.0, 4.0, ncols=2)
    ratios = {}
    for ax, group in zip(axes, GROUPS, strict=True):
        ratios[group] = {}
        for color, m in zip(M_COLORS, m_list, strict=False):
            f = _first_modes(tables[m], count)[group]  # fewer than count if m/2 < count
            r = f / ref[group][: f.size]
            ax.plot(np.arange(r.size), r, "o-", ms=3, color=color, label=f"m = {m}")
            ratios[group][str(m)] = r.tolist()
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xlabel("modal number n [-]")
        ax.set_ylabel(f"frequency ratio to m = {m_ref} [-]")
        ax.set_title(f"Truss, {group} group, first {count} modes")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    return fig_a, fig_b, {"spectrum_hz": spectrum, "ratio_to_ref": ratios, "m_ref": m_ref}


def _ratio_figure(
    curves: Sequence[tuple[str, dict[str, list], dict]], title: str, ylabel: str
) -> tuple[Figure, Axes]:
    """One frequency-ratio-vs-n plot; curves are (label, {"n", "ratio"}, line style)."""
    fig, (ax,) = _figure(7.0, 4.2)
    for label, r, style in curves:
        ax.plot(r["n"], r["ratio"], ls="-", ms=3, label=label, **style)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("modal number n [-]")
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend()
    return fig, ax


def fig8(params: TyreParams, m: int, mass: str) -> tuple[Figure, dict]:
    ring = reference.ring_modes(params, m // 2).freq_hz
    ratio = _ratio_to_ring(_modes(params, "beam", m, mass), ring)
    fig, _ = _ratio_figure(
        [(f"{g} group", ratio[g], STYLE[g]) for g in GROUPS],
        f"Beam (m = {m}) vs analytical ring",
        "frequency ratio beam / ring [-]",
    )
    return fig, ratio


def fig9(
    params: TyreParams, m_list: Sequence[int], count: int, mass: str
) -> tuple[Figure, Figure, dict]:
    bare = params.replace(pressure=0.0)
    n_max = max(m_list) // 2
    ring = reference.ring_modes(bare, n_max).freq_hz
    fig_a, axes = _figure(11.0, 4.0, ncols=2)
    fig_b, axes_b = _figure(11.0, 4.0, ncols=2)
    data = {"spectrum": {}, "ratio_to_ring_p0": {}, "ring_p0_hz": {}}
    tables = {m: _modes(bare, "beam", m, mass) for m in m_list}
    for g, (ax, axb, group) in enumerate(zip(axes, axes_b, GROUPS, strict=True)):
        ax.semilogy(np.arange(n_max + 1), ring[:, g], "k-", lw=1.5, label="ring, P0 = 0")
        data["ring_p0_hz"][group] = ring[:, g].tolist()
        data["spectrum"][group] = {}
        data["ratio_to_ring_p0"][group] = {}
        for color, m in zip(M_COLORS, m_list, strict=False):
            n, f = tables[m].by_group(group)
            ax.semilogy(n, f, "o", ms=3, color=color, label=f"beam m = {m}")
            r = f[:count] / ring[n[:count], g]
            axb.plot(n[:count], r, "o-", ms=3, color=color, label=f"m = {m}")
            data["spectrum"][group][str(m)] = f.tolist()
            data["ratio_to_ring_p0"][group][str(m)] = r.tolist()
        ax.set_xlabel("modal number n [-]")
        ax.set_ylabel("natural frequency [Hz]")
        ax.set_title(f"Beam vs ring without pretension: {group} group")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        axb.axhline(1.0, color="k", lw=0.8)
        axb.set_xlabel("modal number n [-]")
        axb.set_ylabel("frequency ratio beam / ring (P0 = 0) [-]")
        axb.set_title(f"Beam, {group} group, first {count} modes")
        axb.grid(True, alpha=0.3)
        axb.legend(fontsize=8)
    return fig_a, fig_b, data


def fig10(params: TyreParams, m: int, mass: str) -> tuple[Figure, dict]:
    ring = reference.ring_modes(params, m // 2).freq_hz
    beam = _ratio_to_ring(_modes(params, "beam", m, mass), ring)["radial"]
    string = _ratio_to_ring(_modes(params, "beamstring", m, mass), ring)["radial"]
    beam_style = {"marker": "x", "color": "0.4"}
    fig, ax = _ratio_figure(
        [("beam+string", string, STYLE["radial"]), ("beam", beam, beam_style)],
        f"Radial group, m = {m}: beam+string and beam vs ring",
        "frequency ratio to ring [-]",
    )
    ax.legend(loc="upper center")
    inset = ax.inset_axes([0.47, 0.1, 0.5, 0.4])
    k = 21
    inset.plot(string["n"][:k], string["ratio"][:k], "o-", ms=2, color="tab:blue")
    inset.plot(beam["n"][:k], beam["ratio"][:k], "x-", ms=2, color="0.4")
    inset.axhline(1.0, color="k", lw=0.6)
    inset.set_title("n <= 20", fontsize=8)
    inset.tick_params(labelsize=7)
    inset.set_xticks(range(0, k, 5))
    inset.grid(True, alpha=0.3)
    return fig, {"beamstring": string, "beam": beam}


def _int_list(text: str) -> list[int]:
    try:
        return [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"expected comma-separated integers, got {text!r}"
        ) from None


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--mass", default="consistent", choices=("consistent", "lumped"))
    parser.add_argument("--m-order", type=int, default=32, help="elements of fig. 5")
    parser.add_argument("--m-large", type=int, default=200, help="elements of figs. 6, 8, 10")
    parser.add_argument(
        "--m-list", type=_int_list, default=[32, 64, 128], help="elements of figs. 7 and 9"
    )
    parser.add_argument("--m-ref", type=int, default=512, help="reference truss of fig. 7")
    parser.add_argument("--n-first", type=int, default=17, help="modes per group in 7b, 9b")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    out = pathlib.Path(args.out)
    data: dict = {"params": params.to_dict(), "options": dict(vars(args))}
    figures: dict[str, Figure] = {}

    figures["fig5_fe_frequency_order"], data["fig5"] = fig5(params, args.m_order, args.mass)
    fa, fb, data["fig6"] = fig6(params, args.m_large, args.mass)
    figures["fig6a_truss_participation"], figures["fig6b_truss_ring_ratio"] = fa, fb
    fa, fb, data["fig7"] = fig7(params, args.m_list, args.m_ref, args.n_first, args.mass)
    figures["fig7a_truss_discretization"] = fa
    figures["fig7b_truss_discretization_ratio"] = fb
    figures["fig8_beam_ring_ratio"], data["fig8"] = fig8(params, args.m_large, args.mass)
    fa, fb, data["fig9"] = fig9(params, args.m_list, args.n_first, args.mass)
    figures["fig9a_beam_discretization"], figures["fig9b_beam_discretization_ratio"] = fa, fb
    figures["fig10_beamstring_ring_ratio"], data["fig10"] = fig10(params, args.m_large, args.mass)

    for name, fig in figures.items():
        plotting.save_figure(fig, out / f"{name}.png", dpi=args.dpi)
    (out / "fe_figures.json").write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {len(figures)} figures and fe_figures.json under {out}")
    bs = data["fig10"]["beamstring"]["ratio"]
    tr = data["fig6"]["ratio"]["radial"]["ratio"]
    print(
        f"m = {args.m_large}: beam+string/ring radial n=2 {bs[2]:.4f}, n=6 {bs[6]:.4f}; "
        f"truss/ring radial n=3 {tr[3]:.3f}, n=10 {tr[10]:.3f}"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
