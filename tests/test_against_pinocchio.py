"""Pinocchio as an independent reference: M*, forcing, accelerations and inverse dynamics of a UR5, a
Franka Panda and a free-flying UR5, built from published parameters (``reference/robot_arms.py``: our
Model re-expressed at q = 0, Pinocchio from the DH frames), at 20 random states (≤ 1e-9 relative).

Pinocchio's CRBA gives M, ``nle`` the bias forces C(q, v) v + g(q), ABA the forward and RNEA the
inverse dynamics, with M a + nle = τ. Our speeds u equal Pinocchio's v for joints; on a free base
u = T v with T = diag(R, I) (ẋ inertial where Pinocchio has the body-frame velocity Rᵀẋ), so
M* = T⁻ᵀ M T⁻¹, forcing = −T⁻ᵀ(nle + M c) and v̇ = T⁻¹u̇ + c with c = (−ω × Rᵀẋ, 0).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from compiled_models import CACHE
from mfm_sym import derive
from mfm_sym.numeric.build import compiler_found
from reference import robot_arms as ra

try:
    import pinocchio as pin
except ImportError as exc:  # pragma: no cover - pin is in the test extra
    pin = None
    print(f"test_against_pinocchio: skipped, Pinocchio (PyPI 'pin') cannot be imported: {exc}")

pytestmark = pytest.mark.skipif(pin is None, reason="Pinocchio (PyPI package 'pin') is not installed")

N_STATES = 20
TOL = 1e-9
NAMES = ["ur5", "panda", "floating_ur5"]


@lru_cache(maxsize=None)
def _derived(name):
    return derive(ra.mfm_model(name))


def _backend(name):
    """The compiled functions where a compiler exists (the lambdified ones are tested against them in
    test_compiled.py); the UR5 is checked with both."""
    dm = _derived(name)
    return dm.compile(cache_dir=CACHE) if compiler_found() else dm.numeric


def _rel(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1e-12, np.max(np.abs(b))))


def _reference(name, pm, pd, q, u):
    qp, vp = ra.pinocchio_state(name, q, u)
    T = ra.velocity_map(name, q)
    Ti = np.linalg.inv(T)
    M = pin.crba(pm, pd, qp)
    M = np.triu(M) + np.triu(M, 1).T
    nle = pin.nonLinearEffects(pm, pd, qp, vp)
    c = np.zeros(pm.nv)
    if name == "floating_ur5":
        c[:3] = -np.cross(vp[3:6], vp[:3])
    a = pin.aba(pm, pd, qp, vp, np.zeros(pm.nv))
    u_dot = T @ (a - c)
    return qp, vp, T, Ti, Ti.T @ M @ Ti, -Ti.T @ (nle + M @ c), u_dot, c


@pytest.mark.parametrize("name", NAMES)
def test_equations_agree_with_pinocchio(name):
    backends = [_backend(name)] + ([_derived(name).numeric] if name == "ur5" and compiler_found() else [])
    pm = ra.pinocchio_model(name)
    pd = pm.createData()
    rng = np.random.default_rng(2024)
    worst = {"M*": 0.0, "forcing": 0.0, "accelerations": 0.0, "inverse_dynamics": 0.0}
    for _ in range(N_STATES):
        q, u = ra.random_state(name, rng)
        qp, vp, T, Ti, M_ref, f_ref, ud_ref, c = _reference(name, pm, pd, q, u)
        ud_test = rng.normal(size=len(u))
        tau_ref = Ti.T @ pin.rnea(pm, pd, qp, vp, Ti @ ud_test + c)
        for b in backends:
            p = {"g": 9.81} if "g" in b.parameters else {}
            M, f = b.mass_matrix_and_forcing(0.0, q, u, p)
            worst["M*"] = max(worst["M*"], _rel(M, M_ref))
            worst["forcing"] = max(worst["forcing"], _rel(f, f_ref))
            worst["accelerations"] = max(worst["accelerations"], _rel(b.accelerations(0.0, q, u, p), ud_ref))
            worst["inverse_dynamics"] = max(worst["inverse_dynamics"],
                                            _rel(b.inverse_dynamics(0.0, q, u, ud_test, p), tau_ref))
    assert all(v <= TOL for v in worst.values()), f"{name}: relative differences from Pinocchio {worst}"


def test_batched_accelerations_agree_with_pinocchio():
    b = _backend("panda")
    pm = ra.pinocchio_model("panda")
    pd = pm.createData()
    rng = np.random.default_rng(7)
    Q, U = map(np.array, zip(*[ra.random_state("panda", rng) for _ in range(50)]))
    A = b.accelerations(np.zeros(50), Q, U, {"g": 9.81})
    ref = np.array([pin.aba(pm, pd, q, u, np.zeros(7)) for q, u in zip(Q, U)])
    assert _rel(A, ref) <= TOL
