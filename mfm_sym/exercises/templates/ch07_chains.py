"""Chapter 7, chains in SE(3): ω^(k), E^(2), ẋ_C and blocks of [B] of serial chains with random
joint axes (Eq. 8, 21-33)."""

from __future__ import annotations

import sympy as sp

from ...kinematics import Kinematics
from ...model import Model, Revolute
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex, vec

_UNIT = {1: (1, 0, 0), 2: (0, 1, 0), 3: (0, 0, 1)}


def chain(axes: list[int], offsets: bool) -> Model:
    """A chain of len(axes) links; joint k turns about e_{axes[k]}; with ``offsets`` each centre of
    mass is at (0, 0, -l_k) from its joint and joint k+1 at (0, 0, -L_k) from joint k."""
    m = Model("chain", dim=3)
    parent = None
    for k, a in enumerate(axes, 1):
        loc = None
        if offsets and k > 1:
            loc = (0, 0, symbol(f"l{k - 1}") - symbol(f"L{k - 1}"))
        m.add_body(f"link{k}", mass=f"m{k}", inertia=(f"J{k}1", f"J{k}2", f"J{k}3"), parent=parent,
                   joint=Revolute(f"theta{k}", axis=_UNIT[a], location=loc),
                   cm_offset=(0, 0, -symbol(f"l{k}")) if offsets else None)
        parent = f"link{k}"
    return m


def _describe(axes: list[int], offsets: bool) -> str:
    joints = ", ".join(f"joint {k} about $\\mathbf{{e}}_{a}$ by $\\theta_{k}$" for k, a in enumerate(axes, 1))
    text = (f"A serial chain of {len(axes)} links hangs from a fixed pivot at the inertial origin: {joints}. Each joint "
            "axis has the same components in the parent's and the child's frame, so "
            "$R^{(k/k-1)} = R_{a_k}(\\theta_k)$.")
    if offsets:
        text += (" The centre of mass $C_k$ of link $k$ is at $(0, 0, -l_k)^T$ from joint $k$ (link $k$'s frame), and "
                 "joint $k+1$ is at $(0, 0, -L_k)^T$ from joint $k$.")
    return text


def _joint_symbols(n: int, speeds: bool = True) -> list:
    out = [info(f"theta{k}", f"θ{k}", aliases=(f"theta_{k}",)) for k in range(1, n + 1)]
    if speeds:
        out += [info(f"theta{k}_dot", f"θ̇{k}", aliases=(f"theta_{k}_dot", f"theta_dot_{k}")) for k in range(1, n + 1)]
    return out


def _axes(d: Draw, n: int) -> list[int]:
    axes = [d.choice([1, 2, 3])]
    while len(axes) < n:
        axes.append(d.choice([a for a in (1, 2, 3) if a != axes[-1]]))
    return axes


@template("ch07.chain.omega3", "Angular velocity of the last link of a 3-link chain",
          "ω^(3) in body components for random joint axes (Eq. 22, 28)")
def omega3(d: Draw) -> Spec:
    axes = _axes(d, 3)
    kin = Kinematics(chain(axes, False))
    w = sp.ImmutableMatrix(sp.simplify(kin.bodies[2].omega))
    prompt = _describe(axes, False) + " Give $\\omega^{(3)}$ in link 3's own components, $\\omega^{(3)} = (R^{(3/2)})^T\\omega^{(2)} + \\omega^{(3/2)}$."
    return Spec(prompt, [Part("omega3", w, "$\\omega^{(3)}$ (3×1)")], _joint_symbols(3), {"axes": axes})


@template("ch07.chain.E2", "Frame connection of the second link", "E^(2) = E^(1)E^(2/1) of a 2-link chain with offsets")
def E2(d: Draw) -> Spec:
    axes = _axes(d, 2)
    kin = Kinematics(chain(axes, True))
    E = sp.ImmutableMatrix(sp.simplify(kin.bodies[1].E))
    prompt = _describe(axes, True) + " Give $E^{(2)}$ (4×4), the frame of link 2 placed at $C_2$ (Eq. 8, 21)."
    syms = _joint_symbols(2, False) + [info(n, n, positive=True) for n in ("l1", "L1", "l2")]
    return Spec(prompt, [Part("E2", E, "$E^{(2)}$ (4×4)", "frame_connection")], syms, {"axes": axes})


@template("ch07.chain.xdot2", "Velocity of the centre of mass of the second link",
          "ẋ_C^(2) in inertial components (Eq. 23)")
def xdot2(d: Draw) -> Spec:
    axes = _axes(d, 2)
    kin = Kinematics(chain(axes, True))
    v = sp.ImmutableMatrix(sp.simplify(kin.bodies[1].xdot))
    prompt = _describe(axes, True) + " Give the velocity $\\dot x_{C_2}$ of $C_2$ in inertial components."
    syms = _joint_symbols(2) + [info(n, n, positive=True) for n in ("l1", "L1", "l2")]
    return Spec(prompt, [Part("xdot2", v, "$\\dot x_{C_2}$ (3×1)")], syms, {"axes": axes})


@template("ch07.chain.B_block", "A block of B of a 3-link chain", "∂ω^(k)/∂θ̇_j of a 3-link chain (Eq. 32-33)")
def B_block(d: Draw) -> Spec:
    axes = _axes(d, 3)
    k = d.choice([2, 3])
    j = d.integer(1, k)
    kin = Kinematics(chain(axes, False))
    rows = kin.body_rows(f"link{k}")
    block = sp.ImmutableMatrix(sp.simplify(kin.B[rows, :][3:, j - 1]))
    prompt = _describe(axes, False) + (
        f" With $\\{{\\dot X\\}} = [B]\\{{\\dot q\\}}$ and $\\{{\\dot q\\}} = (\\dot\\theta_1, \\dot\\theta_2, \\dot\\theta_3)^T$, "
        f"give the block of $[B]$ that maps $\\dot\\theta_{j}$ to $\\omega^{{({k})}}$ (body components): "
        f"$\\partial\\omega^{{({k})}}/\\partial\\dot\\theta_{j}$.")
    return Spec(prompt, [Part("B_block", block, "the 3×1 block")], _joint_symbols(3, False),
                {"axes": axes, "body": k, "joint": j})
