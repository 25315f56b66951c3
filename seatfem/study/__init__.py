"""The paper's study: the seat model, its cushions, the settle, the sensors, one run and the sweep.

The settle lives in :mod:`seatfem.study.settle` (``from seatfem.study.settle import settle``;
the package does not re-export the function, so that the module keeps its name).
"""

from seatfem.study.cushions import Cushion
from seatfem.study.seat_model import SeatModel, build_seat_model
from seatfem.study.sensors import SeatSensors, SensorReading
from seatfem.study.run import RunResult, run_case
from seatfem.study.settle import SettledState
from seatfem.study.cases import Case, study_cases
from seatfem.study.sweep import StudyResult, run_study

__all__ = ["Cushion", "SeatModel", "build_seat_model", "SeatSensors", "SensorReading",
           "SettledState", "RunResult", "run_case", "Case", "StudyResult", "run_study",
           "study_cases"]
