"""The language-neutral system that every code generator prints: one ``sympy.cse`` pass, pruned per function.

From a derived model this collects, in terms of t, the configuration, the essential velocities
and the parameters:

* the prescribed coordinates q_c(t), their rates q̇_c(t) and accelerations q̈_c(t);
* the reduced mass matrix over the free essential velocities, M*_ff (Eq. 61; its lower
  triangle, M* being symmetric);
* the forcing h_f − M*_fc q̈_c with h = F* − N* q̇ (Eq. 57, 61), so that M*_ff u̇ = forcing;
* the kinematic rates q̇(q, u) of the free configuration: joint rates, ẋ, and Ṙ = R ω̃ (Eq. 67).

All of them go through **one** ``sympy.cse`` call; each generated function then evaluates only
the common subexpressions its outputs need (:meth:`System.block`), in one deterministic
topological order. Piecewise expressions (a prescription integrated from a rate, for example)
are kept whole and out of the cse, so each branch is evaluated only when its condition holds.

>>> from mfm_sym import derive, models
>>> s = System(derive(models.planar_pendulum()))
>>> [e.name for e in s.coordinates], [e.name for e in s.speeds], [e.name for e in s.parameters]
(['theta'], ['theta_dot'], ['m', 'J', 'l', 'g'])
>>> b = s.block("mass")
>>> [sym.name for _, _, sym in b.inputs], len(b.outputs)
(['theta', 'm', 'J', 'l'], 1)
"""

from __future__ import annotations

import heapq
import itertools
from dataclasses import dataclass
from functools import cached_property

import sympy as sp
from sympy.core.function import AppliedUndef

from ..model import Free, Model, Prismatic, Revolute, Spherical, t
from .naming import ascii_text

__all__ = ["CodegenError", "Entry", "Prescribed", "RotationRoot", "Definition", "Block", "System", "GROUPS"]

#: The output groups a block can be asked for, in the order of the cse input list.
GROUPS = ("prescribed", "mass", "forcing", "qdot")


class CodegenError(ValueError):
    """The model cannot be turned into code; the message names the model and the expression."""


@dataclass(frozen=True)
class Entry:
    """One entry of q, u or p: its symbol and what it is."""

    symbol: sp.Symbol
    description: str

    @property
    def name(self) -> str:
        return self.symbol.name


@dataclass(frozen=True)
class Prescribed:
    """A prescribed coordinate q_c(t) with its speed symbol and an internal acceleration symbol."""

    coordinate: sp.Symbol
    speed: sp.Symbol
    acceleration: sp.Symbol
    angle: sp.Expr
    rate: sp.Expr
    second_rate: sp.Expr


@dataclass(frozen=True)
class RotationRoot:
    """A free or spherical root in 3D: R^(α) at q[q_offset : q_offset + 9] (row-major) and
    ω^(α) (body components) at u[u_offset : u_offset + 3]."""

    body: str
    index: int
    q_offset: int
    u_offset: int


@dataclass(frozen=True)
class Definition:
    """``symbol = expr``: a common subexpression ("temp"), a prescribed value ("prescribed") or a
    whole Piecewise expression ("piecewise")."""

    symbol: sp.Symbol
    expr: sp.Expr
    kind: str


@dataclass(frozen=True)
class Block:
    """What one generated function evaluates.

    ``inputs``: (array, index, symbol) with array one of "q", "u", "p" — only the entries used;
    ``uses_t``: whether t is read; ``definitions``: in evaluation order; ``outputs``: by group.
    """

    inputs: tuple[tuple[str, int, sp.Symbol], ...]
    uses_t: bool
    definitions: tuple[Definition, ...]
    outputs: dict[str, tuple[sp.Expr, ...]]


def _internal(name: str) -> sp.Symbol:
    """A symbol that cannot collide with a model's (model symbols are identifiers)."""
    return sp.Symbol(f"<{name}>")


class System:
    """The expressions of a derived model, cse'd once, with the documentation of every entry."""

    def __init__(self, derived):
        from .. import __version__
        # a DerivedModel by what it has (the code generators sit below the derivation: no import of it)
        # (looked up on the type: an instance lookup would build the lazy numeric equations, and numpy with them)
        if not (all(hasattr(derived, a) for a in ("model", "kinematics", "kinetics"))
                and hasattr(type(derived), "numeric_equations")):
            raise TypeError(f"code generation needs a DerivedModel (from mfm_sym.derive), got {type(derived).__name__}")
        self.derived = derived
        model: Model = derived.model
        self.model = model
        self.name: str = model.name
        self.description: str = model.description
        self.version: str = __version__
        self.dim = model.dim
        kin, kn = derived.kinematics, derived.kinetics
        roles = _parameter_roles(model)
        q_desc, u_desc = _state_descriptions(model)
        self.coordinates = [Entry(s, q_desc[s]) for s in model.free_coordinates]
        self.speeds = [Entry(s, u_desc[s]) for s in model.free_speeds]
        self.parameters = [Entry(s, roles.get(s, "parameter")) for s in model.parameters]
        if not self.speeds:
            raise CodegenError(f"model {self.name!r}: every essential velocity is prescribed; there is nothing to integrate")
        self.prescribed: list[Prescribed] = []
        for q in model.coordinates:
            if q in model.prescriptions:
                pr = model.prescriptions[q]
                self.prescribed.append(Prescribed(q, model.speed_of(q), _internal(f"{q.name}_ddot"),
                                                  pr.angle, pr.rate, pr.acceleration))
        self.rotations: list[RotationRoot] = []
        if self.dim == 3:
            for b in model.bodies:
                if isinstance(b.joint, (Free, Spherical)):
                    self.rotations.append(RotationRoot(b.name, b.index, model.free_coordinates.index(b.R[0, 0]),
                                                       model.free_speeds.index(b.speeds[-3])))
        self.nq, self.nu, self.np = len(self.coordinates), len(self.speeds), len(self.parameters)

        speeds_all = model.speeds
        free = [speeds_all.index(u.symbol) for u in self.speeds]
        pres = [speeds_all.index(c.speed) for c in self.prescribed]
        M, h = kn.M_star, kn.F_star - kn.N_star_qdot
        n = len(free)
        self.mass_lower: list[tuple[int, int]] = [(i, j) for i in range(n) for j in range(i + 1)]
        groups: dict[str, list[sp.Expr]] = {
            "prescribed": [e for c in self.prescribed for e in (c.angle, c.rate, c.second_rate)],
            "mass": [M[free[i], free[j]] for i, j in self.mass_lower],
            "forcing": [h[fi] - sum((M[fi, ck] * c.acceleration for ck, c in zip(pres, self.prescribed)), sp.S.Zero)
                        for fi in free],
            "qdot": [kin.rates[q.symbol] for q in self.coordinates],
        }
        self._check_symbols(groups)
        self._build(groups)

    # ------------------------------------------------------------------ construction
    def _check_symbols(self, groups: dict[str, list[sp.Expr]]) -> None:
        """Every entry is a finite real expression of known symbols (one walk over the shared
        expression graph: each subexpression is visited once, however often it recurs)."""
        known = {t} | set(self.model.coordinates) | set(self.model.speeds) | {e.symbol for e in self.parameters}
        known |= {c.acceleration for c in self.prescribed}
        nonfinite = {sp.I, sp.zoo, sp.nan, sp.oo, -sp.oo}
        seen: set = set()
        for group, exprs in groups.items():
            for k, e in enumerate(exprs):
                e = sp.sympify(e)
                stack = [e]
                while stack:
                    node = stack.pop()
                    if node in seen:
                        continue
                    seen.add(node)
                    if isinstance(node, (AppliedUndef, sp.Derivative, sp.Integral)):
                        raise CodegenError(f"model {self.name!r}: {group} entry {k} contains {node}, "
                                           "which has no numeric value; give it as an expression of t and parameters")
                    if node.is_Symbol:
                        if node not in known:
                            raise CodegenError(f"model {self.name!r}: {group} entry {k} uses unknown symbols "
                                               f"{sorted(map(str, e.free_symbols - known))}")
                    elif node in nonfinite:
                        raise CodegenError(f"model {self.name!r}: {group} entry {k} is not a finite real expression: {e}")
                    stack.extend(node.args)

    def _build(self, groups: dict[str, list[sp.Expr]]) -> None:
        flat: list[sp.Expr] = []
        slices: dict[str, slice] = {}
        for g in GROUPS:
            slices[g] = slice(len(flat), len(flat) + len(groups[g]))
            flat += [sp.sympify(e) for e in groups[g]]
        # Piecewise expressions are kept whole (and out of the cse)
        pieces: dict[sp.Expr, sp.Symbol] = {}
        for e in flat:
            for pw in sorted(_outermost_piecewise(e), key=sp.default_sort_key):
                if pw not in pieces:
                    pieces[pw] = _internal(f"pw{len(pieces)}")
        if pieces:
            flat = [e.xreplace(pieces) for e in flat]
        temps = (_internal(f"cse{k}") for k in itertools.count())
        replacements, reduced = sp.cse(flat, symbols=temps)
        defs: list[Definition] = [Definition(s, pw, "piecewise") for pw, s in pieces.items()]
        defs += [Definition(s, e, "temp") for s, e in replacements]
        red = {g: list(reduced[slices[g]]) for g in GROUPS}
        for k, c in enumerate(self.prescribed):
            a, r, acc = red["prescribed"][3 * k: 3 * k + 3]
            defs += [Definition(c.coordinate, a, "prescribed"), Definition(c.speed, r, "prescribed"),
                     Definition(c.acceleration, acc, "prescribed")]
        # prescribed outputs read the defined symbols, so each value is computed once
        red["prescribed"] = [s for c in self.prescribed for s in (c.coordinate, c.speed, c.acceleration)]
        self._outputs = {g: tuple(red[g]) for g in GROUPS}
        self._definitions = _topological(defs)
        self._by_symbol = {d.symbol: d for d in self._definitions}
        self._rank = {d.symbol: i for i, d in enumerate(self._definitions)}
        self.cse_count = len(replacements)

    # ------------------------------------------------------------------ blocks
    def block(self, *groups: str) -> Block:
        """The inputs, definitions (pruned to what is needed, in order) and outputs of ``groups``."""
        for g in groups:
            if g not in GROUPS:
                raise ValueError(f"unknown output group {g!r}; choose from {GROUPS}")
        outputs = {g: self._outputs[g] for g in groups}
        needed: set[sp.Symbol] = set()
        stack = [s for g in groups for e in outputs[g] for s in sp.sympify(e).free_symbols]
        leaves: set[sp.Symbol] = set()
        while stack:
            s = stack.pop()
            if s in needed or s in leaves:
                continue
            d = self._by_symbol.get(s)
            if d is None:
                leaves.add(s)
            else:
                needed.add(s)
                stack.extend(d.expr.free_symbols)
        definitions = tuple(sorted((self._by_symbol[s] for s in needed), key=lambda d: self._rank[d.symbol]))
        inputs = []
        for array, entries in (("q", self.coordinates), ("u", self.speeds), ("p", self.parameters)):
            inputs += [(array, i, e.symbol) for i, e in enumerate(entries) if e.symbol in leaves]
        known = {sym for _, _, sym in inputs} | {t}
        stray = leaves - known
        if stray:  # pragma: no cover - guarded by _check_symbols
            raise CodegenError(f"model {self.name!r}: {groups} need {sorted(map(str, stray))}, which are not inputs")
        if "mass" in groups and len(groups) == 1 and any(a == "u" for a, _, _ in inputs):
            raise CodegenError(f"model {self.name!r}: the mass matrix depends on the velocities")  # pragma: no cover
        return Block(tuple(inputs), t in leaves, definitions, outputs)

    @cached_property
    def all_symbols(self) -> list[sp.Symbol]:
        """Every symbol the generated code names, in a fixed order: t, q, u, p, prescribed, definitions."""
        out = [t] + [e.symbol for e in self.coordinates + self.speeds + self.parameters]
        for c in self.prescribed:
            out += [c.coordinate, c.speed, c.acceleration]
        out += [d.symbol for d in self._definitions if d.symbol not in set(out)]
        return out

    def base_name(self, symbol: sp.Symbol) -> str:
        """The readable name of a symbol before mangling (``<cse3>`` → ``cse3``)."""
        n = symbol.name
        return n[1:-1] if n.startswith("<") and n.endswith(">") else n


# ---------------------------------------------------------------------------------- helpers


def _outermost_piecewise(expr: sp.Expr) -> set[sp.Piecewise]:
    out: set[sp.Piecewise] = set()
    stack = [expr]
    while stack:
        e = stack.pop()
        if isinstance(e, sp.Piecewise):
            out.add(e)
        elif isinstance(e, sp.Basic):
            stack.extend(e.args)
    return out


def _topological(defs: list[Definition]) -> list[Definition]:
    """Definitions in an order where each comes after those it uses; ties keep the given order."""
    index = {d.symbol: i for i, d in enumerate(defs)}
    deps = [{index[s] for s in d.expr.free_symbols if s in index} for d in defs]
    users: list[list[int]] = [[] for _ in defs]
    for i, ds in enumerate(deps):
        for j in ds:
            users[j].append(i)
    remaining = [len(ds) for ds in deps]
    ready = [i for i, r in enumerate(remaining) if r == 0]
    heapq.heapify(ready)
    out = []
    while ready:
        i = heapq.heappop(ready)
        out.append(defs[i])
        for k in users[i]:
            remaining[k] -= 1
            if remaining[k] == 0:
                heapq.heappush(ready, k)
    if len(out) != len(defs):  # pragma: no cover - cse output is acyclic
        raise CodegenError("code generation: cyclic definitions")
    return out


def _fmt_vector(v) -> str:
    return "(" + ", ".join(str(c) for c in v) + ")"


def _state_descriptions(model: Model) -> tuple[dict, dict]:
    """What each configuration and velocity symbol is, in words (for the generated headers)."""
    q: dict[sp.Symbol, str] = {}
    u: dict[sp.Symbol, str] = {}
    for b in model.bodies:
        a, who = b.index, f"body {b.index} ({b.name})"
        rel = f"relative to body {model.body(b.parent).index} ({b.parent})" if b.parent else "relative to the inertial frame"
        j = b.joint
        if isinstance(j, Free):
            for i, s in enumerate(b.x):
                q[s] = f"x^({a})_{i + 1}: position of the centre of mass of {who}, inertial component {i + 1}"
            for i, s in enumerate(b.speeds[: model.dim]):
                u[s] = f"xdot^({a})_{i + 1}: velocity of the centre of mass of {who}, inertial component {i + 1}"
        if isinstance(j, (Free, Spherical)):
            if model.dim == 3:
                sup = f"{a}/{model.body(b.parent).index}" if b.parent else f"{a}"
                of = f" {rel}" if b.parent else ""
                for s, (i, k) in zip(b.R, [(i, k) for i in range(3) for k in range(3)]):
                    q[s] = f"R^({sup})_{i + 1}{k + 1}: rotation matrix of {who}{of}, row {i + 1}, column {k + 1}"
                for i, s in enumerate(b.speeds[-3:]):
                    u[s] = f"omega^({sup})_{i + 1}: angular velocity of {who}{of}, body component {i + 1}"
            else:
                q[b.coordinates[-1]] = f"theta^({a}): rotation angle of {who}"
                u[b.speeds[-1]] = f"omega^({a}): angular velocity of {who}"
        elif isinstance(j, Revolute):
            axis = "e3" if model.dim == 2 else _fmt_vector(b.axis)
            q[b.coordinates[0]] = f"rotation of {who} about {axis}, {rel}"
            u[b.speeds[0]] = f"rate of {b.coordinates[0].name}"
        elif isinstance(j, Prismatic):
            q[b.coordinates[0]] = f"displacement of {who} along {_fmt_vector(b.axis_in_parent)} (parent frame), {rel}"
            u[b.speeds[0]] = f"rate of {b.coordinates[0].name}"
    return q, u


def _parameter_roles(model: Model) -> dict[sp.Symbol, str]:
    """The first place each parameter appears, in words."""
    roles: dict[sp.Symbol, str] = {}

    def note(expr, text: str) -> None:
        for s in sorted(sp.sympify(expr).free_symbols, key=lambda s: s.name):
            roles.setdefault(s, text)

    for b in model.bodies:
        who = f"body {b.index} ({b.name})"
        note(b.mass, f"mass of {who}")
        n = b.inertia.shape[0]
        for i in range(n):
            for k in range(n):
                if n == 1:
                    note(b.inertia[i, k], f"moment of inertia of {who} about its centre of mass")
                elif i == k:
                    note(b.inertia[i, k], f"moment of inertia of {who} about its body axis {i + 1} through its centre of mass")
                else:
                    note(b.inertia[i, k], f"product of inertia ({i + 1}, {k + 1}) of {who} about its centre of mass")
        parent = f"body {model.body(b.parent).index} ({b.parent})'s frame" if b.parent else "the inertial frame"
        for i, c in enumerate(b.location):
            note(c, f"joint location of {who}, component {i + 1} in {parent}")
        for i, c in enumerate(b.cm_offset):
            note(c, f"centre-of-mass offset of {who} from its joint, component {i + 1} in its own frame")
    if model.gravity is not None:
        note(model.gravity, "magnitude of the gravitational acceleration")
    for ld in model.loads:
        where = f"body {model.body(ld.body).index} ({ld.body})"
        label = f" {ascii_text(ld.name)}" if ld.name else ""
        for i, c in enumerate(ld.vector):
            if ld.kind == "force":
                note(c, f"applied force{label} on {where}, inertial component {i + 1}")
            else:
                note(c, f"applied moment{label} on {where}, body component {i + 1}")
        if ld.point is not None:
            for i, c in enumerate(ld.point):
                note(c, f"point of application of a force on {where}, body component {i + 1}")
    for act in model.actuators:
        b = model.body(act.body)
        note(act.symbol, f"motor {'torque' if isinstance(b.joint, Revolute) else 'force'} at the joint of body {b.index} ({b.name})")
    for q, pr in model.prescriptions.items():
        note(pr.angle, f"in the prescribed motion of {q.name}")
        note(pr.rate, f"in the prescribed motion of {q.name}")
    return roles
