"""mfm_sym.thesis.least_roll.held_dynamics: the boom (and in f_hold the crane) held by the motor torques.

Checked against the CasADi model's own accelerations (Eq. 61 solved for u̇) and joint rates at random
states: the torques f_slew and f_hold use give those accelerations and hold the joints they hold.
"""

import numpy as np
import pytest

casadi = pytest.importorskip("casadi", reason="the least-roll slew needs casadi (pip install 'mfm_sym[control]')")

from mfm_sym.thesis import least_roll  # noqa: E402


@pytest.fixture(scope="module")
def held():
    return least_roll.held_dynamics()


def _random_state(dm, rng):
    q0, _ = least_roll._start()
    q = np.array(q0, dtype=float)
    for name in ("phi", "xi", "x1_1", "x1_2", "x1_3"):
        q[dm.coordinates.index(name)] += rng.uniform(-0.3, 0.3)
    return q, rng.uniform(-0.2, 0.2, len(dm.speeds))


def test_slew_holds_the_boom_and_accelerates_as_the_model(held):
    f_slew, _, dm, cas, p = held
    P = cas.parameter_vector(p)
    rng = np.random.default_rng(7)
    ixi = dm.speeds.index("xi_dot")
    for _ in range(3):
        q, u = _random_state(dm, rng)
        Mc = rng.uniform(-1500, 1500)
        qdot, udot = (np.array(v, dtype=float).ravel() for v in f_slew(q, u, Mc))
        assert abs(udot[ixi]) < 1e-9 * max(1.0, np.abs(udot).max())
        # the boom torque that holds it, from the model's accelerations at two boom torques
        a0 = np.array(cas.accelerations(0, q, u, P, [Mc, 0.0]), dtype=float).ravel()
        a1 = np.array(cas.accelerations(0, q, u, P, [Mc, 1.0]), dtype=float).ravel()
        Mb = -a0[ixi] / (a1[ixi] - a0[ixi])
        expected = np.array(cas.accelerations(0, q, u, P, [Mc, Mb]), dtype=float).ravel()
        np.testing.assert_allclose(udot, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
        np.testing.assert_allclose(qdot, np.array(cas.qdot(0, q, u, P, [Mc, Mb]), dtype=float).ravel(), rtol=1e-12, atol=1e-12)


def test_hold_keeps_crane_and_boom_and_its_torques_give_its_accelerations(held):
    _, f_hold, dm, cas, p = held
    P = cas.parameter_vector(p)
    rng = np.random.default_rng(8)
    iphi, ixi = dm.speeds.index("phi_dot"), dm.speeds.index("xi_dot")
    for _ in range(3):
        q, u = _random_state(dm, rng)
        qdot, udot, Mc, Mb = (np.array(v, dtype=float).ravel() for v in f_hold(q, u))
        scale = max(1.0, np.abs(udot).max())
        assert abs(udot[iphi]) < 1e-9 * scale and abs(udot[ixi]) < 1e-9 * scale
        expected = np.array(cas.accelerations(0, q, u, P, [Mc[0], Mb[0]]), dtype=float).ravel()
        np.testing.assert_allclose(udot, expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
        np.testing.assert_allclose(qdot, np.array(cas.qdot(0, q, u, P, [Mc[0], Mb[0]]), dtype=float).ravel(), rtol=1e-12, atol=1e-12)
