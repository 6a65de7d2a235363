"""Chapter 8, variations and Hamilton's principle: δΠ (Eq. 42) and the restriction
δω = d/dt δπ + ω̃ δπ (Eq. 46, as derived by mfm_sym).  The [D] block (Eq. 49) and the velocity
term N* q̇ (Eq. 61) are exercise files (``mfm_sym/exercises/builtin/ch08_*.toml``)."""

from __future__ import annotations

import sympy as sp

from ...lie.symbolic import rot1, rot2, rot3
from ...variations import delta_Pi, derive_restriction
from ..bank import Draw, Part, Spec, info, symbol, template
from ._shared import tex, vec

_ROT = {1: rot1, 2: rot2, 3: rot3}


@template("ch08.variations.restriction", "The restricted variation of the angular velocity",
          "δω from d/dt δπ and ω (Eq. 46)")
def restriction(d: Draw) -> Spec:
    r = derive_restriction(3)
    coeffs = [d.integer(-3, 3, nonzero=True) for _ in range(3)]
    w_sym = [symbol(f"omega_{k}") for k in (1, 2, 3)]
    order = d.sample([0, 1, 2], 3)
    omega = [coeffs[k] * w_sym[order[k]] for k in range(3)]
    dp = sp.Matrix([symbol(f"deltapi_{k}") for k in (1, 2, 3)])
    dpdot = sp.Matrix([symbol(f"deltapi_dot_{k}") for k in (1, 2, 3)])
    A = r.A.xreplace(dict(zip(r.omega_symbols, omega)))
    expected = sp.ImmutableMatrix(dpdot + A * dp)
    prompt = (f"A body's angular velocity (body components) is $\\omega = {vec(*omega)}$. Its virtual rotation is "
              "$\\delta\\pi = (\\delta\\pi_1, \\delta\\pi_2, \\delta\\pi_3)^T$ with rate $\\frac{d}{dt}\\delta\\pi = "
              "(\\delta\\dot\\pi_1, \\delta\\dot\\pi_2, \\delta\\dot\\pi_3)^T$. Give the variation $\\delta\\omega$ allowed "
              "by the restriction (Eq. 46).")
    syms = [info(f"omega_{k}", f"ω_{k}", aliases=(f"omega{k}",)) for k in (1, 2, 3)]
    syms += [info(f"deltapi_{k}", f"δπ_{k}", aliases=(f"dpi{k}", f"deltapi{k}")) for k in (1, 2, 3)]
    syms += [info(f"deltapi_dot_{k}", f"d/dt δπ_{k}", aliases=(f"dpi{k}_dot",)) for k in (1, 2, 3)]
    return Spec(prompt, [Part("delta_omega", expected, "$\\delta\\omega$ (3×1)")], syms, {"omega": [str(c) for c in omega]})


@template("ch08.variations.delta_Pi", "The variation of a frame connection", "δΠ = E⁻¹δE for a rotation about a random axis (Eq. 42)")
def variation_of_E(d: Draw) -> Spec:
    k = d.choice([1, 2, 3])
    th = symbol("theta")
    R = _ROT[k](th)
    dp = sp.Matrix([symbol(f"deltapi_{i}") for i in (1, 2, 3)])
    dx = sp.Matrix([symbol(f"deltax_{i}") for i in (1, 2, 3)])
    P = sp.ImmutableMatrix(delta_Pi(R, dp, dx))
    prompt = (f"A body frame has $R = R_{k}(\\theta) = {tex(R)}$. Its virtual rotation is $\\delta\\pi$ (body components, "
              "$\\delta\\tilde\\pi = R^T\\delta R$, Eq. 43) and its virtual displacement $\\delta x$ (inertial components). "
              "Give $\\delta\\Pi = E^{-1}\\delta E$ (4×4, Eq. 42).")
    syms = [info("theta", "θ")] + [info(f"deltapi_{i}", f"δπ_{i}", aliases=(f"deltapi{i}",)) for i in (1, 2, 3)]
    syms += [info(f"deltax_{i}", f"δx_{i}", aliases=(f"deltax{i}",)) for i in (1, 2, 3)]
    return Spec(prompt, [Part("delta_Pi", P, "$\\delta\\Pi$ (4×4)", "omega_matrix")], syms, {"axis": k})


# ch08.variations.D_block is an exercise file: mfm_sym/exercises/builtin/ch08_variations_D_block.toml


# ch08.hamilton.velocity_term is an exercise file: mfm_sym/exercises/builtin/ch08_hamilton_velocity_term.toml
