"""`tyremjc compare`: the JSON contract, refusals by name, a small run against the commands
that compute the same quantities on their own (`tyremjc cornering`, `tyremjc ring`)."""

from __future__ import annotations

import json

import pytest

from tests.test_reliability_commands import replace_work
from tests.theory.test_tir import MF61
from tests.theory.test_tir import SYNTHETIC_62
from tyremjc import cli
from tyremjc.commands import compare
from tyremjc.sim import tir_compare
from tyremjc.theory.magic_formula import MagicFormula
from tyremjc.theory.magic_formula import steady_state
from tyremjc.theory.tir import parse_tir
from tyremjc.theory.tir import read_tir

NAMES = [
    "freq_long_hz",
    "longitudinal_stiffness_n_per_m",
    "cornering_stiffness_n_per_rad",
    "camber_stiffness_n_per_rad",
    "pneumatic_trail_m",
    "relaxation_length_longitudinal_m",
    "relaxation_length_lateral_m",
    "peak_fy_ratio",
    "lateral_stiffness_n_per_m",
    "yaw_stiffness_nm_per_rad",
]
# ExternData's sample.tir has no [STRUCTURAL]: these have no file value (its relaxation
# lengths come from its PTX/PTY coefficients instead).
NO_STRUCTURAL = [
    "freq_long_hz",
    "longitudinal_stiffness_n_per_m",
    "lateral_stiffness_n_per_m",
    "yaw_stiffness_nm_per_rad",
]
SHORT = ["--m", "64", "--duration", "0.25", "--window", "0.1", "--workers", "1"]


@pytest.fixture(scope="module")
def tyre(tmp_path_factory):
    """ExternData's 205/60R15 calibrated (inflated equilibrium, R = 0.3035 m)."""
    out = tmp_path_factory.mktemp("compare") / "tyre.toml"
    assert cli.main(["calibrate", "--tir", str(MF61), "--out", str(out)]) == 0
    return out


def _one_line_error(capsys, argv: list[str]) -> str:
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("tyremjc compare: error:"), err
    return err[0]


@pytest.mark.parametrize(
    ("extra", "words"),
    [
        (["--m", "62"], "--m must be >= 64"),
        (["--m", "63"], "--m 63: m (number of belt elements) must be even"),
        (["--duration", "0"], "--duration must be in (0, 10] s"),
        (["--window", "nan"], "--window must be in (0, 10] s"),
        (["--workers", "0"], "--workers must be in [1, 256]"),
    ],
)
def test_bad_options_are_refused_by_name(tyre, extra, words, capsys, monkeypatch):
    replace_work(monkeypatch)
    line = _one_line_error(capsys, ["compare", "--tir", str(MF61), "--params", str(tyre), *extra])
    assert words in line


def test_bad_files_are_refused_by_name(tyre, tmp_path, capsys, monkeypatch):
    replace_work(monkeypatch)
    flat = tmp_path / "flat.json"
    flat.write_text(json.dumps({"radius": 0.3}))
    line = _one_line_error(capsys, ["compare", "--tir", str(MF61), "--params", str(flat)])
    assert "needs a tyre file" in line and "flat.json" in line and "not an option" not in line
    missing = tmp_path / "none.tir"
    line = _one_line_error(capsys, ["compare", "--tir", str(missing), "--params", str(tyre)])
    assert "none.tir" in line
    no_load = tmp_path / "no_fnomin.tir"
    no_load.write_text(
        "\n".join(li for li in SYNTHETIC_62.splitlines() if not li.startswith("FNOMIN"))
    )
    line = _one_line_error(capsys, ["compare", "--tir", str(no_load), "--params", str(tyre)])
    assert "FNOMIN" in line


def test_the_estimate_comes_before_the_rigs(tyre, capsys, monkeypatch):
    replace_work(monkeypatch)
    from tests.test_reliability_commands import Reached

    with pytest.raises(Reached):
        cli.main(["compare", "--tir", str(MF61), "--params", str(tyre), *SHORT])
    err = capsys.readouterr().err
    assert "rig runs of 0.25 s at m = 64" in err and "s of CPU" in err


def test_a_short_run_keys_plot_and_the_commands_of_the_same_quantities(
    tyre, tmp_path, capsys, monkeypatch
):
    # Fewer sweep points than the default (each point is an independent run).
    monkeypatch.setattr(tir_compare, "ALPHAS_DEG", (2.0, 8.0))
    monkeypatch.setattr(tir_compare, "SLIPS", (-0.005, 0.005, 0.05))
    plot = tmp_path / "compare.png"
    argv = ["compare", "--tir", str(MF61), "--params", str(tyre), *SHORT, "--plot", str(plot)]
    assert cli.main([*argv, "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert plot.stat().st_size > 10_000
    quantities = out["quantities"]
    assert [q["name"] for q in quantities] == NAMES
    by = {q["name"]: q for q in quantities}
    for q in quantities:
        assert {"name", "unit", "model", "tir", "ratio"} <= set(q)
        assert q["model"] > 0
        if q["name"] in NO_STRUCTURAL:
            assert q["tir"] is None and q["ratio"] is None and "[STRUCTURAL]" in q["note"]
        else:
            assert q["ratio"] == pytest.approx(q["model"] / q["tir"], rel=1e-15)
    # The file side is steady_state's (checked against the coefficients in tests/theory).
    ss = steady_state(MagicFormula.from_tir(read_tir(MF61)))
    assert by["cornering_stiffness_n_per_rad"]["tir"] == abs(ss.kya_n_per_rad)
    assert by["peak_fy_ratio"]["tir"] == ss.peak_fy_ratio
    assert out["conditions"]["fz_n"] == 4000.0 and out["conditions"]["pretension"] == "equilibrium"
    # The cornering stiffness is `tyremjc cornering`'s for the same tyre, load and speed
    # (its own option plumbing: the file's tread, pretension and sidewall).
    speed_kmh = out["conditions"]["speed_mps"] * 3.6
    corner = ["cornering", "--slip-angles-deg=2", "--params", str(tyre), "-m", "64"]
    corner += ["--pretension", "equilibrium", "--load-n", "4000", "--speed-kmh", repr(speed_kmh)]
    corner += ["--duration", "0.25", "--window", "0.1", "--workers", "1", "--json"]
    assert cli.main(corner) == 0
    c_fa = json.loads(capsys.readouterr().out)["cornering_stiffness_n_per_rad"]
    assert by["cornering_stiffness_n_per_rad"]["model"] == pytest.approx(c_fa, rel=1e-6)
    # FREQ_LONG: `tyremjc ring`'s n = 1 radial-group mode in the same inflated state.
    assert cli.main(["ring", "--params", str(tyre), "--pretension", "equilibrium", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]
    n1 = next(x["freq_hz"] for x in modes if x["n"] == 1 and x["group"] == "radial")
    assert by["freq_long_hz"]["model"] == pytest.approx(n1, rel=1e-12)
    # The MuJoCo belt's n = 1 translation sits above the ring's (the sidewall preload's
    # central-force stiffness; measured +6.73 % for this tyre, +2.99 % for Table 1).
    assert out["conditions"]["freq_long_mujoco_hz"] / n1 - 1 == pytest.approx(0.0673, abs=2e-3)
    # The yaw plate is `tyremjc stiffness --direction yaw`'s for the same tyre and load (the
    # command checks it against the bristles in series with the ring's Green's function).
    yaw = ["stiffness", "--direction", "yaw", "--contact", "plate", "--load-n", "4000"]
    yaw += ["--dims", "3", "--pretension", "equilibrium", "--params", str(tyre), "--json"]
    assert cli.main(yaw) == 0
    c_mz = json.loads(capsys.readouterr().out)["stiffness"]
    assert by["yaw_stiffness_nm_per_rad"]["model"] == pytest.approx(c_mz, rel=1e-6)
    compare._print_table(out)  # what the command prints without --json
    text = capsys.readouterr().out
    assert "cornering_stiffness_n_per_rad" in text and "no file value for freq_long_hz" in text


def test_the_file_side_takes_structural_where_the_file_has_it():
    """ExternData's file made MF-Swift (as tests/theory/test_magic_formula.py does, plus a
    FREQ_LONG): FREQ_LONG, LONGITUDINAL_STIFFNESS and the relaxation lengths K / c come
    from [STRUCTURAL] (steady_state's; no rig runs here)."""
    text = MF61.read_text().replace(
        "FITTYP                   = 61", "FITTYP                   = 62"
    )
    text += "[STRUCTURAL]\nLONGITUDINAL_STIFFNESS = 381913.4\nLATERAL_STIFFNESS = 157632.5\n"
    text += "YAW_STIFFNESS = 5000\nFREQ_LONG = 76.63\n"
    tir = parse_tir(text, source="mf62")
    mf = MagicFormula.from_tir(tir)
    values = tir_compare.file_values(tir, mf)
    ss = steady_state(mf)
    assert values["freq_long_hz"][0] == 76.63
    assert values["longitudinal_stiffness_n_per_m"][0] == 381913.4
    assert values["lateral_stiffness_n_per_m"][0] == 157632.5
    assert values["yaw_stiffness_nm_per_rad"][0] == 5000.0
    assert ss.sigma_kappa_m is not None and ss.sigma_alpha_m is not None
    assert values["relaxation_length_longitudinal_m"][0] == ss.sigma_kappa_m
    assert values["relaxation_length_lateral_m"][0] == ss.sigma_alpha_m
    assert values["camber_stiffness_n_per_rad"][0] == abs(ss.kyg0_n_per_rad)
    assert {name for name, _ in tir_compare.QUANTITIES} <= set(values)


def test_a_tyre_not_made_for_the_file_is_noted(tyre):
    from tyremjc.sim.tyre_file import TyreFile
    from tyremjc.sim.tyre_file import load_tyre_file

    tir = read_tir(MF61)
    assert tir_compare.mismatch_notes(load_tyre_file(tyre), tir) == []
    notes = tir_compare.mismatch_notes(TyreFile(), tir)  # Table 1: R0 0.31 m, 220 kPa
    assert len(notes) == 2 and "UNLOADED_RADIUS 0.3135" in notes[0] and "NOMPRES" in notes[1]
