"""What a run leaves on disk: the history table, the summary and the field frames, all atomic.

Every file is written to a temporary file in its own directory and then moved over the old one
with :func:`os.replace`, which is atomic on POSIX and Windows: a reader (or a run killed halfway)
sees either the old file or the new one, never half of one.

* ``history.csv`` — one row per output time, the columns :data:`HISTORY_COLUMNS` (units in the
  names); every cell a finite number but ``time_step_s`` of the first row, which is empty (the
  vibration's start state has taken no increment yet);
* ``summary.json`` — inputs, mesh statistics, masses, step sizes, the settled value and the
  per-step extremes of each sensor, the amplitude of sensor B (:func:`b_amplitude`);
* ``fields.pvd`` + ``fields/fields_NNNN.vtu`` — ParaView frames (:class:`FrameWriter`).
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
import tempfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from seatfem.errors import InputError, NumericalFailure

#: Sensor columns of the history (all from :class:`~seatfem.study.sensors.SensorReading`).
SENSOR_COLUMNS = ("pressure_A_Pa", "pressure_B_Pa", "pressure_C_Pa", "pressure_max_Pa",
                  "mises_IT_Pa", "contact_force_N", "contact_vertical_N", "reaction_y_N",
                  "it_displacement_x_m", "it_displacement_y_m", "compression_B", "compression_max")
#: Every column of ``history.csv``, in order.
HISTORY_COLUMNS = ("time_s", "step", "increment", "time_step_s", *SENSOR_COLUMNS, "kinetic_J",
                   "internal_J", "external_work_J", "reaction_work_J", "energy_error_J",
                   "energy_scale_J")


_UMASK = os.umask(0)
os.umask(_UMASK)


def atomic_write_bytes(path: str | Path, data: bytes) -> Path:
    """Write ``data`` to ``path`` atomically (temporary file in the same directory, fsync,
    :func:`os.replace`), with the permissions an ordinary new file gets (``0666 & ~umask``)."""
    path = Path(path)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.chmod(temporary, 0o666 & ~_UMASK)          # mkstemp makes it private (0600)
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
            stream.flush()
            os.fsync(stream.fileno())
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise
    return path


def remove_temporaries(out_dir: str | Path) -> list[Path]:
    """Delete the temporary files a killed run may have left in ``out_dir`` (``.NAME.*.tmp``
    from :func:`atomic_write_bytes`, ``fields/.tmp_*.vtu`` from :class:`FrameWriter`); returns
    them."""
    out = Path(out_dir)
    stale = [*out.glob(".*.tmp"), *(out / "fields").glob(".tmp_*.vtu")]
    for path in stale:
        path.unlink(missing_ok=True)
    return stale


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return atomic_write_bytes(path, text.encode("utf-8"))


def history_row(step: str, solution, reading) -> dict:
    """One history row from a :class:`~seatfem.integrators.solution.SolutionState` and the
    :class:`~seatfem.study.sensors.SensorReading` at it.

    The energies are those of the run's balance since the end of the settle:
    ``energy_error_J = E_kin + W_int − W_ext − W_reac − E_kin(0)`` and ``energy_scale_J`` the
    largest energy seen (the drift is their ratio).
    """
    energy = solution.energy
    row = {"time_s": float(solution.time), "step": step, "increment": int(solution.increment),
           "time_step_s": float(solution.time_step)}
    row.update(reading.as_dict())
    row.update(kinetic_J=float(energy.kinetic), internal_J=float(energy.internal_work),
               external_work_J=float(energy.external_work),
               reaction_work_J=float(energy.reaction_work), energy_error_J=float(energy.residual),
               energy_scale_J=float(energy.scale))
    bad = [name for name, value in row.items()
           if isinstance(value, float) and not math.isfinite(value) and name != "time_step_s"]
    if bad:
        raise NumericalFailure(f"non-finite {', '.join(bad)} in the outputs",
                               time=float(solution.time), step=int(solution.increment))
    return row


def history_csv(rows: list[dict]) -> str:
    """The rows as CSV text with the header :data:`HISTORY_COLUMNS` (floats with 17 digits, so
    that a value read back is the value written; a step size that is not a number, that of a
    state before its first increment, as an empty cell: the CSV way to say "no value", which
    spreadsheets and ``pandas.read_csv`` read as missing)."""
    stream = io.StringIO()
    writer = csv.writer(stream, lineterminator="\n")
    writer.writerow(HISTORY_COLUMNS)
    for row in rows:
        writer.writerow([_cell(row[c]) for c in HISTORY_COLUMNS])
    return stream.getvalue()


def _cell(value) -> str:
    """A history value as CSV text: ``repr`` of a finite float, "" for NaN, else ``str``.

    >>> _cell(0.1), _cell(float("nan")), _cell("settle")
    ('0.1', '', 'settle')
    """
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else ""
    return str(value)


def read_history(path: str | Path) -> dict[str, np.ndarray]:
    """``history.csv`` back as columns: ``{name: (n_rows,) array}`` (``step`` as strings, an
    empty cell as NaN)."""
    with open(path, newline="") as stream:
        rows = list(csv.DictReader(stream))
    return {c: np.array([r[c] for r in rows], dtype=object) if c == "step" else
            np.array([float(r[c]) if r[c] else math.nan for r in rows])
            for c in HISTORY_COLUMNS}


def sensor_extremes(rows: list[dict]) -> dict[str, dict[str, dict[str, float]]]:
    """Per step and per sensor the ``{"max", "min"}`` over the step's rows."""
    out: dict = {}
    for step in dict.fromkeys(r["step"] for r in rows):
        mine = [r for r in rows if r["step"] == step]
        out[step] = {c: {"max": max(r[c] for r in mine), "min": min(r[c] for r in mine)}
                     for c in SENSOR_COLUMNS}
    return out


def b_amplitude(rows: list[dict], start_s: float, frequency_hz: float, cycles: int,
                last: int = 10) -> dict[str, float]:
    """Amplitude of sensor B over the last ``n = min(last, cycles)`` cycles of the vibration:
    ``amplitude = (max − min)/2`` and ``peak_to_peak = max − min`` of ``pressure_B_Pa`` over the
    rows with ``t ≥ start_s + (cycles − n)/f`` (Pa); ``n_cycles = n``. NaN without cycles."""
    n = min(last, cycles)
    if n <= 0:
        return {"amplitude_Pa": math.nan, "peak_to_peak_Pa": math.nan, "n_cycles": 0}
    t0 = start_s + (cycles - n) / frequency_hz
    tolerance = 1e-9 / frequency_hz
    values = [r["pressure_B_Pa"] for r in rows
              if r["step"] != "settle" and r["time_s"] >= t0 - tolerance]
    span = max(values) - min(values)
    return {"amplitude_Pa": 0.5 * span, "peak_to_peak_Pa": span, "n_cycles": n}


def _jsonable(value):
    """NaN/inf become None (JSON has no NaN); numpy scalars become Python numbers."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def write_summary(path: str | Path, summary: dict) -> Path:
    """``summary`` as indented JSON at ``path``, atomically (non-finite numbers as ``null``)."""
    return atomic_write_text(path, json.dumps(_jsonable(summary), indent=1, allow_nan=False) + "\n")


class FrameWriter:
    """ParaView frames of a run: ``fields/fields_NNNN.vtu`` and the collection ``fields.pvd``.

    Parameters
    ----------
    out_dir : Path
        The run's directory.
    frames : list of (float, str), optional
        Frames already written (time in s, file name relative to ``out_dir``), e.g. from a
        checkpoint; a new frame takes the next number, so a resumed run overwrites the frames
        written after its checkpoint with the same names.
    """

    def __init__(self, out_dir: str | Path, frames: list | None = None):
        self.out_dir = Path(out_dir)
        self.frames: list[tuple[float, str]] = list(frames or [])

    def add(self, frame) -> str:
        """Write ``frame`` (a :class:`~seatfem.viz.frame.FieldFrame`) atomically; returns its
        file name relative to ``out_dir``."""
        from seatfem.viz.frame import write_vtu

        directory = self.out_dir / "fields"
        directory.mkdir(exist_ok=True)
        name = f"fields_{len(self.frames):04d}.vtu"
        temporary = directory / f".tmp_{name}"          # write_vtu needs the .vtu suffix
        write_vtu(frame, temporary)
        os.replace(temporary, directory / name)
        self.frames.append((float(frame.time), f"fields/{name}"))
        return self.frames[-1][1]

    def write_collection(self) -> Path:
        """``fields.pvd`` listing every frame with its time, atomically."""
        if not self.frames:
            raise InputError("frames = [] is not allowed: a collection needs at least one frame")
        rows = [f'    <DataSet timestep="{t:.9g}" part="0" file={quoteattr(name)}/>'
                for t, name in self.frames]
        text = ['<?xml version="1.0"?>',
                '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">',
                "  <Collection>", *rows, "  </Collection>", "</VTKFile>", ""]
        return atomic_write_text(self.out_dir / "fields.pvd", "\n".join(text))
