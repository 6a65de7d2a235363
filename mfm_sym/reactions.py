"""Joint reaction forces: what [B] projects away, from the motion by Newton–Euler, leaf to root.

Hamilton's principle gives {δX̃}ᵀ({Ḣ} + [D]{H} − {Q}) = 0 (Eq. 59) only for the virtual
displacements the joints allow, {δX̃} = [B]{δq} (Eq. 53); so {Ḣ} + [D]{H} − {Q} is not zero but
the column of the loads the joints exert, which [B]ᵀ removes (Eq. 61). Body by body, with the
accelerations ẍ_C^(α) = d/dt ẋ_C^(α) (inertial) and ω̇^(α) (body) of {Ẍ} = [B]{q̈} + [Ḃ]{q̇}, the
Newton–Euler residuals

    r_F^(α) = m^(α) ẍ_C^(α) − F^(α)                                (inertial components)
    r_M^(α) = J^(α) ω̇^(α) + ω̃^(α) J^(α) ω^(α) − M^(α)            (body components, about C^(α))

(F^(α), M^(α): the applied loads of Eq. 54 without the motors) are the loads of the joints on
body α: its own joint's load λ^(α) = (f^(α), n^(α)) and, with the opposite sign, those of its
children c. So, from the leaves to the root,

    f^(α) = r_F^(α) + Σ_c f^(c)
    n^(α) = r_M^(α) + c^(α) × ((R^(α))ᵀ f^(α)) + Σ_c [R^(c/α) n^(c) + ℓ^(c) × ((R^(α))ᵀ f^(c))]

where c^(α) is the child's ``cm_offset`` (the joint point P^(α) sits at −c^(α) from C^(α), body
components) and ℓ^(c) = s^(c/α) − R^(c/α) c^(c) the joint point of child c seen from C^(α)
(components of α: the child's ``location``, plus the travel of a prismatic joint).

Conventions of the result: λ^(α) is the load that the parent of α (or the ground) exerts on α
through joint α, the moment taken about the joint point P^(α); the parent receives −λ^(α). It is
everything the joint transmits — the constraint load and, along the joint's free directions,
the drive: a motor's torque, the torque a prescribed motion needs, or zero for an undriven joint
(:attr:`JointReaction.drive`, the components along the joint's axis; Pinocchio's τ = Sᵀ f). This
is Pinocchio's ``data.f[i]`` after ``rnea``, expressed in the child frame. A free base has no
joint and is left out. In 2D the moment is the scalar about e3.

>>> from mfm_sym import derive, models
>>> dm = derive(models.planar_pendulum())
>>> lam = dm.reaction_forces(0.0, [0.0], [0.0], {"m": 2.0, "J": 0.1, "l": 0.5, "g": 10.0})["bob"]
>>> [round(float(v), 9) + 0.0 for v in lam.force_inertial]   # hanging at rest: the pivot carries the weight
[0.0, 20.0]
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

import sympy as sp

from .lie.symbolic import tilde
from .model import Free, Model, ModelError, Prismatic, Revolute, Spherical, t
from .model import acceleration_symbol as _acceleration

__all__ = ["JointReactionExpressions", "JointReaction", "ReactionForces", "reaction_expressions",
           "reaction_forces"]


@dataclass
class JointReactionExpressions:
    """λ^(α) of one joint as sympy expressions of t, q, q̇, q̈ and the parameters."""

    body: str
    index: int
    joint: str  #: "revolute", "prismatic", "spherical" or "fixed"
    force: sp.Matrix  #: f^(α), inertial components
    moment: sp.Matrix  #: n^(α) about the joint point, components of body α
    R: sp.Matrix  #: R^(α)
    directions: sp.Matrix  #: the joint's free directions S, columns in body-α components of (f, n)


def _cross(a: sp.Matrix, b: sp.Matrix) -> sp.Matrix:
    if len(a) == 2:
        return sp.Matrix([a[0] * b[1] - a[1] * b[0]])
    return a.cross(b)


def _applied_loads(dm) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
    """(F^(α) inertial, M^(α) body about C^(α)) of gravity and the model's loads, without the motors
    (a motor's torque is part of what its joint transmits)."""
    m, kin = dm.model, dm.kinematics
    d, r = m.dim, m.rot_dim
    out = {b.name: [sp.zeros(d, 1), sp.zeros(r, 1)] for b in m.bodies}
    for b in m.bodies:
        if m.gravity is not None:
            out[b.name][0] += b.mass * m.gravity
    for ld in m.loads:
        if ld.kind == "force":
            out[ld.body][0] += ld.vector
            if any(c != 0 for c in ld.point):
                out[ld.body][1] += _cross(ld.point, kin[ld.body].R.T * ld.vector)
        else:
            out[ld.body][1] += ld.vector
    return {n: (F, M) for n, (F, M) in out.items()}


def _directions(b, d: int, r: int) -> sp.Matrix:
    """S: the free directions of a joint as columns of (force; moment) in body components."""
    j = b.joint
    if isinstance(j, Revolute):
        col = sp.zeros(d + r, 1)
        if d == 2:
            col[2] = 1
        else:
            col[d:, 0] = b.axis
        return col
    if isinstance(j, Prismatic):
        col = sp.zeros(d + r, 1)
        col[:d, 0] = b.axis
        return col
    if isinstance(j, Spherical):
        return sp.zeros(d, 3).col_join(sp.eye(3))
    return sp.zeros(d + r, 0)


def reaction_expressions(dm) -> list[JointReactionExpressions]:
    """λ^(α) = (f^(α), n^(α)) of every joint, symbolically, from Newton–Euler leaf to root (see the
    module docstring); q̈ appears as the symbols of :func:`mfm_sym.model.acceleration_symbol`
    (θ̈ as ``theta_ddot``, ω̇ as ``omega1_1_dot``)."""
    m, kin = dm.model, dm.kinematics
    d, r = m.dim, m.rot_dim
    qdd = sp.Matrix([_acceleration(u) for u in m.speeds])
    acc = kin.B * qdd + kin.Bdot_qdot  # {Ẍ} = [B]{q̈} + [Ḃ]{q̇}
    loads = _applied_loads(dm)
    lam: dict[str, tuple[sp.Matrix, sp.Matrix]] = {}
    out: list[JointReactionExpressions] = []
    for b, bk in reversed(list(zip(m.bodies, kin.bodies))):
        rows = kin.body_rows(b.name)
        a_lin, a_ang = acc[rows, :][:d, :], acc[rows, :][d:, :]
        F, M = loads[b.name]
        f = b.mass * a_lin - F
        n = b.inertia * a_ang - M
        if d == 3:
            n += tilde(bk.omega) * (b.inertia * bk.omega)
        for c in m.children(b.name):
            fc, nc = lam[c.name]
            f += fc
            ck = kin[c.name]
            joint_point = ck.s_rel - ck.R_rel * c.cm_offset  # ℓ^(c): P^(c) from C^(α), moves with a prismatic joint
            n += (nc if d == 2 else ck.R_rel * nc) + _cross(joint_point, bk.R.T * fc)
        n += _cross(b.cm_offset, bk.R.T * f)
        lam[b.name] = (f, n)
        if isinstance(b.joint, Free):
            continue
        kind = type(b.joint).__name__.lower()
        out.append(JointReactionExpressions(b.name, b.index, kind, f, n, bk.R, _directions(b, d, r)))
    return out[::-1]


@dataclass
class JointReaction:
    """λ^(α) of one joint at one state (arrays (k,)) or a batch (arrays (N, k)), see the module docstring."""

    body: str
    joint: str
    force: Any  #: f^(α), components of the child frame
    moment: Any  #: n^(α) about the joint point, components of the child frame
    force_inertial: Any  #: f^(α), inertial components
    moment_inertial: Any  #: n^(α) about the joint point, inertial components
    drive: Any  #: Sᵀλ: the components along the joint's free directions (motor, prescription, or 0)

    def moment_about(self, point) -> Any:
        """The moment of λ^(α) about another point of the child, given from the joint point in
        child components (e.g. a bearing below the joint): n + (P^(α) − point) × f, child components."""
        import numpy as np

        arm = -np.asarray(point, dtype=float)
        if np.shape(self.force)[-1] == 2:
            f = np.asarray(self.force)
            return self.moment + (arm[0] * f[..., 1:2] - arm[1] * f[..., 0:1])
        return self.moment + np.cross(arm, self.force)


class ReactionForces:
    """λ^(α) of a derived model, numerically: the body quantities (m, J, c, ẍ_C, ω̇, ω, R^(α), R^(α/p),
    ℓ, F, M) are lambdified body by body (built on first use) and the leaf-to-root sums of the module
    docstring run in numpy, so the expressions never nest one body's load inside its parent's."""

    def __init__(self, dm):
        self.dm = dm
        self.model: Model = dm.model

    @cached_property
    def expressions(self) -> list[JointReactionExpressions]:
        """The symbolic λ^(α) (:func:`reaction_expressions`; for display and small models)."""
        return reaction_expressions(self.dm)

    @cached_property
    def _function(self):
        from .progress import stage

        m, kin = self.model, self.dm.kinematics
        sub = {}
        for q, pr in m.prescriptions.items():
            u = m.speed_of(q)
            sub.update({q: pr.angle, u: pr.rate, _acceleration(u): pr.acceleration})
        qdd = sp.Matrix([_acceleration(u) for u in m.speeds])
        acc = kin.B * qdd + kin.Bdot_qdot  # {Ẍ} = [B]{q̈} + [Ḃ]{q̇}
        loads = _applied_loads(self.dm)
        entries = []
        for b, bk in zip(m.bodies, kin.bodies):
            rows = acc[kin.body_rows(b.name), :]
            F, M = loads[b.name]
            joint_point = bk.s_rel - bk.R_rel * b.cm_offset
            entries += [b.mass, *b.inertia, *b.cm_offset, *rows, *bk.omega, *bk.R, *bk.R_rel, *joint_point, *F, *M]
        self._width = len(entries) // len(m.bodies)
        entries = [sp.sympify(x).xreplace(sub) for x in entries]
        args = [t, *m.free_coordinates, *m.free_speeds, *[_acceleration(u) for u in m.free_speeds], *m.parameters]
        stray = set().union(*(x.free_symbols for x in entries)) - set(args)
        if stray:  # pragma: no cover - a prescription is checked when it is made
            raise ModelError(f"model {m.name!r}: reaction forces still contain {sorted(map(str, stray))}")
        with stage(f"model {m.name!r}: lambdify the body accelerations for the joint reactions"):
            return sp.lambdify(args, entries, modules="math", cse=True)

    def _recursion(self, rows):
        """The leaf-to-root sums (module docstring) on a batch: {body: (f inertial, n body, R)}."""
        import numpy as np

        m = self.model
        d, r = m.dim, m.rot_dim
        N = len(rows)
        sizes = [("m", 1), ("J", r * r), ("c", d), ("a", d), ("alpha", r), ("w", r), ("R", d * d),
                 ("Rrel", d * d), ("ell", d), ("F", d), ("M", r)]
        body = {}
        for k, b in enumerate(m.bodies):
            col, vals = k * self._width, {}
            for key, n in sizes:
                vals[key] = rows[:, col:col + n]
                col += n
            vals["J"] = vals["J"].reshape(N, r, r)
            vals["R"], vals["Rrel"] = vals["R"].reshape(N, d, d), vals["Rrel"].reshape(N, d, d)
            body[b.name] = vals

        def cross(a, c):
            return a[:, :1] * c[:, 1:2] - a[:, 1:2] * c[:, :1] if d == 2 else np.cross(a, c)

        def body_of(R, v):  # (R)ᵀ v
            return np.einsum("nji,nj->ni", R, v)

        lam = {}
        for b in reversed(m.bodies):
            v = body[b.name]
            f = v["m"] * v["a"] - v["F"]
            n = np.einsum("nij,nj->ni", v["J"], v["alpha"]) - v["M"]
            if d == 3:
                n += np.cross(v["w"], np.einsum("nij,nj->ni", v["J"], v["w"]))
            for c in m.children(b.name):
                fc, nc = lam[c.name]
                f = f + fc
                nc_here = nc if d == 2 else np.einsum("nij,nj->ni", body[c.name]["Rrel"], nc)
                n = n + nc_here + cross(body[c.name]["ell"], body_of(v["R"], fc))
            n = n + cross(v["c"], body_of(v["R"], f))
            lam[b.name] = (f, n)
        return {b.name: (*lam[b.name], body[b.name]["R"]) for b in m.bodies}

    def __call__(self, t_val, q, u, p, u_dot=None) -> dict[str, JointReaction]:
        import numpy as np

        dm, m = self.dm, self.model
        num = dm.numeric
        # shapes and values checked as for every numeric function (StateError names what and where)
        Q = num._array(q, len(dm.coordinates), "q", dm.coordinates)
        U = num._array(u, len(dm.speeds), "u", dm.speeds)
        T = np.asarray(t_val, dtype=float).reshape(-1)
        batched = np.ndim(q) == 2 or np.ndim(u) == 2 or np.ndim(t_val) == 1 or np.ndim(u_dot) == 2
        A = None if u_dot is None else num._array(u_dot, len(dm.speeds), "u_dot", dm.speeds)
        N = max(len(X) for X in (Q, U, T) + ((A,) if A is not None else ()))
        try:
            Q, U, T = (np.broadcast_to(X, (N,) + X.shape[1:]) for X in (Q, U, T))
            A = None if A is None else np.broadcast_to(A, (N, A.shape[1]))
        except ValueError:
            raise ModelError(f"reaction_forces({m.name!r}): t, q, u and u_dot hold different numbers of states "
                             f"({len(T)}, {len(Q)}, {len(U)}{'' if A is None else f', {len(A)}'})") from None
        if not np.all(np.isfinite(T)):
            raise ModelError(f"reaction_forces({m.name!r}): t holds values that are not finite")
        if A is None:
            A = np.atleast_2d(dm.accelerations(T, Q, U, p)) if dm.speeds else np.zeros((N, 0))
        f = self._function
        rows = np.array([f(tv, *qv, *uv, *av, *num.parameter_vector(p, float(tv)))
                         for tv, qv, uv, av in zip(T.tolist(), Q.tolist(), U.tolist(), A.tolist())], dtype=float)
        lam = self._recursion(rows.reshape(N, -1))
        d, r = m.dim, m.rot_dim
        out: dict[str, JointReaction] = {}
        for b in m.bodies:
            if isinstance(b.joint, Free):
                continue
            fi, n, R = lam[b.name]
            fb = np.einsum("nji,nj->ni", R, fi)  # (R^(α))ᵀ f
            ni = n if d == 2 else np.einsum("nij,nj->ni", R, n)
            S = np.array(_directions(b, d, r).tolist(), dtype=float).reshape(d + r, -1)
            drive = np.concatenate([fb, n], axis=1) @ S
            parts = (fb, n, fi, ni, drive)
            if not batched:
                parts = tuple(x[0] for x in parts)
            out[b.name] = JointReaction(b.name, type(b.joint).__name__.lower(), *parts)
        return out


def reaction_forces(dm, t_val, q, u, p, u_dot=None) -> dict[str, JointReaction]:
    """Each joint's load λ^(α) on its child, by body name, at a state or a batch of states.

    ``t``, ``q``, ``u`` and ``p`` as for :meth:`DerivedModel.accelerations`; the accelerations are
    the equations of motion's (Eq. 61), or ``u_dot`` (free speeds) when given — then the loads are
    those of an inverse-dynamics problem (the drives take up whatever the motion needs).
    Prescribed joints follow their prescriptions. The lambdified function is built once per model.
    """
    rf = dm.__dict__.get("_reaction_forces")
    if rf is None:
        rf = dm.__dict__["_reaction_forces"] = ReactionForces(dm)
    return rf(t_val, q, u, p, u_dot)
