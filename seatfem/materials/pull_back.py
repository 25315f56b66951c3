"""Pull-back of a principal response to the reference configuration, and push-forward.

The Prony series of :mod:`~seatfem.materials.viscoelastic` runs on the second Piola–Kirchhoff
stress ``S = F⁻¹ P`` (immune to rigid rotations) and returns ``P = F S``. Symmetric tensors are
kept as six components in the order ``(xx, yy, zz, xy, yz, xz)``, shape ``(..., 6)``: the
in-plane shear before the out-of-plane ones, so that the components plane strain can make
nonzero are the first :data:`PLANE_COMPONENTS` (one contiguous block in the component-major
layout of :mod:`.blocks`, which the Prony update then runs on alone). Plane strain has closed
forms (see :mod:`~seatfem.materials.principal` for ``D_P`` and the rotation block); general F
goes through ``numpy.linalg.inv``. The plane-strain kernels are the stress call's hot path:
they work in place and write straight into the columns of their outputs.
"""

from __future__ import annotations

import numpy as np

from seatfem.materials.blocks import component_major_empty
from seatfem.materials.principal import PrincipalResponse

#: order of the six components of the symmetric tensors kept in the state
VOIGT = ((0, 0), (1, 1), (2, 2), (0, 1), (1, 2), (0, 2))
#: how many of them plane strain can make nonzero (xx, yy, zz, xy; yz = xz = 0)
PLANE_COMPONENTS = 4
#: the entries of a plane-strain P that are 0
_OUT_OF_PLANE = ((0, 2), (1, 2), (2, 0), (2, 1))


def to_voigt(S: np.ndarray) -> np.ndarray:
    """Symmetric (..., 3, 3) → (..., 6) in the order xx, yy, zz, xy, yz, xz."""
    return np.stack([S[..., i, j] for i, j in VOIGT], axis=-1)


def from_voigt(v: np.ndarray) -> np.ndarray:
    """(..., 6) → symmetric (..., 3, 3)."""
    S = np.empty(v.shape[:-1] + (3, 3), dtype=v.dtype)
    for k, (i, j) in enumerate(VOIGT):
        S[..., i, j] = S[..., j, i] = v[..., k]
    return S


def plane_voigt(points, out, dtype) -> np.ndarray:
    """A component-major ``points + (6,)`` array for a plane-strain result (``out``, or a fresh
    one) with its out-of-plane shears (yz, xz) zeroed; the first :data:`PLANE_COMPONENTS` are
    for the caller to write."""
    if out is None:
        out = component_major_empty(points, (6,), dtype)
    out[..., PLANE_COMPONENTS:] = 0.0
    return out


def plane_pull_back(kin, r: PrincipalResponse, split: bool, out=(None, None)):
    """Closed-form ``S₀ = F⁻¹ P₀`` (and ``S₀^vol``) for plane strain, in Voigt order, (n, 6).

    With ``P₀ = D_P F + α [[E, −H], [H, E]]`` (see :mod:`~seatfem.materials.principal`):
    ``S₀ = D_P I + (α/J) adj(F) [[E, −H], [H, E]]``.
    """
    a, b, c, d, E, H, J = kin.a, kin.b, kin.c, kin.d, kin.E, kin.H, kin.J
    lam1, lam2, _ = kin.lam
    tau1, tau2, tau3 = r.tau
    # in-place chains: each line is one whole-array operation (the stress call's hot path)
    DP = np.add(lam1, lam2)                                 # D_P = (θ (λ₁ + λ₂) λ₂ − τ₂)/J
    DP *= r.theta[0]
    DP *= lam2
    DP -= tau2
    DP /= J
    w = np.divide(tau1, lam1)                               # w = (½(τ₁/λ₁ + τ₂/λ₂)/Q − D_P)/J
    w += tau2 / lam2
    w *= 0.5
    w /= kin.Q
    w -= DP
    w /= J
    cross = np.multiply(a, b)
    cross += c * d
    S0 = plane_voigt(np.shape(J), out[0], J.dtype)
    _combine(DP, w, d, E, b, H, np.subtract, S0[..., 0])    # D_P + w (d E − b H)
    _combine(DP, w, a, E, c, H, np.add, S0[..., 1])         # D_P + w (a E + c H)
    S0[..., 2] = tau3
    np.multiply(cross, w, out=S0[..., 3])
    S0[..., 3] *= -0.5
    if not split:
        return S0, None
    mean = (tau1 + tau2 + tau3) * (1.0 / 3.0)
    m = mean / (J * J)
    S_vol = plane_voigt(np.shape(J), out[1], J.dtype)
    S_vol[..., 0] = m * (d * d + b * b)
    S_vol[..., 1] = m * (a * a + c * c)
    S_vol[..., 2] = mean
    S_vol[..., 3] = -m * cross
    return S0, S_vol


def _combine(base, weight, x1, y1, x2, y2, op, out):
    """``out = base + weight · op(x1 y1, x2 y2)`` written into ``out`` (a strided column)."""
    t = np.multiply(x1, y1, out=np.empty(np.shape(out), dtype=out.dtype))
    op(t, x2 * y2, out=t)
    t *= weight
    np.add(base, t, out=out)


def general_pull_back(kin, P: np.ndarray, r: PrincipalResponse, split: bool):
    """``S₀ = F⁻¹ P₀`` and ``S₀^vol = τ_m C⁻¹`` for general kinematics, Voigt order (..., 6)."""
    Finv = np.linalg.inv(kin.F)
    S0 = to_voigt(Finv @ P)
    if not split:
        return S0, None
    mean = (r.tau[0] + r.tau[1] + r.tau[2]) / 3.0
    return S0, to_voigt(mean[..., None, None] * (Finv @ np.swapaxes(Finv, -1, -2)))


def push_forward(kin, S: np.ndarray, out=None) -> np.ndarray:
    """``P = F S`` for S in the order of :data:`VOIGT`, (..., 6); closed form for plane strain,
    where only the first :data:`PLANE_COMPONENTS` of S are read (S may have only those).
    Returns (..., 3, 3) (written into ``out`` if given)."""
    if not kin.plane:
        P = kin.F @ from_voigt(S)
        if out is not None:
            out[...] = P
        return P if out is None else out
    a, b, c, d = kin.a, kin.b, kin.c, kin.d
    xx, yy, zz, xy = S[..., 0], S[..., 1], S[..., 2], S[..., 3]
    P = component_major_empty(np.shape(kin.J), (3, 3), kin.J.dtype) if out is None else out
    for i, j in _OUT_OF_PLANE:                             # the entries plane strain leaves 0
        P[..., i, j] = 0.0
    for (i, j), (f1, s1, f2, s2) in zip(((0, 0), (0, 1), (1, 0), (1, 1)),
                                         ((a, xx, b, xy), (a, xy, b, yy), (c, xx, d, xy), (c, xy, d, yy))):
        column = P[..., i, j]                              # P_ij = F_i1 S_1j + F_i2 S_2j
        np.multiply(f1, s1, out=column)
        column += f2 * s2
    P[..., 2, 2] = zz
    return P
