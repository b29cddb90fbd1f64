import {
  IDENTITY,
  apply,
  isSimilarity,
  maxStretch,
  multiply,
  parseTransform,
} from '../../../shared/level/transform.js';
import { allSegments, errorCodes, hole, layer, load } from './svg.js';

const close = (a, b) => a.forEach((v, i) => expect(v).toBeCloseTo(b[i], 9));
const matrix = (text) => {
  const t = parseTransform(text);
  if ('error' in t) throw new Error(t.error);
  return t.matrix;
};

describe('parseTransform', () => {
  test.each([
    ['matrix(1 2 3 4 5 6)', [1, 2, 3, 4, 5, 6]],
    ['matrix(1,2,3,4,5,6)', [1, 2, 3, 4, 5, 6]],
    ['translate(5)', [1, 0, 0, 1, 5, 0]],
    ['translate(5, -7)', [1, 0, 0, 1, 5, -7]],
    ['scale(2)', [2, 0, 0, 2, 0, 0]],
    ['scale(2 3)', [2, 0, 0, 3, 0, 0]],
    ['rotate(90)', [0, 1, -1, 0, 0, 0]],
    ['rotate(-90)', [0, -1, 1, 0, 0, 0]],
    ['rotate(180)', [-1, 0, -0, -1, 0, 0]],
    ['skewX(45)', [1, 0, 1, 1, 0, 0]],
    ['skewY(45)', [1, 1, 0, 1, 0, 0]],
    ['', [...IDENTITY]],
  ])('%s', (text, expected) => {
    close(matrix(text), expected);
  });

  test('rotate(a cx cy) rotates about (cx, cy)', () => {
    const m = matrix('rotate(90 10 20)');
    close(apply(m, 10, 20), [10, 20]);
    close(apply(m, 11, 20), [10, 21]);
    close(matrix('rotate(30 10 20)'), matrix('translate(10 20) rotate(30) translate(-10 -20)'));
  });

  test('a list applies right to left: "translate(10) scale(2)" scales first', () => {
    close(apply(matrix('translate(10) scale(2)'), 1, 1), [12, 2]);
    close(apply(matrix('scale(2) translate(10)'), 1, 1), [22, 2]);
    close(
      matrix('translate(10),scale(2)  rotate(45)'),
      multiply(multiply(matrix('translate(10)'), matrix('scale(2)')), matrix('rotate(45)')),
    );
  });

  test.each([
    'rotate(a)',
    'rotate(1 2)',
    'scale()',
    'matrix(1 2 3)',
    'translate(1 2 3)',
    'spin(3)',
    'translate(1',
    'translate(1) junk',
    ', translate(1)',
    'translate(NaN)',
  ])('rejects %s', (text) => {
    expect(parseTransform(text)).toHaveProperty('error');
  });

  test('similarity and stretch', () => {
    expect(isSimilarity(matrix('rotate(33) scale(3)'))).toBe(true);
    expect(isSimilarity(matrix('scale(-2 2)'))).toBe(true);
    expect(isSimilarity(matrix('scale(2 1)'))).toBe(false);
    expect(isSimilarity(matrix('skewX(5)'))).toBe(false);
    expect(maxStretch(matrix('scale(3 0.5) rotate(20)'))).toBeCloseTo(3, 12);
  });
});

describe('transforms in the loader', () => {
  const line = '<line id="l" x1="0" y1="0" x2="10" y2="0"/>';
  const segmentOf = (transforms) => {
    let content = line;
    for (const t of [...transforms].reverse()) content = `<g transform="${t}">${content}</g>`;
    const level = load(
      hole({ walls: `<rect id="border" x="10" y="10" width="380" height="180"/>${content}` }),
    );
    expect(level.errors).toEqual([]);
    return level.walls.find((w) => w.id === 'l').segments[0];
  };

  test('nest from the layer down to the object, outermost first', () => {
    const text = hole({
      walls: null,
      layers: layer(
        'walls',
        `<rect id="border" x="10" y="10" width="380" height="180" transform="translate(-100,0) translate(100)"/><g transform="scale(2)"><line id="l" x1="50" y1="20" x2="60" y2="20" transform="rotate(90 50 20)"/></g>`,
        'transform="translate(0,0)"',
      ),
    });
    const level = load(text);
    expect(level.errors).toEqual([]);
    expect(level.walls.find((w) => w.id === 'l').segments).toEqual([[100, 40, 100, 60]]);
  });

  test.each([
    [['matrix(0 1 -1 0 200 50)'], [200, 50, 200, 60]],
    [['translate(100 50)'], [100, 50, 110, 50]],
    [
      ['translate(100 50)', 'scale(3)'],
      [100, 50, 130, 50],
    ],
    [
      ['translate(100 50)', 'rotate(90)'],
      [100, 50, 100, 60],
    ],
    [['rotate(180 105 50)'], [210, 100, 200, 100]],
    [
      ['translate(100 50)', 'skewY(45)'],
      [100, 50, 110, 60],
    ],
    [
      ['translate(100 50)', 'skewX(45)', 'rotate(90)'],
      [100, 50, 110, 60],
    ],
  ])('%j puts the line at %j', (transforms, expected) => {
    expect(segmentOf(transforms)).toEqual(expected);
  });

  test('scale(0) on a gameplay object is an error naming the element with the transform', () => {
    const walls = `<rect id="border" x="10" y="10" width="380" height="180"/><g id="flat" transform="scale(0)"><line id="l1" x1="0" y1="0" x2="10" y2="0"/><line id="l2" x1="0" y1="0" x2="10" y2="5"/></g>`;
    const level = load(hole({ walls }));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_SINGULAR', element: 'flat' }),
    ]);
    expect(level.errors[0].message).toMatch(/scale\(0\)/);
  });

  test('scale(0) on the tee is an error too', () => {
    const level = load(
      hole({ tee: '<circle id="tee" cx="50" cy="100" r="5" transform="scale(0)"/>' }),
    );
    expect(errorCodes(level)).toEqual(['TRANSFORM_SINGULAR']);
  });

  test('an unreadable transform on a gameplay object or layer is an error', () => {
    const bad = load(
      hole({
        walls: '<rect id="border" x="10" y="10" width="380" height="180" transform="rotate(x)"/>',
      }),
    );
    expect(bad.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_INVALID', element: 'border' }),
    ]);
    const onLayer = load(
      hole().replace('id="layer-walls"', 'id="layer-walls" transform="scale(1,"'),
    );
    expect(onLayer.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_INVALID', element: 'layer-walls' }),
    ]);
  });

  test('an unreadable transform in decoration is no error for the loader', () => {
    expect(
      load(hole({ layers: layer('Art', '<g transform="oops"><rect width="5" height="5"/></g>') }))
        .ok,
    ).toBe(true);
  });

  test('but it is for a gameplay sublayer inside it', () => {
    const inner = layer(
      'walls',
      '<rect id="border" x="10" y="10" width="380" height="180"/>',
      'id="w"',
    );
    const level = load(
      hole({ walls: null, layers: `<g id="outer" transform="oops">${inner}</g>` }),
    );
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'TRANSFORM_INVALID', element: 'outer' }),
    ]);
  });

  test('transforms that push coordinates beyond 1e6 are errors', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/><line id="far" x1="0" y1="0" x2="1" y2="0" transform="translate(2e6)"/>';
    expect(load(hole({ walls })).errors).toEqual([
      expect.objectContaining({ code: 'COORDINATE_OUT_OF_RANGE', element: 'far' }),
    ]);
  });

  test('all segments stay inside the viewBox they were drawn in, in the built-in transform kinds', () => {
    const level = load(
      hole({
        walls:
          '<g transform="rotate(30 200 100)"><rect id="border" x="100" y="60" width="200" height="80"/></g>',
        tee: '<circle id="tee" cx="150" cy="100" r="5"/>',
        cup: '<circle id="cup" cx="250" cy="100" r="8"/>',
      }),
    );
    expect(level.errors).toEqual([]);
    for (const [x1, y1, x2, y2] of allSegments(level)) {
      for (const [x, y] of [
        [x1, y1],
        [x2, y2],
      ]) {
        expect(x).toBeGreaterThan(0);
        expect(x).toBeLessThan(400);
        expect(y).toBeGreaterThan(0);
        expect(y).toBeLessThan(200);
      }
    }
  });
});
