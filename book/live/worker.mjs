// The Web Worker of the book's live cells: Pyodide with sympy, mpmath and mfm_sym, all served by
// the book itself (see manifest.json, written by book/build.py). The page (live.js) sends
//   {id, kind: "run", source}   run an edited model cell (runner.run_cell)
//   {id, kind: "simulate", source}  generate the JavaScript of the last derived model and run it here
//                                   (with the body poses of the recorded states, for the 3D view)
// and receives {kind: "status", text} while loading, {kind: "ready", phases} once Python is up
// ({kind: "snapshot", stored} when a first visit's snapshot is stored), {id, kind: "progress", event} while a cell runs
// (its head, then each derivation step as soon as Python has computed it), then
// {id, kind: "result", result} or {id, kind: "failure", message}. A runaway cell is stopped by the page, which terminates this
// worker and starts a new one, so nothing here needs to watch the clock.
//
// Starting Python. On a first visit the interpreter starts, the wheels are unpacked (live_site.py)
// with the bytecode the build compiled (bytecode.zip),
// sympy, mpmath and mfm_sym are imported, and a memory snapshot of the interpreter
// (pyodide.makeMemorySnapshot) is stored in the browser's Cache Storage under this build's version; a
// later visit restores that snapshot instead of starting and importing again, and writes the wheel
// files back, from which a module imported later comes (live_site.restored). A snapshot of another
// build is deleted; one that cannot be restored (another Pyodide, a damaged entry) is dropped, Python
// starts as on a first visit and a new snapshot is stored.
import { loadPyodide } from "./pyodide/pyodide.mjs";
import createPyodideModule from "./pyodide/pyodide.asm.mjs";

const base = new URL(".", import.meta.url);
const status = (text) => postMessage({ kind: "status", text });
const HOME = "/home/pyodide";
//: the Cache Storage cache of the memory snapshots (one entry: this build's)
const SNAPSHOTS = "mfm-python-snapshot";

const phases = {};   // seconds of each part of the start, and how it started (snapshot), reported with "ready"

async function start() {
  let mark = performance.now();
  const phase = (name) => { const now = performance.now(); phases[name] = (now - mark) / 1000; mark = now; };
  status("loading Python (Pyodide)…");
  const manifest = await (await fetch(new URL("manifest.json", base))).json();
  // the files Python needs, fetched while the interpreter starts
  const files = Promise.all([
    ...manifest.wheels.map(async (name) => [`${HOME}/wheels/${name}`, await bytesOf("wheels/" + name)]),
    bytesOf("runner.py").then((bytes) => [`${HOME}/live/mfm_live_runner.py`, bytes]),
    bytesOf("live_site.py").then((bytes) => [`${HOME}/live/mfm_live_site.py`, bytes]),
    ...(manifest.display ? [bytesOf(manifest.display).then((bytes) => [`${HOME}/live/display.json`, bytes])] : []),
    ...(manifest.bytecode ? [bytesOf(manifest.bytecode).then((bytes) => [`${HOME}/bytecode.zip`, bytes])] : []),
  ]);
  files.catch(() => undefined);     // awaited below; a failure is reported there
  const key = manifest.version ? new URL(`snapshot/${manifest.version}.bin`, base).href : null;
  phase("manifest");
  const stored = await storedSnapshot(key);
  phase("snapshotRead");
  let py = null;
  if (stored) {
    try {
      py = await fromSnapshot(stored);
      phase("restore");
      writeFiles(py, await files);
      phase("files");
      py.runPython("mfm_live_site.restored(); R.ready()");        // the runner and sympy answer: the snapshot is usable
      phase("check");
      phases.snapshot = "used";
    } catch (e) {
      py = null;
      phases.snapshot = "rebuilt";      // another Pyodide or a damaged entry: start anew, store a new one
      phases.snapshotError = messageOf(e);
      await dropSnapshot(key);
      phase("restoreFailed");
    }
  }
  if (!py) {
    const snapshot = Boolean(key) && typeof caches === "object";
    py = await loadPyodide({ indexURL: new URL("pyodide/", base).href, stdout: () => {}, stderr: () => {},
      _makeSnapshot: snapshot });
    phase("python");
    status("loading sympy, mpmath and mfm_sym…");
    writeFiles(py, await files);
    py.runPython(`
import sys
sys.path.insert(0, "${HOME}/live")
import mfm_live_site
mfm_live_site.install([${manifest.wheels.map((w) => JSON.stringify(`${HOME}/wheels/${w}`)).join(", ")}],
                      ${manifest.bytecode ? JSON.stringify(`${HOME}/bytecode.zip`) : "None"})`);
    phase("wheels");
    py.runPython(`
import json, mfm_live_runner as R
R.start("${HOME}/live/display.json")`);
    phase("imports");
    phases.snapshot = phases.snapshot || "none";
    if (snapshot) {
      // taken now, before any cell runs (nothing of a page's request in it); stored while the page works
      try {
        const bytes = py.makeMemorySnapshot();
        phases.snapshot = phases.snapshot === "rebuilt" ? "rebuilt" : "made";
        storeSnapshot(key, bytes).then(() => postMessage({ kind: "snapshot", stored: true }),
          (e) => postMessage({ kind: "snapshot", stored: false, message: messageOf(e) }));
      } catch (e) {
        phases.snapshotError = messageOf(e);   // only a speed-up
      }
      phase("snapshotting");
    }
  }
  return py;
}

async function bytesOf(name) {
  const response = await fetch(new URL(name, base));
  if (!response.ok) throw new Error(`${name}: HTTP ${response.status}`);
  return new Uint8Array(await response.arrayBuffer());
}

function writeFiles(py, files) {
  for (const [path, bytes] of files) {
    py.FS.mkdirTree(path.slice(0, path.lastIndexOf("/")));
    py.FS.writeFile(path, bytes);
  }
}

/** This build's stored snapshot (bytes) or null; other builds' snapshots are deleted. */
async function storedSnapshot(key) {
  if (!key || typeof caches !== "object") return null;
  try {
    const cache = await caches.open(SNAPSHOTS);
    for (const request of await cache.keys()) if (request.url !== key) await cache.delete(request);
    const hit = await cache.match(key);
    return hit ? new Uint8Array(await hit.arrayBuffer()) : null;
  } catch (e) {
    return null;                        // no Cache Storage here (a private window): start as usual
  }
}

async function storeSnapshot(key, bytes) {
  const cache = await caches.open(SNAPSHOTS);
  await cache.put(key, new Response(bytes, { headers: { "content-type": "application/octet-stream" } }));
}

async function dropSnapshot(key) {
  try {
    await (await caches.open(SNAPSHOTS)).delete(key);
  } catch (e) {
    // nothing stored
  }
}

/** Pyodide restored from a snapshot. The interpreter's memory is larger than a new one's, so it is grown
 *  to the snapshot's size before Pyodide copies the snapshot into it. */
async function fromSnapshot(snapshot) {
  const header = new Uint32Array(snapshot.buffer, snapshot.byteOffset, 4);
  const heap = snapshot.byteLength - header[1];
  const create = async (settings) => {
    const module = await createPyodideModule(settings);
    if (module.HEAP8.length < heap) module.growMemory(heap);
    return module;
  };
  return loadPyodide({ indexURL: new URL("pyodide/", base).href, stdout: () => {}, stderr: () => {},
    _loadSnapshot: snapshot, createPyodideModule: create });
}

const ready = start();
ready.then(() => postMessage({ kind: "ready", phases }),
  (e) => postMessage({ kind: "broken", message: messageOf(e) }));

function callPython(py, expression, args, progress) {
  py.globals.set("LIVE_ARGS", py.toPy(args));
  py.globals.set("LIVE_PROGRESS", progress || null);
  try {
    return JSON.parse(py.runPython(`json.dumps(${expression})`));
  } finally {
    py.globals.delete("LIVE_ARGS");
    py.globals.delete("LIVE_PROGRESS");
  }
}

/** Run the generated script of the model and integrate it: the same code as the 3D view. */
function simulate(setup) {
  delete self[setup.global];
  (0, eval)(setup.script);
  const mfm = self[setup.global];
  const q0 = setup.q0 || Array.from({ length: mfm.NQ }, () => 0.5);
  if (!setup.q0) {
    for (const [iq] of mfm.ROTATIONS) for (let k = 0; k < 9; k++) q0[iq + k] = k % 4 === 0 ? 1 : 0;
  }
  const u0 = setup.u0 || Array.from({ length: mfm.NU }, () => 0.5);
  if (q0.length !== mfm.NQ || u0.length !== mfm.NU) {
    throw new RangeError(`simulation: q0 needs ${mfm.NQ} values (${mfm.COORDINATES.join(", ")}) and u0 ` +
      `${mfm.NU} (${mfm.SPEEDS.join(", ")})`);
  }
  const p = mfm.parameterVector(setup.parameters);
  const n = Math.round(setup.t_end / setup.dt);
  if (!(n > 0) || n > 200000) throw new RangeError(`simulation: t_end/dt = ${n} steps; choose 1 to 200000`);
  const every = Math.max(1, Math.floor(n / 400));
  const inRotation = new Set();
  for (const [iq] of mfm.ROTATIONS) for (let k = 0; k < 9; k++) inRotation.add(iq + k);
  const scalar = mfm.COORDINATES.map((name, i) => [name, i]).filter(([, i]) => !inRotation.has(i));
  const names = scalar.map(([name]) => name);
  mfm.ROTATIONS.forEach(([iq], r) => names.push(`roll(R${r + 1})`, `pitch(R${r + 1})`, `yaw(R${r + 1})`));
  const series = names.map(() => []);
  const times = [];
  const states = [];      // the recorded configurations q, for the body poses of the 3D view
  const record = (t, y) => {
    times.push(t);
    states.push(y.slice(0, mfm.NQ));
    let k = 0;
    for (const [, i] of scalar) series[k++].push(y[i]);
    for (const [iq] of mfm.ROTATIONS) for (const a of mfm.rollPitchYaw(y.slice(iq, iq + 9))) series[k++].push(a);
  };
  let y = q0.concat(u0);
  const y0 = y.slice();
  record(0, y);
  for (let s = 1; s <= n; s++) {
    y = mfm.step(y, (s - 1) * setup.dt, setup.dt, p);
    if (!y.every(Number.isFinite)) throw new RangeError(`simulation diverged at t = ${(s * setup.dt).toPrecision(4)}`);
    if (s % every === 0 || s === n) record(s * setup.dt, y);
  }
  return { model: mfm.MODEL, y0, y: y, t_end: n * setup.dt, dt: setup.dt, steps: n, parameters: setup.parameters,
    times, names, series, states };
}

onmessage = async (event) => {
  const { id, kind, source } = event.data;
  try {
    const py = await ready;
    let result;
    if (kind === "run") {
      const started = performance.now();
      const progress = (text) => postMessage({ id, kind: "progress", event: JSON.parse(text) });
      result = callPython(py, "R.run_cell(LIVE_ARGS, LIVE_PROGRESS)", source, progress);
      result.ms = performance.now() - started;
    } else if (kind === "simulate") {
      const setup = callPython(py, "R.simulation_setup(LIVE_ARGS)", source);
      const started = performance.now();
      result = simulate(setup);
      result.ms = performance.now() - started;
      result.scene = setup.scene;
      if (!setup.scene.error) {
        try {
          result.poses = callPython(py, "R.body_poses(LIVE_ARGS)", { times: result.times, q: result.states });
        } catch (e) {
          result.scene = { error: messageOf(e) };
        }
      }
      delete result.states;
    } else {
      throw new Error(`unknown request ${kind}`);
    }
    postMessage({ id, kind: "result", result });
  } catch (e) {
    postMessage({ id, kind: "failure", message: messageOf(e) });
  }
};

/** A JavaScript error's message, or the last line of a Python traceback (the exception itself). */
function messageOf(e) {
  const text = String((e && e.message) || e).trim();
  return e && e.type ? text.split("\n").pop() : text;
}
