"""Time integrators and the static solver; each advances a :class:`MechanicalSystem`.

* :class:`CentralDifference` — explicit, lumped mass, variable stable step, mass scaling.
* :class:`Newmark`, :class:`HHT` — implicit dynamics with Newton and step-size control.
* :class:`QuasiStatic` — the same increment loop with inertia off.
* :class:`Static` — load-stepping Newton–Raphson with cut-back.

All of them speak :class:`SolutionState`, so an analysis can hand the state from one to another.
"""

from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.energy import EnergyBalance
from seatfem.integrators.linear_solver import LinearSolver, SuperLU
from seatfem.integrators.mass_scaling import MassScaling
from seatfem.integrators.newmark import HHT, Newmark
from seatfem.integrators.newton import NewtonResult, newton
from seatfem.integrators.quasi_static import QuasiStatic
from seatfem.integrators.solution import SolutionState, initial_state
from seatfem.integrators.static import Static, StaticResult
from seatfem.integrators.step_control import StepControl
from seatfem.integrators.system import MechanicalSystem, Prescribed

__all__ = ["CentralDifference", "Newmark", "HHT", "QuasiStatic", "Static", "StaticResult",
           "StepControl", "MassScaling", "SolutionState", "initial_state", "EnergyBalance",
           "LinearSolver", "SuperLU", "NewtonResult", "newton", "MechanicalSystem", "Prescribed"]
