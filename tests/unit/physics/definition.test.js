/**
 * The boundary: createWorld and simulateShot check every field and name the bad one.
 */
import {
  createWorld,
  DEFAULTS,
  PhysicsDefinitionError,
  simulateShot,
} from '../../../shared/physics/index.js';

const base = { segments: [[0, 0, 100, 0]], radius: 5 };
const triangleZone = {
  kind: 'sand',
  polygon: [
    [0, 0],
    [10, 0],
    [10, 10],
  ],
};

/** The field named by the PhysicsDefinitionError that fn throws. */
function fieldOf(fn) {
  try {
    fn();
  } catch (err) {
    expect(err).toBeInstanceOf(PhysicsDefinitionError);
    expect(err.code).toBe('PHYSICS_BAD_DEFINITION');
    expect(err.message.startsWith(`${err.field}: `)).toBe(true);
    return err.field;
  }
  throw new Error('did not throw');
}

describe('createWorld', () => {
  test('applies the documented defaults', () => {
    const world = createWorld(base);
    expect(world).toMatchObject({
      solver: 'swept',
      restitution: DEFAULTS.restitution,
      rollDecelPerS2: 0,
      captureSpeed: 0,
      sandDecelMultiplier: 4,
      cup: null,
      bounds: null,
      segmentCount: 1,
    });
    expect(Array.from(world.segments)).toEqual([0, 0, 100, 0]);
  });

  test.each([
    [{ radius: 5 }, 'segments'],
    [{ segments: [] }, 'radius'],
    [{ ...base, radius: 0 }, 'radius'],
    [{ ...base, radius: -5 }, 'radius'],
    [{ ...base, radius: NaN }, 'radius'],
    [{ ...base, radius: '5' }, 'radius'],
    [{ ...base, restitution: 1.5 }, 'restitution'],
    [{ ...base, restitution: -0.1 }, 'restitution'],
    [{ ...base, rollDecelPerS2: -1 }, 'rollDecelPerS2'],
    [{ ...base, rollDecelPerS2: Infinity }, 'rollDecelPerS2'],
    [{ ...base, captureSpeed: -1 }, 'captureSpeed'],
    [{ ...base, sandDecelMultiplier: NaN }, 'sandDecelMultiplier'],
    [{ ...base, segments: {} }, 'segments'],
    [{ ...base, segments: [[0, 0, 1]] }, 'segments[0]'],
    [
      {
        ...base,
        segments: [
          [0, 0, 1, 1],
          [0, 0, NaN, 1],
        ],
      },
      'segments[1][2]',
    ],
    [{ ...base, segments: [[0, 0, 1, '1']] }, 'segments[0][3]'],
    [{ ...base, cup: { x: 0, y: 0, r: 0 } }, 'cup.r'],
    [{ ...base, cup: { x: 0, r: 8 } }, 'cup.y'],
    [{ ...base, cup: 5 }, 'cup'],
    [{ ...base, bounds: { minX: 0, minY: 0, maxX: 0, maxY: 10 } }, 'bounds.maxX'],
    [{ ...base, bounds: { minX: 0, minY: 0, maxX: 10 } }, 'bounds.maxY'],
    [{ ...base, zones: [{ kind: 'lava', polygon: [] }] }, 'zones[0].kind'],
    [
      {
        ...base,
        zones: [
          {
            kind: 'sand',
            polygon: [
              [0, 0],
              [1, 0],
            ],
          },
        ],
      },
      'zones[0].polygon',
    ],
    [
      {
        ...base,
        zones: [
          {
            kind: 'sand',
            polygon: [
              [0, 0],
              [1, 0],
              [1, Infinity],
            ],
          },
        ],
      },
      'zones[0].polygon[2][1]',
    ],
    [{ ...base, zones: [{ ...triangleZone, decelMultiplier: -1 }] }, 'zones[0].decelMultiplier'],
    [
      { ...base, zones: [triangleZone, { ...triangleZone, decelMultiplier: NaN }] },
      'zones[1].decelMultiplier',
    ],
    [{ ...base, zones: [{ ...triangleZone, decelMultiplier: '2' }] }, 'zones[0].decelMultiplier'],
    [
      { ...base, zones: [{ ...triangleZone, kind: 'water', decelMultiplier: Infinity }] },
      'zones[0].decelMultiplier',
    ],
    [{ ...base, solver: 'euler' }, 'solver'],
    // Magnitudes whose squares overflow (a wall at 1e154 would vanish): within +-1e15 only.
    [{ ...base, segments: [[-1e154, -100, 1e154, -100]] }, 'segments[0][0]'],
    [{ ...base, segments: [[0, 0, 100, 1.0000001e15]] }, 'segments[0][3]'],
    [{ ...base, radius: 2e15 }, 'radius'],
    [{ ...base, cup: { x: 0, y: -1e16, r: 8 } }, 'cup.y'],
    [{ ...base, rollDecelPerS2: 1e300 }, 'rollDecelPerS2'],
    [
      {
        ...base,
        zones: [
          {
            ...triangleZone,
            polygon: [
              [0, 0],
              [1e20, 0],
              [0, 1],
            ],
          },
        ],
      },
      'zones[0].polygon[1][0]',
    ],
  ])('rejects %j naming %s', (definition, field) => {
    expect(fieldOf(() => createWorld(definition))).toBe(field);
  });

  test('counts the items of a wrong-sized pair or segment in words', () => {
    expect(() => createWorld({ ...base, segments: [[0]] })).toThrow(
      'segments[0]: must be [x1, y1, x2, y2] (got 1 item)',
    );
    expect(() => createWorld({ ...base, segments: [[0, 0, 1]] })).toThrow('(got 3 items)');
  });

  test('accepts magnitudes up to 1e15 and still collides there', () => {
    const world = createWorld({ segments: [[-1e15, -100, 1e15, -100]], radius: 5 });
    const result = simulateShot(world, { x: 0, y: 0, vx: 0, vy: -300 }, { dtS: 0.01, maxTimeS: 1 });
    expect(result.contacts).toHaveLength(1);
    expect(result.y).toBeGreaterThan(-95 - 1e-3);
    expect(
      fieldOf(() =>
        simulateShot(world, { x: 0, y: 0, vx: 3e15, vy: 0 }, { dtS: 0.01, maxTimeS: 1 }),
      ),
    ).toBe('shot.vx');
  });

  test('drops zero-length and duplicate segments, keeping input order', () => {
    const world = createWorld({
      ...base,
      segments: [
        [0, 0, 10, 0],
        [5, 5, 5, 5],
        [10, 0, 0, 0],
        [10, 0, 10, 10],
        [0, 0, 10, 0],
      ],
    });
    expect(world.segmentCount).toBe(2);
    expect(Array.from(world.segments)).toEqual([0, 0, 10, 0, 10, 0, 10, 10]);
    expect(world.droppedSegments).toEqual({ zeroLength: 1, duplicate: 2 });
  });

  test('keeps an explicit solver and zone definitions', () => {
    const world = createWorld({
      ...base,
      solver: 'discrete',
      zones: [
        {
          kind: 'water',
          polygon: [
            [0, 0],
            [10, 0],
            [10, 10],
            [0, 0],
          ],
        },
      ],
    });
    expect(world.solver).toBe('discrete');
    expect(Array.from(world.zones[0].polygon)).toEqual([0, 0, 10, 0, 10, 10]);
  });
});

describe('simulateShot', () => {
  const world = createWorld(base);
  const shot = { x: 10, y: 20, vx: 1, vy: 2 };
  const options = { dtS: 1 / 60, maxTimeS: 1 };

  test.each([
    [{ ...shot, vx: NaN }, options, 'shot.vx'],
    [{ ...shot, y: undefined }, options, 'shot.y'],
    [{ ...shot, vx: 1e200, vy: 1e200 }, options, 'shot.vx'],
    [shot, { ...options, dtS: 0 }, 'options.dtS'],
    [shot, { ...options, dtS: -1 }, 'options.dtS'],
    [shot, { ...options, maxTimeS: -1 }, 'options.maxTimeS'],
    [shot, { dtS: 1e-9, maxTimeS: 3600 }, 'options.maxTimeS'],
    [shot, { ...options, record: 'yes' }, 'options.record'],
  ])('rejects %j with %j naming %s', (badShot, badOptions, field) => {
    expect(fieldOf(() => simulateShot(world, badShot, badOptions))).toBe(field);
  });

  test('rejects something that is not a world', () => {
    expect(fieldOf(() => simulateShot({}, shot, options))).toBe('world');
  });

  test('the same world runs any number of shots independently', () => {
    const first = simulateShot(world, shot, options);
    simulateShot(world, { x: 0, y: 50, vx: -30, vy: 0 }, options);
    expect(simulateShot(world, shot, options)).toEqual(first);
  });

  test('a shot with zero velocity is at rest at t = 0', () => {
    const result = simulateShot(world, { x: 1, y: 9, vx: 0, vy: 0 }, { ...options, record: true });
    expect(result).toMatchObject({ outcome: 'rest', atRest: true, steps: 0, t: 0, restTime: 0 });
    expect(Array.from(result.trajectory)).toEqual([0, 1, 9]);
  });

  test('runs out of time with outcome timeout', () => {
    const result = simulateShot(world, { x: 0, y: 50, vx: 3, vy: 0 }, options);
    expect(result).toMatchObject({ outcome: 'timeout', atRest: false, restTime: null });
    expect(result.steps).toBe(60);
    expect(result.t).toBe(1);
  });

  test('counts the steps of a duration that is a whole number of steps exactly', () => {
    const result = simulateShot(
      world,
      { x: 0, y: 50, vx: 3, vy: 0 },
      { dtS: 1 / 120, maxTimeS: 10 },
    );
    expect(result.steps).toBe(1200);
  });
});
