"""URDF robots as :class:`mfm_sym.model.Model` trees: ``Model.from_urdf(path_or_text, floating_base=False)``.

The XML is read by ``urdf_parser_py`` (PyPI: ``urdfdom-py``), the parser of the ROS URDF tools,
maintained with them, which needs only ``lxml``. ``yourdfpy`` was the other candidate; it reads the
same elements but pulls in ``trimesh[easy]`` (a dozen compiled packages for meshes, which the
dynamics never use). This module only turns the parsed links and joints into bodies.

What becomes what
=================

* **Bodies** are links, named after them (non-alphanumerics → ``_``). Links welded by ``fixed``
  joints (and joints listed in ``locked``, held at q = 0) are merged into the link nearest the root:
  masses add, the centre of mass is the mass-weighted mean and the inertias are moved to it
  (parallel axes) and expressed in that link's axes.
* **Body frames**: the axes of body α are the axes of its URDF link frame; its origin is the
  link's centre of mass (the model's convention, Eq. 6). The joint point is the link frame origin,
  so ``cm_offset`` is the link's ``<inertial><origin xyz>`` (after merging).
* **Joints**: ``revolute`` and ``continuous`` → :class:`Revolute`, ``prismatic`` →
  :class:`Prismatic`, each with ``orientation`` R0 = the joint origin's rpy rotation (URDF:
  R0 = Rz(yaw) Ry(pitch) Rx(roll)), ``location`` = the joint origin measured from the parent
  link's centre of mass, and the (normalised) URDF axis. Joint limits, effort, damping and
  friction are not dynamics of the rigid tree and are ignored. Coordinates are named after the
  joints (``shoulder_pan_joint``, speed ``shoulder_pan_joint_dot``); in LaTeX the coordinate of
  body α's joint prints as q_α (its rate as q̇_α).
* **Root**: with ``floating_base=False`` the root link is the inertial frame itself (its origin
  and axes; it does not move, so it is not a body), and the bodies it carries are joined to the
  inertial frame. With ``floating_base=True`` the root link is a :class:`Free` body: R^(1) is the
  rotation of the root link's axes, x^(1) the inertial position of its centre of mass C,
  ẋ^(1) = ẋ_C in inertial components and ω^(1) the angular velocity in root-link components. If
  the root link frame origin is at p with velocity ṗ (inertial), then x^(1) = p + R^(1) c and
  ẋ^(1) = ṗ + R^(1)(ω^(1) × c), c being the root's ``cm_offset`` (``body.cm_offset`` of body 1 in
  the model is zero; the offset is kept in ``model.urdf_root_offset``).
* **Gravity**: ``g`` (default 9.81) along −z of the inertial frame, as ROS and Pinocchio do.
* **Actuators** (``actuated=True``, the default): a motor at every moving joint, ``tau_<joint>``
  (default 0): the τ of ``pin.aba(q, v, τ)`` and of the robot's joint torque commands.

Numbers: ``exact=True`` turns every number into the rational of its decimal text, and an rpy
angle within :data:`ANGLE_SNAP` rad of a multiple of π/12 into that exact multiple (URDFs write
π/2 as 1.5707963267949 or 1.57079632679); other rotations, and the poses and inertias of merged
links, become the rationals of their floats' decimal texts (:func:`mfm_sym.model.compact_constant`:
cos(1/3) or a 40-digit product of decimals would make the symbolic work slow).
``exact=False`` keeps floats. ``symbolic`` names quantities to keep as parameters, with the URDF
values in ``model.default_parameters``: ``"mass"`` (m_<body>), ``"inertia"`` (J_<body>_ij, the
matrix entries about the CM in body axes, zeros kept zero) and ``"com"`` (c_<body>_i).

Refused, with the joint named: ``floating`` or ``planar`` joints inside the tree, ``mimic`` joints
(unless locked), a link with two parent joints (a closed loop), several roots.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp

from ..model import IMPORTERS, Fixed, Free, Model, ModelError, Prismatic, Revolute, compact_constant

__all__ = ["URDFError", "model_from_urdf", "ANGLE_SNAP", "urdf_name"]

#: rpy angles this close to a multiple of π/12 become that multiple exactly (``exact=True``).
ANGLE_SNAP = 1e-9

_SYMBOLIC = ("mass", "inertia", "com")


class URDFError(ModelError):
    """A URDF that cannot be imported: the message names the file and the joint or link."""


def urdf_name(name: str) -> str:
    """A URDF name as an identifier: non-alphanumerics → ``_`` (a leading digit gets ``_``)."""
    out = re.sub(r"[^0-9A-Za-z_]", "_", name)
    return out if out and not out[0].isdigit() else f"_{out}"


@dataclass
class _Group:
    """Links welded together: the link nearest the root and the pose (R, p) of each member in it."""

    link: str
    members: dict[str, tuple[sp.Matrix, sp.Matrix]] = field(default_factory=dict)
    joint: object = None  # the moving URDF joint to the parent group (None at the root)
    parent: "_Group | None" = None
    mass: sp.Expr = sp.S.Zero
    com: sp.Matrix = field(default_factory=lambda: sp.zeros(3, 1))
    inertia: sp.Matrix = field(default_factory=lambda: sp.zeros(3, 3))
    #: (parent link of the joint, its pose (R, p) in the parent group)
    joint_parent_link: tuple | None = None


def _read(source) -> tuple[str, str]:
    """(text, label) of a path or URDF text."""
    if isinstance(source, os.PathLike) or (isinstance(source, str) and not source.lstrip().startswith("<")):
        path = Path(source)
        if not path.is_file():
            raise URDFError(f"{source}: no such URDF file")
        return path.read_text(encoding="utf-8"), str(path)
    if not isinstance(source, str):
        raise URDFError(f"expected a URDF path or URDF text, got {type(source).__name__}")
    return source, "<urdf text>"


def _parse(text: str, label: str):
    try:
        from urdf_parser_py.urdf import URDF
    except ImportError as exc:  # pragma: no cover - a dependency of the package
        raise URDFError("reading URDF needs the urdfdom-py package (pip install urdfdom-py)") from exc
    noise = io.StringIO()
    try:
        with contextlib.redirect_stderr(noise):
            robot = URDF.from_xml_string(text.encode("utf-8") if text.lstrip().startswith("<?xml") else text)
    except Exception as exc:  # the parser raises assorted exceptions for malformed XML
        raise URDFError(f"{label}: not a readable URDF ({type(exc).__name__}: {exc})") from None
    return robot, [ln for ln in noise.getvalue().splitlines() if ln.strip()]


class _Numbers:
    """Numbers as exact rationals (snapping rpy angles near multiples of π/12) or as floats."""

    def __init__(self, exact: bool):
        self.exact = exact

    def num(self, x) -> sp.Expr:
        x = float(x)
        if not math.isfinite(x):
            raise URDFError(f"{x} is not a finite number")
        if self.exact:
            return sp.Rational(repr(x))
        return sp.Integer(int(x)) if x.is_integer() else sp.Float(x)

    def vec(self, v) -> sp.Matrix:
        return sp.Matrix([self.num(c) for c in (v if v is not None else (0, 0, 0))])

    def angle(self, a: float) -> sp.Expr:
        if self.exact:
            k = round(a / (math.pi / 12))
            if abs(a - k * math.pi / 12) <= ANGLE_SNAP:
                return sp.pi * sp.Rational(k, 12)
        return self.num(a)

    def rpy(self, rpy) -> sp.Matrix:
        """R = Rz(yaw) Ry(pitch) Rx(roll) (URDF)."""
        r, p, y = (self.angle(a) for a in (rpy if rpy is not None else (0, 0, 0)))
        if not self.exact:
            r, p, y = (float(v) for v in (r, p, y))
            c, s = math.cos, math.sin
        else:
            c, s = sp.cos, sp.sin
        Rx = sp.Matrix([[1, 0, 0], [0, c(r), -s(r)], [0, s(r), c(r)]])
        Ry = sp.Matrix([[c(p), 0, s(p)], [0, 1, 0], [-s(p), 0, c(p)]])
        Rz = sp.Matrix([[c(y), -s(y), 0], [s(y), c(y), 0], [0, 0, 1]])
        R = Rz * Ry * Rx
        return self.compact(R) if self.exact else R.applyfunc(lambda e: self.num(e))

    def compact(self, A: sp.Matrix) -> sp.Matrix:
        """Entries that keep the algebra fast (:func:`mfm_sym.model.compact_constant`): cos(3/10) or a
        product of merged poses becomes the rational of its float's decimal text."""
        return A.applyfunc(lambda e: compact_constant(e, "URDF number", self.exact))

    def pose(self, origin) -> tuple[sp.Matrix, sp.Matrix]:
        if origin is None:
            return sp.eye(3), sp.zeros(3, 1)
        return self.rpy(origin.rpy), self.vec(origin.xyz)


def _tree(robot, label: str, locked: set[str]):
    """(root link, {parent link: [joints]}) after the checks on joint types, mimics and loops."""
    links = {ln.name for ln in robot.links}
    by_child: dict[str, object] = {}
    children: dict[str, list] = {}
    names = {j.name for j in robot.joints}
    unknown = sorted(set(locked) - names)
    if unknown:
        raise URDFError(f"{label}: locked joints {unknown} are not joints of the URDF")
    for j in robot.joints:
        where = f"{label}: joint {j.name!r}"
        if j.type not in ("revolute", "continuous", "prismatic", "fixed"):
            raise URDFError(f"{where} is of type {j.type!r}; supported are revolute, continuous, prismatic and "
                            "fixed (a floating base is the root link with floating_base=True)")
        if j.mimic is not None and j.type != "fixed" and j.name not in locked:  # a welded mimic never moves
            raise URDFError(f"{where} mimics {j.mimic.joint!r}: mimic joints are not supported "
                            f"(lock it with locked=[{j.name!r}, {j.mimic.joint!r}], or drop it)")
        for ln in (j.parent, j.child):
            if ln not in links:
                raise URDFError(f"{where} names an unknown link {ln!r}")
        if j.child in by_child:
            raise URDFError(f"{where}: link {j.child!r} already has the parent joint {by_child[j.child].name!r} "
                            "(a closed loop, which a tree cannot hold)")
        by_child[j.child] = j
        children.setdefault(j.parent, []).append(j)
    roots = [ln.name for ln in robot.links if ln.name not in by_child]
    if len(roots) != 1:
        raise URDFError(f"{label}: expected one root link, found {roots or 'none (a closed loop)'}")
    return roots[0], children


def _groups(robot, root: str, children, locked: set[str], nums: _Numbers) -> list[_Group]:
    """Welded groups in depth-first order from the root (parents before children)."""
    out: list[_Group] = []
    seen: set[str] = set()

    def visit(group: _Group, link: str, R: sp.Matrix, p: sp.Matrix) -> None:
        if link in seen:
            raise URDFError(f"link {link!r} is reached twice (a closed loop)")
        seen.add(link)
        group.members[link] = (R, p)
        for j in children.get(link, []):
            Rj, pj = nums.pose(j.origin)
            if j.type == "fixed" or j.name in locked:
                visit(group, j.child, nums.compact(R * Rj), nums.compact(p + R * pj))
            else:
                child = _Group(j.child, joint=j, parent=group)
                pending.append((child, link, R, p))

    pending: list = []
    first = _Group(root)
    out.append(first)
    visit(first, root, sp.eye(3), sp.zeros(3, 1))
    # depth-first over the moving joints, in the order the URDF lists them
    stack = list(reversed(pending))
    pending.clear()
    while stack:
        child, plink, Rp, pp = stack.pop()
        child.joint_parent_link = (plink, Rp, pp)
        out.append(child)
        visit(child, child.link, sp.eye(3), sp.zeros(3, 1))
        stack.extend(reversed(pending))
        pending.clear()
    unreached = sorted(set(robot.link_map) - seen)
    if unreached:
        joints = sorted(j.name for j in robot.joints if j.child in unreached)
        raise URDFError(f"links {unreached} are not reached from the root {root!r}: joints {joints} "
                        "form a closed loop")
    return out


def _mass_properties(robot, group: _Group, nums: _Numbers, label: str) -> None:
    """Mass, centre of mass and inertia about it (group axes) of the welded links."""
    parts = []
    for name, (R, p) in group.members.items():
        inertial = robot.link_map[name].inertial
        if inertial is None or inertial.mass is None:
            continue
        m = nums.num(inertial.mass)
        if m < 0:
            raise URDFError(f"{label}: link {name!r} has a negative mass {inertial.mass}")
        Ri, ci = nums.pose(inertial.origin)
        I = inertial.inertia
        J = (sp.Matrix([[nums.num(I.ixx), nums.num(I.ixy), nums.num(I.ixz)],
                        [nums.num(I.ixy), nums.num(I.iyy), nums.num(I.iyz)],
                        [nums.num(I.ixz), nums.num(I.iyz), nums.num(I.izz)]]) if I is not None else sp.zeros(3, 3))
        Rc = nums.compact(R * Ri)
        parts.append((m, nums.compact(p + R * ci), nums.compact(Rc * J * Rc.T)))
    if not parts:
        return
    mass = sum((m for m, _, _ in parts), sp.S.Zero)
    com = (sum((m * c for m, c, _ in parts), sp.zeros(3, 1)) / mass) if mass != 0 else sp.zeros(3, 1)
    J = sp.zeros(3, 3)
    for m, c, Jc in parts:
        d = c - com
        J += Jc + m * ((d.T * d)[0] * sp.eye(3) - d * d.T)
    group.mass, group.com = mass, nums.compact(com)
    group.inertia = nums.compact(J) if nums.exact else J.applyfunc(lambda e: nums.num(e))


def model_from_urdf(source, floating_base: bool = False, *, exact: bool = True, symbolic=(),
                    locked=(), name: str | None = None, gravity: bool = True, actuated: bool = True) -> Model:
    """A :class:`Model` from a URDF path or URDF text (see the module docstring for the conventions).

    ``symbolic``: any of ``"mass"``, ``"inertia"``, ``"com"`` to keep as parameters (URDF values in
    ``model.default_parameters``); ``locked``: joint names held at zero (merged like fixed joints);
    ``gravity``: add g along −z (parameter ``g``, default 9.81); ``actuated``: one actuator per
    moving joint, a torque (revolute) or a force (prismatic) called ``tau_<joint>`` (default 0), so
    that forward dynamics takes τ as ``pin.aba(q, v, τ)`` does (``False``: no actuators).
    """
    text, label = _read(source)
    robot, notes = _parse(text, label)
    symbolic = (symbolic,) if isinstance(symbolic, str) else tuple(symbolic)
    bad = [s for s in symbolic if s not in _SYMBOLIC]
    if bad:
        raise URDFError(f"symbolic: unknown quantities {bad}; choose from {', '.join(_SYMBOLIC)}")
    locked = {locked} if isinstance(locked, str) else set(locked)
    nums = _Numbers(exact)
    root, children = _tree(robot, label, locked)
    groups = _groups(robot, root, children, locked, nums)
    for g in groups:
        _mass_properties(robot, g, nums, label)
    if len(groups) == 1 and not floating_base:
        raise URDFError(f"{label}: no moving joint (every joint is fixed or locked)")

    model = Model(urdf_name(name or robot.name or "robot"), dim=3, exact=exact)
    model.description = f"imported from URDF {Path(label).name if label != '<urdf text>' else 'text'}"
    model.urdf_notes = notes
    defaults: dict[str, float] = {}
    body_of: dict[int, str] = {}
    coms: dict[int, sp.Matrix] = {}
    taken: set[str] = set()

    def unique(raw: str, what: str) -> str:
        n = urdf_name(raw)
        if n in taken:
            raise URDFError(f"{label}: {what} {raw!r} gives the name {n!r}, which is already taken")
        taken.add(n)
        return n

    for k, g in enumerate(groups):
        if k == 0 and not floating_base:
            coms[id(g)] = sp.zeros(3, 1)  # the root link is the inertial frame
            continue
        bname = unique(g.link, "link")
        mass, com, J = g.mass, g.com, g.inertia
        if "mass" in symbolic:
            s = sp.Symbol(f"m_{bname}", real=True)
            defaults[s.name] = float(mass)
            mass = s
        if "inertia" in symbolic:
            Js = sp.zeros(3, 3)
            for i in range(3):
                for j in range(i, 3):
                    if J[i, j] != 0:
                        s = sp.Symbol(f"J_{bname}_{i + 1}{j + 1}", real=True)
                        defaults[s.name] = float(J[i, j])
                        Js[i, j] = Js[j, i] = s
            J = Js
        if "com" in symbolic and not (k == 0 and floating_base):
            cs = sp.zeros(3, 1)
            for i in range(3):
                if com[i] != 0:
                    s = sp.Symbol(f"c_{bname}_{i + 1}", real=True)
                    defaults[s.name] = float(com[i])
                    cs[i] = s
            com = cs
        coms[id(g)] = com
        if k == 0:
            body = model.add_body(bname, mass=mass, inertia=J, joint=Free())
            model.urdf_root_offset = g.com
        else:
            j = g.joint
            plink, Rpl, ppl = g.joint_parent_link
            Rj, pj = nums.pose(j.origin)
            R0 = nums.compact(Rpl * Rj)
            loc = nums.compact(ppl + Rpl * pj - coms[id(g.parent)])
            axis = nums.vec(j.axis if j.axis is not None else (1, 0, 0))
            norm2 = (axis.T * axis)[0]
            if norm2 == 0:
                raise URDFError(f"{label}: joint {j.name!r} has a zero axis")
            if norm2 != 1:
                axis = axis / (sp.sqrt(norm2) if exact else math.sqrt(float(norm2)))
            coord = unique(j.name, "joint")
            jt = Prismatic if j.type == "prismatic" else Revolute
            orientation = None if R0 == sp.eye(3) else R0
            parent = body_of.get(id(g.parent))
            try:
                body = model.add_body(bname, mass=mass, inertia=J, parent=parent, cm_offset=com,
                                      joint=jt(coord, axis=tuple(axis), location=tuple(loc), orientation=orientation))
            except ModelError as exc:
                raise URDFError(f"{label}: link {g.link!r} (joint {j.name!r}): {exc}") from None
        body_of[id(g)] = bname
        if actuated and k > 0:
            tau = f"tau_{body.coordinates[0].name}"
            if tau in taken:
                raise URDFError(f"{label}: the actuator of joint {g.joint.name!r} would be called {tau!r}, "
                                "which is already a name; import with actuated=False and add it by hand")
            taken.add(tau)
            model.latex_names[model.add_actuator(bname, tau)] = f"\\tau_{{{body.index}}}"
            defaults[tau] = 0.0
        a = body.index
        if k > 0:  # printed as q_α, q̇_α: URDF joint names make unreadable subscripts
            model.latex_names[body.coordinates[0]] = f"q_{{{a}}}"
            model.latex_names[body.speeds[0]] = f"\\dot{{q}}_{{{a}}}"
        for s in sp.Matrix([mass]).free_symbols | J.free_symbols | com.free_symbols:
            head, _, rest = s.name.partition(f"_{bname}")
            sub = rest[1:] if rest.startswith("_") else ""
            model.latex_names[s] = f"{head}^{{({a})}}" + (f"_{{{sub}}}" if sub else "")
    if gravity:
        try:
            model.set_gravity("g")
        except ModelError as exc:
            raise URDFError(f"{label}: {exc} (a joint called 'g'; import with gravity=False)") from None
        defaults["g"] = 9.81
    model.default_parameters = defaults
    return model


IMPORTERS["urdf"] = model_from_urdf  # Model.from_urdf
