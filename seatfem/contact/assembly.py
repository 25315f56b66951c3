"""Collect pair forces and stiffness blocks, and scatter them onto the nodes of the whole mesh."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.contact.state import ContactState


def pair_dofs(nodes: np.ndarray) -> np.ndarray:
    """Global dofs ``2·node + component`` of pairs' nodes: (p, n) nodes → (p, 2n) dofs."""
    return (2 * nodes[:, :, None] + np.arange(2)).reshape(nodes.shape[0], -1)


def scatter_forces(n_points: int, dofs: np.ndarray, forces: np.ndarray) -> np.ndarray:
    """Sum pair forces ``(p, 2n)`` at their ``dofs`` ``(p, 2n)`` into an ``(n_points, 2)`` array."""
    f = np.bincount(dofs.ravel(), weights=forces.ravel(), minlength=2 * n_points)
    return f.reshape(n_points, 2)


def scatter_matrix(n_points: int, dofs: np.ndarray, blocks: np.ndarray) -> sp.csr_matrix:
    """Sum pair blocks ``(p, 2n, 2n)`` into a CSR matrix ``(2 n_points, 2 n_points)``."""
    n = 2 * n_points
    rows = np.broadcast_to(dofs[:, :, None], blocks.shape).ravel()
    cols = np.broadcast_to(dofs[:, None, :], blocks.shape).ravel()
    return sp.csr_matrix((blocks.ravel(), (rows, cols)), shape=(n, n))


class PairCollector:
    """Per-slave results of one call and the pair blocks to scatter, filled pair group by group."""

    def __init__(self, k: int, state: ContactState, *, inside: np.ndarray | None = None,
                 gap: np.ndarray | None = None, segment: np.ndarray | None = None,
                 xi: np.ndarray | None = None):
        """Open nodes everywhere, or, given ``inside`` (k,) bool, the foot points ``segment``,
        ``xi`` and line ``gap`` (each (k,)) of the nodes inside a segment."""
        if inside is None:
            self.gap = np.full(k, np.inf)
            self.segment = np.full(k, -1, dtype=np.int64)
            self.stick_xi = np.zeros(k)
        else:
            self.gap = np.where(inside, gap, np.inf)
            self.segment = np.where(inside, segment, -1)
            self.stick_xi = np.where(inside, xi, 0.0)
        self.normal, self.tangential = np.zeros(k), np.zeros(k)
        self.slip, self.dissipation = state.slip.copy(), state.dissipation.copy()
        self.damping_work = state.damping_work.copy()
        self.status = np.zeros(k, dtype=np.int8)         # all ContactStatus.OPEN (= 0)
        self.slave_force = np.zeros((k, 2))
        self._dofs, self._forces, self._blocks = [], [], []

    def add(self, slaves: np.ndarray, nodes: np.ndarray | None, forces: np.ndarray, blocks, *,
            dofs: np.ndarray | None = None) -> None:
        """Pairs of slave indices ``slaves`` (p,), nodes (p, 3), forces (p, 6), blocks (p, 6, 6);
        instead of the nodes, their :func:`pair_dofs` ``dofs`` (p, 6) where the caller has them."""
        self.slave_force[slaves] = forces[:, :2]
        self._dofs.append(pair_dofs(nodes) if dofs is None else dofs)
        self._forces.append(forces)
        if blocks is not None:
            self._blocks.append(blocks)

    def stacked_dofs(self) -> np.ndarray:
        return _stacked(self._dofs, (0, 6), np.int64)

    def stacked_forces(self) -> tuple[np.ndarray, np.ndarray]:
        return self.stacked_dofs(), _stacked(self._forces, (0, 6), float)

    def stacked_blocks(self) -> np.ndarray:
        return _stacked(self._blocks, (0, 6, 6), float)


def _stacked(groups: list[np.ndarray], empty_shape: tuple[int, ...], dtype) -> np.ndarray:
    """The pair groups one after the other (the only group itself when there is one)."""
    if len(groups) == 1:
        return groups[0]
    return np.concatenate(groups) if groups else np.zeros(empty_shape, dtype=dtype)
