"""``dm.compile()`` by the tree (TreeCompiledModel) against the explicit Eq. 61 library
(``compile(explicit=True)``): M*, forcing, u̇, rhs, inverse dynamics, batches and bound calls at random
states on SO(3), every ready model the recursive path takes and URDF robots (1e-12 on the scale of the
result); which path a model takes, and that the other is refused with its reason."""

from __future__ import annotations

import numpy as np
import pytest

from compiled_models import CACHE, needs_compiler
from mfm_sym import Model, derive, models
from mfm_sym.numeric.recursive import RecursiveError
from mfm_sym.numeric.tree_compiled import RECURSIVE_FROM_SPEEDS, tree_path_applies

from .reference.pinocchio_models import robot_file
from .test_recursive import _random_state, needs_pin
from .test_urdf import CART, TWO_LINKS

pytestmark = needs_compiler
TOL = 1e-12


def _rel(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b))))) if b.size else 0.0


def _worst(dm, n_states: int, seed: int, p=None) -> dict[str, float]:
    tree, eq61 = dm.compile(cache_dir=CACHE, explicit=False), dm.compile(cache_dir=CACHE, explicit=True)
    assert (tree.dynamics, eq61.dynamics) == ("recursive", "explicit")
    rng = np.random.default_rng(seed)
    p = p if p is not None else {n: rng.uniform(0.5, 2.0) for n in dm.parameters}
    states = [_random_state(dm.model, rng) for _ in range(n_states)]
    Q, U = np.array([s[0] for s in states]), np.array([s[1] for s in states])
    UD = rng.normal(size=U.shape)
    T = rng.uniform(0, 5, size=n_states)
    Y = np.hstack([Q, U])
    bt, be = tree.bind(p), eq61.bind(p)
    calls = {
        "M*": lambda c, b: c.mass_matrix(T, Q, p),
        "forcing": lambda c, b: c.forcing(T, Q, U, p),
        "accelerations": lambda c, b: c.accelerations(T, Q, U, p),
        "rhs": lambda c, b: c.rhs(T, Y, p),
        "inverse dynamics": lambda c, b: c.inverse_dynamics(T, Q, U, UD, p),
        "qdot": lambda c, b: c.qdot(T, Q, U, p),
        "one state": lambda c, b: [c.accelerations(T[k], Q[k], U[k], p) for k in range(n_states)],
        "bound accelerations": lambda c, b: [b.accelerations(T[k], Q[k], U[k]) for k in range(n_states)],
        "bound rhs": lambda c, b: [b.rhs(T[k], Y[k]) for k in range(n_states)],
        "energy": lambda c, b: c.energy(T, Q, U, p),
    }
    return {k: _rel(f(tree, bt), f(eq61, be)) for k, f in calls.items()}


TREE_MODELS = [n for n, f in {**models.READY_MODELS, "chain3": lambda: models.chain(3)}.items()
               if tree_path_applies(f() if n != "chain3" else models.chain(3)) is None]


def test_the_ready_models_the_tree_takes():
    # the others have prescribed motions or loads besides gravity and actuators
    assert TREE_MODELS == ["planar_pendulum", "double_pendulum", "two_link_arm", "rigid_body", "heavy_top", "chain3"]


@pytest.mark.parametrize("name", TREE_MODELS)
def test_ready_models_equal_the_explicit_library(name):
    dm = derive(models.ready_model(name))
    worst = _worst(dm, 6, seed=4)
    assert max(worst.values()) <= TOL, worst


#: the cart with a rail that has mass (a floating base on a massless rail has no inertia)
HEAVY_RAIL_CART = CART.replace('<link name="rail"/>', '<link name="rail"><inertial><origin xyz="0.1 0 0.02"/><mass '
                               'value="5"/><inertia ixx="0.3" ixy="0.01" ixz="0" iyy="0.4" iyz="0" izz="0.5"/>'
                               '</inertial></link>')


@pytest.mark.parametrize("urdf,floating", [(TWO_LINKS, False), (CART, False), (HEAVY_RAIL_CART, True)],
                         ids=["two_links", "cart", "cart_floating"])
def test_urdfs_equal_the_explicit_library(urdf, floating):
    dm = derive(Model.from_urdf(urdf, floating_base=floating))
    rng = np.random.default_rng(2)
    p = {**{n: rng.uniform(0.5, 2.0) for n in dm.parameters}, **dm.default_parameters,
         **{n: rng.normal() for n in dm.parameters if n.startswith("tau_")}}
    worst = _worst(dm, 4, seed=6, p=p)
    assert max(worst.values()) <= TOL, worst


@needs_pin
def test_ur5_equals_the_explicit_library():
    dm = derive(Model.from_urdf(robot_file("ur_description/urdf/ur5_robot.urdf")))
    rng = np.random.default_rng(9)
    p = {**dm.default_parameters, **{n: rng.normal() for n in dm.parameters if n.startswith("tau_")}}
    worst = _worst(dm, 3, seed=8, p=p)
    assert max(worst.values()) <= TOL, worst


def test_the_rule_and_the_keyword(monkeypatch):
    # from RECURSIVE_FROM_SPEEDS (7) speeds on, compile() takes the recursive path; below, Eq. 61
    # (here from 3 speeds on, so that the test builds small libraries)
    import mfm_sym.numeric.tree_compiled as tc

    assert RECURSIVE_FROM_SPEEDS == 7
    monkeypatch.setattr(tc, "RECURSIVE_FROM_SPEEDS", 3)
    assert derive(models.chain(2)).compile(cache_dir=CACHE).dynamics == "explicit"
    big = derive(models.chain(3))
    assert big.compile(cache_dir=CACHE).dynamics == "recursive"
    assert big.compile(cache_dir=CACHE) is big.compile(cache_dir=CACHE, explicit=None)
    with pytest.raises(RecursiveError, match="ship_crane.*explicit=False.*loads"):
        derive(models.ship_crane()).compile(cache_dir=CACHE, explicit=False)


def test_the_path_is_visible_and_either_can_be_forced():
    dm = derive(models.two_link_arm())
    e = dm.compile(cache_dir=CACHE)
    assert e.dynamics == "explicit" and e.backend == "c"
    assert dm.compile(cache_dir=CACHE, explicit=True) is e
    c = dm.compile(cache_dir=CACHE, explicit=False)
    assert c.dynamics == "recursive" and c.backend == "c" and c is not e
    # energy is not a tree pass: it comes from the explicit library of the same model
    q, u, p = np.array([0.3, -0.5]), np.array([1.0, 0.2]), models.default_parameters("two_link_arm")
    assert c.energy(0.0, q, u, p) == e.energy(0.0, q, u, p)
    assert c.parameters_of("accelerations") == e.parameters_of("accelerations")
    assert c.parameters_of("qdot") == []


@pytest.mark.parametrize("name,why", [("simplified_ship_crane", "prescribed"), ("ship_crane", "loads")])
def test_prescribed_motion_and_loads_take_the_explicit_path(name, why):
    m = models.ready_model(name)
    assert why in tree_path_applies(m)
    assert derive(m).compile(cache_dir=CACHE).dynamics == "explicit"


def test_simulation_in_c_on_the_tree_conserves_energy():
    dm = derive(models.heavy_top())
    from mfm_sym.simulation import simulate

    p = {"m": 1.0, "A": 0.02, "C": 0.04, "l": 0.1, "g": 9.81}
    c = dm.compile(cache_dir=CACHE, explicit=False)
    res = simulate(c, 2.0, 0.002, "lie-rk4", p, {"pitch1": 0.3, "omega1_3": 30.0}, backend="c", record_every=100)
    assert res.stats["loop"] == "c" and c.dynamics == "recursive"
    assert res.orthogonality_error().max() < 1e-12
    assert abs(res.E[-1] - res.E[0]) < 1e-7


def test_the_tree_library_waits_for_no_symbolic_work():
    # derive() builds nothing, and the recursive library is generated from the model's tree alone: a deep
    # chain goes to a library without the nested rotation products of the symbolic kinematics
    dm = derive(models.chain(3))
    c = dm.compile(cache_dir=CACHE, explicit=False)
    rng = np.random.default_rng(3)
    p = {n: rng.uniform(0.5, 2.0) for n in dm.parameters}
    q, u = _random_state(dm.model, rng)
    Q, U = np.array([q, q]), np.array([u, -u])
    fast = [c.bind(p).accelerations(0.0, q, u), c.accelerations(0.0, Q, U, p), c.mass_matrix(0.0, q, p),
            c.forcing(0.0, q, u, p), c.rhs(0.0, np.concatenate([q, u]), p)]
    assert "kinematics" not in dm.__dict__ and "kinetics" not in dm.__dict__
    # the explicit Eq. 61 is there on first use, and the tree agrees with it
    assert _rel(fast[2], dm.mass_matrix(0.0, q, p)) < TOL and _rel(fast[0], dm.accelerations(0.0, q, u, p)) < 1e-10
    assert "kinematics" in dm.__dict__ and dm.derivation.find("Reduced mass matrix").obj == dm.M_star


def test_lanes_give_each_state_its_own_parameters_and_find_the_singular_one():
    # the batch kernels run several states at once (one per vector lane): 7 states (not a multiple of the
    # lanes), a mass that changes with t (each state its own parameters), then the masses and inertias
    # all zero from the fifth state on (M* singular there, found at that state)
    dm = derive(models.chain(3))
    c, e = dm.compile(cache_dir=CACHE, explicit=False), dm.compile(cache_dir=CACHE, explicit=True)
    rng = np.random.default_rng(8)
    p = {n: rng.uniform(0.5, 2.0) for n in dm.parameters}
    p["m2"] = lambda t: 1.0 + t
    states = [_random_state(dm.model, rng) for _ in range(7)]
    Q, U = np.array([s[0] for s in states]), np.array([s[1] for s in states])
    T = np.linspace(0.0, 3.0, 7)
    batch = c.accelerations(T, Q, U, p)
    assert _rel(batch, e.accelerations(T, Q, U, p)) < TOL
    for k in range(7):  # a lane gives the bits of the single state
        assert np.array_equal(batch[k], c.accelerations(T[k], Q[k], U[k], p))
    inert = [n for n in dm.parameters if n.startswith(("m", "J"))]
    pz = {**p, **{n: (lambda t, v=p[n]: 0.0 if t > 1.9 else (v(t) if callable(v) else v)) for n in inert}}
    P = c._parameters("accelerations", pz, T)
    assert c._k_accelerations(T, Q, U, P)[1] == 4 and c._k_rhs(T, Q, U, P)[1] == 4
    assert c._k_accelerations(T[:4], Q[:4], U[:4], P[:4])[1] == -1


def test_tree_libraries_are_built_for_this_processor(tmp_path):
    # -march=native, keyed by the processor too (a shared cache folder never hands it to another machine)
    from mfm_sym.numeric import build

    src = "double twice(double x) { return 2.0 * x; }\n"
    native, built = build.build_library(src, "twice", cache_dir=tmp_path, native=True)
    plain, _ = build.build_library(src, "twice", cache_dir=tmp_path)
    assert built and native != plain and build._processor_identity()
    assert build.build_library(src, "twice", cache_dir=tmp_path, native=True) == (native, False)
    c = derive(models.chain(3)).compile(cache_dir=CACHE, explicit=False)
    assert c.path.name.startswith("mfm_chain3_tree-") and "#define MFM_LANES 4" in c.source
