"""Contact and ties: penalty node-to-segment contact with Coulomb friction, and penalty ties.

* :class:`PenaltyContact` — slave nodes against a master chain of segments, finite sliding,
  Coulomb friction with a regularised stick, optional normal damping, consistent tangent.
* :class:`TwoPassContact` — the symmetric (two-pass) variant: each surface is slave once.
* :class:`PenaltyTie` — ties a node set to a surface.
* :func:`default_penalty`, :func:`penalty_time_step`, :func:`critical_damping` — choose the
  penalty from the elements under the slave nodes, see the explicit step it costs, and damp it.

Every interaction has ``initial_state()``, ``force(x, dt, state) -> (f, trial_state)`` and
``tangent(x, dt, state) -> (f, K, trial_state)`` over all mesh points: ``x`` the current
positions ``(n_points, 2)``, ``f`` the force the interaction exerts *on* the nodes and
``K = ∂f/∂x`` (CSR, ``(2 n_points, 2 n_points)``); calls never change the state they are given.
"""

from seatfem.contact.penalty import PenaltyContact, PenetrationWarning
from seatfem.contact.state import OPEN, SLIP, STICK, ContactReport, ContactState, ContactStatus
from seatfem.contact.stiffness import critical_damping, default_penalty, penalty_time_step
from seatfem.contact.surface import MasterSurface, tributary_lengths
from seatfem.contact.tie import PenaltyTie
from seatfem.contact.two_pass import TwoPassContact

__all__ = ["PenaltyContact", "TwoPassContact", "PenaltyTie", "PenetrationWarning",
           "ContactState", "ContactReport", "ContactStatus", "OPEN", "STICK", "SLIP",
           "MasterSurface", "tributary_lengths", "default_penalty", "penalty_time_step",
           "critical_damping"]
