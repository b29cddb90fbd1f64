/**
 * The analysis's random numbers: a seeded generator of 32-bit integer arithmetic only
 * (sfc32, Chris Doty-Humphrey's Small Fast Counting generator), so the same seed gives the
 * same numbers in every JavaScript engine, and normal deviates by Marsaglia's polar method
 * with our own logarithm (shared/physics/elementary.js): no Math.random, no Math.log.
 */
import { log } from '../physics/elementary.js';

const { sqrt } = Math;

/** 2^-53: a 53-bit integer times this is a double in [0, 1), exactly. */
const TWO_POW_M53 = 1.1102230246251565e-16;

/**
 * @typedef {object} Random
 * @property {() => number} uniform  a double in [0, 1), every multiple of 2^-53 alike
 * @property {() => number} normal   a standard normal deviate (mean 0, standard deviation 1)
 */

/**
 * @param {number} seed  an integer; only its low 32 bits matter
 * @returns {Random}
 */
export function createRandom(seed) {
  let a = 0x9e3779b9;
  let b = 0x243f6a88;
  let c = 0xb7e15162;
  let d = seed | 0;
  const next = () => {
    const t = (((a + b) | 0) + d) | 0;
    d = (d + 1) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    c = (c + t) | 0;
    return t >>> 0;
  };
  // The first outputs of a fresh state are poorly mixed: skip them (as sfc32's author does).
  for (let i = 0; i < 15; i += 1) next();
  const uniform = () => ((next() >>> 5) * 67108864 + (next() >>> 6)) * TWO_POW_M53;
  /** The second deviate of the last polar pair, or NaN when there is none. */
  let spare = NaN;
  const normal = () => {
    if (spare === spare) {
      const z = spare;
      spare = NaN;
      return z;
    }
    for (;;) {
      const u = 2 * uniform() - 1;
      const v = 2 * uniform() - 1;
      const s = u * u + v * v;
      if (s > 0 && s < 1) {
        const k = sqrt((-2 * log(s)) / s);
        spare = v * k;
        return u * k;
      }
    }
  };
  return { uniform, normal };
}
