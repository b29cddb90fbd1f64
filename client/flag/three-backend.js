/**
 * The three.js backend: the pass lists of shared/flag/passes.js on WebGL 2 render
 * targets, the same GLSL ES 1.00 files as the raw-WebGL backend, through
 * RawShaderMaterial (which passes the source to WebGL untouched apart from a few
 * #define lines, so WebGL 2 compiles it as GLSL ES 1.00).
 *
 * Targets are RGBA float (EXT_color_buffer_float) or, as the fallback, RGBA half float.
 * Like three's GPUComputationRenderer it draws one full-screen quad per pass, hides the
 * ping-pong, restores the renderer state it touches and frees everything in dispose().
 */
import {
  BufferAttribute,
  BufferGeometry,
  Camera,
  ClampToEdgeWrapping,
  DataTexture,
  DataUtils,
  FloatType,
  HalfFloatType,
  Mesh,
  NearestFilter,
  RawShaderMaterial,
  RGBAFormat,
  Scene,
  WebGLRenderTarget,
} from 'three';
import { KERNEL_SHADERS } from '@shared/flag/passes.js';
import { COPY_SHADER, QUAD_VERTEX_SHADER } from '@shared/flag/shaders.js';

/**
 * @param {import('three').WebGLRenderer} renderer  on WebGL 2
 * @param {Record<string, string>} sources  shader file name -> text
 * @param {{ halfFloat?: boolean }} [options]  half-float targets instead of float
 */
export function createThreeBackend(renderer, sources, { halfFloat = false } = {}) {
  const type = halfFloat ? HalfFloatType : FloatType;
  const scene = new Scene();
  const camera = new Camera(); // quad.vert ignores it
  const geometry = new BufferGeometry();
  geometry.setAttribute(
    'aPosition',
    new BufferAttribute(new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), 2),
  );
  // three.js counts vertices from `position` or the index; quad.vert's attribute is
  // aPosition, so the two triangles come from an index.
  geometry.setIndex([0, 1, 2, 2, 1, 3]);
  const quad = new Mesh(geometry);
  quad.frustumCulled = false;
  scene.add(quad);
  // quad.vert ignores every matrix: three.js need not update them before each pass.
  scene.matrixWorldAutoUpdate = false;
  quad.matrixAutoUpdate = false;
  camera.matrixWorldAutoUpdate = false;

  /** @param {string} file */
  function material(file) {
    if (typeof sources[file] !== 'string')
      throw new Error(`three backend: shader ${file} was not loaded`);
    return new RawShaderMaterial({
      name: file,
      vertexShader: sources[QUAD_VERTEX_SHADER],
      fragmentShader: sources[file],
      uniforms: {},
      // The targets have no depth buffer, so the depth test always passes and nothing is
      // written (the GL ES rule for a framebuffer without one): the output is the same as
      // with both off. On, they match the state three.js leaves after every render(), so
      // a pass does not switch DEPTH_TEST and the depth mask off and on again.
      depthTest: true,
      depthWrite: true,
    });
  }
  /** @type {Record<string, RawShaderMaterial>} */
  const materials = {};
  for (const [kernel, file] of Object.entries(KERNEL_SHADERS)) materials[kernel] = material(file);
  const copy = material(COPY_SHADER);

  /** @type {Map<string, WebGLRenderTarget>} */
  const targets = new Map();
  /** @type {Float32Array | Uint16Array | null} */
  let readBuffer = null;

  /** @param {string} name */
  function target(name) {
    const found = targets.get(name);
    if (!found) throw new Error(`three backend: no texture named ${name}`);
    return found;
  }

  /**
   * The renderer's state that the passes change, saved by begin() (or by a lone draw) and
   * put back by end(); null outside a batch.
   * @type {{ target: import('three').WebGLRenderTarget | null, autoClear: boolean, xr: boolean } | null}
   */
  let saved = null;

  function save() {
    saved = {
      target: renderer.getRenderTarget(),
      autoClear: renderer.autoClear,
      xr: renderer.xr.enabled,
    };
    renderer.autoClear = false;
    renderer.xr.enabled = false;
  }

  function restore() {
    if (!saved) return;
    renderer.setRenderTarget(saved.target);
    renderer.autoClear = saved.autoClear;
    renderer.xr.enabled = saved.xr;
    saved = null;
  }

  /** Whether a begin() is open: the passes then leave the state to end(). */
  let batched = false;

  /**
   * Draws `mat` into `renderTarget`, leaving the renderer as it was (at end(), in a batch:
   * a frame's hundred-odd passes then bind the canvas's framebuffer, viewport and scissor
   * once, not after every pass).
   * @param {RawShaderMaterial} mat @param {WebGLRenderTarget} renderTarget
   */
  function draw(mat, renderTarget) {
    if (!batched) save();
    quad.material = mat;
    // The same material may draw twice in a row with new values (two axpy passes):
    // without this flag three.js uploads uniforms only when the material changes.
    mat.uniformsNeedUpdate = true;
    renderer.setRenderTarget(renderTarget);
    renderer.render(scene, camera);
    if (!batched) restore();
  }

  /**
   * @param {RawShaderMaterial} mat
   * @param {Record<string, unknown>} values
   */
  function setUniforms(mat, values) {
    for (const name in values) {
      const slot = mat.uniforms[name];
      if (slot) slot.value = values[name];
      else mat.uniforms[name] = { value: values[name] };
    }
  }

  return {
    name: halfFloat ? 'three-half' : 'three',
    halfFloat,
    allocate(layout, { cols, rows }) {
      for (const t of targets.values()) t.dispose();
      targets.clear();
      for (const { name, faces } of layout) {
        const width = faces ? cols - 1 : cols;
        const height = faces ? rows - 1 : rows;
        targets.set(
          name,
          new WebGLRenderTarget(width, height, {
            type,
            format: RGBAFormat,
            minFilter: NearestFilter,
            magFilter: NearestFilter,
            wrapS: ClampToEdgeWrapping,
            wrapT: ClampToEdgeWrapping,
            generateMipmaps: false,
            depthBuffer: false,
            stencilBuffer: false,
          }),
        );
      }
    },
    write(name, data) {
      const t = target(name);
      if (data.length !== t.width * t.height * 4) {
        throw new RangeError(
          `three backend: ${name} takes ${t.width * t.height * 4} floats, got ${data.length}`,
        );
      }
      // Upload as a float texture, then copy it into the (float or half) target.
      const source = new DataTexture(data, t.width, t.height, RGBAFormat, FloatType);
      source.minFilter = NearestFilter;
      source.magFilter = NearestFilter;
      source.needsUpdate = true;
      setUniforms(copy, { uSource: source, uResolution: [t.width, t.height] });
      draw(copy, t);
      source.dispose();
    },
    read(name, out) {
      const t = target(name);
      const count = t.width * t.height * 4;
      const result = out ?? new Float32Array(count);
      if (!halfFloat) {
        renderer.readRenderTargetPixels(t, 0, 0, t.width, t.height, result);
        return result;
      }
      if (!readBuffer || readBuffer.length !== count) readBuffer = new Uint16Array(count);
      renderer.readRenderTargetPixels(t, 0, 0, t.width, t.height, readBuffer);
      for (let k = 0; k < count; k += 1) result[k] = DataUtils.fromHalfFloat(readBuffer[k]);
      return result;
    },
    run(pass, uniforms) {
      const mat = materials[pass.kernel];
      const out = target(pass.output);
      setUniforms(mat, uniforms);
      for (const sampler in pass.inputs) {
        const input = target(pass.inputs[sampler]);
        if (input === out)
          throw new Error(`${pass.kernel}: ${sampler} samples the texture it writes`);
        const slot = mat.uniforms[sampler];
        if (slot) slot.value = input.texture;
        else mat.uniforms[sampler] = { value: input.texture };
      }
      draw(mat, out);
    },
    swap(a, b) {
      const ta = target(a);
      targets.set(a, target(b));
      targets.set(b, ta);
    },
    /** The texture now holding `name` (for drawing: `pos`, `normal`). @param {string} name */
    texture(name) {
      return target(name).texture;
    },
    /** Opens a batch of passes (a frame's substeps): the renderer is put back by end(). */
    begin() {
      if (batched) return;
      save();
      batched = true;
    },
    end() {
      if (!batched) return;
      batched = false;
      restore();
    },
    finish() {
      renderer.getContext().finish();
    },
    dispose() {
      if (batched) {
        batched = false;
        restore();
      }
      for (const t of targets.values()) t.dispose();
      targets.clear();
      for (const mat of Object.values(materials)) mat.dispose();
      copy.dispose();
      geometry.dispose();
    },
  };
}
