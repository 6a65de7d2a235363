"""Tests of mfm_sym.thesis.beyond: the ship–crane afloat against closed forms and balances
computed here independently (hydrostatics of a heeled box, the quasi-static heel, Newton–Euler
for the whole system and for the crane and boom with the motor torques), symmetry, agreement
with section 4's model, convergence, and the table, study and plots."""

from __future__ import annotations

import math

import numpy as np
import pytest

from compiled_models import needs_compiler
from mfm_sym.simulation.integrators import integrate_fixed
from mfm_sym.thesis import beyond as by
from mfm_sym.thesis import reproduction as rp

E2, E3 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])


def rot1(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot2(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def untilde(W):
    return np.array([W[2, 1], W[0, 2], W[1, 0]])


# ----------------------------------------------------------------------------- hydrostatics
def clip_below(poly, a, b, c):
    """Part of a polygon where a·y + b·z ≤ c (Sutherland–Hodgman, one edge)."""
    out = []
    for i in range(len(poly)):
        P, Q = poly[i], poly[(i + 1) % len(poly)]
        fp, fq = a * P[0] + b * P[1] - c, a * Q[0] + b * Q[1] - c
        if fp <= 0:
            out.append(P)
        if fp * fq < 0:
            s = fp / (fp - fq)
            out.append((P[0] + s * (Q[0] - P[0]), P[1] + s * (Q[1] - P[1])))
    return out


def area_centroid(poly):
    A = cy = cz = 0.0
    for i in range(len(poly)):
        (y0, z0), (y1, z1) = poly[i], poly[(i + 1) % len(poly)]
        cr = y0 * z1 - y1 * z0
        A += cr
        cy += (y0 + y1) * cr
        cz += (z0 + z1) * cr
    A *= 0.5
    return A, cy / (6 * A), cz / (6 * A)


def righting_arm(B, D, T, KG, theta):
    """GZ of a box section (beam B, depth D, draft T) heeled by θ, the waterline through (0, T)."""
    rect = [(-B / 2, 0.0), (B / 2, 0.0), (B / 2, D), (-B / 2, D)]
    # water below the line z = T + y tan θ in ship axes (keel at z = 0)
    sub = clip_below(rect, -math.tan(theta), 1.0, T)
    A, yb, zb = area_centroid(sub)
    # the arm of buoyancy about G, measured along the heeled waterline
    return A, (yb - 0.0) * math.cos(theta) + (zb - KG) * math.sin(theta)


def test_box_hydrostatics_against_a_heeled_box_section():
    h = by.box_hydrostatics()
    assert h.rho * h.length * h.beam * h.draft == pytest.approx(h.displacement)
    A0, _ = righting_arm(h.beam, h.depth, h.draft, h.KG_ship, 0.0)
    for theta in (1e-3, 0.05, 0.15):
        A, GZ = righting_arm(h.beam, h.depth, h.draft, h.KG_ship, theta)
        assert A == pytest.approx(A0, rel=1e-12)  # wall-sided: volume kept
        # wall-sided formula GZ = sin θ (GM + BM tan²θ / 2), independent of the module's numbers
        assert abs(GZ) == pytest.approx(math.sin(theta) * (h.GM_t + h.BM_t * math.tan(theta) ** 2 / 2), rel=1e-9)
    _, GZ = righting_arm(h.beam, h.depth, h.draft, h.KG_ship, 1e-4)
    assert abs(GZ) / math.sin(1e-4) == pytest.approx(h.GM_t, rel=1e-6)
    # the same construction along the length gives GMl
    _, GZl = righting_arm(h.length, h.depth, h.draft, h.KG_ship, 1e-4)
    assert abs(GZl) / math.sin(1e-4) == pytest.approx(h.GM_l, rel=1e-6)
    p = by.afloat_parameters()
    assert p["GMt"] == h.GM_t and p["k_heave"] == pytest.approx(1.025 * 9.81 * 85 * 22)
    assert h.natural_period(p["J11"], h.GM_t) == pytest.approx(2 * math.pi * math.sqrt(p["J11"] / (h.displacement * 9.81 * h.GM_t)))


# ----------------------------------------------------------------------------- physics afloat
def heel_closed_form(phi, p):
    """Quasi-static roll with the boom horizontal at φ: moments about the ship's CM, small angles."""
    Delta = p["m1"] + p["m2"] + p["m3"]
    k = Delta * p["GMt"] - p["m2"] * p["h3"] - p["m3"] * (p["h3"] + p["d3"])
    return -p["m3"] * p["c1"] * np.sin(phi) / k


def test_slow_slewing_heels_the_ship_quasi_statically():
    p = by.afloat_parameters(phi_rate=0.03, A=0.0)
    run = by.at_sea_run(p, t_end=100.0)
    late = run.t > 20.0
    roll = run.angles[late, 0]
    expected = heel_closed_form(run.crane_angle[late], p)
    assert np.abs(roll - expected).max() < 0.03 * np.abs(expected).max()
    # the boom over the port side (φ = π/2) lowers the port side: negative roll about e1 (bow)
    k = np.argmin(np.abs(run.crane_angle - math.pi / 2))
    assert run.angles[k, 0] < 0
    assert by.static_heel(run.crane_angle[late], p) == pytest.approx(expected, rel=1e-12)


def test_no_roll_without_offsets_and_with_the_boom_still():
    p = by.afloat_parameters(A=0.0, h3=0.0, d3=0.0, c1=0.0)
    run = by.at_sea_run(p, t_end=30.0)
    assert np.abs(run.angles).max() < 1e-12
    assert np.abs(run.x).max() < 1e-12


def test_reversing_the_slew_mirrors_the_motion_afloat():
    a = by.at_sea_run(t_end=30.0)
    b = by.at_sea_run(by.afloat_parameters(phi_rate=-0.15), t_end=30.0)
    mirror = np.array([-1.0, 1.0, -1.0])
    assert np.abs(b.angles - a.angles * mirror).max() < 1e-9 * np.abs(a.angles).max()
    assert np.abs(b.x - a.x * np.array([1.0, -1.0, 1.0])).max() < 1e-9 * np.abs(a.x).max()
    assert np.allclose(b.torques["phi"], -a.torques["phi"], atol=1e-8 * np.abs(a.torques["phi"]).max())
    assert np.allclose(b.torques["xi"], a.torques["xi"], atol=1e-8 * np.abs(a.torques["xi"]).max())
    assert np.abs(a.angles[:, 0]).max() > 1e-3


def test_all_of_section_4_gives_the_simplified_model():
    """Pinned CM, no offsets, massless crane, no restoring, no damping: ship_crane_at_sea must
    reduce to simplified_ship_crane (two separately written ready models)."""
    row = next(v for v in by.SIMPLIFICATIONS if v.key == "section4")
    p = {**by.afloat_parameters(), **row.changes}
    sea = by.at_sea_run(p, pinned=True, t_end=30.0)
    case = rp.Case(boom_motion="angle", ship_axes="corrected", boom_inertia_unit="kg_m2",
                   A=p["A"], f=1 / p["T_boom"], phi_rate=p["phi_rate"], t_end=30.0)
    simple = rp.simplified_run(case, method="lie-rk4")
    assert np.abs(sea.omega - simple.omega).max() < 1e-12 * np.abs(simple.omega).max() + 1e-15
    assert np.abs(sea.R - simple.R).max() < 1e-11
    assert np.allclose(sea.torques["xi"], simple.torques["xi"], rtol=1e-9, atol=1e-9)


def newton_euler_check(t0=7.0, n=40, h=1e-3):
    """Run the compiled model from a moving state, rebuild every body's position and rotation
    here, and return the residuals of the balances of momentum (finite differences in time)."""
    eqs = by.compiled_at_sea(False)
    p = by.afloat_parameters()
    system = rp.CompiledSystem(eqs, p)
    R0 = rot3(0.3) @ rot2(0.02) @ rot1(0.05)
    z0 = np.concatenate([[0.3, -0.2, 0.1], R0.reshape(-1), [0.1, -0.05, 0.02], [0.02, -0.01, 0.03]])
    ts, zs, _ = integrate_fixed(system, "lie-rk4", t0, t0 + n * h, h, z0)
    x1, R1, w1 = zs[:, :3], zs[:, 3:12].reshape(-1, 3, 3), zs[:, 15:18]
    m = [p["m1"], p["m2"], p["m3"]]
    J = [np.diag([p[f"J{a}1"], p[f"J{a}2"], p[f"J{a}3"]]) for a in (1, 2, 3)]
    hv, dv, cv = (np.array([p[f"{s}{k}"] for k in (1, 2, 3)]) for s in "hdc")
    phi = p["phi_rate"] * ts
    xi = p["A"] * np.sin(2 * math.pi * ts / p["T_boom"])
    R2 = np.array([R @ rot3(a) for R, a in zip(R1, phi)])
    R3 = np.array([R @ rot2(a) for R, a in zip(R2, xi)])
    x2 = x1 + np.einsum("nij,j->ni", R1, hv)
    P = x2 + np.einsum("nij,j->ni", R2, dv)
    x3 = P + np.einsum("nij,j->ni", R3, cv)
    d1 = lambda y: (y[:-4] - 8 * y[1:-3] + 8 * y[3:-1] - y[4:]) / (12 * h)  # noqa: E731
    d2 = lambda y: (-y[:-4] + 16 * y[1:-3] - 30 * y[2:-2] + 16 * y[3:-1] - y[4:]) / (12 * h * h)  # noqa: E731
    mid = slice(2, -2)
    spins = []
    for a, R in enumerate((R1, R2, R3)):
        Rd = d1(R)
        w = w1[mid] if a == 0 else np.array([untilde(Rk.T @ Rdk) for Rk, Rdk in zip(R[mid], Rd)])
        spins.append(np.einsum("nij,jk,nk->ni", R[mid], J[a], w))
    Hdot = [d1(np.concatenate([np.zeros((2, 3)), s, np.zeros((2, 3))]))[2:-2] for s in spins]
    k4 = slice(2, -2)  # samples where the spin derivatives exist (two more lost to the outer stencil)
    xs = [x1[mid][k4], x2[mid][k4], x3[mid][k4]]
    acc = [d2(x)[k4] + p["g"] * E3 for x in (x1, x2, x3)]
    R1m, w1m, x1m = R1[mid][k4], w1[mid][k4], x1[mid][k4]
    Delta = sum(m)
    Fb = np.column_stack([np.zeros(len(x1m)), np.zeros(len(x1m)), Delta * p["g"] - p["k_heave"] * x1m[:, 2]])
    Mh = np.column_stack([-p["hs"] * Delta * p["g"] * p["GMt"] * R1m[:, 2, 1] - p["c_roll"] * w1m[:, 0],
                          p["hs"] * Delta * p["g"] * p["GMl"] * R1m[:, 2, 0] - p["c_pitch"] * w1m[:, 1],
                          -p["c_yaw"] * w1m[:, 2]])
    ext = np.cross(x1m, Fb) + np.einsum("nij,nj->ni", R1m, Mh)
    lhs = sum(np.cross(x, mi * a) + Hd for x, mi, a, Hd in zip(xs, m, acc, Hdot))
    force = sum(mi * a for mi, a in zip(m, acc)) - Fb  # Σ m (ẍ + g e3) = F_b
    tq = [eqs.joint_forces(tk, z[:12], z[12:], system.pv) for tk, z in zip(ts[mid][k4], zs[mid][k4])]
    Mc = np.array([f["phi"] for f in tq])
    Mb = np.array([f["xi"] for f in tq])
    x2m, Pm = x2[mid][k4], P[mid][k4]
    crane = sum(np.cross(x - x2m, mi * a) + Hd for x, mi, a, Hd in zip(xs[1:], m[1:], acc[1:], Hdot[1:]))
    boom = np.cross(xs[2] - Pm, m[2] * acc[2]) + Hdot[2]
    e3c = np.einsum("nij,j->ni", R2[mid][k4], E3)
    e2b = np.einsum("nij,j->ni", R3[mid][k4], E2)
    return {
        "angular": (lhs - ext, np.abs(ext).max() + np.abs(lhs).max()),
        "linear": (force, np.abs(Fb).max()),
        "crane": (np.einsum("ni,ni->n", crane, e3c) - Mc, np.abs(Mc).max()),
        "boom": (np.einsum("ni,ni->n", boom, e2b) - Mb, np.abs(Mb).max()),
    }


def test_newton_euler_balances_hold_with_the_motor_torques():
    """Whole system: Ḣ_O = Σ external moments (weights, buoyancy, restoring, damping; the motors
    are internal). Crane + boom about the slew bearing, along e3^(2): the crane motor's torque.
    Boom about its hinge, along e2^(3): the boom motor's torque."""
    res = newton_euler_check()
    for name, (r, scale) in res.items():
        assert scale > 0
        assert np.abs(r).max() < 2e-7 * scale, (name, np.abs(r).max(), scale)
    assert res["crane"][1] > 10.0 and res["boom"][1] > 1e3  # real torques were checked


def test_boom_torque_is_mostly_its_weight():
    run = by.at_sea_run(t_end=60.0)
    p = run.parameters
    s = by.torque_summary(run)
    assert s["boom_gravity_moment_peak_kNm"] == pytest.approx(p["m3"] * p["g"] * p["c1"])
    gravity = -p["m3"] * p["g"] * p["c1"] * np.cos(run.boom_angle)
    w = 2 * math.pi / p["T_boom"]
    inertial = (p["J32"] + p["m3"] * p["c1"] ** 2) * p["A"] * w**2
    assert np.abs(run.torques["xi"] - gravity).max() < 1.3 * inertial
    assert s["boom_mean_kNm"] < 0 < s["crane_peak_kNm"]


def test_afloat_run_converges_at_fourth_order():
    runs = [by.at_sea_run(t_end=20.0, dt=dt, torques=False) for dt in (0.1, 0.05, 0.025, 0.0125)]
    dz = [np.abs(np.concatenate([a.x[-1], a.R[-1].ravel(), a.omega[-1]])
                 - np.concatenate([b.x[-1], b.R[-1].ravel(), b.omega[-1]])).max() for a, b in zip(runs, runs[1:])]
    orders = [math.log2(x / y) for x, y in zip(dz, dz[1:])]
    assert all(3.5 < o < 4.6 for o in orders), orders
    assert np.abs(np.einsum("nji,njk->nik", runs[-1].R, runs[-1].R) - np.eye(3)).max() < 1e-12


# ----------------------------------------------------------------------------- table, study, plots
def test_simplification_table_rows_are_the_runs():
    rows = by.simplification_table(t_end=30.0, keys=["no_offsets", "massless_crane"])
    assert [r["key"] for r in rows] == ["full", "no_offsets", "massless_crane"]
    full, flat, massless = rows
    assert full["roll_change_vs_full"] == 0.0
    assert flat["peak_roll_deg"] < 0.2 * full["peak_roll_deg"]
    assert abs(massless["roll_change_vs_full"]) < 0.1
    direct = by.at_sea_run({**by.afloat_parameters(), "m2": 0.0, "J21": 0.0, "J22": 0.0, "J23": 0.0}, t_end=30.0)
    assert massless["peak_roll_deg"] == pytest.approx(direct.peak("roll"), rel=1e-12)
    assert massless["peak_roll_deg"] / full["peak_roll_deg"] - 1 == pytest.approx(massless["roll_change_vs_full"])


def test_parameter_study_grid():
    study = by.parameter_study([0.1, 0.2], [0.0, 0.5], t_end=15.0)
    assert study.peak_roll_deg.shape == (2, 2) == study.peak_pitch_deg.shape
    single = by.at_sea_run(by.afloat_parameters(phi_rate=0.2, A=0.5), t_end=15.0)
    assert study.peak_roll_deg[1, 1] == pytest.approx(single.peak("roll"), rel=1e-12)
    assert study.peak_boom_torque_kNm[1, 1] == pytest.approx(np.abs(single.torques["xi"]).max(), rel=1e-12)
    assert np.all(study.peak_roll_deg > 0)


def test_plots_are_written(tmp_path):
    run = by.at_sea_run(t_end=10.0)
    rows = by.simplification_table(t_end=10.0, keys=["no_offsets"])
    study = by.parameter_study([0.1, 0.2], [0.0, 0.3], t_end=5.0)
    paths = [by.plot_torques(run, tmp_path / "tq.png"), by.plot_simplifications(rows, tmp_path / "simp.png"),
             by.plot_parameter_study(study, tmp_path / "study.png"),
             by.plot_parameter_study(by.parameter_study([0.1], [0.0], t_end=5.0), tmp_path / "line.png")]
    for path in paths:
        data = path.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000


def test_bad_input_is_refused_with_a_clear_message():
    with pytest.raises(rp.ReproductionError, match="unknown parameter 'GM'"):
        by.afloat_parameters(GM=1.0)
    with pytest.raises(rp.ReproductionError, match="finite number"):
        by.afloat_parameters(A=float("nan"))
    with pytest.raises(rp.ReproductionError, match="t_end"):
        by.at_sea_run(t_end=0.0)
    with pytest.raises(rp.ReproductionError, match="dt"):
        by.at_sea_run(t_end=1.0, dt=2.0)
    with pytest.raises(rp.ReproductionError, match="method"):
        by.at_sea_run(t_end=1.0, method="euler")
    with pytest.raises(rp.ReproductionError, match="unknown row"):
        by.simplification_table(keys=["no_waves"])
    with pytest.raises(rp.ReproductionError, match="at least one"):
        by.parameter_study([], [0.1])
    with pytest.raises(rp.ReproductionError, match="sinks"):
        by.box_hydrostatics(displacement=1e6)
    with pytest.raises(rp.ReproductionError, match="positive"):
        by.box_hydrostatics(length=-1.0)
    with pytest.raises(rp.ReproductionError, match="roll stiffness"):
        by.static_heel(0.5, by.afloat_parameters(hs=0.0))
    with pytest.raises(rp.ReproductionError, match="which"):
        by.at_sea_run(t_end=1.0).peak("heave")
    with pytest.raises(rp.ReproductionError, match="torques=False"):
        by.torque_summary(by.at_sea_run(t_end=1.0, torques=False))


def test_roll_natural_period_against_the_parallel_axis_closed_form():
    """T = 2π √(J/k): J the roll inertia about the common CM (parallel axes, the boom along the bow),
    k = g (Δ GMt − m2 z2 − m3 z3) (the raised weights lean over with the ship), for several GMt."""
    for GM in (1.5, 4.0, None):
        p = by.afloat_parameters() if GM is None else by.afloat_parameters(GMt=GM)
        z2, z3 = p["h3"], p["h3"] + p["d3"] + p["c3"]
        delta = p["m1"] + p["m2"] + p["m3"]
        J = (p["J11"] + p["J21"] + p["J31"] + p["m2"] * z2**2 + p["m3"] * z3**2
             - (p["m2"] * z2 + p["m3"] * z3) ** 2 / delta)
        k = p["g"] * (delta * p["GMt"] - p["m2"] * z2 - p["m3"] * z3)
        assert by.roll_natural_period(p) == pytest.approx(2 * math.pi * math.sqrt(J / k), rel=1e-8)
    with pytest.raises(by.ReproductionError, match="no positive roll stiffness"):
        by.roll_natural_period(by.afloat_parameters(hs=0.0))


def test_free_roll_oscillates_at_the_natural_period():
    """Released from a small roll with the crane and boom still, the ship rolls at roll_natural_period
    (zero crossings of the simulated roll; damping off, its shift of the period is second order)."""
    from mfm_sym.simulation import simulate

    p = by.afloat_parameters(phi_rate=0.0, A=0.0, c_roll=0.0, c_pitch=0.0, c_yaw=0.0, GMt=3.0)
    res = simulate(by.derived_at_sea(), t_end=30.0, dt=0.02, method="lie-rk4", parameters=p,
                   initial={"roll1": 1e-3}, energy=False)
    roll = res.roll_pitch_yaw("ship")[:, 0]
    up = np.flatnonzero((roll[:-1] < 0) & (roll[1:] >= 0))
    t_up = res.t[up] - roll[up] * (res.t[up + 1] - res.t[up]) / (roll[up + 1] - roll[up])
    assert len(t_up) >= 2
    assert np.mean(np.diff(t_up)) == pytest.approx(by.roll_natural_period(p), rel=2e-3)


def test_excitation_periods():
    e = by.excitation_periods({"phi_rate": 0.15, "T_boom": 20.0})
    w = 2 * math.pi / 20.0
    assert e == pytest.approx({"slewing": 2 * math.pi / 0.15, "luffing": 20.0, "luffing_harmonic": 10.0,
                               "harmonic_plus_slewing": 2 * math.pi / (2 * w + 0.15),
                               "harmonic_minus_slewing": 2 * math.pi / (2 * w - 0.15)})
    assert math.isinf(by.excitation_periods({"phi_rate": 0.0})["slewing"])


def test_roll_resonance_sweep_rows():
    rows = by.roll_resonance_sweep([3.0, 14.0], t_end=20.0)
    assert [r["GMt"] for r in rows] == [3.0, 14.0]
    for r in rows:
        assert r["amplification"] == pytest.approx(r["peak_roll_deg"] / r["static_heel_deg"])
        assert r["roll_period_s"] == pytest.approx(by.roll_natural_period(by.afloat_parameters(GMt=r["GMt"])))
    assert rows[0]["peak_roll_deg"] > rows[1]["peak_roll_deg"]


@needs_compiler
@pytest.mark.parametrize("method", ["lie-rk4", "midpoint", "rk4"])
def test_runs_in_c_equal_the_python_loop(method):
    """CompiledEquations.integrate, which at_sea_run and simplified_run use: the library's loop in C
    against integrate_fixed on the lambdified Eq. 61, from rest afloat and on the thesis's case."""
    eqs = by.compiled_at_sea(False)
    pv = eqs.parameter_vector(by.afloat_parameters())
    z0 = np.zeros(len(eqs.coordinates) + len(eqs.speeds))
    z0[3:12] = np.eye(3).reshape(-1)
    tc, zc = eqs.integrate(method, 0.0, 30.0, 0.05, z0, pv, backend="c")
    tp, zp = eqs.integrate(method, 0.0, 30.0, 0.05, z0, pv, backend="python")
    np.testing.assert_allclose(tc, tp, rtol=0, atol=1e-12)
    assert np.abs(zc - zp).max() <= 1e-12 * max(1.0, np.abs(zp).max())
    # the simplified model is chaotic over the thesis's 150 s (rounding grows to ~1e-6): 20 s here
    thesis = rp.compiled("rate")
    case = rp.thesis_grid_case(boom_motion="rate")
    pv = thesis.parameter_vector(case.parameters())
    z0 = np.concatenate([np.eye(3).reshape(-1), case.omega0])
    _, zc = thesis.integrate(method, case.t_start, 20.0, case.dt, z0, pv, backend="c")
    _, zp = thesis.integrate(method, case.t_start, 20.0, case.dt, z0, pv, backend="python")
    assert np.abs(zc - zp).max() <= 1e-11


@needs_compiler
def test_joint_forces_along_a_run_in_c_equal_python_and_the_one_state_call():
    """CompiledEquations.joint_forces_along (the motor torques of at_sea_run and the thesis's runs):
    the library's batch kernel against the lambdified batch and the one-state call at some samples."""
    eqs = by.compiled_at_sea(False)
    pv = eqs.parameter_vector(by.afloat_parameters())
    z0 = np.zeros(len(eqs.coordinates) + len(eqs.speeds))
    z0[3:12] = np.eye(3).reshape(-1)
    ts, zs = eqs.integrate("lie-rk4", 0.0, 20.0, 0.05, z0, pv)
    tc = eqs.joint_forces_along(ts, zs, pv, backend="c")
    tp = eqs.joint_forces_along(ts, zs, pv, backend="python")
    assert set(tc) == set(tp) == set(eqs.prescribed)
    nq = len(eqs.coordinates)
    for name in eqs.prescribed:
        scale = max(1.0, np.abs(tp[name]).max())
        assert tc[name].shape == ts.shape and np.abs(tp[name]).max() > 0
        assert np.abs(tc[name] - tp[name]).max() <= 1e-11 * scale
        for k in (0, 137, len(ts) - 1):
            one = eqs.joint_forces(ts[k], zs[k, :nq], zs[k, nq:], pv)[name]
            assert abs(one - tc[name][k]) <= 1e-11 * scale
    with pytest.raises(rp.ReproductionError, match="joint_forces_along: backend must be"):
        eqs.joint_forces_along(ts, zs, pv, backend="fortran")


def test_without_a_compiler_runs_stay_in_python(monkeypatch):
    eqs = rp.compiled("rate")
    case = rp.thesis_grid_case(boom_motion="rate")
    pv = eqs.parameter_vector(case.parameters())
    z0 = np.concatenate([np.eye(3).reshape(-1), case.omega0])
    monkeypatch.setenv("CC", "no-such-c-compiler")
    ta, za = eqs.integrate("midpoint", 0.0, 5.0, 0.05, z0, pv)
    tp, zp = eqs.integrate("midpoint", 0.0, 5.0, 0.05, z0, pv, backend="python")
    np.testing.assert_array_equal(ta, tp)
    np.testing.assert_array_equal(za, zp)
    with pytest.raises(rp.ReproductionError, match="backend must be 'auto', 'c' or 'python'"):
        eqs.integrate("midpoint", 0.0, 5.0, 0.05, z0, pv, backend="fortran")
