"""scripts/camber_twist_coupling.py: the free ring's response to a cambered patch's loads."""

from __future__ import annotations

import numpy as np
import pytest

from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import out_of_plane_fe


def _fe_response(params, moment, force, half_length, m, at):
    """The same loads on the out-of-plane finite-element belt (string pretension), solved."""
    k, _ = out_of_plane_fe.assemble(params, m, pretension="string")
    ds = elements.node_spacing(params, m)
    s = (np.arange(m) - m // 2) * ds  # node m/2 at the contact
    shape = np.clip(1.0 - (s / half_length) ** 2, 0.0, None)
    shape /= shape.sum() * ds
    q = np.zeros(2 * m)
    q[0::2], q[1::2] = force * shape * ds, moment * shape * ds
    x = np.linalg.solve(k, q)
    w, phi = x[0::2], x[1::2]
    idx = m // 2 + np.rint(at / ds).astype(int)
    w_ss = (w[idx - 1] - 2 * w[idx] + w[idx + 1]) / ds**2
    return w[idx], phi[idx], w_ss


def test_the_patch_twist_bends_the_ring_away_from_the_lean(load_script):
    # The Fourier ring of the script against the assembled finite-element belt (m = 1024,
    # its node-level stencils, the loads lumped at the nodes): a cambered patch's twist
    # moment (118 N m over a = 43 mm) twists the belt by 83 mrad and bends it by
    # w_ss = phi / R (98 %), the contact line dipping to -y by 0.21 mm; the lateral force
    # (194 N) bends it 20 times less. Measured: w, phi, w_ss at the centre within 3.7e-5
    # relative of the FE's, the dips (centre less 42.3 mm) within 2.5e-4.
    script = load_script("camber_twist_coupling")
    params = TyreParams()
    a, m = 0.043, 1024
    at = np.array([0.0, 23.0]) * elements.node_spacing(params, m)  # the centre, 42.3 mm
    ours = script.ring_response(params, 118.0, 194.0, a, at)
    fe = {
        "twist": _fe_response(params, 118.0, 0.0, a, m, at),
        "lateral": _fe_response(params, 0.0, 194.0, a, m, at),
    }
    for key in ("twist", "lateral"):
        for mine, theirs in zip(ours[key], fe[key], strict=True):
            np.testing.assert_allclose(mine[0], theirs[0], rtol=1e-4)
        dip, fe_dip = ours[key][0][0] - ours[key][0][1], fe[key][0][0] - fe[key][0][1]
        assert dip == pytest.approx(fe_dip, rel=7.5e-4)
    w, phi, w_ss = ours["twist"]
    assert w[0] - w[1] < -1.5e-4 and phi[0] > 0.07
    assert 0.95 < w_ss[0] / (phi[0] / params.radius) < 1.0
    lateral = ours["lateral"][0]
    assert 0 < lateral[0] - lateral[1] < (w[1] - w[0]) / 10
