/**
 * What one <filter> costs to paint: the per-pixel cost of its primitives (RENDER_COSTS), how
 * far beyond a pixel it reads, and which of its parameters are past their bounds (LIMITS).
 * A filter is read once (readFilter); its cost is then taken for each object it is drawn on
 * (filterCost), since sizes in user units become pixels through that object's transforms.
 */
import { attr, childElements, isSvg } from './dom.js';
import { RENDER_COSTS } from './limits.js';
import { parseNumber, parseNumberList } from './numbers.js';

/** @typedef {typeof import('./limits.js').LIMITS} Limits */

/** The filter primitives (Filter Effects 1, section 9), each a step of the chain. */
export const PRIMITIVES = new Set(Object.keys(RENDER_COSTS.primitiveNsPerPx));

/**
 * @typedef {object} Primitive
 * @property {Element} el
 * @property {string} name
 * @property {number} size      the size that drives its cost, in the filter's primitive units:
 *   stdDeviation, radius or scale (the larger of a pair); 0 when none
 * @property {number} count     kernel entries, octaves or merge inputs; 0 when none
 * @property {number} shift     |dx| + |dy| of an offset or a drop shadow, primitive units
 */

/**
 * @typedef {object} FilterInfo
 * @property {Element} el
 * @property {Primitive[]} primitives
 * @property {boolean} boxUnits      primitiveUnits="objectBoundingBox"
 * @property {boolean} regionInUserSpace  filterUnits="userSpaceOnUse"
 * @property {[string | null, string | null, string | null, string | null]} region  x, y, width, height
 */

/**
 * A pair of numbers ("2" or "2 3"), or null when it cannot be read.
 * @param {string | null} text
 * @param {number} fallback
 * @returns {[number, number] | null}
 */
function pair(text, fallback) {
  if (text === null) return [fallback, fallback];
  const v = parseNumberList(text);
  if (!v || v.length < 1 || v.length > 2 || !v.every(Number.isFinite)) return null;
  return [v[0], v[1] ?? v[0]];
}

/**
 * Reads a filter's primitives. Problems are returned, not thrown: `tooComplex` says why the
 * filter cannot be kept; `lowered` lists the numOctaves values lowered to the bound (a
 * change nobody can see), as [element, attribute, new value].
 * @param {Element} el  a <filter>
 * @param {Limits} limits
 * @returns {{ info: FilterInfo, tooComplex: string | null, lowered: [Element, string, string][] }}
 */
export function readFilter(el, limits) {
  /** @type {Primitive[]} */
  const primitives = [];
  /** @type {[Element, string, string][]} */
  const lowered = [];
  /** @type {string | null} */
  let tooComplex = null;
  let steps = 0;
  for (const child of childElements(el)) {
    if (!isSvg(child) || !PRIMITIVES.has(child.localName)) continue;
    const name = child.localName;
    const p = { el: child, name, size: 0, count: 0, shift: 0 };
    steps += 1;
    switch (name) {
      case 'feGaussianBlur':
      case 'feDropShadow': {
        const sd = pair(attr(child, 'stdDeviation'), name === 'feDropShadow' ? 2 : 0);
        p.size = sd ? Math.max(0, sd[0], sd[1]) : 0;
        if (name === 'feDropShadow') {
          const dx = parseNumber(attr(child, 'dx') ?? '2');
          const dy = parseNumber(attr(child, 'dy') ?? '2');
          p.shift =
            (Number.isFinite(dx) ? Math.abs(dx) : 0) + (Number.isFinite(dy) ? Math.abs(dy) : 0);
        }
        break;
      }
      case 'feMorphology': {
        const r = pair(attr(child, 'radius'), 0);
        p.size = r ? Math.max(0, r[0], r[1]) : 0;
        break;
      }
      case 'feDisplacementMap': {
        const scale = parseNumber(attr(child, 'scale') ?? '0');
        p.size = Number.isFinite(scale) ? Math.abs(scale) : 0;
        break;
      }
      case 'feOffset': {
        const dx = parseNumber(attr(child, 'dx') ?? '0');
        const dy = parseNumber(attr(child, 'dy') ?? '0');
        p.shift =
          (Number.isFinite(dx) ? Math.abs(dx) : 0) + (Number.isFinite(dy) ? Math.abs(dy) : 0);
        break;
      }
      case 'feConvolveMatrix': {
        const order = pair(attr(child, 'order'), 3);
        // A wrong order or kernel disables the filter in a browser; it then costs nothing.
        const ok = order !== null && order.every((o) => Number.isInteger(o) && o >= 1);
        p.count = ok ? order[0] * order[1] : 0;
        if (p.count > limits.maxConvolveKernel) {
          tooComplex ??= `its feConvolveMatrix${idText(child)} has a ${order?.[0]} × ${order?.[1]} kernel, more than ${limits.maxConvolveKernel} entries`;
        }
        break;
      }
      case 'feTurbulence': {
        const text = attr(child, 'numOctaves');
        const octaves = text === null ? 1 : parseNumber(text);
        p.count = Number.isFinite(octaves) ? Math.max(0, Math.floor(octaves)) : 1;
        if (p.count > limits.maxTurbulenceOctaves) {
          lowered.push([child, 'numOctaves', String(limits.maxTurbulenceOctaves)]);
          p.count = limits.maxTurbulenceOctaves;
        }
        break;
      }
      case 'feMerge': {
        const inputs = childElements(child).filter((c) => isSvg(c, 'feMergeNode')).length;
        p.count = inputs;
        steps += inputs;
        break;
      }
      default:
    }
    primitives.push(p);
  }
  if (steps > limits.maxFilterPrimitives) {
    tooComplex = `it has ${steps} primitives (feMergeNode inputs included), more than ${limits.maxFilterPrimitives}`;
  }
  const units = attr(el, 'primitiveUnits');
  return {
    info: {
      el,
      primitives,
      boxUnits: units !== null && units.trim() === 'objectBoundingBox',
      regionInUserSpace: attr(el, 'filterUnits')?.trim() === 'userSpaceOnUse',
      region: [attr(el, 'x'), attr(el, 'y'), attr(el, 'width'), attr(el, 'height')],
    },
    tooComplex,
    lowered,
  };
}

/** @param {Element} el */
function idText(el) {
  const id = attr(el, 'id');
  return id === null ? '' : ` "${id.slice(0, 40)}"`;
}

/**
 * A cost table read at x: linear between its points, flat past its ends.
 * @param {number | ReadonlyArray<readonly [number, number]>} table
 * @param {number} x
 */
export function costAt(table, x) {
  if (typeof table === 'number') return table;
  if (x <= table[0][0]) return table[0][1];
  for (let k = 1; k < table.length; k += 1) {
    const [x1, y1] = table[k];
    if (x <= x1) {
      const [x0, y0] = table[k - 1];
      return y0 + ((y1 - y0) * (x - x0)) / (x1 - x0);
    }
  }
  return table[table.length - 1][1];
}

/**
 * What a filter costs on one object.
 * @param {FilterInfo} info
 * @param {number} pxPerUnit  px at full size per primitive unit on that object (the object's
 *   stretch times the page's scale, or its bounding box's size in px for objectBoundingBox)
 * @param {Limits} limits
 * @returns {{ nsPerPx: number, reachPx: number, over: string | null }}
 *   nsPerPx: per px of the filter region; reachPx: how far beyond a pixel the chain reads;
 *   over: why a parameter is past its bound, or null
 */
export function filterCost(info, pxPerUnit, limits) {
  const table = RENDER_COSTS.primitiveNsPerPx;
  let nsPerPx = 0;
  let reachPx = 0;
  /** @type {string | null} */
  let over = null;
  for (const p of info.primitives) {
    const sizePx = p.size * pxPerUnit;
    const shiftPx = p.shift * pxPerUnit;
    let x = 0;
    switch (p.name) {
      case 'feGaussianBlur':
      case 'feDropShadow':
        x = sizePx;
        reachPx += 3 * sizePx + shiftPx;
        if (sizePx > limits.maxBlurPx) {
          over ??= `its ${p.name}${idText(p.el)} blurs ${Math.round(sizePx)} px at full size (stdDeviation ${p.size}), more than ${limits.maxBlurPx} px`;
        }
        if (p.name === 'feDropShadow') {
          nsPerPx += costAt(table.feGaussianBlur, sizePx);
        }
        break;
      case 'feMorphology':
        x = sizePx;
        reachPx += sizePx;
        if (sizePx > limits.maxMorphologyPx) {
          over ??= `its feMorphology${idText(p.el)} has a radius of ${Math.round(sizePx)} px at full size (radius ${p.size}), more than ${limits.maxMorphologyPx} px`;
        }
        break;
      case 'feDisplacementMap':
        x = sizePx;
        reachPx += sizePx / 2;
        if (sizePx > limits.maxDisplacementPx) {
          over ??= `its feDisplacementMap${idText(p.el)} moves pixels ${Math.round(sizePx)} px at full size (scale ${p.size}), more than ${limits.maxDisplacementPx} px`;
        }
        break;
      case 'feOffset':
        reachPx += shiftPx;
        break;
      default:
        x = p.count;
    }
    nsPerPx += costAt(table[p.name], x);
  }
  return { nsPerPx, reachPx, over };
}
