/**
 * Free space: for every cell of a grid, how far the ball's centre can certainly move from any
 * point of the cell before it can meet anything, so that most steps of open play skip every
 * query (solver-swept.js).
 *
 * For obstacles o (segments, or points when both ends are equal), each with a reach
 * `inflate_o` (r + 2 tolLen for a wall: where the ball would touch it; 2 tolLen for a zone edge
 * or a bound; the cup's radius for the cup), and a cell c of size h with centre z_c:
 *   free[c] = max(0, min_o (|z_c - o| - inflate_o) - h / sqrt 2)
 * Every point p of c is within h / sqrt 2 of z_c, so |p - o| - inflate_o >= free[c] for every
 * o: a straight piece of path from p no longer than free[c] reaches no obstacle.
 *
 * The minimum is found without visiting every obstacle. The obstacles are bucketed into the
 * grid's cells, each into every cell whose circumscribed circle comes within its reach (as
 * the broadphase lists walls). With k the Chebyshev distance, in cells, from c to the nearest
 * non-empty bucket, the obstacle there bounds the minimum by M = (k + 1/2) sqrt 2 h; an
 * obstacle closer than M reaches, with its reach, a point within M of z_c, so it is in a
 * bucket within ceil(M / h + 1/2) cells of c, and only those are searched. Cells more than
 * FAR_CELLS from every bucket take the plainer bound (k - 1) h, already longer than a step.
 * Beyond the grid, where its cells cannot vouch for anything, the caller may count the grid's
 * edge as an obstacle too.
 */
import { cellAt, cellsNear, Q_PX, Q_PY, Q_SMAX } from './broadphase.js';
import { NEVER } from './kinematics.js';

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { ceil, max, min, sqrt } = Math;

/** Beyond this many cells from any obstacle the plain Chebyshev bound is used. */
const FAR_CELLS = 6;
const SQRT2 = 1.4142135623730951;
const HALF_DIAGONAL = 0.7071067811865476;

/**
 * @param {import('./broadphase.js').Grid} grid  the cells (its own items are not used)
 * @param {{ coords: ArrayLike<number>, inflate: number }[]} groups  obstacles: x1 y1 x2 y2
 *   each, with the reach of the group
 * @param {boolean} edgeIsObstacle  whether leaving the grid counts as meeting something
 * @returns {Float64Array} free distance per cell, scene units
 */
export function freeDistances(grid, groups, edgeIsObstacle) {
  const { nx, ny, h, x0, y0 } = grid;
  const cells = nx * ny;
  /** @type {number[]} obstacle table: x1 y1 x2 y2 inflate */
  const obstacles = [];
  for (const { coords, inflate } of groups) {
    for (let i = 0; i + 3 < coords.length; i += 4) {
      obstacles.push(coords[i], coords[i + 1], coords[i + 2], coords[i + 3], inflate);
    }
  }
  const count = obstacles.length / 5;
  // Buckets (CSR, as the broadphase's cell lists).
  const start = new Int32Array(cells + 1);
  /** @param {number} o @param {(cell: number) => void} visit */
  const near = (o, visit) =>
    cellsNear(
      grid,
      obstacles[5 * o],
      obstacles[5 * o + 1],
      obstacles[5 * o + 2],
      obstacles[5 * o + 3],
      obstacles[5 * o + 4],
      visit,
    );
  for (let o = 0; o < count; o++) near(o, (c) => start[c + 1]++);
  for (let c = 0; c < cells; c++) start[c + 1] += start[c];
  const items = new Int32Array(start[cells]);
  const fill = start.slice(0, cells);
  for (let o = 0; o < count; o++) near(o, (c) => (items[fill[c]++] = o));

  const ring = chebyshev(start, nx, ny);
  const seen = new Int32Array(count).fill(-1);
  const free = new Float64Array(cells);
  for (let iy = 0; iy < ny; iy++) {
    for (let ix = 0; ix < nx; ix++) {
      const c = iy * nx + ix;
      const zx = x0 + (ix + 0.5) * h;
      const zy = y0 + (iy + 0.5) * h;
      const k = ring[c];
      let best = NEVER;
      if (k > FAR_CELLS) {
        best = k === RING_NONE ? NEVER : (k - 1) * h + HALF_DIAGONAL * h;
      } else {
        const reachCells = ceil((k + 0.5) * SQRT2 + 0.5);
        for (let jy = max(0, iy - reachCells); jy <= min(ny - 1, iy + reachCells); jy++) {
          for (let jx = max(0, ix - reachCells); jx <= min(nx - 1, ix + reachCells); jx++) {
            const b = jy * nx + jx;
            for (let n = start[b]; n < start[b + 1]; n++) {
              const o = items[n];
              if (seen[o] === c) continue;
              seen[o] = c;
              best = min(best, segmentDistance(obstacles, o, zx, zy) - obstacles[5 * o + 4]);
            }
          }
        }
      }
      if (edgeIsObstacle) {
        best = min(best, zx - x0, x0 + nx * h - zx, zy - y0, y0 + ny * h - zy);
      }
      free[c] = max(0, best - HALF_DIAGONAL * h);
    }
  }
  return free;
}

/** Chebyshev distance of a cell with no non-empty bucket at all. */
const RING_NONE = 65535;

/**
 * Chebyshev distance, in cells, from each cell to the nearest non-empty bucket: a two-pass
 * chamfer transform with unit weights over the 8 neighbours (exact for this metric).
 * @param {Int32Array} start  bucket starts (CSR)
 * @param {number} nx
 * @param {number} ny
 */
function chebyshev(start, nx, ny) {
  const ring = new Uint16Array(nx * ny);
  for (let c = 0; c < nx * ny; c++) ring[c] = start[c + 1] > start[c] ? 0 : RING_NONE;
  /** @param {number} c @param {number} ix @param {number} iy */
  const relax = (c, ix, iy) => {
    if (ix >= 0 && ix < nx && iy >= 0 && iy < ny && ring[iy * nx + ix] + 1 < ring[c]) {
      ring[c] = ring[iy * nx + ix] + 1;
    }
  };
  for (let iy = 0; iy < ny; iy++) {
    for (let ix = 0; ix < nx; ix++) {
      const c = iy * nx + ix;
      relax(c, ix - 1, iy - 1);
      relax(c, ix, iy - 1);
      relax(c, ix + 1, iy - 1);
      relax(c, ix - 1, iy);
    }
  }
  for (let iy = ny - 1; iy >= 0; iy--) {
    for (let ix = nx - 1; ix >= 0; ix--) {
      const c = iy * nx + ix;
      relax(c, ix + 1, iy + 1);
      relax(c, ix, iy + 1);
      relax(c, ix - 1, iy + 1);
      relax(c, ix + 1, iy);
    }
  }
  return ring;
}

/**
 * Distance from (x, y) to obstacle o of the table (a segment, or a point).
 * @param {number[]} table
 * @param {number} o
 * @param {number} x
 * @param {number} y
 */
function segmentDistance(table, o, x, y) {
  const ax = table[5 * o];
  const ay = table[5 * o + 1];
  const ex = table[5 * o + 2] - ax;
  const ey = table[5 * o + 3] - ay;
  const ee = ex * ex + ey * ey;
  let t = ee > 0 ? ((x - ax) * ex + (y - ay) * ey) / ee : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const dx = x - ax - t * ex;
  const dy = y - ay - t * ey;
  return sqrt(dx * dx + dy * dy);
}

/**
 * Whether the query's path (q[Q_PX], q[Q_PY]) + u s, 0 <= s <= q[Q_SMAX], lies in free space:
 * its start is in a cell of the grid whose free distance is at least the path's length.
 * False outside the grid.
 * @param {import('./broadphase.js').Grid} grid
 * @param {Float64Array} free  from freeDistances over this grid
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function pathIsFree(grid, free, q) {
  const cell = cellAt(grid, q[Q_PX], q[Q_PY]);
  return cell >= 0 && q[Q_SMAX] <= free[cell];
}
