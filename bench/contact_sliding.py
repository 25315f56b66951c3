"""Friction benchmarks on whole explicit models, with heavier variants than the test suite.

Sliding block (v0 = 1 m/s, μ = 0.5) for several block stiffnesses and meshes, and the block on
an incline for several angles (a = g (sin θ − μ cos θ) where tan θ > μ, rest where below).
Prints errors against theory and wall times; the last line is one JSON object.
"""

from __future__ import annotations

import json
import time

import numpy as np

from seatfem.verification import contact_benchmarks as cb


def sliding(E: float, nx: int, width: float, elastic_floor: bool = False
            ) -> tuple[float, float, float]:
    """(stopping-time error, stopping-distance error, wall s) of one sliding-block run."""
    mu, v0 = 0.5, 1.0
    start = time.perf_counter()
    model, _, block, q0 = cb.sliding_block_model(mu, nx=nx, E=E, width=width,
                                                 elastic_floor=elastic_floor)
    t, x, v = cb._centre_of_mass_history(model, block, cb._launch(model, block, q0, v0),
                                         1.1 * v0 / (mu * cb.G))
    sliding_phase = (v < 0.9 * v0) & (v > 0.1 * v0)
    slope, intercept = np.polyfit(t[sliding_phase], v[sliding_phase], 1)
    t_ref, d_ref = v0 / (mu * cb.G), v0 ** 2 / (2 * mu * cb.G)
    return -intercept / slope / t_ref - 1.0, x[-1] / d_ref - 1.0, time.perf_counter() - start


def incline(tan_theta: float) -> tuple[float, float]:
    """(acceleration error or creep ratio, wall s) for the block on an incline, μ = 0.5."""
    start = time.perf_counter()
    (t, x, v), theta = cb._incline(tan_theta, 0.5, 0.1)
    if tan_theta < 0.5:
        value = float(np.max(np.abs(x)) / (0.5 * cb.G * np.sin(theta) * 0.1 ** 2))
    else:
        a = np.polyfit(t[t > 0.02], v[t > 0.02], 1)[0]
        value = a / (cb.G * (np.sin(theta) - 0.5 * np.cos(theta))) - 1.0
    return value, time.perf_counter() - start


def main():
    figures = {}
    for E, nx, width, elastic in ((2.0e6, 5, 0.1, False), (1.0e7, 5, 0.1, False),
                                  (2.0e6, 10, 0.1, False), (2.0e6, 10, 0.2, False),
                                  (2.0e6, 5, 0.1, True)):
        e_t, e_d, wall = sliding(E, nx, width, elastic)
        key = f"E{E:.0e}_nx{nx}_w{width}" + ("_elastic_floor" if elastic else "")
        figures[f"sliding_time_error_{key}"] = e_t
        figures[f"sliding_distance_error_{key}"] = e_d
        figures[f"sliding_wall_s_{key}"] = wall
        print(f"sliding block E = {E:.0e} Pa, {nx} cells, width {width} m"
              f"{', elastic floor' if elastic else ''}: stop time "
              f"{100 * e_t:+.3f} %, distance {100 * e_d:+.3f} %, {wall:.2f} s")
    for tan_theta in (0.2, 0.75, 1.0, 1.5):
        value, wall = incline(tan_theta)
        what = "creep / frictionless distance" if tan_theta < 0.5 else "acceleration error"
        figures[f"incline_tan{tan_theta}"] = value
        print(f"incline tan θ = {tan_theta}: {what} {value:+.2e}, {wall:.2f} s")
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
