"""Generate an assignment: one variant per student, the student sheets (notebook, Markdown,
HTML), the answer keys and the manifest that grading needs.

:func:`generate` writes, under the output folder::

    manifest.json          the set, the seed, every student's variant seeds and parts (keep it)
    students/<id>.ipynb    the sheet to hand out (answer cells, a syntax self-check cell)
    students/<id>.md       the same sheet as Markdown
    students/<id>.html     the same sheet as a web page (math by the vendored MathJax in ../mathjax/)
    keys/<id>.md           the answer key (LaTeX and the typed answer)
    keys/<id>.ipynb        the sheet filled in with the key: a dry run of grading gives full marks
    mathjax/               a copy of the vendored MathJax (mfm_sym/assets.py) (nothing is loaded from a CDN)
    bank/                  copies of the course banks used (grading reads these)
    pdf/<id>.pdf, key.pdf  with ``pdf=True``: printable sheets and the key (pdflatex)

A student's variant of an exercise is :func:`~mfm_sym.exercises.bank.variant_seed` of (seed,
student id, exercise id), a SHA-256, so generating again gives the same files.  The sheets show no
variant seed.

Answer cells are Markdown cells tagged ``mfm-answer:<exercise id>:<part>`` holding a fenced
block, so that ``m*g*l`` shows as typed (not as italics); they carry nbgrader metadata
(``solution`` + ``grade`` cells whose ``grade_id`` is ``answer_<exercise>_<k>``, the k-th part, so
the ids are the same for every variant).  The other cells are read-only in Jupyter and carry no
nbgrader metadata (each student's prompt is their own variant).  The last cell runs
:func:`~mfm_sym.exercises.course.selfcheck.check_my_answers`: it parses each saved answer and
reports notation errors with their position, never whether an answer is right.
"""

from __future__ import annotations

import json
import shutil
from dataclasses import dataclass, field
from pathlib import Path

from ..bank import exercise, variant_seed
from .inputs import MANIFEST_FORMAT, InstructorError, SetItem, Student, read_roster, read_set
from .submissions import ANSWER_TAG, PLACEHOLDER

__all__ = ["generate", "GenerationResult", "answer_tag", "grade_id", "vendored_mathjax", "SELF_CHECK_SOURCE",
           "fill_sheet"]

_INSTRUCTIONS = (
    "Type each answer inside the grey box of the cell below its part, replacing `YOUR ANSWER HERE`, in the "
    "syntax the exercise describes (for example `m*g*l*sin(theta)` or `[[a, b], [c, d]]`). Leave the cells' "
    "tags alone: they tell the grader which part an answer belongs to. Answers are read as text and never "
    "run. Before you hand in, save the notebook and run the self-check cell at the end: it reports answers "
    "that cannot be read (not whether they are right)."
)

SELF_CHECK_SOURCE = (
    "# Self-check: save the notebook first (Ctrl-S). This reads your saved answers and reports notation\n"
    "# that cannot be read, with its position. It does not tell you whether an answer is right.\n"
    "from mfm_sym.exercises.course.selfcheck import check_my_answers\n"
    "check_my_answers({student!r})"
)


def answer_tag(exercise_id: str, part: str) -> str:
    return f"{ANSWER_TAG}:{exercise_id}:{part}"


def grade_id(exercise_id: str, k: int) -> str:
    """The nbgrader ``grade_id`` of the k-th part (from 1) of an exercise: the same in every variant."""
    return f"answer_{exercise_id.replace('.', '_')}_{k}"


def vendored_mathjax() -> "Path | None":
    """The package's vendored MathJax folder (:mod:`mfm_sym.assets`), or None when its files are missing."""
    from ...assets import mathjax_folder

    return mathjax_folder()


def _heading(title: str, student: Student) -> str:
    who = f"{student.name} ({student.id})" if student.name else student.id
    return f"# {title}\n\nStudent: **{who}**"


def _answer_block() -> str:
    return f"```\n{PLACEHOLDER}\n```"


def _sheet_markdown(title: str, student: Student, variants: list) -> str:
    out = [_heading(title, student), "", _INSTRUCTIONS, ""]
    for k, (item, ex) in enumerate(variants, 1):
        out += [f"## Exercise {k}: {ex.title}", "", item.points_line(ex), "", ex.statement, ""]
        for part in ex.parts:
            out += [f"**Answer {k}.{part}** ({part}):", "", _answer_block(), ""]
    return "\n".join(out)


def _key_markdown(title: str, student: Student, variants: list) -> str:

    out = [_heading(f"{title}: answer key", student), ""]
    for k, (item, ex) in enumerate(variants, 1):
        out += [f"## Exercise {k}: {ex.title} (`{ex.id}`, variant {ex.seed})", "", ex.statement, ""]
        for part in ex.parts:
            out += [f"**{part}**:", "", f"$$\n{ex.answer_latex(part)}\n$$", "", "```", ex.answer_text(part),
                    "```", ""]
    return "\n".join(out)


def page_html(title: str, body_html: str, mathjax_src: "str | None") -> str:
    """A complete HTML page; math (``\\(…\\)``, ``\\[…\\]``) is typeset by MathJax loaded from
    ``mathjax_src`` (a relative path to the vendored copy), or shown as LaTeX source without it."""
    import html

    script = (f'<script id="MathJax-script" async src="{html.escape(mathjax_src)}"></script>\n'
              if mathjax_src else "")
    return ('<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">\n'
            f"<title>{html.escape(title)}</title>\n{script}"
            "<style>body{max-width:50em;margin:2em auto;font-family:sans-serif;line-height:1.45}"
            "pre,code{background:#f4f4f4}pre{padding:.5em;white-space:pre-wrap;overflow-wrap:anywhere}"
            "div.math{overflow-x:auto}</style>\n"
            f"</head><body>\n{body_html}\n</body></html>\n")


def _sheet_html(title: str, student: Student, variants: list, mathjax_src: "str | None") -> str:
    import html

    from ..web import markdown_to_html

    who = f"{student.name} ({student.id})" if student.name else student.id
    body = [f"<h1>{html.escape(title)}</h1>", f"<p>Student: <strong>{html.escape(who)}</strong></p>",
            markdown_to_html(_INSTRUCTIONS)]
    for k, (item, ex) in enumerate(variants, 1):
        body += [f"<h2>Exercise {k}: {html.escape(ex.title)}</h2>",
                 f"<p>{html.escape(item.points_line(ex))}</p>", markdown_to_html(ex.statement)]
        body.append("<p>Answer in the notebook: " + ", ".join(f"<strong>{k}.{html.escape(p)}</strong>"
                                                              for p in ex.parts) + "</p>")
    return page_html(title, "\n".join(body), mathjax_src)


def _notebook(title: str, student: Student, variants: list, names: dict):
    import nbformat
    from nbformat import v4

    nb = v4.new_notebook()
    nb.metadata["mfm_exercises"] = {"format": MANIFEST_FORMAT, "title": title, "student": student.id,
                                    "parts": {ex.id: ex.parts for _, ex in variants}, "names": names}

    def locked(cell, gid: str):
        # Jupyter keeps these cells from being edited; they carry no nbgrader metadata, because each
        # student's prompt is their own variant (nbgrader would overwrite it with the source's)
        cell.metadata.update({"deletable": False, "editable": False, "mfm_cell": gid})
        return cell

    nb.cells.append(locked(v4.new_markdown_cell(_heading(title, student) + "\n\n" + _INSTRUCTIONS), "heading"))
    for k, (item, ex) in enumerate(variants, 1):
        slug = ex.id.replace(".", "_")
        nb.cells.append(locked(v4.new_markdown_cell(
            f"## Exercise {k}: {ex.title}\n\n{item.points_line(ex)}\n\n{ex.statement}"), f"prompt_{slug}"))
        for j, part in enumerate(ex.parts, 1):
            nb.cells.append(locked(v4.new_markdown_cell(
                f"**Answer {k}.{part}**: write your answer for part **{part}** in the box below."),
                f"label_{slug}_{j}"))
            cell = v4.new_markdown_cell(_answer_block())
            cell.metadata["tags"] = [answer_tag(ex.id, part)]
            cell.metadata["mfm_exercises"] = {"exercise": ex.id, "part": part}
            cell.metadata["nbgrader"] = {"grade": True, "solution": True, "locked": False, "schema_version": 3,
                                         "grade_id": grade_id(ex.id, j), "points": item.part_points(ex, part)}
            nb.cells.append(cell)
    nb.cells.append(locked(v4.new_code_cell(SELF_CHECK_SOURCE.format(student=student.id)), "self_check"))
    for k, cell in enumerate(nb.cells):  # stable ids: generating again gives the same files
        cell["id"] = f"mfm-{k:04d}"
    nbformat.validate(nb)
    return nb


@dataclass
class GenerationResult:
    """What :func:`generate` wrote."""

    out_dir: Path
    manifest: dict
    files: list[Path] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)


def _copy_mathjax(out: Path) -> "str | None":
    source = vendored_mathjax()
    if source is None:
        return None
    target = out / "mathjax"
    if not (target / "tex-chtml-full.js").is_file():
        shutil.copytree(source, target, dirs_exist_ok=True)
    return "../mathjax/tex-chtml-full.js"


def _copy_course_banks(assignment, out: Path, manifest: dict) -> None:
    """Copy the course banks the set uses into ``out/bank/`` (grading reads the copies, so a later
    edit of a course's file cannot change a variant handed out) and record each file's SHA-256."""
    from ..authoring.banks import bank_root, course_file

    roots: list[Path] = []
    for item in assignment.items:
        ef = course_file(item.exercise_id)
        if ef is None:
            continue
        manifest.setdefault("exercise_files", {})[item.exercise_id] = ef.sha256
        root = bank_root(item.exercise_id)
        if root not in roots:
            roots.append(root)
    skip = out.resolve()
    for k, root in enumerate(roots, 1):
        rel = f"bank/{k}-{root.name}"

        def ignore(folder, names, root=root):
            return [n for n in names if (Path(folder) / n).resolve() == skip
                    or ((Path(folder) / n).is_file() and Path(n).suffix.lower() not in (".toml", ".urdf"))]

        shutil.copytree(root, out / rel, ignore=ignore, dirs_exist_ok=True)
        manifest.setdefault("banks", []).append(rel)


def generate(set_path: "str | Path", roster_path: "str | Path", seed: int, out_dir: "str | Path", *,
             banks=(), pdf: bool = False) -> GenerationResult:
    """Write the sheets (notebook, Markdown, HTML) and the answer key of every student, and the manifest.

    ``banks`` are folders of course exercise files (the set file may list more with ``bank = [...]``);
    ``pdf`` also writes ``pdf/<id>.pdf`` per student and ``pdf/key.pdf`` (pdflatex)."""
    import nbformat

    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InstructorError(f"the seed must be a whole number >= 0, not {seed!r}")
    if banks:
        from ..authoring import AuthoringError, register_bank

        for folder in banks:
            try:
                register_bank(folder)
            except AuthoringError as exc:
                raise InstructorError(str(exc)) from None
    assignment = read_set(set_path)
    students = read_roster(roster_path)
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise InstructorError(f"{out}: exists and is not a folder")
    (out / "students").mkdir(parents=True, exist_ok=True)
    (out / "keys").mkdir(parents=True, exist_ok=True)
    manifest = {"format": MANIFEST_FORMAT, "name": out.resolve().name, "title": assignment.title, "seed": seed,
                "exercises": [{"id": i.exercise_id, "points": i.points} for i in assignment.items], "students": {}}
    result = GenerationResult(out, manifest)
    _copy_course_banks(assignment, out, manifest)
    mathjax = _copy_mathjax(out)
    if mathjax is None:
        result.notes.append("the package's vendored MathJax (mfm_sym/vendor/mathjax) was not found: the HTML sheets show "
                            "math as LaTeX source")
    printed = []
    for student in students:
        variants: list[tuple[SetItem, object]] = []
        seeds = {}
        for item in assignment.items:
            seeds[item.exercise_id] = variant_seed(seed, student.id, item.exercise_id)
            variants.append((item, exercise(item.exercise_id, seeds[item.exercise_id])))
        names = {ex.id: {"names": sorted(ex.vocabulary.symbols), "limits": ex.vocabulary.limits.as_dict()}
                 for _, ex in variants}
        for entry, (item, ex) in zip(manifest["exercises"], variants):  # parts weighed by the exercise
            if any(ex.part(p).points != 1 for p in ex.parts):
                entry["part_points"] = {p: float(ex.part(p).points) for p in ex.parts}
        manifest["students"][student.id] = {"name": student.name, "variants": seeds,
                                            "parts": {i.exercise_id: ex.parts for i, ex in variants}}
        base = out / "students" / student.id
        nbformat.write(_notebook(assignment.title, student, variants, names), str(base) + ".ipynb")
        Path(str(base) + ".md").write_text(_sheet_markdown(assignment.title, student, variants), encoding="utf-8")
        Path(str(base) + ".html").write_text(_sheet_html(assignment.title, student, variants, mathjax),
                                             encoding="utf-8")
        key_path = out / "keys" / f"{student.id}.md"
        key_path.write_text(_key_markdown(assignment.title, student, variants), encoding="utf-8")
        key_nb = fill_sheet(str(base) + ".ipynb", {(ex.id, p): ex.answer_text(p) for _, ex in variants
                                                   for p in ex.parts}, out / "keys" / f"{student.id}.ipynb")
        result.files += [Path(str(base) + s) for s in (".ipynb", ".md", ".html")] + [key_path, key_nb]
        printed.append((student, variants))
    if pdf:
        from ..authoring.pdf import write_pdfs

        result.files += write_pdfs(assignment.title, printed, out / "pdf")
    manifest_path = out / "manifest.json"
    manifest_path.write_text(json.dumps(manifest, indent=1, sort_keys=True), encoding="utf-8")
    result.files.append(manifest_path)
    return result


def fill_sheet(sheet: "str | Path", answers: dict, out: "str | Path", extra_code_cells=(), fence: bool = True) -> Path:
    """Write ``out``: the sheet ``sheet`` with ``answers`` ({(exercise id, part): text}) typed into
    its answer cells as a student would (inside the fenced block unless ``fence`` is false), and
    code cells ``extra_code_cells`` appended: a reference submission to try the grading on."""
    import nbformat

    from .submissions import answer_tag_of

    nb = nbformat.read(str(sheet), as_version=4)
    for cell in nb.cells:
        key = answer_tag_of(cell.metadata)
        if key in answers:
            cell.source = f"```\n{answers[key]}\n```" if fence else answers[key]
    for source in extra_code_cells:
        nb.cells.append(nbformat.v4.new_code_cell(source))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    nbformat.write(nb, str(out))
    return out
