"""Materials: isotropic hyperelastic models in principal stretches, Prony viscoelasticity,
the study's presets, a Drucker stability check, a homogeneous material-point driver and fitting.

Every model is 3D and vectorised over leading dimensions; plane-strain F takes a closed-form
fast path. See :class:`seatfem.materials.base.Material` for the interface.
"""

from seatfem.materials.base import Material
from seatfem.materials.hencky import LinearElastic
from seatfem.materials.hyperelastic import Hyperelastic
from seatfem.materials.hyperfoam import Hyperfoam
from seatfem.materials.neohookean import NeoHookean
from seatfem.materials.polynomial import Polynomial
from seatfem.materials.presets import (elastic, elastic15000, elastic20000, muscle, muscle_polynomial,
                                       saf6060, saf6060_foam)
from seatfem.materials.svk import SaintVenantKirchhoff
from seatfem.materials.viscoelastic import Viscoelastic, ViscoelasticState

__all__ = ["Material", "Hyperelastic", "Hyperfoam", "Polynomial", "NeoHookean", "LinearElastic",
           "SaintVenantKirchhoff", "Viscoelastic", "ViscoelasticState", "saf6060", "saf6060_foam",
           "elastic", "elastic15000", "elastic20000", "muscle", "muscle_polynomial"]
