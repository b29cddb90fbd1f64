/**
 * The small part of DOM Core the loader and the sanitizer use, so that any
 * standard Document works (xmldom in Node, DOMParser in the browser): element
 * children, namespace-aware attributes, text. Nothing SVG-DOM-specific (no
 * getBBox, no getCTM): geometry is computed from the attributes alone.
 */

export const NS = Object.freeze({
  svg: 'http://www.w3.org/2000/svg',
  xlink: 'http://www.w3.org/1999/xlink',
  xml: 'http://www.w3.org/XML/1998/namespace',
  xmlns: 'http://www.w3.org/2000/xmlns/',
  inkscape: 'http://www.inkscape.org/namespaces/inkscape',
  sodipodi: 'http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd',
  rdf: 'http://www.w3.org/1999/02/22-rdf-syntax-ns#',
  dc: 'http://purl.org/dc/elements/1.1/',
});

/**
 * The namespace the browser adapter (xml-dom.js) gives SVG elements instead of
 * the real one, so that DOMParser builds plain, inert XML elements: a real SVG
 * element's style attribute is applied on parse, which a page's CSP reports as
 * a violation for every styled object in the file. The loader and the
 * sanitizer treat both namespaces as SVG; the sanitizer always writes the real one.
 */
export const INERT_SVG_NS = 'urn:x-flagstick:inert-svg';

const ELEMENT_NODE = 1;

/**
 * @param {Node} node
 * @returns {Element[]}
 */
export function childElements(node) {
  const out = [];
  for (let child = node.firstChild; child; child = child.nextSibling) {
    if (child.nodeType === ELEMENT_NODE) out.push(/** @type {Element} */ (child));
  }
  return out;
}

/**
 * @param {Element} el
 * @param {string} [localName]
 */
export function isSvg(el, localName) {
  const ns = el.namespaceURI;
  return (
    (ns === NS.svg || ns === INERT_SVG_NS) &&
    (localName === undefined || el.localName === localName)
  );
}

/**
 * Value of an attribute in no namespace (`ns` omitted) or in namespace `ns`,
 * or null. hasAttributeNS first: what getAttributeNS returns for a missing
 * attribute differs between DOM implementations (null or ""). Never a walk over
 * el.attributes: in Chromium, each item(i) looks up the Attr nodes made so far,
 * so a walk is quadratic in the element's attributes.
 * @param {Element} el
 * @param {string} localName
 * @param {string | null} [ns]
 * @returns {string | null}
 */
export function attr(el, localName, ns = null) {
  return el.hasAttributeNS(ns, localName) ? el.getAttributeNS(ns, localName) : null;
}

/**
 * Every attribute as { ns, localName, name, value }.
 * @param {Element} el
 */
export function attributes(el) {
  const out = [];
  const list = el.attributes;
  for (let i = 0; i < list.length; i += 1) {
    const a = /** @type {Attr} */ (list.item(i));
    out.push({ ns: a.namespaceURI || null, localName: a.localName, name: a.name, value: a.value });
  }
  return out;
}

/**
 * The text inside an element (text and CDATA children, recursively).
 * @param {Node} node
 */
export function textOf(node) {
  return node.textContent ?? '';
}
