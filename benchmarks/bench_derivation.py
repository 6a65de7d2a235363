"""Derivation time and size: mfm_sym versus sympy.physics.mechanics.KanesMethod.

For the full ship–crane and spatial chains of 2–10 links, each measurement runs in a fresh
Python process (so sympy's cache starts empty) and times

* mfm_sym: ``derive(model)`` then M*, N* q̇ and F* (Eq. 61);
* KanesMethod: ``KanesMethod(...)`` then ``kanes_equations(bodies, loads)`` on the independent
  reference models of ``tests/reference/kane_models.py`` (same bodies, same generalized speeds).

It also reports the operation count after ``sympy.cse`` of the equations (M*, N* q̇ − F* for
mfm_sym; the mass matrix and forcing for Kane).

Run:  .venv/bin/python benchmarks/bench_derivation.py [--repeat 3] [--max-links 10] [--out benchmarks/results]
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

_CHILD = r"""
import json, sys, time
sys.path.insert(0, {tests!r})
import sympy as sp
which, name = sys.argv[1], sys.argv[2]
if which == "mfm":
    from mfm_sym import derive, models
    model = models.ship_crane() if name == "ship_crane" else models.chain(int(name[5:]))
    t0 = time.perf_counter()
    dm = derive(model)
    exprs = [dm.M_star, dm.N_star_qdot, dm.F_star]
    elapsed = time.perf_counter() - t0
    out = [dm.M_star, dm.F_star - dm.N_star_qdot]
else:
    from sympy.physics.mechanics import KanesMethod
    from reference import kane_models as km
    build = km._BUILDERS["ship_crane"]() if name == "ship_crane" else km._chain(int(name[5:]))
    t0 = time.perf_counter()
    kane = KanesMethod(build.N, q_ind=build.q, u_ind=build.u, kd_eqs=build.kd)
    kane.kanes_equations(build.bodies, build.loads)
    elapsed = time.perf_counter() - t0
    out = [kane.mass_matrix, kane.forcing]
repl, red = sp.cse(out)
ops = sum(sp.count_ops(e) for _, e in repl) + sum(sp.count_ops(e) for e in red)
print(json.dumps({{"seconds": elapsed, "cse_ops": int(ops)}}))
"""


def measure(which: str, name: str) -> dict:
    code = _CHILD.format(tests=str(ROOT / "tests"))
    res = subprocess.run([sys.executable, "-c", code, which, name], capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(res.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--max-links", type=int, default=10)
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    ap.add_argument("--mfm-only", action="store_true",
                    help="time mfm_sym only (KanesMethod takes minutes on long chains); writes derivation_mfm.*")
    args = ap.parse_args()
    cases = ["ship_crane"] + [f"chain{n}" for n in range(2, args.max_links + 1)]
    rows = []
    for name in cases:
        row = {"model": name}
        for which in ("mfm",) if args.mfm_only else ("mfm", "kane"):
            runs = [measure(which, name) for _ in range(args.repeat)]
            secs = [r["seconds"] for r in runs]
            row[f"{which}_s_median"] = statistics.median(secs)
            row[f"{which}_s_min"] = min(secs)
            row[f"{which}_s_max"] = max(secs)
            row[f"{which}_cse_ops"] = runs[0]["cse_ops"]
        rows.append(row)
        if args.mfm_only:
            print(f"{name:11s} mfm {row['mfm_s_median']:7.3f} s ({row['mfm_cse_ops']:6d} ops)", flush=True)
            continue
        row["ratio"] = row["mfm_s_median"] / row["kane_s_median"]
        print(f"{name:11s} mfm {row['mfm_s_median']:7.3f} s ({row['mfm_cse_ops']:6d} ops)   "
              f"Kane {row['kane_s_median']:7.3f} s ({row['kane_cse_ops']:6d} ops)   mfm/Kane {row['ratio']:.2f}",
              flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.mfm_only:
        meta = {"python": platform.python_version(), "machine": platform.machine(), "repeat": args.repeat,
                "command": "python benchmarks/bench_derivation.py --mfm-only"}
        (args.out / "derivation_mfm.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")
        lines = ["| model | mfm_sym derive (s) | cse ops |", "|---|---|---|"]
        lines += [f"| {r['model']} | {r['mfm_s_median']:.3f} [{r['mfm_s_min']:.3f}–{r['mfm_s_max']:.3f}] | "
                  f"{r['mfm_cse_ops']} |" for r in rows]
        (args.out / "derivation_mfm.md").write_text("\n".join(lines) + "\n")
        return
    meta = {"python": platform.python_version(), "machine": platform.machine(), "processor": platform.processor(),
            "repeat": args.repeat, "command": "python benchmarks/bench_derivation.py"}
    (args.out / "derivation.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=2) + "\n")
    lines = ["| model | mfm_sym derive (s) | KanesMethod (s) | mfm/Kane | cse ops mfm_sym | cse ops Kane |",
             "|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['model']} | {r['mfm_s_median']:.3f} [{r['mfm_s_min']:.3f}–{r['mfm_s_max']:.3f}] | "
                     f"{r['kane_s_median']:.3f} [{r['kane_s_min']:.3f}–{r['kane_s_max']:.3f}] | {r['ratio']:.2f} | "
                     f"{r['mfm_cse_ops']} | {r['kane_cse_ops']} |")
    (args.out / "derivation.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
