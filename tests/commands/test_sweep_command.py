"""Tests of ``tyremjc sweep`` (tyremjc/commands/sweep.py) through ``tyremjc.cli.main``."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest

from tyremjc import cli
from tyremjc.commands import sweep as sweep_command
from tyremjc.sim import sweep
from tyremjc.sim.drop import DROP_TYRE
from tyremjc.sim.drop import DropOptions

BASE = ["sweep", "-m", "16", "--duration", "0.03", "--threads", "1"]


@pytest.fixture(autouse=True)
def _registered(monkeypatch):
    # Until the command is listed in cli.COMMANDS.
    if "sweep" not in cli.COMMANDS:
        monkeypatch.setattr(cli, "COMMANDS", (*cli.COMMANDS, "sweep"))


def _run(capsys, argv):
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    return rc, out, err


def test_ranges():
    assert sweep_command.parse_range("--p", "165:275:55") == [165.0, 220.0, 275.0]
    assert sweep_command.parse_range("--p", "165:270:55") == [165.0, 220.0]
    assert sweep_command.parse_range("--p", "1,2.5") == [1.0, 2.5]
    assert sweep_command.parse_range("--p", "7") == [7.0]
    for text in ("a", "1:2", "1:2:3:4", "", "nan"):
        with pytest.raises(ValueError, match="--p"):
            sweep_command.parse_range("--p", text)
    with pytest.raises(ValueError, match="STEP > 0"):
        sweep_command.parse_range("--p", "5:1:1")


def test_table_plot_and_json_match_the_library(tmp_path, capsys):
    csv_path, png = tmp_path / "drops.csv", tmp_path / "drops.png"
    rc, out, err = _run(
        capsys,
        [
            *BASE,
            "--pressure-kpa",
            "180:260:80",
            "--load-n",
            "1000,3000",
            "--out",
            str(csv_path),
            "--plot",
            str(png),
        ],
    )
    assert rc == 0 and err == "" and "drop sweep: 4 cases" in out
    rows = list(csv.DictReader(csv_path.open()))
    # The library's sweep of the same grid (an independent call, no command line).
    drop = DropOptions(tyre=DROP_TYRE.replace(m=16))
    cases = sweep.grid(pressure=(180e3, 260e3), axle_load=(1000.0, 3000.0))
    ref = sweep.run(cases, drop, sweep.SweepOptions(duration=0.03))
    np.testing.assert_array_equal([float(r["peak_deflection"]) for r in rows], ref.peak_deflection)
    assert [float(r["axle_load"]) for r in rows] == [1000.0, 1000.0, 3000.0, 3000.0]
    assert png.read_bytes()[:4] == b"\x89PNG"
    rc, out, _ = _run(
        capsys,
        [
            *BASE,
            "--pressure-kpa",
            "180:260:80",
            "--load-n",
            "1000,3000",
            "--json",
            "--workers",
            "2",
        ],
    )
    doc = json.loads(out)
    assert doc["scenario"] == "drop" and doc["executor"] == "processes(2)"
    assert [c["peak_deflection"] for c in doc["cases"]] == [float(v) for v in ref.peak_deflection]


def test_json_table_file(tmp_path, capsys):
    path = tmp_path / "t.json"
    assert _run(capsys, [*BASE, "--radial-stiffness", "1.5e6,2e6", "--out", str(path)])[0] == 0
    doc = json.loads(path.read_text())
    assert [c["radial_stiffness"] for c in doc["cases"]] == [1.5e6, 2e6]
    assert doc["m"] == 16 and doc["formulation"] == "sms"


@pytest.mark.parametrize(
    ("extra", "match"),
    [
        (["--pressure-kpa", "abc"], "--pressure-kpa must be START:STOP:STEP"),
        (["--load-n", "3:1:1"], "--load-n needs STEP > 0"),
        (["--duration", "0"], "--duration must be in"),
        (["--out", "t.txt"], r"--out must end in \.csv or \.json"),
        (["--plot", "t.gif"], "--plot must end in"),
        (["--load-n", "-5"], "axle_load must be in"),
        (["--workers", "0"], "workers must be an integer >= 1"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, extra, match):
    rc, out, err = _run(capsys, [*BASE, *extra])
    assert rc == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and match.split("\\")[0] in err


def test_scenario_registry():
    assert set(sweep_command.SCENARIOS) == {"drop"}
    assert set(sweep_command.SCENARIOS["drop"].axes) == set(sweep_command.AXES)
