/**
 * Checks on the raw file, before any XML parser sees it: another kind of file (a PNG, a PDF,
 * plain text: file-type.js), size, strict UTF-8,
 * characters XML forbids, DOCTYPE (which carries XXE, entity expansion and
 * external DTDs), processing instructions, nesting depth, element count and attributes per
 * element.
 * One linear pass each, so a hostile file costs at most a few milliseconds
 * here and never reaches the parser.
 */
import { binaryNotSvg, textNotSvg } from './file-type.js';
import { problem, lineOf, quote } from './problems.js';

/** @typedef {import('./problems.js').Problem} Problem */

/**
 * Byte offset of the first invalid UTF-8 sequence (RFC 3629: no overlong forms,
 * no surrogates, nothing above U+10FFFF), or -1.
 * @param {Uint8Array} bytes
 */
export function firstInvalidUtf8(bytes) {
  const n = bytes.length;
  let i = 0;
  while (i < n) {
    const b = bytes[i];
    if (b < 0x80) {
      i += 1;
      continue;
    }
    let need;
    let min;
    if (b >= 0xc2 && b <= 0xdf) [need, min] = [1, 0x80];
    else if (b >= 0xe0 && b <= 0xef) [need, min] = [2, 0x800];
    else if (b >= 0xf0 && b <= 0xf4) [need, min] = [3, 0x10000];
    else return i;
    if (i + need >= n) return i;
    let cp = b & (0x3f >> need);
    for (let k = 1; k <= need; k += 1) {
      const c = bytes[i + k];
      if (c === undefined || (c & 0xc0) !== 0x80) return i;
      cp = (cp << 6) | (c & 0x3f);
    }
    if (cp < min || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return i;
    i += need + 1;
  }
  return -1;
}

/**
 * UTF-8 length of a string in bytes, counting a lone surrogate as 3 (it is
 * reported separately).
 * @param {string} text
 */
function utf8Length(text) {
  let bytes = 0;
  for (let i = 0; i < text.length; i += 1) {
    const c = text.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length) {
      const d = text.charCodeAt(i + 1);
      if (d >= 0xdc00 && d <= 0xdfff) {
        bytes += 4;
        i += 1;
      } else bytes += 3;
    } else bytes += 3;
  }
  return bytes;
}

/**
 * @param {number} bytes
 * @param {number} max
 */
function tooLarge(bytes, max) {
  const kb = (n) => `${Math.ceil(n / 1024)} KB`;
  return problem(
    'FILE_TOO_LARGE',
    Number.isFinite(bytes)
      ? `The file is ${kb(bytes)}; the limit is ${kb(max)}.`
      : `The file is larger than the limit of ${kb(max)} (it was read no further).`,
  );
}

/**
 * Decodes the input to text with the checks that need the bytes.
 * @param {unknown} input  string, or bytes (Uint8Array, which includes Node's Buffer)
 * @param {{ maxBytes: number }} limits
 * @param {number} [totalBytes]  the whole file's size when `input` is only its beginning
 *   (a reader that stops after maxBytes + 1 bytes); Infinity when unknown (a pipe, a device)
 * @returns {{ text: string } | { problem: Problem }}
 */
export function decodeInput(input, limits, totalBytes) {
  // Before the size: a 3 MB photo is better told it is a photo than that it is too large.
  const other = input instanceof Uint8Array ? binaryNotSvg(input) : null;
  if (other) return { problem: other };
  if (totalBytes !== undefined && totalBytes > limits.maxBytes) {
    return { problem: tooLarge(totalBytes, limits.maxBytes) };
  }
  if (typeof input === 'string') {
    // A string longer than the limit in UTF-16 units is longer in UTF-8 bytes too.
    if (input.length > limits.maxBytes) return { problem: tooLarge(input.length, limits.maxBytes) };
    const bytes = utf8Length(input);
    if (bytes > limits.maxBytes) return { problem: tooLarge(bytes, limits.maxBytes) };
    const text = input.charCodeAt(0) === 0xfeff ? input.slice(1) : input;
    const lone = /[\ud800-\udbff](?![\udc00-\udfff])|(?<![\ud800-\udbff])[\udc00-\udfff]/.exec(
      text,
    );
    if (lone) {
      return {
        problem: problem(
          'NOT_UTF8',
          `The text has an unpaired UTF-16 surrogate at ${lineOf(text, lone.index)}, which UTF-8 cannot encode.`,
        ),
      };
    }
    return { text };
  }
  if (input instanceof Uint8Array) {
    if (input.byteLength > limits.maxBytes) {
      return { problem: tooLarge(input.byteLength, limits.maxBytes) };
    }
    if ((input[0] === 0xff && input[1] === 0xfe) || (input[0] === 0xfe && input[1] === 0xff)) {
      return {
        problem: problem(
          'NOT_UTF8',
          'The file is encoded as UTF-16 (it starts with a UTF-16 byte order mark), not UTF-8.',
        ),
      };
    }
    const bad = firstInvalidUtf8(input);
    if (bad !== -1) {
      const before = new TextDecoder('utf-8').decode(input.subarray(0, bad));
      return {
        problem: problem(
          'NOT_UTF8',
          `The file is not valid UTF-8: byte ${bad} (0x${input[bad].toString(16).padStart(2, '0')}, ${lineOf(before, before.length)}) starts no valid character.`,
        ),
      };
    }
    // Decoding validated UTF-8 cannot fail; `fatal` keeps it strict regardless. The BOM is dropped.
    return { text: new TextDecoder('utf-8', { fatal: true }).decode(input) };
  }
  return {
    problem: problem(
      'INPUT_NOT_TEXT',
      `The level was given as ${input === null ? 'null' : typeof input}, not as text.`,
    ),
  };
}

/**
 * Characters outside XML 1.0's Char production (controls other than tab, line
 * feed and carriage return; U+FFFE, U+FFFF; lone surrogates).
 */
const NOT_XML_CHAR = /[^\t\n\r\u0020-\ud7ff\ue000-\ufffd\u{10000}-\u{10ffff}]/u;

/** A character reference, decimal or hexadecimal. */
const CHAR_REF = /&#(?:x([0-9a-fA-F]+)|([0-9]+));/g;

/**
 * Offsets of the character references to characters that XML 1.0 does not allow (WFC:
 * Legal Character), such as &#0; or &#x1b;, wherever they are. A browser's parser rejects
 * the file; @xmldom/xmldom would decode them, so they are caught here, for both alike.
 * @param {string} text
 * @returns {{ index: number, cp: number, ref: string }[]}
 */
function illegalCharRefs(text) {
  const found = [];
  CHAR_REF.lastIndex = 0;
  for (let m = CHAR_REF.exec(text); m; m = CHAR_REF.exec(text)) {
    const digits = m[1] ?? m[2];
    // Past 7 digits it is beyond U+10FFFF anyway; parseInt of a huge string is not needed.
    const cp = digits.length > 7 ? Infinity : parseInt(digits, m[1] ? 16 : 10);
    if (!(cp <= 0x10ffff) || NOT_XML_CHAR.test(String.fromCodePoint(cp))) {
      found.push({ index: m.index, cp, ref: m[0].length > 16 ? `${m[0].slice(0, 12)}...;` : m[0] });
    }
  }
  return found;
}

/**
 * @param {string} text
 * @param {{ index: number, cp: number, ref: string }} ref
 */
function illegalRefProblem(text, ref) {
  const what = Number.isFinite(ref.cp)
    ? `the character U+${ref.cp.toString(16).toUpperCase().padStart(4, '0')}`
    : 'a code point beyond U+10FFFF';
  return problem(
    'INVALID_CHARACTER',
    `The file refers to ${what} (${ref.ref}) at ${lineOf(text, ref.index)}, which XML does not allow.`,
  );
}

/** An XML name's first character, loosely: enough to tell a start tag from text. */
const NAME_START = /[A-Za-z_:\u00c0-\uffff]/;

/**
 * Lexical checks on decoded text. Comments and CDATA sections are skipped, so
 * "<!DOCTYPE" inside a comment is harmless; attribute values are skipped as a
 * whole, so a ">" inside quotes does not end a tag.
 * @param {string} text
 * @param {{ maxDepth: number, maxElements: number, maxAttributes: number }} limits
 * @returns {Problem | null}
 */
export function scanText(text, limits) {
  const bad = NOT_XML_CHAR.exec(text);
  if (bad) {
    const cp = /** @type {number} */ (bad[0].codePointAt(0));
    return problem(
      'INVALID_CHARACTER',
      `The file contains the character U+${cp.toString(16).toUpperCase().padStart(4, '0')} at ${lineOf(text, bad.index)}, which XML does not allow.`,
    );
  }
  const plain = textNotSvg(text);
  if (plain) return plain;
  const declaration = /^<\?xml[\s?]/.test(text);
  if (declaration) {
    const end = text.indexOf('?>');
    const encoding = /\sencoding\s*=\s*(["'])([^"']*)\1/.exec(
      text.slice(0, end === -1 ? 200 : end),
    );
    if (encoding && !/^utf-?8$/i.test(encoding[2].trim())) {
      return problem(
        'NOT_UTF8',
        `The XML declaration says encoding=${quote(encoding[2])}; levels must be UTF-8.`,
        null,
        'Save the file again from Inkscape (UTF-8), or convert it to UTF-8 and change the declaration to encoding="UTF-8".',
      );
    }
  }
  let depth = 0;
  let elements = 0;
  const quoted = [0];
  // Character references are decoded in text and attribute values, not in comments, CDATA
  // sections or processing instructions: refs[r] is the next one not yet placed.
  const refs = illegalCharRefs(text);
  let r = 0;
  let i = text.indexOf('<');
  while (i !== -1) {
    if (r < refs.length && refs[r].index < i) return illegalRefProblem(text, refs[r]);
    const next = text.charAt(i + 1);
    let end;
    if (text.startsWith('<!--', i)) {
      end = text.indexOf('-->', i + 4);
      if (end === -1) return null; // unterminated: the parser reports it
      end += 2;
      while (r < refs.length && refs[r].index < end) r += 1;
    } else if (text.startsWith('<![CDATA[', i)) {
      end = text.indexOf(']]>', i + 9);
      if (end === -1) return null;
      end += 2;
      while (r < refs.length && refs[r].index < end) r += 1;
    } else if (next === '!') {
      const what = /^<!([A-Za-z]*)/.exec(text.slice(i, i + 20));
      return problem(
        'DOCTYPE_FORBIDDEN',
        `The file contains a <!${what?.[1] || ''}...> declaration at ${lineOf(text, i)}; DOCTYPE and entity declarations are not allowed.`,
      );
    } else if (next === '?') {
      const target = /^<\?([^\s?>]*)/.exec(text.slice(i, i + 64))?.[1] ?? '';
      if (!(i === 0 && declaration)) {
        return problem(
          'PROCESSING_INSTRUCTION',
          `The file contains the processing instruction <?${quote(target, 32).slice(1, -1)} ...?> at ${lineOf(text, i)}.`,
        );
      }
      end = text.indexOf('?>', i + 2);
      if (end === -1) return null;
      end += 1;
      while (r < refs.length && refs[r].index < end) r += 1;
    } else if (next === '/') {
      depth -= 1;
      end = text.indexOf('>', i + 2);
      if (end === -1) return null;
    } else if (NAME_START.test(next)) {
      elements += 1;
      if (elements > limits.maxElements) {
        return problem(
          'TOO_MANY_ELEMENTS',
          `The file has more than ${limits.maxElements} elements (the one at ${lineOf(text, i)} is over the limit).`,
        );
      }
      end = tagEnd(text, i + 1, quoted);
      if (end === -1) return null;
      if (quoted[0] > limits.maxAttributes) {
        return problem(
          'TOO_MANY_ATTRIBUTES',
          `An element has more than ${limits.maxAttributes} attributes (the one at ${lineOf(text, i)}).`,
        );
      }
      if (text.charAt(end - 1) !== '/') {
        depth += 1;
        if (depth > limits.maxDepth) {
          return problem(
            'TOO_DEEP',
            `Elements are nested more than ${limits.maxDepth} deep (at ${lineOf(text, i)}).`,
          );
        }
      }
    } else {
      end = i; // a stray "<": the parser reports it
    }
    i = text.indexOf('<', end + 1);
  }
  return r < refs.length ? illegalRefProblem(text, refs[r]) : null;
}

/**
 * Index of the ">" that ends the start tag beginning before `from`, skipping
 * quoted attribute values; -1 if there is none.
 * @param {string} text
 * @param {number} from
 * @param {number[]} quoted  out: quoted[0] is set to the number of quoted values (one per
 *   attribute in a well-formed tag)
 */
function tagEnd(text, from, quoted) {
  TAG_STOP.lastIndex = from;
  quoted[0] = 0;
  for (;;) {
    const stop = TAG_STOP.exec(text);
    if (!stop) return -1;
    if (stop[0] === '>') return stop.index;
    // A quoted attribute value: skip to its closing quote.
    const close = text.indexOf(stop[0], stop.index + 1);
    if (close === -1) return -1;
    quoted[0] += 1;
    TAG_STOP.lastIndex = close + 1;
  }
}

/** What ends or interrupts a start tag: its ">" or an opening quote. */
const TAG_STOP = /[>"']/g;

/**
 * Everything that happens before parsing.
 * @param {unknown} input
 * @param {{ maxBytes: number, maxDepth: number, maxElements: number, maxAttributes: number }} limits
 * @param {number} [totalBytes]  see decodeInput
 * @returns {{ text: string } | { problem: Problem }}
 */
export function checkRaw(input, limits, totalBytes) {
  const decoded = decodeInput(input, limits, totalBytes);
  if ('problem' in decoded) return decoded;
  const found = scanText(decoded.text, limits);
  return found ? { problem: found } : decoded;
}
