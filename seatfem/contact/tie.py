"""Penalty tie of a node set to a surface.

Each tied node ``s`` is projected once, in the reference configuration, onto its closest master
segment ``x_1 → x_2``, giving the coordinates ``α = ξ`` along the segment and ``β = g/L``
across it. The tie keeps the node at the point that moves with the segment,

    x_target = x_1 + α t + β R t,    t = x_2 − x_1,    R t = (t_y, −t_x),

which is *linear* in the nodal positions, so the tie force ``f_s = −k (x_s − x_target)``
(and its reaction on the master nodes) has the constant, symmetric tangent ``−k Bᵀ B`` with
``B = [I, −(1 − α) I + β R, −α I − β R]``. A rigid motion of the whole pair gives zero force,
and the forces sum to zero. The spring ``k`` is ``ε ℓ h`` (penalty × tributary length ×
thickness), as for contact.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.contact.assembly import pair_dofs, scatter_forces, scatter_matrix
from seatfem.contact.parameters import positive_per_node
from seatfem.contact.search import SegmentSearch, closest_segment
from seatfem.contact.surface import MasterSurface, tributary_lengths
from seatfem.errors import InputError, check_range

_R = np.array([[0.0, 1.0], [-1.0, 0.0]])  # R t = (t_y, −t_x)


class PenaltyTie:
    """Tie slave nodes to a master surface with linear penalty springs.

    Parameters
    ----------
    slave_nodes : (k,) int
        Nodes to tie.
    master_edges : (m, 2) int
        Surface segments (a chain, master on the left).
    reference_points : (n_points, 2)
        Reference coordinates of all mesh points.
    thickness : float
        Out-of-plane depth, m.
    penalty : float or (k,) array
        Pa per metre of separation.
    slave_edges : (s, 2) int, optional
        Edges of the tied surface, for the tributary lengths.
    tolerance : float, optional
        Largest distance from a tied node to the surface, m; default half the longest master
        segment. A node farther away is an input error (it would be tied across a gap).
    """

    def __init__(self, slave_nodes, master_edges, reference_points, thickness: float, penalty, *,
                 slave_edges=None, tolerance: float | None = None):
        points = np.asarray(reference_points, dtype=float)
        self.slave_nodes = np.asarray(slave_nodes, dtype=np.int64).ravel()
        if self.slave_nodes.size == 0:
            raise InputError("slave_nodes: the tied node set is empty")
        surface = MasterSurface(master_edges, "master_edges")
        self.master_edges = surface.edges
        self.thickness = check_range("thickness", thickness, 0.0, low_open=True)
        k = self.slave_nodes.size
        self.penalty = positive_per_node("penalty", penalty, k)
        tributary, _ = tributary_lengths(points, self.slave_nodes, slave_edges)
        self.k_tie = self.penalty * tributary * self.thickness
        self.n_points = points.shape[0]
        lengths = np.linalg.norm(points[self.master_edges[:, 1]] - points[self.master_edges[:, 0]],
                                 axis=1)
        limit = 0.5 * lengths.max() if tolerance is None else check_range("tolerance", tolerance,
                                                                          0.0)
        segment, alpha, beta, distance = _project(points, self.slave_nodes, self.master_edges,
                                                  limit)
        if np.any(distance > limit):
            i = int(np.argmax(distance))
            raise InputError(f"slave_nodes: node {int(self.slave_nodes[i])} is {distance[i]:.3g} m "
                             f"from the tie surface, more than the tolerance {limit:.3g} m")
        self.segment = segment
        nodes = np.column_stack([self.slave_nodes, self.master_edges[segment]])
        self.dofs = pair_dofs(nodes)                                   # (k, 6)
        eye = np.eye(2)
        a, b = alpha[:, None, None], beta[:, None, None]
        self.B = np.concatenate([np.broadcast_to(eye, (k, 2, 2)), -(1 - a) * eye + b * _R,
                                 -a * eye - b * _R], axis=2)           # (k, 2, 6)
        blocks = -self.k_tie[:, None, None] * np.einsum("kai,kaj->kij", self.B, self.B)
        self._K = scatter_matrix(self.n_points, self.dofs, blocks)

    def initial_state(self):
        """A tie has no history."""
        return None

    def nodal_stiffness(self) -> np.ndarray:
        """Tie spring of each tied node, N/m, (k,)."""
        return self.k_tie.copy()

    def separation(self, x: np.ndarray) -> np.ndarray:
        """``x_s − x_target`` of each tied node, (k, 2) m."""
        q = x.reshape(-1)[self.dofs]                                   # (k, 6)
        return np.einsum("kai,ki->ka", self.B, q)

    def force(self, x: np.ndarray, dt: float, state=None, **labels) -> tuple[np.ndarray, None]:
        """Tie force on every node, ``(n_points, 2)`` N: ``−k Bᵀ (B q)`` per tied node."""
        gap = self.separation(np.asarray(x, dtype=float))
        f6 = -self.k_tie[:, None] * np.einsum("kai,ka->ki", self.B, gap)
        return scatter_forces(self.n_points, self.dofs, f6), None

    def tangent(self, x: np.ndarray, dt: float, state=None, **labels
                ) -> tuple[np.ndarray, sp.csr_matrix, None]:
        """``(f, K, None)``; K is constant (the tie is linear)."""
        f, _ = self.force(x, dt, state)
        return f, self._K.copy(), None

    def report(self, x: np.ndarray, state=None) -> dict:
        """Separation (k, 2) m and tie force per node (k, 2) N, and the largest separation."""
        gap = self.separation(np.asarray(x, dtype=float))
        return {"separation": gap, "force": -self.k_tie[:, None] * gap,
                "max_separation": float(np.max(np.linalg.norm(gap, axis=1)))}


def _project(points, slave_nodes, edges, limit):
    """Closest segment, α, β (both unclamped) and distance of each tied node, (k,) each."""
    search = SegmentSearch(edges, slave_nodes, search_distance=limit, reuse_distance=0.0)
    segment, alpha, distance, _ = closest_segment(points, edges, slave_nodes,
                                                  search.candidates(points))
    t = points[edges[segment, 1]] - points[edges[segment, 0]]
    d = points[slave_nodes] - points[edges[segment, 0]]
    beta = np.einsum("ki,ki->k", d, t @ _R.T) / np.einsum("ki,ki->k", t, t)
    return segment, alpha, beta, distance
