"""Speed-versus-accuracy charts from the measured results in ``bench/results/``.

* :func:`error_cost_figure` — relative error against cost (CPU time), log–log, every measured point
  with its Pareto front and the accuracy target (``speed_accuracy_<case>.png``);
* :func:`explicit_cost_figure` — the explicit increment's cost per element-cycle and per
  increment against the element count (``explicit_cost.png``);
* :func:`run_cost_figure` — CPU time of one vibration cycle (and of the settle) against the
  mesh size, explicit and HHT, with the fitted exponents (``run_cost.png``);
* :func:`speed_accuracy_figures` — all of them, from the committed JSON (no run is repeated).

Each chart's caption names the bench command that measured its data.
"""

from __future__ import annotations

import json
import re
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

#: Where the bench scripts keep their measured results (in the source tree).
RESULTS_DIR = Path(__file__).resolve().parents[2] / "bench" / "results"
#: Pixel size of every chart: (width, height) at :data:`DPI`.
SIZE_PX = (1200, 800)
DPI = 100
SPEED_ACCURACY_COMMAND = ("python bench/speed_accuracy_reference.py --set all && "
                          "python bench/speed_accuracy.py")
THROUGHPUT_COMMAND = "python bench/explicit_throughput.py --repeats 3"
#: Titles and the error plotted per case of ``speed_accuracy.json``.
CASES = {"settle": ("the settle (15 s)", "settled_pressure_B_Pa", "settled pressure at B"),
         "1": ("1 Hz", "steady_amplitude_B_Pa", "B amplitude"),
         "20": ("20 Hz", "steady_amplitude_B_Pa", "B amplitude"),
         "50": ("50 Hz", "steady_amplitude_B_Pa", "B amplitude")}
_MARKERS = {"explicit": "o", "implicit": "s"}


def _figure():
    return plt.subplots(figsize=(SIZE_PX[0] / DPI, SIZE_PX[1] / DPI), dpi=DPI)


def _save(fig, path: Path, caption: str, right: float = 0.97) -> Path:
    fig.text(0.01, 0.01, textwrap.fill(caption, 150), ha="left", va="bottom", fontsize=8)
    fig.subplots_adjust(bottom=0.17, top=0.92, left=0.09, right=right)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def error_cost_figure(points: list[dict], front: list[str], figure: str, title: str,
                      path: Path, target: float = 0.02, chosen: str | None = None,
                      caption: str = "", what: str = "", uncertainty: float = 0.0) -> Path:
    """Error on ``figure`` against cost (CPU s) for ``points`` (dicts with ``label``,
    ``integrator``, ``mesh_size_m``, ``cost_s`` and ``errors``), the front (labels, cheap to
    dear) joined by a line, the target as a horizontal line, errors below 0.1 % at 0.1 %,
    ``chosen`` ringed; ``what`` names
    the quantity on the y axis; errors below the reference's ``uncertainty`` lie in a grey
    band (the reference cannot tell them apart)."""
    fig, ax = _figure()
    sizes = sorted({p["mesh_size_m"] for p in points})
    colours = dict(zip(sizes, plt.cm.viridis(np.linspace(0.0, 0.85, max(len(sizes), 1)))))
    floor = 1e-3                                   # errors below it are drawn at it (log axis)
    for p in points:
        if figure not in p["errors"]:
            continue
        ax.scatter(p["cost_s"], max(p["errors"][figure], floor), s=46,
                   marker=_MARKERS.get(p["integrator"], "^"), color=colours[p["mesh_size_m"]],
                   edgecolor="k" if p.get("element", "quad") == "quad" else "r", zorder=3)
        text = p["label"] + (" (the reference run)" if p["errors"][figure] == 0.0 else "")
        ax.annotate(text, (p["cost_s"], max(p["errors"][figure], floor)), fontsize=7,
                    xytext=(4, 3), textcoords="offset points")
    on_front = [next(p for p in points if p["label"] == name) for name in front]
    if on_front:
        ax.plot([p["cost_s"] for p in on_front],
                [max(p["errors"][figure], floor) for p in on_front], "k--", lw=1,
                label="Pareto front", zorder=2)
    if chosen is not None and any(p["label"] == chosen for p in points):
        c = next(p for p in points if p["label"] == chosen)
        ax.scatter(c["cost_s"], max(c["errors"][figure], floor), s=260, facecolor="none",
                   edgecolor="tab:red", lw=2, label=f"choose_fidelity: {chosen}", zorder=4)
    ax.axhline(target, color="tab:red", lw=1, ls=":", label=f"target {target:.0%}")
    if uncertainty > floor:
        ax.axhspan(floor / 2, uncertainty, color="0.85", zorder=0,
                   label=f"reference uncertainty {uncertainty:.1%}")
    for size in sizes:
        ax.scatter([], [], color=colours[size], marker="o", label=f"mesh {1e3 * size:g} mm")
    ax.scatter([], [], color="w", edgecolor="k", marker="o", label="explicit")
    ax.scatter([], [], color="w", edgecolor="k", marker="s", label="HHT/N: N increments a cycle")
    ax.set_xscale("log")
    ax.set_yscale("log")
    costs = [p["cost_s"] for p in points if figure in p["errors"]]
    ax.set_xlim(min(costs) / 1.3, max(costs) * 2.0)     # room for the labels on the right
    ax.set_xlabel("CPU time of the run, s (one core; the wall time on an idle core)")
    ax.set_ylabel(f"relative error of the {what or figure}")
    ax.set_title(f"Speed versus accuracy, SAF 6060, {title}")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    return _save(fig, path, caption)


def _by_size(throughput: dict, key: str) -> tuple[np.ndarray, np.ndarray]:
    pairs = sorted((int(m.group(1)), v) for k, v in throughput.items()
                   if (m := re.fullmatch(rf"{key}_n(\d+)", k)))
    return np.array([n for n, _ in pairs], float), np.array([v for _, v in pairs], float)


def explicit_cost_figure(throughput: dict, path: Path, caption: str = "") -> Path:
    """µs per element-cycle and ms per increment against the element count (log–log), with
    the 0.3 µs goal and the fitted growth exponent."""
    fig, ax = _figure()
    n, us = _by_size(throughput, "us_per_element_cycle")
    _, per_inc = _by_size(throughput, "s_per_increment")
    ax.loglog(n, us, "o-", color="tab:blue", label="µs per element-cycle")
    ax.axhline(0.3, color="tab:red", ls=":", label="goal 0.3 µs per element-cycle")
    ax.set_xlabel("elements (Quad4R, cushion + muscle, contact on)")
    ax.set_ylabel("µs per element-cycle")
    twin = ax.twinx()
    twin.loglog(n, 1e3 * per_inc, "s--", color="tab:orange",
                label=f"ms per increment (∝ n^{throughput.get('growth_exponent', float('nan')):.2f})")
    twin.set_ylabel("ms per increment")
    lines = ax.get_legend_handles_labels(), twin.get_legend_handles_labels()
    ax.legend(lines[0][0] + lines[1][0], lines[0][1] + lines[1][1], fontsize=9, loc="upper center")
    ax.set_title("Cost of one explicit central-difference increment")
    ax.grid(True, which="both", alpha=0.3)
    return _save(fig, path, caption, right=0.92)          # room for the right axis


def run_cost_figure(fits: dict, path: Path, caption: str = "") -> Path:
    """CPU time of one vibration cycle (explicit at 20 Hz, HHT with 20 increments a cycle)
    and of the settle against the mesh size, with the fitted ``cost ∝ h^b``."""
    fig, ax = _figure()
    styles = {"explicit": ("o", "tab:blue", "explicit, one 20 Hz cycle", "cycle_cost_s"),
              "implicit": ("s", "tab:orange", "HHT/20, one cycle", "cycle_cost_s"),
              "settle": ("^", "tab:green", "quasi-static settle", "cost_s")}
    for name, (marker, colour, text, key) in styles.items():
        if name not in fits:
            continue
        fit = fits[name]
        h, c = np.array(fit["mesh_size_m"]), np.array(fit[key])
        ax.loglog(1e3 * h, c, marker, color=colour, ls="none")
        grid = np.geomspace(h.min(), h.max(), 20)
        ax.loglog(1e3 * grid, fit["coefficient"] * grid ** fit["exponent"], "-", color=colour,
                  label=f"{text}: ∝ h^{fit['exponent']:.2f}")
    ax.set_xlabel("far-field mesh size h, mm")
    ax.set_ylabel("CPU time, s (one core)")
    ax.set_title("Run cost against mesh size, SAF 6060 scene")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=9)
    return _save(fig, path, caption)


def _number(value) -> str:
    return f"{value:.2g}" if isinstance(value, (int, float)) else str(value)


def _other_codes(data: dict) -> str:
    """``; @code: ...`` for the points of other codes, with their control's cost ratio."""
    speeds = data.get("code_speed") or {}
    if not speeds:
        return ""
    text = ", ".join(f"{name} took {ratio:.2f}× the CPU time of {data.get('main_code')}"
                     for name, ratio in speeds.items())
    return f" (@code: ran on that later code, red edge: Tri3; its control {text})"


def speed_accuracy_figures(out: Path, quick: bool = False,
                           results_dir: Path | None = None) -> list[Path]:
    """Every speed-accuracy chart into ``out`` from ``results_dir`` (default
    :data:`RESULTS_DIR`): ``speed_accuracy.json`` and ``explicit_throughput.json``. ``quick``
    changes nothing (the data are measured already). Missing files skip their charts."""
    out, results = Path(out), Path(results_dir or RESULTS_DIR)
    written = []
    study = results / "speed_accuracy.json"
    if study.exists():
        data = json.loads(study.read_text())
        where = f"Data: `{SPEED_ACCURACY_COMMAND}` (bench/results/speed_accuracy.json)"
        for case, (title, figure, what) in CASES.items():
            points = data["points"].get(case)
            if not points or not any(figure in p["errors"] for p in points):
                continue                              # not measured, or no reference yet
            goal = data.get("goals", {}).get("per_frequency", {}).get(case, {})
            chosen = (goal.get("chosen_measured") or {}).get("label")
            name = "settle" if case == "settle" else f"{case}hz"
            ref = data["references"][case].get(figure, {})
            caption = (f"{where}. Error of the {what} against the reference "
                       f"{ref.get('value', float('nan')):.4g} Pa ({ref.get('behaviour', '?')} over "
                       f"meshes {ref.get('sizes')}, uncertainty {ref.get('uncertainty', 0):.1%}); "
                       f"{data['cycles']} cycles per point, steady figures over the last 3; "
                       "one run per point; the front is drawn over the main code's points"
                       + _other_codes(data) + ".")
            written.append(error_cost_figure(points, data["fronts"][case], figure, title,
                                             out / f"speed_accuracy_{name}.png",
                                             data["target"], chosen, caption, what,
                                             ref.get("uncertainty", 0.0)))
        if data.get("fits"):
            written.append(run_cost_figure(data["fits"], out / "run_cost.png", where + "."))
    throughput = results / "explicit_throughput.json"
    if throughput.exists():
        info = json.loads(throughput.read_text())
        written.append(explicit_cost_figure(
            info, out / "explicit_cost.png",
            f"Data: `{THROUGHPUT_COMMAND}` (bench/results/explicit_throughput.json, code "
            f"{info.get('code', '?')}, load average {_number(info.get('load_average_1min'))}); pure "
            "numpy, one core, median of the repeats."))
    return written
