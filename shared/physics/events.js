/**
 * Events other than walls: the cup, the sand and water zones, and the level's bounds. All are
 * about the ball's centre (a point), and the swept solver finds each as an exact distance
 * along the current straight path p + u s.
 *
 * - Cup (x, y, R): the ball is holed at the first point of its path that is inside the cup
 *   circle (|p - cup| <= R) while its speed is at most the capture speed. On a path the speed
 *   falls monotonically (v^2 = s0^2 - 2 a s), so that point is s = max(s_in, s_capture) where
 *   [s_in, s_out] is the chord of the path in the circle and s_capture = (s0^2 - c^2) / (2 a);
 *   it is holed if that point is still on the chord. Computed afresh for every path piece,
 *   so there is no inside/outside state that rounding could get wrong.
 * - Zones: membership is a function of position (even-odd point-in-polygon). The swept
 *   solver ends a path piece exactly where the centre crosses a zone edge, and decides the
 *   membership of the next piece at a probe point strictly between crossings, never on an
 *   edge; crossings within tolLen of the piece's start are the one it starts on.
 * - Bounds: leaving the rectangle (the centre more than tolLen outside it) ends the shot; the
 *   exit point is where the path meets the rectangle.
 */
import { buildGrid, cellAt, rayBegin, rayNext } from './broadphase.js';
import * as queryLayout from './broadphase.js';
import { freeDistances, pathIsFree } from './free-space.js';
import * as kinematicsConstants from './kinematics.js';
import { ZONE_KIND } from '../zone-kinds.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { Q_AT_X, Q_AT_Y, Q_DECEL, Q_PX, Q_PY, Q_RESULT, Q_SMAX, Q_SPEED, Q_UX, Q_UY } = queryLayout;
const { NEVER } = kinematicsConstants;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { abs, max, min, sqrt } = Math;

/** The physics' codes of the zone kinds (shared/zone-kinds.js): water ends the shot, sand slows. */
export const ZONE_SAND = ZONE_KIND.sand.code;
export const ZONE_WATER = ZONE_KIND.water.code;
export const ZONE_SLOPE = ZONE_KIND.slope.code;

/**
 * Zone geometry, built once per world:
 *   kind:   ZONE_SAND or ZONE_WATER per zone
 *   edge:   x1 y1 x2 y2 per zone edge, zone by zone, each polygon closed
 *   start:  edges of zone z are start[z] .. start[z + 1] - 1
 *   box:    minX minY maxX maxY per zone
 *   grid:   the edges in a broadphase grid (inflated by tolLen only: they are crossed, not hit)
 *   free:   free distance of the grid's cells from the edges (free-space.js)
 *   decel:  multiplier of a per zone (definition.js; 1 for water)
 *   g:      gx gy per zone (0 0 but for slopes); slopes: whether any zone has g != 0
 *   minDecel: the smallest multiplier of a anywhere: min(1, every sand and slope zone's)
 *   found:  [0] the multiplier of a at the point zoneAt was last asked about (1 outside sand
 *           and slopes), [1] [2] g there (0 off slopes); array slots, so that handing the
 *           doubles back allocates nothing
 * @typedef {{ count: number, kind: Uint8Array, edge: Float64Array, start: Int32Array,
 *   box: Float64Array, grid: import('./broadphase.js').Grid, free: Float64Array,
 *   decel: Float64Array, g: Float64Array, slopes: boolean, minDecel: number,
 *   found: Float64Array }} ZoneGeometry
 */

/**
 * @param {import('./definition.js').Zone[]} zones
 * @param {number} tolLen
 * @returns {ZoneGeometry}
 */
export function buildZones(zones, tolLen) {
  const count = zones.length;
  const kind = new Uint8Array(count);
  const decel = new Float64Array(count);
  const g = new Float64Array(2 * count);
  let slopes = false;
  let minDecel = 1;
  const start = new Int32Array(count + 1);
  const box = new Float64Array(count * 4);
  let edges = 0;
  for (let z = 0; z < count; z++) edges += zones[z].polygon.length / 2;
  const edge = new Float64Array(edges * 4);
  let e = 0;
  for (let z = 0; z < count; z++) {
    const poly = zones[z].polygon;
    const n = poly.length / 2;
    kind[z] = ZONE_KIND[zones[z].kind].code;
    decel[z] = zones[z].decelMultiplier;
    g[2 * z] = zones[z].gx;
    g[2 * z + 1] = zones[z].gy;
    if (g[2 * z] !== 0 || g[2 * z + 1] !== 0) slopes = true;
    if (kind[z] !== ZONE_WATER) minDecel = min(minDecel, decel[z]);
    start[z] = e;
    let minX = Infinity;
    let minY = Infinity;
    let maxX = -Infinity;
    let maxY = -Infinity;
    for (let p = 0; p < n; p++) {
      const q = (p + 1) % n;
      edge[4 * e] = poly[2 * p];
      edge[4 * e + 1] = poly[2 * p + 1];
      edge[4 * e + 2] = poly[2 * q];
      edge[4 * e + 3] = poly[2 * q + 1];
      minX = min(minX, poly[2 * p]);
      maxX = max(maxX, poly[2 * p]);
      minY = min(minY, poly[2 * p + 1]);
      maxY = max(maxY, poly[2 * p + 1]);
      e++;
    }
    box.set([minX, minY, maxX, maxY], 4 * z);
  }
  start[count] = e;
  const grid = buildGrid(edge, 2 * tolLen);
  const free = freeDistances(grid, [{ coords: edge, inflate: 2 * tolLen }], false);
  const found = new Float64Array(3);
  return { count, kind, edge, start, box, grid, free, decel, g, slopes, minDecel, found };
}

/**
 * Even-odd point-in-polygon for zone z (half-open in y, so a vertex on the scan line counts
 * once). Only ever asked about points that are not on an edge.
 * @param {ZoneGeometry} zg
 * @param {number} z
 * @param {number} x
 * @param {number} y
 */
export function insideZone(zg, z, x, y) {
  const b = zg.box;
  if (x < b[4 * z] || x > b[4 * z + 2] || y < b[4 * z + 1] || y > b[4 * z + 3]) return false;
  const edge = zg.edge;
  let inside = false;
  for (let e = zg.start[z], end = zg.start[z + 1]; e < end; e++) {
    const ax = edge[4 * e];
    const ay = edge[4 * e + 1];
    const bx = edge[4 * e + 2];
    const by = edge[4 * e + 3];
    if (ay > y !== by > y && x < ax + ((y - ay) * (bx - ax)) / (by - ay)) inside = !inside;
  }
  return inside;
}

/**
 * Which zones contain the point (q[Q_AT_X], q[Q_AT_Y]): returns ZONE_WATER if any water zone
 * does, else the kind of the last sand or slope zone in the list that does (the one drawn on
 * top: the surface), else 0 (water ends the shot, so it wins where zones overlap). Sets
 * zg.found to the surface there: [0] its multiplier of a (1 on plain ground), [1] [2] its g.
 * @param {ZoneGeometry} zg
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function zoneAt(zg, q) {
  const x = q[Q_AT_X];
  const y = q[Q_AT_Y];
  let found = 0;
  zg.found[0] = 1;
  zg.found[1] = 0;
  zg.found[2] = 0;
  for (let z = 0; z < zg.count; z++) {
    if (insideZone(zg, z, x, y)) {
      if (zg.kind[z] === ZONE_WATER) return ZONE_WATER;
      found = zg.kind[z];
      zg.found[0] = zg.decel[z];
      zg.found[1] = zg.g[2 * z];
      zg.found[2] = zg.g[2 * z + 1];
    }
  }
  return found;
}

/**
 * Zone edges crossed by the query's path p + u s, 0 <= s <= sMax. Writes into out:
 *   out[0]  the nearest crossing beyond tolLen (Infinity if none within sMax)
 *   out[1]  1 if some edge is crossed within tolLen of p (the path starts on an edge)
 * An edge (A, B) is crossed at s where p + u s = A + l (B - A): with e = B - A and q = A - p,
 * s = (q x e) / (u x e) and l = (q x u) / (u x e), counted for l in [-eps, 1 + eps], eps being
 * tolLen / |e|, so that a crossing exactly through a vertex is found by both of its edges.
 * @param {ZoneGeometry} zg
 * @param {Float64Array} it  ray walk state (broadphase.js)
 * @param {Uint32Array} edgeStamp
 * @param {number} stamp
 * @param {{ tolLen: number }} w  the world (for its length tolerance)
 * @param {Float64Array} q  path query (broadphase.js)
 * @param {Float64Array} out
 */
export function zoneCrossings(zg, it, edgeStamp, stamp, w, q, out) {
  const tolLen = w.tolLen;
  const grid = zg.grid;
  const edge = zg.edge;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const sMax = q[Q_SMAX];
  // The nearest crossing so far is kept in out[0], not in a local: a double that starts as
  // NEVER and is then assigned computed values would be boxed by the engine.
  out[0] = NEVER;
  out[1] = 0;
  if (pathIsFree(grid, zg.free, q)) return;
  rayBegin(grid, it, q);
  let cell;
  while ((cell = rayNext(grid, it)) >= 0) {
    if (it[10] > out[0]) break;
    for (let k = grid.cellStart[cell], end = grid.cellStart[cell + 1]; k < end; k++) {
      const e = grid.cellItems[k];
      if (edgeStamp[e] === stamp) continue;
      edgeStamp[e] = stamp;
      const ex = edge[4 * e + 2] - edge[4 * e];
      const ey = edge[4 * e + 3] - edge[4 * e + 1];
      const denom = ux * ey - uy * ex;
      if (denom === 0) continue;
      const qx = edge[4 * e] - px;
      const qy = edge[4 * e + 1] - py;
      const s = (qx * ey - qy * ex) / denom;
      const l = (qx * uy - qy * ux) / denom;
      const eps = tolLen / sqrt(ex * ex + ey * ey);
      if (l < -eps || l > 1 + eps || s < -tolLen || s > sMax) continue;
      if (s <= tolLen) out[1] = 1;
      else if (s < out[0]) out[0] = s;
    }
    if (it[11] >= out[0]) break;
  }
}

/**
 * Whether (x, y) is within tolLen of a zone edge (the start of a shot at rest on an edge).
 * @param {ZoneGeometry} zg
 * @param {number} tolLen
 * @param {number} x
 * @param {number} y
 */
export function nearZoneEdge(zg, tolLen, x, y) {
  const cell = cellAt(zg.grid, x, y);
  if (cell < 0) return false;
  const edge = zg.edge;
  for (let k = zg.grid.cellStart[cell], end = zg.grid.cellStart[cell + 1]; k < end; k++) {
    const e = zg.grid.cellItems[k];
    const ax = edge[4 * e];
    const ay = edge[4 * e + 1];
    const ex = edge[4 * e + 2] - ax;
    const ey = edge[4 * e + 3] - ay;
    let t = ((x - ax) * ex + (y - ay) * ey) / (ex * ex + ey * ey);
    t = t < 0 ? 0 : t > 1 ? 1 : t;
    const dx = x - ax - t * ex;
    const dy = y - ay - t * ey;
    if (dx * dx + dy * dy <= tolLen * tolLen) return true;
  }
  return false;
}

/**
 * Distance along the query's path at which the ball is holed, or Infinity, into
 * q[Q_RESULT]: see the cup rule above. Reads the speed and deceleration of the piece from
 * q[Q_SPEED] and q[Q_DECEL]. The chord uses the miss distance h = |m x u| (m = p - cup), as
 * the vertex circles do.
 * @param {{ cup: import('./definition.js').Cup | null, captureSpeed: number }} w  the world
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function cupDistance(w, q) {
  q[Q_RESULT] = NEVER;
  const cup = w.cup;
  if (cup === null) return;
  const captureSpeed = w.captureSpeed;
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const mx = q[Q_PX] - cup.x;
  const my = q[Q_PY] - cup.y;
  const h = abs(mx * uy - my * ux);
  if (h > cup.r) return;
  const mu = mx * ux + my * uy;
  const half = sqrt((cup.r - h) * (cup.r + h));
  const sOut = half - mu;
  if (sOut < 0) return;
  let s = -mu - half;
  if (s < 0) s = 0;
  const s0 = q[Q_SPEED];
  const a = q[Q_DECEL];
  if (s0 > captureSpeed) {
    if (!(a > 0)) return;
    const sCapture = (s0 * s0 - captureSpeed * captureSpeed) / (2 * a);
    if (sCapture > s) s = sCapture;
  }
  if (s <= sOut) q[Q_RESULT] = s;
}

/**
 * Distance along the query's path at which the centre leaves the bounds (0 if it is already
 * outside, Infinity if the path never leaves them), into q[Q_RESULT].
 * @param {import('./definition.js').Bounds} b
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function boundsExitDistance(b, q) {
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  if (px < b.minX || px > b.maxX || py < b.minY || py > b.maxY) {
    q[Q_RESULT] = 0;
    return;
  }
  // Plain stores rather than `cond ? double : Infinity`, which V8 boxes (broadphase.js).
  q[Q_RESULT] = NEVER;
  if (ux > 0) q[Q_RESULT] = (b.maxX - px) / ux;
  else if (ux < 0) q[Q_RESULT] = (b.minX - px) / ux;
  if (uy > 0) q[Q_RESULT] = min(q[Q_RESULT], (b.maxY - py) / uy);
  else if (uy < 0) q[Q_RESULT] = min(q[Q_RESULT], (b.minY - py) / uy);
}

/**
 * Whether (q[Q_AT_X], q[Q_AT_Y]) is more than tolLen outside the bounds (on the line, within
 * rounding, is still inside).
 * @param {{ bounds: import('./definition.js').Bounds | null, tolLen: number }} w  the world
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function outsideBounds(w, q) {
  const b = w.bounds;
  if (b === null) return false;
  const x = q[Q_AT_X];
  const y = q[Q_AT_Y];
  const tol = w.tolLen;
  return x < b.minX - tol || x > b.maxX + tol || y < b.minY - tol || y > b.maxY + tol;
}

/**
 * @param {import('./definition.js').Cup} cup
 * @param {number} x
 * @param {number} y
 */
export function insideCup(cup, x, y) {
  const dx = x - cup.x;
  const dy = y - cup.y;
  return dx * dx + dy * dy <= cup.r * cup.r;
}
