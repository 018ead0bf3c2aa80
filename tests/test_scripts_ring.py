"""Scripts are tests: scripts/ring_modes.py and scripts/ring_sensitivity.py end to end.

Also covers tyremjc/plotting.py, which the scripts drive.
"""

from __future__ import annotations

import json
import math
import pathlib

import pytest

from tyremjc.params import TyreParams
from tyremjc.theory import ring as reference
from tyremjc.viz import plotting

_SCRIPTS = pathlib.Path(__file__).resolve().parent.parent / "scripts"
# Table 1 frequencies are quoted to 0.1 Hz (DESIGN.md).
_TABLE1_ATOL_HZ = 0.05
_PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def _check_png(path: pathlib.Path) -> None:
    assert path.read_bytes()[:8] == _PNG_MAGIC
    assert 5_000 < path.stat().st_size < 500_000  # drawn, and small enough to commit


def test_ring_modes_script(tmp_path, capsys, load_script):
    script = load_script("ring_modes")
    assert script.main(["--out", str(tmp_path), "--dpi", "60"]) == 0
    for name in ("fig2a_ring_frequency_order.png", "fig2b_ring_participation.png"):
        _check_png(tmp_path / name)
    data = json.loads((tmp_path / "ring_modes.json").read_text())
    assert data["params"] == TyreParams().to_dict()
    fig2a, fig2b = data["fig2a"], data["fig2b"]
    assert len(fig2a["freq_hz"]) == 30 and len(fig2b["freq_hz"]) == 150
    assert fig2a["freq_hz"] == sorted(fig2a["freq_hz"])
    # First mode: torsional, 65.6 Hz; the breathing mode (tangential n = 0, ~612 Hz) is the
    # first tangential-group mode in frequency order (fig. 2a).
    assert (fig2a["n"][0], fig2a["group"][0]) == (0, "radial")
    assert fig2a["freq_hz"][0] == pytest.approx(65.6, abs=_TABLE1_ATOL_HZ)
    first_tan = fig2a["group"].index("tangential")
    assert fig2a["n"][first_tan] == 0
    assert fig2a["freq_hz"][first_tan] == pytest.approx(612.0, abs=0.5)
    assert "wrote" in capsys.readouterr().out


def test_ring_sensitivity_script(tmp_path, load_script):
    script = load_script("ring_sensitivity")
    assert script.main(["--out", str(tmp_path), "--dpi", "60", "--n-modes", "12"]) == 0
    for name in ("fig3_ring_sensitivity_radial.png", "fig4_ring_sensitivity_tangential.png"):
        _check_png(tmp_path / name)
    data = json.loads((tmp_path / "ring_sensitivity.json").read_text())
    assert data["n"] == list(range(12))
    assert set(data["change_pct"]) == set(reference.SENSITIVITY_FIELDS)
    assert data["base_hz"]["radial"][1] == pytest.approx(88.3, abs=_TABLE1_ATOL_HZ)
    # Torsional mode, eq. 7: f ~ sqrt(k_theta), so +-25 % gives 100 (sqrt(1 +- 0.25) - 1) %.
    kt = data["change_pct"]["tangential_stiffness"]["radial"]
    assert kt["0.75"][0] == pytest.approx(100 * (math.sqrt(0.75) - 1), rel=1e-12)
    assert kt["1.25"][0] == pytest.approx(100 * (math.sqrt(1.25) - 1), rel=1e-12)
    # Paper: the radial sidewall stiffness matters most for the n = 2 radial mode.
    kr = data["change_pct"]["radial_stiffness"]["radial"]["0.75"]
    assert min(range(12), key=kr.__getitem__) == 2


def test_scripts_read_params_file(tmp_path, load_script):
    params_file = tmp_path / "p.json"
    params_file.write_text('{"tangential_stiffness": 1.2974e6}')
    script = load_script("ring_modes")
    out = tmp_path / "out"
    assert script.main(["--out", str(out), "--params", str(params_file), "--dpi", "40"]) == 0
    data = json.loads((out / "ring_modes.json").read_text())
    mu = 8100 * 0.152 * 0.0031
    assert data["fig2a"]["freq_hz"][0] == pytest.approx(
        math.sqrt(1.2974e6 / mu) / (2 * math.pi), rel=1e-13
    )


@pytest.mark.parametrize("script", ["ring_modes", "ring_sensitivity"])
def test_script_help_is_the_docstring(script, capsys, load_script):
    module = load_script(script)
    with pytest.raises(SystemExit) as exc:
        module.main(["--help"])
    assert exc.value.code == 0
    out = capsys.readouterr().out
    assert "Usage:" in out and "Example:" in out


def test_plot_sensitivity_validates_arguments(params):
    results = [reference.sensitivity(params, "pressure", n_modes=3)]
    with pytest.raises(ValueError, match="group must be one of"):
        plotting.plot_sensitivity(results, "axial")
    with pytest.raises(ValueError, match="1 to 4"):
        plotting.plot_sensitivity(results * 5, "radial")


def test_plot_sensitivity_draws_one_bar_per_mode_and_factor(params):
    results = [reference.sensitivity(params, f, n_modes=7) for f in ("pressure", "density")]
    fig = plotting.plot_sensitivity(results, "tangential")
    visible = [ax for ax in fig.axes if ax.get_visible()]
    assert len(visible) == 2
    for ax, result in zip(visible, results, strict=True):
        heights = sorted(round(p.get_height(), 12) for p in ax.patches)
        expected = sorted(round(100 * v, 12) for v in result.relative_change[:, :, 1].ravel())
        assert heights == expected


def test_plotting_does_not_use_pyplot(params):
    """The figures live on their own Agg canvas: no pyplot figure manager is touched."""
    fig = plotting.plot_frequency_order(reference.frequency_ordered(params, 10))
    assert type(fig.canvas).__name__ == "FigureCanvasAgg"
    assert fig.canvas.manager is None  # pyplot figures get a manager
