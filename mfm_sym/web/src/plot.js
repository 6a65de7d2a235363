// A small canvas plot of roll, pitch and yaw (degrees) against time.
// Solid lines: the browser's integration; dashed: the loaded Python trajectory (if any).

const SERIES = [
  { key: "roll", colour: "#c0392b" },
  { key: "pitch", colour: "#27ae60" },
  { key: "yaw", colour: "#2c3e8f" },
];

export class AnglePlot {
  constructor(canvas) {
    this.canvas = canvas;
    this.clear();
  }

  clear() {
    this.t = [];
    this.values = { roll: [], pitch: [], yaw: [] };
    this.reference = null;
  }

  /** Append one sample (angles in radians). */
  push(t, angles) {
    if (this.t.length && t <= this.t[this.t.length - 1]) return;
    this.t.push(t);
    SERIES.forEach((s, i) => this.values[s.key].push(angles[i] * 180 / Math.PI));
    if (this.t.length > 20000) { // keep memory bounded on long runs
      this.t = this.t.filter((_, k) => k % 2 === 0);
      for (const s of SERIES) this.values[s.key] = this.values[s.key].filter((_, k) => k % 2 === 0);
    }
  }

  /** The Python trajectory as reference curves: {t: [...], roll: [...], pitch: [...], yaw: [...]} (radians). */
  setReference(traj) {
    this.reference = traj ? {
      t: traj.t,
      roll: traj.roll.map((v) => v * 180 / Math.PI),
      pitch: traj.pitch.map((v) => v * 180 / Math.PI),
      yaw: traj.yaw.map((v) => v * 180 / Math.PI),
    } : null;
  }

  draw() {
    const c = this.canvas;
    const dpr = window.devicePixelRatio || 1;
    const W = Math.max(1, Math.round(c.clientWidth * dpr)), H = Math.max(1, Math.round(c.clientHeight * dpr));
    if (c.width !== W || c.height !== H) { c.width = W; c.height = H; }
    const ctx = c.getContext("2d");
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const w = c.clientWidth, h = c.clientHeight;
    ctx.clearRect(0, 0, w, h);
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, w, h);
    const left = 38, right = 8, top = 8, bottom = 18;
    const tNow = this.t.length ? this.t[this.t.length - 1] : 0;
    const tMax = Math.max(10, tNow);
    let lo = -1, hi = 1;
    const scan = (arr) => { for (const v of arr) { if (v < lo) lo = v; if (v > hi) hi = v; } };
    for (const s of SERIES) scan(this.values[s.key]);
    if (this.reference) {
      for (const s of SERIES) scan(this.reference[s.key].filter((_, k) => this.reference.t[k] <= tMax));
    }
    const span = hi - lo;
    lo -= 0.05 * span; hi += 0.05 * span;
    const X = (t) => left + (w - left - right) * t / tMax;
    const Y = (v) => top + (h - top - bottom) * (hi - v) / (hi - lo);
    ctx.strokeStyle = "#ccc";
    ctx.lineWidth = 1;
    ctx.beginPath(); ctx.moveTo(left, Y(0)); ctx.lineTo(w - right, Y(0)); ctx.stroke();
    ctx.strokeStyle = "#888";
    ctx.strokeRect(left, top, w - left - right, h - top - bottom);
    ctx.fillStyle = "#333";
    ctx.font = "10px sans-serif";
    ctx.fillText(hi.toFixed(2) + "°", 2, top + 8);
    ctx.fillText(lo.toFixed(2) + "°", 2, h - bottom);
    ctx.fillText("0 s", left, h - 5);
    ctx.fillText(tMax.toFixed(0) + " s", w - right - 28, h - 5);
    const line = (ts, vs, colour, dashed) => {
      if (!ts.length) return;
      ctx.strokeStyle = colour;
      ctx.lineWidth = dashed ? 1.2 : 1.6;
      ctx.setLineDash(dashed ? [4, 3] : []);
      ctx.beginPath();
      const stride = Math.max(1, Math.floor(ts.length / 2000));
      for (let k = 0; k < ts.length; k += stride) {
        if (ts[k] > tMax) break;
        const x = X(ts[k]), y = Y(vs[k]);
        if (k === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      }
      ctx.stroke();
      ctx.setLineDash([]);
    };
    if (this.reference) for (const s of SERIES) line(this.reference.t, this.reference[s.key], s.colour, true);
    for (const s of SERIES) line(this.t, this.values[s.key], s.colour, false);
    SERIES.forEach((s, i) => {
      ctx.fillStyle = s.colour;
      ctx.fillText(s.key, left + 6 + 42 * i, top + 12);
    });
  }
}
