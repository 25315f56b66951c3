"""Hot-path details of the plane-strain stress: the hyperfoam's divided difference, one F
versus a batch, and the Prony factors a material keeps between calls."""

import numpy as np

import pytest

from seatfem.materials import (NeoHookean, SaintVenantKirchhoff, Viscoelastic, elastic15000,
                               muscle, muscle_polynomial, saf6060, saf6060_foam)
from seatfem.materials.blocks import component_major_zeros, state_as
from seatfem.materials.hyperelastic import kinematics
from seatfem.materials.kinematics import PlaneStrainKinematics, expm1_over, is_plane_strain
from seatfem.materials.pull_back import plane_pull_back


def test_hyperfoam_divided_difference_equals_its_definition_and_limit():
    foam = saf6060_foam()
    lam1 = np.array([1.3, 0.9, 0.5, 1.0 + 1e-9])
    lam2 = np.array([0.7, 0.6, 0.45, 1.0])
    lam = (lam1, lam2, 1.0)
    e = tuple(np.log(x) for x in lam)
    J = lam1 * lam2
    r = foam.principal_response(lam, e, J, np.log(J), pairs=((0, 1),))
    definition = (r.tau[0] - r.tau[1]) / (lam1**2 - lam2**2)
    assert np.allclose(r.theta[0][:3], definition[:3], rtol=1e-12)
    # at equal stretches: θ → Σ μ_i λ^(α_i − 2)
    same = (np.array([0.8, 1.0]), np.array([0.8, 1.0]), 1.0)
    Js = same[0] * same[1]
    rs = foam.principal_response(same, tuple(np.log(x) for x in same), Js, np.log(Js), pairs=((0, 1),))
    limit = sum(m * same[0] ** (a - 2.0) for m, a in zip(foam.mu, foam.alpha))
    assert np.allclose(rs.theta[0], limit, rtol=1e-13)
    assert np.isclose(r.theta[0][3], limit[1], rtol=1e-7)        # λ₁ = 1 + 1e-9, λ₂ = 1


def test_expm1_over_zero_and_scalars():
    d = np.array([0.0, 1e-12, 0.3])
    assert expm1_over(d, 2.0).tolist() == [2.0, expm1_over(1e-12, 2.0), np.expm1(0.6) / 0.3]
    assert float(expm1_over(0.0, 19.8)) == 19.8


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
@pytest.mark.parametrize("component_major", [False, True])
def test_plane_strain_is_recognised_by_its_exact_entries(dtype, component_major):
    """Plane strain needs exact zeros in the four out-of-plane entries and F_zz = 1, whatever
    the memory layout; any other value (a -0.0, a NaN, a tiny shear) sends F to the general
    route, which gives the same stress."""
    def batch():
        F = component_major_zeros((5, 1), (3, 3), dtype) if component_major else \
            np.zeros((5, 1, 3, 3), dtype=dtype)
        F[..., 0, 0], F[..., 0, 1], F[..., 1, 1], F[..., 2, 2] = 1.1, 0.2, 0.9, 1.0
        return F
    assert is_plane_strain(batch())
    for (i, j), value in [((0, 2), 1e-30), ((1, 2), -0.0), ((2, 0), np.nan), ((2, 1), 0.5),
                          ((2, 2), 1.0 + 1e-6), ((2, 2), np.nan)]:
        F = batch()
        F[3, 0, i, j] = value
        assert not is_plane_strain(F), ((i, j), value)
    assert is_plane_strain(np.eye(3, dtype=int)) and not is_plane_strain(2 * np.eye(3, dtype=int))
    F = batch()
    F[2, 0, 1, 2] = -0.0                                     # general route, same stress
    plane, general = (muscle_polynomial().first_piola_kirchhoff(G.astype(np.float64))[0]
                      for G in (batch(), F))
    assert np.allclose(general, plane, rtol=1e-12, atol=1e-9 * np.abs(plane).max())


def test_one_plane_strain_F_gives_the_batch_values():
    rng = np.random.default_rng(0)
    F = np.zeros((6, 3, 3))
    F[:, :2, :2] = np.eye(2) + 0.2 * rng.standard_normal((6, 2, 2))
    F[:, 2, 2] = 1.0
    batch = PlaneStrainKinematics(F)
    for i in range(6):
        one = PlaneStrainKinematics(F[i])
        for name in ("E", "H", "K", "G", "Q", "R", "J", "log_J"):
            assert getattr(one, name) == getattr(batch, name)[i], name
        assert one.lam[1] == batch.lam[1][i] and one.log_lam[1] == batch.log_lam[1][i]


def test_prony_factors_follow_the_increment():
    """A material keeps the latest increment's (a_i, γ_i); another dt must not reuse them."""
    rng = np.random.default_rng(1)
    F = np.zeros((50, 1, 3, 3))
    F[..., :2, :2] = np.eye(2) + 0.1 * rng.standard_normal((50, 1, 2, 2))
    F[..., 2, 2] = 1.0
    kept = saf6060()
    for dt in (1e-4, 3e-2, 1e-4, 0.0):
        P, state = kept.first_piola_kirchhoff(F, None, dt)
        P_fresh, state_fresh = saf6060().first_piola_kirchhoff(F, None, dt)
        assert np.array_equal(P, P_fresh)
        assert all(np.array_equal(a, b) for a, b in zip(state.arms, state_fresh.arms))


def _deformations(plane: bool, n: int = 40) -> np.ndarray:
    """``n`` deformation gradients (n, 1, 3, 3): plane strain, or with out-of-plane terms."""
    rng = np.random.default_rng(2)
    F = np.zeros((n, 1, 3, 3))
    F[..., :2, :2] = np.eye(2) + 0.15 * rng.standard_normal((n, 1, 2, 2))
    F[..., 2, 2] = 1.0
    if not plane:
        F += 0.05 * rng.standard_normal(F.shape)
    return F


@pytest.mark.parametrize("plane", [True, False], ids=["plane strain", "general F"])
@pytest.mark.parametrize("material", [
    saf6060(), muscle(), elastic15000(), saf6060_foam(), muscle_polynomial(),
    SaintVenantKirchhoff(E=1e4, nu=0.3, density=60.0),
    Viscoelastic(NeoHookean(mu=3e3, K=2e4, density=60.0), g=[0.3], tau=[0.1], k=[0.1])],
    ids=["saf6060", "muscle", "elastic15000", "foam alone", "polynomial alone", "svk",
         "prony with g != k"])
def test_stress_and_modulus_equals_the_two_calls_bit_for_bit(material, plane):
    F = _deformations(plane)
    state = material.initial_state(F.shape[:-2])
    if state is not None:                     # a history to relax from
        _, state = material.first_piola_kirchhoff(F[::-1], state, 1e-3)
    P, new = material.first_piola_kirchhoff(F, state, 1e-3)
    M = material.dilatational_modulus(F, new)
    P2, new2, M2 = material.stress_and_modulus(F, state, 1e-3)
    assert np.array_equal(P, P2) and np.array_equal(M, M2) and M.shape == F.shape[:-2]
    if new is not None:
        assert all(np.array_equal(a, b) for a, b in zip(new.arms, new2.arms))
        assert np.array_equal(new.instantaneous, new2.instantaneous)


def test_a_polynomial_stress_takes_no_logarithm_of_the_stretches():
    """``log_lam`` of plane-strain kinematics is evaluated on first use; the polynomial (which
    reads λ_a and ln J only) never uses it, the hyperfoam does."""
    F = _deformations(True)
    kin = kinematics(F)
    muscle_polynomial().response(kin)
    assert "log_lam" not in vars(kin)
    saf6060_foam().response(kin)
    assert "log_lam" in vars(kin)
    e1 = kin.log_lam[0]
    assert np.array_equal(e1, np.log(kin.lam[0]))


def _plane_F(n, seed, scale=0.1):
    rng = np.random.default_rng(seed)
    F = np.zeros((n, 1, 3, 3))
    F[..., :2, :2] = np.eye(2) + scale * rng.standard_normal((n, 1, 2, 2))
    F[..., 2, 2] = 1.0
    return F


@pytest.mark.parametrize("make", [saf6060, muscle, lambda: Viscoelastic(saf6060_foam(), g=[0.3, 0.2],
                                                                        tau=[0.01, 0.1], k=[0.1, 0.05])])
def test_plane_prony_update_runs_on_the_plane_components_and_equals_the_full_one(make):
    """The plane-strain Prony update (first PLANE_COMPONENTS of each tensor) gives bit for bit
    what the update of all six gives; the out-of-plane shears stay exactly 0."""
    material = make()
    state = None
    for step, F in enumerate((_plane_F(40, 2), _plane_F(40, 3), _plane_F(40, 4))):
        kin = kinematics(F)
        r0 = material.base.response(kin).scaled(*material.instantaneous_factors)
        S0, S_vol = plane_pull_back(kin, r0, not material._merged)
        state = material.initial_state(np.shape(kin.J)) if state is None else state
        plane = material._arms(S0, S_vol, state, 1e-3, plane=True)
        full = material._arms(S0, S_vol, state, 1e-3, plane=False)
        assert plane[1].shape[-1] == 4 and full[1].shape[-1] == 6
        assert np.array_equal(plane[1], full[1][..., :4]) and not np.any(full[1][..., 4:])
        for a, b in zip(plane[0], full[0]):
            assert np.array_equal(a, b) and not np.any(a[..., 4:])
        _, state = material.first_piola_kirchhoff(F, state, 1e-3)


def test_an_out_of_plane_history_is_carried_through_a_plane_increment():
    """A history with out-of-plane shear (from a general F) relaxes through a later plane-strain
    increment as the full update says (the plane update applies only to in-plane histories)."""
    material = saf6060()
    F3 = _plane_F(10, 5)
    F3[..., 0, 2] = 0.2                                   # an out-of-plane shear: general route
    _, state = material.first_piola_kirchhoff(F3, None, 1e-3)
    assert np.count_nonzero(state.arms[0][..., 4:]) and not material._in_plane(state)
    F = _plane_F(10, 6)
    _, after = material.first_piola_kirchhoff(F, state, 1e-3)
    a, gamma = material._arm_factors(1e-3)
    for i, arm in enumerate(after.arms):                  # Q_i ← a_i Q_i + γ_i g_i (0 − S0_old)
        expected = a[i] * state.arms[i][..., 4:] - gamma[i] * material._g[i] * state.instantaneous[..., 4:]
        assert np.allclose(arm[..., 4:], expected, rtol=1e-12, atol=0.0)
        assert np.count_nonzero(arm[..., 4:])


def test_in_plane_flag_follows_the_history():
    """``in_plane`` vouches for zero yz, xz: set by plane-strain increments of an in-plane history,
    cleared by a general F and by anything that maps the arrays (state_as, blocks)."""
    material = saf6060()
    state = material.initial_state((10, 1))
    assert state.in_plane
    _, state = material.first_piola_kirchhoff(_plane_F(10, 7), state, 1e-3)
    assert state.in_plane
    assert not state_as(state, np.float32).in_plane
    F3 = _plane_F(10, 8)
    F3[..., 1, 2] = 0.1
    _, state = material.first_piola_kirchhoff(F3, state, 1e-3)
    assert not state.in_plane
    _, state = material.first_piola_kirchhoff(_plane_F(10, 9), state, 1e-3)
    assert not state.in_plane and np.count_nonzero(state.arms[0][..., 4:])


@pytest.mark.parametrize("make", [saf6060, muscle])
def test_plane_outputs_start_uninitialised_and_have_exact_zeros_out_of_plane(make):
    """The plane-strain P and S₀ are written into uninitialised arrays: the entries plane strain
    leaves 0 are zeroed explicitly. Memory filled with NaN and freed just before the call (which
    the allocator usually hands back) must not show through."""
    material, F = make(), _plane_F(300, 11)
    for _ in range(3):
        junk = np.full(300 * 9 * 4, np.nan)
        del junk
        P, state = material.first_piola_kirchhoff(F, None, 1e-3)
        assert np.isfinite(P).all() and np.isfinite(state.instantaneous).all()
        for i, j in ((0, 2), (1, 2), (2, 0), (2, 1)):
            assert not np.any(P[..., i, j])
        assert not np.any(state.instantaneous[..., 4:])
