/**
 * One-way walls. For a one-way segment from (x1, y1) to (x2, y2), n = (y1 - y2, x2 - x1) / L
 * is its "way through": a ball moving along n (v . n > 0) passes freely. It bounces like any
 * wall only when it touches the segment's capsule (the points within r of the segment) from
 * the side n points to, with its centre on that side and moving against n (v . n < 0):
 * there the face, offset r along n, and the halves of the two end circles on that side. Every
 * other touch is ignored, so a ball that passed through and comes back is stopped by the
 * wall's near side again, and one that stopped astride the line rolls out either way.
 *
 * One-way walls are kept apart from the other walls (their grid, free space and contacts):
 * there are few on a hole, so each piece of path tests them all, exactly, and a hole without
 * them never does. A contact with one is one impact of its own, with the wall's restitution
 * and kick (bumpers.js), never part of a corner with the others.
 *
 * Geometry, built once per world: per one-way wall x1 y1 x2 y2, its unit direction t, its
 * way n, its length L, and its restitution and kick.
 * @typedef {{ count: number, seg: Float64Array, k: Float64Array, u: Float64Array }} OneWayWalls
 *   seg: x1 y1 x2 y2 tx ty nx ny L per wall (ONE_WAY_STRIDE)
 */
import * as queryLayout from './broadphase.js';
import * as kinematicsConstants from './kinematics.js';
import * as tolerances from './tolerance.js';

const { Q_LIMIT, Q_PX, Q_PY, Q_RESULT, Q_UX, Q_UY } = queryLayout;
const { NEVER } = kinematicsConstants;
const { DIR_TOL } = tolerances;
const { sqrt } = Math;

/** Doubles per one-way wall in OneWayWalls.seg. */
export const ONE_WAY_STRIDE = 9;

/**
 * @param {import('./definition.js').OneWayWall[]} list
 * @returns {OneWayWalls}
 */
export function buildOneWay(list) {
  const seg = new Float64Array(ONE_WAY_STRIDE * list.length);
  const k = new Float64Array(list.length);
  const u = new Float64Array(list.length);
  list.forEach((wall, i) => {
    const [x1, y1, x2, y2] = wall.segment;
    const len = sqrt((x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1));
    const tx = (x2 - x1) / len;
    const ty = (y2 - y1) / len;
    seg.set([x1, y1, x2, y2, tx, ty, -ty, tx, len], ONE_WAY_STRIDE * i);
    k[i] = wall.restitution;
    u[i] = wall.kick;
  });
  return { count: list.length, seg, k, u };
}

/**
 * The first contact with a one-way wall along the query's path p + u s, 0 <= s <=
 * q[Q_LIMIT], that counts (from the side n points to, moving against n): its distance into
 * q[Q_RESULT] (Infinity if none), the wall's index into found[0] and the contact normal
 * (pointing towards the ball) into normal.
 * @param {OneWayWalls} ow
 * @param {number} r  the ball's radius
 * @param {number} tolLen
 * @param {Float64Array} q  path query (broadphase.js)
 * @param {Int32Array} found
 * @param {Float64Array} normal
 */
export function oneWayContact(ow, r, tolLen, q, found, normal) {
  q[Q_RESULT] = NEVER;
  found[0] = -1;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const limit = q[Q_LIMIT];
  const g = ow.seg;
  for (let i = 0; i < ow.count; i++) {
    const o = ONE_WAY_STRIDE * i;
    const nx = g[o + 6];
    const ny = g[o + 7];
    const un = ux * nx + uy * ny;
    // Along the way through (or parallel to the wall): never stopped.
    if (un >= -DIR_TOL) continue;
    const x1 = g[o];
    const y1 = g[o + 1];
    const d0 = (px - x1) * nx + (py - y1) * ny;
    // On the far side, or on the line: the way through, or astride it; ignored.
    if (d0 <= 0) continue;
    // The face: where the centre comes within r of the line, d = r.
    const sFace = d0 > r ? (d0 - r) / -un : 0;
    if (sFace <= limit && sFace < q[Q_RESULT]) {
      const lambda = (px + ux * sFace - x1) * g[o + 4] + (py + uy * sFace - y1) * g[o + 5];
      if (lambda >= -tolLen && lambda <= g[o + 8] + tolLen) {
        q[Q_RESULT] = sFace;
        found[0] = i;
        normal[0] = nx;
        normal[1] = ny;
        continue;
      }
    }
    // The end circles' halves on the n side: the first time the centre is within r of an
    // end while still on that side (d > 0) and closing on it.
    for (let e = 0; e < 2; e++) {
      const vx = g[o + 2 * e];
      const vy = g[o + 2 * e + 1];
      const mx = px - vx;
      const my = py - vy;
      const mu = mx * ux + my * uy;
      if (mu >= 0) continue;
      const c = mx * mx + my * my - r * r;
      let s;
      if (c <= 0) {
        s = 0; // touching already (a ball resting against the end)
      } else {
        const h2 = (mx * uy - my * ux) * (mx * uy - my * ux);
        if (h2 >= r * r) continue;
        s = c / (sqrt(r * r - h2) - mu);
      }
      if (s > limit || s >= q[Q_RESULT]) continue;
      const cx = mx + ux * s;
      const cy = my + uy * s;
      // The half of the circle on the n side only.
      if (cx * nx + cy * ny <= 0) continue;
      const m = sqrt(cx * cx + cy * cy);
      if (m === 0 || -(cx * ux + cy * uy) <= DIR_TOL * m) continue;
      q[Q_RESULT] = s;
      found[0] = i;
      normal[0] = cx / m;
      normal[1] = cy / m;
    }
  }
}
