"""The result of a simulation as a tidy object, with CSV and NPZ output.

Columns (one row per recorded time): ``t``; the free coordinates q (rotation entries
``R1_11`` … included); the free speeds u; for every free or spherical body α of a 3D model
``roll<α>``, ``pitch<α>``, ``yaw<α>`` (from R^(α), Z-Y-X, see
:mod:`mfm_sym.simulation.angles`); the energies ``K``, ``U`` and ``E`` = K + U (Eq. 38, 41);
and for each prescribed coordinate c the columns ``c``, ``c_dot``, ``c_ddot``.
"""

from __future__ import annotations

import csv
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .angles import ANGLE_NAMES, roll_pitch_yaw

__all__ = ["SimulationResult", "load_csv"]

_FORMAT_VERSION = 1


@dataclass
class SimulationResult:
    """Times, states, rotations, angles, energies and prescribed coordinates of one run."""

    model_name: str
    method: str
    t: np.ndarray  #: (N,)
    q: np.ndarray  #: (N, n_q), free coordinates
    u: np.ndarray  #: (N, n_u), free essential velocities
    coordinates: list[str]
    speeds: list[str]
    rotation_bodies: list[str]  #: names of the bodies with a rotation block
    rotation_indices: list[int]  #: their α
    rotation_q_index: list[list[int]]  #: positions of R^(α) (row-major) in q
    K: np.ndarray  #: (N,) kinetic energy; NaN if not computed
    U: np.ndarray  #: (N,) potential energy; NaN if not computed
    prescribed_names: list[str]
    prescribed: np.ndarray  #: (N, n_p, 3): (c, ċ, c̈) of each prescribed coordinate
    dt: float | None = None
    parameters: dict = field(default_factory=dict)
    stats: dict = field(default_factory=dict)  #: steps, evaluations, wall time, …

    # ------------------------------------------------------------------ derived quantities
    @property
    def E(self) -> np.ndarray:
        """Total energy K + U."""
        return self.K + self.U

    def R(self, body: str | int | None = None) -> np.ndarray:
        """R^(α)(t), shape (N, 3, 3), of the body named ``body`` (or its α; default: the first block)."""
        k = self._block(body)
        return self.q[:, self.rotation_q_index[k]].reshape(-1, 3, 3)

    def roll_pitch_yaw(self, body: str | int | None = None) -> np.ndarray:
        """(roll, pitch, yaw)(t), shape (N, 3), from R^(α) (Z-Y-X; see :mod:`mfm_sym.simulation.angles`)."""
        return roll_pitch_yaw(self.R(body))

    def orthogonality_error(self, body: str | int | None = None) -> np.ndarray:
        """‖RᵀR − I‖_F over time, shape (N,)."""
        R = self.R(body)
        return np.linalg.norm(np.einsum("nji,njk->nik", R, R) - np.eye(3), axis=(1, 2))

    def _block(self, body) -> int:
        if not self.rotation_bodies:
            raise KeyError(f"model {self.model_name!r} has no free or spherical body (no rotation matrix)")
        if body is None:
            return 0
        for k, (name, a) in enumerate(zip(self.rotation_bodies, self.rotation_indices)):
            if body == name or body == a:
                return k
        raise KeyError(f"no rotation block for body {body!r}; blocks: {', '.join(self.rotation_bodies)}")

    def columns(self) -> dict[str, np.ndarray]:
        """Every column by name, in output order (see the module docstring)."""
        out: dict[str, np.ndarray] = {"t": self.t}
        for i, n in enumerate(self.coordinates):
            out[n] = self.q[:, i]
        for i, n in enumerate(self.speeds):
            out[n] = self.u[:, i]
        for a in self.rotation_indices:
            angles = self.roll_pitch_yaw(a)
            for j, n in enumerate(ANGLE_NAMES):
                out[f"{n}{a}"] = angles[:, j]
        out["K"], out["U"], out["E"] = self.K, self.U, self.E
        for i, n in enumerate(self.prescribed_names):
            for j, suffix in enumerate(("", "_dot", "_ddot")):
                out[n + suffix] = self.prescribed[:, i, j]
        return out

    def __getitem__(self, name: str) -> np.ndarray:
        cols = self.columns()
        if name not in cols:
            raise KeyError(f"no column {name!r}; columns: {', '.join(cols)}")
        return cols[name]

    def final(self) -> dict[str, float]:
        """The last row, by column name."""
        return {k: float(v[-1]) for k, v in self.columns().items()}

    # ------------------------------------------------------------------ output
    def to_csv(self, path) -> Path:
        """Write all :meth:`columns` as CSV (a header row of names, then one row per time; 17 digits)."""
        path = Path(path)
        cols = self.columns()
        names = list(cols)
        data = np.column_stack([cols[n] for n in names])
        with path.open("w", newline="", encoding="utf-8") as fh:
            w = csv.writer(fh)
            w.writerow(names)
            for row in data:
                w.writerow([repr(float(x)) for x in row])
        return path

    def to_npz(self, path) -> Path:
        """Write the whole result (arrays, names, metadata) to a compressed ``.npz``; see :meth:`load_npz`."""
        path = Path(path)
        meta = {
            "format_version": _FORMAT_VERSION,
            "model_name": self.model_name,
            "method": self.method,
            "dt": self.dt,
            "coordinates": self.coordinates,
            "speeds": self.speeds,
            "rotation_bodies": self.rotation_bodies,
            "rotation_indices": self.rotation_indices,
            "rotation_q_index": self.rotation_q_index,
            "prescribed_names": self.prescribed_names,
            "parameters": {k: (float(v) if isinstance(v, (int, float)) else repr(v)) for k, v in self.parameters.items()},
            "stats": self.stats,
        }
        with path.open("wb") as fh:
            np.savez_compressed(fh, t=self.t, q=self.q, u=self.u, K=self.K, U=self.U, prescribed=self.prescribed,
                                meta=np.array(json.dumps(meta)))
        return path

    @classmethod
    def load_npz(cls, path) -> "SimulationResult":
        """Read a result written by :meth:`to_npz` (no pickles are loaded)."""
        with np.load(Path(path), allow_pickle=False) as f:
            meta = json.loads(str(f["meta"]))
            if meta.get("format_version") != _FORMAT_VERSION:
                raise ValueError(f"{path}: not a simulation result of format {_FORMAT_VERSION}")
            return cls(
                model_name=meta["model_name"], method=meta["method"], t=f["t"], q=f["q"], u=f["u"],
                coordinates=meta["coordinates"], speeds=meta["speeds"], rotation_bodies=meta["rotation_bodies"],
                rotation_indices=meta["rotation_indices"], rotation_q_index=meta["rotation_q_index"],
                K=f["K"], U=f["U"], prescribed_names=meta["prescribed_names"], prescribed=f["prescribed"],
                dt=meta["dt"], parameters=meta["parameters"], stats=meta["stats"],
            )

    def plot(self, path=None, *, title: str | None = None):
        """A figure of the configuration (roll/pitch/yaw or joint coordinates), the speeds and the energy.

        Uses :class:`matplotlib.figure.Figure` directly (no pyplot state, any backend). Saves to
        ``path`` if given; returns the figure.
        """
        from .plots import plot_result

        return plot_result(self, path, title=title)

    def __repr__(self) -> str:
        return (f"SimulationResult({self.model_name!r}, method={self.method!r}, {len(self.t)} samples, "
                f"t = {self.t[0]:g} … {self.t[-1]:g})")


def load_csv(path) -> dict[str, np.ndarray]:
    """Columns of a CSV written by :meth:`SimulationResult.to_csv`, by name."""
    with Path(path).open(newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    if not rows:
        raise ValueError(f"{path}: empty file")
    names, body = rows[0], rows[1:]
    data = np.array([[float(x) for x in r] for r in body], dtype=float).reshape(len(body), len(names))
    return {n: data[:, i] for i, n in enumerate(names)}
