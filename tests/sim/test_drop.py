"""Tests of the drop test (tyremjc/drop.py) and ``tyremjc drop`` (tyremjc/commands/drop.py)."""

from __future__ import annotations

import csv
import json
import sys

import mujoco
import numpy as np
import pytest

from tyremjc import _naming as names
from tyremjc import cli
from tyremjc.build.config import RimParams
from tyremjc.build.config import TreadParams
from tyremjc.errors import SimulationDivergedError
from tyremjc.params import TyreParams
from tyremjc.sim import drop
from tyremjc.sim import rig
from tyremjc.sim import statics
from tyremjc.sim.drop import DROP_TYRE
from tyremjc.sim.drop import DropOptions
from tyremjc.theory import elements
from tyremjc.theory import fe

# A small drop of the exact model: m = 16 keeps it near 1 s of wall time; the rest is the
# default drop. The default formulation (sms) is checked against it separately.
_M = 16
# With damping, the total energy (kinetic + springs + gravity + axle-load potential) may
# only rise after the impact by what the soft contact returns: at most the work stored in
# the contact penetration, below peak force x max penetration (about 4 J here). Measured:
# about 1e-3 J. Stated bound: 0.02 J, a 4e-4 fraction of the 50 J dropped.
_ENERGY_RISE_TOL_J = 0.02
# Deepest tread penetration allowed: the default contact (timeconst 0.5 ms, impedance
# 0.01 -> 0.95 over 0.3 mm) measured 0.48 mm at a 7.9 kN peak.
_MAX_PENETRATION_M = 1.0e-3
# Rest tolerance 1e-3 m/s leaves a residual vibration of the ~21 Hz wheel-hop mode of at
# most v / omega = 8 um; the curve is interpolated between loads 250 N apart.
_STATIC_DEFLECTION_ATOL_M = 2.0e-5


@pytest.fixture(scope="module")
def params() -> TyreParams:
    return TyreParams()


@pytest.fixture(scope="module")
def result(params) -> drop.DropResult:
    return drop.drop_test(params, DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="exact")))


def test_default_drop_settles_and_is_finite(result):
    assert result.settled
    assert result.sim_time < 1.5
    for name, series in result.series().items():
        assert np.all(np.isfinite(series)), name
    summary = result.summary()
    for key, value in summary.items():
        if isinstance(value, float):
            assert np.isfinite(value), key
    assert result.peak_force > result.static_load
    assert result.max_deflection > result.static_deflection > 0
    assert result.bounce_count >= 0


def test_energy_does_not_rise_after_impact(result):
    energy = result.total_energy
    first = int(np.argmax(result.n_contacts > 0))
    after = energy[first:]
    rise = after - np.minimum.accumulate(after)
    assert rise.max() < _ENERGY_RISE_TOL_J
    # Before the impact the axle load drags the belt along, and the sidewall dampers take a
    # little energy (about 0.2 J) out of its oscillation: no rise there either.
    before = energy[: first + 1]
    assert np.max(before - np.minimum.accumulate(before)) < _ENERGY_RISE_TOL_J
    # And the drop dissipated the energy it fell: at least (weight + load) x height.
    weight = (result.options.tyre.rim_params.mass + _belt_mass(result.params, _M)) * 9.81
    fallen = (weight + result.options.axle_load) * result.options.height
    assert energy[0] - energy[-1] > fallen


def _belt_mass(params, m):
    return m * elements.lumped_node_mass(params, "beamstring", m)[0]


def _forward_series(params, options):
    """The drop's time series the old way, independently: mj_forward at every record.

    The same loop as the drop (release, steps, records every record_interval rounded to
    steps), each record taken after an mj_forward of the current state: rim height and the
    vertical DOF's qvel, tread-floor forces from mj_contactForce, energies from
    data.energy with the gravity term from the body masses and heights.
    """
    model = drop.drop_model(params, options)
    data = mujoco.MjData(model)
    rim = model.body(names.RIM).id
    data.xfrc_applied[rim, 2] = -options.axle_load
    dt = model.opt.timestep
    record_every = max(1, round(options.record_interval / dt))
    n_steps = int(np.ceil(options.duration / dt - 1e-9))
    v_dof = rig.rim_vertical_dof(model, options.mount)
    floor = model.geom(names.FLOOR).id
    treads = {model.geom(names.tread_geom_name(i)).id for i in range(options.tyre.m)}
    f6 = np.zeros(6)
    rows = []
    for step in range(n_steps + 1):
        if step % record_every == 0:
            mujoco.mj_forward(model, data)
            force, count, penetration = 0.0, 0, 0.0
            for j in range(data.ncon):
                geoms = set(data.contact[j].geom.tolist())
                if floor in geoms and geoms & treads:
                    mujoco.mj_contactForce(model, data, j, f6)
                    force += f6[0]
                    count += 1
                    penetration = max(penetration, -data.contact[j].dist)
            z = data.xpos[rim, 2]
            gravity = options.tyre.gravity * float(model.body_mass[1:] @ data.xipos[1:, 2])
            rows.append(
                (
                    data.time,
                    z,
                    data.qvel[v_dof],
                    force,
                    count,
                    penetration,
                    data.energy[1],
                    data.energy[0] - gravity,
                    gravity + options.axle_load * z,
                )
            )
        if step < n_steps:
            mujoco.mj_step(model, data)
    return record_every * dt, dict(zip(drop._SERIES, np.array(rows).T, strict=True))


@pytest.mark.parametrize(
    ("mount", "formulation"),
    [("free", "exact"), ("rig", "exact"), ("free", "fast"), ("rig", "fast")],
)
def test_series_match_mj_forward_at_every_record(params, mount, formulation):
    # The drop records what mj_step leaves behind (the state before the step) under the
    # time before the step, with no mj_forward; this must be the series of an mj_forward
    # at each recorded time. 30 ms: the fall and the first 10 ms of the impact.
    options = DropOptions(
        tyre=DROP_TYRE.replace(m=_M, rim=mount, formulation=formulation), duration=0.03
    )
    result = drop.drop_test(params, options)
    interval, expected = _forward_series(params, options)
    assert not result.settled
    assert result.time[0] == 0.0 and result.rim_velocity[0] == 0.0  # the release state
    np.testing.assert_allclose(np.diff(result.time), interval, rtol=1e-9)
    assert result.n_contacts.max() > 0 and result.ground_force.max() > result.static_load
    series = result.series()
    assert series.keys() == expected.keys()
    np.testing.assert_array_equal(series["time"], expected["time"])
    for name, values in expected.items():
        scale = np.abs(values).max()
        np.testing.assert_allclose(series[name], values, rtol=1e-12, atol=1e-12 * scale)


@pytest.mark.parametrize("cone", ["mjCONE_ELLIPTIC", "mjCONE_PYRAMIDAL"])
def test_contact_state_matches_mj_contact_force(params, cone):
    # Independent: per-node sums of mj_contactForce's normal component over the tread-floor
    # contacts, with the rim pushed 2 mm into the floor and a sideways slip (friction on).
    model = drop.drop_model(
        params, DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="exact"), height=0.0)
    )
    model.opt.cone = getattr(mujoco.mjtCone, cone)
    data = mujoco.MjData(model)
    free = model.jnt_qposadr[model.joint(names.RIM_FREE_JOINT).id]
    data.qpos[free + 2] -= 2e-3
    data.qvel[model.jnt_dofadr[model.joint(names.RIM_FREE_JOINT).id]] = 0.5
    mujoco.mj_forward(model, data)
    floor = model.geom(names.FLOOR).id
    node_of = {model.geom(names.tread_geom_name(i)).id: i for i in range(_M)}
    expected = np.zeros(_M)
    f6 = np.zeros(6)
    xs, depth = [], 0.0
    for j in range(data.ncon):
        g0, g1 = data.contact[j].geom
        tread = g1 if g0 == floor else g0
        mujoco.mj_contactForce(model, data, j, f6)
        expected[node_of[int(tread)]] += f6[0]
        depth = max(depth, -data.contact[j].dist)
        if f6[0] > 0:
            xs.append(data.contact[j].pos[0])
    state = rig.contact_state(model, data, _M)
    assert data.ncon >= 2 and state.n_contacts == data.ncon
    np.testing.assert_array_equal(state.node_force, expected)
    assert state.total_force == expected.sum() > 0
    assert state.penetration == depth > 1e-3
    assert state.point_extent == np.ptp(xs)


def test_tread_never_penetrates_too_deep(result):
    assert result.penetration.max() < _MAX_PENETRATION_M
    assert result.summary()["max_penetration_m"] == result.penetration.max()


def test_static_state_carries_the_weight(result, params):
    belt_weight = _belt_mass(params, _M) * 9.81
    expected = result.static_load + belt_weight
    # The residual wheel-hop vibration at the rest tolerance moves the ground force by a
    # few newtons (8 um x 4e5 N/m).
    assert result.footprint.sum() == pytest.approx(expected, abs=5.0)
    # Free mount, symmetric drop: the footprint is mirror-symmetric about the axle.
    mirror = {round(x, 9): f for x, f in zip(result.footprint_x, result.footprint, strict=True)}
    for x, f in zip(result.footprint_x, result.footprint, strict=True):
        if f > 0:
            assert mirror[round(-x, 9)] == pytest.approx(f, rel=1e-6, abs=1e-6)
    assert result.contact_length > 0
    assert 0 < result.contact_point_length <= result.contact_length + 2 * result.params.radius


def test_static_deflection_matches_load_deflection_curve(result, params):
    curve = statics.load_deflection(
        params,
        [1750.0, 2000.0, 2250.0, 2500.0],
        statics.StaticOptions(tyre=statics.STATIC_TYRE.replace(m=_M)),
    )
    expected = curve.deflection_at(result.static_load)
    assert result.static_deflection == pytest.approx(expected, abs=_STATIC_DEFLECTION_ATOL_M)


def test_rig_mount_gives_the_same_rest_state(result, params):
    rig = drop.drop_test(
        params, DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="exact", rim="rig"))
    )
    assert rig.settled
    assert rig.static_deflection == pytest.approx(
        result.static_deflection, abs=_STATIC_DEFLECTION_ATOL_M
    )


def test_elastic_energy_is_the_fe_quadratic_form(params):
    # Independent: 1/2 u^T K u with the finite-element twin's K over the belt coordinates
    # (relative to the rim), and the gravity term from the body masses and heights.
    options = DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="exact"))
    model = drop.drop_model(params, options)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    qpos_idx = np.array(
        [
            model.jnt_qposadr[model.joint(names.node_joint_name(i, k)).id]
            for i in range(_M)
            for k in ("radial", "tangential", "rotation")
        ]
    )
    u = rng.normal(scale=1e-3, size=qpos_idx.size)
    data.qpos[qpos_idx] = u
    mujoco.mj_forward(model, data)
    k_fe = fe.stiffness_matrix(params, "beamstring", _M)
    gravity = 9.81 * float(model.body_mass[1:] @ data.xipos[1:, 2])
    elastic = float(data.energy[0]) - gravity
    assert elastic == pytest.approx(0.5 * u @ k_fe @ u, rel=1e-9)


def test_height_is_the_tread_clearance(params):
    # Independent: the lowest capsule end in the compiled model, for m = 16 (a node at the
    # bottom) and m = 10 (none there).
    for m in (16, 10):
        options = DropOptions(tyre=DROP_TYRE.replace(m=m, formulation="exact"), height=0.037)
        model = drop.drop_model(params, options)
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        low = np.inf
        for i in range(m):
            g = model.geom(names.tread_geom_name(i)).id
            half = model.geom_size[g, 1]
            axis = data.geom_xmat[g].reshape(3, 3)[:, 2]
            ends = data.geom_xpos[g] + np.outer([-half, half], axis)
            low = min(low, ends[:, 2].min() - model.geom_size[g, 0])
        assert low == pytest.approx(0.037, abs=1e-12)


def test_bounce_counting():
    assert drop._bounces(np.array([0, 0, 1, 1, 0, 1, 1], bool)) == 1
    assert drop._bounces(np.array([0, 1, 0, 1, 0, 1], bool)) == 2
    assert drop._bounces(np.array([1, 1, 0, 1], bool)) == 1
    assert drop._bounces(np.array([0, 0, 0], bool)) == 0


def test_save_npz_and_csv(result, tmp_path):
    result.save_npz(tmp_path / "d.npz")
    with np.load(tmp_path / "d.npz") as z:
        np.testing.assert_array_equal(z["ground_force"], result.ground_force)
        np.testing.assert_array_equal(z["footprint"], result.footprint)
        assert json.loads(str(z["summary"]))["peak_force_n"] == result.peak_force
    result.save_csv(tmp_path / "d.csv")
    with open(tmp_path / "d.csv", newline="") as f:
        rows = list(csv.reader(f))
    assert rows[0][:4] == ["time_s", "rim_height_m", "rim_velocity_m_per_s", "ground_force_N"]
    assert len(rows) == len(result.time) + 1
    assert float(rows[-1][3]) == result.ground_force[-1]


def test_qpos_frames_for_video(params):
    r = drop.drop_test(
        params,
        DropOptions(
            tyre=DROP_TYRE.replace(m=_M, formulation="exact"), duration=0.02, qpos_interval=0.005
        ),
    )
    assert r.qpos.shape[1] == drop.drop_model(params, r.options).nq
    assert r.qpos_time[-1] == pytest.approx(r.sim_time)
    assert np.allclose(np.diff(r.qpos_time[:-1]), 0.005, rtol=0.05)


def test_divergence_raises_with_time_and_advice(params):
    options = DropOptions(
        tyre=DROP_TYRE.replace(
            m=_M, formulation="exact", timestep=1e-3, tread=TreadParams(timeconst=0.01)
        ),
        duration=0.2,
    )
    with pytest.raises(SimulationDivergedError, match=r"diverged at t = 0\.0\d+ s") as e:
        drop.drop_test(params, options)
    message = str(e.value)
    assert "smaller timestep" in message and "sidewall damping" in message


@pytest.mark.parametrize(
    ("changes", "error", "pattern"),
    [
        ({"height": -0.01}, ValueError, r"height must be in \[0, inf\)"),
        ({"axle_load": -5.0}, ValueError, r"axle_load must be in \[0, inf\)"),
        ({"tyre": DROP_TYRE.replace(rim="fixed")}, ValueError, r"rim must be 'free' or 'rig'"),
        ({"tyre": "m=64"}, TypeError, r"tyre must be a TyreModelConfig"),
        ({"duration": 0.0}, ValueError, r"duration must be in \(0, inf\)"),
        ({"velocity_tol": -1.0}, ValueError, r"velocity_tol must be in \(0, inf\)"),
        ({"settle_window": "1"}, TypeError, r"settle_window must be a real number"),
        ({"qpos_interval": 0.0}, ValueError, r"qpos_interval must be in \(0, inf\)"),
    ],
)
def test_bad_options_name_the_parameter(changes, error, pattern):
    with pytest.raises(error, match=pattern):
        DropOptions(**changes)


@pytest.mark.parametrize(
    ("changes", "error", "pattern"),
    [
        ({"rim_params": "heavy"}, TypeError, r"rim_params must be a"),
        ({"rim": "wobbly"}, ValueError, r"rim must be one of"),
        ({"m": 15}, ValueError, r"m \(number of belt elements\) must be even"),
        ({"belt": "rope"}, ValueError, r"belt must be one of"),
        ({"tread": "soft"}, TypeError, r"tread must be a TreadParams"),
        ({"timestep": 1e-3}, ValueError, r"tread\.timeconst .* must be >= 2 timesteps"),
        ({"formulation": "quantum"}, ValueError, r"unknown formulation lever 'quantum'"),
    ],
)
def test_bad_tyre_options_name_the_parameter(changes, error, pattern):
    # Tyre fields are validated once, by the TyreModelConfig the drop holds.
    with pytest.raises(error, match=pattern):
        DropOptions(tyre=DROP_TYRE.replace(**changes))


@pytest.mark.parametrize(
    ("changes", "pattern"),
    [
        ({"mass": 0.0}, r"rim_mass must be in \(0, inf\)"),
        ({"inertia": float("nan")}, r"rim_inertia must be in \(0, inf\)"),
    ],
)
def test_bad_rim_names_the_parameter(changes, pattern):
    with pytest.raises(ValueError, match=pattern):
        RimParams(**changes)


_REQUIRED_KEYS = {
    "peak_force_n",
    "max_deflection_m",
    "static_deflection_m",
    "contact_length_m",
    "settled",
    "sim_time_s",
    "wall_time_s",
}


def test_cli_json_keys(capsys, tmp_path):
    argv = ["drop", "-m", "16", "--duration", "0.05", "--json", "--out", str(tmp_path)]
    assert cli.main(argv) == 0
    out, _ = capsys.readouterr()
    doc = json.loads(out)
    assert _REQUIRED_KEYS <= set(doc)
    assert {"bounce_count", "steps", "timestep_s", "real_time_factor"} <= set(doc)
    assert doc["settled"] is False and doc["sim_time_s"] == pytest.approx(0.05, abs=1e-4)
    stem = "drop_beamstring_m16_free_h20mm_rim10kg_load2000N"
    for suffix in (".npz", ".csv", "_summary.json"):
        assert (tmp_path / f"{stem}{suffix}").is_file()
    assert json.loads((tmp_path / "params.json").read_text()) == TyreParams().to_dict()


def test_cli_text_output(capsys):
    assert cli.main(["drop", "-m", "16", "--duration", "0.03", "--load-n", "0"]) == 0
    out, _ = capsys.readouterr()
    assert "peak ground force" in out and "static deflection" in out


def test_cli_bad_input_is_one_line(capsys):
    assert cli.main(["drop", "-m", "16", "--rim-mass", "-1"]) == 2
    _, err = capsys.readouterr()
    assert err.strip() == "tyremjc drop: error: rim_mass must be in (0, inf), got -1.0."


def test_cli_video_unavailable_is_a_clear_error(capsys, monkeypatch):
    import tyremjc.viz

    monkeypatch.delattr(tyremjc.viz, "render", raising=False)
    monkeypatch.setitem(sys.modules, "tyremjc.viz.render", None)  # import raises ImportError
    argv = ["drop", "-m", "16", "--duration", "0.01", "--video", "x.mp4"]
    assert cli.main(argv) == 2
    _, err = capsys.readouterr()
    assert "video rendering is not available" in err


def test_cli_video(capsys, tmp_path):
    from tyremjc.viz import render

    try:
        render.check_gl()
    except render.GLUnavailableError as e:
        pytest.skip(str(e))
    path = tmp_path / "drop.gif"
    argv = ["drop", "-m", "16", "--duration", "0.05", "--json", "--video", str(path)]
    argv += ["--video-fps", "10", "--video-speed", "0.1"]
    assert cli.main(argv) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["video"] == str(path)
    from PIL import Image

    with Image.open(path) as im:
        # 0.05 s of simulation at 0.1x speed and 10 fps: 0.5 s of video, 5 or 6 frames.
        assert im.size == (640, 480) and 5 <= im.n_frames <= 6


def test_fast_formulation_drop_settles_near_the_exact_one():
    """The fast formulation (issue 9) as a drop option: same physics within its stated cost."""
    exact = drop.drop_test(
        options=DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="exact"), duration=0.6)
    )
    fast = drop.drop_test(
        options=DropOptions(tyre=DROP_TYRE.replace(m=_M, formulation="fast"), duration=0.6)
    )
    assert fast.summary()["formulation"] == "inextensible+relrot+jointdamp"  # canonical
    assert fast.timestep > 5 * exact.timestep
    # Static load carried by the ground the same (rim + load + belt weight).
    np.testing.assert_allclose(fast.footprint.sum(), exact.footprint.sum(), rtol=2e-3)
    # relrot lets the tread turn with the relative rotation: the deflection differs by
    # up to about 20 % (docs/performance.md).
    assert abs(fast.static_deflection / exact.static_deflection - 1) < 0.25
    with pytest.raises(ValueError, match="formulation"):
        DropOptions(tyre=DROP_TYRE.replace(formulation="quantum"))


def test_default_formulation_is_sms_and_reproduces_the_exact_drop(params):
    """The default drop formulation (issue 9) against the exact model at m = 32.

    Measured: peak force +0.6 %, maximum deflection +0.4 %, static deflection -0.01 %,
    settling within 1 ms; the contact-limited step (2.2e-4 s) lets the tread penetrate
    1.5 mm at this coarse m (0.3 mm at m = 64).
    """
    assert str(DropOptions().tyre.formulation) == "sms"
    exact = drop.drop_test(params, DropOptions(tyre=DROP_TYRE.replace(m=32, formulation="exact")))
    sms = drop.drop_test(params, DropOptions(tyre=DROP_TYRE.replace(m=32)))
    assert sms.summary()["formulation"] == "sms"
    assert sms.timestep > 10 * exact.timestep
    np.testing.assert_allclose(sms.peak_force, exact.peak_force, rtol=0.01)
    np.testing.assert_allclose(sms.max_deflection, exact.max_deflection, rtol=0.01)
    np.testing.assert_allclose(sms.static_deflection, exact.static_deflection, rtol=0.002)
    assert abs(sms.settle_time - exact.settle_time) < 0.01
    assert sms.bounce_count == exact.bounce_count
    assert sms.penetration.max() < 2e-3


def test_sms_default_drop_keeps_the_energy_balance(params):
    """The default drop (m = 64, sms): energy never rises after impact by more than the
    exact model's bound, with the rows' inertia counted (formulations.sms_inertia).

    Measured: 2.1e-3 J (exact: 2.1e-3 J). The rows' kinetic energy peaks at 0.076 J at
    impact (of 46 J); at m = 32 the deeper tread penetration returns 0.18 J at impact.
    """
    result = drop.drop_test(params, DropOptions(duration=0.6))
    after = result.total_energy[int(np.argmax(result.n_contacts > 0)) :]
    assert (after - np.minimum.accumulate(after)).max() < _ENERGY_RISE_TOL_J
