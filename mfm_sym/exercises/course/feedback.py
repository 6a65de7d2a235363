"""One feedback file per student and assignment, in Markdown and HTML, from the gradebook:
the total, then per part the answer graded (as typed and as mathematics), where it came from,
the verdict with its feedback, and a manual override with its reason.  With ``with_key`` the
expected answer is shown too.

Layout::

    feedback/<assignment>/<student id>.md
    feedback/<assignment>/<student id>.html   (math by MathJax from ../mathjax/, a copy of the
    feedback/mathjax/                           book's vendored MathJax: nothing from a CDN)

Everything the student typed is escaped in the HTML and fenced in the Markdown; the
mathematics of an answer is the LaTeX of what the safe parser read, never the raw text.
"""

from __future__ import annotations

import html
import re
import shutil
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from ..bank import exercise
from .gradebook import Gradebook
from .inputs import InstructorError
from .sheets import page_html, vendored_mathjax

__all__ = ["write_feedback", "FeedbackFiles"]


@dataclass
class FeedbackFiles:
    markdown: list[Path]
    html: list[Path]
    mathjax: bool


def _answer_latex(ex_id: str, seed: int, text: "str | None") -> "str | None":
    if not text:
        return None

    from ..safe_parse import AnswerError, parse_answer

    try:
        ex = exercise(ex_id, seed)
        return ex.latex(parse_answer(text, ex.vocabulary))
    except (AnswerError, ValueError, ArithmeticError, RecursionError):
        return None


def _fence(text: str) -> str:
    ticks = max([len(m) for m in re.findall(r"`+", text)] + [2]) + 1
    return f"{'`' * ticks}\n{text}\n{'`' * ticks}"


def _parts(gb: Gradebook, assignment: str, student: str, with_key: bool) -> list[dict]:
    out = []
    for r in gb.rows(assignment, student):
        item = dict(r)
        item["latex"] = _answer_latex(r["exercise"], r["variant"], r["answer"])
        if with_key:

            item["key"] = exercise(r["exercise"], r["variant"]).answer_latex(r["part"])
        out.append(item)
    return out


def _markdown(title: str, who: str, total: dict, parts: list[dict], note: str) -> str:
    lines = [f"# {title}: feedback", "", f"Student: **{who}**", "",
             f"Total: **{total['points']:g} / {total['max_points']:g}**", ""]
    if note:
        lines += ["Submission: " + note.replace("\n", "; "), ""]
    current = None
    for p in parts:
        if p["exercise"] != current:
            current = p["exercise"]
            lines += [f"## {exercise(current, p['variant']).title}", ""]
        lines += [f"### Part {p['part']}: {p['points']:g} / {p['max_points']:g} ({p['status']})", ""]
        if p["answer"]:
            lines += [f"Your answer, from {p['answer_from']}:", "", _fence(p["answer"]), ""]
            if p["latex"]:
                lines += [f"$$\n{p['latex']}\n$$", ""]
        if p["feedback"]:
            lines += [_fence(p["feedback"]), ""]
        if p["note"]:
            lines += [f"Note: {p['note']}", ""]
        if p["override_points"] is not None:
            lines += [f"Points set by the instructor: {p['override_points']:g} ({p['override_reason']})", ""]
        if p.get("key"):
            lines += ["Expected:", "", f"$$\n{p['key']}\n$$", ""]
    return "\n".join(lines)


def _html(title: str, who: str, total: dict, parts: list[dict], note: str, mathjax: "str | None") -> str:
    e = html.escape
    body = [f"<h1>{e(title)}: feedback</h1>", f"<p>Student: <strong>{e(who)}</strong></p>",
            f"<p>Total: <strong>{total['points']:g} / {total['max_points']:g}</strong></p>"]
    if note:
        body.append(f"<p>Submission: {e(note)}</p>")
    current = None
    for p in parts:
        if p["exercise"] != current:
            current = p["exercise"]
            body.append(f"<h2>{e(exercise(current, p['variant']).title)}</h2>")
        body.append(f'<section class="part" data-status="{e(p["status"])}"><h3>Part {e(p["part"])}: '
                    f"{p['points']:g} / {p['max_points']:g} ({e(p['status'])})</h3>")
        if p["answer"]:
            body.append(f"<p>Your answer, from {e(p['answer_from'])}:</p><pre>{e(p['answer'])}</pre>")
            if p["latex"]:
                body.append(f'<div class="math">\\[{e(p["latex"])}\\]</div>')
        if p["feedback"]:
            body.append(f"<pre>{e(p['feedback'])}</pre>")
        if p["note"]:
            body.append(f"<p>Note: {e(p['note'])}</p>")
        if p["override_points"] is not None:
            body.append(f"<p>Points set by the instructor: {p['override_points']:g} ({e(p['override_reason'])})</p>")
        if p.get("key"):
            body.append(f'<p>Expected:</p><div class="math">\\[{e(p["key"])}\\]</div>')
        body.append("</section>")
    return page_html(f"{title}: feedback", "\n".join(body), mathjax)


def write_feedback(gb: Gradebook, assignment: str, out_dir: "str | Path", *,
                   students: "Sequence[str] | None" = None, with_key: bool = False) -> FeedbackFiles:
    """Write ``<out_dir>/<assignment>/<id>.md`` and ``.html`` for each student (all by default)."""
    out = Path(out_dir)
    folder = out / assignment
    folder.mkdir(parents=True, exist_ok=True)
    source = vendored_mathjax()
    if source is not None and not (out / "mathjax" / "tex-chtml-full.js").is_file():
        shutil.copytree(source, out / "mathjax", dirs_exist_ok=True)
    mathjax = "../mathjax/tex-chtml-full.js" if source is not None else None
    title = gb.title(assignment)
    manifest = gb.manifest(assignment)
    if manifest.get("banks"):  # course exercises: read from the assignment's copy of their files
        from .inputs import register_manifest_banks

        register_manifest_banks(gb.folder(assignment), manifest)
    totals = {t["student_id"]: t for t in gb.totals(assignment)}
    files = FeedbackFiles([], [], source is not None)
    unknown = [s for s in (students or []) if s not in totals]
    if unknown:
        raise InstructorError(f"{assignment}: no student {', '.join(map(repr, unknown))} in this assignment")
    for sid in (students or list(totals)):
        total = totals[sid]
        who = f"{total['name']} ({sid})" if total["name"] else sid
        parts = _parts(gb, assignment, sid, with_key)
        note = total["note"] or ""
        md, page = folder / f"{sid}.md", folder / f"{sid}.html"
        md.write_text(_markdown(title, who, total, parts, note), encoding="utf-8")
        page.write_text(_html(title, who, total, parts, note, mathjax), encoding="utf-8")
        files.markdown.append(md)
        files.html.append(page)
    return files
