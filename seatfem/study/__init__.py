"""The paper's study: the seat model, its cushions, the settle and the sensors."""

from seatfem.study.cushions import Cushion
from seatfem.study.seat_model import SeatModel, build_seat_model
from seatfem.study.sensors import SeatSensors, SensorReading
from seatfem.study.settle import SettledState, settle

__all__ = ["Cushion", "SeatModel", "build_seat_model", "SeatSensors", "SensorReading",
           "SettledState", "settle"]
