"""Auto-graded exercises: safe parsing of typed answers and checking them against the expected ones.

* :mod:`mfm_sym.exercises.safe_parse` turns a student's text into sympy objects without ``eval``;
* :mod:`mfm_sym.exercises.equivalence` decides whether an answer equals the expected expression or
  matrix and says what is wrong, and exports expected values for the browser checker
  (``mfm_sym/exercises/js/answer_check.js``);
* :mod:`mfm_sym.exercises.syntax_check` reports unreadable notation, with positions, without
  judging correctness (for a self-check before submission).
"""

from importlib import import_module

# The bank (templates, variants, checking by part; it needs numpy) is imported on first use, so the
# safe parser, which model formulas use too, imports with sympy alone.
_EXPORTS = {"exercise": "bank", "list_exercises": "bank", "Exercise": "bank", "Grade": "bank",
            "answer_text": "bank", "syntax_check": "syntax_check", "SyntaxProblem": "syntax_check"}

__all__ = list(_EXPORTS)


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
