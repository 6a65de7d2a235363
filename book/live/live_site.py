"""The wheels of the live cells' Python (sympy, mpmath, mfm_sym) in Pyodide's site-packages.

The worker (worker.mjs) writes the wheel files and calls :func:`install` on a first visit: each wheel
is unpacked into site-packages (plain files import faster than from a zip archive) except its test
suites (sympy's ``tests`` folders are 45 % of its files), and a finder is added at the end of
``sys.meta_path`` that imports from the wheel a module whose file is not in site-packages. A later
visit restores the interpreter from a memory snapshot, whose imported modules are all in memory but
whose files are not (the snapshot holds Python's memory, not the file system): the worker writes the
wheel files back and calls :func:`restored`, and a module imported from then on comes out of its wheel
through that finder, so nothing needs unpacking before the first cell runs.
"""

from __future__ import annotations

import importlib
import sys
import sysconfig
import zipfile
import zipimport

#: site-packages as sys.path names it (sysconfig may spell it with a doubled leading slash)
SITE = next((p for p in sys.path if p.endswith("/site-packages")), "/" + sysconfig.get_paths()["purelib"].lstrip("/"))
#: folders not unpacked (imported from the wheel if ever needed)
_SKIPPED = {"tests", "benchmarks"}
#: top-level name in site-packages -> the wheel that holds it
_TOP: dict[str, str] = {}


class WheelFinder:
    """Last on ``sys.meta_path``: a module of a wheel whose file is not in site-packages, from the wheel."""

    @staticmethod
    def find_spec(fullname: str, path=None, target=None):
        wheel = _TOP.get(fullname.split(".")[0])
        if wheel is None:
            return None
        folder = "/".join(fullname.split(".")[:-1])
        try:
            return zipimport.zipimporter(f"{wheel}/{folder}" if folder else wheel).find_spec(fullname)
        except zipimport.ZipImportError:
            return None


def install(wheels: list[str], bytecode: str | None = None) -> None:
    """Unpack ``wheels`` (paths of .whl files) into site-packages, and the archive ``bytecode`` of their
    compiled modules (the book's bytecode.zip) beside them, and add the finder (first visit)."""
    for wheel in wheels:
        with zipfile.ZipFile(wheel) as archive:
            names = archive.namelist()
            archive.extractall(SITE, [n for n in names if not _SKIPPED.intersection(n.split("/")[1:-1])])
            for name in names:
                _TOP.setdefault(name.split("/")[0], wheel)
    if bytecode:
        with zipfile.ZipFile(bytecode) as archive:
            archive.extractall(SITE)
    sys.meta_path.append(WheelFinder)
    importlib.invalidate_caches()


def restored() -> None:
    """After a memory snapshot was restored and the wheels written back: forget the finders of the
    site-packages folders (they list files the new file system lacks), so WheelFinder answers for them."""
    for path in list(sys.path_importer_cache):
        if path == SITE or path.startswith(SITE + "/"):
            del sys.path_importer_cache[path]
    importlib.invalidate_caches()
