import { mechanicalEnergy } from '../../../shared/flag/energy.js';
import { restState } from '../../../shared/flag/grid.js';
import { criticalStep } from '../../../shared/flag/stability.js';
import { headlessFlag, params, twins } from './helpers.js';

// Energy drift on the GPU: an undamped flag in still air without gravity, started with
// a smooth out-of-plane bulge, so only the integrator can change its energy. NSV keeps
// it (bounded oscillation, no drift), RK4 loses a little, explicit Euler gains; the GPU
// and the CPU drift alike.
const p = params({
  cols: 16,
  rows: 10,
  windMPerS: [0, 0, 0],
  gravityMPerS2: [0, 0, 0],
  airDampingPerS: 0,
  dragCoefficient: 0,
  springs: {
    structural: { dampingNsPerM: 0 },
    shear: { dampingNsPerM: 0 },
    bend: { dampingNsPerM: 0 },
  },
});
const start = restState(p);
for (let j = 0; j < p.rows; j += 1) {
  for (let i = 1; i < p.cols; i += 1) {
    const o = 4 * (j * p.cols + i);
    start.position[o + 2] =
      0.05 * Math.sin((Math.PI * i) / (p.cols - 1)) * Math.sin((Math.PI * j) / (p.rows - 1));
  }
}

let flag;
beforeAll(async () => {
  flag = await headlessFlag();
});
afterAll(() => flag?.destroy());

/** Energies of the GPU and CPU runs, every 50 steps. */
function drift(integrator, h, steps) {
  const { gpu, cpu } = twins(flag, p, integrator, start);
  const energy = (sim) => {
    const s = sim.readState();
    return mechanicalEnergy(s.position, s.velocity, p).total;
  };
  const samples = { gpu: [energy(gpu)], cpu: [energy(cpu)] };
  for (let s = 1; s <= steps; s += 1) {
    gpu.step(h);
    cpu.step(h);
    if (s % 50 === 0) {
      samples.gpu.push(energy(gpu));
      samples.cpu.push(energy(cpu));
    }
  }
  gpu.dispose();
  return samples;
}

test('the bulge starts with energy to lose', () => {
  expect(mechanicalEnergy(start.position, start.velocity, p).total).toBeGreaterThan(1e-3);
});

test('NSV: the energy oscillates within a band set by h and never drifts out of it, on the GPU as on the CPU', () => {
  const h = 0.2 * criticalStep('nsv', p);
  const { gpu, cpu } = drift('nsv', h, 2400);
  const ratios = gpu.map((e) => e / gpu[0]);
  const band = (a) => [Math.min(...a), Math.max(...a)];
  const [lo, hi] = band(ratios);
  expect(lo).toBeGreaterThan(0.9);
  expect(hi).toBeLessThan(1.1);
  // the last half of the run stays inside the band of the first half: no drift
  const [firstLo, firstHi] = band(ratios.slice(0, ratios.length / 2));
  const [lastLo, lastHi] = band(ratios.slice(ratios.length / 2));
  expect(lastLo).toBeGreaterThan(firstLo - 0.005);
  expect(lastHi).toBeLessThan(firstHi + 0.005);
  expect(gpu[gpu.length - 1] / cpu[cpu.length - 1]).toBeCloseTo(1, 2);
});

// RK4 damps a mode of frequency w by about (w h)^6 / 72 of its energy a step; at a fifth
// of the critical step the fastest modes the bulge excites lose a little under 2 % in
// 600 steps.
test('RK4: the energy only decays, by under 3 % in 600 steps at a fifth of its critical step, on the GPU as on the CPU', () => {
  const h = 0.2 * criticalStep('rk4', p);
  const { gpu, cpu } = drift('rk4', h, 600);
  for (let k = 1; k < gpu.length; k += 1)
    expect(gpu[k]).toBeLessThanOrEqual(gpu[k - 1] * (1 + 1e-5));
  const last = gpu[gpu.length - 1] / gpu[0];
  expect(last).toBeLessThan(0.999);
  expect(last).toBeGreaterThan(0.97);
  expect(Math.abs(last - cpu[cpu.length - 1] / cpu[0])).toBeLessThan(1e-3);
});

test('explicit Euler: without damping the energy grows, even at a fiftieth of the NSV step, on the GPU as on the CPU', () => {
  const h = 0.02 * criticalStep('nsv', p);
  const { gpu, cpu } = drift('euler', h, 1000);
  for (let k = 1; k < gpu.length; k += 1) expect(gpu[k]).toBeGreaterThan(gpu[k - 1]);
  const last = gpu[gpu.length - 1] / gpu[0];
  expect(last).toBeGreaterThan(1.2);
  expect(last / (cpu[cpu.length - 1] / cpu[0])).toBeCloseTo(1, 2);
});
