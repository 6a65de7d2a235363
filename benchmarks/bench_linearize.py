"""Benchmark: exact Jacobians (A, B) per second, against central differences of the compiled rhs.

For the ship afloat with its motors as inputs (``models.ship_crane_at_sea(actuated=True)``: 8
essential velocities, 16 tangent states, 2 inputs) this times, at the static equilibrium:

* ``exact, lambdify``: ``dm.linearize(q, u, p)`` (sympy's lambdified Jacobian entries, M* and the
  forcing from the lambdified backend);
* ``exact, C``: ``dm.linearize(q, u, p, backend=dm.compile())`` (the generated C of
  :mod:`mfm_sym.codegen.jacobians`);
* ``CasADi``: ``dm.to_casadi().jacobians`` (the same entries as CasADi SX, M* solved in MX);
* ``central differences, C``: 2 · (16 + 2) evaluations of the compiled rhs (what a numeric
  library would do; not exact).

Usage::

    python benchmarks/bench_linearize.py [--seconds 1.0]

Rates are per second of CPU time of this process (other work on a shared machine does not count),
the best of three runs of at least ``--seconds`` each. The one-time costs (differentiation,
lambdify, C build, CasADi translation) are printed first.
"""

from __future__ import annotations

import argparse
import os
import platform
import time

import numpy as np


def rate(fn, seconds: float) -> float:
    best = 0.0
    for _ in range(3):
        n, t0 = 0, time.process_time()
        while True:
            fn()
            n += 1
            el = time.process_time() - t0
            if el >= seconds:
                break
        best = max(best, n / el)
    return best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=1.0)
    args = ap.parse_args()
    from mfm_sym import derive, models

    t0 = time.perf_counter()
    dm = derive(models.ship_crane_at_sea(actuated=True))
    p = dict(dm.default_parameters)
    eq = dm.equilibrium(p, solve_inputs=["Mb"])
    p.update(eq.inputs)
    q, u = eq.q, np.zeros(len(dm.speeds))
    print(f"derive, differentiate, lambdify, equilibrium: {time.perf_counter() - t0:.1f} s")
    t0 = time.perf_counter()
    cm = dm.compile()
    dm.linearize(q, u, p, backend=cm)
    print(f"C build of the model and of its Jacobians: {time.perf_counter() - t0:.1f} s")
    t0 = time.perf_counter()
    cas = dm.to_casadi()
    P, W = cas.parameter_vector(p), cas.input_vector(p)
    print(f"CasADi translation: {time.perf_counter() - t0:.1f} s")
    lay = dm.linear.layout
    y0 = np.concatenate([q, u])

    def differences():
        h = 1e-6
        for k in range(lay.nt + len(u)):
            for s in (h, -h):
                y = y0.copy()
                if k < lay.nt:
                    y[:len(q)] = lay.retract(q, np.eye(lay.nt)[k] * s)
                else:
                    y[len(q) + k - lay.nt] += s
                cm.rhs(0.0, y, p)
        for n in dm.inputs:
            for s in (h, -h):
                cm.rhs(0.0, y0, {**p, n: p[n] + s})

    rows = [("exact, lambdify", lambda: dm.linearize(q, u, p)),
            ("exact, C", lambda: dm.linearize(q, u, p, backend=cm)),
            ("CasADi jacobians", lambda: cas.jacobians(0.0, q, u, P, W)),
            ("central differences, C rhs", differences)]
    print(f"\nmachine: {platform.processor() or platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}")
    print("| Jacobians of ship_crane_at_sea_actuated (16 states, 2 inputs) | (A, B) per CPU second |")
    print("|---|---|")
    for name, fn in rows:
        print(f"| {name} | {rate(fn, args.seconds):,.0f} |")


if __name__ == "__main__":
    main()
