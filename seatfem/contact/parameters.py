"""Validation of per-node contact parameters."""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError


def positive_per_node(name: str, value, k: int) -> np.ndarray:
    """A positive scalar or (k,) array as a (k,) array; InputError naming ``name`` otherwise."""
    array = np.broadcast_to(np.asarray(value, dtype=float), (k,)).copy() \
        if np.ndim(value) == 0 or np.shape(value) == (k,) else None
    if array is None:
        raise InputError(f"{name}: shape {np.shape(value)} must be a scalar or ({k},)")
    if not np.all(np.isfinite(array)) or np.any(array <= 0.0):
        bad = array[~(np.isfinite(array) & (array > 0.0))][0]
        raise InputError(f"{name} = {bad!r} is not allowed: must be > 0")
    return array
