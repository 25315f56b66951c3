"""Pictures of the model itself: the annotated geometry (matplotlib) and the mesh (pyvista).

Both take an optional :class:`~seatfem.scene.PaperScene` (the defaults when omitted), write a PNG
and return its path. Lengths are drawn in millimetres.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seatfem.scene import PaperScene, body_outline
from seatfem.scene.outline import bone_polygons

_MM = 1000.0
_MUSCLE, _CUSHION, _BONE = "#f2b8a2", "#a9cbe8", "#d9d4c7"


def _dimension(ax, p, q, text, offset=(0.0, 0.0), color="0.25", **kw):
    """A double-headed dimension arrow from p to q (mm) with ``text`` at its middle (+ offset)."""
    ax.annotate("", xy=q, xytext=p, arrowprops=dict(arrowstyle="<->", color=color, lw=0.9,
                                                    shrinkA=0, shrinkB=0))
    mid = (np.asarray(p) + np.asarray(q)) / 2 + np.asarray(offset)
    ax.text(*mid, text, ha="center", va="center", fontsize=8, color=color,
            bbox=dict(fc="white", ec="none", pad=0.6, alpha=0.85), **kw)


def _draw_parts(ax, scene: PaperScene) -> None:
    """Cushion, muscle outline and the two bones, in mm."""
    from matplotlib.patches import Polygon, Rectangle

    outline = body_outline(scene)
    ax.add_patch(Rectangle((scene.cushion_start_x_m * _MM, scene.cushion_bottom_y_m * _MM),
                           scene.cushion_length_m * _MM, scene.cushion_thickness_m * _MM,
                           fc=_CUSHION, ec="#2b5d8a", lw=1.2, label="cushion"))
    ax.add_patch(Polygon(outline.polygon() * _MM, fc=_MUSCLE, ec="#8a3b22", lw=1.2, label="muscle"))
    for name, poly in bone_polygons(scene).items():
        ax.add_patch(Polygon(poly * _MM, fc=_BONE, ec="0.2", lw=1.0, hatch="////",
                             label="rigid bones (IT, femur)" if name == "it" else None))


def _draw_loads_and_supports(ax, scene: PaperScene) -> None:
    """Point masses, gravity, the base motion and the condition on the upper cut."""
    g = scene.gravity_m_s2
    for (x, y), mass, name in ((scene.it_centre, scene.it_mass_kg, "IT"),
                               (scene.femur_reference_point, scene.femur_mass_kg, "femur")):
        x, y = x * _MM, y * _MM
        ax.plot(x, y, "o", ms=5, mfc="k", mec="k", zorder=5)
        ax.annotate("", xy=(x, y - 4), xytext=(x, y + 95),
                    arrowprops=dict(arrowstyle="-|>", color="#b00020", lw=2.0, mutation_scale=14))
        ax.text(x + 4, y + 82, f"{mass:g} kg on the {name}\n(m·g = {mass * g:.0f} N)",
                fontsize=8.5, color="#b00020", va="top")
    top = scene.body_top_y * _MM
    xs = np.linspace(scene.body_rear_x_m * _MM + 25, scene.knee_x * _MM - 25, 9)
    for x in xs:   # rollers on vertical guides: u_x = 0, u_y free
        ax.plot([x - 4, x - 4], [top + 3, top + 17], color="0.3", lw=1.0)
        ax.plot(x, top + 5, "o", ms=4, mfc="white", mec="0.3")
    ax.text(scene.knee_x * _MM / 2, top + 22, "upper cut: u_x = 0, free to move vertically",
            ha="center", fontsize=8.5, color="0.2")
    base = scene.cushion_bottom_y_m * _MM
    x0, x1 = scene.cushion_start_x_m * _MM, (scene.cushion_start_x_m + scene.cushion_length_m) * _MM
    ax.fill_between([x0 - 10, x1 + 10], base - 8, base, fc="none", ec="0.3", hatch="////", lw=0)
    ax.plot([x0 - 10, x1 + 10], [base, base], color="0.3", lw=1.2)
    ax.annotate("", xy=(x1 + 30, base + 18), xytext=(x1 + 30, base - 18),
                arrowprops=dict(arrowstyle="<|-|>", color="#1b7f3b", lw=1.6))
    ax.text(x1 + 38, base, f"base: u_x = 0,\nu_y = A sin 2πf(t − {scene.settle_time_s:g} s)\n"
            f"A = {scene.base_amplitude_m * _MM:g} mm, f = "
            f"{', '.join(f'{f:g}' for f in scene.frequencies_hz)} Hz"
            f" (+ {', '.join(f'{f:g}' for f in scene.extra_frequencies_hz)})",
            fontsize=8, color="#1b7f3b", va="center")
    gx, gy = scene.knee_x * _MM + 30, 230
    ax.annotate("", xy=(gx, gy - 40), xytext=(gx, gy),
                arrowprops=dict(arrowstyle="-|>", color="k", lw=1.4))
    ax.text(gx + 5, gy - 20, f"g = {g:g} m/s²", fontsize=8.5, va="center")


def _draw_sensors(ax, scene: PaperScene) -> None:
    """Sensors A, B, C on the cushion top with their ± window."""
    top = scene.cushion_top_y * _MM
    w = scene.sensor_window_m * _MM
    for name, x in scene.sensor_x.items():
        x = x * _MM
        ax.fill_between([x - w, x + w], top - 6, top, color="#6a3d9a", alpha=0.35, lw=0)
        ax.plot(x, top, marker="v", ms=8, color="#6a3d9a", zorder=6)
        ax.text(x, top - 13, name, ha="center", va="top", fontsize=10, weight="bold", color="#6a3d9a")
    x_c = scene.sensor_x["C"] * _MM
    ax.text(x_c + 2 * w, top - 15, f"pressure sensors A, B, C: max over the cushion top\n"
            f"within ±{w:g} of x_IT {scene.sensor_a_offset_m * _MM:+g}, "
            f"{scene.sensor_b_offset_m * _MM:+g}, {scene.sensor_c_offset_m * _MM:+g}",
            fontsize=7.5, color="#6a3d9a", va="top")
    ax.text(x_c + 2 * w, top + 4, f"penalty contact, μ = {scene.friction:g}: body skin (master) ↔ "
            f"cushion top (slave)", fontsize=7.5, color="0.2", va="bottom")


def _draw_dimensions(ax, scene: PaperScene) -> None:
    """Lengths that define the scene, in mm."""
    o = body_outline(scene)
    rear, knee = scene.body_rear_x_m * _MM, scene.knee_x * _MM
    top, low = scene.body_top_y * _MM, scene.skin_lowest_y * _MM
    ctop, cbot = scene.cushion_top_y * _MM, scene.cushion_bottom_y_m * _MM
    xit, yit = (v * _MM for v in scene.it_centre)
    _dimension(ax, (rear, top + 38), (knee, top + 38), f"body length {scene.body_length_m * _MM:g}")
    x_end = (scene.cushion_start_x_m + scene.cushion_length_m) * _MM
    _dimension(ax, (scene.cushion_start_x_m * _MM, cbot - 28), (x_end, cbot - 28),
               f"cushion length {scene.cushion_length_m * _MM:g}")
    _dimension(ax, (rear - 40, cbot), (rear - 40, ctop), f"{scene.cushion_thickness_m * _MM:g}",
               offset=(-10, 0))
    _dimension(ax, (xit + 38, low), (xit + 38, ctop), f"gap {scene.gap_m * _MM:g}", offset=(22, 0))
    _dimension(ax, (xit, low), (xit, yit - scene.it_radius_m * _MM),
               f"{scene.it_tissue_m * _MM:g}", offset=(-9, 0))
    _dimension(ax, (knee + 12, o.knee_bottom[1] * _MM), (knee + 12, top),
               f"{scene.knee_height_m * _MM:g}", offset=(10, 0))
    ax.plot([rear - 28, xit], [low, low], ls=":", color="0.45", lw=0.8)
    _dimension(ax, (rear - 22, low), (rear - 22, top), f"{scene.buttock_height_m * _MM:g}",
               offset=(-10, 0))
    _dimension(ax, (rear, yit + 0.0), (xit, yit), f"{scene.it_x_m * _MM:g}", offset=(0, 7))
    cx, cy = o.buttock_centre * _MM
    zone = scene.it_radius_m + scene.mises_radius_m
    t = np.linspace(0, 2 * np.pi, 120)
    ax.plot(xit + zone * _MM * np.cos(t), yit + zone * _MM * np.sin(t), ls="--", color="#6a3d9a", lw=0.9)
    ax.text(xit + 24, yit - 26, f"von Mises zone:\n{scene.mises_radius_m * _MM:g} round the IT",
            fontsize=7.5, color="#6a3d9a")
    ang = np.radians(240)
    ax.plot([cx, cx + scene.buttock_radius_m * _MM * np.cos(ang)],
            [cy, cy + scene.buttock_radius_m * _MM * np.sin(ang)], ls=":", color="0.35", lw=0.9)
    end = (cx + scene.buttock_radius_m * _MM * np.cos(ang), cy + scene.buttock_radius_m * _MM * np.sin(ang))
    ax.text(end[0] - 4, end[1] + 3, f"buttock R {scene.buttock_radius_m * _MM:g}", fontsize=8,
            color="0.25", ha="right", va="bottom")
    ax.annotate(f"IT: r = {scene.it_radius_m * _MM:g}", xy=(xit + 7, yit + 7), xytext=(xit + 25, yit + 32),
                fontsize=8, arrowprops=dict(arrowstyle="-", color="0.3", lw=0.7))
    (fx0, fy0), (fx1, fy1) = scene.femur_axis
    ax.text((fx0 + fx1) / 2 * _MM + 15, (fy0 + fy1) / 2 * _MM - 38,
            f"femur {scene.femur_start_x_m * _MM:g}–{scene.femur_end_x_m * _MM:g} from the rear, "
            f"{scene.femur_thickness_m * _MM:g} thick, axis {scene.femur_axis_height_m * _MM:g} above the skin",
            ha="center", fontsize=8, color="0.2",
            rotation=np.degrees(np.arctan2(fy1 - fy0, fx1 - fx0)))


def model_geometry_figure(path: str | Path, scene: PaperScene | None = None) -> Path:
    """Draw the scene: parts, bones, masses, supports, base motion, gap, sensors and dimensions.

    Returns the written PNG path.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scene = PaperScene() if scene is None else scene
    fig, ax = plt.subplots(figsize=(13, 6.6), dpi=150)
    _draw_parts(ax, scene)
    _draw_sensors(ax, scene)
    _draw_loads_and_supports(ax, scene)
    _draw_dimensions(ax, scene)
    ax.set_aspect("equal")
    ax.set_xlim((scene.body_rear_x_m - 0.07) * _MM, (scene.knee_x + 0.19) * _MM)
    ax.set_ylim((scene.cushion_bottom_y_m - 0.045) * _MM, (scene.body_top_y + 0.065) * _MM)
    ax.set_xlabel("x (mm), posterior → anterior")
    ax.set_ylabel("y (mm), up")
    ax.set_title(f"Seated buttock–thigh model on a cushion (plane strain, depth "
                 f"{scene.thickness_m:g} m; dimensions in mm)", fontsize=11)
    ax.legend(loc="upper right", fontsize=8, framealpha=0.95)
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, bbox_inches="tight", pad_inches=0.1)
    plt.close(fig)
    return path


def model_mesh_figure(path: str | Path, scene: PaperScene | None = None,
                      mesh_size: float | None = None, window_size: tuple[int, int] = (2000, 900)) -> Path:
    """Render the scene's mesh off-screen: parts coloured, element edges, bones drawn in grey.

    Returns the written PNG path. Raises :class:`~seatfem.viz.offscreen.RenderUnavailable` where
    the machine cannot render.
    """
    import pyvista as pv

    from seatfem.viz.offscreen import plotter

    scene = PaperScene() if scene is None else scene
    mesh = scene.build_mesh(mesh_size=mesh_size)
    grid = mesh.to_pyvista()
    sizes = scene.mesh_sizes(mesh_size)
    p = plotter(window_size)
    p.set_background("white")
    for index, (part, colour) in enumerate(zip(mesh.parts, (_CUSHION, _MUSCLE))):
        piece = grid.extract_cells(np.flatnonzero(grid.cell_data["part"] == index))
        p.add_mesh(piece, color=colour, show_edges=True, edge_color="#333333", line_width=0.6,
                   lighting=False)
    for poly in bone_polygons(scene, n=96).values():
        pts = np.column_stack([poly, np.full(len(poly), 1e-4)])
        face = pv.PolyData(pts, faces=np.concatenate([[len(pts)], np.arange(len(pts))]))
        p.add_mesh(face, color=_BONE, lighting=False)
        p.add_mesh(face.extract_feature_edges(boundary_edges=True, feature_edges=False,
                                              manifold_edges=False), color="black", line_width=2)
    markers = [(x, scene.cushion_top_y, "#6a3d9a") for x in scene.sensor_x.values()]
    markers += [(*scene.it_centre, "black"), (*scene.femur_reference_point, "black")]
    for x, y, colour in markers:
        p.add_points(np.array([[x, y, 2e-4]]), color=colour, point_size=14, render_points_as_spheres=True)
    top, (x_it, y_it), (x_f, y_f) = scene.cushion_top_y, scene.it_centre, scene.femur_reference_point
    labels = [((x, top - 0.016), f"{name}", "#6a3d9a") for name, x in scene.sensor_x.items()]
    labels += [((x_it, y_it + 0.024), f"IT, {scene.it_mass_kg:g} kg", "black"),
               ((x_f, y_f + 0.032), f"femur, {scene.femur_mass_kg:g} kg", "black")]
    for (x, y), text, colour in labels:
        p.add_point_labels(np.array([[x, y, 3e-4]]), [text], show_points=False, font_size=22, bold=True,
                           text_color=colour, shape=None, always_visible=True,
                           justification_horizontal="center")
    counts = ", ".join(f"{b.part} {b.n_cells} {b.cell_type}" for b in mesh.blocks)
    p.add_text("Seat scene mesh: cushion, muscle, rigid bones (grey) with their masses, sensors A B C",
               position="upper_edge", font_size=14, color="black")
    p.add_text(f"{mesh.n_points} nodes, {mesh.n_cells} cells ({counts}); element size "
               f"{sizes['far'] * _MM:g} mm far, {sizes['contact'] * _MM:g} mm along the contact zone, "
               f"{sizes['it'] * _MM:g} mm at the IT; worst corner-angle sine {mesh.min_corner_sines().min():.2f}",
               position="lower_edge", font_size=11, color="black")
    p.view_xy()
    p.enable_parallel_projection()
    x0, x1, y0, y1 = grid.bounds[:4]
    p.set_focus(((x0 + x1) / 2, (y0 + y1) / 2 - 0.01 * (y1 - y0), 0.0))
    p.camera.parallel_scale = 0.62 * max(y1 - y0, (x1 - x0) * window_size[1] / window_size[0])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    p.screenshot(str(path))
    p.close()
    return path
