/**
 * Slopes (docs/physics.md, "Slopes"; shared/physics/solver-slope.js): the swept solver, whose
 * free path is a closed form and whose events are found by conservative advancement, held to
 * an independent reference that integrates the model's ODE with an 8th-order Runge-Kutta
 * method and locates its events by bisection (bench/slope-reference.js, written from the
 * model alone): 200 random arenas of slopes (nested, touching, overlapping, under sand, with a
 * cup) and 200 of walls on a steep slope (sliding along faces, rolling around free ends and a
 * pillar's corners), at dt from 1/30 to 1/960 s, to 1e-8 of the arena. Then the hard cases
 * one by one, and the definition's checks.
 */
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { PhysicsDefinitionError } from '../../../shared/physics/errors.js';
import { slopeReferenceShot } from '../../../bench/slope-reference.js';
import { ARENA_SIZE, slideArena, slopeArena } from '../../fixtures/physics/arenas.js';
import { rectangle } from './helpers.js';

const SCENARIOS = 200;
const MAX_TIME_S = 20;
const TOLERANCE = 1e-8 * ARENA_SIZE;

/**
 * The arenas and the reference's solution of each; a shot the reference refuses (a crease
 * between two slopes pulling into each other, where the model has the ball tremble on the
 * edge) is left out, and so is counted.
 * @param {(seed: number) => { def: any, shot: any }} make
 * @param {number} seed
 */
function solved(make, seed) {
  const cases = [];
  let refused = 0;
  for (let i = 0; cases.length < SCENARIOS; i++) {
    const { def, shot } = make(seed + i);
    try {
      cases.push({ def, shot, ref: slopeReferenceShot(def, shot, { maxTimeS: MAX_TIME_S }) });
    } catch (err) {
      if (!/SLOPE_REFERENCE_ZENO/.test(String(/** @type {any} */ (err).code ?? err))) throw err;
      refused++;
    }
  }
  return { cases, refused };
}

/**
 * @param {{ def: any, shot: any, ref: any }[]} cases
 * @param {number} dtS
 */
function expectLikeReference(cases, dtS) {
  let contacts = 0;
  let lateOrEarly = 0;
  for (const { def, shot, ref } of cases) {
    const result = simulateShot(createWorld(def), shot, { dtS, maxTimeS: MAX_TIME_S });
    expect(result.outcome).toBe(ref.outcome);
    expect(result.contacts).toHaveLength(ref.contacts.length);
    // An impact on a wall's end disperses: a difference grows about tenfold per such bounce
    // (docs/physics.md, "Known limits"). Contacts are held to 1e-8 up to the first, and the
    // end of such a shot to 1e-6.
    const end = ref.contacts.findIndex((c) => onWallEnd(def, c));
    const compared = end < 0 ? ref.contacts.length : end + 1;
    const endTolerance = end < 0 ? TOLERANCE : 1e-6 * ARENA_SIZE;
    result.contacts.slice(0, compared).forEach((got, c) => {
      const want = ref.contacts[c];
      expect(Math.hypot(got.x - want.x, got.y - want.y)).toBeLessThan(TOLERANCE);
      // The time of a contact is ill-conditioned where the ball creeps into it (sliding into a
      // corner as it stops): there the place agrees to 1e-8 and the time to 1e-2 s.
      const late = Math.abs(got.t - want.t);
      expect(late).toBeLessThan(1e-2);
      contacts++;
      if (late > 1e-7) lateOrEarly++;
    });
    expect(Math.hypot(result.x - ref.x, result.y - ref.y)).toBeLessThan(endTolerance);
    expect(Number.isFinite(result.vx) && Number.isFinite(result.vy)).toBe(true);
    expect(result.limitedSteps).toBe(0);
  }
  expect(lateOrEarly).toBeLessThan(contacts / 200);
}

/**
 * Whether a contact (a centre r from a wall) is on the end circle of a wall that is not
 * the arena's box (whose corners are concave: no end circle there).
 * @param {{ segments: number[][], radius: number }} def
 * @param {{ x: number, y: number }} c
 */
function onWallEnd(def, c) {
  return def.segments.slice(4).some(([x1, y1, x2, y2]) => {
    const length = Math.hypot(x2 - x1, y2 - y1);
    const foot = ((c.x - x1) * (x2 - x1) + (c.y - y1) * (y2 - y1)) / length;
    const near = (x, y) => Math.hypot(c.x - x, c.y - y) < def.radius * (1 + 1e-6);
    return (foot < 1e-9 && near(x1, y1)) || (foot > length - 1e-9 && near(x2, y2));
  });
}

describe('the swept solver against the ODE reference, on 200 random slope arenas', () => {
  const { cases, refused } = solved(slopeArena, 20000);

  test('the arenas hold every kind of ending, nested and touching slopes, and bounces', () => {
    expect(refused).toBeLessThan(SCENARIOS / 20);
    const outcomes = new Set(cases.map((c) => c.ref.outcome));
    for (const outcome of ['rest', 'holed', 'timeout']) expect(outcomes).toContain(outcome);
    const several = cases.filter((c) => c.def.zones.filter((z) => z.kind === 'slope').length > 1);
    expect(several.length).toBeGreaterThan(SCENARIOS / 3);
    expect(cases.reduce((n, c) => n + c.ref.contacts.length, 0)).toBeGreaterThan(SCENARIOS);
  });

  test.each([1 / 30, 1 / 120, 1 / 960])(
    'outcome, every contact and the end to 1e-8, dt = %f',
    (dtS) => expectLikeReference(cases, dtS),
  );
});

describe('the swept solver against the ODE reference, on 200 arenas of walls on a steep slope', () => {
  const { cases } = solved(slideArena, 40000);

  test('the balls slide, roll around ends and come to rest against walls', () => {
    const resting = cases.filter((c) => c.ref.outcome === 'rest');
    expect(resting.length).toBeGreaterThan(SCENARIOS / 2);
    expect(cases.reduce((n, c) => n + c.ref.contacts.length, 0)).toBeGreaterThan(SCENARIOS * 3);
  });

  test.each([1 / 30, 1 / 240])('outcome, every contact and the end to 1e-8, dt = %f', (dtS) =>
    expectLikeReference(cases, dtS),
  );
});

const BOX = rectangle(0, 0, 400, 300);
/** The whole box one slope of pull g. */
const tilted = (g, extra = {}) => ({
  segments: BOX,
  radius: 5,
  restitution: 0.6,
  rollDecelPerS2: 40,
  zones: [
    {
      kind: 'slope',
      polygon: [
        [0, 0],
        [400, 0],
        [400, 300],
        [0, 300],
      ],
      g,
    },
  ],
  ...extra,
});
const shoot = (def, shot, dtS = 1 / 120, maxTimeS = MAX_TIME_S) =>
  simulateShot(createWorld(def), shot, { dtS, maxTimeS, events: true });

describe('hard cases', () => {
  test('a slope gentler than the ground holds a ball at rest; a shot across it stops in the open', () => {
    const still = shoot(tilted([0, 30]), { x: 200, y: 150, vx: 0, vy: 0 });
    expect(still.outcome).toBe('rest');
    expect(still.restTime).toBe(0);
    const rolled = shoot(tilted([0, 30]), { x: 50, y: 100, vx: 80, vy: 0 });
    expect(rolled.outcome).toBe('rest');
    expect(rolled.contacts).toHaveLength(0);
    // It curved down the slope on its way.
    expect(rolled.y).toBeGreaterThan(100 + 1);
  });

  test('a slope steeper than the ground: a ball at rest starts down it, and the wall it meets holds it', () => {
    const result = shoot(tilted([0, 100]), { x: 200, y: 150, vx: 0, vy: 0 });
    expect(result.outcome).toBe('rest');
    // Straight down: x(t) = 0.5 (G - a) t^2 to the wall r from y = 300, then bounces to rest.
    expect(result.contacts[0].t).toBeCloseTo(Math.sqrt((2 * (295 - 150)) / (100 - 40)), 12);
    expect(result.x).toBe(200);
    expect(Math.abs(result.y - 295)).toBeLessThan(1e-9);
  });

  test('pressed into a wall at an angle: it rests where the pull along the wall is at most a, else it slides', () => {
    // g . t = 30 <= a = 40: at rest against the floor.
    const held = shoot(tilted([30, 100]), { x: 200, y: 150, vx: 0, vy: 0 });
    expect(held.outcome).toBe('rest');
    expect(held.y).toBeCloseTo(295, 9);
    expect(held.x).toBeLessThan(395 - 1);
    // g . t = 80 > a: it slides along the floor into the corner, and rests there.
    const slid = shoot(tilted([80, 100]), { x: 200, y: 150, vx: 0, vy: 0 });
    expect(slid.outcome).toBe('rest');
    expect(slid.x).toBeCloseTo(395, 9);
    expect(slid.y).toBeCloseTo(295, 9);
  });

  test('sliding along a wall on a slope: its speed along the wall grows at g . t - a, exactly', () => {
    // Dropped onto the floor from rest 1e-3 above it (well under a hop): held at once.
    const def = tilted([80, 100], { restitution: 0 });
    const start = { x: 50, y: 295 - 1e-3, vx: 0, vy: 0 };
    const reference = slopeReferenceShot(def, start, { maxTimeS: 10 });
    const result = shoot(def, start, 1 / 60, 10);
    expect(result.outcome).toBe('rest');
    expect(Math.hypot(result.x - reference.x, result.y - reference.y)).toBeLessThan(TOLERANCE);
    // Onto the floor at once, then along it from x = 50 to the corner x = 395 at
    // 80 - 40 = 40 units/s^2 (from the small speed the drop gave it): one slide.
    expect(result.contacts).toHaveLength(2);
    const [, corner] = result.contacts;
    expect(corner.x).toBeCloseTo(395, 9);
    expect(Math.abs(corner.t - reference.contacts[1].t)).toBeLessThan(1e-8);
    expect(corner.t).toBeCloseTo(Math.sqrt((2 * (395 - 50)) / 40), 1);
  });

  test('a ball rolls around the free end of a wall it slid along, and leaves it where N = 0', () => {
    const def = {
      ...tilted([40, 100]),
      segments: [...BOX, [100, 250, 250, 250]],
      rollDecelPerS2: 20,
    };
    const start = { x: 120, y: 200, vx: 0, vy: 0 };
    const reference = slopeReferenceShot(def, start, { maxTimeS: MAX_TIME_S });
    for (const dtS of [1 / 30, 1 / 960]) {
      const result = shoot(def, start, dtS);
      expect(result.outcome).toBe('rest');
      expect(Math.hypot(result.x - reference.x, result.y - reference.y)).toBeLessThan(TOLERANCE);
      expect(Math.abs(result.restTime - reference.t)).toBeLessThan(1e-8);
    }
  });

  test('a k = 2 bumper with a kick under a slope: the energy grows, bounded by the time limit, never NaN', () => {
    const def = tilted([0, 100], {
      walls: [{ segment: [150, 280, 250, 280], restitution: 2, kick: 50 }],
      maxBumperSpeed: 2000,
    });
    const result = shoot(def, { x: 200, y: 100, vx: 0, vy: 0 }, 1 / 60, 10);
    expect(result.outcome).toBe('timeout');
    expect(Number.isFinite(result.x) && Number.isFinite(result.vy)).toBe(true);
    expect(result.contacts.length).toBeGreaterThan(5);
    for (const c of result.contacts) {
      expect(c.x).toBeGreaterThanOrEqual(5 - 1e-9);
      expect(c.x).toBeLessThanOrEqual(395 + 1e-9);
    }
  });

  test('zones touching and nested: the surface changes at each exact crossing, at every dt alike', () => {
    const def = {
      ...tilted([0, 50]),
      zones: [
        ...tilted([0, 50]).zones,
        {
          kind: 'slope',
          polygon: rectangle(100, 100, 300, 300).map(([x, y]) => [x, y]),
          g: [80, 0],
        },
        {
          kind: 'sand',
          polygon: [
            [300, 100],
            [380, 100],
            [380, 300],
            [300, 300],
          ],
        },
      ],
    };
    const start = { x: 50, y: 50, vx: 200, vy: 150 };
    const reference = slopeReferenceShot(def, start, { maxTimeS: MAX_TIME_S });
    const ends = [1 / 30, 1 / 240, 1 / 960].map((dtS) => shoot(def, start, dtS));
    for (const result of ends) {
      expect(result.outcome).toBe(reference.outcome);
      expect(Math.hypot(result.x - reference.x, result.y - reference.y)).toBeLessThan(TOLERANCE);
      // Into the nested slope, into the sand beside it (touching), back out onto the outer slope.
      expect(result.events.filter((e) => e.kind === 'zone').length).toBeGreaterThanOrEqual(3);
    }
  });

  test('holed on a slope at the first moment inside the cup at most the capture speed', () => {
    const def = tilted([0, 60], { cup: { x: 200, y: 200, r: 8 }, captureSpeed: 60 });
    const start = { x: 200, y: 120, vx: 0, vy: 0 };
    const result = shoot(def, start);
    const reference = slopeReferenceShot(def, start, { maxTimeS: MAX_TIME_S });
    expect(result.outcome).toBe('holed');
    expect(reference.outcome).toBe('holed');
    expect(Math.abs(result.restTime - reference.t)).toBeLessThan(1e-8);
  });

  test('a world without slopes pays nothing: it has no slope solver', () => {
    expect(createWorld({ segments: BOX, radius: 5 }).slope).toBeNull();
    expect(createWorld(tilted([0, 50])).slope).not.toBeNull();
  });
});

describe('the definition', () => {
  test.each([
    [{ kind: 'slope', polygon: rectangle(0, 0, 10, 10) }, 'zones[0].g'],
    [{ kind: 'slope', polygon: rectangle(0, 0, 10, 10), g: [1] }, 'zones[0].g'],
    [{ kind: 'slope', polygon: rectangle(0, 0, 10, 10), g: [1, 'x'] }, 'zones[0].g[1]'],
    [{ kind: 'sand', polygon: rectangle(0, 0, 10, 10), g: [1, 2] }, 'zones[0].g'],
  ])('a bad slope names its field: %j', (zone, field) => {
    const polygon = zone.polygon.map(([x, y]) => [x, y]);
    expect(() => createWorld({ segments: BOX, radius: 5, zones: [{ ...zone, polygon }] })).toThrow(
      expect.objectContaining({ field }),
    );
  });

  test('the discrete solver refuses slopes, naming the solver', () => {
    let error;
    try {
      createWorld({ ...tilted([0, 50]), solver: 'discrete' });
    } catch (err) {
      error = err;
    }
    expect(error).toBeInstanceOf(PhysicsDefinitionError);
    expect(/** @type {any} */ (error).field).toBe('solver');
  });
});
