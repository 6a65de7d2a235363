"""Chapter 12, the thesis's simplified model (section 4): the ship's inertia from Eq. 63 with the
axes corrected (computed by integrating over the cuboid), M* of Eq. 66, the yaw row of the
equations (not the printed f3 = -0.658 ω1 ω2) and the boom angle when A is a rate amplitude."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...model import Model, Revolute, t
from ... import models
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


@lru_cache(maxsize=4)
def simplified(massless_crane: bool):
    return derive(models.simplified_ship_crane(massless_crane=massless_crane))


def _equations(massless_crane: bool, luffing: bool) -> tuple[sp.Matrix, sp.Matrix]:
    """(M*_ff, rows of M* ω̇ − rhs) of the simplified model with the crane rate constant and the
    prescribed angles and rates kept as symbols (ξ̇ = ξ̈ = 0 when the boom does not luff)."""
    dm = simplified(massless_crane)
    Ms, rhs, qdd = dm.free_equations()
    keep = {symbol("phi_ddot"): 0}
    if not luffing:
        keep.update({symbol("xi_dot"): 0, symbol("xi_ddot"): 0})
    rows = (Ms * qdd - rhs).xreplace(keep)
    return Ms, rows


def _setting(massless_crane: bool, luffing: bool) -> str:
    crane = ("The crane tower is massless (Eq. 64)" if massless_crane else
             "The crane tower has principal moments $J^{(2)}_1, J^{(2)}_2, J^{(2)}_3$ (not massless, unlike Eq. 64)")
    boom = ("the boom luffs with a prescribed angle $\\xi(t)$, rate $\\dot\\xi$ and acceleration $\\ddot\\xi$"
            if luffing else "the boom is held at a fixed angle $\\xi$")
    return ("The simplified model of thesis section 4: the ship only rotates about its centre of mass "
            "($\\delta x^{(1)} = 0$, Eq. 62), with principal moments $J^{(1)}_1, J^{(1)}_2, J^{(1)}_3$ and angular velocity "
            "$\\omega^{(1)}$ (ship components). The crane turns by $\\phi$ about the ship's $\\mathbf{e}_3$ at the constant "
            f"rate $\\dot\\phi$; {boom} about the crane's $\\mathbf{{e}}_2$. {crane}; the boom has principal moments "
            "$J^{(3)}_1, J^{(3)}_2, J^{(3)}_3$. All offsets are zero, so only rotations matter.")


def _symbols(massless_crane: bool, luffing: bool, accelerations: bool) -> list:
    out = [info(f"omega1_{k}", f"ω^(1)_{k}", aliases=(f"omega_{k}", f"omega{k}")) for k in (1, 2, 3)]
    if accelerations:
        out += [info(f"omega1_{k}_dot", f"dω^(1)_{k}/dt", aliases=(f"omega_{k}_dot", f"omega{k}_dot", f"omega_dot1_{k}")) for k in (1, 2, 3)]
    out += [info("phi", "φ"), info("phi_dot", "φ̇"), info("xi", "ξ")]
    if luffing:
        out += [info("xi_dot", "ξ̇"), info("xi_ddot", "ξ̈")]
    bodies = (1, 3) if massless_crane else (1, 2, 3)
    out += [info(f"J{b}{k}", f"J^({b})_{k}", positive=True, aliases=(f"J{b}_{k}",)) for b in bodies for k in (1, 2, 3)]
    return out


@template("ch12.simplified.yaw_row", "The yaw equation of the simplified model",
          "the third row of M*ω̇ + N*q̇ − F* (not the printed f3 = −0.658 ω1 ω2)")
def yaw_row(d: Draw) -> Spec:
    massless, luffing = d.choice([True, False]), d.choice([True, False])
    _, rows = _equations(massless, luffing)
    prompt = _setting(massless, luffing) + (
        "\n\nThe appendix prints the yaw equation as $\\dot\\omega^{(1)}_3 = -0.658\\,\\omega^{(1)}_1\\omega^{(1)}_2$, "
        "the torque-free ship alone. Derive the correct third row of $[M^*]\\{\\dot\\omega^{(1)}\\} + [N^*]\\{\\dot q\\} - "
        "\\{F^*\\} = 0$ (Eq. 61 restricted to the free velocities $\\omega^{(1)}$, with the prescribed motions "
        "moved into $N^*\\dot q$ and $M^*\\ddot q$).")
    return Spec(prompt, [Part("yaw_row", sp.expand(rows[2]), "the left-hand side of the third row (a scalar)")],
                _symbols(massless, luffing, True), {"massless_crane": massless, "luffing": luffing})


@template("ch12.simplified.M_star", "The reduced mass matrix of the simplified model", "M*_ff (3×3) of Eq. 66")
def simplified_M_star(d: Draw) -> Spec:
    massless = d.choice([True, False])
    Ms, _ = _equations(massless, True)
    prompt = _setting(massless, True) + ("\n\nGive the $3\\times 3$ block of $[M^*] = [B]^T[M][B]$ that multiplies "
                                         "$\\dot\\omega^{(1)}$.")
    syms = [s for s in _symbols(massless, False, False) if s.name.startswith("J") or s.name in ("phi", "xi")]
    return Spec(prompt, [Part("M_star", sp.ImmutableMatrix(sp.expand(Ms)), "$[M^*]_{\\omega\\omega}$ (3×3)", "spd")],
                syms, {"massless_crane": massless})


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
