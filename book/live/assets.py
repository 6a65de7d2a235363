"""Stage the live cells' files inside the built book: ``<html>/_static/live/``.

Everything the live cells load is served by the book itself, so a plain local HTTP server is
enough and no request leaves it:

* ``live.js``, ``live.css``, ``worker.mjs``, ``runner.py``, ``live_site.py`` from this folder, and ``dist/viewer.js``
  (the 3D view bundled with three.js by ``build.mjs``, committed) with three.js's license;
* ``pyodide/``: the Pyodide core (interpreter, standard library, lock file) from the npm package
  pinned in the repository's ``package-lock.json``, installed with ``npm ci`` when missing;
* ``wheels/``: sympy and mpmath from PyPI, pinned with hashes in ``requirements.txt``
  (``pip download``), and a pure-Python wheel of mfm_sym built from the checkout
  (``pip wheel --no-deps``, offline);
* ``bytecode.zip``: the compiled bytecode (.pyc) of every module of the wheels the worker imports at its
  start, compiled at build time by the shipped Pyodide itself under Node (``precompile.mjs``), so that
  a first visit does not compile them (most of their import time); without Node it is left out and
  the page compiles them;
* ``display.json``: the display forms (:mod:`mfm_sym.readable`) of every expression the book's live
  cells show, computed here in CPython by running each chapter's ``live-model`` cell through
  ``runner.py``; keyed by a hash of the expression, so the page looks each one up instead of
  simplifying it again, and an edited model's new expressions are simplified in the page as usual;
* ``manifest.json``: the wheel file names and versions, the display table's name and a hash of the
  staged files (``version``, which also names the memory snapshot the worker stores), read by the worker;
* ``<html>/mfm-live-sw.js``: the service worker (``sw.js``) at the site's root, so that it serves
  every page; its ``VERSION`` is a hash of the staged files, so each build gets its own cache.

Static hosting: nothing special is needed; serve ``mfm-live-sw.js`` with ``Cache-Control: no-cache``
(most hosts revalidate it anyway) so that a new build's service worker is found on the next visit.
"""

from __future__ import annotations

import hashlib
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from mfm_sym import external_tools

LIVE = Path(__file__).resolve().parent
REPO = LIVE.parents[1]
SOURCES = ("live.js", "live.css", "worker.mjs", "runner.py", "live_site.py", "dist/viewer.js", "dist/LICENSE.three.txt")
#: the service worker's file name at the site's root (its scope is the whole book)
SERVICE_WORKER = "mfm-live-sw.js"
#: the files of the npm package the worker needs (the rest are for Node or the REPL page)
PYODIDE_FILES = ("pyodide.mjs", "pyodide.asm.mjs", "pyodide.asm.wasm", "python_stdlib.zip", "pyodide-lock.json",
                 "package.json", "LICENSE")


def _run(command: list[str], cwd: Path = REPO) -> None:
    proc = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=external_tools.environment())
    if proc.returncode:
        raise SystemExit(f"live assets: {' '.join(command)} failed:\n{proc.stdout[-3000:]}")


def locked_pyodide_version(repo: Path = REPO) -> str:
    """The Pyodide version pinned in package-lock.json."""
    lock = json.loads((repo / "package-lock.json").read_text(encoding="utf8"))
    return lock["packages"]["node_modules/pyodide"]["version"]


def pyodide_folder(repo: Path = REPO) -> Path:
    """node_modules/pyodide at the locked version (``npm ci`` first when it is missing or another version)."""
    folder = repo / "node_modules" / "pyodide"
    wanted = locked_pyodide_version(repo)

    def installed() -> str | None:
        meta = folder / "package.json"
        return json.loads(meta.read_text(encoding="utf8"))["version"] if meta.is_file() else None

    if installed() != wanted:
        if external_tools.find("npm") is None:
            raise SystemExit("live assets: npm is needed to install the pinned Pyodide (Debian: apt-get install npm)")
        _run(external_tools.command("npm", "ci", "--ignore-scripts"), repo)
    if installed() != wanted:
        raise SystemExit(f"live assets: node_modules/pyodide is {installed()}, package-lock.json pins {wanted}")
    return folder


def pinned_wheels(cache: Path) -> list[Path]:
    """sympy and mpmath wheels from requirements.txt, downloaded (hash-checked) into ``cache`` once."""
    cache.mkdir(parents=True, exist_ok=True)
    pins = [line.split()[0] for line in (LIVE / "requirements.txt").read_text(encoding="utf8").splitlines()
            if line.strip() and not line.startswith("#")]
    wanted = [p.replace("==", "-") + "-py3-none-any.whl" for p in pins]
    if not all((cache / w).is_file() for w in wanted):
        _run([sys.executable, "-m", "pip", "download", "-q", "--no-deps", "--only-binary=:all:", "--require-hashes",
              "-r", str(LIVE / "requirements.txt"), "-d", str(cache)])
    missing = [w for w in wanted if not (cache / w).is_file()]
    if missing:
        raise SystemExit(f"live assets: pip download did not produce {missing}")
    return [cache / w for w in wanted]


def mfm_sym_wheel(into: Path, repo: Path = REPO) -> Path:
    """A pure-Python wheel of mfm_sym built from the checkout, without dependencies or network."""
    with tempfile.TemporaryDirectory() as tmp:
        _run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps", "--no-build-isolation", "--no-index",
              "-w", tmp, str(repo)])
        built = sorted(Path(tmp).glob("mfm_sym-*-py3-none-any.whl"))
        if not built:
            raise SystemExit("live assets: pip wheel built no pure-Python mfm_sym wheel")
        target = into / built[-1].name
        shutil.copy2(built[-1], target)
    return target


_DISPLAY_TABLE = r"""
import importlib.util, json, sys
spec = importlib.util.spec_from_file_location("mfm_live_runner", sys.argv[1])
runner = importlib.util.module_from_spec(spec); spec.loader.exec_module(runner)
from mfm_sym import readable
for source in json.loads(open(sys.argv[2], encoding="utf8").read()):
    result = runner.run_cell(source)
    if not result["ok"]:
        raise SystemExit(f"live cell failed in CPython: {result['error']}\n{source}")
json.dump(readable.shipped_table(), open(sys.argv[3], "w", encoding="utf8"), separators=(",", ":"))
"""


def live_cell_sources(book: Path = LIVE.parent) -> list[str]:
    """The code of every ``live-model`` cell of the book's chapters, in file order."""
    sources = []
    for page in sorted(book.glob("ch*.md")):
        lines = page.read_text(encoding="utf8").splitlines()
        for k, line in enumerate(lines):
            if line.startswith("```{code-cell}") and k + 1 < len(lines) and "live-model" in lines[k + 1]:
                body = []
                for text in lines[k + 2:]:
                    if text.startswith("```"):
                        break
                    body.append(text)
                sources.append("\n".join(body).strip() + "\n")
    return sources


def display_table(target: Path, repo: Path = REPO) -> Path:
    """``display.json``: the readable forms of everything the live cells show, computed in a fresh CPython."""
    with tempfile.TemporaryDirectory() as tmp:
        cells = Path(tmp) / "cells.json"
        cells.write_text(json.dumps(live_cell_sources(repo / "book")), encoding="utf8")
        env = {**external_tools.environment(), "PYTHONPATH": str(repo)}
        proc = subprocess.run([sys.executable, "-c", _DISPLAY_TABLE, str(LIVE / "runner.py"), str(cells), str(Path(target).resolve())],
                              cwd=tmp, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    if proc.returncode:
        raise SystemExit(f"live assets: the display table failed:\n{proc.stdout[-3000:]}")
    return target


def bytecode_zip(target: Path, wheels: list[Path], repo: Path = REPO) -> Path | None:
    """``bytecode.zip`` for the wheels (see the module docstring), or None when Node is not installed."""
    if external_tools.find("node") is None:
        print("live assets: no Node, so no precompiled bytecode (the page compiles the modules itself)")
        return None
    _run(external_tools.command("node", str(LIVE / "precompile.mjs"), str(pyodide_folder(repo)), str(LIVE),
                                str(Path(target).resolve()), *(str(Path(w).resolve()) for w in wheels)), repo)
    return target


def stage(html: Path, cache: Path, repo: Path = REPO) -> Path:
    """Copy every live-cell file into ``html/_static/live`` (see the module docstring); returns that folder."""
    dest = Path(html) / "_static" / "live"
    shutil.rmtree(dest, ignore_errors=True)
    (dest / "pyodide").mkdir(parents=True)
    (dest / "wheels").mkdir()
    for name in SOURCES:
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(LIVE / name, dest / name)
    pyodide = pyodide_folder(repo)
    for name in PYODIDE_FILES:
        if (pyodide / name).is_file():
            shutil.copy2(pyodide / name, dest / "pyodide" / name)
    wheels = [shutil.copy2(w, dest / "wheels" / w.name) for w in pinned_wheels(cache)]
    wheels.append(mfm_sym_wheel(dest / "wheels", repo))
    display_table(dest / "display.json", repo)
    bytecode = bytecode_zip(dest / "bytecode.zip", [Path(w) for w in wheels], repo)
    digest = hashlib.sha256()
    for path in sorted(p for p in dest.rglob("*") if p.is_file()):
        digest.update(path.relative_to(dest).as_posix().encode() + b"\0" + path.read_bytes())
    version = digest.hexdigest()[:16]
    manifest = {"pyodide": locked_pyodide_version(repo), "wheels": [Path(w).name for w in wheels],
                "display": "display.json", "bytecode": bytecode.name if bytecode else None, "version": version}
    (dest / "manifest.json").write_text(json.dumps(manifest, indent=1), encoding="utf8")
    service_worker = (LIVE / "sw.js").read_text(encoding="utf8").replace("__VERSION__", version)
    (Path(html) / SERVICE_WORKER).write_text(service_worker, encoding="utf8")
    return dest


if __name__ == "__main__":  # python book/live/assets.py HTML_FOLDER: stage into an existing build
    html_folder = Path(sys.argv[1]) if len(sys.argv) > 1 else LIVE.parent / "_build" / "html"
    print(stage(html_folder, LIVE.parent / "_build" / ".live_cache"))
