/**
 * The Node side's XML parser for shared/level: @xmldom/xmldom, which is plain
 * JavaScript and browser-safe, but only Node loads this file (the browser uses
 * xml-dom.js). Contract of every adapter: `parseXml(text)` returns a DOM Core
 * Document, or throws an Error whose message says what is malformed and where.
 * Raw checks (DOCTYPE, size, encoding) have already run: see raw.js.
 */
import { DOMParser } from '@xmldom/xmldom';

/**
 * @param {string} text
 * @returns {Document}
 */
export function parseXml(text) {
  /** @type {string | null} */
  let first = null;
  const parser = new DOMParser({
    // Warnings are not fatal (xmldom's own default); anything worse stops parsing.
    onError(level, message) {
      if (level === 'warning') return;
      first ??= String(message);
      throw new Error(first);
    },
  });
  let doc;
  try {
    doc = parser.parseFromString(text, 'application/xml');
  } catch (err) {
    const at = locate(/** @type {any} */ (err).locator);
    throw new Error(`${clean(first ?? /** @type {Error} */ (err).message)}${at}`, { cause: err });
  }
  if (!doc || !doc.documentElement) throw new Error('the file has no root element');
  return /** @type {Document} */ (/** @type {unknown} */ (doc));
}

/** @param {{ lineNumber?: number, columnNumber?: number } | undefined} locator */
function locate(locator) {
  return locator && locator.lineNumber
    ? ` (line ${locator.lineNumber}, column ${locator.columnNumber})`
    : '';
}

/** xmldom's messages name DOM internals; keep the part a designer can act on. */
function clean(message) {
  return String(message)
    .replace(/^Error constructing the DOM: /, '')
    .replace(
      /^HierarchyRequestError: Only one element can be added and only after doctype$/,
      'the file has more than one root element',
    )
    .replace(
      /^NamespaceError: prefix is non-null and namespace is null$/,
      'a namespace prefix is used but never declared (xmlns:prefix is missing)',
    )
    .replace(/\s+/g, ' ')
    .trim();
}
