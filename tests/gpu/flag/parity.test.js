import { restLengths, restState } from '../../../shared/flag/grid.js';
import { planFrame } from '../../../shared/flag/stability.js';
import { headlessFlag, maxAbsDifference, params, twins } from './helpers.js';

// The whole pass lists on the GPU against the CPU reference, from rest, in a damped
// scene (dampers at three times the default) with gusts: after 1 and after 100 steps
// of the auto step the positions agree to 1e-4 of the rest length.
const p = params({
  cols: 24,
  rows: 16,
  gust: 0.6,
  springs: {
    structural: { dampingNsPerM: 0.12 },
    shear: { dampingNsPerM: 0.024 },
    bend: { dampingNsPerM: 0.006 },
  },
});
const restM = Math.min(...restLengths(p).slice(0, 2));

let flag;
beforeAll(async () => {
  flag = await headlessFlag();
});
afterAll(() => flag?.destroy());

describe.each(['euler', 'nsv', 'rk4'])('%s on the GPU', (integrator) => {
  test('agrees with the CPU to 1e-4 of the rest length after 1 and after 100 steps', () => {
    const { stepS } = planFrame(integrator, p, 1 / 60);
    const { gpu, cpu } = twins(flag, p, integrator);
    const errors = [];
    for (let s = 1; s <= 100; s += 1) {
      gpu.step(stepS);
      cpu.step(stepS);
      if (s === 1 || s === 100) {
        const a = gpu.readPositions();
        const b = cpu.readPositions();
        expect(a.every(Number.isFinite)).toBe(true);
        errors.push(maxAbsDifference(a, b) / restM);
        expect(maxAbsDifference(gpu.readVelocities(), cpu.readVelocities())).toBeLessThan(1e-2);
      }
    }
    expect(errors[0]).toBeLessThanOrEqual(1e-4);
    expect(errors[1]).toBeLessThanOrEqual(1e-4);
    // and the flag did move: parity of a frozen flag would prove nothing
    expect(maxAbsDifference(cpu.readPositions(), restState(p).position) / restM).toBeGreaterThan(
      1e-3,
    );
    gpu.dispose();
  });
});
