"""mfm_sym.thesis.chaos: the converged solution is converged, fixed-step runs depart where they
should, the printed-inertia motion is chaotic and the plausible one is not, the zero-momentum
start and the boom's crossing time against closed forms.

The runs stop at 70 s (the book's chapter 12 runs to 150 s with the same functions) to keep the
file fast; each adaptive run takes about a second.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from mfm_sym.thesis import chaos
from mfm_sym.thesis import reproduction as rp

T_END = 70.01  # on the thesis's grid 0.01 + k 0.05


@pytest.fixture(scope="module")
def rate_report():
    return chaos.convergence_report(replace(rp.thesis_grid_case(boom_motion="rate"), t_end=T_END),
                                    lyapunov_window=(10.0, 70.0))


def test_converged_solution_is_converged(rate_report):
    """Two tolerances ten times apart agree far better than the departure threshold, and the adaptive
    solution conserves the total angular momentum, which nothing should change (independent check)."""
    r = rate_report
    assert math.isinf(r.tolerance_horizon) and r.tolerance_max_difference < 1e-4
    H = rp.total_angular_momentum(r.converged, r.case)
    assert np.abs(H - H[0]).max() < 1e-7 * np.abs(H).max()
    assert np.allclose(r.converged.t, rp.simplified_run(r.case, torques=False).t, atol=1e-9)  # the thesis's grid


def test_fixed_step_departure_lies_in_a_computed_bracket(rate_report):
    """RK4 with Δt = 0.05 s is fourth-order accurate early on (halving the step divides its error by
    about 16), it departs before the end of the run, and the halved step departs later or never."""
    r = rate_report
    coarse, fine = r.fixed_step[0.05], r.fixed_step[0.025]
    k = np.searchsorted(r.tighter.t, 20.0)
    e1 = np.abs(coarse.omega[k] - r.tighter.omega[k]).max()
    e2 = np.abs(fine.omega[2 * k] - r.tighter.omega[k]).max()
    assert 8 < e1 / e2 < 24, e1 / e2  # 16 for a clean fourth-order error
    t_dep = r.departures[0.05]
    assert 20.0 < t_dep < T_END
    assert r.departures[0.025] > t_dep
    # the bracket: below the threshold everywhere before t_dep, above it at t_dep
    before = chaos.truncated(coarse, t_dep - 0.05)
    assert chaos.max_difference(chaos.truncated(r.tighter, t_dep - 0.05), before) <= chaos.DEPARTURE_THRESHOLD
    assert chaos.max_difference(chaos.truncated(r.tighter, t_dep), chaos.truncated(coarse, t_dep)) > chaos.DEPARTURE_THRESHOLD


def test_printed_inertias_are_chaotic_and_plausible_ones_are_not(rate_report):
    """A start 1e-9 rad/s away separates exponentially (positive finite-time Lyapunov exponent,
    separation grown by orders of magnitude) with the printed inertias; with the plausible ones the
    same perturbation stays of its own size and the fixed-step run is converged."""
    r = rate_report
    assert r.lyapunov > 0.05
    sep = np.linalg.norm(r.nearby.omega - r.tighter.omega, axis=1)
    assert sep[-1] > 100 * r.delta
    plausible = replace(rp.thesis_grid_case(boom_motion="rate", ship_axes="corrected", boom_inertia_unit="kg_m2"),
                        t_end=T_END)
    conv = chaos.converged_run(plausible)
    near = chaos.converged_run(replace(plausible, omega0=(1e-9, 0.0, 0.0)))
    assert np.linalg.norm(near.omega - conv.omega, axis=1).max() < 100 * 1e-9
    assert chaos.max_difference(conv, rp.simplified_run(plausible, torques=False)) < 1e-6


def test_zero_momentum_start_has_zero_total_angular_momentum():
    case = rp.thesis_grid_case(boom_motion="angle", ship_axes="corrected", boom_inertia_unit="kg_m2")
    w0 = chaos.zero_momentum_start(case)
    rest = rp.simplified_run(case, torques=False)
    quiet = rp.simplified_run(replace(case, omega0=w0), torques=False)
    H_rest, H_quiet = rp.total_angular_momentum(rest, case), rp.total_angular_momentum(quiet, case)
    assert np.linalg.norm(H_rest[0]) > 1e3                       # the boom starts moving, the ship at rest
    assert np.abs(H_quiet).max() < 1e-6 * np.abs(H_rest).max()  # zero at the start, and kept
    # the mean pitch rate that carries H_rest is gone
    assert np.abs(quiet.angles[:, 1]).max() < 0.1 * np.abs(rest.angles[:, 1]).max()


def test_boom_passes_against_the_closed_form():
    """Rate reading ξ = (A/ω)(1 − cos ωt): ξ = π at t = arccos(1 − πω/A)/ω; Eq. 70's ±A never reaches π."""
    case = rp.thesis_grid_case(boom_motion="rate")
    w = 2 * math.pi * case.f
    assert chaos.boom_passes(case, math.pi) == pytest.approx(math.acos(1 - math.pi * w / case.A) / w, abs=1e-9)
    assert math.isinf(chaos.boom_passes(rp.thesis_grid_case(boom_motion="angle"), math.pi))


def test_bad_input_is_refused():
    case = rp.thesis_grid_case()
    with pytest.raises(rp.ReproductionError, match="needs a Case"):
        chaos.converged_run("rate")
    with pytest.raises(rp.ReproductionError, match="rtol must be"):
        chaos.converged_run(case, rtol=1)
    with pytest.raises(rp.ReproductionError, match="fewer than 10 samples"):
        run = rp.simplified_run(replace(case, t_end=2.01), torques=False)
        chaos.finite_time_lyapunov(run, run, (1.0, 1.1))
