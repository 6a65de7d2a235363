"""Tests of mfm_sym.thesis.appendix_d and mfm_sym.thesis.parameters.

The transcription of f1 and f2 (appendix D, numbers printed by ``vpa(…, 3)``) is checked
against an independent listing of the same equations: the symbolic expressions of
Dynamics.js (appendix E, ``matlabFunction`` cases 0 and 1), re-typed below term by term
from the thesis. They agree to the rounding of the printed coefficients.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from mfm_sym import external_tools, models
from mfm_sym.lie import numeric as lnum
from mfm_sym.thesis import appendix_d as ad
from mfm_sym.thesis import parameters as P


# --------------------------------------------------------------------------- appendix E (Dynamics.js)
# matlabFunction, case 0 (ω̇1) and case 1 (ω̇2): "return (0.5*(num)/(den));", each term as printed.
def _js_roll_terms(J11, J12, J13, J31, J32, J33, w1, w2, w3, phi, zeta, dphi, dzeta):
    num = [
        2*J12**2*J31*w2*w3,
        -2*J12*J13*J31*w2*w3,
        +2*J12*J31*J33*w2*w3,
        -2*J13*J31*J33*w2*w3,
        +J12*J31**2*w1*w3*np.sin(2*phi),
        -2*J12*J31**2*w2*np.cos(phi)**2*dphi,
        -2*J12*J31**2*np.cos(phi)*dphi*dzeta,
        +J12*J31**2*w1*dphi*np.sin(2*phi),
        -2*J12*J31**2*w2*w3*np.cos(phi)**2,
        -2*J12*J31**2*w3*np.cos(phi)*dzeta,
        -2*J12**2*J31*w2*w3*np.cos(zeta)**2,
        +2*J12**2*J33*w2*w3*np.cos(zeta)**2,
        +J11*J31*J33*w1*w3*np.sin(2*phi),
        -1*J12*J31*J32*w1*w3*np.sin(2*phi),
        -1*J13*J31*J33*w1*w3*np.sin(2*phi),
        +2*J12*J31*J32*w2*np.cos(phi)**2*dphi,
        -2*J12*J31*J33*w2*np.cos(phi)**2*dphi,
        +2*J12*J31*J32*np.cos(phi)*dphi*dzeta,
        +2*J12*J31*J33*np.cos(phi)*dphi*dzeta,
        -1*J12*J31*J32*w1*dphi*np.sin(2*phi),
        +J12*J31*J33*w1*dphi*np.sin(2*phi),
        +2*J12*J31**2*w2*w3*np.cos(phi)**2*np.cos(zeta)**2,
        -2*J12*J33**2*w2*w3*np.cos(phi)**2*np.cos(zeta)**2,
        +2*J12*J31**2*w3*np.cos(phi)*np.cos(zeta)**2*dzeta,
        -2*J12*J33**2*w3*np.cos(phi)*np.cos(zeta)**2*dzeta,
        +2*J12*J31*J32*w2*w3*np.cos(phi)**2,
        -2*J12*J31*J33*w2*w3*np.cos(phi)**2,
        +2*J13*J31*J33*w2*w3*np.cos(phi)**2,
        +2*J12*J31*J32*w3*np.cos(phi)*dzeta,
        +2*J12*J31*J33*w3*np.cos(phi)*dzeta,
        +2*J12*J13*J31*w2*w3*np.cos(zeta)**2,
        -2*J12*J13*J33*w2*w3*np.cos(zeta)**2,
        +2*J12*J31**2*w2*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        -2*J12*J33**2*w2*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        +2*J12*J31**2*np.cos(phi)*np.cos(zeta)**2*dphi*dzeta,
        -2*J12*J33**2*np.cos(phi)*np.cos(zeta)**2*dphi*dzeta,
        -2*J12*J31**2*w1*w2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J12*J33**2*w1*w2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J12*J31*J32*w2*w3*np.cos(phi)**2*np.cos(zeta)**2,
        +2*J12*J32*J33*w2*w3*np.cos(phi)**2*np.cos(zeta)**2,
        -2*J12*J31*J32*w3*np.cos(phi)*np.cos(zeta)**2*dzeta,
        +2*J12*J32*J33*w3*np.cos(phi)*np.cos(zeta)**2*dzeta,
        -2*J12*J31**2*w1*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        +2*J12*J33**2*w1*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        +4*J12*J31**2*w1*w2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -4*J12*J33**2*w1*w2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -2*J12*J31**2*w1**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J12*J31**2*w2**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J12*J33**2*w1**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J12*J33**2*w2**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J12*J31*J32*w2*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        +2*J12*J32*J33*w2*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        -2*J12*J31*J32*np.cos(phi)*np.cos(zeta)**2*dphi*dzeta,
        +2*J12*J32*J33*np.cos(phi)*np.cos(zeta)**2*dphi*dzeta,
        -2*J12*J31**2*w1*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        +2*J12*J33**2*w1*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        +2*J12*J31**2*w1*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        -2*J12*J33**2*w1*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +2*J12*J31*J32*w1*w2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J12*J32*J33*w1*w2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J12*J31*J32*w1*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        -2*J12*J32*J33*w1*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        -4*J12*J31*J32*w1*w2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        +4*J12*J32*J33*w1*w2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        +2*J12*J31*J32*w1**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J12*J31*J32*w2**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J12*J32*J33*w1**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J12*J32*J33*w2**2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J12*J31*J32*w1*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        -2*J12*J32*J33*w1*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        -2*J12*J31*J32*w1*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +2*J12*J32*J33*w1*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +2*J12*J31**2*w2*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        -2*J12*J33**2*w2*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        -2*J12*J31*J32*w2*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        +2*J12*J32*J33*w2*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
    ]
    den = [
        J11*J12*J31,
        +J11*J31*J33,
        -1*J11*J31*J33*np.cos(phi)**2,
        +J12*J31*J33*np.cos(phi)**2,
        -1*J11*J12*J31*np.cos(zeta)**2,
        +J11*J12*J33*np.cos(zeta)**2,
    ]
    return num, den


def _js_pitch_terms(J11, J12, J13, J31, J32, J33, w1, w2, w3, phi, zeta, dphi, dzeta):
    num = [
        2*J11*J31**2*w1*w3,
        -2*J11**2*J31*w1*w3,
        +2*J11*J31**2*w1*dphi,
        +2*J11*J13*J31*w1*w3,
        -2*J11*J31*J32*w1*w3,
        -J11*J31**2*w2*w3*np.sin(2*phi),
        -2*J11*J31**2*w1*np.cos(phi)**2*dphi,
        -2*J11*J31**2*w1*np.cos(zeta)**2*dphi,
        +2*J11*J33**2*w1*np.cos(zeta)**2*dphi,
        -2*J11*J31**2*np.sin(phi)*dphi*dzeta,
        -2*J11*J31*J32*w1*dphi,
        +2*J11*J31*J33*w1*dphi,
        -1*J11*J31**2*w2*dphi*np.sin(2*phi),
        +J11*J31**2*w2*np.sin(2*zeta)*dzeta,
        -1*J11*J33**2*w2*np.sin(2*zeta)*dzeta,
        -2*J11*J31**2*w1*w3*np.cos(phi)**2,
        -2*J11*J31**2*w1*w3*np.cos(zeta)**2,
        +2*J11**2*J31*w1*w3*np.cos(zeta)**2,
        +2*J11*J33**2*w1*w3*np.cos(zeta)**2,
        -2*J11**2*J33*w1*w3*np.cos(zeta)**2,
        -2*J11*J31**2*w3*np.sin(phi)*dzeta,
        +2*J11*J31**2*np.cos(zeta)**2*np.sin(phi)*dphi*dzeta,
        -2*J11*J33**2*np.cos(zeta)**2*np.sin(phi)*dphi*dzeta,
        +J11*J31*J32*w2*w3*np.sin(2*phi),
        -1*J12*J31*J33*w2*w3*np.sin(2*phi),
        +J13*J31*J33*w2*w3*np.sin(2*phi),
        -2*J11*J31**2*w1**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J11*J31**2*w2**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J11*J33**2*w1**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J11*J33**2*w2**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J11*J31*J32*w1*np.cos(phi)**2*dphi,
        -2*J11*J31*J33*w1*np.cos(phi)**2*dphi,
        +2*J11*J31*J32*w1*np.cos(zeta)**2*dphi,
        -2*J11*J32*J33*w1*np.cos(zeta)**2*dphi,
        +2*J11*J31*J32*np.sin(phi)*dphi*dzeta,
        +2*J11*J31*J33*np.sin(phi)*dphi*dzeta,
        +J11*J31*J32*w2*dphi*np.sin(2*phi),
        -1*J11*J31*J33*w2*dphi*np.sin(2*phi),
        +2*J11*J31**2*w1**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -2*J11*J31**2*w2**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -2*J11*J33**2*w1**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        +2*J11*J33**2*w2**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -1*J11*J31*J32*w2*np.sin(2*zeta)*dzeta,
        +J11*J32*J33*w2*np.sin(2*zeta)*dzeta,
        +2*J11*J31**2*w1*w3*np.cos(phi)**2*np.cos(zeta)**2,
        -2*J11*J33**2*w1*w3*np.cos(phi)**2*np.cos(zeta)**2,
        +2*J11*J31**2*w3*np.cos(zeta)**2*np.sin(phi)*dzeta,
        -2*J11*J33**2*w3*np.cos(zeta)**2*np.sin(phi)*dzeta,
        +2*J11*J31*J32*w1*w3*np.cos(phi)**2,
        -2*J11*J31*J33*w1*w3*np.cos(phi)**2,
        +2*J13*J31*J33*w1*w3*np.cos(phi)**2,
        -2*J11*J13*J31*w1*w3*np.cos(zeta)**2,
        +2*J11*J13*J33*w1*w3*np.cos(zeta)**2,
        +2*J11*J31*J32*w1*w3*np.cos(zeta)**2,
        -2*J11*J32*J33*w1*w3*np.cos(zeta)**2,
        +2*J11*J31*J32*w3*np.sin(phi)*dzeta,
        +2*J11*J31*J33*w3*np.sin(phi)*dzeta,
        +2*J11*J31**2*w1*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        -2*J11*J33**2*w1*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        +2*J11*J31*J32*w1**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J11*J31*J32*w2**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J11*J32*J33*w1**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        +2*J11*J32*J33*w2**2*np.cos(phi)*np.cos(zeta)*np.sin(zeta),
        -2*J11*J31**2*w1*w2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J11*J33**2*w1*w2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J11*J31*J32*w1**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        +2*J11*J31*J32*w2**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        +2*J11*J32*J33*w1**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -2*J11*J32*J33*w2**2*np.cos(phi)**3*np.cos(zeta)*np.sin(zeta),
        -2*J11*J31*J32*w1*w3*np.cos(phi)**2*np.cos(zeta)**2,
        +2*J11*J32*J33*w1*w3*np.cos(phi)**2*np.cos(zeta)**2,
        +2*J11*J31**2*w2*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        -2*J11*J33**2*w2*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        -2*J11*J31*J32*w3*np.cos(zeta)**2*np.sin(phi)*dzeta,
        +2*J11*J32*J33*w3*np.cos(zeta)**2*np.sin(phi)*dzeta,
        -2*J11*J31*J32*w1*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        +2*J11*J32*J33*w1*np.cos(phi)**2*np.cos(zeta)**2*dphi,
        +2*J11*J31**2*w2*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        -2*J11*J33**2*w2*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        -2*J11*J31*J32*np.cos(zeta)**2*np.sin(phi)*dphi*dzeta,
        +2*J11*J32*J33*np.cos(zeta)**2*np.sin(phi)*dphi*dzeta,
        -2*J11*J31**2*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +2*J11*J33**2*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +2*J11*J31*J32*w1*w2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J11*J32*J33*w1*w2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J11*J31*J32*w2*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        +2*J11*J32*J33*w2*w3*np.cos(phi)*np.cos(zeta)**2*np.sin(phi),
        -2*J11*J31*J32*w2*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        +2*J11*J32*J33*w2*np.cos(phi)*np.cos(zeta)**2*np.sin(phi)*dphi,
        +2*J11*J31*J32*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        -2*J11*J32*J33*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(zeta)*dzeta,
        +4*J11*J31**2*w1*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -4*J11*J33**2*w1*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +2*J11*J31**2*w1*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        -2*J11*J33**2*w1*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        -4*J11*J31*J32*w1*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        +4*J11*J32*J33*w1*w2*np.cos(phi)**2*np.cos(zeta)*np.sin(phi)*np.sin(zeta),
        -2*J11*J31*J32*w1*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
        +2*J11*J32*J33*w1*np.cos(phi)*np.cos(zeta)*np.sin(phi)*np.sin(zeta)*dzeta,
    ]
    den = [
        J11*J12*J31,
        +J11*J31*J33,
        -1*J11*J31*J33*np.cos(phi)**2,
        +J12*J31*J33*np.cos(phi)**2,
        -1*J11*J12*J31*np.cos(zeta)**2,
        +J11*J12*J33*np.cos(zeta)**2,
    ]
    return num, den


def _js_rate(terms, *args) -> float:
    """0.5·Σnum/Σden, as matlabFunction returns it."""
    num, den = terms(*args)
    return 0.5 * sum(num) / sum(den)


def _printed_J():
    m, w, h, d = 4100.0, 22.0, 10.0, 85.0  # section 4
    J1 = m * (h**2 + d**2) / 12  # Eq. 63 as printed
    J2 = m * (w**2 + d**2) / 12
    J3 = m * (w**2 + h**2) / 12
    return J1, J2, J3, 1.1763498e5, 1.1800369e7, 1.1739636e7


def _states(n, seed, t_low=0.5):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        t = float(rng.uniform(t_low, 150.0))
        w = rng.normal(size=3) * rng.choice([1e-3, 1e-2, 1e-1])
        yield t, [float(x) for x in w]


_MONOMIALS = ("1", "w1", "w2", "w3", "w1^2", "w2^2", "w3^2", "w1w2", "w1w3", "w2w3")


def _monomial_coefficients(g):
    """Coefficients of a polynomial of degree ≤ 2 in (w1, w2, w3), exact from 10 + 6 values."""
    e = np.eye(3)
    c0 = g(0.0, 0.0, 0.0)
    lin, sq = [], []
    for i in range(3):
        gp, gm = g(*e[i]), g(*-e[i])
        lin.append((gp - gm) / 2)
        sq.append((gp + gm) / 2 - c0)
    cross = {}
    for i, j in ((0, 1), (0, 2), (1, 2)):
        cross[(i, j)] = g(*(e[i] + e[j])) - c0 - lin[i] - lin[j] - sq[i] - sq[j]
    return dict(zip(_MONOMIALS, [c0, *lin, *sq, cross[(0, 1)], cross[(0, 2)], cross[(1, 2)]]))


@pytest.mark.parametrize("which", ["f1", "f2"])
def test_f1_f2_match_appendix_e_symbolic_listing(which):
    """Monomial by monomial in ω, as functions of t: agreement to the printed 3 digits."""
    J = _printed_J()
    terms = _js_roll_terms if which == "f1" else _js_pitch_terms
    f = ad.f1 if which == "f1" else ad.f2
    ts = np.linspace(0.5, 150.0, 400)
    ours = {m: [] for m in _MONOMIALS}
    ref = {m: [] for m in _MONOMIALS}
    for t in ts:
        t = float(t)
        # the arguments exactly as vpa printed them in f1, f2
        phi, zeta = 0.15 * t, -1.41 * math.cos(0.314 * t) / t
        dphi, dzeta = 0.15, 1.414 * math.sin(0.314 * t)
        for m, c in _monomial_coefficients(lambda a, b, c_: f(t, a, b, c_)).items():
            ours[m].append(c)
        js = _monomial_coefficients(lambda a, b, c_: _js_rate(terms, *J, a, b, c_, phi, zeta, dphi, dzeta))
        for m, c in js.items():
            ref[m].append(c)
    biggest = max(np.linalg.norm(ref[m]) for m in _MONOMIALS)
    compared = 0
    for m in _MONOMIALS:
        r, o = np.array(ref[m]), np.array(ours[m])
        if np.linalg.norm(r) < 1e-9 * biggest:  # absent from both listings (e.g. w3²)
            assert np.linalg.norm(o) < 1e-9 * biggest, m
            continue
        compared += 1
        assert np.linalg.norm(o - r) / np.linalg.norm(r) < 1.5e-2, m
    assert compared >= 8


def _retyped_monomials(which, t):
    """f1, f2 grouped by monomial in ω, typed again from the printed appendix D."""
    C, S = math.cos(1.41 * math.cos(0.314 * t) / t), math.sin(1.41 * math.cos(0.314 * t) / t)
    c, s, r = math.cos(0.15 * t), math.sin(0.15 * t), math.sin(0.314 * t)
    den = 3.7e27 * C**2 + 8.75e24 * c**2 + 2.04e26
    if which == "f1":
        k = 1.16e-16 / den
        num = {
            "1": 6.38e41 * c * r - 1.53e41 * C**2 * c * r,
            "w1": 1.1e39 * c * s + 1.08e41 * C**2 * c * s + 1.02e42 * C * c**2 * S * r,
            "w2": -1.1e39 * c**2 - 1.08e41 * C**2 * c**2 + 1.02e42 * C * c * S * s * r,
            "w3": 4.25e42 * c * r - 1.02e42 * C**2 * c * r,
            "w1^2": -7.22e41 * C * c**2 * S * s,
            "w2^2": 7.22e41 * C * c**2 * S * s,
            "w3^2": 0.0,
            "w1w2": 1.44e42 * C * c**3 * S - 7.22e41 * C * c * S,
            "w1w3": -1.82e41 * c * s + 7.22e41 * C**2 * c * s,
            "w2w3": 1.71e42 + 3.09e43 * C**2 + 1.07e41 * c**2 - 7.22e41 * C**2 * c**2,
        }
    else:
        k = -2.91e-15 / den
        num = {
            "1": -2.43e40 * s * r + 5.82e39 * C**2 * s * r,
            "w1": -4.17e37 - 4.12e39 * C**2 + 4.17e37 * c**2 + 4.12e39 * C**2 * c**2 - 3.88e40 * C * c * S * s * r,
            "w2": 4.17e37 * c * s - 3.88e40 * C * S * r + 4.12e39 * C**2 * c * s + 3.88e40 * C * c**2 * S * r,
            "w3": -1.62e41 * s * r + 3.88e40 * C**2 * s * r,
            "w1^2": -2.75e40 * C * c**3 * S + 2.75e40 * C * c * S,
            "w2^2": 2.75e40 * C * c**3 * S - 2.75e40 * C * c * S,
            "w3^2": 0.0,
            "w1w2": 2.75e40 * C * S * s - 5.49e40 * C * c**2 * S * s,
            "w1w3": 6.83e40 + 1.08e42 * C**2 - 4.29e39 * c**2 + 2.75e40 * C**2 * c**2,
            "w2w3": -1.29e39 * c * s + 2.75e40 * C**2 * c * s,
        }
    return {m: k * v for m, v in num.items()}


@pytest.mark.parametrize("which", ["f1", "f2"])
def test_f1_f2_against_a_retyping_grouped_by_monomial(which):
    f = ad.f1 if which == "f1" else ad.f2
    for t in (0.01, 0.3, 1.0, 7.5, 42.0, 101.3, 149.96):
        ours = _monomial_coefficients(lambda a, b, c: f(t, a, b, c))
        again = _retyped_monomials(which, t)
        size = max(abs(v) for v in again.values())
        for m in _MONOMIALS:
            assert ours[m] == pytest.approx(again[m], rel=1e-9, abs=1e-12 * size), (t, m)


def test_appendix_e_listing_is_eq61_with_free_crane_and_boom_joints():
    """The symbolic listing equals Eq. 61 (offsets zero) solved for all accelerations with no
    joint torques, i.e. craneOnShip's ddq = inv(M*)(-N* dq), at arbitrary states."""
    from mfm_sym.thesis import errata as er

    J = _printed_J()
    rng = np.random.default_rng(21)
    for _ in range(25):
        w = rng.normal(size=3) * 0.3
        phi, xi = rng.uniform(-3, 3, 2)
        dphi, dxi = rng.normal(size=2)
        ours = er._rates_with_free_joints(phi, xi, dphi, dxi, w, np.diag(J[:3]), np.diag(J[3:]))
        roll = _js_rate(_js_roll_terms, *J, *w, phi, xi, dphi, dxi)
        pitch = _js_rate(_js_pitch_terms, *J, *w, phi, xi, dphi, dxi)
        yaw = (J[0] - J[1]) * w[0] * w[1] / J[2]
        assert ours == pytest.approx([roll, pitch, yaw], rel=1e-9, abs=1e-12 * max(abs(roll), abs(pitch), abs(yaw)))


def test_f3_is_the_printed_euler_yaw_coefficient():
    J1, J2, J3, *_ = _printed_J()
    rng = np.random.default_rng(5)
    for _ in range(20):
        t, w1, w2, w3 = rng.uniform(0.1, 150), *rng.normal(size=3)
        exact = (J1 - J2) / J3 * w1 * w2  # Dynamics.js case 2
        assert ad.f3(t, w1, w2, w3) == pytest.approx(exact, rel=1e-3)


def test_f1_f2_with_zero_rates_against_a_retyping():
    """With ω = 0 only the forcing terms survive; re-typed from the printed appendix D."""
    for t in (0.01, 0.3, 1.0, 7.5, 42.0, 149.96):
        phi = 0.15 * t
        xi = 1.41 * math.cos(0.314 * t) / t
        den = 3.7e27 * math.cos(xi) ** 2 + 8.75e24 * math.cos(phi) ** 2 + 2.04e26
        s = math.sin(0.314 * t)
        f1_forcing = 1.16e-16 * (6.38e41 * math.cos(phi) * s - 1.53e41 * math.cos(xi) ** 2 * math.cos(phi) * s) / den
        f2_forcing = -2.91e-15 * (-2.43e40 * math.sin(phi) * s + 5.82e39 * math.cos(xi) ** 2 * math.sin(phi) * s) / den
        assert ad.f1(t, 0.0, 0.0, 0.0) == pytest.approx(f1_forcing, rel=1e-12, abs=1e-300)
        assert ad.f2(t, 0.0, 0.0, 0.0) == pytest.approx(f2_forcing, rel=1e-12, abs=1e-300)
        assert ad.f3(t, 0.0, 0.0, 0.0) == 0.0


def test_f_are_finite_on_the_time_grid_and_vectorise():
    t = ad.time_vector()
    rng = np.random.default_rng(2)
    w = rng.normal(size=(3, t.size)) * 0.1
    for f in (ad.f1, ad.f2, ad.f3):
        v = f(t, *w)
        assert v.shape == t.shape and np.all(np.isfinite(v))
        # the vectorised value is the scalar value
        k = 1234
        assert v[k] == pytest.approx(f(float(t[k]), *(float(x) for x in w[:, k])), rel=1e-12)


# --------------------------------------------------------------------------- time grid, boom motion
def test_time_vector_is_matlab_colon():
    t = ad.time_vector()
    # 0.01:0.05:150 has floor((150 - 0.01)/0.05) + 1 = floor(2999.8) + 1 = 3000 elements
    assert t.size == 3000
    assert t[0] == 0.01
    assert t[-1] == pytest.approx(0.01 + 2999 * 0.05)
    assert np.allclose(np.diff(t), 0.05)
    assert ad.matlab_colon(0.0, 0.1, 0.3).size == 4  # round-off in 0.3/0.1 must not drop 0.3
    assert ad.matlab_colon(1.0, 0.5, 0.0).size == 0
    with pytest.raises(ValueError, match="step"):
        ad.matlab_colon(0.0, 0.0, 1.0)


def test_boom_motion_as_coded():
    A, w = 1.414, 2 * 3.1416 * 0.05
    for t in (0.01, 0.5, 3.0, 149.96):
        assert ad.boom_angle_as_coded(t) == pytest.approx(-A * math.cos(w * t) / t, rel=1e-14)
        assert ad.boom_rate_as_coded(t) == pytest.approx(A * math.sin(w * t), rel=1e-14)
    with pytest.raises(ValueError, match="t = 0"):
        ad.boom_angle_as_coded(np.array([0.0, 1.0]))


# --------------------------------------------------------------------------- getOmegaRK4
def _stages(t0, w, h, half, full):
    """The stage formulas of getOmegaRK4, written out again."""
    f = (ad.f1, ad.f2, ad.f3)
    k1 = [fi(t0, *w) * h for fi in f]
    y = [w[i] + k1[i] / 2 for i in range(3)]
    k2 = [fi(t0 + half, *y) * h for fi in f]
    y = [w[i] + k2[i] / 2 for i in range(3)]
    k3 = [fi(t0 + half, *y) * h for fi in f]
    y = [w[i] + k3[i] for i in range(3)]
    k4 = [fi(t0 + full, *y) * h for fi in f]
    return [w[i] + (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]) / 6 for i in range(3)]


def test_get_omega_rk4_reproduces_the_printed_recurrence():
    r = ad.get_omega_rk4()
    assert r.t.size == 3000 and r.stage_times == "as_printed"
    assert (r.w1[0], r.w2[0], r.w3[0]) == (0.0, 0.0, 0.0)
    h = 0.05
    for i in (1, 2, 500, 2999):
        expected = _stages(float(r.t[i - 1]), [r.w1[i - 1], r.w2[i - 1], r.w3[i - 1]], h, 0.0, 0.0)
        assert [r.w1[i], r.w2[i], r.w3[i]] == pytest.approx(expected, rel=1e-12, abs=1e-18)
    # the dashed curve of Figures 4-6
    assert np.allclose(r.boom_rate_over_20, 1.414 * np.sin(2 * 3.1416 * 0.05 * r.t) / 20)
    assert all(np.all(np.isfinite(x)) for x in (r.w1, r.w2, r.w3))


def test_get_omega_rk4_classical_stage_times():
    t = 3.0 + 0.05 * np.arange(4)
    w0 = (0.01, -0.02, 0.003)
    r = ad.get_omega_rk4("classical", t=t, w_initial=w0)
    expected = _stages(3.0, list(w0), 0.05, 0.025, 0.05)
    assert [r.w1[1], r.w2[1], r.w3[1]] == pytest.approx(expected, rel=1e-12)
    p = ad.get_omega_rk4("as_printed", t=t, w_initial=w0)
    assert abs(p.w1[1] - r.w1[1]) > 1e-9  # the stage times do matter here


def test_get_omega_rk4_rejects_bad_input():
    with pytest.raises(ValueError, match="stage_times"):
        ad.get_omega_rk4("midpoint")
    with pytest.raises(ValueError, match="dt"):
        ad.get_omega_rk4(dt=-0.1)
    with pytest.raises(ValueError, match="uniform"):
        ad.get_omega_rk4(t=np.array([1.0, 1.1, 1.3]))
    with pytest.raises(ValueError, match="0"):
        ad.get_omega_rk4(t=np.array([-0.05, 0.0, 0.05]))
    with pytest.raises(ValueError, match="not both"):
        ad.get_omega_rk4(dt=0.05, t=np.array([1.0, 1.05]))


# --------------------------------------------------------------------------- MATLAB semantics
def test_times_implicit_expansion_scales_rows_or_columns():
    rng = np.random.default_rng(0)
    M = rng.normal(size=(3, 3))
    c = rng.normal(size=(3, 1))
    r = rng.normal(size=(1, 3))
    assert np.allclose(ad.times(M, c), np.diag(c[:, 0]) @ M)  # column: row i scaled by c(i)
    assert np.allclose(ad.times(M, r), M @ np.diag(r[0]))  # row: column j scaled by r(j)
    assert np.allclose(ad.times(c, r), c @ r)  # 3x1 .* 1x3 is the outer product
    assert np.allclose(ad.times(M, 2.0), 2 * M)
    assert np.allclose(ad.plus(M, c), M + np.hstack([c, c, c]))
    with pytest.raises(ad.MatlabSizeError, match="incompatible"):
        ad.times(M, np.ones((2, 1)))
    with pytest.raises(ad.MatlabSizeError, match="R2016b"):
        ad.times(M, c, implicit_expansion=False)
    with pytest.raises(ValueError, match="2-D"):
        ad.times(M, np.ones(3))


def test_mtimes_linear_index_and_assign():
    rng = np.random.default_rng(1)
    M = rng.normal(size=(3, 3))
    v = rng.normal(size=(3, 1))
    assert np.allclose(ad.mtimes(M, v), M @ v)
    with pytest.raises(ad.MatlabSizeError, match="inner"):
        ad.mtimes(v, M)
    # column-major: A(1), A(2), A(3) run down the first column; A(4) starts the second
    assert [ad.linear_index(M, k) for k in (1, 2, 3, 4)] == [M[0, 0], M[1, 0], M[2, 0], M[0, 1]]
    with pytest.raises(ad.MatlabSizeError, match="exceeds"):
        ad.linear_index(v, 4)
    B = np.zeros((6, 4))
    ad.assign(B, slice(0, 3), 1, v)
    assert np.allclose(B[0:3, 1], v[:, 0])
    ad.assign(B, slice(3, 6), slice(1, 4), 7.0)  # a scalar is spread over the block
    assert np.all(B[3:6, 1:4] == 7.0)
    with pytest.raises(ad.MatlabSizeError, match="3-by-1.*3-by-3"):
        ad.assign(B, slice(0, 3), 0, M)


def test_sym_skew_as_coded_reads_the_first_column_of_a_matrix():
    rng = np.random.default_rng(4)
    v = rng.normal(size=3)
    S = ad.sym_skew_as_coded(v.reshape(3, 1))
    a = rng.normal(size=3)
    assert np.allclose(S @ a, np.cross(v, a))
    M = rng.normal(size=(3, 3))
    assert np.allclose(ad.sym_skew_as_coded(M), ad.sym_skew_as_coded(M[:, :1]))


def test_coded_omega2_is_a_3x3_array_whose_first_column_is_row_scaled():
    phi, dphi = 0.7, 0.15
    w = np.array([[0.3], [-0.2], [0.5]])
    O2 = ad.coded_omega2(ad.coded_R21(phi), w, dphi)
    assert O2.shape == (3, 3)
    # R21.*w1b scales row i of R21 by w(i); + dphi*e3 adds dphi to every entry of row 3
    first = np.array([math.cos(phi) * 0.3, math.sin(phi) * -0.2, 0.0 + dphi])
    assert np.allclose(O2[:, 0], first)


# --------------------------------------------------------------------------- parameters
def test_parameters_values_and_names():
    p = P.model_parameters()
    J1, J2, J3, J31, J32, J33 = _printed_J()
    assert (p["J11"], p["J12"], p["J13"]) == pytest.approx((J1, J2, J3), rel=1e-14)
    assert (p["J31"], p["J32"], p["J33"]) == (J31, J32, J33)
    assert p["m1"] == 4100 and p["m3"] == pytest.approx(85.2)
    assert p["m2"] == p["J21"] == p["J22"] == p["J23"] == 0
    assert all(p[f"{c}{k}"] == 0 for c in "hd" for k in (1, 2, 3))
    assert (p["phi_rate"], p["A"], p["f"]) == (0.15, 1.414, 0.05)
    names = {str(s) for s in models.ship_crane().parameters} | {
        str(s) for s in models.simplified_ship_crane().parameters
    }
    loads = {"Fw1", "Fw2", "Fw3", "Mw1", "Mw2", "Mw3", "Mc", "Mb"}
    assert set(p) == names - loads
    kg = P.model_parameters(boom_inertia_unit="kg_m2")
    assert kg["J32"] == pytest.approx(J32 / 1000)
    corr = P.model_parameters(ship_axes="corrected")
    assert (corr["J11"], corr["J12"], corr["J13"]) == pytest.approx((J3, J1, J2))
    with pytest.raises(ValueError, match="boom_inertia_unit"):
        P.model_parameters(boom_inertia_unit="lb·ft²")
    with pytest.raises(ValueError, match="axes"):
        P.ship_inertia("sideways")


def test_parameters_record_sources_and_the_js_digit_swap():
    assert P.THESIS["J31_js"].value == 1.1763489e5
    assert abs(P.THESIS["J31_js"].value / P.THESIS["J31"].value - 1) < 1e-6
    assert P.OMEGA_AS_CODED == 2 * 3.1416 * 0.05
    assert P.OMEGA == pytest.approx(2 * math.pi * 0.05)
    assert P.THESIS["t_start"].value == 0.01
    for q in P.THESIS.values():
        assert q.unit and q.source


# --------------------------------------------------------------------------- GNU Octave cross-check
# The MATLAB of appendix D, run by Octave (whose element-wise broadcasting and assignment rules
# match MATLAB's for numeric arrays). The expressions are the printed ones, whitespace removed,
# with the transcription judgements of mfm_sym.thesis.appendix_d applied as explicit edits.
_OCTAVE = external_tools.find("octave")
needs_octave = pytest.mark.skipif(
    _OCTAVE is None, reason="GNU Octave is not installed; these tests only cross-check the MATLAB semantics"
)

_PRINTED_F1 = (
    "(1.16e-16*(1.71e42*w2*w3+6.38e41*cos(0.15*t)*sin(0.314*t)-1.1e39*w2*cos(0.15*t)^2+3.09e4"
    "3*w2*w3*cos((1.41*cos(0.314*t))/t))^2+1.07e41*w2*w3*cos(0.15*t)^2-1.53e41*cos((1.41*cos("
    "0.314*t))/t)^2*cos(0.15*t)*sin(0.314*t)-1.08e41*w2*cos((1.41*cos(0.314*t))/t)^2*cos(0.15"
    "*t)^2+1.1e39*w1*cos(0.15*t)*sin(0.15*t)+4.25e42*w3*cos(0.15*t)*sin(0.314*t)-7.22e41*w2*w"
    "3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t))^2-1.82e41*w1*w3*cos(0.15*t)*sin(0.15*t)+1.08"
    "e41*w1*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t)*sin(0.15*t)-1.02e42*w3*cos((1.41*cos(0.3"
    "14*t))/t)^2*cos(0.15*t)*sin(0.314*t)+1.44e42*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t"
    ")^3*sin((1.41*cos(0.314*t))/t)+7.22e41*w1*w3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t))*s"
    "in(0.15*t)+1.02e42*w1*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^2*sin((1.41*cos(0.314*t))/t"
    ")*sin(0.314*t)-7.22e41*w1^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^2*sin((1.41*cos(0.314"
    "*t))/t)*sin(0.15*t)+7.22e41*w2^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^2*sin((1.41*cos("
    "0.314*t))/t)*sin(0.15*t)-7.22e41*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*"
    "cos(0.314*t))/t)+1.02e42*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t"
    "))/t)*sin(0.15*t)*sin(0.314*t))/(3.7e27*cos((1.41*cos(0.314*t))/t)^2+8.75e24*cos(0.15*t)"
    "^2+2.04e26)"
)
_PRINTED_F2 = (
    "-(2.91e-15*(6.83e40*w1*w3-4.17e37*w1-2.43e40*sin(0.15*t)*sin(0.314*t)-4.12e39*w1*cos((1."
    "41*cos(0.314*t))/t)^2+4.17e37*w1*cos(0.15*t)^2-1.62e41*w3*sin(0.15*t)*sin(0.314*t)+1.08e"
    "42*w1*w3*cos((1.41*cos(0.314*t))/t)^2-4.29e39*w1*w3*cos(0.15*t)^2+5.82e39*cos((1.41*cos("
    "0.314*t))/t)^2*sin(0.15*t)*sin(0.314*t)+4.12e39*w1*cos((1.41*cos(0.314*t))/t)^2*cos(0.15"
    "*t)^2+4.17e37*w2*cos(0.15*t)*sin(0.15*t)+2.75e40*w1*w3*cos((1.41*cos(0.314*t))/t)^2*cos("
    "0.15*t)^2-2.75e40*w1^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^3*sin((1.41*cos(0.314*t))/"
    "t)+2.75e40*w2^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^3*sin((1.41*cos(0.314*t))/t)-1.29"
    "e39*w2*w3*cos(0.15*t)*sin(0.15*t)-3.88e40*w2*cos((1.41*cos(0.314*t))/t)*sin((1.41*cos(0."
    "314*t))/t)*sin(0.314*t)+2.75e40*w1^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*co"
    "s(0.314*t))/t)-2.75e40*w2^2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0.314*t"
    "))/t)+4.12e39*w2*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t)*sin(0.15*t)+3.88e40*w3*cos((1."
    "41*cos(0.314*t))/t)^2*sin(0.15*t)*sin(0.314*t)+2.75e40*w2*w3*cos((1.41*cos(0.314*t))/t)^"
    "2*cos(0.15*t)*sin(0.15*t)+3.88e40*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)^2*sin((1.41*"
    "cos(0.314*t))/t)*sin(0.314*t)+2.75e40*w1*w2*cos((1.41*cos(0.314*t))/t)*sin((1.41*cos(0.3"
    "14*t))/t)*sin(0.15*t)-3.88e40*w1*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)*sin((1.41*cos(0."
    "314*t))/t)*sin(0.15*t)*sin(0.314*t)-5.49e40*w1*w2*cos((1.41*cos(0.314*t))/t)*cos(0.15*t)"
    "^2*sin((1.41*cos(0.314*t))/t)*sin(0.15*t))/(3.7e27*cos((1.41*cos(0.314*t))/t)^2+8.75e24*"
    "cos(0.15*t)^2+2.04e26)"
)

_JUDGEMENTS = {
    "f1": [
        ("3.09e43*w2*w3*cos((1.41*cos(0.314*t))/t))^2", "3.09e43*w2*w3*cos((1.41*cos(0.314*t))/t)^2"),
        ("7.22e41*w2*w3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t))^2",
         "7.22e41*w2*w3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t)^2"),
        ("7.22e41*w1*w3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t))*sin(0.15*t)",
         "7.22e41*w1*w3*cos((1.41*cos(0.314*t))/t)^2*cos(0.15*t)*sin(0.15*t)"),
        ("*sin(0.314*t))/(3.7e27", "*sin(0.314*t)))/(3.7e27"),
    ],
    "f2": [("*sin(0.15*t))/(3.7e27", "*sin(0.15*t)))/(3.7e27")],
}


def _read(which: str) -> str:
    text = _PRINTED_F1 if which == "f1" else _PRINTED_F2
    for printed, read in _JUDGEMENTS[which]:
        assert text.count(printed) == 1, printed
        text = text.replace(printed, read)
    return text


def _octave(tmp_path, files: dict[str, str], script: str) -> str:
    for name, body in files.items():
        (tmp_path / name).write_text(body)
    (tmp_path / "check_appendix_d.m").write_text(script)
    run = external_tools.run("octave", ["check_appendix_d.m"], cwd=tmp_path, timeout=120)
    assert run.returncode == 0 and not run.stderr, run.stderr
    return run.stdout


def _function_file(name: str, expr: str) -> str:
    return f"function r = {name}(t,w1,w2,w3)\n  r = {expr};\nend\n"


@needs_octave
def test_octave_the_printed_f1_does_not_parse_and_the_reading_does(tmp_path):
    script = (
        "try\n  f1raw(1, 0, 0, 0); disp('parsed');\ncatch err\n  disp('parse error');\nend\n"
        "printf('%.17g\\n', f1(1.5, 0.02, 0.03, -0.01));\n"
    )
    out = _octave(tmp_path, {"f1raw.m": _function_file("f1raw", _PRINTED_F1), "f1.m": _function_file("f1", _read("f1"))},
                  script).split("\n")
    assert out[0] == "parse error"
    assert float(out[1]) == pytest.approx(ad.f1(1.5, 0.02, 0.03, -0.01), rel=1e-13)


@needs_octave
def test_octave_f1_f2_and_the_rk4_loop_match(tmp_path):
    rng = np.random.default_rng(9)
    pts = [(float(rng.uniform(0.01, 150)), *(float(x) for x in rng.normal(size=3) * 0.1)) for _ in range(12)]
    rows = ";".join(" ".join(repr(v) for v in p) for p in pts)
    f3 = "function r = f3(t,w1,w2,w3)\n  r = -0.658*w1*w2;\nend\n"
    script = f"""
pts = [{rows}];
for k = 1:rows(pts)
  p = pts(k,:);
  printf('%.17g %.17g %.17g\\n', f1(p(1),p(2),p(3),p(4)), f2(p(1),p(2),p(3),p(4)), f3(p(1),p(2),p(3),p(4)));
end
dt = 0.05;
t = 0.01:dt:150;
printf('%d %.17g\\n', numel(t), t(end));
n = 40;
w1 = zeros(1,n); w2 = zeros(1,n); w3 = zeros(1,n);
for i = 2:n
  K1 = f1( t(i-1), w1(i-1), w2(i-1), w3(i-1))*dt;
  L1 = f2( t(i-1), w1(i-1), w2(i-1), w3(i-1))*dt;
  M1 = f3( t(i-1), w1(i-1), w2(i-1), w3(i-1))*dt;
  K2 = f1( t(i-1), (w1(i-1) + K1/2) ,(w2(i-1)+ L1/2), (w3(i-1)+ M1/2))*dt;
  L2 = f2( t(i-1), (w1(i-1) + K1/2) ,(w2(i-1)+ L1/2), (w3(i-1)+ M1/2))*dt;
  M2 = f3( t(i-1), (w1(i-1) + K1/2) ,(w2(i-1)+ L1/2), (w3(i-1)+ M1/2))*dt;
  K3 = f1( t(i-1), (w1(i-1) + K2/2) ,(w2(i-1)+ L2/2), (w3(i-1)+ M2/2))*dt;
  L3 = f2( t(i-1), (w1(i-1) + K2/2) ,(w2(i-1)+ L2/2), (w3(i-1)+ M2/2))*dt;
  M3 = f3( t(i-1), (w1(i-1) + K2/2) ,(w2(i-1)+ L2/2), (w3(i-1)+ M2/2))*dt;
  K4 = f1( t(i-1), (w1(i-1) + K3) ,(w2(i-1)+ L3), (w3(i-1)+ M3))*dt;
  L4 = f2( t(i-1), (w1(i-1) + K3) ,(w2(i-1)+ L3), (w3(i-1)+ M3))*dt;
  M4 = f3( t(i-1), (w1(i-1) + K3) ,(w2(i-1)+ L3), (w3(i-1)+ M3))*dt;
  w1(i) = w1(i-1) + (K1 + 2*K2 + 2*K3 + K4)/6;
  w2(i) = w2(i-1) + (L1 + 2*L2 + 2*L3 + L4)/6;
  w3(i) = w3(i-1) + (M1 + 2*M2 + 2*M3 + M4)/6;
end
printf('%.17g %.17g %.17g\\n', [w1; w2; w3]);
"""
    files = {"f1.m": _function_file("f1", _read("f1")), "f2.m": _function_file("f2", _read("f2")), "f3.m": f3}
    lines = _octave(tmp_path, files, script).strip().split("\n")
    for p, line in zip(pts, lines[:12]):
        o1, o2, o3 = (float(x) for x in line.split())
        assert o1 == pytest.approx(ad.f1(*p), rel=1e-12, abs=1e-300)
        assert o2 == pytest.approx(ad.f2(*p), rel=1e-12, abs=1e-300)
        assert o3 == pytest.approx(ad.f3(*p), rel=1e-12, abs=1e-300)
    count, last = lines[12].split()
    ours = ad.time_vector()
    assert int(count) == ours.size and float(last) == pytest.approx(ours[-1], rel=1e-15)
    r = ad.get_omega_rk4()
    octave_w = np.array([[float(x) for x in line.split()] for line in lines[13:]])
    assert octave_w.shape == (40, 3)
    assert np.allclose(octave_w, np.column_stack([r.w1[:40], r.w2[:40], r.w3[:40]]), rtol=1e-11, atol=1e-16)


@needs_octave
def test_octave_elementwise_statements_of_crane_on_ship(tmp_path):
    """O2, O3, B(13:15,4:6) and the failing assignments, run by Octave and by appendix_d."""
    phi, zeta, dphi, dzeta = 0.7, -0.4, 0.15, 0.9
    w = np.array([[0.3], [-0.2], [0.5]])
    h = np.array([[0.1], [0.2], [1.3]])
    d = np.array([[0.4], [2.2], [1.7]])
    R1 = lnum.exp_so3([0.2, -0.3, 0.5])

    def mat(a):
        return "[" + ";".join(" ".join(repr(float(x)) for x in row) for row in np.atleast_2d(a)) + "]"

    script = f"""
phi = {phi!r}; zeta = {zeta!r}; dphi = {dphi!r}; dzeta = {dzeta!r};
w1b = {mat(w)}; h2_1 = {mat(h)}; d3_2 = {mat(d)}; R1 = {mat(R1)};
e2 = [0;1;0]; e3 = [0;0;1];
R21 = zeros(3); R21(1,1) = cos(phi); R21(1,2) = -sin(phi); R21(2,1) = sin(phi); R21(2,2) = cos(phi); R21(3,3) = 1;
R32 = zeros(3); R32(1,1) = cos(zeta); R32(1,3) = sin(zeta); R32(2,2) = 1; R32(3,1) = -sin(zeta); R32(3,3) = cos(zeta);
R31 = R21*R32;
s21Skew = symSkew(h2_1); s32Skew = symSkew(d3_2);
O2 = R21.*w1b+dphi*e3;
O3 = R31.*w1b+R32.*dphi*e3+dzeta*e2;
B = zeros(18, 8);
B(13:15, 4:6) = R1*R31*s32Skew.*R31.' + R1*R21*s21Skew.*R21.' + R1*s21Skew.';
printf('%.17g ', O2); printf('\\n'); printf('%.17g ', O3); printf('\\n');
printf('%.17g ', B(13:15, 4:6)); printf('\\n'); printf('%.17g ', symSkew(O3)); printf('\\n');
try
  B(16:18, 7) = R32.*e3; disp('assigned');
catch err
  disp('size error');
end
try
  B(13:15, 8) = R1*R31*s32Skew.*e2; disp('assigned');
catch err
  disp('size error');
end
"""
    sym_skew = (
        "function Mat = symSkew(vec)\n  Mat = zeros(3);\n  Mat(1,2) = -vec(3);\n  Mat(1,3) = vec(2);\n"
        "  Mat(2,3) = -vec(1);\n  Mat(2,1) = -Mat(1,2);\n  Mat(3,1) = -Mat(1,3);\n  Mat(3,2) = -Mat(2,3);\nend\n"
    )
    out = _octave(tmp_path, {"symSkew.m": sym_skew}, script).strip().split("\n")

    def col_major(line):
        return np.array([float(x) for x in line.split()]).reshape(3, 3, order="F")

    R21, R32 = ad.coded_R21(phi), ad.coded_R32(zeta)
    R31 = R21 @ R32
    assert np.allclose(col_major(out[0]), ad.coded_omega2(R21, w, dphi), rtol=1e-14)
    O3 = ad.coded_omega3(R31, R32, w, dphi, dzeta)
    assert np.allclose(col_major(out[1]), O3, rtol=1e-14)
    b = ad.coded_B_13_15_cols_4_6(R1, R21, R31, ad.sym_skew_as_coded(h), ad.sym_skew_as_coded(d))
    assert np.allclose(col_major(out[2]), b, rtol=1e-13, atol=1e-15)
    assert np.allclose(col_major(out[3]), ad.sym_skew_as_coded(O3), rtol=1e-14)
    assert out[4:6] == ["size error", "size error"]
    with pytest.raises(ad.MatlabSizeError):
        ad.assign(np.zeros((18, 8)), slice(15, 18), 6, ad.coded_B_16_18_col_7(R32))
