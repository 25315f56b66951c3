"""The mesh model: points, cell blocks with part labels, named node and side sets.

>>> from seatfem.mesh import rectangle
>>> rectangle(1.0, 1.0, 2, 2).validate().summary()
'9 nodes, 4 cells: block 4 quad4'
"""

from seatfem.mesh.cells import CELL_KINDS, CellKind, cell_kind
from seatfem.mesh.gmsh_import import from_gmsh
from seatfem.mesh.mesh import CellBlock, Mesh
from seatfem.mesh.structured import rectangle

__all__ = ["CELL_KINDS", "CellBlock", "CellKind", "Mesh", "cell_kind", "from_gmsh", "rectangle"]
