"""Chapter 4, the planar pendulum. Its exercises ch04.pendulum.B, .M_star, .F_star, .theta_ddot and
.steps are exercise files, ``mfm_sym/exercises/builtin/ch04_pendulum_*.toml`` (the format of
:mod:`mfm_sym.exercises.authoring`), with the same variants, keys and names as the Python
templates they replaced; ch04.pendulum.spring_in_Q (a spring's moment in {Q}, not also in U) is
still a template here (thesis Eq. 54, 57, 61 in 2D)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...model import Model, Revolute
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import vec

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
