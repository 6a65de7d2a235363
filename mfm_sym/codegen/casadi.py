"""CasADi export: the equations of motion and their exact Jacobians as ``casadi.Function``s.

``dm.to_casadi()`` (:func:`to_casadi`) builds, from the expressions the numeric backends evaluate
(:mod:`mfm_sym.numeric.equations`, one sympy ``cse`` pass translated node by node into CasADi SX;
the solves with M* happen at run time, in MX, so no symbolic factorisation is built or differentiated),
the functions below. Every function takes named arguments ``t`` (time), ``q`` (the free
configuration, :attr:`DerivedModel.coordinates`), ``u`` (the free essential velocities),
``p`` (the parameters that are not inputs, :attr:`CasadiModel.parameters` order) and ``w`` (the
inputs, :attr:`DerivedModel.inputs` order):

* ``mass_matrix(t, q, p, w) → M``: M* over the free speeds (Eq. 61);
* ``forcing(t, q, u, p, w) → f``: M* u̇ = f;
* ``qdot(t, q, u, p, w) → qdot``: joint rates, ẋ and Ṙ = R ω̃ row-major (Eq. 67);
* ``accelerations(t, q, u, p, w) → udot`` and ``rhs(t, q, u, p, w) → ydot`` = (q̇, u̇);
* ``jacobians(t, q, u, p, w) → (A, B)``: the exact Jacobians of :mod:`mfm_sym.linearization`
  (tangent coordinates, R perturbed as R exp(δθ̃));
* ``tangent_rhs(t, q, u, p, w, dy) → ydot_t``: the vector field in those tangent coordinates at
  (q ⊕ δq, u + δu), exact to first order in δ; its CasADi AD Jacobian in ``dy`` at 0 is A.

Needs the ``casadi`` package (``pip install mfm_sym[control]``).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import sympy as sp

from ..model import t as time_symbol

__all__ = ["CasadiModel", "to_casadi", "sympy_to_casadi"]


def _casadi():
    try:
        import casadi
    except ImportError:  # pragma: no cover - casadi is in the test extra
        raise ImportError("to_casadi needs the casadi package: pip install 'mfm_sym[control]' (or casadi)") from None
    return casadi


def sympy_to_casadi(exprs, env: dict, statements=()):
    """The sympy expressions ``exprs`` as CasADi expressions, symbols looked up in ``env`` (sympy
    symbol → CasADi SX) and in ``statements`` ((symbol, expression) pairs in evaluation order, such as
    a :class:`~mfm_sym.dag_jacobian.JacobianGraph`'s); one ``sympy.cse`` first, so shared
    subexpressions are built once."""
    ca = _casadi()
    reps, reduced = sp.cse(list(exprs), symbols=(sp.Dummy(f"c{k}") for k in itertools.count()))
    reps = [*statements, *reps]
    env = dict(env)
    memo: dict = {}

    unary = {sp.sin: ca.sin, sp.cos: ca.cos, sp.tan: ca.tan, sp.exp: ca.exp, sp.log: ca.log, sp.asin: ca.asin,
             sp.acos: ca.acos, sp.atan: ca.atan, sp.sinh: ca.sinh, sp.cosh: ca.cosh, sp.tanh: ca.tanh,
             sp.Abs: ca.fabs, sp.sign: ca.sign}

    def conv(e):
        hit = memo.get(e)
        if hit is not None:
            return hit
        if e in env:
            out = env[e]
        elif e.is_Number or e in (sp.pi, sp.E):
            out = float(e)
        elif e.is_Add:
            out = conv(e.args[0])
            for a in e.args[1:]:
                out = out + conv(a)
        elif e.is_Mul:
            out = conv(e.args[0])
            for a in e.args[1:]:
                out = out * conv(a)
        elif e.is_Pow:
            b, x = e.args
            if x == sp.Rational(1, 2):
                out = ca.sqrt(conv(b))
            elif x == -1:
                out = 1.0 / conv(b)
            elif x.is_Integer and abs(int(x)) <= 4:
                cb = conv(b)
                n = abs(int(x))
                out = cb
                for _ in range(n - 1):
                    out = out * cb
                if int(x) < 0:
                    out = 1.0 / out
            else:
                out = ca.power(conv(b), conv(x))
        elif e.func in unary:
            out = unary[e.func](conv(e.args[0]))
        elif e.func == sp.atan2:
            out = ca.atan2(conv(e.args[0]), conv(e.args[1]))
        elif isinstance(e, sp.Piecewise):
            out = float("nan")
            for val, cond in reversed(e.args):
                out = val_cond(val, cond, out)
        elif isinstance(e, (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan,
                            sp.Equality, sp.Unequality)):
            a, b = conv(e.lhs), conv(e.rhs)
            out = {sp.StrictLessThan: lambda: a < b, sp.LessThan: lambda: a <= b, sp.StrictGreaterThan: lambda: a > b,
                   sp.GreaterThan: lambda: a >= b, sp.Equality: lambda: a == b, sp.Unequality: lambda: a != b}[type(e)]()
        elif isinstance(e, sp.And):
            out = ca.logic_and(*[conv(a) for a in e.args[:2]]) if len(e.args) == 2 else \
                ca.logic_and(conv(e.args[0]), conv(sp.And(*e.args[1:])))
        elif isinstance(e, sp.Or):
            out = ca.logic_or(conv(e.args[0]), conv(sp.Or(*e.args[1:])) if len(e.args) > 2 else conv(e.args[1]))
        else:
            raise ValueError(f"to_casadi: cannot translate {e.func.__name__} in {e}")
        memo[e] = out
        return out

    def val_cond(val, cond, otherwise):
        if cond == sp.true:
            return conv(val)
        return ca.if_else(conv(cond), conv(val), otherwise)

    for s, e in reps:
        env[s] = conv(e)
    return [conv(e) for e in reduced]


@dataclass
class CasadiModel:
    """The CasADi functions of a derived model (see the module docstring)."""

    mass_matrix: object
    forcing: object
    qdot: object
    accelerations: object
    rhs: object
    jacobians: object
    tangent_rhs: object
    coordinates: list[str]
    speeds: list[str]
    parameters: list[str]  #: the parameters that are not inputs, in order (the argument p)
    inputs: list[str]  #: the argument w
    tangent_coordinates: list[str]

    def parameter_vector(self, values) -> list[float]:
        """p in :attr:`parameters` order from a dict by name (inputs may be in it; they are skipped)."""
        missing = [n for n in self.parameters if n not in values]
        if missing:
            raise KeyError(f"to_casadi: missing parameter values for {', '.join(missing)}")
        return [float(values[n]) for n in self.parameters]

    def input_vector(self, values) -> list[float]:
        """w in :attr:`inputs` order from a dict by name."""
        missing = [n for n in self.inputs if n not in values]
        if missing:
            raise KeyError(f"to_casadi: missing input values for {', '.join(missing)}")
        return [float(values[n]) for n in self.inputs]


def to_casadi(derived) -> CasadiModel:
    """The CasADi functions of ``derived`` (a :class:`mfm_sym.derivation.DerivedModel`)."""
    ca = _casadi()
    m = derived.model
    eq = derived.numeric_equations
    jac = derived.linear
    lay = jac.layout
    nq, nu = eq.nq, eq.nf
    inputs = list(m.inputs)
    params = [s for s in eq.param_symbols if s not in inputs]
    T = ca.SX.sym("t")
    Q, U = ca.SX.sym("q", nq), ca.SX.sym("u", nu)
    P, W = ca.SX.sym("p", len(params)), ca.SX.sym("w", len(inputs))
    a = ca.SX.sym("a", nu)
    env = {time_symbol: T}
    env.update({s: Q[i] for i, s in enumerate(m.free_coordinates)})
    env.update({s: U[i] for i, s in enumerate(m.free_speeds)})
    env.update({s: P[i] for i, s in enumerate(params)})
    env.update({s: W[i] for i, s in enumerate(inputs)})
    env.update({s: a[i] for i, s in enumerate(jac.accelerations)})
    graph, jacobian_entries = jac.graph
    flat = [*eq.mass, *eq.forcing, *eq.qdot] + jacobian_entries
    out = sympy_to_casadi(flat, env, graph.needed(jacobian_entries))
    k = 0

    def take(n):
        nonlocal k
        part = out[k:k + n]
        k += n
        return part

    M = ca.reshape(ca.vertcat(*take(nu * nu)), nu, nu).T if nu else ca.SX(0, 0)
    f = ca.vertcat(*take(nu)) if nu else ca.SX(0, 1)
    qd = ca.vertcat(*take(nq)) if nq else ca.SX(0, 1)
    ny = lay.nt + nu
    nw = len(inputs)
    npl = len(lay.plain)

    def mat(n_rows, n_cols):
        vals = take(n_rows * n_cols)
        if not n_rows or not n_cols:
            return ca.SX(n_rows, n_cols)
        return ca.reshape(ca.vertcat(*vals), n_cols, n_rows).T

    Jr_y, Jr_w, Jq_y, Jq_w = mat(nu, ny), mat(nu, nw), mat(npl, ny), mat(npl, nw)
    # the expressions as SX functions; the linear solves M* x = b at run time (MX), so neither the
    # evaluation nor CasADi's derivatives go through a symbolic factorisation
    sx_args = [T, Q, U, P, W]
    core = ca.Function("core", sx_args, [M, f, qd])
    blocks = ca.Function("blocks", [*sx_args, a], [Jr_y, Jr_w, Jq_y, Jq_w])
    T, Q, U = ca.MX.sym("t"), ca.MX.sym("q", nq), ca.MX.sym("u", nu)
    P, W = ca.MX.sym("p", P.numel()), ca.MX.sym("w", W.numel())
    args = [T, Q, U, P, W]
    names = ["t", "q", "u", "p", "w"]
    Mm, fm, qdm = core(*args)
    solve = (lambda X: ca.solve(Mm, X, "qr")) if nu else (lambda X: X)  # noqa: E731
    udot = solve(fm)
    F = lambda name, outs, onames: ca.Function(name, args, outs, names, onames)  # noqa: E731
    # exact Jacobians, assembled as in mfm_sym.linearization
    Jr_y, Jr_w, Jq_y, Jq_w = blocks(*args, udot)
    rows_A = [None] * ny
    rows_B = [None] * ny
    zero_w = ca.MX(1, nw)
    for r, (kt, _) in enumerate(lay.plain):
        rows_A[kt] = Jq_y[r, :]
        rows_B[kt] = Jq_w[r, :] if nw else zero_w
    for rb in lay.rotations:
        w = U[rb.u_offset:rb.u_offset + 3]
        S = ca.vertcat(ca.horzcat(0, -w[2], w[1]), ca.horzcat(w[2], 0, -w[0]), ca.horzcat(-w[1], w[0], 0))
        for j in range(3):
            row = ca.MX(1, ny)
            row[0, rb.t_offset:rb.t_offset + 3] = -0.5 * S[j, :]
            row[0, lay.nt + rb.u_offset + j] = 1
            rows_A[rb.t_offset + j] = row
            rows_B[rb.t_offset + j] = zero_w
    top_A = ca.vertcat(*rows_A[:lay.nt]) if lay.nt else ca.MX(0, ny)
    top_B = ca.vertcat(*rows_B[:lay.nt]) if lay.nt else ca.MX(0, nw)
    A = ca.vertcat(top_A, solve(Jr_y)) if nu else top_A
    B = ca.vertcat(top_B, solve(Jr_w)) if nu else top_B
    # the vector field in tangent coordinates, first-order exact in dy (for AD)
    dy = ca.MX.sym("dy", ny)
    qs = [Q[i] for i in range(nq)]
    for kt, i in lay.plain:
        qs[i] = Q[i] + dy[kt]
    for rb in lay.rotations:
        R = ca.reshape(Q[rb.q_offset:rb.q_offset + 9], 3, 3).T
        th = dy[rb.t_offset:rb.t_offset + 3]
        K = ca.vertcat(ca.horzcat(0, -th[2], th[1]), ca.horzcat(th[2], 0, -th[0]), ca.horzcat(-th[1], th[0], 0))
        Rn = R @ (ca.MX.eye(3) + K + 0.5 * K @ K)
        for j in range(9):
            qs[rb.q_offset + j] = Rn[j // 3, j % 3]
    qn = ca.vertcat(*qs) if nq else Q
    un = U + dy[lay.nt:]
    Mn, fn, qd_n = core(T, qn, un, P, W)
    ud_n = ca.solve(Mn, fn, "qr") if nu else fn
    field = [None] * ny
    for kt, i in lay.plain:
        field[kt] = qd_n[i]
    for rb in lay.rotations:
        th = dy[rb.t_offset:rb.t_offset + 3]
        w = un[rb.u_offset:rb.u_offset + 3]
        rate = w + 0.5 * ca.cross(th, w)
        for j in range(3):
            field[rb.t_offset + j] = rate[j]
    for i in range(nu):
        field[lay.nt + i] = ud_n[i]
    return CasadiModel(
        mass_matrix=ca.Function("mass_matrix", [T, Q, P, W], [core(T, Q, ca.MX.zeros(nu), P, W)[0]],
                                ["t", "q", "p", "w"], ["M"]),
        forcing=F("forcing", [fm], ["f"]),
        qdot=F("qdot", [qdm], ["qdot"]),
        accelerations=F("accelerations", [udot], ["udot"]),
        rhs=F("rhs", [ca.vertcat(qdm, udot)], ["ydot"]),
        jacobians=F("jacobians", [A, B], ["A", "B"]),
        tangent_rhs=ca.Function("tangent_rhs", [*args, dy], [ca.vertcat(*field)], [*names, "dy"], ["ydot_t"]),
        coordinates=derived.coordinates, speeds=derived.speeds, parameters=[s.name for s in params],
        inputs=[s.name for s in inputs], tangent_coordinates=list(lay.names))
