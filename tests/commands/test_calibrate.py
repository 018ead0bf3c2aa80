"""`tyremjc calibrate` from the command line: the JSON report, the written file, refusals."""

from __future__ import annotations

import json

import pytest

from tests.theory.test_tir import MF52
from tests.theory.test_tir import MF61
from tests.theory.test_tir import SYNTHETIC_62
from tyremjc import cli
from tyremjc.sim.tyre_file import load_tyre_file


def test_calibrate_json_and_file(tmp_path, capsys):
    tir = tmp_path / "t62.tir"
    tir.write_text(SYNTHETIC_62)
    out = tmp_path / "tyre.toml"
    assert cli.main(["calibrate", "--tir", str(tir), "--out", str(out), "--m", "64", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert {"targets", "refused", "on_bound", "wall_time_s", "m", "out"} <= set(report)
    names = [t["name"] for t in report["targets"]]
    assert names[-3:] == ["vertical_stiffness_n_per_m", "freq_lat_hz", "freq_yaw_hz"]
    # Every target within 3 % (the vertical stiffness on its bound, +0.61 %, and said so).
    assert report["max_abs_residual"] < 0.03
    assert report["on_bound"] == ["sidewall.string_length"]
    assert "lateral_stiffness_n_per_m" in {r["name"] for r in report["refused"]}
    tyre = load_tyre_file(out)
    assert tyre.pretension.value == "equilibrium" and tyre.params.radius == 0.3035


def test_calibrate_text_and_refusal(tmp_path, capsys):
    out = tmp_path / "tyre.toml"
    assert cli.main(["calibrate", "--tir", str(MF52), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "NOMPRES" in err and not out.exists()
    assert cli.main(["calibrate", "--tir", str(MF52), "--out", str(tmp_path / "t.json")]) == 2
    assert ".toml" in capsys.readouterr().err
    # The text report says why a target on its bound is not met, under its row (the
    # synthetic MF 6.2 file's vertical stiffness is below the softest string sidewall's).
    tir = tmp_path / "t62.tir"
    tir.write_text(SYNTHETIC_62)
    assert cli.main(["calibrate", "--tir", str(tir), "--out", str(out)]) == 0
    lines = capsys.readouterr().out.splitlines()
    row = next(i for i, x in enumerate(lines) if x.strip().startswith("vertical_stiffness"))
    assert "ON BOUND" in lines[row]
    assert lines[row + 1].strip().startswith("why: the softest string sidewall")


def test_the_calibration_model_is_mujocos(capsys):
    """The theory the calibration fits (Table 1, inflated equilibrium) against the MuJoCo
    belt (m = 64, 3-D, inverse method; the point-load stiffness in 2-D)."""
    from tyremjc.sim.tir_calibration import model_values
    from tyremjc.sim.tyre_file import TyreFile

    theory = model_values(TyreFile())
    argv = ["modes", "--dims", "3", "-m", "64", "--method", "inverse"]
    assert cli.main([*argv, "--pretension", "equilibrium", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]

    def first(n: int, group: str) -> float:
        return next(x["freq_hz"] for x in modes if x["n"] == n and x["group"] == group)

    # Measured: n = 0 lateral 5e-11, n = 1 lateral -3.03e-5, n = 0 rotation -4.45e-6.
    assert abs(first(0, "lateral") / theory["freq_lat_hz"] - 1) < 2e-10
    assert abs(first(1, "lateral") / theory["freq_yaw_hz"] - 1) < 1e-4
    assert abs(first(0, "radial") / theory["freq_windup_hz"] - 1) < 1.5e-5
    argv = ["stiffness", "--direction", "vertical", "-m", "64", "--pretension", "equilibrium"]
    assert cli.main([*argv, "--json"]) == 0
    k = json.loads(capsys.readouterr().out)["stiffness"]
    # Measured -0.81 % (the m = 64 belt against the continuous ring).
    assert abs(k / theory["vertical_stiffness_n_per_m"] - 1) < 2.5e-2


def test_a_calibrated_tyre_runs_in_equilibrium_with_its_own_sidewall(tmp_path, capsys):
    """ExternData's 205/60R15 (R = 0.3035 m, L0 = 113 mm): the MuJoCo belt in equilibrium
    (m = 64, 3-D inverse; point-load stiffness 2-D) against the ring of that geometry."""
    from tyremjc.sim.tir_calibration import model_values

    out = tmp_path / "tyre.toml"
    assert cli.main(["calibrate", "--tir", str(MF61), "--out", str(out)]) == 0
    capsys.readouterr()
    tyre = load_tyre_file(out)
    assert tyre.params.radius == 0.3035 and tyre.model_config().sidewall is not None
    theory = model_values(tyre)
    common = ["-m", "64", "--pretension", "equilibrium", "--params", str(out), "--json"]
    assert cli.main(["modes", "--dims", "3", "--method", "inverse", *common]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]

    def first(n: int, group: str) -> float:
        return next(x["freq_hz"] for x in modes if x["n"] == n and x["group"] == group)

    # Measured: n = 0 lateral 5.4e-11, n = 1 lateral -3.78e-5, n = 0 rotation -4.35e-6.
    assert abs(first(0, "lateral") / theory["freq_lat_hz"] - 1) < 2e-10
    assert abs(first(1, "lateral") / theory["freq_yaw_hz"] - 1) < 1.2e-4
    assert abs(first(0, "radial") / theory["freq_windup_hz"] - 1) < 1.5e-5
    assert cli.main(["stiffness", "--direction", "vertical", *common]) == 0
    result = json.loads(capsys.readouterr().out)
    # Measured -1.14 % (m = 64 against the continuous ring of the same geometry).
    assert abs(result["stiffness"] / theory["vertical_stiffness_n_per_m"] - 1) < 3.5e-2
    assert abs(result["relative_error"]) < 3.5e-2


def test_equilibrium_with_a_flat_file_at_another_radius_names_the_tyre_file(tmp_path, capsys):
    """A flat file has no [sidewall]: the paper's does not fit R = 0.3035 m (one line)."""
    flat = tmp_path / "p.json"
    flat.write_text(json.dumps({"radius": 0.3035}))
    argv = ["stiffness", "--direction", "vertical", "--pretension", "equilibrium"]
    assert cli.main([*argv, "--params", str(flat), "-m", "16"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "0.3035" in err[0] and "give --params a tyre file" in err[0], err
    assert "not an option" not in err[0]


RIG_SHORT = ["--duration", "0.25", "--window", "0.1", "--workers", "1"]


def test_calibrate_rig_fits_the_slip_stiffness_and_cornering_remeasures_it(tmp_path, capsys):
    """--rig on ExternData's 205/60R15 (m = 64, 0.25 s per run): the tread's bristle
    stiffness fitted to the file's Kxk; then `tyremjc cornering` on the written file (its
    own plumbing: the file's tread, pretension, sidewall) re-measures Kxk at -+0.005."""
    from tyremjc.theory.magic_formula import MagicFormula
    from tyremjc.theory.magic_formula import steady_state
    from tyremjc.theory.tir import read_tir

    out = tmp_path / "tyre.toml"
    argv = ["calibrate", "--tir", str(MF61), "--out", str(out), "--rig", *RIG_SHORT]
    argv += ["--roll-duration", "0.6", "--json"]  # (the default 1.6 s: docs/calibration.md)
    assert cli.main([*argv, "--fit-cornering"]) == 0
    captured = capsys.readouterr()
    report = json.loads(captured.out)
    # The estimate before the rig work, then one progress line per evaluation.
    err = captured.err.splitlines()
    assert "Kxk (slip rig)" in err[0] and "LATERAL" not in err[0]
    assert "rolling resistance (free roll)" in err[0] and "--fit-cornering" in err[0]
    assert "s of CPU" in err[0] and "up to 8 evaluations" in err[0] and "--max-minutes 10" in err[0]
    target, rolling, across = report["targets"][-3:]
    assert target["name"] == "longitudinal_slip_stiffness_n"
    assert rolling["name"] == "rolling_resistance_n"
    assert across["name"] == "cornering_stiffness_n_per_rad"
    evaluations = target["evaluations"] + rolling["evaluations"] + across["evaluations"]
    assert sum(" evaluation " in line for line in err) == evaluations
    assert sum("rolling resistance of the final tyre" in line for line in err) == 1
    kxk_file = steady_state(MagicFormula.from_tir(read_tir(MF61))).kxk_n
    assert target["tir"] == kxk_file
    assert abs(target["residual"]) < 0.01 and not target["on_bound"]
    assert target["parameter"] == "tread.brush_tangential_stiffness" and target["wall_time_s"] > 0
    # Measured: 3 evaluations (2e7 -> 1.268e7 -> 1.208e7 N/m^2, Kxk -0.04 %).
    assert target["evaluations"] <= 5
    assert target["wall_time_s"] <= report["wall_time_s"] and report["rig"]["duration_s"] == 0.25
    refused = {r["name"]: r for r in report["refused"]}
    assert "longitudinal_slip_stiffness_n" not in refused
    assert "rolling_resistance_n" not in refused
    rr_file = steady_state(MagicFormula.from_tir(read_tir(MF61))).rolling_resistance_n
    assert rolling["tir"] == rr_file
    assert abs(rolling["residual"]) < 0.01 and not rolling["on_bound"]
    # Measured: 4 evaluations (sidewall damping 2000 -> 316 N s/m^2 at 0.6 s rolls).
    assert rolling["parameter"] == "rubber.sidewall_damping" and rolling["evaluations"] <= 6
    tyre = load_tyre_file(out)
    assert tyre.rubber.sidewall_damping == rolling["value"]
    assert tyre.rubber.belt_damping == pytest.approx(2e-6 * rolling["value"] / 2000.0, rel=1e-12)
    assert tyre.tread.brush_tangential_stiffness == target["value"]
    # --fit-cornering: the tread across fitted to |Kya| last (the bristles along kept).
    kya_file = abs(steady_state(MagicFormula.from_tir(read_tir(MF61))).kya_n_per_rad)
    assert across["tir"] == kya_file and abs(across["residual"]) < 0.01
    assert across["parameter"] == "tread.brush_lateral_stiffness" and not across["on_bound"]
    assert tyre.tread.brush_lateral_stiffness == across["value"]
    # Measured: 3 evaluations; the tread across 0.65 of the tread along (by hand before).
    assert across["evaluations"] <= 5 and across["value"] < target["value"]
    # The independent run on the written file.
    speed_kmh = 16.7 * 3.6  # LONGVL
    corner = ["cornering", "--slip-angles-deg=0", "--slips=-0.005,0.005", "--params", str(out)]
    corner += ["-m", "64", "--pretension", "equilibrium", "--load-n", "4000"]
    corner += ["--speed-kmh", repr(speed_kmh), *RIG_SHORT, "--json"]
    assert cli.main(corner) == 0
    fx = json.loads(capsys.readouterr().out)["fx_n"][0]
    kxk = (fx[1] - fx[0]) / 0.01
    assert abs(kxk / kxk_file - 1) < 0.01
    # The fit measured Kxk with the tread across still isotropic; the written file has it
    # fitted (0.65 of it), and the automatic step, whose bound holds the tread's lateral
    # stiffness, differs: measured 3.2e-5 (1e-6 before the bound had the tread).
    assert kxk == pytest.approx(target["model"], rel=1e-4)
    # `tyremjc roll` on the written file (its [rubber] dampers) re-measures the resistance.
    roll = ["roll", "--dims", "3", "--params", str(out), "-m", "64", "--pretension"]
    roll += ["equilibrium", "--load-n", "4000", "--speed-kmh", repr(speed_kmh), "--json"]
    assert cli.main([*roll, "--duration", "0.6", "--window", "0.3"]) == 0  # --roll-duration
    rr = json.loads(capsys.readouterr().out)["rolling_resistance_n"]
    assert abs(rr / rr_file - 1) < 0.01
    # Measured on the isotropic tread, re-run with the tread across fitted: the step differs
    # as for Kxk above, measured -3.0e-4 (1e-6 before).
    assert rr == pytest.approx(rolling["model"], rel=1e-3)
    # `tyremjc cornering` on the written file re-measures the fitted cornering stiffness.
    corner = ["cornering", "--slip-angles-deg=1", "--params", str(out), "-m", "64"]
    corner += ["--pretension", "equilibrium", "--load-n", "4000"]
    corner += ["--speed-kmh", repr(speed_kmh), *RIG_SHORT, "--json"]
    assert cli.main(corner) == 0
    c_fa = json.loads(capsys.readouterr().out)["cornering_stiffness_n_per_rad"]
    assert abs(c_fa / kya_file - 1) < 0.01
    assert c_fa == pytest.approx(across["model"], rel=1e-6)


def test_calibrate_rig_remeasures_the_slip_targets_after_the_bending_fit(tmp_path, capsys):
    """ExternData's MF 6.1 file with an MF-Swift [STRUCTURAL] section appended (TNO's values
    for the same 205/60R15): Kxk and the rolling resistance fitted, then LATERAL_STIFFNESS
    by EI_y; the two slip-rig targets are reported as measured on the written tyre, which
    `tyremjc cornering` and `tyremjc roll` on the written file give again (1e-6)."""
    text = MF61.read_text() + (
        "\n[STRUCTURAL]\nLATERAL_STIFFNESS = 157632.5\nFREQ_LAT = 41.47\nFREQ_YAW = 53.46\n"
    )
    tir = tmp_path / "mf61_structural.tir"
    tir.write_text(text)
    out = tmp_path / "tyre.toml"
    argv = ["calibrate", "--tir", str(tir), "--out", str(out), "--rig", *RIG_SHORT]
    assert cli.main([*argv, "--roll-duration", "0.6", "--json"]) == 0
    captured = capsys.readouterr()
    kxk, rolling, lateral = json.loads(captured.out)["targets"][-3:]
    assert lateral["parameter"] == "out_of_plane.lateral_bending_stiffness"
    assert abs(lateral["residual"]) < 0.01
    assert "Kxk of the final tyre (after EI_y)" in captured.err
    # Measured: EI_y 498.3 N m^2 in 2 evaluations (+0.03 %); then Kxk -0.46 % and the
    # rolling resistance +0.16 % on the written tyre (-0.17 % and +0.07 % before EI_y).
    for t in (kxk, rolling):
        assert "re-measured after the lateral plate's EI_y fit" in t["method"]
        assert t["residual"] == pytest.approx(t["model"] / t["tir"] - 1, rel=1e-12)
        assert abs(t["residual"]) < 0.015
    speed_kmh = 16.7 * 3.6  # LONGVL
    corner = ["cornering", "--slip-angles-deg=0", "--slips=-0.005,0.005", "--params", str(out)]
    corner += ["-m", "64", "--pretension", "equilibrium", "--load-n", "4000"]
    assert cli.main([*corner, "--speed-kmh", repr(speed_kmh), *RIG_SHORT, "--json"]) == 0
    fx = json.loads(capsys.readouterr().out)["fx_n"][0]
    assert (fx[1] - fx[0]) / 0.01 == pytest.approx(kxk["model"], rel=1e-6)
    roll = ["roll", "--dims", "3", "--params", str(out), "-m", "64", "--pretension"]
    roll += ["equilibrium", "--load-n", "4000", "--speed-kmh", repr(speed_kmh), "--json"]
    assert cli.main([*roll, "--duration", "0.6", "--window", "0.3"]) == 0
    rr = json.loads(capsys.readouterr().out)["rolling_resistance_n"]
    assert rr == pytest.approx(rolling["model"], rel=1e-6)


def test_calibrate_rig_refusals(tmp_path, capsys):
    """Above --max-minutes: refused with the estimate before any rig run, no file; m < 64."""
    out = tmp_path / "tyre.toml"
    argv = ["calibrate", "--tir", str(MF61), "--out", str(out), "--rig", "--max-minutes", "0.01"]
    assert cli.main(argv) == 2
    *notes, refusal = capsys.readouterr().err.splitlines()
    # The guard's work note may come first (56 runs of 0.4 s in the worst case); then one line.
    assert all(line.startswith("tyremjc: note: ") for line in notes) and len(notes) <= 1
    assert "--max-minutes 0.01" in refusal and "s of CPU" in refusal
    assert not out.exists()
    assert cli.main(["calibrate", "--tir", str(MF61), "--out", str(out), "--rig", "-m", "32"]) == 2
    assert ">= 64" in capsys.readouterr().err and not out.exists()
    assert cli.main(["calibrate", "--tir", str(MF61), "--out", str(out), "--fit-cornering"]) == 2
    assert "--fit-cornering needs --rig" in capsys.readouterr().err and not out.exists()
    assert cli.main(["calibrate", "--tir", str(MF61), "--out", str(out), "--keep-bending"]) == 2
    assert "--keep-bending needs --rig" in capsys.readouterr().err and not out.exists()
    # The synthetic MF 6.2 file has FREQ_LAT and FREQ_YAW: with --keep-bending k_w and
    # k_phi are the modes' and LATERAL_STIFFNESS is refused (naming them and the flag), and
    # no Fx coefficients: Kxk refused (naming them); no rig work at all.
    tir = tmp_path / "t62.tir"
    tir.write_text(SYNTHETIC_62)
    argv = ["calibrate", "--tir", str(tir), "--out", str(out), "--rig", "--keep-bending"]
    assert cli.main([*argv, "--json"]) == 0
    captured = capsys.readouterr()
    refused = {r["name"]: r["reason"] for r in json.loads(captured.out)["refused"]}
    assert "FREQ_LAT" in refused["lateral_stiffness_n_per_m"]
    assert "--keep-bending" in refused["lateral_stiffness_n_per_m"]
    assert "PCX1" in refused["longitudinal_slip_stiffness_n"]
    assert "nothing to fit" in captured.err and "evaluation 1" not in captured.err


def test_calibrate_rig_fits_the_lateral_stiffness_by_the_belts_bending(tmp_path, capsys):
    """--rig on the synthetic MF 6.2 file (TNO's [STRUCTURAL] numbers, the default
    tread): EI_y fitted to LATERAL_STIFFNESS on compare's lateral plate (m = 64) with k_w
    and k_phi fitted to FREQ_LAT and FREQ_YAW again at each EI_y; the plate re-run on the
    written file gives the fitted stiffness, and MuJoCo's own linearisation of the written
    tyre gives the modes the report states, FREQ_YAW short of the file's where the report
    says so."""
    from tyremjc.sim import tir_rig_lateral
    from tyremjc.theory.tir import read_tir

    tir = tmp_path / "t62.tir"
    tir.write_text(SYNTHETIC_62)
    out = tmp_path / "tyre.toml"
    argv = ["calibrate", "--tir", str(tir), "--out", str(out), "--rig", "--workers", "1"]
    assert cli.main([*argv, "--json"]) == 0
    captured = capsys.readouterr()
    report = json.loads(captured.out)
    targets = {t["name"]: t for t in report["targets"]}
    target = report["targets"][-1]
    assert target["name"] == "lateral_stiffness_n_per_m"
    assert target["parameter"] == "out_of_plane.lateral_bending_stiffness"
    # Measured: 3 evaluations (EI_y 9435 -> 169.7 -> 212.8 N m^2, +0.30 %). Before the
    # step's bound had the tread's twist stiffness, the third fell into a false dip of the
    # plate (-14 %: the step just past the stiffened twist's limit) and 8 did not converge.
    assert target["tir"] == 157632.5 and abs(target["residual"]) < 0.01
    assert target["evaluations"] <= 4 and not target["on_bound"]
    assert "LATERAL_STIFFNESS (plate)" in captured.err
    assert "by out_of_plane.lateral_bending_stiffness" in captured.err
    tyre = load_tyre_file(out)
    oop = tyre.params.out_of_plane
    assert oop.lateral_bending_stiffness == target["value"]
    assert oop.lateral_sidewall_stiffness == targets["freq_lat_hz"]["value"]
    assert oop.twist_sidewall_stiffness == targets["freq_yaw_hz"]["value"]
    read = read_tir(tir)
    c_y = tir_rig_lateral.measure_lateral_plate(tyre, read, m=64)
    assert c_y == pytest.approx(target["model"], rel=1e-6)
    # The modes of the written tyre from MuJoCo's linearisation (m = 64, inverse method)
    # against the report's ring values (measured at Table 1: 2e-10 and 3e-5, the test of
    # the calibration model above).
    argv = ["modes", "--dims", "3", "-m", "64", "--method", "inverse", "--params", str(out)]
    assert cli.main([*argv, "--pretension", "equilibrium", "--json"]) == 0
    modes = json.loads(capsys.readouterr().out)["modes"]

    def first(n: int) -> float:
        return next(x["freq_hz"] for x in modes if x["n"] == n and x["group"] == "lateral")

    assert abs(first(0) / targets["freq_lat_hz"]["model"] - 1) < 1e-6
    assert abs(first(1) / targets["freq_yaw_hz"]["model"] - 1) < 1e-3
    yaw = targets["freq_yaw_hz"]
    assert yaw["on_bound"] == (yaw["residual"] < -1e-6)
    if yaw["on_bound"]:  # measured: 50.64 Hz, -5.3 %, the locked twist's 50.69 Hz
        assert "FREQ_YAW out of reach" in yaw["bound_reason"]
    assert yaw["residual"] == pytest.approx(yaw["model"] / 53.46 - 1, rel=1e-12)


def test_calibrate_rig_fits_the_lateral_plate_stiffness(tmp_path, capsys):
    """The synthetic MF 6.2 file without FREQ_LAT and FREQ_YAW (as an MF 6.2 file without
    MF-Swift's modes): k_w fitted to LATERAL_STIFFNESS on compare's lateral plate (m = 64);
    the plate re-run on the written file gives the same stiffness."""
    from tyremjc.sim import cornering
    from tyremjc.sim import tir_compare
    from tyremjc.theory.tir import read_tir

    lines = SYNTHETIC_62.splitlines()
    tir = tmp_path / "t62.tir"
    tir.write_text("\n".join(x for x in lines if not x.startswith(("FREQ_LAT", "FREQ_YAW"))))
    out = tmp_path / "tyre.toml"
    argv = ["calibrate", "--tir", str(tir), "--out", str(out), "--rig", "--workers", "1"]
    assert cli.main([*argv, "--json"]) == 0
    captured = capsys.readouterr()
    report = json.loads(captured.out)
    target = report["targets"][-1]
    assert target["name"] == "lateral_stiffness_n_per_m"
    assert target["parameter"] == "out_of_plane.lateral_sidewall_stiffness"
    # Measured: 3 evaluations (k_w 2.59e5 -> 1.989e5 -> 1.746e5 N/m^2, +0.22 %).
    assert target["tir"] == 157632.5 and abs(target["residual"]) < 0.01
    assert target["evaluations"] <= 5 and not target["on_bound"]
    assert "LATERAL_STIFFNESS (plate)" in captured.err.splitlines()[0]
    tyre = load_tyre_file(out)
    assert tyre.params.out_of_plane.lateral_sidewall_stiffness == target["value"]
    read = read_tir(tir)
    c_y = cornering.plate_lateral_stiffness(
        tyre.model_params(), tir_compare.rig_options(tyre, read, m=64)
    )["lateral_stiffness_n_per_m"]
    assert abs(c_y / 157632.5 - 1) < 0.01
    assert c_y == pytest.approx(target["model"], rel=1e-6)
    # The check, not a fit: the written tyre's loaded vertical plate beside VERTICAL_STIFFNESS
    # (fitted by the zero-load proxy), re-run here on compare's rig tyre.
    from tyremjc.sim import stiffness

    (check,) = report["checks"]
    assert check["name"] == "vertical_plate_stiffness_n_per_m"
    assert check["tir"] == read.vertical_stiffness_n_per_m
    assert check["ratio"] == pytest.approx(check["model"] / check["tir"], rel=1e-15)
    options = tir_compare.rig_options(tyre, read, m=64)
    k_z, _ = stiffness.plate_vertical_brush(
        tyre.model_params(), load=options.load, tyre=options.tyre
    )
    assert k_z == pytest.approx(check["model"], rel=1e-6)
    assert "check: the vertical plate at FNOMIN" in captured.err
