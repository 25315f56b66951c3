"""One cushion's panel of a speed-versus-accuracy chart: relative error against cost, log–log.

A panel draws every measured point of one cushion at one frequency (or the settle): colour =
mesh size, marker = method (explicit, HHT with N increments a cycle, the settle), red edge =
Tri3 elements; the Pareto front joined by a dashed line; the accuracy target; a grey band up to
the reference's own uncertainty (errors inside it cannot be told apart); the point that
:func:`~seatfem.study.fidelity.choose_fidelity` picks, ringed. Only the points that differ from
the standard setting (Tri3 ``tri``, another penalty scale ``pen.×3``, another code ``*``) carry
a short text label, so that a panel a third of a chart wide stays readable.

:func:`legend_handles` gives the entries of the one legend the chart shares over its panels.
"""

from __future__ import annotations

from dataclasses import dataclass

import matplotlib

matplotlib.use("Agg")
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

from seatfem.study.cushions import Cushion  # noqa: E402

#: Errors below it (the reference run itself has error 0) are drawn at it on the log axis.
ERROR_FLOOR = 1e-3
#: Marker of the HHT points by increments a cycle; other counts get ``"P"``.
HHT_MARKERS = {10: "s", 20: "D", 40: "v", 80: "X"}
EXPLICIT_MARKER, SETTLE_MARKER, OTHER_HHT_MARKER = "o", "^", "P"
CHOSEN_RING = {"s": 260, "facecolor": "none", "edgecolor": "tab:red", "lw": 2.0}


@dataclass
class CushionPanel:
    """What one panel shows: ``points`` (dicts with ``label``, ``integrator``,
    ``mesh_size_m``, ``element``, ``increments_per_cycle``, ``cost_s`` and ``errors``
    ``{figure: relative error}``), the front (labels, cheap to dear), the reference of the
    plotted figure (``value``, ``behaviour``, ``uncertainty``, ``sizes``) and the goal entry of
    the case (``chosen``, ``chosen_measured``, ``cost_ratio``, ``chosen_meets_target``,
    ``note``; empty for the settle)."""

    cushion: Cushion
    points: list
    front: list
    reference: dict
    goal: dict

    @property
    def chosen(self) -> str | None:
        """Label of the measured point ``choose_fidelity`` picks, or None."""
        return (self.goal.get("chosen_measured") or {}).get("label")


def pick_text(goal: dict, target: float) -> str:
    """What a panel says of ``choose_fidelity``'s pick: its label, its cost against the
    cheapest point within ``target``, whether it misses the target; or, when the pick was not
    measured, the setting and the goal's note. ``""`` without a goal."""
    if goal.get("chosen_measured"):
        text = f"choose_fidelity: {goal['chosen_measured']['label']}"
        if goal.get("cost_ratio") is not None:
            text += f",\n{goal['cost_ratio']:.2f}× the cheapest offered within {target:.0%}"
        if goal.get("chosen_meets_target") is False:
            text += ",\nmisses the target"
        return text
    if goal.get("chosen"):
        c = goal["chosen"]
        method = "explicit" if c["integrator"] == "explicit" else f"HHT/{c['increments_per_cycle']}"
        return (f"choose_fidelity: {method} {1e3 * c['mesh_size_m']:g} mm\n"
                f"({goal.get('note', 'not measured')})")
    return ""


def method_marker(point: dict, settle: bool) -> str:
    """Marker of ``point``: the settle, explicit, or HHT by its increments a cycle."""
    if settle:
        return SETTLE_MARKER
    if point["integrator"] == "explicit":
        return EXPLICIT_MARKER
    return HHT_MARKERS.get(point["increments_per_cycle"], OTHER_HHT_MARKER)


def method_name(marker: str) -> str:
    """Legend text of a marker from :func:`method_marker`."""
    names = {SETTLE_MARKER: "quasi-static settle", EXPLICIT_MARKER: "explicit",
             OTHER_HHT_MARKER: "HHT, other N"}
    names.update({m: f"HHT/{n} (N increments a cycle)" if n == 10 else f"HHT/{n}"
                  for n, m in HHT_MARKERS.items()})
    return names[marker]


def _variant(point: dict) -> str:
    """What the label of ``point`` says beyond method and mesh, short: ``"tri"``, ``"pen.×3"``
    (penalty scale), ``"m×1.5"`` (mass scaling), ``*`` appended for a point of another code
    (label ``... @code``); ``""`` for the standard setting (Quad4R, penalty scale 10, no mass
    scaling, the main code)."""
    extra = point["label"].split(" mm", 1)[-1]
    words = [w for w in extra.split() if not w.startswith("@")]
    short = " ".join(w.replace("penalty", "pen.").replace("mass×", "m×") for w in words)
    return short + ("*" if "@" in extra else "")


def plotted(panel: CushionPanel, figure: str) -> list[dict]:
    """The points of ``panel`` that have an error on ``figure``."""
    return [p for p in panel.points if figure in p["errors"]]


def draw_panel(ax, panel: CushionPanel, figure: str, target: float, colours: dict,
               settle: bool) -> None:
    """Draw ``panel`` on ``ax`` (log–log axes expected): points coloured by
    ``colours[mesh_size_m]``, the front, the target, the uncertainty band and the chosen ring;
    errors below :data:`ERROR_FLOOR` at the floor."""
    points = plotted(panel, figure)

    def y(p: dict) -> float:                      # the error as drawn: at least the floor
        return max(p["errors"][figure], ERROR_FLOOR)

    for p in points:
        ax.scatter(p["cost_s"], y(p), s=40, marker=method_marker(p, settle),
                   color=colours[p["mesh_size_m"]],
                   edgecolor="k" if p.get("element", "quad") == "quad" else "tab:red",
                   linewidth=0.8 if p.get("element", "quad") == "quad" else 1.6, zorder=3)
        text = _variant(p) or ("ref." if p["errors"][figure] == 0.0 else "")
        if text:
            ax.annotate(text, (p["cost_s"], y(p)), fontsize=6.5, xytext=(4, -8),
                        textcoords="offset points", color="0.25")
    front = [p for name in panel.front for p in points if p["label"] == name]
    if front:
        ax.plot([p["cost_s"] for p in front], [y(p) for p in front], "k--", lw=1,
                zorder=2)
    for p in points:
        if p["label"] == panel.chosen:
            ax.scatter(p["cost_s"], y(p), zorder=4, **CHOSEN_RING)
    if note := pick_text(panel.goal, target):
        ax.text(0.97, 0.97, note, transform=ax.transAxes, ha="right", va="top", fontsize=8,
                color="tab:red",
                bbox={"facecolor": "white", "edgecolor": "none", "alpha": 0.8, "pad": 1.5})
    ax.axhline(target, color="tab:red", lw=1, ls=":", zorder=1)
    uncertainty = panel.reference.get("uncertainty", 0.0)
    if uncertainty > ERROR_FLOOR:
        ax.axhspan(ERROR_FLOOR / 2, uncertainty, color="0.87", zorder=0)
    ax.set_title(panel.cushion.label, fontsize=11)
    ax.grid(True, which="both", alpha=0.3)
    ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))          # seconds
    ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{100 * v:.3g} %"))
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(subs=(1.0, 2.0, 5.0)))   # 1, 2, 5, 10, 20, ...
        axis.set_minor_formatter(NullFormatter())


def legend_handles(panels: list[CushionPanel], figure: str, target: float, colours: dict,
                   settle: bool) -> list:
    """Legend entries for the chart of ``panels``: mesh colours, the methods drawn, Tri3 if
    any, the front, the target, the uncertainty band and the chosen ring."""
    points = [p for panel in panels for p in plotted(panel, figure)]
    handles = [Line2D([], [], ls="none", marker="o", color=colours[h], markeredgecolor="k",
                      label=f"mesh {1e3 * h:g} mm") for h in sorted(colours)]
    markers = {method_marker(p, settle) for p in points}
    order = [SETTLE_MARKER, EXPLICIT_MARKER, *HHT_MARKERS.values(), OTHER_HHT_MARKER]
    handles += [Line2D([], [], ls="none", marker=m, color="w", markeredgecolor="k",
                       label=method_name(m)) for m in order if m in markers]
    if any(p.get("element", "quad") != "quad" for p in points):
        handles.append(Line2D([], [], ls="none", marker="o", color="w", markeredgewidth=1.6,
                              markeredgecolor="tab:red", label="red edge: Tri3"))
    handles.append(Line2D([], [], color="k", ls="--", lw=1, label="Pareto front"))
    handles.append(Line2D([], [], color="tab:red", ls=":", lw=1, label=f"target {target:.0%}"))
    if any(p.reference.get("uncertainty", 0.0) > ERROR_FLOOR for p in panels):
        handles.append(Patch(color="0.87", label="within the reference's uncertainty"))
    if any(p.chosen for p in panels):
        handles.append(Line2D([], [], ls="none", marker="o", markersize=14,
                              markerfacecolor="none", markeredgecolor="tab:red",
                              markeredgewidth=2, label="choose_fidelity's pick"))
    return handles
