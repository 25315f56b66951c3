"""Figures of the settled scene: von Mises and contact pressure of the three cushions.

:func:`settled_field_figures` settles the scene on each cushion (quasi-static, see
:mod:`seatfem.study.settle`) and writes, all on ONE colour range per field so the cushions
compare,

* ``settled_mises_<cushion>.png`` — von Mises stress on the deformed mesh, whole scene at the
  top and the IT region enlarged below; the range ends at the 99th percentile of all cells
  (:data:`MISES_PERCENTILE`), the few cells above it are drawn in the "above" colour;
* ``settled_pressure_<cushion>.png`` — contact pressure along the cushion top.

``quick`` uses the coarse mesh (0.03 m, a few seconds per cushion) instead of the default one.
"""

from __future__ import annotations

import warnings
from pathlib import Path

#: Element size of the quick figures, m.
QUICK_MESH_SIZE_M = 0.03
WINDOW_SIZE = (1600, 1200)


def settled_frames(quick: bool) -> dict:
    """Settle the scene on every cushion: ``{Cushion: FieldFrame}`` at the end of the settle."""
    from seatfem.study import Cushion, build_seat_model
    from seatfem.study.settle import settle
    from seatfem.viz.frame import seat_frame

    frames = {}
    for cushion in Cushion:
        seat = build_seat_model(cushion=cushion, mesh_size=QUICK_MESH_SIZE_M if quick else None)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            settled = settle(seat)
        frames[cushion] = seat_frame(seat, settled, title=f"{cushion.label}, settled "
                                                          f"(t = {settled.solution.time:g} s)")
    return frames


#: The von Mises colour range ends at this percentile of the cell values of all cushions: the
#: few cells touching the rigid IT carry a mesh-dependent peak that would wash out the rest;
#: cells above it are drawn in the "above" colour.
MISES_PERCENTILE = 99.0


def _two_views(frame, path: Path, field: str, clim) -> Path:
    """Whole scene (top) and the IT region enlarged (bottom) in one off-screen picture."""
    from seatfem.viz.fields import draw_field
    from seatfem.viz.offscreen import plotter

    width, height = WINDOW_SIZE
    p = plotter(WINDOW_SIZE, shape=(2, 1), row_weights=[0.55, 0.45], border=True,
                border_color="#9a9a9a", border_width=1.0)
    try:
        p.subplot(0, 0)
        draw_field(p, frame, field, clim=clim, viewport=(0, 0, width, int(0.55 * height)))
        p.subplot(1, 0)
        draw_field(p, frame, field, clim=clim, zoom_it=True,
                   viewport=(0, int(0.55 * height), width, height - int(0.55 * height)),
                   title=f"Around the ischial tuberosity (IT), same colour scale — {frame.title}")
        path.parent.mkdir(parents=True, exist_ok=True)
        p.screenshot(str(path))
    finally:
        p.close()
    return path


def settled_field_figures(out_dir: str | Path, quick: bool = False) -> list[Path]:
    """Write the settled von Mises and contact-pressure figures of the three cushions to
    ``out_dir``; returns their paths (mises first, then pressure, cushions in
    :class:`~seatfem.study.Cushion` order)."""
    from seatfem.viz.animation import shared_range
    from seatfem.viz.fields import render_field

    out = Path(out_dir)
    frames = settled_frames(quick)
    mises_range = shared_range(frames.values(), "von_mises_Pa", MISES_PERCENTILE)
    pressure_range = shared_range(frames.values(), "contact_pressure_Pa")
    paths = [_two_views(frame, out / f"settled_mises_{cushion.value}.png", "von_mises_Pa", mises_range)
             for cushion, frame in frames.items()]
    for cushion, frame in frames.items():
        path, _ = render_field(frame, out / f"settled_pressure_{cushion.value}.png",
                               "contact_pressure_Pa", clim=pressure_range,
                               window_size=(WINDOW_SIZE[0], int(0.55 * WINDOW_SIZE[1])))
        paths.append(path)
    return paths

