/**
 * Hard cases (issue 3) on the hard-case scenes of tests/fixtures/physics: the swept solver
 * must never cross or sink into a wall, never produce NaN or a kick, and do bounded work.
 */
import {
  createWorld,
  PhysicsDefinitionError,
  simulateShot,
} from '../../../shared/physics/index.js';
import { hardCase, wallDistance, worldDefinition } from '../../fixtures/physics/scenes.js';
import { angle, angleDiff, rectangle, rel, rows, shoot } from './helpers.js';

/**
 * Simulates with the trajectory and checks every recorded position against the walls by
 * brute force: never closer than r - slack, never NaN.
 */
function checkedShot(def, shot, { dtS = 1 / 60, maxTimeS = 5, slack = 1e-9, solver } = {}) {
  const world = createWorld(solver ? { ...def, solver } : def);
  const result = simulateShot(world, shot, { dtS, maxTimeS, record: true });
  let closest = Infinity;
  for (const [t, x, y] of rows(result.trajectory)) {
    expect(Number.isFinite(t) && Number.isFinite(x) && Number.isFinite(y)).toBe(true);
    closest = Math.min(closest, wallDistance(def.segments, x, y));
  }
  for (const c of result.contacts)
    closest = Math.min(closest, wallDistance(def.segments, c.x, c.y));
  expect(Number.isFinite(result.vx) && Number.isFinite(result.vy)).toBe(true);
  expect(closest).toBeGreaterThanOrEqual(def.radius - slack);
  return { result, closest };
}

describe('a thin wall hit at 10 to 100 r per step', () => {
  const scene = hardCase('thin-wall');
  const def = worldDefinition(scene);
  const r = scene.ball.r;
  const cases = [];
  for (const dtS of [1 / 30, 1 / 60]) for (const m of [10, 25, 50, 100]) cases.push([m, dtS]);

  test.each(cases)('swept: never crossed at %i r per step, dt = %f', (m, dtS) => {
    const speed = (m * r) / dtS;
    for (const [y, slope] of [
      [0, 0],
      [100, 0.001],
      [149, 0],
      [-149.9, 0.0001],
      [-50, -0.005],
    ]) {
      const { result } = checkedShot(
        def,
        { x: -200, y, vx: speed, vy: speed * slope },
        { dtS, maxTimeS: 6000 / speed },
      );
      for (const [, x] of rows(result.trajectory)) expect(x).toBeLessThan(0);
      expect(result.contacts.some((c) => c.x === -r)).toBe(true);
    }
  });

  test('discrete: crosses it at 10 r per step, the seed limit of section 4.6', () => {
    const speed = (10 * r) / (1 / 60);
    const result = shoot(
      def,
      { x: -200, y: 0, vx: speed, vy: 0 },
      { dtS: 1 / 60, maxTimeS: 0.1, record: true, solver: 'discrete' },
    );
    expect(rows(result.trajectory).some(([, x]) => x > 0)).toBe(true);
  });
});

describe('a path tangent to a capsule within 1e-12', () => {
  const r = 5;
  const v0 = 300;
  const k = 0.8;

  test('the endpoint circle: a miss by 1e-12 or exactly tangent leaves the ball untouched', () => {
    const def = { segments: [[0, -200, 0, 0]], radius: r, restitution: k };
    for (const b of [r + 1e-12, r]) {
      const result = shoot(def, { x: 100, y: b, vx: -v0, vy: 0 }, { maxTimeS: 1 });
      expect(result.contacts).toHaveLength(0);
      expect([result.vx, result.vy, result.y]).toEqual([-v0, 0, b]);
    }
  });

  test('the endpoint circle: a hit 1e-12 deep deflects exactly as much as it should', () => {
    const def = { segments: [[0, -200, 0, 0]], radius: r, restitution: k };
    const b = r - 1e-12;
    // n = (sqrt(r^2 - b^2), b) / r, with r^2 - b^2 = (r - b)(r + b) computed without loss.
    const nx = Math.sqrt((r - b) * (r + b)) / r;
    const ny = b / r;
    const vn = -v0 * nx;
    const expected = [-v0 - (1 + k) * vn * nx, -(1 + k) * vn * ny];
    const result = shoot(def, { x: 100, y: b, vx: -v0, vy: 0 }, { maxTimeS: 1 });
    expect(result.contacts).toHaveLength(1);
    expect(Math.hypot(result.vx - expected[0], result.vy - expected[1])).toBeLessThan(1e-8 * v0);
    expect(Math.hypot(result.vx, result.vy)).toBeLessThanOrEqual(v0);
    // The deflection is about 1e-6 rad: not lost, not inflated.
    expect(
      rel(angleDiff(angle(result.vx, result.vy), Math.PI), Math.abs(expected[1] / v0)),
    ).toBeLessThan(1e-2);
  });

  test('a face: parallel paths 1e-12 either side of contact never touch it', () => {
    const def = { segments: [[0, 0, 1000, 0]], radius: r, restitution: k };
    for (const y of [-r - 1e-12, -r, -r + 1e-12]) {
      const result = shoot(def, { x: -50, y, vx: v0, vy: 0 }, { maxTimeS: 5, record: true });
      expect(result.contacts).toHaveLength(0);
      for (const [, , ry] of rows(result.trajectory)) expect(ry).toBe(y);
      expect([result.vx, result.vy]).toEqual([v0, 0]);
    }
  });

  test('a face: a path converging at 1e-12 rad gives no NaN and no kick', () => {
    const def = { segments: [[0, 0, 1e6, 0]], radius: r, restitution: k };
    const result = shoot(def, { x: 0, y: -r - 1e-7, vx: v0, vy: v0 * 1e-12 }, { maxTimeS: 600 });
    expect(Number.isFinite(result.x) && Number.isFinite(result.vy)).toBe(true);
    expect(Math.abs(result.vy)).toBeLessThanOrEqual(2e-12 * v0);
    expect(Math.hypot(result.vx, result.vy)).toBeLessThanOrEqual(v0 * (1 + 1e-15));
    expect(result.y).toBeLessThanOrEqual(-r + 1e-9);
  });
});

describe('sliding along a wall at 0.1 degree', () => {
  const r = 5;
  const v0 = 400;
  const theta = (0.1 * Math.PI) / 180;
  // A floor y = 0 from x = 0 to 2000, made of collinear pieces, free at both ends.
  const floor = Array.from({ length: 20 }, (_, i) => [100 * i, 0, 100 * (i + 1), 0]);
  const shot = { x: 10, y: -r - 1, vx: v0 * Math.cos(theta), vy: v0 * Math.sin(theta) };

  test('k = 0: one contact, then it slides at exactly r with no jitter and rolls off the end', () => {
    const def = { segments: floor, radius: r, restitution: 0 };
    for (const dtS of [1 / 30, 1 / 240]) {
      const result = shoot(def, shot, { dtS, maxTimeS: 8, record: true });
      expect(result.contacts).toHaveLength(1);
      const tContact = result.contacts[0].t;
      for (const [t, x, y] of rows(result.trajectory)) {
        if (t > tContact) expect(Math.abs(y + r)).toBeLessThan(1e-12);
        expect(x).toBeLessThan(2000 + 3500);
      }
      expect(result.x).toBeGreaterThan(2000);
      expect(rel(result.vx, v0 * Math.cos(theta))).toBeLessThan(1e-13);
      expect(Math.abs(result.vy)).toBeLessThan(1e-13 * v0);
    }
  });

  test('k = 0.8: it leaves at exactly atan(k tan 0.1 degree), with one contact', () => {
    const def = { segments: floor, radius: r, restitution: 0.8 };
    const result = shoot(def, shot, { dtS: 1 / 60, maxTimeS: 4 });
    expect(result.contacts).toHaveLength(1);
    expect(result.vy).toBeLessThan(0);
    expect(rel(-result.vy / result.vx, 0.8 * Math.tan(theta))).toBeLessThan(1e-9);
  });
});

describe.each([5, 10, 30])('a %i-degree wedge', (deg) => {
  const scene = hardCase(`wedge-${deg}`);
  const cases = [];
  for (const k of [0, 0.5, 0.8, 1]) for (const speed of [100, 1000, 10000]) cases.push([k, speed]);

  test.each(cases)('k = %f, speed %f: bounded, never penetrates, never escapes', (k, speed) => {
    for (const a of [0, 40]) {
      for (const turn of [0, 0.3, -0.7, 1.5]) {
        const def = worldDefinition(scene, { restitution: k, rollDecelPerS2: a });
        const phi = Math.PI + (turn * deg * Math.PI) / 180 / 2;
        const { result } = checkedShot(
          def,
          { x: 380, y: 0, vx: speed * Math.cos(phi), vy: speed * Math.sin(phi) },
          { dtS: 1 / 60, maxTimeS: 2 },
        );
        expect(result.x).toBeLessThan(400);
        expect(result.x).toBeGreaterThan(0);
        if (k === 1 && a === 0) {
          // Perfectly elastic: the speed is kept exactly and the ball comes back out.
          expect(rel(Math.hypot(result.vx, result.vy), speed)).toBeLessThan(1e-12);
        }
      }
    }
  });
});

describe('a slot 2r + 1e-9 wide', () => {
  const scene = hardCase('slot');
  const def = worldDefinition(scene);
  const half = (2 * scene.ball.r + 1e-9) / 2;

  test('a ball on the axis passes through without touching', () => {
    const result = shoot(def, { x: -100, y: 0, vx: 500, vy: 0 }, { maxTimeS: 0.7, record: true });
    expect(result.contacts).toHaveLength(0);
    expect(result.x).toBeGreaterThan(200);
    expect(result.y).toBe(0);
  });

  test.each([1e-3, 1e-6, 0.05])(
    'a ball entering at slope %f: bounded work, never in a wall',
    (slope) => {
      for (const k of [1, 0.8, 0]) {
        for (const y0 of [0, half - scene.ball.r - 1e-10]) {
          const { result } = checkedShot(
            { ...def, restitution: k },
            { x: -1, y: y0, vx: 500, vy: 500 * slope },
            { dtS: 1 / 60, maxTimeS: 1, slack: 4e-10 },
          );
          expect(Number.isFinite(result.x)).toBe(true);
        }
      }
    },
  );
});

describe('a three-wall pocket', () => {
  const scene = hardCase('pocket');
  test.each([0, 0.8, 1])('k = %f: shots into it never penetrate and end', (k) => {
    const def = worldDefinition(scene, { restitution: k });
    for (const [vx, vy] of [
      [0, -300],
      [5, -300],
      [-40, -250],
      [0, -5000],
      [120, -2000],
    ]) {
      const { result } = checkedShot(def, { x: 0, y: 60, vx, vy }, { dtS: 1 / 60, maxTimeS: 20 });
      expect(['rest', 'timeout']).toContain(result.outcome);
    }
  });

  test('k = 0: a ball pushed straight in rests against the back wall', () => {
    const def = worldDefinition(scene, { restitution: 0 });
    const result = shoot(def, { x: 0, y: 60, vx: 0, vy: -400 }, { maxTimeS: 5 });
    expect(result.outcome).toBe('rest');
    expect(result.y).toBeCloseTo(-115 + 5, 9);
    expect(result.contacts).toHaveLength(1);
  });
});

describe('collinear pieces', () => {
  const scene = hardCase('collinear');
  const def = worldDefinition(scene, { rollDecelPerS2: 0 });

  test('the duplicate and the zero-length piece are dropped at load', () => {
    const world = createWorld(def);
    expect(world.droppedSegments).toEqual({ zeroLength: 1, duplicate: 1 });
    expect(world.segmentCount).toBe(def.segments.length - 2);
  });

  test('a ball rolling along them feels no join: no contact, no bump', () => {
    for (const dtS of [1 / 30, 1 / 960]) {
      const result = shoot(
        def,
        { x: 20, y: -5, vx: 300, vy: 0 },
        { dtS, maxTimeS: 3, record: true },
      );
      expect(result.contacts).toHaveLength(0);
      for (const [, , y] of rows(result.trajectory)) expect(y).toBe(-5);
      expect([result.vx, result.vy]).toEqual([300, 0]);
    }
  });

  test('a bounce exactly on a join, or anywhere else, is the exact mirror', () => {
    const joins = scene.walls[0].segments.slice(0, 37).map((s) => s[2]);
    for (const xHit of [...joins.slice(3, 36), 123.456, 430]) {
      const result = shoot(
        { ...def, restitution: 0.8 },
        { x: xHit - 50, y: -55, vx: 200, vy: 200 },
        { dtS: 1 / 60, maxTimeS: 0.5 },
      );
      expect(result.contacts).toHaveLength(1);
      expect(Math.abs(result.contacts[0].x - xHit)).toBeLessThan(1e-12 * 1000);
      expect(rel(result.vx, 200)).toBeLessThan(1e-15);
      expect(rel(result.vy, -160)).toBeLessThan(1e-14);
    }
  });
});

describe('k = 0 and a ball that stops exactly at a wall', () => {
  const wall = { segments: [[100, -500, 100, 500]], radius: 5 };

  test('k = 0 head-on: the ball stops dead against the wall', () => {
    const result = shoot({ ...wall, restitution: 0 }, { x: 0, y: 0, vx: 190, vy: 0 });
    expect(result.outcome).toBe('rest');
    expect(result.x).toBe(95);
    expect(result.restTime).toBeCloseTo(0.5, 14);
    expect(result.contacts).toHaveLength(1);
  });

  test.each(['swept', 'discrete'])('%s: stopping exactly at contact rests there', (solver) => {
    // v0^2 / (2a) = 95: the ball arrives at the wall with zero speed.
    for (const v0 of [100, 77.7, 5]) {
      const a = (v0 * v0) / (2 * 95);
      for (const dtS of [1 / 30, 1 / 120, 1 / 960]) {
        const result = shoot(
          { ...wall, restitution: 0.8, rollDecelPerS2: a },
          { x: 0, y: 0, vx: v0, vy: 0 },
          { dtS, maxTimeS: 200, solver },
        );
        expect(result.outcome).toBe('rest');
        expect(result.x).toBeLessThanOrEqual(95 + 1e-12);
        expect(result.x).toBeGreaterThan(95 - 1e-9);
        expect(result.contacts.length).toBeLessThanOrEqual(1);
      }
    }
  });
});

describe('a ball that starts overlapping a wall', () => {
  // The audit's repro: the centre on a wall of an axis-aligned box. Before, the swept solver
  // resolved 256 contacts a step for the whole minute (1.8 million at dt = 1/120).
  const box = { segments: rectangle(0, 0, 300, 200), radius: 5, restitution: 0.8 };
  const shot = { x: 0, y: 50, vx: -100, vy: 3 };

  test.each(['swept', 'discrete'])('%s: is rejected, naming the shot and the wall', (solver) => {
    const world = createWorld({ ...box, rollDecelPerS2: 40, solver });
    let error = null;
    try {
      simulateShot(world, shot, { dtS: 1 / 120, maxTimeS: 60 });
    } catch (err) {
      error = err;
    }
    expect(error).toBeInstanceOf(PhysicsDefinitionError);
    expect(error.field).toBe('shot');
    expect(error.message).toContain('overlaps the wall segment [0, 200, 0, 0]');
  });

  test('overlapping a face, an endpoint, or a wall in the middle of the course is rejected', () => {
    const world = createWorld({ ...box, segments: [...box.segments, [100, 100, 200, 100]] });
    const options = { dtS: 1 / 120, maxTimeS: 1 };
    for (const [x, y] of [
      [150, 196], // 1 inside the top face's capsule
      [4.999999, 100], // 1e-6 inside the left face's
      [150, 104.9], // beside the inner wall
      [97, 97], // its endpoint circle: 4.24 from (100, 100)
      [150, 100], // on it
    ]) {
      expect(() => simulateShot(world, { x, y, vx: 10, vy: 0 }, options)).toThrow(
        PhysicsDefinitionError,
      );
    }
  });

  test.each(['swept', 'discrete'])('%s: a ball touching a wall is not overlapping it', (solver) => {
    const world = createWorld({ ...box, rollDecelPerS2: 40, solver });
    const options = { dtS: 1 / 120, maxTimeS: 10 };
    // Exactly r from a face, from a corner's two faces, and rounding inside: allowed.
    for (const [x, y] of [
      [5, 50],
      [5, 5],
      [5 - 1e-12, 50],
      [150, 195 + 1e-12],
    ]) {
      const result = simulateShot(world, { x, y, vx: -100, vy: 3 }, options);
      expect(result.outcome).toBe('rest');
      expect(result.contacts.length).toBeLessThanOrEqual(2);
    }
    // Where a shot comes to rest against a wall (k = 0: it stops dead there), the next may
    // start.
    const dead = createWorld({ ...box, rollDecelPerS2: 40, restitution: 0, solver });
    const stopped = simulateShot(dead, { x: 100, y: 50, vx: -150, vy: 0 }, options);
    expect(stopped.outcome).toBe('rest');
    expect(Math.abs(stopped.x - 5)).toBeLessThan(1e-9);
    const again = simulateShot(dead, { x: stopped.x, y: stopped.y, vx: 0, vy: 80 }, options);
    expect(again.outcome).toBe('rest');
  });
});

describe('a contact that goes on is one contact, whatever the step', () => {
  // A ball driven into the apex of the 5-degree wedge stays wedged there, touching both walls,
  // until it stops. The discrete solver pushes it out of one wall and into the other every
  // step; it used to record a contact for each (thousands at dt = 1/960).
  const def = worldDefinition(hardCase('wedge-5'), { restitution: 0.8, rollDecelPerS2: 40 });
  test.each([
    ['swept', [1 / 30, 1 / 120, 1 / 480, 1 / 960]],
    // At coarser steps the seed's solver lets this ball tunnel out through the apex.
    ['discrete', [1 / 240, 1 / 480, 1 / 960]],
  ])('%s: the contact count does not grow with 1 / dt', (solver, dts) => {
    const counts = dts.map((dtS) => {
      const result = shoot(def, { x: 300, y: 1, vx: -200, vy: 0 }, { dtS, maxTimeS: 30, solver });
      expect(result.outcome).toBe('rest');
      return result.contacts.length;
    });
    expect(Math.max(...counts)).toBeLessThan(100);
    expect(Math.max(...counts)).toBeLessThan(3 * Math.min(...counts) + 10);
  });

  test('sliding along a wall for many steps: one contact at every dt', () => {
    const slide = {
      segments: [[-1000, 0, 1000, 0]],
      radius: 5,
      restitution: 0,
      rollDecelPerS2: 10,
    };
    for (const solver of ['swept', 'discrete']) {
      for (const dtS of [1 / 30, 1 / 960]) {
        const result = shoot(
          slide,
          { x: 0, y: 5.5, vx: 100, vy: -1 },
          { dtS, maxTimeS: 20, solver },
        );
        expect(result.outcome).toBe('rest');
        expect(result.contacts).toHaveLength(1);
      }
    }
  });
});
