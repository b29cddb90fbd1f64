/**
 * The exponential and the logarithm from + - * / only, so that they are bit-identical in every
 * JavaScript engine (ECMAScript leaves Math.exp and Math.log implementation-approximated;
 * docs/physics.md, "Determinism"). The slopes' closed-form path (slope-flight.js) needs them.
 *
 * - log(x), x > 0: x = f 2^e with f in [sqrt(1/2), sqrt(2)), exact (scaling by powers of 2);
 *   log f = 2 atanh(z), z = (f - 1) / (f + 1), |z| <= 0.1716, by its series to z^27 (the
 *   first term left out is below 2^-60 of the sum); log x = e ln2_hi + (log f + e ln2_lo),
 *   with ln 2 split so that e ln2_hi is exact.
 * - expm1(x) = exp(x) - 1: for |x| <= 1/2 its Taylor series to x^19 (the rest is below 2^-61
 *   of it), with no cancellation for small x; otherwise exp(x) - 1.
 * - exp(x): x = n ln 2 + r with |r| <= ln 2 / 2 (n an integer, r from the split ln 2), then
 *   exp(r) = 1 + expm1(r), scaled by 2^n exactly.
 *
 * Tested against an exact integer reference (tests/unit/physics/elementary.test.js): at most 4
 * units in the last place from the correctly rounded value over the ranges used.
 */

// The only Math function used here (docs/physics.md, determinism), bound once.
const { floor } = Math;

const LN2_HI = 6.9314718036912381649e-1;
const LN2_LO = 1.90821492927058770002e-10;
const INV_LN2 = 1.4426950408889634;
const SQRT2 = 1.4142135623730951;
const SQRT_HALF = 0.7071067811865476;
/** Beyond these, exp overflows to Infinity or underflows to 0. */
const EXP_MAX = 709.782712893384;
const EXP_MIN = -745.1332191019412;

/** 2^i for i in [-1074, 1023], built by exact doublings. */
const POW2_OFFSET = 1074;
const POW2 = (() => {
  const table = new Float64Array(POW2_OFFSET + 1024);
  let v = 1;
  for (let i = 0; i <= 1023; i++) {
    table[POW2_OFFSET + i] = v;
    v *= 2;
  }
  v = 1;
  for (let i = 0; i >= -POW2_OFFSET; i--) {
    table[POW2_OFFSET + i] = v;
    v *= 0.5;
  }
  return table;
})();

/**
 * Scratch of the plain functions below: the work is done in place in a Float64Array, so that
 * a double never crosses a call the engine might not inline (it would be boxed: state.js).
 */
const scratch = new Float64Array(2);

/**
 * b[i] = exp(b[i]).
 * @param {Float64Array} b
 * @param {number} i
 */
export function expIn(b, i) {
  const x = b[i];
  if (x !== x) return;
  if (x > EXP_MAX) {
    b[i] = Infinity;
    return;
  }
  if (x < EXP_MIN) {
    b[i] = 0;
    return;
  }
  const n = floor(x * INV_LN2 + 0.5);
  const r = x - n * LN2_HI - n * LN2_LO;
  // expm1(r), |r| <= ln 2 / 2: r + r^2/2! + ... + r^19/19!, by Horner.
  let s = 1 / 19;
  for (let k = 18; k >= 2; k--) s = 1 + (r * s) / k;
  // x 2^n in two factors, so that neither overflows or underflows on its own.
  const half = n >> 1;
  b[i] = (1 + r * s) * POW2[POW2_OFFSET + half] * POW2[POW2_OFFSET + (n - half)];
}

/**
 * b[i] = exp(b[i]) - 1, accurate for small b[i].
 * @param {Float64Array} b
 * @param {number} i
 */
export function expm1In(b, i) {
  const x = b[i];
  if (x !== x) return;
  if (x > 0.5 || x < -0.5) {
    expIn(b, i);
    b[i] -= 1;
    return;
  }
  let s = 1 / 19;
  for (let k = 18; k >= 2; k--) s = 1 + (x * s) / k;
  b[i] = x * s;
}

/**
 * b[i] = P(m, lambda) with m = b[i] and lambda = b[i + 1]: the integral of x^(m - 1) from
 * rho = e^lambda to 1, (1 - e^(m lambda)) / m, and -lambda for m = 0, with no cancellation for
 * small m or small lambda (slope-flight.js).
 * @param {Float64Array} b
 * @param {number} i
 */
export function powIntegralIn(b, i) {
  const m = b[i];
  const lambda = b[i + 1];
  if (m === 0) {
    b[i] = -lambda;
    return;
  }
  b[i] = m * lambda;
  expm1In(b, i);
  b[i] = -b[i] / m;
}

/**
 * The natural logarithm: NaN for x < 0 or NaN, -Infinity for 0, Infinity for Infinity.
 * @param {number} x
 */
export function log(x) {
  if (!(x > 0)) return x === 0 ? -Infinity : NaN;
  if (x === Infinity) return x;
  let f = x;
  let e = 0;
  // Exact scalings by powers of 2 until f lies in [sqrt(1/2), sqrt(2)).
  while (f >= 18446744073709551616) {
    f *= 5.421010862427522e-20;
    e += 64;
  }
  while (f < 5.421010862427522e-20) {
    f *= 18446744073709551616;
    e -= 64;
  }
  while (f >= SQRT2) {
    f *= 0.5;
    e++;
  }
  while (f < SQRT_HALF) {
    f *= 2;
    e--;
  }
  const z = (f - 1) / (f + 1);
  const z2 = z * z;
  // 2 atanh(z) = 2 (z + z^3/3 + ... + z^27/27), by Horner in z^2.
  let s = 1 / 27;
  for (let k = 25; k >= 1; k -= 2) s = 1 / k + z2 * s;
  const logF = 2 * z * s;
  return e * LN2_HI + (logF + e * LN2_LO);
}

/**
 * exp(x) - 1, accurate for small x.
 * @param {number} x
 */
export function expm1(x) {
  scratch[0] = x;
  expm1In(scratch, 0);
  return scratch[0];
}

/**
 * @param {number} x
 */
export function exp(x) {
  scratch[0] = x;
  expIn(scratch, 0);
  return scratch[0];
}

/**
 * The integral of x^(m - 1) from rho = e^lambda to 1 (powIntegralIn).
 * @param {number} m
 * @param {number} lambda
 */
export function powIntegral(m, lambda) {
  scratch[0] = m;
  scratch[1] = lambda;
  powIntegralIn(scratch, 0);
  return scratch[0];
}
