import { readFileSync } from 'node:fs';
import { LIMITS, RENDER_COSTS } from '../../../shared/level/limits.js';
import { sanitizeSvg } from '../../../shared/level/index.js';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { HEAVY, attack, estimate } from '../../fixtures/levels/heavy/corpus.js';
import { errorCodes, hole, layer, load, warningCodes } from './svg.js';

const sanitize = (text, options = {}) => sanitizeSvg(text, { parseXml, ...options });
const art = (content, defs = '') =>
  hole({ layers: layer('Art', `<defs>${defs}</defs>${content}`) });
/** The page of svg.js holes is 400 × 200: drawn at full size, 4.8 px a unit. */
const PX = Math.min(RENDER_COSTS.referenceWidthPx / 400, RENDER_COSTS.referenceHeightPx / 200);
const blur = (px) => `<filter id="f"><feGaussianBlur stdDeviation="${px / PX}"/></filter>`;
const problemOf = (level, code) =>
  [...level.errors, ...level.warnings].find((p) => p.code === code) ?? null;

describe('the heavy corpus (tests/fixtures/levels/heavy/corpus.js)', () => {
  test.each(HEAVY.map((c) => [c.name, c]))('%s: the expected verdict', (_name, c) => {
    const level = load(c.text());
    if (c.refused) {
      expect(errorCodes(level)).toContain(c.refused);
    } else {
      expect(errorCodes(level)).toEqual([]);
      if (c.warning) expect(warningCodes(level)).toContain(c.warning);
    }
  });

  test('what is served of every case, refused or not, is within the budget', () => {
    for (const c of HEAVY) {
      const served = sanitize(c.text());
      const left = estimate(served);
      expect({ name: c.name, refused: left.refused }).toEqual({ name: c.name, refused: [] });
      expect(left.costMs).toBeLessThanOrEqual(LIMITS.renderBudgetMs);
    }
  });
});

describe('issue 10: 50 rectangles under a chain of huge filter parameters', () => {
  test('is refused, naming the filter, and served without it', () => {
    const level = load(attack());
    const refusal = problemOf(level, 'FILTER_TOO_COMPLEX');
    expect(refusal?.element).toBe('freeze');
    expect(refusal?.message).toMatch(/feGaussianBlur/);
    const served = sanitize(attack());
    expect(served).not.toMatch(/<filter|filter=/);
    expect(served.match(/<rect/g)?.length).toBeGreaterThanOrEqual(50);
  });
});

describe('filters', () => {
  test('a blur is kept up to its bound in px at full size, and refused past it', () => {
    const at = art('<rect width="40" height="40" filter="url(#f)"/>', blur(LIMITS.maxBlurPx));
    expect(errorCodes(load(at))).toEqual([]);
    expect(sanitize(at)).toContain('<feGaussianBlur');
    const over = art(
      '<rect width="40" height="40" filter="url(#f)"/>',
      blur(LIMITS.maxBlurPx * 1.1),
    );
    expect(errorCodes(load(over))).toEqual(['FILTER_TOO_COMPLEX']);
    expect(sanitize(over)).not.toMatch(/<filter|filter=/);
  });

  test("the bound counts the object's transforms: a small blur under scale(20) is too large", () => {
    const text = art(
      '<g transform="scale(20)"><rect width="2" height="2" filter="url(#f)"/></g>',
      blur(10),
    );
    const refusal = problemOf(load(text), 'FILTER_TOO_COMPLEX');
    expect(refusal?.message).toMatch(/blurs 200 px/);
  });

  test('in objectBoundingBox primitive units, stdDeviation is a share of the box', () => {
    const filter =
      '<filter id="f" primitiveUnits="objectBoundingBox"><feGaussianBlur stdDeviation="0.5"/></filter>';
    expect(errorCodes(load(art('<rect width="4" height="4" filter="url(#f)"/>', filter)))).toEqual(
      [],
    );
    expect(
      errorCodes(load(art('<rect width="200" height="100" filter="url(#f)"/>', filter))),
    ).toContain('FILTER_TOO_COMPLEX');
  });

  test('numOctaves past what can be seen is lowered, with a warning', () => {
    const text = art(
      '<rect width="10" height="10" filter="url(#f)"/>',
      '<filter id="f"><feTurbulence id="noise" baseFrequency="0.9" numOctaves="1000"/></filter>',
    );
    const level = load(text);
    expect(level.ok).toBe(true);
    expect(problemOf(level, 'FILTER_SIMPLIFIED')?.element).toBe('noise');
    expect(sanitize(text)).toContain(`numOctaves="${LIMITS.maxTurbulenceOctaves}"`);
  });

  test('too many primitives, too large a kernel, too many filtered objects are refused', () => {
    const chain = `<filter id="f">${'<feOffset dx="1"/>'.repeat(LIMITS.maxFilterPrimitives + 1)}</filter>`;
    expect(errorCodes(load(art('<rect width="9" height="9" filter="url(#f)"/>', chain)))).toEqual([
      'FILTER_TOO_COMPLEX',
    ]);
    const kernel = `<filter id="f"><feConvolveMatrix order="6" kernelMatrix="${'1 '.repeat(36)}"/></filter>`;
    expect(errorCodes(load(art('<rect width="9" height="9" filter="url(#f)"/>', kernel)))).toEqual([
      'FILTER_TOO_COMPLEX',
    ]);
    const many = '<rect width="2" height="2" filter="url(#f)"/>'.repeat(
      LIMITS.maxFilteredObjects + 1,
    );
    const text = art(many, '<filter id="f"><feOffset dx="1"/></filter>');
    expect(errorCodes(load(text))).toEqual(['TOO_MANY_FILTERED_OBJECTS']);
    // Served: the first ones keep their filter, the one past the bound loses it.
    expect(sanitize(text).match(/filter="url\(#f\)"/g)).toHaveLength(LIMITS.maxFilteredObjects);
  });

  test('clones of a filtered object count as filtered objects', () => {
    const uses = '<use href="#dot"/>'.repeat(LIMITS.maxFilteredObjects);
    const text = art(
      uses,
      '<filter id="f"><feOffset dx="1"/></filter><rect id="dot" width="2" height="2" filter="url(#f)"/>',
    );
    expect(errorCodes(load(text))).toEqual([]);
    expect(errorCodes(load(text.replace('<use', '<use href="#dot"/><use')))).toEqual([
      'TOO_MANY_FILTERED_OBJECTS',
    ]);
  });

  test('CSS filter functions (by the CSS allowlist) and filter lists are removed, a url(#id) is kept', () => {
    const text = art(
      '<rect id="a" width="9" height="9" style="filter:blur(40px);fill:red"/><rect id="b" width="9" height="9" filter="drop-shadow(0 0 9px black)"/><rect id="c" width="9" height="9" filter="url(#f) url(#f)"/><rect id="d" width="9" height="9" style="filter:url(#f)"/>',
      '<filter id="f"><feOffset dx="1"/></filter>',
    );
    const level = load(text);
    expect(level.ok).toBe(true);
    const removed = (code) => level.warnings.filter((w) => w.code === code).map((w) => w.element);
    expect(removed('ATTRIBUTE_REMOVED')).toEqual(['a', 'b']);
    expect(removed('EFFECT_REMOVED')).toEqual(['c']);
    const served = sanitize(text);
    expect(served).not.toMatch(/blur|drop-shadow|url\(#f\) url/);
    expect(served).toContain('<rect id="a" width="9" height="9" style="fill:red"/>');
    expect(served).toContain('style="filter:url(#f)"');
  });

  test('a filter inside a pattern, a marker, a mask or a clip path is removed', () => {
    const text = art(
      '<rect width="100" height="100" fill="url(#p)"/><rect width="50" height="50" mask="url(#m)"/><path d="M0 0L9 9" stroke="red" marker-end="url(#k)"/><rect width="9" height="9" clip-path="url(#c)"/>',
      '<filter id="f"><feGaussianBlur stdDeviation="2"/></filter><pattern id="p" width="10" height="10" patternUnits="userSpaceOnUse"><circle id="tile" r="4" filter="url(#f)"/></pattern><mask id="m"><rect id="veil" width="50" height="50" fill="#fff" filter="url(#f)"/></mask><marker id="k"><circle id="tip" r="2" filter="url(#f)"/></marker><clipPath id="c"><circle id="hole" r="5" filter="url(#f)"/></clipPath>',
    );
    const level = load(text);
    expect(level.ok).toBe(true);
    expect(level.warnings.filter((w) => w.code === 'EFFECT_REMOVED').map((w) => w.element)).toEqual(
      ['tile', 'veil', 'tip', 'hole'],
    );
    expect(sanitize(text)).not.toContain('filter="url(#f)"');
  });

  test('animations of filter parts are removed; so are animations switching filters', () => {
    const text = art(
      '<rect width="9" height="9" filter="url(#f)"><set id="switch" attributeName="filter" to="url(#g)"/></rect>',
      '<filter id="f"><feGaussianBlur stdDeviation="1"><animate id="grow" attributeName="stdDeviation" values="1;1000" dur="1s"/></feGaussianBlur></filter><filter id="g"><feOffset/></filter>',
    );
    const level = load(text);
    expect(
      level.warnings.filter((w) => w.code === 'ANIMATION_REMOVED').map((w) => w.element),
    ).toEqual(['grow', 'switch']);
    expect(sanitize(text)).not.toMatch(/<animate|<set/);
  });

  test('filters, masks and clip paths on the root are removed', () => {
    const text = hole({
      root: 'filter="url(#f)" mask="url(#m)"',
      layers: layer('Art', '<filter id="f"><feOffset/></filter><mask id="m"/>'),
    });
    expect(warningCodes(load(text))).toEqual(expect.arrayContaining(['EFFECT_REMOVED']));
    expect(sanitize(text)).not.toMatch(/<svg[^>]*(filter|mask)=/);
  });
});

describe('style sheets', () => {
  test('rules may not set filters, masks, clip paths or markers; gradients and patterns stay', () => {
    const text = art(
      '<style>rect{filter:url(#f)} .a{mask:url(#m)} .b{fill:url(#p)} .c{fill:url(#g)} .d{filter:blur(3px)} .e{fill:red}</style><rect class="a b c d e" width="9" height="9"/>',
      '<filter id="f"><feOffset/></filter><mask id="m"/><pattern id="p" width="1" height="1"/><linearGradient id="g"/>',
    );
    const level = load(text);
    expect(level.ok).toBe(true);
    expect(warningCodes(level)).toContain('EFFECT_REMOVED');
    const served = sanitize(text);
    const sheet = /<style>(.*)<\/style>/.exec(served)?.[1] ?? '';
    expect(sheet).toBe('.b{fill:url(#p)}.c{fill:url(#g)}.e{fill:red}');
  });

  test("a rule's stroke width counts for every object", () => {
    const thin = art('<rect width="9" height="9" stroke="red"/>'.repeat(300));
    expect(estimate(thin).costMs).toBeLessThan(LIMITS.renderBudgetMs);
    const thick = art(
      `<style>rect{stroke-width:2000}</style>${'<rect width="9" height="9" stroke="red"/>'.repeat(300)}`,
    );
    expect(errorCodes(load(thick))).toEqual(['RENDER_BUDGET_EXCEEDED']);
  });
});

describe('references', () => {
  test('a clone bomb is refused and its top clone left out of what is served', () => {
    const defs = ['<rect id="u0" width="1" height="1"/>'];
    for (let i = 1; i <= 12; i += 1)
      defs.push(`<g id="u${i}">${`<use href="#u${i - 1}"/>`.repeat(10)}</g>`);
    const text = art('<use id="bomb" href="#u12"/>', defs.join(''));
    const level = load(text);
    expect(problemOf(level, 'RENDER_BUDGET_EXCEEDED')?.element).toBe('bomb');
    const served = sanitize(text);
    expect(served).not.toContain('id="bomb"');
    expect(served).toContain('<use href="#u1"/>');
  });

  test('a clone of its own ancestor is removed; a chain of clones past the bound is refused', () => {
    const loop = art('<g id="loop"><use id="again" href="#loop"/></g>');
    expect(problemOf(load(loop), 'ELEMENT_REMOVED')?.element).toBe('again');
    expect(sanitize(loop)).not.toContain('<use');
    const chain = (n) =>
      art(
        `<use id="top" href="#c${n - 1}"/>`,
        `<rect id="c0" width="2" height="2"/>${Array.from({ length: n - 1 }, (_, k) => `<use id="c${k + 1}" href="#c${k}" x="1"/>`).join('')}`,
      );
    expect(errorCodes(load(chain(LIMITS.maxCloneChain)))).toEqual([]);
    expect(problemOf(load(chain(LIMITS.maxCloneChain + 1)), 'REFERENCE_TOO_DEEP')?.element).toBe(
      'top',
    );
  });

  test('gradients inheriting from themselves, or through too long a chain, are refused', () => {
    const cycle = art(
      '<rect width="9" height="9" fill="url(#a)"/>',
      '<linearGradient id="a" href="#b"/><linearGradient id="b" href="#a"/>',
    );
    expect(problemOf(load(cycle), 'REFERENCE_TOO_DEEP')?.element).toBe('a');
    const stops = `<linearGradient id="s">${'<stop offset="0" stop-color="red"/>'.repeat(LIMITS.maxGradientStops + 1)}</linearGradient>`;
    const many = art('<rect width="9" height="9" fill="url(#s)"/>', stops);
    expect(problemOf(load(many), 'GRADIENT_TOO_COMPLEX')?.element).toBe('s');
    expect(sanitize(many)).not.toContain('<linearGradient');
  });

  test('a mask drawn inside itself is refused', () => {
    const text = art(
      '<rect width="9" height="9" mask="url(#m)"/>',
      '<mask id="m"><rect width="9" height="9" fill="#fff" mask="url(#m)"/></mask>',
    );
    expect(problemOf(load(text), 'REFERENCE_TOO_DEEP')?.element).toBe('m');
  });

  test('a marker is drawn, and charged, at every vertex', () => {
    const marker =
      '<marker id="k" markerWidth="4" markerHeight="4"><circle cx="2" cy="2" r="2"/><circle cx="2" cy="2" r="1"/></marker>';
    const line = (n) =>
      `<polyline fill="none" stroke="black" marker-mid="url(#k)" points="${Array.from({ length: n }, (_, k) => `${k % 390},${(k * 7) % 190}`).join(' ')}"/>`;
    const few = estimate(art(line(100), marker), 1e6).costMs;
    const more = estimate(art(line(1000), marker), 1e6).costMs;
    const perVertex = (more - few) / 900;
    expect(perVertex).toBeGreaterThanOrEqual(RENDER_COSTS.markerMs + 2 * RENDER_COSTS.elementMs);
  });
});

describe('dashes', () => {
  test('a dashed stroke costs every dash; fine dashes are refused', () => {
    const line = (dashes) =>
      art(`<path id="d" d="M0 0H400" fill="none" stroke="red" stroke-dasharray="${dashes}"/>`);
    const few = estimate(line('10'), 1e6).costMs;
    const many = estimate(line('0.1'), 1e6).costMs;
    // 400 units over a 20-unit period: 20 dashes; over a 0.2-unit period: 2000.
    expect(many - few).toBeCloseTo(1980 * RENDER_COSTS.dashMs, 3);
    expect(errorCodes(load(line('0.01')))).toEqual(['RENDER_BUDGET_EXCEEDED']);
  });

  test('dashes set by a <style> rule or an animation count for what they reach', () => {
    const rects = '<rect width="300" height="150" fill="none" stroke="red"/>'.repeat(20);
    expect(errorCodes(load(art(rects)))).toEqual([]);
    expect(errorCodes(load(art(`<style>rect{stroke-dasharray:0.05}</style>${rects}`)))).toEqual([
      'RENDER_BUDGET_EXCEEDED',
    ]);
    const animated =
      '<rect width="300" height="150" fill="none" stroke="red"><animate attributeName="stroke-dasharray" values="10;0.01" dur="2s"/></rect>'.repeat(
        20,
      );
    expect(errorCodes(load(art(animated)))).toEqual(['RENDER_BUDGET_EXCEEDED']);
  });
});

describe('the budget as a whole', () => {
  test('past the budget the file is refused, naming the first object that does not fit, and what fits is served in document order', () => {
    const rects = Array.from(
      { length: 8000 },
      (_, k) => `<rect id="r${k}" width="2" height="2"/>`,
    ).join('');
    const text = art(rects);
    const refusal = problemOf(load(text), 'RENDER_BUDGET_EXCEEDED');
    expect(refusal?.element).toMatch(/^r\d+$/);
    const first = Number(refusal?.element?.slice(1));
    const served = sanitize(text);
    expect(served).toContain(`id="r${first - 1}"`);
    expect(served).not.toContain(`id="r${first}"`);
    expect(estimate(served).costMs).toBeLessThanOrEqual(LIMITS.renderBudgetMs);
  });

  test('follows the limits it is given', () => {
    const text = art('<rect width="9" height="9"/>'.repeat(100));
    expect(errorCodes(load(text))).toEqual([]);
    expect(errorCodes(load(text, { limits: { renderBudgetMs: RENDER_COSTS.baseMs + 1 } }))).toEqual(
      ['RENDER_BUDGET_EXCEEDED'],
    );
  });

  test('objects hidden by their style attribute and gameplay layers left out are not charged', () => {
    const heavy = '<rect width="9" height="9"/>'.repeat(8000);
    expect(errorCodes(load(art(`<g style="display:none">${heavy}</g>`)))).toEqual([]);
    const walls = hole({
      walls: `<rect id="border" x="10" y="10" width="380" height="180"/><g>${heavy}</g>`,
    });
    expect(estimate(sanitize(walls, { dropLayers: ['walls'] })).costMs).toBeLessThan(
      RENDER_COSTS.baseMs + 1,
    );
  });

  test('an image is charged for its pixels, and refused past the bound', () => {
    // A PNG header claiming 4000 × 4000 pixels: the budget reads the size, never the pixels.
    const header = Buffer.from(
      '89504e470d0a1a0a0000000d4948445200000fa000000fa008020000000000000000',
      'hex',
    );
    const text = art(
      `<image id="photo" width="40" height="40" href="data:image/png;base64,${header.toString('base64')}"/>`,
    );
    expect(problemOf(load(text), 'IMAGE_TOO_LARGE')?.element).toBe('photo');
    expect(sanitize(text)).not.toContain('<image');
  });
});

describe('docs/levels.md', () => {
  test('states every bound of the render budget, as limits.js sets it', () => {
    const docs = readFileSync(new URL('../../../docs/levels.md', import.meta.url), 'utf8');
    const section = docs.slice(docs.indexOf('## The render budget'), docs.indexOf('## Checking'));
    const stated = {
      renderBudgetMs: `${LIMITS.renderBudgetMs} ms estimated`,
      maxFilterPrimitives: `| ${LIMITS.maxFilterPrimitives} (each`,
      maxFilteredObjects: `| ${LIMITS.maxFilteredObjects}, clones included`,
      maxBlurPx: `at most ${LIMITS.maxBlurPx} px`,
      maxMorphologyPx: `at most ${LIMITS.maxMorphologyPx} px`,
      maxConvolveKernel: `at most ${LIMITS.maxConvolveKernel} entries`,
      maxTurbulenceOctaves: `at most ${LIMITS.maxTurbulenceOctaves}: more are lowered`,
      maxDisplacementPx: `at most ${LIMITS.maxDisplacementPx} px`,
      maxReferenceDepth: `| ${LIMITS.maxReferenceDepth} inside one another`,
      maxHrefChain: `| ${LIMITS.maxHrefChain} links`,
      maxCloneChain: `| ${LIMITS.maxCloneChain} links`,
      maxGradientStops: `| ${LIMITS.maxGradientStops} `,
      maxImagePixels: `| ${LIMITS.maxImagePixels} (`,
    };
    const missing = Object.entries(stated).filter(([, text]) => !section.includes(text));
    expect(missing).toEqual([]);
  });
});
