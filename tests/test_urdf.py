"""URDF import: the conventions on small hand-written URDFs, the refusals, and three real robots of
``example-robot-data`` (UR5, Panda, Solo) against Pinocchio at random states (M*, forcing and the
generalized forces of random accelerations, ≤ 1e-9 relative)."""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
import pytest
import sympy as sp

from mfm_sym import Model, derive
from mfm_sym.importers.urdf import URDFError, urdf_name
from mfm_sym.model import ModelError

from .reference.pinocchio_models import CART, PinocchioRobot, needs_pin, pin, random_urdf_state, robot_file

N_STATES = 20
TOL = 1e-9

ROBOTS = {
    # name: (file in example-robot-data, floating base, locked joints)
    "ur5": ("ur_description/urdf/ur5_robot.urdf", False, ()),
    "panda": ("panda_description/urdf/panda.urdf", False, ("panda_finger_joint1", "panda_finger_joint2")),
    "solo": ("solo_description/robots/solo.urdf", True, ()),
}

TWO_LINKS = """<?xml version="1.0"?>
<robot name="two-links">
  <link name="base"/>
  <link name="arm-1">
    <inertial><origin xyz="0 0 -0.5" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.2" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0.01"/></inertial>
  </link>
  <link name="arm_2">
    <inertial><origin xyz="0 0 -0.25" rpy="0.3 0 0"/><mass value="1"/>
      <inertia ixx="0.05" ixy="0.001" ixz="0" iyy="0.04" iyz="0" izz="0.02"/></inertial>
  </link>
  <link name="tip">
    <inertial><origin xyz="0.1 0 0"/><mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="shoulder" type="continuous">
    <parent link="base"/><child link="arm-1"/><origin xyz="0 0 2" rpy="0 0 0"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="elbow.joint" type="revolute">
    <parent link="arm-1"/><child link="arm_2"/><origin xyz="0 0 -1" rpy="0 0 1.5707963267948966"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="10" velocity="5"/>
  </joint>
  <joint name="weld" type="fixed">
    <parent link="arm_2"/><child link="tip"/><origin xyz="0 0 -0.5" rpy="0 1.5707963267948966 0"/>
  </joint>
</robot>
"""


def _urdf(joints: str, links: str = "") -> str:
    base = "".join(f'<link name="{n}"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" '
                   f'iyz="0" izz="1"/></inertial></link>' for n in ("a", "b", "c"))
    return f'<robot name="r">{base}{links}{joints}</robot>'


# ------------------------------------------------------------------------------------ conventions


def test_names_frames_and_merged_fixed_links():
    m = Model.from_urdf(TWO_LINKS)
    assert [b.name for b in m.bodies] == ["arm_1", "arm_2"]  # the root link is the inertial frame
    assert [c.name for c in m.coordinates] == ["shoulder", "elbow_joint"]
    assert urdf_name("elbow.joint") == "elbow_joint" and urdf_name("1st") == "_1st"
    arm1, arm2 = m.bodies
    assert list(arm1.location) == [0, 0, 2] and list(arm1.cm_offset) == [0, 0, sp.Rational(-1, 2)]
    # joint origin from the parent's CM; yaw of exactly π/2 (snapped) as R0
    assert list(arm2.location) == [0, 0, sp.Rational(-1, 2)]
    assert arm2.orientation == sp.Matrix([[0, -1, 0], [1, 0, 0], [0, 0, 1]])
    # tip (0.5 kg at (0.1,0,0) in a frame at (0,0,-0.5) pitched by π/2) merged into arm_2
    assert arm2.mass == sp.Rational(3, 2)
    tip = sp.Matrix([0, 0, sp.Rational(-1, 2)]) + sp.Matrix([[0, 0, 1], [0, 1, 0], [-1, 0, 0]]) * sp.Matrix([sp.Rational(1, 10), 0, 0])
    com = (1 * sp.Matrix([0, 0, sp.Rational(-1, 4)]) + sp.Rational(1, 2) * tip) / sp.Rational(3, 2)
    assert arm2.cm_offset == com
    # parallel axes and the rpy of the inertial frame, checked numerically
    Rx = np.array([[1, 0, 0], [0, math.cos(0.3), -math.sin(0.3)], [0, math.sin(0.3), math.cos(0.3)]])
    J2 = Rx @ np.array([[0.05, 0.001, 0], [0.001, 0.04, 0], [0, 0, 0.02]]) @ Rx.T
    c = np.array(com, dtype=float).ravel()
    d1, d2 = np.array([0, 0, -0.25]) - c, np.array(tip, dtype=float).ravel() - c
    J = J2 + 1.0 * (d1 @ d1 * np.eye(3) - np.outer(d1, d1)) + 0.001 * np.eye(3) \
        + 0.5 * (d2 @ d2 * np.eye(3) - np.outer(d2, d2))
    assert np.allclose(np.array(arm2.inertia, dtype=float), J, rtol=0, atol=1e-15)


def test_floats_and_symbols_options(tmp_path):
    m = Model.from_urdf(TWO_LINKS, exact=False)
    assert any(isinstance(a, sp.Float) for a in m.bodies[1].inertia.atoms(sp.Number))
    path = tmp_path / "two.urdf"
    path.write_text(TWO_LINKS)
    ms = Model.from_urdf(path, symbolic=("mass", "inertia"))
    dm = derive(ms)
    assert "m_arm_1" in dm.parameters and "J_arm_2_12" in dm.parameters and "J_arm_1_12" not in dm.parameters
    p = dm.default_parameters
    assert p["m_arm_2"] == 1.5 and p["g"] == 9.81
    de = derive(Model.from_urdf(TWO_LINKS))
    rng = np.random.default_rng(3)
    for _ in range(3):
        q, u = rng.uniform(-3, 3, 2), rng.normal(size=2)
        assert np.allclose(dm.mass_matrix(0, q, p), de.mass_matrix(0, q, de.default_parameters), rtol=1e-13)
        assert np.allclose(dm.forcing(0, q, u, p), de.forcing(0, q, u, de.default_parameters), rtol=1e-13)
    ms.prescribe("elbow_joint", angle="sin(t)")  # the coordinates are usable by name


@pytest.mark.parametrize("joint, message", [
    ('<joint name="j1" type="planar"><parent link="a"/><child link="b"/></joint>', "'j1' is of type 'planar'"),
    ('<joint name="j1" type="floating"><parent link="a"/><child link="b"/></joint>', "'j1' is of type 'floating'"),
    ('<joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>'
     '<limit effort="1" velocity="1"/></joint>'
     '<joint name="j2" type="revolute"><parent link="a"/><child link="c"/><axis xyz="0 0 1"/>'
     '<limit effort="1" velocity="1"/><mimic joint="j1"/></joint>', "'j2' mimics 'j1'"),
    ('<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>'
     '<joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>'
     '<joint name="j3" type="fixed"><parent link="a"/><child link="c"/></joint>', "'j3'.*closed loop"),
])
def test_unsupported_joints_are_refused_by_name(joint, message):
    with pytest.raises(URDFError, match=message):
        Model.from_urdf(_urdf(joint))


def test_other_refusals():
    with pytest.raises(URDFError, match="no such URDF file"):
        Model.from_urdf("does/not/exist.urdf")
    with pytest.raises(URDFError, match="not a readable URDF"):
        Model.from_urdf("<robot name='x'><link name='a'></robot>")
    with pytest.raises(URDFError, match="no moving joint"):
        Model.from_urdf(_urdf('<joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>'
                              '<joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>'))
    with pytest.raises(URDFError, match="one root link"):
        Model.from_urdf(_urdf('<joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>'))
    with pytest.raises(URDFError, match=r"joints \['j2', 'j3'\] form a closed loop"):
        Model.from_urdf(_urdf('<joint name="j2" type="fixed"><parent link="b"/><child link="c"/></joint>'
                              '<joint name="j3" type="fixed"><parent link="c"/><child link="b"/></joint>'))
    with pytest.raises(URDFError, match="symbolic"):
        Model.from_urdf(TWO_LINKS, symbolic=("lengths",))
    assert issubclass(URDFError, ModelError)


# ------------------------------------------------------------------------------------ Pinocchio

@lru_cache(maxsize=None)
def _robot(name: str):
    rel, floating, locked = ROBOTS[name]
    path = robot_file(rel)
    model = Model.from_urdf(path, floating_base=floating, locked=locked)
    return derive(model), PinocchioRobot(path, floating, locked)


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / max(1.0, float(np.max(np.abs(b)))))


def _worst_against_pinocchio(dm, ref, n_states: int, seed: int) -> dict[str, float]:
    """Largest relative differences of M*, forcing and M* u̇ − forcing from Pinocchio's CRBA and RNEA."""
    m = dm.model
    names = {c: j for c in dm.coordinates for j in [ref.model.names[k] for k in range(1, ref.model.njoints)]
             if urdf_name(j) == c}
    assert len(names) == len(dm.speeds) - (6 if ref.floating_base else 0)
    c_root = np.array(getattr(m, "urdf_root_offset", sp.zeros(3, 1)), dtype=float).ravel()
    p = dm.default_parameters
    rng = np.random.default_rng(seed)
    worst = {"M*": 0.0, "forcing": 0.0, "generalized forces": 0.0}
    for _ in range(n_states):
        q, u, ud = random_urdf_state(dm, rng)
        qp, v, T, P = ref.state(dm.coordinates, dm.speeds, q, u, names, c_root)
        v_u = P @ v  # Pinocchio's v in our speed order
        assert np.allclose(T @ v_u, u, atol=1e-12)
        Td = ref.Tdot(T, u)
        a_u = np.linalg.solve(T, ud - Td @ v_u)  # Pinocchio's acceleration for our u̇
        M = dm.mass_matrix(0.0, q, p)
        f = dm.forcing(0.0, q, u, p)
        M_pin = P @ ref.mass_matrix(qp) @ P.T
        nle_pin = P @ ref.rnea(qp, v, np.zeros(ref.model.nv))
        tau_pin = P @ ref.rnea(qp, v, P.T @ a_u)
        worst["M*"] = max(worst["M*"], _relative(T.T @ M @ T, M_pin))
        worst["forcing"] = max(worst["forcing"], _relative(T.T @ (M @ Td @ v_u - f), nle_pin))
        worst["generalized forces"] = max(worst["generalized forces"], _relative(T.T @ (M @ ud - f), tau_pin))
    return worst


@needs_pin
@pytest.mark.parametrize("name", list(ROBOTS))
def test_robot_against_pinocchio(name):
    dm, ref = _robot(name)
    assert len(dm.speeds) == ref.model.nv
    worst = _worst_against_pinocchio(dm, ref, N_STATES, seed=12)
    print(f"{name}: worst relative differences from Pinocchio over {N_STATES} states: {worst}")
    assert max(worst.values()) <= TOL, worst


@needs_pin
@pytest.mark.parametrize("floating", [False, True], ids=["fixed", "floating"])
def test_prismatic_joints_and_oblique_frames_against_pinocchio(tmp_path, floating):
    """Prismatic joints on oblique axes, rotated joint origins and inertial frames, exact and float numbers."""
    path = tmp_path / "cart.urdf"
    path.write_text(CART)
    ref = PinocchioRobot(str(path), floating)
    for exact in ((True, False) if not floating else (True,)):  # floats once, on the fixed base
        dm = derive(Model.from_urdf(path, floating_base=floating, exact=exact))
        worst = _worst_against_pinocchio(dm, ref, 10, seed=4)
        assert max(worst.values()) <= TOL, (exact, worst)


@needs_pin
def test_prescribed_joint_forces_against_pinocchio(tmp_path):
    """joint_forces of a model whose joints are all prescribed equals Pinocchio's RNEA (two-link URDF)."""
    path = tmp_path / "two.urdf"
    path.write_text(TWO_LINKS)
    m = Model.from_urdf(path)
    m.prescribe("shoulder", angle="sin(t) + 1/3")
    m.prescribe("elbow_joint", angle="cos(2*t)")
    dm = derive(m)
    ref = PinocchioRobot(str(path))
    jid = {n: ref.model.joints[ref.model.getJointId(n)] for n in ("shoulder", "elbow.joint")}
    for tv in (0.0, 0.7, 2.3):
        th = {"shoulder": (math.sin(tv) + 1 / 3, math.cos(tv), -math.sin(tv)),
              "elbow.joint": (math.cos(2 * tv), -2 * math.sin(2 * tv), -4 * math.cos(2 * tv))}
        qp, v, a = pin.neutral(ref.model), np.zeros(2), np.zeros(2)
        for n, j in jid.items():
            if j.nq == 2:
                qp[j.idx_q:j.idx_q + 2] = [math.cos(th[n][0]), math.sin(th[n][0])]
            else:
                qp[j.idx_q] = th[n][0]
            v[j.idx_v], a[j.idx_v] = th[n][1], th[n][2]
        tau = ref.rnea(qp, v, a)
        ours = dm.joint_forces(tv, [], [], dm.default_parameters)
        assert _relative([ours["shoulder"], ours["elbow_joint"]],
                         [tau[jid["shoulder"].idx_v], tau[jid["elbow.joint"].idx_v]]) <= TOL


# ------------------------------------------------------------------------------------ the mfm command


def test_mfm_commands_accept_a_urdf(tmp_path, capsys):
    from mfm_sym.cli import main

    path = tmp_path / "two.urdf"
    path.write_text(TWO_LINKS)
    md = tmp_path / "two.md"
    assert main(["derive", str(path), "--markdown", str(md), "--quiet"]) == 0
    assert "E^{(2/1)}" in md.read_text()
    assert main(["simulate", str(path), "--t-end", "0.05", "--dt", "0.01", "--initial", "shoulder=0.3",
                 "--quiet"]) == 0
    assert main(["codegen", str(path), "--lang", "python", "--out", str(tmp_path / "gen"), "--quiet"]) == 0
    assert main(["derive", str(path), "--floating-base", "--lock", "shoulder", "--quiet",
                 "--markdown", str(tmp_path / "f.md")]) == 0
    capsys.readouterr()
    assert main(["derive", str(tmp_path / "missing.urdf")]) == 2
    assert "no such URDF file" in capsys.readouterr().err
    assert main(["derive", str(path), "--lock", "nope"]) == 2
    assert "locked joints ['nope']" in capsys.readouterr().err
