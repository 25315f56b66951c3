"""Material throughput: µs per quadrature point for the stress and for stress + tangent.

Measures every preset of the seat study (and the bare hyperelastic bases) on plane-strain F,
the explicit solver's hot path, and on general 3D F: the stress, the stress + tangent, and the
dilatational (wave) modulus that the explicit step and the bulk viscosity call every increment.
Each figure is the median of several repeats, wall time (``time.perf_counter``) and CPU time
(``time.process_time``); the last line is one JSON object with all figures and the load average.

Run: ``python bench/material_throughput.py [--points 50000] [--repeats 7] [--tuned-malloc]
[--stress-block N] [--tangent-block N]``

``--stress-block`` and ``--tangent-block`` set the points per block of the stress (and wave
modulus) and of the stress-and-tangent calls (:mod:`seatfem.materials.blocks`; 0: one block)
instead of the defaults, so that block sizes can be compared; the JSON records them.

``--tuned-malloc`` raises glibc's mmap and trim thresholds (``mallopt``) before anything is
timed, so that large numpy arrays reuse memory instead of fresh pages. With the default
allocator a 50 000-point stress call of a Prony material touches ~1800 fresh pages (its outputs),
which on a small VM costs about as much as the arithmetic; the bench counts these page faults
(deterministic, unlike times) and says which setting produced the figures.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import resource
import time

import numpy as np

from seatfem.materials import blocks, elastic15000, elastic20000, muscle, muscle_polynomial, saf6060, saf6060_foam


def deformation_gradients(n_points: int, plane: bool, seed: int = 0) -> np.ndarray:
    """Random moderately large deformations, shape (n_points // 4, 4, 3, 3) like (elements, qp)."""
    rng = np.random.default_rng(seed)
    F = np.zeros((n_points // 4, 4, 3, 3))
    if plane:
        F[..., :2, :2] = np.eye(2) + 0.15 * rng.standard_normal(F.shape[:2] + (2, 2))
        F[..., 2, 2] = 1.0
    else:
        F[...] = np.eye(3) + 0.1 * rng.standard_normal(F.shape)
    return F


def timings(call, repeats: int) -> tuple[float, float]:
    """``(median wall time, median CPU time)`` of ``call()`` in s over ``repeats`` runs (after a
    warm-up run). CPU time (``time.process_time``) is less disturbed by other processes on a
    shared machine; both are reported."""
    call()
    wall, cpu = [], []
    for _ in range(repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        call()
        wall.append(time.perf_counter() - start)
        cpu.append(time.process_time() - start_cpu)
    return float(np.median(wall)), float(np.median(cpu))


def page_faults(call, repeats: int = 3) -> float:
    """Minor page faults per ``call()`` (fresh memory pages touched): deterministic, unlike times."""
    call()
    before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
    for _ in range(repeats):
        call()
    return (resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before) / repeats


def tune_malloc() -> None:
    """Keep freed large blocks in the heap: M_MMAP_THRESHOLD = 1 GiB, M_TRIM_THRESHOLD = 2 GiB."""
    libc = ctypes.CDLL("libc.so.6")
    libc.mallopt(-3, 1 << 30)
    libc.mallopt(-1, 1 << 31)


def main() -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=50_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--tuned-malloc", action="store_true")
    parser.add_argument("--stress-block", type=int, default=None)
    parser.add_argument("--tangent-block", type=int, default=None)
    args = parser.parse_args()
    if args.tuned_malloc:
        tune_malloc()
    if args.stress_block is not None:
        blocks.STRESS_BLOCK = args.stress_block or None
    if args.tangent_block is not None:
        blocks.TANGENT_BLOCK = args.tangent_block or None
    materials = {"saf6060": saf6060(), "saf6060_no_prony": saf6060_foam(), "elastic15000": elastic15000(),
                 "elastic20000": elastic20000(), "muscle": muscle(), "muscle_no_prony": muscle_polynomial()}
    figures = {"points": args.points, "tuned_malloc": bool(args.tuned_malloc),
               "stress_block": blocks.STRESS_BLOCK, "tangent_block": blocks.TANGENT_BLOCK}
    # cold allocator: the first calls of a process touch fresh pages for their outputs
    F = deformation_gradients(args.points, True)
    first = materials["saf6060"]
    first_state = first.initial_state(F.shape[:2])
    cold_faults = page_faults(lambda: first.first_piola_kirchhoff(F, first_state, 1e-5))
    figures["saf6060_plane_stress_cold_page_faults_per_call"] = cold_faults
    first.stress_and_tangent(F, first_state, 1e-5)   # its large arrays grow the heap: steady state below
    print(f"cold allocator: saf6060 plane stress touches {cold_faults:.0f} fresh pages per call "
          f"({args.points} points); the figures below are for a warm heap")
    for plane in (True, False):
        F = deformation_gradients(args.points, plane)
        n = F.shape[0] * F.shape[1]
        kind = "plane" if plane else "3d"
        for name, material in materials.items():
            state = material.initial_state(F.shape[:2])
            calls = {"stress": lambda: material.first_piola_kirchhoff(F, state, 1e-5),
                     "tangent": lambda: material.stress_and_tangent(F, state, 1e-5),
                     "wave_modulus": lambda: material.dilatational_modulus(F, state)}
            line = f"{name:18s} {kind:5s}"
            faults = page_faults(calls["stress"])
            for what, call in calls.items():
                wall, cpu = timings(call, args.repeats if what != "tangent" else max(3, args.repeats // 2))
                figures[f"{name}_{kind}_{what}_us_per_point"] = round(wall / n * 1e6, 4)
                figures[f"{name}_{kind}_{what}_cpu_us_per_point"] = round(cpu / n * 1e6, 4)
                line += f"  {what} {wall / n * 1e6:6.3f} (cpu {cpu / n * 1e6:6.3f})"
            figures[f"{name}_{kind}_stress_page_faults_per_call"] = faults
            print(line + f"  µs/pt; stress page faults/call {faults:.0f}")
    # the acceptance figure: 1e5 plane-strain points of hyperfoam stress + tangent
    F = deformation_gradients(100_000, True)
    foam = saf6060_foam()
    t, cpu = timings(lambda: foam.stress_and_tangent(F), args.repeats)
    figures["hyperfoam_1e5_points_stress_tangent_s"] = round(t, 4)
    figures["hyperfoam_1e5_points_stress_tangent_cpu_s"] = round(cpu, 4)
    figures["load_average_1min"] = round(os.getloadavg()[0], 2)
    print(f"1e5 points hyperfoam stress + tangent: wall {t:.4f} s, cpu {cpu:.4f} s (goal < 0.1 s); "
          f"load average {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    return figures


if __name__ == "__main__":
    print(json.dumps(main()))
