"""Eq. 61 evaluated by following the tree: a cost linear in the number of bodies.

The explicit Eq. 61 forms [B] whole and multiplies Bᵀ[M]B; the tree lets the same sums be taken
body by body (thesis notation, all vectors here in inertial components):

* forward kinematics: E^(α) = E^(p) E^(α/p) (Eq. 8), i.e. R^(α) = R^(p) R^(α/p) and
  x^(α) = x^(p) + R^(p) s^(α/p);
* column j of [B] (Eq. 33) is the motion joint j gives every body of its subtree: an angular
  velocity n_j about the joint point P_j (revolute, spherical, the base's ω^(1)) or a velocity n_j
  (prismatic, the base's ẋ^(1)): ω^(α) ∋ n_j, ẋ^(α) ∋ n_j × (x^(α) − P_j). Written as the pair
  S_j = (n_j, P_j × n_j) (angular velocity, velocity of the point at the inertial origin), a body's
  velocities are the sum of its ancestors' S_j q̇_j;
* M* = Bᵀ[M]B = Σ_α B_αᵀ M_α B_α, and M*_ij = S_iᵀ (Σ_{α below both} I_α) S_j: the composite
  inertias Σ I_α are accumulated from the leaves to the root (I_α: the mass and the inertia
  R J Rᵀ of body α about the inertial origin);
* the velocity terms and the loads, h = F* − N* q̇, by the backward pass of recursive Newton–Euler:
  each body's rate of momentum minus its loads, summed from the leaves to the root and projected
  on S_j;
* forward dynamics: by the articulated-body recursion (each body hands its parent the inertia it
  shows through its joint; M* is never formed), or M* u̇ = h solved by a factorisation that follows
  the tree (M* = LᵀL with the sparsity of the tree, Featherstone's LTL: a branch never fills another).

The algorithm is written once for any scalar type (floats here; :mod:`mfm_sym.codegen.recursive_c`
runs it on symbols that fold the robot's constants and prints C). 2D models are held as 3D ones
in the plane (rotations about e3).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Mapping, Sequence

import sympy as sp

from ..model import Fixed, Free, Model, ModelError, Prismatic, Revolute, Spherical, t

__all__ = ["TreeBody", "Tree", "RecursiveModel", "RecursiveError", "tree_of"]


class RecursiveError(ModelError):
    """A model the recursive path cannot evaluate (the message says what and where)."""


# ----------------------------------------------------------------------------- small vector algebra
# 3-vectors and 3x3 matrices as lists, so the same code runs on floats and on code-generating symbols.

def _add(a, b):
    return [x + y for x, y in zip(a, b)]


def _sub(a, b):
    return [x - y for x, y in zip(a, b)]


def _scale(s, a):
    return [s * x for x in a]


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _matvec(R, v):
    return [R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2] for i in range(3)]


def _matmul(A, B):
    return [[A[i][0] * B[0][k] + A[i][1] * B[1][k] + A[i][2] * B[2][k] for k in range(3)] for i in range(3)]


def _column(R, k):
    return [R[0][k], R[1][k], R[2][k]]


def _rotation_about(a, c, s):
    """Rot(a, q) = c I + s ã + (1 − c) a aᵀ for a unit axis a (Eq. 7, Rodrigues)."""
    one_c = 1 - c
    ax, ay, az = a
    return [[c + one_c * ax * ax, one_c * ax * ay - s * az, one_c * ax * az + s * ay],
            [one_c * ay * ax + s * az, c + one_c * ay * ay, one_c * ay * az - s * ax],
            [one_c * az * ax - s * ay, one_c * az * ay + s * ax, c + one_c * az * az]]


def _motion_cross(v, m):
    """(ω, v) × (ω', v') = (ω × ω', ω × v' + v × ω') (the rate of a motion fixed in a moving body)."""
    return (_cross(v[0], m[0]), _add(_cross(v[0], m[1]), _cross(v[1], m[0])))


def _force_cross(v, f):
    """(ω, v) ×* (n, f) = (ω × n + v × f, ω × f) (the rate of a momentum carried by a moving body)."""
    return (_add(_cross(v[0], f[0]), _cross(v[1], f[1])), _cross(v[0], f[1]))


class _Inertia:
    """The mass and inertia of a body (or a composite) about the inertial origin: with h = m x (first
    moment) and Ĵ = J_C − m x̃ x̃ (rotational inertia about the origin), the momentum of a motion
    (ω, v_O) is (Ĵ ω + h × v_O, m v_O − h × ω)."""

    __slots__ = ("m", "h", "J")

    def __init__(self, m, h, J):
        self.m, self.h, self.J = m, h, J

    def __add__(self, other: "_Inertia") -> "_Inertia":
        return _Inertia(self.m + other.m, _add(self.h, other.h),
                        [[self.J[i][k] + other.J[i][k] for k in range(3)] for i in range(3)])

    def times(self, v):
        w, vo = v
        return (_add(_matvec(self.J, w), _cross(self.h, vo)), _sub(_scale(self.m, vo), _cross(self.h, w)))


def _body_inertia(m, J_body, R, x) -> _Inertia:
    """I^(α) about the origin from m^(α), J^(α) (body axes, about C^(α)), R^(α) and x^(α)."""
    RJ = _matmul(R, J_body)
    h = _scale(m, x)
    # Ĵ = R J Rᵀ − m x̃ x̃ = R J Rᵀ + m (|x|² I − x xᵀ), symmetric: the upper triangle is computed
    xx = _dot(x, x)
    J = [[None] * 3 for _ in range(3)]
    for i in range(3):
        for k in range(i, 3):
            J[i][k] = J[k][i] = (RJ[i][0] * R[k][0] + RJ[i][1] * R[k][1] + RJ[i][2] * R[k][2]
                                 + ((xx - x[i] * x[i]) if i == k else -x[i] * x[k]) * m)
    return _Inertia(m, h, J)


# ----------------------------------------------------------------------------- the tree


@dataclass
class TreeBody:
    """One body α of the tree with its joint's constants as numbers (3D components)."""

    name: str
    kind: str  # "free" | "spherical" | "revolute" | "prismatic" | "fixed"
    parent: int  # index of the parent body, −1 for the inertial frame
    q_index: list[int]  # positions of its coordinates in q
    u_index: list[int]  # positions of its speeds in u
    mass: float = 0.0
    inertia: list = field(default_factory=lambda: [[0.0] * 3 for _ in range(3)])
    location: list = field(default_factory=lambda: [0.0] * 3)
    cm_offset: list = field(default_factory=lambda: [0.0] * 3)
    axis: list = field(default_factory=lambda: [0.0, 0.0, 1.0])
    R0: list | None = None  # constant rotation (revolute/prismatic orientation, fixed rotation)


@dataclass
class Tree:
    """The numbers of a model's tree, for one parameter set."""

    bodies: list[TreeBody]
    n_u: int
    gravity: list
    dim: int
    #: speed-level parent: the speed whose joint carries speed k's joint (−1 at the root)
    lam: list[int]
    #: (speed index, actuator name) of each actuator, in the model's order
    actuators: list[tuple[int, object]] = field(default_factory=list)


def _num(e, values: Mapping, where: str = "a constant") -> float:
    v = sp.sympify(e).xreplace(values)
    try:
        return float(v)
    except TypeError:
        raise RecursiveError(f"{where}: {e} needs values of the parameters {sorted(map(str, v.free_symbols))}") from None


def _check_supported(model: Model) -> None:
    where = f"model {model.name!r}"
    if model.prescriptions:
        raise RecursiveError(f"{where}: the recursive path has no prescribed coordinates "
                             f"({', '.join(str(q) for q in model.prescriptions)}); use the explicit Eq. 61")
    state = set(model.coordinates) | set(model.speeds) | {t}
    for b in model.bodies:
        consts = [b.mass, *b.inertia, *b.location, *b.cm_offset]
        for M in (b.orientation, b.fixed_rotation):
            if M is not None:
                consts += list(M)
        bad = set().union(*(sp.sympify(c).free_symbols for c in consts)) & state
        if bad:
            raise RecursiveError(f"{where}, body {b.name!r}: constants depend on {sorted(map(str, bad))}")
    if model.gravity is not None and model.gravity.free_symbols & state:
        raise RecursiveError(f"{where}: gravity depends on the state")


def tree_of(model: Model, p: Mapping[str, float] | None = None, constant: Callable | None = None) -> Tree:
    """The tree of ``model`` with the parameters ``p`` (by name; default: the model's defaults).

    ``constant``: with it, the parameters stay symbols and every constant that holds one is
    ``constant(expr)`` (generated code evaluating it at run time); the others are floats."""
    _check_supported(model)
    if constant is not None:
        p = {}
    p = dict(model.default_parameters if p is None else p)
    values = {s: p[s.name] for s in model.parameters if s.name in p}
    d = model.dim
    qpos = {s: i for i, s in enumerate(model.coordinates)}
    upos = {s: i for i, s in enumerate(model.speeds)}
    index = {b.name: k for k, b in enumerate(model.bodies)}

    where = f"model {model.name!r}"

    def num(e) -> float:
        if constant is not None:
            e = sp.sympify(e)
            return constant(e) if e.free_symbols else float(e)
        return _num(e, values, where)

    def vec(v):
        out = [num(c) for c in v]
        return out + [0.0] * (3 - len(out))

    def mat(M):
        if M is None:
            return None
        if d == 2:
            c, s = num(M[0, 0]), num(M[1, 0])
            return [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
        return [[num(M[i, k]) for k in range(3)] for i in range(3)]

    bodies = []
    for b in model.bodies:
        where = f"model {model.name!r}, body {b.name!r}"
        j = b.joint
        kind = {Free: "free", Spherical: "spherical", Revolute: "revolute", Prismatic: "prismatic",
                Fixed: "fixed"}[type(j)]
        J = ([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, num(b.inertia[0, 0])]] if d == 2
             else [[num(b.inertia[i, k]) for k in range(3)] for i in range(3)])
        tb = TreeBody(b.name, kind, index[b.parent] if b.parent is not None else -1,
                      [qpos[c] for c in b.coordinates], [upos[u] for u in b.speeds],
                      num(b.mass), J, vec(b.location), vec(b.cm_offset))
        if kind in ("revolute", "prismatic"):
            tb.axis = [0.0, 0.0, 1.0] if (d == 2 and kind == "revolute") else vec(b.axis)
            tb.R0 = mat(b.orientation)
        elif kind == "fixed":
            tb.R0 = mat(b.fixed_rotation)
        bodies.append(tb)
    lam, last = [], {}
    for k, tb in enumerate(bodies):
        a = tb.parent
        while a >= 0 and not bodies[a].u_index:
            a = bodies[a].parent
        up = last.get(a, -1) if a >= 0 else -1
        for u in tb.u_index:
            lam.append(up)
            up = u
        last[k] = up if tb.u_index else last.get(a, -1)
    if any(up >= k for k, up in enumerate(lam)):  # pragma: no cover - parents are added before children
        raise RecursiveError(f"model {model.name!r}: speeds are not in tree order")
    acts = []
    for a in model.actuators:
        b = model.body(a.body)
        acts.append((upos[b.speeds[0]], a.symbol.name))
    where = f"model {model.name!r}, gravity"
    g = vec(model.gravity) if model.gravity is not None else [0.0, 0.0, 0.0]
    return Tree(bodies, len(model.speeds), g, d, lam, acts)


# ----------------------------------------------------------------------------- the passes


@dataclass
class _Kin:
    R: list
    x: list
    S: list  # the motions S_j of the body's own speeds, (n, v_O) pairs
    v: tuple  # (ω, v_O): the body's velocity
    c: tuple  # the velocity-product acceleration (u̇ = 0)
    inertia: _Inertia
    cj: tuple = None  # the joint's own part of c (c = c^(p) + cj)


def kinematics_pass(tree: Tree, q: Sequence, u: Sequence, cos: Callable, sin: Callable) -> list[_Kin]:
    """Forward pass: E^(α) = E^(p) E^(α/p), the columns S_j of [B], velocities and their rates
    (the velocity-product accelerations c include −g, as if the inertial frame accelerated upwards)."""
    out: list[_Kin] = []
    zero = q[0] * 0 if len(q) else 0.0
    z3 = [zero, zero, zero]
    eye = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    for b in tree.bodies:
        if b.parent >= 0:
            pk = out[b.parent]
            Rp, xp, vp, cp = pk.R, pk.x, pk.v, pk.c
        else:  # gravity as an upward acceleration −g of the inertial frame (Featherstone's device)
            Rp, xp, vp, cp = eye, [0.0, 0.0, 0.0], (z3, z3), (z3, [-g for g in tree.gravity])
        S: list = []
        if b.kind == "free":
            if tree.dim == 3:
                x = [q[i] for i in b.q_index[:3]]
                R = [[q[b.q_index[3 + 3 * i + k]] for k in range(3)] for i in range(3)]
            else:
                x = [q[b.q_index[0]], q[b.q_index[1]], 0.0]
                th = q[b.q_index[2]]
                c, s = cos(th), sin(th)
                R = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
            nlin = tree.dim
            for i in range(nlin):
                S.append(([0.0, 0.0, 0.0], [1.0 if k == i else 0.0 for k in range(3)]))
            axes = range(3) if tree.dim == 3 else (2,)
            for i in axes:
                n = _column(R, i)
                S.append((n, _cross(x, n)))
            uu = [u[i] for i in b.u_index]
            xdot = uu[:nlin] + [0.0] * (3 - nlin)
            w = [zero, zero, zero]
            for sj, ui in zip(S[nlin:], uu[nlin:]):
                w = _add(w, _scale(ui, sj[0]))
            v = (w, _add(xdot, _cross(x, w)))
            c = cj = ([0.0, 0.0, 0.0], _sub(_cross(xdot, w), tree.gravity))
        else:
            if b.kind == "revolute":
                th = q[b.q_index[0]]
                Rrel = _rotation_about(b.axis, cos(th), sin(th))
                if b.R0 is not None:
                    Rrel = _matmul(b.R0, Rrel)
                P = _add(xp, _matvec(Rp, b.location))
                R = _matmul(Rp, Rrel)
                x = _add(P, _matvec(R, b.cm_offset))
                n = _matvec(R, b.axis)
                S.append((n, _cross(P, n)))
            elif b.kind == "prismatic":
                d = q[b.q_index[0]]
                Rrel = b.R0 if b.R0 is not None else eye
                R = _matmul(Rp, Rrel)
                n = _matvec(R, b.axis)
                s_rel = _add(b.location, _matvec(Rrel, _add(_scale(d, b.axis), b.cm_offset)))
                x = _add(xp, _matvec(Rp, s_rel))
                S.append(([0.0, 0.0, 0.0], n))
            elif b.kind == "spherical":
                Rrel = [[q[b.q_index[3 * i + k]] for k in range(3)] for i in range(3)]
                P = _add(xp, _matvec(Rp, b.location))
                R = _matmul(Rp, Rrel)
                x = _add(P, _matvec(R, b.cm_offset))
                for i in range(3):
                    n = _column(R, i)
                    S.append((n, _cross(P, n)))
            else:  # fixed
                Rrel = b.R0 if b.R0 is not None else eye
                R = _matmul(Rp, Rrel)
                x = _add(xp, _matvec(Rp, _add(b.location, _matvec(Rrel, b.cm_offset))))
            vj = (z3, z3)
            for sj, i in zip(S, b.u_index):
                vj = (_add(vj[0], _scale(u[i], sj[0])), _add(vj[1], _scale(u[i], sj[1])))
            v = (_add(vp[0], vj[0]), _add(vp[1], vj[1]))
            cj = _motion_cross(v, vj)
            c = (_add(cp[0], cj[0]), _add(cp[1], cj[1]))
            if b.parent < 0:  # the joint's part includes the root's −g
                cj = c
        out.append(_Kin(R, x, S, v, c, _body_inertia(b.mass, b.inertia, R, x), cj))
    return out


def _spatial_dot(S, f):
    return _dot(S[0], f[0]) + _dot(S[1], f[1])


def bias_pass(tree: Tree, kin: list[_Kin], udot: Sequence | None = None, loads=None) -> list:
    """Backward pass (recursive Newton–Euler): S_jᵀ Σ_subtree (rate of momentum − loads).

    With u̇ = 0 this is N* q̇ − F* (without the actuators); with u̇ it is M* u̇ + N* q̇ − F*.
    ``loads``: extra (moment about the origin, force) pairs by body index (inertial components).
    """
    n = len(tree.bodies)
    acc = [kb.c for kb in kin]
    f: list = [None] * n
    if udot is not None:  # accelerations accumulate down the tree: a^(α) = a^(p) + c_joint + S u̇
        acc = []
        for k, (b, kb) in enumerate(zip(tree.bodies, kin)):
            ap = acc[b.parent] if b.parent >= 0 else None
            a = kb.c
            sa = ([0.0, 0.0, 0.0], [0.0, 0.0, 0.0])
            for sj, i in zip(kb.S, b.u_index):
                sa = (_add(sa[0], _scale(udot[i], sj[0])), _add(sa[1], _scale(udot[i], sj[1])))
            if b.parent >= 0:
                # kb.c holds the parent's c plus this joint's; add the parent's S u̇ part
                a = (_add(a[0], _sub(ap[0], kin[b.parent].c[0])), _add(a[1], _sub(ap[1], kin[b.parent].c[1])))
            acc.append((_add(a[0], sa[0]), _add(a[1], sa[1])))
    for k, (b, kb) in enumerate(zip(tree.bodies, kin)):
        I = kb.inertia
        h = I.times(kb.v)
        Ia = I.times(acc[k])
        vx = _force_cross(kb.v, h)  # (the gravity forces are in I a: the frame accelerates by −g)
        fk = (_add(Ia[0], vx[0]), _add(Ia[1], vx[1]))
        if loads is not None and loads[k] is not None:
            fk = (_sub(fk[0], loads[k][0]), _sub(fk[1], loads[k][1]))
        f[k] = fk
    tau: list = [0.0] * tree.n_u
    for k in range(n - 1, -1, -1):
        b, kb = tree.bodies[k], kin[k]
        for sj, i in zip(kb.S, b.u_index):
            tau[i] = _spatial_dot(sj, f[k])
        if b.parent >= 0:
            fp = f[b.parent]
            f[b.parent] = (_add(fp[0], f[k][0]), _add(fp[1], f[k][1]))
    return tau


def mass_pass(tree: Tree, kin: list[_Kin]) -> list[list]:
    """M* by composite bodies: Ic^(α) = I^(α) + Σ_children Ic, M*_ij = S_iᵀ Ic S_j (i above j)."""
    n = len(tree.bodies)
    Ic = [kb.inertia for kb in kin]
    zero = 0.0
    M = [[zero] * tree.n_u for _ in range(tree.n_u)]
    for k in range(n - 1, -1, -1):
        b = tree.bodies[k]
        if b.parent >= 0:
            Ic[b.parent] = Ic[b.parent] + Ic[k]
    for k in range(n):
        b, kb = tree.bodies[k], kin[k]
        for sj, j in zip(kb.S, b.u_index):
            F = Ic[k].times(sj)
            for si, i in zip(kb.S, b.u_index):
                if i <= j:
                    M[i][j] = M[j][i] = _spatial_dot(si, F)
            a = b.parent
            while a >= 0:
                for si, i in zip(kin[a].S, tree.bodies[a].u_index):
                    M[i][j] = M[j][i] = _spatial_dot(si, F)
                a = tree.bodies[a].parent
    return M


def _inertia6(I: _Inertia) -> list[list]:
    """The 6×6 matrix of I about the origin, acting on (ω, v_O): [[Ĵ, h̃], [−h̃, m 1]]."""
    m, (hx, hy, hz), J = I.m, I.h, I.J
    z = 0.0
    return [[J[0][0], J[0][1], J[0][2], z, -hz, hy],
            [J[1][0], J[1][1], J[1][2], hz, z, -hx],
            [J[2][0], J[2][1], J[2][2], -hy, hx, z],
            [z, hz, -hy, m, z, z],
            [-hz, z, hx, z, m, z],
            [hy, -hx, z, z, z, m]]


def _mat6vec(A, s):
    return [A[i][0] * s[0] + A[i][1] * s[1] + A[i][2] * s[2] + A[i][3] * s[3] + A[i][4] * s[4] + A[i][5] * s[5]
            for i in range(6)]


def _dot6(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3] + a[4] * b[4] + a[5] * b[5]


def _check_pivot(D, b: TreeBody, i: int) -> None:
    """A pivot D_j that is a number (a float, or a constant the code generators folded) must be positive."""
    value = D if isinstance(D, (int, float)) else getattr(D, "c", None)
    if value is not None and not value > 0:
        when = "at this state" if isinstance(D, (int, float)) else "at every state"
        raise RecursiveError(f"M* is not positive definite {when}: speed {i} (the joint of body {b.name!r}) "
                             f"carries no inertia (its articulated inertia along the joint is {value:g})")


def articulated_pass(tree: Tree, kin: list[_Kin], tau: Sequence, loads=None, pivots: list | None = None) -> list:
    """Forward dynamics by the articulated-body recursion (Featherstone's ABA, inertial components):
    the tree's bodies from the leaves to the root give each joint its articulated inertia I^A and
    bias p^A; then, from the root, u̇_j = (τ_j − S_jᵀ p^A − U_jᵀ a′) / D_j. Linear in the bodies.
    ``tau``: the generalized forces on top of the modelled loads (the actuators' values by speed);
    ``loads`` as in :func:`bias_pass`; ``pivots`` (a list) receives every D_j (all positive exactly
    when M* is positive definite).
    A joint of several speeds (a free base, a ball joint) is a chain of one-speed joints through
    massless links, its velocity-product acceleration carried by the first."""
    n = len(tree.bodies)
    IA = [_inertia6(kb.inertia) for kb in kin]
    pA = []
    for k, kb in enumerate(kin):
        fv = _force_cross(kb.v, kb.inertia.times(kb.v))
        if loads is not None and loads[k] is not None:
            fv = (_sub(fv[0], loads[k][0]), _sub(fv[1], loads[k][1]))
        pA.append(fv[0] + fv[1])
    six = lambda m: m[0] + m[1]  # noqa: E731  (a motion or force pair as 6 numbers)
    store: dict = {}
    for k in range(n - 1, -1, -1):
        b, kb = tree.bodies[k], kin[k]
        Ia, pa = IA[k], pA[k]
        cols = list(zip(kb.S, b.u_index))
        for pos in range(len(cols) - 1, -1, -1):
            sj, i = cols[pos]
            S = six(sj)
            U = _mat6vec(Ia, S)
            D = _dot6(S, U)
            if pivots is not None:
                pivots.append(D)
            _check_pivot(D, b, i)
            inv = 1 / D
            u = tau[i] - _dot6(S, pa)
            W = [x * inv for x in U]
            Ia = [[Ia[r][c] - U[r] * W[c] if c >= r else None for c in range(6)] for r in range(6)]
            for r in range(6):
                for c in range(r):
                    Ia[r][c] = Ia[c][r]
            uD = u * inv
            store[i] = (S, U, inv, u)
            if pos == 0 and b.parent >= 0:
                cj = six(kb.cj)
                Iac = _mat6vec(Ia, cj)
                pa = [pa[r] + Iac[r] + U[r] * uD for r in range(6)]
            else:
                pa = [pa[r] + U[r] * uD for r in range(6)]
        if b.parent >= 0:  # a welded body passes its inertia on as it is
            P = b.parent
            IA[P] = [[IA[P][r][c] + Ia[r][c] for c in range(6)] for r in range(6)]
            pA[P] = [pA[P][r] + pa[r] for r in range(6)]
    udot: list = [0.0] * tree.n_u
    acc: list = [None] * n
    for k in range(n):
        b, kb = tree.bodies[k], kin[k]
        a = acc[b.parent] if b.parent >= 0 else [0.0] * 6
        a = [a[r] + x for r, x in enumerate(six(kb.cj))]  # a′ = a^(p) + c_j
        for i in b.u_index:
            S, U, inv, u = store[i]
            ui = (u - _dot6(U, a)) * inv
            udot[i] = ui
            a = [a[r] + S[r] * ui for r in range(6)]
        acc[k] = a
    return udot


def ltl_solve(lam: Sequence[int], M: list[list], h: list, sqrt: Callable) -> list:
    """Solve M u̇ = h with M = LᵀL following the tree (Featherstone's LTL; λ the speed parents)."""
    n = len(h)
    H = [row[:] for row in M]
    for k in range(n - 1, -1, -1):
        H[k][k] = sqrt(H[k][k])
        i = lam[k]
        while i >= 0:
            H[k][i] = H[k][i] / H[k][k]
            i = lam[i]
        i = lam[k]
        while i >= 0:
            j = i
            while j >= 0:
                H[i][j] = H[i][j] - H[k][i] * H[k][j]
                j = lam[j]
            i = lam[i]
    x = list(h)
    # Lᵀ L x = h: first Lᵀ y = h (from the leaves up), then L x = y (from the root down)
    for k in range(n - 1, -1, -1):
        x[k] = x[k] / H[k][k]
        i = lam[k]
        while i >= 0:
            x[i] = x[i] - H[k][i] * x[k]
            i = lam[i]
    for k in range(n):
        i = lam[k]
        while i >= 0:
            x[k] = x[k] - H[k][i] * x[i]
            i = lam[i]
        x[k] = x[k] / H[k][k]
    return x


# ----------------------------------------------------------------------------- float evaluation


class RecursiveModel:
    """M*, h = F* − N* q̇, u̇ and inverse dynamics of a model by the tree passes (floats).

    ``q`` and ``u`` as the other numeric backends take them (model order; a free base's x^(1), then
    R^(1) row-major); ``p`` a dict of parameter values by name (the model's defaults by default),
    including the actuators' values (``tau_<joint>``).
    """

    def __init__(self, model: Model):
        _check_supported(model)
        self.model = model
        self.coordinates = [s.name for s in model.coordinates]
        self.speeds = [s.name for s in model.speeds]
        self._trees: dict = {}
        self._loads = self._load_functions(model)

    @staticmethod
    def _load_functions(model: Model):
        if not model.loads:
            return None
        from ..kinematics import Kinematics

        kin = Kinematics(model)
        exprs = []
        for ld in model.loads:
            bk = kin[ld.body]
            k = bk.body.index - 1
            pad = lambda v: list(v) + [0] * (3 - len(v))  # noqa: E731
            if ld.kind == "force":
                point = pad(bk.x + bk.R * ld.point)
                F = pad(ld.vector)
                exprs.append((k, sp.Matrix(point).cross(sp.Matrix(F)), sp.Matrix(F)))
            else:
                Mv = (bk.R * ld.vector) if model.dim == 3 else ld.vector
                m3 = [0, 0, Mv[0]] if model.dim == 2 else list(Mv)
                exprs.append((k, sp.Matrix(m3), sp.zeros(3, 1)))
        args = [t, *model.coordinates, *model.speeds, *model.parameters]
        fn = sp.lambdify(args, [[list(a), list(b)] for _, a, b in exprs], "math")
        return [k for k, _, _ in exprs], fn, [s.name for s in model.parameters]

    def tree(self, p: Mapping[str, float] | None = None) -> Tree:
        key = tuple(sorted((p or {}).items()))
        tr = self._trees.get(key)
        if tr is None:
            tr = self._trees[key] = tree_of(self.model, p)
        return tr

    def _p(self, p):
        return dict(self.model.default_parameters if p is None else p)

    def _ext(self, tr, t_val, q, u, p):
        if self._loads is None:
            return None
        ks, fn, names = self._loads
        vals = fn(t_val, *q, *u, *[p.get(n, 0.0) for n in names])
        out = [None] * len(tr.bodies)
        for k, (mo, fo) in zip(ks, vals):
            if out[k] is None:
                out[k] = ([0.0] * 3, [0.0] * 3)
            out[k] = (_add(out[k][0], mo), _add(out[k][1], fo))
        return out

    def mass_matrix(self, t_val, q, p=None):
        import numpy as np

        tr = self.tree(self._p(p))
        q = [float(v) for v in q]
        kin = kinematics_pass(tr, q, [0.0] * tr.n_u, math.cos, math.sin)
        return np.array(mass_pass(tr, kin), dtype=float)

    def forcing(self, t_val, q, u, p=None):
        """h = F* − N* q̇ (Eq. 61's right side with the velocity terms moved over)."""
        import numpy as np

        p = self._p(p)
        tr = self.tree(p)
        q, u = [float(v) for v in q], [float(v) for v in u]
        kin = kinematics_pass(tr, q, u, math.cos, math.sin)
        tau = bias_pass(tr, kin, None, self._ext(tr, t_val, q, u, p))
        h = [-x for x in tau]
        for i, name in tr.actuators:
            h[i] += float(p[name])
        return np.array(h, dtype=float)

    def accelerations(self, t_val, q, u, p=None):
        """u̇ by the articulated-body recursion (linear in the bodies)."""
        import numpy as np

        p = self._p(p)
        tr = self.tree(p)
        q, u = [float(v) for v in q], [float(v) for v in u]
        kin = kinematics_pass(tr, q, u, math.cos, math.sin)
        tau = [0.0] * tr.n_u
        for i, name in tr.actuators:
            tau[i] += float(p[name])
        return np.array(articulated_pass(tr, kin, tau, self._ext(tr, t_val, q, u, p)), dtype=float)

    def accelerations_by_factorisation(self, t_val, q, u, p=None):
        """u̇ from M* u̇ = h, M* by composite bodies and factorised along the tree (M* = LᵀL)."""
        import numpy as np

        p = self._p(p)
        tr = self.tree(p)
        q, u = [float(v) for v in q], [float(v) for v in u]
        kin = kinematics_pass(tr, q, u, math.cos, math.sin)
        h = [-x for x in bias_pass(tr, kin, None, self._ext(tr, t_val, q, u, p))]
        for i, name in tr.actuators:
            h[i] += float(p[name])
        M = mass_pass(tr, kin)
        return np.array(ltl_solve(tr.lam, M, h, math.sqrt), dtype=float)

    def inverse_dynamics(self, t_val, q, u, u_dot, p=None):
        """τ = M* u̇ − h: the generalized forces on top of the modelled loads (the other backends' meaning)."""
        import numpy as np

        p = self._p(p)
        tr = self.tree(p)
        q, u = [float(v) for v in q], [float(v) for v in u]
        kin = kinematics_pass(tr, q, u, math.cos, math.sin)
        tau = bias_pass(tr, kin, [float(v) for v in u_dot], self._ext(tr, t_val, q, u, p))
        for i, name in tr.actuators:
            tau[i] -= float(p[name])
        return np.array(tau, dtype=float)
