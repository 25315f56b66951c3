"""Mass scaling: add mass to the elements whose stable step is below a target, so that the
explicit integration can take the target step.

An element's stable step scales with the square root of its density, ``Δt_e = L_e / c_d`` with
``c_d = √(M/ρ)``. Scaling its density by

    f_e = max(1, (Δt_target / Δt_e)²)        (ρ' = ρ f_e = ρ (Δt_target c_d / L_e)²)

raises its step to exactly ``Δt_target`` and leaves the other elements alone. The price is
added inertia, which the run reports; the kinetic energy of the run is that of the scaled model.

*Fixed* scaling computes the factors once, at the start of the step; *variable* scaling
recomputes them each time the stable step is re-estimated (the foam's elements shrink as it
compresses). Only element steps are scaled: where the system's own estimate is lower than its
smallest element step (a contact penalty), the integrator keeps that ratio on the scaled step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

import numpy as np

from seatfem.errors import InputError, check_range


@runtime_checkable
class MassScalableSystem(Protocol):
    """The two extra calls of a system that supports mass scaling (optional to the protocol)."""

    def element_time_steps(self, q: np.ndarray, state: Any) -> np.ndarray:
        """Stable step of every element, ``L_e / c_d`` at the current configuration, ``(n_el,)`` s."""

    def scaled_mass(self, factors: np.ndarray) -> tuple[np.ndarray, float]:
        """Lumped mass ``(n_dof,)`` with element ``e``'s density times ``factors[e]`` (``(n_el,)``),
        and the added mass in kg."""


@dataclass(frozen=True)
class MassScaling:
    """Scale element densities up to a target stable step.

    Parameters
    ----------
    target_time_step : float
        The stable step (s, before the safety factor) that every element is brought up to.
    variable : bool
        ``False`` (fixed): factors are computed once at the start of the step. ``True``:
        recomputed at every re-estimate of the stable step.
    refuse_useless : bool
        ``True`` (default): a target at or below the smallest element step at the start adds no
        mass and is refused as an input error. ``False``: it runs unscaled (every factor 1) — for
        a target fixed once for a long run that later steps may no longer need (the study's
        vibration chunks, whose target comes from the drive's start).
    """

    target_time_step: float
    variable: bool = False
    refuse_useless: bool = True

    def __post_init__(self):
        check_range("target_time_step", self.target_time_step, 0.0, low_open=True)

    def factors(self, element_steps: np.ndarray) -> np.ndarray:
        """``f_e = max(1, (Δt_target/Δt_e)²)`` for element steps ``(n_el,)``; returns ``(n_el,)``.

        >>> MassScaling(2e-5).factors(np.array([1e-5, 4e-5]))
        array([4., 1.])
        """
        return np.maximum(1.0, (self.target_time_step / np.asarray(element_steps)) ** 2)

    def check_target(self, system: Any, q: np.ndarray, state: Any) -> np.ndarray:
        """Check that the system supports scaling and the target is worth it; return the element
        steps ``(n_el,)``. A target at or below the smallest element step adds nothing and is
        refused (unless ``refuse_useless`` is False)."""
        if not isinstance(system, MassScalableSystem):
            raise InputError(f"mass_scaling = {self!r} is not allowed: the system has no "
                             "element_time_steps/scaled_mass methods")
        steps = np.asarray(system.element_time_steps(q, state), dtype=float)
        smallest = float(steps.min())
        if self.refuse_useless and self.target_time_step <= smallest:
            raise InputError(f"target_time_step = {self.target_time_step:.6g} s is not allowed: "
                             f"must be > the stable step {smallest:.6g} s (no mass to add)")
        return steps

    @staticmethod
    def scaled_step(element_steps: np.ndarray, factors: np.ndarray) -> float:
        """Stable step of the scaled elements, ``min_e Δt_e √f_e`` in s (arrays ``(n_el,)``)."""
        return float(np.min(np.asarray(element_steps) * np.sqrt(factors)))
