// The page: scene, control panel, read-outs, plot, Python trajectory playback and the test hook.

import { createScene, buildShip, poseShip, runView, setRopeLength } from "./scene.js";
import { AnglePlot } from "./plot.js";
import { adaptModel, excitationPeriods, Simulation, simulateHeadless } from "./engine.js";
import { startPlayback } from "./playback.js";
import { rollReadout } from "./rolltable.js";
import { checkTrajectory, sampleTrajectory } from "./trajectory.js";

const DEG = 180 / Math.PI;
const $ = (id) => document.getElementById(id);

/** Report a problem on the page (near the top of the panel); user errors are not console errors. */
function showError(err) {
  const box = $("error");
  box.hidden = false;
  box.textContent = String(err && err.message ? err.message : err);
}

function start() {
  const config = JSON.parse($("mfm-config").textContent);
  if (config.playback) { startPlayback(config); return; } // recorded runs only, no integration
  const api = adaptModel(window[config.modelGlobal], config.model);
  const defaults = { ...config.parameters };
  const sim = new Simulation(api, defaults, config.dt);
  const view = createScene($("view"), { ...config.geometry, h: [defaults.h1, defaults.h2, defaults.h3],
    d: [defaults.d1, defaults.d2, defaults.d3], c: [defaults.c1, defaults.c2, defaults.c3],
    b: [defaults.b1, defaults.b2, defaults.b3], L_rope: defaults.L_rope });
  const plot = new AnglePlot($("plot"));
  if (config.model === "ship_crane_payload") {
    document.querySelector("#panel h1").textContent = "Ship and crane at sea, a payload on the rope";
  }
  let trajectory = null;
  let playing = true;
  let simTarget = 0;
  // the page's angles at the trajectory's own sample times (no interpolation in the comparison)
  let nextSample = 0;
  let lastMatch = null;
  function resetMatching() {
    lastMatch = null;
    nextSample = 0;
    if (trajectory) {
      while (nextSample < trajectory.t.length && trajectory.t[nextSample] < sim.t - 1e-9) nextSample++;
      matchSample(sim);
    }
  }
  function matchSample(s) {
    if (!trajectory) return;
    while (nextSample < trajectory.t.length && trajectory.t[nextSample] < s.t - 1e-9) nextSample++;
    if (nextSample < trajectory.t.length && Math.abs(trajectory.t[nextSample] - s.t) <= 1e-9) {
      const k = nextSample;
      lastMatch = { t: trajectory.t[k], browser: s.angles(),
                    python: [trajectory.roll[k], trajectory.pitch[k], trajectory.yaw[k]] };
      nextSample++;
    }
  }
  sim.onStep = matchSample;

  // ---------------------------------------------------------------- controls
  // Each field is checked when it changes. A valid value restarts the run from rest with it; an
  // invalid one is reported next to its field and the run goes on with the values it had.
  const fields = {
    phi_rate: { label: "crane slew rate", lo: -1, hi: 1, unit: "rad/s", get: (p) => p.phi_rate,
                set: (p, v) => { p.phi_rate = v; } },
    A_deg: { label: "boom amplitude", lo: 0, hi: 81, unit: "deg", get: (p) => p.A * DEG,
             set: (p, v) => { p.A = v / DEG; } },
    T_boom: { label: "boom period", lo: 2, hi: 120, unit: "s", get: (p) => p.T_boom,
              set: (p, v) => { p.T_boom = v; } },
    GMt: { label: "metacentric height GMt", lo: 1, hi: 15, unit: "m", get: (p) => p.GMt,
           set: (p, v) => { p.GMt = v; } },
  };
  const inputs = { phi_rate: $("phi_rate"), A_deg: $("A_deg"), T_boom: $("T_boom"), GMt: $("GMt"), hs: $("hs") };
  if (api.parameters.includes("L_rope")) { // the payload's rope (models.ship_crane_payload)
    fields.L_rope = { label: "rope length", lo: 1, hi: 30, unit: "m", get: (p) => p.L_rope,
                      set: (p, v) => { p.L_rope = v; } };
    inputs.L_rope = $("L_rope");
    $("L_rope-row").hidden = false;
  }
  function showParameters(p) {
    inputs.phi_rate.value = +p.phi_rate.toFixed(4);
    inputs.A_deg.value = +(p.A * DEG).toFixed(3);
    inputs.T_boom.value = +p.T_boom.toFixed(3);
    inputs.GMt.value = +p.GMt.toFixed(3);
    $("GMt_range").value = p.GMt;
    inputs.hs.checked = p.hs === 1;
    if (inputs.L_rope) inputs.L_rope.value = +p.L_rope.toFixed(3);
    for (const id of Object.keys(fields)) markField(id, null);
  }
  function markField(id, message) {
    const box = $(`${id}-msg`);
    box.hidden = !message;
    box.textContent = message || "";
    inputs[id].setAttribute("aria-invalid", message ? "true" : "false");
  }
  /** The value of a field, or an Error saying what is wrong with it. */
  function readField(id) {
    const f = fields[id], text = inputs[id].value, v = Number(text);
    if (text.trim() === "" || !Number.isFinite(v) || v < f.lo || v > f.hi) {
      const now = +f.get(sim.params).toFixed(4);
      return new Error(`${f.label}: enter a number from ${f.lo} to ${f.hi} ${f.unit} (got "${text}"); `
        + `the run goes on with ${now} ${f.unit}`);
    }
    return v;
  }
  const fmtPeriod = (T) => (Number.isFinite(T) ? T.toFixed(2) : "∞");
  // the roll read-out: mfm_sym.thesis.roll_mode.roll_readout, tabulated by the page build (rolltable.js)
  const readout = (p, phi, xi) => rollReadout(config.rollTable, phi, xi, p.GMt, p.hs);
  function showPeriods(p) {
    const bow = readout(p, 0, 0);
    const T = bow ? bow.natural_period : NaN;
    const loads = excitationPeriods(p);
    $("roll-line").hidden = !config.rollTable; // tabulated for the ship without payload only
    $("roll-period").textContent = bow ? T.toFixed(2) : (p.hs === 1 ? "–" : "none (no restoring)");
    $("roll-damping").textContent = bow ? bow.damping_ratio.toFixed(3) : "–";
    const lines = [["slewing", loads.slewing], ["luffing", loads.luffing], ["T/2", loads.luffing_harmonic],
                   ["2ω+φ̇", loads.harmonic_plus_slewing], ["2ω−φ̇", loads.harmonic_minus_slewing]];
    $("load-periods").textContent = lines.map(([n, v]) => `${fmtPeriod(v)} (${n})`).join(", ");
    const near = Number.isFinite(T) ? lines.filter(([, v]) => Math.abs(v - T) <= 0.1 * T) : [];
    $("resonance").textContent = near.length
      ? `Near resonance: the roll period is within 10 % of ${near.map(([n]) => n).join(" and ")}.` : "";
    return { roll: T, loads };
  }
  /** The read-out at the crane's and boom's angles now (the roll mode with them held where they are). */
  function showRollNow(p, j) {
    const now = readout(p, j.phi, j.xi);
    $("roll-now").textContent = now ? `${now.natural_period.toFixed(2)} s, ζ ${now.damping_ratio.toFixed(3)}` : "–";
    return now;
  }
  function restart(params) {
    sim.setParameters(params);
    if (view.ship.payload) setRopeLength(view.ship, sim.params.L_rope);
    simTarget = 0;
    plot.clear();
    plot.setReference(trajectory);
    resetMatching();
    $("error").hidden = true;
    showPeriods(sim.params);
    update();
  }
  function onFieldChange(id) {
    const params = { ...sim.params };
    if (id === "hs") {
      params.hs = inputs.hs.checked ? 1 : 0;
    } else {
      const v = readField(id);
      if (v instanceof Error) { markField(id, v.message); return; }
      markField(id, null);
      fields[id].set(params, v);
      if (id === "GMt") $("GMt_range").value = v;
    }
    try {
      restart(params);
      if (trajectory) setTrajectory(null, "parameters changed: the Python trajectory no longer applies");
    } catch (e) { showError(e); }
  }
  for (const id of Object.keys(inputs)) inputs[id].addEventListener("change", () => onFieldChange(id));
  $("GMt_range").addEventListener("input", () => {
    inputs.GMt.value = $("GMt_range").value;
    showPeriods({ ...sim.params, GMt: Number($("GMt_range").value) });
  });
  $("GMt_range").addEventListener("change", () => { inputs.GMt.value = $("GMt_range").value; onFieldChange("GMt"); });
  $("play").addEventListener("click", () => { playing = true; });
  $("pause").addEventListener("click", () => { playing = false; });
  $("reset").addEventListener("click", () => restart(sim.params));

  // ---------------------------------------------------------------- Python trajectory
  function setTrajectory(tr, note) {
    trajectory = tr;
    if (view.ghost) { view.scene.remove(view.ghost.root); view.ghost = null; }
    if (tr) {
      view.ghost = buildShip(view.geometry, true);
      view.scene.add(view.ghost.root);
      $("traj-info").textContent = `${tr.t.length} samples to t = ${tr.t[tr.t.length - 1].toFixed(2)} s, `
        + `method ${tr.method}, dt ${tr.dt} s`;
    } else {
      $("traj-info").textContent = note || "";
    }
    $("py-head").style.opacity = tr ? 1 : 0.4;
    plot.setReference(tr);
    resetMatching();
  }
  function loadTrajectory(data) {
    const tr = checkTrajectory(data, config.model, api.parameters);
    setTrajectory(tr);
    showParameters(tr.parameters);
    restart({ ...tr.parameters });
    return { samples: tr.t.length, tEnd: tr.t[tr.t.length - 1] };
  }
  $("traj-file").addEventListener("change", (ev) => {
    const file = ev.target.files && ev.target.files[0];
    if (!file) return;
    const reader = new FileReader();
    reader.onload = () => {
      try { loadTrajectory(JSON.parse(String(reader.result))); } catch (e) { showError(e); }
    };
    reader.onerror = () => showError(new Error(`cannot read ${file.name}`));
    reader.readAsText(file);
  });
  $("traj-clear").addEventListener("click", () => setTrajectory(null));

  // ---------------------------------------------------------------- drawing
  const fmt = (v) => (v * DEG).toFixed(4);
  function update() {
    const angles = sim.angles();
    const j = sim.joints();
    poseShip(view.ship, sim.x(), sim.R(), j.phi, j.xi, sim.payloadR());
    showRollNow(sim.params, j);
    $("t-js").textContent = sim.t.toFixed(2);
    ["roll", "pitch", "yaw"].forEach((n, i) => { $(`${n}-js`).textContent = fmt(angles[i]); });
    plot.push(sim.t, angles);
    const py = trajectory ? sampleTrajectory(trajectory, sim.t) : null;
    if (view.ghost) {
      view.ghost.root.visible = !!py;
      if (py) poseShip(view.ghost, py.x, py.R, py.phi, py.xi);
    }
    $("t-py").textContent = py ? py.t.toFixed(2) : "–";
    $("t-diff").textContent = lastMatch ? `at ${lastMatch.t.toFixed(2)}` : "";
    ["roll", "pitch", "yaw"].forEach((n, i) => {
      $(`${n}-py`).textContent = py ? fmt(py[n]) : "–";
      $(`${n}-diff`).textContent = lastMatch ? (lastMatch.browser[i] - lastMatch.python[i]).toExponential(1) : "–";
    });
    return angles;
  }

  showParameters(defaults);
  showPeriods(defaults);
  if (config.trajectory) loadTrajectory(config.trajectory);
  const drawn = runView(view, $("view"), (dtWall) => {
    if (playing) {
      simTarget += dtWall * Number($("speed").value);
      try {
        sim.advanceTo(simTarget);
        if (simTarget > sim.t + 1) simTarget = sim.t; // the browser cannot keep up: slow down
      } catch (e) {
        playing = false;
        showError(e);
      }
    }
    update();
    plot.draw();
  });

  // ---------------------------------------------------------------- test hook
  window.mfmTest = {
    get framesRendered() { return drawn.frames; },
    get time() { return sim.t; },
    parameterNames: api.parameters.slice(),
    parameters: () => ({ ...sim.params }),
    /** The natural roll period along the bow and the load periods, for parameters (default: the run's), and the panel's text. */
    periods(overrides) {
      const p = { ...sim.params, ...(overrides || {}) }, bow = readout(p, 0, 0);
      return { roll: bow ? bow.natural_period : NaN, loads: excitationPeriods(p), shown: $("roll-period").textContent,
               damping: $("roll-damping").textContent, now: $("roll-now").textContent };
    },
    /** The roll read-out (roll_readout's period, natural_period, damping_ratio) at each [phi, xi, GMt], or null. */
    rollReadouts(points, hs = 1) { return points.map(([phi, xi, GMt]) => rollReadout(config.rollTable, phi, xi, GMt, hs)); },
    rollTable: () => config.rollTable,
    /** Run the generated integrator headlessly from rest for `seconds` with step `dt` (default: the page's). */
    simulate(seconds, dt, overrides) {
      return simulateHeadless(api, { ...sim.params, ...(overrides || {}) }, seconds, dt === undefined ? config.dt : dt);
    },
    loadTrajectory,
    /** Pause, restart from rest and step the page's own simulation to time t; returns comparison(). */
    seek(t) {
      playing = false;
      restart(sim.params);
      sim.advanceTo(t, Number.MAX_SAFE_INTEGER);
      simTarget = sim.t;
      update();
      return this.comparison();
    },
    /** The page's state now and the loaded Python trajectory at the same time (null if none). */
    comparison() {
      const py = trajectory ? sampleTrajectory(trajectory, sim.t) : null;
      return { t: sim.t, browser: sim.angles(), joints: sim.joints(), x: sim.x(),
               python: py ? [py.roll, py.pitch, py.yaw] : null, lastSample: lastMatch };
    },
    /** Where the ship's centre of mass is drawn, in CSS pixels of the page. */
    shipScreenPosition() {
      const v = new view.THREE.Vector3().setFromMatrixPosition(view.ship.root.matrixWorld).project(view.camera);
      const r = view.renderer.domElement.getBoundingClientRect();
      return { x: r.left + (v.x + 1) / 2 * r.width, y: r.top + (1 - v.y) / 2 * r.height };
    },
    /** Where the payload's centre of mass is drawn (inertial, m; null without a payload) and the time. */
    drawnPayload() {
      if (!view.ship.payloadCM) return null;
      view.scene.updateMatrixWorld(true);
      const v = new view.THREE.Vector3().setFromMatrixPosition(view.ship.payloadCM.matrixWorld);
      return { t: sim.t, x: [v.x, v.y, v.z] };
    },
    pause() { playing = false; },
    play() { playing = true; },
    readouts() {
      const out = {};
      for (const id of ["t", "roll", "pitch", "yaw"]) {
        out[id] = { browser: $(`${id}-js`).textContent, python: $(`${id}-py`).textContent,
                    difference: $(`${id}-diff`).textContent };
      }
      return out;
    },
  };
}

try {
  start();
} catch (e) {
  showError(e);
  console.error(e); // the page could not start: a defect, not a user error
}
