"""Whole simulations in C (``simulate(..., backend="c")``, ``mfm simulate --backend c``) against the Python
integrators: the same steps give the same states to ~1e-12 for rk4, midpoint and lie-rk4, on a spherical
root, a free base with prescribed slewing and luffing, and a planar arm with motors."""

from __future__ import annotations

import numpy as np
import pytest

from compiled_models import CACHE, compiled, compiled_explicit, compiled_recursive, derived, needs_compiler
from mfm_sym.cli import main
from mfm_sym.numeric import ParameterError, SingularMassMatrixError
from mfm_sym.simulation import SimulationError, simulate

pytestmark = needs_compiler

CASES = {
    "heavy_top": ({"m": 1.0, "A": 0.02, "C": 0.04, "l": 0.1, "g": 9.81}, {"pitch1": 0.3, "omega1_3": 30.0}, 0.005, 0.5),
    "two_link_arm": ({"m1": 1.0, "m2": 0.7, "J1": 0.05, "J2": 0.03, "L1": 0.6, "l1": 0.3, "l2": 0.25, "g": 9.81,
                      "tau1": 0.4, "tau2": -0.1}, {"theta1": 0.5, "theta2": -0.3}, 0.01, 1.0),
}


def _sea():
    from mfm_sym.models import default_parameters

    return default_parameters("ship_crane_at_sea"), {"roll1": 0.05, "omega1_2": 0.01}, 0.02, 2.0


@pytest.mark.parametrize("method", ["rk4", "midpoint", "lie-rk4"])
@pytest.mark.parametrize("name,path", [("heavy_top", "explicit"), ("two_link_arm", "explicit"),
                                       ("ship_crane_at_sea", "explicit"), ("heavy_top", "recursive"),
                                       ("two_link_arm", "recursive")])
def test_c_loop_equals_python_loop(name, path, method):
    # the explicit library against the lambdified Eq. 61; the recursive library against the Python
    # loop on its own functions: rk4's stages leave SO(3), where
    # the two forms of Eq. 61 need not agree (test_compiled checks them against each other on SO(3))
    p, initial, dt, t_end = _sea() if name == "ship_crane_at_sea" else CASES[name]
    cm = (compiled_explicit if path == "explicit" else compiled_recursive)(name)  # built once into the session cache
    reference = derived(name) if cm.dynamics == "explicit" else cm
    py = simulate(reference, t_end, dt, method, p, initial, record_every=3, backend="python")
    c = simulate(cm, t_end, dt, method, p, initial, record_every=3)
    assert (c.stats["backend"], c.stats["loop"]) == ("c", "c")
    assert py.stats["loop"] == "python"
    assert c.stats["steps"] == py.stats["steps"]
    np.testing.assert_array_equal(c.t, py.t)
    scale = max(1.0, float(np.max(np.abs(py.q))), float(np.max(np.abs(py.u))))
    assert np.max(np.abs(c.q - py.q)) <= 1e-12 * scale
    assert np.max(np.abs(c.u - py.u)) <= 1e-12 * scale
    np.testing.assert_allclose(c.E, py.E, rtol=1e-11, atol=1e-11)
    if c.prescribed.size:
        np.testing.assert_allclose(c.prescribed, py.prescribed, rtol=1e-13, atol=1e-13)


def test_lie_rk4_in_c_stays_on_so3():
    p, initial, _, _ = CASES["heavy_top"]
    res = simulate(compiled("heavy_top"), 20.0, 0.002, "lie-rk4", p, initial, record_every=1000)
    assert res.orthogonality_error().max() < 1e-12
    assert abs(res.E[-1] - res.E[0]) < 1e-7


def test_backend_c_from_a_derived_model_compiles_it():
    p, initial, dt, t_end = CASES["two_link_arm"]
    res = simulate(derived("two_link_arm"), t_end, dt, "rk4", p, initial, backend="c")
    assert (res.stats["backend"], res.stats["loop"]) == ("c", "c")
    mixed = simulate(compiled("two_link_arm"), t_end, dt, "rk4", p, initial, backend="python")
    assert (mixed.stats["backend"], mixed.stats["loop"]) == ("c", "python")  # compiled functions, Python loop
    np.testing.assert_allclose(mixed.q, res.q, rtol=1e-12, atol=1e-12)


def test_callable_parameter_is_refused_in_c():
    p, initial, dt, t_end = CASES["two_link_arm"]
    p = dict(p, tau1=lambda t: np.sin(t))
    with pytest.raises(ParameterError, match="tau1 are Python callables of t.*backend='python'"):
        simulate(compiled("two_link_arm"), t_end, dt, "rk4", p, initial)


def test_errors_in_the_c_loop():
    p, initial, dt, _ = CASES["two_link_arm"]
    with pytest.raises(SimulationError, match="non-finite at t = "):
        simulate(compiled("two_link_arm"), 50.0, 2.0, "rk4", dict(p, tau1=1e6), initial)
    with pytest.raises(SingularMassMatrixError, match="theta"):
        simulate(compiled("two_link_arm"), 1.0, dt, "rk4", dict(p, m1=0.0, m2=0.0, J1=0.0, J2=0.0), initial)
    with pytest.raises(SimulationError, match="unknown backend 'fortran'"):
        simulate(derived("two_link_arm"), 1.0, dt, "rk4", p, initial, backend="fortran")


def test_solve_ivp_with_the_compiled_rhs():
    p, initial, _, _ = CASES["two_link_arm"]
    a = simulate(compiled("two_link_arm"), 1.0, 0.1, "solve_ivp", p, initial)
    b = simulate(derived("two_link_arm"), 1.0, 0.1, "solve_ivp", p, initial)
    np.testing.assert_allclose(a.q, b.q, rtol=1e-8, atol=1e-9)  # adaptive steps: round-off may move a step


def test_cli_backend_c(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("MFM_CACHE_DIR", CACHE)
    csv_c, csv_py = tmp_path / "c.csv", tmp_path / "py.csv"
    args = ["simulate", "heavy_top", "--t-end", "0.2", "--dt", "0.01", "--method", "lie-rk4", "--quiet"]
    assert main([*args, "--backend", "c", "--csv", str(csv_c)]) == 0
    assert main([*args, "--csv", str(csv_py)]) == 0
    a = np.loadtxt(csv_c, delimiter=",", skiprows=1)
    b = np.loadtxt(csv_py, delimiter=",", skiprows=1)
    np.testing.assert_allclose(a, b, rtol=1e-11, atol=1e-12)
    assert main([*args, "--backend", "cuda"]) == 2


def test_backend_auto_takes_c_when_it_can(monkeypatch):
    p, initial, dt, t_end = CASES["two_link_arm"]
    auto = simulate(derived("two_link_arm"), t_end, dt, "rk4", p, initial, backend="auto")
    py = simulate(derived("two_link_arm"), t_end, dt, "rk4", p, initial, backend="python")
    assert (auto.stats["backend"], auto.stats["loop"]) == ("c", "c")
    np.testing.assert_allclose(auto.q, py.q, rtol=1e-12, atol=1e-12)
    # a callable parameter cannot be compiled in: the Python loop, without an error
    timed = simulate(derived("two_link_arm"), t_end, dt, "rk4", dict(p, tau1=lambda t: 0.4), initial, backend="auto")
    assert timed.stats["loop"] == "python"
    np.testing.assert_allclose(timed.q, py.q, rtol=1e-12, atol=1e-12)
    # no C compiler on the machine: the lambdified functions and the Python loop
    monkeypatch.setenv("CC", "no-such-c-compiler")
    plain = simulate(derived("two_link_arm"), t_end, dt, "rk4", p, initial, backend="auto")
    assert (plain.stats["backend"], plain.stats["loop"]) == ("lambdify", "python")
    np.testing.assert_array_equal(plain.q, py.q)
