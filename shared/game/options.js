/**
 * Room options and course size: their defaults and the one check of their values. The
 * socket schema checks only that each is an integer or a string; every range is judged
 * here, so the same rule always answers with the same code (BAD_OPTIONS, naming the
 * field), whoever asks: the match, the catalog resolving a course, or a client.
 */
import { ERROR, LIMITS } from '../protocol.js';
import { modePolicy, MODE_NAMES } from './modes/index.js';

/** Default room options (the host may change them in the lobby). */
export const DEFAULT_OPTIONS = Object.freeze({
  mode: 'simultaneous',
  maxStrokes: 10,
  holeTimeLimitS: 60,
  turnTimeLimitS: 60,
  raceRecord: false,
});

/** The options a `configure` may set. */
export const OPTION_KEYS = Object.freeze([
  'mode',
  'maxStrokes',
  'holeTimeLimitS',
  'turnTimeLimitS',
  'maxPlayers',
  'raceRecord',
]);

/**
 * @typedef {object} Options
 * @property {string} mode
 * @property {number} maxStrokes      strokes per hole, 1 to LIMITS.maxStrokesMax
 * @property {number} holeTimeLimitS  after the first hole-out; 0 = none
 * @property {number} turnTimeLimitS  per turn, turn-based modes only; 0 = none
 * @property {number} maxPlayers      seats, 1 to the server's limit
 * @property {boolean} raceRecord     "Race the record": each hole shows its record holder's
 *   shots as a ghost ball (in the clients only: a replay, client/game/ghost.js)
 */

/**
 * @typedef {{ code: string, message: string, field?: string }} Refusal
 */

/**
 * @param {string} field
 * @param {string} message
 * @returns {Refusal}
 */
const bad = (field, message) => ({
  code: ERROR.BAD_OPTIONS,
  message: `${field}: ${message}`,
  field,
});

/**
 * @param {unknown} value
 * @param {number} min
 * @param {number} max
 */
const within = (value, min, max) =>
  typeof value === 'number' && Number.isInteger(value) && value >= min && value <= max;

/**
 * Checks a whole set of options against the room it is for.
 * @param {Options} options
 * @param {{ serverMaxPlayers: number, seated: number }} room
 * @returns {Refusal | null}
 */
export function optionsRefusal(options, { serverMaxPlayers, seated }) {
  if (typeof options.mode !== 'string' || !modePolicy(options.mode)) {
    return bad('mode', `one of ${MODE_NAMES.join(', ')}`);
  }
  if (!within(options.maxStrokes, LIMITS.maxStrokesMin, LIMITS.maxStrokesMax)) {
    return bad('maxStrokes', `an integer from ${LIMITS.maxStrokesMin} to ${LIMITS.maxStrokesMax}`);
  }
  if (!within(options.holeTimeLimitS, 0, LIMITS.holeTimeLimitSMax)) {
    return bad('holeTimeLimitS', `an integer from 0 (none) to ${LIMITS.holeTimeLimitSMax}`);
  }
  if (!within(options.turnTimeLimitS, 0, LIMITS.turnTimeLimitSMax)) {
    return bad('turnTimeLimitS', `an integer from 0 (none) to ${LIMITS.turnTimeLimitSMax}`);
  }
  if (options.raceRecord !== undefined && typeof options.raceRecord !== 'boolean') {
    return bad('raceRecord', 'true or false');
  }
  if (!within(options.maxPlayers, 1, serverMaxPlayers)) {
    return bad('maxPlayers', `this server allows 1 to ${serverMaxPlayers}`);
  }
  if (options.maxPlayers < seated) {
    return bad('maxPlayers', `${seated} players are already seated`);
  }
  return null;
}

/**
 * How many holes a course may have.
 * @param {number} count
 * @returns {Refusal | null}
 */
export function holeCountRefusal(count) {
  if (within(count, 1, LIMITS.maxHoles)) return null;
  return bad('course.holes', `1 to ${LIMITS.maxHoles} holes, got ${count}`);
}
