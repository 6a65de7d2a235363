"""Execute the book's notebooks side by side into Jupyter Book's execution cache.

Jupyter Book 1.x executes the notebooks one after another while Sphinx reads them, so on a
machine with two cores one of them idles through most of a fresh build. Before Sphinx starts,
``book/build.py`` runs this script: every notebook that is to be executed and is not in the cache
yet is read by myst-nb's own reader, executed by jupyter-cache's ``single_nb_execution`` in the
book's folder with the book's timeout (what myst-nb does), a few notebooks at a time, longest
first, and stored in the cache under the hash myst-nb looks up. Sphinx then finds every notebook
cached, and the outputs are those a serial build gives. A notebook that fails is not stored:
Sphinx executes it again and reports the error as usual.

The kernels are forked from one process that has imported the modules every chapter imports
(book/forked_kernels.py): each notebook still gets a new process of its own, without paying for
those imports again (``--no-fork``: every kernel started as a program of its own). The kernels
keep the exercise variants they compute in one folder (``$MFM_EXERCISE_CACHE``, see
:mod:`mfm_sym.exercises.web`), so that the variants a chapter and the bank's chapter both show are
computed once.

Usage: ``python book/execute_parallel.py CACHE_FOLDER NOTEBOOK.md ...`` (``--jobs N``, default:
the number of cores; ``--no-fork``). Run it with the environment the build gives the kernels
(:func:`mfm_sym.external_tools.environment`).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor, as_completed
from pathlib import Path

BOOK = Path(__file__).resolve().parent
if __name__ == "__main__":  # before nbformat is imported; the worker processes inherit it
    from import_costs import skip_unused_optional_imports  # beside this script, on sys.path

    skip_unused_optional_imports()

import forked_kernels  # noqa: E402  (beside this script)
import nbformat  # noqa: E402
import yaml  # noqa: E402
#: mfm_sym.exercises.web.CACHE_VARIABLE: the folder where the kernels keep the exercise variants they
#: compute (the chapters and the bank's chapter show the same ones), one folder per run
EXERCISE_CACHE_VARIABLE = "MFM_EXERCISE_CACHE"
#: myst-nb's reader type of a MyST Markdown notebook, as myst-nb records it in the cache's project
MYST_READ_DATA = {"type": "plugin", "name": "myst_nb_md"}


def read_notebook(path: Path, book: Path = BOOK) -> nbformat.NotebookNode:
    """``path`` as myst-nb reads it, with the Markdown extensions of the book's ``_config.yml``."""
    from myst_nb.core.read import read_myst_markdown_notebook
    from myst_parser.config.main import MdParserConfig

    config = yaml.safe_load((book / "_config.yml").read_text(encoding="utf8"))
    extensions = set(config.get("parse", {}).get("myst_enable_extensions", []))
    return read_myst_markdown_notebook(path.read_text(encoding="utf8"), config=MdParserConfig(enable_extensions=extensions),
                                       add_source_map=True, path=str(path))


#: characters of code a notebook of the book runs per second, about (two notebooks side by side)
CODE_PER_SECOND = 2000


def expected_seconds(nb: nbformat.NotebookNode) -> float:
    """About how long ``nb`` runs: ``mfm_book: execution_seconds`` of its front matter, for the few
    notebooks whose running time their code does not tell (an optimisation, a long simulation), else
    the size of its code over :data:`CODE_PER_SECOND`."""
    given = (nb.metadata.get("mfm_book") or {}).get("execution_seconds")
    if isinstance(given, (int, float)) and not isinstance(given, bool) and given >= 0:
        return float(given)
    return sum(len(c.source) for c in nb.cells if c.cell_type == "code") / CODE_PER_SECOND


def _timeout(book: Path) -> int:
    config = yaml.safe_load((book / "_config.yml").read_text(encoding="utf8"))
    return int(config.get("execute", {}).get("timeout", 30))


def _execute(path: str, book: str, forks: str | None = None) -> tuple[str, str | None, float, str | None]:
    """(path, executed notebook as JSON or None on failure, seconds, error) — in a worker process;
    the kernel is forked by the server at ``forks`` when given (book/forked_kernels.py)."""
    from jupyter_cache.executors.utils import single_nb_execution

    nb = read_notebook(Path(path), Path(book))
    options = {"kernel_manager_class": forked_kernels.kernel_manager_class(forks)} if forks else {}
    result = single_nb_execution(nb, cwd=str(Path(path).parent), timeout=_timeout(Path(book)),
                                 allow_errors=False, meta_override=True, **options)
    if result.err is not None:
        return path, None, result.time, f"{type(result.err).__name__}: {result.err}"
    return path, nbformat.writes(nb), result.time, None


def execute(cache_folder: Path, notebooks: list[Path], jobs: int | None = None, book: Path = BOOK,
            fork: bool = True) -> dict[str, float]:
    """Execute the ``notebooks`` missing from the jupyter-cache at ``cache_folder``, ``jobs`` at a time,
    and store them there; returns the seconds each took (a failure: ``nan``, printed to stderr).

    With ``fork``, the kernels are forked from one process that has imported the common modules
    (book/forked_kernels.py); if that server cannot start, each kernel is started as usual."""
    from jupyter_cache import get_cache
    from jupyter_cache.base import CacheBundleIn

    workers = max(1, min(jobs or os.cpu_count() or 1, len(notebooks)))
    if workers > 1:
        # one thread of linear algebra per kernel: the kernels side by side already use every core, and
        # BLAS threads spinning on a busy core cost more than they save (1.2x the CPU time on two cores)
        for name in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(name, "1")
    seconds: dict[str, float] = {}
    with tempfile.TemporaryDirectory() as folder, contextlib.ExitStack() as stack:
        if EXERCISE_CACHE_VARIABLE not in os.environ:  # for the kernels (a folder the user named stays)
            os.environ[EXERCISE_CACHE_VARIABLE] = str(Path(folder) / "exercise-variants")
            stack.callback(os.environ.pop, EXERCISE_CACHE_VARIABLE, None)
        # the server imports while the notebooks are read and looked up in the cache
        server = stack.enter_context(forked_kernels.ForkServer(Path(folder), cwd=book)) if fork and notebooks else None
        Path(cache_folder).mkdir(parents=True, exist_ok=True)
        cache = get_cache(str(cache_folder))
        expected: dict[Path, float] = {}
        for path in notebooks:
            nb = read_notebook(path, book)
            try:
                cache.match_cache_notebook(nb)
            except KeyError:
                expected[path] = expected_seconds(nb)
        missing = sorted(expected, key=lambda p: -expected[p])  # longest first: no long one left for the end
        if not missing:
            return seconds
        forks = _fork_server_address(server) if server else None
        if forks is None:  # the fork server, which imports matplotlib.pyplot before any kernel, is not there
            warm_up_matplotlib()
        pool = stack.enter_context(ProcessPoolExecutor(max_workers=min(workers, len(missing))))
        futures = [pool.submit(_execute, str(p), str(book), forks) for p in missing]
        for future in as_completed(futures):
            path, text, took, error = future.result()
            seconds[Path(path).name] = took if error is None else float("nan")
            if error is not None:
                print(f"{Path(path).name}: not cached, Sphinx will execute it again ({error})", file=sys.stderr)
                continue
            record = cache.add_nb_to_project(path, read_data=MYST_READ_DATA)
            cache.cache_notebook_bundle(CacheBundleIn(nbformat.reads(text, as_version=4), record.uri,
                                                      data={"execution_seconds": took}),
                                        check_validity=False, overwrite=True)
    return seconds


def warm_up_matplotlib() -> None:
    """Let matplotlib build its font cache now, not inside a cell.

    On a fresh machine the first import logs "building the font cache" to stderr, which the
    book's ``stderr_output: warn`` would turn into a build warning.
    """
    subprocess.run([sys.executable, "-c", "import matplotlib.pyplot"], stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL, check=False)


def _fork_server_address(server: forked_kernels.ForkServer) -> str | None:
    """The address of the kernel fork ``server``, or None (printed) when it did not start."""
    try:
        return server.address
    except (forked_kernels.ForkServerError, OSError) as error:
        print(f"each kernel is started on its own: {error}", file=sys.stderr)
        return None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cache", type=Path, help="the jupyter-cache folder (<output>/_build/.jupyter_cache)")
    parser.add_argument("notebooks", type=Path, nargs="*", help="the MyST Markdown notebooks to execute")
    parser.add_argument("--jobs", type=int, default=None, help="notebooks executed at a time (default: cores)")
    parser.add_argument("--no-fork", action="store_true",
                        help="start every kernel as a program of its own (default: forked, book/forked_kernels.py)")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    seconds = execute(args.cache, [p.resolve() for p in args.notebooks], args.jobs, fork=not args.no_fork)
    listing = ", ".join(f"{name} {s:.0f} s" for name, s in sorted(seconds.items(), key=lambda kv: -kv[1]))
    print(f"executed {len(seconds)} notebooks in {time.perf_counter() - start:.0f} s wall ({listing or 'all cached'})")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
