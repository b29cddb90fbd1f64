/**
 * Plane geometry on root-unit points: rounding for output, chaining polylines
 * into wall segments, polygons, distances.
 */

/** @typedef {[number, number] | number[]} Point */
/** @typedef {[number, number, number, number]} Segment  x1, y1, x2, y2 */

/**
 * Output coordinates are rounded to 1e-6 units: far below any tolerance, and
 * it makes the JSON readable ("0.3", not "0.30000000000000004"). k / 1e6 is
 * the double nearest to the decimal, so it prints short. -0 becomes 0.
 * @param {number} v
 */
export function round6(v) {
  const r = Math.round(v * 1e6) / 1e6;
  return r === 0 ? 0 : r;
}

/**
 * Whether b lies on the straight continuation from a to c: the turn at b is
 * below 1e-9 radians and the direction does not reverse.
 * @param {Point} a
 * @param {Point} b
 * @param {Point} c
 */
export function continuesStraight(a, b, c) {
  const ux = b[0] - a[0];
  const uy = b[1] - a[1];
  const vx = c[0] - b[0];
  const vy = c[1] - b[1];
  const cross = ux * vy - uy * vx;
  const dot = ux * vx + uy * vy;
  const lengths = Math.sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
  return dot > 0 && Math.abs(cross) <= 1e-9 * lengths;
}

/**
 * Removes consecutive repeated points (and, when closed, a last point equal
 * to the first).
 * @param {Point[]} points
 * @param {boolean} closed
 */
export function dedupe(points, closed) {
  /** @type {Point[]} */
  const out = [];
  for (const p of points) {
    const q = out[out.length - 1];
    if (!q || q[0] !== p[0] || q[1] !== p[1]) out.push(p);
  }
  if (closed && out.length > 1) {
    const [f, l] = [out[0], out[out.length - 1]];
    if (f[0] === l[0] && f[1] === l[1]) out.pop();
  }
  return out;
}

/**
 * Drops the interior vertices of straight runs. For a closed polyline every
 * vertex is interior, so a rectangle drawn starting mid-edge still becomes
 * four segments.
 * @param {Point[]} points  no consecutive duplicates
 * @param {boolean} closed
 */
export function mergeCollinear(points, closed) {
  const n = points.length;
  if (n < 3) return points.slice();
  /** @type {Point[]} */
  const kept = [];
  for (let i = 0; i < n; i += 1) {
    const interior = closed || (i > 0 && i < n - 1);
    if (interior) {
      const prev = kept.length > 0 ? kept[kept.length - 1] : points[(i - 1 + n) % n];
      if (continuesStraight(prev, points[i], points[(i + 1) % n])) continue;
    }
    kept.push(points[i]);
  }
  if (closed && kept.length >= 3) {
    // The first kept vertex was tested against the unmerged last one; retest it.
    const last = kept[kept.length - 1];
    if (continuesStraight(last, kept[0], kept[1])) kept.shift();
  }
  return kept;
}

/**
 * Segments of a polyline, merged, rounded, with zero-length ones dropped.
 * @param {Point[]} points
 * @param {boolean} closed
 * @returns {Segment[]}
 */
export function polylineSegments(points, closed) {
  const merged = mergeCollinear(dedupe(points, closed), closed);
  const r = merged.map(([x, y]) => /** @type {Point} */ ([round6(x), round6(y)]));
  /** @type {Segment[]} */
  const out = [];
  const count = closed && r.length > 2 ? r.length : r.length - 1;
  for (let i = 0; i < count; i += 1) {
    const a = r[i];
    const b = r[(i + 1) % r.length];
    if (a[0] !== b[0] || a[1] !== b[1]) out.push([a[0], a[1], b[0], b[1]]);
  }
  return out;
}

/**
 * Signed area (shoelace); positive when counter-clockwise in a y-up frame.
 * @param {Point[]} polygon
 */
export function signedArea(polygon) {
  let sum = 0;
  for (let i = 0; i < polygon.length; i += 1) {
    const [x1, y1] = polygon[i];
    const [x2, y2] = polygon[(i + 1) % polygon.length];
    sum += x1 * y2 - x2 * y1;
  }
  return sum / 2;
}

/**
 * Even-odd point in polygon (the ray-crossing test).
 * @param {number} x
 * @param {number} y
 * @param {Point[]} polygon
 */
export function pointInPolygon(x, y, polygon) {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i, i += 1) {
    const [xi, yi] = polygon[i];
    const [xj, yj] = polygon[j];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/**
 * Distance from (px, py) to a segment.
 * @param {number} px
 * @param {number} py
 * @param {Segment | number[]} s
 */
export function distanceToSegment(px, py, s) {
  const dx = s[2] - s[0];
  const dy = s[3] - s[1];
  const len2 = dx * dx + dy * dy;
  let t = len2 > 0 ? ((px - s[0]) * dx + (py - s[1]) * dy) / len2 : 0;
  t = Math.max(0, Math.min(1, t));
  const ex = s[0] + t * dx - px;
  const ey = s[1] + t * dy - py;
  return Math.sqrt(ex * ex + ey * ey);
}
