"""Plane-strain finite elements: shape functions and quadrature on the reference cell.

``Tri3`` and ``Quad4`` / ``Quad4R`` are the production elements of the seat model; ``Tri6`` and
``Quad9`` are the higher-order pair for convergence studies.
"""

from seatfem.elements.element import Element
from seatfem.elements.quadrilaterals import Quad4, Quad4R, Quad9
from seatfem.elements.triangles import Tri3, Tri6

__all__ = ["Element", "Tri3", "Tri6", "Quad4", "Quad4R", "Quad9"]
