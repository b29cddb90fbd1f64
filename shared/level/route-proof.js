/**
 * The under-approximation (reach.js): a route of cell centres whose every straight piece keeps
 * the ball r clear of the walls and out of water, which proves that the ball can leave the
 * page or reach the cup. The route is returned as the proof.
 */
import { distanceToSegment } from './geometry.js';
import { AXIS_CENTRE_IN, AXIS_OUT, cellOf, centreOf } from './route-grid.js';

const { max, min, sqrt, SQRT2 } = Math;

/** Cells around a point tried for a straight roll onto the grid. */
const ENTRY_SPAN = 3;
/** @typedef {import('./route-grid.js').RouteGrid} RouteGrid */
/** @typedef {import('./route-grid.js').Point} Point */
/** @typedef {import('./route-grid.js').Circle} Circle */

/**
 * Least distance between segments p and s: 0 when they meet, else the least of the four
 * endpoint-to-segment distances.
 * @param {number[]} p
 * @param {number[]} s
 */
export function segmentDistance(p, s) {
  const orient = (
    /** @type {number} */ ax,
    /** @type {number} */ ay,
    /** @type {number} */ bx,
    /** @type {number} */ by,
    /** @type {number} */ cx,
    /** @type {number} */ cy,
  ) => (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const d1 = orient(s[0], s[1], s[2], s[3], p[0], p[1]);
  const d2 = orient(s[0], s[1], s[2], s[3], p[2], p[3]);
  const d3 = orient(p[0], p[1], p[2], p[3], s[0], s[1]);
  const d4 = orient(p[0], p[1], p[2], p[3], s[2], s[3]);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return 0;
  return min(
    distanceToSegment(p[0], p[1], s),
    distanceToSegment(p[2], p[3], s),
    distanceToSegment(s[0], s[1], p),
    distanceToSegment(s[2], s[3], p),
  );
}

/**
 * Whether the ball rolls straight from a dry point `from` to `to` clear of the walls, out of
 * water and (when `avoid` is given) out of that circle, tested exactly.
 * @param {number[][]} walls  the wall segments that could be near the roll
 * @param {number[][]} edges  the water edges that could be near it
 * @param {number} r
 * @param {Point} from
 * @param {Point} to
 * @param {Circle | null} avoid
 */
function straightRoll(walls, edges, r, from, to, avoid) {
  const path = [from.x, from.y, to.x, to.y];
  for (const s of walls) if (segmentDistance(path, s) < r) return false;
  for (const e of edges) if (segmentDistance(path, e) === 0) return false;
  return !avoid || distanceToSegment(avoid.x, avoid.y, path) > avoid.r;
}

/**
 * The cells whose centre the ball reaches from a dry point `at` (r or more from the walls) by
 * one straight roll that also satisfies `stepOk` at the far end; exact tests, within the
 * budget of segment tests.
 * @param {RouteGrid} g
 * @param {Point} at
 * @param {(k: number) => boolean} nodeOk
 * @param {Circle | null} avoid
 * @param {{ left: number }} budget
 */
function entries(g, at, nodeOk, avoid, budget) {
  const own = cellOf(g, at.x, at.y);
  if (own < 0) return [];
  const { scene, cell } = g;
  const reach = (ENTRY_SPAN + 1) * cell * SQRT2 + scene.radius;
  const near = (/** @type {number[]} */ s) =>
    min(s[0], s[2]) <= at.x + reach &&
    max(s[0], s[2]) >= at.x - reach &&
    min(s[1], s[3]) <= at.y + reach &&
    max(s[1], s[3]) >= at.y - reach;
  const walls = scene.segments.filter(near);
  const edges = g.waterEdges.filter(near);
  budget.left -= scene.segments.length + g.waterEdges.length;
  const out = [];
  const i = own % g.nx;
  const j = (own - i) / g.nx;
  for (let dj = -ENTRY_SPAN; dj <= ENTRY_SPAN; dj += 1) {
    for (let di = -ENTRY_SPAN; di <= ENTRY_SPAN; di += 1) {
      const ii = i + di;
      const jj = j + dj;
      if (ii < 0 || jj < 0 || ii >= g.nx || jj >= g.ny) continue;
      const k = jj * g.nx + ii;
      if (!nodeOk(k)) continue;
      budget.left -= walls.length + edges.length;
      if (budget.left < 0) return out;
      if (straightRoll(walls, edges, scene.radius, at, centreOf(g, k), avoid)) out.push(k);
    }
  }
  return out;
}

/**
 * A proved route (the under-approximation): from the tee through cell centres, each step kept
 * clear by the Lipschitz bound, to a goal.
 * @param {RouteGrid} g
 * @param {'escape' | 'cup'} goal  escape: off the page, avoiding the cup circle; cup: into
 *   the cup circle, on the page throughout
 * @param {{ left: number }} budget
 * @returns {Point[] | null}
 */
export function provedRoute(g, goal, budget) {
  const { nx, ny, wall, edge, wet, colIn, rowIn, eps, cell, scene } = g;
  const { tee, cup } = scene;
  const r = scene.radius;
  const escape = goal === 'escape';
  const cells = nx * ny;
  /** @param {number} k */
  const toCup = (k) => {
    const i = k % nx;
    const dx = g.x0 + (i + 0.5) * cell - cup.x;
    const dy = g.y0 + ((k - i) / nx + 0.5) * cell - cup.y;
    return sqrt(dx * dx + dy * dy);
  };
  // Nodes: dry centres r clear of the walls, off any water edge; going for the cup, on the
  // page; leaving the page, out of the cup circle. NEAR_CUP marks where a step may come within
  // the cup circle and is tested exactly.
  const NODE = 1;
  const NEAR_CUP = 2;
  const node = new Uint8Array(cells);
  const nearCup = cup.r + cell + eps;
  for (let j = 0; j < ny; j += 1) {
    if (!escape && (rowIn[j] & AXIS_CENTRE_IN) === 0) continue;
    const dy = g.y0 + (j + 0.5) * cell - cup.y;
    for (let i = 0, k = j * nx; i < nx; i += 1, k += 1) {
      if (!(wall[k] >= r + eps) || wet[k] || !(edge[k] > eps)) continue;
      if (!escape && (colIn[i] & AXIS_CENTRE_IN) === 0) continue;
      if (escape) {
        const dx = g.x0 + (i + 0.5) * cell - cup.x;
        const d2 = dx * dx + dy * dy;
        if (d2 <= (cup.r + eps) * (cup.r + eps)) continue;
        node[k] = d2 <= nearCup * nearCup ? NODE | NEAR_CUP : NODE;
      } else node[k] = NODE;
    }
  }
  const isGoal = (/** @type {number} */ k) => {
    const i = k % nx;
    const j = (k - i) / nx;
    return escape ? ((colIn[i] | rowIn[j]) & AXIS_OUT) !== 0 : toCup(k) < cup.r - eps;
  };
  const from = new Int32Array(cells).fill(-2);
  const queue = new Int32Array(cells);
  let tail = 0;
  for (const k of entries(g, tee, (n) => node[n] !== 0, escape ? cup : null, budget)) {
    from[k] = -1;
    queue[tail++] = k;
  }
  const stepClear = 2 * r + cell + eps;
  const stepDry = cell + eps;
  const stepOffCup = 2 * cup.r + cell + eps;
  /**
   * @param {number} c
   * @param {number} n
   */
  const step = (c, n) =>
    node[n] !== 0 &&
    from[n] === -2 &&
    wall[c] + wall[n] >= stepClear &&
    edge[c] + edge[n] > stepDry &&
    !((node[c] | node[n]) & NEAR_CUP && !(toCup(c) + toCup(n) > stepOffCup));
  let goalCell = -1;
  for (let head = 0; head < tail; head += 1) {
    const c = queue[head];
    if (isGoal(c)) {
      goalCell = c;
      break;
    }
    const i = c % nx;
    if (i > 0 && step(c, c - 1)) {
      from[c - 1] = c;
      queue[tail++] = c - 1;
    }
    if (i < nx - 1 && step(c, c + 1)) {
      from[c + 1] = c;
      queue[tail++] = c + 1;
    }
    if (c >= nx && step(c, c - nx)) {
      from[c - nx] = c;
      queue[tail++] = c - nx;
    }
    if (c + nx < cells && step(c, c + nx)) {
      from[c + nx] = c;
      queue[tail++] = c + nx;
    }
  }
  /** @param {number} k */
  const chain = (k) => {
    const out = [];
    for (let c = k; c >= 0; c = from[c]) out.push(centreOf(g, c));
    return [{ x: tee.x, y: tee.y }, ...out.reverse()];
  };
  if (goalCell >= 0) return chain(goalCell);
  if (escape) return null;
  // A cup close to a wall may hold no node: a last straight roll into its middle.
  const last = entries(g, cup, (k) => from[k] !== -2, null, budget)[0];
  return last === undefined ? null : [...chain(last), { x: cup.x, y: cup.y }];
}
