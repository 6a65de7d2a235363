"""Exact Jacobians in tangent coordinates and static equilibria (mfm_sym.linearization).

References: central differences of the *compiled* rhs in the same exponential coordinates
(R = R̄ exp(δθ̃), δθ̇ = J_r(δθ)⁻¹ ω written out here from the closed form), and for the
equilibrium of the ship afloat the moment balances of its weights, restoring and motor torques
written by hand from the model's definition.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from compiled_models import CACHE, compiled, derived, needs_compiler
from mfm_sym import derive, models
from mfm_sym.linearization import EquilibriumError
from mfm_sym.model import ModelError

pytestmark = needs_compiler


def _skew(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def _exp(w):
    th = np.linalg.norm(w)
    K = _skew(w)
    return np.eye(3) + math.sin(th) / th * K + (1 - math.cos(th)) / th**2 * K @ K if th > 0 else np.eye(3)


def _jr_inverse(th):
    """Inverse right Jacobian of SO(3): θ̇ = J_r(θ)⁻¹ ω for R = R̄ exp(θ̃), Ṙ = R ω̃."""
    a = np.linalg.norm(th)
    K = _skew(th)
    if a < 1e-12:
        return np.eye(3) + 0.5 * K
    return np.eye(3) + 0.5 * K + (1 / a**2 - (1 + math.cos(a)) / (2 * a * math.sin(a))) * K @ K


@lru_cache(maxsize=None)
def _derived(name: str):
    if name in ("ship_crane", "heavy_top", "two_link_arm", "ship_crane_at_sea", "planar_free_arm", "top_with_rail"):  # shared with other test modules
        return derived(name), compiled(name)
    if name == "at_sea_actuated":  # the one derivation the roll-mode functions share
        from mfm_sym.thesis.roll_mode import derived_actuated_at_sea

        dm = derived_actuated_at_sea()
    return dm, dm.compile(cache_dir=CACHE)


def _rotation_blocks(dm):
    return dm.linear.layout.rotations


def _chart_field(dm, cm, t, q0, u0, p, names, rot):
    """ẏ in tangent coordinates at q0 ⊕ δq, u0 + δu (the compiled rhs, mapped by hand)."""
    lay = dm.linear.layout
    nt = lay.nt

    def field(dy, w):
        pp = {**p, **dict(zip(dm.inputs, w))}
        q = np.array(q0, dtype=float)
        for k, i in lay.plain:
            q[i] += dy[k]
        thetas = {}
        for rb in rot:
            th = dy[rb.t_offset:rb.t_offset + 3]
            R = q0[rb.q_offset:rb.q_offset + 9].reshape(3, 3) @ _exp(th)
            q[rb.q_offset:rb.q_offset + 9] = R.reshape(9)
            thetas[rb] = th
        u = u0 + dy[nt:]
        y_dot = cm.rhs(t, np.concatenate([q, u]), pp)
        out = np.zeros(nt + len(u0))
        for k, i in lay.plain:
            out[k] = y_dot[i]
        for rb in rot:
            out[rb.t_offset:rb.t_offset + 3] = _jr_inverse(thetas[rb]) @ u[rb.u_offset:rb.u_offset + 3]
        out[nt:] = y_dot[len(q0):]
        return out
    return field


def _random_state(dm, cm, rng):
    q = np.array(cm.initial_configuration(), dtype=float)
    lay = dm.linear.layout
    for k, i in lay.plain:
        q[i] = rng.uniform(-0.6, 0.6)
    for rb in lay.rotations:
        q[rb.q_offset:rb.q_offset + 9] = _exp(rng.uniform(-0.5, 0.5, 3)).reshape(9)
    u = rng.uniform(-0.4, 0.4, len(dm.speeds))
    return q, u


def _check_against_differences(name, p, t=0.0, seed=1, inputs=None):
    dm, cm = _derived(name)
    rng = np.random.default_rng(seed)
    q, u = _random_state(dm, cm, rng)
    w = np.array([p[n] for n in dm.inputs]) if inputs is None else np.asarray(inputs, float)
    A, B = dm.linearize(q, u, p, inputs=w, t=t, backend=cm)
    field = _chart_field(dm, cm, t, q, u, p, dm.tangent_coordinates, _rotation_blocks(dm))
    ny = A.shape[0]
    assert A.shape == (ny, ny) and ny == dm.linear.layout.nt + len(dm.speeds)
    Afd = np.zeros_like(A)
    for k in range(ny):
        h = 1e-5
        e = np.zeros(ny)
        e[k] = h
        Afd[:, k] = (field(e, w) - field(-e, w)) / (2 * h)
    Bfd = np.zeros_like(B)
    for k in range(len(w)):
        h = 1e-3 * max(1.0, abs(w[k]))  # the rhs is affine in these loads: a long step, no round-off
        dw = np.zeros(len(w))
        dw[k] = h
        Bfd[:, k] = (field(np.zeros(ny), w + dw) - field(np.zeros(ny), w - dw)) / (2 * h)
    scale = max(1.0, np.max(np.abs(A)))
    assert np.max(np.abs(A - Afd)) <= 1e-7 * scale, np.max(np.abs(A - Afd)) / scale
    if B.size:
        bscale = np.max(np.abs(B))
        assert bscale > 0
        assert np.max(np.abs(B - Bfd)) <= 1e-7 * bscale
    # the lambdified backend (sympy's code for the same entries) and the compiled one (the generated C) agree
    A2, B2 = dm.jacobians(t, q, u, p, inputs=w)
    assert np.allclose(A2, A, rtol=1e-12, atol=1e-12 * scale)
    assert np.allclose(B2, B, rtol=1e-12, atol=1e-12 * max(1e-300, np.max(np.abs(B), initial=0)))
    return dm, A, B


def test_free_base_with_wave_loads_as_inputs_against_central_differences():
    dm, A, B = _check_against_differences("ship_crane", models.default_parameters("ship_crane"), seed=3)
    assert dm.inputs == ["Mc", "Mb", "Fw1", "Fw2", "Fw3", "Mw1", "Mw2", "Mw3"]
    # a free base: 3 position and 3 rotation columns, not 3 + 9
    assert dm.tangent_coordinates == ["x1_1", "x1_2", "x1_3", "dtheta1_1", "dtheta1_2", "dtheta1_3", "phi", "xi"]
    assert A.shape == (16, 16) and B.shape == (16, 8)


def test_spherical_root_and_a_planar_model_against_central_differences():
    _check_against_differences("heavy_top", models.default_parameters("heavy_top"), seed=4)
    dm, A, B = _check_against_differences("two_link_arm", {**models.default_parameters("two_link_arm"),
                                                             "tau1": 0.3, "tau2": -0.2}, seed=5)
    assert dm.inputs == ["tau1", "tau2"] and B.shape == (4, 2)


@pytest.mark.parametrize("name", ["planar_free_arm", "top_with_rail"])
def test_planar_free_base_and_a_spherical_top_with_a_prescribed_rail(name):
    """A 2D free base (x, y, θ: plain coordinates), and a spherical root with a prescribed slider and a motor."""
    dm, _ = _derived(name)
    rng = np.random.default_rng(9)
    p = {n: float(rng.uniform(0.5, 1.5)) for n in dm.parameters}
    _check_against_differences(name, p, t=0.8, seed=10)


def test_prescribed_motion_at_a_later_time_against_central_differences():
    """The ship afloat with the crane slewing and the boom luffing (prescribed), at t = 7.3 s."""
    _check_against_differences("ship_crane_at_sea", models.default_parameters("ship_crane_at_sea"), t=7.3, seed=6)


def _boom_geometry(p, q, names, phi, xi):
    R1 = q[names.index("R1_11"):names.index("R1_11") + 9].reshape(3, 3)
    Rz = np.array([[math.cos(phi), -math.sin(phi), 0], [math.sin(phi), math.cos(phi), 0], [0, 0, 1]])
    Ry = np.array([[math.cos(xi), 0, math.sin(xi)], [0, 1, 0], [-math.sin(xi), 0, math.cos(xi)]])
    h, d, c = (np.array([p[f"{k}{i}"] for i in (1, 2, 3)]) for k in "hdc")
    R2, R3 = R1 @ Rz, R1 @ Rz @ Ry
    s2 = R1 @ h
    hinge = s2 + R2 @ d
    return R1, R2, s2, hinge, hinge + R3 @ c


@pytest.mark.parametrize("phi, xi, unbalanced", [(math.pi / 2, 0.4, ()), (1.1, 0.3, ("omega1_3",))])
def test_equilibrium_of_the_ship_afloat_balances_the_moments(phi, xi, unbalanced):
    """Boom abeam: an exact static state; slewed to 1.1 rad the ship heels and trims, and the model's
    small-angle righting moment has a vertical part, so the yaw is left unbalanced (its residual)."""
    dm, cm = _derived("at_sea_actuated")
    p = dict(dm.default_parameters)
    q0 = np.array(cm.initial_configuration(), dtype=float)
    names = dm.coordinates
    q0[names.index("phi")], q0[names.index("xi")] = phi, xi
    eq = dm.equilibrium(p, q0=q0, fixed=["phi", "xi"], solve_inputs=["Mc", "Mb"], unbalanced=unbalanced, backend=cm)
    assert eq.residual <= 1e-9
    q = eq.q
    assert q[names.index("phi")] == phi and q[names.index("xi")] == xi
    forcing = cm.forcing(0.0, q, np.zeros(len(dm.speeds)), {**p, **eq.inputs})
    balanced = [i for i, n in enumerate(dm.speeds) if n not in unbalanced]
    assert np.max(np.abs(forcing[balanced])) < 1e-6 * p["m1"] * p["g"]
    # by hand: moments about the ship's CM (roll and pitch), about the hinge (boom motor)
    R1, R2, s2, hinge, s3 = _boom_geometry(p, q, names, phi, xi)
    g = p["g"]
    W2, W3 = np.array([0, 0, -p["m2"] * g]), np.array([0, 0, -p["m3"] * g])
    Delta = p["m1"] + p["m2"] + p["m3"]
    restoring = np.array([-Delta * g * p["GMt"] * R1[2, 1], Delta * g * p["GMl"] * R1[2, 0], 0.0])
    total = restoring + R1.T @ (np.cross(s2, W2) + np.cross(s3, W3))  # ship components
    assert np.max(np.abs(total[:2])) <= 1e-9 * Delta * g * p["GMt"]
    assert eq.inputs["Mb"] == pytest.approx(-np.cross(s3 - hinge, W3) @ (R2 @ [0, 1, 0]), rel=1e-6)
    if not unbalanced:
        assert abs(total[2]) <= 1e-9 * Delta * g * p["GMt"]
        assert eq.inputs["Mc"] == pytest.approx(-(np.cross(s3 - s2, W3)) @ (R1 @ [0, 0, 1]), abs=1e-6)
    # the boom to port heels the ship to port (negative roll); buoyancy = weight at x3 = 0
    assert math.atan2(R1[2, 1], R1[2, 2]) < 0
    assert abs(q[names.index("x1_3")]) < 1e-9


def test_equilibrium_that_does_not_exist_reports_the_residual():
    dm, cm = _derived("at_sea_actuated")
    p = {**dm.default_parameters, "Mc": 50.0}  # a crane motor pushing for ever: no static state
    with pytest.raises(EquilibriumError, match=r"residual max \|u̇\| = .* row of phi_dot"):
        dm.equilibrium(p, max_iter=5, backend=cm)


def test_unknown_inputs_are_refused_by_name():
    dm, cm = _derived("two_link_arm")
    p = models.default_parameters("two_link_arm")
    q, u = np.zeros(2), np.zeros(2)
    with pytest.raises(ModelError, match="unknown input 'tau3'.*tau1, tau2"):
        dm.linearize(q, u, p, inputs={"tau3": 1.0})
    with pytest.raises(ModelError, match="3 input values for the 2 inputs"):
        dm.linearize(q, u, p, inputs=[1.0, 2.0, 3.0])
    with pytest.raises(ModelError, match="cannot lock 'x9'"):
        dm.linearize(q, u, p, locked=["x9"])
    with pytest.raises(ModelError, match="unknown input 'Mz'"):
        dm.equilibrium(p, solve_inputs=["Mz"])


def test_set_inputs_names_parameters_only():
    m = models.ship_crane()
    assert [s.name for s in m.inputs][:2] == ["Mc", "Mb"]
    with pytest.raises(ModelError, match="unknown input 'Fw4'"):
        m.set_inputs(["Mc", "Fw4"])
    with pytest.raises(ModelError, match="'phi' is a coordinate or a speed"):
        m.set_inputs(["phi"])
    with pytest.raises(ModelError, match="'Mc' is named twice"):
        m.set_inputs(["Mc", "Mc"])
    m.set_inputs(["Mw1", "Mc"])
    assert derive(m).inputs == ["Mw1", "Mc"]
    # the default: the actuators, in the order added
    assert [s.name for s in models.two_link_arm().inputs] == ["tau1", "tau2"]
    assert models.planar_pendulum().inputs == []


def _welded_ship(phi: float, xi: float):
    """The ship afloat with its crane and boom welded at φ, ξ (Fixed joints): the reference for locking."""

    from mfm_sym.model import Fixed, Free, Model

    sym = lambda n: sp.Symbol(n, real=True)  # noqa: E731
    c, s = math.cos(phi), math.sin(phi)
    cx, sx = math.cos(xi), math.sin(xi)
    m = Model("welded", dim=3)
    ship = m.add_body("ship", mass="m1", inertia=("J11", "J12", "J13"), joint=Free())
    m.add_body("crane", mass="m2", inertia=("J21", "J22", "J23"), parent="ship",
               joint=Fixed(location=("h1", "h2", "h3"), rotation=[[c, -s, 0], [s, c, 0], [0, 0, 1]]))
    m.add_body("boom", mass="m3", inertia=("J31", "J32", "J33"), parent="crane",
               joint=Fixed(location=("d1", "d2", "d3"), rotation=[[cx, 0, sx], [0, 1, 0], [-sx, 0, cx]]),
               cm_offset=("c1", "c2", "c3"))
    m.set_gravity("g")
    g, R, w = sym("g"), ship.R, ship.speeds[-3:]
    Delta = sym("m1") + sym("m2") + sym("m3")
    m.add_moment("ship", [-Delta * g * sym("GMt") * R[2, 1] - sym("c_roll") * w[0],
                          Delta * g * sym("GMl") * R[2, 0] - sym("c_pitch") * w[1], -sym("c_yaw") * w[2]])
    m.add_force("ship", (0, 0, Delta * g - sym("k_heave") * ship.x[2]))
    return derive(m)


def test_locked_joints_equal_the_model_with_welded_joints():
    dm, cm = _derived("at_sea_actuated")
    p = dict(dm.default_parameters)
    names = dm.coordinates
    phi, xi = 0.7, 0.35
    q0 = np.array(cm.initial_configuration(), dtype=float)
    q0[names.index("phi")], q0[names.index("xi")] = phi, xi
    eq = dm.equilibrium(p, q0=q0, fixed=["phi", "xi"], solve_inputs=["Mc", "Mb"], unbalanced=["omega1_3"],
                        backend=cm)
    A, B = dm.linearize(eq.q, np.zeros(len(dm.speeds)), p, inputs=eq.inputs, locked=["phi", "xi"], backend=cm)
    assert A.shape == (12, 12) and B.shape == (12, 2)
    welded = _welded_ship(phi, xi)
    pw = {n: p[n] for n in welded.parameters}
    Aw, Bw = welded.linearize(eq.q[:12], np.zeros(6), pw)
    assert Bw.shape == (12, 0)
    assert np.max(np.abs(A - Aw)) <= 1e-9 * np.max(np.abs(A))
    # the motors' torques act between crane and ship: with the joints held they move nothing
    assert np.max(np.abs(B)) <= 1e-12 * np.max(np.abs(dm.linearize(eq.q, np.zeros(8), p, inputs=eq.inputs)[1]))
    with pytest.raises(ModelError, match="locked joints are at rest"):
        dm.linearize(eq.q, np.ones(len(dm.speeds)), p, locked=["phi"])


def test_ready_models_carry_their_defaults():
    from mfm_sym.hydrostatics import at_sea_parameters
    from mfm_sym.thesis.beyond import afloat_parameters

    dm = derive(models.ship_crane_at_sea())
    assert dm.default_parameters == {n: at_sea_parameters()[n] for n in dm.parameters}
    assert set(dm.default_parameters) == set(dm.parameters)
    assert afloat_parameters() == at_sea_parameters()
    for name in models.READY_MODELS:
        m = models.ready_model(name)
        assert set(m.default_parameters) == {s.name for s in m.parameters}, name


def test_roll_mode_of_a_bare_hull_is_the_closed_form():
    """With a crane and boom of (almost) no mass the ship is one rigid body rolling about its own CM:
    λ = −ζ ω ± i ω √(1 − ζ²), ω = √(Δ g GMt / J11), ζ = c_roll / (2 √(Δ g GMt J11))."""
    from mfm_sym.thesis.roll_mode import roll_mode

    tiny = {k: 1e-9 for k in ("m2", "m3", "J21", "J22", "J23", "J31", "J32", "J33")}
    r = roll_mode(0.3, 0.2, tiny)
    dm, _ = _derived("at_sea_actuated")
    p = {**dm.default_parameters, **tiny}
    Delta = p["m1"] + p["m2"] + p["m3"]
    k = Delta * p["g"] * p["GMt"]
    w = math.sqrt(k / p["J11"])
    zeta = p["c_roll"] / (2 * math.sqrt(k * p["J11"]))
    assert r.natural_period == pytest.approx(2 * math.pi / w, rel=1e-9)
    assert r.damping_ratio == pytest.approx(zeta, rel=1e-9)
    assert r.period == pytest.approx(2 * math.pi / (w * math.sqrt(1 - zeta**2)), rel=1e-9)
    assert r.hydrostatic_period == pytest.approx(r.natural_period, rel=1e-8)


def test_roll_mode_with_the_crane_slewed_and_the_hydrostatic_estimate():
    from mfm_sym.thesis.beyond import roll_natural_period
    from mfm_sym.thesis.roll_mode import roll_mode

    ahead, port, starboard = roll_mode(0.0, 0.0), roll_mode(math.pi / 2, 0.0), roll_mode(-math.pi / 2, 0.0)
    # the boom abeam adds its reach to the roll inertia: a longer period; symmetric port/starboard
    assert port.period > ahead.period
    assert port.period == pytest.approx(starboard.period, rel=1e-9)
    assert port.heel == pytest.approx(-starboard.heel, rel=1e-9) and port.heel < 0
    # the estimate 2π √(I/(ρ g ∇ GM)) (and chapter 13's roll_natural_period, the same recipe) within 0.2 %
    for r in (ahead, port):
        assert r.natural_period == pytest.approx(r.hydrostatic_period, rel=2e-3)
    assert ahead.hydrostatic_period == pytest.approx(roll_natural_period(), rel=1e-6)
    with pytest.raises(Exception, match="no positive roll stiffness|unknown parameter"):
        roll_mode(0.0, 0.0, {"GMt": -1.0})


def test_the_page_roll_readout_from_the_linearised_mode():
    """The 3D page's parameter set (with its excitation names) gives the held-crane roll mode (the page
    shows it from webview.roll_table); chapter 13's hydrostatic estimate (beyond.roll_natural_period,
    no damping, no products of inertia) agrees with it to 0.2 %."""
    from mfm_sym import webview
    from mfm_sym.thesis.beyond import roll_natural_period
    from mfm_sym.thesis.roll_mode import roll_readout

    for GMt in (14.36, 3.7):
        params = webview.page_parameters({"GMt": GMt})
        r = roll_readout(params)
        assert r["natural_period"] == pytest.approx(roll_natural_period(params), rel=2e-3)
        assert r["hydrostatic_period"] == pytest.approx(roll_natural_period(params), rel=1e-6)
        assert 0 < r["damping_ratio"] < 0.5 and r["period"] > r["natural_period"]


@pytest.mark.parametrize("name", ["two_link_arm", "heavy_top", "ship_crane_at_sea"])
def test_one_jacobian_entry_equals_that_of_the_whole_jacobian(name):
    # Jacobians.entry differentiates one entry alone (chapter 13 shows one of the ship's); it must be
    # the entry of the full symbolic blocks, term by term: free base (tangent columns), joints, inputs
    dm = derive(models.ship_crane_at_sea(actuated=True)) if name == "ship_crane_at_sea" else derive(getattr(models, name)())
    alone = derive(dm.model).linear  # a second object: entry() must not read the full blocks
    full = dm.linear.expressions
    rng = np.random.default_rng(3)
    for block, M in full.items():
        cells = [(i, j) for i in range(M.rows) for j in range(M.cols)]
        if name == "ship_crane_at_sea":  # the full blocks are large: random entries, and every column of one row
            cells = [cells[k] for k in rng.choice(len(cells), size=min(12, len(cells)), replace=False)]
            cells += [(0, j) for j in range(M.cols)]
        for i, j in cells:
            assert sp.expand(alone.entry(block, i, j) - M[i, j]) == 0, (block, i, j)
    assert "expressions" not in alone.__dict__
    with pytest.raises(KeyError, match="Jr_y"):
        alone.entry("J", 0, 0)
    with pytest.raises(IndexError, match="rows"):
        alone.entry("Jr_y", full["Jr_y"].rows, 0)
    with pytest.raises(IndexError, match="columns"):
        alone.entry("Jr_y", 0, full["Jr_y"].cols)
