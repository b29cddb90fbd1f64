/**
 * CSS written from parsed component values (css-syntax.js), never from the source text: every
 * token is written from its decoded value (an identifier, a string, a number, a URL), escaped
 * the way CSSOM serializes it (https://drafts.csswg.org/cssom/#common-serializing-idioms), so
 * that a browser reads back exactly the tokens the sanitizer checked. Comments are not written;
 * where two tokens would run together without one (`a`, a comment, `b` is two identifiers; `ab`
 * is one), an empty comment is put back, per CSS Syntax Level 3, §9 "Serialization".
 */
import { TokenType } from '@csstools/css-tokenizer';
import {
  isFunctionNode,
  isSimpleBlockNode,
  isTokenNode,
  isWhitespaceNode,
} from '@csstools/css-parser-algorithms';

/** @typedef {import('@csstools/css-parser-algorithms').ComponentValue} ComponentValue */
/** @typedef {import('@csstools/css-tokenizer').CSSToken} CSSToken */

/**
 * @param {number} cp
 * @returns {string}  the code point as a CSS hex escape, with the space that ends it
 */
const hexEscape = (cp) => `\\${cp.toString(16)} `;

/**
 * Whether a code point may appear unescaped in an identifier after its start.
 * @param {number} cp
 */
function isNameCodePoint(cp) {
  return (
    cp >= 0x80 ||
    cp === 0x2d || // -
    cp === 0x5f || // _
    (cp >= 0x30 && cp <= 0x39) ||
    (cp >= 0x41 && cp <= 0x5a) ||
    (cp >= 0x61 && cp <= 0x7a)
  );
}

/** @param {number} cp */
const isControl = (cp) => (cp >= 0x1 && cp <= 0x1f) || cp === 0x7f;

/**
 * CSSOM "serialize an identifier".
 * @param {string} name  decoded, non-empty
 */
export function serializeIdent(name) {
  let out = '';
  const chars = Array.from(name);
  chars.forEach((ch, i) => {
    const cp = /** @type {number} */ (ch.codePointAt(0));
    const digit = cp >= 0x30 && cp <= 0x39;
    if (cp === 0) out += '\ufffd';
    else if (isControl(cp)) out += hexEscape(cp);
    else if (digit && (i === 0 || (i === 1 && chars[0] === '-'))) out += hexEscape(cp);
    else if (i === 0 && ch === '-' && chars.length === 1) out += '\\-';
    else if (isNameCodePoint(cp)) out += ch;
    else out += `\\${ch}`;
  });
  return out;
}

/**
 * The name of a hash token (`#` + name): name code points as they are, the rest escaped.
 * @param {string} name
 */
function serializeName(name) {
  let out = '';
  for (const ch of name) {
    const cp = /** @type {number} */ (ch.codePointAt(0));
    if (cp === 0) out += '\ufffd';
    else if (isControl(cp)) out += hexEscape(cp);
    else if (isNameCodePoint(cp)) out += ch;
    else out += `\\${ch}`;
  }
  return out;
}

/**
 * CSSOM "serialize a string", in single quotes (as Inkscape writes them: inside a style
 * attribute they need no XML escape), with quotes, backslashes and controls (newlines
 * included) escaped.
 * @param {string} text
 */
export function serializeString(text) {
  let out = "'";
  for (const ch of text) {
    const cp = /** @type {number} */ (ch.codePointAt(0));
    if (cp === 0) out += '\ufffd';
    else if (isControl(cp)) out += hexEscape(cp);
    else if (ch === "'" || ch === '\\') out += `\\${ch}`;
    else out += ch;
  }
  return `${out}'`;
}

/** What an unquoted url() may hold as it is. */
// eslint-disable-next-line no-control-regex
const PLAIN_URL = /^[^\s"'()\\\u0000-\u001f\u007f]+$/;

/**
 * A url() of a decoded URL: unquoted when nothing in it needs escaping, else quoted.
 * @param {string} url
 */
export function serializeUrl(url) {
  return PLAIN_URL.test(url) ? `url(${url})` : `url(${serializeString(url)})`;
}

/**
 * A number as CSS reads it back: JavaScript's shortest round-trip form is valid CSS number
 * syntax ("1e+21", "1e-7", "0.5"); callers refuse non-finite values first. A "+" written in
 * the source is kept: An+B reads "2n+1" and "2n 1" differently.
 * @param {number} n
 * @param {string | undefined} sign  the sign character the source had
 */
function serializeNumber(n, sign) {
  const text = String(Object.is(n, -0) ? 0 : n);
  return sign === '+' && n >= 0 ? `+${text}` : text;
}

/**
 * A dimension's unit: an identifier, whose leading "e" is escaped when what follows would
 * read as an exponent ("1" with the unit "e3" must not come back as 1000).
 * @param {string} unit
 */
function serializeUnit(unit) {
  const ident = serializeIdent(unit);
  return /^[eE](?:[0-9]|[+-][0-9])/.test(ident)
    ? `${hexEscape(ident.charCodeAt(0))}${ident.slice(1)}`
    : ident;
}

/**
 * How a piece of serialized CSS starts or ends, for the table of token pairs that would run
 * together (CSS Syntax §9): a token type, or "delim" plus the character.
 * @typedef {string} Edge
 */

/** For each kind of last token, the kinds of next token that need a comment in between. */
const RUNS_TOGETHER = (() => {
  const wordLike = [
    'ident',
    'function',
    'url',
    'bad-url',
    'delim-',
    'number',
    'percentage',
    'dimension',
  ];
  /** @type {Record<string, string[]>} */
  const table = {
    ident: [...wordLike, 'CDC', '('],
    'at-keyword': [...wordLike, 'CDC'],
    hash: [...wordLike, 'CDC'],
    dimension: [...wordLike, 'CDC'],
    'delim#': wordLike,
    'delim-': wordLike,
    number: [...wordLike, 'delim%'],
    'delim@': ['ident', 'function', 'url', 'bad-url', 'delim-', 'CDC'],
    'delim.': ['number', 'percentage', 'dimension'],
    'delim+': ['number', 'percentage', 'dimension'],
    'delim/': ['delim*'],
  };
  return new Map(Object.entries(table).map(([k, v]) => [k, new Set(v)]));
})();

/**
 * @param {Edge} last
 * @param {Edge} next
 */
export function runTogether(last, next) {
  return RUNS_TOGETHER.get(last)?.has(next) ?? false;
}

/** @type {Partial<Record<string, string>>} */
const TOKEN_EDGE = {
  [TokenType.Ident]: 'ident',
  [TokenType.Function]: 'function',
  [TokenType.URL]: 'url',
  [TokenType.BadURL]: 'bad-url',
  [TokenType.Number]: 'number',
  [TokenType.Percentage]: 'percentage',
  [TokenType.Dimension]: 'dimension',
  [TokenType.CDC]: 'CDC',
  [TokenType.AtKeyword]: 'at-keyword',
  [TokenType.Hash]: 'hash',
  [TokenType.OpenParen]: '(',
};

/**
 * The serialization of one token, with its edges; null for a token that is never written
 * (comments, bad strings and URLs, EOF: the checkers refuse them before anything is written).
 * @param {CSSToken} token
 * @returns {{ text: string, edge: Edge, first?: Edge } | null}  first: how it starts, when that
 *   differs from how it ends (a "+" number runs together with nothing before it)
 */
export function serializeToken(token) {
  const data = /** @type {any} */ (token[4]);
  let text;
  switch (token[0]) {
    case TokenType.Ident:
      text = serializeIdent(data.value);
      break;
    case TokenType.Function:
      text = `${serializeIdent(data.value)}(`;
      break;
    case TokenType.AtKeyword:
      text = `@${serializeIdent(data.value)}`;
      break;
    case TokenType.Hash:
      text = `#${serializeName(data.value)}`;
      break;
    case TokenType.String:
      text = serializeString(data.value);
      break;
    case TokenType.URL:
      text = serializeUrl(data.value);
      break;
    case TokenType.Number:
      text = serializeNumber(data.value, data.signCharacter);
      break;
    case TokenType.Percentage:
      text = `${serializeNumber(data.value, data.signCharacter)}%`;
      break;
    case TokenType.Dimension:
      text = `${serializeNumber(data.value, data.signCharacter)}${serializeUnit(data.unit)}`;
      break;
    case TokenType.Delim:
      if (data.value === '\\') return null; // a backslash that escapes nothing
      text = data.value;
      break;
    case TokenType.Whitespace:
      return { text: ' ', edge: 'ws' };
    case TokenType.Colon:
      text = ':';
      break;
    case TokenType.Semicolon:
      text = ';';
      break;
    case TokenType.Comma:
      text = ',';
      break;
    case TokenType.OpenParen:
      text = '(';
      break;
    case TokenType.CloseParen:
      text = ')';
      break;
    case TokenType.OpenSquare:
      text = '[';
      break;
    case TokenType.CloseSquare:
      text = ']';
      break;
    case TokenType.OpenCurly:
      text = '{';
      break;
    case TokenType.CloseCurly:
      text = '}';
      break;
    case TokenType.CDO:
      text = '<!--';
      break;
    case TokenType.CDC:
      text = '-->';
      break;
    default:
      return null;
  }
  const edge =
    TOKEN_EDGE[token[0]] ?? (token[0] === TokenType.Delim ? `delim${data.value}` : token[0]);
  return text.startsWith('+') ? { text, edge, first: 'signed' } : { text, edge };
}

/**
 * The URL of url("...") written as a function of one string (the same as url(...) to CSS).
 * @param {import('@csstools/css-parser-algorithms').FunctionNode} fn
 * @returns {string | null}
 */
function urlOf(fn) {
  if (fn.getName().toLowerCase() !== 'url') return null;
  const args = fn.value.filter((v) => !isWhitespaceNode(v));
  const t = args.length === 1 && isTokenNode(args[0]) ? args[0].value : null;
  return t !== null && t[0] === TokenType.String ? /** @type {any} */ (t[4]).value : null;
}

/**
 * Writes component values, whitespace collapsed to one space and trimmed at both ends.
 * Recursive over functions and blocks: the parse (css-syntax.js) has bounded their nesting.
 * @param {ComponentValue[]} values
 * @returns {string}
 */
export function serializeValues(values) {
  /** @type {string[]} */
  const out = [];
  /** @type {Edge} */
  let last = 'ws';
  let space = false;
  /**
   * @param {string} text
   * @param {Edge} first
   * @param {Edge} end
   */
  const put = (text, first, end) => {
    if (space && out.length > 0) out.push(' ');
    else if (runTogether(last, first)) out.push('/**/');
    space = false;
    out.push(text);
    last = end;
  };
  for (const v of values) {
    if (isTokenNode(v)) {
      const t = serializeToken(v.value);
      if (t === null) continue;
      if (t.edge === 'ws') space = true;
      else put(t.text, t.first ?? t.edge, t.edge);
    } else if (isFunctionNode(v)) {
      const url = urlOf(v);
      if (url !== null) put(serializeUrl(url), 'url', ')');
      else put(`${serializeIdent(v.getName())}(${serializeValues(v.value)})`, 'function', ')');
    } else if (isSimpleBlockNode(v)) {
      const open = /** @type {string} */ (v.startToken[1]);
      const close = { '(': ')', '[': ']', '{': '}' }[open] ?? '';
      put(`${open}${serializeValues(v.value)}${close}`, open, close);
    } else if (isWhitespaceNode(v)) space = true;
    // Comments are not written; runTogether keeps the tokens on either side apart.
  }
  return out.join('');
}
