/**
 * Analytic references (issue 3): results the model fixes exactly, checked at every dt.
 */
import { DTS, SOLVERS, shoot, rectangle, rel, angleDiff, angle } from './helpers.js';

describe('parallel walls hit head-on', () => {
  // Walls x = 0 and x = 100, ball r = 5: the centre travels L = 90 between impacts, at
  // k^i v0 after the i-th, so impact i + 1 follows impact i by L / (k^i v0), and after n
  // impacts the energy is k^(2n) E0.
  const k = 0.8;
  const v0 = 200;
  const L = 90;
  const def = {
    segments: [
      [0, -1000, 0, 1000],
      [100, -1000, 100, 1000],
    ],
    radius: 5,
    restitution: k,
  };
  const n = 20;
  // Time of impact n: 45 / v0 + sum_{i=1}^{n-1} L / (k^i v0).
  let tLast = 45 / v0;
  for (let i = 1; i < n; i++) tLast += L / (k ** i * v0);

  test.each(DTS)('swept: impact gaps are L/(k^i v0) and energy k^(2n) E0 at dt = %f', (dtS) => {
    const result = shoot(def, { x: 50, y: 0, vx: v0, vy: 0 }, { dtS, maxTimeS: tLast + 0.01 });
    expect(result.contacts).toHaveLength(n);
    expect(rel(result.contacts[0].t, 45 / v0)).toBeLessThan(1e-13);
    for (let i = 1; i < n; i++) {
      const gap = result.contacts[i].t - result.contacts[i - 1].t;
      expect(rel(gap, L / (k ** i * v0))).toBeLessThan(1e-11);
      expect(result.contacts[i].x).toBe(i % 2 === 0 ? 95 : 5);
    }
    const energy = result.vx ** 2 + result.vy ** 2;
    expect(rel(energy, k ** (2 * n) * v0 ** 2)).toBeLessThan(1e-13);
    expect(result.vy).toBe(0);
  });

  test.each(DTS)('discrete: energy k^(2n) E0, impacts within a step of exact, dt = %f', (dtS) => {
    const result = shoot(
      def,
      { x: 50, y: 0, vx: v0, vy: 0 },
      { dtS, maxTimeS: tLast + 0.01, solver: 'discrete' },
    );
    expect(result.contacts).toHaveLength(n);
    let exact = 45 / v0;
    for (let i = 0; i < n; i++) {
      if (i > 0) exact += L / (k ** i * v0);
      // Detected at the end of the step in which the ball reached the wall.
      expect(result.contacts[i].t).toBeGreaterThanOrEqual(exact - 1e-9);
      expect(result.contacts[i].t).toBeLessThan(exact + dtS + 1e-9);
    }
    expect(rel(result.vx ** 2 + result.vy ** 2, k ** (2 * n) * v0 ** 2)).toBeLessThan(1e-13);
  });
});

describe('an axis-aligned box with k = 1', () => {
  // Unfolding: with k = 1 the speed profile is v0 - a t whatever the bounces, and the path
  // unfolds into a straight line of length v0^2 / (2a); the rest position is that end point
  // folded back into [r, W - r] x [r, H - r].
  const W = 300;
  const H = 200;
  const r = 5;
  const a = 10;
  const fold = (x, lo, hi) => {
    const span = hi - lo;
    let m = (x - lo) % (2 * span);
    if (m < 0) m += 2 * span;
    return lo + (m <= span ? m : 2 * span - m);
  };
  const def = { segments: rectangle(0, 0, W, H), radius: r, restitution: 1, rollDecelPerS2: a };
  const shots = [
    [150, 100, 120, 17],
    [40, 30, -33, -110],
    [260, 170, 95.5, -61.25],
    [100, 50, 0, 120],
    [7, 193, 84.8528137423857, 84.8528137423857],
  ];
  for (const solver of SOLVERS) {
    test.each(DTS)(`${solver}: rests where the unfolded path ends, dt = %f`, (dtS) => {
      for (const [x, y, vx, vy] of shots) {
        const v0 = Math.hypot(vx, vy);
        const L = (v0 * v0) / (2 * a);
        const result = shoot(def, { x, y, vx, vy }, { dtS, maxTimeS: 30, solver });
        expect(result.outcome).toBe('rest');
        expect(Math.abs(result.x - fold(x + (vx / v0) * L, r, W - r))).toBeLessThan(1e-9 * W);
        expect(Math.abs(result.y - fold(y + (vy / v0) * L, r, H - r))).toBeLessThan(1e-9 * W);
        expect(rel(result.restTime, v0 / a)).toBeLessThan(1e-12);
        expect(result.contacts.length).toBeGreaterThan(0);
      }
    });
  }
});

describe('stopping distance', () => {
  for (const solver of SOLVERS) {
    test.each(DTS)(`${solver}: a ball stops after v0^2/(2a), at v0/a, dt = %f`, (dtS) => {
      for (const [v0, a] of [
        [100, 40],
        [333.3, 7.5],
        [1, 1000],
      ]) {
        const ux = 0.6;
        const uy = -0.8;
        const result = shoot(
          { segments: [], radius: 5, rollDecelPerS2: a },
          { x: 10, y: 20, vx: v0 * ux, vy: v0 * uy },
          { dtS, maxTimeS: 100, solver },
        );
        const d = (v0 * v0) / (2 * a);
        expect(result.outcome).toBe('rest');
        expect(result.atRest).toBe(true);
        // Absolute error relative to the coordinates' magnitude (their rounding).
        const travelled = Math.hypot(result.x - 10, result.y - 20);
        expect(Math.abs(travelled - d)).toBeLessThan(1e-13 * Math.max(d, 20));
        expect(rel(result.restTime, v0 / a)).toBeLessThan(1e-12);
        expect(result.steps).toBe(Math.ceil(v0 / a / dtS - 1e-9));
        expect(result.t).toBe(result.steps * dtS);
        expect([result.vx, result.vy]).toEqual([0, 0]);
      }
    });
  }
});

describe('endpoint hits', () => {
  // A wall from (0, -200) to (0, 0); the ball comes from +x along y = b. For b > 0 it meets
  // the endpoint circle with the centre at (sqrt(r^2 - b^2), b), normal n = centre / r; for
  // b <= 0 it meets the face, normal (1, 0). Outgoing v' = v - (1 + k)(v . n) n.
  const r = 5;
  const k = 0.8;
  const v0 = 300;
  const def = { segments: [[0, -200, 0, 0]], radius: r, restitution: k };
  const offsets = Array.from({ length: 41 }, (_, i) => -r + (2 * r * i) / 40).concat([
    r * (1 - 1e-6),
    r * 1e-9,
    -r * 1e-9,
  ]);
  test.each(DTS)('swept: the outgoing velocity is exact at 44 offsets, dt = %f', (dtS) => {
    for (const b of offsets) {
      if (b >= r) continue;
      const cx = b > 0 ? Math.sqrt(r * r - b * b) : r;
      const n = b > 0 ? [cx / r, b / r] : [1, 0];
      const vn = -v0 * n[0];
      const expected = [-v0 - (1 + k) * vn * n[0], -(1 + k) * vn * n[1]];
      const result = shoot(def, { x: 100, y: b, vx: -v0, vy: 0 }, { dtS, maxTimeS: 1 });
      expect(result.contacts).toHaveLength(1);
      expect(Math.abs(result.contacts[0].x - cx)).toBeLessThan(1e-12 * 200);
      expect(result.contacts[0].y).toBe(b);
      expect(Math.hypot(result.vx - expected[0], result.vy - expected[1])).toBeLessThan(1e-12 * v0);
      expect(angleDiff(angle(result.vx, result.vy), angle(...expected))).toBeLessThan(1e-12);
    }
  });
});

describe('a 90-degree inside corner', () => {
  // Walls along +x and +y from the origin; any ball going into the corner leaves with
  // (vx, vy) -> (-k vx, -k vy), whether it meets the walls one after the other or at once.
  const def = (k) => ({
    segments: [
      [0, 0, 500, 0],
      [0, 0, 0, 500],
    ],
    radius: 5,
    restitution: k,
  });
  for (const solver of SOLVERS) {
    test.each([0, 0.5, 0.8, 1])(`${solver}: (vx, vy) becomes (-k vx, -k vy), k = %f`, (k) => {
      for (const [x, y, vx, vy] of [
        [100, 100, -100, -100],
        [60, 200, -50, -120],
        [300, 40, -140, -20],
        [80, 81, -90, -91],
      ]) {
        const result = shoot(def(k), { x, y, vx, vy }, { dtS: 1 / 120, maxTimeS: 8, solver });
        if (k === 0) {
          expect([result.vx, result.vy]).toEqual([0, 0]);
          expect(result.outcome).toBe('rest');
        } else {
          expect(rel(result.vx, -k * vx)).toBeLessThan(1e-13);
          expect(rel(result.vy, -k * vy)).toBeLessThan(1e-13);
        }
        expect(result.x).toBeGreaterThanOrEqual(5 - 1e-9);
        expect(result.y).toBeGreaterThanOrEqual(5 - 1e-9);
      }
    });
  }
});

describe('k = 1 with no deceleration in a convex room', () => {
  // A regular heptagon of circumradius 100: no two walls parallel, no resting contact.
  const corners = Array.from({ length: 7 }, (_, i) => [
    100 * Math.cos((2 * Math.PI * i) / 7),
    100 * Math.sin((2 * Math.PI * i) / 7),
  ]);
  const segments = corners.map((c, i) => [...c, ...corners[(i + 1) % 7]]);
  const def = { segments, radius: 5, restitution: 1 };
  const cases = [
    ['swept', 1 / 60, 1000, 1400],
    ['discrete', 1 / 240, 300, 4700],
  ];
  test.each(cases)('%s keeps the energy to 1e-12 over 10^4 bounces', (solver, dtS, v0, timeS) => {
    const vx = v0 * 0.6;
    const vy = v0 * 0.8;
    const result = shoot(def, { x: 3, y: -7, vx, vy }, { dtS, maxTimeS: timeS, solver });
    expect(result.outcome).toBe('timeout');
    expect(result.contacts.length).toBeGreaterThanOrEqual(10000);
    expect(rel(result.vx ** 2 + result.vy ** 2, v0 * v0)).toBeLessThan(1e-12);
    // Still inside: within the inscribed circle of the room minus the ball.
    expect(Math.hypot(result.x, result.y)).toBeLessThan(100 - 5 + 1e-9);
  });
});
