"""Conversion of a :class:`~seatfem.mesh.Mesh` to meshio and pyvista, and VTU / gmsh .msh files.

Each file format keeps the names of parts and sets in its own native way:

* ``.msh`` (gmsh 2.2 ASCII) uses *physical groups*: each part is a 2D physical group, each side
  set a 1D group of line elements, each node set a 0D group of point elements named
  ``node_set:<name>`` (a node set often shares its name with a side set, and physical names must
  differ); gmsh itself opens the file and shows the groups by name.
* ``.vtu`` (VTK XML) has no named groups, so every name becomes an integer mask array:
  cell data ``part:<name>`` and ``side_set:<name>`` (side sets are stored as extra ``line`` cells)
  and point data ``node_set:<name>``; ParaView shows them as ordinary fields.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from seatfem.errors import InputError
from seatfem.mesh.cells import cell_kind
from seatfem.mesh.mesh import CellBlock, Mesh

_PART, _SIDE, _NODE = "part:", "side_set:", "node_set:"


def _points3(mesh: Mesh) -> np.ndarray:
    """(n_points, 3) with z = 0."""
    return np.column_stack([mesh.points, np.zeros(mesh.n_points)])


def to_meshio(mesh: Mesh):
    """A :class:`meshio.Mesh` in the VTU encoding (mask arrays; see the module docstring)."""
    import meshio

    groups = [(b.part, cell_kind(b.cell_type).meshio_name, b.cells) for b in mesh.blocks]
    groups += [(name, "line", edges) for name, edges in mesh.side_sets.items()]
    n_blocks = len(mesh.blocks)
    cell_data = {}
    for g, (name, _, _) in enumerate(groups):
        key = (_PART if g < n_blocks else _SIDE) + name
        cell_data[key] = [np.full(len(c), int(h == g), dtype=np.int32) for h, (_, _, c) in enumerate(groups)]
    point_data = {}
    for name, nodes in mesh.node_sets.items():
        mask = np.zeros(mesh.n_points, dtype=np.int32)
        mask[nodes] = 1
        point_data[_NODE + name] = mask
    return meshio.Mesh(_points3(mesh), [(t, c) for _, t, c in groups],
                       point_data=point_data, cell_data=cell_data)


def from_meshio(m) -> Mesh:
    """Inverse of :func:`to_meshio`."""
    blocks, side_sets = [], {}
    for key, per_block in m.cell_data.items():
        for cb, mask in zip(m.cells, per_block):
            chosen = cb.data[np.asarray(mask) == 1]
            if key.startswith(_PART) and len(chosen):
                blocks.append(CellBlock(cell_kind(cb.type).name, chosen, key[len(_PART):]))
            elif key.startswith(_SIDE) and cb.type == "line":
                side_sets.setdefault(key[len(_SIDE):], []).append(chosen)
    node_sets = {k[len(_NODE):]: np.flatnonzero(np.asarray(v) == 1)
                 for k, v in m.point_data.items() if k.startswith(_NODE)}
    return Mesh(np.asarray(m.points)[:, :2], blocks, node_sets,
                {k: np.concatenate(v) for k, v in side_sets.items()})


def _to_gmsh_meshio(mesh: Mesh):
    """A :class:`meshio.Mesh` in the gmsh encoding (physical groups)."""
    import meshio

    groups = [(b.part, 2, cell_kind(b.cell_type).meshio_name, b.cells) for b in mesh.blocks]
    groups += [(k, 1, "line", v) for k, v in mesh.side_sets.items()]
    groups += [(_NODE + k, 0, "vertex", v[:, None]) for k, v in mesh.node_sets.items()]
    tags = [np.full(len(c), g + 1, dtype=np.int32) for g, (_, _, _, c) in enumerate(groups)]
    field_data = {name: np.array([g + 1, dim]) for g, (name, dim, _, _) in enumerate(groups)}
    return meshio.Mesh(_points3(mesh), [(t, c) for _, _, t, c in groups],
                       cell_data={"gmsh:physical": tags, "gmsh:geometrical": tags},
                       field_data=field_data)


def _from_gmsh_meshio(m) -> Mesh:
    """Inverse of :func:`_to_gmsh_meshio`."""
    names = {int(tag): (name, int(dim)) for name, (tag, dim) in m.field_data.items()}
    blocks, side_sets, node_sets = [], {}, {}
    for cb, tags in zip(m.cells, m.cell_data["gmsh:physical"]):
        for tag in np.unique(tags):
            name, dim = names[int(tag)]
            chosen = cb.data[np.asarray(tags) == tag]
            if dim == 2:
                blocks.append(CellBlock(cell_kind(cb.type).name, chosen, name))
            elif dim == 1:
                side_sets.setdefault(name, []).append(chosen)
            else:
                node_sets.setdefault(name[len(_NODE):], []).append(chosen.ravel())
    return Mesh(np.asarray(m.points)[:, :2], blocks,
                {k: np.concatenate(v) for k, v in node_sets.items()},
                {k: np.concatenate(v) for k, v in side_sets.items()})


def write(mesh: Mesh, path: str | Path) -> Path:
    """Write ``mesh`` to ``path`` (``.vtu`` or ``.msh``) and return the path."""
    path = Path(path)
    if path.suffix == ".vtu":
        to_meshio(mesh).write(path)
    elif path.suffix == ".msh":
        _to_gmsh_meshio(mesh).write(path, file_format="gmsh22", binary=False)
    else:
        raise InputError(f"path suffix = {path.suffix!r} is not allowed: must be '.vtu' or '.msh'")
    return path


def read(path: str | Path) -> Mesh:
    """Read a ``.vtu`` or ``.msh`` file written by :func:`write`."""
    import meshio

    path = Path(path)
    if path.suffix not in (".vtu", ".msh"):
        raise InputError(f"path suffix = {path.suffix!r} is not allowed: must be '.vtu' or '.msh'")
    m = meshio.read(path)
    return from_meshio(m) if path.suffix == ".vtu" else _from_gmsh_meshio(m)


def to_pyvista(mesh: Mesh):
    """A :class:`pyvista.UnstructuredGrid` of the 2D cells (z = 0).

    Cell data ``"part"`` holds the block index of each cell; field data ``"parts"`` the names.
    """
    import pyvista as pv

    conn, types, part = [], [], []
    for i, b in enumerate(mesh.blocks):
        kind = cell_kind(b.cell_type)
        conn.append(np.column_stack([np.full(b.n_cells, kind.n_nodes), b.cells]).ravel())
        types.append(np.full(b.n_cells, kind.vtk_id, dtype=np.uint8))
        part.append(np.full(b.n_cells, i, dtype=np.int32))
    grid = pv.UnstructuredGrid(np.concatenate(conn), np.concatenate(types), _points3(mesh))
    grid.cell_data["part"] = np.concatenate(part)
    grid.field_data["parts"] = mesh.parts
    return grid
