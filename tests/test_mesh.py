"""The mesh data model: structured rectangles, geometry, validation, gmsh import."""

import numpy as np
import pytest

from seatfem.errors import InputError
from seatfem.mesh import CELL_KINDS, CellBlock, Mesh, rectangle
from seatfem.mesh.geometry import shape_functions, shape_gradients
from seatfem.mesh.topology import edge_owners, owner_on_left

TYPES = [k.name for k in CELL_KINDS]


def part_on_left(mesh: Mesh, side_set: str) -> bool:
    """True when every edge of ``side_set`` has its owning cell on its left."""
    return bool(owner_on_left(mesh.points, mesh.blocks, mesh.side_sets[side_set]).all())


@pytest.mark.parametrize("cell_type", TYPES)
def test_rectangle_area_centroid_and_sets(cell_type):
    mesh = rectangle(2.0, 0.5, 4, 3, cell_type=cell_type, origin=(1.0, -1.0), part="plate").validate()
    assert mesh.block("plate").cell_type == cell_type
    assert mesh.areas().sum() == pytest.approx(1.0, rel=1e-12)
    mean = (mesh.areas()[:, None] * mesh.centroids()).sum(axis=0) / mesh.areas().sum()
    np.testing.assert_allclose(mean, [2.0, -0.75], atol=1e-12)
    np.testing.assert_allclose(mesh.points[mesh.node_sets["bottom"], 1], -1.0)
    np.testing.assert_allclose(mesh.points[mesh.node_sets["top"], 1], -0.5)
    np.testing.assert_allclose(mesh.points[mesh.node_sets["left"], 0], 1.0)
    np.testing.assert_allclose(mesh.points[mesh.node_sets["right"], 0], 3.0)
    assert np.unique(mesh.block("plate").cells).size == mesh.n_points      # no orphan nodes
    for name in ("bottom", "right", "top", "left"):
        assert part_on_left(mesh, name), name
    bottom = mesh.side_sets["bottom"]
    assert len(bottom) == 4


def test_side_set_normal_points_outward():
    mesh = rectangle(1.0, 1.0, 2, 2)
    for name, outward in (("bottom", (0, -1)), ("right", (1, 0)), ("top", (0, 1)), ("left", (-1, 0))):
        n = mesh.side_set_normals(name)
        np.testing.assert_allclose(n, np.tile(outward, (len(n), 1)), atol=1e-14)


def test_edge_owners_finds_the_cell_of_each_side():
    mesh = rectangle(3.0, 1.0, 3, 1)                 # cells 0, 1, 2 left to right
    np.testing.assert_array_equal(edge_owners(mesh.points, mesh.blocks, mesh.side_sets["bottom"]), [0, 1, 2])
    with pytest.raises(InputError, match="edges that bound no cell"):
        edge_owners(mesh.points, mesh.blocks, np.array([[0, 6]]))


@pytest.mark.parametrize("kind", CELL_KINDS, ids=TYPES)
def test_geometry_shape_functions_interpolate(kind):
    nodes = np.array(kind.reference_nodes)
    np.testing.assert_allclose(shape_functions(kind, nodes), np.eye(kind.n_nodes), atol=1e-12)
    xi = np.array([[0.2, 0.1], [0.3, 0.3]])
    np.testing.assert_allclose(shape_functions(kind, xi).sum(axis=1), 1.0, atol=1e-12)
    np.testing.assert_allclose(shape_gradients(kind, xi).sum(axis=1), 0.0, atol=1e-12)
    # a linear field is reproduced exactly, with its gradient
    field = 3.0 + 2.0 * nodes[:, 0] - 5.0 * nodes[:, 1]
    np.testing.assert_allclose(shape_gradients(kind, xi).transpose(0, 2, 1) @ field,
                               np.tile([2.0, -5.0], (2, 1)), atol=1e-12)


@pytest.mark.parametrize("cell_type", TYPES)
def test_validate_names_every_inverted_cell(cell_type):
    mesh = rectangle(1.0, 1.0, 3, 2, cell_type=cell_type)
    cells = mesh.blocks[0].cells
    nc = mesh.blocks[0].kind.n_corners
    for bad in (1, 4):
        cells[bad, :nc] = cells[bad, :nc][::-1].copy()        # clockwise corners: det J < 0
    with pytest.raises(InputError, match=r"cells \[1, 4\] have a non-positive Jacobian"):
        mesh.validate()


def test_validate_catches_a_bow_tie_quad():
    pts = np.array([[0, 0], [1, 0], [0, 1], [1, 1.0]])          # corners 0-1-2-3 cross over
    with pytest.raises(InputError, match=r"cells \[0\]"):
        Mesh(pts, [CellBlock("quad4", [[0, 1, 2, 3]], "x")]).validate()


def test_validate_checks_ids_and_shapes():
    mesh = rectangle(1.0, 1.0, 1, 1)
    mesh.node_sets["far"] = np.array([7])
    with pytest.raises(InputError, match="node set 'far'"):
        mesh.validate()
    with pytest.raises(InputError, match=r"must be \(n_cells, 4\)"):
        CellBlock("quad4", [[0, 1, 2]], "x")
    with pytest.raises(InputError, match="cell_type = 'hex8'"):
        CellBlock("hex8", [[0, 1, 2]], "x")
    with pytest.raises(InputError, match="part = 'cushion'"):
        mesh.block("cushion")
    with pytest.raises(InputError, match="nx = 0"):
        rectangle(1.0, 1.0, 0, 1)
    with pytest.raises(InputError, match="width = -1.0"):
        rectangle(-1.0, 1.0, 1, 1)


def test_corner_sines_measure_shape():
    np.testing.assert_allclose(rectangle(2.0, 1.0, 3, 2).min_corner_sines(), 1.0)
    np.testing.assert_allclose(rectangle(1.0, 1.0, 1, 1, cell_type="tri3").min_corner_sines(), np.sqrt(0.5))
    rhombus = Mesh(np.array([[0, 0], [1, 0], [1.5, np.sqrt(3) / 2], [0.5, np.sqrt(3) / 2]]),
                   [CellBlock("quad4", [[0, 1, 2, 3]], "r")])
    np.testing.assert_allclose(rhombus.min_corner_sines(), np.sin(np.pi / 3))


def test_summary_reports_counts():
    assert rectangle(1.0, 1.0, 3, 2, cell_type="tri3").summary() == "12 nodes, 12 cells: block 12 tri3"
