"""The crane slew that induces the least roll: a multiple-shooting optimal control problem in CasADi.

The model is :func:`mfm_sym.models.ship_crane_at_sea` with ``actuated=True`` (free ship afloat,
crane and boom driven by the motor torques Mc, Mb), exported by ``dm.to_casadi()``. The boom is
held at its angle by its motor: Mb is, at every instant, the torque that keeps ξ̈ = 0 (the
accelerations are affine in the inputs, so two evaluations give it exactly). The crane is slewed
through ``angle`` in ``duration`` seconds and then held by its brake (Mc keeps φ̈ = 0).

* :func:`constant_rate_slew`: the thesis's slew at a constant rate φ̇, started and stopped at
  once. Starting and stopping are impulses (M* Δu = [e_φ e_ξ] j, the boom's brake holding ξ̇ = 0),
  between them the motor keeps the rate;
* :func:`least_roll_slew`: ``casadi.Opti``, multiple shooting with RK4 on a coarse grid, piecewise
  constant Mc bounded by ``torque_limit``, minimising ∫ ω1² dt (the ship's roll rate) over the
  manoeuvre and the ``settle`` seconds after it; IPOPT (in the casadi wheel) solves it. The
  result is re-simulated on a fine grid (:func:`simulate_slew`), which also measures how good the
  coarse grid was.

Runs start from the static equilibrium with the crane ahead. Units: tonne, metre, second.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .roll_mode import derived_actuated_at_sea

__all__ = ["SlewRun", "held_dynamics", "simulate_slew", "constant_rate_slew", "least_roll_slew", "plot_slews"]


@dataclass(frozen=True)
class SlewRun:
    """One slew: times, configuration and speeds, the crane torque and what it did."""

    label: str
    t: np.ndarray
    q: np.ndarray
    u: np.ndarray
    torque: np.ndarray  #: Mc on each step (kN·m), the last value repeated
    impulses: tuple  #: angular impulses of the crane's start and stop (kN·m·s), () if none
    duration: float  #: end of the slew, s
    coordinates: tuple
    speeds: tuple

    @property
    def roll(self) -> np.ndarray:
        """Roll angle (rad) of R^(1) = R3(yaw) R2(pitch) R1(roll)."""
        i = self.coordinates.index("R1_11")
        return np.arctan2(self.q[:, i + 7], self.q[:, i + 8])

    @property
    def phi(self) -> np.ndarray:
        return self.q[:, self.coordinates.index("phi")]

    def peak_roll(self) -> float:
        """max |roll| (deg) over the run."""
        return float(np.degrees(np.max(np.abs(self.roll))))

    def residual_roll(self) -> float:
        """Amplitude (deg) of the roll about its final static heel after the slew: half the peak-to-peak."""
        after = self.roll[self.t >= self.duration + 1e-9]
        return float(np.degrees(after.max() - after.min()) / 2) if len(after) else 0.0

    def motor_work(self) -> float:
        """∫ |Mc φ̇| dt (kJ) over the run, plus the kinetic energy the impulses give and take."""
        rate = self.u[:, self.speeds.index("phi_dot")]
        dt = np.diff(self.t)
        return float(np.sum(np.abs(self.torque[:-1] * rate[:-1]) * dt)) + self._impulse_energy

    _impulse_energy: float = 0.0


@lru_cache(maxsize=None)
def held_dynamics():
    """(f_slew(q, u, Mc), f_hold(q, u), model, casadi model, parameters): the boom held in both;
    in f_hold the crane is held too (φ̈ = 0), and the holding torques are outputs 3 and 4."""
    import casadi as ca

    dm = derived_actuated_at_sea()
    cas = dm.to_casadi()
    p = dict(dm.default_parameters)
    P = ca.DM(cas.parameter_vector(p))
    nq, nu = len(dm.coordinates), len(dm.speeds)
    uphi, uxi = dm.speeds.index("phi_dot"), dm.speeds.index("xi_dot")
    q, u, Mc = ca.MX.sym("q", nq), ca.MX.sym("u", nu), ca.MX.sym("Mc")

    def rhs(mc, mb):  # (q̇, u̇) from one evaluation of M*, f and q̇ (cas.rhs)
        y = cas.rhs(0, q, u, P, ca.vertcat(mc, mb))
        return y[:nq], y[nq:]

    qd0, a0 = rhs(Mc, 0)
    _, a1 = rhs(Mc, 1)
    Mb = -a0[uxi] / (a1[uxi] - a0[uxi])
    f_slew = ca.Function("f_slew", [q, u, Mc], [qd0, a0 + (a1 - a0) * Mb], ["q", "u", "Mc"], ["qdot", "udot"])
    qd, b0 = rhs(0, 0)
    bc, bb = rhs(1, 0)[1] - b0, rhs(0, 1)[1] - b0
    S = ca.vertcat(ca.horzcat(bc[uphi], bb[uphi]), ca.horzcat(bc[uxi], bb[uxi]))
    tau = -ca.solve(S, ca.vertcat(b0[uphi], b0[uxi]))
    f_hold = ca.Function("f_hold", [q, u], [qd, b0 + bc * tau[0] + bb * tau[1], tau[0], tau[1]],
                         ["q", "u"], ["qdot", "udot", "Mc", "Mb"])
    return f_slew, f_hold, dm, cas, p


def _rk4(f, q, u, h, *c):
    k1 = f(q, u, *c)
    k2 = f(q + h / 2 * k1[0], u + h / 2 * k1[1], *c)
    k3 = f(q + h / 2 * k2[0], u + h / 2 * k2[1], *c)
    k4 = f(q + h * k3[0], u + h * k3[1], *c)
    return q + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]), u + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])


def _start():
    f_slew, f_hold, dm, cas, p = held_dynamics()
    eq = dm.equilibrium(p, solve_inputs=["Mb"])
    return eq.q, np.zeros(len(dm.speeds))


def _impulse(q, u, target_rate):
    """u after the crane's speed is set to ``target_rate`` at once (boom held): (u, j_crane, ΔK)."""
    _, _, dm, _, p = held_dynamics()
    M = dm.mass_matrix(0.0, q, p)
    iphi, ixi = dm.speeds.index("phi_dot"), dm.speeds.index("xi_dot")
    E = np.zeros((len(u), 2))
    E[iphi, 0] = E[ixi, 1] = 1.0
    G = np.linalg.solve(M, E)
    j = np.linalg.solve(G[[iphi, ixi]], [target_rate - u[iphi], -u[ixi]])
    un = u + G @ j
    dK = 0.5 * (un @ M @ un - u @ M @ u)
    return un, float(j[0]), float(abs(dK))


def simulate_slew(torques, duration: float, *, t_end: float, dt: float = 0.05, label: str = "",
                  q0=None, u0=None) -> SlewRun:
    """Integrate (RK4, step ``dt``) with Mc piecewise constant: ``torques`` on equal parts of
    [0, duration], then the crane held. ``torques`` may also be a callable of t."""
    f_slew, f_hold, dm, cas, p = held_dynamics()
    q, u = (_start() if q0 is None else (np.asarray(q0, float), np.asarray(u0, float)))
    n_steps = int(round(t_end / dt))
    ts, Q, U, C = [0.0], [q], [u], []
    for k in range(n_steps):
        t = k * dt
        if t < duration - 1e-12:
            mc = torques(t) if callable(torques) else torques[min(int(t / duration * len(torques)), len(torques) - 1)]
            qn, un = _rk4(f_slew, q, u, dt, mc)
        else:
            mc = float(f_hold(q, u)[2])
            qn, un = _rk4(lambda a, b: f_hold(a, b)[:2], q, u, dt)
        q, u = np.array(qn, dtype=float).ravel(), np.array(un, dtype=float).ravel()
        ts.append((k + 1) * dt)
        Q.append(q)
        U.append(u)
        C.append(float(mc))
    C.append(C[-1] if C else 0.0)
    return SlewRun(label, np.array(ts), np.array(Q), np.array(U), np.array(C), (), duration,
                   tuple(dm.coordinates), tuple(dm.speeds))


def constant_rate_slew(rate: float = 0.15, angle: float = math.pi / 2, *, t_end: float = 22.5,
                       dt: float = 0.05) -> SlewRun:
    """The thesis's slew: φ̇ = ``rate`` from t = 0 until φ = ``angle``, started and stopped at once."""
    f_slew, f_hold, dm, cas, p = held_dynamics()
    duration = angle / rate
    n_slew = int(round(duration / dt))
    dt_slew = duration / n_slew
    q, u = _start()
    u, j0, e0 = _impulse(q, u, rate)
    ts, Q, U, C = [0.0], [q], [u], []
    hold = lambda a, b: f_hold(a, b)[:2]  # noqa: E731
    for k in range(n_slew):
        C.append(float(f_hold(q, u)[2]))
        qn, un = _rk4(hold, q, u, dt_slew)
        q, u = np.array(qn, dtype=float).ravel(), np.array(un, dtype=float).ravel()
        ts.append((k + 1) * dt_slew)
        Q.append(q)
        U.append(u)
    u, j1, e1 = _impulse(q, u, 0.0)
    U[-1] = u
    rest = simulate_slew([0.0], 0.0, t_end=t_end - duration, dt=dt, q0=q, u0=u)
    t = np.concatenate([ts, duration + rest.t[1:]])
    run = SlewRun(f"constant rate {rate:g} rad/s", t, np.vstack([Q, rest.q[1:]]), np.vstack([U, rest.u[1:]]),
                  np.concatenate([C, rest.torque]), (j0, j1), duration, tuple(dm.coordinates), tuple(dm.speeds))
    object.__setattr__(run, "_impulse_energy", e0 + e1)
    return run


@dataclass(frozen=True)
class OptimalSlew:
    """The solution of :func:`least_roll_slew`: the torques, the fine re-simulation and the solver's numbers."""

    torques: np.ndarray  #: Mc on each interval of the manoeuvre, kN·m
    run: SlewRun  #: re-simulated with RK4 at dt = 0.05 s
    objective: float
    iterations: int
    coarse_roll: np.ndarray  #: roll (rad) at the coarse grid's nodes (the optimiser's own integration)
    coarse_t: np.ndarray


def least_roll_slew(duration: float = 10.5, angle: float = math.pi / 2, *, torque_limit: float = 1600.0,
                    settle: float = 12.0, intervals: int = 21, substeps: int = 2, t_end: float = 22.5,
                    max_iter: int = 300) -> OptimalSlew:
    """The slew through ``angle`` in ``duration`` s minimising ∫ ω1² dt over [0, duration + settle]
    under |Mc| ≤ ``torque_limit`` (see the module docstring); ``intervals`` (manoeuvre) and
    ``intervals · settle / duration`` (after it) multiple-shooting intervals of ``substeps`` RK4 steps."""
    import casadi as ca

    f_slew, f_hold, dm, cas, p = held_dynamics()
    q0, u0 = _start()
    nq, nu = len(dm.coordinates), len(dm.speeds)
    iphi, uphi = dm.coordinates.index("phi"), dm.speeds.index("phi_dot")
    roll_rate = dm.speeds.index("omega1_1")
    n_after = max(1, int(round(intervals * settle / duration)))
    h1, h2 = duration / intervals, settle / n_after
    N = intervals + n_after
    opti = ca.Opti()
    Q, U, C = opti.variable(nq, N + 1), opti.variable(nu, N + 1), opti.variable(intervals)
    opti.subject_to(Q[:, 0] == q0)
    opti.subject_to(U[:, 0] == u0)
    J = 0
    hold = lambda a, b: f_hold(a, b)[:2]  # noqa: E731
    qs, us, cs = ca.MX.sym("q", nq), ca.MX.sym("u", nu), ca.MX.sym("c")
    steps = []
    for f, h, args in ((f_slew, h1, (cs,)), (hold, h2, ())):
        qk, uk = qs, us
        for _ in range(substeps):
            qk, uk = _rk4(f, qk, uk, h / substeps, *args)
        steps.append(ca.Function("step", [qs, us, cs], [qk, uk]))
    for k in range(N):
        h = h1 if k < intervals else h2
        qk, uk = steps[0](Q[:, k], U[:, k], C[k]) if k < intervals else steps[1](Q[:, k], U[:, k], 0)
        opti.subject_to(Q[:, k + 1] == qk)
        opti.subject_to(U[:, k + 1] == uk)
        J += h * U[roll_rate, k + 1] ** 2
    scale = torque_limit**2
    J += 1e-6 * h1 * ca.sumsqr(C) / scale  # a little smoothing: the roll rate decides
    opti.subject_to(opti.bounded(-torque_limit, C, torque_limit))
    opti.subject_to(Q[iphi, intervals] == q0[iphi] + angle)
    opti.subject_to(U[uphi, intervals] == 0)
    for k in range(N + 1):
        s = min(1.0, k / intervals)
        opti.set_initial(Q[:, k], q0)
        opti.set_initial(Q[iphi, k], q0[iphi] + angle * (3 * s**2 - 2 * s**3))
    opti.minimize(J)
    opti.solver("ipopt", {"print_time": False},
                {"print_level": 0, "sb": "yes", "max_iter": max_iter, "tol": 1e-8,
                 "hessian_approximation": "limited-memory"})
    sol = opti.solve()
    torques = np.array(sol.value(C), dtype=float).ravel()
    Qs = np.array(sol.value(Q))
    i = dm.coordinates.index("R1_11")
    coarse_roll = np.arctan2(Qs[i + 7], Qs[i + 8])
    coarse_t = np.concatenate([np.arange(intervals + 1) * h1, duration + np.arange(1, n_after + 1) * h2])
    run = simulate_slew(torques, duration, t_end=t_end, label=f"least roll, |Mc| ≤ {torque_limit:g} kN·m")
    return OptimalSlew(torques, run, float(sol.value(J)), int(sol.stats()["iter_count"]), coarse_roll, coarse_t)


def plot_slews(runs, path=None, fig=None):
    """Roll, slew angle and crane torque against time for each run, drawn into ``fig`` (e.g.
    ``plt.figure()`` in a notebook; default a new 10 × 3.4 in figure), saved to ``path``."""
    from matplotlib.figure import Figure

    fig = fig if fig is not None else Figure(figsize=(10.0, 3.4), layout="constrained")
    ax = fig.subplots(1, 3)
    for r in runs:
        ax[0].plot(r.t, np.degrees(r.roll), label=r.label)
        ax[1].plot(r.t, np.degrees(r.phi), label=r.label)
        ax[2].step(r.t, r.torque, where="post", label=r.label)
    for a, lab in zip(ax, ("roll (deg)", "slew angle φ (deg)", "crane torque Mc (kN·m)")):
        a.set_xlabel("t (s)")
        a.set_ylabel(lab)
    ax[0].legend(fontsize=7)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
