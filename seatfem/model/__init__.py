"""The model floor: deformable bodies, rigid bodies, boundary conditions, the assembled system."""

from seatfem.model.amplitudes import Amplitude, Constant, Harmonic, Ramp, SmoothStep, Tabular
from seatfem.model.body import Body
from seatfem.model.boundary import Dirichlet, NodalLoad, RigidDirichlet, RigidLoad
from seatfem.model.dofs import DofMap
from seatfem.model.model import Model, ModelState
from seatfem.model.rigid import RigidBody

__all__ = ["Body", "Amplitude", "Constant", "Harmonic", "Ramp", "SmoothStep", "Tabular", "Dirichlet",
           "NodalLoad", "RigidDirichlet", "RigidLoad", "DofMap", "Model", "ModelState", "RigidBody"]

