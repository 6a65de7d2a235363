"""JavaScript target: an ES module (``mfm_<model>.mjs``) and a plain browser script (``mfm_<model>.js``).

Both hold the same code. The module exports ``massMatrix``, ``forcing``, ``qdot``, ``prescribed``,
``rhs``, ``rk4Step``, ``so3Step``, ``lieStep``, ``step(state, t, dt, p)``, ``expSO3``, ``rollPitchYaw``,
``parameterVector`` and the name lists. ``step`` is ``lieStep``: the Runge–Kutta–Munthe-Kaas
scheme with the classical RK4 tableau, fourth order on SO(3) (the ``lie-rk4`` method of
:mod:`mfm_sym.simulation.integrators`, step for step); ``so3Step`` is the thesis's second-order
scheme (RK4, then R ← R exp(Δt ω̄~), Eq. 68–69). The script attaches the same names, frozen, to
``window.MFM_<model>`` (``globalThis`` outside a browser). Arrays may be plain or typed;
``p`` may also be an object ``{name: value}``. Results are plain arrays (the mass matrix an
array of rows). Errors are thrown as ``TypeError``/``RangeError`` naming the function and the
argument, or as an ``Error`` when M* is not positive definite.
"""

from __future__ import annotations

import json

from .header import STEPPERS, comment_block, header_lines
from .naming import identifier
from .system import CodegenError, System
from .writer import StatementWriter

__all__ = ["generate_javascript", "global_name"]

_TEMPLATE_NAMES = {
    "t", "q", "u", "p", "y", "dt", "state", "MODEL", "MFM_SYM_VERSION", "COORDINATES", "SPEEDS",
    "PARAMETERS", "PRESCRIBED", "ROTATIONS", "NQ", "NU", "NY", "NP", "massMatrix", "forcing", "qdot",
    "prescribed", "rhs", "rk4Step", "so3Step", "lieStep", "step", "expSO3", "rollPitchYaw", "parameterVector",
}
_PUBLIC = ["MODEL", "MFM_SYM_VERSION", "COORDINATES", "SPEEDS", "PARAMETERS", "PRESCRIBED", "ROTATIONS",
           "NQ", "NU", "NY", "NP", "parameterVector", "prescribed", "massMatrix", "forcing", "qdot", "rhs",
           "rk4Step", "so3Step", "lieStep", "step", "expSO3", "rollPitchYaw"]


def global_name(system: System) -> str:
    """``MFM_<model>``: the global the browser script defines."""
    return "MFM_" + identifier(system.name)


class _Writer(StatementWriter):
    language, title, nan, pad, step = "javascript", "JavaScript", "NaN", "  ", "  "
    otherwise, chain_end = "} else {", "}"

    def __init__(self, system: System):
        super().__init__(system, _TEMPLATE_NAMES)

    def read(self, name: str, array: str, i: int) -> str:
        return f"const {name} = {array}[{i}];"

    def constant(self, name: str, code: str) -> str:
        return f"const {name} = {code};"

    def assign(self, name: str, code: str) -> str:
        return f"{name} = {code};"

    def declare(self, name: str) -> str:
        return f"let {name};"

    def branch(self, first: bool, condition: str) -> str:
        return f"{'if' if first else '} else if'} ({condition}) {{"


def _code(s: System) -> list[str]:
    """The shared code: declarations at column 0, public ones marked by a leading ``@export ``."""
    w = _Writer(s)
    L = [
        f"@export const MODEL = {json.dumps(s.name)};",
        f"@export const MFM_SYM_VERSION = {json.dumps(s.version)};",
        f"@export const COORDINATES = Object.freeze({json.dumps([e.name for e in s.coordinates])});",
        f"@export const SPEEDS = Object.freeze({json.dumps([e.name for e in s.speeds])});",
        f"@export const PARAMETERS = Object.freeze({json.dumps([e.name for e in s.parameters])});",
        f"@export const PRESCRIBED = Object.freeze({json.dumps([c.coordinate.name for c in s.prescribed])});",
        "/** [first index in q of R (row-major), first index in u of omega] for each rotation matrix in q */",
        f"@export const ROTATIONS = Object.freeze({json.dumps([[r.q_offset, r.u_offset] for r in s.rotations])});",
        f"@export const NQ = {s.nq};",
        f"@export const NU = {s.nu};",
        f"@export const NY = {s.nq + s.nu};",
        f"@export const NP = {s.np};",
        "",
    ]
    L += _HELPERS.splitlines() + [""]
    b = s.block("prescribed")
    L += ["function _prescribed(t, p) {", *w.body(b), f"  return {w.array(b.outputs['prescribed'])};", "}", ""]
    b = s.block("mass")
    L += ["function _massPacked(t, q, p) {", *w.body(b), f"  return {w.array(b.outputs['mass'])};", "}", ""]
    b = s.block("forcing")
    L += ["function _forcing(t, q, u, p) {", *w.body(b), f"  return {w.array(b.outputs['forcing'])};", "}", ""]
    b = s.block("qdot")
    L += ["function _qdot(t, q, u, p) {", *w.body(b), f"  return {w.array(b.outputs['qdot'])};", "}", ""]
    b = s.block("mass", "forcing", "qdot")
    L += ["/** [M* lower triangle row by row, forcing, dq/dt], sharing the common subexpressions */",
          "function _dynamics(t, q, u, p) {", *w.body(b),
          f"  return [{w.array(b.outputs['mass'])},",
          f"    {w.array(b.outputs['forcing'])},",
          f"    {w.array(b.outputs['qdot'])}];", "}", ""]
    L += _CORE.splitlines()
    L += (_SO3 if s.rotations else _SO3_ALIAS).splitlines()
    L += _LIE.splitlines()
    return L


_JS_STEPPERS = (
    *STEPPERS[:-1],
    "rotation. lieStep is the Runge-Kutta-Munthe-Kaas step with the same tableau: each R is",
    "R(t) exp(phi~) with phi' = dexp^-1_phi(omega) integrated with the other entries, so R and",
    "omega advance together inside the stages: fourth order, R on SO(3) to round-off (the lie-rk4",
    "method of mfm_sym.simulation). step(state, t, dt, p) is lieStep (rk4_step when q holds no",
    "rotation matrix).",
)


def _js_header(lines: list[str]) -> list[str]:
    """The shared header with this target's steppers (step is lieStep here)."""
    k = lines.index(STEPPERS[0])
    if lines[k:k + len(STEPPERS)] != list(STEPPERS):
        raise CodegenError("the header's stepper paragraph changed; update _JS_STEPPERS")
    return lines[:k] + list(_JS_STEPPERS) + lines[k + len(STEPPERS):]


def generate_javascript(system: System) -> dict[str, str]:
    """``{"mfm_<model>.mjs": ES module, "mfm_<model>.js": browser script}``."""
    s = system
    base = "mfm_" + identifier(s.name)
    g = global_name(s)
    functions = [
        "massMatrix(t, q, p) -> NU arrays of NU numbers (rows of M*)",
        "forcing(t, q, u, p) -> NU numbers: massMatrix * du/dt = forcing",
        "qdot(t, q, u, p) -> NQ numbers: dq/dt (dR/dt = R w~ row-major)",
        "prescribed(t, p) -> one [value, rate, acceleration] per prescribed coordinate",
        "rhs(t, y, p) -> NY numbers: dy/dt",
        "rk4Step(t, y, dt, p), so3Step(t, y, dt, p), lieStep(t, y, dt, p) -> y(t + dt)",
        "step(state, t, dt, p) -> the state [q, u] at t + dt (a new array; lieStep, 4th order on SO(3))",
        "expSO3(w, dt = 1) -> 9 numbers row-major: exp(dt w~)",
        "rollPitchYaw(R) -> [roll, pitch, yaw], R = R3(yaw) R2(pitch) R1(roll), R as 9 numbers row-major or 3 rows",
        "parameterVector({name: value}) -> p in PARAMETERS order",
        "p may be an array in PARAMETERS order or an object {name: value}.",
    ]
    index = lambda a, i: f"{a}[{i}]"  # noqa: E731
    code = _code(s)
    mod_head = _js_header(header_lines(s, title=f"{base}.mjs (ES module)", language="javascript", index=index,
                                       functions=functions))
    mod = comment_block(mod_head, "// ") + '"use strict";\n\n'
    mod += "\n".join(line.replace("@export ", "export ", 1) if line.startswith("@export ") else line
                     for line in code).rstrip("\n") + "\n"
    for name in _PUBLIC:
        mod = mod.replace(f"\nfunction {name}(", f"\nexport function {name}(")
    scr_head = _js_header(header_lines(s, title=f"{base}.js (browser script: defines window.{g})",
                                       language="javascript", index=index, functions=functions))
    body = ["  " + line if line else "" for line in (ln.replace("@export ", "", 1) for ln in code)]
    scr = comment_block(scr_head, "// ")
    scr += "(function (root) {\n  \"use strict\";\n\n" + "\n".join(body).rstrip("\n") + "\n\n"
    scr += f"  root.{g} = Object.freeze({{\n" + "".join(f"    {n},\n" for n in _PUBLIC) + "  });\n"
    scr += '})(typeof window !== "undefined" ? window : globalThis);\n'
    return {f"{base}.mjs": mod, f"{base}.js": scr}


_HELPERS = r'''function _fail(kind, where, message) {
  throw new kind(`${MODEL} ${where}: ${message}`);
}

function _number(v, what, where) {
  if (typeof v !== "number") _fail(TypeError, where, `${what} = ${String(v)} is not a number`);
  return v;
}

function _vector(v, n, what, where, names) {
  if (v === null || typeof v !== "object" || typeof v.length !== "number") {
    _fail(TypeError, where, `${what} must be an array of ${n} numbers (${names.join(", ")})`);
  }
  if (v.length !== n) _fail(RangeError, where, `${what} needs ${n} values (${names.join(", ")}), got ${v.length}`);
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    const x = v[i];
    if (typeof x !== "number") _fail(TypeError, where, `${what}[${i}] (${names[i]}) = ${String(x)} is not a number`);
    out[i] = x;
  }
  return out;
}

function parameterVector(values) {
  if (values === null || typeof values !== "object") _fail(TypeError, "parameterVector", "expects an object {name: value}");
  const missing = PARAMETERS.filter((n) => !Object.prototype.hasOwnProperty.call(values, n));
  if (missing.length) _fail(RangeError, "parameterVector", `missing parameter values for ${missing.join(", ")}`);
  const unknown = Object.keys(values).filter((n) => !PARAMETERS.includes(n)).sort();
  if (unknown.length) {
    _fail(RangeError, "parameterVector", `unknown parameters ${unknown.join(", ")}; the model's are ${PARAMETERS.join(", ")}`);
  }
  return PARAMETERS.map((n) => _number(values[n], `parameter ${n}`, "parameterVector"));
}

function _params(p, where) {
  if (p !== null && typeof p === "object" && typeof p.length !== "number") return parameterVector(p);
  return _vector(p, NP, "p", where, PARAMETERS);
}

const _Y_NAMES = COORDINATES.concat(SPEEDS);
'''

_CORE = r'''/** du/dt from M* du/dt = f by a Cholesky factorisation of the packed lower triangle m. */
function _solve(t, m, f) {
  const L = m.slice();
  for (let j = 0; j < NU; j++) {
    const jj = (j * (j + 1)) / 2;
    let d = L[jj + j];
    for (let k = 0; k < j; k++) d -= L[jj + k] * L[jj + k];
    if (!(d > 0)) {
      throw new Error(`${MODEL}: the mass matrix M* is not positive definite at t = ${t} (pivot ${d} for ` +
        `${SPEEDS[j]}): an essential velocity that moves only massless bodies has no inertia; prescribe it, ` +
        "give the bodies mass, or check the parameter values");
    }
    d = Math.sqrt(d);
    L[jj + j] = d;
    for (let i = j + 1; i < NU; i++) {
      const ii = (i * (i + 1)) / 2;
      let s = L[ii + j];
      for (let k = 0; k < j; k++) s -= L[ii + k] * L[jj + k];
      L[ii + j] = s / d;
    }
  }
  const z = f.slice();
  for (let i = 0; i < NU; i++) {
    const ii = (i * (i + 1)) / 2;
    let s = z[i];
    for (let k = 0; k < i; k++) s -= L[ii + k] * z[k];
    z[i] = s / L[ii + i];
  }
  for (let i = NU - 1; i >= 0; i--) {
    let s = z[i];
    for (let k = i + 1; k < NU; k++) s -= L[(k * (k + 1)) / 2 + i] * z[k];
    z[i] = s / L[(i * (i + 1)) / 2 + i];
  }
  return z;
}

function _rhs(t, y, p) {
  const r = _dynamics(t, y.slice(0, NQ), y.slice(NQ), p);
  return r[2].concat(_solve(t, r[0], r[1]));
}

function _rk4(t, y, dt, p) {
  const h = 0.5 * dt, n = y.length;
  const s = new Array(n);
  const k1 = _rhs(t, y, p);
  for (let i = 0; i < n; i++) s[i] = y[i] + h * k1[i];
  const k2 = _rhs(t + h, s, p);
  for (let i = 0; i < n; i++) s[i] = y[i] + h * k2[i];
  const k3 = _rhs(t + h, s, p);
  for (let i = 0; i < n; i++) s[i] = y[i] + dt * k3[i];
  const k4 = _rhs(t + dt, s, p);
  const c = dt / 6, out = new Array(n);
  for (let i = 0; i < n; i++) out[i] = y[i] + c * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return out;
}

/** Rows [value, rate, acceleration] of the prescribed coordinates PRESCRIBED at time t. */
function prescribed(t, p) {
  t = _number(t, "t", "prescribed");
  const v = _prescribed(t, _params(p, "prescribed"));
  const out = [];
  for (let k = 0; k < PRESCRIBED.length; k++) out.push([v[3 * k], v[3 * k + 1], v[3 * k + 2]]);
  return out;
}

/** M*(t, q, p) over the free essential velocities SPEEDS (thesis Eq. 61), as NU rows. */
function massMatrix(t, q, p) {
  t = _number(t, "t", "massMatrix");
  const m = _massPacked(t, _vector(q, NQ, "q", "massMatrix", COORDINATES), _params(p, "massMatrix"));
  const M = [];
  for (let i = 0; i < NU; i++) M.push(new Array(NU));
  let k = 0;
  for (let i = 0; i < NU; i++) {
    for (let j = 0; j <= i; j++) {
      M[i][j] = m[k];
      M[j][i] = m[k];
      k++;
    }
  }
  return M;
}

/** forcing(t, q, u, p): massMatrix(t, q, p) * du/dt = forcing (Eq. 57, 61). */
function forcing(t, q, u, p) {
  t = _number(t, "t", "forcing");
  return _forcing(t, _vector(q, NQ, "q", "forcing", COORDINATES), _vector(u, NU, "u", "forcing", SPEEDS),
    _params(p, "forcing"));
}

/** dq/dt: joint rates, velocities, and dR/dt = R w~ row-major (Eq. 67). */
function qdot(t, q, u, p) {
  t = _number(t, "t", "qdot");
  return _qdot(t, _vector(q, NQ, "q", "qdot", COORDINATES), _vector(u, NU, "u", "qdot", SPEEDS), _params(p, "qdot"));
}

/** dy/dt for y = [q, u]. */
function rhs(t, y, p) {
  t = _number(t, "t", "rhs");
  return _rhs(t, _vector(y, NY, "y", "rhs", _Y_NAMES), _params(p, "rhs"));
}

/** y(t + dt) by one classical fourth-order Runge-Kutta step. */
function rk4Step(t, y, dt, p) {
  t = _number(t, "t", "rk4Step");
  dt = _number(dt, "dt", "rk4Step");
  return _rk4(t, _vector(y, NY, "y", "rk4Step", _Y_NAMES), dt, _params(p, "rk4Step"));
}

/** y(t + dt) by rk4Step, each rotation matrix rebuilt as R exp(dt w~), w the mean of omega(t) and omega(t+dt) (Eq. 68). */
function so3Step(t, y, dt, p) {
  t = _number(t, "t", "so3Step");
  dt = _number(dt, "dt", "so3Step");
  return _so3(t, _vector(y, NY, "y", "so3Step", _Y_NAMES), dt, _params(p, "so3Step"));
}

/** y(t + dt) by one Runge-Kutta-Munthe-Kaas step (classical RK4 tableau): fourth order, R stays on SO(3). */
function lieStep(t, y, dt, p) {
  t = _number(t, "t", "lieStep");
  dt = _number(dt, "dt", "lieStep");
  return _lie(t, _vector(y, NY, "y", "lieStep", _Y_NAMES), dt, _params(p, "lieStep"));
}

/** The state [q, u] at t + dt (lieStep); returns a new array. */
function step(state, t, dt, p) {
  t = _number(t, "t", "step");
  dt = _number(dt, "dt", "step");
  return _lie(t, _vector(state, NY, "state", "step", _Y_NAMES), dt, _params(p, "step"));
}
'''

_SO3 = r'''
function _so3(t, y, dt, p) {
  const out = _rk4(t, y, dt, p);
  for (const [qo, uo] of ROTATIONS) {
    const a = NQ + uo;
    const e = _expSO3(0.5 * (y[a] + out[a]), 0.5 * (y[a + 1] + out[a + 1]), 0.5 * (y[a + 2] + out[a + 2]), dt);
    const r = y.slice(qo, qo + 9);
    for (let i = 0; i < 3; i++) {
      for (let k = 0; k < 3; k++) {
        out[qo + 3 * i + k] = r[3 * i] * e[k] + r[3 * i + 1] * e[3 + k] + r[3 * i + 2] * e[6 + k];
      }
    }
  }
  return out;
}

/** dexp^-1 for a body rate: phi' = w + phi x w / 2 + c phi x (phi x w), c = (1 - (a/2) cot(a/2))/a^2, a = |phi|. */
function _dexpInv(f, w) {
  const a2 = f[0] * f[0] + f[1] * f[1] + f[2] * f[2];
  let c;
  if (a2 < 1e-6) {
    c = 1 / 12 + a2 / 720 + (a2 * a2) / 30240;
  } else {
    const a = Math.sqrt(a2);
    c = (1 - (0.5 * a) / Math.tan(0.5 * a)) / a2;
  }
  const v = [f[1] * w[2] - f[2] * w[1], f[2] * w[0] - f[0] * w[2], f[0] * w[1] - f[1] * w[0]];
  const u = [f[1] * v[2] - f[2] * v[1], f[2] * v[0] - f[0] * v[2], f[0] * v[1] - f[1] * v[0]];
  return [w[0] + 0.5 * v[0] + c * u[0], w[1] + 0.5 * v[1] + c * u[1], w[2] + 0.5 * v[2] + c * u[2]];
}

/** The rotations of y0 turned by exp(phi~) (R = R0 exp(phi~)), written into y. */
function _turn(y, y0, phis) {
  ROTATIONS.forEach(([qo], b) => {
    const e = _expSO3(phis[b][0], phis[b][1], phis[b][2], 1);
    for (let i = 0; i < 3; i++) {
      const r0 = y0[qo + 3 * i], r1 = y0[qo + 3 * i + 1], r2 = y0[qo + 3 * i + 2];
      for (let k = 0; k < 3; k++) y[qo + 3 * i + k] = r0 * e[k] + r1 * e[3 + k] + r2 * e[6 + k];
    }
  });
}

const _ROTATION_ENTRY = (() => {
  const m = new Array(NY).fill(false);
  for (const [qo] of ROTATIONS) for (let i = 0; i < 9; i++) m[qo + i] = true;
  return m;
})();

/** Runge-Kutta-Munthe-Kaas (RK4 tableau) on SO(3)^n x R^m, as the lie-rk4 method of mfm_sym.simulation:
 * each R = R(t) exp(phi~) with phi' = dexp^-1_phi(omega); every other entry of y by classical RK4. */
function _lie(t, y, dt, p) {
  const n = y.length, h = 0.5 * dt;
  const omegas = (s) => ROTATIONS.map(([, uo]) => [s[NQ + uo], s[NQ + uo + 1], s[NQ + uo + 2]]);
  const stage = (F, c, phis) => {
    const s = new Array(n);
    for (let i = 0; i < n; i++) s[i] = _ROTATION_ENTRY[i] ? 0 : y[i] + c * F[i];
    _turn(s, y, phis);
    return s;
  };
  const scale = (K, c) => K.map((k) => [c * k[0], c * k[1], c * k[2]]);
  const F1 = _rhs(t, y, p);
  const K1 = omegas(y);
  const p2 = scale(K1, h);
  const y2 = stage(F1, h, p2);
  const F2 = _rhs(t + h, y2, p);
  const K2 = omegas(y2).map((w, b) => _dexpInv(p2[b], w));
  const p3 = scale(K2, h);
  const y3 = stage(F2, h, p3);
  const F3 = _rhs(t + h, y3, p);
  const K3 = omegas(y3).map((w, b) => _dexpInv(p3[b], w));
  const p4 = scale(K3, dt);
  const y4 = stage(F3, dt, p4);
  const F4 = _rhs(t + dt, y4, p);
  const K4 = omegas(y4).map((w, b) => _dexpInv(p4[b], w));
  const c = dt / 6, out = new Array(n);
  for (let i = 0; i < n; i++) {
    out[i] = _ROTATION_ENTRY[i] ? 0 : y[i] + c * (F1[i] + 2 * F2[i] + 2 * F3[i] + F4[i]);
  }
  const phis = K1.map((k1, b) => [0, 1, 2].map((j) => c * (k1[j] + 2 * K2[b][j] + 2 * K3[b][j] + K4[b][j])));
  _turn(out, y, phis);
  return out;
}
'''

_SO3_ALIAS = r'''
function _so3(t, y, dt, p) {
  return _rk4(t, y, dt, p); // no rotation matrix in q
}

function _lie(t, y, dt, p) {
  return _rk4(t, y, dt, p); // no rotation matrix in q: RKMK4 is classical RK4
}
'''

_LIE = r'''
/** exp(dt w~) row-major: I + (sin a/a) W + ((1 - cos a)/a^2) W^2, W = dt w~, a = |W| (Eq. 69). */
function _expSO3(w1, w2, w3, dt) {
  const x = dt * w1, y = dt * w2, z = dt * w3;
  const a2 = x * x + y * y + z * z;
  let s, c;
  if (a2 < 1e-8) { // series near zero angle
    s = 1 - a2 / 6 + (a2 * a2) / 120;
    c = 0.5 - a2 / 24 + (a2 * a2) / 720;
  } else {
    const a = Math.sqrt(a2), h = Math.sin(0.5 * a) / a;
    s = Math.sin(a) / a;
    c = 2 * h * h; // (1 - cos a)/a^2 without cancellation
  }
  return [1 - c * (y * y + z * z), c * x * y - s * z, c * x * z + s * y,
    c * x * y + s * z, 1 - c * (x * x + z * z), c * y * z - s * x,
    c * x * z - s * y, c * y * z + s * x, 1 - c * (x * x + y * y)];
}

/** exp(dt w~) as 9 numbers row-major (Rodrigues' formula, thesis Eq. 69, series near zero angle). */
function expSO3(w, dt = 1) {
  const v = _vector(w, 3, "w", "expSO3", ["w1", "w2", "w3"]);
  return _expSO3(v[0], v[1], v[2], _number(dt, "dt", "expSO3"));
}

/** [roll, pitch, yaw] with R = R3(yaw) R2(pitch) R1(roll), |pitch| <= pi/2; yaw = 0 at gimbal lock. */
function rollPitchYaw(R) {
  let r = R;
  if (R !== null && typeof R === "object" && R.length === 3 && typeof R[0] === "object") {
    r = [].concat(Array.from(R[0]), Array.from(R[1]), Array.from(R[2]));
  }
  r = _vector(r, 9, "R", "rollPitchYaw", ["R11", "R12", "R13", "R21", "R22", "R23", "R31", "R32", "R33"]);
  const c = Math.hypot(r[7], r[8]);
  const pitch = Math.atan2(-r[6], c);
  if (c < 1e-12) return [Math.atan2(-r[6] * r[1], r[4]), pitch, 0];
  return [Math.atan2(r[7], r[8]), pitch, Math.atan2(r[3], r[0])];
}
'''
