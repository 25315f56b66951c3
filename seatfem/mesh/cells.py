"""The cell types a :class:`~seatfem.mesh.Mesh` can hold, and what each one means.

Each type is described once, by a frozen :class:`CellKind`: how many nodes it has, which of them are
the corners (always first, counter-clockwise), and the names other programs use for it (meshio,
VTK, gmsh). Node order follows the VTK / gmsh convention: corners, then edge mid-nodes in the order
of the edges (0–1, 1–2, ...), then, for ``quad9``, the centre node.
"""

from __future__ import annotations

from dataclasses import dataclass

from seatfem.errors import InputError


@dataclass(frozen=True)
class CellKind:
    """Static facts about one cell type.

    Parameters
    ----------
    name : str
        seatfem's name, e.g. ``"quad4"``.
    n_nodes : int
        Nodes per cell.
    n_corners : int
        Corner nodes (3 for triangles, 4 for quadrilaterals); they come first in a cell's row.
    meshio_name : str
        meshio's cell type name (``"triangle"``, ``"quad"``, ``"triangle6"``, ...).
    vtk_id : int
        VTK cell type id (used by pyvista).
    gmsh_id : int
        gmsh element type number.
    reference_nodes : tuple of (ξ, η)
        Node positions in the reference cell: the unit triangle (0,0), (1,0), (0,1) or the square
        [−1, 1]².
    monomials : tuple of (i, j)
        Exponents of the polynomial basis ξ^i η^j that spans the shape functions (as many as nodes).
    """

    name: str
    n_nodes: int
    n_corners: int
    meshio_name: str
    vtk_id: int
    gmsh_id: int
    reference_nodes: tuple[tuple[float, float], ...]
    monomials: tuple[tuple[int, int], ...]

    @property
    def is_triangle(self) -> bool:
        """True for the triangle family (tri3, tri6)."""
        return self.n_corners == 3


_TRI3 = ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0))
_TRI6 = _TRI3 + ((0.5, 0.0), (0.5, 0.5), (0.0, 0.5))
_QUAD4 = ((-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0))
_QUAD8 = _QUAD4 + ((0.0, -1.0), (1.0, 0.0), (0.0, 1.0), (-1.0, 0.0))
_QUAD9 = _QUAD8 + ((0.0, 0.0),)
_P1 = ((0, 0), (1, 0), (0, 1))
_P2 = _P1 + ((2, 0), (1, 1), (0, 2))
_Q1 = _P1 + ((1, 1),)
_SERENDIPITY = _P2 + ((2, 1), (1, 2))
_Q2 = _SERENDIPITY + ((2, 2),)

CELL_KINDS: tuple[CellKind, ...] = (
    CellKind("tri3", 3, 3, "triangle", 5, 2, _TRI3, _P1),
    CellKind("quad4", 4, 4, "quad", 9, 3, _QUAD4, _Q1),
    CellKind("tri6", 6, 3, "triangle6", 22, 9, _TRI6, _P2),
    CellKind("quad8", 8, 4, "quad8", 23, 16, _QUAD8, _SERENDIPITY),
    CellKind("quad9", 9, 4, "quad9", 28, 10, _QUAD9, _Q2),
)
"""Every supported cell type, lowest order first."""


def cell_kind(name: str) -> CellKind:
    """The :class:`CellKind` called ``name`` (seatfem or meshio spelling).

    >>> cell_kind("quad4").n_nodes
    4
    >>> cell_kind("triangle").name
    'tri3'
    """
    for kind in CELL_KINDS:
        if name in (kind.name, kind.meshio_name):
            return kind
    allowed = ", ".join(k.name for k in CELL_KINDS)
    raise InputError(f"cell_type = {name!r} is not allowed: must be one of {allowed}")


def kind_of_gmsh_type(gmsh_id: int) -> CellKind | None:
    """The :class:`CellKind` of gmsh element type ``gmsh_id``, or None for unsupported types."""
    for kind in CELL_KINDS:
        if kind.gmsh_id == gmsh_id:
            return kind
    return None
