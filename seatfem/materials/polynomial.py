"""Polynomial hyperelasticity of order N ≤ 2 in the isochoric invariants (Rivlin series).

``W = Σ_{i+j ≤ 2} C_ij (Ī₁ − 3)^i (Ī₂ − 3)^j + Σ_i (J − 1)^(2i) / D_i``

with ``b̄ = J^(−2/3) b``, ``Ī₁ = tr b̄``, ``Ī₂ = ½(Ī₁² − tr b̄²)``. A zero ``D_i`` drops its term.
Principal Kirchhoff stress, with ``W₁ = ∂W/∂Ī₁``, ``W₂ = ∂W/∂Ī₂``, ``β̄_a = J^(−2/3) λ_a²``:

``τ_a = 2(W₁ + Ī₁W₂) β̄_a − 2W₂ β̄_a² − ⅔(W₁Ī₁ + 2W₂Ī₂) + J U'(J)``

and the divided difference, finite at equal stretches by construction,
``θ_ab = J^(−2/3) [2(W₁ + Ī₁W₂) − 2W₂(β̄_a + β̄_b)]``.
Small strain: ``μ0 = 2(C10 + C01)``, ``K0 = 2/D1``.
"""

from __future__ import annotations

import numpy as np

from seatfem.errors import check_range
from seatfem.materials.hyperelastic import Hyperelastic
from seatfem.materials.kinematics import PAIRS
from seatfem.materials.principal import PrincipalResponse


class Polynomial(Hyperelastic):
    """Polynomial material; constants in Pa (C_ij) and 1/Pa (D_i), density in kg/m³.

    >>> m = Polynomial(C10=85.56e3, C01=-58.41e3, D1=3.65273e-6, density=1000.0)
    >>> round(m.shear_modulus), round(m.bulk_modulus)
    (54300, 547536)
    """

    reads_log_stretches = False          # invariants of β̄_a = J^(−2/3) λ_a² and J only

    def __init__(self, C10=0.0, C01=0.0, C20=0.0, C11=0.0, C02=0.0, D1=0.0, D2=0.0, *, density: float):
        super().__init__(density)
        self.C10, self.C01, self.C20, self.C11, self.C02 = (float(c) for c in (C10, C01, C20, C11, C02))
        self.D1 = check_range("D1", D1, 0.0)
        self.D2 = check_range("D2", D2, 0.0)
        # coefficients of U(J) = Σ κ_i (J − 1)^(2i), κ_i = 1/D_i (0 when D_i = 0)
        self._kappa = [1.0 / D if D > 0.0 else 0.0 for D in (self.D1, self.D2)]
        check_range("C10 + C01 (half the shear modulus)", self.C10 + self.C01, 0.0, low_open=True)

    @property
    def shear_modulus(self) -> float:
        return 2.0 * (self.C10 + self.C01)

    @property
    def bulk_modulus(self) -> float:
        return 2.0 * self._kappa[0]

    def _volumetric(self, J, tangent: bool = True):
        """``(U, J U', J (U' + J U''))`` of the volumetric energy U(J); without ``tangent``
        only ``J U'`` (the others None)."""
        k1, k2 = self._kappa
        x = J - 1.0
        x2 = x * x
        dU = 2.0 * k1 * x
        if k2:
            dU = dU + 4.0 * k2 * x2 * x
        if not tangent:
            return None, J * dU, None
        U, d2U = k1 * x2, 2.0 * k1
        if k2:
            U, d2U = U + k2 * x2 * x2, d2U + 12.0 * k2 * x2
        return U, J * dU, J * (dU + J * d2U)

    def _invariants(self, lam, log_J):
        scale = np.exp((-2.0 / 3.0) * log_J)
        # β̄_a = J^(−2/3) λ_a²; λ₃ = 1 of plane strain is the float 1.0, so β̄₃ is the scale
        bb = tuple(scale if isinstance(x, float) and x == 1.0 else scale * x * x for x in lam)
        I1 = bb[0] + bb[1] + bb[2]
        I2 = bb[0] * bb[1] + bb[1] * bb[2] + bb[0] * bb[2]
        return scale, bb, I1, I2

    def principal_response(self, lam, log_lam, J, log_J, *, pairs=PAIRS, tangent=False):
        scale, bb, I1, I2 = self._invariants(lam, log_J)
        x, y = I1 - 3.0, I2 - 3.0
        W1 = self.C10 + 2.0 * self.C20 * x + self.C11 * y
        W2 = self.C01 + self.C11 * x + 2.0 * self.C02 * y
        c = 2.0 * (W1 + I1 * W2)
        _, pJ, dpJ = self._volumetric(J, tangent=bool(tangent))
        W2_twice = 2.0 * W2
        mean = (2.0 / 3.0) * (W1 * I1 + W2_twice * I2) - pJ
        tau = tuple(c * b - W2_twice * b * b - mean for b in bb)
        theta = tuple(scale * (c - W2_twice * (bb[a] + bb[b])) for a, b in pairs)
        dtau = None
        if tangent:
            dI1 = [2.0 * (b - I1 / 3.0) for b in bb]                        # ∂Ī₁/∂e_b
            dI2 = [2.0 * (b * (I1 - b) - 2.0 * I2 / 3.0) for b in bb]       # ∂Ī₂/∂e_b
            dW1 = [2.0 * self.C20 * p + self.C11 * q for p, q in zip(dI1, dI2)]
            dW2 = [self.C11 * p + 2.0 * self.C02 * q for p, q in zip(dI1, dI2)]
            rows = []
            for a in range(3):
                row = []
                for b in range(3):
                    if tangent == "diagonal" and a != b:
                        row.append(None)
                        continue
                    dbb = 2.0 * bb[a] * ((1.0 if a == b else 0.0) - 1.0 / 3.0)   # ∂β̄_a/∂e_b
                    dc = 2.0 * (dW1[b] + dI1[b] * W2 + I1 * dW2[b])
                    dmean = (2.0 / 3.0) * (dW1[b] * I1 + W1 * dI1[b] + 2.0 * dW2[b] * I2 + 2.0 * W2 * dI2[b])
                    row.append(dc * bb[a] + c * dbb - 2.0 * dW2[b] * bb[a] * bb[a]
                               - 4.0 * W2 * bb[a] * dbb - dmean + dpJ)
                rows.append(tuple(row))
            dtau = tuple(rows)
        return PrincipalResponse(tau, theta, dtau)

    def principal_energy(self, lam, log_lam, J, log_J):
        _, _, I1, I2 = self._invariants(lam, log_J)
        x, y = I1 - 3.0, I2 - 3.0
        U, _, _ = self._volumetric(J)
        return (self.C10 * x + self.C01 * y + self.C20 * x * x + self.C11 * x * y + self.C02 * y * y + U)
