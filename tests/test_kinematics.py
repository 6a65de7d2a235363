"""Kinematics checked against independent computations: Ω = E⁻¹Ė from the chain rule, and
ẋ^(α), ω^(α) against finite differences of E^(α) along a moving state."""

import numpy as np
import pytest
import sympy as sp

from mfm_sym import Model, Prismatic, Revolute, Spherical, derive, models, t
from mfm_sym.kinematics import Kinematics
from mfm_sym.lie import numeric as ln

rng = np.random.default_rng(11)


def tree_model() -> Model:
    """A tree (two branches on one base), a prismatic joint and a time-dependent joint location."""
    m = Model("tree", dim=3)
    m.add_body("base", mass="m0", inertia=("A0", "B0", "C0"), joint=Spherical(location=(0, 0, "z0")),
               cm_offset=("c1", "c2", "c3"))
    m.add_body("arm1", mass="m1", inertia=("A1", "B1", "C1"), parent="base",
               joint=Revolute("a", axis=(0.6, 0.0, 0.8), location=("h1", 0, sp.Symbol("h3") * sp.cos(t))),
               cm_offset=("k1", 0, "k3"))
    m.add_body("arm2", mass="m2", inertia=("A2", "B2", "C2"), parent="base",
               joint=Revolute("b", axis=(0, 1, 0), location=(0, "g2", 0)), cm_offset=(0, 0, "r"))
    m.add_body("slider", mass="m3", inertia=("A3", "B3", "C3"), parent="arm1",
               joint=Prismatic("s", axis=(0, 0.8, 0.6), location=(1, 0, 0)), cm_offset=(0, 0.1, 0))
    return m


CASES = [models.ship_crane(boom_cm_offset=True), tree_model(), models.double_pendulum(), models.chain(3)]


def _state(model, kin):
    """Random parameters, a configuration (with R a real rotation) and velocities."""
    params = {s: rng.uniform(0.5, 2.0) for s in model.parameters}
    conf = {}
    for b in model.bodies:
        if b.R is not None:
            R = ln.exp_so3(rng.normal(size=3))
            conf.update({s: v for s, v in zip(b.R, R.reshape(-1))})
        if b.x is not None:
            conf.update({s: rng.normal() for s in b.x})
        if b.joint.__class__ in (Revolute, Prismatic):
            conf[b.coordinates[0]] = rng.uniform(-2, 2)
    speeds = {u: rng.normal() for u in model.speeds}
    return params, conf, speeds, rng.uniform(0, 3)


def _advance(model, conf, speeds, h):
    """Configuration after time h at constant essential velocities (exact for R: R exp(h ω̃))."""
    new = dict(conf)
    for b in model.bodies:
        if b.R is not None:
            w = np.array([speeds[u] for u in b.speeds[-3:]])
            R = np.array([conf[s] for s in b.R]).reshape(3, 3) @ ln.exp_so3(w * h)
            new.update({s: v for s, v in zip(b.R, R.reshape(-1))})
        if b.x is not None:
            for s, u in zip(b.x, b.speeds[:3]):
                new[s] = conf[s] + h * speeds[u]
        if b.joint.__class__ in (Revolute, Prismatic):
            new[b.coordinates[0]] = conf[b.coordinates[0]] + h * speeds[b.speeds[0]]
    return new


@pytest.mark.parametrize("model", CASES, ids=lambda m: m.name)
def test_velocities_against_finite_differences_of_E(model):
    kin = Kinematics(model)
    syms = [t, *model.coordinates, *model.parameters]
    vsyms = [t, *model.coordinates, *model.speeds, *model.parameters]
    fns = [(sp.lambdify(syms, bk.E, "numpy"), sp.lambdify(vsyms, [bk.Omega, bk.xdot], "numpy")) for bk in kin.bodies]
    for _ in range(20):
        params, conf, speeds, tv = _state(model, kin)
        h = 1e-5
        for bk, (E_fn, V_fn) in zip(kin.bodies, fns):

            def E_at(tt, cc):
                return np.asarray(E_fn(tt, *[cc[s] for s in model.coordinates], *[params[s] for s in model.parameters]), float)

            Ep = E_at(tv + h, _advance(model, conf, speeds, h))
            Em = E_at(tv - h, _advance(model, conf, speeds, -h))
            E0 = E_at(tv, conf)
            d = model.dim
            Edot = (Ep - Em) / (2 * h)
            Omega_fd = ln.frame_connection_inverse(E0) @ Edot if d == 3 else np.linalg.inv(E0) @ Edot
            Omega, xdot = V_fn(tv, *[conf[s] for s in model.coordinates], *[speeds[u] for u in model.speeds],
                               *[params[s] for s in model.parameters])
            Omega, xdot = np.asarray(Omega, float), np.asarray(xdot, float).reshape(-1)
            assert np.allclose(Omega, Omega_fd, rtol=1e-6, atol=1e-6), bk.body.name
            assert np.allclose(xdot, Edot[:d, d], rtol=1e-6, atol=1e-6), bk.body.name


@pytest.mark.parametrize("model", CASES[:2], ids=lambda m: m.name)
def test_Omega_equals_Einv_Edot_by_chain_rule(model):
    """Ω^(α) from the recursion equals E⁻¹Ė with Ė by the chain rule (Ṙ = R ω̃), at random states."""
    kin = Kinematics(model)
    for bk in kin.bodies:
        E = bk.E
        n = E.shape[0] - 1
        R, x = E[:n, :n], E[:n, n]
        Einv = sp.zeros(n + 1, n + 1)
        Einv[:n, :n], Einv[:n, n], Einv[n, n] = R.T, -R.T * x, 1
        direct = Einv * kin.time_derivative(E)
        syms = [t, *model.coordinates, *model.speeds, *model.parameters]
        fn = sp.lambdify(syms, [direct, bk.Omega], "numpy")
        for _ in range(20):
            params, conf, speeds, tv = _state(model, kin)
            a, b = fn(tv, *[conf[s] for s in model.coordinates], *[speeds[u] for u in model.speeds],
                      *[params[s] for s in model.parameters])
            assert np.allclose(np.asarray(a, float), np.asarray(b, float), rtol=1e-10, atol=1e-10)


def test_B_is_linear_map_and_blocks_match_thesis_structure():
    dm = derive(models.ship_crane())
    B = dm.B
    assert B.shape == (18, 8)
    assert sp.expand(B * dm.kinematics.qdot - dm.kinematics.Xdot) == sp.zeros(18, 1)
    # Eq. 33: first block row [I 0 0 0], second [0 I 0 0], ω^(2) row [0, (R^(2/1))ᵀ, e3, 0]
    assert B[0:3, 0:3] == sp.eye(3) and B[0:3, 3:8] == sp.zeros(3, 5)
    assert B[3:6, 3:6] == sp.eye(3)
    phi = dm.model.symbol("phi")
    from mfm_sym.lie.symbolic import rot3
    assert sp.simplify(B[9:12, 3:6] - rot3(phi).T) == sp.zeros(3, 3)
    assert B[9:12, 6] == sp.Matrix([0, 0, 1]) and B[15:18, 7] == sp.Matrix([0, 1, 0])


def test_B_dot_equals_time_derivative_along_motion():
    """[Ḃ]{q̇} from the chain rule matches the finite difference of B{q̇} along the motion."""
    model = models.ship_crane(boom_cm_offset=True)
    kin = Kinematics(model)
    syms = [t, *model.coordinates, *model.speeds, *model.parameters]
    X_fn = sp.lambdify(syms, kin.Xdot, "numpy")
    a_fn = sp.lambdify(syms, kin.Bdot_qdot, "numpy")
    for _ in range(20):
        params, conf, speeds, tv = _state(model, kin)
        h = 1e-5

        def X_at(tt, cc):
            return np.asarray(X_fn(tt, *[cc[s] for s in model.coordinates], *[speeds[u] for u in model.speeds],
                                   *[params[s] for s in model.parameters]), float)

        fd = (X_at(tv + h, _advance(model, conf, speeds, h)) - X_at(tv - h, _advance(model, conf, speeds, -h))) / (2 * h)
        a = np.asarray(a_fn(tv, *[conf[s] for s in model.coordinates], *[speeds[u] for u in model.speeds],
                            *[params[s] for s in model.parameters]), float)
        assert np.allclose(a, fd, rtol=1e-6, atol=1e-6)
