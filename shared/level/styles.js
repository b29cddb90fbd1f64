/**
 * The CSS of one document, each piece read once. Every <style> sheet, style attribute and
 * presentation attribute goes through the sanitizer's allowlist (css.js) once, and the result
 * is what both the display sanitizer writes and the loader's hiding checks (style-sheet.js,
 * style.js, animated-hiding.js) judge: one parse, so the checks read exactly what players get.
 *
 * CSS nested deeper than limits.maxCssDepth is a STYLE_TOO_DEEP problem (once per sheet or
 * attribute) and reads as nothing: the loader reports it as an error, sanitizeSvg refuses the
 * file with it.
 */
import { attr } from './dom.js';
import { sanitizeDeclarationList, sanitizeStyleSheet, sanitizeValue } from './css.js';
import { problem, quote } from './problems.js';
import { sheetDeclarationKept } from './render-style.js';

/** @typedef {import('./css.js').SanitizedSheet} SanitizedSheet */
/** @typedef {import('./css.js').SanitizedDeclarations} SanitizedDeclarations */
/** @typedef {import('./css.js').Drop} Drop */
/** @typedef {import('./problems.js').Problem} Problem */
/**
 * @typedef {{
 *   sheet: (el: Element) => SanitizedSheet,
 *   styleAttribute: (el: Element) => SanitizedDeclarations,
 *   value: (el: Element, name: string, text: string) => { value: string } | { drop: Drop } | null,
 *   problems: Problem[],
 * }} Styles
 *   sheet: a <style> element's sheet; styleAttribute: an element's style attribute (none: no
 *   declarations); value: a presentation attribute, or one value of an animation, of the
 *   property `name`; problems: the STYLE_TOO_DEEP problems found so far, in order
 */

/** @type {SanitizedSheet} */
const NO_SHEET = Object.freeze({
  css: '',
  rules: [],
  report: Object.freeze({ imports: 0, external: 0, unsafe: 0, rules: 0, effects: 0 }),
});
/** @type {SanitizedDeclarations} */
const NO_DECLARATIONS = Object.freeze({ declarations: [], dropped: [], rules: 0 });

/**
 * @param {{ maxCssDepth: number }} limits
 * @returns {Styles}
 */
export function createStyles(limits) {
  const max = limits.maxCssDepth;
  /** @type {Map<Element, SanitizedSheet>} */
  const sheets = new Map();
  /** @type {Map<Element, SanitizedDeclarations>} */
  const declarations = new Map();
  /** @type {Problem[]} */
  const problems = [];
  /** What each element has had reported, so a piece read twice is reported once. */
  /** @type {Map<Element, Set<string>>} */
  const reported = new Map();

  /**
   * @param {Element} el
   * @param {string} what  "style sheet", "style attribute", "attribute fill"...
   * @param {number} offset
   */
  const tooDeep = (el, what, offset) => {
    const seen = reported.get(el) ?? new Set();
    reported.set(el, seen);
    if (seen.has(what)) return;
    seen.add(what);
    const id = attr(el, 'id');
    problems.push(
      problem(
        'STYLE_TOO_DEEP',
        `The ${what} of <${el.localName}>${id === null ? '' : ` ${quote(id)}`} nests brackets, blocks or functions more than ${max} deep (from character ${offset + 1}).`,
        id,
      ),
    );
  };

  return {
    problems,
    sheet(el) {
      let sheet = sheets.get(el);
      if (sheet === undefined) {
        // Rules may not set filters, masks, clip paths or markers: the render budget costs
        // each where it is drawn (render-style.js).
        const read = sanitizeStyleSheet(el.textContent ?? '', max, sheetDeclarationKept);
        if ('tooDeep' in read) tooDeep(el, 'style sheet', read.tooDeep);
        sheet = 'tooDeep' in read ? NO_SHEET : read;
        sheets.set(el, sheet);
      }
      return sheet;
    },
    styleAttribute(el) {
      let list = declarations.get(el);
      if (list === undefined) {
        const text = attr(el, 'style');
        const read = text === null ? NO_DECLARATIONS : sanitizeDeclarationList(text, max);
        if ('tooDeep' in read) tooDeep(el, 'style attribute', read.tooDeep);
        list = 'tooDeep' in read ? NO_DECLARATIONS : read;
        declarations.set(el, list);
      }
      return list;
    },
    value(el, name, text) {
      const read = sanitizeValue(name, text, max);
      if (read !== null && 'tooDeep' in read) {
        tooDeep(el, `${name} value`, read.tooDeep);
        return null;
      }
      return read;
    },
  };
}
