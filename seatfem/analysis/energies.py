"""The energy balance of a run, split into the parts the model's history keeps.

The integrators accumulate the total internal work ``W_int = ∫ f_int · dq``: strain energy plus
everything the internal force dissipates. The model's history splits part of it off:

* the energy stored in the stiffness-form hourglass springs (each body's state);
* the frictional work and the normal contact-damping work (each contact's state, accumulated
  per slave node);
* the energy dissipated by the bulk viscosity and the viscous hourglass form, which the
  integrators integrate from the powers the model reports (``<name>_dissipated_J``), and
  those powers now.

What is left, ``W_int − hourglass − friction − contact damping − bulk viscosity − viscous
hourglass``, is the strain energy plus the viscoelastic (Prony) dissipation.
"""

from __future__ import annotations

import numpy as np

from seatfem.integrators.solution import SolutionState


def energy_components(state: SolutionState) -> dict[str, float]:
    """Energies (J) and powers (W) of ``state``, by name with units.

    Works with any system state: the parts come from attributes that the model's history has
    (bodies with ``hourglass_energy``, ``hourglass_power``, ``bulk_viscosity_power``; contacts
    with ``dissipation`` and ``damping_work`` per slave node) and are zero where absent.
    """
    energy = state.energy
    out = energy.as_dict()
    out["energy_growth"] = energy.growth
    history = state.system_state
    bodies = getattr(history, "bodies", ())
    contacts = getattr(history, "contacts", ())
    out["hourglass_stored_J"] = float(sum(getattr(b, "hourglass_energy", 0.0) for b in bodies))
    out["hourglass_power_W"] = float(sum(getattr(b, "hourglass_power", 0.0) for b in bodies))
    out["bulk_viscosity_power_W"] = float(sum(getattr(b, "bulk_viscosity_power", 0.0)
                                              for b in bodies))
    out["friction_dissipated_J"] = float(sum(np.sum(getattr(c, "dissipation", 0.0))
                                             for c in contacts))
    out["contact_damping_work_J"] = float(sum(np.sum(getattr(c, "damping_work", 0.0))
                                              for c in contacts))
    dissipated = sum(value for _, value in energy.dissipated)
    out["strain_and_prony_J"] = (energy.internal_work - out["hourglass_stored_J"]
                                 - out["friction_dissipated_J"] - out["contact_damping_work_J"]
                                 - dissipated)
    out["added_mass_kg"] = state.added_mass
    return out
