"""Chapter 13, beyond the thesis: the ship afloat (models.ship_crane_at_sea): the hydrostatic
restoring moment written with R^(1) itself (no Euler angles), its value for a pure roll or pitch,
and the vertical generalized force of buoyancy, weight and heave stiffness."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...lie.symbolic import rot1, rot2
from ... import models
from ..bank import Draw, Part, Spec, info, rotation_entries, symbol, template

SETTING = (
    "The ship afloat (`models.ship_crane_at_sea`): its orientation is $R^{(1)}$, and the body components of the "
    "inertial vertical are $n = (R^{(1)})^T\\mathbf{e}^I_3 = (R_{31}, R_{32}, R_{33})^T$. With the displacement "
    "$\\Delta = m_1 + m_2 + m_3$, gravity $g$ and the transverse and longitudinal metacentric heights $GM_t$, $GM_l$, "
    "the small-angle hydrostatic righting moment (ship components) is $-\\Delta g\\,GM_t\\,R_{32}$ about "
    "$\\mathbf{e}_1$ (roll) and $+\\Delta g\\,GM_l\\,R_{31}$ about $\\mathbf{e}_2$ (pitch), switched on by $h_s = 1$. "
    "Linear damping moments are $-c_{roll}\\omega_1$, $-c_{pitch}\\omega_2$, $-c_{yaw}\\omega_3$."
)


@lru_cache(maxsize=1)
def at_sea():
    return derive(models.ship_crane_at_sea())


def _ship_moment(include_damping: bool) -> sp.Matrix:
    model = at_sea().model
    total = sp.zeros(3, 1)
    for load in model.loads:
        if load.body == "ship" and load.kind == "moment":
            total += load.vector
    if not include_damping:
        total = total.xreplace({symbol(n): 0 for n in ("c_roll", "c_pitch", "c_yaw")})
    return total


def _symbols(rotation: bool, damping: bool) -> list:
    out = []
    if rotation:
        out += rotation_entries("R1_")
    out += [info(n, meaning, positive=True, aliases=(meaning,) if "_" in meaning else ()) for n, meaning in
            (("m1", "m₁"), ("m2", "m₂"), ("m3", "m₃"), ("g", "g"), ("GMt", "GM_t"), ("GMl", "GM_l"))]
    out.append(info("hs", "the switch h_s", aliases=("h_s",)))
    if damping:
        out += [info(f"omega1_{k}", f"ω_{k}", aliases=(f"omega_{k}", f"omega{k}")) for k in (1, 2, 3)]
        out += [info(n, n, positive=True) for n in ("c_roll", "c_pitch", "c_yaw")]
    return out


@template("ch13.hydrostatic.moment", "The hydrostatic and damping moment in terms of R",
          "the ship's applied moment written with R^(1) (no Euler angles)")
def hydrostatic_moment(d: Draw) -> Spec:
    damping = d.choice([True, False])
    M = sp.ImmutableMatrix(_ship_moment(damping))
    what = "the restoring moment plus the damping moment" if damping else "the restoring moment alone (no damping)"
    prompt = SETTING + f"\n\nGive {what} on the ship, in ship components, in terms of the entries of $R^{{(1)}}$."
    return Spec(prompt, [Part("M_h", M, "the moment (3×1)")], _symbols(True, damping), {"damping": damping})


@template("ch13.hydrostatic.heel", "The righting moment of a heeled ship", "the restoring moment for a pure roll or pitch angle")
def heel(d: Draw) -> Spec:
    axis = d.choice([1, 2])
    ang = symbol("alpha")
    R = (rot1 if axis == 1 else rot2)(ang)
    ship = at_sea().model.bodies[0]
    M = sp.ImmutableMatrix(_ship_moment(False).xreplace(dict(zip(list(ship.R), list(R)))))
    kind = "rolled" if axis == 1 else "pitched"
    prompt = SETTING + (f"\n\nThe ship is {kind} by the angle $\\alpha$ about its $\\mathbf{{e}}_{axis}$ axis: "
                        f"$R^{{(1)}} = R_{axis}(\\alpha)$. Give the restoring moment (ship components) as a function of $\\alpha$.")
    syms = [info("alpha", "the angle α")] + _symbols(False, False)
    return Spec(prompt, [Part("M_h", M, "the moment (3×1)")], syms, {"axis": axis})


@template("ch13.at_sea.heave_force", "The vertical generalized force on the floating ship",
          "F* of ẋ^(1)_3: buoyancy Δg − k x3 against the weights")
def heave_force(d: Draw) -> Spec:
    dm = at_sea()
    k = d.choice([3, 3, 1])
    F = sp.expand(dm.F_star[k - 1])
    prompt = ("The ship afloat (`models.ship_crane_at_sea`): ship (mass $m_1$, free), crane ($m_2$) and boom ($m_3$) under "
              "gravity $g$ along $-\\mathbf{e}^I_3$. The water pushes the ship up with the buoyancy "
              "$(0, 0, \\Delta g - k_{heave} x_3)^T$ (inertial components), $\\Delta = m_1 + m_2 + m_3$, where $x_3$ is the "
              "height of the ship's centre of mass. The first three essential velocities are $\\dot x^{(1)}$ (inertial "
              f"components). Give the generalized force $F^*_{k}$ that goes with $\\dot x^{{(1)}}_{k}$ (Eq. 57).")
    syms = [info("x1_3", "x_3, the height of the ship's centre of mass", aliases=("x3", "x_3")),
            info("k_heave", "k_heave", True)] + [info(n, n, True) for n in ("m1", "m2", "m3", "g")]
    return Spec(prompt, [Part("F_star_entry", F, f"$F^*_{k}$ (a scalar)")], syms, {"component": k})
