/**
 * The CSS allowlist of the display sanitizer. Every <style> sheet, style attribute and
 * presentation attribute is parsed the way browsers parse it (css-syntax.js), rebuilt from what
 * the allowlist keeps, and written out from the parse (css-serialize.js): no source text
 * reaches the output, so no spelling of anything (escapes, comments, bad strings, case) can
 * mean one thing here and another in a browser.
 *
 * Kept:
 *  - declarations of PROPERTIES whose value is made only of identifiers, numbers, dimensions,
 *    percentages, hex colours, strings, commas, the delims `/ + - *`, url(#id) references into
 *    the file, and the functions of FUNCTIONS (colours and maths) of the same; the hiding
 *    properties only with a value hiding.js can judge. !important is dropped, so a style
 *    attribute always beats a rule, as the loader's hiding checks assume;
 *  - style rules whose selectors css-selector.js allows, at the top of the sheet or inside
 *    @media and @supports blocks (themselves nested as deep as the nesting limit allows) whose
 *    condition is plain: identifiers, numbers, comparisons, brackets, no function, no url();
 *  - @keyframes of from, to and percentage selectors.
 * Dropped and reported: @import (STYLE_IMPORT_REMOVED); a value that fetches or embeds
 * something: url() outside the file, image-set(), image(), cross-fade(), element(), paint(),
 * src() (EXTERNAL_REFERENCE_REMOVED); any other value not allowed (ATTRIBUTE_REMOVED); rules
 * nested in style rules, other at-rules, selectors and conditions not allowed
 * (STYLE_RULE_REMOVED). Dropped silently: properties not in PROPERTIES (Inkscape's own
 * -inkscape-font-specification, custom properties, background-image, content...), @charset, and
 * declarations outside any rule, which browsers ignore too.
 */
import { TokenType, tokenizer } from '@csstools/css-tokenizer';
import {
  isFunctionNode,
  isSimpleBlockNode,
  isWhitespaceNode,
} from '@csstools/css-parser-algorithms';
import { readKeyframeSelector, readSelectorList } from './css-selector.js';
import { serializeValues } from './css-serialize.js';
import {
  blockContents,
  parseDeclarationList,
  parseStyleSheet,
  parseValues,
  tokenOf,
  tokenText,
  trim,
} from './css-syntax.js';
import { HIDING, hidingValue } from './hiding.js';
import { LIMITS } from './limits.js';

/** @typedef {import('@csstools/css-parser-algorithms').ComponentValue} ComponentValue */
/** @typedef {import('./css-syntax.js').Rule} Rule */
/** @typedef {import('./css-syntax.js').Declaration} Declaration */
/** @typedef {import('./css-syntax.js').TooDeep} TooDeep */
/** @typedef {import('./css-selector.js').Compound} Compound */
/** @typedef {'external' | 'unsafe'} Drop  why a value is not kept: it fetches, or it is not allowed */
/**
 * @typedef {{ selector: string, compounds: (Compound | null)[], declarations: [string, string][] }} StyleRule
 *   a kept style rule, wherever it is in the sheet (@media and @supports flattened away)
 * @typedef {{ imports: number, external: number, unsafe: number, rules: number,
 *   effects: number }} CssReport  effects: declarations the caller's keep() left out
 *   how many @imports, fetching values, other values and rules were dropped
 * @typedef {{ css: string, rules: StyleRule[], report: CssReport }} SanitizedSheet
 * @typedef {{ declarations: [string, string][], dropped: { kind: Drop, property: string }[],
 *   rules: number }} SanitizedDeclarations  rules: how many rules the list held (dropped)
 */

export const PROPERTIES = new Set([
  'alignment-baseline',
  'baseline-shift',
  'clip',
  'clip-path',
  'clip-rule',
  'color',
  'color-interpolation',
  'color-interpolation-filters',
  'color-rendering',
  'cursor',
  'direction',
  'display',
  'dominant-baseline',
  'fill',
  'fill-opacity',
  'fill-rule',
  'filter',
  'flood-color',
  'flood-opacity',
  'font',
  'font-family',
  'font-feature-settings',
  'font-kerning',
  'font-size',
  'font-size-adjust',
  'font-stretch',
  'font-style',
  'font-variant',
  'font-variant-caps',
  'font-variant-ligatures',
  'font-variant-numeric',
  'font-variation-settings',
  'font-weight',
  'image-rendering',
  'isolation',
  'letter-spacing',
  'lighting-color',
  'line-height',
  'marker',
  'marker-end',
  'marker-mid',
  'marker-start',
  'mask',
  'mask-type',
  'mix-blend-mode',
  'opacity',
  'overflow',
  'paint-order',
  'pointer-events',
  'shape-rendering',
  'stop-color',
  'stop-opacity',
  'stroke',
  'stroke-dasharray',
  'stroke-dashoffset',
  'stroke-linecap',
  'stroke-linejoin',
  'stroke-miterlimit',
  'stroke-opacity',
  'stroke-width',
  'text-align',
  'text-anchor',
  'text-decoration',
  'text-decoration-color',
  'text-decoration-line',
  'text-decoration-style',
  'text-orientation',
  'text-rendering',
  'text-transform',
  'unicode-bidi',
  'vector-effect',
  'visibility',
  'white-space',
  'word-spacing',
  'writing-mode',
]);

/** Functions a value may use: colours and maths, which only compute. */
const FUNCTIONS = new Set([
  'rgb',
  'rgba',
  'hsl',
  'hsla',
  'hwb',
  'lab',
  'lch',
  'oklab',
  'oklch',
  'color',
  'color-mix',
  'light-dark',
  'calc',
  'min',
  'max',
  'clamp',
  'round',
  'mod',
  'rem',
  'abs',
  'sign',
  'sin',
  'cos',
  'tan',
  'asin',
  'acos',
  'atan',
  'atan2',
  'pow',
  'sqrt',
  'hypot',
  'log',
  'exp',
  'rect',
]);

/**
 * Functions that fetch or embed an image or a resource (url() outside the file is one too).
 * Never kept; reported as external references.
 */
const FETCHING = new Set([
  'url',
  'src',
  'image-set',
  '-webkit-image-set',
  'image',
  '-webkit-image',
  'cross-fade',
  '-webkit-cross-fade',
  'element',
  '-moz-element',
  'paint',
]);

/** Delims a value may hold: the slash of `font: 12px/1.5` and the signs and products of maths. */
const VALUE_DELIMS = new Set(['/', '+', '-', '*']);

/**
 * A URL that points into this file: "#" and a name.
 * @param {string} url  decoded
 */
const isLocalUrl = (url) => url.length > 1 && url.startsWith('#');

/**
 * What a value is, item by item: 'ok', 'external' (it would fetch something) or 'unsafe'
 * (something else not allowed). External wins, so a fetch is always reported as one.
 * Recursive over functions and brackets, which the parse has bounded.
 * @param {ComponentValue[]} values
 * @param {boolean} inFunction  brackets are allowed only inside functions (calc((1 + 2) * 3))
 * @returns {'ok' | Drop}
 */
function verdictOf(values, inFunction) {
  /** @type {'ok' | Drop} */
  let verdict = 'ok';
  for (const v of values) {
    const item = itemVerdict(v, inFunction);
    if (item === 'external') return item;
    if (item === 'unsafe') verdict = item;
  }
  return verdict;
}

/**
 * @param {ComponentValue} v
 * @param {boolean} inFunction
 * @returns {'ok' | Drop}
 */
function itemVerdict(v, inFunction) {
  if (isWhitespaceNode(v)) return 'ok';
  if (isFunctionNode(v)) {
    const name = v.getName().toLowerCase();
    if (name === 'url') {
      const args = trim(v.value);
      const t = tokenOf(args[0]);
      const local =
        args.length === 1 && t !== null && t[0] === TokenType.String && isLocalUrl(tokenText(t));
      return local ? 'ok' : 'external';
    }
    if (FETCHING.has(name)) return 'external';
    const inner = verdictOf(v.value, true);
    return FUNCTIONS.has(name) || inner === 'external' ? inner : 'unsafe';
  }
  if (isSimpleBlockNode(v)) {
    const inner = verdictOf(v.value, true);
    return inFunction && v.startToken[1] === '(' ? inner : inner === 'external' ? inner : 'unsafe';
  }
  const t = tokenOf(v);
  if (t === null) return 'unsafe';
  switch (t[0]) {
    case TokenType.Ident:
    case TokenType.String:
    case TokenType.Hash:
    case TokenType.Comma:
      return 'ok';
    case TokenType.Number:
    case TokenType.Percentage:
    case TokenType.Dimension:
      return Number.isFinite(/** @type {any} */ (t[4]).value) ? 'ok' : 'unsafe';
    case TokenType.URL:
      return isLocalUrl(tokenText(t)) ? 'ok' : 'external';
    case TokenType.BadURL:
      return 'external';
    case TokenType.Delim:
      return VALUE_DELIMS.has(tokenText(t)) ? 'ok' : 'unsafe';
    default:
      return 'unsafe';
  }
}

/**
 * One declaration through the allowlist: its value written out, why it was dropped, or null
 * when it is not kept and there is nothing to report (a property not in PROPERTIES, no value).
 * @param {string} name  lower case
 * @param {ComponentValue[]} value  trimmed, without !important
 * @returns {{ value: string } | { drop: Drop } | null}
 */
export function checkDeclaration(name, value) {
  if (!PROPERTIES.has(name) || value.length === 0) return null;
  const verdict = verdictOf(value, false);
  if (verdict !== 'ok') return { drop: verdict };
  if (HIDING.has(name)) {
    const judged = hidingValue(name, value);
    return judged === null ? { drop: 'unsafe' } : { value: judged };
  }
  return { value: serializeValues(value) };
}

/**
 * @param {Declaration[]} list
 * @param {[string, string][]} [declarations]  out: the kept ones, written out
 * @param {{ kind: Drop, property: string }[]} [dropped]  out: the dropped ones, and why
 */
function keepDeclarations(list, declarations = [], dropped = []) {
  for (const d of list) {
    const kept = checkDeclaration(d.name, d.value);
    if (kept === null) continue;
    if ('drop' in kept) dropped.push({ kind: kept.drop, property: d.name });
    else declarations.push([d.name, kept.value]);
  }
  return { declarations, dropped };
}

/** @param {[string, string][]} declarations */
export function serializeDeclarations(declarations) {
  return declarations.map(([n, v]) => `${n}:${v}`).join(';');
}

/**
 * A style attribute (or any declaration list), through the allowlist.
 * @param {string} text
 * @param {number} [maxDepth]
 * @returns {SanitizedDeclarations | TooDeep}
 */
export function sanitizeDeclarationList(text, maxDepth = LIMITS.maxCssDepth) {
  /** @type {[string, string][]} */
  const declarations = [];
  /** @type {{ kind: Drop, property: string }[]} */
  const dropped = [];
  let rules = 0;
  const tooDeep = parseDeclarationList(
    text,
    maxDepth,
    (d) => keepDeclarations([d], declarations, dropped),
    () => {
      rules += 1;
    },
  );
  return tooDeep ?? { declarations, dropped, rules };
}

/**
 * The value of a presentation attribute, or one value of an animation of a property, as the
 * declaration `name: text` would be kept; null when there is nothing to keep.
 * @param {string} name  a property (PROPERTIES)
 * @param {string} text
 * @param {number} [maxDepth]
 * @returns {{ value: string } | { drop: Drop } | null | TooDeep}
 */
export function sanitizeValue(name, text, maxDepth = LIMITS.maxCssDepth) {
  const parsed = parseValues(text, maxDepth);
  if ('tooDeep' in parsed) return parsed;
  return checkDeclaration(name, trim(parsed.values));
}

/**
 * Whether anything in these values would fetch, at any depth: to report a dropped rule as an
 * external reference too.
 * @param {ComponentValue[]} values
 * @returns {boolean}
 */
function fetches(values) {
  return values.some((v) => {
    if (isFunctionNode(v)) return itemVerdict(v, false) === 'external' || fetches(v.value);
    if (isSimpleBlockNode(v)) return fetches(v.value);
    return itemVerdict(v, false) === 'external';
  });
}

/**
 * A condition of @media or @supports: identifiers, numbers, comparisons and brackets of them.
 * @param {ComponentValue[]} values
 * @returns {boolean}
 */
function conditionAllowed(values) {
  return values.every((v) => {
    if (isWhitespaceNode(v)) return true;
    if (isSimpleBlockNode(v)) return v.startToken[1] === '(' && conditionAllowed(v.value);
    const t = tokenOf(v);
    if (t === null) return false; // a function
    switch (t[0]) {
      case TokenType.Ident:
      case TokenType.String:
      case TokenType.Hash:
      case TokenType.Colon:
      case TokenType.Comma:
        return true;
      case TokenType.Number:
      case TokenType.Percentage:
      case TokenType.Dimension:
        return Number.isFinite(/** @type {any} */ (t[4]).value);
      case TokenType.Delim:
        return ['<', '>', '=', '/'].includes(tokenText(t));
      default:
        return false;
    }
  });
}

/** @typedef {(name: string, value: string) => boolean} Keep */

/**
 * A <style> sheet through the allowlist: the CSS written out, its style rules (for the
 * loader's hiding checks), and what was dropped.
 * @param {string} text
 * @param {number} [maxDepth]
 * @param {Keep} [keep]  the caller's own verdict on each allowed declaration of a rule (the
 *   render budget leaves out filters and masks set by rules: render-style.js)
 * @returns {SanitizedSheet | TooDeep}
 */
export function sanitizeStyleSheet(text, maxDepth = LIMITS.maxCssDepth, keep = () => true) {
  /** @type {CssReport} */
  const report = { imports: 0, external: 0, unsafe: 0, rules: 0, effects: 0 };
  /** @type {StyleRule[]} */
  const rules = [];
  let css = '';
  const tooDeep = parseStyleSheet(text, maxDepth, (rule) => {
    css += ruleList([rule], report, rules, keep);
  });
  return tooDeep ?? { css, rules, report };
}

/**
 * @param {Rule} rule
 * @param {CssReport} report
 */
function dropRule(rule, report) {
  report.rules += 1;
  if (fetches(rule.prelude) || (rule.block !== null && fetches(rule.block.value))) {
    report.external += 1;
  }
}

/**
 * Rules at the top of a sheet or inside @media and @supports, written out. Recursive over
 * those blocks, which the parse has bounded.
 * @param {Rule[]} list
 * @param {CssReport} report
 * @param {StyleRule[]} styleRules  out: every style rule kept
 * @param {Keep} keep
 * @returns {string}
 */
function ruleList(list, report, styleRules, keep) {
  let out = '';
  for (const rule of list) {
    if (rule.kind === 'qualified') {
      out += styleRule(rule, report, styleRules, keep);
      continue;
    }
    const prelude = trim(rule.prelude);
    if (rule.name === 'import') report.imports += 1;
    else if (rule.name === 'charset')
      continue; // meaningless in a sheet inside an XML file
    else if ((rule.name === 'media' || rule.name === 'supports') && rule.block) {
      if (!conditionAllowed(prelude)) {
        dropRule(rule, report);
        continue;
      }
      // Declarations straight inside a group rule at the top belong to no rule: ignored.
      const inner = ruleList(blockContents(rule.block.value).rules, report, styleRules, keep);
      const condition = prelude.length > 0 ? ` ${serializeValues(prelude)}` : '';
      if (inner) out += `@${rule.name}${condition}{${inner}}`;
    } else if ((rule.name === 'keyframes' || rule.name === '-webkit-keyframes') && rule.block) {
      out += keyframes(rule.name, prelude, rule.block.value, report, keep);
    } else dropRule(rule, report);
  }
  return out;
}

/**
 * @param {import('./css-syntax.js').QualifiedRule} rule
 * @param {CssReport} report
 * @param {StyleRule[]} styleRules
 * @param {Keep} keep
 */
function styleRule(rule, report, styleRules, keep) {
  const body = blockContents(rule.block.value);
  // An empty rule changes nothing whatever its selector: left out unread.
  if (body.declarations.length === 0 && body.rules.length === 0) return '';
  const selectors = readSelectorList(trim(rule.prelude));
  if (selectors === null) {
    dropRule(rule, report);
    return '';
  }
  for (const nested of body.rules) dropRule(nested, report);
  const { declarations: allowed, dropped } = keepDeclarations(body.declarations);
  for (const d of dropped) report[d.kind] += 1;
  const declarations = keptBy(allowed, keep, report);
  if (declarations.length === 0) return '';
  styleRules.push({ selector: selectors.text, compounds: selectors.compounds, declarations });
  return `${selectors.text}{${serializeDeclarations(declarations)}}`;
}

/**
 * @param {string} name  keyframes or -webkit-keyframes
 * @param {ComponentValue[]} prelude
 * @param {ComponentValue[]} block
 * @param {CssReport} report
 * @param {Keep} keep
 */
function keyframes(name, prelude, block, report, keep) {
  const t = tokenOf(prelude[0]);
  const named =
    prelude.length === 1 &&
    t !== null &&
    (t[0] === TokenType.String ||
      (t[0] === TokenType.Ident &&
        !['none', 'inherit', 'initial', 'unset', 'default'].includes(tokenText(t).toLowerCase())));
  const contents = blockContents(block);
  if (!named) {
    report.rules += 1 + contents.rules.length;
    return '';
  }
  let frames = '';
  for (const frame of contents.rules) {
    const selector = frame.kind === 'qualified' ? readKeyframeSelector(trim(frame.prelude)) : null;
    if (selector === null || frame.block === null) {
      dropRule(frame, report);
      continue;
    }
    const { declarations: allowed, dropped } = keepDeclarations(
      blockContents(frame.block.value).declarations,
    );
    for (const d of dropped) report[d.kind] += 1;
    const declarations = keptBy(allowed, keep, report);
    if (declarations.length > 0) frames += `${selector}{${serializeDeclarations(declarations)}}`;
  }
  return frames ? `@${name} ${serializeValues(prelude)}{${frames}}` : '';
}

/**
 * The declarations `keep` keeps, the others counted as report.effects.
 * @param {[string, string][]} declarations
 * @param {Keep} keep
 * @param {CssReport} report
 */
function keptBy(declarations, keep, report) {
  const kept = declarations.filter(([name, value]) => keep(name, value));
  report.effects += declarations.length - kept.length;
  return kept;
}

/** A character or word without which a plain attribute value cannot be unsafe or fetch. */
const MAY_BE_UNSAFE = /[\\<>():@]|binding/i;
/** Never legitimate in an attribute value of artwork, and historically script vectors. */
const UNSAFE =
  /[\\<>]|expression\s*\(|javascript\s*:|vbscript\s*:|-moz-binding|behavior\s*:|@import/i;

/**
 * Whether the value of an attribute that is not a CSS property (points, values of a geometry
 * animation, ...) is safe to keep as it is: 'ok', 'external' or 'unsafe'. Browsers do not read
 * these as CSS, but their tokens are read as CSS would, in one pass, so that nothing that could
 * fetch as CSS is kept either: a url() outside the file or a fetching function is 'external'.
 * Escapes, angle brackets and script-like words are 'unsafe' outright.
 * @param {string} value
 * @returns {'ok' | Drop}
 */
export function checkValue(value) {
  // Most values (numbers, names) hold none of the characters the tests below need.
  if (!MAY_BE_UNSAFE.test(value)) return 'ok';
  if (UNSAFE.test(value)) return 'unsafe';
  const reader = tokenizer({ css: value });
  /** After url( as a function: 0 nothing yet, 1 the local string, then it must close. */
  let inUrl = -1;
  while (!reader.endOfFile()) {
    const t = reader.nextToken();
    const type = t[0];
    if (type === TokenType.Whitespace || type === TokenType.Comment) continue;
    if (inUrl >= 0) {
      if (inUrl === 0 && type === TokenType.String && isLocalUrl(tokenText(t))) inUrl = 1;
      else if (inUrl === 1 && type === TokenType.CloseParen) inUrl = -1;
      else return 'external';
      continue;
    }
    if (type === TokenType.URL && !isLocalUrl(tokenText(t))) return 'external';
    if (type === TokenType.BadURL) return 'external';
    if (type === TokenType.Function) {
      const name = tokenText(t).toLowerCase();
      if (name === 'url') inUrl = 0;
      else if (FETCHING.has(name)) return 'external';
    }
  }
  return inUrl >= 0 ? 'external' : 'ok';
}
