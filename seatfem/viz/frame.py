"""A result frame: what a picture of the model at one instant needs, and its ParaView files.

A :class:`FieldFrame` holds the mesh, the nodal displacement, fields per cell (von Mises stress)
and per contact node (contact pressure), the current outlines of the rigid bones and the time.
:func:`seat_frame` makes one from a :class:`~seatfem.study.SeatModel` and a solution state;
:func:`write_vtu` writes it for ParaView and :func:`write_pvd` collects a sequence of them.

Field names carry their unit (``"von_mises_Pa"``); :attr:`FieldFrame.labels` gives each one
a display name.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from seatfem.errors import InputError
from seatfem.scene.outline import bone_polygons

#: Display names of the fields :func:`seat_frame` makes.
SEAT_LABELS = {"von_mises_Pa": "von Mises stress", "contact_pressure_Pa": "contact pressure",
               "displacement_m": "displacement magnitude"}


@dataclass
class FieldFrame:
    """The model at one instant.

    Attributes
    ----------
    mesh : Mesh
        Reference mesh, points (n_points, 2) in m.
    displacement : ndarray, shape (n_points, 2)
        Nodal displacement u, m; the current positions are ``mesh.points + u``.
    cell_fields : dict of str to ndarray, each shape (n_cells,)
        Per cell, in the mesh's cell order (blocks one after another); NaN where undefined.
    surface_nodes : ndarray of int, shape (k,)
        Node ids that carry the surface fields (the cushion-top contact nodes).
    surface_fields : dict of str to ndarray, each shape (k,)
        Per surface node, e.g. ``"contact_pressure_Pa"`` (Pa, positive in compression).
    bones : dict of str to ndarray, each shape (m, 2)
        Current outline polygons of the rigid bodies, m (drawn over the mesh).
    bones_reference : dict of str to ndarray, each shape (m, 2)
        The same polygons in the reference configuration (for a magnified deformation).
    time : float
        Analysis time, s.
    title : str
        What the frame shows, e.g. ``"SAF 6060, settled"``.
    labels : dict of str to str
        Display name of each field key.
    markers : dict of str to ndarray, each shape (2, 2)
        Named points (e.g. the ``"IT"`` centre), rows: reference and current position, m.
    """

    mesh: object
    displacement: np.ndarray
    cell_fields: dict = field(default_factory=dict)
    surface_nodes: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    surface_fields: dict = field(default_factory=dict)
    bones: dict = field(default_factory=dict)
    bones_reference: dict = field(default_factory=dict)
    time: float = 0.0
    title: str = ""
    labels: dict = field(default_factory=dict)
    markers: dict = field(default_factory=dict)

    def __post_init__(self):
        n_points, n_cells = self.mesh.n_points, self.mesh.n_cells
        self.displacement = np.asarray(self.displacement, dtype=float)
        if self.displacement.shape != (n_points, 2):
            raise InputError(f"displacement shape = {self.displacement.shape} is not allowed: "
                             f"must be ({n_points}, 2)")
        for name, values in self.cell_fields.items():
            if np.shape(values) != (n_cells,):
                raise InputError(f"cell field {name!r} shape = {np.shape(values)} is not allowed: "
                                 f"must be ({n_cells},)")
        self.surface_nodes = np.asarray(self.surface_nodes, dtype=np.int64)
        for name, values in self.surface_fields.items():
            if np.shape(values) != self.surface_nodes.shape:
                raise InputError(f"surface field {name!r} shape = {np.shape(values)} is not "
                                 f"allowed: must be {self.surface_nodes.shape}")

    def positions(self, scale: float = 1.0) -> np.ndarray:
        """Positions ``X + scale·u``, (n_points, 2); ``scale = 1`` gives the current ones."""
        return self.mesh.points + scale * self.displacement

    def bone_outlines(self, scale: float = 1.0) -> dict[str, np.ndarray]:
        """Bone polygons moved by ``scale`` times their motion, each (m, 2)."""
        if scale == 1.0 or not self.bones_reference:
            return dict(self.bones)
        return {name: self.bones_reference[name] + scale * (poly - self.bones_reference[name])
                for name, poly in self.bones.items()}

    def marker(self, name: str, scale: float = 1.0) -> np.ndarray:
        """Marker ``name`` (2,) moved like the bones; InputError if absent."""
        if name not in self.markers:
            raise InputError(f"marker = {name!r} is not allowed: must be one of {sorted(self.markers)}")
        reference, current = np.asarray(self.markers[name], dtype=float)
        return reference + scale * (current - reference)

    def label(self, name: str) -> str:
        """Display name of field ``name`` (the key itself when no label is given)."""
        return self.labels.get(name, name)

    def point_field(self, name: str) -> np.ndarray:
        """Field ``name`` per mesh point, (n_points,): a surface field scattered onto its nodes
        (NaN on the other points), or ``"displacement_m"``, the magnitude |u|."""
        if name == "displacement_m":
            return np.linalg.norm(self.displacement, axis=1)
        if name not in self.surface_fields:
            raise InputError(f"field = {name!r} is not allowed: must be 'displacement_m' or one "
                             f"of the surface fields {sorted(self.surface_fields)}")
        out = np.full(self.mesh.n_points, np.nan)
        out[self.surface_nodes] = self.surface_fields[name]
        return out


def rigid_motion(seat, q: np.ndarray, body, points: np.ndarray) -> np.ndarray:
    """Reference ``points (m, 2)`` carried by rigid ``body``: ``x = X_r + u_r + R(θ)(X − X_r)``
    with ``X_r`` its reference point and ``(u_r, θ)`` its three generalised dofs in ``q``."""
    model = seat.model
    r = model.rigid_bodies.index(body)
    u_x, u_y, theta = (q[model.dofs.rigid_dof(r, c)] for c in range(3))
    centre = np.asarray(model.rigid_centre[r], dtype=float)
    c, s = np.cos(theta), np.sin(theta)
    rotation = np.array([[c, -s], [s, c]])
    return centre + np.array([u_x, u_y]) + (np.asarray(points, dtype=float) - centre) @ rotation.T


def rigid_outlines(seat, q: np.ndarray) -> dict[str, np.ndarray]:
    """The scene's bone polygons moved with their rigid bodies: ``{"it", "femur"}``, each (m, 2)."""
    polygons = bone_polygons(seat.scene, n=96)
    return {name: rigid_motion(seat, q, body, polygons[name])
            for name, body in (("it", seat.it), ("femur", seat.femur))}


def _sensor_markers(seat, top_nodes: np.ndarray, x: np.ndarray) -> dict[str, np.ndarray]:
    """Sensors A, B, C at their fixed x on the cushion top: rows (reference, current) (2, 2),
    the heights interpolated along the top nodes ordered by x."""
    reference = seat.mesh.points[top_nodes]
    ref_order, cur_order = np.argsort(reference[:, 0]), np.argsort(x[top_nodes, 0])
    out = {}
    for name, x_s in seat.scene.sensor_x.items():
        y_ref = np.interp(x_s, *reference[ref_order].T)
        y_cur = np.interp(x_s, *x[top_nodes][cur_order].T)
        out[name] = np.array([[x_s, y_ref], [x_s, y_cur]])
    return out


def seat_frame(seat, state, title: str = "") -> FieldFrame:
    """A frame of the seat scene at ``state``.

    Parameters
    ----------
    seat : SeatModel
    state : SolutionState or SettledState
        ``q (n_dof,)`` and the model state of the last force call at ``q`` (a SettledState's
        ``solution`` is used).
    title : str
        Default: the cushion's name and the time.

    Returns
    -------
    FieldFrame
        Cell field ``"von_mises_Pa"`` (both bodies, from ``Body.von_mises``), surface field
        ``"contact_pressure_Pa"`` on the cushion-top nodes (from ``contact.report``), the bone
        outlines, and the markers ``"IT"`` (its centre) and ``"A"``, ``"B"``, ``"C"`` (the
        pressure sensors on the cushion top).
    """
    solution = getattr(state, "solution", state)
    model, q, system_state = seat.model, solution.q, solution.system_state
    u = model.nodal_displacement(q)
    mises = np.full(seat.mesh.n_cells, np.nan)
    for body, body_state in zip(model.bodies, system_state.bodies):
        mises[body.first_element: body.first_element + body.n_elements] = body.von_mises(u, body_state)
    contact_state = system_state.contacts[model.contacts.index(seat.contact)]
    report = seat.contact.report(model.current_positions(q), contact_state)
    it_centre = np.asarray(seat.scene.it_centre, dtype=float)
    markers = {"IT": np.array([it_centre, rigid_motion(seat, q, seat.it, it_centre[None])[0]])}
    markers.update(_sensor_markers(seat, report.slave_nodes, seat.mesh.points + u))
    name = getattr(seat.cushion, "label", str(seat.cushion))
    return FieldFrame(seat.mesh, u, cell_fields={"von_mises_Pa": mises},
                      surface_nodes=report.slave_nodes, surface_fields={"contact_pressure_Pa": report.pressure},
                      bones=rigid_outlines(seat, q), bones_reference=bone_polygons(seat.scene, n=96),
                      time=float(solution.time),
                      title=title or f"{name}, t = {solution.time:.3f} s", labels=dict(SEAT_LABELS),
                      markers=markers)


def _meshio_of(frame: FieldFrame):
    """The frame as a :class:`meshio.Mesh`: the mesh's parts and sets plus point data
    ``displacement`` (3 components, z = 0) and the surface fields, and the cell fields on the
    2D cells (NaN on the side-set line cells)."""
    m = frame.mesh.to_meshio()
    m.point_data["displacement"] = np.column_stack([frame.displacement, np.zeros(frame.mesh.n_points)])
    for name in frame.surface_fields:
        m.point_data[name] = frame.point_field(name)
    sizes = [len(block.data) for block in m.cells]
    n_blocks = len(frame.mesh.blocks)
    for name, values in frame.cell_fields.items():
        pieces, start = [], 0
        for i, size in enumerate(sizes):
            if i < n_blocks:
                pieces.append(np.asarray(values[start: start + size], dtype=float))
                start += size
            else:
                pieces.append(np.full(size, np.nan))
        m.cell_data[name] = pieces
    return m


def write_vtu(frame: FieldFrame, path: str | Path) -> Path:
    """Write ``frame`` to a ``.vtu`` file that ParaView opens (warp by ``displacement``)."""
    path = Path(path)
    if path.suffix != ".vtu":
        raise InputError(f"path suffix = {path.suffix!r} is not allowed: must be '.vtu'")
    path.parent.mkdir(parents=True, exist_ok=True)
    _meshio_of(frame).write(path)
    return path


def write_pvd(frames, directory: str | Path, name: str = "frames") -> Path:
    """Write each frame to ``directory/name_0000.vtu`` … and the ParaView collection
    ``directory/name.pvd`` that lists them with their times; returns the ``.pvd`` path."""
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    rows = []
    for i, frame in enumerate(frames):
        vtu = write_vtu(frame, directory / f"{name}_{i:04d}.vtu")
        rows.append(f'    <DataSet timestep="{frame.time:.9g}" part="0" file={quoteattr(vtu.name)}/>')
    if not rows:
        raise InputError("frames = [] is not allowed: a collection needs at least one frame")
    text = ['<?xml version="1.0"?>',
            '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
            "  <Collection>", *rows, "  </Collection>", "</VTKFile>", ""]
    path = directory / f"{name}.pvd"
    path.write_text("\n".join(text))
    return path
