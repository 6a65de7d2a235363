"""The stable numeric interface, shared by every backend (lambdified, compiled C).

A backend implements a few *kernels* on batches — arrays T (N,), Q (N × n_q), U (N × n_u) and
P (N × n_p), C-contiguous float64 — and this class does the rest once for all of them: checking
shapes, NaN and parameters (each function asks only for the parameters it uses), evaluating
parameters given as callables of t, single states or batches, Cholesky solves and the error
messages. (The split follows Pinocchio's Model/Data: what the model is, kept apart from how one
evaluation is carried out.)

Every public function accepts one state (``t`` a number, ``q`` of shape (n_q,)) or a batch
(``q`` of shape (N, n_q), ``t`` a number or shape (N,)); a batch gives every output with a
leading axis N.
"""

from __future__ import annotations

import math
from typing import Mapping

import numpy as np
from scipy.linalg.lapack import dpotrf as _potrf
from scipy.linalg.lapack import dpotrs as _potrs

from ..model import Free, Spherical
from .equations import Equations

__all__ = ["NumericBackend", "BoundParameters", "SingularMassMatrixError", "ParameterError", "StateError"]


class SingularMassMatrixError(np.linalg.LinAlgError):
    """M* is singular at an evaluated state; the message says which essential velocities and why."""


class ParameterError(KeyError):
    """A parameter value is missing or not a number."""

    def __str__(self) -> str:  # KeyError quotes its message otherwise
        return str(self.args[0])


class StateError(ValueError):
    """t, q, u or u̇ has the wrong shape or holds values that are not finite."""


#: the groups each public function evaluates (their parameters are the ones it asks for)
_USES = {
    "mass_matrix": ("mass",),
    "forcing": ("forcing",),
    "mass_matrix_and_forcing": ("mass", "forcing"),
    "accelerations": ("mass", "forcing"),
    "qdot": ("qdot",),
    "rhs": ("mass", "forcing", "qdot"),
    "inverse_dynamics": ("mass", "forcing"),
    "joint_forces": ("mass", "forcing", "joint"),
    "energy": ("energy",),
    "energy_parts": ("mass", "energy_parts"),
    "momenta": ("momenta",),
    "prescribed": ("prescribed",),
}


class NumericBackend:
    """M*, forcing, u̇, q̇, rhs, inverse dynamics, energy and momenta of a derived model.

    Subclasses implement the kernels ``_k_system`` (M, forcing, q̇), ``_k_mass``, ``_k_joint``,
    ``_k_energy``, ``_k_momenta``, ``_k_prescribed`` and optionally ``_k_accelerations``.
    """

    backend = "abstract"

    def __init__(self, equations: Equations):
        self.equations = equations
        self.model = equations.model
        self.parameters: list[str] = list(equations.parameters)
        self._param_syms = equations.param_symbols
        self.coordinates: list[str] = list(equations.coordinates)
        self.speeds: list[str] = list(equations.speeds)
        self._pres_q = equations.prescribed_coordinates
        self._nq, self._nf, self._nc = equations.nq, equations.nf, equations.nc
        self._needs: dict[str, list[int]] = {}
        self._pcache = None
        self._fast_p: dict = {}
        self._qshape, self._ushape, self._yshape = (self._nq,), (self._nf,), (self._nq + self._nf,)

    # ------------------------------------------------------------------ parameters
    def parameters_of(self, function: str) -> list[str]:
        """The parameters ``function`` (e.g. ``"mass_matrix"``) depends on, in ``parameters`` order."""
        idx = self._needed(function)
        return [self.parameters[i] for i in idx]

    def _needed(self, function: str) -> list[int]:
        out = self._needs.get(function)
        if out is None:
            used = set(self.equations.parameters_used(*_USES[function]))
            out = [i for i, n in enumerate(self.parameters) if n in used]
            self._needs[function] = out
        return out

    def parameter_vector(self, p: Mapping[str, float], t_val: float = 0.0, function: str | None = None) -> list[float]:
        """Values of the parameters in ``self.parameters`` order; callables are evaluated at t.

        With ``function`` given, only the parameters it uses must be in ``p`` (the others are 0);
        without, all must be. The checked values of the last dict are cached.
        """
        if not isinstance(p, Mapping):
            raise ParameterError(f"model {self.model.name!r}: parameters must be a dict of values by name, "
                                 f"got {type(p).__name__}")
        key = (id(p), function)
        cache = self._pcache
        if cache is not None and cache[0] == key:
            values = [p.get(n) for n in self.parameters]
            if values == cache[1]:
                base, calls = cache[2], cache[3]
                if not calls:
                    return base
                out = list(base)
                for i, f in calls:
                    out[i] = self._number(f(t_val), self.parameters[i], finite=False)
                return out
        out = self._parameter_vector(p, t_val, function)
        calls = [(i, p[n]) for i, n in enumerate(self.parameters) if n in p and callable(p[n])]
        self._pcache = (key, [p.get(n) for n in self.parameters], out, calls)
        return list(out) if calls else out

    def _number(self, v, name: str, finite: bool = True) -> float:
        try:
            x = float(v)
        except (TypeError, ValueError):
            raise ParameterError(f"model {self.model.name!r}: parameter {name!r} = {v!r} is not a number") from None
        if finite and not math.isfinite(x):
            raise ParameterError(f"model {self.model.name!r}: parameter {name!r} = {v!r} is not finite")
        return x

    def _parameter_vector(self, p, t_val, function) -> list[float]:
        needed = set(self._needed(function)) if function else set(range(len(self.parameters)))
        missing = [n for i, n in enumerate(self.parameters) if i in needed and n not in p]
        if missing:
            raise ParameterError(f"model {self.model.name!r}: missing parameter values for {', '.join(missing)}"
                                 + (f" (needed by {function})" if function else ""))
        out = []
        for n in self.parameters:
            if n not in p:
                out.append(0.0)
                continue
            v = p[n]
            # a value given as a function of t may leave the finite range (the simulation reports when)
            out.append(self._number(v(t_val), n, finite=False) if callable(v) else self._number(v, n))
        return out

    # ------------------------------------------------------------------ one state, fast
    # A call with t a number, q and u numeric vectors of the right length and the same parameter
    # dict as the last call (unchanged, no callables) skips the general checks below: the backend
    # evaluates directly and checks only that the result is usable; anything else, and any error,
    # takes the general path, which checks and explains.
    def _fast(self, function: str, t_val, q, u, p, array: bool = False):
        if not isinstance(t_val, (float, int)) or type(q) is not np.ndarray or q.shape != self._qshape \
                or q.dtype.kind not in "fiu":
            return None
        if u is not None and (type(u) is not np.ndarray or u.shape != self._ushape or u.dtype.kind not in "fiu"):
            return None
        hit = self._fast_p.get(function)
        if hit is not None and hit[0] is p and hit[1] == tuple(map(p.get, self.parameters)):
            return hit[2]
        if not isinstance(p, dict) or any(callable(v) for v in p.values()):
            return None
        pv = self.parameter_vector(p, float(t_val), function)
        pv = np.array(pv, dtype=float) if array else list(pv)
        self._fast_p[function] = (p, tuple(map(p.get, self.parameters)), pv)
        return pv


    def bind(self, p: Mapping[str, float]) -> "BoundParameters":
        """The numeric functions with the parameter values ``p`` fixed: ``b = backend.bind(p)``, then
        ``b.accelerations(t, q, u)``, ``b.rhs(t, y)``, … (the same calls without ``p``, the same checks
        and errors). ``p`` is copied: bind again after changing a value. The compiled backend gives
        single states a faster path this way (see :class:`mfm_sym.numeric.compiled.CompiledModel`)."""
        return BoundParameters(self, p)

    # ------------------------------------------------------------------ argument assembly
    def _batch(self, function: str, t_val, q, u, p, *, need_q: bool = True, need_u: bool = True):
        """(T, Q, U, P, batched) as contiguous float64 arrays, checked."""
        name = self.model.name
        Q = self._array(q, self._nq, "q", self.coordinates) if need_q else None
        U = None
        if need_u and u is not None:
            U = self._array(u, self._nf, "u", self.speeds)
        T = np.asarray(t_val, dtype=float) if not callable(t_val) else None
        if T is None or T.ndim > 1:
            raise StateError(f"model {name!r}: t must be a number or a vector of times, got {t_val!r}")
        batched = (need_q and _is_batch(q)) or (need_u and _is_batch(u)) or T.ndim == 1
        sizes = [len(A) for A in (Q, U) if A is not None] + ([len(T)] if T.ndim == 1 else [])
        N = max(sizes, default=1)
        if T.ndim == 1 and len(T) not in (1, N):
            raise StateError(f"model {name!r}: {len(T)} times for {N} states")
        T = np.ascontiguousarray(np.broadcast_to(T.reshape(-1), (N,)), dtype=float)
        if not np.all(np.isfinite(T)):
            raise StateError(f"model {name!r}: t = {T[~np.isfinite(T)][0]} is not finite")
        if Q is not None:
            Q = self._broadcast(Q, N, "q")
        if need_u:
            U = np.zeros((N, self._nf)) if U is None else self._broadcast(U, N, "u")
        P = self._parameters(function, p, T)
        return T, Q, U, P, batched

    def _array(self, a, n: int, what: str, names: list[str]) -> np.ndarray:
        try:
            A = np.asarray(a, dtype=float)
        except (TypeError, ValueError):
            raise StateError(f"model {self.model.name!r}: {what} must be numbers, got {a!r}") from None
        if A.ndim <= 1:
            A = A.reshape(1, -1)
        if A.ndim != 2 or A.shape[1] != n:
            raise StateError(f"model {self.model.name!r}: {what} needs {n} values ({', '.join(names)}) per state, "
                             f"got shape {np.shape(a)}")
        bad = ~np.isfinite(A)
        if bad.any():
            row, col = map(int, np.argwhere(bad)[0])
            at = f" (state {row})" if A.shape[0] > 1 else ""
            raise StateError(f"model {self.model.name!r}: {what}[{names[col]}] = {A[row, col]} is not finite{at}")
        return np.ascontiguousarray(A)

    def _broadcast(self, A: np.ndarray, N: int, what: str) -> np.ndarray:
        if len(A) == N:
            return A
        if len(A) == 1:
            return np.ascontiguousarray(np.broadcast_to(A, (N, A.shape[1])))
        raise StateError(f"model {self.model.name!r}: {what} has {len(A)} states where {N} are expected")

    def _parameters(self, function: str, p, T: np.ndarray) -> np.ndarray:
        first = self.parameter_vector(p, float(T[0]) if len(T) else 0.0, function)
        if len(T) == 1 or not any(callable(v) for v in p.values()):
            return np.ascontiguousarray(np.broadcast_to(np.asarray(first, dtype=float), (len(T), len(first))))
        return np.array([self.parameter_vector(p, float(tv), function) for tv in T], dtype=float).reshape(len(T), -1)

    # ------------------------------------------------------------------ kernels (per backend)
    def _k_system(self, T, Q, U, P):  # pragma: no cover - abstract
        """(M (N, n, n), forcing (N, n), q̇ (N, n_q))."""
        raise NotImplementedError

    def _k_mass(self, T, Q, P):
        return self._k_system(T, Q, np.zeros((len(T), self._nf)), P)[0]

    def _k_accelerations(self, T, Q, U, P):
        """(u̇ (N, n), first failing row or -1); this default solves in Python."""
        return self._solve_all(*self._k_system(T, Q, U, P)[:2])

    def _k_rhs(self, T, Q, U, P):
        """([q̇, u̇] (N, n_q + n), first failing row or -1)."""
        M, f, qd = self._k_system(T, Q, U, P)
        ud, bad = self._solve_all(M, f)
        return np.concatenate([qd, ud], axis=1), bad

    def _solve_all(self, M, f):
        out = np.zeros_like(f)
        for k in range(len(f)):
            x = self._cholesky_solve(M[k], f[k])
            if x is None:
                return out, k
            out[k] = x
        return out, -1

    def _k_joint(self, T, Q, U, P):  # pragma: no cover - abstract
        """(M*_cf (N, n_c, n_f), M*_cc q̈_c − h_c (N, n_c))."""
        raise NotImplementedError

    def _k_energy(self, T, Q, U, P):  # pragma: no cover - abstract
        """(N, 2): K, U."""
        raise NotImplementedError

    def _k_momenta(self, T, Q, U, P):  # pragma: no cover - abstract
        """(N, 6): linear, angular momentum."""
        raise NotImplementedError

    def _k_prescribed(self, T, P):  # pragma: no cover - abstract
        """(N, n_c, 3)."""
        raise NotImplementedError

    # ------------------------------------------------------------------ solving
    @staticmethod
    def _cholesky_solve(M: np.ndarray, rhs: np.ndarray):
        """Cholesky factorization and solve (LAPACK potrf/potrs); None when M* is not positive definite."""
        if M.shape[0] == 0:
            return np.zeros(0)
        c, info = _potrf(M, lower=True, clean=False)
        if info != 0:
            return None
        x, info = _potrs(c, rhs, lower=True)
        return x

    def _raise_singular(self, T, Q, P, k: int):
        pv = dict(zip(self.parameters, P[k]))
        raise SingularMassMatrixError(self.explain_singular(float(T[k]), Q[k], pv))

    # ------------------------------------------------------------------ the interface
    def mass_matrix(self, t_val, q, p) -> np.ndarray:
        """M* restricted to the free essential velocities (Eq. 61): (n, n), or (N, n, n) for a batch."""
        T, Q, _, P, b = self._batch("mass_matrix", t_val, q, None, p, need_u=False)
        M = self._k_mass(T, Q, P)
        return M if b else M[0]

    def forcing(self, t_val, q, u, p) -> np.ndarray:
        """F* − N* q̇ − M*_fp q̈_p for the free rows, so that mass_matrix · u̇ = forcing."""
        T, Q, U, P, b = self._batch("forcing", t_val, q, u, p)
        f = self._k_system(T, Q, U, P)[1]
        return f if b else f[0]

    def mass_matrix_and_forcing(self, t_val, q, u, p) -> tuple[np.ndarray, np.ndarray]:
        """(mass_matrix, forcing) from one evaluation: M* is computed once, not twice."""
        T, Q, U, P, b = self._batch("mass_matrix_and_forcing", t_val, q, u, p)
        M, f, _ = self._k_system(T, Q, U, P)
        return (M, f) if b else (M[0], f[0])

    def qdot(self, t_val, q, u, p) -> np.ndarray:
        """Rates of the free configuration: joint rates, ẋ, and Ṙ = R ω̃ (Eq. 67) row-major."""
        T, Q, U, P, b = self._batch("qdot", t_val, q, u, p)
        qd = self._k_system(T, Q, U, P)[2]
        return qd if b else qd[0]

    def accelerations(self, t_val, q, u, p) -> np.ndarray:
        """u̇ from M* u̇ = forcing (Cholesky); a singular M* raises a clear error."""
        T, Q, U, P, b = self._batch("accelerations", t_val, q, u, p)
        ud, bad = self._k_accelerations(T, Q, U, P)
        if bad >= 0:
            self._raise_singular(T, Q, P, bad)
        return ud if b else ud[0]

    def rhs(self, t_val, y, p) -> np.ndarray:
        """d/dt [q, u] for ``scipy.integrate.solve_ivp`` (call as ``lambda t, y: rhs(t, y, p)``);
        y of shape (n_q + n_u,) or (N, n_q + n_u)."""
        Y = np.asarray(y, dtype=float)
        if Y.shape[-1:] != (self._nq + self._nf,) or Y.ndim > 2:
            raise StateError(f"model {self.model.name!r}: y = [q, u] needs {self._nq + self._nf} values per state, "
                             f"got shape {Y.shape}")
        q, u = Y[..., : self._nq], Y[..., self._nq:]
        T, Q, U, P, b = self._batch("rhs", t_val, q, u, p)
        out, bad = self._k_rhs(T, Q, U, P)
        if bad >= 0:
            self._raise_singular(T, Q, P, bad)
        return out if b else out[0]

    def inverse_dynamics(self, t_val, q, u, u_dot, p) -> np.ndarray:
        """Inverse dynamics (the recursive Newton–Euler counterpart): the generalized forces
        τ = M* u̇ − forcing that the free essential velocities need, on top of the modelled loads,
        to have the accelerations ``u_dot`` (Eq. 61). Shape (n,) or (N, n)."""
        T, Q, U, P, b = self._batch("inverse_dynamics", t_val, q, u, p)
        A = self._broadcast(self._array(u_dot, self._nf, "u_dot", self.speeds), len(T), "u_dot")
        b = b or _is_batch(u_dot)
        M, f, _ = self._k_system(T, Q, U, P)
        tau = np.einsum("nij,nj->ni", M, A) - f
        return tau if b else tau[0]

    def joint_forces(self, t_val, q, u, p) -> dict[str, float]:
        """Inverse dynamics of the prescribed joints: the generalized force each must receive (a motor
        torque or force) on top of the modelled loads, so that the prescribed motion happens.
        Values are floats, or arrays (N,) for a batch."""
        if not self._pres_q:
            return {}
        T, Q, U, P, b = self._batch("joint_forces", t_val, q, u, p)
        if self._nf:
            acc, bad = self._k_accelerations(T, Q, U, P)
            if bad >= 0:
                self._raise_singular(T, Q, P, bad)
        else:
            acc = np.zeros((len(T), 0))
        M_cf, rest = self._k_joint(T, Q, U, P)
        tau = np.einsum("nij,nj->ni", M_cf, acc) + rest
        if b:
            return {q.name: tau[:, i].copy() for i, q in enumerate(self._pres_q)}
        return {q.name: float(v) for q, v in zip(self._pres_q, tau[0])}

    def energy(self, t_val, q, u, p):
        """Kinetic energy K (Eq. 38) and gravitational potential U (Eq. 41): floats, or arrays (N,)."""
        T, Q, U, P, b = self._batch("energy", t_val, q, u, p)
        E = self._k_energy(T, Q, U, P)
        return (E[:, 0], E[:, 1]) if b else (float(E[0, 0]), float(E[0, 1]))

    def momenta(self, t_val, q, u, p) -> tuple[np.ndarray, np.ndarray]:
        """Total linear momentum and angular momentum about the inertial origin, inertial components."""
        if self.model.dim != 3:
            raise ValueError("momenta are available for 3D models")
        T, Q, U, P, b = self._batch("momenta", t_val, q, u, p)
        out = self._k_momenta(T, Q, U, P)
        return (out[:, :3], out[:, 3:]) if b else (out[0, :3], out[0, 3:])

    def prescribed(self, t_val, p) -> np.ndarray:
        """Rows (q, q̇, q̈) of the prescribed coordinates at time t, in the order of their speeds:
        (n_c, 3), or (N, n_c, 3) for a vector of times."""
        T, _, _, P, b = self._batch("prescribed", t_val, None, None, p, need_q=False, need_u=False)
        if not self._pres_q:
            out = np.zeros((len(T), 0, 3))
        else:
            out = self._k_prescribed(T, P)
        return out if b else out[0]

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
        pv = dict(zip(self._param_syms, self.parameter_vector(p, t_val, "mass_matrix")))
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


class BoundParameters:
    """A backend's numeric functions with the parameter values fixed (:meth:`NumericBackend.bind`)."""

    def __init__(self, backend: NumericBackend, p: Mapping[str, float]):
        if not isinstance(p, Mapping):
            raise ParameterError(f"model {backend.model.name!r}: parameters must be a dict of values by name, "
                                 f"got {type(p).__name__}")
        self.backend = backend
        #: the bound values (a copy of the dict given)
        self.p: dict = dict(p)

    def mass_matrix(self, t_val, q) -> np.ndarray:
        return self.backend.mass_matrix(t_val, q, self.p)

    def forcing(self, t_val, q, u) -> np.ndarray:
        return self.backend.forcing(t_val, q, u, self.p)

    def mass_matrix_and_forcing(self, t_val, q, u) -> tuple[np.ndarray, np.ndarray]:
        return self.backend.mass_matrix_and_forcing(t_val, q, u, self.p)

    def qdot(self, t_val, q, u) -> np.ndarray:
        return self.backend.qdot(t_val, q, u, self.p)

    def accelerations(self, t_val, q, u) -> np.ndarray:
        return self.backend.accelerations(t_val, q, u, self.p)

    def rhs(self, t_val, y) -> np.ndarray:
        return self.backend.rhs(t_val, y, self.p)

    def inverse_dynamics(self, t_val, q, u, u_dot) -> np.ndarray:
        return self.backend.inverse_dynamics(t_val, q, u, u_dot, self.p)

    def energy(self, t_val, q, u):
        return self.backend.energy(t_val, q, u, self.p)

    def momenta(self, t_val, q, u) -> tuple[np.ndarray, np.ndarray]:
        return self.backend.momenta(t_val, q, u, self.p)

    def joint_forces(self, t_val, q, u) -> dict[str, float]:
        return self.backend.joint_forces(t_val, q, u, self.p)


def _is_batch(a) -> bool:
    return a is not None and np.ndim(a) == 2
