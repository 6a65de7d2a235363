"""2D models against textbook closed forms: the cart–pendulum (prismatic + revolute, actuator
force) and a free planar body (the planar Free joint) under gravity and a point force."""

import numpy as np
import pytest

from mfm_sym import Free, Model, Prismatic, Revolute, derive

rng = np.random.default_rng(5)


def cart_pendulum() -> Model:
    m = Model("cart_pendulum", dim=2)
    m.add_body("cart", mass="M", inertia="Jc", joint=Prismatic("x", axis=(1, 0)))
    m.add_body("pend", mass="m", inertia="J", parent="cart", joint=Revolute("theta"), cm_offset=(0, "-l"))
    m.set_gravity("g")
    m.add_actuator("cart", "F")
    return m


@pytest.mark.parametrize("k", range(20))
def test_cart_pendulum_closed_form(k):
    dm = derive(cart_pendulum())
    assert dm.speeds == ["x_dot", "theta_dot"]
    p = dict(M=rng.uniform(0.5, 3), Jc=rng.uniform(0.1, 1), m=rng.uniform(0.2, 2), J=rng.uniform(0.01, 0.5),
             l=rng.uniform(0.2, 1.5), g=9.81, F=rng.normal())
    x, th, xd, thd = rng.normal(size=4)
    Mk = dm.mass_matrix(0.0, [x, th], p)
    fk = dm.forcing(0.0, [x, th], [xd, thd], p)
    M, m, J, l, g, F = (p[n] for n in ("M", "m", "J", "l", "g", "F"))
    # (M+m) ẍ + m l cosθ θ̈ − m l sinθ θ̇² = F ;  m l cosθ ẍ + (J + m l²) θ̈ + m g l sinθ = 0
    M_ref = np.array([[M + m, m * l * np.cos(th)], [m * l * np.cos(th), J + m * l**2]])
    f_ref = np.array([F + m * l * np.sin(th) * thd**2, -m * g * l * np.sin(th)])
    assert np.allclose(Mk, M_ref, rtol=1e-12, atol=1e-12)
    assert np.allclose(fk, f_ref, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("k", range(20))
def test_free_planar_body_with_a_point_force(k):
    m = Model("planar_free", dim=2)
    b = m.add_body("plate", mass="m", inertia="J", joint=Free())
    m.set_gravity("g")
    m.add_force("plate", ("F1", "F2"), point=("a", "b"))
    dm = derive(m)
    assert dm.coordinates == ["x1_1", "x1_2", "theta1"] and dm.speeds == ["xdot1_1", "xdot1_2", "omega1"]
    p = dict(m=rng.uniform(0.5, 3), J=rng.uniform(0.1, 1), g=9.81, F1=rng.normal(), F2=rng.normal(),
             a=rng.normal(), b=rng.normal())
    q = rng.normal(size=3)
    u = rng.normal(size=3)
    acc = dm.accelerations(0.0, q, u, p)
    th = q[2]
    # the force's moment about C: r × F with r = R(θ)(a, b) in inertial components
    r = np.array([np.cos(th) * p["a"] - np.sin(th) * p["b"], np.sin(th) * p["a"] + np.cos(th) * p["b"]])
    moment = r[0] * p["F2"] - r[1] * p["F1"]
    expected = [p["F1"] / p["m"], p["F2"] / p["m"] - p["g"], moment / p["J"]]
    assert np.allclose(acc, expected, rtol=1e-12, atol=1e-12)
    assert b.index == 1
