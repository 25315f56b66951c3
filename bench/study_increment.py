"""Cost of one explicit increment of the study's own seat models, and what each part of it costs.

The study runs its explicit cases on meshes of 368 cells (30 mm) and 1,790 cells (12 mm), where
an increment costs 1.5–2 ms: several times the 0.3 µs per element-cycle that the large-mesh
kernel reaches (``bench/explicit_throughput.py``), because most of it is the fixed cost of the
increment's Python calls and small arrays (two bodies, each with its material, Prony arms,
bulk viscosity and hourglass control; the contact search; two rigid bones in the dof map).
That fixed cost, not the per-element slope, is what the study's wall time depends on.

For each mesh the model is settled as the study settles it (quasi-static, 15 s), given the
drive's start velocity and then advanced by ``CentralDifference`` for ``--increments`` and twice
as many increments (the difference removes a run's start-up), ``--repeats`` times; the median
is the cost of an increment. The breakdown then times each part alone at the state reached
(``explicit_throughput.breakdown``): the material calls, the rest of the bodies (kinematics,
bulk viscosity, scatter, hourglass), the contact, the model's dof maps, the loads and
conditions; what is left of a run's time is the integrator's own vector work. A second line
gives the same stages timed inside a running loop (:mod:`loop_breakdown`, keys ``loop_*``),
where the contact is a fifth (12 mm) to a quarter (30 mm) of an increment.

Run: ``taskset -c 1 python bench/study_increment.py [--meshes 0.03,0.012] [--cushion
elastic15000] [--increments 400] [--repeats 5]``. The last line printed is one JSON object.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from explicit_throughput import TimedSystem, breakdown  # noqa: E402  (bench/ is on sys.path)
from loop_breakdown import describe, loop_breakdown  # noqa: E402
from seatfem.integrators.central_difference import CentralDifference  # noqa: E402
from seatfem.scene import PaperScene  # noqa: E402
from seatfem.study.seat_model import build_seat_model  # noqa: E402
from seatfem.study.settle import settle  # noqa: E402
from seatfem.study.vibration import drive_start  # noqa: E402


def settled_seat(cushion: str, mesh_size: float, frequency_hz: float):
    """``(model, drive start state)`` of the study's seat model after its quasi-static settle."""
    seat = build_seat_model(PaperScene(), cushion, frequency_hz=frequency_hz, mesh_size=mesh_size)
    settled = settle(seat, quiet=True)
    return seat.model, drive_start(seat.model, settled.solution)


def run(cushion: str, mesh_size: float, frequency_hz: float, increments: int,
        repeats: int) -> dict:
    model, start = settled_seat(cushion, mesh_size, frequency_hz)
    cd = CentralDifference()
    dt = cd.safety_factor * model.stable_time_step(start.q, start.system_state)
    samples, integrator_share = [], []
    end = start
    for _ in range(repeats):
        t0 = time.perf_counter()
        short = cd.advance(model, start, start.time + increments * dt)
        t1 = time.perf_counter()
        timed = TimedSystem(model)
        end = cd.advance(timed, start, start.time + 2 * increments * dt)
        t2 = time.perf_counter()
        extra = (end.increment - start.increment) - (short.increment - start.increment)
        samples.append(((t2 - t1) - (t1 - t0)) / extra)
        integrator_share.append(((t2 - t1) - sum(timed.seconds.values()))
                                / (end.increment - start.increment))
    n_el = sum(b.n_elements for b in model.bodies)
    loop = loop_breakdown(model, cd, start, increments, dt)
    parts = breakdown(model, end, 3 * repeats)
    parts["integrator"] = float(np.median(integrator_share))
    per_increment = float(np.median(samples))
    row = {"cushion": cushion, "mesh_size_m": mesh_size, "n_elements": n_el,
           "slave_nodes": int(model.contacts[0].slave_nodes.size),
           "ms_per_increment": 1e3 * per_increment,
           "ms_per_increment_runs": [1e3 * s for s in samples],
           "us_per_element_cycle": 1e6 * per_increment / n_el}
    row.update({f"{key}_ms": 1e3 * value for key, value in parts.items()})
    row.update({f"loop_{key}_ms": 1e3 * value for key, value in loop.items()})
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--meshes", default="0.03,0.012", help="far-field element sizes, m")
    parser.add_argument("--cushion", default="elastic15000")
    parser.add_argument("--frequency", type=float, default=10.0)
    parser.add_argument("--increments", type=int, default=400)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    rows = [run(args.cushion, float(h), args.frequency, args.increments, args.repeats)
            for h in args.meshes.split(",")]
    for r in rows:
        print(f"{r['cushion']} {1e3 * r['mesh_size_m']:.0f} mm, {r['n_elements']} elements: "
              f"{r['ms_per_increment']:.3f} ms per increment ({r['us_per_element_cycle']:.2f} µs "
              f"per element-cycle) | material {r['material_ms']:.3f}, body rest "
              f"{r['body_rest_ms']:.3f} (kinematics {r['body_kinematics_ms']:.3f}, bulk viscosity "
              f"{r['body_bulk_viscosity_ms']:.3f}, scatter {r['body_scatter_ms']:.3f}, other "
              f"{r['body_other_ms']:.3f}), contact {r['contact_ms']:.3f}, dof maps "
              f"{r['model_reduction_ms']:.3f}, loads/BCs {r['loads_and_bcs_ms']:.3f}, integrator "
              f"{r['integrator_ms']:.3f} ms")
        print("    " + describe(r, "loop_{}_ms", "ms"))
    print(json.dumps({"rows": rows, "load_average_1min": os.getloadavg()[0]}))


if __name__ == "__main__":
    main()
