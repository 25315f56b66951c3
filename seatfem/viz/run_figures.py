"""Figures of single runs: the energy account and the step size against time, and the contact
pressure along the cushion top at the settled state.

Both read what :func:`~seatfem.study.run_case` leaves in a run directory: ``history.csv`` (the
energies of the balance ``E_kin + W_int − W_ext − W_reac − E_kin(0) = error``, the step of each
output row) and the settled frame, the first of ``fields.pvd``, whose point data hold the
contact pressure on the cushion-top nodes.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from seatfem.errors import InputError
from seatfem.scene import PaperScene
from seatfem.study.cushions import Cushion
from seatfem.study.outputs import read_history
from seatfem.viz.study_fields import frame_times
from seatfem.viz.study_figures import CUSHION_COLOURS, KPA, FigureResult, new_figure, save
from seatfem.viz.study_runs import StudyCase, case_fidelity

#: (history column, legend label, colour) of the energy panel.
ENERGY_CURVES = (("kinetic_J", "kinetic energy E_kin", "tab:blue"),
                 ("internal_J", "internal work W_int", "tab:green"),
                 ("external_work_J", "external work W_ext (gravity)", "tab:purple"),
                 ("reaction_work_J", "work of the driven base W_reac", "tab:orange"))


def _summary(run_dir: Path) -> dict:
    path = Path(run_dir) / "summary.json"
    if not path.is_file():
        raise InputError(f"run_dir = {str(run_dir)!r} is not allowed: it has no summary.json")
    return json.loads(path.read_text())


def chunk_ends(t: np.ndarray, inputs: dict) -> np.ndarray:
    """Mask (n,) of the times ``t (n,)`` (s, since the vibration started) that end a chunk of
    ``1/chunks_per_cycle`` period: the increment before them is cut to land there."""
    chunk = 1.0 / (inputs["frequency_hz"] * inputs["chunks_per_cycle"])
    k = np.round(t / chunk)
    return (k > 0) & (np.abs(t - k * chunk) <= 1e-9 * chunk)


def run_energies(run_dir: str | Path, path: str | Path,
                 size_px: tuple[int, int] = (1300, 900)) -> FigureResult:
    """The energies of the run's balance (J), the balance error (J) and the time step (s, log
    axis) against the time since the vibration started.

    ``data``: ``t_s (n,)`` and each energy column ``(n,)`` of the vibration rows (the settled
    row first, where every energy is 0), ``time_step_s`` and ``chunk_end`` (n,) (bool: the
    step before that row was cut to end a chunk), ``error_fraction`` = max |error| / peak energy.
    """
    run_dir = Path(run_dir)
    summary = _summary(run_dir)
    inputs = summary["inputs"]
    h = read_history(run_dir / "history.csv")
    t = h["time_s"] - inputs["settle_time_s"]
    fig = new_figure(size_px)
    top, middle, bottom = fig.subplots(3, 1, sharex=True, height_ratios=(1.6, 0.8, 1.0))
    data = {"t_s": t}
    for column, label, colour in ENERGY_CURVES:
        data[column] = h[column]
        top.plot(t, h[column], color=colour, lw=1.3, label=label)
    top.set_ylabel("energy (J, per metre of depth)")
    top.legend(loc="upper left", fontsize=9, ncols=2)
    data["energy_error_J"] = h["energy_error_J"]
    middle.plot(t, h["energy_error_J"], color="black", lw=1.0)
    middle.axhline(0.0, color="0.6", lw=0.6)
    middle.set_ylabel("balance error (J)")
    vibration = h["step"] != "settle"
    ends = vibration & chunk_ends(t, inputs)
    plain = vibration & ~ends
    data.update(time_step_s=h["time_step_s"], chunk_end=ends)
    bottom.semilogy(t[plain], h["time_step_s"][plain], ".", ms=3, color="tab:blue",
                    label="step of the increment ending at an output")
    bottom.semilogy(t[ends], h["time_step_s"][ends], "x", ms=5, color="0.5",
                    label="last increment of a chunk (cut to land on its end)")
    bottom.set_ylabel("time step Δt (s)")
    bottom.set_xlabel("time since the vibration started (s)")
    bottom.legend(loc="lower right", fontsize=8)
    for ax in (top, middle, bottom):
        ax.grid(alpha=0.3, which="both")
    energy = summary["energy"]
    data["error_fraction"] = energy["error_fraction"]
    cushion = Cushion.parse(inputs["cushion"])
    fig.suptitle(f"Energy account and time step, {cushion.label}, {inputs['frequency_hz']:g} Hz")
    caption = (f"{case_fidelity(summary)}. Balance E_kin + W_int − W_ext − W_reac − E_kin(0) = "
               f"error; max |error| = {energy['max_abs_error_J']:.3g} J = "
               f"{energy['error_fraction']:.2g} of the peak energy {energy['peak_energy_J']:.3g} J. "
               f"Steps over the vibration: {summary['step_sizes']['vibration']['min_s']:.3g} to "
               f"{summary['step_sizes']['vibration']['max_s']:.3g} s "
               f"({summary['step_sizes']['vibration']['increments']} increments).")
    if inputs["integrator"] == "implicit":
        caption += " HHT-α (α = −0.05) damps numerically, so its balance drifts below zero."
    else:
        caption += (" The error steps where a chunk's last increment is cut short: the central-"
                    "difference balance is exact only at a constant step.")
    return FigureResult(save(fig, path, caption), data)


def settled_surface_pressure(run_dir: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Current x (k,) m, sorted, and the contact pressure (k,) Pa of the cushion-top nodes in
    the run's settled frame (the first of ``fields.pvd``)."""
    import meshio

    _, frame = frame_times(run_dir)[0]
    m = meshio.read(frame)
    pressure = np.asarray(m.point_data["contact_pressure_Pa"], dtype=float)
    nodes = np.flatnonzero(np.isfinite(pressure))
    x = np.asarray(m.points)[nodes, 0] + np.asarray(m.point_data["displacement"])[nodes, 0]
    order = np.argsort(x)
    return x[order], pressure[nodes][order]


def settled_pressure_profile(cases: list[StudyCase], path: str | Path, missing=(),
                             size_px: tuple[int, int] = (1300, 650)) -> FigureResult:
    """Contact pressure (kPa) along the cushion top (x in mm) at the settled state, the
    cushions of ``cases`` on one axes, the sensor windows A/B/C shaded and each summary's
    sensor reading marked (the largest nodal pressure in its window).

    ``data[cushion.value] = (x (k,) m, p (k,) kPa)`` and ``data[(cushion.value, sensor)] =
    (x m, p kPa)`` of the node with the largest pressure in each sensor window (what the sensor
    reads); ``missing`` names cases not drawn.
    """
    fig = new_figure(size_px)
    ax = fig.add_subplot()
    data = {}
    if not cases:
        ax.text(0.5, 0.5, "no finished case", transform=ax.transAxes, ha="center", color="0.4")
    for case in cases:
        x, p = settled_surface_pressure(case.directory)
        data[case.cushion.value] = (x, KPA * p)
        colour = CUSHION_COLOURS[case.cushion]
        ax.plot(1e3 * x, KPA * p, "-", color=colour, lw=1.5, marker=".", ms=4,
                label=case.cushion.label)
        scene = PaperScene(**case.summary["scene"])
        for name, x_s in scene.sensor_x.items():
            inside = np.flatnonzero(np.abs(x - x_s) <= scene.sensor_window_m)
            if inside.size:
                node = inside[np.argmax(p[inside])]
                data[(case.cushion.value, name)] = (x[node], KPA * p[node])
                ax.plot(1e3 * x[node], KPA * p[node], "D", color=colour, mec="black", ms=6)
    if cases:
        scene = PaperScene(**cases[0].summary["scene"])
        for name, x_s in scene.sensor_x.items():
            half = scene.sensor_window_m
            ax.axvspan(1e3 * (x_s - half), 1e3 * (x_s + half), color="0.85", zorder=0)
            ax.annotate(name, (1e3 * x_s, 1.0), xycoords=("data", "axes fraction"),
                        xytext=(0, -14), textcoords="offset points", ha="center",
                        fontweight="bold")
        ax.axvline(1e3 * scene.it_centre[0], color="0.3", ls=":", lw=1.0)
        ax.plot([], [], "D", color="white", mec="black", label="largest nodal pressure in a window (= the sensor reading)")
        ax.plot([], [], ":", color="0.3", label="IT centre (reference x)")
    ax.set_xlabel("x along the cushion top, current position (mm)")
    ax.set_ylabel("contact pressure (kPa)")
    ax.set_title("Contact pressure along the cushion top at the settled state")
    ax.set_ylim(bottom=0.0)
    ax.grid(alpha=0.3)
    if cases:
        ax.legend(loc="center right")
    meshes = sorted({f"{1e3 * c.summary['inputs']['mesh_size_m']:g} mm" for c in cases})
    caption = "Settled state, before the vibration: nodal pressures of the cushion-top nodes."
    if cases:
        caption += (f" Settled at t = {scene.settle_time_s:g} s; grey bands: the "
                    f"±{1e3 * scene.sensor_window_m:g} mm sensor windows; far-field mesh "
                    f"{', '.join(meshes)}.")
    if missing:
        caption += " Not drawn: " + ", ".join(missing) + "."
    return FigureResult(save(fig, path, caption), data, list(missing))
