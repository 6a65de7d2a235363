"""dm.to_casadi(): casadi.Functions equal to the compiled backend (1e-12) at random states, and their
AD Jacobians (casadi's own differentiation of the tangent-coordinate field) equal to the exact
Jacobians of mfm_sym.linearization (1e-10)."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest

from compiled_models import compiled, derived, needs_compiler
from mfm_sym import models
from mfm_sym.linearization import exp_so3

ca = pytest.importorskip("casadi")  # in the test extra: installed wherever the suite runs

pytestmark = needs_compiler


@lru_cache(maxsize=None)
def _model(name):
    dm = derived(name)
    return dm, compiled(name), dm.to_casadi(), models.default_parameters(name)


def _states(dm, n, seed):
    rng = np.random.default_rng(seed)
    lay = dm.linear.layout
    for _ in range(n):
        q = np.array(dm.numeric.initial_configuration(), dtype=float)
        for k, i in lay.plain:
            q[i] = rng.uniform(-1, 1)
        for rb in lay.rotations:
            q[rb.q_offset:rb.q_offset + 9] = exp_so3(rng.uniform(-0.6, 0.6, 3)).reshape(9)
        yield float(rng.uniform(0, 5)), q, rng.uniform(-0.5, 0.5, len(dm.speeds)), rng.uniform(-300, 300, len(dm.inputs))


@pytest.mark.parametrize("name", ["ship_crane", "heavy_top"])
def test_casadi_functions_equal_the_compiled_backend(name):
    dm, cm, cas, p0 = _model(name)
    assert cas.inputs == dm.inputs and cas.parameters == [n for n in dm.parameters if n not in dm.inputs]
    assert cas.rhs.name_in() == ["t", "q", "u", "p", "w"]
    for t, q, u, w in _states(dm, 3, seed=7):
        p = {**p0, **dict(zip(dm.inputs, w))}
        P, W = cas.parameter_vector(p), cas.input_vector(p)
        M = np.array(cas.mass_matrix(t, q, P, W))
        f = np.array(cas.forcing(t, q, u, P, W)).ravel()
        Mc, fc = cm.mass_matrix_and_forcing(t, q, u, p)
        assert np.max(np.abs(M - Mc)) <= 1e-12 * np.max(np.abs(Mc))
        assert np.max(np.abs(f - fc)) <= 1e-12 * max(1.0, np.max(np.abs(fc)))
        yd = np.array(cas.rhs(t, q, u, P, W)).ravel()
        yc = cm.rhs(t, np.concatenate([q, u]), p)
        assert np.max(np.abs(yd - yc)) <= 1e-12 * max(1.0, np.max(np.abs(yc)))


@pytest.mark.parametrize("name", ["ship_crane", "heavy_top"])
def test_casadi_ad_jacobians_equal_the_exact_ones(name):
    dm, cm, cas, p0 = _model(name)
    ny = len(dm.tangent_coordinates) + len(dm.speeds)
    T, Q, U = ca.MX.sym("t"), ca.MX.sym("q", len(dm.coordinates)), ca.MX.sym("u", len(dm.speeds))
    P, W = ca.MX.sym("p", len(cas.parameters)), ca.MX.sym("w", len(cas.inputs))
    dy = ca.MX.sym("dy", ny)
    field = cas.tangent_rhs(T, Q, U, P, W, dy)
    ad = ca.Function("ad", [T, Q, U, P, W, dy], [ca.jacobian(field, dy), ca.jacobian(field, W)])
    for t, q, u, w in _states(dm, 3, seed=8):
        p = {**p0, **dict(zip(dm.inputs, w))}
        A, B = dm.linearize(q, u, p, t=t, backend=cm)
        Aad, Bad = (np.array(x) for x in ad(t, q, u, cas.parameter_vector(p), cas.input_vector(p), np.zeros(ny)))
        assert np.max(np.abs(Aad - A)) <= 1e-10 * np.max(np.abs(A))
        if B.size:
            assert np.max(np.abs(Bad - B)) <= 1e-10 * np.max(np.abs(B))
        Ae, Be = (np.array(x) for x in cas.jacobians(t, q, u, cas.parameter_vector(p), cas.input_vector(p)))
        assert np.max(np.abs(Ae - A)) <= 1e-10 * np.max(np.abs(A))
