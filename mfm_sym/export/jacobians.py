"""The exact Jacobians inside an FMU: directional derivatives of the state derivatives and outputs.

In the FMU's own coordinates — the state y = [q, u] with each rotation matrix R as 9 numbers,
and the inputs w — the derivatives are ẏ = (q̇(q, u), u̇) with M* u̇ = forcing (Eq. 61). As in
:mod:`mfm_sym.linearization`, the residual r(q, u, a, w) = forcing − M* a is differentiated
symbolically, and at a = u̇

    ∂u̇/∂z = M*⁻¹ ∂r/∂z,   z = (y, w),

so a directional derivative ∂u̇/∂z · s needs one product ∂r/∂z · s and one Cholesky solve; ∂q̇/∂z
comes from q̇ directly. The outputs' derivatives are exact as well: joint angles and rates and
positions are entries of y, roll/pitch/yaw are differentiated through their atan2 formulas, and
K, U (Eq. 38, 41) symbolically. (The tangent-space Jacobians of :meth:`DerivedModel.linearize`
are these with the 9 columns of each R contracted with vec(R ẽ_k).)
"""

from __future__ import annotations

import itertools

import sympy as sp

from ..codegen.printers import printer
from ..model import t
from ..progress import stage
from .variables import FmuInterface

__all__ = ["jacobian_source"]


def _kernel(itf: FmuInterface) -> tuple[str, int]:
    """C of ``jacobian_rows(t, q, u, a, p, J)``: J row-major ((NU + NQ + 2) × NZ) = ∂(r, q̇, K, U)/∂z."""
    derived = itf.system.derived
    eq = derived.numeric_equations
    model = derived.model
    n = eq.nf
    a = [sp.Symbol(f"<a{i}>") for i in range(n)]
    inputs = [s for s in eq.param_symbols if s.name in itf.inputs]
    inputs.sort(key=lambda s: itf.inputs.index(s.name))
    z = [*model.free_coordinates, *model.free_speeds, *inputs]
    with stage(f"model {model.name!r}: differentiate the equations for the FMU's directional derivatives"):
        M = sp.Matrix(n, n, eq.mass)
        r = sp.Matrix(eq.forcing) - M * sp.Matrix(a)
        qd = sp.Matrix(eq.qdot) if eq.qdot else sp.zeros(0, 1)
        K, U = eq.energy
        rows = sp.Matrix.vstack(r, qd, sp.Matrix([[K], [U]]))
        J = rows.jacobian(z)
    names: dict = {t: "t"}
    for i, s in enumerate(model.free_coordinates):
        names[s] = f"q[{i}]"
    for i, s in enumerate(model.free_speeds):
        names[s] = f"u[{i}]"
    for i, s in enumerate(a):
        names[s] = f"a[{i}]"
    for i, s in enumerate(eq.param_symbols):
        names[s] = f"p[{i}]"
    entries = list(J)
    with stage(f"model {model.name!r}: write the Jacobians in C (cse)"):
        temps = (sp.Symbol(f"<j{k}>") for k in itertools.count())
        reps, reduced = sp.cse(entries, symbols=temps)
        for k, (s, _) in enumerate(reps):
            names[s] = f"j{k}"
        pr = printer("c", names)
        out = ["/* J = d(r, qdot, K, U)/dz, z = (q, u, inputs), r = forcing - M* a; row-major */",
               "static void jacobian_rows(double t, const double *q, const double *u, const double *a, "
               "const double *p, double *J)", "{", "    (void)t; (void)q; (void)u; (void)a; (void)p;"]
        out += [f"    const double {names[s]} = {pr.doprint(e)};" for s, e in reps]
        out += [f"    J[{k}] = {pr.doprint(e)};" for k, e in enumerate(reduced) if e != 0]
        out += ["}", ""]
    return "\n".join(out), len(z)


def _output_derivatives(itf: FmuInterface) -> str:
    """C lines that set dout[k] (the outputs' directional derivatives) from dy (NY), dK, dU and R."""
    lines = []
    for k, o in enumerate(itf.outputs):
        v = o.c_value
        if v.startswith("y["):
            lines.append(f"    dout[{k}] = d{v};")
        elif v.startswith("pres["):
            lines.append(f"    dout[{k}] = 0.0; /* a prescribed motion: t and fixed parameters only */")
        elif v.startswith("rpy["):
            i = int(v[4:-1])
            lines.append(f"    dout[{k}] = drpy[{i}];")
        elif v == "e[0]":
            lines.append(f"    dout[{k}] = dK;")
        elif v == "e[1]":
            lines.append(f"    dout[{k}] = dU;")
        elif v == "e[0] + e[1]":
            lines.append(f"    dout[{k}] = dK + dU;")
        else:  # pragma: no cover - every output kind is listed above
            raise ValueError(f"no derivative for the output {o.name} ({v})")
    return "\n".join(lines)


_PRODUCT = r"""
#define NZ NZ_VALUE
#define NW (NZ - NY)
/* the column of z = (y, w) of each value reference that is a known (state or input), else -1 */
static int known_column(unsigned int vr)
{
    if (vr >= VR_Y && vr < VR_YDOT) return (int)(vr - VR_Y);
    if (vr >= VR_P && vr < VR_Y) return input_column[vr - VR_P] >= 0 ? NY + input_column[vr - VR_P] : -1;
    return -1;
}

/* d(roll, pitch, yaw) of R = R3(yaw) R2(pitch) R1(roll) along dR (row-major) */
static void rpy_derivative(const double *R, const double *dR, double *d)
{
    const double s = R[7] * R[7] + R[8] * R[8], c = sqrt(s), dc = c > 0.0 ? (R[7] * dR[7] + R[8] * dR[8]) / c : 0.0;
    const double h = R[0] * R[0] + R[3] * R[3];
    d[0] = s > 0.0 ? (R[8] * dR[7] - R[7] * dR[8]) / s : 0.0;
    d[1] = (-c * dR[6] + R[6] * dc) / (R[6] * R[6] + s);
    d[2] = h > 0.0 ? (R[0] * dR[3] - R[3] * dR[0]) / h : 0.0;
}

/* directional derivatives of the state derivatives and outputs along the knowns' seed */
static int jacobian_product(Model *m, const unsigned int *unknown, size_t nu, const unsigned int *known, size_t nk,
                            const double *seed, double *result)
{
    double J[(NU + NQ + 2) * NZ];
    double s[NZ], dr[NU], dydot[NY], dout[NOUTA], drpy[3 * (NROT > 0 ? NROT : 1)], mm[NU * (NU + 1) / 2];
    double f[NU], qd[NQ > 0 ? NQ : 1], dK = 0.0, dU = 0.0, *dy = s;
    size_t i;
    int k, j, r, err;
    char text[128];
    if (model_update(m) >= STATUS_ERROR) return STATUS_ERROR;
    memset(s, 0, sizeof s);
    for (i = 0; i < nk; ++i) {
        const int col = known_column(known[i]);
        if (col < 0) {
            snprintf(text, sizeof text, "value reference %u is not a state or an input: no derivative with "
                     "respect to it", known[i]);
            return model_error(m, text);
        }
        s[col] += seed[i];
    }
    memset(J, 0, sizeof J);
    jacobian_rows(m->t, m->y, m->y + NQ, m->ydot + NQ, m->p, J);
    for (k = 0; k < NU + NQ + 2; ++k) {
        double v = 0.0;
        for (j = 0; j < NZ; ++j) v += J[k * NZ + j] * s[j];
        if (k < NU) dr[k] = v;
        else if (k < NU + NQ) dydot[k - NU] = v;
        else if (k == NU + NQ) dK = v;
        else dU = v;
    }
    dynamics(m->t, m->y, m->y + NQ, m->p, mm, f, qd);
    if ((err = solve(mm, dr, dydot + NQ)) != 0) return singular(m, err);
    for (r = 0; r < NROT; ++r) rpy_derivative(m->y + rot_index[r][0], dy + rot_index[r][0], drpy + 3 * r);
    (void)drpy; (void)dK; (void)dU;
OUTPUT_DERIVATIVES
    for (i = 0; i < nu; ++i) {
        const unsigned int vr = unknown[i];
        if (vr >= VR_YDOT && vr < VR_OUT) result[i] = dydot[vr - VR_YDOT];
        else if (vr >= VR_OUT && vr < VR_STEP) result[i] = dout[vr - VR_OUT];
        else {
            snprintf(text, sizeof text, "value reference %u is not a state derivative or an output", vr);
            return model_error(m, text);
        }
    }
    return STATUS_OK;
}
"""


def jacobian_source(itf: FmuInterface) -> str:
    """``jacobian.h``: the Jacobian kernel and the directional derivative product (common.h includes it
    when config.h defines ``MODEL_HAS_JACOBIANS``)."""
    kernel, nz = _kernel(itf)
    cols = []
    for n in itf.parameter_names:
        cols.append(str(itf.inputs.index(n)) if n in itf.inputs else "-1")
    head = "static const int input_column[NP > 0 ? NP : 1] = {" + (", ".join(cols) or "-1") + "};\n"
    body = _PRODUCT.replace("NZ_VALUE", str(nz)).replace("OUTPUT_DERIVATIVES", _output_derivatives(itf))
    return head + kernel + body
