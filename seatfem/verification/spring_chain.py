"""A chain of lumped masses, linear springs and dashpots: the smallest mechanical system.

It implements :class:`seatfem.integrators.MechanicalSystem` (and mass scaling), so the
integrators can be checked against closed-form results without any finite element: a single
oscillator, a base-excited damped oscillator, a discretised bar that carries a wave.

Node ``i`` has one dof ``q_i``; spring ``e`` joins nodes ``e`` and ``e + 1``:

    s_e = k_e (q_(e+1) − q_e) + c_e (q̇_(e+1) − q̇_e),   f_int[e] −= s_e,  f_int[e+1] += s_e

Each spring carries an element mass ``m_e`` lumped half to each end (a bar element ρAL), and a
node may carry a point mass. The stable step is Gershgorin's bound
``Δt = 2/√(max_i Σ_j |K_ij| / m_i)`` over the free dofs, exact for a single oscillator and for
the high end of a uniform chain, times ``√(1 + ξ²) − ξ`` for the dashpots.

>>> import numpy as np
>>> chain = SpringChain(stiffness=[100.0], point_mass=[0.0, 1.0], fixed=[0])
>>> round(chain.stable_time_step(np.zeros(2), None), 6)  # 2/ω with ω = √(k/m) = 10
0.2
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
import scipy.sparse as sp

from seatfem.errors import InputError
from seatfem.integrators.system import Prescribed

Motion = Callable[[float], tuple[np.ndarray, np.ndarray, np.ndarray]]


class SpringChain:
    """Masses in a line joined by springs (and dashpots).

    Parameters
    ----------
    stiffness : (n_el,) array_like
        Spring stiffnesses ``k_e`` in N/m; the chain has ``n_el + 1`` nodes.
    damping : (n_el,) array_like, optional
        Dashpot coefficients ``c_e`` in N·s/m (default 0).
    element_mass : (n_el,) array_like, optional
        Mass of each spring, half to each end node (default 0).
    point_mass : (n_el + 1,) array_like, optional
        Mass on each node (default 0).
    fixed : sequence of int
        Nodes held at ``q = 0``.
    driven : sequence of int
        Nodes that follow ``motion(t) -> (u, v, a)`` (each ``(len(driven),)``).
    motion : callable, optional
        The prescribed base motion of the ``driven`` nodes.
    load : callable, optional
        ``load(t) -> (n_nodes,)`` applied force in N.
    """

    def __init__(self, stiffness, damping=None, element_mass=None, point_mass=None,
                 fixed=(), driven=(), motion: Motion | None = None,
                 load: Callable[[float], np.ndarray] | None = None):
        self.k = np.atleast_1d(np.asarray(stiffness, dtype=float))
        n_el = self.k.size
        self.n_dof = n_el + 1
        self.c = np.zeros(n_el) if damping is None else np.broadcast_to(
            np.asarray(damping, dtype=float), (n_el,)).copy()
        self.m_el = np.zeros(n_el) if element_mass is None else np.broadcast_to(
            np.asarray(element_mass, dtype=float), (n_el,)).copy()
        self.m_point = np.zeros(self.n_dof) if point_mass is None else np.asarray(
            point_mass, dtype=float)
        if np.any(self.k <= 0) or self.m_point.shape != (self.n_dof,):
            raise InputError(f"stiffness must be > 0 and point_mass of shape ({self.n_dof},)")
        self.fixed = np.asarray(fixed, dtype=np.int64)
        self.driven = np.asarray(driven, dtype=np.int64)
        if self.driven.size and motion is None:
            raise InputError("motion = None is not allowed: driven nodes need a motion(t)")
        self.motion, self.load = motion, load
        self.dofs = np.concatenate([self.fixed, self.driven])
        self._zeros = np.zeros(self.fixed.size)
        self._mass = self._lumped(np.ones(n_el))
        i = np.arange(n_el)
        rows = np.concatenate([i, i, i + 1, i + 1])
        cols = np.concatenate([i, i + 1, i, i + 1])
        self._pattern = (rows, cols)

    def _lumped(self, factors: np.ndarray) -> np.ndarray:
        half = 0.5 * self.m_el * factors
        mass = self.m_point.copy()
        mass[:-1] += half
        mass[1:] += half
        return mass

    def initial_state(self):
        return None

    def mass(self) -> np.ndarray:
        return self._mass

    def internal_force(self, q, qdot, dt, state):
        s = self.k * np.diff(q) + self.c * np.diff(qdot)
        f = np.zeros(self.n_dof)
        f[:-1] -= s
        f[1:] += s
        return f, state

    def _matrix(self, coefficient: np.ndarray) -> sp.csr_matrix:
        data = np.concatenate([coefficient, -coefficient, -coefficient, coefficient])
        return sp.csr_matrix((data, self._pattern), shape=(self.n_dof, self.n_dof))

    def tangent(self, q, qdot, dt, state):
        f, _ = self.internal_force(q, qdot, dt, state)
        C = self._matrix(self.c) if np.any(self.c) else None
        return f, self._matrix(self.k), C, state

    def stiffness_matrix(self) -> sp.csr_matrix:
        """``K`` ``(n_dof, n_dof)``, for eigenvalue checks."""
        return self._matrix(self.k)

    def external_force(self, q, t):
        return np.zeros(self.n_dof) if self.load is None else np.asarray(self.load(t), dtype=float)

    def prescribed(self, t) -> Prescribed:
        if self.driven.size:
            u, v, a = (np.atleast_1d(np.asarray(x, dtype=float)) for x in self.motion(t))
        else:
            u = v = a = np.zeros(0)
        return Prescribed(self.dofs, np.concatenate([self._zeros, u]),
                          np.concatenate([self._zeros, v]), np.concatenate([self._zeros, a]))

    def stable_time_step(self, q, state) -> float:
        free = np.ones(self.n_dof)
        free[self.dofs] = 0.0
        row_sum = np.zeros(self.n_dof)  # |K_ii| + Σ_(j free, j≠i) |K_ij|
        row_sum[:-1] += self.k * (1.0 + free[1:])
        row_sum[1:] += self.k * (1.0 + free[:-1])
        with np.errstate(divide="ignore"):
            omega2 = np.where(self._mass > 0, row_sum / self._mass, 0.0)
        omega2[self.dofs] = 0.0
        omega_max = float(np.sqrt(omega2.max()))
        # dashpots: Δt = (2/ω_max)(√(1 + ξ²) − ξ), ξ from the same row sums of C
        c_sum = np.zeros(self.n_dof)
        c_sum[:-1] += 2.0 * self.c
        c_sum[1:] += 2.0 * self.c
        with np.errstate(divide="ignore", invalid="ignore"):
            rate = np.where(self._mass > 0, c_sum / self._mass, 0.0)
        rate[self.dofs] = 0.0
        xi = float(rate.max()) / (2.0 * omega_max)
        return 2.0 / omega_max * (math.sqrt(1.0 + xi * xi) - xi)

    # -- mass scaling -------------------------------------------------------------------------
    def element_time_steps(self, q, state) -> np.ndarray:
        """``√(m_e/k_e)`` ``(n_el,)``: a bar element's ``L/c`` (its own 2/ω_max with half the
        mass at each end)."""
        return np.sqrt(self.m_el / self.k)

    def scaled_mass(self, factors: np.ndarray) -> tuple[np.ndarray, float]:
        mass = self._lumped(np.asarray(factors, dtype=float))
        return mass, float(mass.sum() - self._mass.sum())
