"""The normal penalty force of touching pairs, with the optional normal contact damping.

    F_N = k_N (−g) − c ġ ≥ 0,        ġ = (g − g_prev) / Δt,

with ``k_N = ε ℓ h`` (N/m) and ``c`` (N s/m) per slave node. The gap rate is the backward
difference from the previous call (zero for a new contact, whose previous gap is ``inf``, and
for ``Δt = 0``). Damping may slow the surfaces' approach and separation but never pull them
together: where ``F_N`` would be negative it is 0, and so is its stiffness.
"""

from __future__ import annotations

import numpy as np


def normal_force(k_normal: np.ndarray, gap: np.ndarray, dt: float,
                 c_normal: np.ndarray | None = None, previous_gap: np.ndarray | None = None
                 ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(F_N, ∂F_N/∂(−g), damping force)`` of p touching pairs, each ``(p,)``.

    Parameters
    ----------
    k_normal : (p,) N/m; gap : (p,) m, negative in contact; dt : s.
    c_normal, previous_gap : (p,) N s/m and m, or None for an undamped contact.

    >>> normal_force(np.array([1e6]), np.array([-1e-3]), 1e-3)[0].tolist()
    [1000.0]
    """
    k_eff = k_normal
    damping_force = np.zeros(gap.shape)
    if dt > 0.0 and c_normal is not None:
        known = np.isfinite(previous_gap)
        rate = np.where(known, (gap - np.where(known, previous_gap, 0.0)) / dt, 0.0)
        damping_force = -c_normal * rate
        k_eff = k_eff + np.where(known, c_normal / dt, 0.0)
    fn = k_normal * (-gap) + damping_force
    pulling = fn < 0.0
    if not np.count_nonzero(pulling):
        return fn, k_eff, damping_force
    return np.where(pulling, 0.0, fn), np.where(pulling, 0.0, k_eff), \
        np.where(pulling, 0.0, damping_force)
