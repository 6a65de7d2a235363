"""The recursive C (:mod:`mfm_sym.codegen.recursive_c`) built into a shared library and called by ctypes.

``compile_recursive(model)`` folds the parameter values (the model's defaults, or ``p``) into the
code; the actuators' values ``tau`` (in ``model.actuators`` order) stay inputs, as in
``pin.aba(q, v, tau)``. ``q`` and ``u`` as the other backends take them (model order). One state:
arrays of shape (n_q,), (n_u,); a batch: (N, n_q), (N, n_u).
"""

from __future__ import annotations

import ctypes
import time
from typing import Mapping

import numpy as np

from ..model import Model
from ..progress import stage
from .build import build_library
from .interface import SingularMassMatrixError, StateError

__all__ = ["RecursiveCompiled", "compile_recursive"]

_P = ctypes.c_void_p
_ND = np.ndarray
_F64 = np.dtype(np.float64)


class RecursiveCompiled:
    """M*, h = F* − N* q̇, u̇ and inverse dynamics of ``model`` by the compiled tree passes."""

    backend = "recursive-c"

    def __init__(self, model: Model, p: Mapping[str, float] | None = None, *, cache_dir=None, opt: str = "-O2"):
        from ..codegen.recursive_c import _c_name, recursive_c_source

        self.model = model
        self.coordinates = [s.name for s in model.coordinates]
        self.speeds = [s.name for s in model.speeds]
        self.actuators = [a.symbol.name for a in model.actuators]
        self.nq, self.nu, self.na = len(self.coordinates), len(self.speeds), len(self.actuators)
        t0 = time.perf_counter()
        with stage(f"model {model.name!r}: recursive C"):
            self.source = recursive_c_source(model, p)
        self.generate_seconds = time.perf_counter() - t0
        name = _c_name(model)
        t0 = time.perf_counter()
        with stage(f"model {model.name!r}: gcc {opt} of the recursive C ({len(self.source) // 1000} kB)"):
            self.path, self.built = build_library(self.source, f"{name}_recursive", cache_dir=cache_dir, opt=opt,
                                                  native=True)
        self.build_seconds = time.perf_counter() - t0
        lib = ctypes.CDLL(str(self.path))
        self._lib = lib
        self._mass = lib[f"{name}_mass_matrix"]
        self._forcing = lib[f"{name}_forcing"]
        self._acc = lib[f"{name}_accelerations"]
        self._inv = lib[f"{name}_inverse_dynamics"]
        self._batch = lib[f"{name}_accelerations_batch"]
        for f, n in ((self._mass, 2), (self._forcing, 4), (self._acc, 4), (self._inv, 5)):
            f.argtypes = [_P] * n
        self._acc.restype = ctypes.c_int
        self._batch.argtypes = [ctypes.c_int, _P, _P, _P, _P]
        self._batch.restype = ctypes.c_int
        self._each = lib[f"{name}_accelerations_each"]  # one state at a time (for the benchmarks)
        self._each.argtypes, self._each.restype = self._batch.argtypes, ctypes.c_int
        # the fast single-state path: a call this short is cheaper holding the GIL
        self._acc_packed = ctypes.PyDLL(str(self.path))[f"{name}_accelerations_packed"]
        self._acc_packed.restype = ctypes.c_int
        self._acc_packed.argtypes = [_P]
        self._qs, self._us = (self.nq,), (self.nu,)
        self._zero_tau = np.zeros(max(1, self.na))
        self._nqu = self.nq + self.nu
        self._out = self._nqu + self.na
        self._work = np.zeros(self._out + self.nu)  # [q, u, tau = 0, udot]
        self._work_ptr = self._work.ctypes.data
        w = self._work
        self._wq, self._wu, self._wout = w[:self.nq], w[self.nq:self._nqu], w[self._out:]

    # ------------------------------------------------------------------ checks
    def _vec(self, a, n: int, what: str) -> np.ndarray:
        a = np.ascontiguousarray(a, dtype=float)
        if a.shape[-1:] != (n,) or a.ndim not in (1, 2):
            raise StateError(f"model {self.model.name!r}: {what} must have {n} entries "
                             f"(or shape (N, {n})), got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise StateError(f"model {self.model.name!r}: {what} holds values that are not finite")
        return a

    def _tau(self, tau, N: int | None = None) -> np.ndarray:
        if tau is None:
            return self._zero_tau if N is None else np.zeros((N, max(1, self.na)))
        if isinstance(tau, Mapping):
            missing = [n for n in self.actuators if n not in tau]
            if missing:
                raise StateError(f"model {self.model.name!r}: no values for the actuators {missing}")
            tau = [tau[n] for n in self.actuators]
        tau = self._vec(tau, self.na, "tau") if self.na else (self._zero_tau if N is None else np.zeros((N, 1)))
        return tau if N is None or tau.ndim == 2 else np.ascontiguousarray(np.broadcast_to(tau, (N, len(tau))))

    # ------------------------------------------------------------------ functions
    def mass_matrix(self, q) -> np.ndarray:
        """M* (Eq. 61) at one configuration."""
        q = self._vec(q, self.nq, "q")
        M = np.empty((self.nu, self.nu))
        self._mass(q.ctypes.data, M.ctypes.data)
        return M

    def forcing(self, q, u, tau=None) -> np.ndarray:
        """h = F* − N* q̇ with the actuators' values ``tau`` (zero by default)."""
        q, u = self._vec(q, self.nq, "q"), self._vec(u, self.nu, "u")
        h = np.empty(self.nu)
        self._forcing(q.ctypes.data, u.ctypes.data, self._tau(tau).ctypes.data, h.ctypes.data)
        return h

    def accelerations(self, q, u, tau=None) -> np.ndarray:
        """u̇ from M* u̇ = h, one state or a batch (the tree-sparse LTL solve in C)."""
        if type(q) is _ND and type(u) is _ND and tau is None and q.shape == self._qs and u.shape == self._us \
                and q.dtype is _F64 and u.dtype is _F64:
            # through a work buffer whose addresses are known (an array's .ctypes costs more than the
            # dynamics of a small robot); the C checks that the inputs are finite and M* positive definite
            self._wq[...] = q
            self._wu[...] = u
            if self._acc_packed(self._work_ptr) == 0:
                return self._wout.copy()
        q, u = self._vec(q, self.nq, "q"), self._vec(u, self.nu, "u")
        if q.ndim == 1 and u.ndim == 1:
            out = np.empty(self.nu)
            bad = self._acc(q.ctypes.data, u.ctypes.data, self._tau(tau).ctypes.data, out.ctypes.data)
        else:
            N = max(len(q) if q.ndim == 2 else 1, len(u) if u.ndim == 2 else 1)
            q = np.ascontiguousarray(np.broadcast_to(q, (N, self.nq)))
            u = np.ascontiguousarray(np.broadcast_to(u, (N, self.nu)))
            out = np.empty((N, self.nu))
            bad = self._batch(N, q.ctypes.data, u.ctypes.data, self._tau(tau, N).ctypes.data, out.ctypes.data)
        if bad or not np.isfinite(out).all():
            raise SingularMassMatrixError(f"model {self.model.name!r}: M* is not positive definite at the given "
                                          "configuration (a body without mass or inertia on a joint's motion?)")
        return out

    def inverse_dynamics(self, q, u, u_dot, tau=None) -> np.ndarray:
        """τ = M* u̇ − h: the generalized forces on top of the modelled loads and actuators."""
        q, u, ud = self._vec(q, self.nq, "q"), self._vec(u, self.nu, "u"), self._vec(u_dot, self.nu, "u_dot")
        out = np.empty(self.nu)
        self._inv(q.ctypes.data, u.ctypes.data, ud.ctypes.data, self._tau(tau).ctypes.data, out.ctypes.data)
        return out


def compile_recursive(model: Model, p: Mapping[str, float] | None = None, *, cache_dir=None,
                      opt: str = "-O2") -> RecursiveCompiled:
    """Generate, build (cached on disk) and load the recursive C of ``model`` (see :class:`RecursiveCompiled`)."""
    return RecursiveCompiled(model, p, cache_dir=cache_dir, opt=opt)
