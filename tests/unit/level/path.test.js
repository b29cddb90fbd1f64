import pathParser from 'svg-path-parser';
import { parsePathData } from '../../../shared/level/path.js';
import { errorCodes, hole, load } from './svg.js';

const parse = (d) => {
  const r = parsePathData(d);
  if ('error' in r) throw new Error(`${r.error} at ${r.offset}`);
  return r.subpaths;
};
/** Every subpath as its start and end points of each primitive. */
const points = (d) => parse(d).map((s) => [s.start, ...s.items.map((i) => i.to)]);

describe('path data', () => {
  test('absolute and relative forms of every command give the same geometry', () => {
    const absolute =
      'M 10 20 L 30 20 H 50 V 40 C 50 50 60 60 70 60 S 90 70 90 80 Q 100 90 110 80 T 130 80 A 10 5 30 0 1 150 90 Z';
    const relative =
      'm 10 20 l 20 0 h 20 v 20 c 0 10 10 20 20 20 s 20 10 20 20 q 10 10 20 0 t 20 0 a 10 5 30 0 1 20 10 z';
    expect(parse(relative)).toEqual(parse(absolute));
  });

  test('implicit repeats: extra pairs after M/m are lineto, other commands repeat', () => {
    expect(points('M 0 0 10 0 10 10')).toEqual([
      [
        [0, 0],
        [10, 0],
        [10, 10],
      ],
    ]);
    expect(points('m 5 5 10 0 0 10')).toEqual([
      [
        [5, 5],
        [15, 5],
        [15, 15],
      ],
    ]);
    expect(points('M0 0 h 10 10 v 5 5')).toEqual([
      [
        [0, 0],
        [10, 0],
        [20, 0],
        [20, 5],
        [20, 10],
      ],
    ]);
    expect(points('M0 0 c 1 1 2 2 3 3 1 1 2 2 3 3')).toEqual([
      [
        [0, 0],
        [3, 3],
        [6, 6],
      ],
    ]);
    expect(points('M0 0 a 5 5 0 0 1 10 0 5 5 0 0 1 -10 0')).toEqual([
      [
        [0, 0],
        [10, 0],
        [0, 0],
      ],
    ]);
    expect(points('M0,0L10,0,10,10-5,5')).toEqual([
      [
        [0, 0],
        [10, 0],
        [10, 10],
        [-5, 5],
      ],
    ]);
  });

  test('compact arc flags and numbers are read the SVG way', () => {
    const [sub] = parse('M0 0a5 5 0 1110 0');
    expect(sub.items[0]).toEqual({
      kind: 'A',
      rx: 5,
      ry: 5,
      rotationDeg: 0,
      largeArc: true,
      sweep: true,
      to: [10, 0],
    });
    expect(points('M1.5.5.5.5')).toEqual([
      [
        [1.5, 0.5],
        [0.5, 0.5],
      ],
    ]);
    expect(points('M1e1-2E0')).toEqual([[[10, -2]]]);
  });

  test('after z the current point is the subpath start; a relative m moves from there', () => {
    expect(points('M 10 10 h 10 v 10 z m 5 5 h 1')).toEqual([
      [
        [10, 10],
        [20, 10],
        [20, 20],
      ],
      [
        [15, 15],
        [16, 15],
      ],
    ]);
    expect(parse('M 10 10 h 10 v 10 z m 5 5 h 1').map((s) => s.closed)).toEqual([true, false]);
  });

  test('a command right after z starts a new subpath at the same start point', () => {
    expect(points('M 10 10 h 10 v 10 z l 5 0')).toEqual([
      [
        [10, 10],
        [20, 10],
        [20, 20],
      ],
      [
        [10, 10],
        [15, 10],
      ],
    ]);
  });

  test('the first m is absolute, later ones relative, as SVG says', () => {
    expect(points('m 10 10 h 5 m 10 10 h 5')).toEqual([
      [
        [10, 10],
        [15, 10],
      ],
      [
        [25, 20],
        [30, 20],
      ],
    ]);
  });

  test('S and T reflect the previous control point, or use the current point', () => {
    const [s] = parse('M0 0 C 0 10 10 10 10 0 S 20 -10 20 0');
    expect(s.items[1]).toEqual({ kind: 'C', c1: [10, -10], c2: [20, -10], to: [20, 0] });
    const [lone] = parse('M0 0 S 10 10 20 0');
    expect(lone.items[0].c1).toEqual([0, 0]);
    const [afterQ] = parse('M0 0 Q 10 10 20 0 S 30 10 40 0');
    expect(afterQ.items[1].c1).toEqual([20, 0]);
    const [t] = parse('M0 0 Q 5 10 10 0 T 20 0 T 30 0');
    expect(t.items.map((i) => i.c)).toEqual([
      [5, 10],
      [15, -10],
      [25, 10],
    ]);
    const [tAfterC] = parse('M0 0 C 1 1 2 2 3 0 T 10 0');
    expect(tAfterC.items[1].c).toEqual([3, 0]);
    const [rel] = parse('m 0 0 q 5 10 10 0 t 10 0');
    expect(rel.items[1]).toEqual({ kind: 'Q', c: [15, -10], to: [20, 0] });
  });

  test('long path data is tokenized in batches with the same result as all at once', () => {
    const steps = Array.from({ length: 1500 }, (_, i) =>
      i % 3 === 0 ? `m ${i % 7} 1` : `l 2 ${i % 5}`,
    ).join(' ');
    const d = `M 0 0 ${steps} z`;
    const whole = pathParser.parseSVG(d);
    // Absolutize the package's own tokens by hand to compare with.
    let [x, y, sx, sy] = [0, 0, 0, 0];
    const expected = [];
    for (const c of whole) {
      if (c.code === 'M' || c.code === 'm') {
        [x, y] = c.relative ? [x + c.x, y + c.y] : [c.x, c.y];
        [sx, sy] = [x, y];
        expected.push([[x, y]]);
      } else if (c.code === 'l') {
        [x, y] = [x + c.x, y + c.y];
        expected[expected.length - 1].push([x, y]);
      } else [x, y] = [sx, sy];
    }
    expect(points(d)).toEqual(expected);
  });

  test('the package makeAbsolute leaves S without the control point it reflects; ours resolves it', () => {
    const d = 'm 0 0 c 0 10 10 10 10 0 s 10 -10 10 0';
    const theirs = pathParser.makeAbsolute(pathParser.parseSVG(d));
    expect(theirs[2]).not.toHaveProperty('x1');
    expect(parse(d)[0].items[1].c1).toEqual([10, -10]);
  });

  test.each([
    ['M 0 0 L 10', 10],
    ['L 0 0', 0],
    ['  10 10', 0],
    ['M 0 0 NaN', 6],
    ['M 0 0 L 1 1 X 3', 12],
    ['M 0 0 A 1 1 0 2 0 5 5', 14],
  ])('%j is invalid at character offset %d', (d, offset) => {
    const r = parsePathData(d);
    expect(r).toHaveProperty('error');
    expect(r.offset).toBe(offset);
  });

  test('an invalid wall path is a PATH_INVALID error naming the character', () => {
    const level = load(hole({ walls: '<path id="p" d="M 10 10 L 20 20 L 30"/>' }));
    expect(level.errors).toEqual([expect.objectContaining({ code: 'PATH_INVALID', element: 'p' })]);
    expect(level.errors[0].message).toMatch(/invalid at character 21 \(at the end\)/);
  });

  test('an empty d draws nothing', () => {
    const walls = '<rect id="border" x="10" y="10" width="380" height="180"/><path id="p" d=""/>';
    const level = load(hole({ walls }));
    expect(errorCodes(level)).toEqual([]);
    expect(level.warnings).toEqual([
      expect.objectContaining({ code: 'SHAPE_DEGENERATE', element: 'p' }),
    ]);
  });
});
