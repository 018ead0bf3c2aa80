"""Scripts are tests: scripts/fe_figures.py (figs. 5-10) and scripts/bench.py fe, small sizes."""

from __future__ import annotations

import json
import pathlib

import numpy as np

from tyremjc.params import TyreParams

_SCRIPTS = pathlib.Path(__file__).resolve().parent.parent / "scripts"
_PNG_MAGIC = b"\x89PNG\r\n\x1a\n"
FIGURES = (
    "fig5_fe_frequency_order",
    "fig6a_truss_participation",
    "fig6b_truss_ring_ratio",
    "fig7a_truss_discretization",
    "fig7b_truss_discretization_ratio",
    "fig8_beam_ring_ratio",
    "fig9a_beam_discretization",
    "fig9b_beam_discretization_ratio",
    "fig10_beamstring_ring_ratio",
)


def test_fe_figures_script(tmp_path, capsys, load_script):
    script = load_script("fe_figures")
    argv = ["--out", str(tmp_path), "--m-order", "16", "--m-large", "40"]
    argv += ["--m-list", "16,32", "--m-ref", "64", "--dpi", "40"]
    assert script.main(argv) == 0
    assert "beam+string/ring radial n=2" in capsys.readouterr().out
    for name in FIGURES:
        data = (tmp_path / f"{name}.png").read_bytes()
        assert data[:8] == _PNG_MAGIC and 3_000 < len(data) < 300_000, name
    data = json.loads((tmp_path / "fe_figures.json").read_text())
    assert data["params"] == TyreParams().to_dict()
    assert data["options"]["mass"] == "consistent"

    # Fig. 5a: the truss radial group ends below the breathing mode, so the tangential
    # group starts at frequency order m + 1 (section 4.2: "the 2nd modal group always
    # develops after the end of the first one").
    truss = data["fig5"]["truss"]
    assert len(truss["n"]) == 32
    assert truss["group"].index("tangential") == 16
    assert truss["freq_hz"] == sorted(truss["freq_hz"])
    assert len(data["fig5"]["beam"]["n"]) == 48

    # Fig. 10 at m = 40: n = 2 is already converged to the m = 200 value +3.11 %
    # (docs/fe_study.md; measured +3.09 % here).
    ratio = data["fig10"]["beamstring"]["ratio"]
    assert len(ratio) == 21
    np.testing.assert_allclose(ratio[2], 1.0311, atol=5e-4)
    # Fig. 9b: the beam matches the ring without pretension at low n (m = 32, n <= 4:
    # measured within 4e-4 for n = 1..3).
    beam = np.array(data["fig9"]["ratio_to_ring_p0"]["radial"]["32"])
    assert beam.size == 17
    assert np.all(np.abs(beam[1:4] - 1) < 1e-3)
    # Fig. 7b: coarser truss stiffer than the reference, ratios >= 1 (up to round-off).
    r16 = np.array(data["fig7"]["ratio_to_ref"]["radial"]["16"])
    assert r16.size == 9 and np.all(r16 > 0.999) and r16[-1] > 1.2


def test_bench_fe_updates_only_its_section(tmp_path, capsys, load_script):
    bench = load_script("bench")
    md = tmp_path / "BENCHMARKS.md"
    md.write_text(
        "# Benchmarks\n\n<!-- bench:fe:begin -->\nold table\n<!-- bench:fe:end -->\n\n"
        "## MuJoCo simulation\n\nkept\n"
    )
    out = tmp_path / "fe.json"
    argv = ["fe", "--m", "8,16", "--min-time", "0", "--max-repeat", "1"]
    assert bench.main([*argv, "--write", str(md), "--json", str(out)]) == 0
    capsys.readouterr()
    text = md.read_text()
    assert "old table" not in text and text.endswith("## MuJoCo simulation\n\nkept\n")
    assert text.count("<!-- bench:fe:begin -->") == 1
    assert "### lumped mass" in text and "### consistent mass" in text
    result = json.loads(out.read_text())
    lumped, consistent = result["tables"]
    assert [r["m"] for r in lumped["rows"]] == [8, 16]
    assert "banded" in lumped["solvers"] and "banded" not in consistent["solvers"]
    assert all(r[s] > 0 for r in lumped["rows"] for s in lumped["solvers"])
    assert result["machine"]["nproc"] >= 1 and result["machine"]["scipy"]
