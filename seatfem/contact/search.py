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
Between searches every call projects each slave node on all its candidates at once
(:class:`CandidateTable`, laid out once per search), and keeps the nearest.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from scipy.spatial import cKDTree


class NearestSegments(NamedTuple):
    """The nearest master segment of each of k slave nodes (:meth:`SegmentSearch.closest`)."""

    segment: np.ndarray     # (k,) segment index (0 where there is none)
    xi: np.ndarray          # (k,) unclamped master coordinate of the foot on its line
    distance: np.ndarray    # (k,) m to the segment (inf where no candidate)
    gap: np.ndarray         # (k,) (x_s − x_1)·n on the segment's line
    tangent: np.ndarray     # (2, k) t = x_2 − x_1
    length: np.ndarray      # (k,) |t|
    dofs: np.ndarray        # (k, 6) dofs 2·node + component of (x_s, x_1, x_2)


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
        self._tracked_dofs = 2 * self.tracked[None, :] + np.arange(2)[:, None]   # (2, n_tracked)
        self._x_at_search: np.ndarray | None = None
        self._candidates: np.ndarray | None = None
        self._table: CandidateTable | None = None
        self.n_searches = 0

    def candidates(self, x: np.ndarray) -> np.ndarray:
        """Segment indices that may be closest to each slave node, ``(k, c)``.

        Unused entries hold ``m`` (one past the last segment). ``x`` is ``(n_points, 2)``.
        """
        xt = np.ascontiguousarray(x).reshape(-1).take(self._tracked_dofs)   # (2, n_tracked)
        if self._x_at_search is not None:
            mx, my = xt[0] - self._x_at_search[0], xt[1] - self._x_at_search[1]
            moved = mx * mx
            moved += my * my
            if moved.max() <= self.reuse_distance ** 2:          # (a NaN searches again)
                return self._candidates
        self._candidates = self._search(x)
        self._x_at_search = xt
        self.n_searches += 1
        return self._candidates

    def closest(self, x: np.ndarray) -> NearestSegments:
        """:func:`closest_segment` over the current candidates, with the nearest segments'
        vectors and the pair dofs (:class:`NearestSegments`). The gather layout is kept until
        the next search."""
        candidates = self.candidates(x)
        if self._table is None or self._table.candidates is not candidates:
            self._table = CandidateTable(self.edges, self.slave_nodes, candidates)
        *nearest, entry = self._table.nearest(x)
        return NearestSegments(*nearest, self._table.pair_dofs[entry])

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
    and the candidate with the nearest foot wins. (A search that is reused keeps its
    :class:`CandidateTable`: :meth:`SegmentSearch.closest`.)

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
    return CandidateTable(edges, slave_nodes, candidates).nearest(x)[:4]


class CandidateTable:
    """The candidate segments of each slave node, laid out so that one call gathers once.

    Built once per search (it depends on the candidates only): the positions in ``x.ravel()``
    of the slave node and of both ends of every candidate, ``(8, c, k)`` — rows
    ``(x_s, y_s, x_2, y_2, x_1, y_1, x_1, y_1)``, candidate slot, slave node — so that each
    step of :meth:`nearest` is one numpy call on whole contiguous blocks (at ~100 slave nodes
    the cost of a call is its count of numpy calls, not its arithmetic). An empty slot (``m``
    in ``candidates``) points at segment 0 and is pushed to an infinite distance, so it never
    wins.

    Parameters
    ----------
    edges : (m, 2) int; slave_nodes : (k,) int; candidates : (k, c) int, ``m`` for none.
    """

    def __init__(self, edges: np.ndarray, slave_nodes: np.ndarray, candidates: np.ndarray):
        m = edges.shape[0]
        self.candidates = candidates
        slots = candidates.T                                              # (c, k)
        valid = slots < m
        ends = edges[np.where(valid, slots, 0)]                           # (c, k, 2)
        slave = np.broadcast_to(np.asarray(slave_nodes, dtype=np.int64), slots.shape)
        nodes = np.stack([slave, slave, ends[..., 1], ends[..., 1], ends[..., 0], ends[..., 0],
                          ends[..., 0], ends[..., 0]])
        # rows (x_s, y_s, x_2, y_2, x_1, y_1, x_1, y_1): one subtraction gives d and t
        self._dofs = 2 * nodes + np.array([0, 1, 0, 1, 0, 1, 0, 1])[:, None, None]  # (8, c, k)
        # the dofs of each entry in pair order (x_s, x_1, x_2), (c·k, 6)
        self.pair_dofs = self._dofs[[0, 1, 4, 5, 2, 3]].reshape(6, -1).T.copy()
        self._empty = np.where(valid, 0.0, np.inf)                        # (c, k)
        self._column = np.arange(slots.shape[1])
        self._flat_slots = slots.ravel()

    def nearest(self, x: np.ndarray) -> tuple[np.ndarray, ...]:
        """``(segment, xi, distance, normal_gap)`` of :func:`closest_segment`, each ``(k,)``,
        the winning segments' ``t = x_2 − x_1`` ``(2, k)`` and lengths ``(k,)``, and the winning
        ``entry`` (k,), an index into the flattened ``(c, k)`` table (e.g. of
        :attr:`pair_dofs`)."""
        at = np.ascontiguousarray(x).reshape(-1).take(self._dofs)           # (8, c, k)
        d_and_t = at[:4] - at[4:]
        d, t = d_and_t[:2], d_and_t[2:]                       # x_s − x_1, x_2 − x_1: (2, c, k)
        with np.errstate(invalid="ignore", divide="ignore"):
            tt, dt = t * t, d * t
            inv_L2 = 1.0 / (tt[0] + tt[1])                                # (c, k)
            xi = (dt[0] + dt[1]) * inv_L2
            r = d - xi.clip(0.0, 1.0) * t                                 # x_s − foot (2, c, k)
            r *= r
            dist2 = np.fmin(r[0] + r[1] + self._empty, np.inf)            # NaN → inf
            best = dist2.argmin(axis=0) * self._column.size + self._column   # into (c·k,)
            (dx, dy, tx, ty) = won = d_and_t.reshape(4, -1)[:, best]      # the winners' d, t
            length = np.sqrt(1.0 / inv_L2.ravel()[best])
            gap = (dx * ty - dy * tx) / length                            # (x_s − x_1)·n
            distance = np.sqrt(dist2.ravel()[best])
            segment = np.where(np.isfinite(distance), self._flat_slots[best], 0)
        return segment, xi.ravel()[best], distance, gap, won[2:], length, best
