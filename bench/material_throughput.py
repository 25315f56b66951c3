"""Material throughput: µs per quadrature point for the stress and for stress + tangent.

Measures every preset of the seat study (and the bare hyperelastic bases) on plane-strain F,
the explicit solver's hot path, and on general 3D F. Each figure is the median of several
repeats timed with ``time.perf_counter``; the last line is one JSON object with all figures.

Run: ``python bench/material_throughput.py [--points 50000] [--repeats 7]``
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from seatfem.materials import elastic15000, elastic20000, muscle, muscle_polynomial, saf6060, saf6060_foam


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


def median_time(call, repeats: int) -> float:
    """Median wall time of ``call()`` in s over ``repeats`` runs (after one warm-up run)."""
    call()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return float(np.median(times))


def main() -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=50_000)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args()
    materials = {"saf6060": saf6060(), "saf6060_no_prony": saf6060_foam(), "elastic15000": elastic15000(),
                 "elastic20000": elastic20000(), "muscle": muscle(), "muscle_no_prony": muscle_polynomial()}
    figures = {"points": args.points}
    for plane in (True, False):
        F = deformation_gradients(args.points, plane)
        n = F.shape[0] * F.shape[1]
        kind = "plane" if plane else "3d"
        for name, material in materials.items():
            state = material.initial_state(F.shape[:2])
            t_stress = median_time(lambda: material.first_piola_kirchhoff(F, state, 1e-5), args.repeats)
            t_tangent = median_time(lambda: material.stress_and_tangent(F, state, 1e-5), max(3, args.repeats // 2))
            figures[f"{name}_{kind}_stress_us_per_point"] = round(t_stress / n * 1e6, 4)
            figures[f"{name}_{kind}_tangent_us_per_point"] = round(t_tangent / n * 1e6, 4)
            print(f"{name:18s} {kind:5s} stress {t_stress / n * 1e6:7.3f} µs/pt   "
                  f"stress+tangent {t_tangent / n * 1e6:7.3f} µs/pt")
    # the acceptance figure: 1e5 plane-strain points of hyperfoam stress + tangent
    F = deformation_gradients(100_000, True)
    foam = saf6060_foam()
    t = median_time(lambda: foam.stress_and_tangent(F), args.repeats)
    figures["hyperfoam_1e5_points_stress_tangent_s"] = round(t, 4)
    print(f"1e5 points hyperfoam stress + tangent: {t:.4f} s (goal < 0.1 s)")
    return figures


if __name__ == "__main__":
    print(json.dumps(main()))
