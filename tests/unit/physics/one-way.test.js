/**
 * One-way walls (shared/physics/one-way.js, docs/physics.md "One-way walls"): a segment from
 * (x1, y1) to (x2, y2) lets the ball through along n = (y1 - y2, x2 - x1) / L and stops it,
 * like any wall, only from the side n points to. The swept solver against the independent
 * reference on 200 random arenas at every dt to 1e-9; the way through and the way back; a
 * grazing crossing; a ball that passed and comes back; the discrete solver; bad values.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { PhysicsDefinitionError } from '../../../shared/physics/errors.js';
import { DTS } from './helpers.js';
import { oneWayArena } from '../../fixtures/physics/arenas.js';
import { arenaSuite } from './arena-suite.js';

const SCENARIOS = 200;

describe('the swept solver against the reference, on 200 random one-way arenas', () => {
  // Contacts are compared one by one up to the first on a wall's end (arenas.js), 20 at most.
  const suite = arenaSuite(oneWayArena, { seed: 9000, count: SCENARIOS, maxTimeS: 4, cap: 20 });
  const { cases, references } = suite;

  test('the arenas cross one-way walls and bounce off them; most are compared to their end', () => {
    const crossing = cases.filter(({ shot }, i) => {
      const ref = references[i];
      return Math.sign(ref.y - 155) !== Math.sign(shot.y - 155) || ref.contacts.length > 4;
    });
    expect(crossing.length).toBeGreaterThan(SCENARIOS / 4);
    expect(suite.whole().length).toBeGreaterThan(SCENARIOS / 2);
  });

  test.each(DTS)('the same contacts, outcome and end to 1e-9 of the arena, dt = %f', (dtS) => {
    suite.expectLikeReference(dtS);
  });
});

describe('one one-way wall', () => {
  // Drawn left to right at y = 50: its way through is n = (0, 1), down the page.
  const wall = { segment: [0, 50, 100, 50], oneWay: true };
  const def = (extra = {}) => ({
    segments: [],
    walls: [{ ...wall, ...extra }],
    radius: 5,
    restitution: 0.8,
    rollDecelPerS2: 0,
  });
  const run = (d, shot, solver = 'swept', dtS = 1 / 120) =>
    simulateShot(createWorld({ ...d, solver }), shot, { dtS, maxTimeS: 1 });

  test.each(DTS)('passes along its way, bounces coming back, dt = %f', (dtS) => {
    const through = run(def(), { x: 50, y: 0, vx: 0, vy: 100 }, 'swept', dtS);
    expect(through.contacts).toHaveLength(0);
    expect(through.y).toBeCloseTo(100, 9);
    // From below, moving up: stopped at y = 55 (the face, r below the line), k = 0.8.
    const back = run(def(), { x: 50, y: 100, vx: 0, vy: -100 }, 'swept', dtS);
    expect(back.contacts).toHaveLength(1);
    expect(back.contacts[0].y).toBeCloseTo(55, 9);
    expect(back.contacts[0].t).toBeCloseTo(0.45, 9);
    expect(back.vy).toBeCloseTo(80, 9);
    // With its own restitution and kick: v' = v - (1 + k)(v . n) n + u n.
    const kicked = run(def({ restitution: 1.5, kick: 20 }), { x: 50, y: 100, vx: 0, vy: -100 });
    expect(kicked.vy).toBeCloseTo(170, 9);
  });

  test('its ends stop the ball only on the side its way points to', () => {
    // Past the right end, just below the line, moving left and a little up (against n): the
    // end circle's lower half is met.
    const below = run(def(), { x: 200, y: 53, vx: -100, vy: -2 });
    expect(below.contacts).toHaveLength(1);
    expect(below.contacts[0].x).toBeGreaterThan(100);
    // Just above the line (the way-through side), the same: the upper half is ignored.
    const above = run(def(), { x: 200, y: 49, vx: -100, vy: -2 });
    expect(above.contacts).toHaveLength(0);
    // Moving along the wall (v . n = 0) is never stopped, not even by an end.
    const along = run(def(), { x: 200, y: 52, vx: -100, vy: 0 });
    expect(along.contacts).toHaveLength(0);
  });

  test('crossed at a grazing angle: through one way, a glancing bounce the other', () => {
    const through = run(def(), { x: 0, y: 40, vx: 100, vy: 1 });
    expect(through.contacts).toHaveLength(0);
    expect(through.y).toBeCloseTo(41, 9);
    const glance = run(def(), { x: 0, y: 56, vx: 100, vy: -1.5 });
    expect(glance.contacts).toHaveLength(1);
    expect(glance.vy).toBeCloseTo(1.2, 9);
    expect(glance.vx).toBe(100);
  });

  test('a ball that passed and comes back is stopped by its near side', () => {
    // Through the one-way wall at y = 50, off the wall at y = 120, back up: stopped at 55.
    const world = createWorld({ ...def(), segments: [[-100, 120, 200, 120]], restitution: 1 });
    const result = simulateShot(
      world,
      { x: 50, y: 0, vx: 0, vy: 100 },
      { dtS: 1 / 120, maxTimeS: 3 },
    );
    const ys = result.contacts.map((c) => Math.round(c.y));
    expect(ys.slice(0, 4)).toEqual([115, 55, 115, 55]);
    expect(Math.min(result.y, ...result.contacts.map((c) => c.y))).toBeGreaterThan(54.999);
  });

  test("the discrete solver (the seed's) lets it through one way and bounces it the other", () => {
    const through = run(def(), { x: 50, y: 0, vx: 0, vy: 100 }, 'discrete', 1 / 960);
    expect(through.contacts).toHaveLength(0);
    expect(through.y).toBeCloseTo(100, 6);
    const back = run(def(), { x: 50, y: 100, vx: 0, vy: -100 }, 'discrete', 1 / 960);
    expect(back.contacts).toHaveLength(1);
    expect(back.vy).toBeCloseTo(80, 6);
  });

  test('bad values are refused, naming the field', () => {
    const refused = (walls) => {
      try {
        createWorld({ segments: [], radius: 5, walls });
      } catch (err) {
        expect(err).toBeInstanceOf(PhysicsDefinitionError);
        return /** @type {Error} */ (err).message;
      }
      throw new Error('accepted');
    };
    expect(refused([{ segment: [0, 0, 1, 1], oneWay: 'yes' }])).toMatch(
      /walls\[0\]\.oneWay.*true or false/,
    );
    expect(refused([{ segment: [3, 3, 3, 3], oneWay: true }])).toMatch(
      /walls\[0\]\.segment.*must have a length/,
    );
  });
});
