"""Plots of a :class:`~mfm_sym.simulation.results.SimulationResult` (matplotlib, no pyplot state)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .angles import ANGLE_NAMES

__all__ = ["plot_result"]


def plot_result(result, path=None, *, title: str | None = None):
    """Stacked panels sharing the time axis: orientation (roll, pitch, yaw of each rotation
    block, unwrapped), scalar coordinates (prescribed ones dashed), speeds, energy.
    Empty panels are left out. Saves to ``path`` (format from the suffix) if given."""
    from matplotlib.figure import Figure

    t = result.t
    panels = []
    if result.rotation_bodies:
        panels.append("orientation")
    rot_entries = {i for idx in result.rotation_q_index for i in idx}
    scalar = [i for i in range(len(result.coordinates)) if i not in rot_entries]
    if scalar or result.prescribed_names:
        panels.append("coordinates")
    if result.speeds:
        panels.append("speeds")
    if np.any(np.isfinite(result.K)):
        panels.append("energy")
    fig = Figure(figsize=(8.0, 2.4 * max(1, len(panels)) + 0.6), layout="constrained")
    axes = fig.subplots(len(panels), 1, sharex=True, squeeze=False)[:, 0] if panels else []
    for ax, panel in zip(axes, panels):
        if panel == "orientation":
            for body, a in zip(result.rotation_bodies, result.rotation_indices):
                angles = np.unwrap(result.roll_pitch_yaw(a), axis=0)
                for j, n in enumerate(ANGLE_NAMES):
                    ax.plot(t, angles[:, j], label=f"{n}$^{{({a})}}$ ({body})")
            ax.set_ylabel("angle [rad]")
        elif panel == "coordinates":
            for i in scalar:
                ax.plot(t, result.q[:, i], label=result.coordinates[i])
            for i, n in enumerate(result.prescribed_names):
                ax.plot(t, result.prescribed[:, i, 0], "--", label=f"{n} (prescribed)")
            ax.set_ylabel("coordinate")
        elif panel == "speeds":
            for i, n in enumerate(result.speeds):
                ax.plot(t, result.u[:, i], label=n)
            ax.set_ylabel("speed")
        else:
            ax.plot(t, result.K, label="K")
            ax.plot(t, result.U, label="U")
            ax.plot(t, result.E, "k", lw=1.0, label="K + U")
            ax.set_ylabel("energy")
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small", ncol=3)
    if panels:
        axes[-1].set_xlabel("t [s]")
    fig.suptitle(title or f"{result.model_name} ({result.method}"
                 + (f", Δt = {result.dt:g})" if result.dt else ")"))
    if path is not None:
        fig.savefig(Path(path), dpi=120)
    return fig
