"""Syntax-only checking of typed answers: is the notation readable, and where is it not?

:func:`syntax_check` parses an answer with the same safe parser the grader uses
(:mod:`mfm_sym.exercises.safe_parse`, nothing is evaluated) and reports each part whose text
cannot be read, with the character position.  It never compares with the expected answer, so it
reveals nothing about correctness: a sheet's self-check cell can run it before submission.

>>> from mfm_sym.exercises import exercise
>>> from mfm_sym.exercises.syntax_check import syntax_check
>>> ex = exercise("ch04.pendulum.B", seed=1)
>>> syntax_check("[l*cos(theta), l*sin(theta), 1]", ex)
[]
>>> [p.code for p in syntax_check("[l*cos(theta, 1]", ex)]
['syntax']
>>> problem = syntax_check("l*sin(thetta)", ex)[0]
>>> problem.part, problem.position, problem.message
('B', 6, "unknown name 'thetta' (did you mean 'theta'?)")
>>> print(problem.pointer)
l*sin(thetta)
      ^
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Mapping, Union

from .safe_parse import AnswerError, Vocabulary, parse_answer

if TYPE_CHECKING:  # pragma: no cover
    from .bank import Exercise

__all__ = ["SyntaxProblem", "syntax_check"]


@dataclass(frozen=True)
class SyntaxProblem:
    """Why one part's answer cannot be read.

    ``part`` is the part name (``None`` when a bare vocabulary was given), ``code`` one of
    :data:`~mfm_sym.exercises.safe_parse.ERROR_CODES`, ``message`` the explanation without the
    position, ``position`` the 0-based character where the problem starts (``None`` if it has
    none), ``pointer`` the answer with a caret under that character (empty for long or multi-line
    answers).  ``str()`` gives ``"part B, character 7: unknown name ..."``.
    """

    part: str | None
    code: str
    message: str
    position: int | None
    pointer: str = ""

    def __str__(self) -> str:
        where = [f"part {self.part}"] if self.part is not None else []
        if self.position is not None:
            where.append(f"character {self.position + 1}")
        return (", ".join(where) + ": " if where else "") + self.message


def _problem(part: str | None, text: str, err: AnswerError) -> SyntaxProblem:
    err.text = err.text if err.text is not None else text
    return SyntaxProblem(part, err.code, err.message, err.position, err.pointer())


def _check_one(text: object, vocabulary: Vocabulary, part: str | None) -> list[SyntaxProblem]:
    if not isinstance(text, str):
        return [SyntaxProblem(part, "not_allowed", f"an answer is text, not {type(text).__name__}", None)]
    try:
        parse_answer(text, vocabulary)
    except AnswerError as err:
        return [_problem(part, text, err)]
    return []


def syntax_check(
    text: "str | Mapping[str, str]",
    exercise_or_part: "Union[Exercise, Vocabulary]",
    part: str | None = None,
) -> list[SyntaxProblem]:
    """The notation problems of an answer, each with its part and character position; ``[]``
    when every answer given can be read.

    ``exercise_or_part`` is an :class:`~mfm_sym.exercises.bank.Exercise` (its names, functions
    and limits are used; ``part`` names the part, needed only when it has several) or a
    :class:`~mfm_sym.exercises.safe_parse.Vocabulary`.  ``text`` is one answer, or a mapping
    part name → answer to check several parts at once (parts not in the mapping are not
    reported: this function judges notation, not completeness).  An empty answer is reported as
    ``code == "empty"``.  Correctness is never looked at; nothing in the text is executed.
    """
    if isinstance(exercise_or_part, Vocabulary):
        vocabulary, part_names = exercise_or_part, None
    else:
        vocabulary = getattr(exercise_or_part, "vocabulary", None)
        if not isinstance(vocabulary, Vocabulary):
            raise TypeError("syntax_check needs an Exercise or a Vocabulary")
        part_names = list(exercise_or_part.parts)
    if isinstance(text, Mapping):
        problems: list[SyntaxProblem] = []
        for name, answer in text.items():
            if part_names is not None and name not in part_names:
                raise ValueError(f"no part {name!r}; the parts are {part_names}")
            problems += _check_one(answer, vocabulary, name)
        return problems
    if part_names is not None:
        if part is None:
            if len(part_names) > 1:
                raise ValueError(f"the exercise has parts {part_names}: pass part=... or a mapping part -> answer")
            part = part_names[0]
        elif part not in part_names:
            raise ValueError(f"no part {part!r}; the parts are {part_names}")
    return _check_one(text, vocabulary, part)
