"""Answers are never lost: every answer a student gave in a generated sheet is graded exactly
once, whatever else the notebook holds (the rule of mfm_sym.exercises.course.submissions), tested
on real nbformat notebooks through the gradebook."""

from __future__ import annotations

import json
from pathlib import Path

import nbformat
import pytest

from course_helpers import answer_cells, fill, key
from mfm_sym.exercises.course.gradebook import Gradebook, grade_assignment
from mfm_sym.exercises.course.sheets import generate
from mfm_sym.exercises.course.submissions import answer_cell_text, find_submissions, read_notebook

EX = "ch04.pendulum.steps"


@pytest.fixture(scope="module")
def sheet(tmp_path_factory):
    root = tmp_path_factory.mktemp("course")
    (root / "set.txt").write_text(f"{EX}\nch04.pendulum.B 2\n")
    (root / "roster.csv").write_text("id,name\ns1,One\n")
    generate(root / "set.txt", root / "roster.csv", 7, root / "hw")
    manifest = json.loads((root / "hw" / "manifest.json").read_text())
    return root, root / "hw" / "students" / "s1.ipynb", key(manifest, "s1")


def _grade(root: Path, nb_path: Path) -> dict:
    """{(exercise, part): row} after grading the one notebook in its own submissions folder."""
    subs = nb_path.parent
    with Gradebook(subs / "gb.sqlite") as gb:
        grade_assignment(gb, root / "hw", subs)
        rows = gb.rows("hw", "s1")
    assert len(rows) == 6 and len({(r["exercise"], r["part"]) for r in rows}) == 6  # each part exactly once
    return {(r["exercise"], r["part"]): r for r in rows}


def _literal(answers: dict) -> str:
    return "{\n" + "".join(f"    {f'{e}:{p}'!r}: {t!r},\n" for (e, p), t in answers.items()) + "}"


def test_answers_cell_wins_over_untouched_placeholders(sheet, tmp_path):
    root, path, k = sheet
    half = dict(list(k.items())[:3])
    nb = fill(path, {}, tmp_path / "s1.ipynb", [f"answers = {_literal(half)}"])
    rows = _grade(root, nb)
    assert [rows[p]["status"] for p in half] == ["correct"] * 3
    assert all(rows[p]["status"] == "missing" for p in k if p not in half)
    assert all("answers" in rows[p]["answer_from"] for p in half)


def test_one_non_literal_value_costs_that_part_only(sheet, tmp_path):
    root, path, k = sheet
    source = f"E = 1\nanswers = {_literal(k)[:-1]}    '{EX}:E': E,\n}}"
    source = source.replace(f"    '{EX}:E': {k[(EX, 'E')]!r},\n", "", 1)
    nb = fill(path, {}, tmp_path / "s1.ipynb", [source])
    rows = _grade(root, nb)
    bad = rows[(EX, "E")]
    assert bad["status"] == "invalid" and "cell" in bad["feedback"] and f"{EX}:E" in bad["feedback"]
    assert "quotes" in bad["feedback"]
    assert all(r["status"] == "correct" for p, r in rows.items() if p != (EX, "E"))


@pytest.mark.parametrize("prefix, suffix", [
    ("%matplotlib inline\n", ""),
    ("!pip install sympy\n", ""),
    ("import numpy as np\nx = (1,\n", ""),          # a syntax error before
    ("", "\nprint(answers[\n"),                      # and after
    ("%%time\n", "\nhelp?"),
    ("if True:\n    ", ""),                       # inside a block
])
def test_answers_cell_that_is_not_plain_python_is_still_read(sheet, tmp_path, prefix, suffix):
    root, path, k = sheet
    nb = fill(path, {}, tmp_path / "s1.ipynb", [prefix + f"answers = {_literal(k)}" + suffix])
    rows = _grade(root, nb)
    assert all(r["status"] == "correct" for r in rows.values()), [(p, r["status"], r["feedback"]) for p, r in rows.items() if r["status"] != "correct"]


def test_answers_dict_call_subscripts_and_update(sheet, tmp_path):
    root, path, k = sheet
    items = list(k.items())
    source = (f"answers = dict([({f'{items[0][0][0]}:{items[0][0][1]}'!r}, {items[0][1]!r})])\n"
              f"answers.update({{{f'{items[1][0][0]}:{items[1][0][1]}'!r}: {items[1][1]!r}}})\n"
              + "".join(f"answers[{f'{e}:{p}'!r}] = {t!r}\n" for (e, p), t in items[2:])
              + f"answers = dict({{'ch04.pendulum.B': {k[('ch04.pendulum.B', 'B')]!r}}})\n")  # exercise id only
    nb = fill(path, {}, tmp_path / "s1.ipynb", [source])
    rows = _grade(root, nb)
    assert all(r["status"] == "correct" for r in rows.values()), [(p, r["status"], r["feedback"]) for p, r in rows.items() if r["status"] != "correct"]


def test_placeholder_kept_above_the_answer(sheet, tmp_path):
    root, path, k = sheet
    nb = nbformat.read(str(path), as_version=4)
    for (e, p), cell in answer_cells(nb).items():
        cell.source = cell.source + "\n" + k[(e, p)] if p == "B" else "YOUR ANSWER HERE\n" + k[(e, p)]
    nbformat.write(nb, str(tmp_path / "s1.ipynb"))
    rows = _grade(root, tmp_path / "s1.ipynb")
    assert all(r["status"] == "correct" for r in rows.values()), [(p, r["status"], r["feedback"]) for p, r in rows.items() if r["status"] != "correct"]


def test_two_places_for_one_part_say_which_was_used(sheet, tmp_path):
    root, path, k = sheet
    wrong = {(EX, "E"): "[[1, 0], [0, 1]]"}
    nb = fill(path, {(EX, "E"): k[(EX, "E")]}, tmp_path / "s1.ipynb", [f"answers = {_literal(wrong)}"])
    row = _grade(root, nb)[(EX, "E")]
    assert row["status"] == "correct" and "answer cell" in row["answer_from"]
    assert "not graded" in row["note"] and "answers" in row["note"] and "before" in row["note"]
    # two answers cells: the last one is graded, and the note says so
    nb = fill(path, {}, tmp_path / "s1.ipynb", [f"answers = {_literal(wrong)}", f"answers = {_literal(k)}"])
    row = _grade(root, nb)[(EX, "E")]
    assert row["status"] == "correct" and "last answers cell" in row["note"]


def test_answers_for_no_part_are_reported(sheet, tmp_path):
    root, path, k = sheet
    nb = fill(path, {}, tmp_path / "s1.ipynb", ["answers = {'ch04.pendulum.steps:Q': 'm', 'ch99.x:y': '1'}"])
    _grade(root, nb)
    with Gradebook(tmp_path / "gb.sqlite") as gb:
        note = gb.submission("hw", "s1")["note"]
    assert "'ch04.pendulum.steps:Q' was not graded" in note and "ch99.x:y" in note


def test_markdown_answers_keep_their_stars():
    assert answer_cell_text("```\nm*g*l\n```") == "m*g*l"
    assert answer_cell_text("`m*g*l`") == "m*g*l"
    assert answer_cell_text("```\nYOUR ANSWER HERE\n```") == ""


def test_sheet_shows_answers_as_code(sheet):
    _, path, _ = sheet
    nb = nbformat.read(str(path), as_version=4)
    assert all(c.source.startswith("```") for c in answer_cells(nb).values())
    ids = [c.metadata["nbgrader"]["grade_id"] for c in answer_cells(nb).values()]
    assert ids[:2] == ["answer_ch04_pendulum_steps_1", "answer_ch04_pendulum_steps_2"]


def test_renamed_and_duplicate_files_are_matched_by_the_notebook(sheet, tmp_path):
    root, path, k = sheet
    subs = tmp_path / "lms"
    old = fill(path, {}, subs / "lovelace_1234_5678_s1.ipynb")
    new = fill(path, k, subs / "whatever (1).ipynb")
    import os
    os.utime(old, (1_000_000, 1_000_000))
    found, problems = find_submissions(subs, ["s1"])
    assert found["s1"].path == new
    assert any("graded the newest" in p and "lovelace_1234_5678_s1.ipynb" in p for p in problems)
    assert read_notebook(new).student == "s1"


def test_irregular_answers_cell_is_read_within_a_budget(sheet, tmp_path):
    root, path, k = sheet
    hostile = "answers[\n" * 1500 + "answers = {'ch04.pendulum.B:B': 'l'}\n"
    nb = read_notebook(fill(path, {}, tmp_path / "s1.ipynb", [hostile]))
    assert any("not plain Python" in n for n in nb.notes)
    assert any("too irregular" in n for n in nb.notes)
