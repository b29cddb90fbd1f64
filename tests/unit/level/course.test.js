/**
 * The built-in course: nine real Inkscape files that load with no error or
 * warning, use the features the level format promises, and are sensible holes.
 */
import { readFileSync } from 'node:fs';
import pathParser from 'svg-path-parser';
import { parseXml } from '../../../shared/level/xml-xmldom.js';
import { checkRoutes, routeScene } from '../../../shared/level/reach.js';
import { load } from './svg.js';

const levelsDir = new URL('../../../levels/', import.meta.url);
const classicDir = new URL('classic/', levelsDir);
const course = JSON.parse(readFileSync(new URL('course.json', classicDir), 'utf8'));
const holes = course.holes.map((h) => {
  const text = readFileSync(new URL(h.file, classicDir), 'utf8');
  return { ...h, text, doc: parseXml(text), level: load(text, { fileName: h.file }) };
});
const INKSCAPE = 'http://www.inkscape.org/namespaces/inkscape';
const SODIPODI = 'http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd';
const elements = (doc, name) =>
  Array.from(doc.getElementsByTagNameNS('http://www.w3.org/2000/svg', name));
const layersOf = (doc) =>
  elements(doc, 'g').filter((g) => g.getAttributeNS(INKSCAPE, 'groupmode') === 'layer');
const gameplayLayer = (doc, label) =>
  layersOf(doc).find((g) => g.getAttributeNS(INKSCAPE, 'label') === label);

describe('course.json', () => {
  test('names the course and lists nine holes in order, each with a par', () => {
    expect(course.name).toBe('Classic');
    expect(course.holes).toHaveLength(9);
    course.holes.forEach((h, i) => {
      expect(h.file).toMatch(new RegExp(`^0${i + 1}-[a-z-]+\\.svg$`));
      expect(Number.isInteger(h.par) && h.par >= 2 && h.par <= 5).toBe(true);
    });
  });
});

describe.each(holes.map((h) => [h.file, h]))('%s', (_file, hole) => {
  const { level, doc } = hole;

  test('loads with no error and no warning', () => {
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    expect(level.ok).toBe(true);
  });

  test('has a title, and the same par as course.json', () => {
    expect(level.name.length).toBeGreaterThan(3);
    expect(level.par).toBe(hole.par);
  });

  test('is a real Inkscape file: namedview, labelled layers, decoration layers', () => {
    expect(doc.getElementsByTagNameNS(SODIPODI, 'namedview')).toHaveLength(1);
    const labels = layersOf(doc).map((g) => g.getAttributeNS(INKSCAPE, 'label'));
    for (const l of ['walls', 'tee', 'cup']) expect(labels).toContain(l);
    expect(
      labels.filter((l) => !['walls', 'tee', 'cup', 'sand', 'water'].includes(l)).length,
    ).toBeGreaterThanOrEqual(2);
  });

  test('is closed by walls: the ball provably cannot leave, and provably can reach the cup', () => {
    const routes = checkRoutes(routeScene(level));
    expect(routes).toMatchObject({ open: 'no', cup: 'yes', unknownBecause: null });
    // Decided on the first grid, half a ball radius: every passage is comfortably wide.
    expect(routes.cell).toBeGreaterThanOrEqual(level.ball.r / 2);
  });

  test('gives the tee and the cup room: a ball diameter clear of every wall, and far apart', () => {
    const clearance = (c) =>
      Math.min(
        ...level.walls.flatMap((w) =>
          w.segments.map(([x1, y1, x2, y2]) => {
            const t = Math.max(
              0,
              Math.min(
                1,
                ((c.x - x1) * (x2 - x1) + (c.y - y1) * (y2 - y1)) /
                  ((x2 - x1) ** 2 + (y2 - y1) ** 2),
              ),
            );
            return Math.hypot(x1 + t * (x2 - x1) - c.x, y1 + t * (y2 - y1) - c.y);
          }),
        ),
      );
    expect(clearance(level.ball)).toBeGreaterThan(3 * level.ball.r);
    expect(clearance(level.cup)).toBeGreaterThan(level.cup.r + 2 * level.ball.r);
    expect(level.cup.r / level.ball.r).toBeGreaterThanOrEqual(1.5);
    expect(Math.hypot(level.cup.x - level.ball.x, level.cup.y - level.ball.y)).toBeGreaterThan(
      25 * level.ball.r,
    );
  });
});

describe('the course as a whole uses what the format offers', () => {
  const all = (fn) => holes.some(fn);

  test('transforms on layers and on objects', () => {
    expect(
      all((h) =>
        ['walls', 'tee', 'cup', 'water'].some((l) =>
          gameplayLayer(h.doc, l)?.hasAttribute('transform'),
        ),
      ),
    ).toBe(true);
    const objectTransforms = holes.flatMap((h) =>
      ['walls', 'sand', 'water'].flatMap((l) => {
        const layer = gameplayLayer(h.doc, l);
        return layer
          ? Array.from(layer.getElementsByTagName('*')).filter((e) => e.hasAttribute('transform'))
          : [];
      }),
    );
    const kinds = new Set(
      objectTransforms.map((e) => /^\s*(\w+)/.exec(e.getAttribute('transform'))[1]),
    );
    for (const k of ['rotate', 'matrix', 'translate']) expect(kinds).toContain(k);
    const layerTransforms = holes.flatMap((h) =>
      layersOf(h.doc).map((g) => g.getAttribute('transform') ?? ''),
    );
    const all3 = [...objectTransforms.map((e) => e.getAttribute('transform')), ...layerTransforms];
    expect(all3.some((t) => /rotate\(-?[\d.]+[ ,]+[\d.]+[ ,]+[\d.]+\)/.test(t))).toBe(true);
    expect(all3.some((t) => /scale\(/.test(t))).toBe(true);
  });

  test('relative path data with implicit repeats in the walls', () => {
    const ds = holes.flatMap((h) =>
      Array.from(gameplayLayer(h.doc, 'walls').getElementsByTagName('path')).map((p) =>
        p.getAttribute('d'),
      ),
    );
    // An implicit repeat: the tokenizer finds more commands than there are command letters.
    const repeats = (d) => pathParser.parseSVG(d).length > (d.match(/[A-Za-z]/g) ?? []).length;
    const relative = (d) => pathParser.parseSVG(d).some((c) => c.relative);
    expect(ds.filter((d) => repeats(d) && relative(d)).length).toBeGreaterThanOrEqual(2);
    expect(
      ds.some(
        (d) => pathParser.parseSVG(d).filter((c) => c.code === 'a').length >= 2 && repeats(d),
      ),
    ).toBe(true);
  });

  test('curved walls and arc walls', () => {
    const wallDs = holes.flatMap((h) =>
      Array.from(gameplayLayer(h.doc, 'walls').getElementsByTagName('path')).map((p) =>
        p.getAttribute('d'),
      ),
    );
    expect(wallDs.some((d) => /[CcSsQqTt]/.test(d))).toBe(true);
    expect(wallDs.some((d) => /[Aa]/.test(d))).toBe(true);
  });

  test('sand on some holes, water on others', () => {
    const kinds = holes.map((h) => new Set(h.level.zones.map((z) => z.kind)));
    expect(kinds.filter((k) => k.has('sand')).length).toBeGreaterThanOrEqual(3);
    expect(kinds.filter((k) => k.has('water')).length).toBeGreaterThanOrEqual(3);
    expect(kinds.filter((k) => k.size === 0).length).toBeGreaterThanOrEqual(1);
  });

  test('a millimetre document and a page in px', () => {
    const roots = holes.map((h) => h.doc.documentElement.getAttribute('width'));
    expect(roots.some((w) => w.endsWith('mm'))).toBe(true);
    expect(roots.some((w) => /^\d+$/.test(w))).toBe(true);
  });
});

describe('levels/template.svg', () => {
  test('is valid and has every layer ready', () => {
    const text = readFileSync(new URL('template.svg', levelsDir), 'utf8');
    const level = load(text);
    expect(level.errors).toEqual([]);
    expect(level.warnings).toEqual([]);
    const labels = layersOf(parseXml(text)).map((g) => g.getAttributeNS(INKSCAPE, 'label'));
    expect(labels).toEqual(
      expect.arrayContaining(['walls', 'tee', 'cup', 'sand', 'water', 'one-way', 'teleports']),
    );
  });
});
