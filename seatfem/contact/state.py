"""Contact history and per-slave-node results."""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np


class ContactStatus(IntEnum):
    """Status of a slave node, stored as a small int (``int8``) in the arrays."""

    OPEN = 0    #: not touching (gap ≥ 0 or no master segment within the search distance)
    STICK = 1   #: in contact, tangential force below μ F_N
    SLIP = 2    #: in contact and sliding, |F_T| = μ F_N


OPEN, STICK, SLIP = ContactStatus.OPEN, ContactStatus.STICK, ContactStatus.SLIP


@dataclass(frozen=True)
class ContactState:
    """History of a penalty contact after one call, every array ``(k,)`` over the slave nodes.

    ``segment`` and ``stick_xi`` locate the stick point (segment index and master coordinate
    ξ₀; for an open node near the master its foot point, where a contact would start; −1 where
    there is none); ``slip`` and ``dissipation`` accumulate the slip distance (m)
    and the frictional work (J). The other arrays record the call that made the state, so that
    :meth:`PenaltyContact.report` can show it: status (``ContactStatus`` values), normal gap
    (m, ``inf`` when no segment is near), normal and tangential force (N) and the force vector
    on each slave node ``slave_force`` (k, 2) N. ``master_length`` and ``master_arc`` (m,) are
    the segment lengths and the arc length at each segment's start in that call's configuration:
    a stick point that the slave leaves behind on another segment is carried over to the new
    segment with them, so the carry-over is a constant of the next call (and its tangent exact).
    ``damping_work`` (k,) J accumulates the work done by the normal contact damping.
    ``time`` (s) and ``increment`` count the history: a call with increment ``dt`` from a state
    returns a trial state at ``time + dt``, ``increment + 1``, so warnings can say when they
    happened without the caller passing the time. ``warned`` holds the slave nodes already
    reported as too deep (:class:`~seatfem.contact.penetration.PenetrationWarning`) along this
    history: a trial state that a Newton solve passes through and drops takes its nodes with it.
    """

    segment: np.ndarray
    stick_xi: np.ndarray
    slip: np.ndarray
    dissipation: np.ndarray
    status: np.ndarray
    gap: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    slave_force: np.ndarray
    master_length: np.ndarray
    master_arc: np.ndarray
    damping_work: np.ndarray
    time: float = 0.0
    increment: int = 0
    warned: frozenset = frozenset()

    @classmethod
    def empty(cls, k: int, master_length: np.ndarray, master_arc: np.ndarray) -> "ContactState":
        """The state before any contact: all nodes open, nothing accumulated."""
        zeros = np.zeros(k)
        return cls(np.full(k, -1, dtype=np.int64), np.zeros(k), zeros, zeros,
                   np.zeros(k, dtype=np.int8), np.full(k, np.inf), zeros, zeros, np.zeros((k, 2)),
                   master_length, master_arc, np.zeros(k))


@dataclass(frozen=True)
class ContactReport:
    """What a contact transmits, per slave node ``(k,)`` and in total.

    pressure, shear : Pa, normal force (+ in compression) and tangential force per tributary
        area ``ℓ·thickness``; the tangential force is signed, on the slave node along the unit
        tangent ``t̂`` of its master segment (a→b).
    status : int8 ``ContactStatus`` values; gap, slip : m; normal_force, tangential_force : N.
    total_normal_force, total_tangential_force : N, sums over the slave nodes.
    resultant : (2,) N, vector sum of the contact forces on the slave nodes.
    dissipation : J, frictional work so far.
    elastic_energy : J, energy stored in the penalty springs, ``Σ F_N²/(2k_N) + F_T²/(2k_T)``
        (with contact damping the normal force includes its viscous part).
    damping_work : J, work of the normal contact damping so far.
    """

    slave_nodes: np.ndarray
    pressure: np.ndarray
    shear: np.ndarray
    status: np.ndarray
    gap: np.ndarray
    slip: np.ndarray
    normal_force: np.ndarray
    tangential_force: np.ndarray
    total_normal_force: float
    total_tangential_force: float
    resultant: np.ndarray
    dissipation: float
    elastic_energy: float
    damping_work: float
