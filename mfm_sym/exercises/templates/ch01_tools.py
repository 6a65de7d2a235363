"""Chapter 1, using the tools: typing answers the checker reads (expressions and matrices)."""

from __future__ import annotations

import sympy as sp

from ...lie.symbolic import rot2d
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex


@template("ch01.tools.expression", "Typing an expression", "type a given expression in the answer syntax")
def typing_expression(d: Draw) -> Spec:
    m, g, l, th, thd = (symbol(n) for n in ("m", "g", "l", "theta", "theta_dot"))
    a, b = d.integer(2, 5), sp.Rational(1, d.integer(2, 4))
    trig = d.choice([sp.cos, sp.sin])
    expr = a * m * g * l * (1 - trig(th)) + b * m * l**2 * thd**2
    prompt = (f"Type the expression $${tex(expr)}$$ as an answer. Products may be written with `*` or a space, "
              "powers with `^` or `**`, and θ may be typed as `theta` or `θ`.")
    syms = [info("m", "a mass", True), info("g", "gravity", True), info("l", "a length", True),
            info("theta", "an angle θ"), info("theta_dot", "its rate θ̇")]
    return Spec(prompt, [Part("expression", expr, "the expression")], syms, {"a": a, "b": str(b), "trig": trig.__name__})


@template("ch01.tools.matrix", "Typing a matrix", "type a given 2×2 matrix")
def typing_matrix(d: Draw) -> Spec:
    th = symbol("theta")
    k = d.integer(2, 4)
    R = sp.ImmutableMatrix(rot2d(k * th) if d.choice([True, False]) else rot2d(th).T * k)
    prompt = (f"Type the matrix $${tex(R)}$$ row by row, as `[[a, b], [c, d]]`.")
    return Spec(prompt, [Part("matrix", R, "the 2×2 matrix")], [info("theta", "an angle θ")], {"k": k})
