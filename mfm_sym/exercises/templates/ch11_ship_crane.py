"""Chapter 11, the ship-crane of thesis section 3: angular velocities ω^(2), ω^(3) (Eq. 22, 28),
blocks of the 18×8 [B] (Eq. 33), the velocity of the crane's centre of mass (Eq. 23) and the
loads on the crane with the motor pairs (Eq. 54)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ... import models
from ..bank import Draw, Part, Spec, info, rotation_entries, template

SETTING = (
    "The ship–crane of thesis section 3: the ship (body 1) is free, with position $x^{(1)}$, orientation $R^{(1)}$ "
    "(entries $R^{(1)}_{ij}$), velocity $\\dot x^{(1)}$ (inertial components) and angular velocity $\\omega^{(1)}$ "
    "(ship components). The crane tower (body 2) turns by $\\phi$ about the ship's $\\mathbf{e}_3$ at a joint "
    "$h = (h_1, h_2, h_3)^T$ from the ship's centre of mass (ship components): $R^{(2/1)} = R_3(\\phi)$ (Eq. 19). "
    "The boom (body 3) turns by $\\xi$ about the crane's $\\mathbf{e}_2$ at $d = (d_1, d_2, d_3)^T$ from the crane's "
    "centre of mass (crane components): $R^{(3/2)} = R_2(\\xi)$ (Eq. 26). Each centre of mass sits at its joint. "
    "$\\{\\dot q\\} = (\\dot x^{(1)}, \\omega^{(1)}, \\dot\\phi, \\dot\\xi)$ (Eq. 31)."
)


@lru_cache(maxsize=1)
def ship_crane():
    return derive(models.ship_crane())


def symbols(rotation: bool = False, xdot: bool = False, offsets: bool = False, joints: bool = True) -> list:
    out = []
    if rotation:
        out += rotation_entries("R1_", "R^(1)_{ij}")
    if xdot:
        out += [info(f"xdot1_{k}", f"ẋ^(1)_{k}", aliases=(f"xdot{k}", f"x_dot_{k}", f"x_dot1_{k}")) for k in (1, 2, 3)]
    out += [info(f"omega1_{k}", f"ω^(1)_{k}", aliases=(f"omega_{k}", f"omega{k}")) for k in (1, 2, 3)]
    if joints:
        out += [info("phi", "the crane angle φ"), info("phi_dot", "φ̇"), info("xi", "the boom angle ξ"), info("xi_dot", "ξ̇")]
    if offsets:
        out += [info(f"h{k}", f"h_{k}") for k in (1, 2, 3)] + [info(f"d{k}", f"d_{k}") for k in (1, 2, 3)]
    return out


@template("ch11.ship_crane.omega", "Angular velocity of the crane or the boom", "ω^(2) or ω^(3) of the ship-crane (Eq. 22, 28)")
def omega(d: Draw) -> Spec:
    body = d.choice([2, 3])
    dm = ship_crane()
    w = sp.ImmutableMatrix(sp.expand(dm.kinematics.bodies[body - 1].omega))
    name = {2: "crane tower", 3: "boom"}[body]
    prompt = SETTING + f"\n\nGive the angular velocity $\\omega^{{({body})}}$ of the {name} in its own components."
    syms = [s for s in symbols() if body == 3 or s.name not in ("xi", "xi_dot")]
    return Spec(prompt, [Part("omega", w, f"$\\omega^{{({body})}}$ (3×1)")], syms, {"body": body})


_BLOCKS = [  # (rows: body, "x" or "w"), (columns), description
    ((3, "w"), "omega1", "the rows of $\\omega^{(3)}$ and the columns of $\\omega^{(1)}$ (3×3)"),
    ((3, "w"), "phi", "the rows of $\\omega^{(3)}$ and the column of $\\dot\\phi$ (3×1)"),
    ((2, "w"), "omega1", "the rows of $\\omega^{(2)}$ and the columns of $\\omega^{(1)}$ (3×3)"),
    ((2, "x"), "omega1", "the rows of $\\dot x^{(2)}$ and the columns of $\\omega^{(1)}$ (3×3)"),
    ((3, "x"), "xi", "the rows of $\\dot x^{(3)}$ and the column of $\\dot\\xi$ (3×1)"),
    ((3, "x"), "phi", "the rows of $\\dot x^{(3)}$ and the column of $\\dot\\phi$ (3×1)"),
]


@template("ch11.ship_crane.B_block", "A block of the ship-crane's B matrix", "one block of the 18×8 [B] (Eq. 33)")
def B_block(d: Draw) -> Spec:
    (body, kind), column, text = d.choice(_BLOCKS)
    dm = ship_crane()
    rows = dm.kinematics.body_rows(["ship", "crane", "boom"][body - 1])
    r0 = rows.start + (0 if kind == "x" else 3)
    cols = {"omega1": slice(3, 6), "phi": slice(6, 7), "xi": slice(7, 8)}[column]
    block = sp.ImmutableMatrix(sp.expand(dm.B[r0:r0 + 3, cols]))
    prompt = SETTING + ("\n\nThe rows of $[B]$ follow $\\{\\dot X\\} = (\\dot x^{(1)}, \\omega^{(1)}, \\dot x^{(2)}, "
                        "\\omega^{(2)}, \\dot x^{(3)}, \\omega^{(3)})$ (velocities in inertial, angular velocities in body "
                        f"components). Give the block of $[B]$ at {text}.")
    syms = symbols(rotation=kind == "x", offsets=kind == "x")
    syms = [s for s in syms if not s.name.endswith("_dot") and not s.name.startswith("omega")]
    return Spec(prompt, [Part("block", block, "the block")], syms, {"rows": [body, kind], "columns": column})


@template("ch11.ship_crane.xdot2", "Velocity of the crane's centre of mass", "ẋ^(2) = ẋ^(1) + R^(1) ω̃^(1) h (Eq. 23)")
def xdot2(d: Draw) -> Spec:
    body = d.choice([2, 3])
    dm = ship_crane()
    v = sp.ImmutableMatrix(sp.expand(dm.kinematics.bodies[body - 1].xdot))
    name = {2: "crane tower", 3: "boom"}[body]
    prompt = SETTING + f"\n\nGive the velocity $\\dot x^{{({body})}}$ of the {name}'s centre of mass in inertial components."
    syms = symbols(rotation=True, xdot=True, offsets=True)
    if body == 2:
        syms = [s for s in syms if s.name not in ("xi", "xi_dot") and not s.name.startswith("d")]
    return Spec(prompt, [Part("xdot", v, f"$\\dot x^{{({body})}}$ (3×1)")], syms, {"body": body})


@template("ch11.ship_crane.crane_moment", "The moments on the crane tower", "the crane's rows of {Q} with the motor pairs (Eq. 54)")
def crane_moment(d: Draw) -> Spec:
    body = d.choice([1, 2, 3])
    dm = ship_crane()
    rows = dm.kinematics.body_rows(["ship", "crane", "boom"][body - 1])
    M = sp.ImmutableMatrix(sp.expand(dm.Q[rows.start + 3:rows.stop, 0]))
    name = {1: "ship", 2: "crane tower", 3: "boom"}[body]
    prompt = SETTING + ("\n\nA motor at the crane joint applies $M_c$ about $\\mathbf{e}_3$ to the crane and the "
                        "opposite moment to the ship; a motor at the boom joint applies $M_b$ about $\\mathbf{e}_2$ to the "
                        "boom and the opposite moment to the crane (Eq. 54). The ship also carries an external moment "
                        "$M^{(w)} = (M_{w1}, M_{w2}, M_{w3})^T$ (ship components). Each moment is written in the "
                        f"components of the body it acts on. Give the total moment on the {name}, in its own components.")
    syms = [info("phi", "φ"), info("xi", "ξ"), info("Mc", "the crane motor's moment M_c", aliases=("M_c",)),
            info("Mb", "the boom motor's moment M_b", aliases=("M_b",))] + [
            info(f"Mw{k}", f"M_w{k}", aliases=(f"M_w{k}",)) for k in (1, 2, 3)]
    return Spec(prompt, [Part("moment", M, "the moment (3×1)")], syms, {"body": body})
