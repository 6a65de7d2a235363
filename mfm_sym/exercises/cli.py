"""``mfm exercises list|generate|grade``: the exercise bank on the command line.

::

    mfm exercises list [--prefix ch04.] [--long]
    mfm exercises show ID [--seed S] [--key]
    mfm exercises generate --set FILE --roster roster.csv --seed S --out DIR
    mfm exercises grade DIR --submissions DIR --out grades.csv [--timeout T]

The formats of the set file, the roster and the submissions are described in
:mod:`mfm_sym.exercises.instructor` and ``mfm_sym/exercises/README.md``.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["register"]


def _error(message: str) -> Exception:
    from ..cli import CLIError

    return CLIError(message)


def cmd_list(args) -> int:
    from .bank import get_template, list_exercises

    ids = list_exercises(prefix=args.prefix or "")
    if not ids:
        raise _error(f"no exercise id starts with {args.prefix!r}")
    width = max(len(i) for i in ids)
    for i in ids:
        print(f"{i:<{width}}  {get_template(i).summary}" if args.long else i)
    return 0


def cmd_show(args) -> int:
    from .bank import BankError, exercise

    try:
        ex = exercise(args.id, args.seed)
    except BankError as exc:
        raise _error(str(exc)) from None
    print(ex.prompt)
    if args.key:
        print("\nAnswer key:")
        for p in ex.parts:
            print(f"  {p}: {ex.answer_text(p)}")
    return 0


def cmd_generate(args) -> int:
    from .instructor import InstructorError, generate

    if args.seed < 0:
        raise _error("--seed must be a whole number >= 0")
    try:
        result = generate(args.set, args.roster, args.seed, args.out)
    except InstructorError as exc:
        raise _error(str(exc)) from None
    n = len(result.manifest["students"])
    print(f"wrote sheets and keys for {n} student(s), {len(result.manifest['exercises'])} exercise(s), to {result.out_dir}")
    print(f"  {result.out_dir / 'manifest.json'} (keep it: grading needs it)")
    return 0


def cmd_grade(args) -> int:
    from .instructor import InstructorError, grade

    try:
        report = grade(args.dir, args.submissions, args.out, timeout=args.timeout)
    except InstructorError as exc:
        raise _error(str(exc)) from None
    for problem in report.problems:
        print(f"mfm: warning: {problem}", file=sys.stderr)
    graded = sum(1 for t in report.totals if t["submission"] == "submitted")
    print(f"graded {graded} of {len(report.totals)} student(s): {report.out} and {report.totals_path}")
    for t in report.totals:
        print(f"  {t['student_id']}: {t['points']:g} / {t['max_points']:g} ({t['submission']})")
    return 0


def register(subparsers) -> None:
    """Add ``exercises`` with its subcommands to the ``mfm`` parser's ``subparsers``."""
    parser_class = getattr(subparsers, "_parser_class", argparse.ArgumentParser)
    p = subparsers.add_parser("exercises", help="the exercise bank: list, show, generate sheets, grade",
                              description="Auto-graded exercises: list the bank, generate one variant per student "
                                          "with answer keys, and grade the submitted notebooks (answers are read "
                                          "as text and never run).")
    sub = p.add_subparsers(title="exercise commands", dest="exercises_command", metavar="COMMAND",
                           parser_class=parser_class)
    p.set_defaults(handler=lambda args: _help(p))

    q = sub.add_parser("list", help="list the exercise ids", description="List the exercise ids of the bank.")
    q.add_argument("--prefix", default="", help="only ids starting with this, e.g. ch04.")
    q.add_argument("--long", action="store_true", help="with a one-line summary each")
    q.set_defaults(handler=cmd_list)

    q = sub.add_parser("show", help="print one variant's prompt", description="Print the prompt of one variant.")
    q.add_argument("id", metavar="ID", help="an exercise id such as ch04.pendulum.B")
    q.add_argument("--seed", type=int, default=0, help="the variant (default 0)")
    q.add_argument("--key", action="store_true", help="also print the answer key")
    q.set_defaults(handler=cmd_show)

    q = sub.add_parser("generate", help="one variant per student: sheets and keys",
                       description="Write a notebook and a Markdown sheet per student, answer keys, and the "
                                   "manifest that grading needs. Each variant is a hash of (seed, student id, "
                                   "exercise id).")
    q.add_argument("--set", required=True, metavar="FILE", help="the exercises: TOML or one id per line")
    q.add_argument("--roster", required=True, metavar="CSV", help="CSV with a column 'id' (and optionally 'name')")
    q.add_argument("--seed", required=True, type=int, help="the assignment's seed (a whole number)")
    q.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    q.set_defaults(handler=cmd_generate)

    q = sub.add_parser("grade", help="grade submitted notebooks into a CSV",
                       description="Read each submitted notebook's answers (tagged cells or an answers = {...} "
                                   "cell, never executed), check every part, and write per-part scores with "
                                   "feedback and a totals file. A bad submission never stops the run.")
    q.add_argument("dir", metavar="DIR", help="the folder written by 'mfm exercises generate'")
    q.add_argument("--submissions", required=True, metavar="DIR", help="folder of .ipynb files (<student id>.ipynb, "
                   "or nbgrader's <student id>/<assignment>/*.ipynb)")
    q.add_argument("--out", required=True, metavar="CSV", help="per-part grades (totals go to <name>_totals.csv)")
    q.add_argument("--timeout", type=float, default=3.0, help="seconds per answer at most (default 3)")
    q.set_defaults(handler=cmd_grade)


def _help(parser) -> int:
    parser.print_help(sys.stderr)
    return 2
