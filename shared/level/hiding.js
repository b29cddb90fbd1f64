/**
 * What hides an element from players: display none, visibility hidden or collapse, opacity at
 * most 0, by a style attribute, a presentation attribute, a style rule or an animation.
 *
 * The sanitizer keeps a value of these three properties only when it is one the hiding checks
 * can judge by reading it: a keyword, or a plain number or percentage for opacity. Everything
 * else (calc(0), var(--x, none), a keyword the browser does not know, two values) is dropped,
 * so what players get is what the checks read. A value the browser rejects would let an
 * earlier declaration win in its place ("display:none; display:nonsense" hides), which is why
 * unknown keywords are dropped too.
 */
import { TokenType } from '@csstools/css-tokenizer';
import { serializeToken } from './css-serialize.js';
import { tokenOf, tokenText } from './css-syntax.js';

/** @typedef {import('@csstools/css-parser-algorithms').ComponentValue} ComponentValue */

/** The properties that can hide an element. */
export const HIDING = new Set(['display', 'visibility', 'opacity']);

/** Keywords every property takes. */
const CSS_WIDE = new Set(['inherit', 'initial', 'unset', 'revert', 'revert-layer']);

/** The single-keyword values of display (CSS Display 3). */
const DISPLAY = new Set([
  'none',
  'contents',
  'inline',
  'block',
  'run-in',
  'flow',
  'flow-root',
  'table',
  'flex',
  'grid',
  'ruby',
  'math',
  'list-item',
  'inline-block',
  'inline-table',
  'inline-flex',
  'inline-grid',
  'table-row-group',
  'table-header-group',
  'table-footer-group',
  'table-row',
  'table-cell',
  'table-column-group',
  'table-column',
  'table-caption',
  'ruby-base',
  'ruby-text',
  'ruby-base-container',
  'ruby-text-container',
]);

const VISIBILITY = new Set(['visible', 'hidden', 'collapse']);

/**
 * Whether a value of a hiding property hides: display none, visibility hidden or collapse,
 * opacity at most 0 (a number or a percentage).
 * @param {string} name
 * @param {string} value  as hidingValue writes it: lower case, trimmed
 */
export function hides(name, value) {
  if (name === 'display') return value === 'none';
  if (name === 'visibility') return value === 'hidden' || value === 'collapse';
  if (name === 'opacity') {
    const n = value.endsWith('%') ? Number(value.slice(0, -1)) / 100 : Number(value);
    return n <= 0;
  }
  return false;
}

/**
 * A value of a hiding property as the checks read it (a keyword in lower case, or a number or
 * percentage), or null when it is not one they can judge: then it is not kept.
 * @param {string} name  display, visibility or opacity
 * @param {ComponentValue[]} values  the declaration's value, trimmed
 * @returns {string | null}
 */
export function hidingValue(name, values) {
  if (values.length !== 1) return null;
  const token = tokenOf(values[0]);
  if (token === null) return null;
  if (token[0] === TokenType.Ident) {
    const keyword = tokenText(token).toLowerCase();
    if (CSS_WIDE.has(keyword)) return keyword;
    if (name === 'display' && DISPLAY.has(keyword)) return keyword;
    if (name === 'visibility' && VISIBILITY.has(keyword)) return keyword;
    return null;
  }
  if (
    name === 'opacity' &&
    (token[0] === TokenType.Number || token[0] === TokenType.Percentage) &&
    Number.isFinite(/** @type {any} */ (token[4]).value)
  ) {
    return /** @type {{ text: string }} */ (serializeToken(token)).text;
  }
  return null;
}
