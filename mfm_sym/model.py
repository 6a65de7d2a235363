"""Model description: bodies connected in a tree by joints, with loads and prescribed motions.

A model is written in a few lines and validated as it is written; every error names the body
or joint at fault.

>>> from mfm_sym.model import Model, Revolute
>>> pend = Model("pendulum", dim=2)
>>> bob = pend.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(0, "-l"))
>>> pend.set_gravity("g")
>>> [str(s) for s in pend.speeds]
['theta_dot']

Conventions (thesis section 3):

* bodies are numbered α = 1, 2, … in the order they are added; a parent is added before its
  children, so the numbering runs from the root outwards;
* a joint sits at ``location`` in the parent's frame (components in e^(parent), measured from
  the parent's centre of mass C^(parent); for a root body, in the inertial frame), and the
  child's centre of mass is at ``cm_offset`` in the child's frame measured from the joint;
  thus s^(α/parent) = location + R^(α/parent) cm_offset (Eq. 17, 24 with zero offset);
* essential velocities: ẋ^(α) in inertial components and ω^(α) in body components for a free
  base, ω^(α) for a spherical root, the joint rate for a revolute or prismatic joint.
"""

from __future__ import annotations

import string
from dataclasses import dataclass, field
from typing import Iterable, Sequence

import sympy as sp

from .lie.symbolic import unit_axis

__all__ = [
    "Model",
    "Body",
    "Revolute",
    "Prismatic",
    "Free",
    "Spherical",
    "Fixed",
    "Prescription",
    "ModelError",
    "t",
]

#: The time symbol shared by all models.
t = sp.Symbol("t", real=True)


class ModelError(ValueError):
    """A malformed model: the message names the body or joint and what is wrong."""


def _as_expr(value, where: str) -> sp.Expr:
    """A number, a sympy expression, or a *name* (str) turned into a real symbol.

    Strings are taken as symbol names only (never parsed as expressions).
    """
    if isinstance(value, str):
        name = value.strip()
        sign = 1
        if name.startswith("-"):
            sign, name = -1, name[1:].strip()
        if not name or not (name[0].isalpha() or name[0] == "_") or not all(
            c in string.ascii_letters + string.digits + "_" for c in name
        ):
            raise ModelError(f"{where}: {value!r} is not a symbol name (use a sympy expression for formulas)")
        return sign * sp.Symbol(name, real=True)
    try:
        expr = sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise ModelError(f"{where}: {value!r} is not a number or a sympy expression") from exc
    if not isinstance(expr, sp.Expr):
        raise ModelError(f"{where}: {value!r} is not a scalar expression")
    return expr


def _as_vector(value, n: int, where: str) -> sp.Matrix:
    if isinstance(value, sp.MatrixBase):
        items = list(value)
    else:
        try:
            items = list(value)
        except TypeError as exc:
            raise ModelError(f"{where}: expected {n} components, got {value!r}") from exc
    if len(items) != n:
        raise ModelError(f"{where}: expected {n} components, got {len(items)}")
    return sp.Matrix([_as_expr(v, where) for v in items])


# --------------------------------------------------------------------------------------- joints


@dataclass(frozen=True)
class Revolute:
    """Rotation by ``coordinate`` about a unit ``axis`` (child and parent components agree).

    In 2D the axis is the out-of-plane e3 and may be omitted.
    """

    coordinate: str
    axis: Sequence = (0, 0, 1)
    location: Sequence | None = None


@dataclass(frozen=True)
class Prismatic:
    """Translation by ``coordinate`` along a unit ``axis`` given in the parent frame."""

    coordinate: str
    axis: Sequence = (1, 0, 0)
    location: Sequence | None = None


@dataclass(frozen=True)
class Free:
    """Six-DOF free base (three in 2D): position x^(α) and rotation R^(α) held as a matrix.

    Essential velocities: ẋ^(α) (inertial components) then ω^(α) (body components).
    Only for a root body.
    """

    location: Sequence | None = None


@dataclass(frozen=True)
class Spherical:
    """Ball joint at ``location``: R^(α) held as a matrix, ω^(α) (body components) essential.

    Only for a root body in 3D (a heavy top about a fixed point, a ship turning about its CM).
    """

    location: Sequence | None = None


@dataclass(frozen=True)
class Fixed:
    """A weld: the child does not move relative to its parent (constant ``rotation``)."""

    location: Sequence | None = None
    rotation: Sequence | None = None


Joint = Revolute | Prismatic | Free | Spherical | Fixed


@dataclass
class Prescription:
    """A coordinate prescribed as a function of time: angle q(t), rate q̇(t), acceleration q̈(t)."""

    coordinate: sp.Symbol
    angle: sp.Expr
    rate: sp.Expr
    acceleration: sp.Expr


# --------------------------------------------------------------------------------------- bodies


@dataclass
class Body:
    """One rigid body α of the tree, with its joint to the parent (``None``: the inertial frame)."""

    name: str
    index: int
    parent: str | None
    joint: Joint
    mass: sp.Expr
    inertia: sp.Matrix
    location: sp.Matrix
    cm_offset: sp.Matrix
    axis: sp.Matrix | None = None
    #: configuration symbols of the joint (angle, or position and rotation entries)
    coordinates: list[sp.Symbol] = field(default_factory=list)
    #: essential-velocity symbols of the joint
    speeds: list[sp.Symbol] = field(default_factory=list)
    #: rotation-matrix symbols R^(α)_ij for a free or spherical root
    R: sp.Matrix | None = None
    #: position symbols x^(α)_i for a free root
    x: sp.Matrix | None = None
    fixed_rotation: sp.Matrix | None = None

    @property
    def label(self) -> str:
        """The superscript of the thesis: ``(α)``."""
        return f"({self.index})"


@dataclass
class Load:
    """A force (inertial components, at ``point`` in body components) or a moment (body components)."""

    body: str
    kind: str  # "force" | "moment"
    vector: sp.Matrix
    point: sp.Matrix | None = None
    name: str = ""


@dataclass
class Actuator:
    """A motor at the joint of ``body``: +τ on the child, −τ on the parent (Eq. 54)."""

    body: str
    symbol: sp.Expr


# --------------------------------------------------------------------------------------- model


class Model:
    """A tree of rigid bodies for the Moving Frame Method, in 2D (``dim=2``) or 3D (``dim=3``)."""

    def __init__(self, name: str, dim: int = 3):
        if dim not in (2, 3):
            raise ModelError(f"model {name!r}: dim must be 2 or 3, got {dim!r}")
        self.name = name
        self.dim = dim
        self.bodies: list[Body] = []
        self.gravity: sp.Matrix | None = None
        self.loads: list[Load] = []
        self.actuators: list[Actuator] = []
        self.prescriptions: dict[sp.Symbol, Prescription] = {}
        self.description = ""
        #: LaTeX names for symbols, used by the printers (x1_2 → x^{(1)}_{2} and so on)
        self.latex_names: dict[sp.Symbol, str] = {}

    # ------------------------------------------------------------------ sizes and look-ups
    @property
    def rot_dim(self) -> int:
        """Components of an angular velocity: 1 in 2D, 3 in 3D."""
        return 1 if self.dim == 2 else 3

    def body(self, name: str) -> Body:
        """The body called ``name``; ``ModelError`` if there is none."""
        for b in self.bodies:
            if b.name == name:
                return b
        known = ", ".join(b.name for b in self.bodies) or "none yet"
        raise ModelError(f"model {self.name!r}: no body named {name!r} (bodies: {known})")

    @property
    def coordinates(self) -> list[sp.Symbol]:
        """All configuration symbols, body by body (free base: x, then R row-major)."""
        return [c for b in self.bodies for c in b.coordinates]

    @property
    def speeds(self) -> list[sp.Symbol]:
        """All essential velocities {q̇} in the model's order (Eq. 31)."""
        return [u for b in self.bodies for u in b.speeds]

    def symbol(self, name: str) -> sp.Symbol:
        """The coordinate, speed or parameter symbol called ``name``."""
        for s in self.coordinates + self.speeds:
            if s.name == name:
                return s
        return sp.Symbol(name, real=True)

    def speed_of(self, coordinate: str | sp.Symbol) -> sp.Symbol:
        """The essential velocity of a joint coordinate (φ → φ̇)."""
        name = coordinate if isinstance(coordinate, str) else coordinate.name
        for b in self.bodies:
            if b.joint.__class__ in (Revolute, Prismatic) and b.coordinates[0].name == name:
                return b.speeds[0]
        raise ModelError(f"model {self.name!r}: no joint coordinate named {name!r}")

    # ------------------------------------------------------------------ building
    def add_body(
        self,
        name: str,
        *,
        mass,
        inertia,
        joint: Joint,
        parent: str | None = None,
        cm_offset: Sequence | None = None,
    ) -> Body:
        """Add body α (numbered in order) joined to ``parent`` (``None``: the inertial frame).

        ``inertia`` is the inertia about the centre of mass in body axes: a 3×3 matrix, or three
        principal moments (3D); a scalar (2D). Strings are symbol names.
        """
        where = f"body {name!r}"
        if not isinstance(name, str) or not name.isidentifier():
            raise ModelError(f"{where}: a body name must be an identifier")
        if any(b.name == name for b in self.bodies):
            raise ModelError(f"{where}: duplicate body name")
        if parent is not None:
            if parent == name:
                raise ModelError(f"{where}: a body cannot be its own parent (a cycle in the tree)")
            if not any(b.name == parent for b in self.bodies):
                raise ModelError(
                    f"{where}: unknown parent {parent!r} (add the parent first; "
                    f"bodies so far: {', '.join(b.name for b in self.bodies) or 'none'})"
                )
        if not isinstance(joint, (Revolute, Prismatic, Free, Spherical, Fixed)):
            raise ModelError(f"{where}: {joint!r} is not a joint (Revolute, Prismatic, Free, Spherical, Fixed)")
        d = self.dim
        index = len(self.bodies) + 1
        m = _as_expr(mass, f"{where}, mass")
        if m.is_number and float(m) < 0:
            raise ModelError(f"{where}: negative mass {m}")
        J = self._inertia(inertia, where)
        loc = _as_vector(joint.location if joint.location is not None else (0,) * d, d, f"{where}, joint location")
        off = _as_vector(cm_offset if cm_offset is not None else (0,) * d, d, f"{where}, cm_offset")
        body = Body(name, index, parent, joint, m, J, loc, off)
        self._make_joint_symbols(body, where)
        self.bodies.append(body)
        return body

    def _inertia(self, inertia, where: str) -> sp.Matrix:
        r = self.rot_dim
        if r == 1:
            if isinstance(inertia, (list, tuple, sp.MatrixBase)):
                items = list(inertia)
                if len(items) != 1:
                    raise ModelError(f"{where}: in 2D the inertia is one number, got {len(items)}")
                inertia = items[0]
            J = sp.Matrix([[_as_expr(inertia, f"{where}, inertia")]])
        else:
            if isinstance(inertia, sp.MatrixBase) or (
                isinstance(inertia, (list, tuple)) and len(inertia) == 3 and isinstance(inertia[0], (list, tuple))
            ):
                rows = [list(row) for row in (inertia.tolist() if isinstance(inertia, sp.MatrixBase) else inertia)]
                if len(rows) != 3 or any(len(row) != 3 for row in rows):
                    raise ModelError(f"{where}: inertia must be 3x3")
                J = sp.Matrix([[_as_expr(v, f"{where}, inertia") for v in row] for row in rows])
            elif isinstance(inertia, (list, tuple)) and len(inertia) == 3:
                J = sp.diag(*[_as_expr(v, f"{where}, inertia") for v in inertia])
            else:
                raise ModelError(f"{where}: inertia must be a 3x3 matrix or three principal moments")
        if J != J.T:
            raise ModelError(f"{where}: inertia matrix is not symmetric: {J.tolist()}")
        if all(v.is_number for v in J):
            import mpmath  # sympy's own dependency, so the check also runs where numpy does not

            Jn = mpmath.matrix([[float(v) for v in row] for row in J.tolist()])
            eig = sorted(float(e) for e in mpmath.eigsy(Jn, eigvals_only=True))
            scale = max(1.0, max(abs(e) for e in eig))
            if eig[0] < -1e-12 * scale:
                raise ModelError(
                    f"{where}: inertia is not positive definite (eigenvalues {[round(e, 12) for e in eig]})"
                )
            if r == 3 and eig[-1] > 0:
                a, b, c = eig
                if a + b < c * (1 - 1e-9):
                    raise ModelError(
                        f"{where}: principal moments {[a, b, c]} violate the triangle inequality "
                        "J1 + J2 ≥ J3 that every real body satisfies"
                    )
        return J

    def _make_joint_symbols(self, body: Body, where: str) -> None:
        a, d, j = body.index, self.dim, body.joint
        if isinstance(j, (Free, Spherical)) and body.parent is not None:
            raise ModelError(f"{where}: a {type(j).__name__} joint is supported only for a root body (parent=None)")
        if isinstance(j, Spherical) and d == 2:
            raise ModelError(f"{where}: a Spherical joint needs a 3D model")
        if isinstance(j, Free):
            body.x = sp.Matrix([sp.Symbol(f"x{a}_{i + 1}", real=True) for i in range(d)])
            xd = [sp.Symbol(f"xdot{a}_{i + 1}", real=True) for i in range(d)]
            for i in range(d):
                self.latex_names[body.x[i]] = f"x^{{({a})}}_{{{i + 1}}}"
                self.latex_names[xd[i]] = f"\\dot{{x}}^{{({a})}}_{{{i + 1}}}"
            body.coordinates = list(body.x)
            body.speeds = list(xd)
        if isinstance(j, (Free, Spherical)):
            if d == 3:
                body.R = sp.Matrix(3, 3, lambda i, k: sp.Symbol(f"R{a}_{i + 1}{k + 1}", real=True))
                for s, (i, k) in zip(body.R, [(i, k) for i in range(3) for k in range(3)]):
                    self.latex_names[s] = f"R^{{({a})}}_{{{i + 1}{k + 1}}}"
                body.coordinates += list(body.R)
            else:
                th = sp.Symbol(f"theta{a}", real=True)
                self.latex_names[th] = f"\\theta^{{({a})}}"
                body.coordinates.append(th)
            w = ([sp.Symbol(f"omega{a}_{i + 1}", real=True) for i in range(3)] if d == 3
                 else [sp.Symbol(f"omega{a}", real=True)])
            for i, s in enumerate(w):
                self.latex_names[s] = f"\\omega^{{({a})}}_{{{i + 1}}}" if d == 3 else f"\\omega^{{({a})}}"
            body.speeds += w
        elif isinstance(j, (Revolute, Prismatic)):
            name = j.coordinate
            if not isinstance(name, str) or not name.isidentifier():
                raise ModelError(f"{where}: joint coordinate must be an identifier, got {name!r}")
            if any(s.name in (name, name + "_dot") for s in self.coordinates + self.speeds):
                raise ModelError(f"{where}: duplicate coordinate name {name!r}")
            q = sp.Symbol(name, real=True)
            u = sp.Symbol(name + "_dot", real=True)
            self.latex_names[q] = _latex_of_name(name)
            self.latex_names[u] = _latex_of_name(name, dot=True)
            body.coordinates, body.speeds = [q], [u]
            if isinstance(j, Revolute):
                if d == 3:
                    try:
                        body.axis = unit_axis(j.axis, f"{where}, revolute joint {name!r}")
                    except ValueError as exc:
                        raise ModelError(str(exc)) from None
                    if len(body.axis) != 3:
                        raise ModelError(f"{where}, revolute joint {name!r}: a 3D axis needs 3 components")
            else:
                try:
                    body.axis = unit_axis(j.axis, f"{where}, prismatic joint {name!r}")
                except ValueError as exc:
                    raise ModelError(str(exc)) from None
                if len(body.axis) != d:
                    raise ModelError(f"{where}, prismatic joint {name!r}: axis needs {d} components")
        elif isinstance(j, Fixed):
            if j.rotation is None:
                body.fixed_rotation = sp.eye(d)
            else:
                Rf = sp.Matrix(j.rotation)
                if Rf.shape != (d, d) or sp.simplify(Rf.T * Rf - sp.eye(d)) != sp.zeros(d, d):
                    raise ModelError(f"{where}: the fixed rotation is not a rotation matrix")
                body.fixed_rotation = Rf

    # ------------------------------------------------------------------ loads
    def set_gravity(self, g="g", direction: Sequence | None = None) -> None:
        """Uniform gravity of magnitude ``g`` along the inertial unit ``direction`` (default −e3 / −e2)."""
        d = self.dim
        direction = direction if direction is not None else ((0, -1) if d == 2 else (0, 0, -1))
        try:
            n = unit_axis(direction, f"model {self.name!r}, gravity direction")
        except ValueError as exc:
            raise ModelError(str(exc)) from None
        if len(n) != d:
            raise ModelError(f"model {self.name!r}: gravity direction needs {d} components")
        self.gravity = _as_expr(g, "gravity") * n

    def add_force(self, body: str, force: Sequence, point: Sequence | None = None, name: str = "") -> None:
        """A force with inertial components applied at ``point`` (body components, from C^(α))."""
        b = self.body(body)
        where = f"force on body {body!r}"
        F = sp.Matrix([sp.sympify(v) if not isinstance(v, str) else _as_expr(v, where) for v in force])
        if len(F) != self.dim:
            raise ModelError(f"{where}: expected {self.dim} components, got {len(F)}")
        P = _as_vector(point if point is not None else (0,) * self.dim, self.dim, where + ", point")
        self.loads.append(Load(b.name, "force", F, P, name))

    def add_moment(self, body: str, moment, name: str = "") -> None:
        """A moment with body components (a scalar in 2D)."""
        b = self.body(body)
        where = f"moment on body {body!r}"
        items = [moment] if self.dim == 2 and not isinstance(moment, (list, tuple, sp.MatrixBase)) else list(moment)
        Mv = sp.Matrix([sp.sympify(v) if not isinstance(v, str) else _as_expr(v, where) for v in items])
        if len(Mv) != self.rot_dim:
            raise ModelError(f"{where}: expected {self.rot_dim} components, got {len(Mv)}")
        self.loads.append(Load(b.name, "moment", Mv, None, name))

    def add_actuator(self, body: str, name: str) -> sp.Symbol:
        """A motor torque (revolute) or force (prescribed) ``name`` at the joint of ``body``.

        +τ acts on the child and −τ on the parent, as the pairs of Eq. 54.
        """
        b = self.body(body)
        if not isinstance(b.joint, (Revolute, Prismatic)):
            raise ModelError(f"actuator {name!r}: body {body!r} has a {type(b.joint).__name__} joint; "
                             "actuators act on revolute or prismatic joints")
        s = _as_expr(name, f"actuator on body {body!r}")
        self.actuators.append(Actuator(b.name, s))
        return s

    # ------------------------------------------------------------------ prescribed motion
    def prescribe(self, coordinate: str, *, angle=None, rate=None, initial=0) -> Prescription:
        """Prescribe a joint coordinate as a function of ``t``: give its ``angle`` q(t), or its
        ``rate`` q̇(t) with the ``initial`` value q(0)."""
        b = next((b for b in self.bodies if isinstance(b.joint, (Revolute, Prismatic))
                  and b.coordinates[0].name == coordinate), None)
        if b is None:
            raise ModelError(f"prescribe: no revolute or prismatic coordinate named {coordinate!r}")
        if (angle is None) == (rate is None):
            raise ModelError(f"prescribe {coordinate!r}: give exactly one of angle= or rate=")
        q = b.coordinates[0]
        tau = sp.Dummy("tau", real=True)
        if angle is not None:
            qa = sp.sympify(angle)
            qr = sp.diff(qa, t)
        else:
            qr = sp.sympify(rate)
            qa = sp.sympify(initial) + sp.integrate(qr.subs(t, tau), (tau, 0, t))
        for what, e in (("angle", qa), ("rate", qr)):
            bad = e.free_symbols & (set(self.coordinates) | set(self.speeds))
            if bad:
                raise ModelError(f"prescribe {coordinate!r}: the {what} may depend on t and parameters only, "
                                 f"not on {sorted(map(str, bad))}")
        p = Prescription(q, sp.simplify(qa), qr, sp.diff(qr, t))
        self.prescriptions[q] = p
        return p

    @property
    def free_coordinates(self) -> list[sp.Symbol]:
        """Configuration symbols that are integrated (not prescribed)."""
        return [q for q in self.coordinates if q not in self.prescriptions]

    @property
    def free_speeds(self) -> list[sp.Symbol]:
        """Essential velocities whose equations of motion are solved (not prescribed)."""
        pres = {self.speed_of(q) for q in self.prescriptions}
        return [u for u in self.speeds if u not in pres]

    @property
    def prescribed_speeds(self) -> list[sp.Symbol]:
        """Essential velocities of prescribed coordinates, in model order."""
        pres = {self.speed_of(q) for q in self.prescriptions}
        return [u for u in self.speeds if u in pres]

    # ------------------------------------------------------------------ parameters
    @property
    def parameters(self) -> list[sp.Symbol]:
        """Every symbol that is not t, a coordinate, a speed or an actuator: sorted by name."""
        state = {t} | set(self.coordinates) | set(self.speeds)
        exprs: list = []
        for b in self.bodies:
            exprs += [b.mass, *b.inertia, *b.location, *b.cm_offset]
        if self.gravity is not None:
            exprs += list(self.gravity)
        for ld in self.loads:
            exprs += list(ld.vector) + (list(ld.point) if ld.point is not None else [])
        exprs += [a.symbol for a in self.actuators]
        for p in self.prescriptions.values():
            exprs += [p.angle, p.rate]
        syms: set[sp.Symbol] = set()
        for e in exprs:
            syms |= sp.sympify(e).free_symbols
        return sorted(syms - state, key=lambda s: s.name)

    def children(self, name: str | None) -> list[Body]:
        """Bodies whose parent is ``name`` (``None``: roots)."""
        return [b for b in self.bodies if b.parent == name]

    def path_to_root(self, name: str) -> list[Body]:
        """The body and its ancestors, outermost first."""
        out = []
        b = self.body(name)
        while b is not None:
            out.append(b)
            b = self.body(b.parent) if b.parent is not None else None
        return out

    def __repr__(self) -> str:
        parts = ", ".join(f"{b.name}({b.index})<-{b.parent or 'inertial'}" for b in self.bodies)
        return f"Model({self.name!r}, dim={self.dim}: {parts})"


_GREEK = {
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda",
    "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega",
    "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega",
}


def _latex_of_name(name: str, dot: bool = False) -> str:
    """``theta2`` → ``\\theta_{2}``, ``phi`` → ``\\phi``; with ``dot``: ``\\dot{\\theta}_{2}``."""
    head = name.rstrip(string.digits)
    tail = name[len(head):]
    if "_" in head:
        head, _, sub = head.partition("_")
        tail = sub + tail
    core = f"\\{head}" if head in _GREEK else head
    if dot:
        core = f"\\dot{{{core}}}"
    return f"{core}_{{{tail}}}" if tail else core


def iter_symbols(exprs: Iterable) -> set[sp.Symbol]:
    """Free symbols of an iterable of expressions."""
    out: set[sp.Symbol] = set()
    for e in exprs:
        out |= sp.sympify(e).free_symbols
    return out
