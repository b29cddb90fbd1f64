/**
 * The CPU backend: the pass lists run on Float32Array textures by the kernels of
 * cpu.js. The reference every GPU backend is tested against, and the fallback where
 * a browser has no float render targets.
 */
import { CPU_KERNELS } from './cpu.js';

/**
 * @param {{ arrayType?: Float32ArrayConstructor | Float64ArrayConstructor }} [options]
 *   Float64Array keeps the state in double precision: a reference free of float32
 *   rounding (the benchmark's tiny-step RK4, whose increments would round away in
 *   float32). Uniforms are still rounded to float32, so the model is the same.
 * @returns {import('./simulation.js').FlagBackend}
 */
export function createCpuBackend({ arrayType = Float32Array } = {}) {
  /** @type {Map<string, Float32Array>} */
  const textures = new Map();
  /** Per pass, sampler name -> array: refilled on every run, never reallocated. */
  /** @type {WeakMap<object, Record<string, Float32Array>>} */
  const bindings = new WeakMap();

  /** @param {string} name */
  function texture(name) {
    const found = textures.get(name);
    if (!found) throw new Error(`cpu backend: no texture named ${name}`);
    return found;
  }

  return {
    name: 'cpu',
    allocate(layout, { cols, rows }) {
      textures.clear();
      for (const { name, faces } of layout) {
        const texels = faces ? (cols - 1) * (rows - 1) : cols * rows;
        textures.set(name, /** @type {Float32Array} */ (new arrayType(texels * 4)));
      }
    },
    write(name, data) {
      const target = texture(name);
      if (data.length !== target.length) {
        throw new RangeError(
          `cpu backend: ${name} takes ${target.length} floats, got ${data.length}`,
        );
      }
      target.set(data);
    },
    read(name, out) {
      const source = texture(name);
      const result = out ?? /** @type {Float32Array} */ (new arrayType(source.length));
      result.set(source);
      return result;
    },
    run(pass, uniforms) {
      const out = texture(pass.output);
      let bound = bindings.get(pass);
      if (!bound) {
        bound = {};
        bindings.set(pass, bound);
      }
      for (const sampler in pass.inputs) {
        const input = texture(pass.inputs[sampler]);
        if (input === out)
          throw new Error(`${pass.kernel}: ${sampler} samples the texture it writes`);
        bound[sampler] = input;
      }
      CPU_KERNELS[pass.kernel](out, bound, /** @type {any} */ (uniforms));
    },
    swap(a, b) {
      const ta = texture(a);
      textures.set(a, texture(b));
      textures.set(b, ta);
    },
    dispose() {
      textures.clear();
    },
  };
}
