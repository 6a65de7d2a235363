"""The gradebook: every grade of a course in one SQLite file next to the course
(``gradebook.sqlite``), so that one student, one exercise or one part can be re-graded or
overridden by hand without touching the other rows.

Why SQLite: it is in Python's standard library, one file the instructor can copy or back up,
each change is a transaction (an interrupted run never leaves a half-written gradebook), rows are
addressed by (assignment, student, exercise, part), and any SQLite tool can read it; nbgrader
keeps its gradebook the same way.

Tables
------
``assignments`` (name, title, folder, manifest, submissions folder), ``students``,
``submissions`` (the file graded for each student, its SHA-256, what the matching noted),
``grades`` (one row per student and part: the answer graded and where it came from, the
checker's status, points and feedback), ``overrides`` (points set by a person, with a reason;
kept apart, so a regrade never erases them), ``problems`` (files that matched nobody) and
``log`` (who changed what, when).  The points of a part are its override if there is one, else
the checker's.

Statuses: ``correct`` / ``incorrect`` (decided), ``invalid`` (the answer cannot be read, or a
malformed ``answers`` entry), ``undecided`` (the checker could not decide in time), ``missing``
(no answer), ``error`` (the submission could not be read, or the checker failed).  The
:func:`queue` lists what needs a person: invalid, undecided and error rows without an override,
and the files that matched no student.
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import sqlite3
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

from ..bank import exercise
from .inputs import InstructorError, load_manifest
from .submissions import MAX_BYTES, SubmissionError, choose_answers, find_submissions, read_notebook

__all__ = ["Gradebook", "GradeRun", "grade_assignment", "regrade", "override", "clear_override", "queue",
           "NEEDS_A_PERSON", "DEFAULT_NAME"]

DEFAULT_NAME = "gradebook.sqlite"
NEEDS_A_PERSON = ("invalid", "undecided", "error")
_SCHEMA_VERSION = "1"
_MAX_ANSWER_CHARS = 20_000
_SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS assignments (
    name TEXT PRIMARY KEY, title TEXT NOT NULL, folder TEXT NOT NULL, manifest TEXT NOT NULL,
    submissions TEXT, position INTEGER NOT NULL);
CREATE TABLE IF NOT EXISTS students (id TEXT PRIMARY KEY, name TEXT NOT NULL DEFAULT '');
CREATE TABLE IF NOT EXISTS submissions (
    assignment TEXT NOT NULL, student TEXT NOT NULL, status TEXT NOT NULL, file TEXT, sha256 TEXT,
    mtime REAL, note TEXT NOT NULL DEFAULT '', graded_at TEXT NOT NULL,
    PRIMARY KEY (assignment, student));
CREATE TABLE IF NOT EXISTS grades (
    assignment TEXT NOT NULL, student TEXT NOT NULL, exercise TEXT NOT NULL, part TEXT NOT NULL,
    position INTEGER NOT NULL, variant INTEGER NOT NULL, answer TEXT, answer_from TEXT NOT NULL DEFAULT '',
    status TEXT NOT NULL, points REAL NOT NULL, max_points REAL NOT NULL, feedback TEXT NOT NULL DEFAULT '',
    note TEXT NOT NULL DEFAULT '', graded_at TEXT NOT NULL,
    PRIMARY KEY (assignment, student, exercise, part));
CREATE TABLE IF NOT EXISTS overrides (
    assignment TEXT NOT NULL, student TEXT NOT NULL, exercise TEXT NOT NULL, part TEXT NOT NULL,
    points REAL NOT NULL, reason TEXT NOT NULL, by TEXT NOT NULL, at TEXT NOT NULL,
    PRIMARY KEY (assignment, student, exercise, part));
CREATE TABLE IF NOT EXISTS problems (assignment TEXT NOT NULL, text TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS log (
    at TEXT NOT NULL, action TEXT NOT NULL, assignment TEXT, student TEXT, exercise TEXT, part TEXT,
    detail TEXT NOT NULL DEFAULT '');
"""


def _now() -> str:
    return _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")


class Gradebook:
    """A course's gradebook file (created on first use).  Use as a context manager, or call
    :meth:`close`."""

    def __init__(self, path: "str | Path", create: bool = True):
        self.path = Path(path)
        if self.path.exists() and self.path.is_dir():
            raise InstructorError(f"{self.path}: is a folder, not a gradebook file")
        if not create and not self.path.is_file():
            raise InstructorError(f"{self.path}: no gradebook here (it is written by 'mfm exercises grade'; "
                                  "pass --gradebook FILE)")
        self.path.parent.mkdir(parents=True, exist_ok=True)
        try:
            self.db = sqlite3.connect(str(self.path))
            self.db.row_factory = sqlite3.Row
            self.db.executescript(_SCHEMA)
            row = self.db.execute("SELECT value FROM meta WHERE key='schema'").fetchone()
            if row is None:
                self.db.execute("INSERT INTO meta VALUES ('schema', ?)", (_SCHEMA_VERSION,))
                self.db.commit()
            elif row[0] != _SCHEMA_VERSION:
                raise InstructorError(f"{self.path}: gradebook schema {row[0]}, this version reads {_SCHEMA_VERSION}")
        except sqlite3.DatabaseError as exc:
            raise InstructorError(f"{self.path}: not a gradebook ({exc})") from None

    def __enter__(self) -> "Gradebook":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        self.db.close()

    # -------------------------------------------------------------- assignments
    def add_assignment(self, folder: "str | Path") -> str:
        """Register (or refresh) the assignment generated in ``folder``; returns its name."""
        folder = Path(folder)
        manifest = load_manifest(folder)
        name = manifest.get("name") or folder.resolve().name
        try:
            where = os.path.relpath(folder.resolve(), self.path.resolve().parent)
        except ValueError:  # another drive
            where = str(folder.resolve())
        known = self.db.execute("SELECT folder, manifest FROM assignments WHERE name=?", (name,)).fetchone()
        if known is not None and json.loads(known["manifest"]).get("seed") != manifest.get("seed"):
            graded = self.db.execute("SELECT COUNT(*) FROM grades WHERE assignment=?", (name,)).fetchone()[0]
            if graded:
                raise InstructorError(f"{folder}: the gradebook already holds an assignment {name!r} generated with "
                                      f"another seed (from {known['folder']}); rename the folder or use another "
                                      "gradebook")
        with self.db:
            position = self.db.execute("SELECT COALESCE(MAX(position), 0) + 1 FROM assignments").fetchone()[0]
            self.db.execute(
                "INSERT INTO assignments (name, title, folder, manifest, position) VALUES (?, ?, ?, ?, ?) "
                "ON CONFLICT(name) DO UPDATE SET title=excluded.title, folder=excluded.folder, "
                "manifest=excluded.manifest", (name, manifest["title"], where, json.dumps(manifest), position))
            for sid, info in manifest["students"].items():
                self.db.execute("INSERT INTO students VALUES (?, ?) ON CONFLICT(id) DO UPDATE SET name=excluded.name",
                                (sid, info.get("name", "")))
        return name

    def assignments(self) -> list[str]:
        return [r[0] for r in self.db.execute("SELECT name FROM assignments ORDER BY position")]

    def manifest(self, name: str) -> dict:
        row = self.db.execute("SELECT manifest FROM assignments WHERE name=?", (name,)).fetchone()
        if row is None:
            known = ", ".join(self.assignments()) or "none yet: run 'mfm exercises grade' first"
            raise InstructorError(f"{self.path}: no assignment {name!r} (known: {known})")
        return json.loads(row[0])

    def title(self, name: str) -> str:
        return self.manifest(name)["title"]

    def folder(self, name: str) -> Path:
        self.manifest(name)
        row = self.db.execute("SELECT folder FROM assignments WHERE name=?", (name,)).fetchone()
        return (self.path.resolve().parent / row[0]).resolve()

    def students(self) -> list[tuple[str, str]]:
        return [(r["id"], r["name"]) for r in self.db.execute("SELECT id, name FROM students ORDER BY id")]

    def log(self, action: str, assignment: "str | None" = None, student: "str | None" = None,
            exercise_id: "str | None" = None, part: "str | None" = None, detail: str = "") -> None:
        self.db.execute("INSERT INTO log VALUES (?, ?, ?, ?, ?, ?, ?)",
                        (_now(), action, assignment, student, exercise_id, part, detail))

    # -------------------------------------------------------------- reading
    def rows(self, assignment: "str | None" = None, student: "str | None" = None) -> list[dict]:
        """Every part's grade with its effective points (the override when there is one)."""
        sql = ("SELECT g.*, o.points AS override_points, o.reason AS override_reason, o.by AS override_by, "
               "a.position AS a_position FROM grades g JOIN assignments a ON a.name = g.assignment "
               "LEFT JOIN overrides o USING (assignment, student, exercise, part) WHERE 1=1")
        args: list = []
        if assignment is not None:
            sql, args = sql + " AND g.assignment=?", args + [assignment]
        if student is not None:
            sql, args = sql + " AND g.student=?", args + [student]
        out = []
        for r in self.db.execute(sql + " ORDER BY a.position, g.student, g.position", args):
            d = dict(r)
            d["auto_points"] = d["points"]
            if d["override_points"] is not None:
                d["points"] = d["override_points"]
            out.append(d)
        return out

    def submission(self, assignment: str, student: str) -> "dict | None":
        r = self.db.execute("SELECT * FROM submissions WHERE assignment=? AND student=?",
                            (assignment, student)).fetchone()
        return dict(r) if r else None

    def totals(self, assignment: str) -> list[dict]:
        """One row per student of the assignment: points, max points, submission status."""
        manifest = self.manifest(assignment)
        by_student: dict[str, dict] = {}
        for sid, info in manifest["students"].items():
            sub = self.submission(assignment, sid)
            by_student[sid] = {"student_id": sid, "name": info.get("name", ""), "points": 0.0, "max_points": 0.0,
                               "submission": sub["status"] if sub else "not graded", "note": sub["note"] if sub else ""}
        for r in self.rows(assignment):
            t = by_student.get(r["student"])
            if t is not None:
                t["points"] += r["points"]
                t["max_points"] += r["max_points"]
        return list(by_student.values())

    def problems(self, assignment: str) -> list[str]:
        return [r[0] for r in self.db.execute("SELECT text FROM problems WHERE assignment=?", (assignment,))]


# ------------------------------------------------------------------------------------ grading


def _grade_text(ex_id: str, seed: int, part: str, text: str, timeout: float) -> tuple[str, str]:
    if len(text) > _MAX_ANSWER_CHARS:
        return "invalid", f"the answer is too long ({len(text)} characters, at most {_MAX_ANSWER_CHARS})"
    try:
        verdict = exercise(ex_id, int(seed)).check(text, part, timeout=timeout)
    except Exception as exc:  # noqa: BLE001 - one answer must never stop the run
        return "error", f"the checker failed on this answer ({type(exc).__name__})"
    lines = [verdict.message]
    lines += [f"entry ({e.row},{e.col}): {e.message}" for e in verdict.entries if len(verdict.entries) > 1]
    lines += [f"hint: {h}" for h in verdict.hints]
    return verdict.status, "\n".join(lines)


@dataclass
class GradeRun:
    """What one grading run did: which (student, exercise, part) rows it wrote, and the problems."""

    assignment: str
    graded: list[tuple[str, str, str]] = field(default_factory=list)
    students: list[str] = field(default_factory=list)
    problems: list[str] = field(default_factory=list)


def _selected(manifest: dict, info: dict, exercise_id, part) -> list[tuple[int, str, str, float]]:
    """(position on the sheet, exercise id, part, points) of the parts selected."""
    out, position = [], 0
    for entry in manifest["exercises"]:
        ex_id = entry["id"]
        for k, p in enumerate(info["parts"][ex_id], 1):
            position += 1
            if exercise_id is not None and ex_id != exercise_id:
                continue
            if part is not None and p != part and str(k) != str(part):
                continue
            out.append((position, ex_id, p, float(entry["points"]) * float(entry.get("part_points", {}).get(p, 1))))
    return out


def grade_assignment(gb: Gradebook, assignment_dir: "str | Path", submissions_dir: "str | Path", *,
                     students: "Sequence[str] | None" = None, exercise_id: "str | None" = None,
                     part: "str | None" = None, timeout: float = 3.0, max_bytes: int = MAX_BYTES) -> GradeRun:
    """Grade the submissions of an assignment into the gradebook.

    Without filters every student and part is graded; ``students``, ``exercise_id`` and ``part``
    (a part name or its number from 1) restrict the run to those rows, and every other row is
    left as it is.  Overrides are never changed by grading."""
    name = gb.add_assignment(assignment_dir)
    manifest = gb.manifest(name)
    submissions = Path(submissions_dir)
    if not submissions.is_dir():
        raise InstructorError(f"{submissions}: no such folder of submissions")
    roster = manifest["students"]
    chosen = list(roster) if students is None else list(students)
    unknown = [s for s in chosen if s not in roster]
    if unknown:
        raise InstructorError(f"{name}: no student {', '.join(map(repr, unknown))} in this assignment")
    if exercise_id is not None and exercise_id not in {e["id"] for e in manifest["exercises"]}:
        raise InstructorError(f"{name}: no exercise {exercise_id!r} in this assignment")
    found, problems = find_submissions(submissions, roster, max_bytes)
    run = GradeRun(name, students=chosen, problems=list(problems))
    now = _now()
    full = students is None and exercise_id is None and part is None
    with gb.db:
        gb.db.execute("UPDATE assignments SET submissions=? WHERE name=?", (str(submissions.resolve()), name))
        if full:
            gb.db.execute("DELETE FROM problems WHERE assignment=?", (name,))
            unmatched = [p for p in problems if not any(p in f.notes for f in found.values())]
            conflicts = [c for f in found.values() for c in f.conflicts]
            gb.db.executemany("INSERT INTO problems VALUES (?, ?)", [(name, p) for p in unmatched + conflicts])
        for sid in chosen:
            info = roster[sid]
            rows = _selected(manifest, info, exercise_id, part)
            if not rows:
                continue
            sub = found.get(sid)
            status, error, answers, notes = "submitted", "", {}, list(sub.notes) if sub else []
            if sub is None:
                status, error = "missing", "no submission"
            else:
                try:
                    nb = read_notebook(sub.path, max_bytes)
                    answers, unused = choose_answers(nb, info["parts"])
                    notes += unused + nb.notes
                except SubmissionError as exc:
                    status, error = "error", str(exc)
                except (OSError, MemoryError, RecursionError) as exc:
                    status, error = "error", f"cannot read the submission ({type(exc).__name__})"
            rel = str(sub.path.relative_to(submissions)) if sub else None
            gb.db.execute(
                "INSERT INTO submissions VALUES (?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT(assignment, student) DO UPDATE "
                "SET status=excluded.status, file=excluded.file, sha256=excluded.sha256, mtime=excluded.mtime, "
                "note=excluded.note, graded_at=excluded.graded_at",
                (name, sid, status, rel, sub.sha256 if sub else None, sub.mtime if sub else None,
                 "\n".join(([error] if error else []) + notes), now))
            for k, ex_id, p, pts in rows:
                choice = answers.get((ex_id, p))
                text, where, note = (choice.text, choice.where, choice.note) if choice else (None, "", "")
                if status != "submitted":
                    st, feedback = status, error
                elif choice is not None and choice.error:
                    st, feedback = "invalid", choice.error
                elif text is None:
                    st, feedback = "missing", "no answer for this part"
                else:
                    st, feedback = _grade_text(ex_id, info["variants"][ex_id], p, text, timeout)
                gb.db.execute(
                    "INSERT INTO grades VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) "
                    "ON CONFLICT(assignment, student, exercise, part) DO UPDATE SET position=excluded.position, "
                    "variant=excluded.variant, answer=excluded.answer, answer_from=excluded.answer_from, "
                    "status=excluded.status, points=excluded.points, max_points=excluded.max_points, "
                    "feedback=excluded.feedback, note=excluded.note, graded_at=excluded.graded_at",
                    (name, sid, ex_id, p, k, int(info["variants"][ex_id]), text, where, st,
                     pts if st == "correct" else 0.0, pts, feedback, note, now))
                run.graded.append((sid, ex_id, p))
        scope = "all" if full else f"students={students or 'all'} exercise={exercise_id or 'all'} part={part or 'all'}"
        gb.log("grade", name, detail=f"{scope}; {len(run.graded)} part(s) from {submissions}")
    return run


def regrade(gb: Gradebook, assignment: str, *, student: "str | None" = None, exercise_id: "str | None" = None,
            part: "str | None" = None, submissions_dir: "str | Path | None" = None, timeout: float = 3.0) -> GradeRun:
    """Grade again only the rows selected (one student, exercise or part, or any combination),
    from the submissions folder of the last run unless another is given."""
    gb.manifest(assignment)
    if submissions_dir is None:
        row = gb.db.execute("SELECT submissions FROM assignments WHERE name=?", (assignment,)).fetchone()
        if not row or not row[0]:
            raise InstructorError(f"{assignment}: never graded; run 'mfm exercises grade' first")
        submissions_dir = row[0]
    return grade_assignment(gb, gb.folder(assignment), submissions_dir, students=[student] if student else None,
                            exercise_id=exercise_id, part=part, timeout=timeout)


def _row_key(gb: Gradebook, assignment: str, student: str, exercise_id: str, part: str) -> sqlite3.Row:
    row = gb.db.execute("SELECT * FROM grades WHERE assignment=? AND student=? AND exercise=? AND part=?",
                        (assignment, student, exercise_id, part)).fetchone()
    if row is None:
        parts = [f"{r['exercise']}:{r['part']}" for r in gb.db.execute(
            "SELECT exercise, part FROM grades WHERE assignment=? AND student=? ORDER BY position",
            (assignment, student))]
        raise InstructorError(f"{assignment}: no graded part {exercise_id}:{part} for student {student!r}"
                              + (f" (graded parts: {', '.join(parts)})" if parts else " (grade the assignment first)"))
    return row


def override(gb: Gradebook, assignment: str, student: str, exercise_id: str, part: str, points: float,
             reason: str, by: str = "") -> None:
    """Set the points of one part by hand, with the reason (kept through regrades)."""
    row = _row_key(gb, assignment, student, exercise_id, part)
    if isinstance(points, bool) or not isinstance(points, (int, float)) or not 0 <= points <= row["max_points"]:
        raise InstructorError(f"override: points must be from 0 to {row['max_points']:g}, not {points!r}")
    if not isinstance(reason, str) or not reason.strip():
        raise InstructorError("override: give a reason (it is shown in the student's feedback)")
    by = by or os.environ.get("USER", "") or "instructor"
    with gb.db:
        gb.db.execute("INSERT INTO overrides VALUES (?, ?, ?, ?, ?, ?, ?, ?) "
                      "ON CONFLICT(assignment, student, exercise, part) DO UPDATE SET points=excluded.points, "
                      "reason=excluded.reason, by=excluded.by, at=excluded.at",
                      (assignment, student, exercise_id, part, float(points), reason.strip(), by, _now()))
        gb.log("override", assignment, student, exercise_id, part, f"{points:g} points: {reason.strip()} ({by})")


def clear_override(gb: Gradebook, assignment: str, student: str, exercise_id: str, part: str) -> bool:
    """Remove a manual override (the checker's points count again); False if there was none."""
    _row_key(gb, assignment, student, exercise_id, part)
    with gb.db:
        n = gb.db.execute("DELETE FROM overrides WHERE assignment=? AND student=? AND exercise=? AND part=?",
                          (assignment, student, exercise_id, part)).rowcount
        if n:
            gb.log("clear override", assignment, student, exercise_id, part)
    return bool(n)


def queue(gb: Gradebook, assignment: "str | None" = None) -> list[dict]:
    """What needs a person: invalid, undecided and error parts without an override, then the
    files of each assignment that matched no student or whose name and notebook disagree."""
    names = [assignment] if assignment else gb.assignments()
    out = []
    for name in names:
        for r in gb.rows(name):
            if r["status"] in NEEDS_A_PERSON and r["override_points"] is None:
                out.append({"assignment": name, "student": r["student"], "exercise": r["exercise"],
                            "part": r["part"], "status": r["status"], "answer": r["answer"] or "",
                            "why": r["feedback"]})
        out += [{"assignment": name, "student": "", "exercise": "", "part": "", "status": "file", "answer": "",
                 "why": p} for p in gb.problems(name)]
    return out

