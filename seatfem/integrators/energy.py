"""Energy balance of a time integration: kinetic energy, work of the internal, external and
reaction forces, and the drift of their balance.

For a mechanical system ``M q̈ + f_int(q, q̇) = f_ext + r`` (``r`` the reactions on prescribed
degrees of freedom), multiplying by ``q̇`` and integrating over time gives

    E_kin(t) + W_int(t) − W_ext(t) − W_reac(t) = E_kin(0)

with ``E_kin = ½ q̇ᵀ M q̇`` and ``W_x(t) = ∫ f_x · dq``. ``W_int`` holds the stored strain energy
*and* everything the internal force dissipates (viscosity, bulk viscosity, hourglass control,
friction in the contact force), so the balance holds for dissipative systems too. The works are
accumulated with the trapezoidal rule over each increment ``Δq``:

    W_x ← W_x + ½ (f_x^n + f_x^(n+1)) · (q^(n+1) − q^n)

The drift is the balance error relative to the largest energy seen,

    drift = |E_kin + W_int − W_ext − W_reac − E_kin(0)| / max over the run of
            (E_kin, |W_int|, |W_ext|, |W_reac|)

A stable run keeps it small (second order in Δt); an unstable one drives it towards 1.

>>> import numpy as np
>>> balance = EnergyBalance.start(kinetic=0.5)
>>> balance = balance.advance(dq=np.array([0.1]), f_int_old=np.zeros(1), f_int_new=np.array([2.0]),
...                           f_ext_old=np.zeros(1), f_ext_new=np.zeros(1), kinetic=0.4)
>>> round(balance.internal_work, 6), round(balance.drift, 6)
(0.1, 0.0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np


@dataclass(frozen=True)
class EnergyBalance:
    """Energies of a run at one instant, in J (per unit of the system's out-of-plane depth).

    Attributes
    ----------
    kinetic : float
        ``½ q̇ᵀ M q̇`` now (with the mass that is actually integrated, scaled mass included).
    internal_work : float
        ``∫ f_int · dq`` since the start: strain energy plus internal dissipation.
    external_work : float
        ``∫ f_ext · dq`` (gravity, applied loads).
    reaction_work : float
        ``∫ r · dq`` over the prescribed degrees of freedom (base motion input).
    initial_kinetic : float
        ``E_kin`` at the start of the run, the constant of the balance.
    peak : float
        The largest of ``E_kin, |W_int|, |W_ext|, |W_reac|`` seen so far in the run.
    lowest_internal_work : float
        The smallest ``W_int`` seen: ``−U(0)`` at best, so ``max(0, −lowest)`` is a lower bound
        of the strain energy the run started with.
    dissipated : tuple of (str, float)
        Parts of ``W_int`` that the system reports as dissipated powers (e.g. bulk viscosity),
        integrated over time by the trapezoidal rule, J, by name.
    """

    kinetic: float = 0.0
    internal_work: float = 0.0
    external_work: float = 0.0
    reaction_work: float = 0.0
    initial_kinetic: float = 0.0
    peak: float = 0.0
    lowest_internal_work: float = 0.0
    dissipated: tuple = ()

    @classmethod
    def start(cls, kinetic: float) -> "EnergyBalance":
        """The balance at the start of a run with kinetic energy ``kinetic`` and no work done."""
        return cls(kinetic=float(kinetic), initial_kinetic=float(kinetic), peak=float(kinetic))

    @property
    def residual(self) -> float:
        """``E_kin + W_int − W_ext − W_reac − E_kin(0)`` in J; zero for an exact integration."""
        return (self.kinetic + self.internal_work - self.external_work - self.reaction_work
                - self.initial_kinetic)

    @property
    def scale(self) -> float:
        """The largest energy of the run: ``peak``, or ``E_kin(0)`` or the present energies if
        larger."""
        return max(self.peak, self.initial_kinetic, *self.magnitudes())

    @property
    def available(self) -> float:
        """Energy the run can have received: ``E_kin(0) + max(0, −min W_int) + |W_ext| +
        |W_reac|`` in J (the strain energy at the start bounded from below by the work the
        internal force has given back)."""
        return (abs(self.initial_kinetic) + max(0.0, -self.lowest_internal_work)
                + abs(self.external_work) + abs(self.reaction_work))

    @property
    def growth(self) -> float:
        """``max(|E_kin|, |W_int|) / available``: bounded by ~1 for a stable run (a little more
        for the scheme's kinetic energy near the stability limit); it explodes when the
        integration is unstable even where the discrete balance still closes."""
        available = self.available
        largest = max(abs(self.kinetic), abs(self.internal_work))
        return largest / available if available > 0.0 else (0.0 if largest == 0.0 else math.inf)

    def magnitudes(self) -> tuple[float, float, float, float]:
        """``(E_kin, |W_int|, |W_ext|, |W_reac|)`` now, in J."""
        return (self.kinetic, abs(self.internal_work), abs(self.external_work),
                abs(self.reaction_work))

    @property
    def drift(self) -> float:
        """``|residual| / scale`` (0 when nothing has happened yet)."""
        scale = self.scale
        return abs(self.residual) / scale if scale > 0.0 else 0.0

    def advance(self, dq: np.ndarray, f_int_old: np.ndarray, f_int_new: np.ndarray,
                f_ext_old: np.ndarray, f_ext_new: np.ndarray, kinetic: float,
                reaction_work_increment: float = 0.0) -> "EnergyBalance":
        """Add one increment by the trapezoidal rule; all arrays ``(n_dof,)``.

        ``reaction_work_increment`` is ``½ (r^n + r^(n+1)) · Δq`` over the prescribed dofs,
        computed by the integrator that knows the reactions.
        """
        new = replace(
            self,
            kinetic=float(kinetic),
            internal_work=self.internal_work + 0.5 * float(dq @ (f_int_old + f_int_new)),
            external_work=self.external_work + 0.5 * float(dq @ (f_ext_old + f_ext_new)),
            reaction_work=self.reaction_work + float(reaction_work_increment),
        )
        return replace(new, peak=max(self.peak, *new.magnitudes()),
                       lowest_internal_work=min(self.lowest_internal_work, new.internal_work))

    def as_dict(self) -> dict[str, float]:
        """The energies and the drift with units in their names, for histories and JSON."""
        out = {"kinetic_J": self.kinetic, "internal_work_J": self.internal_work,
               "external_work_J": self.external_work, "reaction_work_J": self.reaction_work,
               "balance_residual_J": self.residual, "drift": self.drift}
        out.update({f"{name}_dissipated_J": value for name, value in self.dissipated})
        return out


def add_dissipation(dissipated: dict[str, float], power_old: dict[str, float],
                    power_new: dict[str, float], dt: float) -> None:
    """``E_k ← E_k + ½ (P_k^n + P_k^(n+1)) Δt`` for every named power (W) into ``dissipated``
    (J), in place."""
    for name, value in power_new.items():
        dissipated[name] = dissipated.get(name, 0.0) + 0.5 * (power_old.get(name, 0.0) + value) * dt
