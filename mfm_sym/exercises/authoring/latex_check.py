"""Is the math of a Markdown text valid for the book's MathJax?  A static check: ``$``/``$$``
delimiters paired, braces balanced, ``\\begin``/``\\end`` and ``\\left``/``\\right`` matched, and
every command one MathJax defines (the names read from the package's vendored MathJax, else a
built-in list).  It never runs MathJax, so it is fast enough for every variant of a bank.
"""

from __future__ import annotations

import re
from functools import lru_cache

__all__ = ["math_segments", "latex_problems", "known_commands"]

_FALLBACK = """frac dfrac tfrac sqrt dot ddot tilde hat bar vec mathbf mathrm mathit mathcal mathbb boldsymbol text
textbf textit operatorname left right begin end quad qquad cdot times cdots ldots dots vdots ddots sin cos tan
cot sec csc arcsin arccos arctan sinh cosh tanh exp log ln det min max lim sum prod int partial nabla infty
alpha beta gamma delta epsilon varepsilon zeta eta theta vartheta iota kappa lambda mu nu xi pi rho sigma tau
upsilon phi varphi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma Phi Psi Omega to rightarrow leftarrow
Rightarrow Leftrightarrow mapsto le leq ge geq ne neq approx equiv sim in notin subset cup cap pm mp lbrace
rbrace langle rangle lvert rvert lVert rVert big Big bigg Bigg bigl bigr Bigl Bigr displaystyle textstyle
overline underline overbrace underbrace mathsf mathtt top perp circ ast star prime emptyset forall exists
matrix pmatrix bmatrix Bmatrix vmatrix Vmatrix smallmatrix cases aligned align gathered array split hline
mbox hspace vspace phantom color boxed tag label ref eqref not colon dagger""".split()

_ENVIRONMENTS = {"matrix", "pmatrix", "bmatrix", "Bmatrix", "vmatrix", "Vmatrix", "smallmatrix", "cases",
                 "aligned", "align", "align*", "gathered", "gather", "gather*", "array", "split", "equation",
                 "equation*", "alignat", "alignat*", "multline", "multline*", "subarray", "CD"}


@lru_cache(maxsize=1)
def known_commands() -> frozenset[str]:
    """Command names MathJax knows: read from the package's vendored MathJax (:mod:`mfm_sym.assets`)."""
    from ...assets import MATHJAX

    js = MATHJAX / "tex-chtml-full.js"
    names = set(_FALLBACK)
    if js.is_file():
        names |= set(re.findall(r"[{,]\s*\"?([A-Za-z]+)\"?\s*:", js.read_text(encoding="utf-8", errors="replace")))
    return frozenset(names)


def math_segments(markdown: str) -> tuple[list[tuple[int, str]], list[str]]:
    """The math of ``markdown`` as (offset, LaTeX) pairs, and problems with its delimiters.
    Code spans and fenced blocks are skipped; ``\\$`` is a dollar sign."""
    text = re.sub(r"```.*?```", lambda m: " " * len(m.group()), markdown, flags=re.S)
    text = re.sub(r"`[^`\n]*`", lambda m: " " * len(m.group()), text)
    segments, problems = [], []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("\\$", i):
            i += 2
            continue
        if text[i] == "$":
            delim = "$$" if text.startswith("$$", i) else "$"
            start = i + len(delim)
            j = start
            while j < n and not (text.startswith(delim, j) and text[j - 1] != "\\"):
                j += 1
            if j >= n:
                problems.append(f"a math formula opened with {delim} at character {i + 1} is never closed")
                break
            segments.append((start, text[start:j]))
            i = j + len(delim)
            continue
        i += 1
    return segments, problems


def latex_problems(markdown: str) -> list[str]:
    """What would stop the book's MathJax from rendering the math of ``markdown`` ([] when none)."""
    segments, problems = math_segments(markdown)
    known = known_commands()
    for offset, tex in segments:
        where = f"in ${tex.strip()[:40]}$"
        depth = 0
        for ch_i, ch in enumerate(tex):
            if ch in "{}" and ch_i > 0 and tex[ch_i - 1] == "\\":
                continue
            depth += {"{": 1, "}": -1}.get(ch, 0)
            if depth < 0:
                problems.append(f"{where}: a '}}' closes no '{{'")
                break
        if depth > 0:
            problems.append(f"{where}: {depth} '{{' never closed")
        envs = re.findall(r"\\(begin|end)\s*\{([^}]*)\}", tex)
        stack = []
        for kind, name in envs:
            if kind == "begin":
                if name not in _ENVIRONMENTS:
                    problems.append(f"{where}: unknown environment {{{name}}}")
                stack.append(name)
            elif not stack or stack.pop() != name:
                problems.append(f"{where}: \\end{{{name}}} does not close the last \\begin")
        if stack:
            problems.append(f"{where}: \\begin{{{stack[-1]}}} is never ended")
        lefts = len(re.findall(r"\\left(?![A-Za-z])", tex))
        rights = len(re.findall(r"\\right(?![A-Za-z])", tex))
        if lefts != rights:
            problems.append(f"{where}: {lefts} \\left but {rights} \\right")
        for cmd in re.findall(r"\\([A-Za-z]+)", tex):
            if cmd not in known:
                problems.append(f"{where}: MathJax does not know \\{cmd}")
    return problems
