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
 * Matching stays near linear in the sheets and the document however they are built: equal
 * compounds are merged, and each is indexed under the one thing it requires (an id, a class
 * or the element name) that the fewest elements of the document have, so an element is tried
 * only against rules that could match it, and a rule only against the elements that have its
 * rarest part.
 */
import { attr, isSvg } from './dom.js';
import { HIDING, hides } from './hiding.js';

/** @typedef {import('./css-selector.js').Compound} Compound */
/** @typedef {import('./styles.js').Styles} Styles */
/**
 * @typedef {{ value: string, selector: string, order: number }} Setting
 *   a value of one property from one rule; order: the rule's place in the document's sheets
 * @typedef {{ compound: Compound, hiding: Map<string, Setting>, last: Map<string, Setting> }} Rule
 *   the hiding rules with one compound, merged: per property, the first rule that hides
 *   through it, and the last that sets it without hiding
 * @typedef {{ selector: string, declaration: string, styleEl: Element }} UncheckedRule
 * @typedef {{ rules: Map<string, Rule[]>, unchecked: UncheckedRule[], styles: Styles }} StyleSheets
 *   rules: by the key ("#id", ".class" or the element name; "*" for none) each is indexed under
 */

const ELEMENT_NODE = 1;

/**
 * Every <style> element of the document, in document order, and how many elements have each
 * id ("#id"), class (".class") and name. Iterative.
 * @param {Element} root
 */
function survey(root) {
  /** @type {Element[]} */
  const styleEls = [];
  /** @type {Map<string, number>} */
  const counts = new Map();
  const count = (/** @type {string} */ key) => counts.set(key, (counts.get(key) ?? 0) + 1);
  /** @type {Element[]} */
  const stack = [root];
  while (stack.length > 0) {
    const el = /** @type {Element} */ (stack.pop());
    if (isSvg(el, 'style')) {
      styleEls.push(el);
      continue;
    }
    count(el.localName);
    const id = attr(el, 'id');
    if (id !== null) count(`#${id}`);
    for (const c of new Set(classesOf(el))) count(`.${c}`);
    for (let child = el.lastChild; child; child = child.previousSibling) {
      if (child.nodeType === ELEMENT_NODE) stack.push(/** @type {Element} */ (child));
    }
  }
  return { styleEls, counts };
}

/** @param {Element} el */
function classesOf(el) {
  return (attr(el, 'class') ?? '').split(/\s+/).filter(Boolean);
}

/**
 * The hiding rules of every <style> element of the document, and those whose selectors
 * cannot be checked.
 * @param {Element} root
 * @param {Styles} styles
 * @returns {StyleSheets}
 */
export function readStyleSheets(root, styles) {
  const { styleEls, counts } = survey(root);
  /** @type {Map<string, Rule>} */
  const merged = new Map();
  /** @type {UncheckedRule[]} */
  const unchecked = [];
  let order = 0;
  for (const styleEl of styleEls) {
    for (const rule of styles.sheet(styleEl).rules) {
      order += 1;
      // Per property, the last declaration wins, as in CSS.
      /** @type {Map<string, string>} */
      const last = new Map();
      for (const [name, value] of rule.declarations) if (HIDING.has(name)) last.set(name, value);
      const hiding = [...last].find(([name, value]) => hides(name, value));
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
        const key = JSON.stringify([
          compound.type,
          [...compound.ids].sort(),
          [...compound.classes].sort(),
        ]);
        let entry = merged.get(key);
        if (!entry) {
          entry = { compound, hiding: new Map(), last: new Map() };
          merged.set(key, entry);
        }
        for (const [name, value] of last) {
          const setting = { value, selector: rule.selector, order };
          if (hides(name, value)) {
            if (!entry.hiding.has(name)) entry.hiding.set(name, setting);
          } else entry.last.set(name, setting);
        }
      }
    }
  }
  /** @type {Map<string, Rule[]>} */
  const rules = new Map();
  for (const entry of merged.values()) {
    const { type, ids, classes } = entry.compound;
    const keys = [...ids.map((id) => `#${id}`), ...classes.map((c) => `.${c}`)];
    if (type !== null) keys.push(type);
    // The rarest thing it requires; a compound that requires nothing ("*") goes under "*".
    const key = keys.reduce(
      (best, k) => ((counts.get(k) ?? 0) < (counts.get(best) ?? 0) ? k : best),
      keys[0] ?? '*',
    );
    const list = rules.get(key) ?? [];
    rules.set(key, list);
    list.push(entry);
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
  const classes = classesOf(el);
  const keys = new Set(['*', el.localName, ...classes.map((c) => `.${c}`)]);
  if (id !== null) keys.add(`#${id}`);
  /** @type {Setting | null} */
  let found = null;
  for (const key of keys) {
    for (const rule of sheets.rules.get(key) ?? []) {
      const hiding = rule.hiding.get(name);
      const last = rule.last.get(name);
      if ((!hiding && !last) || !matches(el, rule.compound, id, classes)) continue;
      if (hiding) return { value: hiding.value, selector: hiding.selector };
      if (last && (found === null || last.order > found.order)) found = last;
    }
  }
  return found && { value: found.value, selector: found.selector };
}
