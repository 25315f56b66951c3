"""Off-screen pictures of a :class:`~seatfem.viz.frame.FieldFrame`: a field on the deformed mesh.

:func:`draw_field` puts one field into a (sub)plot of a pyvista plotter: the deformed mesh
``X + scale·u`` coloured by a cell field (von Mises), by a point field (displacement
magnitude, interpolated) or, for a surface field (contact pressure), drawn as a thick coloured
band along the cushion top over the lightly tinted parts; part outlines, the rigid bones in
grey, a labelled colour bar in kPa (or mm) and the title with the time. The camera is a parallel
projection looking down −z, so a point maps to a pixel by the :class:`View` it returns.
:func:`render_field` writes such a picture to a PNG.

Lighting is off: every cell shows exactly its colour-map colour, so a pixel's colour tells its
value (used by the tests to find the hottest spot).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from seatfem.errors import InputError, check_range

#: Part fill colours when the field is drawn on the surface only.
PART_TINT = {"cushion": "#dbe8f4", "muscle": "#f6ddd3"}
BONE_COLOUR = "#cfc9bb"
MARKER_COLOUR = "#5b2a86"
COLOUR_MAP = "turbo"
#: Colour of values above the colour range (when a fixed ``clim`` clips the field).
ABOVE_COLOUR = "#ff4fd8"
#: Half the visible height (m) of the zoom on the IT.
IT_ZOOM_HALF_HEIGHT_M = 0.05
_UNIT = {"_Pa": (1e-3, "kPa"), "_m": (1e3, "mm")}


@dataclass(frozen=True)
class View:
    """How the world (m) maps to the pixels of a rendered picture.

    Attributes
    ----------
    centre : tuple of float
        World point (x, y) at the middle of the viewport, m.
    half_height : float
        Half of the viewport's height in world units, m (the parallel scale).
    viewport : tuple of int
        (left column, top row, width, height) of the viewport in image pixels.
    colour_bar : tuple of int
        (left column, top row, width, height) of the colour bar's box in image pixels.
    """

    centre: tuple
    half_height: float
    viewport: tuple
    colour_bar: tuple

    def to_pixel(self, xy: np.ndarray) -> np.ndarray:
        """Image (column, row) of world points ``xy (n, 2)``, row 0 at the top; (n, 2) float.

        ``column = c0 + w/2 + (x − x_c)·s``, ``row = r0 + h/2 − (y − y_c)·s``, ``s = h/(2·half_height)``.
        """
        c0, r0, w, h = self.viewport
        s = h / (2.0 * self.half_height)
        xy = np.atleast_2d(np.asarray(xy, dtype=float))
        return np.column_stack([c0 + w / 2 + (xy[:, 0] - self.centre[0]) * s,
                                r0 + h / 2 - (xy[:, 1] - self.centre[1]) * s])

    def metres_per_pixel(self) -> float:
        return 2.0 * self.half_height / self.viewport[3]


def display_unit(name: str) -> tuple[float, str]:
    """(factor, unit) that turns field ``name``'s SI values into the displayed unit:
    ``*_Pa`` → kPa, ``*_m`` → mm, otherwise unchanged."""
    for suffix, unit in _UNIT.items():
        if name.endswith(suffix):
            return unit
    return 1.0, ""


def font_size_for(width: int, height: int) -> int:
    """Text size (points) that suits a viewport of ``width`` × ``height`` pixels:
    ``min(height/42, width/80)`` clipped to [7, 28]."""
    return int(np.clip(min(height / 42.0, width / 80.0), 7, 28))


def _white_box(text_property) -> None:
    """A translucent white box behind a text, so it reads over the field."""
    text_property.SetBackgroundColor(1.0, 1.0, 1.0)
    text_property.SetBackgroundOpacity(0.8)


def _draw_markers(p, frame, names, scale: float, font_size: int, gap: float) -> None:
    """At ``frame.marker(name, scale)`` for each name: a tick downwards starting ``gap`` (m)
    below the point, and the name under it."""
    if not names:
        return
    xy = np.array([frame.marker(name, scale) for name in names])
    z = np.full(len(xy), 6e-4)
    ends = np.stack([np.column_stack([xy[:, 0], xy[:, 1] - gap, z]),
                     np.column_stack([xy[:, 0], xy[:, 1] - 2.5 * gap, z])], axis=1).reshape(-1, 3)
    p.add_lines(ends, color=MARKER_COLOUR, width=3)
    below = np.column_stack([xy[:, 0], xy[:, 1] - 2.8 * gap, z + 1e-4])
    p.add_point_labels(below, list(names),
                       show_points=False, font_size=font_size + 4, bold=True,
                       text_color=MARKER_COLOUR, shape=None, always_visible=True,
                       justification_horizontal="center", justification_vertical="top")


def _polygon(points2: np.ndarray, z: float):
    import pyvista as pv

    pts = np.column_stack([points2, np.full(len(points2), z)])
    return pv.PolyData(pts, faces=np.concatenate([[len(pts)], np.arange(len(pts))]))


def _surface_line(frame, name: str, scale: float):
    """The surface nodes as a polyline ordered by reference x, with point data ``name``."""
    import pyvista as pv

    nodes = frame.surface_nodes
    order = np.argsort(frame.mesh.points[nodes, 0])
    xy = frame.positions(scale)[nodes[order]]
    line = pv.lines_from_points(np.column_stack([xy, np.full(len(xy), 3e-4)]))
    line.point_data[name] = np.asarray(frame.surface_fields[name], dtype=float)[order]
    return line


def _deformed_grid(frame, scale: float):
    grid = frame.mesh.to_pyvista()
    grid.points = np.column_stack([frame.positions(scale), np.zeros(frame.mesh.n_points)])
    return grid


def draw_field(p, frame, field: str = "von_mises_Pa", *, scale: float = 1.0,
               clim: tuple[float, float] | None = None, zoom_it: bool = False,
               viewport: tuple[int, int, int, int] | None = None, show_edges: bool = True,
               title: str | None = None, font_size: int | None = None,
               markers: tuple[str, ...] | None = None) -> View:
    """Draw ``field`` of ``frame`` into the active renderer of plotter ``p``.

    Parameters
    ----------
    p : pyvista.Plotter
    frame : FieldFrame
    field : str
        A key of ``frame.cell_fields``, of ``frame.surface_fields`` or ``"displacement_m"``.
    scale : float
        Deformation scale factor: the mesh is drawn at ``X + scale·u`` (1: true deformation).
    clim : (float, float), optional
        Colour range in the field's SI unit (Pa, m); default: 0 to the field's largest value.
        Give the same range to frames that must compare. Values above it are drawn in
        :data:`ABOVE_COLOUR` (and the colour bar says so).
    zoom_it : bool
        Frame the IT (``frame.marker("IT")``) and the tissue and cushion under it, ±
        :data:`IT_ZOOM_HALF_HEIGHT_M`, instead of the whole model.
    viewport : (int, int, int, int), optional
        (left, top, width, height) of this renderer in image pixels; default the whole window.
    title : str, optional
        Default ``"<field label> — <frame title>"``.
    font_size : int, optional
        Default :func:`font_size_for` the viewport.
    markers : tuple of str, optional
        Names of ``frame.markers`` to draw as labelled points; default: the sensors A, B, C
        (those present) for a surface field, none otherwise.

    Returns
    -------
    View
        The world-to-pixel mapping of this renderer.
    """
    check_range("scale", scale, 0.0)
    factor, unit = display_unit(field)
    is_cell = field in frame.cell_fields
    is_surface = field in frame.surface_fields
    if not (is_cell or is_surface or field == "displacement_m"):
        raise InputError(f"field = {field!r} is not allowed: must be 'displacement_m' or one of "
                         f"{sorted(frame.cell_fields) + sorted(frame.surface_fields)}")
    values = (frame.cell_fields[field] if is_cell else
              frame.surface_fields[field] if is_surface else frame.point_field(field))
    finite = np.asarray(values, dtype=float)[np.isfinite(values)]
    top = float(finite.max()) if finite.size else 1.0
    low, high = (0.0, top if top > 0.0 else 1.0) if clim is None else map(float, clim)
    if not high > low:
        raise InputError(f"clim = {clim} is not allowed: the upper bound must exceed the lower")
    window = tuple(int(v) for v in p.window_size)
    viewport = (0, 0, *window) if viewport is None else tuple(int(v) for v in viewport)
    label = f"{frame.label(field)} ({unit})" if unit else frame.label(field)
    font_size = font_size_for(viewport[2], viewport[3]) if font_size is None else int(font_size)
    bar = dict(title=label, n_labels=6, fmt="%.3g", color="black", vertical=False,
               width=0.5, height=0.07, position_x=0.25, position_y=0.03,
               title_font_size=font_size + 2, label_font_size=font_size)
    colouring = dict(cmap=COLOUR_MAP, clim=(low * factor, high * factor), lighting=False,
                     scalar_bar_args=bar, nan_color="#e8e8e8")
    if finite.size and finite.max() > high:
        colouring["above_color"] = ABOVE_COLOUR
        bar["above_label"] = "above"

    centre, half = _camera_frame(frame, scale, zoom_it, viewport)
    band_px = max(4, viewport[3] // 60)
    grid = _deformed_grid(frame, scale)
    if is_cell or field == "displacement_m":
        data = grid.cell_data if is_cell else grid.point_data
        data[label] = np.asarray(values, dtype=float) * factor
        p.add_mesh(grid, scalars=label, show_edges=show_edges, edge_color="#5a5a5a", line_width=0.4,
                   interpolate_before_map=True, **colouring)
    else:
        for index, part in enumerate(frame.mesh.parts):
            piece = grid.extract_cells(np.flatnonzero(grid.cell_data["part"] == index))
            p.add_mesh(piece, color=PART_TINT.get(part, "#eeeeee"), show_edges=show_edges,
                       edge_color="#b0b0b0", line_width=0.4, lighting=False)
        line = _surface_line(frame, field, scale)
        line.point_data[label] = line.point_data[field] * factor
        p.add_mesh(line, scalars=label, line_width=band_px, render_lines_as_tubes=False, **colouring)
    _draw_outlines_and_bones(p, frame, grid, scale)
    if markers is None:
        markers = tuple(m for m in ("A", "B", "C") if m in frame.markers) if is_surface else ()
    _draw_markers(p, frame, markers, scale, font_size, 2.0 * half / viewport[3] * band_px)
    name = frame.label(field)
    heading = p.add_text(title or f"{name[:1].upper()}{name[1:]} — {frame.title}",
                         position="upper_edge", font_size=font_size, color="black")
    _white_box(heading.GetTextProperty())
    for actor in p.scalar_bars.values():
        actor.SetTextPositionToPrecedeScalarBar()      # labels under the bar, the title above
        actor.SetDrawBackground(True)
        actor.GetBackgroundProperty().SetColor(1.0, 1.0, 1.0)
        actor.GetBackgroundProperty().SetOpacity(0.85)
    p.set_background("white")
    camera = p.camera
    camera.focal_point = (float(centre[0]), float(centre[1]), 0.0)
    camera.position = (float(centre[0]), float(centre[1]), 1.0)
    camera.view_up = (0.0, 1.0, 0.0)
    camera.parallel_projection = True
    camera.parallel_scale = float(half)
    camera.clipping_range = (0.5, 1.5)
    c0, r0, w, h = viewport
    colour_bar = (int(c0 + 0.25 * w) - 4, int(r0 + h * (1 - 0.03 - 0.07)) - 40, int(0.5 * w) + 8,
                  int(0.07 * h) + 44)
    return View((float(centre[0]), float(centre[1])), float(half), viewport, colour_bar)


def _camera_frame(frame, scale: float, zoom_it: bool, viewport) -> tuple[np.ndarray, float]:
    """Centre (2,) and half height (m) of the view: ± :data:`IT_ZOOM_HALF_HEIGHT_M` round a
    point 0.35 of that below the IT (so the tissue under it and the cushion top show), or the
    whole deformed model with room for the title and the colour bar."""
    if zoom_it:
        half = IT_ZOOM_HALF_HEIGHT_M
        return frame.marker("IT", scale) - np.array([0.0, 0.35 * half]), half
    points = frame.positions(scale)
    lo, hi = points.min(axis=0), points.max(axis=0)
    width, height = hi - lo
    half = 0.5 * max(height / 0.78, width / (0.96 * viewport[2] / viewport[3]))
    return np.array([(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2 - 0.05 * half]), half


def _draw_outlines_and_bones(p, frame, grid, scale: float) -> None:
    """Black outline of every part and the bones as grey polygons with a black rim."""
    for index in range(len(frame.mesh.parts)):
        piece = grid.extract_cells(np.flatnonzero(grid.cell_data["part"] == index))
        edges = piece.extract_surface(algorithm=None).extract_feature_edges(
            boundary_edges=True, feature_edges=False, manifold_edges=False, non_manifold_edges=False)
        edges.points[:, 2] = 2e-4
        p.add_mesh(edges, color="black", line_width=1.6, lighting=False)
    for polygon in frame.bone_outlines(scale).values():
        p.add_mesh(_polygon(polygon, 4e-4), color=BONE_COLOUR, lighting=False)
        ring = np.vstack([polygon, polygon[:1]])
        p.add_lines(np.column_stack([np.repeat(ring, 2, axis=0)[1:-1], np.full(2 * len(ring) - 2, 5e-4)]),
                    color="black", width=1.6)


def render_field(frame, path: str | Path, field: str = "von_mises_Pa", *,
                 window_size: tuple[int, int] = (1600, 900), **options) -> tuple[Path, View]:
    """Render ``field`` of ``frame`` off-screen to the PNG ``path``; ``options`` go to
    :func:`draw_field`. Returns ``(path, view)``.

    Raises :class:`~seatfem.viz.offscreen.RenderUnavailable` where the machine cannot render.
    """
    from seatfem.viz.offscreen import plotter

    check_range("window width", window_size[0], 16, 8192)
    check_range("window height", window_size[1], 16, 8192)
    p = plotter(window_size)
    try:
        view = draw_field(p, frame, field, **options)
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        p.screenshot(str(path))
    finally:
        p.close()
    return path, view
