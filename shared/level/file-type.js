/**
 * What a file that is not an SVG drawing is, told by its first bytes, so that a designer who
 * picked the PNG export (or a PDF, a zipped folder, a note) hears it in plain words instead of
 * a complaint about UTF-8 or XML. Only sure signatures count: a file that merely starts like
 * one goes on to the ordinary checks.
 */
import { problem } from './problems.js';

/** @typedef {import('./problems.js').Problem} Problem */

/**
 * Magic numbers: each is a list of [offset, bytes] that must all match. Offsets and lengths
 * are in bytes; the sources are the formats' own specifications.
 * @type {readonly { what: string, parts: [number, number[]][], hint?: string }[]}
 */
const SIGNATURES = Object.freeze([
  // PNG (RFC 2083, 3.1): \x89 P N G \r \n \x1a \n.
  { what: 'a PNG image', parts: [[0, [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]]] },
  // JPEG / JFIF / Exif: the SOI marker FF D8 and the first marker's FF.
  { what: 'a JPEG image', parts: [[0, [0xff, 0xd8, 0xff]]] },
  // GIF: "GIF87a" or "GIF89a".
  { what: 'a GIF image', parts: [[0, ascii('GIF87a')]] },
  { what: 'a GIF image', parts: [[0, ascii('GIF89a')]] },
  // WebP: a RIFF container ("RIFF", 4 bytes of size) of form type "WEBP".
  {
    what: 'a WebP image',
    parts: [
      [0, ascii('RIFF')],
      [8, ascii('WEBP')],
    ],
  },
  // PDF (ISO 32000-1, 7.5.2): the header "%PDF-" and a version.
  { what: 'a PDF document', parts: [[0, ascii('%PDF-')]] },
  // ZIP (APPNOTE 4.3): a local file header, an empty archive's end record, or a spanned one.
  { what: 'a ZIP archive', parts: [[0, [0x50, 0x4b, 0x03, 0x04]]] },
  { what: 'a ZIP archive', parts: [[0, [0x50, 0x4b, 0x05, 0x06]]] },
  { what: 'a ZIP archive', parts: [[0, [0x50, 0x4b, 0x07, 0x08]]] },
  // gzip (RFC 1952, 2.3.1): ID1 ID2 and CM 8 (deflate), which is what Inkscape's .svgz is.
  {
    what: 'a gzip-compressed file (a compressed SVG, .svgz)',
    parts: [[0, [0x1f, 0x8b, 0x08]]],
    hint: 'Save your hole from Inkscape as Inkscape SVG or Plain SVG, not as Compressed Inkscape SVG.',
  },
]);

/** @param {string} text  ASCII */
function ascii(text) {
  return Array.from(text, (c) => c.charCodeAt(0));
}

/**
 * @param {Uint8Array} bytes
 * @param {[number, number[]][]} parts
 */
function matches(bytes, parts) {
  return parts.every(([at, sig]) => sig.every((b, i) => bytes[at + i] === b));
}

/**
 * The problem for bytes that are a known file type other than SVG, or null.
 * @param {Uint8Array} bytes  the file, or at least its first 16 bytes
 * @returns {Problem | null}
 */
export function binaryNotSvg(bytes) {
  const found = SIGNATURES.find((s) => matches(bytes, s.parts));
  return found ? notSvg(found.what, found.hint) : null;
}

/**
 * The problem for decoded text that is plain text, not markup: after an optional byte order
 * mark and whitespace its first character is not "<" (every SVG starts with a tag, an XML
 * declaration or a comment). Empty and blank files are left to the parser, which says so.
 * @param {string} text
 * @returns {Problem | null}
 */
export function textNotSvg(text) {
  const first = /^\ufeff?\s*(\S)/.exec(text);
  return first && first[1] !== '<' ? notSvg('plain text') : null;
}

/**
 * @param {string} what  the file type, as in "This is a PNG image"
 * @param {string} [hint]
 */
function notSvg(what, hint) {
  return problem('FILE_NOT_SVG', `This is ${what}, not an SVG drawing.`, null, hint);
}
