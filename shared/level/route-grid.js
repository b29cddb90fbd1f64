/**
 * The route grid for one cell size c (see reach.js for what it proves): at each cell centre
 * the distance D to the walls and Dw to the water edges (only where they are below r + 2c or
 * so; farther is Infinity), which cells' centres lie in water and which lie wholly in one
 * polygon, and for each column and row how its cells lie against the page. The grid covers
 * the page plus a margin of two cells, so that a route can be followed off the page.
 */
import { boxOf, edgesOf, fillPolygon, rasterWork, rasterize } from './raster.js';

const { abs, ceil, floor, SQRT2 } = Math;

/** Largest grid, in cells. */
export const MAX_CELLS = 1_000_000;
/**
 * Work budget over all grids, in cell visits: cells tested against a wall segment or water
 * edge while rasterizing, plus PASSES_PER_CELL per cell of each grid (allocating, filling and
 * three floods). Measured at about 5 to 10 ns a visit once compiled (docs/bench/levels.md).
 */
export const MAX_WORK = 6_000_000;
const PASSES_PER_CELL = 8;

/**
 * @typedef {{ x: number, y: number }} Point
 * @typedef {{ x: number, y: number, r: number }} Circle
 * @typedef {{ viewBox: number[], radius: number, tee: Point, cup: Circle,
 *   segments: number[][], water: number[][][] }} RouteScene
 *   segments: walls as [x1, y1, x2, y2]; water: polygons as [[x, y], ...]; root units
 * @typedef {{ scene: RouteScene, waterEdges: number[][], x0: number, y0: number,
 *   cell: number, nx: number, ny: number, eps: number,
 *   wall: Float64Array, edge: Float64Array, wet: Uint8Array,
 *   colIn: Uint8Array, rowIn: Uint8Array }} RouteGrid
 *   wall, edge: D and Dw at each cell centre (Infinity when far); wet: WET_* bits;
 *   colIn, rowIn: per column and row, AXIS_* bits of the cells' extent along that axis
 *
 * @typedef {'yes' | 'no' | 'unknown'} Answer
 * @typedef {{ open: Answer, escape: Point | null, escapeRoute: Point[] | null, cup: Answer,
 *   cupRoute: Point[] | null, cell: number | null, unknownBecause: 'work' | 'narrow' | null,
 *   work: number }} RouteResult
 *   escape: a point on the page's edge near where the ball can leave it (open 'yes');
 *   escapeRoute, cupRoute: the proof of a 'yes', a polyline of centre positions from the tee
 *   that keeps the ball r clear of every wall and out of water (and out of the cup circle,
 *   leaving the page; on the page, reaching the cup), ending off the page or in the cup;
 *   cell: the finest cell size used (null when no grid was affordable);
 *   unknownBecause: null when both are decided; 'work' when no grid was affordable (walls far
 *   too long, or a page far too large for the ball); 'narrow' when the finest affordable grid
 *   left a question open (a gap or passage within a few cells of the ball's width)
 */

/** Axis bits (colIn, rowIn): the cells' extent along the axis... */
/** ...meets the page's (grown by eps). */
export const AXIS_TOUCH = 2;
/** ...reaches the page's ends or beyond (the cell is not inside the open page). */
export const AXIS_BORDER = 4;
/** ...lies off the page's by more than a quarter cell. */
export const AXIS_OUT = 8;
/** The centre lies within the page's extent. */
export const AXIS_CENTRE_IN = 16;

/** wet bits: the cell's centre is in water... */
export const WET_CENTRE = 1;
/** ...the whole cell is inside one water polygon (no edge of it within h of the centre). */
export const WET_SURE = 2;

/**
 * The wet bits, polygon by polygon over its bounding box: a cell is surely wet when one
 * polygon holds all of it, so that shapes drawn overlapping, or meeting edge to edge, still
 * close the water between them.
 * @param {RouteGrid} g
 * @param {number} h
 */
function fillWater(g, h) {
  const { x0, y0, nx, cell, wet, eps } = g;
  for (const polygon of g.scene.water) {
    const box = boxOf(polygon, g);
    if (box.nx === 0 || box.ny === 0) continue;
    const sub = { x0: x0 + box.i0 * cell, y0: y0 + box.j0 * cell, nx: box.nx, ny: box.ny, cell };
    const inside = new Uint8Array(box.nx * box.ny);
    fillPolygon(polygon, sub, inside);
    const near = new Float64Array(box.nx * box.ny).fill(Infinity);
    rasterize(edgesOf([polygon]), h + 2 * eps, sub, near);
    for (let jj = 0; jj < box.ny; jj += 1) {
      for (let ii = 0; ii < box.nx; ii += 1) {
        const local = jj * box.nx + ii;
        if (!inside[local]) continue;
        const k = (box.j0 + jj) * nx + box.i0 + ii;
        wet[k] |= near[local] > h + eps ? WET_CENTRE | WET_SURE : WET_CENTRE;
      }
    }
  }
}

/**
 * PAGE axis bits for each column or row.
 * @param {number} n
 * @param {number} origin  the grid's first edge
 * @param {number} cell
 * @param {number} lo  the page's start on this axis
 * @param {number} hi  its end
 * @param {number} eps
 */
function axisBits(n, origin, cell, lo, hi, eps) {
  const bits = new Uint8Array(n);
  for (let i = 0; i < n; i += 1) {
    const a = origin + i * cell;
    const b = a + cell;
    const c = a + cell / 2;
    bits[i] =
      (b >= lo - eps && a <= hi + eps ? AXIS_TOUCH : 0) |
      (a <= lo || b >= hi ? AXIS_BORDER : 0) |
      (b < lo - cell / 4 || a > hi + cell / 4 ? AXIS_OUT : 0) |
      (c >= lo && c <= hi ? AXIS_CENTRE_IN : 0);
  }
  return bits;
}

/**
 * The distances and page bits of the grid for one cell size, or null when the grid or its
 * work is over budget.
 * @param {RouteScene} scene
 * @param {number} cell
 * @param {number} [workLeft]
 * @returns {{ grid: RouteGrid, work: number } | null}
 */
export function buildRouteGrid(scene, cell, workLeft = MAX_WORK) {
  const [vx, vy, vw, vh] = scene.viewBox;
  const margin = 2 * cell;
  const x0 = vx - margin;
  const y0 = vy - margin;
  const nx = ceil((vw + 2 * margin) / cell);
  const ny = ceil((vh + 2 * margin) / cell);
  const cells = nx * ny;
  if (!(cells > 0) || cells > MAX_CELLS) return null;
  const r = scene.radius;
  const h = (cell * SQRT2) / 2;
  // Rounding in the distances is ~1e-16 of the coordinates; eps keeps every comparison on the
  // safe side of it and of the physics' own tolerance (2^-40 of the course).
  const eps = 1e-9 * (abs(vx) + abs(vy) + vw + vh);
  const waterEdges = edgesOf(scene.water);
  // Far enough for every test below: the flood steps (r + c), blocking (r + h), entries.
  const wallReach = r + 2 * cell + 2 * eps;
  const edgeReach = 2 * cell + 2 * eps;
  let boxes = 0;
  for (const polygon of scene.water) {
    const box = boxOf(polygon, { x0, y0, nx, ny, cell });
    boxes += box.nx * box.ny;
  }
  const work =
    rasterWork(scene.segments, wallReach, cell, nx, ny) +
    2 * rasterWork(waterEdges, edgeReach, cell, nx, ny) +
    PASSES_PER_CELL * (cells + boxes);
  if (work > workLeft) return null;
  /** @type {RouteGrid} */
  const grid = {
    scene,
    waterEdges,
    x0,
    y0,
    cell,
    nx,
    ny,
    eps,
    wall: new Float64Array(cells).fill(Infinity),
    edge: new Float64Array(cells).fill(Infinity),
    wet: new Uint8Array(cells),
    colIn: axisBits(nx, x0, cell, vx, vx + vw, eps),
    rowIn: axisBits(ny, y0, cell, vy, vy + vh, eps),
  };
  rasterize(scene.segments, wallReach, grid, grid.wall);
  rasterize(waterEdges, edgeReach, grid, grid.edge);
  fillWater(grid, h);
  return { grid, work };
}

/**
 * Grid cell index of a point, or -1 off the grid.
 * @param {RouteGrid} g
 * @param {number} x
 * @param {number} y
 */
export function cellOf(g, x, y) {
  const i = floor((x - g.x0) / g.cell);
  const j = floor((y - g.y0) / g.cell);
  return i < 0 || j < 0 || i >= g.nx || j >= g.ny ? -1 : j * g.nx + i;
}

/**
 * @param {RouteGrid} g
 * @param {number} k
 * @returns {Point}
 */
export function centreOf(g, k) {
  const i = k % g.nx;
  return { x: g.x0 + (i + 0.5) * g.cell, y: g.y0 + ((k - i) / g.nx + 0.5) * g.cell };
}
