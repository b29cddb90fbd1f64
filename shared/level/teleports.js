/**
 * Teleporters in a level: the `teleports` layer holds circles. A circle with `data-exit`
 * naming another circle's id (`data-exit="exit-a"`, or `"#exit-a"`) is an entry: a ball whose
 * centre enters it comes out at the centre of the named circle (shared/physics/teleports.js).
 * The named circles are the exits; they must be in the layer too. Any other object there is
 * neither and is ignored with a warning. Colour each pair alike in the artwork: players see
 * the artwork, and the game draws each pair's rings in one colour over it.
 *
 * Where an exit may lie (not within a wall's reach, in an entry, or in water) is checked with
 * the tee and the cup (validate.js), naming both elements.
 */
import { attr } from './dom.js';
import { problem, quote } from './problems.js';

/** The attribute of an entry circle that names its exit circle. */
export const EXIT_ATTRIBUTE = 'data-exit';

/**
 * @typedef {{ id: string, entry: { x: number, y: number, r: number },
 *   exit: { x: number, y: number }, exitId: string }} LevelTeleport
 */

/**
 * @param {import('./parse.js').GameplayObject[]} objects  the teleports layer's
 * @param {(obj: import('./parse.js').GameplayObject) =>
 *   { circle: { x: number, y: number, r: number } } | { error: import('./problems.js').Problem }} circleOf
 * @returns {{ teleports: LevelTeleport[], errors: import('./problems.js').Problem[],
 *   warnings: import('./problems.js').Problem[] }}
 */
export function readTeleports(objects, circleOf) {
  /** @type {import('./problems.js').Problem[]} */
  const errors = [];
  /** @type {import('./problems.js').Problem[]} */
  const warnings = [];
  /** @type {Map<string, { x: number, y: number, r: number }>} */
  const circles = new Map();
  /** @type {Map<import('./parse.js').GameplayObject, { x: number, y: number, r: number }>} */
  const circleOfObject = new Map();
  for (const obj of objects) {
    const c = circleOf(obj);
    if ('error' in c) {
      errors.push(c.error);
      continue;
    }
    circleOfObject.set(obj, c.circle);
    if (obj.id) circles.set(obj.id, c.circle);
  }
  const exitIds = new Set();
  /** @type {LevelTeleport[]} */
  const teleports = [];
  for (const [obj, circle] of circleOfObject) {
    const named = attr(obj.el, EXIT_ATTRIBUTE);
    if (named === null) continue;
    const exitId = named.trim().replace(/^#/, '');
    const exit = circles.get(exitId);
    const label = `The teleporter ${obj.id ? quote(obj.id) : obj.describe}`;
    if (!exit) {
      errors.push(
        problem(
          'TELEPORT_EXIT_MISSING',
          `${label} names its exit ${quote(named)}, which is no circle of the "teleports" layer.`,
          obj.id,
        ),
      );
      continue;
    }
    if (exitId === obj.id) {
      errors.push(problem('TELEPORT_EXIT_MISSING', `${label} names itself as its exit.`, obj.id));
      continue;
    }
    exitIds.add(exitId);
    teleports.push({
      id: obj.id ?? obj.describe,
      entry: { x: circle.x, y: circle.y, r: circle.r },
      exit: { x: exit.x, y: exit.y },
      exitId,
    });
  }
  for (const obj of circleOfObject.keys()) {
    if (attr(obj.el, EXIT_ATTRIBUTE) !== null || (obj.id && exitIds.has(obj.id))) continue;
    warnings.push(
      problem(
        'TELEPORT_UNPAIRED',
        `${obj.describe} in the "teleports" layer is neither an entry (no ${EXIT_ATTRIBUTE}) nor an exit any entry names; it is ignored.`,
        obj.id,
      ),
    );
  }
  return { teleports, errors, warnings };
}
