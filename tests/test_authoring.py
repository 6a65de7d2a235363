"""Instructors' exercise files: the format, the course bank, the checker, the CLI and the sheets.

The example bank (``exercises/bank``) is checked against an independent Lagrange derivation; the
checker is shown to catch each kind of mistake with the file, line and part; course exercises
are graded, kept and regraded exactly as the built-in ones.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from mfm_sym import external_tools
from mfm_sym.exercises import bank
from mfm_sym.exercises.authoring import AuthoringError, parse_exercise_file, register_bank
from mfm_sym.exercises.authoring.checker import check_bank
from mfm_sym.exercises.authoring.latex_check import latex_problems

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE_BANK = ROOT / "exercises" / "bank"
CART = "course.incline_cart.steps"


@pytest.fixture(autouse=True)
def _own_registry(own_exercise_registry):
    """Course exercises registered by a test do not stay in the bank for other tests."""


def _sym(name):
    return sp.Symbol(name, real=True)


PENDULUM = '''
[exercise]
id = "course.pendulum.steps"
title = "A pendulum"
statement = """
A pendulum turns by $\\\\theta$ about the origin; its centre of mass is at $(0, -l)^T$ in its frame.
Mass $m$, moment of inertia $J$, gravity $g$ along $-\\\\mathbf{e}^I_2$.
"""

[draw]
k = { integer = [1, 3] }

[model]
dim = 2
parameters = { m = 1.0, J = 0.1, l = 0.5, g = 9.81 }
gravity = { magnitude = "g" }

[[model.body]]
name = "bob"
mass = "m"
inertia = "J"
cm_offset = [0, "-{{k}}*l"]
joint = { type = "revolute", coordinate = "theta" }

[[part]]
name = "M_star"
quantity = "M_star"
kind = "expression"
[[part.wrong]]
transform = "zero"
zero = ["J"]
feedback = "The moment of inertia is missing."

[[part]]
name = "B"
quantity = "B"
kind = "matrix"
[[part.wrong]]
transform = "transpose"
feedback = "You gave the transpose of $[B]$."
'''


def _write(folder: Path, text: str, name: str = "ex.toml") -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


# ------------------------------------------------------------------------------------ the example bank


def _lagrange_reference(ex):
    """M*, F* and N*q̇ of the cart on the incline from K and U written by hand (Lagrange)."""
    deg = ex.params["draws"]["rail"]["deg"]
    sign = -1 if ex.params["draws"]["rod"]["y"] == "-l" else 1
    x, th, xd, thd = _sym("x"), _sym("theta"), _sym("x_dot"), _sym("theta_dot")
    M, m, J, l, g = (_sym(n) for n in ("M", "m", "J", "l", "g"))
    a = sp.pi * deg / 180
    x1 = sp.Matrix([x * sp.cos(a), x * sp.sin(a)])
    x2 = x1 + sp.Matrix([[sp.cos(th), -sp.sin(th)], [sp.sin(th), sp.cos(th)]]) * sp.Matrix([0, sign * l])
    q, qd = [x, th], sp.Matrix([xd, thd])
    v1, v2 = x1.jacobian(q) * qd, x2.jacobian(q) * qd
    K = (M * v1.dot(v1) + m * v2.dot(v2) + J * thd**2) / 2
    U = g * (M * x1[1] + m * x2[1])
    Ms = sp.hessian(K, list(qd))
    F = -sp.Matrix([U.diff(c) for c in q])
    N = sp.Matrix([sum((Ms[k, i].diff(q[j]) - Ms[i, j].diff(q[k]) / 2) * qd[i] * qd[j]
                       for i in range(2) for j in range(2)) for k in range(2)])
    return Ms, F, N


def test_example_bank_passes_the_checker_and_matches_lagrange():
    reports = check_bank(EXAMPLE_BANK, seeds=4)
    assert [r.exercise_id for r in reports] == [CART]
    assert reports[0].ok, [str(p) for p in reports[0].problems]
    assert reports[0].distinct >= 3 and reports[0].wrong_answers == 4
    register_bank(EXAMPLE_BANK)
    rng = np.random.default_rng(7)
    names = ["x", "theta", "x_dot", "theta_dot", "M", "m", "J", "l", "g"]
    seen = set()
    for seed in range(4):
        ex = bank.exercise(CART, seed)
        seen.add((ex.params["draws"]["rail"]["deg"], ex.params["draws"]["rod"]["y"]))
        Ms, F, N = _lagrange_reference(ex)
        from mfm_sym.exercises.authoring.banks import course_file
        from mfm_sym.exercises.authoring.fileformat import _derive, substitute

        ef = course_file(CART)
        dm = _derive(ef, substitute(ef.data, ex.params["draws"], ef)["model"])
        for _ in range(3):
            env = {_sym(n): float(v) for n, v in zip(names, rng.uniform(0.3, 1.5, len(names)))}
            ev = lambda e: np.array(sp.N(sp.Matrix(e).xreplace(env)), dtype=float)  # noqa: E731
            assert np.allclose(ev(ex.expected("M_star")), ev(Ms), rtol=1e-10)
            assert np.allclose(ev(ex.expected("F_star")), ev(F), rtol=1e-10)
            assert np.allclose(ev(dm.N_star_qdot), ev(N), rtol=1e-10, atol=1e-12)
        # the number part: M* q̈ = F* − N* q̇ solved at rest, θ = 0 and the stated values
        at = {_sym("theta"): 0, _sym("x_dot"): 0, _sym("theta_dot"): 0, _sym("M"): 2, _sym("m"): 0.5,
              _sym("J"): 0.02, _sym("l"): 0.4, _sym("g"): 9.81}
        qdd = np.linalg.solve(np.array(Ms.xreplace(at), dtype=float), np.array((F - N).xreplace(at), dtype=float))
        assert float(ex.expected("x_ddot")) == pytest.approx(qdd[0, 0], rel=1e-12)
        assert ex.check(f"{qdd[0, 0]:.4f}", "x_ddot").status == "correct"
    assert len(seen) >= 3


def test_named_wrong_answers_get_their_feedback():
    register_bank(EXAMPLE_BANK)
    ex = bank.exercise(CART, 1)
    M_without_J = bank.answer_text(ex.expected("M_star").xreplace({_sym("J"): 0}))
    v = ex.check(M_without_J, "M_star")
    assert v.status == "incorrect" and v.message.startswith("The rod's moment of inertia $J$ is missing")
    v = ex.check(bank.answer_text(-ex.expected("F_star")), "F_star")
    assert v.status == "incorrect" and "Gravity acts along" in v.message
    v = ex.check(bank.answer_text(2 * ex.expected("F_star")), "F_star")   # not a named mistake
    assert v.status == "incorrect" and "Gravity" not in v.message
    assert ex.check(ex.answer_text("F_star"), "F_star").status == "correct"
    assert ex.part("B_rod").hints and ex.grade({p: ex.answer_text(p) for p in ex.parts}).score == 6


# ------------------------------------------------------------------------------------ the checker


def _problems(folder: Path, seeds: int = 2) -> list[str]:
    return [str(p) for r in check_bank(folder, seeds=seeds) for p in r.problems]


def test_checker_passes_a_good_file_and_names_file_line_part_of_each_failure(tmp_path):
    _write(tmp_path / "good", PENDULUM)
    assert _problems(tmp_path / "good") == []

    # B of a single pendulum is 3x1, so its transpose differs; M* is a scalar: transposing it equals the key
    bad = PENDULUM.replace('transform = "zero"\nzero = ["J"]', 'transform = "transpose"')
    _write(tmp_path / "equal", bad)
    problems = _problems(tmp_path / "equal")
    assert len(problems) == 1 and "ex.toml:" in problems[0] and "part 'M_star'" in problems[0]
    assert "transpose: the key is a scalar" in problems[0]

    same = PENDULUM.replace('transform = "zero"\nzero = ["J"]', 'transform = "scale"\nfactor = 1')
    problems = _problems(_write(tmp_path / "same", same).parent)
    line = same.splitlines().index('transform = "scale"') + 1
    assert problems and problems[0].startswith(f"{tmp_path / 'same' / 'ex.toml'}:{line - 1}: part 'M_star'"), problems
    assert "equals the key" in problems[0]

    hidden = PENDULUM.replace("Mass $m$, moment of inertia $J$", "Mass $m$")
    problems = _problems(_write(tmp_path / "hidden", hidden).parent)
    assert any("part 'M_star'" in p and "uses J, which the statement never introduces" in p for p in problems)

    broken = PENDULUM.replace("$(0, -l)^T$", "$\\\\fracc{0}{l}$").replace("$-\\\\mathbf{e}^I_2$",
                                                                     "$-\\\\mathbf{e^I_2$")
    problems = _problems(_write(tmp_path / "latex", broken).parent)
    statement_line = broken.splitlines().index('statement = """') + 1
    assert any(p.startswith(f"{tmp_path / 'latex' / 'ex.toml'}:{statement_line}:") and "\\fracc" in p
               for p in problems), problems
    assert any("never closed" in p for p in problems)

    constant = PENDULUM.replace('cm_offset = [0, "-{{k}}*l"]', 'cm_offset = [0, "-l"]')
    problems = _problems(_write(tmp_path / "constant", constant).parent, seeds=3)
    assert any("seeds 0..14 all give the same variant" in p for p in problems), problems


@pytest.mark.parametrize("change, expected", [
    (('quantity = "B"', 'quantity = "Bee"'), "part 2 'B': quantity 'Bee' is not one of"),
    (('"-{{k}}*l"', '"-{{kk}}*l"'), "{{kk}} is not a draw"),
    (('kind = "expression"', 'kind = "rotation"'), "kind = 'rotation' but the key is 1×1"),
    (('transform = "transpose"', 'transform = "flip"'), "unknown transform 'flip'"),
    (('feedback = "You gave the transpose of $[B]$."', ''), "needs feedback"),
    (('cm_offset = [0, "-{{k}}*l"]', 'cm_offset = [0, "-{{k}}*__import__(1)"]'), "cm_offset"),
    (('mass = "m"', 'mass = "mm"'), "mass"),
])
def test_bad_files_are_refused_with_file_and_line(tmp_path, change, expected):
    text = PENDULUM.replace(*change)
    assert text != PENDULUM
    path = _write(tmp_path, text)
    try:
        ef = parse_exercise_file(text, path)
        bank.Exercise(ef.template(), 0)
    except AuthoringError as exc:
        message = str(exc)
    else:
        pytest.fail("no error")
    assert message.startswith(f"{path}:") and message.split(":")[1].isdigit(), message
    assert expected in message, message


def test_latex_check_finds_what_mathjax_would_refuse():
    assert latex_problems("Give $[B]$ and $\\dot{\\theta}_1$, $\\begin{bmatrix} a \\\\ b \\end{bmatrix}$.") == []
    assert any("never closed" in p for p in latex_problems("the angle $\\theta"))
    assert any("\\thetaa" in p for p in latex_problems("$\\thetaa$"))
    assert any("'{'" in p for p in latex_problems("$\\frac{a}{b$"))
    assert any("\\left" in p for p in latex_problems("$\\left( a$"))
    assert latex_problems("costs \\$5 and `$x` is code") == []


def test_files_are_data_nothing_is_evaluated(tmp_path, monkeypatch):
    """Reading, building and grading course exercises never calls eval, exec, sympify or parse_expr."""
    from evaluation_spy import spy_on_evaluation

    _write(tmp_path, PENDULUM.replace('"-{{k}}*l"', '"-{{k}}*l + 0*sin(0)"'))
    calls = spy_on_evaluation(monkeypatch)
    register_bank(tmp_path)
    ex = bank.exercise("course.pendulum.steps", 2)
    for text in ["__import__('os').system('true')", "lambda: 1", "theta.__class__", "[B]" * 500, "1" * 5000,
                 "exp(exp(exp(exp(99))))", ex.answer_text("B")]:
        v = ex.check(text, "B")
        assert v.status in ("invalid", "incorrect", "undecided", "correct")
    assert ex.check(ex.answer_text("B"), "B").status == "correct"
    assert calls == []


def test_course_ids_may_not_take_a_builtin_id(tmp_path):
    _write(tmp_path, PENDULUM.replace('id = "course.pendulum.steps"', 'id = "ch04.pendulum.B"'))
    with pytest.raises(AuthoringError, match="built-in exercise"):
        register_bank(tmp_path)


# ------------------------------------------------------------------------------------ CLI and workflow


def _mfm(*args, cwd: Path):
    return subprocess.run([sys.executable, "-m", "mfm_sym.cli", "exercises", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=300,
                          env={**__import__("os").environ, "PYTHONPATH": str(ROOT)})


def test_cli_new_check_list_show(tmp_path):
    run = _mfm("new", "course.dp.steps", "--model", "double_pendulum", "--out", tmp_path / "bank", cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    run = _mfm("check", tmp_path / "bank", "--seeds", "1", cwd=tmp_path)
    assert run.returncode == 0 and "1 of 1 exercise file(s) passed" in run.stdout, run.stdout + run.stderr
    path = tmp_path / "bank" / "dp_steps.toml"
    # F* of the double pendulum is all gravity: a negated key and gravity reversed are the same mistake
    path.write_text(path.read_text().replace('transform = "gravity_sign"', 'transform = "negate"')
                    + '\n[[part.wrong]]\ntransform = "gravity_sign"\nfeedback = "again"\n')
    run = _mfm("check", tmp_path / "bank", "--seeds", "1", cwd=tmp_path)
    assert run.returncode == 1 and "dp_steps.toml:" in run.stdout and "part 'F_star'" in run.stdout, run.stdout
    run = _mfm("list", "--bank", EXAMPLE_BANK, "--prefix", "course.", "--long", cwd=tmp_path)
    assert run.returncode == 0 and CART in run.stdout and "inclined" not in run.stderr
    run = _mfm("show", CART, "--bank", EXAMPLE_BANK, "--seed", "1", "--key", cwd=tmp_path)
    assert run.returncode == 0 and "Answer key:" in run.stdout and "M_star: [[M + m" in run.stdout, run.stdout


def test_set_file_bank_generate_grade_regrade_and_pdf(tmp_path):
    from mfm_sym.exercises.course.gradebook import Gradebook, grade_assignment, regrade
    from mfm_sym.exercises.course.inputs import InstructorError
    from mfm_sym.exercises.course.sheets import generate

    course = tmp_path / "course"
    shutil.copytree(EXAMPLE_BANK, course / "exercises")
    (course / "week1.toml").write_text('title = "Week 1"\nbank = ["exercises"]\n'
                                       f'exercises = ["{CART}", "ch04.pendulum.B"]\n')
    (course / "roster.csv").write_text("id,name\ns001,Ada Lovelace\n")
    result = generate(course / "week1.toml", course / "roster.csv", 5, course / "week1", pdf=True)
    manifest = json.loads((course / "week1" / "manifest.json").read_text())
    assert manifest["banks"] == ["bank/1-exercises"] and CART in manifest["exercise_files"]
    for pdf in ("s001.pdf", "key.pdf"):
        assert (course / "week1" / "pdf" / pdf).read_bytes()[:5] == b"%PDF-"
    assert course / "week1" / "pdf" / "s001.pdf" in result.files
    assert manifest["exercises"][0]["part_points"] == {"B_rod": 1, "M_star": 2, "F_star": 2, "x_ddot": 1}
    assert "Points: B_rod 1, M_star 2, F_star 2, x_ddot 1" in (course / "week1" / "students" / "s001.md").read_text()

    # the instructor edits the course file afterwards: grading uses the assignment's copy
    original = course / "exercises" / "cart_incline_pendulum.toml"
    original.write_text(original.read_text().replace("rises at", "climbs at"))
    register_bank(course / "exercises")
    submissions = tmp_path / "submitted"
    submissions.mkdir()
    shutil.copy(course / "week1" / "keys" / "s001.ipynb", submissions / "s001.ipynb")
    with Gradebook(tmp_path / "gb.sqlite") as gb:
        run = grade_assignment(gb, course / "week1", submissions)
        # the set's points per part times each part's points in the file (1, 2, 2, 1), plus 1 for ch04
        assert gb.totals(run.assignment)[0]["points"] == 7 and gb.totals(run.assignment)[0]["max_points"] == 7
        again = regrade(gb, run.assignment, exercise_id=CART, part="F_star")
        assert again.graded == [("s001", CART, "F_star")]
        from mfm_sym.exercises.course.feedback import write_feedback

        del bank._REGISTRY[CART]  # a new session: feedback reads the assignment's copy by itself
        written = write_feedback(gb, run.assignment, tmp_path / "feedback", with_key=True)
        assert "A cart with a pendulum on an inclined rail" in written.markdown[0].read_text()
    # otter-grader: the autograder carries the course bank; its verdict registers it from there
    import zipfile

    from mfm_sym.exercises.course.graders import otter_autograder, otter_verdict

    zip_path = otter_autograder(course / "week1", tmp_path / "autograder.zip")
    otter_dir = tmp_path / "otter"
    with zipfile.ZipFile(zip_path) as zf:
        assert "files/bank/1-exercises/cart_incline_pendulum.toml" in zf.namelist()
        for name in zf.namelist():
            if name.startswith("files/"):
                target = otter_dir / name[len("files/"):]
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(zf.read(name))
    shutil.copy(course / "week1" / "keys" / "s001.ipynb", otter_dir / "s001.ipynb")
    del bank._REGISTRY[CART]
    assert otter_verdict(CART, 3, otter_dir) == "correct"
    copy = course / "week1" / "bank" / "1-exercises" / "cart_incline_pendulum.toml"
    copy.write_text(copy.read_text().replace("rises at", "goes up at"))
    with Gradebook(tmp_path / "gb2.sqlite") as gb, pytest.raises(InstructorError, match="not the file the sheets"):
        grade_assignment(gb, course / "week1", submissions)


def test_pdf_sheet_has_name_id_numbered_parts_and_boxes():
    from mfm_sym.exercises.authoring.pdf import key_latex, markdown_to_latex, sheet_latex
    from mfm_sym.exercises.course.inputs import SetItem, Student

    register_bank(EXAMPLE_BANK)
    ex = bank.exercise(CART, 0)
    tex = sheet_latex("Exam & quiz #1", Student("s001", "Ada Lovelace"), [(SetItem(CART, 2), ex)])
    assert "Ada Lovelace" in tex and "\\texttt{s001}" in tex and "Exam \\& quiz \\#1" in tex
    assert all(f"\\textbf{{1.{j}}}" in tex for j in range(1, 5)) and tex.count("\\fbox{") == 4
    assert ex.answer_latex("M_star") not in tex
    assert ex.answer_latex("M_star") in key_latex("Exam", [(Student("s001"), [(SetItem(CART), ex)])])
    assert markdown_to_latex("**a** $x_1$ `t_1` θ̇ ²") == "\\textbf{a} $x_1$ \\texttt{t\\_1} $\\theta$ $^2$"


@pytest.mark.skipif(external_tools.find("node") is None, reason="node is not installed: the browser checker runs in node")
def test_widget_data_carries_the_named_mistakes_for_the_browser_checker():
    """The widget's data holds each named mistake's values (not a formula) at the key's sample points;
    the browser checker (run in node) finds a mistake there as the Python grader does."""
    from mfm_sym.exercises.web import widget_data, widget_html

    register_bank(EXAMPLE_BANK)
    data = widget_data(CART, seed=0, variants=1)
    part = next(p for p in data["variants"][0]["parts"] if p["name"] == "F_star")
    assert [w["name"] for w in part["wrong"]] == ["gravity with the wrong sign", "the rod's weight left out"]
    ex = bank.exercise(CART, 0)
    mistake = bank.answer_text(-ex.expected("F_star"))
    assert mistake not in json.dumps(data) and part["wrong"][0]["expected"]["points"] == part["expected"]["points"]
    runner = Path(bank.__file__).parent / "js" / "run_checks.js"
    cases = [{"text": mistake, "expected": part["expected"]}, {"text": mistake, "expected": part["wrong"][0]["expected"]},
             {"text": ex.answer_text("F_star"), "expected": part["wrong"][0]["expected"]}]
    out = external_tools.run("node", [str(runner)], input=json.dumps({"cases": cases}), timeout=120,
                             cwd=runner.parent, check=True)
    result = json.loads(out.stdout)
    assert [v["status"] for v in result["verdicts"]] == ["incorrect", "correct", "incorrect"]
    assert result["forbidden_calls"] == 0
    page = widget_html(CART, seed=0, variants=1, include_script=True)
    assert "part.wrong[i].feedback" in page and "mfm-hint-button" in page and "moves with the cart" in page


def test_pdf_refuses_tex_that_reads_or_writes_files():
    from mfm_sym.exercises.authoring.pdf import PDFError, markdown_to_latex

    for bad in ("$\\input{/etc/hostname}$", "$$\\immediate\\write18{ls}$$", "$\\catcode`\\{=12$", "$\\def\\x{1}$"):
        with pytest.raises(PDFError, match="which a sheet does not typeset"):
            markdown_to_latex("A statement " + bad)
    assert markdown_to_latex("$\\dot\\theta \\in \\mathbb{R}$, $\\det R = 1$") == "$\\dot\\theta \\in \\mathbb{R}$, $\\det R = 1$"


QUANTITY_PARTS = '''
[[part]]
name = "energy"
quantity = "energy"
[[part]]
name = "tau"
quantity = "joint_force"
coordinate = "theta"
[[part]]
name = "omega"
quantity = "omega"
body = "bob"
[[part]]
name = "xdot"
quantity = "xdot"
body = "bob"
kind = "vector"
[[part]]
name = "Q2"
quantity = "step"
step = "Applied forces and moments"
entry = 2
[[part]]
name = "L_num"
quantity = "lagrangian"
kind = "number"
at = { theta = 0.5, theta_dot = 2, m = 1.5, J = 0.1, l = 0.5, g = 9.81 }
'''


def test_quantities_by_name_against_closed_forms(tmp_path):
    """Energy, joint force, ω, ẋ, a derivation step's entry and a number at given values of a
    pendulum with its centre of mass at (0, −k l), against the textbook closed forms."""
    text = PENDULUM.replace("Mass $m$", "Rate $\\\\dot\\\\theta$, torque $\\\\tau$. Mass $m$") + QUANTITY_PARTS
    register_bank(_write(tmp_path, text).parent)
    assert _problems(tmp_path) == []
    th, thd, thdd, m, J, l, g = (_sym(n) for n in ("theta", "theta_dot", "theta_ddot", "m", "J", "l", "g"))
    for seed in range(3):
        ex = bank.exercise("course.pendulum.steps", seed)
        k = ex.params["draws"]["k"]
        r = k * l
        closed = {
            "energy": (J + m * r**2) * thd**2 / 2 - m * g * r * sp.cos(th),
            "tau": (J + m * r**2) * thdd + m * g * r * sp.sin(th),
            "omega": thd,
            "xdot": sp.Matrix([r * thd * sp.cos(th), r * thd * sp.sin(th)]),
            "Q2": -m * g,
        }
        for part, expected in closed.items():
            assert sp.simplify(sp.Matrix([ex.expected(part)]) - sp.Matrix([expected])).is_zero_matrix, (part, seed)
            assert ex.check(bank.answer_text(expected), part).status == "correct"
        at = {th: 0.5, thd: 2, m: 1.5, J: 0.1, l: 0.5, g: 9.81}
        lagrangian = float((((J + m * r**2) * thd**2 / 2 + m * g * r * sp.cos(th))).xreplace(at))
        assert float(ex.expected("L_num")) == pytest.approx(lagrangian, rel=1e-12)


def test_new_exercise_on_a_urdf_passes_the_checker(tmp_path):
    from mfm_sym.exercises.authoring.starter import new_exercise_file

    text = (Path(__file__).with_name("test_urdf.py")).read_text(encoding="utf-8")
    urdf = text[text.index('TWO_LINKS = """') + len('TWO_LINKS = """'):]
    (tmp_path / "arm.urdf").write_text(urdf[:urdf.index('"""')], encoding="utf-8")
    path = new_exercise_file("course.arm.steps", str(tmp_path / "arm.urdf"), tmp_path / "bank")
    assert 'urdf = "../arm.urdf"' in path.read_text()
    assert _problems(tmp_path / "bank", seeds=1) == []
    with pytest.raises(AuthoringError, match="exists already"):
        new_exercise_file("course.arm.steps", str(tmp_path / "arm.urdf"), tmp_path / "bank")
