"""Instructors' own exercises: a declarative file format (TOML), course banks and the checker.

* :mod:`.fileformat`: the exercise file (model, draws, statement, parts by quantity name,
  named wrong answers with feedback), read without executing anything;
* :mod:`.quantities`: the quantities of a derivation a part may ask for, and the mistakes;
* :mod:`.banks`: folders of exercise files registered next to the built-in bank;
* :mod:`.checker`: ``check_bank(folder)``, every variant checked before it reaches a student;
* :mod:`.starter`: the starting file ``mfm exercises new`` writes;
* :mod:`.pdf`: printable sheets and keys (pdflatex).
"""

from .banks import course_file, exercise_files, register_bank
from .fileformat import AuthoringError, ExerciseFile, parse_exercise_file, read_exercise_file

__all__ = ["AuthoringError", "ExerciseFile", "parse_exercise_file", "read_exercise_file", "register_bank",
           "exercise_files", "course_file"]
