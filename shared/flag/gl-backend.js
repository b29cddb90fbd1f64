/**
 * The raw-WebGL backend: the pass lists on shared/gpu/gl-compute.js, one float render
 * target per texture and one program per kernel. It runs on headless-gl in Node (WebGL 1
 * with OES_texture_float) and on any WebGL 2 context with EXT_color_buffer_float.
 */
import { GlCompute } from '../gpu/gl-compute.js';
import { KERNEL_SHADERS } from './passes.js';
import { QUAD_VERTEX_SHADER } from './shaders.js';

/**
 * @param {WebGLRenderingContext | WebGL2RenderingContext | null} gl
 * @param {Record<string, string>} sources  shader file name -> text (shaders.js loadFlagShaders)
 * @returns {import('./simulation.js').FlagBackend & { compute: GlCompute }}
 *   throws GlComputeError (code NO_CONTEXT, NO_FLOAT_TEXTURE, NO_FLOAT_TARGET, ...) when
 *   the context cannot run it
 */
export function createGlBackend(gl, sources) {
  const compute = new GlCompute(gl, { vertexSource: sources[QUAD_VERTEX_SHADER] }).init();
  /** @type {Record<string, import('../gpu/gl-compute.js').ComputeProgram>} */
  const programs = {};
  for (const [kernel, file] of Object.entries(KERNEL_SHADERS)) {
    if (typeof sources[file] !== 'string')
      throw new Error(`gl backend: shader ${file} was not loaded`);
    programs[kernel] = compute.createProgram(file, sources[file]);
  }
  /** @type {Map<string, import('../gpu/gl-compute.js').FloatTarget>} */
  const targets = new Map();
  /** Per pass, the uniforms object handed to GlCompute.run: numbers plus bound targets. */
  /** @type {WeakMap<object, Record<string, any>>} */
  const bindings = new WeakMap();

  /** @param {string} name */
  function target(name) {
    const found = targets.get(name);
    if (!found) throw new Error(`gl backend: no texture named ${name}`);
    return found;
  }

  return {
    name: 'gl',
    compute,
    allocate(layout, { cols, rows }) {
      for (const t of targets.values()) compute.disposeTarget(t);
      targets.clear();
      for (const { name, faces } of layout) {
        targets.set(
          name,
          faces ? compute.createTarget(cols - 1, rows - 1) : compute.createTarget(cols, rows),
        );
      }
    },
    write(name, data) {
      const t = target(name);
      if (data.length !== t.width * t.height * 4) {
        throw new RangeError(
          `gl backend: ${name} takes ${t.width * t.height * 4} floats, got ${data.length}`,
        );
      }
      compute.upload(t, data);
    },
    read(name, out) {
      return compute.read(target(name), out);
    },
    run(pass, uniforms) {
      let bound = bindings.get(pass);
      if (!bound) {
        bound = {};
        bindings.set(pass, bound);
      }
      Object.assign(bound, uniforms);
      for (const sampler in pass.inputs) bound[sampler] = target(pass.inputs[sampler]);
      compute.run(programs[pass.kernel], target(pass.output), bound);
    },
    swap(a, b) {
      const ta = target(a);
      targets.set(a, target(b));
      targets.set(b, ta);
    },
    finish() {
      compute.gl.finish();
    },
    dispose() {
      compute.dispose();
      targets.clear();
    },
  };
}
