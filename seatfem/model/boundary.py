"""Boundary conditions and loads on node sets and on rigid-body reference points.

A condition names *what* it acts on (an array of node ids, or a :class:`RigidBody`), the
component (0 = x, 1 = y, 2 = rotation θ for a rigid body) and an :class:`Amplitude` in time.
The :class:`~seatfem.model.model.Model` turns them into generalised degrees of freedom.

Example — the seat scene's cushion bottom: fixed in x, driven in y::

    Dirichlet(bottom_nodes, component=0)                       # u_x = 0
    Dirichlet(bottom_nodes, component=1,
              amplitude=Harmonic(0.003, 20.0, start_time=15.0))  # u_y = A sin 2πf(t − 15 s)
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from seatfem.errors import InputError
from seatfem.model.amplitudes import Amplitude, Constant
from seatfem.model.rigid import RigidBody


_AXES = ("0 (x)", "1 (y)", "2 (rotation)")


def _check_component(component: int, n_allowed: int, what: str) -> None:
    """InputError unless ``component`` is one of the first ``n_allowed`` of x, y, rotation."""
    if component not in range(n_allowed):
        allowed = ", ".join(_AXES[:n_allowed - 1]) + " or " + _AXES[n_allowed - 1]
        raise InputError(f"{what}: component = {component} must be {allowed}")


def _node_array(nodes, what: str) -> np.ndarray:
    arr = np.unique(np.asarray(nodes, dtype=np.int64).ravel())
    if arr.size == 0:
        raise InputError(f"{what}: the node set is empty")
    return arr


@dataclass(frozen=True)
class Dirichlet:
    """Prescribed displacement ``u[nodes, component] = scale · amplitude(t)``.

    Parameters
    ----------
    nodes : array_like of int, shape (k,)
        Node ids (a rigid body's nodes are not allowed: constrain its reference point instead).
    component : int
        0 for x, 1 for y.
    amplitude : Amplitude
        Defaults to ``Constant(0.0)``: a fixed condition.
    name : str
        Used in error messages.
    """

    nodes: np.ndarray
    component: int
    amplitude: Amplitude = field(default_factory=lambda: Constant(0.0))
    name: str = "dirichlet"

    def __post_init__(self):
        object.__setattr__(self, "nodes", _node_array(self.nodes, f"Dirichlet '{self.name}'"))
        _check_component(self.component, 2, f"Dirichlet '{self.name}'")


@dataclass(frozen=True)
class RigidDirichlet:
    """Prescribed motion of a rigid body's reference point (component 0 = x, 1 = y, 2 = θ)."""

    body: RigidBody
    component: int
    amplitude: Amplitude = field(default_factory=lambda: Constant(0.0))

    def __post_init__(self):
        _check_component(self.component, 3, f"RigidDirichlet on '{self.body.name}'")


@dataclass(frozen=True)
class NodalLoad:
    """Force ``magnitude · amplitude(t)`` in N on each node of ``nodes`` along ``component``."""

    nodes: np.ndarray
    component: int
    magnitude: float
    amplitude: Amplitude = field(default_factory=lambda: Constant(1.0))
    name: str = "load"

    def __post_init__(self):
        object.__setattr__(self, "nodes", _node_array(self.nodes, f"NodalLoad '{self.name}'"))
        _check_component(self.component, 2, f"NodalLoad '{self.name}'")


@dataclass(frozen=True)
class RigidLoad:
    """Force (component 0, 1; N) or moment (component 2; N·m) on a rigid body's reference point."""

    body: RigidBody
    component: int
    magnitude: float
    amplitude: Amplitude = field(default_factory=lambda: Constant(1.0))

    def __post_init__(self):
        _check_component(self.component, 3, f"RigidLoad on '{self.body.name}'")
