"""Small helpers shared by the templates: LaTeX of vectors, symbols of a model, prompts."""

from __future__ import annotations

import sympy as sp

from ...model import Model
from ...printing import NotationPrinter
from ..authoring.quantities import rotation_free  # noqa: F401 (the templates' helper, kept here)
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
