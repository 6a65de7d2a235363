"""The compiled backend: the generated C (:mod:`mfm_sym.codegen.c`) built into a shared library.

``derive(model).compile()`` writes the model's C99 (M*, forcing, q̇, the prescribed motions,
the Cholesky solve), adds batch kernels that loop over N states in C, the prescribed-joint
rows, energy and momenta (one cse for those), and whole fixed-step simulations (``rk4``,
``midpoint``, ``lie-rk4``, the same arithmetic as :mod:`mfm_sym.simulation.integrators`), builds
it once per source (:mod:`mfm_sym.numeric.build`, cached on disk) and loads it with
:mod:`ctypes` — the standard library's FFI: every entry point takes doubles, ints and pointers to
double arrays, which ctypes passes without a compile step of its own or a further dependency.

Batches of accelerations and rhs go through a two-state copy of the dynamics in GCC vector types
where the model's code has no branches. Single states go through :meth:`CompiledModel.bind` (also
used, for the last parameter dict, by ``accelerations`` and ``rhs``): a work buffer that holds the
parameters, one pointer argument to C, which checks that the inputs are finite. Anything else is
checked in Python first (shapes, finite values, parameters), so bad input raises an error naming
what is wrong; the C itself reports a singular M* by index.
"""

from __future__ import annotations

import ctypes
import itertools
import re
import threading

import numpy as np
import sympy as sp

from ..codegen.printers import printer
from ..model import t
from ..progress import stage
from .build import BuildError, build_library
from .equations import Equations
from .fastcall import single_caller
from .interface import BoundParameters, NumericBackend, ParameterError, StateError

__all__ = ["CompiledModel", "CompiledBound", "SingleStateBound", "compile_model", "SIMULATION_METHODS"]

#: the fixed-step methods the library integrates in C, by code
SIMULATION_METHODS = {"rk4": 0, "midpoint": 1, "lie-rk4": 2}

_D = ctypes.c_void_p
_I = ctypes.c_long
_F = ctypes.c_double
_F64 = np.dtype(np.float64)
_ND = np.ndarray
_T = (float, int, np.float64)  # the types of t the fast path takes


def _extra_kernel(name: str, groups: list[list[sp.Expr]], eq: Equations) -> str:
    """A C function ``static void name(double t, q, u, p, double *out)`` for expressions of t, q, u, p
    (one cse over all of them)."""
    exprs = [sp.sympify(e) for g in groups for e in g]
    names: dict = {t: "t"}
    m = eq.model
    for i, s in enumerate(m.free_coordinates):
        names[s] = f"q[{i}]"
    for i, s in enumerate(m.free_speeds):
        names[s] = f"u[{i}]"
    for i, s in enumerate(eq.param_symbols):
        names[s] = f"p[{i}]"
    temps = (sp.Symbol(f"<w{k}>") for k in itertools.count())
    reps, reduced = sp.cse(exprs, symbols=temps)
    for k, (s, _) in enumerate(reps):
        names[s] = f"w{k}"
    pr = printer("c", names)
    out = [f"static void {name}(double t, const double *q, const double *u, const double *p, double *out)", "{",
           "    (void)t; (void)q; (void)u; (void)p;"]
    out += [f"    const double {names[s]} = {pr.doprint(e)};" for s, e in reps]
    out += [f"    out[{k}] = {pr.doprint(e)};" for k, e in enumerate(reduced)]
    out += ["}", ""]
    return "\n".join(out)


def library_source(derived, system, two_lanes: bool = True) -> str:
    """One C99 translation unit: the generated header and source, then the batch kernels and loops
    (with ``two_lanes``, the two-state kernel where the model's code allows)."""
    from ..codegen.c import c_prefix, generate_c

    files = generate_c(system)
    pre = c_prefix(system)
    header, source = files[f"{pre}.h"], files[f"{pre}.c"]
    source = source.replace(f'#include "{pre}.h"', header)
    eq: Equations = derived.numeric_equations
    nc = eq.nc
    rot = [(r.q_offset, r.u_offset) for r in system.rotations]
    parts = [source, "/* ---- batch kernels and simulation loops of the mfm_sym compiled backend ---- */",
             "#include <string.h>", f"#define NP {system.np}", f"#define NC {nc}",
             f"#define NROT {len(rot)}",
             "static const int rot_index[NROT > 0 ? NROT : 1][2] = {"
             + (", ".join(f"{{{a}, {b}}}" for a, b in rot) or "{0, 0}") + "};", ""]
    if nc:
        parts.append(_extra_kernel("joint_rows", [eq.joint], eq))
    parts.append(_extra_kernel("energy_parts", [eq.energy_parts], eq))
    parts.append((two_lane_dynamics(system) if two_lanes else None) or "")
    parts.append(_KERNELS.replace("PREFIX", pre))
    if nc:
        parts.append(_JOINT_KERNEL.replace("PREFIX", pre))
    parts.append(_LOOPS.replace("PREFIX", pre))
    return "\n".join(parts) + "\n"


#: the C functions a two-lane kernel applies lane by lane (anything else keeps the batch kernels scalar)
_LANE_FUNCTIONS = {"sin": 1, "cos": 1, "tan": 1, "sqrt": 1, "exp": 1, "log": 1, "fabs": 1, "asin": 1, "acos": 1,
                   "atan": 1, "sinh": 1, "cosh": 1, "tanh": 1, "cbrt": 1, "pow": 2, "atan2": 2, "hypot": 2,
                   "fmin": 2, "fmax": 2}


def two_lane_dynamics(system) -> str | None:
    """``dynamics2``: the M*, forcing and q̇ of ``dynamics`` for two states at once in GCC vector
    types (two doubles per SSE2 instruction; the same operations in the same order, lane by lane),
    or None when the code has branches or functions this cannot take (the batch kernels then stay
    scalar)."""
    from ..codegen.c import _Writer

    w = _Writer(system)
    b = system.block("mass", "forcing", "qdot")
    if any(d.kind == "piecewise" for d in b.definitions):
        return None
    # the names of this function (second-lane arrays, the lanes' times), clear of the model's
    taken = set(w.names._used)
    if taken & ({"v2d", "V2"} | {f"l_{fn}" for fn in _LANE_FUNCTIONS}):
        return None

    def free(base: str) -> str:
        while base in taken:
            base += "_"
        taken.add(base)
        return base

    arg = {a: (free(a + "1") if a == "t" else a, free(a + "2")) for a in ("t", "q", "u", "p", "m", "f", "qd")}
    r_ = free("r_")
    body = [f"    const v2d {w.names[sym]} = {{{array}[{i}], {arg[array][1]}[{i}]}};" for array, i, sym in b.inputs]
    if b.uses_t:
        body.append(f"    const v2d t = {{{arg['t'][0]}, {arg['t'][1]}}};")
    body += [f"    const v2d {w.names[d.symbol]} = V2({w.expr(d.expr)});" for d in b.definitions]
    for array, group in (("m", "mass"), ("f", "forcing"), ("qd", "qdot")):
        body += [f"    {{ const v2d {r_} = V2({w.expr(e)}); {array}[{k}] = {r_}[0]; {arg[array][1]}[{k}] = {r_}[1]; }}"
                 for k, e in enumerate(b.outputs[group])]
    text = "\n".join(body)
    calls = set(re.findall(r"\b([A-Za-z_]\w*)\s*\(", text)) - {"V2"}
    if not calls <= set(_LANE_FUNCTIONS) or any(c in text for c in "?<>!&|"):
        return None
    lane = []
    for fn, n in sorted(_LANE_FUNCTIONS.items()):
        a = ", ".join(f"v2d x{j}" for j in range(n))
        lane.append(f"static inline v2d l_{fn}({a}) {{ v2d r = {{"
                    + ", ".join(f"{fn}({', '.join(f'x{j}[{i}]' for j in range(n))})" for i in range(2)) + "}; return r; }")
    macros = [f"#define {fn}({', '.join(f'a{j}' for j in range(n))}) l_{fn}({', '.join(f'V2(a{j})' for j in range(n))})"
              for fn, n in sorted(_LANE_FUNCTIONS.items())]
    return "\n".join([
        "#if defined(__GNUC__) && !defined(__TINYC__)", "#define MFMW_TWO_LANES 1",
        "typedef double v2d __attribute__((vector_size(16)));",
        "/* a number or a pair as a pair (-0.0 + x is x, signed zeros included) */",
        "#define V2(x) ((v2d){-0.0, -0.0} + (x))", *lane, *macros,
        f"static void dynamics2(double {arg['t'][0]}, double {arg['t'][1]}, "
        + ", ".join(f"const double *{a}, const double *{arg[a][1]}" for a in ("q", "u", "p")) + ", "
        + ", ".join(f"double *{a}, double *{arg[a][1]}" for a in ("m", "f", "qd")) + ")",
        "{", "    " + " ".join(f"(void){n};" for a in ("t", "q", "u", "p") for n in arg[a]), text, "}",
        *[f"#undef {fn}" for fn in sorted(_LANE_FUNCTIONS)], "#endif", ""])


def momenta_source(eq: Equations) -> str:
    """A small library of its own for the momenta (built on the first call of ``momenta``)."""
    return "\n".join(["#include <math.h>", "#ifndef M_PI", "#define M_PI 3.14159265358979323846", "#endif",
                      "#ifndef M_E", "#define M_E 2.71828182845904523536", "#endif",
                      f"#define NQ {eq.nq}", f"#define NU {eq.nf}",
                      _extra_kernel("momenta_rows", [eq.momenta], eq), _MOMENTA_KERNEL]) + "\n"


_KERNELS = r"""
static void unpack(const double *m, double *M)
{
    int i, j;
    for (i = 0; i < NU; ++i)
        for (j = 0; j <= i; ++j) M[i * NU + j] = M[j * NU + i] = m[i * (i + 1) / 2 + j];
}

void mfmw_system(long n, const double *t, const double *q, const double *u, const double *p, long ps,
                 double *M, double *f, double *qd)
{
    double m[NU * (NU + 1) / 2];
    long k;
    for (k = 0; k < n; ++k) {
        dynamics(t[k], q + k * NQ, u + k * NU, p + k * ps, m, f + k * NU, qd + k * NQ);
        unpack(m, M + k * NU * NU);
    }
}

void mfmw_mass(long n, const double *t, const double *q, const double *p, long ps, double *M)
{
    long k;
    for (k = 0; k < n; ++k) PREFIX_mass_matrix(t[k], q + k * NQ, p + k * ps, M + k * NU * NU);
}

/* u' for each state; returns -1, or the first state at which M* is not positive definite
   (states in pairs through dynamics2 where the model's code allows) */
long mfmw_accelerations(long n, const double *t, const double *q, const double *u, const double *p, long ps,
                        double *ud)
{
    double m[NU * (NU + 1) / 2], f[NU], qd[NQ > 0 ? NQ : 1];
    long k = 0;
#ifdef MFMW_TWO_LANES
    double m2[NU * (NU + 1) / 2], f2[NU], qd2[NQ > 0 ? NQ : 1];
    for (; k + 1 < n; k += 2) {
        dynamics2(t[k], t[k + 1], q + k * NQ, q + (k + 1) * NQ, u + k * NU, u + (k + 1) * NU, p + k * ps,
                  p + (k + 1) * ps, m, m2, f, f2, qd, qd2);
        if (solve(m, f, ud + k * NU) != 0) return k;
        if (solve(m2, f2, ud + (k + 1) * NU) != 0) return k + 1;
    }
#endif
    for (; k < n; ++k) {
        dynamics(t[k], q + k * NQ, u + k * NU, p + k * ps, m, f, qd);
        if (solve(m, f, ud + k * NU) != 0) return k;
    }
    return -1;
}

long mfmw_rhs(long n, const double *t, const double *q, const double *u, const double *p, long ps, double *yd)
{
    double m[NU * (NU + 1) / 2], f[NU];
    long k = 0;
#ifdef MFMW_TWO_LANES
    double m2[NU * (NU + 1) / 2], f2[NU];
    for (; k + 1 < n; k += 2) {
        double *out = yd + k * NY, *out2 = yd + (k + 1) * NY;
        dynamics2(t[k], t[k + 1], q + k * NQ, q + (k + 1) * NQ, u + k * NU, u + (k + 1) * NU, p + k * ps,
                  p + (k + 1) * ps, m, m2, f, f2, out, out2);
        if (solve(m, f, out + NQ) != 0) return k;
        if (solve(m2, f2, out2 + NQ) != 0) return k + 1;
    }
#endif
    for (; k < n; ++k) {
        double *out = yd + k * NY;
        dynamics(t[k], q + k * NQ, u + k * NU, p + k * ps, m, f, out);
        if (solve(m, f, out + NQ) != 0) return k;
    }
    return -1;
}

/* K = 1/2 u'M_ff u + u'M_fc qd_c + 1/2 qd_c'M_cc qd_c (= 1/2 Xdot' M Xdot, Eq. 38) and U */
void mfmw_energy(long n, const double *t, const double *q, const double *u, const double *p, long ps, double *out)
{
    double M[NU * NU], e[1 + NC * NU + NC * NC + NC];
    long k;
    int i, j;
    for (k = 0; k < n; ++k) {
        const double *uk = u + k * NU, *Mcf = e + 1, *Mcc = e + 1 + NC * NU, *rc = e + 1 + NC * NU + NC * NC;
        double K = 0.0;
        PREFIX_mass_matrix(t[k], q + k * NQ, p + k * ps, M);
        energy_parts(t[k], q + k * NQ, uk, p + k * ps, e);
        for (i = 0; i < NU; ++i) {
            double s = 0.0;
            for (j = 0; j < NU; ++j) s += M[i * NU + j] * uk[j];
            K += 0.5 * uk[i] * s;
        }
        for (i = 0; i < NC; ++i) {
            double s = 0.0;
            for (j = 0; j < NU; ++j) s += Mcf[i * NU + j] * uk[j];
            for (j = 0; j < NC; ++j) s += 0.5 * Mcc[i * NC + j] * rc[j];
            K += rc[i] * s;
        }
        (void)Mcf; (void)Mcc; (void)rc;
        out[2 * k] = K;
        out[2 * k + 1] = e[0];
    }
}

/* One state, for calls from Python: what = 0 u', 1 M*, 2 forcing, 3 M* and forcing, 4 [q', u'].
   Returns -1; -2 when an input is not finite (the caller then reports which); or 0 when M* is singular. */
long mfmw_one(long what, double t, const double *q, const double *u, const double *p, double *a, double *b)
{
    double m[NU * (NU + 1) / 2], f[NU], qd[NQ > 0 ? NQ : 1];
    int i;
    if (!isfinite(t)) return -2;
    for (i = 0; i < NQ; ++i) if (!isfinite(q[i])) return -2;
    if (what == 4) {
        /* [q', u'] into a */
        for (i = 0; i < NU; ++i) if (!isfinite(u[i])) return -2;
        dynamics(t, q, u, p, m, f, a);
        return solve(m, f, a + NQ) != 0 ? 0 : -1;
    }
    if (what != 1) for (i = 0; i < NU; ++i) if (!isfinite(u[i])) return -2;
    switch (what) {
    case 0:
        dynamics(t, q, u, p, m, f, qd);
        return solve(m, f, a) != 0 ? 0 : -1;
    case 1:
        PREFIX_mass_matrix(t, q, p, a);
        return -1;
    case 2:
        PREFIX_forcing(t, q, u, p, a);
        return -1;
    case 3:
        dynamics(t, q, u, p, m, b, qd);
        unpack(m, a);
        return -1;
    default:
        return -1;
    }
}

/* mfmw_one on a work buffer [q (NQ) | u (NU) | p (NP) | a (max(NU*NU, NY)) | b (NU) | what | t]
   (one pointer argument: the cheapest call through an FFI); _accelerations and _rhs: what fixed */
static long call_work(long what, double *w)
{
    enum { NA = NU * NU > NY ? NU * NU : NY, END = NQ + NU + NP + NA + NU };
    return mfmw_one(what, w[END + 1], w, w + NQ, w + NQ + NU, w + NQ + NU + NP, w + NQ + NU + NP + NA);
}

long mfmw_call(double *w)
{
    enum { NA = NU * NU > NY ? NU * NU : NY, END = NQ + NU + NP + NA + NU };
    return call_work((long)w[END], w);
}

long mfmw_call_accelerations(double *w) { return call_work(0, w); }

long mfmw_call_rhs(double *w) { return call_work(4, w); }

void mfmw_prescribed(long n, const double *t, const double *p, long ps, double *out)
{
    long k;
    for (k = 0; k < n; ++k) PREFIX_prescribed(t[k], p + k * ps, out + 3 * NC * k);
}
"""

_JOINT_KERNEL = r"""
void mfmw_joint(long n, const double *t, const double *q, const double *u, const double *p, long ps, double *out)
{
    long k;
    for (k = 0; k < n; ++k) joint_rows(t[k], q + k * NQ, u + k * NU, p + k * ps, out + (NC * NU + NC) * k);
}
"""

_MOMENTA_KERNEL = r"""
void mfmw_momenta(long n, const double *t, const double *q, const double *u, const double *p, long ps, double *out)
{
    long k;
    for (k = 0; k < n; ++k) momenta_rows(t[k], q + k * NQ, u + k * NU, p + k * ps, out + 6 * k);
}
"""

# The loops repeat the arithmetic of mfm_sym.simulation.integrators operation by operation on the
# whole state z = [q, u] (the rotation entries of a stage are overwritten by R0 exp(...)).
_LOOPS = r"""
static void rot_times_exp(const double *R0, const double *w, double dt, double *R)
{
    double E[9];
    int i, j, k;
    PREFIX_exp_so3(w, dt, E);
    for (i = 0; i < 3; ++i)
        for (k = 0; k < 3; ++k) {
            double s = 0.0;
            for (j = 0; j < 3; ++j) s += R0[3 * i + j] * E[3 * j + k];
            R[3 * i + k] = s;
        }
}

/* phi' for R = R0 exp(phi~) and body angular velocity w (mfm_sym.simulation.integrators.dexp_inv_body) */
static void dexp_inv_body(const double *phi, const double *w, double *out)
{
    const double th2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    double c, Pw[3], PPw[3];
    if (th2 < 1e-6) c = 1.0 / 12.0 + th2 / 720.0 + th2 * th2 / 30240.0;
    else {
        const double th = sqrt(th2);
        c = (1.0 - 0.5 * th / tan(0.5 * th)) / th2;
    }
    Pw[0] = phi[1] * w[2] - phi[2] * w[1];
    Pw[1] = phi[2] * w[0] - phi[0] * w[2];
    Pw[2] = phi[0] * w[1] - phi[1] * w[0];
    PPw[0] = phi[1] * Pw[2] - phi[2] * Pw[1];
    PPw[1] = phi[2] * Pw[0] - phi[0] * Pw[2];
    PPw[2] = phi[0] * Pw[1] - phi[1] * Pw[0];
    out[0] = w[0] + 0.5 * Pw[0] + c * PPw[0];
    out[1] = w[1] + 0.5 * Pw[1] + c * PPw[1];
    out[2] = w[2] + 0.5 * Pw[2] + c * PPw[2];
}

static unsigned char is_rot[NY];

static void mark_rotations(void)
{
    int r, i;
    memset(is_rot, 0, sizeof is_rot);
    for (r = 0; r < NROT; ++r)
        for (i = 0; i < 9; ++i) is_rot[rot_index[r][0] + i] = 1;
}

/* s = z + c k on the vector part; rotation entries from R (NROT blocks of 9) */
static void stage_state(const double *z, double c, const double *k, const double *R, double *s)
{
    int i, r;
    for (i = 0; i < NY; ++i) if (!is_rot[i]) s[i] = z[i] + c * k[i];
    for (r = 0; r < NROT; ++r)
        for (i = 0; i < 9; ++i) s[rot_index[r][0] + i] = R[9 * r + i];
}

static int rk4(double t, double h, double *z, const double *p)
{
    double k1[NY], k2[NY], k3[NY], k4[NY], s[NY];
    const double a = 0.5 * h, c = h / 6.0;
    int i, err;
    if ((err = PREFIX_rhs(t, z, p, k1)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = z[i] + a * k1[i];
    if ((err = PREFIX_rhs(t + 0.5 * h, s, p, k2)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = z[i] + a * k2[i];
    if ((err = PREFIX_rhs(t + 0.5 * h, s, p, k3)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = z[i] + h * k3[i];
    if ((err = PREFIX_rhs(t + h, s, p, k4)) != 0) return err;
    for (i = 0; i < NY; ++i) z[i] = z[i] + c * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return 0;
}

static int midpoint(double t, double h, double *z, const double *p)
{
    double k1[NY], k2[NY], k3[NY], k4[NY], s[NY], z1[NY];
    double half[9 * (NROT > 0 ? NROT : 1)], full[9 * (NROT > 0 ? NROT : 1)], w[3];
    const double a = 0.5 * h, c = h / 6.0;
    int i, r, err;
    for (r = 0; r < NROT; ++r) {
        rot_times_exp(z + rot_index[r][0], z + NQ + rot_index[r][1], 0.5 * h, half + 9 * r);
        rot_times_exp(z + rot_index[r][0], z + NQ + rot_index[r][1], h, full + 9 * r);
    }
    if ((err = PREFIX_rhs(t, z, p, k1)) != 0) return err;
    stage_state(z, a, k1, half, s);
    if ((err = PREFIX_rhs(t + 0.5 * h, s, p, k2)) != 0) return err;
    stage_state(z, a, k2, half, s);
    if ((err = PREFIX_rhs(t + 0.5 * h, s, p, k3)) != 0) return err;
    stage_state(z, h, k3, full, s);
    if ((err = PREFIX_rhs(t + h, s, p, k4)) != 0) return err;
    for (i = 0; i < NY; ++i) z1[i] = is_rot[i] ? z[i] : z[i] + c * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    for (r = 0; r < NROT; ++r) {
        const double *w0 = z + NQ + rot_index[r][1], *w1 = z1 + NQ + rot_index[r][1];
        for (i = 0; i < 3; ++i) w[i] = 0.5 * (w0[i] + w1[i]);
        rot_times_exp(z + rot_index[r][0], w, h, z1 + rot_index[r][0]);
    }
    memcpy(z, z1, sizeof z1);
    return 0;
}

/* one stage of RKMK4: phi = a K_prev, R = R0 exp(phi~), s = z + a F_prev (vector part), F = rhs(t, s),
   K = dexp_inv(phi, omega(s)) */
static int lie_stage(double t, const double *z, double a, const double *Fp, const double *Kp, const double *p,
                     double *F, double *K, double *s)
{
    enum { NR = NROT > 0 ? NROT : 1 };
    double ph[3 * NR], R[9 * NR];
    int i, r, err;
    for (r = 0; r < NROT; ++r) {
        for (i = 0; i < 3; ++i) ph[3 * r + i] = a * Kp[3 * r + i];
        rot_times_exp(z + rot_index[r][0], ph + 3 * r, 1.0, R + 9 * r);
    }
    stage_state(z, a, Fp, R, s);
    if ((err = PREFIX_rhs(t, s, p, F)) != 0) return err;
    for (r = 0; r < NROT; ++r) dexp_inv_body(ph + 3 * r, s + NQ + rot_index[r][1], K + 3 * r);
    return 0;
}

static int lie_rk4(double t, double h, double *z, const double *p)
{
    enum { NR = NROT > 0 ? NROT : 1 };
    double F1[NY], F2[NY], F3[NY], F4[NY], s[NY], z1[NY];
    double K1[3 * NR], K2[3 * NR], K3[3 * NR], K4[3 * NR], ph[3 * NR];
    const double a = 0.5 * h, c = h / 6.0;
    int i, r, err;
    if ((err = PREFIX_rhs(t, z, p, F1)) != 0) return err;
    for (r = 0; r < NROT; ++r)
        for (i = 0; i < 3; ++i) K1[3 * r + i] = z[NQ + rot_index[r][1] + i];
    if ((err = lie_stage(t + 0.5 * h, z, a, F1, K1, p, F2, K2, s)) != 0) return err;
    if ((err = lie_stage(t + 0.5 * h, z, a, F2, K2, p, F3, K3, s)) != 0) return err;
    if ((err = lie_stage(t + h, z, h, F3, K3, p, F4, K4, s)) != 0) return err;
    for (i = 0; i < NY; ++i) z1[i] = is_rot[i] ? z[i] : z[i] + c * (F1[i] + 2.0 * F2[i] + 2.0 * F3[i] + F4[i]);
    for (r = 0; r < NROT; ++r) {
        for (i = 0; i < 3; ++i) ph[3 * r + i] = c * (K1[3 * r + i] + 2.0 * K2[3 * r + i] + 2.0 * K3[3 * r + i] + K4[3 * r + i]);
        rot_times_exp(z + rot_index[r][0], ph + 3 * r, 1.0, z1 + rot_index[r][0]);
    }
    memcpy(z, z1, sizeof z1);
    return 0;
}

/* n fixed steps of dt from t0 (the last one shortened to end at t_end), z updated in place;
   records t and z at t0 and after every record-th step and the last one into ts, zs.
   Returns 0; 1 + index of the speed with a non-positive Cholesky pivot (M* singular);
   or -1 when the state became non-finite. *t_fail: the time of the failing step. */
long mfmw_simulate(long method, long n, double t0, double dt, double t_end, long record, const double *p,
                   double *z, double *ts, double *zs, double *t_fail)
{
    long k, nrec = 0;
    int i, err = 0;
    mark_rotations();
    ts[0] = t0;
    memcpy(zs, z, sizeof(double) * NY);
    nrec = 1;
    for (k = 0; k < n; ++k) {
        const double t = t0 + k * dt, h = k < n - 1 ? dt : t_end - t;
        *t_fail = t;
        err = method == 0 ? rk4(t, h, z, p) : method == 1 ? midpoint(t, h, z, p) : lie_rk4(t, h, z, p);
        if (err != 0) return err;
        for (i = 0; i < NY; ++i)
            if (!isfinite(z[i])) { *t_fail = t + h; return -1; }
        if ((k + 1) % record == 0 || k == n - 1) {
            ts[nrec] = k < n - 1 ? t0 + (k + 1) * dt : t_end;
            memcpy(zs + nrec * NY, z, sizeof(double) * NY);
            ++nrec;
        }
    }
    return 0;
}
"""


class CompiledModel(NumericBackend):
    """The numeric interface of a derived model, evaluated by its generated C in a shared library."""

    backend = "c"
    #: the path that computes u̇ (:meth:`mfm_sym.DerivedModel.compile`): Eq. 61 written out
    dynamics = "explicit"

    def __init__(self, derived, *, cache_dir=None, opt: str = "-O2"):
        from ..codegen import system_of

        super().__init__(derived.numeric_equations)
        name = self.model.name
        with stage(f"model {name!r}: generate C (cse)"):
            system = system_of(derived)
            source = library_source(derived, system)
        self.source = source
        lib_name = "mfm_" + "".join(c if c.isalnum() else "_" for c in name)
        with stage(f"model {name!r}: compile C ({opt})"):
            try:
                self.path, self.built = build_library(source, lib_name, cache_dir=cache_dir, opt=opt)
            except BuildError as exc:
                # a compiler that refuses the vector extension still gets the scalar library
                if "#define MFMW_TWO_LANES" not in source or not str(exc).startswith("compiling the C code"):
                    raise
                self.source = source = library_source(derived, system, two_lanes=False)
                self.path, self.built = build_library(source, lib_name, cache_dir=cache_dir, opt=opt)
        lib = ctypes.CDLL(str(self.path))
        self._lib = lib
        sig = {
            "mfmw_system": (None, [_I, _D, _D, _D, _D, _I, _D, _D, _D]),
            "mfmw_mass": (None, [_I, _D, _D, _D, _I, _D]),
            "mfmw_accelerations": (_I, [_I, _D, _D, _D, _D, _I, _D]),
            "mfmw_rhs": (_I, [_I, _D, _D, _D, _D, _I, _D]),
            "mfmw_energy": (None, [_I, _D, _D, _D, _D, _I, _D]),
            "mfmw_prescribed": (None, [_I, _D, _D, _I, _D]),
            "mfmw_simulate": (_I, [_I, _I, _F, _F, _F, _I, _D, _D, _D, _D, _D]),
        }
        if self._nc:
            sig["mfmw_joint"] = (None, [_I, _D, _D, _D, _D, _I, _D])
        self._c = {}
        for fname, (res, args) in sig.items():
            f = getattr(lib, fname)
            f.restype, f.argtypes = res, args
            self._c[fname[5:]] = f
        self._np = len(self.parameters)
        self._opt = opt
        call = lib.mfmw_call
        call.restype, call.argtypes = _I, [_D]
        self._c_call = call
        self._fast_p: dict = {}
        self._lock = threading.Lock()
        self._loaded = None  # the parameter vector now in the work buffer
        nq, nf, npar = self._nq, self._nf, self._np
        self._qshape, self._ushape, self._yshape = (nq,), (nf,), (nq + nf,)
        na = max(nf * nf, nq + nf)
        self._work = np.zeros(nq + nf + npar + na + nf + 2)
        self._i_what = nq + nf + npar + na + nf
        self._i_t = self._i_what + 1
        self._wp = self._work.ctypes.data
        o = nq + nf + npar
        self._slices = (slice(0, nq), slice(nq, nq + nf), slice(nq + nf, o))
        self._sa, self._sb = slice(o, o + na), slice(o + na, o + na + nf)
        self._last_bound = None
        one = ctypes.PyDLL(str(self.path))  # single states: a call this short is cheaper holding the GIL
        self._c_one = {}
        for what in ("accelerations", "rhs"):
            f = getattr(one, "mfmw_call_" + what)
            f.restype, f.argtypes = _I, [_D]
            self._c_one[what] = f

    # ------------------------------------------------------------------ one state from Python, fast
    # A call with t a number, q and u numeric vectors of the right length and the parameter dict of
    # the last call is copied into this object's work buffer [q | u | p | a | b] and goes straight to
    # C (which checks that the inputs are finite), under a lock so that threads may share the object.
    # Anything else, and any error, takes the general path of NumericBackend, which checks and explains.
    def _run(self, what: int, t_val, q, u, pv) -> bool:
        """Copy the inputs in and call C; True when it returned a result (in the buffer's a, b)."""
        w, (sq, su, sp_) = self._work, self._slices
        w[sq] = q
        if u is not None:
            w[su] = u
        if self._loaded is not pv:
            w[sp_] = pv
            self._loaded = pv
        w[self._i_what] = what
        w[self._i_t] = t_val
        return self._c_call(self._wp) == -1

    def bind(self, p) -> "CompiledBound":
        """The numeric functions with the parameters ``p`` fixed (:meth:`NumericBackend.bind`); its
        ``accelerations(t, q, u)`` and ``rhs(t, y)`` are the fastest single-state calls from Python."""
        return CompiledBound(self, p)

    def _bound(self, p):
        """The bound functions of the parameter dict of this call (kept for the next call while the
        same dict holds the same values), or None for a dict with callables or not a dict."""
        last = self._last_bound
        if last is not None and last.source is p and last.p == p:
            return last
        if type(p) is not dict or any(callable(v) for v in p.values()):
            return None
        b = CompiledBound(self, p)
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

    def mass_matrix(self, t_val, q, p):
        pv = self._fast("mass_matrix", t_val, q, None, p, array=True)
        if pv is not None:
            with self._lock:
                if self._run(1, t_val, q, None, pv):
                    return self._work[self._sa][: self._nf * self._nf].reshape(self._nf, self._nf).copy()
        return super().mass_matrix(t_val, q, p)

    def forcing(self, t_val, q, u, p):
        pv = self._fast("forcing", t_val, q, u, p, array=True)
        if pv is not None:
            with self._lock:
                if self._run(2, t_val, q, u, pv):
                    return self._work[self._sa][: self._nf].copy()
        return super().forcing(t_val, q, u, p)

    def mass_matrix_and_forcing(self, t_val, q, u, p):
        pv = self._fast("mass_matrix_and_forcing", t_val, q, u, p, array=True)
        if pv is not None:
            with self._lock:
                if self._run(3, t_val, q, u, pv):
                    w, n = self._work, self._nf
                    return w[self._sa][: n * n].reshape(n, n).copy(), w[self._sb].copy()
        return super().mass_matrix_and_forcing(t_val, q, u, p)

    # ------------------------------------------------------------------ kernels

    def _call(self, name, T, Q, U, P, out_shape):
        out = np.empty(out_shape)
        ps = self._stride(P)
        args = [len(T), T.ctypes.data, Q.ctypes.data]
        if U is not None:
            args.append(U.ctypes.data)
        args += [P.ctypes.data, ps, out.ctypes.data]
        res = self._c[name](*args)
        return out, res

    def _stride(self, P: np.ndarray) -> int:
        # a broadcast parameter array (every row the same) is passed as one row
        return 0 if P.strides[0] == 0 else self._np

    def _k_system(self, T, Q, U, P):
        N, n = len(T), self._nf
        M, f, qd = np.empty((N, n, n)), np.empty((N, n)), np.empty((N, self._nq))
        self._c["system"](N, T.ctypes.data, Q.ctypes.data, U.ctypes.data, P.ctypes.data, self._stride(P),
                          M.ctypes.data, f.ctypes.data, qd.ctypes.data)
        return M, f, qd

    def _k_mass(self, T, Q, P):
        N, n = len(T), self._nf
        M = np.empty((N, n, n))
        self._c["mass"](N, T.ctypes.data, Q.ctypes.data, P.ctypes.data, self._stride(P), M.ctypes.data)
        return M

    def _k_accelerations(self, T, Q, U, P):
        out, bad = self._call("accelerations", T, Q, U, P, (len(T), self._nf))
        return out, bad

    def _k_rhs(self, T, Q, U, P):
        return self._call("rhs", T, Q, U, P, (len(T), self._nq + self._nf))

    def _k_joint(self, T, Q, U, P):
        nc, nf, N = self._nc, self._nf, len(T)
        flat, _ = self._call("joint", T, Q, U, P, (N, nc * nf + nc))
        return flat[:, : nc * nf].reshape(N, nc, nf), flat[:, nc * nf:]

    def _k_energy(self, T, Q, U, P):
        return self._call("energy", T, Q, U, P, (len(T), 2))[0]

    def _k_momenta(self, T, Q, U, P):
        if "momenta" not in self._c:
            with stage(f"model {self.model.name!r}: compile the momenta"):
                path, _ = build_library(momenta_source(self.equations), self.path.stem.rsplit("-", 1)[0] + "_momenta",
                                        cache_dir=self.path.parent, opt=self._opt)
            f = ctypes.CDLL(str(path)).mfmw_momenta
            f.restype, f.argtypes = None, [_I, _D, _D, _D, _D, _I, _D]
            self._c["momenta"] = f
        return self._call("momenta", T, Q, U, P, (len(T), 6))[0]

    def _k_prescribed(self, T, P):
        out = np.empty((len(T), self._nc, 3))
        self._c["prescribed"](len(T), T.ctypes.data, P.ctypes.data, self._stride(P), out.ctypes.data)
        return out

    # ------------------------------------------------------------------ whole simulations
    def simulate_fixed(self, method: str, t0: float, t_end: float, dt: float, z0, p, record_every: int = 1):
        """Integrate in C with fixed steps (the loop of :func:`mfm_sym.simulation.integrate_fixed`);
        returns (t, z, n_steps). Parameters must be numbers (a callable of t cannot be compiled in)."""
        from ..simulation.integrators import SimulationError, _grid
        from .interface import SingularMassMatrixError

        if method not in SIMULATION_METHODS:
            raise SimulationError(f"the compiled backend integrates {', '.join(SIMULATION_METHODS)}, not {method!r}")
        calls = sorted(n for n, v in p.items() if callable(v))
        if calls:
            raise ParameterError(f"model {self.model.name!r}: parameter(s) {', '.join(calls)} are Python callables "
                                 "of t, which a simulation in C cannot call; give numbers, write the time "
                                 "dependence into the model (a symbolic expression of t, or a prescribed "
                                 "motion), or use backend='python'")
        if not isinstance(record_every, int) or record_every < 1:
            raise SimulationError(f"record_every must be a positive integer, got {record_every!r}")
        n = _grid(t0, t_end, dt)
        pv = np.array(self.parameter_vector(p, t0, "rhs"), dtype=float)
        z = np.array(z0, dtype=float).reshape(-1)
        ny = self._nq + self._nf
        if z.shape != (ny,):
            raise SimulationError(f"initial state needs {ny} values, got shape {np.shape(z0)}")
        if not np.all(np.isfinite(z)):
            raise StateError(f"model {self.model.name!r}: the initial state is not finite")
        nrec = n // record_every + (1 if n % record_every else 0) + 1
        ts, zs, t_fail = np.empty(nrec), np.empty((nrec, ny)), np.zeros(1)
        err = self._c["simulate"](SIMULATION_METHODS[method], n, float(t0), float(dt), float(t_end), record_every,
                                  pv.ctypes.data, z.ctypes.data, ts.ctypes.data, zs.ctypes.data, t_fail.ctypes.data)
        if err == -1:
            raise SimulationError(f"model {self.model.name!r}: the state became non-finite at t = {t_fail[0]:.6g} "
                                  f"({method}, dt = {dt}); try a smaller dt")
        if err != 0:
            raise SingularMassMatrixError(f"model {self.model.name!r}: at t = {t_fail[0]:.6g} " +
                                          self.explain_singular(float(t_fail[0]), z[: self._nq], p))
        return ts, zs, n


class SingleStateBound(BoundParameters):
    """The single-state calls of a bound library (explicit or recursive): ``accelerations(t, q, u)``
    and ``rhs(t, y)`` of one state — t a number, q, u (or y) float64 vectors of the right length — go
    through the extension of :mod:`mfm_sym.numeric.fastcall`, or else copy the state into this object's
    work buffer, which holds the parameter vector since binding, and call C with its address (which
    checks that the inputs are finite) under a lock, so that threads may share the object. Anything
    else, and any error (missing parameters, a NaN, a singular M*), takes the general path, which
    checks and explains. A subclass lays out the buffer and calls ``_attach``."""

    def _attach(self, w: np.ndarray, nq: int, nf: int, out: int, t_index: int, c_acc, c_rhs) -> None:
        """The work buffer ``w``: q, u (= y) from 0, the output from ``out``, t at ``t_index``; the C
        functions (None where the parameters do not allow the fast path)."""
        self._qs, self._us, self._ys = (nq,), (nf,), (nq + nf,)
        self._w, self._q, self._u, self._y = w, w[:nq], w[nq: nq + nf], w[: nq + nf]
        self._a, self._ay = w[out: out + nf], w[out: out + nq + nf]
        self._it = t_index
        self._wp = w.ctypes.data
        self._lock = threading.Lock()
        self._c_acc, self._c_rhs = c_acc, c_rhs
        # the same calls without ctypes, on a buffer of their own (None where the extension is unavailable)
        wf = self._wf = w.copy()
        self._fast_acc = single_caller(c_acc, wf, t_index, (out, nf), [(0, nq), (nq, nf)]) \
            if c_acc is not None else None
        self._fast_rhs = single_caller(c_rhs, wf, t_index, (out, nq + nf), [(0, nq + nf)]) \
            if c_rhs is not None else None

    # accelerations and rhs are written out alike rather than through a shared helper: a further
    # Python call would cost a tenth of the whole call
    def accelerations(self, t_val, q, u) -> np.ndarray:
        f = self._fast_acc
        if f is not None:
            a = f(t_val, q, u)
            if a is not None:
                return a
        c = self._c_acc
        if c is not None and type(q) is _ND and type(u) is _ND and q.dtype is _F64 and u.dtype is _F64 \
                and q.shape == self._qs and u.shape == self._us and type(t_val) in _T:
            lock = self._lock
            lock.acquire()
            try:
                self._q[...] = q
                self._u[...] = u
                self._w[self._it] = t_val
                if c(self._wp) == -1:
                    return self._a.copy()
            finally:
                lock.release()
        return NumericBackend.accelerations(self.backend, t_val, q, u, self.p)

    def rhs(self, t_val, y) -> np.ndarray:
        f = self._fast_rhs
        if f is not None:
            a = f(t_val, y)
            if a is not None:
                return a
        c = self._c_rhs
        if c is not None and type(y) is _ND and y.dtype is _F64 and y.shape == self._ys and type(t_val) in _T:
            lock = self._lock
            lock.acquire()
            try:
                self._y[...] = y
                self._w[self._it] = t_val
                if c(self._wp) == -1:
                    return self._ay.copy()
            finally:
                lock.release()
        return NumericBackend.rhs(self.backend, t_val, y, self.p)


class CompiledBound(SingleStateBound):
    """The compiled functions with the parameters fixed (:meth:`CompiledModel.bind`); single states as
    :class:`SingleStateBound` says."""

    source = None  # the dict bound, when the backend keeps this object for calls with that dict

    def __init__(self, backend: CompiledModel, p):
        super().__init__(backend, p)
        ok = set()
        if not any(callable(v) for v in self.p.values()):
            for fn in ("accelerations", "rhs"):
                try:
                    pv = backend.parameter_vector(self.p, 0.0, fn)
                except ParameterError:
                    continue
                ok.add(fn)
        w = np.zeros(len(backend._work))
        if ok:
            w[backend._slices[2]] = pv
        self._attach(w, backend._nq, backend._nf, backend._sa.start, backend._i_t,
                     backend._c_one["accelerations"] if "accelerations" in ok else None,
                     backend._c_one["rhs"] if "rhs" in ok else None)


def compile_model(derived, *, cache_dir=None, opt: str = "-O2") -> CompiledModel:
    """The :class:`CompiledModel` of a derived model (see :meth:`mfm_sym.DerivedModel.compile`)."""
    return CompiledModel(derived, cache_dir=cache_dir, opt=opt)
