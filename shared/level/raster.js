/**
 * Raster primitives for the route grid (route-grid.js): distances from cell centres to
 * segments, and polygon fills by scanline, on a frame of square cells. Pure: they write into
 * the arrays they are given.
 */

// Math functions bound once: a global lookup per call is slow in VM contexts such as the
// test runner's, and these run per cell.
const { abs, ceil, floor, max, min, sqrt } = Math;

/**
 * @typedef {{ x0: number, y0: number, nx: number, ny: number, cell: number }} Frame
 *   nx × ny square cells of size `cell`, row by row, the first with its corner at (x0, y0)
 */

/**
 * @param {number[][][]} polygons
 * @returns {number[][]}
 */
export function edgesOf(polygons) {
  return polygons.flatMap((polygon) =>
    polygon.map((p, k) => {
      const q = polygon[(k + 1) % polygon.length];
      return [p[0], p[1], q[0], q[1]];
    }),
  );
}

/**
 * Cells visited rasterizing segments within `reach` (see rasterize), bounded without
 * rasterizing.
 * @param {number[][]} segments
 * @param {number} reach
 * @param {number} cell
 * @param {number} nx
 * @param {number} ny
 */
export function rasterWork(segments, reach, cell, nx, ny) {
  let work = 0;
  for (const s of segments) {
    const adx = abs(s[2] - s[0]);
    const ady = abs(s[3] - s[1]);
    const rows = min(ny, (ady + 2 * reach) / cell + 2);
    const width = (ady > 0 ? min(adx, (2 * reach * adx) / ady) : adx) + 2 * reach;
    work += rows * min(nx, width / cell + 2);
  }
  return work;
}

/**
 * For every cell centre within `reach` of a segment, the least distance to the segments, into
 * `out` (which starts at Infinity). Row by row: on a row's centre line, a point within `reach`
 * of the segment has its nearest segment point P(t) with |y − Py(t)| ≤ reach, so its x lies
 * within `reach` of Px over that interval of t; only those cells are tested.
 * @param {number[][]} segments
 * @param {number} reach
 * @param {Frame} g
 * @param {Float64Array} out
 */
export function rasterize(segments, reach, g, out) {
  const { x0, y0, nx, ny, cell } = g;
  for (const s of segments) {
    const ax = s[0];
    const ay = s[1];
    const dx = s[2] - ax;
    const dy = s[3] - ay;
    const len2 = dx * dx + dy * dy;
    const j0 = max(0, ceil((min(ay, s[3]) - reach - y0) / cell - 0.5));
    const j1 = min(ny - 1, floor((max(ay, s[3]) + reach - y0) / cell - 0.5));
    for (let j = j0; j <= j1; j += 1) {
      const ey = y0 + (j + 0.5) * cell - ay;
      let t0 = 0;
      let t1 = 1;
      if (dy !== 0) {
        t0 = (ey - reach) / dy;
        t1 = (ey + reach) / dy;
        if (t0 > t1) [t0, t1] = [t1, t0];
        t0 = max(0, t0);
        t1 = min(1, t1);
        if (t0 > t1) continue;
      } else if (abs(ey) > reach) continue;
      const xa = ax + t0 * dx;
      const xb = ax + t1 * dx;
      const i0 = max(0, ceil((min(xa, xb) - reach - x0) / cell - 0.5));
      const i1 = min(nx - 1, floor((max(xa, xb) + reach - x0) / cell - 0.5));
      const row = j * nx;
      for (let i = i0; i <= i1; i += 1) {
        const ex = x0 + (i + 0.5) * cell - ax;
        let t = len2 > 0 ? (ex * dx + ey * dy) / len2 : 0;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        const qx = ex - t * dx;
        const qy = ey - t * dy;
        const d = sqrt(qx * qx + qy * qy);
        if (d < out[row + i]) out[row + i] = d;
      }
    }
  }
}

/** wet bits: the cell's centre is in water... */

/**
 * Marks the cells whose centre is inside a polygon (even-odd, with the half-open crossing rule
 * of geometry.js pointInPolygon), by scanlines: per row, the crossings of the polygon's edges
 * with the row's centre line, filled pairwise. Centres on an edge may go either way; they are
 * within h of it, which every test below treats as undecided.
 * @param {number[][]} polygon
 * @param {Frame} f  a (sub)grid
 * @param {Uint8Array} out
 */
export function fillPolygon(polygon, f, out) {
  const { x0, y0, nx, ny, cell } = f;
  /** @type {Map<number, number[]>} */
  const rows = new Map();
  for (let a = 0, b = polygon.length - 1; a < polygon.length; b = a, a += 1) {
    const [xa, ya] = polygon[a];
    const [xb, yb] = polygon[b];
    if (ya === yb) continue;
    // Rows whose centre line y has exactly one end above it: min ≤ y < max.
    const j0 = max(0, ceil((min(ya, yb) - y0) / cell - 0.5));
    const j1 = min(ny - 1, ceil((max(ya, yb) - y0) / cell - 0.5) - 1);
    for (let j = j0; j <= j1; j += 1) {
      const cy = y0 + (j + 0.5) * cell;
      if (ya > cy === yb > cy) continue;
      const x = ((xb - xa) * (cy - ya)) / (yb - ya) + xa;
      const list = rows.get(j);
      if (list) list.push(x);
      else rows.set(j, [x]);
    }
  }
  for (const [j, xs] of rows) {
    xs.sort((p, q) => p - q);
    for (let k = 0; k + 1 < xs.length; k += 2) {
      // A centre counts the crossings strictly to its right: inside on [x_k, x_k+1).
      const i0 = max(0, ceil((xs[k] - x0) / cell - 0.5));
      const i1 = min(nx - 1, ceil((xs[k + 1] - x0) / cell - 0.5) - 1);
      if (i0 <= i1) out.fill(1, j * nx + i0, j * nx + i1 + 1);
    }
  }
}

/**
 * The cells of a polygon's bounding box, grown by a cell, clipped to the grid.
 * @param {number[][]} polygon
 * @param {Frame} g
 */
export function boxOf(polygon, g) {
  let [minX, minY, maxX, maxY] = [Infinity, Infinity, -Infinity, -Infinity];
  for (const [x, y] of polygon) {
    minX = min(minX, x);
    minY = min(minY, y);
    maxX = max(maxX, x);
    maxY = max(maxY, y);
  }
  const i0 = max(0, floor((minX - g.x0) / g.cell) - 1);
  const i1 = min(g.nx - 1, floor((maxX - g.x0) / g.cell) + 1);
  const j0 = max(0, floor((minY - g.y0) / g.cell) - 1);
  const j1 = min(g.ny - 1, floor((maxY - g.y0) / g.cell) + 1);
  return { i0, j0, nx: max(0, i1 - i0 + 1), ny: max(0, j1 - j0 + 1) };
}
