r"""Finite-element belts on the circle (paper section 4): assembly and eigen-solvers.

m identical straight elements (:mod:`tyremjc.theory.elements`) join m nodes on the circle; the
element from node m-1 to node 0 closes the ring. The sidewall foundation becomes node
springs :math:`k_r\,ds` (radial) and :math:`k_\theta\,ds` (tangential),
:math:`ds = 2\pi R/m`. Matrices are in the polar node coordinates of
:mod:`tyremjc.theory.elements` (node-major ``[u_r0, u_t0, phi0, u_r1, ...]``), which are the
joint coordinates of the MuJoCo model.

Mass models: ``consistent`` (the paper's, eqs. A2 and A5) and ``lumped`` (rho A ds per
translation, rho I ds per rotation: the MuJoCo model's exact twin).

Three independent routes to the same matrices or spectrum:

* :func:`assemble`: element-by-element scatter of the polar element matrices;
* :func:`assemble_cartesian`: scatter in global Cartesian (x, z) coordinates with each
  element's rotation matrix built from the node positions, then the node-wise polar
  transformation;
* :func:`bloch_spectrum`: in polar coordinates the matrices are block-circulant,
  :math:`K_{k,k} = D`, :math:`K_{k,k+1} = B`, :math:`K_{k+1,k} = B^T`. A Bloch wave
  :math:`q_k = v\,e^{i n \theta_k}` reduces :math:`K q = \omega^2 M q` to the a x a
  Hermitian problem :math:`K(n) v = \omega^2 M(n) v` with
  :math:`K(n) = D + B e^{2\pi i n/m} + B^T e^{-2\pi i n/m}`, for n = 0..m/2: exact
  frequencies with exact modal numbers in O(m a^3).

Solvers of :func:`solve_modes`: ``dense`` (scipy.linalg.eigh, generalized), ``sparse``
(scipy.sparse.linalg.eigsh in shift-invert mode, the lowest k modes), ``banded`` (lumped
mass only: nodes reordered 0, m-1, 1, m-2, ... make the cyclic matrix banded, then
scipy.linalg.eig_banded on :math:`M^{-1/2} K M^{-1/2}`) and ``bloch``.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg

from tyremjc._enums import ChoiceEnum
from tyremjc.params import TyreParams
from tyremjc.theory import elements
from tyremjc.theory import modeid
from tyremjc.theory.elements import Belt
from tyremjc.theory.elements import Mass

__all__ = [
    "BlochSpectrum",
    "FEModes",
    "Solver",
    "assemble",
    "assemble_cartesian",
    "bloch_matrices",
    "bloch_spectrum",
    "frequencies_hz",
    "interleaved_node_order",
    "mass_matrix",
    "solve_modes",
    "stiffness_matrix",
]

# Shift of the sparse shift-invert solver, sigma = -(2 pi * 1 Hz)^2 [rad^2/s^2]: below
# every eigenvalue (so K - sigma M is positive definite even without sidewall springs)
# and tiny next to the lowest tyre mode (~ (2 pi 65 Hz)^2).
_SPARSE_SIGMA = -((2.0 * np.pi) ** 2)


class Solver(ChoiceEnum):
    """Eigen-solver of :func:`solve_modes` (the ``--solver`` choice)."""

    DENSE = "dense"
    SPARSE = "sparse"
    BANDED = "banded"
    BLOCH = "bloch"


def _check_params(params: TyreParams) -> None:
    if not isinstance(params, TyreParams):
        raise TypeError(f"params must be a TyreParams, got {type(params).__name__}.")


def _check_inputs(
    params: TyreParams, belt: Belt | str, m: int, mass: Mass | str = Mass.CONSISTENT
) -> tuple[Belt, Mass, int]:
    """Checks params, then parses belt, mass and m, in that order (it sets which error wins).

    Returns:
        (belt, mass, m), parsed.
    """
    _check_params(params)
    return Belt.parse(belt), Mass.parse(mass), elements.validate_m(m)


def _element_matrices(
    params: TyreParams, belt: Belt, m: int, mass: Mass
) -> tuple[np.ndarray, np.ndarray | None]:
    """Polar element stiffness and consistent mass (None for lumped), (2a, 2a) each."""
    k_el = elements.polar_element_stiffness(params, belt, m)
    m_el = elements.polar_element_mass(params, belt, m) if mass is Mass.CONSISTENT else None
    return k_el, m_el


def _scatter(element: np.ndarray, m: int, a: int, diagonal: np.ndarray) -> scipy.sparse.csr_matrix:
    """Sums the element matrix over the m elements (k, k+1 mod m) plus a nodal diagonal."""
    size = a * m
    nodes = np.stack([np.arange(m), (np.arange(m) + 1) % m], axis=1)  # (m, 2)
    dofs = (nodes[:, :, None] * a + np.arange(a)).reshape(m, 2 * a)  # (m, 2a)
    rows = np.broadcast_to(dofs[:, :, None], (m, 2 * a, 2 * a)).ravel()
    cols = np.broadcast_to(dofs[:, None, :], (m, 2 * a, 2 * a)).ravel()
    vals = np.broadcast_to(element, (m, 2 * a, 2 * a)).ravel()
    diag = np.tile(diagonal, m)
    rows = np.concatenate([rows, np.arange(size)])
    cols = np.concatenate([cols, np.arange(size)])
    vals = np.concatenate([vals, diag])
    mat = scipy.sparse.coo_matrix((vals, (rows, cols)), shape=(size, size)).tocsr()
    mat.sum_duplicates()
    mat.eliminate_zeros()
    return mat


def _as_format(mat: scipy.sparse.csr_matrix, sparse: bool) -> np.ndarray | scipy.sparse.csr_matrix:
    return mat if sparse else mat.toarray()


def stiffness_matrix(
    params: TyreParams, belt: Belt | str, m: int, *, sparse: bool = False
) -> np.ndarray | scipy.sparse.csr_matrix:
    """Assembled stiffness of belt and sidewall springs in polar node coordinates.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        sparse: Return a scipy.sparse CSR matrix instead of a dense array.

    Returns:
        K, shape (a m, a m) [N/m, N, N m]; symmetric, block-circulant.
    """
    belt, _, m = _check_inputs(params, belt, m)
    k_el = elements.polar_element_stiffness(params, belt, m)
    springs = elements.foundation_node_stiffness(params, belt, m)
    return _as_format(_scatter(k_el, m, belt.dofs_per_node, springs), sparse)


def mass_matrix(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    *,
    mass: Mass | str = Mass.CONSISTENT,
    sparse: bool = False,
) -> np.ndarray | scipy.sparse.csr_matrix:
    """Assembled mass matrix in polar node coordinates.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' (eqs. A2, A5) or 'lumped' (rho A ds, rho I ds).
        sparse: Return a scipy.sparse CSR matrix instead of a dense array.

    Returns:
        M, shape (a m, a m) [kg, kg m, kg m^2]; symmetric positive definite.
    """
    belt, mass, m = _check_inputs(params, belt, m, mass)
    a = belt.dofs_per_node
    if mass is Mass.LUMPED:
        diag = np.tile(elements.lumped_node_mass(params, belt, m), m)
        return _as_format(scipy.sparse.diags_array(diag, format="csr"), sparse)
    m_el = elements.polar_element_mass(params, belt, m)
    return _as_format(_scatter(m_el, m, a, np.zeros(a)), sparse)


def assemble(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    *,
    mass: Mass | str = Mass.CONSISTENT,
    sparse: bool = False,
) -> tuple[np.ndarray | scipy.sparse.csr_matrix, np.ndarray | scipy.sparse.csr_matrix]:
    """Returns (K, M) of :func:`stiffness_matrix` and :func:`mass_matrix`."""
    return (
        stiffness_matrix(params, belt, m, sparse=sparse),
        mass_matrix(params, belt, m, mass=mass, sparse=sparse),
    )


def assemble_cartesian(
    params: TyreParams, belt: Belt | str, m: int, *, mass: Mass | str = Mass.CONSISTENT
) -> tuple[np.ndarray, np.ndarray]:
    """Second, independent assembly: global Cartesian, then to polar node coordinates.

    Each element-frame matrix (eqs. A1-A5, B3) is rotated into global (x, z) with the
    rotation built from its two node positions, c = dx/l, s = dz/l; the sidewall springs
    are k_r ds e_r e_r^T + k_theta ds e_theta e_theta^T. The result is mapped to polar
    node coordinates by (x, z) = u_r e_r + u_theta e_theta node by node. It shares only
    the element-frame matrices with :func:`assemble`, not
    :func:`tyremjc.theory.elements.element_to_polar`.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' or 'lumped'.

    Returns:
        (K, M), dense, shape (a m, a m), in polar node coordinates [SI].
    """
    belt, mass, m = _check_inputs(params, belt, m, mass)
    a = belt.dofs_per_node
    theta = 2.0 * np.pi * np.arange(m) / m
    xz = params.radius * np.stack([np.cos(theta), np.sin(theta)], axis=1)
    ea = params.membrane_stiffness
    rho_a = params.density * params.area
    size = a * m
    k_cart = np.zeros((size, size))
    m_cart = np.zeros((size, size))
    for i in range(m):
        j = (i + 1) % m
        d = xz[j] - xz[i]
        length = float(np.hypot(*d))
        c, s = d / length
        node_rot = np.eye(a)
        node_rot[:2, :2] = [[c, s], [-s, c]]  # local (u, v) from global (x, z)
        rot = scipy.linalg.block_diag(node_rot, node_rot)
        if belt is Belt.TRUSS:
            k_loc = elements.truss_stiffness(ea, length)
            m_loc = elements.truss_mass_consistent(rho_a, length)
        else:
            k_loc = elements.beam_stiffness(ea, params.bending_stiffness, length)
            if belt is Belt.BEAMSTRING:
                k_loc = k_loc + elements.string_stiffness(params.belt_tension, length)
            m_loc = elements.beam_mass_consistent(rho_a, length)
        idx = np.r_[i * a : i * a + a, j * a : j * a + a]
        k_cart[np.ix_(idx, idx)] += rot.T @ k_loc @ rot
        if mass is Mass.CONSISTENT:
            m_cart[np.ix_(idx, idx)] += rot.T @ m_loc @ rot
    ds = params.circumference / m
    polar = np.zeros((size, size))
    for k in range(m):
        e_r = np.array([np.cos(theta[k]), np.sin(theta[k])])
        e_t = np.array([-np.sin(theta[k]), np.cos(theta[k])])
        sl = slice(k * a, k * a + 2)
        k_cart[sl, sl] += ds * (
            params.radial_stiffness * np.outer(e_r, e_r)
            + params.tangential_stiffness * np.outer(e_t, e_t)
        )
        if mass is Mass.LUMPED:
            m_cart[sl, sl] += rho_a * ds * np.eye(2)
            if a == 3:
                m_cart[k * a + 2, k * a + 2] += params.density * params.second_moment * ds
        block = np.eye(a)
        block[:2, 0] = e_r
        block[:2, 1] = e_t
        polar[k * a : k * a + a, k * a : k * a + a] = block  # (x, z, phi) = block @ (ur, ut, phi)
    k_pol = polar.T @ k_cart @ polar
    m_pol = polar.T @ m_cart @ polar
    return 0.5 * (k_pol + k_pol.T), 0.5 * (m_pol + m_pol.T)


def _circulant_blocks(
    params: TyreParams, belt: Belt, m: int, mass: Mass
) -> tuple[tuple[np.ndarray, np.ndarray], tuple[np.ndarray, np.ndarray]]:
    """((D_K, B_K), (D_M, B_M)): diagonal and upper neighbour blocks, (a, a) each."""
    a = belt.dofs_per_node
    k_el, m_el = _element_matrices(params, belt, m, mass)
    springs = np.diag(elements.foundation_node_stiffness(params, belt, m))
    d_k = k_el[:a, :a] + k_el[a:, a:] + springs
    b_k = k_el[:a, a:]
    if m_el is None:
        d_m = np.diag(elements.lumped_node_mass(params, belt, m))
        b_m = np.zeros((a, a))
    else:
        d_m = m_el[:a, :a] + m_el[a:, a:]
        b_m = m_el[:a, a:]
    return (d_k, b_k), (d_m, b_m)


def bloch_matrices(
    params: TyreParams, belt: Belt | str, m: int, *, mass: Mass | str = Mass.CONSISTENT
) -> tuple[np.ndarray, np.ndarray]:
    """Reduced Hermitian matrices K(n), M(n) for the wave numbers n = 0..m/2.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' or 'lumped'.

    Returns:
        (K(n), M(n)), complex, shape (m/2 + 1, a, a) each [SI]; real for n = 0 and m/2.
    """
    belt, mass, m = _check_inputs(params, belt, m, mass)
    (d_k, b_k), (d_m, b_m) = _circulant_blocks(params, belt, m, mass)
    phase = np.exp(2j * np.pi * np.arange(m // 2 + 1) / m)[:, None, None]
    k_n = d_k + b_k * phase + b_k.T * phase.conj()
    m_n = d_m + b_m * phase + b_m.T * phase.conj()
    return k_n, m_n


@dataclasses.dataclass(frozen=True)
class BlochSpectrum:
    """Exact spectrum of a belt by wave number (the Bloch/DFT route).

    Attributes:
        m: Number of elements [-].
        dofs_per_node: DOFs per node a [-].
        n: Modal numbers 0..m/2, shape (m/2 + 1,) [-].
        freq_hz: Frequencies, ascending per n (column r = frequency rank r, i.e. the modal
            group of :mod:`tyremjc.theory.modeid`), shape (m/2 + 1, a) [Hz].
        vectors: Amplitudes v of the Bloch waves q_k = v exp(i n theta_k), column r of
            ``vectors[n]`` for ``freq_hz[n, r]``, normalised v^H M(n) v = 1, complex,
            shape (m/2 + 1, a, a) [SI].
    """

    m: int
    dofs_per_node: int
    n: np.ndarray
    freq_hz: np.ndarray
    vectors: np.ndarray

    @property
    def multiplicity(self) -> np.ndarray:
        """Modes per (n, group) in the full belt (eq. 8): 1 or 2, shape (m/2 + 1,) [-]."""
        return np.array([modeid.multiplicity(int(n), self.m) for n in self.n])

    def sorted_modes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """All a m modes with multiplicity, ascending in frequency.

        Returns:
            (freq_hz, n, rank), each shape (a m,) [Hz, -, -].
        """
        mult = self.multiplicity
        nn = np.repeat(np.repeat(self.n, mult), self.dofs_per_node)
        rank = np.tile(np.arange(self.dofs_per_node), int(mult.sum()))
        freq = np.repeat(self.freq_hz, mult, axis=0).ravel()
        order = np.lexsort((rank, nn, freq))
        return freq[order], nn[order], rank[order]

    def real_shapes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Real, mass-normalised mode shapes of the full belt, ascending in frequency.

        A complex wave of 1 <= n < m/2 gives the two real shapes Re q and Im q of a
        double mode (M-orthogonal, each with q^T M q = m/2 before scaling).

        Returns:
            (freq_hz (a m,), n (a m,), shapes (a m, a m)) in polar node coordinates.
        """
        m, a = self.m, self.dofs_per_node
        theta = 2.0 * np.pi * np.arange(m) / m
        freqs, ns, shapes = [], [], []
        for i, n in enumerate(self.n):
            wave = np.exp(1j * n * theta)  # (m,)
            for r in range(a):
                v = self.vectors[i, :, r]
                q = np.outer(wave, v).ravel()  # node-major
                if modeid.multiplicity(int(n), m) == 1:
                    big = v[np.argmax(np.abs(v))]
                    q = (q * (np.abs(big) / big)).real / np.sqrt(m)
                    parts = [q]
                else:
                    parts = [q.real * np.sqrt(2.0 / m), q.imag * np.sqrt(2.0 / m)]
                for part in parts:
                    freqs.append(self.freq_hz[i, r])
                    ns.append(n)
                    shapes.append(part)
        freq = np.asarray(freqs)
        order = np.argsort(freq, kind="stable")
        return freq[order], np.asarray(ns)[order], np.asarray(shapes)[order]


def bloch_spectrum(
    params: TyreParams, belt: Belt | str, m: int, *, mass: Mass | str = Mass.CONSISTENT
) -> BlochSpectrum:
    """Solves the a x a Hermitian problem K(n) v = w^2 M(n) v for n = 0..m/2.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' or 'lumped'.

    Returns:
        Frequencies and Bloch amplitudes per wave number.
    """
    belt = Belt.parse(belt)
    m = elements.validate_m(m)
    k_n, m_n = bloch_matrices(params, belt, m, mass=mass)
    chol = np.linalg.cholesky(m_n)
    inv = np.linalg.inv(chol)
    reduced = inv @ k_n @ np.conj(np.swapaxes(inv, 1, 2))
    reduced = 0.5 * (reduced + np.conj(np.swapaxes(reduced, 1, 2)))
    lam, u = np.linalg.eigh(reduced)
    vectors = np.conj(np.swapaxes(inv, 1, 2)) @ u
    omega = np.sqrt(np.clip(lam, 0.0, None))
    return BlochSpectrum(
        m=m,
        dofs_per_node=belt.dofs_per_node,
        n=np.arange(m // 2 + 1),
        freq_hz=omega / (2.0 * np.pi),
        vectors=vectors,
    )


def interleaved_node_order(m: int) -> np.ndarray:
    """Node order 0, m-1, 1, m-2, ..., m/2 that turns the cyclic belt into a banded one.

    Ring neighbours k and k+1 end up at most 2 positions apart, so a matrix coupling only
    neighbouring nodes has 3 a - 1 off-diagonals.

    Args:
        m: Number of nodes [-], even.

    Returns:
        Node indices in the new order, shape (m,).
    """
    m = elements.validate_m(m)
    order = np.empty(m, dtype=int)
    order[0::2] = np.arange(m // 2)
    order[1::2] = m - 1 - np.arange(m // 2)
    return order


@dataclasses.dataclass(frozen=True)
class FEModes:
    """Modes of a finite-element belt, identified (:mod:`tyremjc.theory.modeid`).

    Attributes:
        params: Tyre parameters used.
        belt: Belt discretisation.
        mass: Mass model.
        solver: Eigen-solver used.
        m: Number of elements [-].
        table: Identified modes, ascending in frequency (frequencies, modal numbers,
            groups, radial fractions, ring counterparts and the shapes).
    """

    params: TyreParams
    belt: Belt
    mass: Mass
    solver: Solver
    m: int
    table: modeid.ModeTable

    @property
    def dofs_per_node(self) -> int:
        """DOFs per node a [-]."""
        return self.belt.dofs_per_node

    @property
    def freq_hz(self) -> np.ndarray:
        """Natural frequencies, ascending, shape (n_modes,) [Hz]."""
        return self.table.freq_hz

    @property
    def omega(self) -> np.ndarray:
        """Angular natural frequencies, shape (n_modes,) [rad/s]."""
        return 2.0 * np.pi * self.table.freq_hz

    @property
    def shapes(self) -> np.ndarray:
        """Mass-normalised mode shapes (q^T M q = 1), shape (n_modes, a m) [m, rad].

        Polar node coordinates, node-major; pure harmonics within degenerate pairs.
        """
        return self.table.shapes

    @property
    def n(self) -> np.ndarray:
        """Modal number of each mode, shape (n_modes,) [-]."""
        return self.table.n

    @property
    def group(self) -> np.ndarray:
        """Modal group of each mode ('radial', 'tangential', 'rotation'), (n_modes,)."""
        return self.table.group


def _check_n_modes(n_modes: int | None, size: int, solver: Solver) -> int:
    if n_modes is None:
        if solver is Solver.SPARSE:
            raise ValueError(
                f"solver 'sparse' computes the lowest n_modes modes only; pass n_modes in "
                f"[1, {size - 1}] (a m = {size}), or use solver 'dense', 'banded' or 'bloch' "
                "for all modes."
            )
        return size
    if isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer):
        raise TypeError(f"n_modes must be an integer, got {n_modes!r}.")
    upper = size - 1 if solver is Solver.SPARSE else size
    if not 1 <= n_modes <= upper:
        raise ValueError(
            f"n_modes must be in [1, {upper}] for solver '{solver.value}', got {n_modes}."
        )
    return int(n_modes)


def _solve_banded(
    k: scipy.sparse.csr_matrix, m_diag: np.ndarray, m: int, a: int, count: int, vectors: bool
) -> tuple[np.ndarray, np.ndarray | None]:
    perm = (interleaved_node_order(m)[:, None] * a + np.arange(a)).ravel()
    scale = 1.0 / np.sqrt(m_diag[perm])
    kp = k[perm][:, perm].tocoo()
    upper = kp.row <= kp.col
    row, col = kp.row[upper], kp.col[upper]
    vals = kp.data[upper] * scale[row] * scale[col]
    u = int(np.max(col - row))
    band = np.zeros((u + 1, a * m))
    band[u + row - col, col] = vals
    select = {} if count == a * m else {"select": "i", "select_range": (0, count - 1)}
    if not vectors:
        return scipy.linalg.eig_banded(band, lower=False, eigvals_only=True, **select), None
    lam, y = scipy.linalg.eig_banded(band, lower=False, **select)
    x = np.empty_like(y)
    x[perm] = y * scale[:, None]
    return lam, x


def _prepare(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    mass: Mass | str,
    solver: Solver | str,
    n_modes: int | None,
) -> tuple[Belt, Mass, Solver, int, int]:
    _check_params(params)
    belt = Belt.parse(belt)
    mass = Mass.parse(mass)
    solver = Solver.parse(solver)
    m = elements.validate_m(m)
    count = _check_n_modes(n_modes, belt.dofs_per_node * m, solver)
    if solver is Solver.BANDED and mass is not Mass.LUMPED:
        raise ValueError(
            "solver 'banded' needs mass='lumped' (it scales by M^-1/2 of a diagonal mass); "
            "use 'dense', 'sparse' or 'bloch' for the consistent mass."
        )
    return belt, mass, solver, m, count


def _eigen(
    params: TyreParams,
    belt: Belt,
    m: int,
    mass: Mass,
    solver: Solver,
    count: int,
    vectors: bool,
) -> tuple[np.ndarray, np.ndarray | None, scipy.sparse.csr_matrix]:
    """(freq_hz (count,), shapes (count, a m) or None, sparse M) of the lowest modes."""
    a = belt.dofs_per_node
    size = a * m
    if solver is Solver.BLOCH:
        m_mat = mass_matrix(params, belt, m, mass=mass, sparse=True)
        spectrum = bloch_spectrum(params, belt, m, mass=mass)
        if not vectors:
            return spectrum.sorted_modes()[0][:count], None, m_mat
        freq, _, shapes = spectrum.real_shapes()
        return freq[:count], shapes[:count], m_mat
    k_mat, m_mat = assemble(params, belt, m, mass=mass, sparse=True)
    if solver is Solver.DENSE:
        subset = None if count == size else (0, count - 1)
        out = scipy.linalg.eigh(
            k_mat.toarray(), m_mat.toarray(), subset_by_index=subset, eigvals_only=not vectors
        )
        lam, vec = out if vectors else (out, None)
    elif solver is Solver.SPARSE:
        out = scipy.sparse.linalg.eigsh(
            k_mat.tocsc(),
            k=count,
            M=m_mat.tocsc(),
            sigma=_SPARSE_SIGMA,
            which="LM",
            return_eigenvectors=vectors,
        )
        lam, vec = out if vectors else (out, None)
        order = np.argsort(lam)
        lam = lam[order]
        if vec is not None:
            vec = vec[:, order]
            vec = vec / np.sqrt(np.einsum("ij,ij->j", vec, m_mat @ vec))
    else:
        lam, vec = _solve_banded(k_mat, m_mat.diagonal(), m, a, count, vectors)
    freq = np.sqrt(np.clip(lam, 0.0, None)) / (2.0 * np.pi)
    return freq, (None if vec is None else vec.T), m_mat


def frequencies_hz(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    *,
    mass: Mass | str = Mass.CONSISTENT,
    solver: Solver | str = Solver.DENSE,
    n_modes: int | None = None,
) -> np.ndarray:
    """Natural frequencies only (no shapes, no identification), ascending.

    The same solvers and arguments as :func:`solve_modes`; cheaper where the solver can
    skip the eigenvectors (banded O(N b^2) instead of O(N^3), bloch O(m a^3)).

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' or 'lumped'.
        solver: 'dense', 'sparse', 'banded' (lumped mass only) or 'bloch'.
        n_modes: Number of lowest modes [-]; None for all (required for 'sparse').

    Returns:
        Frequencies, shape (n_modes or a m,) [Hz].
    """
    belt, mass, solver, m, count = _prepare(params, belt, m, mass, solver, n_modes)
    return _eigen(params, belt, m, mass, solver, count, vectors=False)[0]


def solve_modes(
    params: TyreParams,
    belt: Belt | str,
    m: int,
    *,
    mass: Mass | str = Mass.CONSISTENT,
    solver: Solver | str = Solver.DENSE,
    n_modes: int | None = None,
    cluster_rtol: float = modeid.DEFAULT_CLUSTER_RTOL,
    grouping: modeid.Grouping | str = modeid.Grouping.BRANCH,
) -> FEModes:
    """Natural frequencies and mass-normalised mode shapes of a finite-element belt.

    Args:
        params: Tyre parameters.
        belt: 'truss', 'beam' or 'beamstring'.
        m: Number of elements [-], even, >= 8.
        mass: 'consistent' (the paper's) or 'lumped' (the MuJoCo model's).
        solver: 'dense', 'sparse', 'banded' (lumped mass only) or 'bloch'.
        n_modes: Number of lowest modes to return [-]; None for all a m (required for
            'sparse', which needs n_modes < a m).
        cluster_rtol: Relative gap of near-equal frequencies de-mixed by the mode
            identification [-] (see :func:`tyremjc.theory.modeid.identify_modes`).
        grouping: Modal-group assignment of beams, 'branch' or 'rank' (see
            :mod:`tyremjc.theory.modeid`).

    Returns:
        The identified modes, ascending in frequency.

    Raises:
        ValueError: For an unknown belt, mass or solver, an odd m or m < 8, n_modes out
            of range, or 'banded' with consistent mass.
    """
    belt, mass, solver, m, count = _prepare(params, belt, m, mass, solver, n_modes)
    grouping = modeid.Grouping.parse(grouping)
    freq, shapes, m_mat = _eigen(params, belt, m, mass, solver, count, vectors=True)
    table = modeid.identify_modes(
        freq,
        shapes,
        m=m,
        dofs_per_node=belt.dofs_per_node,
        params=params,
        mass=m_mat,
        cluster_rtol=cluster_rtol,
        grouping=grouping,
    )
    return FEModes(params=params, belt=belt, mass=mass, solver=solver, m=m, table=table)
