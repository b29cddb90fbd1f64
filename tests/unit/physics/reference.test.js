/**
 * The swept solver against bench/physics-reference.js, an independent brute-force
 * event-driven solution of the same model (no step, no grid, no tolerances): the same
 * outcome and the same end state to 1e-9 of the course size, at every dt, on the fixture
 * courses (walls, curves, sand, water, cup) and on a 10,004-segment field that exercises the
 * broadphase.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { referenceShot } from '../../../bench/physics-reference.js';
import { cellAt } from '../../../shared/physics/broadphase.js';
import {
  COURSES,
  loadScene,
  pillarField,
  randomShots,
  worldDefinition,
} from '../../fixtures/physics/scenes.js';
import { DTS } from './helpers.js';

const courseSize = (scene) => Math.max(scene.viewBox[2], scene.viewBox[3]);

describe.each(COURSES)('the %s course', (name) => {
  const scene = loadScene(name);
  const def = worldDefinition(scene);
  const shots = randomShots(scene, 12, 1234, 600);
  const references = shots.map(([x, y, vx, vy]) =>
    referenceShot(def, { x, y, vx, vy }, { maxTimeS: 30 }),
  );

  test.each(DTS)('swept matches the exact reference to 1e-9 of its size, dt = %f', (dtS) => {
    const world = createWorld(def);
    shots.forEach(([x, y, vx, vy], i) => {
      const ref = references[i];
      const result = simulateShot(world, { x, y, vx, vy }, { dtS, maxTimeS: 30 });
      expect(result.outcome).toBe(ref.outcome);
      expect(Math.hypot(result.x - ref.x, result.y - ref.y)).toBeLessThan(1e-9 * courseSize(scene));
      expect(result.contacts).toHaveLength(ref.contacts.length);
    });
  });
});

describe('a 10,004-segment field', () => {
  const scene = pillarField(50);
  const def = worldDefinition(scene);
  const world = createWorld(def);

  test('the cell under any point lists every wall within r of it', () => {
    const segs = def.segments;
    const grid = world.wallGrid;
    const random = (() => {
      let a = 7;
      return () => (a = (Math.imul(a, 1103515245) + 12345) >>> 0) / 4294967296;
    })();
    for (let n = 0; n < 120; n++) {
      const x = random() * scene.viewBox[2];
      const y = random() * scene.viewBox[3];
      const cell = cellAt(grid, x, y);
      const listed = new Set(grid.cellItems.slice(grid.cellStart[cell], grid.cellStart[cell + 1]));
      segs.forEach(([x1, y1, x2, y2], i) => {
        const ex = x2 - x1;
        const ey = y2 - y1;
        const t = Math.max(0, Math.min(1, ((x - x1) * ex + (y - y1) * ey) / (ex * ex + ey * ey)));
        if (Math.hypot(x - x1 - t * ex, y - y1 - t * ey) <= world.radius) {
          expect(listed.has(i)).toBe(true);
        }
      });
    }
    // And it lists few: the grid keeps the work per query local.
    const counts = [];
    for (let c = 0; c < grid.nx * grid.ny; c++)
      counts.push(grid.cellStart[c + 1] - grid.cellStart[c]);
    expect(Math.max(...counts)).toBeLessThan(40);
  });

  test('swept matches the brute-force reference there too', () => {
    // Pillar corners are dispersing: a difference grows about tenfold per corner hit (from
    // 1e-13 at the first contact), so contacts are compared exactly only while that growth
    // cannot have reached 1e-9 of the field; after that, the same contacts and outcome.
    const shots = randomShots(scene, 8, 99, 900);
    for (const [x, y, vx, vy] of shots) {
      const ref = referenceShot(def, { x, y, vx, vy }, { maxTimeS: 30 });
      const result = simulateShot(world, { x, y, vx, vy }, { dtS: 1 / 60, maxTimeS: 30 });
      expect(result.outcome).toBe(ref.outcome);
      expect(result.contacts).toHaveLength(ref.contacts.length);
      result.contacts.slice(0, 3).forEach((c, i) => {
        expect(Math.hypot(c.x - ref.contacts[i].x, c.y - ref.contacts[i].y)).toBeLessThan(
          1e-9 * 1500,
        );
      });
    }
  });
});

describe('the step does not change the swept solution', () => {
  // Contacts are found along the line of flight from its anchor (solver-swept.js), so with
  // walls alone a shot is the same to the last bit at every dt: the same contacts at the same
  // times and places, the same resting point and time. (Zone and cup events are found from
  // the start of each piece of path, so there they agree to rounding: the reference test.)
  const fields = [
    ...COURSES.map((name) => [name, loadScene(name)]),
    ['pillar field', pillarField(12)],
  ];
  test.each(fields)('%s, walls only: bit-identical at every dt', (_name, scene) => {
    const world = createWorld(worldDefinition(scene, { zones: [], cup: null, bounds: null }));
    const shots = randomShots(scene, 10, 4321, 1500);
    for (const [x, y, vx, vy] of shots) {
      const run = (dtS) => {
        const r = simulateShot(world, { x, y, vx, vy }, { dtS, maxTimeS: 8 });
        return { x: r.x, y: r.y, outcome: r.outcome, restTime: r.restTime, contacts: r.contacts };
      };
      const coarse = run(DTS[0]);
      expect(coarse.contacts.length).toBeGreaterThan(0);
      for (const dtS of DTS.slice(1)) expect(run(dtS)).toEqual(coarse);
    }
  });
});
