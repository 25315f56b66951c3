"""Rigid bodies: a set of mesh nodes that moves with one reference point (u_x, u_y, θ).

The nodes of a rigid body are not degrees of freedom of their own. With ``d_j = X_j − X_r`` the
reference-configuration offset of node j from the reference point, the motion is

    x_j = X_r + u_r + R(θ) d_j,      R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]],

so that ``u_j = u_r + (R(θ) − I) d_j`` and ``v_j = v_r + θ̇ · ẑ × (R d_j)``. A nodal force
``f_j`` reduces to the reference point as the resultant ``Σ f_j`` and the moment
``Σ (R d_j) × f_j``.

The reference point is the body's centre of mass (point mass plus the lumped mass of its nodes):
there the rigid mass matrix is diagonal, ``diag(M, M, I)``, which the explicit integrator needs.
In the seat scene the bones (ischial tuberosity, femur) are rigid bodies whose nodes are the
muscle nodes on the bone boundary, so the muscle is tied to the bone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from seatfem.errors import InputError


@dataclass(frozen=True)
class RigidBody:
    """A rigid body made of mesh nodes, with an optional point mass.

    Parameters
    ----------
    name : str
        Shown in outputs and errors (e.g. ``"IT"``).
    nodes : array_like of int, shape (k,)
        Mesh node ids that move with the body; must be non-empty.
    point_mass_kg : float
        Lumped mass added at ``point_mass_position`` (the paper's 27.3 kg on the IT).
    point_mass_position : tuple of float, optional
        Where the point mass sits, m; defaults to the centroid of the nodes.
    rotary_inertia_kgm2 : float
        Rotary inertia of the point mass about its own position, kg·m².
    """

    name: str
    nodes: np.ndarray
    point_mass_kg: float = 0.0
    point_mass_position: tuple | None = None
    rotary_inertia_kgm2: float = 0.0

    def __post_init__(self):
        nodes = np.unique(np.asarray(self.nodes, dtype=np.int64).ravel())
        if nodes.size == 0:
            raise InputError(f"RigidBody '{self.name}': nodes is empty; a rigid body needs at least one node")
        object.__setattr__(self, "nodes", nodes)
        if not self.point_mass_kg >= 0.0:
            raise InputError(f"RigidBody '{self.name}': point_mass_kg = {self.point_mass_kg} must be >= 0")
        if not self.rotary_inertia_kgm2 >= 0.0:
            raise InputError(
                f"RigidBody '{self.name}': rotary_inertia_kgm2 = {self.rotary_inertia_kgm2} must be >= 0")

    def mass_properties(self, points: np.ndarray, nodal_mass: np.ndarray
                        ) -> tuple[float, np.ndarray, float]:
        """Total mass, centre of mass and rotary inertia about it.

        Parameters
        ----------
        points : ndarray, shape (n_points, 2)
            Reference coordinates of all mesh points.
        nodal_mass : ndarray, shape (n_points,)
            Lumped mass of every mesh point from the deformable bodies, kg.

        Returns
        -------
        mass : float
            ``M = m_point + Σ_j m_j``, kg.
        centre : ndarray, shape (2,)
            Centre of mass X_r, m (the centroid of the nodes when M = 0).
        inertia : float
            ``I = I_point + m_point |X_p − X_r|² + Σ_j m_j |X_j − X_r|²``, kg·m².
        """
        xj = points[self.nodes]
        mj = nodal_mass[self.nodes]
        xp = xj.mean(axis=0) if self.point_mass_position is None else np.asarray(self.point_mass_position, float)
        total = float(self.point_mass_kg + mj.sum())
        if total > 0:
            centre = (self.point_mass_kg * xp + (mj[:, None] * xj).sum(axis=0)) / total
        else:
            centre = xj.mean(axis=0)
        inertia = (self.rotary_inertia_kgm2 + self.point_mass_kg * np.sum((xp - centre) ** 2)
                   + float(np.sum(mj * np.sum((xj - centre) ** 2, axis=1))))
        return total, centre, float(inertia)
