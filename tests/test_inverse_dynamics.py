"""``dm.inverse_dynamics(t, q, u, u_dot, p)`` for any model, on both backends: against the pendulum's
closed form, against a second derivation in which every joint is prescribed (its ``joint_forces``), and
consistent with ``accelerations`` (the forward dynamics) on free bases and prescribed-motion models.
Pinocchio's RNEA is the reference on real arms in ``test_against_pinocchio.py``."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from compiled_models import compiled, derived
from mfm_sym import derive, models, t
from mfm_sym.codegen.checking import sample_inputs
from mfm_sym.numeric.build import compiler_found

BACKENDS = ["lambdify", pytest.param("c", marks=pytest.mark.skipif(not compiler_found(), reason="no C compiler"))]


def _backend(name, kind):
    return compiled(name) if kind == "c" else derived(name).numeric


@pytest.mark.parametrize("kind", BACKENDS)
def test_pendulum_closed_form(kind):
    b = _backend("planar_pendulum", kind)
    p = {"m": 1.3, "J": 0.2, "l": 0.7, "g": 9.81}
    rng = np.random.default_rng(0)
    for th, thd, thdd in rng.uniform(-3, 3, (10, 3)):
        tau = b.inverse_dynamics(0.0, [th], [thd], [thdd], p)
        expected = (p["J"] + p["m"] * p["l"] ** 2) * thdd + p["m"] * p["g"] * p["l"] * np.sin(th)
        assert tau.shape == (1,)
        assert abs(tau[0] - expected) <= 1e-12 * max(1.0, abs(expected))


@pytest.mark.parametrize("kind", BACKENDS)
@pytest.mark.parametrize("name", ["ship_crane_at_sea", "rigid_body", "heavy_top", "top_with_rail", "planar_free_arm"])
def test_forward_then_inverse_gives_no_extra_force(name, kind):
    b = _backend(name, kind)
    for s in sample_inputs(derived(name), 6, seed=11):
        p = dict(zip(b.parameters, s.p))
        ud = b.accelerations(s.t, s.q, s.u, p)
        tau = b.inverse_dynamics(s.t, s.q, s.u, ud, p)
        M = b.mass_matrix(s.t, s.q, p)
        assert np.max(np.abs(tau)) <= 1e-11 * max(1.0, np.max(np.abs(M)) * np.max(np.abs(ud)))


def _prescribed_double_pendulum():
    """Both joints prescribed: a second derivation whose joint_forces are the inverse dynamics."""
    m = models.double_pendulum()
    m.name = "double_pendulum_prescribed"
    a1, a2, w1, w2 = sp.symbols("a1 a2 w1 w2", real=True)
    m.prescribe("theta1", angle=a1 * sp.sin(w1 * t) + sp.Rational(1, 5))
    m.prescribe("theta2", angle=a2 * sp.cos(w2 * t))
    return derive(m)


@pytest.mark.parametrize("kind", BACKENDS)
def test_against_a_model_with_every_joint_prescribed(kind):
    pres = _prescribed_double_pendulum().numeric
    b = _backend("double_pendulum", kind)
    rng = np.random.default_rng(4)
    for _ in range(8):
        p = {n: float(rng.uniform(0.3, 1.5)) for n in b.parameters}
        pm = dict(p, a1=float(rng.uniform(-1, 1)), a2=float(rng.uniform(-1, 1)), w1=float(rng.uniform(0.5, 3)),
                  w2=float(rng.uniform(0.5, 3)))
        tv = float(rng.uniform(0, 5))
        rows = pres.prescribed(tv, pm)  # (q, q̇, q̈) of theta1, theta2
        tau = b.inverse_dynamics(tv, rows[:, 0], rows[:, 1], rows[:, 2], p)
        ref = pres.joint_forces(tv, [], [], pm)
        np.testing.assert_allclose(tau, [ref["theta1"], ref["theta2"]], rtol=1e-11, atol=1e-12)


@pytest.mark.parametrize("kind", BACKENDS)
def test_modelled_loads_are_not_counted_twice(kind):
    # with motor torques given, inverse dynamics is the force needed on top of them
    b = _backend("two_link_arm", kind)
    p = {"m1": 1.0, "m2": 0.7, "J1": 0.05, "J2": 0.03, "L1": 0.6, "l1": 0.3, "l2": 0.25, "g": 9.81}
    q, u, ud = [0.4, -0.2], [0.3, 0.1], [1.0, -2.0]
    free = b.inverse_dynamics(0.0, q, u, ud, dict(p, tau1=0.0, tau2=0.0))
    driven = b.inverse_dynamics(0.0, q, u, ud, dict(p, tau1=0.5, tau2=-0.25))
    np.testing.assert_allclose(free - driven, [0.5, -0.25], rtol=0, atol=1e-12)
