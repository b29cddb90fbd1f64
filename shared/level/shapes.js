/**
 * The basic shapes (rect, circle, ellipse, line, polyline, polygon) and path
 * as subpaths of primitives in the element's own coordinates, following the
 * SVG 2 shape definitions: a rect's rx/ry default to each other and are
 * clamped to half its size; a missing length is 0; a polyline or polygon with
 * an odd number of coordinates is an error rather than silently truncated.
 */
import { attr } from './dom.js';
import { parseLength, parseNumberList } from './numbers.js';
import { parsePathData } from './path.js';
import { quote } from './problems.js';

/** @typedef {import('./path.js').Subpath} Subpath */
/** @typedef {import('./path.js').Point} Point */
/** @typedef {{ code: string, what: string }} ShapeError */

export const SHAPES = Object.freeze([
  'path',
  'rect',
  'circle',
  'ellipse',
  'line',
  'polyline',
  'polygon',
]);

/**
 * Reads length attributes; the first bad one is the error.
 * @param {Element} el
 * @param {string[]} names
 * @returns {{ values: Record<string, number | null> } | { error: ShapeError }}
 */
function lengths(el, names) {
  /** @type {Record<string, number | null>} */
  const values = {};
  for (const name of names) {
    const text = attr(el, name);
    if (text === null || text.trim() === '' || text.trim() === 'auto') {
      values[name] = null;
      continue;
    }
    const length = parseLength(text);
    if ('error' in length) {
      return {
        error:
          length.error === 'unit'
            ? {
                code: 'UNIT_UNSUPPORTED',
                what: `${name}=${quote(text)} uses the unit ${quote(length.unit ?? '')}, which has no fixed size.`,
              }
            : { code: 'NUMBER_INVALID', what: `${name}=${quote(text)} is not a number.` },
      };
    }
    if (!Number.isFinite(length.value)) {
      return {
        error: {
          code: 'COORDINATE_OUT_OF_RANGE',
          what: `${name}=${quote(text)} is not a finite number.`,
        },
      };
    }
    values[name] = length.value;
  }
  return { values };
}

/**
 * A full ellipse as two half arcs, starting at its rightmost point.
 * @param {number} cx
 * @param {number} cy
 * @param {number} rx
 * @param {number} ry
 * @returns {Subpath}
 */
export function ellipseSubpath(cx, cy, rx, ry) {
  const arc = (/** @type {Point} */ to) => ({
    kind: /** @type {const} */ ('A'),
    rx,
    ry,
    rotationDeg: 0,
    largeArc: false,
    sweep: true,
    to,
  });
  return { start: [cx + rx, cy], items: [arc([cx - rx, cy]), arc([cx + rx, cy])], closed: true };
}

/**
 * @param {number} x
 * @param {number} y
 * @param {number} w
 * @param {number} h
 * @param {number} rx
 * @param {number} ry
 * @returns {Subpath}
 */
function rectSubpath(x, y, w, h, rx, ry) {
  /** @param {Point} to */
  const line = (to) => ({ kind: /** @type {const} */ ('L'), to });
  if (rx === 0 || ry === 0) {
    return {
      start: [x, y],
      items: [line([x + w, y]), line([x + w, y + h]), line([x, y + h])],
      closed: true,
    };
  }
  /** @param {Point} to */
  const corner = (to) => ({
    kind: /** @type {const} */ ('A'),
    rx,
    ry,
    rotationDeg: 0,
    largeArc: false,
    sweep: true,
    to,
  });
  return {
    start: [x + rx, y],
    items: [
      line([x + w - rx, y]),
      corner([x + w, y + ry]),
      line([x + w, y + h - ry]),
      corner([x + w - rx, y + h]),
      line([x + rx, y + h]),
      corner([x, y + h - ry]),
      line([x, y + ry]),
      corner([x + rx, y]),
    ],
    closed: true,
  };
}

/**
 * @param {Element} el  one of SHAPES
 * @param {{ maxPathChars: number }} limits
 * @returns {{ subpaths: Subpath[], empty?: string } | { error: ShapeError }}
 *   `empty` says why a shape draws nothing (zero size), which is not an error by itself
 */
export function shapeGeometry(el, limits) {
  switch (el.localName) {
    case 'path': {
      const d = attr(el, 'd') ?? '';
      if (d.length > limits.maxPathChars) {
        return {
          error: {
            code: 'PATH_TOO_LONG',
            what: `Its path data is ${d.length} characters long; the limit is ${limits.maxPathChars}.`,
          },
        };
      }
      if (d.trim() === '') return { subpaths: [], empty: 'it has no path data' };
      const parsed = parsePathData(d);
      if ('error' in parsed) {
        const near = d.slice(parsed.offset, parsed.offset + 16);
        const where = near.trim() === '' ? 'at the end' : `near ${quote(near, 16)}`;
        return {
          error: {
            code: 'PATH_INVALID',
            what: `Its path data is invalid at character ${parsed.offset + 1} (${where}): ${parsed.error}.`,
          },
        };
      }
      return { subpaths: parsed.subpaths };
    }
    case 'rect': {
      const r = lengths(el, ['x', 'y', 'width', 'height', 'rx', 'ry']);
      if ('error' in r) return r;
      const { x, y, width, height } = r.values;
      const w = width ?? 0;
      const h = height ?? 0;
      if (!(w > 0 && h > 0)) return { subpaths: [], empty: `its size is ${w} × ${h}` };
      let rx = r.values.rx ?? r.values.ry ?? 0;
      let ry = r.values.ry ?? r.values.rx ?? 0;
      rx = Math.min(Math.abs(rx), w / 2);
      ry = Math.min(Math.abs(ry), h / 2);
      return { subpaths: [rectSubpath(x ?? 0, y ?? 0, w, h, rx, ry)] };
    }
    case 'circle': {
      const c = lengths(el, ['cx', 'cy', 'r']);
      if ('error' in c) return c;
      const r = c.values.r ?? 0;
      if (!(r > 0)) return { subpaths: [], empty: `its radius is ${r}` };
      return { subpaths: [ellipseSubpath(c.values.cx ?? 0, c.values.cy ?? 0, r, r)] };
    }
    case 'ellipse': {
      const e = lengths(el, ['cx', 'cy', 'rx', 'ry']);
      if ('error' in e) return e;
      const rx = e.values.rx ?? e.values.ry ?? 0;
      const ry = e.values.ry ?? e.values.rx ?? 0;
      if (!(rx > 0 && ry > 0)) return { subpaths: [], empty: `its radii are ${rx} and ${ry}` };
      return { subpaths: [ellipseSubpath(e.values.cx ?? 0, e.values.cy ?? 0, rx, ry)] };
    }
    case 'line': {
      const l = lengths(el, ['x1', 'y1', 'x2', 'y2']);
      if ('error' in l) return l;
      const v = l.values;
      return {
        subpaths: [
          {
            start: [v.x1 ?? 0, v.y1 ?? 0],
            items: [{ kind: 'L', to: [v.x2 ?? 0, v.y2 ?? 0] }],
            closed: false,
          },
        ],
      };
    }
    default: {
      // polyline, polygon
      const text = attr(el, 'points') ?? '';
      const list = parseNumberList(text);
      if (!list || list.length % 2 === 1) {
        return {
          error: {
            code: 'POINTS_INVALID',
            what: list
              ? `Its points list has an odd number of coordinates (${list.length}).`
              : `Its points list ${quote(text, 32)} has something that is not a number.`,
          },
        };
      }
      if (list.length < 4) return { subpaths: [], empty: 'it has fewer than two points' };
      /** @type {Point[]} */
      const pts = [];
      for (let i = 0; i < list.length; i += 2) pts.push([list[i], list[i + 1]]);
      return {
        subpaths: [
          {
            start: pts[0],
            items: pts.slice(1).map((to) => ({ kind: /** @type {const} */ ('L'), to })),
            closed: el.localName === 'polygon',
          },
        ],
      };
    }
  }
}

/**
 * Whether every number in the geometry is finite, before flattening.
 * @param {Subpath[]} subpaths
 */
export function geometryIsFinite(subpaths) {
  const finite = (/** @type {Point} */ p) => Number.isFinite(p[0]) && Number.isFinite(p[1]);
  for (const sub of subpaths) {
    if (!finite(sub.start)) return false;
    for (const item of sub.items) {
      if (!finite(item.to)) return false;
      if (item.kind === 'C' && !(finite(item.c1) && finite(item.c2))) return false;
      if (item.kind === 'Q' && !finite(item.c)) return false;
      if (
        item.kind === 'A' &&
        !(Number.isFinite(item.rx) && Number.isFinite(item.ry) && Number.isFinite(item.rotationDeg))
      ) {
        return false;
      }
    }
  }
  return true;
}
