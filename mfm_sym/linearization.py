"""Exact Jacobians of the first-order system, linearisation on SO(3) and static equilibria.

The state is y = (q, u): the free configuration q and the free essential velocities u (Eq. 31),
with ẏ = (q̇(q, u), u̇) and M* u̇ = forcing (Eq. 61). The Jacobians are derived symbolically
from the same expressions the numeric backends evaluate (:mod:`mfm_sym.numeric.equations`):
with the residual r(q, u, a, w) = forcing − M* a,

    ∂u̇/∂y = M*⁻¹ ∂r/∂y,    ∂u̇/∂w = M*⁻¹ ∂r/∂w    at a = u̇,

which needs no derivative of M*⁻¹; w are the model's inputs (:attr:`mfm_sym.model.Model.inputs`).

**Tangent coordinates.** A rotation held as a matrix (a free base or a spherical joint in 3D) is
perturbed in its tangent space, R = R̄ exp(δθ̃) (δθ in body components, like ω), so it
contributes 3 columns, not 9: a free base gives δx (3) then δθ (3). A is the Jacobian of the
vector field in these exponential coordinates centred at R̄; since ω = J_r(δθ) δθ̇,
δθ̇ = ω + ½ δθ × ω + O(|δθ|²), so the rotation rows read ∂δθ̇/∂δθ = −½ ω̃ and ∂δθ̇/∂ω = I
(at rest, ω = 0, only the identity is left). Every other coordinate is its own tangent
coordinate. :func:`tangent_names` lists the coordinates of A's columns.

Linearising where the system is not in equilibrium is allowed: A and B are then the Jacobians
at that state (the first-order Taylor model of ẏ about a point that moves), not the
linearisation about a trajectory.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from functools import cached_property
from typing import Mapping, Sequence

import numpy as np
import sympy as sp

from .model import Free, ModelError, Spherical, t
from .progress import stage

__all__ = ["RotationBlock", "TangentLayout", "Jacobians", "Equilibrium", "EquilibriumError",
           "input_parameters", "exp_so3"]


class EquilibriumError(ArithmeticError):
    """The equilibrium search did not converge; the message gives the residual."""


@dataclass(frozen=True)
class RotationBlock:
    """A rotation matrix in q: R row-major at q[q_offset : q_offset + 9], its tangent δθ at
    column ``t_offset`` of A, its ω (body components) at u[u_offset : u_offset + 3]."""

    body: str
    q_offset: int
    t_offset: int
    u_offset: int


def _skew(w) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def exp_so3(w: Sequence[float]) -> np.ndarray:
    """exp(w̃), Rodrigues' formula (Eq. 66)."""
    w = np.asarray(w, dtype=float)
    th = float(np.linalg.norm(w))
    K = _skew(w)
    if th < 1e-8:
        return np.eye(3) + K + 0.5 * K @ K
    return np.eye(3) + math.sin(th) / th * K + (1 - math.cos(th)) / th**2 * K @ K


class TangentLayout:
    """Where each tangent coordinate of the free configuration sits (see the module docstring)."""

    def __init__(self, model):
        self.model = model
        q = model.free_coordinates
        u = model.free_speeds
        self.nq, self.nu = len(q), len(u)
        self.rotations: list[RotationBlock] = []
        self.names: list[str] = []
        #: for each tangent coordinate that is a plain coordinate, its index in q
        self.plain: list[tuple[int, int]] = []  # (tangent index, q index)
        in_rotation: dict[sp.Symbol, RotationBlock] = {}
        for b in model.bodies:
            if isinstance(b.joint, (Free, Spherical)) and model.dim == 3 and b.R is not None:
                first = q.index(b.R[0, 0])
                w0 = u.index(b.speeds[-3])
                rb = RotationBlock(b.name, first, -1, w0)
                for s in b.R:
                    in_rotation[s] = rb
        done: set = set()
        for i, s in enumerate(q):
            rb = in_rotation.get(s)
            if rb is None:
                self.plain.append((len(self.names), i))
                self.names.append(s.name)
            elif rb.body not in done:
                done.add(rb.body)
                a = model.body(rb.body).index
                self.rotations.append(RotationBlock(rb.body, rb.q_offset, len(self.names), rb.u_offset))
                self.names += [f"dtheta{a}_{k + 1}" for k in range(3)]
        self.nt = len(self.names)

    def symbolic_tangent_map(self) -> sp.Matrix:
        """∂q/∂δ at δ = 0 (nq × nt): 1 for a plain coordinate, vec(R ẽ_k) for δθ_k."""
        q = self.model.free_coordinates
        T = sp.zeros(self.nq, self.nt)
        for k, i in self.plain:
            T[i, k] = 1
        for rb in self.rotations:
            R = sp.Matrix(3, 3, q[rb.q_offset:rb.q_offset + 9])
            for k in range(3):
                e = [0, 0, 0]
                e[k] = 1
                col = R * sp.Matrix([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])
                for j in range(9):
                    T[rb.q_offset + j, rb.t_offset + k] = col[j // 3, j % 3]
        return T

    def retract(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        """q ⊕ δ: plain coordinates added, R exp(δθ̃) for each rotation."""
        q = np.array(q, dtype=float)
        for k, i in self.plain:
            q[i] += dq[k]
        for rb in self.rotations:
            R = q[rb.q_offset:rb.q_offset + 9].reshape(3, 3)
            q[rb.q_offset:rb.q_offset + 9] = (R @ exp_so3(dq[rb.t_offset:rb.t_offset + 3])).reshape(9)
        return q


def input_parameters(derived, p: Mapping[str, float] | None, inputs) -> dict:
    """The parameter dict ``p`` with the ``inputs`` put in: a sequence in ``derived.inputs`` order, or a
    dict by input name (unknown names refused by name); ``None`` takes the inputs from ``p``."""
    names = derived.inputs
    out = dict(p or {})
    if inputs is None:
        return out
    if isinstance(inputs, Mapping):
        for n, v in inputs.items():
            if n not in names:
                raise ModelError(f"model {derived.model.name!r}: unknown input {n!r}; the inputs are "
                                 f"{', '.join(names) or 'none'}")
            out[n] = v
        return out
    values = np.asarray(inputs, dtype=float).reshape(-1)
    if len(values) != len(names):
        raise ModelError(f"model {derived.model.name!r}: {len(values)} input values for the {len(names)} inputs "
                         f"({', '.join(names) or 'none'})")
    out.update(zip(names, values.tolist()))
    return out


@dataclass(frozen=True)
class Equilibrium:
    """A static equilibrium: u = 0 and the generalized forces vanish (u̇ = 0) at ``q`` with the ``inputs``."""

    q: np.ndarray
    inputs: dict[str, float]
    residual: float  #: max |M*⁻¹ forcing| over the balanced rows (the others set to 0), at the solution
    iterations: int


class Jacobians:
    """∂ẏ/∂y and ∂ẏ/∂w of a derived model in tangent coordinates (see the module docstring)."""

    def __init__(self, derived):
        self.derived = derived
        self.model = derived.model
        self.layout = TangentLayout(self.model)
        eq = derived.numeric_equations
        self.equations = eq
        self.input_symbols: list[sp.Symbol] = list(self.model.inputs)
        # plain symbols with names no model symbol has (a Dummy among lambdify's arguments makes it
        # rename every argument in every entry: seconds on a large model)
        taken = {s.name for s in (*self.model.free_coordinates, *self.model.free_speeds, *eq.param_symbols)}
        prefix = "_a"
        while any(name.startswith(prefix) for name in taken):
            prefix = "_" + prefix
        self.accelerations = [sp.Symbol(f"{prefix}{i}", real=True) for i in range(eq.nf)]

    # ------------------------------------------------------------------ symbolic
    @cached_property
    def expressions(self) -> dict[str, sp.Matrix]:
        """The symbolic blocks: ``Jr_y`` (nf × (nt + nf)) and ``Jr_w`` (nf × n_w) of r = forcing − M* a,
        ``Jqd_y`` and ``Jqd_w`` of the plain coordinates' rates (rows of the plain coordinates)."""
        eq, m, lay = self.equations, self.model, self.layout
        n = eq.nf
        with stage(f"model {m.name!r}: differentiate the equations (Jacobians)"):
            M = sp.Matrix(n, n, eq.mass)
            a = sp.Matrix(self.accelerations)
            r = sp.Matrix(eq.forcing) - M * a
            q, u, w = m.free_coordinates, m.free_speeds, self.input_symbols
            T = lay.symbolic_tangent_map()
            Jq = r.jacobian(q) * T if q else sp.zeros(n, 0)
            Jr_y = Jq.row_join(r.jacobian(u)) if u else Jq
            Jr_w = r.jacobian(w) if w else sp.zeros(n, 0)
            qd = sp.Matrix([eq.qdot[i] for _, i in lay.plain]) if lay.plain else sp.zeros(0, 1)
            Jqd_y = (qd.jacobian(q) * T).row_join(qd.jacobian(u)) if lay.plain else sp.zeros(0, lay.nt + n)
            Jqd_w = qd.jacobian(w) if (lay.plain and w) else sp.zeros(len(lay.plain), len(w))
        return {"Jr_y": Jr_y, "Jr_w": Jr_w, "Jqd_y": Jqd_y, "Jqd_w": Jqd_w}

    def entry(self, block: str, row: int, column: int) -> sp.Expr:
        """One entry of :attr:`expressions` (``block`` one of its keys), differentiated alone: the same
        expression as ``expressions[block][row, column]``, without the whole Jacobian (seconds on a large
        model) when one entry is to be shown."""
        if "expressions" in self.__dict__:
            return self.expressions[block][row, column]
        eq, m, lay = self.equations, self.model, self.layout
        n, q, u, w = eq.nf, m.free_coordinates, m.free_speeds, self.input_symbols
        if block in ("Jr_y", "Jr_w"):
            rows = n
            if not (isinstance(row, int) and 0 <= row < rows):
                raise IndexError(f"model {m.name!r}: {block} has {rows} rows, not a row {row!r}")
            f = eq.forcing[row] - sp.Add(*[eq.mass[row * n + k] * self.accelerations[k] for k in range(n)])
        elif block in ("Jqd_y", "Jqd_w"):
            rows = len(lay.plain)
            if not (isinstance(row, int) and 0 <= row < rows):
                raise IndexError(f"model {m.name!r}: {block} has {rows} rows, not a row {row!r}")
            f = eq.qdot[lay.plain[row][1]]
        else:
            raise KeyError(f"unknown Jacobian block {block!r}; blocks: Jr_y, Jr_w, Jqd_y, Jqd_w")
        columns = len(w) if block.endswith("_w") else lay.nt + n
        if not (isinstance(column, int) and 0 <= column < columns):
            raise IndexError(f"model {m.name!r}: {block} has {columns} columns, not a column {column!r}")
        if block.endswith("_w"):
            return sp.diff(f, w[column])
        if column >= lay.nt:
            return sp.diff(f, u[column - lay.nt])
        T = lay.symbolic_tangent_map()
        return sp.Add(*[sp.diff(f, q[k]) * T[k, column] for k in range(len(q)) if T[k, column] != 0])

    @cached_property
    def arguments(self) -> list[sp.Symbol]:
        """The arguments of the Jacobian entries: t, q, u, a (u̇), then the parameters (inputs among them)."""
        eq = self.equations
        return [t, *self.model.free_coordinates, *self.model.free_speeds, *self.accelerations, *eq.param_symbols]

    @cached_property
    def graph(self):
        """(:class:`~mfm_sym.dag_jacobian.JacobianGraph`, entries): the blocks of :attr:`expressions`,
        flattened row-major in the order Jr_y, Jr_w, Jqd_y, Jqd_w, as statements of a common-subexpression
        graph differentiated in forward mode (the same derivatives, in seconds rather than minutes)."""
        from .dag_jacobian import jacobian_graph

        eq, m, lay = self.equations, self.model, self.layout
        n = eq.nf
        q, u, w = m.free_coordinates, m.free_speeds, self.input_symbols
        with stage(f"model {m.name!r}: differentiate the equations (Jacobians)"):
            M = sp.Matrix(n, n, eq.mass)
            r = sp.Matrix(eq.forcing) - M * sp.Matrix(self.accelerations)
            qd = [eq.qdot[i] for _, i in lay.plain]
            graph = jacobian_graph([*r, *qd], [*q, *u, *w])
            T = lay.symbolic_tangent_map()
            nq, nu = len(q), len(u)

            def tangent_row(row):  # ∂/∂q · T, then ∂/∂u: one row of a y-block; ∂/∂w: the w-block's row
                dq = row[:nq]
                y = [sp.Add(*[dq[k] * T[k, j] for k in range(nq) if dq[k] != 0 and T[k, j] != 0])
                     for j in range(T.shape[1])]
                return y + list(row[nq:nq + nu]), list(row[nq + nu:])

            r_rows = [tangent_row(row) for row in graph.rows[:n]]
            qd_rows = [tangent_row(row) for row in graph.rows[n:]]
            entries = [e for rows in (r_rows, qd_rows) for block in (0, 1) for row in rows for e in row[block]]
        return graph, entries

    @cached_property
    def _function(self):
        graph, entries = self.graph
        with stage(f"model {self.model.name!r}: lambdify the Jacobians"):
            return sp.lambdify(self.arguments, entries, modules="math", cse=graph.cse)

    # ------------------------------------------------------------------ numeric
    def _blocks(self, t_val: float, q, u, a, pv):
        lay, n = self.layout, self.equations.nf
        nw, ny = len(self.input_symbols), lay.nt + n
        flat = np.array(self._function(float(t_val), *q, *u, *a, *pv), dtype=float)
        sizes = [n * ny, n * nw, len(lay.plain) * ny, len(lay.plain) * nw]
        parts = np.split(flat, np.cumsum(sizes)[:-1])
        return (parts[0].reshape(n, ny), parts[1].reshape(n, nw), parts[2].reshape(len(lay.plain), ny),
                parts[3].reshape(len(lay.plain), nw))

    def compiled(self, backend):
        """The generated C of the Jacobians (:mod:`mfm_sym.codegen.jacobians`) built next to the compiled
        backend's library (same cache folder): (function, pointer type); one build per object."""
        lib = self.__dict__.get("_compiled_lib")
        if lib is None:
            import ctypes

            from .codegen import generate_source, system_of
            from .codegen.c import c_prefix
            from .codegen.jacobians import generate_jacobians
            from .numeric.build import build_library

            pre = c_prefix(system_of(self.derived))
            files = {**generate_source(self.derived, "c"), **generate_jacobians(self.derived, "c")}
            header, jheader = files[f"{pre}.h"], files[f"{pre}_jacobians.h"]
            source = (files[f"{pre}.c"].replace(f'#include "{pre}.h"', header) + "\n"
                      + files[f"{pre}_jacobians.c"].replace(f'#include "{pre}.h"', "")
                      .replace(f'#include "{pre}_jacobians.h"', jheader))
            with stage(f"model {self.model.name!r}: compile the Jacobians' C"):
                path, _ = build_library(source, f"{pre}_jacobians", cache_dir=Path(backend.path).parent)
            so = ctypes.CDLL(str(path))
            D = ctypes.POINTER(ctypes.c_double)
            fn = getattr(so, f"{pre}_linearize")
            fn.restype, fn.argtypes = ctypes.c_int, [ctypes.c_double, D, D, D, D, D]
            lib = self.__dict__["_compiled_lib"] = (fn, D, so)
        return lib

    def _evaluate_compiled(self, t_val, q, u, p, backend):
        fn, D, _ = self.compiled(backend)
        lay, n = self.layout, self.equations.nf
        ny = lay.nt + n
        pv = np.ascontiguousarray(backend.parameter_vector(p, float(t_val)), dtype=float)
        qa, ua = np.ascontiguousarray(q, dtype=float), np.ascontiguousarray(u, dtype=float)
        A = np.zeros((ny, ny))
        B = np.zeros((ny, len(self.input_symbols)))
        ptr = lambda x: x.ctypes.data_as(D)  # noqa: E731
        bad = fn(float(t_val), ptr(qa), ptr(ua), ptr(pv), ptr(A), ptr(B) if B.size else ptr(np.zeros(1)))
        if bad:
            raise ModelError(f"model {self.model.name!r}: M* is not positive definite at this state "
                             f"(pivot of {self.derived.speeds[bad - 1]})")
        return A, B

    def evaluate(self, t_val: float, q, u, p: Mapping[str, float], *, backend=None, locked: Sequence[str] = ()):
        """(A, B) at (t, q, u) with the parameters (inputs included) ``p``; ``backend`` evaluates M* and
        the forcing (default ``derived.numeric``); ``locked``: joint coordinates held still (see
        :meth:`mfm_sym.derivation.DerivedModel.linearize`)."""
        dm, lay, n = self.derived, self.layout, self.equations.nf
        backend = backend or dm.numeric
        q = np.asarray(q, dtype=float).reshape(-1)
        u = np.asarray(u, dtype=float).reshape(-1)
        if q.shape != (lay.nq,) or u.shape != (n,):
            raise ModelError(f"model {self.model.name!r}: linearize needs q of {lay.nq} and u of {n} values, "
                             f"got {q.shape} and {u.shape}")
        if getattr(backend, "backend", None) == "c" and not locked:
            return self._evaluate_compiled(t_val, q, u, p, backend)
        keep_u = list(range(n))
        if locked:
            keep_u = self._unlocked_speeds(locked, u)
        M, f = backend.mass_matrix_and_forcing(t_val, q, u, p)
        ks = np.array(keep_u, dtype=int)
        a = np.zeros(n)
        Ms = M[np.ix_(ks, ks)]
        try:
            c = np.linalg.cholesky(Ms)
        except np.linalg.LinAlgError:
            raise ModelError(f"model {self.model.name!r}: M* is not positive definite at this state") from None
        solve = lambda X: np.linalg.solve(c.T, np.linalg.solve(c, X))  # noqa: E731
        a[ks] = solve(f[ks])
        pv = backend.parameter_vector(p, float(t_val))
        Jr_y, Jr_w, Jqd_y, Jqd_w = self._blocks(t_val, q, u, a, pv)
        ny = lay.nt + n
        A = np.zeros((ny, ny))
        B = np.zeros((ny, len(self.input_symbols)))
        rows = [k for k, _ in lay.plain]
        A[rows] = Jqd_y
        B[rows] = Jqd_w
        for rb in lay.rotations:
            w = u[rb.u_offset:rb.u_offset + 3]
            A[rb.t_offset:rb.t_offset + 3, rb.t_offset:rb.t_offset + 3] = -0.5 * _skew(w)
            A[rb.t_offset:rb.t_offset + 3, lay.nt + rb.u_offset:lay.nt + rb.u_offset + 3] = np.eye(3)
        A[lay.nt + ks] = solve(Jr_y[ks])
        B[lay.nt + ks] = solve(Jr_w[ks])
        if locked:
            keep = self._kept_tangent(locked) + [lay.nt + i for i in keep_u]
            A, B = A[np.ix_(keep, keep)], B[keep]
        return A, B

    def _locked_indices(self, locked: Sequence[str]) -> tuple[list[int], list[int]]:
        m, lay = self.model, self.layout
        names = [s.name for s in m.free_coordinates]
        tq, tu = [], []
        for name in locked:
            if name not in names or name not in lay.names:
                lockable = [b.coordinates[0].name for b in m.bodies
                            if type(b.joint).__name__ in ("Revolute", "Prismatic") and b.coordinates[0].name in names]
                raise ModelError(f"model {m.name!r}: cannot lock {name!r}; lockable are the joint coordinates "
                                 f"{', '.join(lockable) or '(none)'}")
            speed = m.speed_of(name) if any(b.coordinates and b.coordinates[0].name == name and
                                            type(b.joint).__name__ in ("Revolute", "Prismatic")
                                            for b in m.bodies) else None
            if speed is None:
                raise ModelError(f"model {m.name!r}: cannot lock {name!r}: only revolute and prismatic "
                                 "coordinates can be locked")
            tq.append(lay.names.index(name))
            tu.append(m.free_speeds.index(speed))
        return tq, tu

    def _unlocked_speeds(self, locked, u) -> list[int]:
        _, tu = self._locked_indices(locked)
        bad = [self.model.free_speeds[i].name for i in tu if u[i] != 0]
        if bad:
            raise ModelError(f"model {self.model.name!r}: locked joints are at rest; {', '.join(bad)} must be 0")
        return [i for i in range(len(u)) if i not in tu]

    def _kept_tangent(self, locked) -> list[int]:
        tq, _ = self._locked_indices(locked)
        return [i for i in range(self.layout.nt) if i not in tq]

    # ------------------------------------------------------------------ equilibrium
    def equilibrium(self, p: Mapping[str, float], q0=None, *, t_val: float = 0.0, fixed: Sequence[str] = (),
                    solve_inputs: Sequence[str] = (), unbalanced: Sequence[str] = (), tol: float = 1e-9,
                    max_iter: int = 50, backend=None) -> Equilibrium:
        """Newton's method (minimum-norm steps, so neutral directions keep their start) on forcing(q, 0) = 0."""
        dm, lay, m = self.derived, self.layout, self.model
        n = self.equations.nf
        backend = backend or dm.numeric
        q = np.array(backend.initial_configuration() if q0 is None else q0, dtype=float).reshape(-1)
        if q.shape != (lay.nq,):
            raise ModelError(f"model {m.name!r}: equilibrium: q0 needs {lay.nq} values, got {q.shape}")
        for name in fixed:
            if name not in lay.names:
                raise ModelError(f"model {m.name!r}: equilibrium: cannot fix {name!r}; coordinates: "
                                 f"{', '.join(lay.names)}")
        inputs = dm.inputs
        for name in solve_inputs:
            if name not in inputs:
                raise ModelError(f"model {m.name!r}: equilibrium: unknown input {name!r}; the inputs are "
                                 f"{', '.join(inputs) or 'none'}")
        for name in unbalanced:
            if name not in dm.speeds:
                raise ModelError(f"model {m.name!r}: equilibrium: unknown speed {name!r} in unbalanced; speeds: "
                                 f"{', '.join(dm.speeds)}")
        rows = [i for i, nm in enumerate(dm.speeds) if nm not in unbalanced]
        p = dict(p)
        cols = [k for k, nm in enumerate(lay.names) if nm not in fixed]
        wcols = [inputs.index(nm) for nm in solve_inputs]
        for nm in solve_inputs:
            p.setdefault(nm, 0.0)
        u = np.zeros(n)
        res = np.inf
        zero_a = np.zeros(n)
        for it in range(max_iter + 1):
            # static: the generalized forces vanish (forcing(q, 0) = 0, the balanced rows)
            M, f = backend.mass_matrix_and_forcing(t_val, q, u, p)
            f_bal = np.zeros(n)
            f_bal[rows] = f[rows]
            acc = np.linalg.solve(M, f_bal) if n else f_bal
            res = float(np.max(np.abs(acc))) if n else 0.0
            if res <= tol:
                return Equilibrium(q, {nm: float(p[nm]) for nm in inputs if nm in p}, res, it)
            if it == max_iter:
                break
            pv = backend.parameter_vector(p, float(t_val))
            Jr_y, Jr_w, _, _ = self._blocks(t_val, q, u, zero_a, pv)
            J = np.hstack([Jr_y[:, cols], Jr_w[:, wcols]])[rows]
            step = -np.linalg.lstsq(J, f[rows], rcond=1e-12)[0]
            dq = np.zeros(lay.nt)
            dq[cols] = step[:len(cols)]
            q = lay.retract(q, dq)
            for k, nm in zip(range(len(cols), len(step)), solve_inputs):
                p[nm] = float(p[nm]) + float(step[k])
        r = acc
        worst = int(np.argmax(np.abs(r)))
        raise EquilibriumError(f"model {m.name!r}: no static equilibrium found in {max_iter} Newton steps; "
                               f"residual max |u̇| = {res:.3g} (largest in the row of {dm.speeds[worst]})")


# ---------------------------------------------------------------------------------- modal analysis
# (additive: modes of the linearisation, the state-space eigenproblem and the undamped K φ = ω² M* φ)

__all__ += ["Mode", "ModalAnalysis", "NormalModes", "modal_analysis", "normal_modes"]


def _shape(names: Sequence[str], v: np.ndarray) -> dict[str, complex]:
    """The configuration part of an eigenvector scaled so that its largest component is 1."""
    k = int(np.argmax(np.abs(v)))
    v = v / v[k] if abs(v[k]) > 0 else v
    return {n: complex(x) for n, x in zip(names, v)}


@dataclass(frozen=True)
class Mode:
    """One mode of δẏ = A δy: the eigenvalue λ (of a pair λ, λ̄ if oscillatory) and its shape.

    ``shape``: the configuration part δq of the eigenvector by tangent coordinate, scaled so that
    its largest component is 1 (complex: amplitude and phase; real for an undamped mode). The
    components keep their units (m, rad), so "largest" compares metres with radians.
    """

    eigenvalue: complex  #: λ, 1/s (Im λ > 0 for an oscillatory mode)
    shape: dict[str, complex]

    @property
    def natural_frequency(self) -> float:
        """ω_n = abs(λ), rad/s."""
        return abs(self.eigenvalue)

    @property
    def damped_frequency(self) -> float:
        """ω_d = Im λ, rad/s (0 for an aperiodic mode)."""
        return float(self.eigenvalue.imag)

    @property
    def damping_ratio(self) -> float:
        """ζ = −Re λ / abs(λ) (nan for λ = 0)."""
        return -self.eigenvalue.real / abs(self.eigenvalue) if abs(self.eigenvalue) > 0 else math.nan

    @property
    def period(self) -> float:
        """Damped period 2π/ω_d, s (inf for an aperiodic mode)."""
        return 2 * math.pi / self.damped_frequency if self.damped_frequency > 0 else math.inf

    @property
    def natural_period(self) -> float:
        """2π/ω_n, s."""
        return 2 * math.pi / self.natural_frequency if self.natural_frequency > 0 else math.inf

    def share(self, name: str) -> float:
        """|δq_name| / ‖δq‖ of the shape (how much of the mode is that coordinate, in its units)."""
        v = np.array(list(self.shape.values()))
        return float(abs(self.shape[name]) / np.linalg.norm(v))


@dataclass(frozen=True)
class ModalAnalysis:
    """The eigenvalues and eigenvectors of the linearisation δẏ = A δy + B δw at a state.

    ``coordinates``: the tangent coordinates of δq (A's first rows), ``speeds`` those of δu;
    ``modes``: the oscillatory modes, one per conjugate pair, by increasing ω_n; ``aperiodic``:
    the modes with a real λ (rigid-body directions λ = 0, pure decays λ < 0, instabilities λ > 0).
    """

    A: np.ndarray
    B: np.ndarray
    coordinates: list[str]
    speeds: list[str]
    eigenvalues: np.ndarray
    modes: list[Mode]
    aperiodic: list[Mode]

    def mode_of(self, name: str) -> Mode:
        """The oscillatory mode in which the coordinate ``name`` has the largest :meth:`Mode.share`."""
        if name not in self.coordinates:
            raise ModelError(f"mode_of: unknown coordinate {name!r}; coordinates: {', '.join(self.coordinates)}")
        if not self.modes:
            raise ModelError("mode_of: the linearisation has no oscillatory mode")
        return max(self.modes, key=lambda m: m.share(name))


def _kept(derived, locked: Sequence[str], u) -> tuple[list[str], list[int]]:
    """Tangent names and speed indices that :meth:`DerivedModel.linearize` keeps with ``locked``."""
    lin = derived.linear
    names = list(lin.layout.names)
    if not locked:
        return names, list(range(len(derived.speeds)))
    return [names[i] for i in lin._kept_tangent(locked)], lin._unlocked_speeds(locked, u)


def modal_analysis(derived, q, p: Mapping[str, float], inputs=None, *, u=None, t: float = 0.0,
                   locked: Sequence[str] = (), backend=None, tol: float = 1e-9) -> ModalAnalysis:
    """Modes of the linearisation at (t, q, u) (default u = 0): the eigenproblem A v = λ v of
    :meth:`DerivedModel.linearize` (same arguments), split into oscillatory and aperiodic modes.

    For a damped mode λ = −ζ ω_n ± i ω_n √(1 − ζ²). At a state that is not an equilibrium the
    eigenvalues describe the Jacobian there, not the motion's stability (see the module docstring).
    Eigenvalues with abs(Im λ) ≤ ``tol``·max(1, abs(λ)) count as real.

    >>> from mfm_sym import derive, models
    >>> dm = derive(models.planar_pendulum())
    >>> ma = modal_analysis(dm, [0.0], {"m": 1.0, "J": 0.0, "l": 1.0, "g": 9.81})
    >>> round(ma.modes[0].natural_frequency ** 2, 9)       # g/l
    9.81
    """
    n = len(derived.speeds)
    u = np.zeros(n) if u is None else np.asarray(u, dtype=float).reshape(-1)
    A, B = derived.linearize(q, u, p, inputs, t, locked=locked, backend=backend)
    coords, keep_u = _kept(derived, locked, u)
    nt = len(coords)
    lam, vec = np.linalg.eig(A)
    modes, aperiodic = [], []
    for k in range(len(lam)):
        lk = complex(lam[k])
        v = vec[:nt, k]
        if np.linalg.norm(v) < 1e-12 * max(1.0, np.linalg.norm(vec[:, k])):
            v = vec[nt:, k]  # a mode of the speeds alone (no configuration part)
        if abs(lk.imag) <= tol * max(1.0, abs(lk)):
            aperiodic.append(Mode(complex(lk.real, 0.0), _shape(coords, v)))
        elif lk.imag > 0:
            modes.append(Mode(lk, _shape(coords, v)))
    modes.sort(key=lambda m: m.natural_frequency)
    aperiodic.sort(key=lambda m: m.eigenvalue.real)
    return ModalAnalysis(A, B, coords, [derived.speeds[i] for i in keep_u], lam, modes, aperiodic)


@dataclass(frozen=True)
class NormalModes:
    """Undamped normal modes K φ = ω² M* φ at a static equilibrium (see :func:`normal_modes`).

    ``M``: M* there; ``K`` = −∂F*/∂δq (stiffness); ``C`` = −∂F*/∂u (the damping the undamped
    problem leaves out); ``omega_squared`` ascending; ``shapes[:, k]`` the mode φ_k, scaled so that
    its largest component is 1; ``frequencies`` √(ω²) in rad/s (nan where ω² < 0: unstable).
    """

    coordinates: list[str]
    M: np.ndarray
    K: np.ndarray
    C: np.ndarray
    omega_squared: np.ndarray
    shapes: np.ndarray
    residual: float  #: max |u̇| at the state (0 at an exact equilibrium)

    @property
    def frequencies(self) -> np.ndarray:
        with np.errstate(invalid="ignore"):
            return np.where(self.omega_squared >= 0, np.sqrt(np.abs(self.omega_squared)), np.nan)

    @property
    def periods(self) -> np.ndarray:
        """2π/ω, s (inf for ω = 0)."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return 2 * math.pi / self.frequencies

    def shape(self, k: int) -> dict[str, float]:
        """Mode ``k`` by coordinate name."""
        return {n: float(x) for n, x in zip(self.coordinates, self.shapes[:, k])}


def normal_modes(derived, q, p: Mapping[str, float], inputs=None, *, t: float = 0.0,
                 locked: Sequence[str] = (), backend=None, symmetry_tol: float = 1e-8) -> NormalModes:
    """The undamped normal modes at a static equilibrium q (u = 0): K φ = ω² M* φ (Eq. 61 linearised,
    M* δq̈ = −K δq − C δq̇ with C left out).

    M* is Eq. 61's mass matrix at q, K = −∂F*/∂δq, C = −∂F*/∂u, both read off A of
    :meth:`DerivedModel.linearize` (K = −M* ∂u̇/∂δq). This needs δq̇ = u at rest (true for
    joint angles and for a free base: ẋ and δθ̇ = ω); otherwise refused by name. A symmetric K
    (a conservative system) is solved as a symmetric problem (real ω² and shapes); an asymmetric
    one (follower loads) is refused: use :func:`modal_analysis`.

    >>> from mfm_sym import derive, models
    >>> dm = derive(models.planar_pendulum())
    >>> nm = normal_modes(dm, [0.0], {"m": 2.0, "J": 0.5, "l": 1.0, "g": 9.81})
    >>> round(float(nm.omega_squared[0]), 9)               # m g l / (J + m l²)
    7.848
    """
    n = len(derived.speeds)
    u = np.zeros(n)
    A, _ = derived.linearize(q, u, p, inputs, t, locked=locked, backend=backend)
    coords, keep_u = _kept(derived, locked, u)
    nt, nu = len(coords), len(keep_u)
    if nt != nu or not (np.allclose(A[:nt, :nt], 0, atol=1e-12) and np.allclose(A[:nt, nt:], np.eye(nt), atol=1e-12)):
        raise ModelError(f"model {derived.model.name!r}: normal_modes needs δq̇ = u at rest (coordinates "
                         f"{', '.join(coords)}; speeds {', '.join(derived.speeds[i] for i in keep_u)}); "
                         "use modal_analysis")
    backend = backend or derived.numeric
    pv = input_parameters(derived, p, inputs)
    M, f = backend.mass_matrix_and_forcing(t, np.asarray(q, dtype=float), u, pv)
    ks = np.array(keep_u, dtype=int)
    M = M[np.ix_(ks, ks)]
    residual = float(np.max(np.abs(np.linalg.solve(M, f[ks])))) if nu else 0.0
    K = -M @ A[nt:, :nt]
    C = -M @ A[nt:, nt:]
    scale = max(1.0, float(np.max(np.abs(K))))
    if not np.allclose(K, K.T, atol=symmetry_tol * scale, rtol=0):
        i, j = np.unravel_index(int(np.argmax(np.abs(K - K.T))), K.shape)
        raise ModelError(f"model {derived.model.name!r}: normal_modes: K is not symmetric (K[{coords[i]}, "
                         f"{coords[j]}] − K[{coords[j]}, {coords[i]}] = {K[i, j] - K[j, i]:.3g}); "
                         "use modal_analysis")
    K = 0.5 * (K + K.T)
    L = np.linalg.cholesky(0.5 * (M + M.T))
    Li = np.linalg.inv(L)
    w2, Y = np.linalg.eigh(Li @ K @ Li.T)
    Phi = Li.T @ Y
    for k in range(Phi.shape[1]):
        j = int(np.argmax(np.abs(Phi[:, k])))
        Phi[:, k] /= Phi[j, k]
    return NormalModes(coords, M, K, C, w2, Phi, residual)
