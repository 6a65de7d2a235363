"""Joint frames with a constant rotation: E^(α/p) = [R0 Rot(a, q), s; 0, 1] (revolute) and
[R0, location + R0 (a q + cm_offset); 0, 1] (prismatic), R0 exact or from floats.

Checked against Kane's method written independently (``oriented_joints`` in
``tests/reference/kane_models.py``), row by row at random states with motor loads; energy along a
tight run; and the relative frame connection shown in the derivation (Eq. 7).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from mfm_sym import Model, Prismatic, Revolute, derive
from mfm_sym.model import ModelError

from .reference import random_parameters, random_state, row_relative_error
from .reference.kane_models import reference


def rot(axis: int, a):
    c, s = sp.cos(a), sp.sin(a)
    return {0: sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]]),
            1: sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            2: sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def float_rotation() -> np.ndarray:
    """Rz(1.1) Ry(−0.7) Rx(0.3) as numpy floats (the user's numbers, not exact)."""
    return np.array(rot(2, 1.1) * rot(1, -0.7) * rot(0, 0.3), dtype=float)


def oriented_model() -> Model:
    m = Model("oriented_joints")
    m.add_body("link1", mass="m1", inertia=("J11", "J12", "J13"),
               joint=Revolute("q1", axis=(0, 0, 1), location=(0, 0, "h1"), orientation=rot(0, sp.pi / 3)),
               cm_offset=("c1", 0, 0))
    m.add_body("link2", mass="m2", inertia=("J21", "J22", "J23"), parent="link1",
               joint=Prismatic("s2", axis=(1, 0, 0), location=("d1", "d2", "d3"),
                               orientation=rot(1, sp.pi / 2) * rot(2, sp.pi / 4)),
               cm_offset=(0, "c2", 0))
    m.add_body("link3", mass="m3", inertia=("J31", "J32", "J33"), parent="link2",
               joint=Revolute("q3", axis=(0.0, 1.0, 0.0), location=("h2", 0, 0), orientation=float_rotation()),
               cm_offset=(0, 0, "-l3"))
    m.set_gravity("g")
    for b, tau in (("link1", "tau1"), ("link2", "tau2"), ("link3", "tau3")):
        m.add_actuator(b, tau)
    return m


@lru_cache(maxsize=None)
def derived():
    return derive(oriented_model())


def test_against_kane():
    dm, ref = derived(), reference("oriented_joints")
    assert dm.coordinates == ref.coordinates and dm.speeds == ref.speeds
    rng = np.random.default_rng(21)
    worst = 0.0
    for _ in range(12):
        p = random_parameters(dm.parameters, 3, rng)
        q, u = random_state(dm.coordinates, dm.speeds, rng)
        Mk, fk = ref.equations(0.0, q, u, p)
        worst = max(worst, row_relative_error(dm.mass_matrix(0.0, q, p), Mk),
                    row_relative_error(dm.forcing(0.0, q, u, p), fk))
    assert worst <= 1e-9, worst


def test_energy_conserved():
    dm = derived()
    rng = np.random.default_rng(3)
    p = random_parameters(dm.parameters, 3, rng, loads=False)
    q, u = random_state(dm.coordinates, dm.speeds, rng, speed_scale=0.5)
    sol = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0.0, 1.5), np.concatenate([q, u]), rtol=1e-11, atol=1e-12)
    E = [sum(dm.energy(t, y[:3], y[3:], p)) for t, y in zip(sol.t, sol.y.T)]
    assert max(abs(e - E[0]) for e in E) <= 1e-7 * max(1.0, abs(E[0]))


def test_derivation_shows_R0():
    dm = derived()
    b1, b2, b3 = dm.model.bodies
    assert b1.orientation == rot(0, sp.pi / 3)
    step = dm.derivation.find("Relative frame connection of body 2")
    assert step.eq == "7"
    E = step.obj  # exact entries: R0 of the slider, with sqrt(2)/2
    assert E[:3, :3] == rot(1, sp.pi / 2) * rot(2, sp.pi / 4)
    assert "\\sqrt{2}" in step.latex
    # float input is rationalised: no 1.0 factors, exact rationals in R0 and the axis
    assert all(isinstance(v, sp.Rational) for v in b3.orientation) and list(b3.axis) == [0, 1, 0]
    assert not dm.B.atoms(sp.Float)


def test_bad_orientations_are_refused():
    m = Model("m")
    with pytest.raises(ModelError, match="orientation: not a rotation matrix"):
        m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("q", orientation=[[1, 0, 0], [0, 1, 0], [0, 0, -1]]))
    with pytest.raises(ModelError, match="orientation: not a rotation matrix"):
        m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("q", orientation=2 * np.eye(3)))
    with pytest.raises(ModelError, match="3x3 matrix"):
        m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Prismatic("s", orientation=[1, 0, 0]))
    theta = sp.Symbol("theta")
    with pytest.raises(ModelError, match="cannot show"):
        m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("q", orientation=2 * rot(0, theta)))
    m.add_body("a", mass=1, inertia=(1, 1, 1), joint=Revolute("q", orientation=rot(0, theta)))  # symbolic, exact
