"""nbgrader and otter-grader, the real packages: one small course (two students, two exercises)
goes through nbgrader's own generate_assignment / autograde / export pipeline (with its SQLite
gradebook) and through ``otter run`` (no Docker), and the scores equal ``mfm exercises grade``
on the same submissions."""

from __future__ import annotations

import csv
import importlib.util
import json
import os
import sys
from pathlib import Path

import pytest

from course_helpers import fill, key
from mfm_sym import external_tools
from mfm_sym.cli import main
from mfm_sym.exercises.course.gradebook import Gradebook

REPO = Path(__file__).resolve().parents[1]


def _missing(module: str) -> bool:
    if importlib.util.find_spec(module) is None:
        print(f"{module} is not installed (scripts/setup.sh installs the 'graders' extra): skipped")
        return True
    return False


@pytest.fixture
def tool_env(monkeypatch):
    """The tools run in this process with this Python's scripts on PATH (nbgrader calls alembic),
    the kernels they start import this checkout's mfm_sym, and their home and XDG folders are
    mfm_sym.external_tools' own (no user's Jupyter, nbgrader or otter configuration is read)."""
    for key, value in external_tools.environment({}).items():
        if key == "HOME" or key.startswith("XDG_"):
            monkeypatch.setenv(key, value)
    monkeypatch.delenv("JUPYTER_CONFIG_DIR", raising=False)
    monkeypatch.delenv("JUPYTER_DATA_DIR", raising=False)
    monkeypatch.setenv("PATH", str(Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", ""))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join(filter(None, [str(REPO), os.environ.get("PYTHONPATH")])))


@pytest.fixture(scope="module")
def small_course(tmp_path_factory):
    """hw1 for two students; s001 all correct, s002 one part right; graded by mfm."""
    root = tmp_path_factory.mktemp("graders")
    (root / "roster.csv").write_text("id,name\ns001,Ada\ns002,Carl\n")
    (root / "hw1.txt").write_text("ch04.pendulum.B\nch09.euler.torque_free 2\n")
    assert main(["exercises", "generate", "--set", str(root / "hw1.txt"), "--roster", str(root / "roster.csv"),
                 "--seed", "5", "--out", str(root / "hw1")]) == 0
    manifest = json.loads((root / "hw1" / "manifest.json").read_text())
    answers = {"s001": key(manifest, "s001"),
               "s002": {p: (t if p[0] == "ch04.pendulum.B" else "0") for p, t in key(manifest, "s002").items()}}
    for sid, given in answers.items():  # nbgrader's layout: submitted/<student>/<assignment>/<notebook>
        fill(root / "hw1" / "students" / f"{sid}.ipynb", given, root / "nbgrader" / "submitted" / sid / "hw1" /
             "hw1.ipynb")
    assert main(["exercises", "grade", str(root / "hw1"), "--submissions", str(root / "nbgrader" / "submitted")]) == 0
    with Gradebook(root / "gradebook.sqlite") as gb:
        totals = {t["student_id"]: t["points"] for t in gb.totals("hw1")}
    assert totals == {"s001": 3.0, "s002": 1.0}
    return root, totals


def test_nbgrader_pipeline_gives_the_mfm_grades(small_course, tool_env):
    if _missing("nbgrader"):
        pytest.skip("nbgrader is not installed")
    from nbgrader.api import Gradebook as NbGradebook
    from nbgrader.apps import NbGraderAPI
    from nbgrader.plugins import CsvExportPlugin
    from traitlets.config import Config

    root, totals = small_course
    course = root / "nbgrader"
    assert main(["exercises", "nbgrader", "source", str(root / "hw1"), "--course", str(course)]) == 0
    config = Config()
    config.CourseDirectory.root = str(course)
    config.CourseDirectory.course_id = "mfm-test"
    api = NbGraderAPI(config=config)
    result = api.generate_assignment("hw1")
    assert result["success"], result.get("log")
    assert (course / "release" / "hw1" / "hw1.ipynb").is_file() and (course / "gradebook.db").is_file()
    for sid in totals:
        result = api.autograde("hw1", sid)
        assert result["success"], result.get("log")
    assert main(["exercises", "nbgrader", "scores", "hw1", "--course", str(course),
                 "--gradebook", str(root / "gradebook.sqlite")]) == 0
    db_url = f"sqlite:///{course / 'gradebook.db'}"
    with NbGradebook(db_url) as ngb:
        CsvExportPlugin(to=str(course / "grades.csv")).export(ngb)  # what 'nbgrader export' writes
        for sid, points in totals.items():
            sub = ngb.find_submission("hw1", sid)
            assert sub.score == points and sub.max_score == 3.0 and not sub.needs_manual_grade
    with open(course / "grades.csv", newline="") as fh:
        exported = {r["student_id"]: float(r["score"]) for r in csv.DictReader(fh)}
    assert exported == totals


def test_otter_run_gives_the_mfm_grades(small_course, tool_env, tmp_path):
    if _missing("otter"):
        pytest.skip("otter-grader is not installed")
    from otter.run import main as otter_run

    root, totals = small_course
    zip_path = tmp_path / "autograder.zip"
    assert main(["exercises", "otter", str(root / "hw1"), "--out", str(zip_path)]) == 0
    for sid, points in totals.items():
        out = tmp_path / sid
        out.mkdir()
        results = otter_run(str(root / "nbgrader" / "submitted" / sid / "hw1" / "hw1.ipynb"),
                            autograder=str(zip_path), output_dir=str(out), no_logo=True)
        assert (results.total, results.possible) == (points, 3.0)
        scored = json.loads((out / "results.json").read_text())["tests"]
        assert sum(t.get("score", 0) for t in scored if t["name"] != "Public Tests") == points
