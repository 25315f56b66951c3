"""Contact surfaces: the master chain of segments and the tributary lengths of slave nodes.

A *master surface* is a set of 2-node edges ``(a, b)`` oriented so that the master body lies on
the LEFT of a→b; the outward normal of an edge is ``n = (t_y, −t_x)/|t|`` with ``t = x_b − x_a``.
The edges must form *chains*: every node starts at most one edge and ends at most one edge, so
that the edges line up head to tail into open polylines or closed loops. A chain gives every
point of the surface a curvilinear coordinate (arc length ``s``) along which friction measures
slip, and tells each vertex which two segments meet there.

>>> import numpy as np
>>> surface = MasterSurface(np.array([[0, 1], [1, 2], [2, 3]]))
>>> surface.n_chains, surface.closed.tolist(), surface.previous.tolist(), surface.next.tolist()
(1, [False], [-1, 0, 1], [1, 2, -1])
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError


class MasterSurface:
    """Topology of a master surface made of oriented 2-node segments.

    Parameters
    ----------
    edges : (m, 2) int array
        Node ids ``(a, b)`` of each segment, master body on the left of a→b.
    name : str
        Name used in error messages (e.g. the side set's name).
    closed : bool, optional
        If True every chain must be a closed loop (a rigid outline, say); if False (default)
        open and closed chains are both accepted.

    Attributes
    ----------
    edges : (m, 2) int64
    previous, next : (m,) int64
        Index of the segment before / after each segment along its chain (−1 at an open end).
    chain : (m,) int64
        Chain number of each segment.
    position : (m,) int64
        Position of each segment along its chain (0 for the first one).
    order : (m,) int64
        Segments sorted chain by chain, each chain in its order; ``order[start[c]:start[c+1]]``.
    closed : (n_chains,) bool
        Whether each chain is a closed loop.
    one_open_chain : bool
        Whether the surface is a single open chain (a body's side set, say).
    """

    def __init__(self, edges, name: str = "master surface", *, closed: bool = False):
        edges = np.asarray(edges, dtype=np.int64)
        if edges.ndim != 2 or edges.shape[1] != 2:
            raise InputError(f"{name}: edges must have shape (m, 2), got {edges.shape}")
        if edges.shape[0] == 0:
            raise InputError(f"{name}: the master surface is empty (no edges)")
        if np.any(edges[:, 0] == edges[:, 1]):
            raise InputError(f"{name}: an edge joins a node to itself")
        self.name, self.edges = name, edges
        m = edges.shape[0]
        self.previous, self.next = _neighbours(edges, name)
        self.chain, self.position, self.order, self.start, self.closed = _chains(self.previous,
                                                                               self.next)
        if closed and not np.all(self.closed):
            first_open = int(np.flatnonzero(~self.closed)[0])
            raise InputError(f"{name}: chain {first_open} is open but a closed chain is needed")
        self.n_segments = m
        # for arc_length: the dofs of each segment's ends (a then b, component, segment), where
        # each chain starts among the ordered segments, and each segment's place in that order
        self._end_dofs = 2 * edges.T[:, None, :] + np.arange(2)[None, :, None]   # (2, 2, m)
        self._chain_head = self.start[:-1][self.chain[self.order]]
        self._rank = np.empty(m, dtype=np.int64)
        self._rank[self.order] = np.arange(m)
        self._one_ordered_chain = self.n_chains == 1 and bool(np.all(self.order == np.arange(m)))
        self.one_open_chain = self.n_chains == 1 and not bool(self.closed[0])

    @property
    def n_chains(self) -> int:
        return int(self.closed.size)

    @property
    def nodes(self) -> np.ndarray:
        """Sorted unique node ids of the surface, (k,)."""
        return np.unique(self.edges)

    def arc_length(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Current segment lengths and the arc length at each segment's start.

        Parameters
        ----------
        x : (n_points, 2) current positions.

        Returns
        -------
        length : (m,) segment lengths ``|x_b − x_a|``.
        s_start : (m,) arc length from the chain's first node to each segment's first node.
        """
        ends = np.ascontiguousarray(x).reshape(-1).take(self._end_dofs)   # (2 ends, 2, m)
        t = ends[1] - ends[0]
        length = np.hypot(t[0], t[1])
        cumulative = np.empty(self.n_segments + 1)
        cumulative[0] = 0.0
        if self._one_ordered_chain:           # a side set in chain order: s = Σ of the lengths
            np.add.accumulate(length, out=cumulative[1:])   # (np.cumsum's wrapper costs more)
            s_start = cumulative[:-1]
        else:
            np.add.accumulate(length[self.order], out=cumulative[1:])
            s_start = (cumulative[:-1] - cumulative[self._chain_head])[self._rank]
        return length, s_start


def _neighbours(edges: np.ndarray, name: str) -> tuple[np.ndarray, np.ndarray]:
    """Previous and next segment of each segment, (m,) each, −1 where there is none."""
    m = edges.shape[0]
    n_nodes = int(edges.max()) + 1
    starts = np.bincount(edges[:, 0], minlength=n_nodes)
    ends = np.bincount(edges[:, 1], minlength=n_nodes)
    if starts.max() > 1 or ends.max() > 1:
        node = int(np.flatnonzero((starts > 1) | (ends > 1))[0])
        raise InputError(f"{name}: node {node} starts or ends more than one edge; the edges "
                         "must form chains oriented head to tail (body on the left)")
    edge_starting_at = np.full(n_nodes, -1, dtype=np.int64)
    edge_starting_at[edges[:, 0]] = np.arange(m)
    edge_ending_at = np.full(n_nodes, -1, dtype=np.int64)
    edge_ending_at[edges[:, 1]] = np.arange(m)
    return edge_ending_at[edges[:, 0]], edge_starting_at[edges[:, 1]]


def _chains(previous: np.ndarray, nxt: np.ndarray):
    """Split segments into chains by walking ``next`` from every open head, then round loops.

    Runs once, at construction (a plain walk, O(m)). Returns chain id (m,), position in chain
    (m,), ordering (m,), chain starts (n_chains + 1,) and closed flags (n_chains,).
    """
    m = previous.size
    chain = np.full(m, -1, dtype=np.int64)
    position = np.zeros(m, dtype=np.int64)
    closed: list[bool] = []
    heads = list(np.flatnonzero(previous < 0))
    for first in heads + list(range(m)):
        if chain[first] >= 0:
            continue
        label, segment, step = len(closed), first, 0
        while segment >= 0 and chain[segment] < 0:
            chain[segment], position[segment] = label, step
            segment, step = nxt[segment], step + 1
        closed.append(bool(segment == first))
    order = np.lexsort((position, chain))
    start = np.searchsorted(chain[order], np.arange(len(closed) + 1))
    return chain, position, order, start, np.array(closed, dtype=bool)


def tributary_lengths(points: np.ndarray, slave_nodes: np.ndarray,
                      slave_edges: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Tributary length and local element size of each slave node in the reference configuration.

    ``ℓ_i = ½ Σ |edge|`` over the slave edges that meet at node i. Without ``slave_edges`` the
    slave nodes are taken to lie along one open curve that is a graph over its principal
    direction (a cushion top, say): they are sorted along that direction and joined in order.

    Parameters
    ----------
    points : (n_points, 2) reference coordinates.
    slave_nodes : (k,) node ids.
    slave_edges : (s, 2) node ids of slave edges, optional.

    Returns
    -------
    tributary : (k,) m.
    size : (k,) m, longest slave edge at each node (the length a penetration is compared with).
    """
    slave_nodes = np.asarray(slave_nodes, dtype=np.int64)
    if slave_edges is None:
        xy = points[slave_nodes]
        centred = xy - xy.mean(axis=0)
        direction = np.linalg.svd(centred, full_matrices=False)[2][0] if len(xy) > 1 else [1, 0]
        ordered = slave_nodes[np.argsort(centred @ direction, kind="stable")]
        slave_edges = np.stack([ordered[:-1], ordered[1:]], axis=1)
    slave_edges = np.asarray(slave_edges, dtype=np.int64).reshape(-1, 2)
    local = np.full(int(max(points.shape[0], 1)), -1, dtype=np.int64)
    local[slave_nodes] = np.arange(slave_nodes.size)
    a, b = local[slave_edges[:, 0]], local[slave_edges[:, 1]]
    if np.any(a < 0) or np.any(b < 0):
        raise InputError("slave_edges: every slave edge must join two of the slave nodes")
    length = np.linalg.norm(points[slave_edges[:, 1]] - points[slave_edges[:, 0]], axis=1)
    k = slave_nodes.size
    tributary = 0.5 * (np.bincount(a, length, k) + np.bincount(b, length, k))
    size = np.zeros(k)
    np.maximum.at(size, a, length)
    np.maximum.at(size, b, length)
    if np.any(tributary <= 0.0):
        node = int(slave_nodes[np.flatnonzero(tributary <= 0.0)[0]])
        raise InputError(f"slave_edges: slave node {node} lies on no slave edge (tributary length 0)")
    return tributary, size
