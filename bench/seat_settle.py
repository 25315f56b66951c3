"""The quasi-static settle of the paper scene for the three cushions at the default mesh.

    python bench/seat_settle.py [--mesh-size M] [--repeats N] [--cushions saf6060 ...]

For each cushion: wall time (median of ``--repeats`` settles; the mesh build is not timed),
increments and Newton iterations, the contact force over the weight (sum of normal forces and
vertical resultant), pressures at A, B, C and their maximum (kPa), mises_IT (kPa), the IT
displacement (mm), the cushion compression under the IT and its maximum (%), and the Prony
residue. The last line is one JSON object with all figures.
"""

from __future__ import annotations

import argparse
import json
import statistics
import warnings

from seatfem.study import build_seat_model
from seatfem.study.cushions import Cushion
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import prony_fraction, settle


def run(cushion: str, mesh_size: float | None, repeats: int) -> dict:
    seat = build_seat_model(cushion=cushion, mesh_size=mesh_size)
    walls, result = [], None
    for _ in range(repeats):
        result = settle(seat)
        walls.append(result.wall_s)
    state = result.solution
    r = SeatSensors(seat).read(state.q, state.system_state, time=state.time)
    weight = seat.weight_N
    return {"cells": seat.mesh.n_cells, "dofs": seat.model.n_dof,
            "wall_s": statistics.median(walls), "increments": result.increments,
            "newton_iterations": result.iterations, "weight_N": weight,
            "lowering_depth_mm": result.lowering_depth_m * 1e3,
            "normal_force_over_weight": r.contact_force_N / weight,
            "vertical_force_over_weight": r.contact_vertical_N / weight,
            "pressure_A_kPa": r.pressure_A_Pa / 1e3, "pressure_B_kPa": r.pressure_B_Pa / 1e3,
            "pressure_C_kPa": r.pressure_C_Pa / 1e3, "pressure_max_kPa": r.pressure_max_Pa / 1e3,
            "mises_IT_kPa": r.mises_IT_Pa / 1e3, "it_displacement_mm": r.it_displacement_y_m * 1e3,
            "compression_B_percent": 100 * r.compression_B,
            "compression_max_percent": 100 * r.compression_max,
            "reaction_y_N": r.reaction_y_N, "kinetic_J": result.kinetic_J,
            "prony_fraction": prony_fraction(seat, state.system_state)}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh-size", type=float, default=None)
    parser.add_argument("--repeats", type=int, default=1)
    parser.add_argument("--cushions", nargs="+", default=[c.value for c in Cushion])
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    figures = {}
    for name in args.cushions:
        f = run(name, args.mesh_size, args.repeats)
        figures[name] = f
        print(f"{name:13s} {f['cells']} cells, wall {f['wall_s']:.1f} s, {f['increments']} "
              f"increments ({f['newton_iterations']} Newton iterations); F_n/W "
              f"{f['normal_force_over_weight']:.4f}, F_y/W {f['vertical_force_over_weight']:.6f}; "
              f"p_A/B/C {f['pressure_A_kPa']:.2f}/{f['pressure_B_kPa']:.2f}/"
              f"{f['pressure_C_kPa']:.2f} kPa, p_max {f['pressure_max_kPa']:.2f} kPa; mises_IT "
              f"{f['mises_IT_kPa']:.2f} kPa; u_IT {f['it_displacement_mm']:.2f} mm; compression "
              f"under IT {f['compression_B_percent']:.1f} % (max {f['compression_max_percent']:.1f} "
              f"%); Prony residue {f['prony_fraction']:.1e}", flush=True)
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
