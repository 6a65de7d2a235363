"""The Derivation object: ordered steps, thesis notation, LaTeX/Markdown/.tex output; inverse dynamics."""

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


# ------------------------------------------------------------------------ readable display
from mfm_sym import printing  # noqa: E402


def _numeric_values(exprs, rng):
    """Random values for every symbol (and the time t) of ``exprs``."""
    symbols = set()
    for e in exprs:
        symbols |= sp.sympify(e).free_symbols
    return {s: rng.uniform(0.3, 1.7) for s in symbols}


def _close(a, b, values) -> bool:
    a = np.array(sp.Matrix([a]).subs(values).evalf(), dtype=float) if not isinstance(a, sp.MatrixBase) \
        else np.array(a.subs(values).evalf(), dtype=float)
    b = np.array(sp.Matrix([b]).subs(values).evalf(), dtype=float) if not isinstance(b, sp.MatrixBase) \
        else np.array(b.subs(values).evalf(), dtype=float)
    return np.allclose(a, b, rtol=1e-10, atol=1e-10)


@pytest.mark.parametrize("name", ["double_pendulum", "heavy_top", "rigid_body"])
def test_every_step_shown_simplified_equals_the_raw_result(name):
    rng = np.random.default_rng(5)
    dm = derive(getattr(models, name)())
    for step in dm.derivation.steps:
        raw, shown = step.obj, step.shown
        if not isinstance(raw, (sp.Expr, sp.MatrixBase)) or isinstance(raw, sp.Symbol) \
                or sp.Matrix([raw]).atoms(sp.MatrixExpr):
            continue
        for _ in range(2):
            values = _numeric_values([raw, shown] if not isinstance(raw, sp.MatrixBase) else [*raw, *shown], rng)
            assert _close(raw, shown, values), (name, step.title)


def test_double_pendulum_velocity_term_reads_like_the_textbook():
    """N* q̇ of the double pendulum, against the closed form of Lagrange's equations."""
    dm = derive(models.double_pendulum())
    L1, l2, m2, th2, w1, w2 = (sp.Symbol(n, real=True) for n in ("L1", "l2", "m2", "theta2", "theta1_dot", "theta2_dot"))
    shown = dm.derivation.find("Velocity term").shown
    assert sp.simplify(shown - sp.Matrix([-L1 * l2 * m2 * w2 * (2 * w1 + w2) * sp.sin(th2),
                                          L1 * l2 * m2 * w1 ** 2 * sp.sin(th2)])) == sp.zeros(2, 1)
    assert all(sp.count_ops(e) <= 12 for e in shown)
    assert "\\dot{\\theta}_{2} \\left(2 \\dot{\\theta}_{1} + \\dot{\\theta}_{2}\\right)" in dm.derivation.find("Velocity term").latex


@pytest.mark.parametrize("name", ["double_pendulum", "ship_crane"])
def test_equations_of_motion_step_writes_out_the_model_rows(name):
    rng = np.random.default_rng(7)
    dm = derive(getattr(models, name)())
    rows = dm.equations_of_motion()
    qdd = [sp.Symbol(u.name[:-4] + "_ddot", real=True) if u.name.endswith("_dot") else None for u in dm.model.speeds]
    assert len(rows) == len(dm.model.speeds)
    step = dm.derivation.find("Equations of motion")
    text = step.latex
    if name == "double_pendulum":
        for i, (inertia, nq, f) in enumerate(rows):
            lhs = sum(m * a for m, a in inertia) + nq
            full = sum(dm.M_star[i, j] * qdd[j] for j in range(2)) + dm.N_star_qdot[i]
            values = _numeric_values([lhs, full, f, dm.F_star[i]], rng)
            assert _close(lhs, full, values) and _close(f, dm.F_star[i], values)
        assert "\\ddot{\\theta}_{1}" in text and "\\sin{\\left(\\theta_{1} + \\theta_{2} \\right)}" in text
    else:
        assert "\\dot{\\omega}^{(1)}_{1}" in text and "\\ddot{\\xi}" in text and "M^*_{14}" in text
    assert "[M^{*}]\\{\\ddot{q}\\}" not in text          # not only the template


def test_display_blocks_zero_difference_reads_zero_check():
    assert printing.display_blocks(r"\{Q\} - \{Q\}_{\text{Eq. 54}}", sp.zeros(18, 1)) == [
        r"\{Q\} - \{Q\}_{\text{Eq. 54}} = 0\;\checkmark"]
    assert printing.display_blocks("x", sp.zeros(2, 1)) == ["x = 0"]


def test_display_blocks_of_long_results_are_short_lines_and_name_repeats_faithfully():
    dm = derive(models.ship_crane())
    for lhs, expr in (("M^*_{77}", dm.M_star[6, 6]), (r"\{F^*\}", dm.F_star), ("[M^*]", dm.M_star)):
        blocks = printing.display_blocks(lhs, expr, dm.names)
        for block in blocks:
            assert len(block) <= printing.BLOCK_CHARS + 600          # under MathJax's 5 kB input limit
            rows = block.removeprefix("\\begin{aligned}").removesuffix("\\end{aligned}").split(" \\\\ ")
            assert all(printing.tex_width(r) <= printing.COLUMN_EM + 2 for r in rows), lhs
    reduced, named = printing._named_repeats(dm.M_star)
    assert named, "the ship-crane M* repeats sub-expressions"
    back = reduced
    for sym, value in reversed(named):
        back = back.xreplace({sym: value})
    assert (back - dm.M_star).applyfunc(sp.expand) == sp.zeros(8, 8)


@pytest.mark.parametrize("name, tex", [
    ("theta_dot", "\\dot{\\theta}"), ("theta1_dot", "\\dot{\\theta}_{1}"), ("xi_ddot", "\\ddot{\\xi}"),
    ("x1_2", "x^{(1)}_{2}"), ("xdot1_2", "\\dot{x}^{(1)}_{2}"), ("R1_23", "R^{(1)}_{23}"),
    ("omega1_3", "\\omega^{(1)}_{3}"), ("m1", "m^{(1)}"), ("Fw1", "F^{(w)}_{1}"), ("Mw3", "M^{(w)}_{3}"),
    ("Mc", "M_{c}"), ("GMt", "GM_{t}"), ("hs", "h_{s}"), ("J11", "J_{11}"), ("l1", "l_{1}")])
def test_symbol_names_print_in_the_thesis_notation(name, tex):
    assert printing.symbol_latex(name) == tex
    assert printing.latex(sp.Symbol(name, real=True)) == tex


def test_exercise_prompts_use_the_thesis_notation():
    """The bank's prompts print symbols through mfm_sym.printing: no θ_dot, Mc or x_11 in their math."""
    import re

    from mfm_sym.exercises.bank import exercise, list_exercises

    leaks = {}
    for eid in list_exercises():
        text = re.sub(r"`[^`]*`", "", exercise(eid, 0).prompt)       # names in code are the names to type
        found = re.findall(r"[A-Za-z]+_\{d+ot\}|\bMc\b|\bFw_|x_\{\d\d\}", text)
        if found:
            leaks[eid] = found
    assert leaks == {}, leaks
