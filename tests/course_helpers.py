"""Shared helpers of the course-workflow tests: fill a generated sheet as a student would."""

from __future__ import annotations

import builtins
import contextlib
from pathlib import Path

from mfm_sym.exercises import exercise
from mfm_sym.exercises.course.sheets import fill_sheet
from mfm_sym.exercises.course.submissions import answer_tag_of


def answer_cells(nb) -> dict:
    """{(exercise id, part): the answer cell} of a sheet."""
    return {answer_tag_of(c.metadata): c for c in nb.cells if answer_tag_of(c.metadata)}


def fill(sheet: Path, answers: dict, out: Path, extra_cells=(), fence: bool = True) -> Path:
    """Copy ``sheet`` to ``out`` with the answer cells of ``answers`` typed in, as a student would."""
    return fill_sheet(sheet, answers, out, extra_cells, fence)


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
