"""The symbolic core runs without numpy, scipy or matplotlib, as it must in the book's live cells.

The book's in-page Python (Pyodide) has sympy and mfm_sym but no numpy, scipy or matplotlib.
These tests run a Python whose import system refuses those three packages (a ``sys.meta_path``
finder), derive, print and generate JavaScript there, and check that the result is the same as
with them; they also check the live runner (book/live/runner.py) the page uses: its results and
the messages a student sees for the usual mistakes.
"""

from __future__ import annotations

import functools
import importlib.util
import json
import re
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
LIVE = REPO / "book" / "live"

BLOCK_NUMERIC = r'''
import sys
class _NoNumeric:
    """Refuse numpy, scipy and matplotlib, as Pyodide without them does."""
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("numpy", "scipy", "matplotlib"):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
sys.meta_path.insert(0, _NoNumeric())
'''

DERIVE_PRINT_GENERATE = r'''
import json
import sys
import mfm_sym
from mfm_sym import derive, models, Model, Revolute
from mfm_sym.codegen import generate_source
from mfm_sym.model_file import parse_model_file  # the TOML model files, too
out = {}
for name, model in [("planar_pendulum", models.planar_pendulum()), ("heavy_top", models.heavy_top())]:
    dm = derive(model)
    out[name] = {"markdown": dm.derivation.to_markdown(), "tex": dm.derivation.to_tex_document(),
                 "js": generate_source(dm, "js")}
try:
    derive(models.planar_pendulum()).numeric
except ImportError as error:
    out["numeric_error"] = [type(error).__name__, str(error)]
out["loaded"] = sorted(m for m in sys.modules if m.split(".")[0] in ("numpy", "scipy", "matplotlib"))
print(json.dumps(out))
'''


def _python(code: str) -> dict:
    proc = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=600,
                          env={"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin"})
    assert proc.returncode == 0, proc.stderr[-4000:]
    return json.loads(proc.stdout.splitlines()[-1])


@pytest.fixture(scope="module")
def without_numeric() -> dict:
    return _python(BLOCK_NUMERIC + DERIVE_PRINT_GENERATE)


@pytest.fixture(scope="module")
def with_numeric() -> dict:
    return _python(DERIVE_PRINT_GENERATE)


def test_the_blocker_really_blocks_numpy():
    code = BLOCK_NUMERIC + "try:\n    import numpy\n    print('{\"ok\": false}')\nexcept ImportError:\n    print('{\"ok\": true}')"
    assert _python(code) == {"ok": True}


def test_derive_print_and_generate_javascript_without_numpy(without_numeric):
    assert without_numeric["loaded"] == []
    for name in ("planar_pendulum", "heavy_top"):
        assert "M^*" in without_numeric[name]["markdown"] or "M*" in without_numeric[name]["markdown"]
        assert "\\begin{document}" in without_numeric[name]["tex"]
        assert any(f.endswith(".js") for f in without_numeric[name]["js"])


def test_the_same_output_as_with_numpy(without_numeric, with_numeric):
    for name in ("planar_pendulum", "heavy_top"):
        assert without_numeric[name] == with_numeric[name]


def test_numeric_layer_says_what_is_missing(without_numeric):
    kind, message = without_numeric["numeric_error"]
    assert kind == "NumericLayerMissing"
    assert "DerivedModel.numeric needs numpy" in message and "JavaScript" in message


# ------------------------------------------------------------------------------ the live runner
def _runner():
    name = "mfm_live_runner"
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, LIVE / "runner.py")
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module
        spec.loader.exec_module(module)
    return sys.modules[name]


def live_cells() -> dict[str, str]:
    """The source of every ``live-model`` cell of the book, by chapter file."""
    found = {}
    for path in sorted((REPO / "book").glob("ch*.md")):
        cells = re.findall(r"```\{code-cell\} ipython3\n:tags: \[live-model\]\n\n(.*?)```", path.read_text("utf8"), re.S)
        if cells:
            found[path.stem] = cells[0]
    return found


def test_the_derivation_chapters_have_a_live_cell():
    chapters = {name[:4] for name in live_cells()}
    assert {"ch03", "ch04", "ch05", "ch07", "ch08", "ch09", "ch10", "ch11"} <= chapters


@pytest.mark.parametrize("chapter", ["ch03_rotations_2d", "ch04_pendulum", "ch08_variations_hamilton",
                                     "ch09_rigid_body", "ch10_heavy_top"])
def test_live_cell_runs_as_printed_and_gives_the_packages_derivation(chapter):
    from mfm_sym import derive

    result = _runner().run_cell(live_cells()[chapter])
    assert result["ok"], result.get("error")
    model = _runner()._last["dm"].model
    expected = derive(model).derivation
    assert [s["title"] for s in result["steps"]] == [s.title for s in expected.steps]
    assert [s["latex"] for s in result["steps"]] == expected.to_latex()


def test_a_ready_models_code_can_be_printed_to_copy_and_edit():
    result = _runner().run_cell("model = models.planar_pendulum()\nprint(inspect.getsource(models.planar_pendulum))")
    assert result["ok"] and 'add_body("bob"' in result["stdout"]


def test_skipped_lines_are_only_those_needing_an_earlier_cell():
    result = _runner().run_cell(live_cells()["ch08_variations_hamilton"])
    assert result["ok"]
    assert len(result["notes"]) == 3 and "'dpi'" in result["notes"][0]
    assert [d["kind"] for d in result["display"]] == ["math"]  # eq("[D]", …) ran, the lines after it need dpi


PENDULUM = 'm = Model("p", dim={dim})\nm.add_body("bob", mass="m", inertia={inertia}, joint={joint}, cm_offset={cm})\n'


@pytest.mark.parametrize("source, kind, words, line", [
    (PENDULUM.format(dim=2, inertia='"J"', joint='Revolut("theta")', cm='(0, "-l")'),
     "NameError", ["Revolut", "did you mean 'Revolute'"], 2),
    (PENDULUM.format(dim=2, inertia='"J"', joint='"hinge"', cm='(0, "-l")'),
     "ModelError", ["'hinge' is not a joint", "Revolute"], 2),
    (PENDULUM.format(dim=3, inertia='("A", "B", "C")', joint='Revolute("q", axis=(1, 1, 0))', cm='(0, 0, "-l")'),
     "ModelError", ["not a unit vector", "1.41421"], 2),
    ('m = Model("p", dim=2\nm.add_body("b")\n', "SyntaxError", ["never closed"], 1),
    ("x = 1\n", "ModelError", ["built no model"], None),
    ("raise SystemExit('bye')\n", "SystemExit", ["bye"], 1),
    ("def f():\n    return f()\nf()\n", "RecursionError", ["maximum recursion depth"], 2),
])
def test_a_students_mistake_gives_the_packages_message_and_the_line(source, kind, words, line):
    result = _runner().run_cell(source)
    assert not result["ok"]
    error = result["error"]
    assert error["type"] == kind
    for word in words:
        assert word in error["message"]
    assert error["line"] == line


def test_simulation_setup_is_the_generated_javascript_with_the_packages_parameters():
    source = live_cells()["ch04_pendulum"]
    setup = _runner().simulation_setup(source)
    assert setup["global"] == "MFM_pendulum" and "root.MFM_pendulum = Object.freeze(" in setup["script"]
    assert 'const PARAMETERS = Object.freeze(["m", "J", "l", "g"]);' in setup["script"]  # model order
    assert setup["parameters"] == {"J": 1.0, "g": 9.81, "l": 1.0, "m": 1.0}
    with pytest.raises(RuntimeError, match="does not derive"):
        _runner().simulation_setup("x = 1")


RUN_CELLS = r'''
import importlib.util, json, sys
spec = importlib.util.spec_from_file_location("runner", sys.argv[1])
runner = importlib.util.module_from_spec(spec)
spec.loader.exec_module(runner)
sources = json.loads(open(sys.argv[2], encoding="utf8").read())
results = [runner.run_cell(source) for source in sources]
loaded = sorted(m for m in sys.modules if m.split(".")[0] in ("numpy", "scipy", "matplotlib"))
print(json.dumps({"results": results, "loaded": loaded}))
'''

#: model cells a student might write that reach the model's numeric checks (numeric inertia)
NUMERIC_CHECKS = [
    PENDULUM.format(dim=3, inertia="(1, 2, 3)", joint='Revolute("q", axis=(0, 1, 0))', cm='(0, 0, "-l")'),
    PENDULUM.format(dim=3, inertia="((2, 1, 0), (1, 2, 0), (0, 0, 3))", joint="Spherical()", cm='(0, 0, "-l")'),
    PENDULUM.format(dim=3, inertia="(1, 1, 5)", joint='Revolute("q")', cm='(0, 0, "-l")'),
    PENDULUM.format(dim=3, inertia="((1, 2, 0), (2, 1, 0), (0, 0, 1))", joint='Revolute("q")', cm='(0, 0, "-l")'),
    PENDULUM.format(dim=2, inertia="-2", joint='Revolute("q")', cm='(0, "-l")'),
]


def test_the_runner_gives_the_same_without_numpy(tmp_path):
    """What the page runs (the live cells, numeric inertia checks) needs no numpy and gives the same."""
    cells = live_cells()
    sources = [cells[c] for c in ("ch03_rotations_2d", "ch04_pendulum", "ch08_variations_hamilton",
                                  "ch09_rigid_body", "ch10_heavy_top")] + NUMERIC_CHECKS
    (tmp_path / "cells.json").write_text(json.dumps(sources), encoding="utf8")
    args = f"import sys; sys.argv[1:] = [{str(LIVE / 'runner.py')!r}, {str(tmp_path / 'cells.json')!r}]\n"
    blocked = _python(BLOCK_NUMERIC + args + RUN_CELLS)
    free = _python(args + RUN_CELLS)
    assert blocked["loaded"] == []
    assert blocked["results"] == free["results"]
    ok = [r["ok"] for r in blocked["results"]]
    assert ok == [True] * 7 + [False] * 3
    assert "triangle inequality" in blocked["results"][7]["error"]["message"]
    assert "eigenvalues [-1.0, 1.0, 3.0]" in blocked["results"][8]["error"]["message"]
    assert "eigenvalues [-2.0]" in blocked["results"][9]["error"]["message"]


def test_mfm_sym_wheel_is_pure_python_and_holds_the_package(tmp_path):
    spec = importlib.util.spec_from_file_location("mfm_book_live_assets", LIVE / "assets.py")
    assets = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(assets)
    wheel = assets.mfm_sym_wheel(tmp_path)
    assert wheel.name.endswith("-py3-none-any.whl")
    names = zipfile.ZipFile(wheel).namelist()
    for module in ("mfm_sym/__init__.py", "mfm_sym/_optional.py", "mfm_sym/derivation.py",
                   "mfm_sym/codegen/javascript.py"):
        assert module in names


def test_a_run_sends_its_head_then_each_step_as_it_is_computed():
    """The page shows the derivation while it is computed: the head first, then the steps in order,
    each sent before the next one is derived (the run's result holds the same steps)."""
    import mfm_sym.derivation as derivation

    events, computed = [], []
    original = derivation.Step.blocks.func

    def recorded(step):
        computed.append((step.title, len(events)))
        return original(step)

    derivation.Step.blocks = property(recorded)
    try:
        result = _runner().run_cell("model = models.double_pendulum()\nshow_model(derive(model))",
                                    lambda text: events.append(json.loads(text)))
    finally:
        derivation.Step.blocks = functools.cached_property(original)
        derivation.Step.blocks.__set_name__(derivation.Step, "blocks")
    assert result["ok"] and events[0]["event"] == "head" and events[0]["model"] == "double_pendulum"
    assert [e["step"] for e in events[1:]] == result["steps"] and [e["index"] for e in events[1:]] == \
        list(range(len(result["steps"])))
    # step k was computed after step k-1 had been sent (k events so far: the head and k - 1 steps)
    firsts = {}
    for title, sent in computed:
        firsts.setdefault(title, sent)
    assert [firsts[s["title"]] for s in result["steps"]] == list(range(1, len(result["steps"]) + 1))


def test_the_3d_views_bundle_is_built_from_viewer_js_and_the_pinned_three():
    """dist/viewer.js's first line records the SHA-256 of viewer.js and the versions it was built with
    (book/live/build.mjs); they must be the committed source's and mfm_sym/web/package-lock.json's."""
    import hashlib

    bundle = (LIVE / "dist" / "viewer.js").read_text(encoding="utf8")
    header = json.loads(bundle.split("\n", 1)[0].removeprefix("/* ").removesuffix(" */"))
    assert header["sources"] == {"viewer.js": hashlib.sha256((LIVE / "viewer.js").read_bytes()).hexdigest()}, \
        "dist/viewer.js is older than viewer.js: run node book/live/build.mjs"
    lock = json.loads((REPO / "mfm_sym" / "web" / "package-lock.json").read_text(encoding="utf8"))
    for name in ("three", "esbuild"):
        assert header[name] == lock["packages"][f"node_modules/{name}"]["version"]
    assert (LIVE / "dist" / "LICENSE.three.txt").read_text(encoding="utf8").startswith("The MIT License")
