"""When a block of quadrilaterals must have its corners checked again, and when it need not.

A quadrilateral is inverted somewhere inside as soon as one of its four corner areas
``C_a = e_(a−1) × e_a`` (edges ``e_a = x_(a+1) − x_a``) is no longer positive: its ``det J`` is
linear in ξ and η, so positive corners make it positive everywhere. Computing every corner of a
block is a dozen passes over ``(4, n_el)`` arrays, and in an explicit run the nodes move a few
micrometres per increment, far too little to turn a corner. A :class:`CornerWatch` keeps the
configuration of its last full check and bounds how far any corner area can have moved since.

If no node has moved more than ``δ`` since that check, every edge has changed by at most ``2δ``,
and with ``L`` the longest edge then,

    C_a' = (e₁ + Δe₁) × (e₂ + Δe₂) ≥ C_a − 2δL − 2δL − 4δ² = C_a − 4δ(L + δ).

So while ``4δ(L + δ)`` stays below the smallest corner area of the last check, no corner can have
reached zero, and the check is skipped. The watch asks for half that area, which leaves room for
the rounding of the areas themselves (float32 paths included). ``δ`` is measured on the nodal
displacements as ``√2 max_i |u_i − u_i^checked|`` (a component bound of the distance): three passes
over the nodal vector instead of the corners' passes over every element's four nodes. A NaN
anywhere in ``u`` makes the bound NaN, which never passes, so it reaches the full check that
names its element.

The bound holds for any ``u``, not only for the next increment's: an implicit solver's trial
displacements are checked against the same configuration. A call's results never depend on the
watch; only whether the corners are computed does.

>>> import numpy as np
>>> watch = CornerWatch()
>>> u = np.zeros((4, 2))
>>> watch.may_have_turned(u)                       # nothing checked yet
True
>>> watch.record(u, smallest=1e-4, longest=0.01)
>>> watch.may_have_turned(u + 1e-5), watch.may_have_turned(u + 1e-3), watch.full_checks
(False, True, 1)
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np


class _Checked(NamedTuple):
    """The last full check: the nodal displacements it saw (a flat float64 copy), the smallest
    corner area it found (m²) and the longest edge then (m)."""

    u: np.ndarray
    smallest: float
    longest: float


class CornerWatch:
    """The last full corner check of a block, and the bound that tells when to check again.

    Attributes
    ----------
    full_checks : int
        How many full checks it has recorded (the calls that computed every corner).
    """

    def __init__(self):
        self._checked: _Checked | None = None
        self.full_checks = 0

    def may_have_turned(self, u: np.ndarray) -> bool:
        """Whether some corner area may have reached zero at the nodal displacements ``u``
        (``(n_points, 2)``, m) since the last :meth:`record` (always before the first)."""
        last = self._checked
        if last is None:
            return True
        change = np.subtract(u.reshape(-1), last.u)
        delta = math.sqrt(2.0) * float(np.abs(change, out=change).max())
        return not 4.0 * delta * (last.longest + delta) < 0.5 * last.smallest

    def record(self, u: np.ndarray, smallest: float, longest: float) -> None:
        """Keep ``u`` as the configuration of a full check that found every corner area at
        least ``smallest`` (m², > 0) and no edge longer than ``longest`` (m)."""
        self._checked = _Checked(np.array(u, dtype=np.float64).reshape(-1), float(smallest),
                                 float(longest))
        self.full_checks += 1


def longest_edge(edges: np.ndarray) -> float:
    """Length of the longest of the edges ``(2, n_c, n_el)`` (m), e.g. the
    :func:`~seatfem.model.element_kernels.polygon_edges` of the cells.

    >>> float(longest_edge(np.array([[[2.0], [0.0]], [[0.0], [1.0]]])))   # edges (2, 0), (0, 1)
    2.0
    """
    return math.sqrt(float(np.einsum("iae,iae->ae", edges, edges).max()))
