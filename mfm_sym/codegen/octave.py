"""Octave/MATLAB target: one function per ``.m`` file, all named ``mfm_<model>_…``.

Put the folder on the path (``addpath``) and call, with column or row vectors:
``mfm_<model>_mass_matrix(t, q, p)``, ``_forcing(t, q, u, p)``, ``_qdot``, ``_prescribed(t, p)``,
``_rhs(t, y, p)`` (for ``ode45(@(t, y) mfm_<model>_rhs(t, y, p), …)``), ``_rk4_step`` and
``_so3_step(t, y, dt, p)``, ``_step(state, t, dt, p)``, ``_exp_so3(w, dt)``,
``_roll_pitch_yaw(R)``, ``_parameter_vector(struct)`` and ``_info()``. Results are column
vectors (the mass matrix NU×NU). Bad arguments raise ``error`` with an identifier
``mfm_<model>:…`` and a message naming the function and the argument. Indices in the
header are 1-based.
"""

from __future__ import annotations

from .header import comment_block, header_lines
from .naming import identifier
from .system import CodegenError, System
from .writer import StatementWriter

__all__ = ["generate_octave", "octave_prefix"]

_MAX_PREFIX = 40  # Octave names are at most 63 characters
_TEMPLATE_NAMES = {
    "t", "q", "u", "p", "y", "dt", "state", "M", "m", "f", "qd", "ydot", "y1", "w", "E", "R", "Rn", "rpy",
    "a", "c", "r", "k", "flag", "L", "names", "s", "ok", "v", "where", "what", "info", "rot", "qo", "x",
    "z", "a2", "h", "k1", "k2", "k3", "k4", "n", "pitch", "roll", "yaw", "values", "missing", "unknown",
}
_MFM_FUNCTIONS = ("info", "parameter_vector", "prescribed", "mass_matrix", "forcing", "qdot", "rhs",
                  "rk4_step", "so3_step", "step", "exp_so3", "roll_pitch_yaw", "check_vector")


def octave_prefix(system: System) -> str:
    """``mfm_<model>``: the prefix of every function (and file) name."""
    pre = "mfm_" + identifier(system.name)
    if len(pre) > _MAX_PREFIX:
        raise CodegenError(f"model {system.name!r}: the name is too long for Octave function names "
                           f"(at most {_MAX_PREFIX - 4} characters)")
    return pre


def _cell(names) -> str:
    return "{" + ", ".join("'" + n.replace("'", "''") + "'" for n in names) + "}"


class _Writer(StatementWriter):
    language, title, nan, pad, step = "octave", "Octave", "NaN", "  ", "  "
    otherwise, chain_end = "else", "end"

    def __init__(self, system: System, pre: str):
        reserved = _TEMPLATE_NAMES | {f"{pre}_{n}" for n in _MFM_FUNCTIONS}
        super().__init__(system, reserved, leading_letter=True, max_length=63)

    def read(self, name: str, array: str, i: int) -> str:
        return f"{name} = {array}({i + 1});"

    def constant(self, name: str, code: str) -> str:
        return f"{name} = {code};"

    assign = constant

    def branch(self, first: bool, condition: str) -> str:
        return f"{'if' if first else 'elseif'} {condition}"

    def column(self, exprs) -> str:
        items = [self.expr(e) for e in exprs]
        return "zeros(0, 1)" if not items else "[" + "; ".join(items) + "]"


def generate_octave(system: System) -> dict[str, str]:
    """``{"mfm_<model>_<function>.m": source}`` for every function."""
    s = system
    pre = octave_prefix(s)
    w = _Writer(s, pre)
    n, nq, ny = s.nu, s.nq, s.nq + s.nu
    functions = [
        f"M = {pre}_mass_matrix(t, q, p)           NU x NU, M*",
        f"f = {pre}_forcing(t, q, u, p)            M * du/dt = f",
        f"qd = {pre}_qdot(t, q, u, p)              dq/dt (dR/dt = R w~ row-major)",
        f"P = {pre}_prescribed(t, p)               one row [value, rate, acceleration] per prescribed coordinate",
        f"ydot = {pre}_rhs(t, y, p)                dy/dt, e.g. ode45(@(t, y) {pre}_rhs(t, y, p), ...)",
        f"y1 = {pre}_rk4_step(t, y, dt, p), {pre}_so3_step(t, y, dt, p)",
        f"state = {pre}_step(state, t, dt, p)     so3_step",
        f"E = {pre}_exp_so3(w, dt); rpy = {pre}_roll_pitch_yaw(R)   R = R3(yaw) R2(pitch) R1(roll)",
        f"p = {pre}_parameter_vector(struct('name', value, ...)); info = {pre}_info()",
        "p may also be a struct with one field per parameter.",
    ]
    head = header_lines(s, title=f"{pre}_*.m (Octave/MATLAB, one function per file)", language="octave",
                        index=lambda a, i: f"{a}({i + 1})", functions=functions)
    comment = comment_block(head, "% ")
    files: dict[str, str] = {}

    def add(fn: str, lines: list[str]) -> None:
        files[f"{pre}_{fn}.m"] = comment + "\n".join(lines).rstrip("\n") + "\n"

    check = f"{pre}_check_vector"
    names = {"q": "names.coordinates", "u": "names.speeds", "y": "[names.coordinates, names.speeds]"}

    def checks(fn: str, *args: str) -> list[str]:
        out = []
        if any(a in args for a in ("q", "u", "y")):
            out.append(f"  names = {pre}_info();")
        for a in args:
            if a == "t":
                out.append(f"  {check}(t, 1, 't', '{fn}', {{'t'}});")
            elif a == "dt":
                out.append(f"  {check}(dt, 1, 'dt', '{fn}', {{'dt'}});")
            elif a == "p":
                out += [f"  if isstruct(p)", f"    p = {pre}_parameter_vector(p);", "  end",
                        f"  p = {check}(p, {s.np}, 'p', '{fn}', {_cell(e.name for e in s.parameters)});"]
            else:
                size = {"q": nq, "u": n, "y": ny}[a]
                out.append(f"  {a} = {check}({a}, {size}, '{a}', '{fn}', {names[a]});")
        return out

    add("info", [
        f"function info = {pre}_info()",
        f"  % Names and sizes of the model {s.name!r}: q, u and p entries in order.",
        "  info = struct();",
        f"  info.model = '{s.name.replace(chr(39), chr(39) * 2)}';",
        f"  info.mfm_sym_version = '{s.version}';",
        f"  info.coordinates = {_cell(e.name for e in s.coordinates)};",
        f"  info.speeds = {_cell(e.name for e in s.speeds)};",
        f"  info.parameters = {_cell(e.name for e in s.parameters)};",
        f"  info.prescribed = {_cell(c.coordinate.name for c in s.prescribed)};",
        "  % [index in q of R(1,1), index in u of omega(1)] of each rotation matrix in q (1-based)",
        "  info.rotations = [" + "; ".join(f"{r.q_offset + 1}, {r.u_offset + 1}" for r in s.rotations) + "];",
        f"  info.nq = {nq};",
        f"  info.nu = {n};",
        f"  info.np = {s.np};",
        "end",
    ])
    add("check_vector", [
        f"function v = {pre}_check_vector(v, n, what, where, names)",
        "  % v as a real column of n numbers, or an error naming the function, the argument and its entries.",
        "  if ~(isnumeric(v) && isreal(v))",
        f"    error('{pre}:type', '{pre}_%s: %s must be real numbers (%s)', where, what, strjoin(names, ', '));",
        "  end",
        "  if numel(v) ~= n",
        f"    error('{pre}:size', '{pre}_%s: %s needs %d values (%s), got %d', where, what, n, strjoin(names, ', '), numel(v));",
        "  end",
        "  v = double(v(:));",
        "end",
    ])
    add("parameter_vector", [
        f"function p = {pre}_parameter_vector(values)",
        "  % p in the documented order from a struct with one field per parameter.",
        f"  names = {_cell(e.name for e in s.parameters)};",
        "  if ~isstruct(values)",
        f"    error('{pre}:type', '{pre}_parameter_vector: expects a struct with the fields %s', strjoin(names, ', '));",
        "  end",
        "  missing = names(~isfield(values, names));",
        "  if ~isempty(missing)",
        f"    error('{pre}:missing', '{pre}_parameter_vector: missing parameter values for %s', strjoin(missing, ', '));",
        "  end",
        "  unknown = setdiff(fieldnames(values)', names);",
        "  if ~isempty(unknown)",
        f"    error('{pre}:unknown', '{pre}_parameter_vector: unknown parameters %s; the model''s are %s', "
        "strjoin(unknown, ', '), strjoin(names, ', '));",
        "  end",
        f"  p = zeros({s.np}, 1);",
        f"  for k = 1:{s.np}",
        "    v = values.(names{k});",
        "    if ~(isnumeric(v) && isreal(v) && isscalar(v))",
        f"      error('{pre}:type', '{pre}_parameter_vector: parameter %s is not a real number', names{{k}});",
        "    end",
        "    p(k) = double(v);",
        "  end",
        "end",
    ])
    b = s.block("prescribed")
    outs = b.outputs["prescribed"]
    rows = "; ".join(", ".join(w.expr(e) for e in outs[3 * k: 3 * k + 3]) for k in range(len(s.prescribed)))
    add("prescribed", [
        f"function P = {pre}_prescribed(t, p)",
        "  % Rows [value, rate, acceleration] of the prescribed coordinates at time t.",
        *checks("prescribed", "t", "p"), *w.body(b),
        f"  P = [{rows}];" if s.prescribed else "  P = zeros(0, 3);",
        "end",
    ])
    b = s.block("mass")
    lines = [f"function M = {pre}_mass_matrix(t, q, p)", "  % M*(t, q, p) over the free essential velocities (thesis Eq. 61).",
             *checks("mass_matrix", "t", "q", "p"), *w.body(b), f"  M = zeros({n}, {n});"]
    for (i, j), e in zip(s.mass_lower, b.outputs["mass"]):
        lines.append(f"  M({i + 1}, {j + 1}) = {w.expr(e)};")
        if i != j:
            lines.append(f"  M({j + 1}, {i + 1}) = M({i + 1}, {j + 1});")
    add("mass_matrix", lines + ["end"])
    b = s.block("forcing")
    add("forcing", [f"function f = {pre}_forcing(t, q, u, p)", "  % forcing, with M* du/dt = forcing (Eq. 57, 61).",
                    *checks("forcing", "t", "q", "u", "p"), *w.body(b), f"  f = {w.column(b.outputs['forcing'])};", "end"])
    b = s.block("qdot")
    add("qdot", [f"function qd = {pre}_qdot(t, q, u, p)", "  % dq/dt: joint rates, velocities, dR/dt = R w~ row-major (Eq. 67).",
                 *checks("qdot", "t", "q", "u", "p"), *w.body(b), f"  qd = {w.column(b.outputs['qdot'])};", "end"])
    b = s.block("mass", "forcing", "qdot")
    speeds = _cell(e.name for e in s.speeds)
    add("rhs", [
        f"function ydot = {pre}_rhs(t, y, p)",
        "  % dy/dt for y = [q; u]; du/dt from a Cholesky factorisation of M*.",
        *checks("rhs", "t", "y", "p"),
        f"  [m, f, qd] = dynamics(t, y(1:{nq}), y({nq + 1}:{ny}), p);",
        f"  M = zeros({n}, {n});",
        "  k = 0;",
        f"  for r = 1:{n}",
        "    for c = 1:r",
        "      k = k + 1;",
        "      M(r, c) = m(k);",
        "      M(c, r) = m(k);",
        "    end",
        "  end",
        "  [L, flag] = chol(M, 'lower');",
        "  if flag ~= 0",
        f"    speeds = {speeds};",
        f"    error('{pre}:singular', ['{pre}_rhs: the mass matrix M* is not positive definite at t = %g ' ...",
        "           '(pivot for %s): an essential velocity that moves only massless bodies has no inertia; ' ...",
        "           'prescribe it, give the bodies mass, or check the parameter values'], t, speeds{flag});",
        "  end",
        "  ydot = [qd; L' \\ (L \\ f)];",
        "end",
        "",
        "function [m, f, qd] = dynamics(t, q, u, p)",
        "  % M* (lower triangle, row by row), forcing and dq/dt, sharing the common subexpressions.",
        *w.body(b),
        f"  m = {w.column(b.outputs['mass'])};",
        f"  f = {w.column(b.outputs['forcing'])};",
        f"  qd = {w.column(b.outputs['qdot'])};",
        "end",
    ])
    add("rk4_step", [
        f"function y1 = {pre}_rk4_step(t, y, dt, p)",
        "  % y(t + dt) by one classical fourth-order Runge-Kutta step.",
        *checks("rk4_step", "t", "y", "dt", "p"),
        "  h = 0.5 * dt;",
        f"  k1 = {pre}_rhs(t, y, p);",
        f"  k2 = {pre}_rhs(t + h, y + h * k1, p);",
        f"  k3 = {pre}_rhs(t + h, y + h * k2, p);",
        f"  k4 = {pre}_rhs(t + dt, y + dt * k3, p);",
        "  y1 = y + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);",
        "end",
    ])
    if s.rotations:
        so3 = [
            f"function y1 = {pre}_so3_step(t, y, dt, p)",
            "  % rk4_step, then each rotation matrix rebuilt as R exp(dt w~), w the mean of omega(t), omega(t+dt) (Eq. 68).",
            *checks("so3_step", "t", "y", "dt", "p"),
            f"  y1 = {pre}_rk4_step(t, y, dt, p);",
            "  rot = [" + "; ".join(f"{r.q_offset + 1}, {r.u_offset + 1}" for r in s.rotations) + "];",
            "  for r = 1:size(rot, 1)",
            "    qo = rot(r, 1) - 1;",
            f"    a = {nq} + rot(r, 2) - 1;",
            "    w = 0.5 * (y(a + 1:a + 3) + y1(a + 1:a + 3));",
            "    R = reshape(y(qo + 1:qo + 9), 3, 3)';",
            f"    Rn = R * {pre}_exp_so3(w, dt);",
            "    y1(qo + 1:qo + 9) = reshape(Rn', 9, 1);",
            "  end",
            "end",
        ]
    else:
        so3 = [f"function y1 = {pre}_so3_step(t, y, dt, p)", "  % No rotation matrix in q: the same as rk4_step.",
               f"  y1 = {pre}_rk4_step(t, y, dt, p);", "end"]
    add("so3_step", so3)
    add("step", [f"function state = {pre}_step(state, t, dt, p)", "  % The state [q; u] at t + dt (so3_step).",
                 f"  state = {pre}_so3_step(t, state, dt, p);", "end"])
    add("exp_so3", [
        f"function E = {pre}_exp_so3(w, dt)",
        "  % exp(dt w~) = I + (sin a/a) W + ((1 - cos a)/a^2) W^2, W = dt w~, a = |W| (Rodrigues, Eq. 69).",
        "  if nargin < 2",
        "    dt = 1;",
        "  end",
        f"  w = {check}(w, 3, 'w', 'exp_so3', {{'w1', 'w2', 'w3'}});",
        f"  {check}(dt, 1, 'dt', 'exp_so3', {{'dt'}});",
        "  x = dt * w(1); y = dt * w(2); z = dt * w(3);",
        "  a2 = x * x + y * y + z * z;",
        "  if a2 < 1e-8  % series near zero angle",
        "    s = 1 - a2 / 6 + a2 * a2 / 120;",
        "    c = 0.5 - a2 / 24 + a2 * a2 / 720;",
        "  else",
        "    a = sqrt(a2);",
        "    h = sin(0.5 * a) / a;",
        "    s = sin(a) / a;",
        "    c = 2 * h * h;  % (1 - cos a)/a^2 without cancellation",
        "  end",
        "  E = [1 - c * (y * y + z * z), c * x * y - s * z, c * x * z + s * y;",
        "       c * x * y + s * z, 1 - c * (x * x + z * z), c * y * z - s * x;",
        "       c * x * z - s * y, c * y * z + s * x, 1 - c * (x * x + y * y)];",
        "end",
    ])
    add("roll_pitch_yaw", [
        f"function rpy = {pre}_roll_pitch_yaw(R)",
        "  % [roll, pitch, yaw] with R = R3(yaw) R2(pitch) R1(roll), |pitch| <= pi/2; yaw = 0 at gimbal lock.",
        "  % R is 3x3, or 9 numbers row-major.",
        "  if isequal(size(R), [3, 3])",
        "    R = reshape(R', 9, 1);",
        "  end",
        f"  r = {check}(R, 9, 'R', 'roll_pitch_yaw', {{'R11', 'R12', 'R13', 'R21', 'R22', 'R23', 'R31', 'R32', 'R33'}});",
        "  c = hypot(r(8), r(9));",
        "  pitch = atan2(-r(7), c);",
        "  if c < 1e-12",
        "    rpy = [atan2(-r(7) * r(2), r(5)), pitch, 0];",
        "  else",
        "    rpy = [atan2(r(8), r(9)), pitch, atan2(r(4), r(1))];",
        "  end",
        "end",
    ])
    return files
