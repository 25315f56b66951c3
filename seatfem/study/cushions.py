"""The three cushions of the study, as an enumeration (the command line's ``--cushion``)."""

from __future__ import annotations

from enum import Enum

from seatfem.errors import InputError
from seatfem.materials import elastic15000, elastic20000, saf6060


class Cushion(Enum):
    """A cushion of the study; ``Cushion("saf6060").material()`` builds its material."""

    SAF6060 = "saf6060"
    ELASTIC15000 = "elastic15000"
    ELASTIC20000 = "elastic20000"

    @property
    def label(self) -> str:
        """Name used in figures and tables."""
        return {"saf6060": "SAF 6060", "elastic15000": "Elastic 15000",
                "elastic20000": "Elastic 20000"}[self.value]

    def material(self, prony: bool = True, moduli: str = "long-term"):
        """The cushion's material (with the cushions' Prony series unless ``prony=False``)."""
        maker = {Cushion.SAF6060: saf6060, Cushion.ELASTIC15000: elastic15000,
                 Cushion.ELASTIC20000: elastic20000}[self]
        return maker(prony=prony, moduli=moduli)

    @classmethod
    def parse(cls, name: str) -> "Cushion":
        """The cushion called ``name`` (case-insensitive); InputError naming the choices."""
        try:
            return cls(str(name).lower())
        except ValueError:
            choices = ", ".join(c.value for c in cls)
            raise InputError(f"cushion = {name!r} is not allowed: must be one of {choices}") from None
