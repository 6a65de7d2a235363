// The 3D scene: ocean, ship hull, crane tower and boom with their body frames.
//
// three.js is used with Z up, so the inertial frame e^I = (e1, e2, e3) of the thesis maps onto
// three's (x, y, z) directly: e1 toward the bow, e2 to port, e3 up (thesis Fig. 2, appendix F).
// The frames follow Fig. 2: a red frame at the ship's centre of mass, a black frame on the
// crane, a yellow frame on the boom; the crane tower is yellow and the boom blue.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const FRAME_COLOURS = { ship: 0xd01010, crane: 0x111111, boom: 0xe8c000 };

function label(text, colour) {
  const canvas = document.createElement("canvas");
  canvas.width = 64;
  canvas.height = 64;
  const ctx = canvas.getContext("2d");
  ctx.font = "bold 44px sans-serif";
  ctx.textAlign = "center";
  ctx.textBaseline = "middle";
  ctx.lineWidth = 6;
  ctx.strokeStyle = "rgba(255,255,255,0.9)";
  ctx.strokeText(text, 32, 34);
  ctx.fillStyle = colour;
  ctx.fillText(text, 32, 34);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas), depthTest: false }));
  sprite.renderOrder = 10;
  return sprite;
}

/** An axes triad of one colour, axes labelled 1, 2, 3 (a frame e^(α) of the thesis). */
export function triad(colour, length, labelPrefix = "") {
  const group = new THREE.Group();
  const css = "#" + new THREE.Color(colour).getHexString();
  const dirs = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
  dirs.forEach((d, i) => {
    const arrow = new THREE.ArrowHelper(d, new THREE.Vector3(), length, colour, 0.18 * length, 0.09 * length);
    arrow.line.material.depthTest = false;
    arrow.cone.material.depthTest = false;
    arrow.renderOrder = 9;
    group.add(arrow);
    const s = label(labelPrefix + (i + 1), css);
    s.position.copy(d).multiplyScalar(length * 1.15);
    s.scale.setScalar(0.22 * length);
    group.add(s);
  });
  return group;
}

function hullGeometry(length, width, height) {
  // deck outline in the (e1, e2) plane: a pointed bow, a square stern, extruded along e3
  const L = length / 2, B = width / 2;
  const shape = new THREE.Shape();
  shape.moveTo(-L, -B);
  shape.lineTo(L - 0.18 * length, -B);
  shape.quadraticCurveTo(L - 0.03 * length, -0.7 * B, L, 0);
  shape.quadraticCurveTo(L - 0.03 * length, 0.7 * B, L - 0.18 * length, B);
  shape.lineTo(-L, B);
  shape.lineTo(-L, -B);
  const geo = new THREE.ExtrudeGeometry(shape, { depth: height, bevelEnabled: false });
  geo.translate(0, 0, -height / 2);
  return geo;
}

/**
 * Build the scene inside `container`. `geometry` holds the ship's dimensions and the joint
 * offsets h (ship frame), d (crane frame) and c (boom frame), in metres.
 * Returns the handles the animation needs.
 */
export function createScene(container, geometry) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(0xeef4f8, 1);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.fog = new THREE.Fog(0xeef4f8, 250, 1500);
  const camera = new THREE.PerspectiveCamera(45, 1, 1, 6000);
  camera.up.set(0, 0, 1);
  camera.position.set(62, -78, 40);

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.set(0, 0, 6);
  controls.enableDamping = true;
  controls.update();

  scene.add(new THREE.HemisphereLight(0xffffff, 0x334455, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(80, -60, 120);
  scene.add(sun);

  // ocean: the still-water plane x3 = 0 (the ship's centre of mass floats on it at equilibrium)
  const ocean = new THREE.Mesh(
    new THREE.PlaneGeometry(8000, 8000),
    new THREE.MeshLambertMaterial({ color: 0x1c7fb8, transparent: true, opacity: 0.55, side: THREE.DoubleSide, depthWrite: false }),
  );
  ocean.renderOrder = 5;
  scene.add(ocean);
  const grid = new THREE.GridHelper(400, 40, 0x6fb1d6, 0x6fb1d6);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = 0.01;
  grid.material.transparent = true;
  grid.material.opacity = 0.35;
  scene.add(grid);

  const inertial = triad(0x2266cc, 10, "I");
  inertial.position.set(-60, 0, 0); // drawn astern of the ship (its origin is the ship's start point)
  scene.add(inertial);

  const g = geometry;
  const ship = buildShip(g, false);
  scene.add(ship.root);
  return { renderer, scene, camera, controls, ship, ghost: null, geometry: g, THREE };
}

/** Hull, crane tower and boom as nested groups: ship ⊃ crane (at h, about e3) ⊃ boom (at d, about e2). */
export function buildShip(g, ghost) {
  // the ghost (a Python trajectory) is drawn by its edges only, in purple
  const ghostLines = new THREE.LineBasicMaterial({ color: 0x8a2be2, transparent: true, opacity: 0.8 });
  const solid = (geo, colour) => ghost
    ? new THREE.LineSegments(new THREE.EdgesGeometry(geo, 25), ghostLines)
    : new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ color: colour, roughness: 0.7, metalness: 0.1 }));

  const root = new THREE.Group(); // the ship frame e^(1), at the ship's centre of mass
  const hull = solid(hullGeometry(g.ship_length, g.ship_width, g.ship_height), 0xdfe3e6);
  root.add(hull);
  if (!ghost) {
    const deck = solid(new THREE.BoxGeometry(0.78 * g.ship_length, 0.86 * g.ship_width, 0.1), 0x8c6a44);
    deck.position.set(-0.07 * g.ship_length, 0, g.ship_height / 2 + 0.05);
    root.add(deck);
    const bridge = solid(new THREE.BoxGeometry(10, 0.7 * g.ship_width, 7), 0xf5f5f5);
    bridge.position.set(-0.38 * g.ship_length, 0, g.ship_height / 2 + 3.5);
    root.add(bridge);
    root.add(triad(FRAME_COLOURS.ship, 9));
  }

  // crane frame e^(2): its centre of mass sits at the joint, h from the ship's centre of mass
  const crane = new THREE.Group();
  crane.position.set(g.h[0], g.h[1], g.h[2]);
  root.add(crane);
  const deckZ = g.ship_height / 2 - g.h[2]; // the deck, in crane coordinates
  const hingeZ = g.d[2];
  const towerHeight = Math.max(hingeZ - deckZ, 0.5);
  const tower = solid(new THREE.CylinderGeometry(1.4, 1.8, towerHeight, 24), 0xf2c200);
  tower.rotation.x = Math.PI / 2; // the cylinder's axis along e3
  tower.position.set(g.d[0], g.d[1], deckZ + towerHeight / 2);
  crane.add(tower);
  const house = solid(new THREE.BoxGeometry(5, 3.6, 3), 0xf2c200);
  house.position.set(g.d[0] - 1.5, g.d[1], hingeZ - 1.2);
  crane.add(house);
  if (!ghost) crane.add(triad(FRAME_COLOURS.crane, 6));

  // boom: the hinge at d in the crane frame, luffing by ξ about e2; its frame e^(3) at its CM c
  const hinge = new THREE.Group();
  hinge.position.set(g.d[0], g.d[1], g.d[2]);
  crane.add(hinge);
  // drawn from the hinge through its centre of mass c (along e1 if c = 0)
  const len = g.boom_length;
  const along = new THREE.Vector3(g.c[0], g.c[1], g.c[2]);
  if (along.length() < 1e-9) along.set(1, 0, 0);
  along.normalize();
  const boomMesh = solid(new THREE.BoxGeometry(len, 1.0, 1.2), 0x1f4fbf);
  boomMesh.quaternion.setFromUnitVectors(new THREE.Vector3(1, 0, 0), along);
  boomMesh.position.copy(along).multiplyScalar(len / 2);
  hinge.add(boomMesh);
  const cm = new THREE.Group();
  cm.position.set(g.c[0], g.c[1], g.c[2]);
  hinge.add(cm);
  if (!ghost) cm.add(triad(FRAME_COLOURS.boom, 5));
  if (!g.payload_size) return { root, crane, hinge, payload: null };

  // payload (body 4): a ball joint at the boom tip b from the boom's CM (boom frame), turned by R^(4/3);
  // the rope along -e3 of the payload frame to the payload's CM, L_rope below the tip
  const tip = new THREE.Group();
  tip.position.set(g.c[0] + g.b[0], g.c[1] + g.b[1], g.c[2] + g.b[2]);
  hinge.add(tip);
  const payload = new THREE.Group();
  payload.matrixAutoUpdate = false;
  tip.add(payload);
  const rope = new THREE.Line(new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(0, 0, 0),
    new THREE.Vector3(0, 0, -g.L_rope)]), new THREE.LineBasicMaterial({ color: 0x222222 }));
  payload.add(rope);
  const payloadCM = new THREE.Group();
  payloadCM.position.set(0, 0, -g.L_rope);
  payload.add(payloadCM);
  const s = g.payload_size;
  payloadCM.add(solid(new THREE.BoxGeometry(s, s, s), 0xc0392b));
  if (!ghost) payloadCM.add(triad(0x7a1fa2, 3.5));
  return { root, crane, hinge, payload, payloadCM, rope };
}

/** Place a ship: position x^(1), rotation R^(1) (row-major, body → inertial), crane angle φ, boom angle ξ
 * and, for a payload, R^(4/3) (row-major, payload → boom). */
export function poseShip(ship, x, R, phi, xi, R43) {
  const m = new THREE.Matrix4().set(
    R[0], R[1], R[2], x[0],
    R[3], R[4], R[5], x[1],
    R[6], R[7], R[8], x[2],
    0, 0, 0, 1,
  );
  ship.root.matrixAutoUpdate = false;
  ship.root.matrix.copy(m);
  ship.root.matrixWorldNeedsUpdate = true;
  ship.crane.rotation.set(0, 0, phi);
  ship.hinge.rotation.set(0, xi, 0);
  if (ship.payload && R43) {
    ship.payload.matrix.set(R43[0], R43[1], R43[2], 0, R43[3], R43[4], R43[5], 0, R43[6], R43[7], R43[8], 0, 0, 0, 0, 1);
    ship.payload.matrixWorldNeedsUpdate = true;
  }
}

/** Redraw a payload's rope for the length L (m): the rope from the tip to the payload's CM, L below it. */
export function setRopeLength(ship, L) {
  const points = ship.rope.geometry.attributes.position;
  points.setXYZ(1, 0, 0, -L);
  points.needsUpdate = true;
  ship.rope.geometry.computeBoundingSphere();
  ship.payloadCM.position.set(0, 0, -L);
}

export function resize(view, container) {
  const w = Math.max(container.clientWidth, 1), h = Math.max(container.clientHeight, 1);
  view.renderer.setSize(w, h, false);
  view.camera.aspect = w / h;
  view.camera.updateProjectionMatrix();
}

/** Keep ``view`` sized to ``container`` and draw it on every animation frame, after ``step(dt)`` has
 * advanced the page's state (dt: wall seconds since the last frame, at most 0.1; 0 on the first).
 * Returns ``{frames}``, the count of frames drawn (the pages' test hooks read it). */
export function runView(view, container, step) {
  const onResize = () => resize(view, container);
  window.addEventListener("resize", onResize);
  onResize();
  const drawn = { frames: 0 };
  let last = null;
  function frame(now) {
    requestAnimationFrame(frame);
    const dt = last === null ? 0 : Math.min((now - last) / 1000, 0.1);
    last = now;
    step(dt);
    view.controls.update();
    view.renderer.render(view.scene, view.camera);
    drawn.frames += 1;
  }
  requestAnimationFrame(frame);
  return drawn;
}
