/**
 * Sections one benchmark writes into a report another benchmark owns: docs/bench/levels.md is
 * written by bench/levels.js, and its "Render budget" section by bench/render.js. Each keeps
 * the other's part when it rewrites the file.
 */

/** The render budget's section of docs/bench/levels.md. */
export const RENDER_SECTION = Object.freeze({
  start: '<!-- render budget: written by bench/render.js -->',
  end: '<!-- end of render budget -->',
});

/**
 * The text of a marked section of a document, markers included, or '' when it has none.
 * @param {string} doc
 * @param {{ start: string, end: string }} marks
 */
export function sectionOf(doc, marks) {
  const at = doc.indexOf(marks.start);
  const end = doc.indexOf(marks.end, at);
  return at >= 0 && end > at ? doc.slice(at, end + marks.end.length) : '';
}

/**
 * The document with its marked section replaced by `section` (appended when it has none).
 * @param {string} doc
 * @param {{ start: string, end: string }} marks
 * @param {string} section  markers included
 */
export function withSection(doc, marks, section) {
  const old = sectionOf(doc, marks);
  if (old) return doc.replace(old, () => section);
  return `${doc.trimEnd()}\n\n${section}\n`;
}
