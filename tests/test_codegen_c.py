"""Generated C99 against the engine: compiled with gcc -O2 -std=c99 -Wall -Wextra -Werror (and
-pedantic) into a shared library and called through ctypes.

For every model of :data:`mfm_sym.codegen.checking.CHECK_MODELS`, at 20 random states the C
mass matrix, forcing, q̇, prescribed motion, rhs, RK4 step, SO(3) step and the in-place
``step`` must equal the engine's lambdified functions (steppers written out again with
numpy) to 1e-12 relative. Also: the library allocates nothing (it imports no allocator), a
singular M* is reported by index, y_next may alias y, Rodrigues' formula matches
``scipy.linalg.expm``, and the thesis's 3000-step run keeps R on SO(3) and agrees with the
generated Python.
"""

from __future__ import annotations

import ctypes
import re
import shutil
import subprocess
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from mfm_sym import derive, external_tools
from mfm_sym.codegen import generate, generate_source
from mfm_sym.codegen.checking import CHECK_MODELS, compare_with_reference, sample_inputs
from mfm_sym.lie.numeric import rot1, rot2, rot3, tilde
from mfm_sym.thesis.parameters import model_parameters

GCC = external_tools.find("gcc")
pytestmark = pytest.mark.skipif(GCC is None, reason="gcc is not installed: the generated C cannot be compiled")

CFLAGS = ["-O2", "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-fPIC", "-shared"]
TOLERANCE = 1e-12
N_STATES = 20
D = ctypes.POINTER(ctypes.c_double)


@lru_cache(maxsize=None)
def derived(name: str):
    return derive(CHECK_MODELS[name]())


class Lib:
    """The compiled model, with typed entry points taking numpy arrays."""

    def __init__(self, so: Path, prefix: str, nq: int, nu: int, npres: int):
        self.so, self.lib, self.pre = so, ctypes.CDLL(str(so)), prefix
        self.nq, self.nu, self.ny, self.npres = nq, nu, nq + nu, npres
        dbl = ctypes.c_double
        sig = {
            "prescribed": (None, [dbl, D, D]),
            "mass_matrix": (None, [dbl, D, D, D]),
            "forcing": (None, [dbl, D, D, D, D]),
            "qdot": (None, [dbl, D, D, D, D]),
            "rhs": (ctypes.c_int, [dbl, D, D, D]),
            "rk4_step": (ctypes.c_int, [dbl, D, dbl, D, D]),
            "so3_step": (ctypes.c_int, [dbl, D, dbl, D, D]),
            "step": (ctypes.c_int, [D, dbl, dbl, D]),
            "exp_so3": (None, [D, dbl, D]),
            "roll_pitch_yaw": (None, [D, D]),
        }
        for name, (res, args) in sig.items():
            f = getattr(self.lib, f"{prefix}_{name}")
            f.restype, f.argtypes = res, args
            setattr(self, "_" + name, f)

    @staticmethod
    def ptr(a: np.ndarray):
        return a.ctypes.data_as(D)

    def outputs(self, s) -> dict:
        q, u, p, y = (np.ascontiguousarray(v, dtype=float) for v in (s.q, s.u, s.p, s.y))
        P = self.ptr
        pres, M, f = np.zeros(3 * self.npres + 1), np.zeros(self.nu * self.nu), np.zeros(self.nu)
        qd, yd, y1, y2 = np.zeros(self.nq), np.zeros(self.ny), np.zeros(self.ny), np.zeros(self.ny)
        self._prescribed(s.t, P(p), P(pres))
        self._mass_matrix(s.t, P(q), P(p), P(M))
        self._forcing(s.t, P(q), P(u), P(p), P(f))
        self._qdot(s.t, P(q), P(u), P(p), P(qd))
        assert self._rhs(s.t, P(y), P(p), P(yd)) == 0
        assert self._rk4_step(s.t, P(y), s.dt, P(p), P(y1)) == 0
        assert self._so3_step(s.t, P(y), s.dt, P(p), P(y2)) == 0
        state = y.copy()
        assert self._step(P(state), s.t, s.dt, P(p)) == 0
        return {"prescribed": pres[: 3 * self.npres], "mass_matrix": M, "forcing": f, "qdot": qd, "rhs": yd,
                "rk4_step": y1, "so3_step": y2, "step": state}


def compile_model(name: str, out: Path) -> Lib:
    dm = derived(name)
    paths = generate(dm, "c", out)
    src = next(p for p in paths if p.suffix == ".c")
    so = src.with_suffix(".so")
    r = subprocess.run([GCC, *CFLAGS, "-o", str(so), str(src), "-lm"], capture_output=True, text=True)
    assert r.returncode == 0, f"gcc failed on {src.name}:\n{r.stderr}"
    return Lib(so, src.stem, len(dm.coordinates), len(dm.speeds), len(dm.model.prescriptions))


@pytest.fixture(scope="module")
def libs(tmp_path_factory):
    root = tmp_path_factory.mktemp("c")
    cache: dict[str, Lib] = {}

    def get(name: str) -> Lib:
        if name not in cache:
            cache[name] = compile_model(name, root / name)
        return cache[name]

    return get


@pytest.mark.parametrize("name", list(CHECK_MODELS))
def test_generated_c_matches_the_engine(libs, name):
    dm = derived(name)
    lib = libs(name)
    samples = sample_inputs(dm, N_STATES, seed=13)
    worst = compare_with_reference(dm, samples, [lib.outputs(s) for s in samples], TOLERANCE)
    print(name, {k: f"{v:.1e}" for k, v in worst.items()})


def test_the_library_allocates_nothing(libs):
    """The shared object's undefined symbols are libm functions only: no malloc, calloc, free."""
    lib = libs("ship_crane")
    nm = shutil.which("nm")
    if nm is None:
        pytest.skip("nm (binutils) is not installed: cannot list the library's imports")
    r = subprocess.run([nm, "-D", "--undefined-only", str(lib.so)], capture_output=True, text=True, check=True)
    imported = {line.split()[-1].split("@")[0] for line in r.stdout.splitlines() if line.strip()}
    imported -= {"__cxa_finalize", "_ITM_deregisterTMCloneTable", "_ITM_registerTMCloneTable", "__gmon_start__"}
    assert imported <= {"sin", "cos", "sqrt", "hypot", "atan2", "sincos", "pow", "tan", "exp", "log"}, imported
    assert not re.search(r"\b(malloc|calloc|realloc|free)\s*\(", generate_source(derived("ship_crane"), "c")["mfm_ship_crane.c"])


def test_y_next_may_alias_y(libs):
    lib = libs("heavy_top")
    s = sample_inputs(derived("heavy_top"), 1, seed=1)[0]
    y, p = np.array(s.y), np.array(s.p)
    want = np.zeros_like(y)
    assert lib._so3_step(s.t, lib.ptr(y), s.dt, lib.ptr(p), lib.ptr(want)) == 0
    inplace = y.copy()
    assert lib._so3_step(s.t, lib.ptr(inplace), s.dt, lib.ptr(p), lib.ptr(inplace)) == 0
    assert np.array_equal(inplace, want)
    inplace = y.copy()
    assert lib._rk4_step(s.t, lib.ptr(inplace), s.dt, lib.ptr(p), lib.ptr(inplace)) == 0
    expected = np.zeros_like(y)
    lib._rk4_step(s.t, lib.ptr(y), s.dt, lib.ptr(p), lib.ptr(expected))
    assert np.array_equal(inplace, expected)


def test_a_singular_mass_matrix_returns_the_index_of_the_speed(libs):
    lib = libs("double_pendulum")
    dm = derived("double_pendulum")
    p = np.array([{"J1": 1.0, "J2": 0.0, "L1": 1.0, "g": 9.81, "l1": 0.5, "l2": 0.5, "m1": 1.0, "m2": 0.0}[n]
                  for n in dm.parameters])
    y, yd = np.array([0.1, 0.2, 0.0, 0.0]), np.zeros(4)
    assert lib._rhs(0.0, lib.ptr(y), lib.ptr(p), lib.ptr(yd)) == 1 + dm.speeds.index("theta2_dot")
    assert lib._step(lib.ptr(y), 0.0, 0.01, lib.ptr(p)) == 2
    names = (ctypes.c_char_p * 3).in_dll(lib.lib, "mfm_double_pendulum_speed_names")
    assert [n.decode() for n in names[:2]] == dm.speeds and names[2] is None


def test_exp_so3_and_roll_pitch_yaw(libs):
    lib = libs("heavy_top")
    rng = np.random.default_rng(8)
    E = np.zeros(9)
    for w in [np.zeros(3), np.array([2e-5, -1e-5, 3e-5]), np.array([0, 0, np.pi])] + [rng.normal(size=3) for _ in range(20)]:
        lib._exp_so3(lib.ptr(np.ascontiguousarray(w)), 0.3, lib.ptr(E))
        assert np.max(np.abs(E.reshape(3, 3) - scipy.linalg.expm(0.3 * tilde(w)))) < 2e-15
    rpy = np.zeros(3)
    for _ in range(30):
        roll, yaw = rng.uniform(-np.pi, np.pi, 2)
        pitch = rng.uniform(-np.pi / 2, np.pi / 2)
        R = np.ascontiguousarray((rot3(yaw) @ rot2(pitch) @ rot1(roll)).ravel())
        lib._roll_pitch_yaw(lib.ptr(R), lib.ptr(rpy))
        np.testing.assert_allclose(rpy, [roll, pitch, yaw], atol=1e-9)


def test_the_thesis_run_stays_on_so3_and_agrees_with_the_generated_python(libs, tmp_path):
    """Section 4: 3000 SO(3) steps of 0.05 s from t = 0.01 s with the thesis's numbers; R stays a
    rotation to round-off. The run amplifies round-off (a change of 1e-15 in ω(0) grows to O(1)
    by t ≈ 110 s), so C and Python are compared over the first 500 steps (25 s), where they
    must agree to 1e-9."""
    import importlib.util

    name = "simplified_ship_crane"
    lib, dm = libs(name), derived(name)
    values = model_parameters()
    p = np.array([values[n] for n in dm.parameters])
    y0 = np.concatenate([np.eye(3).ravel(), np.zeros(3)])
    dt, t0 = 0.05, 0.01
    [path] = generate(dm, "python", tmp_path)
    spec = importlib.util.spec_from_file_location("thesis_run", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    y, yp = y0.copy(), list(y0)
    for k in range(3000):
        assert lib._step(lib.ptr(y), t0 + k * dt, dt, lib.ptr(p)) == 0
        if k < 500:
            yp = mod.step(yp, t0 + k * dt, dt, p)
        if k == 499:
            np.testing.assert_allclose(y, yp, rtol=0, atol=1e-9 * max(1.0, np.max(np.abs(yp))))
    R = y[:9].reshape(3, 3)
    assert np.linalg.norm(R.T @ R - np.eye(3)) < 1e-12 and abs(np.linalg.det(R) - 1) < 1e-12
    assert np.all(np.isfinite(y))


def test_c_is_identical_when_generated_twice_and_documents_its_arguments():
    a = generate_source(derive(CHECK_MODELS["ship_crane"]()), "c")
    b = generate_source(derive(CHECK_MODELS["ship_crane"]()), "c")
    assert a == b
    dm = derived("ship_crane")
    for text in a.values():
        assert text.startswith("/*\n * mfm_ship_crane.h / mfm_ship_crane.c: the equations of motion of the model "
                               "'ship_crane', generated by mfm_sym 0.1.0.")
        assert "Units: as the parameters you pass" in text
        head = text.split("*/", 1)[0]
        assert [n for _, n in re.findall(r"^ \*    p\[(\d+)\]\s+(\w+)", head, flags=re.M)] == dm.parameters
        assert not re.search(r"\d{4}-\d{2}-\d{2}|\d\d:\d\d:\d\d|/tmp/|/work/|/home/", text)
    h = a["mfm_ship_crane.h"]
    for i, n in enumerate(dm.parameters):
        assert f"#define MFM_SHIP_CRANE_P_{n} {i}\n" in h
