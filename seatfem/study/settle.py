"""The settle: the body sinks into the cushion under gravity and sits for ``scene.settle_time_s``.

Two methods, one result type (:class:`SettledState`, which starts the vibration step):

``"quasi-static"`` (default) — *hold, lower, release, sit*, every stage a Newton solve
(:class:`~seatfem.integrators.static.Static`) with inertia off:

1. **hold and lower**: the IT and femur reference points are held in y and lowered at
   ``lowering_speed`` through the gap into the cushion. The held body is constrained, so the
   solve is never singular, and a displacement-driven foam never snaps. After each lowering
   increment the support force the holds carry, ``S = Σ (f_int − f_ext)_holds``, tells how much
   of the weight the cushion has not yet taken; the next increment aims at
   ``S = ½ hold_tolerance · W`` by a secant on ``S(d)`` (clamped between ``min_lowering`` and
   ``max_lowering``), and lowering stops when ``S ≤ hold_tolerance · W``. The holds only move
   down, and aiming a little short of ``S = 0`` lets the release press the body further in.
2. **release**: the holds are replaced by the forces they carried, ramped linearly to zero over
   ``release_time``: the body sinks by the small remainder under force control.
3. **sit**: nothing held, gravity on, up to ``scene.settle_time_s`` in a few large increments.
   Every Newton evaluation advances the viscoelastic internal variables by the increment's
   ``Δt``; the recursive Prony update is exact for a stress linear over the increment, so large
   increments relax the Prony terms correctly. Under the body's constant weight the tissue
   *creeps*, and creep decays with the retardation time ``τ/(1 − g)`` (standard linear solid),
   not with ``τ``: 1.6 s for the muscle (``g = 0.5, τ = 0.8 s``), so after 15 s the arm
   stresses are ``≈ e^(−15/1.6) ≈ 1e-4`` of the long-term stress (:func:`prony_fraction`
   measures it). The end state is an equilibrium, ``q̇ = 0``: kinetic energy zero by
   construction.

Friction makes the settled state path dependent; this path (vertical lowering at a steady
speed) is the quasi-static limit of the physical fall, without the bounces of a dynamic drop.

``"explicit"`` — the reference: the body falls through the gap and the run goes on with central
differences for ``duration`` seconds (mass scaling to ``mass_scaling_step`` if given). It is the
physical settle, far too slow at the default mesh (see ``bench/seat_settle.py``), and serves to
verify the quasi-static one on a coarse mesh (``bench/seat_settle_reference.py``). Without
friction the equilibrium is unique and both methods must end in the same state; with friction
they may differ, because a drop that bounces lets the contact slip back and forth while a steady
lowering does not.
"""

from __future__ import annotations

import time as clock
from dataclasses import dataclass, field

import numpy as np

from seatfem.analysis.progress import ProgressBar
from seatfem.errors import InputError, NumericalFailure, check_range
from seatfem.integrators.energy import EnergyBalance
from seatfem.integrators.solution import SolutionState, free_inverse_mass
from seatfem.integrators.static import Static
from seatfem.model import Ramp, RigidDirichlet, RigidLoad, Tabular

METHODS = ("quasi-static", "explicit")


@dataclass
class StageRecord:
    """One stage of a settle: name, pseudo-time span (s), accepted increments, Newton iterations."""

    name: str
    t_start: float
    t_end: float
    increments: int
    iterations: int


@dataclass
class SettledState:
    """The end of the settle.

    Attributes
    ----------
    solution : SolutionState
        At ``scene.settle_time_s``: ``q (n_dof,)``, ``q̇``, ``q̈`` and the model's history; the
        vibration step starts from it.
    method : str
        ``"quasi-static"`` or ``"explicit"``.
    wall_s : float
        Wall time of the settle.
    increments, iterations : int
        Accepted increments (all stages) and Newton iterations (0 for explicit).
    lowering_depth_m : float
        How far the holds lowered the bones before the release (quasi-static; nan otherwise).
    stages : list of StageRecord
    """

    solution: SolutionState
    method: str
    wall_s: float
    increments: int
    iterations: int = 0
    lowering_depth_m: float = float("nan")
    stages: list = field(default_factory=list)

    @property
    def kinetic_J(self) -> float:
        return float(self.solution.energy.kinetic)


def _static_segment(system, t0, t1, q, state, steps, log, name):
    """Static solve over ``[t0, t1]`` from ``(q, state)``; returns ``(q, state, reactions)``."""
    result = Static(system, steps=steps, max_cutbacks=10).solve(t1, t0=t0, q0=q, state=state)
    accepted = result.accepted
    log.append(StageRecord(name, t0, t1, len(accepted), sum(i.iterations for i in accepted)))
    return result.q, result.state, result.reactions


def _merge(log: list[StageRecord]) -> list[StageRecord]:
    """Consecutive records of the same stage summed into one."""
    merged: list[StageRecord] = []
    for r in log:
        if merged and merged[-1].name == r.name:
            m = merged[-1]
            merged[-1] = StageRecord(m.name, m.t_start, r.t_end, m.increments + r.increments,
                                     m.iterations + r.iterations)
        else:
            merged.append(r)
    return merged


def _at_rest(model, t, q, state) -> SolutionState:
    """A SolutionState at rest at ``q``, with ``q̈ = M⁻¹(f_ext − f_int)`` on the free dofs."""
    zero = np.zeros_like(q)
    f_int, _ = model.internal_force(q, zero, 0.0, state)
    bc = model.prescribed(t)
    qddot = (model.external_force(q, t) - f_int) * free_inverse_mass(model.mass(), bc.dofs)
    qddot[bc.dofs] = bc.a
    return SolutionState(time=float(t), q=q, qdot=zero, qddot=qddot, system_state=state,
                         energy=EnergyBalance.start(0.0))


def prony_fraction(seat, system_state) -> float:
    """How far the viscoelastic arms are from relaxed: ``max ‖Σ_i Q_i‖ / max ‖S_∞‖`` over every
    material point of both bodies, with ``Q_i`` the Maxwell-arm stresses (Voigt, ``(n_el, n_qp,
    6)``) and ``S_∞ = (1 − Σ g_i) S₀`` the long-term stress. 0 at the long-term equilibrium;
    0 for bodies without a Prony series."""
    worst = 0.0
    for body, state in zip(seat.model.bodies, system_state.bodies):
        material = getattr(state, "material", None)
        arms = getattr(material, "arms", None)
        if not arms:
            continue
        long_term = (1.0 - float(np.sum(body.material.g))) * material.instantaneous
        scale = float(np.max(np.linalg.norm(long_term, axis=-1)))
        if scale > 0.0:
            worst = max(worst, float(np.max(np.linalg.norm(sum(arms), axis=-1))) / scale)
    return worst


def settle_quasi_static(seat, *, lowering_speed: float = 0.5, hold_tolerance: float = 0.02,
                        min_lowering: float = 2e-4, max_lowering: float = 4e-3,
                        release_time: float = 0.05, sit_steps: int = 12,
                        progress=None, quiet: bool = True) -> SettledState:
    """Hold, lower, release and sit (see the module docstring); returns the settled state.

    Parameters
    ----------
    seat : SeatModel
    lowering_speed : float
        Speed of the holds in m/s (sets the pseudo-time, hence the viscoelastic rates).
    hold_tolerance : float
        Lowering stops when the holds carry at most this fraction of the weight, in (0, 1).
    min_lowering, max_lowering : float
        Bounds of one lowering increment in m.
    release_time : float
        Duration of the force ramp-down in s.
    sit_steps : int
        Nominal increments from the release to ``scene.settle_time_s``.
    progress : callable, optional
        ``progress(stage, t, message)`` after each lowering increment and stage.
    quiet : bool
        No progress bar (in pseudo-time, up to ``scene.settle_time_s``).
    """
    check_range("lowering_speed", lowering_speed, 0.0, low_open=True)
    check_range("hold_tolerance", hold_tolerance, 0.0, 1.0, low_open=True, high_open=True)
    check_range("min_lowering", min_lowering, 0.0, max_lowering, low_open=True)
    check_range("release_time", release_time, 0.0, low_open=True)
    scene, model = seat.scene, seat.model
    start = clock.perf_counter()
    bar = ProgressBar(scene.settle_time_s, quiet=quiet, description="settle")

    def say(stage, t, message):
        bar.describe(f"settle: {stage}")
        bar.update(t, log[-1].t_end - log[-1].t_start)
        if progress is not None:
            progress(stage, t, message)
    depth_max = scene.gap_m + scene.cushion_thickness_m
    t_max = depth_max / lowering_speed
    hold_amplitude = Ramp(0.0, t_max, level=-depth_max)
    held = seat.variant([RigidDirichlet(seat.it, 1, hold_amplitude),
                         RigidDirichlet(seat.femur, 1, hold_amplitude)])
    holds = np.array([model.dofs.rigid_dof(model.rigid_bodies.index(b), 1)
                      for b in (seat.it, seat.femur)])
    weight = seat.weight_N
    log: list[StageRecord] = []

    # 1. hold and lower: first through most of the gap, then secant steps on S(d)
    depth = max(scene.gap_m - max_lowering, min_lowering)
    q, state, reactions = _static_segment(held, 0.0, depth / lowering_speed, np.zeros(model.n_dof),
                                          model.initial_state(), 2, log, "lower")
    support = float(reactions[holds].sum())
    previous, target = None, 0.5 * hold_tolerance * weight
    while support > hold_tolerance * weight:
        if previous is None or previous[1] - support <= 0.0:
            step = max_lowering
        else:
            slope = (previous[1] - support) / (depth - previous[0])     # N/m, > 0
            step = float(np.clip((support - target) / slope, min_lowering, max_lowering))
        if depth + step >= depth_max:
            raise NumericalFailure(f"lowering reached {depth_max:.3g} m and the cushion still "
                                   f"carries only {weight - support:.4g} N of {weight:.4g} N",
                                   time=depth / lowering_speed)
        previous = (depth, support)
        q, state, reactions = _static_segment(held, depth / lowering_speed,
                                              (depth + step) / lowering_speed, q, state, 1, log,
                                              "lower")
        depth += step
        support = float(reactions[holds].sum())
        say("lower", depth / lowering_speed, f"depth {depth * 1e3:.2f} mm, holds carry "
            f"{support / weight:+.2%} of the weight")

    # 2. release: the holds' forces, ramped to zero
    t1 = depth / lowering_speed
    t2 = t1 + release_time
    ramp_down = Tabular((t1, t2), (1.0, 0.0))
    released = seat.variant(loads=[RigidLoad(seat.it, 1, float(reactions[holds[0]]), ramp_down),
                                   RigidLoad(seat.femur, 1, float(reactions[holds[1]]), ramp_down)])
    q, state, _ = _static_segment(released, t1, t2, q, state, 2, log, "release")
    say("release", t2, "holds released")

    # 3. sit until the end of the settle
    t_end = scene.settle_time_s
    if t_end <= t2:
        raise InputError(f"settle_time_s = {t_end} is not allowed: must be > the lowering and "
                         f"release time {t2:.3g} s")
    q, state, _ = _static_segment(model, t2, t_end, q, state, sit_steps, log, "sit")
    say("sit", t_end, "settled")
    bar.close(t_end)
    stages = _merge(log)
    return SettledState(solution=_at_rest(model, t_end, q, state), method="quasi-static",
                        wall_s=clock.perf_counter() - start,
                        increments=sum(s.increments for s in stages),
                        iterations=sum(s.iterations for s in stages), lowering_depth_m=depth,
                        stages=stages)


def settle_explicit(seat, *, duration: float | None = None, mass_scaling_step: float | None = None,
                    output_interval: float | None = None, on_output=None,
                    quiet: bool = True) -> SettledState:
    """The dynamic reference: drop through the gap and integrate with central differences.

    Parameters
    ----------
    seat : SeatModel
    duration : float, optional
        Simulated time in s (default ``scene.settle_time_s``).
    mass_scaling_step : float, optional
        Target stable step in s for (variable) mass scaling; None: no scaling.
    output_interval, on_output
        ``on_output(state)`` every ``output_interval`` s of simulated time (the sensors' history).
    quiet : bool
        No progress bar.
    """
    from seatfem.analysis import Analysis, Step
    from seatfem.integrators.central_difference import CentralDifference
    from seatfem.integrators.mass_scaling import MassScaling

    duration = seat.scene.settle_time_s if duration is None else check_range(
        "duration", duration, 0.0, low_open=True)
    scaling = None if mass_scaling_step is None else MassScaling(mass_scaling_step, variable=True)
    hook = None if on_output is None else (lambda step, state: on_output(state))
    start = clock.perf_counter()
    result = Analysis(seat.model, [Step("settle", duration, CentralDifference(mass_scaling=scaling),
                                        output_interval=output_interval)],
                      on_output=hook, quiet=quiet).run()
    final = result.final
    return SettledState(solution=final, method="explicit", wall_s=clock.perf_counter() - start,
                        increments=final.increment)


def settle(seat, method: str = "quasi-static", **options) -> SettledState:
    """Settle ``seat`` by ``method`` (``"quasi-static"`` or ``"explicit"``); ``options`` go to
    :func:`settle_quasi_static` or :func:`settle_explicit` (both take ``quiet``; the
    quasi-static one also ``progress(stage, t, message)``).

    >>> from seatfem.study import build_seat_model
    >>> seat = build_seat_model(cushion="saf6060", mesh_size=0.03)
    >>> settled = settle(seat)                                   # doctest: +SKIP
    >>> settled.solution.time, settled.kinetic_J                 # doctest: +SKIP
    (15.0, 0.0)
    """
    if method == "quasi-static":
        return settle_quasi_static(seat, **options)
    if method == "explicit":
        return settle_explicit(seat, **options)
    raise InputError(f"method = {method!r} is not allowed: must be one of {', '.join(METHODS)}")
