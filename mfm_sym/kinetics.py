"""Kinetics: [M], {Q}, {F*} = [B]ᵀ{Q}, Hamilton's principle and M* q̈ + N* q̇ = F* (Eq. 35–61).

With {H} = [M][B]{q̇} (Eq. 60) the principle of virtual work (Eq. 59) projected on the
essential virtual displacements {δq} (Eq. 53) gives

    [B]ᵀ[M][B] {q̈} + [B]ᵀ([M][Ḃ] + [D][M][B]) {q̇} = [B]ᵀ{Q}        (Eq. 61)

i.e. M* q̈ + N* q̇ = F*. The velocity term N* q̇ is assembled body by body as
Σ_α Bᵀ_α ([M_α][Ḃ]{q̇}_α + [D_α][M_α]{Ẋ}_α), which is the same product without forming N*.
"""

from __future__ import annotations

from functools import cached_property

import sympy as sp

from .kinematics import Kinematics
from .lie.symbolic import tilde
from .model import Model, Prismatic, Revolute
from .variations import D_matrix

__all__ = ["Kinetics"]


class Kinetics:
    """M, Q, D and the reduced matrices of Eq. 61 for a model's kinematics."""

    def __init__(self, kin: Kinematics):
        self.kin = kin
        self.model: Model = kin.model
        self.dim = kin.dim
        self.rot_dim = self.model.rot_dim

    # ------------------------------------------------------------------ Eq. 40, 49
    @cached_property
    def M(self) -> sp.Matrix:
        """[M] = diag(m^(1) I, J^(1), m^(2) I, J^(2), …) (Eq. 40)."""
        blocks = []
        for b in self.model.bodies:
            blocks += [b.mass * sp.eye(self.dim), b.inertia]
        return sp.diag(*blocks)

    @cached_property
    def D(self) -> sp.Matrix:
        """[D] = diag(0, ω̃^(1), 0, ω̃^(2), …) (Eq. 49)."""
        return D_matrix([bk.omega for bk in self.kin.bodies], self.dim)

    # ------------------------------------------------------------------ Eq. 54
    def _body_loads(self) -> dict[str, tuple[sp.Matrix, sp.Matrix]]:
        d, r = self.dim, self.rot_dim
        F = {b.name: sp.zeros(d, 1) for b in self.model.bodies}
        Mo = {b.name: sp.zeros(r, 1) for b in self.model.bodies}

        def moment_of(point: sp.Matrix, force_body: sp.Matrix) -> sp.Matrix:
            if d == 2:
                return sp.Matrix([point[0] * force_body[1] - point[1] * force_body[0]])
            return point.cross(force_body)

        g = self.model.gravity
        if g is not None:
            for b in self.model.bodies:
                F[b.name] += b.mass * g
        for ld in self.model.loads:
            bk = self.kin[ld.body]
            if ld.kind == "force":
                F[ld.body] += ld.vector
                if any(c != 0 for c in ld.point):
                    Mo[ld.body] += moment_of(ld.point, bk.R.T * ld.vector)
            else:
                Mo[ld.body] += ld.vector
        for act in self.model.actuators:
            b = self.model.body(act.body)
            bk = self.kin[b.name]
            tau = act.symbol
            if isinstance(b.joint, Revolute):
                n = sp.Matrix([1]) if d == 2 else b.axis
                Mo[b.name] += tau * n
                if b.parent is not None:
                    Mo[b.parent] -= tau * (n if d == 2 else bk.R_rel * n)
            elif isinstance(b.joint, Prismatic):
                # equal and opposite forces along the axis, at the joint point
                f_in = (self.kin[b.parent].R if b.parent else sp.eye(d)) * b.axis_in_parent * tau
                F[b.name] += f_in
                p_child = -b.cm_offset  # the joint point seen from C^(α), child components
                Mo[b.name] += moment_of(p_child, bk.R.T * f_in)
                if b.parent is not None:
                    pk = self.kin[b.parent]
                    F[b.parent] -= f_in
                    p_par = b.location + b.axis_in_parent * b.coordinates[0]
                    Mo[b.parent] += moment_of(p_par, -pk.R.T * f_in)
        return {n: (F[n], Mo[n]) for n in F}

    @cached_property
    def Q(self) -> sp.Matrix:
        """{Q} = {F^(1)I; M^(1); F^(2)I; M^(2); …}: forces in inertial, moments in body components (Eq. 54)."""
        loads = self._body_loads()
        rows: list[sp.Expr] = []
        for b in self.model.bodies:
            Fi, Mi = loads[b.name]
            rows += list(Fi) + list(Mi)
        return sp.Matrix(rows)

    # ------------------------------------------------------------------ Eq. 57, 61
    @cached_property
    def F_star(self) -> sp.Matrix:
        """{F*} = [B]ᵀ{Q} (Eq. 57)."""
        return self.kin.B.T * self.Q

    @cached_property
    def M_star(self) -> sp.Matrix:
        """[M*] = [B]ᵀ[M][B], summed body by body (Eq. 61)."""
        n = len(self.kin.speeds)
        out = sp.zeros(n, n)
        for b in self.model.bodies:
            rows = self.kin.body_rows(b.name)
            Bb = self.kin.B[rows, :]
            Bv, Bw = Bb[: self.dim, :], Bb[self.dim:, :]
            if b.mass != 0:
                out += b.mass * (Bv.T * Bv)
            if any(c != 0 for c in b.inertia):
                out += Bw.T * b.inertia * Bw
        return out

    @cached_property
    def N_star_qdot(self) -> sp.Matrix:
        """{N* q̇} = [B]ᵀ([M][Ḃ]{q̇} + [D][M][B]{q̇}), body by body (Eq. 61)."""
        n = len(self.kin.speeds)
        out = sp.zeros(n, 1)
        acc = self.kin.Bdot_qdot
        for b, bk in zip(self.model.bodies, self.kin.bodies):
            rows = self.kin.body_rows(b.name)
            Bb = self.kin.B[rows, :]
            Bv, Bw = Bb[: self.dim, :], Bb[self.dim:, :]
            a = acc[rows, :]
            av, aw = a[: self.dim, :], a[self.dim:, :]
            if b.mass != 0:
                out += Bv.T * (b.mass * av)
            if any(c != 0 for c in b.inertia):
                term = b.inertia * aw
                if self.dim == 3:
                    term += tilde(bk.omega) * (b.inertia * bk.omega)
                out += Bw.T * term
        return out

    @cached_property
    def N_star(self) -> sp.Matrix:
        """[N*] = [B]ᵀ([M][Ḃ] + [D][M][B]) (Eq. 61), formed explicitly (for display)."""
        B = self.kin.B
        return B.T * (self.M * self.kin.B_dot + self.D * self.M * B)

    @cached_property
    def H(self) -> sp.Matrix:
        """{H} = [M][B]{q̇}: linear momenta (inertial) and angular momenta about C^(α) (body) (Eq. 39, 60)."""
        return self.M * self.kin.Xdot

    @cached_property
    def kinetic_energy(self) -> sp.Expr:
        """K = ½ {Ẋ}ᵀ[M]{Ẋ} (Eq. 38)."""
        X = self.kin.Xdot
        return (X.T * self.M * X)[0] / 2

    @cached_property
    def potential_energy(self) -> sp.Expr:
        """U = −Σ m^(α) g·x^(α) (Eq. 41 for g = −g e3)."""
        g = self.model.gravity
        if g is None:
            return sp.S.Zero
        return -sum(((b.mass * g.T * bk.x)[0] for b, bk in zip(self.model.bodies, self.kin.bodies)), sp.S.Zero)
