"""Chaos and convergence in the thesis's simplified model (section 4): which curves can be trusted.

With the inertias as printed the motion of section 4's model is chaotic: nearby starts separate
exponentially, and a fixed-step run (classical RK4, Δt = 0.05 s, as :func:`mfm_sym.thesis.reproduction.simplified_run`)
follows the true solution only up to a *departure time*. This module computes, with the engine
(:func:`mfm_sym.derive`, :func:`mfm_sym.simulation.simulate`):

* :func:`converged_run`: the adaptive solution (DOP853 of :func:`scipy.integrate.solve_ivp` at a
  tight tolerance) on the thesis's grid, as a :class:`~mfm_sym.thesis.reproduction.Run`;
* :func:`departure_time`: when two runs first differ by more than a threshold in any component
  of ω^(1) (0.01 rad/s by default);
* :func:`convergence_report`: for one case, the fixed-step departures for several Δt, the
  horizon up to which the adaptive solution agrees with one at a ten times tighter tolerance,
  the separation of two starts 1e-9 rad/s apart and a finite-time Lyapunov exponent;
* :func:`zero_momentum_start`: the ω^(1)(0) for which the total angular momentum is zero, so
  that a prescribed boom that starts moving at t = 0 does not set the whole system turning;
* :func:`boom_passes`: when the prescribed boom angle first reaches a given angle.

Runs are cached per process; their arrays are read-only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Sequence

import numpy as np

from ..lie import numeric as lie
from .reproduction import Case, ReproductionError, Run, compiled, simplified_model, simplified_run

__all__ = [
    "DEPARTURE_THRESHOLD",
    "derived",
    "converged_run",
    "departure_time",
    "ConvergenceReport",
    "convergence_report",
    "finite_time_lyapunov",
    "zero_momentum_start",
    "boom_passes",
]

#: |Δω| (rad/s) beyond which two runs are said to have departed from each other.
DEPARTURE_THRESHOLD = 0.01


@lru_cache(maxsize=None)
def derived(boom_motion: str = "rate"):
    """``derive(simplified_model(boom_motion))``, once per process (that of :func:`compiled`)."""
    return compiled(boom_motion).derived


def converged_run(case: Case, rtol: float = 1e-12, atol: float | None = None) -> Run:
    """``case`` integrated by DOP853 (``solve_ivp``) at ``rtol`` (``atol`` defaults to ``rtol``),
    sampled on the case's grid t_start + k Δt, as a :class:`Run` (no motor torques)."""
    if not isinstance(case, Case):
        raise ReproductionError(f"converged_run needs a Case, got {type(case).__name__}")
    for name, v in (("rtol", rtol), ("atol", rtol if atol is None else atol)):
        if not (isinstance(v, float) and 1e-15 <= v < 1e-3):
            raise ReproductionError(f"converged_run: {name} must be a float in [1e-15, 1e-3), got {v!r}")
    return _converged_run(case, float(rtol), float(rtol if atol is None else atol))


@lru_cache(maxsize=32)
def _converged_run(case: Case, rtol: float, atol: float) -> Run:
    from ..simulation import simulate

    w = case.omega0
    res = simulate(derived(case.boom_motion), t_end=case.t_end, t_start=case.t_start, dt=case.dt, method="solve_ivp",
                   parameters=case.parameters(), rtol=rtol, atol=atol, energy=False, backend="auto",
                   initial={"omega1_1": w[0], "omega1_2": w[1], "omega1_3": w[2]})
    names = res.prescribed_names
    phi, xi = res.prescribed[:, names.index("phi")], res.prescribed[:, names.index("xi")]
    speeds = [res.speeds.index(f"omega1_{k}") for k in (1, 2, 3)]
    run = Run(label=f"DOP853, rtol {rtol:.0e}", t=res.t, omega=res.u[:, speeds].copy(), R=res.R("ship").copy(),
              crane_angle=phi[:, 0].copy(), crane_rate=phi[:, 1].copy(), boom_angle=xi[:, 0].copy(),
              boom_rate=xi[:, 1].copy(), source=f"mfm_sym.simulation.simulate, solve_ivp DOP853 rtol {rtol:g} atol {atol:g}",
              parameters=dict(res.parameters), wall_time_s=float(res.stats["wall_time_s"]))
    for a in (run.t, run.omega, run.R, run.crane_angle, run.crane_rate, run.boom_angle, run.boom_rate):
        a.setflags(write=False)
    return run


def _on_grid(reference: Run, other: Run) -> np.ndarray:
    """other.omega at the reference's times (other may be sampled more finely, e.g. a smaller Δt)."""
    idx = np.searchsorted(other.t, reference.t - 1e-9)
    if idx.max() >= other.t.size or np.abs(other.t[idx] - reference.t).max() > 1e-9:
        raise ReproductionError("departure_time: the second run is not sampled at the first one's times")
    return other.omega[idx]


def departure_time(reference: Run, other: Run, threshold: float = DEPARTURE_THRESHOLD) -> float:
    """The first sample time at which any component of ω^(1) differs by more than ``threshold``
    (rad/s) between the runs (``other`` is read at the reference's times); ``inf`` if never."""
    d = np.abs(_on_grid(reference, other) - reference.omega).max(axis=1)
    over = np.flatnonzero(d > threshold)
    return float(reference.t[over[0]]) if over.size else math.inf


def max_difference(reference: Run, other: Run, until: float = math.inf) -> float:
    """max over t ≤ ``until`` and over components of |ω_other − ω_reference| (rad/s)."""
    sel = reference.t <= until + 1e-9
    return float(np.abs(_on_grid(reference, other)[sel] - reference.omega[sel]).max())


def finite_time_lyapunov(reference: Run, perturbed: Run, window: tuple[float, float]) -> float:
    """Slope (1/s) of a least-squares line through log ‖ω_perturbed − ω_reference‖ over ``window``:
    the rate at which nearby solutions separate (a finite-time Lyapunov exponent)."""
    t0, t1 = window
    sel = (reference.t >= t0) & (reference.t <= t1)
    if sel.sum() < 10:
        raise ReproductionError(f"finite_time_lyapunov: the window {window} holds fewer than 10 samples")
    d = np.linalg.norm(_on_grid(reference, perturbed)[sel] - reference.omega[sel], axis=1)
    return float(np.polyfit(reference.t[sel], np.log(np.maximum(d, 1e-300)), 1)[0])


@dataclass(frozen=True)
class ConvergenceReport:
    """How far the runs of one case can be trusted (times in s, differences in rad/s)."""

    case: Case
    converged: Run  #: DOP853 at ``rtol``
    tighter: Run  #: DOP853 at rtol/10
    rtol: float
    tolerance_horizon: float  #: first t where ``converged`` and ``tighter`` depart (inf: never)
    tolerance_max_difference: float  #: their largest difference over the whole run
    fixed_step: dict[float, Run]  #: Δt → RK4 + Eq. 68 run
    departures: dict[float, float]  #: Δt → departure time from ``tighter``
    nearby: Run  #: the tight run started with ω1(0) larger by ``delta``
    delta: float
    nearby_departure: float
    lyapunov: float  #: finite-time exponent of the nearby start, 1/s (fitted until it departs)
    lyapunov_window: tuple[float, float]

    @property
    def trusted_until(self) -> float:
        """The end of the run, or the tolerance horizon if the adaptive solution itself departs earlier."""
        return min(self.tolerance_horizon, float(self.case.t_end))


def convergence_report(case: Case, steps: Sequence[float] = (0.05, 0.025), rtol: float = 1e-12,
                       delta: float = 1e-9, lyapunov_window: tuple[float, float] = (10.0, 100.0)) -> ConvergenceReport:
    """:class:`ConvergenceReport` of ``case``: adaptive runs at ``rtol`` and rtol/10, fixed-step runs
    for each Δt of ``steps`` (RK4 + Eq. 68, :func:`simplified_run`), and a start ``delta`` away."""
    conv = converged_run(case, rtol)
    tight = converged_run(case, rtol / 10, rtol / 100)
    fixed = {float(dt): simplified_run(replace(case, dt=float(dt)), torques=False) for dt in steps}
    w0 = case.omega0
    near = converged_run(replace(case, omega0=(w0[0] + delta, w0[1], w0[2])), rtol / 10, rtol / 100)
    # the exponent is the slope while the separation is still small: the window ends where the nearby start departs
    nearby_departure = departure_time(tight, near)
    window = (max(lyapunov_window[0], case.t_start), min(lyapunov_window[1], case.t_end, nearby_departure))
    return ConvergenceReport(
        case=case, converged=conv, tighter=tight, rtol=rtol,
        tolerance_horizon=departure_time(tight, conv), tolerance_max_difference=max_difference(tight, conv),
        fixed_step=fixed, departures={dt: departure_time(tight, r) for dt, r in fixed.items()},
        nearby=near, delta=delta, nearby_departure=nearby_departure,
        lyapunov=finite_time_lyapunov(tight, near, window), lyapunov_window=window,
    )


def zero_momentum_start(case: Case) -> tuple[float, float, float]:
    """ω^(1)(t_start) for which the total angular momentum about the common CM is zero.

    h = (J^(1) + R^(3/1) J^(3) R^(3/1)ᵀ) ω + R^(3/1) J^(3) v, v = (R^(3/2))ᵀ e3 φ̇ + e2 ξ̇ (Eq. 28, the
    crane massless), with φ, φ̇, ξ, ξ̇ of the case's prescription at t_start; h = 0 gives ω.
    """
    eqs = compiled(case.boom_motion)
    p = case.parameters()
    (phi, dphi, _), (xi, dxi, _) = eqs.prescribed_values(case.t_start, eqs.parameter_vector(p))[
        [eqs.prescribed.index("phi"), eqs.prescribed.index("xi")]]
    J1 = np.diag([p["J11"], p["J12"], p["J13"]])
    J3 = np.diag([p["J31"], p["J32"], p["J33"]])
    R32 = lie.rot2(xi)
    R31 = lie.rot3(phi) @ R32
    v = R32.T @ np.array([0.0, 0.0, dphi]) + np.array([0.0, dxi, 0.0])
    w = -np.linalg.solve(J1 + R31 @ J3 @ R31.T, R31 @ J3 @ v)
    return float(w[0]), float(w[1]), float(w[2])


def boom_passes(case: Case, angle: float = math.pi) -> float:
    """The first time after t_start at which the prescribed boom angle ξ(t) reaches ``angle`` (rad),
    found on the case's grid and refined by bisection; ``inf`` if it never does before t_end."""
    from scipy.optimize import brentq

    eqs = compiled(case.boom_motion)
    pv = eqs.parameter_vector(case.parameters())
    k = eqs.prescribed.index("xi")
    xi = lambda tv: float(eqs.prescribed_values(tv, pv)[k, 0]) - angle  # noqa: E731
    grid = np.arange(case.t_start, case.t_end + 1e-12, case.dt)
    values = np.array([xi(tv) for tv in grid])
    crossing = np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))
    if not crossing.size:
        return math.inf
    i = int(crossing[0])
    return float(brentq(xi, grid[i], grid[i + 1], xtol=1e-12))


def truncated(run: Run, until: float) -> Run:
    """The samples of ``run`` with t ≤ ``until`` (torques included), for comparisons restricted to
    where a run is converged."""
    sel = run.t <= until + 1e-9
    if not sel.any():
        raise ReproductionError(f"truncated: the run starts at {run.t[0]:g} s, after {until:g} s")
    return replace(run, t=run.t[sel], omega=run.omega[sel], R=run.R[sel], crane_angle=run.crane_angle[sel],
                   crane_rate=run.crane_rate[sel], boom_angle=run.boom_angle[sel], boom_rate=run.boom_rate[sel],
                   torques={k: v[sel] for k, v in run.torques.items()})


__all__ += ["max_difference", "truncated"]
