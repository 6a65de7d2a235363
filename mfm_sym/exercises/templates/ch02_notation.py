"""Chapter 2, frames and notation: ω̃ (Eq. 14 with the corrected (3,1) sign), cross products,
components in the inertial frame (Eq. 1-3)."""

from __future__ import annotations

import sympy as sp

from ...lie.symbolic import rot1, rot2, rot3, tilde, untilde
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex, vec

_ROT = {1: rot1, 2: rot2, 3: rot3}


def _omega_vector(d: Draw) -> sp.Matrix:
    w = [symbol(f"omega_{k}") for k in (1, 2, 3)]
    coeffs = [d.integer(-3, 3, nonzero=True) for _ in range(3)]
    order = d.sample([0, 1, 2], 3)
    return sp.Matrix([coeffs[k] * w[order[k]] for k in range(3)])


def _omega_symbols() -> list:
    return [info(f"omega_{k}", f"ω_{k}", aliases=(f"omega{k}", f"w{k}")) for k in (1, 2, 3)]


@template("ch02.notation.tilde", "The skew matrix of a vector", "ω̃ of a random vector (Eq. 14)")
def skew_of_vector(d: Draw) -> Spec:
    w = _omega_vector(d)
    prompt = (f"Let $\\omega = {vec(*w)}$. The skew matrix $\\tilde\\omega$ is defined by $\\tilde\\omega a = "
              "\\omega \\times a$ for every vector $a$ (Eq. 14; mind the sign of the (3,1) entry).")
    return Spec(prompt, [Part("omega_tilde", sp.ImmutableMatrix(tilde(w)), "the 3×3 matrix $\\tilde\\omega$", "skew")],
                _omega_symbols(), {"omega": [str(c) for c in w]})


@template("ch02.notation.vee", "The vector of a skew matrix", "ω from ω̃ (the inverse of Eq. 14)")
def vector_of_skew(d: Draw) -> Spec:
    w = _omega_vector(d)
    prompt = f"The skew matrix $$\\tilde\\omega = {tex(tilde(w))}$$ belongs to which vector $\\omega$?"
    return Spec(prompt, [Part("omega", sp.ImmutableMatrix(untilde(tilde(w))), "the column $\\omega$ (3×1)")],
                _omega_symbols(), {"omega": [str(c) for c in w]})


@template("ch02.notation.cross", "A cross product as a matrix product", "ã b for a numeric a and a symbolic b")
def cross_product(d: Draw) -> Spec:
    a = sp.Matrix([d.integer(-4, 4) for _ in range(3)])
    if all(c == 0 for c in a):
        a[0] = 1
    b = sp.Matrix([symbol(n) for n in ("x", "y", "z")])
    prompt = (f"With $a = {vec(*a)}$ and $b = (x,\\ y,\\ z)^T$, compute $\\tilde a\\, b$ (which equals "
              "$a \\times b$).")
    syms = [info("x", "b₁", aliases=("b1",)), info("y", "b₂", aliases=("b2",)), info("z", "b₃", aliases=("b3",))]
    return Spec(prompt, [Part("a_tilde_b", sp.ImmutableMatrix(tilde(a) * b), "the column $\\tilde a b$ (3×1)")],
                syms, {"a": [int(c) for c in a]})


@template("ch02.notation.components", "Inertial components of a body vector",
          "x^I = R x^(1) for a rotation about a random axis (Eq. 1-3)")
def inertial_components(d: Draw) -> Spec:
    k = d.choice([1, 2, 3])
    th = symbol("theta")
    v = sp.Matrix([symbol(f"v{i}") for i in (1, 2, 3)])
    R = _ROT[k](th)
    prompt = (f"A frame $\\mathbf{{e}}^{{(1)}} = \\mathbf{{e}}^I R^{{(1)}}$ is turned by $\\theta$ about "
              f"$\\mathbf{{e}}^I_{k}$, so $R^{{(1)}} = {tex(R)}$. A vector has components $v = (v_1,\\ v_2,\\ v_3)^T$ in "
              "$\\mathbf{e}^{(1)}$. What are its components in the inertial frame $\\mathbf{e}^I$?")
    syms = [info("theta", "the angle θ")] + [info(f"v{i}", f"v_{i}", aliases=(f"v_{i}",)) for i in (1, 2, 3)]
    return Spec(prompt, [Part("inertial", sp.ImmutableMatrix(R * v), "the inertial components (3×1)")], syms, {"axis": k})
