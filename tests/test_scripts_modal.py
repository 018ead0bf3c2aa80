import json


def test_validate_modes_script(tmp_path, load_script):
    script = load_script("validate_modes")
    argv = ["--out", str(tmp_path), "--m-list", "16", "--plot-m", "16", "--dpi", "40"]
    assert script.main(argv) == 0
    data = json.loads((tmp_path / "validate_modes.json").read_text())
    for row in data["table"]:
        # MuJoCo is the lumped FE twin (round-off only).
        assert row["max_rel_diff_mujoco_vs_fe_lumped"] < 1e-9
    assert "| beamstring | 16 |" in (tmp_path / "validation_table.md").read_text()
    assert (tmp_path / "mujoco_ring_ratios.png").stat().st_size > 1000


def test_bench_modal_runs(tmp_path, capsys, load_script):
    bench = load_script("bench")
    out = tmp_path / "BENCH.md"
    assert bench.main(["modal", "--m", "16", "--repeat", "1", "--write", str(out)]) == 0
    text = out.read_text()
    assert "<!-- bench:modal:begin -->" in text and "| 16 | 48 |" in text
