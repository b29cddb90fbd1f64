/**
 * CSS for the display sanitizer: which properties and values may pass, and an
 * allowlist rebuild of <style> sheets (style rules, media and supports
 * blocks, keyframes). Every other at-rule, imports first, is dropped.
 */
import { parseDeclarations } from './declarations.js';

/**
 * Properties that may be set on SVG content (the SVG 2 presentation
 * attributes, plus a few CSS properties browsers apply to SVG). No transform:
 * CSS transforms would move the artwork away from the geometry the loader
 * computed from transform attributes.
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

/** A url() that points inside the document: url(#id), url('#id'), url("#id"). */
const LOCAL_URL = /^url\(\s*(["']?)#[^\s()"'\\<>]+\1\s*\)$/i;
const ANY_URL = /url\(\s*(?:"[^"]*"|'[^']*'|[^)]*)\s*\)/gi;
/** Functions that fetch or embed something other than a local reference. */
const FETCHING = /\b(?:image-set|-webkit-image-set|image|cross-fade|element|src|paint)\s*\(/i;
/** Never legitimate in SVG artwork and historically script vectors. */
const UNSAFE =
  /[\\<>]|expression\s*\(|javascript\s*:|vbscript\s*:|-moz-binding|behavior\s*:|@import/i;
/** A character or word that UNSAFE, FETCHING or a url() needs: without one, a value is ok. */
const MAY_BE_UNSAFE = /[\\<>():@]|binding/i;

/**
 * Whether a CSS or presentation value is safe: 'ok', 'external' (it would
 * fetch something: a non-local url() and the like) or 'unsafe'.
 * @param {string} value
 * @returns {'ok' | 'external' | 'unsafe'}
 */
export function checkValue(value) {
  // Most values (numbers, colours, names) hold none of the characters every unsafe or
  // fetching pattern below needs; they are decided by this one test.
  if (!MAY_BE_UNSAFE.test(value)) return 'ok';
  if (UNSAFE.test(value)) return 'unsafe';
  if (FETCHING.test(value)) return 'external';
  for (const m of value.matchAll(ANY_URL)) if (!LOCAL_URL.test(m[0])) return 'external';
  // An unterminated url( would swallow what follows.
  const opened = (value.match(/url\(/gi) ?? []).length;
  if (opened !== (value.match(ANY_URL) ?? []).length) return 'external';
  return 'ok';
}

/**
 * The allowed declarations of a declaration list, rebuilt.
 * @param {string} text
 * @param {(kind: 'external' | 'unsafe', property: string) => void} onDrop
 * @returns {[string, string][]}
 */
export function safeDeclarations(text, onDrop) {
  /** @type {[string, string][]} */
  const out = [];
  for (const [name, value] of parseDeclarations(text)) {
    if (!PROPERTIES.has(name) || value === '') continue;
    const verdict = checkValue(value);
    if (verdict === 'ok') out.push([name, value]);
    else onDrop(verdict, name);
  }
  return out;
}

/** @param {[string, string][]} declarations */
export function serializeDeclarations(declarations) {
  return declarations.map(([n, v]) => `${n}:${v}`).join(';');
}

/** Selectors: type, class, id, attribute, pseudo-class and combinator syntax only. */
const SAFE_SELECTOR = /^[\w\s.#,>+~*:()[\]="'|^$%-]+$/;
/** Keyframe selectors: from, to, percentages. */
const KEYFRAME_SELECTOR =
  /^\s*(?:from|to|\d+(?:\.\d+)?%)(?:\s*,\s*(?:from|to|\d+(?:\.\d+)?%))*\s*$/i;
/** Preludes of media and supports rules, and keyframes names. */
const SAFE_PRELUDE = /^[\w\s.,:()%-]*$/;

const SPACE = /\s*/y;
const AT_NAME = /@([\w-]*)/y;
const BRACE_OR_SEMI = /[{;]/g;

/**
 * @param {string} text
 * @param {number} from  index just after a "{"
 * @returns {number}  index of the matching "}", or text.length
 */
export function blockEnd(text, from) {
  let depth = 1;
  /** @type {string | null} */
  let q = null;
  for (let i = from; i < text.length; i += 1) {
    const c = text.charAt(i);
    if (q) {
      if (c === q) q = null;
    } else if (c === '"' || c === "'") q = c;
    else if (c === '{') depth += 1;
    else if (c === '}') {
      depth -= 1;
      if (depth === 0) return i;
    }
  }
  return text.length;
}

/**
 * @typedef {{ imports: number, external: number, unsafe: number }} CssReport
 */

/**
 * Rebuilds a style sheet from its allowed parts.
 * @param {string} source
 * @returns {{ css: string, report: CssReport }}
 */
export function sanitizeStyleSheet(source) {
  /** @type {CssReport} */
  const report = { imports: 0, external: 0, unsafe: 0 };
  const text = source.replace(/\/\*[\s\S]*?(?:\*\/|$)/g, ' ');
  if (/\\/.test(text)) {
    // CSS escapes can spell anything ("@\69mport"); a sheet using them is dropped whole.
    report.unsafe += 1;
    return { css: '', report };
  }
  const onDrop = (/** @type {'external' | 'unsafe'} */ kind) => {
    report[kind] += 1;
  };

  /**
   * @param {string} body
   * @param {'rules' | 'keyframes'} mode
   */
  const rules = (body, mode) => {
    let out = '';
    let i = 0;
    while (i < body.length) {
      SPACE.lastIndex = i;
      SPACE.exec(body);
      i = SPACE.lastIndex;
      if (i >= body.length) break;
      if (body.charAt(i) === '@') {
        AT_NAME.lastIndex = i;
        const name = (AT_NAME.exec(body)?.[1] ?? '').toLowerCase();
        if (name === 'import') report.imports += 1;
        BRACE_OR_SEMI.lastIndex = i;
        const stop = BRACE_OR_SEMI.exec(body);
        if (!stop) break;
        if (stop[0] === ';') {
          // A statement at-rule (@import, @charset, @namespace): dropped.
          i = stop.index + 1;
          continue;
        }
        const brace = stop.index;
        const end = blockEnd(body, brace + 1);
        const prelude = body.slice(i + 1 + name.length, brace).trim();
        const inner = body.slice(brace + 1, end);
        if (
          (name === 'media' || name === 'supports') &&
          SAFE_PRELUDE.test(prelude) &&
          mode === 'rules'
        ) {
          const kept = rules(inner, 'rules');
          if (kept) out += `@${name} ${prelude}{${kept}}`;
        } else if (/^(?:-webkit-)?keyframes$/.test(name) && /^[\w-]+$/.test(prelude)) {
          const kept = rules(inner, 'keyframes');
          if (kept) out += `@${name} ${prelude}{${kept}}`;
        }
        i = end + 1;
        continue;
      }
      const brace = body.indexOf('{', i);
      if (brace === -1) break;
      const end = blockEnd(body, brace + 1);
      const selector = body.slice(i, brace).trim().replace(/\s+/g, ' ');
      const selectorOk =
        mode === 'keyframes'
          ? KEYFRAME_SELECTOR.test(selector)
          : SAFE_SELECTOR.test(selector) && !/url\(/i.test(selector);
      if (selectorOk) {
        const declarations = safeDeclarations(body.slice(brace + 1, end), onDrop);
        if (declarations.length > 0) out += `${selector}{${serializeDeclarations(declarations)}}`;
      } else report.unsafe += 1;
      i = end + 1;
    }
    return out;
  };
  return { css: rules(text, 'rules'), report };
}
