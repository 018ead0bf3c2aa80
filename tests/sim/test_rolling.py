"""The rolling rig (tyremjc.sim.rolling, tyremjc.sim.slip) against its physics.

Free rolling at 60 km/h and 3 kN at the default m = 64 (sms): the vertical road force is
the applied load, the wheel's moment balance holds, the ripple and the rolling resistance
meet the issue's bounds, the power balance closes, and the slip curve is odd about its
free-rolling point with a slip stiffness near the brush model's closed form.
"""

from __future__ import annotations

import numpy as np
import pytest

from tyremjc.model.scene import Drum
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.sim import rolling
from tyremjc.sim import slip
from tyremjc.sim.tread import brush_slip_stiffness


@pytest.fixture(scope="module")
def params():
    return TyreParams()


@pytest.fixture(scope="module")
def free(params):
    return rolling.roll(params, rolling.RollOptions())


def test_free_rolling_is_steady_and_carries_the_load(free, params):
    s = free.summary()
    assert s["steady"]
    # Vertical equilibrium: the road carries the load (the axle force plus the tyre's
    # weight, gravity on); measured 0.01 %.
    assert s["fz_n"] == pytest.approx(3000.0, rel=3e-4)
    # The bound: Fz ripple at most 1 % RMS of the load (measured 0.43 %).
    assert s["fz_ripple_rms_n"] <= 0.01 * 3000.0
    assert s["rolling_resistance_n"] > 0
    # Free rolling: the servo holding the speed supplies the rolling resistance.
    assert free.mean("axle_fx") == pytest.approx(s["rolling_resistance_n"], rel=0.02)
    unloaded = params.radius + free.options.tyre.tread.radius
    assert s["loaded_radius_m"] < unloaded
    assert s["effective_rolling_radius_m"] < unloaded


def test_effective_rolling_radius_is_the_belt_radius(free, params):
    # The belt is nearly inextensible (membrane stiffness K / k_r R^2 = 28.2): it sets the
    # rolling radius, R_e = R (1 + 0.13 %), not the tread surface (R + 10 mm). Its mean
    # hoop strain is only 0.030 %; the patch's elements are stretched by 0.16 % and the
    # creep carrying the rolling resistance takes about 0.07 % back
    # (scripts/rolling_hoop_strain.py). Measured +1.29e-3 (m = 64), +1.47e-3 (m = 128).
    assert free.summary()["effective_rolling_radius_m"] / params.radius - 1 == pytest.approx(
        1.29e-3, abs=3e-4
    )


def test_power_balance_closes(free):
    # Rolling resistance times V against the power the model's damping (sidewall, beta K
    # on tendons and sms rows) and the tread (radial damping, bristle damping, sliding,
    # the springs of bristles leaving the road) dissipate; measured 0.9954 at m = 64 and
    # the default step (0.968 before issue 30, when the tread's couple did +19.8 W of
    # spurious work); issue 30 asks 1 %.
    assert free.summary()["power_balance"] == pytest.approx(1.0, abs=0.01)


def test_power_balance_converges_as_the_step_shrinks(params, free):
    # The rest is first order in the step: measured 0.99540 at h, 0.99990 at h / 2
    # (1.0013 at h / 4: -fx V / D then rests on the 0.09 N of the integrator's momentum
    # excess, docs/rolling.md).
    half = rolling.roll(params, rolling.RollOptions().with_tyre(timestep=0.5 * free.timestep))
    error = abs(free.summary()["power_balance"] - 1.0)
    assert abs(half.summary()["power_balance"] - 1.0) < 0.5 * error


def test_rolling_resistance_converged_in_m(params, free):
    # The bound: the default m within 5 % of m = 256 (measured 0.9 %).
    fine = rolling.roll(params, rolling.RollOptions().with_tyre(m=256))
    rr, rr_fine = free.summary()["rolling_resistance_n"], fine.summary()["rolling_resistance_n"]
    assert rr == pytest.approx(rr_fine, rel=0.015)
    assert fine.summary()["fz_ripple_rms_n"] <= 0.01 * 3000.0


def test_slip_curve_shape(params):
    base = rolling.RollOptions(duration=0.5)
    curve = slip.slip_curve(params, base, np.array([-0.2, -0.01, 0.0, 0.01, 0.2]), workers=2)
    # The slip stiffness's own points (+-0.005) against the curve's (+-0.01): linear there.
    assert curve.slip_stiffness == pytest.approx((curve.fx[3] - curve.fx[1]) / 0.02, rel=0.05)
    fx = dict(zip(curve.slip_ratio.round(3), curve.fx, strict=True))
    assert curve.steady.all()
    # kappa = 0 is free rolling (the radius came from a free roll): Fx = -rolling resistance.
    assert fx[0.0] == pytest.approx(curve.free_fx, abs=2.0)
    # Odd about the free-rolling point to first order; the drive/brake asymmetry has the
    # sign of brush theory, whose deflection grows with the theoretical slip
    # kappa / (1 + kappa): (1 - kappa) / (1 + kappa) = 0.980 at +-0.01; measured 0.989
    # (1.030 before issue 30, when the tread's couple did spurious work).
    asymmetry = (fx[0.01] - fx[0.0]) / (fx[0.0] - fx[-0.01])
    brush = (1.0 - 0.01) / (1.0 + 0.01)
    assert asymmetry < 1.0
    assert asymmetry == pytest.approx(brush, abs=0.025)
    # Slip stiffness 10..30 Fz (measured 20.0 Fz), below the rigid-carcass brush's k L^2 / 2
    # with the measured contact length (the belt's compliance): measured 0.96 of it.
    c = curve.slip_stiffness
    assert 10 * 3000 < c < 30 * 3000
    free = rolling.roll(params, base)
    bound = brush_slip_stiffness(base.tyre.tread, free.mean("contact_length"))
    assert 0.8 * bound < c < bound
    # Saturation at mu Fz (the issue asks 10 % at |kappa| = 0.2; measured 2.1 %, 1.0 %).
    mu_fz = base.tyre.tread.friction * 3000.0
    assert fx[0.2] == pytest.approx(mu_fz, rel=0.05)
    assert fx[-0.2] == pytest.approx(-mu_fz, rel=0.05)
    assert abs(curve.peak_fx) <= 1.01 * mu_fz


@pytest.mark.parametrize("kappa", [-0.05, 0.05])
def test_held_slip_is_the_sae_slip_ratio(params, kappa):
    # The SAE slip ratio computed here from what the rig did: the wheel's mean spin in the
    # window, the given R_e and the axle's speed, kappa = (Omega R_e - V) / V. Measured
    # within 6.0e-5 of the asked value (the spin servo's droop under the road's moment); with
    # (Omega R_e - V) / (Omega R_e) used throughout, +-0.05 would hold +0.0526 / -0.0476.
    radius_e = 0.3
    options = rolling.RollOptions(
        spin="slip", slip_ratio=kappa, effective_radius=radius_e, duration=0.35, window=0.1
    )
    r = rolling.roll(params, options)
    omega = float(np.mean(r.spin_speed[r.window]))
    assert (omega * radius_e - options.speed) / options.speed == pytest.approx(kappa, abs=2e-4)
    assert r.summary()["slip_ratio"] == pytest.approx(kappa, abs=2e-4)


def test_driving_torque_balances_the_road_force(params):
    # A driving torque T: at steady state the wheel's moment balance gives
    # Fx (loaded radius) ~ T + rolling-resistance moment; here only the sign and size.
    r = rolling.roll(params, rolling.RollOptions(spin="torque", drive_torque=300.0))
    s = r.summary()
    assert s["fx_n"] > 0
    assert s["fx_n"] * s["loaded_radius_m"] == pytest.approx(300.0, rel=0.1)


def test_drum_road(params):
    # On a 2 m drum the rolling resistance is the drum's moment over its radius (the power
    # the drum delivers over V): measured 50.55 N with a power balance of 0.9961 (1.0011 at
    # h / 2; 0.985 before the tyre took f_t R / rho, docs/rolling.md), while -Fx is
    # 39.13 N: the normal force's tilt over the curved surface, Fz e / R_drum, e the
    # contact centre's offset ahead of the top, makes up most of the difference.
    scene = Scene(ground=(Drum(diameter=2.0),))
    r = rolling.roll(params, rolling.RollOptions().with_tyre(scene=scene))
    s = r.summary()
    assert s["fz_n"] == pytest.approx(3000.0, rel=1e-3)
    assert s["rolling_resistance_n"] == pytest.approx(-s["drum_moment_nm"] / 1.0)
    assert s["power_balance"] == pytest.approx(1.0, abs=0.01)
    assert s["rolling_resistance_n"] > -s["fx_n"] + 5.0


def test_a_large_drum_rolls_like_the_flat_road(params):
    # The limit of a flat road (40 m drum, 40 km/h): measured rolling resistance 26.92 vs
    # 27.18 N (-1.0 %), dissipation 314.9 vs 311.8 W (+1.0 %). Advecting the bristle roots
    # set at the current step with the drum (the error fixed in 0.3) added 16 % of tread
    # dissipation on a drum.
    options = rolling.RollOptions(speed=40 / 3.6, duration=0.5)
    flat = rolling.roll(params, options).summary()
    drum = Scene(ground=(Drum(diameter=40.0, inertia=1e5),))
    big = rolling.roll(params, options.with_tyre(scene=drum)).summary()
    for key in ("rolling_resistance_n", "dissipation_w", "fz_n", "contact_length_m"):
        assert big[key] == pytest.approx(flat[key], rel=0.03), key


@pytest.mark.parametrize(
    ("changes", "pattern"),
    [
        ({"speed": 0.0}, r"speed must be in \(0, inf\)"),
        ({"spin": "coast"}, r"spin must be one of \['free', 'torque', 'slip'\]"),
        ({"slip_ratio": -1.0}, r"slip_ratio must be in \(-1, 1\]"),
        ({"axle": "floating"}, r"axle must be one of \['free', 'fixed'\]"),
        ({"duration": 0.2}, r"duration \(0.2 s\) must exceed 2 ramp \+ window"),
        ({"record_interval": 0.1}, r"record_interval .* at most a tenth of the window"),
        ({"qpos_interval": 1.0}, r"qpos_interval \(1 s\) must not exceed duration \(0.6 s\)"),
    ],
)
def test_bad_options_name_the_parameter(changes, pattern):
    with pytest.raises(ValueError, match=pattern):
        rolling.RollOptions(**changes)


def test_parse_slips():
    np.testing.assert_allclose(slip.parse_slips("-0.3:0.3:25")[[0, 12, 24]], [-0.3, 0.0, 0.3])
    np.testing.assert_allclose(slip.parse_slips("0.1,-0.1"), [0.1, -0.1])
    for bad in ("a:b", "0:1:1", "1.5", "0:0.1:1000"):
        with pytest.raises(ValueError, match="--slips"):
            slip.parse_slips(bad)


def test_a_stiff_tread_gets_a_stable_automatic_step():
    """The brush tread's radial stiffness is explicit, so the automatic step's bound holds
    it (spectrum.stable_timestep): at 5e8 N/m^2, 10 times the default, the step falls from
    Table 1's accuracy cap 2.387e-4 s (where this roll failed its power balance, -0.0125)
    to 1.52e-4 s, and the roll there is steady with the half step's rolling resistance
    (measured +0.18 %)."""
    import dataclasses

    from tyremjc.model import spectrum

    base = rolling.RollOptions(duration=0.4, window=0.1)
    stiff = dataclasses.replace(base.tyre.tread, brush_radial_stiffness=5e8)
    o = base.with_tyre(tread=stiff)
    auto = spectrum.timestep(TyreParams(), o.rig_tyre)
    assert auto < 0.7 * spectrum.timestep(TyreParams(), base.rig_tyre)
    r = rolling.roll(TyreParams(), o)
    assert r.timestep == pytest.approx(auto) and r.steady
    half = rolling.roll(TyreParams(), o.with_tyre(timestep=0.5 * auto))
    rr, rr_half = r.summary()["rolling_resistance_n"], half.summary()["rolling_resistance_n"]
    assert rr == pytest.approx(rr_half, rel=5e-3)
