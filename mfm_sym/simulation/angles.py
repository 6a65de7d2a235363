"""Roll, pitch and yaw of a rotation matrix (aerospace / ship convention, Z-Y-X).

Convention: R = R3(yaw) R2(pitch) R1(roll), with R = R^(α) taking body components to inertial
components (e^(α) = e R^(α), thesis Eq. 5) and R1, R2, R3 the elementary rotations about e1,
e2, e3 (Eq. 19, 26). For a ship with e1 toward the bow, e2 to port and e3 up, roll is the
heel about the ship's length, pitch the trim about its width and yaw the heading.

Angles come from R itself (not by integrating rates):
roll = atan2(R32, R33), pitch = atan2(−R31, √(R11² + R21²)), yaw = atan2(R21, R11), with
roll and yaw in (−π, π] and pitch in [−π/2, π/2]. At pitch = ±π/2 (gimbal lock, R31 = ∓1)
only roll ∓ yaw is defined; yaw is then reported as 0.

>>> import numpy as np
>>> R = rotation_from_roll_pitch_yaw(0.1, -0.2, 0.3)
>>> np.round(roll_pitch_yaw(R), 12)
array([ 0.1, -0.2,  0.3])
"""

from __future__ import annotations

import numpy as np

from ..lie.numeric import rot1, rot2, rot3

__all__ = ["roll_pitch_yaw", "rotation_from_roll_pitch_yaw", "ANGLE_NAMES"]

#: Names of the three angles, in the order returned by :func:`roll_pitch_yaw`.
ANGLE_NAMES = ("roll", "pitch", "yaw")

_GIMBAL = 1e-12


def rotation_from_roll_pitch_yaw(roll: float, pitch: float, yaw: float) -> np.ndarray:
    """R = R3(yaw) R2(pitch) R1(roll)."""
    return rot3(yaw) @ rot2(pitch) @ rot1(roll)


def roll_pitch_yaw(R) -> np.ndarray:
    """(roll, pitch, yaw) of one rotation (shape (3, 3)) or of a series (shape (N, 3, 3)).

    Returns shape (3,) or (N, 3). See the module docstring for the convention.
    """
    R = np.asarray(R, dtype=float)
    if R.shape[-2:] != (3, 3):
        raise ValueError(f"roll_pitch_yaw: expected rotation matrices of shape (..., 3, 3), got {R.shape}")
    c2 = np.hypot(R[..., 0, 0], R[..., 1, 0])
    pitch = np.arctan2(-R[..., 2, 0], c2)
    regular = c2 > _GIMBAL
    roll = np.where(regular, np.arctan2(R[..., 2, 1], R[..., 2, 2]),
                    # gimbal lock: yaw := 0, so R = R2(pitch) R1(roll) and row 2 is (0, cos roll, −sin roll)
                    np.arctan2(-R[..., 1, 2], R[..., 1, 1]))
    yaw = np.where(regular, np.arctan2(R[..., 1, 0], R[..., 0, 0]), 0.0)
    return np.stack([roll, pitch, yaw], axis=-1)
