"""The sheet's self-check cell: before handing in, a student runs :func:`check_my_answers`, which
reads the *saved* notebook (answers are read as the grader reads them, never run) and reports,
per part, notation that cannot be read and where (unknown name, missing operator, unbalanced
bracket...).  It never says whether an answer is right: it has no answer key (the sheet holds
only the names each exercise allows, which its prompt shows anyway).
"""

from __future__ import annotations

import json
import os
from pathlib import Path
from typing import Mapping

from .submissions import SubmissionError, choose_answers, read_notebook

__all__ = ["syntax_problem", "check_notebook", "check_my_answers"]


def syntax_problem(text: str, names: "list[str]", limits: "Mapping | None" = None) -> "str | None":
    """``None`` if ``text`` reads as an answer using only ``names``, else the parser's message
    (with the character position and a caret under it).  Only the notation is checked.

    >>> syntax_problem("m*g*l", ["m", "g", "l"]) is None
    True
    >>> print(syntax_problem("m*g*ll", ["m", "g", "l"]).splitlines()[-2:])
    ['    m*g*ll', '        ^']
    """
    import sympy as sp

    from ..safe_parse import AnswerError, Limits, Vocabulary, parse_answer

    lim = Limits(**{k: v for k, v in (limits or {}).items() if k in Limits.__dataclass_fields__})
    try:
        vocabulary = Vocabulary.build({n: sp.Symbol(n) for n in names}, limits=lim)
    except ValueError as exc:  # a damaged sheet
        return f"the sheet's list of names cannot be read ({exc})"
    try:
        from ..syntax_check import syntax_check
    except ImportError:  # the checker's own syntax check is not there: the same parser, directly
        syntax_check = None
    try:
        if syntax_check is not None:
            problems = syntax_check(text, vocabulary)
            if not problems:
                return None
            first = problems[0]
            return str(first) + "".join("\n    " + line for line in first.pointer.splitlines())
        parse_answer(text, vocabulary)
    except AnswerError as exc:
        if exc.position is None:
            return str(exc)
        return str(exc) + "".join("\n    " + line for line in exc.pointer().splitlines())
    except (ValueError, ArithmeticError, RecursionError) as exc:
        return f"cannot be read ({type(exc).__name__})"
    return None


def check_notebook(path: "str | Path") -> list[str]:
    """One line per part of a saved sheet: ``ok``, ``no answer yet`` or the notation problem."""
    nb = read_notebook(path)
    meta = nb.metadata.get("mfm_exercises") if isinstance(nb.metadata.get("mfm_exercises"), dict) else {}
    parts = meta.get("parts") or {}
    names = meta.get("names") or {}
    if not parts:
        raise SubmissionError("this notebook is not an exercise sheet (no mfm_exercises metadata)")
    chosen, unused = choose_answers(nb, parts)
    lines = []
    for (ex_id, part), choice in chosen.items():
        label = f"{ex_id} {part}"
        vocab = names.get(ex_id, {}) if isinstance(names.get(ex_id), dict) else {}
        if choice.error:
            lines.append(f"{label}: {choice.error}")
        elif choice.text is None:
            lines.append(f"{label}: no answer yet")
        else:
            problem = syntax_problem(choice.text, vocab.get("names", []), vocab.get("limits"))
            lines.append(f"{label}: " + ("readable" if problem is None else f"cannot be read: {problem}"))
        if choice.note:
            lines.append(f"    note: {choice.note}")
    lines += [f"note: {u}" for u in unused + nb.notes]
    return lines


def _find_sheet(student: "str | None") -> "Path | None":
    candidates = []
    for env in ("JPY_SESSION_NAME", "__vsc_ipynb_file__"):
        value = os.environ.get(env)
        if value and value.endswith(".ipynb"):
            candidates.append(Path(value))
    try:
        from IPython import get_ipython

        shell = get_ipython()
        value = shell.user_ns.get("__vsc_ipynb_file__") if shell is not None else None
        if isinstance(value, str):
            candidates.append(Path(value))
    except ImportError:  # pragma: no cover
        pass
    mine = []
    for path in Path.cwd().glob("*.ipynb"):
        try:
            meta = json.loads(path.read_text(encoding="utf-8")).get("metadata", {})
        except (OSError, UnicodeDecodeError, json.JSONDecodeError, AttributeError):
            continue
        if isinstance(meta.get("mfm_exercises"), dict) and student in (None, meta["mfm_exercises"].get("student")):
            mine.append(path)
    candidates += sorted(mine, key=lambda p: p.stat().st_mtime, reverse=True)
    return next((p for p in candidates if p.is_file()), None)


def check_my_answers(student: "str | None", path: "str | Path | None" = None) -> None:
    """Print the self-check of the saved sheet of ``student`` (found in the current folder unless
    ``path`` is given; ``None``: the newest sheet there)."""
    sheet = Path(path) if path is not None else _find_sheet(student)
    if sheet is None:
        print("Could not find your saved sheet in this folder: save the notebook (Ctrl-S) and run this cell again.")
        return
    try:
        lines = check_notebook(sheet)
    except SubmissionError as exc:
        print(f"{sheet.name}: {exc}")
        return
    print(f"Self-check of {sheet.name} (notation only; it does not say whether an answer is right):")
    print("\n".join(lines))
