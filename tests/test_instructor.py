"""Instructor tools: deterministic per-student variants, sheets and keys, and grading of a synthetic
class (correct, partly wrong, malformed, hostile, huge and missing submissions) through the
``mfm exercises`` command line. Nothing a student wrote is ever executed."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import nbformat
import pytest

from course_helpers import eval_exec_trap
from mfm_sym.exercises.course.sheets import fill_sheet
from mfm_sym.cli import main
from mfm_sym.exercises import exercise
from mfm_sym.exercises.bank import variant_seed
from mfm_sym.exercises.instructor import (
    ANSWER_TAG,
    InstructorError,
    SubmissionError,
    generate,
    grade,
    read_answers,
    read_roster,
    read_set,
)

REPO = Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "exercises"


@pytest.fixture(scope="module")
def assignment(tmp_path_factory):
    root = tmp_path_factory.mktemp("assignment")
    roster = root / "roster.csv"
    roster.write_text("id,name\n" + "".join(f"s{k:02d},Student {k}\n" for k in range(1, 9)), encoding="utf-8")
    out = root / "out"
    code = main(["exercises", "generate", "--set", str(EXAMPLES / "example_set.toml"), "--roster", str(roster),
                 "--seed", "2025", "--out", str(out)])
    assert code == 0
    return root, out, json.loads((out / "manifest.json").read_text())


def _fill(nb_path: Path, answers: dict, out: Path) -> None:
    fill_sheet(nb_path, answers, out, fence=False)  # typed over the fence, as a student may


def _key(manifest, sid):
    info = manifest["students"][sid]
    return {(e, p): exercise(e, info["variants"][e]).answer_text(p) for e in info["variants"] for p in info["parts"][e]}


def test_example_set_files_and_roster_parse():
    s = read_set(EXAMPLES / "example_set.toml")
    assert [i.exercise_id for i in s.items] == ["ch04.pendulum.steps", "ch05.double.M_star_entry",
                                                 "ch06.rotation.axis_angle"]
    assert s.items[1].points == 2 and s.title.startswith("Week 4")
    t = read_set(EXAMPLES / "example_set.txt")
    assert [(i.exercise_id, i.points) for i in t.items] == [("ch04.pendulum.B", 1.0), ("ch09.euler.torque_free", 2.0)]
    assert [s.id for s in read_roster(EXAMPLES / "example_roster.csv")] == ["s001", "s002", "s003"]


@pytest.mark.parametrize("text, message", [
    ("ch04.pendulum.Nope\n", "no exercise 'ch04.pendulum.Nope'"),
    ("ch04.pendulum.B 1 2\n", ":1: expected an exercise id"),
    ("ch04.pendulum.B -3\n", "points must be"),
    ("ch04.pendulum.B\nch04.pendulum.B\n", "listed twice"),
    ("# nothing\n", "lists no exercises"),
])
def test_bad_set_files_are_named(tmp_path, text, message):
    path = tmp_path / "set.txt"
    path.write_text(text)
    with pytest.raises(InstructorError, match=message):
        read_set(path)


def test_bad_rosters_are_named(tmp_path):
    for text, message in (("name\nAda\n", "column 'id'"), ("id\n../x\n", "must be 1-128"), ("id\na@b@c\n", "at most one '@'"), ("id\na\na\n", "twice")):
        path = tmp_path / "r.csv"
        path.write_text(text)
        with pytest.raises(InstructorError, match=message):
            read_roster(path)
    bad = tmp_path / "set.toml"
    bad.write_text('title = "x"\n[[exercise]]\nid = "ch04.pendulum.B"\nweight = 3\n')
    with pytest.raises(InstructorError, match="unknown keys"):
        read_set(bad)


def test_generation_is_deterministic_and_per_student(assignment, tmp_path):
    root, out, manifest = assignment
    again = tmp_path / "out"  # the same folder name: the assignment is named after it
    generate(EXAMPLES / "example_set.toml", root / "roster.csv", 2025, again)
    for name in ("manifest.json", "students/s01.ipynb", "students/s03.md", "keys/s05.md"):
        assert (out / name).read_bytes() == (again / name).read_bytes(), name
    seeds = manifest["students"]["s01"]["variants"]
    assert seeds["ch04.pendulum.steps"] == variant_seed(2025, "s01", "ch04.pendulum.steps")
    variants = {json.dumps(manifest["students"][s]["variants"], sort_keys=True) for s in manifest["students"]}
    assert len(variants) == len(manifest["students"])  # students get different variants
    other = tmp_path / "other_seed"
    generate(EXAMPLES / "example_set.toml", root / "roster.csv", 2026, other)
    assert (other / "manifest.json").read_text() != (out / "manifest.json").read_text()


def test_sheets_hold_prompts_and_answer_cells_but_no_keys(assignment):
    _, out, manifest = assignment
    nb = nbformat.read(str(out / "students" / "s02.ipynb"), as_version=4)
    nbformat.validate(nb)
    tags = [t for c in nb.cells for t in c.metadata.get("tags", [])]
    info = manifest["students"]["s02"]
    expected_tags = {f"{ANSWER_TAG}:{e}:{p}" for e in info["variants"] for p in info["parts"][e]}
    assert set(tags) == expected_tags
    answer_cells = [c for c in nb.cells if c.metadata.get("tags")]
    assert all(c.metadata["nbgrader"]["solution"] and c.metadata["nbgrader"]["grade"] for c in answer_cells)
    text = (out / "students" / "s02.md").read_text() + json.dumps(nb)
    for (e, p), key in _key(manifest, "s02").items():
        if len(key) > 12:
            assert key not in text, f"the key of {e}:{p} is in the student's sheet"
    for e, s in info["variants"].items():
        assert f"variant {s}" not in text
    key_md = (out / "keys" / "s02.md").read_text()
    assert all(k in key_md for k in _key(manifest, "s02").values())


HOSTILE = [
    "__import__('os').system('touch pwned')",
    "exec('import os')",
    "().__class__.__bases__[0].__subclasses__()",
    "lambda: 1",
    "9" * 5000,
    "(" * 3000,
    "x" * 30000,
]


@pytest.fixture(scope="module")
def graded(assignment, tmp_path_factory):
    root, out, manifest = assignment
    subs = tmp_path_factory.mktemp("submissions")
    students = out / "students"
    key = {sid: _key(manifest, sid) for sid in manifest["students"]}
    # s01: all correct
    _fill(students / "s01.ipynb", key["s01"], subs / "s01.ipynb")
    # s02: partly wrong (every other part answered wrongly), one part left as the placeholder
    wrong = {k: (key["s02"][k] if i % 2 == 0 else "[1, 2, 3]") for i, k in enumerate(sorted(key["s02"]))}
    wrong.pop(sorted(key["s02"])[-1])
    _fill(students / "s02.ipynb", wrong, subs / "s02.ipynb")
    # s03: malformed JSON
    (subs / "s03.ipynb").write_text('{"cells": [', encoding="utf-8")
    # s04: hostile text in every answer cell
    hostile = {k: HOSTILE[i % len(HOSTILE)] for i, k in enumerate(sorted(key["s04"]))}
    _fill(students / "s04.ipynb", hostile, subs / "s04.ipynb")
    # s05: a valid notebook without the answer cells, but with an answers = {...} cell (read, not run)
    nb = nbformat.v4.new_notebook()
    literal = {e: {p: key["s05"][(e, p)] for (e2, p) in key["s05"] if e2 == e} for (e, _) in key["s05"]}
    source = "import os\nos.system('touch pwned')\nanswers = " + repr(literal)
    nb.cells.append(nbformat.v4.new_code_cell(source))
    nbformat.write(nb, str(subs / "s05.ipynb"))
    # s06: a huge file; s07: JSON that is not a notebook; s08: nothing submitted
    (subs / "s06.ipynb").write_bytes(b'{"cells": [], "pad": "' + b"x" * 6_000_100 + b'"}')
    (subs / "s07.ipynb").write_text("[1, 2, 3]")
    # a stray file that matches nobody
    (subs / "unknown_person.ipynb").write_text("{}")
    out_csv = root / "grades.csv"
    with eval_exec_trap() as calls:
        code = main(["exercises", "grade", str(out), "--submissions", str(subs), "--out", str(out_csv)])
    assert code == 0
    with out_csv.open() as fh:
        rows = list(csv.DictReader(fh))
    with out_csv.with_name("grades_totals.csv").open() as fh:
        totals = {r["student_id"]: r for r in csv.DictReader(fh)}
    return rows, totals, manifest, calls


def _rows(rows, sid):
    return [r for r in rows if r["student_id"] == sid]


def test_correct_submission_gets_full_marks(graded):
    rows, totals, manifest, _ = graded
    assert all(r["status"] == "correct" for r in _rows(rows, "s01"))
    assert float(totals["s01"]["points"]) == float(totals["s01"]["max_points"]) > 0


def test_partly_wrong_submission_gets_partial_credit_with_feedback(graded):
    rows, totals, _, _ = graded
    mine = sorted(_rows(rows, "s02"), key=lambda r: (r["exercise_id"], r["part"]))
    statuses = [r["status"] for r in mine]
    assert "correct" in statuses and "incorrect" in statuses and statuses[-1] == "missing"
    assert 0 < float(totals["s02"]["points"]) < float(totals["s02"]["max_points"])
    assert all(r["feedback"] for r in mine if r["status"] != "correct")
    assert all(float(r["points"]) == 0 for r in mine if r["status"] != "correct")


def test_bad_submissions_are_reported_without_stopping_the_run(graded):
    rows, totals, manifest, _ = graded
    assert set(totals) == set(manifest["students"])
    for sid, why in (("s03", "not valid JSON"), ("s06", "too large"), ("s07", "no list of cells")):
        assert totals[sid]["submission"] == "error" and why in totals[sid]["note"], totals[sid]
        assert all(r["status"] == "error" and float(r["points"]) == 0 for r in _rows(rows, sid))
    assert totals["s08"]["submission"] == "missing"
    assert all(r["status"] == "missing" for r in _rows(rows, "s08"))


def test_hostile_answers_are_invalid_and_never_run(graded, assignment):
    rows, totals, _, calls = graded
    root, out, _ = assignment
    assert all(r["status"] in ("invalid", "incorrect") for r in _rows(rows, "s04")), _rows(rows, "s04")
    assert float(totals["s04"]["points"]) == 0
    assert calls == []
    assert not (Path.cwd() / "pwned").exists() and not (root / "pwned").exists()


def test_answers_dict_cell_is_read_not_executed(graded):
    rows, totals, _, calls = graded
    assert all(r["status"] == "correct" for r in _rows(rows, "s05")), _rows(rows, "s05")
    assert calls == []


def test_csv_cells_cannot_be_formulas(graded):
    rows, _, _, _ = graded
    assert all(not r["feedback"].startswith(("=", "+", "-", "@")) for r in rows)


def test_read_answers_forms(tmp_path):
    nb = nbformat.v4.new_notebook()
    cell = nbformat.v4.new_markdown_cell("```\n[l cos(theta), l sin(theta), 1]\n```")
    cell.metadata["tags"] = [f"{ANSWER_TAG}:ch04.pendulum.B:B"]
    nb.cells.append(cell)
    nb.cells.append(nbformat.v4.new_code_cell('answers = {"ch04.pendulum.M_star:M_star": "J + m l^2"}'))
    path = tmp_path / "a.ipynb"
    nbformat.write(nb, str(path))
    answers, _ = read_answers(path)
    assert answers == {("ch04.pendulum.B", "B"): "[l cos(theta), l sin(theta), 1]",
                       ("ch04.pendulum.M_star", "M_star"): "J + m l^2"}
    # a value that is not a literal costs that part only (nothing is run)
    nb.cells[1].source = ("answers = {'ch04.pendulum.M_star:M_star': open('/etc/passwd').read(), "
                          "'ch04.pendulum.F:F': 'm g'}")
    nbformat.write(nb, str(path))
    answers, _ = read_answers(path)
    assert ("ch04.pendulum.M_star", "M_star") not in answers and answers[("ch04.pendulum.F", "F")] == "m g"
    path.write_text("[1]")
    with pytest.raises(SubmissionError, match="no list of cells"):
        read_answers(path)


def test_email_logins_are_student_ids(tmp_path):
    path = tmp_path / "r.csv"
    path.write_text("email,name\nada@uni.example,Ada\nbob.smith+x@uni.example,Bob\n")
    assert [s.id for s in read_roster(path)] == ["ada@uni.example", "bob.smith+x@uni.example"]
    # a Canvas gradebook export, as Canvas writes it, and a Moodle participants list
    path.write_text("Student,ID,SIS User ID,SIS Login ID,Section,Week 1\n    Points Possible,,,,,10\n"
                    '"Lovelace, Ada",1234,s001,ada@uni.example,A,\n"Noether, Emmy",1235,s002,emmy@uni.example,A,\n')
    assert [(s.id, s.name) for s in read_roster(path)] == [("ada@uni.example", "Lovelace, Ada"),
                                                           ("emmy@uni.example", "Noether, Emmy")]
    path.write_text("First name,Surname,Email address\nAda,Lovelace,ada@uni.example\n")
    assert [(s.id, s.name) for s in read_roster(path)] == [("ada@uni.example", "Ada Lovelace")]


def test_nbgrader_layout_is_graded(assignment, tmp_path):
    root, out, manifest = assignment
    key = _key(manifest, "s03")
    folder = tmp_path / "submitted" / "s03" / "week4"
    folder.mkdir(parents=True)
    _fill(out / "students" / "s03.ipynb", key, folder / "week4.ipynb")
    report = grade(out, tmp_path / "submitted", tmp_path / "g.csv")
    mine = [r for r in report.rows if r["student_id"] == "s03"]
    assert mine and all(r["status"] == "correct" for r in mine)


def test_cli_errors_are_one_line(tmp_path, capsys):
    assert main(["exercises", "generate", "--set", str(tmp_path / "none.toml"), "--roster", "x.csv", "--seed", "1",
                 "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "cannot read the set file" in err
    assert main(["exercises", "grade", str(tmp_path), "--submissions", str(tmp_path), "--out",
                 str(tmp_path / "g.csv")]) == 2
    assert "manifest" in capsys.readouterr().err
    assert main(["exercises", "list", "--prefix", "ch04."]) == 0
    listed = capsys.readouterr().out.split()
    assert "ch04.pendulum.B" in listed and all(i.startswith("ch04.") for i in listed)
    assert main(["exercises", "show", "ch04.pendulum.B", "--seed", "1", "--key"]) == 0
    assert "Answer key" in capsys.readouterr().out
    assert main(["exercises", "show", "ch04.nothing"]) == 2
