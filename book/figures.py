"""Figures of the book drawn from a model's own numbers (matplotlib).

:func:`ship_crane_geometry` draws the ship, the crane tower and the boom of
``mfm_sym.models.ship_crane()`` in a side view and a top view. Every position and every body
axis in it is the model's frame connection matrix E^(α) (thesis Eq. 9, 21, 27) evaluated at the
given parameters and joint angles, with the ship upright at the origin; only the hull's outline
(length, beam, depth, draft) comes from outside the model.
"""

from __future__ import annotations

import re
from typing import Mapping

import numpy as np
import sympy as sp

__all__ = ["frames_at", "ship_crane_geometry"]

_ROTATION_ENTRY = re.compile(r"^R\d+_(\d)(\d)$")


def frames_at(dm, parameters: Mapping[str, float], angles: Mapping[str, float]) -> dict[str, np.ndarray]:
    """{body name: 4×4 E^(α)} of a derived model, the free base upright at the origin.

    Configuration symbols named like rotation entries (``R1_11``) take the identity, those in
    ``angles`` their value, every other configuration symbol 0; parameters are taken by name.
    """
    values = {}
    for q in dm.model.coordinates:
        entry = _ROTATION_ENTRY.match(q.name)
        values[q] = float(entry.group(1) == entry.group(2)) if entry else float(angles.get(q.name, 0.0))
    frames = {}
    for bk in dm.kinematics.bodies:
        E = bk.E
        subs = {**values, **{s: parameters[s.name] for s in E.free_symbols if s.name in parameters}}
        E_num = np.array(E.xreplace(subs).evalf(), dtype=float)
        if E_num.shape != (4, 4):
            raise ValueError(f"frames_at: body {bk.body.name!r} is not a body in space (E is {E_num.shape})")
        frames[bk.body.name] = E_num
    return frames


def _arrow(ax, tail, head, color, label=None, offset=(4, 4), lw=1.6):
    ax.annotate("", xy=head, xytext=tail,
                arrowprops=dict(arrowstyle="-|>", color=color, lw=lw, shrinkA=0, shrinkB=0))
    if label:
        mid = np.asarray(tail) + 0.55 * (np.asarray(head) - np.asarray(tail))
        ax.annotate(label, mid, textcoords="offset points", xytext=offset, color=color, fontsize=10)


def _frame(ax, E, name, axes_shown, color, length):
    """The body axes ``axes_shown`` (indices 0-2) of E, projected on the plot's two coordinates."""
    i, j = ax._mfm_plane
    origin = E[:3, 3]
    ax.plot(origin[i], origin[j], "o", color=color, ms=4, zorder=5)
    for k in axes_shown:
        head = origin + length * E[:3, k]
        _arrow(ax, origin[[i, j]], head[[i, j]], color, lw=1.3)
        ax.annotate(rf"$\mathbf{{e}}^{{{name}}}_{k + 1}$", head[[i, j]], textcoords="offset points",
                    xytext=(3, 3), color=color, fontsize=9)


def ship_crane_geometry(dm, parameters: Mapping[str, float], *, phi_side: float = 0.0,
                        xi_side: float = -np.radians(20), phi_top: float = np.radians(60),
                        hull: tuple[float, float, float] = (85.0, 22.0, 10.0), draft: float | None = None,
                        boom_length: float | None = None):
    """Side view (x1–x3, at ``phi_side``, ``xi_side``) and top view (x1–x2, at ``phi_top``) of
    ``models.ship_crane()``, labelled with h = s^(2/1), d = s^(3/2), φ, ξ and the body frames.

    When the boom's E^(3) has an offset ``c1``–``c3`` (``ship_crane(boom_cm_offset=True)``,
    ``ship_crane_at_sea()``: appendix F's geometry) d ends at the boom's hinge and c goes on to
    its centre of mass. ``hull`` is (length, beam, depth) with the ship's centre of mass at
    mid-depth, ``draft`` the waterline above the keel, ``boom_length`` the length drawn for the
    boom, centred on its centre of mass. Returns the figure.
    """
    import matplotlib.pyplot as plt

    L, B, D = hull
    fig, (side, top) = plt.subplots(2, 1, figsize=(8, 7.6), layout="constrained")
    side._mfm_plane, top._mfm_plane = (0, 2), (0, 1)
    colors = {"ship": "C0", "crane": "C2", "boom": "C3"}
    names = {"ship": "(1)", "crane": "(2)", "boom": "(3)"}

    # ---- side view
    F = frames_at(dm, parameters, {"phi": phi_side, "xi": xi_side})
    side.add_patch(plt.Rectangle((-L / 2, -D / 2), L, D, fc="0.92", ec="0.4", lw=1))
    if draft is not None:
        side.axhline(draft - D / 2, color="C9", lw=1, ls="--")
        side.annotate("waterline", (L / 2, draft - D / 2), textcoords="offset points", xytext=(-58, -12),
                      color="C9", fontsize=8)
    ship_x, crane_x, boom_x = (F[n][:3, 3] for n in ("ship", "crane", "boom"))
    boom_symbols = {sym.name for sym in dm.kinematics["boom"].E.free_symbols}
    offset = {"c1", "c2", "c3"} <= boom_symbols          # appendix F's geometry: hinge, then c
    d_vec = np.array([float(parameters[f"d{k}"]) for k in (1, 2, 3)])
    hinge = crane_x + F["crane"][:3, :3] @ d_vec if offset else boom_x
    side.plot([crane_x[0]] * 2, [D / 2, hinge[2]], color="0.35", lw=4, solid_capstyle="butt", zorder=1)
    if boom_length:
        ends = [boom_x + s * boom_length / 2 * F["boom"][:3, 0] for s in (-1, 1)]
        side.plot([e[0] for e in ends], [e[2] for e in ends], color="0.55", lw=5, zorder=1,
                  solid_capstyle="round")
    _arrow(side, ship_x[[0, 2]], crane_x[[0, 2]], "k", r"$h = s^{(2/1)}$", offset=(-62, -2))
    if offset:
        _arrow(side, crane_x[[0, 2]], hinge[[0, 2]], "k", r"$d$", offset=(-16, 0))
        _arrow(side, hinge[[0, 2]], boom_x[[0, 2]], "k", r"$c$", offset=(-4, 10))
    else:
        _arrow(side, crane_x[[0, 2]], boom_x[[0, 2]], "k", r"$d = s^{(3/2)}$", offset=(-30, 14))
    for name, shown in (("ship", (0, 2)), ("crane", (0, 2)), ("boom", (0, 2))):
        _frame(side, F[name], names[name], shown, colors[name], 6.0)
    arc = np.linspace(0, -xi_side, 30)
    r = 9.0
    side.plot(hinge[0] + r * np.cos(arc), hinge[2] + r * np.sin(arc), color=colors["boom"], lw=1)
    side.annotate(r"$\xi$", (hinge[0] + r * np.cos(arc[15]), hinge[2] + r * np.sin(arc[15])),
                  textcoords="offset points", xytext=(5, 0), color=colors["boom"], fontsize=11)
    side.set_title(rf"side: $\varphi = {np.degrees(phi_side):.0f}°$, $\xi = {np.degrees(xi_side):.0f}°$",
                   fontsize=10)
    side.set_xlabel(r"$x_1$ (towards the bow) [m]")
    side.set_ylabel(r"$x_3$ (up) [m]")

    side_top = max(hinge[2], boom_x[2] + (boom_length or 0) / 2 * abs(F["boom"][2, 0]))

    # ---- top view
    F = frames_at(dm, parameters, {"phi": phi_top, "xi": 0.0})
    top.add_patch(plt.Rectangle((-L / 2, -B / 2), L, B, fc="0.92", ec="0.4", lw=1))
    crane_x, boom_x = F["crane"][:3, 3], F["boom"][:3, 3]
    top.plot(*crane_x[:2], "s", color="0.35", ms=7)
    if boom_length:
        ends = [boom_x + s * boom_length / 2 * F["boom"][:3, 0] for s in (-1, 1)]
        top.plot([e[0] for e in ends], [e[1] for e in ends], color="0.55", lw=5, solid_capstyle="round")
    _arrow(top, crane_x[:2], boom_x[:2], "k", r"$d + c$" if offset else r"$d$", offset=(8, -10))
    for name, shown in (("ship", (0, 1)), ("crane", (0, 1))):
        _frame(top, F[name], names[name], shown, colors[name], 16.0 if name == "ship" else 7.0)
    arc = np.linspace(0, phi_top, 30)
    r = 11.0
    top.plot(crane_x[0] + r * np.cos(arc), crane_x[1] + r * np.sin(arc), color=colors["crane"], lw=1)
    top.annotate(r"$\varphi$", (crane_x[0] + r * np.cos(arc[15]), crane_x[1] + r * np.sin(arc[15])),
                 textcoords="offset points", xytext=(4, 2), color=colors["crane"], fontsize=11)
    top.set_title(rf"top: $\varphi = {np.degrees(phi_top):.0f}°$", fontsize=10)
    top.set_xlabel(r"$x_1$ (towards the bow) [m]")
    top.set_ylabel(r"$x_2$ (to port) [m]")
    for ax in (side, top):
        ax.set_aspect("equal")
        ax.grid(alpha=0.25)
    side.set_xlim(-L / 2 - 3, L / 2 + 3)
    side.set_ylim(-D / 2 - 3, side_top + 8)
    top.set_xlim(-L / 2 - 3, L / 2 + 3)
    top.set_ylim(-B / 2 - 3, B / 2 + 14)
    return fig
