"""Time integrators and the static solver; each advances a :class:`MechanicalSystem`."""

from seatfem.integrators.system import MechanicalSystem, Prescribed

__all__ = ["MechanicalSystem", "Prescribed"]
