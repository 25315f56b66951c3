"""Checkpoints of a run: enough to go on after Ctrl-C or a kill and end with the same result.

A run advances its vibration in fixed *chunks* (a fraction of a cycle each, the same chunks
whether or not it is interrupted), and a checkpoint is only ever taken at the end of a chunk.
A resumed run therefore repeats exactly the integrator calls an uninterrupted one makes, from
the same state, and its numbers are the same to the last bit.

A :class:`Checkpoint` holds the run's inputs (a resume with other inputs is refused), the
:class:`~seatfem.integrators.solution.SolutionState` at the chunk's end (displacements,
velocities, accelerations, the material and contact history, the energy balance), the history
rows so far, the frames written so far and the chunks done. It is pickled atomically to
``checkpoint.pkl`` in the run's directory.
"""

from __future__ import annotations

import pickle
from dataclasses import dataclass, field
from pathlib import Path

from seatfem.errors import InputError
from seatfem.study.outputs import atomic_write_bytes

CHECKPOINT_NAME = "checkpoint.pkl"
#: Bumped when the layout of :class:`Checkpoint` (or of the states it holds) changes; older files
#: are refused. 3: the Prony history's tensors in the order (xx, yy, zz, xy, yz, xz).
FORMAT_VERSION = 3


@dataclass
class Checkpoint:
    """The state of a run at the end of its ``chunks_done``-th vibration chunk (0: settled).

    Attributes
    ----------
    inputs : dict
        The run's inputs (JSON-like values), compared on resume.
    solution : SolutionState
        Where the next chunk starts.
    rows : list of dict
        History rows up to and including ``solution.time``.
    frames : list of (float, str)
        Field frames written so far: time (s) and file name relative to the run's directory.
    chunks_done : int
        Vibration chunks completed.
    settle : dict
        What the settle reported (wall time, increments, iterations, lowering depth).
    wall_s : float
        Wall time spent so far, s (settle and chunks, over all sessions of the run).
    step_sizes : dict
        ``{"min_s", "max_s", "increments"}`` of the vibration so far.
    warnings : list of dict
        Drucker warnings so far (:class:`~seatfem.study.strain_watch.StrainRangeWatch`).
    format_version : int
    """

    inputs: dict
    solution: object
    rows: list
    frames: list
    chunks_done: int
    settle: dict
    wall_s: float
    step_sizes: dict = field(default_factory=dict)
    warnings: list = field(default_factory=list)
    format_version: int = FORMAT_VERSION


def save_checkpoint(out_dir: str | Path, checkpoint: Checkpoint) -> Path:
    """Pickle ``checkpoint`` to ``out_dir/checkpoint.pkl`` atomically."""
    return atomic_write_bytes(Path(out_dir) / CHECKPOINT_NAME,
                              pickle.dumps(checkpoint, protocol=pickle.HIGHEST_PROTOCOL))


def differing_inputs(saved: dict, wanted: dict) -> list[str]:
    """Keys whose values differ between two input dicts (missing keys count).

    >>> differing_inputs({"cycles": 2, "f": 20.0}, {"cycles": 3, "f": 20.0})
    ['cycles']
    """
    return sorted(k for k in set(saved) | set(wanted) if saved.get(k) != wanted.get(k))


def load_checkpoint(out_dir: str | Path, inputs: dict) -> Checkpoint | None:
    """The checkpoint in ``out_dir``, or None when there is none.

    Raises
    ------
    InputError
        When the file is not a checkpoint of this format, or was written with other inputs
        (the message names the first differing input and both values).
    """
    path = Path(out_dir) / CHECKPOINT_NAME
    if not path.exists():
        return None
    try:
        with open(path, "rb") as stream:
            checkpoint = pickle.load(stream)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ImportError) as exc:
        raise InputError(f"--resume: {path} is not a readable checkpoint ({exc})") from None
    if not isinstance(checkpoint, Checkpoint) or checkpoint.format_version != FORMAT_VERSION:
        raise InputError(f"--resume: {path} is not a checkpoint of format {FORMAT_VERSION}")
    changed = differing_inputs(checkpoint.inputs, inputs)
    if changed:
        key = changed[0]
        raise InputError(f"--resume: {key} = {inputs.get(key)!r} is not allowed: the checkpoint "
                         f"in {out_dir} was run with {key} = {checkpoint.inputs.get(key)!r} "
                         f"(rerun without --resume to start over)")
    return checkpoint
