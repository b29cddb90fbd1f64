/**
 * createWorld with many long walls: the grids keep their listings within a budget linear in
 * the segment count (so the build is bounded: its time is in bench/physics.md, not here), and
 * what they hold is still right: every wall within reach is listed under the ball, and the
 * free distances are lower bounds.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { LISTINGS_PER_ITEM, MIN_LISTINGS } from '../../../shared/physics/broadphase.js';
import {
  crossingLines,
  rng,
  wallDistance,
  worldDefinition,
} from '../../fixtures/physics/scenes.js';

const scene = crossingLines(100);
const def = worldDefinition(scene, { bounds: null });
const world = createWorld(def);
const r = scene.ball.r;

/** The cell of a grid holding (x, y), as broadphase.js computes it. */
function cellOf(grid, x, y) {
  const ix = Math.floor((x - grid.x0) * grid.invH);
  const iy = Math.floor((y - grid.y0) * grid.invH);
  return ix >= 0 && iy >= 0 && ix < grid.nx && iy < grid.ny ? iy * grid.nx + ix : -1;
}

describe('a world of 4,954 long crossing walls at r = 0.5', () => {
  test('its grids list each wall a bounded number of times', () => {
    expect(world.segmentCount).toBe(4954);
    const n = world.segmentCount;
    // Without the budget, each wall of a few hundred units at cells of 1 unit would be listed
    // in about a thousand cells of each grid.
    expect(world.wallGrid.cellItems.length).toBeLessThanOrEqual(
      LISTINGS_PER_ITEM * n + MIN_LISTINGS,
    );
    // The free-space grid is cells only: it lists nothing.
    expect(world.freeGrid.cellItems).toHaveLength(0);
  });

  test('the cell under a point lists every wall within r of it, and free space is a lower bound', () => {
    const random = rng(5);
    const segments = def.segments;
    for (let i = 0; i < 300; i++) {
      const x = random() * 1000;
      const y = random() * 1414;
      const near = [];
      for (let s = 0; s < segments.length; s++) {
        if (wallDistance([segments[s]], x, y) <= r) near.push(s);
      }
      const g = world.wallGrid;
      const c = cellOf(g, x, y);
      const listed = new Set(g.cellItems.subarray(g.cellStart[c], g.cellStart[c + 1]));
      // Kept segments are in input order (none dropped here).
      for (const s of near) expect(listed.has(s)).toBe(true);
      const f = cellOf(world.freeGrid, x, y);
      const gap = Math.max(0, wallDistance(segments, x, y) - r);
      expect(world.wallFree[f]).toBeLessThanOrEqual(gap + 1e-9);
    }
  });

  test('shots in it never come closer than r to a wall', () => {
    const random = rng(9);
    let played = 0;
    let contacts = 0;
    while (played < 4) {
      const x = random() * 1000;
      const y = random() * 1414;
      if (wallDistance(def.segments, x, y) < 2 * r) continue;
      const angle = 2 * Math.PI * random();
      const result = simulateShot(
        world,
        { x, y, vx: 300 * Math.cos(angle), vy: 300 * Math.sin(angle) },
        { dtS: 1 / 120, maxTimeS: 3, record: true },
      );
      const tr = result.trajectory;
      for (let k = 0; k < tr.length; k += 3) {
        expect(wallDistance(def.segments, tr[k + 1], tr[k + 2])).toBeGreaterThanOrEqual(r - 1e-9);
      }
      contacts += result.contacts.length;
      played++;
    }
    // Among walls this dense, the shots do meet them.
    expect(contacts).toBeGreaterThan(0);
  });
});
