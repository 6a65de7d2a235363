// The live cells' 3D view: the simulated motion of an edited model, drawn with three.js.
//
// Bundled with three.js (the version pinned in mfm_sym/web/package-lock.json) into dist/viewer.js
// by build.mjs here; live.js loads that file only once a simulation has a scene to show.
// Z is up, so the inertial frame e^I = (e1, e2, e3) is three's (x, y, z), as on the ship page.
// Every body is its equivalent-inertia box (mfm_sym.poses: the uniform box with the body's mass and
// principal moments) placed at its frame E^(α) = (R^(α), x_C^(α)) computed by Python at each
// recorded time; every revolute or prismatic joint is a small cylinder along its axis, fixed in the
// parent's frame (a ball joint: a small sphere). Play/pause and a slider step through the frames.
//
// Test hooks: window.mfmLiveViewer.views lists the views; view.show(k) draws frame k and
// view.drawn() returns what is drawn: each body's R (row-major) and x from its world matrix, and each
// joint's world point and axis.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const COLOURS = [0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e, 0x17becf, 0x8c564b, 0xe377c2];

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) node.setAttribute(k, v);
  for (const c of children) node.append(c);
  return node;
}

/** A frame pose (R row-major, x) as a three.js matrix. */
function poseMatrix(R, x) {
  return new THREE.Matrix4().set(R[0], R[1], R[2], x[0], R[3], R[4], R[5], x[1], R[6], R[7], R[8], x[2], 0, 0, 0, 1);
}

/** The view of one simulation ``sim`` (times, scene, poses: one row per time, 12 numbers per body). */
function create(container, sim) {
  const { scene: model, poses, times } = sim;
  const scale = model.scale;
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(0xf4f7fa, 1);
  const canvasBox = el("div", { class: "live-view3d-canvas" });
  canvasBox.append(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x445566, 1.8));
  const sun = new THREE.DirectionalLight(0xffffff, 1.4);
  sun.position.set(1, -1.5, 2);
  scene.add(sun);

  // the extent of the motion: every body's centre of mass at every frame, padded by the boxes
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const row of poses) {
    for (let b = 0; b < model.bodies.length; b++) {
      for (let i = 0; i < 3; i++) {
        const v = row[12 * b + 9 + i];
        lo[i] = Math.min(lo[i], v);
        hi[i] = Math.max(hi[i], v);
      }
    }
  }
  const pad = Math.max(...model.bodies.flatMap((b) => b.half_sizes));
  const centre = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
  const radius = Math.max(pad, ...hi.map((h, i) => (h - lo[i]) / 2 + pad)) || 1;

  const grid = new THREE.GridHelper(4 * radius, 20, 0xb0bcc8, 0xd4dbe2);
  grid.rotation.x = Math.PI / 2;               // the (e1, e2) plane
  scene.add(grid);
  const inertial = new THREE.AxesHelper(0.6 * radius);  // e1 red, e2 green, e3 blue
  scene.add(inertial);

  const bodies = model.bodies.map((b, k) => {
    const frame = new THREE.Group();
    frame.matrixAutoUpdate = false;
    frame.name = b.name;
    const box = new THREE.Mesh(
      new THREE.BoxGeometry(2 * b.half_sizes[0], 2 * b.half_sizes[1], 2 * b.half_sizes[2]),
      new THREE.MeshStandardMaterial({ color: COLOURS[k % COLOURS.length], roughness: 0.6, transparent: true, opacity: 0.85 }),
    );
    const A = b.axes;   // principal axes (columns) in body components
    box.matrixAutoUpdate = false;
    box.matrix.set(A[0][0], A[0][1], A[0][2], 0, A[1][0], A[1][1], A[1][2], 0, A[2][0], A[2][1], A[2][2], 0, 0, 0, 0, 1);
    frame.add(box);
    frame.add(new THREE.AxesHelper(1.3 * Math.max(...b.half_sizes)));
    scene.add(frame);
    return frame;
  });
  const byName = Object.fromEntries(model.bodies.map((b, k) => [b.name, bodies[k]]));

  const jointMaterial = new THREE.MeshStandardMaterial({ color: 0x333333, roughness: 0.4 });
  const joints = [];
  for (const j of model.joints) {
    if (j.kind === "free") continue;
    const size = 0.06 * radius;
    const mesh = j.axis
      ? new THREE.Mesh(new THREE.CylinderGeometry(size / 2, size / 2, 3 * size, 20), jointMaterial)
      : new THREE.Mesh(new THREE.SphereGeometry(size, 20, 12), jointMaterial);
    mesh.position.set(...j.location);
    if (j.axis) {
      mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), new THREE.Vector3(...j.axis).normalize());
    }
    (j.parent ? byName[j.parent] : scene).add(mesh);
    joints.push({ body: j.body, kind: j.kind, mesh, hasAxis: Boolean(j.axis) });
  }

  const camera = new THREE.PerspectiveCamera(40, 1, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  camera.position.copy(centre).add(new THREE.Vector3(1.6, -2.4, 1.3).multiplyScalar(radius));
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.update();

  const playButton = el("button", { type: "button", class: "live-play btn btn-sm" }, "▶ Play");
  const slider = el("input", { type: "range", class: "live-scrub", min: "0", max: String(times.length - 1), step: "1",
    value: "0", "aria-label": "time" });
  const label = el("span", { class: "live-time" });
  const bar = el("div", { class: "live-view3d-controls" }, playButton, slider, label);
  container.append(canvasBox, bar);

  const view = { frame: 0, playing: false, times, renderer };

  function resize() {
    const width = canvasBox.clientWidth || 400;
    const height = Math.round(width * 0.75);
    renderer.setSize(width, height, false);
    renderer.domElement.style.width = "100%";
    renderer.domElement.style.height = "auto";
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }

  function render() { renderer.render(scene, camera); }

  /** Draw frame k (the recorded time times[k]). */
  view.show = (k) => {
    k = Math.max(0, Math.min(times.length - 1, Math.round(k)));
    view.frame = k;
    const row = poses[k];
    bodies.forEach((frame, b) => {
      frame.matrix.copy(poseMatrix(row.slice(12 * b, 12 * b + 9), row.slice(12 * b + 9, 12 * b + 12)));
      frame.matrixWorldNeedsUpdate = true;
    });
    slider.value = String(k);
    label.textContent = `t = ${times[k].toFixed(2)}`;
    render();
    return k;
  };

  /** What is drawn now: each body's frame and each joint's point and axis, from the world matrices. */
  view.drawn = () => {
    scene.updateMatrixWorld(true);
    const out = { frame: view.frame, t: times[view.frame], bodies: {}, joints: {} };
    bodies.forEach((frame, b) => {
      const e = frame.matrixWorld.elements;   // column-major
      out.bodies[model.bodies[b].name] = { R: [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]], x: [e[12], e[13], e[14]] };
    });
    for (const j of joints) {
      const e = j.mesh.matrixWorld.elements;
      const axis = j.hasAxis ? new THREE.Vector3(e[4], e[5], e[6]).normalize().toArray() : null;
      out.joints[j.body] = { kind: j.kind, point: [e[12], e[13], e[14]], axis };
    }
    return out;
  };

  let startedAt = 0, startTime = 0;
  function tick(now) {
    if (!view.playing) return;
    const elapsed = (now - startedAt) / 1000 + startTime;
    const end = times[times.length - 1];
    let k = view.frame;
    if (elapsed >= end) { view.show(times.length - 1); view.pause(); return; }
    while (k + 1 < times.length && times[k + 1] <= elapsed) k++;
    if (k !== view.frame) view.show(k);
    requestAnimationFrame(tick);
  }
  view.play = () => {
    if (view.playing) return;
    if (view.frame >= times.length - 1) view.show(0);
    view.playing = true;
    playButton.textContent = "❚❚ Pause";
    startedAt = performance.now();
    startTime = times[view.frame];
    requestAnimationFrame(tick);
  };
  view.pause = () => {
    view.playing = false;
    playButton.textContent = "▶ Play";
  };
  view.dispose = () => {
    view.pause();
    controls.dispose();
    renderer.dispose();
    renderer.forceContextLoss();
    window.removeEventListener("resize", onResize);
    const i = api.views.indexOf(view);
    if (i >= 0) api.views.splice(i, 1);
  };
  playButton.addEventListener("click", () => (view.playing ? view.pause() : view.play()));
  slider.addEventListener("input", () => { view.pause(); view.show(Number(slider.value)); });
  controls.addEventListener("change", render);
  const onResize = () => { resize(); render(); };
  window.addEventListener("resize", onResize);

  resize();
  view.show(0);
  api.views.push(view);
  return view;
}

const api = { create, views: [], three: THREE.REVISION };
window.mfmLiveViewer = api;
