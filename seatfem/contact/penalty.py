"""Penalty node-to-segment contact with Coulomb friction and finite sliding.

Slave nodes (the cushion top) are kept out of master segments (the body's skin). Each call:

1. *search* — the candidate segments of every slave node (:class:`SegmentSearch`, a k-d tree
   that is rebuilt only when nodes moved more than the reuse distance);
2. *closest point* — each candidate is projected on, ``ξ`` clamped to [0, 1], and the nearest
   one wins. Inside a segment the gap is ``g = (x_s − x_1)·n``; where the nearest point is a
   vertex (the fan behind a concave corner) the pair becomes point-to-point with the sign of the
   vertex pseudo-normal, so that the force turns continuously round the corner and no
   penetration is missed. Past the end of an open chain there is no contact.
3. *forces* — normal pressure ``p = ε·(−g)`` (ε the penalty in Pa/m), nodal force
   ``F_N = p ℓ h`` (ℓ tributary length of the slave node on the reference surface, h the
   thickness), shared between the master nodes by the shape functions; Coulomb friction by
   the return mapping of :mod:`seatfem.contact.friction`.

Sign convention: :meth:`PenaltyContact.force` returns the force the contact exerts *on* the
nodes, ``(n_points, 2)``; :meth:`PenaltyContact.tangent` returns ``K = ∂f/∂x``.
"""

from __future__ import annotations

import warnings
from dataclasses import fields, replace

import numpy as np
import scipy.sparse as sp

from seatfem.contact.assembly import pair_dofs, scatter_forces, scatter_matrix
from seatfem.contact.friction import pair_forces, pair_tangent, return_mapping
from seatfem.contact.parameters import positive_per_node
from seatfem.contact.kinematics import segment_pair, vertex_pair
from seatfem.contact.search import SegmentSearch, closest_segment
from seatfem.contact.state import OPEN, SLIP, STICK, ContactReport, ContactState
from seatfem.contact.surface import MasterSurface, tributary_lengths
from seatfem.errors import InputError, check_range


class PenetrationWarning(UserWarning):
    """A slave node went deeper into the master than half its element size."""


class PenaltyContact:
    """Frictional penalty contact of slave nodes against a master chain of segments.

    Parameters
    ----------
    slave_nodes : (k,) int
        Slave node ids (unique).
    master_edges : (m, 2) int
        Master segments, master body on the left of a→b (a side set of the mesh).
    reference_points : (n_points, 2) float
        Reference coordinates of all mesh points (tributary lengths are measured on them).
    thickness : float
        Out-of-plane depth h, m.
    penalty : float or (k,) array
        Normal penalty ε, Pa per metre of penetration (pressure = ε × penetration).
    friction : float
        Coulomb coefficient μ ≥ 0.
    tangential_penalty : float or (k,) array, optional
        Stick stiffness, Pa/m of elastic slip; defaults to ``penalty``.
    slave_edges : (s, 2) int, optional
        Slave surface edges for the tributary lengths; without them the slave nodes are ordered
        along their principal direction (right for a flat or gently curved cushion top).
    tributary : float or (k,) array, optional
        Tributary lengths ℓ in m given directly (instead of ``slave_edges``), e.g. for a single
        node; they also serve as the element size of the penetration warning.
    search_distance : float, optional
        Largest gap that is searched, m; default twice the longest slave or master edge.
    reuse_distance : float, optional
        Node motion that triggers a new search, m; default a quarter of the shortest edge.
    warn_penetration : bool
        Warn (:class:`PenetrationWarning`, once per node) when a penetration exceeds half the
        slave element size.
    """

    def __init__(self, slave_nodes, master_edges, reference_points, thickness: float, penalty,
                 friction: float = 0.5, *, tangential_penalty=None, slave_edges=None, tributary=None,
                 search_distance: float | None = None, reuse_distance: float | None = None,
                 warn_penetration: bool = True):
        points = np.asarray(reference_points, dtype=float)
        self.slave_nodes = np.asarray(slave_nodes, dtype=np.int64).ravel()
        if self.slave_nodes.size == 0:
            raise InputError("slave_nodes: the slave node set is empty")
        if np.unique(self.slave_nodes).size != self.slave_nodes.size:
            raise InputError("slave_nodes: a slave node is listed twice")
        if self.slave_nodes.min() < 0 or self.slave_nodes.max() >= points.shape[0]:
            raise InputError(f"slave_nodes: ids must lie in [0, {points.shape[0] - 1}]")
        self.surface = MasterSurface(master_edges, "master_edges")
        self.master_edges = self.surface.edges
        if self.master_edges.max() >= points.shape[0]:
            raise InputError(f"master_edges: node ids must lie in [0, {points.shape[0] - 1}]")
        self.thickness = check_range("thickness", thickness, 0.0, low_open=True)
        self.friction = check_range("friction", friction, 0.0)
        k = self.slave_nodes.size
        self.penalty = positive_per_node("penalty", penalty, k)
        self.tangential_penalty = (self.penalty.copy() if tangential_penalty is None
                                   else positive_per_node("tangential_penalty", tangential_penalty, k))
        if tributary is None:
            self.tributary, self.element_size = tributary_lengths(points, self.slave_nodes,
                                                                  slave_edges)
        else:
            self.tributary = positive_per_node("tributary", tributary, k)
            self.element_size = self.tributary.copy()
        self.k_normal = self.penalty * self.tributary * self.thickness          # N/m
        self.k_tangent = self.tangential_penalty * self.tributary * self.thickness
        self.n_points = points.shape[0]
        self._reference_arc = self.surface.arc_length(points)[:2]
        master_length = np.linalg.norm(points[self.master_edges[:, 1]]
                                       - points[self.master_edges[:, 0]], axis=1)
        longest = max(float(master_length.max()), float(self.element_size.max()))
        shortest = min(float(master_length.min()), float(self.element_size.min()))
        self.search_distance = (2.0 * longest if search_distance is None
                                else check_range("search_distance", search_distance, 0.0,
                                                 low_open=True))
        reuse = (0.25 * shortest if reuse_distance is None
                 else check_range("reuse_distance", reuse_distance, 0.0))
        self.search = SegmentSearch(self.master_edges, self.slave_nodes, self.search_distance, reuse)
        self.warn_penetration = bool(warn_penetration)
        self._warned: set[int] = set()

    # -- public interface ---------------------------------------------------------------------
    def initial_state(self) -> ContactState:
        return ContactState.empty(self.slave_nodes.size, *self._reference_arc)

    def nodal_stiffness(self) -> np.ndarray:
        """Penalty spring of each slave node, ``max(k_N, k_T)`` in N/m, (k,)."""
        return np.maximum(self.k_normal, self.k_tangent)

    def force(self, x: np.ndarray, dt: float, state: ContactState, *, time: float | None = None,
              step: int | None = None) -> tuple[np.ndarray, ContactState]:
        """Contact force on every node, ``(n_points, 2)`` N, and the trial state.

        ``x`` are the current positions ``(n_points, 2)``; ``state`` is not changed.
        ``time`` and ``step`` only label penetration warnings.
        """
        f, _, trial = self._evaluate(x, state, with_tangent=False, time=time, step=step)
        return f, trial

    def tangent(self, x: np.ndarray, dt: float, state: ContactState, *, time: float | None = None,
                step: int | None = None) -> tuple[np.ndarray, sp.csr_matrix, ContactState]:
        """``(f, K, trial_state)`` with the consistent ``K = ∂f/∂x``, CSR ``(2n, 2n)``."""
        return self._evaluate(x, state, with_tangent=True, time=time, step=step)

    def report(self, x: np.ndarray, state: ContactState) -> ContactReport:
        """Per-slave-node pressure, shear, status, gap, slip and the totals of ``state``.

        ``state`` is the one returned by the call at positions ``x`` (``x`` is kept for the
        interface; all numbers are those of that call).
        """
        area = self.tributary * self.thickness
        return ContactReport(self.slave_nodes.copy(), state.normal_force / area,
                             state.tangential_force / area, state.status.copy(), state.gap.copy(),
                             state.slip.copy(), state.normal_force.copy(),
                             state.tangential_force.copy(), float(state.normal_force.sum()),
                             float(state.tangential_force.sum()), state.slave_force.sum(axis=0),
                             float(state.dissipation.sum()))

    # -- the work -------------------------------------------------------------------------------
    def _evaluate(self, x, state, with_tangent, time=None, step=None):
        x = np.asarray(x, dtype=float)
        k = self.slave_nodes.size
        seg, xi_raw, distance = closest_segment(x, self.master_edges, self.slave_nodes,
                                                self.search.candidates(x))
        near = distance <= self.search_distance
        inside = near & (xi_raw >= 0.0) & (xi_raw <= 1.0)
        at_start, at_end = near & (xi_raw < 0.0), near & (xi_raw > 1.0)
        neighbour = np.where(at_start, self.surface.previous[seg], self.surface.next[seg])
        vertex = (at_start | at_end) & (neighbour >= 0)   # open chain ends: no contact

        gap = np.full(k, np.inf)
        F_N, F_T = np.zeros(k), np.zeros(k)
        new_segment, new_xi = np.full(k, -1, dtype=np.int64), np.zeros(k)
        slip, dissipation = state.slip.copy(), state.dissipation.copy()
        status = np.full(k, OPEN, dtype=np.int8)
        slave_force = np.zeros((k, 2))
        dofs_list, f_list, K_list = [], [], []

        # --- inside a segment: normal + friction --------------------------------------------
        i = np.flatnonzero(inside)
        edges = self.master_edges[seg[i]]
        kin = segment_pair(x[self.slave_nodes[i]], x[edges[:, 0]], x[edges[:, 1]], with_tangent)
        gap[i] = kin.gap
        touching = kin.gap < 0.0
        j = i[touching]
        if j.size:
            kin = _select(kin, touching)
            fn = self.k_normal[j] * (-kin.gap)
            stick_xi = self._stick_points(state, j, seg[j], kin.xi)
            result = return_mapping(fn, kin.xi, stick_xi, kin.length, self.k_tangent[j],
                                    self.friction)
            f6 = pair_forces(kin, fn, result, self.k_tangent[j])
            F_N[j], F_T[j] = fn, result.tangential_force
            new_segment[j], new_xi[j] = seg[j], result.stick_xi
            status[j] = np.where(result.slipping, SLIP, STICK)
            slip[j] += result.slip_increment
            dissipation[j] += np.abs(result.tangential_force) * result.slip_increment
            slave_force[j] = f6[:, :2]
            edges = self.master_edges[seg[j]]
            dofs_list.append(pair_dofs(np.column_stack([self.slave_nodes[j], edges])))
            f_list.append(f6)
            if with_tangent:
                K_list.append(pair_tangent(kin, fn, self.k_normal[j], result, self.k_tangent[j],
                                           self.friction))

        # --- at a vertex (behind a concave corner): normal only, point to point -------------
        v = np.flatnonzero(vertex)
        if v.size:
            self._vertex_contact(x, v, seg[v], at_start[v], neighbour[v], state, with_tangent,
                                 gap, F_N, new_segment, new_xi, status, slave_force,
                                 dofs_list, f_list, K_list)

        if self.warn_penetration:
            self._check_penetration(gap, time, step)
        length, arc, _ = self.surface.arc_length(x)
        trial = ContactState(new_segment, new_xi, slip, dissipation, status, gap, F_N, F_T,
                             slave_force, length, arc)
        dofs = np.concatenate(dofs_list) if dofs_list else np.zeros((0, 6), dtype=np.int64)
        forces = np.concatenate(f_list) if f_list else np.zeros((0, 6))
        f = scatter_forces(self.n_points, dofs, forces)
        if not with_tangent:
            return f, None, trial
        blocks = np.concatenate(K_list) if K_list else np.zeros((0, 6, 6))
        return f, scatter_matrix(self.n_points, dofs, blocks), trial

    def _vertex_contact(self, x, v, seg, at_start, neighbour, state, with_tangent, gap, F_N,
                        new_segment, new_xi, status, slave_force, dofs_list, f_list, K_list):
        """Point-to-point pairs at vertices; frictionless, the stick point is carried along."""
        edges = self.master_edges[seg]
        slot = np.where(at_start, 1, 2)
        xv = x[np.where(at_start, edges[:, 0], edges[:, 1])]
        xs = x[self.slave_nodes[v]]
        n_here = _unit_normals(x, edges)
        n_there = _unit_normals(x, self.master_edges[neighbour])
        sign = np.where(np.einsum("pi,pi->p", xs - xv, n_here + n_there) < 0.0, -1.0, 1.0)
        g, normal, d_gap, h_gap = vertex_pair(xs, xv, sign, slot, with_tangent)
        gap[v] = g
        touching = g < 0.0
        if not np.any(touching):
            return
        w = v[touching]
        fn = self.k_normal[w] * (-g[touching])
        F_N[w] = fn
        new_segment[w], new_xi[w] = state.segment[w], state.stick_xi[w]
        status[w] = SLIP
        f6 = fn[:, None] * d_gap[touching]
        slave_force[w] = f6[:, :2]
        dofs_list.append(pair_dofs(np.column_stack([self.slave_nodes[w], edges[touching]])))
        f_list.append(f6)
        if with_tangent:
            dg = d_gap[touching]
            K_list.append(-self.k_normal[w][:, None, None] * dg[:, :, None] * dg[:, None, :]
                          + fn[:, None, None] * h_gap[touching])

    def _stick_points(self, state, j, seg, xi) -> np.ndarray:
        """Stick point ξ₀ of pairs ``j`` expressed on their current segments ``seg`` (p,).

        A new contact sticks where it touches (ξ₀ = ξ). A stick point left on another segment of
        the same chain is carried over by arc length, measured in the configuration of the call
        that made ``state`` (so ξ₀ is a constant of this call), the short way round a closed
        loop; on another chain the contact starts afresh.
        """
        old = state.segment[j]
        stick = np.where(old < 0, xi, state.stick_xi[j])
        moved = (old >= 0) & (old != seg)
        if not np.any(moved):
            return stick
        surface, lengths, arc = self.surface, state.master_length, state.master_arc
        m_idx, o, new = np.flatnonzero(moved), old[moved], seg[moved]
        delta = arc[o] + state.stick_xi[j][m_idx] * lengths[o] - arc[new]
        chain = surface.chain[new]
        perimeter = np.bincount(surface.chain, lengths, surface.n_chains)[chain]
        wrapped = (delta + 0.5 * perimeter) % perimeter - 0.5 * perimeter
        delta = np.where(surface.closed[chain], wrapped, delta)
        carried = delta / lengths[new]
        stick[m_idx] = np.where(surface.chain[o] == chain, carried, xi[m_idx])
        return stick

    def _check_penetration(self, gap, time, step) -> None:
        deep = np.flatnonzero(-gap > 0.5 * self.element_size)
        for index in deep:
            node = int(self.slave_nodes[index])
            if node in self._warned:
                continue
            self._warned.add(node)
            where = "".join([f" at t = {time:.6g} s" if time is not None else "",
                             f", step {step}" if step is not None else ""])
            warnings.warn(f"slave node {node} penetrates the master by {-gap[index]:.3g} m, more "
                          f"than half its element size ({self.element_size[index]:.3g} m){where}",
                          PenetrationWarning, stacklevel=3)


def _unit_normals(x: np.ndarray, edges: np.ndarray) -> np.ndarray:
    """Outward unit normals ``(t_y, −t_x)/|t|`` of segments, (p, 2)."""
    t = x[edges[:, 1]] - x[edges[:, 0]]
    return np.stack([t[:, 1], -t[:, 0]], axis=1) / np.hypot(t[:, 0], t[:, 1])[:, None]


def _select(kin, mask):
    """The pairs of ``kin`` where ``mask`` is True."""
    return replace(kin, **{f.name: (getattr(kin, f.name)[mask] if getattr(kin, f.name) is not None
                                    else None) for f in fields(kin)})
