"""`tyremjc vehicle` from the command line."""

from __future__ import annotations

import contextlib
import io
import json

import pytest

from tyremjc import cli

KEYS = {
    "yaw_rate_rad_s",
    "lateral_acceleration_m_s2",
    "sideslip_deg",
    "wheel_loads_n",
    "understeer_gradient_deg_per_g",
    "yaw_rate_gain",
    "real_time_factor",
    "vehicle",
    "tyre",
}
VEHICLE_KEYS = {
    "mass_kg",
    "wheelbase_m",
    "cg_to_front_axle_m",
    "speed_mps",
    "front_cornering_stiffness_n_per_rad",
    "rear_cornering_stiffness_n_per_rad",
}


def _run(argv: list[str]) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        rc = cli.main(argv)
    return rc, out.getvalue(), err.getvalue()


def test_straight_json_and_out(tmp_path):
    rc, out, _ = _run(["vehicle", "--manoeuvre", "straight", "--json", "--out", str(tmp_path)])
    assert rc == 0
    result = json.loads(out)
    assert KEYS <= set(result) and VEHICLE_KEYS <= set(result["vehicle"])
    assert result["tyre"] == "point-brush"
    assert set(result["wheel_loads_n"]) == {"fl", "fr", "rl", "rr"}
    assert result["vehicle"]["front_cornering_stiffness_n_per_rad"] == 110e3  # two tyres
    assert result["understeer_gradient_deg_per_g"] is None
    assert len(result["out"]) == 2 and all((tmp_path / p).exists() for p in result["out"])


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--manoeuvre", "cleat"], "needs --tyres flexible"),
        (
            ["--tyres", "flexible", "--manoeuvre", "cleat", "--cleat-height-mm", "80"],
            "--cleat-height-mm",
        ),
        (["--manoeuvre", "slalom"], "--manoeuvre must be one of"),
        (["--video", "x.txt"], "--video"),
        (["--speed-kmh", "5"], "--speed-kmh must be in [20, 160]"),
        (["--speed-kmh", "nan"], "--speed-kmh"),
        (["--steer-deg", "30"], "--steer-deg must be in [-6, 6]"),
        (["--manoeuvre", "circle", "--steer-deg", "0"], "nonzero"),
        (["--front-cornering-stiffness", "-1"], "--front-cornering-stiffness"),
        (["--tyres", "solid"], "--tyres must be one of ['point', 'flexible']"),
        (["--tyres", "flexible", "--workers", "0"], "--workers must be in [1, 4]"),
        (["--tyres", "flexible", "--params", "/nonexistent.toml"], "nonexistent"),
    ],
)
def test_bad_arguments_exit_2_with_one_line(argv, message):
    rc, out, err = _run(["vehicle", *argv])
    assert rc == 2 and out == ""
    assert message in err and err.count("\n") == 1


def test_steer_past_the_grip_is_refused_before_work():
    rc, out, err = _run(
        ["vehicle", "--manoeuvre", "circle", "--speed-kmh", "160", "--steer-deg", "6"]
    )
    assert rc == 2 and "past 0.7 g" in err and err.count("\n") == 1
