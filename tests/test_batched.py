"""Batched evaluation: every function of both backends on (N × n) states and time vectors equals the
same function called state by state (the compiled backend loops in C, the lambdified one in Python)."""

from __future__ import annotations

import numpy as np
import pytest

from compiled_models import compiled, derived
from mfm_sym.codegen.checking import sample_inputs
from mfm_sym.numeric.build import compiler_found

BACKENDS = ["lambdify", pytest.param("c", marks=pytest.mark.skipif(not compiler_found(), reason="no C compiler"))]
NAMES = ["ship_crane_at_sea", "two_link_arm", "heavy_top", "planar_free_arm"]
N = 7


def _backend(name: str, kind: str):
    return compiled(name) if kind == "c" else derived(name).numeric


def _batch(name: str, seed: int = 5):
    dm = derived(name)
    ss = sample_inputs(dm, N, seed)
    T = np.array([s.t for s in ss])
    Q = np.array([s.q for s in ss])
    U = np.array([s.u for s in ss])
    p = dict(zip(dm.parameters, ss[0].p))
    return T, Q, U, p


def _same(batched, rows, rtol=1e-13):
    if isinstance(batched, dict):
        assert list(batched) == list(rows[0])
        for k, v in batched.items():
            np.testing.assert_allclose(v, [r[k] for r in rows], rtol=rtol, atol=1e-12)
        return
    if isinstance(batched, tuple):
        for i, part in enumerate(batched):
            np.testing.assert_allclose(part, np.array([r[i] for r in rows]), rtol=rtol, atol=1e-12)
        return
    np.testing.assert_allclose(batched, np.array(rows), rtol=rtol, atol=1e-12)


@pytest.mark.parametrize("kind", BACKENDS)
@pytest.mark.parametrize("name", NAMES)
def test_batches_equal_state_by_state(name, kind):
    b = _backend(name, kind)
    T, Q, U, p = _batch(name)
    A = np.random.default_rng(1).normal(size=U.shape)
    Y = np.concatenate([Q, U], axis=1)
    n, nq = len(b.speeds), len(b.coordinates)
    M = b.mass_matrix(T, Q, p)
    assert M.shape == (N, n, n)
    _same(M, [b.mass_matrix(t, q, p) for t, q in zip(T, Q)])
    _same(b.forcing(T, Q, U, p), [b.forcing(t, q, u, p) for t, q, u in zip(T, Q, U)])
    _same(b.mass_matrix_and_forcing(T, Q, U, p), [b.mass_matrix_and_forcing(t, q, u, p) for t, q, u in zip(T, Q, U)])
    qd = b.qdot(T, Q, U, p)
    assert qd.shape == (N, nq)
    _same(qd, [b.qdot(t, q, u, p) for t, q, u in zip(T, Q, U)])
    _same(b.accelerations(T, Q, U, p), [b.accelerations(t, q, u, p) for t, q, u in zip(T, Q, U)])
    _same(b.rhs(T, Y, p), [b.rhs(t, y, p) for t, y in zip(T, Y)])
    _same(b.inverse_dynamics(T, Q, U, A, p), [b.inverse_dynamics(t, q, u, a, p) for t, q, u, a in zip(T, Q, U, A)])
    _same(b.energy(T, Q, U, p), [b.energy(t, q, u, p) for t, q, u in zip(T, Q, U)])
    jf = b.joint_forces(T, Q, U, p)
    if jf:
        _same(jf, [b.joint_forces(t, q, u, p) for t, q, u in zip(T, Q, U)])
    if b.model.dim == 3:
        _same(b.momenta(T, Q, U, p), [b.momenta(t, q, u, p) for t, q, u in zip(T, Q, U)])
    pr = b.prescribed(T, p)
    assert pr.shape == (N, len(b.model.prescriptions), 3)
    _same(pr, [b.prescribed(t, p) for t in T])


@pytest.mark.parametrize("kind", BACKENDS)
def test_one_time_or_one_state_broadcasts(kind):
    b = _backend("ship_crane_at_sea", kind)
    T, Q, U, p = _batch("ship_crane_at_sea")
    # one t for N states
    _same(b.forcing(0.7, Q, U, p), [b.forcing(0.7, q, u, p) for q, u in zip(Q, U)])
    # N times for one state: the prescribed motions move, the state does not
    f = b.forcing(T, Q[0], U[0], p)
    assert f.shape == (N, len(b.speeds))
    _same(f, [b.forcing(t, Q[0], U[0], p) for t in T])
    # u omitted: zero speeds
    _same(b.forcing(T, Q, None, p), [b.forcing(t, q, np.zeros(U.shape[1]), p) for t, q in zip(T, Q)])


@pytest.mark.parametrize("kind", BACKENDS)
def test_parameters_given_as_functions_of_time_in_a_batch(kind):
    b = _backend("two_link_arm", kind)
    T, Q, U, p = _batch("two_link_arm")
    p = dict(p, tau1=lambda t: np.sin(t), tau2=lambda t: 0.5 * t)
    _same(b.accelerations(T, Q, U, p), [b.accelerations(t, q, u, p) for t, q, u in zip(T, Q, U)])


@pytest.mark.parametrize("kind", BACKENDS)
def test_empty_batch(kind):
    b = _backend("two_link_arm", kind)
    _, _, _, p = _batch("two_link_arm")
    assert b.forcing(np.zeros(0), np.zeros((0, 2)), np.zeros((0, 2)), p).shape == (0, 2)
