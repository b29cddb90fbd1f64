/**
 * The state of one ball during a shot, and what a step reports. Both solvers read and write
 * the same layout, so the shot loop (shot.js) and the hash treat them alike.
 *
 * Ball state, one Float64Array(STATE_LENGTH) per shot:
 *   X, Y        centre, scene units, at the end of the last step (or the last event)
 *   UX, UY      unit direction of motion (kept when the ball stops)
 *   SPEED       units/s, >= 0. Direction and speed are kept apart so that an elastic bounce
 *               (k = 1, no deceleration) leaves the speed bit-exact.
 *   EVENT_T     seconds since the shot started: when the shot's ending event happened
 *   ZONE_STALE  1 when the zone membership must be decided again before moving on
 *   ZONE_DECEL  multiplier of a for the current piece of path: the sand zone's under the
 *               centre, 1 outside sand (events.js zoneAt; water ends the shot)
 *   LIMITED     number of steps whose work budget ran out (solver-swept.js)
 *   DT          the step, seconds
 *   T_NOW       shot time of the current position, seconds (set by the solver before it
 *               anchors or records a contact)
 *   Doubles are handed to helpers through this array, never as arguments: V8 boxes a double
 *   that crosses a call it does not inline, and a step must not allocate.
 *   AX, AY, AS, AT, AA   the anchor: position, speed, time and deceleration at the last
 *               event (a contact, a zone change, the start). Free flight is evaluated from
 *               the anchor, p(t) = A + u s(t - AT) and v(t) = AS - AA (t - AT), in one
 *               rounding, so positions do not accumulate a rounding error per step.
 *   ZONE_GX, ZONE_GY   the slope's acceleration g under the centre (0 off slopes)
 *   MODE        swept solver on slopes (solver-slope.js): how the ball moves: MODE_FLAT (the
 *               straight pieces of solver-swept.js), or a slope path begun at the anchor:
 *               a straight line, the closed-form curve, or rolling around a wall's end
 *   HELD        solver-slope.js: the wall feature the ball slides along or rolls around, -1
 *   FREE_TO, WALL_CLEAR, WALL_HIT   swept solver only: what is known about the line of flight
 *               from the anchor, as distances from it (solver-swept.js). Nothing at all is met
 *               before FREE_TO (free space; -1: nothing known); no wall before WALL_CLEAR;
 *               WALL_HIT is the distance of the first wall contact if that is known (then
 *               WALL_HIT = WALL_CLEAR), else Infinity.
 */
import { ZONE_KIND } from '../zone-kinds.js';
export const X = 0;
export const Y = 1;
export const UX = 2;
export const UY = 3;
export const SPEED = 4;
export const EVENT_T = 5;
export const ZONE_STALE = 6;
export const LIMITED = 7;
export const AX = 8;
export const AY = 9;
export const AS = 10;
export const AT = 11;
export const AA = 12;
export const DT = 13;
export const T_NOW = 14;
export const FREE_TO = 15;
export const WALL_CLEAR = 16;
export const WALL_HIT = 17;
export const ZONE_DECEL = 18;
export const ZONE_GX = 19;
export const ZONE_GY = 20;
export const MODE = 21;
export const HELD = 22;
export const STATE_LENGTH = 23;

/**
 * Makes the current position, speed and time (st[T_NOW]) the new anchor; the caller sets the
 * deceleration st[AA] that goes with it.
 * @param {Float64Array} st
 */
export function anchor(st) {
  st[AX] = st[X];
  st[AY] = st[Y];
  st[AS] = st[SPEED];
  st[AT] = st[T_NOW];
}

/** What a step returns: the ball moves on, or the shot ended during the step. */
export const MOVING = 0;
export const RESTING = 1;
export const HOLED = 2;
export const IN_WATER = 3;
export const OUT_OF_BOUNDS = 4;

/** Outcome names, indexed by the codes above (MOVING at the end of the shot is a timeout). */
export const OUTCOMES = Object.freeze(['timeout', 'rest', 'holed', ZONE_KIND.water.outcome, 'out']);

/**
 * Most contacts one shot lists (2^18). A contact that goes on (sliding, resting, wedged) is
 * one contact, and a step holds a bounded number, so only a shot of very many real bounces
 * (k = 1, no rolling resistance, for a long time) gets near; beyond this the contacts are
 * counted (the result's contactsOmitted) but not listed, so a result stays bounded in size.
 */
export const MAX_CONTACTS = 262144;

/**
 * Appends a wall contact to the world's contact buffer: the time st[T_NOW] and the centre
 * (st[X], st[Y]). The buffer grows by doubling (an allocation per doubling, never per step).
 * @param {import('./world.js').World} w
 * @param {Float64Array} st
 */
export function recordContact(w, st) {
  const s = w.scratch;
  if (s.eventsOn) recordEvent(w, EVENT_CONTACT, st[T_NOW], st[X], st[Y]);
  if (s.contactCount >= MAX_CONTACTS) {
    s.contactsOmitted++;
    return;
  }
  if (3 * s.contactCount + 3 > s.contacts.length) {
    const grown = new Float64Array(2 * s.contacts.length);
    grown.set(s.contacts);
    s.contacts = grown;
  }
  const o = 3 * s.contactCount;
  s.contacts[o] = st[T_NOW];
  s.contacts[o + 1] = st[X];
  s.contacts[o + 2] = st[Y];
  s.contactCount++;
}

/** The kinds of a shot's events (simulateShot with `events`), as recorded. */
export const EVENT_CONTACT = 0;
export const EVENT_TELEPORT = 1;
export const EVENT_ZONE = 2;
export const EVENT_KINDS = /** @type {const} */ (['contact', 'teleport', 'zone']);

/**
 * Records an event of the current shot (scratch.events: kind t x y each), when the shot asked
 * for its events; at most MAX_CONTACTS, like the contacts.
 * @param {import('./world.js').World} w
 * @param {number} kind  EVENT_CONTACT, EVENT_TELEPORT or EVENT_ZONE
 * @param {number} t  shot time, seconds
 * @param {number} x  the ball's centre
 * @param {number} y
 */
export function recordEvent(w, kind, t, x, y) {
  const s = w.scratch;
  if (!s.eventsOn || s.eventCount >= MAX_CONTACTS) return;
  if (4 * s.eventCount + 4 > s.events.length) {
    const grown = new Float64Array(2 * s.events.length);
    grown.set(s.events);
    s.events = grown;
  }
  const o = 4 * s.eventCount;
  s.events[o] = kind;
  s.events[o + 1] = t;
  s.events[o + 2] = x;
  s.events[o + 3] = y;
  s.eventCount++;
}
