"""tyremjc.theory.enveloping: the rigid circle over a cleat, against hand computations."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tyremjc.theory import enveloping

# A 300 mm circle over a 10 mm x 20 mm box cleat (a = 10 mm).
_R, _H, _C = 0.3, 0.01, 0.02


def test_box_lift_and_angle_by_hand():
    # x = -50 mm: the corner at -10 mm is u = 40 mm ahead; the centre must stand at
    # H + sqrt(R^2 - u^2) = 10 + 297.3214 mm, i.e. 7.3214 mm above R.
    env = enveloping.rigid_envelope(
        [-0.05, 0.0, 0.005, 0.05, -0.2], radius=_R, height=_H, length=_C
    )
    lift = _H - _R + math.sqrt(_R**2 - 0.04**2)
    np.testing.assert_allclose(env.lift, [lift, _H, _H, lift, 0.0], rtol=0, atol=1e-15)
    np.testing.assert_allclose(lift, 7.3214e-3, atol=1e-7)
    theta = math.asin(0.04 / _R)  # the normal from the corner to the centre
    np.testing.assert_allclose(env.angle, [theta, 0.0, 0.0, -theta, 0.0], atol=1e-15)


def test_box_first_touch_where_the_corner_meets_the_circle():
    # The lift becomes positive where sqrt(R^2 - u^2) = R - H: u* = sqrt(2 R H - H^2).
    u_star = math.sqrt(2 * _R * _H - _H**2)
    x = -(0.5 * _C + u_star) + np.array([-1e-6, 1e-6])
    env = enveloping.rigid_envelope(x, radius=_R, height=_H, length=_C)
    assert env.lift[0] == 0.0
    # 1 um further the lift is the slope there, tan(theta) = u* / (R - H), times 1 um.
    np.testing.assert_allclose(env.lift[1], 1e-6 * u_star / (_R - _H), rtol=1e-4)


def test_box_lift_agrees_with_a_brute_force_envelope():
    # max over points of the cleat's outline (top face and both sides) of z + sqrt(R^2 - dx^2).
    x = np.linspace(-0.12, 0.12, 241)
    env = enveloping.rigid_envelope(x, radius=_R, height=_H, length=_C)
    px = np.concatenate([np.linspace(-0.01, 0.01, 2001), np.full(101, -0.01), np.full(101, 0.01)])
    pz = np.concatenate([np.full(2001, _H), np.linspace(0, _H, 101), np.linspace(0, _H, 101)])
    dx = px[None, :] - x[:, None]
    reach = np.where(np.abs(dx) < _R, pz + np.sqrt(np.clip(_R**2 - dx**2, 0, None)), -np.inf)
    brute = np.clip(reach.max(axis=1) - _R, 0, None)
    np.testing.assert_allclose(env.lift, brute, atol=3e-8)  # top sampled every 10 um


def test_cylinder_on_top_and_by_hand():
    # A semicircle: chord 20 mm, height 10 mm, r = 10 mm about the road. At x = 0 the lift is H;
    # at x = 30 mm: sqrt((R + r)^2 - x^2) - R (H - r = 0) = 8.545 mm.
    env = enveloping.rigid_envelope(
        [0.0, 0.03, -0.2], radius=_R, height=_H, length=_C, shape="cylinder"
    )
    d = _R + 0.01
    np.testing.assert_allclose(env.lift, [_H, math.sqrt(d * d - 0.03**2) - _R, 0.0], atol=1e-15)
    np.testing.assert_allclose(env.lift[1], 8.545e-3, atol=1e-6)
    np.testing.assert_allclose(env.angle[1], -math.asin(0.03 / d), atol=1e-15)


def test_forces_along_the_normal():
    env = enveloping.rigid_envelope([-0.05, 0.0, -0.2], radius=_R, height=_H, length=_C)
    fz, fx = enveloping.rigid_wheel_forces(env, load=3000.0, stiffness=4e5)
    np.testing.assert_allclose(fz, 3000.0 + 4e5 * env.lift)
    # Fn along the normal: Fz = Fn cos(theta), Fx = -Fn sin(theta) (the corner ahead pushes back).
    fn = fz[0] / math.cos(env.angle[0])
    np.testing.assert_allclose(fx, [-fn * math.sin(env.angle[0]), 0.0, 0.0])
    assert fx[0] < 0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"radius": 0.0}, r"radius must be in \(0, inf\), got 0.0"),
        ({"height": -0.01}, r"height must be in \(0, inf\), got -0.01"),
        ({"height": 0.5}, r"height must be in \(0, radius=0.3\), got 0.5"),
        ({"length": math.nan}, r"length must be in \(0, inf\), got nan"),
        ({"shape": "wedge"}, r"shape must be one of \['box', 'cylinder'\], got 'wedge'"),
    ],
)
def test_bad_input_is_refused(kwargs, message):
    args = {"radius": _R, "height": _H, "length": _C} | kwargs
    with pytest.raises(ValueError, match=message):
        enveloping.rigid_envelope([0.0], **args)


def test_bad_spring_is_refused():
    env = enveloping.rigid_envelope([0.0], radius=_R, height=_H, length=_C)
    with pytest.raises(ValueError, match=r"stiffness must be in \[0, inf\), got -1"):
        enveloping.rigid_wheel_forces(env, load=3000.0, stiffness=-1.0)
