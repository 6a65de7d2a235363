"""Chapter 6, rotations in 3D: exp(ω̃) by Rodrigues' formula (Eq. 69) for ω = v/s, and the angle of
a numeric rotation (θ = ‖log R‖): the numbers are computed from the draws (ω's entries, the
matrix R shown), which the exercise-file format does not do. R from axis and angle, products of
elementary rotations and the body angular velocity are exercise files."""

from __future__ import annotations

import numpy as np
import sympy as sp

from ...lie import numeric as lie_numeric
from ...lie.symbolic import exp_so3, rot_axis
from ..bank import Draw, Part, Spec, template
from ._shared import tex, vec

_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (0, sp.Rational(3, 5), sp.Rational(4, 5)),
         (sp.Rational(4, 5), 0, sp.Rational(-3, 5)), (sp.Rational(2, 3), sp.Rational(1, 3), sp.Rational(2, 3)),
         (1 / sp.sqrt(2), 1 / sp.sqrt(2), 0), (1 / sp.sqrt(3), 1 / sp.sqrt(3), 1 / sp.sqrt(3))]
_VECTORS = [(0, 3, 4), (3, 0, -4), (1, 2, 2), (2, -1, 2), (2, 3, 6), (0, 0, 2), (-1, 0, 0)]


# ch06.rotation.axis_angle, .sequence and .body_omega are exercise files:
# mfm_sym/exercises/builtin/ch06_rotation_*.toml


@template("ch06.rotation.rodrigues", "exp of a skew matrix by Rodrigues' formula", "exp(ω̃) for a numeric ω (Eq. 69)")
def rodrigues(d: Draw) -> Spec:
    w = sp.Matrix(d.choice(_VECTORS)) * sp.Rational(1, d.choice([1, 2, 4]))
    R = sp.ImmutableMatrix(sp.simplify(exp_so3(w)))
    prompt = (f"Compute $\\exp(\\tilde\\omega)$ for $\\omega = {vec(*w)}$ with Rodrigues' formula "
              "$\\exp(\\tilde\\omega) = I + \\sin\\|\\omega\\|\\,\\tilde n + (1 - \\cos\\|\\omega\\|)\\,\\tilde n^2$, "
              "$n = \\omega/\\|\\omega\\|$ (Eq. 69 with $t = 1$). Exact values such as `cos(5)` are fine.")
    return Spec(prompt, [Part("R", R, "the 3×3 matrix $\\exp(\\tilde\\omega)$", "rotation")], [],
                {"omega": [str(c) for c in w]})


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
