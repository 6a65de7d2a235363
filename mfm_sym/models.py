"""Ready models, each a short readable definition.

=====================  =====  ==========================================================
name                   dim    essential velocities {q̇}
=====================  =====  ==========================================================
``planar_pendulum``    2      θ̇
``double_pendulum``    2      θ̇1, θ̇2 (θ2 relative to link 1)
``two_link_arm``       2      θ̇1, θ̇2, with motor torques tau1, tau2
``rigid_body``         3      ẋ^(1) (inertial), ω^(1) (body) — torque-free, Euler's equations
``heavy_top``          3      ω^(1) (body) — symmetric top about a fixed point
``ship_crane``         3      ẋ^(1) (inertial), ω^(1) (ship frame), φ̇, ξ̇ (thesis Eq. 31)
``simplified_ship_crane`` 3   ω^(1) (ship frame); φ and ξ prescribed (thesis section 4)
``ship_crane_at_sea``  3      ẋ^(1), ω^(1); φ, ξ prescribed; buoyancy, restoring, damping
                              (``actuated=True``: φ̇, ξ̇ free, driven by the inputs Mc, Mb)
``ship_crane_payload`` 3      ẋ^(1), ω^(1), ω^(4/3): the ship afloat with a payload on the hoist rope
``chain``              3      θ̇1 … θ̇n: n links, revolute about e2 and e1 in turn
=====================  =====  ==========================================================

Every ready model carries its default parameter values (``model.default_parameters``, also
``derive(model).default_parameters``; :func:`default_parameters` by name) and names its inputs
(``model.inputs``: the actuators, and for ``ship_crane`` the wave loads Fw1–3, Mw1–3 too).
"""

from __future__ import annotations

from typing import Callable

import sympy as sp

from .model import Free, Model, ModelError, Revolute, Spherical, t

__all__ = [
    "planar_pendulum",
    "double_pendulum",
    "two_link_arm",
    "rigid_body",
    "heavy_top",
    "ship_crane",
    "simplified_ship_crane",
    "ship_crane_at_sea",
    "chain",
    "READY_MODELS",
    "ready_model",
]

E1, E2, E3 = (1, 0, 0), (0, 1, 0), (0, 0, 1)


def planar_pendulum() -> Model:
    """A rigid pendulum: pivot at the origin, CM at distance l below it when θ = 0.

    Closed form: (J + m l²) θ̈ + m g l sin θ = 0.
    """
    m = Model("planar_pendulum", dim=2)
    m.description = "A rigid body on a revolute joint at the inertial origin, under gravity."
    m.add_body("bob", mass="m", inertia="J", joint=Revolute("theta"), cm_offset=(0, "-l"))
    m.set_gravity("g")
    return _with_defaults(m, "planar_pendulum")


def double_pendulum() -> Model:
    """Two links; joint 2 at distance L1 below joint 1 on link 1; θ2 measured from link 1."""
    m = Model("double_pendulum", dim=2)
    m.description = "Two rigid links in a vertical plane; the second angle is relative to the first link."
    m.add_body("link1", mass="m1", inertia="J1", joint=Revolute("theta1"), cm_offset=(0, "-l1"))
    m.add_body("link2", mass="m2", inertia="J2", parent="link1",
               joint=Revolute("theta2", location=(0, sp.Symbol("l1", real=True) - sp.Symbol("L1", real=True))),
               cm_offset=(0, "-l2"))
    m.set_gravity("g")
    return _with_defaults(m, "double_pendulum")


def two_link_arm() -> Model:
    """The double pendulum driven by motor torques tau1 (ground→link 1) and tau2 (link 1→link 2)."""
    m = double_pendulum()
    m.name = "two_link_arm"
    m.description = "A two-link planar arm with a motor at each joint."
    m.add_actuator("link1", "tau1")
    m.add_actuator("link2", "tau2")
    return _with_defaults(m, "two_link_arm")


def rigid_body() -> Model:
    """A free rigid body with no forces: m ẍ = 0 and Euler's equations J ω̇ + ω × J ω = 0."""
    m = Model("rigid_body", dim=3)
    m.description = "A torque-free rigid body with principal moments J1, J2, J3."
    m.add_body("body", mass="m", inertia=("J1", "J2", "J3"), joint=Free())
    return _with_defaults(m, "rigid_body")


def heavy_top() -> Model:
    """A symmetric top on a fixed point O (the origin): CM at l e3 (body), inertia (A, A, C) about the CM."""
    m = Model("heavy_top", dim=3)
    m.description = "A symmetric heavy top spinning about a fixed point at the inertial origin."
    m.add_body("top", mass="m", inertia=("A", "A", "C"), joint=Spherical(), cm_offset=(0, 0, "l"))
    m.set_gravity("g")
    return _with_defaults(m, "heavy_top")


def ship_crane(boom_cm_offset: bool = False) -> Model:
    """The thesis's ship (1), crane tower (2) and boom (3) in full (section 3, Eq. 9–61).

    Crane joint at h = (h1, h2, h3) from the ship's CM (ship frame), rotating by φ about e3;
    boom joint at d = (d1, d2, d3) from the crane's CM (crane frame), rotating by ξ about e2
    (Eq. 17, 19, 24, 26). Each CM sits at its joint unless ``boom_cm_offset`` adds the boom's CM
    offset (c1, c2, c3) in the boom frame (the outreach of appendix F). Loads: gravity g;
    motor torques Mc (crane, about e3) and Mb (boom, about e2) with their reactions (Eq. 54);
    an external force (Fw1, Fw2, Fw3) in inertial components and moment (Mw1, Mw2, Mw3) in
    ship components on the ship.
    """
    m = Model("ship_crane", dim=3)
    m.description = "A ship carrying a rotating crane tower and a pitching boom (thesis section 3)."
    m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Free())
    m.add_body("crane", mass="m2", inertia=("J21", "J22", "J23"), parent="ship",
               joint=Revolute("phi", axis=E3, location=("h1", "h2", "h3")))
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane",
               joint=Revolute("xi", axis=E2, location=("d1", "d2", "d3")),
               cm_offset=("c1", "c2", "c3") if boom_cm_offset else None)
    m.set_gravity("g")
    m.add_actuator("crane", "Mc")
    m.add_actuator("boom", "Mb")
    m.add_force("ship", ("Fw1", "Fw2", "Fw3"), name="F^{(w)}")
    m.add_moment("ship", ("Mw1", "Mw2", "Mw3"), name="M^{(w)}")
    m.set_inputs(["Mc", "Mb", "Fw1", "Fw2", "Fw3", "Mw1", "Mw2", "Mw3"])
    return _with_defaults(m, "ship_crane")


def simplified_ship_crane(
    crane_rate=sp.Symbol("phi_rate", real=True),
    boom_angle: sp.Expr | None = None,
    boom_rate: sp.Expr | None = None,
    massless_crane: bool = True,
) -> Model:
    """The thesis's simplified model (section 4, Eq. 62–66).

    The ship only rotates about its CM (δx^(1) = 0: a spherical joint at the CM); the crane
    turns at the prescribed rate φ̇ (default the parameter ``phi_rate``); the boom angle is
    prescribed either as an angle ξ(t) (Eq. 70: default A sin(2π f t)) or, as the appendix
    code does, as a rate ξ̇(t) = A sin(2π f t) with ξ(0) = 0 (pass ``boom_rate``). All offsets are
    zero; the crane is massless when ``massless_crane`` (Eq. 64). Essential velocities: ω^(1).
    """
    A, f = sp.symbols("A f", real=True)
    m = Model("simplified_ship_crane", dim=3)
    m.description = "Thesis section 4: ship rotating about its CM, crane and boom motion prescribed."
    m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Spherical())
    if massless_crane:
        m.add_body("crane", mass=0, inertia=(0, 0, 0), parent="ship", joint=Revolute("phi", axis=E3))
    else:
        m.add_body("crane", mass="m2", inertia=("J21", "J22", "J23"), parent="ship", joint=Revolute("phi", axis=E3))
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane", joint=Revolute("xi", axis=E2))
    m.prescribe("phi", rate=crane_rate, initial=0)
    if boom_rate is not None and boom_angle is not None:
        raise ModelError("simplified_ship_crane: give boom_angle or boom_rate, not both")
    if boom_rate is not None:
        m.prescribe("xi", rate=boom_rate, initial=0)
    else:
        m.prescribe("xi", angle=boom_angle if boom_angle is not None else A * sp.sin(2 * sp.pi * f * t))
    return _with_defaults(m, "simplified_ship_crane")


def _ship_crane_afloat(name: str, description: str, spherical_ship: bool, payload: bool = False) -> Model:
    """Ship (1), crane (2) and boom (3), with a payload (4) on a rope from the boom tip if ``payload``,
    under gravity, with the hydrostatic restoring moments, the ship's damping and (free ship only)
    the buoyancy of :func:`ship_crane_at_sea`, the displacement Δ being the sum of all the masses."""
    sym = lambda n: sp.Symbol(n, real=True)  # noqa: E731
    m = Model(name, dim=3)
    m.description = description
    ship = m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Spherical() if spherical_ship else Free())
    m.add_body("crane", mass="m2", inertia=("J21", "J22", "J23"), parent="ship",
               joint=Revolute("phi", axis=E3, location=("h1", "h2", "h3")))
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane",
               joint=Revolute("xi", axis=E2, location=("d1", "d2", "d3")), cm_offset=("c1", "c2", "c3"))
    masses = ["m1", "m2", "m3"]
    if payload:
        m.add_body("payload", mass="m4", inertia=("J41", "J42", "J43"), parent="boom",
                   joint=Spherical(location=("b1", "b2", "b3")), cm_offset=(0, 0, "-L_rope"))
        m.latex_names[sym("L_rope")] = "L_{r}"
        masses.append("m4")
    m.set_gravity("g")
    g, hs = sym("g"), sym("hs")
    Delta = sp.Add(*(sym(n) for n in masses))
    R = ship.R
    w = sp.Matrix(ship.speeds[-3:])
    restoring = sp.Matrix([-hs * Delta * g * sym("GMt") * R[2, 1], hs * Delta * g * sym("GMl") * R[2, 0], 0])
    damping = sp.Matrix([-sym("c_roll") * w[0], -sym("c_pitch") * w[1], -sym("c_yaw") * w[2]])
    m.add_moment("ship", list(restoring + damping), name="M^{(h)}")
    if not spherical_ship:
        m.add_force("ship", (0, 0, Delta * g - sym("k_heave") * ship.x[2]), name="F_b")
    return m


def _prescribe_slewing_and_luffing(m: Model) -> None:
    """φ slewing at ``phi_rate`` from 0 and the boom angle ξ(t) = A sin(2π t / T_boom)."""
    sym = lambda n: sp.Symbol(n, real=True)  # noqa: E731
    m.prescribe("phi", rate=sym("phi_rate"), initial=0)
    m.prescribe("xi", angle=sym("A") * sp.sin(2 * sp.pi * t / sym("T_boom")))


def ship_crane_at_sea(spherical_ship: bool = False, actuated: bool = False) -> Model:
    """The full ship–crane (Eq. 61) afloat: buoyancy, hydrostatic restoring, roll damping; crane
    slewing at ``phi_rate`` and the boom angle ξ(t) = A sin(2π t / T_boom) prescribed.

    Loads on the ship, as external loads of Eq. 54 written with R^(1) itself (no Euler angles):
    the body components of the inertial vertical are n = (R^(1))ᵀ e3 = (R31, R32, R33), so the
    small-angle righting moments are −hs·Δg·GMt·R32 (roll) and +hs·Δg·GMl·R31 (pitch), where
    Δ = m1 + m2 + m3 is the displacement and ``hs`` switches restoring on (1) or off (0);
    linear damping −c_roll ω1, −c_pitch ω2 and −c_yaw ω3; buoyancy Δg − k_heave x3 (inertial,
    vertical). ``spherical_ship`` pins the ship's CM (the thesis's δx^(1) = 0, Eq. 62).
    The motors' torques Mc and Mb are not inputs here: the inverse dynamics (``joint_forces``)
    gives the torques the prescribed motions need. With ``actuated`` φ and ξ are free and the
    motor torques Mc (crane, about e3) and Mb (boom, about e2) are the inputs (model name
    ``ship_crane_at_sea_actuated``): the model of linearisation and optimal control.
    Default values: :func:`mfm_sym.hydrostatics.at_sea_parameters` (Mc = Mb = 0).
    """
    name = "ship_crane_at_sea" + ("_pinned" if spherical_ship else "") + ("_actuated" if actuated else "")
    m = _ship_crane_afloat(name, "Ship, crane and boom afloat: hydrostatic restoring, damping, prescribed slewing "
                                 "and luffing.", spherical_ship)
    if actuated:
        m.add_actuator("crane", "Mc")
        m.add_actuator("boom", "Mb")
    else:
        _prescribe_slewing_and_luffing(m)
    return _with_defaults(m, "ship_crane_at_sea")


def chain(n: int) -> Model:
    """n rigid links hanging from the origin, joints about e2 and e1 in turn (for benchmarks)."""
    if not isinstance(n, int) or n < 1:
        raise ModelError(f"chain: n must be a positive integer, got {n!r}")
    m = Model(f"chain{n}", dim=3)
    m.description = f"A spatial chain of {n} links, revolute joints about e2 and e1 in turn."
    parent = None
    for k in range(1, n + 1):
        loc = None if k == 1 else (0, 0, sp.Symbol(f"l{k - 1}", real=True) - sp.Symbol(f"L{k - 1}", real=True))
        m.add_body(f"link{k}", mass=f"m{k}", inertia=(f"J{k}1", f"J{k}2", f"J{k}3"), parent=parent,
                   joint=Revolute(f"theta{k}", axis=E2 if k % 2 else E1, location=loc),
                   cm_offset=(0, 0, f"-l{k}"))
        parent = f"link{k}"
    m.set_gravity("g")
    return _with_defaults(m, f"chain{n}")


READY_MODELS: dict[str, Callable[[], Model]] = {
    "planar_pendulum": planar_pendulum,
    "double_pendulum": double_pendulum,
    "two_link_arm": two_link_arm,
    "rigid_body": rigid_body,
    "heavy_top": heavy_top,
    "ship_crane": ship_crane,
    "simplified_ship_crane": simplified_ship_crane,
    "ship_crane_at_sea": ship_crane_at_sea,
}


def ready_model(name: str) -> Model:
    """Build a ready model by name (``chainN`` for a chain of N links)."""
    if name.startswith("chain") and name[5:].isdigit():
        return chain(int(name[5:]))
    try:
        return READY_MODELS[name]()
    except KeyError:
        raise ModelError(f"no ready model {name!r}; choose one of {', '.join(READY_MODELS)} or chainN") from None


# ------------------------------------------------------------------------------------ defaults


def _with_defaults(model: Model, name: str) -> Model:
    """The ready model carrying its default values (those of its parameters only)."""
    values = _default_values(name)
    model.default_parameters = {s.name: float(values[s.name]) for s in model.parameters if s.name in values}
    return model


def default_parameters(name: str) -> dict[str, float]:
    """Sensible SI parameter values for the ready model ``name`` (``chainN`` included): those the
    model carries (``ready_model(name).default_parameters``), in the model's parameter order.

    The ship–crane models use the thesis's numbers (:func:`mfm_sym.thesis.parameters.model_parameters`:
    tonne, metre, second, so forces in kN) with no motor torques, no wave loads and, for the free
    ship, a buoyancy Fw3 = (m1 + m2 + m3) g that balances the weight; ``ship_crane_at_sea`` takes
    :func:`mfm_sym.hydrostatics.at_sea_parameters` (restoring, damping and geometry listed there).
    """
    model = ready_model(name)
    wanted = [s.name for s in model.parameters]
    p = model.default_parameters
    missing = [n for n in wanted if n not in p]
    if missing:
        raise ModelError(f"default_parameters({name!r}): no value for {', '.join(missing)}")
    return {n: float(p[n]) for n in wanted}


def _default_values(name: str) -> dict[str, float]:
    from .thesis.parameters import model_parameters

    if name.startswith("chain") and name[5:].isdigit():
        p = {"g": 9.81}
        for k in range(1, int(name[5:]) + 1):
            # uniform slender links of 1 kg and 1 m, CM at the middle
            p.update({f"m{k}": 1.0, f"L{k}": 1.0, f"l{k}": 0.5,
                      f"J{k}1": 1.0 / 12.0, f"J{k}2": 1.0 / 12.0, f"J{k}3": 1e-3})
    elif name in ("planar_pendulum",):
        p = {"m": 1.0, "J": 1.0 / 12.0, "l": 0.5, "g": 9.81}
    elif name in ("double_pendulum", "two_link_arm"):
        p = {"m1": 1.0, "m2": 1.0, "J1": 1.0 / 12.0, "J2": 1.0 / 12.0, "l1": 0.5, "l2": 0.5, "L1": 1.0,
             "g": 9.81, "tau1": 0.0, "tau2": 0.0}
    elif name == "rigid_body":
        p = {"m": 1.0, "J1": 1.0, "J2": 2.0, "J3": 3.0}
    elif name == "heavy_top":
        # a 1 kg top, CM 0.1 m above the tip, A = 0.01 and C = 0.015 kg m² about the CM;
        # it sleeps (stays upright) above C ω3 > 2 sqrt((A + m l²) m g l), i.e. ω3 > 18.7 rad/s
        p = {"m": 1.0, "A": 0.01, "C": 0.015, "l": 0.1, "g": 9.81}
    elif name in ("ship_crane", "simplified_ship_crane"):
        p = model_parameters()
        p.update({"Mc": 0.0, "Mb": 0.0, "Fw1": 0.0, "Fw2": 0.0, "Mw1": 0.0, "Mw2": 0.0, "Mw3": 0.0})
        p["Fw3"] = (p["m1"] + p["m2"] + p["m3"]) * p["g"]
    elif name == "ship_crane_at_sea":
        from .hydrostatics import at_sea_parameters

        p = {**at_sea_parameters(), "Mc": 0.0, "Mb": 0.0}
    elif name == "ship_crane_payload":
        p = ship_crane_payload_parameters()
    else:
        p = {}
    return p


def default_initial_state(name: str) -> dict[str, float]:
    """An initial state worth watching for the ready model ``name`` (names as in
    :func:`mfm_sym.simulation.initial_state`); unspecified values are zero and R = I."""
    if name.startswith("chain") and name[5:].isdigit():
        return {"theta1": 0.5}
    return {
        "planar_pendulum": {"theta": 1.0},
        "double_pendulum": {"theta1": 1.0, "theta2": 0.5},
        "two_link_arm": {"theta1": 1.0, "theta2": 0.5},
        # close to the intermediate axis: the body tumbles (Dzhanibekov effect)
        "rigid_body": {"omega1_1": 0.05, "omega1_2": 1.0, "omega1_3": 0.05},
        # tilted 0.3 rad and spinning at 30 rad/s: precession and nutation
        "heavy_top": {"roll1": 0.3, "omega1_3": 30.0},
        # the crane turning at the thesis's rate and the boom luffing at t = 0, no motor torques
        # after: the coupling rolls and pitches the ship
        "ship_crane": {"phi_dot": 0.15, "xi_dot": 0.05},
        "simplified_ship_crane": {},
        "ship_crane_at_sea": {},
    }.get(name, {})


# ------------------------------------------------------------------------------------ the payload


def ship_crane_payload(spherical_ship: bool = False) -> Model:
    """The ship–crane afloat (:func:`ship_crane_at_sea`) with a payload (4) on the hoist rope.

    The rope is a rigid link of length ``L_rope`` hanging from a ball joint at the boom tip,
    at (b1, b2, b3) from the boom's CM (boom frame): the payload's CM sits at −L_rope e3 of its
    own frame from the tip, so at R^(4/3) = I the rope hangs along −e3 of the boom frame; the
    payload has mass m4 and principal inertia (J41, J42, J43) about its CM. Essential velocities
    ẋ^(1), ω^(1) (or ω^(1) alone when ``spherical_ship``) and ω^(4/3) (payload components); φ and ξ
    are prescribed as in :func:`ship_crane_at_sea`. The displacement Δ = m1 + m2 + m3 + m4 sets the
    buoyancy and the hydrostatic restoring −hs·Δg·GMt·R32 (roll), +hs·Δg·GMl·R31 (pitch); linear
    damping acts on ω^(1) only. The rope stays straight (its tension is
    ``dm.reaction_forces(...)["payload"]``: it must pull, a positive tension, for the model to hold)
    and neither wind nor water act on the payload.
    """
    m = _ship_crane_afloat("ship_crane_payload" + ("_pinned" if spherical_ship else ""),
                           "Ship, crane and boom afloat with a payload hanging from the boom tip on a rope.",
                           spherical_ship, payload=True)
    _prescribe_slewing_and_luffing(m)
    return _with_defaults(m, "ship_crane_payload")


#: The payload's assumed values (t, m): a 40 t load, a 3 m cube, on a 10 m rope from the boom tip.
PAYLOAD_DEFAULTS: dict[str, float] = {"m4": 40.0, "J41": 60.0, "J42": 60.0, "J43": 60.0, "L_rope": 10.0,
                                      "b2": 0.0, "b3": 0.0}


def ship_crane_payload_parameters(**overrides: float) -> dict[str, float]:
    """Parameters of :func:`ship_crane_payload` (tonne, metre, second): the ship–crane afloat of
    :func:`mfm_sym.hydrostatics.at_sea_parameters` (those of :func:`mfm_sym.thesis.beyond.afloat_parameters`),
    the payload of :data:`PAYLOAD_DEFAULTS`, the boom tip at the end of the uniform boom (b1 = c1: the
    CM is at half the outreach) and GMt, GMl of the box hull carrying Δ = m1 + m2 + m3 + m4
    (:func:`mfm_sym.hydrostatics.box_hydrostatics`); ``overrides`` by name (the hydrostatics follow an
    overridden m4)."""
    from .hydrostatics import at_sea_parameters, box_hydrostatics

    p = at_sea_parameters()
    p.update(PAYLOAD_DEFAULTS)
    p["b1"] = p["c1"]
    known = set(p)
    unknown = [k for k in overrides if k not in known]
    if unknown:
        raise ModelError(f"ship_crane_payload_parameters: unknown parameters {unknown}; known: {', '.join(sorted(known))}")
    p.update({k: float(v) for k, v in overrides.items()})
    hyd = box_hydrostatics(p["m1"] + p["m2"] + p["m3"] + p["m4"])
    for name, value in (("GMt", hyd.GM_t), ("GMl", hyd.GM_l)):
        if name not in overrides:
            p[name] = value
    return p


__all__ += ["ship_crane_payload", "ship_crane_payload_parameters", "PAYLOAD_DEFAULTS"]
READY_MODELS["ship_crane_payload"] = ship_crane_payload
