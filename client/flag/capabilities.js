/**
 * What this browser offers the flag, probed once on a throwaway canvas:
 *   webgl2            a WebGL 2 context (three.js needs it)
 *   floatTargets      RGBA32F render targets (EXT_color_buffer_float), checked complete
 *   halfFloatTargets  RGBA16F render targets (EXT_color_buffer_float or _half_float)
 *   timerQuery        EXT_disjoint_timer_query_webgl2, for GPU time per frame
 * and which backend that makes best for the lab: gpu-float, then gpu-half, then cpu (the
 * CPU reference drawn by WebGL 2), then static (no WebGL 2 at all). The game banner
 * skips the CPU cloth (chooseBannerMode).
 */

/** @typedef {'gpu-float' | 'gpu-half' | 'cpu' | 'static'} FlagMode */

/**
 * @param {WebGL2RenderingContext} gl
 * @param {number} internalFormat
 * @param {number} type
 */
function targetComplete(gl, internalFormat, type) {
  const texture = gl.createTexture();
  const framebuffer = gl.createFramebuffer();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, internalFormat, 2, 2, 0, gl.RGBA, type, null);
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  const complete = gl.checkFramebufferStatus(gl.FRAMEBUFFER) === gl.FRAMEBUFFER_COMPLETE;
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.bindTexture(gl.TEXTURE_2D, null);
  gl.deleteFramebuffer(framebuffer);
  gl.deleteTexture(texture);
  return complete;
}

/**
 * @returns {{ webgl2: boolean, floatTargets: boolean, halfFloatTargets: boolean, timerQuery: boolean, renderer: string, best: FlagMode }}
 */
export function probeFlagSupport() {
  const canvas = document.createElement('canvas');
  const gl = /** @type {WebGL2RenderingContext | null} */ (canvas.getContext('webgl2'));
  if (!gl) {
    return {
      webgl2: false,
      floatTargets: false,
      halfFloatTargets: false,
      timerQuery: false,
      renderer: 'none',
      best: 'static',
    };
  }
  const colorBufferFloat = !!gl.getExtension('EXT_color_buffer_float');
  const colorBufferHalf = colorBufferFloat || !!gl.getExtension('EXT_color_buffer_half_float');
  const floatTargets = colorBufferFloat && targetComplete(gl, gl.RGBA32F, gl.FLOAT);
  const halfFloatTargets = colorBufferHalf && targetComplete(gl, gl.RGBA16F, gl.HALF_FLOAT);
  const timerQuery = !!gl.getExtension('EXT_disjoint_timer_query_webgl2');
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = String(
    gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER) ?? 'unknown',
  );
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  /** @type {FlagMode} */
  const best = floatTargets ? 'gpu-float' : halfFloatTargets ? 'gpu-half' : 'cpu';
  return { webgl2: true, floatTargets, halfFloatTargets, timerQuery, renderer, best };
}

/**
 * The game banner's mode: the cloth on the GPU with float render targets, else with
 * half-float ones, else the static banner. Unlike the lab it never runs the CPU cloth:
 * the game's main thread is for the ball replay.
 * @param {ReturnType<typeof probeFlagSupport>} support
 * @returns {'gpu-float' | 'gpu-half' | 'static'}
 */
export function chooseBannerMode(support) {
  return support.best === 'cpu'
    ? 'static'
    : /** @type {'gpu-float' | 'gpu-half' | 'static'} */ (support.best);
}

/**
 * The lab's mode: the one asked for if the browser can, else the best it can.
 * @param {ReturnType<typeof probeFlagSupport>} support
 * @param {FlagMode | 'auto'} wanted
 * @returns {FlagMode}
 */
export function chooseMode(support, wanted) {
  if (!support.webgl2) return 'static';
  if (wanted === 'gpu-float' && support.floatTargets) return 'gpu-float';
  if (wanted === 'gpu-half' && support.halfFloatTargets) return 'gpu-half';
  if (wanted === 'cpu') return 'cpu';
  return support.best;
}
