"""Newton–Raphson and the sparse direct solver on small algebraic problems."""

import numpy as np
import pytest
import scipy.sparse as sp

from seatfem.errors import InputError, NumericalFailure
from seatfem.integrators.linear_solver import SingularSystem, SuperLU
from seatfem.integrators.newton import newton


def spring_chain(n=5, k3=50.0, load=3.0):
    """n cubic-hardening springs in a chain, fixed at the wall, loaded at the tip.

    Spring force s(e) = e + k3 e³; the exact tip elongation per spring solves s(e) = load.
    """
    def fun(x):
        e = np.diff(np.concatenate([[0.0], x]))
        s = e + k3 * e**3
        ds = 1.0 + 3.0 * k3 * e**2
        r = np.zeros(n)
        r += s
        r[:-1] -= s[1:]
        r[-1] -= load
        main = ds.copy()
        main[:-1] += ds[1:]
        J = sp.diags([main, -ds[1:], -ds[1:]], [0, 1, -1], format="csr")
        return r, J
    roots = np.roots([k3, 0.0, 1.0, -load])
    e_exact = float(roots[np.abs(roots.imag) < 1e-12].real[0])
    return fun, e_exact * np.arange(1, n + 1)


def test_newton_solves_chain_and_converges_quadratically():
    fun, exact = spring_chain()
    result = newton(fun, np.zeros(5), line_search=False)
    assert result.converged
    np.testing.assert_allclose(result.x, exact, rtol=1e-10)
    r = np.array(result.residual_norms)
    # quadratic: r_{k+1} / r_k^2 stays bounded in the last iterations, and the rate tends to 2
    rates = np.log(r[2:-1] / r[1:-2]) / np.log(r[1:-2] / r[:-3])
    assert rates[-1] > 1.8


def test_line_search_rescues_an_overshooting_start():
    fun = lambda x: (np.arctan(x), sp.csr_matrix(np.diag(1.0 / (1.0 + x**2))))
    plain = newton(fun, np.array([3.0]), line_search=False, max_iterations=3)
    # classic divergence of Newton on arctan from |x0| > 1.39: |x| grows every iteration
    assert not plain.converged and np.all(np.diff(plain.residual_norms) > 0)
    searched = newton(fun, np.array([3.0]))
    assert searched.converged and abs(searched.x[0]) < 1e-8
    assert min(searched.step_lengths) < 1.0


def test_already_balanced_start_takes_no_iteration():
    fun, _ = spring_chain(load=0.0)
    result = newton(fun, np.zeros(5))
    assert result.converged and result.iterations == 0


def test_singular_matrix_names_the_free_equations():
    K = sp.block_diag([sp.csr_matrix([[2.0, -1.0], [-1.0, 2.0]]),
                       sp.csr_matrix([[1.0, -1.0], [-1.0, 1.0]])]).tocsr()
    with pytest.raises(SingularSystem, match="unconstrained") as info:
        SuperLU().solve(K, np.ones(4))
    assert list(info.value.equations) == [2, 3]
    assert isinstance(info.value, NumericalFailure)


def test_unsymmetric_and_symmetric_solves_agree():
    rng = np.random.default_rng(1)
    A = sp.random(40, 40, density=0.1, random_state=2) + 10 * sp.identity(40)
    S = (A + A.T).tocsr()
    b = rng.standard_normal(40)
    for K in (A.tocsr(), S):
        for ordering in SuperLU.orderings:
            x = SuperLU(ordering=ordering).solve(K, b)
            np.testing.assert_allclose(K @ x, b, atol=1e-11)


def test_bad_solver_input():
    with pytest.raises(InputError, match="ordering"):
        SuperLU(ordering="AMD")
    with pytest.raises(InputError, match="b.shape"):
        SuperLU().solve(sp.identity(3, format="csr"), np.ones(2))


def test_only_the_warnings_at_the_returned_point_are_passed_on():
    import warnings

    def fun(x):                    # r = x³ − 8; warns wherever x > 2.5 and at the root
        if x[0] > 2.5:
            warnings.warn(f"trial point {x[0]:.3g}", RuntimeWarning)
        if abs(x[0] - 2.0) < 1e-6:
            warnings.warn("at the root", UserWarning)
        return x**3 - 8.0, sp.csr_matrix(np.diag(3.0 * x**2))

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = newton(fun, np.array([1.0]), line_search=False)   # 1 → 3.33 → … → 2
    assert result.converged
    assert [str(w.message) for w in caught] == ["at the root"]
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = newton(fun, np.array([1.0]), line_search=False, max_iterations=1)
    assert not result.converged and caught == []     # a failed solve passes none on
