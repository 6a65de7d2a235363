"""Structure and conservation laws of the MFM equations, along tight numerical integrations.

* M* is symmetric positive definite at random states (every body with mass and inertia);
* K + U is conserved for conservative models (no applied loads; gravity on), to a relative
  drift of 1e-8 over a DOP853 run at rtol = atol = 1e-11 — also for the free ship–crane, which
  falls under gravity while K + U stays constant;
* for the free ship–crane without gravity and external loads, the total linear momentum and
  the angular momentum about the inertial origin are conserved, with the motors off and with
  constant motor torques on (they act in equal and opposite pairs, Eq. 54, so they are internal);
* with gravity and a constant inertial force on the ship, L(t) = L(0) + (Fw − Σm g e3) t;
* the heavy top keeps ω3 and the vertical angular momentum H_O · e3.

R is integrated as nine numbers (Ṙ = R ω̃, Eq. 67), so it drifts slightly off SO(3); the runs
check that ‖RᵀR − I‖ stays below 1e-8 so that the conserved quantities are meaningful.
The energies and momenta evaluated here are checked against an independent Kane derivation in
``test_against_kane.py``.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

sys.path.insert(0, str(Path(__file__).resolve().parent))

from reference import random_parameters, random_state  # noqa: E402


DRIFT = 1e-8
ORTHOGONALITY = 1e-8
RUN_TIME = 3.0

from ready_models import MODELS, derived  # noqa: E402


def rotation_blocks(coordinates: list[str]) -> list[np.ndarray]:
    """Index arrays of the nine R^(α) entries of each free or spherical body in q."""
    blocks: dict[str, list[int]] = {}
    for i, n in enumerate(coordinates):
        m = re.fullmatch(r"R(\d+)_[123][123]", n)
        if m:
            blocks.setdefault(m.group(1), []).append(i)
    return [np.array(b) for b in blocks.values()]


class Run:
    """A tight DOP853 integration of ``dm.rhs`` from a random state, kept at its steps."""

    def __init__(self, name: str, p: dict[str, float], seed: int, t_end: float = RUN_TIME):
        self.dm = dm = derived(name)
        rng = np.random.default_rng(seed)
        q0, u0 = random_state(dm.coordinates, dm.speeds, rng)
        self.p = p
        self.nq = len(q0)
        sol = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0.0, t_end), np.concatenate([q0, u0]),
                        method="DOP853", rtol=1e-11, atol=1e-11)
        assert sol.success, f"{name}: integration failed: {sol.message}"
        self.t, self.y = sol.t, sol.y.T
        assert len(self.t) > 10, f"{name}: a trivial run ({len(self.t)} steps)"

    def states(self):
        for t, y in zip(self.t, self.y):
            yield t, y[: self.nq], y[self.nq:]

    def orthogonality_error(self) -> float:
        worst = 0.0
        for idx in rotation_blocks(self.dm.coordinates):
            for y in self.y:
                R = y[idx].reshape(3, 3)
                worst = max(worst, float(np.linalg.norm(R.T @ R - np.eye(3))))
        return worst


def parameters(name: str, seed: int, **fixed: float) -> dict[str, float]:
    dm = derived(name)
    p = random_parameters(dm.parameters, dm.model.dim, np.random.default_rng(seed), loads=False)
    unknown = set(fixed) - set(p)
    assert not unknown, f"{name} has no parameters {unknown}"
    p.update(fixed)
    return p


# ------------------------------------------------------------------------------ M*


@pytest.mark.parametrize("name", list(MODELS))
def test_mass_matrix_symmetric_positive_definite(name):
    dm = derived(name)
    rng = np.random.default_rng(101)
    for i in range(20):
        p = random_parameters(dm.parameters, dm.model.dim, rng)
        q, _ = random_state(dm.coordinates, dm.speeds, rng)
        M = dm.mass_matrix(float(rng.uniform(0, 10)), q, p)
        assert np.linalg.norm(M - M.T) <= 1e-12 * np.linalg.norm(M), f"{name}, draw {i}: M* not symmetric"
        eig = np.linalg.eigvalsh(M)
        assert eig.min() > 1e-9 * eig.max(), f"{name}, draw {i}: M* not positive definite, eigenvalues {eig}"


# ------------------------------------------------------------------------------ energy


ENERGY_CASES = [
    ("planar_pendulum", "on"), ("double_pendulum", "on"), ("two_link_arm", "on"), ("rigid_body", "none"),
    ("heavy_top", "on"), ("chain3", "on"), ("ship_crane", "on"), ("ship_crane_offset", "on"),
    # without gravity the free fall no longer dominates K + U, so the drift of the internal
    # (rotational and relative) motion is measured on its own scale
    ("ship_crane", "off"), ("ship_crane_offset", "off"),
]


@pytest.mark.parametrize("name, gravity", ENERGY_CASES)
def test_energy_is_conserved(name, gravity):
    """Conservative (loads zero; gravity on or off): K + U constant.

    The drift is measured against the largest K + |U| met along the run."""
    p = parameters(name, seed=202, **({"g": 0.0} if gravity == "off" else {}))
    run = Run(name, p, seed=203)
    KU = np.array([run.dm.energy(t, q, u, p) for t, q, u in run.states()])
    E = KU.sum(axis=1)
    scale = np.max(KU[:, 0] + np.abs(KU[:, 1]))
    drift = np.max(np.abs(E - E[0])) / scale
    assert drift <= DRIFT, f"{name}: energy drift {drift:.2e} over {len(run.t)} steps"
    assert run.orthogonality_error() <= ORTHOGONALITY
    if gravity == "on":  # the run really exchanges kinetic and potential energy
        assert np.ptp(KU[:, 1]) > 1e-3 * scale, f"{name}: a trivial run (U hardly changes)"


def test_free_ship_falls_under_gravity_with_energy_conserved():
    """A free ship–crane under gravity alone falls: the CM accelerates at −g e3 (L grows by
    −Σm g t), while K + U stays constant (checked in test_energy_is_conserved)."""
    name = "ship_crane_offset"
    p = parameters(name, seed=204)
    run = Run(name, p, seed=205)
    m_total = p["m1"] + p["m2"] + p["m3"]
    L0, _ = run.dm.momenta(run.t[0], *next(run.states())[1:], p)
    for t, q, u in run.states():
        L, _ = run.dm.momenta(t, q, u, p)
        expected = L0 - m_total * p["g"] * t * np.array([0.0, 0.0, 1.0])
        assert np.linalg.norm(L - expected) <= DRIFT * max(np.linalg.norm(L0), m_total * p["g"] * t)


# ------------------------------------------------------------------------------ momenta


@pytest.mark.parametrize("motors", ["off", "on"])
@pytest.mark.parametrize("name", ["ship_crane", "ship_crane_offset"])
def test_momenta_conserved_without_external_loads(name, motors):
    """No gravity and no Fw, Mw: L and H_O are constant; constant motor torques Mc, Mb (action
    on the child, reaction on the parent) are internal and change nothing."""
    torques = {"Mc": 0.0, "Mb": 0.0} if motors == "off" else {"Mc": 0.7, "Mb": -0.4}
    p = parameters(name, seed=303, g=0.0, **torques)
    run = Run(name, p, seed=304)
    L0, H0 = run.dm.momenta(run.t[0], *next(run.states())[1:], p)
    dL = dH = 0.0
    for t, q, u in run.states():
        L, H = run.dm.momenta(t, q, u, p)
        dL = max(dL, np.linalg.norm(L - L0))
        dH = max(dH, np.linalg.norm(H - H0))
    assert dL <= DRIFT * np.linalg.norm(L0), f"{name}, motors {motors}: linear momentum drift {dL:.2e}"
    assert dH <= DRIFT * np.linalg.norm(H0), f"{name}, motors {motors}: angular momentum drift {dH:.2e}"
    assert run.orthogonality_error() <= ORTHOGONALITY
    if motors == "on":  # the motors really drive the joints: the joint rates change
        u_first, u_last = run.y[0, run.nq:], run.y[-1, run.nq:]
        assert abs(u_last[-2] - u_first[-2]) > 1e-2 and abs(u_last[-1] - u_first[-1]) > 1e-2


def test_linear_momentum_grows_with_a_constant_external_force():
    """Gravity and a constant inertial force Fw on the ship: dL/dt = Fw − Σm g e3 exactly,
    however the crane turns (ship moment Mw and motors on too: they do not change L)."""
    name = "ship_crane_offset"
    p = parameters(name, seed=404, Fw1=0.8, Fw2=-0.5, Fw3=1.3, Mw1=0.3, Mw2=-0.2, Mw3=0.4, Mc=0.5, Mb=0.3)
    run = Run(name, p, seed=405)
    m_total = p["m1"] + p["m2"] + p["m3"]
    F = np.array([p["Fw1"], p["Fw2"], p["Fw3"] - m_total * p["g"]])
    L0, _ = run.dm.momenta(run.t[0], *next(run.states())[1:], p)
    for t, q, u in run.states():
        L, _ = run.dm.momenta(t, q, u, p)
        assert np.linalg.norm(L - (L0 + F * t)) <= DRIFT * max(np.linalg.norm(L0), np.linalg.norm(F) * t)


def test_heavy_top_keeps_spin_and_vertical_angular_momentum():
    """Gravity's moment about O is horizontal and, for A = A, has no e3 component: ω3 and
    H_O · e3 are constants of the motion (while K + U is, see above)."""
    name = "heavy_top"
    p = parameters(name, seed=505)
    run = Run(name, p, seed=506)
    w3 = run.y[:, -1]
    assert np.ptp(w3) <= DRIFT * max(1.0, np.max(np.abs(run.y[:, run.nq:])))
    Hz = np.array([run.dm.momenta(t, q, u, p)[1][2] for t, q, u in run.states()])
    H_scale = max(np.linalg.norm(run.dm.momenta(t, q, u, p)[1]) for t, q, u in run.states())
    assert np.ptp(Hz) <= DRIFT * H_scale
    # and the top does move: the tilt R33 changes
    assert np.ptp(run.y[:, 8]) > 1e-3
