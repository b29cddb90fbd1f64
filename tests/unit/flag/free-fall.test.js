import { QUIET, cpuSim, params } from './helpers.js';

// Springs off: every free particle falls on its own under gravity. The pinned top
// corner stays put. Positions are float32, so agreement is to a few 1e-6 m.
const g = -9.81;
const h = 0.01;
const n = 50;

function fall(integrator) {
  const p = params({
    ...QUIET,
    gravityMPerS2: [0, g, 0],
    cols: 4,
    rows: 3,
    pins: 'top',
    springs: {
      structural: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      shear: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      bend: { stiffnessNPerM: 0, dampingNsPerM: 0 },
    },
  });
  const sim = cpuSim(p, integrator);
  const start = sim.readPositions();
  for (let s = 0; s < n; s += 1) sim.step(h);
  return { start, end: sim.readPositions(), velocity: sim.readVelocities(), cols: p.cols };
}

/** Fall of particle (1, 1) from its start [m]. */
function drop({ start, end, cols }) {
  const o = 4 * (cols + 1);
  return end[o + 1] - start[o + 1];
}

describe('free fall', () => {
  test('RK4 is exact: y = g t^2 / 2', () => {
    const run = fall('rk4');
    expect(drop(run)).toBeCloseTo((g * (n * h) ** 2) / 2, 5);
  });

  test('explicit Euler follows its closed form y_n = g h^2 n (n - 1) / 2, lagging the exact fall', () => {
    const run = fall('euler');
    expect(drop(run)).toBeCloseTo((g * h * h * n * (n - 1)) / 2, 5);
    expect(Math.abs(drop(run) - (g * (n * h) ** 2) / 2)).toBeGreaterThan(0.02);
  });

  test('NSV follows its closed form y_n = g h^2 n (n + 1) / 2, leading the exact fall', () => {
    const run = fall('nsv');
    expect(drop(run)).toBeCloseTo((g * h * h * n * (n + 1)) / 2, 5);
  });

  test('every integrator gives v = g t, and the pinned corner neither falls nor moves', () => {
    for (const integrator of ['euler', 'nsv', 'rk4']) {
      const run = fall(integrator);
      expect(run.velocity[4 * (run.cols + 1) + 1]).toBeCloseTo(g * n * h, 4);
      expect(Array.from(run.end.subarray(0, 4))).toEqual(Array.from(run.start.subarray(0, 4)));
      expect(Array.from(run.velocity.subarray(0, 3))).toEqual([0, 0, 0]);
    }
  });
});
