"""The instructor's input files: the set file (which exercises), the roster (who), and the
manifest that :func:`~mfm_sym.exercises.course.sheets.generate` writes (which variant each
student got).

*Set file*: TOML, ::

    title = "Week 4: the pendulum"
    [[exercise]]
    id = "ch04.pendulum.B"
    points = 2            # points per part (default 1)
    [[exercise]]
    id = "ch05.cart.derivation"

(or ``exercises = ["ch04.pendulum.B", ...]``; ``bank = ["../exercises"]`` adds a course's folders of
exercise files, relative to the set file, see :mod:`mfm_sym.exercises.authoring`), or plain text with one id per line, optionally
followed by the points per part; ``#`` starts a comment.

*Roster*: CSV with a header; the column ``id`` (or ``student_id``, ``login``, ``username``,
``email``, ``email address``) holds the ids: letters, digits, ``.``, ``_``, ``-``, ``+`` and one
``@`` (LMS e-mail logins), at most 128 characters; ``name`` (or ``full name``, ``student``, or
``first name`` with ``surname``/``last name``) is optional.  A Canvas gradebook export can be
read as it is: its ``SIS Login ID`` is the id, and rows without one (``Points Possible``) are
skipped.
"""

from __future__ import annotations

import csv
import io
import json
import re
import sys
from dataclasses import dataclass
from pathlib import Path

from ..bank import BankError, get_template

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["InstructorError", "SetItem", "AssignmentSet", "Student", "read_set", "read_roster", "load_manifest",
           "MANIFEST_FORMAT", "check_student_id"]

MANIFEST_FORMAT = "mfm-assignment/1"
_STUDENT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._+-]{0,127}$|^[A-Za-z0-9][A-Za-z0-9._+-]*@[A-Za-z0-9][A-Za-z0-9.-]*$")
_ID_COLUMNS = ("id", "student_id", "login", "username", "email", "email address")
_CANVAS_LOGIN = "sis login id"  # a Canvas gradebook export: its "ID" column is Canvas's own number


class InstructorError(ValueError):
    """A bad set file, roster, assignment folder, gradebook or option (the message names the file and line)."""


@dataclass(frozen=True)
class SetItem:
    exercise_id: str
    points: float = 1.0

    def part_points(self, ex, part: str) -> float:
        """The points of ``part`` of the variant ``ex``: the set's points per part times the part's
        own weight (1 in the Python templates; ``points`` of an exercise file's part)."""
        return self.points * float(ex.part(part).points)

    def points_line(self, ex) -> str:
        """"Points per part: 2", or the points of each part when the exercise weighs its parts."""
        if all(ex.part(p).points == 1 for p in ex.parts):
            return f"Points per part: {self.points:g}"
        return "Points: " + ", ".join(f"{p} {self.part_points(ex, p):g}" for p in ex.parts)


@dataclass(frozen=True)
class AssignmentSet:
    title: str
    items: tuple[SetItem, ...]


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""


def check_student_id(sid: str, where: str) -> str:
    """``sid`` if it is a usable student id (it becomes a file name), else :class:`InstructorError`."""
    if not isinstance(sid, str) or len(sid) > 128 or not _STUDENT_ID.match(sid):
        raise InstructorError(f"{where}: student id {sid!r} must be 1-128 letters, digits, '.', '_', '-', '+' "
                              "and at most one '@' (an e-mail login)")
    return sid


def _check_id(exercise_id: object, where: str) -> str:
    if not isinstance(exercise_id, str):
        raise InstructorError(f"{where}: an exercise id must be a string, not {exercise_id!r}")
    try:
        get_template(exercise_id)
    except BankError as exc:
        raise InstructorError(f"{where}: {exc}") from None
    return exercise_id


def _points(value: object, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0 < value <= 1000:
        raise InstructorError(f"{where}: points must be a number in (0, 1000], not {value!r}")
    return float(value)


def _read_toml_set(path: Path, text: str) -> tuple[str, list[SetItem]]:
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise InstructorError(f"{path}: not valid TOML ({exc})") from None
    title = data.get("title", path.stem)
    if not isinstance(title, str):
        raise InstructorError(f"{path}: title must be a string")
    _register_banks(path, data.get("bank", []))
    items = [SetItem(_check_id(ex_id, f"{path}: exercises[{k}]")) for k, ex_id in enumerate(data.get("exercises") or [])]
    for k, entry in enumerate(data.get("exercise") or []):
        where = f"{path}: [[exercise]] #{k + 1}"
        if not isinstance(entry, dict) or "id" not in entry:
            raise InstructorError(f"{where}: needs id = \"chNN.topic.name\"")
        unknown = set(entry) - {"id", "points"}
        if unknown:
            raise InstructorError(f"{where}: unknown keys {sorted(unknown)} (allowed: id, points)")
        items.append(SetItem(_check_id(entry["id"], where), _points(entry.get("points", 1), where)))
    unknown = set(data) - {"title", "exercises", "exercise", "bank"}
    if unknown:
        raise InstructorError(f"{path}: unknown keys {sorted(unknown)} (allowed: title, bank, exercises, [[exercise]])")
    return title, items


def _register_banks(path: Path, folders: object) -> None:
    """Register the course banks a set file lists (``bank = ["../exercises"]``, relative to it)."""
    from ..authoring import AuthoringError, register_bank

    if isinstance(folders, str):
        folders = [folders]
    if not isinstance(folders, list) or not all(isinstance(f, str) for f in folders):
        raise InstructorError(f"{path}: bank must be a list of folders of exercise files")
    for folder in folders:
        try:
            register_bank(path.parent / folder)
        except AuthoringError as exc:
            raise InstructorError(f"{path}: bank {folder!r}: {exc}") from None


def register_manifest_banks(folder: Path, manifest: dict) -> None:
    """Register the copies of the course banks an assignment was generated with, and check that
    each course exercise is still the file the sheets were made from."""
    from ..authoring import AuthoringError, course_file, register_bank

    for rel in manifest.get("banks", []):
        try:
            register_bank(folder / rel)
        except AuthoringError as exc:
            raise InstructorError(f"{folder / 'manifest.json'}: the assignment's copy of its course bank: {exc}") \
                from None
    for exercise_id, sha in manifest.get("exercise_files", {}).items():
        ef = course_file(exercise_id)
        if ef is None or ef.sha256 != sha:
            raise InstructorError(f"{folder}: course exercise {exercise_id!r} is not the file the sheets were "
                                  "generated from (its copy in the assignment's bank/ folder is missing or changed)")


def _read_text_set(path: Path, text: str) -> tuple[str, list[SetItem]]:
    items = []
    for n, line in enumerate(text.splitlines(), 1):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        fields = line.split()
        if len(fields) > 2:
            raise InstructorError(f"{path}:{n}: expected an exercise id and optional points, got {line!r}")
        pts = 1.0
        if len(fields) == 2:
            try:
                value = float(fields[1])
            except ValueError:
                raise InstructorError(f"{path}:{n}: points {fields[1]!r} is not a number") from None
            pts = _points(value, f"{path}:{n}")
        items.append(SetItem(_check_id(fields[0], f"{path}:{n}"), pts))
    return path.stem, items


def read_set(path: "str | Path") -> AssignmentSet:
    """Read a set file (TOML when the name ends in ``.toml``, else plain text)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InstructorError(f"{path}: cannot read the set file ({exc})") from None
    title, items = (_read_toml_set if path.suffix.lower() == ".toml" else _read_text_set)(path, text)
    if not items:
        raise InstructorError(f"{path}: the set lists no exercises")
    ids = [i.exercise_id for i in items]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise InstructorError(f"{path}: exercises listed twice: {', '.join(duplicates)}")
    return AssignmentSet(title, tuple(items))


def _name(row: dict) -> str:
    for column in ("name", "full name", "student"):
        if row.get(column):
            return row[column]
    return " ".join(filter(None, [row.get("first name", ""), row.get("surname") or row.get("last name", "")]))


def read_roster(path: "str | Path") -> list[Student]:
    """Read the roster CSV (see the module docstring for the columns)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InstructorError(f"{path}: cannot read the roster ({exc})") from None
    reader = csv.DictReader(io.StringIO(text))
    header = [h.strip().lower() for h in (reader.fieldnames or [])]
    canvas = _CANVAS_LOGIN in header
    key = _CANVAS_LOGIN if canvas else next((c for c in _ID_COLUMNS if c in header), None)
    if key is None:
        raise InstructorError(f"{path}: the roster needs a header with a column 'id' (or 'student_id', 'login', "
                              f"'username', 'email'); got {header}")
    students: list[Student] = []
    seen: set[str] = set()
    for n, row in enumerate(reader, 2):
        row = {(k or "").strip().lower(): (v or "").strip() for k, v in row.items() if k is not None}
        sid = row.get(key, "")
        if not sid and (canvas or not any(row.values())):
            continue
        check_student_id(sid, f"{path}:{n}")
        if sid in seen:
            raise InstructorError(f"{path}:{n}: student id {sid!r} appears twice")
        seen.add(sid)
        students.append(Student(sid, _name(row)))
    if not students:
        raise InstructorError(f"{path}: the roster lists no students")
    return students


def load_manifest(assignment_dir: "str | Path") -> dict:
    """The ``manifest.json`` of an assignment folder written by ``generate``."""
    path = Path(assignment_dir) / "manifest.json"
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InstructorError(f"{path}: cannot read the manifest written by 'generate' ({exc.strerror})") from None
    except (json.JSONDecodeError, UnicodeDecodeError) as exc:
        raise InstructorError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != MANIFEST_FORMAT:
        raise InstructorError(f"{path}: not a manifest of format {MANIFEST_FORMAT}")
    register_manifest_banks(Path(assignment_dir), manifest)
    return manifest
