"""The sympy code printers (``pycode``, ``ccode``, ``jscode``, ``octave_code``), adapted for generated models.

Two changes to each printer: symbols print as the identifiers of a :class:`NameTable` (never
as their raw names), and small integer powers print as products (``x*x`` rather than
``pow(x, 2)``/``Math.pow(x, 2)``), which is faster and exact. Everything else is the stock
printer. Octave keeps its own (element-wise) powers.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> printer("c", {x: "x"}).doprint(x**3 + 1/x**2)
'(x*x*x) + 1.0/(x*x)'
>>> printer("javascript", {x: "x"}).doprint(sp.sin(2*sp.pi*x))
'Math.sin(2*Math.PI*x)'
"""

from __future__ import annotations

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.jscode import JavascriptCodePrinter
from sympy.printing.octave import OctaveCodePrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["printer"]

_MAX_PRODUCT_POWER = 4


class _Named:
    """Symbols print through a fixed table, so printed names are exactly the declared ones."""

    _one = "1"

    def __init__(self, names: dict, settings: dict):
        super().__init__(settings)
        self._names = names

    def _print_Symbol(self, expr):
        try:
            return self._names[expr]
        except KeyError:
            raise KeyError(f"code generation: symbol {expr} has no name in the generated code") from None

    _print_Dummy = _print_Symbol

    def _print_Float(self, expr):
        """The nearest double, as the shortest literal that reads back to it."""
        return repr(float(expr))

    def _print_Pow(self, expr, rational=False):
        b, e = expr.base, expr.exp
        if e.is_Integer and 2 <= abs(int(e)) <= _MAX_PRODUCT_POWER:
            base = self.parenthesize(b, PRECEDENCE["Pow"])
            prod = "*".join([base] * abs(int(e)))
            return f"({prod})" if e > 0 else f"{self._one}/({prod})"
        return super()._print_Pow(expr, rational=rational) if _accepts_rational(super()._print_Pow) else super()._print_Pow(expr)


def _accepts_rational(method) -> bool:
    import inspect

    try:
        return "rational" in inspect.signature(method).parameters
    except (TypeError, ValueError):  # pragma: no cover
        return False


class _Python(_Named, PythonCodePrinter):
    _one = "1.0"


class _C(_Named, C99CodePrinter):
    _one = "1.0"

    def _print_Integer(self, expr):
        n = int(expr)
        return str(n) if abs(n) < 2**31 else f"{n}.0"  # no integer literal overflows


class _JS(_Named, JavascriptCodePrinter):
    _one = "1"


class _Octave(_Named, OctaveCodePrinter):
    def _print_Pow(self, expr, rational=False):  # element-wise powers are fine in Octave
        return OctaveCodePrinter._print_Pow(self, expr)


_PRINTERS = {
    "python": (_Python, {"fully_qualified_modules": True, "standard": "python3", "strict": True}),
    "c": (_C, {"strict": True}),
    "javascript": (_JS, {"strict": True}),
    "octave": (_Octave, {"inline": True, "strict": True}),
}


def printer(language: str, names: dict):
    """A code printer for ``language`` that prints symbols through ``names`` (symbol → identifier)."""
    cls, settings = _PRINTERS[language]
    return cls(names, dict(settings))
