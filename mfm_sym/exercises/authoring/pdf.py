"""Printable sheets: one PDF per student (name, id, numbered parts, answer boxes) and one key PDF.

The sheets are LaTeX written from each student's variants (the statement's Markdown turned into
LaTeX, its math kept as written) and typeset by ``pdflatex`` in a temporary folder, with ``HOME``
and ``TEXMFVAR`` pointing into it, so nothing is read from or written to the user's home.
Grading typed answers is unchanged; the PDFs are for exams and tutorials on paper.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import tempfile
from pathlib import Path

from ... import external_tools

__all__ = ["write_pdfs", "sheet_latex", "key_latex", "markdown_to_latex", "run_pdflatex", "PDFError"]


class PDFError(RuntimeError):
    """pdflatex is missing or failed (the message gives its first error)."""


_PREAMBLE = r"""\documentclass[11pt]{article}
\usepackage[a4paper,margin=2cm]{geometry}
\usepackage[T1]{fontenc}
\usepackage{amsmath,amssymb}
\setcounter{MaxMatrixCols}{20}
\setlength{\parindent}{0pt}
\setlength{\parskip}{0.5em}
\pagestyle{plain}
"""

_UNICODE = {"θ": r"$\theta$", "φ": r"$\varphi$", "ψ": r"$\psi$", "ω": r"$\omega$", "α": r"$\alpha$",
            "β": r"$\beta$", "γ": r"$\gamma$", "ξ": r"$\xi$", "τ": r"$\tau$", "Ω": r"$\Omega$", "π": r"$\pi$",
            "×": r"$\times$", "ᵀ": r"$^T$", "̇": "", "̈": "", "→": r"$\to$", "–": "--", "—": "---", "·": r"$\cdot$",
            "’": "'", "“": "``", "”": "''", "≥": r"$\geq$", "≤": r"$\leq$", "≠": r"$\neq$", "√": r"$\sqrt{}$",
            "²": r"$^2$", "³": r"$^3$", "°": r"$^\circ$"}
_SUBSCRIPTS = {chr(0x2080 + k): f"$_{k}$" for k in range(10)}
_ESCAPES = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "#": r"\#", "_": r"\_", "{": r"\{", "}": r"\}",
            "~": r"\textasciitilde{}", "^": r"\textasciicircum{}", "$": r"\$"}


def _text(s: str) -> str:
    """Plain text as LaTeX (special characters escaped, common Unicode as math)."""
    out = []
    for ch in s:
        if ch in _ESCAPES:
            out.append(_ESCAPES[ch])
        elif ch in _UNICODE:
            out.append(_UNICODE[ch])
        elif ch in _SUBSCRIPTS:
            out.append(_SUBSCRIPTS[ch])
        elif ord(ch) < 128 or ch.isalpha():
            out.append(ch if ord(ch) < 128 else "?")
        else:
            out.append("?")
    return "".join(out)


_INLINE = re.compile(r"\$\$(.+?)\$\$|\$([^$]+?)\$|`([^`]*)`|\*\*(.+?)\*\*|\*(\S(?:.*?\S)?)\*", re.S)


#: TeX primitives that read or write files or redefine the input: never passed on from a statement
_FORBIDDEN = re.compile(r"\\(input|include|InputIfFileExists|openin|openout|read|readline|write|immediate|"
                        r"newwrite|newread|catcode|def|edef|gdef|xdef|let|csname|expandafter|special|"
                        r"directlua|pdfprimitive|usepackage|documentclass|begin\s*\{\s*document)(?![A-Za-z])")


def _math(tex: str) -> str:
    bad = _FORBIDDEN.search(tex)
    if bad:
        raise PDFError(f"the math {tex.strip()[:60]!r} uses \\{bad.group(1)}, which a sheet does not typeset")
    return tex


def _inline(s: str) -> str:
    out, pos = [], 0
    for m in _INLINE.finditer(s):
        out.append(_text(s[pos:m.start()]))
        display, math, code, bold, emph = m.groups()
        if display is not None:
            out.append(f"\\[{_math(display)}\\]")
        elif math is not None:
            out.append(f"${_math(math)}$")
        elif code is not None:
            out.append(f"\\texttt{{{_text(code)}}}")
        elif bold is not None:
            out.append(f"\\textbf{{{_inline(bold)}}}")
        else:
            out.append(f"\\emph{{{_inline(emph)}}}")
        pos = m.end()
    out.append(_text(s[pos:]))
    return "".join(out)


def markdown_to_latex(markdown: str) -> str:
    """The Markdown of a statement (paragraphs, ``*`` lists, bold, emphasis, code, math) as LaTeX."""
    blocks = re.split(r"\n\s*\n", markdown.strip())
    out = []
    for block in blocks:
        lines = block.splitlines()
        if lines and all(re.match(r"^\s*[*-]\s+", ln) or ln.startswith("  ") for ln in lines):
            items, current = [], []
            for ln in lines:
                if re.match(r"^\s*[*-]\s+", ln):
                    if current:
                        items.append(" ".join(current))
                    current = [re.sub(r"^\s*[*-]\s+", "", ln)]
                else:
                    current.append(ln.strip())
            items.append(" ".join(current))
            out.append("\\begin{itemize}\n" + "\n".join(f"\\item {_inline(i)}" for i in items) + "\n\\end{itemize}")
        else:
            out.append(_inline(block))
    return "\n\n".join(out)


def _box(ex, part: str) -> str:
    key = ex.expected(part)
    rows = getattr(key, "rows", 1)
    height = max(4.0, 1.4 * rows + 2.0)
    return (f"\\noindent\\fbox{{\\parbox[t][{height:.1f}em][t]{{\\dimexpr\\linewidth-2\\fboxsep-2\\fboxrule}}"
            "{\\vspace{0.2em}}}\n")


def _who(student) -> str:
    return _text(student.name) if student.name else "\\rule{6cm}{0.4pt}"


def sheet_latex(title: str, student, variants) -> str:
    """The LaTeX of one student's sheet: name and id, the exercises, numbered parts, answer boxes."""
    out = [_PREAMBLE, "\\begin{document}", f"{{\\Large\\textbf{{{_text(title)}}}}}\\par",
           f"Name: {_who(student)} \\hfill Student id: \\texttt{{{_text(student.id)}}}\\par", "\\medskip"]
    for k, (item, ex) in enumerate(variants, 1):
        out += [f"\\section*{{Exercise {k}: {_text(ex.title)}}}",
                f"\\textit{{{_text(item.points_line(ex))}}}\\par", markdown_to_latex(ex.body)]
        for j, part in enumerate(ex.parts, 1):
            ask = ex.part(part).ask
            out += [f"\\textbf{{{k}.{j}}} ({_text(part)}) {markdown_to_latex(ask) if ask else ''}\\par", _box(ex, part)]
    out.append("\\end{document}")
    return "\n".join(out) + "\n"


def key_latex(title: str, printed) -> str:
    """The LaTeX of the answer key: every student's variants with the keys, one student per page."""
    out = [_PREAMBLE, "\\begin{document}"]
    for n, (student, variants) in enumerate(printed):
        if n:
            out.append("\\newpage")
        out += [f"{{\\Large\\textbf{{{_text(title)}: answer key}}}}\\par",
                f"Student: {_text(student.name or '')} \\hfill \\texttt{{{_text(student.id)}}}\\par"]
        for k, (item, ex) in enumerate(variants, 1):
            out += [f"\\subsection*{{Exercise {k}: {_text(ex.title)} (\\texttt{{{_text(ex.id)}}}, variant {ex.seed})}}"]
            for j, part in enumerate(ex.parts, 1):
                out += [f"\\textbf{{{k}.{j}}} ({_text(part)}):", "\\begin{align*}", _math(ex.answer_latex(part)),
                        "\\end{align*}"]
    out.append("\\end{document}")
    return "\n".join(out) + "\n"


def run_pdflatex(tex: str, out_pdf: Path, *, timeout: float = 120.0) -> Path:
    """Typeset ``tex`` into ``out_pdf`` with pdflatex in a temporary folder (its home and TeX folders
    are :mod:`mfm_sym.external_tools`' own, so nothing of the user's TeX set-up is read or written)."""
    if external_tools.find("pdflatex") is None:
        raise PDFError("pdflatex is not installed (a TeX Live package such as texlive-latex-base)")
    with tempfile.TemporaryDirectory(prefix="mfm-pdf-") as tmp:
        work = Path(tmp)
        (work / "sheet.tex").write_text(tex, encoding="utf-8")
        try:
            run = external_tools.run("pdflatex", ["-no-shell-escape", "sheet.tex"], cwd=work, timeout=timeout,
                                     stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired:
            raise PDFError(f"pdflatex took longer than {timeout:g} s for {out_pdf.name}") from None
        pdf = work / "sheet.pdf"
        if run.returncode != 0 or not pdf.is_file():
            log = run.stdout + run.stderr
            first = next((ln for ln in log.splitlines() if ln.startswith("!")), log.strip().splitlines()[-1:])
            raise PDFError(f"pdflatex failed for {out_pdf.name}: {first}")
        out_pdf.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(pdf, out_pdf)
    return out_pdf


def write_pdfs(title: str, printed, out_dir: "str | Path") -> list[Path]:
    """``out_dir/<student id>.pdf`` for every student and ``out_dir/key.pdf``; returns the paths."""
    from ..course.inputs import InstructorError

    out = Path(out_dir)
    files = []
    try:
        for student, variants in printed:
            files.append(run_pdflatex(sheet_latex(title, student, variants), out / f"{student.id}.pdf"))
        files.append(run_pdflatex(key_latex(title, printed), out / "key.pdf"))
    except PDFError as exc:
        raise InstructorError(str(exc)) from None
    return files
