"""Where an explicit increment's time goes *while the loop runs*, stage by stage.

Timing each part of an increment alone (``explicit_throughput.breakdown``) repeats one call on
warm caches; in the running loop the bodies' arrays (megabytes at 10k elements) evict the
caches between stages, and small-array, Python-heavy code pays for it: on the 10k-element
throughput model the contact took 375 µs per increment in the loop against 250 µs alone, the
bodies 3.0 ms against 2.2 ms. This module times the stages inside a real run instead: it wraps
the model's own objects (each force path's kinematics, material calls, stress-to-force step, bulk
viscosity and scatter, each contact's force) for the run and unwraps them afterwards, so the
code that runs is the code that is timed (a wrapper costs two ``perf_counter`` calls).

>>> clock = StageClock()
>>> class Part:
...     def work(self, x):
...         return 2 * x
>>> part = Part()
>>> clock.wrap(part, "work", "work")
>>> part.work(3), sorted(clock.seconds)
(6, ['work'])
>>> clock.unwrap_all(); "work" in vars(part)
False
"""

from __future__ import annotations

import time


class StageClock:
    """Adds up the seconds spent in wrapped methods of live objects, by stage name."""

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self._wrapped: list[tuple[object, str]] = []

    def wrap(self, owner, method: str, stage: str) -> None:
        """Time ``owner.method`` as ``stage`` (an instance attribute shadows the class's); an
        object met twice (a material two bodies share) is wrapped once."""
        if any(o is owner and m == method for o, m in self._wrapped):
            return
        real = getattr(owner, method)
        seconds = self.seconds
        seconds.setdefault(stage, 0.0)

        def timed(*args, **kwargs):
            start = time.perf_counter()
            try:
                return real(*args, **kwargs)
            finally:
                seconds[stage] += time.perf_counter() - start

        setattr(owner, method, timed)
        self._wrapped.append((owner, method))

    def unwrap_all(self) -> None:
        """Remove every wrapper: the objects use their class's methods again."""
        for owner, method in self._wrapped:
            delattr(owner, method)
        self._wrapped.clear()


def loop_breakdown(model, integrator, state, increments: int, dt: float) -> dict[str, float]:
    """Seconds per increment of each stage, from runs of ``integrator`` over ``increments`` and
    twice as many increments of about ``dt`` (s) from ``state`` (their difference leaves out a run's start-up:
    its first force call, the mass and the first stable step): ``bodies`` (whole body calls)
    and, inside them, ``body_kinematics``, ``body_material`` (stress, and stress with modulus
    on the calls that refresh the bulk viscosity's wave speeds), ``body_forces`` (stress to
    nodal forces, with the bulk viscosity and hourglass), ``body_bulk_viscosity`` (part of
    ``body_forces``), ``body_scatter`` and ``body_other`` (the gather of the velocities and the
    rest); ``contact``; ``rest`` (the model's dof maps and sums, loads, the integrator's vector
    work and step estimates); ``increment``, their sum."""
    runs = []
    for length in (increments, 2 * increments):
        clock = StageClock()
        for group in model.force_groups:      # the bodies that share a force path, at once
            clock.wrap(group, "internal_force", "bodies")
            clock.wrap(group.path, "kinematics", "body_kinematics")
            for section in group.path.sections:
                clock.wrap(section.material, "first_piola_kirchhoff", "body_material")
                clock.wrap(section.material, "stress_and_modulus", "body_material")
            clock.wrap(group.path, "forces", "body_forces")
            clock.wrap(group.path, "_bulk_viscous", "body_bulk_viscosity")
            clock.wrap(group.path.scatter, "vector", "body_scatter")
        for contact in model.contacts:
            clock.wrap(contact, "force", "contact")
        try:
            start = time.perf_counter()
            end = integrator.advance(model, state, state.time + length * dt)
            clock.seconds["increment"] = time.perf_counter() - start
        finally:
            clock.unwrap_all()
        runs.append((end.increment, clock.seconds))
    (n_short, short), (n_long, long) = runs
    parts = {stage: (long[stage] - short[stage]) / (n_long - n_short) for stage in long}
    inner = ("body_kinematics", "body_material", "body_forces", "body_scatter")
    parts["body_other"] = parts["bodies"] - sum(parts[k] for k in inner)
    parts["rest"] = parts["increment"] - parts["bodies"] - parts.get("contact", 0.0)
    return parts


def describe(values, key: str = "{}", unit: str = "s") -> str:
    """One line of the stages of :func:`loop_breakdown`, read from ``values[key.format(stage)]``
    (its own result, or a bench's row of scaled ``loop_*`` entries) and labelled ``unit``."""
    v = {stage: values[key.format(stage)] for stage in (
        "bodies", "body_kinematics", "body_material", "body_forces", "body_bulk_viscosity",
        "body_scatter", "body_other", "rest", "increment")}
    contact = values.get(key.format("contact"), 0.0)
    return (f"in the loop: bodies {v['bodies']:.3f} (kinematics {v['body_kinematics']:.3f}, "
            f"material {v['body_material']:.3f}, stress to forces {v['body_forces']:.3f} of which "
            f"bulk viscosity {v['body_bulk_viscosity']:.3f}, scatter {v['body_scatter']:.3f}, "
            f"other {v['body_other']:.3f}), contact {contact:.3f}, rest "
            f"{v['rest']:.3f} {unit} (of {v['increment']:.3f})")
