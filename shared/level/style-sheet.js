/**
 * The document's <style> sheets, read the way the display will apply them: each sheet goes
 * through the sanitizer's allowlist rebuild first (css.js), so only what players' browsers
 * get is judged. Of that, only the rules that could hide something matter to the loader
 * (display:none, visibility:hidden or collapse, opacity 0): a gameplay object they hide is
 * an error, like one hidden by its style attribute.
 *
 * A rule's selector is checked when it is a list of compound selectors made of an element
 * name (or *), #ids and .classes. Anything else (combinators, attributes, pseudo-classes,
 * namespaces) depends on the document in ways not worth a CSS engine here, so a hiding rule
 * with such a selector is reported as unchecked (an error) rather than guessed. Rules inside
 * @media and @supports count as applying: the viewer may well meet the condition.
 *
 * The cascade, as far as it matters here: a declaration in the style attribute beats every
 * rule (the sanitizer drops !important), a rule beats the presentation attribute
 * (style.js ownValue), and when several rules set a property, a hiding one is assumed
 * to win, so that specificity never lets a hidden object through.
 */
import { blockEnd, sanitizeStyleSheet } from './css.js';
import { attr, isSvg } from './dom.js';
import { parseDeclarations } from './declarations.js';

const ELEMENT_NODE = 1;

/** The properties that can hide an element. */
export const HIDING = new Set(['display', 'visibility', 'opacity']);
/** A checkable compound selector: an optional element name or *, then #ids and .classes. */
const COMPOUND = /^(\*|[A-Za-z_][\w-]*)?((?:[#.][A-Za-z_-][\w-]*)*)$/;

/**
 * @typedef {{ type: string | null, ids: string[], classes: string[] }} Compound
 * @typedef {{ selector: string, compounds: Compound[], declarations: [string, string][] }} Rule
 *   declarations: the hiding properties the rule sets, the last of each (values in lower case)
 * @typedef {{ selector: string, declaration: string, styleEl: Element }} UncheckedRule
 * @typedef {{ rules: Rule[], unchecked: UncheckedRule[] }} StyleSheets
 */

/**
 * Whether a value of a hiding property hides: display none, visibility hidden or collapse,
 * opacity at most 0 (a number or a percentage).
 * @param {string} name
 * @param {string} value  lower case, trimmed
 */
export function hides(name, value) {
  if (name === 'display') return value === 'none';
  if (name === 'visibility') return value === 'hidden' || value === 'collapse';
  if (name === 'opacity') {
    const n = value.endsWith('%') ? Number(value.slice(0, -1)) / 100 : Number(value);
    return n <= 0;
  }
  return false;
}

/**
 * @param {string} selector  one selector of a list, whitespace collapsed
 * @returns {Compound | null}  null when it is not a checkable compound selector
 */
function compound(selector) {
  const m = COMPOUND.exec(selector);
  if (!m || selector === '') return null;
  const parts = m[2].match(/[#.][^#.]+/g) ?? [];
  return {
    type: m[1] && m[1] !== '*' ? m[1] : null,
    ids: parts.filter((p) => p.startsWith('#')).map((p) => p.slice(1)),
    classes: parts.filter((p) => p.startsWith('.')).map((p) => p.slice(1)),
  };
}

/**
 * The style rules of sanitized CSS (style rules, and those inside @media and @supports;
 * keyframes hide nothing: no animation property passes the sanitizer).
 * @param {string} css  the output of sanitizeStyleSheet: no comments, no escapes
 * @param {(selector: string, body: string) => void} onRule
 */
function eachRule(css, onRule) {
  let i = 0;
  while (i < css.length) {
    const brace = css.indexOf('{', i);
    if (brace === -1) return;
    const end = blockEnd(css, brace + 1);
    const prelude = css.slice(i, brace).trim();
    const body = css.slice(brace + 1, end);
    if (/^@(?:media|supports)\b/i.test(prelude)) eachRule(body, onRule);
    else if (!prelude.startsWith('@')) onRule(prelude, body);
    i = end + 1;
  }
}

/**
 * Every <style> element of the document, in document order, into `out`. Recursive: the raw
 * check (raw.js) has already bounded the depth.
 * @param {Element} el
 * @param {Element[]} out
 */
function styleElements(el, out) {
  if (isSvg(el, 'style')) {
    out.push(el);
    return out;
  }
  for (let child = el.firstChild; child; child = child.nextSibling) {
    if (child.nodeType === ELEMENT_NODE) styleElements(/** @type {Element} */ (child), out);
  }
  return out;
}

/**
 * The hiding rules of every <style> element of the document, and those whose selectors
 * cannot be checked.
 * @param {Element} root
 * @returns {StyleSheets}
 */
export function readStyleSheets(root) {
  /** @type {Rule[]} */
  const rules = [];
  /** @type {UncheckedRule[]} */
  const unchecked = [];
  for (const styleEl of styleElements(root, [])) {
    const { css } = sanitizeStyleSheet(styleEl.textContent ?? '');
    eachRule(css, (selector, body) => {
      // Per property, the last declaration wins, as in CSS.
      /** @type {Map<string, string>} */
      const last = new Map();
      for (const [name, value] of parseDeclarations(body)) {
        if (HIDING.has(name)) last.set(name, value.toLowerCase());
      }
      const declarations = [...last];
      const hiding = declarations.find(([name, value]) => hides(name, value));
      if (!hiding) return;
      const list = selector.split(',').map((s) => s.trim());
      const compounds = list.map(compound);
      if (compounds.every((c) => c !== null)) {
        rules.push({ selector, compounds: /** @type {Compound[]} */ (compounds), declarations });
      } else {
        unchecked.push({ selector, declaration: `${hiding[0]}:${hiding[1]}`, styleEl });
      }
    });
  }
  return { rules, unchecked };
}

/**
 * @param {Element} el
 * @param {Compound} c
 */
function matches(el, c) {
  if (c.type !== null && el.localName !== c.type) return false;
  const id = attr(el, 'id');
  if (c.ids.some((want) => want !== id)) return false;
  if (c.classes.length === 0) return true;
  const classes = (attr(el, 'class') ?? '').split(/\s+/);
  return c.classes.every((want) => classes.includes(want));
}

/**
 * The value the sheets give a property of an element, with the rule that gives it, or null
 * when no rule sets it. A hiding value wins over any other (see the top of this file).
 * @param {Element} el
 * @param {string} name  display, visibility or opacity
 * @param {StyleSheets} sheets
 * @returns {{ value: string, selector: string } | null}
 */
export function sheetProperty(el, name, sheets) {
  /** @type {{ value: string, selector: string } | null} */
  let found = null;
  for (const rule of sheets.rules) {
    const own = rule.declarations.find(([n]) => n === name);
    if (!own || !rule.compounds.some((c) => matches(el, c))) continue;
    const value = own[1];
    if (hides(name, value)) return { value, selector: rule.selector };
    found = { value, selector: rule.selector };
  }
  return found;
}
