"""Single against double precision on the explicit throughput model: speed ratio and accuracy, in one run.

The model of :mod:`explicit_throughput` (SAF 6060 cushion, muscle block, penalty contact with
friction, Quad4R) is built twice per size: with float64 bodies and with float32 ones
(``Body(dtype=np.float32)``). It settles into contact in float64; both models then start from
that same state (the float32 one from its copy with float32 arrays, ``BodyState.astype``).

* **Speed**: rounds of A B A B … in this process; each times ``--increments`` and twice as many
  central-difference increments and keeps the difference, so a run's start-up drops out (as in
  :mod:`explicit_throughput`). Medians per precision, µs per element-cycle and their ratio;
  the ratio is the figure to compare, since this machine's speed drifts between runs.
* **Accuracy, instant by instant**: ``--steps`` increments on from the settled state in each
  precision; the relative difference of the total contact normal force, of the displacement
  field (largest over the largest |u|, and root mean square over the RMS |u|) and of the
  largest von Mises stress of each body. The settle stops at first contact, so this is an impact
  transient with the penalty springs chattering: the worst case for single precision, whose
  rounding is fresh noise at every increment.
* **Accuracy, per cycle**: the same settled state with the cushion's base moved ±1 mm at
  ``--frequency`` Hz for two cycles; the amplitude (max − min) and the mean of the total
  contact force over the second cycle (80 samples), float32 against float64 — the kind of
  number the study reports.

Run: ``python bench/precision_check.py [--elements 10000,50000] [--increments 40]
[--rounds 5] [--steps 400] [--frequency 50]`` (pin it to one core with ``taskset -c 1`` for the goal's
condition). The last line printed is one JSON object.
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import json  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from explicit_throughput import build, settle_into_contact  # noqa: E402
from seatfem.integrators.central_difference import CentralDifference  # noqa: E402
from seatfem.integrators.solution import initial_state  # noqa: E402
from seatfem.model import Harmonic  # noqa: E402
from seatfem.model.model import ModelState  # noqa: E402
from seatfem.verification.precision import sampled_contact_force  # noqa: E402


def as_precision(state, dtype):
    """A solution state whose body states hold arrays of ``dtype`` (contacts are float64 in both)."""
    system = state.system_state
    bodies = tuple(b.astype(dtype) for b in system.bodies)
    return dataclasses.replace(state, system_state=ModelState(bodies, system.contacts))


def increment_seconds(model, cd, start, dt: float, increments: int) -> float:
    """Seconds per increment of ``increments`` more than a run of ``increments`` takes."""
    t0 = time.perf_counter()
    short = cd.advance(model, start, start.time + increments * dt)
    t1 = time.perf_counter()
    long = cd.advance(model, start, start.time + 2 * increments * dt)
    t2 = time.perf_counter()
    extra = long.increment - short.increment
    return ((t2 - t1) - (t1 - t0)) / extra


def outputs(model, state) -> dict:
    """Total contact normal force (N), displacement field, largest von Mises stress per body."""
    x = model.current_positions(state.q)
    u = model.dofs.nodal(state.q)
    force = model.contacts[0].report(x, state.system_state.contacts[0]).total_normal_force
    mises = [float(b.von_mises(u, s).max()) for b, s in zip(model.bodies, state.system_state.bodies)]
    return {"contact_force": force, "u": u, "von_mises": mises}


def cycle_force(n_elements: int, dtype, start, frequency: float, samples: int = 80) -> np.ndarray:
    """Total contact normal force (N) over the second of two cycles of base motion ±1 mm at
    ``frequency`` Hz, from ``start`` (a settled state of a model of this size), ``(samples + 1,)``."""
    model = build(n_elements, dtype, Harmonic(1e-3, frequency, start_time=start.time))
    forces = sampled_contact_force(model, CentralDifference(reestimate_every=100), start,
                                   2.0 / frequency, 1.0 / (frequency * samples))
    return forces[samples:]


def compare(n_elements: int, increments: int, rounds: int, steps: int, frequency: float) -> dict:
    models = {"float64": build(n_elements, np.float64), "float32": build(n_elements, np.float32)}
    reference = models["float64"]
    start = initial_state(reference)
    dt = CentralDifference().safety_factor * reference.stable_time_step(start.q, start.system_state)
    cd = CentralDifference(reestimate_every=100)
    settled = settle_into_contact(reference, cd, start, dt)
    starts = {"float64": settled, "float32": as_precision(settled, np.float32)}
    n_el = sum(b.n_elements for b in reference.bodies)
    seconds = {name: [] for name in models}
    for _ in range(rounds):
        for name, model in models.items():
            seconds[name].append(increment_seconds(model, cd, starts[name], dt, increments))
    ends = {name: outputs(model, cd.advance(model, starts[name], starts[name].time + steps * dt))
            for name, model in models.items()}
    cycles = {name: cycle_force(n_elements, np.dtype(name), starts[name], frequency)
              for name in models}
    amplitude = {name: float(f.max() - f.min()) for name, f in cycles.items()}
    mean = {name: float(f.mean()) for name, f in cycles.items()}
    a, b = ends["float64"], ends["float32"]
    du = b["u"] - a["u"]
    us = {name: 1e6 * statistics.median(s) / n_el for name, s in seconds.items()}
    return {
        "n_elements": n_el,
        "us_per_element_cycle": us,
        "float32_over_float64": us["float32"] / us["float64"],
        "rounds_us_per_element_cycle": {k: [1e6 * t / n_el for t in s] for k, s in seconds.items()},
        "accuracy_after_increments": steps,
        "contact_force_N": {"float64": a["contact_force"], "float32": b["contact_force"]},
        "contact_force_relative_difference": abs(b["contact_force"] - a["contact_force"])
        / abs(a["contact_force"]),
        "displacement_max_relative_difference": float(np.abs(du).max() / np.abs(a["u"]).max()),
        "displacement_rms_relative_difference": float(np.sqrt(np.mean(du**2) / np.mean(a["u"]**2))),
        "von_mises_max_relative_difference": max(abs(y - x) / x for x, y in zip(a["von_mises"],
                                                                               b["von_mises"])),
        "cycle_frequency_Hz": frequency,
        "cycle_contact_force_amplitude_N": amplitude,
        "cycle_contact_force_mean_N": mean,
        "cycle_amplitude_relative_difference": abs(amplitude["float32"] - amplitude["float64"])
        / amplitude["float64"],
        "cycle_mean_relative_difference": abs(mean["float32"] - mean["float64"]) / abs(mean["float64"]),
        "cycle_instant_max_relative_difference": float(
            np.abs(cycles["float32"] - cycles["float64"]).max() / np.abs(cycles["float64"]).max()),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", default="10000,50000")
    parser.add_argument("--increments", type=int, default=40)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--steps", type=int, default=400)
    parser.add_argument("--frequency", type=float, default=50.0)
    args = parser.parse_args()
    rows = [compare(int(n), args.increments, args.rounds, args.steps, args.frequency)
            for n in args.elements.split(",")]
    for r in rows:
        us = r["us_per_element_cycle"]
        print(f"{r['n_elements']:7d} elements: float64 {us['float64']:.3f}, float32 {us['float32']:.3f} "
              f"µs/element-cycle (ratio {r['float32_over_float64']:.2f}); after "
              f"{r['accuracy_after_increments']} increments: contact force differs by "
              f"{r['contact_force_relative_difference']:.1e}, displacements by "
              f"{r['displacement_max_relative_difference']:.1e} (max) / "
              f"{r['displacement_rms_relative_difference']:.1e} (RMS), largest von Mises by "
              f"{r['von_mises_max_relative_difference']:.1e} (relative); second cycle at "
              f"{r['cycle_frequency_Hz']:g} Hz: contact-force amplitude differs by "
              f"{r['cycle_amplitude_relative_difference']:.1e}, mean by "
              f"{r['cycle_mean_relative_difference']:.1e}, instants by up to "
              f"{r['cycle_instant_max_relative_difference']:.1e} of the peak")
    print(json.dumps({"rows": rows, "load_average_1min": os.getloadavg()[0],
                      "command": "taskset -c 1 python bench/precision_check.py "
                                 f"--elements {args.elements} --increments {args.increments} "
                                 f"--rounds {args.rounds} --steps {args.steps} "
                                 f"--frequency {args.frequency:g}"}))


if __name__ == "__main__":
    main()
