/**
 * The few properties the loader needs to know whether a gameplay object is
 * visible, from the style attribute (where Inkscape writes display and
 * opacity), the document's style sheets and the presentation attributes, in
 * CSS's order of precedence. Each is read as the sanitizer keeps it (styles.js):
 * a value the sanitizer drops hides nothing, and one it keeps is judged as written.
 */
import { attr } from './dom.js';
import { hides } from './hiding.js';
import { quote } from './problems.js';
import { sheetProperty } from './style-sheet.js';

/** @typedef {import('./style-sheet.js').StyleSheets} StyleSheets */

/**
 * The value of a property on one element (not inherited), lower case and trimmed, with where
 * it comes from: the style attribute first, then a rule of the document's style sheets (for
 * the properties that hide, style-sheet.js), then the presentation attribute.
 * @param {Element} el
 * @param {string} name
 * @param {StyleSheets} sheets
 * @returns {{ value: string, rule: string | null } | null}  rule: the selector of the rule
 */
function ownValue(el, name, sheets) {
  let found = null;
  for (const [key, value] of sheets.styles.styleAttribute(el).declarations) {
    if (key === name) found = value;
  }
  if (found !== null) return { value: found, rule: null };
  const fromSheet = sheetProperty(el, name, sheets);
  if (fromSheet) return { value: fromSheet.value, rule: fromSheet.selector };
  const presentation = attr(el, name);
  const kept = presentation === null ? null : sheets.styles.value(el, name, presentation);
  return kept !== null && 'value' in kept ? { value: kept.value, rule: null } : null;
}

/**
 * "display:none", with the style rule it comes from when it does.
 * @param {string} name
 * @param {{ value: string, rule: string | null }} own
 */
function because(name, own) {
  const declaration = `${name}:${own.value}`;
  return own.rule === null ? declaration : `${declaration}, from the style rule ${quote(own.rule)}`;
}

/**
 * Why this element alone hides itself and its content, or null: display
 * none, or opacity 0 (which, like display, is not undone by descendants).
 * @param {Element} el
 * @param {StyleSheets} sheets
 * @returns {string | null}
 */
export function hiddenBy(el, sheets) {
  for (const name of ['display', 'opacity']) {
    const own = ownValue(el, name, sheets);
    if (own && hides(name, own.value)) return because(name, own);
  }
  return null;
}

/**
 * The visibility an element gets, its own value or the inherited one, and why when it is
 * not visible.
 * @param {Element} el
 * @param {{ value: string, why: string | null }} inherited  value: 'visible' | 'hidden' |
 *   'collapse'
 * @param {StyleSheets} sheets
 * @returns {{ value: string, why: string | null }}
 */
export function visibilityOf(el, inherited, sheets) {
  const own = ownValue(el, 'visibility', sheets);
  if (own === null || !['visible', 'hidden', 'collapse'].includes(own.value)) return inherited;
  return { value: own.value, why: own.value === 'visible' ? null : because('visibility', own) };
}
