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
import { MOMENT, shotMoments } from '../game/shot-moments.js';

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
 * Every cue of a shot, in time order: the putt, each wall hit, entering sand, and the end: the
 * cup drop or the splash. They are the shot's moments (client/game/shot-moments.js), heard.
 * @param {import('../game/shot-moments.js').ReplayedShot} shot
 * @param {object} context
 * @param {number} context.power  the shot vector's length, 0 to 1 (shotPower)
 * @param {number} context.maxShotSpeed  scene units / s
 * @param {Array<{ kind: string, polygon: number[][] }>} [context.zones]  the hole's world zones
 * @param {import('../game/shot-moments.js').Moment[]} [context.moments]  the shot's moments,
 *   when they are made already (the game makes them once per shot, for its fate too): only
 *   their kinds, times and speeds are heard
 * @returns {Cue[]}
 */
export function shotCues(
  shot,
  { power, maxShotSpeed, zones = [], moments = shotMoments(shot, { zones }) },
) {
  /** @type {Cue[]} */
  const cues = [];
  const fraction = (/** @type {number} */ speed) => (maxShotSpeed > 0 ? speed / maxShotSpeed : 0);
  for (const moment of moments) {
    switch (moment.kind) {
      case MOMENT.PUTT:
        cues.push(puttCue(power));
        break;
      case MOMENT.WALL: {
        const cue = wallCue(moment.tS, moment.speed, maxShotSpeed);
        if (!cue) break;
        const last = cues[cues.length - 1];
        if (last?.sound === SOUND.WALL && cue.tS - last.tS < WALL_MIN_GAP_S) {
          last.gain = Math.max(last.gain, cue.gain);
        } else cues.push(cue);
        break;
      }
      case MOMENT.SAND:
        cues.push({
          sound: SOUND.SAND,
          tS: moment.tS,
          gain: lerp(SAND_GAIN, fraction(moment.speed)),
        });
        break;
      case MOMENT.WATER:
        cues.push({
          sound: SOUND.SPLASH,
          tS: moment.tS,
          gain: lerp(SPLASH_GAIN, fraction(moment.speed)),
        });
        break;
      case MOMENT.CUP:
        cues.push({ sound: SOUND.CUP, tS: moment.tS, gain: CUP_GAIN });
        break;
    }
  }
  return cues.sort((a, b) => a.tS - b.tS);
}
