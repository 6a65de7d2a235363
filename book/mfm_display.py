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

import numpy as np
import sympy as sp
from sympy.core.function import AppliedUndef

from mfm_sym.model import t as T
from mfm_sym.printing import NotationPrinter

__all__ = ["dot_latex", "show", "equation", "draw_frame", "draw_vector", "inline_math", "show_step",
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


def equation(lhs: str, *rhs) -> str:
    """LaTeX ``lhs = rhs[0] = rhs[1] …``; each rhs is a sympy object or a LaTeX string."""
    parts = [lhs] + [r if isinstance(r, str) else dot_latex(r) for r in rhs]
    return " = ".join(parts)


def show(lhs: str, *rhs) -> None:
    """Display ``lhs = rhs …`` as typeset math in the notebook (see :func:`equation`)."""
    from IPython.display import Math, display

    display(Math(equation(lhs, *rhs)))


def inline_math(text: str) -> str:
    """Text with ``$...$`` math as HTML, the math marked for MathJax."""
    parts = html.escape(text).split("$")
    return "".join(part if i % 2 == 0 else rf'<span class="math notranslate nohighlight">\({part}\)</span>'
                   for i, part in enumerate(parts))


def show_step(step) -> None:
    """Display one derivation step: title, thesis equation, explanation and equation."""
    from IPython.display import HTML, Math, display

    eq = f" (thesis Eq. {step.eq})" if step.eq else ""
    display(HTML(f"<p><b>{html.escape(step.title)}</b>{eq}. {inline_math(step.explanation)}</p>"))
    display(Math(step.latex))


def show_eq(lhs: str, expr, names: dict | None = None) -> None:
    """Display ``lhs = expr`` with the symbols in the thesis's notation (``names`` override it)."""
    from IPython.display import Math, display

    display(Math(f"{lhs} = {dot_latex(expr, symbol_names=names or {})}"))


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
