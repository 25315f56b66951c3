"""What the explicit increment spends in numpy's transcendental functions, and what is left.

On :mod:`explicit_throughput`'s model (muscle on a SAF 6060 cushion, Quad4R, contact on), after
its settle, the bench wraps ``numpy.exp``, ``log``, ``expm1``, ``log1p``, ``sqrt``, ``power``
and ``cbrt`` with counters and runs ``--increments`` central-difference increments: every call
of those functions the solver makes (each module calls them as ``np.exp``, so the wrappers see
them all) is recorded with its array size. Each recorded call is then timed alone on an array of
its size (median of repeats), and their sum per increment is the part of the increment that
these functions cost. The rest of the increment is expressed as a count of whole-array
arithmetic operations of the size of one body (``np.multiply`` with ``out=``, timed the same
way) — an estimate of how many such operations the rest of the increment amounts to.

numpy has SIMD kernels for float64 ``exp`` and ``log`` only with AVX-512; elsewhere (this
machine's CPU reports AVX2) they run the C library's scalar functions, ~10 ns a value, 15–20×
a multiply. The JSON reports the CPU features numpy found.

The increment's time is the median of five runs of ``--increments`` increments.

Run: ``python bench/explicit_floor.py [--elements 10000,50000] [--increments 40] [--repeats 50]``.
The last line printed is one JSON object.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import collections  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from explicit_throughput import settled_model  # noqa: E402  (bench/ on sys.path)
from timing import median_seconds  # noqa: E402

#: the functions counted (numpy attribute names)
COUNTED = ("exp", "log", "expm1", "log1p", "sqrt", "power", "cbrt")


class CallCounter:
    """Replaces the :data:`COUNTED` functions of numpy by wrappers that record ``(name, size)``
    of each call with an array of at least ``min_size`` values; ``restore()`` puts them back."""

    def __init__(self, min_size: int = 64):
        self.calls: collections.Counter = collections.Counter()
        self.original = {name: getattr(np, name) for name in COUNTED}
        for name, function in self.original.items():
            setattr(np, name, self._wrap(name, function, min_size))

    def _wrap(self, name, function, min_size):
        def counted(*args, **kwargs):
            size = int(np.size(args[0]))
            if size >= min_size:
                self.calls[name, size] += 1
            return function(*args, **kwargs)
        return counted

    def restore(self) -> None:
        for name, function in self.original.items():
            setattr(np, name, function)


def seconds_of_call(name: str, size: int, repeats: int) -> float:
    """Median seconds of ``numpy.<name>`` on ``size`` values in (0.5, 1.5) (``out=`` given)."""
    x = np.random.default_rng(0).uniform(0.5, 1.5, size)
    out = np.empty(size)
    function = getattr(np, name)
    if name == "power":
        return median_seconds(lambda: function(x, 19.8, out=out), repeats, warm_up=True)
    return median_seconds(lambda: function(x, out=out), repeats, warm_up=True)


def run(n_elements: int, increments: int, repeats: int) -> dict:
    model, cd, _, settled, dt = settled_model(n_elements)
    n_el = sum(b.n_elements for b in model.bodies)
    samples = []
    for _ in range(5):
        t0 = time.perf_counter()
        end = cd.advance(model, settled, settled.time + increments * dt)
        samples.append((time.perf_counter() - t0) / (end.increment - settled.increment))
    per_increment = float(np.median(samples))
    counter = CallCounter()
    try:
        end = cd.advance(model, settled, settled.time + increments * dt)
    finally:
        counter.restore()
    n_inc = end.increment - settled.increment
    by_name: dict[str, float] = collections.defaultdict(float)
    calls_per_increment = 0.0
    for (name, size), count in counter.calls.items():
        by_name[name] += count / n_inc * seconds_of_call(name, size, repeats)
        calls_per_increment += count / n_inc
    transcendental = sum(by_name.values())
    body_size = max(b.n_elements * b.volumes.shape[1] for b in model.bodies)
    x, out = np.ones(body_size), np.empty(body_size)
    one_op = median_seconds(lambda: np.multiply(x, x, out=out), repeats, warm_up=True)
    rest = per_increment - transcendental
    scale = 1e6 / n_el
    return {"n_elements": n_el, "us_per_element_cycle": scale * per_increment,
            "transcendental_us_per_element_cycle": scale * transcendental,
            "transcendental_share": transcendental / per_increment,
            "transcendental_calls_per_increment": calls_per_increment,
            "by_function_us_per_element_cycle": {k: scale * v for k, v in sorted(by_name.items())},
            "rest_us_per_element_cycle": scale * rest,
            "one_multiply_us": 1e6 * one_op, "body_points": body_size,
            "rest_in_multiplies": rest / one_op}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", default="10000,50000")
    parser.add_argument("--increments", type=int, default=40)
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()
    rows = [run(int(n), args.increments, args.repeats) for n in args.elements.split(",")]
    for r in rows:
        parts = ", ".join(f"{k} {v:.3f}" for k, v in r["by_function_us_per_element_cycle"].items())
        print(f"{r['n_elements']:7d} elements: {r['us_per_element_cycle']:.3f} µs/element-cycle; "
              f"transcendental functions {r['transcendental_us_per_element_cycle']:.3f} "
              f"({100 * r['transcendental_share']:.0f} %, {r['transcendental_calls_per_increment']:.1f} "
              f"calls per increment: {parts}); the rest {r['rest_us_per_element_cycle']:.3f} µs/element-"
              f"cycle = {r['rest_in_multiplies']:.0f} multiplies of one body's {r['body_points']} points "
              f"({r['one_multiply_us']:.2f} µs each)")
    from numpy._core._multiarray_umath import __cpu_features__   # what numpy's kernels may use
    summary = {"rows": rows, "avx512f": bool(__cpu_features__.get("AVX512F")),
               "avx2": bool(__cpu_features__.get("AVX2")), "numpy": np.__version__,
               "load_average_1min": os.getloadavg()[0]}
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
