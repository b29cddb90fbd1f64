/**
 * Animations that hide: an <animate> or <set> of display, visibility or opacity with a value
 * that hides (hiding.js). Each value is read as the sanitizer reads it (styles.js): one it
 * would not keep (calc(0), an escape it decodes) removes the animation from the artwork, and
 * one it keeps is judged as written. The display sanitizer keeps such animations (they change
 * presentation only), so the element they target would vanish for players while the ball
 * still hits it: for a gameplay object, that is the same error as hiding it by style. The
 * target is the element named by href (or xlink:href) "#id", else the animation's parent, as
 * in SVG. Animations are judged whatever their timing: one that hides only for a moment
 * still hides.
 */
import { NS, attr, isSvg } from './dom.js';
import { HIDING, hides } from './hiding.js';

/** @typedef {import('./styles.js').Styles} Styles */

const ELEMENT_NODE = 1;

/**
 * Every element of the document, in document order, and its elements by id (the first of
 * each id). Recursive: the raw check (raw.js) has already bounded the depth.
 * @param {Element} el
 * @param {Element[]} animations  <animate> and <set> elements, into which they are collected
 * @param {Map<string, Element>} byId
 */
function collect(el, animations, byId) {
  const id = attr(el, 'id');
  if (id !== null && !byId.has(id)) byId.set(id, el);
  if (isSvg(el, 'animate') || isSvg(el, 'set')) animations.push(el);
  for (let child = el.firstChild; child; child = child.nextSibling) {
    if (child.nodeType === ELEMENT_NODE) collect(/** @type {Element} */ (child), animations, byId);
  }
}

/**
 * The elements hidden by an animation, each with why.
 * @param {Element} root
 * @param {Styles} styles
 * @returns {Map<Element, string>}  e.g. "an <animate> of opacity to 0"
 */
export function readAnimatedHiding(root, styles) {
  /** @type {Element[]} */
  const animations = [];
  /** @type {Map<string, Element>} */
  const byId = new Map();
  collect(root, animations, byId);
  /** @type {Map<Element, string>} */
  const hidden = new Map();
  for (const anim of animations) {
    const name = (attr(anim, 'attributeName') ?? '').trim().toLowerCase();
    if (!HIDING.has(name)) continue;
    const values = [
      attr(anim, 'to'),
      attr(anim, 'from'),
      ...(attr(anim, 'values') ?? '').split(';'),
    ]
      .filter((v) => v !== null && v.trim() !== '')
      .map((v) => styles.value(anim, name, /** @type {string} */ (v)))
      .map((kept) => (kept !== null && 'value' in kept ? kept.value : ''));
    const hiding = values.find((v) => v !== '' && hides(name, v));
    if (hiding === undefined) continue;
    const href = (attr(anim, 'href') ?? attr(anim, 'href', NS.xlink))?.trim() ?? null;
    const target = href
      ? href.startsWith('#')
        ? byId.get(href.slice(1))
        : undefined
      : /** @type {Element | null} */ (anim.parentNode);
    if (target && !hidden.has(target)) {
      const article = anim.localName === 'set' ? 'a' : 'an';
      hidden.set(target, `${article} <${anim.localName}> of ${name} to ${hiding}`);
    }
  }
  return hidden;
}
