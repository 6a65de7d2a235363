"""The thesis's numbers, with units and the place each comes from.

Units throughout: tonne (t), metre (m), second (s), radian (rad); so inertia is in t·m²,
force in kN and moment in kN·m. The thesis does not state g; the value 9.81 m/s² is the one
Dynamics.js uses (appendix E, ``getMoments``).

Sources and transcription notes
-------------------------------
* Ship (section 4, Eq. 63 and the numbers after it; appendix D ``M(1:6, 1:6)``):
  m^(1) = 4100 t, width w = 22 m, height h = 10 m, length d = 85 m. The moments J^(1) are
  computed here with Eq. 63 *as printed*: J1 = m(h² + d²)/12, J2 = m(w² + d²)/12,
  J3 = m(w² + h²)/12 (the MATLAB ``M(4,4)``–``M(6,6)`` and Dynamics.js use the same
  formulas). Eq. 63 assigns the dimensions to the wrong axes: see
  :func:`mfm_sym.thesis.errata.ship_inertia_axes`; :func:`ship_inertia` gives both.
* Boom (section 4; appendix D ``M(13:18, 13:18)``): m^(3) = 78 + 3.8 + 3.4 = 85.2 t, and the
  moments "calculated using Creo", printed in t·m²: J1^(3) = 1.1763498e5, J2^(3) = 1.1800369e7,
  J3^(3) = 1.1739636e7. Dynamics.js has J31 = 1.1763489e5 (the last two digits swapped;
  relative difference 7.7e-7). The magnitudes do not fit an 85 t boom in t·m²: see
  :func:`mfm_sym.thesis.errata.boom_inertia_plausibility`.
* Crane tower: massless, J^(2) = 0 (Eq. 64).
* Offsets: all zero in the thesis's simplified model (section 4, "the distance between the
  center of masses … are assumed to be zero"; appendix D ``h21 … d33 = 0``). The comments
  next to them give the geometry: the crane's CM is 13.208 m above the ship's CM (printed as
  "13208 millimeters", the only length in mm), the boom's outreach is 23.899 m (written next
  to ``d32``, i.e. along e2) and the height to the top of the crane is 17.012 m (next to
  ``d33``).
* Crane rate φ̇ = 0.15 rad/s (section 4; appendix D ``dphi3(t) = 0.15``). Dynamics.js starts
  its GUI at 0.3 rad/s.
* Boom excitation (section 4, Eq. 70; appendix D): A = 1.414, f = 0.05 Hz (the text says
  "0.05 second"), ω = 2π f. The MATLAB writes ``w = 2*3.1416*f``; :data:`OMEGA_AS_CODED`
  keeps that value. The text calls A an angle amplitude (Eq. 70); the code uses it as a rate
  amplitude, ξ̇ = A sin ωt (see :mod:`mfm_sym.thesis.errata`).
* Integration (section 4; appendix D ``getOmegaRK4``): Δt = 0.05 s, ``t = 0.01:dt:150``;
  the time vector starts at 0.01 s, not 0, because the coded boom angle −A cos(ωt)/t is
  singular at t = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

__all__ = [
    "Quantity",
    "THESIS",
    "OMEGA_AS_CODED",
    "OMEGA",
    "ship_inertia",
    "model_parameters",
]


@dataclass(frozen=True)
class Quantity:
    """A number from the thesis, its unit and where it is printed."""

    value: float
    unit: str
    source: str
    note: str = ""


def _q(value: float, unit: str, source: str, note: str = "") -> Quantity:
    return Quantity(float(value), unit, source, note)


#: Every number the thesis's simplified model uses, by a short name.
THESIS: dict[str, Quantity] = {
    # ship
    "m1": _q(4100, "t", "section 4 (after Eq. 63); appendix D M(1,1)"),
    "ship_width": _q(22, "m", "section 4 (after Eq. 63); appendix D wi", "w, along e2 (toward port)"),
    "ship_height": _q(10, "m", "section 4 (after Eq. 63); appendix D h", "h, along e3 (up)"),
    "ship_length": _q(85, "m", "section 4 (after Eq. 63); appendix D d", "d, along e1 (toward the bow)"),
    # boom
    "m3": _q(78 + 3.8 + 3.4, "t", "appendix D M(13,13) = 78+3.8+3.4", "85.2 t"),
    "J31": _q(1.1763498e5, "t·m²", "section 4; appendix D M(16,16)", "Dynamics.js: 1.1763489e5"),
    "J32": _q(1.1800369e7, "t·m²", "section 4; appendix D M(17,17)"),
    "J33": _q(1.1739636e7, "t·m²", "section 4; appendix D M(18,18)"),
    "J31_js": _q(1.1763489e5, "t·m²", "appendix E Dynamics.js matlabFunction", "digits swapped vs the text"),
    # crane
    "m2": _q(0, "t", "Eq. 64 (massless crane)"),
    "phi_rate": _q(0.15, "rad/s", "section 4; appendix D dphi3(t) = 0.15"),
    "phi_rate_js": _q(0.3, "rad/s", "appendix E gui() Crane: 0.3 and getShipAngles dphit: 0.3"),
    # boom excitation
    "A": _q(1.414, "rad (Eq. 70) or rad/s (code)", "section 4; appendix D A = 1.414",
            "the code comment reads 81*3.1416/180"),
    "f": _q(0.05, "Hz", "section 4 ('0.05 second'); appendix D f = 0.05"),
    # geometry from the appendix D comments (the code sets these offsets to zero)
    "crane_cm_height": _q(13.208, "m", "appendix D comment at h23 ('13208 millimeters')"),
    "boom_outreach": _q(23.899, "m", "appendix D comment at d32"),
    "crane_top_height": _q(17.012, "m", "appendix D comment at d33"),
    # integration
    "dt": _q(0.05, "s", "section 4; appendix D getOmegaRK4 dt"),
    "t_start": _q(0.01, "s", "appendix D getOmegaRK4 t = 0.01:dt:150"),
    "t_end": _q(150, "s", "section 4; appendix D getOmegaRK4"),
    # not in the thesis text
    "g": _q(9.81, "m/s²", "appendix E getMoments (gravity = 9.81)", "the thesis text gives no value"),
}

#: ω as the MATLAB computes it: ``w = 2*3.1416*f``.
OMEGA_AS_CODED: float = 2 * 3.1416 * THESIS["f"].value
#: ω = 2π f (section 4).
OMEGA: float = 2 * math.pi * THESIS["f"].value


def ship_inertia(axes: Literal["printed", "corrected"] = "printed") -> tuple[float, float, float]:
    """(J1, J2, J3) of the ship as a solid cuboid, in t·m².

    ``"printed"``: Eq. 63 as printed, J1 = m(h² + d²)/12, J2 = m(w² + d²)/12, J3 = m(w² + h²)/12.
    ``"corrected"``: with e1 along the length d, e2 along the width w and e3 up along h
    (appendix F), J1 = m(w² + h²)/12, J2 = m(d² + h²)/12, J3 = m(d² + w²)/12.
    """
    m = THESIS["m1"].value
    w, h, d = THESIS["ship_width"].value, THESIS["ship_height"].value, THESIS["ship_length"].value
    if axes == "printed":
        return m * (h**2 + d**2) / 12, m * (w**2 + d**2) / 12, m * (w**2 + h**2) / 12
    if axes == "corrected":
        return m * (w**2 + h**2) / 12, m * (d**2 + h**2) / 12, m * (d**2 + w**2) / 12
    raise ValueError(f"ship_inertia: axes must be 'printed' or 'corrected', got {axes!r}")


def model_parameters(
    ship_axes: Literal["printed", "corrected"] = "printed",
    boom_inertia_unit: Literal["tonne_m2", "kg_m2"] = "tonne_m2",
) -> dict[str, float]:
    """The thesis's values under the parameter names of :func:`mfm_sym.models.ship_crane`.

    Keys: m1, J11, J12, J13, m2, J21, J22, J23 (massless crane, Eq. 64), m3, J31, J32, J33,
    h1, h2, h3, d1, d2, d3 (all zero, section 4), g, phi_rate, A, f. Units t, m, s.

    ``ship_axes`` chooses Eq. 63 as printed or with the axes corrected (:func:`ship_inertia`).
    ``boom_inertia_unit`` reads the printed boom moments as t·m² (``"tonne_m2"``, as the thesis
    labels them) or as kg·m² (``"kg_m2"``, the unit hypothesis of :func:`mfm_sym.thesis.errata.boom_inertia_plausibility`,
    which divides them by 1000).
    """
    J11, J12, J13 = ship_inertia(ship_axes)
    if boom_inertia_unit == "tonne_m2":
        scale = 1.0
    elif boom_inertia_unit == "kg_m2":
        scale = 1e-3
    else:
        raise ValueError(
            f"model_parameters: boom_inertia_unit must be 'tonne_m2' or 'kg_m2', got {boom_inertia_unit!r}"
        )
    p: dict[str, float] = {
        "m1": THESIS["m1"].value,
        "J11": J11,
        "J12": J12,
        "J13": J13,
        "m2": 0.0,
        "J21": 0.0,
        "J22": 0.0,
        "J23": 0.0,
        "m3": THESIS["m3"].value,
        "J31": THESIS["J31"].value * scale,
        "J32": THESIS["J32"].value * scale,
        "J33": THESIS["J33"].value * scale,
        "g": THESIS["g"].value,
        "phi_rate": THESIS["phi_rate"].value,
        "A": THESIS["A"].value,
        "f": THESIS["f"].value,
    }
    for k in range(1, 4):
        p[f"h{k}"] = 0.0
        p[f"d{k}"] = 0.0
    return p
