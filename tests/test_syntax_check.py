"""syntax_check: notation problems with positions, and nothing about correctness."""

from __future__ import annotations

import pytest

from mfm_sym.exercises import exercise
from mfm_sym.exercises.safe_parse import Vocabulary
from mfm_sym.exercises.syntax_check import SyntaxProblem, syntax_check


def test_readable_answers_have_no_problems_whether_right_or_wrong():
    ex = exercise("ch04.pendulum.B", 1)
    assert syntax_check(ex.answer_text(), ex) == []
    assert syntax_check("[0, 0, 1]", ex) == []  # wrong, but readable: nothing is said about that


def test_problem_names_part_code_and_position():
    ex = exercise("ch04.pendulum.steps", 0)
    problems = syntax_check({"E": "[l*cos(theta), 1", "B": "2 3"}, ex)
    assert [(p.part, p.code) for p in problems] == [("E", "syntax"), ("B", "missing_operator")]
    assert problems[1].position == 2
    assert str(problems[1]).startswith("part B, character 3: missing operator")
    assert problems[1].pointer == "2 3\n  ^"


def test_empty_and_non_text_answers():
    ex = exercise("ch04.pendulum.B", 1)
    assert [p.code for p in syntax_check("  ", ex)] == ["empty"]
    assert [p.code for p in syntax_check({"B": 3}, ex)] == ["not_allowed"]


def test_hostile_text_is_refused_not_run():
    ex = exercise("ch04.pendulum.B", 1)
    problems = syntax_check("__import__('os').system('true')", ex)
    assert len(problems) == 1 and isinstance(problems[0], SyntaxProblem)


def test_bad_part_names_and_vocabulary():
    ex = exercise("ch04.pendulum.steps", 0)
    with pytest.raises(ValueError, match="parts"):
        syntax_check("1", ex)
    with pytest.raises(ValueError, match="no part"):
        syntax_check({"nope": "1"}, ex)
    with pytest.raises(TypeError):
        syntax_check("1", object())
    assert syntax_check("x +", Vocabulary.build({})) != []
