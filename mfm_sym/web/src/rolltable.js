// The roll-period read-out: mfm_sym.thesis.roll_mode.roll_readout, tabulated by mfm_sym.webview.roll_table
// on a grid of the slew angle phi, the boom angle xi and GMt, and interpolated here.
//
// The table holds the roll eigenvalue's decay rate a = -Re(lambda) and |lambda|^2 (smoother in GMt
// than the periods). Each variable is interpolated by four-point Lagrange polynomials (cubic), exact
// at the grid points; phi is folded onto the table's range first (mirror symmetry: the mode at phi
// is that at -phi and at pi - phi) or wrapped round the circle. The read-out follows from the two
// values as in roll_mode.readout_from_eigenvalue: period 2 pi / sqrt(|lambda|^2 - a^2), natural
// period 2 pi / |lambda|, damping ratio a / |lambda|.

const TWO_PI = 2 * Math.PI;

/** Index k with nodes[k] <= x < nodes[k + 1], clamped to 0 .. n - 2 (bisection). */
function interval(nodes, x) {
  let lo = 0, hi = nodes.length - 1;
  if (x <= nodes[0]) return 0;
  if (x >= nodes[hi]) return hi - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (nodes[mid] <= x) lo = mid; else hi = mid;
  }
  return lo;
}

/**
 * The four table indices and Lagrange weights for x. `ends`: "clamp" (the four nodes nearest x
 * inside the table), "reflect" (nodes mirrored about both ends, for a function even about them)
 * or "wrap" (nodes round a circle of `period`, the table holding one turn without its end).
 */
export function stencil(nodes, x, ends, period) {
  const n = nodes.length;
  let idx, pos;
  if (ends === "clamp") {
    if (n < 4) throw new Error(`roll table: an axis needs at least 4 nodes, has ${n}`);
    const s = Math.min(Math.max(interval(nodes, x) - 1, 0), n - 4);
    idx = [s, s + 1, s + 2, s + 3];
    pos = idx.map((i) => nodes[i]);
  } else if (ends === "reflect") {
    const k = interval(nodes, x), first = nodes[0], last = nodes[n - 1];
    const raw = [k - 1, k, k + 1, k + 2];
    idx = raw.map((i) => (i < 0 ? -i : i > n - 1 ? 2 * (n - 1) - i : i));
    pos = raw.map((i, m) => (i < 0 ? 2 * first - nodes[idx[m]] : i > n - 1 ? 2 * last - nodes[idx[m]] : nodes[i]));
  } else if (ends === "wrap") {
    const k = x >= nodes[n - 1] ? n - 1 : interval(nodes, x);
    const raw = [k - 1, k, k + 1, k + 2];
    idx = raw.map((i) => ((i % n) + n) % n);
    pos = raw.map((i, m) => nodes[idx[m]] + Math.floor(i / n) * period);
  } else {
    throw new Error(`roll table: unknown ends ${ends}`);
  }
  const w = pos.map((pi, i) => {
    let v = 1;
    for (let m = 0; m < 4; m++) if (m !== i) v *= (x - pos[m]) / (pi - pos[m]);
    return v;
  });
  return { idx, w };
}

/** phi folded onto the table's range: [0, pi/2] for "quarter" (exact for phi already in it), [0, 2 pi) for "circle". */
export function foldPhi(phi, symmetry) {
  let f = phi % TWO_PI;
  if (f < 0) f += TWO_PI;
  if (symmetry === "circle") return f;
  if (symmetry !== "quarter") throw new Error(`roll table: unknown phi_symmetry ${symmetry}`);
  if (f > Math.PI) f = TWO_PI - f;
  if (f > Math.PI / 2) f = Math.PI - f;
  return f;
}

/** The interpolated {decayRate, omegaN2} at (phi, xi, GMt); null outside the table's xi and GMt ranges. */
export function interpolateEigenvalue(table, phi, xi, GMt) {
  const inside = (nodes, x) => x >= nodes[0] && x <= nodes[nodes.length - 1];
  if (!Number.isFinite(phi) || !inside(table.xi, xi) || !inside(table.GMt, GMt)) return null;
  const f = foldPhi(phi, table.phi_symmetry);
  const sp = stencil(table.phi, f, table.phi_symmetry === "quarter" ? "reflect" : "wrap", TWO_PI);
  const sx = stencil(table.xi, xi, "clamp");
  const sg = stencil(table.GMt, GMt, "clamp");
  let a = 0, b = 0;
  for (let i = 0; i < 4; i++) {
    for (let j = 0; j < 4; j++) {
      const ra = table.decay_rate[sg.idx[i]][sx.idx[j]], rb = table.omega_n2[sg.idx[i]][sx.idx[j]];
      for (let k = 0; k < 4; k++) {
        const w = sg.w[i] * sx.w[j] * sp.w[k];
        a += w * ra[sp.idx[k]];
        b += w * rb[sp.idx[k]];
      }
    }
  }
  return { decayRate: a, omegaN2: b };
}

/**
 * The roll read-out at slew angle phi, boom angle xi (rad) and GMt (m), as roll_readout gives it:
 * {period, natural_period, damping_ratio}; null where the table has no value (outside its range,
 * or restoring off: hs = 0 leaves no roll stiffness).
 */
export function rollReadout(table, phi, xi, GMt, hs = 1) {
  if (!table || hs !== 1) return null;
  const e = interpolateEigenvalue(table, phi, xi, GMt);
  if (!e || !(e.omegaN2 > e.decayRate * e.decayRate)) return null;
  const w = Math.sqrt(e.omegaN2);
  return { period: TWO_PI / Math.sqrt(e.omegaN2 - e.decayRate * e.decayRate), natural_period: TWO_PI / w,
           damping_ratio: e.decayRate / w };
}
