"""The ship's roll period and damping as a result: the linearised roll mode of the ship afloat.

The model is :func:`mfm_sym.models.ship_crane_at_sea` with ``actuated=True`` (crane and boom free,
driven by the motor torques Mc, Mb). For a slew angle φ and a boom angle ξ held by the motors'
brakes, :func:`roll_mode`

1. finds the static equilibrium (heel, trim and heave) with φ, ξ fixed and the holding torques
   Mc, Mb solved for (:meth:`DerivedModel.equilibrium`; the ship's yaw is left unbalanced: the
   model's small-angle righting moment has a small vertical part when heel and trim come together);
2. linearises there with the crane and boom locked (:meth:`DerivedModel.linearize`, tangent
   coordinates on SO(3)): the 12 states of the floating ship;
3. takes the oscillatory eigenvalue λ whose mode is mostly roll: the damped period 2π/Im λ, the
   natural period 2π/|λ| and the damping ratio ζ = −Re λ/|λ|;

and compares with the hydrostatic estimate T = 2π √(I / (ρ g ∇ GM)) (ρ∇ = Δ = m1 + m2 + m3):
I the roll inertia of ship, crane and boom about the longitudinal axis through their common
centre of mass, GM = GMt − Σ m_i z_i / Δ the metacentric height less the rise of the common
centre of mass by the crane and boom (z_i above the ship's CM). The estimate ignores the coupling
of roll with yaw and pitch through the products of inertia the slewed boom brings, and damping.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Mapping, Sequence

import numpy as np

from .reproduction import ReproductionError

__all__ = ["RollMode", "roll_mode", "roll_mode_map", "roll_readout", "roll_readout_table", "readout_from_eigenvalue",
           "derived_actuated_at_sea", "plot_roll_period_map"]

#: parameters of the prescribed-motion model (the 3D page's) that do not act on the held crane's roll mode
EXCITATION_PARAMETERS = ("phi_rate", "A", "T_boom")


@lru_cache(maxsize=None)
def derived_actuated_at_sea():
    """``derive(models.ship_crane_at_sea(actuated=True))``, once per process."""
    from .. import models
    from ..derivation import derive

    return derive(models.ship_crane_at_sea(actuated=True))


@lru_cache(maxsize=None)
def _default_parameters() -> dict[str, float]:
    """The actuated model's default parameters, once per process (the 3D page's roll table asks ~1900 times)."""
    return derived_actuated_at_sea().default_parameters


@dataclass(frozen=True)
class RollMode:
    """The roll mode of the ship afloat with the crane at φ and the boom at ξ (held)."""

    phi: float  #: rad
    xi: float  #: rad
    eigenvalue: complex  #: 1/s
    period: float  #: damped period 2π/Im λ, s
    natural_period: float  #: 2π/|λ|, s
    damping_ratio: float  #: −Re λ/|λ|
    hydrostatic_period: float  #: 2π √(I/(ρ g ∇ GM)), s
    inertia: float  #: I about the longitudinal axis through the common CM, t·m²
    GM: float  #: GMt − Σ m_i z_i/Δ, m
    heel: float  #: equilibrium roll angle, rad (negative: port side down)
    trim: float  #: equilibrium pitch angle, rad
    holding_torques: dict  #: Mc, Mb at the equilibrium, kN·m


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _hydrostatic(p: Mapping[str, float], phi: float, xi: float) -> tuple[float, float]:
    """(I, GM) of ship, crane and boom upright with the crane at φ and the boom at ξ (ship frame)."""
    h = np.array([p["h1"], p["h2"], p["h3"]])
    d = np.array([p["d1"], p["d2"], p["d3"]])
    c = np.array([p["c1"], p["c2"], p["c3"]])
    R2, R3 = _rz(phi), _rz(phi) @ _ry(xi)
    bodies = [(p["m1"], np.zeros(3), np.diag([p["J11"], p["J12"], p["J13"]])),
              (p["m2"], h, R2 @ np.diag([p["J21"], p["J22"], p["J23"]]) @ R2.T),
              (p["m3"], h + R2 @ d + R3 @ c, R3 @ np.diag([p["J31"], p["J32"], p["J33"]]) @ R3.T)]
    Delta = sum(m for m, _, _ in bodies)
    G = sum(m * x for m, x, _ in bodies) / Delta
    inertia = sum(J[0, 0] + m * ((x[1] - G[1]) ** 2 + (x[2] - G[2]) ** 2) for m, x, J in bodies)
    GM = p["GMt"] * p["hs"] - sum(m * x[2] for m, x, _ in bodies[1:]) / Delta
    return inertia, GM


def roll_mode(phi: float = 0.0, xi: float = 0.0, parameters: Mapping[str, float] | None = None) -> RollMode:
    """The linearised roll mode with the crane slewed to ``phi`` and the boom at ``xi`` (rad), held.

    ``parameters`` override the model's defaults (:func:`mfm_sym.hydrostatics.at_sea_parameters`).
    A ship without positive roll stiffness (GM ≤ 0, or restoring off) has no roll mode: error.
    """
    dm = derived_actuated_at_sea()
    p = dict(_default_parameters())
    for k, v in (parameters or {}).items():
        if k not in p:
            raise ReproductionError(f"roll_mode: unknown parameter {k!r}; known: {', '.join(sorted(p))}")
        p[k] = float(v)
    for what, v in (("phi", phi), ("xi", xi)):
        if not math.isfinite(float(v)):
            raise ReproductionError(f"roll_mode: {what} = {v!r} is not a finite angle")
    names = dm.coordinates
    q0 = np.array(dm.numeric.initial_configuration(), dtype=float)
    q0[names.index("phi")], q0[names.index("xi")] = float(phi), float(xi)
    eq = dm.equilibrium(p, q0=q0, fixed=["phi", "xi"], solve_inputs=["Mc", "Mb"], unbalanced=["omega1_3"])
    A, _ = dm.linearize(eq.q, np.zeros(len(dm.speeds)), p, inputs=eq.inputs, locked=["phi", "xi"])
    lam, vec = np.linalg.eig(A)
    tangent = [n for n in dm.tangent_coordinates if n not in ("phi", "xi")]
    roll = tangent.index("dtheta1_1")
    gyration = math.sqrt(p["J11"] / p["m1"])  # metres per radian, to compare translations with rotations
    scale = np.array([1 / gyration] * 3 + [1.0] * 3)
    best, share = None, 0.0
    for k in range(len(lam)):
        if lam[k].imag <= 1e-9:
            continue
        v = vec[:6, k] * scale
        s = abs(v[roll]) / np.linalg.norm(v)
        if s > share:
            best, share = k, s
    inertia, GM = _hydrostatic(p, float(phi), float(xi))
    if best is None or GM <= 0:
        raise ReproductionError(f"roll_mode: no oscillatory roll mode at φ = {phi:.4g}, ξ = {xi:.4g} "
                                f"(GM = {GM:.4g} m): the ship has no positive roll stiffness")
    lm = complex(lam[best])
    Delta = p["m1"] + p["m2"] + p["m3"]
    T_h = 2 * math.pi * math.sqrt(inertia / (Delta * p["g"] * GM))
    R1 = eq.q[names.index("R1_11"):names.index("R1_11") + 9].reshape(3, 3)
    return RollMode(float(phi), float(xi), lm, 2 * math.pi / lm.imag, 2 * math.pi / abs(lm), -lm.real / abs(lm),
                    T_h, inertia, GM, math.atan2(R1[2, 1], R1[2, 2]), -math.asin(max(-1.0, min(1.0, R1[2, 0]))),
                    dict(eq.inputs))


def roll_readout(parameters: Mapping[str, float] | None = None, phi: float = 0.0, xi: float = 0.0) -> dict[str, float]:
    """The roll-period read-out of the 3D page (:mod:`mfm_sym.webview`) for its parameter set: the
    linearised roll mode with the crane and boom held (default: along the bow). The excitation
    parameters of the page's model (:data:`EXCITATION_PARAMETERS`) are ignored. Keys: ``period``,
    ``natural_period``, ``damping_ratio``, ``hydrostatic_period`` (s), ``heel`` (rad)."""
    held = {k: v for k, v in (parameters or {}).items() if k not in EXCITATION_PARAMETERS}
    m = roll_mode(phi, xi, held)
    return {"period": m.period, "natural_period": m.natural_period, "damping_ratio": m.damping_ratio,
            "hydrostatic_period": m.hydrostatic_period, "heel": m.heel}


def readout_from_eigenvalue(decay_rate: float, omega_n2: float) -> dict[str, float]:
    """``period``, ``natural_period`` (s) and ``damping_ratio`` of the roll eigenvalue λ given by
    its decay rate a = −Re λ (1/s) and |λ|² (1/s²): 2π/√(|λ|² − a²), 2π/|λ| and a/|λ|. The 3D page
    (:mod:`mfm_sym.webview`) interpolates a and |λ|² in :func:`roll_readout_table` and does the same."""
    if not (omega_n2 > decay_rate * decay_rate):
        raise ReproductionError(f"readout_from_eigenvalue: |λ|² = {omega_n2!r} must exceed (Re λ)² = {decay_rate ** 2!r}")
    w = math.sqrt(omega_n2)
    return {"period": 2 * math.pi / math.sqrt(omega_n2 - decay_rate * decay_rate), "natural_period": 2 * math.pi / w,
            "damping_ratio": decay_rate / w}


def roll_readout_table(phis: Sequence[float], xis: Sequence[float], GMts: Sequence[float],
                       parameters: Mapping[str, float] | None = None) -> dict[str, list]:
    """:func:`roll_readout` on the grid ``GMts`` × ``xis`` × ``phis`` (restoring on, ``hs`` = 1), as the
    roll eigenvalue's decay rate a = −Re λ (``decay_rate``, 1/s) and ``omega_n2`` = |λ|² (1/s²), nested
    lists indexed [GMt][ξ][φ]. These two vary smoothly with the grid's variables (|λ|² ≈ k/I nearly
    linearly with GMt, a ≈ c_roll/(2I) hardly at all), so they interpolate better than the periods;
    :func:`readout_from_eigenvalue` turns them back into the read-out. The excitation parameters
    (:data:`EXCITATION_PARAMETERS`) are ignored, as in :func:`roll_readout`."""
    held = {k: v for k, v in (parameters or {}).items() if k not in EXCITATION_PARAMETERS}
    held["hs"] = 1.0
    a, b = [], []
    for G in GMts:
        rows_a, rows_b = [], []
        for xi in xis:
            lams = [roll_mode(float(phi), float(xi), {**held, "GMt": float(G)}).eigenvalue for phi in phis]
            rows_a.append([float(-lam.real) for lam in lams])
            rows_b.append([float(abs(lam) ** 2) for lam in lams])
        a.append(rows_a)
        b.append(rows_b)
    return {"decay_rate": a, "omega_n2": b}


def roll_mode_map(phis: Sequence[float], xis: Sequence[float],
                  parameters: Mapping[str, float] | None = None) -> list[list[RollMode]]:
    """:func:`roll_mode` on the grid ``xis`` × ``phis`` (rows: ξ)."""
    return [[roll_mode(ph, x, parameters) for ph in phis] for x in xis]


def plot_roll_period_map(grid: Sequence[Sequence[RollMode]], path=None, fig=None):
    """Roll period (linearised and hydrostatic) and damping ratio against φ, one line per ξ, drawn
    into ``fig`` (e.g. ``plt.figure()`` in a notebook; default a new 9 × 3.6 in figure), saved to ``path``."""
    from matplotlib.figure import Figure

    fig = fig if fig is not None else Figure(figsize=(9.0, 3.6), layout="constrained")
    ax1, ax2 = fig.subplots(1, 2)
    for row in grid:
        ph = np.degrees([m.phi for m in row])
        lab = f"ξ = {math.degrees(row[0].xi):.0f}°"
        line, = ax1.plot(ph, [m.period for m in row], label=lab)
        ax1.plot(ph, [m.hydrostatic_period for m in row], "--", color=line.get_color())
        ax2.plot(ph, [m.damping_ratio for m in row], color=line.get_color(), label=lab)
    ax1.set_xlabel("slew angle φ (deg)")
    ax1.set_ylabel("roll period (s)")
    ax1.set_title("linearised (solid), hydrostatic estimate (dashed)", fontsize=9)
    ax1.legend(fontsize=7, loc="upper left")
    ax2.set_xlabel("slew angle φ (deg)")
    ax2.set_ylabel("damping ratio ζ of the roll mode")
    ax2.legend(fontsize=7)
    if path is not None:
        fig.savefig(path, dpi=120)
    return fig
