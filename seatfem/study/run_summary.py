"""The ``summary.json`` of a run: inputs, mesh, masses, step sizes, sensors and versions.

Names carry their units. The numbers come from the history rows and the run's checkpoint, so
an interrupted and resumed run sums up to the same summary as an uninterrupted one (only the
wall times differ).
"""

from __future__ import annotations

import platform
from importlib import metadata

import numpy as np

from seatfem.study.outputs import SENSOR_COLUMNS, b_amplitude, sensor_extremes

#: Distributions whose versions the summary lists.
PACKAGES = ("seatfem", "numpy", "scipy", "gmsh", "meshio", "tqdm")

MODULI_NOTE = ("hyperelastic and elastic constants are LONG-TERM moduli when a Prony series is "
               "attached; instantaneous = long-term / (1 - sum g)")
INSTANTANEOUS_NOTE = ("hyperelastic and elastic constants are INSTANTANEOUS moduli when a Prony "
                      "series is attached; long-term = instantaneous * (1 - sum g)")


def package_versions() -> dict[str, str]:
    """``{name: version}`` of :data:`PACKAGES` and Python (``"not installed"`` when absent)."""
    out = {"python": platform.python_version()}
    for name in PACKAGES:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return out


def mesh_statistics(seat) -> dict:
    """Points, cells, dofs, and per part: cell type, cells, area (m²) and the element size
    ``√(cell area)``, smallest and largest (m)."""
    mesh, areas = seat.mesh, seat.mesh.areas()
    parts, start = {}, 0
    for block in mesh.blocks:
        a = areas[start: start + len(block.cells)]
        start += len(block.cells)
        parts[block.part] = {"cell_type": block.cell_type, "cells": int(len(block.cells)),
                             "area_m2": float(a.sum()), "size_min_m": float(np.sqrt(a.min())),
                             "size_max_m": float(np.sqrt(a.max()))}
    return {"points": int(mesh.n_points), "cells": int(mesh.n_cells),
            "dofs": int(seat.model.n_dof), "parts": parts}


#: The energy-balance error a run should stay under, as a fraction of its peak energy.
ENERGY_ERROR_LIMIT = 0.01


def energy_check(rows: list[dict]) -> dict[str, float]:
    """Largest ``|energy_error_J|`` over the rows, the largest energy scale, their ratio, and
    whether the ratio is within :data:`ENERGY_ERROR_LIMIT` (HHT's numerical damping and coarse
    increments through impacts show up here as error)."""
    error = max(abs(r["energy_error_J"]) for r in rows)
    scale = max(r["energy_scale_J"] for r in rows)
    fraction = error / scale if scale > 0.0 else 0.0
    return {"max_abs_error_J": error, "peak_energy_J": scale, "error_fraction": fraction,
            "limit_fraction": ENERGY_ERROR_LIMIT, "within_limit": fraction <= ENERGY_ERROR_LIMIT}


def run_summary(seat, checkpoint, rows: list[dict], inputs: dict, wall_s: float) -> dict:
    """The summary dict of a finished run (see the module docstring)."""
    settled = rows[0]
    cushion_mass = float(seat.cushion_body.lumped_mass().sum())
    g = seat.scene.gravity_m_s2
    vibration = dict(checkpoint.step_sizes)
    vibration["integrator"] = inputs["integrator"]
    return {
        "inputs": {k: v for k, v in inputs.items() if k != "scene"},
        "scene": inputs["scene"],
        "moduli": {"convention": inputs.get("moduli", "long-term"),
                   "note": INSTANTANEOUS_NOTE if inputs.get("moduli") == "instantaneous"
                   else MODULI_NOTE},
        "mesh": mesh_statistics(seat),
        "body_mass_kg": seat.body_mass_kg,
        "weight_N": seat.weight_N,
        "cushion_mass_kg": cushion_mass,
        "cushion_weight_N": g * cushion_mass,
        "step_sizes": {"settle": dict(checkpoint.settle), "vibration": vibration},
        "wall_s": {"total": wall_s, "settle": checkpoint.settle["wall_s"]},
        "settled": {c: settled[c] for c in SENSOR_COLUMNS},
        "settled_check": {
            "contact_vertical_over_weight": settled["contact_vertical_N"] / seat.weight_N,
            "support_reaction_minus_cushion_weight_over_weight":
                (settled["reaction_y_N"] - g * cushion_mass) / seat.weight_N},
        "peaks": sensor_extremes(rows),
        "pressure_B": b_amplitude(rows, inputs["settle_time_s"], inputs["frequency_hz"],
                                  inputs["cycles"]),
        "energy": energy_check(rows),
        "history_rows": len(rows),
        "frames": len(checkpoint.frames),
        "versions": package_versions(),
    }
