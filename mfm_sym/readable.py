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

>>> import sympy as sp
>>> a, w = sp.symbols("a omega_1")
>>> readable(sp.sin(a)**2 * w + sp.cos(a)**2 * w)
omega_1
"""

from __future__ import annotations

import math

import sympy as sp
from sympy.simplify.fu import TR10i

__all__ = ["readable", "readable_scalar", "MAX_OPS"]

#: entries with more operations than this once expanded are shown as computed
MAX_OPS = 120
#: entries whose expansion would have more terms than this are not expanded at all
_MAX_TERMS = 150
#: cache size (entries and groups)
_CACHE_SIZE = 50000

_SHOWN: dict = {}
_GROUPS: dict = {}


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
