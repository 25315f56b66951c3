"""seatfem — a teaching finite element framework.

A 2D plane-strain buttock–thigh model (muscle, rigid ischial tuberosity and femur) on a seat
cushion, settled under gravity and shaken by vertical base vibration. Every piece — materials,
elements, contact, integrators — is a small class that can be read next to its theory.

Units are SI throughout (m, kg, s, N, Pa, J); x runs buttock → knee, y is up, gravity is −y.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("seatfem")
except PackageNotFoundError:  # running from a source tree that was not installed
    __version__ = "0.1.0"

__all__ = ["__version__"]
