"""Run the points of the speed-versus-accuracy study and keep every result as it comes.

A *point* is one run of the paper scene (:func:`seatfem.study.run_case`) with one choice of
cushion, frequency, integrator, mesh size, element, HHT increments per cycle and penalty scale.
Each finished point is appended as one JSON line to ``bench/results/speed_accuracy_runs.jsonl``
(wall time, cells, the settled pressure at B, the B amplitude, the peak von Mises near the IT);
a point already in the file is not run again, so an interrupted sweep goes on where it stopped.

The point sets:

``reference`` — per cushion: the settle alone at mesh sizes 0.03/0.02/0.012/0.008 m, explicit
runs at 10, 20 and 50 Hz on the same four meshes, HHT at 1 Hz with 80 increments a cycle on
0.03/0.02/0.012 m (Richardson extrapolation in ``bench/speed_accuracy.py``; 8 mm at 1 Hz does
not fit the compute budget), and the step sequence 20/40/80 increments a cycle at 1 Hz on
0.012 m. ``sweep`` — the cheaper points that make the error-versus-cost front: HHT with 20 and
40 increments a cycle on 0.02/0.012 m and 20 on 0.03 m at 10 and 20 Hz, HHT with 20 and 40 on
0.03/0.02 m and 10 on 0.012 m at 1 Hz. (HHT at 50 Hz was measured on an earlier code: 6–19 %
off on meshes that explicit runs resolve within 1 %, at a higher cost.) ``variants`` — Tri3 and
penalty scales 3 and 30 at 20 Hz (SAF 6060), with a Quad4R control point on that code.
``mass-scaling`` — explicit points at 50, 20 and 10 Hz on 0.03/0.02/0.012 m with the element
masses scaled so that every element's step is at least 1.5 or 2 times the smallest (fixed
scaling from the drive's start), and the same points unscaled on that code.
``controls`` — seven points of the main sweep to run again on a later code (their CPU-time
ratios rescale the fidelity tables' costs to it).
``--cushion all`` lists every cushion's references first, then every cushion's sweep, so that
a second process with ``--reverse`` works from the other end of the same list.
Explicit runs at 1 Hz are not run: the explicit step does not depend on the drive, so their
cost is that of a 20 Hz cycle times 20 (:mod:`seatfem.study.fidelity` prices them so).

Every vibration point runs ``CYCLES`` cycles, so all points of one frequency are compared at the
same cycle count. Besides the run's own B amplitude (over all its cycles, start-up included) the
point keeps the *steady* figures over the last ``STEADY_CYCLES`` cycles: B amplitude, peak B
pressure and peak von Mises near the IT. Each point runs once (the runs
are long); the wall times are of this machine under whatever load it had, written next to the
load average, and the process's CPU time (``time.process_time``) is kept beside them: on a
machine shared with other work it is the steadier measure of what the run costs (it equals
the wall time on an idle core, the benches pinning BLAS to one thread). The settle's CPU time
is the run's CPU time up to its first vibration output, less one output interval's share.

Run: ``nice -n 10 python bench/speed_accuracy_reference.py --set reference`` (or ``sweep``,
``all``, ``variants``, ``controls``, ``mass-scaling``; ``--reverse`` for a second sweep sharing
the file).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")

import argparse  # noqa: E402
import json  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from seatfem.study import run_case  # noqa: E402
from seatfem.study.run_inputs import Sampling  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "speed_accuracy_runs.jsonl"
#: Cycles of every vibration point.
CYCLES = 6
#: The last cycles the steady figures are taken over.
STEADY_CYCLES = 3
#: Which code the points ran (set ``SPEED_ACCURACY_CODE``, e.g. to the commit of a snapshot).
CODE = os.environ.get("SPEED_ACCURACY_CODE", "working tree")
#: The cushions of the study, in the order ``--cushion all`` runs them.
CUSHIONS = ("saf6060", "elastic15000", "elastic20000")
#: Sensor outputs per cycle of an explicit point.
EXPLICIT_OUTPUTS = 40


def point(cushion="saf6060", frequency_hz=20.0, integrator="explicit", mesh_size=0.012,
          increments=None, element="quad", penalty_scale=10.0, cycles=CYCLES,
          mass_scaling=1.0) -> dict:
    """One point as a flat dict (its identity in the results file). ``increments``: HHT
    increments per cycle (None for explicit); ``cycles = 0`` is the settle alone;
    ``mass_scaling``: explicit, every element's step at least this times the smallest."""
    return {"cushion": cushion, "frequency_hz": float(frequency_hz), "integrator": integrator,
            "mesh_size_m": float(mesh_size), "increments_per_cycle": increments,
            "element": element, "penalty_scale": float(penalty_scale), "cycles": int(cycles),
            "mass_scaling": float(mass_scaling)}


def settle_point(mesh_size: float, cushion: str = "saf6060", element: str = "quad") -> dict:
    return point(cushion, 20.0, "explicit", mesh_size, element=element, cycles=0)


def reference_points(cushion: str = "saf6060") -> list[dict]:
    pts = [settle_point(h, cushion) for h in (0.03, 0.02, 0.012, 0.008)]
    for f in (50.0, 20.0, 10.0):
        pts += [point(cushion, f, "explicit", h) for h in (0.03, 0.02, 0.012, 0.008)]
    pts += [point(cushion, 1.0, "implicit", h, 80) for h in (0.03, 0.02, 0.012)]
    pts += [point(cushion, 1.0, "implicit", 0.012, n) for n in (20, 40)]
    return pts


def sweep_points(cushion: str = "saf6060") -> list[dict]:
    pts = [point(cushion, f, "implicit", h, n) for f in (10.0, 20.0) for h in (0.02, 0.012)
           for n in (20, 40)]
    pts += [point(cushion, f, "implicit", 0.03, 20) for f in (10.0, 20.0)]
    pts += [point(cushion, 1.0, "implicit", h, n) for h in (0.03, 0.02) for n in (20, 40)]
    pts += [point(cushion, 1.0, "implicit", 0.012, 10)]
    return pts


def variant_points(cushion: str = "saf6060") -> list[dict]:
    """Tri3 and penalty-scale variants at 20 Hz on a later code, with the Quad4R explicit
    12 mm point as the control that relates its costs to the main sweep's."""
    pts = [point(cushion, 20.0, "explicit", 0.012)]
    pts += [point(cushion, 20.0, "explicit", h, element="tri") for h in (0.02, 0.012)]
    pts += [point(cushion, 20.0, "explicit", 0.012, penalty_scale=s) for s in (3.0, 30.0)]
    return pts


#: Mass-scaling factors of the ``mass-scaling`` set (1: its unscaled control on the same code).
MASS_SCALING_FACTORS = (1.0, 1.5, 2.0)


def mass_scaling_points(cushion: str = "saf6060") -> list[dict]:
    """Explicit points at 50, 20 and 10 Hz on 0.03/0.02/0.012 m with each factor of
    :data:`MASS_SCALING_FACTORS`; the unscaled ones relate this code's costs to the main
    sweep's and show the shift that the scaling alone makes (same code, same mesh)."""
    return [point(cushion, f, "explicit", h, mass_scaling=k) for f in (50.0, 20.0, 10.0)
            for h in (0.012, 0.02, 0.03) for k in MASS_SCALING_FACTORS]


def control_points() -> list[dict]:
    """Points of the main sweep that a later code runs again, so that the ratio of their CPU
    times rescales the measured costs to that code (``speed_accuracy.py --fidelity-table
    --scale-from CODE``): explicit and HHT on a coarse and the default mesh, and a settle."""
    return [settle_point(0.012), point("saf6060", 20.0, "explicit", 0.03),
            point("saf6060", 20.0, "explicit", 0.012),
            point("saf6060", 10.0, "implicit", 0.02, 20), point("saf6060", 10.0, "implicit", 0.012, 20),
            point("elastic20000", 10.0, "explicit", 0.012),
            point("elastic20000", 10.0, "implicit", 0.02, 20)]


def sampling_for(p: dict) -> Sampling:
    """40 outputs a cycle for explicit runs; HHT: one output per increment (the run's HHT
    increment is one output interval); 2 frames and 2 chunks a cycle for all."""
    n = EXPLICIT_OUTPUTS if p["increments_per_cycle"] is None else p["increments_per_cycle"]
    return Sampling(n, 2, 2)


def run_point(p: dict) -> dict:
    """Run one point in a scratch directory; return the point with its measured results."""
    options = {}
    if p["element"] != "quad":
        options["element"] = p["element"]
    if p["penalty_scale"] != 10.0:
        options["penalty_scale"] = p["penalty_scale"]
    if p["mass_scaling"] != 1.0:
        options["mass_scaling"] = p["mass_scaling"]
    load = os.getloadavg()[0]
    first_output = []          # CPU time at the first vibration output: the settle is over

    def note(row):
        if not first_output:
            first_output.append(time.process_time())

    with tempfile.TemporaryDirectory() as scratch:
        start, cpu_start = time.perf_counter(), time.process_time()
        result = run_case(cushion=p["cushion"], frequency_hz=p["frequency_hz"],
                          cycles=p["cycles"], mesh_size=p["mesh_size_m"],
                          integrator=p["integrator"], out_dir=scratch, progress=False,
                          sampling=sampling_for(p), on_output=note, **options)
        wall, cpu = time.perf_counter() - start, time.process_time() - cpu_start
    outputs = p["cycles"] * sampling_for(p).outputs_per_cycle
    vibration_cpu = ((cpu_start + cpu - first_output[0]) * outputs / (outputs - 1)
                     if first_output else 0.0)
    s = result.summary
    steady = steady_figures(result.rows, p) if p["cycles"] else {}
    vibration = s["peaks"].get("vibration", {})
    mises = vibration.get("mises_IT_Pa", s["peaks"]["settle"]["mises_IT_Pa"])
    return {**p, "wall_s": wall, "settle_wall_s": s["wall_s"]["settle"],
            "cpu_s": cpu, "settle_cpu_s": cpu - vibration_cpu, "load_average": load,
            "cells": s["mesh"]["cells"], "dofs": s["mesh"]["dofs"],
            "increments": s["step_sizes"]["vibration"].get("increments", 0),
            "settled_pressure_B_Pa": s["settled"]["pressure_B_Pa"],
            "settled_mises_IT_Pa": s["settled"]["mises_IT_Pa"],
            "amplitude_B_Pa": s["pressure_B"]["amplitude_Pa"],
            "peak_pressure_B_Pa": vibration.get("pressure_B_Pa", {}).get("max"),
            "peak_mises_IT_Pa": mises["max"],
            "added_mass_kg": s["step_sizes"]["vibration"].get("added_mass_kg", 0.0), **steady}


def steady_figures(rows: list[dict], p: dict) -> dict:
    """B amplitude (half peak-to-peak), peak B pressure and peak von Mises near the IT over the
    last :data:`STEADY_CYCLES` cycles of the history rows (Pa)."""
    start = rows[0]["time_s"] + (p["cycles"] - STEADY_CYCLES) / p["frequency_hz"]
    last = [r for r in rows if r["step"] != "settle"
            and r["time_s"] >= start - 1e-9 / p["frequency_hz"]]
    b = [r["pressure_B_Pa"] for r in last]
    return {"steady_amplitude_B_Pa": 0.5 * (max(b) - min(b)), "steady_peak_B_Pa": max(b),
            "steady_peak_mises_IT_Pa": max(r["mises_IT_Pa"] for r in last)}


def identity(record: dict) -> tuple:
    """The point's settings and the code that ran it."""
    return (*(record[k] for k in point()), record.get("code", CODE))


def load_runs(path: Path = RESULTS) -> list[dict]:
    if not path.exists():
        return []
    # points recorded before mass scaling was a setting ran without it
    return [{"mass_scaling": 1.0, **json.loads(line)} for line in path.read_text().splitlines()
            if line.strip()]


def run_missing(points: list[dict], path: Path = RESULTS) -> list[dict]:
    """Run the points not yet in ``path``, appending each result as it finishes (a failed
    point is printed, not kept, so that the next sweep tries it again). The file is read again
    before each point, so two sweeps may share it."""
    path.parent.mkdir(parents=True, exist_ok=True)
    new = []
    for p in points:
        if identity({**p, "code": CODE}) in {identity(r) for r in load_runs(path)}:
            continue
        try:
            record = {**run_point(p), "code": CODE}
        except Exception as exc:  # a failed point is reported, the others go on
            record = {**p, "failed": f"{type(exc).__name__}: {exc}"}
        else:
            with path.open("a") as handle:
                handle.write(json.dumps(record) + "\n")
        print(json.dumps(record), flush=True)
        new.append(record)
    return new


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--set", choices=("reference", "sweep", "all", "variants", "controls",
                                          "mass-scaling"),
                        default="all")
    parser.add_argument("--cushion", default="saf6060",
                        help="saf6060, elastic15000, elastic20000 or all")
    parser.add_argument("--reverse", action="store_true",
                        help="last point first (a second sweep sharing the results file)")
    args = parser.parse_args()
    cushions = CUSHIONS if args.cushion == "all" else (args.cushion,)
    points = []
    if args.set in ("reference", "all"):
        points += [p for c in cushions for p in reference_points(c)]
    if args.set in ("sweep", "all"):
        points += [p for c in cushions for p in sweep_points(c)]
    if args.set == "variants":
        points += [p for c in cushions for p in variant_points(c)]
    if args.set == "controls":
        points += control_points()
    if args.set == "mass-scaling":
        points += [p for c in cushions for p in mass_scaling_points(c)]
    new = run_missing(points[::-1] if args.reverse else points)
    print(json.dumps({"points_run": len(new), "wall_s": sum(r.get("wall_s", 0.0) for r in new),
                      "failed": sum("failed" in r for r in new)}))


if __name__ == "__main__":
    main()
