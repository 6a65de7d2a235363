"""The graders instructors already use: nbgrader and otter-grader.

Both execute notebooks, and both hand every student the same notebook; here each student has a
variant of their own, and answers are text that must never be run.  So the sheets stay the ones
``generate`` writes, and each tool gets what it needs to run its own pipeline:

**nbgrader** (its gradebook, formgrader, ``nbgrader export``):

1. ``nbgrader_source(assignment_dir, course_dir)`` writes ``source/<name>/<name>.ipynb``: the
   sheet's cells (the same ``grade_id`` for every variant: ``answer_<exercise>_<k>``, k-th part),
   with neutral prompts;  then ``nbgrader generate_assignment <name>`` records the assignment and
   its manually graded answer cells in nbgrader's database.  Hand out ``students/<id>.ipynb``,
   not nbgrader's release copy.
2. Submissions are collected into ``submitted/<id>/<name>/<name>.ipynb`` as usual;
   ``nbgrader autograde <name>`` runs its pipeline (the answer cells are Markdown: it grades
   nothing itself), and ``mfm exercises grade <assignment dir> --submissions submitted`` grades
   them.
3. ``to_nbgrader(gradebook, name, db_url)`` writes each part's points (overrides included) as the
   manual score of its answer cell in nbgrader's database, so nbgrader's totals and
   ``nbgrader export`` equal the mfm gradebook.

**otter-grader** (``otter run``, no Docker, or Gradescope): ``otter_autograder(assignment_dir,
out_zip)`` writes an autograder zip with one OK-format test per part and the assignment's
``manifest.json``; each test calls :func:`otter_verdict`, which reads the submitted notebook's
answers as text (never from the executed notebook) and checks them against the student's own
variant, so otter's score equals ``mfm exercises grade``.  The grading environment needs
mfm_sym installed.
"""

from __future__ import annotations

import copy
import json
import os
import shutil
import tempfile
from pathlib import Path

from ..bank import exercise
from .gradebook import Gradebook
from .inputs import InstructorError, load_manifest
from .sheets import grade_id
from .submissions import choose_answers, read_notebook

__all__ = ["nbgrader_source", "to_nbgrader", "otter_autograder", "otter_verdict"]


def _assignment_name(assignment_dir: Path, manifest: dict) -> str:
    return manifest.get("name") or assignment_dir.resolve().name


def _same_cells_for_everyone(manifest: dict) -> None:
    """nbgrader and otter need one cell per part for every student: the number of parts of each
    exercise must not depend on the variant."""
    for entry in manifest["exercises"]:
        counts = {len(info["parts"][entry["id"]]) for info in manifest["students"].values()}
        if len(counts) > 1:
            raise InstructorError(f"{entry['id']}: the variants have {sorted(counts)} parts, so one nbgrader or "
                                  "otter notebook cannot serve every student; leave it out of this set")


def nbgrader_source(assignment_dir: "str | Path", course_dir: "str | Path") -> Path:
    """Write nbgrader's ``source/<name>/<name>.ipynb`` for the assignment in ``assignment_dir``."""
    import nbformat

    assignment_dir = Path(assignment_dir)
    manifest = load_manifest(assignment_dir)
    name = _assignment_name(assignment_dir, manifest)
    _same_cells_for_everyone(manifest)
    first = next(iter(manifest["students"]))
    nb = nbformat.read(str(assignment_dir / "students" / f"{first}.ipynb"), as_version=4)
    nb = copy.deepcopy(nb)
    meta = nb.metadata["mfm_exercises"]
    meta.pop("student", None)
    meta.pop("names", None)
    titles = {e["id"]: exercise(e["id"], manifest["students"][first]["variants"][e["id"]]).title
              for e in manifest["exercises"]}
    k = 0
    for cell in nb.cells:
        gid = cell.metadata.get("mfm_cell", "")
        if gid == "heading":
            cell.source = f"# {manifest['title']}\n\nEach student answers their own variant, in their own sheet."
        elif gid.startswith("prompt_"):
            k += 1
            ex_id = manifest["exercises"][k - 1]["id"]
            cell.source = f"## Exercise {k}: {titles[ex_id]} (`{ex_id}`)\n\nThe variant is on each student's sheet."
        elif gid == "self_check":
            cell.source = cell.source.rsplit("check_my_answers(", 1)[0] + "check_my_answers(None)"
    out = Path(course_dir) / "source" / name / f"{name}.ipynb"
    out.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(out))
    return out


def to_nbgrader(gb: Gradebook, assignment: str, db_url: str, notebook: "str | None" = None) -> int:
    """Write the points of every graded part as the manual score of its answer cell in
    nbgrader's gradebook ``db_url`` (after ``nbgrader autograde``); returns the number of cells
    written.  Students nbgrader has no submission for are reported."""
    from nbgrader.api import Gradebook as NbGradebook, MissingEntry

    manifest = gb.manifest(assignment)
    notebook = notebook or assignment
    written, missing = 0, []
    with NbGradebook(db_url) as ngb:
        for r in gb.rows(assignment):
            parts = manifest["students"][r["student"]]["parts"][r["exercise"]]
            gid = grade_id(r["exercise"], parts.index(r["part"]) + 1)
            try:
                grade = ngb.find_grade(gid, notebook, assignment, r["student"])
            except MissingEntry:
                missing.append(r["student"])
                continue
            grade.manual_score = r["points"]
            grade.needs_manual_grade = False
            written += 1
        ngb.db.commit()
    if missing:
        raise InstructorError(f"nbgrader has no autograded submission of {assignment!r} for "
                              f"{', '.join(sorted(set(missing)))}: run 'nbgrader autograde {assignment}' first")
    return written


_OK_TEST = {"name": None, "points": None, "suites": [
    {"cases": [{"code": None, "hidden": False, "locked": False}], "scored": True, "setup": "", "teardown": "",
     "type": "doctest"}]}


def otter_autograder(assignment_dir: "str | Path", out_zip: "str | Path") -> Path:
    """Write an otter-grader autograder zip for the assignment (one test per part)."""
    from otter.generate import main as otter_generate

    assignment_dir = Path(assignment_dir)
    manifest = load_manifest(assignment_dir)
    _same_cells_for_everyone(manifest)
    first = next(iter(manifest["students"]))
    out_zip = Path(out_zip).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        tests = Path(tmp) / "tests"
        tests.mkdir()
        for entry in manifest["exercises"]:
            for k, part in enumerate(manifest["students"][first]["parts"][entry["id"]], 1):
                test = copy.deepcopy(_OK_TEST)
                test["name"] = f"{entry['id']} part {k}"
                test["points"] = entry["points"] * entry.get("part_points", {}).get(part, 1)
                test["suites"][0]["cases"][0]["code"] = (
                    ">>> from mfm_sym.exercises.course.graders import otter_verdict\n"
                    f">>> otter_verdict({entry['id']!r}, {k})\n'correct'")
                (tests / f"{grade_id(entry['id'], k)}.py").write_text(f"OK_FORMAT = True\n\ntest = {test!r}\n")
        (Path(tmp) / "mfm_manifest.json").write_text(json.dumps(manifest), encoding="utf-8")
        files = ["mfm_manifest.json"]
        if manifest.get("banks"):  # the course exercises' files, next to the manifest
            shutil.copytree(assignment_dir / "bank", Path(tmp) / "bank")
            files.append("bank")
        out_zip.parent.mkdir(parents=True, exist_ok=True)
        here = os.getcwd()
        os.chdir(tmp)  # otter generate keeps the files' paths relative to the current folder
        try:
            otter_generate(tests_dir=str(tests), output_path=str(out_zip), no_config=True, no_requirements=True,
                           no_environment=True, files=files)
        finally:
            os.chdir(here)
    return out_zip


def otter_verdict(exercise_id: str, k: int, folder: "str | Path" = ".") -> str:
    """The status of part ``k`` (from 1) of ``exercise_id`` in the one notebook of ``folder`` (otter's
    submission folder), read as text and checked against the student's variant from
    ``mfm_manifest.json`` next to it."""
    folder = Path(folder)
    manifest_path = next(iter(folder.rglob("mfm_manifest.json")), None)
    notebooks = [p for p in folder.glob("*.ipynb")]
    if manifest_path is None or len(notebooks) != 1:
        return "error: expected one notebook and mfm_manifest.json in the submission folder"
    manifest = json.loads(manifest_path.read_text(encoding="utf-8"))
    if manifest.get("banks"):  # course exercises: their files came in the autograder's bank/
        from .inputs import register_manifest_banks

        register_manifest_banks(manifest_path.parent, manifest)
    nb = read_notebook(notebooks[0])
    info = manifest["students"].get(nb.student or "")
    if info is None:
        return f"error: the notebook records student {nb.student!r}, who has no sheet in this assignment"
    part = info["parts"][exercise_id][k - 1]
    choice = choose_answers(nb, info["parts"])[0][(exercise_id, part)]
    if choice.text is None:
        return "invalid" if choice.error else "missing"
    return exercise(exercise_id, int(info["variants"][exercise_id])).check(choice.text, part).status
