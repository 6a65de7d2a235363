"""The recursive path (mfm_sym.numeric.recursive) against the explicit Eq. 61 (every ready model without
prescribed motion, small URDFs with prismatic joints and oblique frames, the UR5 and a floating quadruped:
M*, forcing, u̇ and inverse dynamics at random states, 1e-12 relative) and against Pinocchio (crba, nle,
aba, rnea) on the humanoid talos_reduced with a floating base and on the full TIAGo."""

from __future__ import annotations

import re

import numpy as np
import pytest
import sympy as sp

from mfm_sym import Model, derive
from mfm_sym.importers.urdf import urdf_name
from mfm_sym.numeric.recursive import RecursiveError, RecursiveModel

from .reference import random_rotation
from .reference.pinocchio_models import CART, PinocchioRobot, needs_pin, pin, robot_file
from .ready_models import MODELS, derived
from .test_urdf import TWO_LINKS

TOL = 1e-12


def _random_state(model: Model, rng):
    rotations: dict[str, np.ndarray] = {}
    q = []
    for c in model.coordinates:
        m = re.fullmatch(r"R(\d+)_(\d)(\d)", c.name)
        if m:
            R = rotations.setdefault(m.group(1), random_rotation(rng, gimbal_limit=1.0))
            q.append(R[int(m.group(2)) - 1, int(m.group(3)) - 1])
        else:
            q.append(rng.uniform(-2, 2))
    return np.array(q), rng.normal(size=len(model.speeds))


def _rel(a, b) -> float:
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    return float(np.max(np.abs(a - b)) / max(1.0, float(np.max(np.abs(b)))))


def _worst_against_explicit(dm, n_states: int, seed: int, p=None) -> dict[str, float]:
    rec = RecursiveModel(dm.model)
    rng = np.random.default_rng(seed)
    p = p if p is not None else {n: rng.uniform(0.5, 2.0) for n in dm.parameters}
    worst = dict.fromkeys(("M*", "forcing", "accelerations", "factorised", "inverse dynamics"), 0.0)
    for _ in range(n_states):
        q, u = _random_state(dm.model, rng)
        ud = rng.normal(size=len(u))
        pairs = {"M*": (rec.mass_matrix(0.0, q, p), dm.numeric.mass_matrix(0.0, q, p)),
                 "forcing": (rec.forcing(0.0, q, u, p), dm.numeric.forcing(0.0, q, u, p)),
                 "accelerations": (rec.accelerations(0.0, q, u, p), dm.numeric.accelerations(0.0, q, u, p)),
                 "factorised": (rec.accelerations_by_factorisation(0.0, q, u, p),
                                dm.numeric.accelerations(0.0, q, u, p)),
                 "inverse dynamics": (rec.inverse_dynamics(0.0, q, u, ud, p),
                                      dm.numeric.inverse_dynamics(0.0, q, u, ud, p))}
        for k, (a, b) in pairs.items():
            worst[k] = max(worst[k], _rel(a, b))
    return worst


@pytest.mark.parametrize("name", [n for n in MODELS if not MODELS[n]().prescriptions])
def test_ready_models_agree_with_eq61(name):
    worst = _worst_against_explicit(derived(name), 5, seed=3)
    assert max(worst.values()) <= TOL, worst


@pytest.mark.parametrize("floating", [False, True], ids=["fixed", "floating"])
def test_urdf_with_prismatic_joints_and_loads_agrees_with_eq61(floating):
    """Oblique prismatic axes, rotated joint origins, an actuator per joint, a force and a moment."""
    rail = ('<link name="rail"><inertial><origin xyz="0.1 0 0.02"/><mass value="5"/><inertia ixx="0.3" ixy="0.01" '
            'ixz="0" iyy="0.4" iyz="0" izz="0.5"/></inertial></link>')
    m = Model.from_urdf(CART.replace('<link name="rail"/>', rail), floating_base=floating, actuated=False)
    m.add_force("pole", ("Fx", 0, "Fz"), point=(0.1, 0, -0.2))
    m.add_moment("slider", (0, "Mz", 0.3))
    m.add_actuator("pole", "tau_hinge")
    m.add_actuator("slider", "f_sleeve")
    worst = _worst_against_explicit(derive(m), 5, seed=5)
    assert max(worst.values()) <= TOL, worst


@needs_pin
@pytest.mark.parametrize("name,floating", [("ur_description/urdf/ur5_robot.urdf", False),
                                           ("solo_description/robots/solo.urdf", True)], ids=["ur5", "solo"])
def test_urdf_robots_agree_with_eq61(name, floating):
    dm = derive(Model.from_urdf(robot_file(name), floating_base=floating))
    rng = np.random.default_rng(9)
    p = {**dm.default_parameters, **{n: rng.normal() for n in dm.parameters if n.startswith("tau_")}}
    worst = _worst_against_explicit(dm, 3, seed=8, p=p)
    assert max(worst.values()) <= TOL, worst


def test_two_links_urdf_agrees_with_eq61():
    dm = derive(Model.from_urdf(TWO_LINKS))
    assert max(_worst_against_explicit(dm, 5, seed=2).values()) <= TOL


def test_urdf_robots_are_actuated_unless_asked_not_to():
    m = Model.from_urdf(CART)
    assert [a.symbol.name for a in m.actuators] == ["tau_track", "tau_hinge", "tau_sleeve"]
    assert all(m.default_parameters[n] == 0.0 for n in ("tau_track", "tau_hinge", "tau_sleeve"))
    assert not Model.from_urdf(CART, actuated=False).actuators
    dm = derive(Model.from_urdf(TWO_LINKS))
    assert [n for n in dm.parameters if n.startswith("tau")] == ["tau_shoulder", "tau_elbow_joint"]
    # a joint torque enters its own row of F* only: u̇ = M*⁻¹ (h + τ)
    q, u = np.array([0.3, -0.8]), np.array([0.5, 1.0])
    p0 = dm.default_parameters
    p1 = {**p0, "tau_shoulder": 1.5, "tau_elbow_joint": -0.5}
    M = dm.mass_matrix(0.0, q, p0)
    assert np.allclose(dm.accelerations(0.0, q, u, p1) - dm.accelerations(0.0, q, u, p0),
                       np.linalg.solve(M, [1.5, -0.5]), rtol=1e-12)


def test_refusals_name_what():
    m = MODELS["simplified_ship_crane"]()
    with pytest.raises(RecursiveError, match="prescribed"):
        RecursiveModel(m)
    with pytest.raises(RecursiveError, match=r"body 'link1': J11 needs values of the parameters \['J11'\]"):
        RecursiveModel(MODELS["chain3"]()).mass_matrix(0.0, [0.1, 0.2, 0.3], {"g": 9.81})


# ------------------------------------------------------------------------------------ Pinocchio

HUMANOID = "talos_data/robots/talos_reduced.urdf"
TIAGO = "tiago_description/robots/tiago.urdf"


def _robot(rel: str, floating: bool):
    path = robot_file(rel)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    moving = re.findall(r'<joint name="([^"]+)" type="(?:revolute|continuous|prismatic)"', text)
    locked = tuple(n for n in moving if "gripper" in n) if "talos" in rel else ()  # the grippers' mimic joints
    return Model.from_urdf(path, floating_base=floating, locked=locked), PinocchioRobot(path, floating, locked)


@needs_pin
@pytest.mark.parametrize("rel,floating", [(HUMANOID, True), (TIAGO, False)], ids=["humanoid", "tiago"])
def test_large_robots_agree_with_pinocchio(rel, floating):
    """crba, nle, rnea and aba of Pinocchio at random states, mapped to our speeds (see
    reference/pinocchio_models.py): M_pin = Tᵀ M* T, nle = Tᵀ(M* Ṫ v − h), rnea(a) = Tᵀ(M* u̇ − h),
    aba: u̇ = T a + Ṫ v (the articulated-body recursion and the tree factorisation)."""
    model, ref = _robot(rel, floating)
    rec = RecursiveModel(model)
    coords = [c.name for c in model.coordinates]
    speeds = [s.name for s in model.speeds]
    names = {urdf_name(ref.model.names[k]): ref.model.names[k] for k in range(1, ref.model.njoints)}
    names = {c: names[c] for c in coords if c in names}
    assert len(speeds) == ref.model.nv
    c_root = np.array(getattr(model, "urdf_root_offset", sp.zeros(3, 1)), dtype=float).ravel()
    p = model.default_parameters
    rng = np.random.default_rng(11)
    worst = dict.fromkeys(("crba", "nle", "rnea", "aba"), 0.0)
    for _ in range(3):
        q, u = _random_state(model, rng)
        ud = rng.normal(size=len(u))
        qp, v, T, P = ref.state(coords, speeds, q, u, names, c_root)
        v_u = P @ v
        Td = ref.Tdot(T, u)
        M, h = rec.mass_matrix(0.0, q, p), rec.forcing(0.0, q, u, p)
        worst["crba"] = max(worst["crba"], _rel(T.T @ M @ T, P @ ref.mass_matrix(qp) @ P.T))
        nle = pin.nonLinearEffects(ref.model, ref.data, qp, v)
        worst["nle"] = max(worst["nle"], _rel(T.T @ (M @ Td @ v_u - h), P @ nle))
        a_u = np.linalg.solve(T, ud - Td @ v_u)
        worst["rnea"] = max(worst["rnea"], _rel(T.T @ rec.inverse_dynamics(0.0, q, u, ud, p),
                                                P @ ref.rnea(qp, v, P.T @ a_u)))
        # the actuators tau_<joint> are Pinocchio's τ (zero on the free base)
        tau_u = np.array([0.0 if s.startswith(("xdot1_", "omega1_")) else rng.normal() for s in speeds])
        p_tau = {**p, **{f"tau_{s[:-4]}": x for s, x in zip(speeds, tau_u) if f"tau_{s[:-4]}" in p}}
        a_pin = pin.aba(ref.model, ref.data, qp, v, P.T @ (T.T @ tau_u))
        for f in (rec.accelerations, rec.accelerations_by_factorisation):
            worst["aba"] = max(worst["aba"], _rel(f(0.0, q, u, p_tau), T @ (P @ a_pin) + Td @ v_u))
    print(f"{rel}: {ref.model.nv} speeds, worst relative differences from Pinocchio {worst}")
    assert max(worst.values()) <= 1e-9, worst


# ------------------------------------------------------------------------------------ the recursive C

from .compiled_models import CACHE, needs_compiler  # noqa: E402


@needs_compiler
@pytest.mark.parametrize("floating", [False, True], ids=["fixed", "floating"])
def test_recursive_c_agrees_with_eq61(floating):
    """The generated C (constants folded, actuators as inputs) against the explicit Eq. 61: oblique
    prismatic joints, rotated frames, a massive floating root; single states and a batch."""
    from mfm_sym.numeric.recursive_compiled import compile_recursive

    rail = ('<link name="rail"><inertial><origin xyz="0.1 0 0.02"/><mass value="5"/><inertia ixx="0.3" ixy="0.01" '
            'ixz="0" iyy="0.4" iyz="0" izz="0.5"/></inertial></link>')
    m = Model.from_urdf(CART.replace('<link name="rail"/>', rail), floating_base=floating)
    dm = derive(m)
    lib = compile_recursive(m, cache_dir=CACHE)
    rng = np.random.default_rng(4)
    p = dm.default_parameters
    Q, U, A = [], [], []
    for _ in range(4):
        q, u = _random_state(m, rng)
        tau = rng.normal(size=len(m.actuators))
        pt = {**p, **dict(zip(lib.actuators, tau))}
        ud = rng.normal(size=len(u))
        assert _rel(lib.mass_matrix(q), dm.numeric.mass_matrix(0.0, q, p)) <= TOL
        assert _rel(lib.forcing(q, u, tau), dm.numeric.forcing(0.0, q, u, pt)) <= TOL
        assert _rel(lib.accelerations(q, u, tau), dm.numeric.accelerations(0.0, q, u, pt)) <= TOL
        assert _rel(lib.inverse_dynamics(q, u, ud, tau), dm.numeric.inverse_dynamics(0.0, q, u, ud, pt)) <= TOL
        Q.append(q), U.append(u), A.append(dm.numeric.accelerations(0.0, q, u, p))
    assert _rel(lib.accelerations(np.array(Q), np.array(U)), np.array(A)) <= TOL
    assert _rel(lib.accelerations(Q[0], U[0]), A[0]) <= TOL  # the fast single-state path, τ = 0
    assert _rel(lib.accelerations(np.repeat(Q[0], 2)[::2], U[0]), A[0]) <= TOL  # a strided q, copied in
    # a batch runs several states at once, one per vector lane: 7 states (not a multiple of the lanes)
    Q7, U7 = np.array(Q + Q[:3]), np.array(U + U[::-1][:3])
    batch = lib.accelerations(Q7, U7)
    assert all(np.array_equal(batch[k], lib.accelerations(Q7[k], U7[k])) for k in range(7))
    assert _rel(batch[:4], np.array(A)) <= TOL
    with pytest.raises(Exception, match="q must have"):
        lib.accelerations(Q[0][:-1], U[0])


@needs_compiler
@needs_pin
def test_recursive_c_of_tiago_agrees_with_pinocchio():
    """The full TIAGo (48 speeds) in C against pin.aba with torques."""
    from mfm_sym.numeric.recursive_compiled import compile_recursive

    model, ref = _robot(TIAGO, False)
    lib = compile_recursive(model, cache_dir=CACHE, opt="-O0")  # the code is checked, not timed
    assert "MFM_UNOPTIMISED static void" in lib.source
    rec = RecursiveModel(model)
    coords, speeds = [c.name for c in model.coordinates], [s.name for s in model.speeds]
    names = {urdf_name(ref.model.names[k]): ref.model.names[k] for k in range(1, ref.model.njoints)}
    names = {c: names[c] for c in coords if c in names}
    rng = np.random.default_rng(6)
    for _ in range(3):
        q, u = _random_state(model, rng)
        qp, v, T, P = ref.state(coords, speeds, q, u, names)
        tau_u = rng.normal(size=len(speeds))
        a_pin = pin.aba(ref.model, ref.data, qp, v, P.T @ tau_u)
        tau = [tau_u[speeds.index(f"{a[4:]}_dot")] for a in lib.actuators]
        assert _rel(lib.accelerations(q, u, tau), P @ a_pin) <= 1e-9
        # M* and h (a large robot's function built without optimisation) against the float passes
        pt = {**model.default_parameters, **dict(zip(lib.actuators, tau))}
        assert _rel(lib.mass_matrix(q), rec.mass_matrix(0.0, q, pt)) <= TOL
        assert _rel(lib.forcing(q, u, tau), rec.forcing(0.0, q, u, pt)) <= TOL


def test_mfm_codegen_offers_the_recursive_c(tmp_path, capsys):
    from mfm_sym.cli import main

    path = tmp_path / "two.urdf"
    path.write_text(TWO_LINKS)
    assert main(["codegen", str(path), "--lang", "c", "--recursive", "--out", str(tmp_path / "gen"), "--quiet"]) == 0
    text = (tmp_path / "gen" / "two_links_recursive.c").read_text()
    assert "int two_links_accelerations(" in text and "tau[1]" in text


@needs_compiler
def test_recursive_c_without_lanes_gives_the_same_numbers():
    """Compilers without GCC's vector extension (or -DMFM_NO_LANES) get the scalar code: the same u̇."""
    import ctypes

    from mfm_sym.codegen.recursive_c import _c_name
    from mfm_sym.numeric.build import build_library
    from mfm_sym.numeric.recursive_compiled import compile_recursive

    m = Model.from_urdf(TWO_LINKS)
    lib = compile_recursive(m, cache_dir=CACHE)
    path, _ = build_library("#define MFM_NO_LANES 1\n" + lib.source, "two_links_scalar", cache_dir=CACHE)
    scalar = ctypes.CDLL(str(path))[f"{_c_name(m)}_accelerations_batch"]
    rng = np.random.default_rng(9)
    Q, U = map(np.array, zip(*[_random_state(m, rng) for _ in range(5)]))
    tau = rng.normal(size=(5, len(m.actuators)))
    out = np.empty_like(U)
    assert scalar(5, *(ctypes.c_void_p(a.ctypes.data) for a in (Q, U, tau, out))) == 0
    assert _rel(out, lib.accelerations(Q, U, tau)) <= TOL and "MFM_LANES 1" in lib.source
