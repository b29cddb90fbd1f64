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
 * It is computed obstacle by obstacle, not cell by cell. Each obstacle writes its exact
 * distance into every cell within NEAR_CELLS cells of its reach (cellsNear). A cell that no
 * obstacle comes that near takes a bound from the Chebyshev distance k, in cells, to the
 * nearest cell an obstacle reaches at all: every cell closer than that is untouched, so no
 * obstacle's reach comes within (k - 1) h + h / 2 of z_c. Either way free[c] is a lower bound,
 * and exact within NEAR_CELLS cells of the obstacles, where it matters. Beyond the grid, where
 * its cells cannot vouch for anything, the caller may count the grid's edge as an obstacle.
 */
import { cellAt, cellsNear, listingEstimate } from './broadphase.js';
import * as queryLayout from './broadphase.js';
import * as kinematicsConstants from './kinematics.js';

// Constants are bound here once as module-local constants: V8 compiles those into the
// code, but reads an imported binding from its module cell at every use, and a step
// uses dozens (docs/physics.md, "Speed").
const { Q_AT_X, Q_AT_Y, Q_PX, Q_PY, Q_RESULT, Q_SMAX, Q_SMIN } = queryLayout;
const { NEVER } = kinematicsConstants;

// The only Math functions used here (docs/physics.md, determinism), bound once: a global
// lookup per call is slow in VM contexts such as the test runner's.
const { max, min, sqrt } = Math;

/** Cells around each obstacle's reach that get its exact distance. */
const NEAR_CELLS = 6;
const HALF_DIAGONAL = 0.7071067811865476;

/**
 * @param {import('./broadphase.js').GridShape} grid  the cells
 * @param {{ coords: ArrayLike<number>, inflate: number }[]} groups  obstacles: x1 y1 x2 y2
 *   each, with the reach of the group
 * @param {boolean} edgeIsObstacle  whether leaving the grid counts as meeting something
 * @returns {Float64Array} free distance per cell, scene units
 */
export function freeDistances(grid, groups, edgeIsObstacle) {
  const { nx, ny, h, x0, y0 } = grid;
  const cells = nx * ny;
  // Cells an obstacle reaches, then the Chebyshev bound for every cell.
  const reached = new Uint8Array(cells);
  for (const { coords, inflate } of groups) {
    for (let i = 0; i + 3 < coords.length; i += 4) {
      cellsNear(grid, coords[i], coords[i + 1], coords[i + 2], coords[i + 3], inflate, (c) => {
        reached[c] = 1;
      });
    }
  }
  const ring = chebyshev(reached, nx, ny);
  // The exact distances are written NEAR_CELLS cells around each obstacle's reach, fewer
  // (down to none: the bound from `ring` alone) where that would take more than NEAR_BUDGET
  // cell visits: many long obstacles would otherwise cost time quadratic in their number.
  // Either way free[] is a lower bound; it is only less tight, in a world so dense that its
  // free distances are short anyway.
  let near = NEAR_CELLS;
  const budget = NEAR_BUDGET_PER_CELL * cells + NEAR_BUDGET_MIN;
  while (near > 0 && nearEstimate(groups, near, h) > budget) near--;
  // best[c]: a lower bound of min_o (|z_c - o| - inflate_o), made exact near the obstacles.
  const best = new Float64Array(cells);
  for (let c = 0; c < cells; c++) best[c] = ring[c] === RING_NONE ? NEVER : (ring[c] - 0.5) * h;
  for (const { coords, inflate } of groups) {
    for (let i = 0; i + 3 < coords.length; i += 4) {
      const ax = coords[i];
      const ay = coords[i + 1];
      const bx = coords[i + 2];
      const by = coords[i + 3];
      cellsNear(grid, ax, ay, bx, by, inflate + near * h, (c) => {
        const zx = x0 + ((c % nx) + 0.5) * h;
        const zy = y0 + (((c / nx) | 0) + 0.5) * h;
        best[c] = min(best[c], segmentDistance(ax, ay, bx, by, zx, zy) - inflate);
      });
    }
  }
  const free = new Float64Array(cells);
  for (let c = 0; c < cells; c++) {
    let b = best[c];
    if (edgeIsObstacle) {
      const zx = x0 + ((c % nx) + 0.5) * h;
      const zy = y0 + (((c / nx) | 0) + 0.5) * h;
      b = min(b, zx - x0, x0 + nx * h - zx, zy - y0, y0 + ny * h - zy);
    }
    free[c] = max(0, b - HALF_DIAGONAL * h);
  }
  return free;
}

/**
 * Cell visits the exact pass may make: per cell of the grid, and a floor. The built-in and
 * bench courses stay far below it (their exact pass is what it always was).
 */
const NEAR_BUDGET_PER_CELL = 64;
const NEAR_BUDGET_MIN = 1048576;

/**
 * Cell visits of the exact pass with `near` cells around every obstacle's reach
 * (listingEstimate, with that reach).
 * @param {{ coords: ArrayLike<number>, inflate: number }[]} groups
 * @param {number} near
 * @param {number} h
 */
function nearEstimate(groups, near, h) {
  let total = 0;
  for (const { coords, inflate } of groups) total += listingEstimate(coords, inflate + near * h, h);
  return total;
}

/** Chebyshev distance of a cell when no obstacle reaches any cell. */
const RING_NONE = 65535;

/**
 * Chebyshev distance, in cells, from each cell to the nearest reached cell: a two-pass
 * chamfer transform with unit weights over the 8 neighbours (exact for this metric).
 * @param {Uint8Array} reached
 * @param {number} nx
 * @param {number} ny
 */
function chebyshev(reached, nx, ny) {
  const ring = new Uint16Array(nx * ny);
  for (let c = 0; c < nx * ny; c++) ring[c] = reached[c] ? 0 : RING_NONE;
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
 * Distance from (x, y) to the segment (a, b) (a point when a = b).
 * @param {number} ax
 * @param {number} ay
 * @param {number} bx
 * @param {number} by
 * @param {number} x
 * @param {number} y
 */
export function segmentDistance(ax, ay, bx, by, x, y) {
  const ex = bx - ax;
  const ey = by - ay;
  const ee = ex * ex + ey * ey;
  let t = ee > 0 ? ((x - ax) * ex + (y - ay) * ey) / ee : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const dx = x - ax - t * ex;
  const dy = y - ay - t * ey;
  return sqrt(dx * dx + dy * dy);
}

/**
 * The free distance at the query's start (q[Q_PX], q[Q_PY]) into q[Q_RESULT]: a straight
 * piece of path from there no longer than that meets nothing; -1 outside the grid, whose
 * cells cannot vouch for anything there.
 * @param {import('./broadphase.js').GridShape} grid
 * @param {Float64Array} free  from freeDistances over this grid
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function freeDistanceAt(grid, free, q) {
  const cell = cellAt(grid, q[Q_PX], q[Q_PY]);
  q[Q_RESULT] = -1;
  if (cell >= 0) q[Q_RESULT] = free[cell];
}

/**
 * Whether a straight piece of path of length q[Q_SMAX] - q[Q_SMIN] from the point (q[Q_AT_X],
 * q[Q_AT_Y]) lies in free space: the point is in a cell of the grid whose free distance is
 * at least that long. False outside the grid.
 * @param {import('./broadphase.js').GridShape} grid
 * @param {Float64Array} free  from freeDistances over this grid
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function pointIsFree(grid, free, q) {
  const cell = cellAt(grid, q[Q_AT_X], q[Q_AT_Y]);
  return cell >= 0 && q[Q_SMAX] - q[Q_SMIN] <= free[cell];
}

/**
 * Whether the query's path (q[Q_PX], q[Q_PY]) + u s, 0 <= s <= q[Q_SMAX], lies in free space:
 * its start is in a cell of the grid whose free distance is at least the path's length.
 * False outside the grid.
 * @param {import('./broadphase.js').GridShape} grid
 * @param {Float64Array} free  from freeDistances over this grid
 * @param {Float64Array} q  path query (broadphase.js)
 */
export function pathIsFree(grid, free, q) {
  const cell = cellAt(grid, q[Q_PX], q[Q_PY]);
  return cell >= 0 && q[Q_SMAX] <= free[cell];
}
