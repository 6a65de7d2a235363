"""The lambdified backend: ``sympy.lambdify`` with cse to scalar ``math`` code, the path that works everywhere.

One function, built on first use, returns M*_ff, the forcing and q̇ together (one cse for all
three, so M* is lambdified once: ``mass_matrix`` evaluates it too and drops the rest); the
prescribed-joint rows, energy, momenta and prescribed motions are separate functions, also
built on first use. Batches loop in Python over the states (see :mod:`mfm_sym.numeric.interface`).
"""

from __future__ import annotations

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
