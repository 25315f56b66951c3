"""Cost of ``Body.internal_force`` — the explicit solver's hot path — per element and call.

A SAF 6060 (elastic hyperfoam) block of Quad4R elements with stiffness hourglass control, at a
random compressed state with a random velocity. Timed: the whole ``internal_force`` with bulk
viscosity on and off, and, for the breakdown, the material's ``first_piola_kirchhoff`` alone on
the same deformation gradients. With bulk viscosity, a call either evaluates the wave speed and
element length (one call in ``wave_speed_interval``) or keeps the state's: both are timed and
the figure is their weighted mean. Median of ``--repeats`` calls; the last line is JSON.

Run: ``python bench/body_internal_force.py [--elements 10000,50000] [--repeats 20]``
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from seatfem.elements import Quad4R
from seatfem.mesh import rectangle
from seatfem.model.body import Body
from seatfem.materials import saf6060_foam
from timing import median_seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", default="10000,50000")
    parser.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args()
    figures = {}
    rng = np.random.default_rng(0)
    for n in (int(k) for k in args.elements.split(",")):
        nx = int(round(np.sqrt(n * 5.0)))
        ny = max(1, n // nx)
        mesh = rectangle(0.5, 0.1, nx, ny)
        h = 0.1 / ny
        u = np.column_stack([0.1 * mesh.points[:, 0], -0.3 * mesh.points[:, 1]])
        u += 0.02 * h * rng.standard_normal(u.shape)
        v = 0.01 * rng.standard_normal(u.shape)
        with_bv = Body(mesh, "block", Quad4R(), saf6060_foam())
        without = Body(mesh, "block", Quad4R(), saf6060_foam(), bulk_viscosity=None)
        state = with_bv.initial_state()
        kept = with_bv.internal_force(u, v, 1e-5, state)[1]            # keeps c_d and L_e
        F = with_bv.deformation_gradient(u)
        t_fresh = median_seconds(lambda: with_bv.internal_force(u, v, 1e-5, state), args.repeats, warm_up=True)
        t_kept = median_seconds(lambda: with_bv.internal_force(u, v, 1e-5, kept), args.repeats, warm_up=True)
        interval = with_bv.bulk_viscosity.wave_speed_interval
        t_on = (t_fresh + (interval - 1) * t_kept) / interval
        t_off = median_seconds(lambda: without.internal_force(u, v, 1e-5, state), args.repeats, warm_up=True)
        t_mat = median_seconds(lambda: with_bv.material.first_piola_kirchhoff(F), args.repeats, warm_up=True)
        n_el = with_bv.n_elements
        print(f"{n_el} Quad4R elements: internal_force {1e6 * t_on / n_el:.3f} µs/element with "
              f"bulk viscosity ({1e6 * t_fresh / n_el:.3f} when it evaluates c_d and L_e, "
              f"{1e6 * t_kept / n_el:.3f} when it keeps them, one call in {interval} evaluates), "
              f"{1e6 * t_off / n_el:.3f} without; material stress alone "
              f"{1e6 * t_mat / n_el:.3f} µs/element")
        figures[f"{n_el}_us_per_element_bulk_viscosity"] = 1e6 * t_on / n_el
        figures[f"{n_el}_us_per_element_bulk_viscosity_evaluating"] = 1e6 * t_fresh / n_el
        figures[f"{n_el}_us_per_element_bulk_viscosity_keeping"] = 1e6 * t_kept / n_el
        figures[f"{n_el}_us_per_element_no_bulk_viscosity"] = 1e6 * t_off / n_el
        figures[f"{n_el}_us_per_element_material_only"] = 1e6 * t_mat / n_el
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
