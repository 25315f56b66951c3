"""Material models: interface contract, fast paths agree with the general path, bad input."""

import numpy as np
import pytest

from seatfem.errors import InputError, NumericalFailure
from seatfem.materials import (Hyperfoam, LinearElastic, NeoHookean, Polynomial, SaintVenantKirchhoff,
                               Viscoelastic, elastic20000, muscle, muscle_polynomial, saf6060, saf6060_foam)
from seatfem.materials import blocks
from seatfem.materials.kinematics import GeneralKinematics
from seatfem.materials.principal import general_stress, general_tangent
from seatfem.verification.materials import measured_small_strain_constants

MODELS = [saf6060_foam(), muscle_polynomial(), NeoHookean(1e3, 2e4, 1.0), LinearElastic(20e3, 0.3, 60.0),
          SaintVenantKirchhoff(20e3, 0.3, 60.0), saf6060(), muscle(), elastic20000()]


def plane_F(n, seed=0, scale=0.2):
    rng = np.random.default_rng(seed)
    F = np.zeros((n, 3, 3))
    F[:, :2, :2] = np.eye(2) + scale * rng.standard_normal((n, 2, 2))
    F[:, 2, 2] = 1.0
    return F[np.linalg.det(F) > 0.2]


@pytest.mark.parametrize("material", MODELS[:5], ids=lambda m: m.name)
def test_plane_strain_closed_form_equals_eigen_route(material):
    F = plane_F(20)
    F[0, :2, :2] = np.diag([0.7, 0.7])                     # equal in-plane stretches
    F[1, :2, :2] = np.eye(2)
    P, A, _ = material.stress_and_tangent(F)
    kin = GeneralKinematics(F)
    r = material.response(kin, tangent=True)
    assert np.allclose(P, general_stress(kin, r), rtol=0, atol=1e-12 * np.abs(P).max())
    assert np.allclose(A, general_tangent(kin, r), rtol=0, atol=1e-12 * np.abs(A).max())


@pytest.mark.parametrize("material", [saf6060(), muscle(), Viscoelastic(LinearElastic(2e4, 0.3, 60.0),
                                                                          [0.3, 0.2], [0.01, 0.1], k=[0.1, 0.0])],
                         ids=lambda m: m.name)
def test_viscoelastic_fast_stress_path_equals_tangent_path(material):
    F1, F2 = plane_F(30, 1), plane_F(30, 2)
    n = min(len(F1), len(F2))
    state = material.initial_state((n,))
    _, state = material.first_piola_kirchhoff(F1[:n], state, 0.004)
    P_fast, s_fast = material.first_piola_kirchhoff(F2[:n], state, 0.003)
    P_slow, _, s_slow = material.stress_and_tangent(F2[:n], state, 0.003)
    assert np.allclose(P_fast, P_slow, rtol=0, atol=1e-12 * np.abs(P_slow).max())
    for fast, slow in zip(s_fast.arms, s_slow.arms):
        assert np.allclose(fast, slow, rtol=0, atol=1e-12 * np.abs(slow).max())


def test_calls_are_pure_and_state_keeps_leading_shape():
    m = saf6060()
    F = plane_F(12).reshape(-1, 2, 3, 3)[:5]
    state = m.initial_state((5, 2))
    before = [a.copy() for a in state.arms]
    P, new = m.first_piola_kirchhoff(F, state, 1e-3)
    assert P.shape == (5, 2, 3, 3) and new.instantaneous.shape == (5, 2, 6)
    assert len(new.arms) == 2 and new.arms[0].shape == (5, 2, 6)
    assert all(np.array_equal(a, b) for a, b in zip(state.arms, before))


@pytest.mark.parametrize("material", [saf6060(), Viscoelastic(LinearElastic(2e4, 0.3, 60.0), [0.3, 0.2],
                                                               [0.01, 0.1], k=[0.1, 0.0]), muscle_polynomial()],
                         ids=lambda m: m.name)
def test_blockwise_evaluation_equals_one_block(material, monkeypatch):
    F = plane_F(300, 4).reshape(-1, 1, 3, 3)
    F[5, 0] = np.eye(3) + 0.1 * np.arange(9).reshape(3, 3) / 9       # one general 3D point
    state = material.initial_state(F.shape[:2])
    one = material.first_piola_kirchhoff(F, state, 1e-3)
    one_tangent = material.stress_and_tangent(F, state, 1e-3)
    monkeypatch.setattr(blocks, "STRESS_BLOCK", 7)
    monkeypatch.setattr(blocks, "TANGENT_BLOCK", 7)
    blocked = material.first_piola_kirchhoff(F, state, 1e-3)
    blocked_tangent = material.stress_and_tangent(F, state, 1e-3)
    # the batch with a 3D point takes the eigen route everywhere, the blocks only where needed:
    # the two routes agree to round-off
    assert np.allclose(one[0], blocked[0], rtol=0, atol=1e-12 * np.abs(one[0]).max())
    assert np.allclose(one_tangent[1], blocked_tangent[1], rtol=0, atol=1e-12 * np.abs(one_tangent[1]).max())
    if state is not None:
        for a, b in zip(one[1].arms, blocked[1].arms):
            assert np.allclose(a, b, rtol=0, atol=1e-12 * np.abs(a).max())


def test_inverted_point_is_named_with_its_index(monkeypatch):
    monkeypatch.setattr(blocks, "STRESS_BLOCK", 4)
    F = np.tile(np.eye(3), (6, 2, 1, 1))
    F[4, 1, 0, 0] = -0.5
    with pytest.raises(NumericalFailure, match=r"point \(4, 1\)") as error:
        saf6060_foam().first_piola_kirchhoff(F)
    assert error.value.element == 4


def test_small_strain_dilatational_modulus_is_K_plus_four_thirds_G():
    for m in MODELS:
        M = m.dilatational_modulus(np.eye(3)[None])
        assert M[0] == pytest.approx(m.bulk_modulus + 4 * m.shear_modulus / 3, rel=1e-12)


def test_long_term_moduli_are_scaled_to_instantaneous():
    base = LinearElastic(15e3, 0.3, 60.0)
    long_term = Viscoelastic(base, [0.3, 0.2], [0.01, 0.1], k=[0.3, 0.2])
    instantaneous = Viscoelastic(base, [0.3, 0.2], [0.01, 0.1], k=[0.3, 0.2], moduli="instantaneous")
    assert long_term.shear_modulus == pytest.approx(2 * base.shear_modulus)
    assert instantaneous.shear_modulus == pytest.approx(base.shear_modulus)


def test_svk_softens_in_compression_where_hencky_does_not():
    """Teaching fact: SVK's uniaxial-strain nominal stress peaks at λ = 1/√3 and returns to 0."""
    lam = np.linspace(0.05, 1.0, 400)
    F = np.tile(np.eye(3), (lam.size, 1, 1))
    F[:, 1, 1] = lam
    P_svk = SaintVenantKirchhoff(20e3, 0.3, 60.0).first_piola_kirchhoff(F)[0][:, 1, 1]
    P_hencky = LinearElastic(20e3, 0.3, 60.0).first_piola_kirchhoff(F)[0][:, 1, 1]
    assert lam[np.argmin(P_svk)] == pytest.approx(1 / np.sqrt(3), abs=3e-3)
    assert np.all(np.diff(P_hencky) > 0)


@pytest.mark.parametrize("make, match", [
    (lambda: Hyperfoam([1e3], [-2.0], [0.0], 60.0), "mu\\[0\\]\\*alpha\\[0\\]"),
    (lambda: Hyperfoam([1e3], [2.0], [-0.4], 60.0), "beta\\[0\\]"),
    (lambda: Hyperfoam([1e3, 1e3], [2.0], [0.0], 60.0), "lengths"),
    (lambda: Hyperfoam([1e3] * 7, [2.0] * 7, [0.0] * 7, 60.0), "lengths"),
    (lambda: Polynomial(C10=1e3, D1=-1.0, density=1.0), "D1"),
    (lambda: LinearElastic(-1.0, 0.3, 1.0), "E = "),
    (lambda: LinearElastic(1.0, 0.5, 1.0), "nu = "),
    (lambda: LinearElastic(1.0, -1.0, 1.0), "nu = "),
    (lambda: LinearElastic(1.0, 0.3, 0.0), "density"),
    (lambda: Viscoelastic(saf6060_foam(), [0.6, 0.4], [1.0, 2.0]), "sum\\(g\\)"),
    (lambda: Viscoelastic(saf6060_foam(), [0.3], [0.0]), "tau\\[0\\]"),
    (lambda: Viscoelastic(saf6060_foam(), [0.3, 0.1], [1.0]), "lengths"),
    (lambda: Viscoelastic(saf6060_foam(), [0.3], [1.0], moduli="long"), "moduli"),
])
def test_bad_parameters_raise_one_line_input_errors(make, match):
    with pytest.raises(InputError, match=match) as error:
        make()
    assert isinstance(error.value, ValueError) and "\n" not in str(error.value)


@pytest.mark.parametrize("material", MODELS, ids=lambda m: m.name)
def test_small_strain_constants_of_every_model_match_its_declared_moduli(material):
    """μ0 and K0 from the tangent at F = I, E0 and ν0 from a ±1e-6 uniaxial test with free faces."""
    base = getattr(material, "base", material)     # uniaxial test of a viscoelastic one: its base law
    mu0, K0, _, _ = measured_small_strain_constants(material)
    _, _, E0, nu0 = measured_small_strain_constants(base)
    assert mu0 == pytest.approx(material.shear_modulus, rel=1e-10)
    assert K0 == pytest.approx(material.bulk_modulus, rel=1e-10)
    assert E0 == pytest.approx(base.youngs_modulus, rel=1e-6)
    assert nu0 == pytest.approx(base.poissons_ratio, rel=1e-6, abs=1e-9)


def test_docstring_examples_of_the_materials_hold():
    import doctest
    import importlib
    import pkgutil

    import seatfem.materials as package
    modules = [package] + [importlib.import_module(f"seatfem.materials.{m.name}")
                           for m in pkgutil.iter_modules(package.__path__)]
    failures = sum(doctest.testmod(module, verbose=False).failed for module in modules)
    assert failures == 0
