"""Tests of mfm_sym.thesis.reproduction: the simplified model of section 4 against the engine,
against angular momentum conservation and Newton–Euler balances computed here independently,
mirror symmetry, convergence in Δt, and the plumbing of the thesis's code and figures."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import sympy as sp

from mfm_sym import derive, models
from mfm_sym.model import t as t_sym
from mfm_sym.simulation.integrators import integrate_fixed
from mfm_sym.thesis import appendix_d as ad
from mfm_sym.thesis import reproduction as rp
from mfm_sym.thesis.parameters import model_parameters

E2, E3 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
REALISTIC = dict(ship_axes="corrected", boom_inertia_unit="kg_m2")


# ----------------------------------------------------------------------------- independent computations
def rot2(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def inertias(case: rp.Case):
    p = model_parameters(case.ship_axes, case.boom_inertia_unit)
    return np.diag([p["J11"], p["J12"], p["J13"]]), np.diag([p["J31"], p["J32"], p["J33"]])


def boom_and_ship_momenta(run: rp.Run, case: rp.Case):
    """Inertial angular momenta of the ship and the boom about the common CM, with R^(3) built here."""
    J1, J3 = inertias(case)
    Hs, Hb = [], []
    for k in range(run.t.size):
        R1 = run.R[k]
        R31 = rot3(run.crane_angle[k]) @ rot2(run.boom_angle[k])
        w3 = R31.T @ run.omega[k] + rot2(run.boom_angle[k]).T @ E3 * run.crane_rate[k] + E2 * run.boom_rate[k]
        Hs.append(R1 @ J1 @ run.omega[k])
        Hb.append(R1 @ R31 @ J3 @ w3)
    return np.array(Hs), np.array(Hb)


def five_point_derivative(y, h):
    """d/dt at the interior samples 2 … N−3 (fourth order)."""
    return (y[:-4] - 8 * y[1:-3] + 8 * y[3:-1] - y[4:]) / (12 * h)


def random_rotation(rng):
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q @ np.diag(np.sign(np.diag(R)))
    return Q if np.linalg.det(Q) > 0 else -Q


# ----------------------------------------------------------------------------- the compiled equations
@pytest.fixture(scope="module")
def derived_rate():
    return derive(rp.simplified_model("rate"))


def test_compiled_equations_equal_the_engine(derived_rate):
    eqs = rp.compiled("rate")
    p = rp.Case(**REALISTIC).parameters()
    pv = eqs.parameter_vector(p)
    rng = np.random.default_rng(5)
    for _ in range(6):
        tk = float(rng.uniform(0.0, 150.0))
        R = random_rotation(rng).reshape(-1)
        w = rng.normal(size=3) * 0.2
        assert np.allclose(eqs.accelerations(tk, R, w, pv), derived_rate.accelerations(tk, R, w, p), rtol=1e-11, atol=1e-14)
        mine, theirs = eqs.joint_forces(tk, R, w, pv), derived_rate.joint_forces(tk, R, w, p)
        assert mine.keys() == theirs.keys() == {"phi", "xi"}
        for k in mine:
            assert mine[k] == pytest.approx(theirs[k], rel=1e-10, abs=1e-9)
        assert np.allclose(eqs.rates(tk, R, w, pv)[0], derived_rate.qdot(tk, R, w, p), atol=1e-15)
        assert np.allclose(eqs.prescribed_values(tk, pv), derived_rate.numeric.prescribed(tk, p), atol=1e-14)


def test_prescriptions_are_the_two_readings_of_the_boom_motion():
    A, f = 1.414, 0.05
    w = 2 * math.pi * f
    angle = rp.simplified_run(rp.Case(boom_motion="angle", t_end=3.0))
    rate = rp.simplified_run(rp.Case(boom_motion="rate", t_end=3.0))
    assert np.allclose(angle.boom_angle, A * np.sin(w * angle.t), atol=1e-14)
    assert np.allclose(angle.boom_rate, A * w * np.cos(w * angle.t), atol=1e-14)
    assert np.allclose(rate.boom_angle, A / w * (1 - np.cos(w * rate.t)), atol=1e-13)
    assert np.allclose(rate.boom_rate, A * np.sin(w * rate.t), atol=1e-14)
    assert np.allclose(rate.crane_angle, 0.15 * rate.t) and np.all(rate.crane_rate == 0.15)


# ----------------------------------------------------------------------------- physics
@pytest.mark.parametrize("motion", ["angle", "rate"])
def test_ship_stays_upright_with_the_boom_fixed(motion):
    """A = 0: the boom (principal axes, CM on the slew axis) spins steadily about e3 — no moment,
    no roll, no motor torque."""
    run = rp.simplified_run(rp.Case(boom_motion=motion, A=0.0, t_end=40.0))
    assert np.abs(run.omega).max() < 1e-15
    assert np.abs(run.angles).max() < 1e-14
    assert np.abs(run.torques["phi"]).max() < 1e-9 and np.abs(run.torques["xi"]).max() < 1e-9


def test_tilted_fixed_boom_conserves_angular_momentum():
    """ξ = ξ0 fixed but tilted: the slewing boom's momentum turns, so the ship must move, and the
    total angular momentum about the fixed CM stays constant (no external moment)."""
    xi0 = sp.Symbol("xi0", real=True)
    eqs = rp.CompiledEquations(derive(models.simplified_ship_crane(boom_angle=xi0)))
    p = {k: v for k, v in model_parameters("corrected", "kg_m2").items() if k in eqs.parameters}
    p["xi0"], p["phi_rate"] = 0.6, 0.3
    system = rp.CompiledSystem(eqs, p)
    z0 = np.concatenate([np.eye(3).reshape(-1), np.zeros(3)])
    ts, zs, _ = integrate_fixed(system, "lie-rk4", 0.0, 60.0, 0.02, z0)
    J1, J3 = inertias(rp.Case(**REALISTIC))
    H = []
    for tk, z in zip(ts, zs):
        R1, w = z[:9].reshape(3, 3), z[9:]
        R31 = rot3(0.3 * tk) @ rot2(0.6)
        w3 = R31.T @ w + rot2(0.6).T @ E3 * 0.3
        H.append(R1 @ (J1 @ w + R31 @ J3 @ w3))
    H = np.array(H)
    assert np.abs(zs[:, 9:]).max() > 1e-4  # the ship does move
    assert np.abs(H - H[0]).max() < 1e-8 * np.abs(H).max()


@pytest.mark.parametrize("case", [rp.Case(**REALISTIC), rp.Case(boom_motion="angle", **REALISTIC)])
def test_total_angular_momentum_is_conserved(case):
    run = rp.simplified_run(replace(case, t_end=150.0), method="lie-rk4")
    Hs, Hb = boom_and_ship_momenta(run, case)
    H = Hs + Hb
    exchanged = np.abs(Hb - Hb[0]).max()  # momentum passed between boom and ship
    assert exchanged > 0.1 * np.abs(H[0]).max()
    assert np.abs(H - H[0]).max() < 1e-7 * exchanged
    # the library's own H(t) is the same quantity
    assert np.allclose(rp.total_angular_momentum(run, case), H, rtol=1e-12, atol=1e-9)


def test_angular_momentum_drift_of_eq68_is_second_order_and_lie_rk4_fourth():
    """With the printed inertias the motion is violent; the drift of H measures the integrator."""
    drifts = {}
    for method in ("midpoint", "lie-rk4"):
        for dt in (0.05, 0.025):
            case = rp.Case(dt=dt, t_end=20.0)
            run = rp.simplified_run(case, method=method, torques=False)
            Hs, Hb = boom_and_ship_momenta(run, case)
            H = Hs + Hb
            drifts[method, dt] = np.abs(H - H[0]).max() / np.abs(Hb).max()
    assert 3.0 < drifts["midpoint", 0.05] / drifts["midpoint", 0.025] < 5.5
    assert drifts["lie-rk4", 0.05] / drifts["lie-rk4", 0.025] > 10.0
    assert drifts["lie-rk4", 0.025] < 1e-4


def test_motor_torques_are_the_boom_momentum_rates():
    """Massless crane: the crane motor's torque is e3^(2)·dH^(3)/dt and the boom motor's e2^(3)·dH^(3)/dt;
    the ship's momentum changes by −dH^(3)/dt (Newton–Euler, finite differences of a fine run)."""
    for case in (rp.Case(**REALISTIC), rp.Case()):
        fine = replace(case, t_start=37.0, t_end=37.08, dt=0.002, omega0=(0.04, -0.03, 0.05))
        run = rp.simplified_run(fine, method="lie-rk4")
        Hs, Hb = boom_and_ship_momenta(run, fine)
        dHb, dHs = five_point_derivative(Hb, fine.dt), five_point_derivative(Hs, fine.dt)
        k = slice(2, -2)
        e3_crane = np.einsum("nij,j->ni", run.R[k] @ np.array([rot3(a) for a in run.crane_angle[k]]), E3)
        e2_boom = np.einsum("nij,j->ni", run.R[k] @ np.array([rot3(a) for a in run.crane_angle[k]]), E2)
        scale = np.abs(dHb).max()
        assert np.abs(np.einsum("ni,ni->n", dHb, e3_crane) - run.torques["phi"][k]).max() < 1e-6 * scale
        assert np.abs(np.einsum("ni,ni->n", dHb, e2_boom) - run.torques["xi"][k]).max() < 1e-6 * scale
        assert np.abs(dHs + dHb).max() < 1e-6 * scale


def test_reversing_the_slew_mirrors_roll_and_yaw():
    """The reflection y → −y maps the model with φ̇ to the one with −φ̇: ω → (−ω1, ω2, −ω3),
    roll and yaw change sign, pitch does not; the crane torque changes sign, the boom's does not."""
    for case in (rp.Case(**REALISTIC, t_end=60.0), rp.Case(boom_motion="angle", t_end=25.0)):
        a = rp.simplified_run(case)
        b = rp.simplified_run(replace(case, phi_rate=-case.phi_rate))
        scale = np.abs(a.omega).max()
        assert np.abs(b.omega - a.omega * np.array([-1.0, 1.0, -1.0])).max() < 1e-9 * scale
        assert np.abs(b.angles - a.angles * np.array([-1.0, 1.0, -1.0])).max() < 1e-8 * max(1.0, np.abs(a.angles).max())
        assert np.allclose(b.torques["phi"], -a.torques["phi"], rtol=1e-8, atol=1e-8 * np.abs(a.torques["phi"]).max())
        assert np.allclose(b.torques["xi"], a.torques["xi"], rtol=1e-8, atol=1e-8 * np.abs(a.torques["xi"]).max())
        assert np.abs(a.angles[:, 0]).max() > 1e-3  # a real roll is being mirrored


@pytest.mark.parametrize("case", [rp.Case(t_end=20.0, **REALISTIC), rp.Case(t_end=10.0)])
def test_rk4_converges_in_dt(case):
    """ω is fourth order in Δt (classical RK4, the ω-equations do not involve R); R by Eq. 68 is second."""
    runs = [rp.simplified_run(replace(case, dt=dt), torques=False) for dt in (0.05, 0.025, 0.0125, 0.00625)]
    # differences of successive halvings shrink by 2^order
    dw = [np.abs(a.omega[-1] - b.omega[-1]).max() for a, b in zip(runs, runs[1:])]
    dR = [np.abs(a.R[-1] - b.R[-1]).max() for a, b in zip(runs, runs[1:])]
    order_w = [math.log2(x / y) for x, y in zip(dw, dw[1:])]
    order_R = [math.log2(x / y) for x, y in zip(dR, dR[1:])]
    assert all(3.6 < o < 4.5 for o in order_w), order_w
    assert all(1.7 < o < 2.3 for o in order_R), order_R
    assert max(r.orthogonality_error() for r in runs) < 1e-12


# ----------------------------------------------------------------------------- the thesis's equations and code
def test_thesis_code_run_is_get_omega_rk4():
    run = rp.thesis_code_run()
    r = ad.get_omega_rk4()
    assert np.array_equal(run.t, r.t)
    assert np.array_equal(run.omega, np.column_stack([r.w1, r.w2, r.w3]))
    assert np.allclose(run.boom_rate / 20, r.boom_rate_over_20)
    assert run.orthogonality_error() < 1e-12
    with pytest.raises(ValueError):
        run.omega[0, 0] = 1.0  # cached runs are read-only


def test_eq68_reconstruction_matches_the_simulation_scheme():
    """For the simplified model ω does not depend on R, so the midpoint scheme's R equals Eq. 68
    applied afterwards to its ω (two independent implementations)."""
    run = rp.simplified_run(rp.Case(t_end=30.0))
    R = rp.reconstruct_rotations(run.t, run.omega)
    assert np.abs(R - run.R).max() < 1e-12


def test_free_joint_equations_are_the_printed_f1_f2_f3():
    rng = np.random.default_rng(11)
    mine, printed = [], []
    for _ in range(25):
        tk = float(rng.uniform(1.0, 150.0))
        w = rng.normal(size=3) * 0.1
        mine.append(rp.thesis_equation_rates(tk, w, "printed"))
        printed.append([ad.f1(tk, *w), ad.f2(tk, *w), ad.f3(tk, *w)])
        # a free joint on a massless crane passes no yaw moment: Euler's third equation of the ship, exactly
        J1, _ = inertias(rp.Case())
        euler3 = (J1[0, 0] - J1[1, 1]) / J1[2, 2] * w[0] * w[1]
        assert mine[-1][2] == pytest.approx(euler3, rel=1e-10, abs=1e-16)
    mine, printed = np.array(mine), np.array(printed)
    assert np.linalg.norm(mine - printed) / np.linalg.norm(mine) < 1e-2  # three printed digits
    # and they are not the prescribed-motion equations
    eqs = rp.compiled("rate")
    pv = eqs.parameter_vector(rp.Case().parameters())
    pres = np.array([eqs.accelerations(1.0 + k, np.eye(3).reshape(-1), np.zeros(3), pv) for k in range(5)])
    free0 = np.array([rp.thesis_equation_rates(1.0 + k, np.zeros(3), "integrated") for k in range(5)])
    assert np.abs(pres - free0).max() > 0.1 * np.abs(pres).max()


def test_compare_runs_measures_differences():
    base = rp.simplified_run(rp.Case(**REALISTIC, t_end=10.0))
    shifted = replace(base, omega=base.omega + np.array([0.0, 0.002, 0.0]))
    d = rp.compare_runs(base, shifted)
    assert d["omega2"].max_abs == pytest.approx(0.002) and d["omega2"].rms == pytest.approx(0.002)
    assert d["omega1"].max_abs == 0.0 and d["roll"].max_abs == 0.0
    assert d["omega2"].relative == pytest.approx(0.002 / np.abs(base.omega[:, 1]).max())
    other_grid = rp.simplified_run(rp.Case(**REALISTIC, t_end=10.0, dt=0.1))
    with pytest.raises(rp.ReproductionError, match="different time grids"):
        rp.compare_runs(base, other_grid)
    with pytest.raises(rp.ReproductionError, match="no series"):
        base.series("omega4")


def test_thesis_comparison_uses_the_thesis_grid_and_inputs():
    c = rp.thesis_comparison()
    assert np.allclose(c.correct.t, ad.time_vector(), atol=1e-9)
    assert np.array_equal(c.thesis.omega, rp.thesis_code_run().omega)
    assert c.correct.parameters["A"] == 1.414 and c.correct.parameters["phi_rate"] == 0.15
    assert set(c.differences) == set(rp.QUANTITIES)


def test_error_budget_removes_one_error_at_a_time():
    steps = rp.error_budget()
    assert [s.label for s in steps][0] == "thesis's code as printed" and steps[0].from_previous is None
    grid = steps[0].run.t
    for s in steps[1:]:
        assert np.allclose(s.run.t, grid, atol=1e-9)
    # the stage-time fix is small next to the boom-angle and joint fixes
    small = steps[1].from_previous["omega1"].max_abs
    assert small < 0.02 and steps[2].from_previous["omega1"].max_abs > 20 * small
    assert steps[3].from_previous["omega3"].max_abs > 20 * small
    assert steps[3].run.torques and not steps[2].run.torques


def test_variant_table_rows():
    rows = rp.variant_table([rp.Case(t_end=5.0, **REALISTIC), rp.Case(t_end=5.0, boom_motion="angle")])
    assert [r["boom_motion"] for r in rows] == ["rate", "angle"]
    assert rows[0]["angular_momentum_drift"] < 1e-4  # Eq. 68 is second order; a 5 s run drifts a little
    assert all(r["peak_boom_torque_kNm"] > 0 for r in rows)


# ----------------------------------------------------------------------------- plots
def test_plots_are_written(tmp_path):
    runs = [rp.simplified_run(rp.Case(t_end=5.0)), rp.simplified_run(rp.Case(t_end=5.0, **REALISTIC))]
    paths = rp.plot_figures_4_to_6(runs, tmp_path, prefix="f")
    paths.append(rp.plot_roll_pitch_yaw(runs, tmp_path / "rpy.png"))
    steps = [rp.BudgetStep("a", "", runs[0], None), rp.BudgetStep("b", "x", runs[1], rp.compare_runs(runs[0], runs[1]))]
    paths.append(rp.plot_error_budget(steps, tmp_path / "budget.png"))
    assert [p.name for p in paths[:3]] == ["f4.png", "f5.png", "f6.png"]
    for p in paths:
        data = p.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000


# ----------------------------------------------------------------------------- bad input
def test_bad_input_is_refused_with_a_clear_message():
    with pytest.raises(rp.ReproductionError, match="boom_motion"):
        rp.Case(boom_motion="angles")
    with pytest.raises(rp.ReproductionError, match="dt"):
        rp.Case(dt=0.0)
    with pytest.raises(rp.ReproductionError, match="t_end"):
        rp.Case(t_start=5.0, t_end=1.0)
    with pytest.raises(rp.ReproductionError, match="Case.f"):
        rp.Case(f=-0.05)
    with pytest.raises(rp.ReproductionError, match="ship_axes"):
        rp.Case(ship_axes="rotated")
    with pytest.raises(rp.ReproductionError, match="finite"):
        rp.Case(A=float("nan"))
    eqs = rp.compiled("rate")
    p = rp.Case().parameters()
    with pytest.raises(rp.ReproductionError, match="missing value.*J11"):
        eqs.parameter_vector({k: v for k, v in p.items() if k != "J11"})
    with pytest.raises(rp.ReproductionError, match="unknown parameter.*GM"):
        eqs.parameter_vector({**p, "GM": 1.0})
    with pytest.raises(rp.ReproductionError, match="'m3' must be a finite number"):
        eqs.parameter_vector({**p, "m3": float("inf")})
    with pytest.raises(rp.ReproductionError, match="q needs 9"):
        eqs.accelerations(1.0, np.zeros(3), np.zeros(3), eqs.parameter_vector(p))
    with pytest.raises(rp.ReproductionError, match="method"):
        rp.simplified_run(rp.Case(t_end=1.0), method="euler")
    with pytest.raises(rp.ReproductionError, match="singular at t = 0"):
        rp.thesis_equation_rates(0.0, np.zeros(3), "coded")
    with pytest.raises(rp.ReproductionError, match="component"):
        rp.plot_omega_figure(4, [rp.simplified_run(rp.Case(t_end=1.0))], "x.png")
    with pytest.raises(rp.ReproductionError, match="t_start > 0"):
        rp.free_joint_run(rp.Case(t_end=1.0), coded_boom_angle=True)
    with pytest.raises(rp.ReproductionError, match="Case"):
        rp.simplified_run({"boom_motion": "rate"})  # type: ignore[arg-type]


def test_rate_reading_angle_is_the_integral_of_the_rate():
    m = rp.simplified_model("rate")
    xi = next(q for q in m.prescriptions if q.name == "xi")
    A, f = sp.symbols("A f", real=True)
    angle = m.prescriptions[xi].angle.subs({A: 1.3, f: 0.05})
    resid = sp.diff(angle, t_sym) - 1.3 * sp.sin(2 * sp.pi * 0.05 * t_sym)
    assert all(abs(float(resid.subs(t_sym, tv))) < 1e-13 for tv in (0.3, 7.0, 41.5, 149.0))
    assert float(angle.subs(t_sym, 0)) == 0.0
