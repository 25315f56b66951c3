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


def shared_range(frames, field: str, percentile: float = 100.0) -> tuple[float, float]:
    """Colour range ``(0, top)`` of ``field`` shared by all ``frames``, in its SI unit: ``top``
    is the ``percentile`` of all their finite values (100: the largest). A percentile below 100
    keeps a few peak cells (at the rigid IT, mesh dependent) from washing out the rest; the
    renderer draws the cells above it in the "above" colour."""
    check_range("percentile", percentile, 0.0, 100.0, low_open=True)
    values = []
    for frame in frames:
        v = (frame.cell_fields[field] if field in frame.cell_fields else
             frame.surface_fields[field] if field in frame.surface_fields else
             frame.point_field(field))
        v = np.asarray(v, dtype=float)
        values.append(v[np.isfinite(v)])
    values = np.concatenate(values) if values else np.zeros(0)
    top = float(np.percentile(values, percentile)) if values.size else 0.0
    return 0.0, top if top > 0.0 else 1.0


def gif_palette() -> np.ndarray:
    """The 256 colours (256, 3) uint8 every GIF picture is mapped to: 176 samples of the
    colour map, the fixed colours of the pictures (above-range, parts, bones, markers, sensor
    lines) and a grey ramp for text and edges. One fixed palette keeps colours steady from
    picture to picture and keeps the colour map smooth (a per-picture adaptive palette bands it
    and loses the few "above" cells)."""
    from matplotlib import colormaps
    from matplotlib.colors import to_rgb

    from seatfem.viz import fields
    from seatfem.viz.charts import SENSOR_COLOURS

    ramp = colormaps[fields.COLOUR_MAP](np.linspace(0.0, 1.0, 176))[:, :3]
    fixed = [fields.ABOVE_COLOUR, fields.BONE_COLOUR, fields.MARKER_COLOUR, "#e8e8e8",
             *fields.PART_TINT.values(), *SENSOR_COLOURS]
    fixed = np.array([to_rgb(c) for c in fixed])
    greys = np.repeat(np.linspace(0.0, 1.0, 256 - len(ramp) - len(fixed))[:, None], 3, axis=1)
    return np.round(255.0 * np.vstack([ramp, fixed, greys])).astype(np.uint8)


def _write_gif(images: np.ndarray, path: Path, fps: float) -> None:
    """``images (n, h, w, 3)`` uint8 to a looping GIF on :func:`gif_palette`, no dithering."""
    from PIL import Image

    palette = Image.new("P", (1, 1))
    palette.putpalette(gif_palette().ravel().tolist())
    pictures = [Image.fromarray(np.ascontiguousarray(im)).quantize(palette=palette,
                                                                   dither=Image.Dither.NONE)
                for im in images]
    pictures[0].save(path, save_all=True, append_images=pictures[1:], loop=0,
                     duration=int(round(1000.0 / fps)), optimize=False)


def write_animation(frames, history: PressureHistory, path: str | Path,
                    field: str = "von_mises_Pa", *, fps: float = 10.0,
                    window_size: tuple[int, int] = (1500, 500), clim: tuple[float, float] | None = None,
                    percentile: float = 99.0, **field_options) -> Path:
    """Write the animation of ``frames`` (list of FieldFrame) with ``history`` to ``path``.

    Parameters
    ----------
    path : str or Path
        ``.gif`` or ``.mp4`` (MP4 needs ``imageio-ffmpeg``).
    fps : float
        Pictures per second of the animation, in (0, 100].
    clim : (float, float), optional
        Colour range in SI units; default :func:`shared_range` of the frames at ``percentile``.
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
    clim = shared_range(frames, field, percentile) if clim is None else clim
    y_max = 1.1 * history.peak if history.peak > 0.0 else None
    images = np.stack([combined_image(frame, history, field, window_size=window_size, clim=clim,
                                      y_max=y_max, **field_options)[0] for frame in frames])
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".gif":
        _write_gif(images, path, fps)
    else:
        iio.imwrite(path, images, extension=".mp4", fps=fps, codec="libx264", macro_block_size=1)
    return path
