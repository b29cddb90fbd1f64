/**
 * Bumpers (shared/physics/bumpers.js, docs/physics.md "Bumpers"): walls with a restitution of
 * their own in [0, 2] and a kick. The swept solver against the independent reference
 * (bench/physics-reference.js, written from the model: v' = v - (1 + k)(v . n) n + u n) on
 * 200 random arenas at every dt to 1e-9 of their size; the law itself on one contact; a
 * bouncing slot that gains energy stays finite and bounded; plain walls given as `walls` are
 * the walls they always were, bit for bit; bad values name their field.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { PhysicsDefinitionError } from '../../../shared/physics/errors.js';
import { DTS, rectangle } from './helpers.js';
import { bumperArena } from '../../fixtures/physics/arenas.js';
import { arenaSuite } from './arena-suite.js';

const SCENARIOS = 200;

describe('the swept solver against the reference, on 200 random bumper arenas', () => {
  // Contacts are compared one by one up to the first on a wall's end (arenas.js), 12 at most.
  const suite = arenaSuite(bumperArena, { seed: 1000, count: SCENARIOS, maxTimeS: 2, cap: 12 });
  const { cases, references } = suite;

  test('the arenas bounce off bumpers, giving energy and kicks; most are compared to their end', () => {
    const contacts = references.reduce((sum, r) => sum + r.contacts.length, 0);
    expect(contacts).toBeGreaterThan(SCENARIOS * 3);
    const giving = cases.filter(({ def }) => def.walls.some((w) => w.restitution > 1));
    expect(giving.length).toBeGreaterThan(SCENARIOS / 2);
    expect(suite.whole().length).toBeGreaterThan(SCENARIOS / 2);
  });

  test.each(DTS)('the same contacts, outcome and end to 1e-9 of the arena, dt = %f', (dtS) => {
    suite.expectLikeReference(dtS);
  });
});

describe('the law at one contact', () => {
  const wall = (restitution, kick) => ({
    segments: [],
    walls: [{ segment: [100, -100, 100, 100], restitution, kick }],
    radius: 5,
    restitution: 0.8,
    rollDecelPerS2: 0,
  });
  // At 45° into the wall x = 100 (n = (-1, 0) towards the ball): v . n = -200.
  const shot = { x: 0, y: 0, vx: 200, vy: 200 };

  test.each([
    [0.8, 0, -160],
    [2, 0, -400],
    [0, 0, 0],
    [1, 50, -250],
    [2, 100, -500],
  ])('k = %f, u = %f: vx after is %f, vy kept', (k, u, vx) => {
    const result = simulateShot(createWorld(wall(k, u)), shot, { dtS: 1 / 120, maxTimeS: 2 });
    expect(result.contacts).toHaveLength(1);
    expect(result.vx).toBeCloseTo(vx, 9);
    expect(result.vy).toBeCloseTo(200, 9);
  });

  test("a bumper's end bounces like the bumper; a shared end takes the larger k and kick", () => {
    // Head on into the end circle of the bar y = 0 from x = 100: n = (-1, 0).
    const bar = {
      segments: [[100, 0, 100, 80]], // a plain wall (k = 0.8) meeting the bar's end
      walls: [{ segment: [100, 0, 200, 0], restitution: 2, kick: 50 }],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: 0,
    };
    const world = createWorld(bar);
    const { segCount } = world.walls;
    const shared = world.walls.segVert[2]; // the bar's first end, the plain wall's too
    expect(world.walls.segVert[0]).toBe(shared);
    expect([world.bumpers?.k[segCount + shared], world.bumpers?.u[segCount + shared]]).toEqual([
      2, 50,
    ]);
    // Alone (without the plain wall), the bar's end is met head on along y = 0.
    const head = simulateShot(
      createWorld({ ...bar, segments: [] }),
      { x: 0, y: 0, vx: 200, vy: 0 },
      { dtS: 1 / 120, maxTimeS: 2 },
    );
    expect(head.contacts).toHaveLength(1);
    expect(head.contacts[0].x).toBeCloseTo(95, 9);
    expect(head.vx).toBeCloseTo(-450, 9); // v' = v - 3 (v . n) n + 50 n
    expect(head.vy).toBeCloseTo(0, 9);
  });

  test("the discrete solver (the seed's) takes the same restitution and kick", () => {
    const def = { ...wall(2, 100), solver: 'discrete' };
    const result = simulateShot(createWorld(def), shot, { dtS: 1 / 960, maxTimeS: 2 });
    expect(result.vx).toBeCloseTo(-500, 6);
    expect(result.vy).toBeCloseTo(200, 6);
  });
});

test('a slot of k = 2 bumpers with a kick gains speed up to the cap, never NaN, until the time limit', () => {
  const walls = [
    { segment: [0, -50, 0, 50], restitution: 2, kick: 200 },
    { segment: [12, -50, 12, 50], restitution: 2, kick: 200 },
  ];
  for (const solver of ['swept', 'discrete']) {
    const world = createWorld({
      segments: [],
      walls,
      radius: 5,
      rollDecelPerS2: 10,
      maxBumperSpeed: 5000,
      bounds: { minX: -100, minY: -100, maxX: 100, maxY: 100 },
      solver,
    });
    const result = simulateShot(
      world,
      { x: 6, y: 0, vx: 30, vy: 0.001 },
      { dtS: 1 / 120, maxTimeS: 3 },
    );
    expect(Number.isFinite(result.x) && Number.isFinite(result.y)).toBe(true);
    expect(Number.isFinite(result.vx) && Number.isFinite(result.vy)).toBe(true);
    expect(Math.hypot(result.vx, result.vy)).toBeLessThanOrEqual(5000 * (1 + 1e-12));
    expect(['timeout', 'out']).toContain(result.outcome);
    expect(result.x).toBeGreaterThanOrEqual(-100);
  }
});

test('walls given as `walls` with the world restitution and no kick are plain walls, bit for bit', () => {
  const box = rectangle(0, 0, 300, 200);
  const plain = createWorld({ segments: box, radius: 4, restitution: 0.7, rollDecelPerS2: 30 });
  const same = createWorld({
    segments: box.slice(0, 2),
    walls: box.slice(2).map((segment) => ({ segment, restitution: 0.7, kick: 0 })),
    radius: 4,
    restitution: 0.7,
    rollDecelPerS2: 30,
  });
  expect(same.bumpers).toBeNull();
  const shot = { x: 150, y: 100, vx: 420, vy: -310 };
  const a = simulateShot(plain, shot, { dtS: 1 / 120, maxTimeS: 20 });
  const b = simulateShot(same, shot, { dtS: 1 / 120, maxTimeS: 20 });
  expect(b.hash).toBe(a.hash);
  expect(b.contacts).toEqual(a.contacts);
});

test('bad wall values are refused, naming the field', () => {
  const base = { segments: [], radius: 5 };
  const error = (walls) => {
    try {
      createWorld({ ...base, walls });
    } catch (err) {
      expect(err).toBeInstanceOf(PhysicsDefinitionError);
      return /** @type {Error} */ (err).message;
    }
    throw new Error('accepted');
  };
  expect(error([{ segment: [0, 0, 1, 1], restitution: 2.5 }])).toMatch(
    /walls\[0\]\.restitution.*at most 2/,
  );
  expect(error([{ segment: [0, 0, 1, 1], kick: -1 }])).toMatch(/walls\[0\]\.kick.*at least 0/);
  expect(error([{ segment: [0, 0, 1] }])).toMatch(/walls\[0\]\.segment/);
  expect(error([{ segment: [0, 0, 1, 1], bounce: 1 }])).toMatch(/walls\[0\]\.bounce/);
  expect(error({})).toMatch(/walls/);
});
