"""The expressions every numeric backend evaluates, built once per derived model (symbolic only, no numpy).

With the prescribed motions substituted (q_c → q_c(t), q̇_c → q̇_c(t)) and the speeds split into
free (f) and prescribed (c) ones, Eq. 61 reads

    M*_ff u̇_f = h_f − M*_fc q̈_c                       (the free rows: ``mass``, ``forcing``)
    τ_c       = M*_cf u̇_f + M*_cc q̈_c − h_c           (the prescribed rows: ``joint``)

with h = F* − N* q̇. ``qdot`` holds the kinematic rates (Ṙ = R ω̃ row-major, Eq. 67),
``energy`` (K, U) (Eq. 38, 41), ``momenta`` the total linear and angular momentum about the
inertial origin (3D) and ``prescribed`` (q_c, q̇_c, q̈_c) of each prescribed coordinate.
Each group is built on first use, so a backend that needs only some of them pays for those.
"""

from __future__ import annotations

from functools import cached_property

import sympy as sp

from ..model import Model, t

__all__ = ["Equations", "GROUP_ARGUMENTS"]

#: The arguments of each group's functions, besides the parameters: "t", "q", "u".
GROUP_ARGUMENTS = {
    "mass": ("t", "q"),
    "forcing": ("t", "q", "u"),
    "qdot": ("t", "q", "u"),
    "joint": ("t", "q", "u"),
    "energy": ("t", "q", "u"),
    "energy_parts": ("t", "q"),
    "momenta": ("t", "q", "u"),
    "prescribed": ("t",),
}


class Equations:
    """The numeric-ready expressions of a derived model, by group (see the module docstring)."""

    def __init__(self, model: Model, kin, kinetics):
        """``kin``, ``kinetics``: the model's :class:`~mfm_sym.kinematics.Kinematics` and
        :class:`~mfm_sym.kinetics.Kinetics`, or functions that build them when a group first needs them."""
        self.model = model
        self._sources = (kin, kinetics)
        self.param_symbols: list[sp.Symbol] = list(model.parameters)
        self.parameters: list[str] = [s.name for s in self.param_symbols]
        self.coordinates: list[str] = [s.name for s in model.free_coordinates]
        self.speeds: list[str] = [s.name for s in model.free_speeds]
        pres = model.prescriptions
        speeds = model.speeds
        pres_speeds = set(model.prescribed_speeds)
        self._free = [i for i, u in enumerate(speeds) if u not in pres_speeds]
        self._pres = [i for i, u in enumerate(speeds) if u in pres_speeds]
        speed_to_q = {model.speed_of(q): q for q in pres}
        #: the prescribed coordinates, ordered like their speeds
        self.prescribed_coordinates: list[sp.Symbol] = [speed_to_q[speeds[i]] for i in self._pres]
        self.nq, self.nf, self.nc = len(self.coordinates), len(self._free), len(self._pres)
        sub: dict = {}
        for q, pr in pres.items():
            sub[q] = pr.angle
            sub[model.speed_of(q)] = pr.rate
        self.substitution = sub
        self.args = [t, *model.free_coordinates, *model.free_speeds, *self.param_symbols]

    @property
    def _kin(self):
        k = self._sources[0]
        return k() if callable(k) else k

    @property
    def _kinetics(self):
        k = self._sources[1]
        return k() if callable(k) else k

    # ------------------------------------------------------------------ the groups
    @cached_property
    def _split(self):
        kn, pres = self._kinetics, self.model.prescriptions
        Ms = kn.M_star.xreplace(self.substitution)
        h = (kn.F_star - kn.N_star_qdot).xreplace(self.substitution)
        f, c = self._free, self._pres
        acc_c = sp.Matrix([pres[q].acceleration for q in self.prescribed_coordinates])
        M_ff, rhs_f = Ms.extract(f, f), h.extract(f, [0])
        if c:
            rhs_f -= Ms.extract(f, c) * acc_c
            M_cf, rest_c = Ms.extract(c, f), Ms.extract(c, c) * acc_c - h.extract(c, [0])
        else:
            M_cf, rest_c = sp.zeros(0, len(f)), sp.zeros(0, 1)
        return M_ff, rhs_f, M_cf, rest_c

    @cached_property
    def mass(self) -> list[sp.Expr]:
        """M*_ff row-major (n_f × n_f)."""
        return list(self._split[0])

    @cached_property
    def forcing(self) -> list[sp.Expr]:
        """h_f − M*_fc q̈_c (n_f)."""
        return list(self._split[1])

    @cached_property
    def qdot(self) -> list[sp.Expr]:
        """The kinematic rates of the free configuration (n_q)."""
        rates = self._kin.rates
        return [sp.sympify(rates[q]).xreplace(self.substitution) for q in self.model.free_coordinates]

    @cached_property
    def joint(self) -> list[sp.Expr]:
        """M*_cf row-major (n_c × n_f), then M*_cc q̈_c − h_c (n_c)."""
        _, _, M_cf, rest_c = self._split
        return [*M_cf, *rest_c]

    @cached_property
    def energy(self) -> list[sp.Expr]:
        """(K, U) (Eq. 38, 41)."""
        k = self._kinetics
        return [sp.sympify(k.kinetic_energy).xreplace(self.substitution),
                sp.sympify(k.potential_energy).xreplace(self.substitution)]

    @cached_property
    def energy_parts(self) -> list[sp.Expr]:
        """U, then M*_cf (n_c × n_f), M*_cc (n_c × n_c) and q̇_c: with M*_ff these give
        K = ½ uᵀM*_ff u + uᵀM*_fc q̇_c + ½ q̇_cᵀM*_cc q̇_c = ½ q̇ᵀ[B]ᵀ[M][B]q̇ (Eq. 38, 61) without
        the expression of K itself (whose size grows with the depth of the tree)."""
        kn, pres = self._kinetics, self.model.prescriptions
        Ms = kn.M_star.xreplace(self.substitution)
        f, c = self._free, self._pres
        rates = [pres[q].rate for q in self.prescribed_coordinates]
        return [sp.sympify(kn.potential_energy).xreplace(self.substitution), *Ms.extract(c, f), *Ms.extract(c, c),
                *rates]

    @cached_property
    def momenta(self) -> list[sp.Expr]:
        """Total linear momentum, then angular momentum about the origin, inertial components (3D)."""
        if self.model.dim != 3:
            raise ValueError("momenta are available for 3D models")
        L = sp.zeros(3, 1)
        H = sp.zeros(3, 1)
        for b, bk in zip(self.model.bodies, self._kin.bodies):
            Lb = b.mass * bk.xdot
            L += Lb
            H += bk.x.cross(Lb) + bk.R * (b.inertia * bk.omega)
        return [*L.xreplace(self.substitution), *H.xreplace(self.substitution)]

    @cached_property
    def prescribed(self) -> list[sp.Expr]:
        """(q_c, q̇_c, q̈_c) of each prescribed coordinate, in the order of their speeds."""
        pres = self.model.prescriptions
        return [e for q in self.prescribed_coordinates for e in (pres[q].angle, pres[q].rate, pres[q].acceleration)]

    def group(self, name: str) -> list[sp.Expr]:
        """The expressions of one group by name (``mass``, ``forcing``, ``qdot``, ``joint``, …)."""
        if name not in GROUP_ARGUMENTS:
            raise ValueError(f"unknown equation group {name!r}; choose from {', '.join(GROUP_ARGUMENTS)}")
        return getattr(self, name)

    def parameters_used(self, *groups: str) -> list[str]:
        """The parameters the given groups depend on, in ``parameters`` order (issue: each function
        asks only for the parameters it uses)."""
        used: set = set()
        for g in groups:
            for e in self.group(g):
                used |= sp.sympify(e).free_symbols
        return [s.name for s in self.param_symbols if s in used]

    def check_closed(self, *groups: str) -> None:
        """Every symbol of the groups is an argument (a prescription is checked when it is made)."""
        stray = set()
        for g in groups:
            for e in self.group(g):
                stray |= sp.sympify(e).free_symbols
        stray -= set(self.args)
        if stray:  # pragma: no cover
            raise ValueError(f"model {self.model.name!r}: equations still contain {sorted(map(str, stray))}")
