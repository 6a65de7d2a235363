"""Tests of mfm_sym.thesis.errata: each erratum's discrepancy is there, and its correction
satisfies the defining property (checked here independently where it can be)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from mfm_sym.lie import numeric as lnum
from mfm_sym.lie.symbolic import tilde
from mfm_sym.thesis import appendix_d as ad
from mfm_sym.thesis import errata as er


def test_erratum_validates_its_fields():
    with pytest.raises(ValueError, match="verdict"):
        er.Erratum("x", "here", "claim", "p", "c", {}, "maybe")
    with pytest.raises(ValueError, match="not a number"):
        er.Erratum("x", "here", "claim", "p", "c", {"k": "big"}, "confirmed")
    with pytest.raises(ValueError, match="n_states"):
        er.skew_matrix_eq14(n_states=0)


# --------------------------------------------------------------------------- a
def test_eq14_printed_matrix_is_not_skew_and_corrected_gives_the_cross_product():
    e = er.skew_matrix_eq14()
    assert e.verdict == "confirmed"
    assert e.evidence["printed_max_abs_of_W_plus_WT_over_max_abs_w"] > 0.5
    assert e.evidence["printed_max_rel_error_Wa_vs_cross"] > 0.5
    assert e.evidence["corrected_max_rel_error_Wa_vs_cross"] < 1e-14
    assert e.evidence["corrected_symbolic_residual_is_zero"] == 1.0
    assert e.evidence["printed_symbolic_residual_is_2_w2_a1"] == 1.0
    # independently: the printed third row (ω2, ω1, 0) gives (ω × a)_3 + 2 ω2 a1
    w, a = np.array([0.3, -1.2, 0.7]), np.array([2.0, 0.5, -1.0])
    printed = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [w[1], w[0], 0]])
    assert (printed @ a - np.cross(w, a))[2] == pytest.approx(2 * w[1] * a[0])
    assert np.allclose(np.array(tilde(sp.Matrix(w)), dtype=float) @ a, np.cross(w, a))


def test_sym_skew_of_appendix_d_is_right():
    e = er.sym_skew_appendix_d()
    assert e.verdict == "refuted"
    assert e.evidence["max_rel_error_vs_cross"] < 1e-14
    assert e.evidence["max_abs_of_S_plus_ST"] == 0.0


# --------------------------------------------------------------------------- b
def test_coded_boom_angle_is_not_the_integral_of_the_rate():
    e = er.boom_angle_integral()
    assert e.verdict == "confirmed"
    A, w = 1.414, 2 * 3.1416 * 0.05
    ts = sp.Symbol("t", positive=True)
    rate = A * sp.sin(w * ts)
    coded = -A * sp.cos(w * ts) / ts
    corrected = A / w * (1 - sp.cos(w * ts))
    assert sp.simplify(sp.diff(coded, ts) - rate) != 0
    assert sp.simplify(sp.diff(corrected, ts) - rate) == 0 and corrected.subs(ts, 0) == 0
    # the module's corrected angle is that expression, and differentiates to the rate
    for t in (0.5, 3.0, 77.0):
        assert er.boom_angle_integrated(t) == pytest.approx(float(corrected.subs(ts, t)), rel=1e-12)
    assert e.evidence["max_abs_rate_error_corrected_t_1_to_150"] < 1e-6
    assert e.evidence["max_abs_rate_error_coded_t_1_to_150"] > 0.5
    # the angle used at t = 0.01 s, and its blow-up near t = 0
    assert e.evidence["coded_angle_at_t_0.01"] == pytest.approx(-A * math.cos(w * 0.01) / 0.01)
    assert e.evidence["coded_angle_change_first_step_rad"] > 100
    assert e.evidence["coded_full_turns_between_0.01_and_1_s"] > 20
    assert e.evidence["coded_rate_at_t_1"] == pytest.approx(
        A * w * math.sin(w) + A * math.cos(w), rel=1e-6
    )


# --------------------------------------------------------------------------- c
def test_elementwise_products_differ_from_the_intended_matrix_products():
    e = er.elementwise_products(n_states=30, seed=3)
    ev = e.evidence
    assert e.verdict == "confirmed"
    assert (ev["omega2_shape_rows"], ev["omega2_shape_cols"]) == (3, 3)
    assert (ev["omega3_shape_rows"], ev["omega3_shape_cols"]) == (3, 3)
    for key in ("omega2_coded_max_rel_error", "omega2_R21_times_w_without_transpose_max_rel_error",
                "omega3_coded_max_rel_error", "B13_15_cols4_6_coded_max_rel_error"):
        assert ev[key] > 0.1, key
    assert ev["B13_15_max_abs_with_zero_offsets"] == 0.0
    assert ev["column_assignments_that_raise_size_mismatch"] == 3
    assert ev["times_3x3_by_3x1_raises_before_R2016b"] == 1.0
    # the printed f1-f3 are the intended products with free joints, not the coded omega^(3)
    assert ev["f123_vs_free_joints_intended_rel"] < 1e-2
    assert ev["f123_vs_free_joints_coded_omega3_rel"] > 0.3


def test_coded_omega3_first_column_by_hand():
    """O3(:,1) = R31(:,1).*w + dphi*R32(:,3) + dzeta*e2, against Eq. 28."""
    phi, xi, dphi, dxi = 0.4, -0.9, 0.15, 0.8
    w = np.array([0.2, -0.5, 0.3])
    R21, R32 = lnum.rot3(phi), lnum.rot2(xi)
    R31 = R21 @ R32
    used = lnum.untilde(ad.sym_skew_as_coded(ad.coded_omega3(R31, R32, w.reshape(3, 1), dphi, dxi)))
    by_hand = R31[:, 0] * w + dphi * R32[:, 2] + dxi * np.array([0, 1.0, 0])
    assert np.allclose(used, by_hand)
    intended = R31.T @ w + dphi * R32.T @ np.array([0, 0, 1.0]) + dxi * np.array([0, 1.0, 0])
    assert np.linalg.norm(used - intended) > 0.1
    # the intended omega^(3) is the angular velocity of R1 R31 (finite differences, R1 = I)
    h = 1e-6
    Rp = lnum.rot3(phi + h * dphi) @ lnum.rot2(xi + h * dxi)
    Rm = lnum.rot3(phi - h * dphi) @ lnum.rot2(xi - h * dxi)
    w_fd = lnum.untilde(R31.T @ (Rp - Rm) / (2 * h))
    # with R1 = I, omega^(1) = 0 in this check
    assert np.allclose(intended - R31.T @ w, w_fd, atol=1e-8)


# --------------------------------------------------------------------------- d
def test_eq63_axes():
    e = er.ship_inertia_axes()
    ev = e.evidence
    assert e.verdict == "confirmed"
    # an independent integration over the cuboid: length 85 along e1, width 22 along e2, height 10 along e3
    n = 60
    m = 4100.0
    grid = [(np.arange(n) + 0.5) / n * L - L / 2 for L in (85.0, 22.0, 10.0)]
    x2, y2, z2 = (np.mean(g**2) for g in grid)  # midpoint rule for ∫ s² ds / L
    J = (m * (y2 + z2), m * (x2 + z2), m * (x2 + y2))
    assert (ev["corrected_J1"], ev["corrected_J2"], ev["corrected_J3"]) == pytest.approx(J, rel=1e-3)
    assert ev["printed_J1"] == pytest.approx(m * (10**2 + 85**2) / 12)
    # the printed values are the corrected ones of another axis
    assert ev["printed_J1_minus_corrected_J2"] == 0 and ev["printed_J3_minus_corrected_J1"] == 0
    assert ev["roll_inertia_printed_over_corrected"] > 10
    assert ev["f3_coefficient_printed"] == pytest.approx(-0.658, abs=5e-4)  # f3 of appendix D
    assert ev["f3_coefficient_corrected"] == pytest.approx((J[0] - J[1]) / J[2], rel=1e-3)


# --------------------------------------------------------------------------- e
def test_boom_inertia_is_not_tonne_metre_squared():
    e = er.boom_inertia_plausibility()
    ev = e.evidence
    m = 78 + 3.8 + 3.4
    assert e.verdict == "confirmed"
    assert ev["cuboid_transverse_J_L_outreach_t_m2"] == pytest.approx(m * (23.899**2 + 4) / 12)
    assert ev["printed_J32_t_m2"] / ev["cuboid_transverse_J_L_twice_outreach_t_m2"] > 500
    assert ev["rod_length_for_printed_J32_if_t_m2"] > 1000
    # the kg·m² reading gives a length between the outreach and twice the outreach
    assert 23.899 < ev["rod_length_for_printed_J32_if_kg_m2"] < 2 * 23.899
    L = ev["rod_length_for_printed_J32_if_kg_m2"]
    assert m * L**2 / 12 == pytest.approx(1.1800369e7 / 1000, rel=1e-9)
    assert ev["printed_J32_over_printed_ship_roll_J11"] > 1  # an 85 t boom out-weighing a 4100 t ship
    with pytest.raises(ValueError, match="cross_section"):
        er.boom_inertia_plausibility(cross_section=0)


# --------------------------------------------------------------------------- f
def test_boom_amplitude():
    e = er.boom_amplitude()
    ev = e.evidence
    A, w = 1.414, 2 * 3.1416 * 0.05
    assert e.verdict == "confirmed"
    assert ev["A_in_degrees"] == pytest.approx(81.0, abs=0.05)
    assert ev["code_angle_amplitude_A_over_omega_rad"] == pytest.approx(A / w)
    assert ev["code_angle_amplitude_deg"] > 180  # the boom would turn through the crane
    assert ev["js_angle_range_deg_low"] == pytest.approx(0.0, abs=0.05)
    assert ev["js_angle_range_deg_high"] == pytest.approx(81.0, abs=0.05)
    # the plausible (JS) profile: its rate is the derivative of its angle
    h = 1e-6
    for t in (1.0, 6.0, 13.0):
        d = (er.js_get_ship_angles(t + h)["zetat"] - er.js_get_ship_angles(t - h)["zetat"]) / (2 * h)
        assert d == pytest.approx(er.js_get_ship_angles(t)["dzetat"], rel=1e-6)


# --------------------------------------------------------------------------- g (appendix D)
def test_duplicate_syms():
    e = er.duplicate_syms_declaration()
    assert e.verdict == "confirmed"
    assert e.evidence["duplicate_names"] == 1 and e.evidence["declares_ddphi3"] == 0
    fixed = er.duplicate_syms_declaration(e.corrected)
    assert fixed.verdict == "refuted" and fixed.evidence["declares_ddphi3"] == 1
    with pytest.raises(ValueError, match="no names"):
        er.duplicate_syms_declaration("syms")


def test_rk4_stage_times_make_the_printed_scheme_first_order():
    e = er.rk4_stage_times()
    ev = e.evidence
    assert e.verdict == "confirmed"
    assert ev["as_printed_observed_order"] == pytest.approx(1.0, abs=0.2)
    assert ev["classical_observed_order"] == pytest.approx(4.0, abs=0.3)
    assert ev["as_printed_error_dt_0.05"] > 1e3 * ev["classical_error_dt_0.05"]
    assert ev["full_run_max_abs_diff_w1"] > 1e-4
    with pytest.raises(ValueError, match="window"):
        er.rk4_stage_times(window=(5.0, 1.0))


def test_pi_as_3_1416_is_immaterial():
    e = er.pi_as_3_1416()
    assert e.verdict == "refuted"
    assert e.evidence["relative_error_of_omega"] == pytest.approx((3.1416 - math.pi) / math.pi)
    assert 0 < e.evidence["max_rate_error_over_amplitude"] < 1e-3


def test_harmonic_boom_rate_has_an_acceleration():
    e = er.boom_acceleration_not_zero()
    assert e.verdict == "confirmed"
    A, w = 1.414, 2 * 3.1416 * 0.05
    # d/dt A sin(wt) = A w cos(wt): its largest value on the grid is A w (cos = 1 near t = 0)
    assert e.evidence["max_abs_boom_acceleration_rad_s2"] == pytest.approx(A * w, rel=1e-4)
    assert e.evidence["stated_acceleration"] == 0.0


def test_boom_outreach_along_the_pitch_axis_never_moves():
    e = er.boom_outreach_axis()
    assert e.verdict == "confirmed"
    assert e.evidence["travel_of_e2_outreach_over_0_81_deg_m"] < 1e-12
    assert e.evidence["travel_of_e1_outreach_over_0_81_deg_m"] == pytest.approx(
        2 * 23.899 * math.sin(math.radians(81) / 2), rel=1e-9
    )


# --------------------------------------------------------------------------- g (appendix E)
def test_js_crane_rate_constant():
    e = er.js_crane_rate_constant(gui_crane_rate=0.5)
    assert e.verdict == "confirmed"
    assert e.evidence["d_phit_dt"] == pytest.approx(0.5)
    assert e.evidence["rate_mismatch"] == pytest.approx(0.2)
    assert e.evidence["js_default_over_thesis_rate"] == pytest.approx(2.0)
    assert er.js_crane_rate_constant(gui_crane_rate=0.3).evidence["rate_mismatch"] == pytest.approx(0.0, abs=1e-8)


def test_js_damping_removes_energy_the_equations_conserve():
    e = er.js_velocity_damping(seconds=5.0)
    ev = e.evidence
    assert e.verdict == "confirmed"
    assert ev["energy_ratio_without_factor"] == pytest.approx(1.0, abs=1e-8)
    frames = round(5.0 / 0.016)
    # torque-free: the RK4 step keeps the energy, the factor scales it by 0.99² per frame
    assert ev["energy_ratio_with_factor"] == pytest.approx(0.99 ** (2 * frames), rel=1e-4)
    assert ev["factor_per_second"] == pytest.approx(0.99 ** (1 / 0.016))


def test_js_rk4_is_classical():
    """On ẏ = t the classical RK4 is exact for one step; stages at t only would give t·dt."""
    y = er.js_rk4([0.0], 0.5, 2.0, lambda a, dq, t: t)
    assert y[0] == pytest.approx(2.0 * 0.5 + 0.5**2 / 2)


def test_js_boom_period_is_read_correctly():
    e = er.js_boom_period()
    assert e.verdict == "refuted"
    assert e.evidence["default_frequency_hz"] == e.evidence["thesis_frequency_hz"]
    assert e.evidence["max_abs_dzetat_minus_d_zetat_dt"] < 1e-6
    with pytest.raises(ValueError, match="period"):
        er.js_get_ship_angles(1.0, boom2=0.0)


def test_js_rotation_update_leaves_so3_and_the_fix_does_not():
    e = er.js_rotation_update(seconds=60.0)
    ev = e.evidence
    assert e.verdict == "confirmed"
    assert ev["js_orthogonality_error"] > 1e-3 and ev["js_determinant"] > 1.001
    assert ev["fixed_orthogonality_error"] < 1e-11 and ev["fixed_max_abs_error_vs_exp"] < 1e-11
    # one step by hand: the JS update is I + c2 W + c3 c2² W²
    w, dt = np.array([0.3, -0.2, 0.4]), 0.016
    n = np.linalg.norm(w)
    c2, c3 = math.sin(dt * n) / n, (1 - math.cos(dt * n)) / n**2
    W = lnum.tilde(w)
    assert np.allclose(er.js_get_rot_mat(np.eye(3), -w, dt), np.eye(3) - c2 * W + c3 * c2**2 * W @ W)
    assert np.allclose(er.js_get_rot_mat(np.eye(3), w, dt), np.eye(3) + c2 * W + c3 * c2**2 * W @ W)  # ‖ω‖ flipped
    assert np.allclose(er.js_get_rot_mat(np.eye(3), w, dt, in_place_helpers=False), lnum.exp_so3(w, dt))


def test_js_norm_sign_flip_is_harmless():
    e = er.js_norm_sign_flip()
    assert e.verdict == "refuted"
    assert e.evidence["max_abs_diff_vs_exp_with_flip"] < 1e-14
    assert e.evidence["nan_at_zero_rate"] == 1.0


def test_js_euler_angles_mirror_the_motion():
    e = er.js_euler_angles()
    assert e.verdict == "confirmed"
    assert e.evidence["max_abs_shown_minus_R"] > 0.1
    assert e.evidence["max_abs_shown_minus_DRD"] < 1e-12
    assert e.evidence["corrected_max_abs_error"] < 1e-12
    # by hand: three.js 'XYZ' is Rx Ry Rz, and the JS gives back (-x, y, -z)
    x, y, z = 0.3, -0.2, 0.5
    R = lnum.rot1(x) @ lnum.rot2(y) @ lnum.rot3(z)
    assert np.allclose(er.js_rot_mat_to_angle(R), [-x, y, -z])


def test_js_restoring_moment_lever_arm():
    e = er.js_restoring_moment()
    ev = e.evidence
    assert e.verdict == "confirmed"
    k = 4100 * 9.81 * 85
    assert ev["roll_stiffness_kN_m_per_rad"] == pytest.approx(k)
    J1 = 4100 * (22**2 + 10**2) / 12
    assert ev["implied_roll_period_s_corrected_J1"] == pytest.approx(2 * math.pi * math.sqrt(J1 / k))
    assert ev["implied_roll_period_s_corrected_J1"] < 3  # far shorter than any ship's roll period


def test_all_errata_runs_and_names_are_unique():
    items = er.all_errata()
    names = [e.name for e in items]
    assert len(names) == len(set(names)) >= 19
    assert {e.verdict for e in items} <= {"confirmed", "refuted", "partly"}
    for e in items:
        assert e.claim and e.printed and e.corrected and e.where and e.evidence


def test_module_docstring_lists_every_erratum_and_nothing_left_to_add():
    import inspect

    errata = er
    doc = errata.__doc__
    functions = [n for n in errata.__all__ if callable(getattr(errata, n))
                 and inspect.signature(getattr(errata, n)).return_annotation in ("Erratum", errata.Erratum)]
    assert len(functions) >= 24
    missing = [n for n in functions if f":func:`{n}`" not in doc]
    assert not missing, missing
    assert "to be added" not in doc and "What remains" not in doc
