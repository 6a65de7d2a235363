"""Where the rotation blocks sit in the state, and initial states by name.

The engine's state is z = [q, u] (see :mod:`mfm_sym.numeric`): a free base contributes x^(α)
(3) then R^(α) (9, row-major) to q and ẋ^(α), ω^(α) to u; a spherical root contributes R^(α)
(9) and ω^(α); a joint contributes its coordinate and rate. The Lie-group integrators split z
into the rotations R^(α) ∈ SO(3), one per free or spherical body of a 3D model, and the
*vector part* y = [q without the R blocks, u], which holds joint angles, positions and all
essential velocities (so the ω^(α) are read from y).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Sequence

import numpy as np

from ..model import Free, Model, Spherical
from .angles import rotation_from_roll_pitch_yaw

__all__ = ["RotationBlock", "StateLayout", "initial_state", "InitialStateError"]


class InitialStateError(ValueError):
    """An initial value names nothing in the model, or a given rotation is not in SO(3)."""


@dataclass(frozen=True)
class RotationBlock:
    """One SO(3) block: body α's R^(α) at ``q_index`` (9, row-major) and ω^(α) at ``u_index`` (3)."""

    body: str
    index: int  #: α
    q_index: np.ndarray
    u_index: np.ndarray


@dataclass(frozen=True)
class StateLayout:
    """The split of z = [q, u] into rotation blocks and the vector part y."""

    n_q: int
    n_u: int
    blocks: tuple[RotationBlock, ...]
    vector_q: np.ndarray  #: indices of q that are not rotation entries, in order

    @classmethod
    def of_model(cls, model: Model, coordinates: Sequence[str], speeds: Sequence[str]) -> "StateLayout":
        """The layout of a model's free state (names as in ``NumericModel.coordinates`` / ``speeds``)."""
        q_pos = {name: i for i, name in enumerate(coordinates)}
        u_pos = {name: i for i, name in enumerate(speeds)}
        blocks = []
        if model.dim == 3:
            for b in model.bodies:
                if isinstance(b.joint, (Free, Spherical)):
                    qi = np.array([q_pos[s.name] for s in b.R], dtype=int)
                    ui = np.array([u_pos[s.name] for s in b.speeds[-3:]], dtype=int)
                    blocks.append(RotationBlock(b.name, b.index, qi, ui))
        return cls.from_blocks(len(coordinates), len(speeds), blocks)

    @classmethod
    def from_blocks(cls, n_q: int, n_u: int, blocks: Sequence[RotationBlock]) -> "StateLayout":
        """A layout from explicit blocks (for hand-written systems)."""
        used = np.concatenate([b.q_index for b in blocks]) if blocks else np.zeros(0, dtype=int)
        vector_q = np.array([i for i in range(n_q) if i not in set(used.tolist())], dtype=int)
        return cls(n_q, n_u, tuple(blocks), vector_q)

    @property
    def n_vector(self) -> int:
        """Size of the vector part y = [q_vector, u]."""
        return len(self.vector_q) + self.n_u

    def split(self, z: np.ndarray) -> tuple[list[np.ndarray], np.ndarray]:
        """z = [q, u] → (rotations, y)."""
        q, u = z[: self.n_q], z[self.n_q:]
        rotations = [q[b.q_index].reshape(3, 3) for b in self.blocks]
        return rotations, np.concatenate([q[self.vector_q], u])

    def join(self, rotations: Sequence[np.ndarray], y: np.ndarray) -> np.ndarray:
        """(rotations, y) → z = [q, u]."""
        z = np.empty(self.n_q + self.n_u)
        nv = len(self.vector_q)
        z[self.vector_q] = y[:nv]
        for b, R in zip(self.blocks, rotations):
            z[b.q_index] = R.reshape(-1)
        z[self.n_q:] = y[nv:]
        return z

    def omegas(self, y: np.ndarray) -> list[np.ndarray]:
        """ω^(α) of every block (body components), read from the vector part."""
        nv = len(self.vector_q)
        return [y[nv + b.u_index] for b in self.blocks]


def _check_rotation(R, where: str) -> np.ndarray:
    R = np.asarray(R, dtype=float)
    if R.shape != (3, 3):
        raise InitialStateError(f"{where}: a rotation matrix must be 3x3, got shape {R.shape}")
    err = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if not np.all(np.isfinite(R)) or err > 1e-9 or np.linalg.det(R) < 0:
        raise InitialStateError(f"{where}: not a rotation matrix (max |RᵀR − I| = {err:.2e}, det = "
                                f"{np.linalg.det(R):.6g})")
    return R


def initial_state(numeric, values: Mapping[str, object] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(q0, u0) from ``numeric.initial_configuration()`` and zero speeds, overridden by ``values``.

    Keys of ``values``: a free coordinate (``theta1``, ``x1_3``), a free speed (``omega1_2``,
    ``phi_dot``), ``roll<α>``/``pitch<α>``/``yaw<α>`` for the rotation of free or spherical body α
    (Z-Y-X, see :mod:`mfm_sym.simulation.angles`), or ``R<α>`` with a 3×3 rotation matrix.
    Unknown names and prescribed coordinates raise :class:`InitialStateError`.
    """
    model = numeric.model
    layout = StateLayout.of_model(model, numeric.coordinates, numeric.speeds)
    q = np.array(numeric.initial_configuration(), dtype=float)
    u = np.zeros(len(numeric.speeds))
    values = dict(values or {})
    q_pos = {n: i for i, n in enumerate(numeric.coordinates)}
    u_pos = {n: i for i, n in enumerate(numeric.speeds)}
    rot_names = {}
    for b in layout.blocks:
        for k in ("roll", "pitch", "yaw", "R"):
            rot_names[f"{k}{b.index}"] = b
    angles: dict[int, list[float]] = {}
    prescribed = {s.name for s in model.prescriptions} | {s.name for s in model.prescribed_speeds}
    rotation_entries = {numeric.coordinates[i] for b in layout.blocks for i in b.q_index}
    for name, v in values.items():
        if name in rot_names:
            b = rot_names[name]
            if name.startswith("R"):
                q[b.q_index] = _check_rotation(v, f"initial {name}").reshape(-1)
                if b.index in angles:
                    raise InitialStateError(f"initial {name}: give R{b.index} or its angles, not both")
                angles[b.index] = None  # type: ignore[assignment]
            else:
                if angles.get(b.index, []) is None:
                    raise InitialStateError(f"initial {name}: give R{b.index} or its angles, not both")
                angles.setdefault(b.index, [0.0, 0.0, 0.0])
                angles[b.index][("roll", "pitch", "yaw").index(name.rstrip("0123456789"))] = _number(v, name)
        elif name in q_pos and name not in rotation_entries:
            q[q_pos[name]] = _number(v, name)
        elif name in u_pos:
            u[u_pos[name]] = _number(v, name)
        elif name in prescribed:
            raise InitialStateError(f"initial {name}: this coordinate is prescribed; its motion comes from the "
                                    "prescription")
        else:
            known = [n for n in numeric.coordinates if n not in rotation_entries]
            known += list(numeric.speeds) + sorted(rot_names)
            raise InitialStateError(f"initial {name!r}: not a coordinate, speed or rotation of model "
                                    f"{model.name!r} (known: {', '.join(known)})")
    for b in layout.blocks:
        a = angles.get(b.index)
        if a is not None:
            q[b.q_index] = rotation_from_roll_pitch_yaw(*a).reshape(-1)
    return q, u


def _number(v, name: str) -> float:
    try:
        x = float(v)
    except (TypeError, ValueError):
        raise InitialStateError(f"initial {name}: {v!r} is not a number") from None
    if not np.isfinite(x):
        raise InitialStateError(f"initial {name}: {v!r} is not finite")
    return x
