"""The MFM equations against closed forms written by hand from textbook mechanics.

Each closed form is derived in its docstring and coded here in numpy, independently of
mfm_sym; the comparison runs at 20 random states and parameter sets per model, to a row-wise
relative error of 1e-9 (see ``reference.row_relative_error``).
"""

from __future__ import annotations

import sys
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reference import random_parameters, random_state, row_relative_error  # noqa: E402

from mfm_sym import derive, models  # noqa: E402

TOLERANCE = 1e-9
N_STATES = 20
E2 = np.array([0.0, 1.0, 0.0])
E3 = np.array([0.0, 0.0, 1.0])


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(models.ready_model(name))


def draws(name: str, seed: int):
    dm = derived(name)
    rng = np.random.default_rng(seed)
    for _ in range(N_STATES):
        p = random_parameters(dm.parameters, dm.model.dim, rng)
        q, u = random_state(dm.coordinates, dm.speeds, rng)
        yield float(rng.uniform(0.0, 10.0)), q, u, p


def skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def R2(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def R3(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def check(name: str, closed_form, seed: int) -> None:
    """Compare mass_matrix and forcing with ``closed_form(t, q, u, p) -> (M, f)`` at random draws."""
    dm = derived(name)
    for i, (t, q, u, p) in enumerate(draws(name, seed)):
        M_c, f_c = closed_form(t, q, u, p)
        err_M = row_relative_error(dm.mass_matrix(t, q, p), M_c)
        err_f = row_relative_error(dm.forcing(t, q, u, p), f_c)
        assert err_M <= TOLERANCE, f"{name}, draw {i}: M* off the closed form by {err_M:.2e}"
        assert err_f <= TOLERANCE, f"{name}, draw {i}: forcing off the closed form by {err_f:.2e}"


# ------------------------------------------------------------------------------ planar


def pendulum(t, q, u, p):
    """(J + m l²) θ̈ = −m g l sin θ: the CM at l(sin θ, −cos θ), moments about the pivot."""
    (th,) = q
    return np.array([[p["J"] + p["m"] * p["l"] ** 2]]), np.array([-p["m"] * p["g"] * p["l"] * np.sin(th)])


def double_pendulum(t, q, u, p, torques=(0.0, 0.0)):
    """Two rigid links, θ2 relative to link 1 (Spong–Vidyasagar form).

    CMs at x1 = l1 s(θ1), x2 = L1 s(θ1) + l2 s(θ1 + θ2) with s(a) = (sin a, −cos a), so

        K = ½(J1 + m1 l1²) θ̇1² + ½ J2 (θ̇1 + θ̇2)² + ½ m2 (L1² θ̇1² + l2² (θ̇1 + θ̇2)² + 2 L1 l2 cos θ2 θ̇1 (θ̇1 + θ̇2)),
        U = −g (m1 l1 + m2 L1) cos θ1 − g m2 l2 cos(θ1 + θ2).

    Lagrange with h = m2 L1 l2 sin θ2:
        M11 = J1 + m1 l1² + J2 + m2 (L1² + l2² + 2 L1 l2 cos θ2), M12 = J2 + m2 (l2² + L1 l2 cos θ2),
        M22 = J2 + m2 l2²,
        f1 = h (2 θ̇1 θ̇2 + θ̇2²) − g (m1 l1 + m2 L1) sin θ1 − g m2 l2 sin(θ1 + θ2) + τ1,
        f2 = −h θ̇1² − g m2 l2 sin(θ1 + θ2) + τ2,
    where a motor τ2 between the links does the virtual work τ2 δθ2 (its reaction on link 1
    cancels the τ2 δθ1 part) and τ1 between ground and link 1 does τ1 δθ1.
    """
    th1, th2 = q
    w1, w2 = u
    m1, m2, J1, J2 = p["m1"], p["m2"], p["J1"], p["J2"]
    l1, l2, L1, g = p["l1"], p["l2"], p["L1"], p["g"]
    c2 = np.cos(th2)
    M11 = J1 + m1 * l1**2 + J2 + m2 * (L1**2 + l2**2 + 2 * L1 * l2 * c2)
    M12 = J2 + m2 * (l2**2 + L1 * l2 * c2)
    M22 = J2 + m2 * l2**2
    h = m2 * L1 * l2 * np.sin(th2)
    f1 = h * (2 * w1 * w2 + w2**2) - g * (m1 * l1 + m2 * L1) * np.sin(th1) - g * m2 * l2 * np.sin(th1 + th2)
    f2 = -h * w1**2 - g * m2 * l2 * np.sin(th1 + th2)
    return np.array([[M11, M12], [M12, M22]]), np.array([f1 + torques[0], f2 + torques[1]])


def test_planar_pendulum():
    check("planar_pendulum", pendulum, seed=11)


def test_double_pendulum():
    check("double_pendulum", double_pendulum, seed=12)


def test_two_link_arm():
    check("two_link_arm", lambda t, q, u, p: double_pendulum(t, q, u, p, (p["tau1"], p["tau2"])), seed=13)


# ------------------------------------------------------------------------------ spatial


def torque_free_body(t, q, u, p):
    """m ẍ = 0 and Euler's equations J1 ω̇1 = (J2 − J3) ω2 ω3, J2 ω̇2 = (J3 − J1) ω3 ω1,
    J3 ω̇3 = (J1 − J2) ω1 ω2."""
    m, J1, J2, J3 = p["m"], p["J1"], p["J2"], p["J3"]
    w1, w2, w3 = u[3:]
    M = np.diag([m, m, m, J1, J2, J3])
    f = np.array([0.0, 0.0, 0.0, (J2 - J3) * w2 * w3, (J3 - J1) * w3 * w1, (J1 - J2) * w1 * w2])
    return M, f


def heavy_top(t, q, u, p):
    """Euler's equations about the fixed point O, body components.

    Inertia about O (parallel axes, CM at l e3): J_O = diag(A + m l², A + m l², C). Gravity
    −m g e3 (inertial) is −m g γ in body components with γ = Rᵀ e3 = (R31, R32, R33), acting at
    l e3, so its moment about O is M_O = l e3 × (−m g γ) = m g l (γ2, −γ1, 0). Then
    J_O ω̇ = −ω × J_O ω + M_O; with I = A + m l²:
        I ω̇1 = (I − C) ω2 ω3 + m g l R32,  I ω̇2 = (C − I) ω3 ω1 − m g l R31,  C ω̇3 = 0.
    (A top tilted by β about e2 has γ1 = −sin β, so M_O2 = m g l sin β > 0: it falls further.)
    """
    m, A, C, l, g = p["m"], p["A"], p["C"], p["l"], p["g"]
    R = np.asarray(q, dtype=float).reshape(3, 3)
    w1, w2, w3 = u
    I = A + m * l**2
    M = np.diag([I, I, C])
    f = np.array([(I - C) * w2 * w3 + m * g * l * R[2, 1], (C - I) * w3 * w1 - m * g * l * R[2, 0], 0.0])
    return M, f


def simplified_ship_crane(t, q, u, p):
    """Thesis section 4: ship and boom turn about the same fixed point (their common CM, Eq. 62).

    Ship components throughout. With the prescribed φ = φ̇ t (φ̇ = phi_rate, φ̈ = 0) and
    ξ = A sin(2π f t), the boom's rotation relative to the ship is R_b = R₃(φ) R₂(ξ), its
    angular velocity relative to the ship (boom components) ω_r = R₂(ξ)ᵀ φ̇ e3 + ξ̇ e2, and its
    absolute one ω_b = R_bᵀ ω + ω_r. The total angular momentum about the fixed point is
    H = J1 ω + R_b J3 ω_b, and with no moment about it, Ḣ + ω × H = 0 (Euler in the ship frame).
    From Ṙ_b = R_b ω̃_r and ω̇_b = −ω̃_r R_bᵀ ω + R_bᵀ ω̇ − ξ̇ ẽ2 R₂ᵀ φ̇ e3 + R₂ᵀ φ̈ e3 + ξ̈ e2:
        (J1 + R_b J3 R_bᵀ) ω̇ = −ω × H − R_b ω̃_r J3 ω_b
                               − R_b J3 (−ω̃_r R_bᵀ ω − ξ̇ ẽ2 R₂ᵀ φ̇ e3 + ξ̈ e2).
    """
    w = np.asarray(u, dtype=float)
    J1 = np.diag([p["J11"], p["J12"], p["J13"]])
    J3 = np.diag([p["J31"], p["J32"], p["J33"]])
    phid = p["phi_rate"]
    phi = phid * t
    Om = 2 * np.pi * p["f"]
    xi, xid, xidd = p["A"] * np.sin(Om * t), p["A"] * Om * np.cos(Om * t), -p["A"] * Om**2 * np.sin(Om * t)
    Rb = R3(phi) @ R2(xi)
    w_r = R2(xi).T @ (phid * E3) + xid * E2
    w_b = Rb.T @ w + w_r
    H = J1 @ w + Rb @ J3 @ w_b
    M = J1 + Rb @ J3 @ Rb.T
    wb_dot_rest = -skew(w_r) @ Rb.T @ w - xid * skew(E2) @ R2(xi).T @ (phid * E3) + xidd * E2
    f = -np.cross(w, H) - Rb @ skew(w_r) @ J3 @ w_b - Rb @ J3 @ wb_dot_rest
    return M, f


def test_torque_free_rigid_body():
    check("rigid_body", torque_free_body, seed=21)


def test_heavy_top():
    check("heavy_top", heavy_top, seed=22)


def test_simplified_ship_crane():
    check("simplified_ship_crane", simplified_ship_crane, seed=23)


@pytest.mark.parametrize("name, closed_form", [("heavy_top", heavy_top), ("double_pendulum", double_pendulum)])
def test_closed_forms_are_sensitive(name, closed_form):
    """The comparison fails for a wrong model: the closed form with g doubled does not match."""
    dm = derived(name)
    t, q, u, p = next(draws(name, seed=5))
    M_c, f_c = closed_form(t, q, u, dict(p, g=2 * p["g"]))
    assert row_relative_error(dm.forcing(t, q, u, p), f_c) > 1e-3
