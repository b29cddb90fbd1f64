/**
 * A flag simulation: the parameters, the clock, and a backend that runs the pass lists
 * (passes.js). The backends are thin: CPU (cpu-backend.js), raw WebGL on headless-gl or a
 * browser (gl-backend.js), three.js (client/flag/three-backend.js). They implement:
 *
 *   allocate(textures, params)   create every texture of the layout, zeroed
 *   write(name, data)            upload a cols x rows (or face-sized) RGBA array
 *   read(name, out?)             download it as a Float32Array
 *   run(pass, uniforms)          draw one pass: `uniforms` holds the numbers, pass.inputs
 *                                names the textures to bind to the sampler uniforms
 *   swap(a, b)                   exchange two textures' names (ping-pong)
 *   dispose()
 *
 * Life cycle: construct (allocates and writes the rest state), step / advance, read,
 * dispose. Nothing here allocates per step.
 */
import { restLengths, restState } from './grid.js';
import { NORMALS_PASS, PASS_LISTS, STATE_SWAPS, sceneUniforms, textureLayout } from './passes.js';
import { windAt } from './wind.js';

/**
 * @typedef {object} FlagBackend
 * @property {string} name
 * @property {(textures: { name: string, faces: boolean }[], params: import('./params.js').FlagParams) => void} allocate
 * @property {(name: string, data: Float32Array) => void} write
 * @property {(name: string, out?: Float32Array) => Float32Array} read
 * @property {(pass: import('./passes.js').Pass, uniforms: Record<string, number | number[]>) => void} run
 * @property {(a: string, b: string) => void} swap
 * @property {() => void} [begin]  opens a batch of runs (a frame's steps): a GPU backend may
 *   then keep its render state between passes and put it back only at end()
 * @property {() => void} [end]  closes the batch
 * @property {() => void} [finish]  wait for the GPU (timing)
 * @property {() => void} dispose
 */

export class FlagSimulation {
  /**
   * @param {FlagBackend} backend
   * @param {import('./params.js').FlagParams} params  resolved (params.js resolveParams)
   * @param {{ integrator?: 'euler' | 'nsv' | 'rk4' }} [options]
   */
  constructor(backend, params, { integrator = 'nsv' } = {}) {
    if (!(integrator in PASS_LISTS)) {
      throw new RangeError(`integrator must be euler, nsv or rk4, got ${String(integrator)}`);
    }
    this.backend = backend;
    this.params = params;
    this.integrator = integrator;
    /** Simulated time [s] and steps taken since the last reset. */
    this.timeS = 0;
    this.steps = 0;
    this.#wind = [0, 0, 0];
    this.#prepare();
    this.reset();
  }

  /** @type {number[]} */
  #wind;
  /** @type {{ pass: import('./passes.js').Pass, uniforms: Record<string, any> }[]} */
  #passes = [];
  /** @type {Record<string, any>} */
  #normalsUniforms = {};

  /** Builds the per-pass uniform objects once; a step only updates their dynamic values. */
  #prepareUniforms() {
    const scene = sceneUniforms(this.params, restLengths(this.params));
    this.#passes = PASS_LISTS[this.integrator].map((pass) => ({ pass, uniforms: { ...scene } }));
    this.#normalsUniforms = { uGrid: scene.uGrid };
  }

  /** Uniforms and the integrator's textures. */
  #prepare() {
    this.#prepareUniforms();
    this.backend.allocate(textureLayout(this.integrator), this.params);
  }

  /**
   * Puts the cloth back at rest (or into `state`) at t = 0.
   * @param {{ position: Float32Array, velocity: Float32Array }} [state]
   */
  reset(state = restState(this.params)) {
    this.backend.write('pos', state.position);
    this.backend.write('vel', state.velocity);
    this.timeS = 0;
    this.steps = 0;
  }

  /**
   * Changes parameters that keep the grid (springs, wind, gusts, drag, gravity, mass
   * but not pins or size): the state carries on.
   * @param {import('./params.js').FlagParams} params
   */
  setParams(params) {
    const old = this.params;
    if (params.cols !== old.cols || params.rows !== old.rows) {
      throw new RangeError('a new grid size needs a new FlagSimulation');
    }
    this.params = params;
    this.#prepareUniforms(); // same grid, same textures: only the uniforms change
    if (params.massKg !== old.massKg || params.pins !== old.pins) {
      // Inverse masses live in position.w: take them from the new rest state, and stop
      // the particles that are pinned now.
      const state = this.readState();
      const rest = restState(params);
      for (let o = 3; o < state.position.length; o += 4) state.position[o] = rest.position[o];
      for (let o = 0; o < state.velocity.length; o += 4) {
        if (rest.position[o + 3] === 0) state.velocity.fill(0, o, o + 3);
      }
      this.backend.write('pos', state.position);
      this.backend.write('vel', state.velocity);
    }
  }

  /**
   * Switches integrator, keeping the state.
   * @param {'euler' | 'nsv' | 'rk4'} integrator
   */
  setIntegrator(integrator) {
    if (!(integrator in PASS_LISTS)) {
      throw new RangeError(`integrator must be euler, nsv or rk4, got ${String(integrator)}`);
    }
    if (integrator === this.integrator) return;
    const state = this.readState();
    const { timeS, steps } = this;
    this.integrator = integrator;
    this.#prepare();
    this.reset(state);
    this.timeS = timeS;
    this.steps = steps;
  }

  /**
   * One step of the integrator: its pass list, then the ping-pong swap.
   * @param {number} hS
   */
  step(hS) {
    const backend = this.backend;
    for (const { pass, uniforms } of this.#passes) {
      if (pass.kernel === 'faces') {
        uniforms.uWind = windAt(this.params, this.timeS + (pass.timeOffset ?? 0) * hS, this.#wind);
      } else if (pass.kernel === 'axpy') {
        uniforms.uScale = (pass.hScale ?? 1) * hS;
      } else if (pass.kernel === 'rk4') {
        uniforms.uH6 = hS / 6;
      }
      backend.run(pass, uniforms);
    }
    for (const [a, b] of STATE_SWAPS) backend.swap(a, b);
    this.steps += 1;
    this.timeS += hS;
  }

  /**
   * `substeps` equal steps covering `dtS`.
   * @param {number} dtS
   * @param {number} [substeps]
   */
  advance(dtS, substeps = 1) {
    const hS = dtS / substeps;
    for (let s = 0; s < substeps; s += 1) this.step(hS);
  }

  /** Fills the `normal` texture from the current positions (for drawing). */
  computeNormals() {
    this.backend.run(NORMALS_PASS, this.#normalsUniforms);
  }

  /** @param {Float32Array} [out] */
  readPositions(out) {
    return this.backend.read('pos', out);
  }

  /** @param {Float32Array} [out] */
  readVelocities(out) {
    return this.backend.read('vel', out);
  }

  /** @param {Float32Array} [out] */
  readNormals(out) {
    return this.backend.read('normal', out);
  }

  readState() {
    return { position: this.readPositions(), velocity: this.readVelocities() };
  }

  dispose() {
    this.backend.dispose();
  }
}
