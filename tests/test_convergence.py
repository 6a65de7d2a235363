"""Order of convergence, orthogonality and energy behaviour of the integrators.

The references are independent of the engine: Euler's equations J ω̇ = (J ω) × ω (torque-free
body) and J_O ω̇ = (J_O ω) × ω − m g l e3 × (Rᵀ E3) (heavy top about its tip, J_O the inertia
about the tip), written here in numpy with Ṙ = R ω̃ and solved by DOP853 at rtol = atol = 1e-13.
The integrators run on the derived models. Halving Δt must divide the final-time error by ≈16
for the 4th-order schemes and by ≈4 for the thesis's midpoint reconstruction (Eq. 68–69).

Orthogonality: ``lie-rk4`` keeps ‖RᵀR − I‖ at round-off without re-orthonormalisation. The test
runs 5·10⁴ steps on a pure-numpy rigid body (the same stepping code as every model); the
benchmark (``benchmarks/bench_simulation.py``) runs 10⁶.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mfm_sym import derive, models
from mfm_sym.lie.numeric import tilde
from mfm_sym.simulation import simulate
from mfm_sym.simulation.angles import rotation_from_roll_pitch_yaw
from mfm_sym.simulation.integrators import System, integrate_fixed
from mfm_sym.simulation.layout import RotationBlock, StateLayout

FOURTH_ORDER = (13.0, 19.5)  # band for error(Δt) / error(Δt/2), ideal 16
SECOND_ORDER = (3.5, 4.6)  # ideal 4

ANGLES = (0.2, -0.3, 0.5)


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(models.ready_model(name))


def reference(rate, R0, w0, T, t_eval=None):
    """R(t) (N, 3, 3) and ω(t) (N, 3) at ``t_eval`` (default: the final time only)."""
    t_eval = np.array([T]) if t_eval is None else t_eval
    sol = solve_ivp(rate, (0.0, T), np.concatenate([R0.ravel(), w0]), method="DOP853", rtol=1e-13, atol=1e-13,
                    t_eval=t_eval)
    assert sol.success
    return sol.y[:9].T.reshape(-1, 3, 3), sol.y[9:].T


def euler_rate(J):
    J = np.asarray(J, dtype=float)

    def rate(t, z):
        R, w = z[:9].reshape(3, 3), z[9:]
        return np.concatenate([(R @ tilde(w)).ravel(), np.cross(J * w, w) / J])

    return rate


def top_rate(m, A, C, l, g):
    JO = np.array([A + m * l * l, A + m * l * l, C])
    e3 = np.array([0.0, 0.0, 1.0])

    def rate(t, z):
        R, w = z[:9].reshape(3, 3), z[9:]
        torque = -m * g * l * np.cross(e3, R.T @ e3)
        return np.concatenate([(R @ tilde(w)).ravel(), (np.cross(JO * w, w) + torque) / JO])

    return rate


CASES = {
    # torque-free asymmetric body, started off its principal axes
    "rigid_body": dict(
        params={"m": 1.0, "J1": 1.0, "J2": 2.0, "J3": 3.0},
        w0=np.array([0.4, 1.0, 0.3]), T=4.0, dts=(0.04, 0.02, 0.01),
        rate=euler_rate((1.0, 2.0, 3.0)), omega=slice(3, 6),
    ),
    # heavy top: the forcing depends on R, so R and ω must advance together
    "heavy_top": dict(
        params={"m": 1.0, "A": 0.02, "C": 0.04, "l": 0.1, "g": 9.81},
        w0=np.array([0.5, -0.3, 8.0]), T=2.0, dts=(0.01, 0.005, 0.0025),
        rate=top_rate(1.0, 0.02, 0.04, 0.1, 9.81), omega=slice(0, 3),
    ),
}


def initial(w0):
    d = dict(zip(("roll1", "pitch1", "yaw1"), ANGLES))
    d.update({f"omega1_{i + 1}": float(w) for i, w in enumerate(w0)})
    return d


@lru_cache(maxsize=None)
def errors(name: str, method: str) -> tuple[float, ...]:
    """max over the samples t = 0, Δt₀, 2Δt₀, … of ‖R − R_ref‖_F + ‖ω − ω_ref‖, for each Δt."""
    c = CASES[name]
    coarse = c["dts"][0]
    samples = np.arange(0.0, c["T"] + 1e-12, coarse)
    R_ref, w_ref = reference(c["rate"], rotation_from_roll_pitch_yaw(*ANGLES), c["w0"], c["T"], samples)
    out = []
    for dt in c["dts"]:
        res = simulate(derived(name), c["T"], dt, method, c["params"], initial(c["w0"]), energy=False,
                       record_every=int(round(coarse / dt)))
        assert np.allclose(res.t, samples, atol=1e-12)
        err = (np.linalg.norm(res.R() - R_ref, axis=(1, 2))
               + np.linalg.norm(res.u[:, c["omega"]] - w_ref, axis=1))
        out.append(float(err.max()))
    return tuple(out)


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("method,band", [("rk4", FOURTH_ORDER), ("lie-rk4", FOURTH_ORDER),
                                         ("midpoint", SECOND_ORDER)])
def test_order_of_convergence(name, method, band):
    e = errors(name, method)
    ratios = [e[i] / e[i + 1] for i in range(len(e) - 1)]
    print(f"{name} {method}: errors {['%.3e' % x for x in e]}, ratios {['%.2f' % r for r in ratios]}")
    assert all(band[0] <= r <= band[1] for r in ratios), (name, method, e, ratios)


def test_reference_matches_closed_form():
    """The reference method itself, on the axisymmetric torque-free body whose R(t) is known:
    R(t) = exp(t ‖h‖/A h̃/‖h‖) R0 exp(t (A − C)/A ω3 ẽ3), h = R0 J ω0 (inertial, constant)."""
    from mfm_sym.lie.numeric import exp_so3

    A, C, T = 2.0, 3.0, 4.0
    R0 = rotation_from_roll_pitch_yaw(*ANGLES)
    w0 = np.array([0.4, 1.0, 0.3])
    h = R0 @ (np.array([A, A, C]) * w0)
    R_exact = exp_so3(h / A, T) @ R0 @ exp_so3(np.array([0.0, 0.0, (A - C) / A * w0[2]]), T)
    R_ref, _ = reference(euler_rate((A, A, C)), R0, w0, T)
    assert np.linalg.norm(R_ref[-1] - R_exact) < 1e-11


# ------------------------------------------------------------------------------------ orthogonality


class EulerBody(System):
    """Torque-free rigid body in pure numpy: y = ω, ẏ = J⁻¹ (Jω × ω)."""

    def __init__(self, J):
        super().__init__()
        self.J = np.asarray(J, dtype=float)
        self.name = "euler_body"
        self.layout = StateLayout.from_blocks(9, 3, [RotationBlock("body", 1, np.arange(9), np.arange(3))])

    def vector_rate(self, t, rotations, y):
        J, w = self.J, y
        Jw = J * w
        return np.array([Jw[1] * w[2] - Jw[2] * w[1], Jw[2] * w[0] - Jw[0] * w[2], Jw[0] * w[1] - Jw[1] * w[0]]) / J


def orthogonality_after(method: str, steps: int, dt: float) -> float:
    body = EulerBody((1.0, 2.0, 3.0))
    z0 = np.concatenate([np.eye(3).ravel(), [0.4, 1.0, 0.3]])
    _, zs, n = integrate_fixed(body, method, 0.0, steps * dt, dt, z0, record_every=steps)
    assert n == steps
    R = zs[-1, :9].reshape(3, 3)
    return float(np.linalg.norm(R.T @ R - np.eye(3)))


def test_lie_rk4_stays_on_so3():
    """5·10⁴ steps (ω Δt ≈ 0.01 per step, 500 s of tumbling): ‖RᵀR − I‖ ≤ 1e-12 with no
    re-orthonormalisation (the benchmark runs 10⁶ steps; 10⁶ take minutes in Python)."""
    err = orthogonality_after("lie-rk4", 50_000, 0.01)
    print(f"lie-rk4: |R^T R - I| after 5e4 steps = {err:.3e}")
    assert err <= 1e-12


def test_midpoint_stays_on_so3_and_naive_rk4_drifts():
    err_mid = orthogonality_after("midpoint", 10_000, 0.01)
    err_rk4 = orthogonality_after("rk4", 10_000, 0.01)
    print(f"after 1e4 steps: midpoint {err_mid:.3e}, naive rk4 {err_rk4:.3e}")
    assert err_mid <= 1e-12
    # RK4's step is a degree-4 polynomial in hω̃, not a rotation: the drift grows like t h⁴|ω|⁵
    assert err_rk4 > 1e-10


def test_naive_rk4_drift_grows_with_time():
    short = orthogonality_after("rk4", 2_000, 0.05)
    long = orthogonality_after("rk4", 8_000, 0.05)
    assert long > 3.0 * short > 0


# ------------------------------------------------------------------------------------ energy


@lru_cache(maxsize=None)
def energy_errors(method: str) -> tuple[float, ...]:
    p = {"m": 1.0, "A": 0.01, "C": 0.015, "l": 0.1, "g": 9.81}
    out = []
    for dt in (0.02, 0.01, 0.005):
        res = simulate(derived("heavy_top"), 5.0, dt, method, p, {"roll1": 0.3, "omega1_3": 30.0})
        out.append(float(np.max(np.abs(res.E - res.E[0])) / abs(res.E[0])))
    return tuple(out)


@pytest.mark.parametrize("method,least_ratio", [("rk4", 12.0), ("lie-rk4", 12.0), ("midpoint", 3.2)])
def test_energy_error_falls_with_the_order(method, least_ratio):
    """K + U of the heavy top (a conservative system): the largest relative drift over 5 s falls
    at least as fast as the scheme's order (observed: ≈32 for both RK4s, ≈7 for midpoint)."""
    e = energy_errors(method)
    ratios = [e[i] / e[i + 1] for i in range(len(e) - 1)]
    print(f"heavy_top energy {method}: {['%.3e' % x for x in e]}, ratios {['%.2f' % r for r in ratios]}")
    assert all(r >= least_ratio for r in ratios), (e, ratios)


def test_lie_rk4_energy_is_accurate():
    assert energy_errors("lie-rk4")[-1] < 1e-7
