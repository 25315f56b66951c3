"""The vibration part of a run: chunked steps, the output hook, the Drucker watch, checkpoints.

The vibration runs as one :class:`~seatfem.analysis.Analysis` whose steps are fixed *chunks*
of ``1/chunks_per_cycle`` of a period. Checkpoints are taken at chunk ends (every cycle, and
whenever ``checkpoint_wall_s`` of wall time have passed), so a resumed run repeats exactly the
calls an uninterrupted run makes and ends with the same numbers
(:mod:`seatfem.study.checkpoint`). At the end of each cycle the bodies are checked against
their Drucker-stable range (:mod:`seatfem.study.strain_watch`) before the checkpoint.
"""

from __future__ import annotations

import time as clock
from dataclasses import replace

from seatfem.analysis import Analysis, Step
from seatfem.errors import NumericalFailure
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.energy import EnergyBalance
from seatfem.integrators.mass_scaling import MassScaling
from seatfem.integrators.newmark import HHT
from seatfem.integrators.solution import SolutionState
from seatfem.integrators.step_control import StepControl
from seatfem.study.checkpoint import Checkpoint, save_checkpoint
from seatfem.study.outputs import FrameWriter, atomic_write_text, history_csv, history_row
from seatfem.study.strain_watch import StrainRangeWatch


def vibration_integrator(inputs: dict, mass_scaling_step: float | None = None):
    """Central differences (stable step × 0.9), or HHT-α (α = −0.05) with increments of
    ``period / inputs["increments_per_cycle"]`` (cut on a failed increment, then grown back).

    ``mass_scaling_step`` (s, explicit only): the target of a fixed
    :class:`~seatfem.integrators.mass_scaling.MassScaling` — every element whose stable step is
    below it gets its density scaled by ``(Δt_target/Δt_e)²``, recomputed at the start of each
    chunk (a chunk whose elements all reach the target unscaled runs unscaled); None: no
    scaling."""
    if inputs["integrator"] == "explicit":
        scaling = (None if mass_scaling_step is None else
                   MassScaling(mass_scaling_step, refuse_useless=False))
        return CentralDifference(mass_scaling=scaling)
    increment = 1.0 / (inputs["frequency_hz"] * inputs["increments_per_cycle"])
    return HHT(step_control=StepControl(initial=increment, maximum=increment))


def drive_start(model, settled: SolutionState) -> SolutionState:
    """The vibration's first state: the settled one with the prescribed dofs already moving at
    the drive's velocity ``v_p = 2πf·A`` (the harmonic base motion starts with a velocity jump).

    The energy balance restarts here with ``E_kin(0) = ½ q̇·M q̇``, the kinetic energy of the
    cushion-bottom nodes that the jump gives. Left at rest, the first increment would set those
    velocities without any work in the balance (the reaction work sees only the smooth part of
    the motion) and the balance would be off by that energy for the rest of the run.
    """
    bc = model.prescribed(settled.time)
    qdot = settled.qdot.copy()
    qdot[bc.dofs] = bc.v
    kinetic = 0.5 * float(qdot @ (model.mass() * qdot))
    return replace(settled, qdot=qdot, energy=EnergyBalance.start(kinetic))


def seat_field_frame(seat, solution, label: str):
    """A field frame of the seat model at ``solution`` titled with the cushion and ``label``."""
    from seatfem.viz.frame import seat_frame
    return seat_frame(seat, solution, title=f"{seat.cushion.label}, {label}")


class Vibration:
    """Runs the cycles after the settle from ``checkpoint`` and records them into ``out``."""

    def __init__(self, seat, sensors, checkpoint, out, sampling, inputs, checkpoint_wall_s,
                 on_output):
        self.seat, self.sensors, self.checkpoint, self.out = seat, sensors, checkpoint, out
        self.sampling, self.inputs, self.on_output = sampling, inputs, on_output
        self.checkpoint_wall_s = checkpoint_wall_s
        self.started = clock.perf_counter()
        self.wall_before = checkpoint.wall_s          # spent before this object took over
        self.rows = list(checkpoint.rows)
        self.frames = FrameWriter(out, checkpoint.frames)
        self.chunks_done = checkpoint.chunks_done
        self.step_sizes = dict(checkpoint.step_sizes)
        self.watch = StrainRangeWatch(seat, checkpoint.warnings)
        self.last_checkpoint = clock.perf_counter()
        period = 1.0 / inputs["frequency_hz"]
        self.chunk = period / sampling.chunks_per_cycle
        self.interval = period / sampling.outputs_per_cycle
        self.n_chunks = inputs["cycles"] * sampling.chunks_per_cycle
        self.t0 = inputs["settle_time_s"]
        self.integrator = vibration_integrator(inputs, self._mass_scaling_step())

    def _mass_scaling_step(self) -> float | None:
        """The mass-scaling target, s: ``inputs["mass_scaling"]`` times the smallest element step
        at the drive's start (computed once and kept in the step sizes, so a resumed run scales
        to the same target); None without scaling."""
        factor = self.inputs.get("mass_scaling", 1.0)
        if self.inputs["integrator"] != "explicit" or factor == 1.0:
            return None
        if "mass_scaling_target_s" not in self.step_sizes:
            start = self.checkpoint.solution
            smallest = float(self.seat.model.element_time_steps(start.q, start.system_state).min())
            self.step_sizes["mass_scaling_target_s"] = factor * smallest
        return self.step_sizes["mass_scaling_target_s"]

    def _steps(self) -> list[Step]:
        per_cycle = self.sampling.chunks_per_cycle
        return [Step(f"cycle {k // per_cycle + 1} ({k % per_cycle + 1}/{per_cycle})",
                     self.chunk, self.integrator, output_interval=self.interval)
                for k in range(self.chunks_done, self.n_chunks)]

    def chunk_end(self, k: int) -> float:
        """End time of chunk ``k`` (1-based), s."""
        return self.t0 + k * self.chunk

    def run(self, progress: bool) -> SolutionState:
        steps = self._steps()
        if not steps:
            return self.checkpoint.solution
        analysis = Analysis(self.seat.model, steps, on_output=self.record, quiet=not progress)
        return analysis.run(start=self.checkpoint.solution).final

    def record(self, step: Step, solution: SolutionState) -> None:
        """The Analysis's output hook: one history row, a frame now and then, and at a chunk's
        end maybe a checkpoint. The call at a step's start repeats the last row and is skipped."""
        if solution.time <= self.rows[-1]["time_s"] + 1e-12 * self.chunk:
            return
        reading = self.sensors.read(solution.q, solution.system_state, qddot=solution.qddot,
                                    time=solution.time)
        self.rows.append(history_row("vibration", solution, reading))
        check_it_above_base(self.seat.scene, reading.it_displacement_y_m, solution)
        sizes = self.step_sizes
        sizes["increments"] = solution.increment - self.rows[0]["increment"]
        chunk_end = solution.time >= self.chunk_end(self.chunks_done + 1) - 1e-9 * self.chunk
        if not chunk_end:          # a chunk's last increment is cut to land on its end
            sizes["min_s"] = min(sizes["min_s"], solution.time_step)
            sizes["max_s"] = max(sizes["max_s"], solution.time_step)
        if "mass_scaling_target_s" in sizes:
            sizes["added_mass_kg"] = max(sizes.get("added_mass_kg", 0.0), solution.added_mass)
        n_vibration = len(self.rows) - 1
        if n_vibration % (self.sampling.outputs_per_cycle // self.sampling.frames_per_cycle) == 0:
            self.frames.add(seat_field_frame(self.seat, solution, f"t = {solution.time:.4f} s"))
        if chunk_end:
            self.chunks_done += 1
            cycle_end = self.chunks_done % self.sampling.chunks_per_cycle == 0
            if cycle_end:
                self.watch.check(solution.q, "vibration", solution.time)
            wall = clock.perf_counter() - self.last_checkpoint
            if cycle_end or self.chunks_done == self.n_chunks or wall >= self.checkpoint_wall_s:
                self.save(solution)
        if self.on_output is not None:
            self.on_output(self.rows[-1])

    def wall_s(self) -> float:
        return self.wall_before + clock.perf_counter() - self.started

    def save(self, solution: SolutionState) -> None:
        self.checkpoint = Checkpoint(self.inputs, solution, list(self.rows),
                                     list(self.frames.frames), self.chunks_done,
                                     self.checkpoint.settle, self.wall_s(), dict(self.step_sizes),
                                     [dict(r) for r in self.watch.records])
        save_checkpoint(self.out, self.checkpoint)
        self.last_checkpoint = clock.perf_counter()
        self.write_outputs()

    def write_outputs(self) -> None:
        """``history.csv`` (every row so far) and ``fields.pvd``, atomically."""
        atomic_write_text(self.out / "history.csv", history_csv(self.rows))
        self.frames.write_collection()


def check_it_above_base(scene, it_displacement_y_m: float, solution: SolutionState) -> None:
    """Stop the run if the IT has passed through the cushion: its lowest point below the lowest
    position of the moving base, ``y_IT − r_IT < y_bottom − A``.

    Contact that lets go (the body falling through the cushion) conserves energy, so the energy
    check alone does not catch it; this does, with the time and step. The history rows up to
    this one are kept.
    """
    lowest = scene.it_centre[1] + it_displacement_y_m - scene.it_radius_m
    floor = scene.cushion_bottom_y_m - scene.base_amplitude_m
    if lowest < floor:
        raise NumericalFailure(f"the IT passed through the cushion: its lowest point is at "
                               f"y = {lowest:.4g} m, below the base's lowest position {floor:.4g} m "
                               "(contact lost)", time=solution.time, step=solution.increment)
