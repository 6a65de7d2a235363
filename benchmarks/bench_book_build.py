"""The fresh book build: ``python book/build.py --fresh --output DIR`` into a new folder, timed.

Reports, for each repeat, the wall time, the CPU time of the build and everything it started
(user + system, from ``os.wait4``), the seconds ``book/execute_parallel.py`` gives each notebook,
and how busy the machine was: the load average before and after and the share of CPU time the
virtual machine's host took away while the build ran (*steal*, from ``/proc/stat``; 0 on a
machine of one's own). A build that had both cores to itself uses about 2 CPU seconds per wall
second while the notebooks run.

Usage: ``python benchmarks/bench_book_build.py [--repeat N] [--jobs N]``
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


def build_once(jobs: int | None) -> dict:
    with tempfile.TemporaryDirectory() as out:
        command = [sys.executable, str(REPO / "book" / "build.py"), "--fresh", "--output", out]
        if jobs:
            command += ["--jobs", str(jobs)]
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
    parser.add_argument("--jobs", type=int, default=None, help="notebooks executed at a time (default: cores)")
    args = parser.parse_args(argv)
    print(f"{os.cpu_count()} cores; python book/build.py --fresh --output NEW_FOLDER"
          + (f" --jobs {args.jobs}" if args.jobs else ""), flush=True)
    for k in range(args.repeat):
        r = build_once(args.jobs)
        print(f"run {k + 1}: {r['wall_s']:.0f} s wall, {r['cpu_s']:.0f} s CPU, notebooks executed in "
              f"{r['execute_wall_s']:.0f} s wall; load {r['load_before']:.1f} → {r['load_after']:.1f}, "
              f"steal {100 * r['steal']:.0f} %", flush=True)
        print(f"  per notebook: {r['notebooks']}", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
