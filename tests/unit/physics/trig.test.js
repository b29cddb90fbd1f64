/**
 * The sine and cosine of shared/physics/trig.js (+ - * / only, so the same in every engine),
 * against a reference computed here in exact integer arithmetic: pi to 1600 bits by Machin's
 * formula, every double turned into the exact dyadic rational it is, the angle reduced exactly
 * and the Taylor series summed to 2^-256. Each result must lie within TRIG_MAX_ERROR_ULPS
 * units in the last place of the true value, and as close to the correctly rounded double.
 */
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import {
  TRIG_MAX_ERROR_ULPS,
  cos,
  cosTurns,
  sin,
  sinCosTurns,
  sinCosTurnsIn,
  sinTurns,
} from '../../../shared/physics/trig.js';

const MODULE_PATH = fileURLToPath(new URL('../../../shared/physics/trig.js', import.meta.url));

// ---------------------------------------------------------------------------------------------
// The reference.

/** Bits after the point of pi: enough to reduce any double (up to 2^1024) to 2^-500. */
const PREC = 1600n;
/** Bits after the point in the series; the angle is carried with WB significant bits. */
const W = 256n;
const WB = 320n;
const ONE_W = 1n << W;

/** atan(1/k) 2^PREC, by its series. */
function atanInv(k) {
  const k2 = k * k;
  let term = (1n << (PREC + 16n)) / k;
  let sum = 0n;
  for (let n = 1n, sign = 1n; term !== 0n; n += 2n, sign = -sign) {
    sum += (sign * term) / n;
    term /= k2;
  }
  return sum >> 16n;
}

/** pi/2 2^PREC, Machin: pi/4 = 4 atan(1/5) - atan(1/239). */
const HALF_PI = 2n * (4n * atanInv(5n) - atanInv(239n));

const view = new DataView(new ArrayBuffer(8));

/** x = mantissa 2^exponent exactly, mantissa a (signed) integer. */
function decompose(x) {
  view.setFloat64(0, x);
  const bits = view.getBigUint64(0);
  const sign = bits >> 63n ? -1n : 1n;
  const e = Number((bits >> 52n) & 0x7ffn);
  const frac = bits & ((1n << 52n) - 1n);
  return e === 0 ? [sign * frac, -1074] : [sign * (frac | (1n << 52n)), e - 1075];
}

/** Doubles in order as integers: the distance between two of them is their ulps apart. */
function ordinal(x) {
  view.setFloat64(0, x);
  const bits = view.getBigInt64(0);
  return bits < 0n ? -(bits & 0x7fffffffffffffffn) : bits;
}

/** The double |steps| representable numbers from x, away from zero for steps > 0. */
function stepAway(x, steps) {
  view.setFloat64(0, x);
  view.setBigUint64(0, view.getBigUint64(0) + BigInt(steps));
  return view.getFloat64(0);
}

function bitLength(n) {
  return n === 0n ? 0 : (n < 0n ? -n : n).toString(2).length;
}

function floorDiv(a, b) {
  const q = a / b;
  return a % b !== 0n && a < 0n !== b < 0n ? q - 1n : q;
}

/** m 2^e correctly rounded to a double (ties to even), subnormals included. */
function roundToDouble([m, e]) {
  if (m === 0n) return 0;
  const a = m < 0n ? -m : m;
  const k = Math.max(bitLength(a) - 1 + e - 52, -1074);
  const shift = BigInt(k - e);
  let q;
  if (shift <= 0n) q = a << -shift;
  else {
    q = a >> shift;
    const rem = a - (q << shift);
    const half = 1n << (shift - 1n);
    if (rem > half || (rem === half && q & 1n)) q += 1n;
  }
  const v = Number(q) * 2 ** k;
  return m < 0n ? -v : v;
}

/** |got - m 2^e| in units in the last place of m 2^e (the ulp of a subnormal is 2^-1074). */
function ulpError(got, [m, e]) {
  if (!Number.isFinite(got)) return Infinity;
  if (m === 0n) return got === 0 ? 0 : Infinity;
  const [mg, eg] = decompose(got);
  const k = Math.max(bitLength(m) - 1 + e - 52, -1074);
  const lo = Math.min(eg, e, k);
  const diff = (mg << BigInt(eg - lo)) - (m << BigInt(e - lo));
  const abs = diff < 0n ? -diff : diff;
  return Number((abs << 20n) >> BigInt(k - lo)) / 2 ** 20;
}

/**
 * sin and cos of q pi/2 + theta, theta = t 2^et with |theta| <= pi/4 (a hair more), as exact
 * m 2^e pairs to 2^-250 of their size: the Taylor series of sin theta / theta and cos theta in
 * fixed point at 2^-W, with theta^2 from theta's top WB bits.
 */
function quadrantReference(q, t, et) {
  let theta = t;
  let e = et;
  const shift = BigInt(bitLength(theta)) - WB;
  if (shift > 0n) {
    theta >>= shift;
    e += Number(shift);
  }
  const s = BigInt(2 * e) + W;
  const z = s >= 0n ? (theta * theta) << s : (theta * theta) >> -s;
  let sinSum = ONE_W;
  let cosSum = ONE_W;
  let sinTerm = ONE_W;
  let cosTerm = ONE_W;
  for (let k = 1n; sinTerm !== 0n || cosTerm !== 0n; k++) {
    sinTerm = -(sinTerm * z) / (ONE_W * (2n * k) * (2n * k + 1n));
    cosTerm = -(cosTerm * z) / (ONE_W * (2n * k - 1n) * (2n * k));
    sinSum += sinTerm;
    cosSum += cosTerm;
  }
  const sinTheta = [theta * sinSum, e - Number(W)];
  const cosTheta = [cosSum, -Number(W)];
  const neg = ([m, x]) => [-m, x];
  switch (Number(((q % 4n) + 4n) % 4n)) {
    case 0:
      return { sin: sinTheta, cos: cosTheta };
    case 1:
      return { sin: cosTheta, cos: neg(sinTheta) };
    case 2:
      return { sin: neg(sinTheta), cos: neg(cosTheta) };
    default:
      return { sin: neg(cosTheta), cos: sinTheta };
  }
}

/** sin(2 pi u) and cos(2 pi u), exactly reduced: 4u = q + r, r a dyadic rational. */
function referenceTurns(u) {
  const [m, e] = decompose(u);
  const et = e + 2;
  if (et >= 0) return quadrantReference(m << BigInt(et), 0n, 0);
  const d = 1n << BigInt(-et);
  const q = floorDiv(m + d / 2n, d);
  return quadrantReference(q, (m - q * d) * HALF_PI, et - Number(PREC));
}

/** sin x and cos x: x - q pi/2 with pi/2 to 2^-1600 (x below 2^1024). */
function referenceRadians(x) {
  const [m, e] = decompose(x);
  const fixed = m << BigInt(e + Number(PREC));
  const q = floorDiv(2n * fixed + HALF_PI, 2n * HALF_PI);
  return quadrantReference(q, fixed - q * HALF_PI, -Number(PREC));
}

// ---------------------------------------------------------------------------------------------
// Arguments, from a seeded generator (xorshift32: every run draws the same ones).

function generator(seed) {
  let s = seed >>> 0 || 1;
  const next = () => {
    s ^= s << 13;
    s >>>= 0;
    s ^= s >>> 17;
    s ^= s << 5;
    s >>>= 0;
    return s;
  };
  return {
    /** An integer in [0, n), n <= 2^32. */
    int: (n) => Math.floor((next() / 4294967296) * n),
    /** Uniform in [0, 1) on 53 bits. */
    unit: () => (next() * 2097152 + (next() >>> 11)) / 9007199254740992,
    sign: () => (next() & 1 ? 1 : -1),
  };
}

/** The double nearest k pi / 2^j (j = 1: multiples of pi/2; 2: of pi/4). */
function nearestMultipleOfPi(k, j) {
  return roundToDouble([(k * HALF_PI) << 1n, -Number(PREC) - j]);
}

const stats = { results: 0, correctlyRounded: 0, worstUlps: 0 };

/**
 * Checks f(x) against the reference for each x: within TRIG_MAX_ERROR_ULPS of the true value
 * and no more than that from the correctly rounded double. Returns the failures (at most 10).
 */
function compare(args, functions, reference) {
  const failures = [];
  for (const x of args) {
    const exact = reference(x);
    for (const [name, f, which] of functions) {
      const got = f(x);
      const error = ulpError(got, exact[which]);
      const rounded = roundToDouble(exact[which]);
      const apart = ordinal(got) - ordinal(rounded);
      stats.results++;
      if (apart === 0n) stats.correctlyRounded++;
      stats.worstUlps = Math.max(stats.worstUlps, error);
      if (!(error <= TRIG_MAX_ERROR_ULPS) || apart > 1n || apart < -1n) {
        if (failures.length < 10) failures.push(`${name}(${x}) = ${got}: ${error} ulps`);
      }
    }
  }
  return failures;
}

const TURNS = [
  ['sinTurns', sinTurns, 'sin'],
  ['cosTurns', cosTurns, 'cos'],
];
const RADIANS = [
  ['sin', sin, 'sin'],
  ['cos', cos, 'cos'],
];

describe('sine and cosine from + - * / only', () => {
  test('sinTurns and cosTurns are within TRIG_MAX_ERROR_ULPS over [-4, 4] turns (8,000 angles)', () => {
    const random = generator(1);
    const args = [];
    for (let i = 0; i < 8000; i++) args.push(-4 + 8 * random.unit());
    expect(compare(args, TURNS, referenceTurns)).toEqual([]);
  });

  test('sinTurns is 2 pi u to the last place for tiny u, 1e-300 to 1e-5 and subnormals', () => {
    const random = generator(2);
    const args = [5e-324, -5e-324, 2.2250738585072014e-308, 1e-300, 1e-5, 2 ** -900, 2 ** -901];
    for (let i = 0; i < 2000; i++) args.push(random.sign() * 10 ** (-300 + 295 * random.unit()));
    for (let i = 0; i < 100; i++) args.push(random.sign() * random.int(2 ** 32) * 2 ** -1074);
    for (let i = 0; i < 100; i++) args.push(random.sign() * 2 ** (-1000 + 200 * random.unit()));
    expect(compare(args, TURNS, referenceTurns)).toEqual([]);
  });

  test('near every multiple of 1/8 turn in [-4, 4], 1 to 1000 ulps either side', () => {
    const random = generator(3);
    const args = [];
    for (let k = -32; k <= 32; k++) {
      for (let i = 0; i < 60; i++) {
        const steps = 1 + random.int(1000);
        // Half the offsets towards zero, half away (for k = 0, both signs of a subnormal).
        const x =
          k === 0 ? random.sign() * steps * 5e-324 : stepAway(k / 8, i & 1 ? steps : -steps);
        args.push(x);
      }
    }
    expect(compare(args, TURNS, referenceTurns)).toEqual([]);
  });

  test('sin and cos are within TRIG_MAX_ERROR_ULPS in radians up to 2^20 (5,000 angles)', () => {
    const random = generator(4);
    const args = [];
    for (let i = 0; i < 3000; i++) args.push((2 * random.unit() - 1) * 2 ** 20);
    for (let i = 0; i < 2000; i++) args.push(random.sign() * 2 ** (-30 + 50 * random.unit()));
    expect(compare(args, RADIANS, referenceRadians)).toEqual([]);
  });

  test('sin and cos near multiples of pi/2 and pi/4 up to 2^20, where the reduction cancels', () => {
    const random = generator(5);
    const args = [];
    for (let i = 0; i < 1500; i++) {
      const k = 1n + BigInt(random.int(667000));
      args.push(stepAway(nearestMultipleOfPi(k, 1), random.int(2001) - 1000));
    }
    for (let i = 0; i < 500; i++) {
      const k = 2n * BigInt(random.int(667000)) + 1n;
      args.push(stepAway(nearestMultipleOfPi(k, 2), random.int(2001) - 1000));
    }
    expect(compare(args, RADIANS, referenceRadians)).toEqual([]);
  });

  test('sin and cos beyond 2^20 radians, up to 1e308, by the BigInt reduction', () => {
    const random = generator(6);
    // 6381956970095103 2^797 is the double closest to a multiple of pi/2 (2^-61 away).
    const args = [6381956970095103 * 2 ** 797, 1e22, 1e300, Number.MAX_VALUE, 2 ** 53, 2 ** 53 - 1];
    for (let i = -20; i <= 20; i++) args.push(stepAway(2 ** 20, i));
    for (let i = 0; i < 400; i++) args.push(random.sign() * 2 ** (20 + 1003 * random.unit()));
    expect(compare(args, RADIANS, referenceRadians)).toEqual([]);
  });

  test('the results are the correctly rounded double at least 95% of the time', () => {
    // The tests above ran 21,000 angles, two functions each.
    expect(stats.results).toBeGreaterThan(40000);
    expect(stats.correctlyRounded / stats.results).toBeGreaterThan(0.95);
    expect(stats.worstUlps).toBeLessThanOrEqual(TRIG_MAX_ERROR_ULPS);
  });

  test('exact where the answer is: zeros with their sign, ones, sqrt(1/2) at odd eighths', () => {
    for (let k = -8; k <= 8; k++) {
      expect(sinTurns(k / 2)).toBe(k < 0 ? -0 : 0);
      expect(cosTurns(k + 0.25)).toBe(0);
      expect(cosTurns(k + 0.75)).toBe(0);
      expect(sinTurns(k + 0.25)).toBe(1);
      expect(sinTurns(k + 0.75)).toBe(-1);
      expect(cosTurns(k)).toBe(1);
      expect(cosTurns(k + 0.5)).toBe(-1);
      for (const eighth of [1, 3, 5, 7]) {
        const u = k + eighth / 8;
        expect(Math.abs(sinTurns(u))).toBe(Math.SQRT1_2);
        expect(Math.abs(cosTurns(u))).toBe(Math.SQRT1_2);
      }
    }
    expect(sinTurns(2 ** 53 + 2)).toBe(0);
    expect(sinTurns(-(2 ** 60))).toBe(-0);
    expect(cosTurns(2 ** 60)).toBe(1);
    expect(sinTurns(2 ** 51 + 0.5)).toBe(0);
    expect(cosTurns(2 ** 51 + 0.5)).toBe(-1);
    expect(sin(0)).toBe(0);
    expect(sin(-0)).toBe(-0);
    expect(sinTurns(-0)).toBe(-0);
    expect(cos(0)).toBe(1);
    expect(cos(-0)).toBe(1);
    expect(cosTurns(-0)).toBe(1);
    expect(sin(1e-300)).toBe(1e-300);
  });

  test('the symmetries hold bit for bit', () => {
    const random = generator(7);
    for (let i = 0; i < 2000; i++) {
      // A multiple of 2^-40 in (-4, 4), not of 1/4: u + k, u + 1/4, 1/2 - u are exact, no zeros.
      const u = (random.int(2 ** 32) * 2048 + random.int(2048)) * 2 ** -40 - 4;
      if (Number.isInteger(4 * u)) continue;
      expect(sinTurns(-u)).toBe(-sinTurns(u));
      expect(cosTurns(-u)).toBe(cosTurns(u));
      expect(sinTurns(u + 0.25)).toBe(cosTurns(u));
      expect(cosTurns(u + 0.25)).toBe(-sinTurns(u));
      expect(sinTurns(u + 0.5)).toBe(-sinTurns(u));
      expect(sinTurns(0.5 - u)).toBe(sinTurns(u));
      expect(cosTurns(0.5 - u)).toBe(-cosTurns(u));
      expect(sinTurns(u + 3)).toBe(sinTurns(u));
      expect(cosTurns(u - 5)).toBe(cosTurns(u));
      const x = random.sign() * 2 ** (-30 + 80 * random.unit());
      expect(sin(-x)).toBe(-sin(x));
      expect(cos(-x)).toBe(cos(x));
    }
  });

  test('sinCosTurns and sinCosTurnsIn write sinTurns and cosTurns bit for bit, there only', () => {
    const random = generator(8);
    const out = new Float64Array(4);
    for (let i = 0; i < 2000; i++) {
      const u =
        i < 1000 ? -4 + 8 * random.unit() : random.sign() * 10 ** (-300 + 300 * random.unit());
      const expected = [7, sinTurns(u), cosTurns(u), 7];
      out.fill(7);
      sinCosTurns(u, out, 1);
      expect([...out]).toEqual(expected);
      out.fill(7);
      out[1] = u;
      sinCosTurnsIn(out, 1);
      expect([...out]).toEqual(expected);
    }
    const plain = [0, 0];
    sinCosTurns(-0.5, plain);
    expect(plain).toEqual([-0, -1]);
    expect(Object.is(plain[0], -0)).toBe(true);
  });

  test('sinCosTurnsIn allocates nothing: no garbage collection in 1,000,000 calls', () => {
    // A child Node with a 1 MB young generation: one 16-byte number a call would cause ~16.
    // The sum goes through an array too: a local double summed across the call can be boxed.
    const script = `
      import { sinCosTurnsIn } from ${JSON.stringify(pathToFileURL(MODULE_PATH).href)};
      const b = new Float64Array(3);
      const run = (n) => {
        for (let i = 0; i < n; i++) {
          b[0] = (i % 8001) / 1000 - 4;
          sinCosTurnsIn(b, 0);
          b[2] += b[0] + b[1];
        }
      };
      run(200000);
      console.log('PROBE-BEGIN');
      run(1000000);
      console.log('PROBE-END', b[2]);`;
    const child = spawnSync(
      process.execPath,
      // No inlining: as in a caller too big to inline it, where a double argument would be boxed.
      [
        '--max-semi-space-size=1',
        '--no-turbo-inlining',
        '--trace-gc',
        '--input-type=module',
        '-e',
        script,
      ],
      { encoding: 'utf8', timeout: 60000 },
    );
    expect(child.status).toBe(0);
    const lines = child.stdout.split('\n');
    const begin = lines.indexOf('PROBE-BEGIN');
    const end = lines.findIndex((line) => line.startsWith('PROBE-END'));
    expect(begin).toBeGreaterThanOrEqual(0);
    expect(end).toBeGreaterThan(begin);
    const collections = lines
      .slice(begin, end)
      .filter((line) => /Scavenge|Mark-Compact/.test(line));
    expect(collections.length).toBeLessThanOrEqual(1);
  });

  test('sin^2 + cos^2 is within 2 ulps of 1', () => {
    const random = generator(9);
    const out = new Float64Array(2);
    let worst = 0;
    for (let i = 0; i < 5000; i++) {
      sinCosTurns(-4 + 8 * random.unit(), out);
      worst = Math.max(worst, Math.abs(out[0] * out[0] + out[1] * out[1] - 1));
      const x = (2 * random.unit() - 1) * 2 ** 20;
      worst = Math.max(worst, Math.abs(sin(x) * sin(x) + cos(x) * cos(x) - 1));
    }
    expect(worst).toBeLessThanOrEqual(2 * Number.EPSILON);
  });

  test('monotone near the extrema, in turns and in radians', () => {
    /** f(c + j h) for j from -n to n rises (rising) or falls up to j = 0, then turns. */
    function turnsAt(f, c, h, n, rising) {
      let previous = f(c - n * h);
      for (let j = -n + 1; j <= n; j++) {
        const v = f(c + j * h);
        const up = j <= 0 ? rising : !rising;
        if (up ? v < previous : v > previous) return `${c} + ${j} * ${h}: ${previous} then ${v}`;
        previous = v;
      }
      return 'monotone';
    }
    for (const h of [2 ** -20, 2 ** -26, 2 ** -30, 2 ** -40]) {
      expect(turnsAt(sinTurns, 0.25, h, 2000, true)).toBe('monotone');
      expect(turnsAt(sinTurns, -0.25, h, 2000, false)).toBe('monotone');
      expect(turnsAt(cosTurns, 0, h, 2000, true)).toBe('monotone');
      expect(turnsAt(cosTurns, 2.5, h, 2000, false)).toBe('monotone');
      expect(turnsAt(sin, nearestMultipleOfPi(1n, 1), h, 2000, true)).toBe('monotone');
      expect(turnsAt(sin, nearestMultipleOfPi(3n, 1), h, 2000, false)).toBe('monotone');
      expect(turnsAt(cos, nearestMultipleOfPi(2n, 1), h, 2000, false)).toBe('monotone');
      expect(turnsAt(cos, nearestMultipleOfPi(1000n, 1), h, 2000, true)).toBe('monotone');
    }
  });

  test('NaN for NaN and the infinities', () => {
    const out = [0, 0];
    for (const x of [NaN, Infinity, -Infinity]) {
      for (const f of [sinTurns, cosTurns, sin, cos]) expect(f(x)).toBeNaN();
      sinCosTurns(x, out);
      expect(out).toEqual([NaN, NaN]);
    }
  });

  test('the module uses no Math function but floor, trunc, abs and round', () => {
    // The code without its comments (which may name Math.sin, to say why it is not used).
    const source = readFileSync(MODULE_PATH, 'utf8')
      .replace(/\/\*[\s\S]*?\*\//g, '')
      .replace(/\/\/.*$/gm, '');
    const allowed = new Set(['floor', 'trunc', 'abs', 'round']);
    const used = [...source.matchAll(/\bMath\s*\.\s*([A-Za-z_$][\w$]*)/g)].map((m) => m[1]);
    const bound = [...source.matchAll(/\{([^{}]*)\}\s*=\s*Math\b/g)].flatMap((m) =>
      m[1].split(',').map((name) => name.trim().split(/\s*:\s*/)[0]),
    );
    expect(bound.length).toBeGreaterThan(0);
    expect([...used, ...bound].filter((name) => !allowed.has(name))).toEqual([]);
    // No other way in: Math[...], Math bound to another name, or Math passed around.
    const mentions = [...source.matchAll(/\bMath\b/g)].length;
    expect(mentions).toBe(used.length + source.match(/\}\s*=\s*Math\b/g).length);
    expect(source).not.toMatch(/\*\*/);
  });
});
