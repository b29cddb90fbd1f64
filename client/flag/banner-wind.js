/**
 * The level's wind as the flag's cloth simulation wants it: one rule for the banner over
 * the game (banner.js) and the flagstick at the cup (client/course/flagstick.js), so the
 * two flags fly to the same side. It imports nothing of three.js: the course can use it
 * without loading the banner.
 */
import { DEFAULT_PARAMS, windLimitMPerS } from '@shared/flag/params.js';

/** Gust strength when the level gives none. */
const DEFAULT_GUST = 0.35;

/** Azimuth of the default wind: mostly away from the pole, a little toward the viewer [deg]. */
const DEFAULT_DIRECTION_DEG = 20;

/**
 * @typedef {number | { speedMps: number, directionDeg?: number, gust?: number }
 *   | { x: number, y?: number, z?: number, gust?: number } | null | undefined} BannerWind
 *   a number: speed [m/s] in the default direction; { speedMps, directionDeg }: directionDeg
 *   is where the wind blows to, 0 = away from the pole (screen right), 90 = toward the
 *   viewer, 180 = screen left; { x, y, z }: the vector [m/s] in the flag's frame (x right,
 *   y up, z toward the viewer). gust: 0 (steady) to 1.
 */

/**
 * The wind as the simulation wants it, always blowing away from the pole: a wind to the
 * left is simulated mirrored and drawn with the pole on the right.
 *
 * `maxHeadingDeg` bounds the wind's heading from the fly's axis (0: straight away from the
 * pole, 90: toward or away from the viewer); a wind beyond it is turned to it, its speed
 * kept. The banner, seen from the front, asks for 45: a wind at the viewer would blow the
 * cloth out of its picture and round the pole (gusts turn the heading by up to 34 degrees,
 * wind.js), so it flies sideways and a little toward or away from the viewer. The flagstick,
 * seen from above, shows every heading as it is.
 * @param {BannerWind} wind
 * @param {{ maxHeadingDeg?: number }} [options]
 * @returns {{ windMPerS: [number, number, number], gust: number, mirrored: boolean }}
 */
export function bannerWind(wind, { maxHeadingDeg = 90 } = {}) {
  /** @type {[number, number, number]} */
  let vector;
  let gust = DEFAULT_GUST;
  const finite = (/** @type {unknown} */ v, /** @type {number} */ fallback) =>
    typeof v === 'number' && Number.isFinite(v) ? v : fallback;
  const polar = (/** @type {number} */ speed, /** @type {number} */ deg) => {
    const a = (deg * Math.PI) / 180;
    return /** @type {[number, number, number]} */ ([speed * Math.cos(a), 0, speed * Math.sin(a)]);
  };
  if (wind === null || wind === undefined) {
    vector = [...DEFAULT_PARAMS.windMPerS];
  } else if (typeof wind === 'number') {
    vector = polar(Math.max(0, finite(wind, 0)), DEFAULT_DIRECTION_DEG);
  } else if ('speedMps' in wind) {
    vector = polar(
      Math.max(0, finite(wind.speedMps, 0)),
      finite(wind.directionDeg, DEFAULT_DIRECTION_DEG),
    );
    gust = finite(wind.gust, gust);
  } else {
    vector = [finite(wind.x, 0), finite(wind.y, 0), finite(wind.z, 0)];
    gust = finite(wind.gust, gust);
  }
  gust = Math.min(1, Math.max(0, gust));
  // Keep within what the lab allows for the banner's cloth and these gusts (params.js
  // windLimitMPerS), where the stability bound and the cloth's stretch are tested.
  const limit = windLimitMPerS({ ...DEFAULT_PARAMS, gust });
  const speed = Math.hypot(...vector);
  if (speed > limit)
    vector = /** @type {[number, number, number]} */ (vector.map((c) => (c * limit) / speed));
  const mirrored = vector[0] < 0;
  if (mirrored) vector[0] = -vector[0];
  const maxHeading = (Math.min(90, Math.max(0, maxHeadingDeg)) * Math.PI) / 180;
  const level = Math.hypot(vector[0], vector[2]);
  if (Math.atan2(Math.abs(vector[2]), vector[0]) > maxHeading) {
    vector[0] = level * Math.cos(maxHeading);
    vector[2] = Math.sign(vector[2]) * level * Math.sin(maxHeading);
  }
  return { windMPerS: vector, gust, mirrored };
}
