/**
 * Movers in a level (issue 16): the `movers` layer holds groups, each one mover: a rigid set of
 * wall segments (the group's lines and shapes, read as walls are) that moves on the hole clock
 * (shared/physics/movers.js, the one home of the model). Its motion is in attributes on the
 * group, set in Inkscape's XML editor:
 *
 * | attribute          | meaning                                                              |
 * | ------------------ | -------------------------------------------------------------------- |
 * | data-motion        | "rotate" or "slide" (required)                                       |
 * | data-pivot         | rotate: "px py", the point it turns about (required for rotate)      |
 * | data-offset        | slide: "dx dy", how far it slides out (required for slide)           |
 * | data-period        | seconds per turn or per slide out and back, at least 0.5 in size;    |
 * |                    | negative turns a rotor anticlockwise on screen (required)            |
 * | data-phase         | where in its period it is at hole time 0, from 0 to below 1 (default 0) |
 * | data-restitution   | its own bounciness k, 0 to 1 (default the level's)                   |
 *
 * The pivot is a point and the offset a vector in the group's own coordinates, the ones its
 * children are drawn in: both go through the group's transform (and every transform above it)
 * to root user units, exactly as the segments do, so moving or scaling the group in Inkscape
 * carries its pivot along. The motion itself happens in root user units: a rotor turns in the
 * page's axes whatever the group's transform.
 *
 * readMovers reads each group's attributes and builds the physics' mover definitions, checked
 * at last by the physics' own normalizeMovers; checkMovers (after the tee and the cup are
 * known) checks the speeds against the full-power shot and the swept areas against the tee,
 * the cup and the teleporters' exits, with the physics' own speed bound and swept areas.
 */
import { attr } from './dom.js';
import { round6 } from './geometry.js';
import { parseNumber, parseNumberList } from './numbers.js';
import { problem, quote } from './problems.js';
import { segmentDistance } from './route-proof.js';
import { SETTING_RANGES } from './settings.js';
import { apply } from './transform.js';
import { GAME_DEFAULTS } from '../game/defaults.js';
import { finiteNumber } from '../physics/definition.js';
import { PhysicsDefinitionError } from '../physics/errors.js';
import { segmentDistance as pointToSegment } from '../physics/free-space.js';
import { ROTATE, buildMovers, inSweptArea, normalizeMovers } from '../physics/movers.js';
import { ZONE_KIND } from '../zone-kinds.js';

/** @typedef {import('./problems.js').Problem} Problem */
/** @typedef {import('./parse.js').MoverGroup} MoverGroup */

/** @param {string} s */
const capital = (s) => s.charAt(0).toUpperCase() + s.slice(1);

/** The attributes of a mover's group. */
export const MOVER_ATTRIBUTES = Object.freeze({
  motion: 'data-motion',
  pivot: 'data-pivot',
  offset: 'data-offset',
  period: 'data-period',
  phase: 'data-phase',
  restitution: 'data-restitution',
});

/**
 * A mover as the level gives it: the physics' definition (createWorld's `movers`, in root user
 * units and seconds) with the id of its group.
 * @typedef {{ id: string, segments: number[][],
 *   motion: { kind: 'rotate', pivot: [number, number], periodS: number, phase: number }
 *     | { kind: 'slide', offset: [number, number], periodS: number, phase: number },
 *   restitution?: number }} LevelMover
 */

/**
 * @param {{ group: MoverGroup, segments: number[][], rejected: boolean }[]} groups  every
 *   group of the movers layer with the segments its objects gave; rejected: one of its objects
 *   was an error already
 * @param {{ maxMovers: number, maxMoverSegments: number, maxCoordinate: number }} limits
 * @param {Map<string, number>} counters  scene.js reportedId's, for groups without an id
 * @returns {{ movers: LevelMover[], errors: Problem[], warnings: Problem[] }}
 */
export function readMovers(groups, limits, counters) {
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  /** @type {LevelMover[]} */
  const movers = [];
  if (groups.length > limits.maxMovers) {
    errors.push(
      problem(
        'TOO_MANY_MOVERS',
        `The "movers" layer has ${groups.length} groups; a hole may have at most ${limits.maxMovers} movers.`,
        groups[limits.maxMovers].group.id,
      ),
    );
    return { movers, errors, warnings };
  }
  const total = groups.reduce((n, g) => n + g.segments.length, 0);
  if (total > limits.maxMoverSegments) {
    errors.push(
      problem(
        'TOO_MANY_MOVER_SEGMENTS',
        `The movers have ${total} segments together; at most ${limits.maxMoverSegments} are allowed.`,
        null,
      ),
    );
    return { movers, errors, warnings };
  }
  for (const { group, segments, rejected } of groups) {
    const id = group.id ?? reportedGroupId(counters);
    const read = readMotion(group, limits);
    errors.push(...read.errors);
    warnings.push(...read.warnings);
    if (segments.length === 0) {
      // A group whose every object was refused already says so; an empty one is its own error.
      if (!rejected) {
        errors.push(
          problem(
            'MOVER_EMPTY',
            `${capital(group.describe)} is a mover with ${group.elements === 0 ? 'nothing in it' : 'no lines of any length'}; a mover is the lines and shapes of its group.`,
            group.id,
          ),
        );
      }
      continue;
    }
    if (rejected || !read.motion) continue;
    /** @type {LevelMover} */
    const mover = {
      id,
      segments,
      motion: read.motion,
      ...(read.restitution === null ? {} : { restitution: read.restitution }),
    };
    // The physics' own check of the definition, the last word (the checks above name the
    // attribute; this one catches anything they let through).
    try {
      normalizeMovers([mover], finiteNumber, 0);
    } catch (err) {
      if (!(err instanceof PhysicsDefinitionError)) throw err;
      errors.push(
        problem(
          'MOVER_INVALID',
          `${capital(group.describe)} cannot move: ${quote(err.detail, 120)} (${err.field.replace('movers[0]', 'mover')}).`,
          group.id,
        ),
      );
      continue;
    }
    movers.push(mover);
  }
  return { movers, errors, warnings };
}

/**
 * "movers/g[n]", the id of a group without one (scene.js reportedId's form).
 * @param {Map<string, number>} counters
 */
function reportedGroupId(counters) {
  const n = (counters.get('movers/g') ?? 0) + 1;
  counters.set('movers/g', n);
  return `movers/g[${n}]`;
}

/**
 * A group's motion attributes, each checked, the pivot and offset taken to root user units.
 * @param {MoverGroup} group
 * @param {{ maxCoordinate: number }} limits
 * @returns {{ motion: LevelMover['motion'] | null, restitution: number | null,
 *   errors: Problem[], warnings: Problem[] }}
 */
function readMotion(group, limits) {
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  const { el, id, describe } = group;
  const A = MOVER_ATTRIBUTES;
  const none = { motion: null, restitution: null, errors, warnings };
  const kindText = attr(el, A.motion);
  if (kindText === null) {
    errors.push(
      problem(
        'MOVER_SETTING_MISSING',
        `${capital(describe)} is a mover without ${A.motion} (${quote('rotate')} or ${quote('slide')}).`,
        id,
      ),
    );
    return none;
  }
  const kind = kindText.trim().toLowerCase();
  if (kind !== 'rotate' && kind !== 'slide') {
    errors.push(
      problem(
        'SETTING_INVALID',
        `${capital(describe)} has ${A.motion}=${quote(kindText)}, which must be "rotate" or "slide".`,
        id,
      ),
    );
    return none;
  }
  const key = kind === 'rotate' ? A.pivot : A.offset;
  const other = kind === 'rotate' ? A.offset : A.pivot;
  if (attr(el, other) !== null) {
    warnings.push(
      problem(
        'SETTING_UNKNOWN',
        `${capital(describe)} has ${other}, which is ignored: a mover that ${kind === 'rotate' ? 'rotates has a pivot' : 'slides has an offset'}.`,
        id,
      ),
    );
  }
  const pairText = attr(el, key);
  let pair = null;
  if (pairText === null) {
    errors.push(
      problem(
        'MOVER_SETTING_MISSING',
        `${capital(describe)} ${kind === 'rotate' ? 'rotates but has no' : 'slides but has no'} ${key}="${kind === 'rotate' ? 'px py' : 'dx dy'}".`,
        id,
      ),
    );
  } else {
    const parts = parseNumberList(pairText);
    if (!parts || parts.length !== 2 || !parts.every(Number.isFinite)) {
      errors.push(
        problem(
          'SETTING_INVALID',
          `${capital(describe)} has ${key}=${quote(pairText)}, which must be two numbers "${kind === 'rotate' ? 'px py' : 'dx dy'}".`,
          id,
        ),
      );
    } else {
      const m = group.ctm;
      // The pivot is a point (the whole transform); the offset a vector (its linear part).
      const [x, y] =
        kind === 'rotate'
          ? apply(m, parts[0], parts[1])
          : [m[0] * parts[0] + m[2] * parts[1], m[1] * parts[0] + m[3] * parts[1]];
      if (!(Math.abs(x) < limits.maxCoordinate && Math.abs(y) < limits.maxCoordinate)) {
        errors.push(
          problem(
            'COORDINATE_OUT_OF_RANGE',
            `${capital(describe)} has ${key}=${quote(pairText)}, which is (${x}, ${y}) after its transforms, beyond ±${limits.maxCoordinate}.`,
            id,
          ),
        );
      } else if (kind === 'slide' && round6(x) === 0 && round6(y) === 0) {
        errors.push(
          problem(
            'SETTING_OUT_OF_RANGE',
            `${capital(describe)} has ${key}=${quote(pairText)}, which does not move it: a slide needs an offset.`,
            id,
          ),
        );
      } else {
        pair = /** @type {[number, number]} */ ([round6(x), round6(y)]);
      }
    }
  }
  const periodText = attr(el, A.period);
  let periodS = null;
  if (periodText === null) {
    errors.push(
      problem(
        'MOVER_SETTING_MISSING',
        `${capital(describe)} is a mover without ${A.period} (seconds per ${kind === 'rotate' ? 'turn' : 'slide out and back'}, e.g. ${A.period}="4").`,
        id,
      ),
    );
  } else {
    const range = SETTING_RANGES.moverPeriodS;
    const value = parseNumber(periodText);
    if (Number.isNaN(value)) {
      errors.push(
        problem(
          'SETTING_INVALID',
          `${capital(describe)} has ${A.period}=${quote(periodText)}, which is not a number.`,
          id,
        ),
      );
    } else if (!(Math.abs(value) >= range.min && Math.abs(value) <= range.max)) {
      errors.push(
        problem(
          'SETTING_OUT_OF_RANGE',
          `${capital(describe)} has ${A.period}=${quote(periodText)}, out of range: its size must be from ${range.min} to ${range.max} seconds (negative turns anticlockwise).`,
          id,
        ),
      );
    } else periodS = value;
  }
  const phase = optionalNumber(errors, group, A.phase, SETTING_RANGES.moverPhase, true);
  const restitution = optionalNumber(
    errors,
    group,
    A.restitution,
    SETTING_RANGES.moverRestitution,
    false,
  );
  if (pair === null || periodS === null || phase === undefined || restitution === undefined) {
    return none;
  }
  const motion =
    kind === 'rotate'
      ? { kind: /** @type {'rotate'} */ ('rotate'), pivot: pair, periodS, phase: phase ?? 0 }
      : { kind: /** @type {'slide'} */ ('slide'), offset: pair, periodS, phase: phase ?? 0 };
  return { motion, restitution, errors, warnings };
}

/**
 * An optional number attribute of a group: null when absent, undefined when bad (an error).
 * @param {Problem[]} errors
 * @param {MoverGroup} group
 * @param {string} name
 * @param {{ min: number, max: number }} range
 * @param {boolean} belowMax  the range excludes its max
 * @returns {number | null | undefined}
 */
function optionalNumber(errors, group, name, range, belowMax) {
  const text = attr(group.el, name);
  if (text === null) return null;
  const value = parseNumber(text);
  if (Number.isNaN(value)) {
    errors.push(
      problem(
        'SETTING_INVALID',
        `${capital(group.describe)} has ${name}=${quote(text)}, which is not a number.`,
        group.id,
      ),
    );
    return undefined;
  }
  if (!(value >= range.min && (belowMax ? value < range.max : value <= range.max))) {
    errors.push(
      problem(
        'SETTING_OUT_OF_RANGE',
        `${capital(group.describe)} has ${name}=${quote(text)}, out of range: it must be from ${range.min} to ${belowMax ? 'below ' : ''}${range.max}.`,
        group.id,
      ),
    );
    return undefined;
  }
  return value;
}

/**
 * The checks of the movers against the rest of the hole: no mover faster than a full-power
 * shot (the physics' speed bound of each point, movers.js), none sweeping over the ball on the
 * tee, the cup or a teleporter's exit (the physics' swept areas: a circle of radius R at
 * (x, y) is clear when inSweptArea(.., R, x, y) is false), and no slopes beside them (the
 * physics refuses the two together for now). A wall within a ball's diameter of what a mover
 * sweeps is a warning: a ball there can be caught between them, where the physics' pinch rule
 * lets the mover pass through it (docs/physics.md, "The pinch rule").
 * @param {{ movers: LevelMover[], ball: { x: number, y: number, r: number },
 *   cup: { x: number, y: number, r: number },
 *   zones: { kind: string, id: string }[], walls: { id: string, segments: number[][] }[],
 *   teleports: import('./teleports.js').LevelTeleport[],
 *   teeId: string | null, cupId: string | null }} scene
 * @returns {{ errors: Problem[], warnings: Problem[] }}
 */
export function checkMovers(scene) {
  const { movers, ball, cup } = scene;
  /** @type {Problem[]} */
  const errors = [];
  /** @type {Problem[]} */
  const warnings = [];
  if (movers.length === 0) return { errors, warnings };
  const slope = scene.zones.find((z) => ZONE_KIND[z.kind]?.pulls);
  if (slope) {
    errors.push(
      problem(
        'MOVERS_WITH_SLOPES',
        `The hole has movers (${quote(movers[0].id)}) and slopes (${quote(slope.id)}); a hole cannot have both yet.`,
        movers[0].id,
      ),
    );
  }
  // The full-power shot, in scene units per second (shared/game/world.js holePhysics).
  const maxShotSpeed = GAME_DEFAULTS.maxShotSpeedRadiiPerS * ball.r;
  for (const mover of movers) {
    const label = `The mover ${quote(mover.id)}`;
    const mv = buildMovers(normalizeMovers([mover], finiteNumber, 0));
    if (mv.maxSpeed > maxShotSpeed) {
      const far = mover.motion.kind === 'rotate' ? 'its farthest point moves' : 'it slides';
      errors.push(
        problem(
          'MOVER_TOO_FAST',
          `${label} is too fast: with ${MOVER_ATTRIBUTES.period}="${mover.motion.periodS}" ${far} at ${round6(mv.maxSpeed / ball.r)} ball radii per second, above a full-power shot's ${GAME_DEFAULTS.maxShotSpeedRadiiPerS}.`,
          mover.id,
        ),
      );
    }
    const sweeps = [
      { code: 'MOVER_SWEEPS_TEE', what: 'the ball on the tee', c: ball, id: scene.teeId },
      { code: 'MOVER_SWEEPS_CUP', what: 'the cup', c: cup, id: scene.cupId },
    ];
    for (const { code, what, c, id } of sweeps) {
      if (inSweptArea(mv, 0, c.r, c.x, c.y)) {
        errors.push(
          problem(
            code,
            `${label} sweeps over ${what}${id ? ` ${quote(id)}` : ''} at (${c.x}, ${c.y}) with radius ${c.r}.`,
            mover.id,
          ),
        );
      }
    }
    for (const tp of scene.teleports) {
      if (inSweptArea(mv, 0, ball.r, tp.exit.x, tp.exit.y)) {
        errors.push(
          problem(
            'TELEPORT_EXIT_BLOCKED',
            `The exit ${quote(tp.exitId)} of the teleporter ${quote(tp.id)} at (${tp.exit.x}, ${tp.exit.y}) is in the area the mover ${quote(mover.id)} sweeps.`,
            tp.id,
          ),
        );
      }
    }
    const wall = scene.walls.find((w) => w.segments.some((q) => nearSweep(mv, q, 2 * ball.r)));
    if (wall) {
      warnings.push(
        problem(
          'MOVER_PINCH',
          `${label} passes within a ball's diameter (${round6(2 * ball.r)}) of the wall ${quote(wall.id)}: a ball there can be caught between them, and the mover then passes through it.`,
          mover.id,
        ),
      );
    }
  }
  return { errors, warnings };
}

/**
 * Whether some point of the wall segment q lies within `gap` of the area the one mover of mv
 * sweeps (movers.js inSweptArea's areas). Rotate: the distances from the pivot along q cover
 * [least, largest] continuously, so q meets a segment's annulus grown by gap exactly when the
 * two ranges overlap. Slide: the parallelogram is convex, so q comes within gap of it exactly
 * when an end of q does (inSweptArea) or q comes within gap of one of its four edges.
 * @param {import('../physics/movers.js').Movers} mv
 * @param {number[]} q  x1 y1 x2 y2
 * @param {number} gap
 */
function nearSweep(mv, q, gap) {
  const [x1, y1, x2, y2] = q;
  // mv holds one mover: its motion is motion[0 .. MOTION_STRIDE) (kind, then pivot or offset).
  const { motion, reach, seg } = mv;
  const ax = motion[1];
  const ay = motion[2];
  if (motion[0] === ROTATE) {
    const least = pointToSegment(x1, y1, x2, y2, ax, ay);
    const largest = Math.max(Math.hypot(x1 - ax, y1 - ay), Math.hypot(x2 - ax, y2 - ay));
    for (let j = 0; j < mv.segCount; j++) {
      if (least < reach[2 * j + 1] + gap && largest > reach[2 * j] - gap) return true;
    }
    return false;
  }
  if (inSweptArea(mv, 0, gap, x1, y1) || inSweptArea(mv, 0, gap, x2, y2)) return true;
  for (let j = 0; j < mv.segCount; j++) {
    const [px, py, qx, qy] = seg.subarray(4 * j, 4 * j + 4);
    const edges = [
      [px, py, qx, qy],
      [px + ax, py + ay, qx + ax, qy + ay],
      [px, py, px + ax, py + ay],
      [qx, qy, qx + ax, qy + ay],
    ];
    if (edges.some((e) => segmentDistance(q, e) < gap)) return true;
  }
  return false;
}
