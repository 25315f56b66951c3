"""The study's figures from a study directory: peak pressures (Fig. 4), pressure against
frequency (Fig. 6) and pressure at B against time (Fig. 7).

Every figure function takes a :class:`~seatfem.viz.study_runs.StudyRuns` (a study directory
read by :func:`~seatfem.viz.study_runs.load_study`), writes a PNG of the requested size and
returns a :class:`FigureResult` with the numbers it drew. A case that is missing or failed is
drawn as a gap and named in the caption.

Pressures are shown in kPa, lengths in mm, times in s.
"""

from __future__ import annotations

import math
import textwrap
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from seatfem.errors import check_range  # noqa: E402
from seatfem.study.cushions import Cushion  # noqa: E402
from seatfem.study.outputs import read_history  # noqa: E402
from seatfem.viz.study_runs import StudyRuns, fidelity_caption, missing_text  # noqa: E402

#: Line and bar colour of each cushion (the material figures use the same).
CUSHION_COLOURS = {Cushion.SAF6060: "tab:green", Cushion.ELASTIC15000: "tab:orange",
                   Cushion.ELASTIC20000: "tab:red"}
SENSORS = ("A", "B", "C")
KPA = 1e-3
DPI = 100


@dataclass
class FigureResult:
    """What a figure function wrote: the PNG, the numbers it drew (keys per figure), and the
    names of the cases it could not draw."""

    path: Path
    data: dict = field(default_factory=dict)
    missing: list = field(default_factory=list)


def new_figure(size_px: tuple[int, int]):
    """A figure of exactly ``size_px`` (width, height) pixels at :data:`DPI`, constrained layout."""
    check_range("figure width", size_px[0], 200, 8000)
    check_range("figure height", size_px[1], 150, 8000)
    return plt.figure(figsize=(size_px[0] / DPI, size_px[1] / DPI), dpi=DPI, layout="constrained")


def place_caption(fig, caption: str) -> None:
    """``caption`` wrapped at the bottom left of ``fig``; the layout leaves room for its lines."""
    width, height = fig.get_size_inches() * DPI
    text = textwrap.fill(caption, int(width / 7.4))
    room = min(0.45, (14 * (text.count("\n") + 1) + 10) / height)
    fig.get_layout_engine().set(rect=(0.0, room, 1.0, 1.0 - room))
    fig.text(0.008, 0.008, text, ha="left", va="bottom", fontsize=9)


def save(fig, path: str | Path, caption: str = "") -> Path:
    """Write ``fig`` to ``path`` (PNG of its exact pixel size), with :func:`place_caption`
    ``caption`` when given, and close it."""
    if caption:
        place_caption(fig, caption)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def vibration_max_kpa(summary: dict, sensor: str) -> float:
    """Largest pressure at ``sensor`` (A, B, C) over the vibration step, kPa."""
    return KPA * summary["peaks"]["vibration"][f"pressure_{sensor}_Pa"]["max"]


def max_pressure_bars(study: StudyRuns, path: str | Path, frequency_hz: float = 20.0,
                      size_px: tuple[int, int] = (1000, 600)) -> FigureResult:
    """Fig. 4: the largest contact pressure at A, B and C during the vibration, one bar per
    cushion in each sensor's group; a black tick in each bar marks the settled pressure.

    ``data["max_kPa"][cushion.value]`` and ``data["settled_kPa"][...]`` are (3,) arrays (A, B,
    C; NaN for a missing case); ``data["bar_heights_kPa"]`` the heights of the drawn bars.
    """
    cushions = tuple(Cushion)
    fig = new_figure(size_px)
    ax = fig.add_subplot()
    width = 0.8 / len(cushions)
    peaks, settled, heights, drawn = {}, {}, {}, []
    for i, cushion in enumerate(cushions):
        case = study.get(cushion, frequency_hz)
        x = np.arange(len(SENSORS)) + (i - (len(cushions) - 1) / 2) * width
        if case is None:
            peaks[cushion.value] = settled[cushion.value] = np.full(len(SENSORS), np.nan)
            continue
        drawn.append(case)
        peaks[cushion.value] = np.array([vibration_max_kpa(case.summary, s) for s in SENSORS])
        settled[cushion.value] = np.array([KPA * case.summary["settled"][f"pressure_{s}_Pa"]
                                           for s in SENSORS])
        bars = ax.bar(x, peaks[cushion.value], width * 0.92, color=CUSHION_COLOURS[cushion],
                      label=cushion.label)
        heights[cushion.value] = np.array([bar.get_height() for bar in bars])
        ax.bar_label(bars, fmt="%.2f", fontsize=8, padding=2)
        ax.hlines(settled[cushion.value], x - 0.4 * width, x + 0.4 * width, color="black", lw=1.5,
                  label="settled level" if len(drawn) == 1 else None)
    missing = study.missing(cushions, [frequency_hz])
    ax.set_xticks(np.arange(len(SENSORS)), [f"{s}" for s in SENSORS])
    ax.set_xlabel("sensor on the cushion top (B under the IT, A 50 mm behind, C 200 mm ahead)")
    ax.set_ylabel("max contact pressure during the vibration (kPa)")
    ax.set_title(f"Maximum contact pressure at A, B, C, {frequency_hz:g} Hz base vibration")
    ax.legend(loc="upper right")
    ax.margins(y=0.12)
    ax.grid(axis="y", alpha=0.3)
    caption = fidelity_caption(drawn) + missing_text(missing)
    return FigureResult(save(fig, path, caption), {"max_kPa": peaks, "settled_kPa": settled,
                                                   "bar_heights_kPa": heights}, missing)


def max_pressure_vs_frequency(study: StudyRuns, path: str | Path, frequencies=None,
                              size_px: tuple[int, int] = (1400, 560)) -> FigureResult:
    """Fig. 6: against frequency (log axis), per cushion: (a) the largest pressure at B during
    the vibration, (b) the largest of A, B, C, (c) the amplitude of B over the last cycles
    (half its peak-to-peak). Missing cases leave gaps in the lines.

    ``data[key][cushion.value]`` is an (n_f,) array for key ``"B_max_kPa"``, ``"ABC_max_kPa"``,
    ``"B_amplitude_kPa"``; ``data["frequencies_hz"]`` the (n_f,) frequencies.
    """
    frequencies = _frequencies(study, frequencies)
    cushions = tuple(Cushion)
    fig = new_figure(size_px)
    axes = fig.subplots(1, 3)
    keys = ("B_max_kPa", "ABC_max_kPa", "B_amplitude_kPa")
    titles = ("(a) max pressure at B", "(b) max pressure over A, B, C",
              "(c) amplitude of the pressure at B")
    data: dict = {"frequencies_hz": np.array(frequencies)}
    drawn = []
    for key in keys:
        data[key] = {}
    for cushion in cushions:
        cases = [study.get(cushion, f) for f in frequencies]
        drawn.extend(c for c in cases if c is not None)
        data["B_max_kPa"][cushion.value] = np.array(
            [vibration_max_kpa(c.summary, "B") if c else np.nan for c in cases])
        data["ABC_max_kPa"][cushion.value] = np.array(
            [max(vibration_max_kpa(c.summary, s) for s in SENSORS) if c else np.nan for c in cases])
        data["B_amplitude_kPa"][cushion.value] = np.array(
            [KPA * (c.summary["pressure_B"]["amplitude_Pa"] or np.nan) if c else np.nan
             for c in cases])
        for ax, key in zip(axes, keys):
            ax.plot(frequencies, data[key][cushion.value], "o-", color=CUSHION_COLOURS[cushion],
                    label=cushion.label)
    for ax, title in zip(axes, titles):
        ax.set_xscale("log")
        ax.set_xlabel("base vibration frequency (Hz)")
        ax.set_ylabel("contact pressure (kPa)")
        ax.set_title(title)
        ax.grid(alpha=0.3, which="both")
        ax.set_xticks(frequencies, [f"{f:g}" for f in frequencies])
        ax.minorticks_off()
        ax.set_ylim(bottom=0.0)
    axes[0].legend()
    missing = study.missing(cushions, frequencies)
    n_cycles = sorted({c.summary["pressure_B"]["n_cycles"] for c in drawn})
    caption = (f"Maxima over the whole vibration step; amplitude = half the peak-to-peak over "
               f"the last {' or '.join(map(str, n_cycles))} cycle(s). " + fidelity_caption(drawn)
               + missing_text(missing))
    return FigureResult(save(fig, path, caption), data, missing)


def _frequencies(study: StudyRuns, frequencies) -> tuple[float, ...]:
    """The given frequencies, or the study's paper frequencies and every frequency it ran."""
    if frequencies is None:
        from seatfem.study.cases import STUDY_FREQUENCIES_HZ
        return tuple(sorted(set(STUDY_FREQUENCIES_HZ) | set(study.frequencies)))
    return tuple(float(f) for f in frequencies)


def pressure_b_time(study: StudyRuns, path: str | Path, frequencies=None, last_cycles: int = 3,
                    size_px: tuple[int, int] = (1500, 900)) -> FigureResult:
    """Fig. 7: the contact pressure at B against time over the last ``last_cycles`` cycles of
    the vibration, one panel per frequency (a, b, …), the three cushions in each; a dashed line
    marks each cushion's settled pressure. A panel without a case says so.

    ``data[(cushion.value, f)]`` is ``(t (n,), p_B (n,) kPa)`` (t in s since the vibration
    started).
    """
    check_range("last_cycles", last_cycles, 1)
    frequencies = _frequencies(study, frequencies)
    n_cols = min(3, len(frequencies))
    n_rows = math.ceil(len(frequencies) / n_cols)
    fig = new_figure(size_px)
    axes = np.atleast_1d(fig.subplots(n_rows, n_cols, squeeze=False)).ravel()
    data, drawn = {}, []
    for k, (ax, f) in enumerate(zip(axes, frequencies)):
        absent = []
        for cushion in Cushion:
            case = study.get(cushion, f)
            if case is None:
                absent.append(cushion.label)
                continue
            drawn.append(case)
            h = read_history(case.directory / "history.csv")
            start = case.summary["inputs"]["settle_time_s"]
            cycles = case.summary["inputs"]["cycles"]
            t = h["time_s"] - start
            keep = (h["step"] != "settle") & (t >= (cycles - min(last_cycles, cycles)) / f - 1e-9 / f)
            data[(cushion.value, f)] = (t[keep], KPA * h["pressure_B_Pa"][keep])
            colour = CUSHION_COLOURS[cushion]
            ax.plot(t[keep], KPA * h["pressure_B_Pa"][keep], "-", color=colour, lw=1.4,
                    label=cushion.label)
            ax.axhline(KPA * case.summary["settled"]["pressure_B_Pa"], color=colour, ls="--",
                       lw=0.9, alpha=0.8)
        if len(absent) == len(Cushion):
            ax.text(0.5, 0.5, f"no finished case at {f:g} Hz", transform=ax.transAxes,
                    ha="center", va="center", color="0.4")
            ax.set_xticks([])
            ax.set_yticks([])
        elif absent:
            ax.text(0.02, 0.02, "not run: " + ", ".join(absent), transform=ax.transAxes,
                    fontsize=8, color="0.4")
        ax.set_title(f"({chr(ord('a') + k)}) {f:g} Hz")
        ax.set_xlabel("time since the vibration started (s)")
        ax.set_ylabel("contact pressure at B (kPa)")
        ax.grid(alpha=0.3)
    for ax in axes[len(frequencies):]:
        ax.set_visible(False)
    handles = [plt.Line2D([], [], color=CUSHION_COLOURS[c], label=c.label) for c in Cushion]
    handles.append(plt.Line2D([], [], color="0.3", ls="--", label="settled level"))
    fig.legend(handles=handles, loc="outside upper center", ncols=len(handles))
    missing = study.missing(tuple(Cushion), frequencies)
    caption = (f"Contact pressure at B (under the IT) over the last {last_cycles} cycles of "
               "base motion (fewer when the run had fewer). " + fidelity_caption(drawn)
               + missing_text(missing))
    return FigureResult(save(fig, path, caption), data, missing)
