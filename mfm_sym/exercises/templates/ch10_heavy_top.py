"""Chapter 10, the heavy top: M*, the gravity moment F* written with the entries of R (no Euler
angles), the velocity term and the energy, for a centre of mass on a random body axis."""

from __future__ import annotations

import sympy as sp

from ...derivation import derive
from ...model import Model, Spherical
from ..bank import Draw, Part, Spec, info, rotation_entries, symbol, template
from ._shared import rotation_free, vec


def heavy_top(axis: int) -> Model:
    m = Model("heavy_top", dim=3)
    offset = [0, 0, 0]
    offset[axis - 1] = symbol("l")
    moments = ["A", "A", "A"]
    moments[axis - 1] = "C"
    m.add_body("top", mass="m", inertia=tuple(moments), joint=Spherical(), cm_offset=tuple(offset))
    m.set_gravity("g")
    return m


def _setting(axis: int) -> str:
    off = ["0", "0", "0"]
    off[axis - 1] = "l"
    moments = ["A", "A", "A"]
    moments[axis - 1] = "C"
    return ("A symmetric top turns about its fixed tip $O$ at the inertial origin (a spherical joint). Its symmetry axis is "
            f"its own $\\mathbf{{e}}_{axis}$: the centre of mass is at $({', '.join(off)})^T$ from $O$ in body components, "
            f"and the inertia about the centre of mass is $\\mathrm{{diag}}({', '.join(moments)})$. Mass $m$, gravity $g$ "
            "along $-\\mathbf{e}^I_3$. The orientation is $R$ (entries $R_{ij}$, with $\\dot R = R\\tilde\\omega$) and "
            "$\\{\\dot q\\} = \\omega$ in body components.")


def _symbols(rotation: bool, speeds: bool) -> list:
    out = []
    if rotation:
        out += rotation_entries("R1_")
    if speeds:
        out += [info(f"omega1_{k}", f"ω_{k}", aliases=(f"omega_{k}", f"omega{k}")) for k in (1, 2, 3)]
    out += [info("m", "the mass", True), info("l", "the distance l", True), info("A", "A", True), info("C", "C", True),
            info("g", "gravity", True)]
    return out


def _axis(d: Draw) -> int:
    return d.choice([1, 2, 3])


@template("ch10.top.M_star", "The reduced mass matrix of a heavy top", "M* of a heavy top about its tip")
def top_M_star(d: Draw) -> Spec:
    axis = _axis(d)
    dm = derive(heavy_top(axis))
    syms = [s for s in _symbols(False, False) if s.name != "g"]
    return Spec(_setting(axis), [Part("M_star", sp.ImmutableMatrix(sp.expand(rotation_free(dm.M_star, dm.model.bodies[0].R))), "$[M^*]$ (3×3)", "spd")], syms, {"axis": axis})


@template("ch10.top.F_star", "The gravity moment on a heavy top", "F* = BᵀQ in terms of the entries of R")
def top_F_star(d: Draw) -> Spec:
    axis = _axis(d)
    dm = derive(heavy_top(axis))
    syms = [s for s in _symbols(True, False) if s.name not in ("A", "C")]
    return Spec(_setting(axis), [Part("F_star", sp.ImmutableMatrix(sp.expand(dm.F_star)),
                                      "$\\{F^*\\} = [B]^T\\{Q\\}$ (3×1), using the entries of $R$")], syms, {"axis": axis})


@template("ch10.top.velocity_term", "The velocity term of a heavy top", "N*q̇ of a heavy top (Eq. 61)")
def top_velocity_term(d: Draw) -> Spec:
    axis = _axis(d)
    dm = derive(heavy_top(axis))
    syms = [s for s in _symbols(False, True) if s.name != "g"]
    return Spec(_setting(axis), [Part("N_star_qdot", sp.ImmutableMatrix(sp.expand(rotation_free(dm.N_star_qdot, dm.model.bodies[0].R))),
                                      "$[N^*]\\{\\dot q\\}$ (3×1)")], syms, {"axis": axis})


@template("ch10.top.energy", "The energy of a heavy top", "K + U with U from the entries of R (Eq. 38, 41)")
def top_energy(d: Draw) -> Spec:
    axis = _axis(d)
    dm = derive(heavy_top(axis))
    K = rotation_free(dm.kinetics.kinetic_energy, dm.model.bodies[0].R)
    E = sp.expand(K + dm.kinetics.potential_energy)
    return Spec(_setting(axis) + " Take $U = 0$ at the height of $O$, and write $U$ with the entries of $R$ it "
                "naturally contains (the checker treats the $R_{ij}$ as independent numbers).",
                [Part("energy", E, "the total energy $K + U$")], _symbols(True, True), {"axis": axis})
