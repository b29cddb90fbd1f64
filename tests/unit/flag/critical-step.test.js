import {
  criticalStep,
  criticalStepEuler,
  criticalStepNsv,
  criticalStepRk4,
} from '../../../shared/flag/stability.js';
import {
  QUIET,
  bisect,
  flagEnergyGrows,
  nudgedRest,
  oneSpring,
  params,
  springStaysBounded,
} from './helpers.js';

// The critical step, found by bisection on the real pass lists, against the theory of
// shared/flag/stability.js. One spring first (w = 100 rad/s), then a whole flag.

describe('the critical step of one spring', () => {
  test('explicit Euler, damped (c/m = 50 /s): h* = c/k, measured within 5 %', () => {
    const scene = oneSpring({ k: 100, c: 0.5 });
    const theory = criticalStepEuler(scene.omega, scene.gamma);
    expect(theory).toBeCloseTo(0.5 / 100, 12); // c/k
    const measured = bisect(
      (h) => springStaysBounded(scene, 'euler', h),
      0.5 * theory,
      2 * theory,
      14,
    );
    expect(measured / theory).toBeGreaterThan(0.95);
    expect(measured / theory).toBeLessThan(1.05);
  });

  test('explicit Euler, undamped: unstable at every step (theory 0)', () => {
    const scene = oneSpring({ k: 100 });
    expect(criticalStepEuler(scene.omega, 0)).toBe(0);
    expect(springStaysBounded(scene, 'euler', 0.2 / scene.omega, 20000)).toBe(false);
  });

  test('NSV, undamped: w h* = 2, measured within 5 %', () => {
    const scene = oneSpring({ k: 100 });
    const theory = criticalStepNsv(scene.omega, 0);
    expect(theory * scene.omega).toBeCloseTo(2, 12);
    const measured = bisect(
      (h) => springStaysBounded(scene, 'nsv', h),
      0.5 * theory,
      2 * theory,
      14,
    );
    expect(Math.abs(measured / theory - 1)).toBeLessThan(0.05);
  });

  test('NSV, damped: h* = 4 / (g + sqrt(g^2 + 4 w^2)), below 2/w, measured within 5 %', () => {
    const scene = oneSpring({ k: 100, c: 0.5 });
    const theory = criticalStepNsv(scene.omega, scene.gamma);
    expect(theory).toBeLessThan(2 / scene.omega);
    const measured = bisect(
      (h) => springStaysBounded(scene, 'nsv', h),
      0.5 * theory,
      2 * theory,
      14,
    );
    expect(Math.abs(measured / theory - 1)).toBeLessThan(0.05);
  });

  test('RK4, undamped: w h* = 2 sqrt(2), measured within 5 %', () => {
    const scene = oneSpring({ k: 100 });
    const theory = criticalStepRk4(scene.omega, 0);
    expect(theory * scene.omega).toBeCloseTo(2 * Math.SQRT2, 9);
    const measured = bisect(
      (h) => springStaysBounded(scene, 'rk4', h),
      0.5 * theory,
      2 * theory,
      14,
    );
    expect(Math.abs(measured / theory - 1)).toBeLessThan(0.05);
  });

  test('RK4, overdamped: the real-axis limit |h L| = 2.785 of the fast root', () => {
    const scene = oneSpring({ k: 100, c: 5 }); // g = 500 /s, w = 100 rad/s
    const theory = criticalStepRk4(scene.omega, scene.gamma);
    const fastRoot = scene.gamma / 2 + Math.sqrt(scene.gamma ** 2 / 4 - scene.omega ** 2);
    expect(theory * fastRoot).toBeCloseTo(2.7853, 3);
    const measured = bisect(
      (h) => springStaysBounded(scene, 'rk4', h),
      0.5 * theory,
      2 * theory,
      14,
    );
    expect(Math.abs(measured / theory - 1)).toBeLessThan(0.05);
  });
});

describe('the critical step of a whole flag', () => {
  // 12 x 8 at rest in still air without gravity, nudged. The lattice estimate of w_max is
  // an upper bound, so the theory is conservative; it is also tight, so the measured
  // step is within 5 % of it (the bisection resolves 0.5 %). Unstable = the energy grows
  // (only the dampers act on it).
  const flag = params({ ...QUIET, cols: 12, rows: 8 });
  const state = nudgedRest(flag);

  test.each(['nsv', 'rk4', 'euler'])(
    '%s: measured by bisection within 5 %% of theory',
    (integrator) => {
      const theory = criticalStep(integrator, flag);
      const steps = integrator === 'rk4' ? 800 : 1500; // RK4 costs four evaluations a step
      const stable = (h) => !flagEnergyGrows(flag, integrator, h, steps, state);
      const measured = bisect(stable, 0.7 * theory, 2 * theory, 8);
      expect(Math.abs(measured / theory - 1)).toBeLessThan(0.05);
    },
  );
});
