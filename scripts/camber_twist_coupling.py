r"""Why the 3-D tyre's camber thrust points away from the lean (issue 26/31; docs/cornering.md).

A diagnostic, not part of the model. Three measurements:

* ``rig``: rolls the default tyre (or ``--params``) at a camber on the cornering rig and
  prints F_y, M_z, M_x and, for the belt nodes near the contact, the lateral slide w, the
  twist psi, the lateral curvature w_ss (the nodes' second difference over the chord) and
  psi / R: the linear belt's bending strain is kappa = w_ss - psi / R (DESIGN.md, "The 3-D
  belt"), so w_ss = psi / R means the twist is carried by lateral bending, not by EI_y.
* ``--geometric S``: the same roll with the twist's coupling in the bending strain taken at
  the belt's current in-plane curvature k_k (the polygon's turn at node k over the
  undeformed one, frozen within a step) instead of the undeformed 1/R:
  kappa_geo = kappa + c_k psi_k, c_k = S (1/R - k_k); the generalised forces of
  1/2 EI_y ds (kappa_geo^2 - kappa^2) are added to the tread's (not conservative: k_k is
  frozen; a steady-state diagnostic only). S = 0 is the model as it is.
* ``--ring``: the free linear ring (NumPy, ``out_of_plane_ring.out_of_plane_stiffness``, no
  follower: the ``string`` pretension has none) under a twist moment and a lateral force
  spread as (1 - s^2 / a^2) over the patch: which load bends the belt which way.

Usage (from the repository root)::

    PYTHONPATH=$PWD python scripts/camber_twist_coupling.py --camber-deg 4
    PYTHONPATH=$PWD python scripts/camber_twist_coupling.py --camber-deg 2 --geometric 1
    PYTHONPATH=$PWD python scripts/camber_twist_coupling.py --ring --moment 118 --force 194
    # extra arguments go to the cornering rig, e.g. -m 128 --params FILE
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from tyremjc.cli import build_parser
from tyremjc.commands._rig import options_from_args
from tyremjc.commands._rig import params_from_rig_args
from tyremjc.params import TyreParams
from tyremjc.sim import cornering
from tyremjc.sim.tread3d import BrushTread3D
from tyremjc.theory import elements
from tyremjc.theory import out_of_plane_fe
from tyremjc.theory import out_of_plane_ring


def geometric_tread(params: TyreParams, m: int, scale: float) -> type[BrushTread3D]:
    """A BrushTread3D whose forces add the current-curvature twist coupling (module doc)."""
    radius = params.radius
    row = out_of_plane_fe.bending_row(params, m)
    k_bend = params.out_of_plane.lateral_bending_stiffness * elements.node_spacing(params, m)

    class Geometric(BrushTread3D):
        def forces(self, model, data, dt):
            out = super().forces(model, data, dt)
            node = self._args[9][0, :m]  # the kernel's node positions (x + i z) this step
            ladr = self._args[4]
            chord = np.roll(node, -1) - node
            turn = np.angle(chord / np.roll(chord, 1))  # the polygon's turn at node k
            c = scale * (1.0 - turn / (2.0 * math.pi / m)) / radius
            w, psi = data.qpos[ladr[0]], data.qpos[ladr[1]]
            kappa = row[0] * np.roll(w, 1) + row[1] * w + row[2] * np.roll(w, -1) + row[3] * psi
            geo = kappa + c * psi
            dw = k_bend * c * psi
            out[ladr[2]] -= row[1] * dw + row[0] * np.roll(dw, -1) + row[2] * np.roll(dw, 1)
            out[ladr[3]] -= k_bend * (geo * (row[3] + c) - kappa * row[3])
            return out

    return Geometric


def rig(gamma_deg: float, scale: float, rig_args: list[str]) -> None:
    """Rolls at the camber (with the coupling scaled by ``scale``) and prints the patch."""
    args = build_parser().parse_args(
        ["cornering", "--camber-degs=0", "--duration", "0.3", "--window", "0.1", *rig_args]
    )
    params = params_from_rig_args(args)
    options = options_from_args(args)
    m = options.tyre.m
    original = cornering.BrushTread3D
    if scale != 0.0:
        cornering.BrushTread3D = geometric_tread(params, m, scale)
    try:
        res = cornering.corner(
            params, cornering.CorneringOptions(roll=options, camber=math.radians(gamma_deg))
        )
    finally:
        cornering.BrushTread3D = original
    tread, q = res.tread, res.rolling.final_qpos
    node, ladr = tread._args[9][0, :m], tread._args[4]
    w, psi = q[ladr[0]], q[ladr[1]]
    radius = params.radius
    chord2 = (2.0 * radius * math.sin(math.pi / m)) ** 2
    w_ss = (np.roll(w, 1) - 2.0 * w + np.roll(w, -1)) / chord2
    print(
        f"gamma {gamma_deg:g} deg, coupling scale {scale:g}, m {m}: Fy {res.mean('fy'):.2f} N,"
        f" Mz {res.mean('mz'):.3f} N m, Mx {res.mean('mx'):.2f} N m, contact y"
        f" {res.mean('contact_y') * 1e3:.2f} mm, steady {res.rolling.steady}"
    )
    low = int(np.argmin(node.imag))
    x0 = node[low].real
    print("  node   x [mm]   w [mm]  psi [mrad]  w_ss [1/m]  psi/R [1/m]")
    for k in [(low + j) % m for j in range(-3, 4)]:
        print(
            f"  {k:4d} {(node[k].real - x0) * 1e3:8.1f} {w[k] * 1e3:8.3f} {psi[k] * 1e3:10.2f}"
            f" {w_ss[k]:11.4f} {psi[k] / radius:12.4f}"
        )
    rows = tread.eta.size
    fn = tread.state.normal_force.reshape(-1, rows).sum(axis=0)
    fy = tread.state.lateral_force.reshape(-1, rows).sum(axis=0)
    print(f"  rows at eta {np.round(tread.eta * 1e3, 1)} mm: normal {np.round(fn, 1)} N,")
    print(f"  lateral {np.round(fy, 2)} N (the last step)")


def ring_response(
    params: TyreParams, moment: float, force: float, half_length: float, at: np.ndarray
) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The free ring's (w [m], phi [rad], w_ss [1/m]) at arc lengths ``at`` from the contact.

    Keys ``twist`` (the moment [N m] alone) and ``lateral`` (the force [N], +y, alone),
    each spread as (1 - s^2 / a^2) over |s| < a = ``half_length`` [m]; the Fourier series
    of DESIGN.md's per-n stiffness without the follower, n < 400.
    """
    radius = params.radius
    n = np.arange(400)
    k11, k12, k21, k22, det = out_of_plane_ring.out_of_plane_stiffness(params, n, follower=False)
    s = np.linspace(-half_length, half_length, 2001)
    shape = 1.0 - (s / half_length) ** 2
    shape /= np.trapezoid(shape, s)
    coef = np.array([np.trapezoid(shape * np.cos(k * s / radius), s) for k in n]) / (np.pi * radius)
    coef[0] /= 2.0
    basis = np.cos(np.outer(at, n) / radius)
    out = {}
    for key, qw, qp in (
        ("twist", 0.0 * coef, moment * coef),
        ("lateral", force * coef, 0.0 * coef),
    ):
        big_w, big_f = (k22 * qw - k12 * qp) / det, (-k21 * qw + k11 * qp) / det
        out[key] = (basis @ big_w, basis @ big_f, basis @ (-((n / radius) ** 2) * big_w))
    return out


def ring(params: TyreParams, moment: float, force: float, half_length: float) -> None:
    """Prints :func:`ring_response` at the patch centre, half-way and its edge."""
    at = np.array([0.0, 0.5 * half_length, half_length])
    res = ring_response(params, moment, force, half_length, at)
    for key, label in (
        ("twist", f"twist moment {moment:g} N m"),
        ("lateral", f"lateral force {force:g} N (+y)"),
    ):
        w, phi, w_ss = res[key]
        print(f"{label}, over |s| < {half_length * 1e3:g} mm:")
        for si, wi, pi, ci in zip(at, w, phi, w_ss, strict=True):
            print(
                f"  s {si * 1e3:5.1f} mm: w {wi * 1e3:8.4f} mm, phi {pi * 1e3:8.3f} mrad,"
                f" w_ss {ci:8.4f} 1/m, phi/R {pi / params.radius:8.4f} 1/m"
            )
        print(f"  w(centre) - w(edge) = {(w[0] - w[-1]) * 1e3:+.4f} mm")


def main(argv: list[str]) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--camber-deg", type=float, default=4.0)
    parser.add_argument("--geometric", type=float, default=0.0, metavar="S")
    parser.add_argument("--ring", action="store_true")
    parser.add_argument("--moment", type=float, default=118.0, help="[N m]")
    parser.add_argument("--force", type=float, default=194.0, help="[N]")
    parser.add_argument("--half-length", type=float, default=0.043, help="[m]")
    ours, rest = parser.parse_known_args(argv)
    if ours.ring:
        ring(TyreParams(), ours.moment, ours.force, ours.half_length)
    else:
        rig(ours.camber_deg, ours.geometric, rest)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
