"""Penalty node-to-segment contact with Coulomb friction and finite sliding.

Slave nodes (the cushion top) are kept out of master segments (the body's skin). Each call:

1. *search* — the candidate segments of every slave node (:class:`SegmentSearch`, a k-d tree
   that is rebuilt only when nodes moved more than the reuse distance);
2. *closest point* — each candidate is projected on, ``ξ`` clamped to [0, 1], and the nearest
   one wins. Inside a segment the gap is ``g = (x_s − x_1)·n``; where the nearest point is a
   vertex (the fan behind a concave corner) the pair becomes point-to-point with the sign of the
   vertex pseudo-normal, so that the force turns continuously round the corner and no
   penetration is missed. Past the end of an open chain (beyond a small extension) there is
   no contact.
3. *forces* — normal pressure ``p = ε·(−g)`` (ε the penalty in Pa/m), nodal force
   ``F_N = p ℓ h`` (ℓ tributary length of the slave node on the reference surface, h the
   thickness), shared between the master nodes by the shape functions; Coulomb friction by
   the return mapping of :mod:`seatfem.contact.friction`; an optional normal damping
   ``−c ġ`` (never pulling). At a convex corner the nearest segment switches at the bisector:
   the force keeps its size and turns by the corner angle (segments are not smoothed).

A contact present at t = 0 sticks where it is: :meth:`PenaltyContact.initial_state` records
every slave node's foot point in the reference configuration.

Sign convention: :meth:`PenaltyContact.force` returns the force the contact exerts *on* the
nodes, ``(n_points, 2)``; :meth:`PenaltyContact.tangent` returns ``K = ∂f/∂x``.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import scipy.sparse as sp

from seatfem.contact.assembly import PairCollector, scatter_forces, scatter_matrix
from seatfem.contact.friction import pair_forces, pair_tangent, return_mapping, reversed_slip
from seatfem.contact.kinematics import segment_pair, unit_normals, vertex_pair
from seatfem.contact.normal import normal_force
from seatfem.contact.parameters import positive_per_node
from seatfem.contact.penetration import PenetrationWarning, warn_deep_penetration  # noqa: F401
from seatfem.contact.search import SegmentSearch
from seatfem.contact.state import SLIP, STICK, ContactReport, ContactState
from seatfem.contact.stick_transport import carried_stick_points
from seatfem.contact.surface import MasterSurface, tributary_lengths
from seatfem.errors import InputError, check_range

_STICK, _SLIP = int(STICK), int(SLIP)     # plain ints: an enum member costs a lookup per use
_TURN = np.array([[1.0], [-1.0]])         # (t̂_y, t̂_x) → n = (t̂_y, −t̂_x)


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
        Largest distance from the master that is searched, m; default the longest slave or
        master edge (a penetration beyond half an element already warns).
    reuse_distance : float, optional
        Node motion that triggers a new search, m; default a quarter of the shortest edge.
    end_extension : float
        At an open end of the master chain the end segment is extended by this fraction of
        its length (default 0.01), so that a slave node exactly at a corner of the master (a
        punch edge) does not drop in and out of contact under round-off rotations.
    damping : float or (k,) array, optional
        Normal contact damping c, Pa per (m/s) of gap closing rate (default 0). It damps the
        bounce of a node on its penalty spring in explicit runs; see
        :func:`seatfem.contact.stiffness.critical_damping`. It never pulls the surfaces together.
    warn_penetration : bool
        Warn (:class:`PenetrationWarning`, once per node along a history: the state keeps the
        nodes reported) when a penetration exceeds half the slave element size.
    slip_tangent : {"reversed", "consistent", "secant"}
        The friction part of :meth:`tangent` for slipping pairs (the forces, hence the
        converged solution, are the same): the consistent derivative; the secant stiffness of
        the Coulomb clamp for every slipping pair; or (default) the secant only for pairs that
        slip against their tangential force at the start of the increment
        (:func:`~seatfem.contact.friction.reversed_slip`), which stops Newton's slip+ ↔ slip−
        cycles and keeps quadratic convergence elsewhere.
    """

    def __init__(self, slave_nodes, master_edges, reference_points, thickness: float, penalty,
                 friction: float = 0.5, *, tangential_penalty=None, slave_edges=None, tributary=None,
                 search_distance: float | None = None, reuse_distance: float | None = None,
                 end_extension: float = 0.01, damping=0.0, warn_penetration: bool = True,
                 slip_tangent: str = "reversed"):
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
        damping = np.broadcast_to(np.asarray(damping, dtype=float), (k,))
        if np.any(~np.isfinite(damping)) or np.any(damping < 0.0):
            raise InputError(f"damping = {float(damping.min())!r} is not allowed: must be >= 0")
        self.c_normal = damping * self.tributary * self.thickness                # N s/m
        self.n_points = points.shape[0]
        self._reference_arc = self.surface.arc_length(points)
        self._reference_points = points.copy()
        master_length = np.linalg.norm(points[self.master_edges[:, 1]]
                                       - points[self.master_edges[:, 0]], axis=1)
        longest = max(float(master_length.max()), float(self.element_size.max()))
        shortest = min(float(master_length.min()), float(self.element_size.min()))
        self.search_distance = (longest if search_distance is None
                                else check_range("search_distance", search_distance, 0.0,
                                                 low_open=True))
        reuse = (0.25 * shortest if reuse_distance is None
                 else check_range("reuse_distance", reuse_distance, 0.0))
        self.search = SegmentSearch(self.master_edges, self.slave_nodes, self.search_distance, reuse)
        self.end_extension = check_range("end_extension", end_extension, 0.0, 0.5)
        # ξ range of a foot inside each segment: an open chain end reaches a little further
        self._xi_low = np.where(self.surface.previous < 0, -self.end_extension, 0.0)
        self._xi_high = np.where(self.surface.next < 0, 1.0 + self.end_extension, 1.0)
        self._damped = bool(np.any(self.c_normal > 0.0))
        self._deep_gap = -0.5 * self.element_size        # a gap below this warns
        self.warn_penetration = bool(warn_penetration)
        if slip_tangent not in ("consistent", "secant", "reversed"):
            raise InputError(f"slip_tangent = {slip_tangent!r} is not allowed: must be "
                             "'consistent', 'secant' or 'reversed'")
        self.slip_tangent = slip_tangent

    # -- public interface ---------------------------------------------------------------------
    def initial_state(self) -> ContactState:
        """State at t = 0: nothing accumulated; every slave node near the master has its foot
        point in the reference configuration, so a contact present at the start sticks there."""
        empty = ContactState.empty(self.slave_nodes.size, *self._reference_arc)
        _, trial = self.force(self._reference_points, 0.0, empty)
        return replace(empty, segment=trial.segment, stick_xi=trial.stick_xi, gap=trial.gap)

    def nodal_stiffness(self) -> np.ndarray:
        """Penalty spring of each slave node, ``max(k_N, k_T)`` in N/m, (k,)."""
        return np.maximum(self.k_normal, self.k_tangent)

    def force(self, x: np.ndarray, dt: float, state: ContactState, *, time: float | None = None,
              step: int | None = None) -> tuple[np.ndarray, ContactState]:
        """Contact force on every node, ``(n_points, 2)`` N, and the trial state.

        ``x`` are the current positions ``(n_points, 2)``; ``state`` is not changed.
        ``time`` and ``step`` only label penetration warnings; without them the labels come from
        the state's own clock (``state.time + dt``, ``state.increment + 1``).
        """
        f, _, trial = self._evaluate(x, dt, state, with_tangent=False, time=time, step=step)
        return f, trial

    def tangent(self, x: np.ndarray, dt: float, state: ContactState, *, time: float | None = None,
                step: int | None = None) -> tuple[np.ndarray, sp.csr_matrix, ContactState]:
        """``(f, K, trial_state)`` with the consistent ``K = ∂f/∂x``, CSR ``(2n, 2n)``."""
        return self._evaluate(x, dt, state, with_tangent=True, time=time, step=step)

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
                             float(state.dissipation.sum()),
                             float(np.sum(state.normal_force ** 2 / (2.0 * self.k_normal)
                                          + state.tangential_force ** 2 / (2.0 * self.k_tangent))),
                             float(state.damping_work.sum()))

    # -- the work -------------------------------------------------------------------------------
    def _evaluate(self, x, dt, state, with_tangent, time=None, step=None):
        x = np.ascontiguousarray(x, dtype=float)
        nearest = self.search.closest(x)
        seg, xi_raw = nearest.segment, nearest.xi
        near = nearest.distance <= self.search_distance
        low, high = self._xi_low[seg], self._xi_high[seg]
        inside = near & (xi_raw >= low) & (xi_raw <= high)
        # an open node remembers its foot point: if it touches in the next call, that is where
        # it entered, and its stick point starts there (friction acts in the first contact step)
        out = PairCollector(self.slave_nodes.size, state, inside=inside, gap=nearest.gap,
                            segment=seg, xi=xi_raw)
        self._segment_pairs(x, dt, state, (inside & (nearest.gap < 0.0)).nonzero()[0], nearest,
                            out, with_tangent)
        beyond = near & ~inside                          # the nearest point is a segment end
        if np.count_nonzero(beyond):
            at_start = beyond & (xi_raw < low)
            neighbour = np.where(at_start, self.surface.previous[seg], self.surface.next[seg])
            v = (beyond & (neighbour >= 0)).nonzero()[0]   # open chain ends: no contact
            if v.size:
                self._vertex_pairs(x, dt, state, v, seg[v], at_start[v], neighbour[v], out,
                                   with_tangent)
        t_new, n_new = state.time + dt, state.increment + 1
        warned = state.warned
        if self.warn_penetration and np.count_nonzero(out.gap < self._deep_gap):
            warned = warn_deep_penetration(out.gap, self.element_size, self.slave_nodes, warned,
                                           t_new if time is None else time,
                                           n_new if step is None else step)
        length, arc = self.surface.arc_length(x)
        trial = ContactState(out.segment, out.stick_xi, out.slip, out.dissipation, out.status,
                             out.gap, out.normal, out.tangential, out.slave_force, length, arc,
                             out.damping_work, t_new, n_new, warned)
        f = scatter_forces(self.n_points, *out.stacked_forces())
        if not with_tangent:
            return f, None, trial
        return f, scatter_matrix(self.n_points, out.stacked_dofs(), out.stacked_blocks()), trial

    def _normal_force(self, j, gap, dt, state):
        """:func:`~seatfem.contact.normal.normal_force` of touching pairs ``j`` (previous gaps
        from ``state``): ``(F_N, ∂F_N/∂(−g), damping force)``, each ``(p,)``."""
        if not self._damped:
            return normal_force(self.k_normal[j], gap, dt)
        return normal_force(self.k_normal[j], gap, dt, self.c_normal[j], state.gap[j])

    def _segment_pairs(self, x, dt, state, j, nearest, out, with_tangent):
        """Pairs ``j`` that touch inside a segment: normal force and friction.

        ``nearest`` is the search's :class:`~seatfem.contact.search.NearestSegments`: its gap,
        ξ and segment vector are the pairs' own (the tangent adds the derivatives of
        :func:`~seatfem.contact.kinematics.segment_pair`).
        """
        if not j.size:
            return
        dofs, seg, gap, xi = nearest.dofs[j], nearest.segment[j], nearest.gap[j], nearest.xi[j]
        length = nearest.length[j]
        unit = np.divide(nearest.tangent[:, j], length)              # t̂ (2, p)
        normal = np.multiply(unit[::-1], _TURN)                      # n = (t̂_y, −t̂_x)
        fn, k_eff, damping_force = self._normal_force(j, gap, dt, state)
        stick_xi = carried_stick_points(self.surface, state, j, seg, xi)
        k_tangent = self.k_tangent[j]
        result = return_mapping(fn, xi, stick_xi, length, k_tangent, self.friction,
                                fresh=state.segment[j] < 0)
        f6 = pair_forces(normal, unit, gap, xi, length, fn, result.tangential_force, k_tangent)
        out.normal[j], out.tangential[j] = fn, result.tangential_force
        out.segment[j], out.stick_xi[j] = seg, result.stick_xi
        out.status[j] = _STICK
        if np.count_nonzero(result.slipping):            # in stick both increments are 0
            out.status[j[result.slipping]] = _SLIP
            out.slip[j] += result.slip_increment
            out.dissipation[j] += np.abs(result.tangential_force) * result.slip_increment
        if self._damped:                                 # without damping its work stays 0
            closing = np.where(np.isfinite(state.gap[j]), state.gap[j] - gap, 0.0)
            out.damping_work[j] += damping_force * closing
        blocks = None
        if with_tangent:
            at = x.reshape(-1).take(dofs.T)      # (6, p): the pairs' coordinates, component-major
            kin = segment_pair(at[0:2].T, at[2:4].T, at[4:6].T)
            blocks = pair_tangent(kin, fn, k_eff, result, k_tangent, self.friction,
                                  self._secant_pairs(state, j, result))
        out.add(j, None, f6, blocks, dofs=dofs)

    def _vertex_pairs(self, x, dt, state, v, seg, at_start, neighbour, out, with_tangent):
        """Point-to-point pairs at vertices; frictionless, the stick point is carried along."""
        edges = self.master_edges[seg]
        slot = np.where(at_start, 1, 2)
        xv = x[np.where(at_start, edges[:, 0], edges[:, 1])]
        xs = x[self.slave_nodes[v]]
        pseudo_normal = unit_normals(x, edges) + unit_normals(x, self.master_edges[neighbour])
        sign = np.where(np.einsum("pi,pi->p", xs - xv, pseudo_normal) < 0.0, -1.0, 1.0)
        g, _, d_gap, h_gap = vertex_pair(xs, xv, sign, slot, with_tangent)
        out.gap[v] = g
        touching = g < 0.0
        w = v[touching]
        if not w.size:
            return
        fn, k_eff, _ = self._normal_force(w, g[touching], dt, state)
        out.normal[w] = fn
        out.segment[w], out.stick_xi[w] = state.segment[w], state.stick_xi[w]
        out.status[w] = _SLIP
        dg = d_gap[touching]
        blocks = (-k_eff[:, None, None] * dg[:, :, None] * dg[:, None, :]
                  + fn[:, None, None] * h_gap[touching]) if with_tangent else None
        out.add(w, np.column_stack([self.slave_nodes[w], edges[touching]]), fn[:, None] * dg,
                blocks)

    def _secant_pairs(self, state, j, result):
        """Slipping pairs ``j`` whose slip tangent is the secant one (see ``slip_tangent``)."""
        if self.slip_tangent == "consistent":
            return False
        if self.slip_tangent == "secant":
            return True
        return reversed_slip(state.tangential_force[j], result.tangential_force)
