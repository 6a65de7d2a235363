"""Chapter 9, the rigid body: the parallel-axis M* of a body turning about a point off its centre
of mass. Its offset is drawn again when all three components come out zero, a conditional draw
the exercise-file format does not have; the chapter's other exercises are exercise files."""

from __future__ import annotations

import sympy as sp

from ...derivation import derive
from ...model import Model, Spherical
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import rotation_free, vec


def spinning_body(moments, moment=None, cm_offset=None, gravity=False) -> Model:
    m = Model("body", dim=3)
    m.add_body("body", mass="m", inertia=moments, joint=Spherical(), cm_offset=cm_offset)
    if moment is not None:
        m.add_moment("body", moment)
    if gravity:
        m.set_gravity("g")
    return m


# ch09.euler.torque_free, ch09.euler.with_moment and ch09.rigid.kinetic_energy are exercise files:
# mfm_sym/exercises/builtin/ch09_*.toml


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
