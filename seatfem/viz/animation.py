"""Animations: a sequence of frames, each the field beside the pressure–time chart, to GIF or MP4.

Every picture is :func:`~seatfem.viz.charts.combined_image` of one frame (its time in the title
and at the chart's cursor) on ONE colour range and ONE pressure axis for the whole sequence, so
colours and curves compare from picture to picture. ``.gif`` is written by imageio's Pillow
plugin; ``.mp4`` needs the ``imageio-ffmpeg`` package (:func:`mp4_available`).
"""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.viz.charts import PressureHistory, combined_image

SUFFIXES = (".gif", ".mp4")


def mp4_available() -> bool:
    """Whether imageio can write MP4 here (the ``imageio-ffmpeg`` package is installed)."""
    return importlib.util.find_spec("imageio_ffmpeg") is not None


def shared_range(frames, field: str) -> tuple[float, float]:
    """Colour range (0, largest value of ``field`` over all ``frames``) in its SI unit."""
    top = 0.0
    for frame in frames:
        values = (frame.cell_fields[field] if field in frame.cell_fields else
                  frame.surface_fields[field] if field in frame.surface_fields else
                  frame.point_field(field))
        finite = np.asarray(values)[np.isfinite(values)]
        top = max(top, float(finite.max()) if finite.size else 0.0)
    return 0.0, top if top > 0.0 else 1.0


def write_animation(frames, history: PressureHistory, path: str | Path,
                    field: str = "von_mises_Pa", *, fps: float = 10.0,
                    window_size: tuple[int, int] = (1500, 500), clim: tuple[float, float] | None = None,
                    **field_options) -> Path:
    """Write the animation of ``frames`` (list of FieldFrame) with ``history`` to ``path``.

    Parameters
    ----------
    path : str or Path
        ``.gif`` or ``.mp4`` (MP4 needs ``imageio-ffmpeg``).
    fps : float
        Pictures per second of the animation, in (0, 100].
    clim : (float, float), optional
        Colour range in SI units; default :func:`shared_range` of the frames.
    field_options
        Passed to :func:`~seatfem.viz.fields.draw_field` (``scale``, ``zoom_it``, …).
    """
    import imageio.v3 as iio

    path = Path(path)
    if path.suffix not in SUFFIXES:
        raise InputError(f"path suffix = {path.suffix!r} is not allowed: must be one of {SUFFIXES}")
    if path.suffix == ".mp4" and not mp4_available():
        raise InputError("path suffix = '.mp4' is not allowed here: MP4 needs the imageio-ffmpeg "
                         "package (pip install imageio-ffmpeg); write a '.gif' instead")
    check_range("fps", fps, 0.0, 100.0, low_open=True)
    if not frames:
        raise InputError("frames = [] is not allowed: an animation needs at least one frame")
    clim = shared_range(frames, field) if clim is None else clim
    y_max = 1.1 * history.peak if history.peak > 0.0 else None
    images = np.stack([combined_image(frame, history, field, window_size=window_size, clim=clim,
                                      y_max=y_max, **field_options)[0] for frame in frames])
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".gif":
        iio.imwrite(path, images, extension=".gif", duration=1000.0 / fps, loop=0)
    else:
        iio.imwrite(path, images, extension=".mp4", fps=fps, codec="libx264", macro_block_size=1)
    return path
