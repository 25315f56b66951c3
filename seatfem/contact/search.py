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
        # a segment that has the slave node as an end is no partner of it
        own = (self.edges[np.minimum(found, m - 1)] == self.slave_nodes[:, None, None]).any(axis=2)
        found[own] = m
        found = np.sort(found, axis=1)
        keep = np.any(found < m, axis=0)
        return found[:, keep] if np.any(keep) else found[:, :1]


def closest_segment(x: np.ndarray, edges: np.ndarray, slave_nodes: np.ndarray,
                    candidates: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Nearest of the candidate segments of each slave node (closest-point projection).

    Each candidate is projected on, ``ξ = (x_s − x_1)·t/L²``, the foot clamped to the segment,
    and the candidate with the nearest foot wins.

    Parameters
    ----------
    x : (n_points, 2) positions; edges : (m, 2); slave_nodes : (k,);
    candidates : (k, c) segment indices, ``m`` for none (:meth:`SegmentSearch.candidates`).

    Returns
    -------
    segment : (k,) nearest segment (0 where there is none); xi : (k,) its *unclamped* ξ (outside [0, 1] where the
    nearest point is a vertex); distance : (k,) m (``inf`` where no candidate); normal_gap :
    (k,) ``(x_s − x_1)·n`` on that segment's line (the gap where 0 ≤ ξ ≤ 1).
    """
    a = x[edges[:, 0]]
    t = x[edges[:, 1]] - a
    inv_L2 = 1.0 / (t[:, 0] ** 2 + t[:, 1] ** 2)
    # one padding segment for the "none" entries, far away
    a = np.vstack([a, [np.inf, np.inf]])
    t = np.vstack([t, [0.0, 0.0]])
    inv_L2 = np.append(inv_L2, 0.0)
    xs = x[slave_nodes]
    with np.errstate(invalid="ignore"):                         # padding: inf − inf, inf · 0
        dx = xs[:, None, 0] - a[candidates, 0]                  # (k, c)
        dy = xs[:, None, 1] - a[candidates, 1]
        tx, ty = t[candidates, 0], t[candidates, 1]
        xi = (dx * tx + dy * ty) * inv_L2[candidates]
        clamped = np.clip(xi, 0.0, 1.0)
        rx, ry = dx - clamped * tx, dy - clamped * ty
        dist2 = rx * rx + ry * ry
    dist2[~np.isfinite(dist2)] = np.inf
    best = np.argmin(dist2, axis=1)
    rows = np.arange(candidates.shape[0])
    distance = np.sqrt(dist2[rows, best])
    segment = np.where(np.isfinite(distance), candidates[rows, best], 0)   # 0: any valid index
    length = np.sqrt(1.0 / np.where(inv_L2[segment] > 0, inv_L2[segment], np.inf))
    with np.errstate(invalid="ignore", divide="ignore"):
        gap = (dx[rows, best] * ty[rows, best] - dy[rows, best] * tx[rows, best]) / length
    return segment, xi[rows, best], distance, gap
