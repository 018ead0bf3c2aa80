r"""Finite-element matrices of the belt (paper Appendix A and B1), in element and node frames.

Three belts discretise the ring with m straight elements between m nodes on the circle:

* ``truss``: 2 DOF per node, axial stiffness EA only (eq. A1, consistent mass eq. A2);
* ``beam``: 3 DOF per node, Euler-Bernoulli EA and EI (eq. A4; consistent mass eq. A5 with
  the errata fix of its fourth row, ``70 0 0 140 0 0``);
* ``beamstring``: the beam plus the string element of eq. B3, stiffness
  :math:`T/l\,[1, -1; -1, 1]` with :math:`T = P_0 R b` on the two normal displacements.

Node coordinates. The wheel lies in the x-z plane (z up); node k sits at angle
:math:`\theta_k = 2\pi k/m` from +x towards +z, at :math:`R(\cos\theta_k, \sin\theta_k)`.
Its DOFs are the radial displacement :math:`u_r` (along :math:`e_r`), the tangential
displacement :math:`u_\theta` (along :math:`e_\theta`, counter-clockwise) and, for beams,
the section rotation :math:`\varphi` (counter-clockwise). These "polar node coordinates"
are exactly the joint coordinates of the MuJoCo model (a radial slide, a tangential slide
and a hinge per node body), so a matrix here is a matrix there. In them every element is
the same matrix, so the assembled matrices are block-circulant.

Element frame: from node i to node j = i + 1, local u along the chord, v normal to it
(chord turned +90 degrees, pointing inward), :math:`\varphi` the rotation.
"""

from __future__ import annotations

import enum

import numpy as np

from tyremjc.params import TyreParams

__all__ = [
    "Belt",
    "Mass",
    "beam_mass_consistent",
    "beam_stiffness",
    "chord_length",
    "element_to_polar",
    "foundation_node_stiffness",
    "lumped_node_mass",
    "node_spacing",
    "polar_element_mass",
    "polar_element_stiffness",
    "polar_string_stiffness",
    "string_stiffness",
    "truss_mass_consistent",
    "truss_stiffness",
    "validate_m",
]


class Belt(enum.Enum):
    """Belt discretisation (the ``--belt`` choice)."""

    TRUSS = "truss"
    BEAM = "beam"
    BEAMSTRING = "beamstring"

    @property
    def dofs_per_node(self) -> int:
        """DOFs per node a [-]: 2 for the truss, 3 for beams."""
        return 2 if self is Belt.TRUSS else 3

    @property
    def has_rotation(self) -> bool:
        """Whether the nodes carry a rotation DOF (beam belts)."""
        return self is not Belt.TRUSS

    @classmethod
    def parse(cls, value: Belt | str) -> Belt:
        """Returns the belt for an enum member or its name ('truss', 'beam', 'beamstring')."""
        if isinstance(value, Belt):
            return value
        try:
            return cls(str(value).lower())
        except ValueError:
            raise ValueError(
                f"belt must be one of {[b.value for b in cls]}, got {value!r}."
            ) from None


class Mass(enum.Enum):
    """Mass discretisation (the ``--mass`` choice)."""

    CONSISTENT = "consistent"
    LUMPED = "lumped"

    @classmethod
    def parse(cls, value: Mass | str) -> Mass:
        """Returns the mass model for an enum member or its name."""
        if isinstance(value, Mass):
            return value
        try:
            return cls(str(value).lower())
        except ValueError:
            raise ValueError(
                f"mass must be one of {[b.value for b in cls]}, got {value!r}."
            ) from None


def validate_m(m: int) -> int:
    """Checks the number of elements: an even integer >= 8.

    Raises:
        TypeError: If m is not an integer.
        ValueError: If m is odd or below 8.
    """
    if isinstance(m, bool) or not isinstance(m, int | np.integer):
        raise TypeError(f"m (number of belt elements) must be an integer, got {m!r}.")
    if m < 8:
        raise ValueError(f"m (number of belt elements) must be an even integer >= 8, got {m}.")
    if m % 2:
        raise ValueError(
            f"m (number of belt elements) must be even (the belt keeps its double axis "
            f"symmetry, eq. 8), got {m}."
        )
    return int(m)


def chord_length(params: TyreParams, m: int) -> float:
    """Element (chord) length l = 2 R sin(pi/m) [m]."""
    return 2.0 * params.radius * np.sin(np.pi / m)


def node_spacing(params: TyreParams, m: int) -> float:
    """Circumferential length per node ds = 2 pi R / m [m] (lumped mass, sidewall springs)."""
    return params.circumference / m


def truss_stiffness(ea: float, length: float) -> np.ndarray:
    """Truss element stiffness (eq. A1), DOFs (u_i, v_i, u_j, v_j), 4x4 [N/m]."""
    k = np.zeros((4, 4))
    k[np.ix_([0, 2], [0, 2])] = ea / length * np.array([[1.0, -1.0], [-1.0, 1.0]])
    return k


def truss_mass_consistent(rho_a: float, length: float) -> np.ndarray:
    """Consistent truss element mass (eq. A2), DOFs (u_i, v_i, u_j, v_j), 4x4 [kg]."""
    return rho_a * length / 6.0 * np.kron(np.array([[2.0, 1.0], [1.0, 2.0]]), np.eye(2))


def beam_stiffness(ea: float, ei: float, length: float) -> np.ndarray:
    """Euler-Bernoulli beam element stiffness (eq. A4), DOFs (u, v, phi) at i then j, 6x6."""
    el = length
    a = ea / el
    b12, b6, b4, b2 = 12 * ei / el**3, 6 * ei / el**2, 4 * ei / el, 2 * ei / el
    return np.array(
        [
            [a, 0, 0, -a, 0, 0],
            [0, b12, b6, 0, -b12, b6],
            [0, b6, b4, 0, -b6, b2],
            [-a, 0, 0, a, 0, 0],
            [0, -b12, -b6, 0, b12, -b6],
            [0, b6, b2, 0, -b6, b4],
        ]
    )


def beam_mass_consistent(rho_a: float, length: float) -> np.ndarray:
    """Consistent beam element mass (eq. A5 with the errata fix), 6x6 [kg, kg m, kg m^2]."""
    el = length
    return (
        rho_a
        * el
        / 420.0
        * np.array(
            [
                [140, 0, 0, 70, 0, 0],
                [0, 156, 22 * el, 0, 54, -13 * el],
                [0, 22 * el, 4 * el**2, 0, 13 * el, -3 * el**2],
                [70, 0, 0, 140, 0, 0],
                [0, 54, 13 * el, 0, 156, -22 * el],
                [0, -13 * el, -3 * el**2, 0, -22 * el, 4 * el**2],
            ]
        )
    )


def string_stiffness(tension: float, length: float) -> np.ndarray:
    """String element stiffness (eq. B3) on the normal DOFs, in the 6x6 beam layout [N/m]."""
    k = np.zeros((6, 6))
    k[np.ix_([1, 4], [1, 4])] = tension / length * np.array([[1.0, -1.0], [-1.0, 1.0]])
    return k


def element_to_polar(m: int, dofs_per_node: int) -> np.ndarray:
    r"""Transformation from polar node coordinates to the element frame.

    For the element from node 0 (:math:`\theta = 0`) to node 1 (:math:`\theta = 2\pi/m`),
    with :math:`\delta = \theta_{node} - \pi/m`: :math:`u = u_r\sin\delta + u_\theta\cos\delta`,
    :math:`v = -u_r\cos\delta + u_\theta\sin\delta`, :math:`\varphi = \varphi`.

    Args:
        m: Number of elements [-].
        dofs_per_node: 2 (truss) or 3 (beam).

    Returns:
        T with element-frame DOFs = T @ polar DOFs, shape (2a, 2a).
    """
    half = np.pi / m
    blocks = []
    for delta in (-half, half):
        s, c = np.sin(delta), np.cos(delta)
        block = np.eye(dofs_per_node)
        block[:2, :2] = [[s, c], [-c, s]]
        blocks.append(block)
    t = np.zeros((2 * dofs_per_node, 2 * dofs_per_node))
    t[:dofs_per_node, :dofs_per_node] = blocks[0]
    t[dofs_per_node:, dofs_per_node:] = blocks[1]
    return t


def _bending_free(belt: Belt) -> bool:
    return belt is Belt.TRUSS


def polar_element_stiffness(
    params: TyreParams, belt: Belt | str, m: int, *, include_string: bool = True
) -> np.ndarray:
    """Element stiffness in polar node coordinates of its two nodes, (2a, 2a) [SI].

    Args:
        params: Tyre parameters.
        belt: Belt discretisation.
        m: Number of elements [-].
        include_string: For ``beamstring``, whether to add the string (eq. B4) [-].

    Returns:
        The element stiffness; identical for every element of the belt.
    """
    belt = Belt.parse(belt)
    m = validate_m(m)
    length = chord_length(params, m)
    if _bending_free(belt):
        k_local = truss_stiffness(params.membrane_stiffness, length)
    else:
        k_local = beam_stiffness(params.membrane_stiffness, params.bending_stiffness, length)
        if belt is Belt.BEAMSTRING and include_string:
            k_local = k_local + string_stiffness(params.belt_tension, length)
    t = element_to_polar(m, belt.dofs_per_node)
    k = t.T @ k_local @ t
    return 0.5 * (k + k.T)


def polar_string_stiffness(params: TyreParams, m: int) -> tuple[np.ndarray, float]:
    """The string element of eq. B3 as one spring on a linear combination of polar DOFs.

    Returns:
        (coef, k): the string stiffness is ``k * outer(coef, coef)`` over the 6 polar DOFs
        of the element's two beam nodes; ``coef @ q = v_j - v_i`` and k = T / l [N/m].
    """
    m = validate_m(m)
    t = element_to_polar(m, 3)
    coef = t[4] - t[1]
    return coef, params.belt_tension / chord_length(params, m)


def polar_element_mass(params: TyreParams, belt: Belt | str, m: int) -> np.ndarray:
    """Consistent element mass in polar node coordinates, (2a, 2a) [SI]."""
    belt = Belt.parse(belt)
    m = validate_m(m)
    length = chord_length(params, m)
    rho_a = params.density * params.area
    if _bending_free(belt):
        m_local = truss_mass_consistent(rho_a, length)
    else:
        m_local = beam_mass_consistent(rho_a, length)
    t = element_to_polar(m, belt.dofs_per_node)
    mm = t.T @ m_local @ t
    return 0.5 * (mm + mm.T)


def lumped_node_mass(params: TyreParams, belt: Belt | str, m: int) -> np.ndarray:
    """Lumped node mass: rho A ds per translation, rho I ds per rotation, shape (a,) [SI]."""
    belt = Belt.parse(belt)
    ds = node_spacing(params, validate_m(m))
    trans = params.density * params.area * ds
    if belt.has_rotation:
        return np.array([trans, trans, params.density * params.second_moment * ds])
    return np.array([trans, trans])


def foundation_node_stiffness(params: TyreParams, belt: Belt | str, m: int) -> np.ndarray:
    """Sidewall node springs k_r ds (radial), k_theta ds (tangential), 0 (rotation), (a,)."""
    belt = Belt.parse(belt)
    ds = node_spacing(params, validate_m(m))
    k = [params.radial_stiffness * ds, params.tangential_stiffness * ds]
    if belt.has_rotation:
        k.append(0.0)
    return np.array(k)
