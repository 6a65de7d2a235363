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
``<name>_accelerations_batch(N, Q, U, TAU, UDOT)`` (several states at once, one per vector lane: see
``LANES_C``; ``<name>_accelerations_each`` takes them one at a time). ``tau`` holds the actuators' values in the
model's order (``model.actuators``); every other parameter is folded in.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field

from ..model import Model
from ..numeric.recursive import (RecursiveError, Tree, articulated_pass, bias_pass, kinematics_pass, ltl_solve,
                                 mass_pass, tree_of)

__all__ = ["recursive_c_source", "recursive_statements", "operation_counts", "Statements", "Syntax",
           "RecursiveError"]


#: above this many statements the M*/h function is compiled without optimisation (see below)
QUICK_CORE_STATEMENTS = 4000


@dataclass(frozen=True)
class Syntax:
    """How a target language writes the straight-line statements: ``<declare><name> = <expr><end>``,
    its functions and its not-a-number."""

    declare: str = "  const double "
    end: str = ";"
    functions: Mapping[str, str] = field(default_factory=lambda: {"sin": "sin", "cos": "cos", "sqrt": "sqrt"})
    nan: str = "NAN"
    #: the index of an array's first element (1 in Octave, which also writes ``q(1)``)
    first_index: int = 0

    def literal(self, x: float) -> str:
        return repr(float(x)) if math.isfinite(x) else self.nan

    def element(self, array: str, i: int) -> str:
        """Entry ``i`` (counted from 0) of an input array."""
        return f"{array}({i + 1})" if self.first_index == 1 else f"{array}[{i}]"


C_SYNTAX = Syntax()


class _Emitter:
    """Collects the statements (C unless another :class:`Syntax` is given) and counts the operations."""

    def __init__(self, syntax: Syntax = C_SYNTAX):
        self.syntax = syntax
        self.lines: list[str] = []
        self.n = 0
        self.counts = {"mul": 0, "add": 0, "div": 0, "sincos": 0, "sqrt": 0}

    def new(self, expr: str, kind: str) -> "_Sym":
        self.n += 1
        name = f"t{self.n}"
        self.lines.append(f"{self.syntax.declare}{name} = {expr}{self.syntax.end}")
        self.counts[kind] += 1
        return _Sym(self, None, name)


class _Sym:
    """A scalar: a constant (folded) or a C variable."""

    __slots__ = ("em", "c", "name")

    def __init__(self, em: _Emitter, c: float | None, name: str | None = None):
        self.em, self.c, self.name = em, c, name

    def _wrap(self, other) -> "_Sym":
        return other if isinstance(other, _Sym) else _Sym(self.em, float(other))

    def _s(self) -> str:
        return self.name if self.c is None else f"({self.em.syntax.literal(self.c)})"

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
    target = em.syntax.functions[cname]

    def apply(x: _Sym) -> _Sym:
        if x.c is not None:
            return _Sym(em, fn(x.c))
        return em.new(f"{target}({x.name})", kind)
    return apply


def _c_name(model: Model) -> str:
    n = re.sub(r"[^0-9A-Za-z_]", "_", model.name)
    return n if n and not n[0].isdigit() else f"m_{n}"


def _body(tree: Tree, what: str, em: _Emitter, n_q: int):
    """Run the passes on symbols: ``"core"`` gives M* (row-major) and h; ``"inverse"`` the
    Newton–Euler inverse dynamics M* u̇ − h; ``"accelerations"`` u̇ by the unrolled LTL solve
    (for the operation counts)."""
    q = [_Sym(em, None, em.syntax.element("q", i)) for i in range(n_q)]
    u = [_Sym(em, None, em.syntax.element("u", i)) for i in range(tree.n_u)]
    cos = _function(em, "cos", math.cos, "sincos")
    sin = _function(em, "sin", math.sin, "sincos")
    sqrt = _function(em, "sqrt", math.sqrt, "sqrt")
    kin = kinematics_pass(tree, q, u, cos, sin)
    taus = [_Sym(em, None, em.syntax.element("tau", k)) for k in range(len(tree.actuators))]
    if what == "inverse":
        ud = [_Sym(em, None, em.syntax.element("udot", i)) for i in range(tree.n_u)]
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
    q = [_Sym(em, None, em.syntax.element("q", i)) for i in range(n_q)]
    u = [_Sym(em, None, em.syntax.element("u", i)) for i in range(tree.n_u)]
    kin = kinematics_pass(tree, q, u, _function(em, "cos", math.cos, "sincos"),
                          _function(em, "sin", math.sin, "sincos"))
    tau: list = [_Sym(em, 0.0) for _ in range(tree.n_u)]
    for k, (i, _) in enumerate(tree.actuators):
        tau[i] = tau[i] + _Sym(em, None, em.syntax.element("tau", k))
    pivots: list = []
    return articulated_pass(tree, kin, tau, pivots=pivots), pivots


def _value(em: _Emitter, x) -> str:
    return (x if isinstance(x, _Sym) else _Sym(em, float(x)))._s()


#: The forward dynamics runs on several states at once, one per lane of a vector (GCC's and clang's
#: vector extension): 4 with AVX, 2 with SSE2 (any x86-64), else one. The straight-line code is the
#: same; only sin and cos go lane by lane, and only for the lanes in use (a single state pays for one).
#: Other compilers, or ``-DMFM_NO_LANES``, get the scalar code (one lane).
LANES_C = r"""#if defined(__GNUC__) && !defined(__TINYC__) && !defined(MFM_NO_LANES)
#if defined(__AVX__)
#define MFM_LANES 4
#else
#define MFM_LANES 2
#endif
typedef double mfm_v __attribute__((vector_size(8 * MFM_LANES)));
#define MFM_LANE(v, l) ((v)[l])
#define MFM_V(x) ((mfm_v){0} + (x))
#define MFM_OK(c) ((c) > MFM_V(0.0))
#define MFM_MASK __typeof__(MFM_OK(MFM_V(1.0)))
static inline mfm_v mfm_sin(mfm_v x, int n) {
  mfm_v r = MFM_V(sin(x[0]));
  for (int l = 1; l < n; ++l) r[l] = sin(x[l]);
  return r;
}
static inline mfm_v mfm_cos(mfm_v x, int n) {
  mfm_v r = MFM_V(cos(x[0]));
  for (int l = 1; l < n; ++l) r[l] = cos(x[l]);
  return r;
}
/* both of one angle in one loop (the compiler makes each lane's pair one sincos call) */
static inline void mfm_sincos(mfm_v x, int n, mfm_v *s, mfm_v *c) {
  mfm_v a = MFM_V(sin(x[0])), b = MFM_V(cos(x[0]));
  for (int l = 1; l < n; ++l) {
    a[l] = sin(x[l]);
    b[l] = cos(x[l]);
  }
  *s = a;
  *c = b;
}
#else
#define MFM_LANES 1
typedef double mfm_v;
#define MFM_LANE(v, l) (v)
#define MFM_V(x) ((double)(x))
#define MFM_OK(c) ((c) > 0.0)
#define MFM_MASK int
#define mfm_sin(x, n) sin(x)
#define mfm_cos(x, n) cos(x)
#define mfm_sincos(x, n, s, c) (*(s) = sin(x), *(c) = cos(x))
#endif
"""

_FUNCTION_CALL = re.compile(r"= (sin|cos)\((\w+(?:\[\d+\])?)\);$")


_COS_THEN_SIN = re.compile(r"  const double (t\d+) = cos\((\w+(?:\[\d+\])?)\);\n"
                           r"  const double (t\d+) = sin\(\2\);$")


def lane_lines(lines: list[str]) -> list[str]:
    """The emitted statements on ``mfm_v`` (one state per lane; ``n`` lanes in use): see ``LANES_C``.
    A joint's cos and sin of one angle (emitted one after the other) become one ``mfm_sincos``."""
    out = []
    k = 0
    while k < len(lines):
        pair = _COS_THEN_SIN.match("\n".join(lines[k:k + 2])) if k + 1 < len(lines) else None
        if pair:
            c, x, s = pair.groups()
            out += [f"  mfm_v {c}, {s};", f"  mfm_sincos({x}, n, &{s}, &{c});"]
            k += 2
            continue
        ln = lines[k].replace("  const double ", "  const mfm_v ", 1)
        out.append(_FUNCTION_CALL.sub(r"= mfm_\1(\2, n);", ln))
        k += 1
    return out


def pivot_checks(em: _Emitter, pivots: list) -> list[str]:
    """The code of every pivot D_j that is not a positive constant (each must be positive at run time)."""
    return [_value(em, d) for d in pivots if not (isinstance(d, _Sym) and d.c is not None and d.c > 0)]


def lane_checks(checks: list[str]) -> list[str]:
    """0, or 1 + the first lane in use where one of the pivots ``checks`` (:func:`pivot_checks`) is not
    positive (M* not positive definite there)."""
    if not checks:
        return ["  (void)n;", "  return 0;"]
    cond = " & ".join(f"MFM_OK({c})" for c in checks)
    return [f"  const MFM_MASK ok = {cond};",
            "  for (int l = 0; l < n; ++l) if (!MFM_LANE(ok, l)) return l + 1;", "  return 0;"]


def _tree_checked(model: Model, p) -> Tree:
    if model.loads:
        raise RecursiveError(f"model {model.name!r}: the recursive C has gravity and actuators only; "
                             f"the loads {[ld.name or ld.kind for ld in model.loads]} need the explicit Eq. 61")
    return tree_of(model, p)


def operation_counts(model: Model, p: Mapping[str, float] | None = None) -> dict[str, dict[str, int]]:
    """Multiplications, additions, divisions, sin/cos and square roots of the generated forward
    dynamics (``accelerations``: the articulated-body recursion) and inverse dynamics, after folding
    the constants; ``"forward dynamics by M* = LᵀL"`` is the other way to u̇ (M* by composite bodies,
    h by Newton–Euler, the tree-sparse factorisation and solve), for comparison."""
    tree = _tree_checked(model, p)
    out = {}
    em = _Emitter()
    _aba_body(tree, em, len(model.coordinates))
    out["forward dynamics"] = dict(em.counts)
    em = _Emitter()
    _body(tree, "accelerations", em, len(model.coordinates))
    out["forward dynamics by M* = LᵀL"] = dict(em.counts)
    em = _Emitter()
    _body(tree, "inverse", em, len(model.coordinates))
    out["inverse dynamics"] = dict(em.counts)
    return out


@dataclass
class Statements:
    """The straight-line passes of one robot in one :class:`Syntax`: ``core`` computes M* (row-major,
    ``mass``) and h; ``aba`` computes u̇ (``accelerations``) with the pivots D_j of the articulated-body
    recursion (all positive exactly when M* is positive definite). Entries are code strings."""

    tree: Tree
    core: list[str]
    mass: list[str | None]
    forcing: list[str]
    aba: list[str]
    accelerations: list[str]
    pivots: list[str]


def recursive_statements(model: Model, p: Mapping[str, float] | None = None,
                         syntax: Syntax = C_SYNTAX) -> Statements:
    """Run the tree passes of ``model`` (parameters ``p``, default the model's; the actuators stay
    inputs ``tau``) on folding symbols and return their statements in ``syntax``; a structural zero of
    M* is None."""
    tree = _tree_checked(model, p)
    nq = len(model.coordinates)
    em = _Emitter(syntax)
    M, h = _body(tree, "core", em, nq)
    mass = [None if isinstance(x, _Sym) and x.c == 0 else _value(em, x) for x in M]
    forcing = [_value(em, x) for x in h]
    core = em.lines
    em = _Emitter(syntax)
    acc, pivots = _aba_body(tree, em, nq)
    return Statements(tree, core, mass, forcing, em.lines, [_value(em, x) for x in acc], pivot_checks(em, pivots))


def recursive_c_source(model: Model, p: Mapping[str, float] | None = None) -> str:
    """One C99 translation unit with the recursive functions of ``model`` (parameters ``p``, by name;
    default the model's defaults; the actuators stay inputs)."""
    st = recursive_statements(model, p)
    tree = st.tree
    name = _c_name(model)
    nq, nu = len(model.coordinates), tree.n_u
    parts = [f"/* {model.name}: recursive M*, h = F* - N* qdot and forward dynamics (Eq. 61 by the tree),\n"
             f"   {len(tree.bodies)} bodies, {nq} coordinates, {nu} speeds, actuators: "
             f"{', '.join(a for _, a in tree.actuators) or 'none'}. Generated by mfm_sym. */",
             "#include <math.h>", ""]
    # a large robot's M*/h function is built without optimisation (GCC): it serves mass_matrix, forcing
    # and inverse_dynamics, while the compile time goes to the forward dynamics
    quick = len(st.core) > QUICK_CORE_STATEMENTS
    attribute = "MFM_UNOPTIMISED " if quick else ""
    core = [f"{attribute}static void {name}_core(const double *q, const double *u, const double *tau, double *M, "
            "double *h) {", *st.core]
    if quick:
        core[:0] = ["#if defined(__GNUC__) && !defined(__clang__)",
                    '#define MFM_UNOPTIMISED __attribute__((optimize("O0")))', "#else",
                    "#define MFM_UNOPTIMISED", "#endif"]
    # the callers zero M; the tree leaves many zeros
    core += [f"  M[{i}] = {x};" for i, x in enumerate(st.mass) if x is not None]
    core += [f"  h[{i}] = {x};" for i, x in enumerate(st.forcing)] + ["}", ""]
    parts.append("\n".join(core))
    na = max(1, len(tree.actuators))
    aba = [LANES_C, "/* forward dynamics by the articulated-body recursion, one state per lane (n in use); "
           "0, or 1 + the lane whose pivot D_j is not positive */",
           f"static int {name}_aba(const mfm_v *q, const mfm_v *u, const mfm_v *tau, mfm_v *udot, int n) {{",
           "  (void)tau;", *lane_lines(st.aba)]
    aba += [f"  udot[{i}] = MFM_V({x});" for i, x in enumerate(st.accelerations)] + lane_checks(st.pivots) + ["}", ""]
    aba.append(f"""/* n <= MFM_LANES states (strides {nq}, {nu}, {na}) through the lanes; as {name}_aba */
static int {name}_aba_n(int n, const double *Q, const double *U, const double *TAU, double *UD) {{
  mfm_v q[{max(1, nq)}], u[{max(1, nu)}], tau[{na}], ud[{max(1, nu)}];
  for (int l = 0; l < MFM_LANES; ++l) {{
    const int s = l < n ? l : 0;
    for (int i = 0; i < {nq}; ++i) MFM_LANE(q[i], l) = Q[s * {nq} + i];
    for (int i = 0; i < {nu}; ++i) MFM_LANE(u[i], l) = U[s * {nu} + i];
    for (int i = 0; i < {na}; ++i) MFM_LANE(tau[i], l) = TAU[s * {na} + i];
  }}
  const int bad = {name}_aba(q, u, tau, ud, n);
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < {nu}; ++i) UD[l * {nu} + i] = MFM_LANE(ud[i], l);
  return bad;
}}
""")
    parts.append("\n".join(aba))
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
  return {name}_aba_n(1, q, u, tau, udot) != 0;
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

/* N states one at a time (a single lane each: what one call costs, without the lanes of the batch) */
int {name}_accelerations_each(int N, const double *Q, const double *U, const double *TAU, double *UDOT) {{
  int bad = 0;
  for (long k = 0; k < N; ++k)
    bad |= {name}_accelerations(Q + k * {nq}, U + k * {nu}, TAU + k * {na}, UDOT + k * {nu});
  return bad;
}}

/* N states, MFM_LANES at a time: 0, or 1 if M* is not positive definite at one of them, 2 if one is not finite */
int {name}_accelerations_batch(int N, const double *Q, const double *U, const double *TAU, double *UDOT) {{
  int bad = 0;
  for (long k = 0; k < N; k += MFM_LANES) {{
    const int n = N - k < MFM_LANES ? (int)(N - k) : MFM_LANES;
    int finite = 1;
    for (long i = k * {nq}; i < (k + n) * {nq}; ++i) finite &= isfinite(Q[i]) != 0;
    for (long i = k * {nu}; i < (k + n) * {nu}; ++i) finite &= isfinite(U[i]) != 0;
    for (long i = k * {na}; i < (k + n) * {na}; ++i) finite &= {"isfinite(TAU[i]) != 0" if tree.actuators else "1"};
    if (!finite) {{ bad |= 2; continue; }}
    bad |= {name}_aba_n(n, Q + k * {nq}, U + k * {nu}, TAU + k * {na}, UDOT + k * {nu}) != 0;
  }}
  return bad;
}}
""")
    return "\n".join(parts)
