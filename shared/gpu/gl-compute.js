/**
 * A small raw-WebGL compute runner: full-screen fragment passes into RGBA float
 * render targets, in the spirit of three.js's GPUComputationRenderer
 * (declare, `init()` with capability checks, run passes, `dispose()`).
 *
 * It runs on WebGL 1 with OES_texture_float (headless-gl in Node tests) and on
 * WebGL 2 with EXT_color_buffer_float (browsers). Shader sources are passed in;
 * they live in shaders/ and are never copied into JS strings.
 *
 * Texel (i, j) of a W x H target is fragment gl_FragCoord = (i + 0.5, j + 0.5);
 * shaders address their inputs with gl_FragCoord.xy / uResolution and NEAREST
 * filtering, so every value is read and written exactly.
 */

/** Thrown when the context lacks what float compute needs, or a shader fails. */
export class GlComputeError extends Error {
  /**
   * @param {string} code     stable code: NO_CONTEXT, NO_FLOAT_TEXTURE, NO_FLOAT_TARGET, SHADER_COMPILE, PROGRAM_LINK
   * @param {string} message
   */
  constructor(code, message) {
    super(message);
    this.name = 'GlComputeError';
    this.code = code;
  }
}

/**
 * @typedef {object} FloatTarget
 * @property {number} width
 * @property {number} height
 * @property {WebGLTexture} texture
 * @property {WebGLFramebuffer} framebuffer
 */

/**
 * @typedef {object} ComputeProgram
 * @property {string} name
 * @property {WebGLProgram} program
 * @property {Map<string, WebGLUniformLocation | null>} uniforms  looked up lazily
 */

/**
 * A uniform value: a number (float), a 2-4 element array (vecN), a Float32Array
 * of 16 (mat4), or a FloatTarget bound as a sampler.
 * @typedef {number | number[] | Float32Array | FloatTarget} UniformValue
 */

export class GlCompute {
  /**
   * @param {WebGLRenderingContext | WebGL2RenderingContext | null} gl
   * @param {{ vertexSource: string }} options  the full-screen vertex shader (shaders/quad.vert)
   */
  constructor(gl, { vertexSource }) {
    if (!gl) throw new GlComputeError('NO_CONTEXT', 'no WebGL context was given');
    this.gl = gl;
    this.vertexSource = vertexSource;
    const WebGL2 = globalThis.WebGL2RenderingContext;
    this.isWebGL2 = typeof WebGL2 !== 'undefined' && gl instanceof WebGL2;
    /** @type {WebGLShader | null} */
    this.vertexShader = null;
    /** @type {WebGLBuffer | null} */
    this.quad = null;
    /** @type {Set<FloatTarget>} */
    this.targets = new Set();
    /** @type {Set<ComputeProgram>} */
    this.programs = new Set();
  }

  /**
   * Checks float support, including that a float framebuffer is complete, and
   * builds the shared quad. Throws a GlComputeError that says what is missing.
   * @returns {this}
   */
  init() {
    const gl = this.gl;
    if (this.isWebGL2) {
      if (!gl.getExtension('EXT_color_buffer_float')) {
        throw new GlComputeError(
          'NO_FLOAT_TARGET',
          'WebGL 2 without EXT_color_buffer_float: float render targets are unavailable',
        );
      }
    } else if (!gl.getExtension('OES_texture_float')) {
      throw new GlComputeError(
        'NO_FLOAT_TEXTURE',
        'WebGL 1 without OES_texture_float: float textures are unavailable',
      );
    }
    this.vertexShader = this.#compile(gl.VERTEX_SHADER, this.vertexSource, 'quad.vert');
    this.quad = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, this.quad);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, -1, 1, -1, -1, 1, 1, 1]), gl.STATIC_DRAW);

    const probe = this.createTarget(1, 1);
    gl.bindFramebuffer(gl.FRAMEBUFFER, probe.framebuffer);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    this.disposeTarget(probe);
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      throw new GlComputeError(
        'NO_FLOAT_TARGET',
        `an RGBA float framebuffer is incomplete (status 0x${status.toString(16)})`,
      );
    }
    return this;
  }

  /**
   * An RGBA float texture with its framebuffer.
   * @param {number} width
   * @param {number} height
   * @param {Float32Array | null} [data]  width*height*4 floats, row-major from the bottom row
   * @returns {FloatTarget}
   */
  createTarget(width, height, data = null) {
    const gl = this.gl;
    if (data && data.length !== width * height * 4) {
      throw new RangeError(`target data has ${data.length} floats, expected ${width * height * 4}`);
    }
    const texture = /** @type {WebGLTexture} */ (gl.createTexture());
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    const internalFormat = this.isWebGL2
      ? /** @type {WebGL2RenderingContext} */ (gl).RGBA32F
      : gl.RGBA;
    gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, width, height, 0, gl.RGBA, gl.FLOAT, data);
    gl.bindTexture(gl.TEXTURE_2D, null);

    const framebuffer = /** @type {WebGLFramebuffer} */ (gl.createFramebuffer());
    gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);

    const target = { width, height, texture, framebuffer };
    this.targets.add(target);
    return target;
  }

  /**
   * Replaces a target's contents from the CPU.
   * @param {FloatTarget} target
   * @param {Float32Array} data
   */
  upload(target, data) {
    const gl = this.gl;
    gl.bindTexture(gl.TEXTURE_2D, target.texture);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, target.width, target.height, gl.RGBA, gl.FLOAT, data);
    gl.bindTexture(gl.TEXTURE_2D, null);
  }

  /**
   * Compiles and links a fragment shader with the shared quad vertex shader.
   * @param {string} name            for error messages, e.g. the file name
   * @param {string} fragmentSource  GLSL ES 1.00
   * @returns {ComputeProgram}
   */
  createProgram(name, fragmentSource) {
    const gl = this.gl;
    if (!this.vertexShader) throw new Error('GlCompute.init() must be called first');
    const fragment = this.#compile(gl.FRAGMENT_SHADER, fragmentSource, name);
    const program = /** @type {WebGLProgram} */ (gl.createProgram());
    gl.attachShader(program, this.vertexShader);
    gl.attachShader(program, fragment);
    gl.bindAttribLocation(program, 0, 'aPosition');
    gl.linkProgram(program);
    gl.deleteShader(fragment);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program);
      gl.deleteProgram(program);
      throw new GlComputeError('PROGRAM_LINK', `${name}: link failed: ${log}`);
    }
    const compiled = { name, program, uniforms: new Map() };
    this.programs.add(compiled);
    return compiled;
  }

  /**
   * Draws one full-screen pass of `program` into `target`. Never pass the target
   * as one of its own samplers: WebGL forbids the feedback loop.
   * @param {ComputeProgram} program
   * @param {FloatTarget} target
   * @param {Record<string, UniformValue>} [uniforms]
   */
  run(program, target, uniforms = {}) {
    const gl = this.gl;
    gl.useProgram(program.program);
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
    gl.viewport(0, 0, target.width, target.height);
    gl.disable(gl.DEPTH_TEST);
    gl.disable(gl.BLEND);
    gl.disable(gl.SCISSOR_TEST);

    let unit = 0;
    for (const name of Object.keys(uniforms)) {
      const value = uniforms[name];
      const location = this.#uniform(program, name);
      if (location === null) continue; // optimised away by the compiler
      if (typeof value === 'number') gl.uniform1f(location, value);
      else if (isTarget(value)) {
        if (value === target) {
          throw new Error(`${program.name}: ${name} samples the target it writes`);
        }
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(gl.TEXTURE_2D, value.texture);
        gl.uniform1i(location, unit);
        unit += 1;
      } else if (value.length === 2) gl.uniform2fv(location, value);
      else if (value.length === 3) gl.uniform3fv(location, value);
      else if (value.length === 4) gl.uniform4fv(location, value);
      else if (value.length === 16) gl.uniformMatrix4fv(location, false, value);
      else throw new TypeError(`${program.name}: uniform ${name} has ${value.length} components`);
    }
    const resolution = this.#uniform(program, 'uResolution');
    if (resolution !== null && !('uResolution' in uniforms)) {
      gl.uniform2f(resolution, target.width, target.height);
    }

    gl.bindBuffer(gl.ARRAY_BUFFER, this.quad);
    gl.enableVertexAttribArray(0);
    gl.vertexAttribPointer(0, 2, gl.FLOAT, false, 0, 0);
    gl.drawArrays(gl.TRIANGLE_STRIP, 0, 4);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  }

  /**
   * Reads a target back as floats.
   * @param {FloatTarget} target
   * @param {Float32Array} [out]  reused when given
   * @returns {Float32Array}
   */
  read(target, out = new Float32Array(target.width * target.height * 4)) {
    const gl = this.gl;
    gl.bindFramebuffer(gl.FRAMEBUFFER, target.framebuffer);
    gl.readPixels(0, 0, target.width, target.height, gl.RGBA, gl.FLOAT, out);
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    return out;
  }

  /** @param {FloatTarget} target */
  disposeTarget(target) {
    this.gl.deleteFramebuffer(target.framebuffer);
    this.gl.deleteTexture(target.texture);
    this.targets.delete(target);
  }

  /** Frees every texture, framebuffer, program and buffer this runner made. */
  dispose() {
    const gl = this.gl;
    for (const target of [...this.targets]) this.disposeTarget(target);
    for (const { program } of this.programs) gl.deleteProgram(program);
    this.programs.clear();
    if (this.vertexShader) gl.deleteShader(this.vertexShader);
    if (this.quad) gl.deleteBuffer(this.quad);
    this.vertexShader = null;
    this.quad = null;
  }

  /**
   * @param {number} type
   * @param {string} source
   * @param {string} name
   */
  #compile(type, source, name) {
    const gl = this.gl;
    const shader = /** @type {WebGLShader} */ (gl.createShader(type));
    gl.shaderSource(shader, source);
    gl.compileShader(shader);
    if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
      const log = gl.getShaderInfoLog(shader);
      gl.deleteShader(shader);
      throw new GlComputeError('SHADER_COMPILE', `${name}: compile failed: ${log}`);
    }
    return shader;
  }

  /**
   * @param {ComputeProgram} program
   * @param {string} name
   */
  #uniform(program, name) {
    if (!program.uniforms.has(name)) {
      program.uniforms.set(name, this.gl.getUniformLocation(program.program, name));
    }
    return /** @type {WebGLUniformLocation | null} */ (program.uniforms.get(name));
  }
}

/**
 * @param {UniformValue} value
 * @returns {value is FloatTarget}
 */
function isTarget(value) {
  return typeof value === 'object' && value !== null && 'framebuffer' in value;
}
