"""Isotropic hyperelastic materials written in principal stretches.

A subclass provides only :meth:`Hyperelastic.principal_response` (τ_a, θ_ab and, for the
tangent, ∂τ_a/∂e_b) and :meth:`Hyperelastic.principal_energy`; this class turns them into
stresses and tangents for plane-strain and general F (see :mod:`seatfem.materials.principal`).
"""

from __future__ import annotations

from abc import abstractmethod

import numpy as np

from seatfem.materials import blocks
from seatfem.materials.base import Material
from seatfem.materials.blocks import blockwise, fill
from seatfem.materials.kinematics import PAIRS, GeneralKinematics, PlaneStrainKinematics, is_plane_strain
from seatfem.materials.principal import (PrincipalResponse, dilatational_modulus, general_stress,
                                         general_tangent, plane_strain_stress, plane_strain_tangent)


def kinematics(F: np.ndarray):
    """Plane-strain closed form when F allows it, otherwise the eigen-decomposition route."""
    return PlaneStrainKinematics(F) if is_plane_strain(F) else GeneralKinematics(F)


def stress_from_response(kin, response: PrincipalResponse, out: np.ndarray | None = None) -> np.ndarray:
    """P (..., 3, 3) from a principal response, by the route that matches ``kin`` (into ``out``)."""
    if kin.plane:
        return plane_strain_stress(kin, response, out)
    P = general_stress(kin, response)
    if out is None:
        return P
    out[...] = P
    return out


def tangent_from_response(kin, response: PrincipalResponse) -> np.ndarray:
    """A (..., 3, 3, 3, 3) from a principal response with ``dtau``."""
    return plane_strain_tangent(kin, response) if kin.plane else general_tangent(kin, response)


class Hyperelastic(Material):
    """Stateless isotropic hyperelastic material ``W(λ₁, λ₂, λ₃)``; ``τ_a = ∂W/∂e_a``."""

    #: whether :meth:`principal_response` and :meth:`principal_energy` read the logarithmic
    #: stretches ``log_lam``; a model that does not (one written in λ_a and ln J) sets it False
    #: and receives None there, and plane-strain kinematics then skip the logarithm of λ₁
    reads_log_stretches: bool = True

    @abstractmethod
    def principal_response(self, lam: tuple, log_lam: tuple, J, log_J, *, pairs=PAIRS,
                           tangent: bool | str = False) -> PrincipalResponse:
        """Principal Kirchhoff stresses (and divided differences θ for ``pairs``, and ∂τ_a/∂e_b).

        Parameters
        ----------
        lam, log_lam : tuples of three arrays (...) or floats: λ_a and e_a = ln λ_a (log_lam
            None for a model whose :attr:`reads_log_stretches` is False)
        J, log_J : (...) arrays: det F and ln det F
        pairs : index pairs for θ_ab
        tangent : also return ``dtau``; ``"diagonal"``: only its diagonal ``dtau[a][a]`` is needed
            (a model may then leave the other entries as None)
        """

    @abstractmethod
    def principal_energy(self, lam: tuple, log_lam: tuple, J, log_J) -> np.ndarray:
        """Strain energy per unit reference volume W in J/m³, shape (...)."""

    def _log_stretches(self, kin):
        """``kin.log_lam`` for a model that reads it, else None (see :attr:`reads_log_stretches`)."""
        return kin.log_lam if self.reads_log_stretches else None

    # --- the Material interface --------------------------------------------------------------
    def response(self, kin, *, tangent: bool = False) -> PrincipalResponse:
        """Principal response at the stretches of ``kin``; a stress alone needs θ₁₂ (plane strain)
        or no θ at all (eigen route)."""
        pairs = PAIRS if tangent else (PAIRS[:1] if kin.plane else ())
        return self.principal_response(kin.lam, self._log_stretches(kin), kin.J, kin.log_J,
                                       pairs=pairs, tangent=tangent)

    def _stress_kernel(self, F, state, dt, out=None):
        kin = kinematics(F)
        return stress_from_response(kin, self.response(kin), None if out is None else out[0]), None

    def _stress_modulus_kernel(self, F, state, dt, out=None):
        kin = kinematics(F)
        r = self.wave_response(kin, with_stress=True)
        results = stress_from_response(kin, r), None, dilatational_modulus(r)
        return results if out is None else fill(out, results)

    def _tangent_kernel(self, F, state, dt, out=None):
        kin = kinematics(F)
        r = self.response(kin, tangent=True)
        results = stress_from_response(kin, r), tangent_from_response(kin, r), None
        return results if out is None else fill(out, results)

    def first_piola_kirchhoff(self, F, state=None, dt=0.0):
        return blockwise(self._stress_kernel, F, None, dt, block=blocks.STRESS_BLOCK)

    def stress_and_tangent(self, F, state=None, dt=0.0):
        return blockwise(self._tangent_kernel, F, None, dt, block=blocks.TANGENT_BLOCK)

    def wave_response(self, kin, full: bool = False, with_stress: bool = False
                      ) -> PrincipalResponse:
        """τ_a and (at least) the diagonal of ∂τ_a/∂e_b: all the dilatational modulus needs;
        ``full`` asks for every entry of ∂τ_a/∂e_b, ``with_stress`` also for the θ a stress
        needs (θ₁₂ in plane strain), so that one response serves a stress and its modulus
        (its τ and θ are those of :meth:`response`)."""
        pairs = PAIRS[:1] if with_stress and kin.plane else ()
        return self.principal_response(kin.lam, self._log_stretches(kin), kin.J, kin.log_J,
                                       pairs=pairs, tangent=True if full else "diagonal")

    def _modulus_kernel(self, F, state, out=None):
        results = (dilatational_modulus(self.wave_response(kinematics(F))),)
        return results if out is None else fill(out, results)

    def dilatational_modulus(self, F, state=None):
        return blockwise(self._modulus_kernel, F, None, block=blocks.STRESS_BLOCK)[0]

    def stress_and_modulus(self, F, state=None, dt=0.0):
        return blockwise(self._stress_modulus_kernel, F, None, dt, block=blocks.STRESS_BLOCK)

    def strain_energy(self, F: np.ndarray) -> np.ndarray:
        """Strain energy density W(F) in J/m³, shape (...)."""
        kin = kinematics(F)
        return self.principal_energy(kin.lam, self._log_stretches(kin), kin.J, kin.log_J)

    def principal_kirchhoff(self, lam: np.ndarray) -> np.ndarray:
        """Principal Kirchhoff stresses for principal stretches ``lam`` (..., 3); returns (..., 3)."""
        lam = np.asarray(lam, dtype=float)
        ls = tuple(lam[..., a] for a in range(3))
        logs = tuple(np.log(x) for x in ls)
        J = ls[0] * ls[1] * ls[2]
        r = self.principal_response(ls, logs, J, np.log(J))
        return np.stack([np.broadcast_to(t, J.shape) for t in r.tau], axis=-1)

    def principal_tangent(self, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(τ (..., 3), θ (..., 3) for kinematics.PAIRS, D = ∂τ_a/∂e_b (..., 3, 3))`` at ``lam`` (..., 3)."""
        lam = np.asarray(lam, dtype=float)
        ls = tuple(lam[..., a] for a in range(3))
        logs = tuple(np.log(x) for x in ls)
        J = ls[0] * ls[1] * ls[2]
        r = self.principal_response(ls, logs, J, np.log(J), tangent=True)
        tau = np.stack([np.broadcast_to(t, J.shape) for t in r.tau], axis=-1)
        theta = np.stack([np.broadcast_to(t, J.shape) for t in r.theta], axis=-1)
        D = np.stack([np.stack([np.broadcast_to(x, J.shape) for x in row], axis=-1) for row in r.dtau],
                     axis=-2)
        return tau, theta, D
