"""Decide whether a student's answer equals the expected expression or matrix, and say what is wrong.

:func:`check_equivalent` works in stages, all within ``timeout`` seconds:

1. parse the answer safely (:mod:`mfm_sym.exercises.safe_parse`); a bad answer is ``"invalid"``;
2. compare shapes (a scalar and a 1×1 matrix count as the same);
3. evaluate both at ``n_points`` random values of the exercise's symbols (drawn by their sympy
   assumptions: positive symbols in [0.2, 2], other real ones in ±[0.2, 2], or the ``ranges``
   given); points where the expected value is not finite or is tiny or huge next to the other
   points are drawn again.  Entry (i, j) matches at a point when
   ``|s − e| ≤ rtol · max(|e|, max_kl |e_kl|)``;
4. if the numbers are inconclusive (the answer is *close* but not within ``rtol``, or too few
   points could be drawn) the check goes on in a separate process that is killed at the deadline:
   the same comparison made exact with interval arithmetic (mpmath, 30 digits and up) at the
   same points, or ``simplify`` of the difference.  A timeout gives ``"undecided"``, never
   ``"correct"``.

Feedback names the wrong entries (1-based row, column) and recognises a sign error
(student ≈ −expected), a constant factor, an entry that should (not) be zero, an answer that is
undefined where the expected one is defined, and symbols present in one answer but not the other.

:func:`export_for_browser` precomputes the expected values at the same points for the browser
checker ``js/answer_check.js``, which then repeats stage 3 without ever seeing the formula.
:func:`is_rotation`, :func:`is_skew` and :func:`is_symmetric_positive_definite` check structure.

Numbers are evaluated by walking the sympy tree with numpy (no code is generated for student
answers); an expected expression with functions outside that walker's table falls back to
``sympy.lambdify`` (the expected expression is the exercise author's, not the student's).

Examples
--------
>>> import sympy as sp
>>> theta, l = sp.symbols("theta l", positive=True)
>>> expected = sp.Matrix([l * sp.cos(theta), l * sp.sin(theta)])
>>> str(check_equivalent("[l cos(θ), l sin(θ)]", expected, {"theta": theta, "l": l}))
'correct: the answer is correct (stage: numeric comparison at 10 sample points)'
>>> v = check_equivalent("[l cos(θ), -l sin(θ)]", expected, {"theta": theta, "l": l})
>>> v.status, [(e.row, e.col, e.kind) for e in v.entries]
('incorrect', [(2, 1, 'sign_error')])
>>> check_equivalent("2 l cos(theta)", l * sp.cos(theta), [theta, l]).message
'the answer is not equal to the expected one: it differs by a constant factor 2 (yours is 2 times the expected) (stage: numeric comparison at 10 sample points)'
>>> check_equivalent("l*cos(theta", l * sp.cos(theta), [theta, l]).status
'invalid'
"""

from __future__ import annotations

import math
import multiprocessing
import time
from dataclasses import asdict, dataclass, field, replace
from typing import Callable, Iterable, Mapping, Sequence

import mpmath
import numpy as np
import sympy as sp

from .safe_parse import Answer, AnswerError, Limits, Vocabulary, canonical_name, free_quantities, parse_answer

__all__ = [
    "EntryFeedback",
    "Verdict",
    "STAGES",
    "check_equivalent",
    "with_stage",
    "export_for_browser",
    "is_rotation",
    "is_skew",
    "is_symmetric_positive_definite",
    "EXPORT_FORMAT",
]

#: Identifies the layout of :func:`export_for_browser`'s dictionary.
EXPORT_FORMAT = "mfm-answer/1"

_HUGE_NEXT_TO_OTHERS = 1e6  # a point whose expected scale is this far above the median is resampled
_TINY_NEXT_TO_OTHERS = 1e-6  # ... or this far below it
_CANDIDATES_PER_POINT = 20
_INTERVAL_DIGITS = (30, 60, 120, 240, 480)
_WORKER_MARGIN = 0.05  # seconds kept for starting and ending the worker
_ROUNDED = 2e-2  # an entry within this relative distance at every point is called rounded, not wrong

#: What each stage of the check is called in verdict messages (``Verdict.method`` → text).
STAGES = {
    "parse": "reading the answer",
    "shape": "comparing shapes",
    "numeric": "numeric comparison at {n} sample points",
    "high_precision": "exact interval arithmetic at the sample points",
    "symbolic": "symbolic simplification",
    "parts": "checking each part",
}


# --------------------------------------------------------------------------------------------
# Verdicts
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class EntryFeedback:
    """What is wrong with one entry (1-based ``row`` and ``col``; (1, 1) for a scalar).

    ``kind`` is one of ``"sign_error"``, ``"constant_factor"`` (with ``factor``),
    ``"should_be_zero"``, ``"should_not_be_zero"``, ``"undefined"``, ``"close"``, ``"wrong"``.
    """

    row: int
    col: int
    kind: str
    message: str
    factor: float | None = None


@dataclass(frozen=True)
class Verdict:
    """The outcome of a check.

    ``status`` is ``"correct"``, ``"incorrect"``, ``"undecided"`` or ``"invalid"``; ``kind`` sums
    up the mistake (an entry kind, ``"wrong_entries"`` or ``"shape"``); ``code`` and
    ``position`` come from the :class:`~mfm_sym.exercises.safe_parse.AnswerError` of an invalid
    answer; ``method`` tells which stage decided.  ``bool(verdict)`` is true only when correct.
    """

    status: str
    message: str
    kind: str | None = None
    entries: tuple[EntryFeedback, ...] = ()
    hints: tuple[str, ...] = ()
    factor: float | None = None
    code: str | None = None
    position: int | None = None
    method: str = "numeric"

    def __bool__(self) -> bool:
        return self.status == "correct"

    def __str__(self) -> str:
        lines = [f"{self.status}: {self.message}"]
        lines += [f"  entry ({e.row},{e.col}): {e.message}" for e in self.entries if len(self.entries) > 1]
        lines += [f"  hint: {h}" for h in self.hints]
        return "\n".join(lines)

    def as_dict(self) -> dict:
        """A JSON-able dictionary (the browser checker returns the same keys)."""
        d = asdict(self)
        d["entries"] = [asdict(e) for e in self.entries]
        d["hints"] = list(self.hints)
        return d


def _invalid(err: AnswerError) -> Verdict:
    return Verdict("invalid", str(err), code=err.code, position=err.position, method="parse")


# --------------------------------------------------------------------------------------------
# Numeric evaluation of sympy trees
# --------------------------------------------------------------------------------------------


class _Unsupported(Exception):
    pass


def _reciprocal(fn: Callable) -> Callable:
    return lambda x: 1.0 / fn(x)


_NUMPY_FUNCTIONS: dict[type, Callable] = {
    sp.sin: np.sin,
    sp.cos: np.cos,
    sp.tan: np.tan,
    sp.cot: _reciprocal(np.tan),
    sp.sec: _reciprocal(np.cos),
    sp.csc: _reciprocal(np.sin),
    sp.asin: np.arcsin,
    sp.acos: np.arccos,
    sp.atan: np.arctan,
    sp.atan2: np.arctan2,
    sp.sinh: np.sinh,
    sp.cosh: np.cosh,
    sp.tanh: np.tanh,
    sp.asinh: np.arcsinh,
    sp.acosh: np.arccosh,
    sp.atanh: np.arctanh,
    sp.exp: np.exp,
    sp.log: np.log,
    sp.Abs: np.abs,
    sp.sign: np.sign,
}


def _number(value: sp.Expr) -> float:
    try:
        return float(value)
    except OverflowError:
        return math.inf if value > 0 else -math.inf
    except TypeError:  # not real
        return math.nan


def _walk(expr: sp.Expr, env: Mapping[sp.Symbol, np.ndarray], memo: dict) -> np.ndarray | float:
    if expr in memo:
        return memo[expr]
    if expr in env:
        value = env[expr]
    elif expr.is_Number or isinstance(expr, sp.NumberSymbol):
        value = _number(expr)
    elif expr.is_Add:
        value = sum(_walk(a, env, memo) for a in expr.args)
    elif expr.is_Mul:
        value = 1.0
        for a in expr.args:
            value = value * _walk(a, env, memo)
    elif expr.is_Pow:
        base = np.asarray(_walk(expr.base, env, memo), dtype=float)
        exponent = expr.exp
        if exponent == sp.S.Half:
            value = np.sqrt(base)
        elif exponent == -1:
            value = 1.0 / base
        else:
            value = np.power(base, np.asarray(_walk(exponent, env, memo), dtype=float))
    elif expr.func in _NUMPY_FUNCTIONS:
        value = _NUMPY_FUNCTIONS[expr.func](*(np.asarray(_walk(a, env, memo), dtype=float) for a in expr.args))
    else:
        raise _Unsupported(expr.func)
    memo[expr] = value
    return value


def _evaluate(entries: list[sp.Expr], quantities: Sequence[sp.Basic], columns: np.ndarray) -> np.ndarray:
    """Values of ``entries`` (columns of the result) at the points whose coordinates are the
    columns of ``columns``; non-real values become NaN."""
    n = columns.shape[0]
    env = {q: columns[:, k] for k, q in enumerate(quantities)}
    out = np.empty((n, len(entries)))
    memo: dict = {}
    with np.errstate(all="ignore"):
        for k, entry in enumerate(entries):
            try:
                value = _walk(entry, env, memo)
            except _Unsupported:
                function = sp.lambdify(list(quantities), entry, modules="numpy")
                value = function(*(columns[:, j] for j in range(len(quantities))))
            value = np.asarray(value)
            if np.iscomplexobj(value):
                value = np.where(np.abs(value.imag) <= 1e-12 * np.abs(value.real), value.real, np.nan)
            out[:, k] = np.broadcast_to(value.astype(float), (n,))
    return out


# --------------------------------------------------------------------------------------------
# The problem: expected answer, its quantities and the sample points
# --------------------------------------------------------------------------------------------


def _entries_and_shape(answer: Answer) -> tuple[list[sp.Expr], tuple[int, int] | None]:
    if isinstance(answer, sp.MatrixBase):
        return list(answer), answer.shape
    return [answer], None


def _same_shape(a: tuple[int, int] | None, b: tuple[int, int] | None) -> bool:
    return (a or (1, 1)) == (b or (1, 1))


def _shape_text(shape: tuple[int, int] | None) -> str:
    if shape is None:
        return "a scalar"
    r, c = shape
    kind = " (a column vector)" if c == 1 and r > 1 else " (a row vector)" if r == 1 and c > 1 else ""
    return f"a {r}×{c} matrix{kind}"


def _draw(quantity: sp.Basic, rng: np.random.Generator, n: int, ranges: Mapping) -> np.ndarray:
    bounds = ranges.get(quantity)
    if bounds is not None:
        lo, hi = bounds
        return rng.uniform(float(lo), float(hi), n)
    magnitude = rng.uniform(0.2, 2.0, n)
    sign = rng.choice([-1.0, 1.0], n)
    if isinstance(quantity, sp.Symbol) and quantity.is_integer:
        magnitude = rng.integers(1, 6, n).astype(float)
    if isinstance(quantity, sp.Symbol) and (quantity.is_positive or quantity.is_nonnegative):
        return magnitude
    if isinstance(quantity, sp.Symbol) and (quantity.is_negative or quantity.is_nonpositive):
        return -magnitude
    return sign * magnitude


def _expected_answer(expected: object, vocabulary: Vocabulary) -> Answer:
    if isinstance(expected, str):
        raise TypeError("the expected answer must be a sympy expression or matrix, not text")
    if isinstance(expected, (list, tuple)):
        expected = sp.ImmutableMatrix(expected)
    if isinstance(expected, sp.MatrixBase):
        expected = sp.ImmutableMatrix(expected)
    elif isinstance(expected, (int, float)) and not isinstance(expected, bool):
        expected = sp.Float(expected) if isinstance(expected, float) else sp.Integer(expected)
    elif not isinstance(expected, sp.Expr):
        raise TypeError(f"the expected answer must be a sympy expression or matrix, not {type(expected).__name__}")
    allowed = set(vocabulary.quantities)
    entries, _ = _entries_and_shape(expected)
    strangers = set()
    for entry in entries:
        strangers |= free_quantities(entry) - allowed
    if strangers:
        names = ", ".join(sorted(map(str, strangers)))
        raise ValueError(f"the expected answer depends on {names}, which are not among the exercise's symbols")
    return expected


@dataclass
class _Problem:
    """The expected answer made ready for numbers: its entries and the sample points."""

    vocabulary: Vocabulary
    expected: Answer
    n_points: int
    seed: int
    ranges: Mapping
    rotations: Sequence = ()
    quantities: tuple[sp.Basic, ...] = field(init=False)
    expected_entries: list[sp.Expr] = field(init=False)
    shape: tuple[int, int] | None = field(init=False)
    points: np.ndarray = field(init=False)
    values: np.ndarray = field(init=False)

    def __post_init__(self) -> None:
        quantities = self.quantities = self.vocabulary.quantities
        self.expected_entries, self.shape = _entries_and_shape(self.expected)
        rng = np.random.default_rng(self.seed)
        n_candidates = max(_CANDIDATES_PER_POINT * self.n_points, 20)
        ranges = {self._quantity_key(k): v for k, v in self.ranges.items()}
        columns = (
            np.column_stack([_draw(q, rng, n_candidates, ranges) for q in quantities])
            if quantities
            else np.zeros((n_candidates, 0))
        )
        for group in self.rotations:
            self._draw_rotations(group, columns, rng)
        values = _evaluate(self.expected_entries, quantities, columns)
        finite = np.isfinite(values).all(axis=1)
        scale = np.abs(values).max(axis=1, initial=0.0)
        valid = finite.copy()
        if finite.any():
            median = float(np.median(scale[finite]))
            if median > 0:
                valid &= (scale <= _HUGE_NEXT_TO_OTHERS * median) & (scale >= _TINY_NEXT_TO_OTHERS * median)
        chosen = np.flatnonzero(valid)[: self.n_points]
        self.points = columns[chosen]
        self.values = values[chosen]

    def _draw_rotations(self, group: Sequence, columns: np.ndarray, rng: np.random.Generator) -> None:
        """Overwrite the columns of the entries of one rotation matrix with random rotations
        (uniform on SO(3): unit quaternions from a normal 4-vector; on SO(2): a uniform angle)."""
        rows = [list(row) for row in group]
        n = len(rows)
        if n not in (2, 3) or any(len(row) != n for row in rows):
            raise ValueError("a rotation is a 2×2 or 3×3 array of its entries' symbols (None for an entry that is not one)")
        index = {q: k for k, q in enumerate(self.quantities)}
        keys = [[None if q is None else self._quantity_key(q) for q in row] for row in rows]
        missing = [str(q) for row in keys for q in row if q is not None and q not in index]
        if missing:
            raise ValueError(f"rotation entries {missing} are not among the exercise's symbols")
        count = columns.shape[0]
        if n == 2:
            angle = rng.uniform(-np.pi, np.pi, count)
            c, s = np.cos(angle), np.sin(angle)
            R = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)
        else:
            w, x, y, z = rng.normal(size=(4, count))
            norm = np.sqrt(w * w + x * x + y * y + z * z)
            w, x, y, z = w / norm, x / norm, y / norm, z / norm
            R = np.stack([
                np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
                np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
                np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
            ], -2)
        for i in range(n):
            for j in range(n):
                if keys[i][j] is not None:
                    columns[:, index[keys[i][j]]] = R[:, i, j]

    def _quantity_key(self, key: object) -> sp.Basic:
        if isinstance(key, str):
            try:
                return self.vocabulary.symbols[canonical_name(key)]
            except KeyError:
                raise ValueError(f"ranges names {key!r}, which is not one of the exercise's symbols") from None
        return key

    def rotation_names(self) -> list[str]:
        """The names of the quantities sampled as entries of rotation matrices."""
        entries = {self._quantity_key(q) for group in self.rotations for row in group for q in row if q is not None}
        return [self.vocabulary.name_of(q) for q in self.quantities if q in entries]

    def names_in(self, entries: Iterable[sp.Expr]) -> list[str]:
        present = set().union(*(free_quantities(e) for e in entries))
        return [self.vocabulary.name_of(q) for q in self.quantities if q in present]


# --------------------------------------------------------------------------------------------
# Comparing numbers (the browser checker implements the same rules)
# --------------------------------------------------------------------------------------------


def _format_factor(k: float) -> str:
    for scale, suffix in ((1.0, ""), (math.pi, "π")):
        for d in range(1, 13):
            num = round(k / scale * d)
            if num != 0 and abs(num / d * scale - k) <= 1e-9 * abs(k):
                text = f"{num}" if d == 1 else f"{num}/{d}"
                if suffix:
                    text = (
                        suffix
                        if num == 1 and d == 1
                        else f"-{suffix}"
                        if num == -1 and d == 1
                        else (f"{num}{suffix}" if d == 1 else f"{num}{suffix}/{d}")
                    )
                return text
    return f"{k:.6g}"


_ENTRY_MESSAGES = {
    "sign_error": "looks like a sign error",
    "should_be_zero": "should be 0",
    "should_not_be_zero": "should not be 0",
    "undefined": "is undefined at some values where the expected one is defined",
    "close": "is close to, but not equal to, the expected one (rounded?)",
    "wrong": "is wrong",
}


def _entry_message(kind: str, factor: float | None) -> str:
    if kind == "constant_factor":
        k = _format_factor(factor)
        return f"differs by a constant factor {k} (yours is {k} times the expected)"
    return _ENTRY_MESSAGES[kind]


@dataclass
class _NumericOutcome:
    status: str  # "correct" | "incorrect" | "close"
    kind: str | None = None
    entries: tuple[EntryFeedback, ...] = ()
    factor: float | None = None
    message: str = ""
    unsure_points: tuple[int, ...] = ()  # for "close": the points where some entry is not within rtol


def _compare(expected: np.ndarray, student: np.ndarray, shape: tuple[int, int] | None, rtol: float) -> _NumericOutcome:
    """Compare values at the points (rows) entry by entry (columns, row-major)."""
    cols = (shape or (1, 1))[1]

    def position(k) -> tuple[int, int]:
        k = int(k)
        return k // cols + 1, k % cols + 1

    scale = np.abs(expected).max(axis=1, initial=0.0)
    scale[scale == 0] = 1.0
    undefined = ~np.isfinite(student).all(axis=0)
    if undefined.any():
        entries = tuple(
            EntryFeedback(*position(k), "undefined", _entry_message("undefined", None))
            for k in np.flatnonzero(undefined)
        )
        message = (
            "the answer is undefined (a division by zero, a root or log of a negative number?) at some "
            "values of the symbols where the expected answer is defined"
        )
        return _NumericOutcome("incorrect", "undefined", entries, None, message)
    reference = np.maximum(np.abs(expected), scale[:, None])
    difference = np.abs(student - expected)
    ok = difference <= rtol * reference
    entry_ok = ok.all(axis=0)
    if entry_ok.all():
        return _NumericOutcome("correct")
    wrong = [int(k) for k in np.flatnonzero(~entry_ok)]
    if (difference[:, wrong] <= math.sqrt(rtol) * reference[:, wrong]).all():
        entries = tuple(EntryFeedback(*position(k), "close", _entry_message("close", None)) for k in wrong)
        unsure = tuple(int(p) for p in np.flatnonzero(~ok.all(axis=1)))
        return _NumericOutcome("close", "close", entries, unsure_points=unsure)
    ratio_tol = max(1e-6, 100 * rtol)
    zero_expected = (np.abs(expected) <= rtol * scale[:, None]).all(axis=0)
    zero_student = (np.abs(student) <= rtol * scale[:, None]).all(axis=0)
    feedback: list[EntryFeedback] = []
    for k in wrong:
        factor = None
        if zero_expected[k]:
            kind = "should_be_zero"
        elif zero_student[k]:
            kind = "should_not_be_zero"
        elif (difference[:, k] <= _ROUNDED * reference[:, k]).all():
            kind = "close"  # 0.333 for 1/3: rounded, whether or not the ratio is constant
        else:
            nonzero = np.abs(expected[:, k]) > rtol * scale
            ratio = student[nonzero, k] / expected[nonzero, k]
            if not ok[~nonzero, k].all():
                kind = "wrong"
            elif (np.abs(ratio + 1) <= ratio_tol).all():
                kind = "sign_error"
            elif (np.abs(ratio - ratio[0]) <= ratio_tol * abs(ratio[0])).all():
                kind, factor = "constant_factor", float(ratio[0])
            else:
                kind = "wrong"
        feedback.append(EntryFeedback(*position(k), kind, _entry_message(kind, factor), factor))
    if shape is None or shape == (1, 1):
        e = feedback[0]
        return _NumericOutcome(
            "incorrect",
            e.kind,
            tuple(feedback),
            e.factor,
            f"the answer is not equal to the expected one{': it ' + e.message if e.kind != 'wrong' else ''}",
        )
    nonzero_entries = {int(k) for k in np.flatnonzero(~zero_expected)}
    kinds = {e.kind for e in feedback}
    if set(wrong) == nonzero_entries and kinds == {"sign_error"}:
        return _NumericOutcome(
            "incorrect",
            "sign_error",
            tuple(feedback),
            None,
            "every non-zero entry has the wrong sign: it looks like a sign error",
        )
    if set(wrong) == nonzero_entries and kinds == {"constant_factor"}:
        k0 = feedback[0].factor
        if all(abs(e.factor - k0) <= ratio_tol * abs(k0) for e in feedback):
            return _NumericOutcome(
                "incorrect",
                "constant_factor",
                tuple(feedback),
                k0,
                f"the whole answer differs by a constant factor {_format_factor(k0)}",
            )
    listed = ", ".join(f"({e.row},{e.col}) {e.message}" for e in feedback)
    noun = "entry" if len(feedback) == 1 else "entries"
    return _NumericOutcome("incorrect", "wrong_entries", tuple(feedback), None, f"wrong {noun}: {listed}")


# --------------------------------------------------------------------------------------------
# The slow stage, in a process that is killed at the deadline
# --------------------------------------------------------------------------------------------


def _interval_functions(iv) -> dict:
    def atan(x):
        return iv.atan2(x, iv.mpf(1))

    def sinh(x):
        return (iv.exp(x) - iv.exp(-x)) / 2

    def cosh(x):
        return (iv.exp(x) + iv.exp(-x)) / 2

    return {
        sp.sin: iv.sin,
        sp.cos: iv.cos,
        sp.tan: iv.tan,
        sp.cot: iv.cot,
        sp.sec: iv.sec,
        sp.csc: iv.csc,
        sp.asin: lambda x: iv.atan2(x, iv.sqrt(1 - x**2)),
        sp.acos: lambda x: iv.atan2(iv.sqrt(1 - x**2), x),
        sp.atan: atan,
        sp.atan2: iv.atan2,
        sp.sinh: sinh,
        sp.cosh: cosh,
        sp.tanh: lambda x: sinh(x) / cosh(x),
        sp.exp: iv.exp,
        sp.log: iv.log,
        sp.Abs: abs,
    }


def _walk_interval(expr: sp.Expr, env: Mapping, memo: dict, iv, functions: dict):
    """Rigorous enclosure of ``expr`` (mpmath interval arithmetic); _Unsupported if it cannot."""
    if expr in memo:
        return memo[expr]
    if expr in env:
        value = env[expr]
    elif expr.is_Integer:
        value = iv.mpf(int(expr))
    elif expr.is_Rational:
        value = iv.mpf(int(expr.p)) / int(expr.q)
    elif expr.is_Float:
        value = iv.mpf(str(expr))
    elif expr is sp.pi:
        value = iv.pi + 0  # an ivmpf: iv.pi itself is a lazily evaluated constant of another type
    elif expr is sp.E:
        value = iv.e + 0
    elif expr.is_Add or expr.is_Mul:
        parts = [_walk_interval(a, env, memo, iv, functions) for a in expr.args]
        value = parts[0]
        for p in parts[1:]:
            value = value + p if expr.is_Add else value * p
    elif expr.is_Pow:
        base = _walk_interval(expr.base, env, memo, iv, functions)
        if expr.exp.is_Integer:
            value = base ** int(expr.exp)
        elif expr.exp == sp.S.Half:
            value = iv.sqrt(base)
        elif expr.exp == -sp.S.Half:
            value = 1 / iv.sqrt(base)
        else:
            value = iv.exp(_walk_interval(expr.exp, env, memo, iv, functions) * iv.log(base))
    elif expr.func in functions:
        value = functions[expr.func](*(_walk_interval(a, env, memo, iv, functions) for a in expr.args))
    else:
        raise _Unsupported(expr.func)
    if not isinstance(value, type(iv.mpf(0))):
        raise _Unsupported("complex value")
    memo[expr] = value
    return value


def _interval_verdict(
    student: list[sp.Expr],
    expected: list[sp.Expr],
    quantities: Sequence[sp.Basic],
    points: list[list[float]],
    rtol: float,
    digits: int,
) -> tuple[str, float]:
    """Decide |s − e| ≤ rtol·max(|e|, scale) exactly, with intervals of ``digits`` digits:
    "correct", "incorrect" or "unresolved" (the intervals are too wide at this precision)."""
    iv = mpmath.iv
    saved_digits, iv.dps = iv.dps, digits
    try:
        return _interval_comparison(student, expected, quantities, points, rtol)
    finally:
        iv.dps = saved_digits


def _interval_comparison(student, expected, quantities, points, rtol) -> tuple[str, float]:
    iv = mpmath.iv
    functions = _interval_functions(iv)

    def bounds(interval) -> tuple:
        return mpmath.mp.make_mpf(interval._mpi_[0]), mpmath.mp.make_mpf(interval._mpi_[1])

    unresolved, worst = False, 0.0
    for point in points:
        env = {q: iv.mpf(v) for q, v in zip(quantities, point)}
        memo: dict = {}
        exact = [_walk_interval(e, env, memo, iv, functions) for e in expected]
        differences = [bounds(_walk_interval(s, env, memo, iv, functions) - e) for s, e in zip(student, exact)]
        magnitudes = [max(abs(lo), abs(hi)) for lo, hi in map(bounds, exact)]
        scale = max(magnitudes) or mpmath.mpf(1)
        for (d_lo, d_hi), magnitude in zip(differences, magnitudes):
            threshold = rtol * max(magnitude, scale)
            upper = max(abs(d_lo), abs(d_hi))
            lower = 0 if d_lo <= 0 <= d_hi else min(abs(d_lo), abs(d_hi))
            worst = max(worst, float((abs(d_lo + d_hi) / 2) / max(magnitude, scale)))
            if lower > threshold:
                return "incorrect", worst
            if upper > threshold:
                unresolved = True
    return ("unresolved" if unresolved else "correct"), worst


def _slow_check(
    student: list[sp.Expr],
    expected: list[sp.Expr],
    quantities: Sequence[sp.Basic],
    points: list[list[float]],
    mode: str,
    rtol: float = 1e-8,
) -> tuple[str, float | None]:
    """``mode`` "high_precision": exact comparison at ``points`` with interval arithmetic, at
    rising precision until decided (then the second item is the worst relative difference);
    "symbolic" (also for what intervals cannot enclose, the second item is then "symbolic"): ``simplify(s − e) == 0`` for every entry."""
    if mode == "high_precision":
        try:
            for digits in _INTERVAL_DIGITS:
                status, worst = _interval_verdict(student, expected, quantities, points, rtol, digits)
                if status != "unresolved":
                    return status, worst
            return "undecided", None
        except (_Unsupported, ArithmeticError, ValueError, TypeError):
            mode = "symbolic"
    for s, e in zip(student, expected):
        if sp.simplify(s - e) != 0:
            return "undecided", "symbolic"
    return "correct", "symbolic"


def _worker(connection, args) -> None:  # pragma: no cover - runs in the child process
    try:
        connection.send(("done", _slow_check(*args)))
    except BaseException as err:  # report, never hang
        connection.send(("error", repr(err)))
    finally:
        connection.close()


def _run_until(deadline: float, args: tuple) -> tuple[str, object]:
    """Run :func:`_slow_check` in a child process; ("timeout", None) if not done by ``deadline``."""
    remaining = deadline - time.monotonic() - _WORKER_MARGIN
    if remaining <= 0:
        return "timeout", None
    methods = multiprocessing.get_all_start_methods()
    context = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
    receiver, sender = context.Pipe(duplex=False)
    process = context.Process(target=_worker, args=(sender, args), daemon=True)
    process.start()
    sender.close()
    try:
        if receiver.poll(max(0.0, deadline - time.monotonic() - _WORKER_MARGIN)):
            try:
                return receiver.recv()
            except EOFError:
                return "error", "the worker ended without an answer"
        return "timeout", None
    finally:
        if process.is_alive():
            process.kill()
        process.join(1.0)
        receiver.close()


# --------------------------------------------------------------------------------------------
# Public API
# --------------------------------------------------------------------------------------------


def _symbol_hints(problem: _Problem, student_entries: list[sp.Expr]) -> tuple[str, ...]:
    rotation_names = set(problem.rotation_names())  # entries of a rotation are not independent
    student_names = [n for n in problem.names_in(student_entries) if n not in rotation_names]
    expected_names = [n for n in problem.names_in(problem.expected_entries) if n not in rotation_names]
    hints = [
        f"your answer contains {n}, which the expected answer does not depend on"
        for n in student_names
        if n not in expected_names
    ]
    hints += [
        f"the expected answer depends on {n}, which your answer does not contain"
        for n in expected_names
        if n not in student_names
    ]
    return tuple(hints)


def _undecided(message: str, method: str) -> Verdict:
    return Verdict("undecided", message, method=method)


def check_equivalent(
    student: "str | sp.Expr | sp.MatrixBase",
    expected: "sp.Expr | sp.MatrixBase",
    symbols: "Vocabulary | Mapping[str, sp.Basic] | Iterable[sp.Basic]",
    *,
    rtol: float = 1e-8,
    n_points: int = 10,
    seed: int = 0,
    timeout: float = 3.0,
    functions: Iterable[str] | None = None,
    constants: Mapping[str, sp.Expr] | None = None,
    ranges: Mapping | None = None,
    limits: Limits | None = None,
    method: str = "auto",
    rotations: Sequence | None = None,
) -> Verdict:
    """Check a student's answer (text, or a sympy object) against the expected one.

    ``symbols`` are the names the student may use (see
    :func:`~mfm_sym.exercises.safe_parse.parse_answer`) and must cover the expected answer's
    symbols.  ``ranges`` maps a quantity (or its name) to the interval its values are drawn from.
    ``rotations`` lists square arrays (2×2 or 3×3, of quantities or names) whose entries are those
    of a rotation matrix: they are sampled as random rotations, so answers rewritten with
    RᵀR = I, det R = 1 or the cofactor identities (R₃₃ = R₁₁R₂₂ − R₁₂R₂₁, …) are recognised.
    ``method`` is ``"auto"`` (numbers first, the slow stage only when they are inconclusive) or
    ``"symbolic"`` (``simplify`` only).  The check ends within ``timeout`` seconds; a bad
    vocabulary or expected answer raises ValueError/TypeError, a bad student answer gives an
    ``"invalid"`` verdict.

    >>> import sympy as sp
    >>> x = sp.Symbol("x", real=True)
    >>> check_equivalent("sin(x)^2 + cos(x)^2", sp.Integer(1), [x]).status
    'correct'
    >>> print(check_equivalent("[x, 1]", sp.Matrix([[x, 1]]), [x]))
    incorrect: expected a 1×2 matrix (a row vector), got a 2×1 matrix (a column vector) (stage: comparing shapes)
    """
    if method not in ("auto", "symbolic"):
        raise ValueError(f"method must be 'auto' or 'symbolic', not {method!r}")
    if n_points < 1:
        raise ValueError("n_points must be at least 1")
    deadline = time.monotonic() + timeout
    vocabulary = Vocabulary.build(symbols, functions, constants, limits)
    expected_answer = _expected_answer(expected, vocabulary)
    verdict = _decide(student, expected_answer, vocabulary, deadline, rtol, n_points, seed, ranges or {},
                      rotations or (), method)
    return with_stage(verdict, n_points)


def with_stage(verdict: Verdict, n_points: int = 10) -> Verdict:
    """``verdict`` with the stage that decided it named at the end of its message
    (``"... (stage: numeric comparison at 10 sample points)"``, see :data:`STAGES`)."""
    label = STAGES.get(verdict.method)
    if label is None or "(stage: " in verdict.message:
        return verdict
    return replace(verdict, message=f"{verdict.message} (stage: {label.format(n=n_points)})")


def _decide(student, expected_answer, vocabulary, deadline, rtol, n_points, seed, ranges, rotations, method) -> Verdict:
    try:
        student_answer = parse_answer(student, vocabulary)
    except AnswerError as err:
        return _invalid(err)
    student_entries, student_shape = _entries_and_shape(student_answer)
    expected_raw, expected_shape = _entries_and_shape(expected_answer)
    if not _same_shape(student_shape, expected_shape):
        return Verdict(
            "incorrect",
            f"expected {_shape_text(expected_shape)}, got {_shape_text(student_shape)}",
            kind="shape",
            method="shape",
        )
    problem = _Problem(vocabulary, expected_answer, n_points, seed, ranges, rotations)
    slow_args = (student_entries, problem.expected_entries, problem.quantities)
    if method == "symbolic" or len(problem.points) == 0:
        return _decide_symbolically(deadline, slow_args)
    student_values = _evaluate(student_entries, problem.quantities, problem.points)
    outcome = _compare(problem.values, student_values, expected_shape, rtol)
    if outcome.status == "incorrect":
        return Verdict(
            "incorrect",
            outcome.message,
            outcome.kind,
            outcome.entries,
            _symbol_hints(problem, student_entries),
            outcome.factor,
        )
    if outcome.status == "correct":
        if len(problem.points) >= n_points:
            return Verdict("correct", "the answer is correct")
        return _decide_symbolically(deadline, slow_args)
    unsure = problem.points[list(outcome.unsure_points)].tolist()  # the other points already agree
    status, result = _run_until(deadline, (*slow_args, unsure, "high_precision", rtol))
    if status == "done" and result[0] == "correct":
        return Verdict("correct", "the answer is correct", method="high_precision")
    if status == "done" and result[0] == "incorrect":
        message = (
            f"the answer is close to, but not equal to, the expected one (relative difference "
            f"{result[1]:.1e}): rounded?"
        )
        return Verdict("incorrect", message, "close", outcome.entries, method="high_precision")
    if status == "done" and result[1] == "symbolic":
        return _from_symbolic(result[0], "symbolic")
    return _undecided(_unfinished("the answer is close to the expected one, but", status, result), "high_precision")


def _unfinished(lead: str, status: str, result: object) -> str:
    """Why the slow stage gave no verdict: it ran out of time, failed, or could not settle it."""
    if status == "timeout":
        return f"{lead} could not be decided in time"
    if status == "error":
        return f"{lead} the exact stage failed ({str(result)[:80]})"
    return f"{lead} the exact comparison could not settle it"


def _from_symbolic(outcome: str, method: str) -> Verdict:
    if outcome == "correct":
        return Verdict("correct", "the answer is correct", method=method)
    return _undecided("the answer could not be shown equal to the expected one", method)


def _decide_symbolically(deadline: float, slow_args: tuple) -> Verdict:
    status, result = _run_until(deadline, (*slow_args, [], "symbolic"))
    if status == "done":
        return _from_symbolic(result[0], "symbolic")
    return _undecided(_unfinished("the answer", status, result), "symbolic")


def export_for_browser(
    expected: "sp.Expr | sp.MatrixBase",
    symbols: "Vocabulary | Mapping[str, sp.Basic] | Iterable[sp.Basic]",
    n_points: int = 10,
    seed: int = 0,
    *,
    rtol: float = 1e-8,
    functions: Iterable[str] | None = None,
    constants: Mapping[str, sp.Expr] | None = None,
    ranges: Mapping | None = None,
    limits: Limits | None = None,
    rotations: Sequence | None = None,
) -> dict:
    """The JSON-able data the browser checker needs: the symbols' names and aliases, the shape,
    the sample points (the same as :func:`check_equivalent` draws with this seed), the expected
    values there (row-major per point), ``rtol``, the functions, constants and limits.

    >>> import sympy as sp
    >>> x = sp.Symbol("x", positive=True)
    >>> data = export_for_browser(sp.Matrix([x, x**2]), {"x": x, "ξ": x}, n_points=3, seed=1)
    >>> data["symbols"], data["aliases"], data["shape"], len(data["points"]), len(data["values"][0])
    (['x'], {'x': 0, 'xi': 0}, [2, 1], 3, 2)
    """
    vocabulary = Vocabulary.build(symbols, functions, constants, limits)
    expected_answer = _expected_answer(expected, vocabulary)
    problem = _Problem(vocabulary, expected_answer, n_points, seed, ranges or {}, rotations or ())
    if len(problem.points) == 0:
        raise ValueError("the expected answer is undefined at every sampled point: pass ranges for its symbols")
    quantities = vocabulary.quantities
    return {
        "format": EXPORT_FORMAT,
        "symbols": [vocabulary.name_of(q) for q in quantities],
        "aliases": {name: quantities.index(q) for name, q in vocabulary.symbols.items()},
        "expected_symbols": problem.names_in(problem.expected_entries),
        "rotation_symbols": problem.rotation_names(),
        "shape": list(problem.shape or (1, 1)),
        "scalar": problem.shape is None,
        "points": problem.points.tolist(),
        "values": problem.values.tolist(),
        "min_points": n_points,
        "rtol": rtol,
        "functions": sorted(vocabulary.functions),
        "constants": {name: float(value) for name, value in vocabulary.constants.items()},
        "limits": vocabulary.limits.as_dict(),
    }


# --------------------------------------------------------------------------------------------
# Structural checks
# --------------------------------------------------------------------------------------------


def _matrix_at_points(M, symbols, n_points: int, seed: int, ranges: Mapping | None,
                      rotations: Sequence = ()) -> tuple[np.ndarray, str]:
    """M evaluated at random points: an array (n_points, rows, cols), and a text naming a point."""
    if isinstance(M, np.ndarray) and M.dtype != object:
        return M[None].astype(float), ""
    matrix = sp.ImmutableMatrix(M)
    if symbols is None:
        symbols = sorted(set().union(*(free_quantities(e) for e in matrix)), key=str)
    vocabulary = Vocabulary.build(symbols)
    problem = _Problem(vocabulary, matrix, n_points, seed, ranges or {}, rotations)
    if len(problem.points) == 0:
        raise ValueError("the matrix is undefined at every sampled point: pass ranges for its symbols")
    values = problem.values.reshape(len(problem.points), *matrix.shape)
    return values, ", ".join(
        f"{n} = {v:.3g}" for n, v in zip(problem.names_in(problem.expected_entries), problem.points[0])
    )


def _structure_verdict(ok: bool, message: str) -> Verdict:
    return Verdict("correct" if ok else "incorrect", message, kind=None if ok else "structure", method="numeric")


def is_rotation(R, symbols=None, *, tol: float = 1e-9, n_points: int = 10, seed: int = 0, ranges=None,
                rotations=()) -> Verdict:
    """Is R (2×2 or 3×3) a rotation: RᵀR = I (so R⁻¹ = Rᵀ, below Eq. 5) and det R = +1 (SO(3), Eq. 3)?

    Checked at random values of its symbols; ``bool(verdict)`` is the answer.

    >>> import sympy as sp
    >>> q = sp.Symbol("q", real=True)
    >>> bool(is_rotation(sp.Matrix([[sp.cos(q), -sp.sin(q)], [sp.sin(q), sp.cos(q)]])))
    True
    >>> is_rotation(sp.diag(1, 1, -1)).message
    'det R = -1: a reflection, not a rotation'
    """
    values, where = _matrix_at_points(R, symbols, n_points, seed, ranges, rotations)
    n, r, c = values.shape
    if (r, c) not in ((2, 2), (3, 3)):
        return _structure_verdict(False, f"a rotation matrix is 2×2 or 3×3, not {r}×{c}")
    deviation = np.abs(np.einsum("pki,pkj->pij", values, values) - np.eye(r)).max()
    if deviation > tol:
        return _structure_verdict(False, f"RᵀR ≠ I (off by up to {deviation:.3g}): the columns are not orthonormal")
    det = np.linalg.det(values)
    if (det < 0).any():
        return _structure_verdict(False, "det R = -1: a reflection, not a rotation")
    return _structure_verdict(True, "R is a rotation matrix")


def is_skew(W, symbols=None, *, tol: float = 1e-9, n_points: int = 10, seed: int = 0, ranges=None,
            rotations=()) -> Verdict:
    """Is W skew-symmetric, Wᵀ = −W (as ω̃, Eq. 13–14)?  Checked at random values of its symbols.

    >>> import sympy as sp
    >>> a, b, c = sp.symbols("a b c", real=True)
    >>> bool(is_skew(sp.Matrix([[0, -c, b], [c, 0, -a], [-b, a, 0]])))
    True
    """
    values, _ = _matrix_at_points(W, symbols, n_points, seed, ranges, rotations)
    n, r, c = values.shape
    if r != c:
        return _structure_verdict(False, f"a skew matrix is square, not {r}×{c}")
    scale = max(np.abs(values).max(), 1.0)
    deviation = np.abs(values + values.transpose(0, 2, 1)).max()
    if deviation > tol * scale:
        return _structure_verdict(False, f"Wᵀ ≠ −W (off by up to {deviation:.3g})")
    return _structure_verdict(True, "W is skew-symmetric")


def is_symmetric_positive_definite(
    M, symbols=None, *, tol: float = 1e-9, n_points: int = 10, seed: int = 0, ranges=None, rotations=()
) -> Verdict:
    """Is M symmetric positive definite, as a mass matrix [M] (Eq. 40) or B ᵀ M B (Eq. 61) is?

    Checked at random values of its symbols, drawn by their assumptions (declare masses and
    inertias positive).

    >>> import sympy as sp
    >>> m, J = sp.symbols("m J", positive=True)
    >>> bool(is_symmetric_positive_definite(sp.diag(m, m, J)))
    True
    >>> is_symmetric_positive_definite(sp.Matrix([[m, 0], [0, -J]])).status
    'incorrect'
    """
    values, where = _matrix_at_points(M, symbols, n_points, seed, ranges, rotations)
    n, r, c = values.shape
    if r != c:
        return _structure_verdict(False, f"the matrix must be square, not {r}×{c}")
    scale = max(np.abs(values).max(), 1e-300)
    if np.abs(values - values.transpose(0, 2, 1)).max() > tol * scale:
        return _structure_verdict(False, "the matrix is not symmetric")
    for p in range(n):
        eigenvalues = np.linalg.eigvalsh(values[p])
        if eigenvalues.min() <= tol * max(abs(eigenvalues).max(), 1e-300):
            at = f" (e.g. at {where})" if where and p == 0 else ""
            return _structure_verdict(
                False, f"the matrix is not positive definite{at}: smallest eigenvalue {eigenvalues.min():.3g}"
            )
    return _structure_verdict(True, "the matrix is symmetric positive definite")
