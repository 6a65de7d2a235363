"""Errata of the thesis, each with its numerical evidence (items a–g without, h–l with the derivation engine).

Every function returns an :class:`Erratum`: the ``claim`` tested (the suspected error), what
is ``printed``, what is ``corrected``, the ``evidence`` (named numbers) and a ``verdict``:
``"confirmed"`` (the printed item is wrong as claimed), ``"refuted"`` (it is right, or the
effect is immaterial) or ``"partly"``. :func:`all_errata` runs them all.

>>> from mfm_sym.thesis.errata import ship_inertia_axes
>>> e = ship_inertia_axes()
>>> e.verdict, round(e.evidence["corrected_J1"])      # 4100 t × (22² + 10²) m² / 12
('confirmed', 199533)

======================================  =====================================================
function                                item
======================================  =====================================================
:func:`skew_matrix_eq14`                a. Eq. 14's third row (ω2, ω1, 0)
:func:`sym_skew_appendix_d`             a. appendix D ``symSkew``
:func:`boom_angle_integral`             b. ``zeta2(t) = -A*cos(w*t)/t``
:func:`elementwise_products`            c. ``.*`` where matrix products are meant
:func:`ship_inertia_axes`               d. Eq. 63's axes
:func:`boom_inertia_plausibility`       e. J^(3) = 1.18e5, 1.18e7, 1.17e7 "tonne·m²"
:func:`boom_amplitude`                  f. A = 1.414 "radians"
:func:`duplicate_syms_declaration`      g. ``syms phi3(t) dphi3(t) dphi3(t)``
:func:`rk4_stage_times`                 g. every RK4 stage at t(i−1)
:func:`pi_as_3_1416`                    g. ``w = 2*3.1416*f``
:func:`boom_acceleration_not_zero`      g. "harmonic rate and … no angular acceleration" (Eq. 65)
:func:`boom_outreach_axis`              g. the outreach comment at ``d32`` (the pitch axis)
:func:`js_crane_rate_constant`          g. Dynamics.js ``dphit: 0.3``
:func:`js_velocity_damping`             g. Dynamics.js ``dq[i] = … * 0.99`` every frame
:func:`js_boom_period`                  g. Dynamics.js ``2*Math.PI / guiParams.Boom2``
:func:`js_rotation_update`              g. Dynamics.js ``getRotMat`` (in-place matrix helpers)
:func:`js_norm_sign_flip`               g. Dynamics.js ``if (w1*w2*w3 < 0) wNorm = -wNorm``
:func:`js_euler_angles`                 g. Dynamics.js ``rotMatToAngle``
:func:`js_restoring_moment`             g. Dynamics.js ``getMoments``
======================================  =====================================================

Textual slips with nothing to compute (recorded here only): Eq. 14 writes ė^(1) = e^(1) ω̃ =
[matrix], dropping e^(1) on the right, and Eq. 15 writes ω̃ where the column ω is meant;
Eq. 58 lacks the transpose on the second {δX̃}; section 4 says "f is set to be 0.05 second"
(f is a frequency, 0.05 Hz), "ξ̇ can be obtained from Eq. (60)" (Eq. 70 is meant), "Equation
(59) will be solved" and "substituting … back into Eq. (54)" (what is solved is Eq. 66, the
reduced Eq. 61); appendix C announces the rates "about the third, first and second axis,
respectively" but lists them in the order 1, 2, 3, and refers to "Eqn. (62)" for the full
equations (Eq. 61); Eq. 30 says the boom and crane centres of mass coincide while Eq. 24 and
appendix F give the boom an offset; the appendix D comment "Boom from crane (x-axis)" sits over
a rotation about e2.

Items that need the derivation engine (h–l) are further down (:func:`engine_errata` runs them):

======================================  =====================================================
function                                item
======================================  =====================================================
:func:`yaw_equation_with_boom`          h. the yaw equation ω̇3 = (J11 − J12) ω1 ω2 / J13
:func:`free_versus_prescribed_joints`   i. free crane and boom joints where the text prescribes them
:func:`figures_4_to_6_versus_correct`   j. Figures 4–6 against the correct solution
:func:`boom_velocity_eq30`              k. Eq. 30 and the [B] of Eq. 33 against appendix F
:func:`zero_offsets_justification`      l. the zero offsets of section 4
======================================  =====================================================

With the printed inertias the correct motion is chaotic; how long the fixed-step runs behind
item j can be trusted is measured in :mod:`mfm_sym.thesis.chaos`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Literal

import numpy as np
import sympy as sp

from ..lie import numeric as lnum
from ..lie.symbolic import tilde as tilde_sym
from . import appendix_d as ad
from .parameters import OMEGA, OMEGA_AS_CODED, THESIS, ship_inertia

__all__ = [
    "Erratum",
    "all_errata",
    "boom_angle_integrated",
    "skew_matrix_eq14",
    "sym_skew_appendix_d",
    "boom_angle_integral",
    "elementwise_products",
    "ship_inertia_axes",
    "boom_inertia_plausibility",
    "boom_amplitude",
    "duplicate_syms_declaration",
    "rk4_stage_times",
    "pi_as_3_1416",
    "boom_acceleration_not_zero",
    "boom_outreach_axis",
    "js_get_ship_angles",
    "js_rk4",
    "js_get_rot_mat",
    "js_rot_mat_to_angle",
    "euler_xyz",
    "js_crane_rate_constant",
    "js_velocity_damping",
    "js_boom_period",
    "js_rotation_update",
    "js_norm_sign_flip",
    "js_euler_angles",
    "js_restoring_moment",
]

Verdict = Literal["confirmed", "refuted", "partly"]
_VERDICTS = ("confirmed", "refuted", "partly")


@dataclass(frozen=True)
class Erratum:
    """One erratum: the claim tested, printed and corrected forms, evidence and verdict."""

    name: str
    where: str
    claim: str
    printed: str
    corrected: str
    evidence: dict[str, float] = field(default_factory=dict)
    verdict: Verdict = "confirmed"

    def __post_init__(self) -> None:
        if self.verdict not in _VERDICTS:
            raise ValueError(f"Erratum {self.name!r}: verdict must be one of {_VERDICTS}, got {self.verdict!r}")
        clean: dict[str, float] = {}
        for key, value in self.evidence.items():
            try:
                clean[key] = float(value)
            except (TypeError, ValueError):
                raise ValueError(f"Erratum {self.name!r}: evidence {key!r} is not a number: {value!r}") from None
        object.__setattr__(self, "evidence", clean)


def _rng(seed: int | np.random.Generator) -> np.random.Generator:
    return seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)


def _check_count(n: int, where: str) -> None:
    if not (isinstance(n, int) and n >= 1):
        raise ValueError(f"{where}: n_states must be a positive integer, got {n!r}")


def _random_rotation(rng: np.random.Generator) -> np.ndarray:
    return lnum.exp_so3(rng.normal(size=3))


_E1, _E2, _E3 = np.eye(3)


# =========================================================================== a
def _printed_skew_eq14(w: np.ndarray) -> np.ndarray:
    """Eq. 14 as printed: third row (ω2, ω1, 0)."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [w[1], w[0], 0.0]])


def skew_matrix_eq14(n_states: int = 50, seed: int | np.random.Generator = 0) -> Erratum:
    """a. Eq. 14 prints the third row of ω̃^(1) as (ω2, ω1, 0); it must be (−ω2, ω1, 0)."""
    _check_count(n_states, "skew_matrix_eq14")
    rng = _rng(seed)
    skew_defect = cross_err_printed = cross_err_corrected = 0.0
    for _ in range(n_states):
        w, a = rng.normal(size=3), rng.normal(size=3)
        scale = np.linalg.norm(w) * np.linalg.norm(a)
        P = _printed_skew_eq14(w)
        C = np.array(tilde_sym(sp.Matrix(w)), dtype=float)
        skew_defect = max(skew_defect, np.abs(P + P.T).max() / np.abs(w).max())
        cross_err_printed = max(cross_err_printed, np.linalg.norm(P @ a - np.cross(w, a)) / scale)
        cross_err_corrected = max(cross_err_corrected, np.linalg.norm(C @ a - np.cross(w, a)) / scale)
    w_s, a_s = sp.Matrix(sp.symbols("omega1:4", real=True)), sp.Matrix(sp.symbols("a1:4", real=True))
    residual_corrected = sp.simplify(tilde_sym(w_s) * a_s - w_s.cross(a_s))
    P_s = sp.Matrix([[0, -w_s[2], w_s[1]], [w_s[2], 0, -w_s[0]], [w_s[1], w_s[0], 0]])
    residual_printed = sp.expand(P_s * a_s - w_s.cross(a_s))
    return Erratum(
        name="skew_matrix_eq14",
        where="section 3, Eq. 14",
        claim="The printed ω̃^(1) is not skew-symmetric and does not give ω × a.",
        printed="[[0, −ω3, ω2], [ω3, 0, −ω1], [ω2, ω1, 0]]",
        corrected="[[0, −ω3, ω2], [ω3, 0, −ω1], [−ω2, ω1, 0]] (mfm_sym.lie.symbolic.tilde)",
        evidence={
            "printed_max_abs_of_W_plus_WT_over_max_abs_w": skew_defect,
            "printed_max_rel_error_Wa_vs_cross": cross_err_printed,
            "corrected_max_rel_error_Wa_vs_cross": cross_err_corrected,
            # the printed residual is (0, 0, 2 ω2 a1); the corrected one is zero symbolically
            "printed_symbolic_residual_is_2_w2_a1": float(
                residual_printed == sp.Matrix([0, 0, 2 * w_s[1] * a_s[0]])
            ),
            "corrected_symbolic_residual_is_zero": float(residual_corrected == sp.zeros(3, 1)),
            "n_states": n_states,
        },
        verdict="confirmed",
    )


def sym_skew_appendix_d(n_states: int = 50, seed: int | np.random.Generator = 0) -> Erratum:
    """a. ``symSkew`` of appendix D, applied to a 3-vector, builds the correct ω̃."""
    _check_count(n_states, "sym_skew_appendix_d")
    rng = _rng(seed)
    err = skew_defect = 0.0
    for _ in range(n_states):
        w = rng.normal(size=3)
        S = ad.sym_skew_as_coded(w.reshape(3, 1))
        a = rng.normal(size=3)
        err = max(err, np.linalg.norm(S @ a - np.cross(w, a)) / (np.linalg.norm(w) * np.linalg.norm(a)))
        skew_defect = max(skew_defect, np.abs(S + S.T).max())
    return Erratum(
        name="sym_skew_appendix_d",
        where="appendix D, function symSkew",
        claim="symSkew builds a wrong skew matrix.",
        printed="Mat(1,2) = -vec(3); Mat(1,3) = vec(2); Mat(2,3) = -vec(1); lower triangle = −upper",
        corrected="(no change needed for a 3-vector; see elementwise_products for 3×3 arguments)",
        evidence={"max_rel_error_vs_cross": err, "max_abs_of_S_plus_ST": skew_defect, "n_states": n_states},
        verdict="refuted",
    )


# =========================================================================== b
def boom_angle_integrated(t: ad.Real, A: float = ad.A_CODED, w: float = ad.W_CODED) -> ad.Real:
    """ξ(t) = (A/ω)(1 − cos ωt): the integral of ξ̇ = A sin ωt with ξ(0) = 0."""
    out = A / w * (1.0 - np.cos(w * np.asarray(t, dtype=float)))
    return float(out) if np.ndim(out) == 0 else out


def _central_diff(f: Callable, t: np.ndarray, h: float = 1e-6) -> np.ndarray:
    return (f(t + h) - f(t - h)) / (2 * h)


def boom_angle_integral() -> Erratum:
    """b. ``zeta2(t) = -A*cos(w*t)/t`` is not the integral of ``dzeta2(t) = A*sin(w*t)``.

    The antiderivative is −A cos(ωt)/ω: the printed ``/t`` reads like ``/w`` mistyped, and the
    constant of integration is missing (ξ(0) = 0 needs + A/ω).
    """
    A, w = ad.A_CODED, ad.W_CODED
    grid = np.linspace(1.0, 150.0, 2000)
    rate = ad.boom_rate_as_coded(grid)
    d_coded = _central_diff(ad.boom_angle_as_coded, grid)
    d_corr = _central_diff(boom_angle_integrated, grid)
    ev: dict[str, float] = {
        "max_abs_rate_error_coded_t_1_to_150": float(np.abs(d_coded - rate).max()),
        "max_abs_rate_error_corrected_t_1_to_150": float(np.abs(d_corr - rate).max()),
        "rate_amplitude_A": A,
    }
    for tk in (0.01, 0.06, 1.0, 10.0, 150.0):
        ev[f"coded_angle_at_t_{tk:g}"] = ad.boom_angle_as_coded(tk)
        ev[f"corrected_angle_at_t_{tk:g}"] = boom_angle_integrated(tk)
    ev["coded_rate_at_t_1"] = float(_central_diff(ad.boom_angle_as_coded, np.array([1.0]))[0])
    ev["prescribed_rate_at_t_1"] = ad.boom_rate_as_coded(1.0)
    # blow-up near t = 0: the angle swept during the first RK4 step and the turns in [0.01, 1] s
    ev["coded_angle_change_first_step_rad"] = abs(ad.boom_angle_as_coded(0.06) - ad.boom_angle_as_coded(0.01))
    ev["coded_full_turns_between_0.01_and_1_s"] = abs(ad.boom_angle_as_coded(1.0) - ad.boom_angle_as_coded(0.01)) / (2 * math.pi)
    ev["coded_angle_abs_at_t_1e-6"] = abs(ad.boom_angle_as_coded(1e-6))
    return Erratum(
        name="boom_angle_integral",
        where="appendix D, craneOnShip: zeta2(t) = -A*cos(w*t)/t (hence cos((1.41*cos(0.314*t))/t) in f1, f2)",
        claim="The coded boom angle is not the integral of the coded boom rate A sin(ωt).",
        printed="ξ(t) = −A cos(ωt)/t (singular at t = 0; the time vector starts at 0.01 s)",
        corrected="ξ(t) = (A/ω)(1 − cos ωt), ξ(0) = 0",
        evidence=ev,
        verdict="confirmed",
    )


# =========================================================================== c
def _col(v: np.ndarray) -> np.ndarray:
    return np.asarray(v, dtype=float).reshape(3, 1)


def _intended_B52(R1, R21, R31, s21, s32) -> np.ndarray:
    """B52 of Eq. 33: R1 R31 s̃32ᵀ R31ᵀ + R1 R21 s̃21ᵀ R21ᵀ + R1 s̃21ᵀ."""
    S21, S32 = lnum.tilde(s21), lnum.tilde(s32)
    return R1 @ R31 @ S32.T @ R31.T + R1 @ R21 @ S21.T @ R21.T + R1 @ S21.T


def _rates_with_free_joints(
    phi: float, xi: float, dphi: float, dxi: float, w: np.ndarray,
    J1: np.ndarray, J3: np.ndarray, omega3_in_D: Literal["intended", "as_coded"] = "intended",
) -> np.ndarray:
    """ω̇^(1) from Eq. 61 with offsets zero, crane massless and no joint torques.

    Essential velocities (ω^(1), φ̇, ξ̇) (the translation decouples when all offsets are zero);
    B from Eq. 22, 28 (rows ω^(2), ω^(3)), Ḃ analytically, D = diag(ω̃^(1), ω̃^(2), ω̃^(3)).
    All five accelerations are solved for, as ``ddq = invMstar*(-Nstar*dq)`` does. With
    ``omega3_in_D="as_coded"`` the boom block of D is ``symSkew(O3)`` as the listing builds it.
    """
    R21, R32 = lnum.rot3(phi), lnum.rot2(xi)
    R31 = R21 @ R32
    a32 = R32.T @ _E3
    B1 = np.hstack([np.eye(3), np.zeros((3, 2))])
    B3 = np.hstack([R31.T, a32[:, None], _E2[:, None]])
    v31 = a32 * dphi + _E2 * dxi  # R31ᵀ Ṙ31 = ṽ31
    B3dot = np.hstack([-lnum.tilde(v31) @ R31.T, (-dxi * lnum.tilde(_E2) @ a32)[:, None], np.zeros((3, 1))])
    qd = np.concatenate([w, [dphi, dxi]])
    w3 = B3 @ qd
    if omega3_in_D == "as_coded":
        W3 = ad.sym_skew_as_coded(ad.coded_omega3(R31, R32, _col(w), dphi, dxi))
    else:
        W3 = lnum.tilde(w3)
    Ms = B1.T @ J1 @ B1 + B3.T @ J3 @ B3
    Nq = B1.T @ (lnum.tilde(w) @ J1 @ w) + B3.T @ (J3 @ (B3dot @ qd) + W3 @ J3 @ w3)
    return np.linalg.solve(Ms, -Nq)[:3]


def elementwise_products(n_states: int = 40, seed: int | np.random.Generator = 0) -> Erratum:
    """c. ``.*`` in ``B(13:15, …)``, ``B(16:18, 7)``, ``O2`` and ``O3`` where ``*`` is meant.

    Evaluated with MATLAB's semantics (:mod:`mfm_sym.thesis.appendix_d`) at random states with
    random offsets h, d, against Eq. 22, 28 and 33. When h = d = 0 the three ``B(13:15, …)``
    right-hand sides vanish and ω^(2) is multiplied by the crane's zero inertia, so only ``O3``
    and ``B(16:18, 7)`` can matter; the 3×3 results of ``B(13:15, 7)``, ``B(13:15, 8)`` and
    ``B(16:18, 7)`` cannot even be assigned to 3×1 blocks. Finally f1–f3 are compared with
    Eq. 61 solved with the intended ω^(3) and with the coded one in [D]: they match the former.
    """
    _check_count(n_states, "elementwise_products")
    rng = _rng(seed)
    ev: dict[str, float] = {}
    e_o2 = e_o2_no_T = e_o3 = e_b52 = 0.0
    zero_offsets_max = 0.0
    for _ in range(n_states):
        R1 = _random_rotation(rng)
        phi, xi = rng.uniform(-math.pi, math.pi, 2)
        dphi, dxi = rng.normal(size=2)
        w = rng.normal(size=3)
        h, d = rng.normal(size=3), rng.normal(size=3)
        R21, R32 = ad.coded_R21(phi), ad.coded_R32(xi)
        R31 = R21 @ R32
        # omega^(2): Eq. 22 against the first column that symSkew reads from the 3x3 O2
        o2_int = R21.T @ w + dphi * _E3
        O2 = ad.coded_omega2(R21, _col(w), dphi)
        o2_used = ad.sym_skew_as_coded(O2)
        e_o2 = max(e_o2, np.linalg.norm(lnum.untilde(o2_used) - o2_int) / np.linalg.norm(o2_int))
        e_o2_no_T = max(e_o2_no_T, np.linalg.norm(R21 @ w + dphi * _E3 - o2_int) / np.linalg.norm(o2_int))
        # omega^(3): Eq. 28
        o3_int = R31.T @ w + dphi * (R32.T @ _E3) + dxi * _E2
        O3 = ad.coded_omega3(R31, R32, _col(w), dphi, dxi)
        e_o3 = max(e_o3, np.linalg.norm(lnum.untilde(ad.sym_skew_as_coded(O3)) - o3_int) / np.linalg.norm(o3_int))
        # B(13:15, 4:6) against B52 of Eq. 33
        b52 = _intended_B52(R1, R21, R31, h, d)
        coded = ad.coded_B_13_15_cols_4_6(R1, R21, R31, ad.sym_skew_as_coded(_col(h)), ad.sym_skew_as_coded(_col(d)))
        e_b52 = max(e_b52, np.linalg.norm(coded - b52) / np.linalg.norm(b52))
        # with zero offsets the B(13:15, ...) right-hand sides vanish, coded or intended
        Z = np.zeros((3, 3))
        for rhs in (
            ad.coded_B_13_15_cols_4_6(R1, R21, R31, Z, Z),
            ad.coded_B_13_15_col_7(R1, R21, R31, R32, Z, Z),
            ad.coded_B_13_15_col_8(R1, R31, Z),
        ):
            zero_offsets_max = max(zero_offsets_max, float(np.abs(rhs).max()))
    ev["omega2_shape_rows"], ev["omega2_shape_cols"] = O2.shape
    ev["omega3_shape_rows"], ev["omega3_shape_cols"] = O3.shape
    ev["omega2_coded_max_rel_error"] = e_o2
    ev["omega2_R21_times_w_without_transpose_max_rel_error"] = e_o2_no_T
    ev["omega3_coded_max_rel_error"] = e_o3
    ev["B13_15_cols4_6_coded_max_rel_error"] = e_b52
    ev["B13_15_max_abs_with_zero_offsets"] = zero_offsets_max

    # the 3x3 right-hand sides assigned to 3x1 blocks
    B = np.zeros((18, 8))
    Z = np.zeros((3, 3))
    R21, R32 = ad.coded_R21(0.3), ad.coded_R32(0.2)
    failures = 0
    for rows, col, rhs in (
        (slice(12, 15), 6, ad.coded_B_13_15_col_7(np.eye(3), R21, R21 @ R32, R32, Z, Z)),
        (slice(12, 15), 7, ad.coded_B_13_15_col_8(np.eye(3), R21 @ R32, Z)),
        (slice(15, 18), 6, ad.coded_B_16_18_col_7(R32)),
    ):
        try:
            ad.assign(B, rows, col, rhs)
        except ad.MatlabSizeError:
            failures += 1
    ev["column_assignments_that_raise_size_mismatch"] = failures
    try:
        ad.times(R32, _E3[:, None], implicit_expansion=False)
        ev["times_3x3_by_3x1_raises_before_R2016b"] = 0.0
    except ad.MatlabSizeError:
        ev["times_3x3_by_3x1_raises_before_R2016b"] = 1.0

    # which equations produced f1-f3? Eq. 61 with free joints, intended vs coded omega^(3)
    J1 = np.diag(ship_inertia("printed"))
    J3 = np.diag([THESIS["J31"].value, THESIS["J32"].value, THESIS["J33"].value])
    f_vals, ref_int, ref_cod = [], [], []
    for _ in range(n_states):
        t = float(rng.uniform(1.0, 150.0))
        w = rng.normal(size=3) * 0.1
        phi, xi = 0.15 * t, -1.41 * math.cos(0.314 * t) / t  # the arguments printed in f1, f2
        dphi, dxi = 0.15, 1.414 * math.sin(0.314 * t)
        f_vals.append([ad.f1(t, *w), ad.f2(t, *w), ad.f3(t, *w)])
        ref_int.append(_rates_with_free_joints(phi, xi, dphi, dxi, w, J1, J3, "intended"))
        ref_cod.append(_rates_with_free_joints(phi, xi, dphi, dxi, w, J1, J3, "as_coded"))
    f_arr, r_int, r_cod = np.array(f_vals), np.array(ref_int), np.array(ref_cod)
    ev["f123_vs_free_joints_intended_rel"] = np.linalg.norm(f_arr - r_int) / np.linalg.norm(r_int)
    ev["f123_vs_free_joints_coded_omega3_rel"] = np.linalg.norm(f_arr - r_cod) / np.linalg.norm(r_cod)
    return Erratum(
        name="elementwise_products",
        where="appendix D, craneOnShip: B(13:15, 4:6), B(13:15, 7), B(13:15, 8), B(16:18, 7), O2, O3",
        claim=(
            "The listing uses .* (element-wise, with implicit expansion) where matrix products are "
            "meant, so O2, O3 and the B blocks differ from Eq. 22, 28 and 33; the 3×3 results "
            "cannot be assigned to the 3×1 columns of B. f1–f3 match the intended products instead, "
            "so the printed lines are not the code that produced them."
        ),
        printed=(
            "O2 = R21.*w1b+dphi3(t)*e3; O3 = R31.*w1b+R32.*dphi3(t)*e3+dzeta2(t)*e2; "
            "B(16:18,7) = R32.*e3; B(13:15,4:6) = R1*R31*s32Skew.*R31.' + R1*R21*s21Skew.*R21.' + R1*s21Skew.'"
        ),
        corrected=(
            "ω^(2) = (R^(2/1))ᵀ ω^(1) + φ̇ e3 (Eq. 22); ω^(3) = (R^(3/1))ᵀ ω^(1) + (R^(3/2))ᵀ φ̇ e3 + ξ̇ e2 "
            "(Eq. 28); B(16:18,7) = (R^(3/2))ᵀ e3; B52 = R1 R31 s̃32ᵀ R31ᵀ + R1 R21 s̃21ᵀ R21ᵀ + R1 s̃21ᵀ (Eq. 33)"
        ),
        evidence=ev,
        verdict="confirmed",
    )


# =========================================================================== d
def ship_inertia_axes() -> Erratum:
    """d. Eq. 63 gives each axis the moment of another one (e1 bow, e2 port, e3 up)."""
    pJ1, pJ2, pJ3 = ship_inertia("printed")
    cJ1, cJ2, cJ3 = ship_inertia("corrected")
    return Erratum(
        name="ship_inertia_axes",
        where="section 4, Eq. 63 (and appendix D M(4:6, 4:6), Dynamics.js J11–J13)",
        claim=(
            "Eq. 63 assigns the cuboid dimensions to the wrong axes: the printed J1 is the pitch "
            "moment, J2 the yaw moment and J3 the roll moment."
        ),
        printed="J1 = m(h² + d²)/12, J2 = m(w² + d²)/12, J3 = m(w² + h²)/12",
        corrected="J1 = m(w² + h²)/12, J2 = m(d² + h²)/12, J3 = m(d² + w²)/12 (d = 85 m along e1)",
        evidence={
            "printed_J1": pJ1, "printed_J2": pJ2, "printed_J3": pJ3,
            "corrected_J1": cJ1, "corrected_J2": cJ2, "corrected_J3": cJ3,
            "printed_J1_minus_corrected_J2": pJ1 - cJ2,
            "printed_J2_minus_corrected_J3": pJ2 - cJ3,
            "printed_J3_minus_corrected_J1": pJ3 - cJ1,
            "roll_inertia_printed_over_corrected": pJ1 / cJ1,
            "yaw_inertia_printed_over_corrected": pJ3 / cJ3,
            "f3_coefficient_printed": (pJ1 - pJ2) / pJ3,
            "f3_coefficient_corrected": (cJ1 - cJ2) / cJ3,
        },
        verdict="confirmed",
    )


# =========================================================================== e
def boom_inertia_plausibility(cross_section: float = 2.0) -> Erratum:
    """e. The printed boom moments are ~1000× too large for an 85.2 t boom in t·m².

    The boom is modelled as a cuboid L × b × b (b = ``cross_section`` m) about its CM:
    J_axial = m(2b²)/12, J_transverse = m(L² + b²)/12, for L = 23.899 m (the outreach of
    appendix D) and L = 2 × 23.899 m (a boom pivoted at the slew axis with its CM at the
    outreach). The length a uniform rod needs to reach the printed J2^(3) is given for the
    printed unit (t·m²) and for kg·m² and t·mm².
    """
    if not cross_section > 0:
        raise ValueError(f"boom_inertia_plausibility: cross_section must be positive, got {cross_section!r}")
    m = THESIS["m3"].value
    J1p, J2p, J3p = THESIS["J31"].value, THESIS["J32"].value, THESIS["J33"].value
    b = cross_section
    L_out = THESIS["boom_outreach"].value

    def transverse(L: float) -> float:
        return m * (L**2 + b**2) / 12

    ev = {
        "boom_mass_t": m,
        "printed_J31_t_m2": J1p, "printed_J32_t_m2": J2p, "printed_J33_t_m2": J3p,
        "cuboid_axial_J_t_m2": m * 2 * b**2 / 12,
        "cuboid_transverse_J_L_outreach_t_m2": transverse(L_out),
        "cuboid_transverse_J_L_twice_outreach_t_m2": transverse(2 * L_out),
        "rod_length_for_printed_J32_if_t_m2": math.sqrt(12 * J2p / m),
        "rod_length_for_printed_J32_if_kg_m2": math.sqrt(12 * J2p * 1e-3 / m),
        "rod_length_for_printed_J32_if_t_mm2": math.sqrt(12 * J2p * 1e-6 / m),
        "square_side_for_printed_J31_if_kg_m2": math.sqrt(6 * J1p * 1e-3 / m),
        "printed_J32_over_printed_ship_roll_J11": J2p / ship_inertia("printed")[0],
        "corrected_J31_t_m2": J1p * 1e-3, "corrected_J32_t_m2": J2p * 1e-3, "corrected_J33_t_m2": J3p * 1e-3,
    }
    return Erratum(
        name="boom_inertia_plausibility",
        where="section 4 (J^(3) 'tonne * m^2'); appendix D M(16:18, 16:18); Dynamics.js J31–J33",
        claim=(
            "The printed boom moments cannot be t·m² for an 85.2 t boom (a uniform rod would need "
            "to be about 1.3 km long); read as kg·m² they fit a boom about 41 m long and 2.9 m across."
        ),
        printed="J^(3) = (1.1763498e5, 1.1800369e7, 1.1739636e7) tonne·m²",
        corrected="J^(3) ≈ (1.18e2, 1.18e4, 1.17e4) t·m² (the printed numbers read as kg·m²)",
        evidence=ev,
        verdict="confirmed",
    )


# =========================================================================== f
def boom_amplitude() -> Erratum:
    """f. A = 1.414 is 81°; as the rate amplitude of the code the boom swings ±A/ω = ±258°."""
    A, w = ad.A_CODED, ad.W_CODED
    js_amplitude = 81 / 2 * math.pi / 180  # gui(): Boom: 81/2*Math.PI/180
    js_w = 2 * math.pi / 20  # default period Boom2 = 20 s
    ev = {
        "A_in_degrees": math.degrees(A),
        "code_angle_amplitude_A_over_omega_rad": A / w,
        "code_angle_amplitude_deg": math.degrees(A / w),
        "code_total_sweep_deg": math.degrees(2 * A / w),
        "code_peak_rate_rad_s": A,
        "code_peak_rate_deg_s": math.degrees(A),
        "eq70_angle_range_deg_low": -math.degrees(A),
        "eq70_angle_range_deg_high": math.degrees(A),
        "eq70_peak_rate_rad_s": A * OMEGA,
        "js_angle_range_deg_low": math.degrees(-js_amplitude + 1.414 / 2),
        "js_angle_range_deg_high": math.degrees(js_amplitude + 1.414 / 2),
        "js_peak_rate_rad_s": js_w * js_amplitude,
        "js_peak_rate_deg_s": math.degrees(js_w * js_amplitude),
    }
    return Erratum(
        name="boom_amplitude",
        where="section 4 (Eq. 70, 'A is set to be 1.414 radians'); appendix D dzeta2(t) = A*sin(w*t); Dynamics.js zetat",
        claim=(
            "As the code uses it (a rate amplitude) A = 1.414 swings the boom by ±A/ω ≈ ±4.5 rad "
            "(±258°, a 516° sweep) at up to 81°/s, through the crane and the deck; the plausible "
            "reading is Dynamics.js's: the boom luffs between 0° and 81° (81° = 1.414 rad)."
        ),
        printed="ξ̇ = A sin(ωt) with A = 1.414 (code); ξ = A sin(ωt) (Eq. 70)",
        corrected="ξ = (A/2)(1 − cos ωt), A = 81° = 1.414 rad (Dynamics.js zetat), ξ̇ = (Aω/2) sin ωt",
        evidence=ev,
        verdict="confirmed",
    )


# =========================================================================== g (appendix D)
#: The declaration line of craneOnShip, as printed.
PRINTED_SYMS_LINE = "syms phi3(t)  dphi3(t)  dphi3(t)"


def duplicate_syms_declaration(line: str = PRINTED_SYMS_LINE) -> Erratum:
    """g. ``syms phi3(t) dphi3(t) dphi3(t)`` declares dphi3 twice; ddphi3 was meant.

    Harmless: ``ddphi3(t) = 0`` later creates ddphi3, as the companion line for ζ shows
    (``syms zeta2(t) dzeta2(t) ddzeta2(t)``).
    """
    names = line.split()[1:]
    if not names:
        raise ValueError(f"duplicate_syms_declaration: no names in {line!r}")
    bare = [n.split("(")[0] for n in names]
    duplicates = len(bare) - len(set(bare))
    return Erratum(
        name="duplicate_syms_declaration",
        where="appendix D, craneOnShip, declarations",
        claim="The crane's symbols declare dphi3 twice and never ddphi3.",
        printed=line,
        corrected="syms phi3(t) dphi3(t) ddphi3(t)",
        evidence={"duplicate_names": duplicates, "declares_ddphi3": float("ddphi3" in bare)},
        verdict="confirmed" if duplicates else "refuted",
    )


def rk4_stage_times(window: tuple[float, float] = (2.0, 12.0)) -> Erratum:
    """g. ``getOmegaRK4`` evaluates every stage at t(i−1), which makes it first-order accurate.

    Measured: the error at the end of ``window`` (from ω = (0.02, −0.01, 0.005)) against a
    DOP853 reference (rtol 1e-12), for Δt = 0.1, 0.05, 0.025, giving the observed order
    log2(e(Δt)/e(Δt/2)); and the largest difference between the printed and classical runs
    over the thesis's 0.01–150 s.
    """
    from scipy.integrate import solve_ivp

    t0, t1 = window
    if not (0 < t0 < t1):
        raise ValueError(f"rk4_stage_times: window must satisfy 0 < t0 < t1, got {window!r}")
    w0 = (0.02, -0.01, 0.005)
    ref = solve_ivp(lambda t, y: [ad.f1(t, *y), ad.f2(t, *y), ad.f3(t, *y)], (t0, t1), w0,
                    method="DOP853", rtol=1e-12, atol=1e-14)
    y_ref = ref.y[:, -1]
    ev: dict[str, float] = {}
    for scheme in ("as_printed", "classical"):
        errs = []
        for dt in (0.1, 0.05, 0.025):
            n = int(round((t1 - t0) / dt)) + 1
            r = ad.get_omega_rk4(scheme, t=t0 + dt * np.arange(n), w_initial=w0)
            errs.append(float(np.linalg.norm([r.w1[-1] - y_ref[0], r.w2[-1] - y_ref[1], r.w3[-1] - y_ref[2]])))
        ev[f"{scheme}_error_dt_0.05"] = errs[1]
        ev[f"{scheme}_observed_order"] = math.log2(errs[1] / errs[2])
    printed, classical = ad.get_omega_rk4("as_printed"), ad.get_omega_rk4("classical")
    for k in ("w1", "w2", "w3"):
        a, c = getattr(printed, k), getattr(classical, k)
        ev[f"full_run_max_abs_diff_{k}"] = float(np.abs(a - c).max())
        ev[f"full_run_max_abs_{k}_classical"] = float(np.abs(c).max())
    return Erratum(
        name="rk4_stage_times",
        where="appendix D, getOmegaRK4 (K1…M4 all at t(i-1))",
        claim="The RK4 stages are all evaluated at t(i−1), so the scheme is only first-order accurate in time.",
        printed="K2 = f1(t(i-1), …), K3 = f1(t(i-1), …), K4 = f1(t(i-1), …)",
        corrected="K2, K3 at t(i-1) + dt/2 and K4 at t(i-1) + dt (get_omega_rk4(stage_times='classical'))",
        evidence=ev,
        verdict="confirmed",
    )


def pi_as_3_1416() -> Erratum:
    """g. ``w = 2*3.1416*f``: the effect of 3.1416 for π over 0.01–150 s is immaterial."""
    t = ad.time_vector()
    A = ad.A_CODED
    d_rate = np.abs(A * np.sin(OMEGA_AS_CODED * t) - A * np.sin(OMEGA * t)).max()
    return Erratum(
        name="pi_as_3_1416",
        where="appendix D, craneOnShip and getOmegaRK4: w = 2*3.1416*f",
        claim="Approximating π by 3.1416 distorts the boom excitation.",
        printed="w = 2*3.1416*f",
        corrected="w = 2*pi*f",
        evidence={
            "relative_error_of_omega": (OMEGA_AS_CODED - OMEGA) / OMEGA,
            "phase_error_at_150_s_rad": (OMEGA_AS_CODED - OMEGA) * THESIS["t_end"].value,
            "max_abs_rate_error_rad_s": float(d_rate),
            "max_rate_error_over_amplitude": float(d_rate / A),
        },
        verdict="refuted",
    )


def boom_acceleration_not_zero() -> Erratum:
    """g. A harmonic boom rate A sin ωt has the acceleration Aω cos ωt, not zero.

    Section 4 (before Eq. 65) and the code (``ddzeta2(t) = 0``; Dynamics.js ``ddzetat: 0``) say
    the boom has "no angular acceleration". In ``craneOnShip`` the value never enters the
    equations (Ḃ depends on ξ, not on ξ̇, and ``ddq`` is overwritten by the solve), so the
    slip is in the model statement, which matters once φ and ξ are truly prescribed.
    """
    t = ad.time_vector()
    h = 1e-5
    acc = (ad.boom_rate_as_coded(t + h) - ad.boom_rate_as_coded(t - h)) / (2 * h)
    return Erratum(
        name="boom_acceleration_not_zero",
        where="section 4 (text before Eq. 65); appendix D ddzeta2(t) = 0; Dynamics.js ddzetat: 0",
        claim="The boom is said to have no angular acceleration although its prescribed rate is harmonic.",
        printed="ξ̇ = A sin ωt and ξ̈ = 0",
        corrected="ξ̈ = Aω cos ωt",
        evidence={
            "max_abs_boom_acceleration_rad_s2": float(np.abs(acc).max()),
            "A_times_omega": ad.A_CODED * ad.W_CODED,
            "stated_acceleration": 0.0,
        },
        verdict="confirmed",
    )


def boom_outreach_axis() -> Erratum:
    """g. The boom outreach is written at ``d32`` (along e2), the axis the boom pitches about."""
    L = THESIS["boom_outreach"].value
    H = THESIS["crane_top_height"].value
    xis = np.radians(np.linspace(0.0, 81.0, 82))
    along_e2 = np.array([lnum.rot2(x) @ np.array([0.0, L, 0.0]) for x in xis])
    along_e1 = np.array([lnum.rot2(x) @ np.array([L, 0.0, 0.0]) for x in xis])
    return Erratum(
        name="boom_outreach_axis",
        where="appendix D, craneOnShip comments at d32 ('outreach of 23.899 meters') and d33; Eq. 26",
        claim=(
            "The outreach is placed along e2, the boom's pitch axis (Eq. 26), so luffing would never "
            "move it; Dynamics.js instead pitches the boom about x with its offset along y."
        ),
        printed="d32 = 0; % outreach of 23.899 meters",
        corrected="outreach along e1 of the crane frame (perpendicular to the pitch axis e2)",
        evidence={
            "travel_of_e2_outreach_over_0_81_deg_m": float(np.ptp(along_e2, axis=0).max()),
            "travel_of_e1_outreach_over_0_81_deg_m": float(np.linalg.norm(along_e1[-1] - along_e1[0])),
            "crane_top_height_m": H,
        },
        verdict="confirmed",
    )


# =========================================================================== g (appendix E, Dynamics.js)
_JS_BOOM = 81 / 2 * math.pi / 180  # gui(): Boom: 81/ 2 * Math.PI / 180
_JS_DT = 0.016  # Main.js: const dt = 0.016


def js_get_ship_angles(t: float, crane: float = 0.3, boom: float = _JS_BOOM, boom2: float = 20.0) -> dict[str, float]:
    """Dynamics.js ``getShipAngles(t)`` with the GUI values ``Crane``, ``Boom``, ``Boom2``."""
    if not boom2 > 0:
        raise ValueError(f"js_get_ship_angles: the period boom2 must be positive, got {boom2!r}")
    w = 2 * math.pi / boom2
    return {
        "phit": crane * t,
        "dphit": 0.3,
        "ddphit": 0.0,
        "zetat": -boom * math.cos(t * w) + 1.414 / 2,
        "dzetat": w * boom * math.sin(t * w),
        "ddzetat": 0.0,
    }


def js_rk4(
    last_dq: list[float], dt: float, t: float, rate: Callable[[int, list[float], float], float]
) -> list[float]:
    """Dynamics.js ``RK4``: classical stages at t, t + dt/2, t + dt/2, t + dt.

    ``rate(a, dq, t)`` plays ``matlabFunction(a, dq, t, q)``.
    """
    dq = list(last_dq)
    n = len(dq)
    k1 = [dt * rate(a, dq, t) for a in range(n)]
    arr = [dq[i] + k1[i] / 2 for i in range(n)]
    k2 = [dt * rate(a, arr, t + dt / 2) for a in range(n)]
    arr = [dq[i] + k2[i] / 2 for i in range(n)]
    k3 = [dt * rate(a, arr, t + dt / 2) for a in range(n)]
    arr = [dq[i] + k3[i] for i in range(n)]
    k4 = [dt * rate(a, arr, t + dt) for a in range(n)]
    return [dq[i] + (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6 for i in range(n)]


def js_get_rot_mat(rot_mat: np.ndarray, w, dt: float, in_place_helpers: bool = True) -> np.ndarray:
    """Dynamics.js ``getRotMat``: R ← R exp(dt ω̃) by Rodrigues.

    The JS helpers ``constMatMult`` and ``MatMatAdd`` overwrite their first argument, so
    ``term2 = constMatMult(c2, wSkew)`` rescales ``wSkew`` itself and ``term3`` becomes
    c3 (c2 ω̃)² instead of c3 ω̃². ``in_place_helpers=False`` gives the intended update.
    """
    w1, w2, w3 = (float(x) for x in w)
    norm = math.sqrt(w1 * w1 + w2 * w2 + w3 * w3)
    if w1 * w2 * w3 < 0:
        norm = -norm
    W = np.array([[0.0, -w3, w2], [w3, 0.0, -w1], [-w2, w1, 0.0]])
    with np.errstate(invalid="ignore", divide="ignore"):
        c2 = np.sin(dt * norm) / norm if norm != 0 else np.nan  # JS: 0/0 = NaN
        c3 = (1 - np.cos(dt * norm)) / (norm * norm) if norm != 0 else np.nan
    if in_place_helpers:
        W = c2 * W  # constMatMult(c2, wSkew) mutates wSkew; term2 is wSkew
        term2 = W
        term3 = c3 * (W @ W)
    else:
        term2 = c2 * W
        term3 = c3 * (W @ W)
    return np.asarray(rot_mat, dtype=float) @ (np.eye(3) + term2 + term3)


def js_rot_mat_to_angle(R: np.ndarray) -> np.ndarray:
    """Dynamics.js ``rotMatToAngle`` (the angles given to three.js as rotation.x, .y, .z)."""
    R = np.asarray(R, dtype=float)
    rot1 = math.atan2(R[1, 2], R[2, 2])
    s1, c1 = math.sin(rot1), math.cos(rot1)
    c2 = math.sqrt(R[0, 0] ** 2 + R[0, 1] ** 2)
    rot2 = math.atan2(R[0, 2], c2)
    rot3 = math.atan2(s1 * R[2, 0] - c1 * R[1, 0], c1 * R[1, 1] - s1 * R[2, 1])
    return np.array([rot1, rot2, rot3])


def euler_xyz(x: float, y: float, z: float) -> np.ndarray:
    """The matrix three.js builds from rotation (x, y, z) in its default order 'XYZ': Rx Ry Rz."""
    return lnum.rot1(x) @ lnum.rot2(y) @ lnum.rot3(z)


def js_crane_rate_constant(gui_crane_rate: float = 0.5) -> Erratum:
    """g. ``getShipAngles``: ``phit = guiParams.Crane*t`` but ``dphit: 0.3`` always."""
    t, h = 7.0, 1e-6
    a = js_get_ship_angles(t, crane=gui_crane_rate)
    dphi_num = (js_get_ship_angles(t + h, crane=gui_crane_rate)["phit"]
                - js_get_ship_angles(t - h, crane=gui_crane_rate)["phit"]) / (2 * h)
    return Erratum(
        name="js_crane_rate_constant",
        where="appendix E, Dynamics.js getShipAngles; Starter.js gui() Crane: 0.3",
        claim=(
            "The crane rate fed to the equations (dphit) is the constant 0.3 rad/s, not the rate of "
            "the displayed crane angle phit = Crane·t; the default 0.3 is also twice the thesis's 0.15 rad/s."
        ),
        printed="phit: guiParams.Crane*t, dphit: 0.3",
        corrected="dphit: guiParams.Crane (default 0.15 rad/s to match section 4)",
        evidence={
            "gui_crane_rate": gui_crane_rate,
            "d_phit_dt": dphi_num,
            "dphit_used": a["dphit"],
            "rate_mismatch": dphi_num - a["dphit"],
            "js_default_over_thesis_rate": 0.3 / THESIS["phi_rate"].value,
        },
        verdict="confirmed",
    )


def js_velocity_damping(seconds: float = 10.0) -> Erratum:
    """g. Main.js multiplies the angular velocity by 0.99 every frame: an artificial damping.

    Shown on the torque-free ship (Euler's equations with the printed J^(1)), stepped with the
    JS RK4 and Δt = 0.016 s, with and without the factor: the energy ½ωᵀJω should be conserved.
    """
    if not seconds > 0:
        raise ValueError(f"js_velocity_damping: seconds must be positive, got {seconds!r}")
    J = np.array(ship_inertia("printed"))

    def euler(a: int, w: list[float], t: float) -> float:
        i, j, k = a, (a + 1) % 3, (a + 2) % 3
        return (J[j] - J[k]) / J[i] * w[j] * w[k]

    def energy(w) -> float:
        return 0.5 * float(np.dot(J, np.square(w)))

    frames = int(round(seconds / _JS_DT))
    w_damped = w_free = [0.05, 0.01, 0.02]
    for n in range(frames):
        t = 0.01 + n * _JS_DT
        w_damped = [x * 0.99 for x in js_rk4(w_damped, _JS_DT, t, euler)]
        w_free = js_rk4(w_free, _JS_DT, t, euler)
    e0 = energy([0.05, 0.01, 0.02])
    return Erratum(
        name="js_velocity_damping",
        where="appendix E, Main.js animate(): dq[i] = SHIP_data.ddq[i] * 0.99",
        claim="Every frame removes 1 % of the ship's angular velocity, a damping that is not in the equations of motion.",
        printed="for (…) dq[i] = SHIP_data.ddq[i] * 0.99",
        corrected="dq = SHIP_data.ddq (damping, if wanted, as a moment in {Q})",
        evidence={
            "factor_per_second": 0.99 ** (1 / _JS_DT),
            "equivalent_decay_rate_1_per_s": -math.log(0.99) / _JS_DT,
            "time_constant_s": _JS_DT / -math.log(0.99),
            "energy_ratio_with_factor": energy(w_damped) / e0,
            "energy_ratio_without_factor": energy(w_free) / e0,
            "seconds": seconds,
        },
        verdict="confirmed",
    )


def js_boom_period() -> Erratum:
    """g. ``2*Math.PI / guiParams.Boom2`` reads the GUI "Period" correctly (default 20 s → 0.05 Hz)."""
    a_t = [js_get_ship_angles(t) for t in np.linspace(0.5, 40.0, 200)]
    h = 1e-6
    d_err = max(
        abs((js_get_ship_angles(t + h)["zetat"] - js_get_ship_angles(t - h)["zetat"]) / (2 * h) - a["dzetat"])
        for t, a in zip(np.linspace(0.5, 40.0, 200), a_t)
    )
    return Erratum(
        name="js_boom_period",
        where="appendix E, Dynamics.js getShipAngles; Starter.js gui() Boom2 'Period' (5–30 s, default 20)",
        claim="Dynamics.js misreads the GUI period Boom2 when it forms the boom frequency.",
        printed="zetat: -Boom*cos(t*(2*Math.PI / Boom2)) + 1.414/2; dzetat: (2*Math.PI/Boom2)*Boom*sin(…)",
        corrected=(
            "(no change: ω = 2π/T; only the helper period(seconds), which returns 2π/seconds, is "
            "misnamed, and it is used only in commented-out code)"
        ),
        evidence={
            "default_frequency_hz": 1 / 20.0,
            "thesis_frequency_hz": THESIS["f"].value,
            "max_abs_dzetat_minus_d_zetat_dt": d_err,
        },
        verdict="refuted",
    )


def js_rotation_update(seconds: float = 150.0, w: tuple[float, float, float] = (0.05, 0.1, 0.08)) -> Erratum:
    """g. ``getRotMat`` loses orthogonality: its in-place helpers turn c3 ω̃² into c3 c2² ω̃²."""
    if not seconds > 0:
        raise ValueError(f"js_rotation_update: seconds must be positive, got {seconds!r}")
    w = np.asarray(w, dtype=float)
    frames = int(round(seconds / _JS_DT))
    R_js = np.eye(3)
    R_fixed = np.eye(3)
    R_exact = lnum.exp_so3(w, seconds)
    for _ in range(frames):
        R_js = js_get_rot_mat(R_js, w, _JS_DT)
        R_fixed = js_get_rot_mat(R_fixed, w, _JS_DT, in_place_helpers=False)
    return Erratum(
        name="js_rotation_update",
        where="appendix E, Dynamics.js getRotMat with constMatMult / MatMatAdd",
        claim=(
            "constMatMult and MatMatAdd overwrite their first argument, so the Rodrigues update "
            "becomes I + c2 ω̃ + c3 c2² ω̃², which is not a rotation: R drifts off SO(3)."
        ),
        printed="term2 = constMatMult(c2, wSkew); term3 = constMatMult(c3, MatMatMult(wSkew, wSkew))",
        corrected="term3 = c3 ω̃² from an unscaled copy of wSkew (exp(dt ω̃) of Eq. 69)",
        evidence={
            "omega_norm_rad_s": float(np.linalg.norm(w)),
            "seconds": seconds,
            "js_orthogonality_error": float(np.abs(R_js.T @ R_js - np.eye(3)).max()),
            "js_determinant": float(np.linalg.det(R_js)),
            "fixed_orthogonality_error": float(np.abs(R_fixed.T @ R_fixed - np.eye(3)).max()),
            "fixed_max_abs_error_vs_exp": float(np.abs(R_fixed - R_exact).max()),
            "js_max_abs_error_vs_exp": float(np.abs(R_js - R_exact).max()),
        },
        verdict="confirmed",
    )


def js_norm_sign_flip(n_states: int = 50, seed: int | np.random.Generator = 0) -> Erratum:
    """g. ``if (w1*w2*w3 < 0) wNorm = -wNorm`` is harmless: c2 and c3 are even in ‖ω‖.

    Evidence also records that ω = 0 gives 0/0 = NaN in c2 and c3 (the JS has no guard).
    """
    _check_count(n_states, "js_norm_sign_flip")
    rng = _rng(seed)
    worst = 0.0
    for _ in range(n_states):
        w = rng.normal(size=3) * 0.2
        if w[0] * w[1] * w[2] >= 0:
            w[0] = -w[0]  # make the flip happen
        a = js_get_rot_mat(np.eye(3), w, _JS_DT, in_place_helpers=False)
        worst = max(worst, float(np.abs(a - lnum.exp_so3(w, _JS_DT)).max()))
    at_zero = js_get_rot_mat(np.eye(3), (0.0, 0.0, 0.0), _JS_DT, in_place_helpers=False)
    return Erratum(
        name="js_norm_sign_flip",
        where="appendix E, Dynamics.js getRotMat",
        claim="Flipping the sign of ‖ω‖ when ω1ω2ω3 < 0 changes the rotation increment.",
        printed="if (w1 * w2 * w3 < 0) wNorm = -wNorm;",
        corrected="(no effect; the line can go; guard ω = 0, where c2 and c3 are 0/0)",
        evidence={
            "max_abs_diff_vs_exp_with_flip": worst,
            "nan_at_zero_rate": float(np.isnan(at_zero).any()),
        },
        verdict="refuted",
    )


def js_euler_angles(n_states: int = 50, seed: int | np.random.Generator = 0) -> Erratum:
    """g. ``rotMatToAngle`` returns (−x, y, −z) for R = Rx(x)Ry(y)Rz(z), three.js's 'XYZ' order.

    The ship is therefore drawn as D R D with D = diag(1, −1, 1): its motion mirrored
    port ↔ starboard (roll and yaw reversed, pitch right).
    """
    _check_count(n_states, "js_euler_angles")
    rng = _rng(seed)
    D = np.diag([1.0, -1.0, 1.0])
    err_display = err_mirror = err_fixed = 0.0
    for _ in range(n_states):
        x, z = rng.uniform(-math.pi / 2, math.pi / 2, 2)
        y = rng.uniform(-1.4, 1.4)
        R = euler_xyz(x, y, z)
        shown = euler_xyz(*js_rot_mat_to_angle(R))
        err_display = max(err_display, float(np.abs(shown - R).max()))
        err_mirror = max(err_mirror, float(np.abs(shown - D @ R @ D).max()))
        fx = math.atan2(-R[1, 2], R[2, 2])
        fy = math.asin(max(-1.0, min(1.0, R[0, 2])))
        fz = math.atan2(-R[0, 1], R[0, 0])
        err_fixed = max(err_fixed, float(np.abs(euler_xyz(fx, fy, fz) - R).max()))
    return Erratum(
        name="js_euler_angles",
        where="appendix E, Dynamics.js rotMatToAngle and Main.js rotate()",
        claim="The angles handed to three.js do not reproduce R: the ship's motion is drawn mirrored port ↔ starboard.",
        printed="rot1 = atan2(r12, r22); rot2 = atan2(r02, hypot(r00, r01)); rot3 = atan2(s1 r20 − c1 r10, c1 r11 − s1 r21)",
        corrected="x = atan2(−r12, r22), y = asin(r02), z = atan2(−r01, r00) (inverse of Rx Ry Rz)",
        evidence={
            "max_abs_shown_minus_R": err_display,
            "max_abs_shown_minus_DRD": err_mirror,
            "corrected_max_abs_error": err_fixed,
        },
        verdict="confirmed",
    )


def js_restoring_moment() -> Erratum:
    """g. ``getMoments`` uses the ship's length (85 m) as the roll lever arm; the result is unused.

    The moment −m g · 85 m · sin q is a hydrostatic restoring moment with a metacentric height
    GM = 85 m (ships have GM of order 1–3 m); the implied natural roll period 2π√(J1/(m g GM))
    is shown for the printed and corrected roll inertia. M1x, M1y do not appear in the three
    expressions that matlabFunction returns (and the extracted text spells the keys ``Mlx``,
    ``Mly`` but reads ``M.M1x``: l and 1 cannot be told apart in the document).
    """
    m, g, arm = THESIS["m1"].value, THESIS["g"].value, THESIS["ship_length"].value
    k = m * g * arm  # kN·m per rad (t·m/s² · m)
    J1p, J1c = ship_inertia("printed")[0], ship_inertia("corrected")[0]
    return Erratum(
        name="js_restoring_moment",
        where="appendix E, Dynamics.js getMoments and matlabFunction",
        claim=(
            "The restoring moments have an 85 m lever arm (GM = ship length) and are never used, so "
            "the web model has no restoring moment at all."
        ),
        printed="M1x: -m1 * length * gravity * Math.sin(q[0]) with length = 85 (computed, unused)",
        corrected="M^(w) = −m g GM sin θ with a realistic GM, included in {Q} (Eq. 54)",
        evidence={
            "lever_arm_m": arm,
            "roll_stiffness_kN_m_per_rad": k,
            "implied_roll_period_s_printed_J1": 2 * math.pi * math.sqrt(J1p / k),
            "implied_roll_period_s_corrected_J1": 2 * math.pi * math.sqrt(J1c / k),
            "gm_over_typical_2_m": arm / 2.0,
        },
        verdict="confirmed",
    )


# =========================================================================== all
def all_errata() -> list[Erratum]:
    """Run every erratum function with its defaults."""
    return [
        skew_matrix_eq14(),
        sym_skew_appendix_d(),
        boom_angle_integral(),
        elementwise_products(),
        ship_inertia_axes(),
        boom_inertia_plausibility(),
        boom_amplitude(),
        duplicate_syms_declaration(),
        rk4_stage_times(),
        pi_as_3_1416(),
        boom_acceleration_not_zero(),
        boom_outreach_axis(),
        js_crane_rate_constant(),
        js_velocity_damping(),
        js_boom_period(),
        js_rotation_update(),
        js_norm_sign_flip(),
        js_euler_angles(),
        js_restoring_moment(),
    ]


# =========================================================================== h–l (need the engine)
# Errata that need mfm_sym's derivation (the items the module docstring lists as remaining):
# h. the yaw equation, i. free versus prescribed joints, j. Figures 4–6 against the correct
# equations, k. Eq. 30 and [B] against appendix F with offsets, l. the zero offsets of section 4.
# :func:`engine_errata` runs them all.


def _rate_reading_motion(t: float, A: float = THESIS["A"].value, f: float = THESIS["f"].value,
                         dphi: float = THESIS["phi_rate"].value) -> tuple[float, ...]:
    """(φ, φ̇, φ̈, ξ, ξ̇, ξ̈) for φ̇ constant and ξ̇ = A sin ωt, ξ(0) = 0 (appendix D's rates)."""
    w = 2 * math.pi * f
    return dphi * t, dphi, 0.0, A / w * (1 - math.cos(w * t)), A * math.sin(w * t), A * w * math.cos(w * t)


def omega_dot_from_momentum_balance(w, J1, J3, phi: float, dphi: float, ddphi: float,
                                    xi: float, dxi: float, ddxi: float) -> np.ndarray:
    """ω̇^(1) of section 4's model from the angular momentum balance alone (no Eq. 61).

    All centres of mass sit at the ship's fixed CM and the motors act between the bodies, so no
    external moment acts and H = R^(1) h is constant, h = J^(1) ω + R^(3/1) J^(3) ω^(3) with
    ω^(3) = (R^(3/1))ᵀ ω + v, v = (R^(3/2))ᵀ e3 φ̇ + e2 ξ̇ (Eq. 28; the crane is massless). Hence
    ḣ + ω × h = 0, solved for ω̇ with Ṙ^(3/1) = R^(3/1) ṽ and d/dt (R^(3/2))ᵀ = −ẽ2 ξ̇ (R^(3/2))ᵀ.
    """
    w = np.asarray(w, dtype=float)
    J1, J3 = np.asarray(J1, dtype=float), np.asarray(J3, dtype=float)
    R32 = lnum.rot2(xi)
    R31 = lnum.rot3(phi) @ R32
    a = R32.T @ _E3
    v = a * dphi + _E2 * dxi
    vdot = -lnum.tilde(_E2 * dxi) @ a * dphi + a * ddphi + _E2 * ddxi
    K = R31 @ J3 @ R31.T
    R31dot = R31 @ lnum.tilde(v)
    Kdot = R31dot @ J3 @ R31.T + R31 @ J3 @ R31dot.T
    h = (J1 + K) @ w + R31 @ J3 @ v
    rhs = -(Kdot @ w + R31dot @ J3 @ v + R31 @ J3 @ vdot + np.cross(w, h))
    return np.linalg.solve(J1 + K, rhs)


_YAW_ROW: dict[str, sp.Expr] = {}


def yaw_row_missing_terms() -> sp.Expr:
    """The terms the printed yaw equation J13 ω̇3 − (J11 − J12) ω1 ω2 = 0 lacks: the third row of
    Eq. 61 for section 4's model (crane and boom prescribed, ξ̇ = A sin 2πft) minus the printed
    row, expanded. They are linear in J31, J32, J33 and vanish without the boom."""
    if "missing" not in _YAW_ROW:
        from ..derivation import derive
        from .reproduction import simplified_model

        M_ff, rhs, qdd = derive(simplified_model("rate")).free_equations()
        row3 = (M_ff[2, :] * qdd)[0] - rhs[2]
        J11, J12, J13 = (sp.Symbol(n, real=True) for n in ("J11", "J12", "J13"))
        w1, w2 = (sp.Symbol(f"omega1_{k}", real=True) for k in (1, 2))
        _YAW_ROW["missing"] = sp.expand(row3 - (J13 * qdd[2] - (J11 - J12) * w1 * w2))
    return _YAW_ROW["missing"]


def yaw_equation_with_boom(n_states: int = 30, seed: int | np.random.Generator = 0) -> Erratum:
    """h. The printed ω̇3 = (J11 − J12) ω1 ω2 / J13 (appendix C; f3 = −0.658 w1 w2) is Euler's
    equation of the ship alone: the boom does not appear in it.

    The third row of Eq. 61 is derived with mfm_sym for section 4's model (crane and boom
    prescribed, ξ̇ = A sin ωt, inertias as printed) and compared at random (t, ω) with the printed
    formula; both are checked against the angular momentum balance
    (:func:`omega_dot_from_momentum_balance`). The same row with the crane and boom joints free
    (the thesis's solve) is also computed: there the printed formula is exact, because a free
    joint of a massless crane passes no moment about e3 to the ship.
    """
    _check_count(n_states, "yaw_equation_with_boom")
    from . import reproduction as rp
    from .parameters import model_parameters

    rng = _rng(seed)
    ev: dict[str, float] = {}
    for tag, case in (("printed_inertia", rp.Case()),
                      ("corrected_inertia", rp.Case(ship_axes="corrected", boom_inertia_unit="kg_m2"))):
        p = model_parameters(case.ship_axes, case.boom_inertia_unit)
        J1 = np.diag([p["J11"], p["J12"], p["J13"]])
        J3 = np.diag([p["J31"], p["J32"], p["J33"]])
        k_printed = (p["J11"] - p["J12"]) / p["J13"]
        eqs = rp.compiled("rate")
        pv = eqs.parameter_vector(case.parameters())
        correct, printed, free3, balance, at_rest = [], [], [], [], []
        for _ in range(n_states):
            tk = float(rng.uniform(1.0, 150.0))
            w = rng.normal(size=3) * 0.1
            correct.append(eqs.accelerations(tk, np.eye(3).reshape(-1), w, pv))
            printed.append(k_printed * w[0] * w[1])
            free3.append(rp.thesis_equation_rates(tk, w, "integrated", case)[2])
            balance.append(omega_dot_from_momentum_balance(w, J1, J3, *_rate_reading_motion(tk)))
            at_rest.append(eqs.accelerations(tk, np.eye(3).reshape(-1), np.zeros(3), pv)[2])
        correct, printed, free3, balance = map(np.array, (correct, printed, free3, balance))
        rms = lambda x: float(np.sqrt(np.mean(np.square(x))))  # noqa: E731
        ev[f"{tag}_free_joints_yaw_minus_printed_max_rel"] = float(np.abs(free3 - printed).max() / np.abs(printed).max())
        ev[f"{tag}_prescribed_yaw_minus_printed_rms_over_printed_rms"] = rms(correct[:, 2] - printed) / rms(printed)
        ev[f"{tag}_prescribed_yaw_at_rest_max_abs"] = float(np.abs(at_rest).max())
        ev[f"{tag}_prescribed_vs_momentum_balance_max_rel"] = float(np.abs(correct - balance).max() / np.abs(balance).max())
        ev[f"{tag}_printed_yaw_vs_momentum_balance_rms_rel"] = rms(printed - balance[:, 2]) / rms(balance[:, 2])
    missing = yaw_row_missing_terms()
    J3_syms = {sp.Symbol(n, real=True): 0 for n in ("J31", "J32", "J33")}
    ev["missing_terms_count"] = len(sp.Add.make_args(missing))
    ev["missing_terms_vanish_without_boom"] = float(sp.expand(missing.xreplace(J3_syms)) == 0)
    ev["missing_terms_are_linear_in_J3"] = float(all(sp.degree(missing, s) == 1 for s in J3_syms))
    ev["n_states"] = n_states
    return Erratum(
        name="yaw_equation_with_boom",
        where="appendix C (ω̇3 = ω1 ω2 (J11 − J12)/J13); appendix D f3 = -0.658*w1*w2; Eq. 66(c)",
        claim=(
            "The printed yaw equation has no boom terms: it is the ship's Euler equation alone. It is "
            "exact for the thesis's free-joint solve (a free joint on a massless crane passes no yaw "
            "moment), but not for the model the text describes, whose crane and boom are driven on a "
            "prescribed path: the third row of Eq. 61 then has terms in J31, J32, J33, φ̇, ξ̇, ξ̈ and "
            "ω̇1, ω̇2, and the boom turns the ship about e3 even from rest."
        ),
        printed="J13 ω̇3 = (J11 − J12) ω1 ω2",
        corrected=(
            "row 3 of M*_ff ω̇ = (F* − N* q̇)_f − M*_fc q̈_c for the prescribed model "
            "(yaw_row_missing_terms() gives the missing terms)"
        ),
        evidence=ev,
        verdict="confirmed",
    )


def free_versus_prescribed_joints(n_states: int = 30, seed: int | np.random.Generator = 0) -> Erratum:
    """i. The thesis's ω̇ equations are those of a crane and boom that swing freely, not ones driven
    on their prescribed path.

    With mfm_sym: (1) Eq. 61 with free crane and boom joints (:func:`mfm_sym.thesis.reproduction.free_joint_model`),
    all five accelerations solved and the prescribed rates substituted, reproduces the printed
    f1–f3; (2) the same matrices solved for ω̇ with φ̈, ξ̈ prescribed (the motors supplying
    whatever torque that takes) give the simplified model's equations and differ from f1–f3;
    (3) along the prescribed path the free joints would accelerate (φ̈, ξ̈ ≠ prescribed);
    (4) over the thesis's run (ξ̇ = A sin ωt, printed inertias, thesis grid) the two readings
    differ, the motors need large torques, and only the prescribed reading keeps the total
    angular momentum constant.
    """
    _check_count(n_states, "free_versus_prescribed_joints")
    from . import reproduction as rp

    rng = _rng(seed)
    case = rp.Case()
    free = rp.compiled("free")
    pv_free = free.parameter_vector(rp.free_joint_parameters(case))
    simp = rp.compiled("rate")
    pv = simp.parameter_vector(case.parameters())
    f_vals, free_vals, pres_vals, simp_vals, acc_err = [], [], [], [], []
    for _ in range(n_states):
        tk = float(rng.uniform(1.0, 150.0))
        w = rng.normal(size=3) * 0.1
        f_vals.append([ad.f1(tk, *w), ad.f2(tk, *w), ad.f3(tk, *w)])
        free_vals.append(rp.thesis_equation_rates(tk, w, "printed", case))
        phi, dphi, ddphi, xi, dxi, ddxi = _rate_reading_motion(tk)
        q = np.concatenate([np.eye(3).reshape(-1), [phi, xi]])
        u = np.concatenate([w, [dphi, dxi]])
        M, h = free.mass_and_forcing(tk, q, u, pv_free)
        pres = np.linalg.solve(M[:3, :3], h[:3] - M[:3, 3:] @ np.array([ddphi, ddxi]))
        pres_vals.append(pres)
        simp_vals.append(simp.accelerations(tk, np.eye(3).reshape(-1), w, pv))
        all_free = np.linalg.solve(M, h)
        acc_err.append([abs(all_free[3] - ddphi), abs(all_free[4] - ddxi)])
    f_arr, fr, pr, si, ae = map(np.array, (f_vals, free_vals, pres_vals, simp_vals, acc_err))
    ev: dict[str, float] = {
        "f123_vs_engine_free_joints_rel": float(np.linalg.norm(f_arr - fr) / np.linalg.norm(fr)),
        "f123_vs_engine_prescribed_rel": float(np.linalg.norm(f_arr - pr) / np.linalg.norm(pr)),
        "prescribed_from_free_model_vs_simplified_model_max_rel": float(np.abs(pr - si).max() / np.abs(si).max()),
        "free_joint_phi_ddot_on_prescribed_path_max_abs": float(ae[:, 0].max()),
        "free_joint_xi_ddot_error_on_prescribed_path_max_abs": float(ae[:, 1].max()),
    }
    base = rp.thesis_grid_case(boom_motion="rate")
    run_free, run_pres = rp.free_joint_run(base), rp.simplified_run(base)
    diffs = rp.compare_runs(run_pres, run_free, ("omega1", "omega2", "omega3"))
    for k, d in diffs.items():
        ev[f"run_{k}_max_abs_diff"] = d.max_abs
        ev[f"run_{k}_rms_diff"] = d.rms
    H_pres = rp.total_angular_momentum(run_pres, base)
    H_free = rp.total_angular_momentum(run_free, base)
    scale = float(np.abs(H_pres).max())
    ev["run_prescribed_angular_momentum_drift_rel"] = float(np.abs(H_pres - H_pres[0]).max() / scale)
    ev["run_free_reading_angular_momentum_drift_rel"] = float(np.abs(H_free - H_free[0]).max() / scale)
    ev["run_peak_crane_torque_kNm"] = float(np.abs(run_pres.torques["phi"]).max())
    ev["run_peak_boom_torque_kNm"] = float(np.abs(run_pres.torques["xi"]).max())
    corr = rp.simplified_run(_replace_case(base, ship_axes="corrected", boom_inertia_unit="kg_m2"))
    ev["corrected_inertia_peak_crane_torque_kNm"] = float(np.abs(corr.torques["phi"]).max())
    ev["corrected_inertia_peak_boom_torque_kNm"] = float(np.abs(corr.torques["xi"]).max())
    ev["n_states"] = n_states
    return Erratum(
        name="free_versus_prescribed_joints",
        where="appendix D craneOnShip (ddq = invMstar*(-Nstar*dq), {F*} dropped); appendix C; section 4 (Eq. 64–65)",
        claim=(
            "The thesis solves Eq. 61 for all eight accelerations with no joint torques, i.e. with a "
            "crane and boom that swing freely, and then substitutes the prescribed φ̇, ξ̇ into the ω̇ "
            "rows. The text prescribes their motion instead; then φ̈, ξ̈ are known, the motor torques "
            "are unknown, and the ω̇ rows differ."
        ),
        printed="ddq = inv(M*)(−N* q̇), rows 4–6, with dphi3 = 0.15 and dzeta2 = A sin ωt substituted",
        corrected=(
            "M*_ff ω̇ = (F* − N* q̇)_f − M*_fc (φ̈, ξ̈) over the ω rows; the φ, ξ rows then give the motor "
            "torques M_m^(c), M_m^(b) (mfm_sym.models.simplified_ship_crane, DerivedModel.joint_forces)"
        ),
        evidence=ev,
        verdict="confirmed",
    )


def _replace_case(case, **changes):
    """A copy of a :class:`mfm_sym.thesis.reproduction.Case` with some fields changed."""
    from dataclasses import replace

    return replace(case, **changes)


def figures_4_to_6_versus_correct() -> Erratum:
    """j. Figures 4–6 (``getOmegaRK4``'s ω1, ω2, ω3) against the correct solution.

    Correct means Eq. 61 for section 4's model with the crane and boom driven on their path,
    classical RK4 with Δt = 0.05 s and R^(1) by Eq. 68, on the thesis's grid: first with the
    thesis's own inputs (ξ̇ = A sin ωt, A = 1.414, inertias as printed), then also with the
    inertias corrected (Eq. 63 axes, J^(3) read as kg·m²). The thesis's ω is also checked for
    conservation of the total angular momentum, which no external moment changes.
    """
    from . import reproduction as rp

    cmp_ = rp.thesis_comparison()
    ev: dict[str, float] = {}
    for k, d in cmp_.differences.items():
        unit = "rad_s" if k.startswith("omega") else "rad"
        ev[f"same_inputs_{k}_max_abs_diff_{unit}"] = d.max_abs
        ev[f"same_inputs_{k}_rms_diff_{unit}"] = d.rms
        ev[f"same_inputs_{k}_peak_correct_{unit}"] = d.reference_peak
        ev[f"same_inputs_{k}_peak_thesis_{unit}"] = d.other_peak
    base = rp.thesis_grid_case(boom_motion="rate", ship_axes="corrected", boom_inertia_unit="kg_m2")
    corr = rp.simplified_run(base)
    for k, d in rp.compare_runs(corr, cmp_.thesis, ("omega1", "omega2", "omega3")).items():
        ev[f"corrected_inertia_{k}_max_abs_diff_rad_s"] = d.max_abs
        ev[f"corrected_inertia_{k}_peak_correct_rad_s"] = d.reference_peak
    H_th = rp.total_angular_momentum(cmp_.thesis, rp.Case())
    H_ok = rp.total_angular_momentum(cmp_.correct, rp.Case())
    scale = float(np.abs(H_ok).max())
    ev["thesis_angular_momentum_drift_rel"] = float(np.abs(H_th - H_th[0]).max() / scale)
    ev["correct_angular_momentum_drift_rel"] = float(np.abs(H_ok - H_ok[0]).max() / scale)
    # the motion is chaotic: the peaks of a converged adaptive solution, and where the RK4 run departs from it
    from . import chaos

    conv = chaos.converged_run(rp.thesis_grid_case(boom_motion="rate"))
    for k, d in rp.compare_runs(conv, cmp_.thesis, ("omega1", "omega2", "omega3")).items():
        ev[f"same_inputs_{k}_peak_converged_rad_s"] = d.reference_peak
        ev[f"same_inputs_{k}_converged_over_thesis_peak"] = d.reference_peak / d.other_peak
    ev["rk4_dt_0.05_departure_from_converged_s"] = chaos.departure_time(conv, cmp_.correct)
    # the correct run's drift is the O(Δt²) error of Eq. 68; a fourth-order SO(3) scheme shrinks it
    lie = rp.simplified_run(rp.thesis_grid_case(boom_motion="rate"), method="lie-rk4", torques=False)
    H_lie = rp.total_angular_momentum(lie, rp.Case())
    ev["correct_lie_rk4_angular_momentum_drift_rel"] = float(np.abs(H_lie - H_lie[0]).max() / scale)
    return Erratum(
        name="figures_4_to_6_versus_correct",
        where="section 4, Figures 4–6; appendix D getOmegaRK4",
        claim=(
            "Figures 4–6 do not show the motion of the model the text describes: with the same inputs "
            "the correct ω^(1) (a converged adaptive solution; the motion is chaotic) is at least ten "
            "times larger in every component, and the plotted ω does not conserve the total angular "
            "momentum."
        ),
        printed="ω1, ω2, ω3 of getOmegaRK4 (free joints, coded boom angle, stages at t(i−1))",
        corrected="mfm_sym.thesis.reproduction.thesis_comparison() (and write_figures for the plots)",
        evidence=ev,
        verdict="confirmed",
    )


def boom_velocity_eq30(n_states: int = 4, seed: int | np.random.Generator = 0) -> Erratum:
    """k. Eq. 30 (ẋ^(3)) and the boom rows of [B] (Eq. 33) against the geometry they claim, with
    offsets not zero.

    mfm_sym derives [B] for two readings of the boom's position (random offsets h, d and a random
    state): Eq. 24's, the boom CM at s^(3/2) = e^(2) d fixed in the crane frame; and appendix F's,
    the boom hinged s^(2/1) = h above the crane's CM (the tower's "rest of the way to the top" is h
    again) with its CM at d along the boom, in the boom frame. The ẋ^(3) rows of each are
    compared with Eq. 33's B51…B54 (Eq. 30 written with the ω^(α) of Eq. 22, 28).
    """
    _check_count(n_states, "boom_velocity_eq30")
    from .. import models
    from ..derivation import derive

    rng = _rng(seed)
    dm_f = derive(models.ship_crane(boom_cm_offset=True))
    dm_24 = derive(models.ship_crane(boom_cm_offset=False))
    err_f = err_24 = err_crane = 0.0
    for _ in range(n_states):
        R1 = _random_rotation(rng)
        phi, xi = rng.uniform(-math.pi, math.pi, 2)
        h, d = rng.normal(size=3), rng.normal(size=3)
        R21, R32 = lnum.rot3(phi), lnum.rot2(xi)
        R31 = R21 @ R32
        S21, S32 = lnum.tilde(h), lnum.tilde(d)
        eq33 = np.hstack([
            np.eye(3),
            _intended_B52(R1, R21, R31, h, d),
            (R1 @ R31 @ S32.T @ R32.T @ _E3 + R1 @ R21 @ S21.T @ _E3)[:, None],
            (R1 @ R31 @ S32.T @ _E2)[:, None],
        ])
        crane_eq33 = np.hstack([np.eye(3), R1 @ S21.T, np.zeros((3, 2))])
        state = {f"R1_{i + 1}{j + 1}": R1[i, j] for i in range(3) for j in range(3)}
        state.update(phi=phi, xi=xi)
        geo_f = {**{f"h{k + 1}": h[k] for k in range(3)}, **{f"d{k + 1}": h[k] for k in range(3)},
                 **{f"c{k + 1}": d[k] for k in range(3)}}
        geo_24 = {**{f"h{k + 1}": h[k] for k in range(3)}, **{f"d{k + 1}": d[k] for k in range(3)}}
        for dm, geo, which in ((dm_f, geo_f, "F"), (dm_24, geo_24, "24")):
            subs = {s: state.get(s.name, geo.get(s.name)) for s in dm.B.free_symbols}
            B = np.array(dm.B.xreplace(subs).tolist(), dtype=float)
            e = float(np.abs(B[12:15] - eq33).max() / np.abs(eq33).max())
            if which == "F":
                err_f = max(err_f, e)
                err_crane = max(err_crane, float(np.abs(B[6:9] - crane_eq33).max() / np.abs(crane_eq33).max()))
            else:
                err_24 = max(err_24, e)
    top = THESIS["crane_top_height"].value
    hc = THESIS["crane_cm_height"].value
    return Erratum(
        name="boom_velocity_eq30",
        where="section 3, Eq. 24, 30 and 33 (B51–B54); appendix F (boom frame connection)",
        claim=(
            "Eq. 30 (and the boom rows of [B], Eq. 33) is not the velocity of the boom CM that Eq. 24 "
            "describes; it is the velocity in appendix F's construction, whose hinge sits h above the "
            "crane's CM (twice the CM height above the ship's CM, against the 17.012 m crane top of "
            "appendix D) and whose CM is offset along the boom."
        ),
        printed="ẋ^(3) = R^(1)R^(2/1)R^(3/2) s̃^(3/2)ᵀ ω^(3) + R^(1)R^(2/1) s̃^(2/1)ᵀ ω^(2) + R^(1) s̃^(2/1)ᵀ ω^(1) + ẋ^(1)",
        corrected=(
            "for a hinge at p^(3/2) from the crane CM (crane frame) and the boom CM at c along the boom: "
            "ẋ^(3) = ẋ^(1) + R^(1) s̃^(2/1)ᵀ ω^(1) + R^(2) p̃^(3/2)ᵀ ω^(2) + R^(3) c̃ᵀ ω^(3); with "
            "p = (0, 0, 17.012 − 13.208) m (mfm_sym.models.ship_crane(boom_cm_offset=True))"
        ),
        evidence={
            "eq33_boom_rows_vs_appendix_F_model_max_rel": err_f,
            "eq33_boom_rows_vs_eq24_model_max_rel": err_24,
            "eq33_crane_rows_vs_engine_max_rel": err_crane,
            "appendix_F_hinge_height_above_ship_cm_m": 2 * hc,
            "appendix_D_crane_top_height_m": top,
            "n_states": n_states,
        },
        verdict="partly",
    )





def zero_offsets_justification(t_end: float = 60.0) -> Erratum:
    """l. Section 4 sets every offset to zero, "justified due to its small contribution to the
    linear momentum, Eq. (39)".

    Tested on the full model afloat (:mod:`mfm_sym.thesis.beyond`: box-hull restoring, damping,
    the crane CM 13.208 m and the boom hinge 17.012 m above the ship's CM, the boom CM 11.95 m
    out along the boom): the peak roll and the motor torques with the offsets and without. For
    comparison, pinning the ship's CM (Eq. 62) is also measured.
    """
    if not (isinstance(t_end, (int, float)) and t_end > 0):
        raise ValueError(f"zero_offsets_justification: t_end must be positive, got {t_end!r}")
    from . import beyond as by

    rows = {r["key"]: r for r in by.simplification_table(t_end=t_end, keys=["full", "no_offsets", "pinned"])}
    p = by.afloat_parameters()
    full, flat = rows["full"], rows["no_offsets"]
    run = by.at_sea_run(t_end=t_end)
    boom_speed = p["c1"] * p["phi_rate"]
    return Erratum(
        name="zero_offsets_justification",
        where="section 4 (text after Eq. 66: 'the distance between the center of masses … assumed to be zero'); appendix D h21…d33 = 0",
        claim=(
            "Setting the offsets to zero is not a small simplification: offsets put the boom's weight "
            "out over the side, and on a floating ship that weight, not the boom's linear momentum, "
            "is what rolls the ship. Without offsets the peak roll falls by over 90 % and the boom "
            "motor's torque by an order of magnitude."
        ),
        printed="h = d = 0, ẋ^(2) = ẋ^(3) = 0 'due to its small contribution to the linear momentum'",
        corrected="keep the offsets (mfm_sym.models.ship_crane_at_sea; mfm_sym.thesis.beyond.afloat_parameters)",
        evidence={
            "t_end_s": float(t_end),
            "peak_roll_deg_with_offsets": full["peak_roll_deg"],
            "peak_roll_deg_without_offsets": flat["peak_roll_deg"],
            "peak_roll_ratio_without_over_with": flat["peak_roll_deg"] / full["peak_roll_deg"],
            "quasi_static_heel_boom_abeam_deg": float(abs(np.degrees(by.static_heel(math.pi / 2, p)))),
            "peak_boom_torque_kNm_with_offsets": full["peak_boom_torque_kNm"],
            "peak_boom_torque_kNm_without_offsets": flat["peak_boom_torque_kNm"],
            "peak_crane_torque_kNm_with_offsets": full["peak_crane_torque_kNm"],
            "peak_crane_torque_kNm_without_offsets": flat["peak_crane_torque_kNm"],
            "boom_weight_moment_kNm": p["m3"] * p["g"] * p["c1"],
            "boom_linear_momentum_from_slewing_t_m_s": p["m3"] * boom_speed,
            "pinned_cm_peak_roll_change_rel": rows["pinned"]["roll_change_vs_full"],
            "peak_ship_sway_m": float(np.abs(run.x[:, 1]).max()),
        },
        verdict="confirmed",
    )


def engine_errata() -> list[Erratum]:
    """Run every erratum that needs the derivation engine (h–l) with its defaults."""
    return [
        yaw_equation_with_boom(),
        free_versus_prescribed_joints(),
        figures_4_to_6_versus_correct(),
        boom_velocity_eq30(),
        zero_offsets_justification(),
    ]


__all__ += [
    "omega_dot_from_momentum_balance",
    "yaw_row_missing_terms",
    "yaw_equation_with_boom",
    "free_versus_prescribed_joints",
    "figures_4_to_6_versus_correct",
    "boom_velocity_eq30",
    "zero_offsets_justification",
    "engine_errata",
]
