"""Principal stretches and directions of a deformation gradient, fast for plane strain.

Every isotropic material here is written in principal form: the principal stretches
``λ_a`` and logarithmic strains ``e_a = ln λ_a`` go in, principal Kirchhoff stresses ``τ_a``
come out. This module finds the stretches and the directions.

Two routes:

* :class:`PlaneStrainKinematics` — the elements always pass plane-strain F
  (``F[..., 2, :2] = F[..., :2, 2] = 0``, ``F_zz = 1``). The in-plane 2×2 block
  ``[[a, b], [c, d]]`` has a closed-form singular value decomposition without any
  trigonometric call. Write ``E = (a + d)/2, H = (c − b)/2, K = (a − d)/2, G = (c + b)/2`` and
  ``Q = √(E² + H²)``, ``R = √(K² + G²)``. Then

  ``F₂ = Q R(ω₂) + R M(ω₁)``, with the rotation ``R(ω₂) = [[c₂, −s₂], [s₂, c₂]]``,
  ``c₂ = E/Q, s₂ = H/Q``, and the reflection ``M(ω₁) = [[c₁, s₁], [s₁, −c₁]]``,
  ``c₁ = K/R, s₁ = G/R``,

  so ``λ₁ = Q + R``, ``λ₂ = J/λ₁`` (``J = ad − bc``), ``λ₃ = 1``. ``R(ω₂)`` is the rotation of the
  polar decomposition; the reflection angle is undefined only when ``λ₁ = λ₂`` (``R = 0``),
  and every formula that uses it multiplies it by a difference that vanishes there.
* :class:`GeneralKinematics` — any F: eigen-decomposition of ``b = F Fᵀ`` (``numpy.linalg.eigh``);
  left directions ``n_a`` are its eigenvectors, right directions ``N_a = Fᵀ n_a / λ_a``.
"""

from __future__ import annotations

from functools import cached_property

import numpy as np

from seatfem.errors import NumericalFailure

#: Index pairs (a, b), a ≠ b, for which the divided differences θ_ab are returned.
PAIRS = ((0, 1), (1, 2), (0, 2))


def is_plane_strain(F: np.ndarray) -> bool:
    """True when every F of the batch has the plane-strain form (exact zeros and F_zz = 1).

    The test reads the bits: an out-of-plane entry is a zero when no bit of it is set, and
    ``F_zz`` is one when its bits are those of 1.0. Counting the nonzero values of an unsigned
    integer view is one fast C loop (on 15,000 float64 values it took 2.8 µs, against 8.6 µs for
    the floats themselves). A ``-0.0`` counts as nonzero, which sends F to the general route
    (the same stress, by the eigen-decomposition).

    Parameters
    ----------
    F : (..., 3, 3) array

    >>> F = np.eye(3); F[0, 1] = 0.2
    >>> is_plane_strain(F), is_plane_strain(np.diag([1.0, 1.0, 1.1]))
    (True, False)
    """
    flat = F.reshape(F.shape[:-2] + (9,))      # F_xz = [2], (F_yz, F_zx, F_zy) = [5:8], F_zz = [8]
    bit_form = _BIT_FORMS.get(F.dtype)
    if bit_form is None:                       # not float64 or float32: compare the values
        return not (np.count_nonzero(flat[..., 5:8]) or np.count_nonzero(flat[..., 2])) and \
            np.count_nonzero(flat[..., 8] == 1.0) == flat[..., 8].size
    unsigned, one = bit_form
    bits = flat.view(unsigned).T               # (9, ...): contiguous rows when F is stored
    return not (np.count_nonzero(bits[5:8]) or np.count_nonzero(bits[2])   # component-major
                or np.count_nonzero(bits[8] != one))


#: each floating-point type's unsigned integer of its width, and the bits of 1.0 in that type
_BIT_FORMS = {np.dtype(t): (u, np.array(1.0, dtype=t).view(u)[()])
              for t, u in ((np.float64, np.uint64), (np.float32, np.uint32))}


def check_jacobian(J: np.ndarray) -> None:
    """Raise :class:`NumericalFailure` naming the first point with ``det F ≤ 0`` (or NaN).

    Parameters
    ----------
    J : (...) array of det F
    """
    if J.size and not J.min() > 0.0:                   # (a NaN makes the minimum NaN)
        index = tuple(int(i) for i in np.argwhere(~(J > 0.0))[0])
        raise inverted_point(float(J[index]), index)


def inverted_point(J: float, index: tuple[int, ...]) -> NumericalFailure:
    """The error for ``det F = J ≤ 0`` at material point ``index`` (its first entry is the element)."""
    error = NumericalFailure(f"det F = {J:.6g} <= 0 at material point {index}",
                             element=index[0] if index else None)
    error.point, error.jacobian = index, J
    return error


def expm1_over(d: np.ndarray, p: float) -> np.ndarray:
    """``(exp(p d) − 1)/d`` accurately for small ``d``, and its limit ``p`` at ``d = 0``.

    It is the building block of the divided differences ``(λ_a^p − λ_b^p)/(ln λ_a − ln λ_b)``.

    >>> float(expm1_over(np.array(0.0), 2.0)), round(float(expm1_over(np.array(1e-12), 2.0)), 9)
    (2.0, 2.0)
    """
    zero = np.equal(d, 0.0)
    safe = np.add(d, zero)                           # 1 where d = 0, so nothing divides by 0
    out = np.expm1(np.multiply(p, safe))
    out /= safe
    return np.where(zero, p, out) if np.count_nonzero(zero) else out


def _contiguous(x: np.ndarray) -> np.ndarray:
    """``x`` itself when its memory is contiguous, else a contiguous copy."""
    return x if x.flags.c_contiguous else x.copy()


class PlaneStrainKinematics:
    """Closed-form principal quantities of plane-strain F (see the module docstring).

    Parameters
    ----------
    F : (..., 3, 3) array of plane-strain deformation gradients

    Attributes
    ----------
    a, b, c, d : (...) in-plane components F_xx, F_xy, F_yx, F_yy
    E, H, K, G, Q, R : (...) the SVD building blocks
    lam : tuple (λ₁ (...), λ₂ (...), 1.0)
    log_lam : tuple (e₁, e₂, 0.0), logarithmic principal strains
    J, log_J : (...) det F and its logarithm
    """

    plane = True

    def __init__(self, F: np.ndarray):
        # contiguous components: every later operation on them (here, in the pull-back and in
        # the stress) then runs over contiguous memory. F stored component-major (as the bodies
        # and the materials' outputs store it, see .blocks) has them already, and they are only
        # read; other layouts are copied, which more than pays for itself
        flat = F.reshape(F.shape[:-2] + (9,))
        a, b, c, d = (_contiguous(flat[..., k]) for k in (0, 1, 3, 4))
        self.a, self.b, self.c, self.d = a, b, c, d
        # every line is one or two whole-array operations: the stress call's hot path. The four
        # building blocks are the rows (E, K, H, G) of one array, so that Q and R come from
        # one squaring, one sum of its halves and one square root
        EKHG = np.empty((4,) + F.shape[:-2], dtype=F.dtype)          # arrays even for one F
        np.add(a, d, out=EKHG[0, ...])
        np.subtract(a, d, out=EKHG[1, ...])
        np.subtract(c, b, out=EKHG[2, ...])
        np.add(c, b, out=EKHG[3, ...])
        EKHG *= 0.5
        self.E, self.K, self.H, self.G = (EKHG[k, ...] for k in range(4))   # 0-d for one F
        squares = np.multiply(EKHG, EKHG)
        QR = np.add(squares[:2], squares[2:])                          # (E² + H², K² + G²)
        np.sqrt(QR, out=QR)
        self.Q, self.R = QR[0, ...], QR[1, ...]
        J = np.multiply(a, d)
        J -= b * c
        self.J = J
        check_jacobian(J)
        lam1 = self.Q + self.R
        self.log_J = np.log(J)
        self.lam = (lam1, np.divide(J, lam1), 1.0)

    @cached_property
    def log_lam(self) -> tuple:
        """``(e₁, e₂, 0.0)``, evaluated on first use: a model written in λ_a and ln J alone (the
        polynomial) never pays for the logarithm."""
        e1 = np.log(self.lam[0])
        return (e1, np.subtract(self.log_J, e1), 0.0)

    def directions(self):
        """Return ``(c1, s1, c2, s2)``: cosines and sines of the reflection and rotation angles.

        At equal in-plane stretches (R = 0) the reflection angle is set to 0.
        """
        degenerate = self.R == 0.0
        R = np.where(degenerate, 1.0, self.R)
        c1 = np.where(degenerate, 1.0, self.K / R)
        s1 = self.G / R
        return c1, s1, self.E / self.Q, self.H / self.Q


class GeneralKinematics:
    """Principal quantities of any F by the eigen-decomposition of ``b = F Fᵀ``.

    Parameters
    ----------
    F : (..., 3, 3) array

    Attributes
    ----------
    F : (..., 3, 3)
    n, N : (..., 3, 3) left and right principal directions, column a is direction a
    lam, log_lam : tuples of three (...) arrays
    J, log_J : (...) arrays
    """

    plane = False

    def __init__(self, F: np.ndarray):
        self.F = F
        self.J = np.linalg.det(F)
        check_jacobian(self.J)
        beta, n = np.linalg.eigh(F @ np.swapaxes(F, -1, -2))
        lam = np.sqrt(beta)
        self.n = n
        self.N = np.swapaxes(F, -1, -2) @ n / lam[..., None, :]
        self.lam = (lam[..., 0], lam[..., 1], lam[..., 2])
        log_lam = 0.5 * np.log(beta)
        self.log_lam = (log_lam[..., 0], log_lam[..., 1], log_lam[..., 2])
        self.log_J = np.log(self.J)
