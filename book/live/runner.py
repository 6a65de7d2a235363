"""The Python side of the book's live cells: run an edited model cell, derive, print, generate JS.

It runs inside the page's Web Worker on Pyodide, where sympy and mfm_sym exist but numpy,
scipy and matplotlib do not; everything here uses the symbolic core alone. The same module runs
under CPython (the tests import it to compare the page with Python).

* :func:`run_cell` executes a cell's source in a fresh namespace that holds what the book's
  first cell of a chapter imports (``sp``, the mfm_sym model classes, ``derive``, ``models``,
  ``t``, ``NAMES``) and stand-ins for the book's display helpers (``show``, ``eq``,
  ``show_model``). It returns the printed text, the displayed equations and the derivation
  steps of the model the cell built (``Derivation.steps``: title, thesis Eq., explanation,
  LaTeX), or the error with the package's own message and the cell line; with ``progress``, each
  step is also sent as soon as it is computed (the page shows it while the next one is derived).
* :func:`simulation_setup` generates the JavaScript of the cell's model
  (:func:`mfm_sym.codegen.generate_source`, the code the 3D view runs) with parameter values;
  the worker sets the initial state and integrates it. It also gives the 3D view's scene
  (:func:`mfm_sym.poses.scene`: each body's equivalent-inertia box, each joint's location and axis);
  :func:`body_poses` then gives every body's frame E^(α) at the recorded states (Eq. 6–7).

A statement that fails only because it uses a name from an earlier cell of the chapter (not the
model) is skipped with a note once the model is derived, so an unedited cell runs as printed.
"""

from __future__ import annotations

import ast
import contextlib
import difflib
import importlib
import inspect
import io
import json
import math
import traceback
from typing import Any, Callable

import sympy as sp

import mfm_sym
from mfm_sym import Derivation, DerivedModel, Model, derive, models, printing, readable
from mfm_sym.codegen import generate_source
from mfm_sym.poses import BodyPoses, scene

CELL = "<live cell>"
#: the state of the worker: the model the last cell derived (simulate uses it)
_last: dict[str, Any] = {}


class _Display:
    """Collects what the cell displays: LaTeX equations and Markdown blocks, in order."""

    def __init__(self) -> None:
        self.items: list[dict[str, str]] = []
        self.names: dict = {}

    def latex(self, expr) -> str:
        return expr if isinstance(expr, str) else printing.latex(expr, names=self.names)

    def show(self, lhs: str, expr=None) -> None:
        """The book's ``show(lhs, expr)`` / ``eq(lhs, expr)``: one display equation."""
        body = self.latex(lhs) if expr is None else printing.equation(lhs, self.latex(expr))
        self.items.append({"kind": "math", "latex": body})

    def show_model(self, dm) -> None:
        """The book's ``show_model(dm)``: the model's summary table and velocities."""
        self.items.append({"kind": "markdown", "text": dm._repr_markdown_()})

    def display(self, *objects) -> None:
        for obj in objects:
            if hasattr(obj, "_repr_markdown_"):
                self.items.append({"kind": "markdown", "text": obj._repr_markdown_()})
            elif isinstance(obj, sp.Basic) or isinstance(obj, sp.MatrixBase):
                self.show(obj)
            else:
                self.items.append({"kind": "text", "text": str(obj)})


def _namespace(display: _Display) -> dict[str, Any]:
    ns: dict[str, Any] = {"__name__": "__live__", "sp": sp, "sympy": sp, "math": math, "inspect": inspect,
                          "mfm_sym": mfm_sym, "models": models, "printing": printing,
                          "NAMES": display.names, "show": display.show, "eq": display.show,
                          "show_model": display.show_model, "display": display.display}
    ns.update({name: getattr(mfm_sym, name) for name in mfm_sym.__all__})
    return ns


def _assigned_names(tree: ast.AST) -> set[str]:
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            out.add(node.id)
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            out.add(node.name)
        elif isinstance(node, ast.alias):
            out.add((node.asname or node.name).split(".")[0])
    return out


def _cell_line(error: BaseException) -> int | None:
    if isinstance(error, SyntaxError) and error.filename == CELL:
        return error.lineno
    line = None
    for frame, lineno in traceback.walk_tb(error.__traceback__):
        if frame.f_code.co_filename == CELL:
            line = lineno
    return line


def _close_name(name: str, known) -> str | None:
    """A known name that ``name`` is probably a typo of."""
    close = difflib.get_close_matches(name, [k for k in known if k != name], 1, 0.75)
    return close[0] if close else None


def _error(error: BaseException, source: str, known: list[str] = ()) -> dict[str, Any]:
    line = _cell_line(error)
    lines = source.splitlines()
    message = str(error) if not isinstance(error, SyntaxError) else (error.msg or str(error))
    name = getattr(error, "name", None) if isinstance(error, NameError) else None
    close = _close_name(name, known) if name else None
    if close:
        message += f"; did you mean {close!r}?"
    return {"type": type(error).__name__, "message": message, "line": line,
            "code": lines[line - 1] if line and 0 < line <= len(lines) else ""}


def _step_record(step) -> dict[str, str]:
    return {"title": step.title, "eq": step.eq, "explanation": step.explanation, "latex": step.latex}


def derivation_steps(dm: DerivedModel, progress: Callable[[str], Any] | None = None) -> list[dict[str, str]]:
    """Every step of ``dm.derivation`` as {title, eq, explanation, latex} (the book's notation).

    ``progress`` (if given) receives each step as soon as it is computed, as the JSON text of
    ``{"event": "step", "index": k, "step": {...}}``, so that a page can show it at once.
    """
    derivation: Derivation = dm.derivation
    out = []
    for k, s in enumerate(derivation.steps):
        out.append(_step_record(s))
        if progress is not None:
            progress(json.dumps({"event": "step", "index": k, "step": out[-1]}))
    return out


def _derived_model(ns: dict[str, Any]) -> DerivedModel | None:
    """The model the cell built: the last DerivedModel it made, else the last Model, derived."""
    derived = [v for v in ns.values() if isinstance(v, DerivedModel)]
    if derived:
        return derived[-1]
    built = [v for v in ns.values() if isinstance(v, Model)]
    return derive(built[-1]) if built else None


def run_cell(source: str, progress: Callable[[str], Any] | None = None) -> dict[str, Any]:
    """Run an edited model cell; see the module docstring for what comes back.

    ``progress`` (if given) receives, as JSON text, the head of the result once the model is
    derived (``{"event": "head", "model", "summary", "stdout", "display", "notes"}``) and then
    every step as it is computed (:func:`derivation_steps`).
    """
    display = _Display()
    ns = _namespace(display)
    out = io.StringIO()
    notes: list[str] = []
    result: dict[str, Any] = {"ok": False, "stdout": "", "display": display.items, "notes": notes}
    try:
        tree = ast.parse(source, CELL)
    except SyntaxError as error:
        result["error"] = _error(error, source)
        return result
    assigned = _assigned_names(tree)
    known = [*ns, *assigned]
    skipped: set[str] = set()  # names assigned by skipped statements
    try:
        with contextlib.redirect_stdout(out):
            for statement in tree.body:
                code = compile(ast.Module([statement], []), CELL, "exec")
                try:
                    exec(code, ns)
                except NameError as error:
                    name = getattr(error, "name", None)
                    earlier_cell = (name and (name not in assigned or name in skipped)
                                    and not _close_name(name, known)
                                    and any(isinstance(v, DerivedModel) for v in ns.values()))
                    if not earlier_cell:
                        raise
                    origin = ("a skipped line" if name in skipped else
                              "an earlier cell of the chapter, which the live cell does not run")
                    skipped |= _assigned_names(statement)
                    notes.append(f"line {statement.lineno} skipped: it uses {name!r} from {origin}")
        dm = _derived_model(ns)
        if dm is None:
            raise mfm_sym.ModelError("the cell built no model: create one with Model(...) (or models.<name>()) "
                                     "and add bodies to it")
        display.names.update(dm.names)
        result["model"] = dm.model.name
        result["summary"] = dm._repr_markdown_()
        if progress is not None:
            progress(json.dumps({"event": "head", "model": result["model"], "summary": result["summary"],
                                 "stdout": out.getvalue(), "display": display.items, "notes": notes}))
        result["steps"] = derivation_steps(dm, progress)
        _last.clear()
        _last.update(dm=dm, ns=ns, source=source)
        result["ok"] = True
    except (Exception, SystemExit) as error:  # the student's error, shown with the package's own message
        result["error"] = _error(error, source, known)
    result["stdout"] = out.getvalue()
    return result


def _default_parameters(dm: DerivedModel) -> dict[str, float]:
    try:
        known = models.default_parameters(dm.model.name)
    except Exception:  # a model the package does not ship: unit values
        known = {}
    return {name: float(known.get(name, 9.81 if name == "g" else 1.0)) for name in dm.parameters}


def simulation_setup(source: str, t_end: float = 5.0, dt: float = 0.01) -> dict[str, Any]:
    """The generated JavaScript of the model of cell ``source`` (run again if it was not the last), with parameters.

    A ``simulation = {"t_end": .., "dt": .., "parameters": {..}, "q0": [..], "u0": [..]}`` dict in
    the cell overrides the defaults (parameters: the package's defaults for a ready model, else 1
    and g = 9.81; initial state, set by the worker: 0.5 for every scalar coordinate and every
    speed, R = I, so that something moves).
    """
    if _last.get("source") != source:  # another cell ran since, or Python restarted
        ran = run_cell(source)
        if not ran["ok"]:
            raise RuntimeError(f"the cell does not derive: {ran['error']['type']}: {ran['error']['message']}")
    dm: DerivedModel = _last["dm"]
    options = dict(_last["ns"].get("simulation") or {})
    unknown = sorted(set(options) - {"t_end", "dt", "parameters", "q0", "u0"})
    if unknown:
        raise ValueError(f"simulation: unknown option(s) {', '.join(unknown)}; use t_end, dt, parameters, q0, u0")
    files = generate_source(dm, "javascript")
    script = next(src for name, src in files.items() if name.endswith(".js"))
    parameters = _default_parameters(dm)
    parameters.update({k: float(v) for k, v in dict(options.get("parameters") or {}).items()})
    try:
        _last["poses"] = BodyPoses(dm, parameters)
        drawn = scene(dm, parameters)
    except Exception as error:  # the plot still works; the 3D view says why it is missing
        _last.pop("poses", None)
        drawn = {"error": f"{type(error).__name__}: {error}"}
    return {"script": script, "global": "MFM_" + dm.model.name, "parameters": parameters, "scene": drawn,
            "q0": [float(v) for v in options["q0"]] if "q0" in options else None,
            "u0": [float(v) for v in options["u0"]] if "u0" in options else None,
            "t_end": float(options.get("t_end", t_end)), "dt": float(options.get("dt", dt)),
            "coordinates": list(dm.coordinates), "speeds": list(dm.speeds)}


#: modules that a first Run and Simulate import on first use; imported at the start, so that a memory
#: snapshot taken then holds them (a later visit restored from it does not compile them again)
FIRST_USE = ("mfm_sym.exercises.safe_parse", "mfm_sym.thesis.parameters", "sympy.assumptions.wrapper",
             "sympy.sets.setexpr", "mfm_sym.codegen.javascript")


def start(display_cache: str | None = None) -> None:
    """Prepare the worker's Python: the modules of :data:`FIRST_USE`, sympy's own first-use imports
    (:func:`ready`), and the display forms the book computed beforehand
    (:func:`mfm_sym.readable.load_shipped`, from ``display_cache`` when that file exists)."""
    for name in FIRST_USE:
        importlib.import_module(name)
    ready()
    if display_cache:
        try:
            with open(display_cache, encoding="utf8") as file:
                table = json.load(file)
        except FileNotFoundError:
            return
        readable.load_shipped(table)


def ready() -> str:
    """A check that this Python (maybe restored from a memory snapshot) answers: a small sympy result."""
    x = sp.Symbol("x")
    if sp.expand((x + 1) ** 2) != x**2 + 2 * x + 1:
        raise RuntimeError("the live cells' Python does not compute")
    return "ready"


def body_poses(frames: dict[str, list]) -> list[list[float]]:
    """E^(α) of every body at each recorded state of the last :func:`simulation_setup`'s model.

    ``frames`` = {"times": [t_k], "q": [q_k]} (free coordinates); one row per time: for each
    body R^(α) row-major (9 numbers) then x_C^(α) (3), planar frames embedded in 3D.
    """
    poses: BodyPoses = _last["poses"]
    return [[v for R, x in poses.pose(time, q) for v in (*R, *x)] for time, q in zip(frames["times"], frames["q"])]
