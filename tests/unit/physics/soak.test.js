/**
 * The CI soak (issue 3): 10^4 random shots in the closed courses, 0 escapes, 0 NaN, 0
 * penetrations. The 10^6-shot soak is bench/physics-soak.js.
 */
import { runSoak } from '../../fixtures/physics/soak.js';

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
