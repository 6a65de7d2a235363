"""Chapter 9, the rigid body: Euler's equations for random principal moments, with and without
an applied moment; the kinetic energy of a free body (Eq. 38); the parallel-axis M* of a body
turning about a point off its centre of mass."""

from __future__ import annotations

import sympy as sp

from ...derivation import derive
from ...model import Free, Model, Spherical
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import rotation_free, tex, vec

_MOMENT_SETS = [(2, 3, 4), (1, 2, 2), (3, 4, 5), (2, 2, 3), (4, 5, 6), (2, 5, 6)]  # not all equal


def _omega_symbols() -> list:
    return [info(f"omega1_{k}", f"ω_{k}, the body component {k} of the angular velocity",
                 aliases=(f"omega_{k}", f"omega{k}", f"w{k}")) for k in (1, 2, 3)]


def spinning_body(moments, moment=None, cm_offset=None, gravity=False) -> Model:
    m = Model("body", dim=3)
    m.add_body("body", mass="m", inertia=moments, joint=Spherical(), cm_offset=cm_offset)
    if moment is not None:
        m.add_moment("body", moment)
    if gravity:
        m.set_gravity("g")
    return m


def _omega_dot(dm) -> sp.Matrix:
    Ms, rhs, _ = dm.free_equations()
    return sp.simplify(Ms.LUsolve(rhs))


@template("ch09.euler.torque_free", "Euler's equations for given principal moments", "ω̇ of a torque-free body (Euler)")
def torque_free(d: Draw) -> Spec:
    moments = list(d.choice(_MOMENT_SETS))
    moments = d.sample(moments, 3)
    dm = derive(spinning_body([sp.Integer(v) for v in moments]))
    prompt = (f"A rigid body turns freely about its centre of mass with principal moments of inertia "
              f"$J = \\mathrm{{diag}}({moments[0]}, {moments[1]}, {moments[2]})$ (body axes) and no applied moment. "
              "From $[M^*]\\dot\\omega + [N^*]\\omega = \\{F^*\\}$ (Eq. 61) give $\\dot\\omega$ in terms of $\\omega$.")
    return Spec(prompt, [Part("omega_dot", sp.ImmutableMatrix(_omega_dot(dm)), "$\\dot\\omega$ (3×1, body components)")],
                _omega_symbols(), {"moments": moments})


@template("ch09.euler.with_moment", "Euler's equations with an applied moment", "ω̇ = J⁻¹(M − ω × Jω), symbolic J")
def with_moment(d: Draw) -> Spec:
    k = d.choice([1, 2, 3])
    moment = [0, 0, 0]
    moment[k - 1] = symbol("Mu")
    dm = derive(spinning_body(("J1", "J2", "J3"), moment))
    prompt = (f"A rigid body with principal moments $J_1, J_2, J_3$ turns about its centre of mass under a moment of "
              f"magnitude $\\mu$ about its own axis $\\mathbf{{e}}_{k}$ (body components ${vec(*[c if c == 0 else sp.Symbol('mu') for c in moment])}$). "
              "Give $\\dot\\omega$.")
    syms = _omega_symbols() + [info(f"J{i}", f"J_{i}", positive=True) for i in (1, 2, 3)] + [info("Mu", "the moment μ", aliases=("mu",))]
    return Spec(prompt, [Part("omega_dot", sp.ImmutableMatrix(_omega_dot(dm)), "$\\dot\\omega$ (3×1)")], syms, {"axis": k})


@template("ch09.rigid.kinetic_energy", "Kinetic energy of a free rigid body", "K = ½ẋᵀmẋ + ½ωᵀJω (Eq. 38)")
def kinetic_energy(d: Draw) -> Spec:
    diag = d.choice([True, False])
    if diag:
        J = ("J1", "J2", "J3")
        jt = "\\mathrm{diag}(J_1, J_2, J_3)"
    else:
        a, b = d.integer(1, 2), d.integer(1, 2)
        J = sp.Matrix([[4 * symbol("I0"), -a * symbol("I0"), 0], [-a * symbol("I0"), 5 * symbol("I0"), 0],
                       [0, 0, (3 + b) * symbol("I0")]])
        jt = tex(J)
    m = Model("free", dim=3)
    m.add_body("body", mass="m", inertia=J, joint=Free())
    dm = derive(m)
    K = sp.expand(dm.kinetics.kinetic_energy)
    prompt = (f"A free rigid body of mass $m$ and inertia $J = {jt}$ about its centre of mass (body axes) moves with "
              "centre-of-mass velocity $\\dot x = (\\dot x_1, \\dot x_2, \\dot x_3)^T$ (inertial components) and angular "
              "velocity $\\omega = (\\omega_1, \\omega_2, \\omega_3)^T$ (body components). Give its kinetic energy "
              "$K = \\frac12\\{\\dot X\\}^T[M]\\{\\dot X\\}$ (Eq. 38).")
    syms = [info(f"xdot1_{k}", f"ẋ_{k}", aliases=(f"x_dot_{k}", f"xdot{k}")) for k in (1, 2, 3)] + _omega_symbols()
    syms += [info("m", "the mass", True)]
    syms += ([info(f"J{i}", f"J_{i}", True) for i in (1, 2, 3)] if diag else [info("I0", "the unit of inertia I₀", True)])
    return Spec(prompt, [Part("K", K, "the scalar $K$")], syms, {"diagonal": diag})


@template("ch09.rigid.offset_M_star", "Turning about a point off the centre of mass",
          "M* = J + m c̃ᵀc̃ for a random offset c (parallel axes)")
def offset_M_star(d: Draw) -> Spec:
    l = symbol("l")
    c = [d.integer(-1, 1) for _ in range(3)]
    if all(v == 0 for v in c):
        c[d.integer(0, 2)] = 1
    c = [v * l for v in c]
    dm = derive(spinning_body(("J1", "J2", "J3"), cm_offset=c))
    prompt = (f"A rigid body turns about a fixed point $O$ (a spherical joint). Its centre of mass is at $c = {vec(*c)}$ "
              "from $O$ in body components; its principal moments about the centre of mass are $J_1, J_2, J_3$ and its "
              "mass is $m$. With $\\{\\dot q\\} = \\omega$ (body components), give $[M^*] = [B]^T[M][B]$.")
    syms = [info("m", "the mass", True), info("l", "the length l", True)] + [info(f"J{i}", f"J_{i}", True) for i in (1, 2, 3)]
    return Spec(prompt, [Part("M_star", sp.ImmutableMatrix(sp.expand(rotation_free(dm.M_star, dm.model.bodies[0].R))), "$[M^*]$ (3×3)", "spd")], syms,
                {"offset": [str(v) for v in c]})
