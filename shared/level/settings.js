/**
 * Level settings: data-* attributes on the root <svg>, set in Inkscape's XML
 * editor. Each is range-checked; a bad one is an error naming the attribute
 * and its range, and is left out of the result.
 *
 * | attribute          | result                          | unit, range                                   |
 * | ------------------ | ------------------------------- | --------------------------------------------- |
 * | data-par           | par                             | strokes, integer 1..20                        |
 * | data-restitution   | settings.restitution            | k of eq. 4.8 of the thesis (v' = -k v), 0..1  |
 * | data-roll-decel    | settings.rollDecel              | ball radii per s², 1..500                     |
 * | data-wind          | settings.wind                   | "speed [direction]": m/s 0..30, degrees 0..360 |
 *
 * A sand shape (or its group inside the sand layer) may carry data-decel-multiplier: how many
 * times faster than on the green the ball slows down on it (1..50, default the game's).
 *
 * A slope shape (or its group inside the slopes layer) must carry data-slope="gx gy": which way
 * and how hard it pulls the ball, in ball radii per s² along the page's axes (x to the right,
 * y down the page), so "0 60" pulls down the page at 60 radii/s²; its length is at most 400.
 * The ground holds a resting ball where the pull is at most the rolling deceleration
 * (data-roll-decel, 40 by default): a gentler slope only bends the ball's path.
 *
 * A wall (or its group inside the walls layer) may be a bumper: data-restitution, its own k
 * (0..2: above 1 it gives energy), and data-kick, a push away from it at every contact, in
 * ball radii per second (0..150, a full-power shot's speed at most).
 *
 * A mover's group (the movers layer, shared/level/movers.js) carries its motion: data-period
 * (seconds, 0.5..3600 in size), data-phase (0 to below 1), data-restitution (0..1), with
 * their ranges here.
 *
 * The nearest of these above a shape counts, up to and including the layer named for its role:
 * a sublayer that belongs to that layer (parse.js) is one more group on the way.
 *
 * Wind direction is where the wind blows towards, clockwise from the +x axis
 * of the page (0 = to the right, 90 = down the page), default 0.
 */
import { attr, attributes } from './dom.js';
import { parseNumber, parseNumberList } from './numbers.js';
import { problem, quote } from './problems.js';
import { ZONE_KIND } from '../zone-kinds.js';
import { GAME_DEFAULTS } from '../game/defaults.js';

/** @typedef {import('./problems.js').Problem} Problem */
/**
 * @typedef {{ restitution?: number, rollDecel?: number,
 *   wind?: { speedMps: number, directionDeg: number } }} LevelSettings
 */

export const SETTING_RANGES = Object.freeze({
  par: { min: 1, max: 20 },
  restitution: { min: 0, max: 1 },
  rollDecel: { min: 1, max: 500 },
  windSpeedMps: { min: 0, max: 30 },
  windDirectionDeg: { min: 0, max: 360 },
  decelMultiplier: { min: 1, max: 50 },
  wallRestitution: { min: 0, max: 2 },
  /** A kick is at most a full-power shot (shared/game/defaults.js). */
  wallKickRadiiPerS: { min: 0, max: GAME_DEFAULTS.maxShotSpeedRadiiPerS },
  slopeRadiiPerS2: { min: 0, max: 400 },
  /** A mover's data-period, seconds, in size (a negative period turns anticlockwise). */
  moverPeriodS: { min: 0.5, max: 3600 },
  /** A mover's data-phase, a fraction of its period: from 0 to below 1. */
  moverPhase: { min: 0, max: 1 },
  /** A mover's own data-restitution (the physics' range for a mover, shared/physics/movers.js). */
  moverRestitution: { min: 0, max: 1 },
});

/** The attributes on a wall that make it a bumper (shared/physics/bumpers.js). */
export const WALL_RESTITUTION = 'data-restitution';
export const WALL_KICK = 'data-kick';

/** The attribute on a sand shape that sets its own multiplier of the rolling deceleration. */
export const ZONE_MULTIPLIER = 'data-decel-multiplier';

/** The attribute on a slope shape: its pull, "gx gy" in ball radii per s². */
export const ZONE_SLOPE = 'data-slope';

const KNOWN = ['data-par', 'data-restitution', 'data-roll-decel', 'data-wind'];

/**
 * @param {Element} root
 * @returns {{ par: number | null, settings: LevelSettings, errors: Problem[], warnings: Problem[] }}
 */
export function readSettings(root) {
  const rootId = attr(root, 'id');
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  /** @type {LevelSettings} */
  const settings = {};
  let par = null;

  /** @type {(name: string, text: string, range: { min: number, max: number }, unit: string, integer?: boolean) => number | null} */
  const number = (name, text, range, unit, integer = false) =>
    rangedNumber(errors, rootId, name, text, range, unit, integer);

  const parText = attr(root, 'data-par');
  if (parText !== null) par = number('data-par', parText, SETTING_RANGES.par, ' strokes', true);

  const restitution = attr(root, 'data-restitution');
  if (restitution !== null) {
    const k = number('data-restitution', restitution, SETTING_RANGES.restitution, '');
    if (k !== null) settings.restitution = k;
  }

  const decel = attr(root, 'data-roll-decel');
  if (decel !== null) {
    const a = number(
      'data-roll-decel',
      decel,
      SETTING_RANGES.rollDecel,
      ' ball radii per second squared',
    );
    if (a !== null) settings.rollDecel = a;
  }

  const wind = attr(root, 'data-wind');
  if (wind !== null) {
    const parts = parseNumberList(wind);
    if (!parts || parts.length < 1 || parts.length > 2) {
      errors.push(
        problem(
          'SETTING_INVALID',
          `data-wind=${quote(wind)} must be a speed in m/s, optionally followed by a direction in degrees, e.g. "6 45".`,
          rootId,
        ),
      );
    } else {
      const speed = number(
        'data-wind (speed)',
        String(parts[0]),
        SETTING_RANGES.windSpeedMps,
        ' m/s',
      );
      const direction =
        parts.length === 2
          ? number(
              'data-wind (direction)',
              String(parts[1]),
              SETTING_RANGES.windDirectionDeg,
              ' degrees',
            )
          : 0;
      if (speed !== null && direction !== null) {
        settings.wind = { speedMps: speed, directionDeg: direction === 360 ? 0 : direction };
      }
    }
  }

  for (const a of attributes(root)) {
    if (a.ns === null && a.localName.startsWith('data-') && !KNOWN.includes(a.localName)) {
      warnings.push(
        problem(
          'SETTING_UNKNOWN',
          `${quote(a.localName, 40)} is not a level setting and is ignored.`,
          rootId,
        ),
      );
    }
  }
  return { par, settings, errors, warnings };
}

/**
 * A sand or water shape's own multiplier of the rolling deceleration, read from the shape or
 * the nearest group above it inside its layer. On water it means nothing: a warning.
 * @param {{ el: Element, layer: { home: { el: Element } }, kind: string, id: string | null, describe: string }} obj
 * @returns {{ value: number | null, errors: Problem[], warnings: Problem[] }}
 */
export function readZoneMultiplier(obj) {
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  let text = null;
  for (let el = obj.el; el; el = /** @type {Element} */ (el.parentNode)) {
    text = attr(el, ZONE_MULTIPLIER);
    if (text !== null || el === obj.layer.home.el) break;
  }
  if (text === null) return { value: null, errors, warnings };
  if (!ZONE_KIND[obj.kind]?.slows) {
    const slowing = Object.values(ZONE_KIND).filter((k) => k.slows);
    warnings.push(
      problem(
        'SETTING_UNKNOWN',
        `${ZONE_MULTIPLIER} on ${obj.describe} is ignored: only ${slowing.map((k) => k.name).join(' and ')} slows the ball.`,
        obj.id,
      ),
    );
    return { value: null, errors, warnings };
  }
  const value = rangedNumber(
    errors,
    obj.id,
    `${ZONE_MULTIPLIER} of ${obj.describe}`,
    text,
    SETTING_RANGES.decelMultiplier,
    ' times the rolling deceleration',
  );
  return { value, errors, warnings };
}

/**
 * A slope shape's pull (data-slope="gx gy", ball radii per s²), read from the shape or the
 * nearest group above it inside its layer: required on a slope, ignored with a warning on any
 * other zone.
 * @param {{ el: Element, layer: { home: { el: Element } }, kind: string, id: string | null, describe: string }} obj
 * @returns {{ value: [number, number] | null, errors: Problem[], warnings: Problem[] }}
 */
export function readZoneSlope(obj) {
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  let text = null;
  for (let el = obj.el; el; el = /** @type {Element} */ (el.parentNode)) {
    text = attr(el, ZONE_SLOPE);
    if (text !== null || el === obj.layer.home.el) break;
  }
  const pulls = ZONE_KIND[obj.kind]?.pulls === true;
  if (!pulls) {
    if (text !== null) {
      warnings.push(
        problem(
          'SETTING_UNKNOWN',
          `${ZONE_SLOPE} on ${obj.describe} is ignored: only a shape in the slopes layer is a slope.`,
          obj.id,
        ),
      );
    }
    return { value: null, errors, warnings };
  }
  const example = `e.g. ${ZONE_SLOPE}="0 60" pulls down the page at 60 ball radii per s²`;
  if (text === null) {
    errors.push(
      problem(
        'SLOPE_MISSING',
        `${obj.describe} is a slope but has no ${ZONE_SLOPE}="gx gy" (which way and how hard it pulls the ball; ${example}).`,
        obj.id,
      ),
    );
    return { value: null, errors, warnings };
  }
  const parts = parseNumberList(text);
  if (!parts || parts.length !== 2) {
    errors.push(
      problem(
        'SETTING_INVALID',
        `${ZONE_SLOPE} of ${obj.describe}=${quote(text)} must be two numbers "gx gy" (${example}).`,
        obj.id,
      ),
    );
    return { value: null, errors, warnings };
  }
  const [gx, gy] = parts;
  const length = Math.sqrt(gx * gx + gy * gy);
  const range = SETTING_RANGES.slopeRadiiPerS2;
  if (!(length > range.min && length <= range.max)) {
    errors.push(
      problem(
        'SETTING_OUT_OF_RANGE',
        `${ZONE_SLOPE} of ${obj.describe}=${quote(text)} is out of range: its length must be above ${range.min} and at most ${range.max} ball radii per s².`,
        obj.id,
      ),
    );
    return { value: null, errors, warnings };
  }
  return { value: [gx, gy], errors, warnings };
}

/**
 * A wall's bumper attributes, read from the shape or the nearest group above it inside the
 * walls layer (each attribute on its own: the nearest that has it).
 * @param {{ el: Element, layer: { home: { el: Element } }, id: string | null, describe: string }} obj
 * @returns {{ restitution: number | null, kick: number | null, errors: Problem[] }}
 */
export function readWallBumper(obj) {
  /** @type {Problem[]} */
  const errors = [];
  /** @param {string} name */
  const nearest = (name) => {
    for (let el = obj.el; el; el = /** @type {Element} */ (el.parentNode)) {
      const text = attr(el, name);
      if (text !== null || el === obj.layer.home.el) return text;
    }
    return null;
  };
  const read = (
    /** @type {string} */ name,
    /** @type {{ min: number, max: number }} */ range,
    /** @type {string} */ unit,
  ) => {
    const text = nearest(name);
    return text === null
      ? null
      : rangedNumber(errors, obj.id, `${name} of ${obj.describe}`, text, range, unit);
  };
  return {
    restitution: read(WALL_RESTITUTION, SETTING_RANGES.wallRestitution, ''),
    kick: read(WALL_KICK, SETTING_RANGES.wallKickRadiiPerS, ' ball radii per second'),
    errors,
  };
}

/**
 * A number attribute checked against its range; a bad one is pushed onto `errors`.
 * @param {Problem[]} errors
 * @param {string | null} elementId
 * @param {string} name
 * @param {string} text
 * @param {{ min: number, max: number }} range
 * @param {string} unit
 * @param {boolean} [integer]
 * @returns {number | null}
 */
function rangedNumber(errors, elementId, name, text, range, unit, integer = false) {
  const value = parseNumber(text);
  if (Number.isNaN(value) || (integer && !Number.isInteger(value))) {
    errors.push(
      problem(
        'SETTING_INVALID',
        `${name}=${quote(text)} is not ${integer ? 'a whole number' : 'a number'}.`,
        elementId,
      ),
    );
    return null;
  }
  if (!(value >= range.min && value <= range.max)) {
    errors.push(
      problem(
        'SETTING_OUT_OF_RANGE',
        `${name}=${quote(text)} is out of range: it must be from ${range.min} to ${range.max}${unit}.`,
        elementId,
      ),
    );
    return null;
  }
  return value;
}
