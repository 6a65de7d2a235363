"""Simulation speed and accuracy: rhs evaluations per second, the thesis's run, SO(3) over 10⁶ steps.

1. ``rhs`` evaluations per second (the lambdified, cse'd M*, forcing and kinematic rates of
   :class:`mfm_sym.numeric.NumericModel`, solved for u̇) at random states, for the full
   ship–crane and spatial chains of 2–10 links; with the time to derive and to lambdify.
2. The thesis's run (section 4): the simplified ship–crane with the thesis's numbers, 150 s at
   Δt = 0.05 s (3000 steps) with each fixed-step scheme, and ``solve_ivp`` (DOP853, rtol 1e-9):
   wall time, evaluations, max |RᵀR − I| and the error against a tight DOP853 run
   (rtol = atol = 1e-12): the max of ‖R − R_ref‖_F and ‖ω − ω_ref‖ over the first 10 s and
   over the whole run. With the printed boom inertia (t·m²) the ship tumbles (|ω| up to about
   10 rad/s) and the motion is chaotic, so every method's long-run error saturates; the run is
   repeated with the boom inertia read as kg·m² (:mod:`mfm_sym.thesis.errata`), a plausible boom.
3. ‖RᵀR − I‖ after 10⁶ steps of ``lie-rk4`` and ``midpoint`` (and ``rk4`` for contrast) on a
   torque-free rigid body written in numpy (the stepping code is the one every model uses).

Run:  .venv/bin/python benchmarks/bench_simulation.py [--max-links 10] [--steps 1000000] [--out benchmarks/results]
Writes ``simulation.json`` and ``simulation.md`` in ``--out``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from mfm_sym import derive, models  # noqa: E402
from mfm_sym.simulation import initial_state, simulate  # noqa: E402
from mfm_sym.simulation.integrators import System, integrate_fixed  # noqa: E402
from mfm_sym.simulation.layout import RotationBlock, StateLayout  # noqa: E402


def rhs_rate(name: str, min_seconds: float = 1.0) -> dict:
    t0 = time.perf_counter()
    dm = derive(models.ready_model(name))
    dm.M_star, dm.N_star_qdot, dm.F_star  # noqa: B018
    t1 = time.perf_counter()
    nm = dm.numeric
    t2 = time.perf_counter()
    p = models.default_parameters(name)
    rng = np.random.default_rng(0)
    states = []
    for _ in range(20):
        values = {c: float(rng.uniform(-1, 1)) for c in nm.coordinates if not c.startswith("R")}
        values.update({s: float(rng.normal()) for s in nm.speeds})
        if name == "ship_crane":
            values.update({"roll1": 0.1, "pitch1": -0.05, "yaw1": 0.3})
        q, u = initial_state(nm, values)
        states.append(np.concatenate([q, u]))
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < min_seconds:
        for y in states:
            nm.rhs(0.0, y, p)
        n += len(states)
    elapsed = time.perf_counter() - start
    return {"model": name, "dof": len(nm.speeds), "derive_s": t1 - t0, "lambdify_s": t2 - t1,
            "rhs_per_s": n / elapsed, "rhs_us": 1e6 * elapsed / n}


def thesis_run() -> list[dict]:
    from mfm_sym.thesis.parameters import model_parameters

    name = "simplified_ship_crane"
    dm = derive(models.ready_model(name))
    dm.numeric  # noqa: B018
    rows = []
    for boom_unit in ("tonne_m2", "kg_m2"):
        p = {k: v for k, v in model_parameters(boom_inertia_unit=boom_unit).items() if k in dm.parameters}
        T, dt = 150.0, 0.05
        ref = simulate(dm, T, dt, "solve_ivp", p, rtol=1e-12, atol=1e-12, energy=False)
        early = ref.t <= 10.0 + 1e-9
        for method in ("rk4", "midpoint", "lie-rk4", "solve_ivp"):
            start = time.perf_counter()
            res = simulate(dm, T, dt, method, p, energy=False)
            wall = time.perf_counter() - start
            eR = np.linalg.norm(res.R() - ref.R(), axis=(1, 2))
            ew = np.linalg.norm(res.u - ref.u, axis=1)
            rows.append({"boom_inertia": boom_unit, "method": method, "steps": res.stats["steps"],
                         "evaluations": res.stats["evaluations"], "wall_s": wall,
                         "max_orthogonality_error": res.stats["max_orthogonality_error"],
                         "max_abs_omega": float(np.max(np.abs(ref.u))),
                         "R_error_10s": float(eR[early].max()), "omega_error_10s": float(ew[early].max()),
                         "R_error_150s": float(eR.max()), "omega_error_150s": float(ew.max())})
    return rows


class EulerBody(System):
    """Torque-free rigid body in numpy: y = ω, ẏ = J⁻¹ (Jω × ω)."""

    def __init__(self, J):
        super().__init__()
        self.J = np.asarray(J, dtype=float)
        self.name = "euler_body"
        self.layout = StateLayout.from_blocks(9, 3, [RotationBlock("body", 1, np.arange(9), np.arange(3))])

    def vector_rate(self, t, rotations, y):
        J, w = self.J, y
        Jw = J * w
        return np.array([Jw[1] * w[2] - Jw[2] * w[1], Jw[2] * w[0] - Jw[0] * w[2], Jw[0] * w[1] - Jw[1] * w[0]]) / J


def orthogonality(method: str, steps: int, dt: float = 0.01, samples: int = 10) -> dict:
    body = EulerBody((1.0, 2.0, 3.0))
    z0 = np.concatenate([np.eye(3).ravel(), [0.4, 1.0, 0.3]])
    start = time.perf_counter()
    ts, zs, _ = integrate_fixed(body, method, 0.0, steps * dt, dt, z0, record_every=max(1, steps // samples))
    wall = time.perf_counter() - start
    errs = [float(np.linalg.norm(z[:9].reshape(3, 3).T @ z[:9].reshape(3, 3) - np.eye(3))) for z in zs]
    return {"method": method, "steps": steps, "dt": dt, "wall_s": wall, "us_per_step": 1e6 * wall / steps,
            "error_final": errs[-1], "error_max": max(errs), "error_series": errs}


def markdown(result: dict) -> str:
    out = ["## Simulation benchmark", "", f"Command: `{result['command']}`", "",
           f"Machine: {result['machine']}", ""]
    load = result.get("load_average")
    if load:
        text = load if isinstance(load, str) else f"{load[0]} at the start, {load[1]} at the end"
        out += [f"Load average (1 min): {text}. Wall times on a loaded machine are upper bounds; the errors do "
                "not depend on the load.", ""]
    out += [
           "### rhs evaluations (lambdify + cse, numeric solve of M* u̇ = forcing)", "",
           "| model | dof | derive (s) | lambdify (s) | rhs / s | µs / rhs |", "|---|---|---|---|---|---|"]
    for r in result["rhs"]:
        out.append(f"| {r['model']} | {r['dof']} | {r['derive_s']:.2f} | {r['lambdify_s']:.2f} | "
                   f"{r['rhs_per_s']:.0f} | {r['rhs_us']:.0f} |")
    out += ["", "### The thesis's run: simplified ship–crane, 150 s at Δt = 0.05 s", "",
            "Errors against DOP853 at rtol = atol = 1e-12: max of ‖R − R_ref‖_F and ‖ω − ω_ref‖ over the first "
            "10 s and over 150 s. Boom inertia as printed (t·m²: the ship tumbles, the motion is chaotic) and read "
            "as kg·m² (a plausible boom).", "",
            "| boom inertia | method | steps | rhs evaluations | wall (s) | max ‖RᵀR − I‖ | R err 10 s | ω err 10 s "
            "| R err 150 s | ω err 150 s |", "|---|---|---|---|---|---|---|---|---|---|"]
    for r in result["thesis_run"]:
        steps = r["steps"] if r["steps"] is not None else "adaptive"
        out.append(f"| {r['boom_inertia']} (max ‖ω‖ {r['max_abs_omega']:.2g} rad/s) | {r['method']} | {steps} | "
                   f"{r['evaluations']} | {r['wall_s']:.2f} | {r['max_orthogonality_error']:.1e} | "
                   f"{r['R_error_10s']:.1e} | {r['omega_error_10s']:.1e} | {r['R_error_150s']:.1e} | "
                   f"{r['omega_error_150s']:.1e} |")
    out += ["", "### ‖RᵀR − I‖ without re-orthonormalisation (torque-free body, Δt = 0.01, ω Δt ≈ 0.01)", "",
            "| method | steps | ‖RᵀR − I‖ final | max | µs / step |", "|---|---|---|---|---|"]
    for r in result["orthogonality"]:
        out.append(f"| {r['method']} | {r['steps']:.0e} | {r['error_final']:.1e} | {r['error_max']:.1e} | "
                   f"{r['us_per_step']:.0f} |")
    return "\n".join(out) + "\n"


def _load() -> float | None:
    try:
        return round(os.getloadavg()[0], 1)
    except (AttributeError, OSError):
        return None


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-links", type=int, default=10, help="longest chain (default 10)")
    ap.add_argument("--steps", type=int, default=1_000_000, help="steps of the orthogonality runs (default 1e6)")
    ap.add_argument("--rk4-steps", type=int, default=100_000, help="steps of the naive RK4 contrast run")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = ap.parse_args(argv)
    command = "python benchmarks/bench_simulation.py" + "".join(
        f" {a}" for a in (argv if argv is not None else sys.argv[1:]))
    result = {"command": command, "machine": f"{platform.processor() or platform.machine()}, "
              f"{os.cpu_count()} cores, Python {platform.python_version()}, numpy {np.__version__}", "rhs": [],
              "thesis_run": [], "orthogonality": []}
    load_start = _load()
    for name in ["ship_crane"] + [f"chain{n}" for n in range(2, args.max_links + 1)]:
        r = rhs_rate(name)
        result["rhs"].append(r)
        print(f"{name:12s} dof {r['dof']:2d}  derive {r['derive_s']:7.2f} s  lambdify {r['lambdify_s']:7.2f} s  "
              f"{r['rhs_per_s']:8.0f} rhs/s  ({r['rhs_us']:.0f} µs)", flush=True)
    for r in thesis_run():
        result["thesis_run"].append(r)
        print(f"thesis run ({r['boom_inertia']}) {r['method']:9s}  {r['wall_s']:6.2f} s  {r['evaluations']:6d} "
              f"evaluations  |RtR-I| {r['max_orthogonality_error']:.1e}  10 s: |R-Rref| {r['R_error_10s']:.1e} "
              f"|w-wref| {r['omega_error_10s']:.1e}  150 s: {r['R_error_150s']:.1e} {r['omega_error_150s']:.1e}",
              flush=True)
    for method, steps in (("lie-rk4", args.steps), ("midpoint", args.steps), ("rk4", args.rk4_steps)):
        r = orthogonality(method, steps)
        result["orthogonality"].append(r)
        print(f"orthogonality {method:9s} {steps:8d} steps: |RtR-I| = {r['error_final']:.2e} "
              f"(max {r['error_max']:.2e}), {r['us_per_step']:.0f} µs/step", flush=True)
    result["load_average"] = [load_start, _load()]
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "simulation.json").write_text(json.dumps(result, indent=2) + "\n")
    (args.out / "simulation.md").write_text(markdown(result))
    print(f"wrote {args.out / 'simulation.json'} and {args.out / 'simulation.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
