// Playback of recorded runs side by side (mfm_sym.webview.build_playback_page): no integration here.
//
// Each run (computed in Python, e.g. the two crane slews of mfm_sym.thesis.least_roll) gives times t,
// the ship's x^(1) and R^(1), the crane angle phi and the boom angle xi; the ships are drawn next to
// each other, shifted along e2 by their `offset`, and posed by sampleTrajectory (exact at the samples,
// linear in between). The roll can be drawn exaggerated (drawing only; the read-outs are the runs').

import { buildShip, createScene, poseShip, runView } from "./scene.js";
import { AnglePlot } from "./plot.js";
import { sampleTrajectory } from "./trajectory.js";

const DEG = 180 / Math.PI;
const $ = (id) => document.getElementById(id);

function rotation(roll, pitch, yaw) {
  const [cr, sr, cp, sp, cy, sy] = [Math.cos(roll), Math.sin(roll), Math.cos(pitch), Math.sin(pitch),
                                    Math.cos(yaw), Math.sin(yaw)];
  // R3(yaw) R2(pitch) R1(roll), row-major
  return [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
          sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
          -sp, cp * sr, cp * cr];
}

export function startPlayback(config) {
  const pb = config.playback;
  const p = config.parameters;
  const geometry = { ...config.geometry, h: [p.h1, p.h2, p.h3], d: [p.d1, p.d2, p.d3], c: [p.c1, p.c2, p.c3] };
  const view = createScene($("view"), geometry);
  view.scene.remove(view.ship.root);
  view.camera.position.set(95, -125, 60);
  view.controls.update();
  const ships = pb.runs.map((run) => {
    const ship = buildShip(geometry, false);
    view.scene.add(ship.root);
    return ship;
  });
  // the panel: the simulation's controls give way to the runs' names and read-outs
  document.querySelector("#panel h1").textContent = pb.title;
  for (const el of document.querySelectorAll("#panel fieldset, #periods")) el.hidden = true;
  $("playback-info").hidden = false;
  $("playback-info").textContent = pb.description;
  $("playback-controls").hidden = false;
  $("about").textContent = "Runs computed in Python by mfm_sym and played back: nothing is integrated in this "
    + "page. The first run's ship is the nearer one (to starboard); the plot shows its roll, pitch and yaw "
    + "(solid) and the second run's (dashed). Exaggerating the roll and pitch changes the drawing only. "
    + "Frames: ship red, crane black, boom yellow. Drag to orbit, scroll to zoom.";
  if ([...$("exaggerate").options].some((o) => Number(o.value) === pb.exaggeration)) {
    $("exaggerate").value = String(pb.exaggeration);
  }
  const heads = document.querySelectorAll("#readout thead th");
  heads[1].textContent = pb.runs[0].label;
  heads[2].textContent = pb.runs[1] ? pb.runs[1].label : "";
  heads[3].textContent = "first − second (rad)";
  $("readout").style.tableLayout = "fixed";
  heads.forEach((th) => { th.style.whiteSpace = "normal"; });
  $("py-head").style.opacity = 1;
  const plot = new AnglePlot($("plot"));
  plot.setReference(pb.runs[1] || null);
  const tEnd = Math.min(...pb.runs.map((r) => r.t[r.t.length - 1]));

  let playing = true, tau = 0;
  const fmt = (v) => (v * DEG).toFixed(4);
  function pose(t) {
    const samples = pb.runs.map((run) => sampleTrajectory(run, t));
    const scale = Number($("exaggerate").value);
    samples.forEach((s, i) => {
      if (!s) return;
      const R = scale === 1 ? s.R : rotation(scale * s.roll, scale * s.pitch, s.yaw);
      poseShip(ships[i], [s.x[0], s.x[1] + pb.runs[i].offset, s.x[2]], R, s.phi, s.xi);
    });
    return samples;
  }
  function update() {
    const samples = pose(tau);
    const [a, b] = samples;
    $("t-js").textContent = tau.toFixed(2);
    $("t-py").textContent = b ? tau.toFixed(2) : "–";
    ["roll", "pitch", "yaw"].forEach((n) => {
      $(`${n}-js`).textContent = a ? fmt(a[n]) : "–";
      $(`${n}-py`).textContent = b ? fmt(b[n]) : "–";
      $(`${n}-diff`).textContent = a && b ? (a[n] - b[n]).toExponential(1) : "–";
    });
    if (a) plot.push(tau, [a.roll, a.pitch, a.yaw]);
  }
  $("play").addEventListener("click", () => { playing = true; });
  $("pause").addEventListener("click", () => { playing = false; });
  $("reset").addEventListener("click", () => { tau = 0; plot.clear(); plot.setReference(pb.runs[1] || null); });
  update();
  const drawn = runView(view, $("view"), (dtWall) => {
    if (playing) {
      tau += dtWall * Number($("speed").value);
      if (tau > tEnd) { tau = 0; plot.clear(); plot.setReference(pb.runs[1] || null); }
    }
    update();
    plot.draw();
  });

  window.mfmTest = {
    get framesRendered() { return drawn.frames; },
    get time() { return tau; },
    pause() { playing = false; },
    play() { playing = true; },
    labels: pb.runs.map((r) => r.label),
    /** Pause at time t; where each ship, crane and boom is drawn (inertial, m) and their drawn rotations. */
    seek(t) {
      playing = false;
      tau = t;
      update();
      view.scene.updateMatrixWorld(true);
      const at = (obj) => new view.THREE.Vector3().setFromMatrixPosition(obj.matrixWorld).toArray();
      const rot = (obj) => { const e = obj.matrixWorld.elements; return [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]]; };
      return ships.map((s) => ({ ship: at(s.root), R: rot(s.root), hinge: at(s.hinge), boomR: rot(s.hinge) }));
    },
    readouts() {
      const out = {};
      for (const id of ["t", "roll", "pitch", "yaw"]) {
        out[id] = { a: $(`${id}-js`).textContent, b: $(`${id}-py`).textContent, difference: $(`${id}-diff`).textContent };
      }
      return out;
    },
  };
}
