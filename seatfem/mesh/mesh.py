"""The mesh data model: points, cell blocks with part labels, named node sets and side sets."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from seatfem.errors import InputError
from seatfem.mesh.cells import CellKind, cell_kind
from seatfem.mesh.geometry import areas_and_centroids, corner_sines, jacobian_determinants


@dataclass
class CellBlock:
    """Cells of one type that make up one part.

    Parameters
    ----------
    cell_type : str
        ``"tri3"``, ``"quad4"``, ``"tri6"``, ``"quad8"`` or ``"quad9"``.
    cells : (n_cells, nodes_per_cell) int64
        Global node ids, corners first and counter-clockwise.
    part : str
        Name of the part, e.g. ``"cushion"`` or ``"muscle"``.
    """

    cell_type: str
    cells: np.ndarray
    part: str

    def __post_init__(self):
        self.cells = np.asarray(self.cells, dtype=np.int64)
        want = self.kind.n_nodes
        if self.cells.ndim != 2 or self.cells.shape[1] != want:
            raise InputError(f"cells of {self.cell_type!r} block {self.part!r} have shape "
                             f"{self.cells.shape}: must be (n_cells, {want})")

    @property
    def kind(self) -> CellKind:
        """The :class:`~seatfem.mesh.cells.CellKind` of this block."""
        return cell_kind(self.cell_type)

    @property
    def n_cells(self) -> int:
        return int(self.cells.shape[0])


@dataclass
class Mesh:
    """A 2D mesh in metres.

    Parameters
    ----------
    points : (n_points, 2) float
        Node coordinates.
    blocks : list of CellBlock
        One block per part.
    node_sets : dict str → (k,) int64
        Named sets of node ids, sorted and unique.
    side_sets : dict str → (m, 2) int64
        Named sets of boundary edges given by their corner nodes (a, b), oriented so that the part
        lies to the LEFT of a → b; the outward normal is n = (t_y, −t_x)/|t| with t = x_b − x_a.

    Examples
    --------
    >>> from seatfem.mesh import rectangle
    >>> mesh = rectangle(2.0, 1.0, 2, 1)
    >>> mesh.n_points, mesh.n_cells, float(mesh.areas().sum())
    (6, 2, 2.0)
    """

    points: np.ndarray
    blocks: list[CellBlock]
    node_sets: dict[str, np.ndarray] = field(default_factory=dict)
    side_sets: dict[str, np.ndarray] = field(default_factory=dict)

    def __post_init__(self):
        self.points = np.asarray(self.points, dtype=float)
        self.node_sets = {k: np.unique(np.asarray(v, dtype=np.int64)) for k, v in self.node_sets.items()}
        self.side_sets = {k: np.asarray(v, dtype=np.int64).reshape(-1, 2)
                          for k, v in self.side_sets.items()}

    # ---- sizes and look-ups -----------------------------------------------------------------
    @property
    def n_points(self) -> int:
        return int(self.points.shape[0])

    @property
    def n_cells(self) -> int:
        return sum(b.n_cells for b in self.blocks)

    @property
    def parts(self) -> list[str]:
        """Part names, in block order."""
        return [b.part for b in self.blocks]

    def block(self, part: str) -> CellBlock:
        """The block of ``part``; :class:`InputError` if there is none."""
        for b in self.blocks:
            if b.part == part:
                return b
        raise InputError(f"part = {part!r} is not allowed: must be one of {self.parts}")

    def part_nodes(self, part: str) -> np.ndarray:
        """Sorted unique node ids (k,) used by the cells of ``part``."""
        return np.unique(self.block(part).cells)

    # ---- geometry ---------------------------------------------------------------------------
    def areas(self) -> np.ndarray:
        """Cell areas in m², shape (n_cells,), blocks in order."""
        return np.concatenate([areas_and_centroids(b.kind, self.points[b.cells])[0]
                               for b in self.blocks]) if self.blocks else np.zeros(0)

    def centroids(self) -> np.ndarray:
        """Cell centroids in m, shape (n_cells, 2), blocks in order."""
        return np.concatenate([areas_and_centroids(b.kind, self.points[b.cells])[1]
                               for b in self.blocks]) if self.blocks else np.zeros((0, 2))

    def min_corner_sines(self) -> np.ndarray:
        """Worst corner of each cell as the sine of its angle, shape (n_cells,), blocks in order.

        1 for rectangles; see :func:`seatfem.mesh.geometry.corner_sines`.
        """
        return np.concatenate([corner_sines(b.kind, self.points[b.cells]).min(axis=1)
                               for b in self.blocks]) if self.blocks else np.zeros(0)

    def part_area(self, part: str) -> float:
        """Total area (m²) of the cells of ``part``."""
        b = self.block(part)
        return float(areas_and_centroids(b.kind, self.points[b.cells])[0].sum())

    def side_set_normals(self, name: str) -> np.ndarray:
        """Unit outward normals (m, 2) of the edges of side set ``name``."""
        from seatfem.mesh.topology import outward_normals
        return outward_normals(self.points, self.side_sets[name])

    # ---- checks -----------------------------------------------------------------------------
    def validate(self) -> "Mesh":
        """Check the mesh and return it; raise :class:`InputError` on the first kind of fault.

        Checks: points are (n, 2) and finite; part names are unique; cell, node-set and side-set
        ids are in range; every cell has det J > 0 at its corners and quadrature points (the
        message names every bad cell by its global index, blocks counted in order).
        """
        if self.points.ndim != 2 or self.points.shape[1] != 2:
            raise InputError(f"points have shape {self.points.shape}: must be (n_points, 2)")
        if not np.all(np.isfinite(self.points)):
            raise InputError("points contain NaN or inf: must be finite")
        if len(set(self.parts)) != len(self.parts):
            raise InputError(f"parts = {self.parts} are not allowed: part names must be unique")
        n = self.n_points
        for label, ids in ([(f"cells of part {b.part!r}", b.cells) for b in self.blocks]
                           + [(f"node set {k!r}", v) for k, v in self.node_sets.items()]
                           + [(f"side set {k!r}", v) for k, v in self.side_sets.items()]):
            if ids.size and (ids.min() < 0 or ids.max() >= n):
                raise InputError(f"{label} use node ids {ids.min()}..{ids.max()}: "
                                 f"must be in 0..{n - 1}")
        bad, offset = [], 0
        for b in self.blocks:
            det = jacobian_determinants(b.kind, self.points[b.cells])
            bad.extend((offset + np.flatnonzero((det <= 0.0).any(axis=1))).tolist())
            offset += b.n_cells
        if bad:
            raise InputError(f"cells {bad} have a non-positive Jacobian: det J must be > 0 "
                             f"(counter-clockwise, not inverted)")
        return self

    def summary(self) -> str:
        """One line with the counts, e.g. ``"1234 nodes, 1100 cells: cushion 400 quad4, ..."``."""
        blocks = ", ".join(f"{b.part} {b.n_cells} {b.cell_type}" for b in self.blocks)
        return f"{self.n_points} nodes, {self.n_cells} cells: {blocks}"

    # ---- conversion and files (see seatfem.mesh.io) -------------------------------------------
    def to_meshio(self):
        """A :class:`meshio.Mesh` with parts and sets as cell/point data (see :mod:`seatfem.mesh.io`)."""
        from seatfem.mesh.io import to_meshio
        return to_meshio(self)

    def to_pyvista(self):
        """A :class:`pyvista.UnstructuredGrid` (z = 0) with cell data ``"part"`` (block index)."""
        from seatfem.mesh.io import to_pyvista
        return to_pyvista(self)

    def write(self, path: str | Path) -> Path:
        """Write to ``.vtu`` or gmsh ``.msh``; parts and named sets survive :meth:`read`."""
        from seatfem.mesh.io import write
        return write(self, path)

    @staticmethod
    def read(path: str | Path) -> "Mesh":
        """Read a file written by :meth:`write`."""
        from seatfem.mesh.io import read
        return read(path)
