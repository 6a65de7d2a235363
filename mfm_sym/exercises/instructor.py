"""Instructor tools (kept for existing imports): the course workflow now lives in
:mod:`mfm_sym.exercises.course` (``sheets``, ``submissions``, ``gradebook``, ``feedback``,
``exports``, ``graders``).  :func:`grade` grades into a gradebook and writes the per-part and
totals CSVs, as before."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from .bank import answer_text, exercise
from .course.exports import export, safe_cell
from .course.gradebook import DEFAULT_NAME, Gradebook, grade_assignment
from .course.inputs import (MANIFEST_FORMAT, AssignmentSet, InstructorError, SetItem, Student, read_roster,
                            read_set)
from .course.sheets import GenerationResult, generate
from .course.submissions import ANSWER_TAG, PLACEHOLDER, SubmissionError, choose_answers, read_notebook

__all__ = ["InstructorError", "SetItem", "AssignmentSet", "Student", "read_set", "read_roster", "generate",
           "GenerationResult", "read_answers", "grade", "GradeReport", "MANIFEST_FORMAT", "ANSWER_TAG",
           "PLACEHOLDER", "SubmissionError", "safe_cell", "key_text"]


def read_answers(path: "str | Path", max_bytes: int = 5_000_000) -> tuple[dict[tuple[str, str], str], dict]:
    """{(exercise id, part): text} of the readable answers of a notebook (by the rule of
    :mod:`~mfm_sym.exercises.course.submissions`), and the notebook's metadata."""
    nb = read_notebook(path, max_bytes)
    parts: dict[str, list[str]] = {}
    for c in nb.candidates:
        if c.part is not None:
            parts.setdefault(c.exercise_id, [])
            if c.part not in parts[c.exercise_id]:
                parts[c.exercise_id].append(c.part)
    chosen, _ = choose_answers(nb, parts)
    return {k: v.text for k, v in chosen.items() if v.text is not None}, nb.metadata


@dataclass
class GradeReport:
    """What :func:`grade` wrote: per-part rows and totals (dictionaries), the files and the problems."""

    rows: list[dict]
    totals: list[dict]
    out: Path
    totals_path: Path
    problems: list[str]
    gradebook: Path


def grade(assignment_dir: "str | Path", submissions_dir: "str | Path", out_csv: "str | Path", *,
          timeout: float = 3.0, max_bytes: int = 5_000_000, gradebook: "str | Path | None" = None) -> GradeReport:
    """Grade every submission into the gradebook (``gradebook.sqlite`` next to the assignment
    folder unless given) and write ``out_csv`` (per part) and ``<name>_totals.csv``."""
    assignment_dir = Path(assignment_dir)
    path = Path(gradebook) if gradebook else assignment_dir.resolve().parent / DEFAULT_NAME
    out = Path(out_csv)
    with Gradebook(path) as gb:
        run = grade_assignment(gb, assignment_dir, submissions_dir, timeout=timeout, max_bytes=max_bytes)
        export(gb, "parts", out, [run.assignment])
        totals_path = out.with_name(out.stem + "_totals.csv")
        export(gb, "totals", totals_path, [run.assignment])
        rows = [{"student_id": r["student"], "exercise_id": r["exercise"], **r} for r in gb.rows(run.assignment)]
        totals = gb.totals(run.assignment)
    return GradeReport(rows, totals, out, totals_path, run.problems, path)


def key_text(exercise_id: str, seed: int) -> dict[str, str]:
    """The typed answer key of one variant, {part: text}."""
    ex = exercise(exercise_id, seed)
    return {p: answer_text(ex.expected(p)) for p in ex.parts}
