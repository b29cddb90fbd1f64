/**
 * 2D affine transforms as SVG writes them: matrix(a b c d e f) maps (x, y) to
 * (a x + c y + e, b x + d y + f). A transform list "A B" applies B first, so
 * its matrix is A × B; an element's matrix to root user units (its CTM) is the
 * product of its ancestors' lists, outermost first, and its own.
 */
import { parseNumberList } from './numbers.js';

/** @typedef {[number, number, number, number, number, number]} Matrix */

/** @type {Readonly<Matrix>} */
export const IDENTITY = Object.freeze([1, 0, 0, 1, 0, 0]);

/**
 * m × n: the transform that applies n, then m.
 * @param {Readonly<Matrix>} m
 * @param {Readonly<Matrix>} n
 * @returns {Matrix}
 */
export function multiply(m, n) {
  return [
    m[0] * n[0] + m[2] * n[1],
    m[1] * n[0] + m[3] * n[1],
    m[0] * n[2] + m[2] * n[3],
    m[1] * n[2] + m[3] * n[3],
    m[0] * n[4] + m[2] * n[5] + m[4],
    m[1] * n[4] + m[3] * n[5] + m[5],
  ];
}

/**
 * @param {Readonly<Matrix>} m
 * @param {number} x
 * @param {number} y
 * @returns {[number, number]}
 */
export function apply(m, x, y) {
  return [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
}

/** @param {Readonly<Matrix>} m */
export function determinant(m) {
  return m[0] * m[3] - m[1] * m[2];
}

/**
 * The largest singular value of the linear part: how much the transform can
 * stretch a length. For [a c; b d], with S = a² + b² + c² + d² and D = ad - bc,
 * σ_max² = (S + sqrt(S² - 4D²)) / 2.
 * @param {Readonly<Matrix>} m
 */
export function maxStretch(m) {
  const s = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3];
  const d = determinant(m);
  return Math.sqrt((s + Math.sqrt(Math.max(0, s * s - 4 * d * d))) / 2);
}

/**
 * Whether the linear part is a rotation (or reflection) times a uniform scale,
 * so circles stay circles: its columns are orthogonal and of equal length.
 * @param {Readonly<Matrix>} m
 */
export function isSimilarity(m) {
  const s = m[0] * m[0] + m[1] * m[1] + m[2] * m[2] + m[3] * m[3];
  const lengths = m[0] * m[0] + m[1] * m[1] - (m[2] * m[2] + m[3] * m[3]);
  const dot = m[0] * m[2] + m[1] * m[3];
  return Math.abs(lengths) <= 1e-9 * s && Math.abs(dot) <= 1e-9 * s;
}

/**
 * cos and sin of an angle in degrees, exact at multiples of 90° so that
 * rotate(90) gives a clean matrix instead of 6e-17 noise.
 * @param {number} deg
 * @returns {[number, number]}
 */
export function cosSinDeg(deg) {
  const turns = deg / 90;
  if (Number.isInteger(turns)) {
    const k = ((turns % 4) + 4) % 4;
    return /** @type {[number, number]} */ (
      [
        [1, 0],
        [0, 1],
        [-1, 0],
        [0, -1],
      ][k]
    );
  }
  const rad = (deg * Math.PI) / 180;
  return [Math.cos(rad), Math.sin(rad)];
}

/** @param {number} deg */
function tanDeg(deg) {
  const [c, s] = cosSinDeg(deg);
  return s / c;
}

/** Allowed argument counts per transform function. */
const ARITY = Object.freeze({
  matrix: [6],
  translate: [1, 2],
  scale: [1, 2],
  rotate: [1, 3],
  skewX: [1],
  skewY: [1],
});

/**
 * @param {string} name
 * @param {number[]} a
 * @returns {Matrix}
 */
function fromFunction(name, a) {
  switch (name) {
    case 'matrix':
      return /** @type {Matrix} */ (a.slice(0, 6));
    case 'translate':
      return [1, 0, 0, 1, a[0], a[1] ?? 0];
    case 'scale':
      return [a[0], 0, 0, a[1] ?? a[0], 0, 0];
    case 'rotate': {
      const [c, s] = cosSinDeg(a[0]);
      const [cx, cy] = [a[1] ?? 0, a[2] ?? 0];
      // translate(cx, cy) rotate(a) translate(-cx, -cy)
      return [c, s, -s, c, cx - c * cx + s * cy, cy - s * cx - c * cy];
    }
    case 'skewX':
      return [1, 0, tanDeg(a[0]), 1, 0, 0];
    default: // skewY
      return [1, tanDeg(a[0]), 0, 1, 0, 0];
  }
}

const FUNCTION = /\s*,?\s*([A-Za-z]+)\s*\(([^()]*)\)\s*/y;

/**
 * Parses a transform attribute.
 * @param {string} text
 * @returns {{ matrix: Matrix } | { error: string }}
 */
export function parseTransform(text) {
  /** @type {Matrix} */
  let m = [...IDENTITY];
  if (text.trim() === '') return { matrix: m };
  let i = 0;
  let first = true;
  while (i < text.length) {
    FUNCTION.lastIndex = i;
    const f = FUNCTION.exec(text);
    if (!f || (first && text.slice(i).trimStart().startsWith(','))) {
      return { error: `cannot read it after ${i === 0 ? 'the start' : `character ${i}`}` };
    }
    const name = f[1];
    const arity = ARITY[/** @type {keyof typeof ARITY} */ (name)];
    if (!arity) return { error: `${name}() is not a transform function` };
    const args = parseNumberList(f[2]);
    if (!args || !arity.includes(args.length)) {
      return { error: `${name}() takes ${arity.join(' or ')} numbers` };
    }
    m = multiply(m, fromFunction(name, args));
    i = FUNCTION.lastIndex;
    first = false;
  }
  return { matrix: m };
}
