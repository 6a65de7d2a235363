"""Generated Jacobian code (mfm_sym.codegen.jacobians) equals DerivedModel.linearize (1e-12),
in Python and in C (built with the machine's compiler into a temporary folder)."""

from __future__ import annotations

import ctypes
import importlib.util
import subprocess
import sys

import numpy as np
import pytest

from compiled_models import needs_compiler
from mfm_sym import derive, models
from mfm_sym.codegen import generate
from mfm_sym.codegen.jacobians import generate_jacobians
from mfm_sym.numeric.build import find_compiler


@pytest.fixture(scope="module")
def ship():
    dm = derive(models.ship_crane())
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
