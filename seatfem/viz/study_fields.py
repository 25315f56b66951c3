"""Fig. 5: von Mises stress of the three cushions at one frequency, side by side on one scale.

For each cushion the frame is the one of the LAST cycle nearest to the instant where the
pressure at B peaks in that cycle (frames are written a few times a cycle, so the nearest one is
drawn and both times are printed). A frame is read from the case's ``fields/*.vtu`` (listed with
its time in ``fields.pvd``): the deformed cells ``X + u`` are filled by their von Mises stress
with matplotlib, the rigid bones by the outline of the nodes tied to them. The top row shows the
whole scene, the bottom row the region round the ischial tuberosity (IT); all six panels share
one kPa colour range that ends at the 99th percentile of all cells, cells above it are pink.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib import colormaps
from matplotlib.cm import ScalarMappable
from matplotlib.collections import PolyCollection
from matplotlib.colors import Normalize

from seatfem.errors import InputError
from seatfem.study.cushions import Cushion
from seatfem.study.outputs import read_history
from seatfem.viz.fields import ABOVE_COLOUR, BONE_COLOUR, COLOUR_MAP, IT_ZOOM_HALF_HEIGHT_M
from seatfem.viz.settled_figures import MISES_PERCENTILE
from seatfem.viz.study_figures import KPA, FigureResult, new_figure, place_caption, save
from seatfem.viz.study_runs import StudyRuns, fidelity_caption, missing_text


@dataclass
class VtuFrame:
    """One written frame, read back.

    Attributes
    ----------
    time : float
        s.
    positions : ndarray, shape (n_points, 2)
        Current positions ``X + u``, m.
    polygons : ndarray, shape (n_cells, nodes_per_cell, 2)
        The 2D cells at their current positions, m.
    von_mises : ndarray, shape (n_cells,)
        Pa.
    bones : dict of str to ndarray, each shape (m, 2)
        Outline of the nodes tied to each rigid bone (``it``, ``femur``), m.
    """

    time: float
    positions: np.ndarray
    polygons: np.ndarray
    von_mises: np.ndarray
    bones: dict

    @property
    def it_centre(self) -> np.ndarray:
        """Centre of the IT outline (2,), m."""
        return self.bones["it"].mean(axis=0)


def frame_times(case_dir: str | Path) -> list[tuple[float, Path]]:
    """``(time s, .vtu path)`` of every frame in ``case_dir/fields.pvd``, in order."""
    root = ElementTree.parse(Path(case_dir) / "fields.pvd").getroot()
    return [(float(d.get("timestep")), Path(case_dir) / d.get("file")) for d in root.iter("DataSet")]


def read_frame(path: str | Path, time: float = math.nan) -> VtuFrame:
    """A :class:`VtuFrame` from a frame file of a run (meshio)."""
    import meshio

    m = meshio.read(path)
    positions = np.asarray(m.points)[:, :2] + np.asarray(m.point_data["displacement"])[:, :2]
    blocks = [i for i, block in enumerate(m.cells) if block.type != "line"]
    if len(blocks) != 1 or len({len(m.cells[i].data[0]) for i in blocks}) != 1:
        raise InputError(f"frame {str(path)!r} is not allowed: expected one block of 2D cells")
    cells = m.cells[blocks[0]].data
    bones = {}
    for name in ("it", "femur"):
        nodes = np.flatnonzero(np.asarray(m.point_data[f"node_set:{name}_boundary"]) == 1)
        xy = positions[nodes]
        angle = np.arctan2(*(xy - xy.mean(axis=0)).T[::-1])
        bones[name] = xy[np.argsort(angle)]
    return VtuFrame(time, positions, positions[cells],
                    np.asarray(m.cell_data["von_mises_Pa"][blocks[0]], dtype=float), bones)


def peak_frame(case) -> tuple[VtuFrame, float]:
    """The frame of ``case``'s last vibration cycle nearest to the time the pressure at B peaks
    in that cycle; returns ``(frame, peak time s)``."""
    inputs = case.summary["inputs"]
    period = 1.0 / inputs["frequency_hz"]
    end = inputs["settle_time_s"] + inputs["cycles"] * period
    h = read_history(case.directory / "history.csv")
    last = (h["step"] != "settle") & (h["time_s"] >= end - period * (1 + 1e-9))
    if not np.any(last):
        raise InputError(f"case {case.name!r} is not allowed: it has no vibration cycle")
    t_peak = float(h["time_s"][last][np.argmax(h["pressure_B_Pa"][last])])
    frames = [(t, p) for t, p in frame_times(case.directory) if t >= end - period * (1 + 1e-9)]
    if not frames:
        raise InputError(f"case {case.name!r} is not allowed: no field frame in its last cycle")
    t, path = min(frames, key=lambda tp: abs(tp[0] - t_peak))
    return read_frame(path, t), t_peak


def _draw(ax, frame: VtuFrame, norm, cmap) -> None:
    cells = PolyCollection(frame.polygons, array=KPA * frame.von_mises, cmap=cmap, norm=norm,
                           edgecolors="0.35", linewidths=0.15)
    ax.add_collection(cells)
    for outline in frame.bones.values():
        ax.fill(*outline.T, color=BONE_COLOUR, ec="black", lw=0.8, zorder=3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")


def _mm_ticks(ax) -> None:
    """Label the axes (in m) in millimetres."""
    from matplotlib.ticker import FuncFormatter

    mm = FuncFormatter(lambda v, _: f"{1e3 * v:.0f}")
    ax.xaxis.set_major_formatter(mm)
    ax.yaxis.set_major_formatter(mm)


def mises_fields(study: StudyRuns, path: str | Path, frequency_hz: float = 20.0,
                 size_px: tuple[int, int] = (1500, 820)) -> FigureResult:
    """Fig. 5: von Mises stress at the peak of the pressure at B in the last cycle, the three
    cushions side by side (top: whole scene, bottom: the IT region), one colour scale (kPa).

    ``data[cushion.value]`` holds ``frame_time_s``, ``peak_time_s``, ``mises_max_kPa``,
    ``it_centre_m`` (2,), ``hottest_cell_m`` (2,) (centroid of the largest cell value) and
    ``zoom_box_px`` (left, top, right, bottom pixel box of its IT panel in the PNG) with
    ``zoom_limits_m`` ((x0, x1), (y0, y1)); ``data["range_kPa"]`` the colour range.
    """
    cushions = tuple(Cushion)
    cases = {c: study.get(c, frequency_hz) for c in cushions}
    frames = {c: peak_frame(case) for c, case in cases.items() if case is not None}
    values = [f.von_mises[np.isfinite(f.von_mises)] for f, _ in frames.values()]
    top = float(np.percentile(np.concatenate(values), MISES_PERCENTILE)) if values else 1.0
    norm = Normalize(0.0, KPA * top)
    cmap = colormaps[COLOUR_MAP].with_extremes(over=ABOVE_COLOUR)
    fig = new_figure(size_px)
    axes = fig.subplots(2, len(cushions), height_ratios=(0.36, 1.0))
    data: dict = {"range_kPa": (0.0, KPA * top)}
    for k, cushion in enumerate(cushions):
        whole, zoom = axes[0, k], axes[1, k]
        if cushion not in frames:
            for ax in (whole, zoom):
                ax.text(0.5, 0.5, f"no finished {cushion.label} case at {frequency_hz:g} Hz",
                        transform=ax.transAxes, ha="center", va="center", color="0.4")
                ax.set_xticks([])
                ax.set_yticks([])
            whole.set_title(f"({chr(ord('a') + k)}) {cushion.label}")
            continue
        frame, t_peak = frames[cushion]
        for ax in (whole, zoom):
            _draw(ax, frame, norm, cmap)
            _mm_ticks(ax)
        lo, hi = frame.positions.min(axis=0), frame.positions.max(axis=0)
        whole.set_xlim(lo[0] - 0.01, hi[0] + 0.01)
        whole.set_ylim(lo[1] - 0.01, hi[1] + 0.01)
        centre = frame.it_centre - np.array([0.0, 0.35 * IT_ZOOM_HALF_HEIGHT_M])
        half = IT_ZOOM_HALF_HEIGHT_M
        zoom.set_xlim(centre[0] - 1.2 * half, centre[0] + 1.2 * half)
        zoom.set_ylim(centre[1] - half, centre[1] + half)
        start = cases[cushion].summary["inputs"]["settle_time_s"]
        whole.set_title(f"({chr(ord('a') + k)}) {cushion.label}, t = {frame.time - start:.4f} s "
                        f"after the settle\n(p_B peaks at {t_peak - start:.4f} s)", fontsize=10)
        zoom.set_title("around the ischial tuberosity (IT)", fontsize=10)
        hottest = int(np.nanargmax(frame.von_mises))
        data[cushion.value] = {
            "frame_time_s": frame.time, "peak_time_s": t_peak,
            "mises_max_kPa": KPA * float(np.nanmax(frame.von_mises)),
            "it_centre_m": frame.it_centre, "hottest_cell_m": frame.polygons[hottest].mean(axis=0),
            "zoom_limits_m": (zoom.get_xlim(), zoom.get_ylim())}
    bar = fig.colorbar(ScalarMappable(norm, cmap), ax=axes, orientation="horizontal",
                       extend="max", fraction=0.04, aspect=50, pad=0.02)
    bar.set_label(f"von Mises stress (kPa); pink: above the {MISES_PERCENTILE:g}th percentile "
                  "of all cells")
    fig.suptitle(f"von Mises stress at {frequency_hz:g} Hz, at the peak of the pressure under "
                 "the IT in the last cycle, one colour scale")
    missing = study.missing(cushions, [frequency_hz])
    place_caption(fig, fidelity_caption([c for c in cases.values() if c is not None])
                  + missing_text(missing))
    fig.canvas.draw()
    height = fig.get_size_inches()[1] * fig.dpi
    for k, cushion in enumerate(cushions):
        if cushion.value in data:
            box = axes[1, k].get_window_extent()
            data[cushion.value]["zoom_box_px"] = (box.x0, height - box.y1, box.x1, height - box.y0)
    return FigureResult(save(fig, path), data, missing)
