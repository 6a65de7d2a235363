"""Identifiers for generated code: one table per language, collision-free and deterministic.

Model symbols are identifiers already (``theta1``, ``R1_11``, ``J31``), but they may collide
with a language keyword (``lambda``, ``int``, ``end``), a library name (``math``, ``Math``,
``sin``), a name the templates use (``t``, ``q``, ``u``, ``p``) or with each other after
sanitising. :class:`NameTable` gives each sympy symbol one identifier, mangling by appending
``_`` until unique, in the order the symbols are registered (so the same model always gets the
same names).

>>> import sympy as sp
>>> table = NameTable(reserved={"lambda", "q"})
>>> [table.add(sp.Symbol(n)) for n in ("theta", "lambda", "q", "theta")]
['theta', 'lambda_', 'q_', 'theta']
"""

from __future__ import annotations

import keyword
import re
import unicodedata

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.pycode import PythonCodePrinter

__all__ = ["NameTable", "identifier", "ascii_text", "RESERVED"]

_MATH_NAMES = {
    "sin", "cos", "tan", "asin", "acos", "atan", "atan2", "sinh", "cosh", "tanh", "asinh", "acosh",
    "atanh", "exp", "log", "log10", "log2", "sqrt", "cbrt", "pow", "abs", "fabs", "floor", "ceil",
    "hypot", "sign", "min", "max", "pi", "e", "inf", "nan", "NaN", "Inf", "NAN", "INFINITY",
    "M_PI", "M_E", "Math", "math", "np", "numpy", "j0", "j1", "jn", "y0", "y1", "yn", "erf",
    "erfc", "gamma", "lgamma", "tgamma", "round", "trunc", "fmod", "mod", "rem", "copysign", "fmin", "fmax",
    "expm1", "log1p", "exp2", "sec", "csc", "cot", "real", "imag", "floor", "Max", "Min", "exp1",
}

_PY = set(keyword.kwlist) | set(getattr(keyword, "softkwlist", [])) | set(PythonCodePrinter.reserved_words) | {
    "float", "int", "len", "range", "list", "tuple", "dict", "str", "isinstance", "Mapping",
    "ValueError", "TypeError", "self", "object", "print", "sum", "zip", "enumerate", "any", "all",
}
_C = set(C99CodePrinter.reserved_words) | {
    "_Bool", "_Complex", "_Imaginary", "bool", "true", "false", "NULL", "main", "errno", "size_t",
    "isnan", "isinf", "isfinite",
}
_JS = {
    "break", "case", "catch", "class", "const", "continue", "debugger", "default", "delete", "do",
    "else", "export", "extends", "finally", "for", "function", "if", "import", "in", "instanceof",
    "new", "return", "super", "switch", "this", "throw", "try", "typeof", "var", "void", "while",
    "with", "yield", "let", "static", "enum", "await", "implements", "package", "protected",
    "interface", "private", "public", "null", "true", "false", "undefined", "NaN", "Infinity",
    "arguments", "eval", "Object", "Array", "Number", "Error", "Float64Array", "window",
    "globalThis", "root", "async", "of",
}
_OCTAVE = {
    "break", "case", "catch", "classdef", "continue", "do", "else", "elseif", "end", "end_try_catch",
    "end_unwind_protect", "endclassdef", "endenumeration", "endevents", "endfor", "endfunction",
    "endif", "endmethods", "endparfor", "endproperties", "endswitch", "endwhile", "enumeration",
    "events", "for", "function", "global", "if", "methods", "otherwise", "parfor", "persistent",
    "properties", "return", "switch", "try", "until", "unwind_protect", "unwind_protect_cleanup",
    "while", "i", "j", "I", "eps", "true", "false", "error", "numel", "zeros", "ones", "eye",
    "chol", "reshape", "norm", "nargin", "nargout", "struct", "cell", "disp", "isempty", "size",
    "varargin", "varargout", "ans", "NA", "isstruct", "isfield", "getfield", "numfields", "strjoin",
}

#: Names that no generated variable may take, by language (keywords, library names, and the
#: names the templates use for their own variables).
RESERVED: dict[str, frozenset[str]] = {
    "python": frozenset(_PY | _MATH_NAMES),
    "c": frozenset(_C | _MATH_NAMES),
    "javascript": frozenset(_JS | _MATH_NAMES),
    "octave": frozenset(_OCTAVE | _MATH_NAMES),
}

_IDENT = re.compile(r"[^A-Za-z0-9_]")


def identifier(text: str, *, leading_letter: bool = False, prefix: str = "v") -> str:
    """``text`` made into an ASCII identifier: other characters become ``_``; a leading digit
    (or, with ``leading_letter``, a leading ``_``) gets ``prefix`` in front."""
    out = _IDENT.sub("_", ascii_text(text)) or prefix
    if out[0].isdigit() or (leading_letter and out[0] == "_"):
        out = prefix + out
    return out


def ascii_text(text: str) -> str:
    """``text`` in ASCII for comments: accents dropped, dashes and arrows spelled, others ``?``."""
    table = {"–": "-", "—": "-", "→": "->", "←": "<-", "·": "*", "×": "x", "’": "'", "‘": "'",
             "“": '"', "”": '"', "…": "...", "≥": ">=", "≤": "<=", "²": "^2", "³": "^3", "−": "-"}
    text = "".join(table.get(c, c) for c in text)
    text = unicodedata.normalize("NFKD", text)
    text = "".join(c for c in text if not unicodedata.combining(c))
    return text.encode("ascii", "replace").decode("ascii")


class NameTable:
    """sympy symbol → identifier, unique within one generated function scope."""

    def __init__(self, reserved, *, leading_letter: bool = False, max_length: int | None = None):
        self._reserved = set(reserved)
        self._used: set[str] = set()
        self._names: dict[sp.Symbol, str] = {}
        self._leading_letter = leading_letter
        self._max_length = max_length

    def add(self, symbol: sp.Symbol, base: str | None = None) -> str:
        """Register ``symbol`` (under ``base`` or its own name) and return its identifier."""
        if symbol in self._names:
            return self._names[symbol]
        name = identifier(base if base is not None else symbol.name, leading_letter=self._leading_letter)
        if self._max_length is not None:
            name = name[: self._max_length - 4]
        while name in self._reserved or name in self._used:
            name += "_"
        self._used.add(name)
        self._names[symbol] = name
        return name

    def fix(self, symbol: sp.Symbol, name: str) -> str:
        """Give ``symbol`` exactly ``name`` (a template argument such as the time ``t``)."""
        if symbol in self._names or name in self._used:
            raise ValueError(f"name {name!r} or symbol {symbol} is already taken")
        self._used.add(name)
        self._names[symbol] = name
        return name

    def reserve(self, name: str) -> None:
        """Keep ``name`` free of symbols (a template variable)."""
        self._used.add(name)

    def __getitem__(self, symbol: sp.Symbol) -> str:
        try:
            return self._names[symbol]
        except KeyError:
            raise KeyError(f"code generation: symbol {symbol!s} has no name in the generated code") from None

    def __contains__(self, symbol) -> bool:
        return symbol in self._names

    @property
    def mapping(self) -> dict[sp.Symbol, str]:
        """A copy of the table."""
        return dict(self._names)
