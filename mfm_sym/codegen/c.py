"""C99 target: a header and a source file, with no allocation anywhere.

Every array is the caller's (``double p[]`` in the documented order, outputs written into
caller buffers); the steppers keep a few state-sized scratch arrays on the stack. u̇ comes
from a Cholesky factorisation of M* written out in the source (M* is symmetric positive
definite for any model whose free speeds all carry inertia). Functions that solve for u̇
return 0, or 1 + the index of the essential velocity whose Cholesky pivot was not positive.
Compiles cleanly with ``gcc -std=c99 -Wall -Wextra -Werror``; link with ``-lm``.
"""

from __future__ import annotations

from .header import comment_block, header_lines
from .naming import identifier
from .system import System
from .writer import StatementWriter

__all__ = ["generate_c", "c_prefix"]

_TEMPLATE_NAMES = {
    "t", "q", "u", "p", "y", "dt", "M", "m", "f", "qd", "out", "ydot", "y_next", "state", "E", "w",
    "R", "rpy", "i", "j", "k", "err", "ud", "y0",
}


def c_prefix(system: System) -> str:
    """``mfm_<model>``: the prefix of every exported C name."""
    return "mfm_" + identifier(system.name)


class _Writer(StatementWriter):
    language, title, nan = "c", "C", "NAN"
    otherwise, branch_end, chain_end = "else {", "}", "}"

    def __init__(self, system: System):
        super().__init__(system, _TEMPLATE_NAMES)

    def read(self, name: str, array: str, i: int) -> str:
        return f"const double {name} = {array}[{i}];"

    def constant(self, name: str, code: str) -> str:
        return f"const double {name} = {code};"

    def assign(self, name: str, code: str) -> str:
        return f"{name} = {code};"

    def declare(self, name: str) -> str:
        return f"double {name};"

    def branch(self, first: bool, condition: str) -> str:
        return f"{'if' if first else 'else if'} ({condition}) {{"


def _void(*args: str) -> str:
    return "    " + " ".join(f"(void){a};" for a in args)


def generate_c(system: System) -> dict[str, str]:
    """``{"mfm_<model>.h": header, "mfm_<model>.c": source}``."""
    s = system
    w = _Writer(s)
    pre = c_prefix(s)
    P = pre.upper()
    n, nq, ny = s.nu, s.nq, s.nq + s.nu
    functions = [
        f"void {pre}_prescribed(double t, const double *p, double *out);  out[3k..3k+2] = value, rate, acceleration",
        f"void {pre}_mass_matrix(double t, const double *q, const double *p, double *M);  M: NU*NU, row-major",
        f"void {pre}_forcing(double t, const double *q, const double *u, const double *p, double *f);  f: NU",
        f"void {pre}_qdot(double t, const double *q, const double *u, const double *p, double *qd);  qd: NQ",
        f"int {pre}_rhs(double t, const double *y, const double *p, double *ydot);  ydot: NY",
        f"int {pre}_rk4_step(double t, const double *y, double dt, const double *p, double *y_next);",
        f"int {pre}_so3_step(double t, const double *y, double dt, const double *p, double *y_next);",
        f"int {pre}_step(double *state, double t, double dt, const double *p);  in place (so3_step)",
        f"void {pre}_exp_so3(const double *w, double dt, double *E);  E = exp(dt w~), 9 numbers row-major",
        f"void {pre}_roll_pitch_yaw(const double *R, double *rpy);  R = R3(yaw) R2(pitch) R1(roll)",
        "The int functions return 0, or 1 + the index in u of the essential velocity at which the",
        "Cholesky factorisation of M* met a pivot that is not positive (M* singular: a speed that moves",
        "only massless bodies, or parameters that are not physical). y_next may be the same array as y.",
        "No function allocates memory; the steppers use a few arrays of NY doubles on the stack.",
        f"Sizes and indices: {P}_NQ, {P}_NU, {P}_NY, {P}_NP, {P}_P_<name>, {P}_Q_<name>, {P}_U_<name>.",
    ]
    head = header_lines(s, title=f"{pre}.h / {pre}.c", language="c", index=lambda a, i: f"{a}[{i}]",
                        functions=functions)
    comment = comment_block([line.replace("*/", "* /") for line in head], " * ", first="/*", last=" */")

    # ------------------------------------------------------------------ header file
    H = [comment.rstrip("\n"), f"#ifndef {P}_H", f"#define {P}_H", "", "#ifdef __cplusplus", 'extern "C" {', "#endif", ""]
    H += [f"#define {P}_NQ {nq}", f"#define {P}_NU {n}", f"#define {P}_NY {ny}", f"#define {P}_NP {s.np}",
          f"#define {P}_NPRESCRIBED {len(s.prescribed)}", f"#define {P}_NROTATIONS {len(s.rotations)}", ""]
    for tag, entries in (("Q", s.coordinates), ("U", s.speeds), ("P", s.parameters)):
        used: set[str] = set()
        for i, e in enumerate(entries):
            macro = f"{P}_{tag}_{identifier(e.name)}"
            while macro in used:
                macro += "_"
            used.add(macro)
            H.append(f"#define {macro} {i}")
        if entries:
            H.append("")
    H += [
        "/* names of q, u and p entries, in order, each list ending with a null pointer */",
        f"extern const char *const {pre}_coordinate_names[];",
        f"extern const char *const {pre}_speed_names[];",
        f"extern const char *const {pre}_parameter_names[];",
        "",
        f"void {pre}_prescribed(double t, const double *p, double *out);",
        f"void {pre}_mass_matrix(double t, const double *q, const double *p, double *M);",
        f"void {pre}_forcing(double t, const double *q, const double *u, const double *p, double *f);",
        f"void {pre}_qdot(double t, const double *q, const double *u, const double *p, double *qd);",
        f"int {pre}_rhs(double t, const double *y, const double *p, double *ydot);",
        f"int {pre}_rk4_step(double t, const double *y, double dt, const double *p, double *y_next);",
        f"int {pre}_so3_step(double t, const double *y, double dt, const double *p, double *y_next);",
        f"int {pre}_step(double *state, double t, double dt, const double *p);",
        f"void {pre}_exp_so3(const double *w, double dt, double *E);",
        f"void {pre}_roll_pitch_yaw(const double *R, double *rpy);",
        "",
        "#ifdef __cplusplus",
        "}",
        "#endif",
        "",
        f"#endif /* {P}_H */",
    ]

    # ------------------------------------------------------------------ source file
    C = [comment.rstrip("\n"), f'#include "{pre}.h"', "", "#include <math.h>", "",
         "#ifndef M_PI", "#define M_PI 3.14159265358979323846", "#endif",
         "#ifndef M_E", "#define M_E 2.71828182845904523536", "#endif", "",
         f"#define NQ {P}_NQ", f"#define NU {P}_NU", f"#define NY {P}_NY", ""]
    for what, entries in (("coordinate", s.coordinates), ("speed", s.speeds), ("parameter", s.parameters)):
        items = ", ".join(f'"{e.name}"' for e in entries)
        C.append(f"const char *const {pre}_{what}_names[] = {{{items + ', ' if items else ''}0}};")
    C.append("")

    b = s.block("prescribed")
    C += [f"void {pre}_prescribed(double t, const double *p, double *out)", "{", _void("t", "p", "out"), *w.body(b)]
    C += [f"    out[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["prescribed"])]
    C += ["}", ""]

    b = s.block("mass")
    C += [f"void {pre}_mass_matrix(double t, const double *q, const double *p, double *M)", "{",
          _void("t", "q", "p"), *w.body(b)]
    for (i, j), e in zip(s.mass_lower, b.outputs["mass"]):
        C.append(f"    M[{i * n + j}] = {w.expr(e)};")
        if i != j:
            C.append(f"    M[{j * n + i}] = M[{i * n + j}];")
    C += ["}", ""]

    b = s.block("forcing")
    C += [f"void {pre}_forcing(double t, const double *q, const double *u, const double *p, double *f)", "{",
          _void("t", "q", "u", "p"), *w.body(b)]
    C += [f"    f[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["forcing"])]
    C += ["}", ""]

    b = s.block("qdot")
    C += [f"void {pre}_qdot(double t, const double *q, const double *u, const double *p, double *qd)", "{",
          _void("t", "q", "u", "p"), *w.body(b)]
    C += [f"    qd[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["qdot"])]
    C += ["}", ""]

    b = s.block("mass", "forcing", "qdot")
    C += ["/* M* (lower triangle, row by row), forcing and dq/dt, sharing the common subexpressions */",
          "static void dynamics(double t, const double *q, const double *u, const double *p,",
          "                     double *m, double *f, double *qd)", "{", _void("t", "q", "u", "p"), *w.body(b)]
    C += [f"    m[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["mass"])]
    C += [f"    f[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["forcing"])]
    C += [f"    qd[{k}] = {w.expr(e)};" for k, e in enumerate(b.outputs["qdot"])]
    C += ["}", ""]
    C += (_unrolled_solve(n) if n <= _UNROLL_MAX else _LOOP_SOLVE).splitlines()
    C += _STEPPERS.replace("PREFIX", pre).splitlines()
    if s.rotations:
        rot = ", ".join(f"{{{r.q_offset}, {r.u_offset}}}" for r in s.rotations)
        C += _SO3.replace("PREFIX", pre).replace("NROT", str(len(s.rotations))).replace("ROTLIST", rot).splitlines()
    else:
        C += _SO3_ALIAS.replace("PREFIX", pre).splitlines()
    C += _LIE.replace("PREFIX", pre).splitlines()
    return {f"{pre}.h": "\n".join(H) + "\n", f"{pre}.c": "\n".join(C).rstrip("\n") + "\n"}


_UNROLL_MAX = 16  # up to this many speeds the Cholesky solve is written out line by line


def _unrolled_solve(n: int) -> str:
    """Cholesky M* = L Lᵀ and the two triangular solves as straight-line code (reciprocal pivots)."""
    def m(i, j):
        return f"m[{i * (i + 1) // 2 + j}]"

    out = ["/* Solve M* ud = f by Cholesky on the packed lower triangle m (written out). */",
           "static int solve(const double *m, const double *f, double *ud)", "{", "    double d;"]
    for j in range(n):
        d = m(j, j) + "".join(f" - L{j}_{k}*L{j}_{k}" for k in range(j))
        out += [f"    d = {d};", f"    if (!(d > 0.0)) return {j + 1};",
                f"    const double L{j}_{j} = sqrt(d), r{j} = 1.0 / L{j}_{j};"]
        for i in range(j + 1, n):
            s_ = m(i, j) + "".join(f" - L{i}_{k}*L{j}_{k}" for k in range(j))
            out.append(f"    const double L{i}_{j} = ({s_}) * r{j};")
    for i in range(n):
        s_ = f"f[{i}]" + "".join(f" - L{i}_{k}*z{k}" for k in range(i))
        out.append(f"    const double z{i} = ({s_}) * r{i};")
    for i in range(n - 1, -1, -1):
        s_ = f"z{i}" + "".join(f" - L{k}_{i}*ud[{k}]" for k in range(i + 1, n))
        out.append(f"    ud[{i}] = ({s_}) * r{i};")
    out += ["    return 0;", "}", ""]
    return "\n".join(out)


_LOOP_SOLVE = r"""/* Solve M* ud = f by Cholesky on the packed lower triangle m (overwritten). */
static int solve(double *m, const double *f, double *ud)
{
    int i, j, k;
    for (j = 0; j < NU; ++j) {
        const int jj = j * (j + 1) / 2;
        double d = m[jj + j];
        for (k = 0; k < j; ++k) d -= m[jj + k] * m[jj + k];
        if (!(d > 0.0)) return j + 1;
        d = sqrt(d);
        m[jj + j] = d;
        for (i = j + 1; i < NU; ++i) {
            const int ii = i * (i + 1) / 2;
            double s = m[ii + j];
            for (k = 0; k < j; ++k) s -= m[ii + k] * m[jj + k];
            m[ii + j] = s / d;
        }
    }
    for (i = 0; i < NU; ++i) {
        const int ii = i * (i + 1) / 2;
        double s = f[i];
        for (k = 0; k < i; ++k) s -= m[ii + k] * ud[k];
        ud[i] = s / m[ii + i];
    }
    for (i = NU - 1; i >= 0; --i) {
        double s = ud[i];
        for (k = i + 1; k < NU; ++k) s -= m[k * (k + 1) / 2 + i] * ud[k];
        ud[i] = s / m[i * (i + 1) / 2 + i];
    }
    return 0;
}
"""

_STEPPERS = r"""int PREFIX_rhs(double t, const double *y, const double *p, double *ydot)
{
    double m[NU * (NU + 1) / 2], f[NU];
    dynamics(t, y, y + NQ, p, m, f, ydot);
    return solve(m, f, ydot + NQ);
}

int PREFIX_rk4_step(double t, const double *y, double dt, const double *p, double *y_next)
{
    double k1[NY], k2[NY], k3[NY], k4[NY], s[NY];
    const double h = 0.5 * dt, c = dt / 6.0;
    int i, err;
    if ((err = PREFIX_rhs(t, y, p, k1)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = y[i] + h * k1[i];
    if ((err = PREFIX_rhs(t + h, s, p, k2)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = y[i] + h * k2[i];
    if ((err = PREFIX_rhs(t + h, s, p, k3)) != 0) return err;
    for (i = 0; i < NY; ++i) s[i] = y[i] + dt * k3[i];
    if ((err = PREFIX_rhs(t + dt, s, p, k4)) != 0) return err;
    for (i = 0; i < NY; ++i) y_next[i] = y[i] + c * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return 0;
}

int PREFIX_step(double *state, double t, double dt, const double *p)
{
    return PREFIX_so3_step(t, state, dt, p, state);
}
"""

_SO3 = r"""
/* (q offset of R row-major, u offset of omega) of each rotation matrix in q */
static const int rotations[NROT][2] = {ROTLIST};

int PREFIX_so3_step(double t, const double *y, double dt, const double *p, double *y_next)
{
    double y0[NY], w[3], E[9], R[9];
    int i, j, k, r, err;
    for (i = 0; i < NY; ++i) y0[i] = y[i];
    if ((err = PREFIX_rk4_step(t, y0, dt, p, y_next)) != 0) return err;
    for (r = 0; r < NROT; ++r) {
        const int qo = rotations[r][0], a = NQ + rotations[r][1];
        for (i = 0; i < 3; ++i) w[i] = 0.5 * (y0[a + i] + y_next[a + i]);
        PREFIX_exp_so3(w, dt, E);
        for (i = 0; i < 3; ++i)
            for (k = 0; k < 3; ++k) {
                double s = 0.0;
                for (j = 0; j < 3; ++j) s += y0[qo + 3 * i + j] * E[3 * j + k];
                R[3 * i + k] = s;
            }
        for (i = 0; i < 9; ++i) y_next[qo + i] = R[i];
    }
    return 0;
}
"""

_SO3_ALIAS = r"""
int PREFIX_so3_step(double t, const double *y, double dt, const double *p, double *y_next)
{
    return PREFIX_rk4_step(t, y, dt, p, y_next); /* no rotation matrix in q */
}
"""

_LIE = r"""
/* exp(dt w~) = I + (sin a/a) W + ((1 - cos a)/a^2) W^2, W = dt w~, a = |W| (Eq. 69), row-major */
void PREFIX_exp_so3(const double *w, double dt, double *E)
{
    const double x = dt * w[0], y = dt * w[1], z = dt * w[2];
    const double a2 = x * x + y * y + z * z;
    double s, c;
    if (a2 < 1e-8) { /* series near zero angle */
        s = 1.0 - a2 / 6.0 + a2 * a2 / 120.0;
        c = 0.5 - a2 / 24.0 + a2 * a2 / 720.0;
    } else {
        const double a = sqrt(a2), h = sin(0.5 * a) / a;
        s = sin(a) / a;
        c = 2.0 * h * h; /* (1 - cos a)/a^2 without cancellation */
    }
    E[0] = 1.0 - c * (y * y + z * z); E[1] = c * x * y - s * z;           E[2] = c * x * z + s * y;
    E[3] = c * x * y + s * z;           E[4] = 1.0 - c * (x * x + z * z); E[5] = c * y * z - s * x;
    E[6] = c * x * z - s * y;           E[7] = c * y * z + s * x;           E[8] = 1.0 - c * (x * x + y * y);
}

/* (roll, pitch, yaw) with R = R3(yaw) R2(pitch) R1(roll), |pitch| <= pi/2; yaw = 0 at gimbal lock */
void PREFIX_roll_pitch_yaw(const double *R, double *rpy)
{
    const double c = hypot(R[7], R[8]);
    rpy[1] = atan2(-R[6], c);
    if (c < 1e-12) {
        rpy[0] = atan2(-R[6] * R[1], R[4]);
        rpy[2] = 0.0;
    } else {
        rpy[0] = atan2(R[7], R[8]);
        rpy[2] = atan2(R[3], R[0]);
    }
}
"""
