"""URDF robots: import, derivation (M*, N* q̇, F*) and lambdify times, exact numbers against floats.

For the UR5, Panda (fingers locked), Solo (floating base) and TIAGo as a 6-DOF arm (every joint
but arm_1 … arm_6 locked: 42 locked and 29 fixed joints merge their links into the base and the
arm's links, the case whose merged float inertias once stalled sympy's assumption queries) URDFs of ``example-robot-data``, each
measurement runs in a fresh Python process and times ``Model.from_urdf`` (with ``exact=True``:
numbers as rationals, π/2 as π/2; or ``exact=False``: floats), ``derive`` with M*, N* q̇ and F*,
and building the numeric functions (lambdify + cse).

Run:  .venv/bin/python benchmarks/bench_urdf.py [--repeat 1] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import platform
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

ROBOTS = {
    "ur5": ("ur5_robot.urdf", False, ()),
    "panda": ("panda_description/urdf/panda.urdf", False, ("panda_finger_joint1", "panda_finger_joint2")),
    "solo": ("solo_description/robots/solo.urdf", True, ()),
    "tiago_arm": ("tiago_description/robots/tiago.urdf", False, "all but arm_[1-6]_joint"),
}

_CHILD = r"""
import json, re, sys, time
from importlib.metadata import distribution
import sympy as sp
from mfm_sym import Model, derive
rel, floating, locked, exact = json.loads(sys.argv[1])
path = next(str(f.locate()) for f in distribution("example-robot-data").files if str(f).endswith(rel))
if isinstance(locked, str):  # "all but <pattern>": lock every movable joint whose name does not match
    keep = locked.removeprefix("all but ")
    text = open(path, encoding="utf-8").read()
    movable = [m.group(1) for m in re.finditer(r'<joint\s+name="([^"]+)"\s+type="(?:revolute|continuous|prismatic)"', text)]
    locked = [n for n in movable if not re.fullmatch(keep, n)]
c0 = time.process_time()
t0 = time.perf_counter()
model = Model.from_urdf(path, floating_base=floating, locked=locked, exact=exact)
t1 = time.perf_counter()
dm = derive(model)
exprs = [dm.M_star, dm.N_star_qdot, dm.F_star]
t2 = time.perf_counter()
nm = dm.numeric  # built on first use: one call of each function builds them all
nm.accelerations(0.0, [0.0] * len(dm.coordinates), [0.0] * len(dm.speeds), dm.default_parameters)
t3 = time.perf_counter()
print(json.dumps({"import": t1 - t0, "derive": t2 - t1, "lambdify": t3 - t2, "dof": len(dm.speeds),
                  "cpu": time.process_time() - c0, "locked": len(locked)}))
"""


def measure(name: str, exact: bool) -> dict:
    rel, floating, locked = ROBOTS[name]
    out = subprocess.run([sys.executable, "-c", _CHILD, json.dumps([rel, floating, locked if isinstance(locked, str) else list(locked), exact])],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--json", metavar="FILE")
    ap.add_argument("--robots", nargs="+", choices=list(ROBOTS), default=list(ROBOTS))
    args = ap.parse_args(argv)
    rows = []
    print(f"machine: {platform.machine()}, Python {platform.python_version()}")
    print("| robot | DOF | locked joints | numbers | import (s) | derive M*, N* q̇, F* (s) | lambdify + cse (s) | "
          "all three, CPU (s) |")
    print("|---|---|---|---|---|---|---|---|")
    for name in args.robots:
        for exact in (True, False):
            best = min((measure(name, exact) for _ in range(args.repeat)), key=lambda r: r["derive"])
            rows.append({"robot": name, "exact": exact, **best})
            print(f"| {name} | {best['dof']} | {best['locked']} | {'exact' if exact else 'floats'} | "
                  f"{best['import']:.2f} | {best['derive']:.2f} | {best['lambdify']:.2f} | {best['cpu']:.2f} |", flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
