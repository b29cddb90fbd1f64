/**
 * Every hostile case of the level tests, as one table, and the one function that checks a case:
 * what the loader must answer (the error code, or the warning of what it strips, plus anything
 * a case checks about the messages), and what the display sanitizer must do: refuse the file
 * with a LevelSanitizeError and its code, or return artwork that is an allowlist rebuild
 * (well-formed SVG in the SVG namespace only, without editor data, comments or declarations)
 * in which the dangerous parts are gone and the rest is kept.
 *
 * The sanitizer is passed in, so the same assertions run against the real one
 * (hostile.test.js) and against broken ones (hostile-mutation.test.js), which they must catch.
 * Every case says what happens; nothing is checked only "if" the sanitizer returned something.
 */
import { expect, jest } from '@jest/globals';
import { LevelSanitizeError, loadLevel } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { HOSTILE } from '../../fixtures/levels/hostile.js';
import { hole, layer } from './svg.js';

/** @typedef {import('../../fixtures/levels/hostile.js').SanitizerAnswer} SanitizerAnswer */
/**
 * @typedef {{ name: string, text: () => string, error: string | null, warning?: string,
 *   sanitized: SanitizerAnswer, raw?: boolean, options?: object,
 *   level?: (level: any) => void }} HostileCase
 *   raw: the parser must not even be reached; options: for loadLevel and sanitizeSvg (limits);
 *   level: more assertions on the loader's answer
 * @typedef {(input: unknown, options: any) => string} Sanitizer
 */

const SVG_OPEN = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">';
const art = (content, parts = {}) => hole({ ...parts, layers: layer('Art', content) });
const codes = (list) => list.map((p) => p.code);
/** A mover's motion: a rotor about (200, 100), one turn in 4 s. */
const MOVING = 'data-motion="rotate" data-pivot="200 100" data-period="4"';

/** The hostile cases written out here; the shared fixtures are added below. */
/** @type {HostileCase[]} */
const LOCAL = [
  // XML attacks, refused before any parser sees them.
  {
    name: 'XXE: an external entity, with its message',
    raw: true,
    error: 'DOCTYPE_FORBIDDEN',
    sanitized: { refused: 'DOCTYPE_FORBIDDEN' },
    text: () =>
      `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>${SVG_OPEN}<text>&xxe;</text></svg>`,
    level: (level) => {
      expect(codes(level.errors)).toEqual(['DOCTYPE_FORBIDDEN']);
      expect(level.errors[0].message).toMatch(/DOCTYPE and entity declarations are not allowed/);
    },
  },
  {
    name: 'an external DTD, with its element and hint',
    raw: true,
    error: 'DOCTYPE_FORBIDDEN',
    sanitized: { refused: 'DOCTYPE_FORBIDDEN' },
    text: () =>
      `<?xml version="1.0"?><!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">${SVG_OPEN}</svg>`,
    level: (level) => {
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'DOCTYPE_FORBIDDEN', element: null }),
      ]);
      expect(level.errors[0].message).toMatch(/Fix: Delete the <!DOCTYPE \.\.\.> declaration/);
    },
  },
  {
    name: 'two root elements, with the parser message',
    error: 'XML_MALFORMED',
    sanitized: { refused: 'XML_MALFORMED' },
    text: () => `${SVG_OPEN}</svg>${SVG_OPEN}</svg>`,
    level: (level) => expect(level.errors[0].message).toMatch(/more than one root element/),
  },
  {
    name: 'an unbound namespace prefix on an element',
    error: 'XML_MALFORMED',
    sanitized: { refused: 'XML_MALFORMED' },
    text: () => hole({ layers: '<evil:g/>' }),
    level: (level) => expect(level.errors[0].message).toMatch(/prefix is used but never declared/),
  },
  {
    name: 'an unbound namespace prefix on an attribute',
    error: 'XML_MALFORMED',
    sanitized: { refused: 'XML_MALFORMED' },
    text: () => hole({ root: 'evil:x="1"' }),
  },
  {
    name: '100k nested groups with the size limit lifted: too deep',
    raw: true,
    options: { limits: { maxBytes: 1024 * 1024 } },
    error: 'TOO_DEEP',
    sanitized: { refused: 'TOO_DEEP' },
    text: () => `${SVG_OPEN}${'<g>'.repeat(100000)}${'</g>'.repeat(100000)}</svg>`,
    level: (level) => expect(level.errors[0].message).toMatch(/nested more than 64 deep/),
  },
  // Numbers and paths.
  {
    name: 'a path to 1e999, in the walls',
    error: 'COORDINATE_OUT_OF_RANGE',
    sanitized: { gone: [/inkscape/], kept: [/<path id="inf" d="M 0 0 L 1e999 5"\/>/] },
    text: () =>
      hole({
        walls:
          '<rect id="border" x="10" y="10" width="380" height="180"/><path id="inf" d="M 0 0 L 1e999 5"/>',
      }),
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'COORDINATE_OUT_OF_RANGE', element: 'inf' }),
      ]),
  },
  {
    name: 'a tee at 1e999',
    error: 'COORDINATE_OUT_OF_RANGE',
    sanitized: { gone: [/inkscape/], kept: [/cx="1e999"/] },
    text: () => hole({ tee: '<circle id="tee" cx="1e999" cy="100" r="5"/>' }),
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'COORDINATE_OUT_OF_RANGE', element: 'tee' }),
      ]),
  },
  {
    name: 'a rect 1e999 wide',
    error: 'COORDINATE_OUT_OF_RANGE',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ walls: '<rect id="r" x="10" y="10" width="1e999" height="180"/>' }),
  },
  {
    name: 'a polygon point at 1e999',
    error: 'COORDINATE_OUT_OF_RANGE',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ walls: '<polygon id="p" points="10,10 1e999,10 10,190"/>' }),
  },
  {
    name: 'NaN as a coordinate',
    error: 'NUMBER_INVALID',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ walls: '<rect id="r" x="NaN" y="10" width="380" height="180"/>' }),
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'NUMBER_INVALID', element: 'r' }),
      ]),
  },
  {
    name: 'NaN in path data',
    error: 'PATH_INVALID',
    sanitized: { gone: [/inkscape/, /NaN/] }, // path data is checked for its characters
    text: () => hole({ walls: '<path id="p" d="M 10 10 L NaN 20"/>' }),
  },
  {
    name: 'NaN in points',
    error: 'POINTS_INVALID',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ walls: '<polygon id="p" points="10,10 NaN,10 10,190"/>' }),
  },
  {
    name: 'NaN as a radius',
    error: 'NUMBER_INVALID',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ tee: '<circle id="tee" cx="50" cy="100" r="NaN"/>' }),
  },
  {
    name: 'scale(NaN)',
    error: 'TRANSFORM_INVALID',
    sanitized: { gone: [/inkscape/, /scale\(NaN\)/] }, // a transform that does not parse is dropped
    text: () =>
      hole({
        walls: '<rect id="border" x="10" y="10" width="380" height="180" transform="scale(NaN)"/>',
      }),
  },
  {
    name: 'a 2 MB d string with the size limit lifted: too long a path',
    options: { limits: { maxBytes: 4 * 1024 * 1024 } },
    error: 'PATH_TOO_LONG',
    // 2 MB of path data also takes a browser a second to read: over the render budget, so
    // what is served leaves the path out.
    sanitized: { gone: [/inkscape/, /<path id="huge"/] },
    text: () =>
      hole({
        walls: `<rect id="border" x="10" y="10" width="380" height="180"/><path id="huge" d="M 10 10 ${'l 1 0 '.repeat(350000)}"/>`,
      }),
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'PATH_TOO_LONG', element: 'huge' }),
        expect.objectContaining({ code: 'RENDER_BUDGET_EXCEEDED', element: 'huge' }),
      ]),
  },
  {
    name: 'the longest path data a file may hold, read in batches',
    error: null,
    sanitized: { gone: [/inkscape/], kept: [/<path id="hatch" d="M 20 20 m 0 0.0001/] },
    text: () => {
      const d = `M 20 20 ${'m 0 0.0001 h 0.0001 '.repeat(4000)}`
        .slice(0, 65000)
        .replace(/\s\S*$/, '');
      return hole({
        walls: `<rect id="border" x="10" y="10" width="380" height="180"/><path id="hatch" d="${d}"/>`,
      });
    },
    level: (level) =>
      expect(level.walls.find((w) => w.id === 'hatch').segments.length).toBeGreaterThan(3000),
  },
  {
    name: 'two paths together over the path data limit',
    error: 'PATH_TOO_LONG',
    sanitized: { gone: [/inkscape/] },
    text: () => {
      const d = `M 20 20 ${'m 0 0.0001 h 0.0001 '.repeat(4000)}`
        .slice(0, 65000)
        .replace(/\s\S*$/, '');
      return hole({
        walls: `<rect id="border" x="10" y="10" width="380" height="180"/><path id="hatch" d="${d}"/><path id="more" d="${d}"/>`,
      });
    },
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'PATH_TOO_LONG', element: 'more' }),
      ]),
  },
  {
    name: 'scale(0), with its message',
    error: 'TRANSFORM_SINGULAR',
    sanitized: { gone: [/inkscape/], kept: [/transform="scale\(0\)"/] },
    text: () =>
      hole({
        walls: '<rect id="border" x="10" y="10" width="380" height="180" transform="scale(0)"/>',
      }),
    level: (level) => {
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'TRANSFORM_SINGULAR', element: 'border' }),
      ]);
      expect(level.errors[0].message).toMatch(/squashed flat/);
    },
  },
  // Scripts and external references: stripped, with a warning; the hole still loads.
  {
    name: '<script> with text, and one linking a file',
    error: null,
    warning: 'SCRIPT_REMOVED',
    sanitized: { gone: [/script/i, /alert/, /evil/] },
    text: () => art('<script>alert(1)</script><script href="https://evil.example/x.js"/>'),
  },
  {
    name: 'an HTML <script>',
    error: null,
    warning: 'SCRIPT_REMOVED',
    sanitized: { gone: [/script/i, /alert/] },
    text: () =>
      art('<html:script xmlns:html="http://www.w3.org/1999/xhtml">alert(1)</html:script>'),
  },
  {
    name: 'event handlers on the root and on a shape, in any case',
    error: null,
    warning: 'EVENT_HANDLER_REMOVED',
    sanitized: {
      gone: [/on\w+=/i, /alert/],
      kept: [/<rect id="r" width="5" height="5"\/>/],
    },
    text: () =>
      hole({
        root: 'onload="alert(1)"',
        layers: layer(
          'Art',
          '<rect id="r" width="5" height="5" onclick="alert(2)" ONMOUSEOVER="alert(3)"/>',
        ),
      }),
    level: (level) =>
      expect(codes(level.warnings).filter((c) => c === 'EVENT_HANDLER_REMOVED')).toHaveLength(3),
  },
  {
    name: 'javascript: links, href and xlink:href, in any case',
    error: null,
    warning: 'LINK_REMOVED',
    sanitized: {
      gone: [/javascript/i, /<a[\s>]/, /href/],
      kept: [
        /<g><rect id="linked" width="5" height="5"\/><\/g>/,
        /<text><tspan>go<\/tspan><\/text>|<text>go<\/text>/,
      ],
    },
    text: () =>
      art(
        '<a href="javascript:alert(1)"><rect id="linked" width="5" height="5"/></a><text><a xlink:href="JaVaScRiPt:alert(2)">go</a></text>',
      ),
  },
  {
    name: '<set> and <animate> of href and xlink:href',
    error: null,
    warning: 'ANIMATION_REMOVED',
    sanitized: { gone: [/javascript/i, /<set/, /<animate/] },
    text: () =>
      art(
        '<a href="#x"><rect width="5" height="5"><set attributeName="href" to="javascript:alert(1)"/><animate attributeName="xlink:href" values="javascript:alert(2)"/></rect></a>',
      ),
  },
  {
    name: "<set> of a clone's href to another file",
    error: null,
    warning: 'ANIMATION_REMOVED',
    sanitized: { gone: [/evil/, /<set/], kept: [/<use href="#border"\/>/] },
    text: () =>
      art('<use href="#border"><set attributeName="href" to="https://evil.example/#x"/></use>'),
  },
  {
    name: 'foreignObject with an iframe',
    error: null,
    warning: 'FOREIGN_OBJECT_REMOVED',
    sanitized: { gone: [/foreignObject/, /iframe/, /evil/] },
    text: () =>
      art(
        '<foreignObject width="100" height="100"><div xmlns="http://www.w3.org/1999/xhtml"><iframe src="https://evil.example"/></div></foreignObject>',
      ),
  },
  {
    name: 'an image linked over https',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/evil/, /<image/] },
    text: () => art('<image href="https://evil.example/track.png" width="5" height="5"/>'),
  },
  {
    name: 'an image linked to a local file',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/passwd/, /<image/] },
    text: () => art('<image xlink:href="file:///etc/passwd" width="5" height="5"/>'),
  },
  {
    name: 'an embedded SVG image (which could nest anything)',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/svg\+xml/, /<image/] },
    text: () => art('<image href="data:image/svg+xml;base64,PHN2Zz4=" width="5" height="5"/>'),
  },
  {
    name: 'a style url() to another file, beside a kept property',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/evil/], kept: [/<rect width="5" height="5" style="stroke:red"\/>/] },
    text: () =>
      art('<rect width="5" height="5" style="fill:url(https://evil.example/p.svg#g);stroke:red"/>'),
  },
  {
    name: 'a presentation attribute url() to another host',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/evil/, /fill=/] },
    text: () => art('<rect width="5" height="5" fill="url(//evil.example/p.svg#g)"/>'),
  },
  {
    name: '@import in a <style>, beside a kept rule',
    error: null,
    warning: 'STYLE_IMPORT_REMOVED',
    sanitized: { gone: [/evil/, /@import/i], kept: [/<style>rect\{fill:red\}<\/style>/] },
    text: () => art('<style>@import url(https://evil.example/x.css); rect { fill: red }</style>'),
  },
  {
    name: 'url() in two rules of a <style>',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/evil/, /<style/] },
    text: () =>
      art(
        '<style>rect { background: url("https://evil.example/b.png") } circle { fill: url(https://evil.example/c) }</style>',
      ),
  },
  {
    name: 'a clone of another file',
    error: null,
    warning: 'EXTERNAL_REFERENCE_REMOVED',
    sanitized: { gone: [/evil/, /<use/] },
    text: () => art('<use href="https://evil.example/sprites.svg#a"/>'),
  },
  {
    name: 'a foreignObject in a gameplay layer: an error as well as stripped',
    error: 'UNSUPPORTED_ELEMENT',
    sanitized: { gone: [/foreignObject/] },
    text: () =>
      hole({
        walls: '<rect id="border" x="10" y="10" width="380" height="180"/><foreignObject id="fo"/>',
      }),
    level: (level) =>
      expect(level.errors).toEqual([
        expect.objectContaining({ code: 'UNSUPPORTED_ELEMENT', element: 'fo' }),
      ]),
  },
  // Text from the file echoed in messages: plain text, bounded, never markup.
  {
    name: 'a layer label of HTML, echoed as plain text and dropped from the artwork',
    error: 'LAYER_MISSING',
    sanitized: { gone: [/inkscape/, /<img/, /onerror/] },
    text: () => hole({ walls: null, layers: layer('&lt;img src=x onerror=alert(1)&gt;', '') }),
    level: (level) => {
      const message = level.errors.find((e) => e.code === 'LAYER_MISSING').message;
      expect(message).toContain('"<img src=x onerror=alert(1)>"');
      expect(message).not.toContain('&lt;');
    },
  },
  {
    name: 'a layer label with controls and bidi overrides, echoed as one bounded line',
    error: 'LAYER_MISSING',
    sanitized: { gone: [/inkscape/] },
    text: () => hole({ walls: null, layers: layer(`walls\u202e&#10;&#9;${'x'.repeat(200)}`, '') }),
    level: (level) => {
      const message = level.errors.find((e) => e.code === 'LAYER_MISSING').message;
      // eslint-disable-next-line no-control-regex
      expect(message).not.toMatch(/[\u0000-\u001f\u202a-\u202e]/);
      expect(message).toMatch(/"walls x+…"/);
      expect(message.length).toBeLessThan(400);
    },
  },
  {
    name: 'an id of HTML: verbatim in the element field, escaped in the artwork',
    error: 'CIRCLE_REQUIRED',
    sanitized: {
      gone: [/<script/, /inkscape/],
      kept: [/id="&quot;&gt;&lt;script&gt;alert\(1\)&lt;\/script&gt;"/],
    },
    text: () =>
      hole({
        tee: '<rect id="&quot;&gt;&lt;script&gt;alert(1)&lt;/script&gt;" width="5" height="5"/>',
      }),
    level: (level) => {
      expect(level.errors[0]).toMatchObject({
        code: 'CIRCLE_REQUIRED',
        element: '"><script>alert(1)</script>',
      });
      expect(level.errors[0].message).toContain('"><script>alert(1)</script>');
    },
  },
  // Attributes.
  {
    name: '300 attributes on one element, refused before parsing, with where',
    raw: true,
    error: 'TOO_MANY_ATTRIBUTES',
    sanitized: { refused: 'TOO_MANY_ATTRIBUTES' },
    text: () =>
      hole({ layers: `<g ${Array.from({ length: 300 }, (_, i) => `a${i}="1"`).join(' ')}/>` }),
    level: (level) =>
      expect(level.errors[0].message).toMatch(
        /more than 256 attributes \(the one at line \d+, column \d+\)/,
      ),
  },
  {
    name: '250 attributes, one with a quoted ">" and a quote: still 250',
    error: null,
    sanitized: { gone: [/a\d+=/, /inkscape/] },
    text: () =>
      hole({
        layers: `<g a0="x > 'y'" ${Array.from({ length: 249 }, (_, i) => `a${i + 1}="1"`).join(' ')}/>`,
      }),
  },
  // The movers layer (issue 16): numbers, counts and nesting bounded like every other layer's.
  {
    name: 'a movers layer of 3000 groups, refused by their count',
    error: 'TOO_MANY_MOVERS',
    sanitized: { gone: [/data-motion/, /inkscape/], kept: [/<line/] },
    text: () =>
      hole({
        layers: layer(
          'movers',
          `<g ${MOVING}><line x1="190" y1="100" x2="210" y2="100"/></g>`.repeat(3000),
        ),
      }),
    level: (level) => {
      expect(codes(level.errors).filter((c) => c.startsWith('TOO_MANY'))).toEqual([
        'TOO_MANY_MOVERS',
      ]);
      expect(level).not.toHaveProperty('movers');
    },
  },
  {
    name: 'one mover of 5000 segments, refused by their count',
    error: 'TOO_MANY_MOVER_SEGMENTS',
    sanitized: { gone: [/data-motion/], kept: [/<polyline/] },
    text: () =>
      hole({
        layers: layer(
          'movers',
          `<g id="z" ${MOVING}><polyline points="${Array.from({ length: 5000 }, (_, i) => `${180 + (i % 2) * 5},${60 + i * 0.01}`).join(' ')}"/></g>`,
        ),
      }),
  },
  {
    name: 'mover periods of 1e308, NaN, -Infinity and 1e-320, each named',
    error: 'SETTING_OUT_OF_RANGE',
    sanitized: { gone: [/data-period/] },
    text: () =>
      hole({
        layers: layer(
          'movers',
          ['1e308', 'NaN', '-Infinity', '1e-320']
            .map(
              (period, i) =>
                `<g id="m${i}" data-motion="rotate" data-pivot="200 100" data-period="${period}"><path d="M 190,100 H 210"/></g>`,
            )
            .join(''),
        ),
      }),
    level: (level) => {
      expect(codes(level.errors)).toEqual([
        'SETTING_OUT_OF_RANGE',
        'SETTING_INVALID',
        'SETTING_INVALID',
        'SETTING_OUT_OF_RANGE',
      ]);
      expect(level.errors.map((e) => e.element)).toEqual(['m0', 'm1', 'm2', 'm3']);
      for (const e of level.errors) expect(e.message).toContain('data-period');
    },
  },
  {
    name: 'a mover pivot at 1e308, and a mover group scaled by 1e300',
    error: 'COORDINATE_OUT_OF_RANGE',
    sanitized: { gone: [/data-pivot/] },
    text: () =>
      hole({
        layers: layer(
          'movers',
          '<g id="far" data-motion="rotate" data-pivot="1e308 -1e308" data-period="4"><path d="M 190,100 H 210"/></g>' +
            `<g id="huge" transform="scale(1e300)" ${MOVING}><path d="M 190,100 H 210"/></g>`,
        ),
      }),
    level: (level) => {
      expect(new Set(codes(level.errors))).toEqual(new Set(['COORDINATE_OUT_OF_RANGE']));
      expect(level.errors.map((e) => e.element)).toContain('far');
      expect(level.errors.map((e) => e.element)).toContain('huge');
    },
  },
  {
    name: 'a mover nested 50 deep inside its group is one mover',
    error: null,
    sanitized: { gone: [/data-motion/], kept: [/<path/] },
    text: () =>
      hole({
        layers: layer(
          'movers',
          `<g id="m" ${MOVING}>${'<g>'.repeat(50)}<path d="M 190,100 H 210"/>${'</g>'.repeat(50)}</g>`,
        ),
      }),
    level: (level) => expect(level.movers).toHaveLength(1),
  },
  {
    name: 'a mover nested past the depth limit, refused before parsing',
    raw: true,
    error: 'TOO_DEEP',
    sanitized: { refused: 'TOO_DEEP' },
    text: () =>
      hole({
        layers: layer(
          'movers',
          `<g id="m" ${MOVING}>${'<g>'.repeat(100)}<path d="M 190,100 H 210"/>${'</g>'.repeat(100)}</g>`,
        ),
      }),
  },
];

/** The shared fixtures: the same files the benchmark times and the browser test loads. */
/** @type {HostileCase[]} */
const SHARED = HOSTILE.map((c) => ({
  ...c,
  name: `fixture: ${c.name}`,
  // The XML attacks never reach a parser.
  raw: [
    'DOCTYPE_FORBIDDEN',
    'FILE_TOO_LARGE',
    'INVALID_CHARACTER',
    'TOO_MANY_ELEMENTS',
    'TOO_MANY_ATTRIBUTES',
    'TOO_DEEP',
  ].includes(c.error ?? ''),
}));

/** @type {ReadonlyArray<HostileCase>} */
export const CASES = Object.freeze([...LOCAL, ...SHARED]);

/** What no rebuilt artwork holds: names of elements that are never kept. */
const NEVER = new Set([
  'script',
  'foreignObject',
  'a',
  'iframe',
  'embed',
  'object',
  'feImage',
  'handler',
  'listener',
  'metadata',
]);

/**
 * That a string is what the allowlist rebuild writes: well-formed SVG, the SVG namespace
 * only, no declarations, comments, CDATA or processing instructions, no prefixed or event
 * attributes, links only into the file or to embedded raster images.
 * @param {string} svg
 */
export function expectAllowlisted(svg) {
  expect(typeof svg).toBe('string');
  expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg"')).toBe(true);
  expect(svg).not.toMatch(/xmlns:|<!--|<\?|<!\[CDATA\[|<!DOCTYPE|<!ENTITY/i);
  const root = parseXml(svg).documentElement;
  const stack = [root];
  while (stack.length > 0) {
    const el = stack.pop();
    expect(el.namespaceURI).toBe('http://www.w3.org/2000/svg');
    expect(NEVER.has(el.localName)).toBe(false);
    for (let i = 0; i < el.attributes.length; i += 1) {
      const a = el.attributes.item(i);
      if (a.name === 'xmlns') continue;
      expect(a.name).toMatch(/^(?:xml:(?:space|lang)|[A-Za-z][\w-]*)$/);
      expect(a.name).not.toMatch(/^on/i);
      if (a.name === 'href') expect(a.value).toMatch(/^(?:#|data:image\/(?:png|jpe?g|gif|webp);)/);
    }
    for (let c = el.firstChild; c; c = c.nextSibling) if (c.nodeType === 1) stack.push(c);
  }
}

/**
 * The loader's half of a case: its answer is the one the case says.
 * @param {HostileCase} c
 * @param {typeof loadLevel} [load]
 */
export function checkLoader(c, load = loadLevel) {
  const parse = c.raw
    ? jest.fn(() => {
        throw new Error('the parser was reached');
      })
    : parseXml;
  const level = load(c.text(), { parseXml: parse, fileName: 'test.svg', ...c.options });
  if (c.raw) expect(parse).not.toHaveBeenCalled();
  if (c.error) {
    expect(level.ok).toBe(false);
    expect(level.errors[0]?.code).toBe(c.error);
  } else {
    expect(level.errors).toEqual([]);
    if (c.warning) expect(codes(level.warnings)).toContain(c.warning);
  }
  c.level?.(level);
}

/**
 * The sanitizer's half of a case: it refuses the file with the code the case says, or returns
 * an allowlist rebuild with the dangerous parts gone and the rest kept.
 * @param {HostileCase} c
 * @param {Sanitizer} sanitizeSvg
 */
export function checkSanitizer(c, sanitizeSvg) {
  let svg = null;
  let thrown = null;
  try {
    svg = sanitizeSvg(c.text(), { parseXml, ...c.options });
  } catch (err) {
    thrown = err;
  }
  if ('refused' in c.sanitized) {
    expect(svg).toBeNull();
    expect(thrown).toBeInstanceOf(LevelSanitizeError);
    expect(thrown.code).toBe(c.sanitized.refused);
    return;
  }
  expect(thrown).toBeNull();
  expectAllowlisted(svg);
  for (const pattern of c.sanitized.gone ?? []) expect(svg).not.toMatch(pattern);
  for (const pattern of c.sanitized.kept ?? []) expect(svg).toMatch(pattern);
}

/**
 * Checks one case, both halves. Throws (a failed expect) when either answer is not the one
 * the case says.
 * @param {HostileCase} c
 * @param {{ sanitizeSvg: Sanitizer, loadLevel?: typeof loadLevel }} under  what is tested
 */
export function checkCase(c, { sanitizeSvg, loadLevel: load = loadLevel }) {
  checkLoader(c, load);
  checkSanitizer(c, sanitizeSvg);
}
