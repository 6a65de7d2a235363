"""Wall time of the thesis reproduction and of the study afloat (mfm_sym.thesis.reproduction, .beyond).

Each line times one call in this process, in order, so later calls reuse what earlier ones
compiled (as the book does): compiling section 4's model, one 150 s run (RK4, Δt = 0.05 s, R by
Eq. 68, motor torques at every sample), the thesis's ``getOmegaRK4``, the comparison and the
error budget, then compiling the model afloat, one 150 s run afloat (lie-rk4), the table of
section 4's simplifications and the default parameter study (3 × 3 runs of 60 s). The runs take
the C loop when a C compiler is found (``CompiledEquations.integrate``, backend ``"auto"``; a
model's first run then includes building its library). After compiling the model afloat, one
100 s run afloat is timed with each loop (and the build of the C library between them); the
last line is chapter 12's convergence report (three DOP853 runs at rtol 1e-12, the compiled
right-hand side).

Run:  .venv/bin/python benchmarks/bench_thesis_run.py [--out results.json] [--skip-afloat]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time


def _timed(label: str, fn, rows: list) -> object:
    start, cpu = time.perf_counter(), time.process_time()
    out = fn()
    rows.append((label, time.perf_counter() - start))
    print(f"{label:<58} {rows[-1][1]:8.3f} s wall {time.process_time() - cpu:8.3f} s CPU", flush=True)
    return out


def _loops(by, rows: list) -> None:
    """One 100 s run afloat from rest (lie-rk4, Δt = 0.05 s) in Python and in C."""
    import numpy as np

    from mfm_sym.numeric.build import compiler_found

    eqs = by.compiled_at_sea(False)
    pv = eqs.parameter_vector(by.afloat_parameters())
    z0 = np.zeros(len(eqs.coordinates) + len(eqs.speeds))
    z0[3:12] = np.eye(3).reshape(-1)
    run = lambda backend: eqs.integrate("lie-rk4", 0.0, 100.0, 0.05, z0, pv, backend=backend)  # noqa: E731
    _, z_py = _timed("100 s afloat, the Python loop", lambda: run("python"), rows)
    if compiler_found():
        _timed("build the C library of the model afloat", lambda: eqs.derived.compile(explicit=True), rows)
        _, z_c = _timed("100 s afloat, the C loop", lambda: run("c"), rows)
        print(f"{'max |z_C - z_Python|':<58} {np.abs(z_c - z_py).max():8.1e}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", help="write the timings as JSON to this file")
    ap.add_argument("--skip-afloat", action="store_true", help="time only the reproduction of section 4")
    args = ap.parse_args()

    rows: list[tuple[str, float]] = []
    from mfm_sym.thesis import reproduction as rp

    _timed("compile section 4's model (derive + lambdify)", lambda: rp.compiled("rate"), rows)
    _timed("one simplified run, 150 s, with motor torques", lambda: rp.simplified_run(rp.Case()), rows)
    _timed("the thesis's getOmegaRK4 (printed f1-f3)", lambda: rp.thesis_code_run(), rows)
    _timed("thesis_comparison()", rp.thesis_comparison, rows)
    _timed("error_budget() (6 runs, cached ones reused)", rp.error_budget, rows)
    if not args.skip_afloat:
        from mfm_sym.thesis import beyond as by

        _timed("compile the model afloat (derive + lambdify)", lambda: by.compiled_at_sea(False), rows)
        _loops(by, rows)
        _timed("one run afloat, 150 s, lie-rk4, with motor torques", lambda: by.at_sea_run(), rows)
        _timed("simplification_table() (10 rows of 150 s)", by.simplification_table, rows)
        _timed("parameter_study() default 3 x 3 grid of 60 s", by.parameter_study, rows)
        from mfm_sym.thesis import chaos

        _timed("chaos.convergence_report (3 DOP853 runs, rtol 1e-12)",
               lambda: chaos.convergence_report(rp.thesis_grid_case(boom_motion="rate")), rows)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\nload average (1 min) during the run: {load:.2f} on {os.cpu_count()} CPUs")
    if args.out:
        with open(args.out, "w", encoding="utf-8") as fh:
            json.dump({"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
                       "load_average_1min": load, "timings_s": dict(rows)}, fh, indent=2)


if __name__ == "__main__":
    main()
