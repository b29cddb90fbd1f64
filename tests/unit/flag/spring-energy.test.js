import { mechanicalEnergy } from '../../../shared/flag/energy.js';
import { cpuSim, oneSpring, springDisplacement } from './helpers.js';

// One undamped spring (k = 100 N/m, m = 0.01 kg, so w = 100 rad/s) at h = 2 ms (w h = 0.2),
// stepped by the real pass lists. For the linear oscillator each integrator's energy
// has a closed form; the energy is measured by shared/flag/energy.js.
const scene = oneSpring({ k: 100 });
const h = 0.002;
const theta = scene.omega * h;

/** @param {'euler' | 'nsv' | 'rk4'} integrator @param {number} steps */
function energies(integrator, steps) {
  const sim = cpuSim(scene.params, integrator);
  sim.reset(scene.state);
  const out = [];
  const record = () => {
    const position = sim.readPositions();
    const velocity = sim.readVelocities();
    out.push({
      energy: mechanicalEnergy(position, velocity, scene.params).total,
      x: springDisplacement(position),
      v: velocity[4],
    });
  };
  record();
  for (let s = 0; s < steps; s += 1) {
    sim.step(h);
    record();
  }
  return out;
}

describe('one spring: energy under each integrator', () => {
  test('the energy is the spring energy 1/2 k x^2 of both springs at the start', () => {
    const [first] = energies('nsv', 0);
    expect(first.energy).toBeCloseTo(2 * 0.5 * 100 * 0.01 ** 2, 6);
  });

  test('explicit Euler multiplies the energy by exactly 1 + (w h)^2 every step', () => {
    const run = energies('euler', 100);
    const ratio = run[100].energy / run[0].energy;
    expect(ratio).toBeGreaterThan(40);
    expect(ratio / (1 + theta * theta) ** 100).toBeCloseTo(1, 3);
  });

  test('RK4 loses energy by |R(i w h)|^2 = 1 - (w h)^6/72 + (w h)^8/576 per step', () => {
    const steps = 2000;
    const run = energies('rk4', steps);
    const perStep = 1 - theta ** 6 / 72 + theta ** 8 / 576;
    const ratio = run[steps].energy / run[0].energy;
    expect(ratio).toBeLessThan(0.9995); // it does decay...
    expect(ratio - perStep ** steps).toBeCloseTo(0, 4); // ...by exactly that much
  });

  test('NSV conserves its modified energy v^2 + w^2 x^2 - h w^2 x v, so the energy never drifts', () => {
    const steps = 5000;
    const run = energies('nsv', steps);
    const w2 = scene.omega ** 2;
    const modified = ({ x, v }) => v * v + w2 * x * x - h * w2 * x * v;
    const q0 = modified(run[0]);
    for (const sample of run) expect(modified(sample) / q0).toBeCloseTo(1, 3);
    // The energy itself oscillates about it: E / E0 = 1 + h w^2 x v / Q lies within
    // [1 - wh / (2 + wh), 1 + wh / (2 - wh)] (the extremes at v = -+w x) ...
    const e = run.map((r) => r.energy / run[0].energy);
    expect(Math.max(...e)).toBeLessThan(1 + theta / (2 - theta) + 1e-3);
    expect(Math.max(...e)).toBeGreaterThan(1 + theta / (2 - theta) - 1e-2);
    expect(Math.min(...e)).toBeGreaterThan(1 - theta / (2 + theta) - 1e-3);
    // ... and its average over the last 1000 steps (32 periods) equals that over the first.
    const mean = (a) => a.reduce((s, x) => s + x, 0) / a.length;
    expect(mean(e.slice(-1000)) / mean(e.slice(0, 1000))).toBeCloseTo(1, 3);
  });
});
