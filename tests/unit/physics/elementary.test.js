/**
 * The exponential and logarithm of shared/physics/elementary.js (+ - * / only, so the same in
 * every engine), against a reference computed here in exact integer arithmetic (1200 bits
 * after the point): within 4 units in the last place of the true value over the ranges the slopes use,
 * and exact where the answer is.
 */
import { exp, expm1, log, powIntegral } from '../../../shared/physics/elementary.js';
import { rng } from '../../fixtures/random.js';

// Fixed point with F fractional bits: enough for the last place of exp(-600).
const F = 1200n;
const ONE = 1n << F;

/** A double as an exact fixed-point BigInt (rounded at 2^-200). */
function toFixed(x) {
  const [mantissa, exponent] = decompose(x);
  const shift = BigInt(exponent) + F;
  return shift >= 0n ? mantissa << shift : mantissa >> -shift;
}

/** x = mantissa 2^exponent, mantissa an integer. */
function decompose(x) {
  const view = new DataView(new ArrayBuffer(8));
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const sign = bits >> 63n ? -1n : 1n;
  const e = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & ((1n << 52n) - 1n);
  return e === 0 ? [sign * frac, -1074] : [sign * (frac | (1n << 52n)), e - 1075];
}

/** ln 2 = sum 1 / (k 2^k). */
const LN2 = (() => {
  let sum = 0n;
  for (let k = 1n; k < F + 64n; k++) sum += ONE / (k << k);
  return sum;
})();

/** exp of a fixed-point value, as a fixed-point value (x below 700). */
function expFixed(x) {
  const n = x / LN2;
  const r = x - n * LN2;
  let term = ONE;
  let sum = ONE;
  for (let k = 1n; k < 120n; k++) {
    term = (term * r) / (k * ONE);
    sum += term;
    if (term === 0n) break;
  }
  return n >= 0n ? sum << n : sum >> -n;
}

/** log of a positive double, fixed point: log(m 2^e) = e ln 2 + 2 atanh((m - 1) / (m + 1)). */
function logFixed(x) {
  const [mantissa, exponent] = decompose(x);
  const m = toFixed(Number(mantissa) / 2 ** 52);
  const e = BigInt(exponent + 52);
  const z = ((m - ONE) * ONE) / (m + ONE);
  const z2 = (z * z) / ONE;
  let term = z;
  let sum = 0n;
  for (let k = 1n; k < 400n; k += 2n) {
    sum += term / k;
    term = (term * z2) / ONE;
    if (term === 0n) break;
  }
  return e * LN2 + 2n * sum;
}

/** The error of a double against a fixed-point value, in units in the last place. */
function ulps(got, exact) {
  const err = toFixed(got) - exact;
  const abs = exact < 0n ? -exact : exact;
  // One ulp of a value in [2^k, 2^(k+1)) is 2^(k-52).
  const k = abs.toString(2).length - 1 - Number(F);
  const ulp = toFixed(2 ** (k - 52));
  return Number(((err < 0n ? -err : err) * 1000n) / ulp) / 1000;
}

describe('exp, expm1 and log from + - * / only', () => {
  const random = rng(77);

  test('exp within 4 ulps from -600 to 700, and 1 where x = 0', () => {
    expect(exp(0)).toBe(1);
    for (let i = 0; i < 300; i++) {
      const x = -600 + random() * 1300;
      expect(ulps(exp(x), expFixed(toFixed(x)))).toBeLessThanOrEqual(4);
    }
    expect(exp(800)).toBe(Infinity);
    expect(exp(-800)).toBe(0);
    expect(exp(-Infinity)).toBe(0);
  });

  test('expm1 within 4 ulps, small arguments included, with no cancellation', () => {
    expect(expm1(0)).toBe(0);
    expect(expm1(1e-300)).toBe(1e-300);
    for (let i = 0; i < 300; i++) {
      const x = (random() - 0.5) * 2 * 10 ** (-12 * random());
      expect(ulps(expm1(x), expFixed(toFixed(x)) - ONE)).toBeLessThanOrEqual(4);
    }
  });

  test('log within 4 ulps from 1e-300 to 1e300, and exact at 1', () => {
    expect(log(1)).toBe(0);
    expect(log(0)).toBe(-Infinity);
    expect(Number.isNaN(log(-1))).toBe(true);
    for (let i = 0; i < 300; i++) {
      const x = 10 ** ((random() - 0.5) * 600);
      if (Math.abs(x - 1) < 1e-3) continue;
      expect(ulps(log(x), logFixed(x))).toBeLessThanOrEqual(4);
    }
  });

  test('powIntegral is (1 - e^(m lambda)) / m, and -lambda at m = 0 and in the limit', () => {
    expect(powIntegral(0, -2)).toBe(2);
    expect(powIntegral(1e-20, -2)).toBeCloseTo(2, 15);
    expect(powIntegral(2, -1)).toBeCloseTo((1 - Math.exp(-2)) / 2, 15);
    expect(powIntegral(3, -Infinity)).toBeCloseTo(1 / 3, 15);
  });
});
