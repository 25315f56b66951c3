"""Speed versus accuracy on the paper scene: references, errors, fronts and fits, per cushion.

Reads the points that ``bench/speed_accuracy_reference.py`` ran
(``bench/results/speed_accuracy_runs.jsonl``; ``--run`` runs the missing ones first) and writes
``bench/results/speed_accuracy.json``. For each cushion:

* **references** per frequency (1, 10, 20, 50 Hz) and for the settle: Richardson extrapolation
  (:mod:`seatfem.study.richardson`) over the three finest meshes of the reference method
  (explicit at 10, 20 and 50 Hz, HHT with 80 increments a cycle at 1 Hz), for the steady B
  amplitude, the steady peak B pressure and the steady peak von Mises near the IT (the settle:
  settled B pressure and von Mises). A sequence that does not extrapolate keeps the finest
  value, with the spread as its uncertainty. At 1 Hz the HHT step error is added from the step
  sequence at 0.012 m (20/40/80 increments a cycle, Richardson in ``Δt ∝ 1/N``).
* **points**: every run with its cost and its relative error against the reference; the
  mass-scaled explicit points of a later code enter as main-code points, priced by the main
  code's unscaled point and the ratio of their increments to that code's unscaled run of the
  same point (:func:`rescaled_to_main`);
* **fronts**: the Pareto front (no other point is both cheaper and more accurate) per
  frequency, on the error of the B amplitude;
* **fits**: cost of one vibration cycle against the mesh size, explicit (20 Hz) and HHT
  (20 increments a cycle, 20 Hz), ``cost ∝ h^b``, and of the settle.

The goals (``auto`` within 1.5× of the cheapest point meeting the target, the full study's
wall time) and the tables of :mod:`seatfem.study.fidelity_tables` come from
``bench/speed_accuracy_tables.py``. The cost of a point is the CPU time of its process
(``cpu_s``; the machine is shared, and there the wall time mostly measures the others' load);
the wall time is kept beside it. The points of the *main code* (the one that ran most points)
make the references, fronts and fits; points of other codes are shown beside them with the
CPU-time ratio of their control points (``code_speed``).

Run: ``python bench/speed_accuracy.py [--run]``. The last line printed is one JSON object.
``--fidelity-table`` prints the tables of :mod:`seatfem.study.fidelity_tables` instead.
"""

from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np

from seatfem.study.richardson import richardson
from speed_accuracy_reference import (CUSHIONS, RESULTS, STEADY_CYCLES, identity, load_runs,
                                      reference_points, run_missing, sweep_points)
from speed_accuracy_tables import (OFFERED_MASS_SCALING, cost_scale, fidelity_tables, goals,
                                   study_estimate)

OUT = RESULTS.parent / "speed_accuracy.json"
#: Figures compared per vibration case and for the settle.
VIBRATION_FIGURES = ("steady_amplitude_B_Pa", "steady_peak_B_Pa", "steady_peak_mises_IT_Pa")
SETTLE_FIGURES = ("settled_pressure_B_Pa", "settled_mises_IT_Pa")
#: The quantity each front is drawn for.
FRONT_FIGURE = {"settle": "settled_pressure_B_Pa", "vibration": "steady_amplitude_B_Pa"}
#: The reference method of each measured frequency (Hz).
REFERENCE_METHODS = {50.0: {"integrator": "explicit"}, 20.0: {"integrator": "explicit"},
                     10.0: {"integrator": "explicit"},
                     1.0: {"integrator": "implicit", "increments_per_cycle": 80}}
STANDARD = {"element": "quad", "penalty_scale": 10.0, "mass_scaling": 1.0}


def _select(runs, **want) -> list[dict]:
    return [r for r in runs if "failed" not in r and all(r.get(k) == v for k, v in want.items())]


def _mesh_sequence(runs, figure: str, **want) -> dict | None:
    """Richardson over the three finest Quad4R meshes of the runs matching ``want``."""
    chosen = sorted(_select(runs, **STANDARD, **want), key=lambda r: r["mesh_size_m"])[:3]
    if len(chosen) < 3:
        return None
    return richardson([r["mesh_size_m"] for r in chosen], [r[figure] for r in chosen]).as_dict()


def references(runs, cushion: str) -> dict:
    """``{case: {figure: Richardson dict + "value"}}`` for "settle", "1", "10", "20", "50"."""
    mine = _select(runs, cushion=cushion)
    out = {"settle": {}}
    for figure in SETTLE_FIGURES:
        seq = _mesh_sequence(mine, figure, cycles=0)
        if seq:
            out["settle"][figure] = {**seq, "value": seq["extrapolated"]}
    for f, method in REFERENCE_METHODS.items():
        case = {}
        for figure in VIBRATION_FIGURES:
            seq = _mesh_sequence(mine, figure, frequency_hz=f, cycles=_cycles(runs), **method)
            if not seq:
                continue
            case[figure] = {**seq, "value": seq["extrapolated"]}
            if method["integrator"] == "implicit":
                case[figure].update(_step_correction(mine, f, figure, seq["extrapolated"]))
        if case:
            out[f"{f:g}"] = case
    return out


def _cycles(runs) -> int:
    return max((r["cycles"] for r in runs), default=0)


def _step_correction(runs, f: float, figure: str, mesh_value: float) -> dict:
    """Add the HHT step error at 0.012 m: Richardson in Δt over the three finest steps there."""
    seq = sorted(_select(runs, frequency_hz=f, integrator="implicit", mesh_size_m=0.012,
                         **STANDARD), key=lambda r: -r["increments_per_cycle"])
    at80 = [r for r in seq if r["increments_per_cycle"] == 80]
    if len(seq) < 3 or not at80:
        return {}
    steps = richardson([1.0 / r["increments_per_cycle"] for r in seq[:3]],
                       [r[figure] for r in seq[:3]])
    shift = steps.extrapolated - at80[0][figure]
    return {"step_sequence": steps.as_dict(), "step_shift": shift, "value": mesh_value + shift}


def label(r: dict, main_code: str | None = None) -> str:
    """Short name of a point, e.g. ``explicit 12 mm``, ``HHT/20 12 mm tri``, ``settle 8 mm``;
    ``@code`` when it ran on another code than ``main_code``."""
    if not r["cycles"]:
        method = "settle"
    elif r["integrator"] == "explicit":
        method = "explicit"
    else:
        method = f"HHT/{r['increments_per_cycle']}"
    extra = "" if r["element"] == "quad" else f" {r['element']}"
    if r["penalty_scale"] != 10.0:
        extra += f" penalty×{r['penalty_scale']:g}"
    if r.get("mass_scaling", 1.0) != 1.0:
        extra += f" mass×{r['mass_scaling']:g}"
    if main_code is not None and r.get("code") != main_code:
        extra += f" @{r.get('code')}"
    return f"{method} {1e3 * r['mesh_size_m']:g} mm{extra}"


def _cycle_cost(r: dict) -> float | None:
    """CPU time of one vibration cycle of run ``r``, s."""
    return (r["cpu_s"] - r["settle_cpu_s"]) / r["cycles"] if r["cycles"] else None


def errors(runs, refs, cushion: str, main_code: str | None = None) -> dict:
    """Per case the points of ``cushion`` with their relative errors against the references."""
    out = {}
    for case, figures in refs.items():
        settle = case == "settle"
        want = {"cycles": 0} if settle else {"frequency_hz": float(case), "cycles": _cycles(runs)}
        points = []
        for r in _select(runs, cushion=cushion, **want):
            cycle = _cycle_cost(r)
            points.append({
                "label": label(r, main_code), "code": r.get("code"), "integrator": r["integrator"],
                "mesh_size_m": r["mesh_size_m"], "element": r["element"],
                "increments_per_cycle": r["increments_per_cycle"],
                "penalty_scale": r["penalty_scale"], "mass_scaling": r["mass_scaling"],
                "cost_rescaled_from": r.get("cost_rescaled_from"),
                "cost_s": r["settle_cpu_s"] if settle else r["cpu_s"],
                "wall_s": r["settle_wall_s"] if settle else r["wall_s"],
                "load_average": r["load_average"], "cycle_cost_s": cycle,
                "settle_cost_s": r["settle_cpu_s"],
                "increment_cost_s": cycle * r["cycles"] / r["increments"] if r["cycles"] else None,
                "stable_step_s": r["cycles"] / r["frequency_hz"] / r["increments"]
                if r["cycles"] and r["integrator"] == "explicit" else None,
                "cells": r["cells"],
                "errors": {k: abs(r[k] - ref["value"]) / abs(ref["value"])
                           for k, ref in figures.items()}})
        out[case] = points
    return out


#: What makes two runs the same point, mass scaling aside.
SAME_POINT = ("cushion", "frequency_hz", "integrator", "mesh_size_m", "increments_per_cycle",
              "element", "penalty_scale", "cycles")


def code_speed(every, main_code: str) -> dict:
    """CPU time of the same point on each other code over its time on ``main_code``."""
    keys = SAME_POINT + ("mass_scaling",)
    out = {}
    for r in every:
        same = [m for m in every if m.get("code") == main_code and r.get("code") != main_code
                and all(m[k] == r[k] for k in keys)]
        if same:
            out[f"{r['code']}: {r['cushion']} {r['frequency_hz']:g} Hz {label(r)}"] = \
                r["cpu_s"] / same[0]["cpu_s"]
    return out


def pareto_front(points: list[dict], figure: str) -> list[dict]:
    """Points no other point beats in both cost and error, by increasing cost."""
    usable = sorted((p for p in points if figure in p["errors"]), key=lambda p: p["cost_s"])
    front, best = [], math.inf
    for p in usable:
        if p["errors"][figure] < best:
            front.append(p)
            best = p["errors"][figure]
    return front


def _power_fit(h, c) -> dict:
    b, a = np.polyfit(np.log(h), np.log(c), 1)
    return {"exponent": float(b), "coefficient": float(math.exp(a)),
            "mesh_size_m": list(map(float, h))}


def cost_fits(runs, cushion: str) -> dict:
    """``cycle_cost_s ∝ h^b`` for explicit and HHT/20 at 20 Hz, and the settle's
    ``cost_s ∝ h^b`` (least squares in logs; CPU seconds)."""
    fits = {}
    for name, want in (("explicit", {"integrator": "explicit"}),
                       ("implicit", {"integrator": "implicit", "increments_per_cycle": 20})):
        pts = [r for r in _select(runs, cushion=cushion, frequency_hz=20.0, **STANDARD, **want)
               if r["cycles"]]
        if len(pts) >= 2:
            c = [_cycle_cost(r) for r in pts]
            fits[name] = {**_power_fit([r["mesh_size_m"] for r in pts], c), "cycle_cost_s": c}
    settle = _select(runs, cushion=cushion, cycles=0, **STANDARD)
    if len(settle) >= 2:
        c = [r["settle_cpu_s"] for r in settle]
        fits["settle"] = {**_power_fit([r["mesh_size_m"] for r in settle], c), "cost_s": c}
    return fits


def rescaled_to_main(every: list[dict], main_code: str) -> list[dict]:
    """Mass-scaled points of other codes, as if the main code had run them.

    Each is related to the main sweep by its own code's *unscaled* run of the same point
    (same cushion, frequency and mesh): scaling changes how many increments a cycle takes, not
    what one costs (the same elements, contact and outputs; the element steps are evaluated
    once a chunk), so its cost is the main code's point with the cycles' CPU time times the
    ratio of increments, scaled to unscaled, on that code. That ratio is a count, free of the
    load on the machine; the point's own CPU time is kept beside (``measured_cpu_s``). The
    errors stay the point's own, measured against the references.
    """
    out = []
    for r in every:
        if r["mass_scaling"] == 1.0 or r.get("code") == main_code or not r["cycles"]:
            continue
        key = {k: r[k] for k in SAME_POINT} | {"mass_scaling": 1.0}
        control = _select([m for m in every if m.get("code") == r.get("code")], **key)
        main = _select([m for m in every if m.get("code") == main_code], **key)
        if not control or not main:
            continue
        c, m = control[0], main[0]
        gain = c["increments"] / r["increments"]
        out.append(r | {"code": main_code, "cost_rescaled_from": r.get("code"),
                        "measured_cpu_s": r["cpu_s"], "settle_cpu_s": m["settle_cpu_s"],
                        "cpu_s": m["settle_cpu_s"] + (m["cpu_s"] - m["settle_cpu_s"]) / gain,
                        "increments": m["increments"] / gain})
    return out


def analyse(every: list[dict]) -> dict:
    """The result dict written to :data:`OUT` from every recorded point."""
    codes = [r.get("code") for r in every]
    main_code = max(set(codes), key=codes.count)
    runs = [r for r in every if r.get("code") == main_code]     # references, fronts, fits
    runs += rescaled_to_main(every, main_code)      # mass-scaled points (never references)
    # other codes: those that ran variants (Tri3, penalty scales, mass scaling), with their
    # control points
    variant_codes = {r.get("code") for r in every
                     if r["element"] != "quad" or r["penalty_scale"] != 10.0
                     or r["mass_scaling"] != 1.0} - {main_code}
    # (a mass-scaled point of another code is drawn once: rescaled, among the main code's)
    beside = [r for r in every if r.get("code") in variant_codes and r["mass_scaling"] == 1.0]
    cushions = {}
    for cushion in CUSHIONS:
        refs = references(runs, cushion)
        points = errors(runs + beside, refs, cushion, main_code)
        fronts = {case: [p["label"] for p in pareto_front(
            [p for p in pts if p["code"] == main_code],
            FRONT_FIGURE["settle" if case == "settle" else "vibration"])]
            for case, pts in points.items()}
        cushions[cushion] = {"references": refs, "points": points, "fronts": fronts,
                             "fits": cost_fits(runs, cushion)}
    result = {"target": 0.02, "cycles": _cycles(runs), "steady_cycles": STEADY_CYCLES,
              "load_average_now": os.getloadavg(),
              "main_code": main_code, "code_speed": code_speed(every, main_code),
              "offered_mass_scaling": list(OFFERED_MASS_SCALING),
              "cushions": cushions,
              "command": "python bench/speed_accuracy_reference.py --set all --cushion all && "
                         "python bench/speed_accuracy.py"}
    for cushion, data in cushions.items():
        data["goals"] = goals(cushion, data["points"], data["references"], result["target"])
    result["study"] = study_estimate()
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the missing points first")
    parser.add_argument("--fidelity-table", action="store_true",
                        help="print the tables of seatfem.study.fidelity_tables from the results")
    parser.add_argument("--scale-from", metavar="CODE",
                        help="with --fidelity-table: costs rescaled to CODE by its control points")
    args = parser.parse_args()
    if args.fidelity_table:
        result = json.loads(OUT.read_text())
        scale = cost_scale(result, args.scale_from) if args.scale_from else None
        print(fidelity_tables(result, scale))
        return
    if args.run:
        run_missing([p for c in CUSHIONS for p in reference_points(c) + sweep_points(c)])
    every = list({identity(r): r for r in reversed(load_runs())}.values())[::-1]  # first of twins
    result = analyse(every)
    OUT.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({
        "within_1_5x": {c: {f: e.get("within_1_5x") for f, e in d["goals"].items()}
                        for c, d in result["cushions"].items()},
        "cost_ratio": {c: {f: e.get("cost_ratio") for f, e in d["goals"].items()}
                       for c, d in result["cushions"].items()},
        "study_wall_min_on_2_cores": result["study"]["wall_min_on_2_cores"],
        "study_expected_error_max": result["study"]["expected_error_max"]}))


if __name__ == "__main__":
    main()
