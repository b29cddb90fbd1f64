/**
 * The selectors a style rule may have, and the simple ones the loader matches itself.
 *
 * Selectors never fetch anything, but they are checked like values: a rule is kept only when
 * every selector of its list is made of
 *   - type selectors (`rect`) and `*`, without namespaces;
 *   - `#id`, `.class`, and attribute selectors: `[name]`, `[name=value]`, the operators
 *     `~= |= ^= $= *=`, an `i` or `s` flag, the value an identifier or a string;
 *   - the combinators: descendant (a space), `>`, `+`, `~`;
 *   - the pseudo-classes of PSEUDO_CLASSES, `:not()`, `:is()` and `:where()` of such selectors,
 *     `:nth-child()`, `:nth-last-child()`, `:nth-of-type()`, `:nth-last-of-type()` of An+B (no
 *     "of S"), `:lang()` and `:dir()`.
 * Anything else drops the rule: pseudo-elements, `:has()`, other functions, namespaces, the
 * nesting selector `&`, url(), at-keywords, stray strings or brackets. What a browser then
 * rejects among these is its own stricter reading; nothing it reads can go beyond this list.
 *
 * A selector that is one compound of a type (or `*`), #ids and .classes is also returned as a
 * Compound, which style-sheet.js matches against gameplay objects; any other selector is
 * returned as null (kept, but too complex for the loader to match).
 */
import { TokenType } from '@csstools/css-tokenizer';
import {
  isFunctionNode,
  isSimpleBlockNode,
  isWhitespaceNode,
} from '@csstools/css-parser-algorithms';
import { serializeValues } from './css-serialize.js';
import { isToken, splitCommas, tokenOf, tokenText, trim } from './css-syntax.js';

/** @typedef {import('@csstools/css-parser-algorithms').ComponentValue} ComponentValue */
/** @typedef {{ type: string | null, ids: string[], classes: string[] }} Compound */
/**
 * @typedef {{ text: string, compounds: (Compound | null)[] }} SelectorList
 *   text: the list as written out; compounds: per selector, its Compound or null
 */

/** Pseudo-classes without arguments that may be used. */
export const PSEUDO_CLASSES = new Set([
  'root',
  'empty',
  'first-child',
  'last-child',
  'only-child',
  'first-of-type',
  'last-of-type',
  'only-of-type',
  'hover',
  'active',
  'focus',
  'focus-visible',
  'focus-within',
]);

/** Functional pseudo-classes whose argument is a selector list. */
const OF_SELECTORS = new Set(['not', 'is', 'where']);
/** Functional pseudo-classes whose argument is An+B. */
const NTH = new Set(['nth-child', 'nth-last-child', 'nth-of-type', 'nth-last-of-type']);
/** The delims that prefix an attribute selector's "=" (`~=` and the like). */
const MATCH_PREFIX = new Set(['~', '|', '^', '$', '*']);

/**
 * A rule's prelude as a selector list, or null when it is not one that may be kept.
 * Recursive through :not(), :is() and :where(): the parse has bounded their nesting.
 * @param {ComponentValue[]} prelude
 * @returns {SelectorList | null}
 */
export function readSelectorList(prelude) {
  const parts = splitCommas(prelude).map(trim);
  /** @type {(Compound | null)[]} */
  const compounds = [];
  for (const part of parts) {
    const read = complexSelector(part);
    if (read === false) return null;
    compounds.push(read);
  }
  return { text: parts.map(serializeValues).join(', '), compounds };
}

/**
 * @param {ComponentValue[]} items  trimmed
 * @returns {Compound | null | false}  false: not allowed
 */
function complexSelector(items) {
  if (items.length === 0) return false;
  let i = 0;
  let count = 0;
  /** @type {Compound | null} */
  let only;
  for (;;) {
    const read = compoundSelector(items, i);
    if (read === false) return false;
    count += 1;
    only = read.compound;
    i = read.next;
    if (i >= items.length) break;
    let spaced = false;
    while (i < items.length && isWhitespaceNode(items[i])) {
      spaced = true;
      i += 1;
    }
    const v = items[i];
    if (
      isToken(v, TokenType.Delim, '>') ||
      isToken(v, TokenType.Delim, '+') ||
      isToken(v, TokenType.Delim, '~')
    ) {
      i += 1;
      while (i < items.length && isWhitespaceNode(items[i])) i += 1;
    } else if (!spaced) return false;
    if (i >= items.length) return false; // a combinator with nothing after it
  }
  return count === 1 ? only : null;
}

/**
 * @param {ComponentValue[]} items
 * @param {number} start
 * @returns {{ compound: Compound | null, next: number } | false}
 */
function compoundSelector(items, start) {
  let i = start;
  /** @type {string | null} */
  let type = null;
  /** @type {string[]} */
  const ids = [];
  /** @type {string[]} */
  const classes = [];
  let simple = true;
  const first = tokenOf(items[i]);
  if (first !== null && first[0] === TokenType.Ident) {
    type = tokenText(first);
    i += 1;
  } else if (isToken(items[i], TokenType.Delim, '*')) {
    i += 1;
  }
  if (isToken(items[i], TokenType.Delim, '|')) return false; // a namespace
  while (i < items.length) {
    const v = items[i];
    const token = tokenOf(v);
    if (token !== null && token[0] === TokenType.Hash) {
      if (/** @type {any} */ (token[4]).type !== 'id') return false; // "#1a" is no id selector
      ids.push(tokenText(token));
      i += 1;
    } else if (isToken(v, TokenType.Delim, '.')) {
      const name = tokenOf(items[i + 1]);
      if (name === null || name[0] !== TokenType.Ident) return false;
      classes.push(tokenText(name));
      i += 2;
    } else if (isSimpleBlockNode(v) && v.startToken[1] === '[') {
      if (!attributeSelector(trim(v.value))) return false;
      simple = false;
      i += 1;
    } else if (isToken(v, TokenType.Colon)) {
      const next = items[i + 1];
      const name = tokenOf(next);
      if (name !== null && name[0] === TokenType.Ident) {
        if (!PSEUDO_CLASSES.has(tokenText(name).toLowerCase())) return false;
      } else if (next === undefined || !isFunctionNode(next) || !pseudoFunction(next)) {
        return false; // a pseudo-element ("::"), or a function that is not allowed
      }
      simple = false;
      i += 2;
    } else break;
  }
  if (i === start) return false;
  return { compound: simple ? { type, ids, classes } : null, next: i };
}

/**
 * @param {import('@csstools/css-parser-algorithms').FunctionNode} fn
 */
function pseudoFunction(fn) {
  const name = fn.getName().toLowerCase();
  const args = trim(fn.value);
  if (OF_SELECTORS.has(name)) return readSelectorList(args) !== null;
  if (args.length === 0) return false;
  if (NTH.has(name)) {
    return args.every((v) => {
      const t = tokenOf(v);
      if (isWhitespaceNode(v)) return true;
      if (t === null) return false;
      if (t[0] === TokenType.Ident) return tokenText(t).toLowerCase() !== 'of';
      return (
        t[0] === TokenType.Number ||
        t[0] === TokenType.Dimension ||
        (t[0] === TokenType.Delim && ['+', '-'].includes(tokenText(t)))
      );
    });
  }
  if (name === 'lang') {
    return args.every((v) => {
      const t = tokenOf(v);
      return (
        isWhitespaceNode(v) ||
        (t !== null && [TokenType.Ident, TokenType.String, TokenType.Comma].includes(t[0]))
      );
    });
  }
  if (name === 'dir') {
    const t = tokenOf(args[0]);
    return args.length === 1 && t !== null && t[0] === TokenType.Ident;
  }
  return false;
}

/**
 * The inside of [...]: a name, then optionally an operator, a value and a flag.
 * @param {ComponentValue[]} items  trimmed
 */
function attributeSelector(items) {
  const parts = items.filter((v) => !isWhitespaceNode(v));
  const name = tokenOf(parts[0]);
  if (name === null || name[0] !== TokenType.Ident) return false;
  if (parts.length === 1) return true;
  let k = 1;
  const op = tokenOf(parts[k]);
  if (op === null || op[0] !== TokenType.Delim) return false;
  if (MATCH_PREFIX.has(tokenText(op))) {
    // "~=" is two delims with nothing between them.
    if (items.indexOf(parts[k + 1]) !== items.indexOf(parts[k]) + 1) return false;
    k += 1;
  }
  if (!isToken(parts[k], TokenType.Delim, '=')) return false;
  const value = tokenOf(parts[k + 1]);
  if (value === null || (value[0] !== TokenType.Ident && value[0] !== TokenType.String))
    return false;
  if (parts.length === k + 2) return true;
  const flag = tokenOf(parts[k + 2]);
  return (
    parts.length === k + 3 &&
    flag !== null &&
    flag[0] === TokenType.Ident &&
    ['i', 's'].includes(tokenText(flag).toLowerCase())
  );
}

/**
 * A keyframe rule's prelude: from, to and percentages, in a list. Written out, or null.
 * @param {ComponentValue[]} prelude
 * @returns {string | null}
 */
export function readKeyframeSelector(prelude) {
  const parts = splitCommas(prelude).map(trim);
  for (const part of parts) {
    const t = tokenOf(part[0]);
    if (part.length !== 1 || t === null) return null;
    const ok =
      (t[0] === TokenType.Ident && ['from', 'to'].includes(tokenText(t).toLowerCase())) ||
      (t[0] === TokenType.Percentage && Number.isFinite(/** @type {any} */ (t[4]).value));
    if (!ok) return null;
  }
  return parts.map(serializeValues).join(', ');
}
