"""The goals of the speed-versus-accuracy study and the tables of ``seatfem.study.fidelity_tables``.

Used by ``bench/speed_accuracy.py`` (which calls these with its analysed points):

* :func:`goals` — per cushion and measured frequency, whether
  :func:`~seatfem.study.fidelity.choose_fidelity` lands within 1.5× of the cheapest measured point
  that meets the target (among the settings the tables offer: not the factor-2 mass scaling,
  see :data:`OFFERED_MASS_SCALING`), and whether its own point meets it; the target is the larger of the
  asked one and the reference's own uncertainty there (``target_checked``; ``target_verified``
  says whether that is the asked one), as the chooser holds it;
* :func:`study_estimate` — the full study (3 cushions × 0.1, 1, 10, 20, 50 Hz × 50 cycles) at the
  chosen fidelities on 2 cores, with the cases handed to the two workers in the order the sweep
  uses (:func:`seatfem.study.sweep.longest_first`) as each worker comes free;
* :func:`fidelity_tables` — the source of :mod:`seatfem.study.fidelity_tables` from the analysed
  result: per cushion, per mesh the median stable step, increment costs and the settle's cost; per
  measured frequency every standard Quad4R setting of the main code with its deviation from the
  reference and, for HHT, its measured cycle cost; a mass-scaled explicit setting carries its
  factor and its step (rescaled to the main code's mesh, see ``speed_accuracy.rescaled_to_main``). A run that *is* the reference (deviation 0)
  is left out: its own error is not measured.

Costs are CPU seconds of one core. ``COST_SCALE`` converts them to the code the tables are for
when the measured code was slower or faster (the ratio of control points run on both codes).
"""

from __future__ import annotations

import heapq
import math

import numpy as np

from seatfem.study.cushions import Cushion
from seatfem.study.fidelity import choose_fidelity
from seatfem.study.cases import RunSettings, study_cases
from seatfem.study.sweep import longest_first

FIGURE = "steady_amplitude_B_Pa"
#: Mass-scaling factors the tables offer the chooser. Factor 2 is measured (and drawn) but not
#: offered: over the study's 50 cycles it moved the B amplitude of SAF 6060 at 50 Hz on 12 mm by
#: -2.7 % against the unscaled run, where factor 1.5 and a safety factor of 0.8 instead of 0.9
#: each moved it by less than 0.1 %; the 6-cycle points had shown -0.2 % for factor 2.
OFFERED_MASS_SCALING = (1.0, 1.5)
#: Study frequencies (Hz) and the workers the study runs on.
STUDY_FREQUENCIES = (0.1, 1.0, 10.0, 20.0, 50.0)
CORES = 2
#: Band edges of the tables: a drive frequency uses the first band whose edge is at or above it.
EDGES = {"1": "1.0", "10": "10.0", "20": "20.0", "50": "inf"}


def _same_choice(p: dict, chosen) -> bool:
    return (p["integrator"] == chosen.integrator and p["element"] == "quad"
            and p["penalty_scale"] == 10.0 and math.isclose(p["mesh_size_m"], chosen.mesh_size_m)
            and p["increments_per_cycle"] == chosen.increments_per_cycle
            and p["mass_scaling"] == chosen.mass_scaling)


def goals(cushion: str, points_by_case: dict, refs: dict, target: float) -> dict:
    """Per measured frequency of ``cushion``: the chosen setting against the cheapest point
    within ``target`` of the reference (the reference's own uncertainty reported beside)."""
    out = {}
    for case, points in points_by_case.items():
        if case == "settle" or FIGURE not in refs.get(case, {}):
            continue
        # the target the chooser holds a setting to: a closer one than the reference's own
        # uncertainty cannot be checked (see choose_fidelity)
        checkable = max(target, refs[case][FIGURE]["uncertainty"])
        # the front's points, of the settings the tables offer (see OFFERED_MASS_SCALING)
        main = [p for p in points if "@" not in p["label"]
                and p["mass_scaling"] in OFFERED_MASS_SCALING]
        meeting = [p for p in main if p["errors"][FIGURE] <= checkable]
        cheapest = min(meeting, key=lambda p: p["cost_s"], default=None)
        chosen = choose_fidelity(float(case), cushion=cushion, target=target)
        match = [p for p in main if _same_choice(p, chosen)]
        entry = {"reference_uncertainty": refs[case][FIGURE]["uncertainty"],
                 "target_checked": checkable, "target_verified": checkable == target,
                 "reference_behaviour": refs[case][FIGURE]["behaviour"],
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
                          "chosen_meets_target": m["errors"][FIGURE] <= checkable})
        else:
            entry["note"] = ("the chosen setting was not measured" if cheapest else
                             "no measured point meets the target")
        out[case] = entry
    return out


def study_estimate(target: float = 0.02, cores: int = CORES,
                   frequencies: tuple[float, ...] = STUDY_FREQUENCIES) -> dict:
    """The study at ``frequencies`` (all cushions) at the settings ``choose_fidelity`` picks for
    ``target``: each case's expected CPU time (settle + 50 cycles, one core), and the wall time
    when ``cores`` workers take the cases longest first, as the sweep does, as each comes free."""
    settings = RunSettings(accuracy_target=target)
    cases, free = [], [0.0] * cores
    all_cases = study_cases(frequencies=frequencies)
    expected = {case: settings.expected_wall_s(case) for case in all_cases}
    for case in longest_first(all_cases, expected):
        chosen = choose_fidelity(case.frequency_hz, cushion=case.cushion.value, target=target,
                                 cycles=settings.cycles)
        start = heapq.heappop(free)
        heapq.heappush(free, start + chosen.expected_wall_s)
        cases.append({"cushion": case.cushion.value, "frequency_hz": case.frequency_hz,
                      "integrator": chosen.integrator, "mesh_size_m": chosen.mesh_size_m,
                      "increments_per_cycle": chosen.increments_per_cycle,
                      "expected_error": chosen.expected_error, "case_s": chosen.expected_wall_s,
                      "reason": chosen.reason})
    wall = max(free)
    return {"frequencies_hz": list(frequencies), "cases": cases,
            "cpu_s": sum(c["case_s"] for c in cases), "wall_s_on_2_cores": wall,
            "wall_min_on_2_cores": wall / 60.0,
            "expected_error_max": max(c["expected_error"] for c in cases),
            "note": "expected CPU s of one core per case, on an idle machine; cases taken "
                    "longest first (as the sweep does) by the first free worker"}


def cost_scale(result: dict, code: str) -> dict:
    """``{"explicit": r_e, "implicit": r_i}``: the median CPU-time ratio of ``code``'s control
    points to the main code's, explicit runs apart from HHT runs and settles (the quasi-static
    settle is Newton iterations too)."""
    ratios = {"explicit": [], "implicit": []}
    for name, ratio in result["code_speed"].items():
        other, what = name.split(": ", 1)
        if other == code:
            ratios["explicit" if " explicit " in f" {what} " else "implicit"].append(ratio)
    missing = [k for k, v in ratios.items() if not v]
    if missing:
        raise SystemExit(f"--scale-from {code}: no {' or '.join(missing)} control point ran on it "
                         "(run speed_accuracy_reference.py --set controls on that code)")
    return {k: float(np.median(v)) for k, v in ratios.items()}


def _mesh_rows(vib: list[dict], settles: dict, scale: dict) -> list[str]:
    rows = []
    for h in sorted({p["mesh_size_m"] for p in vib}, reverse=True):
        ex = [p for p in vib if p["mesh_size_m"] == h and p["integrator"] == "explicit"
              and p["mass_scaling"] == 1.0]
        im = [p for p in vib if p["mesh_size_m"] == h and p["integrator"] == "implicit"]
        if not ex or h not in settles:
            continue
        step = float(np.median([p["stable_step_s"] for p in ex]))
        c_e = scale["explicit"] * float(np.median([p["increment_cost_s"] for p in ex]))
        c_i = (scale["implicit"] * float(np.median([p["increment_cost_s"] for p in im]))
               if im else math.nan)
        rows.append(f"        MeshCost({h:g}, {step:.3g}, {c_e:.3g}, {c_i:.3g}, "
                    f"{scale['implicit'] * settles[h]:.3g}),")
    return rows


def fidelity_tables(result: dict, scale: dict | None = None) -> str:
    """``TABLES`` of :mod:`seatfem.study.fidelity_tables` as Python source, from a result dict
    of ``bench/speed_accuracy.py``; ``scale`` ``{"explicit": r_e, "implicit": r_i}`` multiplies
    the measured costs (default 1)."""
    scale = scale or {"explicit": 1.0, "implicit": 1.0}
    code = result["main_code"]
    lines = [f"#: Measured on code {code} ({result['cycles']} cycles a point); costs × "
             f"{scale['explicit']:g} (explicit) and × {scale['implicit']:g} (HHT, settle).",
             "TABLES = {"]
    for cushion, data in result["cushions"].items():
        standard = lambda p: (p["element"] == "quad" and p["penalty_scale"] == 10.0  # noqa: E731
                              and p["code"] == code)
        points = data["points"]
        vib = [p for case, pts in points.items() if case != "settle" for p in pts if standard(p)]
        settles = {p["mesh_size_m"]: p["cost_s"] for p in points.get("settle", []) if standard(p)}
        lines += [f"    Cushion.{Cushion(cushion).name}: CushionTable(", "        meshes=("]
        lines += ["    " + row for row in _mesh_rows(vib, settles, scale)]
        lines += ["        ),", "        bands={"]
        for case, edge in EDGES.items():
            if FIGURE not in data["references"].get(case, {}):
                continue
            uncertainty = data["references"][case][FIGURE]["uncertainty"]
            lines.append(f"            {edge}: Band({float(case):.1f}, (")
            for p in sorted((p for p in points[case] if standard(p) and p["errors"][FIGURE] > 0.0
                             and p["mass_scaling"] in OFFERED_MASS_SCALING),
                            key=lambda p: p["cost_s"]):
                cycle = (f", {scale['implicit'] * p['cycle_cost_s']:.3g}"
                         if p["integrator"] == "implicit" else "")
                if p["mass_scaling"] != 1.0:       # its own step prices it
                    cycle = f", None, {float(p['mass_scaling'])!r}, {p['stable_step_s']:.3g}"

                lines.append(f"                Setting({p['integrator']!r}, {p['mesh_size_m']:g}, "
                             f"{p['increments_per_cycle']}, {p['errors'][FIGURE]:.3g}{cycle}),")
            lines.append(f"            ), {uncertainty:.3g}),")
        lines += ["        }),"]
    lines.append("}")
    return "\n".join(lines)
