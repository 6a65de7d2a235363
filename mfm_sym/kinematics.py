"""Kinematics: E^(α), Ω^(α), ω^(α), ẋ^(α), the velocity list {Ẋ}, the B matrix and Ḃ.

Thesis section 3 (Eq. 6–34) and appendix F, for any tree of bodies:

* E^(α) = E^(parent) E^(α/parent) (Eq. 8, 21, 27);
* Ω^(α) = (E^(α))⁻¹ Ė^(α) = (E^(α/p))⁻¹ Ω^(p) E^(α/p) + (E^(α/p))⁻¹ Ė^(α/p), which in vector form is
  ω^(α) = (R^(α/p))ᵀ ω^(p) + ω^(α/p) (Eq. 22, 28) and the body-frame velocity
  v^(α) = (R^(α/p))ᵀ (v^(p) + ω̃^(p) s^(α/p) + ṡ^(α/p));
* ẋ^(α) = ẋ^(p) + R^(p) (ω̃^(p) s^(α/p) + ṡ^(α/p)) in inertial components (Eq. 23, 30);
* {Ẋ} = [B] {q̇} (Eq. 32), B = ∂{Ẋ}/∂{q̇} (every velocity is linear in q̇).

Time derivatives use the chain rule with the kinematic rates of every configuration symbol:
a joint angle's rate is its essential velocity, a free base's position rate is ẋ^(α), and its
rotation matrix obeys Ṙ^(α) = R^(α) ω̃^(α) (Eq. 67), and a spherical joint's relative rotation
Ṙ^(α/p) = R^(α/p) ω̃^(α/p).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import sympy as sp

from .lie.symbolic import frame_connection, rot2d, rot_axis, tilde
from .model import Body, Fixed, Free, Model, ModelError, Prismatic, Revolute, Spherical, t

__all__ = ["BodyKinematics", "Kinematics", "kinematics"]


@dataclass
class BodyKinematics:
    """The kinematic quantities of one body α (components as named in the thesis)."""

    body: Body
    R_rel: sp.Matrix  #: R^(α/p)
    s_rel: sp.Matrix  #: s^(α/p), parent components
    R: sp.Matrix  #: R^(α)
    x: sp.Matrix  #: x_C^(α), inertial components
    omega_rel: sp.Matrix  #: ω^(α/p), child components
    omega: sp.Matrix  #: ω^(α), body components
    v: sp.Matrix  #: (R^(α))ᵀ ẋ_C^(α), the upper-right block of Ω^(α)
    xdot: sp.Matrix  #: ẋ_C^(α), inertial components

    @property
    def E_rel(self) -> sp.Matrix:
        """E^(α/p) = [[R^(α/p), s^(α/p)], [0ᵀ, 1]] (Eq. 7, 20)."""
        return frame_connection(self.R_rel, self.s_rel)

    @property
    def E(self) -> sp.Matrix:
        """E^(α) = [[R^(α), x_C^(α)], [0ᵀ, 1]] (Eq. 6)."""
        return frame_connection(self.R, self.x)

    @property
    def omega_tilde(self) -> sp.Matrix:
        """ω̃^(α) (Eq. 13–14)."""
        return tilde(self.omega)

    @property
    def Omega(self) -> sp.Matrix:
        """Ω^(α) = (E^(α))⁻¹ Ė^(α) = [[ω̃^(α), (R^(α))ᵀ ẋ^(α)], [0ᵀ, 0]] (Eq. 11–12)."""
        n = len(self.x)
        W = sp.zeros(n + 1, n + 1)
        W[:n, :n] = self.omega_tilde
        W[:n, n] = self.v
        return W


class Kinematics:
    """All kinematics of a model; B and Ḃ are computed on first use."""

    def __init__(self, model: Model):
        if not model.bodies:
            raise ModelError(f"model {model.name!r} has no bodies")
        self.model = model
        self.dim = model.dim
        self.speeds: list[sp.Symbol] = model.speeds
        self.rates: dict[sp.Symbol, sp.Expr] = self._rates()
        self.bodies: list[BodyKinematics] = []
        by_name: dict[str, BodyKinematics] = {}
        for b in model.bodies:
            parent = by_name.get(b.parent) if b.parent is not None else None
            bk = self._body(b, parent)
            by_name[b.name] = bk
            self.bodies.append(bk)
        self._by_name = by_name

    def __getitem__(self, name: str) -> BodyKinematics:
        return self._by_name[name]

    # ------------------------------------------------------------------ time derivative
    def _rates(self) -> dict[sp.Symbol, sp.Expr]:
        rates: dict[sp.Symbol, sp.Expr] = {}
        for b in self.model.bodies:
            j = b.joint
            if isinstance(j, (Revolute, Prismatic)):
                rates[b.coordinates[0]] = b.speeds[0]
            elif isinstance(j, (Free, Spherical)):
                w = sp.Matrix(b.speeds[-self.model.rot_dim:])
                if isinstance(j, Free):
                    for xi, vi in zip(b.x, b.speeds[: self.dim]):
                        rates[xi] = vi
                if self.dim == 3:
                    Rdot = b.R * tilde(w)  # Eq. 67
                    for s, r in zip(b.R, Rdot):
                        rates[s] = r
                else:
                    rates[b.coordinates[-1]] = w[0]
        return rates

    def time_derivative(self, expr):
        """d/dt by the chain rule: ∂/∂t + Σ ∂/∂s · ṡ over configuration symbols s.

        Essential velocities are held constant, so for {Ẋ} = [B]{q̇} this gives [Ḃ]{q̇}.
        Works elementwise on matrices.
        """
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.time_derivative)
        expr = sp.sympify(expr)
        out = sp.diff(expr, t) if t in expr.free_symbols else sp.S.Zero
        for s in expr.free_symbols:
            r = self.rates.get(s)
            if r is not None:
                out += sp.diff(expr, s) * r
        return out

    # ------------------------------------------------------------------ one body
    def _relative(self, b: Body) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
        """(R^(α/p), s^(α/p), ω^(α/p)) of a revolute, prismatic, fixed or non-root spherical joint.

        Revolute: R^(α/p) = R0 Rot(a, q), ω^(α/p) = a q̇; prismatic: R^(α/p) = R0,
        s^(α/p) = location + R0 (a q + cm_offset); spherical: R^(α/p) held as a matrix with
        ω^(α/p) essential (Eq. 7, 17, 24).
        """
        d, r = self.dim, self.model.rot_dim
        j = b.joint
        R0 = b.orientation if b.orientation is not None else sp.eye(d)
        if isinstance(j, Revolute):
            q, u = b.coordinates[0], b.speeds[0]
            R_rel = R0 * (rot2d(q) if d == 2 else rot_axis(b.axis, q))
            w_rel = sp.Matrix([u]) if d == 2 else b.axis * u
            s_rel = b.location + R_rel * b.cm_offset
        elif isinstance(j, Prismatic):
            q = b.coordinates[0]
            R_rel = R0
            w_rel = sp.zeros(r, 1)
            s_rel = b.location + R0 * (b.axis * q + b.cm_offset)
        elif isinstance(j, Fixed):
            R_rel = b.fixed_rotation
            w_rel = sp.zeros(r, 1)
            s_rel = b.location + R_rel * b.cm_offset
        elif isinstance(j, Spherical):
            R_rel = b.R
            w_rel = sp.Matrix(b.speeds)
            s_rel = b.location + R_rel * b.cm_offset
        else:  # pragma: no cover - free roots are handled in _body
            raise AssertionError(type(j))
        return R_rel, s_rel, w_rel

    def _body(self, b: Body, p: BodyKinematics | None) -> BodyKinematics:
        d, r = self.dim, self.model.rot_dim
        j = b.joint
        if isinstance(j, Free):
            if any(c != 0 for c in b.cm_offset) or any(c != 0 for c in b.location):
                raise ModelError(f"body {b.name!r}: a Free joint's position is the centre of mass itself; "
                                 "give no location or cm_offset")
            R = b.R if d == 3 else rot2d(b.coordinates[-1])
            w = sp.Matrix(b.speeds[-r:])
            xdot = sp.Matrix(b.speeds[:d])
            return BodyKinematics(b, R, b.x, R, b.x, w, w, R.T * xdot, xdot)
        if isinstance(j, Spherical) and p is None:
            R = b.R
            w = sp.Matrix(b.speeds)
            x = b.location + R * b.cm_offset
            v = tilde(w) * b.cm_offset  # body components of ẋ
            return BodyKinematics(b, R, x, R, x, w, w, v, R * v)
        R_rel, s_rel, w_rel = self._relative(b)
        s_dot = self.time_derivative(s_rel)
        if p is None:  # joined to the inertial frame
            return BodyKinematics(b, R_rel, s_rel, R_rel, s_rel, w_rel, w_rel, R_rel.T * s_dot, s_dot)
        wp_tilde = tilde(p.omega)
        rel_vel = wp_tilde * s_rel + s_dot  # parent components
        omega = (p.omega + w_rel) if d == 2 else (R_rel.T * p.omega + w_rel)
        v = R_rel.T * (p.v + rel_vel)
        xdot = p.xdot + p.R * rel_vel
        return BodyKinematics(b, R_rel, s_rel, p.R * R_rel, p.x + p.R * s_rel, w_rel, omega, v, xdot)

    # ------------------------------------------------------------------ velocity lists and B
    @cached_property
    def Xdot(self) -> sp.Matrix:
        """{Ẋ} = {ẋ^(1); ω^(1); ẋ^(2); ω^(2); …} (Eq. 31)."""
        rows: list[sp.Expr] = []
        for bk in self.bodies:
            rows += list(bk.xdot) + list(bk.omega)
        return sp.Matrix(rows)

    @property
    def qdot(self) -> sp.Matrix:
        """{q̇}: the essential generalized velocities (Eq. 31)."""
        return sp.Matrix(self.speeds)

    @cached_property
    def B(self) -> sp.Matrix:
        """[B] = ∂{Ẋ}/∂{q̇} with {Ẋ} = [B]{q̇} (Eq. 32–33).

        {Ẋ} is linear and homogeneous in the essential velocities, so column j of B is {Ẋ} at
        q̇ = e_j: a substitution, several times faster than differentiating every entry.
        """
        X = self.Xdot
        zero = dict.fromkeys(self.speeds, sp.S.Zero)
        cols = [X.xreplace({**zero, u: sp.S.One}) for u in self.speeds]
        return sp.Matrix.hstack(*cols) if cols else sp.zeros(len(X), 0)

    def body_rows(self, name: str) -> slice:
        """Rows of {Ẋ} (and of B, M, D, Q) that belong to body ``name``."""
        k = self.dim + self.model.rot_dim
        i = self._by_name[name].body.index - 1
        return slice(k * i, k * (i + 1))

    def B_blocks(self) -> list[list[sp.Matrix]]:
        """B by blocks: rows (ẋ^(α), ω^(α)) of each body × columns (the speeds of each joint; a free
        base gives two column groups, ẋ^(α) and ω^(α)), as in Eq. 33."""
        cols = []
        c0 = 0
        for b in self.model.bodies:
            groups = [self.dim, len(b.speeds) - self.dim] if isinstance(b.joint, Free) else [len(b.speeds)]
            for n in groups:
                cols.append(slice(c0, c0 + n))
                c0 += n
        d, r = self.dim, self.model.rot_dim
        out = []
        for i in range(len(self.bodies)):
            base = (d + r) * i
            for rows in (slice(base, base + d), slice(base + d, base + d + r)):
                out.append([self.B[rows, cs] for cs in cols])
        return out

    @cached_property
    def Bdot_qdot(self) -> sp.Matrix:
        """[Ḃ]{q̇}: the velocity-product part of d/dt {Ẋ} (q̇ held constant).

        Built body by body down the tree, differentiating only each joint's own small terms
        (s^(α/p), R^(α/p), ω^(α/p)) and using Ṙ^(p) = R^(p) ω̃^(p): with ṡ and s̈ the rates of
        s^(α/p) and α^(p), a^(p) the parent's results,

            α^(α) = (Ṙ^(α/p))ᵀ ω^(p) + (R^(α/p))ᵀ α^(p) + ω̇^(α/p)
            a^(α) = a^(p) + R^(p) [ω̃^(p)(ω̃^(p) s + ṡ) + α̃^(p) s + ω̃^(p) ṡ + s̈]

        (in 2D α^(α) = α^(p) + ω̇^(α/p)) — the same as d/dt of the whole {Ẋ} by the chain rule,
        without differentiating the nested rotation products of deep bodies.
        """
        rows: list[sp.Expr] = []
        acc: dict[str, tuple[sp.Matrix, sp.Matrix]] = {}
        td = self.time_derivative
        for bk in self.bodies:
            b = bk.body
            p = self._by_name[b.parent] if b.parent is not None else None
            if p is None or isinstance(b.joint, (Free, Spherical)):
                a_lin, a_ang = td(bk.xdot), td(bk.omega)
            else:
                ap_lin, ap_ang = acc[p.body.name]
                s, s_dot = bk.s_rel, td(bk.s_rel)
                s_ddot = td(s_dot)
                Wp, Ap = tilde(p.omega), tilde(ap_ang)
                a_lin = ap_lin + p.R * (Wp * (Wp * s + s_dot) + Ap * s + Wp * s_dot + s_ddot)
                if self.dim == 2:
                    a_ang = ap_ang + td(bk.omega_rel)
                else:
                    a_ang = td(bk.R_rel).T * p.omega + bk.R_rel.T * ap_ang + td(bk.omega_rel)
            acc[b.name] = (a_lin, a_ang)
            rows += list(a_lin) + list(a_ang)
        return sp.Matrix(rows)

    @cached_property
    def B_dot(self) -> sp.Matrix:
        """[Ḃ] = d/dt [B] (with Ṙ = R ω̃ for a free base)."""
        return self.time_derivative(self.B)


def kinematics(model: Model) -> Kinematics:
    """The kinematics of ``model`` (see :class:`Kinematics`)."""
    return Kinematics(model)
