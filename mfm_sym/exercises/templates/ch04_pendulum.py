"""Chapter 4, the planar pendulum: E, Ω, [B], M*, F* and θ̈ of a pendulum whose centre of mass
offset and gravity direction vary (thesis Eq. 6-16, 32, 40, 57, 61 in 2D)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...model import Model, Revolute
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import coordinate_info, tex, vec

_OFFSETS = [("0", "-l"), ("l", "0"), ("0", "l"), ("-l", "0"), ("a", "-l"), ("l", "a")]
_GRAVITY = [((0, -1), "-\\mathbf{e}^I_2"), ((-1, 0), "-\\mathbf{e}^I_1"), ((1, 0), "\\mathbf{e}^I_1")]


def _offset(d: Draw) -> tuple:
    raw = d.choice(_OFFSETS)
    return tuple(-symbol(c[1:]) if c.startswith("-") else (0 if c == "0" else symbol(c)) for c in raw)


def pendulum(offset, gravity=(0, -1), with_gravity: bool = True) -> Model:
    """A pendulum with pivot at the inertial origin and centre of mass at ``offset`` (pendulum frame)."""
    m = Model("pendulum", dim=2)
    m.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=offset)
    if with_gravity:
        m.set_gravity("g", direction=gravity)
    return m


@lru_cache(maxsize=64)
def _derived(offset: tuple, gravity=(0, -1), with_gravity: bool = True):
    """derive() of the pendulum (cached: variants share the few distinct geometries)."""
    return derive(pendulum(offset, gravity, with_gravity))


def _symbols(offset, gravity: bool) -> list:
    names = [info("theta", "the pendulum angle θ"), info("theta_dot", "its rate θ̇")]
    if any(c != 0 for c in offset):
        names.append(info("l", "the length l", positive=True))
    if any(isinstance(c, sp.Expr) and symbol("a") in c.free_symbols for c in offset):
        names.append(info("a", "the sideways offset a", positive=True))
    names.append(info("m", "the mass m", positive=True))
    names.append(info("J", "the moment of inertia J about the centre of mass", positive=True))
    if gravity:
        names.append(info("g", "gravity g", positive=True))
    return names


def _setting(offset, gravity_tex: str | None) -> str:
    text = (
        "A rigid pendulum (body 1) turns about a pivot at the inertial origin; its frame is "
        "$\\mathbf{e}^{(1)} = \\mathbf{e}^I R(\\theta)$ with $R(\\theta)$ the planar rotation by $\\theta$. "
        f"Its centre of mass $C$ sits at $s = {vec(*offset)}$ in $\\mathbf{{e}}^{{(1)}}$ components, measured "
        "from the pivot. Its mass is $m$ and its moment of inertia about $C$ is $J$."
    )
    if gravity_tex:
        text += f" Gravity $g$ acts along ${gravity_tex}$."
    return text


@template("ch04.pendulum.B", "The B matrix of a pendulum", "[B] of a pendulum with a random centre-of-mass offset")
def pendulum_B(d: Draw) -> Spec:
    offset = _offset(d)
    dm = _derived(offset, with_gravity=False)
    prompt = _setting(offset, None) + (
        "\n\nWith $\\{\\dot X\\} = (\\dot x_{C,1},\\ \\dot x_{C,2},\\ \\omega)^T$ (inertial components of the "
        "velocity of $C$, then the angular velocity) and $\\{\\dot q\\} = \\dot\\theta$, "
        "$\\{\\dot X\\} = [B]\\{\\dot q\\}$ (Eq. 32)."
    )
    return Spec(prompt, [Part("B", sp.ImmutableMatrix(dm.B), "the 3×1 matrix $[B]$")],
                [s for s in _symbols(offset, False) if s.name not in ("theta_dot", "m", "J")],
                {"offset": [str(c) for c in offset]})


@template("ch04.pendulum.M_star", "The reduced mass of a pendulum", "M* = BᵀMB of a pendulum with a random offset")
def pendulum_M_star(d: Draw) -> Spec:
    offset = _offset(d)
    dm = _derived(offset, with_gravity=False)
    prompt = _setting(offset, None) + "\n\nThe mass matrix is $[M] = \\mathrm{diag}(m, m, J)$ (Eq. 40)."
    syms = [s for s in _symbols(offset, False) if s.name not in ("theta_dot",)]
    return Spec(prompt, [Part("M_star", sp.trigsimp(dm.M_star[0, 0]), "the $1\\times 1$ reduced mass $[M^*] = [B]^T[M][B]$ (Eq. 61), as a scalar")],
                syms, {"offset": [str(c) for c in offset]})


@template("ch04.pendulum.F_star", "The generalized force of gravity on a pendulum",
          "F* = BᵀQ of a pendulum, gravity along a random axis")
def pendulum_F_star(d: Draw) -> Spec:
    offset = _offset(d)
    direction, gtex = d.choice(_GRAVITY)
    dm = _derived(offset, direction)
    prompt = _setting(offset, gtex) + (
        "\n\nThe applied loads are $\\{Q\\} = (F_1,\\ F_2,\\ M)^T$: the weight in inertial components and no moment "
        "about $C$ (Eq. 54)."
    )
    syms = [s for s in _symbols(offset, True) if s.name not in ("theta_dot", "J")]
    return Spec(prompt, [Part("F_star", dm.F_star[0, 0], "the generalized force $\\{F^*\\} = [B]^T\\{Q\\}$ (Eq. 57), a scalar")],
                syms, {"offset": [str(c) for c in offset], "gravity": list(direction)})


@template("ch04.pendulum.theta_ddot", "The equation of motion of a pendulum",
          "θ̈ from M* θ̈ + N* θ̇ = F* for a random offset and gravity direction")
def pendulum_theta_ddot(d: Draw) -> Spec:
    offset = _offset(d)
    direction, gtex = d.choice(_GRAVITY)
    dm = _derived(offset, direction)
    Ms, rhs, _ = dm.free_equations()
    theta_ddot = sp.simplify(rhs[0] / Ms[0, 0])
    prompt = _setting(offset, gtex) + "\n\nSolve $[M^*]\\ddot\\theta + [N^*]\\dot\\theta = \\{F^*\\}$ (Eq. 61) for $\\ddot\\theta$."
    return Spec(prompt, [Part("theta_ddot", theta_ddot, "$\\ddot\\theta$ as a function of $\\theta$ and the parameters")],
                _symbols(offset, True), {"offset": [str(c) for c in offset], "gravity": list(direction)})


@lru_cache(maxsize=64)
def _step_parts(offset: tuple, direction: tuple) -> tuple:
    dm = _derived(offset, direction)
    bk = dm.kinematics.bodies[0]
    return (
        Part("E", sp.ImmutableMatrix(bk.E), "the $3\\times 3$ frame connection matrix $E^{(1)}$", "frame_connection"),
        Part("Omega", sp.ImmutableMatrix(sp.simplify(bk.Omega)),
             "$\\Omega^{(1)} = (E^{(1)})^{-1}\\dot E^{(1)}$ ($3\\times 3$, Eq. 11)", "omega_matrix"),
        Part("B", sp.ImmutableMatrix(dm.B), "$[B]$ ($3\\times 1$) with $\\{\\dot X\\} = (\\dot x_{C,1}, \\dot x_{C,2}, \\omega)^T$"),
        Part("M_star", sp.trigsimp(dm.M_star[0, 0]), "$[M^*] = [B]^T[M][B]$ (a scalar)"),
        Part("F_star", dm.F_star[0, 0], "$\\{F^*\\} = [B]^T\\{Q\\}$ (a scalar)"),
    )


@template("ch04.pendulum.steps", "A pendulum, step by step",
          "E, Ω, [B], M* and F* of a pendulum (partial credit per step)")
def pendulum_steps(d: Draw) -> Spec:
    offset = _offset(d)
    direction, gtex = d.choice(_GRAVITY)
    parts = list(_step_parts(offset, tuple(direction)))
    prompt = _setting(offset, gtex) + (
        "\n\nWork through the Moving Frame Method one step at a time. Put the frame of body 1 at its centre of mass: "
        "$E^{(1)} = \\begin{bmatrix} R & x_C \\\\ 0^T & 1 \\end{bmatrix}$ (Eq. 6)."
    )
    return Spec(prompt, parts, _symbols(offset, True), {"offset": [str(c) for c in offset], "gravity": list(direction)})


@lru_cache(maxsize=64)
def _derived_sprung(offset: tuple, direction: tuple):
    """derive() of the pendulum with a torsional spring at the pivot, its moment −kθ in {Q}."""
    m = pendulum(offset, direction)
    m.add_moment("bob", -symbol("k") * m.symbol("theta"))
    return derive(m)


@template("ch04.pendulum.spring_in_Q", "A spring at the pivot: in U or in {Q}, once",
          "θ̈ of a pendulum with a torsional spring, the spring's moment in {Q} (not also in U)")
def pendulum_spring_in_Q(d: Draw) -> Spec:
    offset = _offset(d)
    direction, gtex = d.choice(_GRAVITY)
    dm = _derived_sprung(offset, tuple(direction))
    Ms, rhs, _ = dm.free_equations()
    prompt = _setting(offset, gtex) + (
        " A torsional spring of stiffness $k$ between the ground and the pendulum holds it towards "
        "$\\theta = 0$. Put the spring's moment $-k\\theta$ into $\\{Q\\}$ together with the weight (so that "
        "neither load appears in $U$: each load goes into $U$ or into $\\{Q\\}$, never both) and solve "
        "$[M^*]\\ddot\\theta + [N^*]\\dot\\theta = \\{F^*\\}$ (Eq. 61) for $\\ddot\\theta$."
    )
    return Spec(prompt, [Part("theta_ddot", sp.simplify(rhs[0] / Ms[0, 0]),
                              "$\\ddot\\theta$ as a function of $\\theta$ and the parameters")],
                [*_symbols(offset, True), info("k", "the spring stiffness k", positive=True)],
                {"offset": [str(c) for c in offset], "gravity": list(direction)})
