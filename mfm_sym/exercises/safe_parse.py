"""Parse a student's typed answer into sympy objects, without ``eval``.

Nothing in the text is ever executed: a tokenizer and a recursive-descent (Pratt) parser build
sympy objects directly, and only from the names the exercise allows.  (``sympify`` and
``parse_expr`` evaluate Python code, so neither is used on the text.)  The browser checker
``js/answer_check.js`` implements the same grammar, limits and error codes.

Grammar
-------
* numbers: ``3``, ``2.5``, ``.5``, ``6.674e-11`` (read exactly, as rationals);
* names: letters, digits and ``_`` (``theta``, ``theta_dot``, ``x1``); only the names the exercise
  allows (its symbols), the functions and the constants are known;
* operators ``+ - * /`` and powers ``^`` or ``**`` (right-associative), unary ``-`` and ``+``;
  ``-x^2`` is ``-(x^2)``;
* function calls with parentheses: ``sin cos tan cot sec csc asin acos atan atan2 sinh cosh tanh
  exp log sqrt abs`` (``ln``, ``arcsin``, ``arccos``, ``arctan`` are aliases); ``log`` is natural.
  An answer is built as typed: only numbers are combined (``2^3 + 1/2`` is 17/2, ``sqrt(8)`` is
  2√2, ``exp log sqrt abs`` are evaluated at numbers, the trigonometric and hyperbolic functions
  at integers), and ``x + x`` stays ``x + x``.  Sympy's automatic simplification asks questions of
  assumptions whose cost has no bound, so it is left to the checker (``evaluate=True`` applies it,
  for trusted text); reading an answer then costs time in proportion to its size, and the limits
  below, which count characters, tokens and nodes, never seconds, give the same verdict on any
  machine;
* constants: ``pi`` (or ``π``).  ``e`` and ``E`` are *not* Euler's number: they are ordinary
  names, unknown unless the exercise allows them (write ``exp(1)``, or pass
  ``constants={**DEFAULT_CONSTANTS, "e": sympy.E}``);
* matrices ``[[a, b], [c, d]]`` (rows), column vectors ``[a, b, c]``; ``+ - *`` between matrices
  follow the matrix rules, a scalar may multiply or divide a matrix, ``M^n`` needs a whole
  number n ≥ 0.

Implicit multiplication is allowed after a number, a name or a closing parenthesis, before a
name or an opening parenthesis or bracket: ``2x``, ``m g l``, ``2 sin(x)``, ``3(a+b)``,
``m l (1 - cos(θ))``, ``(a+b)(a-b)``, ``sin(x)cos(x)``, ``m [0, 0, g]``.  Names must be apart
(``xy`` is one unknown name: "did you mean x*y?").  A name directly followed by ``(`` is a call,
so ``m(g+a)`` is an error (``m`` is not a function: write ``m*(g+a)`` or ``m (g+a)``); so are
``2 3`` and ``x 2`` (a missing operator), and the ambiguous ``1/2x`` and ``x^2y`` (write
``1/(2*x)`` or ``x/2``, ``x^2*y``).

Spellings of names: a subscript may be written ``J2``, ``J_2``, ``J₂`` or, in LaTeX, ``J_{2}``;
``\\dot{\\theta}_1`` and ``\\dot\\theta`` are rates (:func:`spellings` lists every form of a name and
:func:`display_name` the displayed one).  The book's column ``{a, b, c}`` is ``[a, b, c]`` and
``{a}`` groups (``\\{a, b, c\\}`` too); a frame label as in the book, ``ω^(1)_3`` or
``R^{(1)}_{32}``, is part of the name (``omega1_3``, ``R1_32``); a transpose is ``Aᵀ``, ``A^T``, ``A^{T}`` or ``transpose(A)`` (``^T`` is a power
only when ``T`` is one of the exercise's names and the base is a scalar).  An answer wrapped in
``$…$``, ``$$…$$``, ``\\(…\\)`` or ``\\[…\\]`` is unwrapped (positions stay those of the typed
text); inside, ``\\frac{a}{b}``, ``\\sqrt{x}``, ``\\left( … \\right)``, ``\\cdot``, ``\\times`` and
the spacing commands ``\\, \\; \\! \\:`` are read.  A name such as ``dphi`` for a rate is refused
with the rate's real name ("write it as ``phi_dot`` or φ̇").

Unicode: Greek letters stand for their names (``θ`` is ``theta``, ``ω`` is ``omega``, ``π`` is
``pi``), a combining dot or diaeresis above a name adds ``_dot``/``_ddot`` (``θ̇`` is
``theta_dot``), subscript digits add ``_1`` (``θ₁`` is ``theta_1``), ``x²`` is ``x^2``, ``−`` is
``-``, ``·`` is ``*``.  A LaTeX-style backslash is dropped (``\\theta``, ``\\sin``), and ``\\cdot``
is ``*``.  Any other character is rejected with its code point.

Rejected, each with an :class:`AnswerError` that names the problem and its character position:
unknown names (with a suggestion), ``.`` outside numbers (attribute access), names with ``__``,
Python keywords, quotes, answers longer than ``max_length``, too many tokens, nesting deeper than
``max_depth``, power towers (an exponent that contains a power), constant exponents above
``max_exponent``, numbers with too many digits or beyond ``max_magnitude``, division by zero,
functions of matrices and shape mismatches.

Examples
--------
>>> import sympy as sp
>>> theta, m, l = sp.symbols("theta m l", real=True)
>>> names = {"theta": theta, "m": m, "l": l}
>>> parse_answer("m*l^2 θ̇", {**names, "theta_dot": sp.Symbol("theta_dot")})
l**2*m*theta_dot
>>> parse_answer("[[cos(θ), -sin(θ)], [sin(θ), cos(θ)]]", names)
Matrix([
[cos(theta), -sin(theta)],
[sin(theta),  cos(theta)]])
>>> parse_answer("2 m l sin(theta)", names)
2*l*m*sin(theta)
>>> parse_answer("m*l*sin(thetta)", names)
Traceback (most recent call last):
    ...
mfm_sym.exercises.safe_parse.AnswerError: unknown name 'thetta' (did you mean 'theta'?) at character 9
>>> parse_answer("x.__class__", {"x": sp.Symbol("x")})
Traceback (most recent call last):
    ...
mfm_sym.exercises.safe_parse.AnswerError: '.' is allowed only inside a number such as 0.5 ... at character 2
"""

from __future__ import annotations

import math
import re
import string
import unicodedata
from dataclasses import asdict, dataclass
from typing import Callable, Iterable, Mapping, Sequence, Union

import sympy as sp
from sympy.core.function import AppliedUndef

__all__ = [
    "AnswerError",
    "Limits",
    "DEFAULT_LIMITS",
    "DEFAULT_FUNCTIONS",
    "FUNCTION_ALIASES",
    "DEFAULT_CONSTANTS",
    "GREEK_LETTERS",
    "PYTHON_KEYWORDS",
    "ERROR_CODES",
    "Vocabulary",
    "canonical_name",
    "display_name",
    "spellings",
    "equivalent_names",
    "unwrap_latex",
    "free_quantities",
    "parse_answer",
]

Answer = Union[sp.Expr, sp.ImmutableMatrix]

#: Every ``AnswerError.code`` (the browser checker uses the same codes).
ERROR_CODES = (
    "empty",
    "too_long",
    "too_many_tokens",
    "too_deep",
    "too_large",
    "bad_character",
    "not_allowed",
    "syntax",
    "missing_operator",
    "ambiguous",
    "unknown_name",
    "unknown_function",
    "not_a_function",
    "needs_parentheses",
    "wrong_arity",
    "power_tower",
    "exponent_too_large",
    "number_too_large",
    "out_of_range",
    "undefined",
    "shape",
)


class AnswerError(ValueError):
    """A typed answer that cannot be accepted: ``code`` (one of :data:`ERROR_CODES`), a message,
    and the 0-based character ``position`` where the problem starts (``None`` when the answer
    was a sympy object).  ``str()`` gives the message with the 1-based character number."""

    def __init__(self, code: str, message: str, position: int | None = None, text: str | None = None):
        assert code in ERROR_CODES, code
        self.code = code
        self.message = message
        self.position = position
        self.text = text
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.position is None:
            return self.message
        return f"{self.message} at character {self.position + 1}"

    def pointer(self) -> str:
        """The answer with a caret under the offending character (empty for long answers)."""
        if self.text is None or self.position is None or len(self.text) > 200 or "\n" in self.text:
            return ""
        return f"{self.text}\n{' ' * self.position}^"


@dataclass(frozen=True)
class Limits:
    """Bounds that keep parsing (and later checking) fast whatever the student types.

    They count characters, tokens and nodes, never seconds: the same text gets the same verdict on
    any machine, however loaded, and in the browser."""

    max_length: int = 2000  #: characters (code points)
    max_tokens: int = 1000
    max_depth: int = 50  #: nesting of parentheses, brackets, calls, unary signs and exponents
    max_exponent: float = 100.0  #: largest |constant exponent|
    max_digits: int = 40  #: digits in one number literal
    max_literal_exponent: int = 300  #: largest |n| in a literal such as 1e-n
    max_magnitude: float = 1e300  #: largest |value| of a constant part of the answer
    max_size: int = 20000  #: estimated size of the expression (nodes), matrix products included
    max_matrix_dim: int = 20  #: rows and columns of a matrix

    def as_dict(self) -> dict:
        return asdict(self)


DEFAULT_LIMITS = Limits()


class _Undefined(ArithmeticError):
    """A constant part of the answer has no real value (division by zero, log of 0, …)."""


def _finite_or_inf(fn: Callable[[float], float]) -> Callable[[float], float]:
    def wrapped(x: float) -> float:
        try:
            return fn(x)
        except OverflowError:
            return math.inf

    return wrapped


def _domain(fn: Callable[[float], float], ok: Callable[[float], bool]) -> Callable[[float], float]:
    def wrapped(x: float) -> float:
        if not ok(x):
            raise _Undefined
        return fn(x)

    return wrapped


def _reciprocal_of(fn: Callable[[float], float]) -> Callable[[float], float]:
    def wrapped(x: float) -> float:
        v = fn(x)
        if v == 0:
            raise _Undefined
        return 1.0 / v

    return wrapped


def _atan2(y: float, x: float) -> float:
    if x == 0 and y == 0:
        raise _Undefined
    return math.atan2(y, x)


@dataclass(frozen=True)
class _FunctionSpec:
    sympy_function: Callable
    arity: int
    approx: Callable  # float implementation used on constant arguments (same as the browser's)
    # sympy's search for special values of trigonometric functions (sin(5π/12) = …) takes up to
    # 0.2 s a call, so they are evaluated only at integers (sin(0) = 0); numbers need no more
    evaluate: bool = False

    def build(self, *args: sp.Expr, as_typed: bool) -> sp.Expr:
        """The call; ``as_typed`` evaluates it only at numbers (``exp log sqrt abs``) or integers."""
        if self.evaluate and not as_typed:
            return self.sympy_function(*args)
        numbers = sp.Number if self.evaluate else sp.Integer
        return self.sympy_function(*args, evaluate=all(isinstance(a, numbers) for a in args))


_FUNCTIONS: dict[str, _FunctionSpec] = {
    "sin": _FunctionSpec(sp.sin, 1, math.sin),
    "cos": _FunctionSpec(sp.cos, 1, math.cos),
    "tan": _FunctionSpec(sp.tan, 1, math.tan),
    "cot": _FunctionSpec(sp.cot, 1, _reciprocal_of(math.tan)),
    "sec": _FunctionSpec(sp.sec, 1, _reciprocal_of(math.cos)),
    "csc": _FunctionSpec(sp.csc, 1, _reciprocal_of(math.sin)),
    "asin": _FunctionSpec(sp.asin, 1, _domain(math.asin, lambda x: -1 <= x <= 1)),
    "acos": _FunctionSpec(sp.acos, 1, _domain(math.acos, lambda x: -1 <= x <= 1)),
    "atan": _FunctionSpec(sp.atan, 1, math.atan),
    "atan2": _FunctionSpec(sp.atan2, 2, _atan2),
    "sinh": _FunctionSpec(sp.sinh, 1, _finite_or_inf(math.sinh)),
    "cosh": _FunctionSpec(sp.cosh, 1, _finite_or_inf(math.cosh)),
    "tanh": _FunctionSpec(sp.tanh, 1, math.tanh),
    "exp": _FunctionSpec(sp.exp, 1, _finite_or_inf(math.exp), evaluate=True),
    "log": _FunctionSpec(sp.log, 1, _domain(math.log, lambda x: x > 0), evaluate=True),
    "sqrt": _FunctionSpec(sp.sqrt, 1, _domain(math.sqrt, lambda x: x >= 0), evaluate=True),
    "abs": _FunctionSpec(sp.Abs, 1, abs, evaluate=True),
}

#: The functions a student may call unless the exercise narrows them.
DEFAULT_FUNCTIONS: tuple[str, ...] = tuple(_FUNCTIONS)
#: Other spellings accepted for the same functions.
FUNCTION_ALIASES: dict[str, str] = {"ln": "log", "arcsin": "asin", "arccos": "acos", "arctan": "atan"}
#: Named constants known unless the exercise passes its own ``constants``.
DEFAULT_CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi}

#: Greek letters read as their names (capitals that look like Latin letters are left out).
GREEK_LETTERS: dict[str, str] = {
    "α": "alpha",
    "β": "beta",
    "γ": "gamma",
    "δ": "delta",
    "ε": "epsilon",
    "ϵ": "epsilon",
    "ζ": "zeta",
    "η": "eta",
    "θ": "theta",
    "ϑ": "theta",
    "ι": "iota",
    "κ": "kappa",
    "λ": "lambda",
    "μ": "mu",
    "µ": "mu",
    "ν": "nu",
    "ξ": "xi",
    "π": "pi",
    "ρ": "rho",
    "ϱ": "rho",
    "σ": "sigma",
    "ς": "sigma",
    "τ": "tau",
    "υ": "upsilon",
    "φ": "phi",
    "ϕ": "phi",
    "χ": "chi",
    "ψ": "psi",
    "ω": "omega",
    "Γ": "Gamma",
    "Δ": "Delta",
    "Θ": "Theta",
    "Λ": "Lambda",
    "Ξ": "Xi",
    "Π": "Pi",
    "Σ": "Sigma",
    "Φ": "Phi",
    "Ψ": "Psi",
    "Ω": "Omega",
}

#: Python's keywords: typed as a name (and not allowed by the exercise) they are refused outright.
PYTHON_KEYWORDS = frozenset(
    "False None True and as assert async await break class continue def del elif else except "
    "finally for from global if import in is lambda nonlocal not or pass raise return try while "
    "with yield".split()
)

_DIGITS = frozenset(string.digits)
_ASCII_LETTERS = frozenset(string.ascii_letters)
_NAME_START = frozenset(string.ascii_letters + "_")
_NAME_CHARS = frozenset(string.ascii_letters + string.digits + "_")
_WHITESPACE = frozenset(" \t\n\r\u00a0")
_OPERATORS = {
    "+": "+",
    "-": "-",
    "*": "*",
    "/": "/",
    "^": "^",
    "\u2212": "-",
    "\u2013": "-",
    "\u00b7": "*",
    "\u22c5": "*",
}
_PUNCTUATION = frozenset("()[],{}")
_TRANSPOSE = "\u1d40"  # ᵀ
# LaTeX spacing commands (\, \; \! \: and "\ ") and sizing words before a delimiter are read as space
_LATEX_SPACES = frozenset(",;!: ")
_LATEX_SIZES = ("left", "right", "big", "Big", "bigg", "Bigg")
_LATEX_OPERATORS = {"\\cdot": "*", "\\times": "*"}
_LATEX_WRAPPERS = (("$$", "$$"), ("\\[", "\\]"), ("\\(", "\\)"), ("$", "$"))
_BRACKETS = {"(": ")", "[": "]", "{": "}"}
_SUPERSCRIPTS = {"\u00b9": "1", "\u00b2": "2", "\u00b3": "3"}
_SUBSCRIPTS = {chr(0x2080 + d): str(d) for d in range(10)}
_COMBINING = {"\u0307": "_dot", "\u0308": "_ddot"}
_DOTTED_LETTERS = {"\u1e8b": "x_dot", "\u1e8d": "x_ddot", "\u1e8f": "y_dot", "\u017c": "z_dot", "\u1e59": "r_dot"}
_QUOTES = frozenset("'\"`\u2018\u2019\u201c\u201d")
_CHARACTER_HINTS = {
    "=": "an answer is an expression: leave out '=' and what stands before it",
    "\u00d7": "use * to multiply",
    "\u00f7": "use / to divide",
    "!": "factorials are not supported",
    "\\": "a backslash may only start a name such as \\theta",
}

_MAX_SUGGESTED_LENGTH = 40  # no suggestions for longer names
_BINDING = {"+": 10, "-": 10, "*": 20, "/": 20, "^": 40}
_UNARY_BINDING = 30
_MUL_BINDING = 20


@dataclass(frozen=True)
class _Token:
    kind: str  # "num" | "name" | "op" | "(" | ")" | "[" | "]" | "," | "end"
    text: str  # canonical text: operator, canonical name, number literal
    pos: int
    raw: str  # as typed
    spaced: bool = False  # whitespace right before it


def _character_error(ch: str, pos: int) -> AnswerError:
    hint = _CHARACTER_HINTS.get(ch)
    code_point = f"U+{ord(ch):04X}"
    if hint:
        return AnswerError("bad_character", f"character '{ch}' is not allowed: {hint}", pos)
    name = unicodedata.name(ch, "")
    label = f"{code_point} {name}" if name else code_point
    if ch.isprintable() and not ch.isspace():
        return AnswerError("bad_character", f"character '{ch}' ({label}) is not allowed", pos)
    return AnswerError("bad_character", f"invisible or control character {label} is not allowed", pos)


def _tokenize(text: str, limits: Limits) -> list[_Token]:
    n = len(text)
    if n > limits.max_length:
        raise AnswerError(
            "too_long", f"the answer is too long ({n} characters, at most {limits.max_length})", limits.max_length
        )
    text = unwrap_latex(text)
    tokens: list[_Token] = []

    def push(token: _Token) -> None:
        if len(tokens) >= limits.max_tokens:
            raise AnswerError(
                "too_many_tokens", f"the answer has too many parts (at most {limits.max_tokens})", token.pos
            )
        if token.pos > 0 and text[token.pos - 1] in _WHITESPACE:
            token = _Token(token.kind, token.text, token.pos, token.raw, True)
        tokens.append(token)

    i = 0
    while i < n:
        ch = text[i]
        nxt = text[i + 1] if i + 1 < n else ""
        if ch in _WHITESPACE:
            i += 1
        elif ch == "\\" and nxt in _LATEX_SPACES and nxt:
            i += 2
        elif ch == "\\" and nxt in ("{", "}"):  # LaTeX's \{ a, b \} is the book's column
            push(_Token(nxt, nxt, i, ch + nxt))
            i += 2
        elif ch == "\\" and _latex_size_at(text, i):
            i += 1 + _latex_size_at(text, i)
        elif ch == _TRANSPOSE:
            push(_Token("T", "T", i, ch))
            i += 1
        elif ch in _DIGITS or (ch == "." and nxt in _DIGITS):
            j = _scan_number(text, i, limits)
            push(_Token("num", text[i:j], i, text[i:j]))
            i = j
        elif (
            ch in _NAME_START or ch in GREEK_LETTERS or ch in _DOTTED_LETTERS or (ch == "\\" and nxt in _ASCII_LETTERS)
        ):
            j, name = _scan_name(text, i)
            raw = text[i:j]
            if raw in _LATEX_OPERATORS:
                push(_Token("op", _LATEX_OPERATORS[raw], i, raw))
            else:
                if "__" in name:
                    raise AnswerError("not_allowed", f"names containing '__' are not allowed ('{raw}')", i)
                push(_Token("name", name, i, raw))
            i = j
        elif ch == "*" and nxt == "*":
            push(_Token("op", "^", i, "**"))
            i += 2
        elif ch in _OPERATORS:
            push(_Token("op", _OPERATORS[ch], i, ch))
            i += 1
        elif ch in _PUNCTUATION:
            push(_Token(ch, ch, i, ch))
            i += 1
        elif ch in _SUPERSCRIPTS:
            push(_Token("op", "^", i, ch))
            push(_Token("num", _SUPERSCRIPTS[ch], i, ch))
            i += 1
        elif ch == ".":
            raise AnswerError(
                "not_allowed", "'.' is allowed only inside a number such as 0.5 (there is no attribute access)", i
            )
        elif ch in _QUOTES:
            if ch in "'\u2019" and tokens and tokens[-1].kind == "name" and tokens[-1].pos + len(tokens[-1].raw) == i:
                raise AnswerError(
                    "not_allowed", f"primes are not supported: write a rate as a name such as {tokens[-1].raw}_dot", i
                )
            raise AnswerError("not_allowed", "quotes are not allowed: an answer contains no strings", i)
        elif ch in _COMBINING or ch in _SUBSCRIPTS:
            raise AnswerError("bad_character", f"character U+{ord(ch):04X} may only follow a letter of a name", i)
        else:
            raise _character_error(ch, i)
    tokens.append(_Token("end", "", n, ""))
    return tokens


def _scan_number(text: str, i: int, limits: Limits) -> int:
    n = len(text)
    j = i
    while j < n and text[j] in _DIGITS:
        j += 1
    digits = j - i
    if j < n and text[j] == ".":
        if j + 1 < n and text[j + 1] in _DIGITS:
            j += 1
            while j < n and text[j] in _DIGITS:
                j += 1
                digits += 1
        else:
            raise AnswerError("syntax", "a decimal point must be followed by digits", j)
    if digits > limits.max_digits:
        raise AnswerError("number_too_large", f"a number may have at most {limits.max_digits} digits", i)
    if j < n and text[j] in "eE":
        k = j + 1
        if k < n and text[k] in "+-":
            k += 1
        if k < n and text[k] in _DIGITS:
            start = k
            while k < n and text[k] in _DIGITS:
                k += 1
            exponent_digits = text[start:k].lstrip("0")
            if len(exponent_digits) > 6 or int(exponent_digits or "0") > limits.max_literal_exponent:
                raise AnswerError(
                    "number_too_large",
                    f"the power of ten in a number may be at most {limits.max_literal_exponent}",
                    i,
                )
            j = k
    return j


def unwrap_latex(text: str) -> str:
    """``text`` with LaTeX math delimiters around the whole answer (``$$…$$``, ``$…$``, ``\\(…\\)``,
    ``\\[…\\]``) replaced by spaces, so that character positions stay those of the typed text.

    >>> unwrap_latex("$$J_2 + m_2$$")
    '  J_2 + m_2  '
    """
    stripped = text.strip()
    for opening, closing in _LATEX_WRAPPERS:
        if len(stripped) >= len(opening) + len(closing) and stripped.startswith(opening) and stripped.endswith(closing):
            start = text.index(opening)
            end = text.rindex(closing)
            if end < start + len(opening):
                continue
            return (text[:start] + " " * len(opening) + text[start + len(opening) : end] + " " * len(closing)
                    + text[end + len(closing) :])
    return text


def _latex_size_at(text: str, i: int) -> int:
    """The length of a sizing word such as ``left`` after the backslash at ``i`` when a
    delimiter follows (``\\left(``), else 0."""
    for word in _LATEX_SIZES:
        end = i + 1 + len(word)
        if text.startswith(word, i + 1) and end < len(text) and (text[end] in "()[]|." or text.startswith(("\\{", "\\}"), end)):
            return len(word)
    return 0


def _latex_accent(text: str, i: int) -> tuple[int, str] | None:
    """``\\dot{\\theta}`` or ``\\dot\\theta`` (also ``\\ddot``) at ``i``: (end, name with ``_dot``)."""
    for word, suffix in (("ddot", "_ddot"), ("dot", "_dot")):
        k = i + 1 + len(word)
        if not text.startswith(word, i + 1) or k >= len(text):
            continue
        braced = text[k] == "{"
        start = k + 1 if braced else k
        if start >= len(text) or not (text[start] in _NAME_START or text[start] in GREEK_LETTERS or text[start] == "\\"):
            return None
        end, inner = _scan_name(text, start, accents=False)
        if braced:
            if end >= len(text) or text[end] != "}":
                return None
            end += 1
        return end, inner + suffix
    return None


def _brace_subscript(text: str, j: int) -> int:
    """At ``_{…}`` (LaTeX subscript braces around letters and digits): the index after ``}``, else 0."""
    if not text.startswith("_{", j):
        return 0
    k = j + 2
    while k < len(text) and text[k] in _NAME_CHARS and text[k] != "_":
        k += 1
    return k + 1 if k > j + 2 and k < len(text) and text[k] == "}" else 0


def _frame_label(text: str, j: int) -> tuple[int, str] | None:
    """At ``^(1)_`` or ``^{(1)}_`` after a name (the book's frame label, as in ω^(1)_3 or
    R^(1)_32): the index of the ``_`` and the label's digits, else None."""
    for opening, closing in (("^(", ")_"), ("^{(", ")}_")):
        if text.startswith(opening, j):
            k = j + len(opening)
            start = k
            while k < len(text) and text[k] in _DIGITS:
                k += 1
            if k > start and text.startswith(closing, k):
                return k + len(closing) - 1, text[start:k]
    return None


def _scan_name(text: str, i: int, accents: bool = True) -> tuple[int, str]:
    n = len(text)
    parts: list[str] = []
    j = i + 1 if text[i] == "\\" else i
    accent = _latex_accent(text, i) if accents and text[i] == "\\" else None
    if accent is not None:
        j, first = accent
        parts.append(first)
    previous_was_subscript = False
    while j < n:
        c = text[j]
        subscript = False
        end = _brace_subscript(text, j)
        if end:
            parts.append("_" + text[j + 2 : end - 1])
            j = end
            previous_was_subscript = False
            continue
        label = _frame_label(text, j) if c == "^" else None
        if label is not None:
            j, digits = label
            parts.append(digits)
            previous_was_subscript = False
            continue
        if c in _NAME_CHARS:
            parts.append(c)
        elif c in GREEK_LETTERS:
            parts.append(GREEK_LETTERS[c])
        elif c in _DOTTED_LETTERS:
            parts.append(_DOTTED_LETTERS[c])
        elif c in _COMBINING:
            parts.append(_COMBINING[c])
        elif c in _SUBSCRIPTS:
            parts.append(_SUBSCRIPTS[c] if previous_was_subscript else "_" + _SUBSCRIPTS[c])
            subscript = True
        else:
            break
        previous_was_subscript = subscript
        j += 1
    return j, "".join(parts)


def canonical_name(name: str) -> str:
    """The name a typed identifier stands for (``"θ̇"`` → ``"theta_dot"``); ValueError if ``name``
    is not a single valid name.

    >>> canonical_name("θ₁"), canonical_name("\\\\omega"), canonical_name("x_dot")
    ('theta_1', 'omega', 'x_dot')
    """
    try:
        tokens = _tokenize(name, DEFAULT_LIMITS)
    except AnswerError as err:
        raise ValueError(f"{name!r} is not a valid name: {err}") from None
    if len(tokens) != 2 or tokens[0].kind != "name" or tokens[0].raw != name.strip():
        raise ValueError(f"{name!r} is not a valid name (letters, digits and '_', starting with a letter)")
    return tokens[0].text


def _quantity_name(quantity: sp.Basic) -> str:
    if isinstance(quantity, sp.Symbol):
        return quantity.name
    if isinstance(quantity, AppliedUndef):
        return quantity.func.__name__
    if isinstance(quantity, sp.Derivative) and isinstance(quantity.expr, AppliedUndef):
        return quantity.expr.func.__name__ + "_" + "d" * quantity.derivative_count + "ot"
    raise ValueError(f"cannot name {quantity!r}: pass a mapping name -> quantity")


def free_quantities(expr: sp.Basic) -> set[sp.Basic]:
    """The symbols, undefined functions θ(t) and their derivatives θ'(t) that ``expr`` depends on
    (a function's argument t counts only where it appears outside those).

    >>> import sympy as sp
    >>> t, m = sp.symbols("t m")
    >>> q = sp.Function("q")(t)
    >>> sorted(map(str, free_quantities(m * q.diff(t) + q)))
    ['Derivative(q(t), t)', 'm', 'q(t)']
    """
    derivatives = {d for d in expr.atoms(sp.Derivative) if isinstance(d.expr, AppliedUndef)}
    functions = expr.atoms(AppliedUndef)
    if not derivatives and not functions:
        return set(expr.free_symbols)
    rest = expr.xreplace({d: sp.Dummy() for d in derivatives})
    functions = rest.atoms(AppliedUndef)
    rest = rest.xreplace({f: sp.Dummy() for f in functions})
    return derivatives | functions | {s for s in rest.free_symbols if not isinstance(s, sp.Dummy)}


def _check_quantity(name: str, quantity: object) -> None:
    ok = isinstance(quantity, (sp.Symbol, AppliedUndef)) or (
        isinstance(quantity, sp.Derivative) and isinstance(quantity.expr, AppliedUndef)
    )
    if not ok:
        raise ValueError(
            f"the name {name!r} must stand for a sympy Symbol, an undefined function such as theta(t) "
            f"or its derivative, not {quantity!r}"
        )


@dataclass(frozen=True)
class Vocabulary:
    """The names an exercise allows: symbols (canonical name → quantity; several names may stand
    for one quantity), function names, constants, and the limits.  Build it with :meth:`build`."""

    symbols: Mapping[str, sp.Basic]
    functions: frozenset[str]
    constants: Mapping[str, sp.Expr]
    limits: Limits = DEFAULT_LIMITS

    @classmethod
    def build(
        cls,
        symbols: "Vocabulary | Mapping[str, sp.Basic] | Iterable[sp.Basic]",
        functions: Iterable[str] | None = None,
        constants: Mapping[str, sp.Expr] | None = None,
        limits: Limits | None = None,
    ) -> "Vocabulary":
        """Validate and canonicalise the allowed names (ValueError names the bad one).

        ``symbols`` is a mapping such as ``{"theta": θ, "θ": θ, "theta_dot": θ̇}`` or an iterable
        of quantities (each is then known by its own name: ``theta``, ``theta_dot`` for
        ``Derivative(theta(t), t)``).
        """
        if isinstance(symbols, Vocabulary):
            if functions is None and constants is None and limits is None:
                return symbols
            return cls.build(
                symbols.symbols,
                symbols.functions if functions is None else functions,
                symbols.constants if constants is None else constants,
                symbols.limits if limits is None else limits,
            )
        items = symbols.items() if isinstance(symbols, Mapping) else [(_quantity_name(q), q) for q in symbols]
        canonical: dict[str, sp.Basic] = {}
        for raw_name, quantity in items:
            if not isinstance(raw_name, str):
                raise ValueError(f"symbol names must be strings, got {raw_name!r}")
            name = canonical_name(raw_name)
            _check_quantity(raw_name, quantity)
            if name in canonical and canonical[name] != quantity:
                raise ValueError(f"the name {raw_name!r} stands for both {canonical[name]} and {quantity}")
            canonical[name] = quantity
        if functions is None:
            function_set = frozenset(DEFAULT_FUNCTIONS)
        else:
            if isinstance(functions, str):
                raise ValueError("functions must be a collection of names, not one string")
            function_set = frozenset(FUNCTION_ALIASES.get(f, f) for f in functions)
            unknown = sorted(function_set - set(_FUNCTIONS))
            if unknown:
                raise ValueError(f"unknown functions {unknown}; choose from {sorted(_FUNCTIONS)}")
        constant_map: dict[str, sp.Expr] = {}
        for raw_name, value in (DEFAULT_CONSTANTS if constants is None else constants).items():
            name = canonical_name(raw_name)
            if not isinstance(value, sp.Expr) or not value.is_number or value.is_real is not True:
                raise ValueError(f"the constant {raw_name!r} must be a real sympy number, got {value!r}")
            constant_map[name] = value
        function_names = function_set | {a for a, f in FUNCTION_ALIASES.items() if f in function_set}
        for name in canonical:
            if name in constant_map or name in function_names:
                raise ValueError(f"the name {name!r} is already a function or a constant")
        return cls(canonical, function_set, constant_map, limits or DEFAULT_LIMITS)

    @property
    def quantities(self) -> tuple[sp.Basic, ...]:
        """The distinct quantities, in the order their first name was given."""
        return tuple(dict.fromkeys(self.symbols.values()))

    def name_of(self, quantity: sp.Basic) -> str:
        """The first name given for ``quantity``."""
        for name, q in self.symbols.items():
            if q == quantity:
                return name
        raise KeyError(quantity)

    def resolve_function(self, name: str) -> str | None:
        name = FUNCTION_ALIASES.get(name, name)
        return name if name in self.functions else None


def _edit_distance(a: str, b: str) -> int:
    previous = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        current = [i]
        for j, cb in enumerate(b, 1):
            current.append(min(previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (ca != cb)))
        previous = current
    return previous[-1]


def _split_into_names(name: str, names: Sequence[str], parts_left: int = 3) -> list[str] | None:
    """``"ml"`` → ``["m", "l"]`` when both are allowed (at most three parts, longest first)."""
    if name in names:
        return [name]
    if parts_left <= 1:
        return None
    for candidate in sorted((c for c in names if name.startswith(c) and c != name), key=lambda c: (-len(c), c)):
        rest = _split_into_names(name[len(candidate) :], names, parts_left - 1)
        if rest:
            return [candidate, *rest]
    return None


_NAME_PARTS = r"^([A-Za-z]+?)(?:_?([0-9]+))?(_dot|_ddot)?(?:_([0-9]+))?$"


def _name_parts(name: str) -> tuple[str, str, str] | None:
    """(head, subscript digits, ``""``/``"_dot"``/``"_ddot"``) of names such as ``theta1_dot``,
    ``theta_dot_1``, ``J_2``, ``x_ddot``; None for other names (``R1_32``)."""
    match = re.match(_NAME_PARTS, name)
    if not match or (match.group(2) and match.group(4)):
        return None
    head, digits, dot, late = match.groups()
    return head, digits or late or "", dot or ""


_GREEK_OF_NAME = {v: k for k, v in reversed(list(GREEK_LETTERS.items()))}
_SUBSCRIPT_OF = {d: s for s, d in _SUBSCRIPTS.items()}


def display_name(name: str) -> str:
    """How a name is shown (typed this way it is the same name): ``theta1_dot`` → ``θ̇₁``,
    ``J2`` → ``J₂``, ``x_ddot`` → ``ẍ``; names of other forms are returned as they are.

    >>> display_name("theta1_dot"), display_name("J_2"), display_name("phi_ddot"), display_name("R1_32")
    ('θ̇₁', 'J₂', 'φ̈', 'R1_32')
    """
    parts = _name_parts(name)
    if parts is None:
        return name
    head, digits, dot = parts
    text = _GREEK_OF_NAME.get(head, head) + {"": "", "_dot": "\u0307", "_ddot": "\u0308"}[dot]
    return text + "".join(_SUBSCRIPT_OF[d] for d in digits)


def spellings(name: str) -> list[str]:
    """Every documented way to type the name ``name``: as given, with ``_`` before its subscript,
    with Unicode subscripts and letters, the displayed form (:func:`display_name`) and LaTeX
    (``\\theta_{1}``, ``\\dot{\\theta}_1``).  Each reads as one of :func:`equivalent_names`.

    >>> spellings("J2")
    ['J2', 'J_2', 'J₂', 'J_{2}']
    >>> spellings("theta1_dot")[:4]
    ['theta1_dot', 'theta_1_dot', 'theta_dot_1', 'θ̇₁']
    """
    parts = _name_parts(name)
    out = [name]
    if parts is not None:
        head, digits, dot = parts
        greek = _GREEK_OF_NAME.get(head)
        latex_head = f"\\{head}" if greek else head
        sub = f"_{digits}" if digits else ""
        if digits:
            out += [f"{head}{digits}{dot}", f"{head}_{digits}{dot}"]
        if digits and dot:
            out += [f"{head}{dot}_{digits}"]
        out += [display_name(name)]
        if digits:  # the displayed form with plain digits: θ̇1, J2
            out += [display_name(name)[: -len(digits)] + digits]
        if greek:
            out += [f"{greek}{sub}{dot}"]
        if dot:
            accent = dot[1:]
            out += [f"\\{accent}{{{latex_head}}}{sub}", f"\\{accent}{latex_head}" + (f"_{{{digits}}}" if digits else "")]
        else:
            out += [f"{latex_head}_{{{digits}}}" if digits else latex_head]
    return list(dict.fromkeys(out))


def equivalent_names(name: str) -> list[str]:
    """The canonical names that :func:`spellings` of ``name`` read as (``J2``: ``J2``, ``J_2``;
    ``theta1_dot``: also ``theta_1_dot`` and ``theta_dot_1``)."""
    return list(dict.fromkeys(canonical_name(s) for s in spellings(name)))


def _rate_suggestion(name: str, vocabulary: Vocabulary) -> str:
    """``dphi`` or ``dq2`` for a rate: name the rate's real spellings."""
    for prefix, dot in (("dd", "_ddot"), ("d", "_dot")):
        if not name.startswith(prefix) or len(name) == len(prefix):
            continue
        for candidate in equivalent_names(name[len(prefix):] + dot) if _name_parts(name[len(prefix):]) else ():
            if candidate in vocabulary.symbols:
                real = vocabulary.name_of(vocabulary.symbols[candidate])
                return f" (a rate has its own name: write it as {real} or {display_name(real)})"
    return ""


def _suggestion(name: str, vocabulary: Vocabulary) -> str:
    if len(name) > _MAX_SUGGESTED_LENGTH:
        return ""
    rate = _rate_suggestion(name, vocabulary)
    if rate:
        return rate
    value_names = sorted([*vocabulary.symbols, *vocabulary.constants])
    split = _split_into_names(name, value_names)
    if split and len(split) > 1:
        return f" (did you mean {'*'.join(split)}?)"
    candidates = sorted([*value_names, *vocabulary.functions])
    best = None
    for candidate in candidates:
        d = _edit_distance(name, candidate)
        if d <= 2 and d < len(name) and (best is None or d < best[0]):
            best = (d, candidate)
    if best:
        return f" (did you mean '{best[1]}'?)"
    return " (Euler's number is written exp(1))" if name in ("e", "E") else ""


@dataclass
class _Node:
    built: object  # a sympy expression, or a list of rows of sympy expressions for a matrix
    shape: tuple[int, int] | None  # None for a scalar
    size: int
    const: bool  # no symbol in it
    approx: float | None  # its float value when const and scalar (checked like the browser does)
    has_pow: bool
    # A chain a + b - c … (or a * b / c …) is built as one sympy Add (Mul) when first needed:
    # adding terms one by one would cost time quadratic in their number.
    chain: str | None = None  # "add" or "mul"
    operands: list | None = None

    as_typed: bool = True  # build the chain unevaluated (see :func:`parse_answer`)

    @property
    def expr(self):
        if self.operands is not None:
            self.built = _chain(self.chain, self.operands, self.as_typed)
            self.operands = None
        return self.built

    def extended(self, chain: str, operand: sp.Expr) -> list:
        """The operands of this node's chain (taken over: this node is used up) plus one more."""
        if self.chain == chain and self.operands is not None:
            operands, self.operands = self.operands, None
        else:
            operands = [self.expr]
        operands.append(operand)
        return operands


def _chain(kind: str, operands: Sequence[sp.Expr], as_typed: bool) -> sp.Expr:
    """One sympy Add or Mul of ``operands``; as typed it is left unevaluated unless all are numbers."""
    evaluate = not as_typed or all(isinstance(e, sp.Number) for e in operands)
    return (sp.Add if kind == "add" else sp.Mul)(*operands, evaluate=evaluate)


def _shape_text(shape: tuple[int, int] | None) -> str:
    return "a scalar" if shape is None else f"a {shape[0]}×{shape[1]} matrix"


_BIG_EXACT = 10**15


def _tame(expr: sp.Expr) -> sp.Expr:
    """Huge exact rationals become 30-digit floats before roots and functions (sympy would try to
    factor them)."""
    if isinstance(expr, sp.Rational) and (abs(expr.p) > _BIG_EXACT or expr.q > _BIG_EXACT):
        return sp.Float(expr, 30)
    return expr


class _Parser:
    def __init__(self, text: str, vocabulary: Vocabulary, as_typed: bool):
        self.text = text
        self.vocabulary = vocabulary
        self.limits = vocabulary.limits
        self.as_typed = as_typed
        self.tokens = _tokenize(text, self.limits)
        self.index = 0

    # -- sympy objects, as typed or evaluated ------------------------------------------------------
    # As typed, only numbers are combined (exact rationals, bounded by the limits on digits).
    def add(self, terms: Sequence[sp.Expr]) -> sp.Expr:
        return _chain("add", terms, self.as_typed)

    def mul(self, factors: Sequence[sp.Expr]) -> sp.Expr:
        return _chain("mul", factors, self.as_typed)

    def neg(self, e: sp.Expr) -> sp.Expr:
        return -e if isinstance(e, sp.Number) or not self.as_typed else sp.Mul(-1, e, evaluate=False)

    def pow(self, base: sp.Expr, exponent: sp.Expr) -> sp.Expr:
        numbers = isinstance(base, sp.Number) and isinstance(exponent, sp.Number)
        return sp.Pow(base, exponent, evaluate=numbers or not self.as_typed)

    def div(self, numerator: sp.Expr, denominator: sp.Expr) -> sp.Expr:
        return self.mul([numerator, self.pow(denominator, sp.Integer(-1))])

    # -- token helpers -------------------------------------------------------------------------
    def peek(self) -> _Token:
        return self.tokens[self.index]

    def previous(self) -> _Token:
        return self.tokens[self.index - 1]

    def advance(self) -> _Token:
        token = self.tokens[self.index]
        if token.kind != "end":
            self.index += 1
        return token

    def error(self, code: str, message: str, position: int) -> AnswerError:
        return AnswerError(code, message, position, self.text)

    def unexpected(self, token: _Token) -> AnswerError:
        if token.kind == "end":
            return self.error("syntax", "the answer ends too early", token.pos)
        return self.error("syntax", f"unexpected '{token.raw}'", token.pos)

    # -- grammar -------------------------------------------------------------------------------
    def parse(self) -> _Node:
        if self.peek().kind == "end":
            raise self.error("empty", "the answer is empty", 0)
        node = self.expression(0, 0)
        token = self.peek()
        if token.kind != "end":
            if token.kind in (")", "]", "}"):
                raise self.error("syntax", f"unmatched '{token.raw}'", token.pos)
            raise self.unexpected(token)
        return node

    def transpose_follows(self, left: _Node) -> int:
        """How many tokens make a transpose after ``left`` at the current ``^``: ``^T`` and
        ``^{T}`` are a transpose when ``left`` is a matrix or ``T`` is not one of the names."""
        tokens, k = self.tokens, self.index
        if tokens[k + 1].kind == "name" and tokens[k + 1].raw == "T" and tokens[k + 2].kind != "(":
            n = 2
        elif tokens[k + 1].kind == "{" and tokens[k + 2].raw == "T" and tokens[k + 3].kind == "}":
            n = 4
        else:
            return 0
        return n if left.shape or "T" not in self.vocabulary.symbols else 0

    def expression(self, min_binding: int, depth: int) -> _Node:
        if depth > self.limits.max_depth:
            raise self.error(
                "too_deep", f"the answer is nested too deeply (at most {self.limits.max_depth} levels)", self.peek().pos
            )
        left = self.prefix(depth)
        last_operator = None
        while True:
            token = self.peek()
            if token.kind == "T" or (token.kind == "op" and token.text == "^" and self.transpose_follows(left)):
                if _BINDING["^"] <= min_binding:
                    break
                for _ in range(1 if token.kind == "T" else self.transpose_follows(left)):
                    self.advance()
                left = self.transpose(left, token.pos)
            elif token.kind == "op":
                binding = _BINDING[token.text]
                if binding <= min_binding:
                    break
                self.advance()
                right = self.expression(binding - 1 if token.text == "^" else binding, depth + 1)
                left = self.apply(token.text, left, right, token.pos)
                last_operator = token.text
            elif token.kind in ("name", "(", "[", "{") and self.previous().kind in ("num", "name", ")", "}", "T"):
                if _MUL_BINDING <= min_binding:
                    break
                if last_operator in ("/", "^"):
                    raise self.error(
                        "ambiguous",
                        f"ambiguous implicit multiplication after '{last_operator}': add parentheses and '*'",
                        token.pos,
                    )
                right = self.expression(_MUL_BINDING, depth + 1)
                left = self.apply("*", left, right, token.pos)
                last_operator = "*"
            elif token.kind in ("num", "name", "(", "[", "{"):
                raise self.error(
                    "missing_operator",
                    f"missing operator between '{self.previous().raw}' and '{token.raw}'",
                    token.pos,
                )
            else:
                break
        return left

    def prefix(self, depth: int) -> _Node:
        token = self.advance()
        if token.kind == "num":
            return self.number(token)
        if token.kind == "name":
            following = self.peek()
            if token.text == "frac" and token.raw == "\\frac" and following.kind == "{":
                return self.fraction(token, depth)
            if following.kind == "(" and (not following.spaced or self.vocabulary.resolve_function(token.text)):
                return self.call(token, depth)
            if following.kind == "{" and self.vocabulary.resolve_function(token.text):
                return self.call(token, depth)
            return self.name(token)
        if token.kind == "(":
            inner = self.expression(0, depth + 1)
            self.expect_closing(")", token)
            return inner
        if token.kind == "{":
            return self.braces(token, depth)
        if token.kind == "[":
            return self.matrix(token, depth)
        if token.kind == "op" and token.text in "+-":
            operand = self.expression(_UNARY_BINDING, depth + 1)
            return operand if token.text == "+" else self.negate(operand, token.pos)
        raise self.unexpected(token)

    def expect_closing(self, closing: str, opening: _Token) -> None:
        token = self.peek()
        if token.kind == closing:
            self.advance()
            return
        if token.kind == "end":
            raise self.error("syntax", f"'{opening.raw}' is never closed", opening.pos)
        raise self.unexpected(token)

    # -- atoms ---------------------------------------------------------------------------------
    def number(self, token: _Token) -> _Node:
        approx = float(token.text)
        if abs(approx) > self.limits.max_magnitude:
            raise self.error("out_of_range", "the number is too large", token.pos)
        mantissa, _, exponent = token.text.lower().partition("e")
        whole, _, fraction = mantissa.partition(".")
        value = sp.Rational(int(whole + fraction or "0"), 10 ** len(fraction))
        if exponent:
            value *= sp.Rational(10) ** int(exponent)
        return _Node(value, None, 1, True, approx, False)

    def name(self, token: _Token) -> _Node:
        vocabulary, name = self.vocabulary, token.text
        if name in vocabulary.symbols:
            return _Node(vocabulary.symbols[name], None, 1, False, None, False)
        if name in vocabulary.constants:
            value = vocabulary.constants[name]
            return _Node(value, None, 1, True, float(value), False)
        if vocabulary.resolve_function(name):
            raise self.error(
                "needs_parentheses", f"the function '{token.raw}' needs parentheses: {name}(...)", token.pos
            )
        if token.raw in PYTHON_KEYWORDS:
            raise self.error(
                "not_allowed", f"'{token.raw}' is a Python keyword and has no meaning in an answer", token.pos
            )
        raise self.error("unknown_name", f"unknown name '{token.raw}'{_suggestion(name, vocabulary)}", token.pos)

    def braces(self, opening: _Token, depth: int) -> _Node:
        """``{a, b, c}`` is the book's column {a, b, c}ᵀ; ``{a}`` groups, as in LaTeX."""
        if self.peek().kind == "}":
            raise self.error("syntax", "empty braces", self.peek().pos)
        inner = self.expression(0, depth + 1)
        if self.peek().kind != ",":
            self.expect_closing("}", opening)
            return inner
        if inner.shape:
            raise self.error("shape", "column entries must be scalars, not matrices", opening.pos + 1)
        self.advance()
        rest = self.entries(opening, depth, "}")
        entries = [inner, *rest]
        return _Node([[e.expr] for e in entries], (len(entries), 1), sum(e.size for e in entries),
                     all(e.const for e in entries), None, any(e.has_pow for e in entries))

    def fraction(self, token: _Token, depth: int) -> _Node:
        """LaTeX ``\\frac{a}{b}``: a/b."""
        numerator = self.braces(self.advance(), depth + 1)
        opening = self.peek()
        if opening.kind != "{":
            raise self.error("syntax", "\\frac needs two groups: \\frac{a}{b}", token.pos)
        denominator = self.braces(self.advance(), depth + 1)
        return self.apply("/", numerator, denominator, token.pos)

    def transpose(self, node: _Node, pos: int) -> _Node:
        if not node.shape:
            return node
        rows = [list(column) for column in zip(*node.expr)]
        return _Node(rows, (node.shape[1], node.shape[0]), node.size, node.const, None, node.has_pow)

    def call(self, token: _Token, depth: int) -> _Node:
        vocabulary, name = self.vocabulary, token.text
        function = vocabulary.resolve_function(name)
        if function is None and name == "transpose" and name not in vocabulary.symbols:
            opening = self.advance()
            argument = self.expression(0, depth + 1)
            self.expect_closing(_BRACKETS[opening.kind], opening)
            return self.transpose(argument, token.pos)
        if function is None:
            if name in vocabulary.symbols or name in vocabulary.constants:
                raise self.error(
                    "not_a_function", f"'{token.raw}' is not a function: write {token.raw}*(...) to multiply", token.pos
                )
            if token.raw in PYTHON_KEYWORDS:
                raise self.error(
                    "not_allowed", f"'{token.raw}' is a Python keyword and has no meaning in an answer", token.pos
                )
            raise self.error(
                "unknown_function", f"unknown function '{token.raw}'{_suggestion(name, vocabulary)}", token.pos
            )
        spec = _FUNCTIONS[function]
        opening = self.advance()
        closing = _BRACKETS[opening.kind]
        args: list[_Node] = []
        if self.peek().kind == closing:
            raise self.error("wrong_arity", f"{name}() needs {spec.arity} argument(s)", token.pos)
        while True:
            args.append(self.expression(0, depth + 1))
            if self.peek().kind == ",":
                self.advance()
                continue
            self.expect_closing(closing, opening)
            break
        if len(args) != spec.arity:
            raise self.error("wrong_arity", f"{name}() takes {spec.arity} argument(s), got {len(args)}", token.pos)
        if any(a.shape for a in args):
            raise self.error("shape", f"{name}() cannot be applied to a matrix", token.pos)
        size = sum(a.size for a in args) + 1
        self.check_size(size, token.pos)
        const = all(a.const for a in args)
        approx = None
        if const:
            try:
                approx = spec.approx(*(a.approx for a in args))
            except (_Undefined, ValueError, ZeroDivisionError):
                raise self.error("undefined", f"{name}(...) is undefined here", token.pos) from None
            self.check_magnitude(approx, token.pos)
        expr = spec.build(*(_tame(a.expr) if const else a.expr for a in args), as_typed=self.as_typed)
        if const:
            self.check_exact(expr, token.pos)
        return _Node(expr, None, size, const, approx, any(a.has_pow for a in args))

    def matrix(self, opening: _Token, depth: int) -> _Node:
        dim = self.limits.max_matrix_dim
        if self.peek().kind == "[":
            rows: list[list[_Node]] = []
            row_starts: list[int] = []
            while True:
                row_opening = self.peek()
                if row_opening.kind != "[":
                    raise self.unexpected(row_opening)
                self.advance()
                if len(rows) >= dim:
                    raise self.error("too_large", f"a matrix may have at most {dim} rows", row_opening.pos)
                rows.append(self.entries(row_opening, depth))
                row_starts.append(row_opening.pos)
                if self.peek().kind == ",":
                    self.advance()
                    continue
                self.expect_closing("]", opening)
                break
            for k, row in enumerate(rows[1:], 2):
                if len(row) != len(rows[0]):
                    raise self.error(
                        "shape", f"row {k} has {len(row)} entries but row 1 has {len(rows[0])}", row_starts[k - 1]
                    )
        else:
            rows = [[entry] for entry in self.entries(opening, depth)]
        entries = [e for row in rows for e in row]
        return _Node(
            [[e.expr for e in row] for row in rows],
            (len(rows), len(rows[0])),
            sum(e.size for e in entries),
            all(e.const for e in entries),
            None,
            any(e.has_pow for e in entries),
        )

    def entries(self, opening: _Token, depth: int, closing: str = "]") -> list[_Node]:
        if self.peek().kind == closing:
            raise self.error("syntax", "empty brackets", self.peek().pos)
        entries: list[_Node] = []
        while True:
            start = self.peek()
            if len(entries) >= self.limits.max_matrix_dim:
                raise self.error(
                    "too_large", f"a matrix may have at most {self.limits.max_matrix_dim} columns", start.pos
                )
            entry = self.expression(0, depth + 1)
            if entry.shape:
                raise self.error("shape", "matrix entries must be scalars, not matrices", start.pos)
            entries.append(entry)
            if self.peek().kind == ",":
                self.advance()
                continue
            self.expect_closing(closing, opening)
            return entries

    # -- operations ----------------------------------------------------------------------------
    def check_size(self, size: int, pos: int) -> None:
        if size > self.limits.max_size:
            raise self.error("too_large", "the answer is too large to check (simplify it first)", pos)

    def check_magnitude(self, value: float, pos: int) -> None:
        if not math.isfinite(value) or abs(value) > self.limits.max_magnitude:
            raise self.error("out_of_range", "a number in the answer is too large", pos)

    def check_exact(self, expr: sp.Expr, pos: int) -> None:
        if expr in (sp.zoo, sp.nan, sp.oo, -sp.oo):
            raise self.error("undefined", "this part of the answer is undefined (division by zero?)", pos)

    def negate(self, node: _Node, pos: int) -> _Node:
        if node.shape:
            size = node.size + node.shape[0] * node.shape[1]
            self.check_size(size, pos)
            return _Node([[self.neg(e) for e in row] for row in node.expr], node.shape, size, node.const, None,
                         node.has_pow)
        size = node.size + 1
        self.check_size(size, pos)
        approx = -node.approx if node.const else None
        return _Node(self.neg(node.expr), None, size, node.const, approx, node.has_pow)

    def apply(self, op: str, a: _Node, b: _Node, pos: int) -> _Node:
        if op == "^":
            return self.power(a, b, pos)
        if a.shape or b.shape:
            return self.matrix_operation(op, a, b, pos)
        size = a.size + b.size + 1
        self.check_size(size, pos)
        if op == "/" and ((b.const and b.approx == 0) or b.expr == 0):
            raise self.error("undefined", "division by zero", pos)
        const = a.const and b.const
        approx = None
        if const:
            x, y = a.approx, b.approx
            approx = x + y if op == "+" else x - y if op == "-" else x * y if op == "*" else x / y
            self.check_magnitude(approx, pos)
        eb = b.expr
        chain = "add" if op in "+-" else "mul"
        operand = eb if op in "+*" else self.neg(eb) if op == "-" else self.pow(eb, sp.Integer(-1))
        return _Node(None, None, size, const, approx, a.has_pow or b.has_pow, chain, a.extended(chain, operand),
                     self.as_typed)

    def matrix_operation(self, op: str, a: _Node, b: _Node, pos: int) -> _Node:
        has_pow, const = a.has_pow or b.has_pow, a.const and b.const
        if op in "+-":
            if a.shape != b.shape:
                verb = "add" if op == "+" else "subtract"
                raise self.error("shape", f"cannot {verb} {_shape_text(a.shape)} and {_shape_text(b.shape)}", pos)
            r, c = a.shape
            size = a.size + b.size + r * c
            self.check_size(size, pos)
            rows = [[self.add([x, y if op == "+" else self.neg(y)]) for x, y in zip(ra, rb)]
                    for ra, rb in zip(a.expr, b.expr)]
            return _Node(rows, a.shape, size, const, None, has_pow)
        if op == "/":
            if b.shape:
                raise self.error("shape", "cannot divide by a matrix", pos)
            if (b.const and b.approx == 0) or b.expr == 0:
                raise self.error("undefined", "division by zero", pos)
            return self.scale(a, b, pos, divide=True)
        if not a.shape:
            return self.scale(b, a, pos)
        if not b.shape:
            return self.scale(a, b, pos)
        return self.matrix_product(a, b, pos)

    def scale(self, matrix: _Node, scalar: _Node, pos: int, divide: bool = False) -> _Node:
        r, c = matrix.shape
        size = scalar.size * r * c + matrix.size + r * c
        self.check_size(size, pos)
        s = scalar.expr
        rows = [[self.div(e, s) if divide else self.mul([s, e]) for e in row] for row in matrix.expr]
        return _Node(rows, matrix.shape, size, matrix.const and scalar.const, None, matrix.has_pow or scalar.has_pow)

    def product_size(self, a: _Node, b: _Node) -> int:
        (r, k), (_, c) = a.shape, b.shape
        return c * a.size + r * b.size + r * c * k

    def matrix_product(self, a: _Node, b: _Node, pos: int) -> _Node:
        (r, k), (k2, c) = a.shape, b.shape
        if k != k2:
            raise self.error("shape", f"cannot multiply a {r}×{k} matrix by a {k2}×{c} matrix", pos)
        size = self.product_size(a, b)
        self.check_size(size, pos)
        rows = [[self.add([self.mul([a.expr[i][m], b.expr[m][j]]) for m in range(k)]) for j in range(c)]
                for i in range(r)]
        return _Node(rows, (r, c), size, a.const and b.const, None, a.has_pow or b.has_pow)

    def power(self, a: _Node, b: _Node, pos: int) -> _Node:
        limits = self.limits
        if b.has_pow:
            raise self.error("power_tower", "an exponent may not contain another power (simplify it)", pos)
        if b.shape:
            raise self.error("shape", "an exponent must be a scalar", pos)
        if b.const and abs(b.approx) > limits.max_exponent:
            raise self.error("exponent_too_large", f"exponents may be at most {limits.max_exponent:g}", pos)
        if a.shape:
            return self.matrix_power(a, b, pos)
        size = a.size + b.size + 1
        self.check_size(size, pos)
        const = a.const and b.const
        approx = None
        if const:
            x, y = a.approx, b.approx
            if x == 0 and y < 0:
                raise self.error("undefined", "0 to a negative power is undefined", pos)
            if x < 0 and y != math.floor(y):
                raise self.error("undefined", "a negative number to a fractional power is not real", pos)
            if x != 0 and y * math.log10(abs(x)) > math.log10(limits.max_magnitude):
                raise self.error("out_of_range", "a number in the answer is too large", pos)
            try:
                approx = math.pow(x, y)
            except OverflowError:
                approx = math.inf
            self.check_magnitude(approx, pos)
        base = _tame(a.expr) if const and not (isinstance(b.expr, sp.Integer)) else a.expr
        expr = self.pow(base, b.expr)
        if const:
            self.check_exact(expr, pos)
        return _Node(expr, None, size, const, approx, True)

    def matrix_power(self, a: _Node, b: _Node, pos: int) -> _Node:
        r, c = a.shape
        if r != c:
            raise self.error("shape", f"only square matrices have powers, not {_shape_text(a.shape)}", pos)
        if not b.const or b.approx != math.floor(b.approx) or b.approx < 0:
            raise self.error("shape", "a matrix power needs a whole-number exponent ≥ 0", pos)
        p = int(b.approx)
        if p == 0:
            identity = [[sp.Integer(int(i == j)) for j in range(c)] for i in range(r)]
            return _Node(identity, a.shape, r * c, True, None, True)
        result = a
        for _ in range(p - 1):
            result = self.matrix_product(result, a, pos)
        return _Node(result.expr, a.shape, result.size, result.const, None, True)


def _as_sympy_answer(answer: object, vocabulary: Vocabulary) -> Answer:
    """Validate an answer given as a sympy object (or nested lists of them)."""
    if isinstance(answer, bool):
        raise AnswerError("not_allowed", "a boolean is not an answer")
    if isinstance(answer, int):
        answer = sp.Integer(answer)
    elif isinstance(answer, float):
        answer = sp.Float(answer)
    elif isinstance(answer, (list, tuple)):
        rows = [list(r) if isinstance(r, (list, tuple)) else [r] for r in answer]
        for row in rows:
            for e in row:
                if not isinstance(e, (sp.Expr, int, float)) or isinstance(e, bool):
                    raise AnswerError("not_allowed", f"matrix entries must be sympy expressions or numbers, not {e!r}")
        if not rows or not rows[0] or any(len(r) != len(rows[0]) for r in rows):
            raise AnswerError("shape", "a matrix needs rows of equal, non-zero length")
        answer = sp.ImmutableMatrix(
            [
                [sp.Integer(e) if isinstance(e, int) else sp.Float(e) if isinstance(e, float) else e for e in row]
                for row in rows
            ]
        )
    if isinstance(answer, sp.MatrixBase):
        answer = sp.ImmutableMatrix(answer)
        if answer.rows == 0 or answer.cols == 0:
            raise AnswerError("shape", "an empty matrix is not an answer")
        entries = list(answer)
    elif isinstance(answer, sp.Expr):
        entries = [answer]
    else:
        raise AnswerError(
            "not_allowed", f"an answer must be text or a sympy expression/matrix, not {type(answer).__name__}"
        )
    allowed = set(vocabulary.quantities)
    for entry in entries:
        strangers = free_quantities(entry) - allowed
        if strangers:
            names = ", ".join(sorted(str(s) for s in strangers))
            raise AnswerError("unknown_name", f"the answer uses {names}, which the exercise does not allow")
        if entry.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
            raise AnswerError("undefined", "the answer contains an infinite or undefined value")
        if entry.has(sp.I):
            raise AnswerError("undefined", "the answer is not real (it contains I)")
    return answer


def parse_answer(
    answer: "str | sp.Expr | sp.MatrixBase",
    allowed_symbols: "Vocabulary | Mapping[str, sp.Basic] | Iterable[sp.Basic]",
    *,
    functions: Iterable[str] | None = None,
    constants: Mapping[str, sp.Expr] | None = None,
    limits: Limits | None = None,
    evaluate: bool = False,
) -> Answer:
    """Parse a typed answer (or validate a sympy one) into a sympy expression or ImmutableMatrix.

    The expression is built as typed (``evaluate=False``): sympy's automatic simplification asks
    questions of assumptions whose cost has no bound (``abs`` of a sum with a 99th power took over
    a minute), so parsing an answer costs time in proportion to its size, and the checker decides
    equality.  ``evaluate=True`` simplifies as sympy does, for trusted text such as a model file.

    ``allowed_symbols`` maps each name the student may type to its quantity (a Symbol, ``θ(t)``
    or ``θ'(t)``); Greek and LaTeX spellings of a name are the same name.  ``functions`` narrows
    :data:`DEFAULT_FUNCTIONS`; ``constants`` replaces :data:`DEFAULT_CONSTANTS`.  Raises
    :class:`AnswerError` for a bad answer and ValueError for a bad vocabulary.

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> parse_answer("[1, x, x^2]", {"x": x}).shape
    (3, 1)
    >>> parse_answer("1/2x", {"x": x})
    Traceback (most recent call last):
        ...
    mfm_sym.exercises.safe_parse.AnswerError: ambiguous implicit multiplication after '/': ... at character 4
    """
    vocabulary = Vocabulary.build(allowed_symbols, functions, constants, limits)
    if not isinstance(answer, str):
        return _as_sympy_answer(answer, vocabulary)
    node = _Parser(answer, vocabulary, as_typed=not evaluate).parse()
    if node.shape:
        return sp.ImmutableMatrix(node.expr)
    return node.expr
