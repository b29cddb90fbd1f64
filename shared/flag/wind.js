/**
 * The wind the cloth feels at time t: the mean wind of the parameters, varied by gusts.
 *
 * Gusts are seeded value noise in time (a hash of the integer lattice, smoothly
 * interpolated), so equal seeds give equal runs on every backend: the wind vector is
 * computed here once per stage and handed to the face kernel as a uniform. Three
 * independent channels vary the speed (by up to +-gust/2, so a gust of 1 peaks at 1.5
 * times the mean, a strong real gust factor), the heading about the vertical (by up to
 * +-0.6 gust rad) and add an updraft (up to +-0.2 gust of the speed).
 */

/** Largest relative speed change of a gust of strength 1. */
const GUST_SPEED_SWING = 0.5;

/**
 * A 32-bit integer hash (Chris Wellons' lowbias32), mapped to [-1, 1].
 * @param {number} n
 */
function hashUnit(n) {
  let x = n >>> 0;
  x ^= x >>> 16;
  x = Math.imul(x, 0x7feb352d);
  x ^= x >>> 15;
  x = Math.imul(x, 0x846ca68b);
  x ^= x >>> 16;
  return (x >>> 0) / 2147483647.5 - 1;
}

/**
 * Smooth value noise in [-1, 1]: lattice values at integers, quintic fade between them,
 * so the wind and its rate of change are continuous.
 * @param {number} seed
 * @param {number} x
 */
export function valueNoise(seed, x) {
  const i = Math.floor(x);
  const f = x - i;
  const fade = f * f * f * (f * (f * 6 - 15) + 10);
  const base = Math.imul(seed >>> 0, 0x9e3779b1);
  const a = hashUnit(base + i);
  const b = hashUnit(base + i + 1);
  return a + (b - a) * fade;
}

/** Two octaves, still within [-1, 1]. @param {number} seed @param {number} x */
function gustNoise(seed, x) {
  return 0.7 * valueNoise(seed, x) + 0.3 * valueNoise(seed + 101, 2.37 * x + 17.3);
}

/**
 * The wind vector at time tS [m/s].
 * @param {{ windMPerS: number[], gust: number, gustPeriodS: number, gustSeed: number }} params
 * @param {number} tS
 * @param {number[]} [out]
 * @returns {number[]}
 */
export function windAt({ windMPerS, gust, gustPeriodS, gustSeed }, tS, out = [0, 0, 0]) {
  const [wx, wy, wz] = windMPerS;
  if (gust === 0) {
    out[0] = wx;
    out[1] = wy;
    out[2] = wz;
    return out;
  }
  const x = tS / gustPeriodS;
  const speedFactor = 1 + GUST_SPEED_SWING * gust * gustNoise(gustSeed * 3 + 1, x);
  const heading = 0.6 * gust * gustNoise(gustSeed * 3 + 2, x);
  const updraft = 0.2 * gust * gustNoise(gustSeed * 3 + 3, x);
  const c = Math.cos(heading);
  const s = Math.sin(heading);
  const speed = Math.sqrt(wx * wx + wy * wy + wz * wz);
  // Rotate the mean wind about +y by `heading`, scale it, then add the updraft.
  out[0] = speedFactor * (c * wx + s * wz);
  out[1] = speedFactor * wy + updraft * speed;
  out[2] = speedFactor * (c * wz - s * wx);
  return out;
}

/**
 * The largest wind speed gusts of strength `gust` reach, over the mean speed: the speed
 * swing and the updraft at their peaks together.
 * @param {number} gust
 */
export function gustPeakFactor(gust) {
  return Math.sqrt((1 + GUST_SPEED_SWING * gust) ** 2 + (0.2 * gust) ** 2);
}

/**
 * The largest wind speed the gusts can reach [m/s], for the stability bound.
 * @param {{ windMPerS: number[], gust: number }} params
 */
export function maxWindSpeed({ windMPerS, gust }) {
  const speed = Math.sqrt(windMPerS[0] ** 2 + windMPerS[1] ** 2 + windMPerS[2] ** 2);
  return speed * gustPeakFactor(gust);
}

/**
 * The largest relative air speed the face kernel uses [m/s] (uSpeedCap). The drag of
 * eq. 3.15 grows with |v|, and with it the damping rate an explicit step must resolve;
 * a corner whipping faster than any wind and flag motion the parameters allow would
 * otherwise outrun the stability bound. Capping |v| there (the wind's top speed 1.5
 * times over plus 5 m/s of flag motion) keeps the bound an upper bound and changes
 * nothing below it.
 * @param {{ windMPerS: number[], gust: number }} params
 */
export function aeroSpeedCap(params) {
  return 1.5 * maxWindSpeed(params) + 5;
}
