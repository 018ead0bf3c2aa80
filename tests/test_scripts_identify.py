"""Scripts are tests: scripts/identifiability.py and scripts/sweep_scaling.py, small."""

from __future__ import annotations

import json

import pytest

from tyremjc.params import TyreParams
from tyremjc.params import load_params
from tyremjc.theory.targets import load_targets

_DOC = """# doc
<!-- BEGIN identifiability:tables -->
old
<!-- END identifiability:tables -->
text
<!-- BEGIN identifiability:paper -->
<!-- END identifiability:paper -->
<!-- BEGIN identifiability:unseen -->
<!-- END identifiability:unseen -->
"""


def test_identifiability_script(tmp_path, load_script):
    doc = tmp_path / "doc.md"
    doc.write_text(_DOC)
    script = load_script("identifiability")
    args = ["--out", str(tmp_path), "--doc", str(doc), "--fe-m", "16", "--mujoco-m", "0"]
    assert script.main([*args, "--dpi", "50"]) == 0
    assert (tmp_path / "identifiability.png").read_bytes()[:4] == b"\x89PNG"
    data = json.loads((tmp_path / "identifiability.json").read_text())
    # The paper's ring frequencies give Table 1 back from the perturbed start.
    paper = data["paper_ring"]
    for name, value in TyreParams().to_dict().items():
        assert paper["params"][name] == pytest.approx(value, rel=5e-4)
    assert load_params(tmp_path / "perturbed_start.json").to_dict() == paper["start"]
    assert len(load_targets(tmp_path / "paper_ring_targets.json")) == 9
    # Exact data of the unseen set come back; with 0.1 % noise within 1 %.
    for key, run in data["unseen"].items():
        limit = 1e-9 if "exact" in key else (0.01 if "0.1%" in key else 0.05)
        assert max(abs(e) for e in run["errors"]) < limit, key
    text = doc.read_text()
    assert "old" not in text and "| radial n = 0..3 | ring |" in text and "text" in text
    bad = tmp_path / "bad.md"
    bad.write_text("# no markers\n")
    with pytest.raises(ValueError, match="lacks the markers"):
        script.main([*args[:2], "--doc", str(bad), "--fe-m", "16", "--mujoco-m", "0"])


@pytest.mark.slow
def test_sweep_scaling_script(tmp_path, load_script):
    pytest.importorskip("distributed")
    doc = tmp_path / "d.md"
    doc.write_text("<!-- BEGIN scaling:table -->\n<!-- END scaling:table -->\n")
    script = load_script("sweep_scaling")
    argv = ["--m", "16", "--duration", "0.01", "--pressures", "2", "--repeat", "1"]
    assert script.main([*argv, "--out", str(tmp_path), "--doc", str(doc)]) == 0
    data = json.loads((tmp_path / "sweep_scaling.json").read_text())
    assert data["cases"] == 4 and all(data["identical"].values())
    assert "| Dask LocalCluster, 2 workers |" in doc.read_text()
