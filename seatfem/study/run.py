"""One case of the study end to end: build, settle, vibrate, record, with outputs that last.

:func:`run_case` builds the seat model for one cushion and one frequency, settles it
(quasi-static, :func:`~seatfem.study.settle.settle`) up to ``settle_time`` and then drives the
cushion bottom through ``cycles`` periods of ``u_y = A sin 2πf(t − t_settle)`` with central
differences (``"explicit"``), HHT-α (``"implicit"``) or whichever of the two
:func:`~seatfem.study.fidelity.choose_fidelity` picks (``"auto"``, see
:mod:`seatfem.study.run_inputs`). The sensors are read ``outputs_per_cycle`` times a cycle into
``history.csv``; frames of the fields go to ``fields.pvd``; ``summary.json`` sums the run up
(:mod:`seatfem.study.outputs`), with the fidelity chosen and the Drucker warnings
(:mod:`seatfem.study.strain_watch`). The cycles themselves run in
:class:`~seatfem.study.vibration.Vibration`, in chunks that make ``resume=True`` end with the
same numbers as an uninterrupted run (:mod:`seatfem.study.checkpoint`).
"""

from __future__ import annotations

import math
import signal
import textwrap
import threading
import time as clock
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Callable

import numpy as np

from seatfem.errors import InputError, check_range
from seatfem.integrators.solution import SolutionState
from seatfem.scene import PaperScene
from seatfem.study.checkpoint import Checkpoint, load_checkpoint, save_checkpoint
from seatfem.study.cushions import Cushion
from seatfem.study.outputs import (FrameWriter, atomic_write_text, history_row,
                                   remove_temporaries, write_summary)
from seatfem.study.run_inputs import Options, Sampling, prepare_inputs, sampling_of
from seatfem.study.run_summary import run_summary
from seatfem.study.scene_file import scene_file_text
from seatfem.study.seat_model import build_seat_model
from seatfem.study.sensors import SeatSensors
from seatfem.study.settle import settle
from seatfem.study.strain_watch import StrainRangeWatch
from seatfem.study.vibration import Vibration, drive_start, seat_field_frame

#: The resolved scene file every run writes into its directory.
SCENE_FILE_NAME = "scene.toml"


@dataclass
class RunResult:
    """What :func:`run_case` returns: the directory, the summary, the history rows and the final
    state (``resumed``: whether it went on from a checkpoint)."""

    out_dir: Path
    summary: dict
    rows: list
    final: SolutionState
    resumed: bool = False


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
             progress: bool = True, *, increments_per_cycle: int | None = None,
             element: str = "quad", penalty_scale: float = 10.0, prony: bool = True,
             moduli: str = "long-term", accuracy_target: float = 0.02,
             mass_scaling: float | None = None, precision: str = "float64",
             sampling: Sampling | None = None,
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
        Far-field element size, m; default: the chooser's (``"auto"``), else
        ``scene.mesh_size_m`` (0.03 when ``quick``).
    integrator : {"explicit", "implicit", "auto"}
        Central differences, HHT-α, or the choice of
        :func:`~seatfem.study.fidelity.choose_fidelity` for ``accuracy_target``.
    out_dir : str or Path
        Where ``scene.toml`` (the resolved inputs as a scene file), ``history.csv``,
        ``summary.json``, ``fields.pvd``, ``fields/`` and ``checkpoint.pkl`` go (created).
    quick : bool
        Coarse mesh and fewer outputs and frames (:meth:`Sampling.for_mode`).
    resume : bool
        Go on from ``out_dir/checkpoint.pkl`` (InputError if it was run with other inputs; a
        fresh start when there is none).
    progress : bool
        Progress bars (simulated time, step size, ETA).
    increments_per_cycle : int, optional
        Implicit only: HHT increments per period (default: the chooser's with ``"auto"``, else
        one per output). Every output falls on an increment's end: more increments than
        outputs are rounded up to a multiple of them, fewer make one output per increment
        (:func:`~seatfem.study.run_inputs.implicit_sampling`).
    element : {"quad", "tri"}
        Quad4R on a quadrilateral mesh, or Tri3 on a triangular one.
    penalty_scale : float
        Contact penalty ε = scale · M/h (> 0).
    prony : bool
        Prony series on cushion and muscle.
    moduli : {"long-term", "instantaneous"}
        How the materials read their constants when a Prony series is attached.
    accuracy_target : float
        Relative error on the pressure at B that ``"auto"`` aims at, in (0, 1).
    mass_scaling : float, optional
        Explicit only: scale the element masses so that every element's stable step is at
        least this multiple of the smallest one at the drive's start (>= 1; the added mass is
        in ``summary["step_sizes"]["vibration"]``). Default: the chooser's (``"auto"``), else 1
        (no scaling).
    precision : {"float64", "float32"}
        Explicit only: the floating-point type of the bodies' force path in the cycles
        (float32: a twin of the seat on the same mesh, the settled state cast to it; the settle
        runs float64). With ``"auto"`` it applies where central differences are chosen.
    sampling : Sampling, optional
        Outputs, frames and chunks per cycle (default :meth:`Sampling.for_mode`; an implicit
        run may lower them to its increments, see above).
    checkpoint_wall_s : float
        Wall time after which a chunk end also writes a checkpoint, s (each cycle's end does).
    on_output : callable, optional
        ``on_output(row)`` after each history row is recorded (a row is a dict of
        :data:`~seatfem.study.outputs.HISTORY_COLUMNS`).

    Returns
    -------
    RunResult
        Its summary has ``summary["fidelity"]`` (what was requested and chosen, and why) and
        ``summary["warnings"]`` (Drucker warnings, at most one per material and step).

    Raises
    ------
    InputError
        Bad input or a directory that cannot be written.
    NumericalFailure
        The run failed (with time, step and element or node); the rows so far are written.
    """
    check_range("checkpoint_wall_s", checkpoint_wall_s, 0.0)
    options = Options(integrator, increments_per_cycle, element, penalty_scale, prony, moduli,
                      accuracy_target, mass_scaling, precision)
    scene, inputs, fidelity = prepare_inputs(scene, cushion, frequency_hz, cycles, settle_time,
                                             mesh_size, options, quick, sampling)
    sampling = sampling_of(inputs)
    out = _open_directory(out_dir)
    started = clock.perf_counter()
    checkpoint = load_checkpoint(out, inputs) if resume else None      # refused: nothing written
    atomic_write_text(out / SCENE_FILE_NAME, resolved_scene_text(scene, inputs, options, fidelity))
    with _signal_handlers_kept():
        seat = build_seat_model(scene, inputs["cushion"], frequency_hz=inputs["frequency_hz"],
                                mesh_size=inputs["mesh_size_m"], element=options.element,
                                penalty_scale=options.penalty_scale, prony=options.prony,
                                moduli=options.moduli)
    sensors = SeatSensors(seat)
    if checkpoint is not None and checkpoint.solution.q.shape != (seat.model.n_dof,):
        raise InputError(f"--resume: the checkpoint has {checkpoint.solution.q.shape[0]} dofs, "
                         f"this mesh {seat.model.n_dof} (rerun without --resume)")
    resumed = checkpoint is not None
    if checkpoint is None:
        checkpoint = _settled_checkpoint(seat, sensors, inputs, out, progress, started)
    if inputs["precision"] != "float64":
        seat, checkpoint = _in_precision(seat, checkpoint, np.dtype(inputs["precision"]), options)
        sensors = SeatSensors(seat)
    runner = Vibration(seat, sensors, checkpoint, out, sampling, inputs, checkpoint_wall_s,
                       on_output)
    try:
        final = runner.run(progress)
    finally:
        runner.write_outputs()
    summary = run_summary(seat, runner.checkpoint, runner.rows, inputs, runner.wall_s())
    summary["fidelity"] = fidelity
    summary["warnings"] = runner.checkpoint.warnings
    write_summary(out / "summary.json", summary)
    return RunResult(out, summary, runner.rows, final, resumed)


def resolved_scene_text(scene, inputs: dict, options: Options, fidelity: dict) -> str:
    """The scene file of a run as it was resolved: the integrator, mesh size, increments and
    sampling it uses (not "auto"), so ``seatfem run DIR/scene.toml`` repeats it exactly."""
    run = {key: inputs[key] for key in ("cushion", "frequency_hz", "cycles", "element",
                                        "integrator", "increments_per_cycle", "penalty_scale",
                                        "prony", "moduli", "quick", "mass_scaling",
                                        "precision")}
    run |= {"mesh_size": inputs["mesh_size_m"], "accuracy_target": options.accuracy_target}
    header = textwrap.wrap(f"The inputs of a seatfem run, resolved. Integrator requested: "
                           f"{fidelity['requested']}; used: {inputs['integrator']} "
                           f"({fidelity['reason']}).", 95)
    return scene_file_text(scene, run, sampling_of(inputs), header="\n".join(header))


def _in_precision(seat, checkpoint: Checkpoint, dtype, options: Options):
    """A twin of ``seat`` on the same mesh with bodies of ``dtype``, and ``checkpoint`` with
    its state cast to them (a settled checkpoint's is float64; a later one's has ``dtype``)."""
    twin = build_seat_model(seat.scene, seat.cushion, frequency_hz=seat.frequency_hz,
                            mesh=seat.mesh, penalty_scale=options.penalty_scale,
                            prony=options.prony, moduli=options.moduli, dtype=dtype)
    solution = checkpoint.solution
    cast = replace(solution, system_state=solution.system_state.astype(dtype))
    return twin, replace(checkpoint, solution=cast)


def _settled_checkpoint(seat, sensors, inputs, out, progress, started) -> Checkpoint:
    """Settle, record the settled row and frame, check the strain range, save checkpoint 0."""
    settled = settle(seat, quiet=not progress)
    solution = settled.solution
    rows = [history_row("settle", solution, sensors.read(
        solution.q, solution.system_state, qddot=solution.qddot, time=solution.time))]
    frames = FrameWriter(out)
    frames.add(seat_field_frame(seat, solution, "settled"))
    watch = StrainRangeWatch(seat)
    watch.check(solution.q, "settle", solution.time)
    settle_info = {"method": settled.method, "wall_s": settled.wall_s,
                   "increments": settled.increments, "iterations": settled.iterations,
                   "lowering_depth_m": settled.lowering_depth_m}
    checkpoint = Checkpoint(inputs, drive_start(seat.model, solution), rows, frames.frames, 0,
                            settle_info, clock.perf_counter() - started,
                            {"min_s": math.inf, "max_s": 0.0, "increments": 0}, watch.records)
    save_checkpoint(out, checkpoint)
    return checkpoint
