"""Pinocchio (``pin`` on PyPI) as the independent reference for URDF robots.

Pinocchio reads the same URDF file with its own parser (urdfdom, C++) and computes the joint-space
mass matrix (CRBA) and inverse dynamics (RNEA). Its state differs from ours, so the maps are
written here explicitly:

* joints: Pinocchio's q and v entries of each joint are found by the joint's name (a continuous
  joint has q = (cos θ, sin θ) in Pinocchio, θ in mfm_sym);
* free flyer: Pinocchio's q holds the root *link frame origin* p (world) and the unit quaternion
  (x, y, z, w) of R; its v holds the origin's linear velocity **in the root link frame**
  v_l = Rᵀ ṗ and the angular velocity ω in the root link frame. mfm_sym's free base holds the
  centre of mass x = p + R c and the rotation R, with essential velocities ẋ (inertial) and ω (body),
  so u = T v with T = [[R, −R c̃], [0, I]] on the base block (identity on the joints), and
  u̇ = T a + Ṫ v with Ṫ = [[R ω̃, −R ω̃ c̃], [0, 0]].

The power τ_pin·v = τ·u of the generalized forces gives τ_pin = Tᵀ τ, M_pin = Tᵀ M* T and
rnea(q, v, 0) = Tᵀ (M* Ṫ v − forcing).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from . import random_rotation

try:  # the test extra installs pin; a machine without it skips the comparisons with a reason
    import pinocchio as pin
except ImportError:  # pragma: no cover
    pin = None

__all__ = ["CART", "pin", "PinocchioRobot", "has_robot_files", "needs_pin", "random_urdf_state", "robot_file",
           "tilde"]


def robot_file(relative: str) -> str:
    """A URDF shipped by the ``example-robot-data`` wheel (cmeel prefix), found without downloading."""
    from importlib.metadata import distribution

    dist = distribution("example-robot-data")
    for f in dist.files or ():
        if str(f).endswith(relative):
            return str(f.locate())
    raise FileNotFoundError(f"example-robot-data ships no {relative}")


def has_robot_files() -> bool:
    """Whether the ``example-robot-data`` wheel is installed."""
    from importlib.metadata import PackageNotFoundError, distribution

    try:
        distribution("example-robot-data")
    except PackageNotFoundError:
        return False
    return True


needs_pin = pytest.mark.skipif(pin is None or not has_robot_files(),
                               reason="Pinocchio and example-robot-data (pip install pin example-robot-data) "
                                      "are not installed")

CART = """<robot name="cart">
  <link name="rail"/>
  <link name="cart"><inertial><origin xyz="0.05 0.02 -0.01" rpy="0.2 -0.1 0.4"/><mass value="3.5"/>
    <inertia ixx="0.08" ixy="0.004" ixz="-0.002" iyy="0.1" iyz="0.001" izz="0.12"/></inertial></link>
  <link name="pole"><inertial><origin xyz="0 0.01 -0.4" rpy="0 0 0"/><mass value="0.7"/>
    <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.031" iyz="0" izz="0.002"/></inertial></link>
  <link name="slider"><inertial><origin xyz="0 0 0.1"/><mass value="0.4"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial></link>
  <joint name="track" type="prismatic"><parent link="rail"/><child link="cart"/>
    <origin xyz="0.1 -0.2 0.5" rpy="0.3 0.2 -0.5"/><axis xyz="0.6 0.8 0"/><limit effort="1" velocity="1"/></joint>
  <joint name="hinge" type="continuous"><parent link="cart"/><child link="pole"/>
    <origin xyz="0.02 0.1 -0.05" rpy="0 0.7 0"/><axis xyz="0 0 1"/></joint>
  <joint name="sleeve" type="prismatic"><parent link="pole"/><child link="slider"/>
    <origin xyz="0 0 -0.6" rpy="1.1 0 0"/><axis xyz="0 0 1"/><limit effort="1" velocity="1"/></joint>
</robot>
"""
"""Prismatic joints on oblique axes, rotated joint origins and inertial frames (three links)."""


def random_urdf_state(dm, rng) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A random (q, u, u̇) of a derived URDF model: a random rotation R1 of a floating base (gimbal-limited),
    base positions x1 in [-1, 1], joint coordinates in [-π, π], normal speeds and accelerations."""
    q = []
    R = random_rotation(rng, gimbal_limit=1.0)
    for n in dm.coordinates:
        if n.startswith("R1_"):
            q.append(R[int(n[3]) - 1, int(n[4]) - 1])
        elif n.startswith("x1_"):
            q.append(rng.uniform(-1, 1))
        else:
            q.append(rng.uniform(-math.pi, math.pi))
    return np.array(q), rng.normal(size=len(dm.speeds)), rng.normal(size=len(dm.speeds))


def tilde(w) -> np.ndarray:
    """ω̃ (written again here, independently of mfm_sym.lie)."""
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


@dataclass
class PinocchioRobot:
    """A URDF in Pinocchio, with the maps from mfm_sym's (q, u, u̇) named state to Pinocchio's."""

    path: str
    floating_base: bool = False
    locked: tuple[str, ...] = ()

    def __post_init__(self):
        if self.floating_base:
            model = pin.buildModelFromUrdf(self.path, pin.JointModelFreeFlyer())
        else:
            model = pin.buildModelFromUrdf(self.path)
        if self.locked:
            ids = [model.getJointId(n) for n in self.locked]
            model = pin.buildReducedModel(model, ids, pin.neutral(model))
        self.model = model
        self.data = model.createData()

    def joint_slices(self, name: str) -> tuple[int, int, int]:
        """(idx_q, nq, idx_v) of a joint by its URDF name."""
        jid = self.model.getJointId(name)
        if jid >= self.model.njoints:
            raise KeyError(f"Pinocchio model has no joint {name!r}")
        j = self.model.joints[jid]
        return j.idx_q, j.nq, j.idx_v

    def state(self, coordinates, speeds, q, u, joint_names: dict[str, str], c_root=None):
        """Pinocchio (q, v) and the matrix T (u = T v) for mfm_sym's q, u.

        ``joint_names`` maps an mfm_sym coordinate name to its URDF joint name; ``c_root`` is the root
        link's centre-of-mass offset c (root link frame) for a floating base.
        """
        pm = self.model
        qp = pin.neutral(pm)
        v = np.zeros(pm.nv)
        T = np.eye(pm.nv)
        qd = dict(zip(coordinates, q))
        ud = dict(zip(speeds, u))
        order = []  # u index → v index
        if self.floating_base:
            R = np.array([[qd[f"R1_{i}{k}"] for k in (1, 2, 3)] for i in (1, 2, 3)])
            x = np.array([qd[f"x1_{i}"] for i in (1, 2, 3)])
            c = np.asarray(c_root, dtype=float)
            qp[:3] = x - R @ c
            qp[3:7] = pin.Quaternion(R).coeffs()  # (x, y, z, w)
            xdot = np.array([ud[f"xdot1_{i}"] for i in (1, 2, 3)])
            w = np.array([ud[f"omega1_{i}"] for i in (1, 2, 3)])
            Tb = np.eye(6)
            Tb[:3, :3] = R
            Tb[:3, 3:] = -R @ tilde(c)
            v[:6] = np.linalg.solve(Tb, np.concatenate([xdot, w]))
            T[:6, :6] = Tb
            order += list(range(6))
        for name in coordinates:
            if name not in joint_names:
                continue
            iq, nq, iv = self.joint_slices(joint_names[name])
            th = qd[name]
            if nq == 2:  # continuous joint: (cos θ, sin θ)
                qp[iq:iq + 2] = [np.cos(th), np.sin(th)]
            else:
                qp[iq] = th
            v[iv] = ud[f"{name}_dot"]
            order.append(iv)
        P = np.zeros((len(order), pm.nv))
        for i, iv in enumerate(order):
            P[i, iv] = 1.0
        return qp, v, P @ T @ P.T, P  # T in mfm_sym's speed order; P maps v (pin order) to u order

    def Tdot(self, T_u, u, n_base: int = 6):
        """Ṫ in mfm_sym's speed order (non-zero only on a free base block)."""
        Td = np.zeros_like(T_u)
        if self.floating_base:
            R = T_u[:3, :3]
            Rc = -T_u[:3, 3:6]  # R c̃
            w = np.asarray(u[3:6], dtype=float)
            Td[:3, :3] = R @ tilde(w)
            Td[:3, 3:6] = -(R @ tilde(w)) @ (R.T @ Rc)
        return Td

    def mass_matrix(self, qp):
        M = pin.crba(self.model, self.data, qp)
        return np.triu(M) + np.triu(M, 1).T

    def rnea(self, qp, v, a):
        return np.array(pin.rnea(self.model, self.data, qp, v, a))
