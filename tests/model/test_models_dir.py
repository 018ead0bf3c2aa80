"""The committed models/ folders: complete, regenerable, loadable, steppable."""

from __future__ import annotations

import json
import pathlib
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from tyremjc.model import mjcf_io
from tyremjc.model.tyre import build_spec

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
# common: shared assets; tyres: tyre files (models/tyres/README.md), not MJCF folders.
FOLDERS = sorted(p for p in MODELS.iterdir() if p.is_dir() and p.name not in ("common", "tyres"))


def test_expected_models_are_committed():
    names = {p.name for p in FOLDERS}
    expected = {"beamstring_m64_fixed", "beamstring_m64_free", "truss_m64_fixed"}
    three_d = {"beamstring_m64_3d_fixed", "beamstring_m64_3d_rolling"}
    tread = {"beamstring_m64_rolling_tread"}
    assert expected | {"beamstring_m64_rolling"} | three_d | tread <= names


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_folder_contents(folder):
    for name in ("README.md", "params.json", "scene.xml", "tyre.xml"):
        assert (folder / name).is_file(), name
    values = json.loads((folder / "params.json").read_text())
    assert set(values) == {"tyre", "model"}


def _numbers_equal(a: str, b: str) -> bool:
    """Attribute values equal as numbers to 1e-10 relative, or as strings."""
    if a == b:
        return True
    try:
        x = np.array(a.split(), dtype=float)
        y = np.array(b.split(), dtype=float)
    except ValueError:
        return False
    # LAPACK eigenpairs of the element stiffness differ by ~3e-12 between numpy builds.
    return x.shape == y.shape and np.allclose(x, y, rtol=1e-10, atol=1e-15)


def _assert_same_xml(got: ET.Element, want: ET.Element, path: str = "") -> None:
    here = f"{path}/{want.tag}[{want.get('name', '')}]"
    assert got.tag == want.tag, here
    assert set(got.attrib) == set(want.attrib), here
    for key, value in want.attrib.items():
        assert _numbers_equal(got.attrib[key], value), f"{here}@{key}: {got.attrib[key]} != {value}"
    assert len(got) == len(want), here
    for g, w in zip(got, want, strict=True):
        _assert_same_xml(g, w, here)


def test_regenerated_models_match_committed(tmp_path, load_script):
    """A change of the generator shows up as a diff against models/."""
    script = load_script("regenerate_models")
    assert script.main(["--out", str(tmp_path)]) == 0
    for name in [*script.MODELS, *script.TREAD_MODELS]:
        for file in ("tyre.xml", "scene.xml"):
            got = ET.parse(tmp_path / name / file).getroot()
            want = ET.parse(MODELS / name / file).getroot()
            _assert_same_xml(got, want)
        got_params = json.loads((tmp_path / name / "params.json").read_text())
        assert got_params == json.loads((MODELS / name / "params.json").read_text())


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_scene_compiles_and_steps_without_warnings(folder):
    model = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    data = mujoco.MjData(model)
    for _ in range(int(0.05 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    assert np.all(np.isfinite(data.qpos))
    assert sum(w.number for w in data.warning) == 0


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_params_json_rebuilds_the_committed_tyre(folder):
    params, config = mjcf_io.load_model_dir(folder)
    built = mujoco.MjModel.from_xml_string(
        mjcf_io.to_xml(build_spec(params, config.replace(scene=False)))
    )
    committed = mujoco.MjModel.from_xml_path(str(folder / "tyre.xml"))
    assert built.nv == committed.nv and built.ntendon == committed.ntendon
    # The element tendons come from LAPACK eigenpairs: numpy builds differ by ~3e-12.
    np.testing.assert_allclose(built.tendon_stiffness, committed.tendon_stiffness, rtol=1e-10)
    np.testing.assert_allclose(built.wrap_prm, committed.wrap_prm, rtol=1e-14, atol=1e-16)


def test_rolling_scene_rolls_in_mujocos_own_loop():
    """The rolling scene's actuators alone take the wheel along the road under its load.

    Checked on MuJoCo's own contact forces (not the actuators' bias): measured from 0.4 to
    0.5 s (spin-up time constant 10 ms) a road force of 3000 N on average, the wheel rolling
    at v / omega = 304.1 mm (the unloaded tread radius 310 mm less about two thirds of the
    8.7 mm deflection: rolling, not sliding), the axle at 16.62 m/s (0.26 % below 60 km/h:
    the servo's offset against the rolling resistance).
    """
    folder = MODELS / "beamstring_m64_rolling"
    model = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    assert {model.actuator(i).name for i in range(model.nu)} == {"axle_load", "road_drive"}
    data = mujoco.MjData(model)
    road = model.joint("rim_road").dofadr[0]
    spin = model.joint("rim_spin").dofadr[0]
    forces, ratios = [], []
    wrench = np.zeros(6)
    for _ in range(round(0.5 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        if data.time >= 0.4:
            total = 0.0
            for i in range(data.ncon):
                mujoco.mj_contactForce(model, data, i, wrench)
                total += wrench[0]  # normal force; the floor's normal is +z
            forces.append(total)
            ratios.append(data.qvel[road] / -data.qvel[spin])
    assert np.mean(forces) == pytest.approx(3000.0, rel=0.01)
    assert np.mean(ratios) == pytest.approx(0.3041, abs=0.002)
    assert data.qvel[road] == pytest.approx(60 / 3.6, rel=0.008)


THREE_D = [
    p for p in FOLDERS if json.loads((p / "params.json").read_text())["model"].get("dims", 2) == 3
]


def _belt_joints(model, kind):
    return np.array([model.joint(f"node_{i:03d}_{kind}").qposadr[0] for i in range(64)])


@pytest.mark.parametrize("folder", THREE_D, ids=lambda p: p.name)
def test_3d_scene_steps_one_second_without_diverging(folder):
    """The 3-D scene as MuJoCo's viewer loads and steps it: 1 s of plain ``mj_step`` at its
    own timestep from a random out-of-plane kick (1 mm lateral, 0.01 rad twist per node).

    Measured: the largest lateral displacement falls from 2.9 mm (after one step) to 0.37 mm
    (fixed) and 0.11 mm (rolling) at 1 s; no warnings. A flutter of the follower pressure,
    or an unstable step, would grow instead.
    """
    model = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    data = mujoco.MjData(model)
    lateral, twist = _belt_joints(model, "lateral"), _belt_joints(model, "twist")
    rng = np.random.default_rng(0)
    data.qpos[lateral] += 1e-3 * rng.standard_normal(64)
    data.qpos[twist] += 1e-2 * rng.standard_normal(64)
    mujoco.mj_step(model, data)
    start = np.abs(data.qpos[lateral] - model.qpos0[lateral]).max()
    for _ in range(round(1.0 / model.opt.timestep) - 1):
        mujoco.mj_step(model, data)
    assert data.time == pytest.approx(1.0, abs=model.opt.timestep)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert sum(w.number for w in data.warning) == 0
    end = np.abs(data.qpos[lateral] - model.qpos0[lateral]).max()
    assert end < 0.3 * start, (start, end)


def test_3d_rolling_scene_rolls_in_mujocos_own_loop():
    """As the 2-D rolling scene, in 3-D (1 s): from 0.8 to 1 s a road force of 2999 N on
    average, v / omega = 304.17 mm, 59.84 km/h (the 2-D scene: 3000 N, 304.1 mm at 0.5 s);
    rolling straight ahead the out-of-plane freedoms stay exactly at rest (measured 0.0:
    the mirror symmetry y -> -y holds in MuJoCo's contact)."""
    folder = MODELS / "beamstring_m64_3d_rolling"
    model = mujoco.MjModel.from_xml_path(str(folder / "scene.xml"))
    data = mujoco.MjData(model)
    road = model.joint("rim_road").dofadr[0]
    spin = model.joint("rim_spin").dofadr[0]
    out_of_plane = np.concatenate([_belt_joints(model, "lateral"), _belt_joints(model, "twist")])
    forces, ratios = [], []
    wrench = np.zeros(6)
    for _ in range(round(1.0 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        if data.time >= 0.8:
            total = 0.0
            for i in range(data.ncon):
                mujoco.mj_contactForce(model, data, i, wrench)
                total += wrench[0]
            forces.append(total)
            ratios.append(data.qvel[road] / -data.qvel[spin])
    assert np.mean(forces) == pytest.approx(3000.0, rel=0.01)
    assert np.mean(ratios) == pytest.approx(0.3041, abs=0.002)
    assert data.qvel[road] == pytest.approx(60 / 3.6, rel=0.008)
    assert np.abs(data.qpos[out_of_plane]).max() < 1e-12
