"""Simulation of derived models: fixed-step schemes on SO(3), adaptive ``solve_ivp``, tidy results.

>>> from mfm_sym import derive, models
>>> from mfm_sym.simulation import simulate
>>> dm = derive(models.heavy_top())
>>> res = simulate(dm, t_end=0.5, dt=0.005, method="lie-rk4",
...                parameters={"m": 1.0, "A": 0.02, "C": 0.04, "l": 0.1, "g": 9.81},
...                initial={"pitch1": 0.3, "omega1_3": 30.0})
>>> bool(res.orthogonality_error().max() < 1e-13)
True
>>> bool(abs(res.E[-1] - res.E[0]) < 1e-8)
True

Methods (see :mod:`mfm_sym.simulation.integrators`): ``"rk4"`` (naive, R as 9 numbers),
``"midpoint"`` (the thesis's reconstruction, Eq. 68–69), ``"lie-rk4"`` (Runge–Kutta–Munthe-Kaas,
4th order on SO(3)) and ``"solve_ivp"`` (adaptive, :func:`scipy.integrate.solve_ivp` on [q, u]).
"""

from __future__ import annotations

import math
import time
from typing import Callable, Mapping, Sequence

import numpy as np

from ..model import Model
from ..numeric import NumericBackend, ParameterError
from .angles import roll_pitch_yaw, rotation_from_roll_pitch_yaw
from .integrators import (
    FIXED_STEP_METHODS,
    ModelSystem,
    SimulationError,
    System,
    integrate_fixed,
    lie_rk4_step,
    midpoint_step,
    rk4_step,
)
from .layout import InitialStateError, StateLayout, initial_state
from .results import SimulationResult, load_csv

__all__ = [
    "simulate",
    "METHODS",
    "SimulationResult",
    "SimulationError",
    "InitialStateError",
    "load_csv",
    "initial_state",
    "numeric_of",
    "check_parameters",
    "integrate_adaptive",
    "integrate_fixed",
    "System",
    "ModelSystem",
    "StateLayout",
    "rk4_step",
    "midpoint_step",
    "lie_rk4_step",
    "roll_pitch_yaw",
    "rotation_from_roll_pitch_yaw",
]

#: Every method :func:`simulate` accepts.
METHODS = (*FIXED_STEP_METHODS, "solve_ivp")


#: the numeric backends :func:`simulate` runs on
BACKENDS = ("python", "c", "auto")


def numeric_of(model, backend: str | None = "python") -> NumericBackend:
    """The numeric functions of a Model, DerivedModel or numeric backend object: lambdified
    (``backend="python"``) or compiled (``"c"``, :meth:`mfm_sym.DerivedModel.compile`); ``"auto"``:
    compiled when a C compiler is found, else lambdified; ``None``: the object's own backend,
    lambdified for a model."""
    if backend is None:
        backend = "c" if getattr(model, "backend", None) == "c" else "python"
    if backend not in BACKENDS:
        raise SimulationError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if isinstance(model, NumericBackend):
        if backend == "auto":
            return model
        if backend == "c" and model.backend != "c":
            raise SimulationError("backend='c' needs a Model or DerivedModel (or a compiled model), "
                                  f"got the {model.backend} functions")
        return model
    if isinstance(model, Model):
        from ..derivation import derive

        model = derive(model)
    if not hasattr(model, "numeric") or not hasattr(model, "compile"):
        raise TypeError(f"simulate needs a Model, DerivedModel or numeric model, got {type(model).__name__}")
    if backend == "auto":
        from ..numeric.build import compiler_found

        backend = "c" if compiler_found() else "python"
    return model.compile() if backend == "c" else model.numeric


def check_parameters(numeric: NumericBackend, parameters: Mapping[str, object] | None) -> dict:
    """The parameter dict, checked: every parameter given, no unknown names (numbers or callables of t)."""
    p = dict(parameters or {})
    unknown = sorted(set(p) - set(numeric.parameters))
    if unknown:
        raise ParameterError(f"model {numeric.model.name!r}: unknown parameter(s) {', '.join(unknown)} "
                             f"(parameters: {', '.join(numeric.parameters) or 'none'})")
    numeric.parameter_vector(p, 0.0)  # missing or non-numeric values raise ParameterError
    return p


def integrate_adaptive(
    system: System,
    t0: float,
    t_end: float,
    z0: np.ndarray,
    t_eval: np.ndarray | None = None,
    *,
    method: str = "DOP853",
    rtol: float = 1e-9,
    atol: float = 1e-12,
) -> tuple[np.ndarray, np.ndarray, int]:
    """:func:`scipy.integrate.solve_ivp` on z = [q, u] (R as 9 numbers); returns (t, z, n_steps).

    n_steps is the number of accepted steps when ``t_eval`` is None, else None (not reported by scipy).
    """
    from scipy.integrate import solve_ivp

    if not (t_end > t0):
        raise SimulationError(f"t_end ({t_end}) must be later than t_start ({t0})")
    sol = solve_ivp(system.flat_rate, (t0, t_end), np.asarray(z0, dtype=float), method=method, t_eval=t_eval,
                    rtol=rtol, atol=atol)
    if not sol.success:
        raise SimulationError(f"model {system.name!r}: solve_ivp ({method}) failed at t = {sol.t[-1]:.6g}: "
                              f"{sol.message}")
    return sol.t, sol.y.T, (len(sol.t) - 1 if t_eval is None else None)


def simulate(
    model,
    t_end: float,
    dt: float | None = 0.01,
    method: str = "lie-rk4",
    parameters: Mapping[str, object] | None = None,
    initial: Mapping[str, object] | tuple[Sequence[float], Sequence[float]] | None = None,
    *,
    t_start: float = 0.0,
    record_every: int = 1,
    energy: bool = True,
    progress: Callable[[float], None] | None = None,
    rtol: float = 1e-9,
    atol: float = 1e-12,
    ivp_method: str = "DOP853",
    backend: str | None = None,
) -> SimulationResult:
    """Integrate a derived model from ``t_start`` to ``t_end`` and return a :class:`SimulationResult`.

    ``initial`` is a dict by name (see :func:`initial_state`: coordinates, speeds, ``roll<α>``,
    ``pitch<α>``, ``yaw<α>``, ``R<α>``) or a pair (q0, u0); unspecified values are R = I, zero
    coordinates and speeds. ``dt`` is the fixed step, or for ``solve_ivp`` the output spacing
    (``None``: the solver's own steps). ``record_every`` keeps every k-th step.

    ``backend="c"`` (the default for a compiled model) compiles the model
    (:meth:`mfm_sym.DerivedModel.compile`) and runs the whole fixed-step loop (``rk4``,
    ``midpoint``, ``lie-rk4``) in C in one call, with the same arithmetic and the same result;
    prescribed motions are compiled in, parameters must be numbers (a Python callable of t is
    refused). ``solve_ivp`` with ``backend="c"`` calls the compiled right-hand side from scipy.
    ``backend="auto"``: ``"c"`` when a C compiler is found and every parameter is a number, else
    ``"python"``.
    """
    if method not in METHODS:
        raise SimulationError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    if backend is None:
        backend = "c" if getattr(model, "backend", None) == "c" else "python"
    if backend == "auto" and any(callable(v) for v in (parameters or {}).values()):
        backend = "python"
    numeric = numeric_of(model, backend)
    if backend == "auto":
        backend = "c" if numeric.backend == "c" else "python"
    p = check_parameters(numeric, parameters)
    if isinstance(initial, tuple):
        q0, u0 = (np.asarray(v, dtype=float).reshape(-1) for v in initial)
        if q0.size != len(numeric.coordinates) or u0.size != len(numeric.speeds):
            raise InitialStateError(f"model {numeric.model.name!r}: initial (q0, u0) needs "
                                    f"{len(numeric.coordinates)} and {len(numeric.speeds)} values, "
                                    f"got {q0.size} and {u0.size}")
    else:
        q0, u0 = initial_state(numeric, initial)
    system = ModelSystem(numeric, p)
    z0 = np.concatenate([q0, u0])
    numeric.check_singular(t_start, q0, p)
    start = time.perf_counter()
    if method == "solve_ivp":
        t_eval = None
        if dt is not None:
            from .integrators import _grid

            n = _grid(t_start, t_end, dt)
            k = np.arange(0, n + 1, record_every)
            t_eval = np.minimum(t_start + k * dt, t_end)
            if t_eval[-1] < t_end:
                t_eval = np.append(t_eval, t_end)
        ts, zs, steps = integrate_adaptive(system, t_start, t_end, z0, t_eval, method=ivp_method, rtol=rtol,
                                           atol=atol)
        if progress is not None:
            progress(1.0)
    else:
        if dt is None:
            raise SimulationError(f"method {method!r} needs a step dt")
        if backend == "c":
            ts, zs, steps = numeric.simulate_fixed(method, t_start, t_end, dt, z0, p, record_every)
            system.evaluations = 4 * steps
            if progress is not None:
                progress(1.0)
        else:
            ts, zs, steps = integrate_fixed(system, method, t_start, t_end, dt, z0, record_every, progress)
    wall = time.perf_counter() - start
    return _result(numeric, system, method, ts, zs, p, dt, energy, {
        "steps": steps, "evaluations": system.evaluations, "wall_time_s": wall,
        "rtol": rtol if method == "solve_ivp" else None, "atol": atol if method == "solve_ivp" else None,
        "ivp_method": ivp_method if method == "solve_ivp" else None, "backend": numeric.backend,
        "loop": "c" if backend == "c" and method != "solve_ivp" else "python",
    })


def _result(numeric, system, method, ts, zs, p, dt, energy, stats) -> SimulationResult:
    model = numeric.model
    nq = len(numeric.coordinates)
    q, u = zs[:, :nq], zs[:, nq:]
    K = np.full(len(ts), np.nan)
    U = np.full(len(ts), np.nan)
    if energy:
        K, U = numeric.energy(np.asarray(ts, dtype=float), q, u, p)  # one batched call
    pres_names = [s.name for s in model.coordinates if s in model.prescriptions]
    pres = numeric.prescribed(np.asarray(ts, dtype=float), p).reshape(len(ts), len(pres_names), 3)
    blocks = system.layout.blocks
    out = SimulationResult(
        model_name=model.name, method=method, t=np.asarray(ts, dtype=float), q=q, u=u,
        coordinates=list(numeric.coordinates), speeds=list(numeric.speeds),
        rotation_bodies=[b.body for b in blocks], rotation_indices=[b.index for b in blocks],
        rotation_q_index=[b.q_index.tolist() for b in blocks], K=K, U=U,
        prescribed_names=pres_names, prescribed=pres, dt=dt, parameters=dict(p), stats=stats,
    )
    if blocks:
        stats["max_orthogonality_error"] = float(max(out.orthogonality_error(b.index).max() for b in blocks))
    if energy and np.all(np.isfinite(out.E)):
        stats["energy_change"] = float(out.E[-1] - out.E[0])
    for k, v in list(stats.items()):
        if isinstance(v, float) and not math.isfinite(v):
            stats[k] = None
    return out
