"""Modes of the linearisation (mfm_sym.linearization.modal_analysis, normal_modes).

References, each written here without mfm_sym:
* the double pendulum of two equal point masses on equal rods, ω² = (g/l)(2 ∓ √2), modes
  (1, ±√2) in absolute angles (the textbook closed form), and upside down, ω² = −(g/l)(2 ∓ √2);
* the compound double pendulum with any masses, lengths and inertias: M and K of Lagrange's
  equations from sympy.physics.mechanics (LagrangesMethod), the 2×2 problem K φ = ω² M φ;
* the ship afloat with the crane and boom held: with the boom's centre of mass on the slew axis
  the roll, pitch, heave and yaw decouple and are single-degree-of-freedom oscillators,
  I λ² + c λ + Δ g GM = 0 about the common centre of mass, heave ω² = ρ g L B / Δ from the hull's
  waterplane; for the boom at any slew angle, Kane's equations (sympy.physics.mechanics) of ship,
  crane and boom as three bodies fixed together, differentiated by central differences at the
  same state.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp
import sympy.physics.mechanics as me

from mfm_sym import derive, models
from mfm_sym.hydrostatics import RHO_SEA
from mfm_sym.linearization import modal_analysis, normal_modes
from mfm_sym.model import ModelError
from mfm_sym.thesis.parameters import THESIS


@lru_cache(maxsize=None)
def _double_pendulum():
    return derive(models.double_pendulum())


def _point_masses(m: float, l: float, g: float = 9.81) -> dict:
    return {"m1": m, "m2": m, "J1": 0.0, "J2": 0.0, "l1": l, "L1": l, "l2": l, "g": g}


def _relative(absolute):
    """(θ1, θ2 − θ1): absolute link angles to the model's relative elbow angle."""
    return np.array([absolute[0], absolute[1] - absolute[0]])


def _parallel(a, b) -> float:
    """|⟨a, b⟩| / (|a| |b|): 1 for vectors along the same line (complex allowed)."""
    a, b = np.asarray(a, dtype=complex), np.asarray(b, dtype=complex)
    return float(abs(np.vdot(a, b)) / (np.linalg.norm(a) * np.linalg.norm(b)))


# ------------------------------------------------------------------------------ double pendulum


@pytest.mark.parametrize("m, l", [(1.0, 1.0), (2.7, 0.35)])
def test_double_pendulum_equal_point_masses_closed_form(m, l):
    dm, g = _double_pendulum(), 9.81
    nm = normal_modes(dm, [0.0, 0.0], _point_masses(m, l, g))
    expected = (g / l) * np.array([2 - math.sqrt(2), 2 + math.sqrt(2)])
    assert np.allclose(nm.omega_squared, expected, rtol=1e-12)
    assert np.allclose(nm.frequencies, np.sqrt(expected), rtol=1e-12)
    # slow mode: both links swing the same way, the lower one √2 times as far; fast: opposite
    for k, sign in ((0, 1.0), (1, -1.0)):
        assert _parallel(nm.shapes[:, k], _relative([1.0, sign * math.sqrt(2)])) == pytest.approx(1, abs=1e-12)
    assert nm.residual == 0.0
    assert np.allclose(nm.C, 0)
    # the state-space eigenvalues are ±iω, with the same shapes
    ma = modal_analysis(dm, [0.0, 0.0], _point_masses(m, l, g))
    assert [mo.natural_frequency for mo in ma.modes] == pytest.approx(np.sqrt(expected), rel=1e-10)
    assert all(abs(mo.damping_ratio) < 1e-10 for mo in ma.modes)
    assert ma.aperiodic == []
    for k, mo in enumerate(ma.modes):
        assert _parallel(list(mo.shape.values()), nm.shapes[:, k]) == pytest.approx(1, abs=1e-10)
    assert ma.mode_of("theta1") is ma.modes[0]           # θ1 leads the slow mode


def test_double_pendulum_upside_down_is_unstable():
    dm, g, l = _double_pendulum(), 9.81, 0.8
    nm = normal_modes(dm, [math.pi, 0.0], _point_masses(1.0, l, g))
    assert np.allclose(nm.omega_squared, -(g / l) * np.array([2 + math.sqrt(2), 2 - math.sqrt(2)]), rtol=1e-10)
    assert np.isnan(nm.frequencies).all()
    ma = modal_analysis(dm, [math.pi, 0.0], _point_masses(1.0, l, g))
    assert ma.modes == []
    growth = sorted(mo.eigenvalue.real for mo in ma.aperiodic)
    assert growth[-1] == pytest.approx(math.sqrt((g / l) * (2 + math.sqrt(2))), rel=1e-10)
    assert growth[0] == pytest.approx(-growth[-1], rel=1e-10)


@lru_cache(maxsize=None)
def _lagrange_double_pendulum():
    """M(q) and the forcing of Lagrange's equations (sympy.physics.mechanics), θ2 relative to link 1."""
    th1, th2 = me.dynamicsymbols("th1 th2")
    m1, m2, J1, J2, l1, L1, l2, g = sp.symbols("m1 m2 J1 J2 l1 L1 l2 g", positive=True)
    N = me.ReferenceFrame("N")
    A = N.orientnew("A", "Axis", [th1, N.z])
    B = A.orientnew("B", "Axis", [th2, A.z])
    O = me.Point("O")
    O.set_vel(N, 0)
    P1 = O.locatenew("P1", -l1 * A.y)
    K = O.locatenew("K", -L1 * A.y)
    P2 = K.locatenew("P2", -l2 * B.y)
    P1.v2pt_theory(O, N, A)
    K.v2pt_theory(O, N, A)
    P2.v2pt_theory(K, N, B)
    link1 = me.RigidBody("link1", P1, A, m1, (me.inertia(A, 0, 0, J1), P1))
    link2 = me.RigidBody("link2", P2, B, m2, (me.inertia(B, 0, 0, J2), P2))
    link1.potential_energy = m1 * g * P1.pos_from(O).dot(N.y)
    link2.potential_energy = m2 * g * P2.pos_from(O).dot(N.y)
    lm = me.LagrangesMethod(me.Lagrangian(N, link1, link2), [th1, th2])
    lm.form_lagranges_equations()
    q, qd = [th1, th2], [th1.diff(), th2.diff()]
    rest = {**{s: 0 for s in qd}, **{s: 0 for s in q}}
    Mq = lm.mass_matrix.subs(rest)
    Kq = -lm.forcing.jacobian(q).subs(rest)
    args = (m1, m2, J1, J2, l1, L1, l2, g)
    return sp.lambdify(args, Mq), sp.lambdify(args, Kq), [s.name for s in args]


def test_double_pendulum_general_against_lagrange():
    dm = _double_pendulum()
    Mf, Kf, names = _lagrange_double_pendulum()
    rng = np.random.default_rng(5)
    for _ in range(4):
        p = dict(zip(names, [rng.uniform(0.3, 3.0), rng.uniform(0.3, 3.0), rng.uniform(0.0, 0.4),
                             rng.uniform(0.0, 0.4), rng.uniform(0.1, 1.0), rng.uniform(0.5, 1.5),
                             rng.uniform(0.1, 1.0), 9.81]))
        M = np.array(Mf(*p.values()), dtype=float)
        K = np.array(Kf(*p.values()), dtype=float)
        w2, V = np.linalg.eig(np.linalg.solve(M, K))
        order = np.argsort(w2.real)
        nm = normal_modes(dm, [0.0, 0.0], p)
        assert np.allclose(nm.M, M, rtol=1e-12, atol=1e-12)
        assert np.allclose(nm.K, K, rtol=1e-10, atol=1e-12)
        assert np.allclose(nm.omega_squared, w2.real[order], rtol=1e-10)
        for k, j in enumerate(order):
            assert _parallel(nm.shapes[:, k], V[:, j].real) == pytest.approx(1, abs=1e-10)
        ma = modal_analysis(dm, [0.0, 0.0], p)
        assert [mo.natural_frequency ** 2 for mo in ma.modes] == pytest.approx(w2.real[order], rel=1e-10)


def test_mode_of_refuses_an_unknown_coordinate():
    ma = modal_analysis(_double_pendulum(), [0.0, 0.0], _point_masses(1.0, 1.0))
    with pytest.raises(ModelError, match="unknown coordinate 'theta3'.*theta1, theta2"):
        ma.mode_of("theta3")


# ------------------------------------------------------------------------------ the ship afloat


def _ship():
    from mfm_sym.thesis.roll_mode import derived_actuated_at_sea

    return derived_actuated_at_sea()


def _held(p: dict, phi: float, xi: float = 0.0):
    """Equilibrium with the crane at φ and the boom at ξ held (holding torques solved for)."""
    dm = _ship()
    q0 = np.array(dm.numeric.initial_configuration(), dtype=float)
    q0[dm.coordinates.index("phi")], q0[dm.coordinates.index("xi")] = phi, xi
    return dm.equilibrium(p, q0=q0, fixed=["phi", "xi"], solve_inputs=["Mc", "Mb"], unbalanced=["omega1_3"])


def _ship_modes(p: dict, phi: float, xi: float = 0.0):
    eq = _held(p, phi, xi)
    return eq, modal_analysis(_ship(), eq.q, p, inputs=eq.inputs, locked=["phi", "xi"])


def _rz(a):
    return np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])


def _one_dof_roots(inertia, c, k):
    """The root with Im > 0 of inertia λ² + c λ + k = 0."""
    return complex((-c + np.sqrt(complex(c * c - 4 * inertia * k))) / (2 * inertia))


@pytest.mark.parametrize("phi", [0.0, math.pi / 2])
def test_ship_symmetric_crane_uncoupled_limits(phi):
    """Boom's centre of mass on the slew axis (c = 0), crane ahead or abeam: no products of inertia,
    the common centre of mass above the ship's, so roll, pitch, heave and yaw are independent."""
    dm = _ship()
    p = dict(dm.default_parameters)
    p.update(c1=0.0, c2=0.0, c3=0.0)
    eq, ma = _ship_modes(p, phi)
    g, Delta = p["g"], p["m1"] + p["m2"] + p["m3"]
    z = [0.0, p["h3"], p["h3"] + p["d3"]]                          # heights above the ship's CM
    m = [p["m1"], p["m2"], p["m3"]]
    zG = sum(mi * zi for mi, zi in zip(m, z)) / Delta
    spread = sum(mi * (zi - zG) ** 2 for mi, zi in zip(m, z))
    boom = _rz(phi) @ np.diag([p["J31"], p["J32"], p["J33"]]) @ _rz(phi).T
    I_roll = p["J11"] + p["J21"] + boom[0, 0] + spread
    I_pitch = p["J12"] + p["J22"] + boom[1, 1] + spread
    I_yaw = p["J13"] + p["J23"] + boom[2, 2]
    GM_t = p["GMt"] - (m[1] * z[1] + m[2] * z[2]) / Delta
    GM_l = p["GMl"] - (m[1] * z[1] + m[2] * z[2]) / Delta
    L, B = THESIS["ship_length"].value, THESIS["ship_width"].value
    roll = _one_dof_roots(I_roll, p["c_roll"], Delta * g * GM_t)
    pitch = _one_dof_roots(I_pitch, p["c_pitch"], Delta * g * GM_l)
    heave = 1j * math.sqrt(RHO_SEA * g * L * B / Delta)
    assert eq.residual < 1e-9
    assert [mo.natural_frequency for mo in ma.modes] == pytest.approx(sorted(abs(x) for x in (roll, pitch, heave)),
                                                                      rel=1e-10)
    # shapes: the common centre of mass stays put, so roll carries sway δx2 = zG δθ1 with it and
    # pitch surge δx1 = −zG δθ2 (zG < 1 m: the rotation is the largest component); heave alone
    tangent = ["x1_1", "x1_2", "x1_3", "dtheta1_1", "dtheta1_2", "dtheta1_3"]
    for name, lam, shape in (("dtheta1_1", roll, {"x1_2": zG, "dtheta1_1": 1.0}),
                             ("dtheta1_2", pitch, {"x1_1": -zG, "dtheta1_2": 1.0}),
                             ("x1_3", heave, {"x1_3": 1.0})):
        mo = ma.mode_of(name)
        assert mo.eigenvalue.real == pytest.approx(lam.real, rel=1e-9, abs=1e-12)
        assert mo.eigenvalue.imag == pytest.approx(lam.imag, rel=1e-10)
        assert np.allclose([mo.shape[n] for n in tangent], [shape.get(n, 0.0) for n in tangent], atol=1e-9)
    # yaw: no restoring, the decay −c_yaw/I_yaw; surge, sway and heading neutral (λ = 0)
    real = sorted(mo.eigenvalue.real for mo in ma.aperiodic)
    assert real[0] == pytest.approx(-p["c_yaw"] / I_yaw, rel=1e-10)
    assert np.allclose(real[1:], 0, atol=1e-9)
    assert len(real) == 6


@lru_cache(maxsize=None)
def _kane_ship(phi: float, xi: float):
    """Kane's equations of ship, crane and boom fixed together at (φ, ξ) (sympy.physics.mechanics):
    coordinates x of the ship's CM and body-fixed 1-2-3 angles, speeds ẋ (inertial) and ω (ship axes);
    returns numeric functions of y = (x, angles, ẋ, ω): the rhs ẏ, the generalized forces (Kane's
    forcing) and the rotation matrix of the angles."""
    p = _ship().default_parameters
    q = me.dynamicsymbols("x1 x2 x3 e1 e2 e3")
    u = me.dynamicsymbols("v1 v2 v3 w1 w2 w3")
    N = me.ReferenceFrame("N")
    S = N.orientnew("S", "Body", q[3:], "123")
    euler_rates = S.ang_vel_in(N)                       # ω in terms of the angle rates, ship axes
    S.set_ang_vel(N, u[3] * S.x + u[4] * S.y + u[5] * S.z)
    C = S.orientnew("C", "Axis", [phi, S.z])
    Bm = C.orientnew("Bm", "Axis", [xi, C.y])
    for F in (C, Bm):
        F.set_ang_vel(N, u[3] * S.x + u[4] * S.y + u[5] * S.z)
    O = me.Point("O")
    O.set_vel(N, 0)
    G1 = O.locatenew("G1", q[0] * N.x + q[1] * N.y + q[2] * N.z)
    G1.set_vel(N, u[0] * N.x + u[1] * N.y + u[2] * N.z)
    G2 = G1.locatenew("G2", p["h1"] * S.x + p["h2"] * S.y + p["h3"] * S.z)
    hinge = G2.locatenew("H", p["d1"] * C.x + p["d2"] * C.y + p["d3"] * C.z)
    G3 = hinge.locatenew("G3", p["c1"] * Bm.x + p["c2"] * Bm.y + p["c3"] * Bm.z)
    for P in (G2, G3):
        P.v2pt_theory(G1, N, S)
    bodies = [me.RigidBody("ship", G1, S, p["m1"], (me.inertia(S, p["J11"], p["J12"], p["J13"]), G1)),
              me.RigidBody("crane", G2, C, p["m2"], (me.inertia(C, p["J21"], p["J22"], p["J23"]), G2)),
              me.RigidBody("boom", G3, Bm, p["m3"], (me.inertia(Bm, p["J31"], p["J32"], p["J33"]), G3))]
    g, Delta = p["g"], p["m1"] + p["m2"] + p["m3"]
    R = N.dcm(S)                                        # ship → inertial components
    n_ship = [R[2, 0], R[2, 1]]                          # (R^(1))ᵀ e3, the vertical in ship axes
    loads = [(P, -b.mass * g * N.z) for P, b in zip((G1, G2, G3), bodies)]
    loads.append((G1, (Delta * g - p["k_heave"] * q[2]) * N.z))
    loads.append((S, -Delta * g * p["GMt"] * n_ship[1] * S.x + Delta * g * p["GMl"] * n_ship[0] * S.y
                  - p["c_roll"] * u[3] * S.x - p["c_pitch"] * u[4] * S.y - p["c_yaw"] * u[5] * S.z))
    omega_S = S.ang_vel_in(N)
    kd = [u[i] - q[i].diff() for i in range(3)]
    kd += [(omega_S - euler_rates).dot(e) for e in (S.x, S.y, S.z)]
    km = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=kd)
    km.kanes_equations(bodies, loads)
    qd = [s.diff() for s in q]
    kin = sp.solve(kd, qd, dict=True)[0]
    M = sp.lambdify([q, u], km.mass_matrix, "numpy")
    f = sp.lambdify([q, u], km.forcing, "numpy")
    qdot = sp.lambdify([q, u], [kin[s] for s in qd], "numpy")
    rot = sp.lambdify([q], R, "numpy")

    def rhs(y):
        qq, uu = list(y[:6]), list(y[6:])
        acc = np.linalg.solve(np.array(M(qq, uu), dtype=float), np.array(f(qq, uu), dtype=float).reshape(-1))
        return np.concatenate([np.array(qdot(qq, uu), dtype=float).reshape(-1), acc])

    def forcing(y):
        return np.array(f(list(y[:6]), list(y[6:])), dtype=float).reshape(-1)

    return rhs, forcing, rot


def _angles_123(R):
    """Body-fixed 1-2-3 angles of R = R1(e1) R2(e2) R3(e3) (ship → inertial)."""
    e2 = math.asin(max(-1.0, min(1.0, R[0, 2])))
    return math.atan2(-R[1, 2], R[2, 2]), e2, math.atan2(-R[0, 1], R[0, 0])


@pytest.mark.parametrize("phi, xi", [(0.0, 0.0), (math.pi / 2, 0.0), (0.7, -0.4)])
def test_ship_coupled_modes_against_kane(phi, xi):
    dm = _ship()
    p = dict(dm.default_parameters)
    eq, ma = _ship_modes(p, phi, xi)
    names = dm.coordinates
    R = eq.q[names.index("R1_11"):names.index("R1_11") + 9].reshape(3, 3)
    x = eq.q[[names.index(f"x1_{i}") for i in (1, 2, 3)]]
    rhs, forcing, rot = _kane_ship(phi, xi)
    y0 = np.concatenate([x, _angles_123(R), np.zeros(6)])
    assert np.allclose(rot(list(y0[:6])), R, atol=1e-12)
    # the same static state in Kane's equations: heave, roll and pitch balanced (yaw is left free)
    F = forcing(y0)
    assert np.max(np.abs(F[[2, 3, 4]])) < 1e-9 * np.max(np.abs(F)) + 1e-6
    h = 1e-6
    A = np.column_stack([(rhs(y0 + h * e) - rhs(y0 - h * e)) / (2 * h) for e in np.eye(12)])
    lam = np.linalg.eigvals(A)
    osc = sorted((l for l in lam if l.imag > 1e-3), key=abs)
    assert len(osc) == len(ma.modes) == 3
    for mo, l in zip(ma.modes, osc):
        assert mo.natural_frequency == pytest.approx(abs(l), rel=1e-6)
        assert mo.damping_ratio == pytest.approx(-l.real / abs(l), rel=1e-5, abs=1e-7)
    # mode shapes: Kane's (δx, δangles) mapped to the tangent coordinates δθ = (∂ė/∂ω)⁻¹ δe
    T = np.eye(6)
    T[3:, 3:] = np.linalg.inv(A[3:6, 9:12])
    w, V = np.linalg.eig(A)
    for mo in ma.modes:
        k = int(np.argmin(np.abs(w - mo.eigenvalue)))
        assert _parallel(T @ V[:6, k], list(mo.shape.values())) == pytest.approx(1, abs=1e-5)
    decay = min(l.real for l in lam if abs(l.imag) < 1e-3)
    assert min(mo.eigenvalue.real for mo in ma.aperiodic) == pytest.approx(decay, rel=1e-5)


def test_ship_undamped_normal_modes_match_the_state_space_modes():
    """Boom's centre of mass on the slew axis (upright, K symmetric) and the damping off:
    K φ = ω² M* φ and the eigenvalues ±iω of A agree; C is the damping left out."""
    dm = _ship()
    p = dict(dm.default_parameters, c1=0.0, c2=0.0, c3=0.0)
    eq = _held(p, 0.3)
    nm = normal_modes(dm, eq.q, p, inputs=eq.inputs, locked=["phi", "xi"])
    assert np.allclose(np.diag(nm.C)[3:6], [p["c_roll"], p["c_pitch"], p["c_yaw"]], rtol=1e-12)
    assert np.allclose(nm.M, nm.M.T) and np.allclose(nm.K, nm.K.T)
    undamped = dict(p, c_roll=0.0, c_pitch=0.0, c_yaw=0.0)
    ma = modal_analysis(dm, eq.q, undamped, inputs=eq.inputs, locked=["phi", "xi"])
    positive = nm.omega_squared[nm.omega_squared > 1e-6]
    assert len(positive) == 3 and np.allclose(nm.omega_squared[:3], 0, atol=1e-9)   # surge, sway, yaw
    assert np.sqrt(positive) == pytest.approx([mo.natural_frequency for mo in ma.modes], rel=1e-9)
    assert all(abs(mo.damping_ratio) < 1e-9 for mo in ma.modes)
    for k, mo in zip(range(3, 6), ma.modes):
        assert _parallel(nm.shapes[:, k], list(mo.shape.values())) == pytest.approx(1, abs=1e-9)


def test_normal_modes_refuses_an_asymmetric_stiffness():
    """The trimmed ship (boom ahead): its righting moments, written in ship axes with GMt ≠ GMl, are
    not the gradient of a potential, so K is not symmetric; normal_modes says where."""
    dm = _ship()
    p = dict(dm.default_parameters)
    eq = _held(p, 0.0)
    with pytest.raises(ModelError, match=r"K is not symmetric \(K\[dtheta1_\d, dtheta1_\d\].*use modal_analysis"):
        normal_modes(dm, eq.q, p, inputs=eq.inputs, locked=["phi", "xi"])
