/**
 * The swept solver on slopes (docs/physics.md, "Slopes" and "Slopes in the swept solver").
 *
 * While the surface under the centre has an acceleration g, the ball follows one of these
 * paths from its anchor (the last event; st[AX], st[AY], st[AT]), evaluated in closed form at
 * any time, so nothing accumulates from step to step:
 *   LINE   a straight line with a constant acceleration along it: down or up the slope (v
 *          parallel to g), or sliding along a wall's face (held: the wall takes g's normal
 *          part), p = A + u (V0 tau + alpha tau^2 / 2);
 *   CURVE  free motion, dv/dt = g - a v / |v|, in closed form (slope-flight.js);
 *   ROLL   rolling around a wall's end, pressed into it by g (roll.js).
 *
 * The first event along the path (a wall, a one-way wall, the cup, a teleporter, a zone edge,
 * the bounds, the end of the face slid along, the stop, the end of the step) is found by
 * conservative advancement: every obstacle has a gap f (its distance to the centre, less r
 * for walls) that changes along the path at the rate f' = grad f . v and whose second
 * derivative is at least -A, A a bound on the path's acceleration (|g| + a, or |alpha|).
 * So f(tau + d) >= f + f' d - A d^2 / 2, and the path cannot reach the obstacle before the
 * positive root d of that parabola: each iteration steps there, never past a contact, and
 * converges like Newton's method near a crossing. An obstacle is met when its gap is at most
 * the length tolerance while the path closes on it faster than DIR_TOL times the speed; a
 * gap that small while not closing counts as the length tolerance (so the path moves on, and
 * cannot come closer than r - tolLen). Far from everything, the free-space grid's lower bound
 * on the distance to any obstacle skips ahead without looking at any.
 */
import { cellAt } from './broadphase.js';
import * as queryLayout from './broadphase.js';
import { bumperImpact, kicked } from './bumpers.js';
import { capNormalValid, faceTouchSide } from './capsule.js';
import { nextStamp, resolveImpact, MAX_TOUCHING } from './contact.js';
import { insideCup, nearZoneEdge, zoneAt, ZONE_WATER } from './events.js';
import * as geometryLayout from './geometry.js';
import { ONE_WAY_STRIDE } from './one-way.js';
import { C_ASK, C_TSTOP, curveAt, curveBegin, curveSolve, CURVE_LENGTH } from './slope-flight.js';
import { rollAt, rollBegin, rollEnd, ROLL_LENGTH, R_TAU_MAX } from './roll.js';
import * as stateLayout from './state.js';
import { recordContact, recordEvent } from './state.js';
import * as tolerances from './tolerance.js';

const { SEG_STRIDE } = geometryLayout;
const { Q_AT_X, Q_AT_Y, Q_PX, Q_PY } = queryLayout;
const { DIR_TOL, REL_TOL } = tolerances;
const {
  AS,
  AT,
  AX,
  AY,
  EVENT_T,
  EVENT_TELEPORT,
  EVENT_ZONE,
  HELD,
  HOLED,
  IN_WATER,
  MODE,
  MOVING,
  OUT_OF_BOUNDS,
  RESTING,
  SPEED,
  T_NOW,
  UX,
  UY,
  X,
  Y,
  ZONE_DECEL,
  ZONE_GX,
  ZONE_GY,
  ZONE_STALE,
} = stateLayout;

// The only Math functions used here (docs/physics.md, determinism), bound once.
const { abs, floor, max, min, sqrt } = Math;

export const MODE_FLAT = 0;
export const MODE_LINE = 1;
export const MODE_CURVE = 2;
export const MODE_ROLL = 3;

/** What slopePiece returns when the step goes on with another piece. */
export const SLOPE_CONTINUE = -1;

/**
 * A bounce holds the ball (it slides) when the hop it would make lands within this time: its
 * speed off the wall at most -(g . n) SLIDE_HOP_S / 2 (docs/physics.md, "Slopes").
 */
export const SLIDE_HOP_S = 1 / 1024;

/** Iterations of one event search before it hands back where it got to. */
const MAX_SEARCH = 4096;

// What ends a path piece.
const EV_NONE = 0;
const EV_WALL = 1;
const EV_ONE_WAY = 2;
const EV_CUP = 3;
const EV_TELEPORT = 4;
const EV_ZONE = 5;
const EV_OUT = 6;
const EV_STOP = 7;
const EV_SLIDE_END = 8;
const EV_ROLL = 9;

// The line path (SlopeScratch.line).
const L_UX = 0;
const L_UY = 1;
const L_V0 = 2;
const L_ACC = 3;
const L_TSTOP = 4;
/** Time from the anchor at which a slide reaches the end of its face (Infinity if none). */
const L_TEND = 5;

/**
 * @typedef {{ curve: Float64Array, roll: Float64Array, line: Float64Array, at: Float64Array,
 *   end: Float64Array, probe: Float64Array, tau: Float64Array, segs: Int32Array, edges: Int32Array, eventTau: number,
 *   eventId: number, contacts: number, cupInside: boolean, left: number }}
 *   SlopeScratch
 *   contacts: the wall contacts of the last piece (0 or 1), for the step's elastic budget
 *   at, end: x y vx vy speed of the path at the search's current time and at its end
 *   segs, edges: the walls and zone edges near the piece (candidates of the search)
 *   left: the face a slide just left (not held again at its end), -1
 */

/**
 * @param {{ segCount: number }} walls
 * @param {number} edgeCount
 * @returns {SlopeScratch}
 */
export function buildSlopeScratch(walls, edgeCount) {
  return {
    curve: new Float64Array(CURVE_LENGTH),
    roll: new Float64Array(ROLL_LENGTH),
    line: new Float64Array(6),
    at: new Float64Array(5),
    end: new Float64Array(5),
    probe: new Float64Array(5),
    tau: new Float64Array(1),
    segs: new Int32Array(walls.segCount + 1),
    edges: new Int32Array(edgeCount + 1),
    eventTau: 0,
    eventId: -1,
    contacts: 0,
    cupInside: false,
    left: -1,
  };
}

/**
 * The surface under the centre into st[ZONE_DECEL], st[ZONE_GX], st[ZONE_GY], probing a
 * little ahead along the motion when the centre is on a zone edge. Returns whether it is
 * water.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
export function decideSurface(w, st) {
  const zg = /** @type {import('./events.js').ZoneGeometry} */ (w.zoneGeometry);
  const q = w.scratch.query;
  let x = st[X];
  let y = st[Y];
  if (nearZoneEdge(zg, w.tolLen, x, y)) {
    // On an edge: the ground the ball is moving onto, 64 tolerances ahead (down the slope
    // for a ball at rest).
    let ux = st[UX];
    let uy = st[UY];
    if (st[SPEED] === 0) {
      const gx = st[ZONE_GX];
      const gy = st[ZONE_GY];
      const G = sqrt(gx * gx + gy * gy);
      if (G > 0) {
        ux = gx / G;
        uy = gy / G;
      }
    }
    x += 64 * w.tolLen * ux;
    y += 64 * w.tolLen * uy;
  }
  q[Q_AT_X] = x;
  q[Q_AT_Y] = y;
  const zone = zoneAt(zg, q);
  st[ZONE_DECEL] = zg.found[0];
  st[ZONE_GX] = zg.found[1];
  st[ZONE_GY] = zg.found[2];
  st[ZONE_STALE] = 0;
  return zone === ZONE_WATER;
}

/**
 * Whether a ball at rest here would stay at rest (shot start): off slopes always; on a
 * slope when the force it feels is at most the surface's deceleration.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
export function staysAtRest(w, st) {
  const gx = st[ZONE_GX];
  const gy = st[ZONE_GY];
  if (gx === 0 && gy === 0) return true;
  return feltForce(w, st) <= w.rollDecelPerS2 * st[ZONE_DECEL];
}

/**
 * Advances the ball on a slope through one event, or to the end of the step.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} tEndS  the end of the step, shot time
 * @param {number} elasticLeft  contacts this step may still resolve elastically
 * @returns {number} SLOPE_CONTINUE, MOVING (the step is over), or the shot's end
 */
export function slopePiece(w, st, tEndS, elasticLeft) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  sl.contacts = 0;
  if (st[ZONE_STALE] !== 0) {
    if (decideSurface(w, st)) {
      st[EVENT_T] = st[T_NOW];
      return IN_WATER;
    }
    st[MODE] = MODE_FLAT;
    if (st[ZONE_GX] === 0 && st[ZONE_GY] === 0) {
      // Flat ground: the straight pieces of solver-swept.js go on from here, on a new line.
      st[stateLayout.AA] = NaN;
      return SLOPE_CONTINUE;
    }
  }
  if (st[MODE] === MODE_FLAT) {
    const begun = beginMotion(w, st);
    if (begun !== MOVING) {
      st[EVENT_T] = st[T_NOW];
      return begun;
    }
  }
  const tau0 = st[T_NOW] - st[AT];
  let tau1 = tEndS - st[AT];
  let limitKind = EV_NONE;
  const mode = st[MODE];
  if (mode === MODE_LINE) {
    const line = sl.line;
    if (line[L_TSTOP] <= tau1) {
      tau1 = line[L_TSTOP];
      limitKind = EV_STOP;
    }
    if (line[L_TEND] <= tau1) {
      tau1 = line[L_TEND];
      limitKind = EV_SLIDE_END;
    }
  } else if (mode === MODE_CURVE) {
    if (sl.curve[C_TSTOP] <= tau1) {
      tau1 = sl.curve[C_TSTOP];
      limitKind = EV_STOP;
    }
  } else {
    // Rolling: within its series' step, and up to the roll's own end (leaving, stopping,
    // reaching a face); past the step the ball anchors a new series (beginMotion).
    if (sl.roll[R_TAU_MAX] < tau1) tau1 = sl.roll[R_TAU_MAX];
    const end = rollEnd(sl.roll, w, tau0, tau1, sl.probe);
    if (end <= tau1) {
      tau1 = end;
      limitKind = EV_ROLL;
    }
  }
  let kind = findEvent(w, st, tau0, tau1);
  const tau = sl.eventTau;
  const at = sl.at;
  if (kind === EV_NONE && tau >= tau1) {
    kind = limitKind;
    // The end of the piece, already evaluated by the search.
    at.set(sl.end);
  } else {
    sl.tau[0] = tau;
    pathAt(w, st, at);
  }
  st[T_NOW] = st[AT] + tau;
  st[X] = at[0];
  st[Y] = at[1];
  setVelocity(st, at[2], at[3], at[4]);
  switch (kind) {
    case EV_NONE:
      if (st[T_NOW] >= tEndS) {
        st[T_NOW] = tEndS;
        return MOVING;
      }
      // The search ran out of iterations: go on from here.
      st[MODE] = MODE_FLAT;
      return SLOPE_CONTINUE;
    case EV_STOP: {
      st[SPEED] = 0;
      st[MODE] = MODE_FLAT;
      if (w.cup !== null && insideCup(w.cup, st[X], st[Y])) {
        st[EVENT_T] = st[T_NOW];
        return HOLED;
      }
      return SLOPE_CONTINUE;
    }
    case EV_CUP:
      st[SPEED] = 0;
      st[EVENT_T] = st[T_NOW];
      return HOLED;
    case EV_OUT:
      st[EVENT_T] = st[T_NOW];
      return OUT_OF_BOUNDS;
    case EV_ZONE:
      if (w.scratch.eventsOn) recordEvent(w, EVENT_ZONE, st[T_NOW], st[X], st[Y]);
      st[ZONE_STALE] = 1;
      st[MODE] = MODE_FLAT;
      return SLOPE_CONTINUE;
    case EV_TELEPORT: {
      const exit = /** @type {import('./teleports.js').Teleports} */ (w.teleports).exit;
      st[X] = exit[2 * sl.eventId];
      st[Y] = exit[2 * sl.eventId + 1];
      if (w.scratch.eventsOn) recordEvent(w, EVENT_TELEPORT, st[T_NOW], st[X], st[Y]);
      st[ZONE_STALE] = 1;
      st[MODE] = MODE_FLAT;
      return SLOPE_CONTINUE;
    }
    case EV_SLIDE_END:
      sl.left = st[HELD];
      st[MODE] = MODE_FLAT;
      return SLOPE_CONTINUE;
    case EV_ROLL:
      st[MODE] = MODE_FLAT;
      st[HELD] = -1;
      return SLOPE_CONTINUE;
    case EV_WALL:
    case EV_ONE_WAY:
      impact(w, st, kind === EV_ONE_WAY, elasticLeft > 0);
      recordContact(w, st);
      sl.contacts = 1;
      st[MODE] = MODE_FLAT;
      return SLOPE_CONTINUE;
    default:
      return SLOPE_CONTINUE;
  }
}

/**
 * Direction and speed from a velocity.
 * @param {Float64Array} st
 * @param {number} vx
 * @param {number} vy
 * @param {number} speed
 */
function setVelocity(st, vx, vy, speed) {
  if (speed > 0) {
    const n = sqrt(vx * vx + vy * vy);
    if (n > 0) {
      st[UX] = vx / n;
      st[UY] = vy / n;
    }
  }
  st[SPEED] = speed > 0 ? speed : 0;
}

/**
 * The impact at a contact, with the law of every wall (contact.js, bumpers.js); the
 * features touching are in scratch.normals and touchIds (gatherConstraints).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {boolean} oneWay  the contact is with a one-way wall alone (scratch.oneWayFound)
 * @param {boolean} elastic
 */
function impact(w, st, oneWay, elastic) {
  const sc = w.scratch;
  const ux = st[UX];
  const uy = st[UY];
  const io = sc.impact;
  const kick = sc.kick;
  if (oneWay) {
    const ow = /** @type {import('./one-way.js').OneWayWalls} */ (w.oneWay);
    const i = sc.oneWayFound[0];
    const nx = sc.oneWayNormal[0];
    const ny = sc.oneWayNormal[1];
    const k = elastic ? ow.k[i] : 0;
    const un = ux * nx + uy * ny;
    kick[0] = elastic ? ow.u[i] * nx : 0;
    kick[1] = elastic ? ow.u[i] * ny : 0;
    kicked(st[SPEED], ux - (1 + k) * un * nx, uy - (1 + k) * un * ny, kick, w.maxBumperSpeed, io);
  } else {
    const n = sc.wallTouching;
    io[0] = ux;
    io[1] = uy;
    if (w.bumpers === null) {
      io[2] = elastic ? w.restitution : 0;
      resolveImpact(sc.normals, n, io);
      io[2] *= st[SPEED];
    } else {
      bumperImpact(w.bumpers, sc.normals, sc.touchIds, n, ux, uy, io, kick);
      if (!elastic) {
        io[2] = 0;
        kick[0] = 0;
        kick[1] = 0;
      }
      resolveImpact(sc.normals, n, io);
      kicked(st[SPEED] * io[2], io[0], io[1], kick, w.maxBumperSpeed, io);
    }
  }
  st[UX] = io[0];
  st[UY] = io[1];
  st[SPEED] = io[2] > 0 ? io[2] : 0;
}

/**
 * Every wall feature and one-way wall touching the ball at (x, y): unit normals (towards the
 * ball) into scratch.normals, feature ids into scratch.touchIds (faces i, wall ends segCount +
 * v, one-way walls -2 - j); the walls' own count into scratch.wallTouching, which come first.
 * Returns the count.
 * @param {import('./world.js').World} w
 * @param {number} px
 * @param {number} py
 */
function gatherConstraints(w, px, py) {
  const sc = w.scratch;
  const out = sc.normals;
  const ids = sc.touchIds;
  let count = 0;
  const r = w.radius;
  const tolLen = w.tolLen;
  const reach = r + tolLen;
  const cell = cellAt(w.wallGrid, px, py);
  if (cell >= 0) {
    const { seg, segVert, vertXY, vertCap, segCount } = w.walls;
    const vertStamp = sc.vertStamp;
    const stamp = nextStamp(w);
    const { cellStart, cellItems } = w.wallGrid;
    for (let k = cellStart[cell], end = cellStart[cell + 1]; k < end && count < MAX_TOUCHING; k++) {
      const i = cellItems[k];
      const o = i * SEG_STRIDE;
      if (abs(seg[o + 4] * px + seg[o + 5] * py + seg[o + 6]) > reach) continue;
      const side = faceTouchSide(seg, i, r, tolLen, px, py);
      if (side !== 0) {
        out[2 * count] = side * seg[o + 4];
        out[2 * count + 1] = side * seg[o + 5];
        ids[count] = i;
        count++;
      }
      for (let e = 0; e < 2 && count < MAX_TOUCHING; e++) {
        const v = segVert[2 * i + e];
        if (vertStamp[v] === stamp || vertCap[v] === 0) continue;
        vertStamp[v] = stamp;
        const mx = px - vertXY[2 * v];
        const my = py - vertXY[2 * v + 1];
        const dist = sqrt(mx * mx + my * my);
        if (dist > reach || dist === 0) continue;
        out[2 * count] = mx / dist;
        out[2 * count + 1] = my / dist;
        if (capNormalValid(w, v, out, count)) {
          ids[count] = segCount + v;
          count++;
        }
      }
    }
  }
  sc.wallTouching = count;
  const ow = w.oneWay;
  if (ow !== null) {
    const g = ow.seg;
    for (let j = 0; j < ow.count && count < MAX_TOUCHING; j++) {
      const o = ONE_WAY_STRIDE * j;
      const nx = g[o + 6];
      const ny = g[o + 7];
      const d0 = (px - g[o]) * nx + (py - g[o + 1]) * ny;
      if (d0 <= 0 || d0 > reach) continue;
      const lambda = (px - g[o]) * g[o + 4] + (py - g[o + 1]) * g[o + 5];
      let mx = nx;
      let my = ny;
      if (lambda < 0 || lambda > g[o + 8]) {
        const e = lambda < 0 ? 0 : 2;
        const cx = px - g[o + e];
        const cy = py - g[o + e + 1];
        const m = sqrt(cx * cx + cy * cy);
        if (m > reach || m === 0) continue;
        mx = cx / m;
        my = cy / m;
      }
      out[2 * count] = mx;
      out[2 * count + 1] = my;
      ids[count] = -2 - j;
      count++;
    }
  }
  return count;
}

/**
 * The force (per unit mass) a ball at rest at its position feels from the slope: g projected
 * onto the cone of directions the walls it touches let it move in (contact.js's projection);
 * the direction into scratch.impact[0..1], the magnitude returned.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
function feltForce(w, st) {
  const gx = st[ZONE_GX];
  const gy = st[ZONE_GY];
  const G = sqrt(gx * gx + gy * gy);
  if (G === 0) return 0;
  const n = gatherConstraints(w, st[X], st[Y]);
  const io = w.scratch.impact;
  io[0] = gx / G;
  io[1] = gy / G;
  io[2] = 0;
  if (n === 0) {
    io[2] = 1;
    return G;
  }
  resolveImpact(w.scratch.normals, n, io);
  return G * io[2];
}

/**
 * Starts a path from the ball's position, velocity and surface: at rest, held against a
 * wall, or free. Returns MOVING, or RESTING when the ball stays at rest.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
function beginMotion(w, st) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const gx = st[ZONE_GX];
  const gy = st[ZONE_GY];
  const aEff = w.rollDecelPerS2 * st[ZONE_DECEL];
  const speed = st[SPEED];
  st[HELD] = -1;
  if (speed > 0) {
    // Which of the features touching hold the ball (pressed by g, leaving slower than a hop).
    const n = gatherConstraints(w, st[X], st[Y]);
    const normals = w.scratch.normals;
    const ids = w.scratch.touchIds;
    const vx = st[UX] * speed;
    const vy = st[UY] * speed;
    let held = -1;
    let hx = 0;
    let hy = 0;
    let several = false;
    for (let i = 0; i < n; i++) {
      const nx = normals[2 * i];
      const ny = normals[2 * i + 1];
      const gn = gx * nx + gy * ny;
      if (!(gn < 0) || ids[i] === sl.left) continue;
      if (vx * nx + vy * ny > -gn * SLIDE_HOP_S * 0.5) continue;
      if (held < 0) {
        held = i;
        hx = nx;
        hy = ny;
      } else if (hx * nx + hy * ny < 1 - DIR_TOL) {
        several = true;
      } else if (ids[i] >= 0 && ids[i] < w.walls.segCount && ids[held] >= w.walls.segCount) {
        // The same normal twice (a face and its end, or two pieces of one straight wall):
        // hold by a face.
        held = i;
      }
    }
    sl.left = -1;
    if (held >= 0 && !several) {
      const id = ids[held];
      const vn = vx * hx + vy * hy;
      const tx = vx - vn * hx;
      const ty = vy - vn * hy;
      const vt = sqrt(tx * tx + ty * ty);
      if (id >= w.walls.segCount && vt > 0) {
        // A wall's end: roll around it while g presses the ball on (N >= 0), else leave it.
        if (-(gx * hx + gy * hy) * w.radius >= vt * vt) {
          rollBegin(sl.roll, w, st, id - w.walls.segCount, tx / vt, ty / vt, vt, aEff);
          st[MODE] = MODE_ROLL;
          st[HELD] = id;
          anchorPath(st, vt);
          return MOVING;
        }
        return beginFree(w, st, vx, vy, speed, aEff);
      }
      if (vt > 0) {
        beginLine(w, st, tx / vt, ty / vt, vt, aEff, id);
        return MOVING;
      }
    } else if (!several) {
      return beginFree(w, st, vx, vy, speed, aEff);
    }
  }
  sl.left = -1;
  // At rest (or stopped by several walls at once): the force it feels decides.
  st[SPEED] = 0;
  const felt = feltForce(w, st);
  if (!(felt > aEff)) return RESTING;
  const io = w.scratch.impact;
  const dx = io[0];
  const dy = io[1];
  // Along a face it touches, or free (straight down the slope: then the direction is g's).
  const n = gatherConstraints(w, st[X], st[Y]);
  const normals = w.scratch.normals;
  const ids = w.scratch.touchIds;
  for (let i = 0; i < n; i++) {
    const dn = dx * normals[2 * i] + dy * normals[2 * i + 1];
    if (abs(dn) > DIR_TOL) continue;
    const id = ids[i];
    if (id >= w.walls.segCount) {
      rollBegin(sl.roll, w, st, id - w.walls.segCount, dx, dy, 0, aEff);
      st[MODE] = MODE_ROLL;
      st[HELD] = id;
      anchorPath(st, 0);
      return MOVING;
    }
    beginLineFromRest(w, st, dx, dy, felt - aEff, id);
    return MOVING;
  }
  beginLineFromRest(w, st, dx, dy, felt - aEff, -1);
  return MOVING;
}

/**
 * @param {Float64Array} st
 * @param {number} speed
 */
function anchorPath(st, speed) {
  st[AX] = st[X];
  st[AY] = st[Y];
  st[AS] = speed;
  st[AT] = st[T_NOW];
  st[SPEED] = speed;
}

/**
 * Free motion from the current position with velocity (vx, vy): the curve, or a straight
 * line when the velocity is along g.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} vx
 * @param {number} vy
 * @param {number} speed
 * @param {number} aEff
 */
function beginFree(w, st, vx, vy, speed, aEff) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const ux = vx / speed;
  const uy = vy / speed;
  const gx = st[ZONE_GX];
  const gy = st[ZONE_GY];
  if (curveBegin(sl.curve, st[X], st[Y], ux, uy, speed, gx, gy, aEff)) {
    st[MODE] = MODE_CURVE;
    st[UX] = ux;
    st[UY] = uy;
    anchorPath(st, speed);
    return MOVING;
  }
  const G = sqrt(gx * gx + gy * gy);
  const along = ux * gx + uy * gy >= 0 ? G : -G;
  beginLine(w, st, ux, uy, speed, aEff, -1);
  sl.line[L_ACC] = along - aEff;
  sl.line[L_TSTOP] = along - aEff < 0 ? speed / (aEff - along) : Infinity;
  return MOVING;
}

/**
 * A straight path from the current position along (ux, uy) at speed v0, sliding along the
 * face `held` (-1: not held), accelerating at g . u - aEff.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} ux
 * @param {number} uy
 * @param {number} v0
 * @param {number} aEff
 * @param {number} held
 */
function beginLine(w, st, ux, uy, v0, aEff, held) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const line = sl.line;
  const acc = ux * st[ZONE_GX] + uy * st[ZONE_GY] - aEff;
  line[L_UX] = ux;
  line[L_UY] = uy;
  line[L_V0] = v0;
  line[L_ACC] = acc;
  line[L_TSTOP] = acc < 0 ? v0 / -acc : Infinity;
  line[L_TEND] = held >= 0 ? slideEndTime(w, st, held, ux, uy, v0, acc) : Infinity;
  st[MODE] = MODE_LINE;
  st[HELD] = held;
  st[UX] = ux;
  st[UY] = uy;
  anchorPath(st, v0);
}

/**
 * A straight path from rest along the felt force's direction (dx, dy), accelerating at acc.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} dx
 * @param {number} dy
 * @param {number} acc
 * @param {number} held
 */
function beginLineFromRest(w, st, dx, dy, acc, held) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const line = sl.line;
  line[L_UX] = dx;
  line[L_UY] = dy;
  line[L_V0] = 0;
  line[L_ACC] = acc;
  line[L_TSTOP] = Infinity;
  line[L_TEND] = held >= 0 ? slideEndTime(w, st, held, dx, dy, 0, acc) : Infinity;
  st[MODE] = MODE_LINE;
  st[HELD] = held;
  st[UX] = dx;
  st[UY] = dy;
  anchorPath(st, 0);
}

/**
 * Time from now at which a ball sliding along the face `held` (a wall face, or a one-way
 * wall -2 - j) along u reaches the face's end: where the foot of its centre leaves the
 * segment. Infinity if it stops first.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} held
 * @param {number} ux
 * @param {number} uy
 * @param {number} v0
 * @param {number} acc
 */
function slideEndTime(w, st, held, ux, uy, v0, acc) {
  let x1;
  let y1;
  let tx;
  let ty;
  let len;
  if (held >= 0) {
    const seg = w.walls.seg;
    const o = held * SEG_STRIDE;
    x1 = seg[o];
    y1 = seg[o + 1];
    tx = seg[o + 7];
    ty = seg[o + 8];
    len = seg[o + 9];
  } else {
    const g = /** @type {import('./one-way.js').OneWayWalls} */ (w.oneWay).seg;
    const o = ONE_WAY_STRIDE * (-2 - held);
    x1 = g[o];
    y1 = g[o + 1];
    tx = g[o + 4];
    ty = g[o + 5];
    len = g[o + 8];
  }
  const foot = (st[X] - x1) * tx + (st[Y] - y1) * ty;
  const along = ux * tx + uy * ty;
  const dist = along > 0 ? len - foot : foot;
  if (!(dist > 0)) return 0;
  // v0 tau + acc tau^2 / 2 = dist, without cancellation.
  const radicand = v0 * v0 + 2 * acc * dist;
  if (radicand < 0) return Infinity;
  const root = sqrt(radicand);
  if (v0 + root === 0) return Infinity;
  return (2 * dist) / (v0 + root);
}

/**
 * The path's position and velocity tau = sl.tau[0] seconds after its anchor, into out (x y
 * vx vy speed). The time comes in through the array, not as an argument: a double that crosses
 * a call the engine does not inline is boxed (state.js).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {Float64Array} out
 */
function pathAt(w, st, out) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const tau = sl.tau[0];
  const mode = st[MODE];
  if (mode === MODE_LINE) {
    const line = sl.line;
    const t = min(tau, line[L_TSTOP]);
    const v0 = line[L_V0];
    const acc = line[L_ACC];
    const s = t * (v0 + 0.5 * acc * t);
    let v = v0 + acc * t;
    if (!(v > 0) || t >= line[L_TSTOP]) v = 0;
    out[0] = st[AX] + line[L_UX] * s;
    out[1] = st[AY] + line[L_UY] * s;
    out[2] = line[L_UX] * v;
    out[3] = line[L_UY] * v;
    out[4] = v;
  } else if (mode === MODE_CURVE) {
    sl.curve[C_ASK] = tau;
    curveSolve(sl.curve);
    curveAt(sl.curve, out);
  } else {
    rollAt(sl.roll, tau, out);
  }
}

/**
 * The safe advance of conservative advancement: the positive root d of
 * f + fp d - A d^2 / 2 = 0 (Infinity when the gap never closes).
 * @param {number} f
 * @param {number} fp
 * @param {number} A
 */
function advance(f, fp, A) {
  if (A > 0) {
    const root = sqrt(fp * fp + 2 * A * f);
    return fp < 0 ? (2 * f) / (root - fp) : (fp + root) / A;
  }
  return fp < 0 ? f / -fp : Infinity;
}

/**
 * The first event along the path from tau0 to tau1 (times from the anchor): returns its kind
 * (EV_NONE when none comes before tau1) with its time in sl.eventTau and, for a teleporter,
 * its index in sl.eventId; for a wall, the touching features in scratch (gatherConstraints).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 * @param {number} tau0
 * @param {number} tau1
 */
function findEvent(w, st, tau0, tau1) {
  const sl = /** @type {SlopeScratch} */ (w.slope);
  const sc = w.scratch;
  const at = sl.at;
  const tolLen = w.tolLen;
  const r = w.radius;
  sl.tau[0] = tau1;
  pathAt(w, st, sl.end);
  // Where the piece starts is the ball's state (the anchor, or the end of the last piece).
  at[0] = st[X];
  at[1] = st[Y];
  at[2] = st[UX] * st[SPEED];
  at[3] = st[UY] * st[SPEED];
  at[4] = st[SPEED];
  // Along every path here the speed is largest at one of the ends (its rate of change only
  // grows along the path), and the acceleration is at most |g| + a (|alpha| on a line).
  const vMax = max(at[4], sl.end[4], 0);
  const mode = st[MODE];
  const gx = st[ZONE_GX];
  const gy = st[ZONE_GY];
  const aEff = w.rollDecelPerS2 * st[ZONE_DECEL];
  const aMax =
    mode === MODE_LINE
      ? abs(sl.line[L_ACC])
      : sqrt(gx * gx + gy * gy) + aEff + (mode === MODE_ROLL ? (vMax * vMax) / r : 0);
  const held = st[HELD];
  const heldSeg = held >= 0 && held < w.walls.segCount ? held : -1;
  const heldVert = held >= w.walls.segCount ? held - w.walls.segCount : -1;
  const q = sc.query;
  const cellH = w.wallGrid.h;
  const cup = w.cup;
  const captureSpeed = w.captureSpeed;
  // Inside the cup and too fast at the start?
  sl.cupInside = false;
  if (cup !== null) {
    const mx = at[0] - cup.x;
    const my = at[1] - cup.y;
    const m = sqrt(mx * mx + my * my);
    sl.cupInside = m < cup.r || (m - cup.r <= tolLen && mx * at[2] + my * at[3] < 0);
  }
  let tau = tau0;
  let segCount = 0;
  let edgeCount = 0;
  let subEnd = tau0;
  for (let iter = 0; iter < MAX_SEARCH; iter++) {
    if (tau >= tau1) {
      sl.eventTau = tau1;
      return EV_NONE;
    }
    if (tau >= subEnd) {
      // A new sub-piece: skip through free space, else list what is near.
      if (w.eventFree !== null && vMax > 0) {
        q[Q_PX] = at[0];
        q[Q_PY] = at[1];
        const cell = cellAt(w.freeGrid, at[0], at[1]);
        const free = cell >= 0 ? w.eventFree[cell] : -1;
        if (free >= vMax * (tau1 - tau)) {
          sl.eventTau = tau1;
          return EV_NONE;
        }
        if (free > 0.125 * cellH) {
          tau += free / vMax;
          sl.tau[0] = tau;
          pathAt(w, st, at);
          continue;
        }
      }
      subEnd = vMax > 0 ? min(tau1, tau + cellH / vMax) : tau1;
      const reach = vMax * (subEnd - tau);
      segCount = listSegments(w, sl, at[0], at[1], reach);
      edgeCount = w.zoneGeometry !== null ? listEdges(w, sl, at[0], at[1], reach) : 0;
    }
    const px = at[0];
    const py = at[1];
    const vx = at[2];
    const vy = at[3];
    const speed = at[4];
    const closing = -DIR_TOL * speed;
    let step = subEnd - tau;
    let found = EV_NONE;

    // The cup: holed at the first moment inside at most the capture speed.
    if (cup !== null) {
      const mx = px - cup.x;
      const my = py - cup.y;
      const m = sqrt(mx * mx + my * my);
      if (sl.cupInside) {
        if (speed <= captureSpeed * (1 + REL_TOL)) {
          sl.eventTau = tau;
          return EV_CUP;
        }
        // Until it leaves (f = (R^2 - m^2) / 2R, whose second derivative is at least
        // -(A + V^2 / R)), or its speed falls to the capture speed (the speed is convex in
        // time along these paths, so its tangent is a lower bound).
        const fOut = (cup.r * cup.r - m * m) / (2 * cup.r);
        const fpOut = -(mx * vx + my * vy) / cup.r;
        if (fOut <= tolLen && fpOut < closing) {
          sl.cupInside = false;
        } else {
          step = min(step, advance(max(fOut, tolLen), fpOut, aMax + (vMax * vMax) / cup.r));
          const dv = (vx * gx + vy * gy) / (speed > 0 ? speed : 1) - aEff;
          if (dv < 0 && mode !== MODE_ROLL) step = min(step, (speed - captureSpeed) / -dv);
          else if (mode === MODE_ROLL) step = min(step, advance(speed - captureSpeed, dv, aMax));
        }
      } else {
        const f = m - cup.r;
        const fp = m > 0 ? (mx * vx + my * vy) / m : -speed;
        if (f <= tolLen && fp < closing) {
          if (speed <= captureSpeed) {
            sl.eventTau = tau;
            return EV_CUP;
          }
          sl.cupInside = true;
          continue;
        }
        step = min(step, advance(max(f, tolLen), fp, aMax));
      }
    }

    // Walls: the gap to each segment's capsule.
    const seg = w.walls.seg;
    for (let k = 0; k < segCount; k++) {
      const i = sl.segs[k];
      if (i === heldSeg) continue;
      const o = i * SEG_STRIDE;
      const foot = seg[o + 7] * (px - seg[o]) + seg[o + 8] * (py - seg[o + 1]);
      let cx;
      let cy;
      if (foot <= 0) {
        cx = px - seg[o];
        cy = py - seg[o + 1];
      } else if (foot >= seg[o + 9]) {
        cx = px - seg[o + 2];
        cy = py - seg[o + 3];
      } else {
        const d = seg[o + 4] * px + seg[o + 5] * py + seg[o + 6];
        cx = d * seg[o + 4];
        cy = d * seg[o + 5];
      }
      const dist = sqrt(cx * cx + cy * cy);
      if (heldVert >= 0 && dist <= r + tolLen && isIncident(w, i, heldVert)) continue;
      const f = dist - r;
      const fp = dist > 0 ? (cx * vx + cy * vy) / dist : -speed;
      if (f <= tolLen && fp < closing) {
        if (found === EV_NONE && wallContact(w, px, py, vx, vy, closing)) found = EV_WALL;
        continue;
      }
      step = min(step, advance(max(f, tolLen), fp, aMax));
    }
    if (found !== EV_NONE) {
      sl.eventTau = tau;
      return found;
    }

    // One-way walls, from their stopping side.
    const ow = w.oneWay;
    if (ow !== null) {
      const g = ow.seg;
      for (let j = 0; j < ow.count; j++) {
        if (held === -2 - j) continue;
        const o = ONE_WAY_STRIDE * j;
        const nx = g[o + 6];
        const ny = g[o + 7];
        const d0 = (px - g[o]) * nx + (py - g[o + 1]) * ny;
        if (d0 <= 0) continue;
        const foot = (px - g[o]) * g[o + 4] + (py - g[o + 1]) * g[o + 5];
        let cx = d0 * nx;
        let cy = d0 * ny;
        if (foot <= 0 || foot >= g[o + 8]) {
          const e = foot <= 0 ? 0 : 2;
          cx = px - g[o + e];
          cy = py - g[o + e + 1];
        }
        const dist = sqrt(cx * cx + cy * cy);
        const f = dist - r;
        const fp = dist > 0 ? (cx * vx + cy * vy) / dist : -speed;
        if (f <= tolLen && fp < closing && vx * nx + vy * ny < closing) {
          sc.oneWayFound[0] = j;
          sc.oneWayNormal[0] = cx / dist;
          sc.oneWayNormal[1] = cy / dist;
          sl.eventTau = tau;
          return EV_ONE_WAY;
        }
        step = min(step, advance(max(f, tolLen), fp, aMax));
      }
    }

    // Teleporters: entering an entry circle from outside.
    const tp = w.teleports;
    if (tp !== null) {
      const e = tp.entry;
      for (let j = 0; j < tp.count; j++) {
        const mx = px - e[3 * j];
        const my = py - e[3 * j + 1];
        const m = sqrt(mx * mx + my * my);
        const f = m - e[3 * j + 2];
        if (f < -tolLen) continue;
        const fp = m > 0 ? (mx * vx + my * vy) / m : -speed;
        if (f <= tolLen && fp < closing) {
          sl.eventId = j;
          sl.eventTau = tau;
          return EV_TELEPORT;
        }
        step = min(step, advance(max(f, tolLen), fp, aMax));
      }
    }

    // Zone edges: crossing one.
    if (edgeCount > 0) {
      const edge = /** @type {import('./events.js').ZoneGeometry} */ (w.zoneGeometry).edge;
      for (let k = 0; k < edgeCount; k++) {
        const o = 4 * sl.edges[k];
        const ax = edge[o];
        const ay = edge[o + 1];
        const ex = edge[o + 2] - ax;
        const ey = edge[o + 3] - ay;
        let t = ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey);
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        const cx = px - ax - t * ex;
        const cy = py - ay - t * ey;
        const f = sqrt(cx * cx + cy * cy);
        // On the edge (just crossed it): leaving it.
        const fp = f > 0 ? (cx * vx + cy * vy) / f : speed;
        // An edge within tolLen of where the piece starts is the one it starts on (crossed
        // by the event that began it): the surface beyond it is already decided.
        if (f <= tolLen && fp < closing && tau > tau0) {
          sl.eventTau = tau;
          return EV_ZONE;
        }
        // Aimed at half the tolerance short of the edge, so that rounding cannot carry the
        // centre across it unseen (the gap is unsigned).
        step = min(step, advance(max(f - 0.5 * tolLen, 0.5 * tolLen), fp, aMax));
      }
    }

    // The bounds: each side a line.
    const b = w.bounds;
    if (b !== null) {
      if (
        boundHit(px - b.minX, vx, closing, tolLen) ||
        boundHit(b.maxX - px, -vx, closing, tolLen) ||
        boundHit(py - b.minY, vy, closing, tolLen) ||
        boundHit(b.maxY - py, -vy, closing, tolLen)
      ) {
        sl.eventTau = tau;
        return EV_OUT;
      }
      step = min(
        step,
        advance(max(px - b.minX, tolLen), vx, aMax),
        advance(max(b.maxX - px, tolLen), -vx, aMax),
        advance(max(py - b.minY, tolLen), vy, aMax),
        advance(max(b.maxY - py, tolLen), -vy, aMax),
      );
    }

    tau = min(tau + step, subEnd);
    sl.tau[0] = tau;
    pathAt(w, st, at);
  }
  sl.eventTau = tau;
  return EV_NONE;
}

/**
 * Whether the ball leaves the bounds across one side: the gap to it is at most tolLen and
 * closes faster than the threshold.
 * @param {number} gap
 * @param {number} rate  the gap's rate of change
 * @param {number} closing  -DIR_TOL times the speed
 * @param {number} tolLen
 */
function boundHit(gap, rate, closing, tolLen) {
  return gap <= tolLen && rate < closing;
}

/**
 * Whether segment i ends at vertex v (the wall end a ball rolls around).
 * @param {import('./world.js').World} w
 * @param {number} i
 * @param {number} v
 */
function isIncident(w, i, v) {
  const sv = w.walls.segVert;
  return sv[2 * i] === v || sv[2 * i + 1] === v;
}

/**
 * A contact with the walls at (px, py): gathers the features touching (gatherConstraints)
 * and whether the ball closes on any of them.
 * @param {import('./world.js').World} w
 * @param {number} px
 * @param {number} py
 * @param {number} vx
 * @param {number} vy
 * @param {number} closing
 */
function wallContact(w, px, py, vx, vy, closing) {
  gatherConstraints(w, px, py);
  const n = w.scratch.wallTouching;
  const normals = w.scratch.normals;
  for (let i = 0; i < n; i++) {
    if (vx * normals[2 * i] + vy * normals[2 * i + 1] < closing) return true;
  }
  return false;
}

/**
 * Lists into sl.segs the walls whose capsules may be within `reach` of (x, y): those of the
 * wall grid's cells that the square around it overlaps. Returns their number.
 * @param {import('./world.js').World} w
 * @param {SlopeScratch} sl
 * @param {number} x
 * @param {number} y
 * @param {number} reach
 */
function listSegments(w, sl, x, y, reach) {
  if (w.walls.segCount === 0) return 0;
  return listNear(w.wallGrid, w.scratch.segStamp, nextStamp(w), x, y, reach, sl.segs);
}

/**
 * Lists into sl.edges the zone edges near (x, y), as listSegments does for walls.
 * @param {import('./world.js').World} w
 * @param {SlopeScratch} sl
 * @param {number} x
 * @param {number} y
 * @param {number} reach
 */
function listEdges(w, sl, x, y, reach) {
  const grid = /** @type {import('./events.js').ZoneGeometry} */ (w.zoneGeometry).grid;
  return listNear(grid, w.scratch.edgeStamp, nextStamp(w), x, y, reach, sl.edges);
}

/**
 * The items of a grid's cells that the square of half-side `reach` around (x, y) overlaps,
 * each once (marked with `stamp`), into `out`. Returns their number.
 * @param {import('./broadphase.js').Grid} grid
 * @param {Uint32Array} marks
 * @param {number} stamp
 * @param {number} x
 * @param {number} y
 * @param {number} reach
 * @param {Int32Array} out
 */
function listNear(grid, marks, stamp, x, y, reach, out) {
  const ix0 = max(0, floor((x - reach - grid.x0) * grid.invH));
  const ix1 = min(grid.nx - 1, floor((x + reach - grid.x0) * grid.invH));
  const iy0 = max(0, floor((y - reach - grid.y0) * grid.invH));
  const iy1 = min(grid.ny - 1, floor((y + reach - grid.y0) * grid.invH));
  let n = 0;
  for (let iy = iy0; iy <= iy1; iy++) {
    for (let ix = ix0; ix <= ix1; ix++) {
      const cell = iy * grid.nx + ix;
      for (let k = grid.cellStart[cell], end = grid.cellStart[cell + 1]; k < end; k++) {
        const item = grid.cellItems[k];
        if (marks[item] === stamp) continue;
        marks[item] = stamp;
        out[n++] = item;
      }
    }
  }
  return n;
}
