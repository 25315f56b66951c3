"""Cost of PenaltyContact.force (the explicit hot path) per slave node, and of the search.

A cushion-like slave row (k nodes) pressed half a segment deep into a wavy master chain (k/2
segments), every node in contact, and slid a little every call, as in an explicit run: the reused search rebuilds only now and then. Prints
µs per slave node per call for several sizes, the same with a search forced every call, and the
tangent's cost; the last line is one JSON object with the figures.
"""

from __future__ import annotations

import json
import time

import numpy as np

from seatfem.contact import PenaltyContact


def scene(k: int):
    m = max(k // 2, 2)
    h = 2.0 / m                                                    # master segment length
    xm = np.linspace(1.0, -1.0, m + 1)                             # right to left: body below
    master = np.column_stack([xm, 0.2 * h * np.sin(20.0 * xm)])
    slave = np.column_stack([np.linspace(-0.9, 0.9, k), np.full(k, 0.0)])
    points = np.vstack([master, slave])
    edges = np.column_stack([np.arange(m), np.arange(1, m + 1)])
    contact = PenaltyContact(np.arange(m + 1, m + 1 + k), edges, points, 1.0, 1.0e7, 0.5,
                             warn_penetration=False)
    x = points.copy()
    x[contact.slave_nodes, 1] -= 0.5 * h                           # all in contact, < h deep
    return contact, x


def time_calls(contact, x, calls: int, fresh_search: bool, tangent: bool = False) -> float:
    """Median over 5 repeats of the seconds per call."""
    samples = []
    for _ in range(5):
        state = contact.initial_state()
        y = x.copy()
        start = time.perf_counter()
        for _ in range(calls):
            y[contact.slave_nodes, 0] += 1.0e-5
            if fresh_search:
                contact.search._x_at_search = None
            if tangent:
                _, _, state = contact.tangent(y, 1.0e-5, state)
            else:
                _, state = contact.force(y, 1.0e-5, state)
        samples.append((time.perf_counter() - start) / calls)
    return float(np.median(samples))


def main():
    figures = {}
    for k in (100, 1000, 10000):
        contact, x = scene(k)
        calls = max(20, 20000 // k)
        reuse = time_calls(contact, x, calls, fresh_search=False)
        fresh = time_calls(contact, x, calls, fresh_search=True)
        tangent = time_calls(contact, x, calls, fresh_search=False, tangent=True)
        figures[f"force_us_per_node_k{k}"] = 1e6 * reuse / k
        figures[f"force_fresh_search_us_per_node_k{k}"] = 1e6 * fresh / k
        figures[f"tangent_us_per_node_k{k}"] = 1e6 * tangent / k
        figures[f"force_ms_per_call_k{k}"] = 1e3 * reuse
        print(f"k = {k:6d}: force {1e6 * reuse / k:7.3f} µs/node ({1e3 * reuse:7.3f} ms/call), "
              f"fresh search {1e6 * fresh / k:7.3f} µs/node, tangent {1e6 * tangent / k:7.3f} µs/node")
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
