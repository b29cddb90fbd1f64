/**
 * The browser's XML parser for shared/level: the platform DOMParser. Same
 * contract as xml-xmldom.js: `parseXml(text)` returns a Document or throws an
 * Error saying what is malformed. A document parsed by DOMParser is inert: no
 * script in it runs and nothing it references is fetched.
 *
 * One more step makes it quiet: declarations of the SVG namespace are pointed
 * at INERT_SVG_NS first (see dom.js), because DOMParser applies every SVG
 * element's style attribute as it parses, and under the page's CSP
 * (style-src 'self') each one is reported as a violation. Only real xmlns
 * attributes in start tags are rewritten; comments, CDATA, text and other
 * attribute values are left exactly as they are.
 */
import { INERT_SVG_NS, NS } from './dom.js';

const XHTML_NS = 'http://www.w3.org/1999/xhtml';
const MOZILLA_ERROR_NS = 'http://www.mozilla.org/newlayout/xml/parsererror.xml';
const ATTRIBUTE = /\s*([^\s=/>]+)\s*=\s*(?:"([^"]*)"|'([^']*)')/y;

/**
 * The text with every `xmlns` or `xmlns:prefix` declaration of the SVG
 * namespace replaced by INERT_SVG_NS. Malformed markup stops the rewrite and is
 * left for the parser to report.
 * @param {string} text
 */
export function inertSvgNamespace(text) {
  const parts = [];
  let copied = 0;
  let i = text.indexOf('<');
  while (i !== -1) {
    let end;
    if (text.startsWith('<!--', i)) end = text.indexOf('-->', i + 4);
    else if (text.startsWith('<![CDATA[', i)) end = text.indexOf(']]>', i + 9);
    else if (/[?!/]/.test(text.charAt(i + 1))) end = text.indexOf('>', i + 1);
    else {
      // A start tag: its name, then name="value" pairs.
      let j = i + 1;
      while (j < text.length && !/[\s/>]/.test(text.charAt(j))) j += 1;
      for (;;) {
        ATTRIBUTE.lastIndex = j;
        const m = ATTRIBUTE.exec(text);
        if (!m) break;
        const value = m[2] ?? m[3];
        if ((m[1] === 'xmlns' || m[1].startsWith('xmlns:')) && value === NS.svg) {
          const at = ATTRIBUTE.lastIndex - 1 - value.length;
          parts.push(text.slice(copied, at), INERT_SVG_NS);
          copied = at + value.length;
        }
        j = ATTRIBUTE.lastIndex;
      }
      end = text.indexOf('>', j);
    }
    if (end === -1) break;
    i = text.indexOf('<', end + 1);
  }
  parts.push(text.slice(copied));
  return parts.join('');
}

/**
 * @param {string} text
 * @returns {Document}
 */
export function parseXml(text) {
  const Parser = /** @type {typeof DOMParser | undefined} */ (globalThis.DOMParser);
  if (typeof Parser !== 'function') {
    throw new Error('DOMParser is not available here; in Node, use shared/level/xml-xmldom.js');
  }
  const doc = new Parser().parseFromString(inertSvgNamespace(text), 'application/xml');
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
