"""Numeric Lie-group layer (numpy): the same vocabulary as :mod:`mfm_sym.lie.symbolic`.

Shapes: a 3-vector is an array of shape (3,), a rotation an array of shape (3, 3).

Examples
--------
>>> import numpy as np
>>> R = exp_so3(np.array([0.0, 0.0, np.pi / 2]))
>>> np.round(R @ np.array([1.0, 0.0, 0.0]), 12)
array([0., 1., 0.])
>>> np.allclose(log_so3(R), [0, 0, np.pi / 2])
True
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "tilde",
    "untilde",
    "rot1",
    "rot2",
    "rot3",
    "rot2d",
    "rot_axis",
    "frame_connection",
    "frame_connection_inverse",
    "exp_so3",
    "log_so3",
    "dexp_inv_so3",
]

_SMALL = 1e-4  # below this angle the series of sin θ/θ etc. are used


def tilde(w) -> np.ndarray:
    """ω̃ with ω̃ a = ω × a (3D), or [[0, −ω], [ω, 0]] for a scalar 2D rate (Eq. 14)."""
    w = np.asarray(w, dtype=float)
    if w.ndim == 0 or w.size == 1:
        s = float(w.reshape(-1)[0])
        return np.array([[0.0, -s], [s, 0.0]])
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def untilde(W) -> np.ndarray:
    """Inverse of :func:`tilde`: the skew part's vector (3D) or 1-vector (2D)."""
    W = np.asarray(W, dtype=float)
    if W.shape == (2, 2):
        return np.array([0.5 * (W[1, 0] - W[0, 1])])
    return 0.5 * np.array([W[2, 1] - W[1, 2], W[0, 2] - W[2, 0], W[1, 0] - W[0, 1]])


def rot1(theta: float) -> np.ndarray:
    """Elementary rotation about e1."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot2(theta: float) -> np.ndarray:
    """Elementary rotation about e2 (Eq. 26)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot3(theta: float) -> np.ndarray:
    """Elementary rotation about e3 (Eq. 19)."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rot2d(theta: float) -> np.ndarray:
    """SO(2) rotation by θ."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


def rot_axis(axis, theta: float) -> np.ndarray:
    """Rotation by θ about the unit axis n; raises ``ValueError`` if n is not a unit vector."""
    n = np.asarray(axis, dtype=float)
    if n.shape != (3,) or abs(np.linalg.norm(n) - 1.0) > 1e-12:
        raise ValueError(f"rot_axis: {axis!r} is not a unit 3-vector")
    return exp_so3(n * theta)


def frame_connection(R, x) -> np.ndarray:
    """E = [[R, x], [0ᵀ, 1]] (Eq. 6)."""
    R = np.asarray(R, dtype=float)
    n = R.shape[0]
    E = np.eye(n + 1)
    E[:n, :n] = R
    E[:n, n] = np.asarray(x, dtype=float)
    return E


def frame_connection_inverse(E) -> np.ndarray:
    """E⁻¹ = [[Rᵀ, −Rᵀx], [0ᵀ, 1]]."""
    E = np.asarray(E, dtype=float)
    n = E.shape[0] - 1
    R, x = E[:n, :n], E[:n, n]
    return frame_connection(R.T, -R.T @ x)


def _sinc_terms(theta: float) -> tuple[float, float]:
    """(sin θ/θ, (1 − cos θ)/θ²) with Taylor series near θ = 0."""
    if theta < _SMALL:
        t2 = theta * theta
        return 1.0 - t2 / 6.0 + t2 * t2 / 120.0, 0.5 - t2 / 24.0 + t2 * t2 / 720.0
    return math.sin(theta) / theta, (1.0 - math.cos(theta)) / (theta * theta)


def exp_so3(w, dt: float = 1.0) -> np.ndarray:
    """exp(Δt ω̃) = I + sin θ ñ + (1 − cos θ) ñ², θ = Δt‖ω‖ (Rodrigues, Eq. 69).

    Written with sin θ/θ and (1 − cos θ)/θ², which have series near θ = 0, so that
    ω = 0 gives exactly the identity and small angles lose no accuracy. With v = Δt ω,
    ṽ² = v vᵀ − θ² I, so the nine entries are formed from v directly (the integrators call
    this several times per step).
    """
    v = np.asarray(w, dtype=float) * dt
    if v.shape != (3,):
        raise ValueError(f"exp_so3: ω must be a 3-vector, got shape {v.shape}")
    x, y, z = v.tolist()
    t2 = x * x + y * y + z * z
    a, b = _sinc_terms(math.sqrt(t2))
    bxy, bxz, byz = b * x * y, b * x * z, b * y * z
    return np.array([[1.0 + b * (x * x - t2), bxy - a * z, bxz + a * y],
                     [bxy + a * z, 1.0 + b * (y * y - t2), byz - a * x],
                     [bxz - a * y, byz + a * x, 1.0 + b * (z * z - t2)]])


def log_so3(R) -> np.ndarray:
    """The rotation vector φ with exp(φ̃) = R, ‖φ‖ ≤ π (inverse of :func:`exp_so3`)."""
    R = np.asarray(R, dtype=float)
    cos_t = np.clip(0.5 * (np.trace(R) - 1.0), -1.0, 1.0)
    theta = float(np.arccos(cos_t))
    skew = untilde(R)  # = sin θ n
    if theta < _SMALL:
        return skew / (1.0 - theta * theta / 6.0)
    if np.pi - theta < 1e-6:
        # near θ = π: R ≈ 2nnᵀ − I; take n from the largest diagonal entry
        B = 0.5 * (R + np.eye(3))
        k = int(np.argmax(np.diag(B)))
        n = B[:, k] / np.sqrt(B[k, k])
        if skew @ n < 0:
            n = -n
        return theta * n
    return theta / np.sin(theta) * skew


def dexp_inv_so3(phi, w) -> np.ndarray:
    """dexp⁻¹_φ(ω) of the left-trivialized (spatial) form: R = exp(φ̃) R₀ with spatial rate ω.

    φ̇ = ω − ½ φ × ω + (1/θ²)(1 − (θ/2) cot(θ/2)) φ × (φ × ω), with a series near θ = 0.
    For a body rate ω (R = R₀ exp(φ̃), Ṙ = R ω̃, as in Eq. 67) the rate is ``dexp_inv_so3(-phi, w)``.
    """
    phi = np.asarray(phi, dtype=float)
    w = np.asarray(w, dtype=float)
    theta = float(np.sqrt(phi @ phi))
    if theta < 1e-3:
        t2 = theta * theta
        c = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0
    else:
        c = (1.0 - 0.5 * theta / np.tan(0.5 * theta)) / (theta * theta)
    pxw = np.cross(phi, w)
    return w - 0.5 * pxw + c * np.cross(phi, pxw)
