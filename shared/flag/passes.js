/**
 * The pass lists: one per integrator, as data. A pass names a kernel (a shader in
 * shaders/, or its twin in cpu.js), the texture it writes and the textures it samples.
 * Every backend (raw WebGL, three.js, CPU) runs these same lists, so the integrators
 * exist once. Textures are ping-ponged: no pass samples the texture it writes, and a
 * step ends by swapping `pos`/`posNext` and `vel`/`velNext`.
 *
 * One evaluation of the model (f of eq. 3.16) is two passes: `faces` (the wind force of
 * every face) then `accel` (springs, dampers, the faces' shares, gravity, drag).
 */
import { springConstants } from './grid.js';
import { aeroSpeedCap } from './wind.js';

/** Shader file of each kernel; all of them use shaders/quad.vert. */
export const KERNEL_SHADERS = Object.freeze({
  faces: 'cloth-faces.frag',
  accel: 'cloth-accel.frag',
  axpy: 'cloth-axpy.frag',
  rk4: 'cloth-rk4.frag',
  normals: 'cloth-normals.frag',
});

/** The integrators with a pass list. `auto` (stability.js) runs one of these. */
export const INTEGRATORS = /** @type {const} */ (['euler', 'nsv', 'rk4']);

/** Model evaluations per step: what a step costs, in `faces` + `accel` pairs. */
export const EVALUATIONS_PER_STEP = Object.freeze({ euler: 1, nsv: 1, rk4: 4 });

/**
 * @typedef {object} Pass
 * @property {keyof typeof KERNEL_SHADERS} kernel
 * @property {string} output                  texture written
 * @property {Record<string, string>} inputs  sampler uniform -> texture read
 * @property {number} [timeOffset]            faces: stage time is t + timeOffset * h
 * @property {number} [hScale]                axpy: uScale = hScale * h; rk4: uH6 = h / 6
 */

/**
 * @param {string} pos @param {string} vel @param {string} acc @param {number} timeOffset
 * @returns {Pass[]}
 */
function evaluate(pos, vel, acc, timeOffset) {
  return [
    { kernel: 'faces', output: 'face', inputs: { uPosition: pos, uVelocity: vel }, timeOffset },
    {
      kernel: 'accel',
      output: acc,
      inputs: { uPosition: pos, uVelocity: vel, uFaceForce: 'face' },
    },
  ];
}

/**
 * out = a + hScale * h * b.
 * @param {string} output @param {string} a @param {string} b @param {number} hScale
 * @returns {Pass}
 */
function axpy(output, a, b, hScale) {
  return { kernel: 'axpy', output, inputs: { uA: a, uB: b }, hScale };
}

/**
 * out = y + h/6 (k1 + 2 k2 + 2 k3 + k4).
 * @param {string} output @param {string} y @param {[string, string, string, string]} k
 * @returns {Pass}
 */
function combine(output, y, [k1, k2, k3, k4]) {
  return { kernel: 'rk4', output, inputs: { uY: y, uK1: k1, uK2: k2, uK3: k3, uK4: k4 } };
}

/** @type {Readonly<Record<'euler' | 'nsv' | 'rk4', ReadonlyArray<Pass>>>} */
export const PASS_LISTS = Object.freeze({
  // Eqs. 3.17-3.18: v' = v + h a(x, v), x' = x + h v (the old velocity).
  euler: Object.freeze([
    ...evaluate('pos', 'vel', 'acc', 0),
    axpy('posNext', 'pos', 'vel', 1),
    axpy('velNext', 'vel', 'acc', 1),
  ]),
  // Eqs. 3.19-3.20 (NSV, symplectic Euler): v' = v + h a(x, v), x' = x + h v'.
  nsv: Object.freeze([
    ...evaluate('pos', 'vel', 'acc', 0),
    axpy('velNext', 'vel', 'acc', 1),
    axpy('posNext', 'pos', 'velNext', 1),
  ]),
  // Eq. 3.21 on y = (x, v), f(y) = (v, a(x, v)): stage k_n = (vel_n, acc_n).
  rk4: Object.freeze([
    ...evaluate('pos', 'vel', 'acc1', 0),
    axpy('pos2', 'pos', 'vel', 0.5),
    axpy('vel2', 'vel', 'acc1', 0.5),
    ...evaluate('pos2', 'vel2', 'acc2', 0.5),
    axpy('pos3', 'pos', 'vel2', 0.5),
    axpy('vel3', 'vel', 'acc2', 0.5),
    ...evaluate('pos3', 'vel3', 'acc3', 0.5),
    axpy('pos4', 'pos', 'vel3', 1),
    axpy('vel4', 'vel', 'acc3', 1),
    ...evaluate('pos4', 'vel4', 'acc4', 1),
    combine('posNext', 'pos', ['vel', 'vel2', 'vel3', 'vel4']),
    combine('velNext', 'vel', ['acc1', 'acc2', 'acc3', 'acc4']),
  ]),
});

/** The normals pass, run before drawing (not part of a step). @type {Pass} */
export const NORMALS_PASS = Object.freeze({
  kernel: 'normals',
  output: 'normal',
  inputs: { uPosition: 'pos' },
});

/** Textures swapped at the end of every step: [read, written]. */
export const STATE_SWAPS = Object.freeze([
  ['pos', 'posNext'],
  ['vel', 'velNext'],
]);

/**
 * Every texture an integrator needs, with its size class: `face` is (cols - 1) x
 * (rows - 1), all others cols x rows.
 * @param {'euler' | 'nsv' | 'rk4'} integrator
 * @returns {{ name: string, faces: boolean }[]}
 */
export function textureLayout(integrator) {
  const names = new Set(['pos', 'vel', 'normal']);
  for (const pass of PASS_LISTS[integrator]) {
    names.add(pass.output);
    for (const input of Object.values(pass.inputs)) names.add(input);
  }
  return [...names].map((name) => ({ name, faces: name === 'face' }));
}

/**
 * The uniforms that depend only on the parameters (each kernel uses a subset).
 * @param {import('./params.js').FlagParams} params
 * @param {[number, number, number]} rest  grid.js restLengths(params)
 */
export function sceneUniforms(params, rest) {
  const springs = springConstants(params);
  return {
    uGrid: [params.cols, params.rows],
    uRest: rest,
    uStructuralX: springs.structuralX,
    uStructuralY: springs.structuralY,
    uShear: springs.shear,
    uBendX: springs.bendX,
    uBendY: springs.bendY,
    uGravity: params.gravityMPerS2,
    uAirDamping: params.airDampingPerS,
    // Eq. 3.15's constants merged into one, as the seed does: 1/2 rho C.
    uAero: 0.5 * params.airDensityKgPerM3 * params.dragCoefficient,
    uSpeedCap: aeroSpeedCap(params),
  };
}
