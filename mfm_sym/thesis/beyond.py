"""Beyond the thesis: the full ship–crane (Eq. 61) afloat, the motor torques, what each of
section 4's simplifications changes, and a parameter study.

The model is :func:`mfm_sym.models.ship_crane_at_sea`: a free ship (or one pinned at its CM,
Eq. 62) with buoyancy, hydrostatic restoring written with R^(1) (−Δ g GMt R32 in roll,
+Δ g GMl R31 in pitch), linear damping in roll, pitch and yaw, a heave spring, a crane slewing at
``phi_rate`` and a boom luffing as ξ = A sin(2π t / T_boom). Both are prescribed; the torques
the crane and boom motors need come from the inverse dynamics (``joint_forces``).

Values chosen here (:data:`AFLOAT_NOTES` gives each one's source):

* hull: the thesis's solid cuboid, 85 × 22 × 10 m, 4100 t, CM at mid-height (Eq. 63), with
  Eq. 63's axes corrected; floating as a box in sea water (ρ = 1.025 t/m³), the displacement
  Δ = m1 + m2 + m3 gives the draft T = Δ/(ρ L B) ≈ 2.2 m, KB = T/2, BM = B²/(12 T) (roll) and
  L²/(12 T) (pitch). The restoring moments act about the ship's own CM, so GMt = KB + BM − h/2
  ≈ 14.6 m and GMl ≈ 274 m (:func:`box_hydrostatics`); the raised crane and boom then lower the
  system's stability by themselves, through their weights. A box with this shallow draft is
  far stiffer than a working vessel (GMt of order 1–3 m), so :func:`simplification_table`
  also shows GMt = 1.5 m;
* damping: 5 % of critical in roll and 20 % in pitch (typical at zero speed without
  bilge keels; pitch is damped strongly by wave radiation), and a 30 s decay of yaw rate
  (no restoring); heave: the box's waterplane stiffness ρ g L B, undamped;
* crane tower (massless in the thesis, Eq. 64): 50 t, a thin-walled tube of radius 1.5 m
  from the deck (5 m above the ship's CM) to the crane top, its CM at the 13.208 m of appendix D;
* boom: 85.2 t, the printed J^(3) read as kg·m² (:func:`mfm_sym.thesis.errata.boom_inertia_plausibility`),
  hinge at the crane top 17.012 m above the ship's CM, CM at half the 23.899 m outreach along
  the boom (the same geometry as :mod:`mfm_sym.webview`); φ̇ = 0.15 rad/s; A = 81°/2 and
  T_boom = 20 s (Dynamics.js's luffing, 1/f of section 4).

Runs start from rest, upright, at x^(1) = 0 and use the fourth-order SO(3) scheme ``lie-rk4``
of :mod:`mfm_sym.simulation` with Δt = 0.05 s. Units: tonne, metre, second (kN, kN·m).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..simulation.angles import roll_pitch_yaw
from .parameters import THESIS, ship_inertia
from .reproduction import CompiledEquations, ReproductionError

__all__ = [
    "RHO_SEA",
    "BoxHydrostatics",
    "box_hydrostatics",
    "afloat_parameters",
    "AFLOAT_NOTES",
    "compiled_at_sea",
    "derived_at_sea",
    "roll_natural_period",
    "excitation_periods",
    "roll_resonance_sweep",
    "AtSeaRun",
    "at_sea_run",
    "static_heel",
    "Variant",
    "SIMPLIFICATIONS",
    "simplification_table",
    "torque_summary",
    "ParameterStudy",
    "parameter_study",
    "DEFAULT_SLEW_RATES",
    "DEFAULT_AMPLITUDES",
    "plot_torques",
    "plot_simplifications",
    "plot_parameter_study",
    "write_figures",
]

from ..hydrostatics import _CRANE_MASS, RHO_SEA, AT_SEA_NOTES, BoxHydrostatics, at_sea_parameters  # noqa: F401
from ..hydrostatics import box_hydrostatics as _box_hydrostatics
from ..model import ModelError


def box_hydrostatics(displacement: float | None = None, **options) -> BoxHydrostatics:
    """:func:`mfm_sym.hydrostatics.box_hydrostatics` (its errors as :class:`ReproductionError`)."""
    try:
        return _box_hydrostatics(displacement, **options)
    except ModelError as exc:
        raise ReproductionError(str(exc)) from None


_DEFAULTS, AFLOAT_NOTES = at_sea_parameters(), dict(AT_SEA_NOTES)


def afloat_parameters(**overrides: float) -> dict[str, float]:
    """The parameters of :func:`mfm_sym.models.ship_crane_at_sea` chosen here (see the module
    docstring and :data:`AFLOAT_NOTES`), with ``overrides`` by name; unknown names raise."""
    p = dict(_DEFAULTS)
    for k, v in overrides.items():
        if k not in p:
            raise ReproductionError(f"afloat_parameters: unknown parameter {k!r}; known: {', '.join(sorted(p))}")
        if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)) or not math.isfinite(v):
            raise ReproductionError(f"afloat_parameters: {k} must be a finite number, got {v!r}")
        p[k] = float(v)
    return p


@lru_cache(maxsize=None)
def compiled_at_sea(pinned: bool = False) -> CompiledEquations:
    """:func:`mfm_sym.models.ship_crane_at_sea` (``pinned``: the ship's CM fixed, Eq. 62), derived
    and compiled once per process."""
    from .. import models
    from ..derivation import derive

    return CompiledEquations(derive(models.ship_crane_at_sea(spherical_ship=bool(pinned))))


@lru_cache(maxsize=None)
def derived_at_sea():
    """``derive(models.ship_crane_at_sea())`` (the free ship), once per process; the 3D view
    (:mod:`mfm_sym.webview`) uses the same one."""
    return compiled_at_sea(False).derived


def roll_natural_period(parameters: Mapping[str, float] | None = None, theta: float = 1e-5) -> float:
    """The natural period (s) of small rolls of the model afloat, from its own Eq. 61.

    With the crane and boom held still along the bow (φ̇ = 0, A = 0) the ship at rest and upright
    is perturbed by a roll θ about e1: the roll stiffness is k = −∂F*_ω1/∂θ (central difference
    of the forcing of :meth:`DerivedModel.forcing`), and the roll inertia is M*_ω1ω1 less its
    coupling to the free translations (the Schur complement over ẋ^(1): the ship rolls about the
    common centre of mass, since nothing holds it sideways). T = 2π √(J/k). Neither water's added
    mass nor damping is included. The same recipe runs in the 3D view (``mfm_sym/web/src/engine.js``).
    """
    p = afloat_parameters() if parameters is None else {**afloat_parameters(), **parameters}
    p.update(phi_rate=0.0, A=0.0)
    dm = derived_at_sea()
    names = dm.coordinates
    q0 = np.zeros(len(names))
    q0[[names.index(n) for n in ("R1_11", "R1_22", "R1_33")]] = 1.0
    u0 = np.zeros(len(dm.speeds))
    roll = dm.speeds.index("omega1_1")

    def roll_moment(angle: float) -> float:
        q = q0.copy()
        c, s = math.cos(angle), math.sin(angle)
        q[[names.index(n) for n in ("R1_22", "R1_23", "R1_32", "R1_33")]] = (c, -s, s, c)
        return float(dm.forcing(0.0, q, u0, p)[roll])

    k = -(roll_moment(theta) - roll_moment(-theta)) / (2 * theta)
    M = np.asarray(dm.mass_matrix(0.0, q0, p), dtype=float)
    x = [dm.speeds.index(n) for n in ("xdot1_1", "xdot1_2", "xdot1_3")]
    J = M[roll, roll] - M[roll, x] @ np.linalg.solve(M[np.ix_(x, x)], M[x, roll])
    if not k > 0:
        raise ReproductionError(f"roll_natural_period: the ship has no positive roll stiffness (k = {k:.4g} kN·m/rad); "
                                "it capsizes instead of rolling")
    return 2 * math.pi * math.sqrt(J / k)


def excitation_periods(parameters: Mapping[str, float] | None = None) -> dict[str, float]:
    """The periods (s) at which the crane and boom load the ship.

    ``slewing`` 2π/φ̇ (the boom's weight goes round once); ``luffing`` T_boom and its second
    harmonic ``luffing_harmonic`` T_boom/2 (the reach c1 cos ξ and ξ̇² repeat twice per cycle);
    and, since the heeling moment m3 g c1 cos ξ sin φ multiplies the two, the combination lines
    ``harmonic_plus_slewing`` 2π/(2ω + φ̇) and ``harmonic_minus_slewing`` 2π/|2ω − φ̇|, ω = 2π/T_boom.
    """
    p = afloat_parameters() if parameters is None else {**afloat_parameters(), **parameters}
    rate, w2 = abs(p["phi_rate"]), 4 * math.pi / p["T_boom"]
    period = lambda w: 2 * math.pi / w if w > 0 else math.inf  # noqa: E731
    return {"slewing": period(rate), "luffing": p["T_boom"], "luffing_harmonic": p["T_boom"] / 2,
            "harmonic_plus_slewing": period(w2 + rate), "harmonic_minus_slewing": period(abs(w2 - rate))}


def roll_resonance_sweep(GMts: Sequence[float], *, t_end: float = 100.0, dt: float = 0.05,
                         base: Mapping[str, float] | None = None) -> list[dict[str, float]]:
    """For each GMt: the natural roll period (:func:`roll_natural_period`), the peak roll of the full
    run afloat, the quasi-static heel with the boom abeam (:func:`static_heel`) and their ratio,
    the dynamic amplification (1 for a load followed statically)."""
    rows = []
    for GM in GMts:
        p = afloat_parameters(**{**(base or {}), "GMt": float(GM)})
        peak = at_sea_run(p, t_end=t_end, dt=dt, torques=False).peak("roll")
        heel = float(abs(np.degrees(static_heel(math.pi / 2, p))))
        rows.append({"GMt": float(GM), "roll_period_s": roll_natural_period(p), "peak_roll_deg": peak,
                     "static_heel_deg": heel, "amplification": peak / heel})
    return rows


@dataclass(frozen=True)
class AtSeaRun:
    """One run of the model afloat: ship motion, crane and boom motion and the motor torques."""

    label: str
    t: np.ndarray
    x: np.ndarray  #: (N, 3) x^(1), inertial (zeros when pinned)
    R: np.ndarray  #: (N, 3, 3) R^(1)
    omega: np.ndarray  #: (N, 3) ω^(1), ship components
    crane_angle: np.ndarray
    boom_angle: np.ndarray
    torques: dict[str, np.ndarray]  #: 'phi' → M_m^(c) (crane motor), 'xi' → M_m^(b) (boom motor), kN·m
    parameters: dict[str, float]
    pinned: bool
    method: str
    wall_time_s: float = float("nan")

    @property
    def angles(self) -> np.ndarray:
        """(roll, pitch, yaw)(t) from R^(1), Z-Y-X, unwrapped, rad."""
        return np.unwrap(roll_pitch_yaw(self.R), axis=0)

    def peak(self, which: str = "roll", t_from: float = 0.0) -> float:
        """max |roll|, |pitch| or |yaw| (deg) for t ≥ ``t_from``."""
        names = ("roll", "pitch", "yaw")
        if which not in names:
            raise ReproductionError(f"AtSeaRun.peak: which must be one of {names}, got {which!r}")
        sel = self.t >= t_from
        return float(np.degrees(np.abs(self.angles[sel, names.index(which)])).max())


def _param_key(p: Mapping[str, float]) -> tuple:
    return tuple(sorted((k, float(v)) for k, v in p.items()))


def at_sea_run(parameters: Mapping[str, float] | None = None, *, pinned: bool = False, t_end: float = 150.0,
               dt: float = 0.05, method: str = "lie-rk4", torques: bool = True, label: str = "") -> AtSeaRun:
    """Run the model afloat from rest (upright, x^(1) = 0) to ``t_end``.

    ``parameters`` default to :func:`afloat_parameters`; names the pinned model lacks
    (``k_heave``) are dropped when ``pinned``. Runs are cached; their arrays are read-only.
    """
    p = afloat_parameters() if parameters is None else dict(parameters)
    if not (isinstance(t_end, (int, float)) and math.isfinite(t_end) and t_end > 0):
        raise ReproductionError(f"at_sea_run: t_end must be a positive number of seconds, got {t_end!r}")
    if not (isinstance(dt, (int, float)) and math.isfinite(dt) and 0 < dt <= t_end):
        raise ReproductionError(f"at_sea_run: dt must be positive and at most t_end, got {dt!r}")
    if method not in ("lie-rk4", "midpoint", "rk4"):
        raise ReproductionError(f"at_sea_run: method must be 'lie-rk4', 'midpoint' or 'rk4', got {method!r}")
    if pinned:
        p.pop("k_heave", None)
    run = _at_sea_run(_param_key(p), bool(pinned), float(t_end), float(dt), method, bool(torques))
    return replace(run, label=label) if label else run


@lru_cache(maxsize=128)
def _at_sea_run(pkey: tuple, pinned: bool, t_end: float, dt: float, method: str, torques: bool) -> AtSeaRun:
    p = dict(pkey)
    eqs = compiled_at_sea(pinned)
    pv = eqs.parameter_vector(p)
    nq = len(eqs.coordinates)
    q0 = np.zeros(nq)
    r0 = 0 if pinned else 3
    q0[r0:r0 + 9] = np.eye(3).reshape(-1)
    z0 = np.concatenate([q0, np.zeros(len(eqs.speeds))])
    start = time.perf_counter()
    ts, zs = eqs.integrate(method, 0.0, t_end, dt, z0, pv)
    pres = eqs.prescribed_values(ts, pv)  # (N, n_c, 3): one call for all samples
    idx = {n: i for i, n in enumerate(eqs.prescribed)}
    tq: dict[str, np.ndarray] = {}
    if torques:
        tq = eqs.joint_forces_along(ts, zs, pv)  # one batched call
    x = np.zeros((ts.size, 3)) if pinned else zs[:, 0:3].copy()
    run = AtSeaRun(label="pinned" if pinned else "afloat", t=ts, x=x,
                   R=zs[:, r0:r0 + 9].reshape(-1, 3, 3).copy(), omega=zs[:, nq + (0 if pinned else 3):][:, :3].copy(),
                   crane_angle=pres[:, idx["phi"], 0], boom_angle=pres[:, idx["xi"], 0], torques=tq,
                   parameters=p, pinned=pinned, method=method, wall_time_s=time.perf_counter() - start)
    for a in (run.t, run.x, run.R, run.omega, run.crane_angle, run.boom_angle, *tq.values()):
        a.setflags(write=False)
    return run


def static_heel(phi, p: Mapping[str, float] | None = None, boom_angle: float = 0.0) -> np.ndarray:
    """Quasi-static roll (rad) with the boom slewed to φ and luffed to ξ, for small angles:

    θ = −m3 g r sin φ / (Δ g GMt − g Σ m_i z_i), r = c1 cos ξ + c3 sin ξ the boom CM's horizontal
    reach, z_i the heights of the crane and boom CMs above the ship's CM (their weights heel the
    ship further as it rolls). Negative roll: port side down.
    """
    p = afloat_parameters() if p is None else p
    xi = float(boom_angle)
    reach = p["c1"] * math.cos(xi) + p["c3"] * math.sin(xi)
    z2 = p["h3"]
    z3 = p["h3"] + p["d3"] - p["c1"] * math.sin(xi) + p["c3"] * math.cos(xi)
    Delta = p["m1"] + p["m2"] + p["m3"]
    stiffness = Delta * p["GMt"] * p["hs"] - p["m2"] * z2 - p["m3"] * z3
    if stiffness <= 0:
        raise ReproductionError(f"static_heel: the ship has no positive roll stiffness (Δ GMt − Σ m z = {stiffness:.4g} t·m)")
    return -p["m3"] * reach * np.sin(np.asarray(phi, dtype=float)) / stiffness


# ====================================================================== section 4's simplifications
@dataclass(frozen=True)
class Variant:
    """A row of :func:`simplification_table`: a change of parameters (and of the ship's joint)."""

    key: str
    label: str
    changes: dict[str, float] = field(default_factory=dict)
    pinned: bool = False
    section4: bool = True  #: one of section 4's simplifications (False: a sensitivity)


_ZERO_OFFSETS = {k: 0.0 for k in ("h1", "h2", "h3", "d1", "d2", "d3", "c1", "c2", "c3")}
_MASSLESS_CRANE = {"m2": 0.0, "J21": 0.0, "J22": 0.0, "J23": 0.0}
_NO_DAMPING = {"c_roll": 0.0, "c_pitch": 0.0, "c_yaw": 0.0}


def _printed_inertia_changes() -> dict[str, float]:
    J = ship_inertia("printed")
    return {"J11": J[0], "J12": J[1], "J13": J[2]}


#: The rows of :func:`simplification_table`, in order.
SIMPLIFICATIONS: tuple[Variant, ...] = (
    Variant("full", "full model (Eq. 61) afloat", {}),
    Variant("no_offsets", "no offsets: crane and boom CMs at the ship's CM (section 4)", _ZERO_OFFSETS),
    Variant("massless_crane", "massless crane (Eq. 64)", _MASSLESS_CRANE),
    Variant("pinned", "ship's CM pinned (Eq. 62)", {}, pinned=True),
    Variant("no_restoring", "no hydrostatic restoring", {"hs": 0.0}),
    Variant("no_damping", "no damping", _NO_DAMPING),
    Variant("printed_ship_inertia", "Eq. 63 with its axes as printed", _printed_inertia_changes()),
    Variant("printed_boom_inertia", "boom inertia as printed (t·m²)",
            {"J31": THESIS["J31"].value, "J32": THESIS["J32"].value, "J33": THESIS["J33"].value}),
    Variant("small_GM", "GMt = 1.5 m (a typical working vessel)", {"GMt": 1.5}, section4=False),
    Variant("section4", "all of section 4: pinned, no offsets, massless crane, no restoring, no damping",
            {**_ZERO_OFFSETS, **_MASSLESS_CRANE, **_NO_DAMPING, "hs": 0.0}, pinned=True),
)


def simplification_table(t_end: float = 150.0, dt: float = 0.05, keys: Sequence[str] | None = None,
                         base: Mapping[str, float] | None = None) -> list[dict[str, object]]:
    """One row per :data:`SIMPLIFICATIONS` entry (or those in ``keys``): peak |roll|, RMS roll,
    peak |pitch|, peak |yaw| (deg), peak motor torques (kN·m) and the change of the peak roll
    against the full model (which is always run)."""
    known = {v.key: v for v in SIMPLIFICATIONS}
    wanted = list(known) if keys is None else list(keys)
    bad = [k for k in wanted if k not in known]
    if bad:
        raise ReproductionError(f"simplification_table: unknown row(s) {bad}; rows: {', '.join(known)}")
    if "full" not in wanted:
        wanted.insert(0, "full")
    p0 = afloat_parameters(**(base or {}))
    rows = []
    full_peak = None
    for key in wanted:
        v = known[key]
        p = {**p0, **v.changes}
        run = at_sea_run(p, pinned=v.pinned, t_end=t_end, dt=dt, label=v.label)
        ang = np.degrees(run.angles)
        peak_roll = float(np.abs(ang[:, 0]).max())
        if key == "full":
            full_peak = peak_roll
        rows.append({
            "key": key, "label": v.label, "section4": v.section4,
            "peak_roll_deg": peak_roll, "rms_roll_deg": float(np.sqrt(np.mean(ang[:, 0] ** 2))),
            "peak_pitch_deg": float(np.abs(ang[:, 1]).max()), "peak_yaw_deg": float(np.abs(ang[:, 2]).max()),
            "peak_crane_torque_kNm": float(np.abs(run.torques["phi"]).max()),
            "peak_boom_torque_kNm": float(np.abs(run.torques["xi"]).max()),
            "roll_change_vs_full": (peak_roll / full_peak - 1.0) if full_peak else 0.0,
            "wall_time_s": run.wall_time_s,
        })
    return rows


def torque_summary(run: AtSeaRun) -> dict[str, float]:
    """Peak, RMS and mean of each motor torque (kN·m), and the boom's gravity moment
    m3 g (c1 cos ξ + c3 sin ξ) at its largest, the quasi-static part of M_m^(b)."""
    if not run.torques:
        raise ReproductionError("torque_summary: the run was made with torques=False")
    out: dict[str, float] = {}
    for name, key in (("crane", "phi"), ("boom", "xi")):
        tq = run.torques[key]
        out[f"{name}_peak_kNm"] = float(np.abs(tq).max())
        out[f"{name}_rms_kNm"] = float(np.sqrt(np.mean(tq**2)))
        out[f"{name}_mean_kNm"] = float(np.mean(tq))
    p = run.parameters
    reach = p["c1"] * np.cos(run.boom_angle) + p["c3"] * np.sin(run.boom_angle)
    out["boom_gravity_moment_peak_kNm"] = float(np.abs(p["m3"] * p["g"] * reach).max())
    return out


# ====================================================================== parameter study
#: Default slew rates (rad/s) and boom amplitudes (rad) of :func:`parameter_study`: 3 × 3 runs.
DEFAULT_SLEW_RATES = (0.05, 0.15, 0.30)
DEFAULT_AMPLITUDES = (0.0, math.radians(81 / 4), math.radians(81 / 2))


@dataclass(frozen=True)
class ParameterStudy:
    """Peak roll (deg) on a grid of crane slew rates × boom amplitudes."""

    slew_rates: np.ndarray  #: rad/s
    amplitudes: np.ndarray  #: rad
    peak_roll_deg: np.ndarray  #: (n_rates, n_amplitudes)
    peak_pitch_deg: np.ndarray
    peak_boom_torque_kNm: np.ndarray
    t_end: float
    dt: float
    wall_time_s: float


def parameter_study(slew_rates: Sequence[float] = DEFAULT_SLEW_RATES, amplitudes: Sequence[float] = DEFAULT_AMPLITUDES,
                    *, t_end: float = 60.0, dt: float = 0.05, base: Mapping[str, float] | None = None) -> ParameterStudy:
    """Peak |roll| of the full model afloat against the crane slew rate φ̇ and the boom amplitude A.

    The default 3 × 3 grid of 60 s runs (the slowest slew, 0.05 rad/s, brings the boom abeam at
    31 s) takes under a minute; pass longer sequences for a finer grid and a larger ``t_end``
    for longer runs (the cost grows with both).
    """
    rates = np.asarray(slew_rates, dtype=float).reshape(-1)
    amps = np.asarray(amplitudes, dtype=float).reshape(-1)
    if rates.size == 0 or amps.size == 0 or not (np.all(np.isfinite(rates)) and np.all(np.isfinite(amps))):
        raise ReproductionError("parameter_study: give at least one finite slew rate and one finite amplitude")
    p0 = afloat_parameters(**(base or {}))
    roll = np.empty((rates.size, amps.size))
    pitch = np.empty_like(roll)
    torque = np.empty_like(roll)
    start = time.perf_counter()
    for i, r in enumerate(rates):
        for j, a in enumerate(amps):
            run = at_sea_run({**p0, "phi_rate": float(r), "A": float(a)}, t_end=t_end, dt=dt)
            roll[i, j] = run.peak("roll")
            pitch[i, j] = run.peak("pitch")
            torque[i, j] = float(np.abs(run.torques["xi"]).max())
    return ParameterStudy(rates, amps, roll, pitch, torque, float(t_end), float(dt), time.perf_counter() - start)


# ====================================================================== plots
def _figure(figsize):
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def plot_torques(run: AtSeaRun, path) -> Path:
    """The crane and boom motor torques over time (kN·m), with the torque that just holds the boom's
    weight, −m3 g (c1 cos ξ + c3 sin ξ), dashed."""
    if not run.torques:
        raise ReproductionError("plot_torques: the run was made with torques=False")
    fig = _figure((8.0, 5.5))
    ax1, ax2 = fig.subplots(2, 1, sharex=True)
    ax1.plot(run.t, run.torques["phi"], "k", lw=1.0)
    ax1.set_ylabel(r"crane motor $M_m^{(c)}$ [kN·m]")
    p = run.parameters
    hold = -p["m3"] * p["g"] * (p["c1"] * np.cos(run.boom_angle) + p["c3"] * np.sin(run.boom_angle))
    ax2.plot(run.t, run.torques["xi"], "k", lw=1.0, label=r"boom motor $M_m^{(b)}$")
    ax2.plot(run.t, hold, "--", color="tab:red", lw=0.9, label=r"holding the weight: $-m^{(3)} g\,(c_1\cos\xi + c_3\sin\xi)$")
    ax2.set_ylabel("boom motor [kN·m]")
    ax2.set_xlabel("time [s]")
    ax2.legend(loc="upper right", fontsize="small")
    for ax in (ax1, ax2):
        ax.grid(True, alpha=0.3)
    fig.suptitle(f"Motor torques that keep the crane and boom on their path ({run.label})")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def plot_simplifications(rows: Sequence[Mapping[str, object]], path) -> Path:
    """Peak roll of each row of :func:`simplification_table` as horizontal bars (log scale)."""
    rows = list(rows)
    if not rows:
        raise ReproductionError("plot_simplifications: no rows")
    fig = _figure((8.0, 0.45 * len(rows) + 1.2))
    ax = fig.subplots()
    vals = [max(float(r["peak_roll_deg"]), 1e-6) for r in rows]
    colors = ["k" if r["key"] == "full" else ("tab:blue" if r["section4"] else "tab:orange") for r in rows]
    ax.barh(range(len(rows)), vals, color=colors)
    ax.set_yticks(range(len(rows)), [str(r["label"]) for r in rows], fontsize="small")
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlabel("peak |roll| [deg] (log scale)")
    ax.grid(True, axis="x", alpha=0.3)
    fig.suptitle("What each simplification of section 4 does to the roll")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def plot_parameter_study(study: ParameterStudy, path) -> Path:
    """Peak roll against slew rate, one line per boom amplitude, and a contour map when the grid is 2 × 2 or larger."""
    contour = study.slew_rates.size >= 2 and study.amplitudes.size >= 2
    fig = _figure((11.0, 4.2) if contour else (6.0, 4.2))
    axes = fig.subplots(1, 2 if contour else 1, squeeze=False)[0]
    for j, a in enumerate(study.amplitudes):
        axes[0].plot(study.slew_rates, study.peak_roll_deg[:, j], "o-", label=f"A = {math.degrees(a):.1f}°")
    axes[0].set_xlabel(r"crane slew rate $\dot{\phi}$ [rad/s]")
    axes[0].set_ylabel("peak |roll| [deg]")
    axes[0].grid(True, alpha=0.3)
    axes[0].legend(fontsize="small")
    if contour:
        cs = axes[1].contourf(study.slew_rates, np.degrees(study.amplitudes), study.peak_roll_deg.T, levels=12)
        fig.colorbar(cs, ax=axes[1], label="peak |roll| [deg]")
        axes[1].set_xlabel(r"crane slew rate $\dot{\phi}$ [rad/s]")
        axes[1].set_ylabel("boom amplitude A [deg]")
    fig.suptitle(f"Peak roll of the ship afloat over {study.t_end:g} s")
    path = Path(path)
    fig.savefig(path, dpi=110)
    return path


def write_figures(directory, *, t_end: float = 150.0) -> dict[str, Path]:
    """``torques.png``, ``simplifications.png`` and ``parameter_study.png`` in ``directory``."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    full = at_sea_run(t_end=t_end, label="full model afloat")
    return {
        "torques": plot_torques(full, d / "torques.png"),
        "simplifications": plot_simplifications(simplification_table(t_end=t_end), d / "simplifications.png"),
        "parameter_study": plot_parameter_study(parameter_study(), d / "parameter_study.png"),
    }
