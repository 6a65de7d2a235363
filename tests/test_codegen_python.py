"""Generated Python (numpy only) against the engine, run in a subprocess where sympy and mfm_sym
cannot be imported.

For every model of :data:`mfm_sym.codegen.checking.CHECK_MODELS`, at 20 random states the
generated mass matrix, forcing, q̇, prescribed motion, rhs, one RK4 step and one SO(3) step
must equal the engine's lambdified functions (and steppers written out again with numpy) to
1e-12 relative. The SO(3) stepper is also checked against a closed form (a torque-free sphere
turns as R(t) = R(0) exp(t ω̃)), Rodrigues' formula against ``scipy.linalg.expm``, and
roll/pitch/yaw against the rotations they name. Also here: the API of ``generate`` and the
byte-for-byte determinism of every language across processes with different hash seeds.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from mfm_sym import Model, Revolute, derive, models
from mfm_sym.codegen import LANGUAGES, CodegenError, generate, generate_source
from mfm_sym.codegen.checking import CHECK_MODELS, compare_with_reference, sample_inputs
from mfm_sym.lie.numeric import rot1, rot2, rot3, tilde

TOLERANCE = 1e-12
N_STATES = 20

DRIVER = r'''
import importlib.util, json, sys
sys.modules["sympy"] = None      # the generated module must run without sympy ...
sys.modules["mfm_sym"] = None    # ... and without mfm_sym
spec = importlib.util.spec_from_file_location("generated", sys.argv[1])
m = importlib.util.module_from_spec(spec)
spec.loader.exec_module(m)
out = []
for s in json.load(open(sys.argv[2])):
    t, q, u, p, dt = s["t"], s["q"], s["u"], s["p"], s["dt"]
    y = q + u
    named = dict(zip(m.PARAMETERS, p))
    out.append({
        "prescribed": m.prescribed(t, p).tolist(),
        "mass_matrix": m.mass_matrix(t, q, p).tolist(),
        "forcing": m.forcing(t, q, u, p).tolist(),
        "qdot": m.qdot(t, q, u, p).tolist(),
        "rhs": m.rhs(t, y, named).tolist(),
        "rk4_step": m.rk4_step(t, y, dt, p).tolist(),
        "so3_step": m.so3_step(t, y, dt, p).tolist(),
        "step": m.step(y, t, dt, named).tolist(),
    })
json.dump(out, sys.stdout)
'''


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(CHECK_MODELS[name]())


@lru_cache(maxsize=None)
def python_source(name: str) -> tuple[str, str]:
    [(file, text)] = generate_source(derived(name), "python").items()
    return file, text


def load_module(tmp_path: Path, name: str):
    """The generated module, imported in this process (for the tests that need no isolation)."""
    import importlib.util

    file, text = python_source(name)
    path = tmp_path / file
    path.write_text(text)
    spec = importlib.util.spec_from_file_location(f"generated_{name}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def run_isolated(tmp_path: Path, name: str, samples) -> list[dict]:
    file, text = python_source(name)
    (tmp_path / file).write_text(text)
    (tmp_path / "driver.py").write_text(DRIVER)
    (tmp_path / "inputs.json").write_text(json.dumps(
        [{"t": s.t, "q": list(s.q), "u": list(s.u), "p": list(s.p), "dt": s.dt} for s in samples]))
    r = subprocess.run([sys.executable, str(tmp_path / "driver.py"), str(tmp_path / file), str(tmp_path / "inputs.json")],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@pytest.mark.parametrize("name", list(CHECK_MODELS))
def test_generated_python_matches_the_engine(tmp_path, name):
    dm = derived(name)
    samples = sample_inputs(dm, N_STATES, seed=11)
    results = run_isolated(tmp_path, name, samples)
    worst = compare_with_reference(dm, samples, results, TOLERANCE)
    print(name, {k: f"{v:.1e}" for k, v in worst.items()})


def test_generated_python_imports_numpy_and_math_only():
    _, text = python_source("ship_crane")
    imports = sorted(set(re.findall(r"^(?:import|from) (\w+)", text, flags=re.M)))
    assert imports == ["collections", "math", "numpy"]


# ------------------------------------------------------------------------------ steppers, Lie layer


def test_so3_step_is_exact_for_a_torque_free_sphere(tmp_path):
    """J1 = J2 = J3: ω stays constant, so R(t) = R(0) exp(t ω̃) and x(t) = x(0) + t ẋ exactly."""
    mod = load_module(tmp_path, "rigid_body")
    rng = np.random.default_rng(3)
    p = {"m": 2.0, "J1": 1.5, "J2": 1.5, "J3": 1.5}
    R0 = scipy.linalg.expm(tilde(rng.normal(size=3)))
    x0, v, w = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3) * 2
    y = np.concatenate([x0, R0.ravel(), v, w])
    dt, steps = 0.05, 200
    for k in range(steps):
        y = mod.step(y, k * dt, dt, p)
    T = steps * dt
    # exact but for round-off accumulated over 200 products (a second-order error would be ~1e-3)
    np.testing.assert_allclose(y[3:12].reshape(3, 3), R0 @ scipy.linalg.expm(T * tilde(w)), rtol=0, atol=1e-11)
    np.testing.assert_allclose(y[:3], x0 + T * v, rtol=0, atol=1e-12)
    np.testing.assert_allclose(y[12:], np.concatenate([v, w]), rtol=0, atol=1e-13)


def test_so3_step_stays_on_so3_and_converges_at_second_order(tmp_path):
    """Heavy top: after many steps R is still a rotation (the plain RK4 step drifts off), and
    halving dt divides the error against a tight solve_ivp run by about 4."""
    from scipy.integrate import solve_ivp

    mod = load_module(tmp_path, "heavy_top")
    dm = derived("heavy_top")
    p = {"A": 1.0, "C": 0.6, "g": 9.81, "l": 0.4, "m": 1.2}
    R0 = rot1(0.3) @ rot2(0.2)
    y0 = np.concatenate([R0.ravel(), [0.3, -0.2, 8.0]])
    T = 2.0
    ref = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0, T), y0, rtol=1e-12, atol=1e-12, method="DOP853").y[:, -1]
    errors = []
    for n in (200, 400):
        y = y0.copy()
        yr = y0.copy()
        for k in range(n):
            y = mod.so3_step(k * T / n, y, T / n, p)
            yr = mod.rk4_step(k * T / n, yr, T / n, p)
        R = y[:9].reshape(3, 3)
        assert np.linalg.norm(R.T @ R - np.eye(3)) < 1e-13
        assert abs(np.linalg.det(R) - 1) < 1e-13
        Rr = yr[:9].reshape(3, 3)
        assert np.linalg.norm(Rr.T @ Rr - np.eye(3)) > 1e-12  # the plain step is not on SO(3)
        errors.append(np.linalg.norm(y - ref))
    assert 3.0 < errors[0] / errors[1] < 5.0, errors


def test_exp_so3_matches_the_matrix_exponential(tmp_path):
    mod = load_module(tmp_path, "heavy_top")
    rng = np.random.default_rng(5)
    cases = [np.zeros(3), np.array([1e-12, 0, 0]), np.array([0, 3e-5, -2e-5]), np.array([1e-4, 0, 0]),
             np.array([0, 0, np.pi]), np.array([0, 3.0, 1.0])] + [rng.normal(size=3) * s for s in (1e-6, 1e-3, 0.5, 3.0)]
    for w in cases:
        for dt in (1.0, 0.05):
            E = mod.exp_so3(w, dt)
            X = scipy.linalg.expm(dt * tilde(w))
            assert np.max(np.abs(E - X)) < 2e-15 * max(1.0, np.linalg.norm(dt * w)), (w, dt)
    assert np.array_equal(mod.exp_so3([0.0, 0.0, 0.0], 0.1), np.eye(3))


def test_roll_pitch_yaw_recovers_the_angles(tmp_path):
    mod = load_module(tmp_path, "heavy_top")
    rng = np.random.default_rng(6)
    for _ in range(50):
        roll, yaw = rng.uniform(-np.pi, np.pi, 2)
        pitch = rng.uniform(-np.pi / 2, np.pi / 2)
        R = rot3(yaw) @ rot2(pitch) @ rot1(roll)
        np.testing.assert_allclose(mod.roll_pitch_yaw(R), [roll, pitch, yaw], atol=1e-9)
        np.testing.assert_allclose(mod.roll_pitch_yaw(R.ravel()), [roll, pitch, yaw], atol=1e-9)
    for pitch in (np.pi / 2, -np.pi / 2):  # gimbal lock: yaw 0, and the angles rebuild R
        R = rot3(0.7) @ rot2(pitch) @ rot1(-0.4)
        r, pt, y = mod.roll_pitch_yaw(R)
        assert y == 0.0
        np.testing.assert_allclose(rot3(y) @ rot2(pt) @ rot1(r), R, atol=1e-12)


# ------------------------------------------------------------------------------ bad input


def test_bad_input_gets_a_clear_error(tmp_path):
    mod = load_module(tmp_path, "double_pendulum")
    p = dict(zip(mod.PARAMETERS, [1.0] * len(mod.PARAMETERS)))
    with pytest.raises(ValueError, match=r"double_pendulum mass_matrix: q needs 2 values \(theta1, theta2\), got 3"):
        mod.mass_matrix(0.0, [0.1, 0.2, 0.3], p)
    with pytest.raises(KeyError, match="missing parameter values for g"):
        mod.forcing(0.0, [0.1, 0.2], [0, 0], {k: v for k, v in p.items() if k != "g"})
    with pytest.raises(KeyError, match="unknown parameters gravity"):
        mod.forcing(0.0, [0.1, 0.2], [0, 0], dict(p, gravity=9.81))
    with pytest.raises(TypeError, match=r"u\[1\] \(theta2_dot\) = 'fast' is not a number"):
        mod.qdot(0.0, [0.1, 0.2], [0, "fast"], p)
    with pytest.raises(ValueError, match=r"rhs: y needs 4 values"):
        mod.rhs(0.0, [0.0], p)
    with pytest.raises(TypeError, match="p must be a sequence"):
        mod.rhs(0.0, [0.0] * 4, "m1=1")


def test_a_massless_free_speed_is_named_not_solved(tmp_path):
    mod = load_module(tmp_path, "double_pendulum")
    p = {"J1": 1.0, "J2": 0.0, "L1": 1.0, "g": 9.81, "l1": 0.5, "l2": 0.5, "m1": 1.0, "m2": 0.0}
    with pytest.raises(mod.SingularMassMatrixError, match="not positive definite .* theta2_dot"):
        mod.rhs(0.0, [0.1, 0.2, 0.0, 0.0], p)
    with pytest.raises(np.linalg.LinAlgError):
        mod.step([0.1, 0.2, 0.0, 0.0], 0.0, 0.01, p)


def test_piecewise_branches_are_evaluated_only_when_they_apply(tmp_path):
    """ξ(t) = ∫ A sin(2π f τ) dτ is a Piecewise in f; at f = 0 the generated code must take the
    f = 0 branch without dividing by zero, and agree with the engine."""
    name = "simplified_ship_crane_boom_rate"
    mod = load_module(tmp_path, name)
    dm = derived(name)
    s = sample_inputs(dm, 1, seed=2)[0]
    p = dict(zip(mod.PARAMETERS, s.p), f=0.0)
    np.testing.assert_allclose(mod.prescribed(s.t, p)[1], [0.0, 0.0, 0.0])  # ξ, ξ̇, ξ̈ at f = 0
    with np.errstate(all="ignore"):
        want = dm.rhs(s.t, s.y, p)
    np.testing.assert_allclose(mod.rhs(s.t, s.y, p), want, rtol=1e-12, atol=1e-14)


def test_names_that_collide_with_keywords_and_template_variables(tmp_path):
    """Parameters called lambda, q, p, t_, cse0, Math, end, int, np are renamed, not broken."""
    m = Model("odd names", dim=2)
    m.add_body("b1", mass="lambda", inertia="cse0", joint=Revolute("q"), cm_offset=(0, "-end"))
    m.add_body("b2", mass="np", inertia="int", parent="b1", joint=Revolute("p", location=(0, "Math")),
               cm_offset=("t_", "math"))
    m.set_gravity("g")
    dm = derive(m)
    files = {lang: generate(dm, lang, tmp_path / lang) for lang in LANGUAGES}
    assert [p.name for p in files["python"]] == ["mfm_odd_names.py"]
    import importlib.util

    spec = importlib.util.spec_from_file_location("odd", files["python"][0])
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    samples = sample_inputs(dm, 5, seed=4)
    results = [{"prescribed": mod.prescribed(s.t, s.p), "mass_matrix": mod.mass_matrix(s.t, s.q, s.p),
                "forcing": mod.forcing(s.t, s.q, s.u, s.p), "qdot": mod.qdot(s.t, s.q, s.u, s.p),
                "rhs": mod.rhs(s.t, s.y, s.p), "rk4_step": mod.rk4_step(s.t, s.y, s.dt, s.p),
                "so3_step": mod.so3_step(s.t, s.y, s.dt, s.p)} for s in samples]
    compare_with_reference(dm, samples, results, TOLERANCE)
    assert mod.PARAMETERS == tuple(dm.parameters)


# ------------------------------------------------------------------------------ the generate API


def test_generate_writes_sorted_files_and_refuses_bad_arguments(tmp_path):
    dm = derived("planar_pendulum")
    paths = generate(dm, "c", tmp_path / "new" / "dir")
    assert [p.name for p in paths] == ["mfm_planar_pendulum.c", "mfm_planar_pendulum.h"]
    assert all(p.read_bytes() == generate_source(dm, "c")[p.name].encode() for p in paths)
    assert generate_source(dm, "JS") == generate_source(dm, "javascript")
    assert generate_source(dm, "matlab") == generate_source(dm, "octave")
    with pytest.raises(ValueError, match="unknown language 'fortran'; choose one of python, c, javascript, octave"):
        generate_source(dm, "fortran")
    with pytest.raises(TypeError, match="needs a DerivedModel"):
        generate_source(models.planar_pendulum(), "python")
    (tmp_path / "file").write_text("x")
    with pytest.raises(NotADirectoryError):
        generate(dm, "python", tmp_path / "file")


def test_a_model_with_nothing_to_integrate_is_refused():
    m = Model("all_prescribed", dim=2)
    m.add_body("arm", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(0, "-l"))
    m.prescribe("theta", angle="w")
    with pytest.raises(CodegenError, match="every essential velocity is prescribed"):
        generate_source(derive(m), "python")


_HASH_SCRIPT = r'''
import hashlib, json, sys
from mfm_sym import derive
from mfm_sym.codegen import LANGUAGES, generate_source
from mfm_sym.codegen.checking import CHECK_MODELS
out = {}
for name in ("ship_crane", "simplified_ship_crane_boom_rate", "double_pendulum"):
    dm = derive(CHECK_MODELS[name]())
    for lang in LANGUAGES:
        for file, text in generate_source(dm, lang).items():
            out[file] = hashlib.sha256(text.encode()).hexdigest()
json.dump(out, sys.stdout, sort_keys=True)
'''


def test_every_language_is_byte_identical_across_processes_and_hash_seeds():
    runs = []
    for seed in ("0", "4242"):
        env = dict(os.environ, PYTHONHASHSEED=seed)
        r = subprocess.run([sys.executable, "-c", _HASH_SCRIPT], capture_output=True, text=True, env=env,
                           timeout=600, cwd=str(Path(__file__).resolve().parents[1]))
        assert r.returncode == 0, r.stderr
        runs.append(json.loads(r.stdout))
    assert runs[0] == runs[1]
    assert len(runs[0]) == 3 * (1 + 2 + 2 + 13)


def test_python_is_identical_when_generated_twice():
    a = generate_source(derive(models.ship_crane()), "python")
    b = generate_source(derive(models.ship_crane()), "python")
    assert a == b and hashlib.sha256(next(iter(a.values())).encode()).digest() == \
        hashlib.sha256(next(iter(b.values())).encode()).digest()


def test_python_header_documents_the_arguments():
    dm = derived("ship_crane")
    _, text = python_source("ship_crane")
    head = text.split('"""', 1)[0]
    assert head.startswith("# mfm_ship_crane.py: the equations of motion of the model 'ship_crane', generated by mfm_sym 0.1.0.")
    assert "Units: as the parameters you pass" in head
    rows = re.findall(r"^#    p\[(\d+)\]\s+(\w+)", head, flags=re.M)
    assert [(int(i), n) for i, n in rows] == list(enumerate(dm.parameters))
    assert [n for n in re.findall(r"^#    q\[\d+\]\s+(\w+)", head, flags=re.M)] == dm.coordinates
    assert [n for n in re.findall(r"^#    u\[\d+\]\s+(\w+)", head, flags=re.M)] == dm.speeds
    assert not re.search(r"\d{4}-\d{2}-\d{2}|\d\d:\d\d:\d\d|/tmp/|/work/|/home/", text)


def test_the_looped_cholesky_for_many_speeds_matches_too(tmp_path, monkeypatch):
    """Past python._UNROLL_MAX speeds the solve is a loop instead of straight-line code."""
    import importlib.util

    from mfm_sym.codegen import python as python_target

    monkeypatch.setattr(python_target, "_UNROLL_MAX", 0)
    dm = derive(CHECK_MODELS["chain3"]())
    [path] = generate(dm, "python", tmp_path)
    assert "for j in range(n):" in path.read_text()
    spec = importlib.util.spec_from_file_location("looped", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    samples = sample_inputs(dm, 5, seed=12)
    results = [{"prescribed": mod.prescribed(s.t, s.p), "mass_matrix": mod.mass_matrix(s.t, s.q, s.p),
                "forcing": mod.forcing(s.t, s.q, s.u, s.p), "qdot": mod.qdot(s.t, s.q, s.u, s.p),
                "rhs": mod.rhs(s.t, s.y, s.p), "rk4_step": mod.rk4_step(s.t, s.y, s.dt, s.p),
                "so3_step": mod.so3_step(s.t, s.y, s.dt, s.p)} for s in samples]
    compare_with_reference(dm, samples, results, TOLERANCE)
    p = {"J11": 1, "J12": 1, "J13": 1, "J21": 1, "J22": 1, "J23": 1, "J31": 0, "J32": 0, "J33": 0,
         "L1": 1, "L2": 1, "g": 9.81, "l1": 0.5, "l2": 0.5, "l3": 0.5, "m1": 1, "m2": 1, "m3": 0}
    with pytest.raises(mod.SingularMassMatrixError, match="theta3_dot"):
        mod.rhs(0.0, [0.1, 0.2, 0.3, 0, 0, 0], p)
