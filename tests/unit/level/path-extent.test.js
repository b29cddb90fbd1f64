import { arcRadius, pathExtent, pointsExtent } from '../../../shared/level/path-extent.js';

describe('pathExtent reads path data in one scan', () => {
  test('lines, absolute and relative, with implicit repeats and closing', () => {
    const e = pathExtent('M10 10 l 10 0 0 10 H 0 z m 5 5');
    expect(e).toMatchObject({ minX: 0, minY: 10, maxX: 20, maxY: 20 });
    // |Δx| + ... : 10 (l), 0, 20 (H), 10 back to the start (z); |Δy|: 0, 10, 0, 10.
    expect([e.travelX, e.travelY]).toEqual([40, 20]);
    expect({ vertices: e.vertices, subpaths: e.subpaths, edges: e.edges }).toEqual({
      vertices: 6,
      subpaths: 2,
      edges: 4,
    });
  });

  test('curves count their control polygon, smooth ones the reflected control point', () => {
    const e = pathExtent('M0 0 C 0 10 10 10 10 0 S 20 -10 20 0');
    expect(e).toMatchObject({ minX: 0, minY: -10, maxX: 20, maxY: 10 });
    expect(e.travelY).toBe(40);
    expect(e.edges).toBe(6);
    const q = pathExtent('M0 0 Q 5 10 10 0 T 20 0');
    expect(q).toMatchObject({ minY: -10, maxY: 10, travelY: 40 });
  });

  test('arc flags may be packed without separators', () => {
    expect(pathExtent('M0 0 a1 1 0 1010 0').vertices).toBe(2);
    expect(pathExtent('M0 0 a1 1 0 1 0 10 0')).toEqual(pathExtent('M0 0 a1 1 0 1010 0'));
  });

  test('an arc counts the ellipse it lies on, with radii too small scaled up (SVG 2, F.6.6)', () => {
    expect(arcRadius(0, 0, 10, 0, 5, 5, 0)).toBe(5);
    // Radii of 1 for a chord of 10: scaled by sqrt(25) to 5.
    expect(arcRadius(0, 0, 10, 0, 1, 1, 0)).toBeCloseTo(5, 9);
    // A thin ellipse across its short axis is scaled far up, with its long radius.
    expect(arcRadius(0, 0, 0, 1, 1000, 0.001, 0)).toBeCloseTo(500000, 3);
    expect(arcRadius(0, 0, 10, 0, 0, 5, 0)).toBe(0);
    const e = pathExtent('M0 0 A 1 1 0 0 1 10 0');
    expect(e).toMatchObject({ minX: -10, maxX: 10, travelY: 20 });
  });

  test('stops at the first error, as a browser draws a path up to it', () => {
    expect(pathExtent('M0 0 L 10 10 L x 5 L 20 20')).toMatchObject({ vertices: 2, maxX: 10 });
    expect(pathExtent('L 10 10').vertices).toBe(0);
    expect(pathExtent('M0 0 L 1e999 5').vertices).toBe(1);
    expect(pathExtent('M0 0 z 5 5').vertices).toBe(2);
  });

  test('is linear: 100,000 commands in well under a second', () => {
    const d = `M0 0${' l1 2'.repeat(100000)}`;
    const e = pathExtent(d);
    expect(e.vertices).toBe(100001);
    expect(e.travelY).toBe(200000);
  });
});

describe('pointsExtent reads polyline and polygon points', () => {
  test('pairs of numbers; a polygon closes', () => {
    expect(pointsExtent('0,0 10,0 10,10', false)).toMatchObject({
      travelX: 10,
      travelY: 10,
      vertices: 3,
      edges: 2,
    });
    expect(pointsExtent('0,0 10,0 10,10', true)).toMatchObject({
      travelX: 20,
      travelY: 20,
      edges: 3,
    });
    expect(pointsExtent('', true).vertices).toBe(0);
  });
});
