"""Drucker warning, material-point driver and fitting."""

import numpy as np
import pytest

from seatfem.materials import Hyperfoam, Polynomial, muscle, saf6060, saf6060_foam
from seatfem.materials import driver
from seatfem.materials.fitting import fit_hyperfoam, fit_polynomial
from seatfem.materials.modes import mode_stretches, nominal_stress
from seatfem.materials.stability import DruckerWarning, check_strain_range


def test_strain_range_warning_names_material_and_element():
    F = np.tile(np.eye(3), (3, 4, 1, 1))
    F[2, 1, 0, 0] = 1.6                      # 60 % planar tension: outside the muscle's band
    with pytest.warns(DruckerWarning, match=r"Viscoelastic\(Polynomial\) in muscle: 1 material points .* elements 2"):
        unstable = check_strain_range(muscle(), F, where="muscle")
    assert unstable.sum() == 1 and unstable[2, 1]


def test_driver_uniaxial_matches_the_vectorised_mode_solution():
    foam = saf6060_foam()
    strains = np.array([-0.6, -0.3, 0.0, 0.4])
    history = driver.uniaxial(foam, 1 + strains)
    assert np.allclose(history.P[:, 1, 1], 0.0, atol=1e-8 * foam.shear_modulus)
    assert np.allclose(history.P[:, 0, 0], nominal_stress(foam, "uniaxial", strains), rtol=1e-9, atol=1e-9)
    assert np.allclose(history.F[:, 1, 1], mode_stretches(foam, "uniaxial", strains)[:, 1], rtol=1e-9)


def test_driver_planar_keeps_the_free_direction_stress_free_with_memory():
    history = driver.planar(muscle(), np.linspace(1.0, 1.2, 11), np.linspace(0.0, 1.0, 11))
    assert np.abs(history.P[:, 2, 2]).max() < 1e-8 * np.abs(history.P).max()
    assert np.allclose(history.F[:, 1, 1], 1.0)


def test_volumetric_and_confined_curves_are_compressive_for_compression():
    lam = np.linspace(1.0, 0.5, 6)
    for curve in (driver.volumetric, driver.confined):
        h = curve(saf6060(), lam, np.linspace(0, 1, 6))
        assert (h.pressure[1:] > 0).all()


def test_fit_hyperfoam_recovers_a_known_curve():
    true = Hyperfoam([5e3, -1e3], [12.0, -3.0], [0.0, 0.0], 60.0)
    strain = np.linspace(-0.7, 1.0, 25)
    result = fit_hyperfoam((strain, nominal_stress(true, "uniaxial", strain)), order=2, poisson=0.0)
    assert result.rms_relative_error < 1e-8
    assert sorted(result.material.alpha) == pytest.approx([-3.0, 12.0], rel=1e-5)
    assert {r.mode for r in result.stability} == {"uniaxial", "equibiaxial", "planar"}


def test_fit_polynomial_recovers_known_constants_with_planar_data():
    true = Polynomial(C10=80e3, C01=-20e3, C20=10e3, C11=-5e3, C02=3e3, D1=1e-6, density=1000.0)
    strain = np.linspace(-0.3, 0.3, 21)
    uniaxial = (strain, nominal_stress(true, "uniaxial", strain))
    planar = (strain, nominal_stress(true, "planar", strain))
    result = fit_polynomial(uniaxial, order=2, planar=planar, D1=1e-6)
    fitted = result.material
    assert [fitted.C10, fitted.C01, fitted.C20, fitted.C11, fitted.C02] == pytest.approx(
        [80e3, -20e3, 10e3, -5e3, 3e3], rel=1e-5, abs=1.0)


def test_fit_hyperfoam_with_volumetric_data_recovers_beta():
    true = Hyperfoam([5e3], [8.0], [0.1], 60.0)
    strain, J = np.linspace(-0.7, 1.0, 25), np.linspace(0.3, 1.5, 10)
    pressure = -true.principal_kirchhoff(np.cbrt(J)[:, None] * np.ones(3))[:, 0] / J
    result = fit_hyperfoam((strain, nominal_stress(true, "uniaxial", strain)), order=1, volumetric=(J, pressure))
    assert result.material.beta[0] == pytest.approx(0.1, rel=1e-6)
    assert result.material.alpha[0] == pytest.approx(8.0, rel=1e-6)


def test_fit_polynomial_with_volumetric_data_recovers_D1():
    true = Polynomial(C10=80e3, C01=-20e3, D1=1e-5, density=1000.0)
    strain, J = np.linspace(-0.3, 0.3, 15), np.linspace(0.9, 1.1, 7)
    pressure = -true.principal_kirchhoff(np.cbrt(J)[:, None] * np.ones(3))[:, 0] / J
    result = fit_polynomial((strain, nominal_stress(true, "uniaxial", strain)), order=1, volumetric=(J, pressure))
    assert result.material.D1 == pytest.approx(1e-5, rel=1e-6)
    assert [result.material.C10, result.material.C01] == pytest.approx([80e3, -20e3], rel=1e-6)
