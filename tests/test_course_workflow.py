"""A test course run end to end as an instructor would: a roster of six (an e-mail login and a
hostile name among them), two assignments, correct / partial / wrong / malformed / hostile
submissions, LMS-renamed files and duplicates, through generate → submit → grade → queue →
override → regrade → export (Canvas, Moodle) → feedback, on the ``mfm exercises`` command line.
Every answer a student gave is graded exactly once, and nothing a student wrote is executed."""

from __future__ import annotations

import csv
import json
import os
import sqlite3
from pathlib import Path

import nbformat
import pytest

from course_helpers import eval_exec_trap, fill, key
from mfm_sym.cli import main
from mfm_sym.exercises.course.selfcheck import check_notebook

ROSTER = ('id,name\ns001,Ada Lovelace\ns002,Carl Gauss\ns003,Sofya Kovalevskaya\n'
          'emmy@uni.example,Emmy Noether\ns005,"=HYPERLINK(""http://evil.example"",""x"")"\ns006,Absent Student\n')
HOSTILE = ["__import__('os').system('touch pwned')", "().__class__.__bases__[0].__subclasses__()",
           "exec('import os')", "(" * 3000, "x" * 30000, "lambda: 1"]
WEEK1 = "title = \"Week 1: the pendulum\"\n[[exercise]]\nid = \"ch04.pendulum.steps\"\n[[exercise]]\n" \
        "id = \"ch04.pendulum.B\"\npoints = 2\n"
WEEK2 = "title = \"Week 2: rigid bodies\"\nexercises = [\"ch09.euler.torque_free\", \"ch06.rotation.axis_angle\"]\n"


def mfm(*args) -> int:
    return main(["exercises", *map(str, args)])


@pytest.fixture(scope="module")
def course(tmp_path_factory):
    """The course folder after generate, submit and grade (both weeks)."""
    root = tmp_path_factory.mktemp("course")
    (root / "roster.csv").write_text(ROSTER, encoding="utf-8")
    (root / "week1.toml").write_text(WEEK1)
    (root / "week2.toml").write_text(WEEK2)
    cwd = Path.cwd()
    os.chdir(root)
    try:
        for week, seed in (("week1", 11), ("week2", 12)):
            assert mfm("generate", "--set", f"{week}.toml", "--roster", "roster.csv", "--seed", seed, "--out", week) == 0
        manifests = {w: json.loads((root / w / "manifest.json").read_text()) for w in ("week1", "week2")}
        keys = {w: {s: key(m, s) for s in m["students"]} for w, m in manifests.items()}
        given = {}  # (week, student) -> {(exercise, part): the text the student typed}
        for week in ("week1", "week2"):
            sheets, subs = root / week / "students", root / "collected" / week
            k = keys[week]
            # s001: all correct, the file renamed by the LMS
            given[week, "s001"] = k["s001"]
            fill(sheets / "s001.ipynb", k["s001"], subs / "lovelace_1234_5678_s001.ipynb")
            # s002: an older all-wrong file and a newer partly right one ("s002 (1).ipynb")
            old = fill(sheets / "s002.ipynb", {p: "0" for p in k["s002"]}, subs / "s002.ipynb")
            os.utime(old, (1_000_000, 1_000_000))
            partial = {p: (t if i % 2 == 0 else f"2*{t}" if t.startswith("[") else f"2*({t})")
                       for i, (p, t) in enumerate(k["s002"].items())}  # every other part wrong by a factor
            given[week, "s002"] = partial
            fill(sheets / "s002.ipynb", partial, subs / "s002 (1).ipynb")
            # s003: every answer wrong (a number where a matrix or expression is due)
            given[week, "s003"] = {p: "42" for p in k["s003"]}
            fill(sheets / "s003.ipynb", given[week, "s003"], subs / "s003.ipynb")
            # emmy@uni.example: answers = {...} below a %magic, one value a Python name, placeholders left
            parts = list(k["emmy@uni.example"].items())
            literal = ", ".join(f"{f'{e}:{p}'!r}: {t!r}" for (e, p), t in parts[1:])
            (e0, p0), _ = parts[0]
            source = f"%matplotlib inline\nE = 1\nanswers = {{{f'{e0}:{p0}'!r}: E, {literal}}}"
            given[week, "emmy@uni.example"] = dict(parts[1:])
            fill(sheets / "emmy@uni.example.ipynb", {}, subs / "Noether Emmy_987_assignsubmission_file_x.ipynb",
                 [source])
            # s005: hostile text in every answer cell
            given[week, "s005"] = {p: HOSTILE[i % len(HOSTILE)] for i, p in enumerate(k["s005"])}
            fill(sheets / "s005.ipynb", given[week, "s005"], subs / "s005.ipynb")
            # s006 hands in nothing (in week 1, a copy of s001's sheet under s006's name); a stray file
            (subs / "notes.ipynb").write_text("{}")
            if week == "week1":
                copy = fill(sheets / "s001.ipynb", k["s001"], subs / "s006.ipynb")
                os.utime(copy, (2_000_000, 2_000_000))
        (root / "collected" / "week2" / "s003.ipynb").write_text('{"cells": [')  # week 2: malformed JSON
        del given["week2", "s003"]
        with eval_exec_trap() as calls:
            for week in ("week1", "week2"):
                assert mfm("grade", week, "--submissions", f"collected/{week}") == 0
    finally:
        os.chdir(cwd)
    return root, manifests, keys, given, calls


def _db(root: Path):
    db = sqlite3.connect(str(root / "gradebook.sqlite"))
    db.row_factory = sqlite3.Row
    return db


def _rows(root, week, sid=None):
    with _db(root) as db:
        sql = "SELECT * FROM grades WHERE assignment=?" + (" AND student=?" if sid else "")
        return [dict(r) for r in db.execute(sql, (week, sid) if sid else (week,))]


def test_every_given_answer_is_graded_exactly_once(course):
    root, manifests, keys, given, calls = course
    for week, m in manifests.items():
        rows = _rows(root, week)
        for sid, info in m["students"].items():
            mine = {(r["exercise"], r["part"]): r for r in rows if r["student"] == sid}
            parts = {(e, p) for e in info["parts"] for p in info["parts"][e]}
            assert set(mine) == parts and len([r for r in rows if r["student"] == sid]) == len(parts)
            for part, text in given.get((week, sid), {}).items():
                assert mine[part]["answer"] == text, (week, sid, part)
                assert mine[part]["status"] != "missing", (week, sid, part)
    assert calls == [] and not (root / "pwned").exists()


def test_grades_by_kind_of_submission(course):
    root, manifests, keys, given, _ = course
    with _db(root) as db:
        totals = {(r[0], r[1]): (r[2], r[3]) for r in db.execute(
            "SELECT assignment, student, SUM(points), SUM(max_points) FROM grades GROUP BY assignment, student")}
        subs = {(r["assignment"], r["student"]): dict(r) for r in db.execute("SELECT * FROM submissions")}
    for week in manifests:
        got, top = totals[week, "s001"]
        assert got == top > 0
        assert 0 < totals[week, "s002"][0] < top
        statuses = {r["status"] for r in _rows(root, week, "s002")}
        assert statuses == {"correct", "incorrect"}
        assert totals[week, "s005"][0] == 0
        assert totals[week, "s006"][0] == 0 and subs[week, "s006"]["status"] == "missing"
        assert subs[week, "s002"]["file"] == "s002 (1).ipynb" and "graded the newest" in subs[week, "s002"]["note"]
        assert "recorded in the notebook" in subs[week, "emmy@uni.example"]["note"]
        emmy = {(r["exercise"], r["part"]): r for r in _rows(root, week, "emmy@uni.example")}
        first = next(iter(keys[week]["emmy@uni.example"]))
        assert emmy[first]["status"] == "invalid" and "cell" in emmy[first]["feedback"]
        assert all(r["status"] == "correct" for p, r in emmy.items() if p != first)
        assert all(r["status"] in ("invalid", "incorrect") for r in _rows(root, week, "s005"))
    assert totals["week1", "s003"][0] == 0
    assert subs["week2", "s003"]["status"] == "error" and "not valid JSON" in subs["week2", "s003"]["note"]


def test_queue_override_and_regrade(course, capsys):
    root, manifests, keys, given, _ = course
    cwd = Path.cwd()
    os.chdir(root)
    try:
        capsys.readouterr()
        assert mfm("queue") == 0
        queue = capsys.readouterr().out
        assert "invalid   week1 emmy@uni.example" in queue and "notes.ipynb" in queue
        assert "error     week2 s003" in queue
        assert "s006.ipynb: the file name says 's006' but the notebook was generated for 's001'" in queue
        (e0, p0) = next(iter(keys["week1"]["emmy@uni.example"]))
        assert mfm("override", "week1", "--student", "emmy@uni.example", "--exercise", e0, "--part", p0,
                   "--points", "1", "--reason", "answer given as a Python name; accepted after talking") == 0
        args = ["week1", "--student", "emmy@uni.example", "--exercise", e0, "--part", p0]
        assert mfm("override", *args, "--clear") == 0 and "override removed" in capsys.readouterr().out
        assert mfm("override", *args, "--clear") == 0 and "there was no override" in capsys.readouterr().out
        assert mfm("override", *args, "--points", "1") == 2 and "--reason" in capsys.readouterr().err
        assert mfm("override", *args, "--points", "1", "--reason", "answer given as a Python name; accepted "
                   "after talking") == 0
        assert mfm("override", "week1", "--student", "s003", "--exercise", e0, "--part", p0, "--points", "7",
                   "--reason", "x") == 2  # more than the part is worth
        assert "points must be from 0 to" in capsys.readouterr().err
        assert "week1 emmy@uni.example" not in (capsys.readouterr(), mfm("queue", "week1"),
                                                capsys.readouterr().out)[2]
        before = {(r["student"], r["exercise"], r["part"]): r["graded_at"] + "|" + str(r["points"])
                  for r in _rows(root, "week1")}
        # s003 hands in a corrected file; only s003 is graded again, only ch04.pendulum.B
        fixed = {p: t for p, t in keys["week1"]["s003"].items() if p[0] == "ch04.pendulum.B"}
        fill(root / "week1" / "students" / "s003.ipynb", fixed, root / "collected" / "week1" / "s003.ipynb")
        import time
        time.sleep(1.1)  # graded_at has a resolution of one second
        assert mfm("regrade", "week1", "--student", "s003", "--exercise", "ch04.pendulum.B") == 0
        after = {(r["student"], r["exercise"], r["part"]): r for r in _rows(root, "week1")}
        changed = {k for k, r in after.items() if r["graded_at"] + "|" + str(r["points"]) != before[k]}
        assert changed == {("s003", "ch04.pendulum.B", "B")} and after["s003", "ch04.pendulum.B", "B"]["points"] == 2
        # a full regrade keeps the override
        assert mfm("grade", "week1", "--submissions", "collected/week1") == 0
        with _db(root) as db:
            o = db.execute("SELECT points, reason FROM overrides WHERE student='emmy@uni.example'").fetchone()
        assert o["points"] == 1 and "Python name" in o["reason"]
    finally:
        os.chdir(cwd)


def _csv(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.reader(fh))


def test_exports_import_as_is_and_hold_no_formula(course, tmp_path):
    root, manifests, _, _, _ = course
    gb = root / "gradebook.sqlite"
    assert mfm("export", "--gradebook", gb, "--format", "canvas", "--out", tmp_path / "canvas.csv") == 0
    assert mfm("export", "--gradebook", gb, "--format", "moodle", "--out", tmp_path / "moodle.csv") == 0
    canvas, moodle = _csv(tmp_path / "canvas.csv"), _csv(tmp_path / "moodle.csv")
    assert canvas[0] == ["Student", "ID", "SIS User ID", "SIS Login ID", "Section", "Week 1: the pendulum",
                         "Week 2: rigid bodies"]
    assert canvas[1][0].strip() == "Points Possible" and float(canvas[1][5]) > 0
    by_login = {r[3]: r for r in canvas[2:]}
    assert set(by_login) == set(manifests["week1"]["students"]) and all(r[1] == r[2] == "" for r in canvas[2:])
    assert float(by_login["s001"][5]) == float(canvas[1][5])
    assert moodle[0][:3] == ["ID number", "Email address", "Full name"]
    emmy = next(r for r in moodle[1:] if r[0] == "emmy@uni.example")
    assert emmy[1] == "emmy@uni.example"
    for table in (canvas, moodle):
        for row in table:
            assert not any(c[:1] in ("=", "+", "-", "@", "\t", "\r") for c in row), row
    assert any(c.startswith("'=HYPERLINK") for r in canvas for c in r)


def test_feedback_files_per_student(course, tmp_path):
    root, manifests, _, _, _ = course
    assert mfm("feedback", "week1", "--gradebook", root / "gradebook.sqlite", "--out", tmp_path / "fb") == 0
    md = (tmp_path / "fb" / "week1" / "emmy@uni.example.md").read_text()
    page = (tmp_path / "fb" / "week1" / "emmy@uni.example.html").read_text()
    assert "Points set by the instructor: 1" in md and "talking" in page
    assert "$$" in md and "\\[" in page
    assert '<script id="MathJax-script" async src="../mathjax/tex-chtml-full.js">' in page
    assert (tmp_path / "fb" / "mathjax" / "tex-chtml-full.js").is_file()
    assert "http" not in page.split("<body>")[0]
    hostile = (tmp_path / "fb" / "week1" / "s005.html").read_text()
    assert "__import__(&#x27;os&#x27;)" in hostile and "__import__('os')" not in hostile


def test_sheet_self_check_reports_notation_only(course, tmp_path, monkeypatch, capsys):
    root, manifests, keys, _, _ = course
    sheet = root / "week1" / "students" / "s002.ipynb"
    answers = {p: t for p, t in keys["week1"]["s002"].items()}
    first, second = list(answers)[:2]
    answers[first] = "[l*cos(thetta), l*sin(theta), 1]"
    answers[second] = "[1, 2"
    lines = "\n".join(check_notebook(fill(sheet, answers, tmp_path / "s002.ipynb")))
    assert "unknown name 'thetta'" in lines and "character" in lines and "^" in lines
    assert lines.count("readable") == len(answers) - 2
    assert "correct" not in lines and "incorrect" not in lines
    nb = nbformat.read(str(sheet), as_version=4)
    assert "check_my_answers('s002')" in nb.cells[-1].source
    # the cell as the student runs it: the saved sheet is found in the notebook's folder
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("JPY_SESSION_NAME", raising=False)
    from mfm_sym.exercises.course.selfcheck import check_my_answers

    check_my_answers("s002")
    out = capsys.readouterr().out
    assert out.startswith("Self-check of s002.ipynb") and "unknown name 'thetta'" in out
    check_my_answers("s001")
    assert "Could not find your saved sheet" in capsys.readouterr().out


def test_dry_run_on_the_filled_in_keys_gives_full_marks(course, tmp_path):
    root, manifests, *_ = course
    assert mfm("grade", root / "week2", "--submissions", root / "week2" / "keys", "--gradebook",
               tmp_path / "dry.sqlite") == 0
    rows = sqlite3.connect(str(tmp_path / "dry.sqlite")).execute("SELECT status, COUNT(*) FROM grades "
                                                                  "GROUP BY status").fetchall()
    assert rows == [("correct", sum(len(p) for i in manifests["week2"]["students"].values()
                                    for p in i["parts"].values()))]


def test_html_sheet_uses_the_vendored_mathjax(course):
    root, *_ = course
    page = (root / "week1" / "students" / "s001.html").read_text()
    assert 'src="../mathjax/tex-chtml-full.js"' in page and "\\(" in page
    assert (root / "week1" / "mathjax" / "tex-chtml-full.js").is_file()


def test_gradebook_mistakes_are_refused(course, tmp_path, capsys):
    root, *_ = course
    assert mfm("queue", "--gradebook", tmp_path / "none.sqlite") == 2
    assert "no gradebook here" in capsys.readouterr().err and not (tmp_path / "none.sqlite").exists()
    other = tmp_path / "week1"  # another assignment of the same name, generated with another seed
    assert mfm("generate", "--set", root / "week1.toml", "--roster", root / "roster.csv", "--seed", 99,
               "--out", other) == 0
    assert mfm("grade", other, "--submissions", root / "collected" / "week1", "--gradebook",
               root / "gradebook.sqlite") == 2
    assert "another seed" in capsys.readouterr().err
    assert mfm("regrade", "week9", "--gradebook", root / "gradebook.sqlite") == 2
    assert "no assignment 'week9'" in capsys.readouterr().err
