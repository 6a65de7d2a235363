"""Time integrators for any derived model: naive RK4, the thesis's midpoint reconstruction, RKMK4.

All three take fixed steps h. The state is z = [q, u] (engine order, see
:mod:`mfm_sym.simulation.layout`), or its split into rotations R^(α) ∈ SO(3) and the vector
part y (positions, joint angles, all essential velocities).

``rk4``
    Classical RK4 on z with Ṙ = R ω̃ (Eq. 67) treating R as 9 numbers. Fourth order, but R
    leaves SO(3) (‖RᵀR − I‖ grows like t h⁴).
``midpoint``
    The thesis's scheme (section 4): RK4 for the vector part y, and the rotation rebuilt after
    each step by R(t + h) = R(t) exp(h ω̃(t + h/2)) (Eq. 68) with the Rodrigues formula (Eq. 69),
    ω(t + h/2) taken as the mean ½(ω(t) + ω(t + h)) ("the mean value of the angular velocity").
    Inside the RK4 stages the rotation is R(t) exp(c h ω̃(t)), i.e. ω is held constant over the
    step as the thesis assumes. R stays on SO(3); the scheme is second order.
``lie_rk4``
    Runge–Kutta–Munthe-Kaas with the classical RK4 tableau: each rotation is written
    R = R(t) exp(φ̃) and φ is integrated with φ̇ = dexp⁻¹_φ(ω) together with y, so R and ω
    advance consistently inside the stages. Fourth order, and R(t + h) = R(t) exp(φ̃) is a
    product of rotations, so R stays on SO(3) to round-off without re-orthonormalisation.

Joint angles and positions are in y and are integrated by the RK4 part of each scheme, so
models with no rotation block (all three reduce to classical RK4) or several work alike.
"""

from __future__ import annotations

import math
import numbers
from typing import Callable, Mapping, Sequence

import numpy as np

from ..lie.numeric import exp_so3, tilde
from .layout import StateLayout

__all__ = [
    "System",
    "ModelSystem",
    "SimulationError",
    "dexp_inv_body",
    "rk4_step",
    "midpoint_step",
    "lie_rk4_step",
    "FIXED_STEP_METHODS",
    "integrate_fixed",
]


class SimulationError(RuntimeError):
    """The integration cannot go on (non-finite state, bad step size, …); the message says when and why."""


class System:
    """Equations of motion in split form: ω^(α) are read from y, and ``vector_rate`` gives ẏ.

    Subclasses set ``layout`` and implement :meth:`vector_rate`; :meth:`flat_rate` (for the
    naive scheme and ``solve_ivp``) defaults to Ṙ = R ω̃ on each block.
    """

    layout: StateLayout
    name: str = "system"

    def __init__(self) -> None:
        self.evaluations = 0

    def vector_rate(self, t: float, rotations: Sequence[np.ndarray], y: np.ndarray) -> np.ndarray:
        """ẏ at time t for the given rotations and vector part."""
        raise NotImplementedError

    def flat_rate(self, t: float, z: np.ndarray) -> np.ndarray:
        """ż for z = [q, u], with Ṙ = R ω̃ (Eq. 67) row-major on every rotation block."""
        rotations, y = self.layout.split(z)
        ydot = self.vector_rate(t, rotations, y)
        rdots = [R @ tilde(w) for R, w in zip(rotations, self.layout.omegas(y))]
        return self.layout.join(rdots, ydot)


class ModelSystem(System):
    """A derived model's numeric functions (:class:`mfm_sym.numeric.NumericModel`) with parameter values."""

    def __init__(self, numeric, parameters: Mapping[str, object]):
        super().__init__()
        self.numeric = numeric
        self.parameters = parameters
        self.name = numeric.model.name
        self.layout = StateLayout.of_model(numeric.model, numeric.coordinates, numeric.speeds)
        self._nq = len(numeric.coordinates)

    def vector_rate(self, t, rotations, y):
        self.evaluations += 1
        lay = self.layout
        z = lay.join(rotations, y)
        # one evaluation of the equations gives q̇ and u̇ together (q̇ and u̇ asked for apart evaluate them twice)
        zdot = self.numeric.rhs(t, z, self.parameters)
        return np.concatenate([zdot[: self._nq][lay.vector_q], zdot[self._nq:]])

    def flat_rate(self, t, z):
        self.evaluations += 1
        return self.numeric.rhs(t, z, self.parameters)


# ------------------------------------------------------------------------------------ SO(3)


def dexp_inv_body(phi: np.ndarray, w: np.ndarray) -> np.ndarray:
    """φ̇ for R = R₀ exp(φ̃) and body angular velocity ω (Rᵀ Ṙ = ω̃):

    φ̇ = ω + ½ φ × ω + c φ × (φ × ω), c = (1 − (θ/2) cot(θ/2))/θ², θ = ‖φ‖ (series below 1e-3).

    This is :func:`mfm_sym.lie.numeric.dexp_inv_so3` evaluated at −φ (that function is the
    inverse for the spatial rate ω̃ = Ṙ Rᵀ), written with cross products of floats for speed.
    """
    p1, p2, p3 = np.asarray(phi, dtype=float).tolist()
    w1, w2, w3 = np.asarray(w, dtype=float).tolist()
    theta2 = p1 * p1 + p2 * p2 + p3 * p3
    if theta2 < 1e-6:
        c = 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0
    else:
        theta = math.sqrt(theta2)
        c = (1.0 - 0.5 * theta / math.tan(0.5 * theta)) / theta2
    a1, a2, a3 = p2 * w3 - p3 * w2, p3 * w1 - p1 * w3, p1 * w2 - p2 * w1  # φ × ω
    b1, b2, b3 = p2 * a3 - p3 * a2, p3 * a1 - p1 * a3, p1 * a2 - p2 * a1  # φ × (φ × ω)
    return np.array([w1 + 0.5 * a1 + c * b1, w2 + 0.5 * a2 + c * b2, w3 + 0.5 * a3 + c * b3])


# ------------------------------------------------------------------------------------ steps


def rk4_step(system: System, t: float, h: float, z: np.ndarray) -> np.ndarray:
    """One classical RK4 step on z = [q, u] (R as 9 numbers)."""
    f = system.flat_rate
    k1 = f(t, z)
    k2 = f(t + 0.5 * h, z + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, z + 0.5 * h * k2)
    k4 = f(t + h, z + h * k3)
    return z + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)


def midpoint_step(system: System, t: float, h: float, rotations: list[np.ndarray], y: np.ndarray):
    """One step of the thesis's scheme: RK4 for y, then R(t+h) = R(t) exp(h ω̃(t+h/2)) (Eq. 68–69)."""
    lay, f = system.layout, system.vector_rate
    w0 = lay.omegas(y)
    half = [R @ exp_so3(w, 0.5 * h) for R, w in zip(rotations, w0)]
    full = [R @ exp_so3(w, h) for R, w in zip(rotations, w0)]
    k1 = f(t, rotations, y)
    k2 = f(t + 0.5 * h, half, y + 0.5 * h * k1)
    k3 = f(t + 0.5 * h, half, y + 0.5 * h * k2)
    k4 = f(t + h, full, y + h * k3)
    y_new = y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    w1 = lay.omegas(y_new)
    r_new = [R @ exp_so3(0.5 * (a + b), h) for R, a, b in zip(rotations, w0, w1)]
    return r_new, y_new


def lie_rk4_step(system: System, t: float, h: float, rotations: list[np.ndarray], y: np.ndarray):
    """One Runge–Kutta–Munthe-Kaas step (classical RK4 tableau) on SO(3)ⁿ × ℝᵐ."""
    lay, f = system.layout, system.vector_rate
    # stage 1: φ = 0, dexp⁻¹₀ = identity
    F1 = f(t, rotations, y)
    K1 = lay.omegas(y)
    # stage 2
    p2 = [0.5 * h * k for k in K1]
    R2 = [R @ exp_so3(p) for R, p in zip(rotations, p2)]
    y2 = y + 0.5 * h * F1
    F2 = f(t + 0.5 * h, R2, y2)
    K2 = [dexp_inv_body(p, w) for p, w in zip(p2, lay.omegas(y2))]
    # stage 3
    p3 = [0.5 * h * k for k in K2]
    R3 = [R @ exp_so3(p) for R, p in zip(rotations, p3)]
    y3 = y + 0.5 * h * F2
    F3 = f(t + 0.5 * h, R3, y3)
    K3 = [dexp_inv_body(p, w) for p, w in zip(p3, lay.omegas(y3))]
    # stage 4
    p4 = [h * k for k in K3]
    R4 = [R @ exp_so3(p) for R, p in zip(rotations, p4)]
    y4 = y + h * F3
    F4 = f(t + h, R4, y4)
    K4 = [dexp_inv_body(p, w) for p, w in zip(p4, lay.omegas(y4))]
    phi = [(h / 6.0) * (a + 2.0 * b + 2.0 * c + d) for a, b, c, d in zip(K1, K2, K3, K4)]
    r_new = [R @ exp_so3(p) for R, p in zip(rotations, phi)]
    y_new = y + (h / 6.0) * (F1 + 2.0 * F2 + 2.0 * F3 + F4)
    return r_new, y_new


FIXED_STEP_METHODS = ("rk4", "midpoint", "lie-rk4")


def _grid(t0: float, t_end: float, dt: float) -> int:
    """Number of steps: t_k = t0 + k dt, the last step shortened to end at t_end."""
    for name, v in (("t_start", t0), ("t_end", t_end), ("dt", dt)):
        if isinstance(v, bool) or not (isinstance(v, numbers.Real) and math.isfinite(v)):
            raise SimulationError(f"{name} must be a finite number, got {v!r}")
    if dt <= 0:
        raise SimulationError(f"dt must be positive, got {dt}")
    if t_end <= t0:
        raise SimulationError(f"t_end ({t_end}) must be later than t_start ({t0})")
    n = (t_end - t0) / dt
    steps = int(round(n)) if abs(n - round(n)) <= 1e-9 * max(1.0, n) else int(math.ceil(n))
    if steps > 100_000_000:
        raise SimulationError(f"{steps} steps of dt = {dt} is too many; use a larger dt")
    return max(steps, 1)


def integrate_fixed(
    system: System,
    method: str,
    t0: float,
    t_end: float,
    dt: float,
    z0: np.ndarray,
    record_every: int = 1,
    progress: Callable[[float], None] | None = None,
) -> tuple[np.ndarray, np.ndarray, int]:
    """Integrate from t0 to t_end with fixed steps dt; return (t, z, n_steps).

    States are recorded at t0 and after every ``record_every``-th step (and at t_end).
    ``progress(fraction)`` is called about 100 times if given.
    """
    if method not in FIXED_STEP_METHODS:
        raise SimulationError(f"unknown fixed-step method {method!r}; choose one of {', '.join(FIXED_STEP_METHODS)}")
    if not isinstance(record_every, int) or record_every < 1:
        raise SimulationError(f"record_every must be a positive integer, got {record_every!r}")
    n = _grid(t0, t_end, dt)
    lay = system.layout
    z = np.array(z0, dtype=float)
    if z.shape != (lay.n_q + lay.n_u,):
        raise SimulationError(f"initial state needs {lay.n_q + lay.n_u} values, got shape {z.shape}")
    split = method != "rk4"
    rotations, y = lay.split(z) if split else (None, None)
    step = {"midpoint": midpoint_step, "lie-rk4": lie_rk4_step}.get(method)
    ts, zs = [t0], [z.copy()]
    tick = max(1, n // 100)
    for k in range(n):
        t = t0 + k * dt
        h = dt if k < n - 1 else (t_end - t)
        if split:
            rotations, y = step(system, t, h, rotations, y)
            finite = np.all(np.isfinite(y))
        else:
            z = rk4_step(system, t, h, z)
            finite = np.all(np.isfinite(z))
        if not finite:
            raise SimulationError(f"model {system.name!r}: the state became non-finite at t = {t + h:.6g} "
                                  f"({method}, dt = {dt}); try a smaller dt")
        if (k + 1) % record_every == 0 or k == n - 1:
            ts.append(t0 + (k + 1) * dt if k < n - 1 else t_end)
            zs.append(lay.join(rotations, y) if split else z.copy())
        if progress is not None and (k + 1) % tick == 0:
            progress((k + 1) / n)
    return np.array(ts), np.array(zs), n
