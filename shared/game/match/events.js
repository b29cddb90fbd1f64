/**
 * The events a match is made of: what happened, as plain JSON, each with `at` (server ms).
 * A room's event log is these, one a line; applying them in order from `create` rebuilds
 * the room (docs/protocol.md, "The event log"). Time, codes, ids and token hashes arrive in
 * events; the match never reads a clock or draws a random number.
 *
 *   create          { code, shareUrl?, limits, course }       the room, with its server's limits
 *   join            { name, spectator?, tokenHash?, identityHash? }  a seat (tokenHash) or a
 *                   spectator; identityHash: the device's identity (personal bests)
 *   resume          { tokenHash }                              a dropped seat taken back
 *   disconnect      { memberId }                               a connection went away
 *   leave           { memberId }
 *   configure       { playerId, options, course? }             course: resolved by the server
 *   start           { playerId }
 *   shot            { playerId, vx, vy, tick?, result }        result: the server's simulation,
 *                   from hole tick `tick` (shared/game/hole-clock.js; none: the clock's at `at`)
 *   holeKept        { index, startedAt, replayId, records }    the shell stored a hole's replay
 *                   and counted its records (server/records): what its end named
 * and the timers the match set (effects.js), with the time they fired:
 *   shotEnd         { playerId, shotId }                       the ball comes to rest
 *   turnDeadline    { seq }                                    the turn time limit
 *   holeDeadline    { index }                                  the hole time limit
 *   nextHole        { index }                                  the pause between holes is over
 *   reconnectExpiry { playerId }                               the seat is freed
 *   hostHandover    { playerId }                               a dropped host's role passes on
 *   resumeGraceEnd  { playerId }                               no longer waited for
 *
 * A timer event that is no longer due (its shot, turn or hole has ended) changes nothing.
 */
import { OUTCOMES } from '../../protocol.js';

/** @type {Record<string, Record<string, string>>} field: kind ('?' = optional) */
const FIELDS = {
  create: { code: 'string', shareUrl: 'string?', limits: 'limits', course: 'course?' },
  join: { name: 'string', spectator: 'boolean?', tokenHash: 'string?', identityHash: 'string?' },
  resume: { tokenHash: 'string' },
  disconnect: { memberId: 'string' },
  leave: { memberId: 'string' },
  configure: { playerId: 'string', options: 'object?', course: 'course?' },
  start: { playerId: 'string' },
  shot: { playerId: 'string', vx: 'number', vy: 'number', tick: 'integer?', result: 'result' },
  holeKept: { index: 'integer', startedAt: 'number', replayId: 'string', records: 'records' },
  shotEnd: { playerId: 'string', shotId: 'integer' },
  turnDeadline: { seq: 'integer' },
  holeDeadline: { index: 'integer' },
  nextHole: { index: 'integer' },
  reconnectExpiry: { playerId: 'string' },
  hostHandover: { playerId: 'string' },
  resumeGraceEnd: { playerId: 'string' },
};

/** Every event type. */
export const EVENT_TYPES = Object.freeze(Object.keys(FIELDS));

const LIMIT_KEYS = [
  'maxPlayers',
  'maxSpectators',
  'reconnectGraceMs',
  'hostHandoverMs',
  'betweenHolesMs',
  'resumeGraceMs',
];

/** @param {unknown} v */
const isObject = (v) => v !== null && typeof v === 'object' && !Array.isArray(v);
/** @param {unknown} v */
const isFinite = (v) => typeof v === 'number' && Number.isFinite(v);
/** @param {unknown} v */
const isPoint = (v) =>
  isObject(v) && isFinite(/** @type {any} */ (v).x) && isFinite(/** @type {any} */ (v).y);

/**
 * @param {unknown} hole
 * @returns {string | null}
 */
function holeProblem(hole) {
  if (!isObject(hole)) return 'not an object';
  const h = /** @type {Record<string, unknown>} */ (hole);
  if (typeof h.levelId !== 'string') return 'levelId: expected a string';
  if (typeof h.name !== 'string') return 'name: expected a string';
  if (h.par !== null && !Number.isInteger(h.par)) return 'par: expected an integer or null';
  if (!isPoint(h.tee)) return 'tee: expected {x, y}';
  for (const key of ['dtS', 'maxTimeS', 'maxShotSpeed']) {
    if (!isFinite(h[key]) || /** @type {number} */ (h[key]) <= 0) {
      return `${key}: expected a positive number`;
    }
  }
  return null;
}

/**
 * @param {unknown} value
 * @param {string} kind
 * @returns {string | null}
 */
function valueProblem(value, kind) {
  switch (kind) {
    case 'string':
      return typeof value === 'string' ? null : 'expected a string';
    case 'boolean':
      return typeof value === 'boolean' ? null : 'expected true or false';
    case 'number':
      return typeof value === 'number' ? null : 'expected a number';
    case 'integer':
      return Number.isSafeInteger(value) ? null : 'expected an integer';
    case 'object':
      return isObject(value) ? null : 'expected an object';
    case 'limits': {
      if (!isObject(value)) return 'expected an object';
      for (const key of LIMIT_KEYS) {
        const n = /** @type {Record<string, unknown>} */ (value)[key];
        if (!isFinite(n) || /** @type {number} */ (n) < 0) return `${key}: expected a number >= 0`;
      }
      return null;
    }
    case 'course': {
      if (value === null) return null;
      if (!isObject(value)) return 'expected an object or null';
      const c = /** @type {Record<string, unknown>} */ (value);
      if (c.id !== null && typeof c.id !== 'string') return 'id: expected a string or null';
      if (typeof c.name !== 'string') return 'name: expected a string';
      if (!Array.isArray(c.holes)) return 'holes: expected an array';
      for (let i = 0; i < c.holes.length; i += 1) {
        const problem = holeProblem(c.holes[i]);
        if (problem) return `holes[${i}].${problem}`;
      }
      return null;
    }
    case 'records': {
      if (!Array.isArray(value)) return 'expected an array';
      for (const [i, n] of value.entries()) {
        if (!isObject(n) || typeof n.playerId !== 'string') return `[${i}].playerId: a string`;
        if (n.record !== null && typeof n.record !== 'string')
          return `[${i}].record: a string or null`;
        if (typeof n.personalBest !== 'boolean') return `[${i}].personalBest: true or false`;
      }
      return null;
    }
    case 'result': {
      if (!isObject(value)) return 'expected an object';
      const r = /** @type {Record<string, unknown>} */ (value);
      if (!isFinite(r.x) || !isFinite(r.y)) return 'x, y: expected finite numbers';
      if (!isFinite(r.t) || /** @type {number} */ (r.t) < 0) return 't: expected a number >= 0';
      if (typeof r.outcome !== 'string' || !OUTCOMES.includes(r.outcome)) {
        return `outcome: one of ${OUTCOMES.join(', ')}`;
      }
      if (r.hash !== null && typeof r.hash !== 'string') return 'hash: expected a string or null';
      return null;
    }
    default:
      return `unknown kind ${kind}`;
  }
}

/**
 * What is wrong with an event's shape, or null. Checks the fields every event must have and
 * their kinds; whether it may happen now is the match's to say.
 * @param {unknown} event
 * @returns {string | null}
 */
export function eventProblem(event) {
  if (!isObject(event)) return 'an event is a JSON object';
  const e = /** @type {Record<string, unknown>} */ (event);
  if (typeof e.type !== 'string' || !Object.hasOwn(FIELDS, e.type)) {
    return `type: one of ${EVENT_TYPES.join(', ')}`;
  }
  if (!isFinite(e.at)) return 'at: expected a time in ms';
  const fields = FIELDS[e.type];
  for (const [key, spec] of Object.entries(fields)) {
    const optional = spec.endsWith('?');
    const value = e[key];
    if (value === undefined) {
      if (optional) continue;
      return `${e.type}.${key}: required`;
    }
    const problem = valueProblem(value, optional ? spec.slice(0, -1) : spec);
    if (problem) return `${e.type}.${key}: ${problem}`;
  }
  for (const key of Object.keys(e)) {
    if (key !== 'type' && key !== 'at' && !Object.hasOwn(fields, key)) {
      return `${e.type}.${key}: unknown field`;
    }
  }
  return null;
}
