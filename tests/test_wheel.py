"""mfm_sym as a new user gets it: built into an sdist and a wheel, installed into a new virtual
environment and used from a folder outside the checkout, with an empty home folder.

The sdist is built from a copy of the package's files (``setuptools.build_meta.build_sdist``, no
build isolation and no network) and the wheel from that sdist (``pip wheel --no-deps
--no-build-isolation --no-index``), so the wheel holds only what the sdist ships. Neither build
may print a deprecation warning. The wheel goes with ``pip install --no-deps --no-index`` into a
new virtual environment (no system site-packages); its dependencies are those installed next to
the Python running the tests, made visible by one ``.pth`` line (so nothing is downloaded), and
checked against the wheel's ``Requires-Dist``. Every command then runs in that environment with
only ``PATH`` (the new environment first), ``HOME`` (an empty folder) and ``LANG`` set, from a
folder outside the checkout: derive and print, simulate (Python and compiled C), code generation
in each language, ``compile()``, the exercises' generate and grade on a roster of two, and the 3D
page, written without Node.js on ``PATH`` and opened in headless Chromium.
"""

from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import textwrap
import zipfile
from pathlib import Path

import numpy as np
import pytest

from mfm_sym import external_tools
from chromium import CHROMIUM, SKIP_REASON, WEBGL_FLAGS, Chromium

REPO = Path(__file__).resolve().parents[1]
#: what the sdist is built from (everything else in the checkout is not part of the distribution)
DIST_SOURCES = ("pyproject.toml", "README.md", "LICENSE", "mfm_sym")
#: files of the checkout that must never be packed (npm's install folder, bytecode)
NOT_PACKED = ("node_modules", "__pycache__")
PAGE_FILES = ("mfm_sym/web/src/index.html", "mfm_sym/web/src/style.css", "mfm_sym/web/dist/app.js",
              "mfm_sym/vendor/mathjax/tex-chtml-full.js",
              "mfm_sym/web/dist/LICENSE.three.txt")


def _run(cmd: list[str], cwd: Path, env: dict | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
    """``cmd`` in ``cwd``; without ``env``, the caller's environment less PYTHONPATH (which may point at a checkout)."""
    if env is None:
        env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    proc = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert proc.returncode == 0, f"{' '.join(map(str, cmd))} failed ({proc.returncode}):\n{proc.stdout[-3000:]}\n" \
                                 f"{proc.stderr[-3000:]}"
    return proc


def _deprecations(output: str) -> list[str]:
    return [line for line in output.splitlines() if "deprecat" in line.lower()]


class Installed:
    """The built distributions, the new environment and a way to run things in it."""

    def __init__(self, root: Path):
        self.root = root
        self.venv = root / "venv"
        self.home = root / "home"
        self.work = root / "work"
        self.home.mkdir()
        self.work.mkdir()
        self.bin = self.venv / "bin"
        self.python = self.bin / "python"
        self.build_output = ""

    def env(self, path: str | None = None) -> dict[str, str]:
        """Only PATH, HOME and LANG: no PYTHONPATH, no cache folder setting, nothing of the caller's home."""
        system_path = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep)
                                      if p and Path(sys.executable).parent != Path(p))
        return {"PATH": path if path is not None else f"{self.bin}{os.pathsep}{system_path}",
                "HOME": str(self.home), "LANG": "C.UTF-8"}

    def run(self, cmd: list[str], path: str | None = None, timeout: float = 300) -> subprocess.CompletedProcess:
        return _run(cmd, self.work, self.env(path), timeout)

    def python_code(self, code: str, path: str | None = None) -> subprocess.CompletedProcess:
        return self.run([str(self.python), "-c", textwrap.dedent(code)], path)


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Installed:
    inst = Installed(tmp_path_factory.mktemp("wheel"))
    source, dist = inst.root / "source", inst.root / "dist"
    source.mkdir()
    ignore = shutil.ignore_patterns(*NOT_PACKED, "*.pyc")
    for name in DIST_SOURCES:
        src = REPO / name
        (shutil.copytree(src, source / name, ignore=ignore) if src.is_dir() else shutil.copy2(src, source / name))
    # what `npm ci` leaves in a checkout (not copied: too big): must stay out of the distributions
    stray = source / "mfm_sym" / "web" / "node_modules" / "three" / "build" / "three.module.js"
    stray.parent.mkdir(parents=True)
    stray.write_text("// installed by npm ci\n", encoding="utf-8")
    sdist = _run([sys.executable, "-W", "always", "-c",
                  f"from setuptools import build_meta; print(build_meta.build_sdist({str(dist)!r}))"], source)
    wheel = _run([sys.executable, "-m", "pip", "wheel", "-v", "--no-deps", "--no-build-isolation", "--no-index",
                  "-w", str(dist), str(dist / sdist.stdout.split()[-1])], inst.root)
    inst.build_output = sdist.stdout + sdist.stderr + wheel.stdout + wheel.stderr
    inst.sdist = dist / sdist.stdout.split()[-1]
    inst.wheel = next(dist.glob("mfm_sym-*-py3-none-any.whl"))

    _run([sys.executable, "-m", "venv", "--without-pip", str(inst.venv)], inst.root)
    site = Path(_run([str(inst.python), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     inst.root).stdout.strip())
    _run([sys.executable, "-m", "pip", "--python", str(inst.python), "install", "-q", "--no-deps", "--no-index",
          "--ignore-installed", str(inst.wheel)], inst.root)
    # after the install, so pip sees an empty environment (not the checkout's editable install among the shared ones)
    shared = dict.fromkeys([sysconfig.get_paths()["purelib"], sysconfig.get_paths()["platlib"]])
    (site / "shared_dependencies.pth").write_text("".join(f"{p}\n" for p in shared), encoding="utf-8")
    return inst


# ------------------------------------------------------------------ the build
def test_sdist_and_wheel_build_without_deprecation_warnings(installed):
    assert _deprecations(installed.build_output) == []
    assert "running bdist_wheel" in installed.build_output  # the verbose build output was read


def test_wheel_metadata_is_spdx_with_license_files(installed):
    with zipfile.ZipFile(installed.wheel) as whl:
        names = whl.namelist()
        info = next(n for n in names if n.endswith(".dist-info/METADATA"))
        metadata = whl.read(info).decode()
    assert "License-Expression: MIT" in metadata.splitlines()
    assert "License-File: LICENSE" in metadata and "License-File: mfm_sym/web/dist/LICENSE.three.txt" in metadata
    licenses = info.replace("METADATA", "licenses/")
    assert {licenses + "LICENSE", licenses + "mfm_sym/web/dist/LICENSE.three.txt",
            licenses + "mfm_sym/vendor/mathjax/LICENSE"} <= set(names)


def test_wheel_and_sdist_ship_the_page_and_nothing_of_npm(installed):
    with zipfile.ZipFile(installed.wheel) as whl:
        in_wheel = set(whl.namelist())
    with tarfile.open(installed.sdist) as tar:
        top = tar.getnames()[0].split("/")[0]
        in_sdist = {n.split("/", 1)[1] for n in tar.getnames() if "/" in n}
    for name in PAGE_FILES:
        assert name in in_wheel and name in in_sdist, name
        assert (REPO / name).read_bytes() == (installed.venv / "lib").joinpath(
            *_site_relative(installed), name).read_bytes(), f"{name} differs from the checkout's"
    assert "LICENSE" in in_sdist and top.startswith("mfm_sym-")
    for names in (in_wheel, in_sdist):
        assert not [n for n in names if any(part in n.split("/") for part in NOT_PACKED)]


def _site_relative(inst: Installed) -> tuple[str, ...]:
    site = next(inst.venv.glob("lib/python*/site-packages"))
    return site.relative_to(inst.venv / "lib").parts


def test_installed_package_is_the_wheel_and_its_dependencies_are_met(installed):
    out = installed.python_code("""
        import sys, mfm_sym, mfm_sym.webview as w
        from importlib.metadata import distribution, version
        from packaging.requirements import Requirement
        print(mfm_sym.__file__)
        print(w.web_source_dir())
        unmet = []
        for line in distribution("mfm_sym").requires or []:
            req = Requirement(line)
            if req.marker is not None and not req.marker.evaluate({"extra": ""}):
                continue
            try:
                have = version(req.name)
            except Exception:
                have = None
            if have is None or not req.specifier.contains(have, prereleases=True):
                unmet.append(f"{req} (installed: {have})")
        print("unmet:", unmet)
    """).stdout.splitlines()
    site = installed.venv / "lib" / Path(*_site_relative(installed))
    assert Path(out[0]).is_relative_to(site) and Path(out[1]) == site / "mfm_sym" / "web"
    assert not Path(out[0]).is_relative_to(REPO)
    assert out[2] == "unmet: []"


# ------------------------------------------------------------------ the commands, outside the checkout
def test_mfm_derive_prints_every_format(installed):
    models = installed.run(["mfm", "models"]).stdout
    assert "ship_crane" in models and "planar_pendulum" in models
    out = installed.run(["mfm", "derive", "planar_pendulum", "--markdown", "p.md", "--tex", "p.tex",
                         "--latex", "p.txt"]).stdout
    assert "parameters:  m, J, l, g" in out
    md = (installed.work / "p.md").read_text(encoding="utf-8")
    tex = (installed.work / "p.tex").read_text(encoding="utf-8")
    assert md.startswith("## Derivation of the equations of motion: planar_pendulum") and "(Eq. 61)" in md
    assert "\\documentclass" in tex and "\\end{document}" in tex
    assert (installed.work / "p.txt").stat().st_size > 500


def test_mfm_simulate_in_python_and_in_compiled_c(installed):
    """A pendulum from θ = 0.1 for 2 s: energy kept to 1e-8 by lie-rk4, the C loop equal to the Python loop, the
    compiled library cached in the empty home folder (the default cache)."""
    for backend in ("python", "c"):
        installed.run(["mfm", "simulate", "planar_pendulum", "--t-end", "2", "--dt", "0.01", "--initial",
                       "theta=0.1", "--backend", backend, "--csv", f"{backend}.csv", "--quiet"])
    rows = {b: np.array([[float(v) for v in r.values()] for r in csv.DictReader(open(installed.work / f"{b}.csv"))])
            for b in ("python", "c")}
    assert rows["python"].shape == (201, 6)
    energy = rows["python"][:, 5]
    assert np.ptp(energy) < 1e-8 * abs(energy[0]) and np.ptp(rows["python"][:, 1]) > 0.15  # it swings
    np.testing.assert_allclose(rows["c"], rows["python"], rtol=0, atol=1e-12)
    assert list((installed.home / ".cache" / "mfm_sym").rglob("*.so"))


def test_codegen_in_each_language_and_compile(installed):
    out = installed.python_code("""
        import importlib.util, sys
        import numpy as np
        from mfm_sym import derive, models
        from mfm_sym.cli import main

        for lang in ("python", "c", "js", "octave"):
            assert main(["codegen", "double_pendulum", "--lang", lang, "--out", "gen_" + lang, "--quiet"]) == 0
        dm = derive(models.double_pendulum())
        p = models.default_parameters("double_pendulum")
        rng = np.random.default_rng(3)
        y = rng.normal(size=len(dm.coordinates) + len(dm.speeds))
        ref = dm.rhs(0.3, y, p)
        (src,) = [f for f in __import__("pathlib").Path("gen_python").glob("*.py")]
        spec = importlib.util.spec_from_file_location("generated", src)
        gen = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(gen)
        print("error:python", np.max(np.abs(gen.rhs(0.3, y, gen.parameter_vector(p)) - ref)))
        cm = dm.compile()
        print("error:compiled", np.max(np.abs(cm.rhs(0.3, y, p) - ref)))
        print("error:moving", np.max(np.abs(ref)))
        print("case:", json.dumps({"y": y.tolist(), "p": p, "ref": ref.tolist()}))
    """.replace("import importlib.util, sys", "import importlib.util, json, sys")).stdout
    lines = out.splitlines()
    errors = {k[len("error:"):]: float(v) for k, v in (line.split() for line in lines if line.startswith("error:"))}
    assert errors["moving"] > 0.1 and errors["python"] < 1e-12 and errors["compiled"] < 1e-12, errors
    case = json.loads(next(line for line in lines if line.startswith("case:"))[len("case:"):])
    node = external_tools.find("node")
    if node:  # the ES module, run by Node.js (tests/test_codegen_js.py covers it in depth)
        (mjs,) = (installed.work / "gen_js").glob("*.mjs")
        driver = (f"import * as m from {json.dumps(mjs.as_uri())};\n"
                  f"const c = {json.dumps(case)};\n"
                  "console.log(JSON.stringify(m.rhs(0.3, c.y, m.parameterVector(c.p))));\n")
        got = json.loads(installed.run([node, "--input-type=module", "-e", driver]).stdout)
        np.testing.assert_allclose(got, case["ref"], rtol=0, atol=1e-12)
    files = {lang: sorted(p.name for p in (installed.work / f"gen_{lang}").iterdir())
             for lang in ("python", "c", "js", "octave")}
    assert any(n.endswith(".c") for n in files["c"]) and any(n.endswith(".h") for n in files["c"])
    assert any(n.endswith(".mjs") for n in files["js"]) and any(n.endswith(".js") for n in files["js"])
    assert any(n.endswith(".m") for n in files["octave"])


def test_exercises_generate_and_grade_a_roster_of_two(installed):
    """s001 hands in the answer key (full marks), s002 a wrong B (no marks): both graded from the installed package."""
    course = installed.work / "course"
    course.mkdir()
    (course / "roster.csv").write_text("id,name\ns001,Ada Lovelace\ns002,Carl Friedrich Gauss\n", encoding="utf-8")
    (course / "week1.toml").write_text('title = "Smoke"\n\n[[exercise]]\nid = "ch04.pendulum.B"\n', encoding="utf-8")
    installed.run(["mfm", "exercises", "generate", "--set", "course/week1.toml", "--roster", "course/roster.csv",
                   "--seed", "7", "--out", "course/week1"])
    sheets = course / "week1" / "students"
    assert sorted(p.name for p in sheets.iterdir()) == [f"s00{k}.{ext}" for k in (1, 2) for ext in ("html", "ipynb", "md")]
    # the HTML sheets typeset their math with the MathJax the wheel ships (no checkout, no CDN)
    assert (course / "week1" / "mathjax" / "tex-chtml-full.js").is_file()
    assert "../mathjax/tex-chtml-full.js" in (sheets / "s001.html").read_text(encoding="utf-8")
    collected = course / "collected"
    collected.mkdir()
    shutil.copy2(course / "week1" / "keys" / "s001.ipynb", collected / "s001.ipynb")
    wrong = json.loads((course / "week1" / "keys" / "s002.ipynb").read_text(encoding="utf-8"))
    answers = [c for c in wrong["cells"] if "mfm_exercises" in c["metadata"]]
    assert len(answers) == 1
    answers[0]["source"] = "```\n[0, 0, 1]\n```"
    (collected / "s002.ipynb").write_text(json.dumps(wrong), encoding="utf-8")
    installed.run(["mfm", "exercises", "grade", "course/week1", "--submissions", "course/collected", "--out",
                   "course/grades.csv"])
    totals = {r["student_id"]: (float(r["points"]), float(r["max_points"]))
              for r in csv.DictReader(open(course / "grades_totals.csv", encoding="utf-8"))}
    assert totals == {"s001": (1.0, 1.0), "s002": (0.0, 1.0)}


@pytest.mark.skipif(CHROMIUM is None, reason=SKIP_REASON)
def test_3d_page_written_without_node_and_opened_in_chromium(installed):
    """The page is written with only the new environment on PATH (no node, npm or anything else), opened from
    file:// in headless Chromium: it renders, fetches nothing, logs no error, and its integrator agrees with the
    installed package's Python lie-rk4 run over 10 s to 1e-9 rad."""
    installed.run([str(installed.python), "-m", "mfm_sym.webview", "build", "site"], path=str(installed.bin))
    installed.run([str(installed.python), "-m", "mfm_sym.webview", "export", "run.json", "--t-end", "10",
                   "--dt", "0.01"], path=str(installed.bin))
    page = installed.work / "site" / "index.html"
    python_run = json.loads((installed.work / "run.json").read_text(encoding="utf-8"))
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("HOME", str(installed.home))  # Chromium keeps nothing in the caller's home either
        browser = Chromium(CHROMIUM, WEBGL_FLAGS, window=(1280, 800))
    try:
        session = browser.open(page.as_uri())
        browser.wait_until(session, "!!(window.mfmTest && window.mfmTest.framesRendered > 10)", what="10 frames")
        js = browser.evaluate(session, "window.mfmTest.simulate(10, 0.01)")
        problems, urls = browser.problems(session), browser.requests(session)
    finally:
        browser.close()
    assert problems == []
    assert urls and all(u.startswith(("file://", "data:", "blob:")) for u in urls), urls
    assert js["steps"] == 1000 and python_run["t"][-1] == pytest.approx(10.0)
    expected = [python_run[k][-1] for k in ("roll", "pitch", "yaw")]
    assert max(map(abs, expected)) > 1e-3, "the reference run barely moves; the comparison would be weak"
    np.testing.assert_allclose([js["roll"], js["pitch"], js["yaw"]], expected, rtol=0, atol=1e-9)
