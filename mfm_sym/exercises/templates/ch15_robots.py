"""Chapter 15, robots from URDF: the joint frame connection E^(α/p) of a joint with an rpy origin,
a block of [B] and an entry of [M*] of a small URDF arm, and the body a locked joint leaves
(Eq. 7-8, 21-33, 61). Each variant writes its arm as URDF text; the keys come from
``Model.from_urdf`` and the derivation."""

from __future__ import annotations

import math
from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...kinematics import Kinematics
from ...model import Model
from ..bank import Draw, Part, Spec, info, template

#: unit joint axes (with signs) a variant may draw
_AXES = ((1, 0, 0), (0, 1, 0), (0, 0, 1), (-1, 0, 0), (0, -1, 0), (0, 0, -1))
#: rpy origins (roll, pitch, yaw) in multiples of π/2
_RPY = ((1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1), (1, 0, 1), (0, 1, 1))


def _num(x) -> str:
    """A number as the URDF writes it (π/2 as 1.5707963267949, like exported files)."""
    return f"{float(x):.15g}"


def _vec(v) -> str:
    return " ".join(_num(c) for c in v)


def urdf_arm(links: list[dict], joints: list[dict], name: str = "arm") -> str:
    """URDF text of a serial arm on a fixed ``base`` link.

    ``links``: dicts with ``name``, ``mass``, ``com`` (xyz of the centre of mass in the link frame)
    and ``inertia`` (ixx, iyy, izz about it, in link axes); ``joints``: dicts with ``name``,
    ``parent``, ``child``, ``xyz``, ``rpy`` (radians), ``axis`` and optionally ``type``.
    """
    lines = [f'<robot name="{name}">', '  <link name="base"/>']
    for ln in links:
        ixx, iyy, izz = ln["inertia"]
        lines += [f'  <link name="{ln["name"]}">', '    <inertial>',
                  f'      <origin xyz="{_vec(ln["com"])}"/>', f'      <mass value="{_num(ln["mass"])}"/>',
                  f'      <inertia ixx="{_num(ixx)}" iyy="{_num(iyy)}" izz="{_num(izz)}"',
                  '               ixy="0" ixz="0" iyz="0"/>', '    </inertial>', '  </link>']
    for j in joints:
        lines += [f'  <joint name="{j["name"]}" type="{j.get("type", "revolute")}">',
                  f'    <parent link="{j["parent"]}"/>', f'    <child link="{j["child"]}"/>',
                  f'    <origin xyz="{_vec(j["xyz"])}"', f'            rpy="{_vec(j["rpy"])}"/>',
                  f'    <axis xyz="{_vec(j["axis"])}"/>',
                  '    <limit lower="-3.14" upper="3.14"', '           effort="100" velocity="3"/>', '  </joint>']
    lines.append("</robot>")
    return "\n".join(lines)


def _rpy(d: Draw) -> tuple:
    return tuple(k * math.pi / 2 for k in d.choice(_RPY))


def _rpy_tex(rpy) -> str:
    def one(a):
        k = round(a / (math.pi / 2))
        return {0: "0", 1: "\\pi/2", -1: "-\\pi/2", 2: "\\pi"}[k]
    return "(" + ",\\ ".join(one(a) for a in rpy) + ")"


def _link(d: Draw, k: int, along: int) -> dict:
    """Link k: mass, inertia and a centre of mass on the link-frame axis ``along`` (0, 1 or 2)."""
    com = [0, 0, 0]
    com[along] = d.decimal(0.1, 0.4, 2)
    return {"name": f"link{k}", "mass": d.decimal(0.5, 3.0, 1), "com": com,
            "inertia": tuple(d.decimal(0.05, 0.1, 2) for _ in range(3))}  # any two sum to at least the third


def draw_arm(d: Draw, n: int, rotated_joints=(2,)) -> str:
    """URDF text of an n-link arm with drawn masses, lengths, centres of mass and axes; the joints
    in ``rotated_joints`` get a drawn rpy origin."""
    links, joints = [], []
    for k in range(1, n + 1):
        along = d.choice([0, 1, 2])
        links.append(_link(d, k, along))
        if k == 1:
            xyz = (0, 0, d.decimal(0.1, 0.5, 2))
        else:
            xyz = [0, 0, 0]
            xyz[along_prev] = d.decimal(0.3, 0.8, 2)
        joints.append({"name": f"q{k}", "parent": "base" if k == 1 else f"link{k - 1}", "child": f"link{k}",
                       "xyz": tuple(xyz), "rpy": _rpy(d) if k in rotated_joints else (0, 0, 0),
                       "axis": d.choice(_AXES)})
        along_prev = along
    return urdf_arm(links, joints)


def _perpendicular(d: Draw, axis) -> int:
    """A coordinate direction (0, 1 or 2) perpendicular to the unit ``axis``."""
    return d.choice([i for i in range(3) if axis[i] == 0])


def draw_parallel_arm(d: Draw) -> str:
    """URDF text of a two-link arm whose joint axes stay parallel (a double pendulum in space): joint
    2 has a drawn rpy origin and the URDF axis that R0 turns into joint 1's axis; both centres of mass
    and joint 2 lie off the axes."""
    a1 = d.choice(_AXES)
    along1 = _perpendicular(d, a1)
    rpy = _rpy(d)
    R0 = sp.Matrix(sp.ImmutableMatrix(_rpy_matrix(rpy)))
    a2 = tuple(int(c) for c in R0.T * sp.Matrix(a1))
    along2 = _perpendicular(d, a2)
    xyz = [0, 0, 0]
    xyz[along1] = d.decimal(0.4, 0.8, 2)
    links = [_link(d, 1, along1), _link(d, 2, along2)]
    joints = [{"name": "q1", "parent": "base", "child": "link1", "xyz": (0, 0, d.decimal(0.1, 0.5, 2)),
               "rpy": (0, 0, 0), "axis": a1},
              {"name": "q2", "parent": "link1", "child": "link2", "xyz": tuple(xyz), "rpy": rpy, "axis": a2}]
    return urdf_arm(links, joints)


def _rpy_matrix(rpy) -> sp.Matrix:
    """R0 = Rz(yaw) Ry(pitch) Rx(roll) of multiples of π/2, exactly."""
    r, p, y = (sp.pi * round(a / (math.pi / 2)) / 2 for a in rpy)
    return sp.rot_axis3(-y) * sp.rot_axis2(-p) * sp.rot_axis1(-r)


@lru_cache(maxsize=64)
def arm_model(urdf: str, locked: tuple = ()) -> Model:
    """The arm of ``urdf`` as ``Model.from_urdf`` reads it (exact numbers, no gravity)."""
    return Model.from_urdf(urdf, locked=list(locked), gravity=False)


@lru_cache(maxsize=32)
def arm_derived(urdf: str):
    return derive(arm_model(urdf))


def _listing(urdf: str) -> str:
    return "```xml\n" + urdf + "\n```"


_CONVENTIONS = (
    "As `Model.from_urdf` reads it (chapter 15): body $\\alpha$ is URDF link $\\alpha$, its axes are the link "
    "frame's axes and its origin is the link's centre of mass $C^{(\\alpha)}$; the base is the inertial frame. "
    "A joint's origin gives $R_0 = R_z(\\text{yaw})R_y(\\text{pitch})R_x(\\text{roll})$ and $l$, the joint point "
    "measured from the parent's centre of mass in the parent's axes; $c$ is the child's centre of mass from the "
    "joint point (the link's `inertial` origin). The joint angle of joint `qk` is $q_k$ and "
    "$R^{(\\alpha/p)} = R_0\\,\\mathrm{Rot}(a, q_\\alpha)$ with $a$ the URDF axis. The file writes $\\pi/2$ as "
    "1.5707963267949."
)


def _coordinates(n: int, speeds: bool = False) -> list:
    out = [info(f"q{k}", f"the joint angle q{k}", aliases=(f"q_{k}",)) for k in range(1, n + 1)]
    if speeds:
        out += [info(f"q{k}_dot", f"its rate q̇{k}", aliases=(f"q_{k}_dot", f"q_dot_{k}")) for k in range(1, n + 1)]
    return out


@template("ch15.urdf.joint_frame", "The frame connection of a URDF joint with an rpy origin",
          "E^(2/1) of a URDF joint: R0 from the rpy, the axis, l from the parent's centre of mass (Eq. 7)")
def joint_frame(d: Draw) -> Spec:
    urdf = draw_arm(d, 2)
    kin = Kinematics(arm_model(urdf))
    E = sp.ImmutableMatrix(sp.simplify(kin.bodies[1].E_rel))
    rpy = [float(x) for x in _rpy_origin(urdf, "q2")]
    prompt = (f"A two-link arm is given by this URDF:\n\n{_listing(urdf)}\n\n{_CONVENTIONS}\n\n"
              f"The origin of joint `q2` has rpy ${_rpy_tex(rpy)}$. Give the relative frame connection $E^{{(2/1)}}$ "
              "(4×4), which maps link 2's frame at $C^{(2)}$ to link 1's frame at $C^{(1)}$: "
              "$E^{(2/1)} = \\begin{bmatrix} R_0\\,\\mathrm{Rot}(a, q_2) & l + R_0\\,\\mathrm{Rot}(a, q_2)\\,c \\\\ "
              "0^T & 1\\end{bmatrix}$ (Eq. 7).")
    return Spec(prompt, [Part("E21", E, "$E^{(2/1)}$ (4×4)", "frame_connection")], _coordinates(2),
                {"urdf": urdf})


def _rpy_origin(urdf: str, joint: str) -> list[float]:
    import re

    block = urdf.split(f'<joint name="{joint}"', 1)[1]
    return [float(x) for x in re.search(r'rpy="([^"]*)"', block).group(1).split()]


@template("ch15.urdf.B_block", "A block of B of a three-link URDF arm",
          "∂(ẋ^(k), ω^(k))/∂q̇_j of a three-link URDF arm with an rpy origin (Eq. 32-33)")
def B_block(d: Draw) -> Spec:
    urdf = draw_arm(d, 3, rotated_joints=(d.choice([2, 3]),))
    k = d.choice([2, 3])
    j = d.integer(1, k)
    kin = Kinematics(arm_model(urdf))
    rows = kin.body_rows(f"link{k}")
    block = sp.ImmutableMatrix(sp.trigsimp(kin.B[rows, j - 1]))
    prompt = (f"A three-link arm is given by this URDF:\n\n{_listing(urdf)}\n\n{_CONVENTIONS}\n\n"
              f"With $\\{{\\dot X\\}} = [B]\\{{\\dot q\\}}$, $\\{{\\dot X\\}} = (\\dot x^{{(1)}}, \\omega^{{(1)}}, "
              f"\\dot x^{{(2)}}, \\omega^{{(2)}}, \\dot x^{{(3)}}, \\omega^{{(3)}})^T$ ($\\dot x^{{(\\alpha)}}$ the "
              "velocity of $C^{(\\alpha)}$ in inertial (base) components, $\\omega^{(\\alpha)}$ in body components) and "
              "$\\{\\dot q\\} = (\\dot q_1, \\dot q_2, \\dot q_3)^T$ (Eq. 32-33), give the 6×1 block of $[B]$ in the rows "
              f"of body {k} and the column of $\\dot q_{j}$: $\\partial(\\dot x^{{({k})}}, \\omega^{{({k})}})/"
              f"\\partial\\dot q_{j}$.")
    return Spec(prompt, [Part("B_block", block, f"the 6×1 block (first $\\dot x^{{({k})}}$, then $\\omega^{{({k})}}$)")],
                _coordinates(3), {"urdf": urdf, "body": k, "joint": j})


@template("ch15.urdf.M_star_entry", "An entry of the mass matrix of a two-link URDF arm",
          "M*_ij = (BᵀMB)_ij of a two-link URDF arm (Eq. 61)")
def M_star_entry(d: Draw) -> Spec:
    urdf = draw_parallel_arm(d)
    i, j = d.choice([(1, 1), (1, 2), (2, 2)])
    dm = arm_derived(urdf)
    entry = sp.trigsimp(dm.M_star[i - 1, j - 1])
    prompt = (f"A two-link arm is given by this URDF:\n\n{_listing(urdf)}\n\n{_CONVENTIONS}\n\n"
              "The body mass matrix is $[M] = \\mathrm{diag}(m^{(1)}\\mathbf{1}, J^{(1)}, m^{(2)}\\mathbf{1}, J^{(2)})$ "
              "with $J^{(\\alpha)}$ the link's inertia about its centre of mass in link axes (Eq. 40). Give the entry "
              f"$M^*_{{{i}{j}}}$ of $[M^*] = [B]^T[M][B]$ (Eq. 61) with $\\{{\\dot q\\}} = (\\dot q_1, \\dot q_2)^T$, "
              "in SI units (kg m²).")
    return Spec(prompt, [Part("M_star", entry, f"$M^*_{{{i}{j}}}$ as a function of the joint angles")],
                _coordinates(2), {"urdf": urdf, "entry": [i, j]})


@template("ch15.urdf.locked_joint", "A locked joint: two links become one body",
          "the merged centre of mass, inertia (parallel axes) and M* when joint q2 of a URDF arm is locked")
def locked_joint(d: Draw) -> Spec:
    urdf = draw_arm(d, 2)
    model = arm_model(urdf, ("q2",))
    (body,) = model.bodies
    com = sp.ImmutableMatrix(body.cm_offset)
    J = sp.ImmutableMatrix(body.inertia)
    dm = derive(model)
    prompt = (f"A two-link arm is given by this URDF:\n\n{_listing(urdf)}\n\n{_CONVENTIONS}\n\n"
              "Joint `q2` is locked at $q_2 = 0$ (`Model.from_urdf(urdf, locked=[\"q2\"])`): links 1 and 2 become one "
              "rigid body turning about joint `q1`. Its mass is $m^{(1)} + m^{(2)}$; its frame has link 1's axes and "
              "sits at the merged centre of mass.")
    parts = [Part("c", com, "the merged centre of mass from the joint point of `q1`, in link 1's axes (3×1, metres)"),
             Part("J", J, "the merged inertia about the merged centre of mass in link 1's axes (3×3, kg m², "
                  "parallel axes)", "spd"),
             Part("M_star", sp.simplify(dm.M_star[0, 0]), "the 1×1 $[M^*]$ of the remaining one-joint arm, as a number "
                  "(kg m²)")]
    return Spec(prompt, parts, [], {"urdf": urdf})
