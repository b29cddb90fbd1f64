/**
 * The flag on headless-gl for the GPU suite: the raw-WebGL backend with the shaders
 * from shaders/, beside the CPU reference. A missing `gl` module or X server fails with
 * the message of tests/helpers/headless-gl.js.
 */
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { createGlBackend } from '../../../shared/flag/gl-backend.js';
import { restState } from '../../../shared/flag/grid.js';
import { resolveParams } from '../../../shared/flag/params.js';
import { COMPUTE_SHADER_FILES, loadFlagShaders } from '../../../shared/flag/shaders.js';
import { FlagSimulation } from '../../../shared/flag/simulation.js';
import { createHeadlessGl, shaderSource } from '../../helpers/headless-gl.js';

export async function headlessFlag() {
  const gl = await createHeadlessGl();
  const sources = await loadFlagShaders(shaderSource, COMPUTE_SHADER_FILES);
  return {
    gl,
    sources,
    backend: () => createGlBackend(gl, sources),
    destroy: () => gl.getExtension('STACKGL_destroy_context')?.destroy(),
  };
}

/** @param {Record<string, unknown>} [overrides] */
export function params(overrides = {}) {
  return resolveParams(/** @type {any} */ (overrides));
}

/** Seeded numbers in [-1, 1). @param {number} seed */
export function random(seed) {
  let x = seed >>> 0;
  return () => {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    return x / 2 ** 31 - 1;
  };
}

/**
 * A crumpled, moving flag: rest positions moved by up to `moveM` and velocities up to
 * `speed` per coordinate, pinned particles left alone. Strains of several per cent, so
 * every spring and damper term matters.
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 */
export function crumpled(p, { moveM = 0.01, speed = 0.5, seed = 3 } = {}) {
  const state = restState(p);
  const next = random(seed);
  for (let o = 0; o < state.position.length; o += 4) {
    if (state.position[o + 3] === 0) continue;
    for (let c = 0; c < 3; c += 1) {
      state.position[o + c] += moveM * next();
      state.velocity[o + c] = speed * next();
    }
  }
  return state;
}

/**
 * Elementwise relative error, per texel: the largest over texels k of
 * |actual_k - expected_k| / |expected_k|, |.| the length of the xyz vector (w, the
 * inverse mass or 0, is compared exactly by the callers). A vector, not each component:
 * a force nearly along z has x and y formed by cancellation (cross products, springs
 * near equilibrium), and their rounding is relative to the force, not to themselves.
 * @param {Float32Array} actual @param {Float32Array} expected
 */
export function relativeError(actual, expected) {
  let worst = 0;
  for (let o = 0; o < expected.length; o += 4) {
    const diff = Math.hypot(
      actual[o] - expected[o],
      actual[o + 1] - expected[o + 1],
      actual[o + 2] - expected[o + 2],
    );
    if (diff === 0) continue;
    const size = Math.hypot(expected[o], expected[o + 1], expected[o + 2]);
    worst = Math.max(worst, size > 0 ? diff / size : Infinity);
  }
  return worst;
}

/** The w of every texel. @param {Float32Array} a */
export function wOf(a) {
  return Array.from({ length: a.length / 4 }, (_, t) => a[4 * t + 3]);
}

/** Largest absolute difference. @param {Float32Array} a @param {Float32Array} b */
export function maxAbsDifference(a, b) {
  let diff = 0;
  for (let k = 0; k < a.length; k += 1) diff = Math.max(diff, Math.abs(a[k] - b[k]));
  return diff;
}

/**
 * The same flag on the GPU and on the CPU.
 * @param {ReturnType<typeof headlessFlag> extends Promise<infer T> ? T : never} flag
 * @param {import('../../../shared/flag/params.js').FlagParams} p
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 */
export function twins(flag, p, integrator, state = restState(p)) {
  const gpu = new FlagSimulation(flag.backend(), p, { integrator });
  const cpu = new FlagSimulation(createCpuBackend(), p, { integrator });
  gpu.reset(state);
  cpu.reset(state);
  return { gpu, cpu };
}
