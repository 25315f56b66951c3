"""Body: mass, gravity, stable steps, bulk viscosity, hourglass bookkeeping and bad input."""

import numpy as np
import pytest

from seatfem.elements import Quad4, Quad4R, Quad9, Tri3, Tri6
from seatfem.errors import InputError, NumericalFailure
from seatfem.mesh import rectangle
from seatfem.model.body import Body
from seatfem.model.bulk_viscosity import BulkViscosity
from seatfem.verification.element_convergence import SmallStrainElastic
from seatfem.materials import saf6060_foam
from seatfem.verification.elements import distorted_square

CASES = [(Tri3(), "tri3"), (Tri6(), "tri6"), (Quad4(), "quad4"), (Quad4R(), "quad4"),
         (Quad9(), "quad9")]


@pytest.mark.parametrize("element, cell_type", CASES, ids=lambda x: repr(x))
def test_lumped_mass_sums_to_rho_area_thickness_and_is_positive(element, cell_type):
    mesh, _ = distorted_square(cell_type)
    body = Body(mesh, "block", element, saf6060_foam(), thickness=0.3)
    m = body.lumped_mass()
    assert m.sum() == pytest.approx(60.0 * 1.0 * 0.3, rel=1e-13)
    assert np.all(m[body.nodes] > 0)
    g = body.gravity_force((0.0, -9.81))
    assert g[:, 1].sum() == pytest.approx(-9.81 * 18.0, rel=1e-13) and np.all(g[:, 0] == 0)


def test_stable_step_formulas():
    mesh = rectangle(1.0, 1.0, 2, 2)                     # squares of h = 0.5
    material = SmallStrainElastic(1e4, 0.3, density=100.0)
    c = np.sqrt((material.lam + 2 * material.mu) / 100.0)
    body = Body(mesh, "block", Quad4R(), material, bulk_viscosity=None)
    u = np.zeros((mesh.n_points, 2))
    assert body.stable_time_step(u, body.initial_state()) == pytest.approx(0.5 / (np.sqrt(2) * c))
    # the Flanagan–Belytschko bound is below the element's exact 2/ω_max (eigenvalue bound)
    full = Body(mesh, "block", Quad4(), material, bulk_viscosity=None)
    assert full.element.time_step_formula == "eigenvalue"
    tri = Body(rectangle(1.0, 1.0, 2, 2, cell_type="tri3"), "block", Tri3(), material,
               bulk_viscosity=None)
    area, sum_l2 = 0.125, 0.25 + 0.25 + 0.5
    assert tri.stable_time_step(u, tri.initial_state()) == pytest.approx(
        4 * area / (np.sqrt(3) * c * np.sqrt(sum_l2)))


def test_bulk_viscosity_dissipates_and_shortens_the_step():
    mesh = rectangle(0.1, 0.1, 2, 2)
    body = Body(mesh, "block", Quad4R(), saf6060_foam())
    off = Body(mesh, "block", Quad4R(), saf6060_foam(), bulk_viscosity=None)
    u = np.zeros((mesh.n_points, 2))
    v = np.column_stack([np.zeros(mesh.n_points), -1.0 * mesh.points[:, 1]])   # ε̇_yy = −1/s
    f_on, state = body.internal_force(u, v, 1e-4, body.initial_state())
    f_off, _ = off.internal_force(u, v, 1e-4, off.initial_state())
    assert state.bulk_viscosity_power > 0
    # power = f_bv · v (the velocity-dependent part of the force does exactly that work)
    assert float(((f_on - f_off) * v).sum()) == pytest.approx(state.bulk_viscosity_power, rel=1e-12)
    assert np.allclose(state.volumetric_rate, -1.0)
    assert body.stable_time_step(u, state) < off.stable_time_step(u, state)
    bv = BulkViscosity()
    assert bv.damping_fraction(np.array(0.0), 1.0, 1.0) == pytest.approx(0.06)


def test_hourglass_energy_is_reported_for_a_checkerboard():
    mesh = rectangle(1.0, 1.0, 2, 2)
    body = Body(mesh, "block", Quad4R(), SmallStrainElastic(1.0, 0.3))
    i, j = np.rint(mesh.points * 2).astype(int).T
    u = np.column_stack([1e-3 * (-1.0) ** (i + j), np.zeros(mesh.n_points)])
    f, state = body.internal_force(u, None, 0.0, body.initial_state())
    assert state.hourglass_energy == pytest.approx(0.5 * float((f * u).sum()), rel=1e-12)
    none = Body(mesh, "block", Quad4R(hourglass=None), SmallStrainElastic(1.0, 0.3))
    f0, _ = none.internal_force(u, None, 0.0, none.initial_state())
    assert np.abs(f0).max() < 1e-18                          # a true zero-energy mode


def test_von_mises_of_uniaxial_stress():
    mesh = rectangle(1.0, 1.0, 2, 2)
    material = SmallStrainElastic(1.0, 0.0)
    body = Body(mesh, "block", Quad4(), material)
    u = np.column_stack([1e-3 * mesh.points[:, 0], np.zeros(mesh.n_points)])
    np.testing.assert_allclose(body.von_mises(u, body.initial_state()), 1e-3, rtol=1e-12)


def test_inverted_mesh_cell_is_named():
    mesh = rectangle(1.0, 1.0, 2, 1)
    mesh.blocks[0].cells[1] = mesh.blocks[0].cells[1][::-1]      # clockwise
    with pytest.raises(InputError, match="mesh cell 1 of part 'block' is inverted"):
        Body(mesh, "block", Quad4(), saf6060_foam())


def test_inverted_element_during_a_run_raises_numerical_failure():
    mesh = rectangle(1.0, 1.0, 2, 1)
    body = Body(mesh, "block", Quad4R(), saf6060_foam())
    u = np.zeros((mesh.n_points, 2))
    u[mesh.node_sets["top"], 1] = -1.5                           # pushed through the bottom
    with pytest.raises(NumericalFailure, match="inverted element") as info:
        body.internal_force(u, None, 0.0, body.initial_state())
    assert info.value.element == 0



@pytest.mark.parametrize("checked_before", [False, True])
def test_nan_displacement_stops_at_the_element_that_has_it(checked_before):
    """Also after a call whose corners were checked (the corner watch then compares with it)."""
    mesh = rectangle(1.0, 1.0, 2, 1)
    body = Body(mesh, "block", Quad4R(), saf6060_foam())
    u = np.zeros((mesh.n_points, 2))
    if checked_before:
        body.internal_force(u, None, 0.0, body.initial_state())
    only_in_second = int(np.setdiff1d(body.cells[1], body.cells[0])[0])
    u[only_in_second, 0] = np.nan
    with pytest.raises(NumericalFailure) as info:
        body.internal_force(u, None, 0.0, body.initial_state())
    assert info.value.element == 1

def test_element_that_does_not_fit_the_cells():
    mesh = rectangle(1.0, 1.0, 2, 1, cell_type="tri3")
    with pytest.raises(InputError, match="Quad4R does not fit cell_type = 'tri3'"):
        Body(mesh, "block", Quad4R(), saf6060_foam())
    with pytest.raises(InputError, match="thickness"):
        Body(mesh, "block", Tri3(), saf6060_foam(), thickness=0.0)


def test_flanagan_belytschko_step_is_below_the_one_point_eigenvalue_step():
    mesh, _ = distorted_square("quad4", n=4, amount=0.3)
    material = SmallStrainElastic(1e4, 0.3, density=100.0)
    body = Body(mesh, "block", Quad4R(hourglass=None), material, bulk_viscosity=None)
    from seatfem.model.time_step import eigenvalue_time_steps
    M = np.full(body.n_elements, material.lam + 2 * material.mu)
    exact = eigenvalue_time_steps(body.gradients, body.volumes, body.element_mass, M, material.mu)
    bound = body.element_time_steps(np.zeros((mesh.n_points, 2)), body.initial_state())
    assert np.all(bound <= exact * (1 + 1e-12))
    assert np.all(bound >= 0.5 * exact)              # and not uselessly conservative


@pytest.mark.parametrize("element, cell_type", [(Quad4(), "quad4"), (Quad4R("viscous"), "quad4"),
                                                (Tri3(), "tri3")], ids=repr)
def test_damping_matrix_matches_finite_differences_in_velocity(element, cell_type):
    mesh, _ = distorted_square(cell_type, n=3)
    body = Body(mesh, "block", element, saf6060_foam())
    rng = np.random.default_rng(4)
    u = np.column_stack([0.05 * mesh.points[:, 0], -0.2 * mesh.points[:, 1]])
    v = 0.3 * rng.standard_normal(u.shape)
    d = rng.standard_normal(u.shape)
    state = body.initial_state()
    _, _, C, _ = body.tangent(u, v, 1e-4, state)
    h = 1e-7
    fp, _ = body.internal_force(u, v + h * d, 1e-4, state)
    fm, _ = body.internal_force(u, v - h * d, 1e-4, state)
    Cd = C @ d.ravel()
    assert np.linalg.norm((fp - fm).ravel() / (2 * h) - Cd) <= 1e-6 * np.linalg.norm(Cd)
