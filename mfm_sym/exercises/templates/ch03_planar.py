"""Chapter 3, rotations and frame connection matrices in 2D: the closed-form inverse and
Ω = E⁻¹Ė for laws of time (Eq. 6, 11-13 in the plane). The laws are built from drawn numbers
and shown by their computed LaTeX, and E⁻¹ is an operation on a given matrix: not what an
exercise file expresses. The composition E^(2) = E^(1)E^(2/1) (Eq. 8) is an exercise file."""

from __future__ import annotations

import sympy as sp

from ...lie.symbolic import Omega_from_E, frame_connection, frame_connection_inverse, rot2d
from ...model import t
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex, vec


def _angle_law(d: Draw) -> sp.Expr:
    a, b = d.integer(1, 3), d.integer(1, 3, nonzero=True)
    return d.choice([a * t, a * t + b * t**2, a * sp.sin(b * t), a * t**2])


def _position_law(d: Draw) -> sp.Matrix:
    c, e = d.integer(1, 4), d.integer(1, 3)
    return d.choice([sp.Matrix([c * t, e * t**2]), sp.Matrix([c * sp.cos(t), c * sp.sin(t)]),
                     sp.Matrix([c, e * t]), sp.Matrix([c * t, 0])])


_T = info("t", "time t", positive=True, range=(0.2, 3.0))


@template("ch03.planar.Omega", "Ω of a moving planar frame", "Ω = E⁻¹Ė for random rotation and translation laws")
def planar_Omega(d: Draw) -> Spec:
    th, x = _angle_law(d), _position_law(d)
    E = frame_connection(rot2d(th), x)
    prompt = (f"A planar frame turns by $\\theta(t) = {tex(th)}$ and its origin moves along $x(t) = {vec(*x)}$ "
              "(inertial components), so $E(t) = \\begin{bmatrix} R(\\theta) & x \\\\ 0^T & 1\\end{bmatrix}$ (Eq. 6). "
              "Compute $\\Omega = E^{-1}\\dot E$ (Eq. 11).")
    W = sp.ImmutableMatrix(Omega_from_E(E, t))
    return Spec(prompt, [Part("Omega", W, "the 3×3 matrix $\\Omega(t)$", "omega_matrix")], [_T],
                {"theta": str(th), "x": [str(c) for c in x]})


@template("ch03.planar.velocity", "Body components of a frame's velocity",
          "the upper-right block Rᵀẋ of Ω for random laws (Eq. 12)")
def planar_velocity(d: Draw) -> Spec:
    th, x = _angle_law(d), _position_law(d)
    E = frame_connection(rot2d(th), x)
    W = Omega_from_E(E, t)
    prompt = (f"A planar frame turns by $\\theta(t) = {tex(th)}$ and its origin moves along $x(t) = {vec(*x)}$. "
              "The upper-right block of $\\Omega = E^{-1}\\dot E$ is the velocity of the origin in the frame's own "
              "components, $R^T\\dot x$ (Eq. 12).")
    return Spec(prompt, [Part("v", sp.ImmutableMatrix(W[:2, 2]), "$R^T \\dot x$ (2×1)")], [_T],
                {"theta": str(th), "x": [str(c) for c in x]})


# ch03.planar.compose is an exercise file: mfm_sym/exercises/builtin/ch03_planar_compose.toml


@template("ch03.planar.inverse", "The inverse of a planar frame connection", "E⁻¹ = [[Rᵀ, −Rᵀx], [0ᵀ, 1]]")
def planar_inverse(d: Draw) -> Spec:
    th = symbol("theta")
    x = sp.Matrix([d.choice([symbol("a"), d.integer(1, 3)]), d.choice([symbol("b"), -d.integer(1, 3)])])
    E = frame_connection(rot2d(th), x)
    prompt = f"Invert $E = {tex(E)}$ in closed form (no matrix inversion needed: use $R^{{-1}} = R^T$)."
    syms = [info("theta", "the angle θ")] + [info(n, n) for n in ("a", "b") if symbol(n) in x.free_symbols]
    return Spec(prompt, [Part("E_inverse", sp.ImmutableMatrix(frame_connection_inverse(E)), "$E^{-1}$ (3×3)",
                              "frame_connection")], syms, {"x": [str(c) for c in x]})
