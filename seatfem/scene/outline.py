"""The body outline of the scene, as plain geometry (no gmsh), shared by the mesher and the figures.

Going counter-clockwise round the muscle region, the outline is

1. the flat upper cut, from the knee's upper corner back to the rear upper corner (x_rear, y_top);
2. the rear line, from that corner down to the point T_r where it touches the buttock arc;
3. the buttock arc, radius R centred at C = (x_IT, y_low + R), through the lowest skin point
   (x_IT, y_low) right under the IT, forward to T_f;
4. the thigh's lower skin, a straight line from T_f to the knee's lower corner (x_knee, y_top − h_knee);
5. the knee end, a vertical line up to the knee's upper corner.

Both straight lines are tangent to the arc, so the skin has no kinks. The tangent point from an
outside point P: with d = |P − C| and φ the polar angle of P − C, the two tangent points sit at
angles φ ± arccos(R/d) on the circle; the rear line takes φ + arccos(R/d) (below-left of C) and the
thigh line φ − arccos(R/d) (below-right).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from seatfem.scene.paper_scene import PaperScene


def tangent_point(centre: np.ndarray, radius: float, outside: np.ndarray, side: int) -> np.ndarray:
    """Point (2,) where a line from ``outside`` touches the circle; ``side`` = +1 or −1 picks which.

    >>> tangent_point(np.array([0.0, 0.0]), 1.0, np.array([2.0, 0.0]), -1).round(4).tolist()
    [0.5, -0.866]
    """
    d = outside - centre
    angle = np.arctan2(d[1], d[0]) + side * np.arccos(radius / np.hypot(*d))
    return centre + radius * np.array([np.cos(angle), np.sin(angle)])


@dataclass(frozen=True)
class BodyOutline:
    """Key points of the outline, each (2,) in m, counter-clockwise from the knee's upper corner."""

    knee_top: np.ndarray
    rear_top: np.ndarray
    rear_tangent: np.ndarray
    buttock_centre: np.ndarray
    buttock_radius: float
    lowest: np.ndarray
    front_tangent: np.ndarray
    knee_bottom: np.ndarray

    def lower_skin_y(self, x: np.ndarray | float) -> np.ndarray:
        """y of the lower (and rear) skin at ``x`` (any shape; clipped to the body's x range)."""
        x = np.clip(np.asarray(x, dtype=float), self.rear_top[0], self.knee_bottom[0])
        xc, yc = self.buttock_centre
        on_arc = np.sqrt(np.maximum(self.buttock_radius**2 - (x - xc) ** 2, 0.0))
        rear = np.interp(x, [self.rear_top[0], self.rear_tangent[0]],
                         [self.rear_top[1], self.rear_tangent[1]])
        thigh = np.interp(x, [self.front_tangent[0], self.knee_bottom[0]],
                          [self.front_tangent[1], self.knee_bottom[1]])
        return np.where(x < self.rear_tangent[0], rear,
                        np.where(x > self.front_tangent[0], thigh, yc - on_arc))

    def _arc_angles(self) -> tuple[float, float]:
        """Polar angles (rad) of T_r and T_f about the buttock centre, increasing along the arc."""
        a0 = float(np.arctan2(*(self.rear_tangent - self.buttock_centre)[::-1]))
        a1 = float(np.arctan2(*(self.front_tangent - self.buttock_centre)[::-1]))
        return a0, a1 + 2 * np.pi if a1 < a0 else a1

    @property
    def arc_middle(self) -> np.ndarray:
        """Point (2,) halfway along the buttock arc; the mesher splits the arc there (OCC arcs
        must span less than 180°, and two equal halves never make a curve too short to mesh)."""
        a = 0.5 * sum(self._arc_angles())
        return self.buttock_centre + self.buttock_radius * np.array([np.cos(a), np.sin(a)])

    def polygon(self, n_arc: int = 64) -> np.ndarray:
        """The closed outline sampled as a polygon (n, 2), counter-clockwise, for drawing."""
        xc, yc = self.buttock_centre
        t = np.linspace(*self._arc_angles(), n_arc)
        arc = np.column_stack([xc + self.buttock_radius * np.cos(t), yc + self.buttock_radius * np.sin(t)])
        return np.vstack([self.knee_top, self.rear_top, arc, self.knee_bottom])


def body_outline(scene: "PaperScene") -> BodyOutline:
    """The :class:`BodyOutline` of ``scene``."""
    x_rear, y_top = scene.body_rear_x_m, scene.body_top_y
    centre = np.array([scene.body_rear_x_m + scene.it_x_m, scene.skin_lowest_y + scene.buttock_radius_m])
    radius = scene.buttock_radius_m
    rear_top = np.array([x_rear, y_top])
    knee_bottom = np.array([scene.knee_x, y_top - scene.knee_height_m])
    return BodyOutline(
        knee_top=np.array([scene.knee_x, y_top]),
        rear_top=rear_top,
        rear_tangent=tangent_point(centre, radius, rear_top, +1),
        buttock_centre=centre,
        buttock_radius=radius,
        lowest=np.array([centre[0], scene.skin_lowest_y]),
        front_tangent=tangent_point(centre, radius, knee_bottom, -1),
        knee_bottom=knee_bottom,
    )


def stadium_polygon(start: np.ndarray, end: np.ndarray, thickness: float, n_cap: int = 16) -> np.ndarray:
    """A bar with semicircular ends whose tips are ``start`` and ``end`` (each (2,)), as a
    counter-clockwise polygon (2·n_cap + 2, 2) for drawing."""
    start, end = np.asarray(start, dtype=float), np.asarray(end, dtype=float)
    r = thickness / 2
    e = (end - start) / np.linalg.norm(end - start)
    heading = np.arctan2(e[1], e[0])
    front = heading + np.linspace(-np.pi / 2, np.pi / 2, n_cap + 1)
    rear = heading + np.linspace(np.pi / 2, 3 * np.pi / 2, n_cap + 1)
    c0, c1 = start + r * e, end - r * e
    return np.vstack([c1 + r * np.column_stack([np.cos(front), np.sin(front)]),
                      c0 + r * np.column_stack([np.cos(rear), np.sin(rear)])])


def bone_polygons(scene: "PaperScene", n: int = 64) -> dict[str, np.ndarray]:
    """Counter-clockwise polygons {"it", "femur"} of the two bones, each (k, 2), for drawing."""
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    it = np.asarray(scene.it_centre) + scene.it_radius_m * np.column_stack([np.cos(t), np.sin(t)])
    femur = stadium_polygon(*scene.femur_axis, scene.femur_thickness_m, n_cap=n // 4)
    return {"it": it, "femur": femur}


def exact_areas(scene: "PaperScene") -> dict[str, float]:
    """Exact areas {"cushion", "muscle"} in m², from the geometry alone.

    Muscle = outline − IT − femur, where the outline is the polygon (knee top, rear top, T_r, T_f,
    knee bottom) plus the circular segment cut off by the chord T_r T_f, R²(θ − sin θ)/2 with θ the
    arc's angle; the femur bar of length L and thickness t has area t(L − t) + πt²/4.
    """
    o = body_outline(scene)
    poly = np.array([o.knee_top, o.rear_top, o.rear_tangent, o.front_tangent, o.knee_bottom])
    x, y = poly[:, 0], poly[:, 1]
    polygon = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    a, b = o.rear_tangent - o.buttock_centre, o.front_tangent - o.buttock_centre
    theta = float(np.arccos(np.dot(a, b) / (np.linalg.norm(a) * np.linalg.norm(b))))
    segment = 0.5 * o.buttock_radius**2 * (theta - np.sin(theta))
    (x0, y0), (x1, y1) = scene.femur_axis
    length, t = float(np.hypot(x1 - x0, y1 - y0)), scene.femur_thickness_m
    femur = t * (length - t) + np.pi * t**2 / 4
    it = np.pi * scene.it_radius_m**2
    return {"cushion": scene.cushion_length_m * scene.cushion_thickness_m,
            "muscle": float(polygon + segment - it - femur)}
