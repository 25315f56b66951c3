"""The one timing helper the bench scripts share (run them as ``python bench/NAME.py``)."""

from __future__ import annotations

import statistics
import time
from typing import Callable


def median_seconds(action: Callable[[], object], repeats: int, warm_up: bool = False) -> float:
    """Median wall time in s of ``repeats`` calls of ``action`` (``time.perf_counter``).

    ``warm_up`` makes one untimed call first (caches, lazy set-up, allocator).
    """
    if warm_up:
        action()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return float(statistics.median(times))
