"""Shared helpers of the course-workflow tests: fill a generated sheet as a student would."""

from __future__ import annotations

import builtins
import contextlib
from pathlib import Path

import nbformat

from mfm_sym.exercises import exercise
from mfm_sym.exercises.course.submissions import ANSWER_TAG


def answer_cells(nb) -> dict:
    """{(exercise id, part): the answer cell} of a sheet."""
    out = {}
    for cell in nb.cells:
        for tag in cell.metadata.get("tags", []):
            if tag.startswith(ANSWER_TAG + ":"):
                ex_id, _, part = tag[len(ANSWER_TAG) + 1:].rpartition(":")
                out[(ex_id, part)] = cell
    return out


def fill(sheet: Path, answers: dict, out: Path, extra_cells=(), fence: bool = True) -> Path:
    """Copy ``sheet`` to ``out`` with the answer cells of ``answers`` typed in (inside the fence
    the sheet offers), and code cells ``extra_cells`` appended."""
    nb = nbformat.read(str(sheet), as_version=4)
    cells = answer_cells(nb)
    for key, text in answers.items():
        cells[key].source = f"```\n{text}\n```" if fence else text
    for source in extra_cells:
        nb.cells.append(nbformat.v4.new_code_cell(source))
    out.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(out))
    return out


def key(manifest: dict, sid: str) -> dict:
    """{(exercise id, part): the typed key} of a student."""
    info = manifest["students"][sid]
    return {(e, p): exercise(e, info["variants"][e]).answer_text(p) for e in info["variants"] for p in info["parts"][e]}


@contextlib.contextmanager
def eval_exec_trap(markers=("pwned", "__import__", "__subclasses__")):
    """Record every eval/exec of text that contains a hostile marker (the list yielded must stay empty)."""
    calls: list = []
    real_eval, real_exec = builtins.eval, builtins.exec

    def trap(name, real):
        def wrapped(*args, **kwargs):
            source = args[0] if args else ""
            if isinstance(source, str) and any(h in source for h in markers):
                calls.append((name, source[:80]))
            return real(*args, **kwargs)
        return wrapped

    builtins.eval, builtins.exec = trap("eval", real_eval), trap("exec", real_exec)
    try:
        yield calls
    finally:
        builtins.eval, builtins.exec = real_eval, real_exec
