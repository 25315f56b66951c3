"""The map between generalised degrees of freedom ``q`` and nodal displacements.

``q`` holds, in order, the x and y displacement of every *independent* node (an active node that
does not belong to a rigid body) and then ``(u_x, u_y, θ)`` of each rigid body's reference point.
Rigid-body nodes follow their reference point (see :mod:`seatfem.model.rigid`).

The map ``u(q)`` is nonlinear only through the rigid rotations; its Jacobian
``G = ∂u/∂q`` (sparse, ``(2 n_points, n_dof)``) reduces forces, ``f_q = Gᵀ f``, and stiffness,
``K_q = Gᵀ K G + K_geo``, where the geometric term of a rigid body is
``∂²u_j/∂θ² · f_j = −(R d_j) · f_j`` on its θθ entry.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.errors import InputError


_IDENTITY = np.eye(2)


def rotation(theta: float) -> np.ndarray:
    """2×2 rotation matrix R(θ)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


class DofMap:
    """Generalised dofs of a mesh with rigid bodies.

    Parameters
    ----------
    n_points : int
        Number of mesh points.
    active_nodes : ndarray of int, shape (k,)
        Nodes that carry mass or stiffness (those of some body or rigid body).
    rigid_nodes : list of ndarray of int
        The nodes of each rigid body.
    offsets : list of ndarray, shape (k_r, 2)
        ``d_j = X_j − X_r`` of each rigid body's nodes from its reference point.
    """

    def __init__(self, n_points: int, active_nodes: np.ndarray, rigid_nodes: list, offsets: list):
        self.n_points = int(n_points)
        is_rigid = np.zeros(n_points, dtype=bool)
        for r, nodes in enumerate(rigid_nodes):
            if np.any(is_rigid[nodes]):
                twice = nodes[is_rigid[nodes]][0]
                raise InputError(f"node {twice} belongs to two rigid bodies; rigid bodies must not share nodes")
            is_rigid[nodes] = True
        active = np.zeros(n_points, dtype=bool)
        active[active_nodes] = True
        self.free_nodes = np.flatnonzero(active & ~is_rigid)
        self.rigid_nodes = [np.asarray(n, dtype=np.int64) for n in rigid_nodes]
        self.offsets = [np.asarray(d, dtype=float) for d in offsets]
        self.n_node_dofs = 2 * self.free_nodes.size
        self.n_dof = self.n_node_dofs + 3 * len(rigid_nodes)
        # flat nodal dof (2*node + c) of each independent q entry
        self._flat = (2 * self.free_nodes[:, None] + np.arange(2)).ravel()
        # the same entries as a slice when the free nodes are consecutive (no rigid or inactive
        # node among them): a plain copy instead of an indexed one
        first = int(self._flat[0]) if self._flat.size else 0
        consecutive = np.array_equal(self._flat, np.arange(first, first + self._flat.size))
        self._free = slice(first, first + self._flat.size) if consecutive else self._flat
        # every mesh point an independent node: u(q) is q itself, read as (n_points, 2)
        self._identity = consecutive and first == 0 and self.n_dof == 2 * self.n_points
        self._dof_of_flat = np.full(2 * n_points, -1, dtype=np.int64)
        self._dof_of_flat[self._flat] = np.arange(self.n_node_dofs)
        self._is_rigid = is_rigid
        # (nodes, offsets d, first q index) of each rigid body, and the rotated offsets of the
        # latest angle of each (the explicit loop asks for them three times per increment)
        self._rigid = [(n, d, self.n_node_dofs + 3 * r)
                       for r, (n, d) in enumerate(zip(self.rigid_nodes, self.offsets))]
        self._rotated = [(None, None, None)] * len(self._rigid)

    # -- indices ------------------------------------------------------------------------
    def node_dofs(self, nodes: np.ndarray, component: int, what: str = "condition") -> np.ndarray:
        """q indices of ``nodes`` along ``component``; rigid or inactive nodes are an error."""
        nodes = np.asarray(nodes, dtype=np.int64)
        if np.any(self._is_rigid[nodes]):
            bad = nodes[self._is_rigid[nodes]][0]
            raise InputError(f"{what}: node {bad} belongs to a rigid body; act on its reference point instead")
        dofs = self._dof_of_flat[2 * nodes + component]
        if np.any(dofs < 0):
            bad = nodes[dofs < 0][0]
            raise InputError(f"{what}: node {bad} belongs to no body, so it has no degree of freedom")
        return dofs

    def rigid_dof(self, index: int, component: int) -> int:
        """q index of component (0 x, 1 y, 2 θ) of rigid body number ``index``."""
        return self.n_node_dofs + 3 * index + component

    # -- the map ------------------------------------------------------------------------
    def _rotated_offsets(self, r: int, theta) -> tuple[np.ndarray, np.ndarray]:
        """``(R(θ) − I) d_j`` and ``R(θ) d_j`` of rigid body ``r``'s nodes, ``(k_r, 2)`` each,
        kept for the latest ``θ`` (the same products every time, so the values are too)."""
        last, moved, rotated = self._rotated[r]
        if last != theta:
            d, R = self.offsets[r], rotation(theta)
            last, moved, rotated = theta, d @ (R - _IDENTITY).T, d @ R.T
            self._rotated[r] = (last, moved, rotated)
        return moved, rotated

    def nodal(self, q: np.ndarray) -> np.ndarray:
        """Nodal displacements u(q), shape (n_points, 2); zero on inactive nodes.

        Where every mesh point is an independent node (no rigid body, no inactive point) this
        is a read-only view of ``q`` (the explicit loop asks for it twice per increment): copy
        it to keep it while ``q`` changes."""
        if self._identity:
            return _read_only(q.reshape(self.n_points, 2))
        u = np.zeros((self.n_points, 2))
        u.reshape(-1)[self._free] = q[: self.n_node_dofs]
        for r, (nodes, _, k) in enumerate(self._rigid):
            u[nodes] = q[k: k + 2] + self._rotated_offsets(r, q[k + 2])[0]
        return u

    def nodal_velocity(self, q: np.ndarray, qdot: np.ndarray) -> np.ndarray:
        """Nodal velocities v = G(q) q̇, shape (n_points, 2): ``v_j = v_r + θ̇ e_z × R d_j`` (a
        read-only view of ``q̇`` where :meth:`nodal` is one of ``q``)."""
        if self._identity:
            return _read_only(qdot.reshape(self.n_points, 2))
        v = np.zeros((self.n_points, 2))
        v.reshape(-1)[self._free] = qdot[: self.n_node_dofs]
        for r, (nodes, _, k) in enumerate(self._rigid):
            rd = self._rotated_offsets(r, q[k + 2])[1]
            normal = np.empty_like(rd)                       # e_z × R d_j = (−(Rd)_y, (Rd)_x)
            np.negative(rd[:, 1], out=normal[:, 0])
            normal[:, 1] = rd[:, 0]
            v[nodes] = qdot[k: k + 2] + qdot[k + 2] * normal
        return v

    def reduce(self, f: np.ndarray, q: np.ndarray) -> np.ndarray:
        """Generalised force Gᵀ f from nodal forces f of shape (n_points, 2); returns (n_dof,)
        (``f`` itself, flattened, where :meth:`nodal` is a view of ``q``)."""
        if self._identity:
            return f.reshape(-1)
        out = np.empty(self.n_dof)
        out[: self.n_node_dofs] = f.reshape(-1)[self._free]
        for r, (nodes, _, k) in enumerate(self._rigid):
            rd = self._rotated_offsets(r, q[k + 2])[1]
            fj = f[nodes]
            out[k: k + 2] = np.add.reduce(fj, axis=0)
            out[k + 2] = np.add.reduce(rd[:, 0] * fj[:, 1] - rd[:, 1] * fj[:, 0])
        return out

    def jacobian(self, q: np.ndarray) -> sp.csr_matrix:
        """G = ∂u/∂q, sparse of shape (2 n_points, n_dof)."""
        rows = [self._flat]
        cols = [np.arange(self.n_node_dofs)]
        vals = [np.ones(self.n_node_dofs)]
        for r, (nodes, d) in enumerate(zip(self.rigid_nodes, self.offsets)):
            k = self.rigid_dof(r, 0)
            rd = d @ rotation(q[k + 2]).T
            fx, fy = 2 * nodes, 2 * nodes + 1
            rows += [fx, fy, fx, fy]
            cols += [np.full(nodes.size, k), np.full(nodes.size, k + 1),
                     np.full(nodes.size, k + 2), np.full(nodes.size, k + 2)]
            vals += [np.ones(nodes.size), np.ones(nodes.size), -rd[:, 1], rd[:, 0]]
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(2 * self.n_points, self.n_dof))

    def reduce_matrix(self, K: sp.spmatrix, q: np.ndarray, f: np.ndarray | None = None) -> sp.csr_matrix:
        """Gᵀ K G, plus the rigid geometric term −Σ (R d_j)·f_j on θθ when nodal forces f are given."""
        G = self.jacobian(q)
        Kq = (G.T @ K @ G).tocsr()
        if f is not None and self.rigid_nodes:
            diag = np.zeros(self.n_dof)
            for r, (nodes, d) in enumerate(zip(self.rigid_nodes, self.offsets)):
                k = self.rigid_dof(r, 2)
                rd = d @ rotation(q[k]).T
                diag[k] = -np.sum(rd * f[nodes])
            Kq = (Kq + sp.diags(diag)).tocsr()
        return Kq


def _read_only(view: np.ndarray) -> np.ndarray:
    """``view`` marked read-only, so that writing into it fails instead of changing q."""
    view.flags.writeable = False
    return view
