"""The restriction δω = d/dt δπ + ω̃ δπ (Eq. 46) derived by sympy, and the D matrix (Eq. 49)."""

import numpy as np
import sympy as sp

from mfm_sym import derive, models
from mfm_sym.lie import symbolic as ls
from mfm_sym.lie.numeric import exp_so3, untilde
from mfm_sym.variations import D_matrix, derive_restriction


def test_derived_restriction_is_eq_46_in_3d_and_trivial_in_2d():
    r3 = derive_restriction(3)
    assert r3.is_omega_tilde()
    assert r3.A == ls.tilde(sp.Matrix(r3.omega_symbols))
    r2 = derive_restriction(2)
    assert r2.A == sp.zeros(1, 1)


def test_restriction_numerically_on_a_two_parameter_family_of_rotations():
    """Independent check: R(t, ε) = exp(t a~) exp(ε b(t)~) with numeric partial derivatives."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        a, b0, b1, R0 = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3), exp_so3(rng.normal(size=3))

        def R(tt, ee):
            return R0 @ exp_so3(a * tt + 0.3 * np.sin(tt) * b1) @ exp_so3(ee * (b0 + tt * b1))

        h, t0 = 1e-4, rng.uniform(0, 1)

        def omega(tt, ee):
            return untilde(R(tt, ee).T @ (R(tt + h, ee) - R(tt - h, ee)) / (2 * h))

        def dpi(tt, ee):
            return untilde(R(tt, ee).T @ (R(tt, ee + h) - R(tt, ee - h)) / (2 * h))

        d_omega = (omega(t0, h) - omega(t0, -h)) / (2 * h)
        ddt_dpi = (dpi(t0 + h, 0) - dpi(t0 - h, 0)) / (2 * h)
        assert np.allclose(d_omega - ddt_dpi, np.cross(omega(t0, 0), dpi(t0, 0)), atol=1e-5)


def test_D_matrix_blocks():
    dm = derive(models.ship_crane())
    D = dm.D
    assert D.shape == (18, 18)
    for i, bk in enumerate(dm.kinematics.bodies):
        assert D[6 * i + 3: 6 * i + 6, 6 * i + 3: 6 * i + 6] == ls.tilde(bk.omega)
        assert D[6 * i: 6 * i + 3, :] == sp.zeros(3, 18)
    assert D_matrix([sp.Matrix([1])], dim=2) == sp.zeros(3, 3)
