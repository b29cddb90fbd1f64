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
 * - Bounds: leaving the rectangle (the centre strictly outside it) ends the shot; the exit
 *   point is where the path meets the rectangle.
 */
import { buildGrid, cellAt, rayBegin, rayNext } from './broadphase.js';

export const ZONE_SAND = 1;
export const ZONE_WATER = 2;

/**
 * Zone geometry, built once per world:
 *   kind:   ZONE_SAND or ZONE_WATER per zone
 *   edge:   x1 y1 x2 y2 per zone edge, zone by zone, each polygon closed
 *   start:  edges of zone z are start[z] .. start[z + 1] - 1
 *   box:    minX minY maxX maxY per zone
 *   grid:   the edges in a broadphase grid (inflated by tolLen only: they are crossed, not hit)
 * @typedef {{ count: number, kind: Uint8Array, edge: Float64Array, start: Int32Array,
 *   box: Float64Array, grid: import('./broadphase.js').Grid }} ZoneGeometry
 */

/**
 * @param {import('./definition.js').Zone[]} zones
 * @param {number} tolLen
 * @returns {ZoneGeometry}
 */
export function buildZones(zones, tolLen) {
  const count = zones.length;
  const kind = new Uint8Array(count);
  const start = new Int32Array(count + 1);
  const box = new Float64Array(count * 4);
  let edges = 0;
  for (let z = 0; z < count; z++) edges += zones[z].polygon.length / 2;
  const edge = new Float64Array(edges * 4);
  let e = 0;
  for (let z = 0; z < count; z++) {
    const poly = zones[z].polygon;
    const n = poly.length / 2;
    kind[z] = zones[z].kind === 'water' ? ZONE_WATER : ZONE_SAND;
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
      minX = Math.min(minX, poly[2 * p]);
      maxX = Math.max(maxX, poly[2 * p]);
      minY = Math.min(minY, poly[2 * p + 1]);
      maxY = Math.max(maxY, poly[2 * p + 1]);
      e++;
    }
    box.set([minX, minY, maxX, maxY], 4 * z);
  }
  start[count] = e;
  return { count, kind, edge, start, box, grid: buildGrid(edge, 2 * tolLen) };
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
 * Which zones contain (x, y): returns ZONE_WATER if any water zone does, else ZONE_SAND if
 * any sand zone does, else 0 (water ends the shot, so it wins where zones overlap).
 * @param {ZoneGeometry} zg
 * @param {number} x
 * @param {number} y
 */
export function zoneAt(zg, x, y) {
  let found = 0;
  for (let z = 0; z < zg.count; z++) {
    if (insideZone(zg, z, x, y)) {
      if (zg.kind[z] === ZONE_WATER) return ZONE_WATER;
      found = ZONE_SAND;
    }
  }
  return found;
}

/**
 * Zone edges crossed by the path p + u s, 0 <= s <= sMax. Writes into out:
 *   out[0]  the nearest crossing beyond tolLen (Infinity if none within sMax)
 *   out[1]  1 if some edge is crossed within tolLen of p (the path starts on an edge)
 * An edge (A, B) is crossed at s where p + u s = A + l (B - A): with e = B - A and q = A - p,
 * s = (q x e) / (u x e) and l = (q x u) / (u x e), counted for l in [-eps, 1 + eps], eps being
 * tolLen / |e|, so that a crossing exactly through a vertex is found by both of its edges.
 * @param {ZoneGeometry} zg
 * @param {Float64Array} it  ray walk state (broadphase.js)
 * @param {Uint32Array} edgeStamp
 * @param {number} stamp
 * @param {number} tolLen
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 * @param {number} sMax
 * @param {Float64Array} out
 */
export function zoneCrossings(zg, it, edgeStamp, stamp, tolLen, px, py, ux, uy, sMax, out) {
  let first = Infinity;
  let onEdge = 0;
  const grid = zg.grid;
  const edge = zg.edge;
  rayBegin(grid, it, px, py, ux, uy, sMax);
  let cell;
  while ((cell = rayNext(grid, it)) >= 0) {
    if (it[10] > first) break;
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
      const eps = tolLen / Math.sqrt(ex * ex + ey * ey);
      if (l < -eps || l > 1 + eps || s < -tolLen || s > sMax) continue;
      if (s <= tolLen) onEdge = 1;
      else if (s < first) first = s;
    }
    if (it[11] >= first) break;
  }
  out[0] = first;
  out[1] = onEdge;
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
 * Distance along p + u s at which the ball is holed, or Infinity: see the cup rule above.
 * The chord uses the miss distance h = |m x u| (m = p - cup), as the vertex circles do.
 * @param {import('./definition.js').Cup} cup
 * @param {number} captureSpeed
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 * @param {number} s0  speed at p, units/s
 * @param {number} a  deceleration on this piece, units/s^2
 */
export function cupDistance(cup, captureSpeed, px, py, ux, uy, s0, a) {
  const mx = px - cup.x;
  const my = py - cup.y;
  const h = Math.abs(mx * uy - my * ux);
  if (h > cup.r) return Infinity;
  const mu = mx * ux + my * uy;
  const half = Math.sqrt((cup.r - h) * (cup.r + h));
  const sOut = half - mu;
  if (sOut < 0) return Infinity;
  let s = -mu - half;
  if (s < 0) s = 0;
  if (s0 > captureSpeed) {
    if (!(a > 0)) return Infinity;
    const sCapture = (s0 * s0 - captureSpeed * captureSpeed) / (2 * a);
    if (sCapture > s) s = sCapture;
  }
  return s <= sOut ? s : Infinity;
}

/**
 * Distance along p + u s at which the centre leaves the bounds (0 if it is already outside,
 * Infinity if the path never leaves them).
 * @param {import('./definition.js').Bounds} b
 * @param {number} px
 * @param {number} py
 * @param {number} ux
 * @param {number} uy
 */
export function boundsExitDistance(b, px, py, ux, uy) {
  if (px < b.minX || px > b.maxX || py < b.minY || py > b.maxY) return 0;
  const sx = ux > 0 ? (b.maxX - px) / ux : ux < 0 ? (b.minX - px) / ux : Infinity;
  const sy = uy > 0 ? (b.maxY - py) / uy : uy < 0 ? (b.minY - py) / uy : Infinity;
  return Math.min(sx, sy);
}

/**
 * @param {import('./definition.js').Bounds} b
 * @param {number} x
 * @param {number} y
 */
export function outsideBounds(b, x, y) {
  return x < b.minX || x > b.maxX || y < b.minY || y > b.maxY;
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
