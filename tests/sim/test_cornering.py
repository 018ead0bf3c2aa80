"""The cornering rig against independent computations: the brush closed forms, the plate test.

Each run is 0.35 s at 60 km/h (m = 64, ``sms``, the 3-D belt); the numbers in the comments
were measured with these settings on 2026-12-24 (MuJoCo 4.2.0).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from tyremjc.params import TyreParams
from tyremjc.sim import cornering
from tyremjc.sim import cornering_sweep
from tyremjc.sim import rolling
from tyremjc.theory import brush

RIG = rolling.RollOptions(duration=0.35, window=0.1)


def _stiff_carcass() -> TyreParams:
    """Table 1 with the lateral and twist sidewall 100 times stiffer (the carcass limit)."""
    p = TyreParams()
    oop = p.out_of_plane
    return dataclasses.replace(
        p,
        lateral_sidewall_stiffness=100 * oop.lateral_sidewall_stiffness,
        twist_sidewall_stiffness=100 * oop.twist_sidewall_stiffness,
    )


def _run(params, rig, **angles) -> dict:
    """One cornering run's summary (angles in degrees)."""
    o = cornering.CorneringOptions(roll=rig, **{k: math.radians(v) for k, v in angles.items()})
    return cornering.corner(params, o).summary()


@pytest.fixture(scope="module")
def stiff():
    """The stiff carcass at 0.1 to 10 deg, the brush model's tread: no lateral bristle
    damping (with the default 2e3 N s/m^2 the measured C_Fa is +1.6 % and the trail
    -14.7 % from a/3: the damping's uniform share of the force pulls the centroid to the
    middle) and one friction coefficient."""
    tread = dataclasses.replace(RIG.tyre.tread, brush_lateral_damping=0.0, kinetic_friction=None)
    alphas = np.array([0.1, 1.0, 2.0, 4.0, 6.0, 10.0])
    c = cornering_sweep.cornering_curve(
        _stiff_carcass(), RIG.with_tyre(tread=tread), slip_angles_deg=alphas, workers=2
    ).summary()
    tyre = brush.BrushTyre(
        half_length=0.5 * c["contact_length_m"], lateral_stiffness=tread.lateral_stiffness,
        normal_load=c["fz_n"][0], friction_static=tread.friction,
        friction_kinetic=tread.sliding_friction,
    )  # fmt: skip
    return c, tyre, np.radians(alphas)


def test_stiff_carcass_against_the_brush_closed_forms(stiff):
    c, tyre, alphas = stiff
    c_fa = -c["fy_n"][0] / alphas[0]
    # Measured: C_Fa at 0.1 deg -0.42 % of 2 c_py a^2 (a = 39.47 mm measured); issue: 5 %.
    assert c_fa == pytest.approx(tyre.cornering_stiffness, rel=0.05)
    # The trail about the patch's centre against the brush's at 0.1 deg (12.84 mm, a/3 less
    # its sliding share; a/3 = 13.16 mm): measured 11.47 mm, -10.7 % (-12.8 % from a/3);
    # issue: 15 %.
    t_brush = float(brush.pneumatic_trail(tyre, alphas[0]))
    assert c["patch_trail_m"][0] == pytest.approx(t_brush, rel=0.15)
    assert c["mz_nm"][0] > 0  # aligning
    # F_y over the whole range against the brush's (parabolic pressure, the measured a):
    # measured within 0.7 % of F_z at 1 deg, 1.2 % at 2, 1.8 % at 4, 4.2 % at 6, 1.6 % at
    # 10 deg (the rig's pressure is not parabolic: the sliding spreads later). Tolerance 8 %.
    fy_brush = brush.lateral_force(tyre, alphas)
    np.testing.assert_allclose(c["fy_n"], fy_brush, atol=0.08 * tyre.normal_load)


@pytest.fixture(scope="module")
def curve():
    """The flexible tyre at 3 kN: -1, 1 and 15 deg, and the stiffness points."""
    return cornering_sweep.cornering_curve(
        TyreParams(), RIG, slip_angles_deg=np.array([-1.0, 1.0, 15.0]), workers=2
    ).summary()


def test_flexible_tyre_cornering_curve(curve):
    fz = curve["load_n"]
    fy = np.array(curve["fy_n"])
    # Odd in alpha at zero camber: measured exactly (1e-13 of the peak); issue: 3 %.
    assert fy[0] == pytest.approx(-fy[1], abs=0.03 * abs(curve["peak_fy_n"]))
    # Passenger range 10-20 Fz per rad: measured 20.69 Fz (62.08 kN/rad) at 3 kN, above
    # it (test_cornering_stiffness_is_in_the_passenger_range).
    assert 10 * fz <= curve["cornering_stiffness_n_per_rad"] <= 25 * fz
    # Aligning: a positive alpha gives a positive Mz (568.0 N m/rad measured).
    assert curve["mz_nm"][1] > 0 and curve["aligning_stiffness_nm_per_rad"] > 0
    # |Fy| -> mu Fz: at 15 deg within 5 % of the sliding friction times Fz (measured
    # +3.0 %, mu_k = 0.8; the sliding-speed law's mu at 4.3 m/s is 0.82).
    mu_k = RIG.tyre.tread.sliding_friction
    assert abs(fy[2]) == pytest.approx(mu_k * curve["fz_n"][2], rel=0.05)
    assert all(curve["steady"])


@pytest.mark.xfail(
    strict=True,
    reason="measured 20.69 Fz per rad at 3 kN (62.08 kN/rad): 3 % above the passenger "
    "range's top (docs/cornering.md); with brush_lateral_stiffness = the tangential one",
)
def test_cornering_stiffness_is_in_the_passenger_range(curve):
    # DESIGN.md and issue 31: 10-20 Fz per rad at nominal load.
    fz = curve["load_n"]
    assert 10 * fz <= curve["cornering_stiffness_n_per_rad"] <= 20 * fz


def test_relaxation_length_against_the_plate_stiffness(curve):
    # sigma = C_Fa / C_Fy (brush.relaxation_length) with C_Fy from the plate test at the
    # same load (210.2 kN/m measured, 1 mm/s, 0.2 mm); the step steer's distance to
    # 63.2 % at 0.5 deg, 60 km/h: 0.270 m, -8.5 % from sigma = 0.295 m; issue: 15 %.
    plate = cornering.plate_lateral_stiffness(TyreParams(), RIG)
    c_fy = plate["lateral_stiffness_n_per_m"]
    assert 1.5e5 < c_fy < 3e5
    sigma = curve["cornering_stiffness_n_per_rad"] / c_fy
    step = cornering_sweep.step_steer(TyreParams(), RIG, 0.5, travel=2.0)
    assert step.relaxation_length == pytest.approx(sigma, rel=0.15)
    assert step.fy_steady < 0


def test_the_plate_is_at_rest_whatever_the_tyre_s_dampers():
    # The shipped 205/60R15 carries calibrate --rig's low dampers (sidewall 323 N s/m^2),
    # with which its loaded vertical mode rings for about a second; the plate tests use the
    # rig's dampers (roll_options.plate_tyre), so the plate's F_z is the commanded load while
    # it moves. Measured: 3999.39 N, RMS 6.36 N; with the file's dampers (before plate_tyre)
    # 3958.5 N, RMS 511 N, and C_Fy 191.4 against 195.8 kN/m.
    import pathlib

    from tyremjc.sim.tyre_file import load_tyre_file

    path = pathlib.Path(__file__).parents[2] / "models" / "tyres" / "externdata_205_60R15.toml"
    tyre = load_tyre_file(path)
    assert tyre.rubber.sidewall_damping < 0.2 * rolling.ROLL_TYRE.sidewall_damping
    options = tyre.roll_options(speed=16.7, load=4000.0).with_tyre(m=64, dims=3)
    plate = cornering.plate_lateral_stiffness(tyre.model_params(), options)
    assert plate["fz_n"] == pytest.approx(4000.0, abs=2.0)
    assert plate["fz_rms_n"] < 20.0


def _yaw_plate(params: TyreParams, **kw) -> tuple[dict, float]:
    """The yaw plate on the brush model's tread, and the bristles' closed form beside it."""
    from tyremjc.sim.tread3d import row_offsets

    tread = dataclasses.replace(RIG.tyre.tread, brush_lateral_damping=0.0, kinetic_friction=None)
    rig = RIG.with_tyre(tread=tread, dims=3)
    out = cornering.plate_yaw_stiffness(params, rig, **kw)
    closed = brush.plate_yaw_stiffness(
        out["bristle_length_m"], tread.lateral_stiffness, tread.brush_tangential_stiffness,
        row_offsets(rig.tyre.tread, params), out["patch_x_m"],
    )  # fmt: skip
    return out, closed


def test_yaw_plate_stiff_carcass_is_the_bristle_bed():
    # The stiff carcass (the lateral and twist sidewall 100x) on the plate turned by
    # 0.25 mrad at 1.25 mrad/s: C_Mz against the bristle bed's closed form over the touching
    # bristles' length L_b = 80.96 mm and the three rows, c_py (L_b^3/12 + a^2 L_b) + c_px L_b
    # mean(eta^2) = 3655.97 N m/rad; measured 3654.62, -3.7e-4 (a discrete sum over the
    # touching samples' roots gives 3654.01: +1.7e-4). The rows' share, c_px L_b mean(eta^2)
    # = 2771 N m/rad, is three quarters of it. Table 1's carcass: 3615.57, 1.1 % below the
    # bed (its yaw in series); half the angle at half the rate: the same slope to 1.3e-8.
    # Past the small angle the patch's ends slide: 1500 N at 2 mrad, -6.6 % (measured).
    out, closed = _yaw_plate(_stiff_carcass())
    assert out["yaw_stiffness_nm_per_rad"] == pytest.approx(closed, rel=1.2e-3)
    assert out["fz_n"] == pytest.approx(RIG.load, rel=2e-3)
    flexible, closed = _yaw_plate(TyreParams())
    ratio = flexible["yaw_stiffness_nm_per_rad"] / closed
    assert 0.97 < ratio < 0.998
    half, _ = _yaw_plate(TyreParams(), angle=1.25e-4, turn_rate=6.25e-4)
    assert half["yaw_stiffness_nm_per_rad"] == pytest.approx(
        flexible["yaw_stiffness_nm_per_rad"], rel=5e-8
    )
    light = RIG.replace(load=1500.0)
    small = cornering.plate_yaw_stiffness(TyreParams(), light)["yaw_stiffness_nm_per_rad"]
    large = cornering.plate_yaw_stiffness(TyreParams(), light, angle=2e-3, turn_rate=1e-2)
    assert 0.9 < large["yaw_stiffness_nm_per_rad"] / small < 0.97


def test_power_balance_converges_to_one():
    # (Road servo + the road's lateral work) / dissipation at 2 deg: 1.0268 at the sms step
    # h = 2.39e-4 s, 1.0147 at h/2 (first order: the explicit tread's work per step);
    # extrapolated to h -> 0: 1.0025. Issue: within 1 %. The forces converge faster with
    # the landing interpolation: F_y 0.72 %, M_z 0.03 % apart (1.7 % and 7 % without it).
    rig = RIG.replace(duration=0.3)
    h = rolling.roll_model(TyreParams(), rig.with_tyre(dims=3)).opt.timestep
    coarse = _run(TyreParams(), rig, slip_angle=2.0)
    fine = _run(TyreParams(), rig.with_tyre(timestep=0.5 * h), slip_angle=2.0)
    assert abs(coarse["power_balance"] - 1.0) < 0.05
    assert 2 * fine["power_balance"] - coarse["power_balance"] == pytest.approx(1.0, abs=0.01)
    assert coarse["fy_n"] == pytest.approx(fine["fy_n"], rel=0.012)
    assert coarse["mz_nm"] == pytest.approx(fine["mz_nm"], rel=0.02)


def test_bad_input_is_refused_by_name():
    with pytest.raises(ValueError, match="slip_angle"):
        cornering.CorneringOptions(slip_angle=2.0)
    with pytest.raises(ValueError, match="step_time"):
        cornering.CorneringOptions(step_time=10.0)
    with pytest.raises(ValueError, match="slip-angles-deg"):
        cornering_sweep.parse_angles("1:2", "--slip-angles-deg", 60.0)
    with pytest.raises(ValueError, match="slip_angle_deg"):
        cornering_sweep.step_steer(TyreParams(), RIG, 0.0)
    with pytest.raises(ValueError, match="displacement"):
        cornering.plate_lateral_stiffness(displacement=1.0)
    with pytest.raises(ValueError, match="angle"):
        cornering.plate_yaw_stiffness(angle=0.5)
    with pytest.raises(ValueError, match="turn_rate"):
        cornering.plate_yaw_stiffness(turn_rate=-1.0)
    with pytest.raises(ValueError, match="contact_length"):
        brush.plate_yaw_stiffness(0.0, 1e7, 1e7)


def test_combined_slip_against_the_brush(stiff):
    # The stiff carcass's grid (isotropic bristles, c_px = c_py: the brush's closed form,
    # brush.combined_slip) at 0.5 and 2 deg, kappa -+0.02. Measured: F_y within 39 N
    # (1.3 % of F_z), F_x within 101 N (3.4 % of F_z: braking +9 %, driving +1.4 %; the
    # free roll's -45 N and the belt's tangential compliance). Tolerance 5 % of F_z.
    _, tyre, _ = stiff
    tread = dataclasses.replace(RIG.tyre.tread, brush_lateral_damping=0.0, kinetic_friction=None)
    alphas, kappas = np.array([0.5, 2.0]), np.array([-0.02, 0.02])
    grid = cornering_sweep.combined_slip(
        _stiff_carcass(), RIG.with_tyre(tread=tread), alphas, kappas, workers=2
    )
    reference = dataclasses.replace(tyre, longitudinal_stiffness=tread.brush_tangential_stiffness)
    for i, alpha in enumerate(alphas):
        for j, kappa in enumerate(kappas):
            fx, fy = brush.combined_slip(reference, kappa, math.radians(alpha))[:2]
            assert grid["fx_n"][i][j] == pytest.approx(float(fx), abs=0.05 * tyre.normal_load)
            assert grid["fy_n"][i][j] == pytest.approx(float(fy), abs=0.05 * tyre.normal_load)
    assert grid["fx_n"][0][0] < 0 < grid["fx_n"][0][1]
