"""The safe answer parser: grammar, names, limits, and hostile input (nothing is ever executed).

Expected objects are built with the sympy API directly, never by parsing text.
"""

from __future__ import annotations

import ast
import builtins
import importlib
import importlib.util
import json
import keyword
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import mfm_sym.exercises.safe_parse as safe_parse
from mfm_sym.exercises.safe_parse import (
    DEFAULT_CONSTANTS,
    ERROR_CODES,
    AnswerError,
    Limits,
    Vocabulary,
    canonical_name,
    parse_answer,
)

sympy_assumptions = importlib.import_module("sympy.core.assumptions")  # the module, not its function

HOSTILE_FILE = Path(__file__).parent / "data" / "hostile_inputs.txt"

x, y = sp.symbols("x y", real=True)
m, l, g = sp.symbols("m l g", positive=True)
theta, theta_dot, omega, phi, xi = sp.symbols("theta theta_dot omega phi xi", real=True)
NAMES = {"x": x, "y": y, "m": m, "l": l, "g": g, "theta": theta}


def load_hostile_inputs(path: Path = HOSTILE_FILE) -> list[tuple[str, str]]:
    """(expected code or "ok", answer text) for every case of the hostile corpus."""
    cases = []
    for line in path.read_text(encoding="utf-8").splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        code, spec = line.split("\t", 1)
        value = json.loads(spec)
        if isinstance(value, list):
            value = "".join(piece if isinstance(piece, str) else piece[0] * piece[1] for piece in value)
        cases.append((code, value))
    return cases


def _same_value(typed, evaluated) -> bool:
    if isinstance(evaluated, sp.MatrixBase):
        return typed.shape == evaluated.shape and all(_same_value(a, b) for a, b in zip(typed, evaluated))
    done = typed.doit()
    if done == evaluated or sp.simplify(done - evaluated) == 0:
        return True
    difference, size = complex(sp.N(done - evaluated, 30)), abs(complex(sp.N(evaluated, 30)))
    return bool(done.has(sp.Float)) and abs(difference) <= 1e-25 * max(size, 1.0)  # floats of 30 digits


def parse(text: str, names=None, **kwargs):
    """The answer parsed as sympy evaluates it; parsed as typed (the students' path) it must
    have the same value."""
    names = NAMES if names is None else names
    evaluated = parse_answer(text, names, evaluate=True, **kwargs)
    if isinstance(text, str):
        typed = parse_answer(text, names, **kwargs)
        assert _same_value(typed, evaluated), (text, typed, evaluated)
    return evaluated


def error_of(text: str, names=None, **kwargs) -> AnswerError:
    """The error for ``text``: the same whether the answer is built as typed or evaluated."""
    names = NAMES if names is None else names
    errors = []
    for evaluate in (False, True):
        with pytest.raises(AnswerError) as info:
            parse_answer(text, names, evaluate=evaluate, **kwargs)
        errors.append(info.value)
    typed, evaluated = errors
    assert (typed.code, typed.position) == (evaluated.code, evaluated.position), text
    return evaluated


# ------------------------------------------------------------------------------------------------
# Grammar
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "text, expected",
    [
        ("2*x^2 - 3*x + 1", 2 * x**2 - 3 * x + 1),
        ("x**3", x**3),
        ("-x^2", -(x**2)),
        ("-2^2", sp.Integer(-4)),
        ("2^-1", sp.Rational(1, 2)),
        ("x^-y*m", x ** (-y) * m),
        ("x - y - m", x - y - m),
        ("x/y/m", x / (y * m)),
        ("+x", x),
        ("--x", x),
        ("(x+y)*(x-y)", (x + y) * (x - y)),
        ("sin(x)^2 + cos(x)^2", sp.sin(x) ** 2 + sp.cos(x) ** 2),
        ("atan2(y, x)", sp.atan2(y, x)),
        ("ln(x) + log(y)", sp.log(x) + sp.log(y)),
        ("arctan(x) + arcsin(x) + arccos(x)", sp.atan(x) + sp.asin(x) + sp.acos(x)),
        ("sqrt(m*g/l)", sp.sqrt(m * g / l)),
        ("abs(x)", sp.Abs(x)),
        ("exp(-x)*cosh(y)", sp.exp(-x) * sp.cosh(y)),
        ("sec(x) + csc(x) + cot(x) + tanh(x) + sinh(x)", sp.sec(x) + sp.csc(x) + sp.cot(x) + sp.tanh(x) + sp.sinh(x)),
        ("pi*l", sp.pi * l),
        ("x^(1/3)", x ** sp.Rational(1, 3)),
    ],
)
def test_operators_functions_and_precedence(text, expected):
    assert parse(text) == expected


@pytest.mark.parametrize(
    "text, expected",
    [
        ("0.1", sp.Rational(1, 10)),
        (".5", sp.Rational(1, 2)),
        ("6.674e-11", sp.Rational(6674, 10**14)),
        ("2E3", sp.Integer(2000)),
        ("1.5e+2", sp.Integer(150)),
        ("0.1*3 - 0.3", sp.Integer(0)),  # exact: no floating-point residue
        ("007", sp.Integer(7)),
    ],
)
def test_numbers_are_read_exactly(text, expected):
    value = parse(text)
    assert value == expected and isinstance(value, sp.Rational)


@pytest.mark.parametrize(
    "text, expected",
    [
        ("2x", 2 * x),
        ("2 sin(x)", 2 * sp.sin(x)),
        ("m g l", m * g * l),
        ("2x^2", 2 * x**2),
        ("3(x+y)", 3 * (x + y)),
        ("(x+y)(x-y)", (x + y) * (x - y)),
        ("sin(x)cos(x)", sp.sin(x) * sp.cos(x)),
        ("-2x", -2 * x),
        ("2pi", 2 * sp.pi),
        ("2e3x", 2000 * x),
        ("m [0, 0, g]", sp.ImmutableMatrix([0, 0, m * g])),
        ("m l (1 - cos(theta))", m * l * (1 - sp.cos(theta))),  # a space: not a call
        ("sin (x)", sp.sin(x)),  # a function is called with or without the space
    ],
)
def test_implicit_multiplication(text, expected):
    assert parse(text) == expected


@pytest.mark.parametrize(
    "text, code, position",
    [
        ("1/2x", "ambiguous", 3),
        ("x^2y", "ambiguous", 3),
        ("x/2 y", "ambiguous", 4),
        ("2^-3x", "ambiguous", 4),
        ("(x)/(y)(m)", "ambiguous", 7),
        ("m(g+x)", "not_a_function", 0),
        ("2 3", "missing_operator", 2),
        ("x 2", "missing_operator", 2),
        ("[x] [y]", "missing_operator", 4),
        ("xy", "unknown_name", 0),
    ],
)
def test_implicit_multiplication_refusals(text, code, position):
    err = error_of(text)
    assert (err.code, err.position) == (code, position)


def test_matrices_vectors_and_matrix_arithmetic():
    R = sp.ImmutableMatrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]])
    assert parse("[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]") == R
    column = parse("[x, y, m]")
    assert column == sp.ImmutableMatrix([x, y, m]) and column.shape == (3, 1)
    assert parse("[[x, y, m]]").shape == (1, 3)
    assert parse("[x]").shape == (1, 1)
    A = sp.ImmutableMatrix([[1, 2], [3, 4]])
    assert parse("[[1,2],[3,4]]^2") == A * A
    assert parse("[[1,2],[3,4]]^0") == sp.eye(2)
    assert parse("[[1,2],[3,4]] * [x, y]") == A * sp.Matrix([x, y])
    assert parse("[x, y] + [y, x]") == sp.ImmutableMatrix([x + y, x + y])
    assert parse("[x, y] - [y, x]") == sp.ImmutableMatrix([x - y, y - x])
    assert parse("-[x, y]/2") == sp.ImmutableMatrix([-x / 2, -y / 2])
    assert parse("[x, y]*m") == sp.ImmutableMatrix([m * x, m * y])
    assert isinstance(parse("[x, y]"), sp.ImmutableMatrix)


@pytest.mark.parametrize(
    "text, position, words",
    [
        ("[1, 2] + 3", 7, "cannot add a 2×1 matrix and a scalar"),
        ("[1, 2] + [1, 2, 3]", 7, "2×1 matrix and a 3×1"),
        ("[[1, 2]] * [[1, 2]]", 9, "cannot multiply a 1×2 matrix by a 1×2 matrix"),
        ("x / [1, 2]", 2, "cannot divide by a matrix"),
        ("[[1], [1, 2]]", 6, "row 2 has 2 entries but row 1 has 1"),
        ("[x, [y]]", 4, "entries must be scalars"),
        ("sin([x])", 0, "cannot be applied to a matrix"),
        ("[[1, 2]]^2", 8, "only square matrices"),
        ("[[1, 2], [3, 4]]^x", 16, "whole-number exponent"),
        ("[[1, 2], [3, 4]]^(1/2)", 16, "whole-number exponent"),
        ("x^[1]", 1, "an exponent must be a scalar"),
    ],
)
def test_shape_errors_say_what_and_where(text, position, words):
    err = error_of(text)
    assert err.code == "shape" and err.position == position and words in err.message


def test_unicode_and_latex_spellings():
    names = {
        "theta": theta,
        "theta_dot": theta_dot,
        "omega": omega,
        "phi": phi,
        "xi": xi,
        "x": x,
        "x_dot": sp.Symbol("x_dot"),
        "theta_1": sp.Symbol("theta_1"),
        "theta_12": sp.Symbol("theta_12"),
    }
    assert parse("θ + ω + φ + ϕ + ξ", names) == theta + omega + 2 * phi + xi
    assert parse("θ̇", names) == theta_dot  # combining dot above
    assert parse("ẋ", names) == sp.Symbol("x_dot")  # precomposed x with dot
    assert parse("θ₁ + θ₁₂", names) == sp.Symbol("theta_1") + sp.Symbol("theta_12")
    assert parse("x² + x³", names) == x**2 + x**3
    assert parse("π x", names) == sp.pi * x
    assert parse("x − θ · ω", names) == x - theta * omega
    assert parse("\\theta \\cdot \\sin(x) + \\pi", names) == theta * sp.sin(x) + sp.pi
    assert parse("x\u00a0+\ty\n", {"x": x, "y": y}) == x + y


def test_canonical_names():
    assert canonical_name("θ̇") == "theta_dot"
    assert canonical_name("\\omega") == "omega"
    assert canonical_name("ω₃") == "omega_3"
    for bad in ("2x", "a b", "x+y", "", "__x", "x.y"):
        with pytest.raises(ValueError):
            canonical_name(bad)


def test_constants_pi_only_by_default_and_e_on_request():
    assert parse("pi") == sp.pi and parse("π") == sp.pi
    err = error_of("e")
    assert err.code == "unknown_name" and "exp(1)" in err.message
    assert error_of("E").code == "unknown_name"
    with_e = {**DEFAULT_CONSTANTS, "e": sp.E}
    assert parse("e^x", constants=with_e) == sp.exp(x)
    assert parse("2e", constants=with_e) == 2 * sp.E  # not a number literal: 2e needs digits after e


def test_vocabulary_aliases_quantities_and_validation():
    t = sp.Symbol("t", real=True)
    q = sp.Function("q")(t)
    names = {"q": q, "q_dot": q.diff(t), "θ": theta, "theta": theta, "angle": theta}
    assert parse("q_dot*angle + θ*q", names) == q.diff(t) * theta + theta * q
    vocabulary = Vocabulary.build([q, q.diff(t), q.diff(t, 2), m])
    assert set(vocabulary.symbols) == {"q", "q_dot", "q_ddot", "m"}
    assert vocabulary.quantities == (q, q.diff(t), q.diff(t, 2), m)
    assert Vocabulary.build(names).name_of(theta) == "theta"
    bad_vocabularies = [
        {"2x": x},  # not a name
        {"x y": x},
        {"__x": x},
        {"sin": x},  # a function name
        {"pi": x},  # a constant
        {"ln": x},  # a function alias
        {"x": x, "χ": y, "chi": x},  # one name, two quantities
        {"x": x + 1},  # not a symbol
        {"x": "x"},  # a string is not a quantity
        {1: x},
    ]
    for bad in bad_vocabularies:
        with pytest.raises(ValueError):
            Vocabulary.build(bad)
    with pytest.raises(ValueError):
        Vocabulary.build(NAMES, functions=["sin", "system"])
    with pytest.raises(ValueError):
        Vocabulary.build(NAMES, functions="sin")
    with pytest.raises(ValueError):
        Vocabulary.build(NAMES, constants={"c": sp.I})


def test_functions_can_be_narrowed():
    assert parse("sin(x)", functions=["sin"]) == sp.sin(x)
    err = error_of("cos(x)", functions=["sin"])
    assert err.code == "unknown_function"
    assert parse("ln(x)", functions=["log"]) == sp.log(x)


@pytest.mark.parametrize(
    "text, code, position, words",
    [
        ("thetta", "unknown_name", 0, "did you mean 'theta'?"),
        ("ml + x", "unknown_name", 0, "did you mean m*l?"),
        ("m*gl", "unknown_name", 2, "did you mean g*l?"),
        ("sine(x)", "unknown_function", 0, "did you mean 'sin'?"),
        ("sin x", "needs_parentheses", 0, "sin(...)"),
        ("atan2(x)", "wrong_arity", 0, "takes 2 argument(s), got 1"),
        ("sin()", "wrong_arity", 0, "needs 1 argument"),
        ("sin(x, y)", "wrong_arity", 0, "got 2"),
        ("x +", "syntax", 3, "ends too early"),
        ("(x", "syntax", 0, "never closed"),
        ("x)", "syntax", 1, "unmatched ')'"),
        ("x, y", "syntax", 1, "unexpected ','"),
        ("[x, y", "syntax", 0, "never closed"),
        ("1.", "syntax", 1, "decimal point"),
        ("", "empty", 0, "empty"),
        ("x = 1", "bad_character", 2, "leave out '='"),
        ("θ'", "not_allowed", 1, "write a rate as a name such as θ_dot"),
        ("'θ'", "not_allowed", 0, "quotes"),
        ("x.y", "not_allowed", 1, "attribute"),
        ("x\u200b", "bad_character", 1, "U+200B ZERO WIDTH SPACE"),
        ("1/(2-2)", "undefined", 1, "division by zero"),  # a constant divisor is computed exactly
    ],
)
def test_errors_name_what_and_where(text, code, position, words):
    err = error_of(text)
    assert (err.code, err.position) == (code, position)
    assert words in err.message
    assert str(err).endswith(f"at character {position + 1}")


def test_error_pointer_marks_the_character():
    err = error_of("m*l*sin(thetta)")
    assert err.pointer() == "m*l*sin(thetta)\n        ^"


@pytest.mark.parametrize(
    "text, code",
    [
        ("x^100", None),
        ("x^101", "exponent_too_large"),
        ("x^(-101)", "exponent_too_large"),
        ("x^(2*60)", "exponent_too_large"),
        ("x^y", None),
        ("x^y^2", "power_tower"),
        ("(x^2)^3", None),
        ("(2^100)^9", None),
        ("(2^100)^10", "out_of_range"),
        ("10^100*10^100*10^99", None),
        ("10^100*10^100*10^100*10", "out_of_range"),
        ("10^300", "exponent_too_large"),
        ("1" * 40, None),
        ("1" * 41, "number_too_large"),
        ("1e300", None),
        ("1e301", "number_too_large"),
        ("(" * 50 + "x" + ")" * 50, None),
        ("(" * 51 + "x" + ")" * 51, "too_deep"),
        ("x+" * 499 + "x", None),
        ("x+" * 500 + "x", "too_many_tokens"),
        ("x" * 2000, "unknown_name"),
        ("x" * 2001, "too_long"),
        ("[" + "x," * 19 + "x]", None),
        ("[" + "x," * 20 + "x]", "too_large"),
    ],
)
def test_limits(text, code):
    if code is None:
        parse(text)
    else:
        assert error_of(text).code == code


def test_limits_can_be_changed():
    assert error_of("x+y", limits=Limits(max_length=2)).code == "too_long"
    assert error_of("x^3", limits=Limits(max_exponent=2)).code == "exponent_too_large"
    assert parse("x^200", limits=Limits(max_exponent=300)) == x**200


def test_huge_exact_constants_become_30_digit_floats_before_roots_and_functions():
    value = parse("sqrt(10^40+3)*asin(1/(10^40+7))*(10^40+1)^(1/3)")  # sympy would factor them
    assert value.is_number and value.has(sp.Float) and not value.has(sp.Rational(10**40 + 3))
    assert abs(float(value) - (1e40 + 3) ** 0.5 * (1 / (1e40 + 7)) * (1e40 + 1) ** (1 / 3)) < 1e-6 * abs(float(value))


# ------------------------------------------------------------------------------------------------
# Answers given as sympy objects
# ------------------------------------------------------------------------------------------------


def test_sympy_answers_are_validated():
    assert parse_answer(m * g * l, NAMES) == m * g * l
    assert parse_answer(sp.Matrix([x, y]), NAMES) == sp.ImmutableMatrix([x, y])
    assert parse_answer([[x, 1], [2, y]], NAMES) == sp.ImmutableMatrix([[x, 1], [2, y]])
    assert parse_answer([x, y], NAMES).shape == (2, 1)
    assert parse_answer(3, NAMES) == 3
    t = sp.Symbol("t")
    q = sp.Function("q")(t)
    assert parse_answer(q.diff(t) * 2, {"q_dot": q.diff(t)}) == 2 * q.diff(t)
    cases = [
        (sp.Symbol("z") * x, "unknown_name"),
        (sp.Symbol("x", positive=True) + y, "unknown_name"),  # a different symbol named x
        (q, "unknown_name"),
        (q.diff(t, 2), "unknown_name"),
        (sp.zoo * x, "undefined"),
        (x + sp.I, "undefined"),
        (True, "not_allowed"),
        (["x", y], "not_allowed"),  # strings are never sympified
        ([[x], [x, y]], "shape"),
        (sp.Matrix(0, 0, []), "shape"),
        (sp.Eq(x, y), "not_allowed"),
        (object(), "not_allowed"),
    ]
    for answer, code in cases:
        with pytest.raises(AnswerError) as info:
            parse_answer(answer, {**NAMES, "q_dot": q.diff(t)})
        assert info.value.code == code, answer


# ------------------------------------------------------------------------------------------------
# Hostile input: nothing is executed, everything ends quickly
# ------------------------------------------------------------------------------------------------


class Tripwire:
    """Makes eval/exec/compile and string parsing in sympy raise while active, and records
    every import made and every question put to sympy's assumptions about an expression with
    symbols meanwhile (their cost has no bound: an answer must be read without them)."""

    def __init__(self, monkeypatch):
        self.calls: list[str] = []
        self.imports: list[str] = []
        self.facts: set[str] = set()
        real_import = builtins.__import__
        real_ask = sympy_assumptions._ask

        def recording_ask(fact, obj):
            if getattr(obj, "free_symbols", None):  # of numbers, questions are cheap
                self.facts.add(fact)
            return real_ask(fact, obj)

        def forbidden(name):
            def trap(*args, **kwargs):
                self.calls.append(name)
                raise AssertionError(f"{name} called while parsing an answer")

            return trap

        def recording_import(name, globals=None, locals=None, fromlist=(), level=0):
            package = (globals or {}).get("__package__") or ""
            self.imports.append(importlib.util.resolve_name("." * level + name, package) if level else name)
            return real_import(name, globals, locals, fromlist, level)

        import sympy.parsing.sympy_parser as sympy_parser

        for name in ("eval", "exec", "compile"):
            monkeypatch.setattr(builtins, name, forbidden(name))
        for name in ("parse_expr", "eval_expr", "stringify_expr"):
            monkeypatch.setattr(sympy_parser, name, forbidden(name))
        monkeypatch.setattr(sympy_assumptions, "_ask", recording_ask)
        monkeypatch.setattr(builtins, "__import__", recording_import)  # last: setattr itself imports

    @property
    def assumptions_asked(self) -> set[str]:
        return self.facts - {"commutative"}  # the one sympy needs to hold an unevaluated product


def test_hostile_corpus_is_large_and_known_codes():
    cases = load_hostile_inputs()
    assert len(cases) >= 40
    assert {code for code, _ in cases} <= set(ERROR_CODES) | {"ok"}
    texts = [text for _, text in cases]
    assert any(len(t) >= 1_000_000 for t in texts) and any(t.count("(") >= 10_000 for t in texts)


@pytest.mark.parametrize("code, text", load_hostile_inputs(), ids=lambda v: repr(v)[:40])
def test_hostile_inputs_are_refused_and_never_run(monkeypatch, code, text):
    tripwire = Tripwire(monkeypatch)
    position = None
    try:
        parse_answer(text, NAMES)
        got = "ok"
    except AnswerError as err:
        got, position = err.code, err.position
    monkeypatch.undo()
    assert got == code
    assert position is None or 0 <= position <= len(text)
    assert tripwire.calls == [] and tripwire.assumptions_asked == set()
    assert all(
        name.split(".")[0] in ("sympy", "mpmath", "math", "fractions", "numbers") for name in tripwire.imports
    ), tripwire.imports


def test_the_tripwire_fires_on_string_sympify(monkeypatch):
    tripwire = Tripwire(monkeypatch)
    with pytest.raises(AssertionError):
        sp.sympify("x + 1")
    monkeypatch.undo()
    assert tripwire.calls == ["parse_expr"]


def _calls_in(source: str) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Call):
            f = node.func
            names.add(f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) else "")
    return names


def test_parser_source_calls_nothing_that_evaluates_text():
    for module in ("safe_parse.py", "equivalence.py"):
        source = (Path(safe_parse.__file__).parent / module).read_text(encoding="utf-8")
        forbidden = {
            "eval",
            "exec",
            "compile",
            "sympify",
            "parse_expr",
            "S",
            "__import__",
            "getattr",
            "Symbol",
            "symbols",
            "Function",
        }
        assert not (_calls_in(source) & forbidden), module


def test_python_keywords_table_covers_the_language():
    assert set(keyword.kwlist) <= safe_parse.PYTHON_KEYWORDS


# sympy's automatic simplification of these, with symbols that carry no assumptions, took 28 s
# and 14 s on a 2-core x86_64 machine (its questions of assumptions expand y**99 as a polynomial)
CRAFTED = ["abs(atan(csc(x)/cosh((pi-7)*y^99))) + acos(x^2)", "sinh(log(sinh(2*10^29*(x^2)^99/z)))",
           "+".join(f"sqrt({k})" for k in range(2, 150))]


@pytest.mark.parametrize("text", CRAFTED, ids=range(len(CRAFTED)))
def test_answers_are_read_as_typed_without_questions_of_assumptions(monkeypatch, text):
    plain = dict(zip("xyz", sp.symbols("x y z")))
    tripwire = Tripwire(monkeypatch)
    typed = parse_answer(text, plain)
    monkeypatch.undo()
    assert tripwire.assumptions_asked == set() and tripwire.calls == []
    point = {plain["x"]: sp.Rational(1, 3), plain["y"]: sp.Rational(1, 2), plain["z"]: sp.Rational(3, 2)}
    walked = safe_parse_value(typed, point)
    assert math.isclose(walked, complex(sp.N(typed.xreplace(point).doit(), 30)).real, rel_tol=1e-12)


def safe_parse_value(expr, point) -> float:
    """``expr`` at ``point`` by the checker's own numeric walk (no sympy evaluation)."""
    from mfm_sym.exercises.equivalence import _evaluate

    symbols = sorted(point, key=str)
    columns = np.array([[float(point[s]) for s in symbols]])
    return float(_evaluate([expr], symbols, columns)[0, 0])


def test_a_typed_answer_keeps_its_form():
    assert parse_answer("x + x", NAMES).args == (x, x)
    assert parse_answer("abs(x^2)", NAMES) == sp.Abs(sp.Pow(x, 2), evaluate=False)
    assert parse_answer("2^3 + 1/2", NAMES) == sp.Rational(17, 2)  # numbers alone are combined
    assert parse_answer("x + x", NAMES, evaluate=True) == 2 * x


# ------------------------------------------------------------------------------------------------
# The book's own notation: LaTeX, subscripts, columns in braces, transposes, rates
# ------------------------------------------------------------------------------------------------


def test_latex_wrapped_answers_keep_their_positions():
    assert safe_parse.unwrap_latex("$$x + y$$") == "  x + y  "
    for text in ("$$x + y$$", "$x + y$", "\\(x + y\\)", "\\[x + y\\]", "  $$ x + y $$  "):
        assert parse_answer(text, NAMES) == x + y, text
    with pytest.raises(AnswerError) as err:
        parse_answer("$$x + thetta$$", NAMES)
    assert err.value.position == 6  # the position in the text as typed
    for text, code in (("$x", "bad_character"), ("x$", "bad_character"), ("$$", "empty"), ("\\(x", "bad_character")):
        with pytest.raises(AnswerError) as err:
            parse_answer(text, NAMES)
        assert err.value.code == code, text


def test_latex_commands_of_an_answer():
    names = {**NAMES, "theta_dot": theta_dot, "J_2": sp.Symbol("J2")}
    cases = {
        "\\frac{m}{2} g": m * g / 2,
        "\\sqrt{x^{2}}": sp.Abs(x),
        "m \\cdot g \\times l": m * g * l,
        "\\left( x + y \\right)^{2}": (x + y) ** 2,
        "x\\,y\\;m\\!l": x * y * m * l,
        "\\dot{\\theta} + \\dot\\theta": 2 * theta_dot,
        "J_{2} + J₂ + J_2": 3 * sp.Symbol("J2"),
        "\\sin{\\theta}": sp.sin(theta),
    }
    for text, expected in cases.items():
        assert parse(text, names) == expected, text


def test_braces_are_columns_and_groups():
    assert parse("{x, y, 1}", NAMES) == sp.ImmutableMatrix([x, y, 1])
    assert parse("{x + y}", NAMES) == x + y
    assert parse("m {x, y}", NAMES) == sp.ImmutableMatrix([m * x, m * y])
    assert parse("2{x}", NAMES) == 2 * x
    for text, code in (("{}", "syntax"), ("{x", "syntax"), ("x}", "syntax"), ("{[x, y], 1}", "shape")):
        with pytest.raises(AnswerError) as err:
            parse(text, NAMES)
        assert err.value.code == code, text


def test_transposes():
    row = sp.ImmutableMatrix([[x, y]])
    for text in ("[[x, y]]^T", "[[x, y]]ᵀ", "transpose([[x, y]])", "[[x, y]]^{T}", "{x, y}ᵀᵀ"):
        assert parse(text, NAMES) == row.T, text
    assert parse("{x, y}ᵀ {x, y}", NAMES) == sp.ImmutableMatrix([[x**2 + y**2]])
    assert parse("-{x, y}ᵀ", NAMES) == -row
    assert parse("x^T", NAMES) == x  # a scalar is its own transpose ...
    T = sp.Symbol("T", positive=True)
    assert parse("x^T", {**NAMES, "T": T}) == x**T  # ... unless T is a name of the exercise
    assert parse("[[x, y]]^T", {**NAMES, "T": T}) == row.T  # a matrix to the power T is no answer


def test_rates_typed_as_d_names_get_their_real_name():
    names = {**NAMES, "theta_dot": theta_dot, "q2_dot": sp.Symbol("q2_dot"), "phi_ddot": sp.Symbol("phi_ddot")}
    for text, told in (("dtheta", "theta_dot or θ̇"), ("dq2", "q2_dot or q̇₂"), ("ddphi", "phi_ddot or φ̈"),
                       ("dq_2", "q2_dot or q̇₂")):
        with pytest.raises(AnswerError) as err:
            parse(text, names)
        assert told in err.value.message and "did you mean" not in err.value.message, text
    with pytest.raises(AnswerError, match="did you mean 'x'"):
        parse("dx", NAMES)  # no rate of x here: the usual suggestion


def test_spellings_of_names_read_as_the_name():
    for name in ("J2", "theta1_dot", "theta_dot", "x_ddot", "Omega_0", "R32", "omega_3", "l", "m1", "phi"):
        canonical = set(safe_parse.equivalent_names(name))
        for spelled in safe_parse.spellings(name):
            assert canonical_name(spelled) in canonical, (name, spelled)
    assert safe_parse.spellings("R1_32") == ["R1_32"]  # no documented form but its own
    assert safe_parse.display_name("theta2_dot") == "θ̇₂" and safe_parse.display_name("m1") == "m₁"
