"""The built-in bank written as exercise files: every file passes the checker, every built-in
id resolves and grades its own key, the converted templates are gone, the format's draws that
refer to earlier draws and the names offered per variant work, and the counts the
documentation states are those of the bank.

The references of the converted exercises (Lagrange, finite differences, closed forms) are in
tests/test_bank.py, run on the same ids.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from mfm_sym.exercises import bank
from mfm_sym.exercises.authoring import AuthoringError, parse_exercise_file
from mfm_sym.exercises.authoring.banks import exercise_files
from mfm_sym.exercises.authoring.checker import check_bank

ROOT = Path(__file__).resolve().parents[1]
BUILTIN = ROOT / "mfm_sym" / "exercises" / "builtin"
README = ROOT / "mfm_sym" / "exercises" / "README.md"

#: converted from Python templates; each must stay a file (the templates room only shrinks)
CONVERTED = {
    "ch04.pendulum.B", "ch04.pendulum.F_star", "ch04.pendulum.M_star", "ch04.pendulum.steps",
    "ch04.pendulum.theta_ddot", "ch05.arm.joint_torque", "ch05.cart.derivation", "ch05.double.B",
    "ch05.double.M_star_entry", "ch07.chain.B_block", "ch07.chain.E2", "ch07.chain.omega3", "ch07.chain.xdot2",
    "ch08.hamilton.velocity_term", "ch08.variations.D_block", "ch11.ship_crane.B_block",
    "ch11.ship_crane.crane_moment", "ch11.ship_crane.omega", "ch11.ship_crane.xdot2",
    "ch04.pendulum.spring_in_Q", "ch13.at_sea.heave_force", "ch13.hydrostatic.heel", "ch13.hydrostatic.moment",
    "ch09.euler.torque_free", "ch09.euler.with_moment", "ch09.rigid.kinetic_energy", "ch10.top.F_star",
    "ch10.top.M_star", "ch10.top.energy", "ch10.top.velocity_term", "ch12.simplified.M_star",
    "ch12.simplified.yaw_row", "ch06.rotation.axis_angle", "ch06.rotation.body_omega", "ch06.rotation.sequence",
    "ch03.planar.compose",
}


def _file_ids() -> list[str]:
    return [ef.id for ef in exercise_files(BUILTIN)]


def _is_file(exercise_id: str) -> bool:
    return bank.get_template(exercise_id).build.__qualname__.startswith("ExerciseFile.")


def test_the_whole_builtin_folder_passes_the_checker():
    """The bank's own files pass the checks a course's files do (three variants each)."""
    reports = check_bank(BUILTIN, seeds=3)
    assert {r.exercise_id for r in reports} >= CONVERTED
    assert all(r.ok for r in reports), [str(p) for r in reports for p in r.problems]
    ex = bank.exercise("ch04.pendulum.steps", 1)
    assert ex.part("E").structure == "frame_connection" and ex.part("Omega").structure == "omega_matrix"
    assert bank.get_template("ch04.pendulum.B").chapter == "ch04"


def test_every_builtin_id_resolves_and_a_file_grades_its_own_key():
    ids = bank.list_exercises()
    files = set(_file_ids())
    assert CONVERTED <= files
    assert files == {i for i in ids if _is_file(i)}, "a file's id is served by a Python template"
    for i in ids:
        assert bank.get_template(i).id == i
    for i in sorted(files):
        for seed in (0, 1):
            ex = bank.exercise(i, seed)
            grade = ex.grade({p: ex.answer_text(p) for p in ex.parts})
            assert grade.score == grade.max_score > 0, (i, seed, grade.verdicts)


def test_the_converted_templates_are_gone():
    """No template module still defines an id that a file now serves."""
    from mfm_sym.exercises import templates

    source = "\n".join((Path(templates.__file__).parent / f"{m}.py").read_text(encoding="utf-8")
                       for m in templates.CHAPTER_MODULES)
    registered = set(re.findall(r'@template\(\s*"([^"]+)"', source))
    assert not registered & set(_file_ids())


def test_the_documented_counts_are_the_bank_s():
    text = README.read_text(encoding="utf-8")
    ids = bank.list_exercises()
    files = [i for i in ids if _is_file(i)]
    m = re.search(r"(\d+) exercises, .*?:\s*(\d+) Python templates and (\d+) exercise files", text, re.S)
    assert m, "the README's bank paragraph states the counts"
    assert (int(m.group(1)), int(m.group(2)), int(m.group(3))) == (len(ids), len(ids) - len(files), len(files))
    m = re.search(r"stays Python\*\* \(the other (\d+) templates\)", text)
    assert m and int(m.group(1)) == len(ids) - len(files)
    table = text[m.end():].split("\n\n", 2)[1]
    listed = " ".join(row.split("|")[1] for row in table.splitlines()[2:])
    for i in ids:  # every template still in Python is named in the table, by id or by its prefix
        if not _is_file(i):
            prefix = i.rsplit(".", 1)[0] + ".*"
            assert i in listed or prefix in listed or i.split(".")[0] + ".*" in listed, i


CHAIN = '''
[exercise]
id = "course.chain.axes"
title = "Axes"
params = { axes = ["{{a1}}", "{{a2}}"], j = "{{j}}", side = "{{side.n}}" }
statement = """
Two links turn about $\\\\mathbf{e}_{{a1}}$ and $\\\\mathbf{e}_{{a2}}$; give column {{j}}.
"""

[draw]
a1 = { choice = [1, 2, 3] }
a2 = { choice = [1, 2, 3], exclude = ["{{a1}}"] }
k = { choice = [1, 2] }
j = { integer = [1, "{{k}}"] }
side = { choice = [{ b = true, n = "link1" }, { b = false, n = "link2" }] }

[model]
dim = 2
parameters = { m = 1.0, J = 0.1, l = 0.5 }
[[model.body]]
name = "link1"
mass = "m"
inertia = "J"
cm_offset = [0, "-l"]
joint = { type = "revolute", coordinate = "theta1" }
[[model.body]]
name = "link2"
parent = "link1"
mass = "m"
inertia = "J"
joint = { type = "revolute", coordinate = "theta2" }

[names]
l = { meaning = "the length l", positive = true, aliases = ["ell"] }
J = { meaning = "the inertia J", offer = "{{side.b}}" }

[[part]]
name = "B"
quantity = "B"
body = "{{side.n}}"
columns = "{{j}}"
kind = "vector"
'''


def _variants(text: str, tmp_path, seeds=range(12)):
    path = tmp_path / "axes.toml"
    path.write_text(text, encoding="utf-8")
    ef = parse_exercise_file(text, path)
    return [bank.Exercise(ef.template(), s) for s in seeds]


def test_draws_refer_to_earlier_draws_and_names_are_offered_per_variant(tmp_path):
    variants = _variants(CHAIN, tmp_path)
    assert all(ex.params["axes"][0] != ex.params["axes"][1] for ex in variants)
    assert len({tuple(ex.params["axes"]) for ex in variants}) > 2
    assert {ex.params["j"] for ex in variants} == {1, 2}
    for ex in variants:  # J is in no key: offered where the drawn side says so, and only there
        assert ("J" in ex.symbols) == (ex.params["side"] == "link1"), ex.params
    assert {ex.params["side"] for ex in variants} == {"link1", "link2"}
    with_l = [ex for ex in variants if "l" in ex.answer_text()]
    assert with_l and all(ex.check(ex.answer_text().replace("l", "ell")).status == "correct" for ex in with_l)
    # the same draws in the same order as a template's d.choice / d.integer calls
    d = bank.Draw("course.chain.axes", 5)
    a1 = d.choice([1, 2, 3])
    a2 = d.choice([a for a in (1, 2, 3) if a != a1])
    k = d.choice([1, 2])
    assert variants[5].params == {"axes": [a1, a2], "j": d.integer(1, k), "side": variants[5].params["side"]}


@pytest.mark.parametrize("change, expected", [
    (('exclude = ["{{a1}}"]', 'exclude = [1, 2, 3]'), "not enough left to choose from"),
    (('integer = [1, "{{k}}"]', 'integer = [1, "{{kk}}"]'), "{{kk}} is not a draw"),
    (('integer = [1, "{{k}}"]', 'integer = ["{{k}}", 0]'), "are not [lo, hi]"),
    (('aliases = ["ell"]', 'aliases = "ell"'), "aliases must be a list"),
    (('offer = "{{side.b}}"', 'offer = "yes"'), "offer is true, false"),
])
def test_bad_draw_references_and_names_are_refused_with_file_and_line(tmp_path, change, expected):
    text = CHAIN.replace(*change)
    assert text != CHAIN
    with pytest.raises(AuthoringError) as info:
        _variants(text, tmp_path, seeds=range(3))
    message = str(info.value)
    assert message.startswith(str(tmp_path / "axes.toml") + ":") and expected in message, message


TOP = '''
[exercise]
id = "course.top.parts"
title = "A top"
params = { order = ["{{ij.1.k}}", "{{ij.2.k}}"] }
statement = """
A top on its tip, centre of mass at $l$ along $\\\\mathbf{e}_{{ij.1.k}}$; the moments $A$, $C$, mass $m$, gravity $g$.
"""

[draw]
ij = { sample = [{ k = 1, c = ["l", 0, 0] }, { k = 2, c = [0, "l", 0] }, { k = 3, c = [0, 0, "l"] }], count = 2 }

[model]
dim = 3
parameters = { m = 1.0, A = 0.02, C = 0.04, l = 0.1, g = 9.81 }
gravity = { magnitude = "g" }
[[model.body]]
name = "top"
mass = "m"
inertia = ["A", "A", "C"]
cm_offset = "{{ij.1.c}}"
joint = { type = "spherical" }

[[part]]
name = "M_star"
quantity = "M_star"
kind = "matrix"
rotation_free = true

[[part]]
name = "F_star"
quantity = "F_star"
kind = "vector"
rotation_free = true

[[part]]
name = "energy"
quantity = "energy"
rotation_free = true
'''


def test_sample_draws_nested_placeholders_and_rotation_free(tmp_path):
    import sympy as sp

    variants = _variants(TOP, tmp_path, seeds=range(6))
    d = bank.Draw("course.top.parts", 4)
    assert variants[4].params["order"] == d.sample([1, 2, 3], 2)  # the call a template makes
    assert all(len(set(ex.params["order"])) == 2 for ex in variants)
    for ex in variants:
        rotation = {s for s in ex.vocabulary.quantities if s.name.startswith("R1_")}
        # M* of a spherical body does not depend on R on SO(3): written with R = I (diagonal here)
        M = ex.expected("M_star")
        assert not (M.free_symbols & rotation) and M.is_diagonal()
        k = ex.params["order"][0]
        m, l, A, C = (sp.Symbol(n, real=True) for n in ("m", "l", "A", "C"))
        # parallel axes: J + m (l² I − c cᵀ), nothing added along the offset c = l e_k
        parallel = [J + (0 if i == k - 1 else m * l**2) for i, J in enumerate((A, A, C))]
        assert [sp.simplify(M[i, i] - parallel[i]) for i in range(3)] == [0, 0, 0]
        # the gravity moment does depend on R: kept; the energy keeps R in U only
        assert ex.expected("F_star").free_symbols & rotation
        K, U = ex.expected("energy").as_independent(sp.Symbol("g", real=True))
        assert not (K.free_symbols & rotation) and U.free_symbols & rotation
        assert ex.check(ex.answer_text("M_star"), "M_star").status == "correct"


def test_a_sample_larger_than_its_list_is_refused(tmp_path):
    with pytest.raises(AuthoringError, match="not enough left to choose from"):
        _variants(TOP.replace("count = 2", "count = 4"), tmp_path, seeds=range(1))
    with pytest.raises(AuthoringError, match=r"\{\{ij.3\}\}: the drawn value .* has no element 3"):
        _variants(TOP.replace("{{ij.2.k}}", "{{ij.3.k}}"), tmp_path, seeds=range(1))
