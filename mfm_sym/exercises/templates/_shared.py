"""Small helpers shared by the templates: LaTeX of vectors, symbols of a model, prompts."""

from __future__ import annotations

import sympy as sp

from ...model import Model
from ...printing import NotationPrinter
from ..bank import SymbolInfo, info

_GREEK = {"theta": "θ", "phi": "φ", "xi": "ξ", "psi": "ψ", "omega": "ω", "alpha": "α", "beta": "β", "tau": "τ"}


def tex(expr) -> str:
    """LaTeX of a sympy object in the thesis notation (mfm_sym.printing), matrices with brackets."""
    return NotationPrinter({"mat_delim": "["}).doprint(expr)


def vec(*components) -> str:
    """LaTeX of a column vector written as a transposed row: (a, b, c)ᵀ."""
    return "(" + ",\\ ".join(tex(sp.sympify(c)) for c in components) + ")^T"


def pretty(name: str) -> str:
    """A short Unicode rendering of a symbol name for the list of names (θ1, θ̇1, …)."""
    base, dot = (name[:-4], True) if name.endswith("_dot") else (name, False)
    head = base.rstrip("0123456789_")
    tail = base[len(head):].strip("_")
    text = _GREEK.get(head, head)
    if dot:
        text += "\u0307"
    return text + tail


def aliases_of(name: str) -> tuple[str, ...]:
    """Other spellings of a model's symbol name: ``theta1`` → ``theta_1``; ``theta1_dot`` →
    ``theta_1_dot``, ``theta_dot_1`` (what θ̇₁ reads as)."""
    dot = name.endswith("_dot")
    base = name[:-4] if dot else name
    head = base.rstrip("0123456789")
    digits = base[len(head):]
    if not digits or not head or head.endswith("_"):
        return ()
    if dot:
        return (f"{head}_{digits}_dot", f"{head}_dot_{digits}")
    return (f"{head}_{digits}",)


def coordinate_info(model: Model, meanings: dict[str, str] | None = None) -> list[SymbolInfo]:
    """SymbolInfo for every joint coordinate and speed of ``model``."""
    meanings = meanings or {}
    out = []
    for q in model.coordinates:
        out.append(info(q.name, meanings.get(q.name, f"the joint angle {pretty(q.name)}"), aliases=aliases_of(q.name)))
    for u in model.speeds:
        out.append(info(u.name, meanings.get(u.name, f"its rate {pretty(u.name)}"), aliases=aliases_of(u.name)))
    return out


def parameter_info(names_and_meanings: dict[str, str], positive: bool = True) -> list[SymbolInfo]:
    """SymbolInfo for parameters (positive by default: drawn in [0.5, 2] by the checker)."""
    return [info(n, m, positive=positive) for n, m in names_and_meanings.items()]


def without_duplicates(infos: list[SymbolInfo]) -> list[SymbolInfo]:
    seen, out = set(), []
    for i in infos:
        if i.name not in seen:
            seen.add(i.name)
            out.append(i)
    return out


def rotation_free(expr, R: sp.Matrix, n_checks: int = 2):
    """``expr`` with the rotation-matrix symbols ``R`` set to the identity, after checking at random
    rotations that it does not depend on R on SO(3) (it depends on R only through RᵀR = I).

    Expressions such as BᵀMB of a body on a spherical joint contain products of the entries R_ij
    that cancel only because R is orthogonal; the key is shorter without them.  (Where the entries
    are declared with ``bank.rotation_entries`` the checker samples them on SO(3), so an answer
    that keeps them is accepted too.)
    """
    import numpy as np

    from ...lie.numeric import exp_so3

    symbols = list(R)
    at_identity = (sp.ImmutableMatrix(expr) if isinstance(expr, sp.MatrixBase) else expr).xreplace(
        {s: int(i == j) for (i, j), s in zip([(i, j) for i in range(3) for j in range(3)], symbols)})
    rng = np.random.default_rng(12345)
    others = sorted((sp.ImmutableMatrix([expr]) if not isinstance(expr, sp.MatrixBase) else sp.ImmutableMatrix(expr))
                    .free_symbols - set(symbols), key=str)
    f = sp.lambdify(symbols + others, expr, "numpy")
    g = sp.lambdify(others, at_identity, "numpy")
    for _ in range(n_checks):
        Rn = exp_so3(rng.normal(size=3))
        vals = list(rng.uniform(0.5, 2.0, len(others)))
        a, b = np.asarray(f(*Rn.ravel(), *vals), dtype=float), np.asarray(g(*vals), dtype=float)
        if not np.allclose(a, b, rtol=1e-9, atol=1e-9 * max(1.0, float(np.abs(b).max()))):
            raise ValueError("rotation_free: the expression depends on R on SO(3); keep the R entries")
    return at_identity
