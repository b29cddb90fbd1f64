/**
 * GPU time per frame from EXT_disjoint_timer_query_webgl2, where the browser has it.
 * Queries are asynchronous: each frame begins one and later frames collect the results,
 * so the reading lags a frame or two. Results from a disjoint period (the GPU was
 * interrupted) are dropped.
 */
export class GpuTimer {
  /** @param {WebGL2RenderingContext} gl */
  constructor(gl) {
    this.gl = gl;
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
    /** @type {WebGLQuery[]} */
    this.pending = [];
    /** @type {WebGLQuery[]} */
    this.free = [];
    /** @type {WebGLQuery | null} */
    this.active = null;
    /** Latest GPU time of one frame [ms], or null before the first result. @type {number | null} */
    this.lastMs = null;
  }

  get available() {
    return !!this.ext;
  }

  begin() {
    if (!this.ext || this.active) return;
    const query = this.free.pop() ?? this.gl.createQuery();
    if (!query) return;
    this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, query);
    this.active = query;
  }

  end() {
    if (!this.ext || !this.active) return;
    this.gl.endQuery(this.ext.TIME_ELAPSED_EXT);
    this.pending.push(this.active);
    this.active = null;
    this.#collect();
  }

  #collect() {
    const gl = this.gl;
    const disjoint = gl.getParameter(this.ext.GPU_DISJOINT_EXT);
    while (this.pending.length > 0) {
      const query = this.pending[0];
      if (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) break;
      const ns = gl.getQueryParameter(query, gl.QUERY_RESULT);
      if (!disjoint) this.lastMs = ns / 1e6;
      this.free.push(/** @type {WebGLQuery} */ (this.pending.shift()));
    }
  }

  dispose() {
    for (const query of [...this.pending, ...this.free]) this.gl.deleteQuery(query);
    if (this.active) this.gl.deleteQuery(this.active);
    this.pending = [];
    this.free = [];
    this.active = null;
  }
}
