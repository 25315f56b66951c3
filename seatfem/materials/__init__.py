"""Materials: isotropic hyperelastic models in principal stretches, Prony viscoelasticity,
the study's presets, a Drucker stability check, a homogeneous material-point driver and fitting.

Every model is 3D and vectorised over leading dimensions; plane-strain F takes a closed-form
fast path. See :class:`seatfem.materials.base.Material` for the interface. An element calls:

>>> import numpy as np
>>> from seatfem.materials import saf6060
>>> foam = saf6060()                                        # hyperfoam + Prony, long-term moduli
>>> F = np.tile(np.diag([1.0, 0.5, 1.0]), (2, 4, 1, 1))    # (n_el, n_qp, 3, 3): 50 % compression
>>> state = foam.initial_state(F.shape[:2])
>>> P, state = foam.first_piola_kirchhoff(F, state, dt=1e-4)
>>> P.shape, round(float(P[0, 0, 1, 1]), 1)                 # Pa, nominal stress in y
((2, 4, 3, 3), -3955.3)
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
