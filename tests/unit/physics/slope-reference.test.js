/**
 * Sanity tests of the independent slope reference (bench/slope-reference.js) against answers
 * derived by hand from the model (docs/physics.md, "Slopes"), not from any solver: motion
 * straight along g, projectiles, stops, the closed-form curve of dv/dt = g - a v/|v| on one
 * slope, slides along faces and around wall ends, bounces, holding, the cup, zones, bounds.
 */
import { slopeReferenceShot } from '../../../bench/slope-reference.js';

const HOP = 2 ** -10;
const BIG = [
  [-5000, -5000],
  [5000, -5000],
  [5000, 5000],
  [-5000, 5000],
];
/** One slope zone over everything. */
const slope = (gx, gy, extra = {}) => [{ kind: 'slope', polygon: BIG, g: [gx, gy], ...extra }];
const rect = (x1, y1, x2, y2) => [
  [x1, y1],
  [x2, y1],
  [x2, y2],
  [x1, y2],
];
/** The walls of the box [0, 400] x [0, 300]. */
const BOX = [
  [0, 0, 400, 0],
  [400, 0, 400, 300],
  [400, 300, 0, 300],
  [0, 300, 0, 0],
];

/** |actual - expected| <= tol, with the numbers in the failure message. */
function near(actual, expected, tol) {
  const diff = Math.abs(actual - expected);
  if (!(diff <= tol))
    throw new Error(`expected ${actual} to be ${expected} within ${tol} (off ${diff})`);
}

function allFinite(result) {
  const nums = [result.x, result.y, result.vx, result.vy, result.t];
  for (const c of result.contacts) nums.push(c.t, c.x, c.y);
  return nums.every(Number.isFinite);
}

/**
 * The free motion dv/dt = g - a v/|v| on one slope in closed form. With theta the angle from g
 * to v, k = a / G, u = tan(theta / 2): d|v|/dt = G cos(theta) - a and dtheta/dt =
 * -G sin(theta) / |v| give |v| sin(theta) / u^k = C (constant), and with sin = 2u / (1 + u^2),
 * cos = (1 - u^2) / (1 + u^2), dtheta = 2 du / (1 + u^2):
 *   dt    = -(C / 2G) (u^(k-2) + u^k) du
 *   d(along g)  = -(C^2 / 4G) (u^(2k-3) - u^(2k+1)) du
 *   d(across g) = -(C^2 / 2G) (u^(2k-2) + u^(2k)) du
 * integrated in closed form (k not 1/2 or 1). u falls with time; for k > 1 the ball stops at
 * u = 0. Returns the state at time T (or at the stop, if sooner), from the origin.
 */
function freeFlight(gx, gy, a, vx, vy, T) {
  const G = Math.hypot(gx, gy);
  const k = a / G;
  const gux = gx / G;
  const guy = gy / G;
  let ex = -guy;
  let ey = gux;
  let across = vx * ex + vy * ey;
  if (across < 0) {
    ex = -ex;
    ey = -ey;
    across = -across;
  }
  const alongG = vx * gux + vy * guy;
  const s0 = Math.hypot(vx, vy);
  const theta0 = Math.atan2(across, alongG);
  const u0 = Math.tan(theta0 / 2);
  const C = (s0 * Math.sin(theta0)) / u0 ** k;
  const F1 = (u) => u ** (k - 1) / (k - 1) + u ** (k + 1) / (k + 1);
  const F2 = (u) => u ** (2 * k - 2) / (2 * k - 2) - u ** (2 * k + 2) / (2 * k + 2);
  const F3 = (u) => u ** (2 * k - 1) / (2 * k - 1) + u ** (2 * k + 1) / (2 * k + 1);
  const time = (u) => (C / (2 * G)) * (F1(u0) - F1(u));
  let u = 0;
  let t = T;
  const stops = k > 1 && time(0) <= T;
  if (stops) t = time(0);
  else {
    let lo = 0;
    let hi = u0;
    for (let i = 0; i < 200; i++) {
      const mid = 0.5 * (lo + hi);
      if (time(mid) > T) lo = mid;
      else hi = mid;
    }
    u = 0.5 * (lo + hi);
  }
  const dAlong = ((C * C) / (4 * G)) * (F2(u0) - F2(u));
  const dAcross = ((C * C) / (2 * G)) * (F3(u0) - F3(u));
  const s = u === 0 ? 0 : (C / 2) * u ** (k - 1) * (1 + u * u);
  const theta = 2 * Math.atan(u);
  const wAlong = s * Math.cos(theta);
  const wAcross = s * Math.sin(theta);
  return {
    stops,
    t,
    x: dAlong * gux + dAcross * ex,
    y: dAlong * guy + dAcross * ey,
    vx: wAlong * gux + wAcross * ex,
    vy: wAlong * guy + wAcross * ey,
  };
}

/** |v| sin(theta) / tan(theta / 2)^k, theta the angle from g to v: constant in free motion. */
function invariant(gx, gy, a, vx, vy) {
  const G = Math.hypot(gx, gy);
  const s = Math.hypot(vx, vy);
  const theta = Math.acos((vx * gx + vy * gy) / (s * G));
  return (s * Math.sin(theta)) / Math.tan(theta / 2) ** (a / G);
}

/** Simpson's rule on [lo, hi] with n (even) intervals. */
function simpson(f, lo, hi, n = 4000) {
  const h = (hi - lo) / n;
  let sum = f(lo) + f(hi);
  for (let i = 1; i < n; i++) sum += (i % 2 ? 4 : 2) * f(lo + i * h);
  return (sum * h) / 3;
}

/** The root of a function increasing on [lo, hi], by bisection. */
function rootOf(f, lo, hi) {
  for (let i = 0; i < 200; i++) {
    const mid = 0.5 * (lo + hi);
    if (f(mid) < 0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

describe('motion along g', () => {
  test('from rest straight down: (G - a) t^2 / 2, reaching water at distance D after sqrt(2D / (G - a))', () => {
    const G = 50;
    const a = 10;
    const D = 123.456;
    const def = {
      segments: [],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: a,
      zones: [...slope(0, G), { kind: 'water', polygon: rect(-500, D, 500, 900) }],
    };
    const result = slopeReferenceShot(def, { x: 0, y: 0, vx: 0, vy: 0 }, { maxTimeS: 10 });
    const t = Math.sqrt((2 * D) / (G - a));
    expect(result.outcome).toBe('water');
    near(result.t, t, 1e-12);
    near(result.y, D, 1e-11);
    expect(result.x).toBe(0);
    near(result.vy, (G - a) * t, 1e-11);
  });

  test('a diagonal slope: at the time limit the ball is (G - a) T^2 / 2 down it', () => {
    const [gx, gy] = [30, -40]; // G = 50
    const a = 14;
    const T = 3.25;
    const def = {
      segments: [],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: a,
      zones: slope(gx, gy),
    };
    const result = slopeReferenceShot(def, { x: 10, y: 20, vx: 0, vy: 0 }, { maxTimeS: T });
    const d = ((50 - a) * T * T) / 2;
    expect(result.outcome).toBe('timeout');
    expect(result.t).toBe(T);
    near(result.x, 10 + (d * gx) / 50, 1e-11);
    near(result.y, 20 + (d * gy) / 50, 1e-11);
    near(result.vx, ((50 - a) * T * gx) / 50, 1e-11);
  });

  test('G <= a: a ball at rest stays at rest (t = 0), one shot downhill stops after s0 / (a - G)', () => {
    const def = {
      segments: [],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: 30,
      zones: slope(0, 30),
    };
    const still = slopeReferenceShot(def, { x: 1, y: 2, vx: 0, vy: 0 }, { maxTimeS: 10 });
    expect(still).toEqual({ outcome: 'rest', x: 1, y: 2, vx: 0, vy: 0, t: 0, contacts: [] });
    const steeper = { ...def, rollDecelPerS2: 45 };
    const down = slopeReferenceShot(steeper, { x: 0, y: 0, vx: 0, vy: 60 }, { maxTimeS: 10 });
    expect(down.outcome).toBe('rest');
    near(down.t, 60 / 15, 1e-12);
    near(down.y, (60 * 60) / (2 * 15), 1e-11);
    const up = slopeReferenceShot(steeper, { x: 0, y: 0, vx: 0, vy: -150 }, { maxTimeS: 10 });
    expect(up.outcome).toBe('rest');
    near(up.t, 150 / 75, 1e-12);
    near(up.y, -(150 * 150) / (2 * 75), 1e-11);
  });

  test('G > a, shot uphill: stops after s0 / (G + a), then rolls back down at G - a', () => {
    const def = {
      segments: [],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: 5,
      zones: slope(0, 40),
    };
    const result = slopeReferenceShot(def, { x: 0, y: 0, vx: 0, vy: -90 }, { maxTimeS: 5 });
    // Stops at t = 2, y = -90; then 3 s at 35: y = -90 + 35 * 9 / 2, vy = 105.
    expect(result.outcome).toBe('timeout');
    near(result.y, -90 + (35 * 9) / 2, 1e-10);
    near(result.vy, 105, 1e-10);
    expect(result.x).toBe(0);
  });
});

describe('the curved path of dv/dt = g - a v/|v|', () => {
  const cases = [
    // [gx, gy, a, vx, vy, T]: k = a / G below 1 (it never stops) and above 1 (it stops)
    [0, 50, 20, 100, -30, 3],
    [30, 40, 20, 100, -30, 2],
    [0, 100, 0, 50, -80, 1.5],
    [0, 50, 125, 300, -100, 10],
    [12, -35, 60, -200, 80, 10],
    [0, 100, 102, 50, -10, 30],
    [0, 50, 500, 200, -50, 10],
  ];
  test.each(cases)(
    'g = (%f, %f), a = %f, v0 = (%f, %f): the closed form at T = %f',
    (gx, gy, a, vx, vy, T) => {
      const def = {
        segments: [],
        radius: 5,
        restitution: 0.8,
        rollDecelPerS2: a,
        zones: slope(gx, gy),
      };
      const result = slopeReferenceShot(def, { x: 0, y: 0, vx, vy }, { maxTimeS: T });
      const exact = freeFlight(gx, gy, a, vx, vy, T);
      expect(result.outcome).toBe(exact.stops ? 'rest' : 'timeout');
      near(result.t, exact.t, 1e-12);
      near(result.x, exact.x, 1e-10);
      near(result.y, exact.y, 1e-10);
      near(result.vx, exact.vx, 1e-10);
      near(result.vy, exact.vy, 1e-10);
      if (!exact.stops) {
        const c0 = invariant(gx, gy, a, vx, vy);
        near(invariant(gx, gy, a, result.vx, result.vy) / c0, 1, 1e-12);
      }
    },
  );

  test('the invariant holds at a zone edge the curved path stops on (water)', () => {
    const [gx, gy, a] = [0, 60, 25];
    const def = {
      segments: [],
      radius: 5,
      restitution: 0.8,
      rollDecelPerS2: a,
      zones: [...slope(gx, gy), { kind: 'water', polygon: rect(150, -1000, 1000, 1000) }],
    };
    const result = slopeReferenceShot(def, { x: 0, y: 0, vx: 120, vy: -70 }, { maxTimeS: 20 });
    expect(result.outcome).toBe('water');
    near(result.x, 150, 1e-11);
    near(invariant(gx, gy, a, result.vx, result.vy) / invariant(gx, gy, a, 120, -70), 1, 1e-12);
  });
});

describe('walls on a slope', () => {
  test('a frictionless slope: the parabola meets a wall at the closed-form time', () => {
    const G = 80;
    const def = { segments: BOX, radius: 5, restitution: 1, rollDecelPerS2: 0, zones: slope(0, G) };
    // y = 100 - 50 t + 40 t^2 reaches the floor's face (y = 295) at t = (50 + sqrt(50^2 + 2 G 195)) / G.
    const floor = slopeReferenceShot(def, { x: 50, y: 100, vx: 60, vy: -50 }, { maxTimeS: 3 });
    const t = (50 + Math.sqrt(2500 + 2 * G * 195)) / G;
    near(floor.contacts[0].t, t, 1e-12);
    near(floor.contacts[0].x, 50 + 60 * t, 1e-10);
    near(floor.contacts[0].y, 295, 1e-11);
    // x is linear: the right wall's face x = 395 at t = 345 / 300.
    const side = slopeReferenceShot(def, { x: 50, y: 50, vx: 300, vy: -20 }, { maxTimeS: 1.2 });
    const ts = 345 / 300;
    near(side.contacts[0].t, ts, 1e-12);
    near(side.contacts[0].y, 50 - 20 * ts + 40 * ts * ts, 1e-10);
    // k = 1 on the frictionless slope: the energy |v|^2 / 2 - g . p is kept.
    const energy = (r) => (r.vx * r.vx + r.vy * r.vy) / 2 - G * r.y;
    near(energy(side), energy({ vx: 300, vy: -20, y: 50 }), 1e-9);
  });

  test('resting against a wall: rest while |g . t| <= a, else a slide at V = (g . t - a) t', () => {
    const wall = [[-200, 100, 200, 100]]; // the ball above it, at y = 95, pressed by gy > 0
    const held = {
      segments: wall,
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 10,
      zones: slope(8, 50),
    };
    const rest = slopeReferenceShot(held, { x: 0, y: 95, vx: 0, vy: 0 }, { maxTimeS: 5 });
    expect(rest).toEqual({ outcome: 'rest', x: 0, y: 95, vx: 0, vy: 0, t: 0, contacts: [] });
    const sliding = {
      ...held,
      zones: [...slope(30, 50), { kind: 'water', polygon: rect(60, -500, 500, 500) }],
    };
    const result = slopeReferenceShot(sliding, { x: 0, y: 95, vx: 0, vy: 0 }, { maxTimeS: 5 });
    const t = Math.sqrt((2 * 60) / 20);
    expect(result.outcome).toBe('water');
    near(result.t, t, 1e-12);
    near(result.x, 60, 1e-11);
    expect(result.y).toBe(95);
    near(result.vx, 20 * t, 1e-11);
    expect(result.vy).toBe(0);
    expect(result.contacts).toEqual([]);
  });

  test('frictionless: a slide round a free wall end leaves it where -3 g . n = V0^2 / r - 2 g . n0, then a parabola', () => {
    const [gx, gy, r] = [20, 100, 5];
    const def = {
      segments: [[-200, 100, 10, 100]],
      radius: r,
      restitution: 0.5,
      rollDecelPerS2: 0,
      zones: slope(gx, gy),
    };
    const T = 2.5;
    const result = slopeReferenceShot(def, { x: 0, y: 95, vx: 0, vy: 0 }, { maxTimeS: T });
    // 10 along the face from rest at gx: t1 = 1, V0 = 20; V0^2 / r = 80 <= gy: round the end.
    const t1 = Math.sqrt((2 * 10) / gx);
    const v0 = gx * t1;
    // Round E = (10, 100): n = (sin al, -cos al), V^2 = V0^2 + 2 r (g . n - g . n0), and N =
    // -g . n - V^2 / r falls to 0 where g . n = (2 g . n0 - V0^2 / r) / 3.
    const gn = (al) => gx * Math.sin(al) - gy * Math.cos(al);
    const speed = (al) => Math.sqrt(v0 * v0 + 2 * r * (gn(al) + gy));
    const off = rootOf((al) => gn(al) - (2 * -gy - (v0 * v0) / r) / 3, 0, Math.PI / 2);
    const tCircle = simpson((al) => r / speed(al), 0, off);
    const [px, py] = [10 + r * Math.sin(off), 100 - r * Math.cos(off)];
    const [vx, vy] = [speed(off) * Math.cos(off), speed(off) * Math.sin(off)];
    const tau = T - t1 - tCircle;
    expect(result.outcome).toBe('timeout');
    expect(result.contacts).toEqual([]);
    near(result.x, px + vx * tau + (gx * tau * tau) / 2, 1e-9);
    near(result.y, py + vy * tau + (gy * tau * tau) / 2, 1e-9);
    near(result.vx, vx + gx * tau, 1e-9);
    near(result.vy, vy + gy * tau, 1e-9);
    const energy = (p) => (p.vx * p.vx + p.vy * p.vy) / 2 - gx * p.x - gy * p.y;
    near(energy(result), energy({ x: 0, y: 95, vx: 0, vy: 0 }), 1e-9);
  });

  test('a slide that reaches a free end faster than V^2 / r = -g . n leaves it straight: a parabola from the end', () => {
    const [gx, gy] = [40, 30];
    const def = {
      segments: [[-200, 100, 10, 100]],
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 0,
      zones: slope(gx, gy),
    };
    const T = 1.5;
    const result = slopeReferenceShot(def, { x: 0, y: 95, vx: 0, vy: 0 }, { maxTimeS: T });
    const t1 = Math.sqrt((2 * 10) / gx); // V0^2 / r = 2 gx 10 / 5 = 160 > gy
    const v0 = gx * t1;
    const tau = T - t1;
    near(result.x, 10 + v0 * tau + (gx * tau * tau) / 2, 1e-10);
    near(result.y, 95 + (gy * tau * tau) / 2, 1e-10);
    expect(result.contacts).toEqual([]);
  });

  test('from rest on a wall end: round the circle onto the next face, down it into water', () => {
    // A pillar's corner E = (140, 100), its top face going -x and its right face +y. On the
    // circle n = (sin al, -cos al); g = -G n(1.2) presses (g . n = -G cos(al - 1.2)) and pulls
    // towards al = pi / 2. From rest at al0 = 1.3, frictionless: V^2 = 2 r G (cos(al0 - 1.2) -
    // cos(al - 1.2)), and N = G cos(al - 1.2) - V^2 / r stays >= 0 up to pi / 2, where the
    // right face takes over (x = 145) with V_f; along it the ball accelerates at G cos(1.2).
    const [G, r, al0] = [50, 5, 1.3];
    const [gx, gy] = [-G * Math.sin(1.2), G * Math.cos(1.2)];
    const pillar = [
      [100, 100, 140, 100],
      [140, 100, 140, 140],
      [140, 140, 100, 140],
      [100, 140, 100, 100],
    ];
    const def = {
      segments: pillar,
      radius: r,
      restitution: 0.5,
      rollDecelPerS2: 0,
      zones: [...slope(gx, gy), { kind: 'water', polygon: rect(0, 130, 300, 300) }],
    };
    const start = { x: 140 + r * Math.sin(al0), y: 100 - r * Math.cos(al0), vx: 0, vy: 0 };
    const result = slopeReferenceShot(def, start, { maxTimeS: 5 });
    // cos(al0 - 1.2) - cos(al - 1.2), without cancellation near al0.
    const speed2 = (al) => 4 * r * G * Math.sin((al + al0 - 2.4) / 2) * Math.sin((al - al0) / 2);
    // t = integral of r dal / V; with al = al0 + w^2 the 1 / sqrt singularity at the start goes.
    const atStart = (2 * r) / Math.sqrt(2 * r * G * Math.sin(al0 - 1.2));
    const tCircle = simpson(
      (w) => (w === 0 ? atStart : (2 * w * r) / Math.sqrt(speed2(al0 + w * w))),
      0,
      Math.sqrt(Math.PI / 2 - al0),
    );
    const vf = Math.sqrt(speed2(Math.PI / 2));
    const ay = G * Math.cos(1.2);
    const tFace = (-vf + Math.sqrt(vf * vf + 2 * ay * 30)) / ay; // y from 100 to 130
    expect(result.outcome).toBe('water');
    expect(result.contacts).toEqual([]);
    near(result.x, 145, 1e-11);
    near(result.y, 130, 1e-11);
    near(result.t, tCircle + tFace, 1e-10);
    near(result.vy, vf + ay * tFace, 1e-9);
  });

  test('across a straight join of collinear walls the slide meets nothing', () => {
    const floor = [
      [0, 300, 100, 300],
      [100, 300, 200, 300],
      [200, 300, 400, 300],
    ];
    const def = {
      segments: floor,
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 5,
      zones: slope(30, 40),
    };
    const result = slopeReferenceShot(def, { x: 50, y: 295, vx: 0, vy: 0 }, { maxTimeS: 3 });
    expect(result.contacts).toEqual([]);
    near(result.x, 50 + (25 * 9) / 2, 1e-10);
    expect(result.y).toBe(295);
    // Flat: rolls along it and off its free end, straight.
    const flat = slopeReferenceShot(
      { ...def, zones: [] },
      { x: 50, y: 295, vx: 100, vy: 0 },
      { maxTimeS: 30 },
    );
    expect(flat.contacts).toEqual([]);
    near(flat.x, 50 + (100 * 100) / 10, 1e-10);
    expect(flat.outcome).toBe('rest');
  });

  test('sliding off a slope onto flat ground: rolls on straight at a, bounces, stops', () => {
    const def = {
      segments: BOX,
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 5,
      zones: [{ kind: 'slope', polygon: rect(-10, -10, 200, 310), g: [30, 40] }],
    };
    const result = slopeReferenceShot(def, { x: 50, y: 295, vx: 0, vy: 0 }, { maxTimeS: 30 });
    // 150 at 25: V^2 = 7500 at x = 200; 195 at -5 to the wall: V^2 = 5550; back at k V.
    const v1 = Math.sqrt(5550);
    expect(result.contacts).toHaveLength(1);
    near(result.contacts[0].x, 395, 1e-11);
    near(result.contacts[0].t, Math.sqrt(150 / 12.5) + (Math.sqrt(7500) - v1) / 5, 1e-12);
    expect(result.outcome).toBe('rest');
    near(result.x, 395 - (0.5 * v1) ** 2 / 10, 1e-10);
  });
});

describe('impacts', () => {
  test('flat ground: the reflection law v - (1 + k)(v . n) n at the exact time and place', () => {
    const [a, k] = [30, 0.7];
    const def = { segments: BOX, radius: 5, restitution: k, rollDecelPerS2: a };
    const result = slopeReferenceShot(def, { x: 100, y: 150, vx: 120, vy: -90 }, { maxTimeS: 2.3 });
    // Along u = (0.8, -0.6) at 150: the face y = 5 after 145 / 0.6.
    const d = 145 / 0.6;
    const tc = (150 - Math.sqrt(150 * 150 - 2 * a * d)) / a;
    const sc = 150 - a * tc;
    const out = [0.8 * sc, 0.6 * sc * k];
    const s1 = Math.hypot(...out);
    const tau = 2.3 - tc;
    const dist = s1 * tau - (a * tau * tau) / 2;
    expect(result.contacts).toHaveLength(1);
    near(result.contacts[0].t, tc, 1e-12);
    near(result.contacts[0].x, 100 + 0.8 * d, 1e-10);
    near(result.x, 100 + 0.8 * d + (out[0] / s1) * dist, 1e-10);
    near(result.y, 5 + (out[1] / s1) * dist, 1e-10);
  });

  test("two walls met at once (a corner): v' = -k v", () => {
    const def = { segments: BOX, radius: 5, restitution: 0.6, rollDecelPerS2: 0 };
    const result = slopeReferenceShot(
      def,
      { x: 105, y: 105, vx: -100, vy: -100 },
      { maxTimeS: 1.5 },
    );
    expect(result.contacts).toHaveLength(1);
    near(result.contacts[0].t, 1, 1e-12);
    near(result.vx, 60, 1e-12);
    near(result.vy, 60, 1e-12);
    near(result.x, 35, 1e-10);
  });

  test('dropped on a wall: bounces at the closed-form times until the hop is under SLIDE_HOP_S, then rests', () => {
    const [G, k, h0] = [100, 0.9, 20];
    const def = {
      segments: [[-200, 100, 200, 100]],
      radius: 5,
      restitution: k,
      rollDecelPerS2: 0,
      zones: slope(0, G),
    };
    const result = slopeReferenceShot(def, { x: 0, y: 95 - h0, vx: 0, vy: 0 }, { maxTimeS: 100 });
    // Impact i at speed v_i = k^i v0 leaves at k v_i; held once k v_i <= G SLIDE_HOP_S / 2.
    let v = Math.sqrt(2 * G * h0);
    let t = Math.sqrt((2 * h0) / G);
    const times = [t];
    while (k * v > (G * HOP) / 2) {
      v *= k;
      t += (2 * v) / G;
      times.push(t);
    }
    expect(result.outcome).toBe('rest');
    expect(result.contacts).toHaveLength(times.length);
    result.contacts.forEach((c, i) => near(c.t, times[i], 1e-10));
    near(result.t, t, 1e-10);
    near(result.y, 95, 1e-11);
  });

  test('moving into a pressed wall slower than a hop: one contact, then a slide decelerating at a', () => {
    const def = {
      segments: [[-1000, 300, 1000, 300]],
      radius: 5,
      restitution: 0.6,
      rollDecelPerS2: 10,
      zones: slope(0, 40),
    };
    // v . n = -0.01 at t = 0: leaves at 0.006 <= 40 SLIDE_HOP_S / 2 = 0.0195, held.
    const result = slopeReferenceShot(def, { x: 50, y: 295, vx: 100, vy: 0.01 }, { maxTimeS: 50 });
    expect(result.contacts).toEqual([{ t: 0, x: 50, y: 295 }]);
    expect(result.outcome).toBe('rest');
    near(result.x, 50 + (100 * 100) / 20, 1e-10);
    near(result.t, 10, 1e-12);
  });

  test('a bounce off a pressed wall with a small normal speed ends in a slide: finite, quick, no NaN', () => {
    const def = {
      segments: BOX,
      radius: 5,
      restitution: 0.6,
      rollDecelPerS2: 10,
      zones: slope(0, 40),
    };
    const started = performance.now();
    const result = slopeReferenceShot(def, { x: 50, y: 295, vx: 100, vy: -0.5 }, { maxTimeS: 50 });
    expect(performance.now() - started).toBeLessThan(1000);
    expect(allFinite(result)).toBe(true);
    expect(result.outcome).toBe('rest');
    expect(result.contacts.length).toBeLessThan(20);
    near(result.y, 295, 1e-11);
  });

  test('pressed into a corner by the slope: comes to rest there (the felt force is 0)', () => {
    const def = {
      segments: BOX,
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 10,
      zones: slope(40, 40),
    };
    const result = slopeReferenceShot(def, { x: 200, y: 200, vx: 0, vy: 0 }, { maxTimeS: 20 });
    expect(result.outcome).toBe('rest');
    near(result.x, 395, 1e-10);
    near(result.y, 295, 1e-10);
  });

  test("a bumper: v' = v - (1 + k)(v . n) n + u n", () => {
    const def = {
      segments: [],
      walls: [{ segment: [-100, 100, 100, 100], restitution: 1.5, kick: 50 }],
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 0,
    };
    const result = slopeReferenceShot(def, { x: 0, y: 0, vx: 30, vy: 95 }, { maxTimeS: 1.5 });
    // Face y = 95 at t = 1, then vy = -1.5 * 95 - 50.
    near(result.contacts[0].t, 1, 1e-12);
    near(result.vy, -1.5 * 95 - 50, 1e-10);
    near(result.y, 95 - (1.5 * 95 + 50) * 0.5, 1e-10);
    near(result.x, 45, 1e-10);
  });
});

describe('the cup, water, bounds', () => {
  const base = {
    segments: BOX,
    radius: 5,
    restitution: 0.6,
    rollDecelPerS2: 10,
    zones: slope(0, 60),
  };

  test('rolling down into the cup: holed where the centre enters it', () => {
    const def = { ...base, cup: { x: 200, y: 100, r: 8 }, captureSpeed: 1000 };
    const result = slopeReferenceShot(def, { x: 200, y: 20, vx: 0, vy: 0 }, { maxTimeS: 5 });
    expect(result.outcome).toBe('holed');
    near(result.y, 92, 1e-11);
    near(result.t, Math.sqrt((2 * 72) / 50), 1e-12);
    expect([result.vx, result.vy]).toEqual([0, 0]);
  });

  test('uphill into the cup: holed where the speed falls to the capture speed', () => {
    const def = { ...base, cup: { x: 200, y: 100, r: 8 }, captureSpeed: 30 };
    // Decelerating at a + G = 70 from 110: 30 after (110^2 - 30^2) / 140 = 80, inside [72, 88].
    const result = slopeReferenceShot(def, { x: 200, y: 180, vx: 0, vy: -110 }, { maxTimeS: 5 });
    expect(result.outcome).toBe('holed');
    near(result.y, 100, 1e-11);
    near(result.t, 80 / 70, 1e-12);
    // Faster, it rolls over the cup, comes back down faster still, and is not holed.
    const over = slopeReferenceShot(def, { x: 200, y: 180, vx: 0, vy: -150 }, { maxTimeS: 5 });
    expect(over.outcome).not.toBe('holed');
  });

  test('out of bounds where the centre leaves them', () => {
    const def = { ...base, segments: [], bounds: { minX: -100, minY: -100, maxX: 100, maxY: 100 } };
    const result = slopeReferenceShot(def, { x: 0, y: 0, vx: 0, vy: 0 }, { maxTimeS: 5 });
    expect(result.outcome).toBe('out');
    near(result.y, 100, 1e-11);
    near(result.t, 2, 1e-12);
  });

  test('off a slope onto flat ground and onto sand: the deceleration changes at the exact crossing', () => {
    const zones = [{ kind: 'slope', polygon: rect(-500, -500, 500, 100), g: [0, 60] }];
    const def = { segments: [], radius: 5, restitution: 0.6, rollDecelPerS2: 10, zones };
    const v2 = 2 * 50 * 100; // the speed squared at the edge y = 100
    const flat = slopeReferenceShot(def, { x: 0, y: 0, vx: 0, vy: 0 }, { maxTimeS: 50 });
    expect(flat.outcome).toBe('rest');
    near(flat.y, 100 + v2 / 20, 1e-10);
    near(flat.t, 2 + Math.sqrt(v2) / 10, 1e-12);
    const sand = {
      ...def,
      zones: [...zones, { kind: 'sand', polygon: rect(-500, 100, 500, 1000) }],
    };
    const inSand = slopeReferenceShot(sand, { x: 0, y: 0, vx: 0, vy: 0 }, { maxTimeS: 50 });
    near(inSand.y, 100 + v2 / 80, 1e-10);
    near(inSand.t, 2 + Math.sqrt(v2) / 40, 1e-12);
  });
});

describe('the reference itself', () => {
  const arena = {
    segments: [
      ...BOX,
      [100, 100, 140, 100],
      [140, 100, 140, 140],
      [140, 140, 100, 140],
      [100, 140, 100, 100],
    ],
    radius: 5,
    restitution: 0.9,
    rollDecelPerS2: 5,
    zones: [
      { kind: 'slope', polygon: rect(0, 0, 200, 300), g: [30, 20] },
      { kind: 'slope', polygon: rect(200, 0, 400, 300), g: [-25, 35] },
    ],
  };

  test('a 10-second shot with many bounces takes well under a second, and is deterministic', () => {
    const shot = { x: 60, y: 60, vx: 700, vy: 330 };
    const started = performance.now();
    const first = slopeReferenceShot(arena, shot, { maxTimeS: 10 });
    expect(performance.now() - started).toBeLessThan(1000);
    expect(first.contacts.length).toBeGreaterThan(5);
    expect(allFinite(first)).toBe(true);
    expect(slopeReferenceShot(arena, shot, { maxTimeS: 10 })).toEqual(first);
  });

  test('never closer than r - 1e-9 to a wall', () => {
    const result = slopeReferenceShot(
      arena,
      { x: 60, y: 250, vx: -400, vy: -650 },
      { maxTimeS: 10 },
    );
    const points = [...result.contacts, result];
    for (const p of points) {
      for (const [x1, y1, x2, y2] of arena.segments) {
        const [ex, ey] = [x2 - x1, y2 - y1];
        const q = Math.max(
          0,
          Math.min(1, ((p.x - x1) * ex + (p.y - y1) * ey) / (ex * ex + ey * ey)),
        );
        expect(Math.hypot(p.x - x1 - q * ex, p.y - y1 - q * ey)).toBeGreaterThan(5 - 1e-9);
      }
    }
    expect(result.contacts.length).toBeGreaterThan(5);
  });

  test('refuses what the model does not define: a crease between two slopes, one-way walls', () => {
    // Both slopes pull towards x = 0: the crossings come ever faster (Zeno).
    const crease = {
      segments: [],
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 5,
      zones: [
        { kind: 'slope', polygon: rect(-500, -500, 0, 500), g: [30, 0] },
        { kind: 'slope', polygon: rect(0, -500, 500, 500), g: [-30, 0] },
      ],
    };
    expect(() =>
      slopeReferenceShot(crease, { x: -10, y: 0, vx: 0, vy: 0 }, { maxTimeS: 10 }),
    ).toThrow(/events accumulate/);
    const oneWay = {
      segments: [],
      radius: 5,
      restitution: 0.5,
      rollDecelPerS2: 5,
      walls: [{ segment: [0, 0, 1, 0], oneWay: true }],
    };
    expect(() =>
      slopeReferenceShot(oneWay, { x: 0, y: 50, vx: 0, vy: 0 }, { maxTimeS: 1 }),
    ).toThrow(/one-way/);
  });
});
