"""Exact Jacobians by forward-mode differentiation on the common-subexpression graph.

``Matrix.jacobian`` differentiates every entry as one tree, so a subexpression shared by many
entries (a rotation, a body's velocity) is differentiated again in each of them: on the
ship–crane at sea (14 configuration coordinates, 8 speeds, 6 inputs) that takes half a minute,
and the result must then be cse'd again to be evaluated. Here the outputs are cse'd once,
x_k = e_k(variables, x_1 … x_{k−1}), and the derivatives are propagated along the statements
(the chain rule, as a forward-mode automatic differentiation does, but on symbols):

    ∂x_k/∂v = Σ_s (∂e_k/∂s) ∂s/∂v,    s over the free symbols of e_k,

each nonzero ∂x_k/∂v named by a new statement. Only the small e_k are differentiated, so the
cost grows with the size of the graph, not with that of the expanded entries. The derivatives
are exact (the same as ``Matrix.jacobian``'s, term by term): nothing is approximated.
"""

from __future__ import annotations

from typing import Sequence

import sympy as sp

__all__ = ["JacobianGraph", "jacobian_graph"]

Statements = list[tuple[sp.Symbol, sp.Expr]]


class JacobianGraph:
    """The statements and the Jacobian's rows of :func:`jacobian_graph`.

    ``statements`` are (symbol, expression) in evaluation order; ``rows[i][j]`` is ∂outputs[i]/∂variables[j]
    in terms of the variables, the other free symbols and the statements' symbols (0 where it vanishes).
    """

    def __init__(self, statements: Statements, rows: list[list[sp.Expr]]):
        self.statements = statements
        self.rows = rows

    def needed(self, entries: Sequence[sp.Expr]) -> Statements:
        """The statements that ``entries`` (built from ``rows``) depend on, in evaluation order."""
        defined = {symbol: k for k, (symbol, _) in enumerate(self.statements)}
        keep: set[int] = set()
        pending = [defined[s] for e in entries for s in sp.sympify(e).free_symbols if s in defined]
        while pending:
            k = pending.pop()
            if k not in keep:
                keep.add(k)
                pending.extend(defined[s] for s in self.statements[k][1].free_symbols if s in defined)
        return [self.statements[k] for k in sorted(keep)]

    def cse(self, entries: Sequence[sp.Expr]):
        """``(statements, entries)`` for ``sympy.lambdify(..., cse=graph.cse)``: the entries (built from
        ``rows``) evaluated after the statements they need, without a second common-subexpression search."""
        entries = list(entries)
        return self.needed(entries), entries

    def substituted(self, entries: Sequence[sp.Expr]) -> list[sp.Expr]:
        """``entries`` with every statement's symbol replaced by its expression (one tree per entry)."""
        values: dict[sp.Symbol, sp.Expr] = {}
        for symbol, expr in self.statements:
            values[symbol] = expr.xreplace(values)
        return [sp.sympify(e).xreplace(values) for e in entries]


def jacobian_graph(outputs: Sequence[sp.Expr], variables: Sequence[sp.Symbol], prefix: str = "_j") -> JacobianGraph:
    """∂outputs/∂variables as a :class:`JacobianGraph` (see the module docstring); ``prefix`` names the
    statements' symbols (``{prefix}x0``, …, ``{prefix}d0``, …), which must not occur in ``outputs``."""
    variables = list(variables)
    if len(set(variables)) != len(variables) or not all(isinstance(v, sp.Symbol) for v in variables):
        raise ValueError("jacobian_graph: the variables must be distinct symbols")
    outputs = [sp.sympify(e) for e in outputs]
    taken = {s.name for e in outputs for s in e.free_symbols}
    if any(name.startswith(prefix) for name in taken):
        raise ValueError(f"jacobian_graph: the outputs already use names starting with {prefix!r}")
    column = {v: j for j, v in enumerate(variables)}
    replacements, reduced = sp.cse(outputs, symbols=sp.numbered_symbols(f"{prefix}x", real=True), order="none")
    derivative_symbols = sp.numbered_symbols(f"{prefix}d", real=True)
    gradients: dict[sp.Symbol, dict[int, sp.Expr]] = {}
    statements: Statements = []

    def gradient(expr: sp.Expr) -> dict[int, sp.Expr]:
        found: dict[int, sp.Expr] = {}
        for s in expr.free_symbols:
            through = {column[s]: sp.Integer(1)} if s in column else gradients.get(s)
            if not through:
                continue
            partial = expr.diff(s)
            if partial == 0:
                continue
            for j, d in through.items():
                term = partial * d
                found[j] = found[j] + term if j in found else term
        return found

    for symbol, expr in replacements:
        statements.append((symbol, expr))
        named: dict[int, sp.Expr] = {}
        for j, d in gradient(expr).items():
            if d == 0:
                continue
            if d.is_Atom:
                named[j] = d
            else:
                name = next(derivative_symbols)
                statements.append((name, d))
                named[j] = name
        gradients[symbol] = named
    rows = []
    for expr in reduced:
        g = gradient(expr)
        rows.append([g.get(j, sp.Integer(0)) for j in range(len(variables))])
    return JacobianGraph(statements, rows)
