"""``check_bank(folder)``: every exercise of a course folder checked before it reaches a student.

For each exercise file and each of ``seeds`` variants:

* the file reads (structure, names, model) and the variant builds (every key computed);
* each part's key, typed as text, is accepted by the real grader, also with every name written
  as the prompt shows it (``θ̇``, ``J₂``);
* every named wrong answer is rejected, and with its feedback;
* the seeds give more than one variant when the file draws anything (when the seeds checked
  happen to coincide, a few more are tried before this is reported);
* the prompt renders: its math is valid for the book's MathJax (statement, questions, hints,
  feedback);
* every name of a key is introduced: written in the statement's or the question's math, or given
  a meaning in ``[names]``.

A failure names the file, the line and the part.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from ..bank import BankError, Exercise, answer_text
from ..safe_parse import display_name, spellings
from .banks import exercise_files
from .fileformat import AuthoringError, ExerciseFile
from .latex_check import latex_problems, math_segments

__all__ = ["Problem", "FileReport", "check_bank", "check_file"]

_MORE_SEEDS = 12  # seeds tried beyond the checked ones before "the draws change nothing" is reported


@dataclass(frozen=True)
class Problem:
    """One failed check: where (file, line, part) and what."""

    file: str
    line: "int | None"
    part: "str | None"
    message: str

    def __str__(self) -> str:
        loc = f"{self.file}:{self.line}" if self.line else self.file
        return f"{loc}: " + (f"part '{self.part}': " if self.part else "") + self.message


@dataclass
class FileReport:
    """The checks of one exercise file."""

    file: str
    exercise_id: str = ""
    variants: int = 0
    distinct: int = 0
    parts: int = 0
    wrong_answers: int = 0
    problems: list[Problem] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return not self.problems

    def summary(self) -> str:
        if not self.ok:
            return f"FAILED {self.file}: {len(self.problems)} problem(s)"
        return (f"ok {self.exercise_id} ({self.file}): {self.parts} part(s), {self.variants} variants "
                f"({self.distinct} distinct), {self.wrong_answers} named wrong answer(s) rejected")


def check_bank(folder: "str | Path", seeds: int = 4) -> list[FileReport]:
    """Check every exercise file of ``folder`` (see the module docstring); one report per file."""
    try:
        files = exercise_files(folder)
    except AuthoringError as exc:
        return [FileReport(str(folder), problems=[_from_error(exc)])]
    return [check_file(ef, seeds) for ef in files]


def check_file(ef: ExerciseFile, seeds: int = 4) -> FileReport:
    """Check one exercise file over the variants 0 .. seeds-1."""
    report = FileReport(str(ef.path), ef.id, parts=len(ef.parts))
    fingerprints = set()
    for seed in range(seeds):
        try:
            ex = Exercise(ef.template(), seed)
        except AuthoringError as exc:
            report.problems.append(_from_error(exc, f"variant {seed}: "))
            break
        except (BankError, ValueError, TypeError, ArithmeticError) as exc:
            report.problems.append(Problem(str(ef.path), None, None, f"variant {seed}: {exc}"))
            break
        report.variants += 1
        fingerprints.add((ex.statement, tuple(answer_text(ex.expected(p)) for p in ex.parts)))
        _check_variant(ef, ex, report)
        if report.problems:
            break
    report.distinct = len(fingerprints)
    if not report.problems and ef.draws and seeds > 1 and report.distinct < 2:
        for seed in range(seeds, seeds + _MORE_SEEDS):  # a few draws may coincide by chance: look further
            ex = Exercise(ef.template(), seed)
            fingerprints.add((ex.statement, tuple(answer_text(ex.expected(p)) for p in ex.parts)))
            if len(fingerprints) > 1:
                break
        if len(fingerprints) < 2:
            report.problems.append(Problem(str(ef.path), ef.lines.find(("draw",)), None,
                                           f"the seeds 0..{seeds + _MORE_SEEDS - 1} all give the same variant: the "
                                           "draws change nothing in the statement or the keys"))
    return report


def _check_variant(ef: ExerciseFile, ex: Exercise, report: FileReport) -> None:
    def fail(k: "int | None", path: tuple, message: str) -> None:
        part = ef.parts[k - 1]["name"] if k else None
        report.problems.append(Problem(str(ef.path), ef.lines.find(path), part, f"variant {ex.seed}: {message}"))

    statement_path = ("exercise", "statement")
    for problem in latex_problems(ex.statement):
        fail(None, statement_path, f"the prompt does not render: {problem}")
    introduced = _introduced(ex.statement) | set(ef.data.get("names", {}))
    for k, name in enumerate(ex.parts, 1):
        part = ex.part(name)
        path = ("part", k)
        for text, where in [(part.ask, "ask")] + [(h, "hints") for h in part.hints]:
            for problem in latex_problems(text):
                fail(k, (*path, where), f"{where} does not render: {problem}")
        key = ex.answer_text(name)
        verdict = ex.check(key, name)
        if verdict.status != "correct":
            fail(k, path, f"the grader does not accept the key {key[:80]!r}: {verdict.message}")
            continue
        shown = _as_displayed(key, ex)
        if shown != key:
            verdict = ex.check(shown, name)
            if verdict.status != "correct":
                fail(k, path, f"the key with the names as the prompt shows them ({shown[:80]!r}) is not accepted: "
                              f"{verdict.message}")
        here = introduced | _introduced(part.ask)
        missing = [s.name for s in _symbols(part.expected) if not _is_introduced(s.name, here)]
        if missing:
            fail(k, path, f"the key uses {', '.join(sorted(missing))}, which the statement never introduces: write "
                          "them in its math or give their meaning in [names]")
        for j, wrong in enumerate(part.wrong, 1):
            wpath = (*path, "wrong", j)
            for problem in latex_problems(wrong.feedback):
                fail(k, (*wpath, "feedback"), f"wrong answer {j} ({wrong.name}): feedback does not render: {problem}")
            text = answer_text(wrong.answer)
            verdict = ex.check(text, name)
            if verdict.status == "correct":
                fail(k, wpath, f"wrong answer {j} ({wrong.name}) equals the key in this variant: the grader would "
                               "accept it")
            elif verdict.status == "invalid":
                fail(k, wpath, f"wrong answer {j} ({wrong.name}) cannot be typed with the exercise's names: "
                               f"{verdict.message}")
            elif wrong.feedback not in verdict.message:
                earlier = [f"{i} ({w.name})" for i, w in enumerate(part.wrong[:j - 1], 1) if w.feedback in verdict.message]
                why = (f"it gives the same answer as wrong answer {earlier[0]}, whose feedback is shown instead"
                       if earlier else f"the grader cannot tell it: {verdict.message}")
                fail(k, wpath, f"wrong answer {j} ({wrong.name}) is never told its feedback: {why}")
            elif ex.seed == 0:
                report.wrong_answers += 1


def _symbols(expr) -> list:
    return sorted(getattr(expr, "free_symbols", set()), key=lambda s: s.name)


_TOKEN_END = r"(?![A-Za-z0-9_])"


def _as_displayed(text: str, ex: Exercise) -> str:
    """``text`` with every name written as the prompt's list of names shows it (θ̇, J₂)."""
    names = sorted(ex.vocabulary.symbols, key=len, reverse=True)
    shown = {n: display_name(n) for n in names if n in ex.symbols}
    if not shown:
        return text
    pattern = re.compile(r"(?<![A-Za-z0-9_])(" + "|".join(map(re.escape, shown)) + r")" + _TOKEN_END)
    return pattern.sub(lambda m: shown[m.group(1)], text)


def _introduced(markdown: str) -> set[str]:
    """The LaTeX of the math of ``markdown`` (searched for the spellings of each name), spacing
    commands as spaces."""
    segments, _ = math_segments(markdown)
    return {"\x00" + re.sub(r"\\[,;:! ]", " ", tex) for _, tex in segments}


def _is_introduced(name: str, introduced: set[str]) -> bool:
    if name in introduced:
        return True
    for base_end in ("_ddot", "_dot"):
        if name.endswith(base_end) and _is_introduced(name[: -len(base_end)], introduced):
            return True  # a rate is introduced with its coordinate
    if name == "t":
        return True
    texts = [s[1:] for s in introduced if s.startswith("\x00")]
    for spelling in spellings(name):
        compact = re.sub(r"\s+", "", spelling)
        if not compact.isascii():
            continue
        pattern = r"\s*".join(map(re.escape, compact))
        if compact[-1].isalpha():
            pattern += r"(?![A-Za-z])"
        if compact[0].isalpha():
            pattern = r"(?<![A-Za-z\\])" + pattern
        if any(re.search(pattern, tex) for tex in texts):
            return True
    return False


def _from_error(exc: Exception, prefix: str = "") -> Problem:
    """A :class:`Problem` from an error message that starts with ``file:line: [part N 'name':]``."""
    text = str(exc)
    m = re.match(r"^(.*?\.toml)(?::(\d+))?: (?:part \d+ '([^']*)': )?(.*)$", text, flags=re.S)
    if not m:
        return Problem("?", None, None, prefix + text)
    return Problem(m.group(1), int(m.group(2)) if m.group(2) else None, m.group(3), prefix + m.group(4))
