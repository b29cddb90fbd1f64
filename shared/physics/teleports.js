/**
 * Teleporters: an entry circle (x, y, R) and an exit point. When the ball's centre enters the
 * circle (crosses it from outside), it moves at that exact time to the exit point with the
 * same velocity, and goes on. A centre that is already inside (it can only start there) does
 * not teleport until it has left and comes in again. An exit may not lie inside an entry
 * circle, within the ball's radius of a wall, or in water (definition.js refuses such a
 * world, naming both), so a ball always arrives somewhere it can be.
 *
 * The swept solver finds the entry as an exact distance along the current straight piece
 * (the chord of the path in the circle, as for the cup), so the time of the jump does not
 * depend on the step; the seed's discrete solver teleports a centre found inside a circle at
 * the end of a step.
 *
 * Geometry, built once per world:
 *   entry: x y R per teleporter;  exit: x y per teleporter.
 * @typedef {{ count: number, entry: Float64Array, exit: Float64Array }} Teleports
 */
import * as queryLayout from './broadphase.js';
import * as kinematicsConstants from './kinematics.js';

const { Q_PX, Q_PY, Q_RESULT, Q_SMAX, Q_UX, Q_UY } = queryLayout;
const { NEVER } = kinematicsConstants;
const { sqrt } = Math;

/**
 * @param {import('./definition.js').Teleport[]} list
 * @returns {Teleports}
 */
export function buildTeleports(list) {
  const entry = new Float64Array(3 * list.length);
  const exit = new Float64Array(2 * list.length);
  list.forEach((t, i) => {
    entry.set([t.entry.x, t.entry.y, t.entry.r], 3 * i);
    exit.set([t.exit.x, t.exit.y], 2 * i);
  });
  return { count: list.length, entry, exit };
}

/**
 * The nearest entry into a teleporter's circle along the query's path p + u s, 0 <= s <=
 * q[Q_SMAX], into q[Q_RESULT] (Infinity if none) and its teleporter's index into found[0]. A
 * start within tolLen outside a circle, moving in, enters at once (s = 0): a piece that ended
 * on the circle by rounding still teleports; a path that only grazes a circle does not enter.
 * @param {Teleports} tp
 * @param {Float64Array} q  path query (broadphase.js)
 * @param {number} tolLen
 * @param {Int32Array} found
 */
export function teleportDistance(tp, q, tolLen, found) {
  q[Q_RESULT] = NEVER;
  found[0] = -1;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const sMax = q[Q_SMAX];
  const e = tp.entry;
  for (let i = 0; i < tp.count; i++) {
    const mx = px - e[3 * i];
    const my = py - e[3 * i + 1];
    const r = e[3 * i + 2];
    const mu = mx * ux + my * uy;
    if (mu >= 0) continue; // moving away from the centre: never entering
    const h2 = (mx * uy - my * ux) * (mx * uy - my * ux);
    if (h2 >= r * r) continue; // passes outside, or grazes
    const sIn = -mu - sqrt(r * r - h2);
    // Inside already (by more than tolLen): it entered before, or started there.
    if (sIn < -tolLen) continue;
    const s = sIn > 0 ? sIn : 0;
    if (s <= sMax && s < q[Q_RESULT]) {
      q[Q_RESULT] = s;
      found[0] = i;
    }
  }
}

/**
 * The teleporter whose circle holds the point (x, y), or -1 (the discrete solver's test).
 * @param {Teleports} tp
 * @param {number} x
 * @param {number} y
 */
export function teleportAt(tp, x, y) {
  const e = tp.entry;
  for (let i = 0; i < tp.count; i++) {
    const dx = x - e[3 * i];
    const dy = y - e[3 * i + 1];
    if (dx * dx + dy * dy < e[3 * i + 2] * e[3 * i + 2]) return i;
  }
  return -1;
}
