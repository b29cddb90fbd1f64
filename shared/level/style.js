/**
 * Inline CSS (the `style` attribute, where Inkscape writes fill, stroke,
 * display and opacity) and the few properties the loader needs to know
 * whether a gameplay object is visible. A declaration in `style` beats the
 * presentation attribute of the same name, as in CSS.
 */
import { attr } from './dom.js';

/**
 * Splits "a: b; c: d" into [['a', 'b'], ['c', 'd']], with property names in
 * lower case, "!important" dropped, and semicolons inside quotes or
 * parentheses kept in their value.
 * @param {string} text
 * @returns {[string, string][]}
 */
export function parseDeclarations(text) {
  /** @type {[string, string][]} */
  const out = [];
  let start = 0;
  let depth = 0;
  /** @type {string | null} */
  let quoteChar = null;
  const flush = (/** @type {number} */ end) => {
    const part = text.slice(start, end);
    const colon = part.indexOf(':');
    if (colon > 0) {
      const name = part.slice(0, colon).trim().toLowerCase();
      const value = part
        .slice(colon + 1)
        .replace(/!\s*important\s*$/i, '')
        .trim();
      if (name) out.push([name, value]);
    }
    start = end + 1;
  };
  for (let i = 0; i < text.length; i += 1) {
    const c = text.charAt(i);
    if (quoteChar) {
      if (c === '\\') i += 1;
      else if (c === quoteChar) quoteChar = null;
    } else if (c === '"' || c === "'") quoteChar = c;
    else if (c === '(') depth += 1;
    else if (c === ')') depth = Math.max(0, depth - 1);
    else if (c === ';' && depth === 0) flush(i);
  }
  flush(text.length);
  return out;
}

/**
 * The value of a property on one element (not inherited): the style
 * attribute first, then the presentation attribute; lower case, trimmed.
 * @param {Element} el
 * @param {string} name
 * @returns {string | null}
 */
export function ownProperty(el, name) {
  const style = attr(el, 'style');
  if (style) {
    let found = null;
    for (const [key, value] of parseDeclarations(style)) if (key === name) found = value;
    if (found !== null) return found.toLowerCase();
  }
  const presentation = attr(el, name);
  return presentation === null ? null : presentation.trim().toLowerCase();
}

/**
 * Why this element alone hides itself and its content, or null: display
 * none, or opacity 0 (which, like display, is not undone by descendants).
 * @param {Element} el
 * @returns {string | null}
 */
export function hiddenBy(el) {
  if (ownProperty(el, 'display') === 'none') return 'display:none';
  const opacity = ownProperty(el, 'opacity');
  if (opacity !== null) {
    const value = opacity.endsWith('%') ? Number(opacity.slice(0, -1)) / 100 : Number(opacity);
    if (value <= 0) return 'opacity:0';
  }
  return null;
}

/**
 * The visibility an element gets: its own value, or the inherited one.
 * @param {Element} el
 * @param {string} inherited  'visible' | 'hidden' | 'collapse'
 */
export function visibilityOf(el, inherited) {
  const own = ownProperty(el, 'visibility');
  return own === 'visible' || own === 'hidden' || own === 'collapse' ? own : inherited;
}
