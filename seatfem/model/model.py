"""The model: deformable bodies, rigid bodies, contacts, boundary conditions and gravity.

:class:`Model` composes the parts and implements the
:class:`~seatfem.integrators.system.MechanicalSystem` protocol, which is all an integrator
sees. Forces are assembled on the nodes of the whole mesh, ``(n_points, 2)``, and reduced to the
generalised dofs ``q`` by :class:`~seatfem.model.dofs.DofMap`.

Sign conventions: ``internal_force`` is the *resisting* force, so that equilibrium reads
``f_int(q) = f_ext(t)`` and the equations of motion ``M q̈ + f_int(q, q̇) = f_ext(t)``. A contact
returns the force it exerts *on* the nodes; it therefore enters ``f_int`` with a minus sign.
Gravity acts on the physical lumped mass: ``f_ext = m ⊙ g``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

from seatfem.contact.stiffness import penalty_time_step
from seatfem.errors import InputError
from seatfem.integrators.system import Prescribed
from seatfem.model.boundary import Dirichlet, NodalLoad, RigidDirichlet, RigidLoad
from seatfem.model.dofs import DofMap
from seatfem.model.joined_bodies import join_bodies


@dataclass(frozen=True)
class ModelState:
    """History of every part: one entry per body and per contact, in the model's order."""

    bodies: tuple
    contacts: tuple

    def astype(self, dtype) -> ModelState:
        """This state with the bodies' arrays of floating-point type ``dtype``, for the same
        model built with bodies of that ``dtype`` (contact states are float64 either way)."""
        return ModelState(tuple(s.astype(dtype) for s in self.bodies), self.contacts)


class Model:
    """A mechanical system made of the parts of one mesh.

    Parameters
    ----------
    mesh : seatfem.mesh.Mesh
        The mesh whose points all arrays refer to.
    bodies : sequence of seatfem.model.Body
        Deformable bodies (one per part).
    rigid_bodies : sequence of RigidBody
        Node sets that move rigidly with a reference point at their centre of mass.
    contacts : sequence
        Contact or tie interactions with ``force(x, dt, state)`` and ``tangent(x, dt, state)``.
    dirichlet : sequence of Dirichlet or RigidDirichlet
        Prescribed displacements. When two conditions prescribe the same dof, the later one wins.
    loads : sequence of NodalLoad or RigidLoad
        Applied forces.
    gravity : tuple of float
        Acceleration of gravity (g_x, g_y) in m/s²; default (0, −9.81).
    """

    def __init__(self, mesh, bodies: Sequence, *, rigid_bodies: Sequence = (), contacts: Sequence = (),
                 dirichlet: Sequence = (), loads: Sequence = (), gravity=(0.0, -9.81)):
        if not bodies:
            raise InputError("bodies: a model needs at least one deformable body")
        self.mesh = mesh
        self.bodies = tuple(bodies)
        #: the bodies' groups for explicit force calls (:mod:`~seatfem.model.joined_bodies`)
        self.force_groups = join_bodies(self.bodies)
        self.rigid_bodies = tuple(rigid_bodies)
        self.contacts = tuple(contacts)
        self.gravity = np.asarray(gravity, dtype=float)
        if self.gravity.shape != (2,):
            raise InputError(f"gravity = {gravity!r} must be a pair (g_x, g_y)")
        self.points = np.asarray(mesh.points, dtype=float)
        n_points = self.points.shape[0]

        self.nodal_mass = np.zeros(n_points)
        for body in self.bodies:
            self.nodal_mass += body.lumped_mass()
        active = np.unique(np.concatenate([np.asarray(b.nodes) for b in self.bodies]
                                          + [r.nodes for r in self.rigid_bodies]))
        self.rigid_mass, self.rigid_centre, self.rigid_inertia, offsets = [], [], [], []
        for rigid in self.rigid_bodies:
            m, c, inertia = rigid.mass_properties(self.points, self.nodal_mass)
            self.rigid_mass.append(m)
            self.rigid_centre.append(c)
            self.rigid_inertia.append(inertia)
            offsets.append(self.points[rigid.nodes] - c)
        self._moving_mass = self.nodal_mass.copy()      # mass that moves with each node
        for rigid, m in zip(self.rigid_bodies, self.rigid_mass):
            self._moving_mass[rigid.nodes] = m
        self.dofs = DofMap(n_points, active, [r.nodes for r in self.rigid_bodies], offsets)
        self.n_dof = self.dofs.n_dof
        self._mass = self._assemble_mass()
        self._weight = self._weight_force()
        self._dirichlet = [self._dirichlet_dofs(bc) for bc in dirichlet]
        self._prescribed_dofs, self._prescribed_owner = self._index_prescribed()
        self._loads = [self._load_dofs(load) for load in loads]
        self._last_external = (None, None)          # (load values, f_ext) of the last call

    # -- set-up -------------------------------------------------------------------------
    def _rigid_index(self, body) -> int:
        for i, rigid in enumerate(self.rigid_bodies):
            if rigid is body:
                return i
        raise InputError(f"rigid body '{body.name}' is not part of this model")

    def _dirichlet_dofs(self, bc) -> tuple[np.ndarray, Any]:
        if isinstance(bc, RigidDirichlet):
            return np.array([self.dofs.rigid_dof(self._rigid_index(bc.body), bc.component)]), bc.amplitude
        if isinstance(bc, Dirichlet):
            return self.dofs.node_dofs(bc.nodes, bc.component, f"Dirichlet '{bc.name}'"), bc.amplitude
        raise InputError(f"dirichlet: {bc!r} is not a Dirichlet or RigidDirichlet condition")

    def _load_dofs(self, load) -> tuple[np.ndarray, float, Any]:
        if isinstance(load, RigidLoad):
            dof = self.dofs.rigid_dof(self._rigid_index(load.body), load.component)
            return np.array([dof]), float(load.magnitude), load.amplitude
        if isinstance(load, NodalLoad):
            dofs = self.dofs.node_dofs(load.nodes, load.component, f"NodalLoad '{load.name}'")
            return dofs, float(load.magnitude), load.amplitude
        raise InputError(f"loads: {load!r} is not a NodalLoad or RigidLoad")

    def _assemble_mass(self) -> np.ndarray:
        m = np.empty(self.n_dof)
        m[: self.dofs.n_node_dofs] = np.repeat(self.nodal_mass[self.dofs.free_nodes], 2)
        for r in range(len(self.rigid_bodies)):
            k = self.dofs.rigid_dof(r, 0)
            m[k: k + 3] = (self.rigid_mass[r], self.rigid_mass[r], self.rigid_inertia[r])
        return m

    # -- MechanicalSystem ---------------------------------------------------------------
    def initial_state(self) -> ModelState:
        return ModelState(tuple(b.initial_state() for b in self.bodies),
                          tuple(c.initial_state() for c in self.contacts))

    def mass(self) -> np.ndarray:
        """Lumped mass of every generalised dof, (n_dof,); a free dof without mass is an error."""
        massless = np.flatnonzero(self._mass <= 0.0)
        if massless.size:
            held = np.concatenate([d for d, _ in self._dirichlet]) if self._dirichlet else np.array([], int)
            loose = np.setdiff1d(massless, held)
            if loose.size:
                raise InputError(f"{self.describe_dof(int(loose[0]))} has zero mass but is not prescribed; "
                                 "dynamics needs mass on every free dof (give the rigid body a point mass)")
        return self._mass

    def total_mass(self) -> float:
        """Physical mass of the model in kg: tissue, cushion and point masses (per thickness)."""
        return float(self.nodal_mass.sum() + sum(r.point_mass_kg for r in self.rigid_bodies))

    def nodal_displacement(self, q: np.ndarray) -> np.ndarray:
        """Displacement of every mesh point, (n_points, 2) (a fresh array)."""
        return np.array(self.dofs.nodal(q))

    def current_positions(self, q: np.ndarray) -> np.ndarray:
        """x = X + u(q), (n_points, 2)."""
        return self.points + self.dofs.nodal(q)

    def _nodal_forces(self, q, qdot, dt, state, with_tangent: bool):
        u = self.dofs.nodal(q)
        v = self.dofs.nodal_velocity(q, qdot)
        parts = []               # (nodal forces, [(body index, trial state)]) of each call
        K = C = None
        if with_tangent:
            for i, (body, s) in enumerate(zip(self.bodies, state.bodies)):
                fb, Kb, Cb, s = body.tangent(u, v, dt, s)
                K = Kb if K is None else K + Kb
                if Cb is not None:
                    C = Cb if C is None else C + Cb
                parts.append((fb, [(i, s)]))
        else:                    # explicit calls: the bodies that share a force path at once
            for group in self.force_groups:
                fb, trials = group.internal_force(u, v, dt, [state.bodies[i] for i in group.members])
                parts.append((fb, zip(group.members, trials)))
        f = parts[0][0]          # the first forces (a fresh array) start the sum
        body_states: list = [None] * len(self.bodies)
        for k, (fb, trials) in enumerate(parts):
            if k:
                f += fb
            for i, trial in trials:
                body_states[i] = trial
        contact_states = []
        x = self.points + u
        for contact, s in zip(self.contacts, state.contacts):
            if with_tangent:
                fc, Kc, s = contact.tangent(x, dt, s)
                K = K - Kc
            else:
                fc, s = contact.force(x, dt, s)
            f -= fc
            contact_states.append(s)
        return f, K, C, ModelState(tuple(body_states), tuple(contact_states))

    def internal_force(self, q, qdot, dt, state):
        f, _, _, trial = self._nodal_forces(q, qdot, dt, state, with_tangent=False)
        return self.dofs.reduce(f, q), trial

    def tangent(self, q, qdot, dt, state):
        f, K, C, trial = self._nodal_forces(q, qdot, dt, state, with_tangent=True)
        Kq = self.dofs.reduce_matrix(K, q, f)
        Cq = None if C is None else self.dofs.reduce_matrix(C, q)
        return self.dofs.reduce(f, q), Kq, Cq, trial

    def _weight_force(self) -> np.ndarray:
        """Gravity on the physical lumped mass, ``(n_dof,)`` in N (constant: made once)."""
        f = np.zeros(self.n_dof)
        n = self.dofs.n_node_dofs
        f[:n:2] = self._mass[:n:2] * self.gravity[0]
        f[1:n:2] = self._mass[1:n:2] * self.gravity[1]
        for r in range(len(self.rigid_bodies)):
            k = self.dofs.rigid_dof(r, 0)
            f[k: k + 2] = self.rigid_mass[r] * self.gravity
        return f

    def external_force(self, q, t):
        """Weight plus the loads at ``t``, ``(n_dof,)``, read-only: a call whose loads have the
        values of the last call's (constant amplitudes) returns that call's array."""
        scales = tuple(magnitude * amplitude.value(t) for _, magnitude, amplitude in self._loads)
        if self._last_external[0] != scales:
            f = self._weight.copy()
            for (dofs, _, _), scale in zip(self._loads, scales):
                np.add.at(f, dofs, scale)
            f.flags.writeable = False
            self._last_external = (scales, f)
        return self._last_external[1]

    def _index_prescribed(self) -> tuple[np.ndarray, np.ndarray]:
        """Prescribed dofs (sorted, unique) and the condition that sets each; the later wins."""
        if not self._dirichlet:
            return np.array([], dtype=np.int64), np.array([], dtype=np.int64)
        dofs = np.concatenate([d for d, _ in self._dirichlet])
        owner = np.concatenate([np.full(d.size, i) for i, (d, _) in enumerate(self._dirichlet)])
        unique, last_from_end = np.unique(dofs[::-1], return_index=True)
        return unique, owner[dofs.size - 1 - last_from_end]

    def prescribed(self, t):
        dofs, owner = self._prescribed_dofs, self._prescribed_owner
        amplitudes = [a for _, a in self._dirichlet]
        u = np.array([a.value(t) for a in amplitudes] or [0.0])[owner]
        v = np.array([a.rate(t) for a in amplitudes] or [0.0])[owner]
        acc = np.array([a.acceleration(t) for a in amplitudes] or [0.0])[owner]
        return Prescribed(dofs, u, v, acc)

    def stable_time_step(self, q, state) -> float:
        """min over elements of Δt_e, lowered by each contact's penalty springs.

        See :func:`seatfem.contact.stiffness.penalty_time_step`; the master mass is taken as the
        mean lumped mass of the contact's master nodes. A node of a rigid body moves with the
        whole body's mass. ``state=None`` means the initial state.
        """
        if state is None:
            state = self.initial_state()
        u = self.dofs.nodal(q)
        dt = min(body.stable_time_step(u, s) for body, s in zip(self.bodies, state.bodies))
        for contact in self.contacts:
            master = np.unique(np.asarray(contact.master_edges))
            dt = penalty_time_step(dt, contact.nodal_stiffness(),
                                   self._moving_mass[contact.slave_nodes],
                                   float(np.mean(self._moving_mass[master])))
        return dt

    # -- mass scaling (the optional protocol of seatfem.integrators.mass_scaling) -------
    def element_time_steps(self, q: np.ndarray, state) -> np.ndarray:
        """Stable step of every element of every body, in body order, ``(n_el,)`` s."""
        u = self.dofs.nodal(q)
        return np.concatenate([body.element_time_steps(u, s)
                               for body, s in zip(self.bodies, state.bodies)])

    def scaled_mass(self, factors: np.ndarray) -> tuple[np.ndarray, float]:
        """Lumped mass ``(n_dof,)`` with element ``e``'s mass times ``factors[e]`` (body order,
        ``(n_el,)``), and the mass added to the free nodes in kg. Rigid bodies keep their mass;
        gravity keeps acting on the physical mass."""
        nodal, start = np.zeros_like(self.nodal_mass), 0
        for body in self.bodies:
            f = np.asarray(factors[start:start + body.n_elements], dtype=float)
            start += body.n_elements
            nodal += np.bincount(body.cells.ravel(), weights=(body.element_mass * f[:, None]).ravel(),
                                 minlength=nodal.size)
        free = self.dofs.free_nodes
        mass = self._mass.copy()
        mass[: self.dofs.n_node_dofs] = np.repeat(nodal[free], 2)
        return mass, float(nodal[free].sum() - self.nodal_mass[free].sum())

    def dissipated_power(self, state) -> dict[str, float]:
        """Power (W) dissipated in the call that made ``state`` by bulk viscosity and by the
        viscous hourglass form, summed over the bodies; the integrators integrate it."""
        return {"bulk_viscosity": float(sum(s.bulk_viscosity_power for s in state.bodies)),
                "viscous_hourglass": float(sum(s.hourglass_power for s in state.bodies))}

    # -- reporting ----------------------------------------------------------------------
    def describe_dof(self, dof: int) -> str:
        """Human-readable name of generalised dof ``dof`` (for error messages)."""
        if dof < self.dofs.n_node_dofs:
            return f"node {int(self.dofs.free_nodes[dof // 2])} dof {'xy'[dof % 2]}"
        r, c = divmod(dof - self.dofs.n_node_dofs, 3)
        return f"rigid body '{self.rigid_bodies[r].name}' dof {('x', 'y', 'rotation')[c]}"
