"""Printing in the thesis's notation: LaTeX and Markdown.

* symbols by their LaTeX names (x^{(1)}_{1}, \\dot{x}^{(1)}_{1}, R^{(1)}_{11}, \\omega^{(1)}_{1}, \\dot{\\phi});
* {·} for column matrices and [·] for matrices;
* block matrices by blocks.

>>> import sympy as sp
>>> a, b = sp.symbols("a b")
>>> latex_matrix(sp.Matrix([a, b]))
'\\\\left\\\\{\\\\begin{matrix}a\\\\\\\\b\\\\end{matrix}\\\\right\\\\}'
"""

from __future__ import annotations

from typing import Mapping

import sympy as sp

__all__ = ["latex", "latex_matrix", "latex_blocks", "equation", "PRINT_NAMES"]

#: LaTeX names of symbols used by the variations derivation
PRINT_NAMES: dict[sp.Symbol, str] = {}
for _i in range(1, 4):
    PRINT_NAMES[sp.Symbol(f"omega_{_i}", real=True)] = f"\\omega_{{{_i}}}"
    PRINT_NAMES[sp.Symbol(f"deltapi_{_i}", real=True)] = f"\\delta\\pi_{{{_i}}}"
PRINT_NAMES[sp.Symbol("deltapi", real=True)] = "\\delta\\pi"


def latex(expr, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """LaTeX of a scalar, matrix expression or matrix in the thesis's notation."""
    names = {**PRINT_NAMES, **(names or {})}
    if isinstance(expr, sp.MatrixBase):
        return latex_matrix(expr, names)
    return sp.latex(expr, symbol_names=names)


def latex_matrix(M: sp.MatrixBase, names: Mapping[sp.Symbol, str] | None = None) -> str:
    """{·} for a column matrix, [·] otherwise; a 1×1 matrix (a 2D angular velocity) as its entry."""
    names = {**PRINT_NAMES, **(names or {})}
    if M.shape == (1, 1):
        return sp.latex(M[0, 0], symbol_names=names)
    rows = [" & ".join(sp.latex(M[i, j], symbol_names=names) for j in range(M.shape[1])) for i in range(M.shape[0])]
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
            return sp.latex(b[0], symbol_names={**PRINT_NAMES, **(names or {})})
        return latex_matrix(b, names)

    rows = [" & ".join(block(b) for b in row) for row in blocks]
    return "\\left[\\begin{array}{" + "c" * len(blocks[0]) + "}" + "\\\\[4pt]".join(rows) + "\\end{array}\\right]"


def equation(lhs: str, rhs: str) -> str:
    """``lhs = rhs``."""
    return f"{lhs} = {rhs}"
