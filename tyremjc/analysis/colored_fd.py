"""Colored (compressed) finite differences of one MuJoCo step, using the belt's sparsity.

``mjd_transitionFD`` perturbs every state coordinate on its own: 2 nv + 2 nv steps for
centred differences, O(nv^2) work, which dominates the modal pipeline from m ~ 128. The
tyre's step Jacobian is sparse: with the rim fixed, the mass is diagonal and a tendon joins
two neighbouring nodes, so column j of dx'/dx has entries only on the DOFs of the nodes
next to j. Columns without a common row can be perturbed together and separated afterwards
(Curtis, Powell and Reid 1974): a distance-2 colouring of the coupling graph gives 3 to 5
colours of nodes, hence about 4 a (centred: 8 a) steps whatever m is.

The sparsity is read from the compiled model (tendon joint sets, the mass matrix pattern),
never assumed; it holds with contact and gravity disabled, as the linearisation disables
them. The differencing is that of ``mjd_transitionFD``: positions perturbed with
``mj_integratePos``, next positions compared with ``mj_differentiatePos``, warm-start and
time restored before each step. :func:`tyremjc.analysis.modal.linearize_transition` uses it for
large models; tests check it against ``mjd_transitionFD``.
"""

from __future__ import annotations

import mujoco
import numpy as np
import scipy.sparse

__all__ = ["coupling_pattern", "distance2_coloring", "transition_colored"]


def coupling_pattern(model: mujoco.MjModel, data: mujoco.MjData) -> scipy.sparse.csr_array:
    """Structural pattern of the step Jacobian's blocks, shape (nv, nv), boolean.

    The passive forces couple the DOFs that a tendon spans (and each joint with itself);
    the acceleration applies M^-1, which is dense within a kinematic tree at most. So
    d(q', v')/d(q, v) has the pattern of T (K + C + I), T the same-tree blocks. Contact
    and equality constraints are not included (they are disabled for the linearisation).
    """
    del data  # the pattern is structural
    nv = model.nv

    def pattern(rows: list[np.ndarray], cols: list[np.ndarray]) -> scipy.sparse.csr_array:
        r = np.concatenate(rows) if rows else np.zeros(0, dtype=int)
        c = np.concatenate(cols) if cols else np.zeros(0, dtype=int)
        data_ = np.ones(len(r), dtype=np.int8)
        out = scipy.sparse.coo_array((data_, (r, c)), shape=(nv, nv)).tocsr()
        out.data[:] = 1
        return out

    rows, cols = [np.arange(nv)], [np.arange(nv)]
    for t in range(model.ntendon):
        adr, num = model.tendon_adr[t], model.tendon_num[t]
        dofs = []
        for w in range(adr, adr + num):
            if model.wrap_type[w] != mujoco.mjtWrap.mjWRAP_JOINT:
                raise ValueError("colored differences support fixed (joint) tendons only.")
            dofs.append(model.jnt_dofadr[model.wrap_objid[w]])
        dofs = np.asarray(dofs)
        rows.append(np.repeat(dofs, len(dofs)))
        cols.append(np.tile(dofs, len(dofs)))
    forces = pattern(rows, cols)
    tree = model.dof_treeid
    rows, cols = [], []
    for t in np.unique(tree):
        dofs = np.flatnonzero(tree == t)
        rows.append(np.repeat(dofs, len(dofs)))
        cols.append(np.tile(dofs, len(dofs)))
    inverse_mass = pattern(rows, cols)
    step = (inverse_mass @ forces).tocsr()
    step.data[:] = 1
    return step.astype(bool)


def distance2_coloring(pattern: scipy.sparse.csr_array) -> np.ndarray:
    """Greedy colouring of columns so that no two of a colour share a non-zero row.

    Returns:
        Colour of each column, shape (nv,), values 0..n_colors - 1.
    """
    nv = pattern.shape[0]
    csc = scipy.sparse.csc_array(pattern)
    colors = np.full(nv, -1)
    for j in range(nv):
        rows = csc.indices[csc.indptr[j] : csc.indptr[j + 1]]
        # Columns sharing a row with column j.
        neighbours = np.unique(
            np.concatenate(
                [pattern.indices[pattern.indptr[i] : pattern.indptr[i + 1]] for i in rows]
            )
        )
        used = set(colors[neighbours][colors[neighbours] >= 0].tolist())
        color = 0
        while color in used:
            color += 1
        colors[j] = color
    return colors


def transition_colored(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    eps: float = 1e-6,
    *,
    centered: bool = True,
) -> scipy.sparse.csr_array:
    """The state-transition Jacobian A = dx'/dx of ``mj_step`` by coloured differences.

    Args:
        model: The model (actuator-free state: na must be 0).
        data: The linearisation point (qpos, qvel, time; restored afterwards).
        eps: Finite-difference step [m, rad, m/s, rad/s].
        centered: Centred (default) or forward differences.

    Returns:
        A, shape (2 nv, 2 nv), sparse, in the state layout of ``mjd_transitionFD``
        (position tangent, then velocity).
    """
    if model.na:
        raise ValueError("colored differences need a model without actuator activations.")
    nv = model.nv
    pattern = coupling_pattern(model, data)
    colors = distance2_coloring(pattern)
    n_colors = int(colors.max()) + 1
    qpos0 = data.qpos.copy()
    qvel0 = data.qvel.copy()
    time0 = data.time
    warm0 = data.qacc_warmstart.copy()
    ctrl0 = data.ctrl.copy()

    def step(dq: np.ndarray, dv: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        data.qpos[:] = qpos0
        mujoco.mj_integratePos(model, data.qpos, dq, 1.0)
        data.qvel[:] = qvel0 + dv
        data.time = time0
        data.qacc_warmstart[:] = warm0
        data.ctrl[:] = ctrl0
        mujoco.mj_step(model, data)
        return data.qpos.copy(), data.qvel.copy()

    base_qpos, base_qvel = step(np.zeros(nv), np.zeros(nv))
    rows_a, cols_a, vals_a = [], [], []
    # Next-state rows a column j can touch: its pattern rows, in both state halves.
    csc = scipy.sparse.csc_array(pattern)
    col_rows = [csc.indices[csc.indptr[j] : csc.indptr[j + 1]] for j in range(nv)]
    for half in (0, 1):  # 0: position columns, 1: velocity columns
        for color in range(n_colors):
            members = np.flatnonzero(colors == color)
            direction = np.zeros(nv)
            direction[members] = eps
            zero = np.zeros(nv)
            plus = step(direction, zero) if half == 0 else step(zero, direction)
            if centered:
                minus = step(-direction, zero) if half == 0 else step(zero, -direction)
            else:
                minus = (base_qpos, base_qvel)
            dpos = np.zeros(nv)
            mujoco.mj_differentiatePos(model, dpos, 1.0, minus[0], plus[0])
            dvel = plus[1] - minus[1]
            scale = 1.0 / (2.0 * eps if centered else eps)
            for j in members:
                r = col_rows[j]
                col = j + half * nv
                rows_a.append(r)
                cols_a.append(np.full(len(r), col))
                vals_a.append(dpos[r] * scale)
                rows_a.append(r + nv)
                cols_a.append(np.full(len(r), col))
                vals_a.append(dvel[r] * scale)
    # Restore the state.
    data.qpos[:] = qpos0
    data.qvel[:] = qvel0
    data.time = time0
    data.qacc_warmstart[:] = warm0
    mujoco.mj_forward(model, data)
    a = scipy.sparse.coo_array(
        (np.concatenate(vals_a), (np.concatenate(rows_a), np.concatenate(cols_a))),
        shape=(2 * nv, 2 * nv),
    )
    return scipy.sparse.csr_array(a)
