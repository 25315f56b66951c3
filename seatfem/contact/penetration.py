"""The penetration warning of penalty contact: a slave node deeper than half its element size.

A penalty lets the surfaces overlap by ``p/ε``; past half an element that overlap is no longer
a small modelling error but a sign of a penalty too soft for the load (or of a diverging run).
"""

from __future__ import annotations

import warnings

import numpy as np


class PenetrationWarning(UserWarning):
    """A slave node went deeper into the master than half its element size."""


def warn_deep_penetration(gap: np.ndarray, element_size: np.ndarray, slave_nodes: np.ndarray,
                          warned: set[int], time=None, step=None) -> None:
    """Warn once per slave node whose penetration ``−g`` exceeds half its element size.

    ``gap``, ``element_size``, ``slave_nodes`` are ``(k,)``; ``warned`` collects the nodes already
    reported (updated in place); ``time`` and ``step`` label the message.
    """
    deep = np.flatnonzero(-gap > 0.5 * element_size)
    for index in deep:
        node = int(slave_nodes[index])
        if node in warned:
            continue
        warned.add(node)
        where = "".join([f" at t = {time:.6g} s" if time is not None else "",
                         f", step {step}" if step is not None else ""])
        warnings.warn(f"slave node {node} penetrates the master by {-gap[index]:.3g} m, more "
                      f"than half its element size ({element_size[index]:.3g} m){where}",
                      PenetrationWarning, stacklevel=4)
