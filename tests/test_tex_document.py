"""The ``.tex`` document of a derivation (``mfm derive MODEL --tex F``) compiles with pdflatex and
nothing in it runs past the right margin: long entries of M* and N* q̇ are broken like the book's
displays (aligned sums, "where" lists, entry by entry)."""

import re
import subprocess

import pytest

from mfm_sym import derive, external_tools, models

#: an overfull line this much wider than the text is a rounding of TeX's, not a cut equation (pt)
TOLERANCE_PT = 3.0

pytestmark = pytest.mark.skipif(external_tools.find("pdflatex") is None,
                                reason="pdflatex is not installed (Debian texlive-latex-base)")


def _pdflatex(folder):
    """pdflatex on folder/d.tex, started in the background, reading and writing nothing in the home folder."""
    return subprocess.Popen(external_tools.command("pdflatex", "d.tex"), cwd=folder, env=external_tools.environment(),
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def test_every_ready_model_tex_compiles_without_overfull_lines(tmp_path):
    """Each document is compiled while the next model is derived (two processes at a time)."""
    running = {}
    for name in models.READY_MODELS:
        folder = tmp_path / name
        folder.mkdir()
        (folder / "d.tex").write_text(derive(models.ready_model(name)).derivation.to_tex_document())
        running[name] = _pdflatex(folder)
    problems = {}
    for name, proc in running.items():
        out, _ = proc.communicate(timeout=300)
        log = (tmp_path / name / "d.log").read_text(errors="replace")
        overfull = [float(w) for w in re.findall(r"Overfull \\hbox \((\d+(?:\.\d+)?)pt too wide\)", log)]
        pages = re.search(r"Output written on d\.pdf \((\d+) pages?", log)
        if proc.returncode != 0 or pages is None:
            problems[name] = out[-1500:]
        elif max(overfull, default=0.0) > TOLERANCE_PT:
            problems[name] = f"{len(overfull)} overfull lines, the widest {max(overfull):.0f} pt too wide"
    assert problems == {}


def test_tex_document_breaks_long_entries_over_aligned_lines():
    """The ship–crane's velocity term is listed entry by entry over aligned rows, not scaled or cut."""
    tex = derive(models.ship_crane()).derivation.to_tex_document()
    velocity = tex[tex.index("Velocity term"):tex.index("Equations of motion")]
    assert "\\begin{align*}" in velocity and "\\resizebox" not in velocity and "multline" not in velocity
    assert "([N^{*}]\\{\\dot{q}\\}\\right)_{7} &=" in velocity and "&\\quad + " in velocity
    assert "\\text{where}" in tex
