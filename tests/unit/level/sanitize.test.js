import { readFileSync, readdirSync } from 'node:fs';
import { LevelSanitizeError, sanitizeSvg } from '../../../shared/level/index.js';
import { checkValue, sanitizeStyleSheet } from '../../../shared/level/css.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { errorCodes, hole, layer, load } from './svg.js';

const sanitize = (text, options = {}) => sanitizeSvg(text, { parseXml, ...options });
const art = (content, root = '') => sanitize(hole({ root, layers: layer('Art', content) }));
const classic = new URL('../../../levels/classic/', import.meta.url);

/** Every element and attribute of a sanitized SVG, re-parsed. */
function inventory(svg) {
  const doc = parseXml(svg);
  const elements = [];
  const attributes = [];
  const walk = (el) => {
    elements.push(el.localName);
    for (let i = 0; i < el.attributes.length; i += 1) {
      const a = el.attributes.item(i);
      attributes.push({ name: a.name, value: a.value });
    }
    for (let c = el.firstChild; c; c = c.nextSibling) if (c.nodeType === 1) walk(c);
  };
  walk(doc.documentElement);
  return { elements, attributes, root: doc.documentElement };
}

describe('the sanitizer rebuilds the artwork', () => {
  test('as well-formed SVG with the root viewBox and the SVG namespace only', () => {
    const svg = sanitize(hole());
    const { root } = inventory(svg);
    expect(root.namespaceURI).toBe('http://www.w3.org/2000/svg');
    expect(root.getAttribute('viewBox')).toBe('0 0 400 200');
    expect(svg.startsWith('<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 400 200"')).toBe(
      true,
    );
    expect(svg).not.toMatch(/inkscape|sodipodi|xmlns:/);
  });

  test('keeps gradients, patterns, filters and local references (xlink:href becomes href)', () => {
    const svg = art(`
      <defs>
        <linearGradient id="g1"><stop offset="0" style="stop-color:#fff"/><stop offset="1" stop-color="#000"/></linearGradient>
        <radialGradient id="g2" xlink:href="#g1" cx="5" cy="5" r="5" gradientUnits="userSpaceOnUse"/>
        <pattern id="p" width="4" height="4" patternUnits="userSpaceOnUse" patternTransform="rotate(30)"><rect width="2" height="4" fill="red"/></pattern>
        <filter id="f"><feGaussianBlur stdDeviation="2" in="SourceAlpha"/></filter>
        <path id="shape" d="M0 0h4v4z"/>
      </defs>
      <rect width="10" height="10" style="fill:url(#g2);stroke:url('#p') red;filter:url(#f)"/>
      <use href="#shape" x="3"/>`);
    expect(svg).toContain(
      '<radialGradient href="#g1" id="g2" cx="5" cy="5" r="5" gradientUnits="userSpaceOnUse"/>',
    );
    expect(svg).toContain('patternTransform="rotate(30)"');
    // Written out from the parse: url('#p') and url(#p) are the same to CSS.
    expect(svg).toContain('style="fill:url(#g2);stroke:url(#p) red;filter:url(#f)"');
    expect(svg).toContain('<use href="#shape" x="3"/>');
    expect(svg).toContain('<feGaussianBlur stdDeviation="2" in="SourceAlpha"/>');
  });

  test('rebuilds style attributes from allowed properties only', () => {
    const svg = art(
      "<text style=\"font-size:12px;-inkscape-font-specification:'Sans Bold';font-family:'DejaVu Sans';transform:rotate(45deg);fill:#123 !important;position:fixed\">Hi</text>",
    );
    expect(svg).toContain(
      `<text style="font-size:12px;font-family:'DejaVu Sans';fill:#123">Hi</text>`,
    );
  });

  test('escapes text and attribute values it writes', () => {
    const svg = sanitize(
      hole({
        title: 'Fish &amp; &lt;Chips&gt;',
        layers: layer(
          'Art',
          '<text font-family="&quot;A&amp;B&lt;&quot;" lang="a&quot;b">1 &lt; 2</text>',
        ),
      }),
    );
    expect(svg).toContain('<title>Fish &amp; &lt;Chips&gt;</title>');
    expect(svg).toContain(`font-family="'A&amp;B&lt;'"`);
    expect(svg).toContain('lang="a&quot;b"');
    expect(svg).toContain('>1 &lt; 2</text>');
    expect(inventory(svg).root).toBeTruthy();
  });

  test('drops comments, editor data, metadata, unknown attributes and whitespace between elements', () => {
    const svg = art(
      '<!-- secret --><sodipodi:namedview/><metadata><x/></metadata><rect width="1" height="1" inkscape:label="R" data-x="1" foo="bar"/>\n   ',
    );
    expect(svg).not.toMatch(/secret|namedview|metadata|data-x|foo|inkscape/);
    expect(svg).toContain('<rect width="1" height="1"/>');
  });

  test('drops transforms and path data it cannot read', () => {
    const svg = art(
      '<rect width="1" height="1" transform="rotate(x)"/><path d="M0 0 L 1 1 &lt;script"/>',
    );
    expect(svg).toContain('<rect width="1" height="1"/>');
    expect(svg).toContain('<path/>');
  });

  test('keeps embedded raster images and drops whitespace inside their data', () => {
    const svg = art(
      '<image width="2" height="2" xlink:href="data:image/png;base64,iVBORw0K&#10;GgoAAAAN"/>',
    );
    expect(svg).toContain(
      '<image href="data:image/png;base64,iVBORw0KGgoAAAAN" width="2" height="2"/>',
    );
  });

  test('turns links into groups (tspans inside text), keeping their content', () => {
    const svg = art(
      '<a href="#x"><rect width="1" height="1"/></a><text>a <a href="https://x.example">b</a></text>',
    );
    expect(svg).toContain('<g><rect width="1" height="1"/></g>');
    expect(svg).toContain('<text>a <tspan>b</tspan></text>');
  });

  test('keeps animations of presentation and geometry', () => {
    const svg = art(
      '<circle r="3"><animate attributeName="fill" values="red;blue" dur="2s" repeatCount="indefinite"/><animateTransform attributeName="transform" type="rotate" from="0" to="360" dur="4s"/></circle>',
    );
    expect(svg).toContain(
      '<animate attributeName="fill" values="red;blue" dur="2s" repeatCount="indefinite"/>',
    );
    expect(svg).toContain(
      '<animateTransform attributeName="transform" type="rotate" from="0" to="360" dur="4s"/>',
    );
  });

  test('leaves out gameplay layers on request', () => {
    const svg = sanitize(hole({ layers: layer('Art', '<rect id="art" width="1" height="1"/>') }), {
      dropLayers: ['walls', 'Tee', 'cup'],
    });
    expect(svg).not.toMatch(/id="(border|tee|cup)"/);
    expect(svg).toContain('id="art"');
  });

  test('keeps clones within the render budget, so nested <use> cannot multiply the artwork', () => {
    const levels = ['<rect id="u0" width="1" height="1"/>'];
    for (let i = 1; i <= 12; i += 1)
      levels.push(`<g id="u${i}">${`<use href="#u${i - 1}"/>`.repeat(10)}</g>`);
    const text = hole({
      layers: layer('Art', `<defs>${levels.join('')}</defs><use href="#u12"/>`),
    });
    const svg = sanitize(text);
    expect(svg).toContain('<use href="#u1"/>');
    expect(svg).not.toContain('<use href="#u12"/>');
    expect(errorCodes(load(text))).toContain('RENDER_BUDGET_EXCEEDED');
    // A clone of its own ancestor is a cycle: removed.
    expect(art('<g id="loop"><use href="#loop"/></g>')).not.toContain('<use');
  });

  test('is idempotent', () => {
    for (const file of readdirSync(classic).filter((f) => f.endsWith('.svg'))) {
      const once = sanitize(readFileSync(new URL(file, classic)));
      expect(sanitize(once)).toBe(once);
    }
  });

  test('reports nothing for the built-in holes and keeps their artwork', () => {
    for (const file of readdirSync(classic).filter((f) => f.endsWith('.svg'))) {
      const bytes = readFileSync(new URL(file, classic));
      expect(load(bytes).warnings).toEqual([]);
      const svg = sanitize(bytes);
      expect(svg).toMatch(/<pattern [^>]*id="patternStripes/);
      expect(svg).toMatch(/<filter/);
      expect(svg).toMatch(/url\(#/);
    }
  });

  test('throws a LevelSanitizeError with a code when the file cannot be read', () => {
    expect(() => sanitize('<svg')).toThrow(LevelSanitizeError);
    expect(() => sanitize('<svg')).toThrow(expect.objectContaining({ code: 'XML_MALFORMED' }));
    expect(() => sanitize('<html xmlns="http://www.w3.org/1999/xhtml"/>')).toThrow(
      expect.objectContaining({ code: 'NOT_SVG' }),
    );
    expect(() => sanitizeSvg(hole(), {})).toThrow(TypeError);
  });

  test('throws nothing but a LevelSanitizeError: a failure inside it is INTERNAL_ERROR', () => {
    // A parser whose document breaks on the walk stands in for any bug below sanitizeSvg.
    const broken = (text) => {
      const doc = parseXml(text);
      Object.defineProperty(doc.documentElement, 'attributes', {
        get() {
          throw new RangeError('Maximum call stack size exceeded');
        },
      });
      return doc;
    };
    let thrown;
    try {
      sanitizeSvg(hole(), { parseXml: broken });
    } catch (err) {
      thrown = err;
    }
    expect(thrown).toBeInstanceOf(LevelSanitizeError);
    expect(thrown).toMatchObject({
      code: 'INTERNAL_ERROR',
      message: expect.stringMatching(/The sanitizer failed: "Maximum call stack size exceeded"/),
    });
  });
});

describe('whatever goes in, only allowlisted markup comes out', () => {
  const nasty = [
    '<script>alert(1)</script>',
    '<svg:script xmlns:svg="http://www.w3.org/2000/svg">alert(1)</svg:script>',
    '<rect onload="alert(1)" width="1" height="1"/>',
    '<a xlink:href="javascript:alert(1)"><circle r="1"/></a>',
    '<image href="https://evil.example/x.png"/>',
    '<use href="data:image/svg+xml,&lt;svg onload=alert(1)&gt;"/>',
    '<foreignObject><iframe xmlns="http://www.w3.org/1999/xhtml" src="javascript:alert(1)"/></foreignObject>',
    '<set attributeName="onmouseover" to="alert(1)"/>',
    '<animate attributeName="href" to="javascript:alert(1)"/>',
    '<animate attributeName="fill" to="url(https://evil.example/#x)"/>',
    '<rect width="1" height="1" style="behavior:url(x.htc);fill:expression(alert(1))"/>',
    '<rect width="1" height="1" fill="javascript:alert(1)"/>',
    '<style>rect{fill:red} @font-face{src:url(https://evil.example/f.woff)} * {background-image:image-set("https://evil.example/a.png" 1x)}</style>',
    '<style>&lt;/style&gt;&lt;script&gt;alert(1)&lt;/script&gt;</style>',
    '<feImage href="https://evil.example/x.png"/>',
    '<iframe src="https://evil.example"/>',
    '<embed src="https://evil.example"/>',
    '<textPath href="https://evil.example/#p">x</textPath>',
    '<linearGradient id="lg" href="https://evil.example/#g"/>',
    '<mpath href="javascript:alert(1)"/>',
  ];

  test.each(nasty)('%s', (content) => {
    const text = hole({ layers: layer('Art', content) });
    const level = load(text);
    expect(level.ok).toBe(true);
    const svg = sanitize(text);
    const { elements, attributes } = inventory(svg);
    for (const name of elements)
      expect(['script', 'foreignObject', 'iframe', 'embed', 'feImage', 'a']).not.toContain(name);
    for (const { name, value } of attributes.filter((a) => a.name !== 'xmlns')) {
      expect(name).not.toMatch(/^on/i);
      if (name === 'href' || name.endsWith(':href'))
        expect(value).toMatch(/^(#|data:image\/(png|jpe?g|gif|webp);)/);
      expect(value).not.toMatch(/javascript:|expression\(|https?:/i);
    }
    expect(svg).not.toMatch(/javascript:|evil\.example|alert\(1\)(?!<\/title>)/);
  });
});

describe('attribute values that are not CSS (points, values of a geometry animation...)', () => {
  test.each([
    ['10', 'ok'],
    ['#ff0000', 'ok'],
    ['url(#lg1)', 'ok'],
    ["url('#lg1')", 'ok'],
    ['url(#a', 'ok'], // an unclosed url() is still one url token, to #a
    ['rgb(1, 2, 3)', 'ok'],
    ['url(https://evil.example/p.svg#g)', 'external'],
    ['URL( "https://evil.example/p.svg#g" )', 'external'],
    ['url(#a) url(x.svg)', 'external'],
    ['url("#a" x)', 'external'],
    ['url(a"b)', 'external'], // a bad url
    ['image-set("a.png" 1x)', 'external'],
    ['-WEBKIT-image-set("a.png" 1x)', 'external'],
    ['src("a.png")', 'external'],
    ['expression(alert(1))', 'unsafe'],
    ['JavaScript:alert(1)', 'unsafe'],
    ['-MOZ-BINDING', 'unsafe'],
    ['behavior: x', 'unsafe'],
    ['@import', 'unsafe'],
    ['a\\62 c', 'unsafe'],
    ['<b>', 'unsafe'],
  ])('%s is %s', (value, verdict) => {
    expect(checkValue(value)).toBe(verdict);
  });

  test('are read in one linear pass (a value of 30,000 unclosed url( is no longer quadratic)', () => {
    expect(checkValue('url('.repeat(30000))).toBe('external');
    expect(checkValue(`${'(a '.repeat(30000)}`)).toBe('ok');
  });
});

describe('style sheets', () => {
  test('keep style rules, @media and @keyframes, with allowed declarations only', () => {
    const { css, report } = sanitizeStyleSheet(
      '/* c */ .wall, #a > b:hover { stroke: #333; stroke-width: 2px; transform: scale(2) } @media (max-width: 600px) { .x { fill: red } } @keyframes spin { from { opacity: 0 } 50% { opacity: 1 } } @font-face { font-family: X; src: url(x.woff) } @import "x.css"; @charset "utf-8";',
    );
    expect(css).toBe(
      '.wall, #a > b:hover{stroke:#333;stroke-width:2px}@media (max-width: 600px){.x{fill:red}}@keyframes spin{from{opacity:0}50%{opacity:1}}',
    );
    expect(report).toEqual({ imports: 1, external: 1, unsafe: 0, rules: 1, effects: 0 });
  });

  test('read escapes as CSS does, and drop rules with selectors that are not allowed', () => {
    // "@\69mport" is @import to a browser, so it is one here: dropped as one, the rest kept.
    expect(sanitizeStyleSheet('@\\69mport "x.css"; rect{fill:red}')).toMatchObject({
      css: 'rect{fill:red}',
      report: { imports: 1 },
    });
    expect(
      sanitizeStyleSheet('rect{fill:red} a[href^="javascript"]{fill:red} @x {} b{fill:blue}').css,
    ).toBe("rect{fill:red}a[href^='javascript']{fill:red}b{fill:blue}");
    expect(sanitizeStyleSheet('x<y{fill:red}').css).toBe('');
  });

  test('run in linear time on a large sheet of tiny rules', () => {
    const big = 'a{}'.repeat(150000);
    expect(sanitizeStyleSheet(big).css).toBe('');
  });
});
