"""The penetration warning of penalty contact: a slave node deeper than half its element size.

A penalty lets the surfaces overlap by ``p/ε``; past half an element that overlap is no longer
a small modelling error but a sign of a penalty too soft for the load (or of a diverging run).
Only states a solution keeps should warn: the contact state remembers the nodes reported, and
:func:`seatfem.integrators.newton.newton` passes on only the warnings of its last evaluation,
at the point it returns (its trial iterates may overlap deeply on the way).
"""

from __future__ import annotations

import warnings

import numpy as np


class PenetrationWarning(UserWarning):
    """A slave node went deeper into the master than half its element size."""


def warn_deep_penetration(gap: np.ndarray, element_size: np.ndarray, slave_nodes: np.ndarray,
                          warned: frozenset, time=None, step=None) -> frozenset:
    """Warn once per slave node whose penetration ``−g`` exceeds half its element size; return
    ``warned`` with the nodes reported now.

    ``gap``, ``element_size``, ``slave_nodes`` are ``(k,)``; ``warned`` are the nodes reported
    before along the same history (a contact state keeps them); ``time`` and ``step`` label the
    message.
    """
    where = "".join([f" at t = {time:.6g} s" if time is not None else "",
                     f", step {step}" if step is not None else ""])
    reported = set()
    for index in np.flatnonzero(-gap > 0.5 * element_size):
        node = int(slave_nodes[index])
        if node in warned:
            continue
        reported.add(node)
        warnings.warn(f"slave node {node} penetrates the master by {-gap[index]:.3g} m, more "
                      f"than half its element size ({element_size[index]:.3g} m){where}",
                      PenetrationWarning, stacklevel=4)
    return warned | reported if reported else warned
