/**
 * Teleporters (shared/physics/teleports.js, docs/physics.md "Teleporters"): the centre that
 * enters an entry circle moves at that exact time to the exit, with the same velocity. The
 * swept solver against the independent reference (bench/physics-reference.js, written from
 * the model) on 200 random arenas at every dt to 1e-9 of their size; the exact time and place
 * on one straight path; teleporting next to a corner; the discrete solver; the exits the
 * definition refuses, naming both elements.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { PhysicsDefinitionError } from '../../../shared/physics/errors.js';
import { DTS, rectangle } from './helpers.js';
import { teleportArena } from '../../fixtures/physics/arenas.js';
import { arenaSuite } from './arena-suite.js';

const SCENARIOS = 200;

describe('the swept solver against the reference, on 200 random teleporter arenas', () => {
  // Contacts are compared one by one up to the first on a wall's end (arenas.js).
  const suite = arenaSuite(teleportArena, { seed: 5000, count: SCENARIOS, maxTimeS: 6 });
  const { references } = suite;

  test('the arenas teleport, most shots more than once', () => {
    const jumps = references.map((r) => r.teleports.length);
    expect(jumps.filter((n) => n > 0).length).toBeGreaterThan(SCENARIOS / 2);
    expect(jumps.filter((n) => n > 1).length).toBeGreaterThan(SCENARIOS / 10);
    expect(suite.whole().length).toBeGreaterThan(SCENARIOS / 2);
  });

  test.each(DTS)('the same contacts, outcome and end to 1e-9 of the arena, dt = %f', (dtS) => {
    suite.expectLikeReference(dtS);
  });
});

describe('one teleporter on a straight path', () => {
  // No deceleration: at 100 units/s the centre enters the circle (200, 0, 20) after 180
  // units, at t = 1.8 s, and goes on from (0, 100) along +x.
  const def = {
    segments: [],
    radius: 5,
    rollDecelPerS2: 0,
    teleports: [{ entry: { x: 200, y: 0, r: 20 }, exit: { x: 0, y: 100 } }],
  };

  test.each(DTS)('enters at the exact time and goes on from the exit, dt = %f', (dtS) => {
    const result = simulateShot(
      createWorld(def),
      { x: 0, y: 0, vx: 100, vy: 0 },
      {
        dtS,
        maxTimeS: 3,
      },
    );
    // 3 s in all: 1.8 s to the entry, 1.2 s from the exit: x = 120, y = 100.
    expect(result.x).toBeCloseTo(120, 9);
    expect(result.y).toBeCloseTo(100, 9);
    expect([result.vx, result.vy]).toEqual([100, 0]);
  });

  test('a path that only grazes the circle, or stops short of it, does not teleport', () => {
    const world = createWorld(def);
    const graze = simulateShot(
      world,
      { x: 0, y: 20, vx: 100, vy: 0 },
      { dtS: 1 / 120, maxTimeS: 3 },
    );
    expect(graze.y).toBe(20);
    const slow = createWorld({ ...def, rollDecelPerS2: 100 });
    // Stops after 50 units (v² / 2a), long before the circle.
    const short = simulateShot(slow, { x: 0, y: 0, vx: 100, vy: 0 }, { dtS: 1 / 120, maxTimeS: 3 });
    expect([short.outcome, short.x, short.y]).toEqual(['rest', 50, 0]);
  });

  test('the discrete solver (the seed’s) teleports a centre it finds inside at a step’s end', () => {
    const world = createWorld({ ...def, solver: 'discrete' });
    const result = simulateShot(
      world,
      { x: 0, y: 0, vx: 100, vy: 0 },
      { dtS: 1 / 960, maxTimeS: 3 },
    );
    expect(result.y).toBe(100);
    expect(result.x).toBeCloseTo(120, 0); // within the step it was found inside
  });
});

test('teleporting next to a corner: the ball arrives clear of the walls and bounces there', () => {
  const world = createWorld({
    segments: rectangle(0, 0, 300, 200),
    radius: 5,
    restitution: 0.8,
    rollDecelPerS2: 20,
    // The exit just over a ball's radius from both walls of the top-left corner.
    teleports: [{ entry: { x: 200, y: 100, r: 20 }, exit: { x: 5.5, y: 5.5 } }],
  });
  for (const dtS of DTS) {
    const result = simulateShot(world, { x: 100, y: 100, vx: 300, vy: 0 }, { dtS, maxTimeS: 40 });
    // It came out moving +x, away from the corner, and ends somewhere in the box, at rest.
    expect(result.outcome).toBe('rest');
    expect(result.x).toBeGreaterThanOrEqual(5 - 1e-9);
    expect(result.y).toBeGreaterThanOrEqual(5 - 1e-9);
    expect(Number.isFinite(result.x + result.y)).toBe(true);
  }
  // Into the corner itself: the same exit, shot so that the ball leaves the exit at (-1, -1).
  const into = simulateShot(
    world,
    { x: 250, y: 150, vx: -300, vy: -300 },
    { dtS: 1 / 120, maxTimeS: 40 },
  );
  expect(into.outcome).toBe('rest');
  expect(into.x).toBeGreaterThanOrEqual(5 - 1e-9);
  expect(into.y).toBeGreaterThanOrEqual(5 - 1e-9);
  expect(into.contacts.length).toBeGreaterThan(0);
});

test('an exit the ball could not arrive at is refused, naming both elements', () => {
  const base = { segments: [[0, 0, 100, 0]], radius: 5 };
  const refused = (teleports, zones) => {
    try {
      createWorld({ ...base, teleports, zones });
    } catch (err) {
      expect(err).toBeInstanceOf(PhysicsDefinitionError);
      return /** @type {Error} */ (err).message;
    }
    throw new Error('accepted');
  };
  const entry = { x: 50, y: 50, r: 10 };
  expect(refused([{ entry, exit: { x: 52, y: 48 } }])).toMatch(
    /teleports\[0\]\.exit.*inside the entry circle of teleports\[0\]/,
  );
  expect(
    refused([
      { entry, exit: { x: 50, y: 90 } },
      { entry: { x: 50, y: 90, r: 5 }, exit: { x: 80, y: 80 } },
    ]),
  ).toMatch(/teleports\[0\]\.exit.*inside the entry circle of teleports\[1\]/);
  expect(refused([{ entry, exit: { x: 50, y: 3 } }])).toMatch(
    /teleports\[0\]\.exit.*closer than the ball's radius 5 to the wall \[0, 0, 100, 0\]/,
  );
  const pond = {
    kind: 'water',
    polygon: [
      [70, 70],
      [90, 70],
      [90, 90],
      [70, 90],
    ],
  };
  expect(refused([{ entry, exit: { x: 80, y: 80 } }], [pond])).toMatch(
    /teleports\[0\]\.exit.*in the water of zones\[0\]/,
  );
  expect(refused([{ entry: { x: 1, y: 1, r: 0 }, exit: { x: 50, y: 80 } }])).toMatch(
    /teleports\[0\]\.entry\.r/,
  );
  expect(refused([{ entry }])).toMatch(/teleports\[0\]\.exit/);
});
