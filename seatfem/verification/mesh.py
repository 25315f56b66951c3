"""Verification of the mesh geometry: cell areas against exact areas.

* A quad9 cell whose top edge bulges into a parabola (mid-node raised by δ) has the exact area
  w·h + (2/3)·w·δ (rectangle plus parabolic segment); quadrature of det J must reproduce it.
* The paper scene meshed at the default size: the summed cell areas of each part against the
  area of the OCC geometry (gmsh mass properties), within 0.5 %. Straight-sided cells cut the
  curved boundaries (buttock arc, IT circle, femur ends) by chords, so the error is positive
  for the muscle (holes shrink more than the outline does) and O(h²).
* The OCC area against the closed-form area of the outline (polygon + circular segment − IT − femur).
"""

from __future__ import annotations

import numpy as np

from seatfem.mesh import CellBlock, Mesh
from seatfem.scene import PaperScene
from seatfem.scene.gmsh_build import geometry_areas
from seatfem.scene.outline import exact_areas
from seatfem.verification.record import Record


def quad9_parabolic_edge_area() -> Record:
    """Area of one quad9 with a parabolic top edge vs w·h + 2wδ/3."""
    w, h, d = 2.0, 1.0, 0.3
    pts = np.array([[0, 0], [w, 0], [w, h], [0, h], [w / 2, 0], [w, h / 2], [w / 2, h + d],
                    [0, h / 2], [w / 2, h / 2 + d / 2]])
    mesh = Mesh(pts, [CellBlock("quad9", np.arange(9)[None, :], "cell")])
    return Record("quad9_parabolic_edge_area", float(mesh.areas()[0]), w * h + 2 * w * d / 3, 1e-12,
                  unit="m^2", note="isoparametric quad9, exact area of rectangle plus parabolic segment")


def _scene_area(part: str) -> Record:
    scene = PaperScene()
    mesh = scene.build_mesh()
    reference = geometry_areas(scene)[part]
    return Record(f"scene_mesh_area_{part}", mesh.part_area(part), reference, 5e-3, unit="m^2",
                  note=f"default quad4 mesh of the {part} vs the OCC surface area (gmsh mass)")


def scene_mesh_area_muscle() -> Record:
    """Muscle mesh area vs OCC area, tolerance 0.5 %."""
    return _scene_area("muscle")


def scene_mesh_area_cushion() -> Record:
    """Cushion mesh area vs OCC area, tolerance 0.5 %."""
    return _scene_area("cushion")


def scene_geometry_area_closed_form() -> Record:
    """OCC muscle area vs the closed-form outline area, tolerance 1e-9 relative."""
    scene = PaperScene()
    return Record("scene_geometry_area_closed_form", geometry_areas(scene)["muscle"],
                  exact_areas(scene)["muscle"], 1e-9, unit="m^2",
                  note="polygon + circular segment - IT disc - femur bar, vs gmsh OCC mass")


PROBLEMS = [quad9_parabolic_edge_area, scene_mesh_area_muscle, scene_mesh_area_cushion,
            scene_geometry_area_closed_form]
