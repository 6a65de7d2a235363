"""The wheels of the live cells' Python (sympy, mpmath, mfm_sym) in Pyodide's site-packages.

The worker (worker.mjs) writes the wheel files and calls :func:`install` on a first visit: each wheel
is unpacked into site-packages (plain files import faster than from a zip archive), and a path hook
is added that finds a package folder's modules in its wheel when the folder is missing. A later
visit restores the interpreter from a memory snapshot, whose imported modules are all in memory but
whose files are not (the snapshot holds Python's memory, not the file system): the worker writes the
wheel files back and calls :func:`restored`, and a module imported from then on comes out of its wheel
through that hook, so nothing needs unpacking before the first cell runs.
"""

from __future__ import annotations

import importlib
import os
import sys
import sysconfig
import zipfile
import zipimport

#: site-packages as sys.path names it (sysconfig may spell it with a doubled leading slash)
SITE = next((p for p in sys.path if p.endswith("/site-packages")), "/" + sysconfig.get_paths()["purelib"].lstrip("/"))
#: top-level name in site-packages -> the wheel that holds it
_TOP: dict[str, str] = {}


def _from_wheel(path: str):
    """The path hook: a zipimporter into the wheel for a package folder under site-packages that is missing."""
    if not path.startswith(SITE + "/") or os.path.isdir(path):
        raise ImportError(path)
    inner = path[len(SITE) + 1:]
    wheel = _TOP.get(inner.split("/")[0])
    if wheel is None:
        raise ImportError(path)
    return zipimport.zipimporter(f"{wheel}/{inner}")


def install(wheels: list[str]) -> None:
    """Unpack ``wheels`` (paths of .whl files) into site-packages and add the path hook (first visit)."""
    for wheel in wheels:
        with zipfile.ZipFile(wheel) as archive:
            archive.extractall(SITE)
            for name in archive.namelist():
                _TOP.setdefault(name.split("/")[0], wheel)
    sys.path_hooks.insert(0, _from_wheel)
    importlib.invalidate_caches()


def restored() -> None:
    """After a memory snapshot was restored and the wheels written back: forget the finders of the
    site-packages folders (they list files the new file system lacks), so the hook answers for them."""
    for path in list(sys.path_importer_cache):
        if path == SITE or path.startswith(SITE + "/"):
            del sys.path_importer_cache[path]
    importlib.invalidate_caches()
