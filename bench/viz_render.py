"""Off-screen render times of the field pictures, the chart, the combined frame and one GIF.

    python bench/viz_render.py [--mesh-size M] [--repeats N]

Settles the SAF 6060 scene once (not timed), then times, as the median of ``--repeats`` runs in
one process (after one warm-up render, which pays VTK's and the GL probe's start-up):
the von Mises picture 1600×900, the same with the IT zoom, contact pressure, the pressure chart
alone 1000×600, the combined field + chart frame 1800×600, and the frames of a 20 Hz cycle
recorded (12 frames) and written to a GIF 1500×500 (per frame). The last line is one JSON
object with the figures.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import warnings
from pathlib import Path

from seatfem.study import build_seat_model
from seatfem.study.settle import settle
from seatfem.viz.animation import write_animation
from seatfem.viz.charts import render_combined, render_pressure_chart
from seatfem.viz.cycle import record_cycle
from seatfem.viz.fields import render_field
from seatfem.viz.frame import seat_frame
from timing import median_seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mesh-size", type=float, default=None)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    seat = build_seat_model(cushion="saf6060", mesh_size=args.mesh_size, frequency_hz=20.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        settled = settle(seat)
    frame = seat_frame(seat, settled)
    frames, history = record_cycle(seat, settled, frames_per_cycle=12)
    out = Path(tempfile.mkdtemp())
    render_field(frame, out / "warm.png", window_size=(320, 200))
    r = args.repeats
    figures = {
        "cells": seat.mesh.n_cells,
        "mises_1600x900_s": median_seconds(lambda: render_field(frame, out / "m.png"), r),
        "mises_zoom_1600x900_s": median_seconds(lambda: render_field(frame, out / "z.png", zoom_it=True), r),
        "pressure_1600x900_s": median_seconds(
            lambda: render_field(frame, out / "p.png", "contact_pressure_Pa"), r),
        "chart_1000x600_s": median_seconds(
            lambda: render_pressure_chart(history, out / "c.png", cursor_time=frames[3].time), r),
        "combined_1800x600_s": median_seconds(lambda: render_combined(frames[3], history, out / "b.png"), r),
    }
    gif = median_seconds(lambda: write_animation(frames, history, out / "a.gif"), max(1, r // 2))
    figures["gif_1500x500_s_per_frame"] = gif / len(frames)
    figures["gif_frames"] = len(frames)
    figures["gif_bytes"] = (out / "a.gif").stat().st_size
    for name, value in figures.items():
        print(f"{name:28s} {value:.3g}" if isinstance(value, float) else f"{name:28s} {value}")
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
