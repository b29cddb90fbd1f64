/**
 * The CI soak (issue 3): 10^4 random shots in the closed courses, 0 escapes, 0 NaN, 0
 * penetrations; 1,000 fast shots in each kind of element arena (issue 13), never out of its
 * box; and 2,700 from the tees of the Funfair course (every element, slopes included). The
 * 10^6-shot soak is bench/physics-soak.js.
 */
import { runHoleSoak, runSoak } from '../../fixtures/physics/soak.js';
import { builtinScenes } from '../../fixtures/physics/builtin.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';
import { bumperArena, oneWayArena, teleportArena } from '../../fixtures/physics/arenas.js';
import { rng } from '../../fixtures/random.js';

describe('the soak', () => {
  test('swept: 10^4 random shots at up to 3000 units/s: 0 escapes, 0 NaN, 0 penetrations', () => {
    // The three coarser dts and 4 s per shot keep it to about 2 million steps; the bench soak
    // runs all six dts for 8 s each.
    const stats = runSoak({ shots: 10000, seed: 1, dts: [1 / 30, 1 / 60, 1 / 120], maxTimeS: 4 });
    expect(stats.shots).toBe(10000);
    expect(stats.failures).toEqual([]);
    expect(stats).toMatchObject({ nan: 0, escapes: 0, penetrations: 0 });
    // Shots ended at rest, in water and on time, and the work budget was (nearly) never hit.
    expect(Object.keys(stats.outcomes)).toEqual(
      expect.arrayContaining(['rest', 'timeout', 'water']),
    );
    expect(stats.limitedSteps).toBeLessThan(stats.steps * 1e-4);
  });

  test('discrete: 2,000 shots slower than r per step: 0 escapes, 0 NaN', () => {
    // The seed's algorithm detects a wall only while the ball is within r of it at the end of
    // a step, so it is soaked where it is meant to work (under r = 5 per 1/30 s step).
    const stats = runSoak({ shots: 2000, seed: 2, solver: 'discrete', maxSpeed: 140 });
    expect(stats.nan).toBe(0);
    expect(stats.escapes).toBe(0);
  });
});

describe('the soak of the Funfair course', () => {
  test('2,700 shots from its nine tees at up to 3000 units/s: 0 escapes, 0 NaN, 0 penetrations', () => {
    const scenes = builtinScenes()
      .filter((h) => h.course === 'funfair')
      .map((h) => h.name);
    expect(scenes).toHaveLength(9);
    const stats = runHoleSoak({
      scenes,
      shots: 2700,
      seed: 3,
      dts: [1 / 30, 1 / 60, 1 / 120],
      maxTimeS: 4,
    });
    expect(stats.shots).toBe(2700);
    expect(stats.failures).toEqual([]);
    expect(stats).toMatchObject({ nan: 0, escapes: 0, penetrations: 0 });
    expect(stats.contacts).toBeGreaterThan(2700);
    expect(stats.limitedSteps).toBeLessThan(stats.steps * 1e-3);
  });
});

describe('the soak of the course elements', () => {
  // The element arenas (tests/fixtures/physics/arenas.js) at up to 3000 units/s, every
  // solver step of issue 3 in turn: the ball never leaves the 400 × 300 box, never comes
  // within r of its walls, and no number is ever NaN, whatever the bumpers (k up to 2, kicks),
  // teleporters and one-way walls do.
  const arenas = { bumpers: bumperArena, teleporters: teleportArena, 'one-way walls': oneWayArena };
  test.each(Object.keys(arenas))(
    '%s: 1,000 shots, never out of the box or within r of its walls, 0 NaN',
    (name) => {
      const random = rng(77);
      const dts = [1 / 30, 1 / 60, 1 / 120, 1 / 240, 1 / 480, 1 / 960];
      const bad = [];
      for (let i = 0; i < 1000; i++) {
        const { def, shot } = arenas[name](20000 + i);
        const angle = random() * 2 * Math.PI;
        const speed = random() * 3000;
        const fast = { ...shot, vx: speed * Math.cos(angle), vy: speed * Math.sin(angle) };
        const result = simulateShot(createWorld(def), fast, { dtS: dts[i % 6], maxTimeS: 3 });
        const numbers = [result.x, result.y, result.vx, result.vy, result.t];
        for (const c of result.contacts) numbers.push(c.t, c.x, c.y);
        const points = [result, ...result.contacts];
        const inside = points.every(
          (p) => p.x >= 5 - 1e-9 && p.x <= 395 + 1e-9 && p.y >= 5 - 1e-9 && p.y <= 295 + 1e-9,
        );
        if (!numbers.every(Number.isFinite) || !inside || result.outcome === 'out') {
          bad.push({ i, outcome: result.outcome, x: result.x, y: result.y });
        }
      }
      expect(bad).toEqual([]);
    },
  );
});
