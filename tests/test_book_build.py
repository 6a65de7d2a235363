"""The online book builds offline, with warnings as errors, and its chapters are complete.

The full book is built once per session from an empty execution cache (so every cell really
runs against the installed mfm_sym) into pytest's session folder; tests/test_book_browser.py
reuses that build. Small throw-away books check that a failing cell, a Sphinx warning and
output on stderr each fail the build, so a green build means something.
"""

from __future__ import annotations

import importlib.util
import json
import re
import sys
from pathlib import Path
from urllib.parse import urlsplit

import pytest

bs4 = pytest.importorskip("bs4", reason="beautifulsoup4 comes with the book extra (pip install -e '.[book]')")
pytest.importorskip("jupyter_book", reason="Jupyter Book 1 is in the book extra (pip install -e '.[book]')")

REPO = Path(__file__).resolve().parents[1]
BOOK = REPO / "book"
def _toc_chapters() -> list[str]:
    """Every numbered textbook chapter (chNN_*) in the table of contents, but the bank's listing page."""
    import re

    names = re.findall(r"file:\s*(ch\d\d_\w+)", (BOOK / "_toc.yml").read_text(encoding="utf8"))
    return [n for n in names if not n.endswith("_exercise_bank")]


CHAPTERS = _toc_chapters()


def _load_builder():
    name = "mfm_book_build"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, BOOK / "build.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


builder = _load_builder()


def _soup(path: Path):
    return bs4.BeautifulSoup(path.read_text(encoding="utf8"), "html.parser")


def _warnings(log: str) -> list[str]:
    """Sphinx warnings in a build log (the kernel's own start-up notice is not one)."""
    return [line for line in log.splitlines() if "WARNING" in line and "[IPKernelApp]" not in line]


@pytest.fixture(scope="module")
def full_build(tmp_path_factory):
    return builder.build_once(tmp_path_factory.getbasetemp() / "book")


@pytest.fixture(scope="module")
def html(full_build) -> Path:
    assert full_build.ok, "book build failed:\n" + full_build.log[-6000:]
    return full_build.html


# ---------------------------------------------------------------------------------- the build
def test_full_build_passes_with_no_warning_and_no_failed_cell(full_build):
    assert full_build.ok, "book build failed:\n" + full_build.log[-6000:]
    assert _warnings(full_build.log) == []
    assert "Executing notebook failed" not in full_build.log
    assert "build succeeded" in full_build.log


def test_notebooks_executed_side_by_side_are_found_in_the_cache(full_build):
    # book/execute_parallel.py filled the cache under the hash myst-nb looks up: Sphinx executed nothing itself
    executed = builder.notebooks_to_execute(builder.config_for(None))
    assert f"executed {len(executed)} notebooks in" in full_build.log, full_build.log[:2000]
    assert "Executing notebook using" not in full_build.log
    cached = [line for line in full_build.log.splitlines() if "Using cached notebook" in line]
    assert len(cached) == len(executed), (len(cached), len(executed))
    for path in executed:
        assert any(str(path) in line for line in cached), path


def test_every_toc_entry_has_a_page(html):
    names = builder.toc_files()
    assert names[0] == "intro" and set(CHAPTERS) <= set(names)
    for name in names:
        assert (html / f"{name}.html").is_file(), name


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_was_executed_and_shows_derivations_and_a_plot(html, chapter):
    page = _soup(html / f"{chapter}.html")
    cells = page.select("div.cell")
    outputs = page.select("div.cell_output")
    assert len(cells) >= 5, f"{chapter}: only {len(cells)} code cells"
    assert len(outputs) >= 3, f"{chapter}: only {len(outputs)} cells have outputs (was it executed?)"
    assert page.select("div.cell_output img"), f"{chapter}: no plot in the outputs"
    # derivations are printed from sympy objects: typeset LaTeX outputs, not hand-typed math
    latex_outputs = page.select("div.cell_output .text_latex")
    assert len(latex_outputs) >= 5, f"{chapter}: only {len(latex_outputs)} LaTeX outputs"
    assert not page.select("div.cell_output .output.error, div.cell_output .traceback"), chapter


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_has_goals_exercises_with_computed_solutions_and_summary(html, chapter):
    page = _soup(html / f"{chapter}.html")
    goals = [a for a in page.select("div.admonition") if "Learning goals" in a.get_text()]
    assert goals, f"{chapter}: no learning goals"
    assert page.find(id="summary"), f"{chapter}: no summary section"

    exercises = page.select("div.exercise")
    solutions = page.select("div.solution")
    assert len(exercises) >= 3, f"{chapter}: {len(exercises)} exercises"
    assert len(solutions) >= 3, f"{chapter}: {len(solutions)} solutions"
    exercise_ids = {e.get("id") for e in exercises}
    for sol in solutions:
        assert "dropdown" in sol["class"], f"{chapter}: a solution is not a dropdown"
        target = sol.select_one("p.admonition-title a")
        assert target is not None and target["href"].lstrip("#") in exercise_ids, \
            f"{chapter}: solution {sol.get('id')} does not link to an exercise of this page"
        assert sol.select("div.cell_output"), f"{chapter}: solution {sol.get('id')} is not computed by code"


# ---------------------------------------------------------------------------- offline assets
_LOCAL_SCHEMES = {"", "data"}


def _is_external(url: str) -> bool:
    parts = urlsplit(url.strip())
    return url.strip().startswith("//") or parts.scheme not in _LOCAL_SCHEMES


def _resources(page) -> list[tuple[str, str]]:
    """(tag, url) of everything a page loads: scripts, styles, icons, fonts, images, media."""
    found = []
    for tag in page.find_all(["script", "img", "iframe", "source", "video", "audio", "embed", "track"]):
        if tag.get("src"):
            found.append((tag.name, tag["src"]))
    for tag in page.find_all("link"):
        rel = set(tag.get("rel", []))
        if tag.get("href") and rel & {"stylesheet", "icon", "preload", "prefetch", "modulepreload", "manifest"}:
            found.append(("link", tag["href"]))
    for tag in page.find_all("object"):
        if tag.get("data"):
            found.append(("object", tag["data"]))
    for tag in page.find_all(style=True):
        found += [("style", u) for u in re.findall(r"url\(\s*['\"]?([^'\")]+)", tag["style"])]
    return found


def test_no_page_loads_anything_from_another_host(html):
    pages = sorted(html.glob("*.html"))
    assert len(pages) >= 4
    stylesheets: set[Path] = set()
    for path in pages:
        page = _soup(path)
        for tag, url in _resources(page):
            assert not _is_external(url), f"{path.name}: <{tag}> loads {url}"
            if url.startswith("data:"):
                continue
            local = (path.parent / urlsplit(url).path).resolve()
            assert local.is_file(), f"{path.name}: <{tag}> points to missing {url}"
            if local.suffix == ".css":
                stylesheets.add(local)
        for script in page.find_all("script", src=False):
            assert not re.search(r"https?://", script.get_text()), \
                f"{path.name}: an inline script mentions an address: {script.get_text()[:200]}"
    for css in stylesheets:
        text = re.sub(r"/\*.*?\*/", "", css.read_text(encoding="utf8"), flags=re.S)
        for url in re.findall(r"url\(\s*['\"]?([^'\")]+)", text) + re.findall(r"@import\s+['\"]([^'\"]+)", text):
            assert not _is_external(url), f"{css.name} loads {url}"


def test_every_page_uses_the_book_stylesheet(html):
    """book/vendor/mfm_book.css (printed text wraps, computed tables fit the column) is linked from every page."""
    for path in [html / f"{name}.html" for name in builder.toc_files()]:
        links = [link.get("href", "") for link in _soup(path).find_all("link", rel="stylesheet")]
        assert any(urlsplit(h).path.endswith("_static/mfm_book.css") for h in links), f"{path.name}: {links}"
    assert "white-space: pre-wrap" in (html / "_static" / "mfm_book.css").read_text(encoding="utf8")


def test_mathjax_is_the_vendored_locked_version_and_loaded_from_the_book(html):
    lock = json.loads((REPO / "package-lock.json").read_text(encoding="utf8"))
    locked = lock["packages"]["node_modules/mathjax"]["version"]
    from mfm_sym.assets import MATHJAX as vendor
    assert (vendor / "VERSION").read_text(encoding="utf8").strip() == locked
    assert f'.VERSION="{locked}"' in (vendor / "tex-chtml-full.js").read_text(encoding="utf8")
    fonts = sorted((html / "_static" / "mathjax" / "output" / "chtml" / "fonts" / "woff-v2").glob("*.woff"))
    assert len(fonts) >= 20
    assert not (BOOK / "_static").exists(), "book/_static would be injected into every page"
    for chapter in CHAPTERS:
        srcs = [s["src"] for s in _soup(html / f"{chapter}.html").find_all("script", src=True)]
        mathjax = [s for s in srcs if "mathjax" in s.lower()]
        assert len(mathjax) == 1 and urlsplit(mathjax[0]).path == "_static/mathjax/tex-chtml-full.js", mathjax


# ------------------------------------------------------------------ the build can fail at all
_NOTEBOOK_HEADER = """---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""


def _mini_book(folder: Path, pages: dict[str, str]) -> Path:
    """A book with the real configuration and the given pages (the first is the root)."""
    folder.mkdir()
    (folder / "_config.yml").write_text((BOOK / "_config.yml").read_text(encoding="utf8"), encoding="utf8")
    (folder / "vendor").symlink_to(BOOK / "vendor", target_is_directory=True)
    (folder / "references.bib").symlink_to(BOOK / "references.bib")   # the config's bibtex_bibfiles
    names = list(pages)
    toc = f"format: jb-book\nroot: {names[0]}\n"
    if names[1:]:
        toc += "chapters:\n" + "".join(f"  - file: {n}\n" for n in names[1:])
    (folder / "_toc.yml").write_text(toc, encoding="utf8")
    for name, body in pages.items():
        (folder / f"{name}.md").write_text(_NOTEBOOK_HEADER + body, encoding="utf8")
    return folder


def _cell(code: str) -> str:
    return f"```{{code-cell}} ipython3\n{code}\n```\n"


def test_clean_mini_book_builds(tmp_path):
    book = _mini_book(tmp_path / "clean", {"index": "# Clean\n\nSee {ref}`target`.\n\n(target)=\n## Target\n\n"
                                           + _cell("print(6 * 7)")})
    result = builder.build(tmp_path / "out", book=book, echo=False)
    assert result.ok, result.log[-4000:]
    assert "42" in (result.html / "index.html").read_text(encoding="utf8")


def test_failing_cell_fails_the_build(tmp_path):
    book = _mini_book(tmp_path / "broken", {"index": "# Broken\n\n" + _cell("1 / 0")})
    result = builder.build(tmp_path / "out", book=book, echo=False)
    assert not result.ok
    assert "ZeroDivisionError" in result.log and "index.md" in result.log


def test_sphinx_warning_and_stderr_output_fail_the_build(tmp_path):
    book = _mini_book(tmp_path / "warned", {
        "index": "# Warned\n\nA reference to {ref}`no-such-label`.\n",
        "noisy": "# Noisy\n\n" + _cell("import sys\nprint('a complaint', file=sys.stderr)"),
    })
    result = builder.build(tmp_path / "out", book=book, echo=False)
    assert not result.ok
    warnings = "\n".join(_warnings(result.log))
    assert "no-such-label" in warnings
    assert "noisy.md" in warnings and "stderr" in warnings


# ------------------------------------------------------------------------ one chapter only
def test_only_executes_the_named_chapter(tmp_path):
    result = builder.build(tmp_path, only=["ch03_rotations_2d"], echo=False)
    assert result.ok, result.log[-6000:]
    assert _soup(result.html / "ch03_rotations_2d.html").select("div.cell_output")
    for other in ("ch01_using_this_book", "ch02_frames_and_notation"):
        page = _soup(result.html / f"{other}.html")
        assert page.select("div.cell") and not page.select("div.cell_output"), other


def test_only_rejects_a_name_not_in_the_toc():
    with pytest.raises(SystemExit, match="ch99_missing.*not in _toc.yml"):
        builder.config_for(["ch99_missing"])


# ------------------------------------------------------------------------ import costs
def test_book_processes_leave_out_the_iri_grammar_and_nbformat_still_validates():
    """book/import_costs.py: in the processes it is applied to (the kernels through mfm_display,
    the build, its workers and Sphinx), rfc3987_syntax is not imported and nbformat still tells a
    valid notebook from a broken one."""
    import subprocess

    code = """
import sys
sys.path.insert(0, sys.argv[1])
import mfm_display  # what every chapter's kernel imports first
import nbformat
from nbformat.validator import NotebookValidationError
assert sys.modules["rfc3987_syntax"] is None, "rfc3987_syntax was imported"
nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell("1 + 1")])
nbformat.validate(nb)
nb.cells[0]["cell_type"] = "no-such-type"
try:
    nbformat.validate(nb)
except NotebookValidationError:
    print("rejected")
"""
    proc = subprocess.run([sys.executable, "-c", code, str(BOOK)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert proc.stdout.strip() == "rejected"
    command = builder.jupyter_book_command()
    assert command[:2] == [sys.executable, "-c"] and "skip_unused_optional_imports()" in command[2]
    help_text = subprocess.run([*command, "build", "--help"], capture_output=True, text=True, cwd=REPO)
    assert help_text.returncode == 0 and "--path-output" in help_text.stdout, help_text.stderr[-2000:]
