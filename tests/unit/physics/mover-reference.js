/**
 * An independent reference for movers (issue 16), written from docs/physics.md ("Movers")
 * alone, not from shared/physics: one ball in open ground (no static walls) and movers.
 *
 * It shares no code or method with the solver. The pose uses Math.cos / Math.sin of 2 pi u
 * (correct to about an ulp in V8; the reference need not be bit-identical anywhere), and the
 * first contact is found by interval subdivision with a Lipschitz certificate instead of the
 * solver's conservative advancement: on [a, b] the gap g (ball centre to nearest mover point,
 * less r) is at least (g(a) + g(b) - L (b - a)) / 2, where L bounds |g'|; an interval where
 * that is positive holds no contact, any other is halved, the left half first, down to
 * MIN_WIDTH_S, and the leftmost interval whose right end has g <= 0 is then bisected to the
 * last bit. Between contacts the ball moves exactly as the model says: straight, its speed
 * falling at a until it stops.
 */

/** Intervals narrower than this (seconds) are not subdivided further. */
const MIN_WIDTH_S = 1e-12;

/**
 * @typedef {{ segments: number[][], motion: { kind: 'rotate' | 'slide', pivot?: number[],
 *   offset?: number[], periodS: number, phase?: number }, restitution?: number }} MoverDef
 */

/**
 * The mover's segments at hole time t, and a function giving its velocity at a point.
 * @param {MoverDef} m
 * @param {number} t
 */
function pose(m, t) {
  const T = m.motion.periodS;
  const u = t / T + (m.motion.phase ?? 0);
  if (m.motion.kind === 'rotate') {
    const [px, py] = /** @type {number[]} */ (m.motion.pivot);
    const th = 2 * Math.PI * u;
    const c = Math.cos(th);
    const s = Math.sin(th);
    const at = (x, y) => [px + (x - px) * c - (y - py) * s, py + (x - px) * s + (y - py) * c];
    const segs = m.segments.map(([x1, y1, x2, y2]) => [...at(x1, y1), ...at(x2, y2)]);
    const w = (2 * Math.PI) / T;
    return { segs, vel: (x, y) => [-w * (y - py), w * (x - px)] };
  }
  const [dx, dy] = /** @type {number[]} */ (m.motion.offset);
  const f = u - Math.floor(u);
  const s = f < 0.5 ? 2 * f : 2 - 2 * f;
  const rate = (f < 0.5 ? 2 : -2) / T;
  const segs = m.segments.map(([x1, y1, x2, y2]) => [
    x1 + s * dx,
    y1 + s * dy,
    x2 + s * dx,
    y2 + s * dy,
  ]);
  return { segs, vel: () => [rate * dx, rate * dy] };
}

/** The fastest any point of the mover moves (a little over). */
function speedBound(m) {
  const T = Math.abs(m.motion.periodS);
  if (m.motion.kind === 'slide') return (1.01 * 2 * Math.hypot(...m.motion.offset)) / T;
  const [px, py] = m.motion.pivot;
  let far = 0;
  for (const [x1, y1, x2, y2] of m.segments) {
    far = Math.max(far, Math.hypot(x1 - px, y1 - py), Math.hypot(x2 - px, y2 - py));
  }
  return (1.01 * 2 * Math.PI * far) / T;
}

/** The nearest point of segment [x1, y1, x2, y2] to (x, y). */
function nearest([x1, y1, x2, y2], x, y) {
  const ex = x2 - x1;
  const ey = y2 - y1;
  const f = Math.min(1, Math.max(0, ((x - x1) * ex + (y - y1) * ey) / (ex * ex + ey * ey)));
  return [x1 + f * ex, y1 + f * ey];
}

/**
 * The gap between a ball centred at (x, y) and the nearest mover at hole time t, less r.
 * @param {{ radius: number, movers: MoverDef[] }} def
 * @param {number} x
 * @param {number} y
 * @param {number} t
 */
export function referenceGap(def, x, y, t) {
  let g = Infinity;
  for (const m of def.movers) {
    for (const seg of pose(m, t).segs) {
      const q = nearest(seg, x, y);
      g = Math.min(g, Math.hypot(x - q[0], y - q[1]) - def.radius);
    }
  }
  return g;
}

/**
 * Runs one shot through the reference. Returns the contacts { t, x, y } (shot time) and the
 * ball at shot time tEnd (or where it came to rest for good before).
 * @param {{ radius: number, rollDecelPerS2: number, restitution: number, movers: MoverDef[] }} def
 * @param {{ x: number, y: number, vx: number, vy: number }} shot
 * @param {{ holeT0: number, tEnd: number, maxContacts: number, pushGap?: number }} opts
 *   pushGap: h of the separation floor sqrt(2 a h) (docs: 2^-20 of the course's scale)
 */
export function referenceShot(def, shot, { holeT0, tEnd, maxContacts, pushGap = 0 }) {
  const r = def.radius;
  const a = def.rollDecelPerS2;
  const movers = def.movers;
  const vMovers = Math.max(...movers.map(speedBound));
  let t0 = 0;
  let x0 = shot.x;
  let y0 = shot.y;
  let vx = shot.vx;
  let vy = shot.vy;
  const contacts = [];
  const ballAt = (t) => {
    const s0 = Math.hypot(vx, vy);
    if (s0 === 0) return { x: x0, y: y0, vx: 0, vy: 0 };
    const tau = a > 0 ? Math.min(t - t0, s0 / a) : t - t0;
    const d = s0 * tau - 0.5 * a * tau * tau;
    const s = s0 - a * tau;
    return { x: x0 + (vx / s0) * d, y: y0 + (vy / s0) * d, vx: (vx / s0) * s, vy: (vy / s0) * s };
  };
  const gap = (t) => {
    const b = ballAt(t);
    let best = { g: Infinity, m: -1, q: [0, 0] };
    movers.forEach((m, i) => {
      const p = pose(m, holeT0 + t);
      for (const seg of p.segs) {
        const q = nearest(seg, b.x, b.y);
        const g = Math.hypot(b.x - q[0], b.y - q[1]) - r;
        if (g < best.g) best = { g, m: i, q };
      }
    });
    return best;
  };
  // The leftmost t in (lo, hi] with gap <= 0, lo itself excluded (it may be a contact point).
  const L = () => Math.hypot(vx, vy) + vMovers;
  const first = (lo, glo, hi, ghi, lip) => {
    if (glo + ghi > lip * (hi - lo)) return null;
    if (hi - lo < MIN_WIDTH_S) return ghi <= 0 ? hi : null;
    const mid = 0.5 * (lo + hi);
    const gm = gap(mid).g;
    return first(lo, Math.max(glo, 0), mid, gm, lip) ?? first(mid, gm, hi, ghi, lip);
  };
  for (;;) {
    if (contacts.length >= maxContacts) break;
    // Search in windows of 1/16 s, so that the subdivision stays shallow.
    let tc = null;
    for (let lo = t0; lo < tEnd && tc === null; lo += 1 / 16) {
      const hi = Math.min(tEnd, lo + 1 / 16);
      tc = first(lo, Math.max(gap(lo).g, 0), hi, gap(hi).g, L());
    }
    if (tc === null) break;
    // Bisect down to the crossing: g > 0 at lo (or lo is the last contact), g <= 0 at hi.
    let lo = Math.max(t0, tc - 2 * MIN_WIDTH_S);
    let hi = tc;
    for (let k = 0; k < 80 && hi - lo > 1e-16 * Math.max(1, hi); k++) {
      const mid = 0.5 * (lo + hi);
      if (gap(mid).g <= 0) hi = mid;
      else lo = mid;
    }
    const tHit = hi;
    const b = ballAt(tHit);
    const g = gap(tHit);
    const m = movers[g.m];
    const nlen = Math.hypot(b.x - g.q[0], b.y - g.q[1]);
    const nx = (b.x - g.q[0]) / nlen;
    const ny = (b.y - g.q[1]) / nlen;
    const [ux, uy] = pose(m, holeT0 + tHit).vel(g.q[0], g.q[1]);
    const wn = (b.vx - ux) * nx + (b.vy - uy) * ny;
    if (wn >= 0) {
      // Only a graze; the reference cannot decide it.
      return { contacts, graze: true, x: NaN, y: NaN };
    }
    const k = m.restitution ?? def.restitution;
    t0 = tHit;
    x0 = b.x;
    y0 = b.y;
    // Leaves at -k wn, or at the floor sqrt(2 a h) if that is faster.
    const sep = Math.max(-k * wn, Math.sqrt(2 * a * pushGap));
    vx = b.vx + (sep - wn) * nx;
    vy = b.vy + (sep - wn) * ny;
    contacts.push({ t: tHit, x: b.x, y: b.y });
  }
  const end = ballAt(tEnd);
  return { contacts, graze: false, x: end.x, y: end.y };
}
