"""Numeric functions of a derived model: lambdified (with cse) to numpy, never inverting M* symbolically.

The stable interface (documented in the README):

* ``q``: the free configuration, body by body — a free base gives x^(α) (3, inertial) then
  R^(α) as 9 numbers row-major; a spherical root gives R^(α) (9); a revolute or prismatic
  joint gives its coordinate; prescribed coordinates are left out (they are functions of t);
* ``u``: the free essential velocities in the model's order (see ``speeds``);
* ``p``: a dict of parameter values by name; a value may also be a callable of t;
* ``mass_matrix(t, q, p) @ u̇ = forcing(t, q, u, p)``.
"""

from __future__ import annotations

from typing import Callable, Mapping

import numpy as np
import sympy as sp
from scipy.linalg.lapack import dpotrf as _potrf
from scipy.linalg.lapack import dpotrs as _potrs

from .model import Free, Model, Spherical, t

__all__ = ["NumericModel", "SingularMassMatrixError", "ParameterError"]


class SingularMassMatrixError(np.linalg.LinAlgError):
    """M* is singular at an evaluated state; the message says which essential velocities and why."""


class ParameterError(KeyError):
    """A parameter value is missing or not a number."""

    def __str__(self) -> str:  # KeyError quotes its message otherwise
        return str(self.args[0])


def _lambdify(args: list, expr) -> Callable:
    return sp.lambdify(args, expr, modules="numpy", cse=True)


def _lambdify_flat(args: list, entries: list) -> Callable:
    """A cse'd function returning a flat list of floats (scalar ``math`` code: faster than numpy
    for the few hundred scalar operations of one evaluation)."""
    return sp.lambdify(args, entries, modules="math", cse=True)


class NumericModel:
    """Lambdified M*, N* q̇, F*, kinematic rates, energy and momenta of a derived model."""

    def __init__(self, model: Model, kin, kinetics):
        self.model = model
        self._kin = kin
        self._kinetics = kinetics
        self.parameters: list[str] = [s.name for s in model.parameters]
        self._param_syms = model.parameters
        self._q_all = model.coordinates
        self._u_all = model.speeds
        self.coordinates: list[str] = [s.name for s in model.free_coordinates]
        self.speeds: list[str] = [s.name for s in model.free_speeds]
        pres = model.prescriptions
        self._q_free_idx = np.array([i for i, q in enumerate(self._q_all) if q not in pres], dtype=int)
        self._q_pres_idx = np.array([i for i, q in enumerate(self._q_all) if q in pres], dtype=int)
        pres_speeds = set(model.prescribed_speeds)
        self._u_free_idx = np.array([i for i, u in enumerate(self._u_all) if u not in pres_speeds], dtype=int)
        self._u_pres_idx = np.array([i for i, u in enumerate(self._u_all) if u in pres_speeds], dtype=int)
        # prescribed coordinates, ordered like their speeds
        pres_q = [q for q in self._q_all if q in pres]
        self._pres_q = pres_q
        args = [t, *self._q_all, *self._u_all, *self._param_syms]
        self._args = args
        rates = kin.rates
        n = len(self._u_all)
        self._n = n
        self._nq = len(self._q_free_idx)
        M_entries = list(kinetics.M_star)
        h_entries = list(kinetics.F_star - kinetics.N_star_qdot)
        qd_entries = [rates[q] for q in model.free_coordinates]
        # one scalar function for everything the right-hand side needs: shared cse, Python floats
        self._all_fn = _lambdify_flat(args, M_entries + h_entries + qd_entries)
        self._M_fn = _lambdify_flat(args, M_entries)
        pargs = [t, *self._param_syms]
        self._pres_fn = _lambdify(
            pargs,
            sp.Matrix([[pres[q].angle, pres[q].rate, pres[q].acceleration] for q in pres_q]) if pres_q else sp.zeros(0, 3),
        )
        self._energy_fn = None
        self._momenta_fn = None
        self._pcache = None

    # ------------------------------------------------------------------ argument assembly
    def parameter_vector(self, p: Mapping[str, float], t_val: float = 0.0) -> list[float]:
        """Values of the parameters in ``self.parameters`` order; callables are evaluated at t.

        The checked values of the last dict are cached: a later call with the same values skips
        the checks (callables are always evaluated again).
        """
        key = id(p)
        cache = self._pcache
        if cache is not None and cache[0] == key:
            values = [p.get(n) for n in self.parameters]
            if values == cache[1]:
                base, calls = cache[2], cache[3]
                if not calls:
                    return base
                out = list(base)
                for i, f in calls:
                    out[i] = float(f(t_val))
                return out
        out = self._parameter_vector(p, t_val)
        calls = [(i, p[n]) for i, n in enumerate(self.parameters) if callable(p[n])]
        self._pcache = (key, [p.get(n) for n in self.parameters], out, calls)
        return list(out) if calls else out

    def _parameter_vector(self, p: Mapping[str, float], t_val: float) -> list[float]:
        out = []
        missing = [n for n in self.parameters if n not in p]
        if missing:
            raise ParameterError(f"model {self.model.name!r}: missing parameter values for {', '.join(missing)}")
        for n in self.parameters:
            v = p[n]
            if callable(v):
                v = v(t_val)
            try:
                out.append(float(v))
            except (TypeError, ValueError):
                raise ParameterError(f"model {self.model.name!r}: parameter {n!r} = {v!r} is not a number") from None
        return out

    def prescribed(self, t_val: float, p: Mapping[str, float]) -> np.ndarray:
        """Rows (q, q̇, q̈) of the prescribed coordinates at time t."""
        if not self._pres_q:
            return np.zeros((0, 3))
        return np.asarray(self._pres_fn(t_val, *self.parameter_vector(p, t_val)), dtype=float).reshape(-1, 3)

    def _full(self, t_val: float, q, u, p) -> tuple[list, np.ndarray]:
        q = np.asarray(q, dtype=float).reshape(-1)
        nq, nu = len(self._q_free_idx), len(self._u_free_idx)
        if q.size != nq:
            raise ValueError(f"model {self.model.name!r}: q needs {nq} values ({', '.join(self.coordinates)}), got {q.size}")
        pv = self.parameter_vector(p, t_val)
        pres = self.prescribed(t_val, p)
        q_all = np.empty(len(self._q_all))
        q_all[self._q_free_idx] = q
        q_all[self._q_pres_idx] = pres[:, 0]
        u_all = np.empty(len(self._u_all))
        if u is not None:
            u = np.asarray(u, dtype=float).reshape(-1)
            if u.size != nu:
                raise ValueError(f"model {self.model.name!r}: u needs {nu} values ({', '.join(self.speeds)}), got {u.size}")
            u_all[self._u_free_idx] = u
        else:
            u_all[self._u_free_idx] = 0.0
        u_all[self._u_pres_idx] = pres[:, 1]
        return [float(t_val), *q_all.tolist(), *u_all.tolist(), *pv], pres

    # ------------------------------------------------------------------ the interface
    def _evaluate(self, t_val: float, q, u, p):
        """(M* over all speeds, h = F* − N*q̇, q̇ of the free configuration, prescribed rows)."""
        args, pres = self._full(t_val, q, u, p)
        flat = self._all_fn(*args)
        n, nn = self._n, self._n * self._n
        M = np.array(flat[:nn], dtype=float).reshape(n, n)
        h = np.array(flat[nn:nn + n], dtype=float)
        qd = np.array(flat[nn + n:], dtype=float)
        return M, h, qd, pres

    def full_mass_matrix(self, t_val: float, q, p) -> np.ndarray:
        """M* over all essential velocities (free and prescribed)."""
        args, _ = self._full(t_val, q, None, p)
        return np.array(self._M_fn(*args), dtype=float).reshape(self._n, self._n)

    def mass_matrix(self, t_val: float, q, p) -> np.ndarray:
        """M* restricted to the free essential velocities (Eq. 61)."""
        M = self.full_mass_matrix(t_val, q, p)
        f = self._u_free_idx
        return M[np.ix_(f, f)]

    def _free_system(self, M, h, pres):
        f, c = self._u_free_idx, self._u_pres_idx
        rhs = h[f]
        if c.size:
            rhs = rhs - M[np.ix_(f, c)] @ pres[:, 2]
        return M[np.ix_(f, f)], rhs

    def forcing(self, t_val: float, q, u, p) -> np.ndarray:
        """F* − N* q̇ − M*_fp q̈_p for the free rows, so that mass_matrix · u̇ = forcing."""
        M, h, _, pres = self._evaluate(t_val, q, u, p)
        return self._free_system(M, h, pres)[1]

    def qdot(self, t_val: float, q, u, p) -> np.ndarray:
        """Rates of the free configuration: joint rates, ẋ, and Ṙ = R ω̃ (Eq. 67) row-major."""
        return self._evaluate(t_val, q, u, p)[2]

    def _solve(self, t_val, q, p, M, rhs) -> np.ndarray:
        """Cholesky factorization and solve (LAPACK potrf/potrs); M* not positive definite → error."""
        if M.shape[0] == 0:
            return np.zeros(0)
        c, info = _potrf(M, lower=True, clean=False)
        if info != 0:
            raise SingularMassMatrixError(self.explain_singular(t_val, q, p, M))
        x, info = _potrs(c, rhs, lower=True)
        return x

    def accelerations(self, t_val: float, q, u, p) -> np.ndarray:
        """u̇ from M* u̇ = forcing, solved numerically; a singular M* raises a clear error."""
        M, h, _, pres = self._evaluate(t_val, q, u, p)
        Mf, rhs = self._free_system(M, h, pres)
        return self._solve(t_val, q, p, Mf, rhs)

    def rhs(self, t_val: float, y, p) -> np.ndarray:
        """d/dt [q, u] for ``scipy.integrate.solve_ivp`` (call as ``lambda t, y: rhs(t, y, p)``)."""
        y = np.asarray(y, dtype=float)
        nq = self._nq
        q, u = y[:nq], y[nq:]
        M, h, qd, pres = self._evaluate(t_val, q, u, p)
        Mf, rhs = self._free_system(M, h, pres)
        return np.concatenate([qd, self._solve(t_val, q, p, Mf, rhs)])

    def joint_forces(self, t_val: float, q, u, p) -> dict[str, float]:
        """Inverse dynamics: the generalized force each prescribed joint must receive (a motor torque
        or force) on top of the modelled loads, so that the prescribed motion happens."""
        if not self._pres_q:
            return {}
        M, h, _, pres = self._evaluate(t_val, q, u, p)
        acc = np.empty(len(self._u_all))
        if self._u_free_idx.size:
            Mf, rhs = self._free_system(M, h, pres)
            acc[self._u_free_idx] = self._solve(t_val, q, p, Mf, rhs)
        acc[self._u_pres_idx] = pres[:, 2]
        resid = M @ acc - h
        return {q.name: float(resid[i]) for q, i in zip(self._pres_q, self._u_pres_idx)}

    # ------------------------------------------------------------------ energy and momenta
    def energy(self, t_val: float, q, u, p) -> tuple[float, float]:
        """Kinetic energy K (Eq. 38) and gravitational potential U (Eq. 41)."""
        if self._energy_fn is None:
            k = self._kinetics
            self._energy_fn = _lambdify(self._args, [k.kinetic_energy, k.potential_energy])
        args, _ = self._full(t_val, q, u, p)
        K, U = self._energy_fn(*args)
        return float(K), float(U)

    def momenta(self, t_val: float, q, u, p) -> tuple[np.ndarray, np.ndarray]:
        """Total linear momentum and angular momentum about the inertial origin, inertial components."""
        if self.model.dim != 3:
            raise ValueError("momenta are available for 3D models")
        if self._momenta_fn is None:
            L = sp.zeros(3, 1)
            H = sp.zeros(3, 1)
            for b, bk in zip(self.model.bodies, self._kin.bodies):
                Lb = b.mass * bk.xdot
                L += Lb
                H += bk.x.cross(Lb) + bk.R * (b.inertia * bk.omega)
            self._momenta_fn = _lambdify(self._args, [L, H])
        args, _ = self._full(t_val, q, u, p)
        L, H = self._momenta_fn(*args)
        return np.asarray(L, dtype=float).reshape(-1), np.asarray(H, dtype=float).reshape(-1)

    # ------------------------------------------------------------------ diagnostics
    def explain_singular(self, t_val: float, q, p, M: np.ndarray | None = None) -> str:
        """Say which essential velocities make M* singular, and which bodies (without mass) they move."""
        if M is None:
            M = self.mass_matrix(t_val, q, p)
        w, V = np.linalg.eigh(0.5 * (M + M.T))
        scale = max(1.0, float(np.max(np.abs(w))))
        null = [V[:, i] for i in range(len(w)) if w[i] <= 1e-12 * scale]
        if not null:
            return f"model {self.model.name!r}: M* is not positive definite at t = {t_val} (eigenvalues {w})"
        names = sorted({self.speeds[j] for v in null for j in np.flatnonzero(np.abs(v) > 1e-6)})
        args, _ = self._full(t_val, q, None, p)
        pv = dict(zip(self._param_syms, self.parameter_vector(p, t_val)))
        massless = []
        for b in self.model.bodies:
            mval = float(b.mass.subs(pv)) if b.mass.free_symbols else float(b.mass)
            Jval = np.array(b.inertia.subs(pv).tolist(), dtype=float)
            if mval == 0 and not Jval.any():
                massless.append(b.name)
        why = (f"; bodies without mass or inertia: {', '.join(massless)} — a coordinate that moves only "
               "massless bodies has no inertia, so its equation cannot be solved for its acceleration "
               "(prescribe it, or give the bodies mass)") if massless else ""
        return (f"model {self.model.name!r}: the mass matrix M* is singular at t = {t_val}: "
                f"the essential velocities {', '.join(names)} carry no inertia{why}")

    def check_singular(self, t_val: float, q, p) -> None:
        """Raise :class:`SingularMassMatrixError` if M* is singular at this state."""
        M = self.mass_matrix(t_val, q, p)
        try:
            np.linalg.cholesky(M)
        except np.linalg.LinAlgError:
            raise SingularMassMatrixError(self.explain_singular(t_val, q, p, M)) from None

    def initial_configuration(self) -> np.ndarray:
        """A convenient initial q: zero position, R = I, zero joint coordinates."""
        out = []
        for b in self.model.bodies:
            if isinstance(b.joint, Free):
                out += [0.0] * self.model.dim
            if isinstance(b.joint, (Free, Spherical)):
                out += list(np.eye(3).reshape(-1)) if self.model.dim == 3 else [0.0]
            elif b.coordinates and b.coordinates[0] not in self.model.prescriptions:
                out.append(0.0)
        return np.array(out)
