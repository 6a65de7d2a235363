"""Hydrostatics of the thesis's box hull and the default parameters of the ship afloat.

The values of :func:`mfm_sym.models.ship_crane_at_sea` (chapter 13, the 3D page, exports and the
command line read them from here, one source): the thesis's solid cuboid hull, 85 × 22 × 10 m,
floating as a box in sea water; a 50 t crane tower; the boom of appendix D; 5 % of critical
damping in roll, 20 % in pitch, a 30 s yaw decay; :data:`AT_SEA_NOTES` gives each value's source
(see also :mod:`mfm_sym.thesis.beyond`). Units: tonne, metre, second (kN, kN·m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .model import ModelError
from .thesis.parameters import THESIS, ship_inertia

__all__ = ["RHO_SEA", "BoxHydrostatics", "box_hydrostatics", "at_sea_parameters", "AT_SEA_NOTES"]

#: Density of sea water, t/m³.
RHO_SEA = 1.025

_CRANE_MASS = 50.0  # t (assumed)
_CRANE_RADIUS = 1.5  # m (assumed)
_ZETA_ROLL, _ZETA_PITCH, _YAW_DECAY = 0.05, 0.20, 30.0


@dataclass(frozen=True)
class BoxHydrostatics:
    """A wall-sided box hull floating upright: draft, centre of buoyancy, metacentric radii and heights.

    Heights are above the keel (K); ``GM_t``, ``GM_l`` are measured from the ship's own CM (G1),
    as the restoring moments of :func:`mfm_sym.models.ship_crane_at_sea` act about it.
    """

    length: float
    beam: float
    depth: float
    displacement: float  #: t
    rho: float  #: t/m³
    draft: float  #: T = Δ/(ρ L B), m
    KB: float  #: T/2
    BM_t: float  #: B²/(12 T)
    BM_l: float  #: L²/(12 T)
    KG_ship: float  #: the ship's CM above the keel (solid cuboid: depth/2)
    GM_t: float  #: KB + BM_t − KG_ship
    GM_l: float  #: KB + BM_l − KG_ship
    heave_stiffness: float  #: ρ g L B, kN/m

    def natural_period(self, inertia: float, GM: float, displacement: float | None = None, g: float = 9.81) -> float:
        """2π √(J / (Δ g GM)) for a moment of inertia J about the axis (no added mass)."""
        D = self.displacement if displacement is None else displacement
        if not (inertia > 0 and GM > 0 and D > 0):
            raise ModelError(f"natural_period needs positive inertia, GM and displacement, got {inertia}, {GM}, {D}")
        return 2 * math.pi * math.sqrt(inertia / (D * g * GM))


def box_hydrostatics(displacement: float | None = None, *, length: float | None = None, beam: float | None = None,
                     depth: float | None = None, rho: float = RHO_SEA, g: float = THESIS["g"].value) -> BoxHydrostatics:
    """Hydrostatics of the thesis's 85 × 22 × 10 m box (defaults) carrying ``displacement`` tonnes
    (default: ship + crane + boom of :func:`afloat_parameters`)."""
    L = THESIS["ship_length"].value if length is None else float(length)
    B = THESIS["ship_width"].value if beam is None else float(beam)
    D = THESIS["ship_height"].value if depth is None else float(depth)
    Delta = THESIS["m1"].value + _CRANE_MASS + THESIS["m3"].value if displacement is None else float(displacement)
    for name, v in (("length", L), ("beam", B), ("depth", D), ("displacement", Delta), ("rho", rho), ("g", g)):
        if not (math.isfinite(v) and v > 0):
            raise ModelError(f"box_hydrostatics: {name} must be a positive number, got {v!r}")
    T = Delta / (rho * L * B)
    if T >= D:
        raise ModelError(f"box_hydrostatics: a draft of {T:.3g} m exceeds the depth {D} m (the box sinks)")
    KB, BMt, BMl, KG = T / 2, B**2 / (12 * T), L**2 / (12 * T), D / 2
    return BoxHydrostatics(L, B, D, Delta, rho, T, KB, BMt, BMl, KG, KB + BMt - KG, KB + BMl - KG, rho * g * L * B)


def _at_sea_defaults() -> tuple[dict[str, float], dict[str, str]]:
    g = THESIS["g"].value
    m1, m2, m3 = THESIS["m1"].value, _CRANE_MASS, THESIS["m3"].value
    J11, J12, J13 = ship_inertia("corrected")
    hyd = box_hydrostatics(m1 + m2 + m3)
    deck = THESIS["ship_height"].value / 2
    top = THESIS["crane_top_height"].value
    tower = top - deck
    J2_axial = m2 * _CRANE_RADIUS**2
    J2_transverse = m2 * (_CRANE_RADIUS**2 / 2 + tower**2 / 12)
    Delta = m1 + m2 + m3
    p = {
        "m1": m1, "J11": J11, "J12": J12, "J13": J13,
        "m2": m2, "J21": J2_transverse, "J22": J2_transverse, "J23": J2_axial,
        "m3": m3,
        "J31": THESIS["J31"].value * 1e-3, "J32": THESIS["J32"].value * 1e-3, "J33": THESIS["J33"].value * 1e-3,
        "h1": 0.0, "h2": 0.0, "h3": THESIS["crane_cm_height"].value,
        "d1": 0.0, "d2": 0.0, "d3": top - THESIS["crane_cm_height"].value,
        "c1": THESIS["boom_outreach"].value / 2, "c2": 0.0, "c3": 0.0,
        "g": g,
        "phi_rate": THESIS["phi_rate"].value,
        "A": math.radians(81 / 2),
        "T_boom": 1.0 / THESIS["f"].value,
        "hs": 1.0, "GMt": hyd.GM_t, "GMl": hyd.GM_l,
        "c_roll": 2 * _ZETA_ROLL * math.sqrt(Delta * g * hyd.GM_t * J11),
        "c_pitch": 2 * _ZETA_PITCH * math.sqrt(Delta * g * hyd.GM_l * J12),
        "c_yaw": J13 / _YAW_DECAY,
        "k_heave": hyd.heave_stiffness,
    }
    notes = {
        "m1": "t; ship (section 4)",
        "J11": "t·m²; m(w² + h²)/12, Eq. 63 with its axes corrected (errata.ship_inertia_axes)",
        "J12": "t·m²; m(d² + h²)/12 (Eq. 63, corrected)",
        "J13": "t·m²; m(d² + w²)/12 (Eq. 63, corrected)",
        "m2": "t; crane tower, assumed (the thesis makes it massless, Eq. 64)",
        "J21": f"t·m²; thin-walled tube r = {_CRANE_RADIUS} m, {tower:.3f} m from deck to crane top: m(r²/2 + H²/12)",
        "J22": "t·m²; as J21", "J23": "t·m²; m r² (tube about its axis)",
        "m3": "t; boom 78 + 3.8 + 3.4 (appendix D)",
        "J31": "t·m²; printed 1.1763498e5 read as kg·m² (errata.boom_inertia_plausibility)",
        "J32": "t·m²; printed 1.1800369e7 read as kg·m²", "J33": "t·m²; printed 1.1739636e7 read as kg·m²",
        "h1": "m", "h2": "m", "h3": "m; crane CM 13.208 m above the ship's CM (appendix D comment at h23)",
        "d1": "m", "d2": "m", "d3": "m; boom hinge at the crane top, 17.012 m above the ship's CM (comment at d33)",
        "c1": "m; boom CM at half the 23.899 m outreach, along the boom (uniform boom, as mfm_sym.webview)",
        "c2": "m", "c3": "m",
        "g": "m/s²; 9.81 (Dynamics.js)",
        "phi_rate": "rad/s; 0.15 (section 4)",
        "A": "rad; 81°/2, Dynamics.js's luffing amplitude (the text's 1.414 rad swings the boom through the deck)",
        "T_boom": "s; 20 = 1/f, f = 0.05 Hz (section 4)",
        "hs": "restoring on (1) / off (0)",
        "GMt": f"m; {hyd.GM_t:.3f} = KB + BM − KG of the box hull about the ship's CM (box_hydrostatics)",
        "GMl": f"m; {hyd.GM_l:.2f}, the same in pitch",
        "c_roll": f"kN·m·s/rad; {_ZETA_ROLL:.0%} of critical, 2ζ√(Δ g GMt J11)",
        "c_pitch": f"kN·m·s/rad; {_ZETA_PITCH:.0%} of critical, 2ζ√(Δ g GMl J12)",
        "c_yaw": f"kN·m·s/rad; J13/{_YAW_DECAY:g} s, a {_YAW_DECAY:g} s decay of yaw rate",
        "k_heave": "kN/m; ρ g L B of the box's waterplane, ρ = 1.025 t/m³",
    }
    return p, notes


_AT_SEA, AT_SEA_NOTES = _at_sea_defaults()


def at_sea_parameters() -> dict[str, float]:
    """A fresh copy of the default parameters of the ship afloat (all of them: the prescribed-motion
    model's and the actuated model's; :data:`AT_SEA_NOTES` gives the sources)."""
    return dict(_AT_SEA)
