"""Spherical joints inside the tree: R^(α/p) held as a matrix and ω^(α/p) essential.

A ball-jointed link between a turntable and a knee, and the same on a free base (a hip), against
Kane's method written independently (``tests/reference/kane_models.py``), row by row at random
states and parameters; energy conserved along tight solve_ivp runs; momenta conserved without
gravity on the free base; the relative rotation stays a rotation under the SO(3) steppers.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from mfm_sym import Free, Model, Revolute, Spherical, derive
from mfm_sym.model import ModelError

from .reference import random_parameters, random_state, row_relative_error
from .reference.kane_models import reference

TOL = 1e-9
N_STATES = 12


def spherical_model(floating: bool) -> Model:
    """The MFM side of ``spherical_inside`` / ``spherical_hip`` (see the reference's docstring)."""
    m = Model("spherical_hip" if floating else "spherical_inside")
    if floating:
        m.add_body("b1", mass="m1", inertia=("J11", "J12", "J13"), joint=Free())
    else:
        m.add_body("b1", mass="m1", inertia=("J11", "J12", "J13"), joint=Revolute("q1"), cm_offset=(0, 0, "h3"))
    m.add_body("b2", mass="m2", inertia=("J21", "J22", "J23"), parent="b1",
               joint=Spherical(location=("d1", "d2", "d3")), cm_offset=("c1", "c2", "c3"))
    m.add_body("b3", mass="m3", inertia=("J31", "J32", "J33"), parent="b2",
               joint=Revolute("q3", axis=(0, 1, 0), location=("h1", 0, "h2")), cm_offset=(0, 0, "-l3"))
    m.set_gravity("g")
    m.add_actuator("b3", "tau3")
    return m


@lru_cache(maxsize=None)
def derived(floating: bool):
    return derive(spherical_model(floating))


def test_names_and_layout():
    dm = derived(False)
    assert dm.coordinates == ["q1"] + [f"R2_{i}{k}" for i in (1, 2, 3) for k in (1, 2, 3)] + ["q3"]
    assert dm.speeds == ["q1_dot", "omega2_1", "omega2_2", "omega2_3", "q3_dot"]
    assert "R^{(2/1)}_{11}" in dm.latex(dm.model.bodies[1].R)
    assert dm.derivation.find("Relative frame connection of body 2").eq == "7"


@pytest.mark.parametrize("floating", [False, True], ids=["turntable", "free_base"])
def test_against_kane(floating):
    dm = derived(floating)
    ref = reference("spherical_hip" if floating else "spherical_inside")
    assert dm.coordinates == ref.coordinates and dm.speeds == ref.speeds
    assert sorted(dm.parameters) == sorted(ref.parameters)
    rng = np.random.default_rng(5 if floating else 4)
    worst_M = worst_f = 0.0
    for _ in range(N_STATES):
        p = random_parameters(dm.parameters, 3, rng)
        q, u = random_state(dm.coordinates, dm.speeds, rng)
        t = float(rng.uniform(0, 5))
        Mk, fk = ref.equations(t, q, u, p)
        worst_M = max(worst_M, row_relative_error(dm.mass_matrix(t, q, p), Mk))
        worst_f = max(worst_f, row_relative_error(dm.forcing(t, q, u, p), fk))
    assert worst_M <= TOL and worst_f <= TOL, (worst_M, worst_f)


@pytest.mark.parametrize("floating", [False, True], ids=["turntable", "free_base"])
def test_energy_conserved(floating):
    dm = derived(floating)
    rng = np.random.default_rng(11)
    p = random_parameters(dm.parameters, 3, rng, loads=False)
    q, u = random_state(dm.coordinates, dm.speeds, rng, speed_scale=0.5)
    sol = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0.0, 1.5), np.concatenate([q, u]), rtol=1e-11, atol=1e-12)
    assert sol.success
    n = len(q)
    E = [sum(dm.energy(t, y[:n], y[n:], p)) for t, y in zip(sol.t, sol.y.T)]
    scale = max(1.0, max(abs(e) for e in E))
    assert max(abs(e - E[0]) for e in E) <= 1e-7 * scale
    # the relative rotation of the ball joint stays a rotation
    R2 = sol.y[[dm.coordinates.index(f"R2_{i}{k}") for i in (1, 2, 3) for k in (1, 2, 3)], -1].reshape(3, 3)
    assert np.allclose(R2.T @ R2, np.eye(3), atol=1e-8)


def test_momenta_conserved_on_a_free_base_without_gravity():
    dm = derived(True)
    rng = np.random.default_rng(2)
    p = random_parameters(dm.parameters, 3, rng, loads=False)
    p["g"] = 0.0
    q, u = random_state(dm.coordinates, dm.speeds, rng, speed_scale=0.5)
    sol = solve_ivp(lambda t, y: dm.rhs(t, y, p), (0.0, 1.0), np.concatenate([q, u]), rtol=1e-11, atol=1e-12)
    n = len(q)
    L0, H0 = dm.momenta(0.0, q, u, p)
    L1, H1 = dm.momenta(sol.t[-1], sol.y[:n, -1], sol.y[n:, -1], p)
    assert np.allclose(L1, L0, atol=1e-8) and np.allclose(H1, H0, atol=1e-8)


def test_lie_group_stepper_keeps_the_relative_rotation():
    from mfm_sym.simulation import simulate

    dm = derived(False)
    rng = np.random.default_rng(8)
    p = random_parameters(dm.parameters, 3, rng, loads=False)
    q, u = random_state(dm.coordinates, dm.speeds, rng, speed_scale=0.5)
    res = simulate(dm, t_end=0.5, dt=0.005, method="lie-rk4", parameters=p, initial=(q, u), energy=False)
    R2 = np.asarray(res.q)[-1, [dm.coordinates.index(f"R2_{i}{k}") for i in (1, 2, 3) for k in (1, 2, 3)]]
    R2 = R2.reshape(3, 3)
    assert np.allclose(R2.T @ R2, np.eye(3), atol=1e-12)


def test_spherical_needs_3d():
    m = Model("flat", dim=2)
    m.add_body("a", mass=1, inertia=1, joint=Revolute("q"))
    with pytest.raises(ModelError, match="Spherical joint needs a 3D model"):
        m.add_body("b", mass=1, inertia=1, parent="a", joint=Spherical())


def test_generated_python_with_a_ball_joint_inside(tmp_path):
    """The generated code (M*, forcing, q̇, rhs, RK4 and SO(3) steps) agrees with the engine."""
    import importlib.util

    from mfm_sym.codegen import generate_source
    from mfm_sym.codegen.checking import compare_with_reference, sample_inputs

    dm = derived(False)
    (name, text), = generate_source(dm, "python").items()
    path = tmp_path / name
    path.write_text(text)
    spec = importlib.util.spec_from_file_location("generated_ball", path)
    g = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(g)
    samples = sample_inputs(dm, 5, seed=3)
    results = []
    for s in samples:
        y, named = list(s.q) + list(s.u), dict(zip(g.PARAMETERS, s.p))
        results.append({"prescribed": g.prescribed(s.t, s.p), "mass_matrix": g.mass_matrix(s.t, s.q, s.p),
                        "forcing": g.forcing(s.t, s.q, s.u, s.p), "qdot": g.qdot(s.t, s.q, s.u, s.p),
                        "rhs": g.rhs(s.t, y, named), "rk4_step": g.rk4_step(s.t, y, s.dt, s.p),
                        "so3_step": g.so3_step(s.t, y, s.dt, s.p)})
    compare_with_reference(dm, samples, results, 1e-12)
