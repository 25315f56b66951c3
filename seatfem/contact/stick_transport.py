"""Carrying a friction stick point from one master segment to another by arc length.

A pair in contact remembers its stick point as ``(segment, ξ₀)``: the master coordinate on the
segment it touched in the previous increment. When the slave node's closest segment changes,
the stick point must be re-expressed on the new segment, or the elastic tangential gap
``(ξ − ξ₀) L`` would jump. Along one chain of the master surface the point keeps its arc length

    s₀ = s_old + ξ₀ L_old,        ξ₀_new = (s₀ − s_new) / L_new,

with the arc lengths ``s`` and lengths ``L`` of the configuration that made the state (so that
ξ₀ is a constant within an increment). On a closed loop the short way round is taken; a contact
that moved to another chain starts afresh where it touches.
"""

from __future__ import annotations

import numpy as np

from seatfem.contact.state import ContactState
from seatfem.contact.surface import MasterSurface


def carried_stick_points(surface: MasterSurface, state: ContactState, j: np.ndarray,
                         seg: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """Stick point ξ₀ of pairs ``j`` expressed on their current segments ``seg``, shape ``(p,)``.

    Parameters
    ----------
    surface : the master surface (chains, neighbours).
    state : the contact state at the start of the increment (segments, ξ₀, lengths, arcs).
    j : (p,) slave indices of the pairs; seg : (p,) their current segments; xi : (p,) their
        current master coordinates (the stick point of a contact with no history).

    >>> surface = MasterSurface(np.array([[0, 1], [1, 2]]))
    >>> state = ContactState.empty(1, np.array([1.0, 2.0]), np.array([0.0, 1.0]))
    >>> from dataclasses import replace
    >>> state = replace(state, segment=np.array([0]), stick_xi=np.array([0.75]))
    >>> carried_stick_points(surface, state, np.array([0]), np.array([1]), np.array([0.1]))
    array([-0.125])
    """
    old, old_xi = state.segment[j], state.stick_xi[j]
    stick = np.where(old < 0, xi, old_xi)
    moved = (old >= 0) & (old != seg)
    if not np.count_nonzero(moved):
        return stick
    lengths, arc = state.master_length, state.master_arc
    m_idx, o, new = np.flatnonzero(moved), old[moved], seg[moved]
    delta = arc[o] + old_xi[m_idx] * lengths[o] - arc[new]
    if surface.one_open_chain:              # nothing wraps round, and no pair changes chain
        stick[m_idx] = delta / lengths[new]
        return stick
    chain = surface.chain[new]
    perimeter = np.bincount(surface.chain, lengths, surface.n_chains)[chain]
    wrapped = (delta + 0.5 * perimeter) % perimeter - 0.5 * perimeter
    delta = np.where(surface.closed[chain], wrapped, delta)
    carried = delta / lengths[new]
    stick[m_idx] = np.where(surface.chain[o] == chain, carried, xi[m_idx])
    return stick
