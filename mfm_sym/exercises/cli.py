"""``mfm exercises list|show|generate|grade|regrade|override|queue|export|feedback``: the exercise bank on the command line.

::

    mfm exercises list [--prefix ch04.] [--long] [--bank DIR]
    mfm exercises new ID --model MODEL --out DIR
    mfm exercises check DIR [--seeds N]
    mfm exercises show ID [--seed S] [--key]
    mfm exercises generate --set FILE --roster roster.csv --seed S --out DIR [--bank DIR] [--pdf]
    mfm exercises grade DIR --submissions DIR [--out grades.csv] [--gradebook FILE]
    mfm exercises regrade ASSIGNMENT [--student ID] [--exercise ID] [--part P]
    mfm exercises override ASSIGNMENT --student ID --exercise ID --part P --points X --reason "..."
    mfm exercises queue [ASSIGNMENT]
    mfm exercises export --format canvas|moodle|parts|totals --out FILE.csv
    mfm exercises feedback [ASSIGNMENT] [--out feedback/] [--key]

The formats are described in :mod:`mfm_sym.exercises.course` and ``mfm_sym/exercises/README.md``.
"""

from __future__ import annotations

import argparse
import sys

__all__ = ["register"]


def _error(message: str) -> Exception:
    from ..cli import CLIError

    return CLIError(message)


def _banks(args) -> list[str]:
    """Register the course banks of ``--bank DIR`` (repeatable); returns their exercise ids."""
    from .authoring import AuthoringError, register_bank

    ids = []
    for folder in getattr(args, "bank", None) or []:
        try:
            ids += register_bank(folder)
        except AuthoringError as exc:
            raise _error(str(exc)) from None
    return ids


def cmd_new(args) -> int:
    from .authoring import AuthoringError
    from .authoring.starter import new_exercise_file

    try:
        path = new_exercise_file(args.id, args.model, args.out)
    except AuthoringError as exc:
        raise _error(str(exc)) from None
    print(f"wrote {path}; edit it, then: mfm exercises check {args.out}")
    return 0


def cmd_check(args) -> int:
    from .authoring.checker import check_bank

    if args.seeds < 1:
        raise _error("--seeds must be at least 1")
    reports = check_bank(args.dir, seeds=args.seeds)
    if not reports:
        raise _error(f"{args.dir}: no exercise files (TOML files with an [exercise] table)")
    failed = 0
    for r in reports:
        print(r.summary())
        for problem in r.problems:
            print(f"  {problem}")
        failed += not r.ok
    print(f"{len(reports) - failed} of {len(reports)} exercise file(s) passed")
    return 1 if failed else 0


def cmd_list(args) -> int:
    from .bank import get_template, list_exercises

    _banks(args)

    ids = list_exercises(prefix=args.prefix or "")
    if not ids:
        raise _error(f"no exercise id starts with {args.prefix!r}")
    width = max(len(i) for i in ids)
    for i in ids:
        print(f"{i:<{width}}  {get_template(i).summary}" if args.long else i)
    return 0


def cmd_show(args) -> int:
    from .bank import BankError, exercise

    _banks(args)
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


def _gradebook(args):
    from .course.gradebook import DEFAULT_NAME, Gradebook

    return Gradebook(args.gradebook or DEFAULT_NAME, create=False)


def _guard(fn):
    """Run ``fn(args)`` turning :class:`InstructorError` into the one-line CLI error."""

    def run(args) -> int:
        from .course.inputs import InstructorError

        try:
            return fn(args)
        except InstructorError as exc:
            raise _error(str(exc)) from None

    return run


@_guard
def cmd_generate(args) -> int:
    from .course.sheets import generate

    if args.seed < 0:
        raise _error("--seed must be a whole number >= 0")
    _banks(args)
    result = generate(args.set, args.roster, args.seed, args.out, banks=args.bank or (), pdf=args.pdf)
    n = len(result.manifest["students"])
    print(f"wrote sheets and keys for {n} student(s), {len(result.manifest['exercises'])} exercise(s), to {result.out_dir}")
    print(f"  {result.out_dir / 'manifest.json'} (keep it: grading needs it)")
    for note in result.notes:
        print(f"mfm: warning: {note}", file=sys.stderr)
    return 0


def _print_run(run, gb) -> None:
    for problem in run.problems:
        print(f"mfm: note: {problem}", file=sys.stderr)
    print(f"graded {len(run.graded)} part(s) of {run.assignment} into {gb.path}")
    for t in gb.totals(run.assignment):
        if t["student_id"] in run.students:
            print(f"  {t['student_id']}: {t['points']:g} / {t['max_points']:g} ({t['submission']})")
    waiting = [q for q in _queue(gb, run.assignment)]
    if waiting:
        print(f"{len(waiting)} item(s) need a person: mfm exercises queue --gradebook {gb.path}")


def _queue(gb, assignment):
    from .course.gradebook import queue

    return queue(gb, assignment)


@_guard
def cmd_grade(args) -> int:
    from pathlib import Path

    from .course.exports import export
    from .course.gradebook import DEFAULT_NAME, Gradebook, grade_assignment

    path = args.gradebook or Path(args.dir).resolve().parent / DEFAULT_NAME
    _banks(args)
    with Gradebook(path) as gb:
        run = grade_assignment(gb, args.dir, args.submissions, students=args.student or None,
                               exercise_id=args.exercise, part=args.part, timeout=args.timeout)
        if args.out:
            out = Path(args.out)
            export(gb, "parts", out, [run.assignment])
            export(gb, "totals", out.with_name(out.stem + "_totals.csv"), [run.assignment])
            print(f"wrote {out} and {out.with_name(out.stem + '_totals.csv')}")
        _print_run(run, gb)
    return 0


@_guard
def cmd_regrade(args) -> int:
    from .course.gradebook import regrade

    _banks(args)
    with _gradebook(args) as gb:
        run = regrade(gb, args.assignment, student=args.student, exercise_id=args.exercise, part=args.part,
                      submissions_dir=args.submissions, timeout=args.timeout)
        _print_run(run, gb)
    return 0


@_guard
def cmd_override(args) -> int:
    from .course.gradebook import clear_override, override

    with _gradebook(args) as gb:
        if args.clear:
            done = clear_override(gb, args.assignment, args.student, args.exercise, args.part)
            print("override removed" if done else "there was no override")
        else:
            if args.points is None or not args.reason:
                raise _error("override: give --points and --reason (or --clear)")
            override(gb, args.assignment, args.student, args.exercise, args.part, args.points, args.reason)
            print(f"{args.assignment} {args.student} {args.exercise}:{args.part} set to {args.points:g} point(s)")
    return 0


@_guard
def cmd_queue(args) -> int:
    with _gradebook(args) as gb:
        items = _queue(gb, args.assignment)
        if not items:
            print("nothing needs a person")
        for q in items:
            where = f"{q['assignment']} {q['student']} {q['exercise']}:{q['part']}" if q["student"] else q["assignment"]
            why = " ".join(q["why"].split())
            answer = f" answer {' '.join(q['answer'].split())[:60]!r}" if q["answer"] else ""
            print(f"{q['status']:<9} {where}{answer}: {why[:200]}")
    return 0


@_guard
def cmd_export(args) -> int:
    from .course.exports import export

    with _gradebook(args) as gb:
        out = export(gb, args.format, args.out, args.assignment or None, canvas_id=args.canvas_id)
    print(f"wrote {out} ({args.format})")
    return 0


@_guard
def cmd_feedback(args) -> int:
    from .course.feedback import write_feedback

    _banks(args)
    with _gradebook(args) as gb:
        names = [args.assignment] if args.assignment else gb.assignments()
        for name in names:
            files = write_feedback(gb, name, args.out, students=args.student or None, with_key=args.key)
            print(f"wrote {len(files.markdown)} feedback file(s) (.md and .html) to {args.out}/{name}")
            if not files.mathjax:
                print("mfm: warning: the vendored MathJax was not found: math shows as LaTeX source", file=sys.stderr)
    return 0


@_guard
def cmd_nbgrader(args) -> int:
    from pathlib import Path

    from .course import graders

    if args.step == "source":
        out = graders.nbgrader_source(args.target, args.course)
        print(f"wrote {out}; now run 'nbgrader generate_assignment {out.parent.name}' in {args.course}")
        return 0
    db_url = args.db or f"sqlite:///{(Path(args.course) / 'gradebook.db').resolve()}"
    with _gradebook(args) as gb:
        n = graders.to_nbgrader(gb, args.target, db_url)
    print(f"wrote {n} score(s) of {args.target} into {db_url}")
    return 0


@_guard
def cmd_otter(args) -> int:
    from .course import graders

    out = graders.otter_autograder(args.dir, args.out)
    print(f"wrote {out}; grade a submission with: otter run -a {out} SUBMISSION.ipynb")
    return 0


def register(subparsers) -> None:
    """Add ``exercises`` with its subcommands to the ``mfm`` parser's ``subparsers``."""
    parser_class = getattr(subparsers, "_parser_class", argparse.ArgumentParser)
    p = subparsers.add_parser("exercises", help="the exercise bank and a course's workflow: sheets, grading, "
                                               "gradebook, feedback, LMS export",
                              description="Auto-graded exercises: list the bank, generate one variant per student "
                                          "with answer keys, grade the submitted notebooks into a gradebook "
                                          "(answers are read as text and never run), regrade, override, feedback "
                                          "and LMS export. The workflow: exercises/README.md.")
    sub = p.add_subparsers(title="exercise commands", dest="exercises_command", metavar="COMMAND",
                           parser_class=parser_class)
    p.set_defaults(handler=lambda args: _help(p))

    def bank_option(q):
        q.add_argument("--bank", action="append", metavar="DIR", help="a folder of course exercise files, used "
                       "with the built-in bank (repeatable)")

    q = sub.add_parser("list", help="list the exercise ids", description="List the exercise ids of the bank.")
    q.add_argument("--prefix", default="", help="only ids starting with this, e.g. ch04.")
    q.add_argument("--long", action="store_true", help="with a one-line summary each")
    bank_option(q)
    q.set_defaults(handler=cmd_list)

    q = sub.add_parser("new", help="write a starting exercise file for a model",
                       description="Write DIR/<name>.toml: an exercise on MODEL (a ready model's name, a model "
                                   "file or a URDF) asking for [B], [M*] and {F*}, with named wrong answers, "
                                   "that 'mfm exercises check DIR' passes; edit it from there.")
    q.add_argument("id", metavar="ID", help="the exercise id, such as course.cart.steps")
    q.add_argument("--model", required=True, metavar="MODEL", help="ready model name, model .toml or .urdf")
    q.add_argument("--out", required=True, metavar="DIR", help="the course's exercise folder")
    q.set_defaults(handler=cmd_new)

    q = sub.add_parser("check", help="check every exercise file of a folder before students see it",
                       description="For every exercise file and variant: the key is accepted by the grader, "
                                   "every named wrong answer is rejected with its feedback, the seeds give "
                                   "distinct variants, the prompt's math renders, and every name of a key is "
                                   "introduced. Failures name the file, line and part; exit status 1.")
    q.add_argument("dir", metavar="DIR", help="a folder of exercise files")
    q.add_argument("--seeds", type=int, default=4, help="variants checked per exercise (default 4)")
    q.set_defaults(handler=cmd_check)

    q = sub.add_parser("show", help="print one variant's prompt", description="Print the prompt of one variant.")
    q.add_argument("id", metavar="ID", help="an exercise id such as ch04.pendulum.B")
    q.add_argument("--seed", type=int, default=0, help="the variant (default 0)")
    q.add_argument("--key", action="store_true", help="also print the answer key")
    bank_option(q)
    q.set_defaults(handler=cmd_show)

    q = sub.add_parser("generate", help="one variant per student: sheets and keys",
                       description="Write a notebook and a Markdown sheet per student, answer keys, and the "
                                   "manifest that grading needs. Each variant is a hash of (seed, student id, "
                                   "exercise id).")
    q.add_argument("--set", required=True, metavar="FILE", help="the exercises: TOML or one id per line")
    q.add_argument("--roster", required=True, metavar="CSV", help="CSV with a column 'id' (and optionally 'name')")
    q.add_argument("--seed", required=True, type=int, help="the assignment's seed (a whole number)")
    q.add_argument("--out", required=True, metavar="DIR", help="output folder (created if missing)")
    bank_option(q)
    q.add_argument("--pdf", action="store_true", help="also a PDF sheet per student and one key PDF (pdflatex)")
    q.set_defaults(handler=cmd_generate)

    def gradebook_option(q, default="gradebook.sqlite in the current folder"):
        q.add_argument("--gradebook", metavar="FILE", help=f"the SQLite gradebook (default: {default})")

    def selection_options(q, several_students: bool):
        if several_students:
            q.add_argument("--student", action="append", metavar="ID", help="only this student (repeatable)")
        else:
            q.add_argument("--student", metavar="ID", help="only this student")
        q.add_argument("--exercise", metavar="ID", help="only this exercise")
        q.add_argument("--part", metavar="PART", help="only this part (name or number from 1)")
        q.add_argument("--timeout", type=float, default=3.0, help="seconds per answer at most (default 3)")

    q = sub.add_parser("grade", help="grade submitted notebooks into the gradebook",
                       description="Read each submitted notebook's answers (answer cells or an answers = {...} "
                                   "cell, never executed), check every part, and store per-part scores with "
                                   "feedback in the gradebook. A bad submission never stops the run.")
    q.add_argument("dir", metavar="DIR", help="the folder written by 'mfm exercises generate'")
    q.add_argument("--submissions", required=True, metavar="DIR", help="folder of .ipynb files (any names: matched "
                   "by the student id in the notebook, the file name, or nbgrader's <id>/<assignment>/ folders)")
    gradebook_option(q, "gradebook.sqlite next to DIR")
    q.add_argument("--out", metavar="CSV", help="also write per-part grades (and <name>_totals.csv)")
    selection_options(q, several_students=True)
    bank_option(q)
    q.set_defaults(handler=cmd_grade)

    q = sub.add_parser("regrade", help="grade again one student, exercise or part",
                       description="Grade again only the rows selected, from the submissions of the last run "
                                   "(or --submissions); other rows and every override are left as they are.")
    q.add_argument("assignment", metavar="ASSIGNMENT", help="the assignment's name (its folder name)")
    gradebook_option(q)
    q.add_argument("--submissions", metavar="DIR", help="another folder of submissions")
    selection_options(q, several_students=False)
    bank_option(q)
    q.set_defaults(handler=cmd_regrade)

    q = sub.add_parser("override", help="set one part's points by hand, with a reason",
                       description="Set the points of one part by hand; the reason is shown in the student's "
                                   "feedback. A regrade keeps it; --clear removes it.")
    q.add_argument("assignment", metavar="ASSIGNMENT")
    q.add_argument("--student", required=True, metavar="ID")
    q.add_argument("--exercise", required=True, metavar="ID")
    q.add_argument("--part", required=True, metavar="PART")
    q.add_argument("--points", type=float)
    q.add_argument("--reason")
    q.add_argument("--clear", action="store_true", help="remove the override")
    gradebook_option(q)
    q.set_defaults(handler=cmd_override)

    q = sub.add_parser("queue", help="what needs a person (invalid, undecided, errors, stray files)",
                       description="List the parts that need a person (invalid, undecided, error, without an "
                                   "override) and the files that matched no student.")
    q.add_argument("assignment", nargs="?", metavar="ASSIGNMENT", help="one assignment (default: all)")
    gradebook_option(q)
    q.set_defaults(handler=cmd_queue)

    q = sub.add_parser("export", help="gradebook CSV for Canvas or Moodle (or per part / totals)",
                       description="Write the gradebook as a CSV an LMS imports as is (canvas, moodle) or as "
                                   "per-part or totals CSV; no cell can be read as a spreadsheet formula.")
    q.add_argument("--format", required=True, choices=("canvas", "moodle", "parts", "totals"))
    q.add_argument("--out", required=True, metavar="CSV")
    q.add_argument("--assignment", action="append", metavar="NAME", help="only these assignments (repeatable)")
    q.add_argument("--canvas-id", choices=("sis_login", "sis_user"), default="sis_login",
                   help="Canvas: the roster ids are SIS Login IDs (default) or SIS User IDs")
    gradebook_option(q)
    q.set_defaults(handler=cmd_export)

    q = sub.add_parser("feedback", help="a feedback file per student (Markdown and HTML)",
                       description="Write feedback/<assignment>/<id>.md and .html: per part the answer graded, "
                                   "the verdict and feedback, overrides with their reason.")
    q.add_argument("assignment", nargs="?", metavar="ASSIGNMENT", help="one assignment (default: all)")
    q.add_argument("--out", default="feedback", metavar="DIR", help="output folder (default: feedback)")
    q.add_argument("--student", action="append", metavar="ID", help="only this student (repeatable)")
    q.add_argument("--key", action="store_true", help="also show the expected answers")
    gradebook_option(q)
    bank_option(q)
    q.set_defaults(handler=cmd_feedback)


    q = sub.add_parser("nbgrader", help="nbgrader: its source notebook, and the mfm scores into its gradebook",
                       description="'source DIR --course C' writes C/source/<name>/<name>.ipynb for nbgrader's "
                                   "generate_assignment; 'scores NAME --course C' writes the gradebook's points "
                                   "as the manual scores of the answer cells in nbgrader's database (after "
                                   "nbgrader autograde).")
    q.add_argument("step", choices=("source", "scores"))
    q.add_argument("target", metavar="DIR|NAME", help="source: the assignment folder; scores: its name")
    q.add_argument("--course", required=True, metavar="DIR", help="the nbgrader course folder")
    q.add_argument("--db", metavar="URL", help="nbgrader's database (default: sqlite:///COURSE/gradebook.db)")
    gradebook_option(q)
    q.set_defaults(handler=cmd_nbgrader)

    q = sub.add_parser("otter", help="an otter-grader autograder zip for an assignment",
                       description="Write an otter-grader autograder zip with one test per part; the tests read "
                                   "each answer as text and check it against the student's own variant.")
    q.add_argument("dir", metavar="DIR", help="the folder written by 'mfm exercises generate'")
    q.add_argument("--out", required=True, metavar="ZIP")
    q.set_defaults(handler=cmd_otter)


def _help(parser) -> int:
    parser.print_help(sys.stderr)
    return 2
