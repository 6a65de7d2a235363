"""Lie layer: SO(3) facts, exp/log round trip, E⁻¹ closed form, Ω skew (numeric and symbolic agree)."""

import numpy as np
import pytest
import sympy as sp

from mfm_sym.lie import numeric as ln
from mfm_sym.lie import symbolic as ls

rng = np.random.default_rng(7)


def random_rotation():
    return ln.exp_so3(rng.normal(size=3) * rng.uniform(0.1, 3.0))


@pytest.mark.parametrize("k", range(20))
def test_tilde_is_cross_product(k):
    a, b = rng.normal(size=3), rng.normal(size=3)
    assert np.allclose(ln.tilde(a) @ b, np.cross(a, b), rtol=1e-14, atol=1e-14)
    assert np.allclose(ln.untilde(ln.tilde(a)), a)
    S = ls.tilde(sp.Matrix(a))
    assert np.allclose(np.array(S, dtype=float), ln.tilde(a))


@pytest.mark.parametrize("k", range(20))
def test_rotations_orthogonal_det_one(k):
    th = rng.uniform(-np.pi, np.pi)
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    for R in (ln.rot1(th), ln.rot2(th), ln.rot3(th), ln.rot_axis(n, th), random_rotation()):
        assert np.allclose(R.T @ R, np.eye(3), atol=1e-14)
        assert np.isclose(np.linalg.det(R), 1.0, atol=1e-14)
    # symbolic and numeric elementary rotations agree
    for fs, fn in ((ls.rot1, ln.rot1), (ls.rot2, ln.rot2), (ls.rot3, ln.rot3)):
        assert np.allclose(np.array(fs(th), dtype=float), fn(th), atol=1e-15)
    assert np.allclose(np.array(ls.rot_axis(list(n), th).evalf(), dtype=float), ln.rot_axis(n, th), atol=1e-13)


@pytest.mark.parametrize("k", range(20))
def test_exp_log_round_trip(k):
    phi = rng.normal(size=3)
    phi *= rng.uniform(1e-9, 3.1) / np.linalg.norm(phi)
    R = ln.exp_so3(phi)
    assert np.allclose(ln.log_so3(R), phi, rtol=1e-9, atol=1e-12)


def test_exp_matches_matrix_exponential_and_series_near_zero():
    from scipy.linalg import expm

    for scale in (0.0, 1e-10, 1e-6, 1e-4 * 0.99, 1e-4 * 1.01, 0.5, 2.0, 3.0):
        w = rng.normal(size=3)
        w = w / np.linalg.norm(w) * scale
        assert np.allclose(ln.exp_so3(w), expm(ln.tilde(w)), rtol=1e-14, atol=1e-15)
    assert np.array_equal(ln.exp_so3(np.zeros(3)), np.eye(3))


def test_log_near_pi():
    n = np.array([1.0, 2.0, -2.0]) / 3.0
    for theta in (np.pi - 1e-9, np.pi - 1e-7, np.pi):
        phi = ln.log_so3(ln.exp_so3(n * theta))
        assert np.allclose(ln.exp_so3(phi), ln.exp_so3(n * theta), atol=1e-9)


@pytest.mark.parametrize("k", range(20))
def test_closed_form_inverse_of_E(k):
    R, x = random_rotation(), rng.normal(size=3)
    E = ln.frame_connection(R, x)
    assert np.allclose(ln.frame_connection_inverse(E), np.linalg.inv(E), atol=1e-13)
    Rs = ls.rot3(sp.Symbol("a")) * ls.rot2(sp.Symbol("b"))
    Es = ls.frame_connection(Rs, sp.Matrix(sp.symbols("x1:4")))
    assert sp.simplify(ls.frame_connection_inverse(Es) * Es) == sp.eye(4)


def test_Omega_is_skew_and_matches_definition():
    t = sp.Symbol("t")
    a, b = sp.Function("a")(t), sp.Function("b")(t)
    x = sp.Matrix([sp.Function(f"x{i}")(t) for i in range(3)])
    E = ls.frame_connection(ls.rot3(a) * ls.rot1(b), x)
    Om = ls.Omega_from_E(E, t)
    W = Om[:3, :3]
    assert sp.simplify(W + W.T) == sp.zeros(3, 3)
    w, v = ls.split_Omega(Om)
    # ω = Rᵀ-rotated rates: about e1 by ḃ and about e3 by ȧ expressed in the final frame
    expected = ls.rot1(b).T * sp.Matrix([0, 0, a.diff(t)]) + sp.Matrix([b.diff(t), 0, 0])
    assert sp.simplify(w - expected) == sp.zeros(3, 1)
    assert Om[3, :] == sp.zeros(1, 4)


def test_2d_layer():
    th = sp.Symbol("theta")
    R = ls.rot2d(th)
    assert sp.simplify(R.T * R) == sp.eye(2)
    assert ls.tilde(sp.Symbol("w")) == sp.Matrix([[0, -sp.Symbol("w")], [sp.Symbol("w"), 0]])
    assert np.allclose(ln.rot2d(0.3), np.array(ls.rot2d(0.3).evalf(), dtype=float))


@pytest.mark.parametrize("axis", [(1, 1, 0), (0, 0, 2), (0.6, 0.8, 0.01)])
def test_non_unit_axis_rejected(axis):
    with pytest.raises(ValueError, match="not a unit vector"):
        ls.rot_axis(axis, sp.Symbol("q"))
    with pytest.raises(ValueError):
        ln.rot_axis(axis, 0.1)
