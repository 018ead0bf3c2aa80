"""The probe of MuJoCo's tendon-damping treatment (tyremjc.build.engine) against hand sums."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from tyremjc.build import engine


def _solve(damping_matrix: np.ndarray) -> np.ndarray:
    """One semi-implicit step (I + h D_implicit) dv = h f(v0) for unit masses [m/s]."""
    h, b = engine._H, engine._B
    v0 = np.array([1.0, 0.0])
    full = b * np.array([[1.0, -1.0], [-1.0, 1.0]])  # J^T b J, J = (1, -1)
    dv = np.linalg.solve(np.eye(2) + h * damping_matrix, -h * full @ v0)
    return v0 + dv


def test_closed_forms_are_the_linear_solves():
    b = engine._B
    forms = engine.closed_forms()
    np.testing.assert_allclose(forms["explicit"], _solve(np.zeros((2, 2))), atol=1e-15)
    np.testing.assert_allclose(forms["blocks"], _solve(np.diag([b, b])), atol=1e-15)
    full = b * np.array([[1.0, -1.0], [-1.0, 1.0]])
    np.testing.assert_allclose(forms["full"], _solve(full), atol=1e-15)


def test_installed_mujoco_matches_one_known_treatment():
    v = engine.probe_velocities()
    forms = engine.closed_forms()
    matches = [k for k, f in forms.items() if np.allclose(v, f, atol=1e-12)]
    assert matches in (["blocks"], ["explicit"]), (v, forms)
    assert engine.tendon_blocks_implicit() is (matches == ["blocks"])


@pytest.mark.skipif(
    not mujoco.__version__.startswith(("4.1.", "4.2.")), reason="measured on 4.1 and 4.2 only"
)
def test_known_versions():
    # Measured 2026-12-22: 4.1.0 gives (2/3, 1/3), 4.2.0 gives (1/2, 1/2).
    assert engine.tendon_blocks_implicit() is mujoco.__version__.startswith("4.1.")
