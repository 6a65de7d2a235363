"""C of the recursive path for one robot, its constants folded (the approach of SYMORO+ and ROBOTRAN).

The passes of :mod:`mfm_sym.numeric.recursive` (forward kinematics E^(α) = E^(p) E^(α/p), M* by
composite bodies, h = F* − N* q̇ by the backward Newton–Euler pass, the tree-sparse LTL solve) are
run once on symbols that fold every constant as they go: a product with a zero is dropped, with a
one is its other factor, a product of constants is a constant. What is left is printed as one
straight-line C assignment per operation, so the code grows linearly with the number of bodies.

Two unrolled functions: the forward dynamics by the articulated-body recursion (``<name>_aba``,
linear in the bodies) and M* with h for the other functions (``<name>_core``). Functions
(``<name>`` the model's name):
``<name>_mass_matrix(q, M)`` (row-major n×n), ``<name>_forcing(q, u, tau, h)``,
``<name>_accelerations(q, u, tau, udot)`` (returns 1 if M* is not positive definite),
``<name>_inverse_dynamics(q, u, udot, tau, out)`` (τ = M* u̇ − h) and
``<name>_accelerations_batch(N, Q, U, TAU, UDOT)``. ``tau`` holds the actuators' values in the
model's order (``model.actuators``); every other parameter is folded in.
"""

from __future__ import annotations

import math
import re
from typing import Mapping

from ..model import Model
from ..numeric.recursive import (RecursiveError, Tree, articulated_pass, bias_pass, kinematics_pass, ltl_solve,
                                 mass_pass, tree_of)

__all__ = ["recursive_c_source", "operation_counts", "RecursiveError"]


#: above this many statements the M*/h function is compiled without optimisation (see below)
QUICK_CORE_STATEMENTS = 4000


class _Emitter:
    """Collects the C statements and counts the operations."""

    def __init__(self):
        self.lines: list[str] = []
        self.n = 0
        self.counts = {"mul": 0, "add": 0, "div": 0, "sincos": 0, "sqrt": 0}

    def new(self, expr: str, kind: str) -> "_Sym":
        self.n += 1
        name = f"t{self.n}"
        self.lines.append(f"  const double {name} = {expr};")
        self.counts[kind] += 1
        return _Sym(self, None, name)


def _lit(x: float) -> str:
    return repr(float(x)) if math.isfinite(x) else "NAN"


class _Sym:
    """A scalar: a constant (folded) or a C variable."""

    __slots__ = ("em", "c", "name")

    def __init__(self, em: _Emitter, c: float | None, name: str | None = None):
        self.em, self.c, self.name = em, c, name

    def _wrap(self, other) -> "_Sym":
        return other if isinstance(other, _Sym) else _Sym(self.em, float(other))

    def _s(self) -> str:
        return self.name if self.c is None else f"({_lit(self.c)})"

    def __add__(self, other):
        o = self._wrap(other)
        if self.c is not None and o.c is not None:
            return _Sym(self.em, self.c + o.c)
        if self.c == 0:
            return o
        if o.c == 0:
            return self
        return self.em.new(f"{self._s()} + {o._s()}", "add")

    __radd__ = __add__

    def __sub__(self, other):
        o = self._wrap(other)
        if self.c is not None and o.c is not None:
            return _Sym(self.em, self.c - o.c)
        if o.c == 0:
            return self
        if self.c == 0:
            return -o
        return self.em.new(f"{self._s()} - {o._s()}", "add")

    def __rsub__(self, other):
        return self._wrap(other) - self

    def __neg__(self):
        if self.c is not None:
            return _Sym(self.em, -self.c)
        return self.em.new(f"-{self.name}", "add")

    def __mul__(self, other):
        o = self._wrap(other)
        if self.c is not None and o.c is not None:
            return _Sym(self.em, self.c * o.c)
        for a, b in ((self, o), (o, self)):
            if a.c == 0:
                return _Sym(self.em, 0.0)
            if a.c == 1:
                return b
            if a.c == -1:
                return -b
        return self.em.new(f"{self._s()} * {o._s()}", "mul")

    __rmul__ = __mul__

    def __truediv__(self, other):
        o = self._wrap(other)
        if self.c is not None and o.c is not None:
            return _Sym(self.em, self.c / o.c)
        if o.c == 1:
            return self
        if self.c == 0:
            return self
        return self.em.new(f"{self._s()} / {o._s()}", "div")


def _rtruediv(self, other):
    return self._wrap(other) / self


_Sym.__rtruediv__ = _rtruediv


def _function(em: _Emitter, cname: str, fn, kind: str):
    def apply(x: _Sym) -> _Sym:
        if x.c is not None:
            return _Sym(em, fn(x.c))
        return em.new(f"{cname}({x.name})", kind)
    return apply


def _c_name(model: Model) -> str:
    n = re.sub(r"[^0-9A-Za-z_]", "_", model.name)
    return n if n and not n[0].isdigit() else f"m_{n}"


def _body(tree: Tree, what: str, em: _Emitter, n_q: int):
    """Run the passes on symbols: ``"core"`` gives M* (row-major) and h; ``"inverse"`` the
    Newton–Euler inverse dynamics M* u̇ − h; ``"accelerations"`` u̇ by the unrolled LTL solve
    (for the operation counts)."""
    q = [_Sym(em, None, f"q[{i}]") for i in range(n_q)]
    u = [_Sym(em, None, f"u[{i}]") for i in range(tree.n_u)]
    cos = _function(em, "cos", math.cos, "sincos")
    sin = _function(em, "sin", math.sin, "sincos")
    sqrt = _function(em, "sqrt", math.sqrt, "sqrt")
    kin = kinematics_pass(tree, q, u, cos, sin)
    taus = [_Sym(em, None, f"tau[{k}]") for k in range(len(tree.actuators))]
    if what == "inverse":
        ud = [_Sym(em, None, f"udot[{i}]") for i in range(tree.n_u)]
        out = bias_pass(tree, kin, ud)
        for (i, _), tk in zip(tree.actuators, taus):
            out[i] = out[i] - tk
        return out
    h = [-x for x in bias_pass(tree, kin, None)]
    for (i, _), tk in zip(tree.actuators, taus):
        h[i] = h[i] + tk
    M = mass_pass(tree, kin)
    if what == "core":
        return [x for row in M for x in row], h
    return ltl_solve(tree.lam, M, h, sqrt)


def _aba_body(tree: Tree, em: _Emitter, n_q: int):
    """u̇ by the articulated-body recursion on symbols, and the pivots D_j (positive when M* is)."""
    q = [_Sym(em, None, f"q[{i}]") for i in range(n_q)]
    u = [_Sym(em, None, f"u[{i}]") for i in range(tree.n_u)]
    kin = kinematics_pass(tree, q, u, _function(em, "cos", math.cos, "sincos"),
                          _function(em, "sin", math.sin, "sincos"))
    tau: list = [_Sym(em, 0.0) for _ in range(tree.n_u)]
    for k, (i, _) in enumerate(tree.actuators):
        tau[i] = tau[i] + _Sym(em, None, f"tau[{k}]")
    pivots: list = []
    return articulated_pass(tree, kin, tau, pivots=pivots), pivots


def _value(em: _Emitter, x) -> str:
    return (x if isinstance(x, _Sym) else _Sym(em, float(x)))._s()


def _tree_checked(model: Model, p) -> Tree:
    if model.loads:
        raise RecursiveError(f"model {model.name!r}: the recursive C has gravity and actuators only; "
                             f"the loads {[ld.name or ld.kind for ld in model.loads]} need the explicit Eq. 61")
    return tree_of(model, p)


def operation_counts(model: Model, p: Mapping[str, float] | None = None) -> dict[str, dict[str, int]]:
    """Multiplications, additions, divisions, sin/cos and square roots of the generated forward
    dynamics (``accelerations``) and inverse dynamics, after folding the constants."""
    tree = _tree_checked(model, p)
    out = {}
    em = _Emitter()
    _aba_body(tree, em, len(model.coordinates))
    out["forward dynamics"] = dict(em.counts)
    em = _Emitter()
    _body(tree, "inverse", em, len(model.coordinates))
    out["inverse dynamics"] = dict(em.counts)
    return out


def recursive_c_source(model: Model, p: Mapping[str, float] | None = None) -> str:
    """One C99 translation unit with the recursive functions of ``model`` (parameters ``p``, by name;
    default the model's defaults; the actuators stay inputs)."""
    tree = _tree_checked(model, p)
    name = _c_name(model)
    nq, nu = len(model.coordinates), tree.n_u
    parts = [f"/* {model.name}: recursive M*, h = F* - N* qdot and forward dynamics (Eq. 61 by the tree),\n"
             f"   {len(tree.bodies)} bodies, {nq} coordinates, {nu} speeds, actuators: "
             f"{', '.join(a for _, a in tree.actuators) or 'none'}. Generated by mfm_sym. */",
             "#include <math.h>", ""]
    em = _Emitter()
    M, h = _body(tree, "core", em, nq)
    # a large robot's M*/h function is built without optimisation (GCC): it serves mass_matrix, forcing
    # and inverse_dynamics, while the compile time goes to the forward dynamics
    quick = len(em.lines) > QUICK_CORE_STATEMENTS
    attribute = "MFM_UNOPTIMISED " if quick else ""
    core = [f"{attribute}static void {name}_core(const double *q, const double *u, const double *tau, double *M, "
            "double *h) {", *em.lines]
    if quick:
        core[:0] = ["#if defined(__GNUC__) && !defined(__clang__)",
                    '#define MFM_UNOPTIMISED __attribute__((optimize("O0")))', "#else",
                    "#define MFM_UNOPTIMISED", "#endif"]
    for i, x in enumerate(M):
        if not (isinstance(x, _Sym) and x.c == 0):  # the callers zero M; the tree leaves many zeros
            core.append(f"  M[{i}] = {_value(em, x)};")
    core += [f"  h[{i}] = {_value(em, x)};" for i, x in enumerate(h)] + ["}", ""]
    parts.append("\n".join(core))
    em = _Emitter()
    acc, pivots = _aba_body(tree, em, nq)
    aba = [f"/* forward dynamics by the articulated-body recursion; 1 if a pivot D_j is not positive */",
           f"static int {name}_aba(const double *q, const double *u, const double *tau, double *udot) {{",
           *em.lines]
    checks = [_value(em, d) for d in pivots if not (isinstance(d, _Sym) and d.c is not None and d.c > 0)]
    if checks:
        aba.append("  if (!(" + " && ".join(f"{c} > 0.0" for c in checks) + ")) return 1;")
    aba += [f"  udot[{i}] = {_value(em, x)};" for i, x in enumerate(acc)] + ["  return 0;", "}", ""]
    parts.append("\n".join(aba))
    na = max(1, len(tree.actuators))
    parts.append(f"""void {name}_mass_matrix(const double *q, double *M) {{
  double u[{max(1, nu)}] = {{0}}, tau[{na}] = {{0}}, h[{max(1, nu)}];
  for (int i = 0; i < {nu * nu}; ++i) M[i] = 0.0;
  {name}_core(q, u, tau, M, h);
}}

void {name}_forcing(const double *q, const double *u, const double *tau, double *h) {{
  double M[{max(1, nu * nu)}] = {{0}};
  {name}_core(q, u, tau, M, h);
}}

/* 0 on success, 1 if M* is not positive definite at this state, 2 if q, u or tau is not finite */
int {name}_accelerations(const double *q, const double *u, const double *tau, double *udot) {{
  for (int i = 0; i < {nq}; ++i) if (!isfinite(q[i])) return 2;
  for (int i = 0; i < {nu}; ++i) if (!isfinite(u[i])) return 2;
  for (int i = 0; i < {len(tree.actuators)}; ++i) if (!isfinite(tau[i])) return 2;
  return {name}_aba(q, u, tau, udot);
}}

/* tau_out = M* udot - h (Eq. 61): the generalized forces on top of the modelled loads */
void {name}_inverse_dynamics(const double *q, const double *u, const double *udot, const double *tau,
                             double *out) {{
  double M[{max(1, nu * nu)}] = {{0}};
  {name}_core(q, u, tau, M, out);
  for (int i = 0; i < {nu}; ++i) {{
    double s = -out[i];
    for (int j = 0; j < {nu}; ++j) s += M[i * {nu} + j] * udot[j];
    out[i] = s;
  }}
}}

/* one state packed as w = [q, u, tau, udot]: one pointer to pass (the fast path from Python) */
int {name}_accelerations_packed(double *w) {{
  return {name}_accelerations(w, w + {nq}, w + {nq + nu}, w + {nq + nu + len(tree.actuators)});
}}

int {name}_accelerations_batch(int N, const double *Q, const double *U, const double *TAU, double *UDOT) {{
  int bad = 0;
  for (int k = 0; k < N; ++k)
    bad |= {name}_accelerations(Q + (long)k * {nq}, U + (long)k * {nu}, TAU + (long)k * {na}, UDOT + (long)k * {nu});
  return bad;
}}
""")
    return "\n".join(parts)
