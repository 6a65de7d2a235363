"""The fresh book build: ``python book/build.py --fresh --output DIR`` into a new folder, timed.

Reports, for each repeat, the wall time, the CPU time of the build and everything it started
(user + system, from ``os.wait4``), the seconds ``book/execute_parallel.py`` gives each notebook,
and how busy the machine was: the load average before and after and the share of CPU time the
virtual machine's host took away while the build ran (*steal*, from ``/proc/stat``; 0 on a
machine of one's own). A build that had both cores to itself uses about 2 CPU seconds per wall
second while the notebooks run. The speed of the machine itself varies (a shared host): before
and after each build a fixed pure-Python loop is timed (*reference*, seconds; smaller is faster),
so that builds at different times can be compared.

Usage: ``python benchmarks/bench_book_build.py [--repeat N] [--jobs N [N ...]] [--kernels forked fresh]``
(several job counts, or the kernels forked by book/forked_kernels.py and kernels started as
programs of their own (``--no-fork``), take turns, so that they share the machine's changes of speed)
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _cpu_ticks() -> list[int] | None:
    try:
        return [int(x) for x in Path("/proc/stat").read_text().splitlines()[0].split()[1:]]
    except OSError:
        return None


def _steal(before: list[int] | None, after: list[int] | None) -> float:
    """The share of the machine's CPU time taken by the host between two ``/proc/stat`` readings."""
    if before is None or after is None:
        return float("nan")
    d = [b - a for a, b in zip(before, after)]
    return d[7] / sum(d) if len(d) > 7 and sum(d) else float("nan")


def reference_seconds() -> float:
    """CPU seconds of a fixed pure-Python loop (20 million additions of squares)."""
    start = time.process_time()
    total = 0
    for i in range(20_000_000):
        total += i * i
    return time.process_time() - start


def build_once(jobs: int | None, kernels: str = "forked") -> dict:
    with tempfile.TemporaryDirectory() as out:
        command = [sys.executable, str(REPO / "book" / "build.py"), "--fresh", "--output", out]
        if jobs:
            command += ["--jobs", str(jobs)]
        if kernels == "fresh":
            command += ["--no-fork"]
        load, ticks, start = os.getloadavg()[0], _cpu_ticks(), time.perf_counter()
        proc = subprocess.Popen(command, cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        log = proc.stdout.read()
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.perf_counter() - start
        steal = _steal(ticks, _cpu_ticks())
    if os.waitstatus_to_exitcode(status) != 0:
        raise SystemExit(f"the book build failed:\n{log[-3000:]}")
    executed = re.search(r"executed (\d+) notebooks in (\d+) s wall \((.*)\)", log)
    return {"wall_s": wall, "cpu_s": usage.ru_utime + usage.ru_stime, "load_before": load,
            "load_after": os.getloadavg()[0], "steal": steal,
            "execute_wall_s": float(executed.group(2)) if executed else float("nan"),
            "notebooks": executed.group(3) if executed else ""}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--jobs", type=int, nargs="+", default=[None],
                        help="notebooks executed at a time (default: one per core); several take turns")
    parser.add_argument("--kernels", nargs="+", choices=("forked", "fresh"), default=["forked"],
                        help="forked (the default of book/build.py) or fresh (--no-fork); several take turns")
    args = parser.parse_args(argv)
    print(f"{os.cpu_count()} cores; python book/build.py --fresh --output NEW_FOLDER [--jobs N] [--no-fork]", flush=True)
    for k in range(args.repeat):
        for jobs, kernels in [(j, c) for j in args.jobs for c in args.kernels]:
            before = reference_seconds()
            r = build_once(jobs, kernels)
            after = reference_seconds()
            print(f"run {k + 1}, jobs {jobs or os.cpu_count()}, {kernels} kernels: {r['wall_s']:.0f} s wall, "
                  f"{r['cpu_s']:.0f} s CPU, "
                  f"notebooks executed in {r['execute_wall_s']:.0f} s wall; load {r['load_before']:.1f} → "
                  f"{r['load_after']:.1f}, steal {100 * r['steal']:.0f} %, reference {before:.2f} → {after:.2f} s",
                  flush=True)
            print(f"  per notebook: {r['notebooks']}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
