"""Restricted variations: δΠ, δπ and the restriction δω = d/dt δπ + ω̃ δπ (Eq. 42–49).

The restriction is *derived* here, not typed in. A rotation is written as a family
R(t, ε) = R₃(ψ) R₂(θ) R₁(φ) whose three angles are arbitrary functions of time t and of a
variation parameter ε. Then

* ω̃ = Rᵀ ∂R/∂t (Eq. 13) and the virtual rotation δπ̃ = Rᵀ ∂R/∂ε (Eq. 43);
* the variation of ω is δω = ∂ω/∂ε, and δ and d/dt commute because ∂²/∂t∂ε = ∂²/∂ε∂t;
* the difference δω − d/dt δπ is linear in δπ: sympy solves for its matrix A and simplifies
  it, and A turns out to be ω̃ (Eq. 46). In 2D the same computation gives A = 0.

From A, D = diag(0, A^(1), 0, A^(2), …) (Eq. 48–49).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from .lie.symbolic import rot1, rot2, rot2d, rot3, tilde, untilde

__all__ = ["Restriction", "derive_restriction", "D_matrix", "delta_Pi"]


@dataclass(frozen=True)
class Restriction:
    """Result of :func:`derive_restriction`: δω − d/dt δπ = A δπ, with A expressed through ω."""

    dim: int
    omega: sp.Matrix  #: ω as a function of the angles and their t-derivatives
    delta_pi: sp.Matrix  #: δπ as a function of the angles and their ε-derivatives
    delta_omega: sp.Matrix  #: ∂ω/∂ε
    A: sp.Matrix  #: the coefficient matrix, simplified
    A_in_omega: sp.Matrix  #: A rewritten with ω's components w1, w2, w3 (or w)
    omega_symbols: tuple[sp.Symbol, ...]

    def is_omega_tilde(self) -> bool:
        """True when A = ω̃ (3D) or A = 0 (2D), i.e. Eq. 46 holds."""
        expected = tilde(sp.Matrix(self.omega_symbols)) if self.dim == 3 else sp.zeros(1, 1)
        return sp.simplify(self.A_in_omega - expected) == sp.zeros(*expected.shape)


@lru_cache(maxsize=2)
def derive_restriction(dim: int = 3) -> Restriction:
    """Derive Eq. 46 by commuting δ (= ∂/∂ε) and d/dt (= ∂/∂t) on a rotation family."""
    t, eps = sp.symbols("t epsilon", real=True)
    if dim == 2:
        th = sp.Function("theta", real=True)(t, eps)
        R = rot2d(th)
        angles = [th]
    else:
        psi, th, ph = (sp.Function(n, real=True)(t, eps) for n in ("psi", "theta", "phi"))
        R = rot3(psi) * rot2(th) * rot1(ph)
        angles = [psi, th, ph]
    simp = sp.trigsimp
    omega = untilde((R.T * R.diff(t)).applyfunc(simp))
    dpi = untilde((R.T * R.diff(eps)).applyfunc(simp))
    domega = omega.diff(eps)
    residual = domega - dpi.diff(t)
    # residual and δπ are both linear in the ε-rates of the angles: A = S T⁻¹
    eps_rates = [a.diff(eps) for a in angles]
    S = residual.jacobian(eps_rates)
    T = dpi.jacobian(eps_rates)
    A = (S * T.inv()).applyfunc(lambda e: sp.simplify(simp(e)))
    # express A with the components of ω: solve ω = W(angles) · (t-rates) for the t-rates
    ws = sp.symbols("w1:4", real=True) if dim == 3 else (sp.Symbol("w", real=True),)
    t_rates = [a.diff(t) for a in angles]
    W = omega.jacobian(t_rates)
    sol = W.inv() * sp.Matrix(ws)
    A_w = A.subs(dict(zip(t_rates, sol))).applyfunc(lambda e: sp.simplify(simp(e)))
    return Restriction(dim, omega, dpi, domega, A, A_w, tuple(ws))


def D_matrix(omegas: list[sp.Matrix], dim: int = 3) -> sp.Matrix:
    """[D] = diag(0, ω̃^(1), 0, ω̃^(2), …) (Eq. 49); zero rotational blocks in 2D.

    The block is the derived restriction matrix of :func:`derive_restriction` with ω^(α)
    substituted; ``derive_restriction`` is checked against ω̃ in the tests, and the
    block itself is built with :func:`tilde` so that deriving a model needs no trigsimp.
    """
    r = 1 if dim == 2 else 3
    k = dim + r
    D = sp.zeros(k * len(omegas), k * len(omegas))
    if dim == 2:
        return D
    for i, w in enumerate(omegas):
        D[k * i + dim: k * (i + 1), k * i + dim: k * (i + 1)] = tilde(w)
    return D


def delta_Pi(R: sp.Matrix, delta_pi: sp.Matrix, delta_x: sp.Matrix) -> sp.Matrix:
    """δΠ = E⁻¹ δE = [[δπ̃, Rᵀ δx], [0ᵀ, 0]] (Eq. 42)."""
    n = R.shape[0]
    out = sp.zeros(n + 1, n + 1)
    out[:n, :n] = tilde(delta_pi)
    out[:n, n] = R.T * delta_x
    return out
