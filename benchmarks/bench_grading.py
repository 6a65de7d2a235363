"""Benchmark: how long grading a class takes with ``mfm exercises grade`` (the gradebook path).

A class of ``--students`` gets the example set ``exercises/example_set.toml`` (5 + 1 + 1 parts);
half hand in the answer key, half a wrong answer in every part, so both the "correct" and the
"incorrect" paths of the checker are timed.  The grading run (reading the notebooks, checking
every part, writing the SQLite gradebook) is timed in CPU seconds of this process (other work on
a shared machine does not count), best of ``--repeat`` runs; the first run includes building
each variant (the bank caches them), so it is reported apart.

Usage::

    python benchmarks/bench_grading.py --students 20
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO))

from mfm_sym.exercises import exercise  # noqa: E402
from mfm_sym.exercises.course.gradebook import Gradebook, grade_assignment  # noqa: E402
from mfm_sym.exercises.course.sheets import fill_sheet, generate  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--students", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", metavar="FILE")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        (root / "roster.csv").write_text("id\n" + "".join(f"s{k:03d}\n" for k in range(args.students)))
        t0 = time.process_time()
        generate(REPO / "exercises" / "example_set.toml", root / "roster.csv", 2025, root / "hw")
        t_generate = time.process_time() - t0
        manifest = json.loads((root / "hw" / "manifest.json").read_text())
        (root / "in").mkdir()
        parts = 0
        for k, (sid, info) in enumerate(manifest["students"].items()):
            answers = {}
            for ex_id, names in info["parts"].items():
                ex = exercise(ex_id, info["variants"][ex_id])
                for p in names:
                    answers[(ex_id, p)] = ex.answer_text(p) if k % 2 == 0 else f"2*({ex.answer_text(p)})"
                    parts += 1
            fill_sheet(root / "hw" / "students" / f"{sid}.ipynb", answers, root / "in" / f"{sid}.ipynb")
        times = []
        for _ in range(args.repeat):
            with Gradebook(root / "gradebook.sqlite") as gb:
                t0 = time.process_time()
                run = grade_assignment(gb, root / "hw", root / "in")
                times.append(time.process_time() - t0)
            assert len(run.graded) == parts
        best = min(times[1:]) if len(times) > 1 else times[0]
        result = {"students": args.students, "parts": parts, "generate_cpu_s": round(t_generate, 2),
                  "first_grade_cpu_s": round(times[0], 2), "grade_cpu_s": round(best, 2),
                  "ms_per_answer": round(1000 * best / parts, 1)}
    print(json.dumps(result, indent=1))
    if args.json:
        Path(args.json).write_text(json.dumps(result, indent=1))


if __name__ == "__main__":
    main()
