"""Joint reaction forces (``dm.reaction_forces``, :mod:`mfm_sym.reactions`) against independent results.

* the compound pendulum's pivot force against its closed form (tangential m g sin θ · J/(J + m l²),
  radial m l θ̇² + m g cos θ, body components), at random states and parameters;
* an undriven joint transmits no load along its free directions, a motor's joint exactly the motor's
  torque, and a prescribed joint the torque ``joint_forces`` gives from the rows of Eq. 61;
* URDF robots (UR5, Panda, a cart with prismatic joints on oblique axes, fixed and floating) against
  Pinocchio's joint wrenches: ``rnea`` then ``data.f[i]``, the spatial force from the parent on body
  i in the joint frame at the joint origin, at random states and accelerations (≤ 1e-9 relative).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from mfm_sym import Model, ModelError, derive, models
from mfm_sym.importers.urdf import urdf_name
from mfm_sym.models import default_parameters
from mfm_sym.numeric.interface import StateError

from reference import random_rotation
from reference.pinocchio_models import CART, PinocchioRobot, needs_pin, pin, random_urdf_state, robot_file

TOL = 1e-9


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1.0, float(np.max(np.abs(b)))))


# ------------------------------------------------------------------------------------ hand calculations


def test_compound_pendulum_pivot_force_closed_form():
    """Pivot at O, CM at −l e2 of the link frame: e1 is tangential, e2 points from C to O. Newton's law
    along the two body axes with θ̈ = −m g l sin θ / (J + m l²) gives the pivot force on the link."""
    dm = derive(models.planar_pendulum())
    rng = np.random.default_rng(5)
    for _ in range(10):
        m, J, l, g = rng.uniform(0.5, 3.0), rng.uniform(0.0, 0.5), rng.uniform(0.2, 2.0), rng.uniform(1.0, 12.0)
        th, w = rng.uniform(-3.0, 3.0), rng.normal()
        lam = dm.reaction_forces(0.0, [th], [w], {"m": m, "J": J, "l": l, "g": g})["bob"]
        tangential = m * g * math.sin(th) * J / (J + m * l * l)
        radial = m * l * w * w + m * g * math.cos(th)
        assert _relative(lam.force, [tangential, radial]) <= 1e-12
        c, s = math.cos(th), math.sin(th)
        assert _relative(lam.force_inertial, [c * tangential - s * radial, s * tangential + c * radial]) <= 1e-12
        assert abs(lam.moment[0]) <= 1e-12 * m * g * l and lam.drive.shape == (1,)
        # about the CM (at −l e2 from the pivot) the pivot force turns the link: J θ̈ (Euler)
        assert abs(lam.moment_about([0.0, -l])[0] + J * m * g * l * s / (J + m * l * l)) <= 1e-12 * m * g * l


def test_simple_pendulum_rope_tension_at_the_bottom():
    """A point mass (J = 0) swinging through the bottom at speed v: the rope pulls m g + m v²/l."""
    dm = derive(models.planar_pendulum())
    m, l, g, v = 3.0, 2.0, 9.81, 4.0
    lam = dm.reaction_forces(0.0, [0.0], [v / l], {"m": m, "J": 0.0, "l": l, "g": g})["bob"]
    assert np.allclose(lam.force_inertial, [0.0, m * g + m * v * v / l], rtol=1e-13, atol=1e-12)


def test_drives_are_zero_the_motor_torques_or_the_prescribed_torques():
    dm = derive(models.two_link_arm())
    p = default_parameters("two_link_arm") | {"tau1": 0.7, "tau2": -1.9}
    rng = np.random.default_rng(1)
    Q, U = rng.uniform(-3, 3, (5, 2)), rng.normal(size=(5, 2))
    lam = dm.reaction_forces(0.0, Q, U, p)
    assert np.allclose(lam["link1"].drive[:, 0], 0.7, rtol=1e-12) and np.allclose(lam["link2"].drive[:, 0], -1.9)
    free = dm.reaction_forces(0.0, Q, U, p | {"tau1": 0.0, "tau2": 0.0})
    assert np.max(np.abs(free["link1"].drive)) <= 1e-12 and np.max(np.abs(free["link2"].drive)) <= 1e-12
    # the ball of the heavy top transmits no moment
    top = derive(models.heavy_top())
    R = random_rotation(rng)
    ball = top.reaction_forces(0.0, R.ravel(), [0.3, -0.2, 25.0], default_parameters("heavy_top"))["top"]
    assert ball.joint == "spherical" and np.max(np.abs(ball.drive)) <= 1e-12 and np.allclose(ball.moment, 0, atol=1e-12)
    # prescribed joints: the torques of the rows of Eq. 61 (joint_forces)
    sea = derive(models.ship_crane_at_sea())
    ps = default_parameters("ship_crane_at_sea")
    q = np.zeros(len(sea.coordinates))
    q[3:12] = random_rotation(rng, 0.3).ravel()
    u = rng.normal(size=len(sea.speeds)) * 0.1
    for tv in (0.3, 4.1):
        lam = sea.reaction_forces(tv, q, u, ps)
        tau = sea.joint_forces(tv, q, u, ps)
        assert list(lam) == ["crane", "boom"]  # the free ship has no joint
        assert _relative([lam["crane"].drive[0], lam["boom"].drive[0]], [tau["phi"], tau["xi"]]) <= TOL


def test_symbolic_pivot_force_of_the_pendulum():
    """The expressions are sympy: with θ̈ from Eq. 61 the tangential force is m g sin θ · J/(J + m l²)."""
    from mfm_sym.reactions import reaction_expressions

    dm = derive(models.planar_pendulum())
    (e,) = reaction_expressions(dm)
    th, w, tdd, m, J, l, g = sp.symbols("theta theta_dot theta_ddot m J l g", real=True)
    f_body = e.R.T * e.force
    tdd_eom = sp.solve(sp.Eq((dm.M_star * sp.Matrix([tdd]))[0] + dm.N_star_qdot[0], dm.F_star[0]), tdd)[0]
    assert sp.simplify(f_body[0].subs(tdd, tdd_eom) - m * g * sp.sin(th) * J / (J + m * l**2)) == 0
    assert sp.simplify(f_body[1] - (m * l * w**2 + m * g * sp.cos(th))) == 0


def test_bad_input_is_named():
    dm = derive(models.double_pendulum())
    p = default_parameters("double_pendulum")
    with pytest.raises(ModelError, match="different numbers of states"):
        dm.reaction_forces(np.zeros(3), np.zeros((2, 2)), np.zeros(2), p)
    with pytest.raises(StateError, match=r"u_dot\[theta1_dot\] = nan is not finite"):
        dm.reaction_forces(0.0, [0.1, 0.2], [0.0, 0.0], p, u_dot=[np.nan, 0.0])
    with pytest.raises(StateError, match=r"q needs 2 values \(theta1, theta2\) per state"):
        dm.reaction_forces(0.0, [0.1, 0.2, 0.3, 0.4], [0.0, 0.0], p)  # not read as two states
    with pytest.raises(StateError, match=r"u_dot needs 2 values"):
        dm.reaction_forces(0.0, [0.1, 0.2], [0.0, 0.0], p, u_dot=[1.0])
    with pytest.raises(Exception, match="missing parameter values for g"):
        dm.reaction_forces(0.0, [0.1, 0.2], [0.0, 0.0], {k: v for k, v in p.items() if k != "g"})


# ------------------------------------------------------------------------------------ Pinocchio

ROBOTS = {
    # name: (file in example-robot-data or None for CART, floating base, locked joints)
    "ur5": ("ur_description/urdf/ur5_robot.urdf", False, ()),
    "panda": ("panda_description/urdf/panda.urdf", False, ("panda_finger_joint1", "panda_finger_joint2")),
    "cart": (None, False, ()),
    "cart_floating": (None, True, ()),
}


@lru_cache(maxsize=None)
def _robot(name: str, folder: str):
    rel, floating, locked = ROBOTS[name]
    if rel is None:
        path = f"{folder}/cart.urdf"
        with open(path, "w") as fh:
            fh.write(CART)
    else:
        path = robot_file(rel)
    return derive(Model.from_urdf(path, floating_base=floating, locked=locked)), PinocchioRobot(path, floating, locked)


@needs_pin
@pytest.mark.parametrize("name", list(ROBOTS))
def test_joint_wrenches_agree_with_pinocchio(name, tmp_path_factory):
    dm, ref = _robot(name, str(tmp_path_factory.mktemp(name)))
    pm, pd = ref.model, ref.data
    joint_of = {urdf_name(pm.names[k]): k for k in range(1, pm.njoints)}
    names = {c: pm.names[k] for c, k in joint_of.items() if c in dm.coordinates}
    bodies = {b.name: joint_of[b.coordinates[0].name] for b in dm.model.bodies if b.coordinates[0].name in joint_of}
    assert len(bodies) == len(dm.model.bodies) - (1 if ref.floating_base else 0)
    c_root = np.array(getattr(dm.model, "urdf_root_offset", sp.zeros(3, 1)), dtype=float).ravel()
    p = dm.default_parameters
    rng = np.random.default_rng(31)
    worst = 0.0
    for _ in range(8):
        q, u, ud = random_urdf_state(dm, rng)
        qp, v, T, P = ref.state(dm.coordinates, dm.speeds, q, u, names, c_root)
        a_u = np.linalg.solve(T, ud - ref.Tdot(T, u) @ (P @ v))  # Pinocchio's acceleration for our u̇
        pin.rnea(pm, pd, qp, v, P.T @ a_u)
        lam = dm.reaction_forces(0.0, q, u, p, u_dot=ud)
        for body, jid in bodies.items():
            ours = np.concatenate([lam[body].force, lam[body].moment])
            theirs = np.concatenate([pd.f[jid].linear, pd.f[jid].angular])
            worst = max(worst, _relative(ours, theirs))
    print(f"{name}: worst relative difference of the joint wrenches from Pinocchio's: {worst:.1e}")
    assert worst <= TOL


def test_symbolic_and_numeric_reactions_agree_in_space():
    """reaction_expressions (the sums done in sympy) and reaction_forces (done in numpy) on a chain."""
    from mfm_sym.reactions import reaction_expressions
    from mfm_sym.derivation import _acceleration

    dm = derive(models.chain(3))
    p = default_parameters("chain3")
    exprs = reaction_expressions(dm)
    m = dm.model
    args = [*m.coordinates, *m.speeds, *[_acceleration(u) for u in m.speeds], *m.parameters]
    f = sp.lambdify(args, [[*e.force, *e.moment] for e in exprs], modules="math")
    rng = np.random.default_rng(9)
    for _ in range(4):
        q, u, ud = rng.uniform(-3, 3, 3), rng.normal(size=3), rng.normal(size=3)
        ref = f(*q, *u, *ud, *(p[s.name] for s in m.parameters))
        lam = dm.reaction_forces(0.0, q, u, p, u_dot=ud)
        for e, r in zip(exprs, ref):
            assert _relative(np.concatenate([lam[e.body].force_inertial, lam[e.body].moment]), r) <= 1e-12


def test_slew_bearing_at_rest_carries_the_weights_and_their_moment():
    """Ship upright and still, crane and boom held (φ̇ = 0, A = 0): the crane joint carries the weight
    (m2 + m3) g and the moment of the boom's weight at r = d + c from it, n = m3 g (r2, −r1, 0); the
    boom joint carries m3 g and m3 g (c2, −c1, 0) (statics by hand, crane components = inertial)."""
    dm = derive(models.ship_crane_at_sea())
    p = default_parameters("ship_crane_at_sea") | {"phi_rate": 0.0, "A": 0.0, "d1": 0.7, "d2": -0.4, "c2": 0.3}
    q = np.zeros(len(dm.coordinates))
    q[3:12] = np.eye(3).ravel()
    zero = np.zeros(len(dm.speeds))
    lam = dm.reaction_forces(1.3, q, zero, p, u_dot=zero)
    g, m2, m3 = p["g"], p["m2"], p["m3"]
    r1, r2 = p["d1"] + p["c1"], p["d2"] + p["c2"]
    assert np.allclose(lam["crane"].force, [0, 0, (m2 + m3) * g], rtol=0, atol=1e-9)
    assert np.allclose(lam["crane"].moment, [m3 * g * r2, -m3 * g * r1, 0], rtol=0, atol=1e-8)
    assert np.allclose(lam["boom"].force, [0, 0, m3 * g], rtol=0, atol=1e-9)
    assert np.allclose(lam["boom"].moment, [m3 * g * p["c2"], -m3 * g * p["c1"], 0], rtol=0, atol=1e-8)
    # a ring 8 m below the joint point: the force has no arm (vertical), the moment is unchanged
    assert np.allclose(lam["crane"].moment_about([0, 0, -8.0]), lam["crane"].moment, atol=1e-8)
