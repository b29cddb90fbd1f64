/**
 * A shot planner for the finishability test (finishable.test.js), with the
 * game's own physics: shared/game holePhysics (GAME_DEFAULTS in ball radii,
 * overridden by the level's settings) and the swept solver, as the server plays.
 *
 * Greedy over a fan of shots: DIRECTIONS × POWERS, plus AIMED_POWERS aimed
 * straight at the cup. A holed shot ends the search; water and out of bounds
 * are never chosen (each costs a penalty stroke); otherwise the shot whose
 * resting place is closest to the cup *around the walls* wins, that distance
 * being breadth-first steps from the cup on the level's route grid
 * (shared/level/route-flood.js, through every cell a route could use), so the planner
 * does not try to putt through a wall.
 */
import { holePhysics } from '../../../shared/game/index.js';
import { floodMaybe } from '../../../shared/level/route-flood.js';
import { buildRouteGrid, cellOf } from '../../../shared/level/route-grid.js';
import { routeScene } from '../../../shared/level/reach.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';

export const DIRECTIONS = 72;
export const POWERS = 12;
export const AIMED_POWERS = 40;

/**
 * A function (from, [vx, vy, tick?]) -> simulateShot result, for shot vectors of
 * length ≤ 1 as a player sends them, hit at hole tick `tick` (default 0: the movers' clock).
 * @param {object} level  loadLevel output
 */
export function shooter(level) {
  const hole = holePhysics(level);
  const world = createWorld(hole.world);
  return {
    tee: hole.tee,
    shoot: (from, [vx, vy, tick = 0]) =>
      simulateShot(
        world,
        { x: from.x, y: from.y, vx: vx * hole.maxShotSpeed, vy: vy * hole.maxShotSpeed },
        { dtS: hole.dtS, maxTimeS: hole.maxTimeS, startTick: tick },
      ),
  };
}

/** Grid steps from the cup to a point, around the walls. */
function distanceToCup(level) {
  const { grid } = buildRouteGrid(routeScene(level), level.ball.r / 2);
  const { steps } = floodMaybe(grid, level.cup);
  return (x, y) => {
    const c = cellOf(grid, x, y);
    // A ball at rest is in a cell a route can use, so its cell has steps (-1 off the grid).
    return c >= 0 && steps[c] >= 0 ? steps[c] : Infinity;
  };
}

/** The fan of shot vectors from a point. */
function fan(from, cup) {
  const shots = [];
  for (let a = 0; a < DIRECTIONS; a += 1) {
    const t = (2 * Math.PI * a) / DIRECTIONS;
    for (let p = 1; p <= POWERS; p += 1)
      shots.push([(Math.cos(t) * p) / POWERS, (Math.sin(t) * p) / POWERS]);
  }
  const dx = cup.x - from.x;
  const dy = cup.y - from.y;
  const d = Math.hypot(dx, dy);
  for (let p = 1; p <= AIMED_POWERS; p += 1) {
    shots.push([((dx / d) * p) / AIMED_POWERS, ((dy / d) * p) / AIMED_POWERS]);
  }
  return shots;
}

/**
 * @param {object} level  loadLevel output
 * @param {number} maxStrokes
 * @returns {{ holed: boolean, shots: number[][], simulated: number }}
 */
export function plan(level, maxStrokes) {
  const { tee, shoot } = shooter(level);
  const cost = distanceToCup(level);
  let at = { ...tee };
  const shots = [];
  let simulated = 0;
  while (shots.length < maxStrokes) {
    let best = null;
    for (const shot of fan(at, level.cup)) {
      const r = shoot(at, shot);
      simulated += 1;
      if (r.outcome === 'holed') return { holed: true, shots: [...shots, shot], simulated };
      if (r.outcome === 'water' || r.outcome === 'out') continue;
      const c = cost(r.x, r.y);
      if (!best || c < best.c) best = { c, shot, x: r.x, y: r.y };
    }
    if (!best) break;
    shots.push(best.shot);
    at = { x: best.x, y: best.y };
  }
  return { holed: false, shots, simulated };
}
