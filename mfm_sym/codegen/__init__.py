"""Standalone code from a derived model: Python (numpy only), C99, JavaScript, Octave/MATLAB.

>>> from mfm_sym import derive, models
>>> from mfm_sym.codegen import generate_source
>>> files = generate_source(derive(models.planar_pendulum()), "c")
>>> sorted(files)
['mfm_planar_pendulum.c', 'mfm_planar_pendulum.h']

Every file starts with a header that documents the argument order (q, u and p entries by
name), units (as the parameters you pass), the model name and the mfm_sym version; nothing in
it depends on the time or the machine, so the same model always gives the same bytes.
"""

from __future__ import annotations

import weakref
from pathlib import Path
from typing import Callable

from .system import CodegenError, System

__all__ = ["generate", "generate_source", "generate_jacobians", "system_of", "LANGUAGES", "CodegenError", "System"]


def _python(system: System) -> dict[str, str]:
    from .python import generate_python

    return generate_python(system)


def _c(system: System) -> dict[str, str]:
    from .c import generate_c

    return generate_c(system)


def _javascript(system: System) -> dict[str, str]:
    from .javascript import generate_javascript

    return generate_javascript(system)


def _octave(system: System) -> dict[str, str]:
    from .octave import generate_octave

    return generate_octave(system)


#: language name → generator; "js" and "matlab" are accepted as aliases.
LANGUAGES: dict[str, Callable[[System], dict[str, str]]] = {
    "python": _python,
    "c": _c,
    "javascript": _javascript,
    "octave": _octave,
}
_ALIASES = {"py": "python", "js": "javascript", "matlab": "octave", "m": "octave"}


def _language(lang: str) -> str:
    if not isinstance(lang, str):
        raise TypeError(f"code generation: the language must be a string, got {type(lang).__name__}")
    key = _ALIASES.get(lang.strip().lower(), lang.strip().lower())
    if key not in LANGUAGES:
        raise ValueError(f"code generation: unknown language {lang!r}; choose one of "
                         f"{', '.join(LANGUAGES)} (aliases: {', '.join(f'{a}={b}' for a, b in sorted(_ALIASES.items()))})")
    return key


_SYSTEMS: "weakref.WeakKeyDictionary" = weakref.WeakKeyDictionary()


def system_of(derived_model) -> System:
    """The cse'd :class:`System` of a derived model, built once per DerivedModel object."""
    if isinstance(derived_model, System):
        return derived_model
    try:
        return _SYSTEMS[derived_model]
    except (KeyError, TypeError):
        pass
    system = System(derived_model)
    _SYSTEMS[derived_model] = system
    return system


def generate_source(derived_model, lang: str) -> dict[str, str]:
    """The generated files of ``derived_model`` in ``lang``: {file name: text}, sorted by name."""
    key = _language(lang)
    system = system_of(derived_model)
    files = LANGUAGES[key](system)
    return {name: files[name] for name in sorted(files)}


def generate(derived_model, lang: str, out_dir) -> list[Path]:
    """Write the generated files of ``derived_model`` in ``lang`` into ``out_dir`` (created if
    missing) and return their paths, sorted. Existing files of the same names are replaced."""
    files = generate_source(derived_model, lang)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise NotADirectoryError(f"code generation: {str(out)!r} exists and is not a directory")
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, text in files.items():
        path = out / name
        path.write_bytes(text.encode("utf-8"))
        paths.append(path)
    return paths


def generate_jacobians(derived_model, lang: str) -> dict[str, str]:
    """The exact Jacobians' files in ``lang`` (:mod:`mfm_sym.codegen.jacobians`), used next to
    :func:`generate_source`'s: ``linearize(t, q, u, p) → (A, B)`` and ``with_inputs(p, w)``."""
    from .jacobians import generate_jacobians as _generate

    return _generate(derived_model, lang)
