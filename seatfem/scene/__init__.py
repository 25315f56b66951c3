"""The paper's seated buttock–thigh scene: its parameters, outline and gmsh mesh.

>>> from seatfem.scene import PaperScene
>>> mesh = PaperScene().build_mesh()
>>> sorted(mesh.parts)
['cushion', 'muscle']
"""

from seatfem.scene.gmsh_build import build_mesh
from seatfem.scene.outline import BodyOutline, body_outline
from seatfem.scene.paper_scene import PaperScene

__all__ = ["BodyOutline", "PaperScene", "body_outline", "build_mesh"]
