/**
 * Measurements of the flag shared by bench/flag.js and the unit tests: the still scene
 * used to find a critical step, the energy-growth test of instability, and bisection.
 * They run the real pass lists on the CPU reference.
 */
import { createCpuBackend } from '../shared/flag/cpu-backend.js';
import { mechanicalEnergy } from '../shared/flag/energy.js';
import { restState } from '../shared/flag/grid.js';
import { FlagSimulation } from '../shared/flag/simulation.js';

/** No wind, no drag, no gravity: only what a scene switches on acts. */
export const QUIET = Object.freeze({
  windMPerS: [0, 0, 0],
  gust: 0,
  airDampingPerS: 0,
  dragCoefficient: 0,
  gravityMPerS2: [0, 0, 0],
});

/**
 * A flag at rest (an equilibrium in QUIET conditions), nudged by a seeded random
 * displacement of up to `nudgeM` per coordinate, so that every mode starts small.
 * @param {import('../shared/flag/params.js').FlagParams} p
 */
export function nudgedRest(p, nudgeM = 1e-4, seed = 7) {
  const state = restState(p);
  let x = seed;
  for (let k = 0; k < state.position.length; k += 1) {
    if (k % 4 === 3 || state.position[k - (k % 4) + 3] === 0) continue;
    x = (Math.imul(x, 1103515245) + 12345) >>> 0;
    state.position[k] += (x / 2 ** 32 - 0.5) * 2 * nudgeM;
  }
  return state;
}

/**
 * Whether the flag's energy after `steps` steps of `h` exceeds its start. At rest in
 * QUIET conditions the dampers can only take energy out, so growth is the integrator's
 * instability; it shows long before anything blows up, which resolves the critical step
 * of a slow instability (explicit Euler's) to a few per cent.
 * @param {import('../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {number} h @param {number} steps
 * @param {{ position: Float32Array, velocity: Float32Array }} state
 */
export function flagEnergyGrows(p, integrator, h, steps, state) {
  const sim = new FlagSimulation(createCpuBackend(), p, { integrator });
  sim.reset(state);
  const start = mechanicalEnergy(state.position, state.velocity, p).total;
  for (let s = 0; s < steps; s += 1) sim.step(h);
  const end = sim.readState();
  return !(mechanicalEnergy(end.position, end.velocity, p).total <= start);
}

/**
 * Bisection on a step size between a stable `lo` and an unstable `hi`.
 * @param {(h: number) => boolean} stable
 * @param {number} lo @param {number} hi @param {number} [iterations]
 */
export function bisect(stable, lo, hi, iterations = 20) {
  if (!stable(lo)) throw new Error(`bisection: the lower bound ${lo} is not stable`);
  if (stable(hi)) throw new Error(`bisection: the upper bound ${hi} is stable`);
  for (let k = 0; k < iterations; k += 1) {
    const mid = (lo + hi) / 2;
    if (stable(mid)) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

/**
 * The measured critical step of a flag: bisection on energy growth from a nudged rest,
 * bracketed by [0.5, 2.5] times `theoryS`.
 * @param {import('../shared/flag/params.js').FlagParams} p  QUIET conditions
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {number} theoryS
 * @param {{ steps?: number, iterations?: number }} [options]
 */
export function measureCriticalStep(p, integrator, theoryS, { steps = 1500, iterations = 8 } = {}) {
  const state = nudgedRest(p);
  return bisect(
    (h) => !flagEnergyGrows(p, integrator, h, steps, state),
    0.5 * theoryS,
    2.5 * theoryS,
    iterations,
  );
}
