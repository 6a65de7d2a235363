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
        self.coordinates: list[str] = [s.name for s in model.free_coordinates]
        self.speeds: list[str] = [s.name for s in model.free_speeds]
        pres = model.prescriptions
        speeds = model.speeds
        pres_speeds = set(model.prescribed_speeds)
        f = [i for i, u in enumerate(speeds) if u not in pres_speeds]
        c = [i for i, u in enumerate(speeds) if u in pres_speeds]
        speed_to_q = {model.speed_of(q): q for q in pres}
        self._pres_q = [speed_to_q[speeds[i]] for i in c]  # prescribed coordinates, ordered like their speeds
        self._nf, self._nc = len(f), len(c)
        self._nq = len(model.free_coordinates)
        # the prescribed motions are substituted once, here: q_c → q_c(t), q̇_c → q̇_c(t)
        sub: dict = {}
        for q, pr in pres.items():
            sub[q] = pr.angle
            sub[model.speed_of(q)] = pr.rate
        self._sub = sub
        Ms = kinetics.M_star.xreplace(sub)
        h = (kinetics.F_star - kinetics.N_star_qdot).xreplace(sub)
        acc_c = sp.Matrix([pres[q].acceleration for q in self._pres_q])
        M_ff, rhs_f = Ms.extract(f, f), h.extract(f, [0])
        if c:
            rhs_f -= Ms.extract(f, c) * acc_c
            M_cf, rest_c = Ms.extract(c, f), Ms.extract(c, c) * acc_c - h.extract(c, [0])
        else:
            M_cf, rest_c = sp.zeros(0, len(f)), sp.zeros(0, 1)
        rates = kin.rates
        qdot = [sp.sympify(rates[q]).xreplace(sub) for q in model.free_coordinates]
        args = [t, *model.free_coordinates, *model.free_speeds, *self._param_syms]
        self._args = args
        stray = set().union(set(), *(sp.sympify(e).free_symbols for e in [*M_ff, *rhs_f, *qdot, *M_cf, *rest_c]))
        stray -= set(args)
        if stray:  # pragma: no cover - a prescription is checked when it is made
            raise ValueError(f"model {model.name!r}: equations still contain {sorted(map(str, stray))}")
        # one scalar function for everything the right-hand side needs: shared cse, Python floats
        self._rate_fn = _lambdify_flat(args, [*M_ff, *rhs_f, *qdot])
        self._force_fn = _lambdify_flat(args, [*M_cf, *rest_c])
        self._M_fn = _lambdify_flat(args, list(M_ff))
        pargs = [t, *self._param_syms]
        self._pres_fn = _lambdify_flat(pargs, [e for q in self._pres_q
                                               for e in (pres[q].angle, pres[q].rate, pres[q].acceleration)])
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
        """Rows (q, q̇, q̈) of the prescribed coordinates at time t, in the order of their speeds."""
        if not self._pres_q:
            return np.zeros((0, 3))
        return np.array(self._pres_fn(float(t_val), *self.parameter_vector(p, t_val)), dtype=float).reshape(-1, 3)

    def _arguments(self, t_val: float, q, u, p) -> list[float]:
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.size != self._nq:
            raise ValueError(f"model {self.model.name!r}: q needs {self._nq} values ({', '.join(self.coordinates)}), "
                             f"got {q.size}")
        if u is None:
            u = np.zeros(self._nf)
        else:
            u = np.asarray(u, dtype=float).reshape(-1)
            if u.size != self._nf:
                raise ValueError(f"model {self.model.name!r}: u needs {self._nf} values ({', '.join(self.speeds)}), "
                                 f"got {u.size}")
        return [float(t_val), *q.tolist(), *u.tolist(), *self.parameter_vector(p, t_val)]

    def _system(self, t_val: float, q, u, p):
        """(M*_ff, rhs_f, q̇) at a state: M*_ff u̇ = rhs_f."""
        flat = self._rate_fn(*self._arguments(t_val, q, u, p))
        n, nn = self._nf, self._nf * self._nf
        return (np.array(flat[:nn], dtype=float).reshape(n, n), np.array(flat[nn:nn + n], dtype=float),
                np.array(flat[nn + n:], dtype=float))

    # ------------------------------------------------------------------ the interface
    def mass_matrix(self, t_val: float, q, p) -> np.ndarray:
        """M* restricted to the free essential velocities (Eq. 61)."""
        flat = self._M_fn(*self._arguments(t_val, q, None, p))
        return np.array(flat, dtype=float).reshape(self._nf, self._nf)

    def forcing(self, t_val: float, q, u, p) -> np.ndarray:
        """F* − N* q̇ − M*_fp q̈_p for the free rows, so that mass_matrix · u̇ = forcing."""
        return self._system(t_val, q, u, p)[1]

    def qdot(self, t_val: float, q, u, p) -> np.ndarray:
        """Rates of the free configuration: joint rates, ẋ, and Ṙ = R ω̃ (Eq. 67) row-major."""
        return self._system(t_val, q, u, p)[2]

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
        M, rhs, _ = self._system(t_val, q, u, p)
        return self._solve(t_val, q, p, M, rhs)

    def rhs(self, t_val: float, y, p) -> np.ndarray:
        """d/dt [q, u] for ``scipy.integrate.solve_ivp`` (call as ``lambda t, y: rhs(t, y, p)``)."""
        y = np.asarray(y, dtype=float)
        q, u = y[: self._nq], y[self._nq:]
        M, rhs, qd = self._system(t_val, q, u, p)
        return np.concatenate([qd, self._solve(t_val, q, p, M, rhs)])

    def joint_forces(self, t_val: float, q, u, p) -> dict[str, float]:
        """Inverse dynamics: the generalized force each prescribed joint must receive (a motor torque
        or force) on top of the modelled loads, so that the prescribed motion happens."""
        if not self._pres_q:
            return {}
        args = self._arguments(t_val, q, u, p)
        acc = self.accelerations(t_val, q, u, p) if self._nf else np.zeros(0)
        flat = self._force_fn(*args)
        nc, nf = self._nc, self._nf
        M_cf = np.array(flat[: nc * nf], dtype=float).reshape(nc, nf)
        rest = np.array(flat[nc * nf:], dtype=float)
        tau = M_cf @ acc + rest
        return {q.name: float(v) for q, v in zip(self._pres_q, tau)}

    # ------------------------------------------------------------------ energy and momenta
    def energy(self, t_val: float, q, u, p) -> tuple[float, float]:
        """Kinetic energy K (Eq. 38) and gravitational potential U (Eq. 41)."""
        if self._energy_fn is None:
            k = self._kinetics
            self._energy_fn = _lambdify_flat(self._args, [sp.sympify(k.kinetic_energy).xreplace(self._sub),
                                                          sp.sympify(k.potential_energy).xreplace(self._sub)])
        K, U = self._energy_fn(*self._arguments(t_val, q, u, p))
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
            self._momenta_fn = _lambdify_flat(self._args, [*L.xreplace(self._sub), *H.xreplace(self._sub)])
        out = np.array(self._momenta_fn(*self._arguments(t_val, q, u, p)), dtype=float)
        return out[:3], out[3:]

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
