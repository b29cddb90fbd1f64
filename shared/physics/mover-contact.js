/**
 * Where the ball meets a mover (movers.js) in the swept solver: the time of impact by
 * conservative advancement, the kinematic impulse, and the pinch rule (docs/physics.md,
 * "Movers").
 *
 * Time of impact. Let d_j(t) = |c(t) - q_j(t)| - r, the gap between the ball (centre c, radius
 * r) and mover segment j (q_j its point nearest c). Each d_j is a minimum over the segment's
 * points p of |c - p| - r, and each of those changes no faster than |c'| + |p'|, so
 * |d_j(t) - d_j(t')| <= V |t - t'| with V = the ball's speed at the piece's start (it only
 * slows down within a piece) plus the largest speed bound of the movers (movers.js). Hence
 * if d_j(t) - theta_j = g > 0 for every j, no d_j falls below theta_j before t + g / V: a
 * bracket that is proved, not sampled. The advancement steps by that much from the piece's
 * start until some d_j is within tolLen and closing (a contact, to the length tolerance of the
 * static walls), the piece's end is passed (no contact), or CA_MAX_ITERATIONS steps have
 * been taken (then the piece ends there, with no contact: the solver starts a new piece from
 * that certified time; this only happens on near-tangent approaches).
 *
 * Relative bounds, which make a ball that moves with a mover cheap: a slide's points all move at
 * one velocity u until its next turn, so its gaps change no faster than |v - u| (plus what the
 * deceleration adds); a rotating mover's segments stand still in the frame turning with it,
 * where the ball's centre moves at w = v - u(c), so its gaps change no faster than |w| (which
 * grows no faster than a + |omega| |v|), and no faster than the part of w along a segment's
 * normal changes the distance from its line, a lower bound of the gap (docs/physics.md, "Time
 * of impact"). Each gap's proved time is the longest of the bounds'.
 *
 * A contact is a gap within tolLen that closes ((v - u) . n < 0). theta_j is 0 for a segment
 * more than tolLen away at the piece's start, so the ball never comes closer than r to it; a
 * segment touching (within tolLen) and not closing (just after an impact, or passing at a
 * tangent) gets theta_j = min(d_j, 0) - tolLen, room to advance, and is a contact again as soon
 * as it closes within tolLen. A contact found before the touch is moved to the touch (d_j = 0)
 * by refineHit.
 *
 * A piece whose whole path stays more than r + 2 tolLen from each mover's bounding circle
 * (movers.js) meets none: that check comes first, so a ball far from the movers costs two
 * point-to-segment distances per mover and piece, and no pose.
 *
 * Pushing. A ball that a mover pushes along while the ground slows it (a gate with a low k)
 * would meet it ever more often: after each impact it leaves at -k wn, the deceleration a
 * brings it back after 2 k |wn| / a, an inelastic collapse without end. So the separation
 * speed after a mover impact is at least sqrt(2 a h), h = PUSH_GAP_TOL_LENS tolLen: the ball
 * then rides ahead of the mover in hops of at most h (invisible), a / (2 sqrt(2 a h)) impacts
 * a second, instead of being passed through when the step's budget runs out.
 *
 * The pinch rule: walls always hold. An impulse can send the ball into a static wall, whose
 * contact the solver then resolves as any other; if the mover keeps closing (a ball caught
 * between a blade and a wall, or two movers), the ball stays held by the wall and the mover
 * comes to overlap it. A mover more than GHOST_DEPTH_TOL_LENS tolLen (2^-30 of the course,
 * about 1e-9) inside the ball at the start of a piece passes through it (a ghost for that
 * ball) until they are apart again (more than tolLen). The ball never crosses a wall, and
 * every step does bounded work, so it can neither tunnel out, hang, nor become NaN.
 */
import * as stateLayout from './state.js';
import { distanceIn, stopsWithin } from './kinematics.js';
import { segmentDistance } from './free-space.js';
import {
  inSweptArea,
  MOTION_STRIDE,
  POSE_STRIDE,
  ROTATE,
  SLIDE,
  SPEED_MARGIN,
  pointVelocity,
  poseAt,
} from './movers.js';

const { AA, AS, AT, AX, AY, SPEED, UX, UY, X, Y, ZONE_DECEL } = stateLayout;
const { abs, ceil, floor, max, min, sqrt } = Math;

/** The advancement's steps per piece before it hands a certified time back to the solver. */
export const CA_MAX_ITERATIONS = 64;
/** How deep (in tolLen) a mover may come into the ball before it passes through (above). */
export const GHOST_DEPTH_TOL_LENS = 1024;

/**
 * The gap a pushed ball may open in front of a mover, in tolLen (2^20 tolLen = 2^-20 of the
 * course, about 1e-6): the separation speed's floor is sqrt(2 a h) for this h (above).
 */
export const PUSH_GAP_TOL_LENS = 1048576;

/** moverToi's answers. */
export const MOVER_NONE = 0;
export const MOVER_HIT = 1;
export const MOVER_CLEAR = 2;

// mv.found's slots: the time, the segment, the normal towards the ball, the mover's velocity
// at the contact point.
const F_T = 0;
const F_SEG = 1;
const F_NX = 2;
const F_NY = 3;
const F_UX = 4;
const F_UY = 5;
// The ball's centre and speed at the time last evaluated.
const F_BX = 6;
const F_BY = 7;

/**
 * Whether any mover can reach a ball resting at (x, y): it lies in a swept area.
 * @param {import('./world.js').World} w
 * @param {number} x
 * @param {number} y
 */
export function moverCanReach(w, x, y) {
  const mv = /** @type {import('./movers.js').Movers} */ (w.movers);
  for (let i = 0; i < mv.count; i++) if (inSweptArea(mv, i, w.radius, x, y)) return true;
  return false;
}

/**
 * The ball's centre at shot time t into found[F_BX], found[F_BY]; its speed is returned. A
 * stationary ball stays at st[X], st[Y].
 * @param {Float64Array} st
 * @param {boolean} stationary
 * @param {number} t
 * @param {Float64Array} found
 */
function ballAt(st, stationary, t, found) {
  if (stationary) {
    found[F_BX] = st[X];
    found[F_BY] = st[Y];
    return 0;
  }
  const tau = t - st[AT];
  const sA = st[AS];
  const a = st[AA];
  const s = stopsWithin(sA, a, tau) ? (0.5 * sA * sA) / a : distanceIn(sA, a, tau);
  found[F_BX] = st[AX] + st[UX] * s;
  found[F_BY] = st[AY] + st[UY] * s;
  const v = sA - a * tau;
  return v > 0 ? v : 0;
}

/**
 * Poses the movers at shot time t and fills mv.dist with every segment's gap d_j (above).
 * @param {import('./movers.js').Movers} mv
 * @param {number} r
 * @param {number} t
 */
function gapsAt(mv, r, t) {
  poseAt(mv, mv.holeT0 + t);
  const { posed, dist, found } = mv;
  const x = found[F_BX];
  const y = found[F_BY];
  for (let j = 0; j < mv.segCount; j++) {
    const ax = posed[4 * j];
    const ay = posed[4 * j + 1];
    const ex = posed[4 * j + 2] - ax;
    const ey = posed[4 * j + 3] - ay;
    const f = max(0, min(1, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)));
    const dx = x - ax - f * ex;
    const dy = y - ay - f * ey;
    dist[j] = sqrt(dx * dx + dy * dy) - r;
  }
}

/**
 * The closing speed (v - u) . n of the ball against segment j at the current pose, with the
 * normal n (towards the ball) and u into found; negative when they close.
 * @param {import('./movers.js').Movers} mv
 * @param {number} j
 * @param {number} vx
 * @param {number} vy
 */
function closing(mv, j, vx, vy) {
  const { posed, found } = mv;
  const x = found[F_BX];
  const y = found[F_BY];
  const ax = posed[4 * j];
  const ay = posed[4 * j + 1];
  const ex = posed[4 * j + 2] - ax;
  const ey = posed[4 * j + 3] - ay;
  const f = max(0, min(1, ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey)));
  const qx = ax + f * ex;
  const qy = ay + f * ey;
  const dx = x - qx;
  const dy = y - qy;
  const m = sqrt(dx * dx + dy * dy);
  // A centre on the segment itself (only a ghost's) has no normal: the segment's own.
  const el = sqrt(ex * ex + ey * ey);
  const nx = m > 0 ? dx / m : -ey / el;
  const ny = m > 0 ? dy / m : ex / el;
  pointVelocity(mv, mv.segOf[j], qx, qy, mv.trig);
  found[F_UX] = mv.trig[0];
  found[F_UY] = mv.trig[1];
  found[F_NX] = nx;
  found[F_NY] = ny;
  return (vx - found[F_UX]) * nx + (vy - found[F_UY]) * ny;
}

/**
 * The first contact of the ball with a mover between shot times t0 and t1, along the ball's
 * current line of flight (its anchor, state.js), or with the ball standing still at st[X],
 * st[Y]. Returns MOVER_NONE (none before t1), MOVER_HIT (at mv.found[0], with the segment,
 * normal and mover velocity there) or MOVER_CLEAR (none before mv.found[0] < t1, where the
 * advancement stopped).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} t0
 * @param {number} t1
 * @param {boolean} stationary
 */
export function moverToi(w, st, t0, t1, stationary) {
  const mv = /** @type {import('./movers.js').Movers} */ (w.movers);
  const { dist, theta, ghost, segOf, found } = mv;
  const r = w.radius;
  const tolLen = w.tolLen;
  const ux = st[UX];
  const uy = st[UY];
  // The bounding circles first: the path from t0 to t1 is one straight stretch of the line.
  ballAt(st, stationary, t1, found);
  const x1 = found[F_BX];
  const y1 = found[F_BY];
  let speed = ballAt(st, stationary, t0, found);
  const bound = mv.bound;
  let near = false;
  for (let i = 0; i < mv.count; i++) {
    const d = segmentDistance(found[F_BX], found[F_BY], x1, y1, bound[3 * i], bound[3 * i + 1]);
    if (d > bound[3 * i + 2] + r + 2 * tolLen) ghost[i] = 0;
    else near = true;
  }
  if (!near) return MOVER_NONE;
  gapsAt(mv, r, t0);
  // Ghosts (the pinch rule): decided at the piece's start, from each mover's deepest gap.
  for (let i = 0; i < mv.count; i++) {
    let deepest = Infinity;
    for (let j = 0; j < mv.segCount; j++)
      if (segOf[j] === i && dist[j] < deepest) deepest = dist[j];
    if (deepest < -GHOST_DEPTH_TOL_LENS * tolLen) ghost[i] = 1;
    else if (ghost[i] === 1 && deepest > tolLen) ghost[i] = 0;
  }
  const vBound = speed + mv.maxSpeed;
  const decel = stationary ? 0 : st[AA];
  // Each slide's next turn (movers.js), less a margin for its rounding: before it, every point
  // of the slide moves at one velocity.
  const turn = mv.turn;
  for (let i = 0; i < mv.count; i++) turn[i] = slideTurnBefore(mv, i, t0);
  for (let j = 0; j < mv.segCount; j++) {
    if (ghost[segOf[j]] === 1) continue;
    if (dist[j] > tolLen) {
      theta[j] = 0;
    } else if (closing(mv, j, ux * speed, uy * speed) < 0) {
      found[F_T] = t0;
      found[F_SEG] = j;
      return MOVER_HIT;
    } else {
      theta[j] = min(dist[j], 0) - tolLen;
    }
  }
  let t = t0;
  for (let it = 0; it < CA_MAX_ITERATIONS; it++) {
    // The shortest time any gap is proved to last (below).
    let gap = Infinity;
    // A rotating mover's own numbers for the bounds below, made once an advance for all its
    // segments (a mover's segments are consecutive).
    let rotating = -1;
    let wx = 0;
    let wy = 0;
    let w0 = 0;
    let k = 0;
    let k2 = 0;
    for (let j = 0; j < mv.segCount; j++) {
      if (ghost[segOf[j]] === 1) continue;
      const d = dist[j];
      if (d <= tolLen) {
        const wn = closing(mv, j, ux * speed, uy * speed);
        if (wn < 0) {
          found[F_T] = t;
          found[F_SEG] = j;
          if (d > 0) refineHit(w, st, stationary, t, t1, d / -wn, j);
          return MOVER_HIT;
        }
        // Touching and not closing (after an impact, or passing at a tangent): the advance
        // goes on, with room to move of at least tolLen.
        const th = min(d, 0) - tolLen;
        if (th < theta[j]) theta[j] = th;
      }
      const g = d - theta[j];
      // The time this gap is proved to last: g / V in general; for a rotating mover, the
      // turning frame's (below); for a slide before its turn, g / (|v - u| + what the
      // deceleration can add over the piece), the relative speed.
      let step = g / vBound;
      const i = segOf[j];
      const o = MOTION_STRIDE * i;
      if (mv.motion[o] === ROTATE) {
        // In the frame turning with the mover the segment stands still and the ball's centre
        // moves at w = v - u(c) (u(c): the mover's velocity at the centre), so the gap changes
        // no faster than |w|; and |w| grows no faster than K = a + |omega| |v| (w' = v' -
        // omega J v, |v'| <= a). The gap falls by at most |w| h + K h^2 / 2 in time h: it is
        // proved to last while that stays below g.
        if (i !== rotating) {
          rotating = i;
          const omega = mv.motion[o + 7];
          wx = ux * speed + omega * (found[F_BY] - mv.motion[o + 2]);
          wy = uy * speed - omega * (found[F_BX] - mv.motion[o + 1]);
          w0 = sqrt(wx * wx + wy * wy) * SPEED_MARGIN;
          k = (decel + abs(omega) * speed) * SPEED_MARGIN;
          k2 = (k + abs(omega) * (w0 + k * (t1 - t))) * SPEED_MARGIN;
        }
        const root = w0 + sqrt(w0 * w0 + 2 * k * g);
        step = max(step, root > 0 ? (2 * g) / root : Infinity);
        // The segment's line, fixed in that frame too: the gap is at least the centre's
        // distance from it on its side, less r, which changes at the normal part of w, vn,
        // and whose rate changes no faster than the centre's acceleration in that frame,
        // |w' - omega J w| <= K + |omega| (|w| + K (t1 - t)) = K2. So it stays above
        // theta_j while (K2 h^2) / 2 - vn h < gl (gl: that distance less r, above theta_j).
        const ax = mv.posed[4 * j];
        const ay = mv.posed[4 * j + 1];
        const ex = mv.posed[4 * j + 2] - ax;
        const ey = mv.posed[4 * j + 3] - ay;
        const el = sqrt(ex * ex + ey * ey);
        let nx = -ey / el;
        let ny = ex / el;
        let side = (found[F_BX] - ax) * nx + (found[F_BY] - ay) * ny;
        if (side < 0) {
          nx = -nx;
          ny = -ny;
          side = -side;
        }
        const gl = side - r - theta[j];
        if (gl > 0) {
          const rawVn = wx * nx + wy * ny;
          // Rounded towards closing.
          const vn = rawVn >= 0 ? rawVn / SPEED_MARGIN : rawVn * SPEED_MARGIN;
          const disc = sqrt(vn * vn + 2 * k2 * gl);
          let lineStep;
          if (vn < 0) lineStep = (2 * gl) / (disc - vn);
          else lineStep = k2 > 0 ? (vn + disc) / k2 : Infinity;
          step = max(step, lineStep);
        }
      } else if (turn[i] > t) {
        const p = POSE_STRIDE * i;
        const rx = ux * speed - mv.pose[p + 4];
        const ry = uy * speed - mv.pose[p + 5];
        const slow = decel * (t1 - t);
        const rel = sqrt(rx * rx + ry * ry) + (slow < speed ? slow : speed);
        const relStep = rel > 0 ? g / rel : Infinity;
        step = max(step, min(relStep, turn[i] - t));
      }
      if (step < gap) gap = step;
    }
    if (gap === Infinity) return MOVER_NONE;
    const next = t + gap;
    if (next >= t1) return MOVER_NONE;
    if (!(next > t)) break;
    t = next;
    speed = ballAt(st, stationary, t, found);
    gapsAt(mv, r, t);
  }
  found[F_T] = t;
  return MOVER_CLEAR;
}

/**
 * Moves a contact found within tolLen of the touch (moverToi) to the touch itself: one Newton
 * step on the gap of segment j, whose derivative is the closing speed wn, so h = gap / -wn. A
 * contact declared up to tolLen early would take the normal of that earlier pose, off by about
 * tolLen (V / |wn|) / r radians where the mover's point slides by fast (a blade's tip passing
 * a ball); the step removes that to first order. It is kept only if it stays before t1, every
 * other gap stays above its theta by more than -tolLen, and the pair still closes; otherwise
 * the contact stays where it was found.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {boolean} stationary
 * @param {number} t
 * @param {number} t1
 * @param {number} h
 * @param {number} j
 */
function refineHit(w, st, stationary, t, t1, h, j) {
  const mv = /** @type {import('./movers.js').Movers} */ (w.movers);
  const { dist, theta, ghost, segOf, found } = mv;
  const tn = t + h;
  if (!(tn > t && tn < t1)) return;
  const speed = ballAt(st, stationary, tn, found);
  gapsAt(mv, w.radius, tn);
  let ok = closing(mv, j, st[UX] * speed, st[UY] * speed) < 0;
  for (let i = 0; ok && i < mv.segCount; i++) {
    if (ghost[segOf[i]] === 0 && dist[i] - theta[i] < -w.tolLen) ok = false;
  }
  if (ok) {
    found[F_T] = tn;
    found[F_SEG] = j;
    return;
  }
  const back = ballAt(st, stationary, t, found);
  gapsAt(mv, w.radius, t);
  closing(mv, j, st[UX] * back, st[UY] * back);
  found[F_T] = t;
  found[F_SEG] = j;
}

/**
 * The shot time, a little before slide i's next turn after t (a negative number for a rotating
 * mover): u = (holeT0 + t) / T + phase reaches the next half turn, less 2^-30 of the period
 * for the rounding of that computation, far above it.
 * @param {import('./movers.js').Movers} mv
 * @param {number} i
 * @param {number} t
 */
function slideTurnBefore(mv, i, t) {
  const o = MOTION_STRIDE * i;
  const motion = mv.motion;
  if (motion[o] !== SLIDE) return -1;
  const T = motion[o + 3];
  const u = (mv.holeT0 + t) / T + motion[o + 4];
  const next = T > 0 ? floor(2 * u + 1) / 2 : ceil(2 * u - 1) / 2;
  const T_abs = T > 0 ? T : -T;
  return (next - motion[o + 4]) * T - mv.holeT0 - T_abs * TURN_MARGIN;
}

/** The margin before a slide's turn, in periods (slideTurnBefore). */
const TURN_MARGIN = 1 / 1073741824;

/**
 * The kinematic impulse of the contact moverToi found (MOVER_HIT), on the ball at speed
 * st[SPEED] along (st[UX], st[UY]): v' = v - (1 + k)((v - u) . n) n (an infinitely heavy
 * wall moving at u), with the mover's own k, or 0 when `elastic` is false, and a separation
 * speed of at least sqrt(2 a h) (Pushing, above). Writes the new
 * direction and speed into st.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {boolean} elastic
 */
export function moverImpact(w, st, elastic) {
  const mv = /** @type {import('./movers.js').Movers} */ (w.movers);
  const found = mv.found;
  const j = found[F_SEG];
  const k = elastic ? mv.motion[MOTION_STRIDE * mv.segOf[j] + 5] : 0;
  const s = st[SPEED];
  const vx = st[UX] * s;
  const vy = st[UY] * s;
  const nx = found[F_NX];
  const ny = found[F_NY];
  const wn = (vx - found[F_UX]) * nx + (vy - found[F_UY]) * ny;
  // The separation speed, at least the floor (above): -wn k, or sqrt(2 a h).
  const floor = sqrt(2 * w.rollDecelPerS2 * st[ZONE_DECEL] * PUSH_GAP_TOL_LENS * w.tolLen);
  const sep = max(-wn * k, floor);
  const wx = vx + (sep - wn) * nx;
  const wy = vy + (sep - wn) * ny;
  const m = sqrt(wx * wx + wy * wy);
  st[SPEED] = m;
  if (m > 0) {
    st[UX] = wx / m;
    st[UY] = wy / m;
  }
}

/**
 * The time moverToi stopped at (MOVER_HIT or MOVER_CLEAR).
 * @param {import('./world.js').World} w
 */
export function moverTime(w) {
  return /** @type {import('./movers.js').Movers} */ (w.movers).found[F_T];
}
