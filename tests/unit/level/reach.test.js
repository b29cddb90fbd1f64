/**
 * The route checks (shared/level/reach.js) claim only what they prove. Every 'yes' comes with
 * a route, which these tests check independently of the grid: each straight piece keeps the
 * ball a radius clear of every wall, out of water (and, leaving the page, out of the cup).
 * Every 'no' is checked against scenes whose answer is known exactly (a gap between two wall
 * ends lets the ball through when it is at least a ball diameter wide), and against other
 * grids, which may decide more or less but never the opposite.
 */
import { distanceToSegment, pointInPolygon } from '../../../shared/level/geometry.js';
import { checkRoutes } from '../../../shared/level/reach.js';
import { passable } from '../../../shared/level/route-flood.js';
import { buildRouteGrid, cellOf, centreOf } from '../../../shared/level/route-grid.js';

/** A deterministic pseudo-random sequence in [0, 1). */
function random(seed) {
  let s = seed;
  return () => {
    s = (s * 1103515245 + 12345) % 2147483648;
    return s / 2147483648;
  };
}

/** Segment-to-segment distance, written independently of reach.js. */
function segmentsApart(p, s) {
  const cross = (ax, ay, bx, by) => ax * by - ay * bx;
  const [px, py, qx, qy] = p;
  const [sx, sy, tx, ty] = s;
  const d = cross(qx - px, qy - py, tx - sx, ty - sy);
  if (d !== 0) {
    const u = cross(sx - px, sy - py, tx - sx, ty - sy) / d;
    const v = cross(sx - px, sy - py, qx - px, qy - py) / d;
    if (u >= 0 && u <= 1 && v >= 0 && v <= 1) return 0;
  }
  return Math.min(
    distanceToSegment(px, py, s),
    distanceToSegment(qx, qy, s),
    distanceToSegment(sx, sy, p),
    distanceToSegment(tx, ty, p),
  );
}

/** Fails unless the route is one the ball can roll; `kind` says where it must end. */
function expectRollable(scene, route, kind) {
  const { radius: r, segments, water, cup, viewBox } = scene;
  const [vx, vy, vw, vh] = viewBox;
  const onPage = (p) => p.x >= vx && p.x <= vx + vw && p.y >= vy && p.y <= vy + vh;
  expect(route[0]).toEqual({ x: scene.tee.x, y: scene.tee.y });
  // The worst of each over the whole route, asserted once.
  let wallClearance = Infinity;
  let waterClearance = Infinity;
  let cupClearance = Infinity;
  let wet = false;
  let offPage = false;
  let shortest = Infinity;
  for (let k = 1; k < route.length; k += 1) {
    const piece = [route[k - 1].x, route[k - 1].y, route[k].x, route[k].y];
    for (const s of segments) wallClearance = Math.min(wallClearance, segmentsApart(piece, s));
    for (const polygon of water) {
      wet ||= pointInPolygon(piece[0], piece[1], polygon);
      for (let a = 0; a < polygon.length; a += 1) {
        const edge = [...polygon[a], ...polygon[(a + 1) % polygon.length]];
        waterClearance = Math.min(waterClearance, segmentsApart(piece, edge));
      }
    }
    cupClearance = Math.min(cupClearance, distanceToSegment(cup.x, cup.y, piece));
    offPage ||= !onPage(route[k - 1]) || !onPage(route[k]);
    shortest = Math.min(shortest, Math.hypot(piece[2] - piece[0], piece[3] - piece[1]));
  }
  expect(wallClearance).toBeGreaterThanOrEqual(r);
  expect(waterClearance).toBeGreaterThan(0);
  expect(wet).toBe(false);
  expect(shortest).toBeGreaterThan(0);
  const last = route[route.length - 1];
  if (kind === 'escape') {
    expect(cupClearance).toBeGreaterThan(cup.r);
    expect(onPage(last)).toBe(false);
  } else {
    expect(offPage).toBe(false);
    expect(Math.hypot(last.x - cup.x, last.y - cup.y)).toBeLessThanOrEqual(cup.r);
  }
}

/** Checks the routes behind every 'yes'; returns the result. */
function routes(scene, options) {
  const result = checkRoutes(scene, options);
  if (result.open === 'yes') expectRollable(scene, result.escapeRoute, 'escape');
  else expect(result.escapeRoute).toBeNull();
  if (result.cup === 'yes') expectRollable(scene, result.cupRoute, 'cup');
  else expect(result.cupRoute).toBeNull();
  return result;
}

/** A 400 × 200 box, tee (50, 100) of radius 5, cup (330, 100) of radius 8. */
const BOX = [
  [10, 10, 390, 10],
  [390, 10, 390, 190],
  [390, 190, 10, 190],
  [10, 190, 10, 10],
];
const scene = (parts = {}) => ({
  viewBox: [0, 0, 400, 200],
  radius: 5,
  tee: { x: 50, y: 100 },
  cup: { x: 330, y: 100, r: 8 },
  segments: BOX,
  water: [],
  ...parts,
});
/** The box with a gap of width w in its right side, centred on y = 100. */
const gapRight = (w) => [
  [10, 10, 390, 10],
  [390, 10, 390, 100 - w / 2],
  [390, 100 + w / 2, 390, 190],
  [390, 190, 10, 190],
  [10, 190, 10, 10],
];
/** The box cut by a wall at x = 200 with a gap of width w centred on y = 100. */
const gapDam = (w) => [...BOX, [200, 10, 200, 100 - w / 2], [200, 100 + w / 2, 200, 190]];

describe('the grid', () => {
  const next = random(7);
  const segments = Array.from({ length: 16 }, () => [
    next() * 100,
    next() * 50,
    next() * 100,
    next() * 50,
  ]);
  const pond = Array.from({ length: 9 }, (_, k) => [
    50 + (10 + 12 * next()) * Math.cos((2 * Math.PI * k) / 9 + (k % 2)),
    25 + (10 + 12 * next()) * Math.sin((2 * Math.PI * k) / 9),
  ]);
  const r = 3;
  const plane = { ...scene(), viewBox: [0, 0, 100, 50], radius: r, segments, water: [pond] };
  const nearest = (x, y, list) => {
    let d = Infinity;
    for (const s of list) d = Math.min(d, distanceToSegment(x, y, s));
    return d;
  };
  const pondEdges = pond.map((p, a) => [...p, ...pond[(a + 1) % pond.length]]);
  const { grid } = buildRouteGrid(plane, 1);

  test('holds the exact distance to the walls at every cell centre near a wall', () => {
    let near = 0;
    for (let k = 0; k < grid.nx * grid.ny; k += 1) {
      const { x, y } = centreOf(grid, k);
      const d = nearest(x, y, segments);
      // Within r + 2 cells (all any test needs) exactly; beyond, at least that far.
      if (d < r + 2 - 1e-9) {
        expect(grid.wall[k]).toBeCloseTo(d, 12);
        near += 1;
      } else expect(grid.wall[k]).toBeGreaterThanOrEqual(Math.min(d, r + 2) - 1e-9);
    }
    expect(near).toBeGreaterThan(1500);
    expect(cellOf(grid, -1e9, 0)).toBe(-1);
  });

  test('knows which centres are in water, and lets a route through a cell unless it must not', () => {
    const h = Math.SQRT1_2;
    let wet = 0;
    let blocked = 0;
    const pass = passable(grid);
    for (let k = 0; k < grid.nx * grid.ny; k += 1) {
      const { x, y } = centreOf(grid, k);
      const edge = nearest(x, y, pondEdges);
      const inWater = pointInPolygon(x, y, pond);
      if (edge > 1e-9) expect(Boolean(grid.wet[k])).toBe(inWater);
      wet += inWater ? 1 : 0;
      const d = nearest(x, y, segments);
      const onPage = x + 0.5 >= 0 && x - 0.5 <= 100 && y + 0.5 >= 0 && y - 0.5 <= 50;
      // A cell is closed only when no point of it could hold the ball: wholly too near a
      // wall, wholly in water, or off the page (thresholds aside, where rounding decides).
      if (Math.abs(d + h - r) > 1e-6 && Math.abs(edge - h) > 1e-6) {
        const open = d + h >= r && !(inWater && edge > h) && onPage;
        expect(Boolean(pass[k])).toBe(open);
        blocked += open ? 0 : 1;
      }
    }
    expect(wet).toBeGreaterThan(500);
    expect(blocked).toBeGreaterThan(1500);
  });
});

describe('leaving the page', () => {
  test('a closed box: proved closed, the cup proved reachable', () => {
    expect(routes(scene())).toMatchObject({ open: 'no', cup: 'yes', unknownBecause: null });
  });

  test.each([4, 8, 9.5, 10.5, 12, 30])(
    'a gap %d wide lets the ball (diameter 10) out exactly when it is at least 10 wide',
    (w) => {
      const result = routes(scene({ segments: gapRight(w) }));
      // Never wrong; undecided only within 2 of the ball's width.
      expect([w >= 10 ? 'yes' : 'no', ...(Math.abs(w - 10) < 2 ? ['unknown'] : [])]).toContain(
        result.open,
      );
      if (result.open === 'yes') {
        expect(result.escape.x).toBe(400);
        expect(Math.abs(result.escape.y - 100)).toBeLessThan(w / 2);
      }
      if (result.open === 'unknown') expect(result.unknownBecause).toBe('narrow');
    },
  );

  test('a gap within a hair of the ball is refined, then left undecided rather than guessed', () => {
    for (const w of [9.98, 10.02]) {
      const result = routes(scene({ segments: gapRight(w) }));
      expect(result.open).toBe('unknown');
      expect(result.unknownBecause).toBe('narrow');
      // Three grids: 2.5, 1.25 and 0.625 (the next one is over the budget).
      expect(result.cell).toBe(0.625);
    }
  });

  test('a way out through water is no way out, and neither is one only across the cup', () => {
    const pond = [
      [370, 60],
      [420, 60],
      [420, 140],
      [370, 140],
    ];
    expect(routes(scene({ segments: gapRight(60), water: [pond] })).open).toBe('no');
    // A narrower pond leaves room around it: the ball gets out.
    const narrow = pond.map(([x, y]) => [x, y === 60 ? 80 : 120]);
    expect(routes(scene({ segments: gapRight(60), water: [narrow] })).open).toBe('yes');
    // The cup fills the gap: crossing it slowly holes the ball, so no escape is claimed.
    const result = routes(scene({ segments: gapRight(14), cup: { x: 390, y: 100, r: 8 } }));
    expect(result.open).not.toBe('yes');
    expect(result.cup).toBe('yes');
  });
});

describe('reaching the cup', () => {
  test.each([4, 8, 9.5, 10.5, 12, 30])(
    'a gap %d wide in a dam lets the ball (diameter 10) to the cup exactly when at least 10 wide',
    (w) => {
      const result = routes(scene({ segments: gapDam(w) }));
      expect([w >= 10 ? 'yes' : 'no', ...(Math.abs(w - 10) < 2 ? ['unknown'] : [])]).toContain(
        result.cup,
      );
      expect(result.open).toBe('no');
    },
  );

  test('a ring of water around the cup makes it unreachable; a bridge through it does not', () => {
    // A wide annulus (radii 20 to 40) drawn as two half rings that overlap at their ends, the
    // way a designer draws a moat in two pieces.
    const arc = (r, from, to) =>
      Array.from({ length: 25 }, (_, k) => {
        const a = ((from + ((to - from) * k) / 24) * Math.PI) / 180;
        return [330 + r * Math.cos(a), 100 + r * Math.sin(a)];
      });
    const half = (from, to) => [...arc(40, from, to), ...arc(20, to, from)];
    const [top, bottom] = [half(-15, 195), half(165, 375)];
    expect(routes(scene({ water: [top, bottom] })).cup).toBe('no');
    // Two ponds with a dry bridge 20 wide between them at y = 100.
    const ponds = [
      [
        [250, 10],
        [280, 10],
        [280, 90],
        [250, 90],
      ],
      [
        [250, 110],
        [280, 110],
        [280, 190],
        [250, 190],
      ],
    ];
    expect(routes(scene({ water: ponds })).cup).toBe('yes');
    const closed = ponds.map((p) => p.map(([x, y]) => [x, y === 90 ? 101 : y === 110 ? 99 : y]));
    expect(routes(scene({ water: closed })).cup).toBe('no');
  });

  test('a tee and a cup squeezed against a wall still find their way onto the grid', () => {
    const segments = [...BOX, [20, 94.99, 360, 94.99]];
    const result = routes(
      scene({ segments, tee: { x: 50, y: 100 }, cup: { x: 330, y: 103, r: 8.0001 } }),
    );
    expect(result).toMatchObject({ open: 'no', cup: 'yes' });
  });
});

describe('giving up is said, never guessed', () => {
  test('walls far too long to check in the budget: unknown, because of the work', () => {
    const long = Array.from({ length: 4000 }, (_, i) => [0, 150 + (i % 40), 400, 190 - (i % 40)]);
    const result = routes(scene({ segments: [...BOX, ...long] }));
    expect(result).toMatchObject({ open: 'unknown', cup: 'unknown', unknownBecause: 'work' });
    expect(result.cell).toBeNull();
    // ...and so is a page far too large for the ball.
    const huge = routes(scene({ viewBox: [0, 0, 1e5, 1e5] }));
    expect(huge).toMatchObject({ open: 'unknown', cup: 'unknown', unknownBecause: 'work' });
  });

  test('a smaller budget decides less, never differently', () => {
    const full = routes(scene({ segments: gapDam(12) }));
    expect(full.cup).toBe('yes');
    expect(full.cell).toBeLessThan(2.5);
    const small = routes(scene({ segments: gapDam(12) }), { maxWork: 200000 });
    expect(small).toMatchObject({ cup: 'unknown', cell: 2.5, unknownBecause: 'narrow' });
  });

  test('random walls: grids of different sizes and alignments never contradict each other', () => {
    const next = random(11);
    let decided = 0;
    for (let n = 0; n < 8; n += 1) {
      const segments = [...BOX];
      for (let k = 0; k < 25; k += 1) {
        const x = 20 + next() * 360;
        const y = 20 + next() * 160;
        const a = next() * Math.PI;
        const len = 10 + next() * 80;
        const s = [x, y, x + len * Math.cos(a), y + len * Math.sin(a)];
        if (distanceToSegment(50, 100, s) > 12 && distanceToSegment(330, 100, s) > 15) {
          segments.push(s);
        }
      }
      if (n % 2) segments.splice(1, 1, [390, 10, 390, 80 + next() * 20]);
      const answers = [2.5, 1.7, 3.3].map((cell) => routes(scene({ segments }), { cell }));
      for (const key of ['open', 'cup']) {
        const said = new Set(answers.map((a) => a[key]).filter((a) => a !== 'unknown'));
        expect(said.size).toBeLessThanOrEqual(1);
        decided += said.size;
      }
    }
    expect(decided).toBeGreaterThan(12);
  });
});
