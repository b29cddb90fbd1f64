/**
 * Cup, sand, water and bounds: exact events for the swept solver, end-of-step events for the
 * discrete one.
 */
import { createWorld, DEFAULTS } from '../../../shared/physics/index.js';
import { DTS, rel, shoot } from './helpers.js';

describe('the cup', () => {
  // Cup at (200, 0), r = 8: the chord of a ball on y = 0 is x in [192, 208]. a = 40, capture
  // at 50 units/s. From x = 100 at v0, the speed at x is sqrt(v0^2 - 80 (x - 100)).
  const def = {
    segments: [],
    radius: 5,
    rollDecelPerS2: 40,
    captureSpeed: 50,
    cup: { x: 200, y: 0, r: 8 },
  };
  const shot = (v0) => ({ x: 100, y: 0, vx: v0, vy: 0 });

  test.each(DTS)('swept: a slow ball is holed exactly at the rim, dt = %f', (dtS) => {
    // v0 = 99: at the rim (92 further) the speed is sqrt(9801 - 7360) = 49.4 <= 50.
    const result = shoot(def, shot(99), { dtS });
    expect(result.outcome).toBe('holed');
    expect(result.holed).toBe(true);
    expect(result.atRest).toBe(true);
    expect(result.x).toBe(192);
    expect([result.vx, result.vy]).toEqual([0, 0]);
    expect(rel(result.restTime, (99 - Math.sqrt(99 * 99 - 80 * 92)) / 40)).toBeLessThan(1e-12);
  });

  test.each(DTS)(
    'swept: a ball slowing to the capture speed inside is holed there, dt = %f',
    (dtS) => {
      // v0 = 105 enters at 60.5 > 50 and reaches 50 after (105^2 - 50^2) / 80 = 106.5625.
      const result = shoot(def, shot(105), { dtS });
      expect(result.outcome).toBe('holed');
      expect(Math.abs(result.x - 206.5625)).toBeLessThan(1e-12 * 200);
      expect(rel(result.restTime, (105 - 50) / 40)).toBeLessThan(1e-12);
    },
  );

  test.each(DTS)('swept: a fast ball rolls over and rests beyond, dt = %f', (dtS) => {
    const result = shoot(def, shot(130), { dtS });
    expect(result.outcome).toBe('rest');
    expect(result.holed).toBe(false);
    expect(rel(result.x, 100 + (130 * 130) / 80)).toBeLessThan(1e-13);
  });

  test('capture speed 0: only a ball that stops inside the cup is holed', () => {
    const zero = { ...def, captureSpeed: 0 };
    const stopsInside = shoot(zero, { x: 100, y: 3, vx: Math.sqrt(80 * 100), vy: 0 });
    expect(stopsInside.outcome).toBe('holed');
    expect(rel(stopsInside.x, 200)).toBeLessThan(1e-13);
    const passes = shoot(zero, shot(120));
    expect(passes.outcome).toBe('rest');
  });

  test('a ball passing the cup off its centre uses the chord, not the centre line', () => {
    // Along y = 7.9 the chord is x in 200 +- sqrt(64 - 62.41) = 200 +- 1.261; holed at its
    // entry when slow enough there.
    const chordHalf = Math.sqrt(64 - 7.9 * 7.9);
    const v0 = Math.sqrt(40 * 40 + 80 * (100 - chordHalf));
    const result = shoot(def, { x: 100, y: 7.9, vx: v0, vy: 0 });
    expect(result.outcome).toBe('holed');
    expect(Math.abs(result.x - (200 - chordHalf))).toBeLessThan(1e-10);
    const missed = shoot(def, { x: 100, y: 8.1, vx: v0, vy: 0 });
    expect(missed.outcome).toBe('rest');
  });

  test('discrete: holes the slow ball and lets the fast one roll over', () => {
    for (const dtS of DTS) {
      expect(shoot(def, shot(99), { dtS, solver: 'discrete' }).outcome).toBe('holed');
      expect(shoot(def, shot(130), { dtS, solver: 'discrete' }).outcome).toBe('rest');
    }
  });

  test('a ball at rest in the cup at the start is holed at t = 0', () => {
    const result = shoot(def, { x: 201, y: 1, vx: 0, vy: 0 });
    expect(result).toMatchObject({ outcome: 'holed', steps: 0, restTime: 0, x: 201 });
  });
});

describe('sand', () => {
  // A sand square x in [100, 300]: from x = 0 at 120 with a = 40 the ball reaches the sand at
  // sqrt(14400 - 8000) = 80 after 1 s, then stops within 80^2 / (2 * 4 * 40) = 20: at x = 120,
  // at t = 1 + 80 / 160 = 1.5 s.
  const sand = [
    [100, -100],
    [300, -100],
    [300, 100],
    [100, 100],
  ];
  const def = {
    segments: [],
    radius: 5,
    rollDecelPerS2: 40,
    sandDecelMultiplier: 4,
    zones: [{ kind: 'sand', polygon: sand }],
  };

  test('the default sand multiplier is documented and applied', () => {
    expect(DEFAULTS.sandDecelMultiplier).toBe(4);
    const withDefault = { ...def };
    delete withDefault.sandDecelMultiplier;
    const result = shoot(withDefault, { x: 0, y: 0, vx: 120, vy: 0 });
    expect(rel(result.x, 120)).toBeLessThan(1e-13);
  });

  test.each(DTS)('swept: the deceleration changes exactly at the edge, dt = %f', (dtS) => {
    const result = shoot(def, { x: 0, y: 0, vx: 120, vy: 0 }, { dtS });
    expect(result.outcome).toBe('rest');
    expect(rel(result.x, 120)).toBeLessThan(1e-13);
    expect(rel(result.restTime, 1.5)).toBeLessThan(1e-13);
  });

  test.each(DTS)('swept: a ball crossing the sand leaves it at the exact speed, dt = %f', (dtS) => {
    // Enters at 80 (from 120), loses 2 * 160 * 200 = 64000 in v^2 over the sand? Too much:
    // start at 400 instead: enters at sqrt(160000 - 8000), leaves at sqrt(152000 - 64000),
    // then rolls (88000) / 80 = 1100 further.
    const result = shoot(def, { x: 0, y: 0, vx: 400, vy: 0 }, { dtS });
    expect(rel(result.x, 300 + 88000 / 80)).toBeLessThan(1e-12);
    const tIn = (400 - Math.sqrt(152000)) / 40;
    const tSand = (Math.sqrt(152000) - Math.sqrt(88000)) / 160;
    const tOut = Math.sqrt(88000) / 40;
    expect(rel(result.restTime, tIn + tSand + tOut)).toBeLessThan(1e-12);
  });

  test('entering through a vertex of the zone is a crossing like any other', () => {
    const diamond = [
      [100, 0],
      [200, -100],
      [300, 0],
      [200, 100],
    ];
    const result = shoot(
      { ...def, zones: [{ kind: 'sand', polygon: diamond }] },
      { x: 0, y: 0, vx: 120, vy: 0 },
    );
    expect(rel(result.x, 120)).toBeLessThan(1e-13);
  });

  test('a ball starting on the edge and moving in is in the sand at once', () => {
    const result = shoot(def, { x: 100, y: 0, vx: 80, vy: 0 });
    expect(rel(result.x, 120)).toBeLessThan(1e-13);
    const out = shoot(def, { x: 100, y: 0, vx: -80, vy: 0 });
    expect(rel(out.x, 100 - 6400 / 80)).toBeLessThan(1e-13);
  });

  describe('a zone with its own decelMultiplier', () => {
    // Multiplier 2 instead of the world's 4: from the edge at 80 the ball stops within
    // 80^2 / (2 * 2 * 40) = 40, at x = 140, at t = 1 + 80 / 80 = 2 s.
    const own = { ...def, zones: [{ kind: 'sand', polygon: sand, decelMultiplier: 2 }] };

    test.each(DTS)('swept: uses it instead of sandDecelMultiplier, dt = %f', (dtS) => {
      const result = shoot(own, { x: 0, y: 0, vx: 120, vy: 0 }, { dtS });
      expect(result.outcome).toBe('rest');
      expect(rel(result.x, 140)).toBeLessThan(1e-13);
      expect(rel(result.restTime, 2)).toBeLessThan(1e-13);
    });

    test('0 makes the zone frictionless; a multiplier below 1 is exact too', () => {
      const ice = { ...def, zones: [{ kind: 'sand', polygon: sand, decelMultiplier: 0 }] };
      // Crosses the 200 units of ice at 80 units/s, then rolls 6400 / 80 = 80 further.
      const across = shoot(ice, { x: 0, y: 0, vx: 120, vy: 0 });
      expect(rel(across.x, 380)).toBeLessThan(1e-13);
      expect(rel(across.restTime, 1 + 200 / 80 + 2)).toBeLessThan(1e-13);
      const slick = { ...def, zones: [{ kind: 'sand', polygon: sand, decelMultiplier: 0.5 }] };
      // 80^2 / (2 * 20) = 160 into the zone: x = 260.
      expect(rel(shoot(slick, { x: 0, y: 0, vx: 120, vy: 0 }).x, 260)).toBeLessThan(1e-13);
    });

    test('zones without one keep the world multiplier; where they overlap the last wins', () => {
      const strip = [
        [200, -100],
        [300, -100],
        [300, 100],
        [200, 100],
      ];
      const mixed = {
        ...def,
        zones: [
          { kind: 'sand', polygon: sand },
          { kind: 'sand', polygon: strip, decelMultiplier: 1 },
        ],
      };
      // From 120 the ball stops 20 into the first zone (multiplier 4), before the strip.
      expect(rel(shoot(mixed, { x: 0, y: 0, vx: 120, vy: 0 }).x, 120)).toBeLessThan(1e-13);
      // From x = 0 at 400: enters at v^2 = 152000, loses 2 * 160 * 100 = 32000 over the first
      // half, then rolls at a alone on the strip (multiplier 1, the zone drawn on top) and
      // beyond: 120000 / 80 = 1500 from x = 200, so x = 1700.
      expect(rel(shoot(mixed, { x: 0, y: 0, vx: 400, vy: 0 }).x, 1700)).toBeLessThan(1e-12);
    });

    test('discrete: uses it from the step after the zone is detected', () => {
      for (const dtS of DTS) {
        const result = shoot(own, { x: 0, y: 0, vx: 120, vy: 0 }, { dtS, solver: 'discrete' });
        expect(result.x).toBeGreaterThanOrEqual(140 - 1e-9);
        expect(result.x).toBeLessThan(140 + 80 * dtS * 2);
      }
    });

    test('the world reports the multiplier of a of every zone', () => {
      const world = createWorld({
        ...own,
        zones: [...own.zones, { kind: 'sand', polygon: sand }, { kind: 'water', polygon: sand }],
      });
      expect(world.zones.map((z) => z.decelMultiplier)).toEqual([2, 4, 1]);
    });
  });

  test('discrete: applies the sand from the step after it is detected', () => {
    for (const dtS of DTS) {
      const result = shoot(def, { x: 0, y: 0, vx: 120, vy: 0 }, { dtS, solver: 'discrete' });
      expect(result.x).toBeGreaterThanOrEqual(120 - 1e-9);
      expect(result.x).toBeLessThan(120 + 80 * dtS * 4);
    }
  });
});

describe('water and bounds end the shot', () => {
  const pond = [
    [100, -50],
    [200, -50],
    [200, 50],
    [100, 50],
  ];
  const def = {
    segments: [],
    radius: 5,
    rollDecelPerS2: 10,
    zones: [{ kind: 'water', polygon: pond }],
    bounds: { minX: -100, minY: -100, maxX: 400, maxY: 100 },
  };

  test.each(DTS)('swept: in water exactly where the centre crosses the edge, dt = %f', (dtS) => {
    const result = shoot(def, { x: 0, y: 10, vx: 100, vy: 0 }, { dtS });
    expect(result).toMatchObject({ outcome: 'water', atRest: false, holed: false, restTime: null });
    expect(result.x).toBe(100);
    expect(result.y).toBe(10);
  });

  test('water wins where it overlaps sand', () => {
    const result = shoot(
      { ...def, zones: [{ kind: 'sand', polygon: pond }, ...def.zones] },
      { x: 0, y: 0, vx: 100, vy: 0 },
    );
    expect(result.outcome).toBe('water');
  });

  test('a shot starting in water ends at once', () => {
    const result = shoot(def, { x: 150, y: 0, vx: 100, vy: 0 });
    expect(result).toMatchObject({ outcome: 'water', steps: 0, x: 150 });
  });

  test.each(DTS)('swept: out exactly where the centre leaves the bounds, dt = %f', (dtS) => {
    const result = shoot(def, { x: 0, y: 90, vx: 30, vy: 40 }, { dtS });
    expect(result.outcome).toBe('out');
    expect(result.y).toBe(100);
    expect(rel(result.x, 7.5)).toBeLessThan(1e-13);
  });

  test('a ball that stops exactly on the bounds is at rest, not out', () => {
    const result = shoot(def, { x: 0, y: 80, vx: 0, vy: 20 });
    expect(result.outcome).toBe('rest');
    expect(result.y).toBe(100);
  });

  test('discrete: water and out are found at the end of the step', () => {
    expect(shoot(def, { x: 0, y: 10, vx: 100, vy: 0 }, { solver: 'discrete' }).outcome).toBe(
      'water',
    );
    expect(shoot(def, { x: 0, y: 90, vx: 30, vy: 40 }, { solver: 'discrete' }).outcome).toBe('out');
  });
});
