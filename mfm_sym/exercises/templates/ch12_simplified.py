"""Chapter 12, the thesis's simplified model (section 4): the ship's inertia from Eq. 63 with the
axes corrected (computed by integrating over the cuboid) and the boom angle when A is a rate
amplitude (the integral of a prescribed rate): closed forms, not quantities of a derivation. M* of
Eq. 66 and the yaw row are exercise files (``mfm_sym/exercises/builtin/ch12_*.toml``)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...model import Model, Revolute, t
from ..bank import Draw, Part, Spec, info, symbol, template


@lru_cache(maxsize=1)
def _cuboid_inertia_symbolic() -> tuple[sp.Matrix, tuple]:
    x, y, z = sp.symbols("x y z", real=True)
    m, a, b, c = sp.symbols("m a b c", positive=True)
    rho = m / (a * b * c)
    box = ((x, -a / 2, a / 2), (y, -b / 2, b / 2), (z, -c / 2, c / 2))
    return sp.Matrix([sp.integrate(rho * f, *box) for f in (y**2 + z**2, x**2 + z**2, x**2 + y**2)]), (m, a, b, c)


def cuboid_inertia(mass, length, width, height) -> sp.Matrix:
    """(J1, J2, J3) of a homogeneous cuboid with e1 along ``length``, e2 along ``width``, e3 along
    ``height``, by integrating ρ(y²+z², x²+z², x²+y²) over the box."""
    J, names = _cuboid_inertia_symbolic()
    return J.xreplace(dict(zip(names, (mass, length, width, height))))


@template("ch12.simplified.ship_inertia", "The ship's moments of inertia with the axes corrected",
          "J^(1) of a cuboid ship, e1 along the length (Eq. 63 corrected)")
def ship_inertia(d: Draw) -> Spec:
    m = 100 * d.integer(30, 50)
    length, width, height = d.integer(70, 100), d.integer(16, 26), d.integer(8, 14)
    J = sp.ImmutableMatrix(cuboid_inertia(sp.Integer(m), sp.Integer(length), sp.Integer(width), sp.Integer(height)))
    prompt = (f"Model the ship as a homogeneous cuboid of mass $m^{{(1)}} = {m}$ t, length $d = {length}$ m, width "
              f"$w = {width}$ m and height $h = {height}$ m. Its frame has $\\mathbf{{e}}_1$ toward the bow (along $d$), "
              "$\\mathbf{e}_2$ toward port (along $w$) and $\\mathbf{e}_3$ up (along $h$). Eq. 63 as printed pairs the "
              "dimensions with the wrong axes. Give the principal moments about the centre of mass, in t·m², exactly "
              "(e.g. `4100*(22^2+10^2)/12`) or to at least 8 significant digits.")
    return Spec(prompt, [Part("J", J, "$(J^{(1)}_1, J^{(1)}_2, J^{(1)}_3)^T$ (3×1)", rtol=1e-7)], [],
                {"m": m, "d": length, "w": width, "h": height})


# ch12.simplified.yaw_row and ch12.simplified.M_star are exercise files: mfm_sym/exercises/builtin/ch12_*.toml


@template("ch12.simplified.boom_angle", "The boom angle when A is a rate amplitude",
          "ξ(t) from ξ̇ = A sin(2πft), ξ(0) = ξ0 (the appendix code's reading of Eq. 70)")
def boom_angle(d: Draw) -> Spec:
    start = d.choice([0, symbol("xi0")])
    law = d.choice(["sin", "cos"])
    A, f = symbol("A"), symbol("f")
    rate = A * (sp.sin if law == "sin" else sp.cos)(2 * sp.pi * f * t)
    m = Model("boom", dim=3)
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), joint=Revolute("xi", axis=(0, 1, 0)))
    m.prescribe("xi", rate=rate, initial=start)
    angle = m.prescriptions[symbol("xi")].angle
    # sympy integrates for every real f: keep the branch f != 0 (f > 0 here)
    angle = angle.replace(lambda e: isinstance(e, sp.Piecewise), lambda e: e.args[0].expr)
    prompt = ("Eq. 70 prescribes the boom angle $\\xi(t) = A\\sin(\\omega t)$, but the appendix code uses $A$ as the "
              f"amplitude of the *rate*: $\\dot\\xi(t) = A\\{law}(2\\pi f t)$. With $\\xi(0) = {sp.latex(start)}$, what "
              "angle $\\xi(t)$ does the code's boom follow?")
    syms = [info("t", "time", positive=True, range=(0.2, 5.0)), info("A", "the amplitude A", True),
            info("f", "the frequency f", True)] + ([info("xi0", "ξ(0)")] if start != 0 else [])
    return Spec(prompt, [Part("xi", sp.simplify(angle), "$\\xi(t)$")], syms, {"law": law, "start": str(start)})
