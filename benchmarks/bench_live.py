"""Live cells in the browser: cold load of Python in the page, and the ship–crane derivation there.

Serves a built book (``book/build.py``; ``--only ch04_pendulum`` is enough, every page carries its
live cell) with Python's ``http.server`` on 127.0.0.1, opens chapter 11 in headless Chromium with
a fresh profile (an empty HTTP cache) for every repeat, and times

* page: navigation to the load event (the static page, MathJax not included);
* cold load: a new Web Worker to Pyodide with sympy, mpmath and mfm_sym imported (``MFMLive.loadedIn``);
* ship–crane in the page: Run on chapter 11's unedited live cell (``models.ship_crane()``, every step
  of the derivation rendered), once in Python (the worker's own time) and until the page shows
  it typeset (request, rendering and MathJax), the first step shown (steps appear as they are
  computed), and the longest task on the page's main thread meanwhile (how long the page could
  not answer: MathJax typesetting one step);
* second visit: the same page opened again in the same profile, Python restored from the memory
  snapshot the first visit stored (the site's files from the service worker's cache) (``MFMLive.loadedIn``);
* ship–crane in CPython: the same cell through the same runner (book/live/runner.py) in a fresh
  process, for the ratio, and again with the display forms the book ships (``display.json``).

and, without a browser, the main job in CPython: ``mfm derive ship_crane --markdown ship_crane.md
--tex ship_crane.tex`` in a fresh process (wall and CPU time, the load average before and after).

Run:  python book/build.py --only ch04_pendulum && python benchmarks/bench_live.py [--repeat 1]
      [--html book/_build/html] [--out benchmarks/results] [--main-job-only]
Writes live.json and live.md to the output folder.
"""

from __future__ import annotations

import argparse
import functools
import http.server
import json
import platform
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from chromium import CHROMIUM, Chromium  # noqa: E402

_CPYTHON = r"""
import importlib.util, json, sys, time
spec = importlib.util.spec_from_file_location("runner", sys.argv[1])
runner = importlib.util.module_from_spec(spec); spec.loader.exec_module(runner)
source = open(sys.argv[2], encoding="utf8").read()
runner.start(sys.argv[3] if len(sys.argv) > 3 else None)   # with the book's display forms (display.json)?
t0 = time.perf_counter(); result = runner.run_cell(source); elapsed = time.perf_counter() - t0
assert result["ok"], result.get("error")
print(json.dumps({"seconds": elapsed, "steps": len(result["steps"])}))
"""


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _wait(browser: Chromium, session: str, expression: str, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    while not browser.evaluate(session, expression):
        if time.monotonic() > deadline:
            raise TimeoutError(expression)
        time.sleep(0.1)


def measure(url: str) -> dict:
    import os

    browser = Chromium(CHROMIUM)
    load = [os.getloadavg()[0]]
    try:
        t0 = time.perf_counter()
        session = browser.open(url)
        page = time.perf_counter() - t0
        browser.evaluate(session, "MFMLive.cells[0].open(), 1")
        source = browser.evaluate(session, "MFMLive.cells[0].editor.value")
        browser.evaluate(session, "MFMLive.cells[0].editor.value = 'model = models.planar_pendulum()'; "
                                  "MFMLive.cells[0].runButton.click(); 1")
        _wait(browser, session, "!MFMLive.cells[0].busy", 600)
        assert browser.evaluate(session, "MFMLive.cells[0].cell.dataset.live") == "done", \
            browser.evaluate(session, "MFMLive.cells[0].output.innerText.slice(0, 800)")
        cold = browser.evaluate(session, "MFMLive.loadedIn")
        cold_phases = browser.evaluate(session, "MFMLive.loadPhases")
        assert cold_phases["snapshot"] == "made", cold_phases
        browser.evaluate(session, "window.longTasks = []; new PerformanceObserver((list) => list.getEntries()"
                                  ".forEach((e) => longTasks.push(e.duration))).observe({type: 'longtask'}); 1")
        browser.evaluate(session, f"MFMLive.cells[0].editor.value = {json.dumps(source)}; "
                                  "MFMLive.cells[0].runButton.click(); 1")
        _wait(browser, session, "!MFMLive.cells[0].busy", 1200)
        state = browser.evaluate(session, "MFMLive.cells[0].cell.dataset.live")
        assert state == "done", browser.evaluate(session, "MFMLive.cells[0].output.innerText.slice(0, 500)")
        python = browser.evaluate(session, "MFMLive.cells[0].result.ms") / 1000
        shown = browser.evaluate(session, "MFMLive.cells[0].seconds")
        first = browser.evaluate(session, "MFMLive.cells[0].stepSeconds[0]")
        arrived = browser.evaluate(session, "MFMLive.cells[0].stepArrivals[0]")  # from the worker, not yet typeset
        last = browser.evaluate(session, "MFMLive.cells[0].stepSeconds.slice(-1)[0]")
        steps = browser.evaluate(session, "MFMLive.cells[0].result.steps.length")
        longest = browser.evaluate(session, "Math.max(0, ...longTasks)") / 1000
        # a second visit in the same browser profile: the service worker's cache and the stored memory snapshot
        browser.wait_until(session, "navigator.serviceWorker.controller !== null", 60, "the service worker")
        browser.wait_until(session, "MFMLive.snapshotStored === true", 120, "the memory snapshot stored")
        time.sleep(3)
        again = browser.open(url)
        browser.evaluate(again, "MFMLive.cells[0].open(), 1")
        browser.evaluate(again, "MFMLive.cells[0].editor.value = 'model = models.planar_pendulum()'; "
                                "MFMLive.cells[0].runButton.click(); 1")
        _wait(browser, again, "!MFMLive.cells[0].busy", 600)
        warm = browser.evaluate(again, "MFMLive.loadedIn")
        warm_phases = browser.evaluate(again, "MFMLive.loadPhases")
        assert warm_phases["snapshot"] == "used", warm_phases
        # the same cell run on the second visit (Python restored from the snapshot)
        browser.evaluate(again, f"MFMLive.cells[0].editor.value = {json.dumps(source)}; "
                                "MFMLive.cells[0].runButton.click(); 1")
        _wait(browser, again, "!MFMLive.cells[0].busy", 1200)
        assert browser.evaluate(again, "MFMLive.cells[0].cell.dataset.live") == "done"
        warm_all = browser.evaluate(again, "MFMLive.cells[0].stepSeconds.slice(-1)[0]")
        warm_python = browser.evaluate(again, "MFMLive.cells[0].result.ms") / 1000
        load.append(os.getloadavg()[0])
        return {"load": load, "page_s": page, "cold_load_s": cold, "ship_crane_python_s": python, "ship_crane_shown_s": shown,
                "first_step_s": first, "first_step_arrived_s": arrived, "all_steps_s": last, "second_visit_load_s": warm,
                "second_visit_all_steps_s": warm_all, "second_visit_python_s": warm_python, "phases_first": cold_phases, "phases_second": warm_phases,
                "longest_task_s": longest, "steps": steps, "source": source}
    finally:
        browser.close()


def cpython(source: str, display: Path | None = None) -> dict:
    cell = ROOT / "benchmarks" / "results" / ".ship_crane_cell.py"
    cell.parent.mkdir(parents=True, exist_ok=True)
    cell.write_text(source, encoding="utf8")
    try:
        proc = subprocess.run([sys.executable, "-c", _CPYTHON, str(ROOT / "book" / "live" / "runner.py"), str(cell),
                               *([str(display)] if display else [])],
                              capture_output=True, text=True, check=True, env={"PYTHONPATH": str(ROOT)})
    finally:
        cell.unlink()
    return json.loads(proc.stdout.splitlines()[-1])


def main_job(source: Path = ROOT) -> dict:
    """``mfm derive ship_crane --markdown ship_crane.md --tex ship_crane.tex`` in a fresh process, in a temp folder,
    with the mfm_sym of the checkout ``source``."""
    import os
    import resource
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        load_before = os.getloadavg()[0]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "mfm_sym.cli", "derive", "ship_crane", "--markdown", "ship_crane.md",
                        "--tex", "ship_crane.tex", "--quiet"], cwd=tmp, check=True, capture_output=True,
                       env={**os.environ, "PYTHONPATH": str(source)})
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {"wall_s": wall, "cpu_s": cpu, "load_before": load_before, "load_after": os.getloadavg()[0]}


def _label(source: Path) -> str:
    """A checkout's name in the results: no path of the machine the benchmark ran on."""
    return "this checkout" if source == ROOT else source.name


def report_main_job(repeat: int, sources: list[Path]) -> list[dict]:
    """The main job ``repeat`` times for each checkout in ``sources``, taking turns (so that they share the load)."""
    runs = []
    for _ in range(repeat):
        for source in sources:
            r = main_job(source) | {"source": _label(source)}
            runs.append(r)
            print(f"main job (mfm derive ship_crane --markdown --tex) with {source}: {r['wall_s']:.1f} s wall, "
                  f"{r['cpu_s']:.1f} s CPU, load {r['load_before']:.1f} → {r['load_after']:.1f}", flush=True)
    return runs


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--html", type=Path, default=ROOT / "book" / "_build" / "html")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    ap.add_argument("--main-job-only", action="store_true", help="only the CPython main job (no browser)")
    ap.add_argument("--compare", type=Path, action="append", default=[],
                    help="another checkout whose main job to time in turn with this one (e.g. a git worktree of an "
                         "earlier commit)")
    args = ap.parse_args()
    jobs = report_main_job(args.repeat, [ROOT, *args.compare])
    if args.main_job_only:
        return
    if CHROMIUM is None:
        raise SystemExit("headless Chromium is needed (Debian: apt-get install -y chromium)")
    if not (args.html / "_static" / "live" / "manifest.json").is_file():
        raise SystemExit(f"no live cells in {args.html}: build first, python book/build.py --only ch04_pendulum")
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(args.html)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{httpd.server_address[1]}/ch11_ship_crane.html"
    runs = []
    for k in range(args.repeat):
        runs.append(measure(url))
        print(f"run {k + 1}: page {runs[-1]['page_s']:.1f} s, cold load {runs[-1]['cold_load_s']:.1f} s, second visit "
              f"{runs[-1]['second_visit_load_s']:.1f} s (every step {runs[-1]['second_visit_all_steps_s']:.1f} s), ship–crane {runs[-1]['ship_crane_python_s']:.1f} s in Python, "
              f"first step shown {runs[-1]['first_step_s']:.1f} s, every step {runs[-1]['all_steps_s']:.1f} s, "
              f"longest main-thread task {runs[-1]['longest_task_s']:.2f} s",
              flush=True)
    httpd.shutdown()
    native = [cpython(runs[0]["source"])["seconds"] for _ in range(args.repeat)]
    shipped = [cpython(runs[0]["source"], args.html / "_static" / "live" / "display.json")["seconds"]
               for _ in range(args.repeat)]
    keys = ("page_s", "cold_load_s", "second_visit_load_s", "ship_crane_python_s", "first_step_s", "all_steps_s",
            "ship_crane_shown_s", "longest_task_s", "second_visit_all_steps_s", "second_visit_python_s")
    row = {key: statistics.median(r[key] for r in runs) for key in keys}
    row |= {f"{key}_min": min(r[key] for r in runs) for key in keys} | {f"{key}_max": max(r[key] for r in runs) for key in keys}
    row["cpython_ship_crane_s"] = statistics.median(native)
    row["cpython_ship_crane_shipped_s"] = statistics.median(shipped)
    row["pyodide_over_cpython"] = row["ship_crane_python_s"] / row["cpython_ship_crane_s"]
    row["steps"] = runs[0]["steps"]
    mine = [j for j in jobs if j["source"] == _label(ROOT)]
    row["main_job_wall_s"] = statistics.median(j["wall_s"] for j in mine)
    row["main_job_cpu_s"] = statistics.median(j["cpu_s"] for j in mine)
    row["main_job_load"] = statistics.median(j["load_before"] for j in mine)
    print(f"CPython {row['cpython_ship_crane_s']:.1f} s; Pyodide/CPython {row['pyodide_over_cpython']:.1f}")
    meta = {"python": platform.python_version(), "machine": platform.machine(), "processor": platform.processor(),
            "repeat": args.repeat, "chromium": subprocess.run([CHROMIUM, "--version"], capture_output=True,
                                                               text=True).stdout.strip(),
            "command": "python benchmarks/bench_live.py"}
    manifest = json.loads((args.html / "_static" / "live" / "manifest.json").read_text(encoding="utf8"))
    meta |= {"pyodide": manifest["pyodide"], "wheels": manifest["wheels"]}
    args.out.mkdir(parents=True, exist_ok=True)
    load = [r["load"] for r in runs]
    row["load_min"], row["load_max"] = min(min(x) for x in load), max(max(x) for x in load)
    (args.out / "live.json").write_text(json.dumps({"meta": meta, "row": row, "main_job": jobs, "runs": [
        {k: v for k, v in r.items() if k != "source"} for r in runs]}, indent=2) + "\n")

    def cell(key: str) -> str:
        return f"{row[key]:.1f} [{row[key + '_min']:.1f}–{row[key + '_max']:.1f}]"

    lines = [f"load average (1 min) {row['load_min']:.1f}–{row['load_max']:.1f} of 2 cores", "",
             "| measure | seconds (median [min–max]) |", "|---|---|",
             f"| page load (static page) | {cell('page_s')} |",
             f"| cold load: Pyodide + sympy + mpmath + mfm_sym in a new worker | {cell('cold_load_s')} |",
             f"| the same on a second visit (restored from the stored memory snapshot) | {cell('second_visit_load_s')} |",
             f"| ship–crane derivation in the page, Python ({row['steps']} steps) | {cell('ship_crane_python_s')} |",
             f"| ship–crane: first step shown after Run | {cell('first_step_s')} |",
             f"| ship–crane: every step shown (M*, N* as buttons: typeset on request) | {cell('all_steps_s')} |",
             f"| ship–crane derivation until shown (rendered, typeset) | {cell('ship_crane_shown_s')} |",
             f"| ship–crane on the second visit: Python | {cell('second_visit_python_s')} |",
             f"| ship–crane on the second visit: every step shown | {cell('second_visit_all_steps_s')} |",
             f"| longest task on the page's main thread meanwhile (typesetting one step) | {cell('longest_task_s')} |",
             f"| the same in CPython {platform.python_version()} | {row['cpython_ship_crane_s']:.1f} |",
             f"| the same in CPython with the book's display table (display.json) | "
             f"{row['cpython_ship_crane_shipped_s']:.1f} |",
             f"| Pyodide / CPython | {row['pyodide_over_cpython']:.1f} |",
             f"| main job, `mfm derive ship_crane --markdown --tex`, wall (CPU) at load {row['main_job_load']:.1f} | "
             f"{row['main_job_wall_s']:.1f} ({row['main_job_cpu_s']:.1f}) |"]
    (args.out / "live.md").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
