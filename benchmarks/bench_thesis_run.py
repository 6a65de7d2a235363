"""Wall time of the thesis reproduction and of the study afloat (mfm_sym.thesis.reproduction, .beyond).

Each line times one call in this process, in order, so later calls reuse what earlier ones
compiled (as the book does): compiling section 4's model, one 150 s run (RK4, Δt = 0.05 s, R by
Eq. 68, motor torques at every sample), the thesis's ``getOmegaRK4``, the comparison and the
error budget, then compiling the model afloat, one 150 s run afloat (lie-rk4), the table of
section 4's simplifications and the default parameter study (3 × 3 runs of 60 s).

Run:  .venv/bin/python benchmarks/bench_thesis_run.py [--out results.json] [--skip-afloat]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time


def _timed(label: str, fn, rows: list) -> object:
    start = time.perf_counter()
    out = fn()
    rows.append((label, time.perf_counter() - start))
    print(f"{label:<58} {rows[-1][1]:8.2f} s", flush=True)
    return out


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
        _timed("one run afloat, 150 s, lie-rk4, with motor torques", lambda: by.at_sea_run(), rows)
        _timed("simplification_table() (10 rows of 150 s)", by.simplification_table, rows)
        _timed("parameter_study() default 3 x 3 grid of 60 s", by.parameter_study, rows)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    print(f"\nload average (1 min) during the run: {load:.2f} on {os.cpu_count()} CPUs")
    if args.out:
        with open(args.out, "w", encoding="utf-8") as fh:
            json.dump({"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
                       "load_average_1min": load, "timings_s": dict(rows)}, fh, indent=2)


if __name__ == "__main__":
    main()
