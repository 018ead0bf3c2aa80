"""Formulations (tyremjc.formulations): parsing, the MuJoCo model against its Bloch twin,
modal accuracy against the exact model, and stability at the documented timestep.

No timings here: speed is measured by scripts/bench_sim.py (docs/performance.md).
"""

from __future__ import annotations

import importlib.util
import json
import pathlib
import sys

import mujoco
import numpy as np
import pytest

from tyremjc import formulations as F
from tyremjc import modeid
from tyremjc import stepping
from tyremjc.modal import modal_analysis
from tyremjc.model import TyreModelConfig
from tyremjc.model import build_model
from tyremjc.model import build_spec
from tyremjc.params import TyreParams

FORMULATIONS = (
    "inextensible",
    "rotary=16",
    "relrot",
    "hingedamp=5e-05",
    "inextensible+rotary=16",
    "inextensible+relrot",
)

# Documented radial accuracy (n <= 10) of each formulation against the exact lumped
# model, m = 32..512 (docs/performance.md): inextensibility stiffens n = 1 by 0.15 %;
# the absolute rotary scale S costs about 0.04 % x S at n = 10; relrot alone (S = 3)
# 0.05 %; the automatic relrot scale with inextensibility 0.42 % at m = 32 (S = 59).
_RADIAL_RTOL = {
    "inextensible": 2.0e-3,
    "rotary=16": 7.0e-3,
    "relrot": 1.0e-3,
    "hingedamp=5e-05": 1e-9,
    "inextensible+rotary=16": 7.0e-3,
    "inextensible+relrot": 5.0e-3,
}
# The issue's acceptance criterion.
_ISSUE_RTOL = 2e-2


@pytest.fixture(scope="module")
def params() -> TyreParams:
    return TyreParams()


# Parsing ---------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "canonical"),
    [
        ("exact", "exact"),
        ("fast", "inextensible+relrot+jointdamp"),
        ("FAST", "inextensible+relrot+jointdamp"),
        ("jointdamp+inextensible", "inextensible+jointdamp"),
        ("relrot + inextensible", "inextensible+relrot"),
        ("relrot=200+inextensible", "inextensible+relrot=200"),
        ("rotary=16.0", "rotary=16"),
        ("hingedamp=5e-5+inextensible", "inextensible+hingedamp=5e-05"),
    ],
)
def test_parse_canonical(text, canonical):
    assert F.parse(text) == canonical
    assert F.parse(canonical) == canonical


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("stiff", r"unknown formulation lever 'stiff'.*valid"),
        ("inextensible+inextensible", r"given twice"),
        ("rotary", r"needs a value"),
        ("rotary=abc", r"needs a number"),
        ("rotary=0.5", r"rotary_scale must be a finite number >= 1"),
        ("rotary=4+relrot", r"exclude each other"),
        ("hingedamp=-1", r"hinge_damping must be in \[0, inf\)"),
        ("inextensible=2", r"takes no value"),
    ],
)
def test_parse_errors(text, match):
    with pytest.raises(ValueError, match=match):
        F.parse(text)


def test_config_stores_canonical_string():
    config = TyreModelConfig(m=16, formulation="Fast")
    assert config.formulation == "inextensible+relrot+jointdamp"
    with pytest.raises(ValueError, match="unknown formulation lever"):
        TyreModelConfig(m=16, formulation="quick")


def test_hinge_levers_need_a_beam(params):
    config = TyreModelConfig(m=16, belt="truss", formulation="relrot")
    with pytest.raises(ValueError, match="needs a beam belt"):
        build_spec(params, config)


def test_inextensible_rewrites_tendons_and_adds_constraints(params):
    m = 16
    model = build_model(params, TyreModelConfig(m=m, formulation="inextensible"))
    assert model.neq == m
    names = {model.tendon(i).name for i in range(model.ntendon)}
    assert F.axial_tendon_name(3) in names and F.bending_tendon_name(3, 0) in names
    assert not any(n.startswith("elem_") for n in names)
    eq = model.equality(F.inextensible_equality_name(0))
    assert eq.type == mujoco.mjtEq.mjEQ_TENDON
    np.testing.assert_allclose(eq.solref, [2 * model.opt.timestep, 1.0])
    # The axial tendons carry no stiffness: the constraint replaces the membrane.
    assert np.ravel(model.tendon_stiffness[model.tendon(F.axial_tendon_name(0)).id])[0] == 0.0


# The MuJoCo model is its Bloch twin ----------------------------------------------------------


@pytest.mark.parametrize("formulation", FORMULATIONS)
def test_mujoco_modes_equal_bloch_spectrum(params, formulation):
    m = 16
    config = TyreModelConfig(m=m, formulation=formulation)
    modes = F.model_modes(build_model(params, config), params, config)
    spectrum = F.spectrum(params, config)
    expected = np.sort(
        np.concatenate(
            [np.repeat(spectrum.omega[n], modeid.multiplicity(n, m)) for n in range(m // 2 + 1)]
        )
    )
    # mjd_inverseFD of linear tendons: exact up to round-off.
    np.testing.assert_allclose(modes.omega, expected, rtol=1e-7)
    n, _ = modes.table.by_group("radial")
    np.testing.assert_array_equal(n, np.arange(m // 2 + 1))


def test_transition_method_sees_soft_constraints_as_stiff_springs(params):
    # mjd_transitionFD steps through the constraint solver: the soft inextensibility
    # (solref 2h, impedance 0.999) gives radial modes within 0.02 % of the rigid limit.
    config = TyreModelConfig(m=16, formulation="inextensible")
    model = build_model(params, config)
    soft = modal_analysis(model, params, config, method="transition").table.by_group("radial")[1]
    rigid = F.model_modes(model, params, config).table.by_group("radial")[1]
    np.testing.assert_allclose(soft, rigid, rtol=2e-4)


# Modal accuracy ------------------------------------------------------------------------------


@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("m", [32, 64, 128, 512])
def test_radial_modes_within_documented_tolerance(params, formulation, m):
    config = TyreModelConfig(m=m, formulation=formulation)
    err = F.radial_errors(params, config)
    assert err.shape == (11,)
    assert np.abs(err).max() <= _RADIAL_RTOL[formulation], err
    assert np.abs(err).max() <= _ISSUE_RTOL


def test_relrot_beats_absolute_rotary_scaling(params):
    # The same inertia scale costs ~50x less accuracy on the relative hinge coordinate.
    m = 64
    absolute = F.radial_errors(params, TyreModelConfig(m=m, formulation="inextensible+rotary=200"))
    relative = F.radial_errors(params, TyreModelConfig(m=m, formulation="inextensible+relrot=200"))
    assert np.abs(absolute).max() > 0.05
    assert np.abs(relative).max() < 2e-3


def test_fast_stable_step_grows_by_an_order_of_magnitude(params):
    exact = F.stable_timestep(params, TyreModelConfig(m=64))
    fast = F.stable_timestep(params, TyreModelConfig(m=64, formulation="fast"))
    np.testing.assert_allclose(exact, 2.0 / 1.333e5, rtol=2e-3)  # 2 / omega_max, Table 1
    assert fast > 10 * exact


def test_hinge_damping_damps_radial_modes(params):
    zeta0 = F.radial_damping(params, TyreModelConfig(m=64, sidewall_damping=50.0))
    zeta = F.radial_damping(
        params, TyreModelConfig(m=64, sidewall_damping=50.0, formulation="hingedamp=5e-05")
    )
    assert zeta0[10] < 0.005
    assert 0.10 < zeta[10] < 0.15  # documented cost: about 12 % at n = 10


def test_jointdamp_moves_beta_to_the_hinges(params):
    config = TyreModelConfig(m=16, damping=2e-6, sidewall_damping=50.0, formulation="fast")
    model = build_model(params, config)
    assert model.tendon_damping.sum() == 0.0
    hinge = model.joint("node_000_rotation").dofadr[0]
    assert model.dof_damping[hinge] > 0.0
    # The radial modes keep the exact model's damping (the high groups lose beta's).
    for m in (64, 128):
        base = {"m": m, "damping": 2e-6, "sidewall_damping": 2000.0}
        exact = F.radial_damping(params, TyreModelConfig(**base))
        fast = F.radial_damping(params, TyreModelConfig(**base, formulation="fast"))
        np.testing.assert_allclose(fast, exact, rtol=1e-2)


# Stability at the documented timestep ----------------------------------------------------------


def _transition_radius(model: mujoco.MjModel) -> float:
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_GRAVITY)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    a = np.zeros((2 * model.nv, 2 * model.nv))
    mujoco.mjd_transitionFD(model, data, 1e-6, True, a, None, None, None)
    return float(np.abs(np.linalg.eigvals(a)).max())


@pytest.mark.parametrize("formulation", FORMULATIONS)
@pytest.mark.parametrize("integrator", ["implicitfast", "euler"])
def test_stable_at_documented_timestep(params, formulation, integrator):
    # The linear map of one mj_step (constraint solver included) at the automatic
    # timestep has spectral radius <= 1, and the predicted stable step is tight.
    config = TyreModelConfig(m=16, formulation=formulation, integrator=integrator)
    model = build_model(params, config)
    assert model.opt.timestep == pytest.approx(F.timestep(params, config))
    assert _transition_radius(model) <= 1.0 + 1e-9
    over = config.replace(timestep=1.2 * F.stable_timestep(params, config))
    assert _transition_radius(build_model(params, over)) > 1.0 + 1e-6


@pytest.mark.parametrize("formulation", ["exact", "inextensible+rotary=16"])
@pytest.mark.parametrize("integrator", ["implicitfast", "euler"])
def test_stable_step_bound_is_tight_with_tendon_damping(params, formulation, integrator):
    # beta K on the tendons: explicit under Euler; its node blocks implicit under
    # implicitfast. The Bloch bound brackets MuJoCo's own map to +-3 %.
    config = TyreModelConfig(
        m=16, formulation=formulation, integrator=integrator, damping=2e-5, sidewall_damping=50.0
    )
    h = F.stable_timestep(params, config)
    assert _transition_radius(build_model(params, config.replace(timestep=0.97 * h))) <= 1.0
    assert _transition_radius(build_model(params, config.replace(timestep=1.03 * h))) > 1.0


def test_fast_m64_stable_at_documented_timestep(params):
    config = TyreModelConfig(m=64, formulation="fast")
    model = build_model(params, config)
    assert 1.75e-4 < model.opt.timestep < 1.85e-4  # documented: 1.8e-4 s
    assert _transition_radius(model) <= 1.0 + 1e-9


@pytest.mark.parametrize("formulation", ["inextensible", "inextensible+relrot"])
@pytest.mark.parametrize("integrator", ["implicitfast", "discrete"])
def test_drop_runs_at_documented_timestep(params, formulation, integrator):
    config = TyreModelConfig(
        m=16,
        rim="free",
        contact=True,
        sidewall_damping=50.0,
        formulation=formulation,
        integrator=integrator,
        height=params.radius + 0.01 + 0.002,
    )
    model = build_model(params, config)
    data = mujoco.MjData(model)
    data.qvel[2] = -1.0  # impact of a 5 cm drop
    # Raises SimulationDivergedError on non-finite states or MuJoCo warnings.
    result = stepping.run(model, data, 0.05, record=lambda m, d: {"z": d.qpos[2]}, what="drop")
    assert result.records["z"].min() < params.radius + 0.01 - 0.002  # the tread deflected


# The benchmark script (smoke test, tiny) --------------------------------------------------------


def _load_script(name: str):
    path = pathlib.Path(__file__).resolve().parent.parent / "scripts" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"_script_{name}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def test_bench_sim_script(tmp_path, capsys):
    script = _load_script("bench_sim")
    out = tmp_path / "sim.json"
    md = tmp_path / "sim.md"
    argv = ["--m", "16", "--cases", "fast/implicitfast", "--duration", "0.01", "--repeat", "1"]
    argv += ["--search-steps", "50", "--ref-m", "16", "--json", str(out), "--markdown", str(md)]
    assert script.main(argv) == 0
    result = json.loads(out.read_text())
    (row,) = result["rows"]
    assert row["m"] == 16 and row["case"] == "fast/implicitfast"
    config = script.case_config(script.CASES["fast/implicitfast"], 16)
    assert row["h"] == pytest.approx(F.timestep(TyreParams(), config))
    assert row["h_stable_search"] >= row["h"]
    assert row["radial_error_max"] < _ISSUE_RTOL
    assert row["memory_mb"] > 0 and row["steps_per_s"] > 0
    assert "| 16 | `fast/implicitfast` |" in md.read_text()
    assert result["machine"]["mujoco"] == mujoco.__version__
