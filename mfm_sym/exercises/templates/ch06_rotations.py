"""Chapter 6, rotations in 3D: R from axis and angle, exp(ω̃) by Rodrigues' formula (Eq. 69),
products of elementary rotations, the body angular velocity Rᵀ Ṙ, and the angle of a rotation."""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import sympy as sp

from ...lie import numeric as lie_numeric
from ...lie.symbolic import exp_so3, rot1, rot2, rot3, rot_axis
from ...model import Model, Revolute
from ...kinematics import Kinematics
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex, vec

_ROT = {1: rot1, 2: rot2, 3: rot3}
_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, sp.Rational(3, 5), sp.Rational(4, 5)),
         (sp.Rational(4, 5), 0, sp.Rational(-3, 5)), (sp.Rational(2, 3), sp.Rational(1, 3), sp.Rational(2, 3)),
         (1 / sp.sqrt(2), 1 / sp.sqrt(2), 0), (1 / sp.sqrt(3), 1 / sp.sqrt(3), 1 / sp.sqrt(3))]
_VECTORS = [(0, 3, 4), (3, 0, -4), (1, 2, 2), (2, -1, 2), (2, 3, 6), (0, 0, 2), (-1, 0, 0)]


@lru_cache(maxsize=16)
def _axis_angle(n: tuple) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(sp.simplify(rot_axis(sp.Matrix(n), symbol("theta"))))


@template("ch06.rotation.axis_angle", "A rotation from its axis and angle", "R = I + sin θ ñ + (1 − cos θ) ñ²")
def axis_angle(d: Draw) -> Spec:
    n = sp.Matrix(d.choice(_AXES))
    R = _axis_angle(tuple(n))
    prompt = f"Give the rotation by the angle $\\theta$ about the unit axis $n = {vec(*n)}$ (right-hand rule)."
    return Spec(prompt, [Part("R", R, "the 3×3 rotation matrix $R$", "rotation")], [info("theta", "the angle θ")],
                {"axis": [str(c) for c in n]})


@template("ch06.rotation.rodrigues", "exp of a skew matrix by Rodrigues' formula", "exp(ω̃) for a numeric ω (Eq. 69)")
def rodrigues(d: Draw) -> Spec:
    w = sp.Matrix(d.choice(_VECTORS)) * sp.Rational(1, d.choice([1, 2, 4]))
    R = sp.ImmutableMatrix(sp.simplify(exp_so3(w)))
    prompt = (f"Compute $\\exp(\\tilde\\omega)$ for $\\omega = {vec(*w)}$ with Rodrigues' formula "
              "$\\exp(\\tilde\\omega) = I + \\sin\\|\\omega\\|\\,\\tilde n + (1 - \\cos\\|\\omega\\|)\\,\\tilde n^2$, "
              "$n = \\omega/\\|\\omega\\|$ (Eq. 69 with $t = 1$). Exact values such as `cos(5)` are fine.")
    return Spec(prompt, [Part("R", R, "the 3×3 matrix $\\exp(\\tilde\\omega)$", "rotation")], [],
                {"omega": [str(c) for c in w]})


@template("ch06.rotation.sequence", "A product of elementary rotations", "R = R_i(α) R_j(β) for random axes")
def sequence(d: Draw) -> Spec:
    i, j = d.sample([1, 2, 3], 2)
    a, b = symbol("alpha"), symbol("beta")
    R = sp.ImmutableMatrix(_ROT[i](a) * _ROT[j](b))
    prompt = (f"A frame is turned first by $\\alpha$ about $\\mathbf{{e}}_{i}$, then by $\\beta$ about its own (new) "
              f"$\\mathbf{{e}}_{j}$ axis, so $R = R_{i}(\\alpha) R_{j}(\\beta)$ with the elementary rotations $R_k$ "
              "(e.g. $R_3$ of Eq. 19, $R_2$ of Eq. 26).")
    return Spec(prompt, [Part("R", R, "the 3×3 matrix $R$", "rotation")],
                [info("alpha", "the angle α"), info("beta", "the angle β")], {"axes": [i, j]})


@template("ch06.rotation.body_omega", "Body angular velocity of two successive rotations",
          "ω with ω̃ = RᵀṘ for R = R_i(q₁)R_j(q₂) (Eq. 13, 22)")
def body_omega(d: Draw) -> Spec:
    i, j = d.sample([1, 2, 3], 2)
    axes = {k: tuple(int(k == m) for m in (1, 2, 3)) for k in (1, 2, 3)}
    m = Model("two_rotations", dim=3)
    m.add_body("a", mass=0, inertia=(0, 0, 0), joint=Revolute("q1", axis=axes[i]))
    m.add_body("b", mass=0, inertia=(0, 0, 0), parent="a", joint=Revolute("q2", axis=axes[j]))
    w = sp.ImmutableMatrix(sp.simplify(Kinematics(m).bodies[1].omega))
    prompt = (f"$R(t) = R_{i}(q_1(t))\\,R_{j}(q_2(t))$ with elementary rotations $R_k$. Give the body components of the "
              "angular velocity: $\\omega$ with $\\tilde\\omega = R^T\\dot R$ (Eq. 13), in terms of $q_1, q_2$ and their "
              "rates $\\dot q_1, \\dot q_2$.")
    syms = [info("q1", "q₁", aliases=("q_1",)), info("q2", "q₂", aliases=("q_2",)),
            info("q1_dot", "q̇₁", aliases=("q_1_dot", "q_dot_1")), info("q2_dot", "q̇₂", aliases=("q_2_dot", "q_dot_2"))]
    return Spec(prompt, [Part("omega", w, "$\\omega$ (3×1, body components)")], syms, {"axes": [i, j]})


@template("ch06.rotation.angle", "The angle of a rotation matrix", "θ = ‖log R‖ of a numeric R")
def rotation_angle(d: Draw) -> Spec:
    n = sp.Matrix(d.choice(_AXES))
    angle = sp.pi * sp.Rational(d.integer(1, 5), 6)
    R = sp.simplify(rot_axis(n, angle))
    value = float(np.linalg.norm(lie_numeric.log_so3(np.array(R.evalf(30).tolist(), dtype=float))))
    expected = sp.nsimplify(value / np.pi, rational=True, tolerance=1e-12) * sp.pi
    prompt = (f"$$R = {tex(R)}$$ is a rotation. By what angle $\\theta \\in [0, \\pi]$ does it turn "
              "(the norm of its logarithm $\\log R$)? Hint: $\\operatorname{tr} R = 1 + 2\\cos\\theta$.")
    return Spec(prompt, [Part("theta", expected, "the angle $\\theta$ in radians")], [],
                {"axis": [str(c) for c in n], "angle": str(angle)})
