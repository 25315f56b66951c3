"""Which cell owns an edge, and which way a side set faces."""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError


def edge_owners(points: np.ndarray, blocks: list, edges: np.ndarray) -> np.ndarray:
    """Global index (m,) of a cell that has each edge (m, 2) of corner nodes as one of its sides.

    Every cell side (a, b) gets the key min·n + max (n = number of points); the edges are looked up
    among the sorted keys. Cells are counted block after block. :class:`InputError` when an edge
    bounds no cell.
    """
    n = points.shape[0]
    keys, owner = [], []
    offset = 0
    for b in blocks:
        c = b.cells[:, : b.kind.n_corners]
        z = np.roll(c, -1, axis=1)
        keys.append((np.minimum(c, z) * n + np.maximum(c, z)).ravel())
        owner.append(np.repeat(offset + np.arange(c.shape[0]), c.shape[1]))
        offset += c.shape[0]
    keys, owner = np.concatenate(keys), np.concatenate(owner)
    order = np.argsort(keys, kind="stable")
    edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
    wanted = np.minimum(edges[:, 0], edges[:, 1]) * n + np.maximum(edges[:, 0], edges[:, 1])
    pos = np.minimum(np.searchsorted(keys[order], wanted), len(order) - 1)
    if np.any(keys[order][pos] != wanted):
        raise InputError("edges that bound no cell are not allowed: side-set edges must be cell sides")
    return owner[order][pos]


def outward_normals(points: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Unit normals (m, 2) n = (t_y, −t_x)/|t| of edges (m, 2), t = x_b − x_a: outward when the part
    lies to the left of a → b."""
    t = points[edges[:, 1]] - points[edges[:, 0]]
    return np.column_stack([t[:, 1], -t[:, 0]]) / np.linalg.norm(t, axis=1)[:, None]


def owner_on_left(points: np.ndarray, blocks: list, edges: np.ndarray) -> np.ndarray:
    """(m,) bool: the owning cell's corner centre lies to the left of each edge a → b."""
    corners = np.concatenate([points[b.cells[:, : b.kind.n_corners]].mean(axis=1) for b in blocks])
    centre = corners[edge_owners(points, blocks, edges)]
    return np.einsum("ij,ij->i", centre - points[edges[:, 0]], outward_normals(points, edges)) < 0.0
