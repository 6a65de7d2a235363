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


# ch04.pendulum.B, .M_star and .F_star are exercise files: mfm_sym/exercises/builtin/ch04_pendulum_*.toml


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
