"""`tyremjc stiffness` from the command line: the JSON contract and the refusals."""

from __future__ import annotations

import json

import pytest

from tyremjc import cli

CONTRACT = {"direction", "stiffness", "unit", "load_n", "contact"}


def _json(capsys, *argv: str) -> dict:
    assert cli.main(["stiffness", *argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_point_lateral_json(capsys):
    """The issue's check through the command: m = 128, 3-D, inflated (DESIGN.md's ring,
    1.9962e5 N/m); measured -2.60e-4."""
    out = _json(capsys, "--direction", "lateral", "--dims", "3", "--pretension", "inflated")
    assert CONTRACT <= set(out)
    assert out["direction"] == "lateral" and out["contact"] == "point"
    assert out["unit"] == "N/m" and out["load_n"] == 0.0 and out["m"] == 128
    assert out["reference_stiffness"] == pytest.approx(1.9962e5, rel=5e-5)
    assert abs(out["relative_error"]) < 8e-4


def test_point_yaw_unit_and_vertical_in_2d(capsys):
    yaw = _json(capsys, "--direction", "yaw", "--dims", "3", "-m", "64")
    assert yaw["unit"] == "N m/rad" and yaw["stiffness"] > 0
    vertical = _json(capsys, "--direction", "vertical", "-m", "64")
    assert vertical["dims"] == 2 and abs(vertical["relative_error"]) < 4e-2  # measured -1.33e-2


def test_plate_longitudinal_json(capsys):
    out = _json(capsys, "--direction", "longitudinal", "--contact", "plate", "--load-n", "3000")
    assert CONTRACT <= set(out)
    assert out["contact"] == "plate" and out["load_n"] == 3000.0 and out["m"] == 64
    assert abs(out["relative_error"]) < 5e-3  # measured -5.3e-4


def test_plate_yaw_json(capsys):
    """The plate turned about z: 3615.57 N m/rad at 3 kN, m = 64, against the bristles in
    series with the ring (3614.08, measured +4.1e-4), 1.1 % below the bristles alone."""
    out = _json(capsys, "--direction", "yaw", "--contact", "plate", "--dims", "3")
    assert CONTRACT <= set(out)
    assert out["direction"] == "yaw" and out["contact"] == "plate" and out["unit"] == "N m/rad"
    assert out["load_n"] == 3000.0 and out["dims"] == 3
    assert 0.97 < out["stiffness"] / out["brush_only_stiffness"] < 0.998
    assert abs(out["relative_error"]) < 1.2e-3


def test_human_output(capsys):
    assert cli.main(["stiffness", "--direction", "longitudinal", "-m", "64"]) == 0
    text = capsys.readouterr().out
    assert "longitudinal point stiffness" in text and "reference" in text


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--direction", "lateral"], "needs dims 3"),
        (["--direction", "yaw", "--dims", "2"], "needs dims 3"),
        (["--direction", "vertical", "--load-n", "100"], "--load-n applies to --contact plate"),
        (["--direction", "vertical", "--contact", "plate", "--load-n", "-5"], "--load-n must be"),
        (["--direction", "vertical", "--contact", "plate", "--load-n", "nan"], "--load-n must be"),
        (["--direction", "vertical", "--contact", "plate", "-m", "32"], "-m must be in"),
        (["--direction", "vertical", "-m", "1024"], "-m must be in"),
        (["--direction", "vertical", "-m", "63"], "even"),
        (["--direction", "vertical", "--dims", "4"], "--dims must be"),
        (["--direction", "vertical", "--pretension", "rope"], "--pretension must be"),
        (["--direction", "vertical", "--params", "/nonexistent.json"], "nonexistent"),
    ],
)
def test_bad_arguments_are_one_line_exit_2(capsys, argv, message):
    assert cli.main(["stiffness", *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and len(err.strip().splitlines()) == 1


def test_unknown_direction_is_an_argparse_error(capsys):
    with pytest.raises(SystemExit) as e:
        cli.main(["stiffness", "--direction", "sideways"])
    assert e.value.code == 2
    assert "invalid choice" in capsys.readouterr().err


def test_plate_takes_the_tyre_file_s_tread(tmp_path, capsys):
    """A tyre file's [tread] is the plate's (it was the rig's default whatever the file)."""
    import dataclasses

    from tyremjc.model.config import TreadParams
    from tyremjc.params import TyreParams
    from tyremjc.sim.stiffness import plate_stiffness

    soft = dataclasses.replace(TreadParams(), brush_lateral_stiffness=5e6)
    path = tmp_path / "soft.json"
    path.write_text(json.dumps({"tread": {"brush_lateral_stiffness": 5e6}}))
    argv = ["stiffness", "--direction", "lateral", "--contact", "plate", "--dims", "3"]
    assert cli.main([*argv, "--params", str(path), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)["stiffness"]
    want = plate_stiffness(TyreParams(), "lateral", load=3000.0, dims=3, tread=soft).stiffness
    default = plate_stiffness(TyreParams(), "lateral", load=3000.0, dims=3).stiffness
    assert got == pytest.approx(want, rel=1e-12)
    assert got < 0.95 * default  # the softer bristles in series with the carcass
