/**
 * Geometry for the render budget (render-budget.js): the extent of what a shape draws, read
 * from its attributes (path data through path-extent.js), and axis-aligned boxes in root user
 * units, [minX, minY, maxX, maxY].
 */
import { attr } from './dom.js';
import { dataImageSize } from './image-size.js';
import { pathExtent, pointsExtent } from './path-extent.js';
import { lengthOf } from './render-style.js';

/** @typedef {import('./transform.js').Matrix} Matrix */
/** @typedef {import('./path-extent.js').PathExtent} PathExtent */

/** @returns {number[]} a box holding nothing */
export const emptyBox = () => [Infinity, Infinity, -Infinity, -Infinity];

/** @param {number[]} b */
export const isEmpty = (b) => !(b[2] >= b[0] && b[3] >= b[1]);

/**
 * The root-space box of a local box under m.
 * @param {Readonly<Matrix>} m
 * @param {number} x0
 * @param {number} y0
 * @param {number} x1
 * @param {number} y1
 * @returns {number[]}
 */
export function boxUnder(m, x0, y0, x1, y1) {
  const ax = [m[0] * x0, m[0] * x1];
  const cx = [m[2] * y0, m[2] * y1];
  const by = [m[1] * x0, m[1] * x1];
  const dy = [m[3] * y0, m[3] * y1];
  return [
    Math.min(...ax) + Math.min(...cx) + m[4],
    Math.min(...by) + Math.min(...dy) + m[5],
    Math.max(...ax) + Math.max(...cx) + m[4],
    Math.max(...by) + Math.max(...dy) + m[5],
  ];
}

/**
 * Grows `into` to hold `box`.
 * @param {number[]} into
 * @param {number[]} box
 */
export function unite(into, box) {
  into[0] = Math.min(into[0], box[0]);
  into[1] = Math.min(into[1], box[1]);
  into[2] = Math.max(into[2], box[2]);
  into[3] = Math.max(into[3], box[3]);
}

/**
 * A box scaled about its centre (what an animated scale may make of it).
 * @param {number[]} b
 * @param {number} k
 */
export function grow(b, k) {
  if (k === 1) return b;
  const cx = (b[0] + b[2]) / 2;
  const cy = (b[1] + b[3]) / 2;
  const hw = ((b[2] - b[0]) * k) / 2;
  const hh = ((b[3] - b[1]) * k) / 2;
  return [cx - hw, cy - hh, cx + hw, cy + hh];
}

/**
 * @param {number} minX
 * @param {number} minY
 * @param {number} maxX
 * @param {number} maxY
 * @param {number} travelX
 * @param {number} travelY
 * @param {number} vertices
 * @param {number} subpaths
 * @param {number} edges
 * @returns {PathExtent}
 */
const extent = (minX, minY, maxX, maxY, travelX, travelY, vertices, subpaths, edges) => ({
  minX,
  minY,
  maxX,
  maxY,
  travelX,
  travelY,
  vertices,
  subpaths,
  edges,
});

/**
 * What a shape or image draws, in local user units; null when it draws nothing.
 * @param {Element} el
 * @param {number[]} vp  its viewport's width and height (what % means)
 * @param {number} fontSize  what em means
 * @param {(name: string) => string[]} animated  values an animation gives an attribute
 * @returns {PathExtent | null}
 */
export function shapeExtent(el, vp, fontSize, animated) {
  const [vw, vh] = vp;
  const diagonal = Math.hypot(vw, vh) / Math.SQRT2;
  const len = (/** @type {string} */ name, /** @type {number} */ pct, fallback = 0) => {
    const text = attr(el, name);
    return text === null ? fallback : lengthOf(text, pct, fontSize);
  };
  switch (el.localName) {
    case 'rect':
    case 'image': {
      const x = len('x', vw);
      const y = len('y', vh);
      let w = len('width', vw, NaN);
      let h = len('height', vh, NaN);
      if (el.localName === 'image' && (Number.isNaN(w) || Number.isNaN(h))) {
        // An image without a size is drawn at its own size in pixels (SVG 2: auto).
        const href = attr(el, 'href') ?? attr(el, 'href', 'http://www.w3.org/1999/xlink') ?? '';
        const size = dataImageSize(href.trim());
        if (Number.isNaN(w)) w = size?.width ?? 0;
        if (Number.isNaN(h)) h = size?.height ?? 0;
      }
      if (!(w > 0 && h > 0) || !Number.isFinite(x + y + w + h)) return null;
      return extent(x, y, x + w, y + h, 2 * w, 2 * h, 0, 0, 4);
    }
    case 'circle':
    case 'ellipse': {
      const cx = len('cx', vw);
      const cy = len('cy', vh);
      let a = el.localName === 'circle' ? len('r', diagonal) : len('rx', vw, NaN);
      let b = el.localName === 'circle' ? a : len('ry', vh, NaN);
      if (Number.isNaN(a)) a = b;
      if (Number.isNaN(b)) b = a;
      if (!(a > 0 && b > 0) || !Number.isFinite(cx + cy + a + b)) return null;
      return extent(cx - a, cy - b, cx + a, cy + b, 4 * a, 4 * b, 0, 0, 4);
    }
    case 'line': {
      const x1 = len('x1', vw);
      const y1 = len('y1', vh);
      const x2 = len('x2', vw);
      const y2 = len('y2', vh);
      if (!Number.isFinite(x1 + y1 + x2 + y2)) return null;
      const [minX, maxX] = x1 < x2 ? [x1, x2] : [x2, x1];
      const [minY, maxY] = y1 < y2 ? [y1, y2] : [y2, y1];
      return extent(minX, minY, maxX, maxY, maxX - minX, maxY - minY, 2, 1, 1);
    }
    case 'path':
    case 'polyline':
    case 'polygon': {
      // An animation of d or points draws each of its values in turn: all count.
      const name = el.localName === 'path' ? 'd' : 'points';
      /** @type {PathExtent | null} */
      let e = null;
      for (const text of [attr(el, name) ?? '', ...animated(name)]) {
        const one =
          name === 'd' ? pathExtent(text) : pointsExtent(text, el.localName === 'polygon');
        if (one.vertices === 0) continue;
        if (e === null) e = one;
        else {
          e.minX = Math.min(e.minX, one.minX);
          e.minY = Math.min(e.minY, one.minY);
          e.maxX = Math.max(e.maxX, one.maxX);
          e.maxY = Math.max(e.maxY, one.maxY);
          e.travelX += one.travelX;
          e.travelY += one.travelY;
          e.vertices = Math.max(e.vertices, one.vertices);
          e.subpaths = Math.max(e.subpaths, one.subpaths);
          e.edges += one.edges;
        }
      }
      return e;
    }
    default:
      return null;
  }
}
