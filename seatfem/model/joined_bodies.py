"""Bodies that share one force path in a model's explicit force calls.

A :class:`~seatfem.model.Model` sorts its bodies into groups of those that can share a
:class:`~seatfem.model.force_path.ForcePath` (same element and settings, floating-point type,
bulk viscosity: :func:`joinable`) and calls each group once per explicit force evaluation.
The tangent (implicit integrators) still runs body by body. A body alone in its group uses its
own path, so a model of one body, or of bodies that cannot share, runs as before.

Joining saves the fixed cost of every numpy call of one path (on two bodies of 100 elements
each an increment took 1.08 ms joined against 1.23 ms alone), but a joined path's arrays are
larger, and between its stages (F, the material, the forces) they can fall out of a cache that
one body's arrays stay in. On the explicit throughput model (muscle on cushion, two Quad4R
bodies; the same model built joined and unjoined in one process, 60-increment runs alternating,
process CPU time; the trajectories are bit-identical) a joined increment took, as the median of
the runs' ratios:

=========  ==================================  ======================
elements   joined / alone (each run's median)  rounds
=========  ==================================  ======================
10k        0.913, 0.950, 0.941                 24, 20, 24
15k        0.959                               20
20k        0.970, 0.982, 0.988                 16, 20, 24
30k        0.966                               20
50k        0.977, 0.957                        10, 16
70k        0.980                               10
100k       1.030, 1.012                        10, 12
=========  ==================================  ======================

(2026-12-25, 2-core AMD EPYC; single ratios vary by ±10 % on this machine, the medians by a
few percent). So bodies are joined while the joined path has at most :data:`JOIN_LIMIT`
elements, between the last size measured faster (70k) and the first measured slower (100k);
larger models run their bodies one by one. (On the code of 2026-12-22, six alternating rounds
of ``bench/explicit_ab.py`` had put the crossover near 8,000 elements.)

>>> import numpy as np
>>> from seatfem.elements import Quad4R, Tri3
>>> from seatfem.materials import muscle, saf6060
>>> from seatfem.mesh import rectangle
>>> from seatfem.model.body import Body
>>> mesh = rectangle(1.0, 1.0, 2, 2)
>>> bodies = [Body(mesh, "block", Quad4R(), saf6060()), Body(mesh, "block", Quad4R(), muscle())]
>>> [group.members for group in join_bodies(bodies)]
[(0, 1)]
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from seatfem.model.body_state import BodyState
from seatfem.model.force_path import ForcePath

#: most elements a joined force path may have (see the module docstring)
JOIN_LIMIT = 80_000


def joinable(a: ForcePath | None, b: ForcePath | None) -> bool:
    """Whether two paths can run as one: same element (class and settings), floating-point type,
    bulk viscosity, quadrature and mesh (None: a body without one, which runs alone)."""
    return (a is not None and b is not None and a.element == b.element
            and a.dtype == b.dtype and a.bulk_viscosity == b.bulk_viscosity
            and a.n_points == b.n_points and a.volumes.shape[1:] == b.volumes.shape[1:])


class JoinedBodies:
    """Bodies ``members`` (indices into the model's bodies) that share one force path
    (``path``: the joined one, a lone body's own, or None for a body without one)."""

    def __init__(self, bodies: Sequence, members: Sequence[int]):
        self.bodies, self.members = tuple(bodies), tuple(members)
        paths = [getattr(b, "force_path", None) for b in self.bodies]
        self.path = paths[0] if len(paths) == 1 else ForcePath.joined(paths)

    def internal_force(self, u: np.ndarray, v: np.ndarray | None, dt: float,
                       states: Sequence[BodyState]) -> tuple[np.ndarray, tuple[BodyState, ...]]:
        """``f_int (n_points, 2)`` of all the members and their trial states; members whose
        states keep bulk-viscosity scales of different ages (never, for bodies always called
        together) run one by one."""
        if len(self.bodies) > 1 and self.path.in_step(states):
            return self.path.internal_force(u, v, dt, states)
        f, trials = None, []
        for body, state in zip(self.bodies, states):
            fb, trial = body.internal_force(u, v, dt, state)
            f = fb if f is None else f + fb
            trials.append(trial)
        return f, tuple(trials)


def join_bodies(bodies: Sequence, limit: int = JOIN_LIMIT) -> tuple[JoinedBodies, ...]:
    """Groups of ``bodies`` that can share a force path (:func:`joinable`) of at most ``limit``
    elements, each in the order of ``bodies``; groups in the order of their first member."""
    groups: list[list[int]] = []
    for i, body in enumerate(bodies):
        for group in groups:
            if joinable(getattr(bodies[group[0]], "force_path", None),
                        getattr(body, "force_path", None)) and \
                    sum(bodies[k].n_elements for k in group) + body.n_elements <= limit:
                group.append(i)
                break
        else:
            groups.append([i])
    return tuple(JoinedBodies([bodies[i] for i in g], g) for g in groups)
