// The simulation as the page uses it, on top of the generated model script.
//
// The generated script (mfm_sym.codegen, JavaScript target) defines a global object with the
// model's equations of motion and its integrator: step(state, t, dt, p) advances [q, u] by one
// Runge-Kutta-Munthe-Kaas step, fourth order on SO(3) (the lie-rk4 of mfm_sym.simulation),
// massMatrix and forcing give M* and F* - N* q' (thesis Eq. 61), prescribed(t, p)
// gives the prescribed coordinates (crane angle phi and boom angle xi here), and
// rollPitchYaw(R) the angles of R = R3(yaw) R2(pitch) R1(roll). This file only assembles
// arguments, keeps time and reads results: no equation of motion is written here.

function pick(model, ...names) {
  for (const n of names) if (model[n] !== undefined) return model[n];
  return undefined;
}

/** The generated model's interface under one set of names (the generator's may vary in case). */
export function adaptModel(model, modelName) {
  if (!model || typeof model !== "object") {
    throw new Error(`the generated model script did not define its global object for ${modelName}`);
  }
  const api = {
    parameters: pick(model, "PARAMETERS", "parameters", "parameterNames"),
    coordinates: pick(model, "COORDINATES", "coordinates", "coordinateNames"),
    speeds: pick(model, "SPEEDS", "speeds", "speedNames"),
    prescribedNames: pick(model, "PRESCRIBED", "prescribedNames") || [],
    step: pick(model, "step"),
    massMatrix: pick(model, "massMatrix"),
    forcing: pick(model, "forcing"),
    prescribed: pick(model, "prescribed"),
    rollPitchYaw: pick(model, "rollPitchYaw", "roll_pitch_yaw"),
  };
  for (const [k, v] of Object.entries(api)) {
    if (v === undefined) throw new Error(`the generated model ${modelName} has no ${k}`);
  }
  for (const k of ["step", "massMatrix", "forcing", "prescribed", "rollPitchYaw"]) {
    if (typeof api[k] !== "function") throw new Error(`the generated model ${modelName}: ${k} is not a function`);
  }
  api.parameters = Array.from(api.parameters);
  api.coordinates = Array.from(api.coordinates);
  api.speeds = Array.from(api.speeds);
  api.prescribedNames = Array.from(api.prescribedNames);
  api.nq = api.coordinates.length;
  api.nu = api.speeds.length;
  api.index = (name) => {
    const i = api.coordinates.indexOf(name);
    if (i < 0) throw new Error(`the generated model ${modelName} has no coordinate ${name}`);
    return i;
  };
  return api;
}

/** Parameter vector in the generated PARAMETERS order from {name: value}; every name required. */
export function parameterVector(api, values) {
  return api.parameters.map((n) => {
    const v = values[n];
    if (typeof v !== "number" || !Number.isFinite(v)) throw new Error(`parameter ${n} = ${v} is not a finite number`);
    return v;
  });
}

/** At rest: x^(1) = 0, every rotation (R^(1), and R^(4/3) of a payload) I, all velocities zero. */
export function initialState(api) {
  const s = new Array(api.nq + api.nu).fill(0);
  api.coordinates.forEach((n, i) => { if (/^R\d+_(11|22|33)$/.test(n)) s[i] = 1; });
  return s;
}

export class Simulation {
  constructor(api, params, dt) {
    this.api = api;
    this.dt = dt;
    this.setParameters(params);
  }

  setParameters(params) {
    this.params = { ...params };
    this.p = parameterVector(this.api, this.params);
    this.reset();
  }

  reset() {
    this.k = 0; // steps taken; t = k dt exactly (the Python grid t_k = t0 + k dt)
    this.state = initialState(this.api);
  }

  get t() { return this.k * this.dt; }

  stepOnce() {
    const next = this.api.step(this.state, this.t, this.dt, this.p);
    for (let i = 0; i < next.length; i++) {
      if (!Number.isFinite(next[i])) {
        throw new Error(`the state became non-finite at t = ${(this.t + this.dt).toFixed(3)} s (${this.api.coordinates.concat(this.api.speeds)[i]}); try other parameters`);
      }
    }
    this.state = Array.from(next);
    this.k += 1;
    if (this.onStep) this.onStep(this);
  }

  /** Step until t reaches tTarget (at most maxSteps steps); returns the number of steps taken. */
  advanceTo(tTarget, maxSteps = 5000) {
    let n = 0;
    while ((this.k + 1) * this.dt <= tTarget + 1e-9 && n < maxSteps) {
      this.stepOnce();
      n++;
    }
    return n;
  }

  x() {
    const a = this.api;
    return [a.index("x1_1"), a.index("x1_2"), a.index("x1_3")].map((i) => this.state[i]);
  }

  R() {
    const i = this.api.index("R1_11");
    return this.state.slice(i, i + 9);
  }

  /** R^(4/3) of the payload relative to the boom (row-major), or null for a model without one. */
  payloadR() {
    const i = this.api.coordinates.indexOf("R4_11");
    return i < 0 ? null : this.state.slice(i, i + 9);
  }

  /** [roll, pitch, yaw] of R^(1), from the generated rollPitchYaw. */
  angles() {
    return Array.from(this.api.rollPitchYaw(this.R())).slice(0, 3);
  }

  /** {phi, xi}: the prescribed crane and boom angles at the current time. */
  joints() {
    const flat = Array.from(this.api.prescribed(this.t, this.p), (row) => Array.from(row)).flat();
    const out = {};
    this.api.prescribedNames.forEach((n, k) => { out[n] = flat[3 * k]; });
    return out;
  }
}

/** Run a fresh simulation for `seconds` with step `dt` (headless; nothing is drawn). */
export function simulateHeadless(api, params, seconds, dt) {
  if (!(dt > 0) || !(seconds >= 0)) throw new Error(`simulate: need seconds >= 0 and dt > 0, got ${seconds}, ${dt}`);
  const sim = new Simulation(api, params, dt);
  const n = Math.round(seconds / dt);
  if (Math.abs(n * dt - seconds) > 1e-9 * Math.max(1, seconds)) {
    throw new Error(`simulate: seconds (${seconds}) must be a whole number of steps dt (${dt})`);
  }
  const started = performance.now();
  for (let k = 0; k < n; k++) sim.stepOnce();
  const [roll, pitch, yaw] = sim.angles();
  return { t: sim.t, steps: n, roll, pitch, yaw, x: sim.x(), R: sim.R(), state: sim.state.slice(),
           wallMs: performance.now() - started };
}

/** The periods (s) at which the crane and boom load the ship (mfm_sym.thesis.beyond.excitation_periods). */
export function excitationPeriods(params) {
  const rate = Math.abs(params.phi_rate), w2 = 4 * Math.PI / params.T_boom;
  const period = (w) => (w > 0 ? 2 * Math.PI / w : Infinity);
  return { slewing: period(rate), luffing: params.T_boom, luffing_harmonic: params.T_boom / 2,
           harmonic_plus_slewing: period(w2 + rate), harmonic_minus_slewing: period(Math.abs(w2 - rate)) };
}
