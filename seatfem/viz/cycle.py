"""A vibration cycle of the seat scene recorded as frames and a sensor history (for animations).

:func:`record_cycle` starts from a settled state and runs the explicit central-difference
scheme for ``cycles`` periods of the base drive ``u_y = A sin 2πf(t − t_settle)``, taking a
:class:`~seatfem.viz.frame.FieldFrame` and a sensor reading at ``frames_per_cycle`` evenly spaced
times per period (the start included).
"""

from __future__ import annotations

from seatfem.errors import InputError, check_range
from seatfem.viz.charts import PressureHistory
from seatfem.viz.frame import seat_frame


def record_cycle(seat, settled, *, cycles: float = 1.0, frames_per_cycle: int = 20,
                 quiet: bool = True):
    """Run ``cycles`` periods of the vibration from ``settled`` and record it.

    Parameters
    ----------
    seat : SeatModel
        Built with ``frequency_hz`` (the drive); the settle may have used the same model.
    settled : SettledState or SolutionState
        Where the vibration starts (its ``solution`` for a SettledState).
    cycles : float
        Number of periods 1/f to run, > 0.
    frames_per_cycle : int
        Output times per period, >= 2.

    Returns
    -------
    frames : list of FieldFrame
    history : PressureHistory
        Sensors A, B, C at the frames' times.
    """
    from seatfem.analysis import Analysis, Step
    from seatfem.integrators.central_difference import CentralDifference
    from seatfem.study.sensors import SeatSensors

    if seat.frequency_hz is None:
        raise InputError("seat.frequency_hz = None is not allowed: build the seat model with a "
                         "drive frequency (build_seat_model(frequency_hz=...))")
    check_range("cycles", cycles, 0.0, low_open=True)
    check_range("frames_per_cycle", frames_per_cycle, 2, 10000)
    period = 1.0 / seat.frequency_hz
    sensors = SeatSensors(seat)
    frames, readings = [], []
    name = seat.cushion.label

    def take(step, state):
        frames.append(seat_frame(seat, state, title=f"{name}, {seat.frequency_hz:g} Hz, "
                                                    f"t = {state.time:.4f} s"))
        readings.append(sensors.read(state.q, state.system_state, state.qddot, state.time))

    start = getattr(settled, "solution", settled)
    Analysis(seat.model, [Step("vibration", cycles * period, CentralDifference(),
                               output_interval=period / frames_per_cycle)],
             on_output=take, quiet=quiet).run(start=start)
    return frames, PressureHistory.from_readings([f.time for f in frames], readings)


def cycle_animation(out_dir, quick: bool = False, cushion: str = "saf6060",
                    frequency_hz: float = 20.0, field: str = "von_mises_Pa"):
    """Settle the scene on ``cushion``, record one period at ``frequency_hz`` (20 frames; 12
    when ``quick``, on the coarse mesh) and write ``vibration_<cushion>_<f>hz.gif`` to
    ``out_dir``: the field beside the sensor pressures with the moving time cursor. Returns
    the path."""
    import warnings
    from pathlib import Path

    from seatfem.study import build_seat_model
    from seatfem.study.settle import settle
    from seatfem.viz.animation import write_animation

    seat = build_seat_model(cushion=cushion, frequency_hz=frequency_hz,
                            mesh_size=0.03 if quick else None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        settled = settle(seat)
    frames, history = record_cycle(seat, settled, frames_per_cycle=12 if quick else 20)
    path = Path(out_dir) / f"vibration_{seat.cushion.value}_{frequency_hz:g}hz.gif"
    # the last frame repeats the first period's start: left out of the looping GIF
    return write_animation(frames[:-1], history, path, field, fps=8.0, show_edges=False)
