"""The chapter-15 bank items against independent references: Pinocchio reads each variant's URDF
text with its own parser (CRBA for the mass-matrix entry and the locked arm, forward kinematics
and the joint Jacobian for the frame connection and the block of [B]); the locked joint's merged
body against the parallel-axis theorem written here with numpy from the URDF numbers."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np
import pytest
import sympy as sp

from mfm_sym.exercises import exercise

pin = pytest.importorskip("pinocchio", reason="Pinocchio (PyPI package 'pin') is in the test extra")

SEEDS = range(4)
RNG = np.random.default_rng(15)


def _pinocchio(urdf: str):
    pm = pin.buildModelFromXML(urdf)
    return pm, pm.createData()


def _q(pm, values: dict) -> np.ndarray:
    """Pinocchio's configuration with joint ``name`` at ``values[name]``."""
    q = pin.neutral(pm)
    for name, v in values.items():
        q[pm.joints[pm.getJointId(name)].idx_q] = v
    return q


def _value(expr, values: dict) -> np.ndarray:
    syms = sorted(sp.Matrix([expr]).free_symbols, key=str)
    f = sp.lambdify(syms, expr, "numpy")
    return np.asarray(f(*[values[s.name] for s in syms]), dtype=float)


def _links(urdf: str) -> dict:
    """{link: (mass, com, inertia about the com)} read from the URDF with ElementTree."""
    out = {}
    for ln in ET.fromstring(urdf).iter("link"):
        inertial = ln.find("inertial")
        if inertial is None:
            continue
        i = inertial.find("inertia").attrib
        J = np.array([[float(i["ixx"]), float(i["ixy"]), float(i["ixz"])],
                      [float(i["ixy"]), float(i["iyy"]), float(i["iyz"])],
                      [float(i["ixz"]), float(i["iyz"]), float(i["izz"])]])
        com = np.array([float(x) for x in inertial.find("origin").attrib["xyz"].split()])
        out[ln.attrib["name"]] = (float(inertial.find("mass").attrib["value"]), com, J)
    return out


def _joint_origin(urdf: str, name: str):
    j = next(j for j in ET.fromstring(urdf).iter("joint") if j.attrib["name"] == name)
    o = j.find("origin").attrib
    xyz = np.array([float(x) for x in o["xyz"].split()])
    rpy = [float(x) for x in o["rpy"].split()]
    return pin.rpy.rpyToMatrix(*rpy), xyz


@pytest.mark.parametrize("seed", SEEDS)
def test_mass_matrix_entry_against_pinocchio_crba(seed):
    ex = exercise("ch15.urdf.M_star_entry", seed)
    i, j = ex.params["entry"]
    pm, pd = _pinocchio(ex.params["urdf"])
    for _ in range(5):
        values = {"q1": RNG.uniform(-np.pi, np.pi), "q2": RNG.uniform(-np.pi, np.pi)}
        M = pin.crba(pm, pd, _q(pm, values))
        M = np.triu(M) + np.triu(M, 1).T
        a, b = (pm.joints[pm.getJointId(f"q{k}")].idx_v for k in (i, j))
        assert np.isclose(float(_value(ex.expected(), values)), M[a, b], rtol=1e-9, atol=1e-9), (seed, values)


@pytest.mark.parametrize("seed", SEEDS)
def test_joint_frame_against_pinocchio_placements(seed):
    # E^(2/1) maps link 2's frame at its centre of mass to link 1's at its centre of mass:
    # E^(2/1) = (oMi_1 T(c1))^-1 oMi_2 T(c2) from Pinocchio's joint placements
    ex = exercise("ch15.urdf.joint_frame", seed)
    urdf = ex.params["urdf"]
    pm, pd = _pinocchio(urdf)
    links = _links(urdf)
    for _ in range(3):
        values = {"q1": RNG.uniform(-np.pi, np.pi), "q2": RNG.uniform(-np.pi, np.pi)}
        pin.forwardKinematics(pm, pd, _q(pm, values))
        frames = []
        for k in (1, 2):
            T = pd.oMi[pm.getJointId(f"q{k}")].homogeneous.copy()
            T[:3, 3] += T[:3, :3] @ links[f"link{k}"][1]
            frames.append(T)
        ref = np.linalg.inv(frames[0]) @ frames[1]
        assert np.allclose(_value(ex.expected(), values).reshape(4, 4), ref, atol=1e-12), seed


@pytest.mark.parametrize("seed", SEEDS)
def test_B_block_against_pinocchio_jacobians(seed):
    # the block of body k, column j: the velocity of C^(k) (inertial) and omega^(k) (body axes)
    # for q_dot = e_j, from Pinocchio's joint velocities (forwardKinematics with v = e_j)
    ex = exercise("ch15.urdf.B_block", seed)
    k, j = ex.params["body"], ex.params["joint"]
    urdf = ex.params["urdf"]
    pm, pd = _pinocchio(urdf)
    c = _links(urdf)[f"link{k}"][1]
    for _ in range(3):
        values = {f"q{n}": RNG.uniform(-np.pi, np.pi) for n in (1, 2, 3)}
        v = np.zeros(pm.nv)
        v[pm.joints[pm.getJointId(f"q{j}")].idx_v] = 1.0
        pin.forwardKinematics(pm, pd, _q(pm, values), v)
        jid = pm.getJointId(f"q{k}")
        twist = pd.v[jid]  # in the joint's (link k's) frame, at its origin
        omega = twist.angular
        velocity_C = pd.oMi[jid].rotation @ (twist.linear + np.cross(omega, c))
        ref = np.concatenate([velocity_C, omega])
        assert np.allclose(_value(ex.expected(), values).ravel(), ref, atol=1e-12), seed


@pytest.mark.parametrize("seed", SEEDS)
def test_locked_joint_by_parallel_axes_and_against_pinocchio(seed):
    ex = exercise("ch15.urdf.locked_joint", seed)
    urdf = ex.params["urdf"]
    (m1, c1, J1), (m2, c2, J2) = (_links(urdf)[n] for n in ("link1", "link2"))
    R0, l = _joint_origin(urdf, "q2")
    # link 2 at q2 = 0, in link 1's axes: centre of mass l + R0 c2, inertia R0 J2 R0^T
    p2 = l + R0 @ c2
    com = (m1 * c1 + m2 * p2) / (m1 + m2)
    J = np.zeros((3, 3))
    for m, p, Jc in ((m1, c1, J1), (m2, p2, R0 @ J2 @ R0.T)):
        d = p - com
        J += Jc + m * (d @ d * np.eye(3) - np.outer(d, d))
    assert np.allclose(np.asarray(ex.expected("c"), dtype=float).ravel(), com, atol=1e-12)
    assert np.allclose(np.asarray(ex.expected("J"), dtype=float), J, atol=1e-12)
    pm, _ = _pinocchio(urdf)
    reduced = pin.buildReducedModel(pm, [pm.getJointId("q2")], pin.neutral(pm))
    M = pin.crba(reduced, reduced.createData(), np.array([RNG.uniform(-np.pi, np.pi)]))
    assert np.isclose(float(ex.expected("M_star")), M[0, 0], rtol=1e-9)
