"""The quasi-static settle against the dynamic (explicit) one, on a coarse mesh.

The explicit run drops the body through the gap and integrates the full settle time with
central differences (variable mass scaling to a target step: the settled state does not depend
on the mass, gravity acts on the physical mass; the target must stay below the contact
penalty's own limit, about 1.2e-4 s at mesh size 0.024, which mass scaling does not raise).
Both end states are read by the same sensors. With friction the settled state depends on the
path (a drop with bounces against a steady lowering); ``--friction 0`` removes that.

    python bench/seat_settle_reference.py [--cushion elastic20000] [--mesh-size 0.024]
        [--duration 15] [--target-step 1e-4] [--friction MU]

Prints the sensor values of both methods, their differences, the explicit run's kinetic energy
history, and as its last line one JSON object.
"""

from __future__ import annotations

import argparse
import json
import warnings
from dataclasses import replace

from seatfem.scene import PaperScene
from seatfem.study import build_seat_model
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import settle

COMPARED = ("pressure_A_Pa", "pressure_B_Pa", "pressure_C_Pa", "pressure_max_Pa", "mises_IT_Pa",
            "contact_force_N", "contact_vertical_N", "it_displacement_y_m", "compression_B")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cushion", default="elastic20000")
    parser.add_argument("--mesh-size", type=float, default=0.024)
    parser.add_argument("--duration", type=float, default=None)
    parser.add_argument("--target-step", type=float, default=1e-4)
    parser.add_argument("--friction", type=float, default=None,
                        help="contact friction coefficient (default: the scene's 0.5)")
    args = parser.parse_args()
    warnings.simplefilter("ignore")
    scene = PaperScene() if args.friction is None else replace(PaperScene(), friction=args.friction)
    seat = build_seat_model(scene=scene, cushion=args.cushion, mesh_size=args.mesh_size)
    sensors = SeatSensors(seat)
    weight = seat.weight_N
    history = []

    def record(state):
        r = sensors.read(state.q, state.system_state, time=state.time)
        history.append((state.time, state.energy.kinetic, r.contact_force_N / weight,
                        r.pressure_B_Pa, r.it_displacement_y_m))
        print(f"  explicit t {state.time:7.3f} s  E_kin {state.energy.kinetic:9.3e} J  "
              f"F_n/W {r.contact_force_N / weight:7.4f}  p_B {r.pressure_B_Pa:8.1f} Pa  "
              f"u_IT {r.it_displacement_y_m * 1e3:8.3f} mm", flush=True)

    quasi = settle(seat, "quasi-static")
    q_read = sensors.read(quasi.solution.q, quasi.solution.system_state, time=quasi.solution.time)
    duration = seat.scene.settle_time_s if args.duration is None else args.duration
    explicit = settle(seat, "explicit", duration=duration, mass_scaling_step=args.target_step,
                      output_interval=duration / 60, on_output=record)
    e_read = sensors.read(explicit.solution.q, explicit.solution.system_state,
                          time=explicit.solution.time)
    a, b = q_read.as_dict(), e_read.as_dict()
    print(f"{'sensor':22s} {'quasi-static':>14s} {'explicit':>14s} {'difference':>12s}")
    for name in COMPARED:
        diff = (a[name] - b[name]) / abs(b[name]) if b[name] else float("nan")
        print(f"{name:22s} {a[name]:14.6g} {b[name]:14.6g} {diff:12.2%}")
    print(f"weight {weight:.3f} N; quasi-static wall {quasi.wall_s:.1f} s ({quasi.increments} "
          f"increments); explicit wall {explicit.wall_s:.1f} s ({explicit.increments} increments,"
          f" kinetic energy at the end {explicit.kinetic_J:.3e} J, added mass "
          f"{explicit.solution.added_mass:.2f} kg)")
    figures = {"cushion": args.cushion, "friction": seat.scene.friction,
               "mesh_size_m": args.mesh_size, "duration_s": duration,
               "weight_N": weight, "quasi_static_wall_s": quasi.wall_s,
               "explicit_wall_s": explicit.wall_s, "explicit_increments": explicit.increments,
               "explicit_kinetic_J": explicit.kinetic_J,
               "explicit_added_mass_kg": explicit.solution.added_mass,
               "quasi_static": a, "explicit": b,
               "relative_difference": {n: (a[n] - b[n]) / abs(b[n]) if b[n] else None
                                       for n in COMPARED}}
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
