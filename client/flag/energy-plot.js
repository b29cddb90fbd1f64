/**
 * A scrolling plot of the flag's mechanical energy (shared/flag/energy.js) on a 2D
 * canvas: total and kinetic energy over the last `windowS` seconds of simulated time,
 * with the vertical scale fitted to what is shown.
 */
export class EnergyPlot {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {{ windowS?: number }} [options]
   */
  constructor(canvas, { windowS = 10 } = {}) {
    this.canvas = canvas;
    this.windowS = windowS;
    /** @type {{ tS: number, total: number, kinetic: number }[]} */
    this.samples = [];
  }

  /** @param {number} tS @param {{ total: number, kinetic: number }} energy */
  add(tS, { total, kinetic }) {
    const last = this.samples[this.samples.length - 1];
    if (last && tS < last.tS) this.samples = []; // the flag was reset
    this.samples.push({ tS, total, kinetic });
    while (this.samples.length > 2 && this.samples[0].tS < tS - this.windowS) this.samples.shift();
  }

  clear() {
    this.samples = [];
  }

  draw() {
    const { canvas } = this;
    const ctx = canvas.getContext('2d');
    if (!ctx) return;
    const dpr = globalThis.devicePixelRatio || 1;
    const width = Math.max(1, Math.round(canvas.clientWidth * dpr));
    const height = Math.max(1, Math.round(canvas.clientHeight * dpr));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    ctx.clearRect(0, 0, width, height);
    ctx.font = `${11 * dpr}px system-ui, sans-serif`;
    ctx.fillStyle = '#cfd8d2';
    const finite = this.samples.filter(
      (s) => Number.isFinite(s.total) && Number.isFinite(s.kinetic),
    );
    if (finite.length < 2) {
      ctx.fillText('energy: collecting…', 6 * dpr, 14 * dpr);
      return;
    }
    let lo = Infinity;
    let hi = -Infinity;
    for (const s of finite) {
      lo = Math.min(lo, s.total, s.kinetic);
      hi = Math.max(hi, s.total, s.kinetic);
    }
    const pad = (hi - lo) * 0.1 || Math.abs(hi) * 0.1 || 1e-6;
    lo -= pad;
    hi += pad;
    const t1 = finite[finite.length - 1].tS;
    const t0 = t1 - this.windowS;
    const left = 44 * dpr;
    const x = (/** @type {number} */ t) =>
      left + ((t - t0) / this.windowS) * (width - left - 4 * dpr);
    const y = (/** @type {number} */ e) =>
      height - 4 * dpr - ((e - lo) / (hi - lo)) * (height - 20 * dpr);
    ctx.strokeStyle = 'rgba(255,255,255,0.15)';
    ctx.beginPath();
    ctx.moveTo(left, y(lo));
    ctx.lineTo(width, y(lo));
    ctx.stroke();
    for (const [key, colour] of /** @type {const} */ ([
      ['total', '#f2c14e'],
      ['kinetic', '#7fc8f8'],
    ])) {
      ctx.strokeStyle = colour;
      ctx.lineWidth = 1.5 * dpr;
      ctx.beginPath();
      finite.forEach((s, k) =>
        k === 0 ? ctx.moveTo(x(s.tS), y(s[key])) : ctx.lineTo(x(s.tS), y(s[key])),
      );
      ctx.stroke();
    }
    ctx.fillStyle = '#cfd8d2';
    ctx.fillText(`${hi.toPrecision(3)} J`, 2 * dpr, 14 * dpr);
    ctx.fillText(`${lo.toPrecision(3)} J`, 2 * dpr, height - 6 * dpr);
    ctx.fillStyle = '#f2c14e';
    ctx.fillText('total', left + 4 * dpr, 12 * dpr);
    ctx.fillStyle = '#7fc8f8';
    ctx.fillText('kinetic', left + 40 * dpr, 12 * dpr);
  }
}
