"""The exercise bank: every template's checker accepts rewritten correct answers and rejects wrong
ones, expected answers have the structure they claim, and many templates are compared with
independent derivations (closed forms, scipy, finite differences, Lagrange's equations)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad
from scipy.linalg import expm
from scipy.spatial.transform import Rotation

from mfm_sym.exercises import bank
from mfm_sym.exercises.bank import BankError, answer_text, exercise, list_exercises, structure_check
from mfm_sym.exercises.safe_parse import parse_answer

SEEDS = (0, 1)
ALL = list_exercises()
RNG = np.random.default_rng(2024)


def cases():
    return [pytest.param(i, s, id=f"{i}-{s}") for i in ALL for s in SEEDS]


# ------------------------------------------------------------------------------ helpers


def _entries(expr):
    return list(expr) if isinstance(expr, sp.MatrixBase) else [expr]


def _values(expr, ex, n=6, rng=None):
    """Values of ``expr`` at random points drawn like the checker's (an independent evaluation by
    lambdify, for deciding whether a perturbed answer really differs)."""
    rng = rng or np.random.default_rng(7)
    qs = list(ex.vocabulary.quantities)
    pts = []
    for q in qs:
        lo, hi = ex.ranges.get(q, (0.3, 1.7))
        pts.append(rng.uniform(lo, hi, n))
    f = sp.lambdify(qs, sp.Matrix(_entries(expr)), "numpy")
    out = [np.asarray(f(*[p[k] for p in pts]), dtype=float).ravel() for k in range(n)]
    return np.array(out)


def _differs(a, b, ex) -> bool:
    va, vb = _values(a, ex), _values(b, ex)
    scale = max(1.0, float(np.abs(vb).max()))
    return bool(np.abs(va - vb).max() > 1e-6 * scale)


def _some_symbol(ex):
    qs = list(ex.vocabulary.quantities)
    return qs[0] if qs else sp.Rational(7, 10)


def correct_rewrites(expected, ex) -> list[str]:
    """Correct answers written differently from the key, generated from the expected answer."""
    z = _some_symbol(ex)
    key = answer_text(expected)
    out = [key + " + 0" if not isinstance(expected, sp.MatrixBase) else key + " + 0*" + key]
    out.append(f"cos(0)*({key})")
    out.append(f"(sin({answer_text(z)})^2 + cos({answer_text(z)})^2)*({key})")
    out.append(answer_text(expected, order="rev-lex"))
    out.append(answer_text(expected.applyfunc(sp.expand) if isinstance(expected, sp.MatrixBase) else sp.expand(expected)))
    # half-angle identities: cos x = 1 - 2 sin²(x/2), sin x = 2 sin(x/2) cos(x/2)
    half = {}
    for f in sp.Matrix(_entries(expected)).atoms(sp.cos, sp.sin):
        x = f.args[0]
        half[f] = 1 - 2 * sp.sin(x / 2) ** 2 if isinstance(f, sp.cos) else 2 * sp.sin(x / 2) * sp.cos(x / 2)
    if half:
        rewritten = expected.xreplace(half)
        out.append(answer_text(rewritten))
    return out


def wrong_answers(expected, ex) -> list[tuple[str, str]]:
    """(label, text) of answers that differ from the expected one (checked independently)."""
    cands = []
    entries = _entries(expected)
    if any(e != 0 for e in entries):
        cands.append(("sign flipped", -expected))
        cands.append(("doubled", 2 * expected))
    if isinstance(expected, sp.MatrixBase):
        M = sp.Matrix(expected)
        k = int(RNG.integers(len(M)))
        M[k] = M[k] + 1
        cands.append((f"entry {k} shifted by 1", sp.ImmutableMatrix(M)))
        if M.rows == M.cols and M.rows > 1:
            cands.append(("transposed", sp.ImmutableMatrix(sp.Matrix(expected).T)))
        nz = [i for i, e in enumerate(entries) if e != 0]
        if nz:
            M2 = sp.Matrix(expected)
            M2[nz[0]] = -M2[nz[0]]
            cands.append((f"entry {nz[0]} sign", sp.ImmutableMatrix(M2)))
    else:
        cands.append(("shifted by 1", expected + 1))
        if expected == 0:
            cands.append(("a symbol added", expected + _some_symbol(ex) + 2))
    free = sorted(sp.Matrix(entries).free_symbols, key=str)
    if free:
        s = free[int(RNG.integers(len(free)))]
        cands.append((f"{s} scaled by 11/10", expected.xreplace({s: sp.Rational(11, 10) * s})))
    else:
        cands.append(("perturbed 1%", expected * sp.Rational(101, 100)))
    return [(label, answer_text(c)) for label, c in cands if _differs(c, expected, ex)]


# ------------------------------------------------------------------------------ the registry


def test_every_chapter_has_enough_exercises():
    chapters = {}
    for i in ALL:
        chapters.setdefault(i.split(".")[0], []).append(i)
    for k in range(2, 16):
        assert len(chapters.get(f"ch{k:02d}", [])) >= 3, f"chapter {k} has {chapters.get(f'ch{k:02d}')}"
    assert 1 <= len(chapters["ch01"]) <= 2
    assert set(chapters) == {f"ch{k:02d}" for k in range(1, 16)}


def test_contract_and_prefix_listing():
    ex = exercise("ch04.pendulum.B", seed=1)
    assert ex.parts == ["B"] and "theta" in ex.symbols and ex.prompt == ex._repr_markdown_()
    assert "$" in ex.prompt and "ch04.pendulum.B" in ex.prompt
    assert all(i.startswith("ch04.") for i in list_exercises(prefix="ch04."))
    assert list_exercises(prefix="ch99.") == []
    steps = exercise("ch04.pendulum.steps", 0)
    assert steps.parts == ["E", "Omega", "B", "M_star", "F_star"]


def test_unknown_ids_parts_and_seeds_are_named():
    with pytest.raises(BankError, match="no exercise 'ch04.pendulum.X'.*ch04.pendulum.B"):
        exercise("ch04.pendulum.X")
    with pytest.raises(BankError, match="seed"):
        exercise("ch04.pendulum.B", seed=-1)
    with pytest.raises(BankError, match="seed"):
        exercise("ch04.pendulum.B", seed="1")
    ex = exercise("ch04.pendulum.steps", 0)
    with pytest.raises(BankError, match="has parts"):
        ex.check("1")
    with pytest.raises(BankError, match="no part 'Q'"):
        ex.check("1", part="Q")
    with pytest.raises(BankError, match="no part"):
        ex.grade({"Q": "1"})


def test_variants_are_deterministic_and_vary():
    for i in ("ch04.pendulum.B", "ch07.chain.omega3", "ch12.simplified.ship_inertia"):
        a = bank.Exercise(bank.get_template(i), 3)
        b = bank.Exercise(bank.get_template(i), 3)
        assert a.prompt == b.prompt and a.params == b.params
        assert a.check_seed() == b.check_seed()
        prompts = {exercise(i, s).prompt for s in range(8)}
        assert len(prompts) > 1, f"{i}: every seed gives the same variant"
    assert bank.variant_seed(1, "s1", "ch04.pendulum.B") != bank.variant_seed(1, "s2", "ch04.pendulum.B")
    # SHA-256 based: a fixed value, the same on every machine and Python version
    assert bank.variant_seed(0, "alice", "ch04.pendulum.B") == int.from_bytes(
        __import__("hashlib").sha256(b"mfm-assignment|0|alice|ch04.pendulum.B").digest()[:4], "little")


def test_answer_text_round_trips_through_the_safe_parser():
    x, y = sp.symbols("x y", real=True)
    exprs = [sp.Abs(x) + sp.E * y, sp.sqrt(x) / 3, sp.Matrix([[x, y], [1, x**2]]), sp.Matrix([x, -y]),
             sp.Float("1.5e-20") * x, sp.atan2(y, x), sp.pi * x / 7]
    for e in exprs:
        back = parse_answer(answer_text(e), {"x": x, "y": y})
        diff = sp.simplify(sp.Matrix(_entries(back)) - sp.Matrix(_entries(e)))
        assert diff == sp.zeros(*diff.shape), e


# ------------------------------------------------------------------------------ every checker


@pytest.mark.parametrize("exercise_id, seed", cases())
def test_checker_accepts_rewrites_and_rejects_wrong_answers(exercise_id, seed):
    ex = exercise(exercise_id, seed)
    assert ex.prompt.strip() and ex.parts
    for part in ex.parts:
        expected = ex.expected(part)
        assert ex.check(ex.answer_text(part), part).status == "correct", (part, ex.answer_text(part))
        assert ex.check(expected, part).status == "correct"
        for text in correct_rewrites(expected, ex):
            v = ex.check(text, part, timeout=30)  # generous: a busy machine must not make it undecided
            assert v.status == "correct", (part, text[:200], str(v))
        wrongs = wrong_answers(expected, ex)
        assert len(wrongs) >= 2, f"{part}: too few perturbations differ from the answer"
        for label, text in wrongs:
            v = ex.check(text, part, timeout=30)
            assert v.status == "incorrect", (part, label, text[:200], str(v))
        assert ex.check("[[1, 2], [3]]", part).status == "invalid"
        assert ex.check("__import__('os')", part).status == "invalid"


@pytest.mark.parametrize("exercise_id, seed", cases())
def test_expected_answers_have_their_structure(exercise_id, seed):
    ex = exercise(exercise_id, seed)
    for name in ex.parts:
        part = ex.part(name)
        if part.structure:
            ok, what = structure_check(part.expected, part.structure, ex.vocabulary, ex.ranges)
            assert ok, f"{name} is not {what}"
        data = ex.export(name)
        assert data["points"] and len(data["values"]) == len(data["points"])
        assert "expected" not in data and "formula" not in str(data)


def _hostile_corpus():
    import importlib.util
    from pathlib import Path

    spec = importlib.util.spec_from_file_location("_hostile", Path(__file__).with_name("test_safe_parse.py"))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return [text for _, text in module.load_hostile_inputs()]


def test_hostile_answers_give_verdicts_not_exceptions(monkeypatch):
    """The parser's hostile corpus, typed into exercises: a verdict every time, never eval/exec,
    never correct, and quickly."""
    import time

    from evaluation_spy import spy_on_evaluation

    chosen = [(exercise(i, 0), part) for i, part in (("ch04.pendulum.steps", "E"), ("ch12.simplified.yaw_row", None),
                                                     ("ch06.rotation.rodrigues", None))]
    corpus = _hostile_corpus()
    calls = spy_on_evaluation(monkeypatch)
    for ex, part in chosen:
        exercise_id = ex.id
        for text in corpus:
            start = time.monotonic()
            v = ex.check(text, part)
            assert v.status in ("invalid", "incorrect", "undecided"), (exercise_id, text[:80], str(v))
            assert time.monotonic() - start < 10, (exercise_id, text[:80])
    assert calls == []


def test_structure_feedback_on_a_wrong_rotation():
    ex = exercise("ch06.rotation.sequence", 0)
    v = ex.check("[[1, 0, 0], [0, 1, 0], [0, 0, 2]]")
    assert v.status == "incorrect" and any("not a rotation matrix" in h for h in v.hints)
    v = exercise("ch05.cart.derivation", 0).check("[[1, 0], [0, -1]]", "M_star")
    assert any("positive definite" in h for h in v.hints)


def test_shapes_of_B_blocks():
    assert exercise("ch04.pendulum.B", 0).expected().shape == (3, 1)
    assert exercise("ch05.cart.derivation", 0).expected("B").shape == (6, 2)
    assert exercise("ch05.double.B", 0).expected().shape == (3, 2)
    for s in range(4):
        assert exercise("ch11.ship_crane.B_block", s).expected().shape in ((3, 3), (3, 1))


def test_multi_part_partial_credit():
    ex = exercise("ch04.pendulum.steps", 2)
    answers = {p: ex.answer_text(p) for p in ex.parts}
    answers["B"] = "[0, 0, 1]"
    answers["F_star"] = ""
    g = ex.grade(answers)
    assert g.max_score == 5 and g.score == 3
    assert g.verdicts["B"].status == "incorrect" and g.verdicts["F_star"].status == "invalid"
    combined = ex.check(answers)
    assert combined.status == "incorrect" and "3 of 5 parts correct" in combined.message
    assert ex.check({p: ex.answer_text(p) for p in ex.parts}).status == "correct"


# ------------------------------------------------------------------------------ independent references


def _num(expr, env):
    """Float value(s) of a sympy expression or matrix at a {Symbol: value} environment."""
    return np.array(sp.Matrix(_entries(expr)).xreplace({k: sp.Float(v) for k, v in env.items()}).evalf(), dtype=float)


def _env(ex, rng):
    return {q: (rng.uniform(*ex.ranges[q]) if q in ex.ranges else rng.uniform(-1.5, 1.5)) for q in ex.vocabulary.quantities}


def _sym(name):
    return sp.Symbol(name, real=True)


def _R2(a):
    return np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])


def _pendulum_reference(ex, env):
    """The centre-of-mass offset s from the variant's description ("0", "l", "-l", "a")."""
    return np.array([0.0 if c == "0" else (-1.0 if c.startswith("-") else 1.0) * env[_sym(c.lstrip("-"))]
                     for c in ex.params["offset"]])


@pytest.mark.parametrize("seed", range(4))
def test_pendulum_against_closed_forms(seed):
    rng = np.random.default_rng(seed)
    for i in ("ch04.pendulum.B", "ch04.pendulum.M_star", "ch04.pendulum.F_star", "ch04.pendulum.theta_ddot"):
        ex = exercise(i, seed)
        env = _env(ex, rng)
        full = {**{_sym(n): rng.uniform(0.5, 2) for n in ("l", "a", "m", "J", "g")}, **env}
        s = _pendulum_reference(ex, full)
        th = full.get(_sym("theta"), 0.0)
        h = 1e-6
        x = lambda a: _R2(a) @ s  # noqa: E731
        dx = (x(th + h) - x(th - h)) / (2 * h)
        m, J, g = full[_sym("m")], full[_sym("J")], full[_sym("g")]
        gdir = np.array(ex.params.get("gravity", (0, -1)), dtype=float)
        if i.endswith(".B"):
            ref = np.array([*dx, 1.0])
        elif i.endswith("M_star"):
            ref = np.array([J + m * s @ s])
        elif i.endswith("F_star"):
            ref = np.array([m * g * gdir @ dx])  # −dU/dθ with U = −m g·x_C
        else:
            ref = np.array([m * g * gdir @ dx / (J + m * s @ s)])
        got = _num(ex.expected(), full).ravel()
        assert np.allclose(got, ref, rtol=1e-6, atol=1e-8), (i, got, ref)


def _lagrange(positions, angles, masses, inertias, q, gravity_dir=(0, -1)):
    """M(q) and the generalized gravity force of planar bodies from their centre-of-mass positions
    and absolute angles (an independent derivation: no frames, no B)."""
    M = sp.zeros(len(q), len(q))
    G = sp.zeros(len(q), 1)
    for x, a, m, J in zip(positions, angles, masses, inertias):
        Jv = x.jacobian(q)
        Jw = sp.Matrix([a]).jacobian(q)
        M += m * Jv.T * Jv + J * Jw.T * Jw
        G += (m * sp.Matrix(gravity_dir).T * Jv).T * _sym("g")
    return sp.simplify(M), G


def _double_pendulum_lagrange():
    t1, t2, l1, l2, L1 = (_sym(n) for n in ("theta1", "theta2", "l1", "l2", "L1"))
    R = lambda a: sp.Matrix([[sp.cos(a), -sp.sin(a)], [sp.sin(a), sp.cos(a)]])  # noqa: E731
    x1 = R(t1) * sp.Matrix([0, -l1])
    x2 = R(t1) * sp.Matrix([0, -L1]) + R(t1 + t2) * sp.Matrix([0, -l2])
    return _lagrange([x1, x2], [t1, t1 + t2], [_sym("m1"), _sym("m2")], [_sym("J1"), _sym("J2")], [t1, t2])


def test_double_pendulum_entries_against_lagrange():
    M, _ = _double_pendulum_lagrange()
    rng = np.random.default_rng(5)
    for s in range(6):
        ex = exercise("ch05.double.M_star_entry", s)
        i, j = ex.params["entry"]
        env = {q: rng.uniform(0.5, 2) for q in M.free_symbols}
        assert np.allclose(_num(ex.expected(), env), _num(M[i - 1, j - 1], env), rtol=1e-10)


def test_arm_torque_against_lagrange():
    M, G = _double_pendulum_lagrange()
    t = _sym("t")
    q = [_sym("theta1"), _sym("theta2")]
    rng = np.random.default_rng(9)
    for s in range(4):
        ex = exercise("ch05.arm.joint_torque", s)
        moving, asked = ex.params["moving"], ex.params["asked"]
        w, beta = _sym("Omega_0"), _sym("beta")
        law = [w * t if k == moving else beta for k in (1, 2)]
        qf = sp.Matrix(law)
        qd, qdd = qf.diff(t), qf.diff(t, 2)
        Mt = M.xreplace(dict(zip(q, law)))
        # Lagrange: τ = M q̈ + (d/dt M) q̇ − ½ ∂(q̇ᵀ M q̇)/∂q − G
        dM = Mt.diff(t)
        quad_terms = sp.Matrix([(qd.T * M.diff(qk) * qd)[0] / 2 for qk in q]).xreplace(dict(zip(q, law)))
        tau = Mt * qdd + dM * qd - quad_terms - G.xreplace(dict(zip(q, law)))
        env = {x: rng.uniform(0.3, 1.7) for x in ex.vocabulary.quantities}
        assert np.allclose(_num(ex.expected(), env), _num(tau[asked - 1], env), rtol=1e-9)


def test_cart_pendulum_against_lagrange():
    x, th, l = _sym("x"), _sym("theta"), _sym("l")
    rng = np.random.default_rng(3)
    for s in range(3):
        ex = exercise("ch05.cart.derivation", s)
        sign = ex.params["offset_sign"]
        R = sp.Matrix([[sp.cos(th), -sp.sin(th)], [sp.sin(th), sp.cos(th)]])
        x1 = sp.Matrix([x, 0])
        x2 = x1 + R * sp.Matrix([0, sign * l])
        M, G = _lagrange([x1, x2], [0 * x, th], [_sym("M"), _sym("m")], [_sym("J0"), _sym("J")], [x, th])
        env = _env(ex, rng)
        assert np.allclose(_num(ex.expected("M_star"), env), _num(M, env), rtol=1e-10)
        assert np.allclose(_num(ex.expected("F_star"), env), _num(G, env), rtol=1e-10)
        qd = sp.Matrix([_sym("x_dot"), _sym("theta_dot")])
        coriolis = sp.Matrix([sum((M[k, i].diff([x, th][j]) - M[i, j].diff([x, th][k]) / 2) * qd[i] * qd[j]
                                  for i in range(2) for j in range(2)) for k in range(2)])
        assert np.allclose(_num(ex.expected("N_star_qdot"), env), _num(coriolis, env), rtol=1e-10)


def _tilde(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


_E = {1: np.array([1.0, 0, 0]), 2: np.array([0, 1.0, 0]), 3: np.array([0, 0, 1.0])}


def _rot(axis, angle):
    return Rotation.from_rotvec(np.asarray(axis, dtype=float) * angle).as_matrix()


def test_rotations_against_scipy():
    rng = np.random.default_rng(11)
    for s in range(5):
        ex = exercise("ch06.rotation.axis_angle", s)
        n = np.array([float(sp.sympify(c)) for c in ex.params["axis"]])
        th = rng.uniform(-3, 3)
        assert np.allclose(_num(ex.expected(), {_sym("theta"): th}).reshape(3, 3), _rot(n, th), atol=1e-12)
        ex = exercise("ch06.rotation.rodrigues", s)
        w = np.array([float(sp.sympify(c)) for c in ex.params["omega"]])
        assert np.allclose(_num(ex.expected(), {}).reshape(3, 3), expm(_tilde(w)), atol=1e-12)
        ex = exercise("ch06.rotation.sequence", s)
        i, j = ex.params["axes"]
        a, b = rng.uniform(-3, 3, 2)
        got = _num(ex.expected(), {_sym("alpha"): a, _sym("beta"): b}).reshape(3, 3)
        assert np.allclose(got, _rot(_E[i], a) @ _rot(_E[j], b), atol=1e-12)
        ex = exercise("ch06.rotation.angle", s)
        n = np.array([float(sp.sympify(c)) for c in ex.params["axis"]])
        R = _rot(n, float(sp.sympify(ex.params["angle"])))
        assert np.isclose(float(ex.expected()), Rotation.from_matrix(R).magnitude(), atol=1e-12)


def test_body_angular_velocities_by_finite_differences():
    rng = np.random.default_rng(12)
    h = 1e-6
    for s in range(5):
        ex = exercise("ch06.rotation.body_omega", s)
        i, j = ex.params["axes"]
        q, qd = rng.uniform(-2, 2, 2), rng.uniform(-2, 2, 2)
        Rf = lambda q: _rot(_E[i], q[0]) @ _rot(_E[j], q[1])  # noqa: E731
        Rdot = (Rf(q + h * qd) - Rf(q - h * qd)) / (2 * h)
        W = Rf(q).T @ Rdot
        env = {_sym("q1"): q[0], _sym("q2"): q[1], _sym("q1_dot"): qd[0], _sym("q2_dot"): qd[1]}
        assert np.allclose(_num(ex.expected(), env).ravel(), [W[2, 1], W[0, 2], W[1, 0]], atol=1e-7)
    for s in range(5):
        ex = exercise("ch07.chain.omega3", s)
        axes = ex.params["axes"]
        q, qd = rng.uniform(-2, 2, 3), rng.uniform(-2, 2, 3)
        Rf = lambda q: _rot(_E[axes[0]], q[0]) @ _rot(_E[axes[1]], q[1]) @ _rot(_E[axes[2]], q[2])  # noqa: E731
        W = Rf(q).T @ ((Rf(q + h * qd) - Rf(q - h * qd)) / (2 * h))
        env = {**{_sym(f"theta{k + 1}"): q[k] for k in range(3)}, **{_sym(f"theta{k + 1}_dot"): qd[k] for k in range(3)}}
        assert np.allclose(_num(ex.expected(), env).ravel(), [W[2, 1], W[0, 2], W[1, 0]], atol=1e-7)


def test_chain_positions_by_finite_differences():
    rng = np.random.default_rng(13)
    h = 1e-6
    for s in range(5):
        ex = exercise("ch07.chain.xdot2", s)
        a1, a2 = ex.params["axes"]
        l1, L1, l2 = rng.uniform(0.5, 2, 3)
        xc = lambda q: _rot(_E[a1], q[0]) @ np.array([0, 0, -L1]) + (  # noqa: E731
            _rot(_E[a1], q[0]) @ _rot(_E[a2], q[1]) @ np.array([0, 0, -l2]))
        q, qd = rng.uniform(-2, 2, 2), rng.uniform(-2, 2, 2)
        ref = (xc(q + h * qd) - xc(q - h * qd)) / (2 * h)
        env = {_sym("theta1"): q[0], _sym("theta2"): q[1], _sym("theta1_dot"): qd[0], _sym("theta2_dot"): qd[1],
               _sym("l1"): l1, _sym("L1"): L1, _sym("l2"): l2}
        assert np.allclose(_num(ex.expected(), env).ravel(), ref, atol=1e-7)
        ex = exercise("ch07.chain.E2", s)
        a1, a2 = ex.params["axes"]
        E = _num(ex.expected(), {**env}).reshape(4, 4)
        assert np.allclose(E[:3, :3], _rot(_E[a1], q[0]) @ _rot(_E[a2], q[1]), atol=1e-12)
        assert np.allclose(E[:3, 3], xc(q), atol=1e-12)


def test_restriction_is_omega_cross_delta_pi():
    rng = np.random.default_rng(14)
    for s in range(5):
        ex = exercise("ch08.variations.restriction", s)
        env = {q: rng.uniform(-2, 2) for q in ex.vocabulary.quantities}
        by_name = {sp.Symbol(k.name): sp.Float(v) for k, v in env.items()}  # params are text: plain symbols
        w = np.array([float(sp.sympify(c).xreplace(by_name)) for c in ex.params["omega"]])
        dp = np.array([env[_sym(f"deltapi_{k}")] for k in (1, 2, 3)])
        dpd = np.array([env[_sym(f"deltapi_dot_{k}")] for k in (1, 2, 3)])
        assert np.allclose(_num(ex.expected(), env).ravel(), dpd + np.cross(w, dp), atol=1e-12)


def test_euler_equations_closed_form():
    rng = np.random.default_rng(15)
    for s in range(5):
        ex = exercise("ch09.euler.torque_free", s)
        J = np.array(ex.params["moments"], dtype=float)
        w = rng.uniform(-2, 2, 3)
        ref = np.array([(J[1] - J[2]) * w[1] * w[2] / J[0], (J[2] - J[0]) * w[2] * w[0] / J[1],
                        (J[0] - J[1]) * w[0] * w[1] / J[2]])
        env = {_sym(f"omega1_{k + 1}"): w[k] for k in range(3)}
        assert np.allclose(_num(ex.expected(), env).ravel(), ref, atol=1e-12)
        ex = exercise("ch09.euler.with_moment", s)
        J = rng.uniform(0.5, 2, 3)
        mu = rng.uniform(-2, 2)
        Mv = np.zeros(3)
        Mv[ex.params["axis"] - 1] = mu
        ref = (Mv - np.cross(w, J * w)) / J
        env.update({_sym(f"J{k + 1}"): J[k] for k in range(3)})
        env[_sym("Mu")] = mu
        assert np.allclose(_num(ex.expected(), env).ravel(), ref, atol=1e-12)


def test_parallel_axis_and_heavy_top():
    rng = np.random.default_rng(16)
    for s in range(5):
        ex = exercise("ch09.rigid.offset_M_star", s)
        m, l, J = rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.5, 2, 3)
        c = np.array([float(sp.sympify(v).subs(sp.Symbol("l"), l)) for v in ex.params["offset"]])
        ref = np.diag(J) + m * (c @ c * np.eye(3) - np.outer(c, c))
        env = {_sym("m"): m, _sym("l"): l, **{_sym(f"J{k + 1}"): J[k] for k in range(3)}}
        assert np.allclose(_num(ex.expected(), env).reshape(3, 3), ref, atol=1e-12)
    for s in range(5):
        axis = exercise("ch10.top.M_star", s).params["axis"]
        m, l, A, C, g = rng.uniform(0.5, 2, 5)
        c = l * _E[axis]
        Jd = np.full(3, A)
        Jd[axis - 1] = C
        env = {_sym("m"): m, _sym("l"): l, _sym("A"): A, _sym("C"): C, _sym("g"): g}
        ref_M = np.diag(Jd) + m * (c @ c * np.eye(3) - np.outer(c, c))
        assert np.allclose(_num(exercise("ch10.top.M_star", s).expected(), env).reshape(3, 3), ref_M)
        R = Rotation.random(random_state=s).as_matrix()
        env_R = {**env, **{_sym(f"R1_{i + 1}{j + 1}"): R[i, j] for i in range(3) for j in range(3)}}
        ex = exercise("ch10.top.F_star", s)
        if ex.params["axis"] == axis:
            torque = np.cross(c, R.T @ np.array([0, 0, -m * g]))
            assert np.allclose(_num(ex.expected(), env_R).ravel(), torque, atol=1e-12)
        w = rng.uniform(-2, 2, 3)
        env_w = {**env_R, **{_sym(f"omega1_{k + 1}"): w[k] for k in range(3)}}
        ex = exercise("ch10.top.energy", s)
        if ex.params["axis"] == axis:
            energy = 0.5 * w @ ref_M @ w + m * g * (R @ c)[2]
            assert np.isclose(float(_num(ex.expected(), env_w)[0, 0]), energy)
        ex = exercise("ch10.top.velocity_term", s)
        if ex.params["axis"] == axis:
            assert np.allclose(_num(ex.expected(), env_w).ravel(), np.cross(w, ref_M @ w), atol=1e-12)


def test_ship_crane_angular_velocities():
    rng = np.random.default_rng(17)
    for s in range(4):
        ex = exercise("ch11.ship_crane.omega", s)
        w1, phi, xi, phid, xid = rng.uniform(-2, 2, 3), *rng.uniform(-2, 2, 4)
        w2 = _rot(_E[3], phi).T @ w1 + phid * _E[3]
        w3 = _rot(_E[2], xi).T @ w2 + xid * _E[2]
        env = {**{_sym(f"omega1_{k + 1}"): w1[k] for k in range(3)}, _sym("phi"): phi, _sym("xi"): xi,
               _sym("phi_dot"): phid, _sym("xi_dot"): xid}
        ref = w2 if ex.params["body"] == 2 else w3
        assert np.allclose(_num(ex.expected(), env).ravel(), ref, atol=1e-12)


def test_ship_inertia_corrected_axes_match_the_thesis_module():
    from mfm_sym.exercises.templates.ch12_simplified import cuboid_inertia
    from mfm_sym.thesis.parameters import ship_inertia

    J = cuboid_inertia(sp.Integer(4100), sp.Integer(85), sp.Integer(22), sp.Integer(10))
    assert np.allclose([float(v) for v in J], ship_inertia("corrected"), rtol=1e-14)
    ex = exercise("ch12.simplified.ship_inertia", 0)
    p = ex.params
    ref = [p["m"] * (p["w"] ** 2 + p["h"] ** 2) / 12, p["m"] * (p["d"] ** 2 + p["h"] ** 2) / 12,
           p["m"] * (p["d"] ** 2 + p["w"] ** 2) / 12]
    assert np.allclose([float(v) for v in ex.expected()], ref, rtol=1e-14)
    printed = f"[{p['m']}*({p['h']}^2+{p['d']}^2)/12, {p['m']}*({p['w']}^2+{p['d']}^2)/12, {p['m']}*({p['w']}^2+{p['h']}^2)/12]"
    assert ex.check(printed).status == "incorrect"  # Eq. 63 as printed


def test_yaw_row_against_euler_equations_of_each_body():
    """Σ over bodies of R_b (J_b ω̇_b + ω_b × J_b ω_b), third ship component (zero offsets, no
    external moment), with ω_b and ω̇_b from the joint laws; not the printed −0.658 ω1 ω2."""
    rng = np.random.default_rng(18)
    h = 1e-5
    for s in range(4):
        ex = exercise("ch12.simplified.yaw_row", s)
        massless, luffing = ex.params["massless_crane"], ex.params["luffing"]
        env = {q: rng.uniform(0.5, 2) if q in ex.ranges else rng.uniform(-1.5, 1.5) for q in ex.vocabulary.quantities}
        v = lambda n: env.get(_sym(n), 0.0)  # noqa: E731
        w1 = np.array([v(f"omega1_{k}") for k in (1, 2, 3)])
        w1d = np.array([v(f"omega1_{k}_dot") for k in (1, 2, 3)])
        phi, phid, xi = v("phi"), v("phi_dot"), v("xi")
        xid, xidd = (v("xi_dot"), v("xi_ddot")) if luffing else (0.0, 0.0)

        def state(dt):  # angles and ship rate at time t + dt (ω1 linear in t, φ̈ = 0)
            return phi + phid * dt, xi + xid * dt + xidd * dt**2 / 2, w1 + w1d * dt, xid + xidd * dt

        def omegas(dt):
            p, x, w, xd = state(dt)
            w2 = _rot(_E[3], p).T @ w + phid * _E[3]
            w3 = _rot(_E[2], x).T @ w2 + xd * _E[2]
            return w2, w3

        (w2, w3), (w2p, w3p), (w2m, w3m) = omegas(0), omegas(h), omegas(-h)
        w2d, w3d = (w2p - w2m) / (2 * h), (w3p - w3m) / (2 * h)
        J1 = np.array([v(f"J1{k}") for k in (1, 2, 3)])
        J3 = np.array([v(f"J3{k}") for k in (1, 2, 3)])
        total = J1 * w1d + np.cross(w1, J1 * w1)
        R21, R32 = _rot(_E[3], phi), _rot(_E[2], xi)
        total += R21 @ R32 @ (J3 * w3d + np.cross(w3, J3 * w3))
        if not massless:
            J2 = np.array([v(f"J2{k}") for k in (1, 2, 3)])
            total += R21 @ (J2 * w2d + np.cross(w2, J2 * w2))
        got = float(_num(ex.expected(), env)[0, 0])
        assert np.isclose(got, total[2], rtol=1e-6, atol=1e-7), (got, total[2])
        printed = "J13*omega1_3_dot + 0.658*J13*omega1_1*omega1_2"
        assert ex.check(printed).status == "incorrect"


def test_boom_angle_by_quadrature():
    rng = np.random.default_rng(19)
    for s in range(4):
        ex = exercise("ch12.simplified.boom_angle", s)
        A, f, t, x0 = rng.uniform(0.5, 2), rng.uniform(0.5, 2), rng.uniform(0.2, 5), rng.uniform(-1, 1)
        rate = (math.sin if ex.params["law"] == "sin" else math.cos)
        ref = quad(lambda u: A * rate(2 * math.pi * f * u), 0, t)[0] + (x0 if ex.params["start"] != "0" else 0)
        env = {_sym("A"): A, _sym("f"): f, _sym("t"): t, _sym("xi0"): x0}
        assert np.isclose(float(_num(ex.expected(), env)[0, 0]), ref, rtol=1e-9)


def test_hydrostatics_closed_forms():
    rng = np.random.default_rng(20)
    for s in range(4):
        ex = exercise("ch13.hydrostatic.heel", s)
        env = {q: rng.uniform(0.5, 2) for q in ex.vocabulary.quantities}
        v = lambda n: env[_sym(n)]  # noqa: E731
        lift = (v("m1") + v("m2") + v("m3")) * v("g") * v("hs")
        a = v("alpha")
        ref = [-lift * v("GMt") * math.sin(a), 0, 0] if ex.params["axis"] == 1 else [0, -lift * v("GMl") * math.sin(a), 0]
        assert np.allclose(_num(ex.expected(), env).ravel(), ref, atol=1e-12)
        ex = exercise("ch13.at_sea.heave_force", s)
        env = {q: rng.uniform(0.5, 2) for q in ex.vocabulary.quantities}
        ref = -env[_sym("k_heave")] * env[_sym("x1_3")] if ex.params["component"] == 3 else 0.0
        assert np.isclose(float(_num(ex.expected(), env)[0, 0]), ref)


def test_generated_code_answers_match_the_generated_module(tmp_path):
    from mfm_sym.codegen import generate
    from mfm_sym.exercises.templates.ch14_codegen import derived
    import importlib.util

    modules = {}

    def module(name):
        if name not in modules:
            path = generate(derived(name), "python", tmp_path / name)[0]
            spec = importlib.util.spec_from_file_location(f"gen_{name}", path)
            mod = importlib.util.module_from_spec(spec)
            spec.loader.exec_module(mod)
            modules[name] = mod
        return modules[name]

    for s in range(4):
        ex = exercise("ch14.codegen.state_index", s)
        mod = module(ex.params["model"])
        assert (mod.COORDINATES + mod.SPEEDS)[int(ex.expected())] == ex.params["name"]
        ex = exercise("ch14.codegen.parameter_index", s)
        assert module(ex.params["model"]).PARAMETERS[int(ex.expected())] == ex.params["name"]
        ex = exercise("ch14.codegen.mass_matrix_value", s)
        got = module(ex.params["model"]).mass_matrix(0.0, ex.params["q"], ex.params["p"])
        assert np.allclose(_num(ex.expected(), {}).reshape(np.shape(got)), got, rtol=1e-12)
        ex = exercise("ch14.codegen.forcing_value", s)
        got = module(ex.params["model"]).forcing(0.0, ex.params["q"], ex.params["u"], ex.params["p"])
        assert np.allclose(_num(ex.expected(), {}).ravel(), np.ravel(got), rtol=1e-12)


def test_notation_and_planar_frames_against_numpy():
    rng = np.random.default_rng(21)
    for s in range(5):
        ex = exercise("ch02.notation.cross", s)
        a = np.array(ex.params["a"], dtype=float)
        b = rng.uniform(-2, 2, 3)
        env = {_sym("x"): b[0], _sym("y"): b[1], _sym("z"): b[2]}
        assert np.allclose(_num(ex.expected(), env).ravel(), np.cross(a, b))
        ex = exercise("ch02.notation.tilde", s)
        env = {q: rng.uniform(-2, 2) for q in ex.vocabulary.quantities}
        by_name = {sp.Symbol(k.name): sp.Float(v) for k, v in env.items()}
        w = np.array([float(sp.sympify(c).xreplace(by_name)) for c in ex.params["omega"]])
        W = _num(ex.expected(), env).reshape(3, 3)
        c = rng.uniform(-2, 2, 3)
        assert np.allclose(W @ c, np.cross(w, c))
    h = 1e-6
    for s in range(5):
        ex = exercise("ch03.planar.Omega", s)
        t = sp.Symbol("t", real=True)
        locals_ = {"t": t, "sin": sp.sin, "cos": sp.cos}
        theta = sp.lambdify(t, sp.sympify(ex.params["theta"], locals=locals_))
        x = sp.lambdify(t, sp.Matrix([sp.sympify(c, locals=locals_) for c in ex.params["x"]]))

        def E(tv):
            out = np.eye(3)
            out[:2, :2] = _R2(float(theta(tv)))
            out[:2, 2] = np.asarray(x(tv), dtype=float).ravel()
            return out

        tv = rng.uniform(0.2, 3.0)
        ref = np.linalg.inv(E(tv)) @ (E(tv + h) - E(tv - h)) / (2 * h)
        assert np.allclose(_num(ex.expected(), {t: tv}).reshape(3, 3), ref, atol=1e-6)


def test_spring_in_Q_against_a_lagrangian_written_from_scratch():
    # The spring's moment in {Q} gives the same theta_ddot as Lagrange's equation with the spring
    # in U (and gravity in U too); counting the spring twice is judged wrong.
    theta, m, J, g, k = sp.symbols("theta m J g k", real=True)
    for seed in range(6):
        ex = exercise("ch04.pendulum.spring_in_Q", seed)
        s = sp.Matrix([parse_answer(c, {n: sp.Symbol(n, real=True) for n in ("a", "l")}) if c != "0" else 0
                       for c in ex.params["offset"]])
        x_C = sp.Matrix([[sp.cos(theta), -sp.sin(theta)], [sp.sin(theta), sp.cos(theta)]]) * s
        U = -m * g * sp.Matrix(ex.params["gravity"]).dot(x_C) + k * theta**2 / 2
        inertia = J + m * s.dot(s)
        expected = -U.diff(theta) / inertia
        assert ex.check(str(expected)).status == "correct", (seed, expected)
        twice = (-U.diff(theta) - k * theta) / inertia
        assert ex.check(str(twice)).status == "incorrect", seed
