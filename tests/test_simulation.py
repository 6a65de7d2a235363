"""Simulation: angles, dexp⁻¹, closed forms, invariants, several or no rotation blocks,
prescribed motions, results I/O and bad input."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from mfm_sym import derive, models
from mfm_sym.lie.numeric import dexp_inv_so3, exp_so3, rot1, rot2, rot3
from mfm_sym.model import Free, Model, Revolute, Spherical
from mfm_sym.numeric import ParameterError, SingularMassMatrixError
from mfm_sym.simulation import (
    METHODS,
    InitialStateError,
    SimulationError,
    SimulationResult,
    initial_state,
    load_csv,
    roll_pitch_yaw,
    rotation_from_roll_pitch_yaw,
    simulate,
)
from mfm_sym.simulation.integrators import dexp_inv_body

FIXED = ("rk4", "midpoint", "lie-rk4")


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(models.ready_model(name))


# ------------------------------------------------------------------------------------ angles


def test_roll_pitch_yaw_convention():
    """R = R3(yaw) R2(pitch) R1(roll): yaw turns e1 toward e2, roll turns e2 toward e3."""
    a = 0.3
    assert np.allclose(roll_pitch_yaw(rot3(a)), [0, 0, a])
    assert np.allclose(roll_pitch_yaw(rot2(a)), [0, a, 0])
    assert np.allclose(roll_pitch_yaw(rot1(a)), [a, 0, 0])
    R = rotation_from_roll_pitch_yaw(0.0, 0.0, a)
    assert np.allclose(R @ [1, 0, 0], [np.cos(a), np.sin(a), 0])
    R = rotation_from_roll_pitch_yaw(a, 0.0, 0.0)
    assert np.allclose(R @ [0, 1, 0], [0, np.cos(a), np.sin(a)])


def test_roll_pitch_yaw_round_trip_and_series():
    rng = np.random.default_rng(1)
    angles = np.column_stack([rng.uniform(-np.pi, np.pi, 200), rng.uniform(-1.5, 1.5, 200),
                              rng.uniform(-np.pi, np.pi, 200)])
    Rs = np.array([rot3(y) @ rot2(p) @ rot1(r) for r, p, y in angles])
    back = roll_pitch_yaw(Rs)
    assert back.shape == (200, 3)
    assert np.allclose(back, angles, atol=1e-12)


@pytest.mark.parametrize("pitch", [np.pi / 2, -np.pi / 2])
def test_roll_pitch_yaw_at_gimbal_lock_rebuilds_R(pitch):
    R = rotation_from_roll_pitch_yaw(0.4, pitch, -0.7)
    r, p, y = roll_pitch_yaw(R)
    assert y == 0.0 and abs(p - pitch) < 1e-7
    assert np.allclose(rotation_from_roll_pitch_yaw(r, p, y), R, atol=1e-7)


def test_roll_pitch_yaw_rejects_bad_shape():
    with pytest.raises(ValueError, match="3, 3"):
        roll_pitch_yaw(np.eye(4))


# ------------------------------------------------------------------------------------ dexp⁻¹


@pytest.mark.parametrize("scale", [1e-5, 1e-2, 0.5, 2.0, 3.0])
def test_dexp_inv_body_against_finite_differences(scale):
    """For R(s) = exp(φ̃(s)) with φ̇ = dexp⁻¹_body(φ, ω), Rᵀ dR/ds must be ω̃."""
    rng = np.random.default_rng(int(scale * 1e5))
    phi = rng.normal(size=3)
    phi *= scale / np.linalg.norm(phi)
    w = rng.normal(size=3)
    phidot = dexp_inv_body(phi, w)
    h = 1e-6 * max(1.0, scale)
    dR = (exp_so3(phi + h * phidot) - exp_so3(phi - h * phidot)) / (2 * h)
    W = exp_so3(phi).T @ dR
    assert np.allclose(W, -W.T, atol=1e-8)
    assert np.allclose([W[2, 1], W[0, 2], W[1, 0]], w, atol=1e-7)
    # the Lie layer's function is the spatial-rate inverse; at −φ it is the body-rate one
    assert np.allclose(phidot, dexp_inv_so3(-phi, w), atol=1e-13)


# ------------------------------------------------------------------------------------ closed forms


def test_axisymmetric_free_body_closed_form():
    """Torque-free axisymmetric body: R(t) = exp(t h/A) R0 exp(t (A − C)/A ω3 e3) (h = R0 J ω0),
    ω1 + iω2 turns at (A − C)/A ω3, ω3 constant; and ẋ is constant."""
    A, C = 2.0, 3.0
    p = {"m": 1.5, "J1": A, "J2": A, "J3": C}
    init = {"roll1": 0.2, "pitch1": -0.3, "yaw1": 0.5, "omega1_1": 0.4, "omega1_2": 1.0, "omega1_3": 0.3,
            "xdot1_1": 0.7, "xdot1_3": -0.2}
    T = 3.0
    R0 = rotation_from_roll_pitch_yaw(0.2, -0.3, 0.5)
    w0 = np.array([0.4, 1.0, 0.3])
    h = R0 @ (np.array([A, A, C]) * w0)
    lam = (A - C) / A * w0[2]
    for method, dt, tol in (("lie-rk4", 0.01, 1e-8), ("rk4", 0.01, 1e-7), ("midpoint", 0.01, 1e-3),
                            ("solve_ivp", None, 1e-7)):
        res = simulate(derived("rigid_body"), T, dt, method, p, init)
        for k in (len(res.t) // 2, -1):
            t = res.t[k]
            R_exact = exp_so3(h / A, t) @ R0 @ exp_so3(np.array([0.0, 0.0, lam]), t)
            assert np.linalg.norm(res.R()[k] - R_exact) < tol, (method, t)
            c, s = np.cos(lam * t), np.sin(lam * t)
            w_exact = [c * w0[0] + s * w0[1], -s * w0[0] + c * w0[1], w0[2]]
            assert np.allclose(res.u[k, 3:], w_exact, atol=tol), (method, t)
            assert np.allclose(res.q[k, :3], [0.7 * t, 0.0, -0.2 * t], atol=1e-9)


def test_small_oscillation_of_the_pendulum():
    """θ(t) ≈ θ0 cos(Ω t), Ω² = m g l / (J + m l²), to O(θ0³)."""
    p = {"m": 2.0, "J": 0.1, "l": 0.6, "g": 9.81}
    Omega = np.sqrt(2.0 * 9.81 * 0.6 / (0.1 + 2.0 * 0.36))
    th0 = 1e-3
    for method in METHODS:
        res = simulate(derived("planar_pendulum"), 3.0, 0.005, method, p, {"theta": th0})
        assert np.allclose(res.q[:, 0], th0 * np.cos(Omega * res.t), atol=1e-8), method


# ------------------------------------------------------------------------------------ invariants


def test_heavy_top_invariants():
    """Symmetric top about its tip: K + U, the spin ω3 and the vertical angular momentum
    E3 · R J_O ω (J_O = diag(A + m l², A + m l², C)) are constant."""
    m, A, C, l = 1.0, 0.01, 0.015, 0.1
    p = {"m": m, "A": A, "C": C, "l": l, "g": 9.81}
    res = simulate(derived("heavy_top"), 4.0, 0.005, "lie-rk4", p, {"roll1": 0.4, "omega1_1": 1.0, "omega1_3": 25.0})
    JO = np.array([A + m * l * l, A + m * l * l, C])
    hz = np.einsum("nij,nj->ni", res.R(), JO * res.u)[:, 2]
    assert np.ptp(res.E) / abs(res.E[0]) < 1e-7
    assert np.ptp(res.u[:, 2]) < 1e-9
    assert np.ptp(hz) < 1e-6 * abs(hz[0])
    assert res.stats["max_orthogonality_error"] < 1e-13
    # the top moves: it precesses (yaw changes) and nutates (pitch and roll vary)
    assert np.ptp(np.unwrap(res.roll_pitch_yaw()[:, 2])) > 0.5


def test_torque_free_angular_momentum_is_conserved_in_inertial_frame():
    p = {"m": 1.0, "J1": 1.0, "J2": 2.0, "J3": 3.0}
    res = simulate(derived("rigid_body"), 20.0, 0.01, "lie-rk4", p, {"omega1_1": 0.05, "omega1_2": 1.0,
                                                                    "omega1_3": 0.05})
    H = np.einsum("nij,nj->ni", res.R(), np.array([1.0, 2.0, 3.0]) * res.u[:, 3:])
    assert np.max(np.abs(H - H[0])) < 1e-7
    # the Dzhanibekov flip: ω2 changes sign
    assert res.u[:, 4].min() < -0.9


# ------------------------------------------------------------------------------------ block structure


def test_no_rotation_block_all_schemes_are_rk4():
    """Without a rotation the three fixed-step schemes are classical RK4, step for step."""
    p = models.default_parameters("double_pendulum")
    runs = [simulate(derived("double_pendulum"), 2.0, 0.01, m, p, {"theta1": 1.0, "theta2": 0.5}) for m in FIXED]
    for r in runs[1:]:
        assert np.array_equal(r.q, runs[0].q) and np.array_equal(r.u, runs[0].u)
    assert runs[0].rotation_bodies == []
    tight = simulate(derived("double_pendulum"), 2.0, 0.01, "solve_ivp", p, {"theta1": 1.0, "theta2": 0.5},
                     rtol=1e-12, atol=1e-12)
    assert np.max(np.abs(runs[0].q - tight.q)) < 1e-5
    assert np.ptp(runs[0].E) < 1e-4 and np.ptp(tight.E) < 1e-9


@lru_cache(maxsize=None)
def two_roots():
    """A model with two rotation blocks: a free body and a spherical pendulum carrying a link."""
    m = Model("two_roots", dim=3)
    m.add_body("puck", mass="m1", inertia=("J11", "J12", "J13"), joint=Free())
    m.add_body("bob", mass="m2", inertia=("J21", "J22", "J23"), joint=Spherical(location=(2, 0, 0)),
               cm_offset=(0, 0, "-l2"))
    m.add_body("arm", mass="m3", inertia=("J31", "J32", "J33"), parent="bob",
               joint=Revolute("psi", axis=(1, 0, 0), location=(0, 0, "-l2")), cm_offset=(0, 0, "-l3"))
    m.set_gravity("g")
    return derive(m)


TWO_ROOTS_P = {"m1": 1.0, "J11": 0.1, "J12": 0.2, "J13": 0.25, "m2": 2.0, "J21": 0.05, "J22": 0.05, "J23": 0.02,
               "l2": 0.5, "m3": 0.5, "J31": 0.01, "J32": 0.01, "J33": 0.005, "l3": 0.3, "g": 9.81}
TWO_ROOTS_INIT = {"omega1_1": 0.3, "omega1_2": 2.0, "omega1_3": 0.1, "roll2": 0.5, "pitch2": 0.2, "omega2_3": 1.0,
                  "psi": 0.4, "psi_dot": -1.0, "xdot1_1": 0.5}


def test_several_rotation_blocks():
    dm = two_roots()
    ref = simulate(dm, 1.0, 0.05, "solve_ivp", TWO_ROOTS_P, TWO_ROOTS_INIT, rtol=1e-12, atol=1e-12)
    errs = {}
    for method in FIXED:
        res = simulate(dm, 1.0, 0.0025, method, TWO_ROOTS_P, TWO_ROOTS_INIT, record_every=20)
        assert res.rotation_bodies == ["puck", "bob"] and res.rotation_indices == [1, 2]
        errs[method] = max(np.max(np.abs(res.q - ref.q)), np.max(np.abs(res.u - ref.u)))
        if method != "rk4":
            for a in (1, 2):
                assert res.orthogonality_error(a).max() < 1e-13
        assert np.ptp(res.E) / np.max(np.abs(res.E)) < (1e-3 if method == "midpoint" else 1e-7)
    assert errs["lie-rk4"] < 1e-7 and errs["rk4"] < 1e-7 and errs["midpoint"] < 1e-2, errs
    # the free body falls freely under gravity: x3 = −g t²/2
    assert abs(ref.q[-1, 2] + 0.5 * 9.81) < 1e-9


def test_prescribed_motion_follows_the_prescription():
    """Simplified ship–crane: φ = φ̇0 t and ξ = A sin(2π f t) are reported as prescribed, and the
    fixed-step schemes agree with a tight adaptive solution."""
    p = models.default_parameters("simplified_ship_crane")
    p.update({"J31": 1.2e5 * 1e-3, "J32": 1.2e7 * 1e-3, "J33": 1.2e7 * 1e-3})  # a plausible boom
    dm = derived("simplified_ship_crane")
    ref = simulate(dm, 10.0, 0.5, "solve_ivp", p, rtol=1e-12, atol=1e-12)
    assert ref.prescribed_names == ["phi", "xi"]
    t = ref.t
    assert np.allclose(ref["phi"], p["phi_rate"] * t, atol=1e-12)
    assert np.allclose(ref["phi_dot"], p["phi_rate"], atol=1e-12)
    w = 2 * np.pi * p["f"]
    assert np.allclose(ref["xi"], p["A"] * np.sin(w * t), atol=1e-12)
    assert np.allclose(ref["xi_dot"], p["A"] * w * np.cos(w * t), atol=1e-12)
    assert np.allclose(ref["xi_ddot"], -p["A"] * w * w * np.sin(w * t), atol=1e-12)
    for method, tol in (("lie-rk4", 1e-7), ("rk4", 1e-7), ("midpoint", 1e-3)):
        res = simulate(dm, 10.0, 0.05, method, p, record_every=10)
        assert np.allclose(res.t, t)
        assert np.max(np.abs(res.u - ref.u)) < tol * max(1.0, np.max(np.abs(ref.u))), method


def test_time_dependent_parameters_and_uneven_last_step():
    p = {"m": 1.0, "J": 0.1, "l": 0.5, "g": lambda t: 9.81 * (1.0 + 0.1 * t)}
    res = simulate(derived("planar_pendulum"), 0.95, 0.1, "lie-rk4", p, {"theta": 0.5})
    assert np.allclose(res.t, [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95], atol=1e-15)
    assert res.stats["steps"] == 10
    ref = simulate(derived("planar_pendulum"), 0.95, None, "solve_ivp", p, {"theta": 0.5}, rtol=1e-12, atol=1e-12)
    assert ref.t[-1] == 0.95
    assert abs(res.q[-1, 0] - ref.q[-1, 0]) < 1e-4
    const = simulate(derived("planar_pendulum"), 0.95, None, "solve_ivp", {**p, "g": 9.81}, {"theta": 0.5})
    assert abs(const.q[-1, 0] - ref.q[-1, 0]) > 1e-2  # the time dependence matters


# ------------------------------------------------------------------------------------ results I/O


@pytest.fixture(scope="module")
def crane_result():
    p = models.default_parameters("simplified_ship_crane")
    return simulate(derived("simplified_ship_crane"), 2.0, 0.05, "midpoint", p)


def test_npz_round_trip(tmp_path, crane_result):
    res = crane_result
    path = res.to_npz(tmp_path / "run.npz")
    back = SimulationResult.load_npz(path)
    for name in ("t", "q", "u", "K", "U", "prescribed"):
        assert np.array_equal(getattr(back, name), getattr(res, name)), name
    for name in ("model_name", "method", "dt", "coordinates", "speeds", "rotation_bodies", "rotation_indices",
                 "rotation_q_index", "prescribed_names", "parameters"):
        assert getattr(back, name) == getattr(res, name), name
    assert back.stats["steps"] == res.stats["steps"]
    assert np.array_equal(back.roll_pitch_yaw(), res.roll_pitch_yaw())


def test_csv_round_trip(tmp_path, crane_result):
    res = crane_result
    path = res.to_csv(tmp_path / "run.csv")
    cols = load_csv(path)
    expected = res.columns()
    assert list(cols) == list(expected)
    assert list(cols)[:1] == ["t"] and {"roll1", "pitch1", "yaw1", "K", "U", "E", "phi", "xi_ddot"} <= set(cols)
    for name, values in expected.items():
        assert np.array_equal(cols[name], values), name  # 17 significant digits: exact


def test_columns_are_consistent(crane_result):
    res = crane_result
    assert np.allclose(res["E"], res["K"] + res["U"])
    assert np.allclose(np.column_stack([res["roll1"], res["pitch1"], res["yaw1"]]), roll_pitch_yaw(res.R()))
    assert np.array_equal(res["omega1_2"], res.u[:, 1])
    with pytest.raises(KeyError, match="no column 'nope'"):
        res["nope"]
    with pytest.raises(KeyError, match="no rotation block"):
        res.R("boom")


def test_plot_writes_an_image(tmp_path, crane_result):
    fig = crane_result.plot(tmp_path / "run.png")
    data = (tmp_path / "run.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 10_000
    assert [ax.get_ylabel() for ax in fig.axes] == ["angle [rad]", "coordinate", "speed", "energy"]
    pend = simulate(derived("planar_pendulum"), 0.5, 0.05, "rk4", models.default_parameters("planar_pendulum"))
    fig = pend.plot(tmp_path / "pend.svg")
    assert [ax.get_ylabel() for ax in fig.axes] == ["coordinate", "speed", "energy"]
    assert (tmp_path / "pend.svg").read_text().lstrip().startswith("<?xml")


# ------------------------------------------------------------------------------------ bad input


def test_bad_input_is_named():
    dm = derived("heavy_top")
    p = models.default_parameters("heavy_top")
    with pytest.raises(SimulationError, match="unknown method 'euler'"):
        simulate(dm, 1.0, 0.01, "euler", p)
    with pytest.raises(SimulationError, match="dt must be positive"):
        simulate(dm, 1.0, -0.01, "lie-rk4", p)
    with pytest.raises(SimulationError, match="must be later than t_start"):
        simulate(dm, 0.0, 0.01, "rk4", p)
    with pytest.raises(SimulationError, match="must be later than t_start"):
        simulate(dm, -1.0, 0.01, "solve_ivp", p)
    with pytest.raises(ParameterError, match="unknown parameter.*mass"):
        simulate(dm, 1.0, 0.01, "lie-rk4", {**p, "mass": 1.0})
    with pytest.raises(ParameterError, match="missing parameter values for g"):
        simulate(dm, 1.0, 0.01, "lie-rk4", {k: v for k, v in p.items() if k != "g"})
    with pytest.raises(InitialStateError, match="'omega_3'.*known: omega1_1"):
        simulate(dm, 1.0, 0.01, "lie-rk4", p, {"omega_3": 1.0})
    with pytest.raises(InitialStateError, match="not a rotation matrix"):
        simulate(dm, 1.0, 0.01, "lie-rk4", p, {"R1": [[1, 0, 0], [0, 1, 0], [0, 0, 2]]})
    with pytest.raises(InitialStateError, match="not both"):
        simulate(dm, 1.0, 0.01, "lie-rk4", p, {"R1": np.eye(3), "roll1": 0.1})
    with pytest.raises(InitialStateError, match="is not a number"):
        simulate(dm, 1.0, 0.01, "lie-rk4", p, {"roll1": "a lot"})
    with pytest.raises(InitialStateError, match="needs 9 and 3 values"):
        simulate(dm, 1.0, 0.01, "lie-rk4", p, (np.eye(3).ravel(), [0.0, 0.0]))


def test_prescribed_coordinate_cannot_be_initialised():
    p = models.default_parameters("simplified_ship_crane")
    with pytest.raises(InitialStateError, match="prescribed"):
        simulate(derived("simplified_ship_crane"), 1.0, 0.1, "midpoint", p, {"xi": 0.3})


def test_non_finite_state_is_reported_with_its_time():
    p = {"m": 1.0, "J": 0.1, "l": 0.5, "g": lambda t: np.nan if t > 0.25 else 9.81}
    with pytest.raises(SimulationError, match=r"non-finite at t = 0\.3"):
        simulate(derived("planar_pendulum"), 1.0, 0.1, "lie-rk4", p, {"theta": 0.5})


def test_singular_mass_matrix_is_explained():
    p = {"m": 0.0, "J": 0.0, "l": 0.5, "g": 9.81}
    with pytest.raises(SingularMassMatrixError, match="theta_dot"):
        simulate(derived("planar_pendulum"), 1.0, 0.1, "rk4", p)


def test_initial_state_by_name():
    nm = derived("ship_crane").numeric
    q, u = initial_state(nm, {"roll1": 0.1, "yaw1": -0.2, "x1_3": 2.0, "phi": 0.3, "xi_dot": 0.5})
    names = nm.coordinates
    R = np.array([q[names.index(f"R1_{i}{k}")] for i in (1, 2, 3) for k in (1, 2, 3)]).reshape(3, 3)
    assert np.allclose(R, rot3(-0.2) @ rot1(0.1))
    assert q[names.index("x1_3")] == 2.0 and q[names.index("phi")] == 0.3
    assert u[nm.speeds.index("xi_dot")] == 0.5 and np.count_nonzero(u) == 1


def test_symbolic_model_is_accepted():
    p = models.default_parameters("planar_pendulum")
    res = simulate(models.planar_pendulum(), 0.1, 0.05, "rk4", p, {"theta": sp.Float(0.2)})
    assert res.q[0, 0] == 0.2
    with pytest.raises(TypeError, match="needs a Model"):
        simulate("planar_pendulum", 0.1, 0.05, "rk4", p)
