"""Import the numeric layer only when it is used, with a clear message where it is missing.

The symbolic core (model, Lie layer, kinematics, variations, kinetics, derivation, printing and
the code generators) needs sympy alone, so it also runs where numpy, scipy and matplotlib do not
exist (the book's in-page Python, Pyodide without those packages). Numbers in such a place come
from the generated JavaScript instead.
"""

from __future__ import annotations

import importlib
from types import ModuleType

#: the packages of the numeric layer, none of which the symbolic core imports
NUMERIC_PACKAGES = ("numpy", "scipy", "matplotlib")


class NumericLayerMissing(ImportError):
    """The numeric layer (numpy/scipy/matplotlib) is needed but not installed."""


def _missing_package(error: ImportError) -> str | None:
    names = [error.name or ""] + [str(a) for a in error.args]
    for package in NUMERIC_PACKAGES:
        if any(n == package or n.startswith(package + ".") or f"'{package}" in n or f" {package}" in n
               for n in names):
            return package
    return None


def numeric_layer(module: str, feature: str) -> ModuleType:
    """``mfm_sym.<module>``, imported now; :class:`NumericLayerMissing` names ``feature`` if numpy etc. are absent."""
    try:
        return importlib.import_module(f"{__package__}.{module}")
    except ImportError as error:
        package = _missing_package(error)
        if package is None:
            raise
        raise NumericLayerMissing(
            f"{feature} needs {package}, which is not installed here. The symbolic derivation, "
            "printing and code generation work without it; for numbers install the numeric layer "
            "(pip install numpy scipy matplotlib) or run the generated JavaScript "
            "(mfm_sym.codegen.generate_source(dm, 'js'))."
        ) from error
