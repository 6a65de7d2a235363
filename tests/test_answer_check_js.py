"""The browser checker (js/answer_check.js, run in node) gives the same verdicts as Python on the
same exported points: the same status, mistake kind, wrong entries, factor, hints, and for invalid
answers the same error code and position."""

from __future__ import annotations

import importlib.util
import json
import re
import subprocess
from pathlib import Path

import pytest
import sympy as sp

import mfm_sym.exercises as exercises
from mfm_sym import external_tools
from mfm_sym.exercises.equivalence import check_equivalent, export_for_browser
from mfm_sym.exercises.safe_parse import (
    DEFAULT_FUNCTIONS,
    DEFAULT_LIMITS,
    ERROR_CODES,
    FUNCTION_ALIASES,
    GREEK_LETTERS,
    PYTHON_KEYWORDS,
)


def _load_hostile_inputs():
    """The corpus loader of test_safe_parse (imported by path: tests are not a package)."""
    spec = importlib.util.spec_from_file_location("_hostile_corpus", Path(__file__).with_name("test_safe_parse.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.load_hostile_inputs()


NODE = external_tools.find("node")
pytestmark = pytest.mark.skipif(NODE is None, reason="node is not installed: the browser checker runs in node here")

JS_DIR = Path(exercises.__file__).parent / "js"
CHECKER = JS_DIR / "answer_check.js"
RUNNER = JS_DIR / "run_checks.js"
N_POINTS, SEED = 8, 11

x, y = sp.symbols("x y", real=True)
m, l, g = sp.symbols("m l g", positive=True)
theta = sp.Symbol("theta", real=True)
w1, w2, w3 = sp.symbols("omega_1 omega_2 omega_3", real=True)
NAMES = {"x": x, "y": y, "m": m, "l": l, "g": g, "theta": theta, "omega_1": w1, "omega_2": w2, "omega_3": w3}

R2 = sp.Matrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]])
OMEGA_TILDE = sp.Matrix([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])
PARITY_CORPUS = {
    "energy": (
        m * g * l * (1 - sp.cos(theta)),
        [
            "m g l (1 - cos(theta))",
            "m*g*l - m*g*l*cos(θ)",
            "2 m g l sin(theta/2)^2",
            "m g l (cos(theta) - 1)",
            "3 m g l (1 - cos(theta))",
            "m g l (1 - cos(theta)) + x",
            "m g (1 - cos(theta))",
            "m g l (1 - sin(theta))",
            "m g l (1 - cos(theta)) / 0",
            "m g l (1 - cos(thetta))",
            "m g l (1 - cos theta)",
            "m g l(1 - cos(theta))",
            "m*g*l*(1 - cos(theta)",
            "1/2m g l",
            "m g l (1 - cos(theta)) + log(x)",
            "[m g l (1 - cos(theta))]",
            "[m, g]",
            "pi m g l (1 - cos(theta))",
        ],
    ),
    "rotation": (
        R2,
        [
            "[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]",
            "[[1 - 2 sin(theta/2)^2, -sin(theta)], [2 sin(theta/2) cos(theta/2), cos(theta)]]",
            "[[cos(theta), sin(theta)], [-sin(theta), cos(theta)]]",
            "-[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]",
            "[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]] * 2",
            "[[cos(theta), -sin(theta)], [sin(theta), sin(theta)]]",
            "[[cos(theta), -sin(theta)], [sin(theta)]]",
            "[[cos(theta), -sin(theta)]]",
            "[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]^2",
            "[[1, 0], [0, 1]] * [[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]",
            "[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]] + [[0, 0], [0, 0]]",
            "[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]] + 1",
        ],
    ),
    "skew": (
        OMEGA_TILDE,
        [
            "[[0, -ω_3, ω_2], [ω_3, 0, -ω_1], [-ω_2, ω_1, 0]]",
            "[[0, -omega_3, omega_2], [omega_3, 0, -omega_1], [omega_2, omega_1, 0]]",
            "[[0, omega_3, -omega_2], [-omega_3, 0, omega_1], [omega_2, -omega_1, 0]]",
            "[[1, -omega_3, omega_2], [omega_3, 0, -omega_1], [-omega_2, 2omega_1, 0]]",
            "[[0, 0, omega_2], [omega_3, 0, -omega_1], [-omega_2, omega_1, 0]]",
            "[[0, -omega_3, omega_2], [omega_3, 0, -omega_1], [-omega_2, omega_1, 0]] / 2",
            "[omega_1, omega_2, omega_3]",
        ],
    ),
    "vector": (
        sp.Matrix([l * sp.cos(theta), l * sp.sin(theta), 0]),
        [
            "[l cos(theta), l sin(theta), 0]",
            "l [cos(theta), sin(theta), 0]",
            "[l cos(theta), l sin(theta), 1]",
            "[l cos(theta), -l sin(theta), 0]",
            "[l sin(theta), l cos(theta), 0]",
            "[[l cos(theta), l sin(theta), 0]]",
            "[l cos(theta), l sin(theta), sqrt(-1)]",
            "[l cos(theta), l sin(theta), sqrt(x)]",
        ],
    ),
    "rational": (
        (x**2 - y**2) / (x - y),
        ["x + y", "x - y", "(x^2 - y^2)/(x - y)", "-(x + y)", "x^2 y", "x^2 * y", "2^-1 (x+y) 2", "x+y+1e-3",
         "x + y + 1/(x - x)", "x + y + 1/(2 - 2)", "abs(atan(csc(x)/cosh((pi-7)*y^99))) + acos(x^2/9)"],
    ),
}


def run_node(cases: list[dict]) -> dict:
    completed = subprocess.run(
        [NODE, str(RUNNER)],
        input=json.dumps({"cases": cases}),
        capture_output=True,
        text=True,
        timeout=300,
        cwd=JS_DIR,
        check=True,
    )
    return json.loads(completed.stdout)


def summary(verdict: dict) -> dict:
    return {
        "status": verdict["status"],
        "kind": verdict["kind"],
        "code": verdict["code"],
        "position": verdict["position"],
        "entries": [(e["row"], e["col"], e["kind"]) for e in verdict["entries"]],
        "hints": verdict["hints"],
    }


@pytest.fixture(scope="module")
def parity_results():
    cases, python = [], []
    for expected, answers in PARITY_CORPUS.values():
        exported = export_for_browser(expected, NAMES, N_POINTS, SEED)
        for text in answers:
            cases.append({"text": text, "expected": exported})
            python.append(check_equivalent(text, expected, NAMES, n_points=N_POINTS, seed=SEED).as_dict())
    return cases, python, run_node(cases)


def test_js_verdicts_equal_python_verdicts(parity_results):
    cases, python, node = parity_results
    assert node["forbidden_calls"] == 0
    statuses = set()
    for case, py, js in zip(cases, python, node["verdicts"]):
        assert summary(js) == summary(py), case["text"]
        if py["factor"] is None:
            assert js["factor"] is None, case["text"]
        else:
            assert js["factor"] == pytest.approx(py["factor"], rel=1e-9), case["text"]
        statuses.add(py["status"])
    assert statuses == {"correct", "incorrect", "invalid"}  # the corpus exercises every decided outcome
    kinds = {py["kind"] for py in python}
    assert {"sign_error", "constant_factor", "wrong_entries", "shape", "undefined", "wrong"} <= kinds


def test_js_refuses_hostile_inputs_like_python():
    names = {"x": x, "y": y, "theta": theta, "m": m, "l": l, "g": g}
    exported = export_for_browser(x, names, N_POINTS, SEED)
    hostile = _load_hostile_inputs()
    node = run_node([{"text": text, "expected": exported} for _, text in hostile])
    assert node["forbidden_calls"] == 0
    for (code, text), js in zip(hostile, node["verdicts"]):
        py = check_equivalent(text, x, names, n_points=N_POINTS, seed=SEED)
        assert (js["status"], js["code"], js["position"]) == (py.status, py.code, py.position), repr(text)[:60]
        assert py.code == (None if code == "ok" else code)


def test_js_is_undecided_where_python_needs_the_exact_stage():
    exported = export_for_browser(x, NAMES, N_POINTS, SEED)
    texts = ["x*(1 + 3*10^-7)", "10^9*(cos(x)^2 + sin(x)^2) - 10^9 + x"]
    node = run_node([{"text": t, "expected": exported} for t in texts])
    assert [v["status"] for v in node["verdicts"]] == ["undecided", "undecided"]
    assert [check_equivalent(t, x, NAMES, n_points=N_POINTS, seed=SEED).status for t in texts] == [
        "incorrect",
        "correct",
    ]


def test_js_tables_equal_python_tables():
    tables = run_node([])["tables"]
    assert tables["error_codes"] == list(ERROR_CODES)
    assert tables["limits"] == DEFAULT_LIMITS.as_dict()
    assert tables["greek_letters"] == GREEK_LETTERS
    assert set(tables["python_keywords"]) == PYTHON_KEYWORDS
    assert tables["function_aliases"] == FUNCTION_ALIASES
    assert tables["function_names"] == list(DEFAULT_FUNCTIONS)


def test_js_source_never_evaluates_code():
    source = CHECKER.read_text(encoding="utf-8")
    code = re.sub(r"/\*.*?\*/|//[^\n]*", "", source, flags=re.S)  # comments may mention the words
    for pattern in (
        r"\beval\s*\(",
        r"\bFunction\s*\(",
        r"new\s+Function",
        r"setTimeout",
        r"setInterval",
        r"\bimport\s*\(",
        r"\brequire\s*\(",
        r"innerHTML",
        r"document\.",
    ):
        assert not re.search(pattern, code), pattern


def test_loads_as_a_browser_script():
    """Run as a plain <script> would be (no module system): it defines MFMAnswer on the global."""
    exported = export_for_browser(m * g * l, NAMES, N_POINTS, SEED)
    script = f"""
        const vm = require("vm"), fs = require("fs");
        const page = {{}};
        page.window = page;
        vm.createContext(page);
        vm.runInContext(fs.readFileSync({json.dumps(str(CHECKER))}, "utf8"), page);
        const expected = {json.dumps(exported)};
        process.stdout.write(JSON.stringify([typeof page.MFMAnswer, page.MFMAnswer.check("g l m", expected).status,
                                             page.MFMAnswer.check("m g", expected).status]));
    """
    out = subprocess.run([NODE, "-e", script], capture_output=True, text=True, timeout=60, check=True).stdout
    assert json.loads(out) == ["object", "correct", "incorrect"]


def test_parse_errors_carry_code_point_positions():
    exported = export_for_browser(theta, NAMES, N_POINTS, SEED)
    texts = ["θ + 𝜃", "θθ + thetta", "😀"]  # 𝜃 and 😀 are outside the basic plane (two UTF-16 units)
    node = run_node([{"text": t, "expected": exported} for t in texts])
    for text, js in zip(texts, node["verdicts"]):
        py = check_equivalent(text, theta, NAMES)
        assert (js["code"], js["position"]) == (py.code, py.position)
    assert node["verdicts"][0]["position"] == 4


def test_imports_as_an_es_module():
    script = f"import M from {json.dumps(CHECKER.as_uri())}; process.stdout.write(typeof M.check);"
    out = subprocess.run(
        [NODE, "--input-type=module", "-e", script], capture_output=True, text=True, timeout=60, check=True
    )
    assert out.stdout == "function"


# The notation added for the prompt's own spellings, the book's columns and transposes, rates
# typed as d-names, rounded constants and rotation entries sampled on SO(3): the same verdicts.
NOTATION_CASES = {
    ("ch05.double.M_star_entry", 1): [
        "J₂ + m₂ l₂²", "J_2 + m_2 l_2^2", "$$J_2 + m_2 l_2^2$$", "\\(J_{2} + m_{2} l_{2}^{2}\\)", "\\[J_2 + m_2 l_2^{2}\\]",
        "J_2 + \\frac{m_2 l_2^2}{1}", "J_2 + m_2 \\cdot l_2^2", "J_2 + m_2 \\times l_2^{2}", "\\left(J_2 + m_2 l_2^2\\right)",
        "J_2\\,+\\,m_2 l_2^2", "J₂ + m₂ l₂² + 0.001", "0.999 (J₂ + m₂ l₂²)", "J_{2} + m_{2} l_{2}", "$$J_2 + m_2$$",
        "{J2 + m2 l2^2}", "J_{2", "J_{} + 1", "$J2", "\\frac{J2}", "\\dot{", "dtheta1", "ddtheta2", "dJ2", "{J2, m2}",
    ],
    ("ch05.cart.derivation", 0): ["{0, 0}", "{m, x}ᵀ", "[[m, x]]^T", "transpose([[m, x]])", "[[m, x]]^{T}", "{m,x}ᵀ{m,x}",
                                  "[m l dtheta, 0]", "[m l \\dot{\\theta}, 0]", "[m l \\dot\\theta, 0]", "[m l θ̇, 0]"],
    ("ch10.top.F_star", 0): [
        "[0, R₃₃ g l m, -R₃₂ g l m]", "[0, (R11 R22 - R12 R21) g l m, -R_{32} g l m]",
        "[0, (R11 R22 + R12 R21) g l m, -R32 g l m]", "{0, R33 g l m (R11^2 + R21^2 + R31^2), -R32 g l m}",
        "[0, R33 g l m, R32 g l m]", "\\{0, R_{33} g l m, -R_{32} g l m\\}", "$$\\left\\{0, R_{33} g l m, -R_{32} g l m\\right\\}$$",
        "\\{0, 1", "\\}", "[0, R^(1)_33 g l m, -R^{(1)}_{32} g l m]", "[0, g^(2)_1, 0]", "[0, R^(1), 0]",
    ],
    ("ch06.rotation.angle", 2): ["0.5236", "pi/6", "0.52", "\\frac{\\pi}{6}", "π/6"],
}


def test_js_verdicts_equal_python_on_the_new_notation():
    cases, python = [], []
    for (exercise_id, seed), texts in NOTATION_CASES.items():
        ex = exercises.exercise(exercise_id, seed)
        part = ex.parts[0] if exercise_id != "ch05.cart.derivation" else "N_star_qdot"
        exported = ex.export(part)
        for text in texts:
            cases.append({"text": text, "expected": exported})
            python.append(ex.check(text, part, timeout=30).as_dict())
    node = run_node(cases)
    assert node["forbidden_calls"] == 0
    statuses = set()
    for case, py, js in zip(cases, python, node["verdicts"]):
        if py["method"] == "high_precision":  # Python's exact stage: the browser says undecided
            assert (js["status"], js["kind"]) == ("undecided", "close"), case["text"]
            continue
        assert summary(js) == summary(py), case["text"]
        if py["code"] != "bad_character":  # the browser has no table of Unicode character names
            assert js["message"] == py["message"], case["text"]
        statuses.add(py["status"])
    assert statuses == {"correct", "incorrect", "invalid"}
    by_text = {c["text"]: py for c, py in zip(cases, python)}
    assert by_text["J₂ + m₂ l₂²"]["status"] == "correct" and by_text["$$J_2 + m_2 l_2^2$$"]["status"] == "correct"
    assert by_text["[0, (R11 R22 - R12 R21) g l m, -R_{32} g l m]"]["status"] == "correct"  # R33 on SO(3)
    assert by_text["0.999 (J₂ + m₂ l₂²)"]["kind"] == "close" and "rounded?" in by_text["0.999 (J₂ + m₂ l₂²)"]["message"]
    assert "theta_dot or θ̇" in by_text["[m l dtheta, 0]"]["message"]
    assert by_text["0.5236"]["status"] == "incorrect" and "rounded?" in by_text["0.5236"]["message"]
