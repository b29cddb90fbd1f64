/**
 * The game screen's flag banner: the hole number and the course name printed on a
 * simulated cloth that blows in the level's wind. See docs/flag.md, "The banner".
 *
 *   const banner = mountFlagBanner(container, { holeNumber: 3, courseName: 'Classic', wind });
 *   banner.update({ holeNumber: 4 });   // any subset of the options
 *   banner.dispose();
 *
 * It fills `container` (give the container a size) with one canvas, marked
 * data-testid="flag-canvas" and data-mode: gpu-float (the cloth on the GPU with float
 * render targets), else gpu-half (half-float targets), else static (a drawn banner: when
 * WebGL 2 or both kinds of float render targets are missing, the shaders cannot load,
 * or the context is lost). It never runs the CPU cloth. It pauses while off screen.
 */
import { WebGLRenderer } from 'three';
import { resolveParams } from '@shared/flag/params.js';
import { BANNER_FRAMING as FRAMING, BANNER_GRID, BANNER_HEADING } from './banner-framing.js';
import { bannerWind } from './banner-wind.js';
import { clothCanvas, drawBanner } from './banner-art.js';
import { chooseBannerMode, probeFlagSupport } from './capabilities.js';
import { fetchFlagShaders, FlagRuntime } from './flag-runtime.js';
import { FlagView } from './flag-view.js';

export { bannerWind };

/**
 * @typedef {import('./banner-wind.js').BannerWind} BannerWind
 */

/**
 * @param {HTMLCanvasElement} canvas
 */
function fillContainer(canvas) {
  canvas.style.display = 'block';
  canvas.style.width = '100%';
  canvas.style.height = '100%';
}

/**
 * The static banner: the same art on a pole, with a fixed wave, on a 2D canvas.
 * @param {HTMLCanvasElement} canvas
 * @param {HTMLCanvasElement} art
 * @param {boolean} mirrored
 */
function drawStatic(canvas, art, mirrored) {
  const dpr = Math.min(2, globalThis.devicePixelRatio || 1);
  const width = Math.max(1, Math.round((canvas.clientWidth || 300) * dpr));
  const height = Math.max(1, Math.round((canvas.clientHeight || 100) * dpr));
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  if (!ctx) return;
  ctx.clearRect(0, 0, width, height);
  const clothH = height * 0.62;
  const clothW = Math.min(width * 0.8, clothH * (art.width / art.height));
  const poleW = Math.max(2, clothH * 0.04);
  const total = poleW + clothW;
  const left = (width - total) / 2;
  const top = height * 0.14;
  ctx.save();
  if (mirrored) {
    ctx.translate(width, 0);
    ctx.scale(-1, 1);
  }
  ctx.fillStyle = '#d9d4c7';
  ctx.fillRect(left, top - poleW, poleW, height - top + poleW);
  ctx.fillStyle = '#e0b43c';
  ctx.beginPath();
  ctx.arc(left + poleW / 2, top - poleW, poleW * 0.9, 0, 2 * Math.PI);
  ctx.fill();
  // A still wave: vertical strips of the art, each shifted a little, then one smooth
  // shading gradient that follows the slope of the wave.
  const strips = 48;
  const waveAt = (/** @type {number} */ u) => Math.sin(u * Math.PI * 2.2) * clothH * 0.04 * u;
  for (let s = 0; s < strips; s += 1) {
    const u = s / strips;
    const sx = (art.width * s) / strips;
    const dx = left + poleW + clothW * u;
    const sw = art.width / strips + 1;
    ctx.drawImage(art, sx, 0, sw, art.height, dx, top + waveAt(u), clothW / strips + 1, clothH);
  }
  const shade = ctx.createLinearGradient(left + poleW, 0, left + poleW + clothW, 0);
  for (let s = 0; s <= 16; s += 1) {
    const u = s / 16;
    shade.addColorStop(u, `rgba(0, 0, 0, ${0.14 * (1 + Math.cos(u * Math.PI * 2.2))})`);
  }
  ctx.globalCompositeOperation = 'source-atop';
  ctx.fillStyle = shade;
  ctx.fillRect(left + poleW, 0, clothW + 1, height);
  ctx.restore();
}

/**
 * Mounts the banner in `container`.
 * @param {HTMLElement} container
 * @param {{ holeNumber?: number | string | null, courseName?: string | null, wind?: BannerWind, mode?: 'auto' | 'static' }} [options]
 *   mode 'static' forces the fallback (the GPU cloth is the default)
 * @returns {{ readonly canvas: HTMLCanvasElement, readonly mode: string, ready: Promise<string>,
 *   update(options: { holeNumber?: number | string | null, courseName?: string | null, wind?: BannerWind }): void,
 *   dispose(): void }}
 */
export function mountFlagBanner(container, options = {}) {
  let info = {
    holeNumber: options.holeNumber ?? null,
    courseName: options.courseName ?? null,
    wind: options.wind,
  };
  let wind = bannerWind(info.wind, BANNER_HEADING);
  const baseParams = resolveParams({ ...BANNER_GRID });
  const art = clothCanvas(baseParams);
  drawBanner(art, { ...info, mirrored: wind.mirrored });

  let disposed = false;
  /** @type {string} */
  let mode = 'static';
  let canvas = document.createElement('canvas');
  /** @type {(() => void) | null} */
  let teardown = null;

  /** @param {HTMLCanvasElement} next @param {string} nextMode */
  function place(next, nextMode) {
    next.dataset.testid = 'flag-canvas';
    next.dataset.mode = nextMode;
    next.setAttribute('role', 'img');
    next.setAttribute('aria-label', label());
    fillContainer(next);
    if (canvas.parentNode === container) container.replaceChild(next, canvas);
    else container.appendChild(next);
    canvas = next;
    mode = nextMode;
  }

  function label() {
    const parts = [];
    if (info.holeNumber !== null && info.holeNumber !== '') parts.push(`Hole ${info.holeNumber}`);
    if (info.courseName) parts.push(String(info.courseName));
    return parts.length > 0 ? parts.join(', ') : 'Flag';
  }

  function showStatic() {
    teardown?.();
    teardown = null;
    const next = document.createElement('canvas');
    place(next, 'static');
    const redraw = () => drawStatic(next, art, wind.mirrored);
    redraw();
    const observer = new ResizeObserver(redraw);
    observer.observe(container);
    teardown = () => observer.disconnect();
    staticRedraw = redraw;
  }
  /** @type {(() => void) | null} */
  let staticRedraw = null;
  /** @type {((next: typeof info, windChanged: boolean) => void) | null} */
  let gpuUpdate = null;

  /** @param {Record<string, string>} sources @param {'gpu-float' | 'gpu-half'} gpuMode */
  function startGpu(sources, gpuMode) {
    const next = document.createElement('canvas');
    fillContainer(next);
    const renderer = new WebGLRenderer({ canvas: next, antialias: true, alpha: true });
    renderer.setPixelRatio(Math.min(2, globalThis.devicePixelRatio || 1));
    renderer.setClearColor(0x000000, 0);
    let params = resolveParams({ ...BANNER_GRID, windMPerS: wind.windMPerS, gust: wind.gust });
    const runtime = new FlagRuntime({
      renderer,
      sources,
      params,
      mode: gpuMode,
      integrator: 'nsv',
    });
    const viewOptions = () => ({
      canvas: art,
      background: null,
      mirrored: wind.mirrored,
      poleBelowM: 0.25,
      fovDeg: FRAMING.fovDeg,
    });
    let view = new FlagView(sources, params, viewOptions());
    // A short pre-roll, so the first frame shows a flag already in the wind.
    for (let k = 0; k < 12; k += 1) runtime.frame(1 / 60);
    place(next, gpuMode);

    let visible = true;
    let frameId = 0;
    let last = performance.now();
    const size = () => {
      const width = Math.max(1, next.clientWidth);
      const height = Math.max(1, next.clientHeight);
      renderer.setSize(width, height, false);
      view.frame({
        aspect: width / height,
        spanM: params.widthM * FRAMING.span,
        heightSpanM: params.heightM * FRAMING.heightSpan,
      });
    };
    const resizeObserver = new ResizeObserver(size);
    resizeObserver.observe(container);
    const intersection = new IntersectionObserver((entries) => {
      visible = entries.some((e) => e.isIntersecting);
    });
    intersection.observe(container);
    size();

    const tick = (/** @type {number} */ now) => {
      frameId = requestAnimationFrame(tick);
      const dt = Math.min((now - last) / 1000, 1 / 30);
      last = now;
      if (!visible || dt <= 0) return;
      runtime.frame(dt);
      const t = runtime.textures();
      view.setState(t.position, t.normal);
      view.render(renderer);
    };
    const t = runtime.textures();
    view.setState(t.position, t.normal);
    view.render(renderer);
    frameId = requestAnimationFrame(tick);

    const onLost = (/** @type {Event} */ event) => {
      event.preventDefault();
      showStatic();
    };
    next.addEventListener('webglcontextlost', onLost);

    gpuUpdate = (nextInfo, windChanged) => {
      if (windChanged) {
        const mirroredBefore = view.scene.scale.x < 0;
        params = resolveParams({ ...BANNER_GRID, windMPerS: wind.windMPerS, gust: wind.gust });
        runtime.setParams(params);
        if (mirroredBefore !== wind.mirrored) {
          view.dispose();
          view = new FlagView(sources, params, viewOptions());
          size();
        }
      }
      view.refreshTexture();
      next.setAttribute('aria-label', label());
    };
    teardown = () => {
      cancelAnimationFrame(frameId);
      resizeObserver.disconnect();
      intersection.disconnect();
      next.removeEventListener('webglcontextlost', onLost);
      runtime.dispose();
      view.dispose();
      renderer.dispose();
      gpuUpdate = null;
    };
  }

  const wanted = options.mode === 'static' ? 'static' : chooseBannerMode(probeFlagSupport());
  showStatic();
  const ready =
    wanted === 'gpu-float' || wanted === 'gpu-half'
      ? fetchFlagShaders()
          .then((sources) => {
            if (disposed) return mode;
            startGpu(sources, wanted);
            staticRedraw = null;
            return mode;
          })
          .catch((err) => {
            console.warn(`flag banner: falling back to the static banner: ${err.message}`);
            if (!disposed) showStatic();
            return mode;
          })
      : Promise.resolve(mode);

  return {
    get canvas() {
      return canvas;
    },
    get mode() {
      return mode;
    },
    ready,
    update(next) {
      if (disposed) return;
      const windChanged = 'wind' in next;
      info = { ...info, ...next };
      if (windChanged) wind = bannerWind(info.wind, BANNER_HEADING);
      drawBanner(art, { ...info, mirrored: wind.mirrored });
      canvas.setAttribute('aria-label', label());
      if (gpuUpdate) gpuUpdate(info, windChanged);
      else staticRedraw?.();
    },
    dispose() {
      if (disposed) return;
      disposed = true;
      teardown?.();
      teardown = null;
      canvas.remove();
    },
  };
}
