/**
 * The banner's cloth stays inside its canvas (issue 15: "never cut off"). The real cloth
 * model runs on the CPU reference with the banner's own grid and wind rule, in the
 * strongest wind the banner allows and gusts of 1, for every heading a level may give.
 * Each particle is projected with a pinhole camera written here from docs/flag.md ("The
 * banner"), not from flag-view.js: the camera sits in front of the cloth's middle at
 * (w/2, 0.45 h, D), looks along -z with a vertical field of view fovDeg, and D fits
 * max(span w / aspect, heightSpan h) up and down.
 */
import { describe, expect, test } from '@jest/globals';
import { mapShared } from '../client/import-map.js';
import { createCpuBackend } from '../../../shared/flag/cpu-backend.js';
import { DEFAULT_PARAMS, resolveParams, windLimitMPerS } from '../../../shared/flag/params.js';
import { FlagSimulation } from '../../../shared/flag/simulation.js';
import { planAutoFrame } from '../../../shared/flag/stability.js';
import {
  BANNER_FRAMING,
  BANNER_GRID,
  BANNER_HEADING,
} from '../../../client/flag/banner-framing.js';

mapShared('flag/params.js');
const { bannerWind } = await import('../../../client/flag/banner-wind.js');

/** Canvas shapes, width / height: a square, the desktop strip, a phone on its side, a wide bar. */
const ASPECTS = [1.0, 1.44, 2.2, 6.25];
/** Directions a level may give [deg]: 90 blows at the viewer, 270 away from them. */
const DIRECTIONS = [0, 20, 45, 90, 135, 180, 270, 315];
const SECONDS = 4;

/**
 * The furthest any particle gets from the picture's centre over `SECONDS`, as a fraction
 * of the way to the nearer edge (1: on the edge), for each aspect.
 * @param {number} directionDeg
 * @param {{ maxHeadingDeg?: number }} heading
 */
function worstReach(directionDeg, heading = BANNER_HEADING) {
  const gust = 1;
  const speedMps = windLimitMPerS({ ...DEFAULT_PARAMS, gust });
  const wind = bannerWind({ speedMps, directionDeg, gust }, heading);
  const params = resolveParams({ ...BANNER_GRID, windMPerS: wind.windMPerS, gust: wind.gust });
  const sim = new FlagSimulation(createCpuBackend(), params, { integrator: 'nsv' });
  const { widthM, heightM } = params;
  const tanHalf = Math.tan((BANNER_FRAMING.fovDeg * Math.PI) / 360);
  const worst = ASPECTS.map(() => 0);
  const frameS = 1 / 60;
  for (let frame = 0; frame < SECONDS / frameS; frame += 1) {
    const plan = planAutoFrame(sim.integrator, params, frameS);
    if (plan.integrator !== sim.integrator) sim.setIntegrator(plan.integrator);
    for (let s = 0; s < plan.substeps; s += 1) sim.step(plan.stepS);
    if (frame % 3 !== 0) continue;
    const pos = sim.readPositions();
    ASPECTS.forEach((aspect, a) => {
      const vertical = Math.max(
        (BANNER_FRAMING.span * widthM) / aspect,
        BANNER_FRAMING.heightSpan * heightM,
      );
      const distance = vertical / 2 / tanHalf;
      for (let o = 0; o < pos.length; o += 4) {
        // A particle behind the camera counts as off the picture.
        const depth = distance - pos[o + 2];
        if (!(depth > 0)) worst[a] = Infinity;
        const ndcX = (pos[o] - widthM / 2) / (depth * tanHalf * aspect);
        const ndcY = (pos[o + 1] - 0.45 * heightM) / (depth * tanHalf);
        worst[a] = Math.max(worst[a], Math.abs(ndcX), Math.abs(ndcY));
      }
    });
  }
  sim.dispose();
  return worst;
}

describe('the banner is framed so the cloth is never cut off', () => {
  test.each(DIRECTIONS)('wind to %d degrees, strongest, gusts of 1', (directionDeg) => {
    for (const reach of worstReach(directionDeg)) expect(reach).toBeLessThan(0.95);
  });

  test('the check can fail: without the heading cap a wind at the viewer leaves the picture', () => {
    // Measured 1.74 on a square canvas: the cloth blows round the pole toward the camera.
    const [square] = worstReach(90, { maxHeadingDeg: 90 });
    expect(square).toBeGreaterThan(1);
  });
});

describe('bannerWind turns a heading beyond the cap to the cap', () => {
  const heading = (/** @type {[number, number, number]} */ v) =>
    (Math.atan2(v[2], v[0]) * 180) / Math.PI;

  test('a wind at the viewer flies at 45 degrees, its speed kept', () => {
    const { windMPerS, mirrored } = bannerWind(
      { speedMps: 3, directionDeg: 90 },
      { maxHeadingDeg: 45 },
    );
    expect(heading(windMPerS)).toBeCloseTo(45, 9);
    expect(Math.hypot(...windMPerS)).toBeCloseTo(3, 9);
    expect(mirrored).toBe(false);
  });

  test('a wind away from the viewer and to the left: mirrored, -45 degrees', () => {
    const { windMPerS, mirrored } = bannerWind(
      { speedMps: 3, directionDeg: 250 },
      { maxHeadingDeg: 45 },
    );
    expect(mirrored).toBe(true);
    expect(heading(windMPerS)).toBeCloseTo(-45, 9);
    expect(Math.hypot(...windMPerS)).toBeCloseTo(3, 9);
  });

  test('a heading within the cap is left as it is', () => {
    const { windMPerS } = bannerWind({ speedMps: 2, directionDeg: 160 }, { maxHeadingDeg: 45 });
    expect(heading(windMPerS)).toBeCloseTo(20, 9);
  });

  test('the vertical part is kept', () => {
    const { windMPerS } = bannerWind({ x: 0, y: -0.5, z: 2 }, { maxHeadingDeg: 45 });
    expect(windMPerS[1]).toBe(-0.5);
    expect(heading(windMPerS)).toBeCloseTo(45, 9);
  });

  test('without a cap every heading is kept (the flagstick)', () => {
    const { windMPerS } = bannerWind({ speedMps: 2, directionDeg: 90 });
    expect(heading(windMPerS)).toBeCloseTo(90, 9);
  });
});
