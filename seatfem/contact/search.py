"""Contact search: which master segments can be closest to each slave node.

The search keeps a k-d tree (``scipy.spatial.cKDTree``) of the segment midpoints and, for every
slave node, the list of segments whose midpoint lies within the *capture radius*

    R = ½ L_max + d_search + 3 δ,

where ``L_max`` is the longest segment, ``d_search`` the largest gap at which a pair still
matters and ``δ`` the *reuse distance*. The closest point of a segment lies within ½L of its
midpoint, so every segment closer than ``d_search`` to the node is on the list. The list stays
complete while no slave or master node has moved more than ``δ`` since the search (the node
moves ≤ δ, a midpoint ≤ δ, a half length grows ≤ δ), so it is rebuilt only then: in an
explicit run that is once every many steps, and the answer is the same as searching every call.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


class SegmentSearch:
    """Candidate master segments of slave nodes, re-searched only when something moved far.

    Parameters
    ----------
    edges : (m, 2) int master segments.
    slave_nodes : (k,) int slave node ids.
    search_distance : float
        Largest distance from a slave node to a segment that must be found, m.
    reuse_distance : float
        Largest node displacement since the last search before searching again, m.
    """

    def __init__(self, edges: np.ndarray, slave_nodes: np.ndarray, search_distance: float,
                 reuse_distance: float):
        self.edges = np.asarray(edges, dtype=np.int64)
        self.slave_nodes = np.asarray(slave_nodes, dtype=np.int64)
        self.search_distance = float(search_distance)
        self.reuse_distance = float(reuse_distance)
        self.tracked = np.unique(np.concatenate([self.slave_nodes, self.edges.ravel()]))
        self._x_at_search: np.ndarray | None = None
        self._candidates: np.ndarray | None = None
        self.n_searches = 0

    def candidates(self, x: np.ndarray) -> np.ndarray:
        """Segment indices that may be closest to each slave node, ``(k, c)``.

        Unused entries hold ``m`` (one past the last segment). ``x`` is ``(n_points, 2)``.
        """
        xt = x[self.tracked]
        if self._x_at_search is not None:
            moved = xt - self._x_at_search
            if np.max(np.einsum("ij,ij->i", moved, moved), initial=0.0) <= self.reuse_distance ** 2:
                return self._candidates
        self._candidates = self._search(x)
        self._x_at_search = xt.copy()
        self.n_searches += 1
        return self._candidates

    def _search(self, x: np.ndarray) -> np.ndarray:
        a, b = x[self.edges[:, 0]], x[self.edges[:, 1]]
        midpoints = 0.5 * (a + b)
        half_max = 0.5 * float(np.max(np.linalg.norm(b - a, axis=1)))
        radius = half_max + self.search_distance + 3.0 * self.reuse_distance
        tree = cKDTree(midpoints)
        points = x[self.slave_nodes]
        m = self.edges.shape[0]
        width = min(8, m)
        rows = np.arange(points.shape[0])
        found = np.full((points.shape[0], width), m, dtype=np.int64)
        while rows.size:
            dist, index = tree.query(points[rows], k=width, distance_upper_bound=radius)
            index = np.asarray(index, dtype=np.int64).reshape(rows.size, width)
            dist = np.asarray(dist).reshape(rows.size, width)
            if found.shape[1] < width:
                found = np.pad(found, ((0, 0), (0, width - found.shape[1])), constant_values=m)
            found[rows, :width] = np.where(np.isfinite(dist), index, m)
            # a row whose last neighbour is inside the radius may have more: ask again, wider
            saturated = np.isfinite(dist[:, -1]) & (width < m)
            rows = rows[saturated]
            width = min(2 * width, m)
        keep = np.any(found < m, axis=0)
        return found[:, keep] if np.any(keep) else found[:, :1]


def closest_segment(x: np.ndarray, edges: np.ndarray, slave_nodes: np.ndarray,
                    candidates: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Nearest of the candidate segments of each slave node (closest-point projection).

    Each candidate is projected on, ``ξ = (x_s − x_1)·t/L²``, the foot clamped to the segment,
    and the candidate with the nearest foot wins. A segment that has the slave node as an end
    is skipped.

    Parameters
    ----------
    x : (n_points, 2) positions; edges : (m, 2); slave_nodes : (k,);
    candidates : (k, c) segment indices, ``m`` for none.

    Returns
    -------
    segment : (k,) nearest segment; xi : (k,) its *unclamped* ξ (outside [0, 1] where the
    nearest point is a vertex); distance : (k,) m (``inf`` where no candidate).
    """
    m = edges.shape[0]
    valid = candidates < m
    seg = np.where(valid, candidates, 0)
    a, b = x[edges[seg, 0]], x[edges[seg, 1]]
    t, d = b - a, x[slave_nodes][:, None, :] - a
    xi = np.einsum("kci,kci->kc", d, t) / np.einsum("kci,kci->kc", t, t)
    r = d - np.clip(xi, 0.0, 1.0)[..., None] * t
    dist2 = np.einsum("kci,kci->kc", r, r)
    own = (edges[seg] == slave_nodes[:, None, None]).any(axis=2)
    dist2 = np.where(valid & ~own, dist2, np.inf)
    best = np.argmin(dist2, axis=1)
    rows = np.arange(candidates.shape[0])
    return seg[rows, best], xi[rows, best], np.sqrt(dist2[rows, best])
