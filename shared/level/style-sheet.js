/**
 * The document's <style> sheets, read the way the display will apply them: each sheet is the
 * sanitizer's rebuild of it (css.js, read once through styles.js), so only what players'
 * browsers get is judged. Of that, only the rules that could hide something matter to the
 * loader (hiding.js): a gameplay object they hide is an error, like one hidden by its style
 * attribute.
 *
 * A rule's selector is checked when it is a list of compound selectors made of an element
 * name (or *), #ids and .classes (css-selector.js gives each as a Compound). Anything else
 * (combinators, attributes, pseudo-classes) depends on the document in ways not worth a CSS
 * engine here, so a hiding rule with such a selector is reported as unchecked (an error)
 * rather than guessed. Rules inside @media and @supports count as applying: the viewer may
 * well meet the condition.
 *
 * The cascade, as far as it matters here: a declaration in the style attribute beats every
 * rule (the sanitizer drops !important), a rule beats the presentation attribute
 * (style.js ownValue), and when several rules set a property, a hiding one is assumed
 * to win, so that specificity never lets a hidden object through.
 *
 * Matching is linear in the sheet and the elements: the hiding rules are indexed by the id, a
 * class or the element name each compound requires (its most selective), so an element is
 * tried only against the rules that could match it.
 */
import { attr, isSvg } from './dom.js';
import { HIDING, hides } from './hiding.js';

/** @typedef {import('./css-selector.js').Compound} Compound */
/** @typedef {import('./styles.js').Styles} Styles */
/**
 * @typedef {{ selector: string, compound: Compound, declarations: [string, string][],
 *   order: number }} Rule
 *   one compound of a hiding rule's list; declarations: the hiding properties the rule sets, the
 *   last of each; order: the rule's place in the document's sheets
 * @typedef {{ selector: string, declaration: string, styleEl: Element }} UncheckedRule
 * @typedef {{ rules: Map<string, Rule[]>, unchecked: UncheckedRule[], styles: Styles }} StyleSheets
 *   rules: by key ("#id", ".class", "type" or "*"), each compound under one key
 */

const ELEMENT_NODE = 1;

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
 * The key a compound is indexed under: the one thing an element must have for it to match.
 * @param {Compound} c
 */
function keyOf(c) {
  if (c.ids.length > 0) return `#${c.ids[0]}`;
  if (c.classes.length > 0) return `.${c.classes[0]}`;
  return c.type ?? '*';
}

/**
 * The hiding rules of every <style> element of the document, and those whose selectors
 * cannot be checked.
 * @param {Element} root
 * @param {Styles} styles
 * @returns {StyleSheets}
 */
export function readStyleSheets(root, styles) {
  /** @type {Map<string, Rule[]>} */
  const rules = new Map();
  /** @type {UncheckedRule[]} */
  const unchecked = [];
  let order = 0;
  for (const styleEl of styleElements(root, [])) {
    for (const rule of styles.sheet(styleEl).rules) {
      order += 1;
      // Per property, the last declaration wins, as in CSS.
      /** @type {Map<string, string>} */
      const last = new Map();
      for (const [name, value] of rule.declarations) if (HIDING.has(name)) last.set(name, value);
      const declarations = [...last];
      const hiding = declarations.find(([name, value]) => hides(name, value));
      if (!hiding) continue;
      if (rule.compounds.some((c) => c === null)) {
        unchecked.push({
          selector: rule.selector,
          declaration: `${hiding[0]}:${hiding[1]}`,
          styleEl,
        });
        continue;
      }
      for (const compound of /** @type {Compound[]} */ (rule.compounds)) {
        const key = keyOf(compound);
        const list = rules.get(key) ?? [];
        rules.set(key, list);
        list.push({ selector: rule.selector, compound, declarations, order });
      }
    }
  }
  return { rules, unchecked, styles };
}

/**
 * @param {Element} el
 * @param {Compound} c
 * @param {string | null} id
 * @param {string[]} classes
 */
function matches(el, c, id, classes) {
  if (c.type !== null && el.localName !== c.type) return false;
  if (c.ids.some((want) => want !== id)) return false;
  return c.classes.every((want) => classes.includes(want));
}

/**
 * The value the sheets give a property of an element, with the rule that gives it, or null
 * when no rule sets it. A hiding value wins over any other (see the top of this file); among
 * the others, the last rule in the sheets.
 * @param {Element} el
 * @param {string} name  display, visibility or opacity
 * @param {StyleSheets} sheets
 * @returns {{ value: string, selector: string } | null}
 */
export function sheetProperty(el, name, sheets) {
  if (sheets.rules.size === 0) return null;
  const id = attr(el, 'id');
  const classes = (attr(el, 'class') ?? '').split(/\s+/).filter(Boolean);
  const keys = new Set([
    '*',
    el.localName,
    ...(id === null ? [] : [`#${id}`]),
    ...classes.map((c) => `.${c}`),
  ]);
  /** @type {{ value: string, selector: string, order: number } | null} */
  let found = null;
  for (const key of keys) {
    for (const rule of sheets.rules.get(key) ?? []) {
      const own = rule.declarations.find(([n]) => n === name);
      if (!own || !matches(el, rule.compound, id, classes)) continue;
      const value = own[1];
      if (hides(name, value)) return { value, selector: rule.selector };
      if (found === null || rule.order > found.order)
        found = { value, selector: rule.selector, order: rule.order };
    }
  }
  return found && { value: found.value, selector: found.selector };
}
