"""Build the scene's geometry with gmsh's OCC kernel and mesh it.

The two parts are separate surfaces that share nothing: the cushion rectangle and the muscle
region (the outline of :mod:`seatfem.scene.outline` with the IT circle and the femur bar as holes),
so the cushion and the body get independent meshes across the initial gap. Curves are created one
by one (no boolean operations), so every curve's role is known when it is made and the same
parameters always give the same model.

Element sizes come from one background field, the minimum of two thresholds on distances:

* near the IT: size h/it_refinement up to ``mises_radius_m`` from the IT surface, growing to h over
  the next ``4·mises_radius_m``;
* along the contact zone (cushion top, body lower skin): h/contact_refinement at the curves,
  growing to h over ``contact_zone_depth_m``.

With ``element="quad"`` the triangles of the frontal mesher are recombined into quadrilaterals
(blossom, full-quad), giving an all-quad mesh.
"""

from __future__ import annotations

import threading
from typing import TYPE_CHECKING

import numpy as np

from seatfem.errors import InputError
from seatfem.mesh import Mesh, from_gmsh
from seatfem.scene.outline import body_outline
from seatfem.scene.validation import check_mesh_size

if TYPE_CHECKING:
    from seatfem.scene.paper_scene import PaperScene


def _point(xy) -> int:
    """A new OCC point at (x, y, 0); returns its tag."""
    import gmsh
    return gmsh.model.occ.addPoint(float(xy[0]), float(xy[1]), 0.0)


def _polyline(points: list[int], closed: bool = False) -> list[int]:
    """Straight OCC lines through point tags in order (back to the first if ``closed``)."""
    import gmsh
    ends = points + [points[0]] if closed else points
    return [gmsh.model.occ.addLine(a, b) for a, b in zip(ends[:-1], ends[1:])]


def _stadium(start: np.ndarray, end: np.ndarray, thickness: float) -> list[int]:
    """Curves of a bar with semicircular ends whose tips are ``start`` and ``end`` (each (2,))."""
    import gmsh
    occ = gmsh.model.occ
    r = thickness / 2
    e = (end - start) / np.linalg.norm(end - start)
    n = np.array([-e[1], e[0]])
    c0, c1 = start + r * e, end - r * e
    p = [_point(c0 - r * n), _point(c1 - r * n), _point(end), _point(c1 + r * n),
         _point(c0 + r * n), _point(start)]
    q0, q1 = _point(c0), _point(c1)
    return [occ.addLine(p[0], p[1]), occ.addCircleArc(p[1], q1, p[2]), occ.addCircleArc(p[2], q1, p[3]),
            occ.addLine(p[3], p[4]), occ.addCircleArc(p[4], q0, p[5]), occ.addCircleArc(p[5], q0, p[0])]


def add_geometry(scene: "PaperScene") -> dict[str, list[int]]:
    """Create the scene's curves and surfaces in the current gmsh model (OCC) and name them.

    Returns the curve and surface tags by role: ``"cushion"``, ``"muscle"`` (surfaces) and
    ``"cushion_top"``, ``"cushion_bottom"``, ``"cushion_rear"``, ``"cushion_front"``,
    ``"body_skin"``, ``"body_top"``, ``"it_boundary"``, ``"femur_boundary"`` (curves). Each role
    also becomes a physical group of that name.
    """
    import gmsh
    occ = gmsh.model.occ
    o = body_outline(scene)
    x0, y0 = scene.cushion_start_x_m, scene.cushion_bottom_y_m
    x1, y1 = x0 + scene.cushion_length_m, scene.cushion_top_y
    bottom, front, top, rear = _polyline([_point((x0, y0)), _point((x1, y0)), _point((x1, y1)),
                                          _point((x0, y1))], closed=True)
    cushion = occ.addPlaneSurface([occ.addCurveLoop([bottom, front, top, rear])])

    knee_top, rear_top, rear_tan = _point(o.knee_top), _point(o.rear_top), _point(o.rear_tangent)
    middle, front_tan, knee_bottom = _point(o.arc_middle), _point(o.front_tangent), _point(o.knee_bottom)
    centre = _point(o.buttock_centre)
    cut, rear_line = _polyline([knee_top, rear_top, rear_tan])
    skin = [rear_line, occ.addCircleArc(rear_tan, centre, middle),
            occ.addCircleArc(middle, centre, front_tan)] + _polyline([front_tan, knee_bottom, knee_top])
    it = [occ.addCircle(*scene.it_centre, 0.0, scene.it_radius_m)]
    femur = _stadium(*(np.asarray(p) for p in scene.femur_axis), scene.femur_thickness_m)
    loops = [occ.addCurveLoop([cut] + skin), occ.addCurveLoop(it), occ.addCurveLoop(femur)]
    muscle = occ.addPlaneSurface(loops)
    occ.synchronize()

    roles = {"cushion": [cushion], "muscle": [muscle], "cushion_top": [top],
             "cushion_bottom": [bottom], "cushion_rear": [rear], "cushion_front": [front],
             "body_skin": skin, "body_top": [cut], "it_boundary": it, "femur_boundary": femur}
    for name, tags in roles.items():
        gmsh.model.addPhysicalGroup(2 if name in ("cushion", "muscle") else 1, tags, name=name)
    return roles


def add_size_field(scene: "PaperScene", roles: dict[str, list[int]], mesh_size: float) -> None:
    """Install the background size field described in the module docstring."""
    import gmsh
    field = gmsh.model.mesh.field
    sizes = scene.mesh_sizes(mesh_size)

    def threshold(curves: list[int], size_min: float, dist_min: float, dist_max: float) -> int:
        distance = field.add("Distance")
        field.setNumbers(distance, "CurvesList", curves)
        field.setNumber(distance, "Sampling", 200)
        tag = field.add("Threshold")
        field.setNumber(tag, "InField", distance)
        field.setNumber(tag, "SizeMin", size_min)
        field.setNumber(tag, "SizeMax", sizes["far"])
        field.setNumber(tag, "DistMin", dist_min)
        field.setNumber(tag, "DistMax", dist_max)
        return tag

    r = scene.mises_radius_m
    near_it = threshold(roles["it_boundary"], sizes["it"], r, 5 * r)
    contact = threshold(roles["cushion_top"] + roles["body_skin"][:4], sizes["contact"], 0.0,
                        scene.contact_zone_depth_m)
    smallest = field.add("Min")
    field.setNumbers(smallest, "FieldsList", [near_it, contact])
    field.setAsBackgroundMesh(smallest)


def _session():
    """Open gmsh quietly (no terminal output, one thread); the caller must ``gmsh.finalize()``.

    Outside the main thread (a thread pool, a Dask worker) gmsh must not install its SIGINT
    handler: Python allows signal handlers only in the main thread."""
    import gmsh
    gmsh.initialize(readConfigFiles=False,
                    interruptible=threading.current_thread() is threading.main_thread())
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)


def geometry_areas(scene: "PaperScene") -> dict[str, float]:
    """Areas {"cushion", "muscle"} in m² of the OCC surfaces (gmsh mass properties), unmeshed."""
    import gmsh
    _session()
    try:
        gmsh.model.add("seat_scene_geometry")
        roles = add_geometry(scene)
        return {part: float(gmsh.model.occ.getMass(2, roles[part][0])) for part in ("cushion", "muscle")}
    finally:
        gmsh.finalize()


def build_mesh(scene: "PaperScene", mesh_size: float | None = None, element: str = "quad", order: int = 1) -> Mesh:
    """Mesh ``scene`` and return a validated :class:`~seatfem.mesh.Mesh`.

    Parameters
    ----------
    scene : PaperScene
    mesh_size : float, optional
        Far-field element size in m, in (0, cushion_thickness_m]; default ``scene.mesh_size_m``.
    element : {"quad", "tri"}
        All-quadrilateral (recombined) or triangular cells.
    order : {1, 2}
        Linear (quad4 / tri3) or quadratic (quad9 / tri6) cells.

    Returns
    -------
    Mesh
        Parts ``"cushion"`` and ``"muscle"``; node sets and side sets named as the curves of
        :func:`add_geometry` (side sets oriented with their part on the left).
    """
    import gmsh

    h = check_mesh_size(scene, scene.mesh_size_m if mesh_size is None else mesh_size)
    if element not in ("quad", "tri"):
        raise InputError(f"element = {element!r} is not allowed: must be 'quad' or 'tri'")
    if order not in (1, 2):
        raise InputError(f"order = {order!r} is not allowed: must be 1 or 2")
    _session()
    try:
        gmsh.model.add("seat_scene")
        roles = add_geometry(scene)
        add_size_field(scene, roles, h)
        for name, value in (("Mesh.MeshSizeFromPoints", 0), ("Mesh.MeshSizeFromCurvature", 0),
                            ("Mesh.MeshSizeExtendFromBoundary", 0), ("Mesh.Algorithm", 8 if element == "quad" else 6),
                            ("Mesh.RecombineAll", int(element == "quad")),
                            ("Mesh.RecombinationAlgorithm", 3), ("Mesh.SecondOrderIncomplete", 0)):
            gmsh.option.setNumber(name, value)
        gmsh.model.mesh.generate(2)
        if order == 2:
            gmsh.model.mesh.setOrder(2)
        try:
            mesh = from_gmsh()
        except InputError as error:
            raise InputError(f"mesh_size = {h!r} is not allowed with element='{element}': recombination "
                             f"left mixed cells ({error}); use a smaller mesh_size or element='tri'") from None
    finally:
        gmsh.finalize()
    return mesh.validate()
