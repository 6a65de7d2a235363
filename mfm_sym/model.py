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

import math
import numbers
import re
import string
from dataclasses import dataclass, field
from functools import lru_cache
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
    "compact_constant",
    "acceleration_symbol",
]

#: The time symbol shared by all models.
t = sp.Symbol("t", real=True)


def _is_ndarray(value) -> bool:
    """A numpy array, recognised without importing numpy (the symbolic core runs without it)."""
    return type(value).__module__ == "numpy" and hasattr(value, "tolist") and hasattr(value, "shape")


def _symmetric_eigenvalues(J: sp.Matrix) -> list[float]:
    """Eigenvalues of a numeric symmetric matrix, ascending (mpmath, sympy's own dependency)."""
    import mpmath

    A = mpmath.matrix([[float(v) for v in J.row(i)] for i in range(J.rows)])
    return sorted(float(e) for e in mpmath.eigsy(A, eigvals_only=True))


#: importers of model files by format ("urdf": :func:`mfm_sym.importers.urdf.model_from_urdf`), filled
#: by the importers themselves: they build on this module, which never imports them
IMPORTERS: dict = {}


class ModelError(ValueError):
    """A malformed model: the message names the body or joint and what is wrong."""


#: Relative tolerance of the numeric checks on user input: symmetry of an inertia, its positive
#: definiteness, and RᵀR = I, det R = 1 of a rotation (float input such as R·J·Rᵀ passes).
NUMERIC_TOLERANCE = 1e-10

_RESERVED = frozenset({"t", "pi", "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2",
                       "sinh", "cosh", "tanh", "exp", "log", "ln", "sqrt", "abs", "arcsin", "arccos", "arctan"})


def parse_formula(text: str, where: str) -> sp.Expr:
    """A formula such as ``"L1 - c1"`` or ``"m1*L1^2/12"``, parsed without eval.

    The same parser as model files (:func:`mfm_sym.exercises.safe_parse.parse_answer`: a tokenizer
    and parser); every name in the text becomes the real symbol of that name, ``t`` is the time and
    ``pi`` the constant.
    """
    from .exercises.safe_parse import AnswerError, parse_answer

    vocabulary = {n: sp.Symbol(n, real=True) for n in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text)
                  if n not in _RESERVED}
    if re.search(r"\bt\b", text):
        vocabulary["t"] = t
    try:
        out = parse_answer(text, vocabulary, evaluate=True)
    except (AnswerError, ValueError) as exc:
        raise ModelError(f"{where}: {text!r}: {str(exc).replace('the answer', 'the formula')}") from None
    if not isinstance(out, sp.Expr):
        raise ModelError(f"{where}: {text!r} is not a scalar formula")
    return out


def _rational(x: float, where: str) -> sp.Rational:
    """A float as the exact rational of its shortest decimal text (as model files do): 0.1 → 1/10."""
    if not math.isfinite(x):
        raise ModelError(f"{where}: {x} is not finite")
    return sp.Rational(repr(float(x)))


#: a rational constant stays as given while its numerator and denominator have at most this many
#: digits (1/3, 0.0125 = 1/80); a longer one is kept if it is the decimal text of a float
SHORT_RATIONAL_DIGITS = 12
#: a non-rational numeric constant with at most this many operations and no function (sqrt(3)/2,
#: pi/2) stays exact; a larger one (a merged inertia full of sqrt(3) and cos(3/10)) becomes a number
SHORT_CONSTANT_OPS = 4


def _is_short_rational(r: sp.Rational) -> bool:
    p, q = abs(int(r.p)), int(r.q)
    if len(str(p)) <= SHORT_RATIONAL_DIGITS and len(str(q)) <= SHORT_RATIONAL_DIGITS:
        return True
    return r == sp.Rational(repr(float(r)))


def compact_constant(value: sp.Expr, where: str = "a constant", exact: bool = True) -> sp.Expr:
    """A numeric constant in a form that keeps the symbolic work fast.

    Short rationals and small exact constants (sqrt(2)/2, pi/12) are kept; a long rational (the
    product of many decimals) or a large numeric expression (a merged inertia with sqrt(3) and
    cos(3/10) terms) becomes the rational of its float's decimal text (``exact``) or a Float, so
    that Eq. 61's products meet atoms and never ask sympy's assumptions (which evaluate such
    expressions numerically, again and again) whether a 40-digit coefficient is zero or positive.
    Parts of a symbolic expression are compacted the same way.
    """
    if value.is_Integer or value.is_Float or isinstance(value, sp.NumberSymbol):
        return value
    if value.is_Rational:
        return value if _is_short_rational(value) else _rational(float(value), where)
    if value.is_number:
        if value.count_ops() <= SHORT_CONSTANT_OPS and not value.atoms(sp.Function):
            return value
        x = float(value)
        if exact:
            return _rational(x, where)
        if not math.isfinite(x):
            raise ModelError(f"{where}: {x} is not finite")
        return sp.Integer(int(x)) if x.is_integer() else sp.Float(x)
    if value.is_Atom or not value.args:
        return value
    args = [compact_constant(a, where, exact) if isinstance(a, sp.Expr) else a for a in value.args]
    return value.func(*args) if any(a is not b for a, b in zip(args, value.args)) else value


def _normalise_symbols(expr: sp.Expr, where: str, exact: bool = True) -> sp.Expr:
    """Symbols are real: a Symbol without assumptions becomes the real Symbol of its name (one
    already known to be real, e.g. ``positive=True``, is kept); Floats become rationals (``exact``).
    A model then keeps one symbol per name (:meth:`Model._one_symbol_per_name`)."""
    rep: dict = {}
    for s in expr.atoms(sp.Symbol):
        if isinstance(s, sp.Dummy):
            raise ModelError(f"{where}: {s!r} is a Dummy symbol; use a named Symbol or a string")
        plain = t if s.name == "t" else s if s.is_real else sp.Symbol(s.name, real=True)
        if s != plain:
            rep[s] = plain
    if exact:
        for f in expr.atoms(sp.Float):
            rep[f] = _rational(float(f), where)
    return expr.xreplace(rep) if rep else expr


def _given_assumptions(s: sp.Symbol) -> str:
    given = getattr(s, "_assumptions_orig", None) or {}
    return ", ".join(f"{k}={v}" for k, v in sorted(given.items())) or "no assumptions"


def _as_expr(value, where: str, exact: bool = True) -> sp.Expr:
    """A number, a sympy expression, or a formula in a string (parsed without eval).

    Floats (Python or numpy) become the exact rationals of their decimal text; user symbols are
    normalised by name, so ``"l"`` and ``sp.Symbol("l")`` are one parameter. With ``exact=False``
    floats stay floats (integral ones become integers).
    """
    if isinstance(value, str):
        if not value.strip():
            raise ModelError(f"{where}: an empty string is not a formula")
        return parse_formula(value, where)
    if _is_ndarray(value) and value.shape == ():
        value = value.item()
    if isinstance(value, bool) or type(value).__name__ == "bool_":
        raise ModelError(f"{where}: {value!r} is a boolean, not a number")
    if isinstance(value, numbers.Integral):
        return sp.Integer(int(value))
    if isinstance(value, numbers.Real) and not isinstance(value, sp.Basic):
        if exact:
            return _rational(float(value), where)
        if not math.isfinite(float(value)):
            raise ModelError(f"{where}: {value} is not finite")
        return sp.Integer(int(value)) if float(value).is_integer() else sp.Float(float(value))
    try:
        expr = sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError) as exc:
        raise ModelError(f"{where}: {value!r} is not a number, a formula or a sympy expression") from exc
    if not isinstance(expr, sp.Expr):
        raise ModelError(f"{where}: {value!r} is not a scalar expression")
    return compact_constant(_normalise_symbols(expr, where, exact), where, exact)


def _as_vector(value, n: int, where: str, exact: bool = True) -> sp.Matrix:
    if isinstance(value, str):
        raise ModelError(f"{where}: expected {n} components, got the string {value!r}")
    if isinstance(value, sp.MatrixBase):
        items = list(value)
    else:
        try:
            items = list(value)
        except TypeError as exc:
            raise ModelError(f"{where}: expected {n} components, got {value!r}") from exc
    if len(items) != n:
        raise ModelError(f"{where}: expected {n} components, got {len(items)}")
    return sp.Matrix([_as_expr(v, where, exact) for v in items])


# --------------------------------------------------------------------------------------- joints


@dataclass(frozen=True)
class Revolute:
    """Rotation by ``coordinate`` about a unit ``axis``: R^(α/p) = R0 Rot(axis, q) (Eq. 7).

    ``orientation`` is the constant rotation R0 of the joint frame in the parent frame (default I,
    exact sympy entries or floats); the axis has the same components in the joint frame and the
    child frame. In 2D the axis is the out-of-plane e3 and may be omitted.
    """

    coordinate: str
    axis: Sequence = (0, 0, 1)
    location: Sequence | None = None
    orientation: Sequence | None = None


@dataclass(frozen=True)
class Prismatic:
    """Translation by ``coordinate`` along a unit ``axis``: R^(α/p) = R0, s^(α/p) = location + R0 (axis q + cm_offset).

    ``orientation`` is the constant rotation R0 of the child frame in the parent frame (default I);
    the axis is given in the child frame (the parent frame when R0 = I).
    """

    coordinate: str
    axis: Sequence = (1, 0, 0)
    location: Sequence | None = None
    orientation: Sequence | None = None


@dataclass(frozen=True)
class Free:
    """Six-DOF free base (three in 2D): position x^(α) and rotation R^(α) held as a matrix.

    Essential velocities: ẋ^(α) (inertial components) then ω^(α) (body components).
    Only for a root body; its frame sits at its centre of mass (no location, no cm_offset).
    """

    location: Sequence | None = None


@dataclass(frozen=True)
class Spherical:
    """Ball joint at ``location`` (parent frame, from the parent's CM; inertial for a root).

    R^(α/p) is held as a matrix (symbols ``R<α>_ij``) and ω^(α/p) (child components, symbols
    ``omega<α>_i``) is essential, as for a free base; Ṙ^(α/p) = R^(α/p) ω̃^(α/p). At the root
    R^(α/p) = R^(α) (a heavy top about a fixed point). 3D only.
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
    #: constant rotation R0 of a revolute or prismatic joint frame in the parent frame
    orientation: sp.Matrix | None = None

    @property
    def axis_in_parent(self) -> sp.Matrix | None:
        """The joint axis in parent components: R0 · axis."""
        if self.axis is None:
            return None
        return self.axis if self.orientation is None else self.orientation * self.axis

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
    """A tree of rigid bodies for the Moving Frame Method, in 2D (``dim=2``) or 3D (``dim=3``).

    Floats given to the model become exact rationals of their decimal text (``0.1`` → 1/10, as
    model files do; sympy derives and simplifies faster with them); ``exact=False`` keeps floats.
    Long constants (a 40-digit rational, a merged inertia full of sqrt(3) and cos(3/10)) become the
    rational of their float's decimal text (:func:`compact_constant`), so numbers never make the
    derivation slower than symbols would.
    """

    def __init__(self, name: str, dim: int = 3, exact: bool = True):
        if dim not in (2, 3):
            raise ModelError(f"model {name!r}: dim must be 2 or 3, got {dim!r}")
        self.name = name
        self.dim = dim
        #: floats given to the model become exact rationals of their decimal text (``False``: stay floats)
        self.exact = exact
        self.bodies: list[Body] = []
        self.gravity: sp.Matrix | None = None
        self.loads: list[Load] = []
        self.actuators: list[Actuator] = []
        self.prescriptions: dict[sp.Symbol, Prescription] = {}
        self.description = ""
        self._symbols: dict[str, sp.Symbol] = {}  # one symbol per name (see _one_symbol_per_name)
        #: LaTeX names for symbols, used by the printers (x1_2 → x^{(1)}_{2} and so on)
        self.latex_names: dict[sp.Symbol, str] = {}
        #: default values of parameters by name (set by importers such as :meth:`from_urdf`)
        self.default_parameters: dict[str, float] = {}
        self._inputs: list[sp.Symbol] | None = None  # None: the actuators (see :attr:`inputs`)

    @classmethod
    def from_urdf(cls, source, floating_base: bool = False, **options) -> "Model":
        """A model from a URDF file or URDF text (see :func:`mfm_sym.importers.urdf.model_from_urdf`,
        which registers itself in ``mfm_sym.model.IMPORTERS`` when ``mfm_sym`` is imported)."""
        importer = IMPORTERS.get("urdf")
        if importer is None:
            raise ModelError("Model.from_urdf: no URDF importer registered (import mfm_sym.importers.urdf)")
        return importer(source, floating_base=floating_base, **options)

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

        ``inertia`` is the inertia about the centre of mass in body axes. In 3D: a 3×3 matrix (nested
        lists, a sympy Matrix or a numpy array), three principal moments (J1, J2, J3), or six values
        (Ixx, Iyy, Izz, Ixy, Ixz, Iyz) whose off-diagonal values are the *matrix entries*
        J_12 = −∫ x y dm (URDF's ixy, ixz, iyz are the same entries), not the products of inertia
        ∫ x y dm. In 2D: one number. Values are numbers (floats become exact rationals), sympy
        expressions or formulas in strings (``"m1*L1^2/12"``, parsed without eval). Numeric
        inertias must be symmetric and positive semi-definite to :data:`NUMERIC_TOLERANCE`.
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
        m = self._expr(mass, f"{where}, mass")
        if m.is_number and float(m) < 0:
            raise ModelError(f"{where}: negative mass {m}")
        J = self._inertia(inertia, where)
        if isinstance(joint, Free) and (joint.location is not None or cm_offset is not None):
            raise ModelError(f"{where}: a Free joint's position x^({index}) is the centre of mass itself; "
                             "give no location and no cm_offset")
        loc = self._vector(joint.location if joint.location is not None else (0,) * d, d, f"{where}, joint location")
        off = self._vector(cm_offset if cm_offset is not None else (0,) * d, d, f"{where}, cm_offset")
        body = Body(name, index, parent, joint, m, J, loc, off)
        self._make_joint_symbols(body, where)
        self.bodies.append(body)
        return body

    def _inertia(self, inertia, where: str) -> sp.Matrix:
        if _is_ndarray(inertia):
            inertia = inertia.tolist()
        elif isinstance(inertia, sp.MatrixBase):
            inertia = inertia.tolist() if inertia.shape == (3, 3) else list(inertia)
        if self.rot_dim == 1:
            if isinstance(inertia, (list, tuple)):
                if len(inertia) != 1:
                    raise ModelError(f"{where}: in 2D the inertia is one number, got {len(inertia)}")
                inertia = inertia[0]
            return self._checked_inertia(sp.Matrix([[self._expr(inertia, f"{where}, inertia")]]), where)
        if not isinstance(inertia, (list, tuple)):
            raise ModelError(f"{where}: inertia must be a 3x3 matrix, three principal moments or "
                             f"(Ixx, Iyy, Izz, Ixy, Ixz, Iyz), got {inertia!r}")
        e = lambda v: self._expr(v, f"{where}, inertia")  # noqa: E731
        if len(inertia) == 3 and all(isinstance(r, (list, tuple)) for r in inertia):
            if any(len(r) != 3 for r in inertia):
                raise ModelError(f"{where}: inertia must be 3x3, got rows of {[len(r) for r in inertia]}")
            J = sp.Matrix([[e(v) for v in row] for row in inertia])
        elif len(inertia) == 3:
            J = sp.diag(*[e(v) for v in inertia])
        elif len(inertia) == 6:
            xx, yy, zz, xy, xz, yz = (e(v) for v in inertia)
            J = sp.Matrix([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        else:
            raise ModelError(f"{where}: inertia must be a 3x3 matrix, three principal moments or "
                             f"(Ixx, Iyy, Izz, Ixy, Ixz, Iyz), got {len(inertia)} values")
        return self._checked_inertia(J, where)

    def _checked_inertia(self, J: sp.Matrix, where: str) -> sp.Matrix:
        """Symmetric (to :data:`NUMERIC_TOLERANCE` for numbers; then made exactly symmetric from the
        upper triangle), positive semi-definite, and (3D) the triangle inequality."""
        n = J.shape[0]
        for i in range(n):
            for k in range(i + 1, n):
                d = J[i, k] - J[k, i]
                if d == 0:
                    continue
                if d.is_number and J[i, k].is_number:
                    scale = max(1.0, *(abs(float(J[j, j])) for j in range(n)))
                    if abs(float(d)) <= NUMERIC_TOLERANCE * scale:
                        J[k, i] = J[i, k]
                        continue
                if sp.simplify(d) != 0:
                    raise ModelError(f"{where}: inertia matrix is not symmetric: entries ({i + 1},{k + 1}) = "
                                     f"{J[i, k]} and ({k + 1},{i + 1}) = {J[k, i]}")
        if all(v.is_number for v in J):
            eig = _symmetric_eigenvalues(J)
            scale = max(1.0, max(abs(e) for e in eig))
            if eig[0] < -NUMERIC_TOLERANCE * scale:
                raise ModelError(
                    f"{where}: inertia is not positive definite (eigenvalues {[round(e, 12) for e in eig]})"
                )
            if n == 3 and eig[-1] > 0:
                a, b, c = eig
                if a + b < c * (1 - 1e-9):
                    raise ModelError(
                        f"{where}: principal moments {[a, b, c]} violate the triangle inequality "
                        "J1 + J2 ≥ J3 that every real body satisfies"
                    )
        return J

    def _expr(self, value, where: str) -> sp.Expr:
        return self._one_symbol_per_name(_as_expr(value, where, self.exact), where)

    def _vector(self, value, n: int, where: str) -> sp.Matrix:
        return self._one_symbol_per_name(_as_vector(value, n, where, self.exact), where)

    def _one_symbol_per_name(self, expr, where: str):
        """A name means one symbol in a model: the first symbol given for a name is kept (with its
        assumptions, e.g. ``positive=True``); a later plain real one of that name (a string
        ``"l"``, ``sp.Symbol("l")``) is that symbol; two symbols of one name with different
        assumptions are refused here, never met as a crash at evaluation."""
        rep = {}
        # symbols with assumptions of their own first, so the order within one expression does not matter
        for s in sorted(expr.free_symbols, key=lambda s: (s == sp.Symbol(s.name, real=True), s.name)):
            known = self._symbols.setdefault(s.name, s)
            if known == s:
                continue
            if s == sp.Symbol(s.name, real=True):
                rep[s] = known
            else:
                raise ModelError(f"{where}: the name {s.name!r} means two different symbols in model "
                                 f"{self.name!r} ({_given_assumptions(known)} and {_given_assumptions(s)}); use one of them")
        return expr.xreplace(rep) if rep else expr

    def _axis(self, value, where: str) -> sp.Matrix:
        """Axis components as exact numbers or expressions (floats rationalised; unit length is
        checked by :func:`unit_axis`)."""
        if _is_ndarray(value):
            value = value.tolist()
        if isinstance(value, str) or not isinstance(value, (list, tuple, sp.MatrixBase)):
            raise ModelError(f"{where}: expected a list of components, got {value!r}")
        items = list(value)
        return self._vector(items, len(items), where)

    def _rotation(self, value, where: str) -> sp.Matrix:
        """A constant rotation matrix: exact entries are checked exactly, numbers to
        :data:`NUMERIC_TOLERANCE` (floats become exact rationals)."""
        d = self.dim
        if _is_ndarray(value):
            value = value.tolist()
        rows = value.tolist() if isinstance(value, sp.MatrixBase) else value
        if (not isinstance(rows, (list, tuple)) or len(rows) != d
                or any(not isinstance(r, (list, tuple)) or len(r) != d for r in rows)):
            raise ModelError(f"{where}: a rotation must be a {d}x{d} matrix, got {value!r}")
        R = sp.Matrix([[self._expr(v, where) for v in row] for row in rows])
        if all(v.is_number for v in R):
            Rn = sp.Matrix(d, d, [float(v) for v in R])
            err = max(abs(float(v)) for v in Rn.T * Rn - sp.eye(d))
            det = float(Rn.det())
            if err > NUMERIC_TOLERANCE or det < 0:
                raise ModelError(f"{where}: not a rotation matrix (max |RᵀR − I| = {err:.3g}, det = {det:.6g})")
        elif sp.simplify(R.T * R - sp.eye(d)) != sp.zeros(d, d) or sp.simplify(R.det() - 1) != 0:
            raise ModelError(f"{where}: cannot show that {R.tolist()} is a rotation matrix")
        return R

    def _make_joint_symbols(self, body: Body, where: str) -> None:
        a, d, j = body.index, self.dim, body.joint
        rel = f"{a}/{self.body(body.parent).index}" if body.parent is not None else f"{a}"
        if isinstance(j, Free) and body.parent is not None:
            raise ModelError(f"{where}: a Free joint is supported only for a root body (parent=None)")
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
                    self.latex_names[s] = f"R^{{({rel})}}_{{{i + 1}{k + 1}}}"
                body.coordinates += list(body.R)
            else:
                th = sp.Symbol(f"theta{a}", real=True)
                self.latex_names[th] = f"\\theta^{{({a})}}"
                body.coordinates.append(th)
            w = ([sp.Symbol(f"omega{a}_{i + 1}", real=True) for i in range(3)] if d == 3
                 else [sp.Symbol(f"omega{a}", real=True)])
            for i, s in enumerate(w):
                self.latex_names[s] = f"\\omega^{{({rel})}}_{{{i + 1}}}" if d == 3 else f"\\omega^{{({a})}}"
            body.speeds += w
        elif isinstance(j, (Revolute, Prismatic)):
            name = j.coordinate
            if not isinstance(name, str) or not name.isidentifier():
                raise ModelError(f"{where}: joint coordinate must be an identifier, got {name!r}")
            if name in _RESERVED:
                raise ModelError(f"{where}: {name!r} cannot name a joint coordinate (it is the time, a constant "
                                 "or a function of formulas)")
            if any(s.name in (name, name + "_dot") for s in self.coordinates + self.speeds):
                raise ModelError(f"{where}: duplicate coordinate name {name!r}")
            q = sp.Symbol(name, real=True)
            u = sp.Symbol(name + "_dot", real=True)
            self.latex_names[q] = _latex_of_name(name)
            self.latex_names[u] = _latex_of_name(name, dot=True)
            body.coordinates, body.speeds = [q], [u]
            kind = type(j).__name__.lower()
            if j.orientation is not None:
                body.orientation = self._rotation(j.orientation, f"{where}, {kind} joint {name!r}, orientation")
            axis = self._axis(j.axis, f"{where}, {kind} joint {name!r}, axis")
            if isinstance(j, Revolute):
                if d == 3:
                    try:
                        body.axis = unit_axis(axis, f"{where}, revolute joint {name!r}")
                    except ValueError as exc:
                        raise ModelError(str(exc)) from None
                    if len(body.axis) != 3:
                        raise ModelError(f"{where}, revolute joint {name!r}: a 3D axis needs 3 components")
            else:
                try:
                    body.axis = unit_axis(axis, f"{where}, prismatic joint {name!r}")
                except ValueError as exc:
                    raise ModelError(str(exc)) from None
                if len(body.axis) != d:
                    raise ModelError(f"{where}, prismatic joint {name!r}: axis needs {d} components")
        elif isinstance(j, Fixed):
            body.fixed_rotation = (sp.eye(d) if j.rotation is None
                                   else self._rotation(j.rotation, f"{where}, fixed joint rotation"))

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
        g = self._expr(g, "gravity")
        state = g.free_symbols & (set(self.coordinates) | set(self.speeds))
        if state:
            raise ModelError(f"model {self.name!r}: gravity {g} uses the coordinates or speeds "
                             f"{sorted(map(str, state))}; give it a parameter name of its own")
        self.gravity = g * n

    def add_force(self, body: str, force: Sequence, point: Sequence | None = None, name: str = "") -> None:
        """A force with inertial components applied at ``point`` (body components, from C^(α))."""
        b = self.body(body)
        where = f"force on body {body!r}"
        F = sp.Matrix([self._expr(v, where) for v in force])
        if len(F) != self.dim:
            raise ModelError(f"{where}: expected {self.dim} components, got {len(F)}")
        P = self._vector(point if point is not None else (0,) * self.dim, self.dim, where + ", point")
        self.loads.append(Load(b.name, "force", F, P, name))

    def add_moment(self, body: str, moment, name: str = "") -> None:
        """A moment with body components (a scalar in 2D)."""
        b = self.body(body)
        where = f"moment on body {body!r}"
        items = [moment] if self.dim == 2 and not isinstance(moment, (list, tuple, sp.MatrixBase)) else list(moment)
        Mv = sp.Matrix([self._expr(v, where) for v in items])
        if len(Mv) != self.rot_dim:
            raise ModelError(f"{where}: expected {self.rot_dim} components, got {len(Mv)}")
        self.loads.append(Load(b.name, "moment", Mv, None, name))

    def add_actuator(self, body: str, name: str) -> sp.Symbol:
        """A motor at the joint of ``body``: a torque (revolute) or a force (prismatic) called ``name``.

        Revolute: the moment τ·axis acts on the child and −τ·axis on the parent (the pairs of
        Eq. 54). Prismatic: the force τ·axis acts on the child at the joint point (the child's
        frame origin, at −cm_offset from its centre of mass) and −τ·axis on the parent at the same
        point (location + R0 axis q from the parent's centre of mass), so the pair does no work
        except through q̇. ``name`` becomes a parameter.
        """
        b = self.body(body)
        if not isinstance(b.joint, (Revolute, Prismatic)):
            raise ModelError(f"actuator {name!r}: body {body!r} has a {type(b.joint).__name__} joint; "
                             "actuators act on revolute or prismatic joints")
        if not isinstance(name, str) or not name.isidentifier():
            raise ModelError(f"actuator on body {body!r}: the name must be an identifier, got {name!r}")
        s = sp.Symbol(name, real=True)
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
        where = f"prescribe {coordinate!r}"
        if angle is not None:
            qa = self._expr(angle, f"{where}, angle")
            qr = sp.diff(qa, t)
        else:
            qr = self._expr(rate, f"{where}, rate")
            qa = self._expr(initial, f"{where}, initial") + _integral_from_zero(qr)
        for what, e in (("angle", qa), ("rate", qr)):
            bad = e.free_symbols & (set(self.coordinates) | set(self.speeds))
            if bad:
                raise ModelError(f"prescribe {coordinate!r}: the {what} may depend on t and parameters only, "
                                 f"not on {sorted(map(str, bad))}")
        p = Prescription(q, _simplified(qa), qr, sp.diff(qr, t))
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
        """Every symbol that is not t, a coordinate or a speed, in model order: body by body (mass,
        inertia, location, cm_offset), then gravity, loads, actuators and prescriptions; the names
        within one expression sorted. So ``tau2`` comes before ``tau10`` when body 2 comes first."""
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
        out: dict[sp.Symbol, None] = {}
        for e in exprs:
            for s in sorted(sp.sympify(e).free_symbols - state, key=lambda s: s.name):
                out.setdefault(s, None)
        return list(out)

    # ------------------------------------------------------------------ inputs
    @property
    def inputs(self) -> list[sp.Symbol]:
        """The inputs: the parameters a controller or the environment sets while the model runs.

        By default every actuator τ in the order added; :meth:`set_inputs` names others (wave
        loads, say). Inputs are parameters too (the numeric functions take them by name in ``p``);
        generated code, exports and the Jacobians take them as a vector in this order.
        """
        if self._inputs is None:
            return [a.symbol for a in self.actuators]
        return list(self._inputs)

    def set_inputs(self, names: Iterable[str | sp.Symbol]) -> list[sp.Symbol]:
        """Make ``names`` (parameters of the model, in this order) the inputs, replacing the default
        (the actuators). Call it after adding the loads that use them: an unknown name, a coordinate,
        a speed or a repeated name is refused by name. Returns the input symbols."""
        if isinstance(names, (str, sp.Symbol)):
            names = [names]
        params = {s.name: s for s in self.parameters}
        state = {s.name for s in self.coordinates + self.speeds}
        out: list[sp.Symbol] = []
        for n in names:
            name = n.name if isinstance(n, sp.Symbol) else n
            if not isinstance(name, str):
                raise ModelError(f"model {self.name!r}: set_inputs: an input is named by a string, got {n!r}")
            if name in state:
                raise ModelError(f"model {self.name!r}: set_inputs: {name!r} is a coordinate or a speed, "
                                 "not a parameter")
            if name not in params:
                raise ModelError(f"model {self.name!r}: set_inputs: unknown input {name!r}; the parameters are "
                                 f"{', '.join(params) or 'none'}")
            if params[name] in out:
                raise ModelError(f"model {self.name!r}: set_inputs: {name!r} is named twice")
            out.append(params[name])
        self._inputs = out
        return list(out)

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


def acceleration_symbol(u: sp.Symbol) -> sp.Symbol:
    """The symbol of the rate of an essential velocity: ``theta_dot`` → ``theta_ddot``, ``xdot1_2`` → ``x1_2_ddot``."""
    n = u.name
    if n.endswith("_dot"):
        return sp.Symbol(n[:-4] + "_ddot", real=True)
    if n.startswith("xdot"):
        return sp.Symbol("x" + n[4:] + "_ddot", real=True)
    return sp.Symbol(n + "_dot", real=True)


# The same motion laws are prescribed again and again (every build of a ready model, every variant
# of an exercise), and sympy's integrate and simplify take a tenth of a second each: once per process.
@lru_cache(maxsize=512)
def _integral_from_zero(rate: sp.Expr) -> sp.Expr:
    """∫₀ᵗ rate(τ) dτ: the prescribed coordinate's change since t = 0."""
    tau = sp.Dummy("tau", real=True)
    return sp.integrate(rate.subs(t, tau), (tau, 0, t))


@lru_cache(maxsize=512)
def _simplified(e: sp.Expr) -> sp.Expr:
    """``sp.simplify(e)``: the prescribed angle as the model stores it."""
    return sp.simplify(e)
