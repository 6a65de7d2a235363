"""Every ready model re-derived with ``sympy.physics.mechanics`` (Kane's method), independently.

Nothing here uses :mod:`mfm_sym`'s kinematics or kinetics: each model is written again from
its physical description (the docstrings of ``mfm_sym.models``) with ReferenceFrame, Point,
RigidBody and KanesMethod. The generalized speeds are chosen to be exactly the Moving Frame
Method's essential velocities, in the same order:

* a free base: ẋ in inertial components, then ω in body components;
* a spherical root: ω in body components;
* a revolute joint: its joint rate.

With the same speeds, Kane's equations M_k u̇ = f_k coincide row by row with the MFM's
M* q̈ = F* − N* q̇ (both are the projections of Newton–Euler on the same partial velocities,
thesis Eq. 53–61).

Kane needs coordinates for an orientation: this reference uses body-fixed 3-2-1 angles
(a1, a2, a3), R = R₃(a1) R₂(a2) R₁(a3), with the kinematic differential equations that make the
body-frame components of the angular velocity the speeds. :func:`angles_321` maps the MFM's
configuration (R as nine numbers) to these angles; it refuses the gimbal-lock neighbourhood
|R_31| → 1 and matrices that are not rotations.

Each reference is built and lambdified once per process (:func:`reference`, cached).

>>> ref = reference("planar_pendulum")
>>> ref.speeds, ref.parameters
(['theta_dot'], ['J', 'g', 'l', 'm'])
>>> M, f = ref.equations(0.0, [0.5], [0.0], {"m": 2.0, "J": 0.1, "l": 0.5, "g": 9.8})
>>> bool(abs(M[0, 0] - (0.1 + 2.0 * 0.25)) < 1e-14)
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Mapping, Sequence

import numpy as np
import sympy as sp
from sympy.physics.mechanics import (
    KanesMethod,
    Point,
    ReferenceFrame,
    RigidBody,
    Vector,
    dynamicsymbols,
    inertia,
)

__all__ = ["Reference", "reference", "angles_321", "REFERENCE_NAMES"]

T = dynamicsymbols._t

#: |R_31| above this is treated as gimbal lock of the 3-2-1 angles (|a2| > 84°).
GIMBAL_LOCK = 0.995


# ---------------------------------------------------------------------------------- orientation


def angles_321(R: np.ndarray, where: str = "rotation") -> list[float]:
    """The 3-2-1 body-fixed angles (a1, a2, a3) of R = R₃(a1) R₂(a2) R₁(a3), |a2| < π/2.

    Raises ``ValueError`` naming ``where`` when R is not a rotation (‖RᵀR − I‖ > 1e-8 or
    det R < 0) or lies in the gimbal-lock neighbourhood |R_31| > :data:`GIMBAL_LOCK`.
    """
    R = np.asarray(R, dtype=float).reshape(3, 3)
    if np.linalg.norm(R.T @ R - np.eye(3)) > 1e-8 or np.linalg.det(R) < 0:
        raise ValueError(f"{where}: not a rotation matrix (RᵀR − I = {np.linalg.norm(R.T @ R - np.eye(3)):.3g})")
    if abs(R[2, 0]) > GIMBAL_LOCK:
        raise ValueError(f"{where}: R_31 = {R[2, 0]:.6f} is at the gimbal lock of the 3-2-1 angles")
    a1 = math.atan2(R[1, 0], R[0, 0])
    a2 = math.atan2(-R[2, 0], math.hypot(R[2, 1], R[2, 2]))
    a3 = math.atan2(R[2, 1], R[2, 2])
    return [a1, a2, a3]


def _frame_by_angles(N: ReferenceFrame, name: str, omegas: Sequence[sp.Expr]):
    """A frame oriented by 3-2-1 angles whose angular velocity in N is ω₁ e₁ + ω₂ e₂ + ω₃ e₃
    (body components); returns (frame, angles, kinematic differential equations)."""
    angles = list(dynamicsymbols(f"{name}_a1:4"))
    S = ReferenceFrame(name)
    S.orient_body_fixed(N, angles, "321")
    w_of_angle_rates = S.ang_vel_in(N)  # in terms of the angle rates
    kd = [w_of_angle_rates.dot(e) - w for e, w in zip((S.x, S.y, S.z), omegas)]
    S.set_ang_vel(N, omegas[0] * S.x + omegas[1] * S.y + omegas[2] * S.z)
    return S, angles, kd


def _R_entries(prefix: str) -> list[str]:
    return [f"{prefix}_{i}{k}" for i in (1, 2, 3) for k in (1, 2, 3)]


# ---------------------------------------------------------------------------------- builds


@dataclass
class _Build:
    """The symbolic side of one reference (before lambdify)."""

    N: ReferenceFrame
    O: Point
    q: list  #: the reference's own coordinates (dynamicsymbols)
    u: list  #: speeds (dynamicsymbols), equal in meaning and order to the MFM's
    kd: list
    bodies: list
    loads: list
    up: Vector  #: the inertial unit vector opposite to gravity
    coordinates: list[str]  #: MFM coordinate names this reference reads
    speeds: list[str]  #: MFM speed names, in the order of u
    parameters: dict[str, sp.Symbol]
    #: our configuration (by name) → the reference's coordinates
    to_reference: Callable[[Mapping[str, float]], list[float]]
    dim: int = 3
    gravity: sp.Expr = sp.S.Zero


def _symbols(names: str) -> dict[str, sp.Symbol]:
    return {s.name: s for s in sp.symbols(names, real=True)}


def _planar_pendulum() -> _Build:
    """One link on a pivot at O in the N.x–N.y plane, CM at −l e2 (link frame), gravity −g N.y."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m J l g")
    th, thd = dynamicsymbols("theta theta_dot")
    L = ReferenceFrame("L")
    L.orient_axis(N, N.z, th)
    L.set_ang_vel(N, thd * N.z)
    P = O.locatenew("P", -p["l"] * L.y)
    P.v2pt_theory(O, N, L)
    body = RigidBody("bob", P, L, p["m"], (inertia(L, 0, 0, p["J"]), P))
    return _Build(N, O, [th], [thd], [th.diff(T) - thd], [body], [(P, -p["m"] * p["g"] * N.y)], N.y,
                  ["theta"], ["theta_dot"], p, lambda q: [q["theta"]], dim=2, gravity=p["g"])


def _double_pendulum(arm: bool) -> _Build:
    """Two links in the N.x–N.y plane, θ2 relative to link 1; with ``arm`` motor torques tau1, tau2."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m1 m2 J1 J2 l1 l2 L1 g" + (" tau1 tau2" if arm else ""))
    th1, th2, w1, w2 = dynamicsymbols("theta1 theta2 theta1_dot theta2_dot")
    L1f, L2f = ReferenceFrame("L1"), ReferenceFrame("L2")
    L1f.orient_axis(N, N.z, th1)
    L1f.set_ang_vel(N, w1 * N.z)
    L2f.orient_axis(L1f, L1f.z, th2)  # θ2 relative to link 1
    L2f.set_ang_vel(L1f, w2 * L1f.z)
    P1 = O.locatenew("P1", -p["l1"] * L1f.y)
    P1.v2pt_theory(O, N, L1f)
    J2 = O.locatenew("J2", -p["L1"] * L1f.y)  # joint 2 at distance L1 below joint 1
    J2.v2pt_theory(O, N, L1f)
    P2 = J2.locatenew("P2", -p["l2"] * L2f.y)
    P2.v2pt_theory(J2, N, L2f)
    b1 = RigidBody("link1", P1, L1f, p["m1"], (inertia(L1f, 0, 0, p["J1"]), P1))
    b2 = RigidBody("link2", P2, L2f, p["m2"], (inertia(L2f, 0, 0, p["J2"]), P2))
    loads = [(P1, -p["m1"] * p["g"] * N.y), (P2, -p["m2"] * p["g"] * N.y)]
    if arm:  # tau1 ground → link 1, tau2 link 1 → link 2 (with its reaction on link 1)
        loads += [(L1f, p["tau1"] * N.z), (L2f, p["tau2"] * N.z), (L1f, -p["tau2"] * N.z)]
    return _Build(N, O, [th1, th2], [w1, w2], [th1.diff(T) - w1, th2.diff(T) - w2], [b1, b2], loads, N.y,
                  ["theta1", "theta2"], ["theta1_dot", "theta2_dot"], p,
                  lambda q: [q["theta1"], q["theta2"]], dim=2, gravity=p["g"])


def _free_base(N, O, frame: str, point: str, omegas: str):
    """A free body: frame by 3-2-1 angles with body-component speeds ``omegas``, CM point at x with
    inertial velocity v; returns (frame, point, (x, v, ω, angles), kinematic equations)."""
    x = dynamicsymbols("x1:4")
    v = dynamicsymbols("v1:4")
    w = dynamicsymbols(omegas)
    S, ang, kd_rot = _frame_by_angles(N, frame, w)
    P = O.locatenew(point, x[0] * N.x + x[1] * N.y + x[2] * N.z)
    P.set_vel(N, v[0] * N.x + v[1] * N.y + v[2] * N.z)
    return S, P, (x, v, w, ang), [xi.diff(T) - vi for xi, vi in zip(x, v)] + kd_rot


def _rigid_body() -> _Build:
    """A free, torque-free rigid body: u = (ẋ inertial, ω body)."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m J1 J2 J3")
    S, P, (x, v, w, ang), kd = _free_base(N, O, "S", "P", "w1:4")
    body = RigidBody("body", P, S, p["m"], (inertia(S, p["J1"], p["J2"], p["J3"]), P))
    coords = ["x1_1", "x1_2", "x1_3"] + _R_entries("R1")
    return _Build(N, O, list(x) + ang, list(v) + list(w), kd, [body], [], N.z, coords,
                  ["xdot1_1", "xdot1_2", "xdot1_3", "omega1_1", "omega1_2", "omega1_3"], p,
                  lambda q: [q["x1_1"], q["x1_2"], q["x1_3"], *angles_321([q[n] for n in _R_entries("R1")], "R1")])


def _heavy_top() -> _Build:
    """A symmetric top on a fixed point O: CM at l e3 (body), inertia (A, A, C) about the CM."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m A C l g")
    w = dynamicsymbols("w1:4")
    S, ang, kd = _frame_by_angles(N, "S", w)
    G = O.locatenew("G", p["l"] * S.z)
    G.v2pt_theory(O, N, S)
    top = RigidBody("top", G, S, p["m"], (inertia(S, p["A"], p["A"], p["C"]), G))
    return _Build(N, O, ang, list(w), kd, [top], [(G, -p["m"] * p["g"] * N.z)], N.z, _R_entries("R1"),
                  ["omega1_1", "omega1_2", "omega1_3"], p,
                  lambda q: angles_321([q[n] for n in _R_entries("R1")], "R1"), gravity=p["g"])


def _ship_crane(boom_cm_offset: bool) -> _Build:
    """Free ship S; crane C turns by φ about e3 at h (ship frame, from the ship's CM); boom B turns
    by ξ about e2 at d (crane frame, from the crane's CM), its CM at c (boom frame) from that joint.

    Loads: gravity −g N.z on each CM; Fw (inertial) at the ship's CM; Mw (ship components) on the
    ship; motor Mc: +Mc e3 on the crane, −Mc e3 on the ship; motor Mb: +Mb e2 on the boom,
    −Mb e2 on the crane.
    """
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols(
        "m1 m2 m3 J11 J12 J13 J21 J22 J23 J31 J32 J33 h1 h2 h3 d1 d2 d3 g Mc Mb Fw1 Fw2 Fw3 Mw1 Mw2 Mw3"
        + (" c1 c2 c3" if boom_cm_offset else "")
    )
    x = dynamicsymbols("x1:4")
    v = dynamicsymbols("v1:4")
    w = dynamicsymbols("w1:4")
    phi, xi, phid, xid = dynamicsymbols("phi xi phid xid")
    S, ang, kd_rot = _frame_by_angles(N, "S", w)
    C = ReferenceFrame("C")
    C.orient_axis(S, S.z, phi)
    C.set_ang_vel(S, phid * S.z)
    B = ReferenceFrame("B")
    B.orient_axis(C, C.y, xi)
    B.set_ang_vel(C, xid * C.y)

    P1 = O.locatenew("P1", x[0] * N.x + x[1] * N.y + x[2] * N.z)
    P1.set_vel(N, v[0] * N.x + v[1] * N.y + v[2] * N.z)
    P2 = P1.locatenew("P2", p["h1"] * S.x + p["h2"] * S.y + p["h3"] * S.z)  # crane CM = crane joint
    P2.v2pt_theory(P1, N, S)
    Jb = P2.locatenew("Jb", p["d1"] * C.x + p["d2"] * C.y + p["d3"] * C.z)  # boom joint
    Jb.v2pt_theory(P2, N, C)
    if boom_cm_offset:
        P3 = Jb.locatenew("P3", p["c1"] * B.x + p["c2"] * B.y + p["c3"] * B.z)
        P3.v2pt_theory(Jb, N, B)
    else:
        P3 = Jb

    bodies = [
        RigidBody("ship", P1, S, p["m1"], (inertia(S, p["J11"], p["J12"], p["J13"]), P1)),
        RigidBody("crane", P2, C, p["m2"], (inertia(C, p["J21"], p["J22"], p["J23"]), P2)),
        RigidBody("boom", P3, B, p["m3"], (inertia(B, p["J31"], p["J32"], p["J33"]), P3)),
    ]
    g = p["g"]
    loads = [
        (P1, -p["m1"] * g * N.z),
        (P2, -p["m2"] * g * N.z),
        (P3, -p["m3"] * g * N.z),
        (P1, p["Fw1"] * N.x + p["Fw2"] * N.y + p["Fw3"] * N.z),
        (S, p["Mw1"] * S.x + p["Mw2"] * S.y + p["Mw3"] * S.z),
        (C, p["Mc"] * S.z),
        (S, -p["Mc"] * S.z),
        (B, p["Mb"] * C.y),
        (C, -p["Mb"] * C.y),
    ]
    kd = [xi_.diff(T) - vi for xi_, vi in zip(x, v)] + kd_rot + [phi.diff(T) - phid, xi.diff(T) - xid]
    coords = ["x1_1", "x1_2", "x1_3"] + _R_entries("R1") + ["phi", "xi"]
    speeds = ["xdot1_1", "xdot1_2", "xdot1_3", "omega1_1", "omega1_2", "omega1_3", "phi_dot", "xi_dot"]

    def to_reference(q: Mapping[str, float]) -> list[float]:
        return [q["x1_1"], q["x1_2"], q["x1_3"], *angles_321([q[n] for n in _R_entries("R1")], "R1"),
                q["phi"], q["xi"]]

    return _Build(N, O, list(x) + ang + [phi, xi], list(v) + list(w) + [phid, xid], kd, bodies, loads, N.z,
                  coords, speeds, p, to_reference, gravity=g)


def _simplified_ship_crane() -> _Build:
    """Thesis section 4: the ship turns about its CM (fixed at O); a massless crane turns at the
    prescribed rate φ̇ = phi_rate (φ(0) = 0); the boom angle is prescribed as ξ = A sin(2π f t);
    all offsets zero, so the boom's CM stays at O; no gravity or other loads."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("A f phi_rate m1 m3 J11 J12 J13 J31 J32 J33")
    w = dynamicsymbols("w1:4")
    S, ang, kd = _frame_by_angles(N, "S", w)
    C = ReferenceFrame("C")
    C.orient_axis(S, S.z, p["phi_rate"] * T)  # angular velocity φ̇ S.z follows by d/dt
    B = ReferenceFrame("B")
    B.orient_axis(C, C.y, p["A"] * sp.sin(2 * sp.pi * p["f"] * T))
    bodies = [
        RigidBody("ship", O, S, p["m1"], (inertia(S, p["J11"], p["J12"], p["J13"]), O)),
        RigidBody("boom", O, B, p["m3"], (inertia(B, p["J31"], p["J32"], p["J33"]), O)),
    ]
    return _Build(N, O, ang, list(w), kd, bodies, [], N.z, _R_entries("R1"),
                  ["omega1_1", "omega1_2", "omega1_3"], p,
                  lambda q: angles_321([q[n] for n in _R_entries("R1")], "R1"))


def _chain(n: int) -> _Build:
    """n links from O: link k turns by θk about its parent's e2 (k odd) or e1 (k even); its CM at
    −l_k e3 and the next joint at −L_k e3 from its own joint (link frame); gravity −g N.z."""
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    names = ["g"]
    for k in range(1, n + 1):
        names += [f"m{k}", f"J{k}1", f"J{k}2", f"J{k}3", f"l{k}"] + ([f"L{k}"] if k < n else [])
    p = _symbols(" ".join(names))
    th = [dynamicsymbols(f"theta{k}") for k in range(1, n + 1)]
    thd = [dynamicsymbols(f"theta{k}_dot") for k in range(1, n + 1)]
    parent, joint = N, O
    bodies, loads = [], []
    for k in range(1, n + 1):
        Lk = ReferenceFrame(f"L{k}")
        axis = parent.y if k % 2 else parent.x
        Lk.orient_axis(parent, axis, th[k - 1])
        Lk.set_ang_vel(parent, thd[k - 1] * axis)
        G = joint.locatenew(f"G{k}", -p[f"l{k}"] * Lk.z)
        G.v2pt_theory(joint, N, Lk)
        bodies.append(RigidBody(f"link{k}", G, Lk, p[f"m{k}"],
                                (inertia(Lk, p[f"J{k}1"], p[f"J{k}2"], p[f"J{k}3"]), G)))
        loads.append((G, -p[f"m{k}"] * p["g"] * N.z))
        if k < n:
            nxt = joint.locatenew(f"Q{k + 1}", -p[f"L{k}"] * Lk.z)
            nxt.v2pt_theory(joint, N, Lk)
            joint = nxt
        parent = Lk
    coords = [f"theta{k}" for k in range(1, n + 1)]
    return _Build(N, O, th, list(thd), [a.diff(T) - b for a, b in zip(th, thd)], bodies, loads, N.z,
                  coords, [f"theta{k}_dot" for k in range(1, n + 1)], p,
                  lambda q: [q[c] for c in coords], gravity=p["g"])


def _bodies_under_gravity(N, p, prefix: str, pairs) -> tuple[list, list]:
    """Bodies k = 1, 2, … (mass m<k>, principal moments J<k>1..3) at (CM point, frame), with −g N.z."""
    bodies = [RigidBody(f"{prefix}{k}", G, F, p[f"m{k}"], (inertia(F, p[f"J{k}1"], p[f"J{k}2"], p[f"J{k}3"]), G))
              for k, (G, F) in enumerate(pairs, 1)]
    return bodies, [(G, -p[f"m{k}"] * p["g"] * N.z) for k, (G, _) in enumerate(pairs, 1)]


def _oriented_joints() -> _Build:
    """Joint frames with a constant rotation R0 (``tests/test_joint_orientation.py``).

    Link 1 turns by q1 about e3 of a joint frame rotated by Rx(π/3) from N, at h1 e3 (N); its CM at
    c1 e1 (link 1). Link 2 slides by s2 along e1 of its frame B = L1 · Ry(π/2) Rz(π/4), from
    d = (d1, d2, d3) (link 1, from link 1's CM); its CM at c2 e2 (link 2) from the slider point.
    Link 3 turns by q3 about e2 of a joint frame L2 · Rz(1.1) Ry(−0.7) Rx(0.3) at h2 e1 (link 2,
    from link 2's CM); its CM at −l3 e3 (link 3). Motors tau1, tau3 (torques about the joint axes,
    reaction on the parent) and tau2 (a force along the slider axis on link 2 at the slider point,
    reaction on link 1 at the same point). Gravity −g N.z.
    """
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m1 m2 m3 J11 J12 J13 J21 J22 J23 J31 J32 J33 h1 h2 c1 c2 d1 d2 d3 l3 g tau1 tau2 tau3")
    q1, s2, q3, u1, u2, u3 = dynamicsymbols("q1 s2 q3 q1_dot s2_dot q3_dot")
    A0 = ReferenceFrame("A0")
    A0.orient_axis(N, N.x, sp.pi / 3)
    L1 = ReferenceFrame("L1")
    L1.orient_axis(A0, A0.z, q1)
    L1.set_ang_vel(N, u1 * L1.z)
    B0 = ReferenceFrame("B0")
    B0.orient_axis(L1, L1.y, sp.pi / 2)
    L2 = ReferenceFrame("L2")
    L2.orient_axis(B0, B0.z, sp.pi / 4)
    C0 = ReferenceFrame("C0")
    C0.orient_body_fixed(L2, (sp.Float(1.1), sp.Float(-0.7), sp.Float(0.3)), "321")
    L3 = ReferenceFrame("L3")
    L3.orient_axis(C0, C0.y, q3)
    L3.set_ang_vel(L2, u3 * L3.y)
    J1 = O.locatenew("J1", p["h1"] * N.z)
    G1 = J1.locatenew("G1", p["c1"] * L1.x)
    G1.v2pt_theory(J1, N, L1)
    d = p["d1"] * L1.x + p["d2"] * L1.y + p["d3"] * L1.z
    S2 = G1.locatenew("S2", d + s2 * L2.x)  # the slider point on link 2
    S2.set_vel(N, G1.vel(N) + L1.ang_vel_in(N).cross(d + s2 * L2.x) + u2 * L2.x)
    S1 = G1.locatenew("S1", d + s2 * L2.x)  # the same point, fixed in link 1
    S1.v2pt_theory(G1, N, L1)
    G2 = S2.locatenew("G2", p["c2"] * L2.y)
    G2.v2pt_theory(S2, N, L2)
    J3 = G2.locatenew("J3", p["h2"] * L2.x)
    J3.v2pt_theory(G2, N, L2)
    G3 = J3.locatenew("G3", -p["l3"] * L3.z)
    G3.v2pt_theory(J3, N, L3)
    bodies, loads = _bodies_under_gravity(N, p, "link", [(G1, L1), (G2, L2), (G3, L3)])
    loads += [(L1, p["tau1"] * L1.z), (L3, p["tau3"] * L3.y), (L2, -p["tau3"] * L3.y),
              (S2, p["tau2"] * L2.x), (S1, -p["tau2"] * L2.x)]
    kd = [q1.diff(T) - u1, s2.diff(T) - u2, q3.diff(T) - u3]
    coords = ["q1", "s2", "q3"]
    return _Build(N, O, [q1, s2, q3], [u1, u2, u3], kd, bodies, loads, N.z, coords,
                  ["q1_dot", "s2_dot", "q3_dot"], p, lambda q: [q[c] for c in coords], gravity=p["g"])


def _spherical_inside(floating: bool) -> _Build:
    """A ball joint inside the tree (``tests/test_spherical_joints.py``).

    Body 1: ``floating`` a free base (ẋ inertial, ω body), else a turntable turning by q1 about
    N.z at the origin, its CM at h3 e3 (link 1). Body 2 hangs from a ball joint at (d1, d2, d3)
    (body 1, from its CM); its orientation relative to body 1 has the angular velocity ω^(2/1)
    (body-2 components) as speeds; its CM at (c1, c2, c3) (body 2) from the ball. Body 3 turns by
    q3 about e2 of body 2 at (h1, 0, h2) (body 2, from its CM), its CM at −l3 e3 (body 3); motor
    tau3 about that axis with its reaction on body 2. Gravity −g N.z.
    """
    N, O = ReferenceFrame("N"), Point("O")
    O.set_vel(N, 0)
    p = _symbols("m1 m2 m3 J11 J12 J13 J21 J22 J23 J31 J32 J33 h1 h2 h3 c1 c2 c3 d1 d2 d3 l3 g tau3")
    w2 = dynamicsymbols("w2_1:4")
    q3, u3 = dynamicsymbols("q3 q3_dot")
    if floating:
        F1, G1, (x, v, w1, ang1), kd = _free_base(N, O, "F1", "G1", "w1_1:4")
        q_1, u_1 = list(x) + ang1, list(v) + list(w1)
        coords = ["x1_1", "x1_2", "x1_3"] + _R_entries("R1")
        speeds = ["xdot1_1", "xdot1_2", "xdot1_3", "omega1_1", "omega1_2", "omega1_3"]
    else:
        q1, u1 = dynamicsymbols("q1 q1_dot")
        F1 = ReferenceFrame("F1")
        F1.orient_axis(N, N.z, q1)
        F1.set_ang_vel(N, u1 * N.z)
        G1 = O.locatenew("G1", p["h3"] * F1.z)
        G1.v2pt_theory(O, N, F1)
        q_1, u_1, kd = [q1], [u1], [q1.diff(T) - u1]
        coords, speeds = ["q1"], ["q1_dot"]
    F2, ang2, kd2 = _frame_by_angles(F1, "F2", w2)
    F3 = ReferenceFrame("F3")
    F3.orient_axis(F2, F2.y, q3)
    F3.set_ang_vel(F2, u3 * F2.y)
    ball = G1.locatenew("ball", p["d1"] * F1.x + p["d2"] * F1.y + p["d3"] * F1.z)
    ball.v2pt_theory(G1, N, F1)
    G2 = ball.locatenew("G2", p["c1"] * F2.x + p["c2"] * F2.y + p["c3"] * F2.z)
    G2.v2pt_theory(ball, N, F2)
    J3 = G2.locatenew("J3", p["h1"] * F2.x + p["h2"] * F2.z)
    J3.v2pt_theory(G2, N, F2)
    G3 = J3.locatenew("G3", -p["l3"] * F3.z)
    G3.v2pt_theory(J3, N, F3)
    bodies, loads = _bodies_under_gravity(N, p, "b", [(G1, F1), (G2, F2), (G3, F3)])
    loads += [(F3, p["tau3"] * F2.y), (F2, -p["tau3"] * F2.y)]
    coords = coords + _R_entries("R2") + ["q3"]
    speeds = speeds + ["omega2_1", "omega2_2", "omega2_3", "q3_dot"]

    def to_reference(q: Mapping[str, float]) -> list[float]:
        first = ([q["x1_1"], q["x1_2"], q["x1_3"], *angles_321([q[n] for n in _R_entries("R1")], "R1")]
                 if floating else [q["q1"]])
        return first + angles_321([q[n] for n in _R_entries("R2")], "R2") + [q["q3"]]

    if floating:
        p = {k: v for k, v in p.items() if k != "h3"}
    return _Build(N, O, q_1 + ang2 + [q3], u_1 + list(w2) + [u3], kd + kd2 + [q3.diff(T) - u3], bodies, loads,
                  N.z, coords, speeds, p, to_reference, gravity=p["g"])


_BUILDERS: dict[str, Callable[[], _Build]] = {
    "planar_pendulum": _planar_pendulum,
    "double_pendulum": lambda: _double_pendulum(False),
    "two_link_arm": lambda: _double_pendulum(True),
    "rigid_body": _rigid_body,
    "heavy_top": _heavy_top,
    "ship_crane": lambda: _ship_crane(False),
    "ship_crane_offset": lambda: _ship_crane(True),
    "simplified_ship_crane": _simplified_ship_crane,
    "oriented_joints": _oriented_joints,
    "spherical_inside": lambda: _spherical_inside(False),
    "spherical_hip": lambda: _spherical_inside(True),
}

#: Names accepted by :func:`reference` (plus ``chainN`` for any N ≥ 1).
REFERENCE_NAMES = tuple(_BUILDERS) + ("chainN",)


# ---------------------------------------------------------------------------------- numeric side


@dataclass
class Reference:
    """Lambdified Kane equations M_k u̇ = f_k, energies and momenta of one model.

    Configurations are given in the MFM's layout: ``q`` is a sequence aligned with
    :attr:`coordinates` or a mapping from those names; ``u`` is aligned with :attr:`speeds`;
    ``p`` maps :attr:`parameters` to numbers (extra names are ignored).
    """

    name: str
    coordinates: list[str]
    speeds: list[str]
    parameters: list[str]
    dim: int
    _to_reference: Callable
    _M: Callable
    _f: Callable
    _energy: Callable
    _momenta: Callable | None = field(default=None)

    def _args(self, t: float, q, u, p: Mapping[str, float]) -> list[float]:
        if isinstance(q, Mapping):
            qmap = q
        else:
            q = np.asarray(q, dtype=float).ravel()
            if q.size != len(self.coordinates):
                raise ValueError(f"{self.name}: expected {len(self.coordinates)} coordinates "
                                 f"{self.coordinates}, got {q.size}")
            qmap = dict(zip(self.coordinates, q))
        missing = [n for n in self.coordinates if n not in qmap]
        if missing:
            raise ValueError(f"{self.name}: coordinates {missing} missing")
        u = np.asarray(u, dtype=float).ravel()
        if u.size != len(self.speeds):
            raise ValueError(f"{self.name}: expected {len(self.speeds)} speeds {self.speeds}, got {u.size}")
        missing = [n for n in self.parameters if n not in p]
        if missing:
            raise ValueError(f"{self.name}: parameters {missing} missing")
        return [float(t), *self._to_reference(qmap), *u, *(float(p[n]) for n in self.parameters)]

    def equations(self, t: float, q, u, p: Mapping[str, float]) -> tuple[np.ndarray, np.ndarray]:
        """(M_k, f_k) with M_k u̇ = f_k (Kane's dynamic equations, speeds as the MFM's)."""
        a = self._args(t, q, u, p)
        return np.asarray(self._M(*a), dtype=float), np.asarray(self._f(*a), dtype=float).ravel()

    __call__ = equations

    def energy(self, t: float, q, u, p: Mapping[str, float]) -> tuple[float, float]:
        """(K, U): kinetic energy and gravitational potential Σ m g (x·up), zero at the origin."""
        K, U = self._energy(*self._args(t, q, u, p))
        return float(K), float(U)

    def momenta(self, t: float, q, u, p: Mapping[str, float]) -> tuple[np.ndarray, np.ndarray]:
        """(L, H_O): total linear momentum and angular momentum about the origin, N components."""
        if self._momenta is None:
            raise ValueError(f"{self.name}: momenta are provided for 3D models only")
        L, H = self._momenta(*self._args(t, q, u, p))
        return np.asarray(L, dtype=float).ravel(), np.asarray(H, dtype=float).ravel()


def _plain(expr, replacements: dict, where: str):
    out = sp.Matrix(expr).xreplace(replacements)
    left = {a for a in out.atoms(sp.Derivative)} | {
        a for a in out.atoms(sp.core.function.AppliedUndef)
    }
    if left:
        raise AssertionError(f"{where}: unreplaced time functions {left}")
    return out


@lru_cache(maxsize=None)
def reference(name: str) -> Reference:
    """The Kane reference of a ready model: a name of :data:`REFERENCE_NAMES` or ``chainN``.

    ``ship_crane_offset`` is ``ship_crane(boom_cm_offset=True)``. Built once per name.
    """
    if name in _BUILDERS:
        b = _BUILDERS[name]()
    elif name.startswith("chain") and name[5:].isdigit() and int(name[5:]) >= 1:
        b = _chain(int(name[5:]))
    else:
        raise ValueError(f"no Kane reference named {name!r}; choose one of {', '.join(REFERENCE_NAMES)}")

    kane = KanesMethod(b.N, q_ind=b.q, u_ind=b.u, kd_eqs=b.kd)
    kane.kanes_equations(b.bodies, b.loads)

    q_plain = [sp.Symbol(f"q{i}", real=True) for i in range(len(b.q))]
    u_plain = [sp.Symbol(f"u{i}", real=True) for i in range(len(b.u))]
    params = sorted(b.parameters)
    p_syms = [b.parameters[n] for n in params]
    rep = dict(zip(b.q, q_plain)) | dict(zip(b.u, u_plain))
    args = [T, *q_plain, *u_plain, *p_syms]

    M = _plain(kane.mass_matrix, rep, f"{name}: mass matrix")
    f = _plain(kane.forcing, rep, f"{name}: forcing")

    K = sum((body.kinetic_energy(b.N) for body in b.bodies), sp.S.Zero)
    U = sum((body.mass * b.gravity * body.masscenter.pos_from(b.O).dot(b.up) for body in b.bodies), sp.S.Zero)
    energy = _plain([K, U], rep, f"{name}: energy")
    momenta = None
    if b.dim == 3:
        L = sum((body.linear_momentum(b.N) for body in b.bodies), Vector(0))
        H = sum((body.angular_momentum(b.O, b.N) for body in b.bodies), Vector(0))
        Lm = _plain(L.to_matrix(b.N), rep, f"{name}: linear momentum")
        Hm = _plain(H.to_matrix(b.N), rep, f"{name}: angular momentum")
        momenta = sp.lambdify(args, [Lm, Hm], modules="numpy", cse=True)

    return Reference(
        name=name,
        coordinates=b.coordinates,
        speeds=b.speeds,
        parameters=params,
        dim=b.dim,
        _to_reference=b.to_reference,
        _M=sp.lambdify(args, M, modules="numpy", cse=True),
        _f=sp.lambdify(args, f, modules="numpy", cse=True),
        _energy=sp.lambdify(args, list(energy), modules="numpy", cse=True),
        _momenta=momenta,
    )
