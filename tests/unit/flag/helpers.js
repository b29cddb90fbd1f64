/**
 * Scenes and measurements shared by the flag's unit tests. Every scene runs the real
 * pass lists on the CPU reference (shared/flag), never a stand-in integrator.
 */
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { checkState } from '../../../shared/flag/detectors.js';
import { mechanicalEnergy } from '../../../shared/flag/energy.js';
import { restState } from '../../../shared/flag/grid.js';
import { resolveParams } from '../../../shared/flag/params.js';
import { FlagSimulation } from '../../../shared/flag/simulation.js';

/** No wind, no drag, no gravity: only what a test switches on acts. */
export const QUIET = Object.freeze({
  windMPerS: [0, 0, 0],
  gust: 0,
  airDampingPerS: 0,
  dragCoefficient: 0,
  gravityMPerS2: [0, 0, 0],
});

/** @param {Record<string, unknown>} overrides */
export function params(overrides = {}) {
  return resolveParams(/** @type {any} */ (overrides));
}

/**
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 */
export function cpuSim(p, integrator) {
  return new FlagSimulation(createCpuBackend(), p, { integrator });
}

/** Rest length of oneSpring's springs [m]. */
const SPRING_REST_M = 0.05;

/**
 * One spring and its damper, inside the real cloth code: a 2 x 2 grid pinned along the
 * pole, only structural springs. Both free particles start displaced by `amplitudeM`
 * along the springs (+x), so each is a mass on one spring to a fixed point:
 * x'' = -(k/m) x - (c/m) x', exactly linear (the vertical spring between them keeps its
 * length, the other groups are off).
 * @param {{ k: number, c?: number, massKg?: number, amplitudeM?: number }} spring
 */
export function oneSpring({ k, c = 0, massKg = 0.04, amplitudeM = 0.01 }) {
  const p = params({
    ...QUIET,
    cols: 2,
    rows: 2,
    // Short springs near the origin keep the float32 positions fine-grained.
    widthM: SPRING_REST_M,
    heightM: SPRING_REST_M,
    massKg,
    pins: 'pole',
    springs: {
      structural: { stiffnessNPerM: k, dampingNsPerM: c },
      shear: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      bend: { stiffnessNPerM: 0, dampingNsPerM: 0 },
    },
  });
  const state = restState(p);
  for (const particle of [1, 3]) state.position[4 * particle] += amplitudeM;
  const m = massKg / 4;
  return { params: p, state, omega: Math.sqrt(k / m), gamma: c / m, mass: m };
}

/** Displacement of the free particle (1, 0) from rest along x [m]. @param {Float32Array} position */
export function springDisplacement(position) {
  return position[4] - Math.fround(SPRING_REST_M);
}

/**
 * Whether `integrator` at step `h` keeps the one-spring oscillator bounded for `steps`
 * steps: it has blown up once the amplitude exceeds ten times its start.
 * @param {ReturnType<typeof oneSpring>} scene
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {number} h
 */
export function springStaysBounded(scene, integrator, h, steps = 2000) {
  const sim = cpuSim(scene.params, integrator);
  sim.reset(scene.state);
  const a0 = Math.abs(springDisplacement(scene.state.position));
  const position = new Float32Array(16);
  for (let s = 0; s < steps; s += 1) {
    sim.step(h);
    sim.readPositions(position);
    const a = Math.abs(springDisplacement(position));
    if (!(a <= 10 * a0)) return false;
  }
  return true;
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
 * A flag at rest in still air without gravity (an equilibrium), nudged by a seeded
 * random displacement of `nudgeM` per coordinate, so that every mode starts small.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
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
 * Runs `steps` steps of `h` and reports whether the flag stayed sound: finite, and
 * strained less than `strainLimit` at every check.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {number} h @param {number} steps
 * @param {{ state?: { position: Float32Array, velocity: Float32Array }, strainLimit?: number, checkEvery?: number }} [options]
 */
export function flagStaysSound(
  p,
  integrator,
  h,
  steps,
  { state, strainLimit = 1, checkEvery = 25 } = {},
) {
  const sim = cpuSim(p, integrator);
  if (state) sim.reset(state);
  for (let s = 1; s <= steps; s += 1) {
    sim.step(h);
    if (s % checkEvery === 0 || s === steps) {
      if (!checkState(sim.readState(), p, { strainLimit }).ok) return false;
    }
  }
  return true;
}

/**
 * Whether the flag's energy after `steps` steps of `h` exceeds its start. At rest in
 * still air without gravity the dampers can only take energy out, so growth is the
 * integrator's instability; it shows long before anything blows up, which resolves the
 * critical step of a slow instability (explicit Euler's) to a few per cent.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @param {number} h @param {number} steps
 * @param {{ position: Float32Array, velocity: Float32Array }} state
 */
export function flagEnergyGrows(p, integrator, h, steps, state) {
  const sim = cpuSim(p, integrator);
  sim.reset(state);
  const start = mechanicalEnergy(state.position, state.velocity, p).total;
  for (let s = 0; s < steps; s += 1) sim.step(h);
  const end = sim.readState();
  const energy = mechanicalEnergy(end.position, end.velocity, p).total;
  return !(energy <= start);
}
