// A trajectory exported from Python (mfm_sym.webview.export_trajectory): checked, then sampled in time.
// The file is read with JSON.parse only; nothing in it is run.

export const TRAJECTORY_FORMAT = "mfm_sym.webview.trajectory";

function numberList(data, key, n, width) {
  const a = data[key];
  if (!Array.isArray(a) || a.length !== n) throw new Error(`trajectory: '${key}' must be a list of ${n} entries`);
  for (let i = 0; i < n; i++) {
    const row = width ? a[i] : [a[i]];
    if (!Array.isArray(row) || row.length !== (width || 1)) {
      throw new Error(`trajectory: '${key}'[${i}] must have ${width || 1} numbers`);
    }
    for (const v of row) {
      if (typeof v !== "number" || !Number.isFinite(v)) throw new Error(`trajectory: '${key}'[${i}] has a value that is not a finite number`);
    }
  }
}

/** Check a parsed trajectory object; returns it, or throws an Error that says what is wrong and where. */
export function checkTrajectory(data, modelName, parameterNames) {
  if (!data || typeof data !== "object" || Array.isArray(data)) throw new Error("trajectory: not a JSON object");
  if (data.format !== TRAJECTORY_FORMAT) throw new Error(`trajectory: 'format' must be "${TRAJECTORY_FORMAT}"`);
  if (data.version !== 1) throw new Error(`trajectory: version ${data.version} is not supported (expected 1)`);
  if (data.model !== modelName) throw new Error(`trajectory: model "${data.model}", but this page shows "${modelName}"`);
  const n = Array.isArray(data.t) ? data.t.length : 0;
  if (n < 1) throw new Error("trajectory: 't' must be a non-empty list of times");
  numberList(data, "t", n, 0);
  for (let i = 1; i < n; i++) if (!(data.t[i] > data.t[i - 1])) throw new Error(`trajectory: times must increase ('t'[${i}])`);
  numberList(data, "x", n, 3);
  numberList(data, "R", n, 9);
  for (const k of ["roll", "pitch", "yaw", "phi", "xi"]) numberList(data, k, n, 0);
  const p = data.parameters;
  if (!p || typeof p !== "object") throw new Error("trajectory: 'parameters' must be an object");
  for (const name of parameterNames) {
    if (typeof p[name] !== "number" || !Number.isFinite(p[name])) throw new Error(`trajectory: parameter '${name}' is missing or not a number`);
  }
  for (const name of Object.keys(p)) {
    if (!parameterNames.includes(name)) throw new Error(`trajectory: unknown parameter '${name}'`);
  }
  return data;
}

/** Index k with t[k] <= t < t[k+1] (clamped), by bisection. */
function bracket(ts, t) {
  let lo = 0, hi = ts.length - 1;
  if (t <= ts[0]) return 0;
  if (t >= ts[hi]) return hi;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ts[mid] <= t) lo = mid; else hi = mid;
  }
  return lo;
}

const lerp = (a, b, s) => a + (b - a) * s;
const lerpAngle = (a, b, s) => {
  let d = b - a;
  while (d > Math.PI) d -= 2 * Math.PI;
  while (d < -Math.PI) d += 2 * Math.PI;
  return a + d * s;
};

/**
 * The trajectory at time t (linear interpolation between samples; exact at the samples).
 * Returns null past its end. R is re-orthonormalised for drawing only.
 */
export function sampleTrajectory(tr, t) {
  const ts = tr.t;
  if (t > ts[ts.length - 1] + 1e-9 || t < ts[0] - 1e-9) return null;
  const k = bracket(ts, t);
  const k1 = Math.min(k + 1, ts.length - 1);
  const s = k1 === k ? 0 : Math.min(1, Math.max(0, (t - ts[k]) / (ts[k1] - ts[k])));
  const x = [0, 1, 2].map((i) => lerp(tr.x[k][i], tr.x[k1][i], s));
  const R = tr.R[k].map((v, i) => lerp(v, tr.R[k1][i], s));
  return {
    t,
    x,
    R: orthonormalise(R),
    roll: lerpAngle(tr.roll[k], tr.roll[k1], s),
    pitch: lerp(tr.pitch[k], tr.pitch[k1], s),
    yaw: lerpAngle(tr.yaw[k], tr.yaw[k1], s),
    phi: lerp(tr.phi[k], tr.phi[k1], s),
    xi: lerp(tr.xi[k], tr.xi[k1], s),
  };
}

function orthonormalise(R) {
  // Gram-Schmidt on the columns (display only)
  const c = [0, 1, 2].map((j) => [R[j], R[3 + j], R[6 + j]]);
  const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  const norm = (a) => { const n = Math.sqrt(dot(a, a)) || 1; return a.map((v) => v / n); };
  const e1 = norm(c[0]);
  const e2 = norm(c[1].map((v, i) => v - dot(c[1], e1) * e1[i]));
  const e3 = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
  return [e1[0], e2[0], e3[0], e1[1], e2[1], e3[1], e1[2], e2[2], e3[2]];
}
