"""Contact and ties: penalty node-to-segment contact with Coulomb friction, and penalty ties.

* :class:`PenaltyContact` — slave nodes against a master chain of segments, finite sliding,
  Coulomb friction with a regularised stick, consistent tangent.
* :class:`TwoPassContact` — the symmetric (two-pass) variant: each surface is slave once.
* :class:`PenaltyTie` — ties a node set to a surface.
* :func:`default_penalty`, :func:`penalty_time_step` — choose the penalty from the elements
  under the slave nodes and see the explicit step it costs.
"""

from seatfem.contact.penalty import PenaltyContact, PenetrationWarning
from seatfem.contact.state import OPEN, SLIP, STICK, ContactReport, ContactState, ContactStatus
from seatfem.contact.surface import MasterSurface, tributary_lengths

__all__ = ["PenaltyContact", "PenetrationWarning", "ContactState", "ContactReport",
           "ContactStatus", "OPEN", "STICK", "SLIP", "MasterSurface", "tributary_lengths"]
