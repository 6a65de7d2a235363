"""Gradebook exports that an LMS imports as they are, and plain CSVs of the grades.

* **Canvas** (Grades → Import): columns ``Student, ID, SIS User ID, SIS Login ID, Section``, then
  one column per assignment; the second row is ``Points Possible``.  The roster id goes in
  ``SIS Login ID`` (logins, e-mail logins included; the default) or ``SIS User ID``, and Canvas
  matches the row by it (``ID``, Canvas's own number, is left empty).
* **Moodle** (Grades → Import → CSV file): ``ID number, Email address, Full name``, then one
  column per assignment (``<title> (points)``); map *ID number* (or *Email address*) to the user
  and each assignment column to its grade item in the import form.
* ``parts``: one row per student and part (status, points, override, feedback);
  ``totals``: one row per student and assignment.

Every cell is sanitised against spreadsheet formula injection: a cell starting with ``=``, ``+``,
``-``, ``@``, a tab or a carriage return gets a leading ``'`` (a student name ``=HYPERLINK(...)``
is shown as text), and text cells are one line.  Points are written as plain numbers.
"""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Iterable, Sequence

from .gradebook import Gradebook
from .inputs import InstructorError

__all__ = ["safe_cell", "export", "FORMATS"]

FORMATS = ("canvas", "moodle", "parts", "totals")
_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")
_MAX_CELL = 500


def safe_cell(value: object) -> object:
    """A CSV cell that no spreadsheet reads as a formula: numbers as they are, text on one line,
    at most 500 characters, with a ``'`` before a leading ``= + - @``, tab or CR.

    >>> safe_cell('=HYPERLINK("http://x", "click")')
    '\\'=HYPERLINK("http://x", "click")'
    >>> safe_cell(2.5), safe_cell("\\tname"), safe_cell("Ada Lovelace")
    (2.5, "'\\tname", 'Ada Lovelace')
    """
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return round(float(value), 6)
    text = "" if value is None else str(value)
    if text[:1] in _FORMULA_START:
        text = "'" + text
    text = text.replace("\r\n", " ").replace("\n", " ").replace("\r", " ")
    return text if len(text) <= _MAX_CELL else text[: _MAX_CELL - 1] + "…"


def _write(path: Path, header: Sequence[str], rows: Iterable[Sequence]) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", newline="", encoding="utf-8") as fh:
            writer = csv.writer(fh)
            writer.writerow([safe_cell(h) for h in header])
            writer.writerows([[safe_cell(c) for c in row] for row in rows])
    except OSError as exc:
        raise InstructorError(f"{path}: cannot write ({exc.strerror})") from None


def _score_table(gb: Gradebook, assignments: Sequence[str]) -> tuple[dict, dict]:
    scores: dict[str, dict[str, float]] = {}
    possible = {}
    for a in assignments:
        possible[a] = max((t["max_points"] for t in gb.totals(a)), default=0.0)
        for t in gb.totals(a):
            scores.setdefault(t["student_id"], {})[a] = t["points"]
    return scores, possible


def export(gb: Gradebook, fmt: str, out: "str | Path", assignments: "Sequence[str] | None" = None, *,
           canvas_id: str = "sis_login") -> Path:
    """Write the gradebook as ``fmt`` (one of :data:`FORMATS`) to ``out``.  ``canvas_id`` says
    which Canvas column the roster ids are: ``sis_login`` (logins, e-mail logins included) or
    ``sis_user`` (SIS user ids); the other Canvas id columns are left empty."""
    if canvas_id not in ("sis_login", "sis_user"):
        raise InstructorError(f"export: canvas_id must be 'sis_login' or 'sis_user', not {canvas_id!r}")
    if fmt not in FORMATS:
        raise InstructorError(f"export: unknown format {fmt!r}; choose from {', '.join(FORMATS)}")
    names = list(assignments) if assignments else gb.assignments()
    for a in names:
        gb.manifest(a)
    if not names:
        raise InstructorError(f"{gb.path}: no graded assignment to export")
    out = Path(out)
    students = gb.students()
    if fmt in ("canvas", "moodle"):
        scores, possible = _score_table(gb, names)
        if fmt == "canvas":
            header = ["Student", "ID", "SIS User ID", "SIS Login ID", "Section"] + [gb.title(a) for a in names]
            rows = [["    Points Possible", "", "", "", ""] + [possible[a] for a in names]]
            rows += [[name or sid, "", sid if canvas_id == "sis_user" else "", sid if canvas_id == "sis_login" else "",
                      ""] + [scores[sid].get(a, "") for a in names] for sid, name in students if sid in scores]
        else:
            header = ["ID number", "Email address", "Full name"] + [f"{gb.title(a)} ({possible[a]:g})" for a in names]
            rows = [[sid, sid if "@" in sid else "", name or sid] + [scores[sid].get(a, "") for a in names]
                    for sid, name in students if sid in scores]
    elif fmt == "parts":
        header = ["assignment", "student_id", "name", "exercise_id", "part", "points", "max_points", "status",
                  "auto_points", "override_reason", "answer", "answer_from", "note", "feedback"]
        names_of = dict(students)
        rows = [[r["assignment"], r["student"], names_of.get(r["student"], ""), r["exercise"], r["part"],
                 r["points"], r["max_points"], r["status"], r["auto_points"], r["override_reason"] or "",
                 r["answer"] or "", r["answer_from"], r["note"], r["feedback"]] for a in names for r in gb.rows(a)]
    else:
        header = ["assignment", "student_id", "name", "points", "max_points", "submission", "note"]
        rows = [[a, t["student_id"], t["name"], t["points"], t["max_points"], t["submission"], t["note"]]
                for a in names for t in gb.totals(a)]
    _write(out, header, rows)
    return out
