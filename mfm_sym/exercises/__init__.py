"""Auto-graded exercises: safe parsing of typed answers and checking them against the expected ones.

* :mod:`mfm_sym.exercises.safe_parse` turns a student's text into sympy objects without ``eval``;
* :mod:`mfm_sym.exercises.equivalence` decides whether an answer equals the expected expression or
  matrix and says what is wrong, and exports expected values for the browser checker
  (``mfm_sym/exercises/js/answer_check.js``);
* :mod:`mfm_sym.exercises.syntax_check` reports unreadable notation, with positions, without
  judging correctness (for a self-check before submission).
"""

# The exercise bank (templates, variants, checking by part) and its browser widgets.
from .bank import Exercise, Grade, answer_text, exercise, list_exercises  # noqa: E402
from .syntax_check import SyntaxProblem, syntax_check  # noqa: E402

__all__ = ["exercise", "list_exercises", "Exercise", "Grade", "answer_text", "syntax_check", "SyntaxProblem"]
