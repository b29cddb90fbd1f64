/**
 * Broadphase: a static uniform grid over segments, each inflated by a radius.
 *
 * A segment is listed in every cell that its inflated region (all points within `inflate` of
 * it) may overlap, so that the one cell containing a point lists every segment within
 * `inflate` of that point. For the walls `inflate` = r + 2 tolLen: the cell under the ball's
 * centre lists every wall the ball can touch, and walking the cells along the centre's path
 * (a 2D DDA, Amanatides & Woo 1987) visits every wall the swept ball can hit, nearest cells
 * first, so the walk stops as soon as a hit is found before the end of the current cell. The
 * work per query depends on the local density of walls, not on their number.
 *
 * Layout (CSR): the items of cell c are cellItems[cellStart[c] .. cellStart[c + 1] - 1], in
 * ascending item index (they are filled in index order), which is the fixed iteration order
 * the seed's "first two lines" rule and every tie-break rely on. Cell (ix, iy) has index
 * iy * nx + ix and covers [x0 + ix h, x0 + (ix + 1) h) x [y0 + iy h, y0 + (iy + 1) h).
 *
 * Over the same cells, free-space.js tells how far a path may go from a cell and meet
 * nothing, so that most queries are never made.
 */
import * as kinematicsConstants from './kinematics.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { NEVER } = kinematicsConstants;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { floor, max, min, sqrt } = Math;

/**
 * @typedef {{ x0: number, y0: number, h: number, invH: number, nx: number, ny: number }} GridShape
 * @typedef {GridShape & { cellStart: Int32Array, cellItems: Int32Array }} Grid
 */

/** Cells per item we aim for at most, and a floor for small worlds. */
const CELLS_PER_ITEM = 4;
const MIN_CELLS = 4096;
/** No axis gets more cells than this (a world that is a thin line of segments). */
const MAX_AXIS_CELLS = 2048;
/** Half the diagonal of a unit square, rounded up: the circumradius of a cell is SQRT1_2 h. */
const HALF_DIAGONAL = 0.7072;

/**
 * The cells of a grid over the items, without listing the items in them (what free space
 * needs, free-space.js): their origin, size and count.
 * @param {Float64Array} coords  x1 y1 x2 y2 per item
 * @param {number} inflate  radius of the region around each item, scene units (> 0)
 * @param {number} [cellsPerDiameter]  cells across one inflated diameter (default 1)
 * @returns {GridShape}
 */
export function gridShape(coords, inflate, cellsPerDiameter = 1) {
  const count = coords.length / 4;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < count; i++) {
    const o = i * 4;
    minX = min(minX, coords[o], coords[o + 2]);
    maxX = max(maxX, coords[o], coords[o + 2]);
    minY = min(minY, coords[o + 1], coords[o + 3]);
    maxY = max(maxY, coords[o + 1], coords[o + 3]);
  }
  if (count === 0) return { x0: 0, y0: 0, h: 1, invH: 1, nx: 0, ny: 0 };
  const x0 = minX - inflate;
  const y0 = minY - inflate;
  const width = maxX + inflate - x0;
  const height = maxY + inflate - y0;
  // Cells an inflated diameter across by default (larger only when the cell count demands it,
  // so memory never grows faster than the item count): smaller and each item spans many
  // cells, larger and the walk meets more items per cell (measured: bench/physics.js).
  const maxCells = cellsPerDiameter * cellsPerDiameter * (CELLS_PER_ITEM * count + MIN_CELLS);
  let h = (2 * inflate) / cellsPerDiameter;
  h = max(h, sqrt((width * height) / maxCells), max(width, height) / MAX_AXIS_CELLS);
  // The listings, too, stay within a budget linear in the item count: many long items (a
  // page of crossing lines at a small radius) would otherwise list each item in hundreds of
  // cells, and the build would take quadratic time and memory. Coarser cells list an item
  // fewer times (each cell then holds more items, which such a world has near the ball
  // anyway).
  const budget = cellsPerDiameter * cellsPerDiameter * (LISTINGS_PER_ITEM * count + MIN_LISTINGS);
  while (listingEstimate(coords, inflate, h) > budget) h *= 1.25;
  const nx = max(1, Math.ceil(width / h));
  const ny = max(1, Math.ceil(height / h));
  return { x0, y0, h, invH: 1 / h, nx, ny };
}

/**
 * A grid over the items that lists, per cell, every item within `inflate` of it.
 * @param {Float64Array} coords  x1 y1 x2 y2 per item
 * @param {number} inflate  radius of the region around each item, scene units (> 0)
 * @param {number} [cellsPerDiameter]  cells across one inflated diameter (default 1)
 * @returns {Grid}
 */
export function buildGrid(coords, inflate, cellsPerDiameter = 1) {
  const count = coords.length / 4;
  const shape = gridShape(coords, inflate, cellsPerDiameter);
  const { nx, ny } = shape;
  /**
   * @param {number} i
   * @param {(cell: number) => void} visit
   */
  const forEachCell = (i, visit) =>
    cellsNear(
      shape,
      coords[4 * i],
      coords[4 * i + 1],
      coords[4 * i + 2],
      coords[4 * i + 3],
      inflate,
      visit,
    );

  const cellStart = new Int32Array(nx * ny + 1);
  for (let i = 0; i < count; i++) forEachCell(i, (cell) => cellStart[cell + 1]++);
  for (let c = 0; c < nx * ny; c++) cellStart[c + 1] += cellStart[c];
  const cellItems = new Int32Array(cellStart[nx * ny]);
  const fill = cellStart.slice(0, nx * ny);
  for (let i = 0; i < count; i++) forEachCell(i, (cell) => (cellItems[fill[cell]++] = i));
  return withListings(shape, cellStart, cellItems);
}

/** The free-space grid's listings: none (cellGrid). */
const NO_LISTINGS = new Int32Array(0);

/**
 * A grid of cells that lists no items, for free space (free-space.js), which never reads a
 * cell's items: building the listings of its fine cells was most of a large world's build.
 * @param {Float64Array} coords  x1 y1 x2 y2 per item
 * @param {number} inflate
 * @param {number} [cellsPerDiameter]
 * @returns {Grid}
 */
export function cellGrid(coords, inflate, cellsPerDiameter = 1) {
  return withListings(gridShape(coords, inflate, cellsPerDiameter), NO_LISTINGS, NO_LISTINGS);
}

/**
 * Every grid is made by this one literal, so that all have one hidden class and the grid
 * functions stay monomorphic (a second shape made the swept step allocate:
 * tests/unit/physics/allocation.test.js).
 * @param {GridShape} shape
 * @param {Int32Array} cellStart
 * @param {Int32Array} cellItems
 * @returns {Grid}
 */
function withListings(shape, cellStart, cellItems) {
  const { x0, y0, h, invH, nx, ny } = shape;
  return { x0, y0, h, invH, nx, ny, cellStart, cellItems };
}

/** Cell listings per item the grid may hold at most, and a floor for small worlds. */
export const LISTINGS_PER_ITEM = 64;
export const MIN_LISTINGS = 262144;

/**
 * An upper estimate of how many cells of size h list the items: an item of length L covers
 * at most (L / h + 1) cells along it by (2 reach / h + 2) across, with the reach of cellsNear.
 * @param {ArrayLike<number>} coords  x1 y1 x2 y2 per item
 * @param {number} inflate
 * @param {number} h
 */
export function listingEstimate(coords, inflate, h) {
  const across = (2 * (inflate + HALF_DIAGONAL * h)) / h + 2;
  let total = 0;
  for (let i = 0; i + 3 < coords.length; i += 4) {
    const dx = coords[i + 2] - coords[i];
    const dy = coords[i + 3] - coords[i + 1];
    total += (sqrt(dx * dx + dy * dy) / h + 1) * across;
  }
  return total;
}

/**
 * Calls visit(cell) for every cell of the grid whose circumscribed circle comes within
 * `inflate` of the segment (a, b) (a point when a = b): conservative, a superset of the cells
 * that the points within `inflate` of it overlap.
 * @param {{ x0: number, y0: number, h: number, invH: number, nx: number, ny: number }} g
 * @param {number} ax
 * @param {number} ay
 * @param {number} bx
 * @param {number} by
 * @param {number} inflate
 * @param {(cell: number) => void} visit
 */
export function cellsNear(g, ax, ay, bx, by, inflate, visit) {
  const { x0, y0, h, invH, nx, ny } = g;
  const reach = inflate + HALF_DIAGONAL * h;
  const reach2 = reach * reach;
  const ex = bx - ax;
  const ey = by - ay;
  const ee = ex * ex + ey * ey;
  const ix0 = clampIndex(floor((min(ax, bx) - reach - x0) * invH), nx);
  const ix1 = clampIndex(floor((max(ax, bx) + reach - x0) * invH), nx);
  const iy0 = clampIndex(floor((min(ay, by) - reach - y0) * invH), ny);
  const iy1 = clampIndex(floor((max(ay, by) + reach - y0) * invH), ny);
  // Only the cells of each row that can pass the test are tried, not the whole bounding box
  // (which for a long diagonal segment is quadratic in its length): a point of the segment
  // within reach of a centre at height zy has |y - zy| <= reach, so it lies on the part of
  // the segment inside that band, and the centre's x is within reach of that part's x-range.
  // One cell of margin each side absorbs the rounding; the exact test below decides.
  const invEy = ey !== 0 ? 1 / ey : 0;
  for (let iy = iy0; iy <= iy1; iy++) {
    let lo = ix0;
    let hi = ix1;
    if (ey !== 0) {
      const zy = y0 + (iy + 0.5) * h;
      // The band's ends as parameters along the segment, clamped to it.
      let ta = (zy - reach - ay) * invEy;
      let tb = (zy + reach - ay) * invEy;
      if (ta > tb) {
        const tt = ta;
        ta = tb;
        tb = tt;
      }
      ta = ta < 0 ? 0 : ta > 1 ? 1 : ta;
      tb = tb < 0 ? 0 : tb > 1 ? 1 : tb;
      const xa = ax + ta * ex;
      const xb = ax + tb * ex;
      lo = max(ix0, floor((min(xa, xb) - reach - x0) * invH) - 1);
      hi = min(ix1, floor((max(xa, xb) + reach - x0) * invH) + 1);
    }
    for (let ix = lo; ix <= hi; ix++) {
      const cx = x0 + (ix + 0.5) * h - ax;
      const cy = y0 + (iy + 0.5) * h - ay;
      let t = ee > 0 ? (cx * ex + cy * ey) / ee : 0;
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      const dx = cx - t * ex;
      const dy = cy - t * ey;
      if (dx * dx + dy * dy <= reach2) visit(iy * nx + ix);
    }
  }
}

/**
 * @param {number} i
 * @param {number} n
 */
function clampIndex(i, n) {
  return i < 0 ? 0 : i >= n ? n - 1 : i;
}

/**
 * The cell containing (x, y), or -1 outside the grid.
 * @param {GridShape} grid
 * @param {number} x
 * @param {number} y
 */
export function cellAt(grid, x, y) {
  const fx = (x - grid.x0) * grid.invH;
  const fy = (y - grid.y0) * grid.invH;
  if (!(fx >= 0 && fy >= 0 && fx < grid.nx && fy < grid.ny)) return -1;
  return floor(fy) * grid.nx + floor(fx);
}

/**
 * A path query, one Float64Array(QUERY_LENGTH) per use (world scratch): the straight piece
 * of path p + u s, sMin <= s <= sMax (|u| = 1), that the swept solver asks about, and the
 * slots its helpers read and write. Doubles travel through it rather than through arguments
 * and return values so that no call in a step allocates, in any engine (V8 boxes a double
 * that crosses a call it does not inline).
 *   Q_PX Q_PY  origin of the path    Q_UX Q_UY  unit direction
 *   Q_SMIN Q_SMAX  the part of the path queried, as distances from the origin (a ray walk
 *              and the wall query start at sMin; the other helpers take sMin = 0)
 *   Q_SPEED    speed at the start, units/s   Q_DECEL  deceleration on it, units/s^2
 *   Q_RESULT   a distance written back by the helper asked
 *   Q_LIMIT    the distance a time-of-impact test looks up to; Q_TOI its answer
 *   Q_AT_X Q_AT_Y  a point asked about (zone membership)
 */
export const Q_PX = 0;
export const Q_PY = 1;
export const Q_UX = 2;
export const Q_UY = 3;
export const Q_SMAX = 4;
export const Q_SPEED = 5;
export const Q_DECEL = 6;
export const Q_RESULT = 7;
export const Q_LIMIT = 8;
export const Q_TOI = 9;
export const Q_AT_X = 10;
export const Q_AT_Y = 11;
export const Q_SMIN = 12;
export const QUERY_LENGTH = 13;

/**
 * Ray walk state, one Float64Array(RAY_STRIDE) per walker (preallocated by the world):
 *   0 ix  1 iy  2 stepX  3 stepY   current cell and walk direction
 *   4 tMaxX  5 tMaxY               ray parameter at the next x / y cell boundary
 *   6 tDeltaX  7 tDeltaY           ray parameter per cell along x / y
 *   8 end                          last ray parameter inside the grid and the query
 *   9 entry                        ray parameter where the next cell to return is entered
 *  10 cellEntry  11 cellExit       set by rayNext: the span of the cell it returned
 *  12 done                         1 when the walk is over
 * Ray parameters are distances along the unit direction (scene units).
 */
export const RAY_STRIDE = 13;

/**
 * Starts a walk along the query's path p + u s, sMin <= s <= sMax.
 * @param {Grid} grid
 * @param {Float64Array} it
 * @param {Float64Array} q  path query (Q_PX .. Q_SMAX, Q_SMIN)
 */
export function rayBegin(grid, it, q) {
  it[12] = 1;
  if (grid.nx === 0) return;
  const px = q[Q_PX];
  const py = q[Q_PY];
  const ux = q[Q_UX];
  const uy = q[Q_UY];
  const sMax = q[Q_SMAX];
  const x1 = grid.x0 + grid.nx * grid.h;
  const y1 = grid.y0 + grid.ny * grid.h;
  // Clip [sMin, sMax] to the grid's box (slab method), with one division per axis; a start
  // inside the box needs no clipping (the walk ends when it leaves the grid).
  const invUx = ux !== 0 ? 1 / ux : 0;
  const invUy = uy !== 0 ? 1 / uy : 0;
  let t0 = q[Q_SMIN];
  let t1 = sMax;
  const sx = px + ux * t0;
  const sy = py + uy * t0;
  if (!(sx >= grid.x0 && sx < x1 && sy >= grid.y0 && sy < y1)) {
    if (ux !== 0) {
      const ta = (grid.x0 - px) * invUx;
      const tb = (x1 - px) * invUx;
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    } else if (px < grid.x0 || px >= x1) return;
    if (uy !== 0) {
      const ta = (grid.y0 - py) * invUy;
      const tb = (y1 - py) * invUy;
      t0 = max(t0, min(ta, tb));
      t1 = min(t1, max(ta, tb));
    } else if (py < grid.y0 || py >= y1) return;
    if (!(t0 <= t1)) return;
  }
  // Math.min/max keep these doubles throughout (no mixed integer/double values to box).
  const ix = min(grid.nx - 1, max(0, floor((px + ux * t0 - grid.x0) * grid.invH)));
  const iy = min(grid.ny - 1, max(0, floor((py + uy * t0 - grid.y0) * grid.invH)));
  it[0] = ix;
  it[1] = iy;
  // Axis by axis: the step, the parameter of the next boundary and the parameter per cell
  // (Infinity along an axis the ray does not move on). Written as plain stores: V8 boxes a
  // `cond ? double : Infinity` expression, which would allocate on every query.
  it[2] = 0;
  it[4] = NEVER;
  it[6] = NEVER;
  if (ux > 0) {
    it[2] = 1;
    it[4] = (grid.x0 + (ix + 1) * grid.h - px) * invUx;
    it[6] = grid.h * invUx;
  } else if (ux < 0) {
    it[2] = -1;
    it[4] = (grid.x0 + ix * grid.h - px) * invUx;
    it[6] = -grid.h * invUx;
  }
  it[3] = 0;
  it[5] = NEVER;
  it[7] = NEVER;
  if (uy > 0) {
    it[3] = 1;
    it[5] = (grid.y0 + (iy + 1) * grid.h - py) * invUy;
    it[7] = grid.h * invUy;
  } else if (uy < 0) {
    it[3] = -1;
    it[5] = (grid.y0 + iy * grid.h - py) * invUy;
    it[7] = -grid.h * invUy;
  }
  it[8] = t1;
  it[9] = t0;
  it[12] = 0;
}

/**
 * The next cell along the walk (nearest first), or -1 when it is over; its span of ray
 * parameters is left in it[10] .. it[11].
 * @param {Grid} grid
 * @param {Float64Array} it
 */
export function rayNext(grid, it) {
  if (it[12] !== 0) return -1;
  const ix = it[0];
  const iy = it[1];
  const exit = min(it[4], it[5], it[8]);
  it[10] = it[9];
  it[11] = exit;
  if (exit >= it[8]) {
    it[12] = 1;
  } else if (it[4] < it[5]) {
    it[0] = ix + it[2];
    it[9] = it[4];
    it[4] += it[6];
    if (it[0] < 0 || it[0] >= grid.nx) it[12] = 1;
  } else {
    it[1] = iy + it[3];
    it[9] = it[5];
    it[5] += it[7];
    if (it[1] < 0 || it[1] >= grid.ny) it[12] = 1;
  }
  return iy * grid.nx + ix;
}
