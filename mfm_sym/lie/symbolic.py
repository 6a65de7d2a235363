"""Symbolic Lie-group layer (sympy): rotations, frame connection matrices E, Ω = E⁻¹Ė.

Conventions (thesis section 3):

* ``tilde(w)`` is the skew matrix ω̃ with ω̃ a = ω × a (Eq. 14, with the sign of the
  (3,1) entry corrected: the thesis prints ω2 there, the skew matrix has −ω2);
* ``E = [[R, x], [0ᵀ, 1]]`` maps frame coordinates to inertial ones (Eq. 6);
* in 2D a rotation is one angle θ, ω is a scalar and ω̃ = [[0, −ω], [ω, 0]].

Examples
--------
>>> import sympy as sp
>>> a, b, c = sp.symbols("a b c")
>>> tilde(sp.Matrix([a, b, c]))
Matrix([
[ 0, -c,  b],
[ c,  0, -a],
[-b,  a,  0]])
>>> untilde(tilde(sp.Matrix([a, b, c]))).T
Matrix([[a, b, c]])
"""

from __future__ import annotations

from typing import Sequence

import sympy as sp

__all__ = [
    "tilde",
    "untilde",
    "rot1",
    "rot2",
    "rot3",
    "rot_axis",
    "rot2d",
    "frame_connection",
    "frame_connection_inverse",
    "split_frame_connection",
    "compose",
    "Omega_from_E",
    "split_Omega",
    "exp_so3",
    "unit_axis",
]


def _column(v: Sequence | sp.MatrixBase) -> sp.Matrix:
    m = sp.Matrix(v)
    if m.shape[1] != 1:
        m = m.reshape(len(m), 1)
    return m


def tilde(w) -> sp.Matrix:
    """Skew matrix ω̃ of a 3-vector (ω̃ a = ω × a) or of a 2D scalar rate (Eq. 14).

    In 2D (a scalar or a 1-vector) ω̃ = [[0, −ω], [ω, 0]].
    """
    if not isinstance(w, (sp.MatrixBase, list, tuple)):
        s = sp.sympify(w)
        return sp.Matrix([[0, -s], [s, 0]])
    v = _column(w)
    if len(v) == 1:
        return tilde(v[0])
    if len(v) != 3:
        raise ValueError(f"tilde needs a 3-vector or a 2D scalar, got {len(v)} components")
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def untilde(W: sp.MatrixBase) -> sp.Matrix:
    """Inverse of :func:`tilde` ("vee"): the vector (3D) or 1-vector (2D) of a skew matrix."""
    W = sp.Matrix(W)
    if W.shape == (2, 2):
        return sp.Matrix([W[1, 0]])
    if W.shape != (3, 3):
        raise ValueError(f"untilde needs a 2x2 or 3x3 skew matrix, got shape {W.shape}")
    return sp.Matrix([W[2, 1], W[0, 2], W[1, 0]])


def rot1(theta) -> sp.Matrix:
    """Elementary rotation about e1."""
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot2(theta) -> sp.Matrix:
    """Elementary rotation about e2 (Eq. 26)."""
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot3(theta) -> sp.Matrix:
    """Elementary rotation about e3 (Eq. 19)."""
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rot2d(theta) -> sp.Matrix:
    """SO(2) rotation by θ."""
    c, s = sp.cos(theta), sp.sin(theta)
    return sp.Matrix([[c, -s], [s, c]])


def unit_axis(axis, where: str = "axis") -> sp.Matrix:
    """Return ``axis`` as a sympy column after checking it is a unit vector.

    Raises ``ValueError`` naming ``where`` when the axis is not of unit length (numerically,
    to 1e-12) or cannot be decided.
    """
    n = _column(axis)
    if len(n) not in (2, 3):
        raise ValueError(f"{where}: an axis needs 2 or 3 components, got {len(n)}")
    norm2 = sp.nsimplify(sum(c**2 for c in n)) if all(c.is_number for c in n) else sp.simplify(sum(c**2 for c in n))
    if norm2.is_number:
        if abs(float(norm2) - 1.0) > 1e-12:
            raise ValueError(
                f"{where}: axis {list(n)} is not a unit vector (its length is {float(norm2) ** 0.5:.6g})"
            )
    elif sp.simplify(norm2 - 1) != 0:
        raise ValueError(f"{where}: cannot show that axis {list(n)} has unit length")
    return n


def rot_axis(axis, theta) -> sp.Matrix:
    """Rotation by θ about a unit axis n (Rodrigues): I + sin θ ñ + (1 − cos θ) ñ²."""
    n = unit_axis(axis)
    if len(n) != 3:
        raise ValueError("rot_axis needs a 3D axis")
    if list(n) == [1, 0, 0]:
        return rot1(theta)
    if list(n) == [0, 1, 0]:
        return rot2(theta)
    if list(n) == [0, 0, 1]:
        return rot3(theta)
    N = tilde(n)
    return sp.eye(3) + sp.sin(theta) * N + (1 - sp.cos(theta)) * N * N


def frame_connection(R: sp.MatrixBase, x) -> sp.Matrix:
    """Frame connection matrix E = [[R, x], [0ᵀ, 1]] in SE(2) or SE(3) (Eq. 6)."""
    R = sp.Matrix(R)
    x = _column(x)
    n = R.shape[0]
    if R.shape != (n, n) or len(x) != n:
        raise ValueError(f"frame_connection: R is {R.shape} but x has {len(x)} components")
    E = sp.zeros(n + 1, n + 1)
    E[:n, :n] = R
    E[:n, n] = x
    E[n, n] = 1
    return E


def split_frame_connection(E: sp.MatrixBase) -> tuple[sp.Matrix, sp.Matrix]:
    """Return (R, x) of E = [[R, x], [0ᵀ, 1]]."""
    n = E.shape[0] - 1
    return sp.Matrix(E[:n, :n]), sp.Matrix(E[:n, n])


def frame_connection_inverse(E: sp.MatrixBase) -> sp.Matrix:
    """Closed-form inverse E⁻¹ = [[Rᵀ, −Rᵀx], [0ᵀ, 1]] (appendix F)."""
    R, x = split_frame_connection(E)
    return frame_connection(R.T, -R.T * x)


def compose(*Es: sp.MatrixBase) -> sp.Matrix:
    """E^(α+1) = E^(α) E^(α+1/α) (Eq. 8), for any number of factors."""
    out = sp.eye(Es[0].shape[0])
    for E in Es:
        out = out * E
    return out


def Omega_from_E(E: sp.MatrixBase, t: sp.Symbol) -> sp.Matrix:
    """Ω = E⁻¹ Ė (Eq. 11), by differentiation in ``t`` and the closed-form inverse."""
    return sp.simplify(frame_connection_inverse(E) * sp.Matrix(E).diff(t))


def split_Omega(Omega: sp.MatrixBase) -> tuple[sp.Matrix, sp.Matrix]:
    """Split Ω = [[ω̃, Rᵀẋ], [0ᵀ, 0]] into (ω, Rᵀẋ) (Eq. 12–13)."""
    n = Omega.shape[0] - 1
    return untilde(Omega[:n, :n]), sp.Matrix(Omega[:n, n])


def exp_so3(w, dt=1) -> sp.Matrix:
    """exp(Δt ω̃) by the Rodrigues / Cayley–Hamilton formula (Eq. 69), symbolically.

    For ω = 0 this is the identity.
    """
    v = _column(w)
    norm = sp.sqrt(sum(c**2 for c in v))
    if norm == 0:
        return sp.eye(3)
    N = tilde(v / norm)
    return sp.eye(3) + sp.sin(dt * norm) * N + (1 - sp.cos(dt * norm)) * N * N
