"""Structured meshes of a rectangle, for tests and tutorials."""

from __future__ import annotations

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.mesh.cells import cell_kind
from seatfem.mesh.mesh import CellBlock, Mesh


def _cells_on_grid(cell_type: str, nx: int, ny: int, stride: int) -> np.ndarray:
    """Connectivity on a lattice of (stride·nx + 1) × (stride·ny + 1) points, ids i + j·n_col.

    Returns (n_cells, nodes_per_cell) int64; quads are counter-clockwise with their lower-left
    corner first, each quad splits into two triangles along its rising diagonal.
    """
    ncol = stride * nx + 1
    i, j = np.meshgrid(np.arange(nx) * stride, np.arange(ny) * stride, indexing="xy")
    i, j = i.ravel(), j.ravel()

    def p(di: int, dj: int) -> np.ndarray:
        """Ids of the lattice point offset by (di, dj) from each cell's lower-left corner."""
        return (i + di) + (j + dj) * ncol

    s, h = stride, stride // 2
    rows = {
        "quad4": [[p(0, 0), p(s, 0), p(s, s), p(0, s)]],
        "quad8": [[p(0, 0), p(s, 0), p(s, s), p(0, s), p(h, 0), p(s, h), p(h, s), p(0, h)]],
        "quad9": [[p(0, 0), p(s, 0), p(s, s), p(0, s), p(h, 0), p(s, h), p(h, s), p(0, h), p(h, h)]],
        "tri3": [[p(0, 0), p(s, 0), p(s, s)], [p(0, 0), p(s, s), p(0, s)]],
        "tri6": [[p(0, 0), p(s, 0), p(s, s), p(h, 0), p(s, h), p(h, h)],
                 [p(0, 0), p(s, s), p(0, s), p(h, h), p(h, s), p(0, h)]],
    }[cell_type]
    # interleave the triangles of each quad so that cell 2k and 2k+1 share quad k
    return np.stack([np.stack(r, axis=1) for r in rows], axis=1).reshape(-1, len(rows[0]))


def rectangle(width: float, height: float, nx: int, ny: int, cell_type: str = "quad4",
              origin: tuple[float, float] = (0.0, 0.0), part: str = "block") -> Mesh:
    """A ``width`` × ``height`` rectangle of nx × ny quads (or 2·nx·ny triangles).

    Parameters
    ----------
    width, height : float
        Size in m (> 0).
    nx, ny : int
        Cells along x and y (≥ 1).
    cell_type : str
        ``"quad4"``, ``"tri3"``, ``"tri6"``, ``"quad8"`` or ``"quad9"``.
    origin : (x0, y0)
        Lower-left corner.
    part : str
        Part label of the single block.

    Returns
    -------
    Mesh
        With node sets and side sets ``"left"``, ``"right"``, ``"bottom"``, ``"top"``; side sets
        run counter-clockwise round the rectangle, so the block is on their left.

    Examples
    --------
    >>> m = rectangle(1.0, 0.5, 4, 2, cell_type="tri3")
    >>> m.n_cells, m.node_sets["top"].tolist()
    (16, [10, 11, 12, 13, 14])
    """
    check_range("width", width, 0.0, low_open=True)
    check_range("height", height, 0.0, low_open=True)
    for name, n in (("nx", nx), ("ny", ny)):
        if int(n) != n or n < 1:
            raise InputError(f"{name} = {n!r} is not allowed: must be an integer >= 1")
    nx, ny = int(nx), int(ny)
    kind = cell_kind(cell_type)
    stride = 1 if kind.n_nodes == kind.n_corners else 2
    ncol, nrow = stride * nx + 1, stride * ny + 1
    gx, gy = np.meshgrid(np.linspace(0.0, width, ncol), np.linspace(0.0, height, nrow), indexing="xy")
    points = np.stack([gx.ravel(), gy.ravel()], axis=1) + np.asarray(origin, dtype=float)
    cells = _cells_on_grid(kind.name, nx, ny, stride)

    lattice = np.arange(ncol * nrow).reshape(nrow, ncol)
    corners = lattice[::stride, ::stride]                   # (ny+1, nx+1) corner lattice ids
    lines = {"bottom": lattice[0, :], "right": lattice[:, -1],
             "top": lattice[-1, ::-1], "left": lattice[::-1, 0]}
    corner_lines = {"bottom": corners[0, :], "right": corners[:, -1],
                    "top": corners[-1, ::-1], "left": corners[::-1, 0]}

    # drop lattice points no cell uses (the centres of quad8 cells) and renumber compactly
    used = np.unique(cells)
    new_id = np.full(points.shape[0], -1, dtype=np.int64)
    new_id[used] = np.arange(used.size)
    node_sets = {k: new_id[v] for k, v in lines.items()}
    side_sets = {k: np.stack([new_id[v[:-1]], new_id[v[1:]]], axis=1) for k, v in corner_lines.items()}
    return Mesh(points[used], [CellBlock(kind.name, new_id[cells], part)], node_sets, side_sets)
