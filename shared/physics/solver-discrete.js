/**
 * Solver "discrete": the seed's algorithm (thesis chapter 4), faithfully, as the baseline.
 *
 * One step of dt:
 * 1. Move. The ball covers s0 dt - a dt^2 / 2 along its direction, or stops on the way
 *    (kinematics.js). The seed leaves the integrator open ("external acceleration"); using
 *    the exact one in both solvers means they differ only in how they handle walls.
 * 2. Detect, at the END of the step (4.3). For each segment, in index order, the signed
 *    distance of the centre from its line is d = a x + b y + c (eq. 4.6, with the normalized
 *    a, b of eq. 4.4 and c = -a x1 - b y1, eq. 4.5 with its typo corrected). If |d| < r:
 *    - Type A: the foot of the perpendicular from the centre lies within the segment; the
 *      collision line is the segment's own line.
 *    - Type B: otherwise, if the (nearer) endpoint is within r of the centre, the collision
 *      line is the line through that endpoint perpendicular to the centre-endpoint direction
 *      (Fig. 16): n = (centre - endpoint) / |centre - endpoint|, d = |centre - endpoint|.
 *    Collisions whose lines coincide are one collision (4.5, Fig. 18: e.g. the shared vertex of
 *    a corner); the search stops once 2 different lines are found.
 * 3. Order (Fig. 19). Going back along the velocity from the end position, the centre crossed
 *    the parallel to line i at distance r (penetration r - |d_i|, closing at w_i = -sign(d_i)
 *    v . n_i) a time (r - |d_i|) / w_i ago; the line crossed longer ago is resolved first.
 *    A line not being approached (w_i <= 0) was already penetrated: it comes first.
 * 4. Resolve each line in that order (4.4), with d recomputed after the previous correction:
 *    p = d - r sign(d), position correction -p (1 + k) n (eq. 4.12, 4.14) and velocity
 *    correction -(v . n)(1 + k) n (eq. 4.11, 4.13), n = (a, b) (eq. 4.10). Eq. 4.9 prints
 *    p = (r - |d|) sign(d), which with eq. 4.12 would push the ball into the wall; the sign
 *    used here is the one that pushes it out by (1 + k) times the penetration, a second typo
 *    like eq. 4.5's. The velocity correction is applied only to a velocity that approaches
 *    the line (an impact, eq. 4.8), so a ball already leaving is not turned back into it.
 * 5. Events at the end of the step: leaving the bounds, water, the cup (centre inside and
 *    speed at most the capture speed), and the sand membership for the next step.
 *
 * Its known limits are the seed's own (4.6): a fast ball can pass through a thin wall or
 * skip a "tight" contact, and the Type B line built at the end of the step bends endpoint
 * bounces by an error that grows with dt and speed. docs/bench/physics.md measures them.
 */
import { cellAt, Q_AT_X, Q_AT_Y, Q_PX, Q_PY } from './broadphase.js';
import { insideCup, outsideBounds, ZONE_WATER, zoneAt } from './events.js';
import { SEG_STRIDE } from './geometry.js';
import { distanceIn, NEVER, stopsWithin } from './kinematics.js';
import {
  anchor,
  T_NOW,
  AA,
  DT,
  AS,
  AT,
  AX,
  AY,
  EVENT_T,
  HOLED,
  IN_WATER,
  MOVING,
  OUT_OF_BOUNDS,
  recordContact,
  recordEvent,
  EVENT_TELEPORT,
  EVENT_ZONE,
  RESTING,
  SPEED,
  UX,
  UY,
  X,
  Y,
  ZONE_DECEL,
} from './state.js';
import { DIR_TOL } from './tolerance.js';
import { teleportAt } from './teleports.js';
import { ONE_WAY_STRIDE } from './one-way.js';

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { abs, max, min, sqrt } = Math;

/**
 * Collision lines found in one step (world scratch `lines`): LINE_STRIDE doubles per line, at
 * most 2 lines:
 *   0 a  1 b  2 c   the collision line (unit normal (a, b))
 *   3 d             signed distance of the centre at detection
 *   4 segment       index of the segment it came from
 */
const LINE_STRIDE = 5;
export const DISCRETE_LINES_LENGTH = 2 * LINE_STRIDE;

/**
 * A contact with a segment that was also resolved in one of the ONGOING_STEPS steps before is
 * the same contact going on, and is recorded once: a ball resting or sliding against a wall,
 * or wedged where two walls close in (pushed out of one and into the other, alternately,
 * every step), would otherwise add a contact per step, and the contact list would grow with
 * 1 / dt (the scratch's `contactTick`: the last tick each segment was resolved in).
 */
const ONGOING_STEPS = 2;

/**
 * Starts a shot with no contact going on from before it (shot.js, once per shot).
 * @param {import('./world.js').World} w
 */
export function resetOngoingContacts(w) {
  w.scratch.contactTick.fill(-ONGOING_STEPS - 1);
}

/**
 * Whether (a, b, c) is already among the first `count` lines, in either orientation.
 * Normals that agree within DIR_TOL and offsets within tolLen are the same line: collinear
 * segments computed from different endpoints differ only by rounding.
 * @param {Float64Array} lines
 * @param {number} count
 * @param {number} a
 * @param {number} b
 * @param {number} c
 * @param {number} tolLen
 */
function knownLine(lines, count, a, b, c, tolLen) {
  for (let l = 0; l < count; l++) {
    const o = l * LINE_STRIDE;
    const la = lines[o];
    const lb = lines[o + 1];
    const lc = lines[o + 2];
    const same = abs(la - a) <= DIR_TOL && abs(lb - b) <= DIR_TOL && abs(lc - c) <= tolLen;
    const opposite = abs(la + a) <= DIR_TOL && abs(lb + b) <= DIR_TOL && abs(lc + c) <= tolLen;
    if (same || opposite) return true;
  }
  return false;
}

/**
 * Step 2: the collision lines at the ball's end position (query slots Q_PX, Q_PY,
 * broadphase.js), into `lines`; returns how many (0, 1 or 2).
 * @param {import('./world.js').World} w
 * @param {Float64Array} lines
 */
export function findCollisionLines(w, lines) {
  const x = w.scratch.query[Q_PX];
  const y = w.scratch.query[Q_PY];
  const cell = cellAt(w.wallGrid, x, y);
  if (cell < 0) return 0;
  const seg = w.walls.seg;
  const r = w.radius;
  const { cellStart, cellItems } = w.wallGrid;
  let count = 0;
  for (let k = cellStart[cell], end = cellStart[cell + 1]; k < end; k++) {
    const i = cellItems[k];
    const o = i * SEG_STRIDE;
    let a = seg[o + 4];
    let b = seg[o + 5];
    let c = seg[o + 6];
    let d = a * x + b * y + c;
    if (!(abs(d) < r)) continue;
    const lambda = seg[o + 7] * (x - seg[o]) + seg[o + 8] * (y - seg[o + 1]);
    if (lambda < 0 || lambda > seg[o + 9]) {
      // Type B with the endpoint on the foot point's side (the nearer one).
      const ex = lambda < 0 ? seg[o] : seg[o + 2];
      const ey = lambda < 0 ? seg[o + 1] : seg[o + 3];
      const dx = x - ex;
      const dy = y - ey;
      const dist = sqrt(dx * dx + dy * dy);
      if (!(dist < r) || dist === 0) continue;
      a = dx / dist;
      b = dy / dist;
      c = -a * ex - b * ey;
      d = dist;
    }
    if (knownLine(lines, count, a, b, c, w.tolLen)) continue;
    const l = count * LINE_STRIDE;
    lines[l] = a;
    lines[l + 1] = b;
    lines[l + 2] = c;
    lines[l + 3] = d;
    lines[l + 4] = i;
    if (++count === 2) break;
  }
  return count;
}

/**
 * Advances the ball by step number `tick`, from tick dt to (tick + 1) dt (shot time), with
 * dt = st[DT] seconds.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st  ball state (state.js)
 * @param {number} tick
 * @returns {number} MOVING, or the event that ended the shot (state.js)
 */
export function stepDiscrete(w, st, tick) {
  const dtS = st[DT];
  const tStartS = tick * dtS;
  const tEndS = (tick + 1) * dtS;
  if (st[SPEED] === 0) {
    st[EVENT_T] = tStartS;
    return RESTING;
  }
  const r = w.radius;
  const k = w.restitution;
  const bumpers = w.bumpers;
  const a = w.rollDecelPerS2 * st[ZONE_DECEL];
  if (a !== st[AA]) {
    st[T_NOW] = tStartS;
    st[AA] = a;
    anchor(st);
  }
  const ux = st[UX];
  const uy = st[UY];

  // 1. Move: free flight from the anchor (state.js) to the end of the step, or to the stop.
  const tA = st[AT];
  const sA = st[AS];
  let s;
  let speed;
  let stoppedAt = -1;
  if (stopsWithin(sA, a, tEndS - tA)) {
    s = (0.5 * sA * sA) / a;
    speed = 0;
    stoppedAt = min(tEndS, tA + sA / a);
  } else {
    s = distanceIn(sA, a, tEndS - tA);
    speed = sA - a * (tEndS - tA);
  }
  let x = st[AX] + ux * s;
  let y = st[AY] + uy * s;
  let vx = ux * speed;
  let vy = uy * speed;

  // 2. Detect.
  const lines = w.scratch.lines;
  w.scratch.query[Q_PX] = x;
  w.scratch.query[Q_PY] = y;
  const count = findCollisionLines(w, lines);

  // 3. Order: the line whose parallel was crossed longer ago first.
  let first = 0;
  if (count === 2) {
    const back0 = timeSinceCrossing(lines, 0, r, vx, vy);
    const back1 = timeSinceCrossing(lines, 1, r, vx, vy);
    if (back1 > back0) first = 1;
  }

  // 4. Resolve.
  let resolved = false;
  let turned = false;
  const contactTick = w.scratch.contactTick;
  for (let n = 0; n < count; n++) {
    const o = (n === 0 ? first : 1 - first) * LINE_STRIDE;
    const la = lines[o];
    const lb = lines[o + 1];
    const d = la * x + lb * y + lines[o + 2];
    if (!(abs(d) < r)) continue;
    const segment = lines[o + 4];
    if (tick - contactTick[segment] > ONGOING_STEPS) {
      st[X] = x;
      st[Y] = y;
      st[T_NOW] = tEndS;
      recordContact(w, st);
    }
    contactTick[segment] = tick;
    resolved = true;
    const sign = d >= 0 ? 1 : -1;
    const p = d - r * sign;
    // A bumper (bumpers.js) has its own k and kicks along the normal towards the ball; a
    // vertex line takes its segment's.
    const kk = bumpers === null ? k : bumpers.k[segment];
    x -= p * (1 + kk) * la;
    y -= p * (1 + kk) * lb;
    const vn = vx * la + vy * lb;
    if (sign * vn < 0) {
      vx -= vn * (1 + kk) * la;
      vy -= vn * (1 + kk) * lb;
      if (bumpers !== null) {
        vx += sign * bumpers.u[segment] * la;
        vy += sign * bumpers.u[segment] * lb;
      }
      turned = true;
    }
  }

  // One-way walls (one-way.js), the seed's way: a centre within r of one, on the side its
  // way n points to and moving against n, is put back out and reflected.
  if (w.oneWay !== null) {
    const ow = w.oneWay;
    const g = ow.seg;
    for (let i = 0; i < ow.count; i++) {
      const o = ONE_WAY_STRIDE * i;
      const side = (x - g[o]) * g[o + 6] + (y - g[o + 1]) * g[o + 7];
      if (!(side > 0) || vx * g[o + 6] + vy * g[o + 7] >= 0) continue;
      const along = max(0, min(g[o + 8], (x - g[o]) * g[o + 4] + (y - g[o + 1]) * g[o + 5]));
      const cx = x - (g[o] + along * g[o + 4]);
      const cy = y - (g[o + 1] + along * g[o + 5]);
      const dist = sqrt(cx * cx + cy * cy);
      if (!(dist < r) || dist === 0) continue;
      const nx = cx / dist;
      const ny = cy / dist;
      const vn = vx * nx + vy * ny;
      if (vn >= 0) continue;
      const kk = ow.k[i];
      x += (r - dist) * (1 + kk) * nx;
      y += (r - dist) * (1 + kk) * ny;
      vx += -(1 + kk) * vn * nx + ow.u[i] * nx;
      vy += -(1 + kk) * vn * ny + ow.u[i] * ny;
      resolved = true;
      turned = true;
      st[X] = x;
      st[Y] = y;
      st[T_NOW] = tEndS;
      recordContact(w, st);
    }
  }

  st[X] = x;
  st[Y] = y;
  let s1 = speed;
  if (turned) {
    // Back to direction and speed. For k = 1 eq. 4.11 is a reflection, which keeps |v|
    // exactly; keeping the speed bit-exact stops rounding from drifting the energy.
    const norm = sqrt(vx * vx + vy * vy);
    s1 =
      bumpers !== null || w.oneWay !== null ? min(norm, w.maxBumperSpeed) : k === 1 ? speed : norm;
    if (norm > 0) {
      st[UX] = vx / norm;
      st[UY] = vy / norm;
    } else {
      s1 = 0;
    }
  }
  st[SPEED] = s1;
  // A correction moved the ball off its free-flight line: start a new one here.
  if (resolved) {
    st[T_NOW] = tEndS;
    anchor(st);
  }

  // 5. Events at the end of the step. A centre inside a teleporter's entry goes to its exit
  // (teleports.js), velocity kept.
  if (w.teleports !== null) {
    const i = teleportAt(w.teleports, x, y);
    if (i >= 0) {
      x = w.teleports.exit[2 * i];
      y = w.teleports.exit[2 * i + 1];
      st[X] = x;
      st[Y] = y;
      st[T_NOW] = tEndS;
      recordEvent(w, EVENT_TELEPORT, tEndS, x, y);
      anchor(st);
    }
  }
  w.scratch.query[Q_AT_X] = x;
  w.scratch.query[Q_AT_Y] = y;
  if (outsideBounds(w, w.scratch.query)) {
    st[EVENT_T] = tEndS;
    return OUT_OF_BOUNDS;
  }
  if (w.zoneGeometry !== null) {
    const zone = zoneAt(w.zoneGeometry, w.scratch.query);
    if (w.zoneGeometry.found[0] !== st[ZONE_DECEL] || zone === ZONE_WATER) {
      // Onto other ground (found at the step's end): a zone event.
      recordEvent(w, EVENT_ZONE, tEndS, x, y);
    }
    st[ZONE_DECEL] = w.zoneGeometry.found[0];
    if (zone === ZONE_WATER) {
      st[EVENT_T] = tEndS;
      return IN_WATER;
    }
  }
  if (w.cup !== null && s1 <= w.captureSpeed && insideCup(w.cup, x, y)) {
    st[SPEED] = 0;
    st[EVENT_T] = s1 === 0 && stoppedAt >= 0 ? stoppedAt : tEndS;
    return HOLED;
  }
  if (s1 === 0) {
    st[EVENT_T] = stoppedAt >= 0 && !resolved ? stoppedAt : tEndS;
    return RESTING;
  }
  return MOVING;
}

/**
 * (r - |d|) / w for line l: how long ago the centre crossed the line's parallel at distance r,
 * Infinity when the line is not being approached.
 * @param {Float64Array} lines
 * @param {number} l
 * @param {number} r
 * @param {number} vx
 * @param {number} vy
 */
function timeSinceCrossing(lines, l, r, vx, vy) {
  const o = l * LINE_STRIDE;
  const d = lines[o + 3];
  const closing = -(d >= 0 ? 1 : -1) * (vx * lines[o] + vy * lines[o + 1]);
  return closing > 0 ? (r - abs(d)) / closing : NEVER;
}
