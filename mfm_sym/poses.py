"""Body poses E^(α)(t) of a simulated motion and the shapes that draw the bodies (the live cells' 3D view).

* :class:`BodyPoses` evaluates each body's frame connection E^(α) = [[R^(α), x_C^(α)], [0ᵀ, 1]]
  (Eq. 6–7) from the model's own kinematics (``mfm_sym.kinematics``), lambdified to scalar
  ``math`` code, at states (t, q) of a simulation; prescribed coordinates take their motion q_c(t).
  A planar model's frames are embedded in 3D: R = [[R2, 0], [0, 1]], x = (x1, x2, 0).
* :func:`equivalent_box` gives the half-sizes and axes of the uniform box with a body's mass and
  inertia: with principal moments J_i about principal axes, a box of half-sizes a_i has
  J_i = m (a_j² + a_k²)/3, so a_i = sqrt(3 (J_j + J_k − J_i) / (2 m)). In 2D only J_3 = J is
  known: a square plate, a_1 = a_2 = sqrt(3 J / (2 m)), a_3 = a_1 / 4.
* :func:`scene` collects, for given parameter values, every body's box and every joint (its
  location in the parent's frame and axis there), which the 3D view draws.

Pure Python and sympy (mpmath for principal axes): it runs in the book's in-page Python too.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Mapping, Sequence

import sympy as sp

from .kinematics import kinematics
from .model import Fixed, Free, Prismatic, Revolute, Spherical, t

if TYPE_CHECKING:
    from .derivation import DerivedModel

__all__ = ["BodyPoses", "equivalent_box", "scene", "DEGENERATE"]

#: a half-size below this fraction of the model's length scale (or a massless body) is drawn at it
DEGENERATE = 0.04


def _embed(R: sp.Matrix, x: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    if R.shape == (3, 3):
        return R, x
    return sp.diag(R, sp.S.One), sp.Matrix([x[0], x[1], 0])


class BodyPoses:
    """E^(α)(t) of every body of a derived model, for fixed parameter values.

    ``pose(t, q)`` returns one ``(R, x)`` per body (R row-major, 9 floats; x, 3 floats, inertial
    components) for the free coordinates ``q`` in the order of ``dm.coordinates``.
    """

    def __init__(self, dm: "DerivedModel", parameters: Mapping[str, float]):
        model = dm.model
        missing = [p for p in dm.parameters if p not in parameters]
        if missing:
            raise ValueError(f"model {model.name!r}: poses need values of {', '.join(missing)}")
        values = {s: float(parameters[s.name]) for s in model.parameters}
        prescribed = {q: pr.angle for q, pr in model.prescriptions.items()}
        kin = dm.kinematics if hasattr(dm, "kinematics") else kinematics(model)
        entries: list[sp.Expr] = []
        for bk in kin.bodies:
            R, x = _embed(bk.R, bk.x)
            entries += [*R, *x]
        entries = [sp.sympify(e).xreplace(prescribed).xreplace(values) for e in entries]
        self.bodies: list[str] = [bk.body.name for bk in kin.bodies]
        self.coordinates: list[str] = list(dm.coordinates)
        self._fn = sp.lambdify([t, *model.free_coordinates], entries, modules="math", cse=True)

    def pose(self, time: float, q: Sequence[float]) -> list[tuple[list[float], list[float]]]:
        if len(q) != len(self.coordinates):
            raise ValueError(f"poses: q needs {len(self.coordinates)} values ({', '.join(self.coordinates)}), "
                             f"got {len(q)}")
        flat = [float(v) for v in self._fn(float(time), *(float(v) for v in q))]
        return [(flat[12 * k: 12 * k + 9], flat[12 * k + 9: 12 * k + 12]) for k in range(len(self.bodies))]


def _principal(J: list[list[float]]) -> tuple[list[float], list[list[float]]]:
    """Principal moments and axes (columns of the returned 3×3, a proper rotation) of a symmetric J."""
    if all(abs(J[i][j]) <= 1e-15 * max(1.0, abs(J[i][i]), abs(J[j][j])) for i in range(3) for j in range(3) if i != j):
        return [J[0][0], J[1][1], J[2][2]], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    import mpmath

    values, vectors = mpmath.eigsy(mpmath.matrix(J))
    axes = [[float(vectors[i, j]) for j in range(3)] for i in range(3)]
    det = (axes[0][0] * (axes[1][1] * axes[2][2] - axes[1][2] * axes[2][1])
           - axes[0][1] * (axes[1][0] * axes[2][2] - axes[1][2] * axes[2][0])
           + axes[0][2] * (axes[1][0] * axes[2][1] - axes[1][1] * axes[2][0]))
    if det < 0:
        for row in axes:
            row[2] = -row[2]
    return [float(v) for v in values], axes


def equivalent_box(mass: float, inertia, floor: float) -> tuple[list[float], list[list[float]]]:
    """(half-sizes a_1..a_3, principal axes in body components) of the uniform box with the body's
    mass and inertia about its centre of mass (see the module docstring).

    ``inertia`` is a 3×3 nested list, or a number (a planar body's J). A half-size that is not a
    positive finite number at least ``floor`` (a massless body, a zero inertia, a flat body) is ``floor``.
    """
    def clean(a: float) -> float:
        return a if math.isfinite(a) and a >= floor else floor

    if not (math.isfinite(mass) and mass > 0):
        return [floor] * 3, [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    if not isinstance(inertia, (list, tuple)):
        a = math.sqrt(max(0.0, 1.5 * float(inertia) / mass))
        a = clean(a)
        return [a, a, clean(a / 4)], [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    moments, axes = _principal([[float(v) for v in row] for row in inertia])
    halves = []
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        halves.append(clean(math.sqrt(max(0.0, 1.5 * (moments[j] + moments[k] - moments[i]) / mass))))
    return halves, axes


def _floats(vector, values) -> list[float]:
    out = [float(sp.sympify(v).xreplace(values)) for v in vector]
    return out + [0.0] * (3 - len(out))


def scene(dm: "DerivedModel", parameters: Mapping[str, float]) -> dict:
    """What the 3D view draws, for parameter values by name: ``{"bodies": [...], "joints": [...], "scale"}``.

    Each body: ``name``, ``parent`` (None: the inertial frame), ``half_sizes`` and ``axes`` (rows:
    body components; columns: principal axes) of its equivalent box. Each joint: ``body``,
    ``parent``, ``kind``, ``location`` (the parent's frame from its centre of mass, or inertial for
    a root) and ``axis`` (parent components; None for a spherical, free or fixed joint). ``scale``
    is the model's length scale (the largest joint offset, centre-of-mass offset or box half-size).
    """
    model = dm.model
    values = {s: float(parameters[s.name]) for s in model.parameters if s.name in parameters}
    joints, lengths = [], []
    for b in model.bodies:
        location = _floats(b.location, values)
        axis = None
        if isinstance(b.joint, Revolute) and model.dim == 2:
            axis = [0.0, 0.0, 1.0]  # a planar revolute turns about e3
        elif isinstance(b.joint, (Revolute, Prismatic)):
            axis = _floats(b.axis_in_parent, values)
        kind = {Revolute: "revolute", Prismatic: "prismatic", Spherical: "spherical", Free: "free",
                Fixed: "fixed"}[type(b.joint)]
        joints.append({"body": b.name, "parent": b.parent, "kind": kind, "location": location, "axis": axis})
        lengths += [math.hypot(*location), math.hypot(*_floats(b.cm_offset, values))]
    raw = []
    for b in model.bodies:
        mass = float(sp.sympify(b.mass).xreplace(values))
        J = b.inertia.xreplace(values)
        inertia = float(J[0, 0]) if model.dim == 2 else [[float(J[i, j]) for j in range(3)] for i in range(3)]
        raw.append((mass, inertia))
        halves, _ = equivalent_box(mass, inertia, 0.0)
        lengths += [h for h in halves if math.isfinite(h)]
    scale = max([v for v in lengths if math.isfinite(v)] + [0.0]) or 1.0
    bodies = []
    for b, (mass, inertia) in zip(model.bodies, raw):
        halves, axes = equivalent_box(mass, inertia, DEGENERATE * scale)
        bodies.append({"name": b.name, "parent": b.parent, "half_sizes": halves, "axes": axes})
    return {"model": model.name, "bodies": bodies, "joints": joints, "scale": scale}
