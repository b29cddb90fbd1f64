/**
 * How far a resting ball is from the cup around the walls: the length of the shortest path of
 * cell centres (8 neighbours, diagonals only past two open sides) from the cup's cell, through
 * every cell a route could use (shared/level/route-flood.js `passable`, the over-approximation),
 * with a teleporter's entry as far from the cup as its exit. A one-way wall (shared/physics/
 * one-way.js) lets a step through it only along its way, as it lets the ball.
 *
 * The analysis uses it to rank resting places (the search's frontier, the modelled player's
 * choice), never to prove anything.
 */
import { passable } from '../level/route-flood.js';
import { buildRouteGrid, cellOf, MAX_CELLS } from '../level/route-grid.js';
import { routeScene } from '../level/reach.js';

const { SQRT2 } = Math;

/** Grid cells per ball radius (refined no further; coarsened until the grid fits). */
const CELLS_PER_RADIUS = 2;

/**
 * @param {import('../game/world.js').LoadedLevel} level  a valid level
 * @returns {(x: number, y: number) => number}  scene units; Infinity where no route reaches
 */
export function cupDistance(level) {
  const scene = routeScene({ ...level, walls: level.walls.filter((w) => !w.oneWay) });
  const [, , vw, vh] = level.viewBox;
  let cell = level.ball.r / CELLS_PER_RADIUS;
  while ((vw / cell + 4) * (vh / cell + 4) > MAX_CELLS) cell *= 1.25;
  const built = buildRouteGrid(scene, cell, Infinity);
  if (!built) return () => Infinity;
  const g = built.grid;
  const { nx, ny } = g;
  const pass = passable(g);
  const dist = new Float64Array(nx * ny).fill(Infinity);
  // Teleporters: the cells of each entry circle, by the exit's cell.
  /** @type {Map<number, number[]>} */
  const entriesByExit = new Map();
  for (const t of level.teleports ?? []) {
    const exit = cellOf(g, t.exit.x, t.exit.y);
    if (exit < 0) continue;
    const cells = entriesByExit.get(exit) ?? [];
    const reach = Math.ceil(t.entry.r / cell) + 1;
    const ci = Math.floor((t.entry.x - g.x0) / cell);
    const cj = Math.floor((t.entry.y - g.y0) / cell);
    for (let j = Math.max(0, cj - reach); j <= Math.min(ny - 1, cj + reach); j += 1) {
      for (let i = Math.max(0, ci - reach); i <= Math.min(nx - 1, ci + reach); i += 1) {
        const dx = g.x0 + (i + 0.5) * cell - t.entry.x;
        const dy = g.y0 + (j + 0.5) * cell - t.entry.y;
        if (dx * dx + dy * dy <= t.entry.r * t.entry.r) cells.push(j * nx + i);
      }
    }
    entriesByExit.set(exit, cells);
  }
  const crossing = oneWayCrossings(g, level.walls);
  const heap = createHeap(nx * ny);
  const start = cellOf(g, level.cup.x, level.cup.y);
  if (start >= 0) {
    dist[start] = 0;
    heap.push(start, 0);
  }
  // Searched from the cup, a step from c to k is the ball rolling from k to c.
  const relax = (/** @type {number} */ k, /** @type {number} */ d, /** @type {number} */ c) => {
    if (pass[k] && d < dist[k] && !crossing(k, c)) {
      dist[k] = d;
      heap.push(k, d);
    }
  };
  while (heap.size() > 0) {
    const c = heap.pop();
    const d = dist[c];
    if (heap.lastKey() > d) continue; // a stale entry
    const i = c % nx;
    const j = (c - i) / nx;
    const w = i > 0 && pass[c - 1];
    const e = i < nx - 1 && pass[c + 1];
    const n = j > 0 && pass[c - nx];
    const s = j < ny - 1 && pass[c + nx];
    if (w) relax(c - 1, d + cell, c);
    if (e) relax(c + 1, d + cell, c);
    if (n) relax(c - nx, d + cell, c);
    if (s) relax(c + nx, d + cell, c);
    const diagonal = d + cell * SQRT2;
    if (w && n) relax(c - 1 - nx, diagonal, c);
    if (e && n) relax(c + 1 - nx, diagonal, c);
    if (w && s) relax(c - 1 + nx, diagonal, c);
    if (e && s) relax(c + 1 + nx, diagonal, c);
    for (const k of entriesByExit.get(c) ?? []) relax(k, d, -1);
  }
  return (x, y) => {
    const k = cellOf(g, x, y);
    if (k < 0) return Infinity;
    if (dist[k] < Infinity) return dist[k];
    // A ball against a wall may sit in a cell the over-approximation closed: its neighbours.
    const i = k % nx;
    const j = (k - i) / nx;
    let best = Infinity;
    for (let b = Math.max(0, j - 1); b <= Math.min(ny - 1, j + 1); b += 1) {
      for (let a = Math.max(0, i - 1); a <= Math.min(nx - 1, i + 1); a += 1) {
        best = Math.min(best, dist[b * nx + a] + cell * SQRT2);
      }
    }
    return best;
  };
}

/**
 * The one-way walls' test for a step between neighbouring cells: whether rolling from cell a's
 * centre to cell b's crosses a one-way segment against its way (the line from (x1, y1) to
 * (x2, y2), passable along n = (y1 - y2, x2 - x1)). Only cells near a one-way wall are tested.
 * @param {import('../level/route-grid.js').RouteGrid} g
 * @param {Array<{ segments: number[][], oneWay?: boolean }>} walls
 * @returns {(a: number, b: number) => boolean}  b < 0: a teleporter's jump, never blocked
 */
function oneWayCrossings(g, walls) {
  const segments = walls.filter((w) => w.oneWay).flatMap((w) => w.segments);
  if (segments.length === 0) return () => false;
  const { nx, ny, cell } = g;
  /** @type {Map<number, number[]>} cell -> indices of the segments within two cells of it */
  const near = new Map();
  segments.forEach(([x1, y1, x2, y2], index) => {
    const i0 = Math.max(0, Math.floor((Math.min(x1, x2) - g.x0) / cell) - 2);
    const i1 = Math.min(nx - 1, Math.floor((Math.max(x1, x2) - g.x0) / cell) + 2);
    const j0 = Math.max(0, Math.floor((Math.min(y1, y2) - g.y0) / cell) - 2);
    const j1 = Math.min(ny - 1, Math.floor((Math.max(y1, y2) - g.y0) / cell) + 2);
    for (let j = j0; j <= j1; j += 1) {
      for (let i = i0; i <= i1; i += 1) {
        const k = j * nx + i;
        const list = near.get(k) ?? [];
        list.push(index);
        near.set(k, list);
      }
    }
  });
  const centre = (/** @type {number} */ k) => {
    const i = k % nx;
    return [g.x0 + (i + 0.5) * cell, g.y0 + ((k - i) / nx + 0.5) * cell];
  };
  const side = (
    /** @type {number[]} */ [x1, y1, x2, y2],
    /** @type {number} */ px,
    /** @type {number} */ py,
  ) => (x2 - x1) * (py - y1) - (y2 - y1) * (px - x1);
  return (a, b) => {
    if (b < 0) return false;
    const list = near.get(a);
    if (!list) return false;
    const [ax, ay] = centre(a);
    const [bx, by] = centre(b);
    for (const index of list) {
      const s = segments[index];
      const sa = side(s, ax, ay);
      const sb = side(s, bx, by);
      if ((sa > 0 && sb > 0) || (sa < 0 && sb < 0)) continue;
      const ta = (bx - ax) * (s[1] - ay) - (by - ay) * (s[0] - ax);
      const tb = (bx - ax) * (s[3] - ay) - (by - ay) * (s[2] - ax);
      if ((ta > 0 && tb > 0) || (ta < 0 && tb < 0)) continue;
      // Crossing: allowed only along the way n = (y1 - y2, x2 - x1).
      if ((bx - ax) * (s[1] - s[3]) + (by - ay) * (s[2] - s[0]) <= 0) return true;
    }
    return false;
  };
}

/**
 * A binary min-heap of (item, key) pairs in typed arrays; `pop` returns the item and leaves
 * its key in `lastKey`. Stale duplicates are the caller's to skip.
 * @param {number} capacity  items pushed at most at once, grown when needed
 */
function createHeap(capacity) {
  let items = new Int32Array(Math.max(16, capacity));
  let keys = new Float64Array(items.length);
  let n = 0;
  let last = 0;
  return {
    size: () => n,
    lastKey: () => last,
    push(/** @type {number} */ item, /** @type {number} */ key) {
      if (n === items.length) {
        const more = new Int32Array(2 * n);
        more.set(items);
        items = more;
        const moreKeys = new Float64Array(2 * n);
        moreKeys.set(keys);
        keys = moreKeys;
      }
      let k = n++;
      while (k > 0) {
        const p = (k - 1) >> 1;
        if (keys[p] <= key) break;
        items[k] = items[p];
        keys[k] = keys[p];
        k = p;
      }
      items[k] = item;
      keys[k] = key;
    },
    pop() {
      const top = items[0];
      last = keys[0];
      n -= 1;
      const item = items[n];
      const key = keys[n];
      let k = 0;
      for (;;) {
        let c = 2 * k + 1;
        if (c >= n) break;
        if (c + 1 < n && keys[c + 1] < keys[c]) c += 1;
        if (keys[c] >= key) break;
        items[k] = items[c];
        keys[k] = keys[c];
        k = c;
      }
      items[k] = item;
      keys[k] = key;
      return top;
    },
  };
}
