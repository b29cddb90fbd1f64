/**
 * The sanitizer's CSS against the browser's own reading of it. For a few hundred generated
 * holes (tests/fixtures/levels/css-sheets.js: every spelling of url() and the fetching
 * functions, @import, bad strings, escapes, comments in odd places, nesting, hiding rules aimed
 * at the gameplay objects), the sanitized SVG is opened in Chromium as a document of its own,
 * with no CSP, so that anything it referred to would really be requested. Then:
 *   - no request other than the document itself was attempted (every request is intercepted:
 *     nothing leaves the machine);
 *   - Chromium's CSSOM (document.styleSheets, every rule's cssRules recursively, nested rules
 *     included, every declaration's value, every element's inline style) holds nothing that
 *     fetches, no @import, @font-face or other rule the sanitizer does not keep, and no rule
 *     nested in a style rule;
 *   - the computed style of every element refers to nothing outside the document;
 *   - for every hole the loader accepts, no gameplay object is hidden: neither its computed
 *     style nor its layers' (at several moments of its animations), nor any CSSOM rule that
 *     hides and matches it or a layer (@media and @supports counted as applying).
 * A hole the loader refuses (OBJECT_HIDDEN, LAYER_HIDDEN, STYLE_RULE_UNCHECKED) is refused
 * players; it still must not fetch anything.
 */
import { loadLevel, sanitizeSvg } from '../../shared/level/index.js';
import { parseXml } from '../../shared/level/xml-xmldom.js';
import { GAMEPLAY_IDS, cssCases, cssHole } from '../fixtures/levels/css-sheets.js';
import { test, expect } from './fixtures.js';

/** A made-up origin: every request to it, and to anywhere else, is answered by the route. */
const ORIGIN = 'http://flagstick.test';
const HIDING_REFUSALS = new Set(['OBJECT_HIDDEN', 'LAYER_HIDDEN', 'STYLE_RULE_UNCHECKED']);

/**
 * In the page (an SVG document): what in its CSSOM and computed styles fetches, what rules it
 * holds that the sanitizer does not keep, and what hides a gameplay object.
 * @param {{ ids: string[] }} args
 */
function inspect({ ids }) {
  const docUrl = location.href.split('#')[0];
  const found = {
    root: `${document.documentElement.namespaceURI} ${document.documentElement.localName}`,
    sheets: document.styleSheets.length,
    styleRules: 0,
    fetching: [],
    rules: [],
    nested: [],
    hidden: [],
    hidingRules: [],
  };
  const FETCHING_FUNCTION =
    /(?:^|[^-\w])(?:-webkit-)?(?:image-set|image|cross-fade|element|paint|src)\(/i;
  const URL_IN = /url\(\s*(?:"((?:[^"\\]|\\.)*)"|'((?:[^'\\]|\\.)*)'|([^)\s]*))\s*\)/gi;
  const fetches = (text) =>
    FETCHING_FUNCTION.test(text) ||
    [...text.matchAll(URL_IN)].some(([, a, b, c]) => {
      const url = a ?? b ?? c ?? '';
      return !(url.startsWith('#') || url.startsWith(`${docUrl}#`));
    });
  const hides = (style) =>
    style.getPropertyValue('display').trim() === 'none' ||
    ['hidden', 'collapse'].includes(style.getPropertyValue('visibility').trim()) ||
    (style.getPropertyValue('opacity').trim() !== '' &&
      Number(style.getPropertyValue('opacity')) <= 0);
  const KEPT = new Set([
    'CSSStyleRule',
    'CSSMediaRule',
    'CSSSupportsRule',
    'CSSKeyframesRule',
    'CSSKeyframeRule',
  ]);
  const gameplay = ids.map((id) => document.getElementById(id)).filter(Boolean);
  const withAncestors = [];
  for (const el of gameplay) for (let e = el; e; e = e.parentElement) withAncestors.push(e);

  const declarations = (style, where) => {
    for (let i = 0; i < style.length; i += 1) {
      const name = style.item(i);
      const value = style.getPropertyValue(name);
      if (fetches(value)) found.fetching.push(`${where}: ${name}: ${value}`);
    }
  };
  const visit = (rules, where) => {
    for (const rule of rules) {
      const kind = rule.constructor.name;
      if (!KEPT.has(kind)) found.rules.push(`${where}: ${kind}: ${rule.cssText.slice(0, 80)}`);
      if (rule.style)
        declarations(rule.style, `${where} ${rule.selectorText ?? rule.keyText ?? ''}`);
      if (kind === 'CSSStyleRule') {
        found.styleRules += 1;
        if (rule.cssRules && rule.cssRules.length > 0) found.nested.push(rule.cssText.slice(0, 80));
        if (hides(rule.style)) {
          for (const e of withAncestors) {
            if (e.matches(rule.selectorText))
              found.hidingRules.push(`${rule.cssText} hides #${e.id || e.localName}`);
          }
        }
      }
      if (rule.cssRules) visit(rule.cssRules, `${where} > ${kind}`);
    }
  };
  for (const sheet of document.styleSheets) visit(sheet.cssRules, 'sheet');

  const COMPUTED = [
    'background-image',
    'mask-image',
    'border-image-source',
    'list-style-image',
    'content',
    'cursor',
    'fill',
    'stroke',
    'filter',
    'clip-path',
    'mask',
    'marker-start',
    'marker-mid',
    'marker-end',
    'shape-outside',
  ];
  for (const el of document.querySelectorAll('*')) {
    if (el.style) declarations(el.style, `style of #${el.id || el.localName}`);
    const cs = getComputedStyle(el);
    for (const name of COMPUTED) {
      const value = cs.getPropertyValue(name);
      if (fetches(value))
        found.fetching.push(`computed ${name} of #${el.id || el.localName}: ${value}`);
    }
  }

  const svg = document.documentElement;
  const moments = [0, 0.25, 0.5, 0.75, 0.99, 2];
  svg.pauseAnimations?.();
  for (const t of moments) {
    svg.setCurrentTime?.(t);
    for (const e of withAncestors) {
      if (hides(getComputedStyle(e))) found.hidden.push(`#${e.id || e.localName} at ${t} s`);
    }
  }
  return found;
}

test('the browser finds nothing that fetches, and no hidden gameplay object, in any sanitized hole', async ({
  page,
}) => {
  test.setTimeout(240_000);
  const cases = cssCases({ seed: 20260101, count: 220 });
  expect(loadLevel(cssHole(), { parseXml }).ok).toBe(true); // the hole itself is valid

  /** @type {Map<string, string>} */
  const documents = new Map();
  /** Every request the pages attempted that is not one of the documents. */
  const strays = [];
  await page.route('**/*', (route) => {
    const url = route.request().url();
    const body = documents.get(url);
    if (body !== undefined) return route.fulfill({ contentType: 'image/svg+xml', body });
    strays.push(url);
    return route.abort();
  });

  let accepted = 0;
  let refused = 0;
  let styleRules = 0;
  const problems = [];
  for (const [k, c] of cases.entries()) {
    const level = loadLevel(c.text, { parseXml });
    let svg;
    try {
      svg = sanitizeSvg(c.text, { parseXml });
    } catch (err) {
      problems.push({ case: c.name, threw: err.code ?? String(err) });
      continue;
    }
    const url = `${ORIGIN}/case/${k}.svg`;
    documents.set(url, svg);
    const before = strays.length;
    await page.goto(url, { waitUntil: 'load' });
    const found = await page.evaluate(inspect, { ids: [...GAMEPLAY_IDS] });
    const requested = strays.slice(before);
    const codes = level.errors.map((e) => e.code);
    if (level.ok) accepted += 1;
    else if (codes.every((code) => HIDING_REFUSALS.has(code))) refused += 1;
    else problems.push({ case: c.name, unexpectedErrors: codes });
    // The document is the SVG (not a parser error page), its sheet is there when it has one.
    expect([c.name, found.root]).toEqual([c.name, 'http://www.w3.org/2000/svg svg']);
    expect([c.name, found.sheets]).toEqual([c.name, svg.includes('<style') ? 1 : 0]);
    styleRules += found.styleRules;
    const bad = {
      requested,
      fetching: found.fetching,
      rules: found.rules,
      nested: found.nested,
      // A refused hole may well hide a wall: that is why it is refused.
      hidden: level.ok ? found.hidden : [],
      hidingRules: level.ok ? found.hidingRules : [],
    };
    if (Object.values(bad).some((list) => list.length > 0))
      problems.push({ case: c.name, ...bad, svg });
  }
  expect(problems).toEqual([]);
  // Both answers are exercised: holes the loader lets through, and hiding it refuses.
  expect(accepted).toBeGreaterThan(100);
  expect(refused).toBeGreaterThan(50);
  // And the browser did read the sheets the sanitizer kept.
  expect(styleRules).toBeGreaterThan(200);
});

test('a bare document that fetches is caught by the same inspection (the check can fail)', async ({
  page,
}) => {
  const strays = [];
  const body =
    '<svg xmlns="http://www.w3.org/2000/svg"><style>@import url(https://evil.example/a.css); rect { fill: url(https://evil.example/p.svg#g); display: none } @font-face { font-family: f; src: url(https://evil.example/f.woff) } text { font-family: f } g { &amp; rect { fill: red } }</style><g id="layer-walls"><rect id="border" width="5" height="5" style="mask-image: image-set(\'https://evil.example/m.png\' 1x)"/></g><text>x</text></svg>';
  await page.route('**/*', (route) => {
    if (route.request().url() === `${ORIGIN}/bare.svg`) {
      return route.fulfill({ contentType: 'image/svg+xml', body });
    }
    strays.push(route.request().url());
    return route.abort();
  });
  await page.goto(`${ORIGIN}/bare.svg`, { waitUntil: 'load' });
  const found = await page.evaluate(inspect, { ids: [...GAMEPLAY_IDS] });
  expect(found.root).toBe('http://www.w3.org/2000/svg svg');
  expect(found.fetching.length).toBeGreaterThan(0);
  expect(found.rules.join('\n')).toMatch(/CSSImportRule[\s\S]*CSSFontFaceRule/);
  expect(found.nested).toHaveLength(1);
  expect(found.hidden).toContain('#border at 0 s');
  expect(found.hidingRules.join('\n')).toMatch(/hides #border/);
  await expect.poll(() => strays.some((url) => url.startsWith('https://evil.example/'))).toBe(true);
  // Sanitized, the same document holds none of it.
  const safe = sanitizeSvg(body, { parseXml });
  expect(safe).not.toMatch(/evil|@import|font-face|image-set/);
});
