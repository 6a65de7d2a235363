"""Generated Jacobian code (mfm_sym.codegen.jacobians) equals DerivedModel.linearize (1e-12),
in Python and in C (built with the machine's compiler into a temporary folder)."""

from __future__ import annotations

import ctypes
import json
import shutil
import importlib.util
import subprocess
import sys

import numpy as np
import pytest

from compiled_models import derived, needs_compiler
from mfm_sym import models
from mfm_sym.codegen import generate
from mfm_sym.codegen.jacobians import generate_jacobians
from mfm_sym.numeric.build import find_compiler


@pytest.fixture(scope="module")
def ship():
    dm = derived("ship_crane")
    p = models.default_parameters("ship_crane")
    rng = np.random.default_rng(11)
    q = np.array(dm.numeric.initial_configuration(), dtype=float)
    from mfm_sym.linearization import exp_so3

    q[3:12] = exp_so3(rng.uniform(-0.4, 0.4, 3)).reshape(9)
    q[12:] = rng.uniform(-1, 1, 2)
    q[:3] = rng.uniform(-1, 1, 3)
    u = rng.uniform(-0.3, 0.3, len(dm.speeds))
    w = rng.uniform(-500, 500, len(dm.inputs))
    A, B = dm.linearize(q, u, p, inputs=w, t=0.4)
    pv = [p[n] for n in dm.parameters]
    return dm, q, u, w, pv, A, B


def _write(files, folder):
    for name, text in files.items():
        (folder / name).write_text(text)


def test_python_jacobians_equal_linearize(ship, tmp_path):
    dm, q, u, w, pv, A, B = ship
    generate(dm, "python", tmp_path)
    _write(generate_jacobians(dm, "python"), tmp_path)
    sys.path.insert(0, str(tmp_path))
    try:
        spec = importlib.util.spec_from_file_location("mfm_ship_crane_jacobians", tmp_path / "mfm_ship_crane_jacobians.py")
        mod = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(mod)
    finally:
        sys.path.remove(str(tmp_path))
    assert list(mod.INPUTS) == dm.inputs and list(mod.TANGENT) == dm.tangent_coordinates
    Ag, Bg = mod.linearize(0.4, q, u, mod.with_inputs(pv, w))
    assert np.allclose(Ag, A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    assert np.allclose(Bg, B, rtol=1e-12, atol=1e-12 * np.abs(B).max())
    with pytest.raises(ValueError, match="w needs 8 values"):
        mod.with_inputs(pv, w[:3])


@needs_compiler
def test_c_jacobians_equal_linearize(ship, tmp_path):
    dm, q, u, w, pv, A, B = ship
    generate(dm, "c", tmp_path)
    _write(generate_jacobians(dm, "c"), tmp_path)
    lib = tmp_path / "libjac.so"
    cc = find_compiler()
    subprocess.run([*cc, "-O1", "-std=c99", "-shared", "-fPIC", "-o", str(lib), str(tmp_path / "mfm_ship_crane.c"),
                    str(tmp_path / "mfm_ship_crane_jacobians.c"), "-lm"], check=True, cwd=tmp_path)
    so = ctypes.CDLL(str(lib))
    D = ctypes.POINTER(ctypes.c_double)
    so.mfm_ship_crane_linearize.restype = ctypes.c_int
    so.mfm_ship_crane_linearize.argtypes = [ctypes.c_double, D, D, D, D, D]
    so.mfm_ship_crane_with_inputs.argtypes = [D, D]
    arr = lambda x: np.ascontiguousarray(x, dtype=float)  # noqa: E731
    P, W, Q, U = arr(pv), arr(w), arr(q), arr(u)
    ptr = lambda x: x.ctypes.data_as(D)  # noqa: E731
    so.mfm_ship_crane_with_inputs(ptr(P), ptr(W))
    Ac, Bc = np.zeros_like(A), np.zeros_like(B)
    assert so.mfm_ship_crane_linearize(0.4, ptr(Q), ptr(U), ptr(P), ptr(Ac), ptr(Bc)) == 0
    assert np.allclose(Ac, A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    assert np.allclose(Bc, B, rtol=1e-12, atol=1e-12 * np.abs(B).max())


NODE = shutil.which("node")
OCTAVE = shutil.which("octave-cli")


@pytest.mark.skipif(NODE is None, reason="node is not installed: the generated JavaScript cannot be run")
def test_javascript_jacobians_equal_linearize(ship, tmp_path):
    dm, q, u, w, pv, A, B = ship
    generate(dm, "javascript", tmp_path)
    _write(generate_jacobians(dm, "javascript"), tmp_path)
    (tmp_path / "driver.mjs").write_text(
        'import { linearize, withInputs, TANGENT, INPUTS } from "./mfm_ship_crane_jacobians.mjs";\n'
        f"const p = withInputs({json.dumps(pv)}, {json.dumps(w.tolist())});\n"
        f"const r = linearize(0.4, {json.dumps(q.tolist())}, {json.dumps(u.tolist())}, p);\n"
        "console.log(JSON.stringify({A: r.A, B: r.B, tangent: TANGENT, inputs: INPUTS}));\n")
    out = subprocess.run([NODE, str(tmp_path / "driver.mjs")], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    res = json.loads(out.stdout)
    assert res["tangent"] == dm.tangent_coordinates and res["inputs"] == dm.inputs
    assert np.allclose(res["A"], A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    assert np.allclose(res["B"], B, rtol=1e-12, atol=1e-12 * np.abs(B).max())


@pytest.mark.skipif(OCTAVE is None, reason="octave-cli is not installed: the generated .m files cannot be run")
def test_octave_jacobians_equal_linearize(ship, tmp_path):
    dm, q, u, w, pv, A, B = ship
    generate(dm, "octave", tmp_path)
    _write(generate_jacobians(dm, "octave"), tmp_path)
    vec = lambda v: "[" + " ".join(repr(float(x)) for x in v) + "]"  # noqa: E731
    (tmp_path / "driver_script.m").write_text(
        f"p = mfm_ship_crane_with_inputs({vec(pv)}, {vec(w)});\n"
        f"[A, B] = mfm_ship_crane_linearize(0.4, {vec(q)}, {vec(u)}, p);\n"
        "printf('%.17g ', A'); printf('\\n'); printf('%.17g ', B'); printf('\\n');\n")
    out = subprocess.run([OCTAVE, "--no-gui", "--quiet", "--norc", "--no-history", "driver_script.m"],
                         capture_output=True, text=True, timeout=300, cwd=str(tmp_path))
    assert out.returncode == 0, out.stderr
    lines = out.stdout.strip().splitlines()
    Ao = np.array(lines[0].split(), dtype=float).reshape(A.shape)
    Bo = np.array(lines[1].split(), dtype=float).reshape(B.shape)
    assert np.allclose(Ao, A, rtol=1e-12, atol=1e-12 * np.abs(A).max())
    assert np.allclose(Bo, B, rtol=1e-12, atol=1e-12 * np.abs(B).max())
