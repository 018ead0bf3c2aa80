"""Analytical ring modes in frequency order: the paper's figs. 2a and 2b.

Writes, under --out:
  fig2a_ring_frequency_order.png  first 30 modes: modal number vs frequency order, by group
  fig2b_ring_participation.png    normalised radial/tangential amplitudes, first 150 modes
  ring_modes.json                 the plotted numbers and the parameters (SI)

Usage:
  python scripts/ring_modes.py [--params FILE] [--out DIR] [--order-count N]
      [--participation-count N] [--dpi DPI]

Example:
  python scripts/ring_modes.py --out renders/figures
"""

from __future__ import annotations

import argparse
import json
import pathlib
from collections.abc import Sequence

from tyremjc.params import TyreParams
from tyremjc.params import load_params
from tyremjc.theory import ring as reference
from tyremjc.viz import plotting


def _records(ordered: reference.OrderedModes) -> dict[str, list]:
    return {
        "order": list(range(1, len(ordered.freq_hz) + 1)),
        "n": [int(n) for n in ordered.n],
        "group": [str(g) for g in ordered.group],
        "freq_hz": [float(f) for f in ordered.freq_hz],
        "radial_amplitude": [float(a) for a in ordered.radial_amplitude],
        "tangential_amplitude": [float(b) for b in ordered.tangential_amplitude],
    }


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--order-count", type=int, default=30, help="modes in fig. 2a")
    parser.add_argument("--participation-count", type=int, default=150, help="modes in 2b")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    out = pathlib.Path(args.out)
    first = reference.frequency_ordered(params, args.order_count)
    broad = reference.frequency_ordered(params, args.participation_count)

    fig_a = plotting.save_figure(
        plotting.plot_frequency_order(first), out / "fig2a_ring_frequency_order.png", dpi=args.dpi
    )
    fig_b = plotting.save_figure(
        plotting.plot_participation(broad), out / "fig2b_ring_participation.png", dpi=args.dpi
    )
    data = {"params": params.to_dict(), "fig2a": _records(first), "fig2b": _records(broad)}
    (out / "ring_modes.json").write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    tangential = [i + 1 for i, g in enumerate(first.group) if g == "tangential"]
    print(f"wrote {fig_a}, {fig_b} and {out / 'ring_modes.json'}")
    print(f"tangential-group modes among the first {args.order_count}: orders {tangential}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
