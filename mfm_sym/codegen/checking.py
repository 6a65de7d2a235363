"""Checking generated code against the engine: random valid inputs and reference outputs.

The reference for every generated function is computed without the generated code: M*,
forcing, q̇, the prescribed motion and rhs come from the engine's lambdified functions
(:class:`mfm_sym.numeric.NumericModel`), the steppers are written out here again with numpy
from their definitions, and the rotation update uses :func:`mfm_sym.lie.numeric.exp_so3`.

>>> from mfm_sym import derive, models
>>> dm = derive(models.planar_pendulum())
>>> s = sample_inputs(dm, 2, seed=1)[0]
>>> ref = reference_outputs(dm, s)
>>> sorted(ref)
['forcing', 'mass_matrix', 'prescribed', 'qdot', 'rhs', 'rk4_step', 'so3_step']
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from .. import models
from ..lie.numeric import exp_so3
from ..model import Fixed, Free, Model, Prismatic, Revolute, Spherical, t

__all__ = ["Sample", "sample_inputs", "random_parameters", "reference_outputs", "relative_error",
           "OUTPUTS", "rk4_step_reference", "so3_step_reference", "CHECK_MODELS", "compare_with_reference"]

#: The outputs compared for every sample, by the generated functions' (Python) names.
OUTPUTS = ("prescribed", "mass_matrix", "forcing", "qdot", "rhs", "rk4_step", "so3_step")


@dataclass(frozen=True)
class Sample:
    """One input: time, configuration, velocities, parameters (in the model's order) and a step."""

    t: float
    q: tuple[float, ...]
    u: tuple[float, ...]
    p: tuple[float, ...]
    dt: float

    @property
    def y(self) -> list[float]:
        return list(self.q) + list(self.u)


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A rotation matrix, uniform on SO(3) (from a random unit quaternion)."""
    w, x, y, z = rng.normal(size=4)
    n = np.sqrt(w * w + x * x + y * y + z * z)
    w, x, y, z = w / n, x / n, y / n, z / n
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def random_parameters(model: Model, rng: np.random.Generator) -> dict[str, float]:
    """Random values that make every body physical: masses in [0.5, 2], principal moments in
    [1, 2] (any three satisfy the triangle inequalities), products of inertia within ±0.1;
    every other parameter (lengths, offsets, g, loads, motion amplitudes) in [−1.5, 1.5]."""
    values: dict[sp.Symbol, float] = {}
    for b in model.bodies:
        for s in sorted(sp.sympify(b.mass).free_symbols, key=str):
            values.setdefault(s, float(rng.uniform(0.5, 2.0)))
        n = b.inertia.shape[0]
        for i in range(n):
            for s in sorted(b.inertia[i, i].free_symbols, key=str):
                values.setdefault(s, float(rng.uniform(1.0, 2.0)))
        for i in range(n):
            for k in range(n):
                if i != k:
                    for s in sorted(b.inertia[i, k].free_symbols, key=str):
                        values.setdefault(s, float(rng.uniform(-0.1, 0.1)))
    out = {}
    for s in model.parameters:
        out[s.name] = values[s] if s in values else float(rng.uniform(-1.5, 1.5))
    return out


def sample_inputs(derived, n: int, seed: int, *, dt: float | None = None) -> list[Sample]:
    """``n`` random samples for ``derived`` (a DerivedModel): t in [0, 10], rotation matrices
    uniform on SO(3), other coordinates in [−π, π] (positions in [−2, 2]), speeds N(0, 1),
    parameters from :func:`random_parameters`, dt in [0.005, 0.1] unless given."""
    model = derived.model
    rng = np.random.default_rng(seed)
    names = [s.name for s in model.parameters]
    rot_syms = {}
    for b in model.bodies:
        if model.dim == 3 and isinstance(b.joint, (Free, Spherical)):
            rot_syms[b.index] = b
    out = []
    for _ in range(n):
        pd = random_parameters(model, rng)
        q = []
        rots = {a: random_rotation(rng) for a in rot_syms}
        for s in model.free_coordinates:
            placed = False
            for a, b in rot_syms.items():
                if s in b.R:
                    i = list(b.R).index(s)
                    q.append(float(rots[a].reshape(-1)[i]))
                    placed = True
            if not placed:
                is_position = any(b.x is not None and s in b.x for b in model.bodies)
                q.append(float(rng.uniform(-2.0, 2.0) if is_position else rng.uniform(-np.pi, np.pi)))
        u = [float(v) for v in rng.normal(size=len(model.free_speeds))]
        step = float(rng.uniform(0.005, 0.1)) if dt is None else float(dt)
        out.append(Sample(float(rng.uniform(0.0, 10.0)), tuple(q), tuple(u), tuple(pd[k] for k in names), step))
    return out


def rk4_step_reference(rhs, t: float, y, dt: float) -> np.ndarray:
    """One classical RK4 step of y' = rhs(t, y)."""
    y = np.asarray(y, dtype=float)
    k1 = rhs(t, y)
    k2 = rhs(t + dt / 2, y + dt / 2 * k1)
    k3 = rhs(t + dt / 2, y + dt / 2 * k2)
    k4 = rhs(t + dt, y + dt * k3)
    return y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def so3_step_reference(rhs, t: float, y, dt: float, rotations, nq: int) -> np.ndarray:
    """The RK4 step, then R(t+dt) = R(t) exp(dt w~) with w = (ω(t) + ω(t+dt))/2 for each
    (q offset of R, u offset of ω) in ``rotations`` (thesis Eq. 68)."""
    y = np.asarray(y, dtype=float)
    out = rk4_step_reference(rhs, t, y, dt)
    for qo, uo in rotations:
        w = 0.5 * (y[nq + uo: nq + uo + 3] + out[nq + uo: nq + uo + 3])
        R = y[qo: qo + 9].reshape(3, 3)
        out[qo: qo + 9] = (R @ exp_so3(w, dt)).reshape(-1)
    return out


def rotation_offsets(model: Model) -> list[tuple[int, int]]:
    """(q offset of R row-major, u offset of ω) of each free or spherical root of a 3D model."""
    out = []
    if model.dim == 3:
        for b in model.bodies:
            if isinstance(b.joint, (Free, Spherical)):
                out.append((model.free_coordinates.index(b.R[0, 0]), model.free_speeds.index(b.speeds[-3])))
    return out


def reference_outputs(derived, sample: Sample) -> dict[str, np.ndarray]:
    """Every output of the generated code at ``sample``, computed by the engine."""
    num = derived.numeric
    p = dict(zip(num.parameters, sample.p))
    t, q, u, dt = sample.t, np.array(sample.q), np.array(sample.u), sample.dt
    y = np.concatenate([q, u])

    def f(tt, yy):
        return num.rhs(tt, yy, p)

    return {
        "prescribed": num.prescribed(t, p),
        "mass_matrix": num.mass_matrix(t, q, p),
        "forcing": num.forcing(t, q, u, p),
        "qdot": num.qdot(t, q, u, p),
        "rhs": num.rhs(t, y, p),
        "rk4_step": rk4_step_reference(f, t, y, dt),
        "so3_step": so3_step_reference(f, t, y, dt, rotation_offsets(derived.model), len(q)),
    }


def relative_error(a, b, floor: float = 1e-4) -> float:
    """Largest row-wise relative difference of ``a`` against the reference ``b``.

    Row i (an entry of a vector) counts as ‖a_i − b_i‖ / max(‖b_i‖, floor·‖b‖), so a row that
    cancels to almost nothing is judged on the scale of the others rather than on round-off.
    Shapes must agree; an empty pair has error 0.
    """
    a = np.atleast_1d(np.asarray(a, dtype=float))
    b = np.atleast_1d(np.asarray(b, dtype=float))
    if a.shape != b.shape:
        raise ValueError(f"relative_error: shapes differ, {a.shape} vs {b.shape}")
    if b.size == 0:
        return 0.0
    a2, b2 = a.reshape(a.shape[0], -1), b.reshape(b.shape[0], -1)
    if not np.all(np.isfinite(a2)):
        return float("inf")
    whole = np.linalg.norm(b2)
    if whole == 0.0:
        return float(np.linalg.norm(a2))
    rows = np.linalg.norm(b2, axis=1)
    diff = np.linalg.norm(a2 - b2, axis=1)
    return float(np.max(diff / np.maximum(rows, floor * whole)))


def _boom_rate_model() -> Model:
    A, f = sp.symbols("A f", real=True)
    m = models.simplified_ship_crane(boom_rate=A * sp.sin(2 * sp.pi * f * t))
    m.name = "simplified_ship_crane_boom_rate"
    return m


def _offset_model() -> Model:
    m = models.ship_crane(boom_cm_offset=True)
    m.name = "ship_crane_offset"
    return m


def _planar_free_arm() -> Model:
    """2D: a free base, an arm on a revolute joint, a slider on a prismatic joint with a motor
    force, a force off the base's centre of mass."""
    m = Model("planar_free_arm", dim=2)
    m.add_body("base", mass="m1", inertia="J1", joint=Free())
    m.add_body("arm", mass="m2", inertia="J2", parent="base", joint=Revolute("th", location=("a", 0)), cm_offset=("l", 0))
    m.add_body("slider", mass="m3", inertia="J3", parent="arm", joint=Prismatic("s", axis=(1, 0)))
    m.set_gravity("g")
    m.add_actuator("slider", "F")
    m.add_force("base", ("Fx", "Fy"), point=("px", "py"))
    return m


def _top_with_rail() -> Model:
    """3D: a spherical root carrying a welded body, a rail whose prismatic coordinate is
    prescribed, and a wheel on a revolute joint with a motor and an applied moment."""
    s0, w = sp.symbols("s0 w", real=True)
    m = Model("top_with_rail", dim=3)
    m.add_body("top", mass="m1", inertia=("A1", "A2", "A3"), joint=Spherical(), cm_offset=(0, 0, "l"))
    m.add_body("weld", mass="m2", inertia=("B1", "B2", "B3"), parent="top", joint=Fixed(location=(0, "c", 0)))
    m.add_body("rail", mass="m3", inertia=("C1", "C2", "C3"), parent="weld", joint=Prismatic("s", axis=(0, 0, 1)))
    m.add_body("wheel", mass="m4", inertia=("D1", "D2", "D3"), parent="rail", joint=Revolute("psi", axis=(1, 0, 0)))
    m.set_gravity("g")
    m.add_moment("wheel", ("T1", "T2", "T3"))
    m.add_actuator("wheel", "tau")
    m.prescribe("s", angle=s0 * sp.cos(w * t))
    return m


#: The models generated code is checked on: the six the project requires (planar and double
#: pendulum, heavy top, ship–crane, the prescribed simplified ship–crane, a 3-link chain) and
#: variants that exercise loads, offsets, a Piecewise prescription and every joint type.
CHECK_MODELS = {
    "planar_pendulum": models.planar_pendulum,
    "double_pendulum": models.double_pendulum,
    "heavy_top": models.heavy_top,
    "ship_crane": models.ship_crane,
    "simplified_ship_crane": models.simplified_ship_crane,
    "chain3": lambda: models.chain(3),
    "two_link_arm": models.two_link_arm,
    "rigid_body": models.rigid_body,
    "ship_crane_offset": _offset_model,
    "simplified_ship_crane_boom_rate": _boom_rate_model,
    "planar_free_arm": _planar_free_arm,
    "top_with_rail": _top_with_rail,
}


_SOLVED = {"rhs", "rk4_step", "so3_step", "step"}


def compare_with_reference(derived, samples, results, tolerance: float) -> dict[str, float]:
    """Compare ``results`` (one dict of output name → array-like per sample, names from
    :data:`OUTPUTS`; ``step`` is compared with ``so3_step``) with :func:`reference_outputs`.

    Raises ``AssertionError`` naming the model, the sample, the output and the error when an
    output is missing, has the wrong size, or differs by more than ``tolerance``; returns the
    worst error of each output. Direct evaluations (M*, forcing, q̇, prescribed motion) are
    measured row by row (:func:`relative_error`); outputs that go through the solve for u̇
    (rhs and the steps) are measured against the norm of the whole vector, since a linear
    solve's round-off is relative to the norm of its solution, not to each entry.
    """
    name = derived.model.name
    if len(results) != len(samples):
        raise AssertionError(f"{name}: {len(results)} results for {len(samples)} samples")
    worst: dict[str, float] = {}
    for i, (s, got) in enumerate(zip(samples, results)):
        ref = reference_outputs(derived, s)
        for key in got:
            if key not in ref and key != "step":
                raise AssertionError(f"{name}: unexpected output {key!r}")
        for key in OUTPUTS + (("step",) if "step" in got else ()):
            if key not in got:
                raise AssertionError(f"{name}, sample {i}: output {key!r} is missing")
            want = ref["so3_step" if key == "step" else key]
            have = np.asarray(got[key], dtype=float)
            if have.size != want.size:
                raise AssertionError(f"{name}, sample {i}: {key} has {have.size} numbers, expected {want.size}")
            err = relative_error(have.reshape(want.shape), want, floor=1.0 if key in _SOLVED else 1e-4)
            if not err <= tolerance:
                raise AssertionError(f"{name}, sample {i} (t = {s.t}): {key} differs from the engine by {err:.2e} "
                                     f"(tolerance {tolerance:.0e})\n got {have.reshape(want.shape)}\n want {want}")
            worst[key] = max(worst.get(key, 0.0), err)
    return worst
