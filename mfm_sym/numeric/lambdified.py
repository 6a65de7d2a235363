"""The lambdified backend: ``sympy.lambdify`` with cse to scalar ``math`` code, the path that works everywhere.

One function, built on first use, returns M*_ff, the forcing and q̇ together (one cse for all
three, so M* is lambdified once: ``mass_matrix`` evaluates it too and drops the rest); the
prescribed-joint rows, energy, momenta and prescribed motions are separate functions, also
built on first use. Batches loop in Python over the states (see :mod:`mfm_sym.numeric.interface`).
"""

from __future__ import annotations

import math
from typing import Callable

import numpy as np
import sympy as sp

from ..model import Model, t
from ..progress import stage
from .equations import Equations
from .interface import NumericBackend, ParameterError, SingularMassMatrixError

__all__ = ["NumericModel", "LambdifiedModel", "SingularMassMatrixError", "ParameterError"]


def _lambdify_flat(args: list, entries: list) -> Callable:
    """A cse'd function returning a flat list of floats (scalar ``math`` code: faster than numpy
    for the few hundred scalar operations of one evaluation)."""
    return sp.lambdify(args, entries, modules="math", cse=True)


class LambdifiedModel(NumericBackend):
    """Lambdified M*, N* q̇, F*, kinematic rates, energy and momenta of a derived model."""

    backend = "lambdify"

    def __init__(self, model: Model, kin, kinetics, equations: Equations | None = None):
        super().__init__(equations or Equations(model, kin, kinetics))
        self._fns: dict[str, Callable] = {}

    def _fn(self, name: str) -> Callable:
        f = self._fns.get(name)
        if f is None:
            eq = self.equations
            groups = ("mass", "forcing", "qdot") if name == "system" else (name,)
            args = [t, *eq.param_symbols] if name == "prescribed" else eq.args
            with stage(f"model {self.model.name!r}: lambdify {' + '.join(groups)}"):
                eq.check_closed(*groups)
                f = _lambdify_flat(args, [e for g in groups for e in eq.group(g)])
            self._fns[name] = f
        return f

    def _rows(self, name: str, T, Q, U, P) -> np.ndarray:
        f = self._fn(name)
        if not len(T):
            groups = ("mass", "forcing", "qdot") if name == "system" else (name,)
            return np.zeros((0, sum(len(self.equations.group(g)) for g in groups)))
        if U is None:
            return np.array([f(tv, *q, *pv) for tv, q, pv in zip(T.tolist(), Q.tolist(), P.tolist())], dtype=float)
        return np.array([f(tv, *q, *u, *pv) for tv, q, u, pv in zip(T.tolist(), Q.tolist(), U.tolist(), P.tolist())],
                        dtype=float)

    # ------------------------------------------------------------------ one state (see NumericBackend._fast)
    def _one_flat(self, name: str, t_val, q, u, p):
        """The system function's values [M row-major, forcing, q̇] at one state by the direct path as
        one array, or None (then the general path runs)."""
        pv = self._fast(name, t_val, q, u, p)
        if pv is None:
            return None
        ql = q.tolist()
        ul = u.tolist() if u is not None else [0.0] * self._nf
        if not math.isfinite(math.fsum(ql) + math.fsum(ul) + t_val):
            return None
        f = self._fns.get("system") or self._fn("system")
        return np.array(f(t_val, *ql, *ul, *pv), dtype=float)

    def _one_system(self, name: str, t_val, q, u, p):
        """(M, forcing, q̇) at one state by the direct path, or None (then the general path runs)."""
        flat = self._one_flat(name, t_val, q, u, p)
        if flat is None:
            return None
        n, nn = self._nf, self._nf * self._nf
        return flat[:nn].reshape(n, n), flat[nn:nn + n], flat[nn + n:]

    def accelerations(self, t_val, q, u, p):
        out = self._one_system("accelerations", t_val, q, u, p)
        if out is not None:
            x = self._cholesky_solve(out[0], out[1])
            if x is not None:
                return x
        return super().accelerations(t_val, q, u, p)

    def mass_matrix(self, t_val, q, p):
        out = self._one_system("mass_matrix", t_val, q, None, p)
        return out[0] if out is not None else super().mass_matrix(t_val, q, p)

    def forcing(self, t_val, q, u, p):
        out = self._one_system("forcing", t_val, q, u, p)
        return out[1] if out is not None else super().forcing(t_val, q, u, p)

    def mass_matrix_and_forcing(self, t_val, q, u, p):
        out = self._one_system("mass_matrix_and_forcing", t_val, q, u, p)
        return out[:2] if out is not None else super().mass_matrix_and_forcing(t_val, q, u, p)

    def qdot(self, t_val, q, u, p):
        out = self._one_system("qdot", t_val, q, u, p)
        return out[2] if out is not None else super().qdot(t_val, q, u, p)

    def rhs(self, t_val, y, p):
        if type(y) is np.ndarray and y.shape == self._yshape:
            nq, n = self._nq, self._nf
            flat = self._one_flat("rhs", t_val, y[:nq], y[nq:], p)
            if flat is not None:
                nn = n * n
                x = self._cholesky_solve(flat[:nn].reshape(n, n), flat[nn:nn + n])
                if x is not None:
                    out = np.empty(nq + n)
                    out[:nq] = flat[nn + n:]
                    out[nq:] = x
                    return out
        return super().rhs(t_val, y, p)

    # ------------------------------------------------------------------ kernels
    def _k_system(self, T, Q, U, P):
        n, N = self._nf, len(T)
        flat = self._rows("system", T, Q, U, P)
        return flat[:, : n * n].reshape(N, n, n), flat[:, n * n: n * n + n], flat[:, n * n + n:]

    def _k_joint(self, T, Q, U, P):
        nc, nf, N = self._nc, self._nf, len(T)
        flat = self._rows("joint", T, Q, U, P)
        return flat[:, : nc * nf].reshape(N, nc, nf), flat[:, nc * nf:]

    def _k_energy(self, T, Q, U, P):
        return self._rows("energy", T, Q, U, P).reshape(len(T), 2)

    def _k_momenta(self, T, Q, U, P):
        return self._rows("momenta", T, Q, U, P).reshape(len(T), 6)

    def _k_prescribed(self, T, P):
        f = self._fn("prescribed")
        return np.array([f(tv, *pv) for tv, pv in zip(T.tolist(), P.tolist())], dtype=float).reshape(len(T), -1, 3)


#: the name the engine has always used for its numeric functions
NumericModel = LambdifiedModel
