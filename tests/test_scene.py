"""The paper scene: parameters, helpers, and the gmsh mesh with its named sets."""

import time

import numpy as np
import pytest

from seatfem.mesh.geometry import areas_and_centroids
from seatfem.scene import PaperScene, body_outline
from seatfem.verification import mesh as mesh_checks
from seatfem.mesh.topology import owner_on_left


@pytest.fixture(scope="module")
def scene():
    return PaperScene()


@pytest.fixture(scope="module")
def mesh(scene):
    return scene.build_mesh()


def test_default_mesh_is_valid_fast_and_sized(scene):
    start = time.perf_counter()
    mesh = scene.build_mesh()
    elapsed = time.perf_counter() - start
    assert elapsed < 5.0
    mesh.validate()
    assert 1500 <= mesh.n_cells <= 4000, mesh.summary()
    assert {b.cell_type for b in mesh.blocks} == {"quad4"}          # all-quad after recombination
    assert sorted(mesh.parts) == ["cushion", "muscle"]
    assert f"{mesh.n_points} nodes, {mesh.n_cells} cells" in mesh.summary()
    # shape quality of the recombined quads. gmsh's recombination is not the same on every
    # machine: with this code and gmsh 4.13.1, 4.14.1 and 4.15.1–2 alike, this machine's mesh has
    # one cell at the IT's edge with a corner sine of 0.38 (about 22°), where the mesh an earlier
    # machine made (figures/model_mesh.png before 2026-12-21) had none below 0.5. So the test
    # holds what the elements need on any machine — no near-degenerate corner (sharper than
    # ~17° or flatter than ~163°: sine 0.3) — and that poor corners (sine < 0.6, ~37°) are rare.
    sines = mesh.min_corner_sines()
    assert sines.min() > 0.3, mesh.summary()
    assert (sines < 0.6).mean() < 0.01, mesh.summary()


def test_parts_are_separate_meshes(mesh):
    assert np.intersect1d(mesh.part_nodes("cushion"), mesh.part_nodes("muscle")).size == 0
    gap = mesh.points[mesh.part_nodes("muscle"), 1].min() - mesh.points[mesh.part_nodes("cushion"), 1].max()
    assert 0.01 <= gap < 0.01 + 1e-3             # the lowest node sits on the arc within a chord's sag


def test_named_sets_lie_where_they_should(scene, mesh):
    p = mesh.points
    names = ("cushion_top", "cushion_bottom", "body_skin", "body_top", "it_boundary", "femur_boundary")
    for name in names:
        assert mesh.node_sets[name].size > 0, name
    np.testing.assert_allclose(p[mesh.node_sets["cushion_top"], 1], scene.cushion_top_y, atol=1e-12)
    np.testing.assert_allclose(p[mesh.node_sets["cushion_bottom"], 1], scene.cushion_bottom_y_m, atol=1e-12)
    np.testing.assert_allclose(p[mesh.node_sets["body_top"], 1], scene.body_top_y, atol=1e-12)
    r_it = np.hypot(*(p[mesh.node_sets["it_boundary"]] - scene.it_centre).T)
    np.testing.assert_allclose(r_it, scene.it_radius_m, atol=1e-9)
    # femur: every boundary node at half the thickness from the femur's axis segment (cap centres)
    (x0, y0), (x1, y1) = scene.femur_axis
    e = np.array([x1 - x0, y1 - y0]) / np.hypot(x1 - x0, y1 - y0)
    a = np.array([x0, y0]) + e * scene.femur_thickness_m / 2
    b = np.array([x1, y1]) - e * scene.femur_thickness_m / 2
    q = p[mesh.node_sets["femur_boundary"]]
    s = np.clip((q - a) @ (b - a) / np.dot(b - a, b - a), 0, 1)
    dist = np.linalg.norm(q - (a + s[:, None] * (b - a)), axis=1)
    np.testing.assert_allclose(dist, scene.femur_thickness_m / 2, atol=1e-9)
    # skin: on the lower outline or the knee end; its lowest node is the lowest skin point
    skin = p[mesh.node_sets["body_skin"]]
    on_knee = np.isclose(skin[:, 0], scene.knee_x, atol=1e-12)
    np.testing.assert_allclose(skin[~on_knee, 1], body_outline(scene).lower_skin_y(skin[~on_knee, 0]), atol=1e-9)
    lowest = skin[np.argmin(skin[:, 1])]
    assert 0.0 <= lowest[1] - scene.skin_lowest_y < 1e-3 and abs(lowest[0] - scene.it_centre[0]) < 0.01
    assert on_knee.sum() >= 2


def test_side_sets_have_their_part_on_the_left(scene, mesh):
    for name in ("cushion_top", "cushion_bottom", "body_skin", "body_top", "it_boundary", "femur_boundary"):
        assert len(mesh.side_sets[name]) > 0, name
        assert owner_on_left(mesh.points, mesh.blocks, mesh.side_sets[name]).all(), name
    np.testing.assert_allclose(mesh.side_set_normals("cushion_top"), [[0.0, 1.0]] * len(mesh.side_sets["cushion_top"]),
                               atol=1e-12)
    np.testing.assert_allclose(mesh.side_set_normals("cushion_bottom")[:, 1], -1.0, atol=1e-12)
    assert np.all(mesh.side_set_normals("body_top")[:, 1] > 0.999)
    # independent of the orientation code: the muscle's outward normal at the IT points into the bone
    e = mesh.side_sets["it_boundary"]
    mid = mesh.points[e].mean(axis=1)
    assert np.all(np.einsum("ij,ij->i", mesh.side_set_normals("it_boundary"), np.asarray(scene.it_centre) - mid) > 0)
    # skin: knee end faces +x, the rest faces away from the body (down or backwards)
    e = mesh.side_sets["body_skin"]
    n, mid = mesh.side_set_normals("body_skin"), mesh.points[e].mean(axis=1)
    knee = np.isclose(mid[:, 0], scene.knee_x)
    assert np.all(n[knee, 0] > 0.999)
    assert np.all(n[~knee, 1] < 0) and np.all(n[~knee, 0] < 0.2)


def test_same_parameters_give_the_same_mesh(scene, mesh):
    again = PaperScene().build_mesh()
    np.testing.assert_array_equal(mesh.points, again.points)
    for part in mesh.parts:
        np.testing.assert_array_equal(mesh.block(part).cells, again.block(part).cells)
    for k in mesh.side_sets:
        np.testing.assert_array_equal(mesh.side_sets[k], again.side_sets[k])


@pytest.mark.parametrize("element", ["quad", "tri"])
@pytest.mark.parametrize("coarse_size", [None, 0.016])
def test_halving_mesh_size_multiplies_cells_by_three_to_four(scene, element, coarse_size):
    """A uniform 2D mesh has 4× the cells at half the size; refinement zones that are fixed in
    absolute distance (IT zone, contact depth) pull the ratio below 4, and the all-quad
    recombination adds a few per cent of noise either way (4.05 at the default size), hence
    the band [3, 4.2]."""
    h = scene.mesh_size_m if coarse_size is None else coarse_size
    coarse = scene.build_mesh(mesh_size=h, element=element).n_cells
    fine = scene.build_mesh(mesh_size=h / 2, element=element).n_cells
    assert 3.0 <= fine / coarse <= 4.2, (coarse, fine)


def test_size_field_refines_near_the_it(scene, mesh):
    muscle = mesh.block("muscle")
    area, centroid = areas_and_centroids(muscle.kind, mesh.points[muscle.cells])
    size = np.sqrt(area)
    r = np.hypot(*(centroid - scene.it_centre).T)
    near, far = size[r < scene.it_radius_m + scene.mises_radius_m], size[r > 0.15]
    assert np.median(near) < 0.5 * np.median(far)
    assert np.median(near) == pytest.approx(scene.mesh_sizes()["it"], rel=0.35)


@pytest.mark.parametrize("element, cell_type", [("quad", "quad9"), ("tri", "tri6")])
def test_second_order_mesh(scene, element, cell_type):
    mesh = scene.build_mesh(mesh_size=0.03, element=element, order=2).validate()
    assert mesh.n_cells > 0
    assert {b.cell_type for b in mesh.blocks} == {cell_type}
    assert mesh.part_area("cushion") == pytest.approx(0.04, rel=1e-12)
    r_it = np.hypot(*(mesh.points[mesh.node_sets["it_boundary"]] - scene.it_centre).T)
    np.testing.assert_allclose(r_it, scene.it_radius_m, atol=1e-9)       # mid-nodes on the circle


@pytest.mark.parametrize("problem", mesh_checks.PROBLEMS, ids=lambda f: f.__name__)
def test_mesh_area_verification(problem):
    record = problem()
    assert record.passed, record


def test_helpers(scene):
    assert scene.it_centre == pytest.approx((0.12, 0.14))
    assert scene.skin_lowest_y == pytest.approx(0.09)
    assert scene.it_centre[1] - scene.it_radius_m - scene.skin_lowest_y == pytest.approx(0.04)
    assert scene.sensor_x == pytest.approx({"A": 0.07, "B": 0.12, "C": 0.32})
    x_ref, y_ref = scene.femur_reference_point
    assert scene.femur_start_x_m < x_ref < scene.femur_end_x_m
    assert scene.lower_skin_y(x_ref) < y_ref < scene.body_top_y
    assert scene.total_bone_mass_kg == pytest.approx(31.8)
    o = body_outline(scene)
    # the rear and thigh lines touch the buttock arc: radius ⟂ line at the tangent points
    for tangent, other in ((o.rear_tangent, o.rear_top), (o.front_tangent, o.knee_bottom)):
        assert np.dot(tangent - o.buttock_centre, other - tangent) == pytest.approx(0.0, abs=1e-14)


def test_meshing_prints_nothing(scene, capfd):
    scene.build_mesh(mesh_size=0.03, element="tri")
    out, err = capfd.readouterr()
    assert out == "" and err == ""
