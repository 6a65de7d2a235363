"""Printing in the thesis's notation: LaTeX and Markdown.

* symbols by their thesis names, from one rule set (:func:`symbol_latex`): ``x1_2`` → x^{(1)}_{2},
  ``xdot1_2`` → \\dot{x}^{(1)}_{2}, ``R1_23`` → R^{(1)}_{23}, ``omega1_2`` → \\omega^{(1)}_{2},
  ``theta1_dot`` → \\dot{\\theta}_{1}, ``m1`` → m^{(1)}, ``Fw1`` → F^{(w)}_{1}, ``Mc`` → M_{c},
  ``GMt`` → GM_{t};
* {·} for column matrices and [·] for matrices;
* block matrices by blocks.

>>> import sympy as sp
>>> a, b = sp.symbols("a b")
>>> latex_matrix(sp.Matrix([a, b]))
'\\\\left\\\\{\\\\begin{matrix}a\\\\\\\\b\\\\end{matrix}\\\\right\\\\}'
>>> latex(sp.Symbol("theta_dot") * sp.Symbol("m2"))
'm^{(2)} \\\\dot{\\\\theta}'
"""

from __future__ import annotations

import re
from typing import Mapping

import sympy as sp
from sympy.printing.latex import LatexPrinter

__all__ = ["latex", "latex_matrix", "latex_blocks", "equation", "symbol_latex", "NotationPrinter",
           "PRINT_NAMES"]

#: LaTeX names of symbols used by the variations derivation
PRINT_NAMES: dict[sp.Symbol, str] = {}
for _i in range(1, 4):
    PRINT_NAMES[sp.Symbol(f"omega_{_i}", real=True)] = f"\\omega_{{{_i}}}"
    PRINT_NAMES[sp.Symbol(f"deltapi_{_i}", real=True)] = f"\\delta\\pi_{{{_i}}}"
PRINT_NAMES[sp.Symbol("deltapi", real=True)] = "\\delta\\pi"

#: names that are not written by the rules below
_SPECIAL_NAMES = {"Mc": "M_{c}", "Mb": "M_{b}", "GMt": "GM_{t}", "GMl": "GM_{l}", "hs": "h_{s}"}

#: (pattern of a symbol's name, its LaTeX): the thesis's body superscripts (α) and load names (w)
_NAME_RULES = [
    (re.compile(r"x(\d)_(\d)"), r"x^{(\1)}_{\2}"),                  # x^(α)_i, free base position
    (re.compile(r"xdot(\d)_(\d)"), r"\\dot{x}^{(\1)}_{\2}"),
    (re.compile(r"R(\d)_(\d\d)"), r"R^{(\1)}_{\2}"),                # R^(α)_ik
    (re.compile(r"omega(\d)_(\d)"), r"\\omega^{(\1)}_{\2}"),
    (re.compile(r"omega(\d)"), r"\\omega^{(\1)}"),                  # planar ω^(α)
    (re.compile(r"m(\d)"), r"m^{(\1)}"),                            # mass of body α
    (re.compile(r"([FM])([a-z])(\d)"), r"\1^{(\2)}_{\3}"),           # Fw1 → F^(w)_1, Mw2 → M^(w)_2
]
_DOTS = (("_ddot", "\\ddot"), ("_dot", "\\dot"))


def symbol_latex(name: str) -> str:
    """LaTeX of a symbol called ``name`` in the thesis's notation (see the module docstring)."""
    return NotationPrinter()._print_Symbol(sp.Symbol(name))


class NotationPrinter(LatexPrinter):
    """sympy's LaTeX printer with symbol names in the thesis's notation.

    ``symbol_names`` given to the printer win over the rules.
    """

    def _print_Symbol(self, expr, style="plain"):
        given = self._settings["symbol_names"].get(expr)
        if given is not None:
            return given
        return self._notation(expr.name, style)

    def _notation(self, name: str, style: str) -> str:
        if name in _SPECIAL_NAMES:
            return _SPECIAL_NAMES[name]
        for suffix, dot in _DOTS:
            if name.endswith(suffix) and len(name) > len(suffix):
                base = self._notation(name[: -len(suffix)], style)
                cut = min([i for i in (base.find("^"), base.find("_")) if i > 0] or [len(base)])
                return f"{dot}{{{base[:cut]}}}{base[cut:]}"
        for pattern, out in _NAME_RULES:
            if pattern.fullmatch(name):
                return pattern.sub(out, name)
        return self._deal_with_super_sub(name, style=style)


def _doprint(expr, names: Mapping[sp.Symbol, str]) -> str:
    return NotationPrinter({"symbol_names": dict(names)}).doprint(expr)


def latex(expr, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """LaTeX of a scalar, matrix expression or matrix in the thesis's notation."""
    names = {**PRINT_NAMES, **(names or {})}
    if isinstance(expr, sp.MatrixBase):
        return latex_matrix(expr, names)
    return _doprint(expr, names)


def latex_matrix(M: sp.MatrixBase, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """{·} for a column matrix, [·] otherwise; a 1×1 matrix (a 2D angular velocity) as its entry."""
    names = {**PRINT_NAMES, **(names or {})}
    if M.shape == (1, 1):
        return _doprint(M[0, 0], names)
    rows = [" & ".join(_doprint(M[i, j], names) for j in range(M.shape[1])) for i in range(M.shape[0])]
    body = "\\\\".join(rows)
    if M.shape[1] == 1 and M.shape[0] > 1:
        return f"\\left\\{{\\begin{{matrix}}{body}\\end{{matrix}}\\right\\}}"
    return f"\\left[\\begin{{matrix}}{body}\\end{{matrix}}\\right]"


def latex_blocks(blocks: list[list[sp.MatrixBase]], names: Mapping[sp.Symbol, str] | None = None) -> str:
    """A block matrix by blocks: each block as its own matrix, zero blocks as 0, identities as I."""
    def block(b: sp.MatrixBase) -> str:
        if all(v == 0 for v in b):
            return "0"
        if b.shape[0] == b.shape[1] and b == sp.eye(b.shape[0]):
            return f"I_{{{b.shape[0]}}}"
        if b.shape == (1, 1):
            return _doprint(b[0], {**PRINT_NAMES, **(names or {})})
        return latex_matrix(b, names)

    rows = [" & ".join(block(b) for b in row) for row in blocks]
    return "\\left[\\begin{array}{" + "c" * len(blocks[0]) + "}" + "\\\\[4pt]".join(rows) + "\\end{array}\\right]"


def equation(lhs: str, rhs: str) -> str:
    """``lhs = rhs``."""
    return f"{lhs} = {rhs}"
