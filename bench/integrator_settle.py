"""Explicit or implicit for a settle? Wall time of the same gravity settle on each integrator.

A rigid 10 kg block dropped from rest onto a 0.1 × 0.04 m SAF 6060 + Prony foam layer (Quad4R),
settled for ``--duration`` s (default 1 s, ten times the longest Prony time) with:

* ``CentralDifference`` (safety 0.9, step re-estimated every 100 increments);
* ``CentralDifference`` with fixed mass scaling to 4 × the smallest element step;
* ``HHT`` (α = −0.3, automatic increments from 5 ms up to 20 ms).

For meshes of 5 × 2, 10 × 4 and 20 × 8 cells it reports increments, wall time (median of
``--repeats``), the settlement against the static long-term solution, and the ratio of
explicit to implicit wall time. The explicit step shrinks with the element size; the implicit
increment count does not, which is why a slow settle belongs on the implicit scheme and a
50 Hz shake (whose period needs small steps anyway) on the explicit one.

Run: ``python bench/integrator_settle.py [--duration 1.0] [--repeats 3]``. Last line: JSON.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from seatfem.elements import Quad4R  # noqa: E402
from seatfem.integrators.central_difference import CentralDifference  # noqa: E402
from seatfem.integrators.mass_scaling import MassScaling  # noqa: E402
from seatfem.integrators.newmark import HHT  # noqa: E402
from seatfem.integrators.solution import initial_state  # noqa: E402
from seatfem.integrators.static import Static  # noqa: E402
from seatfem.integrators.step_control import StepControl  # noqa: E402
from seatfem.materials import saf6060, saf6060_foam  # noqa: E402
from seatfem.mesh import rectangle  # noqa: E402
from seatfem.model import Body, Dirichlet, Model, RigidBody, RigidDirichlet  # noqa: E402


def foam_block(material, nx: int, ny: int, mass: float = 10.0) -> Model:
    mesh = rectangle(0.1, 0.04, nx, ny, "quad4", part="foam")
    block = RigidBody("block", mesh.node_sets["top"], point_mass_kg=mass)
    bottom = mesh.node_sets["bottom"]
    return Model(mesh, [Body(mesh, "foam", Quad4R(), material)], rigid_bodies=[block],
                 dirichlet=[Dirichlet(bottom, 0), Dirichlet(bottom, 1), RigidDirichlet(block, 0),
                            RigidDirichlet(block, 2)])


def timed(integrator, model, duration: float, repeats: int):
    walls, end = [], None
    for _ in range(repeats):
        start = initial_state(model)
        t0 = time.perf_counter()
        end = integrator.advance(model, start, duration)
        walls.append(time.perf_counter() - t0)
    return float(np.median(walls)), end


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=1.0)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    figures = {}
    for nx, ny in ((5, 2), (10, 4), (20, 8)):
        static = float(Static(foam_block(saf6060_foam(), nx, ny), steps=10,
                              ramp_loads=True).solve(1.0).q[-2])
        model = foam_block(saf6060(), nx, ny)
        start = initial_state(model)
        smallest = float(model.element_time_steps(start.q, start.system_state).min())
        integrators = {
            "explicit": CentralDifference(),
            "explicit_mass_scaled": CentralDifference(mass_scaling=MassScaling(4 * smallest)),
            "implicit_hht": HHT(alpha=-0.3, step_control=StepControl(initial=5e-3, maximum=2e-2)),
        }
        tag = f"{nx}x{ny}"
        for name, integrator in integrators.items():
            wall, end = timed(integrator, model, args.duration, args.repeats)
            error = abs(end.q[-2] / static - 1.0)
            figures[f"{name}_wall_s_{tag}"] = wall
            figures[f"{name}_increments_{tag}"] = end.increment
            figures[f"{name}_settlement_error_{tag}"] = error
            figures[f"{name}_added_mass_kg_{tag}"] = end.added_mass
            print(f"{tag:>5} {name:>21}: {end.increment:6d} increments, {wall:7.3f} s, "
                  f"settlement {1e3 * end.q[-2]:.4f} mm vs static {1e3 * static:.4f} mm "
                  f"({100 * error:.3f} %), added mass {end.added_mass:.3f} kg")
        figures[f"explicit_over_implicit_wall_{tag}"] = (figures[f"explicit_wall_s_{tag}"]
                                                        / figures[f"implicit_hht_wall_s_{tag}"])
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
