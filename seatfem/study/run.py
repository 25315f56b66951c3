"""One case of the study end to end: build, settle, vibrate, record, with outputs that last.

:func:`run_case` builds the seat model for one cushion and one frequency, settles it
(quasi-static, :func:`~seatfem.study.settle.settle`) up to ``settle_time`` and then drives the
cushion bottom through ``cycles`` periods of ``u_y = A sin 2πf(t − t_settle)`` with central
differences (``"explicit"``) or HHT-α (``"implicit"``). The sensors are read
``outputs_per_cycle`` times a cycle into ``history.csv``; frames of the fields go to
``fields.pvd``; ``summary.json`` sums the run up (:mod:`seatfem.study.outputs`).

The vibration runs as one :class:`~seatfem.analysis.Analysis` whose steps are fixed *chunks*
of ``1/chunks_per_cycle`` of a period. Checkpoints are taken at chunk ends (every cycle, and
whenever ``checkpoint_wall_s`` of wall time have passed), so ``resume=True`` repeats exactly the
calls an uninterrupted run makes and ends with the same numbers
(:mod:`seatfem.study.checkpoint`).
"""

from __future__ import annotations

import math
import signal
import threading
import time as clock
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

from seatfem.analysis import Analysis, Step
from seatfem.errors import InputError, check_range
from seatfem.integrators.central_difference import CentralDifference
from seatfem.integrators.energy import EnergyBalance
from seatfem.integrators.newmark import HHT
from seatfem.integrators.solution import SolutionState
from seatfem.integrators.step_control import StepControl
from seatfem.scene import PaperScene
from seatfem.study.checkpoint import Checkpoint, load_checkpoint, save_checkpoint
from seatfem.study.cushions import Cushion
from seatfem.study.outputs import (FrameWriter, atomic_write_text, history_csv, history_row,
                                   remove_temporaries, write_summary)
from seatfem.study.run_inputs import Sampling, prepare_inputs
from seatfem.study.run_summary import run_summary
from seatfem.study.seat_model import build_seat_model
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import settle


@dataclass
class RunResult:
    """What :func:`run_case` returns: the directory, the summary, the history rows and the final
    state (``resumed``: whether it went on from a checkpoint)."""

    out_dir: Path
    summary: dict
    rows: list
    final: SolutionState
    resumed: bool = False


def _integrator(name: str, period: float, sampling: Sampling):
    """Central differences (stable step × 0.9), or HHT-α (α = −0.05) with increments of at
    most one output interval."""
    if name == "explicit":
        return CentralDifference()
    interval = period / sampling.outputs_per_cycle
    return HHT(step_control=StepControl(initial=interval, maximum=interval))


@contextmanager
def _signal_handlers_kept():
    """Restore the SIGINT and SIGTERM handlers on exit: gmsh's initialisation replaces them
    (Ctrl-C would then kill the run at once instead of raising KeyboardInterrupt, and the rows
    after the last checkpoint would not be written)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    kept = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for number, handler in kept.items():
            if handler is not None:
                signal.signal(number, handler)


def _open_directory(out_dir) -> Path:
    out = Path(out_dir)
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / "fields").mkdir(exist_ok=True)
        probe = out / ".write_test"
        probe.write_bytes(b"")
        probe.unlink()
        remove_temporaries(out)
    except OSError as exc:
        raise InputError(f"out_dir = {str(out)!r} is not allowed: cannot write there "
                         f"({exc.strerror or exc})") from None
    return out


def run_case(scene: PaperScene | None = None, cushion: Cushion | str = "saf6060",
             frequency_hz: float = 20.0, cycles: int = 2, settle_time: float | None = None,
             mesh_size: float | None = None, integrator: str = "explicit",
             out_dir: str | Path = "run", quick: bool = False, resume: bool = False,
             progress: bool = True, *, sampling: Sampling | None = None,
             checkpoint_wall_s: float = 60.0,
             on_output: Callable[[dict], None] | None = None) -> RunResult:
    """Run one case of the study and write its outputs to ``out_dir``.

    Parameters
    ----------
    scene : PaperScene, optional
        Default ``PaperScene()``.
    cushion : Cushion or str
        ``"saf6060"``, ``"elastic15000"`` or ``"elastic20000"``.
    frequency_hz : float
        Base-vibration frequency f > 0, Hz.
    cycles : int
        Periods of base motion after the settle; 0 runs the settle only.
    settle_time : float, optional
        End of the settle (and start of the drive), s; default ``scene.settle_time_s``.
    mesh_size : float, optional
        Far-field element size, m; default ``scene.mesh_size_m`` (0.03 when ``quick``).
    integrator : {"explicit", "implicit"}
        Central differences or HHT-α for the vibration.
    out_dir : str or Path
        Where ``history.csv``, ``summary.json``, ``fields.pvd``, ``fields/`` and
        ``checkpoint.pkl`` go (created).
    quick : bool
        Coarse mesh and fewer outputs and frames (:meth:`Sampling.for_mode`).
    resume : bool
        Go on from ``out_dir/checkpoint.pkl`` (InputError if it was run with other inputs; a
        fresh start when there is none).
    progress : bool
        Progress bars (simulated time, step size, ETA).
    sampling : Sampling, optional
        Outputs, frames and chunks per cycle (default :meth:`Sampling.for_mode`).
    checkpoint_wall_s : float
        Wall time after which a chunk end also writes a checkpoint, s (each cycle's end does).
    on_output : callable, optional
        ``on_output(row)`` after each history row is recorded (a row is a dict of
        :data:`~seatfem.study.outputs.HISTORY_COLUMNS`).

    Returns
    -------
    RunResult

    Raises
    ------
    InputError
        Bad input or a directory that cannot be written.
    NumericalFailure
        The run failed (with time, step and element or node); the rows so far are written.
    """
    sampling = Sampling.for_mode(quick) if sampling is None else sampling
    check_range("checkpoint_wall_s", checkpoint_wall_s, 0.0)
    scene, inputs = prepare_inputs(scene, cushion, frequency_hz, cycles, settle_time, mesh_size,
                                   integrator, quick, sampling)
    out = _open_directory(out_dir)
    started = clock.perf_counter()
    checkpoint = load_checkpoint(out, inputs) if resume else None
    with _signal_handlers_kept():
        seat = build_seat_model(scene, inputs["cushion"], frequency_hz=inputs["frequency_hz"],
                                mesh_size=inputs["mesh_size_m"])
    sensors = SeatSensors(seat)
    if checkpoint is not None and checkpoint.solution.q.shape != (seat.model.n_dof,):
        raise InputError(f"--resume: the checkpoint has {checkpoint.solution.q.shape[0]} dofs, "
                         f"this mesh {seat.model.n_dof} (rerun without --resume)")
    if checkpoint is None:
        settled = settle(seat, quiet=not progress)
        solution = settled.solution
        rows = [history_row("settle", solution, sensors.read(
            solution.q, solution.system_state, qddot=solution.qddot, time=solution.time))]
        frames = FrameWriter(out)
        frames.add(_frame(seat, solution, "settled"))
        settle_info = {"method": settled.method, "wall_s": settled.wall_s,
                       "increments": settled.increments, "iterations": settled.iterations,
                       "lowering_depth_m": settled.lowering_depth_m}
        checkpoint = Checkpoint(inputs, drive_start(seat.model, solution), rows, frames.frames, 0,
                                settle_info,
                                clock.perf_counter() - started,
                                {"min_s": math.inf, "max_s": 0.0, "increments": 0})
        save_checkpoint(out, checkpoint)
        resumed = False
    else:
        resumed = True
    runner = _Vibration(seat, sensors, checkpoint, out, sampling, inputs, checkpoint_wall_s,
                        on_output)
    try:
        final = runner.run(progress)
    finally:
        runner.write_outputs()
    summary = run_summary(seat, runner.checkpoint, runner.rows, inputs, runner.wall_s())
    write_summary(out / "summary.json", summary)
    return RunResult(out, summary, runner.rows, final, resumed)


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


def _frame(seat, solution, label: str):
    from seatfem.viz.frame import seat_frame
    return seat_frame(seat, solution, title=f"{seat.cushion.label}, {label}")


class _Vibration:
    """The vibration part of a run: chunked steps, the output hook, the checkpoints."""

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
        self.last_checkpoint = clock.perf_counter()
        period = 1.0 / inputs["frequency_hz"]
        self.chunk = period / sampling.chunks_per_cycle
        self.interval = period / sampling.outputs_per_cycle
        self.n_chunks = inputs["cycles"] * sampling.chunks_per_cycle
        self.t0 = inputs["settle_time_s"]
        self.integrator = _integrator(inputs["integrator"], period, sampling)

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
        sizes = self.step_sizes
        sizes["increments"] = solution.increment - self.rows[0]["increment"]
        chunk_end = solution.time >= self.chunk_end(self.chunks_done + 1) - 1e-9 * self.chunk
        if not chunk_end:          # a chunk's last increment is cut to land on its end
            sizes["min_s"] = min(sizes["min_s"], solution.time_step)
            sizes["max_s"] = max(sizes["max_s"], solution.time_step)
        n_vibration = len(self.rows) - 1
        if n_vibration % (self.sampling.outputs_per_cycle // self.sampling.frames_per_cycle) == 0:
            self.frames.add(_frame(self.seat, solution, f"t = {solution.time:.4f} s"))
        if chunk_end:
            self.chunks_done += 1
            wall = clock.perf_counter() - self.last_checkpoint
            if (self.chunks_done % self.sampling.chunks_per_cycle == 0
                    or self.chunks_done == self.n_chunks or wall >= self.checkpoint_wall_s):
                self.save(solution)
        if self.on_output is not None:
            self.on_output(self.rows[-1])

    def wall_s(self) -> float:
        return self.wall_before + clock.perf_counter() - self.started

    def save(self, solution: SolutionState) -> None:
        self.checkpoint = Checkpoint(self.inputs, solution, list(self.rows),
                                     list(self.frames.frames), self.chunks_done,
                                     self.checkpoint.settle, self.wall_s(), dict(self.step_sizes))
        save_checkpoint(self.out, self.checkpoint)
        self.last_checkpoint = clock.perf_counter()
        self.write_outputs()

    def write_outputs(self) -> None:
        """``history.csv`` (every row so far) and ``fields.pvd``, atomically."""
        atomic_write_text(self.out / "history.csv", history_csv(self.rows))
        self.frames.write_collection()
