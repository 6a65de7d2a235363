"""Make ``tests/reference`` importable as ``reference`` from every test module; shared fixtures."""

import sys
from pathlib import Path

import pytest

_here = str(Path(__file__).resolve().parent)
if _here not in sys.path:
    sys.path.insert(0, _here)


@pytest.fixture
def own_exercise_registry():
    """Exercises a test registers (a course's files) do not stay in the bank for other tests."""
    from mfm_sym.exercises import bank
    from mfm_sym.exercises.authoring import banks

    bank.list_exercises()
    saved = [(table, table.copy()) for table in (bank._REGISTRY, bank._EXTERNAL, banks._FILES, banks._ROOTS)]
    yield
    for table, copy in saved:
        table.clear()
        table.update(copy)
    bank._exercise.cache_clear()
