"""The compiled backend against the lambdified one: every function of the numeric interface, at random
states and parameters, on ready models with free bases, spherical roots, prescribed motions and motors
(relative error ≤ 1e-12); the on-disk cache; and bad input (each a clear error, never a crash)."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from compiled_models import CACHE, MODELS, TREE_MODELS, compiled, compiled_explicit, compiled_recursive, derived, needs_compiler
from mfm_sym import derive, models
from mfm_sym.codegen.checking import relative_error, sample_inputs
from mfm_sym.numeric import BuildError, CompilerNotFoundError, ParameterError, SingularMassMatrixError, StateError
from mfm_sym.numeric.build import build_library

pytestmark = needs_compiler
TOL = 1e-12
N_STATES = 12


def _states(name: str, n: int = N_STATES, seed: int = 3):
    dm = derived(name)
    return dm, [(s.t, np.array(s.q), np.array(s.u), dict(zip(dm.parameters, s.p))) for s in sample_inputs(dm, n, seed)]


def _flat(x) -> np.ndarray:
    if isinstance(x, dict):
        return np.array(list(x.values()), dtype=float)
    if isinstance(x, tuple):
        return np.concatenate([np.ravel(v) for v in x])
    return np.ravel(np.asarray(x, dtype=float))


def _error(a, b, dynamics: str) -> float:
    # the recursive passes sum in another order than Eq. 61 written out: a row that cancels is
    # judged on the scale of the whole vector (the explicit C has Eq. 61's own rounding, row by row)
    return relative_error(a, b) if dynamics == "explicit" else relative_error(a, b, floor=1.0)


@pytest.mark.parametrize("name,path", [(n, "explicit") for n in sorted(MODELS)]
                         + [(n, "recursive") for n in sorted(TREE_MODELS)])
def test_every_function_agrees_with_lambdify(name, path):
    dm, states = _states(name)
    c, py = (compiled_explicit if path == "explicit" else compiled_recursive)(name), dm.numeric
    assert c.dynamics == path
    assert (c.coordinates, c.speeds, c.parameters) == (py.coordinates, py.speeds, py.parameters)
    worst = {}
    for t, q, u, p in states:
        rng = np.random.default_rng(int(1e3 * t))
        ud = rng.normal(size=len(u))
        calls = {
            "mass_matrix": lambda b: b.mass_matrix(t, q, p),
            "forcing": lambda b: b.forcing(t, q, u, p),
            "mass_matrix_and_forcing": lambda b: b.mass_matrix_and_forcing(t, q, u, p),
            "accelerations": lambda b: b.accelerations(t, q, u, p),
            "qdot": lambda b: b.qdot(t, q, u, p),
            "rhs": lambda b: b.rhs(t, np.concatenate([q, u]), p),
            "energy": lambda b: b.energy(t, q, u, p),
            "joint_forces": lambda b: b.joint_forces(t, q, u, p),
            "inverse_dynamics": lambda b: b.inverse_dynamics(t, q, u, ud, p),
            "prescribed": lambda b: b.prescribed(t, p),
        }
        if dm.model.dim == 3:
            calls["momenta"] = lambda b: b.momenta(t, q, u, p)
        for fn, call in calls.items():
            a, b = _flat(call(c)), _flat(call(py))
            assert a.shape == b.shape, fn
            worst[fn] = max(worst.get(fn, 0.0), _error(a, b, c.dynamics) if b.size else 0.0)
    bad = {k: v for k, v in worst.items() if not v <= TOL}
    assert not bad, f"{name}: compiled differs from lambdify: {bad}"


def test_joint_forces_keys_and_types_match():
    t, q, u, p = _states("ship_crane_at_sea", 1)[1][0]
    a, b = compiled("ship_crane_at_sea").joint_forces(t, q, u, p), derived("ship_crane_at_sea").joint_forces(t, q, u, p)
    assert list(a) == list(b) == ["phi", "xi"] and all(isinstance(v, float) for v in a.values())


def test_compile_returns_one_object_per_model_and_folder():
    dm = derived("planar_pendulum")
    assert dm.compile(cache_dir=CACHE) is dm.compile(cache_dir=CACHE)


# ---------------------------------------------------------------------------------- the cache


def test_cache_reuses_a_library_and_keys_on_flags(tmp_path):
    dm = derive(models.planar_pendulum())
    a = dm.compile(cache_dir=tmp_path)
    assert a.built and a.path.parent == tmp_path
    b = derive(models.planar_pendulum()).compile(cache_dir=tmp_path)
    assert not b.built and b.path == a.path
    c = dm.compile(cache_dir=tmp_path, opt="-O1")
    assert c.built and c.path != a.path
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([a.path.name, c.path.name])  # no temporaries left


def test_cache_folder_from_the_environment(tmp_path, monkeypatch):
    monkeypatch.setenv("MFM_CACHE_DIR", str(tmp_path / "from-env"))
    cm = derive(models.planar_pendulum()).compile()
    assert cm.path.parent == tmp_path / "from-env"


def test_two_processes_building_the_same_model_at_once(tmp_path):
    script = textwrap.dedent(f"""
        import sys
        from mfm_sym import derive, models
        cm = derive(models.double_pendulum()).compile(cache_dir={str(tmp_path)!r})
        print(cm.path)
        print(cm.accelerations(0.0, [0.3, -0.2], [0.1, 0.2], {{n: 1.0 for n in cm.parameters}}).tolist())
    """)
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]), MFM_PROGRESS="0")
    procs = [subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                              text=True, env=env) for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1] for o in outs]
    assert outs[0][0] == outs[1][0]
    libs = [p for p in tmp_path.iterdir()]
    assert len(libs) == 1 and libs[0].suffix in (".so", ".dylib", ".dll")


def test_non_writable_cache_folder_is_a_clear_error(tmp_path):
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        if os.access(ro, os.W_OK):  # root writes anywhere on a normal file system: use one it cannot write
            ro = Path("/proc/self")
            if not ro.is_dir() or os.access(ro, os.W_OK):
                pytest.skip("no folder here that this user (root) cannot write")
        with pytest.raises(BuildError, match="not a writable folder.*MFM_CACHE_DIR"):
            derive(models.planar_pendulum()).compile(cache_dir=ro)
        with pytest.raises(BuildError, match="cannot create the cache folder"):
            derive(models.planar_pendulum()).compile(cache_dir=ro / "sub")
    finally:
        (tmp_path / "ro").chmod(0o700)


def test_cache_folder_that_is_a_file_is_a_clear_error(tmp_path):
    f = tmp_path / "a-file"
    f.write_text("")
    with pytest.raises(BuildError, match="cannot create the cache folder .*a-file.*pass cache_dir= or set MFM_CACHE_DIR"):
        derive(models.planar_pendulum()).compile(cache_dir=f)
    with pytest.raises(BuildError, match="cannot create the cache folder"):
        derive(models.planar_pendulum()).compile(cache_dir=f / "sub")


def test_no_compiler_says_what_to_install(tmp_path, monkeypatch):
    monkeypatch.delenv("CC", raising=False)
    monkeypatch.setenv("PATH", str(tmp_path))
    with pytest.raises(CompilerNotFoundError) as err:
        build_library("int x;", "nothing", cache_dir=tmp_path)
    msg = str(err.value)
    assert "\n" not in msg and "install" in msg and "gcc" in msg
    monkeypatch.setenv("CC", "no-such-compiler-xyz")
    with pytest.raises(CompilerNotFoundError, match="CC='no-such-compiler-xyz' is not found"):
        build_library("int x;", "nothing", cache_dir=tmp_path)


def test_compiler_errors_are_reported(tmp_path):
    with pytest.raises(BuildError, match="compiling the C code of broken failed"):
        build_library("this is not C", "broken", cache_dir=tmp_path)


# ---------------------------------------------------------------------------------- bad input


@pytest.fixture(scope="module")
def crane():
    cm = compiled("ship_crane")
    rng = np.random.default_rng(0)
    p = {n: float(rng.uniform(0.5, 2.0)) for n in cm.parameters}
    q = cm.initial_configuration()
    return cm, q, np.zeros(len(cm.speeds)), p


def test_missing_parameters_at_call_time(crane):
    cm, q, u, p = crane
    p = dict(p)
    del p["m2"], p["Mc"]
    with pytest.raises(ParameterError, match="missing parameter values for m2 .needed by mass_matrix"):
        cm.mass_matrix(0.0, q, p)
    with pytest.raises(ParameterError, match="missing parameter values for m2, Mc .needed by forcing"):
        cm.forcing(0.0, q, u, p)
    with pytest.raises(ParameterError, match="'m1' = 'heavy' is not a number"):
        cm.mass_matrix(0.0, q, dict(crane[3], m1="heavy"))
    with pytest.raises(ParameterError, match="'m1' = nan is not finite"):
        cm.mass_matrix(0.0, q, dict(crane[3], m1=float("nan")))


def test_wrong_shapes(crane):
    cm, q, u, p = crane
    with pytest.raises(StateError, match=r"q needs 14 values \(x1_1, .*per state, got shape \(13,\)"):
        cm.mass_matrix(0.0, q[:-1], p)
    with pytest.raises(StateError, match="u needs 8 values"):
        cm.forcing(0.0, q, np.zeros((3, 7)), p)
    with pytest.raises(StateError, match="u has 2 states where 3 are expected"):
        cm.forcing(0.0, np.tile(q, (3, 1)), np.zeros((2, 8)), p)
    with pytest.raises(StateError, match="2 times for 3 states"):
        cm.forcing([0.0, 1.0], np.tile(q, (3, 1)), u, p)
    with pytest.raises(StateError, match=r"y = \[q, u\] needs 22 values"):
        cm.rhs(0.0, np.zeros(21), p)
    with pytest.raises(StateError, match="q must be numbers"):
        cm.mass_matrix(0.0, ["a"] * 14, p)
    with pytest.raises(StateError, match="u_dot needs 8 values"):
        cm.inverse_dynamics(0.0, q, u, np.zeros(9), p)


def test_nan_states_are_named(crane):
    cm, q, u, p = crane
    qb = np.tile(q, (4, 1))
    qb[2, 5] = np.nan
    with pytest.raises(StateError, match=r"q\[R1_13\] = nan is not finite \(state 2\)"):
        cm.accelerations(0.0, qb, u, p)
    ub = u.copy()
    ub[7] = np.inf
    with pytest.raises(StateError, match=r"u\[xi_dot\] = inf is not finite"):
        cm.forcing(0.0, q, ub, p)
    with pytest.raises(StateError, match="t = nan is not finite"):
        cm.forcing(float("nan"), q, u, p)
    cm.accelerations(0.0, q, u, p)  # the single-state path, warmed with these parameters
    qn = q.copy()
    qn[0] = np.nan
    with pytest.raises(StateError, match=r"q\[x1_1\] = nan is not finite"):
        cm.accelerations(0.0, qn, u, p)
    with pytest.raises(StateError, match=r"q\[x1_1\] = nan is not finite"):
        cm.rhs(0.0, np.concatenate([qn, u]), p)


def test_singular_mass_matrix_names_the_speed():
    cm = compiled("planar_pendulum")
    p = {"m": 0.0, "J": 0.0, "l": 0.5, "g": 9.81}
    with pytest.raises(SingularMassMatrixError, match="theta_dot"):
        cm.accelerations(0.0, [0.1], [0.0], p)
    with pytest.raises(SingularMassMatrixError, match="theta_dot"):
        cm.rhs(0.0, [0.1, 0.0], p)


def test_single_state_fast_path_sees_a_changed_parameter_dict():
    cm = compiled("two_link_arm")
    p = {n: 1.0 for n in cm.parameters}
    q, u = np.array([0.3, -0.4]), np.array([0.1, 0.2])
    a = cm.accelerations(0.0, q, u, p)
    p["tau1"] = 5.0  # the same dict, changed in place
    b = cm.accelerations(0.0, q, u, p)
    np.testing.assert_allclose(b, derived("two_link_arm").accelerations(0.0, q, u, p), rtol=1e-13)
    assert not np.allclose(a, b)
    # lists, integer arrays and a batch of one take the general path and agree
    np.testing.assert_allclose(cm.accelerations(0, [0.3, -0.4], [0.1, 0.2], p), b, rtol=1e-15)
    np.testing.assert_allclose(cm.accelerations(0.0, q[None], u[None], p)[0], b, rtol=1e-15)


def test_threads_share_a_compiled_model():
    from concurrent.futures import ThreadPoolExecutor

    cm = compiled("two_link_arm")
    p = {n: 1.0 for n in cm.parameters}
    rng = np.random.default_rng(9)
    Q, U = rng.normal(size=(400, 2)), rng.normal(size=(400, 2))
    ref = cm.accelerations(0.0, Q, U, p)
    with ThreadPoolExecutor(4) as pool:
        out = list(pool.map(lambda k: cm.accelerations(0.0, Q[k], U[k], p), range(400)))
    np.testing.assert_array_equal(np.array(out), ref)


# ---------------------------------------------------------------------------------- bound parameters


@pytest.mark.parametrize("name", sorted(MODELS))
def test_bound_parameters_agree_with_the_general_path(name):
    dm, states = _states(name, n=4, seed=5)
    for backend in (compiled(name), dm.numeric):
        for t, q, u, p in states:
            b = backend.bind(p)
            y = np.concatenate([q, u])
            pairs = [(b.accelerations(t, q, u), backend.accelerations(t, q, u, dict(p))),
                     (b.rhs(t, y), backend.rhs(t, y, dict(p))),
                     (b.mass_matrix(t, q), backend.mass_matrix(t, q, dict(p))),
                     (b.forcing(t, q, u), backend.forcing(t, q, u, dict(p))),
                     (b.mass_matrix_and_forcing(t, q, u), backend.mass_matrix_and_forcing(t, q, u, dict(p))),
                     (b.energy(t, q, u), backend.energy(t, q, u, dict(p)))]
            for got, ref in pairs:
                assert relative_error(_flat(got), _flat(ref)) <= TOL, (name, backend.backend)
            # a batch through the bound object loops in C / numpy and agrees with the single states
            Q, U = np.tile(q, (3, 1)), np.tile(u, (3, 1))
            np.testing.assert_allclose(b.accelerations(t, Q, U), np.tile(b.accelerations(t, q, u), (3, 1)),
                                       rtol=1e-13, atol=1e-13)


def test_bound_parameters_refuse_bad_input(crane):
    cm, q, u, p = crane
    b = cm.bind(p)
    b.accelerations(0.0, q, u)  # the fast path, warmed
    qn = q.copy()
    qn[0] = np.nan
    with pytest.raises(StateError, match=r"q\[x1_1\] = nan is not finite"):
        b.accelerations(0.0, qn, u)
    with pytest.raises(StateError, match=r"u\[xi_dot\] = inf is not finite"):
        b.rhs(0.0, np.concatenate([q, u[:-1], [np.inf]]))
    with pytest.raises(StateError, match="t = nan is not finite"):
        b.accelerations(float("nan"), q, u)
    with pytest.raises(StateError, match=r"q needs 14 values .*got shape \(13,\)"):
        b.accelerations(0.0, q[:-1], u)
    with pytest.raises(StateError, match=r"q needs 14 values .*got shape \(1, 15\)"):
        b.accelerations(0.0, np.zeros((1, 15)), u)
    with pytest.raises(StateError, match=r"y = \[q, u\] needs 22 values"):
        b.rhs(0.0, np.zeros(21))
    missing = dict(p)
    del missing["Mc"]
    with pytest.raises(ParameterError, match="missing parameter values for Mc .needed by accelerations"):
        cm.bind(missing).accelerations(0.0, q, u)
    with pytest.raises(ParameterError, match="'m1' = nan is not finite"):
        cm.bind(dict(p, m1=float("nan"))).accelerations(0.0, q, u)
    with pytest.raises(ParameterError, match="must be a dict"):
        cm.bind([1.0, 2.0])
    # the values are copied when binding: a later change of the dict is not seen
    p2 = dict(p)
    b2 = cm.bind(p2)
    a = b2.accelerations(0.0, q, u)
    p2["m1"] *= 2.0
    np.testing.assert_array_equal(b2.accelerations(0.0, q, u), a)
    assert not np.allclose(cm.accelerations(0.0, q, u, p2), a)


def test_bound_parameters_with_a_callable_take_the_general_path():
    cm, py = compiled("two_link_arm"), derived("two_link_arm").numeric
    p = {n: 1.0 for n in cm.parameters}
    p["tau1"] = lambda t: 2.0 * t
    q, u = np.array([0.3, -0.4]), np.array([0.1, 0.2])
    for t in (0.0, 0.5):
        np.testing.assert_allclose(cm.bind(p).accelerations(t, q, u), py.accelerations(t, q, u, p), rtol=1e-12)


def test_threads_share_a_bound_object():
    from concurrent.futures import ThreadPoolExecutor

    cm = compiled("two_link_arm")
    b = cm.bind({n: 1.0 for n in cm.parameters})
    rng = np.random.default_rng(11)
    Q, U = rng.normal(size=(400, 2)), rng.normal(size=(400, 2))
    ref = b.accelerations(0.0, Q, U)
    with ThreadPoolExecutor(4) as pool:
        out = list(pool.map(lambda k: b.accelerations(0.0, Q[k], U[k]), range(400)))
    np.testing.assert_array_equal(np.array(out), ref)


@pytest.mark.parametrize("name", sorted(MODELS))
def test_batches_two_states_at_a_time_agree_with_single_states(name):
    # the batch kernels evaluate states in pairs (two doubles per vector instruction), the last of
    # an odd batch alone; the single-state path is the scalar code
    dm, states = _states(name, n=5, seed=7)
    c = compiled_explicit(name)
    # every ready model but the one with a branch (a piecewise prescribed motion) has the kernel
    branches = name == "simplified_ship_crane_boom_rate"
    assert ("#define MFMW_TWO_LANES 1" in c.source) is not branches
    T = np.array([s[0] for s in states])
    Q, U = np.array([s[1] for s in states]), np.array([s[2] for s in states])
    p = states[0][3]
    A, Y = c.accelerations(T, Q, U, p), c.rhs(T, np.hstack([Q, U]), p)
    for k in range(len(T)):
        assert relative_error(A[k], c.accelerations(T[k], Q[k], U[k], p)) <= 1e-14, (name, k)
        assert relative_error(Y[k], c.rhs(T[k], np.concatenate([Q[k], U[k]]), p)) <= 1e-14, (name, k)
        assert relative_error(A[k], dm.numeric.accelerations(T[k], Q[k], U[k], p)) <= TOL, (name, k)


def test_two_state_kernel_is_left_out_where_the_code_branches():
    from mfm_sym.codegen import system_of
    from mfm_sym.numeric.compiled import two_lane_dynamics

    assert two_lane_dynamics(system_of(derived("planar_pendulum"))) is not None
    system = system_of(derived("simplified_ship_crane_boom_rate"))
    assert any(d.kind == "piecewise" for d in system.block("mass", "forcing", "qdot").definitions)
    assert two_lane_dynamics(system) is None


def test_a_compiler_refusing_the_two_state_kernel_still_builds(tmp_path, monkeypatch):
    from mfm_sym.numeric import compiled as cmod

    monkeypatch.setattr(cmod, "two_lane_dynamics", lambda system: "#define MFMW_TWO_LANES 1\nstatic void dynamics2(void) { not C }\n")
    dm = derive(models.planar_pendulum())
    c = dm.compile(cache_dir=tmp_path)
    assert "#define MFMW_TWO_LANES" not in c.source
    p = {"m": 1.0, "J": 0.1, "l": 0.5, "g": 9.81}
    Q, U = np.array([[0.1], [0.2], [0.3]]), np.array([[0.0], [1.0], [-1.0]])
    np.testing.assert_allclose(c.accelerations(0.0, Q, U, p), dm.numeric.accelerations(0.0, Q, U, p), rtol=1e-12)
