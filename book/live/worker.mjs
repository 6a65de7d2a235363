// The Web Worker of the book's live cells: Pyodide with sympy, mpmath and mfm_sym, all served by
// the book itself (see manifest.json, written by book/build.py). The page (live.js) sends
//   {id, kind: "run", source}   run an edited model cell (runner.run_cell)
//   {id, kind: "simulate", source}  generate the JavaScript of the last derived model and run it here
//                                   (with the body poses of the recorded states, for the 3D view)
// and receives {kind: "status", text} while loading, {id, kind: "progress", event} while a cell runs
// (its head, then each derivation step as soon as Python has computed it), then
// {id, kind: "result", result} or {id, kind: "failure", message}. A runaway cell is stopped by the page, which terminates this
// worker and starts a new one, so nothing here needs to watch the clock.
import { loadPyodide } from "./pyodide/pyodide.mjs";

const base = new URL(".", import.meta.url);
const status = (text) => postMessage({ kind: "status", text });

const phases = {};   // seconds of each part of the start, reported with "ready"

async function start() {
  let mark = performance.now();
  const phase = (name) => { const now = performance.now(); phases[name] = (now - mark) / 1000; mark = now; };
  status("loading Python (Pyodide)…");
  const manifest = await (await fetch(new URL("manifest.json", base))).json();
  const py = await loadPyodide({ indexURL: new URL("pyodide/", base).href, stdout: () => {}, stderr: () => {} });
  phase("python");
  await openBytecodeCache(py, manifest.version);
  phase("bytecode");
  phases.bytecodeFromCache = bytecode.stored;
  status("loading sympy, mpmath and mfm_sym…");
  await py.loadPackage(manifest.wheels.map((w) => new URL("wheels/" + w, base).href),
    { messageCallback: () => {}, errorCallback: (m) => status(m) });
  phase("wheels");
  const runner = await (await fetch(new URL("runner.py", base))).text();
  py.FS.mkdirTree("/home/pyodide/live");
  py.FS.writeFile("/home/pyodide/live/mfm_live_runner.py", runner);
  py.runPython("import sys, json; sys.path.insert(0, '/home/pyodide/live'); import mfm_live_runner as R");
  phase("imports");
  return py;
}

// Compiled Python (.pyc) of sympy, mpmath and mfm_sym, kept in the browser (IndexedDB) between visits:
// on a first visit the modules the runner imported are compiled once, after the first request, and
// stored under this build's version; a later visit imports them without compiling the sources again.
const BYTECODE = "/mfm-bytecode";
let bytecode = { prefix: null, stored: false, persistent: false };

function syncfs(py, populate) {
  return new Promise((resolve, reject) => py.FS.syncfs(populate, (error) => (error ? reject(error) : resolve())));
}

async function openBytecodeCache(py, version) {
  if (!version) return;
  py.FS.mkdirTree(BYTECODE);
  try {
    py.FS.mount(py.FS.filesystems.IDBFS, {}, BYTECODE);
    await syncfs(py, true);
    bytecode.persistent = true;
  } catch (e) {
    // no IndexedDB (a private window): compile as usual
  }
  for (const name of py.FS.readdir(BYTECODE)) {       // other builds' bytecode is of no use any more
    if (name !== version && name !== "." && name !== "..") py.runPython(`import shutil; shutil.rmtree(${JSON.stringify(BYTECODE + "/" + name)})`);
  }
  bytecode.prefix = `${BYTECODE}/${version}`;
  bytecode.stored = py.FS.analyzePath(bytecode.prefix + "/done").exists;
  py.runPython(`import sys; sys.pycache_prefix = ${JSON.stringify(bytecode.prefix)}`);
}

/** Compile every imported module of the wheels into the cache (unchecked hash-based .pyc: the files of a
 *  build never change, and its version names the folder) and store it; once per build and browser. It runs
 *  in small chunks between requests, so a request that comes meanwhile waits a fraction of a second at most. */
async function storeBytecode(py) {
  if (!bytecode.prefix || bytecode.stored || !bytecode.persistent) return;
  bytecode.stored = true;
  const sources = JSON.parse(py.runPython(`
import json, sys
json.dumps(sorted({f for m in list(sys.modules.values()) if (f := getattr(m, "__file__", None) or "").endswith(".py")
                   and "/site-packages/" in f}))`));
  for (let k = 0; k < sources.length; k += 20) {
    py.globals.set("LIVE_SOURCES", py.toPy(sources.slice(k, k + 20)));
    try {
      py.runPython(`
import importlib.util, py_compile
for source in LIVE_SOURCES:
    py_compile.compile(source, cfile=importlib.util.cache_from_source(source), doraise=False,
                       invalidation_mode=py_compile.PycInvalidationMode.UNCHECKED_HASH)`);
    } finally {
      py.globals.delete("LIVE_SOURCES");
    }
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  py.runPython(`import os, sys; open(os.path.join(sys.pycache_prefix, "done"), "w").close()`);
  await syncfs(py, false);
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
  try {
    await storeBytecode(await ready);
  } catch (e) {
    // the cache is only a speed-up
  }
};

/** A JavaScript error's message, or the last line of a Python traceback (the exception itself). */
function messageOf(e) {
  const text = String((e && e.message) || e).trim();
  return e && e.type ? text.split("\n").pop() : text;
}
