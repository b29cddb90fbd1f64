/**
 * The browser's XML parser for shared/level: the platform DOMParser. Same
 * contract as xml-xmldom.js: `parseXml(text)` returns a Document or throws an
 * Error saying what is malformed. A document parsed by DOMParser is inert: no
 * script in it runs and nothing it references is fetched.
 */

const XHTML_NS = 'http://www.w3.org/1999/xhtml';
const MOZILLA_ERROR_NS = 'http://www.mozilla.org/newlayout/xml/parsererror.xml';

/**
 * @param {string} text
 * @returns {Document}
 */
export function parseXml(text) {
  const Parser = /** @type {typeof DOMParser | undefined} */ (globalThis.DOMParser);
  if (typeof Parser !== 'function') {
    throw new Error('DOMParser is not available here; in Node, use shared/level/xml-xmldom.js');
  }
  const doc = new Parser().parseFromString(text, 'application/xml');
  // Browsers report malformed XML as a <parsererror> element instead of throwing:
  // Chromium and WebKit insert it (XHTML namespace) into the document, Firefox
  // makes it the root (its own namespace).
  const error =
    doc.getElementsByTagNameNS(XHTML_NS, 'parsererror')[0] ??
    doc.getElementsByTagNameNS(MOZILLA_ERROR_NS, 'parsererror')[0];
  if (error) {
    const detail = (error.getElementsByTagNameNS(XHTML_NS, 'div')[0] ?? error).textContent ?? '';
    throw new Error(
      detail
        .replace(/^\s*This page contains the following errors:/, '')
        .replace(/Below is a rendering of the page up to the first error\.\s*$/, '')
        .replace(/\s+/g, ' ')
        .trim() || 'the file is not well-formed XML',
    );
  }
  if (!doc.documentElement) throw new Error('the file has no root element');
  return doc;
}
