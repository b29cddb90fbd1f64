/**
 * The CSS reading of the sanitizer: the parse (css-syntax.js), what the allowlist keeps
 * (css.js, css-selector.js, hiding.js) and the writing from the parse (css-serialize.js).
 * The browser's own reading of the output is the e2e test tests/e2e/css-cssom.spec.js.
 */
import { tokenize } from '@csstools/css-tokenizer';
import {
  checkDeclaration,
  sanitizeDeclarationList,
  sanitizeStyleSheet,
  sanitizeValue,
} from '../../../shared/level/css.js';
import { readSelectorList } from '../../../shared/level/css-selector.js';
import { serializeValues } from '../../../shared/level/css-serialize.js';
import { parseValues, trim } from '../../../shared/level/css-syntax.js';
import { LIMITS } from '../../../shared/level/limits.js';

const values = (text) => {
  const parsed = parseValues(text, LIMITS.maxCssDepth);
  if ('tooDeep' in parsed) throw new Error(`too deep at ${parsed.tooDeep}`);
  return trim(parsed.values);
};
/** The tokens of CSS text, as [type, decoded value] without comments. */
const tokens = (css) =>
  tokenize({ css })
    .filter((t) => t[0] !== 'comment')
    .map((t) => [t[0], t[4]?.value ?? null, t[4]?.unit ?? null]);

describe('the parse refuses CSS nested deeper than the limit before the parser recurses', () => {
  test.each([
    ['blocks', (n) => `${'@media all{'.repeat(n)}${'}'.repeat(n)}`],
    ['functions', (n) => `${'calc('.repeat(n)}1${')'.repeat(n)}`],
    ['brackets', (n) => `${'['.repeat(n)}${']'.repeat(n)}`],
    ['unclosed', (n) => '('.repeat(n)],
  ])('%s: the limit deep is read, one more is refused with where', (_kind, make) => {
    expect('values' in parseValues(make(LIMITS.maxCssDepth), LIMITS.maxCssDepth)).toBe(true);
    const text = make(LIMITS.maxCssDepth + 1);
    const refused = parseValues(text, LIMITS.maxCssDepth);
    expect(refused).toEqual({ tooDeep: expect.any(Number) });
    expect(refused.tooDeep).toBeGreaterThan(0);
    expect(refused.tooDeep).toBeLessThan(text.length);
    // 100,000 deep costs no more than reading to the limit.
    expect(parseValues(make(100000), LIMITS.maxCssDepth)).toEqual({ tooDeep: refused.tooDeep });
  });

  test('a closer of the wrong kind closes nothing, as the parser reads it', () => {
    // "(]" nests: the "]" is an ordinary token inside the parenthesis.
    expect(parseValues('(]'.repeat(LIMITS.maxCssDepth + 1), LIMITS.maxCssDepth)).toHaveProperty(
      'tooDeep',
    );
    expect(parseValues('()'.repeat(100000), LIMITS.maxCssDepth)).toHaveProperty('values');
  });
});

describe('written out from the parse, CSS reads back as the same tokens', () => {
  test.each([
    ['a/**/b', 'a/**/b'], // two identifiers stay two
    ['1/**/e3', '1/**/e3'],
    ['a /**/ b', 'a b'],
    ['#a/**/.b', '#a.b'],
    ['1\\65 3', '1\\65 3'], // the number 1 with the unit "e3", not 1000
    ['1e3px', '1000px'],
    ['-.5E+1%', '-5%'],
    ['+0', '+0'],
    ['2n+1', '2n+1'],
    ['a+1', 'a+1'],
    ['a-1', 'a-1'],
    ['a/**/-1', 'a/**/-1'],
    ['n\\6f ne', 'none'],
    ['\\31 a', '\\31 a'],
    ['-\\31 a', '-\\31 a'],
    ['a\\:b', 'a\\:b'],
    ["'it''s'", "'it''s'"],
    ['"say \\"hi\\""', '\'say "hi"\''],
    ['"don\'t"', "'don\\'t'"],
    ['"a\\\nb"', "'ab'"], // an escaped newline in a string is nothing
    ['url(#a)', 'url(#a)'],
    ["url( '#a b' )", "url('#a b')"],
    ['URL("#a")', 'url(#a)'],
    ['u\\72l(#a)', 'url(#a)'],
    ['calc(1px - -2px)', 'calc(1px - -2px)'],
    ['rgb(0 0 0 / 50%)', 'rgb(0 0 0 / 50%)'],
  ])('%s is written %s', (input, output) => {
    const written = serializeValues(values(input));
    expect(written).toBe(output);
    expect(tokens(written)).toEqual(tokens(serializeValues(values(written))));
    // The same tokens as the input, decoded, but for whitespace (and url("#a"), the
    // function, which is written as the url token url(#a): the same to CSS).
    const meaningful = (t) => t.filter(([type]) => type !== 'whitespace-token');
    if (!/^URL\(/.test(input))
      expect(meaningful(tokens(written))).toEqual(meaningful(tokens(input)));
  });
});

describe('declarations: what is kept, and how it is written', () => {
  test.each([
    ['fill', 'red', 'red'],
    ['fill', 'URL(#g1) #FFF', 'url(#g1) #FFF'],
    ['stroke', "url('#p') none", 'url(#p) none'],
    [
      'font',
      'italic 12px/1.5 "DejaVu Sans", sans-serif',
      "italic 12px/1.5 'DejaVu Sans', sans-serif",
    ],
    ['stroke-width', 'calc(2px * (1 + 1))', 'calc(2px * (1 + 1))'],
    ['fill', 'color-mix(in srgb, red 50%, blue)', 'color-mix(in srgb, red 50%, blue)'],
    ['opacity', '50%', '50%'],
    ['opacity', '.0', '0'],
    ['display', 'NONE', 'none'],
    ['display', 'n\\6f ne', 'none'],
    ['visibility', 'collapse', 'collapse'],
    ['display', 'inherit', 'inherit'],
    ['font-family', '"a', "'a'"], // a string ended by the end of the value is still a string
  ])('%s: %s is kept as %s', (name, value, written) => {
    expect(checkDeclaration(name, values(value))).toEqual({ value: written });
  });

  test.each([
    ['fill', 'url(https://evil.example/p.svg#g)', 'external'],
    ['fill', 'url(//evil.example/p.svg#g)', 'external'],
    ['fill', 'url(p.svg#g)', 'external'],
    ['fill', 'url()', 'external'],
    ['fill', 'url(#)', 'external'],
    ['fill', 'url(#a) url(x.svg)', 'external'],
    ['fill', 'u\\72l(https://evil.example/)', 'external'],
    ['fill', '\\75 rl(https://evil.example/)', 'external'],
    ['fill', 'url(\\68 ttps://evil.example/)', 'external'],
    ['fill', 'url("https://evil.example/")', 'external'],
    ['fill', 'url(a"b)', 'external'], // a bad url
    ['fill', 'image-set("https://evil.example/a.png" 1x)', 'external'],
    ['fill', '-webkit-image-set(url(https://evil.example/a.png) 1x)', 'external'],
    ['fill', 'image("https://evil.example/a.png")', 'external'],
    ['fill', 'cross-fade(url(a.png), url(b.png))', 'external'],
    ['fill', 'src("https://evil.example/a.png")', 'external'],
    ['fill', 'element(#a)', 'external'],
    ['fill', 'paint(worklet)', 'external'],
    ['fill', 'var(--x, url(https://evil.example/))', 'external'],
    ['cursor', 'url(https://evil.example/c.cur), auto', 'external'],
    ['fill', 'var(--x)', 'unsafe'],
    ['fill', 'attr(data-x)', 'unsafe'],
    ['fill', 'env(safe-area-inset-top)', 'unsafe'],
    ['fill', 'expression(alert(1))', 'unsafe'],
    ['fill', 'red !ie', 'unsafe'],
    ['fill', '"a\nb"', 'unsafe'], // a bad string
    ['fill', '{ red }', 'unsafe'],
    ['fill', '[red]', 'unsafe'],
    ['fill', 'red; stroke: blue', 'unsafe'],
    ['fill', '<!-- red', 'unsafe'],
    ['fill', '@import', 'unsafe'],
    ['stroke-width', '1e999px', 'unsafe'], // Infinity would be written as an identifier
    ['opacity', 'calc(0)', 'unsafe'],
    ['opacity', '0px', 'unsafe'],
    ['display', 'var(--x, none)', 'unsafe'],
    ['display', 'none none', 'unsafe'],
    ['display', 'nonsense', 'unsafe'],
    ['visibility', '"hidden"', 'unsafe'],
  ])('%s: %s is dropped as %s', (name, value, kind) => {
    expect(checkDeclaration(name, values(value))).toEqual({ drop: kind });
  });

  test.each([
    ['background-image', 'url(https://evil.example/a.png)'],
    ['mask-image', 'url(https://evil.example/a.png)'],
    ['border-image-source', 'url(https://evil.example/a.png)'],
    ['list-style-image', 'url(https://evil.example/a.png)'],
    ['content', 'url(https://evil.example/a.png)'],
    ['background', 'url(https://evil.example/a.png)'],
    ['transform', 'scale(2)'],
    ['--x', 'url(https://evil.example/a.png)'],
    ['-inkscape-font-specification', "'Sans Bold'"],
    ['fill', ''],
  ])('%s is not a property the artwork may set: dropped without a report', (name, value) => {
    expect(checkDeclaration(name, values(value))).toBeNull();
  });

  test('a style attribute: !important dropped, nested rules counted, bad ones reported', () => {
    expect(
      sanitizeDeclarationList(
        'fill: red !important; a { fill: blue } stroke: url(https://evil.example/); opacity: calc(0); -x: 1',
      ),
    ).toEqual({
      declarations: [['fill', 'red']],
      dropped: [
        { kind: 'external', property: 'stroke' },
        { kind: 'unsafe', property: 'opacity' },
      ],
      rules: 1,
    });
  });

  test('a presentation attribute is one value: nothing after it', () => {
    expect(sanitizeValue('fill', ' #fff ')).toEqual({ value: '#fff' });
    expect(sanitizeValue('fill', 'red; stroke: blue')).toEqual({ drop: 'unsafe' });
    expect(sanitizeValue('fill', '')).toBeNull();
    expect(sanitizeValue('fill', `${'('.repeat(40)}`)).toEqual({ tooDeep: 32 });
  });
});

describe('selectors: what a rule may select with', () => {
  test.each([
    ['rect', 'rect', [{ type: 'rect', ids: [], classes: [] }]],
    ['*', '*', [{ type: null, ids: [], classes: [] }]],
    [
      '#a.b.c, line',
      '#a.b.c, line',
      [
        { type: null, ids: ['a'], classes: ['b', 'c'] },
        { type: 'line', ids: [], classes: [] },
      ],
    ],
    ['#gh\\6f st', '#ghost', [{ type: null, ids: ['ghost'], classes: [] }]],
    ['g > path + rect ~ circle', 'g > path + rect ~ circle', [null]],
    ['g path', 'g path', [null]],
    ['g>path', 'g>path', [null]],
    ['a[href]', 'a[href]', [null]],
    ['a[x~="y" i]', "a[x~='y' i]", [null]],
    ['a:hover, :root', 'a:hover, :root', [null, null]],
    ['g:not(.x, #y) :is(a) :where(b)', 'g:not(.x, #y) :is(a) :where(b)', [null]],
    [':nth-child(2n+1)', ':nth-child(2n+1)', [null]],
    [':lang(en, "fr")', ":lang(en, 'fr')", [null]],
  ])('%s is kept as %s', (input, text, compounds) => {
    expect(readSelectorList(values(input))).toEqual({ text, compounds });
  });

  test.each([
    ['', 'empty'],
    ['a,', 'an empty selector in the list'],
    ['a >', 'a combinator with nothing after it'],
    ['a/**/b', 'two names run together'],
    ['a::before', 'a pseudo-element'],
    [':has(a)', ':has()'],
    [':unknown', 'a pseudo-class not allowed'],
    [':nth-child(2n of .a)', 'An+B of a selector'],
    ['svg|rect', 'a namespace'],
    ['&', 'the nesting selector'],
    ['& rect', 'the nesting selector'],
    ['#1a', 'a hash that is no id'],
    ['a[href=url(x)]', 'a url in an attribute selector'],
    ['a[x=y z]', 'two values'],
    ['url(x)', 'a url'],
    ['@media', 'an at-keyword'],
    ['a"b"', 'a string'],
    ['a!', 'a delim'],
  ])('%s is refused (%s)', (input) => {
    expect(readSelectorList(values(input))).toBeNull();
  });
});

describe('style sheets', () => {
  test('rules nested in rules are dropped; @media and @supports nest and are kept', () => {
    const sheet = sanitizeStyleSheet(
      'g { fill: red; rect { fill: blue } & circle { opacity: 0 } @media print { stroke: red } } @media screen { @supports (display: grid) { .a { fill: green } } }',
    );
    expect(sheet.css).toBe('g{fill:red}@media screen{@supports (display: grid){.a{fill:green}}}');
    expect(sheet.rules.map((r) => r.selector)).toEqual(['g', '.a']);
    expect(sheet.report).toEqual({ imports: 0, external: 0, unsafe: 0, rules: 3, effects: 0 });
  });

  test('every spelling of @import is one, and dropped; other at-rules are dropped as rules', () => {
    for (const css of [
      '@import "x.css";',
      '@IMPORT url(x.css);',
      '@\\69mport "x.css";',
      '@import url(x.css) screen;',
      '@import "x.css"', // no semicolon: up to the end
    ]) {
      expect([css, sanitizeStyleSheet(css)]).toEqual([
        css,
        {
          css: '',
          rules: [],
          report: { imports: 1, external: 0, unsafe: 0, rules: 0, effects: 0 },
        },
      ]);
    }
    const other = sanitizeStyleSheet(
      '@font-face { font-family: x; src: url(https://evil.example/f.woff) } @namespace svg url(http://www.w3.org/2000/svg); @layer a { rect { fill: red } } @page { margin: 0 } @container (width > 1px) { a { fill: red } }',
    );
    expect(other).toEqual({
      css: '',
      rules: [],
      report: { imports: 0, external: 2, unsafe: 0, rules: 5, effects: 0 },
    });
  });

  test('conditions and selectors are checked like values', () => {
    const sheet = sanitizeStyleSheet(
      '@media (min-width: 100px) and (400px <= width <= 700px) { a { fill: red } } @supports (background: url(https://evil.example/)) { b { fill: red } } @supports selector(a) { c { fill: red } } @media url(x) { d { fill: red } } e:not(url(x)) { fill: red }',
    );
    expect(sheet.css).toBe('@media (min-width: 100px) and (400px <= width <= 700px){a{fill:red}}');
    expect(sheet.report).toEqual({ imports: 0, external: 3, unsafe: 0, rules: 4, effects: 0 });
  });

  test('a bad string ends at the newline, as in a browser', () => {
    // The old reader carried the string on and hid the rule after it.
    const sheet = sanitizeStyleSheet(
      'text { font-family: "a\n; } #ghost { display: none } rect { fill: url(https://evil.example/) }',
    );
    expect(sheet.rules.map((r) => [r.selector, r.declarations])).toEqual([
      ['#ghost', [['display', 'none']]],
    ]);
    expect(sheet.report.external).toBe(1);
  });

  test('CDO and CDC are ignored at the top, and comments anywhere', () => {
    const sheet = sanitizeStyleSheet('<!-- rect/**/{/**/fill/**/:/**/red/**/}/**/ -->');
    expect(sheet.css).toBe('rect{fill:red}');
  });

  test('written out, a kept sheet reads back as itself', () => {
    const css =
      "a, #b.c > d:not(.e){fill:url(#g) red;stroke-dasharray:1, 2;font-family:'a\\'b'}@media (max-width: 1px){@supports (display: grid){.x{opacity:50%}}}@keyframes k{from, 50%{opacity:0}}";
    const once = sanitizeStyleSheet(css);
    expect(once.css).toBe(css);
    expect(sanitizeStyleSheet(once.css)).toEqual(once);
  });
});
