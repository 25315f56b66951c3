"""Cost of PenaltyContact.force (the explicit hot path) per slave node, and of the search.

1. A cushion-like slave row (k nodes) pressed half a segment deep into a wavy master chain (k/2
   segments), every node in contact, and slid a little every call, as in an explicit run: the
   reused search rebuilds only now and then. µs per slave node per call for several sizes, the
   same with a search forced every call, and the tangent's cost.
2. The paper scene (SAF 6060, 12 mm mesh, about 80 cushion-top slave nodes, most of them
   touching) settled by a ``run_case`` settle (a few seconds; ``--checkpoint PATH`` reuses the
   ``checkpoint.pkl`` of an earlier ``seatfem run`` instead): µs per ``force`` call (the fixed
   cost that every explicit increment pays) and per ``tangent`` call, medians of repeats.

``python bench/contact_force.py [--checkpoint PATH] [--no-seat]``; the last line is one JSON
object with the figures.
"""

from __future__ import annotations

import argparse
import json
import os
import pickle
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from seatfem.contact import PenaltyContact

sys.path.insert(0, str(Path(__file__).resolve().parent))
from timing import median_seconds  # noqa: E402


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


def settled_seat(checkpoint: str | None):
    """The paper scene's model, contact and settled (x, contact state): from ``checkpoint`` or
    from a fresh settle (``run_case`` with no cycles) in a temporary directory."""
    from seatfem.study.run import run_case
    from seatfem.study.seat_model import build_seat_model

    seat = build_seat_model(cushion="saf6060", frequency_hz=20.0, mesh_size=0.012)
    with tempfile.TemporaryDirectory() as scratch:
        if checkpoint is None:
            run_case(cushion="saf6060", frequency_hz=20.0, cycles=0, mesh_size=0.012,
                     integrator="explicit", out_dir=scratch, progress=False)
            checkpoint = str(Path(scratch) / "checkpoint.pkl")
        with open(checkpoint, "rb") as file:
            solution = pickle.load(file).solution
    x = seat.model.points + seat.model.dofs.nodal(solution.q)
    return seat.contact, x, solution.system_state.contacts[0]


def time_seat(checkpoint: str | None) -> dict:
    """µs per force and tangent call on the settled paper scene (medians of 30 × 100 calls)."""
    contact, x, state = settled_seat(checkpoint)
    dt = 2.4e-5                                    # about the explicit step of that mesh

    def calls(n, tangent=False):
        def action():
            for _ in range(n):
                contact.tangent(x, dt, state) if tangent else contact.force(x, dt, state)
        return action

    force = median_seconds(calls(100), 30, warm_up=True) / 100
    tangent = median_seconds(calls(10, tangent=True), 15, warm_up=True) / 10
    _, trial = contact.force(x, dt, state)
    touching = int(np.count_nonzero(trial.status > 0))
    print(f"seat scene, {contact.slave_nodes.size} slave nodes, {touching} touching: force "
          f"{1e6 * force:7.1f} µs/call, tangent {1e6 * tangent:7.1f} µs/call "
          f"(load average {os.getloadavg()[0]:.2f})")
    return {"seat_force_us_per_call": 1e6 * force, "seat_tangent_us_per_call": 1e6 * tangent,
            "seat_slave_nodes": int(contact.slave_nodes.size), "seat_touching_nodes": touching,
            "load_average_1min": os.getloadavg()[0]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", help="checkpoint.pkl of a seatfem run of the paper scene "
                        "(SAF 6060, 20 Hz, mesh 0.012); default: settle one here")
    parser.add_argument("--no-seat", action="store_true", help="only the synthetic scenes")
    args = parser.parse_args()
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
    if not args.no_seat:
        figures.update(time_seat(args.checkpoint))
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
