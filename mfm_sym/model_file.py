"""User model files: a small, validated TOML format for :class:`mfm_sym.model.Model`.

A file describes the bodies of a tree, their joints, loads, actuators, prescribed motions,
parameters with default values, and optionally an initial state and simulation settings::

    [model]
    name = "double_pendulum"        # default: the file name
    dim = 2                         # 2 or 3 (default 3)
    description = "Two links in a vertical plane."
    inputs = ["tau1", "Fw1"]        # optional: the inputs, in order (default: the actuators)

    [parameters]                    # every name used below, with its default value (SI)
    m1 = 1.0
    l1 = { value = 0.5, unit = "m", description = "joint 1 to the CM of link 1" }

    [gravity]
    magnitude = "g"                 # along direction (default −e2 in 2D, −e3 in 3D)
    direction = [0, -1]

    [[body]]                        # bodies in order, parents first: α = 1, 2, …
    name = "link1"
    parent = "link2"                # omit for a body joined to the inertial frame
    mass = "m1"
    inertia = "m1*L1^2/12"          # 2D: one value; 3D: [J1, J2, J3] or a 3x3 array
    cm_offset = [0, "-l1"]          # from the joint to the CM, body frame
    joint = { type = "revolute", coordinate = "theta1", axis = [0, 0, 1], location = [0, 0] }

    [[load]]
    type = "force"                  # "force" (inertial components) or "moment" (body components)
    body = "ship"
    vector = ["Fw1", "Fw2", "Fw3"]
    point = [0, 0, 0]               # force only: where it acts, body frame from the CM

    [[actuator]]                    # a motor at the joint of body: +τ on it, −τ on its parent (Eq. 54)
    body = "crane"
    name = "Mc"                     # a parameter (its default is the torque)

    [[prescribed]]                  # a joint coordinate given as a function of time t
    coordinate = "xi"
    angle = "A*sin(2*pi*f*t)"       # or: rate = "phi_rate" with initial = 0

    [initial]                       # initial state by name (coordinates, speeds, roll1, pitch1, yaw1)
    theta1 = 1.0

    [simulation]                    # defaults for ``mfm simulate``
    t_end = 10.0
    dt = 0.01
    method = "lie-rk4"

Joint types and their keys: ``revolute`` (coordinate; axis, default e3; location; orientation,
the constant rotation R0 of the joint frame, a numeric matrix); ``prismatic`` (coordinate; axis,
default e1; location; orientation); ``free`` (root bodies only); ``spherical`` (location; anywhere
in a 3D tree); ``fixed`` (location; rotation, a numeric matrix). Axes
must be numeric unit vectors. Revolute and prismatic coordinates may be prescribed.

Values are numbers, parameter names or expressions in a string: ``+ - * / ^`` (or ``**``),
parentheses, ``pi``, and the functions sin cos tan asin acos atan atan2 sinh cosh tanh exp log
sqrt abs. Expressions are untrusted text: they are parsed by
:func:`mfm_sym.exercises.safe_parse.parse_answer` (a tokenizer and parser, never ``eval``),
and may use only declared parameters — plus ``t`` in prescribed motions and loads, and the
model's coordinates and speeds in loads.

Every error names the file, the line when it can be found, the table and the key:
``model.toml:23: [[body]] #2 'boom', key 'axis': [1, 1, 0] is not a unit vector (length 1.41421)``.
"""

from __future__ import annotations

import difflib
import math
import re
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

import sympy as sp

from .model import Fixed, Free, Model, ModelError, Prismatic, Revolute, Spherical, t

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - Python 3.10
    import tomli as tomllib

__all__ = ["ModelFile", "ModelFileError", "TomlLines", "load_model_file", "parse_model_file", "parse_toml",
           "read_text_file", "RESERVED_NAMES"]

#: Names a parameter may not take: the time, the constant, the functions of expressions.
RESERVED_NAMES = frozenset({"t", "pi", "sin", "cos", "tan", "cot", "sec", "csc", "asin", "acos", "atan", "atan2",
                            "sinh", "cosh", "tanh", "exp", "log", "ln", "sqrt", "abs", "arcsin", "arccos", "arctan"})

_TOP_KEYS = ("model", "parameters", "gravity", "body", "load", "actuator", "prescribed", "initial", "simulation")
_JOINT_TYPES = {"revolute": Revolute, "prismatic": Prismatic, "free": Free, "spherical": Spherical, "fixed": Fixed}
_JOINT_KEYS = {
    "revolute": ("type", "coordinate", "axis", "location", "orientation"),
    "prismatic": ("type", "coordinate", "axis", "location", "orientation"),
    "free": ("type",),
    "spherical": ("type", "location"),
    "fixed": ("type", "location", "rotation"),
}


class ModelFileError(ValueError):
    """A model file that cannot be read: the message names the file, line, table and key."""


@dataclass
class ModelFile:
    """A model read from a file, with the file's parameter defaults, initial state and settings."""

    model: Model
    parameters: dict[str, float]  #: default values by name (only those the model uses)
    units: dict[str, str] = field(default_factory=dict)
    initial: dict[str, float] = field(default_factory=dict)
    simulation: dict[str, Any] = field(default_factory=dict)
    source: str = "<string>"
    warnings: list[str] = field(default_factory=list)


# ------------------------------------------------------------------------------------ lines


class TomlLines:
    """Where each table header and key of a TOML text is (1-based line numbers; tomllib keeps none).

    Paths are tuples such as ``("body", 2, "joint", "axis")``: entries of arrays of tables are
    counted from 1, also when nested (``[[part.wrong]]`` belongs to the last ``[[part]]``), and
    the insides of multi-line strings are skipped. :meth:`find` falls back to the enclosing key
    or table header. Model files and exercise files both use it for their error messages.
    """

    _HEADER = re.compile(r"^\s*(\[\[?)\s*([A-Za-z0-9_.\-\s\"']+?)\s*\]\]?\s*(#.*)?$")
    _KEY = re.compile(r"^\s*((?:[A-Za-z0-9_\-]+|\"[^\"]*\")(?:\s*\.\s*(?:[A-Za-z0-9_\-]+|\"[^\"]*\"))*)\s*=")

    def __init__(self, text: str):
        self.lines: dict[tuple, int] = {}
        counts: dict[tuple, int] = {}
        prefix: tuple = ()
        depth = 0
        in_string: str | None = None
        for number, raw in enumerate(text.splitlines(), 1):
            if in_string:  # inside a multi-line string: only look for its end
                if raw.count(in_string) % 2 == 1:
                    in_string = None
                continue
            code = self._without_strings(raw)
            if depth == 0:
                header = self._HEADER.match(raw)
                if header:
                    names = [p.strip().strip("\"'") for p in header.group(2).split(".")]
                    prefix = self._resolve(names, header.group(1) == "[[", counts)
                    self.lines.setdefault(prefix, number)
                    continue
                key = self._KEY.match(raw)
                if key:
                    path = (*prefix, *(p.strip().strip('"') for p in key.group(1).split(".")))
                    self.lines.setdefault(path, number)
            for quote in ('"""', "'''"):
                if raw.count(quote) % 2 == 1:
                    in_string = quote
            depth = max(0, depth + code.count("[") + code.count("{") - code.count("]") - code.count("}"))

    @staticmethod
    def _resolve(names: list[str], is_array: bool, counts: dict[tuple, int]) -> tuple:
        path: tuple = ()
        for k, name in enumerate(names):
            path = (*path, name)
            if k == len(names) - 1 and is_array:
                counts[path] = counts.get(path, 0) + 1
                path = (*path, counts[path])
            elif path in counts:
                path = (*path, counts[path])
        return path

    @staticmethod
    def _without_strings(line: str) -> str:
        line = re.sub(r"\"(?:[^\"\\]|\\.)*\"|'[^']*'", "", line)
        return line.split("#", 1)[0]

    def find(self, path: tuple) -> int | None:
        """The line of ``path``, else of the nearest enclosing key or table (None if unknown)."""
        path = tuple(path)
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return None


def read_text_file(path: "str | Path", error: type[Exception] = ModelFileError) -> str:
    """The UTF-8 text of ``path``; a missing, undecodable or unreadable file is raised as ``error``
    naming the file."""
    p = Path(path)
    try:
        return p.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise error(f"{p}: no such file") from None
    except UnicodeDecodeError as exc:
        raise error(f"{p}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise error(f"{p}: cannot read ({exc.strerror})") from None


def parse_toml(text: str, source: str, error: type[Exception] = ModelFileError) -> dict:
    """``tomllib.loads(text)``; a syntax error is raised as ``error`` with the message
    ``source:line: TOML syntax error (column c): ...``."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        msg = str(exc)
        m = re.search(r"\s*\(at line (\d+), column (\d+)\)\s*$", msg)
        if m:
            raise error(f"{source}:{m.group(1)}: TOML syntax error (column {m.group(2)}): "
                        f"{msg[:m.start()]}") from None
        raise error(f"{source}: TOML syntax error: {msg}") from None


# ------------------------------------------------------------------------------------ reader


class _Reader:
    def __init__(self, data: dict, text: str, source: str):
        self.data = data
        self.source = source
        self.lines = TomlLines(text)
        self.warnings: list[str] = []

    # -------------------------------------------------------------- errors
    def error(self, path: tuple, where: str, key: str | None, message: str) -> ModelFileError:
        line = self.lines.find(path)
        loc = f"{self.source}:{line}" if line else self.source
        what = f"{where}, key '{key}'" if key else where
        return ModelFileError(f"{loc}: {what}: {message}")

    def check_keys(self, table: Mapping, allowed: tuple, path: tuple, where: str) -> None:
        for key in table:
            if key not in allowed:
                raise self.error((*path, key), where, key, f"unknown key{_hint(key, allowed)}; allowed: "
                                                           f"{', '.join(allowed)}")

    def table(self, value, path: tuple, where: str, key: str | None = None) -> dict:
        if not isinstance(value, dict):
            raise self.error(path, where, key, f"expected a table, got {_type_name(value)}")
        return value

    def string(self, table: Mapping, key: str, path: tuple, where: str, required: bool = True) -> str | None:
        if key not in table:
            if required:
                raise self.error(path, where, key, "missing (required)")
            return None
        v = table[key]
        if not isinstance(v, str):
            raise self.error((*path, key), where, key, f"expected a string, got {_type_name(v)}")
        return v

    def identifier(self, table: Mapping, key: str, path: tuple, where: str, required: bool = True) -> str | None:
        v = self.string(table, key, path, where, required)
        if v is not None and not (v.isidentifier() and v.isascii()):
            raise self.error((*path, key), where, key, f"{v!r} is not a name (letters, digits, '_')")
        return v

    def number(self, value, path: tuple, where: str, key: str) -> float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(path, where, key, f"expected a number, got {_type_name(value)}")
        if not math.isfinite(value):
            raise self.error(path, where, key, f"{value} is not finite")
        return float(value)

    # -------------------------------------------------------------- expressions
    def expr(self, value, names: Mapping[str, sp.Symbol], path: tuple, where: str, key: str) -> sp.Expr:
        """A number or a string expression over ``names``, parsed without eval."""
        if isinstance(value, bool):
            raise self.error(path, where, key, "expected a number or an expression, got a boolean")
        if isinstance(value, int):
            return sp.Integer(value)
        if isinstance(value, float):
            if not math.isfinite(value):
                raise self.error(path, where, key, f"{value} is not finite")
            return sp.Rational(repr(value))
        if not isinstance(value, str):
            raise self.error(path, where, key, f"expected a number or an expression, got {_type_name(value)}")
        from .exercises.safe_parse import AnswerError, parse_answer

        try:
            out = parse_answer(value, names, evaluate=True)
        except AnswerError as exc:
            raise self.error(path, where, key,
                             f"{value!r}: {str(exc).replace('the answer', 'the expression')}") from None
        if not isinstance(out, sp.Expr):
            raise self.error(path, where, key, f"{value!r}: expected a scalar expression, not a matrix")
        return out

    def vector(self, value, n: int, names, path, where, key) -> list[sp.Expr]:
        if not isinstance(value, list):
            raise self.error(path, where, key, f"expected a list of {n} values, got {_type_name(value)}")
        if len(value) != n:
            raise self.error(path, where, key, f"expected {n} components (dim {n}), got {len(value)}")
        return [self.expr(v, names, path, where, key) for v in value]

    def unit_axis(self, value, n: int, path, where, key) -> tuple:
        comps = self.vector(value, n, {}, path, where, key)
        vals = [float(c) for c in comps]
        norm = math.sqrt(sum(v * v for v in vals))
        if abs(norm - 1.0) > 1e-12:
            raise self.error(path, where, key, f"{value} is not a unit vector (length {norm:.6g})")
        return tuple(comps)

    # -------------------------------------------------------------- sections
    def read(self) -> ModelFile:
        d = self.data
        self.check_keys(d, _TOP_KEYS, (), "top level")
        meta = self.table(d.get("model", {}), ("model",), "[model]")
        self.check_keys(meta, ("name", "dim", "description", "inputs"), ("model",), "[model]")
        name = self.string(meta, "name", ("model",), "[model]", required=False) or Path(self.source).stem
        dim = meta.get("dim", 3)
        if isinstance(dim, bool) or dim not in (2, 3):
            raise self.error(("model", "dim"), "[model]", "dim", f"must be 2 or 3, got {dim!r}")
        model = Model(name, dim=dim)
        model.description = self.string(meta, "description", ("model",), "[model]", required=False) or ""
        params, units = self.read_parameters()
        symbols = {n: sp.Symbol(n, real=True) for n in params}
        self.read_gravity(model, symbols)
        self.read_bodies(model, symbols)
        state_names = {s.name: s for s in model.coordinates + model.speeds}
        clash = sorted(set(state_names) & set(symbols))
        if clash:
            raise self.error(("parameters", clash[0]), "[parameters]", clash[0],
                             "this name is also a coordinate or speed of the model")
        self.read_loads(model, {**symbols, **state_names, "t": t})
        self.read_actuators(model, symbols)
        self.read_prescribed(model, {**symbols, "t": t})
        if "inputs" in meta:
            self.read_inputs(model, meta["inputs"])
        used = {s.name for s in model.parameters}
        for n in params:
            if n not in used:
                self.warnings.append(f"{self.source}: [parameters] '{n}' is declared but not used by the model")
        initial = self.read_initial(model)
        simulation = self.read_simulation()
        return ModelFile(model, {n: v for n, v in params.items() if n in used},
                         {n: u for n, u in units.items() if n in used}, initial, simulation, self.source,
                         self.warnings)

    def read_parameters(self) -> tuple[dict[str, float], dict[str, str]]:
        path, where = ("parameters",), "[parameters]"
        table = self.table(self.data.get("parameters", {}), path, where)
        values: dict[str, float] = {}
        units: dict[str, str] = {}
        for n, v in table.items():
            if not n.isidentifier() or not n.isascii() or "__" in n:
                raise self.error((*path, n), where, n, "a parameter name must be letters, digits and '_'")
            if n in RESERVED_NAMES:
                raise self.error((*path, n), where, n, "this name is reserved (time, constant or function)")
            if isinstance(v, dict):
                self.check_keys(v, ("value", "unit", "description"), (*path, n), f"{where} '{n}'")
                if "value" not in v:
                    raise self.error((*path, n), where, n, "missing 'value'")
                values[n] = self.number(v["value"], (*path, n), where, n)
                if "unit" in v:
                    units[n] = str(v["unit"])
            else:
                values[n] = self.number(v, (*path, n), where, n)
        return values, units

    def read_gravity(self, model: Model, symbols) -> None:
        if "gravity" not in self.data:
            return
        path, where = ("gravity",), "[gravity]"
        g = self.table(self.data["gravity"], path, where)
        self.check_keys(g, ("magnitude", "direction"), path, where)
        if "magnitude" not in g:
            raise self.error(path, where, "magnitude", "missing (required)")
        mag = self.expr(g["magnitude"], symbols, (*path, "magnitude"), where, "magnitude")
        direction = None
        if "direction" in g:
            direction = self.unit_axis(g["direction"], model.dim, (*path, "direction"), where, "direction")
        try:
            model.set_gravity(mag, direction)
        except (ModelError, ValueError) as exc:
            raise self.error(path, where, None, str(exc)) from None

    def read_bodies(self, model: Model, symbols) -> None:
        bodies = self.data.get("body", [])
        if not isinstance(bodies, list) or not bodies:
            raise self.error(("body",), "[[body]]", None, "the model needs at least one [[body]] table")
        d = model.dim
        for k, b in enumerate(bodies, 1):
            path = ("body", k)
            where = f"[[body]] #{k}"
            b = self.table(b, path, where)
            name = self.identifier(b, "name", path, where)
            where = f"[[body]] #{k} '{name}'"
            self.check_keys(b, ("name", "parent", "mass", "inertia", "cm_offset", "joint"), path, where)
            parent = self.identifier(b, "parent", path, where, required=False)
            known = [x.name for x in model.bodies]
            if parent is not None and parent not in known:
                later = " (a parent must come before its children)" if any(
                    isinstance(x, dict) and x.get("name") == parent for x in bodies) else _hint(parent, known)
                raise self.error((*path, "parent"), where, "parent",
                                 f"unknown parent '{parent}'{later}; bodies before it: {', '.join(known) or 'none'}")
            if "mass" not in b:
                raise self.error(path, where, "mass", "missing (required)")
            mass = self.expr(b["mass"], symbols, (*path, "mass"), where, "mass")
            if "inertia" not in b:
                raise self.error(path, where, "inertia", "missing (required)")
            inertia = self.inertia(b["inertia"], d, symbols, (*path, "inertia"), where)
            cm = None
            if "cm_offset" in b:
                cm = self.vector(b["cm_offset"], d, symbols, (*path, "cm_offset"), where, "cm_offset")
            if "joint" not in b:
                raise self.error(path, where, "joint", "missing (required)")
            joint = self.joint(b["joint"], model, symbols, (*path, "joint"), where)
            try:
                model.add_body(name, mass=mass, inertia=inertia, joint=joint, parent=parent, cm_offset=cm)
            except (ModelError, ValueError) as exc:
                raise self.error(path, where, None, _strip_body_prefix(str(exc), name)) from None

    def inertia(self, value, d: int, symbols, path, where):
        key = "inertia"
        if d == 2:
            if isinstance(value, list):
                if len(value) != 1:
                    raise self.error(path, where, key, f"in 2D the inertia is one value, got {len(value)}")
                value = value[0]
            return self.expr(value, symbols, path, where, key)
        if isinstance(value, list) and len(value) == 3 and all(isinstance(r, list) for r in value):
            rows = [self.vector(r, 3, symbols, path, where, key) for r in value]
            return sp.Matrix(rows)
        if isinstance(value, list) and len(value) == 3:
            return tuple(self.expr(v, symbols, path, where, key) for v in value)
        raise self.error(path, where, key, "in 3D give three principal moments [J1, J2, J3] or a 3x3 array")

    def joint(self, value, model: Model, symbols, path, where):
        d = model.dim
        j = self.table(value, path, where, "joint")
        jt = self.string(j, "type", path, where + ", joint")
        if jt not in _JOINT_TYPES:
            raise self.error((*path, "type"), where, "joint.type",
                             f"unknown joint type {jt!r}; choose one of {', '.join(_JOINT_TYPES)}")
        self.check_keys(j, _JOINT_KEYS[jt], path, f"{where}, {jt} joint")
        loc = None
        if "location" in j:
            loc = self.vector(j["location"], d, symbols, (*path, "location"), where, "joint.location")
        if jt in ("revolute", "prismatic"):
            coord = self.identifier(j, "coordinate", path, where + ", joint")
            taken = {c.name for c in model.coordinates + model.speeds}
            if coord in taken or coord + "_dot" in taken:
                raise self.error((*path, "coordinate"), where, "joint.coordinate",
                                 f"'{coord}' is already a coordinate or speed of the model")
            if coord in symbols:
                raise self.error((*path, "coordinate"), where, "joint.coordinate",
                                 f"'{coord}' is already a parameter")
            default = (0, 0, 1) if jt == "revolute" else ((1, 0, 0) if d == 3 else (1, 0))
            axis = default
            if "axis" in j:
                n = 3 if (jt == "revolute") else d
                axis = self.unit_axis(j["axis"], n, (*path, "axis"), where, "joint.axis")
                if jt == "revolute" and d == 2 and [float(c) for c in axis] != [0.0, 0.0, 1.0]:
                    raise self.error((*path, "axis"), where, "joint.axis", "in 2D a revolute axis is e3 = [0, 0, 1]")
            orientation = self.rotation(j, "orientation", d, path, where) if "orientation" in j else None
            return _JOINT_TYPES[jt](coord, axis=axis, location=loc, orientation=orientation)
        if jt == "free":
            return Free()
        if jt == "spherical":
            return Spherical(location=loc)
        rot = self.rotation(j, "rotation", d, path, where) if "rotation" in j else None
        return Fixed(location=loc, rotation=rot)

    def rotation(self, j: Mapping, key: str, d: int, path, where) -> list:
        """A d×d array of numbers (checked as a rotation by the model)."""
        r = j[key]
        if not (isinstance(r, list) and len(r) == d and all(isinstance(row, list) for row in r)):
            raise self.error((*path, key), where, f"joint.{key}", f"expected a {d}x{d} array of numbers")
        return [self.vector(row, d, {}, (*path, key), where, f"joint.{key}") for row in r]

    def read_loads(self, model: Model, names) -> None:
        loads = self.data.get("load", [])
        if not isinstance(loads, list):
            raise self.error(("load",), "[[load]]", None, "use [[load]] tables (an array of tables)")
        d, r = model.dim, model.rot_dim
        for k, ld in enumerate(loads, 1):
            path, where = ("load", k), f"[[load]] #{k}"
            ld = self.table(ld, path, where)
            self.check_keys(ld, ("type", "body", "vector", "point", "name"), path, where)
            kind = self.string(ld, "type", path, where)
            body = self.identifier(ld, "body", path, where)
            label = self.string(ld, "name", path, where, required=False) or ""
            if kind not in ("force", "moment"):
                raise self.error((*path, "type"), where, "type", f"{kind!r}: choose 'force' or 'moment'")
            if "vector" not in ld:
                raise self.error(path, where, "vector", "missing (required)")
            vec = ld["vector"]
            n = d if kind == "force" else r
            if kind == "moment" and r == 1 and not isinstance(vec, list):
                vec = [vec]
            v = self.vector(vec, n, names, (*path, "vector"), where, "vector")
            try:
                if kind == "force":
                    point = None
                    if "point" in ld:
                        point = self.vector(ld["point"], d, {k2: s for k2, s in names.items()
                                                             if k2 not in _state(model) and k2 != "t"},
                                            (*path, "point"), where, "point")
                    model.add_force(body, v, point, name=label)
                else:
                    if "point" in ld:
                        raise self.error((*path, "point"), where, "point", "a moment has no point of application")
                    model.add_moment(body, v if r > 1 else v[0], name=label)
            except ModelError as exc:
                raise self.error((*path, "body"), where, None, str(exc)) from None

    def read_actuators(self, model: Model, symbols) -> None:
        acts = self.data.get("actuator", [])
        if not isinstance(acts, list):
            raise self.error(("actuator",), "[[actuator]]", None, "use [[actuator]] tables (an array of tables)")
        for k, a in enumerate(acts, 1):
            path, where = ("actuator", k), f"[[actuator]] #{k}"
            a = self.table(a, path, where)
            self.check_keys(a, ("body", "name"), path, where)
            body = self.identifier(a, "body", path, where)
            name = self.identifier(a, "name", path, where)
            if name not in symbols:
                raise self.error((*path, "name"), where, "name",
                                 f"'{name}' is not declared in [parameters] (give its default torque or force)")
            try:
                model.add_actuator(body, name)
            except ModelError as exc:
                raise self.error(path, where, None, str(exc)) from None

    def read_inputs(self, model: Model, value) -> None:
        """``inputs = [...]`` of [model]: parameter names, in order (:meth:`Model.set_inputs`)."""
        path, where = ("model", "inputs"), "[model]"
        if not isinstance(value, list) or any(not isinstance(v, str) for v in value):
            raise self.error(path, where, "inputs", f"a list of parameter names, got {value!r}")
        try:
            model.set_inputs(value)
        except ModelError as exc:
            raise self.error(path, where, "inputs", str(exc).split("set_inputs: ", 1)[-1]) from None

    def read_prescribed(self, model: Model, names) -> None:
        items = self.data.get("prescribed", [])
        if not isinstance(items, list):
            raise self.error(("prescribed",), "[[prescribed]]", None, "use [[prescribed]] tables")
        for k, p in enumerate(items, 1):
            path, where = ("prescribed", k), f"[[prescribed]] #{k}"
            p = self.table(p, path, where)
            self.check_keys(p, ("coordinate", "angle", "rate", "initial"), path, where)
            coord = self.identifier(p, "coordinate", path, where)
            where = f"[[prescribed]] #{k} '{coord}'"
            if ("angle" in p) == ("rate" in p):
                raise self.error(path, where, None, "give exactly one of 'angle' or 'rate'")
            if "angle" in p and "initial" in p:
                raise self.error((*path, "initial"), where, "initial", "only with 'rate' (the angle gives q(0))")
            angle = self.expr(p["angle"], names, (*path, "angle"), where, "angle") if "angle" in p else None
            rate = self.expr(p["rate"], names, (*path, "rate"), where, "rate") if "rate" in p else None
            initial = self.expr(p.get("initial", 0), {n: s for n, s in names.items() if n != "t"},
                                (*path, "initial"), where, "initial")
            if coord in model.prescriptions or any(s.name == coord for s in model.prescriptions):
                raise self.error((*path, "coordinate"), where, "coordinate", "already prescribed")
            try:
                model.prescribe(coord, angle=angle, rate=rate, initial=initial)
            except ModelError as exc:
                raise self.error((*path, "coordinate"), where, "coordinate", str(exc)) from None

    def read_initial(self, model: Model) -> dict[str, float]:
        path, where = ("initial",), "[initial]"
        table = self.table(self.data.get("initial", {}), path, where)
        rot_entries = {s.name for b in model.bodies if b.R is not None for s in b.R}
        allowed = [s.name for s in model.free_coordinates if s.name not in rot_entries]
        allowed += [s.name for s in model.free_speeds]
        if model.dim == 3:
            for b in model.bodies:
                if isinstance(b.joint, (Free, Spherical)):
                    allowed += [f"roll{b.index}", f"pitch{b.index}", f"yaw{b.index}"]
        out = {}
        for n, v in table.items():
            if n not in allowed:
                raise self.error((*path, n), where, n, f"not a free coordinate, speed or angle of the model"
                                                       f"{_hint(n, allowed)}; known: {', '.join(allowed)}")
            out[n] = self.number(v, (*path, n), where, n)
        return out

    def read_simulation(self) -> dict[str, Any]:
        path, where = ("simulation",), "[simulation]"
        table = self.table(self.data.get("simulation", {}), path, where)
        self.check_keys(table, ("t_start", "t_end", "dt", "method"), path, where)
        out: dict[str, Any] = {}
        for key in ("t_start", "t_end", "dt"):
            if key in table:
                out[key] = self.number(table[key], (*path, key), where, key)
        if "dt" in out and out["dt"] <= 0:
            raise self.error((*path, "dt"), where, "dt", "must be positive")
        if "t_end" in out and out["t_end"] <= out.get("t_start", 0.0):
            raise self.error((*path, "t_end"), where, "t_end", "must be later than t_start")
        if "method" in table:
            from .simulation import METHODS

            m = self.string(table, "method", path, where)
            if m not in METHODS:
                raise self.error((*path, "method"), where, "method", f"{m!r}: choose one of {', '.join(METHODS)}")
            out["method"] = m
        return out


def _hint(name: str, choices) -> str:
    choices = list(choices)
    close = difflib.get_close_matches(name, choices, n=1) or [c for c in choices if c.startswith(name)][:1]
    return f" (did you mean '{close[0]}'?)" if close else ""


def _state(model: Model) -> set[str]:
    return {s.name for s in model.coordinates + model.speeds}


def _type_name(v) -> str:
    return {bool: "a boolean", int: "an integer", float: "a number", str: "a string", list: "a list",
            dict: "a table"}.get(type(v), type(v).__name__)


def _strip_body_prefix(message: str, name: str) -> str:
    prefix = f"body {name!r}: "
    return message[len(prefix):] if message.startswith(prefix) else message


# ------------------------------------------------------------------------------------ entry points


def parse_model_file(text: str, source: str = "<string>") -> ModelFile:
    """Read a model from TOML text (``source`` names it in error messages)."""
    return _Reader(parse_toml(text, source), text, source).read()


def load_model_file(path) -> ModelFile:
    """Read a model file (see the module docstring for the format)."""
    p = Path(path)
    return parse_model_file(read_text_file(p), p.name)
