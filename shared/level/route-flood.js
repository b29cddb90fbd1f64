/**
 * The over-approximation (reach.js): every cell a route the ball can roll could pass through,
 * flooded from the tee's cell. What it does not reach, no shot sequence reaches, which proves
 * a course closed or a cup unreachable.
 */
import { AXIS_BORDER, AXIS_TOUCH, WET_SURE, cellOf } from './route-grid.js';

const { floor, max, min, SQRT2 } = Math;

/** @typedef {import('./route-grid.js').RouteGrid} RouteGrid */
/** @typedef {import('./route-grid.js').Point} Point */

/**
 * Per cell, 1 where a route could pass through it (the over-approximation): not blocked by
 * the walls, not surely wet, touching the page; else 0.
 * @param {RouteGrid} g
 * @returns {Uint8Array}
 */
export function passable(g) {
  const { nx, ny, wall, wet, colIn, rowIn, eps } = g;
  const h = (g.cell * SQRT2) / 2;
  const blockedBelow = g.scene.radius - eps - h;
  const pass = new Uint8Array(nx * ny);
  for (let j = 0; j < ny; j += 1) {
    if ((rowIn[j] & AXIS_TOUCH) === 0) continue;
    for (let i = 0, k = j * nx; i < nx; i += 1, k += 1) {
      pass[k] = Number(
        (colIn[i] & AXIS_TOUCH) !== 0 && wall[k] >= blockedBelow && !(wet[k] & WET_SURE),
      );
    }
  }
  return pass;
}

/**
 * Breadth-first steps (4-neighbour) from the tee's cell through the cells a route could pass
 * (passable); -1 where not reached. Also whether the flood touched the page's border and the
 * cup (a cell centre within R + h of the cup's).
 * @param {RouteGrid} g
 * @param {Point} from
 * @returns {{ steps: Int32Array, border: boolean, cup: boolean }}
 */
export function floodMaybe(g, from) {
  const { nx, ny, colIn, rowIn, eps } = g;
  const { cup } = g.scene;
  const cells = nx * ny;
  const h = (g.cell * SQRT2) / 2;
  // One pass for what a cell allows, then the flood reads one byte per neighbour.
  const pass = passable(g);
  const steps = new Int32Array(cells).fill(-1);
  const queue = new Int32Array(cells);
  let tail = 0;
  const start = cellOf(g, from.x, from.y);
  if (start >= 0) {
    steps[start] = 0;
    queue[tail++] = start;
  }
  let border = false;
  for (let head = 0; head < tail; head += 1) {
    const c = queue[head];
    const i = c % nx;
    const next = steps[c] + 1;
    if (i > 0 && pass[c - 1] && steps[c - 1] < 0) {
      steps[c - 1] = next;
      queue[tail++] = c - 1;
    }
    if (i < nx - 1 && pass[c + 1] && steps[c + 1] < 0) {
      steps[c + 1] = next;
      queue[tail++] = c + 1;
    }
    if (c >= nx && pass[c - nx] && steps[c - nx] < 0) {
      steps[c - nx] = next;
      queue[tail++] = c - nx;
    }
    if (c + nx < cells && pass[c + nx] && steps[c + nx] < 0) {
      steps[c + nx] = next;
      queue[tail++] = c + nx;
    }
  }
  // Touched: the border (a cell not inside the open page), the cup (a centre within R + h).
  for (let j = 0; j < ny && !border; j += 1) {
    for (let i = 0, k = j * nx; i < nx; i += 1, k += 1) {
      if (steps[k] >= 0 && (colIn[i] | rowIn[j]) & AXIS_BORDER) {
        border = true;
        break;
      }
    }
  }
  const near = cup.r + h + eps;
  let touchesCup = false;
  const i0 = max(0, floor((cup.x - near - g.x0) / g.cell));
  const i1 = min(nx - 1, floor((cup.x + near - g.x0) / g.cell));
  const j0 = max(0, floor((cup.y - near - g.y0) / g.cell));
  const j1 = min(ny - 1, floor((cup.y + near - g.y0) / g.cell));
  for (let j = j0; j <= j1 && !touchesCup; j += 1) {
    for (let i = i0; i <= i1; i += 1) {
      const dx = g.x0 + (i + 0.5) * g.cell - cup.x;
      const dy = g.y0 + (j + 0.5) * g.cell - cup.y;
      if (steps[j * nx + i] >= 0 && dx * dx + dy * dy <= near * near) {
        touchesCup = true;
        break;
      }
    }
  }
  return { steps, border, cup: touchesCup };
}
