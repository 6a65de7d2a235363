"""The quantities of a derivation an exercise part may ask for, by name, and the named mistakes.

A part names a quantity (``quantity = "B"``) and optionally a body, a block of rows and columns,
one entry, values to substitute (``at``) and how to simplify; :func:`compute` returns it from a
:class:`~mfm_sym.derivation.DerivedModel`.  Every key is computed by mfm_sym, never typed.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Callable, Mapping

import sympy as sp

from ...derivation import DerivedModel
from ...model import t

__all__ = ["BODY_QUANTITIES", "MODEL_QUANTITIES", "QUANTITIES", "EXPRESSION_TRANSFORMS", "MODEL_TRANSFORMS",
           "TRANSFORMS", "compute", "QuantityError", "describe"]


class QuantityError(ValueError):
    """A quantity that cannot be computed as asked (the message says why; the caller adds where)."""


#: quantities of one body α (``body = "name"``): LaTeX label (<a> the body, <p> its parent), thesis equation
BODY_QUANTITIES: dict[str, tuple[str, str]] = {
    "E": ("E^{(<a>)}", "6-8"),
    "E_rel": ("E^{(<a>/<p>)}", "7"),
    "R": ("R^{(<a>)}", "6"),
    "R_rel": ("R^{(<a>/<p>)}", "7"),
    "x": ("x_C^{(<a>)}", "6"),
    "Omega": ("\\Omega^{(<a>)}", "11"),
    "omega": ("\\omega^{(<a>)}", "15-28"),
    "omega_rel": ("\\omega^{(<a>/<p>)}", "22"),
    "omega_tilde": ("\\tilde{\\omega}^{(<a>)}", "13"),
    "xdot": ("\\dot{x}_C^{(<a>)}", "16-30"),
    "v": ("(R^{(<a>)})^T\\dot{x}_C^{(<a>)}", "11"),
}

#: quantities of the whole model: LaTeX label, thesis equation
MODEL_QUANTITIES: dict[str, tuple[str, str]] = {
    "qdot": ("\\{\\dot q\\}", "31"),
    "Xdot": ("\\{\\dot X\\}", "31"),
    "B": ("[B]", "32"),
    "B_dot": ("[\\dot B]", "61"),
    "M": ("[M]", "40"),
    "D": ("[D]", "49"),
    "Q": ("\\{Q\\}", "54"),
    "H": ("\\{H\\}", "60"),
    "F_star": ("\\{F^*\\}", "57"),
    "M_star": ("[M^*]", "61"),
    "N_star": ("[N^*]", "61"),
    "N_star_qdot": ("[N^*]\\{\\dot q\\}", "61"),
    "q_ddot": ("\\{\\ddot q\\}", "61"),
    "kinetic_energy": ("K", "38"),
    "potential_energy": ("U", "41"),
    "energy": ("K + U", "38, 41"),
    "lagrangian": ("K - U", "58"),
    "joint_force": ("\\tau", "61, 64"),
    "step": ("", ""),
}

QUANTITIES = (*BODY_QUANTITIES, *MODEL_QUANTITIES)

#: named mistakes computed from the key itself
EXPRESSION_TRANSFORMS = ("transpose", "negate", "inverse", "scale", "substitute", "zero")
#: named mistakes computed from another derivation of a changed model
MODEL_TRANSFORMS = ("gravity_sign", "no_gravity")
TRANSFORMS = (*EXPRESSION_TRANSFORMS, *MODEL_TRANSFORMS)

_ROW_QUANTITIES = {"B", "B_dot", "Xdot", "M", "D", "Q", "H"}  # rows of {Ẋ}: a body's block by name


def describe(spec: Mapping[str, Any], dm: DerivedModel) -> str:
    """LaTeX label of the quantity asked (``\\omega^{(2)}``, ``[B]``), for the default question."""
    q = spec["quantity"]
    if q in BODY_QUANTITIES:
        b = dm.model.body(spec["body"])
        parent = dm.model.body(b.parent).index if b.parent else "I"
        return BODY_QUANTITIES[q][0].replace("<a>", str(b.index)).replace("<p>", str(parent))
    if q == "step":
        return dm.derivation.find(spec["step"]).lhs
    return MODEL_QUANTITIES[q][0]


def compute(spec: Mapping[str, Any], dm: DerivedModel):
    """The quantity ``spec`` asks for (``quantity`` and its options), as computed by mfm_sym."""
    q = spec["quantity"]
    if q in BODY_QUANTITIES:
        value = _body_quantity(q, spec, dm)
    else:
        value = _MODEL[q](spec, dm)
    value = _select(value, spec, dm)
    if spec.get("at"):
        value = _substitute(value, spec["at"])
    if spec.get("rotation_free"):
        value = without_rotations(q, value, spec, dm)
    return simplified(value, spec.get("simplify", "auto"))


def _body_quantity(q: str, spec, dm: DerivedModel):
    name = spec.get("body")
    if name is None:
        if len(dm.model.bodies) != 1:
            raise QuantityError(f"quantity {q!r} belongs to one body: give body = one of "
                                f"{[b.name for b in dm.model.bodies]}")
        name = dm.model.bodies[0].name
    try:
        bk = dm.kinematics[name]
    except KeyError:
        raise QuantityError(f"no body {name!r}; the bodies are {[b.name for b in dm.model.bodies]}") from None
    if q == "omega_tilde":
        return bk.omega_tilde
    return sp.Matrix(getattr(bk, q))


def _q_ddot(spec, dm: DerivedModel):
    Ms, rhs, _ = dm.free_equations()
    if spec.get("at"):  # the values first: solving a number system is quick
        Ms, rhs = _substitute(Ms, spec["at"]), _substitute(rhs, spec["at"])
    elif Ms.rows > 3:
        raise QuantityError("q_ddot is solved symbolically for at most 3 free coordinates; ask for M_star and "
                            "F_star - N_star_qdot instead, or give values in at = { ... }")
    return Ms.LUsolve(rhs).applyfunc(sp.cancel)


def _speed_index(dm: DerivedModel, name: str) -> int:
    speeds = [u.name for u in dm.model.speeds]
    for candidate in (name, f"{name}_dot"):
        if candidate in speeds:
            return speeds.index(candidate)
    coords = [c.name for c in dm.model.coordinates]
    raise QuantityError(f"{name!r} is not a coordinate or speed of the model; coordinates: {coords}, "
                        f"speeds: {speeds}")


def _joint_force(spec, dm: DerivedModel):
    """The generalized force the joint of ``coordinate`` must supply, row i of
    [M*]{q̈} + [N*]{q̇} − {F*} (Eq. 61), with prescribed motions put in (Eq. 64)."""
    if "coordinate" not in spec:
        raise QuantityError("joint_force needs coordinate = the joint's coordinate")
    i = _speed_index(dm, spec["coordinate"])
    m = dm.model
    qdd = sp.Matrix([sp.Symbol(u.name.replace("_dot", "_ddot") if u.name.endswith("_dot") else f"{u.name}_dot",
                               real=True) for u in m.speeds])
    row = (dm.M_star[i, :] * qdd)[0] + dm.N_star_qdot[i] - dm.F_star[i]
    subs = {}
    for coordinate, pr in m.prescriptions.items():
        j = [c for c in m.coordinates].index(coordinate) if coordinate in m.coordinates else None
        subs[coordinate] = pr.angle
        if j is not None and j < len(m.speeds):
            subs[m.speeds[j]] = pr.rate
            subs[qdd[j]] = pr.acceleration
    return sp.Matrix([row.xreplace(subs)]) if subs else sp.Matrix([row])


def _step(spec, dm: DerivedModel):
    if "step" not in spec:
        raise QuantityError("quantity 'step' needs step = words of the step's title, such as 'The D matrix'")
    try:
        obj = dm.derivation.find(spec["step"]).obj
    except KeyError as exc:
        raise QuantityError(str(exc.args[0])) from None
    if isinstance(obj, list) and obj and all(isinstance(r, sp.MatrixBase) for row in obj for r in row):
        return sp.Matrix(sp.BlockMatrix(obj).as_explicit())  # [B] by blocks
    if not isinstance(obj, (sp.Expr, sp.MatrixBase)):
        raise QuantityError(f"the step {spec['step']!r} is not an expression or a matrix; choose another")
    return obj


def _energy(kind: str) -> Callable:
    def energy(spec, dm: DerivedModel):
        K, U = dm.kinetics.kinetic_energy, dm.kinetics.potential_energy
        return {"kinetic_energy": K, "potential_energy": U, "energy": K + U, "lagrangian": K - U}[kind]
    return energy


_MODEL: dict[str, Callable] = {
    "qdot": lambda s, dm: dm.kinematics.qdot,
    "Xdot": lambda s, dm: dm.kinematics.Xdot,
    "B": lambda s, dm: dm.B,
    "B_dot": lambda s, dm: dm.kinematics.B_dot,
    "M": lambda s, dm: dm.M,
    "D": lambda s, dm: dm.D,
    "Q": lambda s, dm: dm.Q,
    "H": lambda s, dm: dm.kinetics.H,
    "F_star": lambda s, dm: dm.F_star,
    "M_star": lambda s, dm: dm.M_star,
    "N_star": lambda s, dm: dm.N_star,
    "N_star_qdot": lambda s, dm: dm.N_star_qdot,
    "q_ddot": _q_ddot,
    "kinetic_energy": _energy("kinetic_energy"),
    "potential_energy": _energy("potential_energy"),
    "energy": _energy("energy"),
    "lagrangian": _energy("lagrangian"),
    "joint_force": _joint_force,
    "step": _step,
}


def _select(value, spec, dm: DerivedModel):
    """A body's rows, a block of rows/columns, or one entry (1-based, as printed)."""
    q = spec["quantity"]
    if not isinstance(value, sp.MatrixBase):
        if any(k in spec for k in ("rows", "columns", "entry")):
            raise QuantityError(f"{q} is a scalar: rows, columns and entry do not apply")
        return value
    M = sp.Matrix(value)
    if q in _ROW_QUANTITIES and spec.get("body") is not None:
        try:
            rows = dm.kinematics.body_rows(spec["body"])
        except KeyError:
            raise QuantityError(f"no body {spec['body']!r}; the bodies are "
                                f"{[b.name for b in dm.model.bodies]}") from None
        M = M[rows, :]
        if q in ("M", "D"):  # block diagonal: the body's block; rows and columns are then within it
            M = M[:, rows]
    if "rows" in spec:
        lo, hi = _span(spec["rows"], M.rows, "rows")
        M = M[lo:hi, :]
    if "columns" in spec:
        cols = spec["columns"]
        cols = [cols] if isinstance(cols, str) else cols
        if isinstance(cols, list) and all(isinstance(c, str) for c in cols):
            if M.cols != len(dm.model.speeds):
                raise QuantityError("columns by name select essential velocities: only for quantities with one "
                                    "column per speed (B, B_dot, M_star, N_star)")
            idx = [_speed_index(dm, c) for c in cols]
            M = M.extract(list(range(M.rows)), idx)
        else:
            lo, hi = _span(cols, M.cols, "columns")
            M = M[:, lo:hi]
    if "entry" in spec:
        e = spec["entry"]
        i, j = (e, 1) if isinstance(e, int) else tuple(e)
        if not (1 <= i <= M.rows and 1 <= j <= M.cols):
            raise QuantityError(f"entry {e} is outside the {M.rows}×{M.cols} matrix")
        return M[i - 1, j - 1]
    return M


def _span(value, n: int, what: str) -> tuple[int, int]:
    lo, hi = (value, value) if isinstance(value, int) else tuple(value)
    if not (1 <= lo <= hi <= n):
        raise QuantityError(f"{what} {value} must lie within 1..{n} (first, last; from 1)")
    return lo - 1, hi


def _substitute(value, at: Mapping[str, sp.Expr]):
    subs = {sp.Symbol(n, real=True): v for n, v in at.items()}
    if "t" in at:
        subs[t] = at["t"]
    return value.xreplace(subs) if isinstance(value, (sp.Basic, sp.MatrixBase)) else value


def rotation_free(expr, R: sp.Matrix, n_checks: int = 2):
    """``expr`` with the rotation-matrix symbols ``R`` set to the identity, after checking at random
    rotations that it does not depend on R on SO(3) (it depends on R only through RᵀR = I).

    Expressions such as BᵀMB of a body on a spherical joint contain products of the entries R_ij
    that cancel only because R is orthogonal; the key is shorter without them.  (Where the entries
    are declared with ``bank.rotation_entries`` the checker samples them on SO(3), so an answer
    that keeps them is accepted too.)
    """
    import numpy as np

    from ...lie.numeric import exp_so3

    symbols = list(R)
    at_identity = (sp.ImmutableMatrix(expr) if isinstance(expr, sp.MatrixBase) else expr).xreplace(
        {s: int(i == j) for (i, j), s in zip([(i, j) for i in range(3) for j in range(3)], symbols)})
    rng = np.random.default_rng(12345)
    others = sorted((sp.ImmutableMatrix([expr]) if not isinstance(expr, sp.MatrixBase) else sp.ImmutableMatrix(expr))
                    .free_symbols - set(symbols), key=str)
    f = sp.lambdify(symbols + others, expr, "numpy")
    g = sp.lambdify(others, at_identity, "numpy")
    for _ in range(n_checks):
        Rn = exp_so3(rng.normal(size=3))
        vals = list(rng.uniform(0.5, 2.0, len(others)))
        a, b = np.asarray(f(*Rn.ravel(), *vals), dtype=float), np.asarray(g(*vals), dtype=float)
        if not np.allclose(a, b, rtol=1e-9, atol=1e-9 * max(1.0, float(np.abs(b).max()))):
            raise ValueError("rotation_free: the expression depends on R on SO(3); keep the R entries")
    return at_identity


def without_rotations(q: str, value, spec: Mapping[str, Any], dm: DerivedModel):
    """``value`` with R = I in every entry that does not depend on the rotation matrices on SO(3)
    (``rotation_free = true``: keys such as BᵀMB of a spherical body are shorter without R; an
    entry that does depend on R is kept). The energy and the Lagrangian are reduced term by term:
    K without R, U as it is."""
    rotations = [sp.Matrix(b.R) for b in dm.model.bodies
                 if b.R is not None and dm.model.dim == 3 and all(isinstance(s, sp.Symbol) for s in b.R)]
    if not rotations:
        raise QuantityError("rotation_free: the model has no free or spherical body (no rotation-matrix entries)")

    def reduce(expr):
        for R in rotations:
            if not isinstance(expr, (sp.Basic, sp.MatrixBase)) or not (set(R) & expr.free_symbols):
                continue
            try:
                expr = rotation_free(expr, R)
            except ValueError:
                if isinstance(expr, sp.MatrixBase):
                    expr = sp.Matrix(expr).applyfunc(lambda e: reduce(e))
        return expr

    if q in ("energy", "lagrangian") and not any(k in spec for k in ("rows", "columns", "entry")):
        K, U = dm.kinetics.kinetic_energy, dm.kinetics.potential_energy
        if spec.get("at"):
            K, U = _substitute(K, spec["at"]), _substitute(U, spec["at"])
        return reduce(K) + (U if q == "energy" else -U)
    return reduce(value)


def simplified(value, how: str = "auto"):
    """``value`` simplified entry by entry (``auto``: trigsimp where an entry is small, kept when
    that is not shorter; ``none``, ``trigsimp``, ``simplify``, ``factor``, ``expand``)."""
    if isinstance(value, sp.MatrixBase):
        return sp.ImmutableMatrix(value.applyfunc(lambda e: simplified(e, how)))
    if how == "none" or not isinstance(value, sp.Expr) or value.is_number:
        return value
    return _simplified_entry(value, how)


@lru_cache(maxsize=4096)
def _simplified_entry(value: sp.Expr, how: str) -> sp.Expr:
    """One entry of :func:`simplified`, once per process: the variants of an exercise and its named
    wrong answers (a transpose, a sign) repeat entries, and trigsimp takes a tenth of a second each."""
    if how == "auto":
        if sp.count_ops(value) > 200:
            return value
        candidate = sp.trigsimp(sp.expand(value))
        return candidate if sp.count_ops(candidate) <= sp.count_ops(value) else value
    return {"trigsimp": sp.trigsimp, "simplify": sp.simplify, "factor": sp.factor, "expand": sp.expand}[how](value)


def apply_expression_transform(name: str, value, options: Mapping[str, Any]):
    """A named mistake made from the key ``value`` (transpose, negate, inverse, scale, substitute, zero)."""
    if name == "transpose":
        if not isinstance(value, sp.MatrixBase):
            raise QuantityError("transpose: the key is a scalar")
        return sp.ImmutableMatrix(value.T)
    if name == "negate":
        return -value
    if name == "inverse":
        if not isinstance(value, sp.MatrixBase) or value.rows != value.cols:
            raise QuantityError("inverse: the key is not a square matrix")
        return sp.ImmutableMatrix(sp.simplify(value.inv()))
    if name == "scale":
        return value * options["factor"]
    if name == "substitute":
        return value.xreplace({sp.Symbol(k, real=True): v for k, v in options["substitute"].items()})
    if name == "zero":
        return value.xreplace({sp.Symbol(k, real=True): 0 for k in options["zero"]})
    raise QuantityError(f"unknown transform {name!r}")
