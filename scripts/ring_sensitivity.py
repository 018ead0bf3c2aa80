"""Sensitivity of the analytical ring's frequencies to E, P0, k_r and k_theta: figs. 3-4.

Each parameter is varied by -+VARIATION (default 25 %) about the base set; the relative
frequency change of the first N-MODES modes (n = 0..N-MODES-1) of each group is plotted.

Writes, under --out:
  fig3_ring_sensitivity_radial.png      radial group (fig. 3), 2x2 panels
  fig4_ring_sensitivity_tangential.png  tangential group (fig. 4), 2x2 panels
  ring_sensitivity.json                 the plotted changes [%] and the parameters (SI)

Usage:
  python scripts/ring_sensitivity.py [--params FILE] [--out DIR] [--variation V]
      [--n-modes N] [--dpi DPI]

Example:
  python scripts/ring_sensitivity.py --out renders/figures --variation 0.25
"""

from __future__ import annotations

import argparse
import json
import pathlib
from collections.abc import Sequence

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.params import load_params
from tyremjc.theory import ring as reference
from tyremjc.viz import plotting


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--variation", type=float, default=0.25, help="relative variation")
    parser.add_argument("--n-modes", type=int, default=30, help="modes per group")
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    out = pathlib.Path(args.out)
    results = [
        reference.sensitivity(params, field, variation=args.variation, n_modes=args.n_modes)
        for field in reference.SENSITIVITY_FIELDS
    ]
    paths = [
        plotting.save_figure(
            plotting.plot_sensitivity(results, group),
            out / f"fig{fig}_ring_sensitivity_{group}.png",
            dpi=args.dpi,
        )
        for fig, group in ((3, "radial"), (4, "tangential"))
    ]

    data = {
        "params": params.to_dict(),
        "variation": args.variation,
        "n": [int(n) for n in results[0].n],
        "base_hz": {g: results[0].base_hz[:, i].tolist() for i, g in enumerate(reference.GROUPS)},
        "change_pct": {
            r.field: {
                group: {
                    f"{factor:g}": (100 * r.relative_change[k, :, g]).tolist()
                    for k, factor in enumerate(r.factors)
                }
                for g, group in enumerate(reference.GROUPS)
            }
            for r in results
        },
    }
    json_path = out / "ring_sensitivity.json"
    json_path.write_text(json.dumps(data, indent=1) + "\n", encoding="utf-8")
    print(f"wrote {paths[0]}, {paths[1]} and {json_path}")
    for r in results:
        change = np.abs(100 * r.relative_change)
        for g, group in enumerate(reference.GROUPS):
            k, n = np.unravel_index(np.argmax(change[:, :, g]), change[:, :, g].shape)
            print(
                f"{r.field:>21} {group:>10}: max |change| {change[k, n, g]:6.2f} % "
                f"at n = {r.n[n]} ({r.factors[k] - 1:+.0%})"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
