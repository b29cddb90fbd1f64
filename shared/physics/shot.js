/**
 * A shot: one ball, from a start position and velocity, stepped with a fixed dt and an
 * integer tick until it rests, is holed, lands in water, leaves the bounds, or runs out of
 * time. The shot time at the start of step n is n * dtS (never a running sum), so the clock
 * is the same in every engine.
 */
import { cellAt, Q_AT_X, Q_AT_Y } from './broadphase.js';
import { segmentDistance } from './free-space.js';
import { PhysicsDefinitionError } from './errors.js';
import { finiteNumber } from './definition.js';
import { insideCup, nearZoneEdge, outsideBounds, ZONE_WATER, zoneAt } from './events.js';
import { SEG_STRIDE } from './geometry.js';
import { hashState } from './hash.js';
import { resetOngoingContacts, stepDiscrete } from './solver-discrete.js';
import { stepSwept } from './solver-swept.js';
import {
  AA,
  DT,
  EVENT_KINDS,
  EVENT_T,
  HOLED,
  IN_WATER,
  LIMITED,
  MOVING,
  OUT_OF_BOUNDS,
  OUTCOMES,
  RESTING,
  SPEED,
  UX,
  UY,
  X,
  Y,
  ZONE_DECEL,
  ZONE_GX,
  ZONE_GY,
  ZONE_STALE,
} from './state.js';
import { staysAtRest } from './solver-slope.js';
import { moverCanReach } from './mover-contact.js';
import { REL_TOL } from './tolerance.js';

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { min, sqrt } = Math;

/** Most steps one shot may take (2^22: an hour of play at 1/960 s), so a bad request ends. */
export const MAX_STEPS = 4194304;

/**
 * @typedef {{ x: number, y: number, vx: number, vy: number }} Shot
 * @typedef {{ dtS: number, maxTimeS: number, record?: boolean, events?: boolean,
 *   startTick?: number }} ShotOptions
 *   startTick: the hole clock's tick at the shot's start (the movers' hole time there is
 *   startTick dtS; docs/physics.md, "Movers"), default 0
 * @typedef {{ t: number, x: number, y: number }} Contact
 * @typedef {{
 *   x: number, y: number, vx: number, vy: number, t: number, steps: number,
 *   atRest: boolean, holed: boolean,
 *   outcome: 'rest' | 'holed' | 'water' | 'out' | 'timeout',
 *   restTime: number | null, contacts: Contact[], trajectory?: Float64Array,
 *   limitedSteps: number, contactsOmitted: number, hash: string,
 *   events?: Array<{ t: number, kind: 'contact' | 'teleport' | 'zone', x: number, y: number }> }} ShotResult
 *   events: with options.events, every contact, teleport and zone crossing in order
 */

/**
 * Steps needed to cover maxTimeS: the least n with n dtS >= maxTimeS, where a ratio within
 * REL_TOL of an integer is that integer (10 s at dt = 1/120 is 1200 steps, although
 * 10 / (1/120) evaluates to 1200.0000000000002).
 * @param {number} maxTimeS
 * @param {number} dtS
 */
export function stepsFor(maxTimeS, dtS) {
  return Math.ceil((maxTimeS / dtS) * (1 - REL_TOL));
}

/**
 * Simulates one shot to its end. See docs/physics.md for the result's fields.
 * @param {import('./world.js').World} world  from createWorld
 * @param {Shot} shot  start position (scene units) and velocity (units/s)
 * @param {ShotOptions} options  dtS: step, seconds; maxTimeS: time limit, seconds;
 *   record: also return the trajectory, [t, x, y] per step from step 0; events: also return
 *   every contact, teleport and zone crossing in order (`events`)
 * @returns {ShotResult}
 */
export function simulateShot(world, shot, options) {
  if (typeof world !== 'object' || world === null || !world.scratch || !world.walls) {
    throw new PhysicsDefinitionError('world', 'must be a world made by createWorld');
  }
  if (typeof shot !== 'object' || shot === null) {
    throw new PhysicsDefinitionError('shot', 'must be an object { x, y, vx, vy }');
  }
  if (typeof options !== 'object' || options === null) {
    throw new PhysicsDefinitionError('options', 'must be an object { dtS, maxTimeS, record }');
  }
  const x0 = finiteNumber(shot.x, 'shot.x');
  const y0 = finiteNumber(shot.y, 'shot.y');
  const vx0 = finiteNumber(shot.vx, 'shot.vx');
  const vy0 = finiteNumber(shot.vy, 'shot.vy');
  const dtS = finiteNumber(options.dtS, 'options.dtS', { above: 0 });
  const maxTimeS = finiteNumber(options.maxTimeS, 'options.maxTimeS', { min: 0 });
  if (options.record !== undefined && typeof options.record !== 'boolean') {
    throw new PhysicsDefinitionError('options.record', 'must be true or false');
  }
  const record = options.record === true;
  const startTick = options.startTick === undefined ? 0 : options.startTick;
  if (!Number.isSafeInteger(startTick) || startTick < 0) {
    throw new PhysicsDefinitionError('options.startTick', 'must be an integer >= 0');
  }
  if (options.events !== undefined && typeof options.events !== 'boolean') {
    throw new PhysicsDefinitionError('options.events', 'must be true or false');
  }
  const speed0 = sqrt(vx0 * vx0 + vy0 * vy0);
  if (!Number.isFinite(speed0)) {
    throw new PhysicsDefinitionError('shot', `speed must be finite (got |v| = ${speed0})`);
  }
  const overlapped = overlappedWall(world, x0, y0);
  if (overlapped >= 0) {
    const o = overlapped * SEG_STRIDE;
    const seg = world.walls.seg;
    const wall = `[${seg[o]}, ${seg[o + 1]}, ${seg[o + 2]}, ${seg[o + 3]}]`;
    throw new PhysicsDefinitionError(
      'shot',
      `the ball at (${x0}, ${y0}) overlaps the wall segment ${wall}: its centre is closer ` +
        `than the radius ${world.radius} to it; a ball must start clear of every wall`,
    );
  }
  const maxSteps = stepsFor(maxTimeS, dtS);
  if (!(maxSteps <= MAX_STEPS)) {
    throw new PhysicsDefinitionError(
      'options.maxTimeS',
      `needs ${maxSteps} steps of ${dtS} s; at most ${MAX_STEPS} are allowed`,
    );
  }

  const st = world.scratch.state;
  st.fill(0);
  st[X] = x0;
  st[Y] = y0;
  st[SPEED] = speed0;
  st[UX] = speed0 > 0 ? vx0 / speed0 : 1;
  st[UY] = speed0 > 0 ? vy0 / speed0 : 0;
  // No anchor yet: the first step anchors the free flight at t = 0 (AA never equals NaN).
  st[AA] = NaN;
  st[ZONE_DECEL] = 1;
  st[DT] = dtS;
  world.scratch.contactCount = 0;
  world.scratch.contactsOmitted = 0;
  world.scratch.eventCount = 0;
  world.scratch.eventsOn = options.events === true;
  if (world.solver === 'discrete') resetOngoingContacts(world);
  if (world.movers !== null) {
    world.movers.holeT0 = startTick * dtS;
    world.movers.ghost.fill(0);
  }

  const step = world.solver === 'swept' ? stepSwept : stepDiscrete;
  let code = startEvent(world, st);
  let tick = 0;
  let trajectory = record ? new Float64Array(3 * min(maxSteps + 1, 4096)) : null;
  if (trajectory) {
    trajectory[1] = x0;
    trajectory[2] = y0;
  }
  while (code === MOVING && tick < maxSteps) {
    code = step(world, st, tick);
    tick++;
    if (trajectory) {
      if (3 * tick + 3 > trajectory.length) {
        const grown = new Float64Array(min(2 * trajectory.length, 3 * (maxSteps + 1)));
        grown.set(trajectory);
        trajectory = grown;
      }
      trajectory[3 * tick] = tick * dtS;
      trajectory[3 * tick + 1] = st[X];
      trajectory[3 * tick + 2] = st[Y];
    }
  }

  const s = st[SPEED];
  const sc = world.scratch;
  /** @type {Contact[]} */
  const contacts = new Array(sc.contactCount);
  for (let c = 0; c < sc.contactCount; c++) {
    contacts[c] = { t: sc.contacts[3 * c], x: sc.contacts[3 * c + 1], y: sc.contacts[3 * c + 2] };
  }
  const atRest = code === RESTING || code === HOLED;
  /** @type {ShotResult} */
  const result = {
    x: st[X],
    y: st[Y],
    vx: s === 0 ? 0 : st[UX] * s,
    vy: s === 0 ? 0 : st[UY] * s,
    t: tick * dtS,
    steps: tick,
    atRest,
    holed: code === HOLED,
    outcome: /** @type {ShotResult['outcome']} */ (OUTCOMES[code]),
    restTime: atRest ? st[EVENT_T] : null,
    contacts,
    limitedSteps: st[LIMITED],
    contactsOmitted: sc.contactsOmitted,
    hash: '',
  };
  if (sc.eventsOn) {
    result.events = [];
    for (let e = 0; e < sc.eventCount; e++) {
      const o = 4 * e;
      result.events.push({
        t: sc.events[o + 1],
        kind: EVENT_KINDS[sc.events[o]],
        x: sc.events[o + 2],
        y: sc.events[o + 3],
      });
    }
  }
  if (trajectory) result.trajectory = trajectory.slice(0, 3 * tick + 3);
  result.hash = hashState(result);
  return result;
}

/**
 * The first wall segment (world order) that a ball centred at (x, y) overlaps, or -1: one
 * whose distance from the centre is less than r - START_OVERLAP_TOL_LENS tolLen. A ball
 * touching a wall, as every ball that came to rest against one does (the swept solver keeps
 * the centre at least r - tolLen from every wall, up to DIR_TOL per unit of path), is not
 * overlapping it. Every wall within r of the centre is listed in its cell of the wall grid.
 * @param {import('./world.js').World} w
 * @param {number} x
 * @param {number} y
 */
function overlappedWall(w, x, y) {
  const cell = cellAt(w.wallGrid, x, y);
  if (cell < 0) return -1;
  const { cellStart, cellItems } = w.wallGrid;
  const seg = w.walls.seg;
  const clear = w.radius - START_OVERLAP_TOL_LENS * w.tolLen;
  for (let k = cellStart[cell], end = cellStart[cell + 1]; k < end; k++) {
    const i = cellItems[k];
    const o = i * SEG_STRIDE;
    if (segmentDistance(seg[o], seg[o + 1], seg[o + 2], seg[o + 3], x, y) < clear) return i;
  }
  return -1;
}

/**
 * How far inside r a shot's start may be and still count as touching, in length tolerances:
 * 1024 tolLen = 2^-30 of the course, about 1e-9 (docs/physics.md, "Starting overlapped").
 */
const START_OVERLAP_TOL_LENS = 1024;

/**
 * What is already decided at t = 0: outside the bounds, in water, at rest (in the cup or
 * not), or slow enough to be holed where it stands.
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
function startEvent(w, st) {
  const x = st[X];
  const y = st[Y];
  const s = st[SPEED];
  w.scratch.query[Q_AT_X] = x;
  w.scratch.query[Q_AT_Y] = y;
  if (outsideBounds(w, w.scratch.query)) return OUT_OF_BOUNDS;
  const zg = w.zoneGeometry;
  if (zg !== null) {
    if (s > 0 && w.solver === 'swept' && nearZoneEdge(zg, w.tolLen, x, y)) {
      // Starting on a zone edge: the first piece decides, looking along the direction.
      st[ZONE_STALE] = 1;
    } else {
      const zone = zoneAt(zg, w.scratch.query);
      st[ZONE_DECEL] = zg.found[0];
      st[ZONE_GX] = zg.found[1];
      st[ZONE_GY] = zg.found[2];
      if (zone === ZONE_WATER) return IN_WATER;
    }
  }
  if (w.cup !== null && s <= w.captureSpeed && insideCup(w.cup, x, y)) {
    st[SPEED] = 0;
    return HOLED;
  }
  // At rest it stays, unless a slope pulls harder than the ground holds it (solver-slope.js).
  if (s === 0) {
    // Where a mover can reach it, the shot waits for the mover (mover-contact.js).
    if (w.movers !== null && moverCanReach(w, x, y)) return MOVING;
    return w.slope === null || staysAtRest(w, st) ? RESTING : MOVING;
  }
  return MOVING;
}
