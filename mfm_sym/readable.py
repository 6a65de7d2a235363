"""The form of an expression shown to a reader (never used for numerics).

Each scalar is expanded, then tidied by cheap structural rewrites in an order that keeps the
work small:

1. sin² + cos² = 1 per angle: cos² written as 1 − sin² (or sin² as 1 − cos²) where that leaves
   fewer terms;
2. the terms grouped by their product of velocities (θ̇₁θ̇₂, ω₃, …), as in Eq. (61);
3. in each group, sin a cos b + cos a sin b → sin(a + b) and the like, then the group factored;
4. common factors of the whole pulled out.

The result is kept only where it is no longer than the raw form. Sizes are bounded (an entry
too large once expanded is shown as computed), so the time of a step does not depend on the
machine and neither does what is shown. Results are cached per expression and per group, so an
entry that recurs (in [B], [Ḃ], [M*], the equations of motion, the ``.tex``) is tidied once.

Forms computed beforehand can be loaded (``load_shipped``; the book build ships them for its own
models, ``shipped_table``): each is keyed by a hash of the expression it belongs to
(``expression_key``), so an expression that was not computed beforehand, e.g. one of an edited
model, is tidied as usual, and a loaded form is the very expression :func:`readable` computes.

>>> import sympy as sp
>>> a, w = sp.symbols("a omega_1")
>>> readable(sp.sin(a)**2 * w + sp.cos(a)**2 * w)
omega_1
"""

from __future__ import annotations

import hashlib
import math

import sympy as sp
from sympy.simplify.fu import TR10i

__all__ = ["readable", "readable_scalar", "MAX_OPS", "expression_key", "shipped_table", "load_shipped"]

#: entries with more operations than this once expanded are shown as computed
MAX_OPS = 120
#: entries whose expansion would have more terms than this are not expanded at all
_MAX_TERMS = 150
#: cache size (entries and groups)
_CACHE_SIZE = 50000

_SHOWN: dict = {}
_GROUPS: dict = {}
#: forms computed beforehand (:func:`load_shipped`): expression key -> serialized form
_SHIPPED: dict[str, list] = {}


def readable(expr):
    """``expr`` (a scalar or a matrix) in its readable form, entry by entry (see the module docstring)."""
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(readable_scalar)
    return readable_scalar(expr)


def readable_scalar(expr):
    """One entry in its readable form (cached)."""
    if not isinstance(expr, sp.Expr) or expr.is_number:
        return expr
    out = _SHOWN.get(expr)
    if out is None:
        out = _from_shipped(expr) if _SHIPPED else None
        if out is None:
            out = _tidy(expr)
        if len(_SHOWN) < _CACHE_SIZE:
            _SHOWN[expr] = out
    return out


def _terms_bound(e) -> int:
    """An upper bound of the number of terms of ``expand(e)``, without expanding."""
    if isinstance(e, sp.Add):
        return sum(_terms_bound(a) for a in e.args)
    if isinstance(e, sp.Mul):
        return math.prod(_terms_bound(a) for a in e.args)
    if isinstance(e, sp.Pow) and isinstance(e.base, sp.Add) and e.exp.is_Integer and e.exp > 0:
        return _terms_bound(e.base) ** int(e.exp)
    return 1


def _is_speed(s: sp.Symbol) -> bool:
    return s.name.endswith("_dot") or s.name.startswith(("omega", "xdot"))


def _tidy(expr: sp.Expr) -> sp.Expr:
    ops = sp.count_ops(expr)
    if ops > 4 * MAX_OPS or _terms_bound(expr) > _MAX_TERMS:
        return expr
    expanded = sp.expand(expr)
    if sp.count_ops(expanded) > MAX_OPS:
        return expr
    candidate = _pythagoras(expanded)
    speeds = {s for s in expr.free_symbols if isinstance(s, sp.Symbol) and _is_speed(s)}
    candidate = _by_velocities(candidate, speeds) if speeds else _angle_sums(candidate)
    candidate = min([sp.factor_terms(candidate), candidate], key=sp.count_ops)
    return candidate if sp.count_ops(candidate) <= ops else expr


def _pythagoras(expr: sp.Expr) -> sp.Expr:
    """sin² + cos² = 1, angle by angle: cos² → 1 − sin² or sin² → 1 − cos², where fewer terms remain."""
    powers = [p for p in expr.atoms(sp.Pow) if isinstance(p.base, (sp.sin, sp.cos)) and p.exp.is_Integer and p.exp >= 2]
    angles = sorted({p.base.args[0] for p in powers}, key=sp.default_sort_key)
    for x in angles:
        best, fewest = expr, len(sp.Add.make_args(expr))
        for a, b in ((sp.cos(x), sp.sin(x)), (sp.sin(x), sp.cos(x))):
            if not any(p.base == a for p in powers):
                continue
            other = sp.expand(expr.replace(lambda e: e.is_Pow and e.base == a and e.exp.is_Integer and e.exp >= 2,
                                           lambda e: a ** (e.exp % 2) * (1 - b ** 2) ** (e.exp // 2)))
            n = len(sp.Add.make_args(other))
            if n < fewest:
                best, fewest = other, n
        expr = best
    return expr


def _angle_sums(expr: sp.Expr) -> sp.Expr:
    """sin a cos b ± cos a sin b → sin(a ± b), cos a cos b ∓ sin a sin b → cos(a ± b) (only with two angles or more)."""
    if len({f.args[0] for f in expr.atoms(sp.sin, sp.cos)}) < 2:
        return expr
    return TR10i(expr)


def _group(coefficient: sp.Expr) -> sp.Expr:
    """The coefficient of one product of velocities: angle sums combined, then factored (cached)."""
    out = _GROUPS.get(coefficient)
    if out is None:
        out = sp.factor(_angle_sums(coefficient))
        if len(_GROUPS) < _CACHE_SIZE:
            _GROUPS[coefficient] = out
    return out


def _by_velocities(expr: sp.Expr, speeds: set) -> sp.Expr:
    """The terms of an expanded sum grouped by their product of velocities, each coefficient tidied."""
    groups: dict = {}
    for term in sp.Add.make_args(expr):
        velocity, rest = [], []
        for f in sp.Mul.make_args(term):
            (velocity if (f in speeds or (f.is_Pow and f.base in speeds)) else rest).append(f)
        groups.setdefault(sp.Mul(*velocity), []).append(sp.Mul(*rest))
    return sp.Add(*[_angle_sums(sp.Add(*rest)) if v == 1 else _group(sp.Add(*rest)) * v for v, rest in groups.items()])


# ---------------------------------------------------------------- forms computed beforehand

def expression_key(expr: sp.Basic) -> str:
    """A key of ``expr`` that is the same in every Python process: a SHA-256 of its tree, node by node in
    the order sympy stores the arguments (that order does not depend on the process's hash seed)."""
    digest = hashlib.sha256()
    parts: list[str] = []
    _key_text(expr, parts)
    digest.update("\x00".join(parts).encode("utf8"))
    return digest.hexdigest()[:32]


def _key_text(e: sp.Basic, parts: list[str]) -> None:
    if not e.args:
        parts.append(f"S{e.name}{sorted(e._assumptions_orig.items())}" if type(e) is sp.Symbol else sp.srepr(e))
        return
    parts.append(f"{type(e).__name__}({len(e.args)}")
    for a in e.args:
        _key_text(a, parts)


#: the functions a serialized form may name (every one the display forms of the models use)
_FUNCTIONS = ("sin", "cos", "tan", "exp", "log", "Abs", "sign")


def _to_tree(e: sp.Basic) -> list:
    """``e`` as nested JSON lists, node by node in the order sympy stores them (so nothing is re-sorted or
    re-evaluated when it is rebuilt); a ValueError for a node outside this small vocabulary."""
    if type(e) is sp.Symbol:
        return ["S", e.name, dict(e._assumptions_orig)]
    if isinstance(e, sp.Integer):
        return ["I", str(int(e))]
    if isinstance(e, sp.Rational):
        return ["Q", str(e.p), str(e.q)]
    if e in (sp.pi, sp.E):
        return ["C", type(e).__name__]
    name = type(e).__name__
    if name in ("Add", "Mul", "Pow") or name in _FUNCTIONS:
        return [name, *(_to_tree(a) for a in e.args)]
    raise ValueError(f"readable: a {name} cannot be serialized")


def _from_tree(tree: list) -> sp.Basic:
    kind, *rest = tree
    if kind == "S":
        return sp.Symbol(rest[0], **rest[1])
    if kind == "I":
        return sp.Integer(int(rest[0]))
    if kind == "Q":
        return sp.Rational(int(rest[0]), int(rest[1]))
    if kind == "C":
        return {"Pi": sp.pi, "Exp1": sp.E}[rest[0]]
    args = [_from_tree(a) for a in rest]
    if kind in ("Add", "Mul"):
        return getattr(sp, kind)._from_args(args)
    if kind == "Pow":
        return sp.Pow(*args, evaluate=False)
    if kind in _FUNCTIONS:
        return getattr(sp, kind)(*args, evaluate=False)
    raise ValueError(f"readable: unknown node {kind!r} in a shipped form")


def shipped_table(exprs=None) -> dict[str, list]:
    """The display forms of ``exprs`` (default: every expression tidied so far in this process) for
    :func:`load_shipped`: {expression_key(e): form}, the form ``["="]`` where it is ``e`` itself.
    Forms that do not rebuild to the very same expression are left out (they are computed when needed)."""
    table = {}
    for e in (list(_SHOWN) if exprs is None else exprs):
        form = readable_scalar(e)
        if form == e:
            table[expression_key(e)] = ["="]
            continue
        try:
            tree = _to_tree(form)
        except ValueError:
            continue
        if _from_tree(tree) == form:
            table[expression_key(e)] = tree
    return table


def load_shipped(table: dict[str, list]) -> None:
    """Use the display forms of ``table`` (from :func:`shipped_table`, e.g. shipped with the book)."""
    _SHIPPED.update(table)


def _from_shipped(expr: sp.Expr):
    tree = _SHIPPED.get(expression_key(expr))
    if tree is None:
        return None
    if tree == ["="]:
        return expr
    try:
        return _from_tree(tree)
    except (ValueError, TypeError, KeyError, AttributeError):  # a damaged table: compute instead
        return None
