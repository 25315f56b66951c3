"""Static solver: load stepping, cut-back, residual history, reactions and bad input."""

import numpy as np
import pytest

from seatfem.elements import Quad4
from seatfem.errors import InputError, NumericalFailure
from seatfem.integrators.static import Static
from seatfem.materials.neohookean import NeoHookean
from seatfem.mesh import rectangle
from seatfem.model import Dirichlet, Model, NodalLoad, Ramp
from seatfem.model.body import Body
from seatfem.verification.element_convergence import SmallStrainElastic
from seatfem.materials import saf6060_foam
from seatfem.verification.elements import foam_block_model


def test_reactions_balance_the_applied_load_and_history_is_kept():
    mesh = rectangle(1.0, 0.2, 10, 2)
    body = Body(mesh, "block", Quad4(), NeoHookean(mu=1e5, K=3e5, density=60.0))
    left, right = mesh.node_sets["left"], mesh.node_sets["right"]
    model = Model(mesh, [body], gravity=(0.0, -9.81),
                  dirichlet=[Dirichlet(left, 0), Dirichlet(left, 1)],
                  loads=[NodalLoad(right, 1, -2.0)])
    seen = []
    result = Static(model, 4, ramp_loads=True).solve(
        1.0, on_increment=lambda t, q, s, r: seen.append(t))
    assert seen == pytest.approx([0.25, 0.5, 0.75, 1.0])
    assert all(len(i.residual_norms) >= 2 for i in result.accepted)
    total_load = -2.0 * right.size - 9.81 * 60.0 * 0.2
    p = model.prescribed(1.0).dofs
    y = p[p % 2 == 1]
    assert result.reactions[y].sum() == pytest.approx(-total_load, rel=1e-7)


def sticking_platens(strain):
    """A foam block glued to both platens: it barrels, so the predictor is not exact."""
    mesh = rectangle(0.2, 0.08, 8, 4)
    body = Body(mesh, "block", Quad4(), saf6060_foam())
    bottom, top = mesh.node_sets["bottom"], mesh.node_sets["top"]
    return Model(mesh, [body], gravity=(0.0, 0.0), dirichlet=[
        Dirichlet(bottom, 0), Dirichlet(bottom, 1), Dirichlet(top, 0),
        Dirichlet(top, 1, Ramp(0.0, 1.0, -strain * 0.08))])


def test_cut_back_recovers_from_a_too_large_step():
    model = sticking_platens(0.7)
    result = Static(model, 1, max_iterations=2).solve(1.0)
    failed = [i for i in result.increments if not i.converged]
    assert failed, "one 70 % step with 2 iterations should need a cut-back"
    reference = Static(model, 16).solve(1.0)
    np.testing.assert_allclose(result.reactions, reference.reactions, atol=1e-8 * np.abs(
        reference.reactions).max())
    assert result.t == 1.0 and result.increments[-1].converged


def test_cut_back_gives_up_with_a_numerical_failure():
    model = sticking_platens(0.5)
    with pytest.raises(NumericalFailure, match="cut-backs"):
        Static(model, 1, max_iterations=1, max_cutbacks=2).solve(1.0)


def test_unconstrained_body_is_named():
    mesh = rectangle(1.0, 1.0, 2, 2)
    body = Body(mesh, "block", Quad4(), SmallStrainElastic(1.0, 0.3))
    top = mesh.node_sets["top"]
    model = Model(mesh, [body], gravity=(0.0, 0.0),
                  dirichlet=[Dirichlet(top, 1, Ramp(0.0, 1.0, -0.01))])   # free in x
    with pytest.raises(InputError, match="system is unconstrained: no stiffness at node"):
        Static(model, 2).solve(1.0)


def test_empty_dirichlet_set_and_bad_steps():
    with pytest.raises(InputError, match="empty"):
        Dirichlet(np.array([], dtype=int), 0)
    _, model, _ = foam_block_model(2, 1, 0.1)
    with pytest.raises(InputError, match="steps"):
        Static(model, 0)
    with pytest.raises(InputError, match="cutback"):
        Static(model, 2, cutback=1.5)


def test_static_works_on_any_mechanical_system():
    from seatfem.verification.spring_chain import SpringChain
    k = np.array([100.0, 200.0, 400.0])
    chain = SpringChain(stiffness=k, fixed=[0], load=lambda t: np.array([0.0, 0.0, 0.0, 6.0 * t]))
    result = Static(chain, 3).solve(1.0)
    # springs in series carry the same force 6 N: q_i = Σ_(e < i) 6 / k_e
    np.testing.assert_allclose(result.q, np.concatenate([[0.0], np.cumsum(6.0 / k)]), rtol=1e-12)
    assert result.reactions[0] == pytest.approx(-6.0, rel=1e-12)    # the wall pulls back
    assert all(i.iterations == 0 for i in result.accepted)   # the linear predictor is exact
