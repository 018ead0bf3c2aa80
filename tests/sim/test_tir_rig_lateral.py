"""LATERAL_STIFFNESS's lever (EI_y or k_w), the saturated twist, the modes refitted at EI_y."""

from __future__ import annotations

import dataclasses
import math

import pytest

from tests.theory.test_tir import SYNTHETIC_62
from tyremjc.sim import tir_rig_lateral as lat
from tyremjc.sim.tir_calibration import OUT_OF_PLANE_BOUNDS
from tyremjc.sim.tir_calibration import calibrate_from_tir
from tyremjc.sim.tir_calibration import model_values
from tyremjc.theory.tir import parse_tir


def _without(*prefixes: str):
    lines = SYNTHETIC_62.splitlines()
    return parse_tir("\n".join(x for x in lines if not x.startswith(prefixes)))


@pytest.fixture(scope="module")
def quick():
    return calibrate_from_tir(parse_tir(SYNTHETIC_62))


def test_the_lever_follows_what_the_file_fixes():
    # The modes set k_w and k_phi: EI_y fits the plate; --keep-bending refuses it, naming
    # the modes and the flag; without the modes k_w fits it; without the target, nothing.
    tir = parse_tir(SYNTHETIC_62)
    assert lat.lateral_lever(tir) == "EI_y" and lat.lateral_plan(tir) == ""
    assert lat.lateral_lever(tir, bending=False) == ""
    reason = lat.lateral_plan(tir, bending=False)
    assert "FREQ_LAT and FREQ_YAW" in reason and "--keep-bending" in reason
    assert lat.lateral_lever(_without("FREQ_YAW")) == "EI_y"
    assert "FREQ_LAT" in lat.lateral_plan(_without("FREQ_YAW"), bending=False)
    assert lat.lateral_lever(_without("FREQ_LAT", "FREQ_YAW"), bending=False) == "k_w"
    bare = _without("LATERAL_STIFFNESS")
    assert lat.lateral_lever(bare) == "" and "LATERAL_STIFFNESS" in lat.lateral_plan(bare)


def test_the_tilt_sees_the_sum_of_bending_and_torsion(quick):
    """The docstring's premise: the n = 1 mode depends on EI_y + GJ only (DESIGN.md's K
    matrix at n = 1), the n = 0 translation on neither; so EI_y is the lever the modes
    leave. Measured: 1e-15 relative on moving 90 % of EI_y into GJ."""
    tyre = quick.tyre
    oop = tyre.model_params().out_of_plane
    shift = 0.9 * oop.lateral_bending_stiffness
    moved = dataclasses.replace(
        tyre,
        params=tyre.params.replace(
            lateral_bending_stiffness=oop.lateral_bending_stiffness - shift,
            torsional_stiffness=oop.torsional_stiffness + shift,
        ),
    )
    a, b = model_values(tyre), model_values(moved)
    assert b["freq_yaw_hz"] == pytest.approx(a["freq_yaw_hz"], rel=1e-12)
    assert b["freq_lat_hz"] == pytest.approx(a["freq_lat_hz"], rel=1e-12)
    # ... while EI_y alone moves the tilt (the lever has something to trade).
    soft, _ = lat.modes_at_bending(tyre, 0.03 * oop.lateral_bending_stiffness, None, None)
    assert model_values(soft)["freq_yaw_hz"] < 0.99 * a["freq_yaw_hz"]


def test_a_soft_belt_saturates_the_twist_short_of_freq_yaw(quick):
    """At 0.03 of the default EI_y the n = 1 mode cannot reach FREQ_YAW (53.46 Hz) even
    with the twist locked: k_phi is left where the mode is 1e-3 below the locked twist's,
    not on the 1e8 bound, and the flag says the target is not met."""
    tyre = quick.tyre
    ei = 0.03 * tyre.model_params().out_of_plane.lateral_bending_stiffness
    fitted, flags = lat.modes_at_bending(tyre, ei, 41.47, 53.46)
    high = OUT_OF_PLANE_BOUNDS["twist_sidewall_stiffness"][1]
    k_phi = fitted.params.out_of_plane.twist_sidewall_stiffness
    assert flags["twist_sidewall_stiffness"] and not flags["lateral_sidewall_stiffness"]
    assert k_phi < 1e-2 * high
    locked = dataclasses.replace(
        fitted, params=fitted.params.replace(twist_sidewall_stiffness=high)
    )
    f_sat, f_locked = model_values(fitted)["freq_yaw_hz"], model_values(locked)["freq_yaw_hz"]
    assert f_sat / f_locked == pytest.approx(1 - lat.TWIST_SATURATION, rel=1e-9)
    assert f_locked < 53.46
    # FREQ_LAT still exact: the n = 0 translation is k_w's alone.
    assert model_values(fitted)["freq_lat_hz"] == pytest.approx(41.47, rel=1e-9)
    # The quick calibration's mode targets rebuilt at the new EI_y: residuals and flags.
    targets = {t.name: t for t in lat.refitted_modes(quick.targets, fitted, flags)}
    yaw = targets["freq_yaw_hz"]
    assert yaw.model == pytest.approx(f_sat, rel=1e-15) and yaw.on_bound
    assert yaw.residual == pytest.approx(f_sat / 53.46 - 1, rel=1e-12) and yaw.value == k_phi
    assert "saturated" in yaw.method and not targets["freq_lat_hz"].on_bound
    assert abs(targets["freq_lat_hz"].residual) < 1e-9


def test_a_stiff_enough_belt_meets_both_modes(quick):
    # At 0.3 of the default EI_y k_phi still meets FREQ_YAW inside its bounds.
    tyre = quick.tyre
    ei = 0.3 * tyre.model_params().out_of_plane.lateral_bending_stiffness
    fitted, flags = lat.modes_at_bending(tyre, ei, 41.47, 53.46)
    assert not any(flags.values())
    values = model_values(fitted)
    assert values["freq_yaw_hz"] == pytest.approx(53.46, rel=1e-9)
    assert math.isclose(fitted.params.out_of_plane.lateral_bending_stiffness, ei)


def test_the_default_bending_is_the_belts_whatever_the_file_holds(quick):
    # Whatever EI_y the tyre file holds (a --rig calibration fits it), the fit's start and
    # bounds and the sensitivity script's rows scale E d b^3 / 12 of its belt (DESIGN.md).
    tyre = quick.tyre
    p = tyre.model_params()
    by_hand = p.elastic_modulus * p.thickness * p.width**3 / 12
    fitted = dataclasses.replace(tyre, params=tyre.params.replace(lateral_bending_stiffness=1.0))
    assert fitted.model_params().out_of_plane.lateral_bending_stiffness == 1.0
    assert lat.default_bending(fitted) == pytest.approx(by_hand, rel=1e-14)
