"""Independent references for the tests, and random physically valid states and parameters.

:mod:`reference.kane_models` re-derives every ready model with ``sympy.physics.mechanics``
(Kane's method) without using :mod:`mfm_sym`'s kinematics or kinetics (and the systems of
``test_spherical_joints.py`` and ``test_joint_orientation.py``); :mod:`reference.pinocchio_models`
reads URDF robots with Pinocchio and maps its state to ours. This module draws the
random inputs the comparisons run on:

* parameters by name: masses m… > 0, principal moments J…1, J…2, J…3 (or A, A, C) that satisfy
  the triangle inequalities, lengths l…, L… > 0, offsets h…, d…, c… of either sign, g > 0,
  loads (Fw…, Mw…, Mc, Mb, tau…) of either sign or zero;
* states by name: positions x…, rotation matrices R…_ij (uniform on SO(3), away from the
  3-2-1 gimbal lock |R_31| → 1 that the reference's own angles cannot pass), joint angles,
  and speeds.

>>> import numpy as np
>>> rng = np.random.default_rng(0)
>>> R = random_rotation(rng)
>>> bool(np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0))
True
>>> J = principal_inertia(rng)
>>> bool(J.min() > 0 and all(J[i] + J[j] >= J[k] for i, j, k in [(0, 1, 2), (1, 2, 0), (2, 0, 1)]))
True
"""

from __future__ import annotations

import re
from typing import Iterable, Sequence

import numpy as np

__all__ = [
    "LOAD_NAMES",
    "random_rotation",
    "principal_inertia",
    "random_parameters",
    "random_state",
    "row_relative_error",
]

#: Parameter names that are applied loads (external or motor), not properties of the bodies.
LOAD_NAMES = re.compile(r"^(Fw\d|Mw\d|Mc|Mb|tau\d+)$")

#: Largest |R_31| accepted for a random rotation (3-2-1 angles: R_31 = −sin θ2).
GIMBAL_LIMIT = 0.9


def random_rotation(rng: np.random.Generator, gimbal_limit: float = GIMBAL_LIMIT) -> np.ndarray:
    """A rotation matrix, uniform on SO(3) (a random unit quaternion) but with |R_31| ≤ ``gimbal_limit``."""
    while True:
        w, x, y, z = rng.normal(size=4)
        n = np.sqrt(w * w + x * x + y * y + z * z)
        w, x, y, z = w / n, x / n, y / n, z / n
        R = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
            ]
        )
        if abs(R[2, 0]) <= gimbal_limit:
            return R


def principal_inertia(rng: np.random.Generator, scale: float = 1.0) -> np.ndarray:
    """Principal moments of a real body: J1 = σ2 + σ3, J2 = σ1 + σ3, J3 = σ1 + σ2 with σi > 0
    the second moments of its mass, so every triangle inequality holds."""
    s = rng.uniform(0.1, 1.0, size=3) * scale
    return np.array([s[1] + s[2], s[0] + s[2], s[0] + s[1]])


def _inertia_groups(names: Sequence[str], dim: int) -> dict[str, list[str]]:
    """3D principal-moment triples: J1..J3 → 'J', J21..J23 → 'J2'; 2D: each J… alone."""
    groups: dict[str, list[str]] = {}
    for n in names:
        if re.fullmatch(r"J\d*", n):
            key = n[:-1] if dim == 3 else n
            groups.setdefault(key, []).append(n)
    if dim == 3:
        for key, members in groups.items():
            if len(members) != 3:
                raise ValueError(f"inertia names {members} do not form a triple of principal moments")
    return groups


def random_parameters(
    names: Iterable[str], dim: int, rng: np.random.Generator, *, loads: bool = True
) -> dict[str, float]:
    """Random physically valid values for the parameter ``names`` of a ready model.

    ``loads=False`` sets every applied load (see :data:`LOAD_NAMES`) to zero. An unknown name
    raises ``ValueError`` naming it, so a new parameter cannot slip in with a meaningless value.
    """
    names = list(names)
    p: dict[str, float] = {}
    for key, members in _inertia_groups(names, dim).items():
        if dim == 3:
            for n, v in zip(sorted(members), principal_inertia(rng)):
                p[n] = float(v)
        else:
            p[members[0]] = float(rng.uniform(0.05, 1.0))
    if "A" in names and "C" in names:  # symmetric top (A, A, C): C ≤ 2A
        a = rng.uniform(0.2, 1.0)
        p["A"], p["C"] = float(a), float(a * rng.uniform(0.2, 1.9))
    for n in names:
        if n in p:
            continue
        if LOAD_NAMES.match(n):
            p[n] = float(rng.normal()) if loads else 0.0
        elif re.fullmatch(r"m\d*", n):
            p[n] = float(rng.uniform(0.5, 3.0))
        elif re.fullmatch(r"[lL]\d*", n):
            p[n] = float(rng.uniform(0.3, 1.5))
        elif re.fullmatch(r"[hdc]\d", n):
            p[n] = float(rng.uniform(-1.0, 1.0))
        elif n == "g":
            p[n] = float(rng.uniform(5.0, 15.0))
        elif n == "A":  # prescribed boom amplitude (rad)
            p[n] = float(rng.uniform(0.2, 1.4))
        elif n == "f":  # prescribed boom frequency (Hz)
            p[n] = float(rng.uniform(0.02, 0.5))
        elif n == "phi_rate":
            p[n] = float(rng.uniform(-0.5, 0.5))
        else:
            raise ValueError(f"random_parameters: no rule for parameter {n!r}")
    return p


def random_state(
    coordinates: Sequence[str], speeds: Sequence[str], rng: np.random.Generator, speed_scale: float = 1.0
) -> tuple[np.ndarray, np.ndarray]:
    """Random (q, u) laid out by name: x…_i positions, R{α}_ij rotation entries (one rotation
    per body α, see :func:`random_rotation`), any other coordinate an angle; speeds normal."""
    q = np.empty(len(coordinates))
    rotations: dict[str, np.ndarray] = {}
    for i, n in enumerate(coordinates):
        m = re.fullmatch(r"R(\d+)_([123])([123])", n)
        if m:
            R = rotations.setdefault(m.group(1), random_rotation(rng))
            q[i] = R[int(m.group(2)) - 1, int(m.group(3)) - 1]
        elif re.fullmatch(r"x\d+_\d", n):
            q[i] = rng.uniform(-2.0, 2.0)
        else:
            q[i] = rng.uniform(-np.pi, np.pi)
    u = rng.normal(size=len(speeds)) * speed_scale
    return q, u


def row_relative_error(a, b, floor: float = 1e-4) -> float:
    """Largest row-wise relative difference of ``a`` against the reference ``b``.

    Row i of a matrix (an entry of a vector) is measured as ‖a_i − b_i‖ / max(‖b_i‖, floor·‖b‖):
    relative to the row itself, but never to less than ``floor`` of the whole, so that a row
    that cancels to almost nothing is judged on the scale of the others rather than on round-off.
    """
    a = np.atleast_1d(np.asarray(a, dtype=float))
    b = np.atleast_1d(np.asarray(b, dtype=float))
    if a.shape != b.shape:
        raise ValueError(f"row_relative_error: shapes differ, {a.shape} vs {b.shape}")
    a2 = a.reshape(a.shape[0], -1)
    b2 = b.reshape(b.shape[0], -1)
    whole = np.linalg.norm(b2)
    if whole == 0.0:
        return float(np.linalg.norm(a2))
    rows = np.linalg.norm(b2, axis=1)
    diff = np.linalg.norm(a2 - b2, axis=1)
    return float(np.max(diff / np.maximum(rows, floor * whole)))
