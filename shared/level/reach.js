/**
 * Route checks: can the ball roll from the tee off the page (COURSE_OPEN), and can it reach the
 * cup at all (CUP_UNREACHABLE)? Both are questions about the ball's centre, which stays at
 * least one ball radius r from every wall segment, is put back when it enters water, is out of
 * bounds when it leaves the page, and is holed when it enters the cup circle slowly
 * (shared/physics/events.js). Each answer is 'yes' or 'no' only when proved, else 'unknown'.
 *
 * The plane is sampled on a square grid of cell size c, with h = c·√2/2 a cell's half diagonal,
 * storing at each cell centre p the distance D(p) to the walls (only where it is below r + c
 * or so; farther is Infinity) and Dw(p) to the water edges. Both are 1-Lipschitz: along a
 * segment pq of length L every point m has D(m) ≥ (D(p) + D(q) − L) / 2.
 *
 *   - Proving 'yes' (under-approximation): a route of cell centres, each step to a side
 *     neighbour (L = c) with D(p) + D(q) ≥ 2r + c, so that the whole step keeps the ball r
 *     clear of the walls; with Dw(p) + Dw(q) > c, so that it crosses no water edge, starting
 *     dry; leaving the page, also clear of the cup circle (the ball could be holed on the way);
 *     reaching the cup, on the page throughout. The tee joins the grid, and the route joins
 *     the cup, by one straight roll checked the same way (or, failing that, exactly against
 *     every wall and water edge). Such a route is a sequence of straight shots the ball can
 *     roll, so it proves that the ball can leave the page (a centre off the page) or reach the
 *     cup (a centre inside the cup circle). The route comes with the answer.
 *   - Proving 'no' (over-approximation): a cell is blocked when D + h < r (no point of the
 *     closed cell is r from the walls), surely wet when its centre is in a water polygon with
 *     no edge of that polygon within h (the whole cell is in it), and off limits when it does
 *     not touch the page. A route the ball can roll
 *     visits only cells that are none of these (each cell it crosses holds one of its points,
 *     and passing a corner it also crosses a side neighbour's cell), so a 4-neighbour flood
 *     from the tee's cell through those cells reaches every cell a route can. When the flood
 *     touches no cell on the page's border, the course is closed; when it touches no cell
 *     within R + h of the cup, the cup is unreachable.
 *
 * What the two bounds leave open (a gap or passage within a few cells of the ball's width) is
 * checked again on a grid twice as fine, while the work budget allows; what is still open is
 * 'unknown', with the reason. Grids are over the page plus a margin of two cells, so that a
 * route can be followed off the page.
 *
 * The parts, one file each: raster.js (distances and fills on a grid of cells), route-grid.js
 * (the grid for one cell size), route-flood.js (the over-approximation, proving 'no'),
 * route-proof.js (the under-approximation, proving 'yes'); this file refines the grid and
 * combines the answers.
 */
import { MAX_CELLS, MAX_WORK, buildRouteGrid } from './route-grid.js';
import { floodMaybe } from './route-flood.js';
import { provedRoute } from './route-proof.js';
import { ZONE_KIND } from '../zone-kinds.js';

const { ceil, max, min } = Math;

/** The first grid: cells per ball radius (coarser if the page is too large for it). */
const CELLS_PER_RADIUS = 2;
/** Refinements after the first grid, each halving the cell (while the budget allows). */
const MAX_REFINEMENTS = 3;

/** @typedef {import('./route-grid.js').RouteScene} RouteScene */
/** @typedef {import('./route-grid.js').RouteResult} RouteResult */

/**
 * The first cell size: half the ball radius, or coarser (up to a whole radius) when
 * the page is too large for a grid that fine; null when even that is over MAX_CELLS.
 * @param {number[]} viewBox
 * @param {number} r
 */
function firstCell(viewBox, r) {
  const [, , w, h] = viewBox;
  const fits = (/** @type {number} */ cell) => ceil(w / cell + 4) * ceil(h / cell + 4) <= MAX_CELLS;
  let cell = r / CELLS_PER_RADIUS;
  while (!fits(cell) && cell <= r) cell *= 1.25;
  return cell <= r ? cell : null;
}

/**
 * The route checks' view of a loaded level (or of its placement scene): the ball and cup
 * circles, every wall segment and the water polygons.
 * @param {{ viewBox: number[], ball: { x: number, y: number, r: number },
 *   cup: { x: number, y: number, r: number }, walls: Array<{ segments: number[][] }>,
 *   zones: Array<{ kind: string, polygon: number[][] }> }} level
 * @returns {RouteScene}
 */
export function routeScene(level) {
  return {
    viewBox: level.viewBox,
    radius: level.ball.r,
    tee: level.ball,
    cup: level.cup,
    segments: level.walls.flatMap((w) => w.segments),
    // Zones that end a shot end a route too (shared/zone-kinds.js blocksRoute).
    water: level.zones.filter((z) => ZONE_KIND[z.kind]?.blocksRoute).map((z) => z.polygon),
  };
}

/**
 * Whether the ball can leave the page and whether it can reach the cup, each 'yes' or 'no'
 * only when proved (see the top of this file), else 'unknown' with the reason.
 * @param {RouteScene} scene  a valid placement: the tee and the cup on the page, dry, at least
 *   their radius from every wall
 * @param {{ maxWork?: number, cell?: number }} [options]  maxWork: the work budget; cell: the
 *   first grid's cell size (tests vary both to check that no two grids contradict each other)
 * @returns {RouteResult}
 */
export function checkRoutes(scene, options = {}) {
  const maxWork = options.maxWork ?? MAX_WORK;
  /** @type {RouteResult} */
  const result = {
    open: 'unknown',
    escape: null,
    escapeRoute: null,
    cup: 'unknown',
    cupRoute: null,
    cell: null,
    unknownBecause: 'work',
    work: 0,
  };
  let cell = options.cell ?? firstCell(scene.viewBox, scene.radius);
  for (let level = 0; cell !== null && level <= MAX_REFINEMENTS; level += 1, cell /= 2) {
    const built = buildRouteGrid(scene, cell, maxWork - result.work);
    if (!built) break;
    const g = built.grid;
    const budget = { left: maxWork - result.work - built.work };
    const over = floodMaybe(g, scene.tee);
    if (result.open === 'unknown') {
      result.escapeRoute = over.border ? provedRoute(g, 'escape', budget) : null;
      result.open = !over.border ? 'no' : result.escapeRoute ? 'yes' : 'unknown';
    }
    if (result.cup === 'unknown') {
      result.cupRoute = over.cup ? provedRoute(g, 'cup', budget) : null;
      result.cup = !over.cup ? 'no' : result.cupRoute ? 'yes' : 'unknown';
    }
    result.work = maxWork - max(0, budget.left);
    result.cell = cell;
    if (result.open !== 'unknown' && result.cup !== 'unknown') break;
    if (budget.left < 0) break;
  }
  if (result.escapeRoute) {
    const [vx, vy, vw, vh] = scene.viewBox;
    const exit = result.escapeRoute[result.escapeRoute.length - 1];
    result.escape = {
      x: min(vx + vw, max(vx, exit.x)),
      y: min(vy + vh, max(vy, exit.y)),
    };
  }
  result.unknownBecause =
    result.open !== 'unknown' && result.cup !== 'unknown'
      ? null
      : result.cell === null
        ? 'work'
        : 'narrow';
  return result;
}
