"""Build the online book offline with Jupyter Book 1.x, warnings as errors.

Usage (from the repository root)::

    python book/build.py                            # whole book -> book/_build/html
    python book/build.py --only ch03_rotations_2d   # execute one chapter, render the rest unexecuted
    python book/build.py --output /some/dir         # build elsewhere (cache: /some/dir/_build/.jupyter_cache)
    python book/build.py --fresh                    # drop the execution cache first
    python book/build.py --fresh --jobs 1           # ... and execute one notebook at a time
    python book/build.py --fresh --no-fork          # ... every kernel a program of its own (not forked)

Every page is built; ``--only`` names the chapters (toc file names, several allowed) whose
notebooks are executed. The other notebooks are rendered without outputs, so the build stays
fast and cross-references between chapters still resolve. Notebook outputs are cached
(``execute_notebooks: cache``): an unchanged notebook is not executed again. The cache keys on
a notebook's code, not on mfm_sym, so after changing the package use ``--fresh``. Jupyter Book
executes the notebooks one after another; so that a fresh build uses every core, the notebooks
missing from the cache are first executed side by side into it (``book/execute_parallel.py``, with
kernels forked from one process that has imported sympy, numpy, matplotlib and mfm_sym:
``book/forked_kernels.py``), and Sphinx then reads them from the cache. The Sphinx process is started
first and imports its modules meanwhile (while the notebooks start, a core is often idle).

While Sphinx runs (on one core), ``book/live/assets.py`` stages the live cells' files (book/live:
the loader, the worker, Pyodide from npm, the sympy/mpmath wheels from PyPI and a wheel of mfm_sym
built from the checkout) in a side folder; they are moved into ``_build/html/_static/live`` after
Sphinx; see "Live cells" in book/README.md.

Jupyter Book and every program it starts run in :func:`mfm_sym.external_tools.environment`:
a home folder of their own, so nothing a user's home folder holds (or lacks) changes the build.

The exit status is 0 only if Sphinx reported no warning and no cell failed.
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

import yaml

from mfm_sym import assets, external_tools

BOOK = Path(__file__).resolve().parent


#: imported by the Sphinx process that :func:`build` starts ahead, while the notebooks are executed:
#: Jupyter Book, Sphinx, the book's extensions and the package its API reference documents
SPHINX_PRELOAD = ("jupyter_book.sphinx", "sphinx.application", "myst_nb", "sphinx_book_theme", "sphinx_design",
                  "sphinx_exercise", "sphinxcontrib.bibtex", "sphinx_togglebutton", "sphinx_copybutton",
                  "sphinx_external_toc", "sphinx_comments", "sphinx.ext.autodoc", "mfm_sym")


def jupyter_book_command(wait: bool = False) -> list[str]:
    """``jupyter-book`` in this Python, leaving out the optional import that book/import_costs.py names.

    With ``wait`` it imports :data:`SPHINX_PRELOAD` and then waits for a line on its stdin before it
    starts (stdin closed without one: it exits with status 1)."""
    code = (f"import sys; sys.path.append({str(BOOK)!r}); from import_costs import skip_unused_optional_imports; "
            "skip_unused_optional_imports(); from jupyter_book.cli.main import main; ")
    if wait:
        code += (f"import importlib; [importlib.import_module(m) for m in {SPHINX_PRELOAD!r}]; "
                 "sys.stdin.readline() or sys.exit(1); ")
    return [sys.executable, "-c", code + "sys.exit(main())"]


@dataclass
class BuildResult:
    """Outcome of one build: exit status, combined log, and the HTML folder."""

    returncode: int
    log: str
    html: Path

    @property
    def ok(self) -> bool:
        return self.returncode == 0


def toc_files(book: Path = BOOK) -> list[str]:
    """Every document named in ``_toc.yml`` (root first), without suffix."""
    toc = yaml.safe_load((book / "_toc.yml").read_text(encoding="utf8"))
    found = [toc["root"]]

    def walk(entries):
        for entry in entries or []:
            if "file" in entry:
                found.append(entry["file"])
            walk(entry.get("sections"))
            walk(entry.get("chapters"))

    walk(toc.get("parts"))
    walk(toc.get("chapters"))
    walk(toc.get("sections"))
    return [str(Path(f).with_suffix("")) if Path(f).suffix in (".md", ".ipynb") else f for f in found]


def _source_of(name: str, book: Path) -> Path:
    for suffix in (".md", ".ipynb"):
        if (book / f"{name}{suffix}").is_file():
            return book / f"{name}{suffix}"
    raise FileNotFoundError(f"_toc.yml names {name!r} but neither {name}.md nor {name}.ipynb exists in {book}")


def config_for(only: list[str] | None, book: Path = BOOK) -> dict:
    """The book's ``_config.yml``, with execution restricted to ``only`` when given."""
    config = yaml.safe_load((book / "_config.yml").read_text(encoding="utf8"))
    # MathJax ships with the package (mfm_sym/vendor/mathjax), so sheets and feedback pages have it too
    sphinx_config = config.setdefault("sphinx", {}).setdefault("config", {})
    sphinx_config["html_static_path"] = [*sphinx_config.get("html_static_path", []), str(assets.VENDOR)]
    if only:
        names = toc_files(book)
        unknown = [o for o in only if o not in names]
        if unknown:
            raise SystemExit(f"--only: {unknown} not in _toc.yml; choose from {names}")
        skipped = [_source_of(n, book).name for n in names if n not in only]
        config.setdefault("execute", {})["exclude_patterns"] = skipped
        # the chapters not executed have no glued values: their {glue} roles are left empty, unreported
        sphinx_config = config.setdefault("sphinx", {}).setdefault("config", {})
        sphinx_config["suppress_warnings"] = [*sphinx_config.get("suppress_warnings", []), "mystnb.glue"]
    return config


def build(output: Path | None = None, only: list[str] | None = None, fresh: bool = False,
          book: Path = BOOK, echo: bool = True, jobs: int | None = None, fork: bool = True) -> BuildResult:
    """Run ``jupyter-book build`` with ``-W -n --keep-going``; see the module docstring."""
    output = Path(output) if output else book
    for name in toc_files(book):
        _source_of(name, book)  # a clear error for a toc entry without a file
    if (book / "_static").exists():
        raise SystemExit(f"{book / '_static'} exists: Jupyter Book would inject every script in it "
                         "into every page; put assets in book/vendor instead")
    if fresh:
        shutil.rmtree(output / "_build" / ".jupyter_cache", ignore_errors=True)
    config = config_for(only, book)
    html = output / "_build" / "html"
    with tempfile.TemporaryDirectory() as tmp, ThreadPoolExecutor(max_workers=1) as side:
        config_path = Path(tmp) / "_config.yml"
        config_path.write_text(yaml.safe_dump(config), encoding="utf8")
        command = [*jupyter_book_command(wait=True), "build", str(book), "--path-output", str(output),
                   "--config", str(config_path), "--toc", str(book / "_toc.yml"), "-W", "-n", "--keep-going",
                   "--builder", "html"]
        # Sphinx is started now and imports its modules while the notebooks are executed; it reads them
        # once they are in the cache. The kernels, matplotlib and IPython get a home folder of their own:
        # no user's start-up files, kernel specs or caches change what the book shows
        sphinx = subprocess.Popen(command, cwd=book, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True, env=external_tools.environment())
        try:
            log = _execute_side_by_side(config, output, book, jobs, fork)
        except BaseException:
            sphinx.kill()
            sphinx.communicate()
            raise
        # the live cells' files are staged while Sphinx, on one core, reads and writes the pages
        site = Path(tmp) / "live_site"
        staging = side.submit(_timed, _live_assets().stage, site, output / "_build" / ".live_cache") \
            if (book / "live").is_dir() else None
        start = time.perf_counter()
        out, _ = sphinx.communicate("go\n")
        log += out + f"Sphinx: {time.perf_counter() - start:.0f} s wall\n"
        if staging is not None:
            staged = staging.result()
            if html.is_dir():
                log += f"live cells: staged in {_move_live_site(site, html)} ({staged:.0f} s wall, beside Sphinx)\n"
    if echo:
        print(log)
    return BuildResult(sphinx.returncode, log, html)


def notebooks_to_execute(config: dict, book: Path = BOOK) -> list[Path]:
    """The toc's MyST notebooks that ``config`` (:func:`config_for`) has executed: not excluded from execution."""
    from myst_nb.core.read import is_myst_markdown_notebook

    excluded = config.get("execute", {}).get("exclude_patterns", [])
    found = []
    for name in toc_files(book):
        path = _source_of(name, book)
        if path.suffix == ".md" and is_myst_markdown_notebook(path.read_text(encoding="utf8")) \
                and not any(PurePosixPath(path.as_posix()).match(pattern) for pattern in excluded):
            found.append(path)
    return found


def _execute_side_by_side(config: dict, output: Path, book: Path, jobs: int | None = None, fork: bool = True) -> str:
    """Fill the execution cache by ``book/execute_parallel.py`` (the notebooks side by side, ``jobs`` at
    a time, default one per core; forked kernels unless not ``fork``) before Sphinx reads them one by
    one; its report, for the log."""
    if config.get("execute", {}).get("execute_notebooks") != "cache":
        return ""
    notebooks = notebooks_to_execute(config, book)
    if not notebooks:
        return ""
    proc = subprocess.run([sys.executable, str(book / "execute_parallel.py"),
                           str(output / "_build" / ".jupyter_cache"), *map(str, notebooks),
                           *(["--jobs", str(jobs)] if jobs else []), *([] if fork else ["--no-fork"])],
                          cwd=book, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          env=external_tools.environment())
    if proc.returncode:  # the notebooks it did not store are executed by Sphinx, one after another
        return proc.stdout + f"book/execute_parallel.py failed (exit status {proc.returncode})\n"
    return proc.stdout


def _timed(function, *args) -> float:
    """The seconds ``function(*args)`` took."""
    start = time.perf_counter()
    function(*args)
    return time.perf_counter() - start


def _move_live_site(site: Path, html: Path) -> Path:
    """Move what ``book/live/assets.py`` staged into ``site`` (``_static/live``, the service worker) into ``html``."""
    for relative in (Path("_static") / "live", Path(_live_assets().SERVICE_WORKER)):
        target = html / relative
        if target.is_dir():
            shutil.rmtree(target)
        elif target.exists():
            target.unlink()
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(str(site / relative), str(target))
    return html / "_static" / "live"


def _live_assets():
    """book/live/assets.py (copies the live cells' files, Pyodide and the wheels into the site)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("mfm_book_live_assets", Path(__file__).resolve().parent / "live" / "assets.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def build_once(output: Path, book: Path = BOOK) -> BuildResult:
    """A fresh full build into ``output``, or the recorded result of an earlier one there.

    Lets several test modules share one build folder (``output/build-result.json``).
    """
    record = Path(output) / "build-result.json"
    if record.is_file():
        saved = json.loads(record.read_text(encoding="utf8"))
        return BuildResult(saved["returncode"], saved["log"], Path(saved["html"]))
    result = build(output, fresh=True, book=book, echo=False)
    record.write_text(json.dumps({"returncode": result.returncode, "log": result.log, "html": str(result.html)}),
                      encoding="utf8")
    return result


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--only", nargs="+", metavar="CHAPTER", help="execute only these toc entries")
    parser.add_argument("--output", type=Path, help="output folder (default: book/)")
    parser.add_argument("--fresh", action="store_true", help="drop the execution cache first")
    parser.add_argument("--jobs", type=int, help="notebooks executed at a time (default: one per core)")
    parser.add_argument("--no-fork", action="store_true", help="start every kernel as a program of its own")
    args = parser.parse_args(argv)
    from import_costs import skip_unused_optional_imports  # beside this script, on sys.path

    skip_unused_optional_imports()  # this process reads the notebooks with myst-nb, which imports nbformat
    result = build(args.output, args.only, args.fresh, jobs=args.jobs, fork=not args.no_fork)
    status = "OK" if result.ok else f"FAILED (exit status {result.returncode})"
    print(f"book build {status}: open {result.html / 'index.html'}")
    return result.returncode


if __name__ == "__main__":
    sys.exit(main())
