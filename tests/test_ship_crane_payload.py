"""The ship–crane afloat with a payload on the hoist rope (``models.ship_crane_payload``).

* against Pinocchio, built here independently joint by joint (free flyer, RZ, RY, spherical): the
  generalized forces of random accelerations on the free speeds (M*, N* q̇ and the sea loads of
  F*, with the prescribed slewing and luffing) and the joint wrenches of the crane, boom and rope
  (``data.f``) against ``dm.reaction_forces``, at random states and times (≤ 1e-9 relative);
* energy: with the crane and boom held still (φ̇ = 0, A = 0), no damping and GMl = GMt, every load
  has a potential — gravity, the buoyancy Δg − k x3 (½ k x3² − Δ g x3) and the restoring moment
  (−Δ g GM R33, since δR33 = R31 δπ2 − R32 δπ1) — so K + U + V stays constant along a tight run;
* momentum: without gravity and water, the crane and boom motors are internal pairs, so the total
  linear momentum and the angular momentum about the origin stay constant while the boom slews and
  luffs and the payload swings.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mfm_sym import derive, models

from reference import random_rotation
from reference.pinocchio_models import pin

TOL = 1e-9


@lru_cache(maxsize=None)
def _derived():
    return derive(models.ship_crane_payload())


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1.0, float(np.max(np.abs(b)))))


def _random_parameters(rng) -> dict[str, float]:
    p = models.ship_crane_payload_parameters()
    for k in ("h1", "h2", "d1", "d2", "c2", "c3", "b2", "b3"):
        p[k] = rng.uniform(-2.0, 2.0)
    p.update(J41=rng.uniform(20, 80), J42=rng.uniform(20, 80), J43=rng.uniform(20, 80), m4=rng.uniform(5, 80),
             L_rope=rng.uniform(3, 20), phi_rate=rng.uniform(-0.3, 0.3), A=rng.uniform(0, 1.0),
             T_boom=rng.uniform(10, 30))
    return p


def _state(dm, rng, spread=1.0):
    q = np.zeros(len(dm.coordinates))
    q[:3] = rng.uniform(-1, 1, 3) * spread
    q[3:12] = random_rotation(rng).ravel() if spread else np.eye(3).ravel()
    q[12:21] = random_rotation(rng).ravel() if spread else np.eye(3).ravel()
    return q, rng.normal(size=len(dm.speeds)) * 0.3 * spread


# ------------------------------------------------------------------------------------ Pinocchio


def _pinocchio(p):
    """The same four bodies in Pinocchio: joint frames at the joints, inertias with their CM levers."""
    model = pin.Model()
    model.gravity = pin.Motion(np.array([0.0, 0.0, -p["g"], 0.0, 0.0, 0.0]))

    def add(parent, joint, at, mass, lever, J, name):
        jid = model.addJoint(parent, joint, pin.SE3(np.eye(3), np.asarray(at, dtype=float)), name)
        model.appendBodyToJoint(jid, pin.Inertia(mass, np.asarray(lever, dtype=float), np.diag(J)), pin.SE3.Identity())
        return jid

    v = lambda *names: [p[n] for n in names]  # noqa: E731
    ship = add(0, pin.JointModelFreeFlyer(), [0, 0, 0], p["m1"], [0, 0, 0], v("J11", "J12", "J13"), "ship")
    crane = add(ship, pin.JointModelRZ(), v("h1", "h2", "h3"), p["m2"], [0, 0, 0], v("J21", "J22", "J23"), "crane")
    boom = add(crane, pin.JointModelRY(), v("d1", "d2", "d3"), p["m3"], v("c1", "c2", "c3"), v("J31", "J32", "J33"),
               "boom")
    tip = np.array(v("c1", "c2", "c3")) + np.array(v("b1", "b2", "b3"))
    rope = add(boom, pin.JointModelSpherical(), tip, p["m4"], [0, 0, -p["L_rope"]], v("J41", "J42", "J43"), "rope")
    return model, {"crane": crane, "boom": boom, "payload": rope}


@pytest.mark.skipif(pin is None, reason="Pinocchio (PyPI package 'pin') is not installed")
def test_payload_model_and_its_joint_loads_agree_with_pinocchio():
    dm = _derived()
    rng = np.random.default_rng(17)
    worst = {"generalized forces": 0.0, "joint wrenches": 0.0}
    for _ in range(6):
        p = _random_parameters(rng)
        model, joints = _pinocchio(p)
        data = model.createData()
        q, u = _state(dm, rng)
        ud = rng.normal(size=len(u))
        tv = float(rng.uniform(0, 30))
        (phi, phid, phidd), (xi, xid, xidd) = dm.numeric.prescribed(tv, p)
        R, R4, xdot, w = q[3:12].reshape(3, 3), q[12:21].reshape(3, 3), u[:3], u[3:6]
        qp = np.concatenate([q[:3], pin.Quaternion(R).coeffs(), [phi, xi], pin.Quaternion(R4).coeffs()])
        vp = np.concatenate([R.T @ xdot, w, [phid, xid], u[6:9]])
        # ẍ = R (a_lin + ω × Rᵀẋ): Pinocchio's base acceleration is the derivative of Rᵀẋ
        ap = np.concatenate([R.T @ ud[:3] - np.cross(w, R.T @ xdot), ud[3:6], [phidd, xidd], ud[6:9]])
        # the sea loads on the ship, in its frame: buoyancy and heave spring (inertial e3), restoring, damping
        Delta = p["m1"] + p["m2"] + p["m3"] + p["m4"]
        F = np.array([0.0, 0.0, Delta * p["g"] - p["k_heave"] * q[2]])
        M = np.array([-p["hs"] * Delta * p["g"] * p["GMt"] * R[2, 1] - p["c_roll"] * w[0],
                      p["hs"] * Delta * p["g"] * p["GMl"] * R[2, 0] - p["c_pitch"] * w[1], -p["c_yaw"] * w[2]])
        fext = pin.StdVec_Force()
        for k in range(model.njoints):
            fext.append(pin.Force(R.T @ F, M) if k == 1 else pin.Force.Zero())
        tau = pin.rnea(model, data, qp, vp, ap, fext)
        # τ_pin = Tᵀ τ on the base (u = T v with T = diag(R, I)); the joint rows (6, 7) are the motors'
        ours = dm.inverse_dynamics(tv, q, u, ud, p)
        theirs = np.concatenate([R @ tau[:3], tau[3:6], tau[8:11]])
        worst["generalized forces"] = max(worst["generalized forces"], _relative(ours, theirs))
        lam = dm.reaction_forces(tv, q, u, p, u_dot=ud)
        for body, jid in joints.items():
            mine = np.concatenate([lam[body].force, lam[body].moment])
            ref = np.concatenate([data.f[jid].linear, data.f[jid].angular])
            worst["joint wrenches"] = max(worst["joint wrenches"], _relative(mine, ref))
        assert np.allclose([lam["crane"].drive[0], lam["boom"].drive[0]], tau[6:8], rtol=1e-9, atol=1e-6)
    print(f"ship_crane_payload against Pinocchio: worst relative differences {worst}")
    assert max(worst.values()) <= TOL, worst


# ------------------------------------------------------------------------------------ conservation


def _run(dm, p, q0, u0, t_end):
    sol = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0.0, t_end), np.concatenate([q0, u0]), method="DOP853",
                    rtol=1e-11, atol=1e-11, dense_output=False)
    assert sol.success, sol.message
    return sol.t, sol.y.T


def test_energy_is_conserved_with_the_joints_held_and_no_damping():
    dm = _derived()
    GM = 3.0
    p = models.ship_crane_payload_parameters(phi_rate=0.0, A=0.0, c_roll=0.0, c_pitch=0.0, c_yaw=0.0,
                                             GMt=GM, GMl=GM)
    rng = np.random.default_rng(3)
    q0 = np.zeros(len(dm.coordinates))
    c, s = math.cos(0.05), math.sin(0.05)
    q0[3:12] = [1, 0, 0, 0, c, -s, 0, s, c]  # heeled by 0.05 rad
    q0[12:21] = np.array([[math.cos(0.3), 0, math.sin(0.3)], [0, 1, 0], [-math.sin(0.3), 0, math.cos(0.3)]]).ravel()
    u0 = np.concatenate([[0.0, 0.0, 0.1], rng.normal(size=3) * 0.01, [0.1, 0.0, 0.05]])
    T, Y = _run(dm, p, q0, u0, 12.0)
    nq = len(q0)
    Delta = p["m1"] + p["m2"] + p["m3"] + p["m4"]
    K, U = dm.energy(T, Y[:, :nq], Y[:, nq:], p)
    x3, R33 = Y[:, 2], Y[:, 11]
    V = 0.5 * p["k_heave"] * x3**2 - Delta * p["g"] * x3 - Delta * p["g"] * GM * R33
    E = K + U + V
    swing = np.ptp(K)
    assert swing > 1.0  # the payload swings and the ship rolls: energy moves between K and U + V
    R = Y[:, 3:12].reshape(-1, 3, 3)
    assert np.max(np.abs(np.einsum("nji,njk->nik", R, R) - np.eye(3))) < 1e-8
    assert np.max(np.abs(E - E[0])) <= 1e-8 * swing, np.max(np.abs(E - E[0])) / swing


def test_momentum_is_conserved_without_gravity_and_water_while_the_crane_moves():
    dm = _derived()
    p = models.ship_crane_payload_parameters(g=0.0, hs=0.0, k_heave=0.0, c_roll=0.0, c_pitch=0.0, c_yaw=0.0)
    rng = np.random.default_rng(8)
    q0, u0 = _state(dm, rng, spread=1.0)
    T, Y = _run(dm, p, q0, u0 * 0.2, 6.0)
    nq = len(q0)
    L, H = dm.momenta(T, Y[:, :nq], Y[:, nq:], p)
    scale_L = max(1.0, np.max(np.abs(L)))
    scale_H = max(1.0, np.max(np.abs(H)))
    assert np.max(np.abs(L - L[0])) <= 1e-8 * scale_L
    assert np.max(np.abs(H - H[0])) <= 1e-8 * scale_H
    # the boom did slew and luff: the ship's angular velocity changed
    assert np.ptp(Y[:, nq + 3:nq + 6]) > 1e-4


def test_parameters_are_checked_by_name():
    from mfm_sym import ModelError

    with pytest.raises(ModelError, match="unknown parameters \\['rope'\\]"):
        models.ship_crane_payload_parameters(rope=3.0)
    p = models.ship_crane_payload_parameters(m4=100.0)
    assert p["GMt"] < models.ship_crane_payload_parameters()["GMt"]  # a deeper draft, a smaller BM
    assert set(p) == set(_derived().parameters)
