/**
 * Where the ball's centre can go, on a grid over the viewBox: a cell is free
 * when its centre is farther than CLEARANCE_RADII ball radii from every wall
 * segment. A breadth-first fill from the tee then tells whether the ball can
 * leave the page (a gap in the walls) and whether it can reach the cup, and
 * gives grid distances around walls (used by the finishability test to plan
 * shots). It is an approximation for warnings only: passages narrower than
 * about 2 × 0.9 ball radii count as closed, and a passage barely wider than
 * the ball may be missed, so it never produces an error.
 */
import { distanceToSegment } from './geometry.js';

/** Cells per ball radius. */
const CELLS_PER_RADIUS = 2;
/** Largest grid, in cells; coarser cells beyond it, and no check when a cell exceeds a radius. */
const MAX_CELLS = 1_000_000;
/** A free cell's clearance from walls, in ball radii (< 1: a ball touching a wall is not stuck). */
const CLEARANCE_RADII = 0.9;
/** Most samples along the walls; beyond it (walls far longer than any hole's) there is no check. */
const MAX_SAMPLES = 200_000;

/**
 * @typedef {{ x0: number, y0: number, cell: number, nx: number, ny: number,
 *   blocked: Uint8Array }} Grid
 */

/**
 * @param {number[][]} segments  [x1, y1, x2, y2] in root units
 * @param {number[]} viewBox
 * @param {number} radius  ball radius
 * @returns {Grid | null}  null when the page is too large for a grid finer than the ball,
 *   or the walls too long to rasterize quickly
 */
export function buildGrid(segments, viewBox, radius) {
  const [x0, y0, w, h] = viewBox;
  let cell = radius / CELLS_PER_RADIUS;
  if ((w / cell) * (h / cell) > MAX_CELLS) cell = Math.sqrt((w * h) / MAX_CELLS);
  if (!(cell > 0) || cell > radius) return null;
  const nx = Math.ceil(w / cell);
  const ny = Math.ceil(h / cell);
  const clear = CLEARANCE_RADII * radius;
  // Each segment is visited in samples half a cell apart; around each sample, the cells
  // whose centres can lie within `clear` of the segment get the exact distance test.
  // The work is proportional to the walls' total length, bounded by MAX_SAMPLES.
  const spacing = cell / 2;
  let samples = 0;
  for (const s of segments)
    samples += Math.ceil(Math.hypot(s[2] - s[0], s[3] - s[1]) / spacing) + 1;
  if (samples > MAX_SAMPLES) return null;
  const blocked = new Uint8Array(nx * ny);
  const reach = clear + spacing / 2 + cell;
  for (const s of segments) {
    const n = Math.ceil(Math.hypot(s[2] - s[0], s[3] - s[1]) / spacing);
    for (let k = 0; k <= n; k += 1) {
      const px = s[0] + ((s[2] - s[0]) * k) / Math.max(n, 1);
      const py = s[1] + ((s[3] - s[1]) * k) / Math.max(n, 1);
      const i0 = Math.max(0, Math.floor((px - reach - x0) / cell));
      const i1 = Math.min(nx - 1, Math.floor((px + reach - x0) / cell));
      const j0 = Math.max(0, Math.floor((py - reach - y0) / cell));
      const j1 = Math.min(ny - 1, Math.floor((py + reach - y0) / cell));
      for (let j = j0; j <= j1; j += 1) {
        const cy = y0 + (j + 0.5) * cell;
        for (let i = i0; i <= i1; i += 1) {
          if (blocked[j * nx + i]) continue;
          if (distanceToSegment(x0 + (i + 0.5) * cell, cy, s) < clear) blocked[j * nx + i] = 1;
        }
      }
    }
  }
  return { x0, y0, cell, nx, ny, blocked };
}

/**
 * Grid cell index of a point, or -1 outside the grid.
 * @param {Grid} g
 * @param {number} x
 * @param {number} y
 */
export function cellOf(g, x, y) {
  const i = Math.floor((x - g.x0) / g.cell);
  const j = Math.floor((y - g.y0) / g.cell);
  return i < 0 || j < 0 || i >= g.nx || j >= g.ny ? -1 : j * g.nx + i;
}

/**
 * Breadth-first steps (4-neighbour) from a point to every free cell; -1 where
 * unreachable. `escape` is the first border cell reached, if any.
 * @param {Grid} g
 * @param {number} x
 * @param {number} y
 * @returns {{ steps: Int32Array, escape: { x: number, y: number } | null }}
 */
export function flood(g, x, y) {
  const steps = new Int32Array(g.nx * g.ny).fill(-1);
  let escape = null;
  const start = cellOf(g, x, y);
  if (start === -1 || g.blocked[start]) return { steps, escape };
  const queue = new Int32Array(g.nx * g.ny);
  let head = 0;
  let tail = 0;
  queue[tail++] = start;
  steps[start] = 0;
  while (head < tail) {
    const c = queue[head++];
    const i = c % g.nx;
    const j = (c - i) / g.nx;
    if (!escape && (i === 0 || j === 0 || i === g.nx - 1 || j === g.ny - 1)) {
      escape = { x: g.x0 + (i + 0.5) * g.cell, y: g.y0 + (j + 0.5) * g.cell };
    }
    const next = steps[c] + 1;
    const neighbours = [
      i > 0 ? c - 1 : -1,
      i < g.nx - 1 ? c + 1 : -1,
      j > 0 ? c - g.nx : -1,
      j < g.ny - 1 ? c + g.nx : -1,
    ];
    for (const n of neighbours) {
      if (n >= 0 && !g.blocked[n] && steps[n] < 0) {
        steps[n] = next;
        queue[tail++] = n;
      }
    }
  }
  return { steps, escape };
}

/**
 * Whether any free cell whose centre lies within `r` of (x, y) was reached.
 * @param {Grid} g
 * @param {Int32Array} steps
 * @param {number} x
 * @param {number} y
 * @param {number} r
 */
export function reaches(g, steps, x, y, r) {
  const i0 = Math.max(0, Math.floor((x - r - g.x0) / g.cell));
  const i1 = Math.min(g.nx - 1, Math.floor((x + r - g.x0) / g.cell));
  const j0 = Math.max(0, Math.floor((y - r - g.y0) / g.cell));
  const j1 = Math.min(g.ny - 1, Math.floor((y + r - g.y0) / g.cell));
  for (let j = j0; j <= j1; j += 1) {
    for (let i = i0; i <= i1; i += 1) {
      const dx = g.x0 + (i + 0.5) * g.cell - x;
      const dy = g.y0 + (j + 0.5) * g.cell - y;
      if (dx * dx + dy * dy <= r * r && steps[j * g.nx + i] >= 0) return true;
    }
  }
  return false;
}
