/**
 * Sine and cosine from + - * / only, so that they are bit-identical in every JavaScript engine
 * (ECMAScript leaves Math.sin and Math.cos implementation-approximated, and forbids fusing a
 * multiply and an add, so each operation here is one correctly rounded IEEE-754 operation;
 * docs/physics.md, "Determinism"). The angle is in turns where it can be (one turn = 2 pi
 * radians): reducing turns is exact in binary floating point, reducing radians is not.
 *
 * - Reduction in turns: f = a - floor(a) (a = |u|) and the quarter turns 4 f are exact, and so
 *   are q = the nearest quarter and r = 4 f - q, |r| <= 1/2 (Sterbenz). Then y = r pi/2 as a
 *   double-double: r times the double nearest pi/2 exactly (Dekker's product, which needs no
 *   FMA), plus r times the rest of pi/2. Below 2^-900 turns, where Dekker's product would
 *   underflow, sin = 2 pi u is computed scaled by 2^1000.
 * - Reduction in radians, |x| <= 2^20 (Cody-Waite): n = the nearest integer to x 2/pi and
 *   y = x - n (P1 + P2 + P3 + P4), with P1 + P2 + P3 + P4 = pi/2 to 2^-157 and P1..P3 of at
 *   most 33 significant bits, so that each n Pk is exact for n < 2^20 and so is x - n P1; the
 *   rest is summed with its rounding errors kept (TwoSum): |y - (x - n pi/2)| < 2^-135. No
 *   double comes closer than 2^-61 to a multiple of pi/2 (the closest, 6381956970095103
 *   2^797, found by Kahan and McDonald: Muller, "Elementary Functions"), so y keeps 2^-74 of
 *   its size at worst.
 *   Beyond 2^20 (Payne-Hanek): x 2/pi in exact BigInt arithmetic against 1280 bits of 2/pi
 *   (computed on first use), slower (microseconds) but as accurate, up to Number.MAX_VALUE.
 * - Kernels, |y| <= pi/4: the Taylor series, by Horner in z = y^2:
 *   sin y = y + y^3 (-1/3! + z/5! - ... + z^7/17!), where the first term left out (y^19/19!)
 *   is below 2^-62 of sin y; cos y = 1 - y^2/2 + y^4 (1/4! - z/6! + ... - z^7/18!), the first
 *   left out below 2^-67 of cos y. In cos, y^2 is exact (Dekker) and the rounding error of
 *   1 - y^2/2 is recovered (Fast2Sum); the low part yl of y enters to first order
 *   (sin: + yl (1 - y^2/2), cos: - y yl).
 *
 * Error bound, in units in the last place (ulp) of the true value, for every finite argument:
 * - sin kernel: the final addition y + tail rounds once (<= 1/2 ulp). The tail y^3 p(z) is at
 *   most y - sin y = 0.0783 at y = pi/4, where an ulp is 2^-53 (below pi/4 the tail is a
 *   smaller share of an ulp), and carries at most 5.6 rounding errors of 2^-53 of itself (y^2,
 *   y^3, -1/6 as a double, the Horner sum, the product, the tail's sum): <= 0.44 ulp. The
 *   truncation and the first order yl term add < 0.03 ulp: < 0.97 ulp in all.
 * - cos kernel: the final addition <= 1/2 ulp; the tail y^4 q(z) <= 0.0159 with 5 rounding
 *   errors (< 0.08 ulp), the additions into the tail and the yl term (< 0.1 ulp): < 0.7 ulp.
 * - The reductions add < 2^-20 ulp (turns: 2^-104 of y; radians: 2^-74 of y at worst).
 * So every result is within TRIG_MAX_ERROR_ULPS = 1 ulp of the true value: the correctly
 * rounded double or its neighbour. Against a BigInt reference over 21,000 angles, two
 * functions each (tests/unit/physics/trig.test.js): at most 0.73 ulp, and 98.5% of the
 * results correctly rounded.
 *
 * Exact where the answer is: sinTurns(k/2) = +-0 (the sign of k), cosTurns(k + 1/4) = +0,
 * sinTurns(k + 1/4) = 1, cosTurns(k) = 1, sin and cos of an odd eighth of a turn both the
 * correctly rounded sqrt(1/2) (tested), and sinTurns(-u) = -sinTurns(u), sin(-x) = -sin(x),
 * cosTurns(-u) = cosTurns(u), cos(-x) = cos(x) bit for bit.
 */

// The only Math functions used here (docs/physics.md, determinism), bound once.
const { floor, abs } = Math;

/** Every result is within this many units in the last place of the true value (above). */
export const TRIG_MAX_ERROR_ULPS = 1;

/** 2^27 + 1: Veltkamp's splitter, a double into two halves of 26 bits (Dekker's product). */
const SPLITTER = 134217729;
/** pi/2 = PIO2_HI + PIO2_LO to 2^-107; PIO2_HI = PIO2_HH + PIO2_HL, halves of 26 bits. */
const PIO2_HI = 1.5707963267948966;
const PIO2_LO = 6.123233995736766e-17;
const PIO2_HH = SPLITTER * PIO2_HI - (SPLITTER * PIO2_HI - PIO2_HI);
const PIO2_HL = PIO2_HI - PIO2_HH;
/** pi/2 = P1 + P2 + P3 + P4 to 2^-157; P1, P2, P3 of 31, 32 and 28 significant bits. */
const P1 = 1.5707963267341256;
const P2 = 6.077100506303966e-11;
const P3 = 2.0222662487111665e-21;
const P4 = 8.4784276603689e-32;
const INV_PIO2 = 0.6366197723675814;
/** The double nearest pi/4 (just below it): no reduction up to there. */
const PIO4 = 0.7853981633974483;
/** Below 2^-27 radians sin x = x and cos x = 1 correctly rounded (x^2/6 < 2^-56). */
const TINY_RADIANS = 7.450580596923828e-9;
/** Below 2^-900 turns sinTurns is computed scaled by 2^1000 (Dekker's product underflows). */
const TINY_TURNS = 1.1830521861667747e-271;
const TWO_1000 = 1.0715086071862673e301;
const TWO_M1000 = 9.332636185032189e-302;
/** Above 2^20 radians Cody-Waite's n Pk would no longer be exact: BigInt reduction. */
const CODY_WAITE_MAX = 1048576;
const TWO_32 = 4294967296;
const TWO_53 = 9007199254740992;
const TWO_M160 = 6.842277657836021e-49;

/** Taylor coefficients, each 1/k! correctly rounded (k! is exact in a double up to 22!). */
const S3 = -1 / 6;
const S5 = 1 / 120;
const S7 = -1 / 5040;
const S9 = 1 / 362880;
const S11 = -1 / 39916800;
const S13 = 1 / 6227020800;
const S15 = -1 / 1307674368000;
const S17 = 1 / 355687428096000;
const C4 = 1 / 24;
const C6 = -1 / 720;
const C8 = 1 / 40320;
const C10 = -1 / 3628800;
const C12 = 1 / 479001600;
const C14 = -1 / 87178291200;
const C16 = 1 / 20922789888000;
const C18 = -1 / 6402373705728000;

/**
 * The work is done in place in these arrays, so that no double crosses a call the engine
 * might not inline (V8 would box it: elementary.js, state.js), and nothing is allocated
 * (sinCosTurnsIn; the functions that take or return a double box it where not inlined):
 * Y: the argument on entry to a reduction, then the reduced y = Y[0] + Y[1] radians (a
 *    double-double, |y| <= pi/4), which the kernels read;
 * K: K[0] = sin y and K[1] = cos y from the kernels, K[2] the result of quadrantSin/Cos.
 */
const Y = new Float64Array(2);
const K = new Float64Array(3);

/** Bits of 2/pi kept by the BigInt reduction: x 2/pi is then right to 2^(1024 - 1280). */
const TWO_OVER_PI_BITS = 1280n;
/** floor(2/pi 2^TWO_OVER_PI_BITS), built on first use (0n until then). */
let twoOverPi = 0n;

/**
 * Y = (rh + rl) pi/2 for a quarter-turn fraction rh + rl = Y[0] + Y[1]: rh PIO2_HI exactly by
 * Dekker's product, the rest (rh PIO2_LO + rl PIO2_HI, below 2^-52 of it) rounded.
 */
function quartersToRadians() {
  const rh = Y[0];
  const rl = Y[1];
  const p = rh * PIO2_HI;
  const c = SPLITTER * rh;
  const h = c - (c - rh);
  const l = rh - h;
  const e = h * PIO2_HH - p + h * PIO2_HL + l * PIO2_HH + l * PIO2_HL;
  Y[0] = p;
  Y[1] = e + (rh * PIO2_LO + rl * PIO2_HI);
}

/**
 * Y = 2 pi a reduced to |y| <= pi/4, for a finite a = Y[0] >= 0 turns; returns the quadrant q
 * (0..3: 2 pi a = q pi/2 + y).
 */
function reduceTurns() {
  const a = Y[0];
  const w = 4 * (a - floor(a));
  let q = floor(w);
  let r = w - q;
  if (r > 0.5) {
    r -= 1;
    q += 1;
  }
  Y[0] = r;
  Y[1] = 0;
  quartersToRadians();
  return q & 3;
}

/**
 * Y = x reduced to |y| <= pi/4 (a hair more where x 2/pi rounds across a half), for
 * pi/4 < x = Y[0] <= 2^20 radians, by Cody-Waite (above); returns the quadrant.
 */
function reduceRadians() {
  const x = Y[0];
  const n = floor(x * INV_PIO2 + 0.5);
  const r0 = x - n * P1;
  const b = n * P2;
  const s1 = r0 - b;
  const t1 = s1 - r0;
  const e1 = r0 - (s1 - t1) - (b + t1);
  const c = n * P3;
  const s2 = s1 - c;
  const t2 = s2 - s1;
  const e2 = s1 - (s2 - t2) - (c + t2);
  const lo = e1 + e2 - n * P4;
  const yh = s2 + lo;
  Y[0] = yh;
  Y[1] = lo - (yh - s2);
  return n & 3;
}

/**
 * atan(1/k) 2^bits, by its series (each term truncated: an error of a unit per term).
 * @param {bigint} k
 * @param {bigint} bits
 */
function atanInverse(k, bits) {
  const k2 = k * k;
  let term = (1n << bits) / k;
  let sum = 0n;
  for (let n = 1n; term !== 0n; n += 4n) {
    sum += term / n;
    term /= k2;
    sum -= term / (n + 2n);
    term /= k2;
  }
  return sum;
}

/**
 * Y = x reduced to |y| <= pi/4, for finite x = Y[0] > 2^20 radians (Payne-Hanek in BigInt): x
 * is an integer times 2^-32 (or an integer), x 2/pi is exact against 1280 bits of 2/pi, and the
 * top 160 bits of its fraction, as a double-double, are turned into radians. Returns the
 * quadrant.
 */
function reduceHuge() {
  const x = Y[0];
  if (twoOverPi === 0n) {
    // pi/4 = 12 atan(1/18) + 8 atan(1/57) - 5 atan(1/239) (Gauss), with 64 guard bits.
    const bits = TWO_OVER_PI_BITS + 64n;
    const pi = 4n * (12n * atanInverse(18n, bits) + 8n * atanInverse(57n, bits));
    twoOverPi = (1n << (TWO_OVER_PI_BITS + bits + 1n)) / (pi - 20n * atanInverse(239n, bits));
  }
  const small = x < TWO_53;
  const shift = small ? TWO_OVER_PI_BITS + 32n : TWO_OVER_PI_BITS;
  const product = BigInt(small ? x * TWO_32 : x) * twoOverPi;
  let q = Number((product >> shift) & 3n);
  // The fraction of a quarter turn, in units of 2^-160, moved to (-1/2, 1/2].
  let f = (product & ((1n << shift) - 1n)) >> (shift - 160n);
  if (f > 1n << 159n) {
    f -= 1n << 160n;
    q += 1;
  }
  const rh = Number(f);
  Y[0] = rh * TWO_M160;
  Y[1] = Number(f - BigInt(rh)) * TWO_M160;
  quartersToRadians();
  return q & 3;
}

/** K[0] = sin y for y = Y[0] + Y[1], |y| <= pi/4 (above). */
function sinKernel() {
  const yh = Y[0];
  const z = yh * yh;
  const p = S3 + z * (S5 + z * (S7 + z * (S9 + z * (S11 + z * (S13 + z * (S15 + z * S17))))));
  K[0] = yh + (yh * z * p + Y[1] * (1 - 0.5 * z));
}

/** K[1] = cos y for y = Y[0] + Y[1], |y| <= pi/4 (above). */
function cosKernel() {
  const yh = Y[0];
  // yh^2 = zh + zl exactly (Dekker); w = 1 - zh/2 and its rounding error (1 - w) - zh/2.
  const c = SPLITTER * yh;
  const h = c - (c - yh);
  const l = yh - h;
  const zh = yh * yh;
  const zl = h * h - zh + 2 * h * l + l * l;
  const hz = 0.5 * zh;
  const w = 1 - hz;
  const q =
    C4 + zh * (C6 + zh * (C8 + zh * (C10 + zh * (C12 + zh * (C14 + zh * (C16 + zh * C18))))));
  K[1] = w + (1 - w - hz - 0.5 * zl + (zh * zh * q - yh * Y[1]));
}

/**
 * K[2] = sin(q pi/2 + y) from the reduced argument: sin y, cos y, -sin y, -cos y by quadrant;
 * 0 - v rather than -v, so that an exact zero is +0 (sinTurns(1/2) = +0).
 * @param {number} q  quadrant
 */
function quadrantSin(q) {
  let v;
  if (q & 1) {
    cosKernel();
    v = K[1];
  } else {
    sinKernel();
    v = K[0];
  }
  K[2] = q & 2 ? 0 - v : v;
}

/**
 * K[2] = cos(q pi/2 + y): cos y, -sin y, -cos y, sin y by quadrant.
 * @param {number} q  quadrant
 */
function quadrantCos(q) {
  let v;
  if (q & 1) {
    sinKernel();
    v = K[0];
  } else {
    cosKernel();
    v = K[1];
  }
  K[2] = (q + 1) & 2 ? 0 - v : v;
}

/**
 * K[2] = sin(2 pi a) for tiny a = Y[0] < 2^-900 turns: 2 pi a (the cube is 2^-1800 of it), by
 * Dekker's product at 2^1000 times the scale, scaled back (exact, or one more rounding where
 * the result is subnormal: < 3/4 ulp in all).
 */
function tinySinTurns() {
  Y[0] *= 4 * TWO_1000;
  Y[1] = 0;
  quartersToRadians();
  K[2] = (Y[0] + Y[1]) * TWO_M1000;
}

/**
 * sin(2 pi u): the sine of an angle in turns. Any finite u (the reduction is exact: from 2^52
 * on, u is a whole number of turns and the sine +-0); NaN for NaN and +-Infinity. Within
 * TRIG_MAX_ERROR_ULPS.
 * @param {number} u  angle, turns
 * @returns {number}  in [-1, 1]
 */
export function sinTurns(u) {
  if (!Number.isFinite(u)) return NaN;
  const a = abs(u);
  Y[0] = a;
  if (a >= TINY_TURNS) {
    quadrantSin(reduceTurns());
    return u < 0 ? -K[2] : K[2];
  }
  tinySinTurns();
  return 1 / u < 0 ? -K[2] : K[2];
}

/**
 * cos(2 pi u): the cosine of an angle in turns. Any finite u; NaN for NaN and +-Infinity.
 * Within TRIG_MAX_ERROR_ULPS.
 * @param {number} u  angle, turns
 * @returns {number}  in [-1, 1]
 */
export function cosTurns(u) {
  if (!Number.isFinite(u)) return NaN;
  Y[0] = abs(u);
  quadrantCos(reduceTurns());
  return K[2];
}

/**
 * b[i] = sinTurns(b[i]) and b[i + 1] = cosTurns(b[i]) for the angle b[i] in turns, bit for bit,
 * with one reduction, in place: no double crosses the call and nothing is allocated (the hot
 * path's form, as elementary.js's expIn).
 * @param {Float64Array | number[]} b
 * @param {number} i
 */
export function sinCosTurnsIn(b, i) {
  const u = b[i];
  if (!Number.isFinite(u)) {
    b[i] = NaN;
    b[i + 1] = NaN;
    return;
  }
  const a = abs(u);
  Y[0] = a;
  const q = reduceTurns();
  sinKernel();
  cosKernel();
  let s = q & 1 ? K[1] : K[0];
  let c = q & 1 ? K[0] : K[1];
  if (q & 2) s = 0 - s;
  if ((q + 1) & 2) c = 0 - c;
  // The sign of u, of -0 too (1 / -0 = -Infinity); not s = u at 0: a phi of u and s boxes s.
  let negative = u < 0;
  if (a < TINY_TURNS) {
    Y[0] = a;
    tinySinTurns();
    s = K[2];
    negative = 1 / u < 0;
  }
  b[i] = negative ? -s : s;
  b[i + 1] = c;
}

/**
 * out[offset] = sinTurns(u) and out[offset + 1] = cosTurns(u), bit for bit, with one
 * reduction. It allocates nothing itself, but V8 boxes a double handed to a call it does not
 * inline (16 bytes): in a loop, sinCosTurnsIn allocates nothing at all.
 * @param {number} u  angle, turns
 * @param {Float64Array | number[]} out
 * @param {number} [offset]
 */
export function sinCosTurns(u, out, offset = 0) {
  out[offset] = u;
  sinCosTurnsIn(out, offset);
}

/**
 * Y = a reduced, for finite a = Y[0] = |x| >= 2^-27 radians; returns the quadrant.
 */
function reduce() {
  const a = Y[0];
  if (a <= PIO4) {
    Y[1] = 0;
    return 0;
  }
  return a <= CODY_WAITE_MAX ? reduceRadians() : reduceHuge();
}

/**
 * The sine of x radians, for any finite x: Cody-Waite up to 2^20, BigInt beyond (slower);
 * sin(+-0) = +-0; NaN for NaN and +-Infinity. Within TRIG_MAX_ERROR_ULPS. Prefer sinTurns
 * where the angle can be had in turns.
 * @param {number} x  angle, radians
 * @returns {number}  in [-1, 1]
 */
export function sin(x) {
  if (!Number.isFinite(x)) return NaN;
  const a = abs(x);
  if (a < TINY_RADIANS) return x;
  Y[0] = a;
  quadrantSin(reduce());
  return x < 0 ? -K[2] : K[2];
}

/**
 * The cosine of x radians, for any finite x (as sin); NaN for NaN and +-Infinity. Within
 * TRIG_MAX_ERROR_ULPS.
 * @param {number} x  angle, radians
 * @returns {number}  in [-1, 1]
 */
export function cos(x) {
  if (!Number.isFinite(x)) return NaN;
  const a = abs(x);
  if (a < TINY_RADIANS) return 1;
  Y[0] = a;
  quadrantCos(reduce());
  return K[2];
}
