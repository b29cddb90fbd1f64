/**
 * The moments of a shot: what happens to the ball and when, as pure functions of a replayed
 * shot (the result of shared/physics `simulateShot` with `record` and `events`, exactly what
 * the ball on screen is drawn from). Every client replays every shot, so every player gets
 * the same moments at the same time of the shot. The sounds (client/audio/sounds.js) and the
 * animations of the ball's fate (client/course/fate-effects.js) are both drawn from them:
 *
 *   putt   t = 0, at the start;
 *   wall   each contact, at the ball's centre then, with its impact speed: the change of the
 *          ball's velocity, |v_after − v_before| = (1 + k) · v_normal for a wall of
 *          restitution k (a head-on hit is fast, a graze along a wall slow);
 *   sand   each time the ball crosses into sand (never out of it), with its speed;
 *   water  where the ball goes into the water, the shot's last zone crossing, with its speed;
 *   cup    when the ball is captured (the shot's rest time), at the cup's centre.
 */
import { pointInPolygon } from '@shared/level/geometry.js';

/** The kinds of moment, by name. */
export const MOMENT = Object.freeze({
  PUTT: 'putt',
  WALL: 'wall',
  SAND: 'sand',
  WATER: 'water',
  CUP: 'cup',
});

/**
 * @typedef {object} Moment
 * @property {string} kind   MOMENT
 * @property {number} tS     seconds after the shot's start (its t = 0)
 * @property {number} x      where the ball is (the cup's centre for `cup`), scene units
 * @property {number} y
 * @property {number} speed  the impact speed (wall) or the ball's speed (sand, water),
 *   scene units / s; 0 for the putt and the cup
 */

/**
 * @typedef {object} ReplayedShot  the part of shared/physics simulateShot's result used here
 * @property {Float64Array | number[]} trajectory  [t, x, y] per step
 * @property {Array<{ t: number, x: number, y: number }>} contacts
 * @property {Array<{ t: number, kind: string, x: number, y: number }>} [events]
 * @property {string} outcome
 * @property {number | null} [restTime]
 */

/**
 * The known positions of a shot in time order: the trajectory's samples and the contacts
 * (exact time and centre), merged. A velocity just before or after a contact is the chord to
 * its neighbour in this list, so two contacts inside one physics step each get their own.
 * @param {Float64Array | number[]} trajectory  [t, x, y] per step
 * @param {Array<{ t: number, x: number, y: number }>} contacts
 * @returns {{ points: number[], contactAt: number[] }}  points: [t, x, y] triples; contactAt:
 *   the index (in triples) of each contact in `points`
 */
function mergedPath(trajectory, contacts) {
  const points = [];
  const contactAt = [];
  let c = 0;
  const steps = trajectory.length / 3;
  for (let i = 0; i < steps; i++) {
    const t = trajectory[3 * i];
    while (c < contacts.length && contacts[c].t <= t) {
      contactAt.push(points.length / 3);
      points.push(contacts[c].t, contacts[c].x, contacts[c].y);
      c++;
    }
    points.push(t, trajectory[3 * i + 1], trajectory[3 * i + 2]);
  }
  for (; c < contacts.length; c++) {
    contactAt.push(points.length / 3);
    points.push(contacts[c].t, contacts[c].x, contacts[c].y);
  }
  return { points, contactAt };
}

/** Shorter than this, two known positions are the same instant (a contact on a step's end). */
const SAME_TIME_S = 1e-9;

/**
 * The velocity along the chord from point i towards point i + dir (±1), skipping points at
 * the same instant; null at the path's end.
 * @param {number[]} points
 * @param {number} i
 * @param {1 | -1} dir
 */
function chordVelocity(points, i, dir) {
  const n = points.length / 3;
  let j = i + dir;
  while (j >= 0 && j < n && Math.abs(points[3 * j] - points[3 * i]) <= SAME_TIME_S) j += dir;
  if (j < 0 || j >= n) return null;
  const dt = points[3 * j] - points[3 * i];
  return {
    vx: (points[3 * j + 1] - points[3 * i + 1]) / dt,
    vy: (points[3 * j + 2] - points[3 * i + 2]) / dt,
  };
}

/**
 * The impact speed of each contact: |v_after − v_before|, each from the chord to the nearest
 * known position (trajectory sample or contact) on its side. Over a chord of one physics step
 * the rolling deceleration changes the speed by a · dt, far below any impact that matters.
 * @param {Float64Array | number[]} trajectory  [t, x, y] per step
 * @param {Array<{ t: number, x: number, y: number }>} contacts  in time order
 * @returns {number[]}  scene units / s, one per contact
 */
export function impactSpeeds(trajectory, contacts) {
  const { points, contactAt } = mergedPath(trajectory, contacts);
  return contactAt.map((i) => {
    const before = chordVelocity(points, i, -1);
    const after = chordVelocity(points, i, 1);
    if (!before) return 0;
    const out = after ?? { vx: 0, vy: 0 }; // the last thing that happened: the ball stopped
    return Math.hypot(out.vx - before.vx, out.vy - before.vy);
  });
}

/**
 * The trajectory's samples just before and just after time t (indices in triples).
 * @param {Float64Array | number[]} trajectory
 * @param {number} t
 */
function samplesAround(trajectory, t) {
  const steps = trajectory.length / 3;
  let lo = 0;
  let hi = steps - 1;
  // The last sample at or before t, by bisection.
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (trajectory[3 * mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return { before: lo, after: Math.min(steps - 1, lo + 1) };
}

/**
 * The ball's speed over the step around time t.
 * @param {Float64Array | number[]} tr
 * @param {number} t
 */
function speedAt(tr, t) {
  const { before, after } = samplesAround(tr, t);
  const dt = tr[3 * after] - tr[3 * before];
  if (!(dt > 0)) return 0;
  return (
    Math.hypot(tr[3 * after + 1] - tr[3 * before + 1], tr[3 * after + 2] - tr[3 * before + 2]) / dt
  );
}

/**
 * Every moment of a shot, in time order.
 * @param {ReplayedShot} shot
 * @param {object} [context]
 * @param {Array<{ kind: string, polygon: number[][] }>} [context.zones]  the hole's world zones
 * @param {{ x: number, y: number } | null} [context.cup]  where a holed ball drops
 * @returns {Moment[]}
 */
export function shotMoments(shot, { zones = [], cup = null } = {}) {
  const tr = shot.trajectory;
  const steps = tr.length / 3;
  const endS = steps > 0 ? tr[tr.length - 3] : 0;
  const at = (/** @type {number} */ k) => ({ x: tr[3 * k + 1], y: tr[3 * k + 2] });
  /** @type {Moment[]} */
  const moments = [{ kind: MOMENT.PUTT, tS: 0, ...(steps > 0 ? at(0) : { x: 0, y: 0 }), speed: 0 }];
  const contacts = shot.contacts ?? [];
  const speeds = impactSpeeds(tr, contacts);
  contacts.forEach((c, i) => {
    moments.push({ kind: MOMENT.WALL, tS: c.t, x: c.x, y: c.y, speed: speeds[i] });
  });

  const sand = zones.filter((z) => z.kind === 'sand');
  const inSand = (/** @type {number} */ k) =>
    sand.some((z) => pointInPolygon(tr[3 * k + 1], tr[3 * k + 2], z.polygon));
  const crossings = (shot.events ?? []).filter((e) => e.kind === 'zone');
  if (sand.length > 0) {
    for (const e of crossings) {
      const { before, after } = samplesAround(tr, e.t);
      if (after > before && inSand(after) && !inSand(before)) {
        moments.push({ kind: MOMENT.SAND, tS: e.t, x: e.x, y: e.y, speed: speedAt(tr, e.t) });
      }
    }
  }

  if (shot.outcome === 'holed') {
    const tS = shot.restTime ?? endS;
    const where = cup ?? (steps > 0 ? at(steps - 1) : { x: 0, y: 0 });
    moments.push({ kind: MOMENT.CUP, tS, x: where.x, y: where.y, speed: 0 });
  } else if (shot.outcome === 'water') {
    // The shot ends where the ball enters the water: its last zone crossing.
    const last = crossings.length > 0 ? crossings[crossings.length - 1] : null;
    const tS = last ? last.t : endS;
    const where = last ?? (steps > 0 ? at(steps - 1) : { x: 0, y: 0 });
    moments.push({
      kind: MOMENT.WATER,
      tS,
      x: where.x,
      y: where.y,
      speed: speedAt(tr, tS),
    });
  }
  // A stable sort: moments at the same instant keep the order above.
  return moments.sort((a, b) => a.tS - b.tS);
}

/**
 * Follows shots being played back and says which of their timed items (moments, or the
 * sounds made of them) are due, each once: one is due when its time comes within
 * `lookaheadMs` (so the audio clock can place it exactly, and an animation can be ready for
 * its frame), and passed over when it is more than `lateMs` past (a shot seen halfway after a
 * reconnect, a tab in the background). A shot replaced by another (a new replay) is a new key
 * and starts from its own first item. Pure: it reads no clock.
 * @param {{ lookaheadMs: number, lateMs: number }} options
 */
export function createMomentFollower({ lookaheadMs, lateMs }) {
  /** @type {WeakMap<object, { items: Array<{ tS: number }>, next: number }>} */
  const followed = new WeakMap();
  return {
    /**
     * @template {{ tS: number }} T
     * @param {object} key  the shot being played (the same object for as long as it plays)
     * @param {() => T[]} itemsOf  its items in time order, asked once per key
     * @param {number} startMs  the clock time its t = 0 is drawn at
     * @param {number} nowMs
     * @returns {Array<{ item: T, atMs: number }>}  the items due now
     */
    due(key, itemsOf, startMs, nowMs) {
      let entry = followed.get(key);
      if (!entry) {
        entry = { items: itemsOf(), next: 0 };
        followed.set(key, entry);
      }
      /** @type {Array<{ item: T, atMs: number }>} */
      const out = [];
      while (entry.next < entry.items.length) {
        const item = /** @type {T} */ (entry.items[entry.next]);
        const atMs = startMs + item.tS * 1000;
        if (atMs > nowMs + lookaheadMs) break;
        entry.next++;
        if (atMs >= nowMs - lateMs) out.push({ item, atMs });
      }
      return out;
    },
  };
}
