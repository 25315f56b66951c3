"""Scatter pair forces and stiffness blocks onto the nodes of the whole mesh."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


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
