/**
 * Which sound a shot makes, when, and how loud: pure functions from a replayed shot (the
 * result of shared/physics `simulateShot` with `record` and `events`, exactly what the ball on
 * screen is drawn from) to a list of cues in the shot's own time, seconds after the putt.
 * Every client replays every shot, so every player hears the same cues with the ball.
 *
 * Loudness is a gain in [0, 1] that synth.js multiplies its voice by:
 *   putt    PUTT_GAIN.min + (max − min) · power, power = the shot vector's length (0 to 1);
 *   wall    by the impact speed, the change of the ball's velocity at the contact,
 *           |v_after − v_before| = (1 + k) · v_normal for a wall of restitution k: a head-on
 *           hit is loud, a graze along a wall nearly silent. Below WALL_MIN_SPEED_FRACTION of
 *           the hole's maxShotSpeed it makes no sound (a ball settling against a wall);
 *   sand    by the speed the ball enters with; water by the same; the cup at one level.
 * The ace fanfare comes from the game's score names (shared/game: `scoreName` is 'ace').
 */
import { scoreName } from '@shared/game/announcements.js';
import { pointInPolygon } from '@shared/level/geometry.js';

/** The sounds, by name (synth.js has one voice for each). */
export const SOUND = Object.freeze({
  PUTT: 'putt',
  WALL: 'wall',
  CUP: 'cup',
  SPLASH: 'splash',
  SAND: 'sand',
  FANFARE: 'fanfare',
});

/**
 * @typedef {object} Cue
 * @property {string} sound  SOUND
 * @property {number} tS     seconds after the shot's start (its t = 0)
 * @property {number} gain   0 to 1
 */

/** The putt's gain at power 0 and 1: a tap is still heard. */
export const PUTT_GAIN = Object.freeze({ min: 0.2, max: 1 });
/** A wall hit's gain at the quietest impact heard and at an impact of maxShotSpeed or more. */
export const WALL_GAIN = Object.freeze({ min: 0.12, max: 1 });
/** Impacts slower than this fraction of maxShotSpeed are silent. */
export const WALL_MIN_SPEED_FRACTION = 0.02;
/** Wall hits closer together than this (a ball rattling in a corner) are one sound, the loudest. */
export const WALL_MIN_GAP_S = 0.03;
/** Entering sand, slowest and fastest. */
export const SAND_GAIN = Object.freeze({ min: 0.25, max: 0.8 });
/** The splash, slowest and fastest. */
export const SPLASH_GAIN = Object.freeze({ min: 0.5, max: 1 });
export const CUP_GAIN = 0.9;
export const FANFARE_GAIN = 0.7;
/** The fanfare follows the cup drop by this much. */
export const FANFARE_DELAY_S = 0.3;

const clamp01 = (/** @type {number} */ x) => (x > 1 ? 1 : x > 0 ? x : 0);
const lerp = (/** @type {{ min: number, max: number }} */ range, /** @type {number} */ f) =>
  range.min + (range.max - range.min) * clamp01(f);

/**
 * The shot's power: its vector's length, from the velocity the replay starts with.
 * @param {{ vx: number, vy: number }} velocity  scene units / s (vector × maxShotSpeed)
 * @param {number} maxShotSpeed  scene units / s
 */
export function shotPower(velocity, maxShotSpeed) {
  return maxShotSpeed > 0 ? clamp01(Math.hypot(velocity.vx, velocity.vy) / maxShotSpeed) : 0;
}

/**
 * The putt: at t = 0, louder for harder shots.
 * @param {number} power  0 to 1
 * @returns {Cue}
 */
export function puttCue(power) {
  return { sound: SOUND.PUTT, tS: 0, gain: lerp(PUTT_GAIN, power) };
}

/**
 * A wall hit at `tS`, or null when it is too soft to hear.
 * @param {number} tS
 * @param {number} impactSpeed   |Δv| at the contact, scene units / s
 * @param {number} maxShotSpeed  scene units / s
 * @returns {Cue | null}
 */
export function wallCue(tS, impactSpeed, maxShotSpeed) {
  const f = maxShotSpeed > 0 ? impactSpeed / maxShotSpeed : 0;
  if (!(f >= WALL_MIN_SPEED_FRACTION)) return null;
  return { sound: SOUND.WALL, tS, gain: lerp(WALL_GAIN, f) };
}

/**
 * The fanfare of a hole in one, or null for any other score (the game's score names).
 * @param {number} strokes  the strokes after the shot, penalties included
 * @param {number | null} par
 * @param {number} cupTS  when the ball drops, in the shot's time
 * @returns {Cue | null}
 */
export function fanfareCue(strokes, par, cupTS) {
  if (scoreName(strokes, par) !== 'ace') return null;
  return { sound: SOUND.FANFARE, tS: cupTS + FANFARE_DELAY_S, gain: FANFARE_GAIN };
}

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
 * the rolling deceleration changes the speed by a · dt, far below any audible impact.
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
 * @typedef {object} ReplayedShot  the part of shared/physics simulateShot's result used here
 * @property {Float64Array | number[]} trajectory
 * @property {Array<{ t: number, x: number, y: number }>} contacts
 * @property {Array<{ t: number, kind: string, x: number, y: number }>} [events]
 * @property {string} outcome
 * @property {number | null} [restTime]
 */

/**
 * Every cue of a shot, in time order: the putt, each wall hit, entering sand, and the end: the
 * cup drop or the splash.
 * @param {ReplayedShot} shot
 * @param {object} context
 * @param {number} context.power  the shot vector's length, 0 to 1 (shotPower)
 * @param {number} context.maxShotSpeed  scene units / s
 * @param {Array<{ kind: string, polygon: number[][] }>} [context.zones]  the hole's world zones
 * @returns {Cue[]}
 */
export function shotCues(shot, { power, maxShotSpeed, zones = [] }) {
  const tr = shot.trajectory;
  const endS = tr.length >= 3 ? tr[tr.length - 3] : 0;
  /** @type {Cue[]} */
  const cues = [puttCue(power)];
  const speeds = impactSpeeds(tr, shot.contacts ?? []);
  (shot.contacts ?? []).forEach((contact, i) => {
    const cue = wallCue(contact.t, speeds[i], maxShotSpeed);
    if (!cue) return;
    const last = cues[cues.length - 1];
    if (last.sound === SOUND.WALL && cue.tS - last.tS < WALL_MIN_GAP_S) {
      last.gain = Math.max(last.gain, cue.gain);
    } else cues.push(cue);
  });

  const speedAt = (/** @type {number} */ t) => {
    const { before, after } = samplesAround(tr, t);
    const dt = tr[3 * after] - tr[3 * before];
    if (!(dt > 0)) return 0;
    return (
      Math.hypot(tr[3 * after + 1] - tr[3 * before + 1], tr[3 * after + 2] - tr[3 * before + 2]) /
      dt
    );
  };
  const sand = zones.filter((z) => z.kind === 'sand');
  const inSand = (/** @type {number} */ k) =>
    sand.some((z) => pointInPolygon(tr[3 * k + 1], tr[3 * k + 2], z.polygon));
  const crossings = (shot.events ?? []).filter((e) => e.kind === 'zone');
  if (sand.length > 0) {
    for (const e of crossings) {
      const { before, after } = samplesAround(tr, e.t);
      if (after > before && inSand(after) && !inSand(before)) {
        cues.push({
          sound: SOUND.SAND,
          tS: e.t,
          gain: lerp(SAND_GAIN, speedAt(e.t) / maxShotSpeed),
        });
      }
    }
  }

  if (shot.outcome === 'holed') {
    cues.push({ sound: SOUND.CUP, tS: shot.restTime ?? endS, gain: CUP_GAIN });
  } else if (shot.outcome === 'water') {
    // The shot ends where the ball enters the water: its last zone crossing.
    const tS = crossings.length > 0 ? crossings[crossings.length - 1].t : endS;
    cues.push({ sound: SOUND.SPLASH, tS, gain: lerp(SPLASH_GAIN, speedAt(tS) / maxShotSpeed) });
  }
  return cues.sort((a, b) => a.tS - b.tS);
}

/**
 * Follows shots being played back and says which of their cues are due, each once: a cue is
 * due when its moment comes within `lookaheadMs` (so the audio clock can place it exactly),
 * and passed over, unheard, when it is more than `lateMs` past (a shot seen halfway after a
 * reconnect, a tab in the background). A shot replaced by another (a new replay) is a new
 * key and starts from its own first cue. Pure: it reads no clock.
 * @param {{ lookaheadMs: number, lateMs: number }} options
 */
export function createCueFollower({ lookaheadMs, lateMs }) {
  /** @type {WeakMap<object, { cues: Cue[], next: number }>} */
  const followed = new WeakMap();
  return {
    /**
     * @param {object} key  the shot being played (the same object for as long as it plays)
     * @param {() => Cue[]} cuesOf  its cues, asked once per key
     * @param {number} startMs  the clock time its t = 0 is drawn at
     * @param {number} nowMs
     * @returns {Array<{ cue: Cue, atMs: number }>}  the cues to schedule now
     */
    due(key, cuesOf, startMs, nowMs) {
      let entry = followed.get(key);
      if (!entry) {
        entry = { cues: cuesOf(), next: 0 };
        followed.set(key, entry);
      }
      /** @type {Array<{ cue: Cue, atMs: number }>} */
      const out = [];
      while (entry.next < entry.cues.length) {
        const cue = entry.cues[entry.next];
        const atMs = startMs + cue.tS * 1000;
        if (atMs > nowMs + lookaheadMs) break;
        entry.next++;
        if (atMs >= nowMs - lateMs) out.push({ cue, atMs });
      }
      return out;
    },
  };
}
