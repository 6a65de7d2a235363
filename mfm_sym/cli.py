"""The ``mfm`` command line: list, derive, simulate and generate code for models.

::

    mfm models                                   # the ready models
    mfm derive MODEL [--latex F] [--markdown F] [--tex F]
    mfm simulate MODEL [--t-end T] [--dt DT] [--method M] [--backend python|c] [--param NAME=VALUE ...]
                       [--initial NAME=VALUE ...] [--plot F] [--csv F] [--npz F]
    mfm codegen MODEL --lang python|c|js|octave --out DIR
    mfm export fmu MODEL --out FILE.fmu [--fmi 2|3] [--kind me|cs|both] [--param NAME=VALUE ...]

MODEL is a ready model name (``mfm models``; ``chainN`` for N links), the path of a model
file (:mod:`mfm_sym.model_file`) or of a URDF file (``.urdf``, :mod:`mfm_sym.importers.urdf`;
``--floating-base`` and ``--lock JOINT`` choose how it is read). Ready models come with default
parameters (:func:`mfm_sym.models.default_parameters`); a file carries its own (a URDF: g = 9.81).

Bad input ends with exit code 2 and one line on stderr (``--debug`` shows the traceback).
Work that takes more than a second shows its progress on stderr (``--quiet`` hides it).

Other modules add subcommand groups: a module listed in :data:`PLUGINS` that exists defines
``register(subparsers)``, adds its parsers with ``subparsers.add_parser(...)`` and sets
``handler=`` (a function of the parsed arguments returning the exit code) with
``set_defaults``; a handler reports bad input by raising :class:`CLIError`.
"""

from __future__ import annotations

import argparse
import importlib
import math
import os
import sys
import threading
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Sequence, TextIO

__all__ = ["main", "build_parser", "CLIError", "Progress", "PLUGINS", "load_target", "Target"]

#: Modules that may register subcommand groups (imported if present).
PLUGINS = ("mfm_sym.exercises.cli", "mfm_sym.export.cli")

EXIT_USAGE = 2
EXIT_INTERNAL = 1


class CLIError(Exception):
    """Bad input on the command line: printed as one line, exit code 2."""


# ------------------------------------------------------------------------------------ progress


class Progress:
    """A progress line on stderr that appears only if the work takes longer than ``delay`` seconds.

    On a terminal the line is redrawn in place (every 0.2 s by a background thread, so even one
    long call shows its elapsed time); otherwise a line is printed at most every 5 s.
    """

    def __init__(self, label: str, stream: TextIO | None = None, delay: float = 1.0, enabled: bool = True):
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.delay = delay
        self.enabled = enabled
        self.fraction: float | None = None
        self.detail = ""
        self._start = time.monotonic()
        self._last_print = -math.inf
        self._shown = False
        self._tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def __enter__(self) -> "Progress":
        self._start = time.monotonic()
        if self.enabled and self._tty:
            self._thread = threading.Thread(target=self._tick, daemon=True)
            self._thread.start()
        return self

    def __exit__(self, exc_type, exc, tb) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=1.0)
        if self._shown and self.enabled:
            with self._lock:
                end = "\n"
                status = "done" if exc_type is None else "stopped"
                self._write(f"{self.label}: {status} in {time.monotonic() - self._start:.1f} s", end)

    def update(self, fraction: float | None = None, detail: str = "") -> None:
        """Record progress (``fraction`` in [0, 1], or None if unknown) and a short detail."""
        self.fraction, self.detail = fraction, detail
        if not self._tty:
            self._render()

    def _tick(self) -> None:
        while not self._stop.wait(0.2):
            self._render()

    def _render(self) -> None:
        if not self.enabled:
            return
        now = time.monotonic()
        elapsed = now - self._start
        if elapsed < self.delay or (not self._tty and now - self._last_print < 5.0):
            return
        with self._lock:
            if self._stop.is_set() and self._tty:
                return
            pct = f" {100 * self.fraction:5.1f}%" if self.fraction is not None else ""
            detail = f" {self.detail}" if self.detail else ""
            self._write(f"{self.label}:{pct}{detail} ({elapsed:.1f} s)", "" if self._tty else "\n")
            self._last_print = now
            self._shown = True

    def _write(self, text: str, end: str) -> None:
        if self._tty:
            try:
                columns = os.get_terminal_size(self.stream.fileno()).columns
            except (AttributeError, OSError, ValueError):
                columns = 80
            width = max(20, columns - 1)
            self.stream.write("\r" + text[:width].ljust(width) + end)
        else:
            self.stream.write(text + end)
        self.stream.flush()


# ------------------------------------------------------------------------------------ models


@dataclass
class Target:
    """A model named on the command line, with its defaults."""

    model: Any
    parameters: dict[str, float]
    initial: dict[str, float] = field(default_factory=dict)
    simulation: dict[str, Any] = field(default_factory=dict)
    source: str = ""
    warnings: list[str] = field(default_factory=list)


def load_target(spec: str, floating_base: bool = False, locked: Sequence[str] = ()) -> Target:
    """A ready model name, a model file path or a URDF path → :class:`Target`
    (``floating_base`` and ``locked`` apply to a URDF)."""
    from . import models
    from .model import Model, ModelError
    from .model_file import load_model_file

    if spec.lower().endswith(".urdf"):
        if not os.path.isfile(spec):
            raise CLIError(f"{spec}: no such URDF file")
        model = Model.from_urdf(spec, floating_base=floating_base, locked=tuple(locked))
        return Target(model, dict(model.default_parameters), {}, {}, spec)
    if floating_base or locked:
        raise CLIError("--floating-base and --lock apply to URDF files only")
    if os.path.isfile(spec):
        mf = load_model_file(spec)
        return Target(mf.model, dict(mf.parameters), dict(mf.initial), dict(mf.simulation), spec, mf.warnings)
    if spec.endswith(".toml") or os.sep in spec or "/" in spec:
        raise CLIError(f"{spec}: no such model file")
    try:
        model = models.ready_model(spec)
    except ModelError as exc:
        raise CLIError(f"{exc} (or give the path of a model file)") from None
    try:
        params = models.default_parameters(spec)
    except ModelError:
        params = {}
    return Target(model, params, models.default_initial_state(spec), {}, spec)


def _assignments(items: Sequence[str] | None, what: str) -> dict[str, float]:
    """``NAME=VALUE`` pairs (values are plain numbers, never evaluated)."""
    out: dict[str, float] = {}
    for item in items or []:
        for part in item.split(","):
            part = part.strip()
            if not part:
                continue
            name, sep, value = part.partition("=")
            name, value = name.strip(), value.strip()
            if not sep or not name.isidentifier():
                raise CLIError(f"--{what} {part!r}: expected NAME=VALUE, e.g. --{what} m1=2.5")
            try:
                x = float(value)
            except ValueError:
                raise CLIError(f"--{what} {name}={value!r}: not a number (expressions are not evaluated)") from None
            if not math.isfinite(x):
                raise CLIError(f"--{what} {name}={value}: not a finite number")
            out[name] = x
    return out


def _derive(target: Target, quiet: bool, numeric: bool = False):
    from .derivation import derive

    with Progress(f"deriving {target.model.name}", enabled=not quiet) as pr:
        dm = derive(target.model)
        if numeric:
            pr.update(None, "lambdifying (cse)")
            dm.numeric  # noqa: B018 - builds the lambdified functions
    return dm


# ------------------------------------------------------------------------------------ commands


def cmd_models(args) -> int:
    """List the ready models."""
    from .models import READY_MODELS, ready_model

    rows = []
    for name in READY_MODELS:
        m = ready_model(name)
        rows.append((name, f"{m.dim}D", f"{len(m.free_speeds)} dof", m.description))
    rows.append(("chainN", "3D", "N dof", "A spatial chain of N links (e.g. chain5), revolute about e2 and e1 in turn."))
    w = [max(len(r[i]) for r in rows) for i in range(3)]
    for r in rows:
        print(f"{r[0]:<{w[0]}}  {r[1]:<{w[1]}}  {r[2]:<{w[2]}}  {r[3]}")
    return 0


def _write_text(path: str, text: str, stdout: TextIO) -> None:
    if path == "-":
        stdout.write(text if text.endswith("\n") else text + "\n")
        return
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as exc:
        raise CLIError(f"{path}: cannot write ({exc.strerror})") from None


def cmd_derive(args) -> int:
    """Derive the equations of motion and write them as LaTeX, Markdown or a .tex document."""
    target = load_target(args.model, **_urdf_options(args))
    _warn(target)
    dm = _derive(target, args.quiet)
    steps = list(dm.derivation)
    with Progress(f"rendering {target.model.name}", enabled=not args.quiet) as pr:
        for i, s in enumerate(steps):
            pr.update(i / len(steps), s.title)
            s.latex  # noqa: B018 - computes and caches the step
    m = target.model
    outputs = [(args.latex, "LaTeX", lambda: "\n\n".join(dm.derivation.to_latex()) + "\n"),
               (args.markdown, "Markdown", dm.derivation.to_markdown),
               (args.tex, ".tex document", dm.derivation.to_tex_document)]
    if not any(path for path, _, _ in outputs):
        sys.stdout.write(dm.derivation.to_markdown())
        return 0
    for path, what, render in outputs:
        if path:
            with Progress(f"writing the {what}", enabled=not args.quiet):
                text = render()
            _write_text(path, text, sys.stdout)
    info = sys.stderr if any(p == "-" for p, _, _ in outputs) else sys.stdout
    print(f"model {m.name} ({m.dim}D, {len(m.bodies)} bodies): {len(steps)} steps", file=info)
    print(f"  coordinates: {', '.join(dm.coordinates)}", file=info)
    print(f"  speeds:      {', '.join(dm.speeds)}", file=info)
    print(f"  parameters:  {', '.join(dm.parameters) or 'none'}", file=info)
    for path, _, _ in outputs:
        if path and path != "-":
            print(f"  wrote {path}", file=info)
    return 0


def cmd_simulate(args) -> int:
    """Integrate a model and summarise, plot or save the result."""
    from .simulation import simulate

    target, params, initial = _target_and_values(args)
    sim = target.simulation
    t_start = args.t_start if args.t_start is not None else sim.get("t_start", 0.0)
    t_end = args.t_end if args.t_end is not None else sim.get("t_end", 10.0)
    dt = args.dt if args.dt is not None else sim.get("dt", 0.01)
    method = args.method or sim.get("method", "lie-rk4")
    backend = args.backend
    dm = _derive(target, args.quiet, numeric=backend == "python")
    if backend == "c":
        with Progress(f"compiling {target.model.name} (generated C)", enabled=not args.quiet):
            dm.compile()
    with Progress(f"simulating {target.model.name} ({method}, {backend})", enabled=not args.quiet) as pr:
        res = simulate(dm, t_end, dt, method, params, initial, t_start=t_start, record_every=args.record_every,
                       progress=lambda f: pr.update(f), rtol=args.rtol, atol=args.atol, backend=backend)
    st = res.stats
    steps = f"{st['steps']} steps" if st.get("steps") is not None else "adaptive steps"
    print(f"model {res.model_name}: {method}, t = {res.t[0]:g} … {res.t[-1]:g} s, dt = {dt:g}, {steps}, "
          f"{st['evaluations']} evaluations, {st['wall_time_s']:.2f} s")
    final = res.final()
    shown = [n for n in res.columns() if n not in ("t",) and not _is_rotation_entry(n, res)]
    print("final state:")
    for n in shown:
        print(f"  {n:>14s} = {final[n]: .10g}")
    if "max_orthogonality_error" in st:
        print(f"max |R^T R - I| = {st['max_orthogonality_error']:.3e}")
    for path, write in ((args.csv, res.to_csv), (args.npz, res.to_npz), (args.plot, res.plot)):
        if path:
            try:
                write(path)
            except OSError as exc:
                raise CLIError(f"{path}: cannot write ({exc.strerror})") from None
            print(f"wrote {path}")
    return 0


def _is_rotation_entry(name: str, res) -> bool:
    return any(name == res.coordinates[i] for idx in res.rotation_q_index for i in idx)


def cmd_codegen(args) -> int:
    """Generate code for a model through :func:`mfm_sym.codegen.generate`."""
    try:
        codegen = importlib.import_module("mfm_sym.codegen")
    except ModuleNotFoundError as exc:
        if exc.name in ("mfm_sym.codegen",):
            raise CLIError("code generation is not available in this installation (no mfm_sym.codegen)") from None
        raise
    generate = getattr(codegen, "generate", None)
    if generate is None:
        raise CLIError("code generation is not available yet (mfm_sym.codegen has no generate function)")
    target = load_target(args.model, **_urdf_options(args))
    _warn(target)
    if getattr(args, "recursive", False):
        return _codegen_recursive(target, args)
    dm = _derive(target, args.quiet)
    with Progress(f"generating {args.lang} code for {target.model.name}", enabled=not args.quiet):
        paths = generate(dm, args.lang, args.out)
    for p in paths or []:
        print(f"wrote {p}")
    return 0


def _codegen_recursive(target: Target, args) -> int:
    """``--recursive``: the tree passes with the model's constants folded (no derivation), in C, Python,
    JavaScript or Octave."""
    from pathlib import Path

    from .codegen.recursive_c import _c_name, recursive_c_source
    from .codegen.recursive_javascript import recursive_javascript_source
    from .codegen.recursive_octave import recursive_octave_source
    from .codegen.recursive_python import recursive_python_source

    stem = f"{_c_name(target.model)}_recursive"
    writers = {"c": lambda m: {f"{stem}.c": recursive_c_source(m)},
               "python": lambda m: {f"{stem}.py": recursive_python_source(m)},
               "js": lambda m: {f"{stem}.mjs": recursive_javascript_source(m)},
               "octave": recursive_octave_source}
    with Progress(f"generating the recursive {args.lang} for {target.model.name}", enabled=not args.quiet):
        files = writers[args.lang](target.model)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    for name, source in files.items():
        path = out / name
        path.write_text(source, encoding="utf-8")
        print(f"wrote {path}")
    return 0


def _warn(target: Target) -> None:
    for w in target.warnings:
        print(f"mfm: warning: {w}", file=sys.stderr)


def _target_and_values(args) -> tuple[Target, dict[str, float], dict[str, float]]:
    """The target of ``args.model`` (its warnings printed) with its parameters and initial state,
    ``--param`` and ``--initial`` given on the command line overriding the target's own."""
    target = load_target(args.model, **_urdf_options(args))
    _warn(target)
    params = dict(target.parameters)
    params.update(_assignments(args.param, "param"))
    initial = dict(target.initial)
    initial.update(_assignments(args.initial, "initial"))
    return target, params, initial


# ------------------------------------------------------------------------------------ parser


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit code 2)."""

    def error(self, message: str):  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _urdf_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--floating-base", action="store_true", help="URDF: the root link is a free body")
    p.add_argument("--lock", action="append", default=[], metavar="JOINT",
                   help="URDF: hold this joint at zero, merged like a fixed joint (repeat)")


def _urdf_options(args) -> dict:
    return {"floating_base": getattr(args, "floating_base", False), "locked": getattr(args, "lock", [])}


def _common(p: argparse.ArgumentParser, top: bool = False) -> None:
    default = False if top else argparse.SUPPRESS
    p.add_argument("--debug", action="store_true", default=default, help="show tracebacks of errors")
    p.add_argument("--quiet", "-q", action="store_true", default=default, help="no progress display on stderr")


def build_parser() -> argparse.ArgumentParser:
    """The ``mfm`` parser with every subcommand (plugins included)."""
    from . import __version__
    from .simulation import METHODS

    parser = _Parser(prog="mfm", description="Moving Frame Method: derive, simulate and generate code for "
                     "multibody models (ready models or TOML model files).")
    parser.add_argument("--version", action="version", version=f"mfm_sym {__version__}")
    _common(parser, top=True)
    sub = parser.add_subparsers(title="commands", dest="command", metavar="COMMAND", parser_class=_Parser)
    model_help = "a ready model name (see 'mfm models'), the path of a model file (.toml) or of a URDF (.urdf)"

    p = sub.add_parser("models", help="list the ready models", description="List the ready models.")
    _common(p)
    p.set_defaults(handler=cmd_models)

    p = sub.add_parser("derive", help="derive the equations of motion step by step",
                       description="Derive the equations of motion (thesis section 3) and write the steps. "
                                   "Without an output option the Markdown goes to stdout; FILE '-' is stdout.")
    p.add_argument("model", metavar="MODEL", help=model_help)
    p.add_argument("--latex", metavar="FILE", help="one LaTeX equation per step")
    p.add_argument("--markdown", metavar="FILE", help="Markdown with display math")
    p.add_argument("--tex", metavar="FILE", help="a compilable LaTeX document")
    _urdf_arguments(p)
    _common(p)
    p.set_defaults(handler=cmd_derive)

    p = sub.add_parser("simulate", help="integrate the equations of motion",
                       description="Integrate a model and print the final state; optionally plot or save the "
                                   "time series. Defaults come from the model file's [simulation] table, else "
                                   "t = 0 … 10 s, dt = 0.01 s, lie-rk4.")
    p.add_argument("model", metavar="MODEL", help=model_help)
    p.add_argument("--t-end", type=float, metavar="T", help="end time [s]")
    p.add_argument("--t-start", type=float, metavar="T", help="start time [s] (default 0)")
    p.add_argument("--dt", type=float, metavar="DT", help="time step [s] (solve_ivp: output spacing)")
    p.add_argument("--method", choices=METHODS, help="rk4 (naive, R as 9 numbers), midpoint (the thesis's "
                   "Eq. 68-69), lie-rk4 (Runge-Kutta-Munthe-Kaas), solve_ivp (adaptive DOP853)")
    p.add_argument("--param", action="append", metavar="NAME=VALUE", help="a parameter value (repeat, or "
                   "separate by commas)")
    p.add_argument("--initial", action="append", metavar="NAME=VALUE", help="an initial value: a coordinate, "
                   "a speed, or roll1/pitch1/yaw1 of a free or spherical body (repeat, or separate by commas)")
    p.add_argument("--record-every", type=int, default=1, metavar="N", help="keep every N-th step (default 1)")
    p.add_argument("--backend", choices=("python", "c"), default="python",
                   help="python (lambdified functions, Python loop) or c (the generated C compiled and cached, "
                        "the whole fixed-step loop in C; needs a C compiler)")
    p.add_argument("--rtol", type=float, default=1e-9, help="solve_ivp relative tolerance (default 1e-9)")
    p.add_argument("--atol", type=float, default=1e-12, help="solve_ivp absolute tolerance (default 1e-12)")
    p.add_argument("--plot", metavar="FILE", help="save a plot (format from the suffix: .png, .pdf, .svg)")
    p.add_argument("--csv", metavar="FILE", help="save every column as CSV")
    p.add_argument("--npz", metavar="FILE", help="save the whole result as .npz")
    _urdf_arguments(p)
    _common(p)
    p.set_defaults(handler=cmd_simulate)

    p = sub.add_parser("codegen", help="generate code for the equations of motion",
                       description="Generate code (mass matrix, forcing, right-hand side) through mfm_sym.codegen.")
    p.add_argument("model", metavar="MODEL", help=model_help)
    p.add_argument("--lang", required=True, choices=("python", "c", "js", "octave"), help="target language")
    p.add_argument("--out", required=True, metavar="DIR", help="output directory (created if missing)")
    p.add_argument("--recursive", action="store_true",
                   help="the tree passes with the constants folded (linear in the bodies) instead of the "
                        "explicit Eq. 61")
    _urdf_arguments(p)
    _common(p)
    p.set_defaults(handler=cmd_codegen)

    for name in PLUGINS:
        try:
            plugin = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name and name.startswith(exc.name):
                continue  # the plugin is not installed
            _plugin_warning(name, exc)
            continue
        except Exception as exc:  # a broken plugin must not break the other commands
            _plugin_warning(name, exc)
            continue
        register: Callable | None = getattr(plugin, "register", None)
        if register is None:
            continue
        try:
            register(sub)
        except Exception as exc:
            _plugin_warning(name, exc)
    return parser


def _plugin_warning(name: str, exc: BaseException) -> None:
    print(f"mfm: warning: the subcommands of {name} are unavailable ({type(exc).__name__}: {_one_line(exc)})",
          file=sys.stderr)


def _user_errors() -> tuple[type[BaseException], ...]:
    from .model import ModelError
    from .model_file import ModelFileError
    from .numeric import BuildError, ParameterError, SingularMassMatrixError
    from .simulation import InitialStateError, SimulationError

    return (CLIError, ModelError, ModelFileError, ParameterError, SingularMassMatrixError, InitialStateError,
            SimulationError, BuildError, ValueError, OSError)


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``mfm`` with ``argv`` (default: ``sys.argv[1:]``); returns the exit code."""
    argv = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in argv
    try:
        parser = build_parser()
        args = parser.parse_args(argv)
        if not getattr(args, "handler", None):
            parser.print_help(sys.stderr)
            return EXIT_USAGE
        args.quiet = getattr(args, "quiet", False)
        from .progress import set_progress

        set_progress(False)  # the command shows its own progress on stderr (or none with --quiet)
        try:
            return int(args.handler(args) or 0)
        finally:
            set_progress(None)
    except SystemExit as exc:  # argparse: --help, --version, usage errors
        return int(exc.code or 0) if isinstance(exc.code, int) else EXIT_USAGE
    except KeyboardInterrupt:
        print("mfm: interrupted", file=sys.stderr)
        return 130
    except _user_errors() as exc:
        if debug:
            traceback.print_exc()
        print(f"mfm: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except Exception as exc:  # a bug: say so in one line, traceback with --debug
        if debug:
            traceback.print_exc()
        print(f"mfm: internal error: {type(exc).__name__}: {_one_line(exc)} (run with --debug for the traceback)",
              file=sys.stderr)
        return EXIT_INTERNAL


def _one_line(exc: BaseException) -> str:
    text = str(exc) or type(exc).__name__
    return " ".join(text.split())


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
