"""The committed models/ folders: complete, regenerable, loadable, steppable."""

from __future__ import annotations

import json
import pathlib
import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pytest

from tyremjc.build import mjcf_io
from tyremjc.build.tyre import build_spec

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODELS = ROOT / "models"
FOLDERS = sorted(p for p in MODELS.iterdir() if p.is_dir() and p.name != "common")


def test_expected_models_are_committed():
    names = {p.name for p in FOLDERS}
    assert {"beamstring_m64_fixed", "beamstring_m64_free", "truss_m64_fixed"} <= names


@pytest.mark.parametrize("folder", FOLDERS, ids=lambda p: p.name)
def test_folder_contents(folder):
    for name in ("README.md", "params.json", "scene.xml", "tyre.xml"):
        assert (folder / name).is_file(), name
    values = json.loads((folder / "params.json").read_text())
    assert set(values) == {"tyre", "model"}


def _numbers_equal(a: str, b: str) -> bool:
    """Attribute values equal as numbers to 1e-12 relative, or as strings."""
    if a == b:
        return True
    try:
        x = np.array(a.split(), dtype=float)
        y = np.array(b.split(), dtype=float)
    except ValueError:
        return False
    return x.shape == y.shape and np.allclose(x, y, rtol=1e-12, atol=1e-15)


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
    for name in script.MODELS:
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
    np.testing.assert_allclose(built.tendon_stiffness, committed.tendon_stiffness, rtol=1e-14)
    np.testing.assert_allclose(built.wrap_prm, committed.wrap_prm, rtol=1e-14, atol=1e-16)
