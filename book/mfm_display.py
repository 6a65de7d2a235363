"""Display helpers for the book's chapters: thesis-notation LaTeX and 2D frame drawings.

Every equation in the book is printed from a sympy object built with mfm_sym; this module only
changes how it looks, to match the thesis: θ(t) prints as θ and dθ/dt as θ̇ (so E, Ė and Ω read
as in Eq. 6–13), and a column matrix is set in braces {·}, a matrix in brackets [·].

>>> import sympy as sp
>>> from mfm_sym.model import t
>>> theta = sp.Function("theta")(t)
>>> dot_latex(sp.cos(theta) * theta.diff(t))
'\\\\cos{\\\\left(\\\\theta \\\\right)} \\\\dot{\\\\theta}'
>>> dot_latex(theta.diff(t, 2))
'\\\\ddot{\\\\theta}'
>>> dot_latex(sp.Matrix([1, theta]))
'\\\\left\\\\{\\\\begin{matrix}1\\\\\\\\\\\\theta\\\\end{matrix}\\\\right\\\\}'
"""

from __future__ import annotations

import html

from import_costs import skip_unused_optional_imports

skip_unused_optional_imports()  # for the chapters that glue values (myst_nb.glue imports nbformat)

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from mfm_sym.model import t as T
from mfm_sym import printing
from mfm_sym.printing import NotationPrinter

__all__ = ["dot_latex", "show", "equation", "equation_blocks", "draw_frame", "draw_vector", "tidy", "inline_math", "show_step",
           "show_model", "show_eq", "html_table", "show_table"]

_DOTS = {1: r"\dot", 2: r"\ddot", 3: r"\dddot"}


class _DotPrinter(NotationPrinter):
    """The thesis-notation printer of mfm_sym, writing f(t) as f and its time derivatives with dots."""

    def _print_Function(self, expr, exp=None):
        if isinstance(expr, AppliedUndef) and expr.args == (T,):
            base = self._print(sp.Symbol(expr.func.__name__))
            return f"{base}^{{{exp}}}" if exp else base
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr):
        inner = expr.expr
        order = sum(n for v, n in expr.variable_count)
        if (isinstance(inner, AppliedUndef) and inner.args == (T,)
                and all(v == T for v, _ in expr.variable_count) and order in _DOTS):
            return f"{_DOTS[order]}{{{self._print(sp.Symbol(inner.func.__name__))}}}"
        return super()._print_Derivative(expr)

    def _print_MatrixBase(self, expr):
        out = super()._print_MatrixBase(expr)
        if expr.cols == 1 and expr.rows > 1 and out.startswith(r"\left[") and out.endswith(r"\right]"):
            out = r"\left\{" + out[len(r"\left["):-len(r"\right]")] + r"\right\}"
        return out


def dot_latex(expr, **settings) -> str:
    """LaTeX of ``expr`` (``sympy.latex`` settings allowed) with dots for time derivatives."""
    return _DotPrinter(settings).doprint(expr)


def _as_symbols(expr):
    """f(t) → the symbol f and its time derivatives → f_dot, f_ddot, named as mfm_sym names them."""
    if not isinstance(expr, (sp.Basic, sp.MatrixBase)):
        return expr
    reps = {}
    for d in expr.atoms(sp.Derivative):
        order = sum(n for _, n in d.variable_count)
        if isinstance(d.expr, AppliedUndef) and d.expr.args == (T,) and order <= 2 \
                and all(v == T for v, _ in d.variable_count):
            reps[d] = sp.Symbol(d.expr.func.__name__ + ("_dot", "_ddot")[order - 1])
    for f in expr.atoms(AppliedUndef):
        if f.args == (T,):
            reps[f] = sp.Symbol(f.func.__name__)
    return expr.xreplace(reps) if reps else expr


def equation_blocks(lhs: str, *rhs, names: dict | None = None) -> list[str]:
    """LaTeX blocks of ``lhs = rhs[0] = rhs[1] …`` that fit the text column.

    Each rhs is a sympy object or a LaTeX string; the last sympy object is printed by
    :func:`mfm_sym.printing.display_blocks` (broken over lines, long matrices entry by entry,
    repeated parts named, a zero difference as ``= 0 ✓``).
    """
    parts = [lhs] + [r if isinstance(r, str) else dot_latex(r, symbol_names=names or {}) for r in rhs]
    if not rhs or isinstance(rhs[-1], str):
        return [" = ".join(parts)]
    prefix = " = ".join(parts[:-1])
    if len(parts) > 2 and printing.tex_width(prefix) > printing.COLUMN_EM / 2:
        # a long chain: its middle members on their own lines, then the result
        chain = [f"{parts[0]} &= {parts[1]}"] + [f"&= {p}" for p in parts[2:-1]]
        return printing.aligned_blocks(chain) + printing.display_blocks(lhs, _as_symbols(rhs[-1]), names)
    return printing.display_blocks(prefix, _as_symbols(rhs[-1]), names)


def equation(lhs: str, *rhs) -> str:
    """LaTeX ``lhs = rhs[0] = rhs[1] …`` (see :func:`equation_blocks`), as one string."""
    blocks = equation_blocks(lhs, *rhs)
    return blocks[0] if len(blocks) == 1 else "\\begin{gathered}" + " \\\\[4pt] ".join(blocks) + "\\end{gathered}"


def show(lhs: str, *rhs, names: dict | None = None) -> None:
    """Display ``lhs = rhs …`` as typeset math that fits the column (see :func:`equation_blocks`)."""
    from IPython.display import Math, display

    for block in equation_blocks(lhs, *rhs, names=names):
        display(Math(block))


def tidy(expr, angles):
    """For display only: expand, then write sin(q)**2 as 1 - cos(q)**2 for each angle q."""
    def one(e):
        e = sp.expand(e)
        for q in angles:
            sin_q = sp.sin(q)
            e = sp.expand(e.replace(
                lambda x: x.is_Pow and x.base == sin_q and x.exp.is_Integer and x.exp >= 2,
                lambda x: sin_q ** (x.exp % 2) * (1 - sp.cos(q) ** 2) ** (x.exp // 2)))
        return sp.factor_terms(e)
    return expr.applyfunc(one) if isinstance(expr, sp.MatrixBase) else one(expr)


def inline_math(text: str) -> str:
    """Text with ``$...$`` math as HTML, the math marked for MathJax."""
    parts = html.escape(text).split("$")
    return "".join(part if i % 2 == 0 else rf'<span class="math notranslate nohighlight">\({part}\)</span>'
                   for i, part in enumerate(parts))


def show_step(step) -> None:
    """Display one derivation step: title, thesis equation, explanation and its readable result."""
    from IPython.display import HTML, Math, display

    eq = f" (thesis Eq. {step.eq})" if step.eq else ""
    display(HTML(f"<p><b>{html.escape(step.title)}</b>{eq}. {inline_math(step.explanation)}</p>"))
    for block in step.blocks:
        display(Math(block))


def show_eq(lhs: str, expr, names: dict | None = None) -> None:
    """Display ``lhs = expr`` in the thesis's notation (``names`` override it), fitting the column."""
    show(lhs, expr, names=names)


def show_model(dm) -> None:
    """A table of the bodies of a derived model and its essential velocities."""
    from IPython.display import Math, display

    display(html_table(["α", "body", "parent", "joint"],
                       [(b.index, b.name, b.parent or "inertial", type(b.joint).__name__) for b in dm.model.bodies],
                       caption=f"<b>{html.escape(dm.model.name)}</b>: {html.escape(dm.model.description)}"))
    display(Math(r"\{\dot q\}^T = " + dm.latex(dm.kinematics.qdot.T)))


def html_table(header, rows, caption: str = ""):
    """An HTML table; text cells (and headers) may hold ``$...$`` math, ``HTML(...)`` cells are kept as they are."""
    from IPython.display import HTML

    def cell(c) -> str:
        return c.data if isinstance(c, HTML) else inline_math(str(c))

    head = "".join(f"<th>{cell(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{cell(c)}</td>" for c in row) + "</tr>" for row in rows)
    intro = f"<p>{caption}</p>" if caption else ""
    return HTML(f"{intro}<div class='mfm-table'><table class='table'><tr>{head}</tr>{body}</table></div>")


def show_table(header, rows) -> None:
    """Display :func:`html_table`."""
    from IPython.display import display

    display(html_table(header, rows))


def draw_vector(ax, tail, head, color="k", label: str | None = None, **kw) -> None:
    """Draw an arrow from ``tail`` to ``head`` (2D points) with an optional LaTeX label."""
    tail = np.asarray(tail, dtype=float)
    head = np.asarray(head, dtype=float)
    ax.annotate("", xy=head, xytext=tail,
                arrowprops=dict(arrowstyle="-|>", color=color, lw=kw.pop("lw", 1.8), shrinkA=0, shrinkB=0))
    if label:
        mid = tail + 0.55 * (head - tail)
        ax.annotate(label, mid, textcoords="offset points", xytext=kw.pop("offset", (6, 6)), color=color)


def draw_frame(ax, E, name: str, color: str = "C0", length: float = 1.0) -> None:
    """Draw the 2D frame of a 3×3 frame connection matrix E = [[R, x], [0ᵀ, 1]] (Eq. 6).

    The arrows are the basis vectors e_1, e_2 of the frame (the columns of R) placed at its
    origin x; ``name`` is the superscript, e.g. ``"I"`` or ``"(1)"``.
    """
    E = np.asarray(sp.Matrix(E).evalf() if isinstance(E, sp.MatrixBase) else E, dtype=float)
    if E.shape != (3, 3):
        raise ValueError(f"draw_frame needs a 3x3 frame connection matrix, got shape {E.shape}")
    origin, R = E[:2, 2], E[:2, :2]
    for k in range(2):
        head = origin + length * R[:, k]
        draw_vector(ax, origin, head, color=color)
        ax.annotate(rf"$\mathbf{{e}}_{k + 1}^{{{name}}}$", head, color=color,
                    textcoords="offset points", xytext=(4, 4))
    ax.plot(*origin, "o", color=color, ms=4)
