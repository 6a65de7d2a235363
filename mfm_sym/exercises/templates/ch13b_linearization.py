"""Chapters 13 and 13b, linearisation and the roll period: (A, B) of an actuated pendulum about an
equilibrium, and the natural roll period of a hull with a hydrostatic righting moment, both
computed from mfm_sym's exact Jacobians (mfm_sym.linearization)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...model import Model, Revolute, Spherical
from ..bank import Draw, Part, Spec, info, symbol, template


@lru_cache(maxsize=1)
def _pendulum():
    m = Model("motor_pendulum", dim=2)
    m.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(0, "-l"))
    m.set_gravity("g")
    m.add_actuator("bob", "tau")
    return derive(m)


@lru_cache(maxsize=1)
def _hull():
    m = Model("hull", dim=3)
    ship = m.add_body("ship", mass="m", inertia=("J1", "J2", "J3"), joint=Spherical())
    R = ship.R
    k_roll = symbol("m") * symbol("g") * symbol("GMt")
    k_pitch = symbol("m") * symbol("g") * symbol("GMl")
    m.add_moment("ship", [-k_roll * R[2, 1], k_pitch * R[2, 0], 0])
    return derive(m)


def _linear_symbolic(dm, at: dict) -> tuple[sp.Matrix, sp.Matrix]:
    """(A, B) at an equilibrium, symbolically: A's lower rows M*⁻¹ ∂r/∂y at a = 0."""
    jac = dm.linear
    ex = jac.expressions
    rest = {**at, **{a: 0 for a in jac.accelerations}}
    M = sp.Matrix(len(dm.speeds), len(dm.speeds), dm.numeric_equations.mass).xreplace(rest)
    Minv = M.inv()
    lay = jac.layout
    ny = lay.nt + len(dm.speeds)
    A = sp.zeros(ny, ny)
    B = sp.zeros(ny, len(dm.inputs))
    for r, (k, _) in enumerate(lay.plain):
        A[k, :] = ex["Jqd_y"][r, :].xreplace(rest)
        B[k, :] = ex["Jqd_w"][r, :].xreplace(rest)
    for rb in lay.rotations:
        for j in range(3):
            A[rb.t_offset + j, lay.nt + rb.u_offset + j] = 1
    A[lay.nt:, :] = sp.simplify(Minv * ex["Jr_y"].xreplace(rest))
    B[lay.nt:, :] = sp.simplify(Minv * ex["Jr_w"].xreplace(rest))
    return A, B


@template("ch13.linearize.pendulum", "Linearise a motor-driven pendulum",
          "(A, B) of δẏ = A δy + B δτ about the hanging or the inverted equilibrium")
def pendulum(d: Draw) -> Spec:
    dm = _pendulum()
    up = d.choice([False, True])
    theta, theta_dot = dm.model.coordinates[0], dm.model.speeds[0]
    A, B = _linear_symbolic(dm, {theta: sp.pi if up else 0, theta_dot: 0, symbol("tau"): 0})
    where = "inverted ($\\theta = \\pi$)" if up else "hanging ($\\theta = 0$)"
    prompt = ("A pendulum (mass $m$, inertia $J$ about its centre of mass, which is at distance $l$ from the pivot) "
              "swings about the pivot under gravity $g$; a motor at the pivot applies the torque $\\tau$. "
              "The state is $y = (\\theta, \\dot\\theta)$ and the input $w = \\tau$. "
              f"Linearise about the {where} equilibrium with $\\tau = 0$: give $A$ (2×2) and $B$ (2×1) of "
              "$\\delta\\dot y = A\\,\\delta y + B\\,\\delta\\tau$.")
    syms = [info(n, n, positive=True) for n in ("m", "J", "l", "g")]
    return Spec(prompt, [Part("A", sp.ImmutableMatrix(A), "the matrix A (2×2)"),
                         Part("B", sp.ImmutableMatrix(B), "the matrix B (2×1)")], syms, {"inverted": up})


@template("ch13.roll.period", "The natural period of a hull in roll or pitch",
          "from the linearised equations of a hull with a hydrostatic righting moment")
def roll_period(d: Draw) -> Spec:
    dm = _hull()
    axis = d.choice([1, 2])
    ship = dm.model.bodies[0]
    at = {s: (1 if i == j else 0) for s, (i, j) in zip(ship.R, [(i, j) for i in range(3) for j in range(3)])}
    at.update({w: 0 for w in dm.model.speeds})
    A, _ = _linear_symbolic(dm, at)
    k = axis - 1
    omega2 = -A[3 + k, k]  # δθ̈_k = −ω² δθ_k
    T = sp.simplify(2 * sp.pi / sp.sqrt(omega2))
    what = "roll (about $\\mathbf{e}_1$)" if axis == 1 else "pitch (about $\\mathbf{e}_2$)"
    prompt = ("A hull of mass $m$ and principal inertias $J_1, J_2, J_3$ about its centre of mass, pinned at its centre "
              "of mass, carries the small-angle hydrostatic righting moment $(-m g\\,GM_t R_{32},\\; +m g\\,GM_l R_{31},\\; 0)$ "
              "in ship components ($R = R^{(1)}$). Linearise about the upright rest ($R = I$, perturbed as "
              f"$R\\exp(\\delta\\tilde\\theta)$) and give the natural period of small oscillations in {what}.")
    syms = [info(n, n, positive=True) for n in ("m", "J1", "J2", "J3", "g")] + \
        [info("GMt", "GM_t", positive=True, aliases=("GM_t",)), info("GMl", "GM_l", positive=True, aliases=("GM_l",))]
    return Spec(prompt, [Part("T", T, "the period (a scalar)")], syms, {"axis": axis})
