"""The Derivation object: ordered steps, thesis notation, LaTeX/Markdown/.tex output; inverse dynamics."""

import shutil
import subprocess

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from mfm_sym import derive, models, t
from mfm_sym.lie.symbolic import tilde


def test_steps_follow_the_thesis_order():
    dm = derive(models.ship_crane())
    eqs = [s.eq for s in dm.derivation.steps]
    assert eqs[0] == "6" and "31" in eqs and "32" in eqs and "46" in eqs and "49" in eqs and "54" in eqs
    assert eqs.index("31") < eqs.index("32") < eqs.index("40") < eqs.index("46") < eqs.index("57") < eqs.index("61")
    result = dm.derivation.find("Restricted variation, result").obj
    assert result == tilde(sp.Matrix(sp.symbols("omega_1:4", real=True)))


def test_latex_uses_thesis_notation():
    dm = derive(models.ship_crane())
    tex = "\n".join(s.latex for s in dm.derivation.steps[:12])
    for piece in ("R^{(1)}_{11}", "\\omega^{(1)}_{1}", "\\dot{x}^{(1)}_{1}", "\\dot{\\phi}", "E^{(2/1)}",
                  "\\Omega^{(2)}", "\\left\\{\\begin{matrix}"):
        assert piece in tex, piece
    md = dm.derivation.find("The B matrix").to_markdown()
    assert md.startswith("### The B matrix (Eq. 32)") and "$$" in md and "I_{3}" in md


def test_jupyter_reprs():
    d = derive(models.planar_pendulum()).derivation
    assert d._repr_markdown_().startswith("## Derivation")
    assert "$$" in d.steps[0]._repr_markdown_()


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed (Debian texlive-latex-base)")
@pytest.mark.parametrize("name", ["double_pendulum", "simplified_ship_crane"])
def test_tex_document_compiles(name, tmp_path):
    tex = derive(models.ready_model(name)).derivation.to_tex_document()
    (tmp_path / "d.tex").write_text(tex)
    res = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "d.tex"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout[-3000:]
    assert (tmp_path / "d.pdf").stat().st_size > 10_000


def test_inverse_dynamics_drives_the_free_model_along_the_prescribed_motion():
    """Torques from the prescribed double pendulum, applied to the two-link arm, reproduce the motion."""
    a1, a2, w1, w2 = 0.7, 0.4, 1.3, 2.1
    q1, q2 = a1 * sp.sin(w1 * t), 0.3 + a2 * sp.cos(w2 * t)
    pres = models.double_pendulum()
    pres.prescribe("theta1", angle=q1)
    pres.prescribe("theta2", angle=q2)
    inv = derive(pres)
    p = dict(m1=1.3, m2=0.8, J1=0.05, J2=0.03, l1=0.4, L1=0.9, l2=0.35, g=9.81)
    assert inv.coordinates == [] and inv.speeds == []

    def torque(k):
        return lambda tt: inv.joint_forces(tt, [], [], p)[f"theta{k}"]

    arm = derive(models.two_link_arm())
    pa = {**p, "tau1": torque(1), "tau2": torque(2)}
    f = [sp.lambdify(t, e) for e in (q1, q2, q1.diff(t), q2.diff(t))]
    y0 = [f[0](0.0), f[1](0.0), f[2](0.0), f[3](0.0)]
    sol = solve_ivp(lambda tt, y: arm.rhs(tt, y, pa), (0, 2.0), y0, rtol=1e-11, atol=1e-12, dense_output=True)
    for tt in np.linspace(0, 2.0, 9):
        assert np.allclose(sol.sol(tt), [fi(tt) for fi in f], atol=1e-7)
