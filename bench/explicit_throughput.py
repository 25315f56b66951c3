"""Cost of one explicit central-difference increment on the study's materials, with contact on.

A muscle block (Quad4R, polynomial + Prony, ``muscle()``) pressed by gravity and a top load
into a cushion (Quad4R, SAF 6060 hyperfoam + Prony, ``saf6060()``) through penalty contact
with friction; cushion base fixed. Half the elements in each part. For each size the run first
settles into contact (chunks of 100 increments until half the slave nodes carry pressure: the
first overlap pushes the surfaces apart until the load's wave has crossed the tissue, about
3 ms, which is more than 100 increments at 100k elements), then times runs
of ``--increments`` and of twice as many increments of ``CentralDifference`` (stable step
re-estimated every 100 increments): their difference is the cost of that many increments
without the start-up of a run. All sizes are built and settled first, and their samples then
alternate (the first of each size, then the second of each, …), so that a change of the
machine's speed during the bench moves every size alike. It reports µs per element-cycle
(median, and the range of the samples); a least-squares fit of
``log(time per increment)`` on ``log(n_elements)`` gives the growth exponent, and a
straight-line fit ``time = a + b · n`` separates the fixed cost of an increment from the cost
per element. Beside the wall time it reports the process CPU time of the same runs
(``cpu_us_per_element_cycle``), which time spent waiting for a busy machine's cores leaves out. The breakdown times each part of the increment alone at the state reached
(median of repeats): material calls, the rest of the bodies, contact, the model's reduction to
generalised dofs and its loads; the stable-step estimates and the integrator's own vector work
are measured inside a run, by timing every call the integrator makes to the model and taking
what is left. A second breakdown times the same stages inside a running loop
(:mod:`loop_breakdown`, keys ``loop_*``): there the caches are cold between stages, and small,
Python-heavy parts such as the contact cost more than alone. The rest of the bodies is split
further: kinematics (gather, F, orientation checks), bulk viscosity (the force with the velocity
minus the force at rest), the scatter, and
what remains (stress to nodal force, hourglass, state). A body evaluates the bulk viscosity's
wave speed and element length only every ``wave_speed_interval`` calls, so its calls are timed
both ways and averaged with those weights; the bench also reports how far the kept values have
drifted from fresh ones at the end of the run (``bulk_viscosity_scale_drift``, relative).

``--tuned-malloc`` raises glibc's mmap and trim thresholds first (see
``bench/material_throughput.py``), so that large temporaries reuse heap memory instead of
fresh pages; the JSON says which allocator setting gave the figures.

``--dtype float32`` builds the bodies with single-precision force paths (see
:class:`seatfem.model.Body`); the default is float64.

Run: ``python bench/explicit_throughput.py [--elements 1000,10000,50000,100000]
[--increments 40] [--repeats 3] [--tuned-malloc] [--dtype float64|float32]``. The last line
printed is one JSON object.
"""

from __future__ import annotations

import os

# one core, as the throughput goal states (and threaded BLAS dots oversubscribe a busy machine)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import dataclasses  # noqa: E402
import json  # noqa: E402
import math  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from seatfem.integrators.central_difference import CentralDifference  # noqa: E402
from seatfem.integrators.solution import initial_state  # noqa: E402
from seatfem.model.element_kernels import component_major  # noqa: E402
from seatfem.model.time_step import quad_time_steps  # noqa: E402
from seatfem.verification.precision import muscle_on_cushion  # noqa: E402
from loop_breakdown import describe, loop_breakdown  # noqa: E402  (bench/ is on sys.path)
from timing import median_seconds  # noqa: E402



def build(n_elements: int, dtype=np.float64, base_motion=None):
    """:func:`seatfem.verification.precision.muscle_on_cushion` of ``n_elements``: 0.5 m wide,
    cushion and muscle 0.08 m each with n_elements/2 quads, 1000 N on the muscle's top; bodies of
    ``dtype``, ``base_motion`` (an amplitude, m) moving the cushion's base (default: held)."""
    ny = max(1, round(math.sqrt(n_elements / 2 * 0.08 / 0.5)))
    nx = max(1, round(n_elements / 2 / ny))
    return muscle_on_cushion(0.5, (0.08, 0.08), (nx, ny, ny), dtype, base_motion)


class TimedSystem:
    """Forwards every call to ``system`` and adds up the seconds spent in each method, so that
    what is left of a run's wall time is the integrator's own work."""

    timed = ("internal_force", "external_force", "prescribed", "stable_time_step")

    def __init__(self, system):
        self.system, self.seconds = system, dict.fromkeys(self.timed, 0.0)

    def __getattr__(self, name):
        attribute = getattr(self.system, name)
        if name not in self.timed:
            return attribute

        def call(*args):
            start = time.perf_counter()
            result = attribute(*args)
            self.seconds[name] += time.perf_counter() - start
            return result
        return call


def deformation_gradients(body, u: np.ndarray) -> np.ndarray:
    """``F = I + Σ_a u_a ⊗ ∇₀N_a`` at the body's quadrature points, ``(n_el, n_qp, 3, 3)`` with
    ``F_zz = 1``, from the nodal displacements ``u (n_points, 2)`` (computed here, independently
    of the body's internals, to time the material on the states the run reached)."""
    X = body.reference                                                 # (n_el, n_en, 2)
    dN = body.element.shape_gradients(body.element.quadrature_points)  # (n_qp, n_en, 2)
    jac = np.einsum("eai,qaj->eqij", X, dN)                            # dX/dξ
    grad = np.einsum("qaj,eqji->eqai", dN, np.linalg.inv(jac))          # ∂N/∂X
    F = np.zeros(grad.shape[:2] + (3, 3))
    F[..., :2, :2] = np.einsum("eai,eqaj->eqij", u[body.cells], grad)
    F[..., 0, 0] += 1.0
    F[..., 1, 1] += 1.0
    F[..., 2, 2] = 1.0
    return F


def body_call(group, u, w, dt, states, repeats: int) -> float:
    """Seconds of ``group.internal_force`` (a model's bodies that share a force path) averaged
    over the calls that evaluate the bulk viscosity's scales (one in ``wave_speed_interval``)
    and those that keep them."""
    bv = group.path.bulk_viscosity
    if bv is None:
        return median_seconds(lambda: group.internal_force(u, w, dt, states), repeats, warm_up=True)
    kept = [dataclasses.replace(s, wave_speed_age=0) for s in states]
    if kept[0].wave_speed is None:
        kept = group.internal_force(u, w, dt, states)[1]
    fresh = [dataclasses.replace(s, wave_speed=None) for s in states]
    t_kept = median_seconds(lambda: group.internal_force(u, w, dt, kept), repeats, warm_up=True)
    t_fresh = median_seconds(lambda: group.internal_force(u, w, dt, fresh), repeats, warm_up=True)
    n = bv.wave_speed_interval
    return (t_fresh + (n - 1) * t_kept) / n


def scale_drift(body, u, body_state) -> float:
    """Largest relative difference between the wave speed and element length the state keeps
    and fresh ones at ``u`` (0 when the state keeps none)."""
    if body_state.wave_speed is None:
        return 0.0
    F = body.deformation_gradient(u)
    wave = np.sqrt(body.material.dilatational_modulus(F, body_state.material) / body.density).T
    length = quad_time_steps(component_major(body.reference + u[body.cells]), 1.0)
    return float(max(np.abs(body_state.wave_speed / wave - 1.0).max(),
                     np.abs(body_state.element_length / length - 1.0).max()))


def breakdown(model, state, repeats: int) -> dict[str, float]:
    """Seconds per call of each part of one increment at ``state``."""
    q, v, s = state.q, state.qdot, state.system_state
    dt = state.time_step
    u, w = model.dofs.nodal(q), model.dofs.nodal_velocity(q, v)
    x = model.current_positions(q)
    parts = {"model_internal_force": median_seconds(lambda: model.internal_force(q, v, dt, s), repeats, warm_up=True)}
    material = bodies = kinematics = at_rest = scatter = 0.0
    for body, body_state in zip(model.bodies, s.bodies):
        F = deformation_gradients(body, u).astype(body.dtype)
        material += median_seconds(
            lambda: body.material.first_piola_kirchhoff(F, body_state.material, dt), repeats,
            warm_up=True)
    for group in model.force_groups:          # the bodies that share a force path, at once
        states = [s.bodies[i] for i in group.members]
        path = group.path
        bodies += body_call(group, u, w, dt, states, repeats)
        kinematics += median_seconds(lambda: path.kinematics(u), repeats, warm_up=True)
        at_rest += median_seconds(lambda: group.internal_force(u, None, dt, states), repeats,
                                  warm_up=True)
        fe = np.ones((2,) + path.cells.T.shape, dtype=path.dtype)
        scatter += median_seconds(lambda: path.scatter.vector(fe), repeats, warm_up=True)
    contact = sum(median_seconds(lambda: c.force(x, dt, cs), repeats, warm_up=True)
                  for c, cs in zip(model.contacts, s.contacts))
    parts["material"] = material
    parts["body_rest"] = bodies - material        # kinematics, hourglass, bulk viscosity, scatter
    parts["body_kinematics"] = kinematics
    parts["body_bulk_viscosity"] = bodies - at_rest
    parts["body_scatter"] = scatter
    parts["body_other"] = at_rest - material - kinematics - scatter
    parts["contact"] = contact
    parts["model_reduction"] = parts["model_internal_force"] - bodies - contact
    parts["loads_and_bcs"] = median_seconds(
        lambda: (model.external_force(q, 0.0), model.prescribed(0.0)), repeats, warm_up=True)
    return parts


def slaves_in_contact(model, state) -> int:
    """Slave nodes of the model's contact that carry pressure in ``state``."""
    report = model.contacts[0].report(model.current_positions(state.q), state.system_state.contacts[0])
    return int(np.sum(report.pressure > 0))


def settle_into_contact(model, integrator, start, dt: float, chunk: int = 100,
                        max_chunks: int = 40):
    """Run chunks of ``chunk`` increments until half the slave nodes are in contact.

    The initial overlap pushes the surfaces apart at once, while the load reaches the interface
    only after its wave has crossed the tissue (``h / c_d``, about 3 ms): a fixed number of
    increments, whose duration shrinks with the element size, can end with the surfaces apart
    (at 100k elements 100 increments last 1.2 ms, and no slave node was in contact). Raises
    RuntimeError if contact is not reached within ``max_chunks`` chunks.
    """
    state, needed = start, 0.5 * model.contacts[0].slave_nodes.size
    for _ in range(max_chunks):
        state = integrator.advance(model, state, state.time + chunk * dt)
        if slaves_in_contact(model, state) >= needed:
            return state
    raise RuntimeError(f"no contact after {max_chunks * chunk} settling increments")


def settled_model(n_elements: int, dtype=np.float64):
    """``(model, integrator, start, settled, dt)``: :func:`build`'s model of ``n_elements``, the
    ``CentralDifference`` (stable step re-estimated every 100 increments) that settles it into
    contact, its initial and settled states, and the step (safety factor × the stable step)."""
    model = build(n_elements, dtype)
    start = initial_state(model)
    dt = CentralDifference().safety_factor * model.stable_time_step(start.q, start.system_state)
    cd = CentralDifference(reestimate_every=100)
    return model, cd, start, settle_into_contact(model, cd, start, dt), dt


def sample(model, cd, settled, dt: float, increments: int):
    """One timing sample from ``settled``: runs of ``increments`` and of twice as many
    increments (their difference removes a run's start-up). Returns seconds per increment
    (wall, process CPU), the integrator's own share and the stable-step estimates' (s per
    increment), and the longer run's end state."""
    t0, c0 = time.perf_counter(), time.process_time()
    short = cd.advance(model, settled, settled.time + increments * dt)
    t1, c1 = time.perf_counter(), time.process_time()
    timed = TimedSystem(model)
    end = cd.advance(timed, settled, settled.time + 2 * increments * dt)
    t2, c2 = time.perf_counter(), time.process_time()
    extra = (end.increment - settled.increment) - (short.increment - settled.increment)
    n_inc = end.increment - settled.increment
    share = {"integrator": ((t2 - t1) - sum(timed.seconds.values())) / n_inc,
             "stable_step_estimate": timed.seconds["stable_time_step"] / n_inc}
    return ((t2 - t1) - (t1 - t0)) / extra, ((c2 - c1) - (c1 - c0)) / extra, share, end


def measure(sizes, increments: int, repeats: int, dtype=np.float64) -> list[dict[str, float]]:
    """:func:`figures` of each of ``sizes`` (element counts). Every model is built and settled
    first, and the timing samples then alternate between the sizes (the first sample of each,
    then the second of each, …): a change of the machine's speed during the bench, which here
    reaches tens of percent within minutes, then moves every size alike instead of one."""
    prepared = [settled_model(n, dtype) for n in sizes]
    samples = [[] for _ in sizes]
    for _ in range(repeats):
        for taken, (model, cd, _, settled, dt) in zip(samples, prepared):
            taken.append(sample(model, cd, settled, dt, increments))
    return [figures(p, taken, increments, repeats) for p, taken in zip(prepared, samples)]


def figures(prepared, taken, increments: int, repeats: int) -> dict[str, float]:
    """The figures of one size from its :func:`settled_model` ``prepared`` and its timing
    samples ``taken`` (:func:`sample`): the median cost per increment and element-cycle, its
    range over the samples, the breakdowns and the bulk-viscosity scales' drift."""
    model, cd, start, settled, dt = prepared
    n_el = sum(b.n_elements for b in model.bodies)
    samples, cpu_samples, shares, ends = zip(*taken)
    end = ends[-1]
    per_increment = float(np.median(samples))
    loop = loop_breakdown(model, cd, settled, 2 * increments, dt)
    parts = breakdown(model, end, 3 * repeats)
    for key in shares[0]:
        parts[key] = float(np.median([share[key] for share in shares]))
    in_contact = slaves_in_contact(model, end)
    oldest = end           # step on until the kept scales are at their oldest, then compare
    interval = model.bodies[0].bulk_viscosity.wave_speed_interval
    for _ in range(interval):
        if oldest.system_state.bodies[0].wave_speed_age == interval - 1:
            break
        oldest = cd.advance(model, oldest, oldest.time + 1.01 * oldest.time_step)
    u_old = model.dofs.nodal(oldest.q)
    drift = max(scale_drift(b, u_old, bs)
                for b, bs in zip(model.bodies, oldest.system_state.bodies))
    cpu_per_increment = float(np.median(cpu_samples))
    row = {"n_elements": n_el, "s_per_increment": per_increment,
           "us_per_element_cycle": 1e6 * per_increment / n_el,
           "us_per_element_cycle_range": [1e6 * min(samples) / n_el, 1e6 * max(samples) / n_el],
           "cpu_us_per_element_cycle": 1e6 * cpu_per_increment / n_el,
           "slave_nodes_in_contact": in_contact,
           "slave_nodes": int(model.contacts[0].slave_nodes.size),
           "settle_increments": settled.increment - start.increment,
           "settle_time_s": settled.time - start.time, "stable_step_s": dt / 0.9,
           "bulk_viscosity_scale_drift": drift}
    row.update({f"{k}_us_per_element": 1e6 * t / n_el for k, t in parts.items()})
    row.update({f"loop_{k}_us_per_element": 1e6 * t / n_el for k, t in loop.items()})
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--elements", default="1000,10000,50000,100000")
    parser.add_argument("--increments", type=int, default=40)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--tuned-malloc", action="store_true")
    parser.add_argument("--dtype", choices=("float64", "float32"), default="float64",
                        help="floating-point type of the bodies' force path (default float64)")
    args = parser.parse_args()
    if args.tuned_malloc:
        from material_throughput import tune_malloc   # the bench folder is on sys.path
        tune_malloc()
    dtype = np.dtype(args.dtype)
    rows = measure([int(n) for n in args.elements.split(",")], args.increments, args.repeats, dtype)
    for r in rows:
        low, high = r["us_per_element_cycle_range"]
        print(f"{r['n_elements']:7d} elements: {r['us_per_element_cycle']:.3f} µs/element-cycle "
              f"(samples {low:.3f}–{high:.3f}; process CPU time {r['cpu_us_per_element_cycle']:.3f}) "
              f"({1e3 * r['s_per_increment']:.2f} ms/increment, {r['slave_nodes_in_contact']} of "
              f"{r['slave_nodes']} slaves in contact after {r['settle_increments']} settling "
              f"increments) | material {r['material_us_per_element']:.3f}, body rest "
              f"{r['body_rest_us_per_element']:.3f} (kinematics "
              f"{r['body_kinematics_us_per_element']:.3f}, bulk viscosity "
              f"{r['body_bulk_viscosity_us_per_element']:.3f}, scatter "
              f"{r['body_scatter_us_per_element']:.3f}, stress to force + hourglass "
              f"{r['body_other_us_per_element']:.3f}), contact {r['contact_us_per_element']:.3f}, "
              f"model reduction {r['model_reduction_us_per_element']:.3f}, loads/BCs "
              f"{r['loads_and_bcs_us_per_element']:.3f}, stable-step estimate "
              f"{r['stable_step_estimate_us_per_element']:.3f}, integrator "
              f"{r['integrator_us_per_element']:.3f} µs/element; bulk-viscosity scales drifted "
              f"{r['bulk_viscosity_scale_drift']:.1e} (relative, at their oldest)")
        print(f"{'':17s}" + describe(r, "loop_{}_us_per_element", "µs/element"))
    n = np.array([r["n_elements"] for r in rows], dtype=float)
    t = np.array([r["s_per_increment"] for r in rows])
    exponent = float(np.polyfit(np.log(n), np.log(t), 1)[0]) if len(rows) > 1 else float("nan")
    large = n >= 10000
    exponent_large = (float(np.polyfit(np.log(n[large]), np.log(t[large]), 1)[0])
                      if large.sum() > 1 else float("nan"))
    # time per increment = a + b n: a is the fixed cost of an increment (Python calls, small
    # arrays: contact search, loads, bookkeeping), b the cost per element
    fixed, per_element = (np.polyfit(n, t, 1)[::-1] if len(rows) > 1 else (float("nan"),) * 2)
    print(f"growth exponent (time per increment ~ n^k): k = {exponent:.3f} over all sizes, "
          f"{exponent_large:.3f} from 10k elements up (the fixed per-call cost of small models "
          "pulls the first below 1)")
    print(f"linear fit: time per increment = {1e3 * fixed:.3f} ms + {1e6 * per_element:.3f} µs × "
          f"n_elements (the fixed part is {100 * fixed / t[0]:.0f} % of the smallest size's "
          "increment)")
    summary = {"growth_exponent": exponent, "growth_exponent_from_10k": exponent_large,
               "fixed_ms_per_increment": 1e3 * float(fixed),
               "us_per_element_cycle_fitted": 1e6 * float(per_element),
               "tuned_malloc": bool(args.tuned_malloc), "dtype": args.dtype,
               "load_average_1min": os.getloadavg()[0]}
    for r in rows:
        tag = f"n{r['n_elements']}"
        summary.update({f"{key}_{tag}": value for key, value in r.items() if key != "n_elements"})
    print(json.dumps(summary))


if __name__ == "__main__":
    main()
