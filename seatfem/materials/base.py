"""The one interface every material implements.

A material maps a deformation gradient F (and, if it has memory, a state and a time increment)
to stress. All arrays are vectorised over leading dimensions ``...`` — in the elements these are
``(n_elements, n_quadrature_points)``.

Calls are pure: the given state is never changed; the new state is returned.
"""

from __future__ import annotations

from abc import ABC, abstractmethod

import numpy as np

from seatfem.errors import check_range


class Material(ABC):
    """Abstract material.

    Attributes
    ----------
    density : float
        Mass density in the reference configuration, kg/m³.
    """

    density: float

    def __init__(self, density: float):
        self.density = check_range("density", density, 0.0, low_open=True)

    # --- state ---------------------------------------------------------------------------
    def initial_state(self, shape: tuple[int, ...]):
        """State of an undeformed, unloaded point for leading shape ``shape``; None if stateless."""
        return None

    # --- stress --------------------------------------------------------------------------
    @abstractmethod
    def first_piola_kirchhoff(self, F: np.ndarray, state=None, dt: float = 0.0):
        """First Piola–Kirchhoff stress.

        Parameters
        ----------
        F : (..., 3, 3) deformation gradient
        state : the state at the start of the increment (None for stateless models)
        dt : float, time increment in s

        Returns
        -------
        P : (..., 3, 3) in Pa
        new_state : the state at the end of the increment (None for stateless models)
        """

    @abstractmethod
    def stress_and_tangent(self, F: np.ndarray, state=None, dt: float = 0.0):
        """Stress and consistent tangent ``A_iJkL = ∂P_iJ/∂F_kL``.

        Returns
        -------
        P : (..., 3, 3) Pa
        A : (..., 3, 3, 3, 3) Pa (algorithmic for models with memory, for this ``dt``)
        new_state
        """

    def cauchy_stress(self, F: np.ndarray, state=None, dt: float = 0.0) -> np.ndarray:
        """Cauchy stress ``σ = P Fᵀ / det F``, shape (..., 3, 3) in Pa."""
        P, _ = self.first_piola_kirchhoff(F, state, dt)
        return P @ np.swapaxes(F, -1, -2) / np.linalg.det(F)[..., None, None]

    @abstractmethod
    def dilatational_modulus(self, F: np.ndarray, state=None) -> np.ndarray:
        """Current (instantaneous) P-wave modulus ``M ≈ K_t + 4/3 G_t`` in Pa, shape (...).

        The explicit stable step uses the wave speed ``c_d = √(M/ρ)``.
        """

    def stress_and_modulus(self, F: np.ndarray, state=None, dt: float = 0.0):
        """:meth:`first_piola_kirchhoff` and the :meth:`dilatational_modulus` at the same F.

        An explicit body that refreshes its bulk viscosity's wave speeds asks for both at once;
        a material that can share the kinematics and the principal response between the two
        (the hyperelastic ones, and the Prony series on top of them) overrides this, with the
        same numbers as the two calls. This default makes the two calls, the modulus at the
        new state.

        Returns
        -------
        P : (..., 3, 3) Pa
        new_state
        M : (...) Pa
        """
        P, new_state = self.first_piola_kirchhoff(F, state, dt)
        return P, new_state, self.dilatational_modulus(F, new_state)

    # --- small-strain constants ----------------------------------------------------------
    @property
    @abstractmethod
    def shear_modulus(self) -> float:
        """Small-strain (instantaneous) shear modulus μ0 in Pa."""

    @property
    @abstractmethod
    def bulk_modulus(self) -> float:
        """Small-strain (instantaneous) bulk modulus K0 in Pa."""

    @property
    def youngs_modulus(self) -> float:
        """Small-strain Young's modulus ``E0 = 9 K0 μ0 / (3 K0 + μ0)`` in Pa."""
        K, G = self.bulk_modulus, self.shear_modulus
        return 9.0 * K * G / (3.0 * K + G)

    @property
    def poissons_ratio(self) -> float:
        """Small-strain Poisson's ratio ``ν0 = (3 K0 − 2 μ0) / (2 (3 K0 + μ0))``."""
        K, G = self.bulk_modulus, self.shear_modulus
        return (3.0 * K - 2.0 * G) / (2.0 * (3.0 * K + G))

    @property
    def name(self) -> str:
        """Short human-readable name used in warnings and figures."""
        return type(self).__name__
