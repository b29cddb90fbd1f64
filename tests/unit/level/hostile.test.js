/**
 * Every hostile input the level issue lists. Each one gets a clear error (or
 * is stripped, with a warning) and neither the loader nor the sanitizer
 * throws or hangs: Jest's timeout fails a hang. Timings are not asserted here
 * (the machine is shared); they are measured in the report that delivered
 * this suite.
 */
import { jest } from '@jest/globals';
import { LevelSanitizeError, loadLevel, sanitizeSvg } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { HOSTILE } from '../../fixtures/levels/hostile.js';
import { errorCodes, hole, layer, load, warningCodes } from './svg.js';

const SVG_OPEN = '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 10 10">';

/** A parser that fails the test if the raw checks let the input through. */
const parserMustNotRun = jest.fn(() => {
  throw new Error('the parser was reached');
});

/** Loads and asserts the input never reached the parser. */
const loadRaw = (input, options = {}) => {
  parserMustNotRun.mockClear();
  const level = loadLevel(input, { parseXml: parserMustNotRun, ...options });
  expect(parserMustNotRun).not.toHaveBeenCalled();
  return level;
};

const sanitized = (text) => sanitizeSvg(text, { parseXml });

describe('XML attacks are rejected before any parser sees them', () => {
  test('XXE: an external entity', () => {
    const xxe = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY xxe SYSTEM "file:///etc/passwd">]>${SVG_OPEN}<text>&xxe;</text></svg>`;
    const level = loadRaw(xxe);
    expect(errorCodes(level)).toEqual(['DOCTYPE_FORBIDDEN']);
    expect(level.errors[0].message).toMatch(/DOCTYPE and entity declarations are not allowed/);
    expect(() => sanitized(xxe)).toThrow(LevelSanitizeError);
  });

  test('billion laughs: nested entity expansion', () => {
    const entities = ['<!ENTITY lol "lol">'];
    for (let i = 1; i <= 9; i += 1)
      entities.push(`<!ENTITY lol${i} "${`&lol${i - 1 || ''};`.repeat(10)}">`);
    const bomb = `<?xml version="1.0"?><!DOCTYPE lolz [${entities.join('')}]>${SVG_OPEN}<text>&lol9;</text></svg>`;
    expect(errorCodes(loadRaw(bomb))).toEqual(['DOCTYPE_FORBIDDEN']);
  });

  test('an external DTD', () => {
    const dtd = `<?xml version="1.0"?><!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">${SVG_OPEN}</svg>`;
    const level = loadRaw(dtd);
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'DOCTYPE_FORBIDDEN', element: null }),
    ]);
    expect(level.errors[0].message).toMatch(/Fix: Delete the <!DOCTYPE \.\.\.> declaration/);
  });

  test('two root elements', () => {
    const level = load(`${SVG_OPEN}</svg>${SVG_OPEN}</svg>`);
    expect(errorCodes(level)).toEqual(['XML_MALFORMED']);
    expect(level.errors[0].message).toMatch(/more than one root element/);
  });

  test('an unbound namespace prefix', () => {
    const level = load(hole({ layers: '<evil:g/>' }));
    expect(errorCodes(level)).toEqual(['XML_MALFORMED']);
    expect(level.errors[0].message).toMatch(/prefix is used but never declared/);
    expect(load(hole({ root: 'evil:x="1"' })).errors[0].code).toBe('XML_MALFORMED');
  });

  test('100k nested groups: too large as written, and too deep when the size limit is lifted', () => {
    const deep = `${SVG_OPEN}${'<g>'.repeat(100000)}${'</g>'.repeat(100000)}</svg>`;
    expect(errorCodes(loadRaw(deep))).toEqual(['FILE_TOO_LARGE']);
    const level = loadRaw(deep, { limits: { maxBytes: 1024 * 1024 } });
    expect(errorCodes(level)).toEqual(['TOO_DEEP']);
    expect(level.errors[0].message).toMatch(/nested more than 64 deep/);
    // The deepest nesting that fits in 512 KB is rejected the same way.
    const fits = `${SVG_OPEN}${'<g>'.repeat(70000)}${'</g>'.repeat(70000)}</svg>`;
    expect(errorCodes(loadRaw(fits))).toEqual(['TOO_DEEP']);
    expect(() => sanitized(fits)).toThrow(expect.objectContaining({ code: 'TOO_DEEP' }));
  });

  test('a flood of elements', () => {
    const flood = `${SVG_OPEN}${'<g/>'.repeat(120000)}</svg>`;
    expect(errorCodes(loadRaw(flood))).toEqual(['TOO_MANY_ELEMENTS']);
  });
});

describe('hostile numbers and paths', () => {
  test('1e999 coordinates', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/><path id="inf" d="M 0 0 L 1e999 5"/>';
    expect(load(hole({ walls })).errors).toEqual([
      expect.objectContaining({ code: 'COORDINATE_OUT_OF_RANGE', element: 'inf' }),
    ]);
    const tee = load(hole({ tee: '<circle id="tee" cx="1e999" cy="100" r="5"/>' }));
    expect(tee.errors).toEqual([
      expect.objectContaining({ code: 'COORDINATE_OUT_OF_RANGE', element: 'tee' }),
    ]);
    const rect = load(hole({ walls: '<rect id="r" x="10" y="10" width="1e999" height="180"/>' }));
    expect(errorCodes(rect)).toEqual(['COORDINATE_OUT_OF_RANGE']);
    const points = load(hole({ walls: '<polygon id="p" points="10,10 1e999,10 10,190"/>' }));
    expect(errorCodes(points)).toEqual(['COORDINATE_OUT_OF_RANGE']);
  });

  test('NaN', () => {
    expect(
      load(hole({ walls: '<rect id="r" x="NaN" y="10" width="380" height="180"/>' })).errors,
    ).toEqual([expect.objectContaining({ code: 'NUMBER_INVALID', element: 'r' })]);
    expect(errorCodes(load(hole({ walls: '<path id="p" d="M 10 10 L NaN 20"/>' })))).toEqual([
      'PATH_INVALID',
    ]);
    expect(
      errorCodes(load(hole({ walls: '<polygon id="p" points="10,10 NaN,10 10,190"/>' }))),
    ).toEqual(['POINTS_INVALID']);
    expect(errorCodes(load(hole({ tee: '<circle id="tee" cx="50" cy="100" r="NaN"/>' })))).toEqual([
      'NUMBER_INVALID',
    ]);
    expect(
      errorCodes(
        load(
          hole({
            walls:
              '<rect id="border" x="10" y="10" width="380" height="180" transform="scale(NaN)"/>',
          }),
        ),
      ),
    ).toEqual(['TRANSFORM_INVALID']);
  });

  test('a 2 MB d string: too large as written, and too long a path when the size limit is lifted', () => {
    const d = `M 10 10 ${'l 1 0 '.repeat(350000)}`;
    expect(d.length).toBeGreaterThan(2e6);
    const text = hole({
      walls: `<rect id="border" x="10" y="10" width="380" height="180"/><path id="huge" d="${d}"/>`,
    });
    expect(errorCodes(loadRaw(text))).toEqual(['FILE_TOO_LARGE']);
    const lifted = load(text, { limits: { maxBytes: 4 * 1024 * 1024 } });
    expect(lifted.errors).toEqual([
      expect.objectContaining({ code: 'PATH_TOO_LONG', element: 'huge' }),
    ]);
  });

  test('the longest path data a file may hold is read in batches, not choking the tokenizer', () => {
    // 65536 characters of single-command subpaths: the package's parser alone is
    // quadratic on this (and overflows the stack on longer input); in batches it is linear.
    const d = `M 20 20 ${'m 0 0.0001 h 0.0001 '.repeat(4000)}`
      .slice(0, 65000)
      .replace(/\s\S*$/, '');
    const walls = `<rect id="border" x="10" y="10" width="380" height="180"/><path id="hatch" d="${d}"/>`;
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.walls.find((w) => w.id === 'hatch').segments.length).toBeGreaterThan(3000);
    // Together, gameplay paths may not exceed the limit either.
    const two = `${walls}<path id="more" d="${d}"/>`;
    expect(load(hole({ walls: two })).errors).toEqual([
      expect.objectContaining({ code: 'PATH_TOO_LONG', element: 'more' }),
    ]);
  });

  test('scale(0)', () => {
    const level = load(
      hole({
        walls: '<rect id="border" x="10" y="10" width="380" height="180" transform="scale(0)"/>',
      }),
    );
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_SINGULAR', element: 'border' }),
    ]);
    expect(level.errors[0].message).toMatch(/squashed flat/);
  });
});

describe('scripts and external references are stripped from the artwork', () => {
  const check = (content, code, forbidden) => {
    const text = hole({ layers: layer('Art', content) });
    const level = load(text);
    expect(level.ok).toBe(true);
    expect(warningCodes(level)).toContain(code);
    const svg = sanitized(text);
    for (const f of forbidden) expect(svg.toLowerCase()).not.toContain(f.toLowerCase());
    // What is left still parses as SVG.
    expect(parseXml(svg).documentElement.localName).toBe('svg');
    return svg;
  };

  test('<script>', () => {
    check('<script>alert(1)</script><script href="https://evil.example/x.js"/>', 'SCRIPT_REMOVED', [
      'script',
      'alert',
      'evil',
    ]);
    check(
      '<html:script xmlns:html="http://www.w3.org/1999/xhtml">alert(1)</html:script>',
      'SCRIPT_REMOVED',
      ['script', 'alert'],
    );
  });

  test('onload and other event handlers', () => {
    const text = hole({
      root: 'onload="alert(1)"',
      layers: layer(
        'Art',
        '<rect id="r" width="5" height="5" onclick="alert(2)" ONMOUSEOVER="alert(3)"/>',
      ),
    });
    const level = load(text);
    expect(warningCodes(level).filter((c) => c === 'EVENT_HANDLER_REMOVED')).toHaveLength(3);
    const svg = sanitized(text);
    expect(svg).not.toMatch(/on\w+=|alert/i);
    expect(svg).toContain('<rect id="r" width="5" height="5"/>');
  });

  test('javascript: links', () => {
    const svg = check(
      '<a href="javascript:alert(1)"><rect id="linked" width="5" height="5"/></a><a xlink:href="JaVaScRiPt:alert(2)"><text>go</text></a>',
      'LINK_REMOVED',
      ['javascript', '<a', 'href'],
    );
    expect(svg).toContain('<g><rect id="linked" width="5" height="5"/></g>');
  });

  test('<animate> or <set> changing href', () => {
    check(
      '<a href="#x"><rect width="5" height="5"><set attributeName="href" to="javascript:alert(1)"/><animate attributeName="xlink:href" values="javascript:alert(2)"/></rect></a>',
      'ANIMATION_REMOVED',
      ['javascript', '<set', '<animate'],
    );
    check(
      '<use href="#border"><set attributeName="href" to="https://evil.example/#x"/></use>',
      'ANIMATION_REMOVED',
      ['evil', '<set'],
    );
  });

  test('foreignObject', () => {
    check(
      '<foreignObject width="100" height="100"><div xmlns="http://www.w3.org/1999/xhtml"><iframe src="https://evil.example"/></div></foreignObject>',
      'FOREIGN_OBJECT_REMOVED',
      ['foreignObject', 'iframe', 'evil'],
    );
  });

  test('external images and CSS url()', () => {
    check(
      '<image href="https://evil.example/track.png" width="5" height="5"/>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['evil', '<image'],
    );
    check(
      '<image xlink:href="file:///etc/passwd" width="5" height="5"/>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['passwd'],
    );
    check(
      '<image href="data:image/svg+xml;base64,PHN2Zz4=" width="5" height="5"/>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['svg+xml'],
    );
    check(
      '<rect width="5" height="5" style="fill:url(https://evil.example/p.svg#g);stroke:red"/>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['evil'],
    );
    check(
      '<rect width="5" height="5" fill="url(//evil.example/p.svg#g)"/>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['evil'],
    );
    check(
      '<style>@import url(https://evil.example/x.css); rect { fill: red }</style>',
      'STYLE_IMPORT_REMOVED',
      ['evil', '@import'],
    );
    check(
      '<style>rect { background: url("https://evil.example/b.png") } circle { fill: url(https://evil.example/c) }</style>',
      'EXTERNAL_REFERENCE_REMOVED',
      ['evil'],
    );
    check('<style>@\\69mport "https://evil.example/x.css";</style>', 'STYLE_IMPORT_REMOVED', [
      'evil',
      'mport',
    ]);
    check('<use href="https://evil.example/sprites.svg#a"/>', 'EXTERNAL_REFERENCE_REMOVED', [
      'evil',
      '<use',
    ]);
  });

  test('in a gameplay layer, the element is an error as well as stripped', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/><foreignObject id="fo"/>';
    expect(load(hole({ walls })).errors).toEqual([
      expect.objectContaining({ code: 'UNSUPPORTED_ELEMENT', element: 'fo' }),
    ]);
  });
});

describe('text echoed back in messages', () => {
  const HTML = '<img src=x onerror=alert(1)>';

  test('a layer label containing HTML is returned as plain text, not escaped and not dropped', () => {
    const escaped = HTML.replace(/</g, '&lt;').replace(/>/g, '&gt;');
    const level = load(hole({ walls: null, layers: layer(escaped, '') }));
    const missing = level.errors.find((e) => e.code === 'LAYER_MISSING');
    expect(missing.message).toContain(`"${HTML}"`);
    expect(missing.message).not.toContain('&lt;');
    // Plain text shown as text is harmless: escaping it for HTML gives inert markup.
    const asHtml = missing.message
      .replace(/&/g, '&amp;')
      .replace(/</g, '&lt;')
      .replace(/>/g, '&gt;');
    expect(asHtml).not.toMatch(/<img/);
  });

  test('echoed text is one bounded line without control or bidi-override characters', () => {
    const label = `walls\u202e&#10;&#9;${'x'.repeat(200)}`;
    const level = load(hole({ walls: null, layers: layer(label, '') }));
    const message = level.errors.find((e) => e.code === 'LAYER_MISSING').message;
    // eslint-disable-next-line no-control-regex
    expect(message).not.toMatch(/[\u0000-\u001f\u202a-\u202e]/);
    expect(message).toMatch(/"walls x+…"/);
    expect(message.length).toBeLessThan(400);
  });

  test('ids with HTML in them are echoed the same way, and kept verbatim in the element field', () => {
    const id = '"><script>alert(1)</script>';
    const escapedId = id.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/"/g, '&quot;');
    const level = load(hole({ tee: `<rect id="${escapedId}" width="5" height="5"/>` }));
    expect(level.errors[0]).toMatchObject({ code: 'CIRCLE_REQUIRED', element: id });
    expect(level.errors[0].message).toContain(id);
    // The sanitizer escapes it when it writes markup.
    expect(sanitized(hole({ tee: `<rect id="${escapedId}" width="5" height="5"/>` }))).toContain(
      'id="&quot;&gt;&lt;script&gt;alert(1)&lt;/script&gt;"',
    );
  });
});

describe('attributes', () => {
  test('an element with more than 256 attributes is rejected before any parser sees it', () => {
    const many = (n) =>
      hole({ layers: `<g ${Array.from({ length: n }, (_, i) => `a${i}="1"`).join(' ')}/>` });
    const level = loadRaw(many(300));
    expect(errorCodes(level)).toEqual(['TOO_MANY_ATTRIBUTES']);
    expect(level.errors[0].message).toMatch(
      /more than 256 attributes \(the one at line \d+, column \d+\)/,
    );
    expect(() => sanitized(many(300))).toThrow(
      expect.objectContaining({ code: 'TOO_MANY_ATTRIBUTES' }),
    );
    // A quoted ">" or a quote inside a value is still one attribute.
    expect(load(many(250).replace('a0="1"', `a0="x > 'y'"`)).ok).toBe(true);
  });
});

describe('the shared hostile fixtures (tests/fixtures/levels/hostile.js, also for benchmarks)', () => {
  test.each(HOSTILE.map((c) => [c.name, c]))(
    '%s: the expected error, or stripped with a warning',
    (_name, c) => {
      const text = c.text();
      const level = load(text);
      if (c.error) {
        expect(level.ok).toBe(false);
        expect(level.errors[0].code).toBe(c.error);
      } else {
        expect(level.errors).toEqual([]);
        if (c.warning) expect(warningCodes(level)).toContain(c.warning);
      }
      let svg = null;
      try {
        svg = sanitized(text);
      } catch (err) {
        expect(err).toBeInstanceOf(LevelSanitizeError);
      }
      if (svg !== null) expect(svg).not.toMatch(/javascript:|evil\.example|<script|onload=/i);
    },
  );
});
