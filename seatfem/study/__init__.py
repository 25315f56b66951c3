"""The paper's study: the seat model, its cushions, sensors and runs."""

from seatfem.study.cushions import Cushion
from seatfem.study.seat_model import SeatModel, build_seat_model

__all__ = ["Cushion", "SeatModel", "build_seat_model"]
