/**
 * The flagstick at the cup: a pole standing at the cup's centre and a small cloth on it,
 * blowing in the hole's wind. The cloth is the flag's own model (shared/flag, the same
 * FlagSimulation as the banner over the game, on the CPU backend, on a grid of 7 x 5), in
 * the same wind through the same rule (bannerWind), so the two flags fly to the same side.
 *
 * It is drawn in the course's SVG as a flag seen standing up: an oblique projection of the
 * cloth (x to the side, y up, z, toward the viewer, a little down and to the right), each
 * face shaded by its normal as flag.frag shades the banner. Its size is in screen pixels,
 * like the ball labels, and on a turned course it is turned back, so it stands up on
 * screen. The pole's foot is the cup's centre. Under prefers-reduced-motion: reduce the
 * cloth stands still in a steady pose; while the page is hidden nothing is stepped.
 *
 *   const stick = mountFlagstick(view);   // view: createCourseView's, with its flagLayer
 *   stick.setWind(level.settings.wind);   // it shows once the wind is known
 *   stick.frame(performance.now());       // once per animation frame
 *   stick.dispose();
 */
import { resolveParams } from '@shared/flag/params.js';
import { planFrame } from '@shared/flag/stability.js';
import { FlagSimulation } from '@shared/flag/simulation.js';
import { createCpuBackend } from '@shared/flag/cpu-backend.js';
import { bannerWind } from '../flag/banner-wind.js';
import { s } from '../ui/dom.js';

/**
 * The cloth's grid: 35 particles, 9 to 10 NSV substeps at 60 fps. Measured in Chromium
 * (docs/client.md, "The flagstick"): stepping 0.045 ms a frame, stepping and drawing
 * 0.16 ms; the banner's 24 x 16 would need about 0.8 ms on the CPU, which is why it runs
 * on the GPU.
 */
const GRID = { cols: 7, rows: 5 };
/** Screen pixels per metre of cloth: the 1.5 m x 1 m flag is 21 x 14 px. */
const PX_PER_M = 14;
/** The pole below the cloth's lower edge [m]: the pole stands 2.4 m, 34 px. */
const POLE_BELOW_M = 1.3;
/** The pole above the cloth's top [m]. */
const POLE_ABOVE_M = 0.08;
/**
 * The oblique projection: a metre toward the viewer (+z) moves a point OBLIQUE_X to the
 * right and OBLIQUE_Y down the screen (the course is seen from above, so what is nearer
 * the viewer is lower on the screen, as the wind's 90° is down the page).
 */
const OBLIQUE_X = 0.2;
const OBLIQUE_Y = 0.45;
/** The light, in the flag's frame (x away from the pole, y up, z toward the viewer), unit. */
const LIGHT = (() => {
  const l = [0.35, 0.55, 0.76];
  const n = Math.hypot(...l);
  return l.map((c) => c / n);
})();
/** Share of the light every side gets (flag.frag's uAmbient). */
const AMBIENT = 0.4;
/** The cloth's colour, the banner's red (banner-art.js), as 0-255 RGB. */
const CLOTH_RGB = [200, 16, 46];
/** A frame longer than this (a stall, a tab coming back) is simulated as this long [s]. */
const MAX_FRAME_S = 1 / 30;
/** Frames of 1/60 s simulated when the wind is set, so the cloth starts in the wind. */
const PRE_ROLL_FRAMES = 30;

/** Steps of brightness between the ambient share and full light. */
const SHADES = 24;
/** The fill of each step of light, 0 (ambient only) to SHADES (full light): made once. */
const SHADE_FILLS = Array.from({ length: SHADES + 1 }, (_, n) => {
  const shade = AMBIENT + ((1 - AMBIENT) * n) / SHADES;
  return `rgb(${CLOTH_RGB.map((c) => Math.round(c * shade)).join(',')})`;
});

/** @param {number} v  rounded to a tenth of a pixel, for the path data */
const tenth = (v) => Math.round(v * 10) / 10;

const REDUCED_MOTION = '(prefers-reduced-motion: reduce)';

/**
 * The wind as the flagstick flies in it: the level's wind (directionDeg clockwise from the
 * page's +x, 90 down the page, as levels.md says) through bannerWind, turned with the
 * course when the course is turned a quarter turn on screen (rotate(90) takes the page's
 * direction d to d + 90 on screen), so the cloth flies where the wind blows on screen.
 * @param {import('../flag/banner-wind.js').BannerWind} wind
 * @param {boolean} rotated
 */
export function flagstickWind(wind, rotated) {
  if (rotated && wind && typeof wind === 'object' && 'speedMps' in wind) {
    return bannerWind({ ...wind, directionDeg: (wind.directionDeg ?? 0) + 90 });
  }
  return bannerWind(wind);
}

/**
 * Where a cloth point is drawn, in screen pixels from the pole's foot (y down).
 * @param {number} x  metres from the pole, along the fly
 * @param {number} y  metres up from the cloth's lower edge at rest
 * @param {number} z  metres toward the viewer
 * @param {number} side  1, or -1 for a cloth mirrored to fly to the left
 * @param {Float32Array} out  written at [k, k + 1]
 * @param {number} k
 */
export function projectPoint(x, y, z, side, out, k) {
  out[k] = PX_PER_M * (side * x + OBLIQUE_X * z);
  out[k + 1] = PX_PER_M * (-(y + POLE_BELOW_M) + OBLIQUE_Y * z);
}

/**
 * @param {{ svg: SVGSVGElement, flagLayer: SVGGElement, level: { cup: { x: number, y: number } },
 *   readonly fit: { rotated: boolean }, readonly scale: number }} view  the course view (scale:
 *   screen px per scene unit as drawn, the zoom included)
 */
export function mountFlagstick(view) {
  const { cols, rows } = GRID;
  const faces = (cols - 1) * (rows - 1);
  const { cup } = view.level;
  const poleTopPx = -PX_PER_M * (POLE_BELOW_M + 1 + POLE_ABOVE_M);

  const clothPaths = Array.from({ length: faces }, () =>
    s('path', { class: 'flagstick-face', 'stroke-width': '0.5', 'stroke-linejoin': 'round' }),
  );
  const cloth = s(
    'g',
    { class: 'flagstick-cloth', 'data-testid': 'flagstick-cloth' },
    ...clothPaths,
  );
  const pole = s('line', {
    class: 'flagstick-pole',
    'data-testid': 'flagstick-pole',
    x1: 0,
    y1: 0,
    x2: 0,
    y2: poleTopPx,
    stroke: '#f4f1e8',
    'stroke-width': '1.6',
    'stroke-linecap': 'round',
  });
  const poleShadow = s('line', {
    x1: 0,
    y1: 0,
    x2: 0,
    y2: poleTopPx,
    stroke: 'rgba(0, 0, 0, 0.45)',
    'stroke-width': '3.2',
    'stroke-linecap': 'round',
  });
  const knob = s('circle', { cx: 0, cy: poleTopPx, r: 1.6, fill: '#e0b43c' });
  const group = s(
    'g',
    {
      class: 'flagstick',
      'data-testid': 'flagstick',
      'aria-hidden': 'true',
      'pointer-events': 'none',
      visibility: 'hidden',
    },
    poleShadow,
    pole,
    cloth,
    knob,
  );
  view.flagLayer.append(group);

  /** @type {FlagSimulation | null} */
  let sim = null;
  /** The longest step that is stable in every shape the cloth takes [s] (stability.js). */
  let maxStepS = 1 / 60;
  let side = 1;
  /** @type {import('../flag/banner-wind.js').BannerWind} */
  let levelWind;
  let windKnown = false;
  let lastMs = /** @type {number | null} */ (null);
  let fitKey = '';
  let steps = 0;
  let disposed = false;
  const motion = globalThis.matchMedia?.(REDUCED_MOTION);
  let still = !!motion?.matches;

  // Read-back and drawing scratch: positions and normals (RGBA per particle, as the
  // textures), the projected points (x, y per particle), the faces' draw order.
  const positions = new Float32Array(cols * rows * 4);
  const normals = new Float32Array(cols * rows * 4);
  const points = new Float32Array(cols * rows * 2);
  const depth = new Float32Array(faces);
  const order = Array.from({ length: faces }, (_, f) => f);
  /** The fill last set on each path. @type {string[]} */
  const fills = new Array(faces).fill('');
  /** The path data each face's path was last given. */
  const paths = new Array(faces).fill('');
  const byDepth = (/** @type {number} */ a, /** @type {number} */ b) => depth[a] - depth[b];

  /** Builds the cloth in the wind for the course's current turn, and draws it. */
  function start() {
    const { rotated } = view.fit;
    const wind = flagstickWind(levelWind, rotated);
    side = wind.mirrored ? -1 : 1;
    // Still: a steady pose in the mean wind, without gusts.
    const gust = still ? 0 : wind.gust;
    const params = resolveParams({ ...GRID, windMPerS: wind.windMPerS, gust });
    maxStepS = planFrame('nsv', params, 1 / 60).stepS;
    sim?.dispose();
    sim = new FlagSimulation(createCpuBackend(), params, { integrator: 'nsv' });
    for (let k = 0; k < PRE_ROLL_FRAMES; k += 1) advance(1 / 60);
    draw();
    group.dataset.side = side < 0 ? 'left' : 'right';
    group.setAttribute('visibility', 'visible');
  }

  /** @param {number} dtS */
  function advance(dtS) {
    if (!sim) return;
    const substeps = Math.max(1, Math.ceil(dtS / maxStepS));
    sim.advance(dtS, substeps);
    steps += substeps;
  }

  function place() {
    const { scale } = view;
    const { rotated } = view.fit;
    const key = `${scale} ${rotated}`;
    if (key === fitKey) return false;
    const turnChanged = fitKey !== '' && fitKey.endsWith(String(!rotated));
    fitKey = key;
    // Screen pixels inside the group, upright on a turned course (as the ball labels).
    group.setAttribute(
      'transform',
      `translate(${cup.x} ${cup.y})${rotated ? ' rotate(-90)' : ''} scale(${1 / scale})`,
    );
    return turnChanged;
  }

  /**
   * The c-th corner (0 to 3, around the face) of the face whose first corner is p00.
   * @param {number} p00 @param {number} c
   */
  function corner(p00, c) {
    return c === 0 ? p00 : c === 1 ? p00 + 1 : c === 2 ? p00 + cols + 1 : p00 + cols;
  }

  function draw() {
    if (!sim) return;
    sim.computeNormals();
    sim.readPositions(positions);
    sim.readNormals(normals);
    for (let p = 0; p < cols * rows; p += 1) {
      const x = positions[4 * p];
      const y = positions[4 * p + 1];
      const z = positions[4 * p + 2];
      if (!Number.isFinite(x + y + z)) {
        // Never expected within the lab's limits (stability.js); if it ever happens, the
        // flag starts again rather than drawing NaN.
        start();
        return;
      }
      projectPoint(x, y, z, side, points, 2 * p);
    }
    // Painter's order: the viewer looks along -(-OBLIQUE_X side, OBLIQUE_Y, 1) (the
    // direction the projection flattens), so a face's depth toward the viewer is its
    // centre dotted with that direction; the farthest faces are drawn first.
    for (let j = 0; j < rows - 1; j += 1) {
      for (let i = 0; i < cols - 1; i += 1) {
        let d = 0;
        for (let c = 0; c < 4; c += 1) {
          const p = corner(j * cols + i, c);
          d += -OBLIQUE_X * side * positions[4 * p] + OBLIQUE_Y * positions[4 * p + 1];
          d += positions[4 * p + 2];
        }
        depth[j * (cols - 1) + i] = d;
      }
    }
    order.sort(byDepth);
    for (let k = 0; k < faces; k += 1) {
      const f = order[k];
      const i = f % (cols - 1);
      const j = (f - i) / (cols - 1);
      // Two-sided diffuse light from the mean of the corners' normals (flag.frag's
      // ambient + (1 - ambient) |n . l|); the light turns with a mirrored cloth.
      let nx = 0;
      let ny = 0;
      let nz = 0;
      let d = '';
      for (let c = 0; c < 4; c += 1) {
        const p = corner(j * cols + i, c);
        nx += normals[4 * p];
        ny += normals[4 * p + 1];
        nz += normals[4 * p + 2];
        d += `${d ? 'L' : 'M'}${tenth(points[2 * p])} ${tenth(points[2 * p + 1])}`;
      }
      const length = Math.hypot(nx, ny, nz) || 1;
      const lit = Math.abs((nx * LIGHT[0] * side + ny * LIGHT[1] + nz * LIGHT[2]) / length);
      // SHADES steps of light: a face's colour changes (and is set) less often than it moves.
      const fill = SHADE_FILLS[Math.min(SHADES, Math.round(lit * SHADES))];
      const path = clothPaths[k];
      d += 'Z';
      if (paths[k] !== d) {
        paths[k] = d;
        path.setAttribute('d', d);
      }
      if (fills[k] !== fill) {
        fills[k] = fill;
        path.setAttribute('fill', fill);
        path.setAttribute('stroke', fill); // the same colour over the seams between faces
      }
    }
    group.dataset.steps = String(steps);
  }

  const onMotionChange = () => {
    still = !!motion?.matches;
    if (windKnown) start();
  };
  motion?.addEventListener?.('change', onMotionChange);
  place();

  return {
    /** The hole's wind (the level's settings.wind, or undefined for the default): shows the flag. */
    setWind(/** @type {import('../flag/banner-wind.js').BannerWind} */ wind) {
      if (disposed) return;
      levelWind = wind;
      windKnown = true;
      start();
    },

    /**
     * One animation frame: follows the course's fit, steps the cloth by the time since
     * the last frame (at most MAX_FRAME_S) and draws it.
     * @param {number} nowMs  performance.now()
     */
    frame(nowMs) {
      if (disposed || !windKnown) return;
      if (place()) start(); // the course turned: so did the wind on screen
      const dtS = lastMs === null ? 0 : Math.min((nowMs - lastMs) / 1000, MAX_FRAME_S);
      lastMs = nowMs;
      if (still || dtS <= 0 || globalThis.document?.hidden) return;
      advance(dtS);
      draw();
    },

    dispose() {
      disposed = true;
      motion?.removeEventListener?.('change', onMotionChange);
      sim?.dispose();
      sim = null;
      group.remove();
    },
  };
}
