"""Round trips through VTU and gmsh .msh files, and the pyvista / meshio conversions."""

import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.mesh import Mesh, rectangle
from seatfem.scene import PaperScene


def assert_same_mesh(a: Mesh, b: Mesh) -> None:
    np.testing.assert_allclose(a.points, b.points, rtol=0, atol=1e-15)
    assert sorted(a.parts) == sorted(b.parts)
    for part in a.parts:
        assert a.block(part).cell_type == b.block(part).cell_type
        np.testing.assert_array_equal(a.block(part).cells, b.block(part).cells)
    assert a.node_sets.keys() == b.node_sets.keys()
    for k in a.node_sets:
        np.testing.assert_array_equal(a.node_sets[k], b.node_sets[k])
    assert a.side_sets.keys() == b.side_sets.keys()
    for k in a.side_sets:
        np.testing.assert_array_equal(a.side_sets[k], b.side_sets[k])


@pytest.fixture(scope="module")
def scene_mesh():
    return PaperScene().build_mesh(mesh_size=0.02)


@pytest.mark.parametrize("suffix", [".vtu", ".msh"])
@pytest.mark.parametrize("cell_type", ["tri3", "quad4", "quad9"])
def test_rectangle_round_trip(tmp_path, suffix, cell_type):
    mesh = rectangle(1.5, 0.5, 3, 2, cell_type=cell_type, part="plate")
    path = mesh.write(tmp_path / f"plate{suffix}")
    assert_same_mesh(mesh, Mesh.read(path))


@pytest.mark.parametrize("suffix", [".vtu", ".msh"])
def test_scene_round_trip(tmp_path, scene_mesh, suffix):
    back = Mesh.read(scene_mesh.write(tmp_path / f"scene{suffix}"))
    assert_same_mesh(scene_mesh, back)
    back.validate()


def test_msh_is_readable_by_gmsh_with_named_groups(tmp_path, scene_mesh):
    import gmsh

    path = scene_mesh.write(tmp_path / "scene.msh")
    gmsh.initialize(readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.open(str(path))
        names = {gmsh.model.getPhysicalName(d, t) for d, t in gmsh.model.getPhysicalGroups()}
        n_nodes = len(gmsh.model.mesh.getNodes()[0])
    finally:
        gmsh.finalize()
    assert {"cushion", "muscle", "cushion_top", "body_skin", "it_boundary"} <= names
    assert n_nodes == scene_mesh.n_points


def test_bad_suffix(tmp_path):
    with pytest.raises(InputError, match="path suffix = '.stl'"):
        rectangle(1, 1, 1, 1).write(tmp_path / "a.stl")


def test_pyvista_and_meshio_conversion(scene_mesh):
    grid = scene_mesh.to_pyvista()
    assert grid.n_cells == scene_mesh.n_cells and grid.n_points == scene_mesh.n_points
    np.testing.assert_allclose(grid.compute_cell_sizes()["Area"].sum(), scene_mesh.areas().sum(), rtol=1e-12)
    assert list(np.unique(grid.cell_data["part"])) == [0, 1]
    m = scene_mesh.to_meshio()
    assert sum(len(c.data) for c in m.cells if c.type == "quad") == scene_mesh.n_cells
