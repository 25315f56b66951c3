"""Two-pass (symmetric) contact: each surface is the slave of the other once.

One-pass node-to-segment contact lets master nodes poke through the slave surface between
slave nodes; with two passes neither surface can be penetrated by the other's nodes. Each pass
carries half the penalty, so that where both passes are active (a flat, conforming interface)
the pressure–penetration relation is the single-pass one.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from seatfem.contact.penalty import PenaltyContact
from seatfem.contact.state import ContactReport


class TwoPassContact:
    """Sum of two :class:`PenaltyContact` passes with the surfaces' roles swapped.

    Parameters
    ----------
    edges_a, edges_b : (m_a, 2), (m_b, 2) int
        The two surfaces, each oriented with its own body on the left.
    reference_points, thickness, penalty, friction :
        As for :class:`PenaltyContact`; each pass uses ``penalty / 2``.
    **options :
        Further keyword arguments of :class:`PenaltyContact` (search and reuse distances, ...).
    """

    def __init__(self, edges_a, edges_b, reference_points, thickness: float, penalty: float,
                 friction: float = 0.5, **options):
        edges_a, edges_b = np.asarray(edges_a, dtype=np.int64), np.asarray(edges_b, dtype=np.int64)
        half = 0.5 * np.asarray(penalty, dtype=float)
        self.passes = (
            PenaltyContact(np.unique(edges_a), edges_b, reference_points, thickness, half, friction,
                           slave_edges=edges_a, **options),
            PenaltyContact(np.unique(edges_b), edges_a, reference_points, thickness, half, friction,
                           slave_edges=edges_b, **options),
        )
        self.slave_nodes = np.concatenate([p.slave_nodes for p in self.passes])
        self.master_edges = np.concatenate([p.master_edges for p in self.passes])

    def initial_state(self) -> tuple:
        return tuple(p.initial_state() for p in self.passes)

    def nodal_stiffness(self) -> np.ndarray:
        """Penalty springs of both passes' slave nodes, (k_a + k_b,) N/m."""
        return np.concatenate([p.nodal_stiffness() for p in self.passes])

    def force(self, x: np.ndarray, dt: float, state: tuple, **labels) -> tuple[np.ndarray, tuple]:
        """Sum of the two passes' forces, ``(n_points, 2)``, and the pair of trial states."""
        results = [p.force(x, dt, s, **labels) for p, s in zip(self.passes, state)]
        return results[0][0] + results[1][0], (results[0][1], results[1][1])

    def tangent(self, x: np.ndarray, dt: float, state: tuple, **labels
                ) -> tuple[np.ndarray, sp.csr_matrix, tuple]:
        """Sum of the passes' ``(f, K)`` and the pair of trial states."""
        (fa, Ka, sa), (fb, Kb, sb) = (p.tangent(x, dt, s, **labels)
                                      for p, s in zip(self.passes, state))
        return fa + fb, Ka + Kb, (sa, sb)

    def report(self, x: np.ndarray, state: tuple) -> tuple[ContactReport, ContactReport]:
        """One report per pass (pressures of a pass are its half-penalty share)."""
        return tuple(p.report(x, s) for p, s in zip(self.passes, state))
