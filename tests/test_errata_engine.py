"""Tests of the errata that need the derivation engine (mfm_sym.thesis.errata, items h–l):
each discrepancy is there, and the corrected version satisfies its defining property, checked
here by an independent computation where one is possible."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy.linalg import expm

from mfm_sym.thesis import errata as er
from mfm_sym.thesis import reproduction as rp
from mfm_sym.thesis.parameters import model_parameters

E1, E2, E3 = np.eye(3)


def tilde(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def rot2(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rate_motion(tk):
    """φ, φ̇, ξ, ξ̇ for φ̇ = 0.15, ξ̇ = 1.414 sin(2π 0.05 t), ξ(0) = 0."""
    w = 2 * math.pi * 0.05
    return 0.15 * tk, 0.15, 1.414 / w * (1 - math.cos(w * tk)), 1.414 * math.sin(w * tk)


def omega_dot_by_momentum_fd(tk, w, J1, J3, h=1e-4):
    """ω̇ that makes dH/dt = 0, H = R^(1)(J^(1) ω + R^(3/1) J^(3) ω^(3)), by central differences
    in time of H along R^(1)(τ) = exp(τ ω̃), ω(τ) = ω + a τ (dH/dt is affine in a)."""
    def H(tau, a):
        R1 = expm(tau * tilde(w))
        phi, dphi, xi, dxi = rate_motion(tk + tau)
        R31 = rot3(phi) @ rot2(xi)
        ww = w + a * tau
        w3 = R31.T @ ww + rot2(xi).T @ E3 * dphi + E2 * dxi
        return R1 @ (J1 @ ww + R31 @ J3 @ w3)

    def dH(a):
        return (H(h, a) - H(-h, a)) / (2 * h)

    c = dH(np.zeros(3))
    G = np.column_stack([dH(e) - c for e in np.eye(3)])
    return np.linalg.solve(G, -c)


def check_erratum(e: er.Erratum, name: str, verdict: str) -> None:
    assert e.name == name and e.verdict == verdict
    assert e.claim and e.printed and e.corrected and e.where
    assert all(math.isfinite(v) for v in e.evidence.values())


# ----------------------------------------------------------------------------- h
def test_printed_yaw_equation_lacks_the_boom():
    e = er.yaw_equation_with_boom(n_states=8, seed=3)
    check_erratum(e, "yaw_equation_with_boom", "confirmed")
    ev = e.evidence
    for tag, off in (("printed_inertia", 0.5), ("corrected_inertia", 0.01)):
        # exact for free joints (the thesis's solve) …
        assert ev[f"{tag}_free_joints_yaw_minus_printed_max_rel"] < 1e-10
        # … but not for the prescribed model, whose rows satisfy the momentum balance
        assert ev[f"{tag}_prescribed_vs_momentum_balance_max_rel"] < 1e-10
        assert ev[f"{tag}_printed_yaw_vs_momentum_balance_rms_rel"] > off
        assert ev[f"{tag}_prescribed_yaw_at_rest_max_abs"] > 1e-5
    assert ev["printed_inertia_prescribed_yaw_minus_printed_rms_over_printed_rms"] > 5.0
    assert ev["missing_terms_vanish_without_boom"] == 1.0 and ev["missing_terms_are_linear_in_J3"] == 1.0
    assert ev["missing_terms_count"] > 10


def test_momentum_balance_formula_agrees_with_an_independent_finite_difference():
    p = model_parameters("printed", "tonne_m2")
    J1 = np.diag([p["J11"], p["J12"], p["J13"]])
    J3 = np.diag([p["J31"], p["J32"], p["J33"]])
    eqs = rp.compiled("rate")
    pv = eqs.parameter_vector(rp.Case().parameters())
    rng = np.random.default_rng(8)
    for _ in range(4):
        tk = float(rng.uniform(1.0, 150.0))
        w = rng.normal(size=3) * 0.1
        fd = omega_dot_by_momentum_fd(tk, w, J1, J3)
        phi, dphi, xi, dxi = rate_motion(tk)
        ddxi = 1.414 * 2 * math.pi * 0.05 * math.cos(2 * math.pi * 0.05 * tk)
        analytic = er.omega_dot_from_momentum_balance(w, J1, J3, phi, dphi, 0.0, xi, dxi, ddxi)
        engine = eqs.accelerations(tk, np.eye(3).reshape(-1), w, pv)
        scale = np.abs(fd).max()
        assert np.abs(analytic - fd).max() < 1e-6 * scale
        assert np.abs(engine - fd).max() < 1e-6 * scale
        # the printed yaw rate is far off
        printed3 = (p["J11"] - p["J12"]) / p["J13"] * w[0] * w[1]
        assert abs(printed3 - fd[2]) > 0.05 * abs(fd[2])


def test_missing_yaw_terms_contain_the_boom_rates():
    missing = er.yaw_row_missing_terms()
    names = {s.name for s in missing.free_symbols}
    assert {"J31", "J32", "J33", "xi", "xi_dot", "phi", "phi_dot", "phi_ddot"} <= names
    # with the ship at rest and the boom horizontal (ξ = 0) the row reduces to the boom's yaw
    # acceleration J33 (ω̇3 + φ̈) … plus nothing else from J31, J32
    w = {sp.Symbol(f"omega1_{k}", real=True): 0 for k in (1, 2, 3)}
    w.update({sp.Symbol(f"omega1_{k}_dot", real=True): 0 for k in (1, 2)})
    red = sp.simplify(missing.xreplace(w).xreplace({sp.Symbol("xi", real=True): 0}))
    J33, wd3, pdd = (sp.Symbol(n, real=True) for n in ("J33", "omega1_3_dot", "phi_ddot"))
    assert sp.simplify(red - J33 * (wd3 + pdd)) == 0


# ----------------------------------------------------------------------------- i
def test_thesis_equations_are_free_joints_not_prescribed_ones():
    e = er.free_versus_prescribed_joints(n_states=8, seed=4)
    check_erratum(e, "free_versus_prescribed_joints", "confirmed")
    ev = e.evidence
    assert ev["f123_vs_engine_free_joints_rel"] < 1e-2  # the printed f1–f3, to their 3 digits
    assert ev["f123_vs_engine_prescribed_rel"] > 0.3
    assert ev["prescribed_from_free_model_vs_simplified_model_max_rel"] < 1e-10
    # the prescribed path is not a motion of the free joints
    assert ev["free_joint_phi_ddot_on_prescribed_path_max_abs"] > 1e-2
    assert ev["free_joint_xi_ddot_error_on_prescribed_path_max_abs"] > 1e-2
    for k in (1, 2, 3):
        assert ev[f"run_omega{k}_max_abs_diff"] > 0.1
    assert ev["run_free_reading_angular_momentum_drift_rel"] > 100 * ev["run_prescribed_angular_momentum_drift_rel"]
    assert ev["run_peak_boom_torque_kNm"] > ev["corrected_inertia_peak_boom_torque_kNm"] > 1e3
    assert ev["corrected_inertia_peak_crane_torque_kNm"] > 1e2


# ----------------------------------------------------------------------------- j
def test_figures_4_to_6_are_not_the_prescribed_motion():
    e = er.figures_4_to_6_versus_correct()
    check_erratum(e, "figures_4_to_6_versus_correct", "confirmed")
    ev = e.evidence
    for k in (1, 2, 3):
        assert ev[f"same_inputs_omega{k}_peak_correct_rad_s"] > 5 * ev[f"same_inputs_omega{k}_peak_thesis_rad_s"]
        assert ev[f"same_inputs_omega{k}_max_abs_diff_rad_s"] > 0.5 * ev[f"same_inputs_omega{k}_peak_correct_rad_s"]
        assert ev[f"corrected_inertia_omega{k}_max_abs_diff_rad_s"] > 0.05
    assert ev["thesis_angular_momentum_drift_rel"] > 1.0
    assert ev["correct_lie_rk4_angular_momentum_drift_rel"] < 1e-3
    assert ev["correct_lie_rk4_angular_momentum_drift_rel"] < ev["correct_angular_momentum_drift_rel"]


# ----------------------------------------------------------------------------- k
def eq33_boom_rows(R1, phi, xi, h, d):
    """[I3, B52, B53, B54] of Eq. 33 with s^(2/1) = h, s^(3/2) = d (the intended * products)."""
    R21, R32 = rot3(phi), rot2(xi)
    R31 = R21 @ R32
    S21, S32 = tilde(h), tilde(d)
    B52 = R1 @ R31 @ S32.T @ R31.T + R1 @ R21 @ S21.T @ R21.T + R1 @ S21.T
    B53 = R1 @ R31 @ S32.T @ R32.T @ E3 + R1 @ R21 @ S21.T @ E3
    B54 = R1 @ R31 @ S32.T @ E2
    return np.hstack([np.eye(3), B52, B53[:, None], B54[:, None]])


def test_eq30_is_the_velocity_of_appendix_F_geometry_not_of_eq24():
    e = er.boom_velocity_eq30(n_states=3, seed=2)
    check_erratum(e, "boom_velocity_eq30", "partly")
    ev = e.evidence
    assert ev["eq33_boom_rows_vs_appendix_F_model_max_rel"] < 1e-12
    assert ev["eq33_crane_rows_vs_engine_max_rel"] < 1e-12
    assert ev["eq33_boom_rows_vs_eq24_model_max_rel"] > 0.1
    assert ev["appendix_F_hinge_height_above_ship_cm_m"] == pytest.approx(2 * 13.208)
    # independently: differentiate the boom CM's position of each construction along a motion
    rng = np.random.default_rng(7)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    R1 = Q if np.linalg.det(Q) > 0 else -Q
    x1, h, d = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
    phi, xi = 0.7, -0.4
    qd = rng.normal(size=8)  # ẋ^(1), ω^(1), φ̇, ξ̇

    def positions(tau):
        Rt = R1 @ expm(tau * tilde(qd[3:6]))
        R21, R32 = rot3(phi + qd[6] * tau), rot2(xi + qd[7] * tau)
        base = x1 + qd[:3] * tau + Rt @ h
        return base + Rt @ R21 @ h + Rt @ R21 @ R32 @ d, base + Rt @ R21 @ d  # appendix F, Eq. 24

    step = 1e-5
    vF, v24 = ((a - b) / (2 * step) for a, b in zip(positions(step), positions(-step)))
    eq33 = eq33_boom_rows(R1, phi, xi, h, d) @ qd
    assert np.abs(eq33 - vF).max() < 1e-8 * np.abs(vF).max()
    assert np.abs(eq33 - v24).max() > 0.05 * np.abs(v24).max()


# ----------------------------------------------------------------------------- l
def test_zero_offsets_are_not_a_small_simplification():
    e = er.zero_offsets_justification()
    check_erratum(e, "zero_offsets_justification", "confirmed")
    ev = e.evidence
    assert ev["peak_roll_ratio_without_over_with"] < 0.2
    # with offsets the roll is the boom's weight heeling the ship: about the quasi-static heel
    assert 0.8 < ev["peak_roll_deg_with_offsets"] / ev["quasi_static_heel_boom_abeam_deg"] < 2.0
    # the boom motor then mostly holds the boom's weight
    assert 0.9 < ev["peak_boom_torque_kNm_with_offsets"] / ev["boom_weight_moment_kNm"] < 1.2
    assert ev["peak_boom_torque_kNm_without_offsets"] < 0.2 * ev["peak_boom_torque_kNm_with_offsets"]
    # pinning the CM (Eq. 62), by contrast, changes the roll by a few per cent at most
    assert abs(ev["pinned_cm_peak_roll_change_rel"]) < 0.05
    with pytest.raises(ValueError, match="t_end"):
        er.zero_offsets_justification(t_end=0)


def test_engine_errata_lists_items_h_to_l():
    import inspect

    src = inspect.getsource(er.engine_errata)
    for name in ("yaw_equation_with_boom", "free_versus_prescribed_joints", "figures_4_to_6_versus_correct",
                 "boom_velocity_eq30", "zero_offsets_justification"):
        assert f"{name}()" in src and name in er.__all__


def test_bad_counts_are_refused():
    with pytest.raises(ValueError, match="n_states"):
        er.yaw_equation_with_boom(n_states=0)
    with pytest.raises(ValueError, match="n_states"):
        er.free_versus_prescribed_joints(n_states=-1)
    with pytest.raises(ValueError, match="n_states"):
        er.boom_velocity_eq30(n_states=1.5)  # type: ignore[arg-type]
