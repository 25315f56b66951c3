"""Speed versus accuracy on the paper scene: references, errors, fronts, fits and the goals.

Reads the points that ``bench/speed_accuracy_reference.py`` ran
(``bench/results/speed_accuracy_runs.jsonl``; ``--run`` runs the missing ones first) and writes
``bench/results/speed_accuracy.json``:

* **references** per frequency (1, 20, 50 Hz) and for the settle: Richardson extrapolation
  (:mod:`seatfem.study.richardson`) over the three finest meshes of the reference method
  (explicit at 20 and 50 Hz, HHT with 80 increments a cycle at 1 Hz), for the steady B
  amplitude, the steady peak B pressure and the steady peak von Mises near the IT (the settle:
  settled B pressure and von Mises). A non-monotone sequence keeps the finest value, with the
  spread as its uncertainty. At 1 Hz the HHT step error is added from the step sequence at
  0.012 m (20/40/80 increments a cycle, Richardson in ``Δt ∝ 1/N``).
* **points**: every run with its wall time and its relative error against the reference;
* **fronts**: the Pareto front (no other point is both cheaper and more accurate) per frequency,
  on the error of the B amplitude;
* **fits**: cost of one vibration cycle against the mesh size, explicit (20 Hz) and HHT
  (20 increments a cycle), ``cost ∝ h^b``, and of the settle;

The cost of a point is the CPU time of its process (``cpu_s``; the machine is shared, and
there the wall time mostly measures the others' load); the wall time is kept beside it.
* **goals**: for each frequency, whether :func:`~seatfem.study.fidelity.choose_fidelity` lands
  within 1.5× of the cheapest front point that meets the 2 % target; the full study's
  estimated wall time on 2 cores at the chosen fidelity and its expected error.

Run: ``python bench/speed_accuracy.py [--run]``. The last line printed is one JSON object.
``--fidelity-table`` prints the measured tables of :mod:`seatfem.study.fidelity` instead.
"""

from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np

from seatfem.study.fidelity import choose_fidelity, mesh_cost
from seatfem.study.richardson import richardson
from seatfem.study.run_inputs import STUDY_CYCLES
from speed_accuracy_reference import (RESULTS, identity, load_runs, reference_points,
                                      run_missing, sweep_points)

OUT = RESULTS.parent / "speed_accuracy.json"
TARGET = 0.02
#: Quantity per case: (reference key, figures compared).
VIBRATION_FIGURES = ("steady_amplitude_B_Pa", "steady_peak_B_Pa", "steady_peak_mises_IT_Pa")
SETTLE_FIGURES = ("settled_pressure_B_Pa", "settled_mises_IT_Pa")
#: The quantity each front is drawn for.
FRONT_FIGURE = {"settle": "settled_pressure_B_Pa", "vibration": "steady_amplitude_B_Pa"}
STUDY_FREQUENCIES = (0.1, 1.0, 10.0, 20.0, 50.0)
STUDY_CUSHIONS = 3
CORES = 2


def _matches(r: dict, **want) -> bool:
    return all(r.get(k) == v for k, v in want.items())


def _select(runs, **want) -> list[dict]:
    return [r for r in runs if "failed" not in r and _matches(r, **want)]


def _mesh_sequence(runs, figure: str, **want) -> dict | None:
    """Richardson over the three finest Quad4R meshes of the runs matching ``want``."""
    chosen = sorted(_select(runs, element="quad", penalty_scale=10.0, **want),
                    key=lambda r: r["mesh_size_m"])[:3]
    if len(chosen) < 3:
        return None
    return richardson([r["mesh_size_m"] for r in chosen], [r[figure] for r in chosen]).as_dict()


def references(runs) -> dict:
    """``{case: {figure: Richardson dict + "value"}}`` for "settle", "1", "20", "50" (Hz)."""
    out = {"settle": {}}
    for figure in SETTLE_FIGURES:
        seq = _mesh_sequence(runs, figure, cycles=0)
        if seq:
            out["settle"][figure] = {**seq, "value": seq["extrapolated"]}
    methods = {50.0: {"integrator": "explicit"}, 20.0: {"integrator": "explicit"},
               1.0: {"integrator": "implicit", "increments_per_cycle": 80}}
    for f, method in methods.items():
        case = out.setdefault(f"{f:g}", {})
        for figure in VIBRATION_FIGURES:
            seq = _mesh_sequence(runs, figure, frequency_hz=f, cycles=_cycles(runs), **method)
            if not seq:
                continue
            case[figure] = {**seq, "value": seq["extrapolated"]}
            if method["integrator"] == "implicit":
                case[figure].update(_step_correction(runs, f, figure, seq["extrapolated"]))
    return out


def _cycles(runs) -> int:
    return max((r["cycles"] for r in runs), default=0)


def _step_correction(runs, f: float, figure: str, mesh_value: float) -> dict:
    """Add the HHT step error at 0.012 m: Richardson in Δt over the three finest steps there."""
    seq = sorted(_select(runs, frequency_hz=f, integrator="implicit", mesh_size_m=0.012,
                         element="quad", penalty_scale=10.0),
                 key=lambda r: -r["increments_per_cycle"])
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
    if main_code is not None and r.get("code") != main_code:
        extra += f" @{r.get('code')}"
    return f"{method} {1e3 * r['mesh_size_m']:g} mm{extra}"


def errors(runs, refs, main_code: str | None = None) -> dict:
    """Per case the points with their relative errors against the reference values."""
    out = {}
    for case, figures in refs.items():
        if case == "settle":
            mine = _select(runs, cycles=0)
        else:
            mine = _select(runs, frequency_hz=float(case), cycles=_cycles(runs))
        points = []
        for r in mine:
            settle = case == "settle"
            errs = {k: abs(r[k] - ref["value"]) / abs(ref["value"]) for k, ref in figures.items()}
            points.append({"label": label(r, main_code), "code": r.get("code"),
                           "integrator": r["integrator"],
                           "mesh_size_m": r["mesh_size_m"], "element": r["element"],
                           "increments_per_cycle": r["increments_per_cycle"],
                           "penalty_scale": r["penalty_scale"],
                           "cost_s": r["settle_cpu_s"] if settle else r["cpu_s"],
                           "wall_s": r["settle_wall_s"] if settle else r["wall_s"],
                           "load_average": r["load_average"],
                           "cycle_cost_s": _cycle_cost(r), "settle_cost_s": r["settle_cpu_s"],
                           "increment_cost_s": _cycle_cost(r) * r["cycles"] / r["increments"]
                           if r["cycles"] else None,
                           "stable_step_s": r["cycles"] / r["frequency_hz"] / r["increments"]
                           if r["cycles"] and r["integrator"] == "explicit" else None,
                           "cells": r["cells"], "errors": errs})
        out[case] = points
    return out


def _cycle_cost(r: dict) -> float | None:
    """CPU time of one vibration cycle of run ``r``, s."""
    return (r["cpu_s"] - r["settle_cpu_s"]) / r["cycles"] if r["cycles"] else None


def code_speed(every, main_code: str) -> dict:
    """CPU time of the same point on each other code over its time on ``main_code`` (the
    Quad4R control of the variants)."""
    out = {}
    for r in every:
        if r.get("code") == main_code:
            continue
        same = [m for m in every if m.get("code") == main_code
                and all(m[k] == r[k] for k in ("cushion", "frequency_hz", "integrator",
                                               "mesh_size_m", "increments_per_cycle",
                                               "element", "penalty_scale", "cycles"))]
        if same:
            out[f"{r['code']}: {label(r)}"] = r["cpu_s"] / same[0]["cpu_s"]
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


def cost_fits(runs) -> dict:
    """``cycle_cost_s ∝ h^b`` for explicit at 20 Hz and HHT/20 at 20 Hz, and the settle's
    ``cost_s ∝ h^b`` (least squares in logs; CPU seconds)."""
    fits = {}
    for name, want in (("explicit", {"integrator": "explicit"}),
                       ("implicit", {"integrator": "implicit", "increments_per_cycle": 20})):
        pts = _select(runs, frequency_hz=20.0, element="quad", penalty_scale=10.0, **want)
        pts = [r for r in pts if r["cycles"]]
        if len(pts) < 2:
            continue
        h = np.array([r["mesh_size_m"] for r in pts])
        c = np.array([_cycle_cost(r) for r in pts])
        b, a = np.polyfit(np.log(h), np.log(c), 1)
        fits[name] = {"exponent": float(b), "coefficient": float(math.exp(a)),
                      "mesh_size_m": h.tolist(), "cycle_cost_s": c.tolist()}
    settle = _select(runs, cycles=0, element="quad")
    if len(settle) >= 2:
        h = np.array([r["mesh_size_m"] for r in settle])
        c = np.array([r["settle_cpu_s"] for r in settle])
        b, a = np.polyfit(np.log(h), np.log(c), 1)
        fits["settle"] = {"exponent": float(b), "coefficient": float(math.exp(a)),
                          "mesh_size_m": h.tolist(), "cost_s": c.tolist()}
    return fits


def _same_choice(p: dict, chosen) -> bool:
    return (p["integrator"] == chosen.integrator and p["element"] == "quad"
            and p["penalty_scale"] == 10.0 and math.isclose(p["mesh_size_m"], chosen.mesh_size_m)
            and p["increments_per_cycle"] == chosen.increments_per_cycle)


def goals(points_by_case, refs) -> dict:
    """The printed goals (see the module docstring); a point meets the target when its
    deviation from the reference does (the reference's own uncertainty is reported beside)."""
    per_frequency = {}
    figure = FRONT_FIGURE["vibration"]
    for case, points in points_by_case.items():
        if case == "settle" or figure not in refs.get(case, {}):
            continue
        ok = lambda p: p["errors"][figure] <= TARGET  # noqa: E731
        meeting = [p for p in points if ok(p)]
        cheapest = min(meeting, key=lambda p: p["cost_s"], default=None)
        chosen = choose_fidelity(float(case))
        match = [p for p in points if _same_choice(p, chosen)]
        entry = {"reference_uncertainty": refs[case][figure]["uncertainty"],
                 "reference_behaviour": refs[case][figure]["behaviour"],
                 "chosen": {"integrator": chosen.integrator, "mesh_size_m": chosen.mesh_size_m,
                            "increments_per_cycle": chosen.increments_per_cycle,
                            "expected_error": chosen.expected_error},
                 "cheapest_meeting_target": cheapest and {k: cheapest[k] for k in
                                                          ("label", "cost_s", "errors")}}
        if match and cheapest:
            m = match[0]
            entry.update({"chosen_measured": {k: m[k] for k in ("label", "cost_s", "errors")},
                          "cost_ratio": m["cost_s"] / cheapest["cost_s"],
                          "within_1_5x": m["cost_s"] <= 1.5 * cheapest["cost_s"],
                          "chosen_meets_target": ok(m)})
        else:
            entry["note"] = "the chosen configuration was not measured" if cheapest else \
                "no measured point meets the target"
        per_frequency[case] = entry
    return {"per_frequency": per_frequency, "study": study_estimate()}


#: Settle cost of each cushion relative to SAF 6060 (``python bench/seat_settle.py --repeats 3``
#: on the default mesh: 5.7, 13.3 and 17.8 s); the vibration costs the same on every cushion.
SETTLE_FACTOR = {"saf6060": 1.0, "elastic15000": 13.3 / 5.7, "elastic20000": 17.8 / 5.7}


def study_estimate() -> dict:
    """The full study at the chosen fidelities: 3 cushions × 5 frequencies × 50 cycles, two
    cases at a time on 2 cores (the larger of half the total and the longest case), from the
    cost model of :mod:`seatfem.study.fidelity` (CPU s of one core)."""
    cases, total, longest = [], 0.0, 0.0
    for f in STUDY_FREQUENCIES:
        chosen = choose_fidelity(f, cycles=STUDY_CYCLES)
        settle = mesh_cost(chosen.mesh_size_m).settle_s
        walls = {c: chosen.expected_wall_s + (k - 1.0) * settle for c, k in SETTLE_FACTOR.items()}
        total += sum(walls.values())
        longest = max(longest, *walls.values())
        cases.append({"frequency_hz": f, "integrator": chosen.integrator,
                      "mesh_size_m": chosen.mesh_size_m,
                      "increments_per_cycle": chosen.increments_per_cycle,
                      "expected_error": chosen.expected_error, "case_s": walls,
                      "reason": chosen.reason})
    wall = max(total / CORES, longest)
    return {"cases": cases, "cpu_s": total, "wall_s_on_2_cores": wall,
            "wall_min_on_2_cores": wall / 60.0,
            "expected_error_max": max(c["expected_error"] for c in cases),
            "note": "SAF 6060 vibration costs for all three cushions; settles scaled by "
                    "SETTLE_FACTOR; one core per case, on an idle machine"}


def fidelity_tables(result: dict) -> str:
    """``MESHES`` and ``MEASURED`` of :mod:`seatfem.study.fidelity` as Python source, from a
    result dict: per mesh the median stable step and increment costs and the settle's cost;
    per measured frequency every Quad4R setting with its deviation from the reference and,
    for HHT, its measured cycle cost. A run that *is* the reference (deviation 0; the finest
    mesh when the sequence is not extrapolated) is left out: its error is not measured."""
    figure, code = FRONT_FIGURE["vibration"], result["main_code"]
    mine = lambda p: (p["element"] == "quad" and p["penalty_scale"] == 10.0  # noqa: E731
                      and p["code"] == code)
    vib = [p for case, pts in result["points"].items() if case != "settle" for p in pts
           if mine(p)]
    settles = {p["mesh_size_m"]: p["cost_s"] for p in result["points"]["settle"] if mine(p)}
    lines = ["MESHES = ("]
    for h in sorted({p["mesh_size_m"] for p in vib}, reverse=True):
        ex = [p for p in vib if p["mesh_size_m"] == h and p["integrator"] == "explicit"]
        im = [p for p in vib if p["mesh_size_m"] == h and p["integrator"] == "implicit"]
        if not ex or not im or h not in settles:
            continue
        step = float(np.median([p["stable_step_s"] for p in ex]))
        c_e = float(np.median([p["increment_cost_s"] for p in ex]))
        c_i = float(np.median([p["increment_cost_s"] for p in im]))
        lines.append(f"    MeshCost({h:g}, {step:.3g}, {c_e:.3g}, {c_i:.3g}, {settles[h]:.3g}),")
    lines += [")", "", "MEASURED = {"]
    edges = {"1": "1.0", "20": "20.0", "50": "math.inf"}
    for case, edge in edges.items():
        ref = result["references"].get(case, {}).get(figure)
        if not ref:
            continue
        lines.append(f"    {edge}: ({float(case):.1f}, (")
        for p in sorted((p for p in result["points"][case] if mine(p)
                         and p["errors"][figure] > 0.0),
                        key=lambda p: p["cost_s"]):
            bound = p["errors"][figure]
            cycle = f", {p['cycle_cost_s']:.3g}" if p["integrator"] == "implicit" else ""
            lines.append(f"        Setting({p['integrator']!r}, {p['mesh_size_m']:g}, "
                         f"{p['increments_per_cycle']}, {bound:.3g}{cycle}),")
        lines.append("    )),")
    lines.append("}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--run", action="store_true", help="run the missing points first")
    parser.add_argument("--fidelity-table", action="store_true",
                        help="print the tables of seatfem.study.fidelity from the results")
    args = parser.parse_args()
    if args.fidelity_table:
        print(fidelity_tables(json.loads(OUT.read_text())))
        return
    if args.run:
        run_missing(reference_points() + sweep_points())
    every = list({identity(r): r for r in reversed(load_runs())}.values())[::-1]  # first of twins
    codes = [r.get("code") for r in every]
    main_code = max(set(codes), key=codes.count)
    runs = [r for r in every if r.get("code") == main_code]     # references, fronts, fits
    refs = references(runs)
    points = errors(every, refs, main_code)
    fronts = {case: [p["label"] for p in pareto_front(
        [p for p in pts if p["code"] == main_code],
        FRONT_FIGURE["settle" if case == "settle" else "vibration"])]
        for case, pts in points.items()}
    fits = cost_fits(runs)
    result = {"target": TARGET, "cycles": _cycles(runs), "load_average_now": os.getloadavg(),
              "main_code": main_code, "code_speed": code_speed(every, main_code),
              "references": refs, "points": points, "fronts": fronts, "fits": fits,
              "goals": goals(points, refs),
              "command": "python bench/speed_accuracy_reference.py --set all && "
                         "python bench/speed_accuracy.py"}
    OUT.write_text(json.dumps(result, indent=1) + "\n")
    g = result["goals"]
    print(json.dumps({
        "within_1_5x": {c: e.get("within_1_5x") for c, e in g["per_frequency"].items()},
        "cost_ratio": {c: e.get("cost_ratio") for c, e in g["per_frequency"].items()},
        "study_wall_min_on_2_cores": g["study"]["wall_min_on_2_cores"],
        "study_expected_error_max": g["study"]["expected_error_max"],
        "fit_exponents": {k: v["exponent"] for k, v in fits.items()}}))


if __name__ == "__main__":
    main()
