"""The thesis's simplified model (section 4) run with mfm_sym, its Figures 4–6, and what its own code computed.

The model (section 4, Eq. 62–66): the ship turns about its fixed centre of mass (Eq. 62), the
crane is massless (Eq. 64) and slews at φ̇ = 0.15 rad/s, the boom (85.2 t) follows a prescribed
harmonic motion, all offsets are zero; Eq. 63 gives the ship's inertia. Every run integrates
the ω^(1) equations of Eq. 61 with classical RK4 (Δt = 0.05 s to 150 s) and rebuilds R^(1) after
each step by the midpoint formula R(t + Δt) = R(t) exp(Δt ω̃(t + Δt/2)) (Eq. 68–69), with
:func:`mfm_sym.simulation.integrate_fixed` (method ``"midpoint"``). With all offsets zero and no
gravity moment the ω-equations do not involve R, so the RK4 part is exactly classical RK4.

Two readings of the boom motion (``boom_motion``):

* ``"angle"``: ξ(t) = A sin(ωt), Eq. 70 as printed;
* ``"rate"``: ξ̇(t) = A sin(ωt), ξ(0) = 0, i.e. ξ = (A/ω)(1 − cos ωt): what the appendix-D code
  prescribes (its own ξ(t) = −A cos(ωt)/t is a slip, :func:`mfm_sym.thesis.errata.boom_angle_integral`).

and the inertias as printed or corrected (``ship_axes``: Eq. 63's axes; ``boom_inertia_unit``:
the printed J^(3) in t·m² or read as kg·m²), see :mod:`mfm_sym.thesis.parameters`.

"What the thesis's code computed" is :func:`thesis_code_run` (``getOmegaRK4`` of appendix D
with the printed f1–f3, :func:`mfm_sym.thesis.appendix_d.get_omega_rk4`); :func:`thesis_comparison`
puts it beside the correct solution for the same inputs on the same time grid and
:func:`error_budget` removes the thesis's errors one at a time. The thesis's ω̇ equations are
Eq. 61 solved with the crane and boom joints *free* and the prescribed rates substituted
afterwards (:func:`free_joint_model`, :class:`FreeJointSystem`).

Functions return data; the ``plot_*`` and :func:`write_figures` functions write PNGs
(matplotlib's object interface, no pyplot state). Derived models are built once per process.

>>> run = simplified_run(Case(t_end=1.0))
>>> run.t.size, run.omega.shape
(21, (21, 3))
>>> bool(abs(run.t[-1] - 1.0) < 1e-12)
True

Units: tonne, metre, second, so moments are in kN·m.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Callable, Literal, Mapping, Sequence

import numpy as np
import sympy as sp

from ..lie.numeric import exp_so3
from ..model import Model, Revolute, Spherical, t
from ..simulation import numeric_of
from ..simulation.angles import roll_pitch_yaw
from ..simulation.integrators import ModelSystem, System, integrate_fixed
from ..simulation.layout import RotationBlock, StateLayout
from . import appendix_d as ad
from .parameters import THESIS, model_parameters

__all__ = [
    "BoomMotion",
    "ReproductionError",
    "CompiledEquations",
    "CompiledSystem",
    "FreeJointSystem",
    "Case",
    "Run",
    "Difference",
    "ThesisComparison",
    "BudgetStep",
    "QUANTITIES",
    "simplified_model",
    "free_joint_model",
    "compiled",
    "simplified_run",
    "thesis_grid_case",
    "free_joint_parameters",
    "free_joint_run",
    "thesis_code_run",
    "reconstruct_rotations",
    "total_angular_momentum",
    "compare_runs",
    "thesis_comparison",
    "error_budget",
    "default_variants",
    "variant_table",
    "thesis_equation_rates",
    "plot_omega_figure",
    "plot_figures_4_to_6",
    "plot_roll_pitch_yaw",
    "plot_error_budget",
    "write_figures",
]

BoomMotion = Literal["angle", "rate"]
_BOOM_MOTIONS = ("angle", "rate")

#: The series :func:`compare_runs` compares: ω^(1) components (rad/s) and roll, pitch, yaw (rad).
QUANTITIES = ("omega1", "omega2", "omega3", "roll", "pitch", "yaw")


class ReproductionError(ValueError):
    """Bad input to a reproduction function; the message names the argument and the value."""


# ====================================================================== compiled equations
class CompiledEquations:
    """Eq. 61 of a derived model with the prescribed motions substituted, through the engine's numeric
    layer (:mod:`mfm_sym.numeric`, the same functions as ``derive(model).numeric``).

    At (t, q, u) and a parameter vector ``pv`` (:meth:`parameter_vector`, in :attr:`parameters`
    order): :meth:`accelerations` solves M*_ff u̇_f = (F* − N* q̇)_f − M*_fc q̈_c and
    :meth:`joint_forces` gives (M* q̈ − F* + N* q̇)_c, the generalized force each prescribed joint
    must receive (the motor torque, inverse dynamics). q, u are the free coordinates and speeds.
    """

    def __init__(self, derived):
        self.derived = derived
        self.model: Model = derived.model
        self.name = self.model.name
        self.numeric = derived.numeric
        self.coordinates = list(self.numeric.coordinates)
        self.speeds = list(self.numeric.speeds)
        self.parameters = list(self.numeric.parameters)
        #: names of the prescribed coordinates, in the order of their speeds
        self.prescribed = [q.name for q in self.numeric.equations.prescribed_coordinates]
        self._dicts: dict[tuple, dict] = {}

    # ------------------------------------------------------------------ parameters
    def parameter_vector(self, p: Mapping[str, float]) -> tuple[float, ...]:
        """The parameter values in :attr:`parameters` order; unknown, missing or non-finite values raise."""
        if not isinstance(p, Mapping):
            raise ReproductionError(f"model {self.name!r}: parameters must be a mapping of name to number, "
                                    f"got {type(p).__name__}")
        unknown = sorted(set(p) - set(self.parameters))
        if unknown:
            raise ReproductionError(f"model {self.name!r}: unknown parameter(s) {', '.join(unknown)} "
                                    f"(parameters: {', '.join(self.parameters)})")
        missing = [n for n in self.parameters if n not in p]
        if missing:
            raise ReproductionError(f"model {self.name!r}: missing value(s) for {', '.join(missing)}")
        out = []
        for n in self.parameters:
            v = p[n]
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v):
                raise ReproductionError(f"model {self.name!r}: parameter {n!r} must be a finite number, got {v!r}")
            out.append(float(v))
        return tuple(out)

    def _p(self, pv: Sequence[float]) -> dict:
        """The parameter dict of a vector, one object per vector (the engine's fast path keys on it)."""
        key = tuple(pv)
        d = self._dicts.get(key)
        if d is None:
            if len(key) != len(self.parameters):
                raise ReproductionError(f"model {self.name!r}: {len(self.parameters)} parameter values needed, "
                                        f"got {len(key)}")
            d = self._dicts[key] = dict(zip(self.parameters, key))
        return d

    # ------------------------------------------------------------------ evaluation
    def _state(self, q, u):
        q = np.asarray(q, dtype=float).reshape(-1)
        u = np.asarray(u, dtype=float).reshape(-1)
        if q.size != len(self.coordinates) or u.size != len(self.speeds):
            raise ReproductionError(f"model {self.name!r}: q needs {len(self.coordinates)} and u {len(self.speeds)} "
                                    f"values, got {q.size} and {u.size}")
        return q, u

    def rates(self, t_val: float, q, u, pv: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """(q̇, u̇) of the free configuration and speeds."""
        q, u = self._state(q, u)
        y = self.numeric.rhs(float(t_val), np.concatenate([q, u]), self._p(pv))
        return y[: q.size], y[q.size:]

    def accelerations(self, t_val: float, q, u, pv: Sequence[float]) -> np.ndarray:
        """u̇ of the free essential velocities (Eq. 61)."""
        q, u = self._state(q, u)
        return self.numeric.accelerations(float(t_val), q, u, self._p(pv))

    def mass_and_forcing(self, t_val: float, q, u, pv: Sequence[float]) -> tuple[np.ndarray, np.ndarray]:
        """(M*_ff, rhs_f) with M*_ff u̇_f = rhs_f = (F* − N* q̇)_f − M*_fc q̈_c."""
        q, u = self._state(q, u)
        return self.numeric.mass_matrix_and_forcing(float(t_val), q, u, self._p(pv))

    def joint_forces(self, t_val: float, q, u, pv: Sequence[float]) -> dict[str, float]:
        """The generalized force each prescribed joint needs (motor torque, kN·m), by coordinate name:
        M*_cf u̇_f + M*_cc q̈_c − (F* − N* q̇)_c."""
        q, u = self._state(q, u)
        return self.numeric.joint_forces(float(t_val), q, u, self._p(pv))

    # ------------------------------------------------------------------ whole runs
    def integrate(self, method: str, t0: float, t_end: float, dt: float, z0, pv: Sequence[float],
                  backend: Literal["auto", "c", "python"] = "auto") -> tuple[np.ndarray, np.ndarray]:
        """(t, z) of a fixed-step run from ``z0`` = (q, u): the loop of
        :func:`mfm_sym.simulation.integrate_fixed`, run in C by the model's library (``"c"``,
        ``dm.compile()``, built once per process and cached on disk), in Python (``"python"``), or in
        C when a C compiler is found (``"auto"``), as :func:`mfm_sym.simulation.numeric_of` chooses. Both do the same operations and differ by rounding
        only: about 1e-14 after a damped run afloat, while a chaotic run (the simplified model over
        the thesis's 150 s) amplifies it to about 1e-6."""
        p = self._p(pv)
        numeric = self._backend("integrate", backend)
        if numeric.backend == "c":
            ts, zs, _ = numeric.simulate_fixed(method, t0, t_end, dt, z0, p)
        else:
            ts, zs, _ = integrate_fixed(ModelSystem(numeric, p), method, t0, t_end, dt, z0)
        return ts, zs

    def joint_forces_along(self, ts, zs, pv: Sequence[float],
                           backend: Literal["auto", "c", "python"] = "auto") -> dict[str, np.ndarray]:
        """:meth:`joint_forces` at every sample of a run (t, z) of :meth:`integrate`, by coordinate name:
        one batched call of the backend :meth:`integrate` takes for the same ``backend``."""
        nq = len(self.coordinates)
        zs = np.asarray(zs, dtype=float)
        return self._backend("joint_forces_along", backend).joint_forces(np.asarray(ts, dtype=float), zs[:, :nq],
                                                                        zs[:, nq:], self._p(pv))

    def _backend(self, caller: str, backend: str):
        if backend not in ("auto", "c", "python"):
            raise ReproductionError(f"{caller}: backend must be 'auto', 'c' or 'python', got {backend!r}")
        return numeric_of(self.derived, backend)

    def prescribed_values(self, t_val: float, pv: Sequence[float]) -> np.ndarray:
        """Rows (q, q̇, q̈) of the prescribed coordinates at t (a number, or a vector of times: one row
        block per time), in :attr:`prescribed` order."""
        return self.numeric.prescribed(t_val, self._p(pv))


class CompiledSystem(ModelSystem):
    """A :class:`CompiledEquations` with parameter values, as a system for :mod:`mfm_sym.simulation`."""

    def __init__(self, equations: CompiledEquations, parameters: Mapping[str, float]):
        self.equations = equations
        self.pv = equations.parameter_vector(parameters)
        super().__init__(equations.numeric, equations._p(self.pv))


def simplified_model(boom_motion: BoomMotion = "rate") -> Model:
    """:func:`mfm_sym.models.simplified_ship_crane` with ξ = A sin(2πft) (``"angle"``, Eq. 70) or
    ξ̇ = A sin(2πft), ξ(0) = 0 (``"rate"``, appendix D); crane massless, φ̇ = ``phi_rate``."""
    from .. import models

    _check_motion(boom_motion)
    A, f = sp.symbols("A f", real=True)
    harmonic = A * sp.sin(2 * sp.pi * f * t)
    if boom_motion == "angle":
        return models.simplified_ship_crane(boom_angle=harmonic, massless_crane=True)
    return models.simplified_ship_crane(boom_rate=harmonic, massless_crane=True)


def free_joint_model() -> Model:
    """The thesis's equations: section 4's ship, massless crane and boom with the crane and boom
    joints *free* (no motor torque, φ and ξ not prescribed), as appendix D solves Eq. 61
    (``ddq = invMstar*(-Nstar*dq)``, {F*} dropped)."""
    m = Model("thesis_free_joints", dim=3)
    m.description = "Section 4's ship, crane and boom with free crane and boom joints (appendix D's solve)."
    m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Spherical())
    m.add_body("crane", mass=0, inertia=(0, 0, 0), parent="ship", joint=Revolute("phi", axis=(0, 0, 1)))
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane", joint=Revolute("xi", axis=(0, 1, 0)))
    return m


@lru_cache(maxsize=None)
def compiled(kind: str) -> CompiledEquations:
    """Compiled equations, built once per process: ``"angle"``, ``"rate"`` (the simplified model)
    or ``"free"`` (:func:`free_joint_model`)."""
    from ..derivation import derive

    if kind == "free":
        return CompiledEquations(derive(free_joint_model()))
    _check_motion(kind)
    return CompiledEquations(derive(simplified_model(kind)))  # type: ignore[arg-type]


def _check_motion(boom_motion) -> None:
    if boom_motion not in _BOOM_MOTIONS:
        raise ReproductionError(f"boom_motion must be 'angle' (Eq. 70) or 'rate' (appendix D), got {boom_motion!r}")


# ====================================================================== cases and runs
@dataclass(frozen=True)
class Case:
    """One run of the simplified model: boom motion reading, inertia readings, inputs, time grid."""

    boom_motion: BoomMotion = "rate"
    ship_axes: Literal["printed", "corrected"] = "printed"
    boom_inertia_unit: Literal["tonne_m2", "kg_m2"] = "tonne_m2"
    phi_rate: float = THESIS["phi_rate"].value
    A: float = THESIS["A"].value
    f: float = THESIS["f"].value
    dt: float = THESIS["dt"].value
    t_start: float = 0.0
    t_end: float = THESIS["t_end"].value
    omega0: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        _check_motion(self.boom_motion)
        if self.ship_axes not in ("printed", "corrected"):
            raise ReproductionError(f"Case.ship_axes must be 'printed' or 'corrected', got {self.ship_axes!r}")
        if self.boom_inertia_unit not in ("tonne_m2", "kg_m2"):
            raise ReproductionError(f"Case.boom_inertia_unit must be 'tonne_m2' or 'kg_m2', got {self.boom_inertia_unit!r}")
        for name in ("phi_rate", "A", "f", "dt", "t_start", "t_end"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                raise ReproductionError(f"Case.{name} must be a finite number, got {v!r}")
        if self.f <= 0:
            raise ReproductionError(f"Case.f must be a positive frequency (Hz), got {self.f!r}")
        if self.dt <= 0:
            raise ReproductionError(f"Case.dt must be positive, got {self.dt!r}")
        if self.t_end <= self.t_start:
            raise ReproductionError(f"Case.t_end ({self.t_end}) must be later than Case.t_start ({self.t_start})")
        if len(self.omega0) != 3 or not all(math.isfinite(float(w)) for w in self.omega0):
            raise ReproductionError(f"Case.omega0 must be three finite numbers, got {self.omega0!r}")

    @property
    def label(self) -> str:
        """A short description, e.g. ``boom rate A sin ωt (appendix D); Eq. 63 as printed; …``."""
        motion = "boom angle A sin ωt (Eq. 70)" if self.boom_motion == "angle" else "boom rate A sin ωt (appendix D)"
        axes = "Eq. 63 as printed" if self.ship_axes == "printed" else "Eq. 63 axes corrected"
        unit = "boom J as printed (t·m²)" if self.boom_inertia_unit == "tonne_m2" else "boom J read as kg·m²"
        return f"{motion}; {axes}; {unit}"

    def parameters(self) -> dict[str, float]:
        """Parameter values of :func:`simplified_model` for this case."""
        p = model_parameters(self.ship_axes, self.boom_inertia_unit)
        p.update(phi_rate=float(self.phi_rate), A=float(self.A), f=float(self.f))
        wanted = compiled(self.boom_motion).parameters
        return {k: p[k] for k in wanted}


@dataclass(frozen=True)
class Run:
    """ω^(1)(t), R^(1)(t) and the crane and boom motion of one run (and the motor torques if known)."""

    label: str
    t: np.ndarray  #: (N,) s
    omega: np.ndarray  #: (N, 3) ω^(1), ship components, rad/s
    R: np.ndarray  #: (N, 3, 3) R^(1)
    crane_angle: np.ndarray  #: φ (rad)
    crane_rate: np.ndarray  #: φ̇ (rad/s)
    boom_angle: np.ndarray  #: ξ (rad)
    boom_rate: np.ndarray  #: ξ̇ (rad/s), the dashed line of Figures 4–6 is ξ̇/20
    source: str
    torques: dict[str, np.ndarray] = field(default_factory=dict)  #: 'phi' → M_m^(c), 'xi' → M_m^(b), kN·m
    parameters: dict[str, float] = field(default_factory=dict)
    wall_time_s: float = float("nan")

    @property
    def angles(self) -> np.ndarray:
        """(roll, pitch, yaw)(t) of R^(1), Z-Y-X (:mod:`mfm_sym.simulation.angles`), unwrapped in time."""
        return np.unwrap(roll_pitch_yaw(self.R), axis=0)

    def series(self, name: str) -> np.ndarray:
        """``omega1`` … ``omega3``, ``roll``, ``pitch``, ``yaw`` (unwrapped) by name."""
        if name in ("omega1", "omega2", "omega3"):
            return self.omega[:, int(name[-1]) - 1]
        if name in ("roll", "pitch", "yaw"):
            return self.angles[:, ("roll", "pitch", "yaw").index(name)]
        raise ReproductionError(f"Run.series: no series {name!r}; choose one of {', '.join(QUANTITIES)}")

    def orthogonality_error(self) -> float:
        """max over t of ‖RᵀR − I‖ (max-abs entry)."""
        return float(np.abs(np.einsum("nji,njk->nik", self.R, self.R) - np.eye(3)).max())


def _frozen(run: Run) -> Run:
    """Make the arrays of a cached run read-only (runs are shared between callers)."""
    for a in (run.t, run.omega, run.R, run.crane_angle, run.crane_rate, run.boom_angle, run.boom_rate,
              *run.torques.values()):
        a.setflags(write=False)
    return run


def simplified_run(case: Case = Case(), *, torques: bool = True, method: str = "midpoint") -> Run:
    """The simplified model of section 4 for ``case``: RK4 for ω^(1) and R^(1) by Eq. 68 (``"midpoint"``).

    ``method`` may also be ``"lie-rk4"`` or ``"rk4"`` (:mod:`mfm_sym.simulation.integrators`).
    With ``torques`` the motor torques the prescribed crane and boom need are evaluated at every
    sample (inverse dynamics, :meth:`CompiledEquations.joint_forces`). Runs are cached per
    process; their arrays are read-only.
    """
    if not isinstance(case, Case):
        raise ReproductionError(f"simplified_run needs a Case, got {type(case).__name__}")
    if method not in ("midpoint", "lie-rk4", "rk4"):
        raise ReproductionError(f"simplified_run: method must be 'midpoint', 'lie-rk4' or 'rk4', got {method!r}")
    return _simplified_run(case, bool(torques), method)


@lru_cache(maxsize=64)
def _simplified_run(case: Case, torques: bool, method: str) -> Run:
    eqs = compiled(case.boom_motion)
    p = case.parameters()
    pv = eqs.parameter_vector(p)
    z0 = np.concatenate([np.eye(3).reshape(-1), np.asarray(case.omega0, dtype=float)])
    start = time.perf_counter()
    ts, zs = eqs.integrate(method, case.t_start, case.t_end, case.dt, z0, pv)
    run = _run_from_states(eqs, pv, ts, zs, torques, case.label,
                           f"mfm_sym: Eq. 61 with the crane and boom prescribed; {method} (RK4 + Eq. 68 for R)"
                           if method == "midpoint" else f"mfm_sym: Eq. 61 with the crane and boom prescribed; {method}",
                           p)
    return _frozen(replace(run, wall_time_s=time.perf_counter() - start))


def _run_from_states(eqs: CompiledEquations, pv, ts, zs, torques: bool, label: str, source: str, p) -> Run:
    nq = len(eqs.coordinates)
    ts = np.asarray(ts, dtype=float)
    pres = eqs.prescribed_values(ts, pv)  # (N, 2, 3): phi, xi
    idx = {n: i for i, n in enumerate(eqs.prescribed)}
    tq: dict[str, np.ndarray] = {}
    if torques:  # one batched call over the samples
        tq = eqs.joint_forces_along(ts, zs, pv)
    return Run(label=label, t=np.asarray(ts, dtype=float), omega=zs[:, nq:nq + 3].copy(),
               R=zs[:, :9].reshape(-1, 3, 3).copy(), crane_angle=pres[:, idx["phi"], 0],
               crane_rate=pres[:, idx["phi"], 1], boom_angle=pres[:, idx["xi"], 0], boom_rate=pres[:, idx["xi"], 1], source=source,
               torques=tq, parameters=dict(p))


# ====================================================================== the thesis's equations and code
class FreeJointSystem(System):
    """The thesis's ω̇ equations as a system for :mod:`mfm_sym.simulation`: rows 4–6 of Eq. 61 solved
    with the crane and boom joints free (:func:`free_joint_model`), with φ, φ̇, ξ, ξ̇ replaced by
    ``motion(t)`` afterwards, as appendix D does. State: R^(1) (9) and ω^(1) (3)."""

    def __init__(self, parameters: Mapping[str, float], motion: Callable[[float], tuple[float, float, float, float]]):
        super().__init__()
        self.equations = compiled("free")
        self.pv = self.equations.parameter_vector(parameters)
        self.motion = motion
        self.name = "thesis_free_joints"
        self.layout = StateLayout.from_blocks(9, 3, [RotationBlock("ship", 1, np.arange(9), np.arange(3))])

    def omega_dot(self, t_val: float, R: np.ndarray, w: np.ndarray) -> np.ndarray:
        """ω̇^(1) of the thesis's reading at (t, R, ω)."""
        phi, dphi, xi, dxi = self.motion(t_val)
        q = np.concatenate([np.asarray(R, dtype=float).reshape(-1), [phi, xi]])
        u = np.concatenate([np.asarray(w, dtype=float).reshape(-1), [dphi, dxi]])
        return self.equations.accelerations(t_val, q, u, self.pv)[:3]

    def vector_rate(self, t_val, rotations, y):
        self.evaluations += 1
        return self.omega_dot(t_val, rotations[0], y)

    def flat_rate(self, t_val, z):
        self.evaluations += 1
        R = z[:9].reshape(3, 3)
        w = z[9:]
        wt = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        return np.concatenate([(R @ wt).reshape(-1), self.omega_dot(t_val, R, w)])


def free_joint_parameters(case: Case) -> dict[str, float]:
    """Parameter values of :func:`free_joint_model` for the inertias of ``case``."""
    p = model_parameters(case.ship_axes, case.boom_inertia_unit)
    return {k: p[k] for k in compiled("free").parameters}


def _coded_motion(t_val: float) -> tuple[float, float, float, float]:
    """φ, φ̇, ξ, ξ̇ as ``craneOnShip`` codes them (ξ = −A cos(ωt)/t, ω = 2·3.1416·f)."""
    return (ad.PHI_RATE_CODED * t_val, ad.PHI_RATE_CODED, ad.boom_angle_as_coded(t_val),
            ad.boom_rate_as_coded(t_val))


def _printed_motion(t_val: float) -> tuple[float, float, float, float]:
    """φ, φ̇, ξ, ξ̇ with the rounded numbers ``vpa(…, 3)`` printed into f1, f2 (φ = 0.15 t,
    ξ = −1.41 cos(0.314 t)/t, ξ̇ = 1.414 sin(0.314 t))."""
    return 0.15 * t_val, 0.15, -1.41 * math.cos(0.314 * t_val) / t_val, 1.414 * math.sin(0.314 * t_val)


def thesis_equation_rates(t_val: float, omega, boom_angle: Literal["printed", "coded", "integrated"] = "printed",
                          case: Case | None = None) -> np.ndarray:
    """ω̇^(1) of the thesis's equations derived here with mfm_sym: Eq. 61 with free crane and boom
    joints, the prescribed φ, φ̇, ξ, ξ̇ substituted (appendix D's ``ddq(4:6)``), at ship rate ``omega``.

    ``boom_angle``: ``"printed"`` uses the rounded arguments printed in f1, f2 (so the result
    should equal the printed f1, f2, f3 to their three digits), ``"coded"`` appendix D's
    ξ = −A cos(ωt)/t with ω = 2·3.1416 f, ``"integrated"`` ξ = (A/ω)(1 − cos ωt) of ``case``.
    Inertias from ``case`` (default: as printed).
    """
    case = case or Case()
    motions = {"printed": _printed_motion, "coded": _coded_motion}
    if boom_angle == "integrated":
        motion = _rate_motion(case)
    elif boom_angle in motions:
        motion = motions[boom_angle]
    else:
        raise ReproductionError(f"thesis_equation_rates: boom_angle must be 'printed', 'coded' or 'integrated', "
                                f"got {boom_angle!r}")
    if boom_angle != "integrated" and not float(t_val) > 0:
        raise ReproductionError(f"thesis_equation_rates: the {boom_angle} boom angle is singular at t = 0; "
                                f"give t > 0, got {t_val!r}")
    system = FreeJointSystem(free_joint_parameters(case), motion)
    return system.omega_dot(float(t_val), np.eye(3), np.asarray(omega, dtype=float))


def _rate_motion(case: Case) -> Callable[[float], tuple[float, float, float, float]]:
    w = 2 * math.pi * case.f
    A, dphi = case.A, case.phi_rate

    def motion(tv: float) -> tuple[float, float, float, float]:
        if case.boom_motion == "rate":
            return dphi * tv, dphi, A / w * (1 - math.cos(w * tv)), A * math.sin(w * tv)
        return dphi * tv, dphi, A * math.sin(w * tv), A * w * math.cos(w * tv)

    return motion


def free_joint_run(case: Case = Case(), *, coded_boom_angle: bool = False) -> Run:
    """The thesis's equations (free joints, prescribed rates substituted) integrated like
    :func:`simplified_run`; with ``coded_boom_angle`` ξ = −A cos(ωt)/t of appendix D
    (then ``case.t_start`` must be positive)."""
    if not isinstance(case, Case):
        raise ReproductionError(f"free_joint_run needs a Case, got {type(case).__name__}")
    if coded_boom_angle and case.t_start <= 0:
        raise ReproductionError("free_joint_run: the coded boom angle -A*cos(w*t)/t needs Case.t_start > 0")
    return _free_joint_run(case, bool(coded_boom_angle))


@lru_cache(maxsize=16)
def _free_joint_run(case: Case, coded_boom_angle: bool) -> Run:
    motion = _coded_motion if coded_boom_angle else _rate_motion(case)
    system = FreeJointSystem(free_joint_parameters(case), motion)
    z0 = np.concatenate([np.eye(3).reshape(-1), np.asarray(case.omega0, dtype=float)])
    start = time.perf_counter()
    ts, zs, _ = integrate_fixed(system, "midpoint", case.t_start, case.t_end, case.dt, z0)
    m = np.array([motion(float(tk)) for tk in ts])
    label = "thesis's equations (free joints)" + (", coded ξ" if coded_boom_angle else f"; {case.label}")
    return _frozen(Run(label=label, t=ts, omega=zs[:, 9:12].copy(), R=zs[:, :9].reshape(-1, 3, 3).copy(),
               crane_angle=m[:, 0], crane_rate=m[:, 1], boom_angle=m[:, 2], boom_rate=m[:, 3],
               source="mfm_sym: Eq. 61 with free crane and boom joints, prescribed rates substituted; RK4 + Eq. 68",
               parameters=free_joint_parameters(case), wall_time_s=time.perf_counter() - start))


def reconstruct_rotations(t_grid, omega, R0=None) -> np.ndarray:
    """R(t_k) from ω(t_k) by Eq. 68–69 with the mean rate: R_{k+1} = R_k exp(Δt ω̃), ω = ½(ω_k + ω_{k+1})."""
    tt = np.asarray(t_grid, dtype=float)
    w = np.asarray(omega, dtype=float)
    if tt.ndim != 1 or w.shape != (tt.size, 3):
        raise ReproductionError(f"reconstruct_rotations: need t of shape (N,) and omega of shape (N, 3), "
                                f"got {tt.shape} and {w.shape}")
    R = np.empty((tt.size, 3, 3))
    R[0] = np.eye(3) if R0 is None else np.asarray(R0, dtype=float)
    for k in range(tt.size - 1):
        R[k + 1] = R[k] @ exp_so3(0.5 * (w[k] + w[k + 1]), tt[k + 1] - tt[k])
    return R


def thesis_code_run(stage_times: Literal["as_printed", "classical"] = "as_printed") -> Run:
    """What ``getOmegaRK4`` computed (appendix D, printed f1–f3), with R^(1) rebuilt from its ω by
    Eq. 68 (the listing itself never does; the text says it should). Cached; arrays read-only."""
    if stage_times not in ("as_printed", "classical"):
        raise ReproductionError(f"thesis_code_run: stage_times must be 'as_printed' or 'classical', got {stage_times!r}")
    return _thesis_code_run(stage_times)


@lru_cache(maxsize=2)
def _thesis_code_run(stage_times: str) -> Run:
    start = time.perf_counter()
    r = ad.get_omega_rk4(stage_times)
    omega = np.column_stack([r.w1, r.w2, r.w3])
    return _frozen(Run(label="thesis's code (getOmegaRK4" + (")" if stage_times == "as_printed" else ", classical stages)"),
               t=r.t, omega=omega, R=reconstruct_rotations(r.t, omega), crane_angle=ad.PHI_RATE_CODED * r.t,
               crane_rate=np.full(r.t.size, ad.PHI_RATE_CODED), boom_angle=ad.boom_angle_as_coded(r.t), boom_rate=ad.boom_rate_as_coded(r.t),
               source="appendix D getOmegaRK4 with the printed f1, f2, f3 (mfm_sym.thesis.appendix_d)",
               parameters={"phi_rate": ad.PHI_RATE_CODED, "A": ad.A_CODED, "omega": ad.W_CODED},
               wall_time_s=time.perf_counter() - start))


# ====================================================================== physics checks
def total_angular_momentum(run: Run, case: Case | None = None) -> np.ndarray:
    """H(t) = R^(1) J^(1) ω^(1) + R^(3) J^(3) ω^(3) (inertial components, about the common CM).

    ω^(3) from Eq. 28, R^(3) = R^(1) R^(2/1) R^(3/2) (Eq. 19, 26); the inertias are those of
    ``case``, or of the run's own parameters when ``case`` is None (the thesis's code run has
    none: give the case). With no external moment about the fixed CM, H is constant for the
    true motion.
    """
    names = ("J11", "J12", "J13", "J31", "J32", "J33")
    if case is not None:
        p = model_parameters(case.ship_axes, case.boom_inertia_unit)
    elif all(n in run.parameters for n in names):
        p = run.parameters
    else:
        raise ReproductionError(f"total_angular_momentum: the run {run.label!r} carries no inertias; pass its Case")
    J1 = np.diag([p["J11"], p["J12"], p["J13"]])
    J3 = np.diag([p["J31"], p["J32"], p["J33"]])
    e2, e3 = np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])
    H = np.empty((run.t.size, 3))
    for k in range(run.t.size):
        c, s = math.cos(run.crane_angle[k]), math.sin(run.crane_angle[k])
        R21 = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        cx, sx = math.cos(run.boom_angle[k]), math.sin(run.boom_angle[k])
        R32 = np.array([[cx, 0.0, sx], [0.0, 1.0, 0.0], [-sx, 0.0, cx]])
        R31 = R21 @ R32
        w = run.omega[k]
        w3 = R31.T @ w + R32.T @ e3 * run.crane_rate[k] + e2 * run.boom_rate[k]
        H[k] = run.R[k] @ (J1 @ w) + run.R[k] @ R31 @ (J3 @ w3)
    return H


# ====================================================================== comparisons
@dataclass(frozen=True)
class Difference:
    """How far one series is from a reference series on the same grid."""

    quantity: str
    max_abs: float
    rms: float
    reference_peak: float  #: max |reference|
    other_peak: float  #: max |other|

    @property
    def relative(self) -> float:
        """max |other − reference| / max |reference| (inf if the reference is zero)."""
        return self.max_abs / self.reference_peak if self.reference_peak > 0 else math.inf


def compare_runs(reference: Run, other: Run, quantities: Sequence[str] = QUANTITIES) -> dict[str, Difference]:
    """Max-abs and RMS differences of ``other`` from ``reference``, series by series (same time grid)."""
    if reference.t.shape != other.t.shape or np.abs(reference.t - other.t).max() > 1e-9:
        raise ReproductionError(
            f"compare_runs: the runs have different time grids ({reference.t.size} samples from "
            f"{reference.t[0]:g} s and {other.t.size} from {other.t[0]:g} s); run them on the same grid, "
            "e.g. Case(t_start=0.01, t_end=149.96) for the thesis's 0.01:0.05:150")
    out = {}
    for q in quantities:
        a, b = reference.series(q), other.series(q)
        d = b - a
        out[q] = Difference(q, float(np.abs(d).max()), float(np.sqrt(np.mean(d * d))),
                            float(np.abs(a).max()), float(np.abs(b).max()))
    return out


def thesis_grid_case(**kw) -> Case:
    """A :class:`Case` on the thesis's time grid 0.01:0.05:150 (``getOmegaRK4``), other fields from ``kw``."""
    tv = ad.time_vector()
    return Case(t_start=float(tv[0]), t_end=float(tv[-1]), **kw)


@dataclass(frozen=True)
class ThesisComparison:
    """The thesis's code beside the correct solution for the same inputs, on the thesis's time grid."""

    thesis: Run
    correct: Run
    differences: dict[str, Difference]


def thesis_comparison() -> ThesisComparison:
    """``getOmegaRK4`` as printed versus Eq. 61 with the crane and boom prescribed, for the same
    inputs (ξ̇ = A sin ωt, A = 1.414, f = 0.05 Hz, φ̇ = 0.15 rad/s, inertias as printed) on the
    thesis's grid 0.01:0.05:150."""
    thesis = thesis_code_run("as_printed")
    correct = simplified_run(thesis_grid_case(boom_motion="rate"))
    correct = replace(correct, label="correct: crane and boom driven on their path (mfm_sym)")
    return ThesisComparison(thesis, correct, compare_runs(correct, thesis))


@dataclass(frozen=True)
class BudgetStep:
    """One step of :func:`error_budget`: the run and how far it moved from the previous step."""

    label: str
    change: str
    run: Run
    from_previous: dict[str, Difference] | None


def error_budget() -> list[BudgetStep]:
    """From the thesis's code to the corrected model, one correction at a time (thesis grid).

    0. ``getOmegaRK4`` as printed; 1. RK4 stages at t, t + Δt/2, t + Δt/2, t + Δt; 2. the boom
    angle integrated from its rate, (A/ω)(1 − cos ωt) (and π for 3.1416; still free joints);
    3. the crane and boom driven on their prescribed path (the motor torques included); 4. Eq. 63
    with its axes corrected; 5. the boom inertia read as kg·m².
    """
    base = thesis_grid_case(boom_motion="rate")
    runs = [
        ("thesis's code as printed", "", thesis_code_run("as_printed")),
        ("RK4 stage times", "K2, K3 at t + Δt/2 and K4 at t + Δt", thesis_code_run("classical")),
        ("boom angle", "ξ = (A/ω)(1 − cos ωt) instead of −A cos(ωt)/t; free joints as in the thesis",
         free_joint_run(base)),
        ("prescribed joints", "crane and boom driven on their path (Eq. 61 rows of ω^(1) with F* of the motors)",
         simplified_run(base)),
        ("Eq. 63 axes", "ship inertia with e1 along the length", simplified_run(replace(base, ship_axes="corrected"))),
        ("boom inertia unit", "printed J^(3) read as kg·m²",
         simplified_run(replace(base, ship_axes="corrected", boom_inertia_unit="kg_m2"))),
    ]
    out: list[BudgetStep] = []
    prev: Run | None = None
    for label, change, run in runs:
        run = replace(run, label=label)
        out.append(BudgetStep(label, change, run, compare_runs(prev, run) if prev is not None else None))
        prev = run
    return out


def default_variants() -> list[Case]:
    """The eight simplified-model runs: boom motion (angle, rate) × Eq. 63 axes × boom inertia unit."""
    return [Case(boom_motion=m, ship_axes=a, boom_inertia_unit=u)
            for m in _BOOM_MOTIONS for a in ("printed", "corrected") for u in ("tonne_m2", "kg_m2")]


def variant_table(cases: Sequence[Case] | None = None) -> list[dict[str, object]]:
    """Peak |ω_k|, peak |roll|, |pitch|, |yaw| (deg), peak motor torques (kN·m) and the angular
    momentum drift of each case (default :func:`default_variants`)."""
    rows = []
    for case in cases if cases is not None else default_variants():
        r = simplified_run(case)
        H = total_angular_momentum(r, case)
        ang = np.degrees(np.abs(r.angles)).max(axis=0)
        rows.append({
            "case": case.label, "boom_motion": case.boom_motion, "ship_axes": case.ship_axes,
            "boom_inertia_unit": case.boom_inertia_unit,
            "peak_omega1": float(np.abs(r.omega[:, 0]).max()), "peak_omega2": float(np.abs(r.omega[:, 1]).max()),
            "peak_omega3": float(np.abs(r.omega[:, 2]).max()),
            "peak_roll_deg": float(ang[0]), "peak_pitch_deg": float(ang[1]), "peak_yaw_deg": float(ang[2]),
            "peak_crane_torque_kNm": float(np.abs(r.torques["phi"]).max()),
            "peak_boom_torque_kNm": float(np.abs(r.torques["xi"]).max()),
            "angular_momentum_drift": float(np.abs(H - H[0]).max() / max(np.abs(H).max(), 1e-300)),
            "wall_time_s": r.wall_time_s,
        })
    return rows


# ====================================================================== plots
_AXIS_NAMES = ("Roll", "Pitch", "Yaw")
_STYLES = [dict(color="0.55", lw=1.6), dict(color="k", lw=1.0), dict(color="tab:blue", lw=1.0),
           dict(color="tab:red", lw=1.0), dict(color="tab:green", lw=1.0), dict(color="tab:purple", lw=1.0)]


def _figure(figsize=(8.0, 4.0)):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def _check_runs(runs) -> list[Run]:
    runs = list(runs)
    if not runs or not all(isinstance(r, Run) for r in runs):
        raise ReproductionError("plot: give one or more Run objects")
    return runs


def plot_omega_figure(component: int, runs: Sequence[Run], path, *, dashed: Run | None = None) -> Path:
    """Figure 4, 5 or 6 of the thesis (``component`` 1, 2, 3): ω_k^(1)(t) of each run (solid) and
    the boom rate ξ̇/20 (dashed, of ``dashed`` or the first run). Writes ``path``; returns it."""
    if component not in (1, 2, 3):
        raise ReproductionError(f"plot_omega_figure: component must be 1, 2 or 3, got {component!r}")
    runs = _check_runs(runs)
    fig = _figure()
    ax = fig.subplots()
    for r, style in zip(runs, _STYLES * 3):
        ax.plot(r.t, r.omega[:, component - 1], label=r.label, **style)
    d = dashed or runs[0]
    ax.plot(d.t, d.boom_rate / 20, "-.k", lw=0.8, label=r"boom rate $\dot{\xi}/20$")
    ax.set_xlabel("time [s]")
    ax.set_ylabel(f"Omega {component} [rad/s]")
    ax.set_title(f"Figure {component + 3}: Omega {component}, {_AXIS_NAMES[component - 1]}")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper right", fontsize="small")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def plot_figures_4_to_6(runs: Sequence[Run], directory, prefix: str = "figure") -> list[Path]:
    """Figures 4, 5, 6 for ``runs`` as ``<prefix>4.png`` … ``<prefix>6.png`` in ``directory``."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    return [plot_omega_figure(k, runs, d / f"{prefix}{k + 3}.png") for k in (1, 2, 3)]


def plot_roll_pitch_yaw(runs: Sequence[Run], path) -> Path:
    """Roll, pitch and yaw (deg) from the reconstructed R^(1) of each run, three stacked panels."""
    runs = _check_runs(runs)
    fig = _figure((8.0, 7.0))
    axes = fig.subplots(3, 1, sharex=True)
    for r, style in zip(runs, _STYLES * 3):
        ang = np.degrees(r.angles)
        for j, ax in enumerate(axes):
            ax.plot(r.t, ang[:, j], label=r.label, **style)
    for j, ax in enumerate(axes):
        ax.set_ylabel(f"{_AXIS_NAMES[j].lower()} [deg]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize="small")
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(r"Ship orientation from $R^{(1)}$ (Eq. 68), $R = R_3(\mathrm{yaw})\,R_2(\mathrm{pitch})\,R_1(\mathrm{roll})$")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def plot_error_budget(steps: Sequence[BudgetStep], path) -> Path:
    """ω^(1) after each step of :func:`error_budget`, one panel per component."""
    steps = list(steps)
    fig = _figure((8.0, 7.5))
    axes = fig.subplots(3, 1, sharex=True)
    for s, style in zip(steps, _STYLES * 3):
        for j, ax in enumerate(axes):
            ax.plot(s.run.t, s.run.omega[:, j], label=s.label, **style)
    for j, ax in enumerate(axes):
        ax.set_ylabel(f"$\\omega_{j + 1}$ [rad/s]")
        ax.grid(True, alpha=0.3)
    axes[0].legend(loc="upper right", fontsize="x-small", ncol=2)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle("From the thesis's code to the corrected model, one correction at a time")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def write_figures(directory) -> dict[str, Path]:
    """Every figure of the reproduction, as PNGs in ``directory``:

    ``figure4.png`` … ``figure6.png`` (the thesis's code beside the correct solution for its
    inputs), ``figure4_eq70.png`` … (Eq. 70's angle reading with the printed and the corrected
    inertias), ``roll_pitch_yaw.png`` (those runs), ``roll_pitch_yaw_corrected.png`` (both boom
    readings with the corrected inertias, where the angles stay small) and ``error_budget.png``.
    """
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    cmp_ = thesis_comparison()
    out: dict[str, Path] = {}
    for k, p in zip((4, 5, 6), plot_figures_4_to_6([cmp_.thesis, cmp_.correct], d)):
        out[f"figure{k}"] = p
    eq70 = [simplified_run(Case(boom_motion="angle")),
            simplified_run(Case(boom_motion="angle", ship_axes="corrected", boom_inertia_unit="kg_m2"))]
    for k, p in zip((4, 5, 6), plot_figures_4_to_6(eq70, d, prefix="figure_eq70_")):
        out[f"figure{k}_eq70"] = p
    out["roll_pitch_yaw"] = plot_roll_pitch_yaw([cmp_.thesis, cmp_.correct, *eq70], d / "roll_pitch_yaw.png")
    corrected = [simplified_run(Case(boom_motion=m, ship_axes="corrected", boom_inertia_unit="kg_m2"))
                 for m in ("rate", "angle")]
    out["roll_pitch_yaw_corrected"] = plot_roll_pitch_yaw(corrected, d / "roll_pitch_yaw_corrected.png")
    out["error_budget"] = plot_error_budget(error_budget(), d / "error_budget.png")
    return out
