import { readFileSync } from 'node:fs';
import { CODES, sanitizeSvg } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { allSegments, errorCodes, hole, layer, load, warningCodes, WALLS } from './svg.js';
import { holePhysics } from '../../../shared/game/world.js';
import { createWorld, simulateShot } from '../../../shared/physics/index.js';

const fixture = (name) => readFileSync(new URL(`../../fixtures/levels/${name}`, import.meta.url));

describe('a valid hole', () => {
  const level = load(hole());

  test('loads with the exact shape of the level-check --json object plus settings', () => {
    expect(Object.keys(level)).toEqual([
      'ok',
      'name',
      'viewBox',
      'ball',
      'cup',
      'walls',
      'zones',
      'par',
      'errors',
      'warnings',
      'settings',
    ]);
    expect(level.ok).toBe(true);
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.name).toBe('Test hole');
    expect(level.viewBox).toEqual([0, 0, 400, 200]);
    expect(level.ball).toEqual({ x: 50, y: 100, r: 5 });
    expect(level.cup).toEqual({ x: 350, y: 100, r: 8 });
    expect(level.par).toBeNull();
    expect(level.settings).toEqual({});
  });

  test('turns a rectangle wall into its four sides, keeping the element id', () => {
    expect(level.walls).toEqual([
      {
        id: 'border',
        segments: [
          [10, 10, 390, 10],
          [390, 10, 390, 190],
          [390, 190, 10, 190],
          [10, 190, 10, 10],
        ],
      },
    ]);
  });

  test('accepts the file as bytes (Buffer and Uint8Array) with the same result', () => {
    const text = hole();
    expect(load(Buffer.from(text, 'utf8'))).toEqual(level);
    expect(load(new TextEncoder().encode(text))).toEqual(level);
  });

  test('never throws, even for input that is not text', () => {
    for (const input of [null, undefined, 42, {}, [], true]) {
      const bad = load(input);
      expect(bad.ok).toBe(false);
      expect(errorCodes(bad)).toEqual(['INPUT_NOT_TEXT']);
    }
  });

  test('requires an injected parseXml', async () => {
    const { loadLevel } = await import('../../../shared/level/index.js');
    expect(() => loadLevel(hole(), {})).toThrow(/parseXml/);
  });
});

describe('layers', () => {
  test('are matched by inkscape:label through the namespace URI, whatever the prefix', () => {
    const text = hole({ walls: null })
      .replace('<svg ', '<svg xmlns:ink="http://www.inkscape.org/namespaces/inkscape" ')
      .replace(
        '</svg>',
        '<g ink:groupmode="layer" ink:label="walls"><rect id="w" x="10" y="10" width="380" height="180"/></g></svg>',
      );
    const level = load(text);
    expect(level.ok).toBe(true);
    expect(level.walls.map((w) => w.id)).toEqual(['w']);
  });

  test('ignore a label attribute in another namespace', () => {
    const text = hole({ walls: null }).replace(
      '</svg>',
      '<g xmlns:x="urn:x" x:label="walls" inkscape:groupmode="layer" id="deco"><rect id="w" x="10" y="10" width="380" height="180"/></g></svg>',
    );
    expect(errorCodes(load(text))).toContain('LAYER_MISSING');
  });

  test('match labels trimmed and case-insensitively', () => {
    const text = hole()
      .replace('inkscape:label="walls"', 'inkscape:label="  WaLLs\t"')
      .replace('inkscape:label="tee"', 'inkscape:label="Tee"')
      .replace('inkscape:label="cup"', 'inkscape:label=" CUP "');
    expect(load(text).ok).toBe(true);
  });

  test('fall back to the <g> id in Plain SVG without Inkscape attributes', () => {
    const level = load(fixture('plain.svg'));
    expect(level.errors).toEqual([]);
    expect(level.ball).toEqual({ x: 60, y: 100, r: 6 });
    expect(level.cup).toEqual({ x: 330, y: 100, r: 10 });
    expect(level.walls.map((w) => w.id)).toEqual(['outer', 'walls/line[1]']);
    expect(level.zones).toEqual([
      {
        kind: 'sand',
        id: 'bunker',
        polygon: [
          [180, 40],
          [220, 40],
          [220, 70],
          [180, 70],
        ],
      },
    ]);
  });

  test('count a sublayer of walls as walls, whatever its name: decoration has its own layer', () => {
    const walls = `<rect id="border" x="10" y="10" width="380" height="180"/>${layer('flowers', '<circle id="f" cx="200" cy="30" r="4"/>')}`;
    const level = load(hole({ walls }));
    expect(level.ok).toBe(true);
    expect(level.walls.map((w) => w.id)).toEqual(['border', 'f']);
  });

  test('find gameplay sublayers inside decoration layers, with the parent transform', () => {
    const inner = layer('walls', '<rect id="border" x="0" y="0" width="380" height="180"/>');
    const level = load(
      hole({ walls: null, layers: layer('Course', inner, 'transform="translate(10,10)"') }),
    );
    expect(level.ok).toBe(true);
    expect(allSegments(level)[0]).toEqual([10, 10, 390, 10]);
  });

  test('report a missing walls, tee or cup layer, listing the layers that exist', () => {
    const level = load(hole({ walls: null, layers: layer('Background', '') }));
    expect(level.ok).toBe(false);
    const missing = level.errors.find((e) => e.code === 'LAYER_MISSING');
    expect(missing.message).toMatch(/no layer named "walls"/);
    expect(missing.message).toMatch(/Layers found: "tee", "cup", "Background"/);
    expect(missing.message).toMatch(/Fix: Add the layer \(Layer > Add Layer/);
    expect(errorCodes(load(hole({ tee: null })))).toEqual(['LAYER_MISSING']);
    expect(errorCodes(load(hole({ cup: null })))).toEqual(['LAYER_MISSING']);
  });

  test('treat sand and water as optional', () => {
    expect(load(hole()).zones).toEqual([]);
  });

  test('combine duplicate gameplay layers with a warning', () => {
    const extra = layer(
      'walls',
      '<line id="extra" x1="200" y1="10" x2="200" y2="60"/>',
      'id="layer-walls-2"',
    );
    const level = load(hole({ layers: extra }));
    expect(level.ok).toBe(true);
    expect(level.walls.map((w) => w.id)).toEqual(['border', 'extra']);
    expect(level.warnings.find((w) => w.code === 'LAYER_DUPLICATE')).toMatchObject({
      element: 'layer-walls-2',
    });
  });

  test('warn when a decoration layer name looks like a misspelt gameplay layer', () => {
    const level = load(hole({ layers: layer('Wals', '', 'id="oops"') }));
    expect(level.warnings).toContainEqual(
      expect.objectContaining({ code: 'LAYER_NAME_SUSPICIOUS', element: 'oops' }),
    );
    expect(warningCodes(load(hole({ layers: layer('Background', '') })))).toEqual([]);
  });
});

describe('sublayers belong to their layer', () => {
  const POST = '<line id="post" x1="200" y1="10" x2="200" y2="60"/>';

  test('walls sorted into sublayers (walls > outer, inner) are walls, with no other problem', () => {
    const walls = layer('outer', WALLS, 'id="outer"') + layer('inner', POST, 'id="inner"');
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.walls.map((w) => w.id)).toEqual(['border', 'post']);
  });

  test('water, sand and slopes sorted into sublayers are zones of their layer', () => {
    const layers =
      layer('water', layer('ponds', '<circle id="pond" cx="200" cy="60" r="15"/>')) +
      layer(
        'sand',
        layer('bunkers', '<rect id="bunker" x="150" y="130" width="40" height="30"/>'),
      ) +
      layer(
        'slopes',
        layer('ramps', '<rect id="ramp" data-slope="0 30" x="250" y="30" width="40" height="40"/>'),
      );
    const level = load(hole({ layers }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.zones.map((z) => [z.kind, z.id])).toEqual([
      ['water', 'pond'],
      ['sand', 'bunker'],
      ['slope', 'ramp'],
    ]);
  });

  test('the tee and the cup may sit in a sublayer of their layer', () => {
    const text = hole({ tee: layer('start', '<circle id="t" cx="50" cy="100" r="5"/>') });
    const level = load(text);
    expect(level.errors).toEqual([]);
    expect(level.ball).toEqual({ x: 50, y: 100, r: 5 });
  });

  test('a sublayer named for another role has that role, even inside a gameplay layer', () => {
    const walls = WALLS + layer('water', '<circle id="pond" cx="200" cy="60" r="15"/>', 'id="w"');
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.walls.map((w) => w.id)).toEqual(['border']);
    expect(level.zones.map((z) => [z.kind, z.id])).toEqual([['water', 'pond']]);
  });

  test('nested two deep: walls > outer > north holds walls, walls > outer > water holds water', () => {
    const walls = layer(
      'outer',
      layer('north', WALLS) + layer('water', '<circle id="pond" cx="200" cy="60" r="15"/>'),
    );
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.walls.map((w) => w.id)).toEqual(['border']);
    expect(level.zones.map((z) => [z.kind, z.id])).toEqual([['water', 'pond']]);
  });

  test('a sublayer named like its layer is no second layer of that name', () => {
    const level = load(hole({ walls: layer('Walls', WALLS) + layer('wall', POST) }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.walls.map((w) => w.id)).toEqual(['border', 'post']);
  });

  test('a misspelt sublayer inside a gameplay layer is part of it, with a warning', () => {
    const walls = WALLS + layer('watr', '<circle id="pond" cx="200" cy="60" r="15"/>', 'id="oops"');
    const level = load(hole({ walls }));
    expect(level.ok).toBe(true);
    expect(level.walls.map((w) => w.id)).toEqual(['border', 'pond']);
    expect(level.warnings).toEqual([
      expect.objectContaining({ code: 'LAYER_NAME_SUSPICIOUS', element: 'oops' }),
    ]);
    expect(level.warnings[0].message).toMatch(
      /^The layer "watr" is inside the "walls" layer, so it is part of it; did you mean "water"\? Fix: /,
    );
  });

  test('a hidden sublayer of a gameplay layer is hidden gameplay: one error, naming it', () => {
    const walls = WALLS + layer('inner', POST, 'id="inner" style="display:none"');
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'inner' }),
    ]);
    expect(level.errors[0].message).toMatch(
      /^The "inner" sublayer of "walls" is hidden \(display:none\); gameplay objects must be visible\./,
    );
    // Its objects are not reported once more, and the layer it empties is not "empty".
    const onlyHidden = load(hole({ walls: layer('all', WALLS, 'id="all" opacity="0"') }));
    expect(errorCodes(onlyHidden)).toEqual(['LAYER_HIDDEN']);
    const hiddenTee = load(
      hole({ tee: layer('start', '<circle cx="50" cy="100" r="5"/>', 'visibility="hidden"') }),
    );
    expect(errorCodes(hiddenTee)).toEqual(['LAYER_HIDDEN']);
  });

  test('a hidden sublayer named for a role is that layer hidden; in decoration, nothing', () => {
    const walls =
      WALLS + layer('water', '<circle cx="200" cy="60" r="15"/>', 'id="w" display="none"');
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'w' })]);
    expect(level.errors[0].message).toMatch(/^The "water" layer is hidden \(display:none\)/);
    const art = layer('Trees', layer('old', '<circle cx="1" cy="1" r="1"/>', 'display="none"'));
    expect(load(hole({ layers: art })).errors).toEqual([]);
  });

  test('a bad transform on a gameplay layer is reported once, not again for its sublayers', () => {
    const text = hole({ walls: layer('outer', WALLS) }).replace(
      'id="layer-walls"',
      'id="layer-walls" transform="oops"',
    );
    expect(load(text).errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_INVALID', element: 'layer-walls' }),
    ]);
    const own = load(hole({ walls: WALLS + layer('inner', POST, 'id="inner" transform="oops"') }));
    expect(own.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_INVALID', element: 'inner' }),
    ]);
  });

  test("the layer's data-restitution and data-kick reach the walls of its sublayers, the nearest first", () => {
    const walls =
      layer('outer', WALLS, 'data-kick="20"') +
      layer('bumpers', layer('round', POST, 'data-restitution="1.6"'));
    const text = hole({ walls }).replace(
      'id="layer-walls"',
      'id="layer-walls" data-restitution="1.2"',
    );
    const level = load(text);
    expect(level.errors).toEqual([]);
    expect(level.walls.map((w) => [w.id, w.restitution, w.kick])).toEqual([
      ['border', 1.2, 20],
      ['post', 1.6, undefined],
    ]);
  });

  test("a zone layer's data-slope and data-decel-multiplier reach its sublayers, and stop at another role", () => {
    const layers =
      layer(
        'slopes',
        layer('ramps', '<rect id="ramp" x="250" y="30" width="40" height="40"/>') +
          layer('water', '<circle id="pond" cx="200" cy="60" r="15"/>'),
        'data-slope="0 30"',
      ) +
      layer(
        'sand',
        layer(
          'bunkers',
          '<rect id="bunker" x="150" y="130" width="40" height="30"/>',
          'data-decel-multiplier="6"',
        ),
        'data-decel-multiplier="9"',
      );
    const level = load(hole({ layers }));
    expect(level.errors).toEqual([]);
    // The pond takes nothing from the slopes layer it sits in: no slope, no warning.
    expect(level.warnings).toEqual([]);
    expect(level.zones.map((z) => [z.kind, z.id, z.slope, z.decelMultiplier])).toEqual([
      ['slope', 'ramp', [0, 30], undefined],
      ['water', 'pond', undefined, undefined],
      ['sand', 'bunker', undefined, 6],
    ]);
  });
});

describe('hidden gameplay objects are errors', () => {
  test('a hidden gameplay layer (Inkscape writes display:none)', () => {
    const text = hole().replace('id="layer-tee"', 'id="layer-tee" style="display:none"');
    const level = load(text);
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'layer-tee' }),
    ]);
    expect(level.errors[0].message).toMatch(/"tee" layer is hidden \(display:none\)/);
  });

  test('a layer hidden by an ancestor group', () => {
    const inner = layer(
      'walls',
      '<rect id="border" x="10" y="10" width="380" height="180"/>',
      'id="w"',
    );
    const text = hole({ walls: null, layers: `<g id="outer" display="none">${inner}</g>` });
    expect(load(text).errors).toEqual([
      expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'w' }),
    ]);
  });

  test.each([
    ['style="display:none"', 'display:none'],
    ['style="opacity:0"', 'opacity:0'],
    ['opacity="0"', 'opacity:0'],
    ['visibility="hidden"', 'visibility:hidden'],
    ['style="visibility:collapse"', 'visibility:collapse'],
  ])('an object hidden by %s', (attrs, reason) => {
    const walls = `<rect id="border" x="10" y="10" width="380" height="180"/><line id="ghost" x1="200" y1="10" x2="200" y2="80" ${attrs}/>`;
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'OBJECT_HIDDEN', element: 'ghost' }),
    ]);
    expect(level.errors[0].message).toContain(reason);
  });

  test('but an object that makes itself visible inside a visibility:hidden group is fine', () => {
    const walls = `<g visibility="hidden"><rect id="border" x="10" y="10" width="380" height="180" visibility="visible"/></g>`;
    expect(load(hole({ walls })).ok).toBe(true);
  });

  test('and a style declaration beats the presentation attribute', () => {
    const walls = `<rect id="border" x="10" y="10" width="380" height="180" display="none" style="display:inline"/>`;
    expect(load(hole({ walls })).ok).toBe(true);
  });
});

describe('gameplay objects hidden by a style sheet are errors too', () => {
  const ghost = '<line id="ghost" class="thin dashed" x1="200" y1="10" x2="200" y2="80"/>';
  const walls = `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}${ghost}`;
  /** A hole whose <defs> hold the given style sheet (in CDATA, as Inkscape writes it). */
  const styled = (css, parts = {}) =>
    hole({ walls, ...parts, head: '' }).replace(
      '<title>',
      `<defs id="defs1"><style id="sheet">/*<![CDATA[*/ ${css} /*]]>*/</style></defs><title>`,
    );

  test.each([
    ['#ghost { display: none }', 'display:none, from the style rule "#ghost"'],
    ['.dashed{visibility:hidden}', 'visibility:hidden, from the style rule ".dashed"'],
    ['line.thin.dashed { opacity: 0 }', 'opacity:0, from the style rule "line.thin.dashed"'],
    ['circle, line { opacity: 0% !important }', 'opacity:0%, from the style rule "circle, line"'],
    ['@media screen { #ghost { display: none } }', 'display:none'],
    ['line { visibility: collapse }', 'visibility:collapse, from the style rule "line"'],
  ])('a rule %s hides the object it matches, named by its id', (css, reason) => {
    const level = load(styled(css));
    expect(level.ok).toBe(false);
    const hidden = level.errors.filter((e) => e.code === 'OBJECT_HIDDEN');
    expect(hidden.map((e) => e.element)).toContain(css.startsWith('circle') ? 'tee' : 'ghost');
    expect(hidden[0].message).toContain(reason);
    expect(hidden[0].message).toMatch(/Fix: /);
  });

  test('a rule can hide a whole layer, or every layer through the root', () => {
    const level = load(styled('#layer-cup { display: none }'));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'layer-cup' }),
    ]);
    expect(level.errors[0].message).toContain('display:none, from the style rule "#layer-cup"');
    const all = load(styled('svg { opacity: 0 }'));
    expect(errorCodes(all)).toEqual(['LAYER_HIDDEN', 'LAYER_HIDDEN', 'LAYER_HIDDEN']);
    expect(all.errors[0].message).toContain('opacity:0, from the style rule "svg" on "svg1"');
    const star = load(styled('* { visibility: collapse }'));
    expect(errorCodes(star)).toEqual(['LAYER_HIDDEN', 'LAYER_HIDDEN', 'LAYER_HIDDEN']);
  });

  test('rules that hide only decoration, or hide nothing, are fine', () => {
    const decoration = layer('flowers', '<circle id="rose" class="faded" cx="30" cy="30" r="3"/>');
    for (const css of [
      '#rose { display: none } .faded { opacity: 0 } text { visibility: hidden }',
      '#ghost { opacity: 0.5; display: inline } line { visibility: visible }',
      '#ghost { display: none; display: inline }',
      '#ghost { fill: red } g > line { stroke: blue }',
    ]) {
      const level = load(styled(css, { layers: decoration }));
      expect([css, level.errors]).toEqual([css, []]);
    }
  });

  test('the style attribute beats a rule, as in CSS', () => {
    const level = load(
      styled('#ghost { display: none }').replace('id="ghost"', 'id="ghost" style="display:inline"'),
    );
    expect(level.errors).toEqual([]);
  });

  test('rules are read as browsers read them: escapes, comments, case, bad strings', () => {
    for (const css of [
      '#gh\\6fst { display: none }',
      '#ghost { display: n\\6f ne }',
      '#ghost { display: /* x */ NONE }',
      '#ghost { opacity: 0e3 }',
      '#ghost { opacity: -1 }',
      '#ghost { display: none !important }',
      // A string ends at a newline (a bad string): the next line is a rule again.
      'text { font-family: "a\n } #ghost { display: none }',
      '@media all { @supports (display: grid) { #ghost { display: none } } }',
    ]) {
      const level = load(styled(css));
      expect([css, errorCodes(level)]).toEqual([css, ['OBJECT_HIDDEN']]);
    }
  });

  test('only what the sanitizer lets through counts: a declaration or rule it drops hides nothing', () => {
    for (const css of [
      // Values the checks could not judge are dropped, not guessed at.
      '#ghost { opacity: calc(0) }',
      '#ghost { display: var(--hide, none) }',
      '#ghost { display: nonsense }',
      // Nested rules are dropped.
      'g { #ghost { display: none } }',
      'g { & line { display: none } }',
      // A declaration hidden in a string on one line is no declaration.
      'text { font-family: "a; } #ghost { display: none }" }',
    ]) {
      const level = load(styled(css));
      expect([css, level.errors]).toEqual([css, []]);
      expect(sanitizeSvg(styled(css), { parseXml })).not.toMatch(/display:none|opacity:0[;}]/);
    }
  });

  test('a value the browser would reject cannot stand in for the one before it', () => {
    // "display:none; display:nonsense" hides in a browser, which ignores the second: the
    // sanitizer drops the second too, so the checks see the first.
    const level = load(styled('#ghost { display: none; display: nonsense }'));
    expect(errorCodes(level)).toEqual(['OBJECT_HIDDEN']);
    const own = load(
      hole({ walls }).replace('id="ghost"', 'id="ghost" style="display:none;display:nonsense"'),
    );
    expect(errorCodes(own)).toEqual(['OBJECT_HIDDEN']);
  });

  test('presentation attributes and animated values are read as the sanitizer keeps them', () => {
    const withGhost = (attrs) =>
      hole({ walls: walls.replace('id="ghost"', `id="ghost" ${attrs}`) });
    expect(errorCodes(load(withGhost('display="n\\6f ne"')))).toEqual(['OBJECT_HIDDEN']);
    // calc(0) would hide in a browser; the sanitizer drops it, so the artwork shows the wall.
    const calc = withGhost('opacity="calc(0)"');
    expect(load(calc).errors).toEqual([]);
    expect(sanitizeSvg(calc, { parseXml })).not.toContain('calc');
    const animated = hole({
      walls: walls.replace(
        'y2="80"/>',
        'y2="80"><animate attributeName="opacity" values="1;calc(0)" dur="1s"/></line>',
      ),
    });
    expect(animated).toContain('<animate');
    expect(load(animated).errors).toEqual([]);
    expect(sanitizeSvg(animated, { parseXml })).not.toContain('<animate');
  });

  test.each([
    'g > line { display: none }',
    '#layer-walls line { opacity: 0 }',
    'line[id="ghost"] { visibility: hidden }',
    'line:first-child, #x { display: none }',
    '@supports (display: grid) { line + line { opacity: 0 } }',
  ])('a hiding rule too complex to check, %s, is an error with a hint, never trusted', (css) => {
    const level = load(styled(css));
    expect(level.ok).toBe(false);
    const unchecked = level.errors.filter((e) => e.code === 'STYLE_RULE_UNCHECKED');
    expect(unchecked).toEqual([expect.objectContaining({ element: 'sheet' })]);
    expect(unchecked[0].message).toMatch(/too complex to check/);
    expect(unchecked[0].message).toMatch(/Fix: In Edit > XML Editor, open the <style> node/);
  });
});

describe('gameplay objects hidden by an animation are errors too (the sanitizer keeps them)', () => {
  const walls = (content) =>
    `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}${content}`;

  test.each([
    [
      '<line id="ghost" x1="200" y1="10" x2="200" y2="80"><animate attributeName="opacity" values="1;0;1" dur="2s" repeatCount="indefinite"/></line>',
      'an <animate> of opacity to 0',
    ],
    [
      '<line id="ghost" x1="200" y1="10" x2="200" y2="80"/><set href="#ghost" attributeName="display" to="none" begin="1s"/>',
      'a <set> of display to none',
    ],
    [
      '<g id="ghost"><line x1="200" y1="10" x2="200" y2="80"/><animate attributeName=" Visibility " to="hidden"/></g>',
      'an <animate> of visibility to hidden',
    ],
  ])('%s', (content, reason) => {
    const level = load(hole({ walls: walls(content) }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'OBJECT_HIDDEN', element: 'ghost' }),
    ]);
    expect(level.errors[0].message).toContain(`is hidden (${reason})`);
    expect(level.errors[0].message).toMatch(/an animation hides it, delete that/);
  });

  test('an animation of a layer or of the whole drawing hides the layers', () => {
    const text = hole().replace(
      '<title>',
      '<set href="#layer-cup" attributeName="opacity" to="0%"/><title>',
    );
    expect(load(text).errors).toEqual([
      expect.objectContaining({ code: 'LAYER_HIDDEN', element: 'layer-cup' }),
    ]);
    const all = hole().replace('<title>', '<animate attributeName="display" to="none"/><title>');
    expect(errorCodes(load(all))).toEqual(['LAYER_HIDDEN', 'LAYER_HIDDEN', 'LAYER_HIDDEN']);
  });

  test('animations that keep an object visible, or target decoration, are fine', () => {
    const decoration = layer('flowers', '<circle id="rose" cx="30" cy="30" r="3"/>');
    for (const content of [
      '<line id="w" x1="200" y1="10" x2="200" y2="80"><animate attributeName="opacity" values="1;0.5" dur="2s"/></line>',
      '<line id="w" x1="200" y1="10" x2="200" y2="80"><animate attributeName="stroke-opacity" to="0"/></line>',
      '<set href="#rose" attributeName="display" to="none"/>',
      '<set href="#nowhere" attributeName="display" to="none"/>',
    ]) {
      const level = load(hole({ walls: walls(content), layers: decoration }));
      expect([content, level.errors]).toEqual([content, []]);
    }
  });
});

describe('elements in gameplay layers', () => {
  test.each([
    ['<text id="t" x="100" y="100">Hi</text>', 'TEXT_IN_GAMEPLAY', /Path > Object to Path/],
    ['<flowRoot id="t"/>', 'TEXT_IN_GAMEPLAY', /Path > Object to Path/],
    ['<use id="t" href="#border"/>', 'CLONE_IN_GAMEPLAY', /Edit > Clone > Unlink Clone/],
    [
      '<image id="t" href="data:image/png;base64,AAAA" width="5" height="5"/>',
      'IMAGE_IN_GAMEPLAY',
      /Trace Bitmap/,
    ],
    ['<foreignObject id="t"/>', 'UNSUPPORTED_ELEMENT', /decoration layer/],
    ['<switch id="t"/>', 'UNSUPPORTED_ELEMENT', /decoration layer/],
  ])('%s is rejected with a hint', (element, code, hint) => {
    const level = load(
      hole({ walls: `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}${element}` }),
    );
    expect(level.errors).toEqual([expect.objectContaining({ code, element: 't' })]);
    expect(level.errors[0].message).toMatch(hint);
  });

  test('at most 50 problems of one code are listed, and one more says how many were left out', () => {
    const texts = Array.from({ length: 120 }, (_, i) => `<text id="t${i}" x="9" y="9">x</text>`);
    const clones = Array.from({ length: 3 }, (_, i) => `<use id="u${i}" href="#border"/>`);
    const level = load(hole({ walls: `${WALLS_OK}${texts.join('')}${clones.join('')}` }));
    const text = level.errors.filter((e) => e.code === 'TEXT_IN_GAMEPLAY');
    expect(text).toHaveLength(51);
    expect(text.slice(0, 50).map((e) => e.element)).toEqual(
      texts.slice(0, 50).map((_, i) => `t${i}`),
    );
    expect(text[50]).toMatchObject({ element: null });
    expect(text[50].message).toMatch(
      /^70 more TEXT_IN_GAMEPLAY problems .* are not listed\. Fix: /,
    );
    // One over the cap is counted in the singular.
    const one = load(hole({ walls: `${WALLS_OK}${texts.slice(0, 51).join('')}` }));
    expect(one.errors.at(-1).message).toMatch(
      /^1 more TEXT_IN_GAMEPLAY problem like the ones above is not listed\. Fix: /,
    );
    // Other codes are not crowded out.
    expect(level.errors.filter((e) => e.code === 'CLONE_IN_GAMEPLAY')).toHaveLength(3);
  });

  test('text, clones and images are fine in decoration layers', () => {
    const deco = layer(
      'Art',
      '<text x="5" y="5">Hole 1</text><use href="#border"/><image href="x.png"/>',
    );
    expect(errorCodes(load(hole({ layers: deco })))).toEqual([]);
  });

  test('defs, metadata and editor data inside gameplay layers are ignored', () => {
    const walls = `<defs><circle id="d" r="3"/></defs><title>x</title><rect id="border" x="10" y="10" width="380" height="180"/><sodipodi:namedview/>`;
    expect(load(hole({ walls })).walls.map((w) => w.id)).toEqual(['border']);
  });

  test('groups inside gameplay layers are walked, with their transforms', () => {
    const walls = `<g transform="translate(10,10)"><g transform="scale(2)"><rect id="border" x="0" y="0" width="190" height="90"/></g></g>`;
    expect(allSegments(load(hole({ walls })))).toEqual([
      [10, 10, 390, 10],
      [390, 10, 390, 190],
      [390, 190, 10, 190],
      [10, 190, 10, 10],
    ]);
  });
});

describe('the tee and the cup', () => {
  test('the tee circle gives the start and the ball radius, after transforms', () => {
    const tee =
      '<g transform="translate(20,0) rotate(90 50 100)"><circle id="tee" cx="50" cy="100" r="2.5" transform="scale(2)" /></g>';
    const level = load(hole({ tee: tee.replace('cx="50" cy="100"', 'cx="25" cy="50"') }));
    expect(level.errors).toEqual([]);
    expect(level.ball).toEqual({ x: 70, y: 100, r: 5 });
  });

  test('an ellipse with equal radii and an old Inkscape arc path count as circles', () => {
    expect(load(hole({ tee: '<ellipse id="tee" cx="50" cy="100" rx="5" ry="5"/>' })).ball).toEqual({
      x: 50,
      y: 100,
      r: 5,
    });
    const arc =
      '<path id="tee" sodipodi:type="arc" sodipodi:cx="50" sodipodi:cy="100" sodipodi:rx="5" sodipodi:ry="5" d="m 55,100 a 5,5 0 1 1 -10,0 5,5 0 1 1 10,0 z"/>';
    expect(load(hole({ tee: arc })).ball).toEqual({ x: 50, y: 100, r: 5 });
  });

  test('circle lengths may carry absolute units', () => {
    const level = load(hole({ tee: '<circle id="tee" cx="50px" cy="100" r="1mm"/>' }));
    expect(level.ball.r).toBeCloseTo(96 / 25.4, 6);
  });

  test.each([
    ['<rect id="t" x="45" y="95" width="10" height="10"/>', 'CIRCLE_REQUIRED'],
    ['<ellipse id="t" cx="50" cy="100" rx="5" ry="3"/>', 'CIRCLE_REQUIRED'],
    ['<circle id="t" cx="50" cy="100" r="5" transform="scale(2,1)"/>', 'CIRCLE_DISTORTED'],
    ['<circle id="t" cx="50" cy="100" r="5" transform="skewX(10)"/>', 'CIRCLE_DISTORTED'],
    ['<circle id="t" cx="50" cy="100" r="0"/>', 'SHAPE_DEGENERATE'],
    ['<circle id="t" cx="50" cy="100" r="5%"/>', 'UNIT_UNSUPPORTED'],
    ['<circle id="t" cx="fifty" cy="100" r="5"/>', 'NUMBER_INVALID'],
  ])('%s in the tee layer is %s', (tee, code) => {
    const level = load(hole({ tee }));
    expect(level.errors).toEqual([expect.objectContaining({ code, element: 't' })]);
    expect(level.ball).toBeNull();
  });

  test('exactly one circle per layer', () => {
    const level = load(
      hole({
        cup: `${'<circle id="c1" cx="350" cy="100" r="8"/>'}<circle id="c2" cx="300" cy="100" r="8"/>`,
      }),
    );
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'CIRCLE_MULTIPLE', element: 'c2' }),
    ]);
    expect(errorCodes(load(hole({ cup: '' })))).toEqual(['LAYER_EMPTY']);
  });
});

describe('placement', () => {
  test('the tee and the cup must lie inside the viewBox', () => {
    const level = load(hole({ tee: '<circle id="tee" cx="3" cy="100" r="5"/>' }));
    expect(errorCodes(level)).toContain('OUTSIDE_VIEWBOX');
    expect(level.errors.find((e) => e.code === 'OUTSIDE_VIEWBOX').element).toBe('tee');
  });

  test('and must not overlap a wall', () => {
    const walls = `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}<line id="fence" x1="354" y1="10" x2="354" y2="150"/>`;
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'OVERLAPS_WALL', element: 'cup' }),
    ]);
    expect(level.errors[0].message).toMatch(/overlaps the wall "fence"/);
    expect(
      load(hole({ tee: '<circle id="tee" cx="14" cy="100" r="5"/>' })).errors[0],
    ).toMatchObject({
      code: 'OVERLAPS_WALL',
      element: 'tee',
    });
  });

  test('the cup must be larger than the ball', () => {
    const level = load(hole({ cup: '<circle id="cup" cx="350" cy="100" r="5"/>' }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'CUP_TOO_SMALL', element: 'cup' }),
    ]);
  });

  test('the tee and the cup must not overlap', () => {
    const level = load(hole({ cup: '<circle id="cup" cx="60" cy="100" r="8"/>' }));
    expect(errorCodes(level)).toEqual(['TEE_ON_CUP']);
  });

  test('neither may sit in water', () => {
    const water = layer('water', '<circle id="lake" cx="350" cy="100" r="30"/>');
    const level = load(hole({ layers: water }));
    expect(level.errors).toEqual([expect.objectContaining({ code: 'IN_WATER', element: 'cup' })]);
  });

  test('a gap in the walls that lets the ball off the page is a warning', () => {
    const walls = '<polyline id="u" points="10,10 10,190 390,190 390,10"/>';
    const level = load(hole({ walls }));
    expect(level.ok).toBe(true);
    expect(level.warnings).toEqual([expect.objectContaining({ code: 'COURSE_OPEN' })]);
  });

  test('a gap narrower than the ball is no gap', () => {
    const walls = '<polyline id="u" points="10,15 10,190 390,190 390,10 15,10"/>';
    expect(warningCodes(load(hole({ walls })))).toEqual([]);
  });

  test('a cup walled off from the tee is an error: the hole cannot be finished', () => {
    const walls = `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}<line id="dam" x1="300" y1="10" x2="300" y2="190"/>`;
    const level = load(hole({ walls }));
    expect(level.ok).toBe(false);
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'CUP_UNREACHABLE', element: 'cup' }),
    ]);
    expect(level.warnings).toEqual([]);
    // A gap in the dam wider than the ball opens the way; one narrower keeps it closed.
    const gap = (w) =>
      `<rect id="border" x="10" y="10" width="380" height="180"/><line id="dam1" x1="300" y1="10" x2="300" y2="${100 - w / 2}"/><line id="dam2" x1="300" y1="${100 + w / 2}" x2="300" y2="190"/>`;
    expect(load(hole({ walls: gap(14) })).errors).toEqual([]);
    expect(errorCodes(load(hole({ walls: gap(8) })))).toEqual(['CUP_UNREACHABLE']);
  });

  test('water is no way out and no way in', () => {
    // The right side of the box is open, but a pond fills the opening.
    const walls = '<polyline id="u" points="390,60 390,10 10,10 10,190 390,190 390,140"/>';
    const pond = layer('water', '<rect id="pond" x="370" y="50" width="40" height="100"/>');
    const level = load(hole({ walls, layers: pond }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    // A moat all around the cup, drawn as four overlapping pieces.
    const moat = layer(
      'water',
      ['300,60 80,20', '300,120 80,20', '300,60 20,80', '360,60 20,80']
        .map((r, k) => {
          const [[x, y], [w, h]] = r.split(' ').map((p) => p.split(','));
          return `<rect id="moat${k}" x="${x}" y="${y}" width="${w}" height="${h}"/>`;
        })
        .join(''),
    );
    const moated = load(hole({ layers: moat }));
    expect(errorCodes(moated)).toEqual(['CUP_UNREACHABLE']);
    expect(moated.warnings).toEqual([]);
  });

  test('when the checker cannot tell, it says so, and claims nothing', () => {
    // A gap within a hair of the ball's diameter (10).
    const walls = '<polyline id="u" points="390,105.01 390,190 10,190 10,10 390,10 390,94.99"/>';
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([
      expect.objectContaining({ code: 'REACH_UNCHECKED', element: null }),
    ]);
    expect(level.warnings[0].message).toMatch(
      /could not tell whether the ball can roll off the page: a gap or passage is within about 1\.6 units of the ball's width \(10\)/,
    );
    // Walls far too long to check in time (16000 segments across the page, clear of the tee
    // and the cup): the same warning, with the reason.
    const lines = Array.from(
      { length: 800 },
      (_, i) =>
        `<polyline fill="none" points="${Array.from({ length: 11 }, (_, k) => (k % 2 ? `390,${188 - (i % 30)}` : `10,${125 + (i % 30)}`)).join(' ')}"/>`,
    ).join('');
    const long = load(
      hole({ walls: `<rect id="border" x="10" y="10" width="380" height="180"/>${lines}` }),
    );
    expect(long.errors).toEqual([]);
    expect(long.warnings).toEqual([
      expect.objectContaining({ code: 'REACH_UNCHECKED', element: null }),
    ]);
    expect(long.warnings[0].message).toMatch(
      /could not tell whether the ball can roll off the page, nor whether it can reach the cup: the walls \(8004 segments, \d+ ball radii long\) or the page \(80 × 40 ball radii\) are too large/,
    );
  });
});

describe('walls', () => {
  test('collinear chains merge, zero-length pieces are dropped, ids are kept per element', () => {
    const walls = `<path id="a" d="M 10 10 L 100 10 L 100 10 L 200 10 h 100 50 40 V 190 H 10 z"/><line id="dot" x1="5" y1="5" x2="5" y2="5"/>`;
    const level = load(hole({ walls }));
    expect(level.walls).toEqual([
      {
        id: 'a',
        segments: [
          [10, 10, 390, 10],
          [390, 10, 390, 190],
          [390, 190, 10, 190],
          [10, 190, 10, 10],
        ],
      },
    ]);
    expect(level.warnings).toEqual([
      expect.objectContaining({ code: 'SHAPE_DEGENERATE', element: 'dot' }),
    ]);
  });

  test('a closed outline drawn from the middle of a side still has one segment per side', () => {
    const walls = '<polygon id="p" points="200,10 390,10 390,190 10,190 10,10"/>';
    expect(load(hole({ walls })).walls[0].segments).toEqual([
      [390, 10, 390, 190],
      [390, 190, 10, 190],
      [10, 190, 10, 10],
      [10, 10, 390, 10],
    ]);
  });

  test('a reversal is not merged: it is two segments', () => {
    const walls = `${'<rect id="border" x="10" y="10" width="380" height="180"/>'}<polyline id="spike" points="200,190 200,120 200,150"/>`;
    expect(load(hole({ walls })).walls[1].segments).toEqual([
      [200, 190, 200, 120],
      [200, 120, 200, 150],
    ]);
  });

  test('elements without an id get a name that cannot clash with an id', () => {
    const walls =
      '<rect x="10" y="10" width="380" height="180"/><line x1="200" y1="10" x2="200" y2="50"/><line x1="250" y1="10" x2="250" y2="50"/>';
    expect(load(hole({ walls })).walls.map((w) => w.id)).toEqual([
      'walls/rect[1]',
      'walls/line[1]',
      'walls/line[2]',
    ]);
  });

  test('errors about elements without an id describe them instead', () => {
    const walls = `${WALLS_OK}<line x1="200" y1="10" x2="200" y2="50" style="display:none"/>`;
    const error = load(hole({ walls })).errors[0];
    expect(error).toMatchObject({ code: 'OBJECT_HIDDEN', element: null });
    expect(error.message).toMatch(/the 1st line without an id in layer "walls"/i);
  });

  test('rect corners follow SVG 2: rx alone rounds both ways, and is clamped to half the size', () => {
    const one = load(
      hole({ walls: '<rect id="r" x="10" y="10" width="380" height="180" rx="20"/>' }),
    );
    const both = load(
      hole({ walls: '<rect id="r" x="10" y="10" width="380" height="180" rx="20" ry="20"/>' }),
    );
    expect(one.walls).toEqual(both.walls);
    const clamped = load(
      hole({ walls: '<rect id="r" x="10" y="10" width="380" height="180" rx="500" ry="500"/>' }),
    );
    const ellipse = load(hole({ walls: '<ellipse id="r" cx="200" cy="100" rx="190" ry="90"/>' }));
    const xs = allSegments(clamped).flatMap((s) => [s[0], s[2]]);
    expect(Math.min(...xs)).toBeCloseTo(10, 6);
    expect(Math.max(...xs)).toBeCloseTo(390, 6);
    expect(allSegments(ellipse).length).toBeGreaterThan(16);
  });

  test('every segment is finite and inside the page it was drawn on', () => {
    const level = load(hole({ walls: '<circle id="c" cx="200" cy="100" r="95"/>' }));
    for (const s of allSegments(level)) {
      for (const v of s) expect(Number.isFinite(v)).toBe(true);
    }
  });

  test('an empty walls layer is an error', () => {
    expect(errorCodes(load(hole({ walls: '' })))).toEqual(['LAYER_EMPTY']);
  });

  test('too many segments after flattening is an error', () => {
    const level = load(hole(), { limits: { maxSegments: 3 } });
    expect(errorCodes(level)).toEqual(['TOO_MANY_SEGMENTS']);
  });
});

const WALLS_OK = '<rect id="border" x="10" y="10" width="380" height="180"/>';

describe('zones', () => {
  test('closed shapes become polygons with their kind and id', () => {
    const sand = layer('sand', '<rect id="s" x="100" y="20" width="40" height="30"/>');
    const water = layer('water', '<path id="w" d="m 200,150 40,0 0,20 -40,0 z"/>');
    const level = load(hole({ layers: sand + water }));
    expect(level.errors).toEqual([]);
    expect(level.zones).toEqual([
      {
        kind: 'sand',
        id: 's',
        polygon: [
          [100, 20],
          [140, 20],
          [140, 50],
          [100, 50],
        ],
      },
      {
        kind: 'water',
        id: 'w',
        polygon: [
          [200, 150],
          [240, 150],
          [240, 170],
          [200, 170],
        ],
      },
    ]);
  });

  test('a slope shape carries its pull, data-slope="gx gy" in ball radii per s², itself or by its group', () => {
    const slopes = layer(
      'slopes',
      '<rect id="hill" data-slope="0 60" x="100" y="20" width="80" height="60"/>' +
        '<g data-slope="-30 40"><rect id="bank" x="200" y="20" width="40" height="30"/></g>',
    );
    const level = load(hole({ layers: slopes }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.zones.map((z) => [z.kind, z.id, z.slope])).toEqual([
      ['slope', 'hill', [0, 60]],
      ['slope', 'bank', [-30, 40]],
    ]);
    // The world pulls in scene units (times the ball's radius), and the ball curves down it.
    const { world, tee } = holePhysics(level);
    const r = level.ball.r;
    expect(world.zones[0].g).toEqual([0, 60 * r]);
    expect(world.zones[1].g).toEqual([-30 * r, 40 * r]);
    expect(createWorld(world).slope).not.toBeNull();
    expect(tee).toEqual({ x: level.ball.x, y: level.ball.y });
  });

  test('a slope without data-slope, or a bad one, is an error naming the shape; on sand a warning', () => {
    const slope = (attrs) =>
      load(
        hole({
          layers: layer(
            'slopes',
            `<rect id="hill" ${attrs} x="100" y="20" width="40" height="30"/>`,
          ),
        }),
      );
    const missing = slope('');
    expect(errorCodes(missing)).toEqual(['SLOPE_MISSING']);
    expect(missing.errors[0].message).toMatch(/hill/);
    expect(missing.errors[0].message).toMatch(/data-slope="gx gy"/);
    for (const [value, code] of [
      ['"60"', 'SETTING_INVALID'],
      ['"0 x"', 'SETTING_INVALID'],
      ['"0 0"', 'SETTING_OUT_OF_RANGE'],
      ['"300 300"', 'SETTING_OUT_OF_RANGE'],
    ]) {
      const bad = slope(`data-slope=${value}`);
      expect(errorCodes(bad)).toEqual([code]);
      expect(bad.errors[0].message).toMatch(/data-slope of .*hill/);
    }
    const onSand = load(
      hole({
        layers: layer(
          'sand',
          '<rect id="bunker" data-slope="0 60" x="100" y="20" width="40" height="30"/>',
        ),
      }),
    );
    expect(onSand.errors).toEqual([]);
    expect(warningCodes(onSand)).toEqual(['SETTING_UNKNOWN']);
    expect(onSand.zones[0].slope).toBeUndefined();
  });

  test('a sand shape sets its own multiplier of the deceleration, itself or by its group', () => {
    const sand = layer(
      'sand',
      '<rect id="own" data-decel-multiplier="6" x="100" y="20" width="40" height="30"/>' +
        '<g data-decel-multiplier="2.5"><rect id="grouped" x="200" y="20" width="40" height="30"/></g>' +
        '<rect id="plain" x="300" y="20" width="40" height="30"/>',
      'data-decel-multiplier="9"',
    );
    const level = load(hole({ layers: sand }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.zones.map((z) => [z.id, z.decelMultiplier])).toEqual([
      ['own', 6],
      ['grouped', 2.5],
      ['plain', 9],
    ]);
    // Without the attribute anywhere the zone has no such key (the game's default applies).
    const bare = load(
      hole({ layers: layer('sand', '<rect id="s" x="1" y="1" width="9" height="9"/>') }),
    );
    expect(Object.keys(bare.zones[0])).toEqual(['kind', 'id', 'polygon']);
  });

  test('a bad sand multiplier is an error naming the shape; on water it is ignored with a warning', () => {
    const bad = (value) =>
      load(
        hole({
          layers: layer(
            'sand',
            `<rect id="bunker" data-decel-multiplier="${value}" x="100" y="20" width="40" height="30"/>`,
          ),
        }),
      );
    for (const [value, code] of [
      ['fast', 'SETTING_INVALID'],
      ['NaN', 'SETTING_INVALID'],
      ['0.5', 'SETTING_OUT_OF_RANGE'],
      ['51', 'SETTING_OUT_OF_RANGE'],
      ['1e999', 'SETTING_OUT_OF_RANGE'],
    ]) {
      const level = bad(value);
      expect(level.ok).toBe(false);
      expect(level.errors).toEqual([expect.objectContaining({ code, element: 'bunker' })]);
      expect(level.errors[0].message).toContain('data-decel-multiplier');
    }
    const water = load(
      hole({
        layers: layer(
          'water',
          '<rect id="pond" data-decel-multiplier="3" x="100" y="20" width="40" height="30"/>',
        ),
      }),
    );
    expect(water.ok).toBe(true);
    expect(water.warnings).toEqual([
      expect.objectContaining({ code: 'SETTING_UNKNOWN', element: 'pond' }),
    ]);
    expect(water.zones[0]).not.toHaveProperty('decelMultiplier');
  });

  test('a wall is a bumper with data-restitution and data-kick, on itself or its group', () => {
    const walls =
      WALLS +
      '<line id="bumper" data-restitution="1.6" data-kick="40" x1="150" y1="60" x2="250" y2="60"/>' +
      '<g data-kick="25"><line id="kicker" x1="150" y1="140" x2="250" y2="140"/></g>';
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([]);
    expect(level.walls.map((w) => [w.id, w.restitution, w.kick])).toEqual([
      ['border', undefined, undefined],
      ['bumper', 1.6, 40],
      ['kicker', undefined, 25],
    ]);
    // The game's world: the bumpers apart, their kick in scene units (r = 5), and a cap.
    const { world } = holePhysics(level);
    expect(world.segments).toHaveLength(4);
    expect(world.walls).toEqual([
      { segment: [150, 60, 250, 60], restitution: 1.6, kick: 200 },
      { segment: [150, 140, 250, 140], restitution: world.restitution, kick: 125 },
    ]);
    expect(world.maxBumperSpeed).toBe(300 * 5);
    expect(() => createWorld(world)).not.toThrow();
    // A level without bumpers has neither field: its world (and hash) are as they were.
    expect(Object.keys(holePhysics(load(hole())).world)).not.toContain('walls');
  });

  test('a bad bumper value is an error naming the wall and the attribute', () => {
    for (const [attrs, code, name] of [
      ['data-restitution="2.5"', 'SETTING_OUT_OF_RANGE', 'data-restitution'],
      ['data-restitution="bouncy"', 'SETTING_INVALID', 'data-restitution'],
      ['data-kick="-1"', 'SETTING_OUT_OF_RANGE', 'data-kick'],
      ['data-kick="151"', 'SETTING_OUT_OF_RANGE', 'data-kick'],
      ['data-kick="1e999"', 'SETTING_OUT_OF_RANGE', 'data-kick'],
    ]) {
      const level = load(
        hole({ walls: `${WALLS}<line id="b" ${attrs} x1="150" y1="60" x2="250" y2="60"/>` }),
      );
      expect(level.ok).toBe(false);
      expect(level.errors).toEqual([expect.objectContaining({ code, element: 'b' })]);
      expect(level.errors[0].message).toContain(name);
    }
  });

  test('the one-way layer holds walls passable along their way, in drawing order', () => {
    const oneWay = layer(
      'one-way',
      '<line id="gate" x1="200" y1="10" x2="200" y2="190"/>' +
        '<line id="kicker" data-kick="20" x1="100" y1="60" x2="150" y2="60"/>',
    );
    const level = load(hole({ layers: oneWay }));
    expect(level.errors).toEqual([]);
    expect(level.walls.map((w) => [w.id, w.oneWay, w.kick])).toEqual([
      ['border', undefined, undefined],
      ['gate', true, undefined],
      ['kicker', true, 20],
    ]);
    const { world } = holePhysics(level);
    expect(world.walls).toEqual([
      { segment: [200, 10, 200, 190], restitution: world.restitution, kick: 0, oneWay: true },
      { segment: [100, 60, 150, 60], restitution: world.restitution, kick: 100, oneWay: true },
    ]);
    // The gate (drawn down the page) lets the ball through leftwards only, n = (-1, 0): the
    // cup (on the right) is not proved unreachable, and nothing is reported about it.
    expect(level.warnings).toEqual([]);
    const physics = createWorld(world);
    const result = simulateShot(
      physics,
      { x: 50, y: 100, vx: 300, vy: 0 },
      { dtS: 1 / 120, maxTimeS: 30 },
    );
    expect(result.contacts[0].x).toBeCloseTo(195, 6); // stopped by the gate
  });

  test('teleporters: an entry circle names its exit circle with data-exit', () => {
    const teleports = layer(
      'teleports',
      '<circle id="in-a" data-exit="out-a" cx="200" cy="60" r="15"/>' +
        '<circle id="out-a" cx="300" cy="150" r="4"/>' +
        '<circle id="in-b" data-exit="#out-a" cx="120" cy="150" r="12"/>',
    );
    const level = load(hole({ layers: teleports }));
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.teleports).toEqual([
      { id: 'in-a', entry: { x: 200, y: 60, r: 15 }, exit: { x: 300, y: 150 }, exitId: 'out-a' },
      { id: 'in-b', entry: { x: 120, y: 150, r: 12 }, exit: { x: 300, y: 150 }, exitId: 'out-a' },
    ]);
    const { world } = holePhysics(level);
    expect(world.teleports).toEqual([
      { entry: { x: 200, y: 60, r: 15 }, exit: { x: 300, y: 150 } },
      { entry: { x: 120, y: 150, r: 12 }, exit: { x: 300, y: 150 } },
    ]);
    expect(() => createWorld(world)).not.toThrow();
    // Without the layer, neither the level nor its world has the field.
    expect(load(hole())).not.toHaveProperty('teleports');
    expect(holePhysics(load(hole())).world).not.toHaveProperty('teleports');
  });

  test('a teleporter whose exit is missing or blocked is an error naming both; a stray object a warning', () => {
    const with_ = (content) => load(hole({ layers: layer('teleports', content) }));
    const missing = with_('<circle id="in" data-exit="nowhere" cx="200" cy="60" r="15"/>');
    expect(missing.errors).toEqual([
      expect.objectContaining({ code: 'TELEPORT_EXIT_MISSING', element: 'in' }),
    ]);
    expect(missing.errors[0].message).toContain('nowhere');
    // Against the border wall (the rect from 10, 10): 2 units from it, the ball's radius is 5.
    const walled = with_(
      '<circle id="in" data-exit="out" cx="200" cy="60" r="15"/><circle id="out" cx="200" cy="12" r="3"/>',
    );
    expect(walled.errors).toEqual([
      expect.objectContaining({ code: 'TELEPORT_EXIT_BLOCKED', element: 'in' }),
    ]);
    expect(walled.errors[0].message).toMatch(/"out".*"in".*the wall "border"/);
    const looped = with_(
      '<circle id="in" data-exit="out" cx="200" cy="60" r="15"/><circle id="out" cx="205" cy="62" r="3"/>',
    );
    expect(looped.errors[0]).toMatchObject({ code: 'TELEPORT_EXIT_BLOCKED', element: 'in' });
    expect(looped.errors[0].message).toContain('inside the entry circle of the teleporter "in"');
    const wet = load(
      hole({
        layers:
          layer(
            'teleports',
            '<circle id="in" data-exit="out" cx="200" cy="60" r="15"/><circle id="out" cx="300" cy="150" r="3"/>',
          ) + layer('water', '<rect id="pond" x="280" y="130" width="40" height="40"/>'),
      }),
    );
    expect(wet.errors[0]).toMatchObject({ code: 'TELEPORT_EXIT_BLOCKED', element: 'in' });
    expect(wet.errors[0].message).toContain('inside the water "pond"');
    const stray = with_('<circle id="lonely" cx="200" cy="60" r="15"/>');
    expect(stray.ok).toBe(true);
    expect(stray.warnings).toEqual([
      expect.objectContaining({ code: 'TELEPORT_UNPAIRED', element: 'lonely' }),
    ]);
  });

  test('an outline whose last point meets its first counts as closed', () => {
    const water = layer('water', '<polyline id="w" points="200,150 240,150 240,170 200,150"/>');
    expect(load(hole({ layers: water })).zones[0].polygon).toEqual([
      [200, 150],
      [240, 150],
      [240, 170],
    ]);
  });

  test('an open outline is an error with a hint', () => {
    const water = layer('water', '<polyline id="w" points="200,150 240,150 240,170"/>');
    const level = load(hole({ layers: water }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'ZONE_NOT_CLOSED', element: 'w' }),
    ]);
    expect(level.errors[0].message).toMatch(/Join Selected Nodes/);
  });

  test('a line, or a shape with no area, is an error', () => {
    expect(
      errorCodes(
        load(hole({ layers: layer('sand', '<line id="l" x1="1" y1="1" x2="9" y2="9"/>') })),
      ),
    ).toEqual(['ZONE_NOT_CLOSED']);
    expect(
      errorCodes(
        load(hole({ layers: layer('sand', '<polygon id="l" points="100,20 120,20 140,20"/>') })),
      ),
    ).toEqual(['ZONE_DEGENERATE']);
    expect(
      errorCodes(
        load(hole({ layers: layer('sand', '<rect id="l" x="1" y="1" width="0" height="9"/>') })),
      ),
    ).toEqual(['ZONE_DEGENERATE']);
  });

  test('a path with several outlines gives several zones and a warning', () => {
    const sand = layer('sand', '<path id="s" d="M100,20h20v20h-20z M200,20h20v20h-20z"/>');
    const level = load(hole({ layers: sand }));
    expect(level.zones.map((z) => z.id)).toEqual(['s', 's']);
    expect(warningCodes(level)).toEqual(['ZONE_MULTIPLE_OUTLINES']);
  });

  test('curved zones are flattened too', () => {
    const level = load(
      hole({ layers: layer('water', '<ellipse id="e" cx="200" cy="100" rx="40" ry="20"/>') }),
    );
    expect(level.zones[0].polygon.length).toBeGreaterThan(12);
  });
});

describe('settings and name', () => {
  test('data-* attributes on the root become par and settings', () => {
    const level = load(
      hole({ root: 'data-par="3" data-restitution="0.75" data-roll-decel="40" data-wind="6 45"' }),
    );
    expect(level.par).toBe(3);
    expect(level.settings).toEqual({
      restitution: 0.75,
      rollDecel: 40,
      wind: { speedMps: 6, directionDeg: 45 },
    });
  });

  test('wind direction defaults to 0 and 360 means 0', () => {
    expect(load(hole({ root: 'data-wind="6"' })).settings.wind).toEqual({
      speedMps: 6,
      directionDeg: 0,
    });
    expect(load(hole({ root: 'data-wind="6 360"' })).settings.wind).toEqual({
      speedMps: 6,
      directionDeg: 0,
    });
  });

  test.each([
    ['data-par="0"', 'SETTING_OUT_OF_RANGE', /from 1 to 20 strokes/],
    ['data-par="21"', 'SETTING_OUT_OF_RANGE', /from 1 to 20/],
    ['data-par="2.5"', 'SETTING_INVALID', /whole number/],
    ['data-par="three"', 'SETTING_INVALID', /not a whole number/],
    ['data-restitution="1.5"', 'SETTING_OUT_OF_RANGE', /from 0 to 1/],
    ['data-restitution="-0.1"', 'SETTING_OUT_OF_RANGE', /from 0 to 1/],
    ['data-restitution="NaN"', 'SETTING_INVALID', /not a number/],
    ['data-roll-decel="0"', 'SETTING_OUT_OF_RANGE', /from 1 to 500 ball radii per second squared/],
    ['data-roll-decel="1e999"', 'SETTING_OUT_OF_RANGE', /from 1 to 500/],
    ['data-wind="31"', 'SETTING_OUT_OF_RANGE', /from 0 to 30 m\/s/],
    ['data-wind="5 400"', 'SETTING_OUT_OF_RANGE', /from 0 to 360 degrees/],
    ['data-wind="strong"', 'SETTING_INVALID', /speed in m\/s/],
    ['data-wind="1 2 3"', 'SETTING_INVALID', /speed in m\/s/],
  ])('%s is %s', (attr, code, message) => {
    const level = load(hole({ root: attr }));
    expect(level.errors).toEqual([expect.objectContaining({ code, element: 'svg1' })]);
    expect(level.errors[0].message).toMatch(message);
    expect(level.errors[0].message).toMatch(/Fix: /);
    expect(level.settings).toEqual({});
  });

  test('unknown data-* attributes are warnings', () => {
    const level = load(hole({ root: 'data-rolldecel="3"' }));
    expect(level.ok).toBe(true);
    expect(level.warnings).toEqual([expect.objectContaining({ code: 'SETTING_UNKNOWN' })]);
  });

  test('the name comes from <title>, then the Dublin Core title, then the file name', () => {
    expect(load(hole({ title: '  Windy\n  Corner ' })).name).toBe('Windy Corner');
    const meta =
      '<metadata><rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:cc="http://creativecommons.org/ns#" xmlns:dc="http://purl.org/dc/elements/1.1/"><cc:Work><dc:title>From metadata</dc:title></cc:Work></rdf:RDF></metadata>';
    expect(load(hole({ title: null, layers: meta })).name).toBe('From metadata');
    const unnamed = load(hole({ title: null }), { fileName: 'levels/my-hole.svg' });
    expect(unnamed.name).toBe('my-hole');
    expect(unnamed.warnings).toEqual([expect.objectContaining({ code: 'NAME_MISSING' })]);
  });

  test('controls and bidi overrides are taken out of the name, with a warning', () => {
    // DEL and C1 controls (legal in XML) become spaces; bidi controls, zero-width, vanish.
    const level = load(hole({ title: 'a&#x7f;b&#x9b;31m c&#x202e;gpj.exe&#x2066;&#x200f;' }));
    expect(level.ok).toBe(true);
    expect(level.name).toBe('a b 31m cgpj.exe');
    expect(level.warnings).toEqual([
      expect.objectContaining({ code: 'NAME_CHARACTERS_REPLACED', element: null }),
    ]);
    expect(level.warnings[0].message).toMatch(
      /^The title holds 5 control or bidi-override characters; they are taken out of the name\. Fix: /,
    );
    expect(JSON.stringify(level)).not.toMatch(
      /[\u007f-\u009f\u202a-\u202e\u2066-\u2069\u200e\u200f]/,
    );
    // A title of nothing else is no title; a file name is cleaned the same way.
    const empty = load(hole({ title: '&#x85;&#x202d;' }), {
      fileName: 'up/my\u0007hole\u202e.svg',
    });
    expect(empty.name).toBe('my hole');
    expect(warningCodes(empty)).toEqual(['NAME_CHARACTERS_REPLACED', 'NAME_MISSING']);
    // Ordinary text, right-to-left scripts included, is kept as it is.
    const plain = load(hole({ title: 'Zelená jamka – שלום' }));
    expect([plain.name, plain.warnings]).toEqual(['Zelená jamka – שלום', []]);
  });

  test('a very long title is cut with a warning', () => {
    const level = load(hole({ title: 'x'.repeat(100) }));
    expect(Array.from(level.name)).toHaveLength(60);
    expect(warningCodes(level)).toEqual(['NAME_TOO_LONG']);
  });
});

describe('documents', () => {
  test('an mm document with viewBox scaling reports viewBox user units', () => {
    const level = load(fixture('mm.svg'));
    expect(level.errors).toEqual([]);
    expect(level.viewBox).toEqual([0, 0, 200, 100]);
    expect(level.ball).toEqual({ x: 20, y: 50, r: 2 });
    expect(level.cup).toEqual({ x: 180, y: 50, r: 3.5 });
    expect(level.walls[0].segments[0]).toEqual([5, 5, 195, 5]);
  });

  test('without a viewBox, width and height in absolute units give the page in px', () => {
    const text = hole({ viewBox: 'x' }).replace('viewBox="x"', 'width="400" height="200px"');
    expect(load(text).viewBox).toEqual([0, 0, 400, 200]);
    const mm = hole({ viewBox: 'x' }).replace('viewBox="x"', 'width="100mm" height="50mm"');
    expect(load(mm).viewBox[2]).toBeCloseTo(377.952756, 5);
  });

  test.each(['0 0 0 100', '0 0 400', 'a b c d', '0 0 -4 5', '0 0 1e999 5'])(
    'viewBox="%s" is invalid',
    (vb) => {
      expect(errorCodes(load(hole({ viewBox: vb })))).toContain('VIEWBOX_INVALID');
    },
  );

  test('no viewBox and no absolute size is an error', () => {
    const level = load(hole({ viewBox: 'x' }).replace('viewBox="x"', 'width="100%"'));
    expect(errorCodes(level)).toContain('VIEWBOX_INVALID');
  });

  test('a transform on the root is ignored with a warning', () => {
    const level = load(hole({ root: 'transform="scale(2)"' }));
    expect(level.walls[0].segments[0]).toEqual([10, 10, 390, 10]);
    expect(warningCodes(level)).toEqual(['ROOT_TRANSFORM_IGNORED']);
  });

  test('a root that is not SVG is an error', () => {
    expect(errorCodes(load('<html xmlns="http://www.w3.org/1999/xhtml"/>'))).toEqual(['NOT_SVG']);
    const noNs = load('<svg viewBox="0 0 1 1"/>');
    expect(errorCodes(noNs)).toEqual(['NOT_SVG']);
    expect(noNs.errors[0].message).toMatch(/xmlns="http:\/\/www.w3.org\/2000\/svg"/);
  });
});

describe('problems', () => {
  test('every code is registered with a hint, and every message ends with "Fix: <hint>"', () => {
    for (const [code, { hint }] of Object.entries(CODES)) {
      expect(code).toMatch(/^[A-Z][A-Z0-9_]+$/);
      expect(hint.length).toBeGreaterThan(10);
    }
    const level = load(
      hole({ root: 'data-par="0"', tee: '<rect id="t" x="1" y="1" width="2" height="2"/>' }),
    );
    for (const p of [...level.errors, ...level.warnings]) expect(p.message).toMatch(/ Fix: \S/);
  });

  test('docs/levels.md explains every code', () => {
    const docs = readFileSync(new URL('../../../docs/levels.md', import.meta.url), 'utf8');
    const missing = Object.keys(CODES).filter((code) => !docs.includes(`\`${code}\``));
    expect(missing).toEqual([]);
  });
});
