"""Exercise files: a course's own exercises as data (TOML), with keys computed by mfm_sym.

A complete example (``mfm exercises new`` writes one to start from)::

    [exercise]
    id = "course.pendulum.steps"          # letters, digits, '_', at least one '.'
    title = "A pendulum, step by step"
    params = { sign = "{{sign}}" }        # optional: the variant's choices, as ex.params (default: the draws)
    statement = \"\"\"
    A pendulum (body 1) turns by $\\theta$ about the inertial origin; its centre of mass sits
    at $(0, {{sign}}\\,l)^T$ in its frame. Mass $m$, moment of inertia $J$, gravity $g$ along
    $-\\mathbf{e}^I_2$.
    \"\"\"

    [draw]                                # each variant draws these, in order
    sign = { choice = [-1, 1] }           # any TOML values, tables too ({{g.text}})
    a = { range = [0.5, 2.0], digits = 1 }
    k = { integer = [1, 3], nonzero = true }

    [model]                               # a model-file table (mfm_sym.model_file), inline ...
    dim = 2
    parameters = { m = 1.0, J = 0.1, l = 0.5, g = 9.81 }
    gravity = { magnitude = "g" }
    [[model.body]]
    name = "bob"
    mass = "m"
    inertia = "J"
    cm_offset = [0, "{{sign}}*l"]         # a draw, substituted before the model is read
    joint = { type = "revolute", coordinate = "theta" }
    # ... or: model = { file = "pendulum.toml" }, { urdf = "arm.urdf" }, { ready = "double_pendulum" }

    [names]                               # optional: meanings of the names students type
    l = "the offset l"

    [[part]]
    name = "B"                            # the same in every variant
    quantity = "B"                        # any quantity of the derivation (see below)
    kind = "matrix"                       # expression, matrix, vector, rotation, number
    points = 2
    hints = ["$[B]$ has one column per essential velocity."]
    [[part.wrong]]                        # a named mistake, computed from the same derivation
    transform = "transpose"
    feedback = "You gave $[B]^T$: $[B]$ has one row per entry of $\\{\\dot X\\}$."

    [[part]]
    name = "F_star"
    quantity = "F_star"
    kind = "expression"
    [[part.wrong]]
    transform = "gravity_sign"
    feedback = "Gravity acts along $-\\mathbf{e}^I_2$: check the sign of the weight."

Quantities (:mod:`.quantities`): of a body (``body = "name"``) ``E``, ``E_rel``, ``R``, ``R_rel``,
``x``, ``Omega``, ``omega``, ``omega_rel``, ``omega_tilde``, ``xdot``, ``v``; of the model ``qdot``,
``Xdot``, ``B``, ``B_dot``, ``M``, ``D``, ``Q``, ``H``, ``F_star``, ``M_star``, ``N_star``,
``N_star_qdot``, ``q_ddot``, ``kinetic_energy``, ``potential_energy``, ``energy``, ``lagrangian``,
``joint_force`` (``coordinate = "x"``) and ``step`` (``step = "The D matrix"``: any step of the
:class:`~mfm_sym.derivation.Derivation`).  Options: ``body`` (for B, Ḃ, M, D, Q, H: that body's
rows), ``rows = [first, last]``, ``columns = [first, last]`` or ``["theta"]``, ``entry = [i, j]``
(from 1), ``at = { theta = 0.3 }`` (values put in; with ``kind = "number"`` the key is a number,
graded with ``tolerance``, relative, default 1e-3), ``rotation_free = true`` (R = I wherever the
key does not depend on the rotation matrices on SO(3)), ``simplify`` (auto, none, trigsimp,
simplify, factor, expand), ``ask`` (Markdown; a default names the quantity), ``structure``
(rotation, skew, spd, frame_connection, omega_matrix: checked on a wrong answer to say what is
wrong with it).  On M and D, ``body`` takes the body's diagonal block.

Named wrong answers (``[[part.wrong]]``): ``transform`` is one of, or a list of, ``transpose``,
``negate``, ``inverse``, ``scale`` (``factor = 2``), ``substitute`` (``substitute = { l = "2*l" }``),
``zero`` (``zero = ["J"]``), ``gravity_sign`` and ``no_gravity`` (derived again with gravity
reversed or removed); ``use = { quantity = "M", body = "rod" }`` takes another quantity of the
derivation as the mistake.  ``feedback`` is what a student who gives that answer is told.

Draws: ``choice``, ``sample`` (with ``count``: distinct elements), ``range``, ``integer``; a draw
may use the draws above it (``exclude = ["{{a1}}"]``, a bound or a list ``"{{k}}"``), and a drawn
value may hold placeholders of other draws (one level).  ``{{name}}``, ``{{name.key}}`` (a drawn
table's entry), ``{{name.2}}`` (a drawn list's element, from 1), at any depth, anywhere in a
string is replaced by the drawn value; a string that is only ``"{{name}}"`` becomes the drawn
value itself (a number, a list).  ``[names]`` entries may give ``aliases`` and ``offer`` (false
or a drawn boolean: the name is listed only where a key uses it or the draw says so).  Nothing
in the file is executed: expressions are read by the safe parser.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import sympy as sp

from ...model_file import RESERVED_NAMES, TomlLines, parse_toml, read_text_file
from ..bank import STRUCTURES, Draw, ExerciseTemplate, Part, Spec, SymbolInfo, WrongAnswer
from ..safe_parse import AnswerError, parse_answer
from .quantities import (BODY_QUANTITIES, EXPRESSION_TRANSFORMS, MODEL_TRANSFORMS, QUANTITIES, TRANSFORMS,
                         QuantityError, apply_expression_transform, compute, describe)

__all__ = ["AuthoringError", "ExerciseFile", "read_exercise_file", "parse_exercise_file", "KINDS"]

KINDS = ("expression", "matrix", "vector", "rotation", "number")
_TOP_KEYS = ("exercise", "draw", "model", "names", "part")
_EXERCISE_KEYS = ("id", "title", "summary", "statement", "params")
_PART_KEYS = ("name", "ask", "quantity", "body", "rows", "columns", "entry", "coordinate", "step", "at", "kind",
              "structure", "tolerance", "points", "hints", "simplify", "rotation_free", "wrong")
_WRONG_KEYS = ("name", "transform", "feedback", "factor", "substitute", "zero", "use")
_USE_KEYS = ("quantity", "body", "rows", "columns", "entry", "coordinate", "step")
_MODEL_REFERENCES = ("file", "urdf", "ready")
_INLINE_MODEL_META = ("name", "dim", "description")
_ID = re.compile(r"^[a-z][a-z0-9_]*(\.[A-Za-z][A-Za-z0-9_]*)+$")
_PLACEHOLDER = re.compile(r"\{\{\s*([A-Za-z_][A-Za-z0-9_]*)((?:\.(?:[A-Za-z_][A-Za-z0-9_]*|[1-9][0-9]*))*)\s*\}\}")
_NUMBER_TOLERANCE = 1e-3


class AuthoringError(ValueError):
    """A bad exercise file: the message names the file, the line and the part."""


@dataclass
class ExerciseFile:
    """One exercise file, read and checked for its structure (variants are built by :meth:`build`)."""

    path: Path
    text: str
    data: dict
    lines: TomlLines = field(repr=False)

    @property
    def id(self) -> str:
        return self.data["exercise"]["id"]

    @property
    def title(self) -> str:
        return self.data["exercise"].get("title") or self.id

    @property
    def summary(self) -> str:
        return self.data["exercise"].get("summary") or self.title

    @property
    def draws(self) -> dict:
        return self.data.get("draw", {})

    @property
    def parts(self) -> list[dict]:
        return self.data["part"]

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode("utf-8")).hexdigest()

    # -------------------------------------------------------------- errors
    def where(self, path: tuple = (), part: "int | None" = None) -> str:
        """``file:line`` (and the part) of ``path``, for messages."""
        line = self.lines.find(path) if path else None
        loc = f"{self.path}:{line}" if line else str(self.path)
        if part is not None:
            loc += f": part {part} '{self.parts[part - 1].get('name', '?')}'"
        return loc

    def error(self, path: tuple, message: str, part: "int | None" = None) -> AuthoringError:
        return AuthoringError(f"{self.where(path, part)}: {message}")

    def template(self) -> ExerciseTemplate:
        """The bank's template of this exercise (its variants are :meth:`build` of a draw)."""
        return ExerciseTemplate(self.id, self.title, self.summary, self.build)

    # -------------------------------------------------------------- variants
    def draw_values(self, draw: Draw) -> dict:
        """The variant's draws, in file order (JSON-able values)."""
        values = {}
        for name, spec in self.draws.items():
            path = ("draw", name)
            # a list, a bound or an exclusion may be an earlier draw; the options themselves are put in below
            spec = {k: (substitute(v, values, self, path) if k != "choice" or isinstance(v, str) else v)
                    for k, v in spec.items()}
            if "choice" in spec or "sample" in spec:
                options = spec.get("choice", spec.get("sample"))
                if isinstance(options, list) and "exclude" in spec:
                    options = [o for o in options if o not in spec["exclude"]]
                count = spec.get("count", 1) if "sample" in spec else 1
                if not isinstance(options, list) or len(options) < count or not options:
                    raise self.error(path, f"[draw] '{name}': not enough left to choose from "
                                           f"({spec.get('choice', spec.get('sample'))!r}"
                                           + (f" without {spec['exclude']!r})" if "exclude" in spec else ")"))
                picked = draw.sample(options, count) if "sample" in spec else draw.choice(options)
                values[name] = copy.deepcopy(picked)
            elif "integer" in spec:
                lo, hi = self._bounds(spec["integer"], (int,), path, name)
                values[name] = draw.integer(lo, hi, nonzero=bool(spec.get("nonzero", False)))
            else:
                lo, hi = self._bounds(spec["range"], (int, float), path, name)
                digits = spec.get("digits", 2)
                values[name] = float(round(float(draw.decimal(lo, hi, digits)), digits))
        # a drawn value may itself use the draws (an option's "-{{a}}*I0" takes the drawn a; one level)
        return {name: substitute(v, values, self, ("draw", name)) for name, v in values.items()}

    def _bounds(self, lo_hi, numeric: tuple, path: tuple, name: str) -> tuple:
        """``[lo, hi]`` of a draw, once earlier draws are put in."""
        if (not isinstance(lo_hi, list) or len(lo_hi) != 2
                or any(isinstance(v, bool) or not isinstance(v, numeric) for v in lo_hi) or lo_hi[0] > lo_hi[1]):
            raise self.error(path, f"[draw] '{name}': the bounds {lo_hi!r} are not [lo, hi] with lo <= hi")
        return lo_hi[0], lo_hi[1]

    def build(self, draw: Draw) -> Spec:
        """One variant: the draws put in, the model derived, every key computed."""
        values = self.draw_values(draw)
        data = substitute(self.data, values, self, ())
        derived = _derive(self, data["model"])
        parts = [self._part(k, p, data["model"], derived) for k, p in enumerate(data["part"], 1)]
        symbols = self._symbols(parts, data, derived)
        params = data["exercise"].get("params", {"draws": values})
        return Spec(data["exercise"]["statement"].strip(), parts, symbols, params,
                    data["exercise"].get("title") or self.id)

    def _part(self, k: int, p: dict, model_data: dict, dm):
        path = ("part", k)
        try:
            key = self._key(p, dm)
        except QuantityError as exc:
            raise self.error(path, str(exc), k) from None
        key = self._shaped(key, p, path, k)
        wrong = []
        for j, w in enumerate(p.get("wrong", []), 1):
            wpath = (*path, "wrong", j)
            try:
                answer = self._wrong_answer(p, w, model_data, dm, key)
            except (QuantityError, ValueError, TypeError, ZeroDivisionError) as exc:
                raise self.error(wpath, f"wrong answer {j}: {exc}", k) from None
            name = w.get("name") or " + ".join(_as_list(w.get("transform"))) or f"use {w.get('use')}"
            wrong.append(WrongAnswer(name, answer, w["feedback"].strip()))
        kind = p.get("kind", "expression")
        ask = p.get("ask") or self._default_ask(p, dm, key)
        rtol = p.get("tolerance", _NUMBER_TOLERANCE if kind == "number" else 1e-8)
        structure = p.get("structure") or ("rotation" if kind == "rotation" else None)
        return Part(p["name"], key, ask, structure, float(rtol),
                    float(p.get("points", 1)), tuple(h.strip() for h in p.get("hints", [])), tuple(wrong))

    def _key(self, p: dict, dm):
        spec = dict(p)
        if "at" in spec:
            spec["at"] = {n: self._expr(v, ("part",), f"at.{n}") for n, v in spec["at"].items()}
        return compute(spec, dm)

    def _shaped(self, key, p: dict, path: tuple, k: int):
        kind = p.get("kind", "expression")
        if isinstance(key, sp.MatrixBase) and key.shape == (1, 1) and kind in ("expression", "number"):
            key = key[0, 0]
        if kind in ("expression", "number") and isinstance(key, sp.MatrixBase):
            raise self.error((*path, "kind"), f"kind = {kind!r} but the key is a {key.rows}×{key.cols} matrix "
                                              "(use kind = \"matrix\" or pick an entry)", k)
        if kind in ("matrix", "vector", "rotation") and not isinstance(key, sp.MatrixBase):
            raise self.error((*path, "kind"), f"kind = {kind!r} but the key is a scalar (use kind = \"expression\")", k)
        if kind == "vector" and key.cols != 1:
            raise self.error((*path, "kind"), f"kind = 'vector' but the key is {key.rows}×{key.cols}, not a column", k)
        if kind == "rotation" and (key.rows != key.cols or key.rows not in (2, 3)):
            raise self.error((*path, "kind"), f"kind = 'rotation' but the key is {key.rows}×{key.cols}", k)
        if kind == "number":
            if key.free_symbols:
                names = ", ".join(sorted(s.name for s in key.free_symbols))
                raise self.error((*path, "at"), f"kind = 'number' but the key still depends on {names}: give their "
                                                "values in at = { ... }", k)
            value = complex(sp.N(key, 17))
            if abs(value.imag) > 1e-12 * max(1.0, abs(value.real)) or not math.isfinite(value.real):
                raise self.error(path, f"the key {key} is not a finite real number", k)
            key = sp.Float(value.real, 15)
        return sp.ImmutableMatrix(key) if isinstance(key, sp.MatrixBase) else key

    def _wrong_answer(self, p: dict, w: dict, model_data: dict, dm, key):
        transforms = _as_list(w.get("transform"))
        if "use" in w or any(t in MODEL_TRANSFORMS for t in transforms):
            spec = {**p, **w.get("use", {})}
            if "use" in w and "quantity" in w["use"] and "step" not in w["use"]:
                spec.pop("step", None)
            other = dm
            for name in transforms:
                if name in MODEL_TRANSFORMS:
                    other = _derive(self, model_data, gravity=name)
            value = self._shaped(self._key(spec, other), {**p, "kind": "matrix" if isinstance(key, sp.MatrixBase)
                                                          else p.get("kind", "expression")}, ("part",), None)
        else:
            value = key
        options = {"factor": self._expr(w.get("factor", 1), (), "factor"),
                   "substitute": {n: self._expr(v, (), f"substitute.{n}") for n, v in w.get("substitute", {}).items()},
                   "zero": w.get("zero", [])}
        for name in transforms:
            if name in EXPRESSION_TRANSFORMS:
                value = apply_expression_transform(name, value, options)
        return sp.ImmutableMatrix(value) if isinstance(value, sp.MatrixBase) else value

    def _expr(self, value, path: tuple, key: str) -> sp.Expr:
        if isinstance(value, bool):
            raise self.error(path, f"{key}: expected a number or an expression, got a boolean")
        if isinstance(value, int):
            return sp.Integer(value)
        if isinstance(value, float):
            return sp.Rational(repr(value))
        if not isinstance(value, str):
            raise self.error(path, f"{key}: expected a number or an expression, got {type(value).__name__}")
        names = {m: sp.Symbol(m, real=True) for m in re.findall(r"[A-Za-z_][A-Za-z0-9_]*", value)
                 if m not in RESERVED_NAMES or m == "t"}  # sin, cos, pi, ... are read as themselves
        try:
            return parse_answer(value, names, evaluate=True)
        except AnswerError as exc:
            raise self.error(path, f"{key}: {value!r}: {exc}") from None

    def _default_ask(self, p: dict, dm, key) -> str:
        label = describe(p, dm)
        if "entry" in p:
            e = p["entry"]
            label = f"the entry {tuple(e) if not isinstance(e, int) else e} of ${label}$"
        elif label:
            label = f"${label}$"
        else:
            label = p["name"]
        if "at" in p:
            from ..bank import latex_name

            label += " at " + ", ".join(f"${latex_name(n)} = {_format(v)}$" for n, v in p["at"].items())
        if isinstance(key, sp.MatrixBase):
            label += f" ({key.rows}×{key.cols})"
        return label

    def _symbols(self, parts: list[Part], data: dict, dm) -> list[SymbolInfo]:
        used: set[sp.Symbol] = set()
        for part in parts:
            used |= _free(part.expected)
        declared = data.get("names", {})
        model = dm.model
        rotation = {}
        for b in model.bodies:
            if b.R is not None and model.dim == 3:
                for i in range(3):
                    for j in range(3):
                        s = b.R[i, j]
                        if isinstance(s, sp.Symbol):
                            rotation[s] = (f"R{b.index}", i + 1, j + 1)
        for name, d in declared.items():
            if not isinstance(d, dict) or d.get("offer", True):
                used.add(sp.Symbol(name, real=True))
        meanings = _meanings(model, data.get("model", {}))
        params = {s.name for s in model.parameters}
        out = []
        for s in sorted(used, key=lambda s: _order(s, model)):
            d = declared.get(s.name, {})
            d = {"meaning": d} if isinstance(d, str) else d
            meaning = d.get("meaning") or meanings.get(s.name) or s.name
            positive = d.get("positive", s.name in params)
            rng = tuple(d["range"]) if "range" in d else None
            aliases = tuple(d.get("aliases", ()))
            out.append(SymbolInfo(s.name, s, meaning, bool(positive), rng, aliases, rotation.get(s)))
        return out


def _free(expr) -> set:
    return set(expr.free_symbols) if isinstance(expr, sp.Basic) else set()


def _order(s: sp.Symbol, model) -> tuple:
    coords = [c.name for c in model.coordinates]
    speeds = [u.name for u in model.speeds]
    params = [p.name for p in model.parameters]
    for rank, names in enumerate((coords, speeds, [n.replace("_dot", "_ddot") for n in speeds], params)):
        if s.name in names:
            return (rank, names.index(s.name), s.name)
    return (4, 0, s.name)


def _meanings(model, model_data: dict) -> dict[str, str]:
    out = {}
    for b in model.bodies:
        kind = type(b.joint).__name__.lower()
        for q in b.coordinates:
            if kind in ("revolute", "prismatic"):
                what = "angle" if kind == "revolute" else "position"
                out[q.name] = f"the joint {what} of {b.name}"
        for u in b.speeds:
            out[u.name] = f"a rate of {b.name}"
            out[u.name.replace("_dot", "_ddot")] = f"an acceleration of {b.name}"
    for n, v in (model_data.get("parameters") or {}).items():
        if isinstance(v, dict) and isinstance(v.get("description"), str):
            out[n] = v["description"]
        else:
            out.setdefault(n, f"the parameter {n}")
    for p in model.parameters:
        out.setdefault(p.name, f"the parameter {p.name}")
    out["t"] = "the time t"
    return out


def _as_list(value) -> list:
    if value is None:
        return []
    return list(value) if isinstance(value, list) else [value]


# ------------------------------------------------------------------------------------ draws put in


def substitute(value, draws: Mapping[str, Any], ef: "ExerciseFile | None" = None, path: tuple = ()):
    """``value`` (TOML data) with every ``{{name}}`` replaced by the drawn value."""
    if isinstance(value, dict):
        skip = ("draw",) if not path else ()
        return {k: (v if k in skip else substitute(v, draws, ef, (*path, k))) for k, v in value.items()}
    if isinstance(value, list):
        return [substitute(v, draws, ef, (*path, i + 1)) for i, v in enumerate(value)]
    if not isinstance(value, str) or "{{" not in value:
        return value
    whole = _PLACEHOLDER.fullmatch(value.strip())
    if whole:
        return copy.deepcopy(_lookup(whole, draws, ef, path))

    def text(m: re.Match) -> str:
        v = _lookup(m, draws, ef, path)
        return _format(v)

    return _PLACEHOLDER.sub(text, value)


def _lookup(m: re.Match, draws: Mapping[str, Any], ef, path: tuple):
    """The drawn value of ``{{name}}``, ``{{name.key}}`` (a drawn table's entry) or ``{{name.2}}``
    (a drawn list's element, from 1), and so on down: ``{{axes.1.e}}``."""
    name, keys = m.group(1), [k for k in m.group(2).split(".") if k]
    if name not in draws:
        msg = f"{{{{{name}}}}} is not a draw; the draws are {', '.join(draws) or 'none'}"
        raise ef.error(path, msg) if ef else AuthoringError(msg)
    v, seen = draws[name], name
    for key in keys:
        if key.isdigit():
            if not isinstance(v, list) or not 1 <= int(key) <= len(v):
                msg = f"{{{{{seen}.{key}}}}}: the drawn value {v!r} has no element {key} (counted from 1)"
                raise ef.error(path, msg) if ef else AuthoringError(msg)
            v = v[int(key) - 1]
        else:
            if not isinstance(v, dict) or key not in v:
                msg = f"{{{{{seen}.{key}}}}}: the drawn value {v!r} has no key {key!r}"
                raise ef.error(path, msg) if ef else AuthoringError(msg)
            v = v[key]
        seen += f".{key}"
    return v


def _draw_reference(value) -> bool:
    """Whether a draw's list or bounds refer to an earlier draw (checked when the variant is drawn)."""
    if isinstance(value, str):
        return bool(_PLACEHOLDER.search(value))
    return isinstance(value, list) and any(isinstance(v, str) and _PLACEHOLDER.search(v) for v in value)


def _format(v) -> str:
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float) and v.is_integer():
        return str(int(v))
    if isinstance(v, list):
        return "[" + ", ".join(_format(x) for x in v) + "]"
    return str(v)


# ------------------------------------------------------------------------------------ models

_DERIVED: dict[str, Any] = {}


def _derive(ef: ExerciseFile, model_data: dict, gravity: "str | None" = None):
    """The derived model of the (draws put in) model table, cached by its content."""
    from ...derivation import derive

    key = json.dumps([str(ef.path.parent.resolve()), model_data, gravity], sort_keys=True, default=str)
    if key not in _DERIVED:
        model = _model(ef, model_data)
        if gravity == "gravity_sign":
            if model.gravity is None:
                raise QuantityError("gravity_sign: the model has no gravity")
            model.gravity = -model.gravity
        elif gravity == "no_gravity":
            model.gravity = None
        if len(_DERIVED) > 128:
            _DERIVED.clear()
        _DERIVED[key] = derive(model)
    return _DERIVED[key]


def _model(ef: ExerciseFile, data: dict):
    from ...model import ModelError
    from ...model_file import ModelFileError, _Reader, load_model_file

    refs = [k for k in _MODEL_REFERENCES if k in data]
    try:
        if "file" in data:
            return load_model_file(_resolve(ef, data["file"], ("model", "file"))).model
        if "urdf" in data:
            from ...importers.urdf import model_from_urdf

            return model_from_urdf(_resolve(ef, data["urdf"], ("model", "urdf")),
                                   floating_base=bool(data.get("floating_base", False)))
        if "ready" in data:
            from ...models import ready_model

            return ready_model(data["ready"])
    except (ModelFileError, ModelError) as exc:
        raise ef.error(("model", refs[0]), str(exc)) from None
    inline = {k: v for k, v in data.items() if k not in _INLINE_MODEL_META}
    meta = {k: v for k, v in data.items() if k in _INLINE_MODEL_META}
    meta.setdefault("name", ef.id.replace(".", "_"))
    reader = _Reader({"model": meta, **inline}, "", str(ef.path))
    reader.lines = _PrefixedLines(ef.lines)
    try:
        return reader.read().model
    except ModelFileError as exc:
        raise AuthoringError(str(exc).replace(" [", " [model.", 1).replace("[model.[", "[[model.")) from None
    except ModelError as exc:
        raise ef.error(("model",), str(exc)) from None


class _PrefixedLines:
    """The model reader's line lookups, for a model table inside an exercise file."""

    def __init__(self, lines: TomlLines):
        self.inner = lines

    def find(self, path: tuple) -> "int | None":
        path = tuple(path)
        return self.inner.find(path if path[:1] == ("model",) else ("model", *path))


def _resolve(ef: ExerciseFile, name, path: tuple) -> Path:
    if not isinstance(name, str) or not name:
        raise ef.error(path, "expected a file name (relative to the exercise file)")
    p = (ef.path.parent / name)
    if not p.is_file():
        raise ef.error(path, f"{name!r}: no such file next to the exercise file")
    return p


# ------------------------------------------------------------------------------------ reading


def parse_exercise_file(text: str, path: "str | Path") -> ExerciseFile:
    """Read and check the structure of an exercise file's text (``path`` names it in messages
    and is where model files are looked up)."""
    path = Path(path)
    data = parse_toml(text, str(path), AuthoringError)
    ef = ExerciseFile(path, text, data, TomlLines(text))
    _Structure(ef).check()
    return ef


def read_exercise_file(path: "str | Path") -> ExerciseFile:
    """Read an exercise file (see the module docstring for the format)."""
    p = Path(path)
    return parse_exercise_file(read_text_file(p, AuthoringError), p)


def is_exercise_data(data: Mapping) -> bool:
    """Whether TOML ``data`` is an exercise file (a ``[exercise]`` table; set files have ``[[exercise]]``)."""
    return isinstance(data.get("exercise"), dict)


class _Structure:
    """The structural checks of a file (keys, types, names); variants are checked by the checker."""

    def __init__(self, ef: ExerciseFile):
        self.ef = ef

    def fail(self, path: tuple, message: str, part: "int | None" = None):
        raise self.ef.error(path, message, part)

    def keys(self, table, allowed, path, what, part=None):
        if not isinstance(table, dict):
            self.fail(path, f"{what} must be a table", part)
        for k in table:
            if k not in allowed:
                close = [a for a in allowed if a.startswith(k[:2])]
                hint = f" (did you mean '{close[0]}'?)" if close else ""
                self.fail((*path, k), f"{what}: unknown key '{k}'{hint}; allowed: {', '.join(allowed)}", part)

    def check(self) -> None:
        d = self.ef.data
        self.keys(d, _TOP_KEYS, (), "top level")
        if not is_exercise_data(d):
            self.fail((), "an exercise file needs an [exercise] table with id, title and statement")
        ex = d["exercise"]
        self.keys(ex, _EXERCISE_KEYS, ("exercise",), "[exercise]")
        for key in ("id", "statement"):
            if not isinstance(ex.get(key), str) or not ex[key].strip():
                self.fail(("exercise", key), f"[exercise] needs {key} = \"...\" (a string)")
        if not _ID.match(ex["id"]):
            self.fail(("exercise", "id"), f"id {ex['id']!r} must be lower-case words joined by '.', such as "
                                          "'course.cart.B' (letters, digits, '_')")
        for key in ("title", "summary"):
            if key in ex and not isinstance(ex[key], str):
                self.fail(("exercise", key), f"{key} must be a string")
        if "params" in ex and not isinstance(ex["params"], dict):
            self.fail(("exercise", "params"), "params must be a table (the variant's choices a gradebook records)")
        self.draws(d.get("draw", {}))
        self.model(d.get("model"))
        names = d.get("names", {})
        self.keys(names, list(names), ("names",), "[names]")
        for n, v in names.items():
            if not (n.isidentifier() and n.isascii()):
                self.fail(("names", n), f"[names]: {n!r} is not a name")
            if isinstance(v, dict):
                self.keys(v, ("meaning", "positive", "range", "aliases", "offer"), ("names", n), f"[names] '{n}'")
                aliases = v.get("aliases", [])
                if not isinstance(aliases, list) or not all(isinstance(a, str) and a.isidentifier() and a.isascii()
                                                            for a in aliases):
                    self.fail(("names", n, "aliases"), f"[names] '{n}': aliases must be a list of names")
                offer = v.get("offer", True)
                if not isinstance(offer, bool) and not (isinstance(offer, str) and _PLACEHOLDER.fullmatch(offer)):
                    self.fail(("names", n, "offer"), f"[names] '{n}': offer is true, false or a draw \"{{{{name}}}}\"")
            elif not isinstance(v, str):
                self.fail(("names", n), f"[names] '{n}': give its meaning (a string) or a table")
        parts = d.get("part")
        if not isinstance(parts, list) or not parts:
            self.fail((), "the exercise needs at least one [[part]]")
        seen = set()
        for k, p in enumerate(parts, 1):
            self.part(p, k)
            if p["name"] in seen:
                self.fail(("part", k, "name"), f"two parts are named {p['name']!r}", k)
            seen.add(p["name"])

    def draws(self, draws) -> None:
        if not isinstance(draws, dict):
            self.fail(("draw",), "[draw] must be a table of draws")
        for name, spec in draws.items():
            path = ("draw", name)
            if not (name.isidentifier() and name.isascii()):
                self.fail(path, f"[draw]: {name!r} is not a name")
            if not isinstance(spec, dict):
                self.fail(path, f"[draw] '{name}': give {{ choice = [...] }}, {{ sample = [...], count = 2 }}, "
                                "{ range = [lo, hi] } or { integer = [lo, hi] }")
            kinds = [k for k in ("choice", "sample", "range", "integer") if k in spec]
            if len(kinds) != 1:
                self.fail(path, f"[draw] '{name}': give exactly one of choice, sample, range, integer")
            allowed = {"choice": ("choice", "exclude"), "sample": ("sample", "count", "exclude"),
                       "range": ("range", "digits"), "integer": ("integer", "nonzero")}[kinds[0]]
            self.keys(spec, allowed, path, f"[draw] '{name}'")
            earlier = _draw_reference(spec[kinds[0]])
            if kinds[0] == "sample":
                count = spec.get("count")
                if isinstance(count, bool) or not isinstance(count, int) or count < 1:
                    self.fail(path, f"[draw] '{name}': sample needs count = how many distinct elements (1 or more)")
            if kinds[0] in ("choice", "sample"):
                if not earlier and (not isinstance(spec[kinds[0]], list) or not spec[kinds[0]]):
                    self.fail(path, f"[draw] '{name}': {kinds[0]} must be a non-empty list")
                if "exclude" in spec and not isinstance(spec["exclude"], list):
                    self.fail((*path, "exclude"), f"[draw] '{name}': exclude must be a list (of values, or of "
                                                  "earlier draws \"{{name}}\")")
            elif not earlier:
                lo_hi = spec[kinds[0]]
                numeric = (int,) if kinds[0] == "integer" else (int, float)
                if (not isinstance(lo_hi, list) or len(lo_hi) != 2 or any(isinstance(v, bool) or
                                                                          not isinstance(v, numeric) for v in lo_hi)
                        or lo_hi[0] > lo_hi[1]):
                    self.fail(path, f"[draw] '{name}': {kinds[0]} = [lo, hi] with lo <= hi"
                                    + (" (whole numbers)" if kinds[0] == "integer" else ""))
                digits = spec.get("digits", 2)
                if isinstance(digits, bool) or not isinstance(digits, int) or not 0 <= digits <= 6:
                    self.fail(path, f"[draw] '{name}': digits must be a whole number 0..6")

    def model(self, model) -> None:
        if not isinstance(model, dict):
            self.fail(("model",), "the exercise needs a [model] table (inline, or file/urdf/ready = ...)")
        refs = [k for k in _MODEL_REFERENCES if k in model]
        if len(refs) > 1:
            self.fail(("model",), f"[model]: give one of {', '.join(_MODEL_REFERENCES)}, not {refs}")
        if refs:
            allowed = (refs[0], "floating_base") if refs[0] == "urdf" else (refs[0],)
            self.keys(model, allowed, ("model",), "[model]")

    def part(self, p, k: int) -> None:
        path = ("part", k)
        self.keys(p, _PART_KEYS, path, f"[[part]] #{k}", k)
        name = p.get("name")
        if not isinstance(name, str) or not name.isidentifier() or not name.isascii():
            self.fail((*path, "name"), f"[[part]] #{k} needs name = \"B\" (letters, digits, '_'; the same in "
                                       "every variant)")
        q = p.get("quantity")
        if q not in QUANTITIES and not (isinstance(q, str) and "{{" in q):
            self.fail((*path, "quantity"), f"quantity {q!r} is not one of {', '.join(QUANTITIES)}", k)
        kind = p.get("kind", "expression")
        if kind not in KINDS:
            self.fail((*path, "kind"), f"kind {kind!r} is not one of {', '.join(KINDS)}", k)
        points = p.get("points", 1)
        if isinstance(points, bool) or not isinstance(points, (int, float)) or not 0 < points <= 1000:
            self.fail((*path, "points"), f"points must be a number in (0, 1000], not {points!r}", k)
        tol = p.get("tolerance", 1e-3)
        if isinstance(tol, bool) or not isinstance(tol, (int, float)) or not 0 < tol < 1:
            self.fail((*path, "tolerance"), f"tolerance (relative) must be in (0, 1), not {tol!r}", k)
        hints = p.get("hints", [])
        if not isinstance(hints, list) or not all(isinstance(h, str) for h in hints):
            self.fail((*path, "hints"), "hints must be a list of strings (Markdown)", k)
        for key in ("ask", "body", "step", "coordinate", "simplify"):
            if key in p and not isinstance(p[key], str):
                self.fail((*path, key), f"{key} must be a string", k)
        if "structure" in p and p["structure"] not in STRUCTURES:
            self.fail((*path, "structure"), f"structure is one of {', '.join(STRUCTURES)}", k)
        if p.get("simplify", "auto") not in ("auto", "none", "trigsimp", "simplify", "factor", "expand"):
            self.fail((*path, "simplify"), "simplify is one of auto, none, trigsimp, simplify, factor, expand", k)
        if "rotation_free" in p and not isinstance(p["rotation_free"], bool):
            self.fail((*path, "rotation_free"), "rotation_free is true or false", k)
        if "at" in p and not isinstance(p["at"], dict) and not (isinstance(p["at"], str)
                                                              and _PLACEHOLDER.fullmatch(p["at"].strip())):
            self.fail((*path, "at"), "at must be a table of values, such as at = { theta = 0.3 }", k)
        if q in BODY_QUANTITIES and "body" in p and not isinstance(p["body"], str):
            self.fail((*path, "body"), "body must be a body's name", k)
        wrong = p.get("wrong", [])
        if not isinstance(wrong, list):
            self.fail((*path, "wrong"), "use [[part.wrong]] tables for the named wrong answers", k)
        for j, w in enumerate(wrong, 1):
            wpath = (*path, "wrong", j)
            self.keys(w, _WRONG_KEYS, wpath, f"wrong answer {j}", k)
            if not isinstance(w.get("feedback"), str) or not w["feedback"].strip():
                self.fail(wpath, f"wrong answer {j} needs feedback = \"...\" (what the student is told)", k)
            transforms = _as_list(w.get("transform"))
            if not transforms and "use" not in w:
                self.fail(wpath, f"wrong answer {j}: give transform = one of {', '.join(TRANSFORMS)} "
                                 "(or use = { quantity = ... })", k)
            for t in transforms:
                if t not in TRANSFORMS:
                    self.fail((*wpath, "transform"), f"wrong answer {j}: unknown transform {t!r}; choose from "
                                                     f"{', '.join(TRANSFORMS)}", k)
            needs = {"scale": "factor", "substitute": "substitute", "zero": "zero"}
            for t, key in needs.items():
                if t in transforms and key not in w:
                    self.fail(wpath, f"wrong answer {j}: transform {t!r} needs {key} = ...", k)
            if "substitute" in w and not isinstance(w["substitute"], dict):
                self.fail((*wpath, "substitute"), "substitute must be a table such as { l = \"2*l\" }", k)
            if "zero" in w and (not isinstance(w["zero"], list) or not all(isinstance(z, str) for z in w["zero"])):
                self.fail((*wpath, "zero"), "zero must be a list of names", k)
            if "use" in w:
                self.keys(w["use"], _USE_KEYS, (*wpath, "use"), f"wrong answer {j}, use", k)
