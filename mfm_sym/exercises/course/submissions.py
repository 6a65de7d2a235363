"""Read submitted notebooks without running them, and match them to the roster.

The rule (also in ``mfm_sym/exercises/README.md``): **every answer the student gave is graded
exactly once.**

* Answers come from the sheet's answer cells (Markdown cells tagged ``mfm-answer:<id>:<part>``)
  and from code cells that build a dictionary ``answers`` (``answers = {...}``,
  ``answers = dict(...)``, ``answers["id:part"] = "..."``, ``answers.update({...})``).  Code is
  read with :mod:`ast`, never executed; only literal values count (a string, or a number).
* The placeholder ``YOUR ANSWER HERE`` and empty cells are no answer; a placeholder line kept
  above or below the typed answer is dropped, the rest of the cell is the answer.
* Lines of a code cell that are not Python (``%magic``, ``!pip install``, a syntax error) do not
  hide the ``answers`` statement: the statement itself is read if it parses on its own.
* A malformed entry (``answers = {"id:E": E}``: a name, not text) costs that part only, with a
  message naming the cell and the part; the rest of the notebook is graded.
* When two places answer the same part, one is graded: the sheet's answer cell before an
  ``answers`` cell, and among ``answers`` cells the last one in the notebook (as running it from
  the top would leave it); a malformed entry never wins over a readable one.  The grade's note
  says which was used and why.  An answer for a part that is not on the student's sheet is
  reported, not silently dropped.

Files are matched to students by the student id that ``generate`` records in the notebook's
metadata (so LMS-renamed files such as ``name_1234_5678_s003.ipynb`` or ``s001 (1).ipynb`` are
found), else by a roster id in the file name or a folder name (nbgrader's
``submitted/<id>/<assignment>/``).  With several files for one student the newest (modification
time) is graded and the others are reported.
"""

from __future__ import annotations

import ast
import hashlib
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Mapping, Sequence

__all__ = ["ANSWER_TAG", "PLACEHOLDER", "SubmissionError", "Candidate", "Choice", "Notebook", "read_notebook",
           "choose_answers", "SubmissionFile", "find_submissions", "answer_cell_text", "answer_tag_of", "MAX_BYTES"]

ANSWER_TAG = "mfm-answer"
PLACEHOLDER = "YOUR ANSWER HERE"
MAX_BYTES = 5_000_000
_MAX_CODE_LINES = 2000


class SubmissionError(ValueError):
    """A submission that cannot be read at all (the message says why)."""


@dataclass(frozen=True)
class Candidate:
    """One answer found in a notebook for (exercise id, part); ``part`` is ``None`` when the key
    named only the exercise.  ``text`` is ``None`` for a malformed entry (``error`` says why)."""

    exercise_id: str
    part: "str | None"
    text: "str | None"
    where: str
    kind: str  # "answer cell" or "answers cell"
    order: int
    error: str = ""


@dataclass(frozen=True)
class Choice:
    """The answer graded for one part: its text (``None``: none or malformed), where it came
    from, and a note when other places answered the same part."""

    text: "str | None"
    where: str = ""
    error: str = ""
    note: str = ""


@dataclass
class Notebook:
    candidates: list[Candidate]
    metadata: dict
    notes: list[str] = field(default_factory=list)

    @property
    def student(self) -> "str | None":
        m = self.metadata.get("mfm_exercises")
        sid = m.get("student") if isinstance(m, dict) else None
        return sid if isinstance(sid, str) else None


# ------------------------------------------------------------------------------------ cells


def _cell_source(cell: Mapping) -> str:
    source = cell.get("source", "")
    if isinstance(source, list) and all(isinstance(s, str) for s in source):
        return "".join(source)
    if isinstance(source, str):
        return source
    raise SubmissionError("a cell's source is not text")


_FENCE_LINE = re.compile(r"^\s*(```+|~~~+)\s*[\w-]*\s*$")  # a fence line (with a language name)


def _is_placeholder(line: str) -> bool:
    return line.strip().strip("`$*_ ").strip().upper() == PLACEHOLDER


def answer_cell_text(source: str) -> str:
    """The answer typed in an answer cell: fences, back quotes and ``$`` unwrapped, placeholder
    lines dropped ("" when nothing is left).

    >>> answer_cell_text("```\\nYOUR ANSWER HERE\\nm*g*l\\n```")
    'm*g*l'
    >>> answer_cell_text("`YOUR ANSWER HERE`")
    ''
    """
    lines = [ln for ln in source.splitlines() if not _is_placeholder(ln) and not _FENCE_LINE.match(ln)]
    text = "\n".join(lines).strip()
    if len(text) >= 2 and text.startswith("`") and text.endswith("`") and "`" not in text[1:-1]:
        text = text[1:-1].strip()
    if len(text) >= 2 and text.startswith("$") and text.endswith("$"):
        text = text.strip("$").strip()
    return text


def answer_tag_of(meta: Mapping) -> "tuple[str, str] | None":
    """(exercise id, part) of an answer cell from its metadata, or None."""
    tags = meta.get("tags") if isinstance(meta.get("tags"), list) else []
    for tag in tags:
        if isinstance(tag, str) and tag.startswith(ANSWER_TAG + ":"):
            ex_id, _, part = tag[len(ANSWER_TAG) + 1:].rpartition(":")
            if ex_id and part:
                return ex_id, part
    m = meta.get("mfm_exercises")
    if isinstance(m, dict) and isinstance(m.get("exercise"), str) and isinstance(m.get("part"), str):
        return m["exercise"], m["part"]
    return None


# ------------------------------------------------------------------------------------ answers cells

_HELP_LINE = re.compile(r"^\??[\w.]+\?{1,2}$")  # IPython's help: name? or ?name
_PARSE_BUDGET = 2_000_000  # characters re-parsed while looking for answers statements in a broken cell
_MENTIONS_ANSWERS = re.compile(r"^\s*answers\s*(?::[^=\n]*)?(=|\[|\.update\b)", re.M)


def _python_lines(source: str) -> list[str]:
    """The cell's lines with IPython-only lines (``%magic``, ``!shell``, ``help?``) blanked."""
    lines = source.splitlines()[:_MAX_CODE_LINES]
    out = []
    for k, line in enumerate(lines):
        s = line.strip()
        if s.startswith(("%", "!")) or _HELP_LINE.match(s):
            out.append("")
        else:
            out.append(line)
    return out


def _parse_statements(source: str, where: str) -> tuple[list[ast.stmt], list[str]]:
    """Top-level statements that mention ``answers``, read even when other lines are not Python."""
    lines = _python_lines(source)
    notes = []
    try:
        return list(ast.parse("\n".join(lines)).body), notes
    except (SyntaxError, ValueError, RecursionError, MemoryError) as exc:
        line = getattr(exc, "lineno", None)
        notes.append(f"{where}: {'line ' + str(line) + ' ' if line else ''}is not plain Python "
                     f"({type(exc).__name__}); the answers statements were read on their own")
    body: list[ast.stmt] = []
    starts = [k for k, ln in enumerate(lines) if _MENTIONS_ANSWERS.match(ln) and not ln[:1].isspace()]
    budget = _PARSE_BUDGET
    for k in starts:
        for j in range(k + 1, min(len(lines), k + 400) + 1):
            chunk = "\n".join(lines[k:j])
            budget -= len(chunk)
            if budget < 0:
                notes.append(f"{where}: too irregular to read further; the answers statements from line {k + 1} "
                             "on were not read")
                return body, notes
            try:
                tree = ast.parse(chunk)
            except (SyntaxError, ValueError, RecursionError, MemoryError):
                continue
            body += [ast.increment_lineno(s, k) for s in tree.body]
            break
        else:
            notes.append(f"{where}: the answers statement on line {k + 1} is not valid Python and was not read")
    return body, notes


def _literal_text(node: ast.AST) -> "tuple[str | None, str]":
    """(text, "") for a literal string or number, else (None, what it is)."""
    if isinstance(node, ast.Constant):
        if isinstance(node.value, str):
            return node.value, ""
        if isinstance(node.value, (int, float)) and not isinstance(node.value, bool):
            return repr(node.value), ""
    kind = {ast.Name: "a Python name", ast.Call: "a function call", ast.JoinedStr: "an f-string",
            ast.BinOp: "a Python expression", ast.Attribute: "an attribute"}.get(type(node), "not a literal")
    return None, kind


def _segment(source: str, node: ast.AST) -> str:
    try:
        text = ast.get_source_segment(source, node) or ""
    except (ValueError, IndexError):
        text = ""
    text = " ".join(text.split())
    return text if len(text) <= 40 else text[:39] + "…"


class _AnswersReader:
    """Collect the entries of ``answers`` from the statements of one code cell."""

    def __init__(self, source: str, where: str, order: int):
        self.source, self.where, self.order = source, where, order
        self.found: list[Candidate] = []
        self.notes: list[str] = []

    def add(self, key_node: "ast.AST | None", value: ast.AST, outer: "str | None" = None) -> None:
        key, _ = _literal_text(key_node) if key_node is not None else (None, "")
        if key is None:
            self.notes.append(f"{self.where}: an answers key is not a literal string "
                              f"({_segment(self.source, key_node) if key_node else '**…'}), ignored")
            return
        if outer is None and isinstance(value, ast.Dict):
            for k, v in zip(value.keys, value.values):
                self.add(k, v, outer=key)
            return
        if outer is not None:
            ex_id, part = outer, key
        else:
            ex_id, sep, part = key.rpartition(":")
            if not sep:
                ex_id, part = key, None
        text, what = _literal_text(value)
        label = f"{ex_id}:{part}" if part else ex_id
        error = "" if text is not None else (
            f"{self.where}: the answer to {label} is {what} ({_segment(self.source, value)}), not text: "
            "write it in quotes, e.g. \"m*g*l\"")
        self.found.append(Candidate(ex_id, part, text, self.where, "answers cell", self.order, error))

    def mapping(self, node: ast.AST) -> None:
        if isinstance(node, ast.Dict):
            for k, v in zip(node.keys, node.values):
                self.add(k, v)
        elif isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "dict":
            for arg in node.args:
                if isinstance(arg, (ast.List, ast.Tuple)):
                    for pair in arg.elts:
                        if isinstance(pair, (ast.Tuple, ast.List)) and len(pair.elts) == 2:
                            self.add(pair.elts[0], pair.elts[1])
                else:
                    self.mapping(arg)
            for kw in node.keywords:
                if kw.arg is None:
                    self.mapping(kw.value)
                else:
                    self.add(ast.Constant(kw.arg), kw.value)
        else:
            self.notes.append(f"{self.where}: answers is set to {_segment(self.source, node)}, not a dictionary "
                              "of literal answers; ignored")

    def statement(self, node: ast.stmt) -> None:
        if isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            if node.value is None:
                return
            for t in targets:
                if isinstance(t, ast.Name) and t.id == "answers":
                    self.mapping(node.value)
                elif (isinstance(t, ast.Subscript) and isinstance(t.value, ast.Name) and t.value.id == "answers"):
                    self.add(t.slice, node.value)
        elif (isinstance(node, ast.Expr) and isinstance(node.value, ast.Call)
              and isinstance(node.value.func, ast.Attribute) and node.value.func.attr == "update"
              and isinstance(node.value.func.value, ast.Name) and node.value.func.value.id == "answers"):
            self.mapping(ast.Call(ast.Name("dict"), node.value.args, node.value.keywords))


def _in_order(statements: Iterable[ast.stmt]) -> Iterable[ast.stmt]:
    """The statements and those nested in blocks (``if``, ``with``, ``for``, ``try``, ``def``), in
    source order: an answer typed inside a block is still an answer."""
    for node in statements:
        yield node
        for name in ("body", "orelse", "finalbody"):
            yield from _in_order(getattr(node, name, None) or [])
        for handler in getattr(node, "handlers", None) or []:
            yield from _in_order(handler.body)


def _answers_cell(source: str, where: str, order: int) -> tuple[list[Candidate], list[str]]:
    statements, notes = _parse_statements(source, where)
    reader = _AnswersReader(source, where, order)
    for node in _in_order(statements):
        reader.statement(node)
    return reader.found, notes + reader.notes


# ------------------------------------------------------------------------------------ notebooks


def read_notebook(path: "str | Path", max_bytes: int = MAX_BYTES) -> Notebook:
    """Every answer a notebook gives (see the module docstring). :class:`SubmissionError` only
    when the file as a whole cannot be read (too large, not JSON, not a notebook)."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > max_bytes:
            raise SubmissionError(f"the file is too large ({size} bytes, at most {max_bytes})")
        data = path.read_bytes()
    except OSError as exc:
        raise SubmissionError(f"cannot read the file ({exc.strerror})") from None
    return notebook_from_bytes(data)


def notebook_from_bytes(data: bytes) -> Notebook:
    """:func:`read_notebook` on the bytes of a notebook file."""
    try:
        nb = json.loads(data.decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise SubmissionError(f"not a notebook: the file is not valid JSON ({type(exc).__name__})") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise SubmissionError("not a notebook: no list of cells")
    candidates: list[Candidate] = []
    notes: list[str] = []
    for n, cell in enumerate(nb["cells"], 1):
        if not isinstance(cell, dict):
            continue
        meta = cell.get("metadata") if isinstance(cell.get("metadata"), dict) else {}
        key = answer_tag_of(meta)
        try:
            source = _cell_source(cell)
        except SubmissionError:
            if key is not None:
                candidates.append(Candidate(key[0], key[1], None, f"cell {n}", "answer cell", n,
                                            f"cell {n}: the answer cell's source is not text"))
            continue
        if key is not None:
            text = answer_cell_text(source)
            if text:
                candidates.append(Candidate(key[0], key[1], text, f"cell {n} (the answer cell)", "answer cell", n))
        elif cell.get("cell_type") == "code" and _MENTIONS_ANSWERS.search(source):
            found, cell_notes = _answers_cell(source, f"cell {n} (answers)", n)
            candidates += found
            notes += cell_notes
    metadata = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    return Notebook(candidates, metadata, notes)


def _normal(text: str) -> str:
    return "".join(text.split())


def _pick(cands: Sequence[Candidate]) -> Choice:
    readable = [c for c in cands if c.text is not None]
    broken = [c for c in cands if c.text is None]
    if not readable:
        return Choice(None, broken[-1].where, broken[-1].error)
    # the sheet's answer cell first; among answers cells the last one
    cells = [c for c in readable if c.kind == "answer cell"]
    used = cells[0] if cells else readable[-1]
    others = [c for c in readable if c is not used]
    notes = []
    same = [c for c in others if _normal(c.text) == _normal(used.text)]
    differ = [c for c in others if c not in same]
    if differ:
        why = ("the sheet's answer cell is graded before an answers cell" if used.kind == "answer cell"
               else "the last answers cell in the notebook is graded, as running it from the top would leave it")
        notes.append(f"graded the answer from {used.where}; {', '.join(c.where for c in differ)} gave another "
                     f"answer, not graded ({why})")
    if same:
        notes.append(f"the same answer is also in {', '.join(c.where for c in same)}")
    if broken:
        notes.append("not graded: " + "; ".join(c.error for c in broken))
    return Choice(used.text, used.where, "", "; ".join(notes))


def choose_answers(notebook: Notebook, parts: Mapping[str, Sequence[str]]) -> tuple[dict, list[str]]:
    """{(exercise id, part): :class:`Choice`} for every part of the sheet (``parts``: exercise id →
    part names), and the notes on answers that matched no part of the sheet."""
    by_part: dict[tuple[str, str], list[Candidate]] = {}
    unused: list[str] = []
    for c in notebook.candidates:
        names = parts.get(c.exercise_id)
        part = c.part
        if names is not None and part is None and len(names) == 1:
            part = names[0]
        if names is None or part not in names:
            label = f"{c.exercise_id}:{c.part}" if c.part else c.exercise_id
            if names is None:
                why = "no exercise of this sheet"
            elif part is None:
                why = f"name the part: one of {', '.join(names)}"
            else:
                why = f"this exercise's parts are {', '.join(names)}"
            unused.append(f"{c.where}: an answer to {label!r} was not graded ({why})")
            continue
        by_part.setdefault((c.exercise_id, part), []).append(c)
    chosen = {}
    for ex_id, names in parts.items():
        for p in names:
            cands = by_part.get((ex_id, p))
            chosen[(ex_id, p)] = _pick(cands) if cands else Choice(None)
    return chosen, unused


# ------------------------------------------------------------------------------------ matching files


@dataclass
class SubmissionFile:
    """The file graded for one student, with what the matching found out."""

    student: str
    path: Path
    mtime: float
    sha256: str
    notes: list[str] = field(default_factory=list)
    conflicts: list[str] = field(default_factory=list)  #: name and notebook disagree: a person should look


def _claimed_student(path: Path, max_bytes: int) -> "str | None":
    try:
        if path.stat().st_size > max_bytes:
            return None
        meta = json.loads(path.read_bytes().decode("utf-8")).get("metadata", {})
        sid = meta.get("mfm_exercises", {}).get("student")
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError, AttributeError):
        return None
    return sid if isinstance(sid, str) else None


_COPY_SUFFIX = re.compile(r"(\s*\(\d+\)|-\d+|_\d+)$")


def _name_match(path: Path, root: Path, roster: Iterable[str]) -> "str | None":
    """A roster id from the file name (``s001``, ``s001 (1)``, ``name_1234_5678_s001``) or a folder."""
    ids = sorted(roster, key=len, reverse=True)
    stem = path.stem
    for candidate in (stem, _COPY_SUFFIX.sub("", stem)):
        for sid in ids:
            if candidate == sid or candidate.endswith("_" + sid):
                return sid
    for folder in path.relative_to(root).parts[:-1]:
        if folder in ids:
            return folder
    return None


def _digest(path: Path) -> str:
    try:
        return hashlib.sha256(path.read_bytes()).hexdigest()
    except OSError:
        return ""


def find_submissions(folder: "str | Path", roster: Iterable[str], max_bytes: int = MAX_BYTES
                     ) -> tuple[dict[str, SubmissionFile], list[str]]:
    """{student id: the file to grade} under ``folder`` and the problems found (files matching
    nobody, duplicates, a file whose name and recorded student differ)."""
    root = Path(folder)
    roster = set(roster)
    by_student: dict[str, list[tuple[Path, list[str]]]] = {}
    problems: list[str] = []
    for path in sorted(root.rglob("*.ipynb")):
        if ".ipynb_checkpoints" in path.parts or not path.is_file():
            continue
        rel = path.relative_to(root)
        claimed = _claimed_student(path, max_bytes)
        named = _name_match(path, root, roster)
        notes, conflicts = [], []
        if claimed in roster:
            sid = claimed
            if named is not None and named != claimed:
                conflicts.append(f"{rel}: the file name says {named!r} but the notebook was generated for "
                                 f"{claimed!r}; it counts as a submission of {claimed!r}")
            elif named is None:
                notes.append(f"{rel}: matched to {claimed!r} by the student id recorded in the notebook")
        elif named is not None:
            sid = named
            if claimed is not None:
                notes.append(f"{rel}: the notebook records student {claimed!r}, who is not on the roster; "
                             f"graded as {named!r} (file name)")
        else:
            problems.append(f"{rel}: matches no student of the roster (no roster id in the notebook's metadata, "
                            "the file name or a folder name); not graded")
            continue
        by_student.setdefault(sid, []).append((path, notes + conflicts, conflicts))
    found: dict[str, SubmissionFile] = {}
    for sid, files in by_student.items():
        def mtime(p: Path) -> float:
            try:
                return p.stat().st_mtime
            except OSError:
                return 0.0
        files.sort(key=lambda f: (mtime(f[0]), str(f[0])))
        path, notes, _ = files[-1]
        sub = SubmissionFile(sid, path, mtime(path), _digest(path), list(notes),
                             [c for f in files for c in f[2]])
        if len(files) > 1:
            older = ", ".join(str(f[0].relative_to(root)) for f in files[:-1])
            sub.notes.append(f"{len(files)} files for {sid}: graded the newest, {path.relative_to(root)}; "
                             f"not graded: {older}")
        problems += sub.notes + [c for c in sub.conflicts if c not in sub.notes]
        found[sid] = sub
    return found, problems
