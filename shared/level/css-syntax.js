/**
 * CSS read the way browsers read it. @csstools' tokenizer and parser (CSS Syntax Level 3) turn
 * the text into component values: tokens, functions and the blocks of matching brackets, with
 * escapes decoded, strings ended at a newline (a bad string), comments taken out. On those,
 * this module builds the structure of the current CSS Syntax draft, which browsers follow with
 * CSS Nesting: the rules of a style sheet (at-rules and qualified rules) and the contents of a
 * block (declarations, and rules nested among them). It only says what the text is; css.js
 * decides what of it is kept.
 *
 * Nesting: @csstools' parser recurses once per block and function, and so does every walk over
 * its tree (here, css.js, css-selector.js, css-serialize.js). So before it runs, the tokens are
 * scanned once, iteratively, matching each opening with its closer exactly as the parser will;
 * CSS nested deeper than the limit (limits.js maxCssDepth) is refused there, with where, and
 * every recursion after it is bounded by the limit.
 */
import { TokenType, tokenizer } from '@csstools/css-tokenizer';
import {
  isSimpleBlockNode,
  isTokenNode,
  isWhitespaceNode,
  parseListOfComponentValues,
} from '@csstools/css-parser-algorithms';

/** @typedef {import('@csstools/css-parser-algorithms').ComponentValue} ComponentValue */
/** @typedef {import('@csstools/css-parser-algorithms').SimpleBlockNode} SimpleBlockNode */
/** @typedef {import('@csstools/css-tokenizer').CSSToken} CSSToken */
/**
 * @typedef {{ kind: 'at', name: string, prelude: ComponentValue[], block: SimpleBlockNode | null }} AtRule
 *   name: decoded and in lower case, without the "@"; block: null for a statement (@import ...;)
 * @typedef {{ kind: 'qualified', prelude: ComponentValue[], block: SimpleBlockNode }} QualifiedRule
 * @typedef {AtRule | QualifiedRule} Rule
 * @typedef {{ name: string, value: ComponentValue[], important: boolean }} Declaration
 *   name: decoded, in lower case; value: without the whitespace around it and without !important
 * @typedef {{ declarations: Declaration[], rules: Rule[] }} BlockContents
 * @typedef {{ tooDeep: number }} TooDeep  the offset in the text of the opening past the limit
 */

/** The token that closes each kind of opening token. */
const CLOSER = new Map([
  [TokenType.Function, TokenType.CloseParen],
  [TokenType.OpenParen, TokenType.CloseParen],
  [TokenType.OpenSquare, TokenType.CloseSquare],
  [TokenType.OpenCurly, TokenType.CloseCurly],
]);

/**
 * CSS text to component values, comments left out, refusing nesting deeper than `maxDepth`.
 * Blocks and functions count alike: `@media all { rect { fill: rgb(0 0 0) } }` is 3 deep.
 * @param {string} text
 * @param {number} maxDepth
 * @returns {{ values: ComponentValue[] } | TooDeep}
 */
export function parseValues(text, maxDepth) {
  /** @type {ComponentValue[]} */
  let values = [];
  const tooDeep = readItems(text, maxDepth, 'whole', (v) => {
    values = v;
  });
  return tooDeep ?? { values };
}

/**
 * Reads CSS text one item at a time, checking the nesting as it goes: the tokens of each item
 * are parsed into component values on their own and handed to `onItem`, so that a sheet of
 * 150,000 rules never holds more than one rule's tree (held all at once, collecting their
 * garbage cost seconds). An item is
 *   - 'sheet': a rule: up to a ";" outside any block when it is an at-rule, or up to where the
 *     {} block it opened at the top closes;
 *   - 'declarations': up to a ";" outside any block;
 *   - 'whole': the whole text.
 * The algorithms below stop at those same places, so reading item by item gives the same
 * rules and declarations as reading the whole.
 * @param {string} text
 * @param {number} maxDepth
 * @param {'sheet' | 'declarations' | 'whole'} mode
 * @param {(values: ComponentValue[]) => void} onItem
 * @returns {TooDeep | null}
 */
function readItems(text, maxDepth, mode, onItem) {
  const reader = tokenizer({ css: text });
  /** @type {CSSToken[]} */
  let item = [];
  /** Whether the item so far has a token other than whitespace, CDO and CDC, and its first. */
  let firstType = null;
  /** The closers the open blocks and functions wait for, innermost last. */
  const open = [];
  const flush = () => {
    if (item.length > 0) onItem(parseListOfComponentValues(item));
    item = [];
    firstType = null;
  };
  while (!reader.endOfFile()) {
    const token = reader.nextToken();
    const type = token[0];
    if (type === TokenType.Comment) continue;
    item.push(token);
    if (
      firstType === null &&
      type !== TokenType.Whitespace &&
      type !== TokenType.CDO &&
      type !== TokenType.CDC
    ) {
      firstType = type;
    }
    const closer = CLOSER.get(type);
    if (closer !== undefined) {
      if (open.length >= maxDepth) return { tooDeep: token[2] };
      open.push(closer);
    } else if (open.length > 0 && type === open[open.length - 1]) {
      // Any other closer is an ordinary token inside the block, as the parser reads it.
      open.pop();
      if (mode === 'sheet' && open.length === 0 && type === TokenType.CloseCurly) flush();
    } else if (open.length === 0 && type === TokenType.Semicolon) {
      if (mode === 'declarations' || (mode === 'sheet' && firstType === TokenType.AtKeyword)) {
        flush();
      }
    }
  }
  flush();
  return null;
}

/**
 * The token of a component value that is a single token, else null.
 * @param {ComponentValue | undefined} v
 * @returns {CSSToken | null}
 */
export function tokenOf(v) {
  return v !== undefined && isTokenNode(v) ? v.value : null;
}

/**
 * Whether a component value is the token of that type (and, for delims, that character).
 * @param {ComponentValue | undefined} v
 * @param {TokenType} type
 * @param {string} [delim]
 */
export function isToken(v, type, delim) {
  const t = tokenOf(v);
  return (
    t !== null &&
    t[0] === type &&
    (delim === undefined || /** @type {any} */ (t[4]).value === delim)
  );
}

/**
 * The decoded value of an ident, function, at-keyword, hash, string or url token.
 * @param {CSSToken} token
 * @returns {string}
 */
export function tokenText(token) {
  return String(/** @type {any} */ (token[4])?.value ?? '');
}

/**
 * @param {ComponentValue} v
 * @param {string} bracket
 */
const isBlock = (v, bracket) => isSimpleBlockNode(v) && v.startToken[1] === bracket;

/**
 * The values without the whitespace at either end.
 * @param {ComponentValue[]} values
 */
export function trim(values) {
  let start = 0;
  let end = values.length;
  while (start < end && isWhitespaceNode(values[start])) start += 1;
  while (end > start && isWhitespaceNode(values[end - 1])) end -= 1;
  return start === 0 && end === values.length ? values : values.slice(start, end);
}

/**
 * The values split at their top-level commas.
 * @param {ComponentValue[]} values
 * @returns {ComponentValue[][]}
 */
export function splitCommas(values) {
  /** @type {ComponentValue[][]} */
  const parts = [[]];
  for (const v of values) {
    if (isToken(v, TokenType.Comma)) parts.push([]);
    else parts[parts.length - 1].push(v);
  }
  return parts;
}

/**
 * A style sheet's rules, one at a time ("consume a stylesheet's contents": CDO and CDC ignored
 * at the top). Rules handed out before the nesting is found too deep are to be discarded.
 * @param {string} text
 * @param {number} maxDepth
 * @param {(rule: Rule) => void} onRule
 * @returns {TooDeep | null}
 */
export function parseStyleSheet(text, maxDepth, onRule) {
  return readItems(text, maxDepth, 'sheet', (values) => {
    let i = 0;
    while (i < values.length) {
      const v = values[i];
      if (isWhitespaceNode(v) || isToken(v, TokenType.CDO) || isToken(v, TokenType.CDC)) {
        i += 1;
        continue;
      }
      const read = isToken(v, TokenType.AtKeyword)
        ? atRule(values, i)
        : qualifiedRule(values, i, false);
      if (read.rule) onRule(read.rule);
      i = read.next;
    }
  });
}

/**
 * A declaration list, as in a style attribute, one declaration (or nested rule) at a time.
 * What was handed out before the nesting is found too deep is to be discarded.
 * @param {string} text
 * @param {number} maxDepth
 * @param {(declaration: Declaration) => void} onDeclaration
 * @param {(rule: Rule) => void} onRule
 * @returns {TooDeep | null}
 */
export function parseDeclarationList(text, maxDepth, onDeclaration, onRule) {
  return readItems(text, maxDepth, 'declarations', (values) => {
    const contents = blockContents(values);
    contents.declarations.forEach(onDeclaration);
    contents.rules.forEach(onRule);
  });
}

/**
 * "Consume an at-rule": the prelude up to a ";" (a statement) or a {} block.
 * @param {ComponentValue[]} values
 * @param {number} i  at the at-keyword
 * @returns {{ rule: Rule | null, next: number }}
 */
function atRule(values, i) {
  const name = tokenText(/** @type {CSSToken} */ (tokenOf(values[i]))).toLowerCase();
  /** @type {ComponentValue[]} */
  const prelude = [];
  for (let k = i + 1; k < values.length; k += 1) {
    const v = values[k];
    if (isToken(v, TokenType.Semicolon)) {
      return { rule: { kind: 'at', name, prelude, block: null }, next: k + 1 };
    }
    if (isBlock(v, '{')) {
      return {
        rule: { kind: 'at', name, prelude, block: /** @type {SimpleBlockNode} */ (v) },
        next: k + 1,
      };
    }
    prelude.push(v);
  }
  return { rule: { kind: 'at', name, prelude, block: null }, next: values.length };
}

/**
 * "Consume a qualified rule": the prelude up to its {} block. Nested (among declarations), a
 * ";" ends it as invalid. A prelude that starts like a custom property ("--x:") is no rule.
 * @param {ComponentValue[]} values
 * @param {number} i
 * @param {boolean} nested
 * @returns {{ rule: Rule | null, next: number }}
 */
function qualifiedRule(values, i, nested) {
  /** @type {ComponentValue[]} */
  const prelude = [];
  for (let k = i; k < values.length; k += 1) {
    const v = values[k];
    if (nested && isToken(v, TokenType.Semicolon)) return { rule: null, next: k + 1 };
    if (isBlock(v, '{')) {
      const lead = trim(prelude);
      const first = tokenOf(lead[0]);
      const looksCustom =
        first !== null &&
        first[0] === TokenType.Ident &&
        tokenText(first).startsWith('--') &&
        isToken(trim(lead.slice(1))[0], TokenType.Colon);
      const block = /** @type {SimpleBlockNode} */ (v);
      return { rule: looksCustom ? null : { kind: 'qualified', prelude, block }, next: k + 1 };
    }
    prelude.push(v);
  }
  return { rule: null, next: values.length };
}

/**
 * "Consume a block's contents": declarations, and the rules nested among them. An item that
 * does not read as a declaration is read again as a nested rule, as browsers do.
 * @param {ComponentValue[]} values
 * @returns {BlockContents}
 */
export function blockContents(values) {
  /** @type {Declaration[]} */
  const declarations = [];
  /** @type {Rule[]} */
  const rules = [];
  let i = 0;
  while (i < values.length) {
    const v = values[i];
    if (isWhitespaceNode(v) || isToken(v, TokenType.Semicolon)) {
      i += 1;
      continue;
    }
    if (isToken(v, TokenType.AtKeyword)) {
      const read = atRule(values, i);
      if (read.rule) rules.push(read.rule);
      i = read.next;
      continue;
    }
    let end = i;
    while (end < values.length && !isToken(values[end], TokenType.Semicolon)) end += 1;
    const declaration = readDeclaration(values, i, end);
    if (declaration) {
      declarations.push(declaration);
      i = end + 1;
      continue;
    }
    const read = qualifiedRule(values, i, true);
    if (read.rule) rules.push(read.rule);
    i = read.next;
  }
  return { declarations, rules };
}

/**
 * "Consume a declaration" from values[start..end): an identifier, a colon, the value.
 * @param {ComponentValue[]} values
 * @param {number} start
 * @param {number} end  the ";" after it, or the end
 * @returns {Declaration | null}
 */
function readDeclaration(values, start, end) {
  const first = tokenOf(values[start]);
  if (first === null || first[0] !== TokenType.Ident) return null;
  let k = start + 1;
  while (k < end && isWhitespaceNode(values[k])) k += 1;
  if (k >= end || !isToken(values[k], TokenType.Colon)) return null;
  const rawName = tokenText(first);
  const custom = rawName.startsWith('--');
  let value = trim(values.slice(k + 1, end));
  let important = false;
  const last = tokenOf(value[value.length - 1]);
  if (
    last !== null &&
    last[0] === TokenType.Ident &&
    tokenText(last).toLowerCase() === 'important'
  ) {
    const before = trim(value.slice(0, -1));
    if (isToken(before[before.length - 1], TokenType.Delim, '!')) {
      important = true;
      value = trim(before.slice(0, -1));
    }
  }
  // A {} block with anything else beside it makes this a nested rule, not a declaration.
  if (
    !custom &&
    value.some((x) => isBlock(x, '{')) &&
    value.some((x) => !isBlock(x, '{') && !isWhitespaceNode(x))
  ) {
    return null;
  }
  return { name: custom ? rawName : rawName.toLowerCase(), value, important };
}
