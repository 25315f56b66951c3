"""Rigid bodies: free fall at exactly g, and a spinning body that keeps its angular momentum.

Both use a small block whose every node belongs to one rigid body with a point mass, integrated
by central difference. Central difference (kick–drift–kick) is exact for a constant
acceleration, so the free fall must match ``y = −½ g t²`` to round-off. The block's material is
soft on purpose: the model still estimates a stable step from its (rigidly moving) elements.
"""

from __future__ import annotations

import numpy as np

from seatfem.elements import Quad4
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.solution import initial_state
from seatfem.materials import NeoHookean
from seatfem.mesh import rectangle
from seatfem.model import Body, Model, RigidBody
from seatfem.verification.record import Record

G = 9.81


def _rigid_block(point_mass_kg: float = 2.0, gravity=(0.0, -G)):
    mesh = rectangle(0.1, 0.05, 4, 2)
    body = Body(mesh, "block", Quad4(), NeoHookean(mu=1e2, K=5e2, density=100.0), thickness=1.0)
    rigid = RigidBody("block", np.arange(mesh.n_points), point_mass_kg=point_mass_kg,
                      point_mass_position=(0.03, 0.01), rotary_inertia_kgm2=1e-3)
    return Model(mesh, [body], rigid_bodies=[rigid], gravity=gravity), rigid


def rigid_free_fall() -> Record:
    """A rigid body released from rest falls ``½ g t²`` in time t (explicit, 0.5 s)."""
    model, _ = _rigid_block()
    start = initial_state(model)
    end = CentralDifference(time_step=1e-3).advance(model, start, 0.5)
    drop = -end.q[model.dofs.rigid_dof(0, 1)]
    return Record("rigid_free_fall_drop", drop, 0.5 * G * end.time**2, tolerance=1e-10, unit="m",
                  note="central difference is exact for constant acceleration: drop = g t^2/2")


def rigid_spin_angular_momentum() -> Record:
    """A rigid body spinning and drifting without gravity keeps I·θ̇ (explicit, 400 steps)."""
    model, _ = _rigid_block(gravity=(0.0, 0.0))
    k = model.dofs.rigid_dof(0, 0)
    qdot = np.zeros(model.n_dof)
    qdot[k: k + 3] = (0.2, -0.1, 3.0)
    start = initial_state(model, qdot=qdot)
    end = CentralDifference(time_step=2e-3).advance(model, start, 0.8)
    inertia = model.mass()[k + 2]
    return Record("rigid_spin_angular_momentum", inertia * end.qdot[k + 2], inertia * 3.0,
                  tolerance=1e-12, unit="kg m^2/s",
                  note="no moment acts: the angular momentum about the centre of mass is constant")


PROBLEMS = [rigid_free_fall, rigid_spin_angular_momentum]
