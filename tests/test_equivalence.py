"""The equivalence checker: rewritten correct answers pass, perturbed ones fail with the right
feedback, the slow stage is truly time-bounded, and the structural checks and the browser export
agree with independent computations."""

from __future__ import annotations

import json
import multiprocessing
import time

import numpy as np
import pytest
import sympy as sp

from mfm_sym.exercises.equivalence import (
    EXPORT_FORMAT,
    STAGES,
    Verdict,
    check_equivalent,
    export_for_browser,
    is_rotation,
    is_skew,
    is_symmetric_positive_definite,
)

x, y = sp.symbols("x y", real=True)
m, l, g, J = sp.symbols("m l g J", positive=True)
theta, theta_dot = sp.symbols("theta theta_dot", real=True)
w1, w2, w3 = sp.symbols("omega_1 omega_2 omega_3", real=True)
NAMES = {
    "x": x,
    "y": y,
    "m": m,
    "l": l,
    "g": g,
    "J": J,
    "theta": theta,
    "theta_dot": theta_dot,
    "omega_1": w1,
    "omega_2": w2,
    "omega_3": w3,
}
R2 = sp.Matrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]])
OMEGA_TILDE = sp.Matrix([[0, -w3, w2], [w3, 0, -w1], [-w2, w1, 0]])  # Eq. 14 (errata sign)


def check(student, expected, **kwargs) -> Verdict:
    return check_equivalent(student, expected, NAMES, **kwargs)


# ------------------------------------------------------------------------------------------------
# Correct answers written differently
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "student, expected",
    [
        ("x^2 + 0", x**2),
        ("cos(0)*(m g l)", m * g * l),
        ("(sin(theta)^2 + cos(theta)^2) m g l", m * g * l),
        ("l*g*m", m * g * l),
        ("y + x^2 + 1", 1 + x**2 + y),
        ("(x+1)^2", x**2 + 2 * x + 1),
        ("2 sin(theta) cos(theta)", sp.sin(2 * theta)),
        ("1 - 2 sin(theta/2)^2", sp.cos(theta)),
        ("tan(theta)", sp.sin(theta) / sp.cos(theta)),
        ("sqrt(m^2)", m),
        ("exp(log(m))", m),
        ("m l^2 θ̇^2 / 2", sp.Rational(1, 2) * m * l**2 * theta_dot**2),
        ("0.5*m*l^2*theta_dot^2", sp.Rational(1, 2) * m * l**2 * theta_dot**2),
        ("sqrt(2)/2", sp.sin(sp.pi / 4)),
        ("-m g l cos(theta)", -m * g * l * sp.cos(theta)),
        ("x - x", sp.Integer(0)),
        ("[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]", R2),
        ("[[1 - 2sin(theta/2)^2, -2 sin(theta/2)cos(theta/2)], [sin(theta), cos(theta)]]", R2),
        ("[[0, -omega_3, omega_2], [omega_3, 0, -omega_1], [-omega_2, omega_1, 0]]", OMEGA_TILDE),
        ("[l cos(theta), l sin(theta)]", sp.Matrix([l * sp.cos(theta), l * sp.sin(theta)])),
        ("[x]", x),  # a 1×1 matrix is a scalar
        ("x", sp.Matrix([[x]])),
        ("[[1,0],[0,1]]^3 * [x, y]", sp.Matrix([x, y])),
    ],
)
def test_rewritten_correct_answers_pass(student, expected):
    verdict = check(student, expected)
    assert verdict.status == "correct", str(verdict)
    assert bool(verdict) and verdict.method == "numeric"


def test_functions_of_time_as_quantities():
    t = sp.Symbol("t", real=True)
    q = sp.Function("q")(t)
    names = {"q": q, "q_dot": q.diff(t)}
    kinetic = sp.Rational(1, 2) * m * l**2 * q.diff(t) ** 2
    assert check_equivalent("m l^2 q_dot^2/2", kinetic, {**names, "m": m, "l": l}).status == "correct"
    assert check_equivalent("m l^2 q^2/2", kinetic, {**names, "m": m, "l": l}).status == "incorrect"


def test_sympy_answers_are_checked_too():
    assert check(2 * sp.sin(theta) * sp.cos(theta), sp.sin(2 * theta)).status == "correct"
    assert check(sp.Matrix([x, -y]), sp.Matrix([x, y])).kind == "wrong_entries"


# ------------------------------------------------------------------------------------------------
# Wrong answers and their feedback
# ------------------------------------------------------------------------------------------------


def test_scalar_feedback():
    v = check("-x^2", x**2)
    assert (v.status, v.kind) == ("incorrect", "sign_error") and "sign error" in v.message
    v = check("3x^2", x**2)
    assert (v.kind, v.factor) == ("constant_factor", pytest.approx(3.0)) and "factor 3" in v.message
    v = check("pi*x", 2 * sp.pi * x)
    assert v.factor == pytest.approx(0.5) and "1/2" in v.message
    v = check("pi*x", x)
    assert v.factor == pytest.approx(np.pi) and "factor π" in v.message
    v = check("x^2 + 0.1", x**2)
    assert (v.status, v.kind) == ("incorrect", "wrong")
    for rounded, exact in (("0.333 x", x / 3), ("0.33 m g", m * g / 3), ("9.8 m", sp.Rational(981, 100) * m)):
        v = check(rounded, exact)  # a rounded constant is called that, not "a constant factor 0.999"
        assert (v.status, v.kind) == ("incorrect", "close") and "rounded?" in v.message, rounded
    v = check("x^3", x**2)
    assert v.kind == "wrong" and v.message == (
        "the answer is not equal to the expected one (stage: numeric comparison at 10 sample points)"
    )
    v = check("1", sp.Integer(0))
    assert v.kind == "should_be_zero"
    v = check("0", m * g)
    assert v.kind == "should_not_be_zero"


def test_matrix_feedback_names_the_entries():
    v = check("[[cos(theta), sin(theta)], [sin(theta), cos(theta)]]", R2)
    assert v.kind == "wrong_entries"
    assert [(e.row, e.col, e.kind) for e in v.entries] == [(1, 2, "sign_error")]
    v = check("[[cos(theta), -sin(theta)], [sin(theta), cos(2theta)]]", R2)
    assert [(e.row, e.col, e.kind) for e in v.entries] == [(2, 2, "wrong")] and "(2,2)" in v.message
    v = check("-[[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]", R2)
    assert v.kind == "sign_error" and len(v.entries) == 4
    v = check("2 [[cos(theta), -sin(theta)], [sin(theta), cos(theta)]]", R2)
    assert (v.kind, v.factor) == ("constant_factor", pytest.approx(2.0))
    v = check("[[0, omega_3, -omega_2], [-omega_3, 0, omega_1], [omega_2, -omega_1, 0]]", OMEGA_TILDE)
    assert v.kind == "sign_error"  # the zero diagonal is right, every other entry flipped
    v = check("[[1, -omega_3, omega_2], [omega_3, 0, -omega_1], [-omega_2, 2omega_1, 0]]", OMEGA_TILDE)
    kinds = {(e.row, e.col): (e.kind, e.factor) for e in v.entries}
    assert kinds == {(1, 1): ("should_be_zero", None), (3, 2): ("constant_factor", pytest.approx(2.0))}
    v = check("[[0, 0, omega_2], [omega_3, 0, -omega_1], [-omega_2, omega_1, 0]]", OMEGA_TILDE)
    assert [(e.row, e.col, e.kind) for e in v.entries] == [(1, 2, "should_not_be_zero")]


def test_shape_feedback():
    v = check("[x, y]", sp.Matrix([[x, y]]))
    assert v.kind == "shape"
    shapes = " (stage: comparing shapes)"
    assert v.message == "expected a 1×2 matrix (a row vector), got a 2×1 matrix (a column vector)" + shapes
    v = check("x", sp.Matrix([x, y]))
    assert v.message == "expected a 2×1 matrix (a column vector), got a scalar" + shapes
    v = check("[[x, y], [y, x]]", x)
    assert v.message == "expected a scalar, got a 2×2 matrix" + shapes


def test_symbol_hints():
    v = check("m g l + x", m * g * l)
    assert any("contains x" in h for h in v.hints)
    v = check("m g", m * g * l)
    assert v.hints == ("the expected answer depends on l, which your answer does not contain",)
    assert check("m g l", m * g * l).hints == ()


def test_undefined_answers():
    v = check("log(x)", sp.log(x**2) / 2)  # x may be negative
    assert (v.status, v.kind) == ("incorrect", "undefined")
    v = check("1/(x - x + sin(0))", x)  # read as typed: undefined at every point, as in the browser
    assert (v.status, v.kind) == ("incorrect", "undefined")
    v = check("1/(2 - 2 + sin(0))", x)  # a constant divisor is computed exactly
    assert v.status == "invalid" and v.code == "undefined"


def test_invalid_answers_give_code_and_position():
    v = check("m*l*sin(thetta)", m * l * sp.sin(theta))
    assert (v.status, v.code, v.position) == ("invalid", "unknown_name", 8)
    assert "did you mean 'theta'?" in v.message and not v
    assert check("__import__('os')", x).code == "not_allowed"


# ------------------------------------------------------------------------------------------------
# Inconclusive numbers: the exact stage, the symbolic stage and the time bound
# ------------------------------------------------------------------------------------------------


def test_close_answers_are_decided_exactly():
    ill_conditioned = check("10^9*(cos(x)^2 + sin(x)^2) - 10^9 + x", x)  # correct, but noisy in doubles
    assert (ill_conditioned.status, ill_conditioned.method) == ("correct", "high_precision")
    rounded = check("x*(1 + 3*10^-7)", x)  # genuinely off by 3e-7
    assert (rounded.status, rounded.kind, rounded.method) == ("incorrect", "close", "high_precision")
    assert "3.0e-07" in rounded.message
    assert check("x*(1 + 3*10^-9)", x).status == "correct"  # within rtol = 1e-8
    assert check("x*(1 + 3*10^-9)", x, rtol=1e-10).status == "incorrect"


def test_symbolic_method_and_few_points():
    v = check("sin(theta)^2 + cos(theta)^2", sp.Integer(1), method="symbolic")
    assert (v.status, v.method) == ("correct", "symbolic")
    v = check("sin(theta)^2", sp.Integer(1), method="symbolic")
    assert v.status == "undecided"  # simplify cannot prove a difference: never "incorrect" from it
    # sqrt(1 - x^2) is defined on 1% of [0, 100]: too few points, so the symbolic stage decides
    v = check_equivalent("cos(0) sqrt(1 - x^2)", sp.sqrt(1 - x**2), [x], ranges={x: (0, 100)})
    assert (v.status, v.method) == ("correct", "symbolic")


def test_timeout_gives_undecided_within_the_bound():
    a, b, c, d = sp.symbols("a b c d", real=True)
    expanded = sp.expand((a + b + c + d) ** 12)
    start = time.monotonic()
    v = check_equivalent("(a+b+c+d)^12", expanded, [a, b, c, d], method="symbolic", timeout=0.5)
    elapsed = time.monotonic() - start
    assert v.status == "undecided" and "in time" in v.message
    assert elapsed < 0.5 + 5  # the bound is kept (the margin is for a loaded machine, not a speed goal)
    assert multiprocessing.active_children() == []  # the worker was killed


def test_the_exact_stage_decides_where_doubles_are_too_noisy():
    a, b, c, d = sp.symbols("a b c d", real=True)
    expanded = sp.expand((a + b + c + d) ** 12)
    v = check_equivalent("(a+b+c+d)^12", expanded, [a, b, c, d], timeout=60)  # time enough on a loaded machine
    assert (v.status, v.method) == ("correct", "high_precision")
    assert check_equivalent("(a+b+c+d)^12 + 10^-3*a", expanded, [a, b, c, d], timeout=60).status == "incorrect"
    assert multiprocessing.active_children() == []


def test_bad_calls_raise():
    with pytest.raises(TypeError):
        check("x", "x")  # the expected answer is never text
    with pytest.raises(ValueError):
        check("x", x + sp.Symbol("z"))  # the expected answer uses a symbol the exercise lacks
    with pytest.raises(ValueError):
        check("x", x, method="guess")
    with pytest.raises(ValueError):
        check("x", x, n_points=0)


def test_verdict_text_and_dict():
    v = check("[[cos(theta), sin(theta)], [-sin(theta), cos(theta)]]", R2)
    text = str(v)
    assert text.startswith("incorrect: ") and "entry (1,2): looks like a sign error" in text
    d = v.as_dict()
    assert json.loads(json.dumps(d))["entries"][0] == {
        "row": 1,
        "col": 2,
        "kind": "sign_error",
        "message": "looks like a sign error",
        "factor": None,
    }


# ------------------------------------------------------------------------------------------------
# Sample points and the browser export
# ------------------------------------------------------------------------------------------------


def test_export_matches_an_independent_evaluation():
    expected = sp.Matrix([[m * l**2 * theta_dot, m * g * l * sp.sin(theta)], [0, 1 / (x - y)]])
    data = export_for_browser(expected, NAMES, n_points=6, seed=3)
    assert data["format"] == EXPORT_FORMAT and data["shape"] == [2, 2] and data["scalar"] is False
    assert json.loads(json.dumps(data)) == data
    assert data["symbols"] == list(NAMES) and data["aliases"] == {n: i for i, n in enumerate(NAMES)}
    assert set(data["expected_symbols"]) == {"m", "l", "theta_dot", "g", "theta", "x", "y"}
    assert len(data["points"]) == 6
    for point, values in zip(data["points"], data["values"]):
        subs = {NAMES[name]: sp.Float(v, 30) for name, v in zip(data["symbols"], point)}
        independent = [float(e.evalf(30, subs=subs)) for e in expected]
        assert values == pytest.approx(independent, rel=1e-12, abs=1e-15)
        assert point[data["symbols"].index("m")] > 0  # positive symbols get positive values
    again = export_for_browser(expected, NAMES, n_points=6, seed=3)
    assert again == data and export_for_browser(expected, NAMES, n_points=6, seed=4) != data


def test_sample_points_avoid_undefined_and_near_singular_values():
    data = export_for_browser(sp.sqrt(x) / (y - 1), {"x": x, "y": y}, n_points=10, seed=0)
    points = np.array(data["points"])
    assert (points[:, 0] > 0).all()  # sqrt(x) is undefined for negative x
    values = np.abs(np.array(data["values"])[:, 0])
    assert values.max() <= 1e6 * np.median(values)  # no point right next to y = 1
    ranged = export_for_browser(x, {"x": x}, n_points=5, ranges={"x": (10, 11)})
    assert all(10 <= p[0] <= 11 for p in ranged["points"])


def test_export_refuses_expected_answers_undefined_everywhere():
    with pytest.raises(ValueError):
        export_for_browser(sp.sqrt(-1 - x**2), {"x": x})


# ------------------------------------------------------------------------------------------------
# Structural checks
# ------------------------------------------------------------------------------------------------


def _rodrigues(axis: sp.Matrix, angle: sp.Expr) -> sp.Matrix:
    """R = I + sin φ K + (1 − cos φ) K² for a unit axis (written here independently of the Lie layer)."""
    a1, a2, a3 = axis
    K = sp.Matrix([[0, -a3, a2], [a3, 0, -a1], [-a2, a1, 0]])
    return sp.eye(3) + sp.sin(angle) * K + (1 - sp.cos(angle)) * K * K


def test_is_rotation():
    axis = sp.Matrix([1, 2, 2]) / 3
    assert is_rotation(_rodrigues(axis, theta))
    assert is_rotation(R2)
    assert is_rotation(np.eye(3))
    reflection = is_rotation(sp.diag(1, 1, -1))
    assert not reflection and "reflection" in reflection.message
    assert not is_rotation(2 * R2)
    assert not is_rotation(sp.Matrix([[1, theta], [0, 1]]))
    assert "2×2 or 3×3" in is_rotation(sp.eye(4)).message


def test_is_skew():
    assert is_skew(OMEGA_TILDE)
    assert is_skew(sp.Matrix([[0, -theta], [theta, 0]]))
    assert not is_skew(OMEGA_TILDE + sp.eye(3) * w1)
    assert not is_skew(sp.Matrix([[0, w1], [w1, 0]]))
    assert not is_skew(sp.Matrix([[0, 1, 2]]))


def test_is_symmetric_positive_definite():
    J1, J2, J3 = sp.symbols("J_1 J_2 J_3", positive=True)
    mass_matrix = sp.diag(m, m, m, J1, J2, J3)  # one block row of Eq. 40
    assert is_symmetric_positive_definite(mass_matrix)
    pendulum_on_cart = sp.Matrix([[m + J, m * l * sp.cos(theta)], [m * l * sp.cos(theta), m * l**2]])
    assert not is_symmetric_positive_definite(pendulum_on_cart, ranges={J: (-0.5, -0.1)})  # negative "mass"
    assert is_symmetric_positive_definite(pendulum_on_cart)  # det = m l² (J + m sin²θ) > 0
    assert not is_symmetric_positive_definite(sp.Matrix([[m, 1], [0, m]]))
    assert not is_symmetric_positive_definite(sp.Matrix([[m, 0], [0, -J]]))


# ------------------------------------------------------------------------------------------------
# Verdicts that mean what they say: π in the exact stage, "in time" only after a timeout, stages
# ------------------------------------------------------------------------------------------------


@pytest.mark.parametrize("expected", [sp.pi / 6, sp.pi * x / 3, sp.E * x, sp.Matrix([sp.pi, x])])
def test_keys_with_pi_or_e_are_decided_by_the_exact_stage(expected):
    key = expected.evalf(6)  # six digits: close, but not within rtol
    text = str(list(key)) if isinstance(key, sp.MatrixBase) else str(key)
    v = check(text, expected)
    assert (v.status, v.kind, v.method) == ("incorrect", "close", "high_precision"), v.message
    assert "rounded?" in v.message and "in time" not in v.message
    noisy = check("10^9*(cos(x)^2 + sin(x)^2) - 10^9 + pi/6", sp.pi / 6)  # right, but noisy in doubles
    assert (noisy.status, noisy.method) == ("correct", "high_precision"), noisy.message


def test_undecided_says_why_and_in_time_only_after_a_timeout(monkeypatch):
    import mfm_sym.exercises.equivalence as equivalence

    monkeypatch.setattr(equivalence, "_run_until", lambda deadline, args: ("done", ("undecided", None)))
    v = check("x*(1 + 3*10^-7)", x)
    assert v.status == "undecided" and "in time" not in v.message and "could not settle" in v.message
    monkeypatch.setattr(equivalence, "_run_until", lambda deadline, args: ("error", "MemoryError()"))
    v = check("x*(1 + 3*10^-7)", x)
    assert v.status == "undecided" and "in time" not in v.message and "failed" in v.message
    monkeypatch.setattr(equivalence, "_run_until", lambda deadline, args: ("timeout", None))
    v = check("x*(1 + 3*10^-7)", x)
    assert v.status == "undecided" and "in time" in v.message


def test_every_verdict_names_its_stage():
    cases = {
        "x +": "reading the answer",
        "[x, y]": "comparing shapes",
        "2 x": "numeric comparison at 10 sample points",
        "x": "numeric comparison at 10 sample points",
        "x*(1 + 3*10^-7)": "exact interval arithmetic at the sample points",
    }
    for text, stage in cases.items():
        v = check(text, x)
        assert v.message.endswith(f"(stage: {stage})"), (text, v.message)
        assert STAGES[v.method].format(n=10) == stage
    v = check("sin(theta)^2 + cos(theta)^2", sp.Integer(1), method="symbolic")
    assert v.message.endswith("(stage: symbolic simplification)")


# ------------------------------------------------------------------------------------------------
# Entries of a rotation matrix are sampled on SO(3): its identities are understood
# ------------------------------------------------------------------------------------------------

R = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"R{i + 1}{j + 1}", real=True))
R_NAMES = {str(s): s for s in R}


def check_R(text, expected, rotations=(R.tolist(),)):
    return check_equivalent(text, expected, {**R_NAMES, "x": x}, rotations=rotations)


def test_rotation_identities_are_understood_on_SO3():
    assert check_R("R11 R22 - R12 R21", R[2, 2]).status == "correct"  # cofactor: R = cof(R) on SO(3)
    assert check_R("R12 R23 - R13 R22", R[2, 0]).status == "correct"
    assert check_R("R11^2 + R21^2 + R31^2", sp.Integer(1)).status == "correct"  # RᵀR = I
    assert check_R("R11 R12 + R21 R22 + R31 R32", sp.Integer(0)).status == "correct"
    assert check_R("[[R11, R21, R31], [R12, R22, R32], [R13, R23, R33]] * [x, 0, 0]",
                   sp.Matrix([x * R[0, 0], x * R[0, 1], x * R[0, 2]])).status == "correct"
    det = sp.Matrix(R).det()
    assert check_R(str(det).replace("**", "^"), sp.Integer(1)).status == "correct"  # det R = 1
    assert check_R("[[R11, R12, R13], [R21, R22, R23], [R31, R32, R33]]^T [[R11, R12, R13], [R21, R22, R23], "
                   "[R31, R32, R33]]", sp.eye(3)).status == "correct"
    # and wrong answers stay wrong, without hints that treat the entries as independent
    v = check_R("R11 R22 + R12 R21", R[2, 2])
    assert v.status == "incorrect" and v.hints == ()
    assert check_R("-R33", R[2, 2]).kind == "sign_error"
    # without the declaration the entries are independent numbers
    assert check_R("R11 R22 - R12 R21", R[2, 2], rotations=()).status == "incorrect"


def test_sampled_rotations_are_rotations_and_exported_to_the_browser():
    data = export_for_browser(R[0, 0], {**R_NAMES}, 10, 3, rotations=[R.tolist()])
    assert sorted(data["rotation_symbols"]) == sorted(R_NAMES)
    for point in data["points"]:
        M = np.array([point[data["aliases"][f"R{i}{j}"]] for i in (1, 2, 3) for j in (1, 2, 3)]).reshape(3, 3)
        assert np.allclose(M.T @ M, np.eye(3), atol=1e-12) and np.linalg.det(M) == pytest.approx(1.0)
    a, b, c, d = sp.symbols("a b c d", real=True)
    planar = {"a": a, "b": b, "c": c, "d": d}
    assert check_equivalent("a^2 + c^2", sp.Integer(1), planar, rotations=[[[a, b], [c, d]]]).status == "correct"
    assert check_equivalent("-b", c, planar, rotations=[[[a, b], [c, d]]]).status == "correct"  # SO(2)
    with pytest.raises(ValueError, match="rotation"):
        check_equivalent("x", x, {"x": x}, rotations=[[[x]]])
    with pytest.raises(ValueError, match="not among"):
        check_equivalent("a", a, planar, rotations=[[[a, -b], [b, a]]])
