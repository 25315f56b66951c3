"""Flanagan–Belytschko hourglass forces of one-point quadrilaterals, for a whole block.

Per element, with the hourglass shape vector ``γ (4,)`` (see
:class:`seatfem.elements.Quad4R`) and the nodal displacements ``u (4, 2)`` / velocities ``v``:

    q_i = Σ_a γ_a u_ai,  q̇_i = Σ_a γ_a v_ai           hourglass amplitudes (2,)
    f_ai = Q_i γ_a                                      resisting nodal forces
    stiffness form:  Q = κ_s q,  κ_s = c · 2G · A t (b·b),  energy  E = ½ κ_s q·q
    viscous form:    Q = κ_v q̇,  κ_v = c · ρ c_d A t √(b·b),  power  P = κ_v q̇·q̇

``b`` are the centroid gradients, ``A`` the area, ``t`` the thickness, all in the reference
configuration (total Lagrangian), and ``G``, ``c_d`` the small-strain shear modulus and
dilatational wave speed of the material. Because ``γ`` is orthogonal to linear fields, these
forces vanish for every homogeneous deformation, and they do not resist rigid translation; for
large rotations the stiffness form (on total displacements) is an approximation that the
rotation test quantifies.
"""

from __future__ import annotations

from typing import Sequence

import numpy as np


class HourglassControl:
    """Precomputed hourglass data of a block of ``Quad4R`` cells.

    Parameters
    ----------
    gamma : (n_el, 4)
        Hourglass shape vectors.
    kappa : (n_el,)
        Hourglass stiffness κ_s (N/m) or damping κ_v (kg/s) of each element
        (:meth:`for_material`).
    form : {"stiffness", "viscous", None}
    dtype : floating-point type of the force path (that of the body's displacements)
    """

    def __init__(self, gamma: np.ndarray, kappa: np.ndarray, form: str | None, dtype=np.float64):
        self.gamma, self.form = gamma, form
        self._gamma_t = np.ascontiguousarray(gamma.T, dtype=dtype)         # (4, n_el)
        self.kappa = np.asarray(kappa).astype(dtype, copy=False)

    @classmethod
    def for_material(cls, gamma: np.ndarray, b: np.ndarray, volume: np.ndarray, form: str | None,
                     coefficient: float, shear_modulus: float, density: float, wave_speed: float,
                     dtype=np.float64) -> HourglassControl:
        """The control of cells with centroid gradients ``b (n_el, 4, 2)`` (``∂N_a/∂X_j``) and
        volumes ``A t`` ``volume (n_el,)`` (m³), of a material with small-strain ``G`` (Pa),
        ``ρ`` (kg/m³) and ``c_d`` (m/s), and the element's hourglass ``coefficient``."""
        bb = np.einsum("eaj,eaj->e", b, b)
        c = 0.0 if form is None else coefficient
        if form == "stiffness":
            kappa = c * 2.0 * shear_modulus * volume * bb              # (n_el,) N/m
        else:
            kappa = c * density * wave_speed * volume * np.sqrt(bb)      # (n_el,) kg/s
        return cls(gamma, kappa, form, dtype)

    @classmethod
    def joined(cls, controls: Sequence[HourglassControl]) -> HourglassControl:
        """One control over the elements of ``controls`` in order (all of one form)."""
        return cls(np.concatenate([c.gamma for c in controls]),
                   np.concatenate([c.kappa for c in controls]), controls[0].form,
                   controls[0].kappa.dtype)

    @property
    def active(self) -> bool:
        return self.form is not None

    def amplitudes(self, w_t: np.ndarray) -> np.ndarray:
        """``q = γ · w`` for nodal vectors ``w_t (2, 4, n_el)`` (component-major): ``(2, n_el)``."""
        return np.einsum("ae,iae->ie", self._gamma_t, w_t)   # 8x faster than 4 products here

    def force(self, u_t: np.ndarray, v_t: np.ndarray | None, add_to: np.ndarray | None = None,
              parts: Sequence[slice] = (slice(None),)) -> tuple[np.ndarray, tuple, tuple]:
        """Element forces ``(2, 4, n_el)`` and, for each of ``parts`` (slices of the elements;
        default all), the stored energy (J) and the dissipated power (W), from component-major
        ``u_t``, ``v_t (2, 4, n_el)`` (``v_t`` None means at rest).
        With ``add_to (2, 4, n_el)`` the forces are added into it (and it is returned), which
        saves the caller a temporary."""
        stiff = self.form == "stiffness"
        f = np.zeros_like(u_t) if add_to is None else add_to
        zeros = (0.0,) * len(parts)
        if not stiff and v_t is None:
            return f, zeros, zeros
        q = self.amplitudes(u_t if stiff else v_t)
        Q = self.kappa * q                                                 # (2, n_el)
        f += self._gamma_t[None] * Q[:, None]                            # f_ai += Q_i γ_a
        # Σ κ_e q_ie q_ie with three operands: einsum's own loop (with two, "ie,ie->" becomes a
        # BLAS dot, which OpenBLAS threads from 10k values on)
        work = tuple(float(np.einsum("e,ie,ie->", self.kappa[s], q[:, s], q[:, s])) for s in parts)
        return (f, tuple(0.5 * w for w in work), zeros) if stiff else (f, zeros, work)

    def matrix(self) -> np.ndarray:
        """``κ γ_a γ_b δ_ik`` as element matrices ``(n_el, 8, 8)`` (rows ``2a + i``): the
        stiffness for the stiffness form, the damping for the viscous form."""
        gg = self.kappa[:, None, None] * self.gamma[:, :, None] * self.gamma[:, None, :]
        out = np.zeros((gg.shape[0], 4, 2, 4, 2))
        out[:, :, 0, :, 0] = gg
        out[:, :, 1, :, 1] = gg
        return out.reshape(-1, 8, 8)
