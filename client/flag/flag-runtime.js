/**
 * A running flag in the browser: the simulation on the chosen backend (three.js with
 * float or half-float targets, or the CPU reference), stepped per animation frame in
 * `auto` mode (substeps from the stability bound) or at a fixed step, with the
 * textures a FlagView draws from. Shared by the lab page and the game banner.
 */
import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';
import { createCpuBackend } from '@shared/flag/cpu-backend.js';
import { loadFlagShaders } from '@shared/flag/shaders.js';
import { FlagSimulation } from '@shared/flag/simulation.js';
import { checkStep, MAX_SUBSTEPS, planAutoFrame } from '@shared/flag/stability.js';
import { createThreeBackend } from './three-backend.js';

/** Loads every flag shader from the server's /shaders/ (the files in shaders/). */
export function fetchFlagShaders() {
  return loadFlagShaders(async (name) => {
    const response = await fetch(`/shaders/${name}`);
    if (!response.ok) throw new Error(`/shaders/${name}: HTTP ${response.status}`);
    return response.text();
  });
}

/**
 * @param {number} cols @param {number} rows
 */
function stateTexture(cols, rows) {
  const texture = new DataTexture(
    new Float32Array(cols * rows * 4),
    cols,
    rows,
    RGBAFormat,
    FloatType,
  );
  texture.minFilter = NearestFilter;
  texture.magFilter = NearestFilter;
  texture.needsUpdate = true;
  return texture;
}

/**
 * @typedef {object} FramePlan
 * @property {'euler' | 'nsv' | 'rk4'} integrator  what ran (auto falls back from an
 *   explicit Euler that no step can stabilise to NSV)
 * @property {number} substeps
 * @property {number} stepS
 * @property {number} simulatedS     time covered (less than the frame in slow motion)
 * @property {number} criticalStepS  of the chosen integrator
 * @property {boolean} slowMotion
 * @property {boolean} stable        by the stability bound
 * @property {string} [fallback]     why auto ran another integrator
 */

export class FlagRuntime {
  /**
   * @param {{
   *   renderer: import('three').WebGLRenderer,
   *   sources: Record<string, string>,
   *   params: import('@shared/flag/params.js').FlagParams,
   *   mode: 'gpu-float' | 'gpu-half' | 'cpu',
   *   integrator?: 'euler' | 'nsv' | 'rk4',
   *   fixedStepS?: number | null,
   * }} options  fixedStepS: null for auto
   */
  constructor({ renderer, sources, params, mode, integrator = 'nsv', fixedStepS = null }) {
    this.renderer = renderer;
    this.mode = mode;
    this.params = params;
    this.integrator = integrator;
    this.fixedStepS = fixedStepS;
    const backend =
      mode === 'cpu'
        ? createCpuBackend()
        : createThreeBackend(renderer, sources, { halfFloat: mode === 'gpu-half' });
    this.backend = backend;
    this.sim = new FlagSimulation(backend, params, { integrator });
    /** The CPU mode's upload textures. */
    this.cpuTextures =
      mode === 'cpu'
        ? {
            position: stateTexture(params.cols, params.rows),
            normal: stateTexture(params.cols, params.rows),
          }
        : null;
  }

  /**
   * Plans how to cover `frameDtS` of time.
   * @param {number} frameDtS
   * @returns {FramePlan}
   */
  plan(frameDtS) {
    if (this.fixedStepS !== null) {
      const check = checkStep(this.integrator, this.params, this.fixedStepS);
      const substeps = Math.min(MAX_SUBSTEPS, Math.max(1, Math.round(frameDtS / this.fixedStepS)));
      return {
        integrator: this.integrator,
        substeps,
        stepS: this.fixedStepS,
        simulatedS: substeps * this.fixedStepS,
        criticalStepS: check.criticalStepS,
        slowMotion: substeps * this.fixedStepS < frameDtS * 0.99,
        stable: check.stable,
      };
    }
    const auto = planAutoFrame(this.integrator, this.params, frameDtS);
    return {
      integrator: auto.integrator,
      substeps: auto.substeps,
      stepS: auto.stepS,
      simulatedS: auto.dtS,
      criticalStepS: auto.criticalStepS,
      slowMotion: auto.slowMotion,
      stable: true,
      fallback: auto.fallback,
    };
  }

  /**
   * Advances one animation frame and refreshes the textures to draw.
   * @param {number} frameDtS
   * @returns {FramePlan}
   */
  frame(frameDtS) {
    const plan = this.plan(frameDtS);
    if (plan.integrator !== this.sim.integrator) this.sim.setIntegrator(plan.integrator);
    // One batch for the frame's passes (some 30 substeps of 4 at 60 fps, twice that after
    // a slow frame): the renderer's target is put back once, not after every pass.
    this.backend.begin?.();
    try {
      for (let s = 0; s < plan.substeps; s += 1) this.sim.step(plan.stepS);
      this.sim.computeNormals();
    } finally {
      this.backend.end?.();
    }
    this.upload();
    return plan;
  }

  /** Computes normals and, on the CPU, uploads the state for drawing. */
  refresh() {
    this.sim.computeNormals();
    this.upload();
  }

  /** On the CPU, uploads the state for drawing. */
  upload() {
    if (this.cpuTextures) {
      this.sim.readPositions(/** @type {Float32Array} */ (this.cpuTextures.position.image.data));
      this.sim.readNormals(/** @type {Float32Array} */ (this.cpuTextures.normal.image.data));
      this.cpuTextures.position.needsUpdate = true;
      this.cpuTextures.normal.needsUpdate = true;
    }
  }

  /** The textures a FlagView draws from, current after frame() or refresh(). */
  textures() {
    if (this.cpuTextures) return this.cpuTextures;
    const backend = /** @type {ReturnType<typeof createThreeBackend>} */ (this.backend);
    return { position: backend.texture('pos'), normal: backend.texture('normal') };
  }

  /** @param {import('@shared/flag/params.js').FlagParams} params  same grid */
  setParams(params) {
    this.params = params;
    this.sim.setParams(params);
  }

  /** @param {'euler' | 'nsv' | 'rk4'} integrator */
  setIntegrator(integrator) {
    this.integrator = integrator;
    this.sim.setIntegrator(integrator);
  }

  /** @param {number | null} stepS  null for auto */
  setFixedStep(stepS) {
    this.fixedStepS = stepS;
  }

  reset() {
    this.sim.setIntegrator(this.integrator);
    this.sim.reset();
    this.refresh();
  }

  dispose() {
    this.sim.dispose();
    this.cpuTextures?.position.dispose();
    this.cpuTextures?.normal.dispose();
  }
}
