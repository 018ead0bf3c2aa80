"""What measured modes determine about the tyre parameters, and fits that recover them.

Three parts, all from :mod:`tyremjc.theory.identify`:

1. Identifiability at Table 1: for several sets of measured modes (the first radial ones,
   then with the first tangential ones), the relative standard error of E, P0, k_r and
   k_theta for 1 % frequency noise and the correlation of the estimates (linearised, from
   the Jacobian of the relative frequencies in log-parameters), for the ring (eq. 3) and
   the FE belt; with the density or the thickness freed as well.
2. The paper's own ring frequencies (eq. 3 with Table 1; the paper plots them in figs.
   2-4 and prints none, so they are computed and rounded to 0.01 Hz as a table would quote
   them), fitted from a perturbed start: Table 1 comes back.
3. Frequencies of a parameter set the fit has not seen, computed by the ring, the FE belt
   and the MuJoCo tyre, fitted back from Table 1: exactly, and with 0.1 % and 0.5 % noise
   (normal, deterministic seed).

Writes, under --out: identifiability.png (correlation matrices), identifiability.json
(every number), paper_ring_targets.json and perturbed_start.json (the inputs of part 2,
for ``tyremjc fit``); and with --doc the tables into that Markdown file between its
``<!-- BEGIN identifiability:... -->`` / ``<!-- END ... -->`` markers.

Usage:
  python scripts/identifiability.py [--out DIR] [--doc FILE] [--fe-m M] [--mujoco-m M]
      [--dpi DPI]

Example:
  python scripts/identifiability.py --out renders/figures --doc docs/identification.md
"""

from __future__ import annotations

import argparse
import json
import pathlib
import re
import time
from collections.abc import Sequence

import numpy as np

from tyremjc.params import TyreParams
from tyremjc.params import save_params
from tyremjc.theory import identify
from tyremjc.theory.targets import ModeTarget
from tyremjc.theory.targets import targets_to_dict
from tyremjc.viz import plotting
from tyremjc.viz import study_plots

FREE = ("elastic_modulus", "pressure", "radial_stiffness", "tangential_stiffness")
SHORT = {
    "elastic_modulus": "E",
    "pressure": "P0",
    "radial_stiffness": "k_r",
    "tangential_stiffness": "k_theta",
    "density": "rho",
    "thickness": "d",
}
# Part 1: which modes are measured (radial n, tangential n) and what is free.
CASES = (
    ("radial n = 0..2", range(3), (), FREE),
    ("radial n = 0..3", range(4), (), FREE),
    ("radial n = 0..5", range(6), (), FREE),
    ("radial n = 0..5, tangential n = 0..2", range(6), range(3), FREE),
    ("radial 0..5, tangential 0..2; rho free", range(6), range(3), (*FREE, "density")),
    ("radial 0..5, tangential 0..2; d free", range(6), range(3), (*FREE, "thickness")),
)
FIGURE_CASES = (1, 2, 3, 5)
NOISE = 0.01
# Part 2: the perturbed start.
PERTURBATION = {
    "elastic_modulus": 1.5,
    "pressure": 0.7,
    "radial_stiffness": 1.3,
    "tangential_stiffness": 0.8,
}
# Part 3: the unseen parameter set, and the noise of its noisy variant.
UNSEEN = {
    "elastic_modulus": 12.5e9,
    "pressure": 180e3,
    "radial_stiffness": 1.6e6,
    "tangential_stiffness": 0.75e6,
}
NOISES = (0.0, 0.001, 0.005)
DETAIL_NOISE = 0.001
RECOVERY_MODES = (range(6), range(3))


def shells(radial: Sequence[int], tangential: Sequence[int]) -> list[ModeTarget]:
    """Mode targets with a placeholder frequency."""
    return [ModeTarget(n=n, group="radial", freq_hz=1.0) for n in radial] + [
        ModeTarget(n=n, group="tangential", freq_hz=1.0) for n in tangential
    ]


def measured(
    model: identify.ForwardModel,
    params: TyreParams,
    targets: Sequence[ModeTarget],
    *,
    noise: float = 0.0,
    decimals: int | None = None,
) -> list[ModeTarget]:
    """The targets with the model's frequencies (times 1 + noise N(0,1), rounded)."""
    values = model.evaluate(params, targets)
    if noise:
        values = values * (1.0 + noise * np.random.default_rng(7).standard_normal(len(values)))
    if decimals is not None:
        values = np.round(values, decimals)
    return [
        ModeTarget(n=t.n, group=t.group, freq_hz=float(v))
        for t, v in zip(targets, values, strict=True)
    ]


def fmt(v: float) -> str:
    """A number for a table: inf as 'not identifiable'."""
    if not np.isfinite(v):
        return "not identifiable"
    return f"{v:.3g}"


def corr_table(free: Sequence[str], corr: np.ndarray) -> list[str]:
    """A correlation matrix as Markdown rows."""
    names = [SHORT[f] for f in free]
    lines = ["| | " + " | ".join(names) + " |", "|---" * (len(names) + 1) + "|"]
    for name, row in zip(names, corr, strict=True):
        cells = ["n/a" if not np.isfinite(v) else f"{v:+.3f}" for v in row]
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    return lines


def part1(fe_m: int) -> tuple[dict, list[str], dict]:
    """Identifiability tables; returns (data, markdown lines, figure panels)."""
    params = TyreParams()
    ring, fe = identify.RingModel(), identify.FEModel(m=fe_m)
    data, lines, panels = {}, [], {}
    all_names = [SHORT[f] for f in (*FREE, "density", "thickness")]
    lines.append(
        f"Relative standard error of each parameter for {NOISE:.0%} noise on every "
        "frequency (ring, eq. 3, at Table 1; FE: beam+string belt, consistent mass, "
        f"m = {fe_m}), and the condition number of the Jacobian:"
    )
    lines.append("")
    lines.append("| measured modes | model | " + " | ".join(all_names) + " | condition |")
    lines.append("|---" * (len(all_names) + 3) + "|")
    corr_lines = []
    for k, (name, radial, tangential, free) in enumerate(CASES):
        targets = shells(radial, tangential)
        for label, model in (("ring", ring), (f"FE m={fe_m}", fe)):
            if label != "ring" and k not in (2, 3):
                continue
            res = identify.identifiability(model, measured(model, params, targets), free, params)
            std = dict(zip(free, res.std_rel, strict=True))
            cells = [fmt(std[f]) if f in std else "fixed" for f in (*FREE, "density", "thickness")]
            lines.append(
                f"| {name} | {label} | " + " | ".join(cells) + f" | {fmt(res.condition)} |"
            )
            data[f"{name} ({label})"] = {
                "free": list(free),
                "std_rel": [float(s) for s in res.std_rel],
                "correlation": res.correlation.tolist(),
                "singular_values": res.singular_values.tolist(),
            }
            if label == "ring" and np.isfinite(res.std_rel).sum() > 1:
                corr_lines += ["", f"Correlation, {name} (ring):", ""]
                corr_lines += corr_table(free, res.correlation)
                if k in FIGURE_CASES:
                    panels[name] = ([SHORT[f] for f in free], res.correlation)
    return data, lines + corr_lines, panels


def fit_table(
    truth: TyreParams, start: TyreParams, result: identify.FitResult, truth_label: str
) -> list[str]:
    """Markdown rows: parameter, truth, start, fitted, error, std_rel."""
    lines = [
        f"| parameter | {truth_label} | start | fitted | error | std_rel |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for name, s in zip(result.free, result.std_rel, strict=True):
        t, s0, f = getattr(truth, name), getattr(start, name), getattr(result.params, name)
        lines.append(f"| {name} | {t:.6g} | {s0:.6g} | {f:.6g} | {f / t - 1:+.2e} | {fmt(s)} |")
    return lines


def part2(out: pathlib.Path) -> tuple[dict, list[str]]:
    """The paper's ring frequencies (0.01 Hz) fitted from a perturbed start."""
    table1 = TyreParams()
    ring = identify.RingModel()
    targets = measured(ring, table1, shells(*RECOVERY_MODES), decimals=2)
    start = table1.replace(**{k: getattr(table1, k) * f for k, f in PERTURBATION.items()})
    out.mkdir(parents=True, exist_ok=True)
    (out / "paper_ring_targets.json").write_text(
        json.dumps(targets_to_dict(targets), indent=2) + "\n", encoding="utf-8"
    )
    save_params(start, out / "perturbed_start.json")
    result = identify.fit(targets, FREE, ring, start)
    lines = [
        "Targets (eq. 3 at Table 1, rounded to 0.01 Hz): "
        + ", ".join(f"{t.label} {t.freq_hz:.2f} Hz" for t in targets)
        + ".",
        "",
        *fit_table(table1, start, result, "Table 1"),
        "",
        f"rms relative residual {result.rms_rel:.2e} (the rounding), converged: "
        f"{result.converged}; final costs of the {len(result.start_costs)} starts: "
        + ", ".join(f"{c:.2e}" for c in result.start_costs)
        + ".",
    ]
    return {
        "targets": targets_to_dict(targets),
        "start": start.to_dict(),
        **result.to_dict(),
    }, lines


def part3(fe_m: int, mujoco_m: int) -> tuple[dict, list[str]]:
    """An unseen parameter set recovered by the ring, FE and MuJoCo models."""
    truth = TyreParams().replace(**UNSEEN)
    start = TyreParams()
    models = [("ring", identify.RingModel()), (f"FE m={fe_m}", identify.FEModel(m=fe_m))]
    if mujoco_m:
        from tyremjc.sim.identify import MujocoModel

        models.append((f"MuJoCo m={mujoco_m}", MujocoModel(m=mujoco_m)))
    data, lines = {}, []
    summary = [
        "| model | data | max abs error | E | P0 | k_r | k_theta | max abs error / std_rel |",
        "|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for label, model in models:
        for noise in NOISES:
            if noise and label.startswith("MuJoCo"):
                continue
            targets = measured(model, truth, shells(*RECOVERY_MODES), noise=noise)
            t0 = time.perf_counter()
            result = identify.fit(targets, FREE, model, start)
            wall = time.perf_counter() - t0
            err = np.array([getattr(result.params, f) / getattr(truth, f) - 1 for f in FREE])
            kind = "exact" if not noise else f"{noise:.1%} noise"
            summary.append(
                f"| {label} | {kind} | {np.abs(err).max():.2e} | "
                + " | ".join(f"{e:+.2e}" for e in err)
                + (f" | {np.max(np.abs(err) / result.std_rel):.2f} |" if noise else " | - |")
            )
            data[f"{label}, {kind}"] = {
                "errors": err.tolist(),
                "wall_time_s": wall,
                **result.to_dict(),
            }
            if noise == DETAIL_NOISE:
                lines += ["", f"{label}, {kind}: fitted, standard errors, correlations:", ""]
                lines += fit_table(truth, start, result, "truth")
                lines += ["", *corr_table(FREE, result.correlation)]
    return data, summary + lines


def finite(obj: object) -> object:
    """The object with every non-finite float replaced by None (strict JSON)."""
    if isinstance(obj, dict):
        return {k: finite(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [finite(v) for v in obj]
    if isinstance(obj, float) and not np.isfinite(obj):
        return None
    return obj


def replace_block(text: str, name: str, lines: Sequence[str]) -> str:
    """Replaces the body between a named BEGIN/END marker pair."""
    pattern = re.compile(
        rf"(<!-- BEGIN identifiability:{name} -->\n).*?(<!-- END identifiability:{name} -->)",
        re.S,
    )
    if not pattern.search(text):
        raise ValueError(f"the doc lacks the markers of block {name!r}.")
    return pattern.sub(lambda m: m.group(1) + "\n".join(lines) + "\n" + m.group(2), text)


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--out", default="renders/figures", help="output folder")
    parser.add_argument("--doc", default=None, help="Markdown file whose blocks to rewrite")
    parser.add_argument("--fe-m", type=int, default=64, help="FE belt elements (default 64)")
    parser.add_argument(
        "--mujoco-m", type=int, default=32, help="MuJoCo tyre elements, 0 to skip (default 32)"
    )
    parser.add_argument("--dpi", type=int, default=110, help="PNG resolution")
    args = parser.parse_args(argv)
    out = pathlib.Path(args.out)
    blocks = ("tables", "paper", "unseen")
    if args.doc:  # the markers first, before any work
        text = pathlib.Path(args.doc).read_text(encoding="utf-8")
        for name in blocks:
            replace_block(text, name, [])

    data1, lines1, panels = part1(args.fe_m)
    data2, lines2 = part2(out)
    data3, lines3 = part3(args.fe_m, args.mujoco_m)
    fig = study_plots.plot_correlation(
        panels, title=f"correlation of the estimates (ring at Table 1, {NOISE:.0%} noise)"
    )
    png = plotting.save_figure(fig, out / "identifiability.png", dpi=args.dpi)
    data = {"identifiability": data1, "paper_ring": data2, "unseen": data3}
    json_path = out / "identifiability.json"
    json_path.write_text(json.dumps(finite(data), indent=1, allow_nan=False) + "\n")
    print(f"wrote {png} and {json_path}")
    print("\n".join(lines3[:8]))
    if args.doc:
        doc = pathlib.Path(args.doc)
        for name, lines in zip(blocks, (lines1, lines2, lines3), strict=True):
            text = replace_block(text, name, lines)
        doc.write_text(text, encoding="utf-8")
        print(f"rewrote the tables of {doc}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
