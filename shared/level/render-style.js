/**
 * The styles the render budget reads (render-budget.js): which properties an element sets
 * (presentation attributes, then its style attribute, as the sanitizer keeps them: styles.js),
 * what it inherits, and CSS lengths and font sizes in user units. Only the properties that
 * change what painting costs are read. Also the one rule the budget sets on style sheets:
 * which declarations a <style> rule may not hold (sheetDeclarationKept).
 */
import { attr } from './dom.js';
import { parseNumber, UNIT_PX } from './numbers.js';

/** @typedef {import('./styles.js').Styles} Styles */

/** Properties the budget reads. */
export const READ = Object.freeze([
  'fill',
  'stroke',
  'stroke-width',
  'stroke-miterlimit',
  'stroke-dasharray',
  'font-size',
  'font',
  'filter',
  'mask',
  'clip-path',
  'marker',
  'marker-start',
  'marker-mid',
  'marker-end',
  'opacity',
  'mix-blend-mode',
  'isolation',
  'display',
  'overflow',
]);
const READ_SET = new Set(READ);

/**
 * @typedef {object} Inherited
 * @property {string[]} fill      every value the fill may take (its own, then animated ones)
 * @property {string[]} stroke
 * @property {number} strokeWidth  local user units; Infinity when it cannot be read
 * @property {number} fontSize     local user units; Infinity when it cannot be read
 * @property {number} miter
 * @property {number} dashPeriod  local user units a dash pattern repeats over (Infinity: none)
 * @property {(string | null)[]} markers  marker-start, -mid and -end values
 */

/** What the root inherits: the initial values. */
export const INITIAL = Object.freeze(
  /** @type {Inherited} */ ({
    fill: ['black'],
    stroke: ['none'],
    strokeWidth: 1,
    fontSize: 16,
    miter: 4,
    dashPeriod: Infinity,
    markers: [null, null, null],
  }),
);

const FONT_KEYWORDS = /** @type {Record<string, number>} */ ({
  'xx-small': 9,
  'x-small': 10,
  small: 13,
  medium: 16,
  large: 18,
  'x-large': 24,
  'xx-large': 32,
  'xxx-large': 48,
});
const LENGTH = /^([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)([a-zA-Z%]*)$/;
const LOCAL_URL = /url\(\s*(["']?)#([^\s()"'\\<>]+)\1\s*\)/;

/**
 * The id a property value refers to (url(#id)), or null.
 * @param {string | null | undefined} value
 */
export function referenceId(value) {
  if (!value) return null;
  const m = LOCAL_URL.exec(value);
  return m ? m[2] : null;
}

/** @param {string} value */
export const isNone = (value) => value.trim().toLowerCase() === 'none';

/**
 * A CSS length in user units: numbers, absolute units, % of `percentOf`, em and ex of
 * `fontSize`; NaN when it cannot be read.
 * @param {string} text
 * @param {number} percentOf
 * @param {number} fontSize
 */
export function lengthOf(text, percentOf, fontSize) {
  const m = LENGTH.exec(text.trim());
  if (!m) return NaN;
  const v = Number(m[1]);
  const unit = m[2].toLowerCase();
  if (unit === '%') return (v * percentOf) / 100;
  if (unit === 'em') return v * fontSize;
  if (unit === 'ex') return (v * fontSize) / 2;
  if (unit === 'rem') return v * 16;
  const scale = UNIT_PX[/** @type {keyof typeof UNIT_PX} */ (unit)];
  return scale === undefined ? NaN : v * scale;
}

/**
 * A font-size value in user units, given the inherited size.
 * @param {string} text
 * @param {number} inherited
 */
export function fontSizeOf(text, inherited) {
  const t = text.trim().toLowerCase();
  if (t in FONT_KEYWORDS) return FONT_KEYWORDS[t];
  if (t === 'larger') return inherited * 1.2;
  if (t === 'smaller') return inherited / 1.2;
  return lengthOf(t, inherited, inherited);
}

/**
 * The font size a `font` shorthand sets: its largest token that is a size (a "12px/1.5"
 * token counts its size), or NaN.
 * @param {string} text
 * @param {number} inherited
 */
export function fontShorthandSize(text, inherited) {
  let size = NaN;
  for (const token of text.split(/\s+/)) {
    const v = fontSizeOf(token.split('/')[0], inherited);
    if (Number.isFinite(v)) size = Number.isFinite(size) ? Math.max(size, v) : v;
  }
  return size;
}

/**
 * The length a stroke-dasharray repeats over, user units (Infinity: no dashes): the sum of its
 * lengths, twice over when their count is odd; a browser draws no dashes for a negative
 * length or a sum of 0.
 * @param {string} text
 * @param {number} percentOf
 * @param {number} fontSize
 */
export function dashPeriodOf(text, percentOf, fontSize) {
  if (isNone(text)) return Infinity;
  const lengths = text
    .trim()
    .split(/[\s,]+/)
    .map((t) => lengthOf(t, percentOf, fontSize));
  if (lengths.length === 0 || lengths.some((v) => !(v >= 0))) return Infinity;
  const sum = lengths.reduce((a, b) => a + b, 0) * (lengths.length % 2 ? 2 : 1);
  return sum > 0 ? sum : Infinity;
}

/**
 * The effect properties: what each refers to (a filter, mask, clip path, marker) is costed per
 * object where it is set, so a <style> rule may not set their url() and an animation may not
 * switch them (render-budget.js).
 */
export const EFFECT_PROPERTIES = new Set([
  'filter',
  'mask',
  'clip-path',
  'marker',
  'marker-start',
  'marker-mid',
  'marker-end',
]);

/**
 * Whether a <style> rule may hold a declaration: not a filter (but none), and no url() of a
 * mask, clip path or marker. A rule reaches objects its selector picks, which the render budget
 * cannot tell before the browser does, and a filter or a mask costs by the object it is drawn
 * on; set on the object itself, each is costed where it is drawn. Fills and strokes may refer
 * to gradients and patterns: those are charged to every object a rule could reach.
 * @param {string} name  a property, in lower case
 * @param {string} value
 */
export function sheetDeclarationKept(name, value) {
  if (name === 'filter') return isNone(value);
  return !(EFFECT_PROPERTIES.has(name) && /url\(/i.test(value));
}

/**
 * An element's own values of the properties READ, as the sanitizer keeps them: presentation
 * attributes, then its style attribute, which wins (no <style> rule can beat it: !important is
 * dropped from rules).
 * @param {Element} el
 * @param {Styles} styles
 * @returns {Map<string, string>}
 */
export function ownProperties(el, styles) {
  /** @type {Map<string, string>} */
  const props = new Map();
  for (const name of READ) {
    const text = attr(el, name);
    if (text === null) continue;
    const kept = styles.value(el, name, text);
    if (kept !== null && 'value' in kept) props.set(name, kept.value);
  }
  if (attr(el, 'style') !== null) {
    for (const [name, value] of styles.styleAttribute(el).declarations) {
      if (READ_SET.has(name)) props.set(name, value);
    }
  }
  return props;
}

/**
 * What an element passes on to its children, from what it inherits, its own properties and
 * the values its animations give them.
 * @param {Inherited} up
 * @param {Map<string, string>} props
 * @param {(name: string) => string[]} animated  values an animation gives a property
 * @param {number} diagonal  its viewport's diagonal over √2 (what % of a stroke width means)
 * @returns {Inherited}
 */
export function inherit(up, props, animated, diagonal) {
  /** @type {Inherited} */
  const inh = { ...up };
  for (const key of /** @type {const} */ (['fill', 'stroke'])) {
    const own = props.get(key);
    const values = animated(key);
    const set = own !== undefined && own.trim() !== 'inherit';
    if (set || values.length > 0)
      inh[key] = [...(set ? [/** @type {string} */ (own)] : up[key]), ...values];
  }
  const widths = [props.get('stroke-width'), ...animated('stroke-width')];
  if (widths.some((w) => w !== undefined)) {
    let w = 0;
    for (const text of widths) {
      if (text === undefined || text.trim() === 'inherit') continue;
      const v = lengthOf(text, diagonal, up.fontSize);
      w = Math.max(w, Number.isFinite(v) ? Math.abs(v) : Infinity);
    }
    inh.strokeWidth = w;
  }
  const sizes = [props.get('font-size'), ...animated('font-size')];
  const font = props.get('font');
  if (sizes.some((s) => s !== undefined) || font !== undefined) {
    let size = 0;
    for (const text of sizes) {
      if (text === undefined || text.trim() === 'inherit') continue;
      const v = fontSizeOf(text, up.fontSize);
      size = Math.max(size, Number.isFinite(v) ? Math.abs(v) : Infinity);
    }
    if (font !== undefined) {
      const v = fontShorthandSize(font, up.fontSize);
      size = Math.max(size, Number.isFinite(v) ? Math.abs(v) : up.fontSize);
    }
    inh.fontSize = size || up.fontSize;
  }
  const dashes = [props.get('stroke-dasharray'), ...animated('stroke-dasharray')];
  if (dashes.some((d) => d !== undefined && d.trim() !== 'inherit')) {
    // An animation may take any of its values: the finest dashes count.
    inh.dashPeriod = Math.min(
      ...dashes.map((d) => (d === undefined ? Infinity : dashPeriodOf(d, diagonal, up.fontSize))),
    );
  }
  const miter = parseNumber(props.get('stroke-miterlimit') ?? null);
  if (Number.isFinite(miter)) inh.miter = Math.max(1, miter);
  const markers = [...up.markers];
  const all = props.get('marker');
  if (all !== undefined) markers.fill(all);
  ['marker-start', 'marker-mid', 'marker-end'].forEach((name, k) => {
    const v = props.get(name);
    if (v !== undefined) markers[k] = v;
  });
  inh.markers = markers;
  return inh;
}
