/**
 * Movers (issue 16): groups of wall segments that move rigidly on the hole clock. This module
 * is the one home of the model: checking a definition, the pose at a hole time, the velocity
 * of a point of a mover, the bound on the speed of any of its points, and the area it sweeps.
 * The swept solver's contact with movers is mover-contact.js's.
 *
 * The model (docs/physics.md, "Movers"). The segments as drawn are the pose at u = 0, where
 * u = t / T + phase, t is the hole time in seconds (startTick dt plus the time within the
 * shot, never the wall clock), T = periodS (non-zero) and phase in [0, 1):
 * - rotate about the pivot (px, py) by theta = u turns (2 pi u radians): a drawn point (x, y)
 *   goes to (px + (x - px) cos theta - (y - py) sin theta, py + (x - px) sin theta +
 *   (y - py) cos theta). Scene axes have y down, so a positive T turns clockwise on screen.
 *   cos and sin are trig.js's own (in turns, from + - * / only), never Math.sin / Math.cos;
 * - slide: a drawn point moves by s(u) (dx, dy), the triangle wave s = 2 f for f = frac(u) <
 *   1/2 and 2 - 2 f after: constant speed 2 |offset| / |T|, turning at the ends.
 *
 * Velocity of the mover at a posed point p: rotate, omega (-(py' - py), px' - px) with
 * omega = 2 pi / T (d/dt of the rotation above); slide, s'(u) / T (dx, dy) with s' = +2 on the
 * way out (f < 1/2) and -2 on the way back (the turning instant belongs to the way back).
 *
 * Speed bound: rotate, |omega| times the largest distance of an endpoint from the pivot (a
 * segment's farthest point from any point is an endpoint); slide, 2 |offset| / |T|. Both are
 * multiplied by 1 + 2^-20, far above the few roundings they carry, so the bound is never below
 * the true speed of any point: the conservative advancement of mover-contact.js relies on it.
 *
 * Geometry, built once per world (buildMovers):
 *   seg:    x1 y1 x2 y2 per segment, as drawn
 *   segOf:  the mover of each segment
 *   motion: per mover MOTION_STRIDE numbers: kind (ROTATE | SLIDE), ax ay (pivot or offset),
 *           periodS, phase, restitution, speed bound, omega (rad/s; 0 for a slide)
 *   reach:  per segment, rotate: the least and largest distance from the pivot; slide: unused
 *   pose:   per mover POSE_STRIDE numbers, the pose at the last poseAt: c s tx ty vx vy, with a
 *           posed point p' = pivot + R(c, s)(p - pivot) + (tx, ty) and the translation's
 *           velocity (vx, vy) (a slide: c = 1, s = 0, pivot (0, 0))
 *   posed:  x1 y1 x2 y2 per segment at the last poseAt
 *   bound:  per mover cx cy R, a circle holding every pose (rotate: the pivot and the farthest
 *           endpoint's distance; slide: around the box of the segments' two extreme poses)
 * @typedef {{ count: number, segCount: number, seg: Float64Array, segOf: Int32Array,
 *   motion: Float64Array, reach: Float64Array, pose: Float64Array, posed: Float64Array,
 *   bound: Float64Array,
 *   trig: Float64Array, maxSpeed: number, holeT0: number, ghost: Uint8Array, turn: Float64Array,
 *   theta: Float64Array, dist: Float64Array, found: Float64Array }} Movers
 *   maxSpeed: the largest speed bound of all movers; holeT0: the hole time at the shot's start
 *   ghost, turn, theta, dist, found: mover-contact.js's scratch
 *
 * @typedef {{ segments: number[][], kind: 'rotate' | 'slide', ax: number, ay: number,
 *   periodS: number, phase: number, restitution: number }} Mover
 */
import { PhysicsDefinitionError } from './errors.js';
import { sinCosTurnsIn } from './trig.js';
import { segmentDistance } from './free-space.js';

// The only Math functions used here (docs/physics.md, determinism), bound once.
const { abs, floor, max, sqrt } = Math;

export const ROTATE = 0;
export const SLIDE = 1;
export const MOTION_STRIDE = 8;
export const POSE_STRIDE = 6;
/** The speed bounds' safety factor (above). */
export const SPEED_MARGIN = 1 + 1 / 1048576;
const TWO_PI = 6.283185307179586;

/**
 * Checks the `movers` of a world definition, naming the field of the first bad value
 * (`movers[0].motion.periodS`, ...).
 * @param {unknown} value
 * @param {(value: unknown, field: string, range?: { min?: number, max?: number, above?: number }) => number} num
 *   definition.js's finiteNumber
 * @param {number} defaultRestitution
 * @returns {Mover[]}
 */
export function normalizeMovers(value, num, defaultRestitution) {
  if (!Array.isArray(value)) throw new PhysicsDefinitionError('movers', 'must be an array');
  return value.map((item, i) => {
    const field = `movers[${i}]`;
    const m = plainObject(item, field);
    if (!Array.isArray(m.segments) || m.segments.length === 0) {
      throw new PhysicsDefinitionError(`${field}.segments`, 'must be a non-empty array');
    }
    const segments = m.segments.map((s, j) => {
      const f = `${field}.segments[${j}]`;
      if (!Array.isArray(s) || s.length !== 4) {
        throw new PhysicsDefinitionError(f, 'must be [x1, y1, x2, y2]');
      }
      const seg = s.map((c, k) => num(c, `${f}[${k}]`));
      if (seg[0] === seg[2] && seg[1] === seg[3]) {
        throw new PhysicsDefinitionError(f, 'has zero length');
      }
      return seg;
    });
    const motion = plainObject(m.motion, `${field}.motion`);
    const kind = motion.kind;
    if (kind !== 'rotate' && kind !== 'slide') {
      throw new PhysicsDefinitionError(`${field}.motion.kind`, 'must be "rotate" or "slide"');
    }
    const key = kind === 'rotate' ? 'pivot' : 'offset';
    const pair = motion[key];
    if (!Array.isArray(pair) || pair.length !== 2) {
      throw new PhysicsDefinitionError(`${field}.motion.${key}`, 'must be [x, y]');
    }
    const ax = num(pair[0], `${field}.motion.${key}[0]`);
    const ay = num(pair[1], `${field}.motion.${key}[1]`);
    if (kind === 'slide' && ax === 0 && ay === 0) {
      throw new PhysicsDefinitionError(`${field}.motion.offset`, 'must not be [0, 0]');
    }
    const periodS = num(motion.periodS, `${field}.motion.periodS`);
    if (periodS === 0) {
      throw new PhysicsDefinitionError(`${field}.motion.periodS`, 'must not be 0');
    }
    const phase =
      motion.phase === undefined ? 0 : num(motion.phase, `${field}.motion.phase`, { min: 0 });
    if (phase >= 1) {
      throw new PhysicsDefinitionError(`${field}.motion.phase`, `must be below 1 (got ${phase})`);
    }
    const restitution =
      m.restitution === undefined
        ? defaultRestitution
        : num(m.restitution, `${field}.restitution`, { min: 0, max: 1 });
    return { segments, kind, ax, ay, periodS, phase, restitution };
  });
}

/**
 * @param {unknown} value
 * @param {string} field
 * @returns {Record<string, unknown>}
 */
function plainObject(value, field) {
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new PhysicsDefinitionError(field, 'must be an object');
  }
  return /** @type {Record<string, unknown>} */ (value);
}

/**
 * @param {Mover[]} list  from normalizeMovers
 * @returns {Movers}
 */
export function buildMovers(list) {
  const segCount = list.reduce((n, m) => n + m.segments.length, 0);
  const seg = new Float64Array(4 * segCount);
  const segOf = new Int32Array(segCount);
  const motion = new Float64Array(MOTION_STRIDE * list.length);
  const reach = new Float64Array(2 * segCount);
  const bound = new Float64Array(3 * list.length);
  let j = 0;
  let maxSpeed = 0;
  list.forEach((m, i) => {
    const o = MOTION_STRIDE * i;
    let far = 0;
    for (const s of m.segments) {
      seg.set(s, 4 * j);
      segOf[j] = i;
      if (m.kind === 'rotate') {
        const d1 = length(s[0] - m.ax, s[1] - m.ay);
        const d2 = length(s[2] - m.ax, s[3] - m.ay);
        reach[2 * j] = segmentDistance(s[0], s[1], s[2], s[3], m.ax, m.ay);
        reach[2 * j + 1] = max(d1, d2);
        far = max(far, d1, d2);
      }
      j++;
    }
    const omega = m.kind === 'rotate' ? TWO_PI / m.periodS : 0;
    const speed =
      m.kind === 'rotate'
        ? abs(omega) * far * SPEED_MARGIN
        : ((2 * sqrt(m.ax * m.ax + m.ay * m.ay)) / abs(m.periodS)) * SPEED_MARGIN;
    motion[o] = m.kind === 'rotate' ? ROTATE : SLIDE;
    motion[o + 1] = m.ax;
    motion[o + 2] = m.ay;
    motion[o + 3] = m.periodS;
    motion[o + 4] = m.phase;
    motion[o + 5] = m.restitution;
    motion[o + 6] = speed;
    motion[o + 7] = omega;
    maxSpeed = max(maxSpeed, speed);
    if (m.kind === 'rotate') {
      bound.set([m.ax, m.ay, far * SPEED_MARGIN], 3 * i);
    } else {
      // The parallelogram of each segment and its offset lies in the hull of the segments'
      // endpoints at both extreme poses, whose farthest point from any centre is one of them.
      const xs = m.segments.flatMap((q) => [q[0], q[2], q[0] + m.ax, q[2] + m.ax]);
      const ys = m.segments.flatMap((q) => [q[1], q[3], q[1] + m.ay, q[3] + m.ay]);
      const cx = 0.5 * (Math.min(...xs) + Math.max(...xs));
      const cy = 0.5 * (Math.min(...ys) + Math.max(...ys));
      let rr = 0;
      for (let k = 0; k < xs.length; k++) rr = max(rr, length(xs[k] - cx, ys[k] - cy));
      bound.set([cx, cy, rr * SPEED_MARGIN], 3 * i);
    }
  });
  return {
    count: list.length,
    segCount,
    seg,
    segOf,
    motion,
    reach,
    pose: new Float64Array(POSE_STRIDE * list.length),
    posed: new Float64Array(4 * segCount),
    bound,
    trig: new Float64Array(2),
    maxSpeed,
    holeT0: 0,
    ghost: new Uint8Array(list.length),
    turn: new Float64Array(list.length),
    theta: new Float64Array(segCount),
    dist: new Float64Array(segCount),
    found: new Float64Array(8),
  };
}

/**
 * @param {number} x
 * @param {number} y
 */
function length(x, y) {
  return sqrt(x * x + y * y);
}

/**
 * The triangle wave s(u) of a slide: 2 frac(u) while frac(u) < 1/2, 2 - 2 frac(u) after.
 * @param {number} u
 */
export function triangleWave(u) {
  const f = u - floor(u);
  return f < 0.5 ? 2 * f : 2 - 2 * f;
}

/**
 * Poses every mover at hole time tS (seconds): fills mv.pose and mv.posed.
 * @param {Movers} mv
 * @param {number} tS
 */
export function poseAt(mv, tS) {
  const { motion, pose, posed, seg, segOf, trig } = mv;
  for (let i = 0; i < mv.count; i++) {
    const o = MOTION_STRIDE * i;
    const p = POSE_STRIDE * i;
    const u = tS / motion[o + 3] + motion[o + 4];
    if (motion[o] === ROTATE) {
      trig[0] = u;
      sinCosTurnsIn(trig, 0);
      pose[p] = trig[1];
      pose[p + 1] = trig[0];
      pose[p + 2] = 0;
      pose[p + 3] = 0;
      pose[p + 4] = 0;
      pose[p + 5] = 0;
    } else {
      const f = u - floor(u);
      const s = f < 0.5 ? 2 * f : 2 - 2 * f;
      const rate = (f < 0.5 ? 2 : -2) / motion[o + 3];
      pose[p] = 1;
      pose[p + 1] = 0;
      pose[p + 2] = s * motion[o + 1];
      pose[p + 3] = s * motion[o + 2];
      pose[p + 4] = rate * motion[o + 1];
      pose[p + 5] = rate * motion[o + 2];
    }
  }
  for (let j = 0; j < mv.segCount; j++) {
    const i = segOf[j];
    const o = MOTION_STRIDE * i;
    const p = POSE_STRIDE * i;
    if (motion[o] === ROTATE) {
      const px = motion[o + 1];
      const py = motion[o + 2];
      const c = pose[p];
      const s = pose[p + 1];
      for (let e = 0; e < 4; e += 2) {
        const x = seg[4 * j + e] - px;
        const y = seg[4 * j + e + 1] - py;
        posed[4 * j + e] = px + x * c - y * s;
        posed[4 * j + e + 1] = py + x * s + y * c;
      }
    } else {
      posed[4 * j] = seg[4 * j] + pose[p + 2];
      posed[4 * j + 1] = seg[4 * j + 1] + pose[p + 3];
      posed[4 * j + 2] = seg[4 * j + 2] + pose[p + 2];
      posed[4 * j + 3] = seg[4 * j + 3] + pose[p + 3];
    }
  }
}

/**
 * The velocity (units/s) of mover i at the posed point (x, y), at the pose of the last poseAt,
 * into out[0], out[1].
 * @param {Movers} mv
 * @param {number} i
 * @param {number} x
 * @param {number} y
 * @param {Float64Array | number[]} out
 */
export function pointVelocity(mv, i, x, y, out) {
  const o = MOTION_STRIDE * i;
  const motion = mv.motion;
  if (motion[o] === ROTATE) {
    const omega = motion[o + 7];
    out[0] = -omega * (y - motion[o + 2]);
    out[1] = omega * (x - motion[o + 1]);
  } else {
    const p = POSE_STRIDE * i;
    out[0] = mv.pose[p + 4];
    out[1] = mv.pose[p + 5];
  }
}

/**
 * Whether mover i can ever come within r + margin of a ball centred at (x, y): the ball lies
 * in the area its segments sweep, grown by r + margin. Rotate: each segment sweeps the annulus
 * between its least and largest distance from the pivot; slide: the parallelogram of the
 * segment and its offset.
 * @param {Movers} mv
 * @param {number} i
 * @param {number} reachR  r + margin
 * @param {number} x
 * @param {number} y
 */
export function inSweptArea(mv, i, reachR, x, y) {
  const o = MOTION_STRIDE * i;
  const { motion, seg, segOf, reach } = mv;
  for (let j = 0; j < mv.segCount; j++) {
    if (segOf[j] !== i) continue;
    const ax = seg[4 * j];
    const ay = seg[4 * j + 1];
    const bx = seg[4 * j + 2];
    const by = seg[4 * j + 3];
    if (motion[o] === ROTATE) {
      const dx = x - motion[o + 1];
      const dy = y - motion[o + 2];
      const rho = sqrt(dx * dx + dy * dy);
      if (rho > reach[2 * j] - reachR && rho < reach[2 * j + 1] + reachR) return true;
    } else {
      const ox = motion[o + 1];
      const oy = motion[o + 2];
      // Inside the parallelogram a + s e + w o (0 <= s, w <= 1), or within reachR of an edge.
      const ex = bx - ax;
      const ey = by - ay;
      const det = ex * oy - ey * ox;
      if (det !== 0) {
        const rx = x - ax;
        const ry = y - ay;
        const s = (rx * oy - ry * ox) / det;
        const w = (ex * ry - ey * rx) / det;
        if (s >= 0 && s <= 1 && w >= 0 && w <= 1) return true;
      }
      if (
        segmentDistance(ax, ay, bx, by, x, y) < reachR ||
        segmentDistance(ax + ox, ay + oy, bx + ox, by + oy, x, y) < reachR ||
        segmentDistance(ax, ay, ax + ox, ay + oy, x, y) < reachR ||
        segmentDistance(bx, by, bx + ox, by + oy, x, y) < reachR
      ) {
        return true;
      }
    }
  }
  return false;
}

/**
 * The largest absolute coordinate any mover reaches (for the world's scale, tolerance.js).
 * @param {Mover[]} list
 */
export function moverExtent(list) {
  let e = 0;
  for (const m of list) {
    for (const s of m.segments) {
      if (m.kind === 'rotate') {
        const far = max(length(s[0] - m.ax, s[1] - m.ay), length(s[2] - m.ax, s[3] - m.ay));
        e = max(e, abs(m.ax) + far, abs(m.ay) + far);
      } else {
        for (const c of [s[0], s[2]]) e = max(e, abs(c), abs(c + m.ax));
        for (const c of [s[1], s[3]]) e = max(e, abs(c), abs(c + m.ay));
      }
    }
  }
  return e;
}

/**
 * Every mover's pose at hole time tS (for drawing, without allocating): mv.pose itself,
 * POSE_STRIDE numbers per mover, c s tx ty vx vy, so that a drawn point p of mover i is at
 * pivot + R(c, s)(p - pivot) + (tx, ty) (a slide's pivot is (0, 0)). Valid until the next pose.
 * @param {Movers} mv
 * @param {number} tS
 * @returns {Float64Array}
 */
export function moverPosesAt(mv, tS) {
  poseAt(mv, tS);
  return mv.pose;
}

/**
 * The segments of every mover at hole time tS, as [x1, y1, x2, y2] rows (for drawing and
 * tests; allocates).
 * @param {Movers} mv
 * @param {number} tS
 * @returns {number[][]}
 */
export function moverSegmentsAt(mv, tS) {
  poseAt(mv, tS);
  const out = [];
  for (let j = 0; j < mv.segCount; j++) out.push(Array.from(mv.posed.subarray(4 * j, 4 * j + 4)));
  return out;
}
