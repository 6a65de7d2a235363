"""Restricted variations: δΠ, δπ and the restriction δω = d/dt δπ + ω̃ δπ (Eq. 42–49).

The restriction is *derived* here, not typed in, at the level of matrices. Let R(t, ε) be a
family of rotations, δ = ∂/∂ε and d/dt = ∂/∂t, and write R_t, R_ε, R_tε for the partial
derivatives. With ω̃ = Rᵀ R_t (Eq. 13) and δπ̃ = Rᵀ R_ε (Eq. 43):

* δω̃ = δ(Rᵀ R_t) = R_εᵀ R_t + Rᵀ R_tε and d/dt δπ̃ = R_tᵀ R_ε + Rᵀ R_εt;
* δ and d/dt commute (R_tε = R_εt), so the second terms cancel in the difference;
* substituting R_t = R ω̃, R_ε = R δπ̃, RᵀR = I and ω̃ᵀ = −ω̃, δπ̃ᵀ = −δπ̃ gives
  δω̃ − d/dt δπ̃ = ω̃ δπ̃ − δπ̃ ω̃, whose vector sympy finds to be ω̃ δπ (Eq. 46).

In 2D ω̃ and δπ̃ are multiples of one matrix and commute: the restriction is δω = d/dt δπ.
From the coefficient matrix A of δπ, D = diag(0, A^(1), 0, A^(2), …) (Eq. 48–49).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp

from .lie.symbolic import tilde, untilde

__all__ = ["Restriction", "derive_restriction", "D_matrix", "delta_Pi"]


@dataclass(frozen=True)
class Restriction:
    """The derivation of Eq. 46: each line a (label, matrix expression) pair, and the result A."""

    dim: int
    lines: tuple[tuple[str, sp.Basic], ...]
    A: sp.Matrix  #: δω − d/dt δπ = A δπ, A in terms of the components of ω
    omega_symbols: tuple[sp.Symbol, ...]
    delta_pi_symbols: tuple[sp.Symbol, ...] = field(default=())

    def is_omega_tilde(self) -> bool:
        """True when A = ω̃ (3D) or A = 0 (2D), i.e. Eq. 46 holds."""
        expected = tilde(sp.Matrix(self.omega_symbols)) if self.dim == 3 else sp.zeros(1, 1)
        return sp.expand(self.A - expected) == sp.zeros(*expected.shape)


def _cancel_RtR(expr: sp.MatrixExpr, R: sp.MatrixSymbol) -> sp.MatrixExpr:
    """Replace every product Rᵀ R inside a sum of matrix products by the identity."""
    terms = sp.Add.make_args(expr) if isinstance(expr, sp.MatAdd) else [expr]
    out = []
    for term in sp.MatAdd(*terms).args if isinstance(expr, sp.MatAdd) else terms:
        coeff, mats = term.as_coeff_matrices()
        kept: list = []
        for m in mats:
            if kept and kept[-1] == R.T and m == R:
                kept.pop()
            else:
                kept.append(m)
        out.append(coeff * sp.MatMul(*kept) if kept else coeff * sp.Identity(R.shape[0]))
    return sp.MatAdd(*out).doit() if len(out) > 1 else out[0]


@lru_cache(maxsize=2)
def derive_restriction(dim: int = 3) -> Restriction:
    """Derive Eq. 46 by commuting δ (= ∂/∂ε) and d/dt (= ∂/∂t) on a family R(t, ε)."""
    n = dim
    R = sp.MatrixSymbol("R", n, n)
    Rt, Re, Rte = (sp.MatrixSymbol(s, n, n) for s in ("R_{t}", "R_{\\epsilon}", "R_{t\\epsilon}"))
    W, P = sp.MatrixSymbol("\\tilde{\\omega}", n, n), sp.MatrixSymbol("\\delta\\tilde{\\pi}", n, n)
    delta_omega = Re.T * Rt + R.T * Rte  # δ(Rᵀ R_t)
    ddt_delta_pi = Rt.T * Re + R.T * Rte  # d/dt (Rᵀ R_ε), with R_εt = R_tε
    diff = (delta_omega - ddt_delta_pi).doit()
    substituted = diff.subs({Rt: R * W, Re: R * P}).doit()
    expanded = sp.expand(substituted)
    cancelled = _cancel_RtR(expanded, R)
    skew = cancelled.subs({W.T: -W, P.T: -P}).doit()
    if dim == 3:
        ws = sp.symbols("omega_1:4", real=True)
        ps = sp.symbols("deltapi_1:4", real=True)
    else:
        ws, ps = (sp.Symbol("omega", real=True),), (sp.Symbol("deltapi", real=True),)
    explicit = sp.Matrix(skew.subs({W: tilde(sp.Matrix(ws)), P: tilde(sp.Matrix(ps))}).doit())
    vec = untilde(sp.expand(explicit))
    A = vec.jacobian(ps)
    lines = (
        ("\\delta\\tilde{\\omega} - \\frac{d}{dt}\\delta\\tilde{\\pi}", diff),
        ("R_t = R\\tilde{\\omega},\\ R_\\epsilon = R\\delta\\tilde{\\pi}", substituted),
        ("R^T R = I", cancelled),
        ("\\tilde{\\omega}^T = -\\tilde{\\omega},\\ \\delta\\tilde{\\pi}^T = -\\delta\\tilde{\\pi}", skew),
        ("\\text{components}", vec),
    )
    return Restriction(dim, lines, A, tuple(ws), tuple(ps))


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
