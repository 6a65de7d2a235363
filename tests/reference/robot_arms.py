"""Real arms from published parameters, built twice: in mfm_sym's Model API and, independently, in Pinocchio.

* UR5 (Universal Robots): standard Denavit–Hartenberg parameters, link masses and centres of mass
  as published by Universal Robots for the UR5 (the values used by ``ur_description``), link
  inertias from the same description (principal moments in the link frames).
* Franka Emika Panda: modified (Craig) DH parameters from Franka's documentation, link masses,
  centres of mass and full inertia tensors identified by Gaz, Cognetti, Oliva, Robuffo Giordano
  and De Luca, "Dynamic identification of the Franka Emika Panda robot with retrieval of feasible
  parameters using penalty-based optimization", IEEE RA-L 4(4), 2019.
* A floating base: a box (4 kg) with the UR5 mounted on top, in free flight (no gravity on the
  base's mounting, 12 essential velocities).

mfm_sym needs each body frame at the centre of mass and aligned with the base at q = 0 (a
revolute joint carries no fixed rotation), so :func:`mfm_model` re-expresses the DH frames at
q = 0: joint axes, joint points, centres of mass and inertias in base axes. Pinocchio is given
the DH frames themselves (:func:`pinocchio_model`): the two constructions share only the
published numbers, and their agreement checks the re-expression as well as the dynamics.
Both use the same joint angles and rates (θ_i = q_i, no DH offsets).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import sympy as sp

from mfm_sym import Free, Model, Revolute


@dataclass(frozen=True)
class Arm:
    """A serial arm: DH rows (a, alpha, d) with the DH convention, and each link's inertial data in its link frame."""

    name: str
    convention: str  # "standard" (Rz Tz Tx Rx) or "modified" (Rx Tx Rz Tz)
    a: tuple
    alpha: tuple
    d: tuple
    mass: tuple
    com: tuple  # centre of mass of link i in link frame i
    inertia: tuple  # 3x3 about the centre of mass, link frame i axes

    @property
    def dof(self) -> int:
        return len(self.a)


def _diag(*v):
    return ((v[0], 0.0, 0.0), (0.0, v[1], 0.0), (0.0, 0.0, v[2]))


def _sym(xx, xy, xz, yy, yz, zz):
    return ((xx, xy, xz), (xy, yy, yz), (xz, yz, zz))


UR5 = Arm(
    name="ur5", convention="standard",
    a=(0.0, -0.425, -0.39225, 0.0, 0.0, 0.0),
    alpha=(np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0),
    d=(0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823),
    mass=(3.7, 8.393, 2.275, 1.219, 1.219, 0.1879),
    com=((0.0, -0.02561, 0.00193), (0.2125, 0.0, 0.11336), (0.15, 0.0, 0.0265),
         (0.0, -0.0018, 0.01634), (0.0, 0.0018, 0.01634), (0.0, 0.0, -0.001159)),
    inertia=(_diag(0.010267495893, 0.010267495893, 0.00666), _diag(0.22689067591, 0.22689067591, 0.0151074),
             _diag(0.049443313556, 0.049443313556, 0.004095), _diag(0.111172755531, 0.111172755531, 0.21942),
             _diag(0.111172755531, 0.111172755531, 0.21942), _diag(0.0171364731454, 0.0171364731454, 0.033822)),
)

PANDA = Arm(
    name="panda", convention="modified",
    a=(0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088),
    alpha=(0.0, -np.pi / 2, np.pi / 2, np.pi / 2, -np.pi / 2, np.pi / 2, np.pi / 2),
    d=(0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0),
    mass=(4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 7.35522e-01),
    com=((3.875e-03, 2.081e-03, -0.1750), (-3.141e-03, -2.872e-02, 3.495e-03),
         (2.7518e-02, 3.9252e-02, -6.6502e-02), (-5.317e-02, 1.04419e-01, 2.7454e-02),
         (-1.1953e-02, 4.1065e-02, -3.8437e-02), (6.0149e-02, -1.4117e-02, -1.0517e-02),
         (1.0517e-02, -4.252e-03, 6.1597e-02)),
    inertia=(_sym(7.0337e-01, -1.3900e-04, 6.7720e-03, 7.0661e-01, 1.9169e-02, 9.1170e-03),
             _sym(7.9620e-03, -3.9250e-03, 1.0254e-02, 2.8110e-02, 7.0400e-04, 2.5995e-02),
             _sym(3.7242e-02, -4.7610e-03, -1.1396e-02, 3.6155e-02, -1.2805e-02, 1.0830e-02),
             _sym(2.5853e-02, 7.7960e-03, -1.3320e-03, 1.9552e-02, 8.6410e-03, 2.8323e-02),
             _sym(3.5549e-02, -2.1170e-03, -4.0370e-03, 2.9474e-02, 2.2900e-04, 8.6270e-03),
             _sym(1.9640e-03, 1.0900e-04, -1.1580e-03, 4.3540e-03, 3.4100e-04, 5.4330e-03),
             _sym(1.2516e-02, -4.2800e-04, -1.1960e-03, 1.0027e-02, -7.4100e-04, 4.8150e-03)),
)

ARMS = {"ur5": UR5, "panda": PANDA}

#: the floating base of :func:`floating_ur5`: a 0.4 × 0.4 × 0.2 m box of 4 kg, the arm's base at its top face
BASE_MASS = 4.0
BASE_INERTIA = (BASE_MASS * (0.4**2 + 0.2**2) / 12, BASE_MASS * (0.4**2 + 0.2**2) / 12, BASE_MASS * (0.4**2 + 0.4**2) / 12)
BASE_TOP = 0.1


# ---------------------------------------------------------------------------------- geometry at q = 0


def _rx(a):
    c, s = np.cos(a), np.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def _homogeneous(R=np.eye(3), p=(0.0, 0.0, 0.0)):
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


def _tz(d):
    return _homogeneous(p=(0.0, 0.0, d))


def _tx(a):
    return _homogeneous(p=(a, 0.0, 0.0))


def _Rx(a):
    return _homogeneous(_rx(a))


def link_frames(arm: Arm) -> list[np.ndarray]:
    """Link frames {1}..{n} at q = 0 (4×4, base coordinates)."""
    T = np.eye(4)
    out = []
    for i in range(arm.dof):
        if arm.convention == "standard":
            T = T @ _tz(arm.d[i]) @ _tx(arm.a[i]) @ _Rx(arm.alpha[i])
        else:
            T = T @ _Rx(arm.alpha[i]) @ _tx(arm.a[i]) @ _tz(arm.d[i])
        out.append(T)
    return out


def joint_axes(arm: Arm) -> list[tuple[np.ndarray, np.ndarray]]:
    """(point, unit axis) of each joint at q = 0, base coordinates."""
    frames = link_frames(arm)
    out = []
    for i in range(arm.dof):
        if arm.convention == "standard":  # joint i turns about z_{i-1} through o_{i-1}
            T = np.eye(4) if i == 0 else frames[i - 1]
        else:  # joint i turns about z_i through o_i
            T = frames[i]
        out.append((T[:3, 3].copy(), T[:3, 2].copy()))
    return out


def _exact(x: float) -> sp.Expr:
    """A float as the exact decimal of its shortest repr (rational coefficients derive faster); the
    round-off of cos(±π/2) in the DH frames (≈ 6e-17) is taken as the zero it stands for."""
    v = float(x)
    return sp.Integer(0) if abs(v) < 1e-14 else sp.Rational(repr(v))


def _unit(v: np.ndarray) -> tuple[int, int, int]:
    r = np.rint(v)
    assert np.allclose(r, v, atol=1e-12) and abs(np.linalg.norm(r) - 1) < 1e-12, v
    return tuple(int(c) for c in r)


def add_arm(m: Model, arm: Arm, parent: str | None = None, base_offset=(0.0, 0.0, 0.0), prefix: str = "") -> None:
    """Add the arm's links to ``m`` (on ``parent``, whose CM is ``base_offset`` below the arm's base frame)."""
    frames = link_frames(arm)
    axes = joint_axes(arm)
    prev_cm = -np.asarray(base_offset, dtype=float)  # the parent's CM in the arm's base coordinates
    prev = parent
    for i in range(arm.dof):
        T = frames[i]
        R = T[:3, :3]
        cm = T[:3, 3] + R @ np.asarray(arm.com[i])
        J = R @ np.asarray(arm.inertia[i]) @ R.T
        point, axis = axes[i]
        name = f"{prefix}link{i + 1}"
        m.add_body(name, mass=_exact(arm.mass[i]), inertia=[[_exact(J[r, c]) for c in range(3)] for r in range(3)],
                   parent=prev, cm_offset=tuple(_exact(c) for c in cm - point),
                   joint=Revolute(f"{prefix}q{i + 1}", axis=_unit(axis), location=tuple(_exact(c) for c in point - prev_cm)))
        prev, prev_cm = name, cm


def mfm_model(name: str) -> Model:
    """The arm ``name`` ("ur5", "panda") or "floating_ur5" in mfm_sym's Model API, gravity g along −e3."""
    if name == "floating_ur5":
        return floating_ur5()
    arm = ARMS[name]
    m = Model(arm.name, dim=3)
    add_arm(m, arm)
    m.set_gravity("g")
    return m


def floating_ur5() -> Model:
    """The UR5 on a free-flying box (no gravity): 6 + 6 essential velocities."""
    m = Model("floating_ur5", dim=3)
    m.add_body("base", mass=_exact(BASE_MASS), inertia=tuple(_exact(v) for v in BASE_INERTIA), joint=Free())
    add_arm(m, UR5, parent="base", base_offset=(0.0, 0.0, BASE_TOP))
    return m


# ---------------------------------------------------------------------------------- Pinocchio


def pinocchio_model(name: str):
    """The same system in Pinocchio, from the DH frames (a revolute Z joint in each DH joint frame)."""
    import pinocchio as pin

    floating = name == "floating_ur5"
    arm = UR5 if floating else ARMS[name]
    model = pin.Model()
    parent = 0
    if floating:
        # the free-flyer frame at the box's CM; the arm's base frame BASE_TOP above it
        parent = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "base")
        model.appendBodyToJoint(parent, pin.Inertia(BASE_MASS, np.zeros(3), np.diag(BASE_INERTIA)), pin.SE3.Identity())
        model.gravity = pin.Motion.Zero()
    mount = pin.SE3(np.eye(3), np.array([0.0, 0.0, BASE_TOP if floating else 0.0]))
    prev_fixed = mount  # from the previous joint frame to this joint's frame
    for i in range(arm.dof):
        if arm.convention == "standard":
            placement = prev_fixed
            fixed = pin.SE3(_rx(arm.alpha[i]), np.array([arm.a[i], 0.0, 0.0]))
            fixed = pin.SE3(np.eye(3), np.array([0.0, 0.0, arm.d[i]])) * fixed
        else:
            placement = prev_fixed * pin.SE3(_rx(arm.alpha[i]), np.zeros(3)) * pin.SE3(np.eye(3), np.array([arm.a[i], 0.0, arm.d[i]]))
            fixed = pin.SE3.Identity()
        jid = model.addJoint(parent, pin.JointModelRZ(), placement, f"q{i + 1}")
        inertia = pin.Inertia(arm.mass[i], np.asarray(arm.com[i]), np.asarray(arm.inertia[i]))
        model.appendBodyToJoint(jid, fixed.act(inertia), pin.SE3.Identity())
        parent = jid
        prev_fixed = fixed if arm.convention == "standard" else pin.SE3.Identity()
    return model


def random_state(name: str, rng: np.random.Generator):
    """(q, u) in mfm_sym's order (free base: x, R row-major, ẋ inertial, ω body; then the joints)."""
    n = 6 if name == "floating_ur5" else ARMS[name].dof
    qj = rng.uniform(-np.pi, np.pi, n)
    uj = rng.uniform(-2.0, 2.0, n)
    if name != "floating_ur5":
        return qj, uj
    from scipy.spatial.transform import Rotation

    R = Rotation.random(random_state=rng).as_matrix()
    x = rng.uniform(-1, 1, 3)
    xdot, w = rng.uniform(-1, 1, 3), rng.uniform(-2, 2, 3)
    return np.concatenate([x, R.reshape(-1), qj]), np.concatenate([xdot, w, uj])


def pinocchio_state(name: str, q: np.ndarray, u: np.ndarray):
    """Pinocchio's (q, v) for mfm_sym's (q, u): a free flyer takes [x, quaternion(x, y, z, w)] and the
    body-frame velocity (Rᵀẋ, ω)."""
    if name != "floating_ur5":
        return q.copy(), u.copy()
    from scipy.spatial.transform import Rotation

    R = q[3:12].reshape(3, 3)
    quat = Rotation.from_matrix(R).as_quat()  # x, y, z, w
    qp = np.concatenate([q[:3], quat, q[12:]])
    vp = np.concatenate([R.T @ u[:3], u[3:6], u[6:]])
    return qp, vp


def velocity_map(name: str, q: np.ndarray) -> np.ndarray:
    """T with u = T v (mfm_sym's speeds from Pinocchio's velocity): R on a free base's linear part."""
    n = len(q) - (6 if name == "floating_ur5" else 0)
    T = np.eye(n)
    if name == "floating_ur5":
        T[:3, :3] = q[3:12].reshape(3, 3)
    return T
