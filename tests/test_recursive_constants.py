"""Constants that keep the algebra fast (the recursive path's prerequisite: real robots' files): a
URDF with numeric values (floats, merged fixed links, rpy rotations that are no multiple of π/12)
imports and derives Eq. 61 within 2× the time of the same URDF with symbols, and the compacted
constants give the same numbers."""

from __future__ import annotations

import time

import numpy as np
import sympy as sp
from sympy.core.cache import clear_cache

from mfm_sym import Model, derive
from mfm_sym.model import compact_constant


def chain_urdf(n_joints: int = 4, n_fixed: int = 6) -> str:
    """A chain whose links each carry ``n_fixed`` welded links at oblique rpy angles (0.3, 0.12, π/3)."""
    links, joints = ['<link name="base"/>'], []

    def inertial(k: int) -> str:
        return (f'<inertial><origin xyz="0.0{k % 7 + 1} -0.0{k % 5 + 1} 0.1{k % 3}" '
                f'rpy="0.{k % 9 + 1} -0.2{k % 4} 0.3{k % 6}"/><mass value="{1.1 + 0.13 * k:.2f}"/>'
                f'<inertia ixx="0.0{k % 7 + 2}1" ixy="0.001{k % 3}" ixz="-0.0002" iyy="0.0{k % 5 + 3}3" '
                f'iyz="0.0003" izz="0.0{k % 4 + 2}7"/></inertial>')

    parent = "base"
    for j in range(n_joints):
        name = f"l{j}"
        links.append(f'<link name="{name}">{inertial(10 * j)}</link>')
        joints.append(f'<joint name="j{j}" type="revolute"><parent link="{parent}"/><child link="{name}"/>'
                      f'<origin xyz="0.1 0.02 0.3{j}" rpy="0.{j + 1} 0.5235987755982988 -0.4"/>'
                      '<axis xyz="0 0.6 0.8"/><limit effort="1" velocity="1" lower="-3" upper="3"/></joint>')
        for f in range(n_fixed):
            welded, above = f"{name}_f{f}", (name if f == 0 else f"{name}_f{f - 1}")
            links.append(f'<link name="{welded}">{inertial(10 * j + f + 1)}</link>')
            joints.append(f'<joint name="{welded}_w" type="fixed"><parent link="{above}"/><child link="{welded}"/>'
                          f'<origin xyz="0.01 0.0{f} -0.02" rpy="0.{f + 2} 0.1{f} 1.0471975511965976"/></joint>')
        parent = name
    return '<robot name="chain">' + "".join(links) + "".join(joints) + "</robot>"


def _derivation_seconds(build) -> float:
    """CPU seconds of building the model and deriving M*, N* q̇ and F* (sympy's cache cleared first)."""
    clear_cache()
    t0 = time.process_time()
    dm = derive(build())
    _ = dm.M_star, dm.N_star_qdot, dm.F_star
    return time.process_time() - t0


def test_urdf_numbers_derive_as_fast_as_symbols():
    text = chain_urdf()
    symbolic = lambda: Model.from_urdf(text, symbolic=("mass", "inertia", "com"))  # noqa: E731
    numeric = lambda: Model.from_urdf(text)  # noqa: E731
    t_sym = min(_derivation_seconds(symbolic) for _ in range(2))
    t_num = min(_derivation_seconds(numeric) for _ in range(2))
    assert t_num <= 2 * t_sym + 0.2, f"numeric {t_num:.2f} s, symbolic {t_sym:.2f} s"
    # the same equations: the symbolic model at the URDF's values (a shorter chain, to keep the test cheap)
    short = chain_urdf(2, 3)
    ms, mn = derive(Model.from_urdf(short, symbolic=("mass", "inertia", "com"))), derive(Model.from_urdf(short))
    rng = np.random.default_rng(1)
    for _ in range(3):
        q, u = rng.uniform(-3, 3, 2), rng.normal(size=2)
        assert np.allclose(mn.mass_matrix(0, q, mn.default_parameters), ms.mass_matrix(0, q, ms.default_parameters),
                           rtol=1e-12, atol=1e-14)
        assert np.allclose(mn.forcing(0, q, u, mn.default_parameters), ms.forcing(0, q, u, ms.default_parameters),
                           rtol=1e-12, atol=1e-13)


def test_compact_constants_keep_short_exact_numbers():
    assert compact_constant(sp.Rational(1, 3)) == sp.Rational(1, 3)
    assert compact_constant(sp.Rational("0.000499743171")) == sp.Rational("0.000499743171")
    assert compact_constant(sp.sqrt(3) / 2) == sp.sqrt(3) / 2
    long = sp.Rational(146664937071955240097931, 97931000000000000000000000)
    assert compact_constant(long) == sp.Rational(repr(float(long)))
    assert compact_constant(sp.cos(sp.Rational(3, 10))) == sp.Rational(repr(float(sp.cos(sp.Rational(3, 10)))))
    assert isinstance(compact_constant(sp.cos(sp.Rational(3, 10)), exact=False), sp.Float)
    x = sp.Symbol("x", real=True)
    e = compact_constant(long * x + sp.sqrt(2) * sp.cos(x))
    assert e == sp.Rational(repr(float(long))) * x + sp.sqrt(2) * sp.cos(x)


def test_the_model_never_imports_its_importers():
    """Layering: mfm_sym.importers.urdf builds on mfm_sym.model and registers Model.from_urdf there."""
    import ast
    from pathlib import Path

    import mfm_sym.model as model_module

    tree = ast.parse(Path(model_module.__file__).read_text(encoding="utf-8"))
    imported = {n.module or "" for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
    assert not any("importers" in m for m in imported), imported
    assert model_module.IMPORTERS["urdf"].__module__ == "mfm_sym.importers.urdf"
