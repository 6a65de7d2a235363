"""Instructor tools: one variant per student, student sheets and answer keys, and grading of the
submitted notebooks without running them.

Files
-----
*Set file* (which exercises): TOML, ::

    title = "Week 4: the pendulum"
    [[exercise]]
    id = "ch04.pendulum.B"
    points = 2            # points per part (default 1)
    [[exercise]]
    id = "ch05.cart.derivation"

(or ``exercises = ["ch04.pendulum.B", ...]``), or plain text with one id per line, optionally
followed by the points per part; ``#`` starts a comment.

*Roster*: CSV with a header; the column ``id`` (or ``student_id``) holds ids of letters, digits,
``.``, ``_`` and ``-`` (used in file names); ``name`` is optional.

:func:`generate` writes, under the output folder, ``manifest.json`` (the set, the seed and every
student's variant seeds: keep it, grading needs it), ``students/<id>.ipynb`` and
``students/<id>.md`` (the sheets: no variant seed in them), and ``keys/<id>.md`` (answer keys).
A student's variant of an exercise is :func:`~mfm_sym.exercises.bank.variant_seed` of (seed,
student id, exercise id), a SHA-256, so generating again gives the same sheets.

*Answers* in a notebook are read, never executed, from

1. the answer cells of the generated sheet: Markdown cells tagged ``mfm-answer:<exercise id>:<part>``
   (the text of the cell is the answer; a fenced or back-quoted answer is unwrapped), or
2. a code cell that assigns a dictionary literal, ``answers = {"ch04.pendulum.B": {"B": "[...]"}}``
   (or with keys ``"<exercise id>:<part>"``), read with :mod:`ast` (only string literals are
   accepted; nothing is run).

Answer cells also carry nbgrader metadata (``solution``/``grade`` cells with ``grade_id`` and
``points``, the prompts ``locked``), so the sheets open as manually graded answers in nbgrader's
formgrader; :func:`grade` also reads nbgrader's ``submitted/<student>/<assignment>/*.ipynb`` layout.

:func:`grade` checks every part of every student with the safe parser and the equivalence checker,
and writes a CSV with one row per student and part (points, status, feedback) and a
``*_totals.csv`` with one row per student. A bad submission (not JSON, no cells, answers missing,
hostile or huge text, a file over ``max_bytes``) gives rows with its error and never stops the run.
"""

from __future__ import annotations

import ast
import csv
import io
import json
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping

from .bank import BankError, answer_text, exercise, get_template, variant_seed

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = [
    "InstructorError",
    "SetItem",
    "AssignmentSet",
    "Student",
    "read_set",
    "read_roster",
    "generate",
    "read_answers",
    "grade",
    "MANIFEST_FORMAT",
    "ANSWER_TAG",
]

MANIFEST_FORMAT = "mfm-assignment/1"
ANSWER_TAG = "mfm-answer"
PLACEHOLDER = "YOUR ANSWER HERE"
_STUDENT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,63}$")
_MAX_ANSWER_CHARS = 20_000  # longer answers are refused before parsing
_MAX_FEEDBACK = 500


class InstructorError(ValueError):
    """A bad set file, roster, assignment folder or option (the message names the file and line)."""


# ------------------------------------------------------------------------------------ inputs


@dataclass(frozen=True)
class SetItem:
    exercise_id: str
    points: float = 1.0


@dataclass(frozen=True)
class AssignmentSet:
    title: str
    items: tuple[SetItem, ...]


@dataclass(frozen=True)
class Student:
    id: str
    name: str = ""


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


def read_set(path: "str | Path") -> AssignmentSet:
    """Read a set file (TOML if it parses as a TOML table with ``exercise``/``exercises``, else
    plain text)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InstructorError(f"{path}: cannot read the set file ({exc})") from None
    if path.suffix.lower() == ".toml":
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise InstructorError(f"{path}: not valid TOML ({exc})") from None
        title = data.get("title", path.stem)
        if not isinstance(title, str):
            raise InstructorError(f"{path}: title must be a string")
        items: list[SetItem] = []
        for k, ex_id in enumerate(data.get("exercises", []) or []):
            items.append(SetItem(_check_id(ex_id, f"{path}: exercises[{k}]")))
        for k, entry in enumerate(data.get("exercise", []) or []):
            where = f"{path}: [[exercise]] #{k + 1}"
            if not isinstance(entry, dict) or "id" not in entry:
                raise InstructorError(f"{where}: needs id = \"chNN.topic.name\"")
            unknown = set(entry) - {"id", "points"}
            if unknown:
                raise InstructorError(f"{where}: unknown keys {sorted(unknown)} (allowed: id, points)")
            items.append(SetItem(_check_id(entry["id"], where), _points(entry.get("points", 1), where)))
        unknown = set(data) - {"title", "exercises", "exercise"}
        if unknown:
            raise InstructorError(f"{path}: unknown keys {sorted(unknown)} (allowed: title, exercises, [[exercise]])")
    else:
        title, items = path.stem, []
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
    if not items:
        raise InstructorError(f"{path}: the set lists no exercises")
    ids = [i.exercise_id for i in items]
    duplicates = sorted({i for i in ids if ids.count(i) > 1})
    if duplicates:
        raise InstructorError(f"{path}: exercises listed twice: {', '.join(duplicates)}")
    return AssignmentSet(title, tuple(items))


def read_roster(path: "str | Path") -> list[Student]:
    """Read the roster CSV (column ``id`` or ``student_id``, optional ``name``)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except (OSError, UnicodeDecodeError) as exc:
        raise InstructorError(f"{path}: cannot read the roster ({exc})") from None
    reader = csv.DictReader(io.StringIO(text))
    header = [h.strip().lower() for h in (reader.fieldnames or [])]
    key = "id" if "id" in header else "student_id" if "student_id" in header else None
    if key is None:
        raise InstructorError(f"{path}: the roster needs a header with a column 'id' (or 'student_id'); got {header}")
    students: list[Student] = []
    seen: set[str] = set()
    for n, row in enumerate(reader, 2):
        row = {(k or "").strip().lower(): (v or "").strip() for k, v in row.items() if k is not None}
        sid = row.get(key, "")
        if not sid and not any(row.values()):
            continue
        if not _STUDENT_ID.match(sid):
            raise InstructorError(f"{path}:{n}: student id {sid!r} must be 1-64 letters, digits, '.', '_' or '-'")
        if sid in seen:
            raise InstructorError(f"{path}:{n}: student id {sid!r} appears twice")
        seen.add(sid)
        students.append(Student(sid, row.get("name", "")))
    if not students:
        raise InstructorError(f"{path}: the roster lists no students")
    return students


# ------------------------------------------------------------------------------------ generation


def _tag(exercise_id: str, part: str) -> str:
    return f"{ANSWER_TAG}:{exercise_id}:{part}"


def _student_heading(title: str, student: Student) -> str:
    who = f"{student.name} ({student.id})" if student.name else student.id
    return f"# {title}\n\nStudent: **{who}**"


_INSTRUCTIONS = (
    "Type each answer in the cell below its part, as plain text in the syntax the exercise describes "
    "(for example `m*g*l*sin(theta)` or `[[a, b], [c, d]]`). Leave the cells' tags alone: they tell the "
    "grader which part an answer belongs to. Answers are read as text and never run."
)


def _sheet_markdown(title: str, student: Student, variants: list[tuple[SetItem, object]]) -> str:
    out = [_student_heading(title, student), "", _INSTRUCTIONS, ""]
    for k, (item, ex) in enumerate(variants, 1):
        out += [f"## Exercise {k}: {ex.title}", "", f"Points per part: {item.points:g}", "", ex.statement, ""]
        for part in ex.parts:
            out += [f"**Answer {k}.{part}** ({part}):", "", "&nbsp;", ""]
    return "\n".join(out)


def _key_markdown(title: str, student: Student, variants: list[tuple[SetItem, object]]) -> str:
    import sympy as sp

    out = [_student_heading(f"{title}: answer key", student), ""]
    for k, (item, ex) in enumerate(variants, 1):
        out += [f"## Exercise {k}: {ex.title} (`{ex.id}`, variant {ex.seed})", "", ex.statement, ""]
        for part in ex.parts:
            out += [f"**{part}**:", "", f"$$\n{sp.latex(ex.expected(part))}\n$$", "", "```", ex.answer_text(part), "```", ""]
    return "\n".join(out)


def _notebook(title: str, student: Student, variants: list[tuple[SetItem, object]]):
    import nbformat
    from nbformat import v4

    nb = v4.new_notebook()
    nb.metadata["mfm_exercises"] = {"format": MANIFEST_FORMAT, "title": title, "student": student.id}
    locked = {"nbgrader": {"grade": False, "solution": False, "locked": True, "schema_version": 3}}

    def prompt_cell(text: str, grade_id: str):
        cell = v4.new_markdown_cell(text)
        cell.metadata.update({"deletable": False, "editable": False,
                              "nbgrader": {**locked["nbgrader"], "grade_id": grade_id}})
        return cell

    nb.cells.append(prompt_cell(_student_heading(title, student) + "\n\n" + _INSTRUCTIONS, "heading"))
    for k, (item, ex) in enumerate(variants, 1):
        slug = ex.id.replace(".", "_")
        nb.cells.append(prompt_cell(f"## Exercise {k}: {ex.title}\n\nPoints per part: {item.points:g}\n\n{ex.statement}",
                                    f"prompt_{slug}"))
        for part in ex.parts:
            nb.cells.append(prompt_cell(f"**Answer {k}.{part}** — write your answer for part **{part}** in the cell "
                                        "below.", f"label_{slug}_{part}"))
            cell = v4.new_markdown_cell(PLACEHOLDER)
            cell.metadata["tags"] = [_tag(ex.id, part)]
            cell.metadata["mfm_exercises"] = {"exercise": ex.id, "part": part}
            cell.metadata["nbgrader"] = {"grade": True, "solution": True, "locked": False, "schema_version": 3,
                                         "grade_id": f"answer_{slug}_{part}", "points": item.points}
            nb.cells.append(cell)
    for k, cell in enumerate(nb.cells):  # stable ids: generating again gives the same files
        cell["id"] = f"mfm-{k:04d}"
    nbformat.validate(nb)
    return nb


@dataclass
class GenerationResult:
    """What :func:`generate` wrote."""

    out_dir: Path
    manifest: dict
    files: list[Path] = field(default_factory=list)


def generate(set_path: "str | Path", roster_path: "str | Path", seed: int, out_dir: "str | Path") -> GenerationResult:
    """Write one sheet (notebook and Markdown) and one answer key per student, and the manifest."""
    import nbformat

    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InstructorError(f"the seed must be a whole number >= 0, not {seed!r}")
    assignment = read_set(set_path)
    students = read_roster(roster_path)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InstructorError(f"{out}: exists and is not a folder")
    (out / "students").mkdir(parents=True, exist_ok=True)
    (out / "keys").mkdir(parents=True, exist_ok=True)
    manifest = {
        "format": MANIFEST_FORMAT,
        "title": assignment.title,
        "seed": seed,
        "exercises": [{"id": i.exercise_id, "points": i.points} for i in assignment.items],
        "students": {},
    }
    result = GenerationResult(out, manifest)
    for student in students:
        variants = []
        seeds = {}
        for item in assignment.items:
            s = variant_seed(seed, student.id, item.exercise_id)
            seeds[item.exercise_id] = s
            variants.append((item, exercise(item.exercise_id, s)))
        manifest["students"][student.id] = {"name": student.name, "variants": seeds,
                                            "parts": {i.exercise_id: ex.parts for i, ex in variants}}
        nb_path = out / "students" / f"{student.id}.ipynb"
        nbformat.write(_notebook(assignment.title, student, variants), str(nb_path))
        md_path = out / "students" / f"{student.id}.md"
        md_path.write_text(_sheet_markdown(assignment.title, student, variants), encoding="utf-8")
        key_path = out / "keys" / f"{student.id}.md"
        key_path.write_text(_key_markdown(assignment.title, student, variants), encoding="utf-8")
        result.files += [nb_path, md_path, key_path]
    manifest_path = out / "manifest.json"
    manifest_path.write_text(json.dumps(manifest, indent=1, sort_keys=True), encoding="utf-8")
    result.files.append(manifest_path)
    return result


# ------------------------------------------------------------------------------------ reading answers


class SubmissionError(ValueError):
    """A submission that cannot be read (the message says why)."""


def _cell_source(cell: Mapping) -> str:
    source = cell.get("source", "")
    if isinstance(source, list):
        if not all(isinstance(s, str) for s in source):
            raise SubmissionError("a cell's source is not text")
        return "".join(source)
    if not isinstance(source, str):
        raise SubmissionError("a cell's source is not text")
    return source


_FENCE = re.compile(r"^\s*(```+|~~~+)[^\n]*\n(.*?)\n\s*\1\s*$", re.S)


def _unwrap(text: str) -> str:
    text = text.strip()
    m = _FENCE.match(text)
    if m:
        text = m.group(2).strip()
    if len(text) >= 2 and text.startswith("`") and text.endswith("`") and "`" not in text[1:-1]:
        text = text[1:-1].strip()
    if len(text) >= 2 and text.startswith("$") and text.endswith("$"):
        text = text.strip("$").strip()
    return "" if text == PLACEHOLDER else text


def _answers_from_assignment(source: str) -> dict[tuple[str, str], str]:
    """``answers = {...}`` read with ast (string literals only; nothing is executed)."""
    try:
        tree = ast.parse(source, mode="exec")
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        raise SubmissionError(f"the answers cell is not valid Python ({type(exc).__name__})") from None
    out: dict[tuple[str, str], str] = {}
    for node in tree.body:
        if not (isinstance(node, ast.Assign) and len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)
                and node.targets[0].id == "answers"):
            continue
        if not isinstance(node.value, ast.Dict):
            raise SubmissionError("answers must be a dictionary literal")
        for k, v in zip(node.value.keys, node.value.values):
            if not (isinstance(k, ast.Constant) and isinstance(k.value, str)):
                raise SubmissionError("the keys of answers must be strings")
            if isinstance(v, ast.Constant) and isinstance(v.value, str):
                ex_id, _, part = k.value.rpartition(":")
                if not ex_id:
                    raise SubmissionError(f"answer key {k.value[:60]!r} must be 'exercise id:part'")
                out[(ex_id, part)] = v.value
            elif isinstance(v, ast.Dict):
                for pk, pv in zip(v.keys, v.values):
                    if not (isinstance(pk, ast.Constant) and isinstance(pk.value, str)
                            and isinstance(pv, ast.Constant) and isinstance(pv.value, str)):
                        raise SubmissionError(f"answers[{k.value[:60]!r}] must map part names to strings")
                    out[(k.value, pk.value)] = pv.value
            else:
                raise SubmissionError(f"answers[{k.value[:60]!r}] must be a string or a dictionary of strings")
    return out


def read_answers(path: "str | Path", max_bytes: int = 5_000_000) -> tuple[dict[tuple[str, str], str], dict]:
    """The answers of a submitted notebook, {(exercise id, part): text}, and its metadata.

    Tagged answer cells win over an ``answers = {...}`` cell. :class:`SubmissionError` if the
    file is too large, not JSON or not a notebook."""
    path = Path(path)
    size = path.stat().st_size
    if size > max_bytes:
        raise SubmissionError(f"the file is too large ({size} bytes, at most {max_bytes})")
    try:
        nb = json.loads(path.read_bytes().decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise SubmissionError(f"not a notebook: the file is not valid JSON ({type(exc).__name__})") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise SubmissionError("not a notebook: no list of cells")
    tagged: dict[tuple[str, str], str] = {}
    assigned: dict[tuple[str, str], str] = {}
    for cell in nb["cells"]:
        if not isinstance(cell, dict):
            continue
        meta = cell.get("metadata") if isinstance(cell.get("metadata"), dict) else {}
        tags = meta.get("tags") if isinstance(meta.get("tags"), list) else []
        key = None
        for tag in tags:
            if isinstance(tag, str) and tag.startswith(ANSWER_TAG + ":"):
                ex_id, _, part = tag[len(ANSWER_TAG) + 1:].rpartition(":")
                key = (ex_id, part)
        if key is None and isinstance(meta.get("mfm_exercises"), dict):
            m = meta["mfm_exercises"]
            if isinstance(m.get("exercise"), str) and isinstance(m.get("part"), str):
                key = (m["exercise"], m["part"])
        if key is not None:
            tagged[key] = _unwrap(_cell_source(cell))
        elif cell.get("cell_type") == "code":
            source = _cell_source(cell)
            if re.search(r"^answers\s*=", source, re.M):
                assigned.update(_answers_from_assignment(source))
    metadata = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    return {**assigned, **tagged}, metadata


# ------------------------------------------------------------------------------------ grading


def _safe_cell(text: str) -> str:
    """One line, bounded, and never read as a spreadsheet formula."""
    text = " ".join(str(text).split())
    if len(text) > _MAX_FEEDBACK:
        text = text[: _MAX_FEEDBACK - 1] + "…"
    return "'" + text if text[:1] in ("=", "+", "-", "@", "\t", "\r") else text


def _load_manifest(assignment_dir: Path) -> dict:
    path = assignment_dir / "manifest.json"
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise InstructorError(f"{path}: cannot read the manifest written by 'generate' ({exc.strerror})") from None
    except json.JSONDecodeError as exc:
        raise InstructorError(f"{path}: not valid JSON ({exc})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != MANIFEST_FORMAT:
        raise InstructorError(f"{path}: not a manifest of format {MANIFEST_FORMAT}")
    return manifest


def _find_submissions(submissions: Path, roster: Mapping) -> tuple[dict[str, Path], list[tuple[Path, str]]]:
    """{student id: notebook} and the files that could not be matched to a student."""
    found: dict[str, Path] = {}
    unmatched: list[tuple[Path, str]] = []
    for path in sorted(submissions.rglob("*.ipynb")):
        if ".ipynb_checkpoints" in path.parts or not path.is_file():
            continue
        rel = path.relative_to(submissions).parts
        candidates = [path.stem] + list(rel[:-1])  # file name, then folders (nbgrader: <student>/<assignment>/)
        sid = next((c for c in candidates if c in roster), None)
        if sid is None:
            unmatched.append((path, "no roster id in the file or folder name"))
        elif sid in found:
            unmatched.append((path, f"a second submission for {sid} (graded: {found[sid].name})"))
        else:
            found[sid] = path
    return found, unmatched


@dataclass
class GradeReport:
    """What :func:`grade` wrote: the rows of the per-part CSV and of the totals."""

    rows: list[dict]
    totals: list[dict]
    out: Path
    totals_path: Path
    problems: list[str]


_COLUMNS = ("student_id", "name", "exercise_id", "part", "points", "max_points", "status", "feedback", "file")


def grade(assignment_dir: "str | Path", submissions_dir: "str | Path", out_csv: "str | Path", *,
          timeout: float = 3.0, max_bytes: int = 5_000_000) -> GradeReport:
    """Grade every part of every student's submission (see the module docstring)."""
    assignment_dir, submissions = Path(assignment_dir), Path(submissions_dir)
    manifest = _load_manifest(assignment_dir)
    if not submissions.is_dir():
        raise InstructorError(f"{submissions}: no such folder of submissions")
    roster = manifest.get("students", {})
    found, unmatched = _find_submissions(submissions, roster)
    rows, totals, problems = [], [], []
    for path, why in unmatched:
        problems.append(f"{path}: {why}")
    for sid, info in roster.items():
        path = found.get(sid)
        answers: dict = {}
        status_all = "submitted"
        error = ""
        if path is None:
            status_all, error = "missing", "no submission"
        else:
            try:
                answers, meta = read_answers(path, max_bytes)
                claimed = meta.get("mfm_exercises", {}).get("student") if isinstance(meta.get("mfm_exercises"), dict) else None
                if claimed is not None and claimed != sid:
                    problems.append(f"{path}: the notebook was generated for {claimed!r}, graded as {sid!r}")
            except SubmissionError as exc:
                status_all, error = "error", str(exc)
            except (OSError, MemoryError, RecursionError) as exc:
                status_all, error = "error", f"cannot read the submission ({type(exc).__name__})"
        earned = possible = 0.0
        for entry in manifest["exercises"]:
            ex_id, pts = entry["id"], float(entry["points"])
            seed = info["variants"][ex_id]
            for part in info["parts"][ex_id]:
                possible += pts
                row = {"student_id": sid, "name": info.get("name", ""), "exercise_id": ex_id, "part": part,
                       "points": 0.0, "max_points": pts, "file": str(path.relative_to(submissions)) if path else ""}
                if status_all != "submitted":
                    row.update(status=status_all, feedback=error)
                else:
                    text = answers.get((ex_id, part))
                    row.update(_grade_part(ex_id, seed, part, text, timeout))
                    if row["status"] == "correct":
                        row["points"] = pts
                earned += row["points"]
                row["feedback"] = _safe_cell(row["feedback"])
                rows.append(row)
        totals.append({"student_id": sid, "name": info.get("name", ""), "points": earned, "max_points": possible,
                       "submission": status_all, "note": _safe_cell(error)})
    out = Path(out_csv)
    out.parent.mkdir(parents=True, exist_ok=True)
    _write_csv(out, _COLUMNS, rows)
    totals_path = out.with_name(out.stem + "_totals.csv")
    _write_csv(totals_path, ("student_id", "name", "points", "max_points", "submission", "note"), totals)
    return GradeReport(rows, totals, out, totals_path, problems)


def _grade_part(ex_id: str, seed: int, part: str, text: object, timeout: float) -> dict:
    if text is None:
        return {"status": "missing", "feedback": "no answer cell for this part"}
    if not isinstance(text, str) or not text.strip():
        return {"status": "missing", "feedback": "the answer is empty"}
    if len(text) > _MAX_ANSWER_CHARS:
        return {"status": "invalid", "feedback": f"the answer is too long ({len(text)} characters)"}
    try:
        verdict = exercise(ex_id, int(seed)).check(text, part, timeout=timeout)
    except Exception as exc:  # noqa: BLE001 - one answer must never stop the run
        return {"status": "error", "feedback": f"the checker failed on this answer ({type(exc).__name__})"}
    feedback = verdict.message + "".join(f"; hint: {h}" for h in verdict.hints)
    return {"status": verdict.status, "feedback": feedback}


def _write_csv(path: Path, columns: Iterable[str], rows: list[dict]) -> None:
    try:
        with path.open("w", newline="", encoding="utf-8") as fh:
            writer = csv.DictWriter(fh, fieldnames=list(columns), extrasaction="ignore")
            writer.writeheader()
            writer.writerows(rows)
    except OSError as exc:
        raise InstructorError(f"{path}: cannot write ({exc.strerror})") from None


def key_text(exercise_id: str, seed: int) -> dict[str, str]:
    """The typed answer key of one variant, {part: text}."""
    ex = exercise(exercise_id, seed)
    return {p: answer_text(ex.expected(p)) for p in ex.parts}
