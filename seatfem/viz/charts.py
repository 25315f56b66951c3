"""Pressure–time charts in pyvista, alone or beside a field picture in one off-screen window.

:class:`PressureHistory` holds the sensor pressures against time; :func:`pressure_chart` makes
a :class:`pyvista.Chart2D` of them (kPa against s) with an optional time cursor — a dashed
vertical line and a dot on each curve at the cursor time. :func:`render_pressure_chart` writes
the chart alone; :func:`combined_image` and :func:`render_combined` draw the field of a
:class:`~seatfem.viz.frame.FieldFrame` on the left and the chart, cursor at the frame's time,
on the right, in a single plotter (one render window, two renderers).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seatfem.errors import InputError, check_range

#: Line colours of the sensors, in order (A, B, C, then more).
SENSOR_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e")
_KPA = 1e-3


@dataclass
class PressureHistory:
    """Sensor pressures against time.

    Attributes
    ----------
    time : ndarray, shape (n,)
        Times, s, increasing.
    series : dict of str to ndarray, each shape (n,)
        Pressure of each sensor, Pa, e.g. ``{"A": ..., "B": ..., "C": ...}``.
    """

    time: np.ndarray
    series: dict

    def __post_init__(self):
        self.time = np.asarray(self.time, dtype=float)
        if self.time.ndim != 1 or self.time.size < 2:
            raise InputError(f"time shape = {self.time.shape} is not allowed: must be (n,) with n >= 2")
        if np.any(np.diff(self.time) < 0.0):
            raise InputError("time is not allowed to decrease: must be sorted")
        self.series = {k: np.asarray(v, dtype=float) for k, v in self.series.items()}
        for name, values in self.series.items():
            if values.shape != self.time.shape:
                raise InputError(f"series {name!r} shape = {values.shape} is not allowed: must be "
                                 f"{self.time.shape}")

    @classmethod
    def from_readings(cls, times, readings) -> "PressureHistory":
        """From :class:`~seatfem.study.sensors.SensorReading` objects: series A, B, C."""
        return cls(np.asarray(times, dtype=float),
                   {name: np.array([getattr(r, f"pressure_{name}_Pa") for r in readings])
                    for name in "ABC"})

    def at(self, t: float) -> dict[str, float]:
        """Each series linearly interpolated at time ``t`` (s), Pa."""
        return {name: float(np.interp(t, self.time, values)) for name, values in self.series.items()}

    @property
    def peak(self) -> float:
        """Largest pressure of all series, Pa."""
        return float(max(values.max() for values in self.series.values()))


def pressure_chart(history: PressureHistory, cursor_time: float | None = None, *,
                   y_max: float | None = None, title: str = "Contact pressure at the sensors",
                   font_size: int = 12):
    """A :class:`pyvista.Chart2D` of ``history`` in kPa against time in s.

    Parameters
    ----------
    cursor_time : float, optional
        Draw the time cursor at this time (s).
    y_max : float, optional
        Upper end of the pressure axis, Pa (default 1.1 × the peak), fixed so frames compare.
    """
    import pyvista as pv

    chart = pv.Chart2D(x_label="time (s)", y_label="contact pressure (kPa)")
    top = 1.1 * history.peak if y_max is None else check_range("y_max", y_max, 0.0, low_open=True)
    top = top if top > 0.0 else 1.0
    for (name, values), colour in zip(history.series.items(), SENSOR_COLOURS * 4):
        chart.line(history.time, values * _KPA, color=colour, width=2.5, label=f"sensor {name}")
    if cursor_time is not None:
        chart.line([cursor_time, cursor_time], [0.0, top * _KPA], color="#444444", width=1.5,
                   style="--")
        for (name, value), colour in zip(history.at(cursor_time).items(), SENSOR_COLOURS * 4):
            chart.scatter([cursor_time], [value * _KPA], color=colour, size=11, style="o")
    chart.x_range = [float(history.time[0]), float(history.time[-1])]
    chart.y_range = [0.0, top * _KPA]
    chart.title = title if cursor_time is None else f"{title}, t = {cursor_time:.4f} s"
    chart.GetTitleProperties().SetFontSize(font_size + 4)
    chart.GetTitleProperties().SetColor(0.0, 0.0, 0.0)
    chart.legend_visible = True
    chart.grid = True
    chart.background_color = "white"
    for axis in (chart.x_axis, chart.y_axis):
        axis.label_size = font_size + 2
        axis.tick_label_size = font_size
    return chart


def render_pressure_chart(history: PressureHistory, path: str | Path, *,
                          window_size: tuple[int, int] = (1000, 600), cursor_time: float | None = None,
                          **options) -> Path:
    """Write :func:`pressure_chart` (``options`` go to it) to the PNG ``path``, off-screen."""
    from seatfem.viz.offscreen import plotter

    p = plotter(window_size)
    try:
        p.set_background("white")
        p.add_chart(pressure_chart(history, cursor_time, **options))
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        p.screenshot(str(path))
    finally:
        p.close()
    return path


def combined_image(frame, history: PressureHistory, field: str = "von_mises_Pa", *,
                   window_size: tuple[int, int] = (1800, 600), field_share: float = 0.6,
                   y_max: float | None = None, **field_options):
    """The field of ``frame`` on the left and the pressure chart, cursor at ``frame.time``, on the
    right, in one off-screen plotter.

    Parameters
    ----------
    field_share : float
        Fraction of the width given to the field, in (0.2, 0.9).
    field_options
        Passed to :func:`~seatfem.viz.fields.draw_field` (``scale``, ``clim``, ``zoom_it``, …).

    Returns
    -------
    image : ndarray, shape (height, width, 3), uint8
    view : View
        The world-to-pixel mapping of the field's renderer.
    """
    from seatfem.viz.fields import draw_field
    from seatfem.viz.offscreen import plotter

    check_range("field_share", field_share, 0.2, 0.9)
    width, height = window_size
    p = plotter(window_size, shape=(1, 2), col_weights=[field_share, 1.0 - field_share],
                border=False)
    try:
        p.subplot(0, 0)
        view = draw_field(p, frame, field, viewport=(0, 0, int(round(field_share * width)), height),
                          **field_options)
        p.subplot(0, 1)
        p.set_background("white")
        p.add_chart(pressure_chart(history, frame.time, y_max=y_max,
                                   font_size=int(np.clip(height / 40.0, 9, 24))))
        image = p.screenshot(return_img=True)
    finally:
        p.close()
    return np.ascontiguousarray(image[..., :3]), view


def render_combined(frame, history: PressureHistory, path: str | Path, field: str = "von_mises_Pa",
                    **options):
    """Write :func:`combined_image` to the PNG ``path``; returns ``(path, view)``."""
    from PIL import Image

    image, view = combined_image(frame, history, field, **options)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    return path, view
