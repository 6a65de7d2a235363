"""Course banks: folders of exercise files, registered next to the built-in bank.

After :func:`register_bank`, the exercises of a folder work everywhere the built-in ones do:
``exercise(id, seed)``, ``list_exercises``, the set files, the sheets, grading and regrading,
the widgets.  A folder's ``*.toml`` files that are not exercise files (model files, set files)
are skipped.
"""

from __future__ import annotations

import sys
from pathlib import Path

from .. import bank
from .fileformat import AuthoringError, ExerciseFile, is_exercise_data, read_exercise_file

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover
    import tomli as tomllib

__all__ = ["register_bank", "exercise_files", "course_file", "registered_files", "bank_root"]

#: exercise id → the file it was read from (the latest registration wins)
_FILES: dict[str, ExerciseFile] = {}
#: exercise id → the folder it was registered with
_ROOTS: dict[str, Path] = {}
#: the ids of the package's own exercise files (the built-in bank)
_BUILTIN: set[str] = set()


def exercise_files(folder: "str | Path") -> list[ExerciseFile]:
    """The exercise files of ``folder`` (and its subfolders), read and structure-checked, by path."""
    root = Path(folder)
    if not root.is_dir():
        raise AuthoringError(f"{root}: no such folder of exercises")
    out: list[ExerciseFile] = []
    ids: dict[str, Path] = {}
    for path in sorted(root.rglob("*.toml")):
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError):
            data = {"exercise": {}}  # reported with its line by read_exercise_file
        if not is_exercise_data(data):
            continue
        ef = read_exercise_file(path)
        if ef.id in ids:
            raise AuthoringError(f"{path}: exercise id {ef.id!r} is also used by {ids[ef.id]}")
        ids[ef.id] = path
        out.append(ef)
    return out


def register_bank(folder: "str | Path", *, builtin: bool = False) -> list[str]:
    """Read every exercise file of ``folder`` and register it in the bank; returns their ids.

    A course exercise may not take the id of a built-in template (``builtin=True`` is for the
    package's own exercise files, which are the built-in bank)."""
    files = exercise_files(folder)
    known = set(bank.list_exercises())
    for ef in files:
        if ef.id in known and (ef.id not in _FILES or ef.id in _BUILTIN) and not builtin:
            raise AuthoringError(f"{ef.where(('exercise', 'id'))}: {ef.id!r} is a built-in exercise; choose "
                                 "another id")
    for ef in files:
        _FILES[ef.id] = ef
        _ROOTS[ef.id] = Path(folder).resolve()
        if builtin:
            _BUILTIN.add(ef.id)
        bank.register_external(ef.template(), shipped=builtin)
    return [ef.id for ef in files]


def course_file(exercise_id: str) -> "ExerciseFile | None":
    """The course's exercise file ``exercise_id`` was registered from (None for the built-in bank,
    Python templates and the package's own exercise files alike)."""
    return None if exercise_id in _BUILTIN else _FILES.get(exercise_id)


def bank_root(exercise_id: str) -> "Path | None":
    """The folder ``exercise_id`` was registered with (None for a Python template)."""
    return _ROOTS.get(exercise_id)


def registered_files() -> dict[str, ExerciseFile]:
    """Every registered exercise file by id."""
    return dict(_FILES)
