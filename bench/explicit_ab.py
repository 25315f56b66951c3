"""Explicit increment cost of two checkouts of seatfem, alternated in one session (A/B).

This machine's timings drift by tens of percent from one run to the next, so a speed-up is
measured as a ratio of runs taken alternately: each checkout runs in its own process
(``--rounds`` times, A B A B …), and each run times ``--increments`` central-difference
increments of :mod:`explicit_throughput`'s model five times after its settle (process CPU time,
median). The report gives the median ms per increment of each checkout per size and B/A.

Run: ``python bench/explicit_ab.py A_DIR B_DIR [--elements 10000,50000] [--rounds 3]
[--dtype float32]``, where
each directory is a checkout (``git worktree add /tmp/a COMMIT``). The last line is JSON.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

RUN_ONE = r"""
import os, sys, time
os.environ["OPENBLAS_NUM_THREADS"] = "1"
root = sys.argv[1]
sys.path[:0] = [root, root + "/bench"]
import numpy as np
import seatfem
assert seatfem.__file__.startswith(root), seatfem.__file__
import explicit_throughput as et
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.solution import initial_state
for n in map(int, sys.argv[2].split(",")):
    model = et.build(n) if len(sys.argv) < 5 else et.build(n, np.dtype(sys.argv[4]))
    start = initial_state(model)
    dt = 0.9 * model.stable_time_step(start.q, start.system_state)
    cd = CentralDifference(reestimate_every=100)
    settled = et.settle_into_contact(model, cd, start, dt)
    times = []
    for _ in range(5):
        c0 = time.process_time()
        cd.advance(model, settled, settled.time + int(sys.argv[3]) * dt)
        times.append((time.process_time() - c0) / int(sys.argv[3]))
    print(n, float(np.median(times)))
"""


def run(checkout: str, elements: str, increments: int, dtype: str = "float64") -> dict[int, float]:
    """ms per increment by element count, from one process on ``checkout`` (bodies of
    ``dtype``; float64 is passed to no checkout, so older ones without the option run too)."""
    extra = [] if dtype == "float64" else [dtype]
    out = subprocess.run([sys.executable, "-c", RUN_ONE, str(Path(checkout).resolve()), elements,
                          str(increments)] + extra, capture_output=True, text=True, check=True).stdout
    return {int(n): 1e3 * float(t) for n, t in (line.split() for line in out.splitlines())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("a")
    parser.add_argument("b")
    parser.add_argument("--elements", default="10000,50000")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--increments", type=int, default=100)
    parser.add_argument("--dtype", choices=("float64", "float32"), default="float64",
                        help="the bodies' floating-point type in both checkouts")
    args = parser.parse_args()
    samples = {"a": [], "b": []}
    for _ in range(args.rounds):
        for key in ("a", "b"):
            samples[key].append(run(getattr(args, key), args.elements, args.increments,
                                    args.dtype))
    sizes = sorted(samples["a"][0])
    median = {key: {n: statistics.median(s[n] for s in runs) for n in sizes}
              for key, runs in samples.items()}
    for n in sizes:
        print(f"{n:6d} elements: A {median['a'][n]:.3f} ms, B {median['b'][n]:.3f} ms per "
              f"increment, B/A {median['b'][n] / median['a'][n]:.3f}")
    print(json.dumps({"a": args.a, "b": args.b, "dtype": args.dtype, "ms_per_increment_a": median["a"],
                      "ms_per_increment_b": median["b"],
                      "ratio_b_over_a": {n: median["b"][n] / median["a"][n] for n in sizes}}))


if __name__ == "__main__":
    main()
