"""Speed-versus-accuracy charts from the measured results in ``bench/results/``.

* :func:`error_cost_figure` — per frequency (and for the settle) one chart with a panel per
  cushion that has data: relative error against cost (CPU time), log–log, every measured point
  with its Pareto front, the accuracy target, the reference's uncertainty and the point
  ``choose_fidelity`` picks (``speed_accuracy_<case>.png``; the panels:
  :mod:`seatfem.viz.speed_accuracy_panels`);
* :func:`explicit_cost_figure` — the explicit increment's cost per element-cycle and per
  increment against the element count (``explicit_cost.png``);
* :func:`run_cost_figure` — CPU time of one vibration cycle (and of the settle) against the
  mesh size, explicit and HHT, every cushion, with the fitted exponents (``run_cost.png``);
* :func:`speed_accuracy_figures` — all of them, from the committed JSON (no run is repeated).

``speed_accuracy.json`` holds one entry per cushion under ``"cushions"`` (``references``,
``points``, ``fronts``, ``fits``, ``goals``, each keyed by case: ``"settle"``, ``"1"``, ``"10"``,
``"20"``, ``"50"``). Each chart's caption names the bench command that measured its data.
"""

from __future__ import annotations

import json
import re
import statistics
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.ticker import FuncFormatter, NullFormatter  # noqa: E402

from seatfem.study.cushions import Cushion  # noqa: E402
from seatfem.viz.speed_accuracy_panels import (ERROR_FLOOR, CushionPanel, draw_panel,  # noqa: E402
                                               legend_handles, plotted)
from seatfem.viz.study_figures import CUSHION_COLOURS, new_figure, save  # noqa: E402

#: Where the bench scripts keep their measured results (in the source tree).
RESULTS_DIR = Path(__file__).resolve().parents[2] / "bench" / "results"
#: Pixel size of every chart: (width, height).
SIZE_PX = (1200, 800)
SPEED_ACCURACY_COMMAND = ("python bench/speed_accuracy_reference.py --set all --cushion all && "
                          "python bench/speed_accuracy.py")
THROUGHPUT_COMMAND = "taskset -c 1 python bench/explicit_throughput.py --repeats 5"
#: Per case of ``speed_accuracy.json``: its file name, title, plotted figure and what that is.
CASES = {"settle": ("settle", "the settle (15 s)", "settled_pressure_B_Pa",
                    "settled pressure at B"),
         "1": ("1hz", "1 Hz", "steady_amplitude_B_Pa", "B amplitude"),
         "10": ("10hz", "10 Hz", "steady_amplitude_B_Pa", "B amplitude"),
         "20": ("20hz", "20 Hz", "steady_amplitude_B_Pa", "B amplitude"),
         "50": ("50hz", "50 Hz", "steady_amplitude_B_Pa", "B amplitude")}


def case_panels(data: dict, case: str, figure: str) -> list[CushionPanel]:
    """The panels of ``case``: one per cushion (study order) with a point that has an error on
    ``figure``."""
    panels = []
    for cushion in Cushion:
        entry = data.get("cushions", {}).get(cushion.value, {})
        goal = entry.get("goals", {}).get(case) or {}
        panel = CushionPanel(cushion, entry.get("points", {}).get(case, []),
                             entry.get("fronts", {}).get(case, []),
                             entry.get("references", {}).get(case, {}).get(figure, {}), goal)
        if plotted(panel, figure):
            panels.append(panel)
    return panels


def error_cost_figure(panels: list[CushionPanel], figure: str, title: str, path: Path,
                      target: float = 0.02, caption: str = "", what: str = "",
                      settle: bool = False) -> Path:
    """Error on ``figure`` against cost (CPU s), one panel per entry of ``panels`` side by
    side on shared log–log axes (:func:`~seatfem.viz.speed_accuracy_panels.draw_panel`), one
    legend over them; the same mesh size has the same colour in every panel. ``what`` names
    the quantity on the y axis; ``settle`` marks the points as settles."""
    points = [p for panel in panels for p in plotted(panel, figure)]
    sizes = sorted({p["mesh_size_m"] for p in points})
    colours = dict(zip(sizes, plt.cm.viridis(np.linspace(0.0, 0.85, max(len(sizes), 1)))))
    fig = new_figure(SIZE_PX)
    fig.get_layout_engine().set(h_pad=0.12)   # inches: keeps the x label clear of a long caption
    grid = fig.add_gridspec(2, len(panels), height_ratios=(1, 11))
    legend_axes = fig.add_subplot(grid[0, :])          # a row of its own: the layout makes room
    legend_axes.axis("off")
    axes = [fig.add_subplot(grid[1, 0])]
    axes += [fig.add_subplot(grid[1, k], sharex=axes[0], sharey=axes[0])
             for k in range(1, len(panels))]
    for ax, panel in zip(axes, panels):
        ax.set_xscale("log")
        ax.set_yscale("log")
        draw_panel(ax, panel, figure, target, colours, settle)
    costs = [p["cost_s"] for p in points]
    top = max([target] + [p["errors"][figure] for p in points])
    axes[0].set_xlim(min(costs) / 1.4, max(costs) * 1.8)     # room for the labels on the right
    axes[0].set_ylim(ERROR_FLOOR / 1.6, top * 2.5)   # room for the pick's note
    axes[0].set_ylabel(f"relative error of the {what or figure}, %")
    for ax in axes:
        ax.set_xlabel("CPU time of the run, s")
    fig.suptitle(f"Speed versus accuracy, {title}")
    handles = legend_handles(panels, figure, target, colours, settle)
    legend_axes.legend(handles=handles, loc="center", ncols=min(len(handles), 7), fontsize=8)
    for ax in axes[1:]:
        ax.tick_params(labelleft=False)
    return save(fig, path, caption)


def _by_size(throughput: dict, key: str) -> tuple[np.ndarray, np.ndarray]:
    pairs = sorted((int(m.group(1)), v) for k, v in throughput.items()
                   if (m := re.fullmatch(rf"{key}_n(\d+)", k)))
    return np.array([n for n, _ in pairs], float), np.array([v for _, v in pairs], float)


def _cost_by_size(throughput: dict):
    """``(n, µs per element-cycle, s per increment, exponent, ranges or None, runs)`` of a
    throughput record: the medians of its ``repeat_runs`` (``{"us_per_element_cycle": {n: [one
    value per run]}}``) where it has them, with their ranges and the exponent fitted to them."""
    n, us = _by_size(throughput, "us_per_element_cycle")
    _, per_inc = _by_size(throughput, "s_per_increment")
    exponent, ranges, runs = throughput.get("growth_exponent", float("nan")), None, 1
    repeats = throughput.get("repeat_runs", {}).get("us_per_element_cycle", {})
    if repeats:
        sizes = sorted(repeats, key=int)
        n = np.array([int(k) for k in sizes], float)
        us = np.array([np.median(repeats[k]) for k in sizes])
        ranges = [min(repeats[k]) for k in sizes], [max(repeats[k]) for k in sizes]
        per_inc = 1e-6 * us * n
        exponent = float(np.polyfit(np.log(n), np.log(per_inc), 1)[0])
        runs = len(repeats[sizes[0]])
    return n, us, per_inc, exponent, ranges, runs


def explicit_cost_figure(throughput: dict, path: Path, caption: str = "") -> Path:
    """µs per element-cycle and ms per increment against the element count (log–log), with
    the 0.3 µs goal and the fitted growth exponent. Where the record has ``repeat_runs``, the
    lines are the medians of those runs (the exponent fitted to them) and a bar spans each
    size's range. A ``"float32"`` record inside (bodies with ``dtype=np.float32``) is drawn
    beside the main, float64 one."""
    fig = new_figure(SIZE_PX)
    ax = fig.add_subplot()
    twin = ax.twinx()
    records = [("float64", throughput, "tab:blue", "tab:orange")]
    if "float32" in throughput:
        records.append(("float32", throughput["float32"], "tab:green", "tab:purple"))
    for precision, record, color, inc_color in records:
        n, us, per_inc, exponent, ranges, runs = _cost_by_size(record)
        label = (f"µs per element-cycle, {precision}" if len(records) > 1 else
                 "µs per element-cycle") + (f", median of {runs} runs" if ranges else "")
        ax.loglog(n, us, "o-", color=color, label=label)
        if ranges is not None:
            ax.vlines(n, *ranges, color=color, alpha=0.3, lw=7,
                      label="the range of those runs" if record is throughput else None)
        for x, y in zip(n, us):                               # the values, readable off the plot
            ax.annotate(f"{y:.2f}", (x, y), textcoords="offset points", xytext=(6, 6),
                        color=color, fontsize=9)
        twin.loglog(n, 1e3 * per_inc, "s--", color=inc_color, label=(
            f"ms per increment{', ' + precision if len(records) > 1 else ''} (∝ n^{exponent:.2f})"))
    ax.axhline(0.3, color="tab:red", ls=":", label="goal 0.3 µs per element-cycle")
    ax.set_xlabel("elements (Quad4R, cushion + muscle, contact on)")
    ax.set_ylabel("µs per element-cycle")
    twin.set_ylabel("ms per increment")
    lines = ax.get_legend_handles_labels(), twin.get_legend_handles_labels()
    ax.legend(lines[0][0] + lines[1][0], lines[0][1] + lines[1][1], fontsize=9, loc="upper center")
    ax.set_title("Cost of one explicit central-difference increment")
    ax.grid(True, which="both", alpha=0.3)
    plain = FuncFormatter(lambda v, _: f"{v:g}")              # 0.4, not 4 × 10⁻¹
    for axis in (ax.xaxis, ax.yaxis, twin.yaxis):
        axis.set_major_formatter(plain)
        axis.set_minor_formatter(plain if axis is not ax.xaxis else NullFormatter())
    return save(fig, path, caption)


#: Per fit of ``fits``: marker, line style, legend text and the cost key.
RUN_COST_STYLES = {"explicit": ("o", "-", "explicit, one 20 Hz cycle", "cycle_cost_s"),
                   "implicit": ("s", "--", "HHT/20, one 20 Hz cycle", "cycle_cost_s"),
                   "settle": ("^", ":", "quasi-static settle", "cost_s")}


def run_cost_figure(fits: dict, path: Path, caption: str = "") -> Path:
    """CPU time of one vibration cycle (explicit at 20 Hz, HHT with 20 increments a cycle)
    and of the settle against the mesh size, with the fitted ``cost ∝ h^b``, for every
    cushion in ``fits`` (``{Cushion: {"explicit"|"implicit"|"settle": fit}}``): colour per
    cushion, marker and line style per method."""
    fig = new_figure(SIZE_PX)
    ax = fig.add_subplot()
    handles, sizes = [], set()
    for cushion, by_method in fits.items():
        colour = CUSHION_COLOURS[cushion]
        for name, (marker, line, text, key) in RUN_COST_STYLES.items():
            if name not in by_method:
                continue
            fit = by_method[name]
            h, c = np.array(fit["mesh_size_m"]), np.array(fit[key])
            sizes.update(h)
            ax.loglog(1e3 * h, c, marker, color=colour, ls="none", markeredgecolor="k")
            grid = np.geomspace(h.min(), h.max(), 20)
            ax.loglog(1e3 * grid, fit["coefficient"] * grid ** fit["exponent"], line,
                      color=colour)
            handles.append(Line2D([], [], color=colour, ls=line, marker=marker,
                                  markeredgecolor="k",
                                  label=f"{cushion.label}, {text}: ∝ h^{fit['exponent']:.2f}"))
    ax.set_xticks(sorted(1e3 * h for h in sizes), [f"{1e3 * h:g}" for h in sorted(sizes)])
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.set_xlabel("far-field mesh size h, mm")
    ax.set_ylabel("CPU time, s (one core)")
    ax.set_title("Run cost against mesh size, the paper scene on each cushion")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(handles=handles, fontsize=9)
    return save(fig, path, caption)


def _number(value) -> str:
    return f"{value:.2g}" if isinstance(value, (int, float)) else str(value)


def _sizes(sizes) -> str:
    return "/".join(f"{1e3 * h:g}" for h in sizes or []) + " mm"


def _references(panels: list[CushionPanel]) -> str:
    """``SAF 6060 1405 Pa, monotone over 8/12/20 mm, uncertainty 0.4 %; ...``."""
    return "; ".join(
        f"{p.cushion.label} {p.reference.get('value', float('nan')):.4g} Pa, "
        f"{p.reference.get('behaviour', '?')} over {_sizes(p.reference.get('sizes'))}"
        + (" + HHT step error" if "step_shift" in p.reference else "")
        + f", uncertainty {p.reference.get('uncertainty', 0.0):.1%}" for p in panels)


def _other_codes(data: dict, panels: list[CushionPanel]) -> str:
    """A sentence on the drawn points of other codes (``... @code``, marked ``*``): each code's
    median CPU-time ratio to the main code over their common control points (``code_speed``)."""
    drawn = {m.group(1) for panel in panels for p in panel.points
             if (m := re.search(r"@(\S+)", p["label"]))}
    ratios = {}
    for name, ratio in (data.get("code_speed") or {}).items():
        ratios.setdefault(name.split(":", 1)[0], []).append(ratio)
    parts = [f"{code}, " + (f"{statistics.median(ratios[code]):.2f}× the CPU time (median of "
                            f"{len(ratios[code])} control points)" if code in ratios
                            else "no control point") for code in sorted(drawn)]
    return f" *: ran on another code ({'; '.join(parts)})." if parts else ""


def case_caption(data: dict, where: str, what: str, panels: list[CushionPanel],
                 settle: bool) -> str:
    """The caption of one error-cost chart: data source, references, how the points ran."""
    runs = ("The settle of each point, its CPU time alone" if settle else
            f"{data.get('cycles', '?')} cycles a point (steady figures over the last 3)")
    return (f"{where}. References of the {what}: {_references(panels)}. "
            f"{runs}, one run each; errors below {ERROR_FLOOR:.1%} (ref.: the reference run "
            "itself, error 0) drawn at that floor; fronts over the main code's points; CPU time "
            "of one core (the wall time on an idle core)." + _mass_scaled(data, panels)
            + _other_codes(data, panels))


def _mass_scaled(data: dict, panels: list[CushionPanel]) -> str:
    """A sentence on the drawn mass-scaled points (``m×k``), if any, naming the factors the
    fidelity tables do not offer (``offered_mass_scaling`` of the record)."""
    drawn = {p.get("mass_scaling", 1.0) for panel in panels for p in panel.points} - {1.0}
    if not drawn:
        return ""
    offered = set(data.get("offered_mass_scaling", drawn))
    hidden = sorted(drawn - offered)
    return (" m×k: explicit with mass scaling (every element's step at least k times the "
            "smallest), priced by the main code's unscaled point and its ratio of increments"
            + (f"; k = {', '.join(f'{k:g}' for k in hidden)} measured, not offered to the "
               "chooser." if hidden else "."))


def speed_accuracy_figures(out: Path, quick: bool = False,
                           results_dir: Path | None = None) -> list[Path]:
    """Every speed-accuracy chart into ``out`` from ``results_dir`` (default
    :data:`RESULTS_DIR`): ``speed_accuracy.json`` and ``explicit_throughput.json``. ``quick``
    changes nothing (the data are measured already). Missing files skip their charts; a case
    no cushion has data for has no chart, a cushion without data no panel."""
    out, results = Path(out), Path(results_dir or RESULTS_DIR)
    written = []
    study = results / "speed_accuracy.json"
    if study.exists():
        data = json.loads(study.read_text())
        where = (f"Data: `{data.get('command', SPEED_ACCURACY_COMMAND)}` "
                 f"(bench/results/speed_accuracy.json, code {data.get('main_code', '?')})")
        for case, (name, title, figure, what) in CASES.items():
            panels = case_panels(data, case, figure)
            if not panels:
                continue                              # not measured, or no reference yet
            settle = case == "settle"
            caption = case_caption(data, where, what, panels, settle)
            written.append(error_cost_figure(panels, figure, title,
                                             out / f"speed_accuracy_{name}.png",
                                             data.get("target", 0.02), caption, what, settle))
        fits = {c: data["cushions"][c.value]["fits"] for c in Cushion
                if data.get("cushions", {}).get(c.value, {}).get("fits")}
        if fits:
            written.append(run_cost_figure(fits, out / "run_cost.png", where + ". CPU seconds of "
                                           "one core; fits are least squares in logs."))
    throughput = results / "explicit_throughput.json"
    if throughput.exists():
        info = json.loads(throughput.read_text())
        written.append(explicit_cost_figure(
            info, out / "explicit_cost.png",
            f"Data: `{info.get('command', THROUGHPUT_COMMAND)}` (bench/results/explicit_throughput.json, code "
            f"{info.get('code', '?')}, load average {_number(info.get('load_average_1min'))}); "
            "pure numpy, one core, median of the repeats"
            + ("; lines: the median of runs of the same code back to back, bars: their range"
               if "repeat_runs" in info else "")
            + ("; float32: the same model with single-precision bodies (Body(dtype=np.float32)), "
               "its runs alternating with the float64 ones." if "float32" in info else ".")))
    return written
