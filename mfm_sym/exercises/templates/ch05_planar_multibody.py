"""Chapter 5, planar multibody systems: the double pendulum's [B] and M*, a cart carrying a
pendulum (partial credit per step), and the joint torques of a two-link arm for a prescribed
motion (Eq. 32, 54, 57, 61 in 2D)."""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ...derivation import derive
from ...model import t
from ... import models
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import coordinate_info, tex, vec

_DOUBLE = ("A double pendulum in a vertical plane: link 1 turns by $\\theta_1$ about a pivot at the inertial origin, "
           "link 2 by $\\theta_2$ *relative to link 1* about a joint on link 1. In each link's frame the centre of mass "
           "$C_k$ is at $(0, -l_k)^T$ from its joint, and joint 2 is at $(0, -L_1)^T$ from joint 1 (so at "
           "$(0, l_1 - L_1)^T$ from $C_1$). Masses $m_1, m_2$, moments of inertia $J_1, J_2$ about the centres of mass, "
           "gravity $g$ along $-\\mathbf{e}^I_2$.")


@lru_cache(maxsize=2)
def _derived(name: str):
    """derive() of a ready model (cached: every variant uses the same one)."""
    return derive(models.ready_model(name))


def _double_symbols(with_speeds: bool = True, gravity: bool = True) -> list:
    m = models.double_pendulum()
    syms = coordinate_info(m) if with_speeds else coordinate_info(m)[:2]
    syms += [info(n, meaning, positive=True) for n, meaning in
             (("m1", "m₁"), ("m2", "m₂"), ("J1", "J₁"), ("J2", "J₂"), ("l1", "l₁"), ("l2", "l₂"), ("L1", "L₁"))]
    if gravity:
        syms.append(info("g", "gravity g", positive=True))
    return syms


# ch05.double.M_star_entry and ch05.double.B are exercise files: mfm_sym/exercises/builtin/ch05_double_*.toml


# ch05.cart.derivation is an exercise file: mfm_sym/exercises/builtin/ch05_cart_derivation.toml


@template("ch05.arm.joint_torque", "The motor torque of a two-link arm for a prescribed motion",
          "τ of a two-link arm moving along a prescribed path (inverse dynamics, Eq. 54, 61)")
def arm_joint_torque(d: Draw) -> Spec:
    moving = d.choice([1, 2])
    asked = d.choice([1, 2])
    w, beta = symbol("Omega_0"), symbol("beta")
    law = {moving: (w * t, w, 0), 3 - moving: (beta, 0, 0)}
    dm = _derived("two_link_arm")
    Ms, N, F = dm.M_star, dm.N_star_qdot, dm.F_star
    taus = sp.Matrix([symbol("tau1"), symbol("tau2")])
    qdd = sp.Matrix([law[1][2], law[2][2]])
    subs = {symbol("theta1"): law[1][0], symbol("theta2"): law[2][0],
            symbol("theta1_dot"): law[1][1], symbol("theta2_dot"): law[2][1]}
    residual = (Ms * qdd + N - F).subs(subs)
    solution = sp.solve(list(residual), list(taus), dict=True)[0]
    tau = sp.trigsimp(sp.expand(solution[taus[asked - 1]]))
    law_text = {k: (f"\\theta_{k}(t) = \\Omega_0 t" if k == moving else f"\\theta_{k}(t) = \\beta") for k in (1, 2)}
    prompt = _DOUBLE.replace("A double pendulum", "A two-link arm (the double pendulum)") + (
        "\n\nMotor 1 applies $\\tau_1$ to link 1 (and $-\\tau_1$ to the ground); motor 2 applies $\\tau_2$ to link 2 and "
        f"$-\\tau_2$ to link 1 (Eq. 54). The motors make the arm follow ${law_text[1]}$, ${law_text[2]}$ "
        "(constant $\\Omega_0$ and $\\beta$).")
    syms = [info("t", "time", positive=True, range=(0.2, 3.0)), info("Omega_0", "the rate Ω₀"), info("beta", "the angle β")]
    syms += [s for s in _double_symbols() if s.name not in ("theta1", "theta2", "theta1_dot", "theta2_dot")]
    return Spec(prompt, [Part("tau", tau, f"the torque $\\tau_{asked}(t)$ the motor must apply")], syms,
                {"moving": moving, "asked": asked})
