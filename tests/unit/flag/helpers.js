/**
 * Scenes and measurements shared by the flag's unit tests. Every scene runs the real
 * pass lists on the CPU reference (shared/flag), never a stand-in integrator. The
 * critical-step measurement is bench/flag.js's own (bench/flag-measure.js).
 */
export { QUIET, bisect, flagEnergyGrows, nudgedRest } from '../../../bench/flag-measure.js';
import { QUIET } from '../../../bench/flag-measure.js';
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { checkState } from '../../../shared/flag/detectors.js';
import {
  particleMassKg,
  restState,
  SPRING_OFFSETS,
  springStiffness,
} from '../../../shared/flag/grid.js';
import { resolveParams } from '../../../shared/flag/params.js';
import { FlagSimulation } from '../../../shared/flag/simulation.js';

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
 * length, the other groups are off). On a 2 x 2 grid both row springs run along the
 * border, so the model gives each half the sheet constant (grid.js boundaryFactor): the
 * sheet constants are 2k and 2c, and the scene checks that the springs are k and c.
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
      structural: { stiffnessNPerM: 2 * k, dampingNsPerM: 2 * c },
      shear: { stiffnessNPerM: 0, dampingNsPerM: 0 },
      bend: { stiffnessNPerM: 0, dampingNsPerM: 0 },
    },
  });
  const rowSpring = SPRING_OFFSETS.find((o) => o.group === 'structural' && o.dj === 0);
  const spring = springStiffness(p, /** @type {any} */ (rowSpring))(0, 0);
  if (Math.abs(spring - k) > 1e-12 * k)
    throw new Error(`oneSpring: the spring is ${spring}, not ${k}`);
  const state = restState(p);
  for (const particle of [1, 3]) state.position[4 * particle] += amplitudeM;
  const m = particleMassKg(p, 1, 0);
  if (Math.abs(m - massKg / 4) > 1e-15) throw new Error(`oneSpring: the mass is ${m}`);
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
