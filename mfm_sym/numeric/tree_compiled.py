"""The compiled backend by the tree: ``dm.compile()`` for a model the recursive path takes.

The library is the recursive C of :mod:`mfm_sym.codegen.recursive_c` with the parameters as inputs
(one library for every parameter set, so ``p`` is given at each call as for the explicit backend):
M* by composite bodies, h = F* − N* q̇ by the backward Newton–Euler pass, u̇ by the
articulated-body recursion (linear in the bodies, M* never formed), q̇ (Ṙ = R ω̃, Eq. 67), batch
kernels and the fixed-step simulations of :mod:`mfm_sym.numeric.compiled` on that rhs. Energy and
momenta are not tree passes here: they come from the explicit library, built on their first call.
u̇ runs on vector lanes (several states at once in a batch, ``LANES_C`` of :mod:`mfm_sym.codegen.recursive_c`)
and the library is built for this processor (``-march=native``). Nothing here needs the symbolic
kinematics: the source comes from the model's tree alone, so ``derive(model).compile()`` does no
symbolic work (:class:`~mfm_sym.derivation.DerivedModel` builds it on first use).
"""

from __future__ import annotations

import ctypes
import re
import threading

import numpy as np

from ..codegen.c import _LIE
from ..codegen.printers import printer
from ..codegen.recursive_c import (LANES_C, QUICK_CORE_STATEMENTS, _aba_body, _body, _c_name, _Emitter, _Sym, _value,
                                   lane_checks, lane_lines, pivot_checks)
from ..model import Model
from ..progress import stage
from .build import build_library
from .compiled import _LOOPS, CompiledModel, SingleStateBound
from .interface import NumericBackend, ParameterError
from .recursive import RecursiveError, Tree, tree_of

__all__ = ["TreeCompiledModel", "TreeCompiledBound", "recursive_backend_source", "tree_path_applies", "TREE_FUNCTIONS",
           "RECURSIVE_FROM_SPEEDS"]

#: the functions the tree library evaluates (the others go to the explicit library)
TREE_FUNCTIONS = ("mass_matrix", "forcing", "mass_matrix_and_forcing", "accelerations", "qdot", "rhs",
                  "inverse_dynamics")

#: ``compile()`` takes the recursive path from this many speeds on (benchmarks/bench_compile_paths.py and
#: bench_peers.py: from 6 speeds its batches run faster and it builds faster, and from 7 its single calls too
#: (the Panda); at 6 the explicit library's single call is still ahead (the UR5), below it builds in about a
#: second and its batches run up to 1.2× faster)
RECURSIVE_FROM_SPEEDS = 7

_D = ctypes.c_void_p
_I = ctypes.c_long
_F = ctypes.c_double


# ----------------------------------------------------------------------------- the compiled backend's library
# The same passes with the parameters as inputs (p[], in model.parameters order), so that one library
# serves every parameter set: each constant that holds a parameter (a mass m, an inertia m L²/12) is
# computed once at the top of each function; the others are folded as above.


def _qdot_lines(model: Model, tree: Tree) -> list[str]:
    """q̇ from u: joint rates, ẋ^(1), and Ṙ = R ω̃ row-major for a free or spherical 3D joint (Eq. 67)."""
    out = []
    for b in tree.bodies:
        qi, ui = b.q_index, b.u_index
        if b.kind in ("free", "spherical") and tree.dim == 3:
            if b.kind == "free":
                out += [f"  qd[{qi[k]}] = u[{ui[k]}];" for k in range(3)]
                qi, ui = qi[3:], ui[3:]
            w = [f"u[{ui[k]}]" for k in range(3)]
            W = [["0", f"-{w[2]}", w[1]], [w[2], "0", f"-{w[0]}"], [f"-{w[1]}", w[0], "0"]]
            for i in range(3):
                for k in range(3):
                    terms = [f"q[{qi[3 * i + j]}] * ({W[j][k]})" for j in range(3) if W[j][k] != "0"]
                    out.append(f"  qd[{qi[3 * i + k]}] = {' + '.join(terms)};")
        else:
            out += [f"  qd[{a}] = u[{c}];" for a, c in zip(qi, ui)]
    return out


def recursive_backend_source(model: Model, prefix: str = "mfmt") -> tuple[str, list[str]]:
    """One C99 translation unit for :class:`mfm_sym.numeric.tree_compiled.TreeCompiledModel`: M*, h,
    q̇, u̇ (articulated-body recursion) and rhs of ``model`` with the parameters p[] as inputs, batch
    kernels, the one-state calls and what the fixed-step loops need (``<prefix>_rhs``,
    ``<prefix>_exp_so3``). Returns the source and the names of the parameters it reads."""
    if model.loads:
        raise RecursiveError(f"model {model.name!r}: the recursive C has gravity and actuators only; "
                             f"the loads {[ld.name or ld.kind for ld in model.loads]} need the explicit Eq. 61")
    params = list(model.parameters)
    pr = printer("c", {s: f"p[{i}]" for i, s in enumerate(params)})
    em = _Emitter()
    consts: dict = {}  # expression -> (C name, C expression)
    used: set = set()

    def constant(e):
        if e not in consts:
            consts[e] = (f"k{len(consts) + 1}", pr.doprint(e))
            used.update(e.free_symbols)
        return _Sym(em, None, consts[e][0])

    tree = tree_of(model, None, constant)
    act_index = [params.index(next(s for s in params if s.name == a)) for _, a in tree.actuators]
    used.update(params[i] for i in act_index)
    nq, nu, na = len(model.coordinates), tree.n_u, max(1, len(tree.actuators))
    ny = nq + nu
    pre = prefix

    def preamble() -> list[str]:
        return [f"  const double {n} = {c};" for n, c in consts.values()]

    em.lines = []
    M, h = _body(tree, "core", em, nq)
    core_lines = em.lines
    quick = len(core_lines) > QUICK_CORE_STATEMENTS
    em.lines = []
    acc, pivots = _aba_body(tree, em, nq)
    aba_lines = em.lines
    rot = [(b.q_index[3 if b.kind == "free" else 0], b.u_index[3 if b.kind == "free" else 0])
           for b in tree.bodies if b.kind in ("free", "spherical") and tree.dim == 3]
    tau_init = ", ".join(f"p[{i}]" for i in act_index) or "0.0"
    parts = [f"/* {model.name}: M*, h = F* - N* qdot, qdot and forward dynamics (Eq. 61 by the tree), "
             f"{len(tree.bodies)} bodies, {nq} coordinates, {nu} speeds, parameters p[] in model order. "
             "Generated by mfm_sym. */",
             "#include <math.h>", "#include <string.h>",
             f"#define NQ {nq}", f"#define NU {nu}", f"#define NY {ny}", f"#define NP {len(params)}",
             f"#define NROT {len(rot)}",
             "static const int rot_index[NROT > 0 ? NROT : 1][2] = {"
             + (", ".join(f"{{{a}, {b}}}" for a, b in rot) or "{0, 0}") + "};", ""]
    if quick:
        parts += ["#if defined(__GNUC__) && !defined(__clang__)",
                  '#define MFM_UNOPTIMISED __attribute__((optimize("O0")))', "#else",
                  "#define MFM_UNOPTIMISED", "#endif"]
    core = [f"{'MFM_UNOPTIMISED ' if quick else ''}static void core(const double *q, const double *u, "
            "const double *p, double *M, double *h) {",
            f"  const double tau[{na}] = {{{tau_init}}};", "  (void)tau; (void)p; (void)u;", *preamble(), *core_lines]
    core += [f"  M[{i}] = {_value(em, x)};" for i, x in enumerate(M)]
    core += [f"  h[{i}] = {_value(em, x)};" for i, x in enumerate(h)] + ["}", ""]
    parts.append("\n".join(core))
    # u' on mfm_v lanes (several states at once; LANES_C): the parameters each state's lane, the
    # constants that hold them computed lane by lane where they call a function (sqrt, cos)
    p_used = sorted(params.index(s) for s in used)
    lane_consts = []
    for n, c in consts.values():
        if re.search(r"[A-Za-z_]\w*\s*\(", c):
            lane_consts += [f"  mfm_v {n};", f"  for (int l = 0; l < MFM_LANES; ++l) MFM_LANE({n}, l) = "
                            + re.sub(r"p\[(\d+)\]", r"MFM_LANE(p[\1], l)", c) + ";"]
        else:
            lane_consts.append(f"  const mfm_v {n} = MFM_V({c});")
    aba = [LANES_C, "/* u' by the articulated-body recursion, one state per lane (n in use); 0, or 1 + the lane "
           "whose pivot D_j is not positive */",
           "static int aba_lanes(const mfm_v *q, const mfm_v *u, const mfm_v *p, mfm_v *udot, int n) {",
           f"  const mfm_v tau[{na}] = {{{tau_init if act_index else 'MFM_V(0.0)'}}};", "  (void)tau; (void)p;",
           *lane_consts, *lane_lines(aba_lines)]
    aba += [f"  udot[{i}] = MFM_V({_value(em, x)});" for i, x in enumerate(acc)] + lane_checks(pivot_checks(em, pivots)) + ["}", ""]
    aba.append(f"""static const int p_used[{max(1, len(p_used))}] = {{{", ".join(map(str, p_used)) or "0"}}};

/* n <= MFM_LANES states through the lanes: Q, U, P (strides NQ, NU, ps) to UD (stride us); as aba_lanes */
static int aba_n(int n, const double *Q, const double *U, const double *P, long ps, double *UD, long us) {{
  mfm_v q[NQ > 0 ? NQ : 1], u[NU > 0 ? NU : 1], p[NP > 0 ? NP : 1], ud[NU > 0 ? NU : 1];
  for (int l = 0; l < MFM_LANES; ++l) {{
    const int s = l < n ? l : 0;
    for (int i = 0; i < NQ; ++i) MFM_LANE(q[i], l) = Q[s * NQ + i];
    for (int i = 0; i < NU; ++i) MFM_LANE(u[i], l) = U[s * NU + i];
    for (int i = 0; i < {len(p_used)}; ++i) MFM_LANE(p[p_used[i]], l) = P[s * ps + p_used[i]];
  }}
  const int bad = aba_lanes(q, u, p, ud, n);
  for (int l = 0; l < n; ++l)
    for (int i = 0; i < NU; ++i) UD[l * us + i] = MFM_LANE(ud[i], l);
  return bad;
}}

/* u' of one state: 1 if a pivot D_j is not positive */
static int aba(const double *q, const double *u, const double *p, double *udot) {{
  return aba_n(1, q, u, p, 0, udot, NU) != 0;
}}
""")
    parts.append("\n".join(aba))
    parts.append("\n".join(["static void qdot(const double *q, const double *u, double *qd) {",
                            "  (void)q; (void)u; (void)qd;", *_qdot_lines(model, tree), "}", ""]))
    parts.append(_BACKEND_KERNELS.replace("PREFIX", pre))
    lie = _LIE[_LIE.index("/* exp(dt w~)"):]
    lie = lie[: lie.index("\n}\n") + 3]
    parts.append(lie.replace("PREFIX", pre))
    parts.append(_LOOPS.replace("PREFIX", pre))
    return "\n".join(parts) + "\n", [s.name for s in params if s in used]


_BACKEND_KERNELS = r"""
static int finite(const double *x, int n) { int i; for (i = 0; i < n; ++i) if (!isfinite(x[i])) return 0; return 1; }

/* M* (row-major), h and q' for N states; the parameters of state k at P + k * ps */
void PREFIX_system(long N, const double *Q, const double *U, const double *P, long ps, double *M, double *F,
                   double *QD)
{
    long k;
    for (k = 0; k < N; ++k) {
        core(Q + k * NQ, U + k * NU, P + k * ps, M + k * NU * NU, F + k * NU);
        qdot(Q + k * NQ, U + k * NU, QD + k * NQ);
    }
}

/* u' for N states, MFM_LANES at a time: -1, or the first state at which M* is not positive definite */
long PREFIX_accelerations(long N, const double *Q, const double *U, const double *P, long ps, double *UD)
{
    long k;
    for (k = 0; k < N; k += MFM_LANES) {
        const int n = N - k < MFM_LANES ? (int)(N - k) : MFM_LANES;
        const int bad = aba_n(n, Q + k * NQ, U + k * NU, P + k * ps, ps, UD + k * NU, NU);
        if (bad) return k + bad - 1;
    }
    return -1;
}

int PREFIX_rhs(double t, const double *y, const double *p, double *ydot)
{
    (void)t;
    qdot(y, y + NQ, ydot);
    return aba(y, y + NQ, p, ydot + NQ);
}

/* [q', u'] for N states: -1, or the first state at which M* is not positive definite */
long PREFIX_rhs_batch(long N, const double *Q, const double *U, const double *P, long ps, double *YD)
{
    long k;
    for (k = 0; k < N; ++k) qdot(Q + k * NQ, U + k * NU, YD + k * NY);
    for (k = 0; k < N; k += MFM_LANES) {
        const int n = N - k < MFM_LANES ? (int)(N - k) : MFM_LANES;
        const int bad = aba_n(n, Q + k * NQ, U + k * NU, P + k * ps, ps, YD + k * NY + NQ, NY);
        if (bad) return k + bad - 1;
    }
    return -1;
}

/* one state on a work buffer w = [q | u | p | out (NY) | t]: -1 done, -2 an input not finite, 0 M* singular */
long PREFIX_call_accelerations(double *w)
{
    if (!finite(w, NQ + NU) || !isfinite(w[NY + NP + NY])) return -2;
    return aba(w, w + NQ, w + NY, w + NY + NP) != 0 ? 0 : -1;
}

long PREFIX_call_rhs(double *w)
{
    if (!finite(w, NQ + NU) || !isfinite(w[NY + NP + NY])) return -2;
    return PREFIX_rhs(w[NY + NP + NY], w, w + NY, w + NY + NP) != 0 ? 0 : -1;
}
"""


class TreeCompiledModel(NumericBackend):
    """The numeric interface of a derived model evaluated by its recursive C (see the module docstring).

    ``dynamics`` says which path computes u̇: ``"recursive"`` here, ``"explicit"`` on
    :class:`mfm_sym.numeric.compiled.CompiledModel`.
    """

    backend = "c"
    dynamics = "recursive"

    def __init__(self, derived, *, cache_dir=None, opt: str = "-O2"):
        super().__init__(derived.numeric_equations)
        self._derived, self._cache_dir, self._opt = derived, cache_dir, opt
        model = self.model
        with stage(f"model {model.name!r}: recursive C"):
            self.source, used = recursive_backend_source(model)
        used = set(used)
        self._tree_needs = [i for i, n in enumerate(self.parameters) if n in used]
        with stage(f"model {model.name!r}: gcc {opt} of the recursive C ({len(self.source) // 1000} kB)"):
            self.path, self.built = build_library(self.source, f"mfm_{_c_name(model)}_tree", cache_dir=cache_dir,
                                                  opt=opt, native=True)
        lib = ctypes.CDLL(str(self.path))
        self._lib = lib
        self._np = len(self.parameters)
        self._c = {}
        for fname, (res, args) in {
            "mfmt_system": (None, [_I, _D, _D, _D, _I, _D, _D, _D]),
            "mfmt_accelerations": (_I, [_I, _D, _D, _D, _I, _D]),
            "mfmt_rhs_batch": (_I, [_I, _D, _D, _D, _I, _D]),
            "mfmw_simulate": (_I, [_I, _I, _F, _F, _F, _I, _D, _D, _D, _D, _D]),
        }.items():
            f = getattr(lib, fname)
            f.restype, f.argtypes = res, args
            self._c[fname[5:]] = f
        one = ctypes.PyDLL(str(self.path))  # single states: a call this short is cheaper holding the GIL
        self._c_one = {}
        for what in ("accelerations", "rhs"):
            f = getattr(one, "mfmt_call_" + what)
            f.restype, f.argtypes = _I, [_D]
            self._c_one[what] = f
        self._explicit_model = None
        self._last_bound = None
        self._lock = threading.Lock()

    # ------------------------------------------------------------------ the explicit library, for the rest
    @property
    def explicit(self) -> CompiledModel:
        """The explicit Eq. 61 library of the same model (energy, momenta), built on first use."""
        if self._explicit_model is None:
            self._explicit_model = self._derived.compile(cache_dir=self._cache_dir, opt=self._opt, explicit=True)
        return self._explicit_model

    def _needed(self, function: str) -> list[int]:
        if function in TREE_FUNCTIONS:
            return [] if function == "qdot" else self._tree_needs
        return super()._needed(function)

    # ------------------------------------------------------------------ kernels
    def _stride(self, P: np.ndarray) -> int:
        return 0 if P.strides[0] == 0 else self._np

    def _k_system(self, T, Q, U, P):
        N, n = len(T), self._nf
        M, f, qd = np.empty((N, n, n)), np.empty((N, n)), np.empty((N, self._nq))
        self._c["system"](N, Q.ctypes.data, U.ctypes.data, P.ctypes.data, self._stride(P), M.ctypes.data,
                          f.ctypes.data, qd.ctypes.data)
        return M, f, qd

    def _k_mass(self, T, Q, P):
        return self._k_system(T, Q, np.zeros((len(T), self._nf)), P)[0]

    def _k_accelerations(self, T, Q, U, P):
        out = np.empty((len(T), self._nf))
        bad = self._c["accelerations"](len(T), Q.ctypes.data, U.ctypes.data, P.ctypes.data, self._stride(P),
                                       out.ctypes.data)
        return out, bad

    def _k_rhs(self, T, Q, U, P):
        out = np.empty((len(T), self._nq + self._nf))
        bad = self._c["rhs_batch"](len(T), Q.ctypes.data, U.ctypes.data, P.ctypes.data, self._stride(P),
                                   out.ctypes.data)
        return out, bad

    def _k_energy(self, T, Q, U, P):
        return self.explicit._k_energy(T, Q, U, P)

    def _k_momenta(self, T, Q, U, P):
        return self.explicit._k_momenta(T, Q, U, P)

    def _k_joint(self, T, Q, U, P):  # pragma: no cover - no prescribed motion on this path
        return self.explicit._k_joint(T, Q, U, P)

    def _k_prescribed(self, T, P):  # pragma: no cover - no prescribed motion on this path
        return self.explicit._k_prescribed(T, P)

    # ------------------------------------------------------------------ one state, fast
    def bind(self, p) -> "TreeCompiledBound":
        """The numeric functions with ``p`` fixed; ``accelerations(t, q, u)`` and ``rhs(t, y)`` are the
        fastest single-state calls from Python."""
        return TreeCompiledBound(self, p)

    def _bound(self, p):
        last = self._last_bound
        if last is not None and last.source is p and last.p == p:
            return last
        if type(p) is not dict or any(callable(v) for v in p.values()):
            return None
        b = TreeCompiledBound(self, p)
        b.source = p
        self._last_bound = b
        return b

    def accelerations(self, t_val, q, u, p):
        b = self._last_bound
        if b is None or b.source is not p or b.p != p:
            b = self._bound(p)
        return b.accelerations(t_val, q, u) if b is not None else super().accelerations(t_val, q, u, p)

    def rhs(self, t_val, y, p):
        b = self._last_bound
        if b is None or b.source is not p or b.p != p:
            b = self._bound(p)
        return b.rhs(t_val, y) if b is not None else super().rhs(t_val, y, p)

    simulate_fixed = CompiledModel.simulate_fixed


class TreeCompiledBound(SingleStateBound):
    """The tree library's functions with the parameters fixed (:meth:`TreeCompiledModel.bind`): one
    state through a work buffer [q | u | p | out | t], as :class:`~mfm_sym.numeric.compiled.SingleStateBound`
    says."""

    source = None

    def __init__(self, backend: TreeCompiledModel, p):
        super().__init__(backend, p)
        nq, nf, npar = backend._nq, backend._nf, backend._np
        ny = nq + nf
        w = np.zeros(ny + npar + ny + 1)
        c_acc = c_rhs = None
        if not any(callable(v) for v in self.p.values()):
            try:
                w[ny: ny + npar] = backend.parameter_vector(self.p, 0.0, "accelerations")
                c_acc, c_rhs = backend._c_one["accelerations"], backend._c_one["rhs"]
            except ParameterError:
                pass
        self._attach(w, nq, nf, ny + npar, ny + npar + ny, c_acc, c_rhs)


def tree_path_applies(model: Model) -> str | None:
    """None when the tree library can evaluate ``model``, else the reason it cannot (prescribed
    motion, loads other than gravity and actuators, constants that depend on the state)."""
    if model.loads:
        return "loads other than gravity and actuators"
    try:
        tree_of(model, None, lambda e: 0.0)
    except RecursiveError as exc:
        return str(exc)
    return None
