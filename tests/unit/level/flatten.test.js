import { arcPoint, arcToCentre, flattenSubpath } from '../../../shared/level/flatten.js';
import { distanceToSegment } from '../../../shared/level/geometry.js';
import { parsePathData } from '../../../shared/level/path.js';
import { parseTransform } from '../../../shared/level/transform.js';
import { arcBomb } from '../../fixtures/levels/hostile.js';
import { allSegments, errorCodes, hole, layer, load } from './svg.js';

const matrix = (t) => /** @type {any} */ (parseTransform(t)).matrix;
/** Distance from a point to the nearest segment of a list. */
const toPolyline = (x, y, segments) => Math.min(...segments.map((s) => distanceToSegment(x, y, s)));
const segmentsOf = (points, closed) => {
  const out = [];
  for (let i = 0; i + 1 < points.length; i += 1) out.push([...points[i], ...points[i + 1]]);
  if (closed) out.push([...points[points.length - 1], ...points[0]]);
  return out;
};
const flatten = (d, transform, tol) => {
  const [sub] = /** @type {any} */ (parsePathData(d)).subpaths;
  const line = /** @type {any} */ (flattenSubpath(sub, matrix(transform), tol, 4096));
  expect(line.stop).toBeUndefined();
  return segmentsOf(line.points, line.closed);
};

describe('arcs follow the SVG 2 implementation notes', () => {
  test('endpoint to centre: the four flag combinations pick the four arcs', () => {
    const cases = [
      // y points down, so a positive angle (sweep 1) turns clockwise on the page.
      [false, false, [10, 0], -Math.PI / 2],
      [false, true, [0, 10], Math.PI / 2],
      [true, false, [0, 10], -1.5 * Math.PI],
      [true, true, [10, 0], 1.5 * Math.PI],
    ];
    for (const [largeArc, sweep, centre, dtheta] of cases) {
      const a = /** @type {any} */ (arcToCentre([0, 0], 10, 10, 0, largeArc, sweep, [10, 10]));
      expect([a.cx, a.cy]).toEqual(centre.map((v) => expect.closeTo(v, 9)));
      expect(a.dtheta).toBeCloseTo(dtheta, 12);
      const end = arcPoint(a, a.theta1 + a.dtheta);
      expect(end[0]).toBeCloseTo(10, 9);
      expect(end[1]).toBeCloseTo(10, 9);
    }
  });

  test('radii too small to reach the end point are scaled up', () => {
    const a = /** @type {any} */ (arcToCentre([0, 0], 1, 1, 0, false, true, [20, 0]));
    expect(a.rx).toBeCloseTo(10, 12);
    expect(a.ry).toBeCloseTo(10, 12);
    expect([a.cx, a.cy]).toEqual([expect.closeTo(10, 9), expect.closeTo(0, 9)]);
    expect(Math.abs(a.dtheta)).toBeCloseTo(Math.PI, 12);
  });

  test('negative radii are taken as their absolute values, and the x-axis rotation is honoured', () => {
    const a = /** @type {any} */ (arcToCentre([0, 0], -20, -10, 90, false, true, [0, 40]));
    expect(a.rx).toBeCloseTo(20, 9);
    expect(a.ry).toBeCloseTo(10, 9);
    const mid = arcPoint(a, a.theta1 + a.dtheta / 2);
    // With the major axis turned vertical, the arc bulges 10 to one side of the chord.
    expect(Math.abs(mid[0])).toBeCloseTo(10, 9);
    expect(mid[1]).toBeCloseTo(20, 9);
  });

  test('a zero radius makes a straight line, equal end points drop the arc', () => {
    expect(arcToCentre([0, 0], 0, 5, 0, false, true, [10, 0])).toBe('line');
    expect(arcToCentre([0, 0], 5, 0, 0, false, true, [10, 0])).toBe('line');
    expect(arcToCentre([3, 4], 5, 5, 0, false, true, [3, 4])).toBe('omit');
    expect(flatten('M 0 0 A 0 5 0 0 1 10 0', '', 0.1)).toEqual([[0, 0, 10, 0]]);
    expect(flatten('M 0 0 A 5 5 0 0 1 0 0 L 10 0', '', 0.1)).toEqual([[0, 0, 10, 0]]);
  });
});

describe('flattening stays within the tolerance', () => {
  const tol = 0.25;

  test('a circle: every vertex on it, every chord within tol of it', () => {
    const segments = flatten('M 100 0 A 100 100 0 1 1 -100 0 A 100 100 0 1 1 100 0 Z', '', tol);
    for (const [x, y] of segments) expect(Math.hypot(x, y)).toBeCloseTo(100, 9);
    for (let k = 0; k < 1000; k += 1) {
      const t = (k / 1000) * 2 * Math.PI;
      expect(toPolyline(100 * Math.cos(t), 100 * Math.sin(t), segments)).toBeLessThanOrEqual(tol);
    }
    // ...and not absurdly finer than needed: sagitta r(1 - cos(π/n)) ≤ tol gives n ≈ 45.
    expect(segments.length).toBeLessThan(60);
  });

  test('cubic and quadratic Béziers', () => {
    const cubic = flatten('M 0 0 C 0 200 300 -100 300 100', '', tol);
    for (let k = 0; k <= 600; k += 1) {
      const t = k / 600;
      const u = 1 - t;
      const x = 3 * u * t * t * 300 + t * t * t * 300;
      const y = 3 * u * u * t * 200 - 3 * u * t * t * 100 + t * t * t * 100;
      expect(toPolyline(x, y, cubic)).toBeLessThanOrEqual(tol);
    }
    const quad = flatten('M 0 0 Q 150 300 300 0', '', tol);
    for (let k = 0; k <= 600; k += 1) {
      const t = k / 600;
      expect(toPolyline(300 * t, 2 * (1 - t) * t * 300, quad)).toBeLessThanOrEqual(tol);
    }
  });

  test('an arc under non-uniform scale is the arc of the scaled ellipse', () => {
    // A half circle of radius 10 around (10, 0), drawn under scale(6, 2): a half ellipse
    // with semi-axes 60 and 20 around (60, 0) in root units.
    const segments = flatten('M 0 0 A 10 10 0 0 1 20 0', 'scale(6 2)', tol);
    for (const [x, y] of segments) expect(((x - 60) / 60) ** 2 + (y / 20) ** 2).toBeCloseTo(1, 9);
    for (let k = 0; k <= 1000; k += 1) {
      const t = Math.PI + (k / 1000) * Math.PI;
      expect(toPolyline(60 + 60 * Math.cos(t), 20 * Math.sin(t), segments)).toBeLessThanOrEqual(
        tol,
      );
    }
    expect(segments[0].slice(0, 2)).toEqual([0, 0]);
    expect(segments[segments.length - 1].slice(2)).toEqual([120, 0]);
  });

  test('an arc under skew and rotation keeps its end points and stays within tol', () => {
    const segments = flatten(
      'M 0 0 A 30 10 20 1 0 40 10',
      'rotate(15) skewX(25) scale(1.5 0.7)',
      tol,
    );
    const m = matrix('rotate(15) skewX(25) scale(1.5 0.7)');
    const a = /** @type {any} */ (arcToCentre([0, 0], 30, 10, 20, true, false, [40, 10]));
    for (let k = 0; k <= 1000; k += 1) {
      const [lx, ly] = arcPoint(a, a.theta1 + (a.dtheta * k) / 1000);
      const x = m[0] * lx + m[2] * ly + m[4];
      const y = m[1] * lx + m[3] * ly + m[5];
      expect(toPolyline(x, y, segments)).toBeLessThanOrEqual(tol);
    }
    const end = [m[0] * 40 + m[2] * 10 + m[4], m[1] * 40 + m[3] * 10 + m[5]];
    expect(segments[segments.length - 1][2]).toBeCloseTo(end[0], 12);
    expect(segments[segments.length - 1][3]).toBeCloseTo(end[1], 12);
  });
});

describe('the loader flattens with r/20', () => {
  test('a round bumper stays within a twentieth of the ball radius of the true circle', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/><circle id="bumper" cx="200" cy="100" r="40"/>';
    const level = load(hole({ walls }));
    const bumper = level.walls.find((w) => w.id === 'bumper').segments;
    const tol = level.ball.r / 20;
    for (let k = 0; k < 600; k += 1) {
      const t = (k / 600) * 2 * Math.PI;
      expect(
        toPolyline(200 + 40 * Math.cos(t), 100 + 40 * Math.sin(t), bumper),
      ).toBeLessThanOrEqual(tol + 1e-6);
    }
  });

  test('a smaller ball means a finer polyline', () => {
    const walls =
      '<rect id="border" x="10" y="10" width="380" height="180"/><circle id="bumper" cx="200" cy="100" r="40"/>';
    const big = load(hole({ walls })).walls[1].segments.length;
    const small = load(hole({ walls, tee: '<circle id="tee" cx="50" cy="100" r="1"/>' })).walls[1]
      .segments.length;
    expect(small).toBeGreaterThan(big * 2);
  });

  test('an arc wall in a scaled layer is flattened in root units', () => {
    const arcs = layer(
      'walls',
      '<path id="bowl" d="m 10,50 a 40,40 0 1 1 80,0 40,40 0 1 1 -80,0 z"/>',
      'transform="scale(4 2)"',
    );
    const level = load(
      hole({
        walls: null,
        layers: arcs,
        tee: '<circle id="tee" cx="120" cy="100" r="5"/>',
        cup: '<circle id="cup" cx="280" cy="100" r="8"/>',
      }),
    );
    expect(level.errors).toEqual([]);
    for (const [x, y] of allSegments(level).map((s) => s.slice(0, 2))) {
      expect(((x - 200) / 160) ** 2 + ((y - 100) / 80) ** 2).toBeCloseTo(1, 5);
    }
  });
});

describe('a curve the tolerance cannot follow, and the segment budget', () => {
  const BUMPER =
    '<rect id="border" x="10" y="10" width="380" height="180"/><circle id="bumper" cx="200" cy="100" r="40"/>';

  test('a huge arc around a tiny ball is an error naming it, never a coarser polyline', () => {
    // R = 4e5 within r/20 = 5e-5 takes about 2e5 pieces; the limit is 4096 a curve.
    const level = load(
      hole({
        viewBox: '0 0 999000 999000',
        walls: '<path id="p" d="M100000 500000 a400000 400000 0 1 1 0 1"/>',
        tee: '<circle id="tee" cx="5" cy="5" r="0.001"/>',
        cup: '<circle id="cup" cx="500" cy="5" r="0.01"/>',
      }),
    );
    expect(errorCodes(level)).toEqual(['CURVE_TOO_FINE']);
    expect(level.errors[0].element).toBe('p');
    expect(level.errors[0].message).toMatch(
      /^Path "p" in layer "walls" has an arc too large for the ball: following it within 0\.00005 units \(1\/20 of the ball radius\) takes more than 4096 segments\. Fix: The curve is too large for the ball/,
    );
    expect(level.walls.map((w) => w.id)).toEqual([]);
  });

  test('a cubic too large for the ball is an error too', () => {
    const level = load(
      hole({
        walls: `<rect id="border" x="10" y="10" width="380" height="180"/><path id="c" d="M 100 100 C 100 -900000 300 900000 300 100"/>`,
        tee: '<circle id="tee" cx="50" cy="100" r="0.001"/>',
      }),
    );
    expect(errorCodes(level)).toEqual(['CURVE_TOO_FINE']);
    expect(level.errors[0]).toMatchObject({ element: 'c' });
    expect(level.errors[0].message).toMatch(/has a curve too large for the ball/);
    expect(level.walls.map((w) => w.id)).toEqual(['border']);
  });

  test('the per-curve limit is a hard line: at it the curve is exact, one below it is an error', () => {
    const full = load(hole({ walls: BUMPER }));
    // A circle is two half arcs of n pieces each; no piece of an arc is collinear with the next.
    const pieces = full.walls[1].segments.length / 2;
    expect(Number.isInteger(pieces) && pieces > 8).toBe(true);
    const atLimit = load(hole({ walls: BUMPER }), { limits: { maxSegmentsPerCurve: pieces } });
    expect(atLimit.errors).toEqual([]);
    expect(atLimit.walls).toEqual(full.walls);
    const below = load(hole({ walls: BUMPER }), { limits: { maxSegmentsPerCurve: pieces - 1 } });
    expect(errorCodes(below)).toEqual(['CURVE_TOO_FINE']);
    expect(below.errors[0].element).toBe('bumper');
    expect(below.errors[0].message).toMatch(`takes more than ${pieces - 1} segments`);
  });

  test('flattening refuses a curve over the budget before computing any of its points', () => {
    const circle = /** @type {any} */ (parsePathData('M 240 100 A 40 40 0 0 1 160 100'))
      .subpaths[0];
    // A half circle of R = 40 within 0.25 takes 15 pieces.
    const budget = { left: 15 };
    const stopped = flattenSubpath(circle, matrix(''), 0.25, 4096, budget);
    expect(stopped).toEqual({ stop: 'budget', item: 0 });
    // The start point claimed one piece; the arc's pieces were never claimed nor computed.
    expect(budget.left).toBe(14);
    const exact = { left: 16 };
    const line = /** @type {any} */ (flattenSubpath(circle, matrix(''), 0.25, 4096, exact));
    expect([line.points.length, exact.left]).toEqual([16, 0]);
    expect(flattenSubpath(circle, matrix(''), 0.25, 15).stop).toBeUndefined();
    expect(flattenSubpath(circle, matrix(''), 0.25, 14)).toEqual({ stop: 'curve', item: 0 });
  });

  test('over the budget: the element that went over and every later one are left out', () => {
    const full = load(hole({ walls: BUMPER }));
    const bumperPieces = full.walls[1].segments.length; // its points: a closed polyline
    const walls = `${BUMPER}<line id="late" x1="100" y1="30" x2="100" y2="60"/>`;
    // The border claims 5 (start and four sides), the bumper one short of its points.
    const level = load(hole({ walls }), { limits: { maxSegments: 5 + bumperPieces - 1 } });
    expect(errorCodes(level)).toEqual(['TOO_MANY_SEGMENTS']);
    expect(level.errors[0].element).toBe('bumper');
    expect(level.errors[0].message).toMatch(
      /more than \d+ segments \(reached at Circle "bumper" in layer "walls"\)/,
    );
    expect(level.walls.map((w) => w.id)).toEqual(['border']);
    // With exactly enough for the bumper, the late line is what goes over.
    const tight = load(hole({ walls }), { limits: { maxSegments: 5 + bumperPieces } });
    expect(tight.errors[0]).toMatchObject({ code: 'TOO_MANY_SEGMENTS', element: 'late' });
    expect(tight.walls.map((w) => w.id)).toEqual(['border', 'bumper']);
  });

  test('the arc bomb (3600 arcs of 2400 pieces in one path) stops at the budget', () => {
    const level = load(arcBomb(60, 3600));
    expect(level.errors).toEqual([
      expect.objectContaining({ code: 'TOO_MANY_SEGMENTS', element: 'bomb' }),
      expect.objectContaining({ code: 'RENDER_BUDGET_EXCEEDED', element: 'bomb' }),
    ]);
    expect(level.walls.map((w) => w.id)).toEqual(['border']);
    expect(allSegments(level).length).toBeLessThanOrEqual(20000);
  });
});
